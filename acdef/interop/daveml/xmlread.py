"""The one XML reader of the DAVE-ML code: :mod:`xml.parsers.expat` into located :class:`XNode` trees.

Every element remembers the 1-based line and column of its start tag, so that every problem is
reported as ``file:line:col``.  External DTDs are never fetched.  Elements nest at most
:data:`acdef.io.limits.MAX_NESTING` deep (deeper is an :class:`XMLSyntaxError` at the first element
too deep, code ``too_deep``), so that everything that walks a tree by recursion -- MathML
translation and evaluation, the DTD validator, the writer -- stays far inside Python's stack.
Files are read through :func:`acdef.io.untrusted.read_bytes` (regular files, bounded size).

Two readings of the same text:

* ``parse_xml_bytes(data)`` (the importer, MathML): namespaces resolved and dropped -- ``tag`` is
  the local name, the namespace URI goes to ``ns``, attribute names lose their prefix and
  ``xmlns`` declarations do not appear (DAVE-ML and MathML element names do not clash);
* ``parse_xml_bytes(data, namespaces=False)`` (the DTD validator): names exactly as written
  (``xlink:href``, ``xmlns`` attributes kept), which is what a DTD declares.
"""

from __future__ import annotations

import xml.parsers.expat
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

from acdef.io.limits import MAX_NESTING
from acdef.io.untrusted import read_bytes


@dataclass(eq=False)
class XNode:
    """An XML element: ``tag``, ``attrib``, ``children``, ``text`` before the first child,
    ``tail`` after the element, 1-based ``line``/``col`` of its start tag, namespace URI ``ns``."""

    tag: str
    attrib: dict[str, str] = field(default_factory=dict)
    children: list[XNode] = field(default_factory=list)
    text: str = ""
    tail: str = ""
    line: int = 0
    col: int = 0
    ns: str = ""

    def find(self, tag: str) -> XNode | None:
        for c in self.children:
            if c.tag == tag:
                return c
        return None

    def findall(self, tag: str) -> list[XNode]:
        return [c for c in self.children if c.tag == tag]

    def itertext(self) -> str:
        """All character data inside, comments excluded (as ElementTree's itertext)."""
        out: list[str] = []
        todo: list[XNode | str] = [self]
        while todo:  # depth-first with an explicit stack: a node, then its children, then their tails
            top = todo.pop()
            if isinstance(top, str):
                out.append(top)
                continue
            out.append(top.text)
            for c in reversed(top.children):
                todo += [c.tail, c]
        return "".join(out)

    def own_text(self) -> str:
        """Character data directly inside this element (not inside its children)."""
        return self.text + "".join(c.tail for c in self.children)

    def iter(self) -> Iterator[XNode]:
        """This element and every element inside it, in document order."""
        todo = [self]
        while todo:
            n = todo.pop()
            yield n
            todo += reversed(n.children)


class XMLSyntaxError(Exception):
    """Not well-formed XML (``code`` ``xml_syntax``) or nested too deeply (``too_deep``), at
    1-based ``line``/``col``."""

    def __init__(self, message: str, line: int, col: int, code: str = "xml_syntax"):
        super().__init__(message)
        self.line, self.col, self.code = line, col, code


def _local(name: str) -> tuple[str, str]:
    ns, _, local = name.rpartition("}")
    return ns, local


def parse_xml_bytes(data: bytes, namespaces: bool = True) -> XNode:
    """Parse XML into an :class:`XNode` tree (see the module docstring for ``namespaces``);
    raise :class:`XMLSyntaxError` when it is not well-formed."""
    p = xml.parsers.expat.ParserCreate(namespace_separator="}") if namespaces else xml.parsers.expat.ParserCreate()
    stack: list[XNode] = []
    root: list[XNode] = []

    def start(name: str, attrs: dict[str, str]) -> None:
        if len(stack) >= MAX_NESTING:
            raise XMLSyntaxError(f"elements nest more than {MAX_NESTING} deep (the limit for DAVE-ML and MathML;"
                                 " split the expression into variables)", p.CurrentLineNumber,
                                 p.CurrentColumnNumber + 1, "too_deep")
        ns, tag = _local(name) if namespaces else ("", name)
        attrib = {_local(k)[1]: v for k, v in attrs.items()} if namespaces else dict(attrs)
        n = XNode(tag, attrib, line=p.CurrentLineNumber, col=p.CurrentColumnNumber + 1, ns=ns)
        (stack[-1].children if stack else root).append(n)
        stack.append(n)

    def end(name: str) -> None:
        stack.pop()

    def chars(data: str) -> None:
        if not stack:
            return
        cur = stack[-1]
        if cur.children:
            cur.children[-1].tail += data
        else:
            cur.text += data

    p.StartElementHandler = start
    p.EndElementHandler = end
    p.CharacterDataHandler = chars
    p.buffer_text = True
    try:
        p.Parse(data, True)
    except xml.parsers.expat.ExpatError as exc:
        raise XMLSyntaxError(f"XML syntax error: {xml.parsers.expat.ErrorString(exc.code)}", exc.lineno,
                             exc.offset + 1) from None
    return root[0]


def parse_xml(path: str | Path, namespaces: bool = True) -> XNode:
    """:func:`parse_xml_bytes` of a file (:class:`~acdef.io.untrusted.UnsafeFile` if it is not a
    regular file, is over the size limit or cannot be read)."""
    return parse_xml_bytes(read_bytes(path), namespaces)
