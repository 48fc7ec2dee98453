"""The plate model's beam modes continued along one parameter (`beamgen sweep --model plate`), by the
shared tracker (beamgen.tracking) on :class:`PlatePoint`.

The first point's modes are the certified searches of beamgen.plate.solver (one box about each
in-vacuo frequency). The corrector is Newton on F = det T prod (1 - omega^2/omega_k^2); the
disk counts are the argument principle on F around each root, which is analytic in every disk off
the imaginary axis (beamgen.plate.solver); a disk that reaches the axis is not counted (-1), so
the step fails and is shortened. The search, for a mode the continuation lost, is the certified
search of a square about its last root. Each mode has its own operator, its series covering the
Stokes layer of REACH times the mode's |omega| at the start.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from functools import partial

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..parameters import TankParameters
from ..roots import batched_newton, circle_counts
from ..tank.certificate import off_axis
from ..tank.track import STEP_MAX_POINTS, STEP_POINTS, TankPoint
from ..tracking import Rows, Tracked, Tracker, failures, search_box, search_squares
from . import precise
from .model import PlateModel
from .operator import Operator, Resolution
from .solver import solve, solve_box

REACH = 1.25  # as beamgen.tank.track's: an operator covers this times its mode's |omega| at the start


class PlatePoint(TankPoint):
    """The plate model at one parameter point: one operator per resolution its modes ask for
    (TankPoint's grouping, the plate's operator and checks)."""

    def __init__(self, parameters: TankParameters, resolutions: list[Resolution], container: str = "tank") -> None:
        super().__init__(parameters, resolutions, passive=False)
        self.container = container

    def model(self, row: int) -> PlateModel:
        resolution = self.resolutions[row]
        if resolution not in self._models:
            self._models[resolution] = PlateModel(Operator(self.parameters, resolution, self.container))
        return self._models[resolution]

    def correct(self, guess: NDArray[np.complex128], rows: Rows) -> tuple[NDArray[np.complex128], NDArray[np.str_]]:
        root, converged = np.empty_like(guess), np.zeros(guess.size, dtype=bool)
        for model, entries in self._groups(rows):
            root[entries], converged[entries] = batched_newton(lambda w, r: model.log_and_dlog(w)[1], guess[entries],
                                                               1e-13, 1e-8, 30, forecast=True)
        return root, failures(converged)

    def count(self, centres: NDArray[np.complex128], radii: NDArray[np.float64], rows: Rows) -> NDArray[np.int64]:
        counted = np.full(centres.size, -1, dtype=np.int64)
        clear = np.array([off_axis(search_box(z, r)) for z, r in zip(centres, radii)])
        for model, entries in self._groups(rows):
            entries = entries[clear[entries]]
            if entries.size:
                counted[entries] = circle_counts(None, None, centres[entries], radii[entries], points=STEP_POINTS,
                                                 max_points=STEP_MAX_POINTS,
                                                 both=lambda z, r: model.log_and_dlog(z))
        return counted

    def check(self, roots: NDArray[np.complex128], rows: Rows) -> NDArray[np.str_]:
        return np.array(["ok"] * roots.size, dtype=str)

    def verification(self, roots: NDArray[np.complex128], rows: Rows) -> Callable[[], list[float]]:
        return partial(residuals, self.parameters, [self.resolutions[r] for r in rows], self.container, roots)

    def search(self, last, reach, rows, taken, move):
        def zeros_in(row: int, box) -> list[complex] | None:
            if not off_axis(box):
                return None
            found = solve_box(self.model(row).operator, box)
            return [m.omega for m in found.modes] if found.certificate_complete else None

        return search_squares(last, reach, rows, taken, move, zeros_in)


def residuals(parameters: TankParameters, resolutions: list[Resolution], container: str,
              roots: NDArray[np.complex128]) -> list[float]:
    """Each root's sigma_min/sigma_max of T in ball arithmetic (beamgen.plate.precise) at its
    resolution, in the container the track ran in; NaN where the balls stay too wide."""
    operators: dict[Resolution, Operator] = {}
    for resolution in resolutions:
        operators.setdefault(resolution, Operator(parameters, resolution, container))
    return [precise.verified_residual(operators[r], complex(root)) for r, root in zip(resolutions, roots)]


def track(parameters: TankParameters, name: str, values: ArrayLike, modes: int,
          resolution: Resolution | None = None, container: str = "tank", verify: bool = False) -> Tracked:
    """Beam modes 1..``modes`` (columns, from beamgen.plate.solver's certified boxes at
    ``values[0]``) continued along ``name``, in the tank of the parameters, in "open" fluid or in
    the "half-space" (``container``). ``resolution`` None: the default, each mode's series raised at each point
    to cover REACH times its |omega| at the start. ``verify``: each row's verification task
    (:func:`residuals`, run by the sweep)."""
    first = replace(parameters, **{name: float(np.asarray(values)[0])})
    start = solve(first, modes, resolution or Resolution(), estimate=False, cover=resolution is None,
                  container=container)
    if not start.certificate_complete or len(start.modes) != modes:
        raise ArithmeticError(f"the first point's {modes} beam modes are not each certified in their box")
    roots = np.array([m.omega for m in start.modes])
    reaches = REACH * np.abs(roots)

    def at(value: float) -> PlatePoint:
        here = replace(parameters, **{name: value})
        return PlatePoint(here, [resolution or Resolution().covering(here, float(r)) for r in reaches], container)

    return Tracker(at, verify=verify).track(values, roots)


__all__ = ["PlatePoint", "residuals", "track"]
