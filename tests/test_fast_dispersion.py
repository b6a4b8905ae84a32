"""The fast model in a Monte Carlo dispersion (docs/model.md, "The fast model"): a member
flies the 6-DOF until burnout and its attitude has settled, then the trimmed point mass to
impact. Its impact statistics against the full 6-DOF's on the same members of a flown rocket
(Prometheus, tests/data/peer_flights, in a wind veering and strengthening with height), and
what the members, their statistics and the command say about the model that flew them."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from apogee.analysis.dispersion import dispersion, statistics
from apogee.cli import main
from apogee.inputs.wind import TableWind
from apogee.io.rocket_file import read_rocket
from apogee.simulation.options import SolverOptions

PROMETHEUS = Path(__file__).parent / "data" / "peer_flights" / "prometheus" / "rocket.toml"
#: benchmarks/dispersion.py's profile: a westerly veering and strengthening with height.
WIND = TableWind(altitude_m=(0.0, 500.0, 2000.0, 6000.0, 12000.0),
                 speed_m_s=(4.0, 7.0, 11.0, 18.0, 26.0),
                 from_deg=(250.0, 260.0, 275.0, 285.0, 290.0))
FULL = SolverOptions(until="impact", model="6dof")
MEMBERS = 1000


@pytest.fixture(scope="module")
def both():
    rocket = read_rocket(PROMETHEUS).replace(wind=WIND)
    fast = dispersion(rocket, members=MEMBERS, seed=2024)
    full = dispersion(rocket, members=MEMBERS, seed=2024, options=FULL)
    return fast, full


def test_the_fast_models_impact_statistics_are_the_6dofs_within_the_sampling_error(both):
    # Measured on these 1,000 members: the mean impact 19 m downwind of the 6-DOF's on a
    # spread of 1.4 km rms (the mean's own sampling error at 1,000 members: 43 m), the
    # standard deviations within 1 %, the apogees within 0.07 %; one member's landing
    # within 5.4 % of the spread in 95 % of them.
    fast, full = both
    assert np.array_equal(fast.status.values, full.status.values)
    assert np.isfinite(fast.trim_time.values).all() and np.isnan(full.trim_time.values).all()
    assert (fast.trim_time.values >= fast.burnout_time.values).all()  # misaligned thrusts
    a, b = statistics(full)["bodies"]["rocket"], statistics(fast)["bodies"]["rocket"]
    shift = np.hypot(b["mean_north_m"] - a["mean_north_m"], b["mean_east_m"] - a["mean_east_m"])
    rms = np.hypot(a["std_north_m"], a["std_east_m"])
    sampling = rms / np.sqrt(MEMBERS)
    assert shift < sampling, (shift, sampling)
    for key in ("std_north_m", "std_east_m", "cep_m"):
        assert b[key] == pytest.approx(a[key], rel=0.03)
    np.testing.assert_allclose(fast.apogee.values, full.apogee.values, rtol=2e-3)
    apart = np.hypot(fast.impact_north - full.impact_north, fast.impact_east - full.impact_east)
    assert float(np.percentile(apart, 95)) < 0.08 * rms


def test_the_members_record_the_model_and_its_check(both):
    fast, full = both
    assert fast.attrs["solver_model"] == "fast" and full.attrs["solver_model"] == "6dof"
    assert fast.trim_time.attrs["units"] == "s"
    assert fast.attrs["fast_model_check_members"] == 12
    assert fast.attrs["fast_model_check_trimmed"] == 12
    assert 0.0 < fast.attrs["fast_model_check_worst_impact_distance_m"] < 300.0
    assert fast.attrs["fast_model_check_worst_difference"] < 2e-3
    assert not any(key.startswith("fast_model_check") for key in full.attrs)
    model = statistics(fast)["model"]
    assert model["name"] == "fast" and model["trimmed_members"] == MEMBERS
    assert model["check"]["worst_impact_distance_m"] == pytest.approx(
        fast.attrs["fast_model_check_worst_impact_distance_m"])
    assert statistics(full)["model"] == {"name": "6dof", "trimmed_members": 0, "check": None}


def test_the_command_says_which_model_flew_the_members(capsys):
    argv = ["dispersion", str(PROMETHEUS), "--members", "40", "--no-progress"]
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert "Model     fast" in out and "40 members taken on" in out
    assert "--model 6dof flies the full 6-DOF" in out
    assert main([*argv, "--model", "6dof"]) == 0
    assert "Model     the full 6-DOF for every member" in capsys.readouterr().out
    assert main([*argv, "--json"]) == 0
    stats = json.loads(capsys.readouterr().out)
    assert stats["model"]["name"] == "fast" and stats["model"]["check"]["trimmed"] == 12
