"""Monte Carlo dispersion and wind-weighting: wall time, members per second, memory, and the
per-member cost of a solve_ivp baseline, all measured in this run on this machine.

    PYTHONPATH=src python benchmarks/dispersion.py [--members 10000]
        [--memory 1000,10000,50000] [--baseline 3] [--repeats 3]

Rockets, each with the wind profile :data:`WIND` (a TableWind of five levels) and flown to
impact under the typical uncertainties (:data:`apogee.inputs.dispersion.TYPICAL`):

* HEROS 3, the paper's 10 kN / 20 s / 0.53 design on a 10 m rail;
* Prometheus, a peer flight (``tests/data/peer_flights/prometheus/rocket.toml``).

Tables:

1. ``dispersion(rocket, members=N)`` warm, in memory and to a Zarr store (``store=``), best of
   ``--repeats``: wall time and members/s; ``statistics(ds)``'s time; with its default model
   (the fast model: docs/model.md) and with the full 6-DOF (``--model 6dof``), and the two
   against each other on the same members: the cost, the impact statistics, each member's
   landing and apogee.
2. Per member, solve_ivp (:mod:`baseline`, RK45, the same right-hand side and tolerances) on
   the first ``--baseline`` members of the same draw, against the kernel on the same members:
   per-member cost, the ratio, and how far apart the impact points are. RocketPy's MonteCarlo
   of Prometheus (its own model, :mod:`rocketpy_models`) per member, serial, if
   ``import rocketpy`` works in this venv (else the script says so), and its nominal flight in
   the same wind against ours.
3. Peak memory of HEROS 3's dispersion in memory and to a store for each member count of
   ``--memory``: each in a fresh process (after a warm-up of 100 members), the resident set
   before the call and its peak during it (Linux ``VmRSS``/``VmHWM``, the peak reset through
   ``/proc/self/clear_refs`` just before the call), and the peak of Python-tracked allocations
   during the call (``tracemalloc``; numpy's arrays are tracked).
4. ``wind_weighting(rocket, WIND)``, warm, best of 5: its solve time (the bar is a second).

And one line: HEROS 3's draw without the thrust misalignment. The paper's vehicle has no
normal force, so only the drag's lateral part (at the static margin) holds it against a
misaligned thrust, and there is no damping: 0.1 deg of misalignment makes large angles of
attack off the rail, and that line says how much of the spread comes from it.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numba
import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from baseline import baseline_flight  # noqa: E402
from common import PEER_FLIGHTS, best_of, machine  # noqa: E402

from apogee import Design  # noqa: E402
from apogee.analysis.dispersion import dispersion, statistics  # noqa: E402
from apogee.analysis.wind_weighting import wind_weighting  # noqa: E402
from apogee.core import layout as L  # noqa: E402
from apogee.inputs.dispersion import TYPICAL, DispersionSpec  # noqa: E402
from apogee.inputs.wind import TableWind  # noqa: E402
from apogee.io.rocket_file import read_rocket  # noqa: E402
from apogee.simulation.options import SolverOptions  # noqa: E402
from apogee.simulation.simulate import run_kernel  # noqa: E402
from apogee.sweep.sample import MemberGrid  # noqa: E402

#: A sounding's five levels (above the pad): a westerly veering and strengthening with height,
#: the kind of profile a range's morning balloon gives. Illustrative numbers.
WIND = TableWind(altitude_m=(0.0, 500.0, 2000.0, 6000.0, 12000.0),
                 speed_m_s=(4.0, 7.0, 11.0, 18.0, 26.0),
                 from_deg=(250.0, 260.0, 275.0, 285.0, 290.0))
PEER = PEER_FLIGHTS / "prometheus" / "rocket.toml"
SEED = 2024
#: The full 6-DOF for every member (``--model 6dof``), against the default fast model.
FULL = SolverOptions(until="impact", model="6dof")

MEMORY = """
import re, sys, tempfile, time, tracemalloc
from pathlib import Path
sys.path.insert(0, {bench!r})
from dispersion import WIND, SEED, heros3
from apogee.analysis.dispersion import dispersion


def status(key):  # [MiB]
    text = Path("/proc/self/status").read_text()
    return int(re.search(key + r":\\s+(\\d+)", text).group(1)) / 1024


members, mode = int(sys.argv[1]), sys.argv[2]
rocket = heros3()
dispersion(rocket, members=100, seed=SEED)  # warm: kernels loaded, modules imported
before = status("VmRSS")
Path("/proc/self/clear_refs").write_text("5")  # the peak resident set starts again from here
with tempfile.TemporaryDirectory() as tmp:
    tracemalloc.start()
    t0 = time.perf_counter()
    ds = dispersion(rocket, members=members, seed=SEED,
                    store=None if mode == "memory" else Path(tmp) / "mc.zarr")
    wall = time.perf_counter() - t0
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    peak_rss = status("VmHWM")
    del ds
print(before, peak_rss, peak / 2**20, wall)
"""


def heros3():
    """The paper's HEROS 3 design on a 10 m rail, with :data:`WIND`."""
    return Design(10e3, 20.0, 0.53, rail_length=10.0).rocket().replace(wind=WIND)


def rockets() -> dict:
    out = {"HEROS 3 (10 kN, 20 s, 0.53; 10 m rail)": heros3()}
    if PEER.is_file():
        out["Prometheus (peer flight)"] = read_rocket(PEER).replace(wind=WIND)
    return out


def time_dispersion(rocket, members, repeats):
    """Timings of ``dispersion(rocket, members=members)`` with its default (the fast model)
    and with :data:`FULL` (the full 6-DOF), the two taken in turn in every repeat (the best of
    ``repeats`` each: a ratio of the two is of one stretch of the machine's load), and each
    model's members and statistics. Returns ``(fast, full)``, dicts of the same keys."""
    models = {"fast": None, "6dof": FULL}
    out = {m: {"wall": np.inf, "wall_1": np.inf, "store_wall": np.inf} for m in models}

    def run(options, **kw):
        return dispersion(rocket, members=members, seed=SEED, options=options, **kw)

    for options in models.values():
        dispersion(rocket, members=200, seed=SEED, options=options)  # warm
    threads = numba.get_num_threads()
    tmp = Path(tempfile.mkdtemp())
    counter = iter(range(10**6))
    try:
        for _ in range(repeats):
            for m, options in models.items():
                wall, out[m]["ds"] = best_of(1, lambda: run(options))
                numba.set_num_threads(1)
                try:
                    wall_1, _ = best_of(1, lambda: run(options))
                finally:
                    numba.set_num_threads(threads)
                store_wall, _ = best_of(1, lambda: run(
                    options, store=tmp / f"mc{next(counter)}.zarr"))
                for key, value in (("wall", wall), ("wall_1", wall_1),
                                   ("store_wall", store_wall)):
                    out[m][key] = min(out[m][key], value)
    finally:
        shutil.rmtree(tmp)
    for t in out.values():
        ds = t["ds"]
        t["stats_wall"], t["stats"] = best_of(repeats, lambda: statistics(ds))
        t["aoa"] = np.nanpercentile(ds.max_angle_of_attack.values, [50, 99])  # in deg
    return out["fast"], out["6dof"]


def model_rows(timing: dict, full: dict) -> None:
    """The fast model (the default) against ``--model 6dof`` on the same members: cost per
    member, steps, and how far apart the statistics and the members' landings are."""
    print("\nThe fast model (dispersion's default) against the full 6-DOF "
          "(`options=SolverOptions(until=\"impact\", model=\"6dof\")`, `--model 6dof`), the "
          "same members:")
    print("| rocket | members trimmed | 6-DOF / fast, threads | 6-DOF / fast, 1 thread | "
          "mean impact apart [m] (mean's sampling error) | impact std N / E, fast / 6-DOF - 1 "
          "| CEP, fast / 6-DOF - 1 | member landings apart, median / p95 / worst [m] | "
          "apogee, worst relative | the run's own check (12 members): worst impact [m] |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for name, t in timing.items():
        f, g = t["stats"], full[name]["stats"]
        fast_ds, full_ds = t["ds"], full[name]["ds"]
        b, a = f["bodies"]["rocket"], g["bodies"]["rocket"]
        shift = np.hypot(b["mean_north_m"] - a["mean_north_m"],
                         b["mean_east_m"] - a["mean_east_m"])
        sampling = np.hypot(a["std_north_m"], a["std_east_m"]) / np.sqrt(f["flown"])
        apart = np.hypot(fast_ds.impact_north.values - full_ds.impact_north.values,
                         fast_ds.impact_east.values - full_ds.impact_east.values)
        apogee = np.nanmax(np.abs(fast_ds.apogee.values / full_ds.apogee.values - 1.0))
        check = f["model"]["check"] or {}
        worst = check.get("worst_impact_distance_m")
        print(f"| {name} | {f['model']['trimmed_members']:,} | "
              f"{full[name]['wall'] / t['wall']:.2f}x | {full[name]['wall_1'] / t['wall_1']:.2f}x"
              f" | {shift:.1f} ({sampling:.1f}) | {b['std_north_m'] / a['std_north_m'] - 1:+.2%} "
              f"/ {b['std_east_m'] / a['std_east_m'] - 1:+.2%} | {b['cep_m'] / a['cep_m'] - 1:+.2%}"
              f" | {np.nanmedian(apart):.1f} / {np.nanpercentile(apart, 95):.1f} / "
              f"{np.nanmax(apart):.1f} | {apogee:.1e} | "
              f"{'-' if worst is None else f'{worst:.1f}'} |")


def baseline_members(rocket, n):
    """(kernel rows, solve_ivp results, solve_ivp wall [s]) of the first ``n`` members."""
    grid = MemberGrid(rocket, DispersionSpec.typical_values(), n, SEED)
    params, bank = grid.params_of(np.arange(n))
    kernel = run_kernel(params, bank, SolverOptions(until="impact"))
    baseline_flight(params[0], bank, until="impact")  # warm
    t0 = time.perf_counter()
    flights = [baseline_flight(p, bank, until="impact") for p in params]
    return kernel, flights, time.perf_counter() - t0


def memory_rows(counts):
    rows = []
    for members in counts:
        for mode in ("memory", "store"):
            out = subprocess.run([sys.executable, "-c",
                                  MEMORY.format(bench=str(Path(__file__).parent)),
                                  str(members), mode],
                                 check=True, capture_output=True, text=True)
            before, after, traced, wall = map(float, out.stdout.split()[-4:])
            rows.append((members, mode, before, after, traced, wall))
    return rows


def rocketpy_runs(members: int):
    """RocketPy's Monte Carlo of Prometheus (:mod:`rocketpy_models`) and its nominal flight
    with the same wind, or the reason there are none."""
    try:
        import rocketpy  # noqa: F401
    except ImportError:
        return None, ("RocketPy is not installed in this venv (`import rocketpy` fails): no "
                      "RocketPy Monte Carlo figure in this run")
    if not PEER.is_file():
        return None, f"{PEER} is missing: no RocketPy model to fly"
    import contextlib
    import importlib.metadata
    import io
    import warnings

    import rocketpy_models

    with warnings.catch_warnings(), contextlib.redirect_stdout(io.StringIO()):
        warnings.simplefilter("ignore")
        rocketpy_models.flight(WIND)  # warm: RocketPy's imports and first Function builds
        t0 = time.perf_counter()
        nominal = rocketpy_models.flight(WIND)
        nominal_wall = time.perf_counter() - t0
        mc = rocketpy_models.monte_carlo(WIND, members)
    try:
        import multiprocess  # noqa: F401
        parallel = "RocketPy's parallel MonteCarlo is available but not run here"
    except ImportError:
        parallel = ("RocketPy's parallel MonteCarlo needs the optional `multiprocess` package, "
                    "not installed here: serial only (one core)")
    return {"mc": mc, "nominal_wall": nominal_wall,
            "apogee": nominal.apogee - rocketpy_models.SITE["elevation"],
            "impact_north": nominal.y_impact, "impact_east": nominal.x_impact,
            "version": importlib.metadata.version("rocketpy")}, parallel


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--members", type=int, default=10_000)
    parser.add_argument("--memory", default="1000,10000,50000",
                        help="member counts for the memory table ('' for none)")
    parser.add_argument("--baseline", type=int, default=3, help="members for solve_ivp")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--rocketpy", type=int, default=6, help="members for RocketPy")
    args = parser.parse_args(argv)

    flown = rockets()
    both = {name: time_dispersion(r, args.members, args.repeats) for name, r in flown.items()}
    timing = {name: fast for name, (fast, _) in both.items()}
    full = {name: six for name, (_, six) in both.items()}
    base = {name: baseline_members(r, args.baseline) for name, r in flown.items()}
    weighting = {}
    for name, rocket in flown.items():
        wind_weighting(rocket, WIND)  # warm
        weighting[name] = best_of(5, lambda: wind_weighting(rocket, WIND))
    # The paper's vehicle has no normal force: only the drag's lateral part, at the static
    # margin, turns it into the wind or back from a misaligned thrust. The same draw without
    # the thrust misalignment says how much of HEROS 3's spread that one input makes.
    spec = DispersionSpec.from_table({k: v for k, v in TYPICAL.items()
                                      if k != "thrust_misalignment"})
    aligned = dispersion(heros3(), spec, members=1000, seed=SEED)
    counts = [int(x) for x in args.memory.split(",") if x.strip()]
    memory = memory_rows(counts)
    rocketpy, rocketpy_note = rocketpy_runs(args.rocketpy)
    peer_nominal = None
    if rocketpy is not None:
        from apogee.simulation.simulate import simulate_batch

        peer_nominal = simulate_batch([flown["Prometheus (peer flight)"]],
                                      SolverOptions(until="impact"))[0]

    print(f"machine: {machine()}")
    print(f"wind: TableWind, levels {WIND.altitude_m} m, {WIND.speed_m_s} m/s from "
          f"{WIND.from_deg} deg; typical uncertainties; to impact; seed {SEED}; in process "
          f"(numba threads), no Dask")

    threads = numba.get_num_threads()
    print("\n| rocket | members | in memory [s] | members/s | in memory, 1 thread [s] | "
          "members/s | to a Zarr store [s] | members/s | statistics() [s] | apogee mean [m] | "
          "impact std N / E [m] | max angle of attack p50 / p99 [deg] | flown |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for name, t in [(f"{n}, fast", t) for n, t in timing.items()] + [
            (f"{n}, 6-DOF", t) for n, t in full.items()]:
        s = t["stats"]
        print(f"| {name} | {args.members:,} | {t['wall']:.2f} | {args.members / t['wall']:,.0f} |"
              f" {t['wall_1']:.2f} | {args.members / t['wall_1']:,.0f} |"
              f" {t['store_wall']:.2f} | {args.members / t['store_wall']:,.0f} | "
              f"{t['stats_wall']:.3f} | {s['apogee_mean_m']:,.0f} | "
              f"{s['impact_std_north_m']:,.0f} / {s['impact_std_east_m']:,.0f} | "
              f"{t['aoa'][0]:.1f} / {t['aoa'][1]:.1f} | {s['flown']:,} |")

    model_rows(timing, full)

    a = statistics(aligned)
    aoa = np.nanpercentile(aligned.max_angle_of_attack.values, [50, 99])  # already in deg
    print(f"\nHEROS 3, the same draw without the thrust misalignment (1,000 members): impact "
          f"std N / E {a['impact_std_north_m']:,.0f} / {a['impact_std_east_m']:,.0f} m, max "
          f"angle of attack p50 / p99 {aoa[0]:.1f} / {aoa[1]:.1f} deg, flown {a['flown']:,} "
          f"of 1,000")

    print(f"\nPer member, the first {args.baseline} members of the same draw, the full 6-DOF "
          f"(the kernel's per-member time from the --model 6dof run above):")
    print(f"| rocket | kernel, {threads} threads [ms/member] | kernel, 1 thread [ms/member] | "
          "solve_ivp RK45 [ms/member] | solve_ivp / kernel (threads, 1 thread) | mean RHS "
          "evaluations, solve_ivp | largest impact-point difference [m] | impact range [m] |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for name, (kernel, flights, wall) in base.items():  # the 6-DOF's right-hand side both
        per_kernel = full[name]["wall"] / args.members
        per_kernel_1 = full[name]["wall_1"] / args.members
        per_base = wall / len(flights)
        north = np.array([f["impact_north"] for f in flights])
        east = np.array([f["impact_east"] for f in flights])
        miss = np.hypot(north - kernel[:, L.IMPACT_NORTH], east - kernel[:, L.IMPACT_EAST])
        reach = np.hypot(kernel[:, L.IMPACT_NORTH], kernel[:, L.IMPACT_EAST])
        nfev = np.mean([f["nfev"] for f in flights])
        print(f"| {name} | {1e3 * per_kernel:.3f} | {1e3 * per_kernel_1:.3f} | "
              f"{1e3 * per_base:,.1f} | {per_base / per_kernel:,.0f}x, "
              f"{per_base / per_kernel_1:,.0f}x | {nfev:,.0f} | {np.max(miss):.3f} | "
              f"{np.min(reach):,.0f}-{np.max(reach):,.0f} |")

    if rocketpy is None:
        print(f"\n{rocketpy_note}")
    else:
        mc, name = rocketpy["mc"], "Prometheus (peer flight)"
        per = mc["wall"] / max(mc["members"], 1)
        print(f"\nRocketPy {rocketpy['version']} MonteCarlo, Prometheus to impact with the same "
              f"wind, {mc['members']} members (see benchmarks/rocketpy_models.py); "
              f"{rocketpy_note}:")
        print(f"| run | members | wall [s] | s/member | RocketPy / ours, {threads} threads | "
              f"RocketPy / ours, 1 thread |\n|---|---:|---:|---:|---:|---:|")
        for label, t in (("ours, the fast model (the default)", timing[name]),
                         ("ours, --model 6dof", full[name])):
            per_kernel, per_kernel_1 = t["wall"] / args.members, t["wall_1"] / args.members
            print(f"| RocketPy MonteCarlo.simulate, serial, against {label} | {mc['members']} | "
                  f"{mc['wall']:.2f} | {per:.3f} | {per / per_kernel:,.0f}x | "
                  f"{per / per_kernel_1:,.0f}x |")
        print(f"| RocketPy one nominal Flight to impact | 1 | {rocketpy['nominal_wall']:.3f} | "
              f"{rocketpy['nominal_wall']:.3f} | | |")
        print(f"(building RocketPy's stochastic models before the run: {mc['setup']:.2f} s, "
              "not counted above)")
        n = peer_nominal
        d = np.hypot(n.impact_north - rocketpy["impact_north"],
                     n.impact_east - rocketpy["impact_east"])
        print(f"\nNominal Prometheus with the wind, to impact: apogee ours {n.apogee:,.1f} m, "
              f"RocketPy {rocketpy['apogee']:,.1f} m ({n.apogee / rocketpy['apogee'] - 1:+.2%}); "
              f"impact (N, E) ours ({n.impact_north:,.0f}, {n.impact_east:,.0f}) m, RocketPy "
              f"({rocketpy['impact_north']:,.0f}, {rocketpy['impact_east']:,.0f}) m: {d:,.0f} m "
              f"apart, {d / np.hypot(rocketpy['impact_north'], rocketpy['impact_east']):.1%} of "
              f"RocketPy's range")

    if memory:
        print("\nPeak memory, HEROS 3, each in a fresh process (RSS: the process's resident set, "
              "numba and the libraries included, before the call and at its peak during it; "
              "traced: the peak of Python-tracked allocations during the call):")
        print("| members | mode | RSS before [MiB] | RSS peak in the call [MiB] | growth [MiB] | "
              "traced peak [MiB] | wall [s] (tracemalloc on) |")
        print("|---:|---|---:|---:|---:|---:|---:|")
        for members, mode, before, after, traced, wall in memory:
            where = "in memory" if mode == "memory" else "to a Zarr store"
            print(f"| {members:,} | {where} | {before:,.0f} | {after:,.0f} | "
                  f"{after - before:,.0f} | {traced:,.1f} | {wall:.2f} |")

    print("\nWind-weighting, warm, best of 5:")
    print("| rocket | solve [s] | bar | elevation [deg] | heading [deg] | iterations | "
          "miss [m] | verdict |")
    print("|---|---:|---|---:|---:|---:|---:|---|")
    for name, (wall, w) in weighting.items():
        print(f"| {name} | {wall:.3f} | < 1 s | {w.elevation:.3f} "
              f"({w.elevation - w.nominal_elevation:+.3f}) | "
              f"{w.heading:.2f} ({w.heading - w.nominal_heading:+.2f}) | {w.iterations} | "
              f"{w.miss:.2f} | {w.verdict} |")


if __name__ == "__main__":
    main()
