"""The op registry is the one place op meanings live: every back end and the expression
language agree with it, and the MathML spellings match the DAVE-ML exporter's tables."""

from __future__ import annotations

import math

import numpy as np
import pytest

import acdef.interop.daveml.mathml as M
from acdef.backends import emit
from acdef.backends.interp import Interpreter
from acdef.compile import expr
from acdef.interop.daveml.dtd import MATHML_ELEMENTS
from acdef.ir import OPS, REGISTRY, Program
from acdef.ir.ops import BUILTIN_FUNCS, OP_FUNCS, SUGAR_FUNCS, c_helpers

#: ops whose scalar meaning is libm's and array meaning NumPy's (correctly rounded ones excluded)
LIBM = {"pow", "exp", "log", "log10", "sin", "cos", "tan", "asin", "acos", "atan", "atan2"}
SAMPLES = [-2.5, -1.0, -0.0, 0.0, 0.25, 1.0, 3.0, math.inf, -math.inf, math.nan]


def test_every_op_has_every_back_end():
    for name, op in REGISTRY.items():
        assert op.name == name and OPS[name] == op.arity >= 1
        assert callable(op.scalar) and callable(op.array), name
        for target in (op.numpy, op.c):
            assert target.template.count("{") >= 1, name
            used = {int(k.lstrip("b")) for k in _fields(target.template)}
            assert used == set(range(op.arity)), (name, target.template)
        if op.c.helper:
            assert op.c.helper in c_helpers() and op.c.helper in op.c.helper_source
        assert op.mathml.form in ("apply", "piecewise", "csymbol", "refuse"), name
        assert (op.mathml.element is None) == (op.mathml.form == "refuse"), name


def _fields(template: str) -> list[str]:
    import string

    return [f for _, f, _, _ in string.Formatter().parse(template) if f is not None]


@pytest.mark.parametrize("name", sorted(REGISTRY))
def test_scalar_and_array_semantics_agree(name):
    """The interpreter's two modes (and constant folding) use the registry and agree on IEEE edge cases."""
    op = REGISTRY[name]
    rng = np.random.default_rng(1)
    pts = [tuple(rng.choice(SAMPLES, op.arity)) for _ in range(200)]
    p = Program([f"a{k}" for k in range(op.arity)])
    p.outputs["r"] = p.op(name, *[p.input(f"a{k}") for k in range(op.arity)])
    it = Interpreter(p)
    cols = [np.array([q[k] for q in pts]) for k in range(op.arity)]
    arr = it.run(cols)[0]
    for j, q in enumerate(pts):
        s = it.run([float(v) for v in q])[0]
        same = s == arr[j] or (math.isnan(s) and math.isnan(arr[j]))
        if name in LIBM:  # libm (scalar, C) and NumPy's own loops (array) may differ in the last bits
            same = same or bool(np.isclose(s, arr[j], rtol=4e-16, atol=0.0))
        assert same, (name, q, s, arr[j])
        if any(v == 0.0 and math.copysign(1.0, v) < 0 for v in q):
            continue  # Program.const folds -0.0 into 0.0 (one node), so folding sees +0.0
        folded = Program([])
        i = folded.op(name, *[folded.const(v) for v in q])
        if folded.nodes[i].kind == "const":
            v = folded.nodes[i].value
            assert v == s or (math.isnan(v) and math.isnan(s)) or (v == 0.0 and s == 0.0), (name, q)


def test_generated_spellings_cover_every_op():
    """Each target spells every op with its own names (NumPy ufuncs, libm or a helper)."""
    for op in REGISTRY.values():
        assert "np." not in op.c.template, op.name
        if op.func and op.name not in ("where",):
            assert op.numpy.template.startswith("np."), op.name


def test_expression_functions_come_from_the_registry():
    assert set(BUILTIN_FUNCS) == expr.FUNCS
    assert set(OP_FUNCS) <= set(REGISTRY)
    assert not set(SUGAR_FUNCS) & set(REGISTRY)
    # every function the language names compiles (to registry ops only)
    for f in sorted(expr.FUNCS):
        k = {"piecewise": 3, "clip": 3}.get(f, OP_FUNCS[f].arity if f in OP_FUNCS else 1)
        p = Program(["x"])
        res = expr.Resolver(lambda n, p=p: p.input(n) if n == "x" else None, lambda n, a: None, lambda: ["x"])
        expr.compile_expr(f"{f}({', '.join(['x'] * k)})", p, res)
        assert all(n.op in REGISTRY for n in p.nodes if n.kind == "op"), f


def test_mathml_spellings_are_mathml_elements():
    """Every MathML spelling names an element the DAVE-ML DTD's MathML subset allows, or says why not."""
    for name, op in REGISTRY.items():
        if op.mathml.form == "apply":
            assert op.mathml.element in MATHML_ELEMENTS, name
        elif op.mathml.form == "refuse":
            assert op.mathml.reason, name
    assert REGISTRY["atan2"].mathml.element == "atan2"  # the csymbol's text (mathml.ATAN2_URL)


@pytest.mark.parametrize("name", sorted(n for n, o in REGISTRY.items() if o.mathml.form == "apply"))
def test_mathml_spelling_means_the_op(name):
    """The DAVE-ML side's evaluation of each op's MathML element equals the registry's meaning."""
    op = REGISTRY[name]
    node = M.el("math", M.apply(op.mathml.element, *[M.ci(f"a{k}") for k in range(op.arity)]))
    rng = np.random.default_rng(7)
    for _ in range(50):
        vals = [float(v) for v in rng.uniform(0.1, 3.0, op.arity) * rng.choice([-1.0, 1.0], op.arity)]
        if name in ("sqrt", "log", "log10", "asin", "acos", "pow"):
            vals = [abs(v) / 3.0 for v in vals]  # inside the real domain
        got = M.evaluate(node, lambda n, vals=vals: vals[int(n[1:])])
        want = op.scalar(*vals)
        assert got == pytest.approx(want, rel=1e-15, abs=0.0), (name, vals)


def test_literals_round_trip():
    for v in (0.1, -2.5, 1e-300, 5e-324, 1e16, -0.0, 123456789.123):
        for nan, inf in (("np.nan", "np.inf"), ("NAN", "INFINITY")):
            s = emit.float_literal(v, nan, inf)
            assert float(s.strip("()")) == v
    assert emit.float_literal(-math.inf, "NAN", "INFINITY") == "(-INFINITY)"
    assert emit.float_literal(math.nan, "np.nan", "np.inf") == "np.nan"
