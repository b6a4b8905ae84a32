"""Pieces every command shares: solver options, warnings as stderr lines, JSON output."""

from __future__ import annotations

import contextlib
import json
import math
import sys
import warnings

from apogee.errors import InputError
from apogee.text import printable
from apogee.units import parse_quantity


def add_solver_options(group, *, until: bool = False, model: str | None = None) -> None:
    """The solver's options; with ``model``, ``--model`` too, that model its default."""
    if model is not None:
        group.add_argument("--model", choices=("6dof", "fast"), default=model,
                           help=f"'6dof': the full 6-DOF throughout; 'fast': the 6-DOF until "
                           f"the attitude has settled, then a trimmed point mass where that "
                           f"holds (a normal-force slope, no lift, no roll forcing; after burnout "
                           f"with a thrust misalignment; docs/model.md) (default {model})")
    if until:
        group.add_argument("--until", choices=("apogee", "impact"), default="apogee",
                           help="stop at apogee (default) or fly to impact")
    group.add_argument("--rtol", default="1e-6", help="relative tolerance of each flight "
                       "(default 1e-6)")
    group.add_argument("--max-time", default="3600 s", help="longest flight time flown "
                       "(default 3600 s)")
    group.add_argument("--max-steps", help="step budget of each flight (default: "
                       "SolverOptions.max_steps, enough for any flight; a dense thrust curve is "
                       "reduced to its shape on reading)")


def solver_options(args, *, until: str | None = None):
    """The SolverOptions the options describe, errors in the options' terms."""
    from apogee.simulation.options import SolverOptions

    rtol = parse_quantity(args.rtol, "", name="--rtol")
    max_time = parse_quantity(args.max_time, "s", name="--max-time")
    steps = getattr(args, "max_steps", None)
    budget = {} if steps is None else {"max_steps": parse_quantity(steps, "",
                                                                   name="--max-steps")}
    try:
        return SolverOptions(until=until or getattr(args, "until", "apogee"), rtol=rtol,
                             max_time=max_time, model=getattr(args, "model", "6dof"),
                             **budget)
    except InputError as exc:
        flag = {"rtol": "--rtol", "max_time": "--max-time",
                "max_steps": "--max-steps"}.get(exc.parameter)
        if flag is None:
            raise
        raise InputError(flag, getattr(args, flag[2:].replace("-", "_")), exc.expected) \
            from None


#: Warnings printed so far by this run of the command line: each is printed once.
_SHOWN: set[str] = set()


def forget_warnings() -> None:
    """Start a new run of the command line (each warning is printed once per run)."""
    _SHOWN.clear()


@contextlib.contextmanager
def warnings_to_stderr(command: str):
    """Show the library's warnings (an unstable rocket flown anyway, an unusual input value)
    as one line each, once per run, control characters escaped."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            yield
        finally:
            for w in caught:
                text = printable(w.message)
                if issubclass(w.category, UserWarning) and text not in _SHOWN:
                    _SHOWN.add(text)
                    print(f"apogee {command}: warning: {text}", file=sys.stderr)


def _json_default(x):
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if hasattr(x, "item"):  # numpy scalars
        return x.item()
    raise TypeError(type(x).__name__)


def clean(x):
    """NaN and infinities as None, recursively: JSON has no NaN."""
    if isinstance(x, dict):
        return {k: clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [clean(v) for v in x]
    if hasattr(x, "item") and not isinstance(x, (str, bytes)):
        x = x.item()
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x


def print_json(obj) -> None:
    print(json.dumps(clean(obj), default=_json_default))
