"""DAVE-ML (AIAA S-119) import and export.

* :func:`import_daveml` -- DAVEfunc files -> acdef aircraft/engine documents (:mod:`.importer`,
  which documents the mapping table), :func:`write_import` writes them as YAML;
* :func:`export_daveml` -- an acdef aircraft -> DAVE-ML 2.0 text (:mod:`.exporter`);
* :func:`validate_dtd` -- check a DAVE-ML file against the DAVEfunc DTD without lxml;
* :func:`parse_davefunc` + :class:`DirectEvaluator` -- evaluate a DAVEfunc file directly
  (independently of the acdef translation; used to test it);
* :mod:`.mathml` -- MathML-2 <-> acdef expressions.
"""

from __future__ import annotations

from pathlib import Path

from acdef.errors import Issue, ModelError
from acdef.interop.daveml.exporter import export_daveml, validate_dtd
from acdef.interop.daveml.importer import DaveFile, DaveImport, DirectEvaluator, _Parser, import_daveml, write_import


def parse_davefunc(path: str | Path) -> DaveFile:
    """Parse one DAVEfunc file (raises :class:`ModelError` with located issues)."""
    issues: list[Issue] = []
    p = Path(path)
    f = _Parser(p, p.stem, issues, set()).parse()
    if issues or f is None:
        raise ModelError(issues)
    return f


__all__ = ["import_daveml", "write_import", "export_daveml", "validate_dtd", "parse_davefunc", "DirectEvaluator",
           "DaveImport", "DaveFile"]
