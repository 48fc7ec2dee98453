"""The coupled model's T(omega) again, in high precision: an independent check of a root.

beamgen.tank.operator evaluates T in double precision through the fast path of
beamgen.tank.product (a node's mirror image by a division, the nodes near the ends by Taylor
moments) and batched linear algebra. Here every omega-dependent part of T is computed again
in ball arithmetic (Arb, through python-flint) at ``digits`` digits, the coefficients of each
index from the generated mpmath twins (generated/tank_green_mp.py), with a plain exponential
at every node of the product rules and a 4 x 4 solve per index:

- the direct terms: sum_n c_n exp(-q_n r) at the correlation's nodes, against the correlation,
  and the free-space shapes' coefficients against their integrals;
- the reflections: the moments int phi_i exp(-q (y - tip)) and int phi_i exp(-q (H - y)) by
  the end rule, then E^T diag(row) M^-1 S E per index;
- the beam: j omega G_b's modal weights.

The omega-free parts (the steady blocks, the free-space shapes' and the surface images'
integrals, the basis' moments of exp(-beta y), the rules' nodes and weights, the beam's
shapes) are the operator's, taken as exact: this checks the evaluation of the discretised
problem, not the discretisation (beamgen.tank.accuracy estimates that). Each entry of T comes
as a ball that holds the exact value of that evaluation; the residual of a root is
sigma_min/sigma_max of T there.
"""

from __future__ import annotations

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
    """mpmath numbers (a list or an mpmath.matrix) as one row of balls (exact at Arb's precision)."""
    return acb_mat([[acb(v) for v in values]])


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
    parts = operator.parts()
    p, size = operator.parameters, operator.resolution.size
    module = load("tank_green_mp")
    arguments = p.as_arguments()
    with mpmath.workdps(digits + guard), ctx.workdps(digits + guard):
        w = mpmath.mpc(omega)
        j_omega_over_nu = acb(0, 1) * acb(complex(omega)) * arb(p.rho_fluid) / arb(p.viscosity)
        r, from_tip, from_top = ([arb(float(x)) for x in parts[k]] for k in ("r", "from_tip", "from_top"))
        tip = arb(float(parts["tip"]))
        end_basis = _balls(parts["end_basis"])
        correlation = {side: _balls(parts["correlation"][side]) for side in SIDES}
        T = acb_mat(2 * size, 2 * size)
        for block, indices in parts["indices"].items():
            a, b = block
            ns = [int(n) for n in indices]
            inputs = [module.prepare(w, n, *arguments) for n in ns]  # shared by the index's functions

            def coefficients(name: str, k: int):
                return getattr(module, name)(w, ns[k], *arguments, prepared=inputs[k])

            q = [((arb.pi() * n / arb(p.tank_width)) ** 2 + j_omega_over_nu).sqrt() for n in ns]
            value = _balls(parts["steady"][block] + parts["image"][block])
            decays = acb_mat([[(-qn * rk).exp() for rk in r] for qn in q])  # (indices, nodes), both sides'
            for side in SIDES:
                c = _row([coefficients(f"direct_{block}_{side}_stokes", k) for k in range(len(ns))])
                free = _row([x for k in range(len(ns)) for x in coefficients(f"direct_{block}_{side}_free", k)])
                entries = c * decays * correlation[side] + free * _balls(parts["free"][(block, side)])
                for k in range(size * size):
                    value[k // size, k % size] += entries[0, k]
            # the end rule's moments of exp(-q (y - tip)) and exp(-q (H - y)), all indices at once
            up = end_basis * acb_mat([[(-qn * d).exp() for qn in q] for d in from_tip])  # (size, indices)
            down = end_basis * acb_mat([[(-qn * d).exp() for qn in q] for d in from_top])
            steady_moments = parts["beta_moments"][block]
            for k in range(len(ns)):
                bottom = (-q[k] * tip).exp()
                E = acb_mat(4, size)
                for i in range(size):
                    E[0, i], E[1, i] = (acb(float(x)) for x in steady_moments[k, :, i])
                    E[2, i] = bottom * up[i, k]
                    E[3, i] = down[i, k]
                M = acb_mat(coefficients("reflection_matrix", k).tolist())
                row = coefficients(f"reflection_row_{a}", k)
                P = M.solve(acb_mat(coefficients(f"reflection_source_{b}", k).tolist()))
                Q = acb_mat([[acb(row[i]) * P[i, j] for j in range(4)] for i in range(4)])
                value += E.transpose() * Q * E
            if block == "xx":
                shapes = _balls(parts["beam_shapes"])
                W = acb(complex(omega))
                weights = [acb(0, 1) * W / (arb(float(parts["modal_mass"])) * (arb(float(wk)) ** 2 - W**2))
                           for wk in parts["beam_frequencies"]]
                weighted = acb_mat([[shapes[i, m] * wm for m, wm in enumerate(weights)] for i in range(size)])
                value += weighted * shapes.transpose()
            rows = 0 if a == "x" else size
            cols = 0 if b == "x" else size
            for i in range(size):
                for j in range(size):
                    T[rows + i, cols + j] = value[i, j]
        largest = max(abs(T[i, j]).mid() for i in range(2 * size) for j in range(2 * size))
        widest = max(max(T[i, j].real.rad(), T[i, j].imag.rad()) for i in range(2 * size) for j in range(2 * size))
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
    singular values are the moduli of the eigenvalues of the Hermitian [[0, T], [T^H, 0]],
    found by Arb's QR iteration on the balls' midpoints."""
    T = matrix(operator, omega, digits)
    size = T.nrows()
    with ctx.workdps(digits + GUARD_DIGITS[0]):
        H = acb_mat(2 * size, 2 * size)
        for i in range(size):
            for j in range(size):
                H[i, size + j] = T[i, j].mid()
                H[size + j, i] = T[i, j].mid().conjugate()
        values = [abs(e).mid() for e in H.eig(algorithm="approx")]
        return float(min(values) / max(values))
