"""Runtime evaluation of the tank model's generated frequency matrices.

The characteristic function is D(omega; n) = den(Phi) sin(beta x0) Upsilon det M/immersion, with M
the paper's 8x8 matrix (F.1)-(F.3). D = det(M9) exp(log_scale) where M9 is the generated,
overflow-safe 9x9 matrix. D is entire in omega: the 9x9 form carries none of the poles
of det M (Upsilon = 0, den(Phi) = 0, tan(beta x0) = 0 or infinite), and its Omega^4 = delta^4
and Omega^4 = lambda^4 singularities are removable. Everything works on log D, which stays
finite where D itself would overflow.
"""

from __future__ import annotations

import mpmath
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

    # Beyond this nu beta^2/|omega| the generated fluid column loses digits (the vortical and
    # potential families merge as q -> beta); such points are evaluated by the mpmath twin.
    QUASI_STATIC_RATIO = 100.0
    CHUNK = 4096  # points per block of a large evaluation

    def augmented_matrix(self, omega: ArrayLike, n: ArrayLike) -> NDArray[np.complex128]:
        """M9, shape broadcast(omega, n) + (9, 9)."""
        return self._evaluate("augmented_matrix", omega, n)

    def _evaluate(self, name: str, omega: ArrayLike, n: ArrayLike) -> NDArray[np.complex128]:
        """A generated matrix function, with quasi-static points redone in extended precision:
        about 3 digits are lost per decade of nu beta^2/|omega| beyond 1, so those points get
        20 + 3 log10(ratio) digits."""
        function = getattr(self._module, name)
        omega_b, n_b = np.broadcast_arrays(np.asarray(omega, dtype=complex), np.asarray(n, dtype=float))
        if omega_b.size > self.CHUNK:  # blocks that stay in cache: about 1.4x faster on 1e5 points
            w, k = omega_b.ravel(), n_b.ravel()
            # a single n stays a scalar, so that everything of n alone is computed once per block
            scalar_n = np.ndim(n) == 0
            first = function(w[:self.CHUNK], n if scalar_n else k[:self.CHUNK], *self._arguments)
            values = np.empty((w.size,) + first.shape[1:], dtype=complex)
            values[:self.CHUNK] = first
            for i in range(self.CHUNK, w.size, self.CHUNK):
                function(w[i:i + self.CHUNK], n if scalar_n else k[i:i + self.CHUNK], *self._arguments,
                         out=values[i:i + self.CHUNK])
            values = values.reshape(omega_b.shape + first.shape[1:])
        else:
            values = function(omega, n, *self._arguments)
        p = self.parameters
        beta = n_b * np.pi / p.tank_width
        with np.errstate(divide="ignore"):
            ratio = p.viscosity / p.rho_fluid * beta**2 / np.abs(omega_b)
        hard = [tuple(i) for i in np.argwhere(np.atleast_1d(ratio > self.QUASI_STATIC_RATIO))]
        if ratio.ndim == 0:
            hard = [()] if hard else []
        if hard:
            twin = getattr(load("tank_mp"), name)
            for index in hard:
                digits = int(20 + 3 * np.log10(min(ratio[index], 1e30)))
                with mpmath.workdps(digits):
                    exact = twin(mpmath.mpc(omega_b[index]), int(n_b[index]), *self._arguments)
                    values[index] = np.array(exact.tolist(), dtype=complex)
        return values

    def frequency_matrix(self, omega: ArrayLike, n: ArrayLike) -> NDArray[np.complex128]:
        """The paper's M (F.1)-(F.3) in local scaled bases, shape (..., 8, 8)."""
        return self._evaluate("frequency_matrix", omega, n)

    def log_characteristic(self, omega: ArrayLike, n: ArrayLike) -> NDArray[np.complex128]:
        """log D(omega; n) (any branch of the imaginary part)."""
        sign, logabs = np.linalg.slogdet(self.augmented_matrix(omega, n))
        return np.log(sign) + logabs + self._module.log_scale(omega, n, *self._arguments)

    def log_paper_determinant(self, omega: ArrayLike, n: ArrayLike) -> NDArray[np.complex128]:
        """log det M of the paper's matrix in its global bases (F.3)."""
        sign, logabs = np.linalg.slogdet(self.frequency_matrix(omega, n))
        return np.log(sign) + logabs + self._module.paper_log_scale(omega, n, *self._arguments)

    def log_derivative_paper(self, omega: ArrayLike, n: ArrayLike) -> NDArray[np.complex128]:
        """d(log det M)/domega for the paper's 8x8 M, from the generated entry derivatives of
        M9: M = A - c r/d (Schur complement), so dM = dA - (dc r + c dr)/d + c r dd/d^2."""
        M9 = self.augmented_matrix(omega, n)
        dM9 = self._evaluate("augmented_matrix_domega", omega, n)
        A, c, r, d = M9[..., :8, :8], M9[..., :8, 8:], M9[..., 8:, :8], M9[..., 8:, 8:]
        dA, dc, dr, dd = dM9[..., :8, :8], dM9[..., :8, 8:], dM9[..., 8:, :8], dM9[..., 8:, 8:]
        M = A - c @ r / d
        dM = dA - (dc @ r + c @ dr) / d + c @ r * dd / d**2
        return _trace_solve(M, dM) + self._module.paper_log_scale_domega(omega, n, *self._arguments)

    def log_derivative(self, omega: ArrayLike, n: ArrayLike) -> NDArray[np.complex128]:
        """D'/D = tr(M9^{-1} dM9/domega) + d(log_scale)/domega (Jacobi's formula, by LU solve)."""
        M = self.augmented_matrix(omega, n)
        dM = self._evaluate("augmented_matrix_domega", omega, n)
        return _trace_solve(M, dM) + self._module.log_scale_domega(omega, n, *self._arguments)

    def log_vacuum(self, omega: ArrayLike) -> NDArray[np.complex128]:
        """log of the in-vacuo characteristic function: det of M9's beam block M9[:8, :8]
        (conditions (41)-(42) with no fluid load) in the paper's global bases."""
        sign, logabs = np.linalg.slogdet(self.augmented_matrix(omega, 1)[..., :8, :8])
        return np.log(sign) + logabs + self._module.paper_log_scale(omega, 1, *self._arguments)

    def log_derivative_vacuum(self, omega: ArrayLike) -> NDArray[np.complex128]:
        """d/domega of :meth:`log_vacuum`."""
        M = self.augmented_matrix(omega, 1)[..., :8, :8]
        dM = self._evaluate("augmented_matrix_domega", omega, 1)[..., :8, :8]
        return _trace_solve(M, dM) + self._module.paper_log_scale_domega(omega, 1, *self._arguments)

    def log_rigid_tank(self, omega: ArrayLike, n: ArrayLike) -> NDArray[np.complex128]:
        """log det of the 4x4 of the tank with no beam (beamgen.derive.rigid_tank), from its
        overflow-safe scaled form."""
        m, a = self._module, self._arguments
        return np.log(m.rigid_tank_determinant(omega, n, *a)) + m.rigid_tank_log_scale(omega, n, *a)

    def log_derivative_rigid_tank(self, omega: ArrayLike, n: ArrayLike) -> NDArray[np.complex128]:
        """d/domega of :meth:`log_rigid_tank`."""
        m, a = self._module, self._arguments
        return (m.rigid_tank_determinant_domega(omega, n, *a) / m.rigid_tank_determinant(omega, n, *a)
                + m.rigid_tank_log_scale_domega(omega, n, *a))


def _trace_solve(M: NDArray[np.complex128], dM: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """tr(M^{-1} dM) over a stack; an exactly singular M (omega exactly at a root) gives inf."""
    flat_M, flat_dM = M.reshape(-1, *M.shape[-2:]), dM.reshape(-1, *dM.shape[-2:])
    return _trace_solve_flat(flat_M, flat_dM).reshape(M.shape[:-2])


def _trace_solve_flat(M: NDArray[np.complex128], dM: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """One batched solve; where some matrix is singular, halve the stack, so that k singular
    matrices cost about k log(size) small solves rather than one per matrix."""
    try:
        return np.trace(np.linalg.solve(M, dM), axis1=-2, axis2=-1)
    except np.linalg.LinAlgError:
        if M.shape[0] == 1:
            return np.array([np.inf], dtype=complex)
        half = M.shape[0] // 2
        return np.concatenate([_trace_solve_flat(M[:half], dM[:half]), _trace_solve_flat(M[half:], dM[half:])])
