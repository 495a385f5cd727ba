"""The expression IR: a DAG of typed nodes in topological order (SSA form).

This is the single contract between the front end (YAML + expressions + the 6-DOF
equations) and every back end (interpreter, NumPy and C code generators).  Nodes are
hash-consed, so a sub-expression used twice (e.g. ``qbar``) is one node.

Node kinds
----------
``const``  value                         a float
``input``  name                          an element of x, u or an override
``op``     op, args                      see :data:`OPS` (arity in the table)
``table``  table index, args             multilinear interpolation in ``Program.tables[i]``
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

#: op name -> arity (None = variadic >= 1)
OPS: dict[str, int | None] = {
    "add": 2, "sub": 2, "mul": 2, "div": 2, "pow": 2, "neg": 1,
    "lt": 2, "le": 2, "gt": 2, "ge": 2, "eq": 2, "ne": 2,
    "and": 2, "or": 2, "not": 1, "where": 3,
    "abs": 1, "sign": 1, "min": 2, "max": 2, "sqrt": 1, "exp": 1, "log": 1, "log10": 1,
    "sin": 1, "cos": 1, "tan": 1, "asin": 1, "acos": 1, "atan": 1, "atan2": 2,
    "floor": 1, "ceil": 1,
}


@dataclass(frozen=True)
class Node:
    kind: str  # "const" | "input" | "op" | "table"
    op: str = ""  # op name, input name, or "" for const
    args: tuple[int, ...] = ()
    value: float = 0.0  # const value, or table index for "table"


@dataclass
class TableData:
    """A gridded table ready for evaluation: breakpoints per axis, values with shape = lengths."""

    name: str
    breakpoints: list[np.ndarray]
    values: np.ndarray
    extrapolate: list[str]  # per axis: linear | clamp | error
    source: str = ""
    description: str = ""


@dataclass
class Program:
    """A model in IR form.  ``outputs`` maps names to node indices."""

    inputs: list[str]
    nodes: list[Node] = field(default_factory=list)
    outputs: dict[str, int] = field(default_factory=dict)
    tables: list[TableData] = field(default_factory=list)
    _index: dict[Node, int] = field(default_factory=dict, repr=False)

    # -- construction -------------------------------------------------------
    def add(self, node: Node) -> int:
        i = self._index.get(node)
        if i is None:
            i = len(self.nodes)
            self.nodes.append(node)
            self._index[node] = i
        return i

    def const(self, v: float) -> int:
        v = float(v)
        if v == 0.0:
            v = 0.0  # fold -0.0 into one node
        return self.add(Node("const", value=v))

    def input(self, name: str) -> int:
        if name not in self.inputs:
            raise KeyError(name)
        return self.add(Node("input", op=name))

    def op(self, name: str, *args: int) -> int:
        arity = OPS[name]
        if arity is not None and len(args) != arity:
            raise ValueError(f"{name} takes {arity} arguments, got {len(args)}")
        vals = [self.nodes[a] for a in args]
        if all(v.kind == "const" for v in vals):  # constant folding, exact in float64
            from acdef.backends.interp import scalar_op

            try:
                return self.const(scalar_op(name, *(v.value for v in vals)))
            except (ValueError, ZeroDivisionError, OverflowError):
                pass
        return self.add(Node("op", op=name, args=tuple(args)))

    def table(self, index: int, *args: int) -> int:
        return self.add(Node("table", args=tuple(args), value=float(index)))

    # -- helpers for builders ------------------------------------------------
    def sum(self, *args: int) -> int:
        if not args:
            return self.const(0.0)
        acc = args[0]
        for a in args[1:]:
            acc = self.op("add", acc, a)
        return acc

    def prod(self, *args: int) -> int:
        acc = args[0]
        for a in args[1:]:
            acc = self.op("mul", acc, a)
        return acc

    def used(self, roots: list[int] | None = None) -> list[bool]:
        """Which nodes the given roots (default: all outputs) depend on."""
        need = [False] * len(self.nodes)
        stack = list(self.outputs.values() if roots is None else roots)
        while stack:
            i = stack.pop()
            if not need[i]:
                need[i] = True
                stack.extend(self.nodes[i].args)
        return need


def is_const(prog: Program, i: int, value: float | None = None) -> bool:
    n = prog.nodes[i]
    return n.kind == "const" and (value is None or n.value == value)


DEG = 180.0 / math.pi
