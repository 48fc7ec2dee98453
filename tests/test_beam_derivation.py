"""The beam side: load (31), particular solution (32), matching (36)-(40), M (F.1)-(F.3)."""

from __future__ import annotations

import mpmath
import pytest
import sympy as sp
from conftest import SEEDS, close, evaluate, random_point

from beamgen.derive import symbols as s
from beamgen.derive import tank

b_, d_, a2, lam = tank.beta, s.delta, tank.alpha2, tank.lam
y, Om4 = s.y, s.Omega**4


@pytest.fixture(scope="module")
def beam():
    return tank.beam()


def paper_load_bracket():
    """The brace of (31): beta^2 Phi cos(delta y) - delta sin(delta y)
    - (beta^2 + alpha^2/2) [Phi cos(lambda y) + sin(lambda y)/lambda]."""
    P = b_**2 * s.Phi_ * sp.cos(d_ * y) - d_ * sp.sin(d_ * y)
    Q = s.Phi_ * sp.cos(lam * y) + sp.sin(lam * y) / lam
    return P, Q


def paper_particular():
    """(32) without the homogeneous part, per unit A."""
    P, Q = paper_load_bracket()
    pref = 2 * b_ * s.viscosity * sp.cos(b_ * s.position) / s.EI
    return pref * (-P / (Om4 - d_**4) + (b_**2 + a2 / 2) * Q / (Om4 - lam**4))


def test_load_is_paper_31(beam):
    """(31): sigma_xx(x0, y)/EI = (2 A beta eta cos(beta x0)/EI) {...} (times load_width here)."""
    P, Q = paper_load_bracket()
    paper = 2 * b_ * s.viscosity * sp.cos(b_ * s.position) / s.EI * (P - (b_**2 + a2 / 2) * Q)
    assert sp.simplify(beam.load - s.load_width * paper) == 0


def test_particular_solves_31(beam):
    """u_p'''' - Omega^4 u_p = load: symbolic zero (delta left free, so no branch enters)."""
    residual = sp.diff(beam.particular, y, 4) - Om4 * beam.particular - beam.load
    assert sp.simplify(sp.expand(residual)) == 0


def test_particular_is_paper_32(beam):
    """(32): u_p = (2 A beta eta cos(beta L/2)/EI){[delta sin - beta^2 Phi cos](delta y)/(Omega^4 - delta^4)
    + (beta^2 + alpha^2/2)/(Omega^4 - lambda^4)[Phi cos(lambda y) + sin(lambda y)/lambda]}."""
    assert sp.simplify(sp.expand(beam.particular - s.load_width * paper_particular())) == 0


@pytest.mark.parametrize("seed,upper", SEEDS[:4])
def test_integrals_I_equal_quadrature(beam, seed, upper):
    """(E.2): I_i = int_a^L f_i(Omega y) dy, checked by mpmath quadrature."""
    p = random_point(seed, upper)
    a = evaluate(tank.tip, p)
    H = p[s.tank_depth]
    for f, I in zip(beam.basis, beam.integrals):
        g = sp.lambdify([y, s.Omega], f, "mpmath")
        assert close(evaluate(I, p), mpmath.quad(lambda t: g(t, p[s.Omega]), [a, H]), mpmath.mpf(10) ** -30)


@pytest.mark.parametrize("seed,upper", SEEDS[:4])
def test_Upsilon_equals_quadrature(beam, seed, upper):
    """(37)-(38): sin(beta x0) Upsilon = int_a^L [vx(x0, y) - j omega u_p(y)] dy per unit A."""
    p = random_point(seed, upper) | {s.Phi_: mpmath.mpc("0.7", "-0.2")}
    a = evaluate(tank.tip, p)
    integrand = tank.fluid().vx.subs(s.x, s.position) / s.A - sp.I * s.omega * beam.particular
    names = sorted(p, key=str)
    g = sp.lambdify([y] + names, integrand, "mpmath")
    value = mpmath.quad(lambda t: g(t, *[p[k] for k in names]), [a, p[s.tank_depth]])
    assert close(evaluate(beam.Upsilon, p), value, mpmath.mpf(10) ** -28)


def paper_Lambda():
    """Lambda of (E.1): 2 lambda omega eta/(EI tan(beta L/2)), with the load width made explicit."""
    return 2 * lam * s.omega * s.viscosity * s.load_width / (s.EI * sp.tan(b_ * s.position))


@pytest.mark.parametrize("seed,upper", SEEDS[:4])
def test_Upsilon_is_paper_E1(beam, seed, upper):
    """(E.1): Upsilon = int_a^L {[1 + Lambda/(Omega^4 - delta^4)] P - [Lambda (beta^2 + alpha^2/2)
    /(Omega^4 - lambda^4) + beta^2] Q} dy, P and Q the two brackets of (31)."""
    P, Q = paper_load_bracket()
    L = paper_Lambda()
    integrand = (1 + L / (Om4 - d_**4)) * P - (L * (b_**2 + a2 / 2) / (Om4 - lam**4) + b_**2) * Q
    p = random_point(seed, upper) | {s.Phi_: mpmath.mpc("0.4", "0.9")}
    names = sorted(p, key=str)
    g = sp.lambdify([y] + names, integrand, "mpmath")
    a = evaluate(tank.tip, p)
    paper = mpmath.quad(lambda t: g(t, *[p[k] for k in names]), [a, p[s.tank_depth]])
    ours = evaluate(beam.Upsilon / sp.sin(b_ * s.position), p)
    assert close(ours, paper, mpmath.mpf(10) ** -28)


def paper_U(beam):
    """(40): U(y) = Lambda/Upsilon [(delta sin - beta^2 Phi cos)(delta y)/(Omega^4 - delta^4)
    + (beta^2 + alpha^2/2)/(Omega^4 - lambda^4)(Phi cos(lambda y) + sin(lambda y)/lambda)]."""
    P, Q = paper_load_bracket()
    Upsilon = beam.Upsilon / sp.sin(b_ * s.position)
    return paper_Lambda() / Upsilon * (-P / (Om4 - d_**4) + (b_**2 + a2 / 2) * Q / (Om4 - lam**4))


@pytest.mark.parametrize("seed,upper", SEEDS[:4])
def test_U_is_paper_40(beam, seed, upper):
    """(40) against U derived from (38) and (32)."""
    p = random_point(seed, upper) | {s.Phi_: mpmath.mpc("-0.3", "0.5"), y: mpmath.mpf("0.77")}
    assert close(evaluate(beam.U, p), evaluate(paper_U(beam), p))


@pytest.mark.parametrize("seed,upper", SEEDS[:2])
def test_matrix_rows_are_conditions_41_42(beam, seed, upper):
    """(F.1)-(F.3): rows 1-4 are u1^(k)(L) - u2^(k)(L), rows 5-6 u1'' and u1''' at a, rows 7-8
    u2 and u2' at b, with u1 = sum X_i (f_i + I_i U), u2 = sum X_i f_i and U typed from (40)."""
    f = [sp.cos(s.Omega * y), sp.sin(s.Omega * y), sp.cosh(s.Omega * y), sp.sinh(s.Omega * y)]
    U = paper_U(beam)
    g = [fi + Ii * U for fi, Ii in zip(f, beam.integrals)]
    L, a, b = s.tank_depth, tank.tip, tank.clamp
    rows = [[sp.diff(gi, y, k).subs(y, L) for gi in g] + [-sp.diff(fi, y, k).subs(y, L) for fi in f] for k in range(4)]
    rows += [[sp.diff(gi, y, k).subs(y, a) for gi in g] + [0] * 4 for k in (2, 3)]
    rows += [[0] * 4 + [sp.diff(fi, y, k).subs(y, b) for fi in f] for k in (0, 1)]
    p = random_point(seed, upper) | {s.Phi_: mpmath.mpc("0.2", "0.3")}
    ours = evaluate(beam.matrix, p)
    paper = evaluate(sp.Matrix(rows), p)
    for i in range(8):
        for j in range(8):
            assert close(ours[i, j], paper[i, j]), (i, j)
