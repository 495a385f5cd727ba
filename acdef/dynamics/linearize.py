"""Linearization (section III, eqs. 18-20): central differences about an operating point.

Perturbations are 1 % of the trim value, or 0.01 where that value is 0, applied as
+-delta/2 (eq. 20).  The output is the state (C = I, D = 0) as in the spec.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
import numpy.typing as npt

from acdef.compile import dynstates
from acdef.dynamics.plant import Plant
from acdef.dynamics.states import N_RIGID

FloatArray = npt.NDArray[np.float64]
#: one eigenvalue's description (see :meth:`LinearModel.modes`)
Mode = dict[str, Any]


class System(Protocol):
    """What linearize needs: named states and controls and a (batch) derivative f(x, u)."""

    @property
    def state_names(self) -> list[str]: ...
    @property
    def control_names(self) -> list[str]: ...
    def deriv(self, x: FloatArray, u: FloatArray) -> FloatArray: ...


class OperatingPoint(Protocol):
    """A state and control vector, e.g. a :class:`~acdef.dynamics.trim.TrimResult`."""

    @property
    def x(self) -> FloatArray: ...
    @property
    def u(self) -> FloatArray: ...

LON_STATES = ("vt", "alpha", "theta", "q", "h")
LAT_STATES = ("beta", "phi", "psi", "p", "r")


@dataclass
class LinearModel:
    """x-dot = A x + B u, y = C x + D u, with named rows and columns."""

    A: FloatArray
    B: FloatArray
    C: FloatArray
    D: FloatArray
    states: list[str]
    controls: list[str]
    outputs: list[str]

    def part(self, states: list[str], controls: list[str]) -> LinearModel:
        i = [self.states.index(s) for s in states]
        j = [self.controls.index(c) for c in controls]
        k = [self.outputs.index(s) for s in states]
        return LinearModel(self.A[np.ix_(i, i)], self.B[np.ix_(i, j)], self.C[np.ix_(k, i)],
                           self.D[np.ix_(k, j)], list(states), list(controls), list(states))

    def modes(self) -> list[Mode]:
        """Eigenvalues (one of each conjugate pair) sorted by magnitude: ``real``, ``imag`` [1/s],
        ``kind`` (``oscillatory``: ``wn`` [rad/s], ``zeta``, ``period`` [s]; ``real``:
        ``time_constant`` [s], None for a zero eigenvalue, negative for an unstable one)."""
        out: list[Mode] = []
        for lam in sorted(np.linalg.eigvals(self.A), key=lambda z: (abs(z), z.imag)):
            if lam.imag < -1e-12:
                continue
            d: Mode = {"real": float(lam.real), "imag": float(lam.imag)}
            if abs(lam.imag) > 1e-12:
                wn = abs(lam)
                d.update(kind="oscillatory", wn=float(wn), zeta=float(-lam.real / wn),
                         period=float(2 * np.pi / lam.imag))
            else:
                d.update(kind="real", time_constant=(float(-1.0 / lam.real) if lam.real != 0 else None))
            out.append(d)
        return out


#: values smaller than the trim tolerance count as zero (a trimmed r of 1e-25 is 0)
ZERO = 1e-8


def perturbations(v: FloatArray) -> FloatArray:
    """1 % of each value, 0.01 where it is zero (spec, 'Detailed Linearization Example')."""
    d: FloatArray = 0.01 * np.abs(v)
    d[np.abs(v) < ZERO] = 0.01
    return d


def linearize(plant: System, x0: OperatingPoint | npt.ArrayLike, u0: npt.ArrayLike | None = None) -> LinearModel:
    """Full A, B, C, D at (x0, u0); both perturbations of each column are one batch call.

    ``x0`` may be an operating point with ``.x`` and ``.u`` (a :class:`~acdef.dynamics.trim.TrimResult`),
    in which case ``u0`` is omitted: ``linearize(plant, trim(plant))``.
    """
    if u0 is None:
        xs, us = getattr(x0, "x", None), getattr(x0, "u", None)
        if xs is None or us is None:
            raise TypeError("linearize(plant, x0, u0) or linearize(plant, operating_point)")
    else:
        xs, us = x0, u0
    xa = np.asarray(xs, dtype=float)
    ua = np.asarray(us, dtype=float)
    n, m = len(xa), len(ua)
    dx, du = perturbations(xa), perturbations(ua)
    X = np.repeat(xa[None], 2 * (n + m), axis=0)
    U = np.repeat(ua[None], 2 * (n + m), axis=0)
    for j in range(n):
        X[2 * j, j] += dx[j] / 2
        X[2 * j + 1, j] -= dx[j] / 2
    for j in range(m):
        U[2 * (n + j), j] += du[j] / 2
        U[2 * (n + j) + 1, j] -= du[j] / 2
    F = plant.deriv(X, U)
    A = ((F[0:2 * n:2] - F[1:2 * n:2]) / dx[:, None]).T
    B = ((F[2 * n::2] - F[2 * n + 1::2]) / du[:, None]).T
    return LinearModel(A, B, np.eye(n), np.zeros((n, m)), list(plant.state_names), list(plant.control_names),
                       list(plant.state_names))


def partitions(plant: Plant, lm: LinearModel) -> dict[str, LinearModel]:
    """Longitudinal (vt alpha theta q h + engine power, declared states, lon actuators) and
    lateral-directional (beta phi psi p r + lat actuators)."""
    ctl = {c.name: c.partition for c in plant.built.controls}
    # an actuator's states (format 1.1) go with their control; every other extra state is longitudinal
    act = {n: c.partition for c in plant.built.controls for n in dynstates.actuator_names(c)}
    extra = plant.state_names[N_RIGID:]
    lon = lm.part(list(LON_STATES) + [s for s in extra if act.get(s, "lon") == "lon"],
                  [c for c in lm.controls if ctl[c] == "lon"])
    lat = lm.part(list(LAT_STATES) + [s for s in extra if act.get(s) == "lat"],
                  [c for c in lm.controls if ctl[c] == "lat"])
    return {"lon": lon, "lat": lat}
