"""The beam's deflection in a mode of the coupled tank model.

At a mode, T(omega) c = 0 (beamgen.tank.operator) and c holds the force density's coefficients,
F = (F_x, F_y). The deflection is u = -int G_b F_x (the operator's compliance, beamgen.tank.beam):
with b_k = int psi_k F_x over the wetted segment,

    u(y) = -sum_k psi_k(y) b_k/(m l (omega_k^2 - omega^2)),

which holds on the dry part of the beam too, up to the clamp.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..linalg import null_vector
from .beam import Compliance
from .operator import Operator

AT_REST = 1e-6  # |c_x|/|c| below this: the mode leaves the beam at rest (F_x vanishes)


@dataclass(frozen=True)
class Deflection:
    s: NDArray[np.float64]  # distance from the tip (m), 0 to the beam's length
    u: NDArray[np.complex128]  # the largest |u| is 1; zero where the beam is at rest
    at_rest: bool  # T's null vector has no F_x to AT_REST


def deflection(operator: Operator, omega: complex, points: int = 201) -> Deflection:
    """u along the beam, tip to clamp, at ``points`` points, for the mode at ``omega``."""
    c = null_vector(operator.matrix(omega)[0])
    return beam_deflection(operator, c[:operator.resolution.size], np.linalg.norm(c), omega, points)


def beam_deflection(operator: Operator, force_x: NDArray[np.complex128], norm: float, omega: complex,
                    points: int) -> Deflection:
    """u of the module docstring from the coefficients ``force_x`` of the wetted load per unit
    length (on the operator's Jacobi functions along the length), at rest where they are below
    AT_REST of ``norm`` (that of the whole null vector)."""
    p = operator.parameters
    s = np.linspace(0.0, p.length, points)
    if np.linalg.norm(force_x) <= AT_REST * norm:
        return Deflection(s, np.zeros(points, dtype=complex), True)
    beam = Compliance(p, p.tank_depth - p.immersion + s, operator.resolution.beam_modes)
    projections = force_x @ operator.beam_shapes  # b_k
    u = -(projections / (beam.modal_mass * (beam.omega_k**2 - omega**2))) @ beam.shapes
    return Deflection(s, u / u[np.argmax(np.abs(u))], False)
