"""Control input time histories: the spec's square-wave builder (mksqw), step, pulse, CSV."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from acdef.errors import UsageError

#: longest time history accepted (samples); 10^7 is 69 h at the spec's 0.025 s
MAX_SAMPLES = 10_000_000


def time_grid(dt: float, duration: float) -> np.ndarray:
    """0, dt, ..., duration (401 points for dt = 0.025, duration = 10, as the spec)."""
    if not (np.isfinite(dt) and np.isfinite(duration)) or dt <= 0 or duration <= 0:
        raise UsageError(f"--dt and --duration must be positive finite numbers (got {dt:g} and {duration:g})")
    n = int(round(duration / dt))
    if n + 1 > MAX_SAMPLES:
        raise UsageError(f"--duration / --dt gives {n + 1} samples; at most {MAX_SAMPLES} are allowed")
    return np.arange(n + 1) * dt


def mksqw(amplitude: float, width: float, pattern: list[int], delay: float, dt: float, duration: float
          ) -> tuple[np.ndarray, np.ndarray]:
    """Square waves of alternating sign: pulse k lasts ``pattern[k] * width`` s, after ``delay`` s.

    ``[1, 1]`` is a doublet (+A for width, then -A for width); ``[3, 2, 1, 1]`` the 3-2-1-1.
    Returns (t, u).  Sample k is in a pulse when delay <= t_k < end of that pulse; times are
    compared in whole steps so 0.025-s grids do not suffer rounding.
    """
    t = time_grid(dt, duration)
    u = np.zeros_like(t)
    k = np.arange(len(t))
    start = int(round(delay / dt))
    sign = 1.0
    for mult in pattern:
        n = int(round(mult * width / dt))
        u[(k >= start) & (k < start + n)] = sign * amplitude
        start += n
        sign = -sign
    return t, u


def step(amplitude: float, delay: float, dt: float, duration: float) -> tuple[np.ndarray, np.ndarray]:
    t = time_grid(dt, duration)
    return t, np.where(np.arange(len(t)) >= int(round(delay / dt)), amplitude, 0.0)


def pulse(amplitude: float, width: float, delay: float, dt: float, duration: float):
    return mksqw(amplitude, width, [1], delay, dt, duration)


def read_csv(path: str | Path, controls: list[str], symbols: list[str]) -> tuple[np.ndarray, dict[str, np.ndarray],
                                                                                 dict[str, np.ndarray]]:
    """A time history: column ``time`` [s], then control names/symbols (absolute values) or
    ``delta_<control>`` (increments added to trim).  Returns (t, absolute, increments)."""
    path = Path(path)
    try:
        with path.open(newline="", encoding="utf-8-sig") as fh:
            lines = list(fh)
    except OSError as exc:
        raise UsageError(f"--input {path}: {exc.strerror}") from None
    except UnicodeDecodeError:
        raise UsageError(f"--input {path}: not a UTF-8 text file") from None
    rows = [(n, r) for n, r in enumerate(csv.reader(lines), start=1)
            if r and not lines[n - 1].lstrip().startswith("#")]
    if len(rows) < 3:
        raise UsageError(f"--input {path}: needs a header and at least two rows")
    (hline, head), body = rows[0], rows[1:]
    head = [h.strip() for h in head]
    if "time" not in head:
        raise UsageError(f"{path}:{hline}:1: missing column 'time' (header: {', '.join(head)})")
    names = {**{s: c for s, c in zip(symbols, controls)}, **{c: c for c in controls}}
    data = []
    for n, r in body:
        if len(r) != len(head):
            raise UsageError(f"{path}:{n}: {len(r)} values, the header has {len(head)}")
        try:
            vals = [float(v) for v in r]
        except ValueError:
            raise UsageError(f"{path}:{n}: every value must be a number") from None
        if not all(np.isfinite(vals)):
            raise UsageError(f"{path}:{n}: values must be finite (no nan/inf)")
        data.append(vals)
    data = np.array(data)
    t = data[:, head.index("time")]
    if np.any(np.diff(t) <= 0):
        raise UsageError(f"{path}: 'time' must be strictly increasing")
    absolute, delta = {}, {}
    for j, h in enumerate(head):
        if h == "time":
            continue
        if h in names:
            target = absolute
        elif h.startswith("delta_") and h[6:] in names:
            target, h = delta, h[6:]
        else:
            raise UsageError(f"{path}:{hline}: unknown column '{head[j]}' (controls: {', '.join(controls)})")
        if names[h] in target:
            raise UsageError(f"{path}:{hline}: two columns give {names[h]} ('{head[j]}')")
        target[names[h]] = data[:, j]
    return t, absolute, delta
