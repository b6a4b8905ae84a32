"""Properties of the optimal programme (hypothesis; few examples: each solve takes seconds).

Vertical flights of the paper's vehicle over its design ranges, with a dynamic-pressure limit:
* the optimum is never below the best constant thrust under the same limits;
* with no binding limit and T_max at the design's thrust the optimum is never below the
  design's own full-thrust burn, and where it is that burn (full thrust, then a coast) its
  gain is within the solver's tolerance of 0; without drag it always is that burn (the
  gravity loss is least at the hardest burn). With drag it need not be, even when the best
  constant thrust is T_max itself: hypothesis found, vertically, Design(5 kN, 24 s, 0.375)
  (C_d 0.35: 20.17 km at constant T_max, 20.88 km by Goddard's full - singular - coast,
  +3.52 %) and Design(12.74 kN, 11 s, 0.5) with C_d 0.0168 (full - singular - coast too):
  once the rocket is fast, throttling beats any constant burn;
* tightening a limit never raises the optimum.
"""

from __future__ import annotations

import os

import pytest
from hypothesis import HealthCheck, Phase, given, note, settings
from hypothesis import strategies as st

pytest.importorskip("casadi")

from apogee.inputs.design import Design  # noqa: E402
from apogee.optimal import best_constant, from_rocket, optimal_thrust  # noqa: E402

SCALE = float(os.environ.get("APOGEE_PROPERTY_SCALE", "1"))
# no shrinking: a failing solve would be repeated for minutes; the failing example is printed
FEW = settings(max_examples=max(1, int(4 * SCALE)), deadline=None,
               phases=[Phase.explicit, Phase.reuse, Phase.generate],
               suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
#: The collocation's own error on these flights, relative: the refined solutions agree with
#: an independent integration to 2e-5 (tests/test_optimal_nucleus.py).
SOLVER = 3e-5

designs = st.builds(lambda thrust, burn, zeta: Design(thrust, burn, zeta, elevation=90.0),
                    st.floats(5e3, 30e3), st.floats(10.0, 45.0), st.floats(0.3, 0.65))
q_limits = st.floats(30e3, 150e3)


@FEW
@given(design=designs, q=q_limits)
def test_the_optimum_is_never_below_the_best_constant(design, q):
    problem = from_rocket(design, max_dynamic_pressure=q)
    optimal = optimal_thrust(problem)
    try:
        best = best_constant(problem)
    except ValueError:
        return  # no constant thrust keeps the limit: nothing to compare with
    note(f"optimal {optimal.apogee:.1f} m, best constant {best.apogee:.1f} m at "
         f"{best.thrust:.0f} N")
    assert optimal.programme.success
    assert optimal.apogee >= best.apogee * (1.0 - SOLVER)


@FEW
@given(design=designs)
def test_without_drag_and_design_thrust_as_max_the_optimum_is_full_thrust(design):
    problem = from_rocket(design.replace(drag_coefficient=0.0), max_thrust=design.thrust)
    best = best_constant(problem)
    optimal = optimal_thrust(problem)
    note(f"arcs {[(a.kind, round(a.end, 2)) for a in optimal.arcs]}, best {best.bound_by}")
    assert best.bound_by == "max_thrust"
    assert [a.kind for a in optimal.arcs] == ["full", "coast"]
    assert optimal.programme.burnout_time == pytest.approx(design.burn_time, rel=1e-6)
    assert abs(optimal.apogee / best.apogee - 1.0) < SOLVER


@FEW
@given(design=designs)
def test_with_the_papers_drag_the_optimum_is_never_below_the_full_burn(design):
    problem = from_rocket(design, max_thrust=design.thrust)
    best = best_constant(problem)
    optimal = optimal_thrust(problem)
    note(f"arcs {[(a.kind, round(a.end, 2)) for a in optimal.arcs]}, best {best.bound_by}")
    assert optimal.apogee >= best.apogee * (1.0 - SOLVER)
    if [a.kind for a in optimal.arcs] == ["full", "coast"]:
        assert abs(optimal.apogee / best.apogee - 1.0) < SOLVER


@FEW
@given(design=designs, q=q_limits, tighter=st.floats(0.5, 0.95))
def test_tightening_a_limit_never_raises_the_optimum(design, q, tighter):
    loose = optimal_thrust(from_rocket(design, max_dynamic_pressure=q))
    tight = optimal_thrust(from_rocket(design, max_dynamic_pressure=q * tighter))
    note(f"{loose.apogee:.1f} m at {q:.0f} Pa, {tight.apogee:.1f} m at {q * tighter:.0f} Pa")
    assert tight.apogee <= loose.apogee * (1.0 + SOLVER)


@settings(max_examples=200, deadline=None)
@given(excess=st.floats(1e-12, 10.0), error=st.floats(-1e-5, 1e-5))
def test_a_limit_passed_never_reads_as_zero_and_no_error_as_minus_zero(excess, error):
    """A flown programme on its limit passes it by the collocation's tolerance between its
    points (1.7e-5 of 60 kPa on HEROS 3): the text says by how much, never "by 0.00 %"; an
    apogee error that rounds to zero is "+0.000 %", never "-0.000 %"."""
    from apogee.optimal.summary import broken_text, excess_text, signed_percent

    text = excess_text(excess)
    assert float(text.split()[0]) > 0.0
    assert float(text.split()[0]) == pytest.approx(100 * excess, rel=0.05 if excess < 1e-4
                                                   else 0.01 / (100 * excess) + 1e-9)
    assert "by 0.00 %" not in broken_text({"max_dynamic_pressure": excess},
                                          {"max_dynamic_pressure": 60e3})
    assert not signed_percent(error).startswith("-0.000")
    assert float(signed_percent(error)[:-2]) == pytest.approx(100 * error, abs=5e-4)
