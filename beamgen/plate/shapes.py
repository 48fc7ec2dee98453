"""The beam's deflection in a mode of the plate model.

At a mode, T(omega) c = 0 (beamgen.plate.operator) with c the force density's coefficients,
ordered (a, i): width function a, length function i. The beam, rigid across its width, feels the
load per unit length F(y) = int f dz, which is psi_0's block alone (int psi_a dz = 0 for a >= 1,
beamgen.plate.width), so its deflection is the 2-D model's (beamgen.tank.shapes) of that block.
In the odd_z class no function has a mean, and the classes odd in x have no f_x: the beam is at
rest.
"""

from __future__ import annotations

import numpy as np

from ..linalg import null_vector
from ..tank.shapes import Deflection, beam_deflection
from .operator import Operator


def deflection(operator: Operator, omega: complex, points: int = 201) -> Deflection:
    """u along the beam, tip to clamp, at ``points`` points, for the mode at ``omega``."""
    c = null_vector(operator.matrix(omega)[0])
    size = operator.resolution.size
    if "x" not in operator.components:  # the classes odd in x: f_y and f_z alone, the beam at rest
        return beam_deflection(operator.planar, np.zeros(size, dtype=complex), 1.0, omega, points)
    means = operator.widths["x"].means()
    load = means @ c[operator.part("x")].reshape(means.size, size)  # sum_a c_ai int psi_a dz
    return beam_deflection(operator.planar, load, np.linalg.norm(c), omega, points)


__all__ = ["deflection"]
