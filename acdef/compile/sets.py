"""``--set path=value`` overrides, applied to a model's plain data before validation.

A path is dotted (``mass.xcg``, ``controls.aileron.max``, ``constants.0.values.CDo``); list items
go by index or by their ``name``.  A path that names nothing as written may be the tail of one
settable path (:func:`settable`): ``CDo`` reaches ``constants.0.values.CDo`` and ``aileron.max``
reaches ``controls.aileron.max`` when that is the only match.  Exact paths always win, so what a
path meant before short names existed it still means.
"""

from __future__ import annotations

import difflib
from typing import Any


class SetPathError(KeyError):
    """A ``--set`` path that names nothing (or several things); ``args[0]`` is the path,
    :attr:`detail` says why and lists the close matches."""

    def __init__(self, path: str, detail: str = "no such key in the model"):
        super().__init__(path)
        self.path = path
        self.detail = detail

    def __str__(self) -> str:
        return f"--set {self.path}: {self.detail}"


def settable(data: Any) -> list[tuple[str, Any]]:
    """Every settable scalar of a model's plain data as (dotted path, value), in file order.

    Numbers, booleans and expressions (strings under ``variables``, ``coefficients`` and
    ``outputs``) are listed, not ``meta``, ``checks`` or descriptions; lists of numbers (table data)
    are not walked.  List items are named by their ``name`` when they have one, else by index.
    """
    out: list[tuple[str, Any]] = []
    _walk(data, "", False, out)
    return out


_EXPRESSION_SECTIONS = ("variables", "coefficients", "outputs")
_NOT_LISTED = ("checks", "meta", "format_version")  # check cases test the model; they are not its settings
_TEXT_KEYS = ("description", "source", "units", "name", "symbol")


def _walk(node: Any, prefix: str, exprs: bool, out: list[tuple[str, Any]]) -> None:
    if isinstance(node, dict):
        for k, v in node.items():
            if isinstance(k, str) and not (not prefix and k in _NOT_LISTED) and k not in _TEXT_KEYS:
                _walk(v, f"{prefix}.{k}" if prefix else k, exprs or (not prefix and k in _EXPRESSION_SECTIONS), out)
    elif isinstance(node, list):
        if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in node):
            return  # table data and vectors: set them by index
        for i, v in enumerate(node):
            name = v.get("name") if isinstance(v, dict) else None
            key = name if isinstance(name, str) and name and "." not in name else str(i)
            _walk(v, f"{prefix}.{key}" if prefix else key, exprs, out)
    elif isinstance(node, (bool, int, float)) or (exprs and isinstance(node, str)):
        out.append((prefix, node))


def resolve(data: Any, path: str) -> str:
    """The full settable path that ``path`` is the tail of; :class:`SetPathError` when there is
    none (close matches listed) or more than one (all listed)."""
    paths = [p for p, _ in settable(data)]
    hits = [p for p in paths if any(p == t or p.endswith("." + t) for t in (path, path + ".expr"))]
    if len(hits) == 1:
        return hits[0]
    if hits:
        shown = ", ".join(hits[:8]) + (f" and {len(hits) - 8} more" if len(hits) > 8 else "")
        raise SetPathError(path, f"ambiguous: {shown} (give more of the path)")
    leaves = {p.rsplit(".", 1)[-1]: p for p in reversed(paths)}
    close = difflib.get_close_matches(path, paths, n=4, cutoff=0.6)
    close += [leaves[n] for n in difflib.get_close_matches(path.rsplit(".", 1)[-1], list(leaves), n=4, cutoff=0.6)
              if leaves[n] not in close]
    hint = f"; close matches: {', '.join(close[:5])}" if close else ""
    raise SetPathError(path, f"no such key or constant in the model{hint} (acdef info --settable lists them)")


def apply_sets(data: Any, sets: dict[str, Any]) -> None:
    """Apply overrides in place: ``path`` is dotted, list items by index or by their ``name``; a
    path that names nothing as written is looked up as a short name (:func:`resolve`).

    Raises :class:`SetPathError` (a :class:`KeyError`; argument: the path) when a path names
    nothing in ``data`` or a short name is ambiguous; a new key is only allowed below the top
    level.  :class:`IndexError` / :class:`TypeError` come from a bad index or a path through a scalar.
    """
    for path, value in sets.items():
        try:
            _apply(data, path, value)
        except KeyError:
            full = resolve(data, path)
            _apply(data, full, value)


def _apply(data: Any, path: str, value: Any) -> None:
    parts = path.split(".")
    node = data
    for k, part in enumerate(parts):
        last = k == len(parts) - 1
        if isinstance(node, list):
            key: Any = int(part) if part.isdigit() else _named_item(node, part, path)
        elif isinstance(node, dict):
            if part not in node and (not last or k == 0):
                raise KeyError(path)
            key = part
        else:
            raise KeyError(path)
        if last:
            node[key] = value
        else:
            node = node[key]


def _named_item(items: list[Any], name: str, path: str) -> int:
    for i, it in enumerate(items):
        if isinstance(it, dict) and it.get("name") == name:
            return i
    raise KeyError(path)
