"""The 2-D model's product rules on its wetted segment, which the plate model shares.

:class:`Rules` holds what an operator fixes by its basis size, its quadrature and the wetted
segment alone (free of omega, of the fluid and of the series): the quadrature's nodes and the
projection on the basis, and the graded product rules of beamgen.tank.product sliced to the
basis and scaled to the segment. The functions integrate the series' exponentials
exp(-q |y - s|), exp(-q (y - tip)) and exp(-q (H - y)) against the basis on them: the Stokes
part against the basis' correlation (:func:`stokes_part`) and the reflections through the
basis' moments (:func:`exponential_moments`, :func:`reflected_sum`). beamgen.tank.operator
sums its series by index with them, and beamgen.plate.terms by wavevector.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
from numpy.typing import NDArray
from scipy import special

from . import product
from .basis import CORNER, TIP, basis

SIDES = ("above", "below")
# the basis' correlation is computed once for this many functions and sliced: the default size
# and the 2 more of the error estimate (beamgen.tank.accuracy.FINER_BASIS)
LOG_SIZE = 14
# Rules.per_index keeps this many tables (a few megabytes each in water's longest series),
# computed this many indices at a time
KEPT_TABLES = 16
INDEX_CHUNK = 64

Matrix = NDArray[np.complex128]
Array = NDArray[np.complex128]


def real_product(values: Array, matrix: NDArray[np.float64]) -> Array:
    """values @ matrix for a real ``matrix``, as one real product of the stacked real and
    imaginary parts (numpy would otherwise copy the matrix to complex at every call)."""
    stacked = np.concatenate([values.real, values.imag]) @ matrix
    return stacked[:len(values)] + 1j * stacked[len(values):]


def _end_operators(rule: product.EndRule, size: int, immersion: float, tip: float, end_basis: NDArray[np.float64],
                   from_top: NDArray[np.float64]) -> product.Mirrored:
    """The end rule as a product.Mirrored over its distinct distances d to the nearer end
    (the two halves share every panel but the last), whose four groups of ``size`` columns
    are int phi_i(y) g(y) dy for g = exp(-q (y - tip)), y exp(-q (y - tip)),
    exp(-q (H - y)) and (H - y) exp(-q (H - y)), y the height above the bottom (the last
    two's q-derivatives)."""
    half_nodes = rule.tip_nodes
    distances, index = np.unique(rule.near * immersion / 2, return_inverse=True)
    B = end_basis
    up = np.concatenate([B, B * (tip + rule.from_tip * immersion / 2)]).T  # (nodes, 2 size)
    down = np.concatenate([B, B * from_top]).T
    X, Y = np.zeros((distances.size, 4 * size)), np.zeros((distances.size, 4 * size))
    # on the tip's half the near distance is y - tip; on the surface's, H - y
    np.add.at(X, index[:half_nodes], np.concatenate([up[:half_nodes], np.zeros_like(up[:half_nodes])], axis=1))
    np.add.at(Y, index[:half_nodes], np.concatenate([np.zeros_like(down[:half_nodes]), down[:half_nodes]], axis=1))
    np.add.at(Y, index[half_nodes:], np.concatenate([up[half_nodes:], np.zeros_like(up[half_nodes:])], axis=1))
    np.add.at(X, index[half_nodes:], np.concatenate([np.zeros_like(down[half_nodes:]), down[half_nodes:]], axis=1))
    return product.Mirrored(distances, immersion, X, Y)


@dataclass(frozen=True, eq=False)
class Rules:
    """The parts of an operator fixed by the basis size, the quadrature and the wetted
    segment alone (free of omega, of the fluid and of the series): the nodes y of the smooth
    part's quadrature and its projection onto the basis, and the product rules
    (beamgen.tank.product) sliced to the basis and scaled to the segment. A sweep over the
    fluid's properties builds them once (:meth:`of` keeps the last four: a solve's resolution
    and its error estimate's finer one, each with its tables of a few to some 40 megabytes)."""

    y: NDArray[np.float64]  # the quadrature's nodes, heights above the bottom
    projection: NDArray[np.float64]  # row i: the quadrature of int phi_i(y) g(y) dy at the nodes
    means: NDArray[np.float64]  # int phi_i dt
    distance: NDArray[np.float64]  # |y - s| between the nodes, rows y, columns s
    tip: float  # the tip's height above the bottom
    end_basis: NDArray[np.float64]  # row i: int phi_i(y) g(y) dy at the end rule's nodes
    from_top: NDArray[np.float64]  # H - y at the end rule's nodes
    from_tip: NDArray[np.float64]  # y - tip at the end rule's nodes
    ends: product.Mirrored  # the end rule's exponentials (_end_operators)
    r: NDArray[np.float64]  # |y - s| at the correlation's nodes
    correlation: dict[str, NDArray[np.float64]]  # per side, C_ij(r) flattened along (i, j)
    separation: product.Mirrored  # the Stokes part's sum over the correlation and its r-weighted twin
    tables: dict = field(default_factory=dict)  # per_index's tables, and beamgen.tank.rest's

    def per_index(self, key: tuple, n: NDArray[np.float64], compute: Callable[[NDArray[np.float64]], Array]) -> Array:
        """compute(n) for indices ``n`` (1, 2, ..., ascending), taken from a table of
        compute(1..N) kept under ``key`` and extended when a larger index is asked for: the
        series' omega- and fluid-free rows, which a sweep's operators share. The table is
        computed INDEX_CHUNK indices at a time, always the same chunks, so that its values (to
        the last bit) do not depend on which operators asked before."""
        last = int(n[-1]) if n.size else 0
        table = self.tables.get(key)
        have = 0 if table is None else table.shape[0]
        if have < last:
            if table is None and len(self.tables) >= KEPT_TABLES:
                self.tables.clear()
            chunks = [compute(np.arange(start + 1.0, start + INDEX_CHUNK + 1))
                      for start in range(have, last, INDEX_CHUNK)]
            table = self.tables[key] = np.concatenate(([] if table is None else [table]) + chunks)
        return table[n.astype(int) - 1]

    @staticmethod
    @lru_cache(maxsize=4)
    def of(size: int, points: int, immersion: float, tank_depth: float) -> Rules:
        t, weights = special.roots_jacobi(points, CORNER, TIP)
        half = immersion / 2
        tip = tank_depth - immersion
        y = tip + (1 + t) * half
        projection = basis(size, t) * weights * half
        Y, S = np.meshgrid(y, y, indexing="ij")
        rule = product.end_rule(CORNER, TIP)
        end_basis = basis(size, rule.t) * rule.w * half
        from_top, from_tip = rule.from_top * half, rule.from_tip * half
        correlation = product.correlation(max(size, LOG_SIZE), CORNER, TIP)  # sliced: the basis is hierarchical
        r = correlation.rho * half
        above = correlation.values[:, :size, :size] * (correlation.w * half**2)[:, None, None]
        # rows i of y, columns j of s: above (y > s) is C_ij(r); below (y < s) its transpose
        sides = {"above": above.reshape(r.size, -1), "below": above.transpose(0, 2, 1).reshape(r.size, -1)}
        # the Stokes part's sum over the correlation, and its r-weighted twin (the q-derivative),
        # at the rule's first half of nodes and their mirror images immersion - r
        near, C = correlation.near.size, sides["above"]
        weighted = C * r[:, None]
        X, Z = (np.concatenate([C[rows], weighted[rows]], axis=1) for rows in (slice(0, near), slice(near, None)))
        return Rules(y, projection, projection.sum(axis=1) / half, np.abs(Y - S), tip, end_basis, from_top,
                      from_tip, _end_operators(rule, size, immersion, tip, end_basis, from_top), r, sides,
                      product.Mirrored(r[:near], immersion, X, Z))


def stokes_part(rules: Rules, coefficients: dict[str, tuple[Array, Array]], q: Array, dq: Array,
                size: int, exponentials: tuple | None = None) -> tuple[Matrix, Matrix]:
    """The Galerkin matrix of sum_n c_n exp(-q_n |y - s|), c_n given per side of the source
    (``coefficients``: side -> (c, dc/domega), each like ``q``, (points, indices)), integrated
    against the basis' correlation (beamgen.tank.product), and its omega-derivative:
    (points, size, size). Below the source the correlation is the transpose of above's.
    ``exponentials``: rules.separation.exponentials(q.ravel()), where several sums share q."""
    separation = rules.separation
    points = q.shape[0]
    G, key = exponentials or separation.exponentials(q.ravel())
    rows = []
    for side in SIDES:
        c, dc = coefficients[side]
        rows += [c, dc, -c * dq]
    # three rows per side against the correlation and its r-weighted twin: c_n (the value),
    # dc_n/domega, and -c_n dq_n/domega (for the twin: d exp(-q r)/dq = -r exp(-q r))
    summed = np.stack(rows, axis=1) @ G.reshape(q.shape + (-1,))  # (points, 6, nodes' columns)
    stokes = real_product(summed.reshape(6 * points, -1), separation.matrix(key)).reshape(points, 6, -1)
    cells = size * size
    value = np.zeros((points, size, size), dtype=complex)
    dvalue = np.zeros_like(value)
    for k, side in enumerate(SIDES):
        part = [stokes[:, 3 * k, :cells], stokes[:, 3 * k + 1, :cells] + stokes[:, 3 * k + 2, cells:]]
        if side == "below":
            part = [p.reshape(points, size, size).transpose(0, 2, 1).reshape(points, -1) for p in part]
        value += part[0].reshape(points, size, size)
        dvalue += part[1].reshape(points, size, size)
    return value, dvalue


def exponential_moments(rules: Rules, q: Array, dq: Array, steady: Array) -> tuple[Array, Array]:
    """BASIS(y) = exp(-beta y), exp(-beta (H - y)), exp(-q y), exp(-q (H - y)) against the
    basis, int phi_i(y) BASIS_e(y) dy, by the end rule: q.shape + (4, size), and its
    omega-derivative; ``steady`` holds the first two (Operator._steady_moments)."""
    ends = rules.ends
    G, key = ends.exponentials(q.ravel())
    parts = real_product(G, ends.matrix(key)).reshape(q.shape + (4, -1))
    up, height, down, depth = (parts[..., j, :] for j in range(4))
    bottom = np.exp(-q * rules.tip)[..., None]
    E = np.concatenate([np.broadcast_to(steady, q.shape + steady.shape[-2:]),
                        np.stack([bottom * up, down], axis=-2)], axis=-2)
    dE = np.zeros_like(E)
    dE[..., 2, :] = -dq[..., None] * bottom * height
    dE[..., 3, :] = -dq[..., None] * depth
    return E, dE


def reflection_weights(row: tuple[Array, Array], matrix: tuple[Array, Array],
                       source: tuple[Array, Array]) -> tuple[Array, Array]:
    """Q = diag(row) M^-1 S and its omega-derivative, from the row (..., 4), M and S
    (..., 4, 4), each with its derivative: the reflections' weights on the basis' moments."""
    (R, dR), (M, dM), (S, dS) = (row[0][..., None], row[1][..., None]), matrix, source
    P = np.linalg.solve(M, S)
    dP = np.linalg.solve(M, dS - dM @ P)
    return R * P, dR * P + R * dP


def reflected_sum(E: Array, dE: Array, Q: Array, dQ: Array) -> tuple[Matrix, Matrix]:
    """sum_n E^T Q E per point, and its omega-derivative, from the reflection basis' moments E
    (points, indices, 4, size) and the weights Q (points, indices, 4, 4) of
    :func:`reflection_weights`: the Galerkin matrix of the reflections, (points, size, size)."""
    QE = Q @ E
    return _pairs(E, QE), _pairs(dE, QE) + _pairs(E, Q @ dE + dQ @ E)


def _pairs(A: Array, B: Array) -> Matrix:
    """sum over n and e of A[p, n, e, i] B[p, n, e, j]: one batched product over the stacked
    (n, e), where einsum's path search cost more than the sum at a few points."""
    points = A.shape[0]
    return np.swapaxes(A.reshape(points, -1, A.shape[-1]), 1, 2) @ B.reshape(points, -1, B.shape[-1])
