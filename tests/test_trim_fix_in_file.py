"""``trim: fix:`` in the model file holds its values (format issue, item 1: the YAML path was
ignored; ``--fix`` on the command line worked)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
from conftest import MINI, MINI_ENGINE

import acdef
from acdef.dynamics.trim import ConflictError


def _write(tmp_path, trim_line: str):
    (tmp_path / "mini-engine.yaml").write_text(MINI_ENGINE)
    p = tmp_path / "mini.yaml"
    p.write_text(MINI.replace("trim: {vt: 500, h: 10000}", trim_line))
    return p


def _cli(*args: str, cwd) -> tuple[int, dict]:
    r = subprocess.run([sys.executable, "-m", "acdef.cli", *args, "--json"], capture_output=True, text=True, cwd=cwd)
    return r.returncode, (json.loads(r.stdout) if r.stdout.strip() else {})


def test_a_value_fixed_in_the_file_is_held_exactly(tmp_path):
    p = _write(tmp_path, "trim: {vt: 500, h: 10000, fix: {throttle: 0.3}}")
    pl = acdef.Plant.load(p)
    res = acdef.trim(pl)
    assert res.u[pl.control_names.index("throttle")] == 0.3
    assert "throttle" not in res.free


@pytest.mark.parametrize("command", ["trim", "linearize", "sim"])
def test_file_fix_leaves_the_free_set_for_trim_sim_and_linearize(tmp_path, command):
    p = _write(tmp_path, "trim: {vt: 500, h: 10000, fix: {aileron: 0, rudder: 0}}")
    extra = ["--duration", "1", "--out", str(tmp_path / "r.csv"), "--plot", ""] if command == "sim" else []
    rc, out = _cli(command, str(p), *extra, cwd=tmp_path)
    assert rc == 0
    trim = out if command == "trim" else out["trim"]
    assert trim["converged"] and "aileron" not in trim["free"] and "rudder" not in trim["free"]
    assert "elevator" in trim["free"]


def test_file_fix_matches_command_line_fix(tmp_path):
    p = _write(tmp_path, "trim: {vt: 500, h: 10000, fix: {throttle: 0.3}}")
    pl = acdef.Plant.load(p)
    from_file = acdef.trim(pl)
    plain = tmp_path / "plain"
    plain.mkdir()
    pl2 = acdef.Plant.load(_write(plain, "trim: {vt: 500, h: 10000}"))
    from_cli = acdef.trim(pl2, fix={"throttle": 0.3})
    assert list(from_file.u) == list(from_cli.u) and list(from_file.x) == list(from_cli.x)


def test_a_name_both_free_and_fixed_in_the_file_is_an_error(tmp_path):
    p = _write(tmp_path, "trim: {vt: 500, h: 10000, free: [alpha, theta, throttle, elevator], fix: {throttle: 0.3}}")
    with pytest.raises(ConflictError, match="trim.free and trim.fix"):
        acdef.trim(acdef.Plant.load(p))
    rc, _ = _cli("trim", str(p), cwd=tmp_path)
    assert rc == 2
