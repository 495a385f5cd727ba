"""The one XML writer of the DAVE-ML code: :class:`~acdef.interop.daveml.xmlread.XNode` trees -> text.

Every character of text and of attribute values the exporter writes goes through :func:`escape`,
so the output is always well-formed XML 1.0, whatever a model's free text (names, descriptions,
citations, units) holds:

* ``& < >`` (and ``"`` in attributes) become entities; in attributes, tab, newline and carriage
  return become character references (a parser would otherwise turn them into spaces), and a
  carriage return in text becomes ``&#13;`` (a parser would otherwise turn it into a newline);
* characters XML 1.0 cannot carry at all, not even as character references -- the C0 controls
  other than tab, newline and carriage return, U+FFFE, U+FFFF and lone surrogates -- are written
  in a visible notation, ``\\x1b``, ``\\ufffe``, ``\\ud800``, and reported once per element and
  attribute in the caller's ``warnings``.  (The exact text still reaches a re-import where it
  matters: the ``acdef-binding`` JSON line of descriptions is pure ASCII.)

Element and attribute names come from the code, never from a model.  A tree nested deeper than
:data:`~acdef.io.limits.MAX_NESTING` (which the reader would refuse) is a :class:`NestingError`.
"""

from __future__ import annotations

import re

from acdef.interop.daveml.xmlread import XNode
from acdef.io.limits import MAX_NESTING


class NestingError(ValueError):
    """A tree that nests deeper than :data:`~acdef.io.limits.MAX_NESTING` elements."""

#: characters that XML 1.0 does not allow anywhere in a document (its ``Char`` production)
NOT_XML = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ud800-\udfff\ufffe\uffff]")
_ENTITIES = {"&": "&amp;", "<": "&lt;", ">": "&gt;"}
_ATTR = _ENTITIES | {'"': "&quot;", "\n": "&#10;", "\r": "&#13;", "\t": "&#9;"}
_TEXT = _ENTITIES | {"\r": "&#13;"}
_SPECIAL = {False: re.compile("[&<>\r]"), True: re.compile("[&<>\"\n\r\t]")}


def visible(ch: str) -> str:
    """A character XML cannot carry, as ``\\xNN`` (below U+0100) or ``\\uNNNN``."""
    c = ord(ch)
    return f"\\x{c:02x}" if c < 0x100 else f"\\u{c:04x}"


def escape(s: str, attr: bool = False, where: str = "", warnings: list[str] | None = None) -> str:
    """``s`` as XML character data (``attr``: as a double-quoted attribute value), see the module
    docstring.  When ``s`` holds characters XML cannot carry and ``warnings`` is given, one warning
    naming ``where`` (e.g. ``<fileHeader name>``) is added, unless it is there already."""
    if NOT_XML.search(s):
        s = NOT_XML.sub(lambda m: visible(m.group()), s)
        if warnings is not None:
            msg = (f"{where or 'text'}: characters XML 1.0 cannot carry (control characters, U+FFFE/U+FFFF,"
                   " lone surrogates) are written as \\xNN / \\uNNNN")
            if msg not in warnings:
                warnings.append(msg)
    table = _ATTR if attr else _TEXT
    return _SPECIAL[attr].sub(lambda m: table[m.group()], s)


def write(node: XNode, warnings: list[str] | None = None, indent: int = 0, step: int = 2, depth: int = 1,
          within: str = "") -> str:
    """Pretty XML text of a tree (text-only elements on one line); see :func:`escape` for ``warnings``.
    ``depth`` is the nesting level of ``node``, ``within`` names its enclosing variable (for errors)."""
    if node.tag == "variableDef":
        within = f"<variableDef varID=\"{escape(node.attrib.get('varID', ''), True)}\">"
    if depth > MAX_NESTING:
        raise NestingError(f"{within or 'the document'}: its XML would nest more than {MAX_NESTING} elements deep,"
                           " deeper than DAVE-ML files are read (split the expression into variables)")
    pad = " " * indent
    of = f" of {within}" if within else ""
    attrs = "".join(f' {k}="{escape(v, True, f"<{node.tag} {k}>{of}", warnings)}"' for k, v in node.attrib.items())
    if not node.children:
        if node.text == "":
            return f"{pad}<{node.tag}{attrs}/>\n"
        return f"{pad}<{node.tag}{attrs}>{escape(node.text, False, f'<{node.tag}>{of}', warnings)}</{node.tag}>\n"
    out = [f"{pad}<{node.tag}{attrs}>"]
    if node.text.strip():
        out.append(escape(node.text.strip(), False, f"<{node.tag}>{of}", warnings))
    out.append("\n")
    for c in node.children:
        out.append(write(c, warnings, indent + step, step, depth + 1, within))
    out.append(f"{pad}</{node.tag}>\n")
    return "".join(out)
