"""The ``acdef`` command line: list, info, validate, eval, trim, linearize, sim.

Every command takes ``--json`` and ``--set path=value``.  Bad input gives one located
line per problem and a non-zero exit (1: model or trim failure, 2: bad option).
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from pathlib import Path

import numpy as np
import yaml

from acdef import __version__
from acdef.compile import build
from acdef.dynamics.plant import Plant
from acdef.errors import EvaluationError, ModelError, UsageError
from acdef.format.yamlio import load_yaml
from acdef.format.yamlio import safe_load as yaml_value


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # one clear line, not a usage dump
        raise UsageError(f"{self.prog}: {message}")


def _floats(text: str, what: str) -> list[float]:
    try:
        return [float(v) for v in text.split(",") if v.strip() != ""]
    except ValueError:
        raise UsageError(f"{what}: expected comma-separated numbers, got '{text}'") from None


def _pairs(text: str | None, what: str) -> dict[str, float]:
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


def _sets(items: list[str]) -> dict:
    out = {}
    for it in items or []:
        if "=" not in it:
            raise UsageError(f"--set: expected path=value, got '{it}'")
        k, v = it.split("=", 1)
        try:
            out[k.strip()] = yaml_value(v)
        except yaml.YAMLError:
            raise UsageError(f"--set {k}: cannot parse value '{v}'") from None
    return out


def _load(args) -> Plant:
    return Plant(build.load(args.aircraft, _sets(args.set)))


def _emit(args, obj, text: str) -> None:
    if args.json:
        print(json.dumps(obj, indent=2, default=_jsonable))
    else:
        print(text)


def _jsonable(o):
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    raise TypeError(type(o))


def _num(v) -> float | None:
    v = float(v)
    return v if math.isfinite(v) else None


# -- commands ----------------------------------------------------------------------------

def cmd_list(args) -> int:
    rows = []
    for name in build.bundled_names():
        path = build.bundled_dir() / f"{name}.yaml"
        try:
            meta = (yaml.safe_load(path.read_text()) or {}).get("meta", {})
        except yaml.YAMLError:
            meta = {}
        rows.append({"name": name, "title": meta.get("name", ""), "path": str(path)})
    _emit(args, rows, "\n".join(f"{r['name']:<10} {r['title']}" for r in rows))
    return 0


def cmd_info(args) -> int:
    pl = _load(args)
    ac = pl.built.aircraft
    info = {
        "name": ac.meta.name, "description": ac.meta.description, "path": str(pl.path),
        "states": [{"name": s.name, "units": s.units} for s in pl.built.states],
        "controls": [{"name": c.name, "symbol": c.symbol, "units": c.units, "min": c.min, "max": c.max,
                      "trim_guess": c.trim_guess} for c in ac.controls],
        "tables": [{"name": t.name, "shape": list(t.values.shape), "extrapolate": t.extrapolate,
                    "source": t.source} for t in pl.program.tables],
        "engines": [{"name": e.name, "file": str(pl.built.engine_files.get(e.name, e.file)), "scale": e.scale,
                     "throttle": e.throttle, "state": e.state} for e in ac.engines],
        "geometry": ac.geometry.model_dump(), "mass": ac.mass.model_dump(),
        "references": [r.model_dump() for r in ac.meta.references],
        "trim": ac.trim.model_dump(),
        "checks": len(ac.checks), "ir_nodes": len(pl.program.nodes),
    }
    lines = [f"{ac.meta.name}  ({pl.path})", ac.meta.description, "", "states:"]
    lines += [f"  {i:2d} {s['name']:<12} {s['units']}" for i, s in enumerate(info["states"])]
    lines += ["controls:"]
    w = max(12, *(len(c["name"]) + 1 for c in info["controls"]))
    lines += [f"  {i:2d} {c['name']:<{w}} {c['symbol']:<5} {c['units']:<4} [{c['min']:g}, {c['max']:g}]"
              for i, c in enumerate(info["controls"])]
    lines += [f"tables: {len(info['tables'])}   engines: {', '.join(e['name'] for e in info['engines']) or 'none'}"
              f"   checks: {info['checks']}   IR nodes: {info['ir_nodes']}", "references:"]
    lines += [f"  [{r['id']}] {r['citation']}" for r in info["references"]]
    _emit(args, info, "\n".join(lines))
    return 0


def cmd_validate(args) -> int:
    from acdef.dynamics.checkcases import run_checks

    sets = _sets(args.set)
    report, failed = [], False
    for f in args.files:
        entry = {"file": f, "errors": [], "checks": []}
        report.append(entry)
        try:
            path = Path(f)
            data = load_yaml(path).data if path.is_file() else None
            if isinstance(data, dict) and data.get("kind") == "engine":
                issues = build.validate_engine_file(path)
                if issues:
                    raise ModelError(issues)
                if not args.json:
                    print(f"{f}: ok (engine file)")
                continue
            b = build.load(f, sets)
            results, issues = run_checks(b)
            if issues:
                raise ModelError(issues)
        except ModelError as exc:
            failed = True
            entry["errors"] = [str(i) for i in exc.issues]
            if not args.json:
                for i in exc.issues:
                    print(i, file=sys.stderr)
                n = len(exc.issues)
                print(f"{f}: {n} error{'s' if n != 1 else ''}", file=sys.stderr)
            continue
        except (OSError, yaml.YAMLError) as exc:
            failed = True
            entry["errors"] = [f"{f}:0:0: {exc}"]
            if not args.json:
                print(entry["errors"][0], file=sys.stderr)
            continue
        npass = sum(r.passed for r in results)
        for r in results:
            worst, err = r.worst()
            entry["checks"].append({"name": r.name, "passed": r.passed, "max_error": err, "worst_output": worst,
                                    "errors": r.errors, "actual": r.actual, "expected": r.expected,
                                    "tolerance": r.tolerance})
            if not args.json:
                status = "PASS" if r.passed else "FAIL"
                detail = "" if r.passed else "  " + ", ".join(
                    f"{k}: got {r.actual[k]:.10g}, expected {r.expected[k]:.10g} (|err| {r.errors[k]:.3g} >"
                    f" tol {r.tolerance[k]:.3g})" for k in r.errors if r.errors[k] > r.tolerance[k])
                print(f"  {status} {r.name}: max |error| {err:.3g} ({worst}){detail}")
        if npass != len(results):
            failed = True
        if not args.json:
            print(f"{f}: valid; checks {npass}/{len(results)} passed")
    if args.json:
        print(json.dumps(report, indent=2, default=_jsonable))
    return 1 if failed else 0


def _xu_from_args(pl: Plant, args) -> tuple[np.ndarray, np.ndarray]:
    x, u = pl.default_x(), np.zeros(pl.m)
    if args.x:
        v = _floats(args.x, "--x")
        if len(v) != pl.n:
            raise UsageError(f"--x: expected {pl.n} values ({' '.join(pl.state_names)}), got {len(v)}")
        x = np.array(v)
    if args.u:
        v = _floats(args.u, "--u")
        if len(v) != pl.m:
            raise UsageError(f"--u: expected {pl.m} values ({' '.join(pl.control_names)}), got {len(v)}")
        u = np.array(v)
    for opt, text, want in (("--state", args.state, "x"), ("--control", args.control, "u")):
        given: dict[int, str] = {}
        for k, v in _pairs(text, opt).items():
            as_given = k
            if k in ("alpha_deg", "beta_deg") and want == "x":
                k, v = k[:-4], math.radians(v)
            try:
                kind, i = pl.index(k)
            except KeyError:
                names = pl.state_names if want == "x" else pl.control_names + pl.control_symbols
                raise UsageError(f"{opt}: unknown name '{k}' (have: {', '.join(names)})") from None
            if kind != want:
                raise UsageError(f"{opt}: '{k}' is not a {'state' if want == 'x' else 'control'}")
            if i in given:
                raise UsageError(f"{opt}: '{as_given}' and '{given[i]}' set the same"
                                 f" {'state' if want == 'x' else 'control'}")
            given[i] = as_given
            (x if kind == "x" else u)[i] = v
    return x, u


def cmd_eval(args) -> int:
    pl = _load(args)
    x, u = _xu_from_args(pl, args)
    for c, v in zip(pl.built.controls, u):
        if not (c.min <= v <= c.max):
            print(f"acdef: warning: {c.name} = {v:g} is outside its limits [{c.min:g}, {c.max:g}]"
                  " (eval does not saturate)", file=sys.stderr)
    out = pl.evaluate(x, u)
    xdot = [_num(out[f"xdot.{s}"]) for s in pl.state_names]
    coeffs = {k: _num(out[k]) for k in ("CX", "CY", "CZ", "Cl", "Cm", "Cn")}
    thrust = {"total": _num(out["thrust"])} | {e.name: _num(out[f"thrust_{e.name}"]) for e in
                                                pl.built.aircraft.engines}
    skip = {"CX", "CY", "CZ", "Cl", "Cm", "Cn", "thrust"}
    outputs = {k: _num(v) for k, v in out.items() if not k.startswith(("xdot.", "trim.")) and k not in skip
               and np.ndim(v) == 0}
    obj = {"aircraft": pl.name, "states": dict(zip(pl.state_names, x.tolist())),
           "controls": dict(zip(pl.control_names, u.tolist())), "xdot": xdot, "coefficients": coeffs,
           "thrust": thrust, "outputs": outputs}
    def g(v, spec=".6g"):
        return "nan" if v is None else format(v, spec)

    lines = ["xdot:"] + [f"  {n:<10} {g(v, '.10g')}" for n, v in zip(pl.state_names, xdot)]
    lines += ["coefficients: " + "  ".join(f"{k}={g(v)}" for k, v in coeffs.items()),
              f"thrust: {g(thrust['total'])} lb",
              "outputs: " + "  ".join(f"{k}={g(outputs[k])}" for k in ("mach", "qbar", "ax", "ay", "az", "nz"))]
    if any(v is None for v in xdot):
        print("acdef: warning: some derivatives are not finite (nan/inf; JSON null) at this state", file=sys.stderr)
    _emit(args, obj, "\n".join(lines))
    return 0


def _trim(pl: Plant, args):
    from acdef.dynamics.trim import TrimError, trim

    for opt in ("vt", "h", "gamma", "turn_rate"):
        v = getattr(args, opt)
        if v is not None and not math.isfinite(v):
            raise UsageError(f"--{opt.replace('_', '-')}: must be a finite number, got {v}")
    if args.vt is not None and not args.vt > 0:
        raise UsageError(f"--vt: airspeed must be positive, got {args.vt:g}")
    free = [s.strip() for s in args.free.split(",")] if args.free else None
    fix = _pairs(args.fix, "--fix")
    try:
        res = trim(pl, args.vt, args.h, args.gamma, args.turn_rate, free, fix)
    except KeyError as exc:
        raise UsageError(f"--free/--fix: unknown or held name {exc}") from None
    except TrimError as exc:
        raise UsageError(f"trim: {exc}") from None
    return res


def _trim_obj(pl: Plant, res) -> dict:
    return {"aircraft": pl.name, "converged": bool(res.converged), "iterations": res.iterations,
            "x": res.x.tolist(), "u": res.u.tolist(), "state_names": pl.state_names,
            "control_names": pl.control_names, "residuals": res.residuals,
            "max_residual": max(abs(v) for v in res.residuals.values()), "free": res.free,
            "gamma_deg": math.degrees(res.gamma), "turn_rate_deg_s": math.degrees(res.turn_rate),
            "at_limit": res.at_limit, "message": res.message}


def _trim_text(pl: Plant, res) -> str:
    lines = [res.message, f"iterations: {res.iterations}", "x:"]
    for n, unit, v in zip(pl.state_names, pl.state_units, res.x):
        extra = f"   ({math.degrees(v):.6f} deg)" if unit in ("rad", "rad/s") else ""
        lines.append(f"  {n:<10} {v:.10g} {unit}{extra}")
    lines.append("u:")
    lines += [f"  {n:<10} {v:.10g} {c.units}" for n, v, c in zip(pl.control_names, res.u, pl.built.controls)]
    lines.append("residuals: " + "  ".join(f"{k}={v:.2e}" for k, v in res.residuals.items()))
    return "\n".join(lines)


def cmd_trim(args) -> int:
    pl = _load(args)
    res = _trim(pl, args)
    _emit(args, _trim_obj(pl, res), _trim_text(pl, res))
    if not res.converged:
        print(f"acdef: error: {res.message}", file=sys.stderr)
        return 1
    return 0


def cmd_linearize(args) -> int:
    from acdef.dynamics.linearize import linearize, partitions

    pl = _load(args)
    res = _trim(pl, args)
    if not res.converged:
        print(f"acdef: error: {res.message}", file=sys.stderr)
        return 1
    full = linearize(pl, res.x, res.u)
    parts = partitions(pl, full)
    which = ["lon"] if args.lon else (["lat"] if args.lat else ["lon", "lat"])
    obj = {"aircraft": pl.name, "trim": _trim_obj(pl, res)}
    text = [_trim_text(pl, res)]
    for w in which:
        lm = parts[w]
        obj[w] = {"states": lm.states, "controls": lm.controls, "outputs": lm.outputs, "A": lm.A, "B": lm.B,
                  "C": lm.C, "D": lm.D, "modes": lm.modes()}
        text.append(f"\n{'longitudinal' if w == 'lon' else 'lateral-directional'}: states {' '.join(lm.states)};"
                    f" controls {' '.join(lm.controls)}")
        for name, M, cols in (("A", lm.A, lm.states), ("B", lm.B, lm.controls)):
            text.append(f"{name} = " + " ".join(f"{c:>12}" for c in cols))
            text += [f"  {r:<8}" + " ".join(f"{v:12.5g}" for v in row) for r, row in zip(lm.states, M)]
        text.append("modes:")
        for md in lm.modes():
            if md["kind"] == "oscillatory":
                text.append(f"  {md['real']:.5g} +- {md['imag']:.5g}j  wn {md['wn']:.4g} rad/s  zeta {md['zeta']:.4g}")
            else:
                tc = md["time_constant"]
                text.append(f"  {md['real']:.5g}  time constant {tc:.4g} s" if tc else f"  {md['real']:.5g}")
    if not (args.lon or args.lat):
        obj["full"] = {"states": full.states, "controls": full.controls, "A": full.A, "B": full.B}
    _emit(args, obj, "\n".join(text))
    return 0


def cmd_sim(args) -> int:
    from acdef.dynamics import inputs
    from acdef.dynamics.simulate import plot_bytes, plot_formats, simulate, write_csv
    from acdef.io.atomic import atomic_write

    pl = _load(args)
    for opt in ("out", "plot"):
        p = getattr(args, opt)
        if p and not Path(p).resolve().parent.is_dir():
            raise UsageError(f"--{opt}: directory of '{p}' does not exist")
    if args.plot:
        fmt = Path(args.plot).suffix.lstrip(".").lower()
        if fmt not in plot_formats():
            raise UsageError(f"--plot: cannot write '.{fmt}' files (use one of {', '.join(sorted(plot_formats()))})")
    if args.pattern:
        try:
            pattern = [int(v) for v in args.pattern.split(",")]
        except ValueError:
            raise UsageError(f"--pattern: expected comma-separated integers, got '{args.pattern}'") from None
    else:
        pattern = [1, 1]
    res = _trim(pl, args)
    if not res.converged:
        print(f"acdef: error: cannot start from trim: {res.message}", file=sys.stderr)
        return 1
    if args.input:
        t_in, absolute, delta = inputs.read_csv(args.input, pl.control_names, pl.control_symbols)
        t = inputs.time_grid(args.dt, args.duration if args.duration_given else float(t_in[-1]))
        U = np.repeat(res.u[None], len(t), axis=0)
        for name, col in absolute.items():
            U[:, pl.control_names.index(name)] = np.interp(t, t_in, col)
        for name, col in delta.items():
            U[:, pl.control_names.index(name)] += np.interp(t, t_in, col)
    else:
        t = inputs.time_grid(args.dt, args.duration)
        U = np.repeat(res.u[None], len(t), axis=0)
        for opt in ("doublet", "step", "pulse"):
            name = getattr(args, opt)
            if not name:
                continue
            try:
                kind, j = pl.index(name)
            except KeyError:
                kind = None
            if kind != "u":
                raise UsageError(f"--{opt}: unknown control '{name}' (have: {', '.join(pl.control_names)})")
            if opt == "doublet":
                _, du = inputs.mksqw(args.amplitude, args.width, pattern, args.delay, args.dt, args.duration)
            elif opt == "step":
                _, du = inputs.step(args.amplitude, args.delay, args.dt, args.duration)
            else:
                _, du = inputs.pulse(args.amplitude, args.width, args.delay, args.dt, args.duration)
            U[:, j] += du
    traj = simulate(pl, res.x, t, U, args.method, deriv=_backend(pl, args.backend))
    if not np.all(np.isfinite(traj.x)):
        print("acdef: warning: the simulation produced non-finite states", file=sys.stderr)
    image = None
    if args.plot:
        name = args.doublet or args.step or args.pulse
        unit = pl.control_units[pl.index(name)[1]] if name else ""
        unit = "" if unit in ("nd", "") else f" {unit}"
        if args.doublet:
            what = f"{args.doublet} {'-'.join(map(str, pattern))} input, {args.amplitude:g}{unit}"
        elif args.step or args.pulse:
            what = f"{name} {'step' if args.step else 'pulse'}, {args.amplitude:g}{unit}"
        else:
            what = f"input {args.input}" if args.input else "trim hold"
        image = plot_bytes(traj, fmt, f"{pl.name}: {what}")
    if args.out:
        write_csv(traj, args.out)
    if image is not None:
        atomic_write(args.plot, image)
    final = dict(zip(pl.state_names, traj.x[-1].tolist()))
    obj = {"aircraft": pl.name, "rows": len(t), "method": args.method, "out": args.out, "plot": args.plot,
           "trim": _trim_obj(pl, res), "final_state": final}
    _emit(args, obj, f"{pl.name}: {len(t)} samples, {args.method}, dt {args.dt:g} s"
                     + (f" -> {args.out}" if args.out else "") + (f", {args.plot}" if args.plot else ""))
    return 0


def _backend(pl: Plant, name: str):
    """None for the interpreter, else a compiled deriv(x, u) (C falls back to NumPy without a compiler)."""
    if name == "interp":
        return None
    from acdef.backends import backend
    from acdef.backends.cache import CompileError

    try:
        return backend(pl, name)
    except CompileError as exc:
        raise UsageError(f"--backend {name}: {exc}") from None


def cmd_codegen(args) -> int:
    from acdef import backends as codegen

    out = Path(args.output)
    if out.exists() and not out.is_dir():
        raise UsageError(f"-o: '{out}' exists and is not a directory")
    pl = _load(args)
    try:
        files = codegen.write(pl.built, args.target, out)
    except OSError as exc:
        raise UsageError(f"-o {out}: {exc.strerror or exc}") from None
    obj = {"aircraft": pl.name, "target": args.target, "files": [str(f) for f in files]}
    _emit(args, obj, "\n".join(str(f) for f in files))
    return 0


def cmd_ir(args: argparse.Namespace) -> int:
    """Print the aircraft's IR program, one line per node (``--locations``: the YAML place of each)."""
    pl = _load(args)
    text = pl.program.text(locations=args.locations)
    if args.json:
        print(json.dumps({"aircraft": pl.name, "program": text}, indent=2))
    else:
        sys.stdout.write(text)
    return 0


def cmd_import_daveml(args) -> int:
    import os
    import time

    from acdef.interop.daveml import import_daveml, write_import

    out = Path(args.output)
    if not out.resolve().parent.is_dir():
        raise UsageError(f"-o: directory of '{out}' does not exist")
    for f in args.files:
        if not Path(f).is_file():
            raise UsageError(f"no such DAVE-ML file: '{f}'")
    overlay = None
    if args.overlay:
        if not Path(args.overlay).is_file():
            raise UsageError(f"--overlay: no such file '{args.overlay}'")
        overlay = load_yaml(args.overlay).data or {}
        if not isinstance(overlay, dict):
            from acdef.errors import Issue

            raise ModelError([Issue("an overlay file must be a YAML mapping", args.overlay, 1, 1, (), "not_mapping")])
    eng = Path(args.engine_out) if args.engine_out else out.with_name(f"{out.stem}-engine.yaml")
    if not eng.resolve().parent.is_dir():
        raise UsageError(f"--engine-out: directory of '{eng}' does not exist")
    rel = os.path.relpath(eng.resolve(), out.resolve().parent)
    t0 = time.perf_counter()
    res = import_daveml(args.files, overlay=overlay, skip=args.skip or (), engine_path=rel,
                        internal=not args.no_internal)
    sets = _sets(args.set)
    if sets and res.aircraft is not None:
        try:
            build._apply_sets(res.aircraft, sets)
        except (KeyError, IndexError, TypeError) as exc:
            raise UsageError(f"--set {exc.args[0] if exc.args else ''}: no such key in the imported model") from None
    t1 = time.perf_counter()
    header = ("Generated by: acdef import-daveml " + " ".join(Path(f).name for f in args.files)
              + (f" --overlay {Path(args.overlay).name}" if args.overlay else "")
              + "\nRegenerate rather than edit by hand; the mapping table is documented in acdef/daveml/importer.py.")
    engine_out = {e["name"]: Path(os.path.normpath(out.parent / e["file"]))
                  for e in (res.aircraft or {}).get("engines", [])}
    files = write_import(res, out, engine_out, header=header, validate=not args.no_validate)
    t2 = time.perf_counter()
    for w in res.warnings:
        print(f"acdef: warning: {w}", file=sys.stderr)
    if res.placeholders:
        what = sorted({".".join(map(str, k[:2])) for k, _ in res.placeholders})
        print(f"acdef: warning: {len(what)} values are placeholders the DAVE-ML files do not give ("
              f"{', '.join(what[:6])}{', ...' if len(what) > 6 else ''}); supply them with --overlay",
              file=sys.stderr)
    failed = res.failed_checks
    for r in failed:
        k, err = r.worst()
        print(f"acdef: error: the file's own check case '{r.name}' fails: {k} got {r.actual[k]:.10g}, expected"
              f" {r.expected[k]:.10g} (|err| {err:.3g} > tol {r.tolerance[k]:.3g})", file=sys.stderr)
    obj = {"files": [str(f) for f in files], "stats": res.stats, "warnings": res.warnings, "notes": res.notes,
           "import_seconds": t1 - t0, "write_seconds": t2 - t1, "failed_checks": [r.name for r in failed]}
    s = res.stats
    _emit(args, obj, "\n".join(f"wrote {f}" for f in files) + f"\n{s['variables']} variables, {s['tables']} tables,"
          f" {s['checks']} checks; import {t1 - t0:.2f} s, write{' + validate' if not args.no_validate else ''}"
          f" {t2 - t1:.2f} s")
    return 1 if failed else 0


def cmd_export_daveml(args) -> int:
    from acdef.interop.daveml import export_daveml, validate_dtd
    from acdef.io.atomic import atomic_write

    out = Path(args.output)
    if not out.resolve().parent.is_dir():
        raise UsageError(f"-o: directory of '{out}' does not exist")
    if args.dtd and not Path(args.dtd).is_file():
        raise UsageError(f"--dtd: no such file '{args.dtd}'")
    text, warnings = export_daveml(args.aircraft, _sets(args.set))
    atomic_write(out, text.encode("utf-8"))
    problems = validate_dtd(out, args.dtd) if args.dtd else []
    for w in warnings:
        print(f"acdef: warning: {w}", file=sys.stderr)
    for e in problems:
        print(f"{out}:{e.replace('line ', '', 1).replace(': ', ':0: ', 1)}", file=sys.stderr)
    obj = {"file": str(out), "warnings": warnings, "dtd": args.dtd, "dtd_errors": problems}
    _emit(args, obj, f"wrote {out}" + (f" ({'valid' if not problems else f'{len(problems)} DTD errors'} against"
                                       f" {args.dtd})" if args.dtd else ""))
    return 1 if problems else 0


# -- parser ------------------------------------------------------------------------------

def make_parser() -> argparse.ArgumentParser:
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--json", action="store_true", help="machine-readable output")
    common.add_argument("--set", action="append", default=[], metavar="PATH=VALUE",
                        help="override a value in the model, e.g. mass.xcg=0.3 (repeatable)")
    ap = _Parser(prog="acdef", description="Aircraft flight-dynamics models as data (NASA TM-2003-212145).")
    ap.add_argument("--version", action="version", version=f"acdef {__version__}")
    sub = ap.add_subparsers(dest="command", required=True, parser_class=_Parser)

    p = sub.add_parser("list", parents=[common], help="bundled aircraft")
    p.set_defaults(func=cmd_list)
    p = sub.add_parser("info", parents=[common], help="states, controls, tables, engines, references")
    p.add_argument("aircraft", help="bundled name (f16) or YAML path")
    p.set_defaults(func=cmd_info)
    p = sub.add_parser("validate", parents=[common], help="check files and run their check cases")
    p.add_argument("files", nargs="+", metavar="FILE")
    p.set_defaults(func=cmd_validate)

    p = sub.add_parser("eval", parents=[common], help="evaluate f(x, u) once (no saturation)")
    p.add_argument("aircraft")
    p.add_argument("--x", help="all states, comma-separated, in state order")
    p.add_argument("--u", help="all controls, comma-separated, in control order")
    p.add_argument("--state", help="name=value,... (alpha_deg/beta_deg accepted); applied on top of --x")
    p.add_argument("--control", help="name=value,... (names or symbols); applied on top of --u")
    p.set_defaults(func=cmd_eval)

    trim_opts = argparse.ArgumentParser(add_help=False)
    trim_opts.add_argument("--vt", type=float, help="airspeed, ft/s (default: the file's trim condition)")
    trim_opts.add_argument("--h", type=float, help="altitude, ft")
    trim_opts.add_argument("--gamma", type=float, help="flight-path angle, deg")
    trim_opts.add_argument("--turn-rate", type=float, help="turn rate, deg/s")
    trim_opts.add_argument("--free", help="comma-separated free states/controls (and 'gamma'); replaces the"
                                          " default set (alpha beta phi theta p q r and every control)")
    trim_opts.add_argument("--fix", help="name=value,... fixed states/controls (removed from the default free set)")

    p = sub.add_parser("trim", parents=[common, trim_opts], help="trim (Newton-Raphson, section III)")
    p.add_argument("aircraft")
    p.set_defaults(func=cmd_trim)
    p = sub.add_parser("linearize", parents=[common, trim_opts], help="A B C D at trim, modes")
    p.add_argument("aircraft")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--lon", action="store_true", help="longitudinal partition only")
    g.add_argument("--lat", action="store_true", help="lateral-directional partition only")
    p.set_defaults(func=cmd_linearize)

    p = sub.add_parser("sim", parents=[common, trim_opts], help="simulate from trim")
    p.add_argument("aircraft")
    src = p.add_mutually_exclusive_group()
    src.add_argument("--doublet", metavar="CONTROL", help="square-wave input on this control (mksqw)")
    src.add_argument("--step", metavar="CONTROL", help="step of --amplitude on this control after --delay")
    src.add_argument("--pulse", metavar="CONTROL", help="single pulse of --amplitude, --width s, after --delay")
    src.add_argument("--input", metavar="FILE.csv", help="time history: time, control columns")
    p.add_argument("--amplitude", type=float, default=1.0, help="deg (default 1)")
    p.add_argument("--width", type=float, default=2.0, help="unit pulse width, s (default 2)")
    p.add_argument("--pattern", help="integer pulse widths, e.g. 1,1 (doublet) or 3,2,1,1")
    p.add_argument("--delay", type=float, default=3.0, help="s (default 3)")
    p.add_argument("--dt", type=float, default=0.025, help="time step, s (default 0.025)")
    p.add_argument("--duration", type=float, default=None, help="s (default 10, or the input file's length)")
    p.add_argument("--method", choices=["euler", "rk2", "rk4", "ab3"], default="rk2",
                   help="integrator (default rk2, as the spec)")
    p.add_argument("--backend", choices=["interp", "numpy", "c"], default="interp",
                   help="evaluator: interpreter (reference), generated NumPy, or generated C")
    p.add_argument("--out", default="run.csv", help="CSV file to write (default run.csv; '' for none)")
    p.add_argument("--plot", default="run.png", help="plot to write, format from the suffix (default run.png;"
                                                   " '' for none)")
    p.set_defaults(func=cmd_sim)

    p = sub.add_parser("codegen", parents=[common], help="write the NumPy module or C99 header + source")
    p.add_argument("aircraft")
    p.add_argument("--target", choices=["numpy", "c"], required=True, help="numpy: acdef_NAME.py; c: .h + .c")
    p.add_argument("-o", "--output", required=True, metavar="DIR", help="directory to write (created if missing)")
    p.set_defaults(func=cmd_codegen)

    p = sub.add_parser("ir", parents=[common], help="print the expression IR program")
    p.add_argument("aircraft")
    p.add_argument("--locations", action="store_true", help="the YAML place each node came from")
    p.set_defaults(func=cmd_ir)
    p = sub.add_parser("import-daveml", parents=[common], help="DAVE-ML (AIAA S-119) DAVEfunc files -> acdef YAML")
    p.add_argument("files", nargs="+", metavar="FILE.dml", help="aero, propulsion and inertia DAVEfunc files")
    p.add_argument("-o", "--output", required=True, metavar="MODEL.yaml", help="aircraft (or engine) YAML to write")
    p.add_argument("--engine-out", metavar="ENGINE.yaml", help="engine file to write (default: MODEL-engine.yaml)")
    p.add_argument("--overlay", metavar="YAML", help="deep-merged into the result (limits, trim, engine dynamics)")
    p.add_argument("--skip", action="append", metavar="ELEMENT",
                   help="drop this unsupported element (e.g. uncertainty) instead of failing (repeatable)")
    p.add_argument("--no-internal", action="store_true", help="do not check staticShot internalValues")
    p.add_argument("--no-validate", action="store_true", help="write without loading the result first")
    p.set_defaults(func=cmd_import_daveml)
    p = sub.add_parser("export-daveml", parents=[common], help="acdef aircraft -> DAVE-ML 2.0 DAVEfunc")
    p.add_argument("aircraft", help="bundled name (f16) or YAML path")
    p.add_argument("-o", "--output", required=True, metavar="FILE.dml", help="DAVE-ML file to write")
    p.add_argument("--dtd", metavar="DAVEfunc.dtd", help="validate the written file against this DTD")
    p.set_defaults(func=cmd_export_daveml)
    return ap


_NUMBER = re.compile(r"^-(inf|nan|[\d.][\d.eE+\-]*)(,[-+]?[\w.+\-]*)*$", re.I)  # -1e9, -0.5,2,3


def _join_negative_numbers(argv: list[str]) -> list[str]:
    """``--h -1e9`` -> ``--h=-1e9``: argparse takes '-1e9' for an option, not a number."""
    out: list[str] = []
    for a in argv:
        if out and out[-1].startswith("--") and "=" not in out[-1] and _NUMBER.match(a):
            out[-1] = f"{out[-1]}={a}"
        else:
            out.append(a)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = make_parser()
    try:
        args = ap.parse_args(_join_negative_numbers(list(sys.argv[1:] if argv is None else argv)))
        if args.command == "sim":
            args.duration_given = args.duration is not None
            if args.duration is None:
                args.duration = 10.0
        return args.func(args)
    except UsageError as exc:
        print(f"acdef: error: {exc}", file=sys.stderr)
        return 2
    except ModelError as exc:
        for i in exc.issues:
            print(i, file=sys.stderr)
        return 1
    except EvaluationError as exc:
        print(f"acdef: error: {exc}", file=sys.stderr)
        return 1
    except OSError as exc:  # an output that cannot be written, a device that went away
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"acdef: error: {where}{exc.strerror or exc}", file=sys.stderr)
        return 1
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    sys.exit(main())
