"""YAML loading that remembers where every key and item came from (line, column)."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml

from acdef.errors import Issue, Loc, ModelError

#: (line, column), both 1-based
Position = tuple[int, int]


class Loader(yaml.SafeLoader):  # type: ignore[misc]  # PyYAML has no type information here (yaml is Any)
    """SafeLoader that also reads ``1e-6`` (no dot) as a float, as YAML 1.2 and JSON do."""


Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?(?:[eE][-+]?[0-9]+)
                |[-+]?(?:[0-9][0-9_]*)?\.[0-9_]+(?:[eE][-+]?[0-9]+)?
                |[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$""", re.X),
    list("-+0123456789."))


def safe_load(text: str) -> Any:
    """Parse YAML text with :class:`Loader` (used for --set values too)."""
    return yaml.load(text, Loader=Loader)


class Located:
    """Parsed YAML data plus a map from document path to (line, col), both 1-based."""

    def __init__(self, data: Any, positions: dict[Loc, Position], file: str,
                 values: dict[Loc, Position] | None = None):
        self.data = data
        self.positions = positions
        self.values = values or {}
        self.file = file
        self.lines: list[str] = []

    def value_where(self, loc: Loc, offset: int = 0) -> Position:
        """(line, col) of character ``offset`` of a scalar value's text (inside any quotes).

        A scalar folded over several lines is followed line by line: each line break of a
        plain or quoted multi-line scalar reads as one space, leading indentation dropped.
        """
        start = self.values.get(tuple(loc))
        if start is None:
            return self.where(loc)
        line, col = start
        lines = self.lines
        if line < len(lines) and lines[line - 1][col - 1:col] in ("|", ">"):  # block scalar: text on the next line
            line += 1
            col = len(lines[line - 1]) - len(lines[line - 1].lstrip()) + 1
        while line <= len(lines):
            text = lines[line - 1]
            seg = len(text.rstrip()) - (col - 1)
            if offset <= seg or line == len(lines):
                return line, col + offset
            offset -= seg + 1
            line += 1
            if line > len(lines):
                break
            nxt = lines[line - 1]
            col = len(nxt) - len(nxt.lstrip()) + 1
        return start

    def where(self, loc: Loc) -> Position:
        """Best (line, col) for ``loc``: the deepest prefix of the path that has a position."""
        loc = tuple(loc)
        while loc:
            if loc in self.positions:
                return self.positions[loc]
            loc = loc[:-1]
        return self.positions.get((), (1, 1))

    def issue(self, message: str, loc: Loc = (), code: str = "invalid") -> Issue:
        line, col = self.where(loc)
        return Issue(message, self.file, line, col, tuple(loc), code)


def _walk(node: yaml.Node, path: Loc, out: dict[Loc, Position], values: dict[Loc, Position]) -> None:
    """Record positions; a mapping key's own position wins over its value's."""
    out.setdefault(path, (node.start_mark.line + 1, node.start_mark.column + 1))
    if isinstance(node, yaml.ScalarNode):
        quoted = 1 if node.style in ('"', "'") else 0
        values[path] = (node.start_mark.line + 1, node.start_mark.column + 1 + quoted)
    elif isinstance(node, yaml.MappingNode):
        for k, v in node.value:
            out[path + (k.value,)] = (k.start_mark.line + 1, k.start_mark.column + 1)
            _walk(v, path + (k.value,), out, values)
    elif isinstance(node, yaml.SequenceNode):
        for i, v in enumerate(node.value):
            _walk(v, path + (i,), out, values)


def _duplicate_keys(node: yaml.Node, path: Loc) -> list[tuple[Loc, Any, Any]]:
    """(path, key node, first key node) for every repeated mapping key (YAML would keep the last)."""
    out = []
    if isinstance(node, yaml.MappingNode):
        seen: dict[str, Any] = {}
        for k, v in node.value:
            if isinstance(k, yaml.ScalarNode):
                if k.value in seen:
                    out.append((path + (k.value,), k, seen[k.value]))
                else:
                    seen[k.value] = k
            out += _duplicate_keys(v, path + (k.value,))
    elif isinstance(node, yaml.SequenceNode):
        for i, v in enumerate(node.value):
            out += _duplicate_keys(v, path + (i,))
    return out


def load_yaml(path: str | Path) -> Located:
    """Read a YAML file; raise :class:`ModelError` with a located message on syntax errors."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ModelError([Issue(f"cannot read file: {exc.strerror}", str(path), 0, 0, (), "io")]) from None
    except UnicodeDecodeError as exc:
        raise ModelError([Issue(f"not a UTF-8 text file (byte {exc.start})", str(path), 1, 1, (), "io")]) from None
    return load_yaml_text(text, str(path))


def load_yaml_text(text: str, file: str = "<input>") -> Located:
    try:
        node = yaml.compose(text, Loader=Loader)
        data = yaml.load(text, Loader=Loader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line, col = (mark.line + 1, mark.column + 1) if mark else (0, 0)
        msg = f"YAML syntax error: {exc.problem or exc.context}"
        raise ModelError([Issue(msg, file, line, col, (), "yaml_syntax")]) from None
    except yaml.YAMLError as exc:
        raise ModelError([Issue(f"YAML error: {exc}", file, 1, 1, (), "yaml_syntax")]) from None
    positions: dict[Loc, Position] = {}
    values: dict[Loc, Position] = {}
    if node is not None:
        dups = _duplicate_keys(node, ())
        if dups:
            raise ModelError([Issue(f"duplicate key '{k.value}' (first at line {first.start_mark.line + 1})", file,
                                    k.start_mark.line + 1, k.start_mark.column + 1, path, "duplicate_key")
                              for path, k, first in dups])
        _walk(node, (), positions, values)
    doc = Located(data, positions, file, values)
    doc.lines = text.splitlines()
    return doc
