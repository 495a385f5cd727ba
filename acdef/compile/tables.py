"""Gridded tables from the format (inline data or long-format CSV) to :class:`~acdef.ir.TableData`.

Checks shape against breakpoints, strictly increasing breakpoints, finite values, complete
grids; CSV problems are located in the CSV file itself.
"""

from __future__ import annotations

import csv
import re
from pathlib import Path
from typing import Any

import numpy as np

from acdef.errors import Issue
from acdef.format.model import BreakpointSet, Table
from acdef.format.yamlio import Located
from acdef.ir import TableData

Array = np.ndarray[Any, np.dtype[np.float64]]


def load_table(name: str, t: Table, bpsets: dict[str, BreakpointSet], base: Path, doc: Located,
               loc: tuple[str | int, ...], issues: list[Issue]) -> TableData | None:
    """Table ``t`` (named ``name`` in the Program) with its breakpoints and values, scaled; ``None``
    after reporting to ``issues`` (located at ``loc`` in ``doc``, or in the CSV file) if it is invalid."""
    bps: list[Array | None] = []
    for k, ax in enumerate(t.axes):
        given = ax.breakpoints
        if isinstance(given, str):
            if given not in bpsets:
                issues.append(doc.issue(f"unknown breakpoints set '{given}'", loc + ("axes", k, "breakpoints"),
                                        "unknown_name"))
                return None
            bps.append(np.asarray(bpsets[given].values, dtype=float))
        elif given is None:
            bps.append(None)
        else:
            bps.append(np.asarray(given, dtype=float))
    full: list[Array]
    if t.data is not None:
        full = [b for b in bps if b is not None]
        if len(full) != len(bps):
            issues.append(doc.issue("inline data needs breakpoints on every axis", loc + ("axes",), "breakpoints"))
            return None
        try:
            values = np.asarray(t.data, dtype=float)
        except (ValueError, TypeError):
            issues.append(doc.issue("table data must be a rectangular nested list of numbers", loc + ("data",),
                                    "table_shape"))
            return None
        want = tuple(len(b) for b in full)
        if values.shape != want:
            issues.append(doc.issue(f"table data has shape {values.shape} but the breakpoints give {want}"
                                    " (first axis outermost)", loc + ("data",), "table_shape"))
            return None
    else:
        assert t.file is not None  # the schema requires data or file
        csv_path = (base / t.file).resolve()
        if not csv_path.is_file():
            issues.append(doc.issue(f"table file not found: {t.file} (looked in {base})", loc + ("file",),
                                    "missing_file"))
            return None
        values_or_err = read_csv_table(csv_path, t, bps)
        if isinstance(values_or_err, str):
            m = re.match(r"line (\d+): (.*)", values_or_err)
            if m:  # point into the CSV file itself
                issues.append(Issue(f"{m.group(2)} (table {name})", str(csv_path), int(m.group(1)), 1,
                                    loc + ("file",), "table_csv"))
            else:
                issues.append(doc.issue(f"{t.file}: {values_or_err}", loc + ("file",), "table_csv"))
            return None
        full, values = values_or_err
    ok = True
    for k, b in enumerate(full):
        if isinstance(t.axes[k].breakpoints, str):
            if not np.all(np.diff(b) > 0):
                ok = False  # reported once, at the breakpoints set
            continue
        if len(b) < 2:
            issues.append(doc.issue("an axis needs at least 2 breakpoints", loc + ("axes", k), "breakpoints"))
            ok = False
        elif not np.all(np.diff(b) > 0):
            j = int(np.argmin(np.diff(b) > 0))
            issues.append(doc.issue(f"breakpoints must be strictly increasing (axis {k + 1}: {b[j]:g} then"
                                    f" {b[j + 1]:g})", loc + ("axes", k, "breakpoints"), "breakpoints"))
            ok = False
    if not np.all(np.isfinite(values)):
        issues.append(doc.issue("table data contains NaN or infinity", loc, "table_values"))
        ok = False
    if not ok:
        return None
    return TableData(name, [np.ascontiguousarray(b) for b in full], np.ascontiguousarray(values * t.scale),
                     [a.extrapolate for a in t.axes], t.source, t.description)


def read_csv_table(path: Path, t: Table, bps: list[Array | None]) -> tuple[list[Array], Array] | str:
    """Long-format CSV -> (breakpoints, values), or an error message naming the CSV line.

    ``bps`` gives the declared breakpoints per axis (``None``: taken from the file)."""
    try:
        with path.open(newline="", encoding="utf-8-sig") as fh:
            lines = list(fh)
    except UnicodeDecodeError:
        return "not a UTF-8 text file"
    rows = [(n, r) for n, r in enumerate(csv.reader(lines), start=1)
            if r and not lines[n - 1].lstrip().startswith("#")]
    if not rows:
        return "empty CSV file"
    header = [h.strip() for h in rows[0][1]]
    col = t.column or "value"
    need = [a.name for a in t.axes] + [col] + list(t.select)
    missing = [c for c in need if c not in header]
    if missing:
        return f"line {rows[0][0]}: missing column(s) {', '.join(missing)}; header is {', '.join(header)}"
    pos = {h: i for i, h in enumerate(header)}
    pts: dict[tuple[float, ...], float] = {}
    for n, r in rows[1:]:
        if len(r) != len(header):
            return f"line {n}: {len(r)} values, the header has {len(header)}"
        if any(r[pos[c]].strip() != v for c, v in t.select.items()):
            continue
        try:
            key = tuple(float(r[pos[a.name]]) for a in t.axes)
            val = float(r[pos[col]])
        except ValueError:
            return f"line {n}: not a number"
        if not (np.all(np.isfinite(key)) and np.isfinite(val)):
            return f"line {n}: values must be finite (no nan/inf)"
        if key in pts:
            return f"line {n}: grid point {key} appears twice"
        pts[key] = val
    if not pts:
        return "no data rows (check 'select')"
    out_bps: list[Array] = []
    for k, b in enumerate(bps):
        vals = np.array(sorted({p[k] for p in pts}))
        if b is not None and (len(vals) != len(b) or not np.allclose(vals, np.sort(b))):
            return f"axis '{t.axes[k].name}' values in the file do not match the declared breakpoints"
        out_bps.append(np.asarray(vals if b is None else b, dtype=float))
    shape = tuple(len(b) for b in out_bps)
    values = np.full(shape, np.nan)
    for key, val in pts.items():
        idx = tuple(int(np.searchsorted(out_bps[k], key[k])) for k in range(len(key)))
        values[idx] = val
    if np.isnan(values).any():
        return f"grid is incomplete: {int(np.isnan(values).sum())} of {values.size} points missing"
    return out_bps, values
