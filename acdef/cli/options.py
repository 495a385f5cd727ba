"""Option parsing and output shared by the commands: number lists, name=value pairs, ``--set``,
the trim options, ``--json`` / text output."""

from __future__ import annotations

import argparse
import json
import math
from typing import Any

import numpy as np
import yaml

from acdef.compile import build
from acdef.dynamics.plant import FloatArray, Plant
from acdef.dynamics.trim import TrimResult, trim
from acdef.errors import UsageError
from acdef.format.yamlio import safe_load as yaml_value


def floats(text: str, what: str) -> list[float]:
    """``1,2.5,-3`` -> [1.0, 2.5, -3.0]; ``what`` names the option in the error."""
    try:
        return [float(v) for v in text.split(",") if v.strip() != ""]
    except ValueError:
        raise UsageError(f"{what}: expected comma-separated numbers, got '{text}'") from None


def pairs(text: str | None, what: str) -> dict[str, float]:
    """``a=1,b=2`` -> {'a': 1.0, 'b': 2.0}; a name given twice is an error."""
    out: dict[str, float] = {}
    if not text:
        return out
    for item in text.split(","):
        if "=" not in item:
            raise UsageError(f"{what}: expected name=value[,name=value...], got '{item}'")
        k, v = item.split("=", 1)
        if k.strip() in out:
            raise UsageError(f"{what}: '{k.strip()}' is given twice")
        try:
            out[k.strip()] = float(v)
        except ValueError:
            raise UsageError(f"{what}: '{v}' is not a number (in '{item}')") from None
    return out


def sets(items: list[str] | None) -> dict[str, Any]:
    """``--set path=value`` items -> {path: YAML value}."""
    out: dict[str, Any] = {}
    for it in items or []:
        if "=" not in it:
            raise UsageError(f"--set: expected path=value, got '{it}'")
        k, v = it.split("=", 1)
        try:
            out[k.strip()] = yaml_value(v)
        except yaml.YAMLError:
            raise UsageError(f"--set {k}: cannot parse value '{v}'") from None
    return out


def integers(text: str | None, what: str, default: tuple[int, ...]) -> tuple[int, ...]:
    """``3,2,1,1`` -> (3, 2, 1, 1); ``default`` when not given."""
    if not text:
        return default
    try:
        return tuple(int(v) for v in text.split(","))
    except ValueError:
        raise UsageError(f"{what}: expected comma-separated integers, got '{text}'") from None


def load_plant(args: argparse.Namespace) -> Plant:
    """The aircraft named by ``args.aircraft`` with ``args.set`` applied."""
    return Plant(build.load(args.aircraft, sets(args.set)))


def jsonable(o: object) -> Any:
    """``json.dumps`` default: NumPy arrays and scalars as plain lists and numbers."""
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    raise TypeError(type(o))


def emit(args: argparse.Namespace, obj: object, text: str) -> None:
    """Print ``obj`` as JSON with ``--json``, else ``text``."""
    if args.json:
        print(json.dumps(obj, indent=2, default=jsonable))
    else:
        print(text)


def num(v: Any) -> float | None:
    """A model output (Python or NumPy scalar) as a finite float, or None (JSON null) for nan/inf."""
    f = float(v)
    return f if math.isfinite(f) else None


# -- trim options (trim, linearize, sim) -------------------------------------------------

def run_trim(pl: Plant, args: argparse.Namespace) -> TrimResult:
    """Trim at ``--vt --h --gamma --turn-rate`` with ``--free`` / ``--fix``.

    A :class:`~acdef.dynamics.trim.TrimError` propagates (``main`` reports it); the result
    may not have converged.
    """
    for opt in ("vt", "h", "gamma", "turn_rate"):
        v = getattr(args, opt)
        if v is not None and not math.isfinite(v):
            raise UsageError(f"--{opt.replace('_', '-')}: must be a finite number, got {v}")
    if args.vt is not None and not args.vt > 0:
        raise UsageError(f"--vt: airspeed must be positive, got {args.vt:g}")
    free = [s.strip() for s in args.free.split(",")] if args.free else None
    return trim(pl, args.vt, args.h, args.gamma, args.turn_rate, free, pairs(args.fix, "--fix"))


def trim_obj(pl: Plant, res: TrimResult) -> dict[str, Any]:
    """The JSON form of a trim result."""
    return {"aircraft": pl.name, "converged": bool(res.converged), "iterations": res.iterations,
            "x": res.x.tolist(), "u": res.u.tolist(), "state_names": pl.state_names,
            "control_names": pl.control_names, "residuals": res.residuals,
            "max_residual": max(abs(v) for v in res.residuals.values()), "free": res.free,
            "gamma_deg": math.degrees(res.gamma), "turn_rate_deg_s": math.degrees(res.turn_rate),
            "at_limit": res.at_limit, "message": res.message}


def trim_text(pl: Plant, res: TrimResult) -> str:
    """The text form of a trim result: message, states and controls with units, residuals."""
    lines = [res.message, f"iterations: {res.iterations}", "x:"]
    for n, unit, v in zip(pl.state_names, pl.state_units, res.x):
        extra = f"   ({math.degrees(v):.6f} deg)" if unit in ("rad", "rad/s") else ""
        lines.append(f"  {n:<10} {v:.10g} {unit}{extra}")
    lines.append("u:")
    lines += [f"  {n:<10} {v:.10g} {unit}" for n, v, unit in zip(pl.control_names, res.u, pl.control_units)]
    lines.append("residuals: " + "  ".join(f"{k}={v:.2e}" for k, v in res.residuals.items()))
    return "\n".join(lines)


# -- eval options ----------------------------------------------------------------------------

def xu_from_args(pl: Plant, args: argparse.Namespace) -> tuple[FloatArray, FloatArray]:
    """x and u from ``--x`` / ``--u`` (whole vectors), then ``--state`` / ``--control`` name=value."""
    x, u = pl.default_x(), np.zeros(pl.m)
    if args.x:
        v = floats(args.x, "--x")
        if len(v) != pl.n:
            raise UsageError(f"--x: expected {pl.n} values ({' '.join(pl.state_names)}), got {len(v)}")
        x = np.array(v)
    if args.u:
        v = floats(args.u, "--u")
        if len(v) != pl.m:
            raise UsageError(f"--u: expected {pl.m} values ({' '.join(pl.control_names)}), got {len(v)}")
        u = np.array(v)
    for opt, text, want in (("--state", args.state, "x"), ("--control", args.control, "u")):
        what = "state" if want == "x" else "control"
        given: dict[int, str] = {}
        for k, value in pairs(text, opt).items():
            as_given = k
            if k in ("alpha_deg", "beta_deg") and want == "x":
                k, value = k[:-4], math.radians(value)
            try:
                kind, i = pl.index(k)
            except KeyError:
                names = pl.state_names if want == "x" else pl.control_names + pl.control_symbols
                raise UsageError(f"{opt}: unknown name '{k}' (have: {', '.join(names)})") from None
            if kind != want:
                raise UsageError(f"{opt}: '{k}' is not a {what}")
            if i in given:
                raise UsageError(f"{opt}: '{as_given}' and '{given[i]}' set the same {what}")
            given[i] = as_given
            (x if kind == "x" else u)[i] = value
    return x, u
