"""Commands that write other formats: ``codegen``, ``import-daveml``, ``export-daveml``."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from acdef.cli.options import emit, load_plant, sets
from acdef.errors import UsageError


def cmd_codegen(args: argparse.Namespace) -> int:
    from acdef import backends as codegen

    out = Path(args.output)
    if out.exists() and not out.is_dir():
        raise UsageError(f"-o: '{out}' exists and is not a directory")
    pl = load_plant(args)
    try:
        files = codegen.write(pl.built, args.target, out)
    except OSError as exc:
        raise UsageError(f"-o {out}: {exc.strerror or exc}") from None
    obj = {"aircraft": pl.name, "target": args.target, "files": [str(f) for f in files]}
    emit(args, obj, "\n".join(str(f) for f in files))
    return 0


def cmd_import_daveml(args: argparse.Namespace) -> int:
    from acdef.interop.daveml import run_import

    run = run_import(args.files, args.output, engine_out=args.engine_out, overlay=args.overlay, skip=args.skip or (),
                     internal=not args.no_internal, validate=not args.no_validate, sets=sets(args.set))
    for m in run.messages():
        print(f"acdef: {m}", file=sys.stderr)
    emit(args, run.summary(), run.report())
    return 1 if run.result.failed_checks else 0


def cmd_export_daveml(args: argparse.Namespace) -> int:
    from acdef.interop.daveml import export_daveml, validate_dtd
    from acdef.io.atomic import atomic_write

    out = Path(args.output)
    if not out.resolve().parent.is_dir():
        raise UsageError(f"-o: directory of '{out}' does not exist")
    if args.dtd and not Path(args.dtd).is_file():
        raise UsageError(f"--dtd: no such file '{args.dtd}'")
    text, warnings = export_daveml(args.aircraft, sets(args.set))
    atomic_write(out, text.encode("utf-8"))
    problems = validate_dtd(out, args.dtd) if args.dtd else []
    for w in warnings:
        print(f"acdef: warning: {w}", file=sys.stderr)
    for e in problems:
        print(f"{out}:{e.replace('line ', '', 1).replace(': ', ':0: ', 1)}", file=sys.stderr)
    obj = {"file": str(out), "warnings": warnings, "dtd": args.dtd, "dtd_errors": problems}
    emit(args, obj, f"wrote {out}" + (f" ({'valid' if not problems else f'{len(problems)} DTD errors'} against"
                                      f" {args.dtd})" if args.dtd else ""))
    return 1 if problems else 0
