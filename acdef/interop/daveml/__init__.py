"""DAVE-ML (AIAA S-119) import and export.

* :func:`import_daveml` -- DAVEfunc files -> acdef aircraft/engine documents, :func:`write_import`
  writes them as YAML, :func:`run_import` is ``acdef import-daveml`` (:mod:`.importer`, which
  documents the mapping table);
* :func:`export_daveml` -- an acdef aircraft -> DAVE-ML 2.0 text (:mod:`.exporter`);
* :func:`validate_dtd` -- check a DAVE-ML file against the DAVEfunc DTD without lxml (:mod:`.dtd`);
* :func:`parse_davefunc` / :class:`DaveParser` + :class:`DirectEvaluator` -- evaluate a DAVEfunc file
  directly (independently of the acdef translation; used to test it);
* :mod:`.mathml` -- MathML-2 <-> acdef expressions; :mod:`.xmlread` -- the located XML reader.

The importer's pipeline: :mod:`.parse` (XML -> :class:`DaveFile`) -> :mod:`.bind` (references,
classification, names, expressions; tables in :mod:`.tables`) -> :mod:`.checks` and
:mod:`.documents` (the YAML documents) -> :mod:`.overlay` -> :mod:`.writer`.
"""

from __future__ import annotations

from acdef.interop.daveml.documents import DaveImport
from acdef.interop.daveml.dtd import validate_dtd
from acdef.interop.daveml.exporter import export_daveml
from acdef.interop.daveml.importer import ImportRun, import_daveml, run_import
from acdef.interop.daveml.parse import DaveFile, DaveParser, parse_davefunc
from acdef.interop.daveml.refeval import DirectEvaluator
from acdef.interop.daveml.writer import write_import

__all__ = ["import_daveml", "write_import", "run_import", "ImportRun", "export_daveml", "validate_dtd",
           "parse_davefunc", "DaveParser", "DirectEvaluator", "DaveImport", "DaveFile"]
