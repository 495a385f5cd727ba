"""The reference back end: evaluate a :class:`~acdef.ir.Program` node by node.

Two modes share the node walk: *scalar* (Python floats and :mod:`math`, fast for a
single state) and *array* (NumPy, any leading batch shape).  Both implement the same
semantics; property tests check them against each other and against generated code.

Conventions fixed here, which every back end must follow:

* ``sign(0) = 0``, ``sign(nan) = nan``; IEEE results (inf, nan) where math would raise; comparisons give 1.0 / 0.0; ``where(c, a, b)`` takes ``a`` when c != 0.
* ``min``/``max`` are fmin/fmax of two arguments.
* Table lookup: per axis, the interval index is ``clip(searchsorted(bp, x, 'right') - 1,
  0, n - 2)`` and the fraction ``t = (x - bp[i]) / (bp[i+1] - bp[i])``; ``clamp`` clips t
  to [0, 1], ``error`` raises outside [bp[0], bp[-1]], ``linear`` leaves t alone; the
  result is the multilinear blend of the 2^d corners (axis 0 outermost).
"""

from __future__ import annotations

import math
import operator
from bisect import bisect_right

import numpy as np

from acdef.errors import EvaluationError
from acdef.ir import Program, TableData


def _sign(x: float) -> float:
    return 1.0 if x > 0 else (-1.0 if x < 0 else (0.0 if x == 0 else math.nan))


def _ieee(f, ufunc):
    """math's function, with NumPy's IEEE result where math raises (overflow, log(0), 1/0, ...)."""
    def g(*a):
        try:
            r = f(*a)
        except (ValueError, OverflowError, ZeroDivisionError):
            with np.errstate(all="ignore"):
                return float(ufunc(*a))
        if type(r) is complex:  # negative base, fractional exponent
            return math.nan
        return r

    return g


_SCALAR = {
    "add": operator.add,
    "sub": operator.sub,
    "mul": operator.mul,
    "div": _ieee(operator.truediv, np.divide),
    "pow": _ieee(operator.pow, np.power),
    "neg": operator.neg,
    "lt": lambda a, b: 1.0 if a < b else 0.0,
    "le": lambda a, b: 1.0 if a <= b else 0.0,
    "gt": lambda a, b: 1.0 if a > b else 0.0,
    "ge": lambda a, b: 1.0 if a >= b else 0.0,
    "eq": lambda a, b: 1.0 if a == b else 0.0,
    "ne": lambda a, b: 1.0 if a != b else 0.0,
    "and": lambda a, b: 1.0 if (a != 0 and b != 0) else 0.0,
    "or": lambda a, b: 1.0 if (a != 0 or b != 0) else 0.0,
    "not": lambda a: 1.0 if a == 0 else 0.0,
    "where": lambda c, a, b: a if c != 0 else b,
    "abs": abs,
    "sign": _sign,
    "min": lambda a, b: b if (a != a) else (a if (b != b) else (a if a < b else b)),
    "max": lambda a, b: b if (a != a) else (a if (b != b) else (a if a > b else b)),
    "sqrt": _ieee(math.sqrt, np.sqrt),
    "exp": _ieee(math.exp, np.exp),
    "log": _ieee(math.log, np.log),
    "log10": _ieee(math.log10, np.log10),
    "sin": _ieee(math.sin, np.sin),
    "cos": _ieee(math.cos, np.cos),
    "tan": _ieee(math.tan, np.tan),
    "asin": _ieee(math.asin, np.arcsin),
    "acos": _ieee(math.acos, np.arccos),
    "atan": math.atan,
    "atan2": math.atan2,
    "floor": _ieee(lambda a: float(math.floor(a)), np.floor),
    "ceil": _ieee(lambda a: float(math.ceil(a)), np.ceil),
}

_f = np.float64
_ARRAY = {
    "add": np.add, "sub": np.subtract, "mul": np.multiply, "div": np.divide, "pow": np.power,
    "neg": np.negative,
    "lt": lambda a, b: np.less(a, b).astype(_f), "le": lambda a, b: np.less_equal(a, b).astype(_f),
    "gt": lambda a, b: np.greater(a, b).astype(_f), "ge": lambda a, b: np.greater_equal(a, b).astype(_f),
    "eq": lambda a, b: np.equal(a, b).astype(_f), "ne": lambda a, b: np.not_equal(a, b).astype(_f),
    "and": lambda a, b: np.logical_and(a != 0, b != 0).astype(_f),
    "or": lambda a, b: np.logical_or(a != 0, b != 0).astype(_f),
    "not": lambda a: np.equal(a, 0).astype(_f),
    "where": lambda c, a, b: np.where(c != 0, a, b),
    "abs": np.abs, "sign": np.sign, "min": np.fmin, "max": np.fmax, "sqrt": np.sqrt, "exp": np.exp,
    "log": np.log, "log10": np.log10, "sin": np.sin, "cos": np.cos, "tan": np.tan, "asin": np.arcsin,
    "acos": np.arccos, "atan": np.arctan, "atan2": np.arctan2, "floor": np.floor, "ceil": np.ceil,
}


def scalar_op(name: str, *args: float) -> float:
    """Apply one IR op to Python floats (used for constant folding too)."""
    return float(_SCALAR[name](*args))


# -- tables ---------------------------------------------------------------------------

def _check_range(t: TableData, axis: int, lo_bad, hi_bad) -> None:
    if lo_bad or hi_bad:
        bp = t.breakpoints[axis]
        raise EvaluationError(f"table {t.name}: axis {axis + 1} argument outside [{bp[0]:g}, {bp[-1]:g}]"
                              " and the axis says extrapolate: error")


def table_scalar(t: TableData, xs: list[float]) -> float:
    idx = []
    frac = []
    for k, x in enumerate(xs):
        pts = t._bpl[k]
        n = len(pts)
        if x != x:
            return math.nan
        i = bisect_right(pts, x) - 1
        i = 0 if i < 0 else (n - 2 if i > n - 2 else i)
        f = (x - pts[i]) / (pts[i + 1] - pts[i])
        mode = t.extrapolate[k]
        if mode == "clamp":
            f = 0.0 if f < 0.0 else (1.0 if f > 1.0 else f)
        elif mode == "error":
            _check_range(t, k, x < pts[0], x > pts[-1])
        idx.append(i)
        frac.append(f)
    v = t.values
    d = len(xs)
    if d == 1:
        i, f = idx[0], frac[0]
        flat = t._flat
        return flat[i] + f * (flat[i + 1] - flat[i])
    if d == 2:
        i, j = idx
        f, g = frac
        flat, n1 = t._flat, v.shape[1]
        a = flat[i * n1 + j]
        b = flat[i * n1 + j + 1]
        c = flat[(i + 1) * n1 + j]
        e = flat[(i + 1) * n1 + j + 1]
        lo = a + g * (b - a)
        hi = c + g * (e - c)
        return lo + f * (hi - lo)
    # general N-D: fold the innermost axis first, as table_array does
    sub = v[tuple(slice(i, i + 2) for i in idx)]
    for f in reversed(frac):
        sub = sub[..., 0] + f * (sub[..., 1] - sub[..., 0])
    return float(sub)


def table_array(t: TableData, xs: list[np.ndarray]) -> np.ndarray:
    xs = np.broadcast_arrays(*[np.asarray(x, dtype=float) for x in xs])
    idx = []
    frac = []
    for k, x in enumerate(xs):
        bp = t.breakpoints[k]
        n = len(bp)
        i = np.clip(np.searchsorted(bp, x, side="right") - 1, 0, n - 2)
        lo = bp[i]
        f = (x - lo) / (bp[i + 1] - lo)
        mode = t.extrapolate[k]
        if mode == "clamp":
            f = np.clip(f, 0.0, 1.0)
        elif mode == "error":
            _check_range(t, k, np.any(x < bp[0]), np.any(x > bp[-1]))
        idx.append(i)
        frac.append(f)
    v = t.values
    d = len(xs)
    if d == 1:
        i, f = idx[0], frac[0]
        a = v[i]
        return a + f * (v[i + 1] - a)
    # fold corners axis by axis, innermost last (same association order as scalar code)
    def value(offsets: tuple[int, ...]) -> np.ndarray:
        return v[tuple(idx[k] + offsets[k] for k in range(d))]

    def blend(prefix: tuple[int, ...]) -> np.ndarray:
        k = len(prefix)
        if k == d - 1:
            a = value(prefix + (0,))
            return a + frac[k] * (value(prefix + (1,)) - a)
        lo = blend(prefix + (0,))
        hi = blend(prefix + (1,))
        return lo + frac[k] * (hi - lo)

    return blend(())


def prepare_table(t: TableData) -> TableData:
    """Cache flat Python lists for the scalar path."""
    t._bpl = [bp.tolist() for bp in t.breakpoints]
    t._flat = t.values.ravel().tolist()
    return t


# -- program evaluation -------------------------------------------------------------

class Interpreter:
    """Evaluate a Program.  ``run(values)`` takes one value (float or array) per input."""

    def __init__(self, prog: Program, outputs: list[str] | None = None):
        self.prog = prog
        for t in prog.tables:
            prepare_table(t)
        names = list(prog.outputs) if outputs is None else outputs
        self.output_names = names
        roots = [prog.outputs[n] for n in names]
        need = prog.used(roots)
        self._roots = roots
        self._input_pos = {n: k for k, n in enumerate(prog.inputs)}
        # pre-resolved instruction lists for both modes
        self._scalar = self._compile_scalar(need)
        self._code_array = self._compile(_ARRAY, table_array, need)

    def _compile(self, ops, tablefn, need):
        code = []
        for i, n in enumerate(self.prog.nodes):
            if not need[i]:
                code.append(None)
                continue
            if n.kind == "const":
                code.append(("c", n.value))
            elif n.kind == "input":
                code.append(("i", self._input_pos[n.op]))
            elif n.kind == "op":
                code.append(("o", ops[n.op], n.args))
            else:
                code.append(("t", self.prog.tables[int(n.value)], n.args, tablefn))
        return code

    def _compile_scalar(self, need):
        """Flat instruction list for the float path: (dest, arity, fn, a, b, c); consts prefilled."""
        template: list = [0.0] * len(self.prog.nodes)
        loads, code = [], []
        for i, n in enumerate(self.prog.nodes):
            if not need[i]:
                continue
            if n.kind == "const":
                template[i] = n.value
            elif n.kind == "input":
                loads.append((i, self._input_pos[n.op]))
            elif n.kind == "op":
                a = n.args + (0, 0)
                code.append((i, len(n.args), _SCALAR[n.op], a[0], a[1], a[2] if len(n.args) == 3 else 0))
            else:
                code.append((i, 0, self.prog.tables[int(n.value)], n.args, 0, 0))
        return template, loads, code

    def run(self, values: list) -> list:
        """Evaluate; returns the outputs in ``output_names`` order.

        All-float ``values`` take the scalar path; any array takes the NumPy path.
        """
        if all(type(v) is float for v in values):
            return self._run_scalar(values)
        if all(isinstance(v, (float, int)) and not isinstance(v, bool) for v in values):
            return self._run_scalar([float(v) for v in values])
        return self._run_array(values)

    def _run_scalar(self, values: list) -> list:
        template, loads, code = self._scalar
        reg = template.copy()
        for i, k in loads:
            reg[i] = values[k]
        for i, n, f, a, b, c in code:
            if n == 2:
                reg[i] = f(reg[a], reg[b])
            elif n == 1:
                reg[i] = f(reg[a])
            elif n == 3:
                reg[i] = f(reg[a], reg[b], reg[c])
            else:
                reg[i] = table_scalar(f, [reg[j] for j in a])
        return [reg[r] for r in self._roots]

    def _run_array(self, values: list) -> list:
        code = self._code_array
        reg: list = [None] * len(code)
        with np.errstate(all="ignore"):
            shape = np.broadcast_shapes(*[np.shape(v) for v in values]) if values else ()
            for i, ins in enumerate(code):
                if ins is None:
                    continue
                k = ins[0]
                if k == "o":
                    reg[i] = ins[1](*[reg[j] for j in ins[2]])
                elif k == "c":
                    reg[i] = np.full(shape, ins[1])
                elif k == "i":
                    reg[i] = np.asarray(values[ins[1]], dtype=float)
                else:
                    reg[i] = ins[3](ins[1], [reg[j] for j in ins[2]])
        return [reg[r] for r in self._roots]
