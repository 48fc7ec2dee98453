"""Continuation of complex roots along one parameter, shared by the models that track modes
(beamgen.tank.track, beamgen.paper.continuation).

From one parameter value to the next, each root is predicted by a secant step through its
last two roots in (log parameter, log omega) and corrected by the model's corrector, which
also certifies the step (for the models here: the disk centred on the new root, radius twice
its distance from the prediction, holds exactly one zero, so the root is the zero nearest the
prediction and the track has not jumped to another branch). Where a step fails it is halved
(geometrically for positive values), up to SPLITS times.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .mode import AXIS

Roots = NDArray[np.complex128]
# corrector(parameters at the new value, predicted roots) -> (roots, converged, disk counts)
Corrector = Callable[[Any, Roots], tuple[Roots, NDArray[np.bool_], NDArray[np.int64]]]
SPLITS = 5


def snap_to_axis(root: Roots) -> Roots:
    """Roots with |Re| <= AXIS |omega| put on the imaginary axis (purely damped by symmetry)."""
    return np.where(np.abs(root.real) <= AXIS * np.abs(root), 1j * root.imag, root)


def distinct(root: Roots, ok: NDArray[np.bool_], key: NDArray[np.int64]) -> NDArray[np.bool_]:
    """``ok`` with both of any two roots of the same ``key`` that landed on one zero (within
    1e-8 relative) marked unconverged."""
    ok = ok.copy()
    for a in range(root.size):
        for b in range(a + 1, root.size):
            if key[a] == key[b] and abs(root[a] - root[b]) <= 1e-8 * abs(root[a]):
                ok[a] = ok[b] = False
    return ok


class Continuation:
    """The state of a continuation: the last two parameter values and their roots, and one
    step to a new value, halved (up to ``SPLITS`` times) where the corrector fails."""

    def __init__(self, correct: Corrector, parameters: Any, name: str, roots: Roots) -> None:
        self.correct, self.parameters, self.name = correct, parameters, name
        self.current = self.before = roots
        self.here = float(getattr(parameters, name))
        self.last: float | None = None

    def _solve(self, value: float) -> tuple[Roots, NDArray[np.bool_], NDArray[np.int64]]:
        guess = self.current
        if self.last is not None and min(self.last, self.here, value) > 0 and self.last != self.here:
            # secant predictor in (log parameter, log omega): exact for omega proportional
            # to a power of the parameter, as viscous decay rates are
            guess = self.current * (self.current / self.before) ** (np.log(value / self.here)
                                                                   / np.log(self.here / self.last))
        return self.correct(replace(self.parameters, **{self.name: value}), guess)

    def accept(self, value: float, root: Roots, ok: NDArray[np.bool_]) -> None:
        """Take ``root`` where ``ok`` as the roots at ``value`` (the others keep their last)."""
        if value != self.here:
            self.before, self.last = self.current, self.here
        self.current, self.here = np.where(ok, root, self.current), value

    def advance(self, value: float, splits: int = SPLITS) -> tuple[Roots, NDArray[np.bool_], NDArray[np.int64]]:
        """Roots at ``value``, the corrector's verdict and the disk counts; where some fail,
        first reach the midpoint (geometric for positive values), then try again."""
        root, ok, counted = self._solve(value)
        if not (ok & (counted == 1)).all() and splits > 0 and value != self.here:
            middle = math.sqrt(value * self.here) if min(value, self.here) > 0 else 0.5 * (value + self.here)
            middle_root, middle_ok, middle_counted = self.advance(middle, splits - 1)
            self.accept(middle, middle_root, middle_ok & (middle_counted == 1))
            root, ok, counted = self.advance(value, splits - 1)
        return root, ok, counted


def continue_roots(correct: Corrector, parameters: Any, name: str, values: NDArray[np.float64],
                   roots: Roots) -> tuple[Roots, NDArray[np.bool_], NDArray[np.int64]]:
    """``roots`` (at ``parameters``) continued along ``name`` = each of ``values``: per value
    and root, the root (NaN where the step failed), whether the corrector converged and the
    step's disk count (1 certifies)."""
    omega = np.empty((values.size, roots.size), dtype=complex)
    converged = np.zeros((values.size, roots.size), dtype=bool)
    counted = np.zeros((values.size, roots.size), dtype=np.int64)
    state = Continuation(correct, parameters, name, roots)
    for i, value in enumerate(values):
        root, converged[i], counted[i] = state.advance(float(value))
        good = converged[i] & (counted[i] == 1)
        omega[i] = np.where(good, root, np.nan)
        state.accept(float(value), root, good)
    return omega, converged, counted
