"""Where the paper's model, as printed, differs from what its own equations imply."""

from __future__ import annotations

import mpmath
import numpy as np
import pytest
import sympy as sp
from conftest import close, evaluate, random_point

from beamgen import TankModel, TankParameters
from beamgen.derive import symbols as s
from beamgen.derive import tank
from beamgen.parameters import ARGUMENTS

PAPER = TankParameters()


def paper_point(omega, n) -> dict:
    """The paper's case (load_width = width), exact decimal inputs, at 40 digits."""
    values = {getattr(s, k): mpmath.mpf(str(PAPER.to_dict()[k])) for k in ARGUMENTS}
    p = values | {s.n: n, s.omega: mpmath.mpc(omega), s.A: 1, s.x: values[s.tank_width] * mpmath.mpf("0.3")}
    for sym, expr in s.DERIVED.items():
        p[sym] = evaluate(expr, p)
    p[s.q] = mpmath.sqrt(p[s.beta] ** 2 + 1j * p[s.omega] / p[s.nu])
    p[s.delta] = 1j * p[s.q]
    return p


@pytest.mark.parametrize("seed", range(2))
def test_stresses_are_paper_28_to_30(seed):
    """(28)-(30) as printed agree with (13) applied to the one-amplitude fields (23)-(27)."""
    f = tank.fluid()
    b, d, lam, a2, x, y, Phi = tank.beta, s.delta, tank.lam, tank.alpha2, s.x, s.y, s.Phi_
    eta = s.viscosity
    sxx = eta * sp.cos(b * x) * (2 * b * d * (b**2 / d * Phi * sp.cos(d * y) - sp.sin(d * y))
                                 - (2 * b**2 + a2) * (b * Phi * sp.cos(lam * y) + b / lam * sp.sin(lam * y)))
    syy = eta * sp.cos(b * x) * (2 * b * d * (sp.sin(d * y) - b**2 / d * Phi * sp.cos(d * y))
                                 - (2 * lam**2 + a2) * (b * Phi * sp.cos(lam * y) + b / lam * sp.sin(lam * y)))
    sxy = eta * sp.sin(b * x) * ((2 * b**2 - a2) * (sp.cos(d * y) + b**2 / d * Phi * sp.sin(d * y))
                                 + 2 * b * lam * (b * Phi * sp.sin(lam * y) - b / lam * sp.cos(lam * y)))
    p = random_point(seed) | {x: mpmath.mpf("0.31"), y: mpmath.mpf("0.57"), Phi: mpmath.mpc("0.3", "-0.8")}
    for ours, paper in [(f.sigma_xx, sxx), (f.sigma_yy, syy), (f.sigma_xy, sxy)]:
        assert close(evaluate(ours, p), evaluate(paper, p))


@pytest.mark.parametrize("omega,n,lower", [(5j, 1, 1e-2), (20j, 2, 1e-3), (600, 1, 1e-13)])
def test_free_surface_shear_stress_is_not_zero(omega, n, lower):
    """Erratum: Phi (25) comes from sigma_yy(L) = 0 alone; the other condition of (B.3),
    sigma_xy(L) = 0, is not met. Residual relative to the sum of its terms' moduli:
    4.3e-2 at omega = 5j, n = 1; 2.0e-3 at 20j, n = 2; 1.1e-12 at 600 rad/s, n = 1 (where the
    terms are huge and cancel, yet sigma_xy stays 5x larger than sigma_xx at the surface)."""
    f = tank.fluid()
    p = paper_point(omega, n)
    shear = tank.with_Phi(f.sigma_xy.subs(s.y, s.tank_depth))
    size = sum(abs(evaluate(t, p)) for t in sp.Add.make_args(sp.expand(shear)))
    relative = abs(evaluate(shear, p)) / size
    assert relative > lower


def test_load_units_need_a_width():
    """Erratum (units): sigma_xx is a stress but (1) needs a force per unit length. In (E.1),
    1 + Lambda/(Omega^4 - delta^4) adds 1 to a quantity of dimension 1/length unless Lambda
    carries a length factor (load_width). Checked by scaling every length by k: a dimensionless
    quantity is unchanged."""
    b = tank.beta
    term = 2 * tank.lam * s.omega * s.viscosity * s.load_width / (s.EI * sp.tan(b * s.position)) / (
        s.Omega**4 - s.delta**4)
    p = random_point(0)
    k = mpmath.mpf(3)
    scaled = dict(p)
    # lengths scale by k; at fixed mass and time Pa -> 1/k, Pa s -> 1/k, kg/m^3 -> 1/k^3
    for sym, power in [(s.width, 1), (s.thickness, 1), (s.length, 1), (s.immersion, 1), (s.tank_width, 1),
                       (s.tank_depth, 1), (s.position, 1), (s.load_width, 1), (s.E, -1), (s.viscosity, -1),
                       (s.rho_fluid, -3), (s.rho_beam, -3)]:
        scaled[sym] = p[sym] * k**power
    for sym, expr in s.DERIVED.items():
        scaled[sym] = evaluate(expr, scaled)
    scaled[s.Omega] = p[s.Omega] / k
    scaled[s.q] = p[s.q] / k
    scaled[s.delta] = p[s.delta] / k
    with_width = evaluate(term, scaled) / evaluate(term, p)
    literal = evaluate(term.subs(s.load_width, 1), scaled) / evaluate(term.subs(s.load_width, 1), p)
    assert close(with_width, 1)
    assert close(literal, 1 / k)


def test_beam_at_centre_odd_n_has_no_fluid_load():
    """Erratum (x0 = L/2): cos(beta x0) = 0 for odd n, so the load (31) vanishes and M of (F.1)
    is exactly the in-vacuo cantilever for every odd n. For odd n SymPy's own evaluation of
    cos(n pi/2) makes the load the number 0; for n = 2 it is not zero at a random point."""
    load = tank.beam().load.subs(s.position, s.tank_width / 2).subs(s.beta, s.DERIVED[s.beta])
    for n in (1, 3, 5):
        assert load.subs(s.n, n) == 0
    point = random_point(0)
    point[s.position], point[s.n], point[s.y] = point[s.tank_width] / 2, 2, point[s.tank_depth] * 0.9
    point[s.Phi_] = mpmath.mpf("0.7")  # Phi (25), an unknown of the system here
    point[s.beta] = evaluate(s.DERIVED[s.beta], point)
    assert abs(evaluate(load.subs(s.n, 2), point)) > 1e-6


def test_beam_at_centre_even_n_divides_by_zero_in_38_but_M9_is_finite():
    """Erratum (x0 = L/2): sin(beta x0) = 0 for even n and (38) divides by it (tan in Lambda
    is 0); the 9x9 system has no such division and stays finite and regular there."""
    b = tank.beta
    assert sp.tan(b * s.position).subs(s.position, s.tank_width / 2).subs(s.beta, s.DERIVED[s.beta]).subs(s.n, 2) == 0
    model = TankModel()
    M = model.augmented_matrix(300 + 20j, 2)
    assert np.isfinite(M).all() and abs(np.linalg.det(M)) > 0


@pytest.mark.parametrize("which", ["lambda", "delta"])
def test_paper_determinant_has_false_zeros(which):
    """Erratum: det M of (F.1)-(F.3) vanishes at Omega^4 = lambda^4 and Omega^4 = delta^4, where
    the particular solution (32) has removable poles, although nothing happens there:
    D = den(Phi) sin(beta x0) Upsilon det M stays finite and nonzero. A root finder on det M
    reports these points as coupled frequencies."""
    model = TankModel()
    p = model.parameters
    EI = p.E * p.width * p.thickness**3 / 12
    c2 = np.sqrt(p.rho_beam * p.width * p.thickness / EI)
    n = 2
    beta = n * np.pi / p.tank_width
    nu = p.viscosity / p.rho_fluid
    point = beta**2 / c2 + 0j if which == "lambda" else beta**2 / (c2 - 1j / nu)
    far, near = point * (1 + 1e-3), point * (1 + 1e-5)
    paper, D = model.characteristic("paper"), model.characteristic()
    ratio_paper = abs(np.exp(paper.log(near, n) - paper.log(far, n)))
    ratio_D = abs(np.exp(D.log(near, n) - D.log(far, n)))
    assert ratio_paper < 0.02  # det M -> 0 linearly (ratio 1e-2 for a 100x closer point)
    assert 0.5 < ratio_D < 2.0


@pytest.mark.parametrize("position, n, box", [
    (0.0071, 1, (600.0, 750.0, -100.0, -1.0)),    # near the in-vacuo 633.3 rad/s
    (0.0071, 4, (600.0, 750.0, -100.0, -1.0)),
    (0.0102, 2, (3990.0, 4150.0, -50.0, -1.0)),   # centred, near the in-vacuo 3968.9 rad/s
])
def test_model_has_growing_roots_next_to_the_beam_frequencies(position, n, box):
    """Not passive: D(.; n) has a root with Im(omega) < 0 (growing, exp(+j omega t)) close to
    an in-vacuo cantilever frequency, certified alone in its box to a 30-digit residual,
    while the same beam mode of n = 2 at 7.1 mm decays."""
    from beamgen.paper.solver import search_box
    from beamgen.roots import Box

    p = TankParameters(position=position)
    modes, counted, found = search_box(p, Box(*box), n)
    assert counted == found == 1 and modes[0].omega.imag < -1.0 and modes[0].residual < 1e-12
    (decaying,), _, _ = search_box(TankParameters(position=0.0071), Box(450.0, 750.0, 1.0, 150.0), 2)
    assert decaying.omega.imag > 1.0
