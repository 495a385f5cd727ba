"""Finding aircraft files: the bundled ones by name, anything else by path."""

from __future__ import annotations

from pathlib import Path

from acdef.data import DATA_DIR
from acdef.errors import Issue, ModelError


def model_roots(path: Path) -> tuple[Path, ...]:
    """The folders that the files a model names may lie in: the folder of the model file ``path``
    (not resolved: a symlinked model reads beside the link) and the bundled data."""
    return (Path(path).absolute().parent, DATA_DIR)


def bundled_dir() -> Path:
    """Folder of the bundled aircraft (inside the installed package, or the source tree)."""
    from acdef.data import AIRCRAFT_DIR

    return AIRCRAFT_DIR


def bundled_names() -> list[str]:
    """Names of the bundled aircraft (file stems), sorted."""
    return sorted(p.stem for p in bundled_dir().glob("*.yaml"))


def resolve_path(aircraft: str) -> Path:
    """An existing file, else a bundled aircraft of that name; a missing ``*.yaml`` path is returned as is
    (reading it gives the located error), anything else raises :class:`ModelError`."""
    p = Path(aircraft)
    if p.is_file():
        return p
    cand = bundled_dir() / f"{aircraft}.yaml"
    if "/" not in aircraft and cand.is_file():
        return cand
    if p.suffix in (".yaml", ".yml") or p.exists():
        return p  # reading it gives the located error
    raise ModelError([Issue(f"no bundled aircraft '{aircraft}' and no such file (bundled: "
                            f"{', '.join(bundled_names())})", aircraft, 0, 0, (), "not_found")])
