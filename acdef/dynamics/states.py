"""Named positions in the state vector, so that no code writes ``x[0]`` or ``x[11]``.

Every aircraft's state vector starts with the twelve rigid-body states of section II, in
this order (the order of :data:`acdef.format.model.RIGID_BODY_STATES`); engine power levels
and declared states follow from index :data:`N_RIGID` on.
"""

from __future__ import annotations

from enum import IntEnum


class State(IntEnum):
    """Index of each rigid-body state: ``x[State.VT]`` is the airspeed, ``x[State.H]`` the altitude."""

    VT = 0  #: true airspeed, ft/s
    ALPHA = 1  #: angle of attack, rad
    BETA = 2  #: sideslip angle, rad
    PHI = 3  #: bank angle, rad
    THETA = 4  #: pitch angle, rad
    PSI = 5  #: heading, rad
    P = 6  #: roll rate, rad/s
    Q = 7  #: pitch rate, rad/s
    R = 8  #: yaw rate, rad/s
    XE = 9  #: north position, ft
    YE = 10  #: east position, ft
    H = 11  #: altitude, ft, positive up

    @property
    def label(self) -> str:
        """The state's name in model files (``vt``, ``alpha``, ...)."""
        return self.name.lower()


#: number of rigid-body states; engine and declared states start here
N_RIGID = len(State)

#: the rigid-body state names in state order
RIGID_NAMES: tuple[str, ...] = tuple(s.label for s in State)
