"""The fast model (core/trim.py): the 6-DOF until the attitude has settled, then the trimmed
point mass. Its apogee against the full 6-DOF's on predicted designs, the full 6-DOF
untouched by it, and the domain's record of which model flew each design."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from apogee.analysis.method import design_for_altitude
from apogee.core import layout as L
from apogee.core import trim
from apogee.simulation.options import SolverOptions
from apogee.simulation.simulate import fly_recorded, run_kernel
from apogee.simulation.timeseries import DERIVED, derived
from apogee.sweep.domain import design_domain
from apogee.sweep.grid import Grid

FULL = SolverOptions(model="6dof")
FAST = SolverOptions(model="fast")
#: Predicted designs over the paper's domain: the issue's 10 kN / 20 s / 0.53, the classes'
#: extremes, short and long burns, light and heavy propellant loads.
DESIGNS = [(10e3, 20.0, 0.53), (5e3, 8.0, 0.25), (30e3, 39.0, 0.59), (20e3, 3.0, 0.15),
           (15e3, 12.0, 0.40), (25e3, 30.0, 0.65), (5e3, 45.0, 0.60), (30e3, 5.0, 0.30)]

#: Predicted designs whose pitch mode never reaches SETTLED_FREQUENCY (light propellant loads,
#: long burns: subsonic to Mach 1.9), which the fast model used to leave in the full 6-DOF.
SLOW = [(5e3, 9.0, 0.12), (10e3, 44.0, 0.32), (20e3, 23.0, 0.23), (30e3, 31.0, 0.35)]


def predicted_rows(designs=DESIGNS):
    thrust, burn, propellant_fraction = (np.array(v, dtype=float) for v in zip(*designs))
    return Grid.build(aerodynamics_source="predicted").params_at(
        thrust=thrust, burn_time=burn, propellant_fraction=propellant_fraction)


def test_the_fast_model_apogee_is_within_half_a_percent_of_the_6dof():
    params, bank = predicted_rows()
    full = run_kernel(params, bank, FULL)
    fast = run_kernel(params, bank, FAST)
    assert (full[:, L.STATUS] == L.OK).all() and (fast[:, L.STATUS] == L.OK).all()
    taken = np.isfinite(fast[:, L.TRIM_TIME])
    assert taken.sum() >= len(DESIGNS) - 1  # it takes nearly every such flight on
    assert np.all(fast[taken, L.TRIM_TIME] > fast[taken, L.LIFTOFF_TIME])
    diff = np.abs(fast[:, L.APOGEE] / full[:, L.APOGEE] - 1.0)
    assert diff.max() < 5e-3, diff
    # ... and takes a fraction of the steps
    assert fast[taken, L.STEPS].sum() < 0.5 * full[taken, L.STEPS].sum()


def test_a_pitch_mode_slower_than_the_frequency_threshold_is_taken_on_where_it_follows():
    params, bank = predicted_rows(SLOW)
    column = DERIVED.index("pitch_frequency")
    for prm in params:  # the 6-DOF's pitch frequency stays below the threshold throughout
        _, (t, _, y, _, phase) = fly_recorded(prm, bank, FULL)
        assert np.nanmax(derived(t, y, phase, prm, bank)[:, column]) < trim.SETTLED_FREQUENCY
    full = run_kernel(params, bank, FULL)
    fast = run_kernel(params, bank, FAST)
    assert (full[:, L.STATUS] == L.OK).all() and (fast[:, L.STATUS] == L.OK).all()
    assert np.isfinite(fast[:, L.TRIM_TIME]).all()
    diff = np.abs(fast[:, L.APOGEE] / full[:, L.APOGEE] - 1.0)
    assert diff.max() < 5e-3, diff
    assert fast[:, L.STEPS].sum() < 0.5 * full[:, L.STEPS].sum()


@settings(max_examples=200, deadline=None)
@given(omega=st.floats(0.0, 20.0), speed=st.floats(0.0, 2000.0), along=st.floats(-500.0, 500.0),
       more=st.floats(1.0, 10.0))
def test_following_the_velocity_holds_for_a_stiffer_pitch_mode_and_a_faster_flight(
        omega, speed, along, more):
    g = 9.81
    if trim.follows(omega, speed, along, g):
        assert trim.follows(omega * more, speed, along, g)
        assert trim.follows(omega, speed * more, along, g)
        assert trim.follows(omega, speed, along / more, g)
    assert trim.follows(trim.SETTLED_FREQUENCY * more * 1.001, speed, along, g)
    assert not trim.follows(0.0, speed, along, g)  # no restoring moment: nothing to follow


def test_a_slow_pitch_mode_follows_a_fast_coast_and_not_a_slow_one():
    # Coasting at 3 rad/s, drag decelerating 10 m/s^2: at 300 m/s the velocity's turn rate
    # changes at (10 + 2 g) / 300 = 0.099 /s, 3.3 % of the pitch frequency; at 50 m/s 20 %.
    g = 9.81
    assert trim.follows(3.0, 300.0, -10.0, g)
    assert not trim.follows(3.0, 50.0, -10.0, g)
    # Burning at 5 g, 100 m/s: (49 + 2 g) / 100 = 0.69 /s, 11 % of 6 rad/s; at 20 g the
    # threshold of 7 rad/s (2.16 /s, 31 % of it) decides.
    assert not trim.follows(6.0, 100.0, 49.0, g)
    assert not trim.follows(6.9, 100.0, 196.0, g)
    assert trim.follows(7.1, 100.0, 196.0, g)


def test_the_full_6dof_never_switches_and_the_paper_vehicle_never_trims():
    params, bank = predicted_rows()
    assert np.isnan(run_kernel(params, bank, FULL)[:, L.TRIM_TIME]).all()
    # Drag along the velocity, no normal-force slope: nothing to trim, the same bits.
    paper, pbank = Grid.build().params_at(thrust=np.array([10e3, 25e3]),
                                          burn_time=np.array([20.0, 6.0]),
                                          propellant_fraction=np.array([0.53, 0.3]))
    a, b = run_kernel(paper, pbank, FULL), run_kernel(paper, pbank, FAST)
    assert np.array_equal(a, b, equal_nan=True)


def test_flying_to_impact_the_fast_model_lands_where_the_6dof_does():
    # To impact (no canopy on these designs: a ballistic fall) the 6-DOF takes the body back
    # where it stops following its velocity, near the apogee, and the trimmed point mass once
    # more when it has settled on the way down. Measured: within 0.84 % of the range (11 m of
    # 1.36 km; 78 m of 72 km) at a seventh of the steps.
    params, bank = predicted_rows()
    full = run_kernel(params, bank, FULL.replace(until="impact"))
    fast = run_kernel(params, bank, FAST.replace(until="impact"))
    assert (full[:, L.STATUS] == L.OK).all() and (fast[:, L.STATUS] == L.OK).all()
    assert np.isfinite(fast[:, L.TRIM_TIME]).all()
    assert np.abs(fast[:, L.APOGEE] / full[:, L.APOGEE] - 1.0).max() < 5e-3
    distance = np.hypot(fast[:, L.IMPACT_NORTH] - full[:, L.IMPACT_NORTH],
                        fast[:, L.IMPACT_EAST] - full[:, L.IMPACT_EAST])
    reach = np.hypot(full[:, L.IMPACT_NORTH], full[:, L.IMPACT_EAST])
    assert (distance < 0.02 * reach).all(), distance / reach
    np.testing.assert_allclose(fast[:, L.IMPACT_SPEED], full[:, L.IMPACT_SPEED], rtol=0.01)
    assert fast[:, L.STEPS].sum() < 0.2 * full[:, L.STEPS].sum()


def test_under_a_canopy_the_fast_model_descends_as_the_6dof_does():
    # Deployed at the apogee, both descend as the same point mass: the landing differs only
    # by where the ascent left it.
    params, bank = predicted_rows(DESIGNS[:4])
    params[:, L.DROGUE_DRAG_AREA] = 1.5
    full = run_kernel(params, bank, FULL.replace(until="impact"))
    fast = run_kernel(params, bank, FAST.replace(until="impact"))
    assert (full[:, L.STATUS] == L.OK).all() and (fast[:, L.STATUS] == L.OK).all()
    assert np.isfinite(fast[:, L.TRIM_TIME]).all() and np.isfinite(fast[:, L.DEPLOY_TIME]).all()
    apart = np.hypot(fast[:, L.APOGEE_NORTH] - full[:, L.APOGEE_NORTH],
                     fast[:, L.APOGEE_EAST] - full[:, L.APOGEE_EAST])
    distance = np.hypot(fast[:, L.IMPACT_NORTH] - full[:, L.IMPACT_NORTH],
                        fast[:, L.IMPACT_EAST] - full[:, L.IMPACT_EAST])
    assert (distance < apart + 0.005 * full[:, L.APOGEE]).all()
    np.testing.assert_allclose(fast[:, L.IMPACT_TIME], full[:, L.IMPACT_TIME], rtol=0.01)


def test_a_misaligned_thrust_is_flown_in_the_6dof_to_burnout():
    params, bank = predicted_rows(DESIGNS[:4])
    aligned = run_kernel(params, bank, FAST)
    params[:, L.MISALIGNMENT] = np.radians(0.1)
    full = run_kernel(params, bank, FULL)
    fast = run_kernel(params, bank, FAST)
    assert (fast[:, L.STATUS] == L.OK).all()
    assert (aligned[:, L.TRIM_TIME] < aligned[:, L.BURNOUT_TIME]).any()  # earlier, aligned
    assert (fast[:, L.TRIM_TIME] >= fast[:, L.BURNOUT_TIME]).all()
    for column in (L.BURNOUT_TIME, L.BURNOUT_ALTITUDE, L.BURNOUT_SPEED):
        assert np.array_equal(fast[:, column], full[:, column], equal_nan=True)  # one 6-DOF
    assert np.abs(fast[:, L.APOGEE] / full[:, L.APOGEE] - 1.0).max() < 5e-3


def test_the_domain_records_the_model_of_each_design_and_its_check():
    ds = design_domain(thrust=[10e3, 20e3], burn_time=[8.0, 20.0], propellant_fraction=[0.5],
                       aerodynamics_source="predicted")
    assert ds.attrs["solver_model"] == "fast"
    assert np.isfinite(ds.trim_time.values).all()
    assert ds.trim_time.attrs["units"] == "s"
    assert ds.attrs["fast_model_check_trimmed"] >= 1
    assert ds.attrs["fast_model_check_worst_difference"] < 5e-3
    full = design_domain(thrust=[10e3, 20e3], burn_time=[8.0, 20.0], propellant_fraction=[0.5],
                         aerodynamics_source="predicted", options=FULL)
    assert full.attrs["solver_model"] == "6dof"
    assert np.isnan(full.trim_time.values).all()
    assert "fast_model_check_worst_difference" not in full.attrs
    diff = np.abs(ds.apogee / full.apogee - 1.0)
    assert float(diff.max()) < 5e-3


def test_the_design_method_answer_is_flown_in_the_full_6dof():
    solution = design_for_altitude(30e3, thrust=10e3, burn_time=20.0, options=FAST,
                                   aerodynamics_source="predicted")
    assert solution.options.model == "6dof"


def test_a_bad_model_is_named():
    from apogee.errors import InputError

    with pytest.raises(InputError, match="model"):
        SolverOptions(model="3dof")
