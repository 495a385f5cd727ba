"""CSV output: a header row of column names, then one row per sample, every value as ``repr(float)``
(so the file reads back to the same bits), written atomically."""

from __future__ import annotations

import csv
import io
from pathlib import Path
from typing import Protocol

import numpy as np
import numpy.typing as npt

from acdef.io.atomic import atomic_write


class Tabular(Protocol):
    """Anything with named columns, e.g. a simulation trajectory."""

    def columns(self) -> tuple[list[str], npt.NDArray[np.float64]]: ...


def csv_bytes(names: list[str], data: npt.ArrayLike) -> bytes:
    """``names`` as the header, then each row of the 2-D ``data``."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(names)
    for row in np.asarray(data, dtype=float):
        w.writerow([repr(float(v)) for v in row])
    return buf.getvalue().encode()


def write_csv(table: Tabular, path: str | Path) -> None:
    """Write ``table.columns()`` to ``path``; no partial file is left if writing fails."""
    names, data = table.columns()
    atomic_write(path, csv_bytes(names, data))
