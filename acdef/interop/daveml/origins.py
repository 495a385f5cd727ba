"""Where each field of an imported document came from: the DAVE-ML element it was generated from.

:func:`write_import <acdef.interop.daveml.writer.write_import>` validates the documents it is about
to write by loading them from a temporary folder; the problems found there are located in files
that never reach the user.  :meth:`Origins.relocate` moves each onto the ``.dml`` element that
produced the field (``file:line:col`` of its start tag), naming the generated field and file.  A
field the overlay or ``--set`` changed is reported as theirs; a field with no single element (a
placeholder, the trim condition) points at the first file's ``<fileHeader>``.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from acdef.errors import Issue
from acdef.interop.daveml.xmlread import XNode

if TYPE_CHECKING:
    from acdef.interop.daveml.documents import Assembler

#: a place in a DAVE-ML file: (path, line, col), 1-based
Loc = tuple[str, int, int]
_MISSING = object()


def _at(f_path: Path, node: XNode | None) -> Loc:
    return (str(f_path), node.line, node.col) if node is not None else (str(f_path), 0, 0)


def _get(doc: Any, loc: tuple[Any, ...]) -> Any:
    for k in loc:
        try:
            doc = doc[k]
        except (KeyError, IndexError, TypeError):
            return _MISSING
    return doc


@dataclass
class Origins:
    """Field -> DAVE-ML element index of one import (see the module docstring).

    ``names`` maps (scope, acdef name) to the element of the variable, constant or table named so
    (scope ``""`` is the aircraft, an engine's name its engine document); ``fields`` maps
    (section, key) -- ``("coefficients", "CX")``, ``("mass", "Ix")``, ``("controls", "elevator")``,
    ``("checks", name)``, ... -- to the element that gives it; ``header`` is the first file's header.
    ``original`` holds the documents as the DAVE-ML files made them, to tell the overlay's and
    ``--set``'s values apart; ``overlay`` is the overlay file's path, if any."""

    header: Loc
    names: dict[tuple[str, str], Loc] = field(default_factory=dict)
    fields: dict[tuple[str, str], Loc] = field(default_factory=dict)
    original: dict[str, Any] = field(default_factory=dict)
    overlay: str = ""

    @classmethod
    def of(cls, asm: Assembler, aircraft: dict[str, Any] | None, engines: dict[str, dict[str, Any]]) -> Origins:
        """The index of an assembled import (``aircraft`` and ``engines`` as assembled, before any overlay)."""
        f0 = asm.files[0]
        hdr = f0.root.find("fileHeader")
        o = cls(_at(f0.path, hdr if hdr is not None else f0.root))
        for v in asm.vars.values():
            at = _at(v.f.path, v.d.node)
            scope = asm.scope_of.get(v.gid, v.engine)
            if v.name:
                o.names.setdefault((scope, v.name), at)
            if v.role in ("coef", "geometry", "mass", "cgoffset") or v.role == "input" and v.field:
                section = {"coef": "coefficients", "geometry": "geometry", "input": "states"}.get(v.role, "mass")
                key = "weight" if v.field == "mass" else "xcg_ref" if v.role == "cgoffset" else v.field
                o.fields.setdefault((section, key), at)
                if v.role == "input" and v.field in ("xcg", "xcg_ref"):
                    o.fields.setdefault(("mass", v.field), at)
            if v.control is not None:
                o.fields.setdefault(("controls", v.control["name"]), at)
        for e, info in asm.engines.items():
            for k in ("thrust", "command", "power_dot"):
                w = asm.vars.get(info.get(k) or "")
                if w is not None:
                    o.fields.setdefault((f"engine:{e}", k), _at(w.f.path, w.d.node))
                    if k == "thrust":
                        o.fields.setdefault(("engines", e), _at(w.f.path, w.d.node))
        for name, (fpath, node) in asm.tab.nodes.items():
            for scope in ["", *asm.engines]:
                o.names.setdefault((scope, name), _at(fpath, node))
        for f in asm.files:
            for shot in f.shots:
                o.fields.setdefault(("checks", shot.name), _at(f.path, shot.node))
        o.original = copy.deepcopy({"": aircraft, **{f"engine:{e}": d for e, d in engines.items()}})
        return o

    def locate(self, key: str, doc: dict[str, Any], loc: tuple[Any, ...]) -> tuple[Loc, bool]:
        """The element that gave field ``loc`` of document ``doc`` (``key`` ``""``: the aircraft,
        ``engine:NAME``: an engine), and whether the overlay or ``--set`` changed its value."""
        # repr: NaN equals NaN, and 1 differs from 1.0 and True as YAML tells them apart
        changed = bool(loc) and repr(_get(doc, loc)) != repr(_get(self.original.get(key), loc))
        if not loc:
            return self.header, changed
        section, name = loc[0], loc[1] if len(loc) > 1 else None
        if isinstance(name, int):  # a list item: controls, states, checks, engines by name, constants by value
            item = _get(doc, loc[:2])
            item = item if isinstance(item, dict) else {}
            values = list(item.get("values") or {}) if section == "constants" else []
            name = loc[3] if section == "constants" and len(loc) > 3 else values[0] if values else item.get("name")
        hits = (self.fields.get((section, str(name))), self.names.get((key.removeprefix("engine:"), str(name))),
                self.fields.get((key, section)))
        return next((h for h in hits if h is not None), self.header), changed

    def relocate(self, issue: Issue, key: str, doc: dict[str, Any], target: Path) -> Issue:
        """``issue`` (found in the temporary copy of ``target``) moved onto the DAVE-ML source."""
        (path, line, col), changed = self.locate(key, doc, tuple(issue.loc))
        where = f"in the imported {target.name}"
        if changed:
            where = f"a value set by {'the overlay or ' if self.overlay else ''}--set, {where}"
            path, line, col = (self.overlay or path), 0, 0
        return replace(issue, message=f"{issue.message} ({where})", file=path, line=line, col=col)
