"""The one expression IR: a hash-consed DAG of nodes in topological order (:mod:`acdef.ir.program`)."""

from acdef.ir.program import DEG, OPS, Node, Program, TableData, is_const

__all__ = ["DEG", "OPS", "Node", "Program", "TableData", "is_const"]
