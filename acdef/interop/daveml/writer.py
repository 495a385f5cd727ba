"""The YAML writer of an import: block style with flow-style rows, a comment header, the ``$schema`` line.

:func:`write_import` writes the aircraft and engine documents atomically, after loading them once
(in a temporary folder with the same layout) so that a file that would not load is never written.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml

from acdef.data import SCHEMA_DIR
from acdef.errors import Issue, ModelError
from acdef.format.schema import FILES
from acdef.interop.daveml.bind import Doc
from acdef.interop.daveml.documents import DaveImport
from acdef.io.atomic import atomic_write


class _Dumper(yaml.SafeDumper):  # type: ignore[misc]  # PyYAML has no type hints: SafeDumper is Any
    """SafeDumper with acdef's layout: long strings folded, number rows and small numeric maps inline."""


def _str(dumper: yaml.SafeDumper, s: str) -> Any:
    style = ">" if len(s) > 100 and "\n" not in s else None
    if "\n" in s:
        style = "|"
    return dumper.represent_scalar("tag:yaml.org,2002:str", s, style=style)


def _list(dumper: yaml.SafeDumper, data: list[Any]) -> Any:
    flow = all(not isinstance(x, dict) for x in data) and (
        all(isinstance(x, int | float) for x in data) or all(isinstance(x, list) for x in data) and len(data) < 4)
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flow or None)


def _dict(dumper: yaml.SafeDumper, data: dict[str, Any]) -> Any:
    small = len(data) <= 6 and all(isinstance(v, int | float | str) and len(str(v)) < 40 for v in data.values())
    flow = True if small and data and all(isinstance(v, int | float) for v in data.values()) else None
    return dumper.represent_mapping("tag:yaml.org,2002:map", data.items(), flow_style=flow)


_Dumper.add_representer(str, _str)
_Dumper.add_representer(list, _list)
_Dumper.add_representer(dict, _dict)


def dump_yaml(doc: Doc, header: str = "") -> str:
    """``doc`` as YAML text, ``header`` lines first as ``#`` comments."""
    body: str = yaml.dump(doc, Dumper=_Dumper, sort_keys=False, width=110, allow_unicode=True)
    lines = "".join(f"# {ln}".rstrip() + "\n" for ln in header.splitlines()) if header else ""
    return lines + body


def schema_ref(kind: str, path: str | Path) -> str:
    """The ``$schema`` path of a ``kind`` ('aircraft'/'engine') document written to ``path``: the
    package's JSON Schema (:data:`acdef.data.SCHEMA_DIR`, present in an installed wheel too),
    relative to the file's folder."""
    return os.path.relpath(SCHEMA_DIR / FILES[kind], Path(path).resolve().parent)


def write_import(res: DaveImport, out: str | Path, engine_out: Mapping[str, str | Path] | None = None,
                 header: str = "", validate: bool = True) -> list[Path]:
    """Write the aircraft (or engine) YAML and engine files atomically; with ``validate``, build the
    written model first (in a temporary folder) and raise :class:`ModelError` if it does not load."""
    def text(doc: Doc, path: Path) -> str:
        return dump_yaml(doc, f"yaml-language-server: $schema={schema_ref(doc['kind'], path)}\n" + header)

    out = Path(out)
    docs: list[tuple[Path, str]] = []
    if res.aircraft is not None:
        docs.append((out, text(res.aircraft, out)))
        for eng in res.aircraft.get("engines", []):
            doc = res.engines.get(eng["name"])
            if doc is not None:
                target = Path((engine_out or {}).get(eng["name"]) or (out.parent / eng["file"]))
                docs.append((target, text(doc, target)))
    else:
        if len(res.engines) != 1:
            raise ModelError([Issue("several engines and no aircraft: import each propulsion file on its own",
                                    str(out), 0, 0, (), "no_model")])
        docs.append((out, text(next(iter(res.engines.values())), out)))
    if validate:
        from acdef.compile import build

        with tempfile.TemporaryDirectory() as tmp:
            # the same layout as the targets, below a folder deep enough for any '../' in the paths
            rels = [Path(os.path.relpath(p.resolve(), out.resolve().parent)) for p, _ in docs]
            depth = max(sum(part == ".." for part in r.parts) for r in rels)
            base = Path(tmp).joinpath(*(["d"] * depth))
            for rel, (_, body) in zip(rels, docs):
                target = Path(os.path.normpath(base / rel))
                target.parent.mkdir(parents=True, exist_ok=True)
                target.write_text(body, encoding="utf-8")
            probe = base / out.name
            if res.aircraft is not None:
                b = build.load(probe)
                from acdef.dynamics.checkcases import run_checks

                results, issues = run_checks(b)
                if issues:
                    raise ModelError(issues)
                res.failed_checks = [r for r in results if not r.passed]
            else:
                issues = build.validate_engine_file(probe)
                if issues:
                    raise ModelError(issues)
    written: list[Path] = []
    for p, body in docs:
        p.parent.mkdir(parents=True, exist_ok=True)
        atomic_write(p, body.encode("utf-8"))
        written.append(p)
    return written
