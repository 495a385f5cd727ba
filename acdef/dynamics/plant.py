"""The one 6-DOF engine as seen by trim, linearize, simulate: ``xdot = f(x, u)``.

``x`` has shape ``(n,)`` or ``(N, n)`` (a batch), ``u`` ``(m,)`` or ``(N, m)``; one code
path serves both.  States are in :attr:`Plant.state_names` order (rad, ft/s, ft),
controls in :attr:`Plant.control_names` order (deg for surfaces).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from acdef.backends.interp import Interpreter
from acdef.compile import build


class Plant:
    """A loaded aircraft with an evaluator (the interpreter unless a back end is given)."""

    def __init__(self, built: build.Built, backend: Any | None = None):
        self.built = built
        self.program = built.program
        self.state_names = [s.name for s in built.states]
        self.state_units = [s.units for s in built.states]
        self.control_names = [c.name for c in built.controls]
        self.control_symbols = [c.symbol for c in built.controls]
        self.control_units = [c.units for c in built.controls]
        self.u_min = np.array([c.min for c in built.controls])
        self.u_max = np.array([c.max for c in built.controls])
        self.n, self.m = len(self.state_names), len(self.control_names)
        self._xdot_names = [f"xdot.{s}" for s in self.state_names]
        self._deriv = backend or Interpreter(self.program, self._xdot_names)
        self._all = None

    # -- construction --
    @classmethod
    def load(cls, aircraft: str | Path, sets: dict | None = None) -> Plant:
        return cls(build.load(aircraft, sets))

    @property
    def name(self) -> str:
        return self.built.aircraft.meta.name

    @property
    def path(self) -> Path:
        return self.built.path

    def _inputs(self, x, u) -> list:
        x = np.asarray(x, dtype=float)
        u = np.asarray(u, dtype=float)
        if x.shape[-1] != self.n or u.shape[-1] != self.m:
            raise ValueError(f"x needs {self.n} states and u {self.m} controls; got {x.shape[-1]} and {u.shape[-1]}")
        if x.ndim == 1 and u.ndim == 1:
            return x.tolist() + u.tolist()
        return [x[..., i] for i in range(self.n)] + [u[..., j] for j in range(self.m)]

    # -- evaluation --
    def saturate(self, u: np.ndarray) -> np.ndarray:
        """Clip commands to the control limits (trim and simulation do; ``eval`` does not)."""
        return np.clip(u, self.u_min, self.u_max)

    def deriv(self, x, u) -> np.ndarray:
        """State derivative f(x, u), same leading shape as x."""
        vals = self._deriv.run(self._inputs(x, u))
        if all(type(v) is float for v in vals):
            return np.array(vals)
        return np.stack(np.broadcast_arrays(*[np.asarray(v, dtype=float) for v in vals]), axis=-1)

    def evaluate(self, x, u) -> dict[str, Any]:
        """Every named output of the model (coefficients, thrust, xdot.*, mach, qbar, variables, ...)."""
        return self._all_outputs(self._inputs(x, u))

    def _all_outputs(self, values) -> dict[str, float]:
        """All outputs from a flat list of program inputs (x, u, then any overrides)."""
        if self._all is None:
            self._all = Interpreter(self.program)
        return dict(zip(self._all.output_names, self._all.run(list(values))))

    def trim_values(self, x, u) -> dict[str, float]:
        """Values that states with a trim rule (engine power: P_a = P_c) take at (x, u)."""
        out = self.evaluate(x, u)
        return {n: out[f"trim.{n}"] for n in self.built.trim_exprs}

    def default_x(self) -> np.ndarray:
        x = np.zeros(self.n)
        spec = self.built.aircraft.trim
        x[0], x[11] = spec.vt, spec.h
        for s in self.built.aircraft.states:
            x[self.state_names.index(s.name)] = s.initial
        return x

    def default_u(self) -> np.ndarray:
        return np.array([c.trim_guess for c in self.built.controls])

    def index(self, name: str) -> tuple[str, int]:
        """('x', i) or ('u', j) for a state or control name/symbol."""
        if name in self.state_names:
            return "x", self.state_names.index(name)
        if name in self.control_names:
            return "u", self.control_names.index(name)
        if name in self.control_symbols:
            return "u", self.control_symbols.index(name)
        raise KeyError(name)
