"""Certified beam modes of the plate model in boxes off the imaginary axis.

F(omega) = det T(omega) prod_k (1 - omega^2/omega_k^2) (beamgen.tank.model.CoupledModel on the
plate's operator, no tank factors): the compliance's poles omega_k are cancelled, and every other
singularity of T lies on the imaginary axis (the tank's own modes at each wavevector, poloidal
and toroidal, are those of self-adjoint Stokes problems, omega = j s, s > 0; q's branch cut is
there too; the series' tail is linear in omega). So in a box that does not meet that axis F is
analytic, and the argument principle counts its zeros there: the coupled modes. The count is
complete when every zero counted is found (tank.solver's location: contour moments, then Beyn,
then quadrisection).

Boxes that meet the imaginary axis (the fluid's own modes) are refused: there the tank factors
of every (n, m) would have to be cancelled, which this model does not yet do.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from ..mode import on_axes
from ..parameters import ParameterError, TankParameters
from ..roots import Box, batched_newton, find_roots
from ..tank.beam import Compliance
from ..tank.certificate import POLISH, Certificate, CoupledMode, Solution, off_axis
from ..tank.model import CoupledModel
from ..tank.solver import SINGULAR, _located
from .operator import Operator, Resolution

# the error estimate's finer resolution: more functions along and across, more z-modes exactly
FINER_SIZE, FINER_WIDTH, FINER_MODES = 2, 1, 2
# the default boxes of the beam modes: around each in-vacuo frequency omega_k, from LOW to HIGH
# times it in Re omega and from -BELOW to ABOVE times it in Im omega (the lower strip, where no
# passive mode lies, is counted too)
LOW, HIGH, BELOW, ABOVE = 0.3, 1.05, 0.02, 0.5


def finer(resolution: Resolution) -> Resolution:
    """The refined resolution of :func:`error_estimates`."""
    return replace(resolution, size=resolution.size + FINER_SIZE, width_size=resolution.width_size + FINER_WIDTH,
                   m_max=resolution.m_max * FINER_MODES)


def error_estimates(parameters: TankParameters, resolution: Resolution, roots: NDArray[np.complex128],
                    container: str = "tank") -> NDArray[np.float64]:
    """|omega'/omega - 1| per root, omega' the zero of det T at :func:`finer` that Newton reaches
    from omega; inf where it does not converge or moves more than half the distance to another root."""
    roots = np.asarray(roots, dtype=complex)
    if roots.size == 0:
        return np.zeros(0)
    model = CoupledModel(parameters, operator=Operator(parameters, finer(resolution), container), cut=True)
    moved, ok = batched_newton(lambda w, rows: model.log_and_dlog(w)[1], roots, 1e-13, 1e-8, 30)
    gaps = np.abs(roots[:, None] - roots[None, :]) + np.where(np.eye(roots.size, dtype=bool), np.inf, 0)
    near = np.abs(moved - roots) < 0.5 * gaps.min(axis=1)
    return np.where(ok & near, np.abs(moved / roots - 1), np.inf)


def newton(operator: Operator, omega: complex, iterations: int = 40) -> complex:
    """The zero of F that Newton reaches from ``omega``: a mode without its certificate (the
    search's polish, alone). ArithmeticError where it does not converge."""
    model = CoupledModel(operator.parameters, operator=operator, cut=True)
    root, ok = batched_newton(lambda w, rows: model.log_and_dlog(w)[1], np.array([omega], dtype=complex), 1e-13,
                              1e-8, iterations)
    if not ok[0]:
        raise ArithmeticError(f"Newton did not converge from {omega}")
    return complex(root[0])


def beam_boxes(parameters: TankParameters, count: int) -> list[Box]:
    """The default boxes of the ``count`` lowest beam modes, one about each in-vacuo frequency
    (module constants), which the fluid lowers and damps: disjoint, off the imaginary axis."""
    omega = Compliance(parameters, np.zeros(1), count).omega_k
    return [Box(LOW * w, HIGH * w, -BELOW * w, ABOVE * w) for w in omega]


@dataclass(frozen=True)
class PlateSolution:
    """The modes of every box searched, and each box's certificate."""

    modes: list[CoupledMode]
    boxes: list[Box]
    certificates: list[Certificate]
    resolutions: list[Resolution]  # each box's
    unknowns: int
    container: str = "tank"

    @property
    def certificate_complete(self) -> bool:
        return all(c.complete for c in self.certificates)


def solve_box(operator: Operator, box: Box) -> Solution:
    """Every mode of the plate model in ``box`` (off the imaginary axis), with the certificate."""
    if not off_axis(box):
        raise ParameterError(f"model plate searches boxes off the imaginary axis (its beam modes); the box "
                             f"{box.x0:g}..{box.x1:g} rad/s meets it")
    model = CoupledModel(operator.parameters, operator=operator, cut=True)
    member = model.characteristic().at(None)
    search = _located(model, member, box) or find_roots(member, box, polish=POLISH)
    found, uncoupled = [], []
    for root in search.roots:
        ratio = operator.smallest_singular_ratio(root)
        (found if ratio <= SINGULAR else uncoupled).append((root, ratio))
    modes = [CoupledMode(on_axes(root), None, ratio, "beam") for root, ratio in found]
    certificate = Certificate(search.counted, len(found), 0, (), tuple(r for r, _ in uncoupled), len(search.unresolved))
    return Solution(sorted(modes, key=lambda m: abs(m.omega)), certificate)


def solve(parameters: TankParameters, modes: int = 2, resolution: Resolution = Resolution(),
          boxes: list[Box] | None = None, estimate: bool = True, cover: bool = True,
          container: str = "tank") -> PlateSolution:
    """The beam modes in ``boxes`` (default: :func:`beam_boxes` of the ``modes`` lowest), each
    box certified, each mode with its error estimate (``estimate``). ``cover``: the series of
    each box's operator raised to its Stokes layer (Resolution.covering). ``container``: the
    tank of the parameters, or "open" fluid (Operator)."""
    boxes = boxes if boxes is not None else beam_boxes(parameters, modes)
    found, certificates, resolutions, operators = [], [], [], {}
    for box in boxes:
        chosen = resolution.covering(parameters, box.reach) if cover else resolution
        operator = operators.get(chosen) or operators.setdefault(chosen, Operator(parameters, chosen, container))
        solution = solve_box(operator, box)
        if estimate and solution.modes:
            estimates = error_estimates(parameters, chosen, np.array([m.omega for m in solution.modes]), container)
            solution = replace(solution, modes=[replace(m, error_estimate=float(e))
                                                for m, e in zip(solution.modes, estimates)])
        found += solution.modes
        certificates.append(solution.certificate)
        resolutions.append(chosen)
    unknowns = max((op.unknowns for op in operators.values()), default=0)
    return PlateSolution(sorted(found, key=lambda m: abs(m.omega)), boxes, certificates, resolutions, unknowns,
                         container)


def summary(solution: PlateSolution) -> str:
    """The certificate in one line of words."""
    r = solution.resolutions[0] if solution.resolutions else Resolution()
    parts = "; ".join(f"{box.x0:.4g}..{box.x1:.4g} x {box.y0:.4g}..{box.y1:.4g} (series to n {res.n_max}, "
                      f"m {res.m_max}): counted {c.counted}, found {c.found}"
                      for box, c, res in zip(solution.boxes, solution.certificates, solution.resolutions))
    state = "complete" if solution.certificate_complete else "INCOMPLETE"
    where = "in open fluid" if solution.container == "open" else "in its tank"
    return (f"plate {where}: {solution.unknowns} unknowns ({r.size} functions along the length x {r.width_size} "
            "across); "
            f"certificate {state} in {len(solution.boxes)} box(es) of omega (rad/s): {parts}")


__all__ = ["PlateSolution", "beam_boxes", "newton", "error_estimates", "finer", "solve", "solve_box", "summary"]
