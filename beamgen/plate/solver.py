"""Certified modes of the plate model in boxes of the omega plane: the beam's, and the fluid's own.

F(omega) is beamgen.plate.model's: det T(omega) with the compliance's poles omega_k cancelled
and, in a box that meets the imaginary axis, the tank modes of every wavevector that has some
there (beamgen.plate.model.cancelled). Off that axis no tank factor is needed: every other
singularity of T lies on it (the tank's modes are those of self-adjoint Stokes problems,
omega = j s, s > 0; q's branch cut is there too; the series' tail is linear in omega). The
argument principle counts F's zeros in the box: the coupled modes. The count is complete when
every zero counted is found (tank.solver's location: contour moments, then Beyn, then
quadrisection) and the next two wavenumbers beyond those cancelled hold no tank mode in the box.
A zero of F where T is regular is a tank mode the plate does not feel, reported apart.

The fluid's own modes lie on the imaginary axis, omega = j s. A centred plate splits them into
symmetry classes (beamgen.plate.width): "beam", which holds the beam's modes too, "odd_z",
"odd_x" and "odd_xz", in the last three of which the beam holds still.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from ..mode import AXIS, on_axes
from ..parameters import ParameterError, TankParameters
from ..roots import Box, batched_newton, find_roots, moved_zeros
from ..tank.accuracy import ESTIMATE_SHARE
from ..tank.beam import beam_boxes
from ..tank.certificate import POLISH, Certificate, CoupledMode, Solution, off_axis
from ..tank.solver import _located, corner, first_reach, split_by_ratio, tiled
from . import precise
from .model import PlateModel, Poles, cancelled, rest_modes
from .operator import Operator, Resolution
from .width import check_symmetry

# the error estimate's finer resolution: more functions along and across, more z-modes exactly
FINER_SIZE, FINER_WIDTH, FINER_MODES = 2, 1, 2
# the count's first samples along each edge of a box (roots.winding_numbers refines every step
# whose phase it does not resolve): in the cube's beam box at the coarse resolution, 25 and 8
# more evaluations of T where 8 took 33 and 6 more (the 2-D model's 16, 65); at the default the
# two beam boxes take 46 and 75 where 8 took 47 and 78. The same counts and modes either way,
# the fluid classes' too (studies/plate.py fluid, 28.4 s against 31.1 s)
PER_EDGE = 6


def finer(resolution: Resolution) -> Resolution:
    """The refined resolution of :func:`error_estimates`."""
    return replace(resolution, size=resolution.size + FINER_SIZE, width_size=resolution.width_size + FINER_WIDTH,
                   m_max=resolution.m_max * FINER_MODES)


def model_in(operator: Operator, box: Box) -> PlateModel:
    """F for a search of ``box``: with the tank factors it needs where it meets the imaginary axis."""
    on_axis = not off_axis(box)
    return PlateModel(operator, cancelled(operator, box) if on_axis else Poles.none(), cut=not on_axis)


def error_estimates(operator: Operator, box: Box, roots: NDArray[np.complex128]) -> NDArray[np.float64]:
    """|omega'/omega - 1| per root of ``box``, omega' the zero of F at :func:`finer` than the
    operator's resolution that Newton reaches from omega (to the 2-D model's ESTIMATE_SHARE of
    its first step, beamgen.tank.accuracy); inf where it does not converge or moves
    more than half the distance to another root."""
    roots = np.asarray(roots, dtype=complex)
    if roots.size == 0:
        return np.zeros(0)
    refined = Operator(operator.parameters, finer(operator.resolution), operator.container, operator.symmetry)
    model = model_in(refined, box)
    moved, ok = moved_zeros(lambda w, rows: model.log_and_dlog(w)[1], roots, ESTIMATE_SHARE)
    gaps = np.abs(roots[:, None] - roots[None, :]) + np.where(np.eye(roots.size, dtype=bool), np.inf, 0)
    near = np.abs(moved - roots) < 0.5 * gaps.min(axis=1)
    return np.where(ok & near, np.abs(moved / roots - 1), np.inf)


def newton(operator: Operator, omega: complex, iterations: int = 40) -> complex:
    """The zero of F that Newton reaches from ``omega``: a mode without its certificate (the
    search's polish, alone). ArithmeticError where it does not converge."""
    model = PlateModel(operator)
    root, ok = batched_newton(lambda w, rows: model.log_and_dlog(w)[1], np.array([omega], dtype=complex), 1e-13,
                              1e-8, iterations, forecast=True)
    if not ok[0]:
        raise ArithmeticError(f"Newton did not converge from {omega}")
    return complex(root[0])


@dataclass(frozen=True)
class PlateSolution:
    """The modes of every box searched, and each box's certificate."""

    modes: list[CoupledMode]
    boxes: list[Box]
    certificates: list[Certificate]
    resolutions: list[Resolution]  # each box's
    unknowns: int
    container: str = "tank"
    symmetry: str = "beam"
    margins: tuple[float, ...] = ()  # each box's operator's passivity margin (Operator.passivity_margin)

    @property
    def certificate_complete(self) -> bool:
        return all(c.complete for c in self.certificates)

    @property
    def passivity_margin(self) -> float:
        """The smallest of the boxes' margins (Operator.passivity_margin)."""
        return min(self.margins, default=math.nan)


def solve_box(operator: Operator, box: Box, estimate: bool = False, verify: bool = False) -> Solution:
    """Every mode of the plate model in ``box``, sorted by |omega|, with the certificate (its
    ``n_poles``: the distinct wavenumbers cancelled; ``beyond``: the next two by rank, with their
    tank modes in the box); each mode with its error estimate where ``estimate`` and its
    residual recomputed at tank.precise.VERIFY_DIGITS digits in ball arithmetic (beamgen.plate.precise) where
    ``verify``. The modes come in pairs omega, -conj(omega): those with Re omega < 0 are left
    out as mirror images."""
    if operator.open and not off_axis(box):
        raise ParameterError(f"model plate in open fluid searches boxes off the imaginary axis (its beam modes; "
                             f"the fluid's spectrum is continuous there); the box {box.x0:g}..{box.x1:g} rad/s "
                             "meets it")
    model = model_in(operator, box)
    member = model.characteristic().at(None)
    search = _located(model, member, box, PER_EDGE) or find_roots(member, box, polish=POLISH)
    found, uncoupled = split_by_ratio(operator, search.roots)
    modes = [CoupledMode(on_axes(root), None, ratio, "fluid" if root.real < root.imag else "beam")
             for root, ratio in sorted(found, key=lambda f: abs(f[0])) if root.real >= -AXIS * abs(root)]
    if estimate and modes:
        estimates = error_estimates(operator, box, np.array([m.omega for m in modes]))
        modes = [replace(m, error_estimate=float(e)) for m, e in zip(modes, estimates)]
    if verify:
        modes = [replace(m, verified_residual=precise.verified_residual(operator, m.omega)) for m in modes]
    certificate = Certificate(search.counted, len(found), model.poles.cancelled, model.poles.beyond,
                              tuple(r for r, _ in uncoupled), len(search.unresolved), rest_modes(operator, box))
    return Solution(modes, certificate)


def _check_boxes(symmetry: str, boxes: list[Box] | None) -> None:
    check_symmetry(symmetry)
    if symmetry != "beam" and boxes is None:
        raise ParameterError(f"symmetry {symmetry} holds no beam mode (the plate holds still in it): search it by "
                             "a contour (--contour) or its lowest modes (--lowest)")


def solve(parameters: TankParameters, modes: int = 2, resolution: Resolution = Resolution(),
          boxes: list[Box] | None = None, estimate: bool = True, cover: bool = True,
          container: str = "tank", symmetry: str = "beam", verify: bool = False) -> PlateSolution:
    """The modes in ``boxes`` (default: :func:`beam_boxes` of the ``modes`` lowest beam modes),
    each box certified, each mode with its error estimate (``estimate``). ``cover``: the series of
    each box's operator raised to its Stokes layer (Resolution.covering); else only the tail's cut
    set from the box (Resolution.reaching). ``container``: the
    tank of the parameters, "open" fluid or the "half-space" (Operator); ``symmetry``: the class
    of a centred plate (Operator); ``verify``: each mode's verified residual (:func:`solve_box`)."""
    _check_boxes(symmetry, boxes)
    boxes = boxes if boxes is not None else beam_boxes(parameters, modes)
    found, certificates, operators, margins = [], [], [], []
    for box in boxes:
        chosen = (resolution.covering if cover else resolution.reaching)(parameters, box.reach)
        operator = next((op for op in operators if op.resolution == chosen), None)
        if operator is None:
            operator = Operator(parameters, chosen, container, symmetry)
            operators.append(operator)
        solution = solve_box(operator, box, estimate, verify)
        found += solution.modes
        certificates.append(solution.certificate)
        margins.append(operator.passivity_margin())
    resolutions = [(resolution.covering if cover else resolution.reaching)(parameters, box.reach) for box in boxes]
    return PlateSolution(sorted(found, key=lambda m: abs(m.omega)), boxes, certificates, resolutions,
                         max((op.unknowns for op in operators), default=0), container, symmetry, tuple(margins))


def lowest(parameters: TankParameters, count: int, resolution: Resolution = Resolution(), estimate: bool = True,
           symmetry: str = "beam", verify: bool = False) -> PlateSolution:
    """The ``count`` lowest modes of the symmetry class by |omega|, fluid or beam, none missing and
    in order: beamgen.tank.solver.tiled's squares from its first reach (the 2-D law of
    tank.solver.first_reach; the 3-D tank holds more modes below a decay rate, so this is ample),
    each certified (and verified: :func:`solve_box`). The series covers the first square's
    corner (Resolution.covering)."""
    reach = first_reach(parameters, count)
    operator = Operator(parameters, resolution.covering(parameters, corner(reach)), "tank", symmetry)
    found = tiled(lambda box: solve_box(operator, box, estimate, verify), count, reach)
    return PlateSolution(found.modes, found.boxes, found.certificates, [operator.resolution] * len(found.boxes),
                         operator.unknowns, "tank", symmetry,
                         (operator.passivity_margin(),) * len(found.boxes))


def summary(solution: PlateSolution) -> str:
    """The certificate in one line of words."""
    r = solution.resolutions[0] if solution.resolutions else Resolution()
    def tank_modes(c: Certificate) -> str:
        plural = "s" if c.n_poles > 1 else ""
        cancelled = (f", the tank modes of the lowest {c.n_poles} wavenumber{plural} cancelled and the next two's "
                     f"counted ({', '.join(str(n) for _, n in c.beyond)})" if c.n_poles else "")
        rest = (f", {c.rest_modes} tank mode{'s' if c.rest_modes > 1 else ''} of the whole terms beyond the "
                "series there (raise n_max and m_max)" if c.rest_modes else "")
        return cancelled + rest

    parts = "; ".join(f"{box.x0:.4g}..{box.x1:.4g} x {box.y0:.4g}..{box.y1:.4g} (series to n {res.n_max}, "
                      f"m {res.m_max}): counted {c.counted}, found {c.found}{tank_modes(c)}"
                      for box, c, res in zip(solution.boxes, solution.certificates, solution.resolutions))
    state = "complete" if solution.certificate_complete else "INCOMPLETE"
    where = {"open": "in open fluid over its bottom", "half-space": "in the half-space under the surface (no bottom)"
             }.get(solution.container, f"in its tank, class {solution.symmetry}")
    margin = solution.passivity_margin
    passive = (f"positive definite (smallest eigenvalue {margin:.1e} of the largest)"
               if margin > 0 else f"NOT SHOWN positive definite (smallest eigenvalue {margin:.1e} of the largest)")
    return (f"plate {where}: {solution.unknowns} unknowns ({r.size} functions along the length x {r.width_size} "
            "across); "
            f"certificate {state} in {len(solution.boxes)} box(es) of omega (rad/s): {parts}"
            f"\npassivity: the series beyond its exact terms, in its steady limit, is {passive}")


__all__ = ["PlateSolution", "beam_boxes", "newton", "error_estimates", "finer", "lowest", "model_in", "solve",
           "solve_box", "summary"]
