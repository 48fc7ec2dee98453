"""Certified modes of the coupled tank model in a box of the omega plane.

The count is the argument principle on the entire F of beamgen.tank.model; it is complete
when every zero counted is found, and when the first two indices whose tank modes F leaves
uncancelled hold none in the box (:func:`pole_indices`). A zero of F where T is not
singular is a tank mode that the beam does not feel; it is reported apart, not as a mode.
The zeros are located by beamgen.tank.locate and polished by Newton on F; quadrisection
(roots.find_roots) is the fallback when that does not give as many distinct zeros as counted.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..linalg import singular_ratios
from ..mode import AXIS, on_axes
from ..parameters import TankParameters
from ..roots import Box, Search, accepted, batched_newton, find_roots, winding_number
from .certificate import POLISH, Certificate, CoupledMode, Solution, off_axis, pole_indices, rest_modes
from .dry import solve_dry
from .locate import estimates
from .model import CoupledModel
from .operator import Operator, Resolution, with_passive_quadrature

# sigma_min/sigma_max of T below this at a zero of F: T is singular there, a mode; above it the
# zero is a tank mode the beam does not feel. Newton on F places a zero to about 1e-10 of its
# |omega| (its log-derivative's rounding), where the ratio is then up to about 1e-9 (the cube's
# slowest fluid mode of the beam class: 1.3e-9 at the zero found, 9.8e-11 at 1.2e-10 from it)
SINGULAR = 1e-8
EXTRA = 4  # contour estimates taken beyond the count (_located)
# up to this many zeros, Newton starts from the count's contour moments (_located): in water's
# beam-mode box that saves the 65 evaluations of T of beamgen.tank.locate, 40% of the search
MOMENTS = 2
# Newton steps from those (brought into the box, _into): a good start converges in 3-5, and a
# poor one then costs 16 evaluations before beamgen.tank.locate's 80 or more
MOMENT_STEPS = 8


def _polished(member, box: Box, guesses, count: int, iterations: int = 40) -> list[complex] | None:
    """Newton on F from each guess, up to ``iterations`` steps; the distinct converged zeros
    inside the box, or None unless they are ``count`` (roots.accepted)."""
    roots, converged = batched_newton(lambda z, rows: member.dlog_f(z), np.asarray(guesses, dtype=complex), 1e-14,
                                      1e-8, iterations, floor=box.size,
                                      inside=lambda z: box.contains(z, 0.05 * box.size), forecast=True)
    distinct: list[complex] = []
    for root in (complex(r) for r, ok in zip(roots, converged) if ok):
        if box.contains(root) and all(abs(root - other) > 1e-8 * box.size for other in distinct):
            distinct.append(root)
    return accepted(distinct, box, count)


def _into(box: Box, z: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """Each estimate, or where it lies outside ``box`` (or within a twentieth of its shorter
    side from an edge) its nearest point that far inside: a long box's sparse contour can put
    a moment estimate outside, where Newton, held to the box, does not start (water's first
    beam mode: 246.5 - 40.5j for 263.4 + 3.6j)."""
    margin = 0.05 * min(box.x1 - box.x0, box.y1 - box.y0)
    return (np.clip(z.real, box.x0 + margin, box.x1 - margin)
            + 1j * np.clip(z.imag, box.y0 + margin, box.y1 - margin))


def _located(model: CoupledModel, member, box: Box, per_edge: int = 16) -> Search | None:
    """The box's zeros from its count, each polished by Newton on F from estimates: for up to
    MOMENTS zeros, the count's own contour moments (roots.Winding.zeros, no evaluation more);
    else, or when those do not converge to as many distinct zeros, beamgen.tank.locate's. EXTRA
    more of those are taken than zeros (a zero just outside the box, or near its edge, spoils
    some; in the paper's case a square of side 31.3 1/s with a zero 0.15 above its top got two
    estimates on one zero and none on the lowest mode). None unless the zeros found are as
    many as counted, so that the caller falls back on quadrisection. ``per_edge``: the count's
    first samples along each edge (roots.winding_numbers), before its refinement."""
    winding = winding_number(member, box.vertices(), per_edge)
    if winding.count == 0:
        return Search([], 0, [], winding.evaluations)
    kept = (_polished(member, box, _into(box, winding.zeros()), winding.count, MOMENT_STEPS)
            if winding.count <= MOMENTS else None)
    if kept is None:
        guesses = estimates(lambda z: model.operator.matrices(z)[0], box, winding.count + EXTRA)
        kept = _polished(member, box, guesses, winding.count)
    return None if kept is None else Search(kept, winding.count, [], winding.evaluations)


def solve(parameters: TankParameters, box: Box, resolution: Resolution | None = None,
          n_poles: int | None = None, operator: Operator | None = None) -> Solution:
    """Every mode of the coupled model in ``box``, sorted by |omega|, with the certificate.
    ``resolution`` None: the default, with n_max covering the box's largest |omega|
    (Resolution.covering) and the quadrature raised until T is passive
    (operator.with_passive_quadrature). ``n_poles`` (default: :func:`pole_indices`) is exposed so that a
    test can leave an index's tank modes uncancelled and see the certificate fail;
    ``operator``, T already built for these parameters and resolution, saves building it again.
    At immersion 0 the beam is out of the fluid: beamgen.tank.dry.solve_dry."""
    if parameters.immersion == 0:
        return solve_dry(parameters, box, n_poles)
    if resolution is None:
        top = 0.0 if off_axis(box) else box.y1  # the tank's modes in the box, on the imaginary axis
        operator = operator or with_passive_quadrature(parameters, Resolution().covering(parameters, box.reach, top))
        resolution = operator.resolution
    elif operator is None and resolution.cut is None:
        resolution = resolution.reaching(parameters, box.reach)  # the rest's cut from the box (Resolution.cut)
    n_poles, beyond = pole_indices(parameters, box, n_poles, resolution.n_max)
    model = CoupledModel(parameters, resolution, n_poles, cut=off_axis(box), operator=operator)
    member = model.characteristic().at(None)
    search = _located(model, member, box) or find_roots(member, box, polish=POLISH)
    found, uncoupled = split_by_ratio(model.operator, search.roots)
    # the modes come in pairs omega, -conj(omega): those with Re omega < 0 are mirror images
    modes = [CoupledMode(on_axes(root), None, ratio, "fluid" if root.real < root.imag else "beam",
                         model.operator.layer_resolution(root))
             for root, ratio in found if root.real >= -AXIS * abs(root)]
    certificate = Certificate(search.counted, len(found), n_poles, beyond, tuple(r for r, _ in uncoupled),
                              len(search.unresolved), rest_modes(parameters, box, model.operator.rest.wavenumbers))
    return Solution(sorted(modes, key=lambda m: abs(m.omega)), certificate)


class Matrices(Protocol):
    """What :func:`split_by_ratio` needs of an operator (the tank's or the plate's): T and dT/domega
    at points."""

    def matrices(self, omega: ArrayLike) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]: ...


def split_by_ratio(operator: Matrices, roots: list[complex]) -> tuple[list[tuple[complex, float]],
                                                                        list[tuple[complex, float]]]:
    """The zeros of F where T is singular (sigma_min/sigma_max <= SINGULAR: the coupled modes)
    and those where it is not (tank modes the beam does not feel), each with its ratio, from one
    batch of T at all of them."""
    ratios = singular_ratios(operator.matrices(roots)[0]) if roots else []
    found, uncoupled = [], []
    for root, ratio in zip(roots, ratios):
        (found if ratio <= SINGULAR else uncoupled).append((root, float(ratio)))
    return found, uncoupled


def first_reach(parameters: TankParameters, count: int) -> float:
    """A reach that holds a few more than ``count`` modes: Weyl's law for the 2-D Stokes
    operator, N(s) ~ area s/(4 pi nu) (s the decay rate), for count + 4 modes and a quarter more
    (the lowest modes lie above the law: the paper's 4th at 20.9 1/s, where it puts the 7th)."""
    p = parameters
    return 1.25 * 4 * math.pi * p.kinematic_viscosity * (count + 4) / (p.tank_width * p.tank_depth)


def corner(reach: float) -> float:
    """The largest |omega| of the square -reach/100 <= Re omega, Im omega <= reach that
    :func:`lowest` searches first: its corner's."""
    return math.sqrt(2) * reach


GROWTH = 1.5  # the reach grows by this factor until it holds the modes asked for
ROUNDS = 8  # at most this many reaches are tried


@dataclass(frozen=True)
class Lowest:
    """The lowest modes, and the boxes searched with their certificates: together they tile the
    square -margin <= Re omega, Im omega <= reach."""

    modes: list[CoupledMode]
    boxes: list[Box]
    certificates: list[Certificate]
    reach: float

    @property
    def certificate_complete(self) -> bool:
        return all(c.complete for c in self.certificates)


def lowest(parameters: TankParameters, count: int, resolution: Resolution | None = None,
           reach: float | None = None, operator: Operator | None = None) -> Lowest:
    """The ``count`` lowest modes by |omega|, none missing and in order (:func:`tiled`, each box
    by :func:`solve`, certified), the reach starting at :func:`first_reach`. ``resolution``
    None: the default, with n_max covering the first reach (Resolution.covering; the modes
    beyond it are flagged if the series falls short there) and the quadrature raised until T is
    passive. ``operator``: as in :func:`solve`."""
    reach = reach or first_reach(parameters, count)
    if parameters.immersion > 0:  # at immersion 0 there is no operator (beamgen.tank.dry)
        if resolution is None:
            operator = operator or with_passive_quadrature(parameters, Resolution().covering(parameters,
                                                                                               corner(reach), reach))
            resolution = operator.resolution
        elif resolution.cut is None:
            resolution = resolution.reaching(parameters, corner(reach))
        operator = operator or Operator(parameters, resolution)
    return tiled(lambda box: solve(parameters, box, resolution, operator=operator), count, reach)


def tiled(search: Callable[[Box], Solution], count: int, reach: float) -> Lowest:
    """The ``count`` lowest modes by |omega| that ``search`` (a certified search of one box)
    finds, none missing and in order. The square -reach/100 <= Re omega, Im omega <= reach holds
    every mode with |omega| <= reach and Re omega >= 0 (the others are their mirror images
    -conj(omega)), the origin (F has no zero there, beamgen.tank.model) and a strip of the lower
    half plane, so that a growing root near the real axis is counted, not excluded. Every mode of
    the square is found; when fewer than ``count`` lie within the reach, the reach grows by
    GROWTH and only the two new strips (above and to the right) are searched."""
    margin = reach / 100
    boxes, certificates, modes = [Box(-margin, reach, -margin, reach)], [], []
    for _ in range(ROUNDS):
        for box in boxes[len(certificates):]:
            solution = search(box)
            certificates.append(solution.certificate)
            modes += solution.modes
        within = sorted((m for m in modes if abs(m.omega) <= reach), key=lambda m: abs(m.omega))
        if len(within) >= count or not all(c.complete for c in certificates):
            return Lowest(within[:count], boxes, certificates, reach)
        wider = reach * GROWTH
        boxes += [Box(-margin, wider, reach, wider), Box(reach, wider, -margin, reach)]
        reach = wider
    raise ArithmeticError(f"the {count} lowest modes: fewer lie within |omega| <= {reach / GROWTH:.4g} rad/s "
                          f"after {ROUNDS} reaches")
