"""Back ends under hostile input (issue #8): the code cache, compiler failures, C status codes,
tables near the float64 limit, huge powers and literals in expressions."""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import textwrap
import uuid
from pathlib import Path

import numpy as np
import pytest

from acdef.backends import cache as cg_cache
from acdef.backends.cache import CBackend, NumpyBackend, find_compiler
from acdef.backends.interp import InterpBackend
from acdef.backends.lower import ModelSpec
from acdef.ir import Program, TableData

CC = find_compiler()
needs_cc = pytest.mark.skipif(CC is None, reason="no C compiler")
NOBODY = 65534


def spec_with(tables: list[TableData], args: list[list[str]] | None = None, tag: str = "") -> ModelSpec:
    """A one-state model: xdot.x = sum of the tables looked up at (x, u, x, u, ...) plus a constant
    unique to ``tag`` (so each test builds its own library, never one loaded earlier)."""
    p = Program(["x", "u"])
    acc = p.const(float(uuid.UUID(bytes=uuid.uuid5(uuid.NAMESPACE_URL, tag or uuid.uuid4().hex).bytes).int % 997))
    outs = {}
    for k, t in enumerate(tables):
        p.tables.append(t)
        names = (args[k] if args else None) or [("x", "u")[j % 2] for j in range(len(t.breakpoints))]
        node = p.table_call(k, *[p.input(n) for n in names])
        outs[f"t{k}"] = node
        acc = p.op("add", acc, node)
    p.outputs["xdot.x"] = acc
    p.outputs.update(outs)
    return ModelSpec("hostile", "hostile", "hostile.yaml", p, ["x"], ["u"], [-1e9], [1e9])


def small_spec(tag: str = "") -> ModelSpec:
    return spec_with([TableData("T", [np.array([0.0, 1.0, 2.0])], np.array([0.0, 10.0, 40.0]), ["linear"])],
                     tag=tag)


# -- the compiled-code cache -----------------------------------------------------------------------

RUN = textwrap.dedent("""
    import sys
    from acdef.backends.cache import CBackend, NumpyBackend
    from acdef.dynamics.plant import Plant
    kind, path = sys.argv[1], sys.argv[2]
    pl = Plant.load(path)
    b = (CBackend if kind == "c" else NumpyBackend)(pl)
    print(getattr(b, "library_path", "") or b.module.__file__)
    print(repr(b.deriv(pl.default_x(), pl.default_u()).tolist()))
""")


def run(kind: str, model: Path, xdg: Path, **env: str) -> subprocess.CompletedProcess[str]:
    e = dict(os.environ, XDG_CACHE_HOME=str(xdg), **env)
    e["PYTHONPATH"] = str(Path(__file__).resolve().parents[1])
    return subprocess.run([sys.executable, "-c", RUN, kind, str(model)], env=e, capture_output=True, text=True,
                          timeout=300)


def evil_library(tmp_path: Path, marker: Path) -> bytes:
    """A shared object whose constructor writes ``marker`` (what an attacker would plant)."""
    src = tmp_path / "evil.c"
    src.write_text('#include <stdio.h>\n__attribute__((constructor)) static void pwn(void)\n'
                   f'{{ FILE *f = fopen("{marker}", "w"); if (f) {{ fputs("ran", f); fclose(f); }} }}\n')
    so = tmp_path / "evil.so"
    assert CC is not None
    subprocess.run(CC + ["-shared", "-fPIC", "-o", str(so), str(src)], check=True)
    return so.read_bytes()


@needs_cc
def test_cache_folders_are_private_and_entries_carry_their_hash(mini_yaml, tmp_path):
    xdg = tmp_path / "xdg"
    r = run("c", mini_yaml, xdg)
    assert r.returncode == 0 and "warning" not in r.stderr, r.stderr
    for d in (xdg / "acdef", xdg / "acdef" / "c"):
        assert (d.stat().st_mode & 0o777) == 0o700
    lib = Path(r.stdout.split()[0])
    import hashlib
    assert (lib.parent / (lib.name + ".sha256")).read_text().strip() == hashlib.sha256(lib.read_bytes()).hexdigest()


@needs_cc
@pytest.mark.parametrize("damage", ["planted", "truncated", "empty", "garbage", "no-sidecar"])
def test_a_bad_cache_entry_is_rebuilt_with_one_warning_and_never_loaded(mini_yaml, tmp_path, damage):
    xdg = tmp_path / "xdg"
    first = run("c", mini_yaml, xdg)
    assert first.returncode == 0, first.stderr
    lib = Path(first.stdout.split()[0])
    good = lib.read_bytes()
    marker = tmp_path / "constructor-ran"
    if damage == "planted":
        lib.write_bytes(evil_library(tmp_path, marker))
    elif damage == "truncated":
        lib.write_bytes(good[:len(good) // 2])  # mapped as is, this was a SIGBUS
    elif damage == "empty":
        lib.write_bytes(b"")
    elif damage == "garbage":
        lib.write_bytes(os.urandom(4096))
    else:
        (lib.parent / (lib.name + ".sha256")).unlink()
    again = run("c", mini_yaml, xdg)
    assert again.returncode == 0, again.stderr
    assert not marker.exists()
    assert again.stderr.count("warning") == 1 and "SHA-256" in again.stderr and "rebuilding" in again.stderr
    assert again.stdout == first.stdout  # same entry, same numbers
    assert lib.read_bytes() == good  # rebuilt identically (deterministic build)
    third = run("c", mini_yaml, xdg)
    assert third.returncode == 0 and "warning" not in third.stderr


@needs_cc
@pytest.mark.parametrize("how", ["other-user", "group-writable", "symlink"])
def test_a_cache_folder_not_private_to_the_user_is_refused(mini_yaml, tmp_path, how):
    """Even with a planted library AND a matching hash, nothing from a foreign folder is loaded."""
    xdg = tmp_path / "xdg"
    first = run("c", mini_yaml, xdg)
    lib = Path(first.stdout.split()[0])
    marker = tmp_path / "constructor-ran"
    evil = evil_library(tmp_path, marker)
    lib.write_bytes(evil)
    import hashlib
    (lib.parent / (lib.name + ".sha256")).write_text(hashlib.sha256(evil).hexdigest())
    root = xdg / "acdef"
    if how == "other-user":
        if os.getuid() != 0:
            pytest.skip("needs root to chown")
        for p in [root, *root.rglob("*")]:
            os.chown(p, NOBODY, NOBODY)
    elif how == "group-writable":
        os.chmod(root / "c", 0o770)
    else:
        (tmp_path / "elsewhere").mkdir()
        root.rename(tmp_path / "elsewhere" / "acdef")
        root.symlink_to(tmp_path / "elsewhere" / "acdef")
    tmpdir = tmp_path / "tmp"
    tmpdir.mkdir()
    r = run("c", mini_yaml, xdg, TMPDIR=str(tmpdir))
    assert r.returncode == 0, r.stderr
    assert not marker.exists()
    assert r.stderr.count("warning") == 1 and "not using the cache folder" in r.stderr
    assert r.stdout.split()[1:] == first.stdout.split()[1:]
    assert list(tmpdir.iterdir()) == []  # the private build folder is gone


def test_the_numpy_module_runs_from_memory_never_from_the_cache_file(mini_yaml, tmp_path):
    xdg = tmp_path / "xdg"
    first = run("numpy", mini_yaml, xdg)
    assert first.returncode == 0 and "warning" not in first.stderr, first.stderr
    path = Path(first.stdout.split()[0])
    good = path.read_text()
    marker = tmp_path / "module-ran"
    path.write_text(f"open({str(marker)!r}, 'w').write('ran')\n" + good)
    again = run("numpy", mini_yaml, xdg)
    assert again.returncode == 0 and not marker.exists()
    assert again.stderr.count("warning") == 1 and "rewriting" in again.stderr
    assert again.stdout == first.stdout and path.read_text() == good


@pytest.mark.parametrize("how", ["unwritable", "read-only"])
def test_an_unusable_cache_leaves_no_temporary_folder(tmp_path, monkeypatch, how):
    """Built in a private temporary folder, loaded, and the folder removed (it used to stay)."""
    tmpdir = tmp_path / "tmp"
    tmpdir.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(tmpdir))
    if how == "unwritable":
        (tmp_path / "a-file").write_text("")
        monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "a-file" / "cache"))
    else:  # the folders are fine but no file can be written there (root ignores chmod)
        monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))

        def refuse(path, data):
            raise PermissionError(13, "Permission denied", str(path))

        monkeypatch.setattr(cg_cache, "atomic_write", refuse)
    spec = small_spec(f"unusable-{how}-{tmp_path}")
    backends = [NumpyBackend(spec)] + ([CBackend(spec)] if CC else [])
    for b in backends:
        np.testing.assert_array_equal(b.deriv([1.5], [0.0]), InterpBackend(spec).deriv([1.5], [0.0]))
    assert list(tmpdir.iterdir()) == []
    if how == "read-only":
        assert [p.name for p in (tmp_path / "xdg" / "acdef" / "c").iterdir()] == []


# -- a compiler that rejects the code ----------------------------------------------------------------

def test_a_rejected_build_is_an_error_naming_a_generator_bug_exit_1(mini_yaml, tmp_path, monkeypatch, capsys):
    from acdef.cli.main import main

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    monkeypatch.setenv("CC", "false")  # a compiler that exists and fails
    assert main(["sim", str(mini_yaml), "--duration", "0.1", "--backend", "c", "--out", str(tmp_path / "o.csv"),
                 "--plot", ""]) == 1
    err = capsys.readouterr().err
    assert "bug in acdef's C generator" in err and "NumPy" not in err.replace("--backend numpy", "")
    assert not (tmp_path / "o.csv").exists()
