"""The tank with no beam: its 4x4 against the boundary conditions, and its modes."""

from __future__ import annotations

import mpmath
import pytest
import sympy as sp
from conftest import SEEDS, close, evaluate, random_point

from beamgen import TankParameters
from beamgen.derive import rigid_tank
from beamgen.derive import symbols as s
from beamgen.derive.tank import H, beta, potentials_general, stresses, velocity
from beamgen.paper.rigid_tank import modes


@pytest.mark.parametrize("seed, upper", SEEDS)
def test_rows_are_the_boundary_conditions(seed, upper):
    """R (A, q B, C, D) = (vx(x,0)/sin(beta x), vy(x,0)/cos(beta x), sigma_yy(x,H)/cos(beta x),
    sigma_xy(x,H)/sin(beta x)), evaluated from (12)-(15) at a random x and random amplitudes:
    eqs (7) and (8) of the paper, both free-surface conditions."""
    point = random_point(seed, upper)
    amplitudes = {s.A: mpmath.mpc(0.3, 1.1), s.B: mpmath.mpc(-0.7, 0.4), s.C: mpmath.mpc(1.3, -0.2),
                  s.D: mpmath.mpc(0.5, 0.9)}
    point = {**point, **amplitudes, s.x: point[s.tank_width] * mpmath.mpf("0.37")}
    psi, phi = potentials_general()
    vx, vy = velocity(psi, phi)
    _, _, syy, sxy = stresses(phi, vx, vy)
    direct = [evaluate(vx.subs(s.y, 0) / sp.sin(beta * s.x), point),
              evaluate(vy.subs(s.y, 0) / sp.cos(beta * s.x), point),
              evaluate(syy.subs(s.y, H) / sp.cos(beta * s.x), point),
              evaluate(sxy.subs(s.y, H) / sp.sin(beta * s.x), point)]
    R = evaluate(rigid_tank.matrix(), point)
    unknowns = mpmath.matrix([point[s.A], point[s.q] * point[s.B], point[s.C], point[s.D]])
    product = R * unknowns
    for k in range(4):
        assert close(product[k], direct[k])


def test_entries_are_even_in_q():
    """With B = B'/q every entry is even in q, so det R is single-valued in omega."""
    R = rigid_tank.matrix()
    assert sp.simplify(R - R.subs(s.q, -s.q)) == sp.zeros(4, 4)


def test_determinant_has_a_double_zero_at_omega_0():
    """det R = c2 omega^2 + O(omega^3), c2 = beta eta^2 (beta^2 H^2 + cosh^2(beta H))/nu^2 != 0,
    which is why beamgen.paper.rigid_tank divides by omega^2."""
    q = sp.sqrt(s.beta**2 + sp.I * s.omega / s.nu)
    det = rigid_tank.matrix().det(method="berkowitz").subs(s.q, q)
    series = sp.series(det, s.omega, 0, 3).removeO()
    assert sp.simplify(series.coeff(s.omega, 0)) == 0
    assert sp.simplify(series.coeff(s.omega, 1)) == 0
    c2 = s.beta * s.viscosity**2 * (s.beta**2 * H**2 + sp.cosh(s.beta * H) ** 2) / s.nu**2
    assert sp.simplify(series.coeff(s.omega, 2) - c2) == 0


@pytest.mark.parametrize("seed, upper", SEEDS)
def test_scaled_determinant_is_the_determinant(seed, upper):
    """characteristic() exp((q + beta) H) = det R at 40 digits: the exponential normal form
    changed no value."""
    point = random_point(seed, upper)
    scaled = evaluate(rigid_tank.characteristic() * sp.exp(rigid_tank.SHIFT), point)
    assert close(scaled, mpmath.det(evaluate(rigid_tank.matrix(), point)))


def test_paper_tank_modes_are_certified_and_purely_damped():
    """The paper's tank with no beam below 40 1/s: every counted root found, each verified at
    30 digits, all purely damped (with these walls the Stokes operator is self-adjoint, so its spectrum is real)."""
    found, counted, total = modes(TankParameters(immersion=0.0), 40.0)
    assert counted == total == len(found) >= 8
    assert all(m.omega.real == 0 and m.omega.imag > 0 for m in found)
    assert max(m.residual for m in found) < 1e-12
