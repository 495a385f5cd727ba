"""Fixed-step integration (section III): methods as data, one generic stepper.

Runge-Kutta methods are Butcher tableaux; Adams-Bashforth 3 is a multistep method
started with RK2, as the spec says.  Controls come from ``u_of_t(t)`` (stage times
matter: RK2 uses u(t + dt/2), eq. 24).  Works on one state (n,) or a batch (N, n).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Tableau:
    """Explicit Runge-Kutta method: x+ = x + dt sum b_i k_i, k_i = f(x + dt sum a_ij k_j, u(t + c_i dt))."""

    name: str
    a: tuple[tuple[float, ...], ...]
    b: tuple[float, ...]
    c: tuple[float, ...]
    order: int


EULER = Tableau("euler", ((),), (1.0,), (0.0,), 1)
RK2 = Tableau("rk2", ((), (0.5,)), (0.0, 1.0), (0.0, 0.5), 2)  # eq. (24), midpoint
RK4 = Tableau("rk4", ((), (0.5,), (0.0, 0.5), (0.0, 0.0, 1.0)), (1 / 6, 1 / 3, 1 / 3, 1 / 6), (0.0, 0.5, 0.5, 1.0), 4)


@dataclass(frozen=True)
class AdamsBashforth:
    """x+ = x + dt sum beta_j f_{k-j}; the first steps use ``starter``."""

    name: str
    beta: tuple[float, ...]
    starter: Tableau
    order: int


AB3 = AdamsBashforth("ab3", (23 / 12, -16 / 12, 5 / 12), RK2, 3)  # eq. (26)

METHODS: dict[str, Tableau | AdamsBashforth] = {m.name: m for m in (EULER, RK2, RK4, AB3)}

Deriv = Callable[[np.ndarray, np.ndarray], np.ndarray]


def rk_step(f: Deriv, tab: Tableau, x: np.ndarray, t: float, dt: float, u_of_t) -> tuple[np.ndarray, np.ndarray]:
    """One explicit RK step; returns (x_next, k1) (k1 = f at the start, reused by AB3)."""
    ks: list[np.ndarray] = []
    for i, ci in enumerate(tab.c):
        xi = x
        for aij, kj in zip(tab.a[i], ks):
            if aij:
                xi = xi + dt * aij * kj
        ks.append(f(xi, u_of_t(t + ci * dt)))
    x_next = x
    for bi, ki in zip(tab.b, ks):
        if bi:
            x_next = x_next + dt * bi * ki
    return x_next, ks[0]


def integrate(f: Deriv, x0: np.ndarray, t: np.ndarray, u_of_t, method: str = "rk2") -> np.ndarray:
    """States at every time in ``t`` (uniform step), shape (len(t),) + x0.shape."""
    try:
        meth = METHODS[method]
    except KeyError:
        raise ValueError(f"unknown method '{method}' (choose {', '.join(METHODS)})") from None
    t = np.asarray(t, dtype=float)
    out = np.empty((len(t),) + np.shape(x0))
    out[0] = x0
    x = np.asarray(x0, dtype=float)
    hist: list[np.ndarray] = []
    for k in range(len(t) - 1):
        dt = t[k + 1] - t[k]
        if isinstance(meth, Tableau):
            x, _ = rk_step(f, meth, x, t[k], dt, u_of_t)
        else:
            s = len(meth.beta)
            if len(hist) < s - 1:
                x_next, k1 = rk_step(f, meth.starter, x, t[k], dt, u_of_t)
                hist.insert(0, k1)
                x = x_next
            else:
                hist.insert(0, f(x, u_of_t(t[k])))
                del hist[s:]
                x = x + dt * sum(bj * fj for bj, fj in zip(meth.beta, hist))
        out[k + 1] = x
    return out
