"""The coupled tank model's modes continued along one parameter (`beamgen sweep`), by the
shared tracker (beamgen.tracking) on :class:`TankPoint`.

The corrector is Newton on F (beamgen.tank.model), the entire function whose tank modes are
cancelled: det T has poles at the tank's own modes, and a fluid mode that lies near one (the
paper's second, 8.95 1/s at 0.05 Pa s) leaves Newton on det T wandering off to other modes, where
on F it converges in a few steps. The disk counts are the argument principle on F for the
disk's bounding square (beamgen.tank.certificate.pole_indices): a count stands only where the two
indices after the cancelled ones hold no tank mode there. A root is certified only where its
operator's passivity margin is positive (Operator.passivity_margin), else "not-passive", and
marked "layer-unresolved" where the series does not resolve its Stokes layer. The search, for a
mode the continuation lost, is the certified search of a square (beamgen.tank.solver.solve).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace
from functools import partial

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..parameters import TankParameters
from ..roots import Box, batched_newton, circle_counts
from ..table import LAYER_UNRESOLVED, NOT_PASSIVE
from ..tracking import Rows, Tracked, Tracker, failures, search_box, search_squares, with_mirrors
from .certificate import off_axis, pole_indices, rest_modes
from .model import CoupledModel
from .operator import LAYER_RESOLVED, Operator, Resolution, with_passive_quadrature
from .solver import solve

REACH = 1.25  # an automatic resolution covers this times the largest |omega| a track starts from
# A step's disk is first sampled at this many points. The disk is centred on its root, so a lone
# zero turns arg F by pi/4 a step, which the resolution test of roots.circle_counts passes
# (the trapezoid of F'/F gives sin(pi/4), 0.08 from the turn, under its 0.3); a second zero or
# a nearby pole fails it and the circle is sampled again at twice the points. Each evaluation
# of T costs 10-60 ms, so the 16 that the other models start from would double the sweep's
# certificates
STEP_POINTS = 8
# A step's circle still unresolved at this many samples is left so (the step fails, and a
# shorter one draws a smaller circle, farther from the neighbour that made it hard): resolving
# such circles cost up to 4000 evaluations of T each, three quarters of the time of the sweep of
# the paper's three slowest fluid modes over 0.05-0.5 Pa s (126 s; 30 s with this cap, for 196
# steps in place of 167; the water sweep of both beam modes is the same either way)
STEP_MAX_POINTS = 32
NEWTON_BOX = 0.5  # Newton's cancelled indices: those of the square of half-side this times |guess|


def disk_counts(model: CoupledModel, root: NDArray[np.complex128], radii: NDArray[np.float64]) -> NDArray[np.int64]:
    """Zeros of F in each disk |z - root| < radius, with the indices cancelled that pole_indices
    finds for the disk's bounding square; 0 where an index after those has a tank mode there
    (the count would not be F's zeros alone)."""
    cancel = np.zeros(root.size, dtype=np.int64)
    clear = np.ones(root.size, dtype=bool)
    boxes = [search_box(z, r) for z, r in zip(root, radii)]
    for j, box in enumerate(boxes):
        cancel[j], beyond = pole_indices(model.parameters, box, last=model.operator.resolution.n_max)
        clear[j] = all(count == 0 for _, count in beyond) and not rest_modes(model.parameters, box,
                                                                             model.operator.rest.wavenumbers)
    # off the imaginary axis, the tank factors without exp(q H) (beamgen.tank.model), whose
    # steady turn would otherwise make the circles resample many times over (in water, ten)
    cut = all(off_axis(box) for box in boxes)
    counting = model if model.cut == cut else CoupledModel(model.parameters, cut=cut, operator=model.operator)
    counted = circle_counts(None, None, root, radii, points=STEP_POINTS, max_points=STEP_MAX_POINTS,
                            both=lambda z, rows: counting.log_and_dlog(z, cancel[rows, None]))
    return np.where(clear, counted, 0)


class TankPoint:
    """The coupled model at one parameter point, as beamgen.tracking sees it: one operator per
    resolution its modes ask for (``resolutions[row]``), built when first needed, its quadrature
    raised until T is passive where ``passive``."""

    def __init__(self, parameters: TankParameters, resolutions: list[Resolution], passive: bool) -> None:
        self.parameters, self.resolutions, self.passive = parameters, resolutions, passive
        self._models: dict[Resolution, CoupledModel] = {}

    def model(self, row: int) -> CoupledModel:
        resolution = self.resolutions[row]
        if resolution not in self._models:
            build = with_passive_quadrature if self.passive else Operator
            self._models[resolution] = CoupledModel(self.parameters, operator=build(self.parameters, resolution))
        return self._models[resolution]

    def _groups(self, rows: Rows):
        """(model, entries of ``rows``) for each resolution among them."""
        for resolution in dict.fromkeys(self.resolutions[r] for r in rows):
            entries = np.flatnonzero([self.resolutions[r] == resolution for r in rows])
            yield self.model(int(rows[entries[0]])), entries

    def correct(self, guess: NDArray[np.complex128], rows: Rows) -> tuple[NDArray[np.complex128], NDArray[np.str_]]:
        root, converged = np.empty_like(guess), np.zeros(guess.size, dtype=bool)
        for model, entries in self._groups(rows):
            last = model.operator.resolution.n_max
            cancel = np.array([pole_indices(self.parameters, search_box(g, NEWTON_BOX * abs(g)), last=last)[0]
                               for g in guess[entries]])
            root[entries], converged[entries] = batched_newton(
                lambda w, r: model.log_and_dlog(w, cancel[r])[1], guess[entries], 1e-13, 1e-8, 30, forecast=True)
        return root, failures(converged)

    def count(self, centres: NDArray[np.complex128], radii: NDArray[np.float64], rows: Rows) -> NDArray[np.int64]:
        counted = np.zeros(centres.size, dtype=np.int64)
        for model, entries in self._groups(rows):
            counted[entries] = disk_counts(model, centres[entries], radii[entries])
        return counted

    def check(self, roots: NDArray[np.complex128], rows: Rows) -> NDArray[np.str_]:
        status = np.full(roots.size, "ok", dtype=object)
        for model, entries in self._groups(rows):
            if model.operator.passivity_margin() <= 0:
                status[entries] = NOT_PASSIVE
                continue
            for e in entries:
                if model.operator.layer_resolution(roots[e]) < LAYER_RESOLVED:
                    status[e] = LAYER_UNRESOLVED
        return status.astype(str)

    def search(self, last: NDArray[np.complex128], reach: NDArray[np.float64], rows: Rows,
               taken: NDArray[np.complex128], move: NDArray[np.float64]
               ) -> tuple[NDArray[np.complex128], NDArray[np.bool_]]:
        def zeros_in(row: int, box: Box) -> list[complex] | None:
            operator = self.model(row).operator
            found = solve(self.parameters, box, operator.resolution, operator=operator)
            if not found.certificate_complete:
                return None
            return with_mirrors([m.omega for m in found.modes], box) + list(found.certificate.uncoupled)

        return search_squares(last, reach, rows, taken, move, zeros_in)

    def verification(self, roots: NDArray[np.complex128], rows: Rows) -> Callable[[], list[float]]:
        return partial(residuals, self.parameters, [self.resolutions[r] for r in rows], self.passive, roots)


def residuals(parameters: TankParameters, resolutions: list[Resolution], passive: bool,
              roots: NDArray[np.complex128]) -> list[float]:
    """Each root's sigma_min/sigma_max of T in ball arithmetic (beamgen.tank.precise) at its
    resolution, the operator built as the track built it; NaN where the balls stay too wide."""
    operators: dict[Resolution, Operator] = {}
    out = []
    for resolution, root in zip(resolutions, roots):
        if resolution not in operators:
            operators[resolution] = (with_passive_quadrature if passive else Operator)(parameters, resolution)
        out.append(verified_residual(operators[resolution], complex(root)))
    return out


def verified_residual(operator: Operator, omega: complex) -> float:
    """sigma_min/sigma_max of T recomputed in ball arithmetic at ``omega`` (beamgen.tank.precise),
    or NaN (not verified) where its balls stay wider than VERIFY_DIGITS allow at every guard."""
    from . import precise

    try:
        return precise.residual(operator, omega)
    except precise.PrecisionLost:
        return math.nan


def track(parameters: TankParameters, name: str, values: ArrayLike, roots: ArrayLike,
          resolution: Resolution | None = None, verify: bool = False) -> Tracked:
    """``roots`` (modes at ``parameters``) continued along ``name`` = each of ``values``
    (``values[0]`` the parameter's value in ``parameters``) by beamgen.tracking, with each
    root's status: "ok" when certified, "layer-unresolved" when certified where the series does
    not resolve the Stokes layer (Operator.layer_resolution), "not-passive" when the step's
    operator has a passivity margin <= 0 (T not shown passive), or the tracker's failures.
    ``resolution`` None: the default, each mode at n_max raised at each point to cover REACH
    times its |omega| at the start (Resolution.covering), so that a sweep into water keeps its
    layers resolved (in water the first beam mode needs a quarter of the second's n_max), and
    the quadrature raised where T would not be passive. A given ``resolution`` serves all.
    ``verify``: each row's residuals to verify (Tracked.verifications, :func:`residuals`)."""
    roots = np.asarray(roots, dtype=complex)
    reaches = REACH * np.abs(roots)

    def at(value: float) -> TankPoint:
        here = replace(parameters, **{name: value})
        # a root whose Newton square meets the imaginary axis has the tank's modes to clear
        resolutions = [Resolution().covering(here, float(r), float(r) if abs(z.real) <= NEWTON_BOX * abs(z) else 0.0)
                       if resolution is None
                       else resolution if resolution.cut is not None else resolution.reaching(here, float(r))
                       for z, r in zip(roots, reaches)]
        return TankPoint(here, resolutions, resolution is None)

    return Tracker(at, verify=verify).track(values, roots)
