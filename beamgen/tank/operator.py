"""The coupled tank model's operator T(omega) on the wetted segment, in a Galerkin basis.

The unknown is the force density F = (F_x, F_y) that the beam exerts on the fluid along its
wetted segment (x = position, tip <= y <= H). Each component is sum_i c_i T_i(t)/sqrt(1 - t^2),
t = 2 (y - tip)/immersion - 1: Chebyshev polynomials with the r^-1/2 of a plate's edge at both
ends. No slip on both faces, tested with the same functions (Galerkin), reads
int K(y, s) F(s) ds = (j omega u(y), 0) with u = -int G_b F_x, so the operator is
T = K + j omega G_b, G_b on the xx block (beamgen.tank.beam).

K_ab(y, s) (velocity a of a force b) is the series over n of the tank's Green's function
(beamgen.derive.tank_green), summed by Kummer's method:
- the steady half-space limit of every term, summed over n >= 1 in closed form (generated
  steady_sum_*), independent of omega. Its log singularity on the diagonal,
  -log|y - s|/(4 pi eta) in the xx and yy blocks (the 2-D Stokeslet), is integrated exactly;
  the rest by Gauss-Chebyshev quadrature;
- the remainder, sum over n <= n_max of the term less its limit (generated direct_* and the
  reflections reflection_*), by the same quadrature.
Blocks whose x-weight sin or cos of beta x0 vanishes to rounding for an index are skipped there
(at the centre: xx keeps the odd n, yy the even n, xy and yx none).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.polynomial import chebyshev
from numpy.typing import NDArray

from ..generated_modules import load
from ..parameters import TankParameters
from .beam import Compliance

COMPONENTS = ("x", "y")
ZERO_WEIGHT = 1e-12  # |w_a w_b| below this: the block's term of that index is zero to rounding
LOG_BLOCKS = ("xx", "yy")  # the blocks whose kernel has the Stokeslet's log on the diagonal

Matrix = NDArray[np.complex128]


@dataclass(frozen=True)
class Resolution:
    """The discretisation: basis functions per force component, quadrature nodes, the largest
    index of the remainder series, and the terms of the cantilever's modal sum."""

    size: int = 8
    points: int = 48
    n_max: int = 200
    beam_modes: int = 30


def log_integrals(size: int) -> NDArray[np.float64]:
    """int int T_i(t) T_j(tau) log|t - tau| dt dtau/(sqrt(1 - t^2) sqrt(1 - tau^2)):
    -pi^2 log 2 for i = j = 0, -pi^2/(2 i) for i = j >= 1, else 0 (from the Chebyshev
    expansion log|t - tau| = -log 2 - sum_k 2 T_k(t) T_k(tau)/k)."""
    return np.diag([-np.pi**2 * np.log(2)] + [-np.pi**2 / (2 * i) for i in range(1, size)])


class Operator:
    """T(omega) and dT/domega for one set of parameters at one resolution."""

    def __init__(self, parameters: TankParameters, resolution: Resolution = Resolution()) -> None:
        self.parameters, self.resolution = parameters, resolution
        p, size, points = parameters, resolution.size, resolution.points
        self._module = load("tank_green")
        self._arguments = p.as_arguments()
        t = np.cos((2 * np.arange(1, points + 1) - 1) * np.pi / (2 * points))  # Gauss-Chebyshev nodes
        half = p.immersion / 2
        self.y = p.tank_depth - p.immersion + (1 + t) * half
        # row i: the quadrature of int phi_i(y) g(y) dy at the nodes
        self._projection = chebyshev.chebvander(t, size - 1).T * (np.pi / points) * half
        Y, S = np.meshgrid(self.y, self.y, indexing="ij")
        self._upper = Y >= S  # the "above" side's formula, continuous onto the diagonal
        self._pairs = {side: (Y[mask][None, :], S[mask][None, :])
                       for side, mask in (("above", self._upper), ("below", ~self._upper))}
        n = np.arange(1, resolution.n_max + 1)
        beta = n * np.pi / p.tank_width
        weight = {"x": np.sin(beta * p.position), "y": np.cos(beta * p.position)}
        self._indices = {}
        for a in COMPONENTS:
            for b in COMPONENTS:
                active = n[np.abs(weight[a] * weight[b]) > ZERO_WEIGHT]
                if active.size:
                    self._indices[a + b] = active.astype(float)
        self._steady = {block: self._steady_block(block) for block in self._indices}
        self._beam = Compliance(p, self.y, resolution.beam_modes)

    @property
    def blocks(self) -> tuple[str, ...]:
        """The blocks with at least one index of nonzero weight."""
        return tuple(self._indices)

    @property
    def module(self):
        """The generated kernel module (generated/tank_green.py)."""
        return self._module

    @property
    def beam_frequencies(self) -> NDArray[np.float64]:
        """omega_k of the compliance's modal sum: the poles it puts in T."""
        return self._beam.omega_k

    def smallest_singular_ratio(self, omega: complex) -> float:
        """sigma_min/sigma_max of T(omega): near rounding at a mode of the coupled model."""
        singular = np.linalg.svd(self.matrix(omega)[0], compute_uv=False)
        return float(singular[-1] / singular[0])

    def _project(self, kernel: Matrix) -> Matrix:
        return self._projection @ kernel @ self._projection.T

    def _both_sides(self, name: str, omega: complex, n: NDArray[np.float64], suffix: str = "") -> Matrix:
        """The generated two-sided function ``name``_above/_below``suffix`` at every node pair
        (the above side's on the diagonal), for each index: shape (len(n), points, points)."""
        out = np.empty((n.size,) + self._upper.shape, dtype=complex)
        for side, mask in (("above", self._upper), ("below", ~self._upper)):
            y, s = self._pairs[side]
            function = getattr(self._module, f"{name}_{side}{suffix}")
            out[:, mask] = function(omega, n[:, None], y, s, *self._arguments)
        return out

    def _steady_block(self, block: str) -> Matrix:
        """The Galerkin matrix of the block's closed-form sum (omega-independent)."""
        p = self.parameters
        # off the diagonal at the nodes; on it, the mean of the two one-sided values a hair away
        # (the sum less its log is continuous there, and the log is integrated exactly)
        h = 1e-7 * p.immersion
        Y, S = np.meshgrid(self.y, self.y, indexing="ij")
        summed = np.zeros(Y.shape, dtype=complex)
        for side, mask, shift in (("above", Y > S, h), ("below", Y < S, -h)):
            function = getattr(self._module, f"steady_sum_{block}_{side}")
            summed[mask] = function(1.0, 1.0, Y[mask], S[mask], *self._arguments)
            summed[np.diag_indices(self.y.size)] += 0.5 * function(1.0, 1.0, self.y + shift, self.y, *self._arguments)
        if block not in LOG_BLOCKS:
            return self._project(summed)
        log = -1 / (4 * np.pi * p.viscosity)
        distance = np.abs(self.y[:, None] - self.y[None, :])
        np.fill_diagonal(distance, h)
        half = p.immersion / 2
        exact = log_integrals(self.resolution.size)
        exact[0, 0] += np.pi**2 * np.log(half)  # log|y - s| = log(immersion/2) + log|t - tau|
        return self._project(summed - log * np.log(distance)) + log * half**2 * exact

    def _remainder(self, block: str, omega: complex) -> tuple[Matrix, Matrix]:
        """sum over the block's indices n <= n_max of (term - steady limit), and its
        omega-derivative, at the node pairs."""
        a, b = block
        m, n, args = self._module, self._indices[block], self._arguments
        direct = self._both_sides(f"direct_{block}", omega, n).sum(axis=0)
        ddirect = self._both_sides(f"direct_{block}", omega, n, "_domega").sum(axis=0)
        M, dM = m.reflection_matrix(omega, n, *args), m.reflection_matrix_domega(omega, n, *args)
        column = (omega, n[:, None], self.y[None, :])
        rhs = getattr(m, f"reflection_rhs_{b}")(*column, *args).transpose(0, 2, 1)  # (n, 4, s)
        drhs = getattr(m, f"reflection_rhs_{b}_domega")(*column, *args).transpose(0, 2, 1)
        row = getattr(m, f"reflection_basis_{a}")(*column, *args)  # (n, y, 4)
        drow = getattr(m, f"reflection_basis_{a}_domega")(*column, *args)
        c = np.linalg.solve(M, rhs)
        dc = np.linalg.solve(M, drhs - dM @ c)
        reflected = np.einsum("nyi,nis->ys", row, c)
        dreflected = np.einsum("nyi,nis->ys", drow, c) + np.einsum("nyi,nis->ys", row, dc)
        return direct + reflected, ddirect + dreflected

    def matrix(self, omega: complex) -> tuple[Matrix, Matrix]:
        """T(omega) and dT/domega, components (x, y) in that order, each ``size`` rows."""
        size = self.resolution.size
        T = np.zeros((2 * size, 2 * size), dtype=complex)
        dT = np.zeros_like(T)
        for block in self._indices:
            rows = slice(0, size) if block[0] == "x" else slice(size, 2 * size)
            cols = slice(0, size) if block[1] == "x" else slice(size, 2 * size)
            kernel, dkernel = self._remainder(block, omega)
            if block == "xx":
                beam, dbeam = self._beam.matrix(omega)
                kernel, dkernel = kernel + beam, dkernel + dbeam
            T[rows, cols] = self._steady[block] + self._project(kernel)
            dT[rows, cols] = self._project(dkernel)
        return T, dT
