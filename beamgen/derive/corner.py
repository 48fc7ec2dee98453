"""The Stokes corner exponent where the beam crosses the traction-free surface.

Near the corner between a no-slip wall (theta = 0) and a traction-free surface
(theta = pi/2), the stream function of Stokes flow goes like r^lambda f(theta),
f = A cos(lambda theta) + B sin(lambda theta) + C cos((lambda - 2) theta) + D sin((lambda - 2) theta)
(the separable solutions of the biharmonic equation, as in Moffatt's corner-flow analysis,
J. Fluid Mech. 18, 1964). The wall's u_r = u_theta = 0 and the surface's
sigma_rtheta = sigma_thetatheta = 0 make a 4x4 system in (A, B, C, D) whose determinant vanishes
at the admissible lambda; the stresses then go like r^(lambda - 2), so the traction jump that
the coupled model's basis carries goes like r^(lambda - 2) at the surface
(beamgen.tank.operator.CORNER). The pressure is the harmonic r^(lambda - 2) (P1 cos + P2 sin)
((lambda - 2) theta) that satisfies Stokes' momentum equations, solved for here.
"""

from __future__ import annotations

from functools import cache

import mpmath
import sympy as sp

r, theta = sp.symbols("r theta", positive=True)
lam = sp.Symbol("lambda", positive=True)
A, B, C, D, P1, P2 = sp.symbols("A B C D P1 P2")


def _laplacian(g: sp.Expr) -> sp.Expr:
    return sp.diff(r * sp.diff(g, r), r) / r + sp.diff(g, theta, 2) / r**2


@cache
def corner_matrix() -> sp.Matrix:
    """The 4x4 of the wall's and the surface's conditions on (A, B, C, D), scaled by r^(2 - lambda)."""
    f = (A * sp.cos(lam * theta) + B * sp.sin(lam * theta)
         + C * sp.cos((lam - 2) * theta) + D * sp.sin((lam - 2) * theta))
    psi = r**lam * f
    ur, ut = sp.diff(psi, theta) / r, -sp.diff(psi, r)
    # the vector Laplacian in polar components
    lap_r = _laplacian(ur) - ur / r**2 - 2 * sp.diff(ut, theta) / r**2
    lap_t = _laplacian(ut) - ut / r**2 + 2 * sp.diff(ur, theta) / r**2
    p = r ** (lam - 2) * (P1 * sp.cos((lam - 2) * theta) + P2 * sp.sin((lam - 2) * theta))  # pressure/eta
    radial = sp.simplify((sp.diff(p, r) - lap_r) / r ** (lam - 3))
    angular = sp.simplify((sp.diff(p, theta) / r - lap_t) / r ** (lam - 3))
    pressure = sp.solve([radial, angular], [P1, P2], dict=True)
    if len(pressure) != 1:
        raise ArithmeticError("the corner's pressure is not determined by the momentum equations")
    p = p.subs(pressure[0])
    shear = r * sp.diff(ut / r, r) + sp.diff(ur, theta) / r  # sigma_rtheta/eta
    normal = -p + 2 * (sp.diff(ut, theta) / r + ur / r)  # sigma_thetatheta/eta
    rows = [f.subs(theta, 0), sp.diff(f, theta).subs(theta, 0),
            sp.simplify(shear / r ** (lam - 2)).subs(theta, sp.pi / 2),
            sp.simplify(normal / r ** (lam - 2)).subs(theta, sp.pi / 2)]
    return sp.Matrix([[sp.diff(row, c) for c in (A, B, C, D)] for row in rows])


def corner_exponent(digits: int = 30) -> mpmath.mpf:
    """lambda in (1, 2): the smallest nontrivial root of det corner_matrix (1.594611644...)."""
    determinant = sp.lambdify(lam, corner_matrix().det(), "mpmath")
    with mpmath.workdps(digits + 5):
        return +mpmath.findroot(determinant, mpmath.mpf("1.6"))
