"""DAVE-ML tables -> acdef tables and expressions: :class:`TableLowering`.

A gridded function becomes a call of an acdef table whose axes say ``clamp`` or ``linear``, with
DAVE-ML's ``min``/``max`` and one-sided extrapolation written as ``clip``/``min``/``max`` of the
argument and ``floor``/``ceiling``/``discrete`` interpolation as a ``piecewise`` snap to a
breakpoint.  An ungridded table becomes one ``piecewise`` of its Delaunay simplices' affine
functions, with the nearest data point outside the convex hull (see
:mod:`acdef.interop.daveml.importer` for the whole mapping).
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from acdef.interop.daveml.mapping import Names, sanitize
from acdef.interop.daveml.mathml import fmt
from acdef.interop.daveml.parse import DaveFile, DFunc, DGrid, DIndep, DUngrid
from acdef.interop.daveml.xmlread import XNode

#: ``source(file, documentRef ids, node)`` -> the acdef reference id to cite
SourceFn = Callable[[DaveFile, list[str], XNode | None], str]


class ErrFn(Protocol):
    """``err(file, node, message, code)`` records a located issue."""

    def __call__(self, f: DaveFile, node: XNode | None, msg: str, code: str = ...) -> None: ...


def bounded(text: str, lo: float | None, hi: float | None) -> str:
    """``text`` limited to [lo, hi] (either may be None: no limit on that side)."""
    if lo is not None and hi is not None:
        return f"clip({text}, {fmt(lo)}, {fmt(hi)})"
    if lo is not None:
        return f"max({text}, {fmt(lo)})"
    if hi is not None:
        return f"min({text}, {fmt(hi)})"
    return text


class TableLowering:
    """The acdef tables, breakpoint sets and helper variables the imported functions need.

    ``tables`` maps (file tag, table key, axis modes) to the acdef table name, ``table_defs`` and
    ``bp_defs`` hold the YAML mappings, ``helpers`` the extra variables of ungridded tables.
    """

    def __init__(self, names: Names, source: SourceFn, err: ErrFn, notes: list[str]):
        self.names, self.source, self.err, self.notes = names, source, err, notes
        self.tables: dict[tuple[str, str, tuple[str, ...]], str] = {}
        self.table_defs: dict[str, dict[str, Any]] = {}
        self.table_bps: dict[str, list[str]] = {}  # table -> breakpoint set names
        self.bpsets: dict[tuple[str, str], str] = {}
        self.bp_defs: dict[str, dict[str, Any]] = {}
        self.helpers: dict[str, dict[str, str]] = {}  # extra variables (ungridded nearest-point)
        self.nodes: dict[str, tuple[Path, XNode | None]] = {}  # table, breakpoint set or helper -> its element

    def gridded_call(self, f: DaveFile, fn: DFunc, t: DGrid, args: list[str], deps: set[str]) -> str:
        modes, out = [], []
        for i, (_, bp), a in zip(fn.indeps, t.axes, args):
            lo_ex, hi_ex = i.extrapolate in ("min", "both"), i.extrapolate in ("max", "both")
            lo, hi = i.vmin, i.vmax
            if lo is not None and hi is not None and lo > hi:
                self.err(f, i.node, f"independentVarRef '{i.varID}': min {lo:g} > max {hi:g}")
            if len(bp) < 2:
                self.err(f, i.node, f"function '{fn.name}': an acdef table axis needs at least 2 breakpoints")
            # a clip the clamped table makes anyway is left out
            need_lo = lo is not None and (lo_ex or lo > bp[0])
            need_hi = hi is not None and (hi_ex or hi < bp[-1])
            mode = "linear" if (lo_ex or hi_ex) else "clamp"
            if mode == "linear" and not lo_ex and not need_lo:  # one-sided: clamp the other end
                lo, need_lo = float(bp[0]), True
            if mode == "linear" and not hi_ex and not need_hi:
                hi, need_hi = float(bp[-1]), True
            a = bounded(a, lo if need_lo else None, hi if need_hi else None)
            if i.interpolate in ("floor", "ceiling", "discrete"):
                a = self.snap(a, bp, i.interpolate)
            modes.append(mode)
            out.append(a)
        tname = self.table_name(f, t, tuple(modes), fn)
        deps.add("T:" + tname)
        return f"{tname}({', '.join(out)})"

    @staticmethod
    def snap(a: str, bp: np.ndarray, how: str) -> str:
        parts = []
        for k in range(len(bp) - 1):
            if how == "floor":
                parts += [f"{a} < {fmt(bp[k + 1])}", fmt(bp[k])]
            elif how == "ceiling":
                parts += [f"{a} <= {fmt(bp[k])}", fmt(bp[k])]
            else:
                parts += [f"{a} < {fmt(0.5 * (bp[k] + bp[k + 1]))}", fmt(bp[k])]
        parts.append(fmt(bp[-1]))
        return f"piecewise({', '.join(parts)})" if len(bp) > 1 else fmt(bp[0])

    def table_name(self, f: DaveFile, t: DGrid, modes: tuple[str, ...], fn: DFunc | None) -> str:
        key = (f.tag, t.key, modes)
        if key in self.tables:
            return self.tables[key]
        tm = t.node.attrib.get("gtID", "") if t.node is not None else ""
        base = sanitize(tm or t.key)
        variant = base + "_" + "_".join("lin" if m == "linear" else m for m in modes)
        name = self.names.claim(base, variant, sanitize(t.name))
        self.tables[key] = name
        axes, bpn = [], []
        for k, (bid, bp) in enumerate(t.axes):
            ax: dict[str, Any] = {"name": fn.indeps[k].varID if fn is not None else (bid or f"x{k + 1}")}
            if bid is not None:
                ax["breakpoints"] = self.bp_name(f, bid, t)
                bpn.append(ax["breakpoints"])
            else:
                ax["breakpoints"] = [float(x) for x in bp]
            ax["extrapolate"] = modes[k]
            axes.append(ax)
        shape = tuple(len(bp) for _, bp in t.axes)
        desc = t.description
        if fn is not None:
            extra = f"DAVE-ML function '{fn.name}'" + (f": {fn.description}" if fn.description else "")
            desc = f"{desc} ({extra})" if desc and extra not in desc else (desc or extra)
        refs = t.refs or (fn.refs if fn is not None else [])
        if len(refs) > 1:
            desc += f" Documents: {', '.join(refs)}."
        tdef: dict[str, Any] = {"axes": axes, "data": np.asarray(t.data, dtype=float).reshape(shape).tolist()}
        if t.units:
            tdef["units"] = t.units
        if desc:
            tdef["description"] = desc
        tdef["source"] = self.source(f, refs, t.node)
        self.table_defs[name] = tdef
        self.nodes[name] = (f.path, t.node)
        self.table_bps[name] = bpn
        return name

    def bp_name(self, f: DaveFile, bid: str, t: DGrid) -> str:
        key = (f.tag, bid)
        if key not in self.bpsets:
            arr, units, node = f.bps[bid]
            name = self.names.claim(sanitize(bid))
            self.bpsets[key] = name
            d: dict[str, Any] = {"values": [float(x) for x in arr]}
            if units:
                d["units"] = units
            d["source"] = self.source(f, t.refs, node)
            self.bp_defs[name] = d
            self.nodes[name] = (f.path, node)
        return self.bpsets[key]

    def ungridded_call(self, f: DaveFile, fn: DFunc, t: DUngrid, args: list[str], deps: set[str]) -> str:
        pts = t.points
        dim = pts.shape[1] - 1
        clipped = []
        for i, a in zip(fn.indeps, args):
            clipped.append(bounded(a, i.vmin, i.vmax))
        if dim == 1:  # a 1-D point list is a gridded table; outside: the end values (= nearest point)
            order = np.argsort(pts[:, 0], kind="stable")
            xs, ys = pts[order, 0], pts[order, 1]
            if len(np.unique(xs)) != len(xs) or len(xs) < 2:
                self.err(f, t.node, f"ungridded table '{t.key}': needs >= 2 distinct independent values")
                return "0.0"
            g = DGrid(t.key, t.name, [(None, xs)], ys, t.node, t.description, t.refs)
            one = DFunc(fn.name, [DIndep(fn.indeps[0].varID, None, None, "neither", "linear", fn.indeps[0].node)],
                        fn.dep, g, fn.node, fn.description, fn.refs)
            return self.gridded_call(f, one, g, clipped, deps)
        try:
            from scipy.spatial import Delaunay, QhullError
        except ImportError:  # pragma: no cover - scipy is a dependency
            self.err(f, t.node, f"element <{t.node.tag}> is not supported because SciPy (Delaunay) is not installed",
                     "unsupported")
            return "0.0"
        X, Y = pts[:, :dim], pts[:, dim]
        try:
            tri = Delaunay(X)
        except (QhullError, ValueError) as exc:
            self.err(f, t.node, f"ungridded table '{t.key}': its points have no Delaunay triangulation"
                                f" ({str(exc).strip().splitlines()[0]})")
            return "0.0"
        for i in fn.indeps:
            if i.extrapolate != "neither" or i.interpolate != "linear":
                self.notes.append(f"{f.path.name}: function '{fn.name}' (ungridded): extrapolate/interpolate do not"
                                  " apply (barycentric inside the hull, nearest data point outside)")
                break
        xs = [a if a.isidentifier() else f"({a})" for a in clipped]
        parts = []
        for s, simplex in enumerate(tri.simplices):
            T, r = tri.transform[s, :dim], tri.transform[s, dim]
            lam = [(-float(T[k] @ r), [float(T[k, j]) for j in range(dim)]) for k in range(dim)]
            lam.append((1.0 - sum(c for c, _ in lam), [-sum(row[j] for _, row in lam) for j in range(dim)]))
            conds = [f"{self.affine(c, row, xs)} >= -1e-12" for c, row in lam]
            vals = Y[simplex]
            c0 = sum(vals[k] * lam[k][0] for k in range(dim + 1))
            row = [sum(vals[k] * lam[k][1][j] for k in range(dim + 1)) for j in range(dim)]
            parts += [" and ".join(conds), self.affine(c0, row, xs)]
        dname = self.names.claim(sanitize(f"{t.key}_dmin"))
        nname = self.names.claim(sanitize(f"{t.key}_nearest"))
        dists = [" + ".join(f"({x} - {fmt(p)}) ** 2" for x, p in zip(xs, X[n])) for n in range(len(X))]
        near = []
        for n in range(len(X) - 1):
            near += [f"{dists[n]} <= {dname}", fmt(Y[n])]
        near.append(fmt(Y[-1]))
        src = self.source(f, t.refs or fn.refs, t.node)
        self.helpers[dname] = {"expr": f"min({', '.join(dists)})",
                               "description": f"ungridded table '{t.key}': squared distance to the nearest data point",
                               "_source": src}
        self.helpers[nname] = {"expr": f"piecewise({', '.join(near)})",
                               "description": f"ungridded table '{t.key}' ({t.name}): value of the nearest data point"
                                              " (used outside the convex hull of the points)", "_source": src}
        deps.update({"X:" + dname, "X:" + nname})
        self.nodes[dname] = self.nodes[nname] = (f.path, t.node)
        self.notes.append(f"{f.path.name}: function '{fn.name}' interpolates ungridded table '{t.key}' ({len(X)}"
                          f" points, {len(tri.simplices)} Delaunay simplices) as a piecewise-affine expression")
        return f"piecewise({', '.join(parts)}, {nname})"

    @staticmethod
    def affine(c0: float, row: list[float], xs: list[str]) -> str:
        out = fmt(c0)
        for c, x in zip(row, xs):
            if c != 0:
                out += f" + {fmt(c)} * {x}" if c > 0 else f" - {fmt(-c)} * {x}"
        return out
