"""A suite of broken aircraft files: every problem reported, located, no traceback, exit 1."""

import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from conftest import MINI, MINI_ENGINE

from acdef.compile import build
from acdef.compile.sets import apply_sets
from acdef.errors import ModelError

LOC = re.compile(r"^(?P<file>[^:]+):(?P<line>\d+):(?P<col>\d+): (?P<msg>.+) \[(?P<code>[a-z_]+)")


def issues_for(tmp_path, text, engine=MINI_ENGINE):
    (tmp_path / "mini-engine.yaml").write_text(engine)
    p = tmp_path / "bad.yaml"
    p.write_text(text)
    with pytest.raises(ModelError) as e:
        build.load(p)
    return e.value.issues, text.splitlines()


#: name -> (broken text, expected code, text the issue's line contains)
CASES = {c["name"]: (c["replace"], c["with"], c["code"], c["needle"])
         for c in yaml.safe_load((Path(__file__).parent / "broken_cases.yaml").read_text(encoding="utf-8"))}


@pytest.mark.parametrize("name", list(CASES))
def test_broken_file_is_located(tmp_path, name):
    old, new, code, needle = CASES[name]
    assert old in MINI, "the case no longer edits the model"
    issues, lines = issues_for(tmp_path, MINI.replace(old, new))
    hit = [i for i in issues if i.code == code]
    assert hit, [str(i) for i in issues]
    i = hit[0]
    assert i.file.endswith(".yaml") and i.line >= 1 and i.col >= 1
    m = LOC.match(str(i))
    assert m, str(i)
    if needle and i.file.endswith("bad.yaml"):  # engine-file issues point into the engine file
        assert needle in lines[i.line - 1], (str(i), lines[i.line - 1])


def test_more_than_two_engines_is_an_error_at_the_third(tmp_path):
    old, new, _, _ = CASES["three engines"]
    issues, lines = issues_for(tmp_path, MINI.replace(old, new))
    (i,) = [i for i in issues if i.code == "engines"]
    assert "at most 2 engines" in i.message and "'e3'" in i.message
    assert i.loc == ("engines", 2) and "name: e3" in lines[i.line - 1]


def test_all_errors_in_one_run(tmp_path):
    text = MINI.replace('CY: "-0.9*beta', 'CY: "-0.9*betta').replace("Iy: 55814", "Iy: -5")
    text = text.replace("[-10, 0, 10, 20, 30]", "[-10, 0, 10, 10, 30]")
    # schema errors (negative inertia) and semantic ones (unknown name, breakpoints) together
    issues, _ = issues_for(tmp_path, text)
    assert {"greater_than", "unknown_name", "breakpoints"} <= {i.code for i in issues}


def test_a_control_with_a_schema_error_does_not_cascade(tmp_path):
    # the elevator's limits are wrong; expressions naming 'de' must not also be reported
    text = MINI.replace("min: -25, max: 25", "min: 25, max: -25").replace('CY: "-0.9*beta', 'CY: "-0.9*betta')
    issues, _ = issues_for(tmp_path, text)
    codes = [i.code for i in issues]
    assert "value_error" in codes and "unknown_name" in codes
    assert not any("'de'" in i.message or "'elevator'" in i.message for i in issues if i.code == "unknown_name")
    text2 = MINI.replace('CY: "-0.9*beta', 'CY: "-0.9*betta').replace('Cl: "-0.1*beta', 'Cl: "-0.1*bta')
    text2 = text2.replace("[-10, 0, 10, 20, 30]", "[-10, 0, 10, 10, 30]")
    issues2, _ = issues_for(tmp_path, text2)
    codes = sorted(i.code for i in issues2)
    assert codes.count("unknown_name") == 2 and "breakpoints" in codes


def test_column_points_into_the_expression(tmp_path):
    issues, lines = issues_for(tmp_path, MINI.replace('CY: "-0.9*beta', 'CY: "-0.9*betta'))
    i = [i for i in issues if i.code == "unknown_name"][0]
    assert lines[i.line - 1][i.col - 1:].startswith("betta")


def test_cli_validate_broken_file_no_traceback(tmp_path):
    (tmp_path / "mini-engine.yaml").write_text(MINI_ENGINE)
    p = tmp_path / "bad.yaml"
    p.write_text(MINI.replace('CY: "-0.9*beta', 'CY: "-0.9*betta'))
    r = subprocess.run([sys.executable, "-m", "acdef.cli", "validate", str(p)], capture_output=True, text=True)
    assert r.returncode == 1
    assert "Traceback" not in r.stderr
    assert re.search(r"bad\.yaml:\d+:\d+: unknown name 'betta'", r.stderr)


def test_bad_check_names_are_located(tmp_path):
    from acdef.dynamics.checkcases import run_checks

    (tmp_path / "mini-engine.yaml").write_text(MINI_ENGINE)
    p = tmp_path / "c.yaml"
    p.write_text(MINI + "checks:\n  - {name: c1, source: test, inputs: {alfa: 1}, expected: {CX: 0}}\n"
                 "  - {name: c2, source: test, inputs: {vt: 500}, expected: {CQ: 0}}\n")
    _, issues = run_checks(build.load(p))
    assert {i.code for i in issues} == {"unknown_name"} and len(issues) == 2
    assert all(i.line > 0 for i in issues)


def test_multi_line_expression_error_points_at_the_right_line(tmp_path):
    text = MINI.replace('  CY: "-0.9*beta + 0.002*dr"', '  CY: -0.9*beta\n    + 0.002*dr\n    + 0.1*rudr')
    issues, lines = issues_for(tmp_path, text)
    i = [i for i in issues if i.code == "unknown_name"][0]
    assert lines[i.line - 1][i.col - 1:].startswith("rudr"), (str(i), lines[i.line - 1])


POLY = """\
polynomials:
  P:
    variables: [a, b]
    piecewise_on: a
    pieces:
      - upto: 10
        terms: {"1": 0.1, "a*c^2": 0.2}
      - terms: {"a": 0.3}
    source: test
"""


def test_bad_polynomial_is_located_even_when_never_called(tmp_path):
    issues, lines = issues_for(tmp_path, MINI.replace("variables:\n", POLY + "variables:\n"))
    hit = [i for i in issues if i.code == "polynomial"]
    assert len(hit) == 1 and "a*c^2" in lines[hit[0].line - 1]


def test_polynomial_pieces_need_upto_and_a_selector(tmp_path):
    text = POLY.replace("      - upto: 10\n        terms", "      - terms").replace("    piecewise_on: a\n", "")
    issues, _ = issues_for(tmp_path, MINI.replace("variables:\n", text.replace("a*c^2", "a*b^2") + "variables:\n"))
    msgs = [i.message for i in issues if i.code == "polynomial"]
    assert any("piecewise_on" in m for m in msgs) and any("upto" in m for m in msgs)


def test_schema_and_expression_syntax_errors_in_one_run(tmp_path):
    text = MINI.replace("Iy: 55814", "Iy: -5").replace('CY: "-0.9*beta + 0.002*dr"', 'CY: "-0.9*beta + "')
    issues, _ = issues_for(tmp_path, text)
    assert {"greater_than", "syntax"} <= {i.code for i in issues}


@pytest.mark.parametrize("rows,needle", [
    ("alpha_deg,value\n-10,1\n0,2,3\n", "3 values, the header has 2"),
    ("alpha_deg,value\n-10,1\n0,nan\n", "finite"),
    ("alpha_deg,value\n-10,1\n0,x\n", "not a number"),
])
def test_table_csv_errors_point_into_the_csv(tmp_path, rows, needle):
    (tmp_path / "t.csv").write_text("# test table\n" + rows)
    text = MINI.replace("axes: [{name: alpha_deg, breakpoints: A}]\n    data: [0.77, 0.0, -0.77, -1.54, -2.2]",
                        "axes: [{name: alpha_deg}]\n    file: t.csv")
    issues, _ = issues_for(tmp_path, text)
    i = [i for i in issues if i.code == "table_csv"][0]
    assert i.file.endswith("t.csv") and i.line == 4 and needle in i.message


def test_table_csv_not_utf8(tmp_path):
    (tmp_path / "t.csv").write_bytes(b"\xff\xfe\x00alpha")
    text = MINI.replace("axes: [{name: alpha_deg, breakpoints: A}]\n    data: [0.77, 0.0, -0.77, -1.54, -2.2]",
                        "axes: [{name: alpha_deg}]\n    file: t.csv")
    issues, _ = issues_for(tmp_path, text)
    assert any("not a UTF-8" in i.message for i in issues)


def test_very_long_expression_is_an_error_not_a_crash(tmp_path):
    text = MINI.replace('CY: "-0.9*beta + 0.002*dr"', 'CY: "' + "+".join(["beta"] * 3000) + '"')
    issues, _ = issues_for(tmp_path, text)
    assert [i.code for i in issues] == ["too_deep"]


def test_did_you_mean_covers_built_in_names(tmp_path):
    issues, _ = issues_for(tmp_path, MINI.replace('CY: "-0.9*beta', 'CY: "-0.9*betta'))
    assert "did you mean beta" in [i for i in issues if i.code == "unknown_name"][0].message


def test_exponent_without_a_dot_is_a_number(tmp_path):
    # PyYAML alone reads 1e-6 as a string; acdef's loader reads it as YAML 1.2 / JSON do
    (tmp_path / "mini-engine.yaml").write_text(MINI_ENGINE)
    p = tmp_path / "ok.yaml"
    p.write_text(MINI + "checks:\n  - {name: c, source: test, inputs: {vt: 500}, expected: {CY: 0}, tolerance: 1e-6}\n")
    assert build.load(p).aircraft.checks[0].tolerance == 1e-6


def test_cycle_among_engine_variables_is_reported_in_the_engine_file(tmp_path):
    engine = MINI_ENGINE + "variables:\n  a1: 'a2 + 1'\n  a2: 'a1 * 2'\n"
    issues, _ = issues_for(tmp_path, MINI, engine=engine)
    hit = [i for i in issues if i.code == "cycle"]
    assert hit and hit[0].file.endswith("mini-engine.yaml")


def test_set_overrides_by_dotted_path_index_and_name():
    data = {"mass": {"xcg": 0.3}, "controls": [{"name": "elevator", "max": 25}, {"name": "aileron", "max": 21}]}
    apply_sets(data, {"mass.xcg": 0.25, "controls.aileron.max": 20, "controls.0.max": 24, "mass.h_eng": 1.0})
    assert data == {"mass": {"xcg": 0.25, "h_eng": 1.0},
                    "controls": [{"name": "elevator", "max": 24}, {"name": "aileron", "max": 20}]}
    for bad in ("nothing", "mass.a.b", "controls.rudder.max", "mass.xcg.deeper"):
        with pytest.raises(KeyError):
            apply_sets(data, {bad: 1})


def test_set_of_a_missing_key_is_a_model_error(tmp_path):
    (tmp_path / "mini-engine.yaml").write_text(MINI_ENGINE)
    (tmp_path / "ok.yaml").write_text(MINI)
    with pytest.raises(ModelError) as e:
        build.load(tmp_path / "ok.yaml", {"geometry.nothing.deeper": 1})
    (i,) = e.value.issues
    assert i.code == "bad_set" and "geometry.nothing.deeper" in i.message


def test_engine_file_problems_are_located_in_the_engine_file(tmp_path):
    p = tmp_path / "engine.yaml"
    p.write_text(MINI_ENGINE)
    assert build.validate_engine_file(p) == []
    p.write_text(MINI_ENGINE.replace('thrust: "tmax', 'thrust: "unknown_thing + tmax'))
    issues = build.validate_engine_file(p)
    assert [i.code for i in issues] == ["unknown_name"]
    assert issues[0].file == str(p) and "unknown_thing" in p.read_text().splitlines()[issues[0].line - 1]
