"""The fluid's velocity in a mode of the plate model, on a grid of points of the tank.

At a mode, T(omega) c = 0 (beamgen.plate.operator) and c holds the coefficients of the force
density f_x(y, z) that the plate exerts on the fluid. The velocity anywhere is the tank's
Green's function applied to f (beamgen.derive.plate_green), pair by pair of the series. For the
pair (n, m), with the force's amplitude

    g(s) = (2/L) sin(alpha x0) (eps_m/W) int f(s, z) cos(gamma z) dz,

the poloidal amplitudes U, C answer the force (alpha/k) g along the wavevector and the toroidal
V the force (gamma/k) g across it; then A = (alpha U + gamma V)/k, B = (gamma U - alpha V)/k and

    vx = sum sin(alpha x) cos(gamma z) A(y),  vy = sum cos(alpha x) cos(gamma z) C(y),
    vz = sum cos(alpha x) sin(gamma z) B(y).

The free-space parts' integrals over s are by Gauss-Jacobi with the basis' end exponents (as in
beamgen.tank.flow), the reflections' moments by the operator's product rules. The series stops
at the operator's n_max and m_max (or fewer, given): vx's x-derivative jumps across the plate with
the force, so near it the sums' errors fall like 1/n_max (the 2-D model's, docs/coupled_model.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import special

from ..linalg import null_vector
from ..parameters import ParameterError
from ..tank.basis import CORNER, TIP, basis
from ..tank.flow import NODES, peak
from ..tank.operator import exponential_moments
from . import terms
from .operator import Operator

Array = NDArray[np.complex128]


@dataclass(frozen=True)
class Flow:
    """The velocity of one mode on the grid z by y by x (arrays (len(z), len(y), len(x))),
    scaled so that its component of largest modulus on the grid is 1 where it is largest
    (beamgen.tank.flow.peak)."""

    x: NDArray[np.float64]
    y: NDArray[np.float64]
    z: NDArray[np.float64]
    vx: Array
    vy: Array
    vz: Array


def _reflected(f, kind: str, source: str, moments: Array) -> Array:
    """The coefficients M^-1 S moments of one kind's reflection basis for the forces whose
    moments int BASIS g ds are ``moments`` (pairs, 4): (pairs, the basis' size)."""
    rhs = np.einsum("pre,pe->pr", f(source), moments)
    return np.linalg.solve(f(f"{kind}_matrix"), rhs[..., None])[..., 0]


def amplitudes(operator: Operator, omega: complex, c: Array, heights: NDArray[np.float64], n_max: int, m_max: int,
               nodes: int = NODES) -> tuple[NDArray[np.float64], NDArray[np.float64], Array, Array, Array]:
    """alpha_n and gamma_m of the pairs kept (odd n <= n_max, the basis' m <= m_max, m = 0
    first) and the amplitudes A, B, C of the module docstring at ``heights``: each (modes,
    indices, len(heights))."""
    p, width, size = operator.parameters, operator.width, operator.resolution.size
    module, args, rules = operator.module, p.as_arguments(), operator.planar.rules
    L, W = p.tank_width, p.effective_tank_length
    alpha = np.arange(1, n_max + 1, 2) * math.pi / L
    gamma = np.concatenate([[0.0], width.modes(m_max) * math.pi / W])
    eps = np.where(gamma == 0, 1.0, 2.0)
    # per pair, the coefficients of g on the length basis: (modes, indices, size)
    profile = (eps / W)[:, None, None] * (width.projections(gamma) @ c.reshape(width.size, size))[:, None, :]
    profile = profile * (2 / L * np.sin(alpha * p.position))[None, :, None]
    k = np.hypot(alpha[None, :], gamma[:, None])
    shape = k.shape
    w, flat, coefficients = omega, k.ravel(), profile.reshape(-1, size)
    t, weights = special.roots_jacobi(nodes, CORNER, TIP)
    half = p.immersion / 2
    s = p.tank_depth - p.immersion + (1 + t) * half
    at_nodes = coefficients @ (basis(size, t) * weights * half)  # g(s_j) times its node's weight
    q = np.sqrt(flat**2 + 1j * w / p.kinematic_viscosity)
    E, _ = exponential_moments(rules, q, np.zeros_like(q), terms.steady_moments(rules, flat))
    moments = np.einsum("pei,pi->pe", E, coefficients)  # int BASIS_e g ds: (pairs, 4)
    prepared = module.prepare(w, flat, *args)

    def f(name: str, *extra: NDArray[np.float64]) -> Array:
        """A generated function at every pair: its extra coordinates (rows of one) broadcast
        against the pairs (a column)."""
        if extra:
            return getattr(module, name)(w, flat[:, None], *extra, *args)
        return getattr(module, name)(w, flat, *args, prepared=prepared)

    along, across = alpha[None, :] / k, gamma[:, None] / k
    poloidal = _reflected(f, "poloidal", "poloidal_source_x", moments)
    toroidal = _reflected(f, "toroidal", "toroidal_source", moments)
    Y, S = np.meshgrid(heights, s, indexing="ij")
    out = {}
    for name, reflected, basis_name in (("poloidal_field_x", poloidal, "poloidal_field_basis_x"),
                                        ("poloidal_field_y", poloidal, "poloidal_field_basis_y"),
                                        ("toroidal_field", toroidal, "toroidal_field_basis")):
        rows = f(basis_name, heights[None, :])  # (pairs, heights, basis)
        value = np.einsum("phb,pb->ph", rows, reflected)
        for side, mask in (("above", Y >= S), ("below", Y < S)):
            if mask.any():
                grid = np.zeros((flat.size,) + mask.shape, dtype=complex)
                grid[:, mask] = f(f"{name}_{side}", Y[mask][None, :], S[mask][None, :])
                value += np.einsum("phj,pj->ph", grid, at_nodes)
        out[name] = value.reshape(shape + (heights.size,))
    U = along[..., None] * out["poloidal_field_x"]  # the force along the wavevector is (alpha/k) g
    C = along[..., None] * out["poloidal_field_y"]
    V = across[..., None] * out["toroidal_field"]  # and across it (gamma/k) g
    A = along[..., None] * U + across[..., None] * V
    B = across[..., None] * U - along[..., None] * V
    return alpha, gamma, A, B, C


def flow(operator: Operator, omega: complex, x: ArrayLike, y: ArrayLike, z: ArrayLike, n_max: int | None = None,
         m_max: int | None = None, nodes: int = NODES) -> Flow:
    """vx, vy and vz on the grid ``z`` by ``y`` by ``x`` (m) for the mode at ``omega``, the series
    to ``n_max`` and ``m_max`` (default: the operator's), the force integrated with ``nodes``
    Gauss-Jacobi nodes. ParameterError in open fluid, which has no series."""
    if operator.open:
        raise ParameterError("the plate model's flow is summed over a tank's series; open fluid has none")
    if operator.components != ("x",):
        raise ParameterError("the plate model's flow is summed for f_x alone (a plate centred in x, classes beam "
                             "and odd_z)")
    x, y, z = (np.asarray(v, dtype=float).reshape(-1) for v in (x, y, z))
    c = null_vector(operator.matrix(omega)[0])
    resolution = operator.resolution
    alpha, gamma, A, B, C = amplitudes(operator, omega, c, y, n_max or resolution.n_max,
                                       resolution.m_max if m_max is None else m_max, nodes)
    sx, cx = np.sin(np.outer(x, alpha)), np.cos(np.outer(x, alpha))  # (x, indices)
    sz, cz = np.sin(np.outer(z, gamma)), np.cos(np.outer(z, gamma))  # (z, modes)
    vx = np.einsum("zm,xn,mny->zyx", cz, sx, A)
    vy = np.einsum("zm,xn,mny->zyx", cz, cx, C)
    vz = np.einsum("zm,xn,mny->zyx", sz, cx, B)
    scale = peak(vx, vy, vz)
    return Flow(x, y, z, vx / scale, vy / scale, vz / scale)


__all__ = ["Flow", "amplitudes", "flow"]
