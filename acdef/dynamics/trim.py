"""Trim (section III): Newton-Raphson on the eight trim equations.

Equations: vt-dot, alpha-dot, beta-dot, p-dot, q-dot, r-dot = 0 (17), the rate-of-climb
constraint and the coordinated-turn constraint.  When p, q, r are free they are also tied
to the turn rate by the steady-turn kinematics (p = -psidot sin(theta), q = psidot
cos(theta) sin(phi), r = psidot cos(theta) cos(phi)), which makes the default problem
square.  Gradients are central differences; convergence needs every |equation| and
every |step| below ``tol`` (1e-8, as the spec).  Engine power is held at P_a = P_c.

Note: the extracted spec text of the coordinated-turn constraint lost its leading
``sin(phi) -``; the form used here, 0 = sin(phi) - G cos(beta) (sin(alpha) tan(theta) +
cos(alpha) cos(phi)), G = psidot vt / g, follows from (1) with v-dot = 0 and the turn
kinematics above (Stevens & Lewis).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from acdef.backends.interp import Interpreter
from acdef.compile.eom import G0
from acdef.dynamics.plant import Plant

DEFAULT_FREE = ("alpha", "beta", "phi", "theta", "p", "q", "r")
EQUATIONS = ("vt_dot", "alpha_dot", "beta_dot", "p_dot", "q_dot", "r_dot", "rate_of_climb", "coordinated_turn")


@dataclass
class TrimResult:
    """A trimmed operating point: ``x``, ``u`` (state order / control order), and how it went."""

    x: np.ndarray
    u: np.ndarray
    converged: bool
    iterations: int
    residuals: dict[str, float]
    free: list[str]
    gamma: float  # rad
    turn_rate: float  # rad/s
    message: str = ""
    at_limit: list[str] = field(default_factory=list)


class TrimError(ValueError):
    """A trim request that cannot be posed (bad condition, conflicting free/fixed names)."""


def trim(plant: Plant, vt: float | None = None, h: float | None = None, gamma_deg: float | None = None,
         turn_rate_deg: float | None = None, free: list[str] | None = None, fix: dict[str, float] | None = None,
         tol: float = 1e-8, max_iter: int = 200) -> TrimResult:
    """Trim ``plant`` at vt [ft/s], h [ft], flight-path angle [deg], turn rate [deg/s].

    ``free`` lists states/controls (and optionally ``gamma``) the solver may change
    (default: alpha beta phi theta p q r and every control); ``fix`` sets values
    (state units; controls in their units) for everything else.  Unknown names raise
    :class:`KeyError`.
    """
    spec = plant.built.aircraft.trim
    vt = spec.vt if vt is None else vt
    h = spec.h if h is None else h
    gamma = math.radians(spec.gamma if gamma_deg is None else gamma_deg)
    psidot = math.radians(spec.turn_rate if turn_rate_deg is None else turn_rate_deg)
    for name, v in (("vt", vt), ("h", h), ("gamma", gamma_deg), ("turn_rate", turn_rate_deg)):
        if v is not None and not math.isfinite(v):
            raise TrimError(f"{name} must be finite, got {v}")
    if gamma_deg is not None and abs(gamma_deg) >= 90:
        raise TrimError(f"gamma must be strictly between -90 and 90 deg, got {gamma_deg:g}")
    fix_given = dict(fix or {})
    fix = {**spec.fix, **fix_given}
    if free is None:
        free = list(spec.free) if spec.free is not None else list(DEFAULT_FREE) + plant.control_names
        # a name fixed on request leaves the default free set
        fixed = {plant.control_names[plant.index(n)[1]] if plant.index(n)[0] == "u" else n
                 for n in fix_given if n != "gamma"}
        free = [n for n in free if n not in fixed and n not in fix_given]
    else:
        both = sorted(set(free) & set(fix_given))
        if both:
            raise TrimError(f"{', '.join(both)}: both free and fixed")
    for n, v in fix.items():
        if n == "gamma":
            continue
        kind, i = plant.index(n)
        if kind == "u" and not (plant.u_min[i] <= v <= plant.u_max[i]):
            raise TrimError(f"fixed {plant.control_names[i]} = {v:g} is outside its limits"
                            f" [{plant.u_min[i]:g}, {plant.u_max[i]:g}]")
        if not math.isfinite(v):
            raise TrimError(f"fixed {n} must be finite, got {v}")
    x0, u0 = plant.default_x(), plant.default_u()
    x0[0], x0[11] = vt, h
    for n, v in fix.items():
        if n == "gamma":
            gamma = math.radians(v)
            continue
        kind, i = plant.index(n)
        (x0 if kind == "x" else u0)[i] = v
    held = list(plant.built.trim_exprs)
    names = []
    for n in free:
        if n == "gamma":
            names.append(("g", 0, n))
            continue
        kind, i = plant.index(n)
        if kind == "x" and plant.state_names[i] in held:
            raise KeyError(f"{n} is held at its trim value (P_a = P_c) and cannot be free")
        names.append((kind, i, plant.state_names[i] if kind == "x" else plant.control_names[i]))
    free_names = [n for _, _, n in names]
    held_idx = [plant.state_names.index(n) for n in held]
    interp = Interpreter(plant.program, [f"trim.{n}" for n in held]) if held else None
    lo = np.array([plant.u_min[i] if k == "u" else -np.inf for k, i, _ in names])
    hi = np.array([plant.u_max[i] if k == "u" else np.inf for k, i, _ in names])
    pqr_free = [n for n in ("p", "q", "r") if n in free_names]

    def assemble(z: np.ndarray):
        x, u, g = x0.copy(), u0.copy(), gamma
        for (k, i, _), v in zip(names, z):
            if k == "x":
                x[i] = v
            elif k == "u":
                u[i] = v
            else:
                g = v
        if interp is not None:
            vals = interp.run([float(v) for v in np.concatenate([x, u])])
            for j, v in zip(held_idx, vals):
                x[j] = v
        return x, u, g

    def residual(z: np.ndarray) -> np.ndarray:
        try:
            return _residual(z)
        except (ZeroDivisionError, ValueError, OverflowError):
            return np.full(8 + len(pqr_free), np.nan)

    def _residual(z: np.ndarray) -> np.ndarray:
        x, u, g = assemble(z)
        xd = plant.deriv(x, u)
        vt_, al, be, ph, th = x[0], x[1], x[2], x[3], x[4]
        a = math.cos(al) * math.cos(be)
        b = math.sin(ph) * math.sin(be) + math.cos(ph) * math.sin(al) * math.cos(be)
        sg = math.sin(g)
        roc = math.tan(th) - (a * b + sg * math.sqrt(max(a * a - sg * sg + b * b, 0.0))) / (a * a - sg * sg)
        G = psidot * vt_ / G0
        turn = math.sin(ph) - G * math.cos(be) * (math.sin(al) * math.tan(th) + math.cos(al) * math.cos(ph))
        eqs = [xd[0], xd[1], xd[2], xd[6], xd[7], xd[8], roc, turn]
        kin = {"p": x[6] + psidot * math.sin(th), "q": x[7] - psidot * math.cos(th) * math.sin(ph),
               "r": x[8] - psidot * math.cos(th) * math.cos(ph)}
        eqs += [kin[n] for n in pqr_free]
        return np.array(eqs)

    eq_names = list(EQUATIONS) + [f"{n}_kinematics" for n in pqr_free]
    z = np.array([(x0[i] if k == "x" else (u0[i] if k == "u" else gamma)) for k, i, _ in names], dtype=float)
    z = np.clip(z, lo, hi)
    F = residual(z)
    it = 0
    converged = False
    step = np.full_like(z, np.inf)
    while it < max_iter and np.all(np.isfinite(F)):
        it += 1
        J = np.empty((len(F), len(z)))
        for j in range(len(z)):
            d = 1e-6 * max(1.0, abs(z[j]))
            zp, zm = z.copy(), z.copy()
            zp[j] += d
            zm[j] -= d
            J[:, j] = (residual(zp) - residual(zm)) / (2 * d)
        if not np.all(np.isfinite(J)):
            break
        step = -np.linalg.lstsq(J, F, rcond=None)[0]
        # backtracking keeps Newton from wandering off when far from the solution
        lam, n0 = 1.0, np.linalg.norm(F)
        while True:
            zn = np.clip(z + lam * step, lo, hi)
            Fn = residual(zn)
            if np.all(np.isfinite(Fn)) and (np.linalg.norm(Fn) <= n0 or lam < 1e-3):
                break
            lam *= 0.5
        step = zn - z
        z, F = zn, Fn
        if np.max(np.abs(F)) < tol and np.max(np.abs(step)) < tol:
            converged = True
            break
    x, u, g = assemble(z)
    at_limit = [n for (k, i, n), v, l_, h_ in zip(names, z, lo, hi) if k == "u" and (v <= l_ or v >= h_)]
    res = {n: float(v) for n, v in zip(eq_names, F)}
    if converged:
        msg = "CONVERGENCE CRITERIA SATISFIED"
    else:
        msg = (f"trim did not converge in {it} iterations: max |equation| = {np.max(np.abs(F)):.3e},"
               f" last max |step| = {np.max(np.abs(step)):.3e}")
        if not np.all(np.isfinite(F)) or it < max_iter:
            msg = f"trim failed after {it} iterations: the equations became non-finite (nan/inf) at this condition"
        if at_limit:
            msg += f"; at a control limit: {', '.join(at_limit)}"
    return TrimResult(x, u, converged, it, res, free_names, g, psidot, msg, at_limit)
