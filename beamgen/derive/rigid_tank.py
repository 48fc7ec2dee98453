"""The tank with no beam: the 4x4 matrix of the fluid's boundary conditions.

The reference for the finite-element model's fluid part. psi and phi are the paper's
(14)-(15) with all four amplitudes A, B, C, D; the side walls slip by construction (6).
The rows are no slip at the bottom (7), vx(x, 0) = vy(x, 0) = 0, and the full free-surface
condition (8), sigma_yy(x, H) = sigma_xy(x, H) = 0: with no beam there is nothing to carry
sigma_xy, unlike the paper's (25), which keeps sigma_yy alone.

With delta = j q (q^2 = beta^2 + j omega/nu), cos(delta y) = cosh(q y) and
sin(delta y) = j sinh(q y). The amplitude of sin(delta y) is written B = B'/q, so that every
entry is even in q and the determinant is an entire function of omega.

For numbers, the determinant is expanded into exponentials (beamgen.derive.expform), the
terms that cancel exactly are removed, and it is multiplied by exp(-(q + beta) H): every
exponential left has a real part <= 0 (proved below for Re q >= 0), so it neither
overflows nor loses the small differences of cosh and sinh at large q H, beta H.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from . import symbols as s
from .expform import assemble, bound_violations, exp_terms
from .tank import CORNERS, GROWING, LIMITS, H, beta, potentials_general, stresses, velocity

B_scaled = sp.Symbol("B_scaled")  # B = B_scaled/q
UNKNOWNS = (s.A, B_scaled, s.C, s.D)
SHIFT = (s.q + beta) * H  # log of the largest exponential of the determinant


@cache
def conditions() -> tuple[sp.Expr, ...]:
    """vx(0), vy(0), sigma_yy(H), sigma_xy(H), each divided by its factor in x."""
    psi, phi = potentials_general()
    vx, vy = velocity(psi, phi)
    _, _, syy, sxy = stresses(phi, vx, vy)
    sin_x, cos_x = sp.sin(beta * s.x), sp.cos(beta * s.x)
    raw = (vx.subs(s.y, 0) / sin_x, vy.subs(s.y, 0) / cos_x, syy.subs(s.y, H) / cos_x, sxy.subs(s.y, H) / sin_x)
    return tuple(sp.expand(c.subs(s.B, B_scaled / s.q).subs(s.delta, sp.I * s.q)) for c in raw)


@cache
def matrix() -> sp.Matrix:
    """The 4x4 matrix, rows as in :func:`conditions`, columns A, B', C, D."""
    return sp.Matrix([[sp.diff(c, u) for u in UNKNOWNS] for c in conditions()])


@cache
def characteristic() -> sp.Expr:
    """det(matrix()) exp(-SHIFT) as a sum of bounded exponentials."""
    terms = exp_terms(sp.expand(matrix().det(method="berkowitz")), GROWING)
    for exponent in terms:
        shifted = sp.expand(exponent - SHIFT)
        if bound_violations(shifted, LIMITS, CORNERS):
            raise AssertionError(f"unbounded exponential exp({shifted}) in the rigid tank's determinant")
    return assemble(terms, SHIFT)
