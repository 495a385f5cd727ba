"""NumPy back end: one self-contained module per aircraft (imports only numpy).

The module evaluates the IR as straight-line ufunc calls, vectorised over any leading batch
axis, with the ufuncs of :mod:`acdef.backends.interp`'s array mode (so results agree with
``Interpreter.run`` on arrays bit for bit).  Table look-ups share the interval search of
every (breakpoints, argument) pair: ``searchsorted`` once, then ``take`` on the flat table.
It also carries the fixed-step integrators of :mod:`acdef.dynamics.integrate` (same tableaux, same
AB3 start, same control interpolation and saturation as :mod:`acdef.dynamics.simulate`).
"""

from __future__ import annotations

import math

import numpy as np

from acdef import __version__
from acdef.backends.lower import GENERATOR_VERSION, BodyEmitter, Lowered, ModelSpec
from acdef.backends.text import comment, py_str
from acdef.dynamics.integrate import METHODS, AdamsBashforth, Tableau

INLINE_LIMIT = 72  # longest expression written inside its single user

_BIN = {"add": "+", "sub": "-", "mul": "*", "div": "/"}
_CMP = {"lt": "np.less", "le": "np.less_equal", "gt": "np.greater", "ge": "np.greater_equal",
        "eq": "np.equal", "ne": "np.not_equal"}
_FUN = {"pow": "np.power", "abs": "np.abs", "sign": "np.sign", "min": "np.fmin", "max": "np.fmax",
        "sqrt": "np.sqrt", "exp": "np.exp", "log": "np.log", "log10": "np.log10", "sin": "np.sin",
        "cos": "np.cos", "tan": "np.tan", "asin": "np.arcsin", "acos": "np.arccos", "atan": "np.arctan",
        "atan2": "np.arctan2", "floor": "np.floor", "ceil": "np.ceil"}


def lit(v: float) -> str:
    """A Python literal that reads back as exactly ``v``."""
    v = float(v)
    if math.isnan(v):
        return "np.nan"
    if math.isinf(v):
        return "np.inf" if v > 0 else "(-np.inf)"
    s = repr(v)
    return f"({s})" if v < 0 or s.startswith("-") else s


def _array(name: str, values: np.ndarray, indent: str = "") -> list[str]:
    vals = [repr(float(v)) for v in np.asarray(values, dtype=float).ravel()]
    lines, cur = [], ""
    for s in vals:
        piece = s + ", "
        if len(cur) + len(piece) > 96:
            lines.append(indent + "    " + cur.rstrip())
            cur = ""
        cur += piece
    if cur:
        lines.append(indent + "    " + cur.rstrip())
    return [f"{indent}{name} = np.array(["] + lines + [f"{indent}])"]


class _Body(BodyEmitter):
    """Straight-line NumPy code for one set of roots (inputs come from the list ``v``)."""

    TRUE, FALSE, NONZERO = "True", "False", "({} != 0)"
    INLINE_LIMIT = INLINE_LIMIT

    def __init__(self, low: Lowered, roots: list[int]):
        self.offvars: dict[tuple, str] = {}
        super().__init__(low, roots)

    def lit(self, v: float) -> str:
        return lit(v)

    def load(self, name: str, k: int) -> str:
        return f"{name} = v[{k}]"

    def assign(self, name: str, expr: str) -> str:
        return f"{name} = {expr}"

    def _op(self, op: str, a: tuple[int, ...]) -> tuple[str, str | None]:
        """(float expression, bool expression or None)."""
        if op in _BIN:
            return f"({self.f(a[0])} {_BIN[op]} {self.f(a[1])})", None
        if op == "neg":
            return f"(-{self.f(a[0])})", None
        if op in _CMP:
            be = f"{_CMP[op]}({self.f(a[0])}, {self.f(a[1])})"
            return f"{be}.astype(_F)", be
        if op in ("and", "or"):
            be = f"np.logical_{op}({self.b(a[0])}, {self.b(a[1])})"
            return f"{be}.astype(_F)", be
        if op == "not":
            be = f"np.logical_not({self.b(a[0])})"
            return f"{be}.astype(_F)", be
        if op == "where":
            return f"np.where({self.b(a[0])}, {self.f(a[1])}, {self.f(a[2])})", None
        return f"{_FUN[op]}({', '.join(self.f(j) for j in a)})", None

    def _table(self, i: int) -> None:
        low, prog = self.low, self.prog
        n = prog.nodes[i]
        ti = int(n.value)
        info = low.tables[ti]
        t = info.data
        axes = low.table_axes[i]
        name = low.var(i)
        argtxt = ", ".join(self.f(a) for a in n.args)
        self.lines.append("# " + comment(f"{name} = {t.name}({argtxt})"))
        fr = []
        for k, ax in enumerate(axes):
            x = self.f(ax.arg)
            bs = ax.bp
            if id(ax) not in self.done_axes:
                self.done_axes.add(id(ax))
                self.lines.append(f"{ax.index_var} = np.clip(np.searchsorted(_{bs.ident}, {x}, side=\"right\") - 1,"
                                  f" 0, {bs.n - 2})")
                self.lines.append(f"{ax.frac_var} = ({x} - _{bs.ident}.take({ax.index_var}))"
                                  f" / _{bs.ident}_D.take({ax.index_var})")
            mode = t.extrapolate[k]
            if mode == "clamp":
                if id(ax) not in self.done_clamp:
                    self.done_clamp.add(id(ax))
                    self.lines.append(f"{ax.clamp_var} = np.clip({ax.frac_var}, 0.0, 1.0)")
                fr.append(ax.clamp_var)
            else:
                fr.append(ax.frac_var)
                if mode == "error":
                    b = bs.values
                    msg = (f"table {t.name}: axis {k + 1} argument outside [{b[0]:g}, {b[-1]:g}]"
                           " and the axis says extrapolate: error")
                    self.lines.append(f"if np.any({x} < {lit(b[0])}) or np.any({x} > {lit(b[-1])}):")
                    self.lines.append(f"    raise EvaluationError({py_str(msg)})")
        strides = info.strides
        d = len(axes)
        if d == 1:
            kv = axes[0].index_var
        else:
            key = (tuple(ax.index_var for ax in axes), tuple(strides))
            kv = self.kvars.get(key)
            if kv is None:
                kv = self.kvars[key] = self.namer("k_" + "_".join(ax.index_var[2:] for ax in axes))
                terms = [f"{ax.index_var} * {s}" if s != 1 else ax.index_var for ax, s in zip(axes, strides)]
                self.lines.append(f"{kv} = {' + '.join(terms)}")
        V, D = f"_{info.ident}", f"_{info.ident}_D"
        counter = [0]

        def index(off: int) -> str:
            if off == 0:
                return kv
            key = (kv, off)
            if key not in self.offvars:
                self.offvars[key] = self.namer(f"{kv}_{off}")
                self.lines.append(f"{self.offvars[key]} = {kv} + {off}")
            return self.offvars[key]

        def blend(level: int, off: int) -> str:
            if level == d - 1:
                ix = index(off)
                return f"{V}.take({ix}) + {fr[level]} * {D}.take({ix})"
            lo = blend(level + 1, off)
            hi = blend(level + 1, off + strides[level])
            names = []
            for e in (lo, hi):  # both corners once, as table_array's lo / hi
                c = f"_c{counter[0]}"
                counter[0] += 1
                self.lines.append(f"{c} = {e}")
                names.append(c)
            lo, hi = names
            return f"{lo} + {fr[level]} * ({hi} - {lo})"

        self.lines.append(f"{name} = {blend(0, 0)}")
        self.rep[i] = name


def _function(name: str, doc: str, body: _Body, ret: list[str]) -> list[str]:
    out = [f"def {name}(v):", f'    """{doc}"""']
    out += ["    " + ln for ln in body.lines]
    out += ret
    return out


def _tuple_lines(name: str, items: list[str]) -> list[str]:
    out = [f"{name} = ("]
    cur = "   "
    for s in items:
        piece = f" {py_str(s)},"
        if len(cur) + len(piece) > 100:
            out.append(cur)
            cur = "   "
        cur += piece
    out.append(cur)
    out.append(")")
    return out


def _methods_literal() -> list[str]:
    rk, ab = [], []
    for name, m in METHODS.items():
        if isinstance(m, Tableau):
            rk.append(f"    {name!r}: ({m.a!r}, {m.b!r}, {m.c!r}),")
        elif isinstance(m, AdamsBashforth):
            ab.append(f"    {name!r}: ({m.beta!r}, {m.starter.name!r}),")
    return (["#: explicit Runge-Kutta tableaux (a, b, c), as acdef.dynamics.integrate", "TABLEAUX = {"] + rk + ["}",
            "#: Adams-Bashforth methods (beta, Runge-Kutta starter), as acdef.integrate", "ADAMS = {"] + ab + ["}"])


_RUNTIME = '''

def _as_inputs(x, u):
    x = np.asarray(x, dtype=_F)
    u = np.asarray(u, dtype=_F)
    if x.shape[-1:] != (N_STATES,) or u.shape[-1:] != (N_CONTROLS,):
        raise ValueError(f"x needs {N_STATES} states and u {N_CONTROLS} controls;"
                         f" got shapes {x.shape} and {u.shape}")
    shape = np.broadcast_shapes(x.shape[:-1], u.shape[:-1])
    xt = np.array(np.moveaxis(x, -1, 0))  # one contiguous row per state
    ut = np.array(np.moveaxis(u, -1, 0))
    return list(xt) + list(ut), shape


_CHUNK = 8192  # large batches go through in slices that keep the temporaries in cache


def deriv(x, u):
    """State derivative xdot = f(x, u); x (..., N_STATES), u (..., N_CONTROLS) -> (..., N_STATES)."""
    v, shape = _as_inputs(x, u)
    out = np.empty(shape + (N_STATES,))
    size = int(np.prod(shape))
    with np.errstate(all="ignore"):
        if size <= _CHUNK:
            for k, a in enumerate(_xdot(v)):
                out[..., k] = a
        else:
            flat = out.reshape(size, N_STATES)
            v = [np.broadcast_to(a, shape).reshape(size) for a in v]
            for s in range(0, size, _CHUNK):
                for k, a in enumerate(_xdot([a[s:s + _CHUNK] for a in v])):
                    flat[s:s + _CHUNK, k] = a
    return out


def outputs(x, u, names=None):
    """Named outputs (coefficients CX..Cn, thrust, xdot.*, mach, qbar, ...) at (x, u)."""
    v, shape = _as_inputs(x, u)
    return evaluate(v, names, shape)


def evaluate(values, names=None, shape=None):
    """Outputs from one value (float or array) per INPUT_NAMES; a dict in ``names`` order."""
    v = [np.asarray(a, dtype=_F) for a in values]
    if shape is None:
        shape = np.broadcast_shapes(*[a.shape for a in v])
    with np.errstate(all="ignore"):
        if names is not None and list(names) == list(XDOT_NAMES):
            r = dict(zip(XDOT_NAMES, _xdot(v)))
        else:
            r = _outputs(v)
    names = OUTPUT_NAMES if names is None else names
    return {k: np.broadcast_to(r[k], shape) for k in names}


def control_function(t, U):
    """u(t): the rows of U saturated to U_MIN..U_MAX, linearly interpolated, held beyond the ends."""
    t = np.asarray(t, dtype=_F)
    U = np.clip(np.asarray(U, dtype=_F), U_MIN, U_MAX)

    def u_of_t(tt):
        k = np.searchsorted(t, tt, side="right") - 1
        if k < 0:
            return U[0]
        if k >= len(t) - 1:
            return U[-1]
        f = (tt - t[k]) / (t[k + 1] - t[k])
        return U[k] if f <= 1e-12 else U[k] + f * (U[k + 1] - U[k])
    return u_of_t


def _rk_step(f, tab, x, t, dt, u_of_t):
    a, b, c = tab
    ks = []
    for i, ci in enumerate(c):
        xi = x
        for aij, kj in zip(a[i], ks):
            if aij:
                xi = xi + dt * aij * kj
        ks.append(f(xi, u_of_t(t + ci * dt)))
    x_next = x
    for bi, ki in zip(b, ks):
        if bi:
            x_next = x_next + dt * bi * ki
    return x_next, ks[0]


def integrate(x0, t, U, method="rk2"):
    """States at every time in t: x0 (N_STATES,) or (N, N_STATES); U one row of controls per time.

    Controls are saturated and interpolated at the stage times as acdef.dynamics.simulate does; the
    methods are acdef.dynamics.integrate's (AB3 starts with RK2).  Returns (len(t),) + x0.shape.
    """
    if method not in TABLEAUX and method not in ADAMS:
        raise ValueError(f"unknown method {method!r} (choose {', '.join(list(TABLEAUX) + list(ADAMS))})")
    t = np.asarray(t, dtype=_F)
    u_of_t = control_function(t, U)
    out = np.empty((len(t),) + np.shape(x0))
    out[0] = x0
    x = np.asarray(x0, dtype=_F)
    hist = []
    for k in range(len(t) - 1):
        dt = t[k + 1] - t[k]
        if method in TABLEAUX:
            x, _ = _rk_step(deriv, TABLEAUX[method], x, t[k], dt, u_of_t)
        else:
            beta, starter = ADAMS[method]
            s = len(beta)
            if len(hist) < s - 1:
                x_next, k1 = _rk_step(deriv, TABLEAUX[starter], x, t[k], dt, u_of_t)
                hist.insert(0, k1)
                x = x_next
            else:
                hist.insert(0, deriv(x, u_of_t(t[k])))
                del hist[s:]
                x = x + dt * sum(bj * fj for bj, fj in zip(beta, hist))
        out[k + 1] = x
    return out
'''


def generate(spec: ModelSpec) -> str:
    if spec.extra_inputs:
        raise ValueError(f"cannot generate code for a program with override inputs {spec.extra_inputs}")
    low = Lowered(spec)
    prog = low.prog
    xdot_roots = [prog.outputs[n] for n in spec.xdot_names]
    all_roots = list(prog.outputs.values())
    L: list[str] = []
    L += ['"""State derivative, outputs and fixed-step integrators of one aircraft (NumPy).', "",
          f"Generated by acdef.backends.numpy_gen (generator {GENERATOR_VERSION}, acdef {__version__}) from the",
          "acdef IR of the model NAME read from SOURCE_FILE; do not edit.  Imports only numpy.",
          "Vectorised over any leading batch axis: x (..., N_STATES), u (..., N_CONTROLS).",
          "Semantics of acdef.interp: sign(0) = 0,",
          "comparisons give 1.0/0.0, where(c, a, b) takes a when c != 0, min/max are fmin/fmax; table",
          "look-up i = clip(searchsorted(bp, x, 'right') - 1, 0, n - 2), t = (x - bp[i]) / (bp[i+1] - bp[i]),",
          "clamp clips t to [0, 1], error raises EvaluationError outside the breakpoints, linear leaves t;",
          "corners are blended innermost axis first.",
          "",
          "deriv(x, u) -> xdot;  outputs(x, u) -> dict;  integrate(x0, t, U, method) -> states at t.",
          '"""', "", "import numpy as np", "", f"NAME = {py_str(spec.name)}", f"SOURCE_FILE = {py_str(spec.file)}",
          f"N_STATES = {len(spec.states)}", f"N_CONTROLS = {len(spec.controls)}"]
    L += _tuple_lines("STATE_NAMES", spec.states)
    L += _tuple_lines("CONTROL_NAMES", spec.controls)
    L += _tuple_lines("INPUT_NAMES", list(prog.inputs))
    L += _tuple_lines("XDOT_NAMES", spec.xdot_names)
    L += _tuple_lines("OUTPUT_NAMES", list(prog.outputs))
    L += [f"U_MIN = np.array([{', '.join(repr(v) for v in spec.u_min)}])",
          f"U_MAX = np.array([{', '.join(repr(v) for v in spec.u_max)}])", ""]
    L += _methods_literal()
    L += ["", "_F = np.float64", "", "",
          "class EvaluationError(ValueError):",
          '    """A table axis with extrapolate: error was evaluated outside its breakpoints."""', "", "",
          "def _last_diff(flat, shape):",
          '    """v[..., j+1] - v[..., j] at the flat position of v[..., j] (0 in the last column)."""',
          "    v = flat.reshape(shape)", "    d = np.zeros_like(v)", "    d[..., :-1] = v[..., 1:] - v[..., :-1]",
          "    return d.ravel()", "", "",
          "# -- breakpoints (each distinct vector once; _D = bp[1:] - bp[:-1]) " + "-" * 28]
    for bs in low.bpsets.values():
        L.append("# " + comment(f"{bs.ident}: {bs.n} points, used by " + ", ".join(bs.users)))
        L += _array(f"_{bs.ident}", bs.values)
        L.append(f"_{bs.ident}_D = _{bs.ident}[1:] - _{bs.ident}[:-1]")
    L += ["", "# -- tables (values flattened, first axis outermost) " + "-" * 41]
    for ti in sorted(low.tables):
        info = low.tables[ti]
        L += ["# " + comment(c) for c in info.comment()]
        L += _array(f"_{info.ident}", info.flat)
        L.append(f"_{info.ident}_D = _last_diff(_{info.ident}, {info.shape!r})")
    L += ["", ""]
    body = _Body(low, xdot_roots)
    ret = ["    return (" + ", ".join(body.f(r) for r in xdot_roots) + ",)"]
    L += _function("_xdot", "State derivatives (XDOT_NAMES order) from one value per INPUT_NAMES.", body, ret)
    L += ["", ""]
    body = _Body(low, all_roots)
    ret = ["    return {"] + [f"        {py_str(k)}: {body.f(i)}," for k, i in prog.outputs.items()] + ["    }"]
    L += _function("_outputs", "Every named output, from one value per INPUT_NAMES.", body, ret)
    text = "\n".join(L) + "\n" + _RUNTIME
    return text
