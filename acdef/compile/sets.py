"""``--set path=value`` overrides, applied to a model's plain data before validation."""

from __future__ import annotations

from typing import Any


def apply_sets(data: Any, sets: dict[str, Any]) -> None:
    """Apply overrides in place: ``path`` is dotted, list items by index or by their ``name``.

    Raises :class:`KeyError` (argument: the path) when a path names nothing in ``data``; a new
    key is only allowed below the top level.  :class:`IndexError` / :class:`TypeError` come
    from a bad index or a path through a scalar.
    """
    for path, value in sets.items():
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
