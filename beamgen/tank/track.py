"""Modes of the coupled tank model continued along one parameter (`beamgen sweep`).

The continuation is the shared one (beamgen.continuation): a secant prediction, Newton on
det T (the zeros of F that are modes), and a certificate per step and mode. The certificate
is the argument principle on the step's disk (beamgen.roots.step_radii) for F with the
indices cancelled that pole_indices finds for the disk's bounding square: it must hold exactly
one zero of F, and the two indices after the cancelled ones no tank mode. Then no pole of T
lies in the disk uncounted, and the root is the zero nearest the prediction: the track has not
jumped to another branch. A step is also certified only where its operator's passivity margin
is positive (Operator.passivity_margin): else it is marked "not-passive".
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import numpy as np
from numpy.typing import NDArray

from ..continuation import continue_roots, distinct, snap_to_axis
from ..parameters import TankParameters
from ..roots import Box, batched_newton, step_counts, step_radii, step_status
from ..table import LAYER_UNRESOLVED, NOT_PASSIVE
from .model import CoupledModel
from .operator import LAYER_RESOLVED, Operator, Resolution, layer_resolution, with_passive_quadrature
from .solver import off_axis, pole_indices

REACH = 1.25  # an automatic resolution covers this times the largest |omega| a track starts from
# A step's disk is first sampled at this many points. The disk is centred on its root, so a lone
# zero turns arg F by pi/4 a step, which the resolution test of roots.circle_counts passes
# (the trapezoid of F'/F gives sin(pi/4), 0.08 from the turn, under its 0.3); a second zero or
# a nearby pole fails it and the circle is sampled again at twice the points. Each evaluation
# of T costs 10-60 ms, so the 16 that the other models start from would double the sweep's
# certificates
STEP_POINTS = 8


def disk_counts(model: CoupledModel, guess: NDArray[np.complex128], root: NDArray[np.complex128]
                ) -> NDArray[np.int64]:
    """The step certificate of each root: zeros of F in its disk (beamgen.roots.step_radii),
    with the indices cancelled that pole_indices finds for the disk's bounding square; 0 where
    an index after those has a tank mode there (the count would not be F's zeros alone)."""
    radii = step_radii(guess, root)
    cancel = np.zeros(root.size, dtype=np.int64)
    clear = np.ones(root.size, dtype=bool)
    boxes = [Box(z.real - r, z.real + r, z.imag - r, z.imag + r) for z, r in zip(root, radii)]
    for j, box in enumerate(boxes):
        cancel[j], beyond = pole_indices(model.parameters, box, last=model.operator.resolution.n_max)
        clear[j] = all(count == 0 for _, count in beyond)
    # off the imaginary axis, the tank factors without exp(q H) (beamgen.tank.model), whose
    # steady turn would otherwise make the circles resample many times over (in water, ten)
    cut = all(off_axis(box) for box in boxes)
    counting = model if model.cut == cut else CoupledModel(model.parameters, cut=cut, operator=model.operator)
    counted = step_counts(None, None, guess, root, both=lambda z, rows: counting.log_and_dlog(z, cancel[rows, None]),
                          points=STEP_POINTS)
    return np.where(clear, counted, 0)


def corrector(resolution_at: Callable[[TankParameters], Resolution], passive: bool = False,
              margins: dict[float, float] | None = None, name: str = ""):
    """The coupled model's step for beamgen.continuation: Newton on det T from the
    predictions, then each converged root's :func:`disk_counts`, at the step's resolution
    (``passive``: its quadrature raised until T is passive, operator.with_passive_quadrature).
    Each step's passivity margin is recorded in ``margins``, by its value of parameter ``name``."""
    def correct(parameters: TankParameters, guess: NDArray[np.complex128]):
        resolution = resolution_at(parameters)
        operator = (with_passive_quadrature if passive else Operator)(parameters, resolution)
        if margins is not None:
            margins[float(getattr(parameters, name))] = operator.passivity_margin()
        model = CoupledModel(parameters, operator=operator)
        root, ok = batched_newton(lambda w, rows: model.log_and_dlog(w)[1], guess, 1e-13, 1e-8, 30)
        root = snap_to_axis(root)
        ok = distinct(root, ok, np.zeros(root.size, dtype=np.int64))
        counted = np.zeros(root.size, dtype=np.int64)
        mine = np.flatnonzero(ok)
        if mine.size:
            counted[mine] = disk_counts(model, guess[mine], root[mine])
        return root, ok, counted
    return correct


def track(parameters: TankParameters, name: str, values, roots: NDArray[np.complex128],
          resolution: Resolution | None = None) -> tuple[NDArray[np.complex128], NDArray[np.str_]]:
    """``roots`` (modes at ``parameters``) continued along ``name`` = each of ``values``
    (``values[0]`` the parameter's value in ``parameters``): the roots per value and mode (NaN
    where a step failed) and each one's status: "ok" when certified, "layer-unresolved" when
    certified where the series does not resolve the Stokes layer (Operator.layer_resolution),
    "not-passive" when the step's operator has a passivity margin <= 0 (T not shown passive).
    ``resolution`` None: the default, with n_max raised at each step to cover REACH times the
    mode's |omega| at the start (Resolution.covering), so that a sweep into water keeps its
    layers resolved, and the quadrature raised where T would not be passive; each mode is
    then continued at its own n_max (in water the first beam mode needs a quarter of the
    second's). A given ``resolution`` continues all together."""
    values = np.asarray(values, dtype=float)
    roots = np.asarray(roots, dtype=complex)
    groups = [roots] if resolution is not None else [roots[j:j + 1] for j in range(roots.size)]
    omega, status = [], []
    for group in groups:
        reach = REACH * float(np.abs(group).max(initial=0.0))

        def resolution_at(here: TankParameters, reach: float = reach) -> Resolution:
            return resolution or Resolution().covering(here, reach)

        margins: dict[float, float] = {}
        w, converged, counted = continue_roots(corrector(resolution_at, resolution is None, margins, name),
                                               parameters, name, values, group)
        marks = step_status(converged, counted).astype(object)
        for i, value in enumerate(values):
            here = replace(parameters, **{name: float(value)})
            n_max = resolution_at(here).n_max
            for j, root in enumerate(w[i]):
                if marks[i, j] == "ok" and margins[float(value)] <= 0:
                    marks[i, j], w[i, j] = NOT_PASSIVE, np.nan
                elif marks[i, j] == "ok" and layer_resolution(here, n_max, root) < LAYER_RESOLVED:
                    marks[i, j] = LAYER_UNRESOLVED
        omega.append(w)
        status.append(marks)
    return np.concatenate(omega, axis=1), np.concatenate(status, axis=1).astype(str)
