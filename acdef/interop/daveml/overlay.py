"""The overlay YAML of an import: deep-merged into the documents, and what it replaces.

An overlay supplies what no DAVE-ML file gives (mass, limits, trim, engine dynamics): mappings
merge recursively, lists of mappings by ``name``/``id``, key ``engine`` merges into the engine
documents.  :func:`finish` then drops the placeholders the overlay replaced.
"""

from __future__ import annotations

import copy
from typing import Any

from acdef.interop.daveml.bind import Doc
from acdef.interop.daveml.documents import DaveImport
from acdef.interop.daveml.mapping import PLACEHOLDER_REF


def merge(base: Any, over: Any) -> Any:
    """Deep merge: mappings recursively (``null`` deletes a key), lists of mappings by ``name``/``id``
    (new items appended), other values replaced."""
    if isinstance(base, dict) and isinstance(over, dict):
        out = dict(base)
        for k, v in over.items():
            if v is None:
                out.pop(k, None)
            elif k in out:
                out[k] = merge(out[k], v)
            else:
                out[k] = copy.deepcopy(v)
        return out
    if isinstance(base, list) and isinstance(over, list) and all(isinstance(x, dict) for x in base + over):
        items = [dict(x) for x in base]
        for item in over:
            key = "name" if "name" in item else ("id" if "id" in item else None)
            hit = next((i for i, x in enumerate(items) if key and x.get(key) == item[key]), None) if key else None
            if hit is None:
                items.append(copy.deepcopy(item))
            else:
                items[hit] = merge(items[hit], item)
        return items
    return copy.deepcopy(over)


def apply_overlay(res: DaveImport, overlay: Doc | None) -> None:
    """Merge ``overlay`` into the documents of ``res`` (key ``engine``: into each engine; the rest
    into the aircraft, or into the engines when there is no aircraft), then :func:`finish`."""
    if overlay:
        eng_over = overlay.get("engine")
        ac_over = {k: v for k, v in overlay.items() if k != "engine"}
        if res.aircraft is not None and ac_over:
            res.aircraft = merge(res.aircraft, ac_over)
        elif ac_over and res.aircraft is None:
            res.engines = {e: merge(d, ac_over) for e, d in res.engines.items()}
        if eng_over:
            res.engines = {e: merge(d, eng_over) for e, d in res.engines.items()}
    finish(res, overlay or {})


def _overridden(key: tuple[str, ...], overlay: Doc) -> bool:
    kind = key[0]
    if kind in ("mass", "geometry", "coefficients"):
        return key[1] in (overlay.get(kind) or {})
    if kind == "controls":
        return any(isinstance(c, dict) and c.get("name") == key[1] and ("min" in c or "max" in c)
                   for c in overlay.get("controls") or [])
    if kind == "trim":
        return "trim" in overlay
    if kind == "engine":
        e = overlay.get("engine") or {}
        return "command" in e and "power_dot" in e
    return False


def _sources(doc: Any) -> set[str]:
    out: set[str] = set()
    if isinstance(doc, dict):
        for k, v in doc.items():
            if k == "source" and isinstance(v, str):
                out.add(v)
            else:
                out |= _sources(v)
    elif isinstance(doc, list):
        for v in doc:
            out |= _sources(v)
    return out


def finish(res: DaveImport, overlay: Doc) -> None:
    """Drop placeholders the overlay replaced; note the rest; keep only references in use."""
    left = [(k, t) for k, t in res.placeholders if not _overridden(k, overlay)]
    res.placeholders = left
    for e, doc in res.engines.items():
        if _overridden(("engine", e), overlay) and "lag_rate" not in str(doc.get("power_dot", "")):
            doc["constants"] = [b for b in doc.get("constants", []) if set(b.get("values", {})) != {"lag_rate"}
                                or b.get("source") != PLACEHOLDER_REF]
            if not doc["constants"]:
                del doc["constants"]
    docs = ([res.aircraft] if res.aircraft is not None else []) + list(res.engines.values())
    for doc in docs:
        meta = doc["meta"]
        if left and doc is res.aircraft or (left and res.aircraft is None):
            meta["notes"] = (meta.get("notes", "") + " PLACEHOLDERS (no imported DAVE-ML file gives these; reference"
                             f" {PLACEHOLDER_REF}): " + "; ".join(t for _, t in left) + ".").strip()
        used = _sources(doc)
        meta["references"] = [r for r in meta.get("references", []) if r.get("id") != PLACEHOLDER_REF
                              or PLACEHOLDER_REF in used]
