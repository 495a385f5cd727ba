"""Format 1.1: engine placement.  Each engine's thrust acts at a point and along a direction,
so it makes forces along all three body axes and moments about the c.g.

Body axes: x forward, y right, z down (ft).  An engine at ``r = (x, y, z)`` ft from the c.g. with
thrust T (lb) along the unit vector ``d`` gives the force ``F = T d`` and the moment
``M = r x F`` (ft lb): L = y Fz - z Fy, M = z Fx - x Fz, N = x Fy - y Fx.  With cant c (up
positive) and toe t (toward +y positive), ``d = (cos c cos t, cos c sin t, -sin c)``.
So a thrust line a distance z below the c.g. pitches the nose up (M = T z) and the left engine
of a twin alone (y < 0) yaws the nose right (N = -y T).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

from acdef.compile.eom import format_1_1
from acdef.errors import Issue
from acdef.ir import Program

if TYPE_CHECKING:
    from acdef.format.model import Aircraft, EngineRef
    from acdef.format.yamlio import Located

#: the keywords of an engine include that need format 1.1
PLACEMENT_KEYS = ("position", "orientation")


@dataclass(frozen=True)
class ThrustLoads:
    """Total thrust force (lb, body axes) and moment about the c.g. (ft lb: roll, pitch, yaw), as IR nodes."""

    X: int
    Y: int
    Z: int
    L: int
    M: int
    N: int

    def outputs(self) -> dict[str, int]:
        """The named outputs ``thrust.X`` ... ``thrust.N``."""
        return {f"thrust.{k}": getattr(self, k) for k in ("X", "Y", "Z", "L", "M", "N")}


def check_placement(ac: Aircraft, doc: Located, issues: list[Issue]) -> None:
    """``position`` and ``orientation`` of an engine include need ``format_version: 1.1``."""
    if format_1_1(ac):
        return
    for k, e in enumerate(ac.engines):
        for key in PLACEMENT_KEYS:
            if getattr(e, key) is not None:
                issues.append(doc.issue(f"engine '{e.name}': '{key}' is a keyword of format 1.1: it needs"
                                        " format_version: 1.1", ("engines", k, key), "needs_1_1"))


def placed(ac: Aircraft) -> bool:
    """Whether any engine of a 1.1 file has a position or orientation (else thrust acts along +x
    through the c.g., as in version 1, and the equations of motion are the version-1 ones)."""
    return format_1_1(ac) and any(getattr(e, k) is not None for e in ac.engines for k in PLACEMENT_KEYS)


def direction(e: EngineRef) -> tuple[float, float, float]:
    """Unit thrust direction of an engine in body axes (x fwd, y right, z down)."""
    o = e.orientation
    if o is None:
        return (1.0, 0.0, 0.0)
    c, t = math.radians(o.cant), math.radians(o.toe)
    return (math.cos(c) * math.cos(t), math.cos(c) * math.sin(t), -math.sin(c))


def thrust_loads(p: Program, engines: list[tuple[EngineRef, int]]) -> ThrustLoads:
    """Sum of every engine's force and moment about the c.g.; ``engines`` pairs each include with
    its (scaled) thrust node, lb."""
    comp: dict[str, list[int]] = {k: [] for k in ("X", "Y", "Z", "L", "M", "N")}

    def term(coef: float, t: int, key: str) -> None:
        if coef != 0.0:
            comp[key].append(t if coef == 1.0 else p.op("mul", p.const(coef), t))

    for e, t in engines:
        dx, dy, dz = direction(e)
        pos = e.position
        x, y, z = (pos.x, pos.y, pos.z) if pos is not None else (0.0, 0.0, 0.0)
        for key, coef in (("X", dx), ("Y", dy), ("Z", dz),
                          ("L", y * dz - z * dy), ("M", z * dx - x * dz), ("N", x * dy - y * dx)):
            term(coef, t, key)
    return ThrustLoads(**{k: p.sum(*v) for k, v in comp.items()})
