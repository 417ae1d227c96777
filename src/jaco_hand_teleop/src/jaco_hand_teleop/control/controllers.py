"""Discrete-time error-to-command laws of the thesis (ch. 5.2.2): P and the recursive PI (5.31).

Both work per control step: ``u(i)`` is the task-space correction [m | rad] asked for in step ``i`` from the error
``e(i)`` [m | rad]; the regulator divides it by the step period to get a twist."""
from typing import Optional, Union

import numpy as np

from jaco_hand_teleop.errors import ConfigError

CONTROLLER_CHOICES = ("p", "pi")


class ProportionalController:
    """u(i) = K_P·e(i) [per step]; stateless."""

    def __init__(self, gain: float):
        self.gain = float(gain)

    def reset(self) -> None:
        """Nothing to forget."""

    def update(self, error: np.ndarray) -> np.ndarray:
        """Correction for this step's error."""
        return self.gain * np.asarray(error, float)

    def saturated(self, scale: float) -> None:
        """The limits applied only ``scale`` [0..1] of the last output: a P law has no state to correct."""


class RecursivePIController:
    """u(i) = K_I·u(i−1) + K_I·[e(i) − e(i−1)] + K_P·e(i), exactly as printed in the thesis (5.31).

    Zero initial conditions (u(−1) = e(−1) = 0) after :meth:`reset`. Anti-windup: when the limits apply only a
    fraction of u(i), :meth:`saturated` stores the applied value as u(i), so the recursion continues from what the
    arm actually did."""

    def __init__(self, k_i: float, k_p: float):
        self.k_i, self.k_p = float(k_i), float(k_p)
        self._u: Optional[np.ndarray] = None
        self._e: Optional[np.ndarray] = None

    def reset(self) -> None:
        """Zero the recursion's memory."""
        self._u = self._e = None

    def update(self, error: np.ndarray) -> np.ndarray:
        """Correction for this step's error."""
        e = np.asarray(error, float)
        u_prev = np.zeros_like(e) if self._u is None or self._u.shape != e.shape else self._u
        e_prev = np.zeros_like(e) if self._e is None or self._e.shape != e.shape else self._e
        self._u = self.k_i * u_prev + self.k_i * (e - e_prev) + self.k_p * e
        self._e = e.copy()
        return self._u.copy()

    def saturated(self, scale: float) -> None:
        """Only ``scale`` [0..1] of the last output was applied: remember that (no windup)."""
        if self._u is not None:
            self._u = self._u * float(scale)


Controller = Union[ProportionalController, RecursivePIController]


def make_controller(name: str, p_gain: float, pi_k_i: float, pi_k_p: float) -> Controller:
    """The controller called ``name`` (one of :data:`CONTROLLER_CHOICES`)."""
    if name == "p":
        return ProportionalController(p_gain)
    if name == "pi":
        return RecursivePIController(pi_k_i, pi_k_p)
    raise ConfigError(f"controller: {name!r} is not known, use one of " + ", ".join(CONTROLLER_CHOICES))
