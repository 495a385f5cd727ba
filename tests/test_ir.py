"""The IR node, its printer and locations; the back-end protocol; ``acdef ir``."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from acdef.backends import backend
from acdef.backends.cache import find_compiler
from acdef.backends.interp import InterpBackend, Interpreter
from acdef.backends.protocol import Backend
from acdef.compile import build
from acdef.dynamics.integrate import control_function, integrate
from acdef.dynamics.plant import Plant
from acdef.dynamics.simulate import simulate
from acdef.errors import EvaluationError
from acdef.ir import Kind, Node, Program, SourceLoc, TableData

MODEL = """\
format_version: 1
meta:
  name: Tiny
  description: one error table, called from a folded multi-line expression
  references:
    - {id: t, citation: "test only"}
geometry: {S: 300, b: 30, cbar: 11.32, source: t}
mass: {weight: 20500, Ix: 9496, Iy: 55814, Iz: 63100, Ixz: 982, xcg: 0.3, xcg_ref: 0.35, h_eng: 0, source: t}
controls:
  - {name: elevator, symbol: de, units: deg, min: -25, max: 25, source: t}
tables:
  CE:
    axes: [{name: de, breakpoints: [-10, 0, 10], extrapolate: error}]
    data: [0.1, 0.0, -0.1]
    source: t
coefficients:
  CX: "-0.02"
  CY: "-0.9*beta"
  CZ: "-0.1 - 4*alpha"
  Cl: "-0.1*beta"
  Cm: >
    -0.01*alpha_deg
    + CE(de) * 0.5
  Cn: "0.1*beta"
trim: {vt: 500, h: 10000}
"""


@pytest.fixture()
def tiny(tmp_path):
    p = tmp_path / "tiny.yaml"
    p.write_text(MODEL)
    return p


def test_nodes_have_explicit_fields():
    p = Program(["x"])
    x = p.input("x")
    t = TableData("T", [np.array([0.0, 1.0])], np.array([0.0, 2.0]), ["linear"])
    p.tables.append(t)
    k = p.table_call(0, x)
    c = p.const(2.5)
    m = p.op("mul", k, c)
    assert p.nodes[x] == Node(Kind.INPUT, name="x")
    assert p.nodes[k].kind == Kind.TABLE and p.nodes[k].table == 0 and p.nodes[k].args == (x,)
    assert p.nodes[c].value == 2.5 and p.nodes[m].op == "mul"
    assert p.const(-0.0) == p.const(0.0)
    assert p.op("add", p.const(1.0), p.const(2.0)) == p.const(3.0)  # folded by the registry


def test_locations_do_not_split_nodes_and_the_first_wins():
    p = Program(["x"])
    a, b = SourceLoc("m.yaml", 3, 5), SourceLoc("m.yaml", 9, 1)
    with p.at(a):
        i = p.op("sin", p.input("x"))
    with p.at(b):
        j = p.op("sin", p.input("x"))
        k = p.op("cos", p.input("x"))
    assert i == j and p.nodes[i].loc == a and p.nodes[k].loc == b
    assert str(a) == "m.yaml:3:5"


def test_program_prints_one_line_per_node():
    p = Program(["q", "s"])
    p.outputs["qbar_s"] = p.op("mul", p.input("q"), p.input("s"))
    text = p.text()
    assert text.splitlines() == ["# inputs: q, s", "%0 = input q", "%1 = input s", "%2 = mul %0 %1  # qbar_s"]
    assert str(p) == text


def test_table_call_locations_and_error_messages_in_every_back_end(tiny, tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    pl = Plant.load(tiny)
    lines = MODEL.splitlines()
    line = next(k for k, s in enumerate(lines, 1) if "CE(de)" in s)
    col = lines[line - 1].index("CE(de)") + 1
    tnode = next(n for n in pl.program.nodes if n.kind == Kind.TABLE)
    assert (tnode.loc.line, tnode.loc.col) == (line, col)
    assert f"@ tiny.yaml:{line}:{col}" in pl.program.text(locations=True)
    x, u = pl.default_x(), np.array([12.0])
    want = f"tiny.yaml:{line}:{col}: table CE: axis 1 argument outside [-10, 10] and the axis says extrapolate: error"
    kinds = ["interp", "numpy"] + (["c"] if find_compiler() else [])
    for kind in kinds:
        be = backend(pl, kind)
        assert isinstance(be, Backend) and be.kind == kind
        for xx, uu in ((x, u), (np.tile(x, (3, 1)), np.array([[0.0], [1.0], [12.0]]))):
            with pytest.raises(EvaluationError) as exc:
                be.deriv(xx, uu)
            assert str(exc.value) == want, kind


def test_every_back_end_has_one_interface(tiny, tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    pl = Plant.load(tiny)
    x, u = pl.default_x(), np.array([2.0])
    t = np.arange(0.0, 0.5, 0.01)
    U = np.full((len(t), 1), 5.0)
    ref = pl.deriv(x, u)
    kinds = ["interp", "numpy"] + (["c"] if find_compiler() else [])
    for kind in kinds:
        be = backend(pl, kind)
        np.testing.assert_allclose(be.deriv(x, u), ref, rtol=1e-12)
        np.testing.assert_allclose(be(np.tile(x, (4, 1)), u), np.tile(ref, (4, 1)), rtol=1e-12)
        assert set(be.eval(x, u, ["qbar", "Cm"])) == {"qbar", "Cm"}
        X = be.integrate(x, t, U, "rk4")
        want = integrate(pl.deriv, x, t, control_function(t, pl.saturate(U)), "rk4")
        np.testing.assert_allclose(X, want, rtol=1e-9, atol=1e-9)
        traj = simulate(pl, x, t, U, "rk4", deriv=be)  # the protocol, no probing
        np.testing.assert_allclose(traj.x, want, rtol=1e-9, atol=1e-9)
        with pytest.raises(ValueError, match="unknown method"):
            be.integrate(x, t, U, "rk45")
    assert isinstance(backend(pl, "interp"), InterpBackend)


def test_interpreter_leaves_table_data_alone():
    t = TableData("T", [np.array([0.0, 1.0])], np.array([0.0, 2.0]), ["linear"])
    before = set(vars(t))
    p = Program(["x"], tables=[t])
    p.outputs["y"] = p.table_call(0, p.input("x"))
    assert Interpreter(p).run([0.25]) == [0.5]
    assert set(vars(t)) == before


def test_cli_ir_prints_the_program():
    r = subprocess.run([sys.executable, "-m", "acdef.cli", "ir", "f16"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    prog = build.load("f16").program
    assert len([ln for ln in lines if ln.lstrip().startswith("%")]) == len(prog.nodes)
    assert any(ln.endswith("# qbar") and " = mul " in ln for ln in lines)
    assert any(" = table CX0 " in ln for ln in lines)
    r = subprocess.run([sys.executable, "-m", "acdef.cli", "ir", "f16", "--locations"], capture_output=True,
                       text=True)
    assert r.returncode == 0 and "@ f16.yaml:" in r.stdout
