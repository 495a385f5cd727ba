"""Data shipped inside the package: the bundled aircraft and the published JSON Schemas.

The source tree and an installed wheel have the same layout, so these paths hold in both.
"""

from __future__ import annotations

from pathlib import Path

DATA_DIR = Path(__file__).resolve().parent
AIRCRAFT_DIR = DATA_DIR / "aircraft"  # bundled aircraft YAML, with engines/, tables/ and daveml/ beside them
SCHEMA_DIR = DATA_DIR / "schema"  # aircraft-v1.schema.json, engine-v1.schema.json
