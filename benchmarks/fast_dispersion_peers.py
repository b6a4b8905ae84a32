"""The fast model's dispersion against the full 6-DOF's on every peer flight.

    PYTHONPATH=src python benchmarks/fast_dispersion_peers.py [--members 300] [--repeats 3]

Each of the sixteen peer flights (``tests/data/peer_flights``; Valkyrie's slightly negative
margin flown anyway), in :mod:`dispersion`'s wind profile, ``--members`` members of the typical
uncertainties (seed 2024) flown to impact twice: with ``dispersion``'s default, the fast model,
and with ``--model 6dof``. Per rocket: how many members the fast model took on, the mean impact
points' distance against the spread (rms radius of the 6-DOF's impacts) and against the mean's
own sampling error (spread / sqrt(members)), the 95th percentile and the largest distance
between one member's two landings, the worst relative apogee difference, whether every status
is the same, and the cost of the two dispersion calls (best of ``--repeats``, taken in turn, one
numba thread).
"""

from __future__ import annotations

import argparse
import sys
import time
import warnings
from pathlib import Path

import numba
import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from common import PEER_FLIGHTS, machine, read_peer_rocket  # noqa: E402
from dispersion import SEED, WIND  # noqa: E402

from apogee.analysis.dispersion import dispersion, statistics  # noqa: E402
from apogee.simulation.options import SolverOptions  # noqa: E402

FULL = SolverOptions(until="impact", model="6dof")


def compare(rocket, members: int, repeats: int) -> dict:
    """The two dispersions of ``rocket`` and how far apart they are."""
    runs = {"fast": None, "6dof": FULL}
    wall = dict.fromkeys(runs, np.inf)
    sets = {}
    for options in runs.values():
        dispersion(rocket, members=20, seed=SEED, options=options)  # warm
    for _ in range(repeats):
        for name, options in runs.items():
            t0 = time.perf_counter()
            sets[name] = dispersion(rocket, members=members, seed=SEED, options=options)
            wall[name] = min(wall[name], time.perf_counter() - t0)
    fast, full = sets["fast"], sets["6dof"]
    a = statistics(full)["bodies"]["rocket"]
    b = statistics(fast)["bodies"]["rocket"]
    rms = float(np.hypot(a["std_north_m"], a["std_east_m"]))
    shift = float(np.hypot(b["mean_north_m"] - a["mean_north_m"],
                           b["mean_east_m"] - a["mean_east_m"]))
    apart = np.hypot(fast.impact_north.values - full.impact_north.values,
                     fast.impact_east.values - full.impact_east.values)
    return {"trimmed": int(np.isfinite(fast.trim_time.values).sum()), "rms": rms,
            "shift": shift, "sampling": rms / np.sqrt(members),
            "p95": float(np.nanpercentile(apart, 95)), "worst": float(np.nanmax(apart)),
            "apogee": float(np.nanmax(np.abs(fast.apogee.values / full.apogee.values - 1.0))),
            "same": bool(np.array_equal(fast.status.values, full.status.values)),
            "cost": wall["6dof"] / wall["fast"]}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--members", type=int, default=300)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args(argv)
    numba.set_num_threads(1)
    print(f"machine: {machine()}; one numba thread")
    print(f"{args.members} members each, typical uncertainties, seed {SEED}, the wind of "
          f"benchmarks/dispersion.py, to impact")
    print("\n| flight | trimmed | mean impact apart [m] | / spread | / sampling error | "
          "landings apart p95 / worst [m] | spread (rms) [m] | apogee, worst relative | "
          "statuses same | 6-DOF / fast, cost |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---|---:|")
    ratios = []
    for path in sorted(PEER_FLIGHTS.glob("*/rocket.toml")):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            rocket, unstable = read_peer_rocket(path)
            r = compare(rocket.replace(wind=WIND), args.members, args.repeats)
        ratios.append(r["shift"] / r["rms"])
        name = path.parent.name + (" (unstable, flown)" if unstable else "")
        print(f"| {name} | {r['trimmed']}/{args.members} | {r['shift']:.1f} | "
              f"{r['shift'] / r['rms']:.3f} | {r['shift'] / r['sampling']:.2f} | "
              f"{r['p95']:.1f} / {r['worst']:.1f} | {r['rms']:,.0f} | {r['apogee']:.1e} | "
              f"{'yes' if r['same'] else 'NO'} | {r['cost']:.2f}x |")
    print(f"\nmean impact apart / spread: largest {max(ratios):.3f}, median "
          f"{np.median(ratios):.3f} over {len(ratios)} flights")


if __name__ == "__main__":
    main()
