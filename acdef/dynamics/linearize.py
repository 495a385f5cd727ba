"""Linearization (section III, eqs. 18-20): central differences about an operating point.

Perturbations are 1 % of the trim value, or 0.01 where that value is 0, applied as
+-delta/2 (eq. 20).  The output is the state (C = I, D = 0) as in the spec.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from acdef.dynamics.plant import Plant

LON_STATES = ("vt", "alpha", "theta", "q", "h")
LAT_STATES = ("beta", "phi", "psi", "p", "r")


@dataclass
class LinearModel:
    """x-dot = A x + B u, y = C x + D u, with named rows and columns."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    states: list[str]
    controls: list[str]
    outputs: list[str]

    def part(self, states: list[str], controls: list[str]) -> LinearModel:
        i = [self.states.index(s) for s in states]
        j = [self.controls.index(c) for c in controls]
        k = [self.outputs.index(s) for s in states]
        return LinearModel(self.A[np.ix_(i, i)], self.B[np.ix_(i, j)], self.C[np.ix_(k, i)],
                           self.D[np.ix_(k, j)], list(states), list(controls), list(states))

    def modes(self) -> list[dict]:
        """Eigenvalues with natural frequency [rad/s], damping ratio, or time constant [s]."""
        out = []
        for lam in sorted(np.linalg.eigvals(self.A), key=lambda z: (abs(z), z.imag)):
            if lam.imag < -1e-12:
                continue
            d = {"real": float(lam.real), "imag": float(lam.imag)}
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


def perturbations(v: np.ndarray) -> np.ndarray:
    """1 % of each value, 0.01 where it is zero (spec, 'Detailed Linearization Example')."""
    d = 0.01 * np.abs(v)
    d[np.abs(v) < ZERO] = 0.01
    return d


def linearize(plant: Plant, x0, u0: np.ndarray | None = None) -> LinearModel:
    """Full A, B, C, D at (x0, u0); both perturbations of each column are one batch call.

    ``x0`` may be an operating point with ``.x`` and ``.u`` (a :class:`~acdef.dynamics.trim.TrimResult`),
    in which case ``u0`` is omitted: ``linearize(plant, trim(plant))``.
    """
    if u0 is None:
        if not (hasattr(x0, "x") and hasattr(x0, "u")):
            raise TypeError("linearize(plant, x0, u0) or linearize(plant, operating_point)")
        x0, u0 = x0.x, x0.u
    x0 = np.asarray(x0, dtype=float)
    u0 = np.asarray(u0, dtype=float)
    n, m = len(x0), len(u0)
    dx, du = perturbations(x0), perturbations(u0)
    X = np.repeat(x0[None], 2 * (n + m), axis=0)
    U = np.repeat(u0[None], 2 * (n + m), axis=0)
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
    """Longitudinal (vt alpha theta q h + engine power) and lateral-directional (beta phi psi p r)."""
    ctl = {c.name: c.partition for c in plant.built.controls}
    extra = plant.state_names[12:]
    lon = lm.part(list(LON_STATES) + extra, [c for c in lm.controls if ctl[c] == "lon"])
    lat = lm.part(list(LAT_STATES), [c for c in lm.controls if ctl[c] == "lat"])
    return {"lon": lon, "lat": lat}
