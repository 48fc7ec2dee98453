"""The strip model: a cantilever partly immersed in an open body of fluid (Sader 1998).

The wetted segment (free tip to the surface, length ``immersion``) carries the fluid load
per unit length (pi/4) rho omega^2 b^2 Gamma(omega) u (J. E. Sader, J. Appl. Phys. 84, 64
(1998), Eq. 9, written for exp(+j omega t): Gamma here is the complex conjugate of Sader's).
With Gamma frozen, each segment obeys EI u'''' = mass_i omega^2 u, so the wetted segment's
wavenumber is K = wet_ratio * Omega, wet_ratio^4 = 1 + (pi/4) rho b^2 Gamma/mass, and the dry
one's is Omega (34). The 8x8 matrix imposes the free tip (u'' = u''' = 0), continuity of
u, u', u'', u''' at the surface and the clamp (u = u' = 0), in the local scaled bases of the
tank model's beam (beamgen.derive.tank.local_basis), rows of derivative order k divided by
Omega^k. Times exp(log_scale), the determinants of the changes from the paper's bases
(cos, sin, cosh, sinh) to the local ones (the tank model's basis_change_determinant, up to
constants), it is the determinant in the paper's bases, which depends on Omega only through
Omega^4 (Omega -> j Omega maps the bases onto themselves): for fixed Gamma an entire
function of omega, whose zeros are the modes.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import sympy as sp

from . import symbols as s

I = sp.I
T = sp.Symbol("t", real=True)  # local coordinate along a segment
DRY = s.length - s.immersion


def basis(k: sp.Expr, t: sp.Symbol, seg: sp.Expr) -> tuple[sp.Expr, ...]:
    """exp(j k t), exp(-j k (t - seg)), exp(-k t), exp(k (t - seg)) on 0 <= t <= seg."""
    return (sp.exp(I * k * t), sp.exp(-I * k * (t - seg)), sp.exp(-k * t), sp.exp(k * (t - seg)))


@dataclass(frozen=True)
class StripSystem:
    matrix: sp.Matrix  # 8x8; unknowns: wet then dry local coefficients
    wet_row: sp.Matrix  # (1, 8): u(t) on the wetted segment, t from the tip
    dry_row: sp.Matrix  # (1, 8): u(t) on the dry segment, t from the surface
    log_scale: sp.Expr  # log of det(paper bases) - log det(matrix), constants dropped


@cache
def system() -> StripSystem:
    """Rows: continuity k = 0..3 at the surface, the free tip k = 2, 3, the clamp k = 0, 1."""
    wet = basis(s.wet_ratio * s.Omega, T, s.immersion)
    dry = basis(s.Omega, T, DRY)
    M = sp.zeros(8, 8)
    for k in range(4):
        for i in range(4):
            M[k, i] = sp.diff(wet[i], T, k).subs(T, s.immersion) / s.Omega**k
            M[k, 4 + i] = -sp.diff(dry[i], T, k).subs(T, 0) / s.Omega**k
    for row, k in enumerate((2, 3), start=4):
        for i in range(4):
            M[row, i] = sp.diff(wet[i], T, k).subs(T, 0) / s.Omega**k
    for row, k in enumerate((0, 1), start=6):
        for i in range(4):
            M[row, 4 + i] = sp.diff(dry[i], T, k).subs(T, DRY) / s.Omega**k
    wet_row = sp.Matrix([[*wet, 0, 0, 0, 0]])
    dry_row = sp.Matrix([[0, 0, 0, 0, *dry]])
    # det of the basis change of a segment of length l and wavenumber k: (j/4) exp((1 - j) k l)
    log_scale = (1 - I) * s.Omega * (s.wet_ratio * s.immersion + DRY)
    return StripSystem(M, wet_row, dry_row, log_scale)
