"""The plate model's T(omega) again, in ball arithmetic: an independent check of a root.

beamgen.plate.operator evaluates T in double precision, batched over points, z-modes and
x-indices through the 2-D model's fast product rules. Here every omega-dependent part of T is
computed again in Arb (python-flint) at ``digits`` digits, as beamgen.tank.precise does for
the 2-D model, whose pieces it reuses:

- **m = 0**: the 2-D model's fluid blocks (tank.precise.fluid_block) times the width basis'
  means over the tank length;
- **each kept z-mode**: the sum over its x-indices of the poloidal and toroidal terms, the
  coefficients of each wavevector from the generated ball twin (generated/plate_green_arb.py),
  the exponentials of q against the length basis and the reflections E^T Q E
  (tank.precise.exponential_sum), a 4 x 4 and a 2 x 2 solve per wavevector; then the z-mode's
  width factors;
- **the beam**: j omega G_b's modal sum (tank.precise.beam_block) on f_x's mean;
- **the tail**: the whole terms at the grid's wavenumbers below the cut, the steady limit and its
  first-order part above, against the weights of beamgen.plate.tail.

The omega-free parts (the tail's matrices, the width projections, the x-weights and the shares
along and across each wavevector, the integrals of exp(-k |y - s|) and exp(-k y), the rules)
are the operator's, taken as exact: this checks the evaluation of the discretised problem, not
the discretisation (beamgen.plate.solver.error_estimates estimates that).
"""

from __future__ import annotations

import math

import numpy as np
from flint import acb, acb_mat, arb, ctx

from ..tank import precise as planar_precise
from ..tank.precise import VERIFY_DIGITS, PrecisionLost, _balls, check_narrow, guarded, singular_ratio
from . import tail, terms
from .operator import Operator

SIDES = terms.SIDES


def matrix(operator: Operator, omega: complex, digits: int = VERIFY_DIGITS) -> acb_mat:
    """T(omega) as balls at ``digits`` digits, ordered as Operator.matrices: each ball narrower
    than 10**-digits of max |T_ij| (PrecisionLost if no tank.precise.GUARD_DIGITS gives it)."""
    return guarded(lambda guard: _matrix(operator, omega, digits, guard))


def residual(operator: Operator, omega: complex, digits: int = VERIFY_DIGITS) -> float:
    """sigma_min/sigma_max of :func:`matrix` at ``omega`` (tank.precise.singular_ratio)."""
    return singular_ratio(matrix(operator, omega, digits), digits)


def verified_residual(operator: Operator, omega: complex) -> float:
    """:func:`residual`, or NaN (not verified) where the balls stay too wide at every guard."""
    try:
        return residual(operator, omega)
    except PrecisionLost:
        return math.nan


def _add(T: list[list[acb]], rows: slice, columns: slice, value: acb_mat, mirror: bool) -> None:
    """T[rows, columns] += value, and its transpose at [columns, rows] where ``mirror``."""
    for i, r in enumerate(range(rows.start, rows.stop)):
        for j, c in enumerate(range(columns.start, columns.stop)):
            T[r][c] += value[i, j]
            if mirror:
                T[c][r] += value[i, j]


def _kron(Z: np.ndarray, Y: acb_mat) -> acb_mat:
    """Z (a x b, doubles) times Y (i x j, balls) as the (a i) x (b j) matrix of Operator.matrices'
    einsum "ab,ij->aibj"."""
    n, m, size = Z.shape[0], Z.shape[1], Y.nrows()
    out = acb_mat(n * size, m * Y.ncols())
    for a in range(n):
        for b in range(m):
            z = float(Z[a, b])
            if z:
                for i in range(size):
                    for j in range(Y.ncols()):
                        out[a * size + i, b * Y.ncols() + j] = z * Y[i, j]
    return out


def _series(operator: Operator, block: tail.Block, omega: complex, j_omega_over_nu: acb, digits: int,
            guard: int) -> acb_mat:
    """One block's sum over the kept z-modes and x-indices (Operator._modes, then the z-modes'
    width factors), as balls: (its rows, its columns)."""
    parts = operator.parts()
    size = operator.resolution.size
    kernel = terms.POLOIDAL_BLOCK[block.rows, block.columns]
    alpha, gamma, k = parts["alpha"], parts["gamma"], parts["k"]
    out = acb_mat(block.row_width.size * size, block.column_width.size * size)
    for m in range(gamma.size):
        along, across = terms.shares(block.rows, block.columns, alpha, gamma[m])
        along = block.x_weights * along
        across = None if across is None else block.x_weights * across
        kept = [n for n in range(alpha.size) if along[n] or (across is not None and across[n])]
        if kept:
            free = {side: parts["free"][side][m, kept] for side in SIDES}
            value = planar_precise.wavevector_row(operator.planar, terms.systems(operator.half), kernel, omega,
                                                  j_omega_over_nu, [float(k[m, n]) for n in kept], along[kept],
                                                  None if across is None else across[kept], free,
                                                  parts["steady_moments"][m, kept], digits, guard)
            out += _kron(block.mode_pairs[m], value)
    return out


def _tail(operator: Operator, omega: complex, j_omega_over_nu: acb, digits: int, guard: int) -> list[acb_mat]:
    """Each block's tail (Operator._tail_values' rule, tail.series_tail's weights), as balls: the
    whole terms at the grid's wavenumbers below the operator's cut, the steady limit and its
    first-order part (omega-free, exact) times the ball j omega/nu above."""
    parts = operator.parts()
    k, limits, size = parts["grid"], parts["grid_limits"], operator.resolution.size
    near = parts["near"]
    grid_free, grid_moments = parts["grid_integrals"]
    values = {}  # kernel -> per near node, k_j Y(k_j) as balls
    for kind in operator.kinds:
        toroidal = kind == tail.TOROIDAL
        node_values = []
        for j in np.flatnonzero(near):
            free = {side: v[j] for side, v in grid_free.items()}  # (1, size^2): the node as a row
            Y = planar_precise.wavevector_row(operator.planar, terms.systems(operator.half),
                                              "xx" if toroidal else kind, omega, j_omega_over_nu, [float(k[j])],
                                              np.array([0.0 if toroidal else 1.0]),
                                              np.ones(1) if toroidal else None, free, grid_moments[j], digits, guard)
            node_values.append(arb(float(k[j])) * Y)
        values[kind] = node_values
    out = []
    for block, weights in zip(parts["blocks"], parts["tail"]):
        value = acb_mat(block.row_width.size * size, block.column_width.size * size)
        for kind, Z in weights.items():
            Y0, Y1 = limits[kind]
            far = ~near
            value += _balls(Operator._contract(Z[far], Y0[far]))
            value += j_omega_over_nu * _balls(Operator._contract(Z[far], Y1[far]))
            for Zj, Yj in zip(Z[near], values[kind]):
                value += _kron(Zj, Yj)
        out.append(value)
    return out


def _matrix(operator: Operator, omega: complex, digits: int, guard: int) -> acb_mat:
    """:func:`matrix` at Arb's working precision digits + guard."""
    p, parts = operator.parameters, operator.parts()
    N = operator.unknowns
    W, width = p.effective_tank_length, p.width
    w = complex(omega)
    with ctx.workdps(digits + guard):
        j_omega_over_nu = acb(0, 1) * acb(w) * arb(p.rho_fluid) / arb(p.viscosity)
        T = [[acb(0) for _ in range(N)] for _ in range(N)]
        planar = operator.planar
        means = parts["means"]
        for a, mean_a in means.items():  # m = 0: the 2-D model's blocks
            for c, mean_c in means.items():
                if a + c in planar.blocks:
                    value = planar_precise.fluid_block(planar, a + c, w, digits, guard)
                    _add(T, operator.part(a), operator.part(c), _kron(np.outer(mean_a, mean_c) / W, value), False)
        if "x" in operator.components:
            mean = operator.widths["x"].means()
            beam = planar_precise.beam_block(planar, w)
            _add(T, operator.part("x"), operator.part("x"), _kron(np.outer(mean, mean) / width, beam), False)
        if parts["gamma"].size:
            for block in parts["blocks"]:
                _add(T, operator.part(block.rows), operator.part(block.columns),
                     _series(operator, block, w, j_omega_over_nu, digits, guard), block.rows != block.columns)
        for block, value in zip(parts["blocks"], _tail(operator, w, j_omega_over_nu, digits, guard)):
            _add(T, operator.part(block.rows), operator.part(block.columns), value, block.rows != block.columns)
        out = acb_mat(T)
        check_narrow(out, omega, digits, guard)
    return out


__all__ = ["matrix", "residual", "verified_residual"]
