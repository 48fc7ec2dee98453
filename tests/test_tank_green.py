"""The coupled tank model's kernel (beamgen.derive.tank_green), proved by back-substitution:
the one-index equations follow from the momentum equations, the free-space part solves
L G0 = delta, the reflections solve L = 0, and Gamma meets the tank's four conditions; Gamma is
symmetric (reciprocity) and its poles are the modes of the tank with no beam."""

from __future__ import annotations

import random

import mpmath
import pytest
import sympy as sp

from beamgen.derive import tank_green as g


def test_one_index_equations_follow_from_momentum():
    """y-momentum with X = -Y'/beta (continuity) and P from x-momentum is (eta/beta^2) L Y."""
    e = g.equations()
    assert sp.expand(e.y_momentum - g.eta / g.beta**2 * g.operator(g.Y(g.y))) == 0
    # and x-momentum holds identically with that P (no x-force)
    X, P = e.X, e.P
    x_momentum = g.eta * g.k2 * X - g.eta * (sp.diff(X, g.y, 2) - g.beta**2 * X) - g.beta * P
    assert sp.expand(x_momentum) == 0


def test_free_space_part_solves_the_operator_with_a_unit_jump():
    """L G0 = 0 on both sides of the source; G0, G0', G0'' continuous and G0''' jumps by 1."""
    below, above = g.free_space_side(-1), g.free_space_side(1)
    for side in (below, above):
        assert sp.simplify(g.operator(side)) == 0
    for k in range(4):
        jump = sp.simplify((sp.diff(above, g.y, k) - sp.diff(below, g.y, k)).subs(g.y, g.source))
        assert jump == (1 if k == 3 else 0), k


def test_reflection_basis_solves_the_homogeneous_operator():
    assert all(sp.simplify(g.operator(b)) == 0 for b in g.BASIS)


def _point(rng: random.Random) -> dict:
    """A random complex omega, a random index's beta, and a source inside the depth."""
    depth = mpmath.mpf(rng.uniform(0.01, 0.03))
    nu = mpmath.mpf(rng.uniform(1e-5, 1e-3))
    omega = mpmath.mpc(rng.uniform(-800, 800), rng.uniform(1, 400))
    beta = rng.randint(1, 12) * mpmath.pi / mpmath.mpf(0.0204)
    return {"omega": omega, "nu": nu, "eta": nu * 965, "beta": beta, "depth": depth,
            "q": mpmath.sqrt(beta**2 + 1j * omega / nu), "source": depth * mpmath.mpf(rng.uniform(0.2, 0.95))}


def _numbers(point: dict) -> dict:
    return {g.beta: point["beta"], g.q: point["q"], g.eta: point["eta"], g.H: point["depth"],
            g.source: point["source"]}


def _coefficients(point: dict) -> list:
    """The reflection coefficients at the point, by mpmath's LU at the working precision."""
    system = g.reflection_system()
    values = _numbers(point)
    M = mpmath.matrix([[sp.N(entry.subs(values), mpmath.mp.dps) for entry in row]
                       for row in system.matrix.tolist()])
    r = mpmath.matrix([sp.N(entry.subs(values), mpmath.mp.dps) for entry in system.rhs])
    return list(mpmath.lu_solve(M, r))


def _exact(values: list) -> tuple:
    """mpmath numbers as SymPy numbers of the same precision."""
    return tuple(sp.Float(str(v.real), 30) + sp.I * sp.Float(str(v.imag), 30) for v in values)


@pytest.fixture(scope="module")
def gammas():
    """Gamma below and above the source at three random points, at 30 digits."""
    rng = random.Random(16)
    out = []
    with mpmath.workdps(30):
        for _ in range(3):
            point = _point(rng)
            below, above = g.green(_exact(_coefficients(point)))
            out.append((point, below, above))
    return out


def test_gamma_meets_the_tank_conditions(gammas):
    """No slip at the bottom (Gamma, Gamma' = 0) and a traction-free surface (sigma_xy,
    sigma_yy = 0) to 1e-20 of the terms' size, at 30 digits."""
    for point, below, above in gammas:
        values = _numbers(point)
        at_bottom = g.conditions(below)[:2]
        at_surface = g.conditions(above)[2:]
        for condition in at_bottom + at_surface:
            size = max(abs(complex(sp.N(term.subs(values), 30))) for term in sp.Add.make_args(sp.expand(condition)))
            assert abs(complex(sp.N(condition.subs(values), 30))) <= 1e-20 * size


def test_half_space_gamma_meets_the_surface_conditions_and_has_no_growing_part():
    """beamgen.derive.tank_green.half_space_system (no bottom): at random points, 30 digits, the
    coefficients of exp(-beta y) and exp(-q y), unbounded as y -> -inf, vanish, and the
    traction-free surface holds to 1e-20 of the terms' size; plate_green's toroidal twin keeps
    V'(H) = 0 with no exp(-q y)."""
    from beamgen.derive import plate_green as pg

    rng = random.Random(23)
    with mpmath.workdps(30):
        for _ in range(3):
            point = _point(rng)
            values = _numbers(point)
            system = g.half_space_system()
            M = mpmath.matrix([[sp.N(e.subs(values), 30) for e in row] for row in system.matrix.tolist()])
            c = mpmath.lu_solve(M, mpmath.matrix([sp.N(e.subs(values), 30) for e in system.rhs]))
            assert c[0] == 0 and c[2] == 0 and abs(c[1]) + abs(c[3]) > 0
            above = g.green(_exact(list(c)))[1]
            for condition in g.conditions(above)[2:]:
                size = max(abs(complex(sp.N(t.subs(values), 30))) for t in sp.Add.make_args(sp.expand(condition)))
                assert abs(complex(sp.N(condition.subs(values), 30))) <= 1e-20 * size
            torus = pg.toroidal_half_system()
            M = mpmath.matrix([[sp.N(e.subs(values), 30) for e in row] for row in torus.matrix.tolist()])
            t = mpmath.lu_solve(M, mpmath.matrix([sp.N(e.subs(values), 30) for e in torus.rhs]))
            assert t[0] == 0
            shear = sp.diff(pg.toroidal(_exact(list(t)))[1], g.y).subs(g.y, g.H)
            scale = abs(complex(sp.N(sp.diff(pg.toroidal_free_side(1), g.y).subs(g.y, g.H).subs(values), 30)))
            assert abs(complex(sp.N(shear.subs(values), 30))) <= 1e-20 * scale


def test_gamma_is_symmetric(gammas):
    """Gamma(y, s) = Gamma(s, y): the tank's Stokes operator is reciprocal."""
    for point, below, _ in gammas:
        values = _numbers(point)
        y_value = point["depth"] * mpmath.mpf(0.13)  # below the source
        forward = complex(sp.N(below.subs(values).subs(g.y, y_value), 30))
        swapped = dict(values)
        swapped[g.source] = y_value
        with mpmath.workdps(30):
            coefficients = _coefficients({**point, "source": y_value})
        backward_above = g.green(_exact(coefficients))[1]
        backward = complex(sp.N(backward_above.subs(swapped).subs(g.y, point["source"]), 30))
        assert abs(forward - backward) <= 1e-20 * abs(forward)


def test_reflection_matrix_is_singular_at_the_modes_of_the_tank_with_no_beam():
    """The poles of Gamma: det of the 4x4 vanishes at the rigid tank's roots
    (beamgen.paper.rigid_tank, from beamgen.derive.rigid_tank's other 4x4) and not near them."""
    from beamgen.paper.rigid_tank import modes
    from beamgen.parameters import TankParameters

    p = TankParameters(immersion=0.0)
    found, _, _ = modes(p, 30.0)
    assert len(found) >= 3
    matrix = g.reflection_system().matrix
    for m in found[:3]:
        beta = m.n * mpmath.pi / p.tank_width

        def det(omega):
            q = mpmath.sqrt(beta**2 + 1j * omega * p.rho_fluid / p.viscosity)
            values = {g.beta: beta, g.q: q, g.H: p.tank_depth}
            return abs(mpmath.det(mpmath.matrix([[sp.N(e.subs(values), 20) for e in row] for row in matrix.tolist()])))

        assert det(m.omega) <= 1e-9 * det(m.omega * 1.02), m


def test_steady_half_space_solves_its_problem():
    """Gamma_s: (D^2 - beta^2)^2 Gamma_s = delta(y - s) (zero on each side, unit jump of the
    third derivative) and sigma_xy = sigma_yy = 0 at the surface with q = beta, symbolically."""
    below, above = g.steady_half_space()
    for side in (below, above):
        inner = sp.diff(side, g.y, 2) - g.beta**2 * side
        assert sp.simplify(sp.diff(inner, g.y, 2) - g.beta**2 * inner) == 0
    for k in range(4):
        jump = sp.simplify((sp.diff(above, g.y, k) - sp.diff(below, g.y, k)).subs(g.y, g.source))
        assert jump == (1 if k == 3 else 0), k
    assert all(sp.simplify(c.subs(g.q, g.beta)) == 0 for c in g.conditions(above)[2:])


def test_gamma_tends_to_the_steady_half_space_at_large_index():
    """On the diagonal y = s, where the series over n converges slowest, Gamma_n / Gamma_s - 1
    falls like (k/beta)^2 as n grows (k^2 = j omega/nu): by at least 3.5x per doubling of n
    from 40 to 160 (the Kummer subtraction's premise), at 30 digits. (Off the diagonal the
    relative difference falls like k^2 |y - s|/beta only, on terms that decay like
    exp(-beta |y - s|).)"""
    depth, nu, omega = mpmath.mpf("0.0204"), mpmath.mpf("1e-4"), mpmath.mpc(300, 50)
    y_value = s_value = depth * mpmath.mpf("0.8")
    steady_above = g.steady_half_space()[1]
    errors = []
    with mpmath.workdps(30):
        for n in (40, 80, 160):
            beta = n * mpmath.pi / mpmath.mpf("0.0204")
            point = {"omega": omega, "nu": nu, "eta": nu * 965, "beta": beta, "depth": depth,
                     "q": mpmath.sqrt(beta**2 + 1j * omega / nu), "source": s_value}
            full = g.green(_exact(_coefficients(point)))[1].subs(_numbers(point)).subs(g.y, y_value)
            steady = steady_above.subs({g.beta: beta, g.H: depth, g.source: s_value, g.y: y_value})
            errors.append(abs(complex(sp.N(full / steady - 1, 30))))
    assert errors[0] < 0.1 and errors[1] < errors[0] / 3.5 and errors[2] < errors[1] / 3.5, errors


@pytest.mark.parametrize("block", ["xx", "xy", "yx", "yy"])
def test_summed_asymptotic_kernel_equals_its_series(block):
    """The Kummer part in closed form (polylogarithms of exp(-pi |y - s|/L) and of the surface
    image exp(-pi (2H - y - s)/L), shifted by +-2 j pi x0/L) equals the series it sums, to 1e-25 at
    40 digits, on both sides of the source, for the beam off centre (all four blocks nonzero)."""
    sums = g.asymptotic_sums()
    arguments = (g.index, g.y, g.source, g.H, g.L, g.x0, g.eta)
    H = L = mpmath.mpf("0.0204")
    with mpmath.workdps(40):
        for sign in (-1, 1):
            term, closed = sums[(block, sign)]
            series = sp.lambdify(arguments, term, "mpmath")
            value = sp.lambdify(arguments[1:], closed, "mpmath")
            low, high = mpmath.mpf("0.0118"), mpmath.mpf("0.0171")
            y_value, s_value = (high, low) if sign == 1 else (low, high)
            x0, eta = mpmath.mpf("0.0071"), mpmath.mpf("0.1")
            # the terms fall like exp(-n pi 5.3 mm/L): the 120th is below 1e-35 of the sum
            direct = mpmath.fsum(series(n, y_value, s_value, H, L, x0, eta) for n in range(1, 121))
            exact = value(y_value, s_value, H, L, x0, eta)
            assert abs(direct - exact) <= 1e-25 * abs(exact), (sign, direct, exact)
