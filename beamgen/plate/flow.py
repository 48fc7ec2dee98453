"""The fluid's velocity in a mode of the plate model, on a grid of points of the tank.

At a mode, T(omega) c = 0 (beamgen.plate.operator) and c holds the coefficients of the force
density f that the plate exerts on the fluid, each component of its class. The velocity anywhere
is the tank's Green's function applied to f (beamgen.derive.plate_green), pair by pair of the
series. For the pair (n, m) each component's amplitude is

    g_c(s) = (eps_n/L) f_c(alpha x0) (eps_m/W) int f_c(s, z) Proj_c(gamma z) dz

(beamgen.plate.operator's weights). The horizontal ones put (alpha, gamma)/k of themselves along
the wavevector and (gamma, -alpha)/k across it, g_y is vertical: the poloidal amplitudes U, C
answer the force along it and g_y, the toroidal V the force across it. Then
A = (alpha U + gamma V)/k, B = (gamma U - alpha V)/k and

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
from ..tank.basis import CORNER, TIP, basis
from ..tank.flow import NODES, peak
from ..tank.rules import exponential_moments
from . import terms
from .operator import Operator, x_factors, x_indices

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


def pairs(operator: Operator, n_max: int, m_max: int) -> tuple[NDArray[np.float64], NDArray[np.float64],
                                                                  dict[str, NDArray[np.float64]]]:
    """alpha and gamma of the pairs kept, and each component's factor on its force amplitude,
    (modes, indices). In a tank: the class's n <= n_max and m <= m_max (m = 0 first), the factor
    (eps_n/L) f_c(alpha x0) (eps_m/W). In open fluid: the exact region's nodes (n_max and m_max
    unused), the factor 1 (the weights and the phases in x enter where the field is summed, :func:`flow`)."""
    p = operator.parameters
    if operator.open:
        parts = operator.parts()
        alpha, gamma = parts["alpha"], parts["gamma"]
        return alpha, gamma, {name: np.ones((gamma.size, alpha.size)) for name in operator.components}
    L, W = p.tank_width, p.effective_tank_length
    n = x_indices(operator.components, n_max)
    alpha = n * math.pi / L
    gamma = np.concatenate([[0.0], np.unique(np.concatenate([w.modes(m_max) for w in operator.widths.values()]))
                            * math.pi / W])
    scale = (np.where(gamma == 0, 1.0, 2.0) / W)[:, None] * np.where(n == 0, 1.0, 2.0) / L
    return alpha, gamma, {name: scale * x_factors(name, alpha, p.position) for name in operator.components}


def amplitudes(operator: Operator, omega: complex, c: Array, heights: NDArray[np.float64], n_max: int, m_max: int,
               nodes: int = NODES) -> tuple[NDArray[np.float64], NDArray[np.float64], Array, Array, Array]:
    """alpha and gamma of the pairs kept (:func:`pairs`) and the amplitudes A, B, C of the module
    docstring at ``heights``: each (modes, indices, len(heights)), zero for the pair k = 0 (a
    uniform vertical force moves nothing)."""
    p, size = operator.parameters, operator.resolution.size
    module, args, rules = operator.module, p.as_arguments(), operator.planar.rules
    alpha, gamma, factors = pairs(operator, n_max, m_max)
    k = np.hypot(alpha[None, :], gamma[:, None])  # (modes, indices)
    live = k > 0
    h = {"x": alpha[None, :] / np.where(live, k, 1), "z": gamma[:, None] / np.where(live, k, 1)}  # along
    t = {"x": h["z"], "z": -h["x"]}  # across the wavevector
    # per pair and component, the force's amplitude on the length basis: (modes, indices, size)
    forces = {}
    for name in operator.components:
        width = operator.widths[name]
        coefficients = width.projections(gamma) @ c[operator.part(name)].reshape(width.size, size)  # (modes, size)
        forces[name] = factors[name][..., None] * coefficients[:, None, :]
    zero = np.zeros(k.shape + (size,), dtype=complex)
    along = sum((h[c_][..., None] * forces[c_] for c_ in forces if c_ != "y"), zero)
    across = sum((t[c_][..., None] * forces[c_] for c_ in forces if c_ != "y"), zero)
    vertical = forces.get("y", zero)
    flat = k[live]
    w = omega
    t_nodes, weights = special.roots_jacobi(nodes, CORNER, TIP)
    half = p.immersion / 2
    s = p.tank_depth - p.immersion + (1 + t_nodes) * half
    quadrature = basis(size, t_nodes) * weights * half  # int phi_i g ds at the nodes
    q = np.sqrt(flat**2 + 1j * w / p.kinematic_viscosity)
    E, _ = exponential_moments(rules, q, np.zeros_like(q), terms.steady_moments(rules, flat))
    prepared = module.prepare(w, flat, *args)

    def f(name: str, *extra: NDArray[np.float64]) -> Array:
        """A generated function at every live pair: its extra coordinates (rows of one)
        broadcast against the pairs (a column)."""
        if extra:
            return getattr(module, name)(w, flat[:, None], *extra, *args)
        return getattr(module, name)(w, flat, *args, prepared=prepared)

    def moments(force: Array) -> Array:  # int BASIS_e g ds: (pairs, 4)
        return np.einsum("pei,pi->pe", E, force[live])

    poloidal, toroidal = terms.systems(operator.half)  # the tank's bottom, or none

    def solved(kind: str, rhs: Array) -> Array:  # M^-1 rhs, the reflection basis' coefficients
        return np.linalg.solve(f(f"{kind}_matrix"), rhs[..., None])[..., 0]

    rhs = np.einsum("pre,pe->pr", f(f"{poloidal}_source_x"), moments(along))
    rhs += np.einsum("pre,pe->pr", f(f"{poloidal}_source_y"), moments(vertical))
    reflected = {"poloidal": solved(poloidal, rhs),
                 "toroidal": solved(toroidal, np.einsum("pre,pe->pr", f(f"{toroidal}_source"), moments(across)))}
    nodes_of = {"x": along[live] @ quadrature, "y": vertical[live] @ quadrature, "t": across[live] @ quadrature}
    Y, S = np.meshgrid(heights, s, indexing="ij")

    def amplitude(basis_name: str, kind: str, parts: tuple[tuple[str, str], ...]) -> Array:
        """One amplitude at the heights: the reflections' and the free-space parts of the
        forces ``parts`` (generated function, force), (modes, indices, heights)."""
        value = np.einsum("phb,pb->ph", f(basis_name, heights[None, :]), reflected[kind])
        for name, force in parts:
            for side, mask in (("above", Y >= S), ("below", Y < S)):
                if mask.any():
                    grid = np.zeros((flat.size,) + mask.shape, dtype=complex)
                    grid[:, mask] = f(f"{name}_{side}", Y[mask][None, :], S[mask][None, :])
                    value += np.einsum("phj,pj->ph", grid, nodes_of[force])
        out = np.zeros(k.shape + (heights.size,), dtype=complex)
        out[live] = value
        return out

    U = amplitude("poloidal_field_basis_x", "poloidal", (("poloidal_field_xx", "x"), ("poloidal_field_xy", "y")))
    C = amplitude("poloidal_field_basis_y", "poloidal", (("poloidal_field_yx", "x"), ("poloidal_field_yy", "y")))
    V = amplitude("toroidal_field_basis", "toroidal", (("toroidal_field", "t"),))
    A = h["x"][..., None] * U + t["x"][..., None] * V
    B = h["z"][..., None] * U + t["z"][..., None] * V
    return alpha, gamma, A, B, C


def flow(operator: Operator, omega: complex, x: ArrayLike, y: ArrayLike, z: ArrayLike, n_max: int | None = None,
         m_max: int | None = None, nodes: int = NODES) -> Flow:
    """vx, vy and vz on the grid ``z`` by ``y`` by ``x`` (m) for the mode at ``omega``, the series
    to ``n_max`` and ``m_max`` (default: the operator's), the force integrated with ``nodes``
    Gauss-Jacobi nodes. In open fluid the series is the wavevector integral over the operator's
    exact region, x and z measured as in a tank (the plate at position and z_position):

        vx = (1/pi^2) int int cos(alpha xi) cos(gamma zeta) A,  vy = -(1/pi^2) int int sin(alpha xi) cos(gamma zeta) C,
        vz = -(1/pi^2) int int sin(alpha xi) sin(gamma zeta) B,

    xi = x - position, zeta = z - z_position: the tank's series as the walls recede (its
    sin(alpha x) sin(alpha x0) (2/L) tends to cos(alpha xi) dalpha/pi, and so on)."""
    x, y, z = (np.asarray(v, dtype=float).reshape(-1) for v in (x, y, z))
    c = null_vector(operator.matrix(omega)[0])
    resolution = operator.resolution
    alpha, gamma, A, B, C = amplitudes(operator, omega, c, y, n_max or resolution.n_max,
                                       resolution.m_max if m_max is None else m_max, nodes)
    if operator.open:
        p = operator.parameters
        along, across = (w / math.pi for w in operator.open_weights)
        xi, zeta = np.outer(x - p.position, alpha), np.outer(z - p.effective_z_position, gamma)
        sx, cx = -np.sin(xi) * along, np.cos(xi) * along
        sz, cz = np.sin(zeta) * across, np.cos(zeta) * across
        vx = np.einsum("zm,xn,mny->zyx", cz, cx, A)
        vy = np.einsum("zm,xn,mny->zyx", cz, sx, C)
        vz = np.einsum("zm,xn,mny->zyx", sz, sx, B)
    else:
        sx, cx = np.sin(np.outer(x, alpha)), np.cos(np.outer(x, alpha))  # (x, indices)
        sz, cz = np.sin(np.outer(z, gamma)), np.cos(np.outer(z, gamma))  # (z, modes)
        vx = np.einsum("zm,xn,mny->zyx", cz, sx, A)
        vy = np.einsum("zm,xn,mny->zyx", cz, cx, C)
        vz = np.einsum("zm,xn,mny->zyx", sz, cx, B)
    scale = peak(vx, vy, vz)
    return Flow(x, y, z, vx / scale, vy / scale, vz / scale)


__all__ = ["Flow", "amplitudes", "flow", "pairs"]
