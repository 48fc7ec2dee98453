"""The fluid's flow in a mode of the coupled tank model: stream function and velocity.

At a mode, T(omega) c = 0 (beamgen.tank.operator) and c holds the force density F that the
beam exerts on the fluid along its wetted segment. The velocity at any point of the tank is
the tank's Green's function applied to F (beamgen.derive.tank_green): for each index n the
amplitudes X_n(y), Y_n(y) of a unit force at (position, s), free-space part plus reflections,
integrated over s, and

    vx = sum_n sin(beta_n x) X_n(y),  vy = sum_n cos(beta_n x) Y_n(y),
    psi = -sum_n sin(beta_n x) Y_n(y)/beta_n  (vx = d psi/dy, vy = -d psi/dx).

The reflections' integral over s is by the product rules (Operator.moments); the
free-space part's has its own Gauss-Jacobi rule, finer than the operator's, so that
exp(-beta_n |y - s|) stays resolved up to the last index (not water's exp(-q |y - s|) near the
beam's line). The velocity's x-derivative jumps
across the beam's line with the traction, so the terms fall like n^-2 for the velocity and
n^-3 for psi, and the sums' errors like 1/n_max and 1/n_max^2. On the line itself no slip holds
only to that 1/n_max (docs/coupled_model.md, "The flow").
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import special

from ..linalg import null_vector
from .basis import CORNER, TIP, basis
from .operator import COMPONENTS, ZERO_WEIGHT, Operator

Array = NDArray[np.complex128]
NODES = 512
TIE = 1e-6  # |v| this close to the largest counts as the largest (Flow's scaling)


@dataclass(frozen=True)
class Flow:
    """The flow of one mode on the grid x (columns) by y (rows), scaled so that the velocity
    component of largest modulus on the grid is 1 where it is largest (the first such point
    where mirror points tie)."""

    x: NDArray[np.float64]
    y: NDArray[np.float64]
    psi: Array  # (len(y), len(x))
    vx: Array
    vy: Array


def amplitudes(operator: Operator, omega: complex, c: Array, heights: NDArray[np.float64], n_max: int,
               nodes: int) -> tuple[NDArray[np.float64], Array, Array]:
    """The indices 1..n_max and the amplitudes X_n(y), Y_n(y) at ``heights`` of the force
    density with coefficients ``c``, integrated over the wetted segment by Gauss-Jacobi with
    ``nodes`` nodes: (n, X, Y), X and Y of shape (n_max, len(heights))."""
    p, m, args = operator.parameters, operator.module, operator.parameters.as_arguments()
    n = np.arange(1, n_max + 1, dtype=float)
    beta = n * np.pi / p.tank_width
    weight = {"x": np.sin(beta * p.position), "y": np.cos(beta * p.position)}
    t, w = special.roots_jacobi(nodes, CORNER, TIP)
    half = p.immersion / 2
    s = p.tank_depth - p.immersion + (1 + t) * half
    size = operator.resolution.size
    quadrature = basis(size, t) * w * half  # row i: int phi_i g ds at the nodes
    forces = {"x": c[:size] @ quadrature, "y": c[size:] @ quadrature}
    total = {a: np.zeros((n.size, heights.size), dtype=complex) for a in COMPONENTS}
    Y, S = np.meshgrid(heights, s, indexing="ij")
    for b in COMPONENTS:
        active = np.abs(weight[b]) > ZERO_WEIGHT
        if not active.any():
            continue
        k = n[active]
        M = m.reflection_matrix(omega, k, *args)
        source = getattr(m, f"reflection_source_{b}")(omega, k, *args)  # (n, 4, 4)
        # the right-hand side S int BASIS(s) F_b(s) ds, integrated by the product rules (Operator.moments)
        moments = operator.moments(omega, k) @ c[slice(0, size) if b == "x" else slice(size, 2 * size)]
        reflection = np.linalg.solve(M, np.einsum("nre,ne->nr", source, moments)[:, :, None])[:, :, 0]  # (n, 4)
        for a in COMPONENTS:
            rows = getattr(m, f"field_basis_{a}")(omega, k[:, None], heights[None, :], *args)  # (n, heights, 4)
            part = np.einsum("nhi,ni->nh", rows, reflection)
            for side, mask in (("above", Y >= S), ("below", Y < S)):
                if mask.any():
                    values = getattr(m, f"field_{a}{b}_{side}")(omega, k[:, None], Y[mask][None, :], S[mask][None, :],
                                                                *args)
                    grid = np.zeros((k.size,) + mask.shape, dtype=complex)
                    grid[:, mask] = values
                    part += grid @ forces[b]
            total[a][active] += part
    return n, total["x"], total["y"]


# The flow's series is summed to at least this index by default: T's series stops sooner where
# its rest beyond n_max carries the rest (beamgen.tank.rest), but the flow's has no such rest,
# and its error falls like 1/n_max (the module docstring)
FLOW_INDICES = 200


def flow(operator: Operator, omega: complex, x: ArrayLike, y: ArrayLike, n_max: int | None = None,
         nodes: int = NODES) -> Flow:
    """psi, vx and vy on the grid ``x`` by ``y`` (m) for the mode at ``omega``, the series summed
    to ``n_max`` (default: the operator's resolution.n_max, at least FLOW_INDICES), the force
    integrated with ``nodes`` Gauss-Jacobi nodes."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    p = operator.parameters
    c = null_vector(operator.matrix(omega)[0])
    n, X, Y = amplitudes(operator, omega, c, y, n_max or max(operator.resolution.n_max, FLOW_INDICES), nodes)
    beta = n * np.pi / p.tank_width
    sine, cosine = np.sin(np.outer(beta, x)), np.cos(np.outer(beta, x))  # (n, len(x))
    vx, vy = X.T @ sine, Y.T @ cosine
    psi = -(Y / beta[:, None]).T @ sine
    scale = peak(vx, vy)
    return Flow(x, y, psi / scale, vx / scale, vy / scale)


def peak(*components: Array) -> complex:
    """The velocity component of largest modulus over the grid, taken at the first point (the
    components in turn, each in grid order) within TIE of the largest: a symmetric flow has its
    largest |v| at mirror points, equal to rounding, and the scaling must not pick between them
    by rounding (the flow's sign would then flip from run to run)."""
    values = np.concatenate([v.ravel() for v in components])
    size = np.abs(values)
    return complex(values[np.flatnonzero(size >= (1 - TIE) * size.max())[0]])
