"""Located, user-facing errors (``file:line:col: message``) carrying a path and a code."""

from __future__ import annotations

from dataclasses import dataclass, field

#: a place in a YAML document: the keys and list indices from its root
Loc = tuple[str | int, ...]


@dataclass
class Issue:
    """One problem found in a model file.

    ``loc`` is the path of keys/indices inside the document (as pydantic reports it),
    ``code`` a short stable identifier (e.g. ``unknown_name``, ``cycle``).
    """

    message: str
    file: str = "<input>"
    line: int = 0
    col: int = 0
    loc: Loc = ()
    code: str = "invalid"
    context: str = ""  # lines shown under the message, e.g. an expression with a caret under a token

    def __str__(self) -> str:
        where = ".".join(str(p) for p in self.loc)
        tail = f" [{self.code}" + (f" at {where}" if where else "") + "]"
        below = f"\n{self.context}" if self.context else ""
        return f"{self.file}:{self.line}:{self.col}: {self.message}{tail}{below}"


@dataclass
class ModelError(Exception):
    """Raised when a model cannot be loaded; holds every issue found, not just the first."""

    issues: list[Issue] = field(default_factory=list)

    def __str__(self) -> str:
        n = len(self.issues)
        head = f"{n} error{'s' if n != 1 else ''}"
        return head + "\n" + "\n".join(str(i) for i in self.issues)


class UsageError(Exception):
    """A bad command-line option or argument (reported as one line, exit code 2)."""


class EvaluationError(Exception):
    """A model evaluated outside what it allows (e.g. a table axis with ``extrapolate: error``)."""
