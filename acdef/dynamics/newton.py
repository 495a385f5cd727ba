"""A bounded Newton-Raphson solver for ``F(z) = 0``: nothing in it knows about trim.

The Jacobian is taken by central differences, the Newton step by least squares (so a
non-square system gives its least-squares / minimum-norm step), and a backtracking line
search halves the step until the residual norm does not grow.  Every iterate is clipped
to ``[lower, upper]`` (only the Jacobian's differences reach ``rel_step * max(1, |z|)`` past
a bound, so ``F`` must be defined there).  Convergence needs ``max |F| < residual_tol`` and the last
``max |step| < step_tol`` (the step actually taken, after clipping).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
Residual = Callable[[FloatArray], FloatArray]
Status = Literal["converged", "max_iter", "non_finite"]


@dataclass(frozen=True)
class NewtonResult:
    """Where the solver stopped.

    ``status`` is ``converged``; ``max_iter`` (the iteration cap was reached with finite
    residuals); or ``non_finite`` (the residual or its Jacobian became nan/inf, so the
    solver stopped early).
    """

    z: FloatArray
    residual: FloatArray
    iterations: int
    step: FloatArray  # the last step taken (inf before the first)
    status: Status

    @property
    def converged(self) -> bool:
        return self.status == "converged"


def jacobian(f: Residual, z: FloatArray, f_len: int, rel_step: float = 1e-6) -> FloatArray:
    """dF/dz by central differences, column j perturbed by ``rel_step * max(1, |z_j|)``."""
    J = np.empty((f_len, len(z)))
    for j in range(len(z)):
        d = rel_step * max(1.0, abs(z[j]))
        zp, zm = z.copy(), z.copy()
        zp[j] += d
        zm[j] -= d
        with np.errstate(invalid="ignore", over="ignore"):  # non-finite residuals are the caller's to report
            J[:, j] = (f(zp) - f(zm)) / (2 * d)
    return J


def solve(f: Residual, z0: FloatArray, lower: FloatArray, upper: FloatArray, *, residual_tol: float = 1e-8,
          step_tol: float = 1e-8, max_iter: int = 200, rel_step: float = 1e-6, min_lambda: float = 1e-3
          ) -> NewtonResult:
    """Solve ``f(z) = 0`` from ``z0`` with ``lower <= z <= upper`` (use +-inf for no bound).

    ``f`` should return nan where it is undefined rather than raise.  The line search
    accepts a step once the residual norm does not grow, or, once the step fraction is below
    ``min_lambda``, any step with a finite residual.
    """
    z = np.clip(np.asarray(z0, dtype=float), lower, upper)
    F = f(z)
    it = 0
    converged = False
    step = np.full_like(z, np.inf)
    while it < max_iter and np.all(np.isfinite(F)):
        it += 1
        J = jacobian(f, z, len(F), rel_step)
        if not np.all(np.isfinite(J)):
            break
        step = -np.linalg.lstsq(J, F, rcond=None)[0]
        # backtracking keeps Newton from wandering off when far from the solution
        lam, n0 = 1.0, np.linalg.norm(F)
        while True:
            zn = np.clip(z + lam * step, lower, upper)
            Fn = f(zn)
            if np.all(np.isfinite(Fn)) and (np.linalg.norm(Fn) <= n0 or lam < min_lambda):
                break
            lam *= 0.5
        step = zn - z
        z, F = zn, Fn
        if np.max(np.abs(F)) < residual_tol and np.max(np.abs(step)) < step_tol:
            converged = True
            break
    status: Status
    if converged:
        status = "converged"
    elif not np.all(np.isfinite(F)) or it < max_iter:
        status = "non_finite"
    else:
        status = "max_iter"
    return NewtonResult(z, F, it, step, status)
