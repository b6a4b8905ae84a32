"""``apogee simulate``: fly one rocket and print its summary."""

from __future__ import annotations

import math
import warnings

from apogee.cli.common import add_solver_options, print_json, solver_options, warnings_to_stderr
from apogee.cli.options import (SCALAR_HINT, THREE_VARIABLES, add_design_options,
                                add_rocket_argument, build_rocket, typed)
from apogee.cli.paths import map_paths, output_path
from apogee.errors import InputError
from apogee.geodesy import latlon_text
from apogee.io.atomic import save_figure, write_text
from apogee.text import printable
from apogee.units import parse_quantity

G0 = 9.80665  # [m/s^2], for accelerations in g


def add_parser(sub) -> None:
    p = sub.add_parser("simulate",
                       description="Fly one rocket and print apogee, burnout, maxima and, "
                       "flying to impact, where it comes down. The rocket is a rocket file, "
                       "or the paper's vehicle: apogee simulate --thrust 10kN --burn-time 20s "
                       "--propellant-fraction 0.53. Options override the file.")
    add_rocket_argument(p)
    add_design_options(p)
    s = p.add_argument_group("simulation and output")
    add_solver_options(s, until=True, model="6dof")
    s.add_argument("--output-step", default="0.1 s", help="time-series spacing (default 0.1 s)")
    s.add_argument("--output", help="write the time series: traj.csv or traj.nc")
    s.add_argument("--plot", help="write a PNG of the flight")
    s.add_argument("--kml", help="write the flight for Google Earth: flight.kml (needs the "
                   "pad's --latitude and --longitude)")
    s.add_argument("--geojson", help="write the flight for QGIS: flight.geojson")
    s.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    f = p.add_argument_group("heating and structural loads (a rocket with a [geometry])")
    f.add_argument("--gust", help="a sharp-edged design gust normal to the flight path, applied "
                   "at the time it loads most, e.g. '15 m/s' (default none)")
    f.add_argument("--factor-of-safety", default="1.5", help="on the structural loads "
                   "(default 1.5)")
    s.add_argument("--overwrite", action="store_true", help="replace existing output files")
    p.set_defaults(run=run)


def run(args) -> int:
    for o in THREE_VARIABLES:
        text = typed(args, o)
        if text is not None and (":" in text or "," in text):
            raise InputError(o.name, text, SCALAR_HINT)
    output = output_path(args.output, option="--output", suffixes=(".csv", ".nc"),
                         overwrite=args.overwrite) if args.output else None
    plot = output_path(args.plot, option="--plot", suffixes=(".png",),
                       overwrite=args.overwrite) if args.plot else None
    maps = map_paths(args)
    step = parse_quantity(args.output_step, "s", name="--output-step")
    if not step > 0:
        raise InputError("--output-step", args.output_step, "a positive time, e.g. '0.1 s'")
    options = solver_options(args)
    with warnings_to_stderr("simulate"):
        rocket = build_rocket(args)
    if maps:
        from apogee.report.geofiles import Pad, flight_geojson, flight_kml

        Pad(rocket.launch)  # refuse a rocket with no place on the map before flying it
    from apogee.simulation.simulate import simulate

    checks = _survival_options(args, rocket)
    try:
        result = simulate(rocket, options=options, output_step=step,
                          timeseries=bool(output or plot or maps or checks is not None))
    except InputError as exc:
        if exc.parameter == "output_step":
            raise InputError("--output-step", args.output_step, exc.expected) from None
        raise
    from apogee.aero.flutter import FlutterWarning, flutter_verdict

    limit = flutter_margin_limit(args)
    verdict = flutter_verdict(result.summary.min_flutter_margin, limit)
    if verdict:
        with warnings_to_stderr("simulate"):
            warnings.warn(verdict, FlutterWarning, stacklevel=1)
    survival = _survival(result, checks)
    if survival is not None:
        from apogee.analysis.survival import with_series

        result = with_series(result, survival)
    if output:
        result.save(output)
    if plot:
        from apogee.report.plotting import trajectory_figure

        save_figure(trajectory_figure(result), plot, dpi=120)
    if "kml" in maps:
        write_text(maps["kml"], flight_kml(result))
    if "geojson" in maps:
        write_text(maps["geojson"], flight_geojson(result))
    if args.json:
        out = result.summary.to_dict()
        out.update(survival.to_dict() if survival is not None else _no_survival())
        day = getattr(result.rocket, "atmosphere", None)
        if day is not None:
            out["atmosphere"] = day.summary()
        print_json(out)
    else:
        print(format_summary(result, flutter_limit=limit))
        if survival is not None:
            print(format_survival(survival))
        for path in (output, plot, *maps.values()):
            if path:
                print(f"  wrote {path}")
    return 0


def _survival_options(args, rocket):
    """``(factor of safety, gust [m/s] or None)`` for a rocket with a geometry, else None
    (refusing the options that need one)."""
    from apogee.analysis.survival import DEFAULT_FACTOR_OF_SAFETY

    gust = parse_quantity(args.gust, "m/s", name="--gust") if args.gust else None
    fos = parse_quantity(args.factor_of_safety, "", name="--factor-of-safety")
    if not 1.0 <= fos <= 10.0:
        raise InputError("--factor-of-safety", args.factor_of_safety, "a number in [1, 10]")
    if gust is not None and not 0.0 < gust <= 200.0:
        raise InputError("--gust", args.gust, "a speed in (0, 200] m/s")
    if getattr(rocket, "geometry", None) is None:
        if gust is not None or fos != DEFAULT_FACTOR_OF_SAFETY:
            raise InputError("--gust" if gust is not None else "--factor-of-safety",
                             args.gust or args.factor_of_safety, "a rocket with a [geometry] "
                             "(the loads need its shape)")
        return None
    return fos, gust


def _survival(result, checks):
    if checks is None or result.trajectory is None:
        return None
    from apogee.analysis.survival import assess

    return assess(result, factor_of_safety=checks[0], gust=checks[1])


def _no_survival() -> dict:
    from apogee.analysis.survival import JSON_KEYS

    return {**{k: None for k in JSON_KEYS},
            "survival_notes": ["heating and loads: the rocket has no [geometry] (its shape, "
                               "materials and wall thicknesses)"]}


def format_survival(survival) -> str:
    """The heating and loads as a few lines, each figure beside its limit."""
    f, lim = survival.figures, survival.limits

    def temp(key, limit):
        if f[key] is None:
            return "n/a"
        text = f"{f[key]:.0f} K"
        return text + (f" (limit {lim[limit]:.0f} K)" if lim.get(limit) is not None else "")

    lines = []
    flux = f["max_stagnation_heat_flux_w_m2"]
    skins = ", ".join(f"{label} "
                      + temp(f"max_{key}_temperature_k", f"{part}_max_service_temperature_k")
                      for label, key, part in (("nose skin", "nose_wall", "nose"),
                                               ("fin leading edge", "fin_leading_edge", "fin"),
                                               ("body skin", "body_wall", "body")))
    lines.append("Heating   stagnation point " + (f"{flux / 1e3:.0f} kW/m^2" if flux is not None
                                                  else "n/a (sharp tip)") + "; " + skins)
    margin = f["min_structural_margin"]
    lines.append(f"Loads     q alpha {f['max_q_alpha_pa_rad'] / 1e3:.2f} kPa rad, axial "
                 f"{f['max_axial_load_n'] / 1e3:.2f} kN, bending "
                 f"{f['max_bending_moment_n_m']:.0f} N m at {f['max_bending_moment_station_m']:.2f}"
                 f" m ({f['max_bending_moment_time_s']:.1f} s); least margin "
                 + (f"{margin:.2f} at {f['min_structural_margin_station_m']:.2f} m "
                    f"(factor of safety {lim['factor_of_safety']:g}, limit 1)"
                    if margin is not None else "n/a (no wall material)"))
    if "gust_speed_m_s" in lim:
        g_margin = f.get("gust_min_structural_margin")
        lines.append(f"Gust      {lim['gust_speed_m_s']:g} m/s at {lim['gust_time_s']:.1f} s "
                     f"(Mach {lim['gust_mach']:.2f}): q alpha "
                     f"{f['gust_max_q_alpha_pa_rad'] / 1e3:.2f} kPa rad, bending "
                     f"{f['gust_max_bending_moment_n_m']:.0f} N m, least margin "
                     + (f"{g_margin:.2f}" if g_margin is not None else "n/a"))
    lines.append("Survives  " + survival.verdict())
    for note in survival.notes:
        lines.append(f"          (note: {note})")
    return "\n".join(lines)


def _rocket_line(result) -> list[str]:
    d, s, r = result.design, result.summary, result.rocket
    if d is not None:
        head = (f"Design    thrust {d.thrust / 1e3:g} kN, burn time {d.burn_time:g} s, "
                f"propellant fraction {d.propellant_fraction:g}, Isp {d.isp:g} s")
        if d.thrust_shape != "constant":
            head += f", shape {d.thrust_shape}"
    else:
        m = r.motor
        head = (f"Rocket    {printable(r.name) or 'rocket'}: motor {m.total_impulse:,.0f} N s over "
                f"{m.flown_burn_time:.2f} s (mean {m.flown_thrust:,.0f} N, peak "
                f"{m.peak_thrust:,.0f} N, Isp {m.flown_isp:.0f} s)")
    thrust = f"Thrust    {r.motor.thrust_note(r.launch.site_altitude)}"
    return [head, thrust, f"Vehicle   lift-off mass {s.liftoff_mass:.1f} kg (propellant "
            f"{s.propellant_mass:.1f} kg, dry {s.dry_mass:.1f} kg), mass flow "
            f"{s.mass_flow:.3f} kg/s, diameter {s.diameter:.3f} m, T/W {s.thrust_to_weight:.2f} "
            f"at ignition (peak {s.max_thrust_to_weight:.2f})"]


def _altitude(x: float) -> str:
    return f"{x / 1e3:.3f} km" if abs(x) >= 1e3 else f"{x:.1f} m"


def flutter_margin_limit(args) -> float:
    """The least flutter margin the flight is judged by: the rocket file's ``[limits]``
    ``min_flutter_margin``, or the design method's default."""
    from apogee.inputs.limits import DEFAULT_MIN_FLUTTER_MARGIN

    if not getattr(args, "rocket", None):
        return DEFAULT_MIN_FLUTTER_MARGIN
    from apogee.cli.paths import input_path
    from apogee.io.rocket_file import read_rocket_config, value_of

    config = read_rocket_config(input_path(args.rocket, option="ROCKET.toml",
                                           what="a rocket file"))
    return value_of(config, "limits", "min_flutter_margin", DEFAULT_MIN_FLUTTER_MARGIN)


def format_summary(result, flutter_limit: float | None = None) -> str:
    """The summary as a few readable lines; an apogee only where the flight reached one; the
    flutter margin judged by ``flutter_limit`` [1] (default the design method's)."""
    s = result.summary
    lines = _rocket_line(result)
    site = f" ({s.apogee_asl / 1e3:.3f} km above sea level)" if s.site_altitude else ""
    if s.status != "no_liftoff" and s.apogee == s.apogee:  # found, whatever came after
        lines.append(f"Apogee    {_altitude(s.apogee)} at {s.time_to_apogee:.1f} s, "
                     f"{s.downrange_at_apogee / 1e3:.2f} km downrange{site}")
    elif s.status != "no_liftoff":
        lines.append(f"Highest   {_altitude(s.max_altitude)} reached before the flight ended "
                     f"({s.status}): no apogee")
    if s.status != "no_liftoff":
        if s.liftoff_time > 0.005:
            lines.append(f"Lift-off  {s.liftoff_time:.2f} s after ignition (held until the "
                         "thrust lifts it)")
        if s.rail_exit_speed == s.rail_exit_speed:
            lines.append(f"Rail exit {s.rail_exit_time:.2f} s at {s.rail_exit_speed:.1f} m/s")
        if s.burnout_time == s.burnout_time:
            lines.append(f"Burnout   {s.burnout_time:.1f} s at {s.burnout_altitude / 1e3:.3f} "
                         f"km, {s.burnout_speed:.1f} m/s")
        lines.append(f"Maxima    speed {s.max_speed:.1f} m/s, Mach {s.max_mach:.2f}, dynamic "
                     f"pressure {s.max_dynamic_pressure / 1e3:.1f} kPa, acceleration "
                     f"{s.max_acceleration:.1f} m/s^2 ({s.max_acceleration / G0:.1f} g)")
        if s.deploy_time == s.deploy_time:
            recovery = getattr(result.rocket, "recovery", None)
            at_once = recovery is not None and recovery.main_drag_area > 0 \
                and recovery.drogue_drag_area > 0 and recovery.main_altitude >= s.deploy_altitude
            lines.append(f"Recovery  deployed at {s.deploy_time:.1f} s, "
                         f"{s.deploy_altitude / 1e3:.3f} km" + (
                             f"; the main opened with the drogue: its main_altitude "
                             f"{recovery.main_altitude:.0f} m is above the deployment"
                             if at_once else ""))
        if s.impact_time == s.impact_time:
            what = "recovered" if s.deploy_time == s.deploy_time else "ballistic"
            lines.append(f"Impact    {s.impact_time:.1f} s, {s.impact_range / 1e3:.2f} km at "
                         f"{s.impact_bearing:.0f} deg ({s.impact_north / 1e3:+z.2f} km N, "
                         f"{s.impact_east / 1e3:+z.2f} km E), {s.impact_speed:.1f} m/s ({what})")
        if s.motor_section_impact_time == s.motor_section_impact_time:
            lines.append(f"Section   motor section {s.motor_section_impact_time:.1f} s, "
                         f"{s.motor_section_impact_range / 1e3:.2f} km at "
                         f"{s.motor_section_impact_bearing:.0f} deg, {s.motor_section_impact_speed:.1f} m/s")
    lines.extend(_earth_lines(result))
    day = getattr(result.rocket, "atmosphere", None)
    if day is not None:
        lines.append(f"Air       {day.summary()}")
    if math.isfinite(s.min_static_margin):
        lines.append(f"Stability {s.liftoff_static_margin:.2f} cal at lift-off, least "
                     f"{s.min_static_margin:.2f} cal at {s.min_static_margin_time:.1f} s "
                     f"(Mach {s.min_static_margin_mach:.2f})")
    lines.extend(flutter_lines(s, flutter_limit))
    lines.extend(_roll_lines(s))
    if math.isfinite(s.trim_time):
        lines.append(f"Model     fast: the full 6-DOF to {s.trim_time:.2f} s, a trimmed point "
                     "mass after" + ("; the 6-DOF again from where the body stops following "
                                     "its velocity over the apogee, trimmed once settled"
                                     if math.isfinite(s.impact_time) else ""))
    lines.append(f"Status    {s.status}: {s.reason}")
    return "\n".join(lines)


def _roll_lines(s) -> list[str]:
    """The largest roll rate and the roll-pitch resonance, for a rocket that rolls."""
    if not (s.max_roll_rate > 1e-3 or math.isfinite(s.roll_resonance_time)):
        return []
    line = (f"Roll      largest roll rate {s.max_roll_rate:.2f} rad/s "
            f"({s.max_roll_rate / (2.0 * math.pi):.2f} rev/s) to apogee; ")
    if math.isfinite(s.roll_resonance_time):
        line += (f"roll-pitch resonance: the roll rate crosses the pitch frequency at "
                 f"{s.roll_resonance_time:.2f} s (Mach {s.roll_resonance_mach:.2f}), within 10 % "
                 f"of it for {s.roll_resonance_duration:.2f} s")
    else:
        line += "no roll-pitch resonance (the roll rate never crosses the pitch frequency)"
    return [line]


def flutter_lines(s, limit: float | None) -> list[str]:
    """The least flutter margin, where it is, and what the limit says of it."""
    if not math.isfinite(s.min_flutter_margin):
        return []
    from apogee.aero.flutter import flutter_verdict
    from apogee.inputs.limits import DEFAULT_MIN_FLUTTER_MARGIN

    limit = DEFAULT_MIN_FLUTTER_MARGIN if limit is None else limit
    lines = [f"Flutter   least margin {s.min_flutter_margin:.2f} (flutter speed / airspeed, "
             f"NACA TN 4197) at the largest dynamic pressure, {s.max_dynamic_pressure_time:.1f}"
             f" s (Mach {s.max_dynamic_pressure_mach:.2f})"]
    verdict = flutter_verdict(s.min_flutter_margin, limit)
    if verdict:
        lines.append(f"WARNING   {verdict}")
    elif limit > 0:
        lines.append(f"          above the limit {limit:.2f}")
    return lines


def _earth_lines(result) -> list[str]:
    """The Earth flown and, with the pad's position, the apogee and impact on the map."""
    s, launch = result.summary, result.rocket.launch
    if launch.site is None:
        return []
    gravity = ("WGS84 normal gravity" if launch.normal_gravity else "constant gravity"
               if launch.gravity_model == "constant" else "inverse-square gravity")
    earth = launch.earth
    rotating = ", rotating and round" if earth == "wgs84" else " (not rotating)"
    lines = [f"Earth     {earth}{rotating}, pad at {latlon_text(*launch.site)}, {gravity} "
             f"{launch.gravity:.5f} m/s^2 at the pad"]
    if s.apogee_latitude == s.apogee_latitude:
        lines.append(f"          apogee over {latlon_text(s.apogee_latitude, s.apogee_longitude)}")
    if s.impact_latitude == s.impact_latitude:
        lines.append(f"          impact at {latlon_text(s.impact_latitude, s.impact_longitude)}")
    return lines
