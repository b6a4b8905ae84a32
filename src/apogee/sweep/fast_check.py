"""The fast model's check on a domain or a dispersion: a sample flown both ways.

A domain or a Monte Carlo dispersion flown with the fast model (``SolverOptions(model="fast")``,
docs/model.md "The fast model") records, per design or member, when the trimmed point mass
took the flight on (``trim_time``, NaN where the full 6-DOF flew throughout), and in its
attributes how far the fast model's figures are from the full 6-DOF's on :data:`SAMPLE_SIZE`
designs (or members) spread evenly over it: the relative apogee difference and, flying to
impact, the distance between the two impact points.
"""

from __future__ import annotations

import numpy as np

from apogee.core import layout as L
from apogee.simulation.options import SolverOptions
from apogee.simulation.simulate import run_kernel

#: Designs of a domain (members of a dispersion) flown both ways, evenly spaced in its
#: C-ordered flat index.
SAMPLE_SIZE = 12


def spread(size: int, n: int = SAMPLE_SIZE) -> np.ndarray:
    """``n`` flat indices spread evenly over ``size`` (all of them when fewer)."""
    return np.unique(np.round(np.linspace(0, size - 1, min(n, size))).astype(int))


def sample(grid, n: int = SAMPLE_SIZE) -> tuple[np.ndarray, np.ndarray]:
    """Parameter rows and bank of ``n`` designs spread evenly over the grid."""
    index = np.unravel_index(spread(grid.size, n), grid.shape)
    values = {name: np.asarray(grid.coords[name])[i] for name, i in zip(grid.dims, index)}
    return grid.params_at(**values)


def check(grid, options: SolverOptions) -> dict:
    """A domain's attributes of the fast model's check (none unless ``options`` use it)."""
    if options.model != "fast":
        return {}
    return compare(*sample(grid), options, what="designs")


def compare(params: np.ndarray, bank: np.ndarray, options: SolverOptions, *,
            what: str) -> dict:
    """The check's attributes over the flights ``params`` (``options`` the fast model's):
    how many the fast model took on (``trim_time`` finite, flown both ways), the median and
    worst relative apogee difference from the full 6-DOF over them, and flying to impact the
    median and worst distance between the two impact points [m] (NaN when it took none)."""
    fast = run_kernel(params, bank, options)
    taken = np.isfinite(fast[:, L.TRIM_TIME]) & (fast[:, L.STATUS] == L.OK)
    apogee, impact = np.array([]), np.array([])
    if taken.any():
        full = run_kernel(params[taken], bank, options.replace(model="6dof"))
        ok = full[:, L.STATUS] == L.OK
        apogee = np.abs(fast[taken][ok, L.APOGEE] / full[ok, L.APOGEE] - 1.0)
        impact = np.hypot(fast[taken][ok, L.IMPACT_NORTH] - full[ok, L.IMPACT_NORTH],
                          fast[taken][ok, L.IMPACT_EAST] - full[ok, L.IMPACT_EAST])
    attrs = {
        f"fast_model_check_{what}": int(params.shape[0]),
        "fast_model_check_trimmed": int(apogee.size),
        "fast_model_check_median_difference": _median(apogee),
        "fast_model_check_worst_difference": _worst(apogee),
        "fast_model_check_comment": f"relative apogee difference |fast / 6-DOF - 1| over the "
                                    f"sampled {what} the fast model took on (trim_time "
                                    f"finite), each flown both ways",
    }
    if options.until == "impact":
        attrs["fast_model_check_median_impact_distance_m"] = _median(impact)
        attrs["fast_model_check_worst_impact_distance_m"] = _worst(impact)
    return attrs


def _median(values: np.ndarray) -> float:
    finite = values[np.isfinite(values)]
    return float(np.median(finite)) if finite.size else np.nan


def _worst(values: np.ndarray) -> float:
    finite = values[np.isfinite(values)]
    return float(finite.max()) if finite.size else np.nan
