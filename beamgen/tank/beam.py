"""The clamped-free cantilever's compliance per unit depth, as a modal sum.

A force density f(y) on the beam gives the deflection u(y) = int G_b(y, s; omega) f(s) ds,
G_b = sum_k psi_k(y) psi_k(s)/(m l (omega_k^2 - omega^2)), with psi_k the clamped-free modes
normalised to int psi_k^2 = l, m = rho_beam thickness and EI = E thickness^3/12 per unit depth
(the 2-D model is per unit depth), and omega_k = (beta_k l)^2 sqrt(EI/m)/l^2. The sum converges
like k^-4 in the compliance.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..cantilever import eigenvalue
from ..parameters import TankParameters
from ..roots import Box

# the default boxes of the beam modes (the plate's search, the tank's identify): around each
# in-vacuo frequency omega_k, from LOW to HIGH times it in Re omega and from -BELOW to ABOVE times
# it in Im omega (the lower strip, where no passive mode lies, is counted too)
LOW, HIGH, BELOW, ABOVE = 0.3, 1.05, 0.02, 0.5


class Compliance:
    """G_b at fixed heights y (from the tank's bottom), with ``modes`` terms of the modal sum."""

    def __init__(self, parameters: TankParameters, y: NDArray[np.float64], modes: int = 30) -> None:
        p = parameters
        lam = np.array([float(eigenvalue(k)) for k in range(1, modes + 1)])
        clamp = p.tank_depth - p.immersion + p.length
        x = lam[:, None] * (clamp - y[None, :]) / p.length  # from the clamp
        # cosh x - sigma sinh x written as ((1 - sigma) e^x + (1 + sigma) e^-x)/2, which does not
        # overflow: 1 - sigma = (sin - cos - e^-lam)/(sinh + sin) is small, like e^-lam
        one_minus_sigma = ((np.sin(lam) - np.cos(lam) - np.exp(-lam)) / (np.sinh(lam) + np.sin(lam)))[:, None]
        sigma = 1 - one_minus_sigma
        self.shapes = 0.5 * (one_minus_sigma * np.exp(x) + (1 + sigma) * np.exp(-x)) - np.cos(x) + sigma * np.sin(x)
        mass, EI = p.rho_beam * p.thickness, p.E * p.thickness**3 / 12
        self.omega_k = (lam / p.length) ** 2 * np.sqrt(EI / mass)
        self.modal_mass = mass * p.length

    def weights(self, omega: complex) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
        """The modal weights of j omega G_b, j omega/(m l (omega_k^2 - omega^2)), so that
        j omega G_b(y, s) = sum_k weight_k psi_k(y) psi_k(s); and their omega-derivatives."""
        gap = self.omega_k**2 - omega**2
        return 1j * omega / (self.modal_mass * gap), 1j * (self.omega_k**2 + omega**2) / (self.modal_mass * gap**2)


def beam_boxes(parameters: TankParameters, count: int) -> list[Box]:
    """The default boxes of the ``count`` lowest beam modes, one about each in-vacuo frequency
    (module constants), which the fluid lowers and damps: disjoint, off the imaginary axis."""
    omega = Compliance(parameters, np.zeros(1), count).omega_k
    return [Box(LOW * w, HIGH * w, -BELOW * w, ABOVE * w) for w in omega]
