"""Batch simulation from an operating point: control history in, state and output history out."""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from acdef.backends.protocol import Backend
from acdef.dynamics.integrate import Deriv, control_function, integrate
from acdef.dynamics.plant import Plant
from acdef.io.atomic import atomic_write

DERIVED_COLUMNS = ("mach", "qbar", "nz", "ax", "ay", "az", "gamma", "alpha_deg", "beta_deg", "thrust")


@dataclass
class Trajectory:
    t: np.ndarray  # (K,)
    x: np.ndarray  # (K, n)
    u: np.ndarray  # (K, m), saturated as applied
    outputs: dict[str, np.ndarray]
    state_names: list[str]
    control_names: list[str]

    def columns(self) -> tuple[list[str], np.ndarray]:
        names = ["time"] + self.state_names + self.control_names + list(self.outputs)
        data = np.column_stack([self.t, self.x, self.u] + [self.outputs[k] for k in self.outputs])
        return names, data


def simulate(plant: Plant, x0: np.ndarray, t: np.ndarray, U: np.ndarray, method: str = "rk2",
             deriv: Backend | Deriv | None = None) -> Trajectory:
    """Integrate from ``x0`` with controls ``U`` (one row per time in ``t``), saturated to limits.

    ``deriv`` replaces the interpreter: a function f(x, u), or a :class:`~acdef.backends.protocol.Backend`
    whose ``integrate(x0, t, U, method)`` runs the whole trajectory.
    """
    U = plant.saturate(np.asarray(U, dtype=float))
    if isinstance(deriv, Backend):  # a back end steps the whole trajectory itself
        X = deriv.integrate(np.asarray(x0, dtype=float), t, U, method)
    else:
        X = integrate(deriv or plant.deriv, np.asarray(x0, dtype=float), t, control_function(t, U), method)
    vals = plant.evaluate(X, U)
    outs = {k: np.broadcast_to(np.asarray(vals[k], dtype=float), t.shape).copy() for k in DERIVED_COLUMNS}
    return Trajectory(t, X, U, outs, plant.state_names, plant.control_names)


def write_csv(traj: Trajectory, path: str | Path) -> None:
    names, data = traj.columns()
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(names)
    for row in data:
        w.writerow([repr(float(v)) for v in row])
    atomic_write(path, buf.getvalue().encode())


def plot_formats() -> set[str]:
    """File suffixes matplotlib can write (png, pdf, svg, ...)."""
    from matplotlib.backend_bases import FigureCanvasBase

    return set(FigureCanvasBase.get_supported_filetypes())


def write_plot(traj: Trajectory, path: str | Path, title: str = "") -> None:
    """The usual response panels, written atomically to ``path`` (format from its suffix)."""
    atomic_write(path, plot_bytes(traj, Path(path).suffix.lstrip(".").lower() or "png", title))


def plot_bytes(traj: Trajectory, fmt: str = "png", title: str = "") -> bytes:
    """The usual response panels: airspeed, flow angles, attitudes, rates, altitude, controls, nz."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t, X = traj.t, traj.x
    s = {n: X[:, i] for i, n in enumerate(traj.state_names)}
    deg = np.degrees
    fig, ax = plt.subplots(4, 2, figsize=(11, 10), sharex=True)
    panels = [
        ("airspeed [ft/s]", [("vt", s["vt"])]),
        ("flow angles [deg]", [("alpha", deg(s["alpha"])), ("beta", deg(s["beta"]))]),
        ("Euler angles [deg]", [("phi", deg(s["phi"])), ("theta", deg(s["theta"])), ("psi", deg(s["psi"]))]),
        ("body rates [deg/s]", [("p", deg(s["p"])), ("q", deg(s["q"])), ("r", deg(s["r"]))]),
        ("altitude [ft]", [("h", s["h"])]),
        ("normal load factor nz [g]", [("nz", traj.outputs["nz"])]),
        ("surfaces [deg]", [(n, traj.u[:, j]) for j, n in enumerate(traj.control_names) if n != "throttle"]),
        ("throttle / power", [(n, traj.u[:, j]) for j, n in enumerate(traj.control_names) if n == "throttle"]
         + [(n, s[n] / 100) for n in traj.state_names[12:]]),
    ]
    for a, (label, lines) in zip(ax.flat, panels):
        if not lines:
            a.text(0.5, 0.5, "no engine", ha="center", va="center", transform=a.transAxes)
        for name, y in lines:
            a.plot(t, y, label=name)
        a.set_ylabel(label)
        a.grid(True, alpha=0.3)
        if len(lines) > 1:
            a.legend(loc="best", fontsize=8)
    for a in ax[-1]:
        a.set_xlabel("time [s]")
    fig.suptitle(title)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format=fmt, dpi=90)
    plt.close(fig)
    return buf.getvalue()
