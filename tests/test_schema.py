"""The published JSON Schema: generated from the pydantic models, committed, and used by editors."""

import json

import jsonschema
import pytest
import yaml

from acdef.compile.build import bundled_dir
from acdef.format.schema import FILES, SCHEMA_DIR, render

BUNDLED = sorted(bundled_dir().glob("*.yaml"))


@pytest.mark.parametrize("kind", list(FILES))
def test_committed_schema_has_not_drifted(kind):
    committed = (SCHEMA_DIR / FILES[kind]).read_text()
    assert committed == render(kind), "run: python -m acdef.format.schema"


@pytest.mark.parametrize("path", BUNDLED + sorted((bundled_dir() / "engines").glob("*.yaml")), ids=lambda p: p.name)
def test_bundled_files_match_the_json_schema_and_point_to_it(path):
    first = path.read_text().splitlines()[0]
    assert first.startswith("# yaml-language-server: $schema=")
    target = (path.parent / first.split("$schema=")[1].strip()).resolve()
    assert target.is_file(), target
    schema = json.loads(target.read_text())
    jsonschema.validate(yaml.safe_load(path.read_text()), schema)


def test_schema_rejects_unknown_keys():
    schema = json.loads((SCHEMA_DIR / FILES["aircraft"]).read_text())
    data = yaml.safe_load(BUNDLED[0].read_text())
    data["geometry"]["Sref"] = 1.0
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(data, schema)


def test_bundled_aircraft_ship_in_the_installed_package(tmp_path):
    # run from an empty folder so the installed package (not the source tree) is imported
    import subprocess
    import sys

    code = ("import acdef.data as p, json, pathlib; d = pathlib.Path(p.__path__[0]);"
            "print(json.dumps(sorted(x.name for x in d.rglob('*.yaml'))))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    shipped = json.loads(r.stdout)
    assert {p.name for p in BUNDLED} <= set(shipped) and "f16-engine.yaml" in shipped
