"""The coupled tank model's operator T(omega) on the wetted segment, in a Galerkin basis.

The unknown is the force density F = (F_x, F_y) that the beam exerts on the fluid along its
wetted segment (x = position, tip <= y <= H). Each component is sum_i c_i phi_i(t),
t = 2 (y - tip)/immersion - 1, phi_i = P_i^(a, b)(t) (1 - t)^a (1 + t)^b (Jacobi polynomials)
with the traction jump's end behaviour: b = -1/2 at the tip (a plate's edge) and
a = lambda - 2 = -0.405388 at the surface, the 90-degree corner between the no-slip beam and
the traction-free surface (lambda the Stokes corner exponent, beamgen.derive.corner).
No slip on both faces, tested with the same functions (Galerkin), reads
int K(y, s) F(s) ds = (j omega u(y), 0) with u = -int G_b F_x, so the operator is
T = K + j omega G_b, G_b on the xx block (beamgen.tank.beam).

K_ab(y, s) (velocity a of a force b) is the series over n of the tank's Green's function
(beamgen.derive.tank_green), summed by Kummer's method:
- the steady half-space limit of every term, summed over n >= 1 in closed form (generated
  steady_sum_*), independent of omega. Its log singularity on the diagonal,
  -log|y - s|/(4 pi eta) in the xx and yy blocks (the 2-D Stokeslet), is integrated by
  QUADPACK's log-weighted rules (:func:`log_integrals`); the rest by Gauss-Jacobi quadrature;
- the remainder, sum over n <= n_max of the term less its limit (generated direct_* and the
  reflections reflection_*), by the same quadrature.
Blocks whose x-weight sin or cos of beta x0 vanishes to rounding for an index are skipped there
(at the centre: xx keeps the odd n, yy the even n, xy and yx none).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache
from types import ModuleType

import numpy as np
from numpy.typing import NDArray
from scipy import integrate, special

from ..generated_modules import load
from ..parameters import TankParameters
from .beam import Compliance

COMPONENTS = ("x", "y")
ZERO_WEIGHT = 1e-12  # |w_a w_b| below this: the block's term of that index is zero to rounding
LOG_BLOCKS = ("xx", "yy")  # the blocks whose kernel has the Stokeslet's log on the diagonal
TIP = -0.5  # the basis' exponent at the tip (t = -1)
# the basis' exponent at the surface (t = 1): lambda - 2, lambda = 1.5946116440568356 the root of
# the 90-degree no-slip/traction-free corner's eigen-equation (beamgen.derive.corner, tested)
CORNER = 1.5946116440568356 - 2
LOG_NODES = 240  # Gauss-Jacobi nodes of the outer integral in log_integrals
# log_integrals is computed once for this many functions and sliced: the default size and the
# 2 more of the error estimate (beamgen.tank.accuracy.FINER_BASIS)
LOG_SIZE = 10
# The layer's thickness over the largest node spacing below which a mode is flagged: at the
# default 64 points the paper's beam mode 1 has 3.7 and lies 0.06% from the FEM, mode 2 has 1.0
# and lies 0.63% off (docs/coupled_model.md, studies/coupled_table1.py)
LAYER_RESOLVED = 3.0
SEPARABLE = 300.0  # Re(q) immersion/2 below this: exp(-q |y - s|) is summed as a product of factors

Matrix = NDArray[np.complex128]
Array = NDArray[np.complex128]


@dataclass(frozen=True)
class Resolution:
    """The discretisation: basis functions per force component, quadrature nodes, the largest
    index of the remainder series, and the terms of the cantilever's modal sum. 64 points keep
    the paper's case passive up to its third beam mode (48 do not: docs/coupled_model.md)."""

    size: int = 8
    points: int = 64
    n_max: int = 200
    beam_modes: int = 30


@cache
def _norms(size: int, a: float, b: float) -> NDArray[np.float64]:
    nodes, weights = special.roots_jacobi(size + 1, a, b)  # exact for degree <= 2 size + 1
    return np.sqrt([np.sum(weights * special.eval_jacobi(i, a, b, nodes) ** 2) for i in range(size)])


def basis(size: int, t: NDArray[np.float64], a: float = CORNER, b: float = TIP) -> NDArray[np.float64]:
    """P_i^(a, b)(t) for i < size, normalised in the weight's inner product: shape
    (size, len(t)). phi_i is this times (1 - t)^a (1 + t)^b."""
    norms = _norms(size, a, b)
    return np.array([special.eval_jacobi(i, a, b, t) / norms[i] for i in range(size)])


def log_integrals(size: int, a: float = CORNER, b: float = TIP) -> NDArray[np.float64]:
    """int int phi_i(t) phi_j(tau) log|t - tau| dt dtau in the basis of :func:`basis`. The
    basis is hierarchical, so this is the leading block of the matrix for more functions: that
    is computed once, for max(size, LOG_SIZE) of them (:func:`_log_integrals`)."""
    return _log_integrals(max(size, LOG_SIZE), a, b)[:size, :size]


@cache
def _log_integrals(size: int, a: float, b: float) -> NDArray[np.float64]:
    """:func:`log_integrals`: the inner integral at the outer rule's nodes by QUADPACK's
    algebraic-logarithmic weights on either side of t, the outer one by Gauss-Jacobi with
    LOG_NODES nodes (the inner integral goes like (1 - t)^(a + 1) at the surface, so the outer
    rule converges only like a power of LOG_NODES: the entries change by about 1e-6 from 160
    to 320 nodes)."""
    nodes, weights = special.roots_jacobi(LOG_NODES, a, b)
    norms = _norms(size, a, b)
    inner = np.empty((size, LOG_NODES))
    for j in range(size):
        # P_j/norm_j by Horner's rule on its monomial coefficients (QUADPACK calls it on one x at
        # a time, where this is 5 times faster than scipy.special.eval_jacobi)
        coefficients = (special.jacobi(j, a, b).coeffs / norms[j]).tolist()

        def p(x: float, coefficients: list[float] = coefficients) -> float:
            value = 0.0
            for c in coefficients:
                value = value * x + c
            return value
        for k, t in enumerate(nodes):
            # [-1, t]: (x + 1)^b log(t - x) is the weight, (1 - x)^a part of the integrand;
            # [t, 1]: (1 - x)^a log(x - t) the weight, (1 + x)^b part of the integrand
            left = integrate.quad(lambda x: p(x) * (1 - x) ** a, -1, t, weight="alg-logb", wvar=(b, 0))[0]
            right = integrate.quad(lambda x: p(x) * (1 + x) ** b, t, 1, weight="alg-loga", wvar=(0, a))[0]
            inner[j, k] = left + right
    L = (basis(size, nodes, a, b) * weights) @ inner.T
    return 0.5 * (L + L.T)


def wavenumbers(parameters: TankParameters, omega: complex, n: NDArray[np.float64]) -> tuple[Array, Array]:
    """q = sqrt(beta_n^2 + j omega/nu) on the principal branch (the generated modules' branch)
    and dq/domega, for the indices ``n``."""
    q = np.sqrt((n * np.pi / parameters.tank_width) ** 2 + 1j * omega / parameters.kinematic_viscosity)
    return q, 1j / (2 * parameters.kinematic_viscosity * q)


def layer_resolution(parameters: TankParameters, points: int, omega: complex) -> float:
    """The Stokes layer's thickness sqrt(2 nu/|omega|) over the largest spacing of the
    ``points`` quadrature nodes on the wetted segment: below LAYER_RESOLVED the kernel's
    exp(-q |y - s|) varies faster than the nodes can follow, and the modes lose accuracy."""
    spacing = float(np.max(np.diff(special.roots_jacobi(points, CORNER, TIP)[0]))) * parameters.immersion / 2
    return math.sqrt(2 * parameters.kinematic_viscosity / abs(omega)) / spacing


class Operator:
    """T(omega) and dT/domega for one set of parameters at one resolution."""

    def __init__(self, parameters: TankParameters, resolution: Resolution = Resolution()) -> None:
        self.parameters, self.resolution = parameters, resolution
        p, size, points = parameters, resolution.size, resolution.points
        self._module = load("tank_green")
        self._arguments = p.as_arguments()
        t, weights = special.roots_jacobi(points, CORNER, TIP)
        half = p.immersion / 2
        self.y = p.tank_depth - p.immersion + (1 + t) * half
        # row i: the quadrature of int phi_i(y) g(y) dy at the nodes
        self._projection = basis(size, t) * weights * half
        self._moments = self._projection.sum(axis=1) / half  # int phi_i dt
        self._Y, self._S = np.meshgrid(self.y, self.y, indexing="ij")  # rows y, columns s
        self._sides = {"above": self._Y >= self._S, "below": self._Y < self._S}  # "above" on the diagonal
        self._distance = np.abs(self._Y - self._S)
        self._middle = p.tank_depth - half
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
        self._shapes = {(block, side): self._projected_shapes(block, side)
                        for block in self._indices for side in self._sides}
        beam = Compliance(p, self.y, resolution.beam_modes)
        self._beam = beam
        self._beam_shapes = self._projection @ beam.shapes.T  # (size, modes)

    @property
    def blocks(self) -> tuple[str, ...]:
        """The blocks with at least one index of nonzero weight."""
        return tuple(self._indices)

    @property
    def module(self) -> ModuleType:
        """The generated kernel module (generated/tank_green.py)."""
        return self._module

    @property
    def beam_frequencies(self) -> NDArray[np.float64]:
        """omega_k of the compliance's modal sum: the poles it puts in T."""
        return self._beam.omega_k

    @property
    def beam_shapes(self) -> Matrix:
        """int phi_i psi_k over the wetted segment: (size, beam modes)."""
        return self._beam_shapes

    def layer_resolution(self, omega: complex) -> float:
        """:func:`layer_resolution` at this operator's parameters and quadrature."""
        return layer_resolution(self.parameters, self.resolution.points, omega)

    def smallest_singular_ratio(self, omega: complex) -> float:
        """sigma_min/sigma_max of T(omega): near rounding at a mode of the coupled model."""
        singular = np.linalg.svd(self.matrix(omega)[0], compute_uv=False)
        return float(singular[-1] / singular[0])

    def _project(self, kernel: Matrix) -> Matrix:
        return self._projection @ kernel @ self._projection.T

    def _projected_shapes(self, block: str, side: str) -> Matrix:
        """The Galerkin matrices of the direct term's shapes on one side, one row per (index,
        shape), the size x size matrix flattened along it. They are free of omega, so they are
        formed once; a coefficient vector times them is the direct term's Galerkin matrix."""
        n = self._indices[block]
        mask = self._sides[side]
        function = getattr(self._module, f"direct_{block}_{side}_shapes")
        values = function(1.0, n[:, None], self._Y[mask][None, :], self._S[mask][None, :], *self._arguments)
        # the shapes are real (polynomials in y, s times exponentials of real multiples of them),
        # so they are projected in real arithmetic
        grid = np.zeros((n.size, values.shape[-1]) + mask.shape)
        grid[:, :, mask] = values.real.transpose(0, 2, 1)
        projected = self._projection @ grid @ self._projection.T
        return projected.reshape(n.size * values.shape[-1], -1)  # rows (n, m), columns (i, j)

    def _steady_block(self, block: str) -> Matrix:
        """The Galerkin matrix of the block's closed-form sum (omega-independent)."""
        p = self.parameters
        # off the diagonal at the nodes; on it, the mean of the two one-sided values a hair away
        # (the sum less its log is continuous there, and the log is integrated exactly)
        h = 1e-7 * p.immersion
        Y, S = self._Y, self._S
        summed = np.zeros(Y.shape, dtype=complex)
        for side, mask, shift in (("above", Y > S, h), ("below", Y < S, -h)):
            function = getattr(self._module, f"steady_sum_{block}_{side}")
            summed[mask] = function(1.0, 1.0, Y[mask], S[mask], *self._arguments)
            summed[np.diag_indices(self.y.size)] += 0.5 * function(1.0, 1.0, self.y + shift, self.y, *self._arguments)
        if block not in LOG_BLOCKS:
            return self._project(summed)
        log = -1 / (4 * np.pi * p.viscosity)
        distance = self._distance.copy()
        np.fill_diagonal(distance, h)
        half = p.immersion / 2
        # log|y - s| = log(immersion/2) + log|t - tau|
        exact = log_integrals(self.resolution.size) + np.log(half) * np.outer(self._moments, self._moments)
        return self._project(summed - log * np.log(distance)) + log * half**2 * exact

    def _stokes(self, block: str, omega: complex, q: Array, dq: Array) -> tuple[Matrix, Matrix]:
        """sum over n of the direct term's c_n exp(-q_n |y - s|) at the node pairs, and its
        omega-derivative. On each side exp(-q |y - s|) factors into exp(-+q (y - m)) and
        exp(+-q (s - m)), m the segment's middle, so the sum over n is one matrix product;
        indices whose factors could overflow are summed on the grid instead."""
        n, args = self._indices[block], self._arguments
        half = self.parameters.immersion / 2
        value = np.zeros(self._distance.shape, dtype=complex)
        slope = np.zeros_like(value)  # sum of c q' exp(-q |r|), which the derivative takes times -|r|
        dvalue = np.zeros_like(value)
        separable = q.real * half < SEPARABLE
        for side, sign in (("above", 1), ("below", -1)):
            mask = self._sides[side]
            c = getattr(self._module, f"direct_{block}_{side}_stokes")(omega, n, *args)
            dc = getattr(self._module, f"direct_{block}_{side}_stokes_domega")(omega, n, *args)
            qs = q[separable][:, None]
            left = np.exp(-sign * qs * (self.y[None, :] - self._middle))
            right = np.exp(sign * qs * (self.y[None, :] - self._middle))
            parts = [left.T @ (w[separable][:, None] * right) for w in (c, dc, c * dq)]
            if not separable.all():  # the rest on the grid
                grid = np.exp(-q[~separable][:, None, None] * self._distance)
                parts = [part + np.einsum("n,nkl->kl", w[~separable], grid) for part, w in zip(parts, (c, dc, c * dq))]
            value[mask], dvalue[mask], slope[mask] = (part[mask] for part in parts)
        return value, dvalue - self._distance * slope

    def _remainder(self, block: str, omega: complex) -> tuple[Matrix, Matrix]:
        """The Galerkin matrix of sum over the block's indices n <= n_max of (term - steady
        limit), and its omega-derivative."""
        a, b = block
        m, n, args = self._module, self._indices[block], self._arguments
        q, dq = wavenumbers(self.parameters, omega, n)
        stokes, dstokes = self._stokes(block, omega, q, dq)
        value, dvalue = self._project(stokes), self._project(dstokes)
        size = self.resolution.size
        for side in self._sides:
            shapes = self._shapes[(block, side)]
            for target, suffix in ((value, ""), (dvalue, "_domega")):
                coefficients = getattr(m, f"direct_{block}_{side}_coefficients{suffix}")(omega, n, *args)
                target += (coefficients.reshape(-1) @ shapes).reshape(size, size)
        M, dM = m.reflection_matrix(omega, n, *args), m.reflection_matrix_domega(omega, n, *args)
        column = (omega, n[:, None], self.y[None, :])
        project = self._projection
        # the rows projected, laid out (i, (n, r)); the right-hand sides (n, r, j)
        rows = [(project @ getattr(m, f"reflection_basis_{a}{d}")(*column, *args)).transpose(1, 0, 2).reshape(size, -1)
                for d in ("", "_domega")]
        rhs = [getattr(m, f"reflection_rhs_{b}{d}")(*column, *args).transpose(0, 2, 1) @ project.T
               for d in ("", "_domega")]
        c = np.linalg.solve(M, rhs[0])
        dc = np.linalg.solve(M, rhs[1] - dM @ c)
        value += rows[0] @ c.reshape(-1, size)
        dvalue += rows[1] @ c.reshape(-1, size) + rows[0] @ dc.reshape(-1, size)
        return value, dvalue

    def matrix(self, omega: complex) -> tuple[Matrix, Matrix]:
        """T(omega) and dT/domega, components (x, y) in that order, each ``size`` rows."""
        size = self.resolution.size
        T = np.zeros((2 * size, 2 * size), dtype=complex)
        dT = np.zeros_like(T)
        for block in self._indices:
            rows = slice(0, size) if block[0] == "x" else slice(size, 2 * size)
            cols = slice(0, size) if block[1] == "x" else slice(size, 2 * size)
            value, dvalue = self._remainder(block, omega)
            if block == "xx":
                weight, dweight = self._beam.weights(omega)
                value = value + (self._beam_shapes * weight) @ self._beam_shapes.T
                dvalue = dvalue + (self._beam_shapes * dweight) @ self._beam_shapes.T
            T[rows, cols] = self._steady[block] + value
            dT[rows, cols] = dvalue
        return T, dT
