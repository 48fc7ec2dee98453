"""Runtime evaluation of the tank model's generated frequency matrices.

The characteristic function is D(omega; n) = den(Phi) sin(beta x0) Upsilon det M/immersion, with M
the paper's 8x8 matrix (F.1)-(F.3). D = det(M9) exp(log_scale) where M9 is the generated,
overflow-safe 9x9 matrix. D is entire in omega: the 9x9 form carries none of the poles
of det M (Upsilon = 0, den(Phi) = 0, tan(beta x0) = 0 or infinite), and its Omega^4 = delta^4
and Omega^4 = lambda^4 singularities are removable. Everything works on log D, which stays
finite where D itself would overflow.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .generated_modules import load
from .parameters import TankParameters


class TankModel:
    """The generated tank model bound to one set of parameters."""

    def __init__(self, parameters: TankParameters | None = None) -> None:
        self.parameters = parameters or TankParameters()
        self._module = load("tank")
        self._arguments = self.parameters.as_arguments()

    def augmented_matrix(self, omega: ArrayLike, n: ArrayLike) -> NDArray[np.complex128]:
        """M9, shape broadcast(omega, n) + (9, 9)."""
        return self._module.augmented_matrix(omega, n, *self._arguments)

    def frequency_matrix(self, omega: ArrayLike, n: ArrayLike) -> NDArray[np.complex128]:
        """The paper's M (F.1)-(F.3) in local scaled bases, shape (..., 8, 8)."""
        return self._module.frequency_matrix(omega, n, *self._arguments)

    def log_characteristic(self, omega: ArrayLike, n: ArrayLike) -> NDArray[np.complex128]:
        """log D(omega; n) (any branch of the imaginary part)."""
        sign, logabs = np.linalg.slogdet(self.augmented_matrix(omega, n))
        return np.log(sign) + logabs + self._module.log_scale(omega, n, *self._arguments)

    def log_paper_determinant(self, omega: ArrayLike, n: ArrayLike) -> NDArray[np.complex128]:
        """log det M of the paper's matrix in its global bases (F.3)."""
        sign, logabs = np.linalg.slogdet(self.frequency_matrix(omega, n))
        return np.log(sign) + logabs + self._module.paper_log_scale(omega, n, *self._arguments)

    def log_derivative(self, omega: ArrayLike, n: ArrayLike) -> NDArray[np.complex128]:
        """D'/D = tr(M9^{-1} dM9/domega) + d(log_scale)/domega (Jacobi's formula, by LU solve)."""
        M = self.augmented_matrix(omega, n)
        dM = self._module.augmented_matrix_domega(omega, n, *self._arguments)
        trace = np.trace(np.linalg.solve(M, dM), axis1=-2, axis2=-1)
        return trace + self._module.log_scale_domega(omega, n, *self._arguments)

    def log_vacuum(self, omega: ArrayLike) -> NDArray[np.complex128]:
        """log of the in-vacuo characteristic function: det of M9's beam block M9[:8, :8]
        (conditions (41)-(42) with no fluid load) in the paper's global bases."""
        sign, logabs = np.linalg.slogdet(self.augmented_matrix(omega, 1)[..., :8, :8])
        return np.log(sign) + logabs + self._module.paper_log_scale(omega, 1, *self._arguments)

    def log_derivative_vacuum(self, omega: ArrayLike) -> NDArray[np.complex128]:
        """d/domega of :meth:`log_vacuum`."""
        M = self.augmented_matrix(omega, 1)[..., :8, :8]
        dM = self._module.augmented_matrix_domega(omega, 1, *self._arguments)[..., :8, :8]
        trace = np.trace(np.linalg.solve(M, dM), axis1=-2, axis2=-1)
        return trace + self._module.paper_log_scale_domega(omega, 1, *self._arguments)
