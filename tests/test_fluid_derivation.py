"""The fluid solution (10)-(30) substituted back into its equations and conditions."""

from __future__ import annotations

import mpmath
import pytest
import sympy as sp
from conftest import SEEDS, close, evaluate, random_point

from beamgen.derive import symbols as s
from beamgen.derive import tank


@pytest.fixture(scope="module")
def fluid():
    return tank.fluid()


def laplacian(f):
    return sp.diff(f, s.x, 2) + sp.diff(f, s.y, 2)


def test_potentials_satisfy_their_pdes(fluid):
    """(10) lap(phi) = 0 and (11) lap(psi) + alpha^2 psi = 0, with delta^2 = alpha^2 - beta^2."""
    assert sp.simplify(laplacian(fluid.phi)) == 0
    helmholtz = (laplacian(fluid.psi) + tank.alpha2 * fluid.psi).subs(s.delta, sp.sqrt(tank.alpha2 - tank.beta**2))
    assert sp.simplify(helmholtz) == 0


def test_side_walls_slip(fluid):
    """(6) v.n = vx = 0 at x = 0 and x = L, since beta = n pi/L."""
    vx = fluid.vx.subs(s.beta, s.DERIVED[s.beta])
    assert sp.simplify(vx.subs(s.x, 0)) == 0
    assert sp.simplify(vx.subs(s.x, s.tank_width)) == 0


def test_bottom_no_slip(fluid):
    """(7), (B.2): vx = vy = 0 at y = 0."""
    assert sp.simplify(fluid.vx.subs(s.y, 0)) == 0
    assert sp.simplify(fluid.vy.subs(s.y, 0)) == 0


def test_no_slip_is_paper_B2(fluid):
    """(B.2): delta B - beta C = 0 and lambda D - beta A = 0."""
    B, D = fluid.no_slip[s.B], fluid.no_slip[s.D]
    assert sp.simplify(s.delta * B - tank.beta * s.C) == 0
    assert sp.simplify(tank.lam * D - tank.beta * s.A) == 0


def test_pressure_is_paper_16(fluid):
    """(16): p = eta alpha^2 phi."""
    assert sp.simplify(fluid.pressure - s.viscosity * tank.alpha2 * fluid.phi) == 0


@pytest.mark.parametrize("seed,upper", SEEDS)
def test_free_surface_normal_stress_vanishes(fluid, seed, upper):
    """(B.3) first half: sigma_yy(x, H) = 0 once C = A beta Phi with Phi of (25)."""
    p = random_point(seed, upper) | {s.x: mpmath.mpf("0.3"), s.A: 1}
    value = evaluate(tank.with_Phi(fluid.sigma_yy.subs(s.y, s.tank_depth)), p)
    scale = evaluate(tank.with_Phi(fluid.pressure.subs(s.y, s.tank_depth)), p)
    assert abs(value) <= mpmath.mpf(10) ** -30 * abs(scale)


@pytest.mark.parametrize("seed,upper", SEEDS)
def test_Phi_matches_paper_25(fluid, seed, upper):
    """(25) as printed: Phi = [2 delta sin(delta L) + (2 beta^2 - alpha^2) sin(lambda L)/lambda]
    / [2 beta^2 cos(delta L) - (2 beta^2 - alpha^2) cos(lambda L)], L the fluid depth."""
    b, d, L, a2, lam = tank.beta, s.delta, s.tank_depth, tank.alpha2, tank.lam
    paper = (2 * d * sp.sin(d * L) + (2 * b**2 - a2) * sp.sin(lam * L) / lam) / (
        2 * b**2 * sp.cos(d * L) - (2 * b**2 - a2) * sp.cos(lam * L))
    p = random_point(seed, upper)
    assert close(evaluate(fluid.Phi, p), evaluate(paper, p))


def test_Phi_is_even_in_delta(fluid):
    """Phi depends on delta through even functions only, so it has no branch cut in omega."""
    assert sp.simplify(fluid.Phi - fluid.Phi.subs(s.delta, -s.delta)) == 0
