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
from apogee.errors import InputError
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
    # Measured on these 1,000 members: the mean impact 4.3 m from the 6-DOF's on a spread of
    # 1.4 km rms (the mean's own sampling error at 1,000 members: 43 m), the standard
    # deviations and the CEP within 0.2 %, the apogees within 0.07 %; one member's landing
    # within 22 m (1.6 % of the spread) in 95 % of them, 40 m at worst.
    fast, full = both
    assert np.array_equal(fast.status.values, full.status.values)
    assert np.isfinite(fast.trim_time.values).all() and np.isnan(full.trim_time.values).all()
    assert (fast.trim_time.values >= fast.burnout_time.values).all()  # misaligned thrusts
    a, b = statistics(full)["bodies"]["rocket"], statistics(fast)["bodies"]["rocket"]
    shift = np.hypot(b["mean_north_m"] - a["mean_north_m"], b["mean_east_m"] - a["mean_east_m"])
    rms = np.hypot(a["std_north_m"], a["std_east_m"])
    assert shift < 0.25 * rms / np.sqrt(MEMBERS), (shift, rms)
    for key in ("std_north_m", "std_east_m", "cep_m"):
        assert b[key] == pytest.approx(a[key], rel=0.01)
    np.testing.assert_allclose(fast.apogee.values, full.apogee.values, rtol=2e-3)
    apart = np.hypot(fast.impact_north - full.impact_north, fast.impact_east - full.impact_east)
    assert float(np.percentile(apart, 95)) < 0.03 * rms


def test_every_flown_rocket_lands_where_the_6dof_lands_it():
    # The peer flights (tests/data/peer_flights, all without a canopy: ballistic falls), 200
    # members each in the same wind. Measured: the mean impact at most 0.066 of the spread
    # (rms) from the 6-DOF's (ndrt_2020: 5.9 m of 90 m; the others 0.037 or less), the 95th
    # percentile landing 0.10 of it. The trimmed flight hands the body back to the 6-DOF where
    # it stops following its velocity (near the apogee): trimmed through the apogee instead,
    # ndrt_2020's mean landed 62 m (0.7 of its spread) downwind of the 6-DOF's.
    checked = 0
    for path in sorted(PROMETHEUS.parent.parent.glob("*/rocket.toml")):
        try:
            rocket = read_rocket(path).replace(wind=WIND)
        except InputError:  # valkyrie: an unstable margin, refused unless allowed
            continue
        fast = dispersion(rocket, members=200, seed=2024)
        full = dispersion(rocket, members=200, seed=2024, options=FULL)
        assert np.array_equal(fast.status.values, full.status.values), path.parent.name
        a, b = statistics(full)["bodies"]["rocket"], statistics(fast)["bodies"]["rocket"]
        rms = np.hypot(a["std_north_m"], a["std_east_m"])
        shift = np.hypot(b["mean_north_m"] - a["mean_north_m"],
                         b["mean_east_m"] - a["mean_east_m"])
        apart = np.hypot(fast.impact_north - full.impact_north,
                         fast.impact_east - full.impact_east)
        assert shift < 0.1 * rms, (path.parent.name, shift, rms)
        assert float(np.percentile(apart, 95)) < 0.15 * rms, path.parent.name
        checked += 1
    assert checked >= 14


def test_the_members_record_the_model_and_its_check(both):
    fast, full = both
    assert fast.attrs["solver_model"] == "fast" and full.attrs["solver_model"] == "6dof"
    assert fast.trim_time.attrs["units"] == "s"
    assert fast.attrs["fast_model_check_members"] == 12
    assert fast.attrs["fast_model_check_trimmed"] == 12
    assert 0.0 < fast.attrs["fast_model_check_worst_impact_distance_m"] < 100.0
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


def test_the_6dof_flies_the_apogee_of_a_ballistic_fall():
    # A member's phases: the 6-DOF to burnout (its misaligned thrust), trimmed, the 6-DOF from
    # where the body stops following its velocity over the apogee, trimmed again once settled
    # on the way down (measured on member 0: 69, 8, 43 and 6 steps).
    from apogee.core import layout as L
    from apogee.inputs.dispersion import DispersionSpec
    from apogee.simulation.simulate import fly_recorded
    from apogee.sweep.sample import MemberGrid

    rocket = read_rocket(PROMETHEUS).replace(wind=WIND)
    params, bank = MemberGrid(rocket, DispersionSpec.typical_values(), 1, 2024).params_of(
        np.arange(1))
    summary, (t, h, _, _, phase) = fly_recorded(params[0], bank,
                                                SolverOptions(until="impact", model="fast"))
    trimmed = (phase & L.PH_TRIMMED) != 0
    runs = np.split(trimmed, np.flatnonzero(np.diff(trimmed.astype(int))) + 1)
    assert [bool(r[0]) for r in runs] == [False, True, False, True]
    rigid = np.flatnonzero(~trimmed)
    rigid = rigid[rigid > np.flatnonzero(trimmed)[0]]  # the 6-DOF's second part
    assert t[rigid[0]] < summary[L.TIME_TO_APOGEE] < t[rigid[-1]] + h[rigid[-1]]
    assert summary[L.TRIM_TIME] == t[np.flatnonzero(trimmed)[0]]  # the first switch
