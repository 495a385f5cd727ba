"""Generic rewrites of a :class:`~acdef.ir.program.Program`: substitute nodes, find dependents,
check that a sub-graph is affine in some nodes.

Nodes are immutable and hash-consed, so a substitution never edits a node: every node that
depends on a substituted one is rebuilt (through :meth:`Program.op` / :meth:`Program.table_call`,
so constant folding and sharing apply) and appended; nodes that depend on none are reused as they
are.  The old nodes stay in ``nodes`` (back ends evaluate only what the outputs need).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from acdef.ir.program import Kind, Program

#: ops through which a dependent argument stays affine, by which arguments may depend
#: (``None``: any of them; a set: only those positions, and at most one dependent argument for ``mul``)
_AFFINE_ARGS: dict[str, frozenset[int] | None] = {
    "add": None, "sub": None, "neg": None,
    "mul": frozenset({0, 1}),  # a product is affine when at most one factor depends
    "div": frozenset({0}),  # numerator only
    "where": frozenset({1, 2}),  # the branches, not the condition
}


def depends(prog: Program, sources: Iterable[int], roots: Iterable[int] | None = None) -> list[bool]:
    """For every node, whether it is one of ``sources`` or depends on one (restricted to the
    cone of ``roots`` when given)."""
    src = set(sources)
    need = prog.used(list(roots)) if roots is not None else [True] * len(prog.nodes)
    dep = [False] * len(prog.nodes)
    for i, n in enumerate(prog.nodes):
        if need[i]:
            dep[i] = i in src or any(dep[a] for a in n.args)
    return dep


def substitute(prog: Program, mapping: Mapping[int, int], roots: Iterable[int]) -> dict[int, int]:
    """Replace node ``k`` by ``mapping[k]`` in the cone of ``roots``.

    Returns the new index of every node of the cone that changed (nodes absent from the result
    are unchanged).  A replacement node must not itself depend on the node it replaces.
    """
    roots = list(roots)
    if not roots or not mapping:
        return {}
    need = prog.used(roots)
    new: dict[int, int] = {}
    for i in range(max(roots) + 1):  # nodes are in topological order; appended ones come later
        if not need[i]:
            continue
        if i in mapping:
            new[i] = mapping[i]
            continue
        n = prog.nodes[i]
        if not any(a in new for a in n.args):
            continue
        args = tuple(new.get(a, a) for a in n.args)
        with prog.at(n.loc):
            new[i] = prog.op(n.op, *args) if n.kind == Kind.OP else prog.table_call(n.table, *args)
    return new


def substituted(prog: Program, mapping: Mapping[int, int], nodes: list[int]) -> list[int]:
    """``nodes`` after :func:`substitute` (each the same node if it did not change)."""
    new = substitute(prog, mapping, nodes)
    return [new.get(i, i) for i in nodes]


def non_affine(prog: Program, sources: Iterable[int], roots: Iterable[int]) -> int | None:
    """The first node (topological order) of the cone of ``roots`` that is not affine in
    ``sources``, or ``None`` if every root is an affine function of them.

    Affine: ``+ - neg``, a product with at most one dependent factor, a quotient with an
    independent denominator, and ``where`` with an independent condition (it picks one of
    two affine branches).  Anything else with a dependent argument (``**``, tables, ``sin``,
    ``abs``, ``min``, comparisons, ...) is not.
    """
    roots = list(roots)
    dep = depends(prog, sources, roots)
    src = set(sources)
    for i, n in enumerate(prog.nodes):
        if not dep[i] or i in src:
            continue
        if n.kind != Kind.OP or n.op not in _AFFINE_ARGS:
            return i
        allowed = _AFFINE_ARGS[n.op]
        dargs = [k for k, a in enumerate(n.args) if dep[a]]
        if allowed is not None and (any(k not in allowed for k in dargs) or (n.op == "mul" and len(dargs) > 1)):
            return i
    return None


__all__ = ["depends", "non_affine", "substitute", "substituted"]
