"""The plate model's kernel (beamgen.derive.plate_green), proved by back-substitution: the
double-series ansatz resolved along and across the horizontal wavevector gives the 2-D model's
equations at beta = k and a scalar toroidal equation; the toroidal Green's function solves it
with its conditions and is symmetric; the generated poloidal blocks are the 2-D kernel's terms
without their weights."""

from __future__ import annotations

import random

import mpmath
import numpy as np
import sympy as sp

from beamgen.derive import plate_green as pg
from beamgen.derive import tank_green as g
from beamgen.generated_modules import load
from beamgen.parameters import TankParameters

U, V, C, P = (sp.Function(name)(g.y) for name in ("U", "V", "C", "P"))


def _resolved(expr: sp.Expr) -> sp.Expr:
    amplitudes = pg.resolved(U, V)
    return sp.expand(expr.subs({pg.A: amplitudes[pg.A], pg.B: amplitudes[pg.B], pg.C: C, pg.P: P}).doit())


def test_the_wavevector_resolution_gives_the_2d_equations_and_a_scalar_one():
    """Along the wavevector: the 2-D x-momentum, continuity and surface shear at beta = k; across
    it: eta (q^2 V - V'') and V' alone (no pressure, no C); y-momentum and sigma_yy unchanged."""
    r = pg.momentum_residuals()
    a, c = pg.alpha, pg.gamma
    k = sp.sqrt(a**2 + c**2)
    eta, q = g.eta, g.q
    along = _resolved((a * r.x_momentum + c * r.z_momentum) / k)
    assert sp.simplify(along - (eta * q**2 * U - eta * sp.diff(U, g.y, 2) - k * P)) == 0
    across = _resolved((c * r.x_momentum - a * r.z_momentum) / k)
    assert sp.simplify(across - (eta * q**2 * V - eta * sp.diff(V, g.y, 2))) == 0
    assert sp.simplify(_resolved(r.continuity) - (k * U + sp.diff(C, g.y))) == 0
    assert sp.simplify(_resolved((a * r.shear_x + c * r.shear_z) / k) - (sp.diff(U, g.y) - k * C)) == 0
    assert sp.simplify(_resolved((c * r.shear_x - a * r.shear_z) / k) - sp.diff(V, g.y)) == 0
    # the 2-D model's x-momentum and continuity, for comparison (tank_green.equations' forms)
    e = g.equations()
    two_d = sp.expand(g.eta * g.k2 * e.X - g.eta * (sp.diff(e.X, g.y, 2) - g.beta**2 * e.X))
    assert sp.simplify(two_d - (eta * q**2 * e.X - eta * sp.diff(e.X, g.y, 2))) == 0


def test_a_force_along_x_splits_into_the_two_problems():
    """A force fx along x drives U with (alpha/k) fx and V with (gamma/k) fx: the residuals of
    the resolved equations carry those shares."""
    fx = sp.Symbol("fx")
    r = pg.momentum_residuals(fx=fx)
    a, c = pg.alpha, pg.gamma
    k = sp.sqrt(a**2 + c**2)
    along = _resolved((a * r.x_momentum + c * r.z_momentum) / k)
    across = _resolved((c * r.x_momentum - a * r.z_momentum) / k)
    assert sp.simplify(along.coeff(fx) + a / k) == 0 and sp.simplify(across.coeff(fx) + c / k) == 0


def test_forces_along_z_and_y_split_as_the_operator_takes_them():
    """A force fz along z drives U with (gamma/k) fz and V with -(alpha/k) fz; a force fy along y
    enters the y-momentum alone, as the 2-D model's vertical force at beta = k (neither U's nor
    V's equation holds it)."""
    fz, fy = sp.Symbol("fz"), sp.Symbol("fy")
    r = pg.momentum_residuals(fz=fz, fy=fy)
    a, c = pg.alpha, pg.gamma
    k = sp.sqrt(a**2 + c**2)
    along = _resolved((a * r.x_momentum + c * r.z_momentum) / k)
    across = _resolved((c * r.x_momentum - a * r.z_momentum) / k)
    assert sp.simplify(along.coeff(fz) + c / k) == 0 and sp.simplify(across.coeff(fz) - a / k) == 0
    assert along.coeff(fy) == 0 and across.coeff(fy) == 0
    assert sp.simplify(_resolved(r.y_momentum).coeff(fy) + 1) == 0


def test_toroidal_free_space_part_has_a_unit_jump():
    """eta (f'' - q^2 f) = 0 on both sides; f continuous, eta f' jumps by -1 at the source."""
    below, above = pg.toroidal_free_side(-1), pg.toroidal_free_side(1)
    assert all(sp.simplify(pg.toroidal_operator(side)) == 0 for side in (below, above))
    assert all(sp.simplify(pg.toroidal_operator(b)) == 0 for b in pg.TOROIDAL_BASIS)
    assert sp.simplify((above - below).subs(g.y, g.source)) == 0
    assert sp.simplify(g.eta * (sp.diff(above, g.y) - sp.diff(below, g.y)).subs(g.y, g.source)) == -1


def _toroidal_at(point: dict) -> tuple[sp.Expr, sp.Expr, dict]:
    values = {g.q: point["q"], g.eta: point["eta"], g.H: point["depth"], g.source: point["source"]}
    system = pg.toroidal_system()
    M = mpmath.matrix([[sp.N(e.subs(values), 40) for e in row] for row in system.matrix.tolist()])
    rhs = mpmath.matrix([sp.N(e.subs(values), 40) for e in system.rhs])
    c = mpmath.lu_solve(M, rhs)
    below, above = pg.toroidal((sp.Float(c[0].real, 40) + sp.I * sp.Float(c[0].imag, 40),
                                sp.Float(c[1].real, 40) + sp.I * sp.Float(c[1].imag, 40)))
    return below.subs(values), above.subs(values), values


def _random_point(rng: random.Random) -> dict:
    depth = mpmath.mpf(rng.uniform(0.01, 0.03))
    nu = mpmath.mpf(rng.uniform(1e-5, 1e-3))
    omega = mpmath.mpc(rng.uniform(-800, 800), rng.uniform(1, 400))
    k = mpmath.mpf(rng.uniform(50, 2000))
    return {"depth": depth, "eta": nu * 965, "q": mpmath.sqrt(k**2 + 1j * omega / nu),
            "source": depth * mpmath.mpf(rng.uniform(0.2, 0.95))}


def test_toroidal_green_meets_its_conditions_and_is_symmetric():
    """At random complex points, 30 digits: V(0) = 0 below the source, V'(H) = 0 above it, and
    V(y, s) = V(s, y)."""
    rng = random.Random(37)
    with mpmath.workdps(40):
        for _ in range(3):
            point = _random_point(rng)
            below, above, values = _toroidal_at(point)
            size = abs(complex(sp.N(pg.toroidal_free_side(1).subs(values).subs(g.y, values[g.source]), 30)))
            assert abs(complex(sp.N(below.subs(g.y, 0), 30))) <= 1e-25 * size
            assert abs(complex(sp.N(sp.diff(above, g.y).subs(g.y, values[g.H]), 30))) <= 1e-25 * size * abs(point["q"])
            y_value = point["depth"] * mpmath.mpf(0.13)
            forward = complex(sp.N(below.subs(g.y, y_value), 30))
            swapped = _toroidal_at({**point, "source": y_value})[1]
            backward = complex(sp.N(swapped.subs(g.y, point["source"]), 30))
            assert abs(forward - backward) <= 1e-22 * abs(forward)


def test_toroidal_steady_limit_keeps_the_surface_condition():
    below, above = pg.toroidal_steady()
    assert sp.simplify(pg.toroidal_conditions(above)[1]) == 0
    assert sp.simplify(g.eta * (sp.diff(above, g.y, 2) - pg.k**2 * above)) == 0


def test_generated_poloidal_blocks_are_the_2d_terms_without_weights():
    """At beta = alpha_n each poloidal block ab's coefficients times (2/L) w_a w_b (w_x the sine,
    w_y the cosine of beta x0) are tank_green's block ab, and so are its reflections, at random
    omega; the reflection systems agree."""
    plate, tank = load("plate_green"), load("tank_green")
    p = TankParameters(position=0.0071)
    args = p.as_arguments()
    omega = np.array([240.0 + 27.0j, -1300.0 + 300.0j])[:, None]
    n = np.array([1.0, 3.0, 40.0])
    beta = n * np.pi / p.tank_width
    w = {"x": np.sin(beta * p.position), "y": np.cos(beta * p.position)}
    for a, b in pg.POLOIDAL_BLOCKS:
        weight = 2 / p.tank_width * w[a] * w[b]
        for side in ("below", "above"):
            for part in ("stokes", "free", "stokes_domega"):
                mine = getattr(plate, f"poloidal_{a}{b}_{side}_{part}")(omega, beta, *args)
                theirs = getattr(tank, f"direct_{a}{b}_{side}_{part}")(omega, n, *args)
                if part == "free":  # tank's is less its steady limit, whose |y - s| term cancels its own
                    theirs = theirs + getattr(tank, f"direct_{a}{b}_{side}_steady")(omega, n, *args)
                    assert np.all(theirs[..., mine.shape[-1]:] == 0)
                    theirs, mine = theirs[..., :mine.shape[-1]], mine * weight[..., None]
                else:
                    mine = mine * weight
                np.testing.assert_allclose(mine, theirs, rtol=1e-12, atol=1e-14 * np.abs(theirs).max())
        mine = (plate.__dict__[f"poloidal_row_{a}"](omega, beta, *args)[..., :, None] * np.linalg.solve(
            plate.poloidal_matrix(omega, beta, *args), plate.__dict__[f"poloidal_source_{b}"](omega, beta, *args)))
        theirs = tank.__dict__[f"reflection_row_{a}"](omega, n, *args)[..., :, None] * np.linalg.solve(
            tank.reflection_matrix(omega, n, *args), tank.__dict__[f"reflection_source_{b}"](omega, n, *args))
        np.testing.assert_allclose(mine * weight[..., None, None], theirs, rtol=1e-10,
                                   atol=1e-12 * np.abs(theirs).max())
    np.testing.assert_allclose(plate.poloidal_matrix(omega, beta, *args), tank.reflection_matrix(omega, n, *args),
                               rtol=1e-12)
