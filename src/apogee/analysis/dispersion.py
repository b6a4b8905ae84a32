"""Monte Carlo dispersion: where the rocket comes down, and how sure we are.

:func:`dispersion` flies ``members`` draws of a rocket (:class:`~apogee.sweep.sample.MemberGrid`)
through the batched kernel in blocks, in memory or to a resumable Zarr store, in this process
or on Dask, exactly as a design domain is swept; the members are an xarray Dataset along
``member`` with every input as flown and every summary figure. :func:`statistics` summarises
it: apogee mean, spread and percentiles with distribution-free confidence intervals, and per
falling body the mean impact point, its covariance, dispersion ellipses at stated
probabilities (the two-dimensional scaling: the 99.73 % ellipse is 3.44 sigma along each
principal axis, not 3) and the CEP; the members that did not fly and why; and how many members
a 99.73 % bound needs.
"""

from __future__ import annotations

import datetime
from collections.abc import Callable

import numpy as np
import xarray as xr

from apogee import __version__
from apogee.analysis import statistics as st
from apogee.core import layout as L
from apogee.errors import InputError
from apogee.geodesy import gaussian_radius, geographic
from apogee.inputs.dispersion import DispersionSpec
from apogee.simulation.columns import attrs as attrs_of
from apogee.simulation.columns import figures
from apogee.simulation.options import SolverOptions
from apogee.simulation.simulate import as_rocket, run_kernel
from apogee.simulation.status import FLAG_MEANINGS, STATUS_NAMES
from apogee.sweep import fast_check
from apogee.sweep.memory import check_memory
from apogee.sweep.orchestrate import check_chunk_size, fly_grid
from apogee.sweep.sample import INPUTS, MAX_MEMBERS, MemberGrid
from apogee.sweep.store import filled

#: Figures kept per member (units and meanings: :data:`apogee.simulation.columns.FIGURES`).
RESULTS = (
    "apogee", "time_to_apogee", "max_altitude", "apogee_north", "apogee_east",
    "rail_exit_speed", "burnout_time", "max_mach", "max_dynamic_pressure", "max_acceleration",
    "max_angle_of_attack", "impact_time", "impact_north", "impact_east", "impact_speed",
    "deploy_time", "motor_section_impact_time", "motor_section_impact_north",
    "motor_section_impact_east", "motor_section_impact_speed", "apogee_latitude",
    "apogee_longitude", "impact_latitude", "impact_longitude", "motor_section_impact_latitude",
    "motor_section_impact_longitude", "min_static_margin", "min_static_margin_mach",
    "min_flutter_margin", "trim_time",
)
#: The falling bodies: (name in the output, north variable, east variable).
BODIES = (("rocket", "impact_north", "impact_east"),
          ("motor_section", "motor_section_impact_north", "motor_section_impact_east"))
PROBABILITIES = (0.5, 0.9, 0.9973)
#: Variables :func:`statistics` reads whole (the rest it never loads).
STATISTICS_VARIABLES = ("status", "apogee") + tuple(v for _, n, e in BODIES for v in (n, e))
#: Peak memory of :func:`statistics` beyond the variables it reads [bytes per member]: 90
#: measured with tracemalloc on 200,000 members (its sorted and masked copies), and room for
#: the temporaries of the run around it (``benchmarks/memory.py`` measures 370 B a member for
#: a million members in memory, against the 369 of :func:`memory_per_member`).
STATISTICS_BYTES = 104


def memory_per_member(store: bool) -> int:
    """Bytes per member a dispersion holds at once [bytes]: every variable and the member
    index in memory, or with a store only what :func:`statistics` reads back; and the
    statistics' own copies."""
    held = STATISTICS_VARIABLES if store else ("status", *INPUTS, *RESULTS)
    return sum(1 if name == "status" else 8 for name in held) + 8 + STATISTICS_BYTES


def compute_members(params: np.ndarray, bank: np.ndarray, options: SolverOptions) -> dict:
    """Fly one block of members; their inputs as flown and their results, as flat arrays."""
    summary = run_kernel(params, bank, options)
    out = {name: fn(params, bank) for name, (fn, _, _) in INPUTS.items()}
    out.update(figures(RESULTS, summary, params))
    out["status"] = summary[:, L.STATUS].astype(np.int8)
    return out


def empty_members(grid: MemberGrid, options: SolverOptions, chunks=None) -> xr.Dataset:
    """A dataset of ``grid.members`` members, none flown yet (NaN, status -1)."""
    data = {}
    for name, (_, unit, long_name) in INPUTS.items():
        data[name] = ("member", filled(grid.shape, np.nan, float, chunks),
                      {"units": unit, "long_name": long_name})
    for name in RESULTS:
        data[name] = ("member", filled(grid.shape, np.nan, float, chunks), attrs_of(name))
    data["status"] = ("member", filled(grid.shape, -1, np.int8, chunks),
                      {"long_name": "flight status", "flag_meanings": FLAG_MEANINGS,
                       "flag_values": np.arange(len(STATUS_NAMES), dtype=np.int8)})
    attrs = {"title": "apogee Monte Carlo dispersion", "source": f"apogee {__version__}",
             "history": f"{datetime.datetime.now(datetime.UTC):%Y-%m-%dT%H:%M:%SZ} dispersion",
             "Conventions": "CF-1.10", **grid.attrs(), **options.to_attrs()}
    if options.model == "fast":
        attrs.update(fast_check.compare(*grid.params_of(fast_check.spread(grid.size)),
                                        options, what="members"))
    return xr.Dataset(data, coords={"member": ("member", np.arange(grid.size),
                                               {"long_name": "member index"})}, attrs=attrs)


def dispersion(rocket, spec: DispersionSpec | None = None, *, members: int = 1000,
               seed: int = 0, options: SolverOptions | None = None, store=None,
               scheduler=None, workers: int | None = None, chunk_size: int = 4096,
               progress: bool = False, force: bool = False,
               on_chunk: Callable[[int, int], None] | None = None) -> xr.Dataset:
    """Fly ``members`` Monte Carlo draws of ``rocket`` (a Rocket or Design); the members.

    Parameters
    ----------
    spec : DispersionSpec, optional
        The uncertainties; the typical values of :data:`apogee.inputs.dispersion.TYPICAL`
        when None (the dataset's ``dispersion_typical_values`` attribute says so).
    members, seed : int
        Member ``i`` is drawn from (seed, i): the same members in one process, resumed, or
        on Dask, whatever ``chunk_size``.
    options : SolverOptions, optional
        To impact with the fast model by default (docs/model.md, "The fast model": the
        6-DOF until burnout and the attitude has settled, then a trimmed point mass, the
        6-DOF again over the apogee; each member's ``trim_time``, and the
        ``fast_model_check_*`` attributes of a sample flown both ways);
        ``SolverOptions(until="impact", model="6dof")`` flies the full 6-DOF.
    store, scheduler, workers, chunk_size, progress, on_chunk
        As for :func:`apogee.sweep.domain.design_domain`.
    """
    rocket = as_rocket(rocket)
    spec = spec if spec is not None else DispersionSpec.typical_values()
    if not isinstance(spec, DispersionSpec):
        raise InputError("spec", type(spec).__name__, "an apogee DispersionSpec")
    options = options or SolverOptions(until="impact", model="fast")
    check_chunk_size(chunk_size)
    grid = MemberGrid(rocket, spec, members, seed)
    if grid.size > MAX_MEMBERS and not force:
        raise InputError("members", members, f"at most {MAX_MEMBERS:,} (force=True / --force "
                         "for more)")
    check_memory(grid.size, bytes_in_memory=memory_per_member(False),
                 bytes_with_store=memory_per_member(True), store=store is not None,
                 parameter="members", value=members, what="members")
    ds = fly_grid(grid, options, compute=compute_members, empty=empty_members,
                  chunk_size=chunk_size, store=store, scheduler=scheduler, workers=workers,
                  progress=progress, on_chunk=on_chunk, desc="dispersion", unit="member")
    return with_places(ds, rocket.launch)


def _model(ds: xr.Dataset, ok: np.ndarray) -> dict:
    """The model that flew the members: its name, how many members the fast model's trimmed
    point mass took on, and its check on a sample (``fast_model_check_*``, None without)."""
    trim = np.asarray(ds.trim_time.values, float) if "trim_time" in ds else np.full(ok.shape,
                                                                                    np.nan)
    prefix = "fast_model_check_"
    check = {key[len(prefix):]: _number(v) if isinstance(v, float) else v
             for key, v in ds.attrs.items() if key.startswith(prefix)
             and key != prefix + "comment"}
    return {"name": ds.attrs.get("solver_model", "6dof"),
            "trimmed_members": int((ok & np.isfinite(trim)).sum()),
            "check": check or None}


def with_places(ds: xr.Dataset, launch) -> xr.Dataset:
    """The members with the pad and the Earth model as attributes (the statistics place the
    mean impact on the map from them)."""
    ds.attrs["earth"] = launch.earth
    if launch.site is None:
        return ds
    lat0, lon0 = launch.site
    ds.attrs["pad_latitude_deg"], ds.attrs["pad_longitude_deg"] = lat0, lon0
    ds.attrs["pad_sphere_radius_m"] = (gaussian_radius(lat0) + launch.site_altitude
                                       if launch.earth == "wgs84" else 0.0)  # 0: flat
    ds.attrs["pad_site_altitude_m"] = launch.site_altitude
    return ds


def _number(x):
    x = float(x)
    return x if np.isfinite(x) else None


def _body(ds: xr.Dataset, north: str, east: str, probabilities) -> dict | None:
    n = np.asarray(ds[north].values, float)
    e = np.asarray(ds[east].values, float)
    ok = np.asarray(ds.status.values) == L.OK
    n, e = np.where(ok, n, np.nan), np.where(ok, e, np.nan)
    landed = np.isfinite(n) & np.isfinite(e)
    if not landed.any():
        return None
    if landed.sum() < 3:
        return _few(ds, north, n[landed], e[landed])
    d = st.dispersion_ellipses(n, e, probabilities)
    std = np.sqrt(np.diag(d.covariance_m2))
    rng = np.hypot(n, e)
    return {"members": d.n, "mean_north_m": d.center_north_m, "mean_east_m": d.center_east_m,
            "std_north_m": float(std[0]), "std_east_m": float(std[1]),
            "correlation": float(d.covariance_m2[0][1] / (std[0] * std[1]))
            if std[0] > 0 and std[1] > 0 else 0.0,
            "mean_range_m": _number(np.nanmean(rng)),
            "max_range_m": _number(np.nanmax(rng)),
            "covariance_m2": [[float(v) for v in row] for row in d.covariance_m2],
            "ellipses": [{"probability": x["probability"], "semi_major_m": x["semi_major_m"],
                          "semi_minor_m": x["semi_minor_m"],
                          "orientation_deg": x["orientation_deg"],
                          "scale_sigma": x["scale_sigma"]} for x in d.ellipses],
            "cep_m": d.cep_empirical_m, "cep_gaussian_m": d.cep_gaussian_m,
            **_mean_place(ds, north, d.center_north_m, d.center_east_m)}


def _few(ds: xr.Dataset, north: str, n: np.ndarray, e: np.ndarray) -> dict:
    """The impacts of one or two members: what they give (the mean point, the ranges, with
    two the standard deviations), the keys of :func:`_body` for the rest null and no ellipse
    (a covariance and its ellipses need three)."""
    std = np.std([n, e], axis=1, ddof=1) if n.size > 1 else (None, None)
    rng = np.hypot(n, e)
    center = float(np.mean(n)), float(np.mean(e))
    return {"members": int(n.size), "mean_north_m": center[0], "mean_east_m": center[1],
            "std_north_m": None if std[0] is None else float(std[0]),
            "std_east_m": None if std[1] is None else float(std[1]),
            "correlation": None, "mean_range_m": float(np.mean(rng)),
            "max_range_m": float(np.max(rng)), "covariance_m2": None, "ellipses": [],
            "cep_m": None, "cep_gaussian_m": None, **_mean_place(ds, north, *center)}


def _mean_place(ds: xr.Dataset, north: str, center_north: float, center_east: float) -> dict:
    """The mean impact as latitude and longitude, when the members have them."""
    name = north.replace("_north", "")
    if f"{name}_latitude" not in ds or "pad_latitude_deg" not in ds.attrs:
        return {}
    lat, lon, _, _ = geographic(ds.attrs["pad_latitude_deg"], ds.attrs["pad_longitude_deg"],
                                center_north, center_east, ds.attrs["pad_sphere_radius_m"],
                                ds.attrs["pad_site_altitude_m"])
    return {"mean_latitude_deg": float(lat), "mean_longitude_deg": float(lon)}


def statistics(ds: xr.Dataset, *, probabilities=PROBABILITIES, confidence: float = 0.95
               ) -> dict:
    """The statistics of a dispersion (see the module docstring), JSON-ready, SI units.

    Every key is always present; a figure the members cannot give (the spread of one member,
    anything of none that flew) is None; a body that one or two members brought down has its
    mean impact and ranges but no covariance, ellipse or CEP (they need three), and one that
    none brought down no entry in ``bodies``."""
    if not isinstance(ds, xr.Dataset) or any(v not in ds for v in STATISTICS_VARIABLES):
        raise InputError("ds", type(ds).__name__, "the members of a dispersion (an xarray "
                         "Dataset made by apogee.analysis.dispersion.dispersion)")
    status = np.asarray(ds.status.values)
    ok = status == L.OK
    counts = {STATUS_NAMES[int(c)]: int((status == c).sum()) for c in np.unique(status)
              if c >= 0 and c != L.OK}
    apogee = np.where(ok, np.asarray(ds.apogee.values, float), np.nan)
    s = st.summary_stats(apogee, (1, 5, 50, 95, 99), confidence=confidence)
    out = {"members": int(status.size), "flown": int(ok.sum()), "failed": int((~ok).sum()),
           "not_flown_yet": int((status < 0).sum()), "failed_by_status": counts,
           "seed": ds.attrs.get("seed"), "dispersion": ds.attrs.get("dispersion"),
           "typical_values": bool(ds.attrs.get("dispersion_typical_values", 0)),
           "apogee_mean_m": _number(s.mean), "apogee_std_m": _number(s.std)}
    for p in s.percentiles:
        tag = f"p{int(p.percentile):02d}"
        out[f"apogee_{tag}_m"] = _number(p.value)
        out[f"apogee_{tag}_interval_m"] = [_number(p.low), _number(p.high)]
    margin = np.where(ok, np.asarray(ds.min_static_margin.values, float), np.nan) \
        if "min_static_margin" in ds else np.full(status.shape, np.nan)
    m = st.summary_stats(margin, (1, 50), confidence=confidence) if np.isfinite(margin).any() \
        else None
    out["min_static_margin_least_cal"] = _number(np.nanmin(margin)) if m else None
    out["min_static_margin_p01_cal"] = _number(m.percentiles[0].value) if m else None
    out["min_static_margin_p50_cal"] = _number(m.percentiles[1].value) if m else None
    flutter = np.where(ok, np.asarray(ds.min_flutter_margin.values, float), np.nan) \
        if "min_flutter_margin" in ds else np.full(status.shape, np.nan)
    f = st.summary_stats(flutter, (1, 50), confidence=confidence) \
        if np.isfinite(flutter).any() else None
    out["min_flutter_margin_least"] = _number(np.nanmin(flutter)) if f else None
    out["min_flutter_margin_p01"] = _number(f.percentiles[0].value) if f else None
    out["min_flutter_margin_p50"] = _number(f.percentiles[1].value) if f else None
    out["model"] = _model(ds, ok)
    out["confidence"] = confidence
    out["members_needed_99_73"] = st.members_needed(0.9973, confidence)
    out["bodies"] = {}
    for name, north, east in BODIES:
        body = _body(ds, north, east, probabilities)
        if body is not None:
            out["bodies"][name] = body
    rocket = out["bodies"].get("rocket")
    for key in ("mean_north_m", "mean_east_m", "std_north_m", "std_east_m",
                "mean_latitude_deg", "mean_longitude_deg"):
        out[f"impact_{key}"] = rocket.get(key) if rocket else None
    out["ellipses"] = rocket["ellipses"] if rocket else []
    out["cep_m"] = rocket["cep_m"] if rocket else None
    return out
