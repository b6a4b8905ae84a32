"""What ``apogee optimal-thrust`` reports: the comparison and the check by flight as a dict
with units in its keys, and as a few readable lines."""

from __future__ import annotations

import math

from apogee.constants import STANDARD_GRAVITY

_LIMIT_KEYS = {"max_dynamic_pressure": "max_dynamic_pressure_pa",
               "max_acceleration": "max_acceleration_m_s2", "max_mach": "max_mach",
               "max_thrust": "max_thrust_n"}


def _broken_percent(broken: dict) -> dict:
    """{limit key: excess [%]}."""
    return {_LIMIT_KEYS[k]: 100.0 * v for k, v in broken.items()}


def limit_text(name: str, bound: float) -> str:
    """A limit as the output writes it: ``q <= 60 kPa``."""
    return {"max_dynamic_pressure": f"q <= {bound / 1e3:.4g} kPa",
            "max_acceleration": f"acceleration <= {bound / STANDARD_GRAVITY:.3g} g",
            "max_mach": f"Mach <= {bound:g}", "max_thrust": f"T <= {bound / 1e3:.4g} kN"}[name]


def excess_text(excess: float) -> str:
    """A relative excess [1] as a percentage that never reads as zero: ``0.27 %``, and two
    significant figures below 0.01 % (``0.0031 %``: a programme flown on its limit passes it
    by the collocation's tolerance between its points)."""
    percent = 100.0 * excess
    return f"{percent:.2f} %" if percent >= 0.01 else f"{percent:.2g} %"


def signed_percent(fraction: float, digits: int = 3) -> str:
    """``+0.123 %`` of a fraction [1], with no negative zero (``-0.000 %``)."""
    return f"{round(100.0 * fraction, digits) + 0.0:+.{digits}f} %"


def broken_text(broken: dict, bounds: dict) -> str:
    """``breaks q <= 60 kPa by 0.27 %`` (or ``keeps the limits``)."""
    if not broken:
        return "keeps the limits"
    return "breaks " + ", ".join(f"{limit_text(n, bounds[n])} by {excess_text(v)}"
                                 for n, v in broken.items())


def to_dict(comparison, check=None, shape=None) -> dict:
    """JSON-ready figures (SI, units in the keys; None where a figure does not exist)."""
    opt = comparison.optimal
    p = opt.problem
    best = comparison.best_constant
    design = comparison.design
    maxima = opt.maxima()
    out = {
        "optimal_apogee_m": opt.apogee,
        "best_constant_apogee_m": best.apogee if best else None,
        "best_constant_thrust_n": best.thrust if best else None,
        "best_constant_burn_time_s": best.burn_time if best else None,
        "best_constant_bound_by": best.bound_by if best else None,
        "best_constant_reason": comparison.best_constant_reason or None,
        "design_apogee_m": design.apogee if design else None,
        "design_thrust_n": p.design_thrust if math.isfinite(p.design_thrust) else None,
        "design_burn_time_s": p.design_burn_time if math.isfinite(p.design_burn_time)
        else None,
        "design_keeps_limits": comparison.design_keeps_limits if design else None,
        "design_limits_broken_percent": _broken_percent(comparison.design_broken_limits)
        if design else None,
        "gain_percent": comparison.gain_percent,
        "design_fraction_of_optimal": (design.apogee / opt.apogee) if design else None,
        "flown_apogee_m": check.apogee if check else None,
        "flown_apogee_error": check.apogee_error if check else None,
        "flown_max_q_pa": check.max_dynamic_pressure if check else None,
        "flown_max_acceleration_m_s2": check.max_acceleration if check else None,
        "flown_max_mach": check.max_mach if check else None,
        "flown_keeps_limits": not check.broken_limits if check else None,
        "flown_limits_broken_percent": _broken_percent(check.broken_limits) if check else None,
        "arcs": [a.to_dict() for a in opt.arcs],
        "burnout_time_s": opt.programme.burnout_time,
        "rail_exit_time_s": opt.rail_time,
        "rail_thrust_n": p.rail_thrust if opt.rail_time > 0 else None,
        "time_to_apogee_s": opt.programme.final_time,
        "max_thrust_n": p.max_thrust,
        "optimal_max_q_pa": maxima["max_dynamic_pressure"],
        "optimal_max_acceleration_m_s2": maxima["max_acceleration"],
        "optimal_max_mach": maxima["max_mach"],
        "limits": {_LIMIT_KEYS[k]: v for k, v in p.limits.items()},
        "model": "vertical" if p.vertical else "pitch_plane",
        "atmosphere": "day" if p.day_air else "standard",
        "earth": "wgs84" if p.round_earth else "flat",
        "propellant_mass_kg": p.propellant_mass,
        "dry_mass_kg": p.dry_mass,
        "isp_s": p.isp,
        "solver_status": opt.programme.status,
        "solver_iterations": opt.programme.iterations,
        "solve_time_s": opt.programme.seconds,
        "switches_refined": opt.programme.refined,
    }
    keys = ("shape", "shape_thrust_n", "shape_burn_time_s", "shape_rms_error",
            "shape_apogee_m", "shape_max_q_pa", "shape_max_acceleration_m_s2",
            "shape_keeps_limits")
    out.update(shape.to_dict() if shape is not None else dict.fromkeys(keys))
    return out


AIR = {True: "the day's", False: "the standard"}


def _km(x) -> str:
    return f"{x / 1e3:.3f} km"


def format_text(comparison, check=None, shape=None) -> str:
    """The comparison as readable lines."""
    opt = comparison.optimal
    p = opt.problem
    lines = [f"Rocket    propellant {p.propellant_mass:.1f} kg, dry {p.dry_mass:.1f} kg, Isp "
             f"{p.isp:g} s; {'vertical' if p.vertical else f'{p.elevation:g} deg'} launch; "
             f"0 <= T <= {p.max_thrust / 1e3:.4g} kN; "
             f"{AIR[p.day_air]} atmosphere, "
             f"{'the rotating WGS84 Earth' if p.round_earth else 'the flat Earth'}"]
    limits = [limit_text(name, bound) for name, bound in p.limits.items()]
    bounds = {**p.limits, "max_thrust": p.max_thrust}
    lines.append("Limits    " + (", ".join(limits) if limits else "none on the path"))
    lines.append(f"Optimal   apogee {_km(opt.apogee)} at {opt.programme.final_time:.1f} s, "
                 f"burnout {opt.programme.burnout_time:.2f} s "
                 f"({opt.programme.status}, {opt.programme.seconds:.2f} s)")
    if opt.rail_time > 0:
        lines.append(f"  {0.0:8.2f} - {opt.rail_time:8.2f} s  on the rail at "
                     f"{p.rail_thrust / 1e3:.4g} kN (the programme starts at rail exit)")
    for arc in opt.arcs:
        kind = {"full": "full thrust", "coast": "coast", "singular": "singular (throttled)",
                "max_dynamic_pressure": "riding the q limit",
                "max_acceleration": "riding the acceleration limit",
                "max_mach": "riding the Mach limit"}[arc.kind]
        lines.append(f"  {arc.start:8.2f} - {arc.end:8.2f} s  {kind}")
    best = comparison.best_constant
    if best is not None:
        lines.append(f"Constant  best within the limits: {_km(best.apogee)} at "
                     f"{best.thrust / 1e3:.4g} kN for {best.burn_time:.2f} s (bound by "
                     f"{best.bound_by}); the optimum gains {comparison.gain_percent:.2f} %")
    else:
        lines.append(f"Constant  none keeps the limits: {comparison.best_constant_reason}")
    design = comparison.design
    if design is not None:
        keeps = broken_text(comparison.design_broken_limits, bounds)
        lines.append(f"Design    its constant thrust {p.design_thrust / 1e3:.4g} kN for "
                     f"{p.design_burn_time:.2f} s: {_km(design.apogee)} ({keeps}), "
                     f"{100 * design.apogee / opt.apogee:.1f} % of the optimum")
    if check is not None:
        flown = [f"apogee {_km(check.apogee)} ({signed_percent(check.apogee_error)})",
                 f"max q {check.max_dynamic_pressure / 1e3:.2f} kPa",
                 f"acceleration {check.max_acceleration / STANDARD_GRAVITY:.2f} g"]
        lines.append("Flown     the optimal curve by the 6-DOF kernel: " + ", ".join(flown) +
                     f" ({broken_text(check.broken_limits, bounds)})")
    if shape is not None:
        keeps = "keeps" if shape.keeps_limits else "breaks"
        lines.append(f"Shape     best buildable: {shape.spec} at {shape.mean_thrust / 1e3:.4g} kN "
                     f"mean for {shape.burn_time:.2f} s: {_km(shape.apogee)} flown ({keeps} "
                     f"the limits), {100 * shape.apogee / opt.apogee:.1f} % of the optimum")
    return "\n".join(lines)
