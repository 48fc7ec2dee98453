"""The coupled model's T(omega) again, in high precision: an independent check of a root.

beamgen.tank.operator evaluates T in double precision through the fast path of
beamgen.tank.product (a node's mirror image by a division, the nodes near the ends by Taylor
moments) and batched linear algebra. Here every omega-dependent part of T is computed again
in ball arithmetic (Arb, through python-flint) at ``digits`` digits, the coefficients of each
index from the generated mpmath twins (generated/tank_green_mp.py), with an exponential at
every node of the product rules (no mirror image, no Taylor moment) and a 4 x 4 solve per index:

- the direct terms: sum_n c_n exp(-q_n r) at the correlation's nodes, against the correlation,
  and the free-space shapes' coefficients against their integrals;
- the reflections: the moments int phi_i exp(-q (y - tip)) and int phi_i exp(-q (H - y)) by
  the end rule, then E^T diag(row) M^-1 S E per index;
- the beam: j omega G_b's modal weights.

An exponential exp(-q d) below 10**-(working digits) (Re(q) d beyond ``negligible``) is not
computed: it enters as a ball about 0 of radius exp(-Re(q) d0) >= |exp(-q d)|, d0 <= d the
cut, and so does a bottom reflection's row when exp(-q tip) is that small. The balls carry
what is left out; in the paper's case a third of the exponentials are, in water half.

The omega-free parts (the steady blocks, the free-space shapes' and the surface images'
integrals, the basis' moments of exp(-beta y), the rules' nodes and weights, the beam's
shapes) are the operator's, taken as exact: this checks the evaluation of the discretised
problem, not the discretisation (beamgen.tank.accuracy estimates that). Each entry of T comes
as a ball that holds the exact value of that evaluation from the mpmath coefficients, taken as
exact balls (they are correct to mpmath's working precision but carry no bound of their own);
the residual of a root is sigma_min/sigma_max of T there.
"""

from __future__ import annotations

import math
import weakref
from dataclasses import dataclass

import mpmath
import numpy as np
from flint import acb, acb_mat, arb, ctx

from ..generated_modules import load
from .operator import SIDES, Operator

# Arb's working precision above ``digits``, tried in turn until every ball of T is narrower than
# 10**-digits of max |T_ij|: the sums of a mode near the imaginary axis cancel about ten digits
GUARD_DIGITS = (12, 30, 60)


class PrecisionLost(ArithmeticError):
    """An entry of T came out as a ball wider than ``digits`` allow."""


def _balls(values: np.ndarray) -> acb_mat:
    """A 2-d array of doubles as a matrix of exact balls (every double is representable)."""
    if np.iscomplexobj(values):
        return acb_mat([[acb(float(z.real), float(z.imag)) for z in row] for row in values])
    return acb_mat([[acb(float(x)) for x in row] for row in values])


def _row(values) -> acb_mat:
    """mpmath numbers (a list or an mpmath.matrix) as one row of balls of radius 0."""
    return acb_mat([[acb(v) for v in values]])


@dataclass(frozen=True)
class _Exact:
    """An operator's omega-free parts as exact balls, made once per operator: every double is
    a ball of radius 0, valid at any working precision."""

    parts: dict
    distances: dict  # "r", "from_tip", "from_top": (the doubles, their balls)
    tip: arb
    end_basis: acb_mat
    end_basis_sums: list  # sum_j |end_basis_ij| per function i: a bound on each moment (|exp| <= 1)
    correlation: dict
    free: dict
    fixed: dict  # per block: the steady block plus the surface image
    beta_moments: dict  # per block: per index, the two rows of moments of exp(-beta y), exp(-beta (H - y))
    beam_shapes: acb_mat
    beam_frequencies: list
    modal_mass: arb

    @classmethod
    def of(cls, operator: Operator) -> _Exact:
        kept = _EXACT.get(operator)
        if kept is None:
            parts = operator.parts()
            distances = {k: (np.asarray(parts[k], dtype=float), [arb(float(x)) for x in parts[k]])
                         for k in ("r", "from_tip", "from_top")}
            kept = cls(parts, distances, arb(float(parts["tip"])), _balls(parts["end_basis"]),
                       [arb(float(s)) for s in np.abs(parts["end_basis"]).sum(axis=1) * (1 + 1e-12)],
                       {side: _balls(parts["correlation"][side]) for side in SIDES},
                       {key: _balls(value) for key, value in parts["free"].items()},
                       {block: _balls(parts["steady"][block] + parts["image"][block]) for block in parts["indices"]},
                       {block: [[[acb(float(x)) for x in row] for row in moments[k]] for k in range(len(moments))]
                        for block, moments in parts["beta_moments"].items()},
                       _balls(parts["beam_shapes"]), [arb(float(w)) for w in parts["beam_frequencies"]],
                       arb(float(parts["modal_mass"])))
            _EXACT[operator] = kept
        return kept


_EXACT: weakref.WeakKeyDictionary[Operator, _Exact] = weakref.WeakKeyDictionary()


def _small(bound: arb) -> acb:
    """A complex ball about 0 that holds every z with |z| <= ``bound``."""
    radius = arb(0, bound.upper())
    return acb(radius, radius)


def _negligible(working_digits: int) -> float:
    """Re(q) d beyond which exp(-q d) is below 10**-working_digits: left to a ball (:func:`_decays`)."""
    return working_digits * math.log(10)


def _decays(q: list[acb], distances: tuple[np.ndarray, list], negligible: float) -> acb_mat:
    """exp(-q_n d_k), index by row and distance by column; where Re(q_n) d_k > ``negligible``,
    the ball about 0 of radius exp(-Re(q_n) cut) (|exp(-q d)| = exp(-Re(q) d) falls with d)."""
    values, balls = distances
    rows = []
    for qn in q:
        real, rate = float(qn.real.mid()), -qn
        cut = negligible / real if real > 0 else math.inf
        tiny = _small((-qn.real * arb(cut)).exp()) if math.isfinite(cut) else None
        rows.append([(rate * b).exp() if d <= cut else tiny for d, b in zip(values, balls)])
    return acb_mat(rows)


def _exponentials(q: list[acb], distances: tuple[np.ndarray, list], digits: int, guard: int) -> acb_mat:
    """:func:`_decays` at digits + guard // 2 digits, its cut at the full working precision's.
    Half the guard digits serve: the sums that cancel are the coefficients' and the 4 x 4
    solves', not these (at the first guard, 36 digits, two limbs in place of three, cost 0.84 of
    42 on Table 1's 24 modes, every ball still within the bound); the bound on T's balls checks it."""
    with ctx.workdps(digits + guard // 2):
        return _decays(q, distances, _negligible(digits + guard))


def matrix(operator: Operator, omega: complex, digits: int = 30) -> acb_mat:
    """T(omega) as balls at ``digits`` digits, components (x, y) as in Operator.matrix: each
    ball narrower than 10**-digits of max |T_ij| (PrecisionLost if no GUARD_DIGITS gives it)."""
    for guard in GUARD_DIGITS:
        try:
            return _matrix(operator, omega, digits, guard)
        except PrecisionLost as lost:
            error = lost
    raise error


def _matrix(operator: Operator, omega: complex, digits: int, guard: int) -> acb_mat:
    """:func:`matrix` at Arb's and mpmath's working precision digits + guard."""
    exact = _Exact.of(operator)
    parts = exact.parts
    p, size = operator.parameters, operator.resolution.size
    module = load("tank_green_mp")
    arguments = p.as_arguments()
    negligible = _negligible(digits + guard)
    with mpmath.workdps(digits + guard), ctx.workdps(digits + guard):
        w = mpmath.mpc(omega)
        j_omega_over_nu = acb(0, 1) * acb(complex(omega)) * arb(p.rho_fluid) / arb(p.viscosity)
        T = acb_mat(2 * size, 2 * size)
        for block, indices in parts["indices"].items():
            a, b = block
            ns = [int(n) for n in indices]
            inputs = [module.prepare(w, n, *arguments) for n in ns]  # shared by the index's functions

            def coefficients(name: str, k: int):
                return getattr(module, name)(w, ns[k], *arguments, prepared=inputs[k])

            q = [((arb.pi() * n / arb(p.tank_width)) ** 2 + j_omega_over_nu).sqrt() for n in ns]
            value = exact.fixed[block]
            decays = _exponentials(q, exact.distances["r"], digits, guard)  # (indices, nodes), both sides'
            for side in SIDES:
                c = _row([coefficients(f"direct_{block}_{side}_stokes", k) for k in range(len(ns))])
                free = _row([x for k in range(len(ns)) for x in coefficients(f"direct_{block}_{side}_free", k)])
                entries = c * decays * exact.correlation[side] + free * exact.free[(block, side)]
                value = value + acb_mat(size, size, entries.entries())
            # the end rule's moments of exp(-q (y - tip)) for the indices whose bottom reflection
            # exp(-q tip) is not negligible, and of exp(-q (H - y)) for all, all indices at once
            bottoms = [(-qn * exact.tip).exp() for qn in q]
            felt = [k for k, qn in enumerate(q) if float(qn.real.mid()) * float(parts["tip"]) <= negligible]
            up = (exact.end_basis * _exponentials([q[k] for k in felt], exact.distances["from_tip"], digits,
                                                  guard).transpose()
                  if felt else None)  # (size, felt indices)
            down = exact.end_basis * _exponentials(q, exact.distances["from_top"], digits, guard).transpose()
            column = {k: i for i, k in enumerate(felt)}
            for k in range(len(ns)):
                E = acb_mat(4, size)
                for i in range(size):
                    E[0, i], E[1, i] = exact.beta_moments[block][k][0][i], exact.beta_moments[block][k][1][i]
                    E[2, i] = (bottoms[k] * up[i, column[k]] if k in column
                               else _small(bottoms[k].abs_upper() * exact.end_basis_sums[i]))
                    E[3, i] = down[i, k]
                M = acb_mat(coefficients("reflection_matrix", k).tolist())
                row = coefficients(f"reflection_row_{a}", k)
                P = M.solve(acb_mat(coefficients(f"reflection_source_{b}", k).tolist()))
                Q = acb_mat([[acb(row[i]) * P[i, j] for j in range(4)] for i in range(4)])
                value += E.transpose() * Q * E
            if block == "xx":
                W = acb(complex(omega))
                weights = [acb(0, 1) * W / (exact.modal_mass * (wk ** 2 - W**2)) for wk in exact.beam_frequencies]
                shapes = exact.beam_shapes
                weighted = acb_mat([[shapes[i, m] * wm for m, wm in enumerate(weights)] for i in range(size)])
                value += weighted * shapes.transpose()
            rows = 0 if a == "x" else size
            cols = 0 if b == "x" else size
            for i in range(size):
                for j in range(size):
                    T[rows + i, cols + j] = value[i, j]
        entries = T.entries()
        largest = max(abs(e).mid() for e in entries)
        widest = max(max(e.real.rad(), e.imag.rad()) for e in entries)
        if widest > largest * arb(10) ** -digits:
            raise PrecisionLost(f"T at omega = {omega}: a ball of radius {float(widest):.3g} against "
                                f"max |T_ij| = {float(largest):.3g} at {digits + guard} digits")
    return T


def as_mpmath(T: acb_mat) -> mpmath.matrix:
    """The balls' midpoints as an mpmath matrix, exactly (mpmath's working precision aside)."""
    out = mpmath.matrix(T.nrows(), T.ncols())
    for i in range(T.nrows()):
        for j in range(T.ncols()):
            entry = T[i, j]
            out[i, j] = mpmath.mpc(*(mpmath.mpf(tuple(int(x) for x in part.mid().man_exp()))
                                     for part in (entry.real, entry.imag)))
    return out


def residual(operator: Operator, omega: complex, digits: int = 30) -> float:
    """sigma_min/sigma_max of :func:`matrix` at ``omega``: at a mode, the distance to a
    singular T in units of its size, computed without the double-precision fast path. The
    squared singular values are the eigenvalues of the Hermitian T^H T of the balls' midpoints,
    found by Arb's QR iteration at digits + GUARD_DIGITS[0] digits: a ratio is resolved down to
    about 10**-((digits + GUARD_DIGITS[0])/2 - 3)."""
    T = matrix(operator, omega, digits)
    size = T.nrows()
    with ctx.workdps(digits + GUARD_DIGITS[0]):
        mid = acb_mat(size, size, [e.mid() for e in T.entries()])
        values = [abs(e.real).mid() for e in (mid.conjugate().transpose() * mid).eig(algorithm="approx")]
        return float((min(values) / max(values)).sqrt())
