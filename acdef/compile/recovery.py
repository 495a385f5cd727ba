"""Recovery from partial schema errors: the semantic problems of a file that also has schema errors,
so that one run reports both."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from acdef.compile.builder import Builder
from acdef.compile.expr import ExprError, one_line, parse
from acdef.compile.scope import caret
from acdef.errors import Issue, Loc, ModelError
from acdef.format.model import Aircraft
from acdef.format.yamlio import Located

#: stand-ins for invalid scalars, so the rest of a broken file can still be checked
_NEUTRAL = {"geometry": {"S": 1.0, "b": 1.0, "cbar": 1.0},
            "mass": {"weight": 1.0, "Ix": 1.0, "Iy": 1.0, "Iz": 1.0, "Ixz": 0.0, "xcg": 0.0, "xcg_ref": 0.0,
                     "h_eng": 0.0}}
_NAMED_SECTIONS = ("tables", "polynomials", "breakpoints", "variables", "outputs")
_LIST_SECTIONS = ("controls", "states", "engines", "checks")


def semantic_despite_schema(data: dict[str, Any], exc: ValidationError, doc: Located, path: Path,
                            reported: list[Issue]) -> list[Issue]:
    """The semantic problems of ``data`` besides the schema errors ``exc`` (already ``reported``).

    Entries with schema errors are set aside (a bad table, control, ...) or given neutral values
    (a bad inertia); what remains is built, and problems that only follow from something set aside
    (a name it would have defined) are not repeated.  When that is not possible, only expression
    syntax errors are added.
    """
    d = copy.deepcopy(data)
    dropped: set[str] = set()
    for e in exc.errors():
        if not _set_aside(d, tuple(e["loc"]), dropped):
            return syntax_issues(data, doc)
    for sect in _LIST_SECTIONS:
        if isinstance(d.get(sect), list):
            d[sect] = [it for it in d[sect] if it is not None]
    try:
        ac = Aircraft.model_validate(d)
        Builder(ac, doc, path).run()
    except ValidationError:
        return syntax_issues(data, doc)
    except ModelError as more:
        seen = {(i.line, i.col, i.message) for i in reported}
        return [i for i in more.issues if (i.line, i.col, i.message) not in seen
                and not any(f"'{n}'" in i.message for n in dropped)]
    return []


def _set_aside(d: dict[str, Any], loc: Loc, dropped: set[str]) -> bool:
    """Neutralise or drop the entry at ``loc`` (names it defined go to ``dropped``); False if impossible."""
    if not loc:
        return False
    sect = loc[0]
    node = d.get(str(sect))
    if sect in _NEUTRAL and isinstance(node, dict) and len(loc) > 1 and loc[1] in _NEUTRAL[str(sect)]:
        node[str(loc[1])] = _NEUTRAL[str(sect)][str(loc[1])]
    elif sect in _NAMED_SECTIONS and isinstance(node, dict) and len(loc) > 1 and loc[1] in node:
        dropped.add(str(loc[1]))
        del node[loc[1]]
    elif sect in _LIST_SECTIONS and isinstance(node, list) and len(loc) > 1 and isinstance(loc[1], int) \
            and loc[1] < len(node) and node[loc[1]] is not None:
        item = node[loc[1]]
        if isinstance(item, dict):
            dropped |= {str(item.get(k)) for k in ("name", "symbol", "state") if item.get(k)}
        node[loc[1]] = None
    else:
        return False
    return True


def syntax_issues(data: dict[str, Any], doc: Located) -> list[Issue]:
    """Expression syntax errors, reported beside schema errors (names need a valid model)."""
    found: list[tuple[Loc, str]] = []
    for sect in ("variables", "coefficients", "outputs"):
        block = data.get(sect)
        for n, v in block.items() if isinstance(block, dict) else ():
            loc: Loc = (sect, n)
            if isinstance(v, dict):
                v, loc = v.get("expr"), (sect, n, "expr")
            if isinstance(v, str):
                found.append((loc, v))
    states = data.get("states")
    for k, st in enumerate(states if isinstance(states, list) else []):
        for key in ("derivative", "trim"):
            if isinstance(st, dict) and isinstance(st.get(key), str):
                found.append((("states", k, key), st[key]))
    out = []
    for loc, text in found:
        try:
            parse(text)
        except ExprError as exc:
            lead = len(text) - len(text.lstrip())
            line, col = doc.value_where(loc, lead + exc.col)
            context = caret(one_line(text).strip(), exc.col) if exc.code == "syntax" else ""
            out.append(Issue(str(exc), doc.file, line, col, loc, exc.code, context))
    return out
