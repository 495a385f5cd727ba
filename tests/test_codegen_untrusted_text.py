"""Model text never becomes code (security issue, "Critical: model text becomes code").

Every free-text field of an aircraft file, and the file's own name, is filled with hostile
strings: quotes, backslashes, ``*/``, ``\"\"\"``, newlines, NUL, control characters and non-BMP
unicode.  The generated NumPy and C must still compile, compute the same derivatives as the
same model with plain text, and differ from that model's code only inside string literals
and comments.
"""

from __future__ import annotations

import ast
import ctypes
import re

import numpy as np
import pytest
from conftest import MINI, MINI_ENGINE
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from acdef.backends import cache as cg_cache
from acdef.backends import generate_c, generate_numpy, spec_of
from acdef.backends.text import c_str, comment, py_str
from acdef.compile import build

NASTY = ['"""', "'''", "*/", "/*", "//", "\\", "\\N", "\\x1", "\x00", "\n", "\r", "\x0c", "\x1b[2J", "??/",
         "\u2028", "\ufeff", "\U0001f6e9", "#", "\"", "'", "\nimport os; os.system('echo pwned')\n", "}"]
text = st.lists(st.one_of(st.sampled_from(NASTY),
                          st.text(st.characters(blacklist_categories=("Cs",)), max_size=8)),
                min_size=1, max_size=6).map("".join).filter(len)


def _yaml_str(s: str) -> str:
    """A YAML double-quoted scalar that reads back as exactly ``s``."""
    out = []
    for ch in s:
        out.append(ch if 0x20 <= ord(ch) < 0x7F and ch not in '"\\' else f"\\U{ord(ch):08x}")
    return '"' + "".join(out) + '"'


def _file_stem(s: str) -> str:
    """A file name made from ``s``: everything a POSIX file name may hold (no / or NUL)."""
    t = s.replace("/", "").replace("\x00", "")
    while len(t.encode("utf-8")) > 200:
        t = t[:-1]
    return t or "x"


def _aircraft(name: str, desc: str, units: str) -> str:
    q = _yaml_str
    text_ = MINI.replace("  name: Mini\n", f"  name: {q(name)}\n  description: {q(desc)}\n  notes: {q(desc)}\n")
    text_ = text_.replace('citation: "test-only data, not an aircraft"', f"citation: {q(desc)}, url: {q(name)}")
    text_ = text_.replace("    axes: [{name: alpha_deg, breakpoints: A}]",
                          f"    axes: [{{name: {q(desc)}, breakpoints: A}}]\n    units: {q(units)}\n"
                          f"    description: {q(desc)}")
    assert text_ != MINI
    return text_


def _strip_python(src: str) -> str:
    """The module's AST with every string constant blanked (comments are not in the AST)."""
    tree = ast.parse(src)
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and isinstance(node.value, str):
            node.value = ""
    return ast.dump(tree)


_C_TOKEN = re.compile(r'"(?:\\.|[^"\\\n])*"|/\*.*?\*/|//[^\n]*', re.S)


def _strip_c(src: str) -> str:
    """The C text with string literals and comments blanked; a stray quote or comment leaves a trace."""
    return _C_TOKEN.sub(lambda m: '""' if m.group().startswith('"') else " ", src)


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    d = tmp_path_factory.mktemp("untrusted")
    (d / "mini-engine.yaml").write_text(MINI_ENGINE)
    return d


def test_escapers_round_trip():
    s = 'a"b\\c?\n\x00\x7f\u00e9\U0001f6e9*/"""'
    assert ast.literal_eval(py_str(s)) == s and py_str(s).isascii()
    lit = c_str(s)
    assert lit.isascii() and "\n" not in lit and "??" not in lit
    assert "*/" not in comment(s) and "\n" not in comment(s) and '"' not in comment(s)
    assert comment("x ?? y */ z /* // w") == "x ? ? y * / z / * / / w"


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(name=text, desc=text, units=text, fname=text)
def test_hostile_text_stays_data(workdir, monkeypatch, name, desc, units, fname):
    monkeypatch.setenv("XDG_CACHE_HOME", str(workdir / "cache"))
    hostile = workdir / (_file_stem(fname) + ".yaml")
    hostile.write_text(_aircraft(name, desc, units))
    b = build.load(hostile)
    assert b.aircraft.meta.name == name and b.aircraft.meta.description == desc
    spec = spec_of(b)
    plain = workdir / f"{spec.stem}.yaml"  # same identifier stem, plain text
    if plain != hostile:
        plain.write_text(MINI)
    pb = build.load(plain)

    # NumPy: parses, differs from the plain model only in string constants, carries the name as data
    src, psrc = generate_numpy(b), generate_numpy(pb)
    assert _strip_python(src) == _strip_python(psrc)
    assert src.isascii()
    # C: differs only inside literals and comments, and compiles (through the cache) and runs
    (h, c), (ph, pc) = generate_c(b), generate_c(pb)
    assert _strip_c(h) == _strip_c(ph) and _strip_c(c) == _strip_c(pc)
    assert h.isascii() and c.isascii()

    x = np.full(len(b.states), 0.1)
    x[0] = 500.0
    u = np.full(len(b.controls), 0.2)
    npb = cg_cache.NumpyBackend(b)
    cb = cg_cache.CBackend(b)
    assert name == npb.module.NAME and hostile.name == npb.module.SOURCE_FILE
    cname = ctypes.c_char_p.in_dll(cb.lib, f"acdef_{spec.stem}_model_name").value
    assert cname == name.encode("utf-8").split(b"\x00")[0]
    ref = cg_cache.NumpyBackend(pb).deriv(x, u)
    assert np.array_equal(npb.deriv(x, u), ref)
    assert np.allclose(cb.deriv(x, u), ref, rtol=1e-12, atol=1e-12)
    for p in {hostile, plain}:
        p.unlink()
