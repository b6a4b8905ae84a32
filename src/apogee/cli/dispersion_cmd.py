"""``apogee dispersion``: a Monte Carlo dispersion of a rocket, where it comes down."""

from __future__ import annotations

import contextlib
import sys

from apogee.cli.common import add_solver_options, print_json, solver_options, warnings_to_stderr
from apogee.cli.domain_cmd import store_paths, whole_number, write_netcdf
from apogee.cli.options import add_design_options, add_rocket_argument, build_rocket
from apogee.cli.paths import map_paths, output_path
from apogee.errors import InputError
from apogee.geodesy import latlon_text
from apogee.io.atomic import save_figure, write_text
from apogee.io.lock import locked
from apogee.units import parse_quantity


def add_parser(sub) -> None:
    p = sub.add_parser("dispersion",
                       description="Fly Monte Carlo members of a rocket (a rocket "
                       "file or the paper's vehicle), to impact, with its uncertainties (the "
                       "file's [dispersion] table, --disperse, or typical values), and print "
                       "the apogee statistics and, per falling body, the mean impact point, "
                       "its spread, dispersion ellipses and CEP. Member i is drawn from "
                       "(seed, i): the same members however the run is chunked, resumed or "
                       "spread over Dask.")
    add_rocket_argument(p)
    add_design_options(p)
    m = p.add_argument_group("Monte Carlo")
    m.add_argument("--members", default="1000", help="members (default 1000)")
    m.add_argument("--seed", default="0", help="seed of the draws (default 0)")
    m.add_argument("--disperse", action="append", default=[], metavar="KEY=VALUE",
                   help="an uncertainty: one sigma ('thrust=2 %%', 'elevation=0.5 deg') or a "
                   "uniform range ('heading=uniform ±2 deg'); keys: thrust, burn_time, isp, "
                   "dry_mass, drag_coefficient, normal_force_slope, elevation, heading, "
                   "thrust_misalignment, wind_speed, wind_direction; repeatable")
    m.add_argument("--disperse-weather", choices=("grid", "times", "both", "ensemble"),
                   help="with an ERA5 --atmosphere: each member flies, drawn uniformly, the "
                   "site's profile or that of a grid point around it (grid), of the file's "
                   "hour before or after (times), either (both), or an ensemble member")
    m.add_argument("--probabilities", default="0.5,0.9,0.9973",
                   help="probabilities of the dispersion ellipses (default 0.5,0.9,0.9973)")
    m.add_argument("--survival", action="store_true",
                   help="also the probability of breaking each heating and loads limit (a "
                   "rocket whose geometry gives its skins a material; each member flown once "
                   "more and assessed, about 0.5 s a member)")
    m.add_argument("--factor-of-safety", default="1.5",
                   help="the structural margin's factor of safety with --survival (default 1.5)")
    o = p.add_argument_group("run and output")
    add_solver_options(o, until=False, model="fast")
    o.add_argument("--output", help="the members: mc.nc (NetCDF) or mc.zarr")
    o.add_argument("--plot", help="landing map with impact points and ellipses (PNG)")
    o.add_argument("--histogram", help="apogee histogram (PNG)")
    o.add_argument("--kml", help="the pad, nominal and member impacts and the ellipses for "
                   "Google Earth (needs the pad's --latitude and --longitude): mc.kml")
    o.add_argument("--geojson", help="the same for QGIS (RFC 7946; needs the pad's --latitude "
                   "and --longitude): mc.geojson")
    o.add_argument("--json", action="store_true", help="print the statistics as one JSON object")
    o.add_argument("--workers", help="start a local Dask cluster of N workers")
    o.add_argument("--scheduler", help="address of a Dask scheduler, e.g. tcp://host:8786")
    o.add_argument("--chunk-size", default="4096", help="members per chunk (default 4096)")
    o.add_argument("--force", action="store_true", help="allow more than 1,000,000 members")
    o.add_argument("--overwrite", action="store_true", help="replace existing output files")
    o.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(run=run)


def spec_from_args(args):
    """The uncertainties: the rocket file's [dispersion], then --disperse over it; the
    typical values when neither gives any."""
    from apogee.inputs.dispersion import DispersionSpec
    from apogee.io.rocket_file import located, read_rocket_config

    base = None
    if args.rocket:
        config = read_rocket_config(args.rocket)
        if config.get("dispersion"):
            try:
                base = DispersionSpec.from_table(config["dispersion"])
            except InputError as error:  # named by the file, its line and the value as written
                raise located(error, config) from None
    if not args.disperse:
        return base if base is not None else DispersionSpec.typical_values()
    return DispersionSpec.from_texts(args.disperse, base=base, name="--disperse")


def weather_profiles(rocket, kind: str) -> tuple:
    """The profiles a member draws from: the day's own and its ERA5 neighbours of ``kind``
    (for an ensemble, the members alone)."""
    from apogee.io.era5 import era5_neighbours

    day = getattr(rocket, "atmosphere", None)
    if day is None or day.launch_time is None:
        raise InputError("--disperse-weather", kind, "an ERA5 file given with --atmosphere "
                         "(or [launch] atmosphere) to draw the weather from")
    others = era5_neighbours(day, kind)
    return others if kind == "ensemble" else (day,) + others


def _store(args):
    if not args.output:
        return None, None
    return store_paths(args, "dispersion")


def run(args) -> int:
    output, store = _store(args)
    plots = {name: output_path(getattr(args, name), option=f"--{name}", suffixes=(".png",),
                               overwrite=args.overwrite)
             for name in ("plot", "histogram") if getattr(args, name)}
    maps = map_paths(args)
    numbers = _numbers(args)
    options = solver_options(args, until="impact")
    with warnings_to_stderr("dispersion"):
        rocket = build_rocket(args)
    spec = spec_from_args(args)
    if maps:
        from apogee.report.geofiles import Pad

        Pad(rocket.launch)  # no place on the map: refused before flying
    if args.disperse_weather:
        spec = spec.with_weather(weather_profiles(rocket, args.disperse_weather))
    survival = _survival_check(args, rocket)
    from apogee.analysis.dispersion import statistics

    with contextlib.ExitStack() as held:
        if output is not None:  # one run at a time on an output (and its store)
            held.enter_context(locked(output, option="--output"))
        if args.overwrite and store is not None and store.exists():
            from apogee.sweep.store import DomainStore

            DomainStore.remove_path(store)
        ds = _fly(args, rocket, spec, numbers, options, store)
        if ds is None:
            return 130
        if output is not None and output != store:
            import xarray as xr

            from apogee.sweep.store import DomainStore

            write_netcdf(ds, output)  # from the store, chunk by chunk
            ds = xr.open_dataset(output)
            DomainStore.remove_path(store)
        stats = statistics(ds, probabilities=numbers["probabilities"])
        if survival is not None:
            from apogee.analysis.dispersion_survival import members_survival, survival_statistics

            stats["survival"] = survival_statistics(
                members_survival(rocket, spec, members=numbers["members"],
                                 seed=numbers["seed"], options=options,
                                 factor_of_safety=survival), confidence=stats["confidence"])
        _report(args, ds, stats, plots, maps, rocket, options)
        ds.close()
    if not args.json:
        for path in [output] + list(plots.values()) + list(maps.values()):
            if path:
                print(f"  wrote {path}")
    return 0


def _numbers(args) -> dict:
    """The run's counts and probabilities, each checked and named by its option."""
    from apogee.units import parse_grid

    probabilities = parse_grid(args.probabilities, "", name="--probabilities")
    if not ((probabilities > 0) & (probabilities < 1)).all():
        raise InputError("--probabilities", args.probabilities, "probabilities in (0, 1)")
    return {"members": whole_number(args.members, "--members"),
            "seed": whole_number(args.seed, "--seed", low=0),
            "chunk_size": whole_number(args.chunk_size, "--chunk-size"),
            "workers": (whole_number(args.workers, "--workers")
                        if args.workers is not None else None),
            "probabilities": tuple(float(p) for p in probabilities)}


def _fly(args, rocket, spec, numbers: dict, options, store):
    """The members' flights (a dataset), or ``None`` when interrupted (the finished chunks
    kept in the store)."""
    from apogee.analysis.dispersion import dispersion

    try:
        with warnings_to_stderr("dispersion"):
            return dispersion(rocket, spec, members=numbers["members"], seed=numbers["seed"],
                              options=options, store=store, scheduler=args.scheduler,
                              workers=numbers["workers"], chunk_size=numbers["chunk_size"],
                              progress=not args.no_progress, force=args.force)
    except InputError as exc:
        flag = {"scheduler": "--scheduler", "members": "--members",
                "seed": "--seed"}.get(exc.parameter)
        if flag:
            raise InputError(flag, getattr(args, flag[2:]), exc.expected) from None
        raise
    except KeyboardInterrupt:
        if store is not None:
            print(f"apogee dispersion: interrupted; finished chunks are kept in {store}: "
                  "run the same command again to fly only the rest", file=sys.stderr)
        return None


def _report(args, ds, stats: dict, plots: dict, maps: dict, rocket, options) -> None:
    """The statistics (text or JSON, with the flutter verdict) and the plots and maps."""
    verdict = _flutter_verdict(args, stats)
    if args.json:
        print_json(stats)
    else:
        print(format_statistics(stats))
        if verdict:
            print(f"WARNING   {verdict}")
    if "plot" in plots:
        from apogee.report.maps import plot_landing_map

        save_figure(plot_landing_map(ds, stats).figure, plots["plot"], dpi=120)
    if "histogram" in plots:
        from apogee.report.maps import plot_apogee_histogram

        save_figure(plot_apogee_histogram(ds, stats).figure, plots["histogram"], dpi=120)
    if maps:
        write_maps(maps, ds, stats, rocket, options)


def _flutter_verdict(args, stats: dict) -> str | None:
    """The members' least flutter margin judged by the rocket file's limit (warned of on
    stderr), None when it keeps the limit or no fin set has a material."""
    import warnings

    from apogee.aero.flutter import FlutterWarning, flutter_verdict
    from apogee.cli.simulate_cmd import flutter_margin_limit

    least = stats.get("min_flutter_margin_least")
    verdict = None if least is None else flutter_verdict(least, flutter_margin_limit(args))
    if verdict:
        verdict = "of all members, the " + verdict
        with warnings_to_stderr("dispersion"):
            warnings.warn(verdict, FlutterWarning, stacklevel=1)
    return verdict


def _survival_check(args, rocket):
    """The factor of safety with ``--survival`` (refused without skins to judge), else None."""
    fos = parse_quantity(args.factor_of_safety, "", name="--factor-of-safety")
    if not 1.0 <= fos <= 10.0:
        raise InputError("--factor-of-safety", args.factor_of_safety, "a number in [1, 10]")
    if not args.survival:
        return None
    from apogee.analysis.survival_limits import judges_survival
    from apogee.simulation.simulate import as_rocket

    if not judges_survival(as_rocket(rocket)):
        raise InputError("--survival", True, "a rocket whose [geometry] gives a body entry or a "
                         "fin set a material (the heating and loads need its skins)")
    return fos


def write_maps(maps: dict, ds, stats: dict, rocket, options) -> None:
    """The KML and GeoJSON files asked for, with the nominal flight's impact."""
    from apogee.report.geofiles import dispersion_geojson, dispersion_kml
    from apogee.simulation.simulate import as_rocket, simulate

    flown = as_rocket(rocket)
    nominal = simulate(flown, options=options, timeseries=False).summary
    writers = {"kml": dispersion_kml, "geojson": dispersion_geojson}
    for kind, path in maps.items():
        write_text(path, writers[kind](ds, stats, flown.launch, nominal,
                                       name=f"dispersion of {flown.name}"))


def _km(value, digits: int = 3) -> str:
    """Metres as kilometres for the text, '–' for a figure the members cannot give."""
    return "–" if value is None else f"{value / 1e3:.{digits}f}"


def _interval(bounds) -> str:
    """A percentile's confidence interval; an end the members cannot supply is open."""
    low, high = bounds
    if low is None and high is None:
        return "unbounded (too few members)"
    if low is None:
        return f"at most {_km(high)} km"
    if high is None:
        return f"at least {_km(low)} km"
    return f"in {_km(low)}-{_km(high)} km"


def _m(value, form: str = ",.0f") -> str:
    return "–" if value is None else format(value, form.replace("+", "+z", 1))  # no -0


def format_statistics(s: dict) -> str:
    lines = [f"Members   {s['members']:,} (seed {s['seed']}), {s['flown']:,} flew to impact, "
             f"{s['failed']:,} did not" + (": " + ", ".join(f"{n} {k}" for k, n in
                                                      s["failed_by_status"].items())
                                            if s["failed_by_status"] else "")]
    lines.append("Spread    " + s["dispersion"] + (" (typical values: none were given)"
                                                   if s["typical_values"] else ""))
    if s["apogee_mean_m"] is None:
        lines.append("Apogee    – (no member flew: no statistics)")
    else:
        lo, hi = s["apogee_p01_interval_m"], s["apogee_p99_interval_m"]
        lines.append(f"Apogee    mean {_km(s['apogee_mean_m'])} km, std "
                     f"{_km(s['apogee_std_m'])} km; 1 % {_km(s['apogee_p01_m'])} km, "
                     f"99 % {_km(s['apogee_p99_m'])} km")
        lines.append(f"          {100 * s['confidence']:g} % intervals: 1 % {_interval(lo)}, "
                     f"99 % {_interval(hi)}")
    for name, b in s["bodies"].items():
        lines.append(f"Impact    {name.replace('_', ' ')}: mean {_m(b['mean_north_m'], '+,.0f')}"
                     f" m N, {_m(b['mean_east_m'], '+,.0f')} m E; std {_m(b['std_north_m'])} m "
                     f"N, {_m(b['std_east_m'])} m E; CEP {_m(b['cep_m'])} m")
        if "mean_latitude_deg" in b:
            lines.append("          mean impact at "
                         + latlon_text(b["mean_latitude_deg"], b["mean_longitude_deg"]))
        for e in b["ellipses"]:
            lines.append(f"          {100 * e['probability']:.4g} % ellipse "
                         f"({e['scale_sigma']:.2f} sigma per axis): semi-axes "
                         f"{_m(e['semi_major_m'])} x {_m(e['semi_minor_m'])} m, major axis "
                         f"{_m(e['orientation_deg'])} deg")
    if s.get("min_static_margin_least_cal") is not None:
        lines.append(f"Stability least static margin {s['min_static_margin_least_cal']:.2f} cal of "
                     f"all members; 1 % {s['min_static_margin_p01_cal']:.2f} cal, median "
                     f"{s['min_static_margin_p50_cal']:.2f} cal")
    if s.get("min_flutter_margin_least") is not None:
        lines.append(f"Flutter   least flutter margin {s['min_flutter_margin_least']:.2f} of all "
                     f"members; 1 % {s['min_flutter_margin_p01']:.2f}, median "
                     f"{s['min_flutter_margin_p50']:.2f}")
    lines.append(_model_line(s.get("model")))
    for name, p in s.get("survival", {}).items():
        lines.append(f"Breaks    {name}: {100 * p['probability']:.1f} % of "
                     f"{p['members_judged']:,} members ({100 * p['confidence']:g} % interval "
                     f"{100 * p['low']:.1f}-{100 * p['high']:.1f} %)")
    lines.append(f"Note      a distribution-free 99.73 % bound needs {s['members_needed_99_73']:,} "
                 f"members at {100 * s['confidence']:g} % confidence"
                 + (f" (this run has {s['members']:,})" if s["members"] < s["members_needed_99_73"]
                    else ""))
    return "\n".join(lines)


def _model_line(model: dict | None) -> str:
    """Which model flew the members and, for the fast model, its check against the 6-DOF."""
    if not model or model["name"] != "fast":
        return "Model     the full 6-DOF for every member"
    line = (f"Model     fast: the 6-DOF until the attitude settles, then a trimmed point mass "
            f"(the 6-DOF again over the apogee); {model['trimmed_members']:,} members taken on")
    c = model["check"]
    if c and c["trimmed"]:
        line += (f"\n          check, {c['trimmed']} of {c['members']} sampled members also "
                 f"flown in the full 6-DOF: apogee within {100 * c['worst_difference']:.2g} %")
        if c.get("worst_impact_distance_m") is not None:
            line += (f", impact point within {c['worst_impact_distance_m']:,.0f} m (median "
                     f"{c['median_impact_distance_m']:,.0f} m)")
        line += "; --model 6dof flies the full 6-DOF throughout"
    return line
