"""The only ways a string from a model reaches generated code.

A model file is untrusted input, so free text (``meta.name``, the file name, descriptions,
citations) never goes into generated code as-is.  Names become identifiers through
:func:`acdef.backends.lower.c_ident`; a string that the generated code must carry goes in as a
literal through :func:`py_str` or :func:`c_str`; a comment goes through :func:`comment`,
which keeps it on one line and unable to close itself.
"""

from __future__ import annotations

import re

_COMMENT_OK = re.compile(r"[^ !#-&(-\[\]-~]")  # printable ASCII except \ " and '


def py_str(s: str) -> str:
    """A Python string literal, ASCII only, that reads back as exactly ``s``."""
    return ascii(str(s))


def c_str(s: str) -> str:
    """A C99 string literal of the UTF-8 bytes of ``s``: printable ASCII as is (but ``"``, ``\\``
    and ``?``, which could start a trigraph), everything else as a three-digit octal escape."""
    out = []
    for b in str(s).encode("utf-8", "surrogatepass"):
        ch = chr(b)
        out.append(ch if 0x20 <= b < 0x7F and ch not in '"\\?' else f"\\{b:03o}")
    return '"' + "".join(out) + '"'


def comment(s: str) -> str:
    """Text for a one-line comment in either target: printable ASCII without quotes or
    backslashes (anything else becomes ``?``), with no ``*/``, ``/*``, ``//`` or ``??``."""
    t = _COMMENT_OK.sub("?", str(s))
    for bad, good in (("*/", "* /"), ("/*", "/ *"), ("//", "/ /"), ("??", "? ?")):
        while bad in t:
            t = t.replace(bad, good)
    return t
