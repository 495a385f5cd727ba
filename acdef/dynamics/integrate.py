"""Fixed-step integration (section III): the methods and the generic stepper.

They live in :mod:`acdef.backends.methods` (so that back ends never import dynamics); this
module is their public home for the simulator and for users.
"""

from __future__ import annotations

from acdef.backends.methods import (
    AB3,
    ADAMS,
    EULER,
    METHODS,
    RK2,
    RK4,
    TABLEAUX,
    AdamsBashforth,
    ControlFn,
    Deriv,
    Tableau,
    control_function,
    integrate,
    rk_step,
)

__all__ = ["AB3", "ADAMS", "EULER", "METHODS", "RK2", "RK4", "TABLEAUX", "AdamsBashforth", "ControlFn", "Deriv",
           "Tableau", "control_function", "integrate", "rk_step"]
