"""The coupled tank model (beamgen.tank): its generated kernel against the derivation, its
Galerkin operator's structure, and its certified modes of the paper's case against the FEM."""

from __future__ import annotations

import csv
import random
from dataclasses import replace
from pathlib import Path

import mpmath
import numpy as np
import pytest
import sympy as sp
from conftest import evaluate

from beamgen import cantilever
from beamgen.derive import symbols as s
from beamgen.derive import tank_green as g
from beamgen.derive.corner import corner_exponent, corner_matrix
from beamgen.generated_modules import load
from beamgen.parameters import TankParameters
from beamgen.roots import Box, Winding, batched_newton, winding_number
from beamgen.tank import certificate, solver
from beamgen.tank.basis import CORNER
from beamgen.tank.locate import estimates
from beamgen.tank.model import CoupledModel
from beamgen.tank.operator import (
    LAYER_RESOLVED,
    LAYER_TARGET,
    MAX_BATCH,
    MIN_BATCH,
    Operator,
    Resolution,
    layer_resolution,
    log_integrals,
    with_passive_quadrature,
)
from beamgen.tank.solver import solve

ROOT = Path(__file__).resolve().parents[1]
PAPER = TankParameters()
WATER = TankParameters(viscosity=1e-3, rho_fluid=1000.0)


def test_corner_exponent_is_the_only_root_in_one_to_two_and_the_basis_uses_it():
    lam = corner_exponent()
    assert abs(float(lam) - (CORNER + 2)) < 1e-15
    determinant = sp.lambdify(corner_matrix().free_symbols.pop(), corner_matrix().det(), "mpmath")
    grid = [1.01 + 0.01 * k for k in range(99)]  # 1 and 2 are the trivial, degenerate roots
    signs = [mpmath.sign(determinant(x)) for x in grid]
    assert sum(a != b for a, b in zip(signs, signs[1:])) == 1


def test_log_integrals_in_the_chebyshev_weight_are_the_closed_form():
    """With both exponents -1/2 the basis is T_i normalised, and int int T_i T_j log|t - tau| w w
    is known: -pi^2 log 2 (i = j = 0), -pi^2/(2 i) (i = j >= 1): the quadrature machinery of
    the Jacobi basis, checked where it has a closed form. (The correlation's rule leaves some
    1e-11 of the log^2 rho at rho = 0: for the corner basis' first entry, -2.11658494771,
    mpmath's double quadrature gives the same to 8e-12.)"""
    exact = np.diag([-np.pi * np.log(2)] + [-np.pi / i for i in range(1, 6)])  # normalised by pi, pi/2
    assert np.abs(log_integrals(6, -0.5, -0.5) - exact).max() < 1e-11
    jacobi = log_integrals(6)
    assert np.abs(jacobi - jacobi.T).max() < 1e-12 and np.all(np.linalg.eigvalsh(jacobi) < 0)


def _arguments(f: g.KernelFunction) -> tuple:
    return (s.omega, s.n, *f.extra)


def _numbers(rng: random.Random) -> dict:
    """A random complex omega, an index, a pair of heights on the wetted segment, and a tank."""
    p = TankParameters(viscosity=rng.uniform(0.01, 1.0), position=rng.uniform(0.003, 0.017))
    tip = p.tank_depth - p.immersion
    return {"parameters": p, "omega": complex(rng.uniform(-400, 400), rng.uniform(1, 300)),
            "n": rng.randint(1, 30), "y": rng.uniform(tip, p.tank_depth), "source": rng.uniform(tip, p.tank_depth)}


def _exact(value: sp.Expr, point: dict, omega: mpmath.mpc) -> mpmath.mpc:
    """The derivation's value at 30 digits (q from omega on the principal branch)."""
    p = point["parameters"]
    nu = mpmath.mpf(p.viscosity) / p.rho_fluid
    beta = point["n"] * mpmath.pi / mpmath.mpf(p.tank_width)
    numbers = {g.beta: beta, g.q: mpmath.sqrt(beta**2 + 1j * omega / nu), g.y: point["y"], g.source: point["source"],
               g.H: p.tank_depth, g.L: p.tank_width, g.x0: p.position, g.eta: p.viscosity}
    return evaluate(value, {x: mpmath.mpmathify(v) for x, v in numbers.items()})  # lambdified once


@pytest.mark.parametrize("seed", [1, 2])
def test_generated_kernel_equals_the_derivation(seed):
    """Every generated function of generated/tank_green.py, and each omega-derivative, against
    the derivation at 30 digits (derivatives by mpmath.diff, not by the generator's chain rule)."""
    module, rng = load("tank_green"), random.Random(seed)
    point = _numbers(rng)
    args = point["parameters"].as_arguments()
    with mpmath.workdps(30):
        for f in g.kernel_functions():
            low, high = sorted([point["y"], point["source"]])
            if "_below" in f.name:
                point["y"], point["source"] = low, high
            elif "_above" in f.name:
                point["y"], point["source"] = high, low
            extra = [point[str(e)] for e in f.extra]
            got = np.atleast_1d(getattr(module, f.name)(point["omega"], point["n"], *extra, *args)).ravel()
            values = list(f.value) if isinstance(f.value, sp.MatrixBase) else [f.value]
            want = np.array([complex(_exact(v, point, mpmath.mpc(point["omega"]))) for v in values])
            scale = max(np.abs(want).max(), 1e-300)
            assert np.abs(got - want).max() <= 1e-10 * scale, f.name
            if not f.derivative:
                continue
            got = np.atleast_1d(getattr(module, f.name + "_domega")(point["omega"], point["n"], *extra, *args)).ravel()
            want = np.array([complex(mpmath.diff(lambda w, v=v: _exact(v, point, w), mpmath.mpc(point["omega"])))
                             for v in values])
            assert np.abs(got - want).max() <= 1e-9 * max(np.abs(want).max(), scale * 1e-12), f.name + "_domega"


def test_separated_direct_term_is_the_direct_term():
    """stokes exp(-q|y - s|) + free-space powers exp(-beta |y - s|) + surface images equals the
    free-space part less its steady limit, block by block and side by side, at 30 digits; and
    the steady powers (direct_*_steady) less the same images equal the steady limit alone."""
    rng = random.Random(3)
    point = _numbers(rng)
    steady = g.steady_half_space()
    functions = {f.name: f.value for f in g.kernel_functions()}
    U, V, r = g.H - g.y, g.H - g.source, sp.Abs(g.y - g.source)
    with mpmath.workdps(30):
        omega = mpmath.mpc(point["omega"])
        for a in g.COMPONENTS:
            for b in g.COMPONENTS:
                weight = 2 / g.L * g._weight(a) * g._weight(b)
                image = functions[f"direct_{a}{b}_image"]
                for sign, side in g.SIDES.items():
                    point["y"], point["source"] = sorted([point["y"], point["source"]])[::-sign]
                    direct = weight * g._velocity(a, g._force(b, g.free_space_side(sign) - steady[(sign + 1) // 2]))
                    name = f"direct_{a}{b}_{side}"
                    split = (functions[name + "_stokes"] * sp.exp(-g.q * r)
                             + sum(c * r**m * sp.exp(-g.beta * r) for m, c in enumerate(functions[name + "_free"]))
                             + sum(image[k, m] * U**k * V**m * sp.exp(-g.beta * (U + V))
                                   for k in range(image.rows) for m in range(image.cols)))
                    want = _exact(direct, point, omega)
                    assert abs(_exact(split, point, omega) - want) <= 1e-20 * abs(want), name
                    limit = weight * g._velocity(a, g._force(b, steady[(sign + 1) // 2]))
                    alone = (sum(c * r**m * sp.exp(-g.beta * r) for m, c in enumerate(functions[name + "_steady"]))
                             - sum(image[k, m] * U**k * V**m * sp.exp(-g.beta * (U + V))
                                   for k in range(image.rows) for m in range(image.cols)))
                    want = _exact(limit, point, omega)
                    assert abs(_exact(alone, point, omega) - want) <= 1e-20 * abs(want), name + "_steady"


def test_reflection_coefficients_times_the_basis_are_the_reflection_rows_and_sources():
    """reflection_row_a BASIS(y) is the a-velocity of the reflection basis and reflection_source_b
    BASIS(s) the conditions' right-hand side for a force along b, weights included, at 30 digits."""
    point = _numbers(random.Random(4))
    functions = {f.name: f.value for f in g.kernel_functions()}
    system = g.reflection_system()
    with mpmath.workdps(30):
        omega = mpmath.mpc(point["omega"])
        for a in g.COMPONENTS:
            for e, entry in zip(g.BASIS, functions[f"reflection_row_{a}"]):
                want = _exact(2 / g.L * g._weight(a) * g._velocity(a, e), point, omega)
                assert abs(_exact(entry * e, point, omega) - want) <= 1e-20 * abs(want), a
        source_basis = sp.Matrix([e.subs(g.y, g.source) for e in g.BASIS])
        for b in g.COMPONENTS:
            got = functions[f"reflection_source_{b}"] * source_basis
            for row, rhs in zip(got, system.rhs):
                want = _exact(g._weight(b) * g._force(b, rhs), point, omega)
                assert abs(_exact(row, point, omega) - want) <= 1e-20 * abs(want), b


def test_generated_kernel_is_finite_where_the_quotient_forms_overflowed():
    """At n = 400, q H is about 1250: exp(q H) overflows, the bounded forms do not."""
    module, args = load("tank_green"), PAPER.as_arguments()
    tip = PAPER.tank_depth - PAPER.immersion
    low, high = np.meshgrid(np.linspace(tip, PAPER.tank_depth, 7), np.linspace(tip, PAPER.tank_depth, 7))
    low, high = low[low < high], high[low < high]
    for f in g.kernel_functions():
        extra = {0: [], 1: [low], 2: [low, high] if "_below" in f.name else [high, low]}[len(f.extra)]
        with np.errstate(over="raise", invalid="raise", divide="raise", under="ignore"):
            values = getattr(module, f.name)(30j, 400, *extra, *args)
        assert np.all(np.isfinite(values)), f.name


def test_operator_is_symmetric_and_its_derivative_is_the_difference_quotient():
    """Reciprocity makes the Galerkin matrix complex-symmetric (K_xy(y, s) = K_yx(s, y) off the
    centre, where all four blocks are present); dT/domega matches a central difference."""
    off = TankParameters(position=0.007)
    operator = Operator(off, Resolution(5, 24, 40))
    assert operator.blocks == ("xx", "xy", "yx", "yy")
    omega, h = complex(120.0, 35.0), 1e-3
    T, dT = operator.matrix(omega)
    assert np.abs(T - T.T).max() <= 1e-10 * np.abs(T).max()
    quotient = (operator.matrix(omega + h)[0] - operator.matrix(omega - h)[0]) / (2 * h)
    assert np.abs(quotient - dT).max() <= 1e-6 * np.abs(dT).max()
    centre = Operator(PAPER, Resolution(5, 24, 40))
    assert centre.blocks == ("xx", "yy")
    T = centre.matrix(12j)[0]
    assert np.abs(T.imag).max() <= 1e-12 * np.abs(T).max()  # real on the imaginary axis


def _fem_table() -> tuple[np.ndarray, np.ndarray]:
    rows = list(csv.DictReader(open(ROOT / "docs" / "fem_convergence.csv")))
    return (np.array([float(r["cut_extrapolated"]) for r in rows]), np.array([float(r["paper_fem"]) for r in rows]))


BOX = Box(-3.0, 5.0, 1.0, 26.0)  # the paper's five lowest modes (Im omega from 4.9 to 24.6 1/s)
COARSE = Resolution(6, 32, 25)


def test_paper_case_lowest_modes_are_certified_and_match_the_fem():
    """The five modes below 26 1/s, counted and found, each within 0.1% of the converged cut-mesh
    FEM (extrapolated) and 0.7% of the paper's COMSOL column; the ones that leave the beam at
    rest (T's null vector has no F_x) within 0.02% of the FEM."""
    solution = solve(PAPER, BOX, COARSE)
    certificate = solution.certificate
    assert certificate.complete and certificate.counted == 5 and certificate.beyond == ((4, 0), (5, 0))
    fem, comsol = _fem_table()
    operator = Operator(PAPER, COARSE)
    at_rest_checked = 0
    for mode, reference, paper in zip(solution.modes, fem, comsol):
        s_ = mode.omega.imag
        assert mode.omega.real == 0.0 and mode.residual < 1e-9
        assert abs(s_ / reference - 1) < 1e-3 and abs(s_ / paper - 1) < 7e-3
        null = np.linalg.svd(operator.matrix(mode.omega)[0])[2][-1].conj()
        at_rest = np.linalg.norm(null[: COARSE.size]) < 1e-6
        if at_rest:
            assert abs(s_ / reference - 1) < 2e-4
            at_rest_checked += 1
    assert at_rest_checked == 2  # 17.91 and 20.86 1/s leave the beam at rest


def test_certificate_fails_when_an_index_with_tank_modes_in_the_box_is_left_uncancelled():
    """Index 3's lowest tank mode (near 22 1/s) lies in the box: cancelling only 1..2 leaves its
    pole in F, which hides the mode at 20.04 1/s from the count; the check of the indices beyond
    sees index 3's mode and the certificate is not complete."""
    solution = solve(PAPER, BOX, COARSE, n_poles=2)
    assert solution.certificate.beyond[0] == (3, 1)
    assert not solution.certificate.complete


def test_contour_estimates_find_more_zeros_than_the_matrix_has_columns():
    """Block-Hankel moments: five zeros of det T for a 2x2 T (with a pole inside that T^-1 does
    not see), located to near rounding from one contour."""
    zeros = np.array([0.3 + 1.2j, -0.5 + 0.4j, 0.8 + 0.7j, 0.1 + 1.9j, -0.9 + 1.5j])

    def matrices(z: np.ndarray) -> np.ndarray:
        first = np.prod(z[:, None] - zeros[:3], axis=1)
        second = np.prod(z[:, None] - zeros[3:], axis=1) / (z - (0.2 + 0.9j))  # a pole of T inside the box
        return np.stack([np.stack([first, 0.1 * first], axis=-1), np.stack([0 * z, second], axis=-1)], axis=1)

    found = estimates(matrices, Box(-1.5, 1.5, 0.1, 2.4), 5)
    assert max(np.min(np.abs(found - z)) for z in zeros) < 1e-8


def test_solver_falls_back_on_quadrisection_when_the_estimates_are_wrong(monkeypatch):
    """Estimates that are all one point cannot converge to five different zeros: the search
    falls back on quadrisection and still finds the five, certified."""
    monkeypatch.setattr(solver, "estimates", lambda matrices, box, count: np.full(count, complex(1.0, 12.0)))
    solution = solver.solve(PAPER, BOX, COARSE)
    assert solution.certificate.complete and len(solution.modes) == 5


@pytest.fixture
def beyn_calls(monkeypatch) -> list[int]:
    """The counts asked of beamgen.tank.locate.estimates by the solver, call by call."""
    calls: list[int] = []

    def counted(matrices, box, count):
        calls.append(count)
        return estimates(matrices, box, count)
    monkeypatch.setattr(solver, "estimates", counted)
    return calls


def test_a_moment_estimate_outside_the_box_is_brought_inside_before_newton(monkeypatch, beyn_calls):
    """A long box's sparse contour can put a zero's moment estimate outside the box; it is moved
    to the nearest point a twentieth of the shorter side inside, and Newton from there finds the
    zero without beamgen.tank.locate. Without the move, the same estimate goes to locate."""
    box = Box(150.0, 400.0, 1.0, 60.0)
    assert solver._into(box, np.array([263.4 - 40.5j, 500.0 + 70.0j, 200.0 + 30.0j])).tolist() == [
        263.4 + 3.95j, 397.05 + 57.05j, 200.0 + 30.0j]
    calls = beyn_calls
    first = solver.solve(PAPER, box, COARSE)
    outside = np.array([first.modes[0].omega.real - 40.0j])  # below the box, as in water
    monkeypatch.setattr(Winding, "zeros", lambda self: outside)
    moved = solver.solve(PAPER, box, COARSE)
    assert moved.certificate.complete and calls == []
    assert abs(moved.modes[0].omega - first.modes[0].omega) < 1e-9 * abs(first.modes[0].omega)
    monkeypatch.setattr(solver, "_into", lambda box, z: z)
    solver.solve(PAPER, box, COARSE)
    assert calls == [1 + solver.EXTRA]


def test_a_single_zero_starts_from_the_contour_moments_and_falls_back_on_beyn(monkeypatch, beyn_calls):
    """A box with one zero (the paper's first beam mode) is polished from the count's own
    moments, without beamgen.tank.locate; when Newton from those moments fails (a point far
    outside the box, brought to its corner), the search goes on to locate's estimates and
    still finds the mode."""
    box = Box(150.0, 400.0, 1.0, 60.0)
    calls = beyn_calls
    first = solver.solve(PAPER, box, COARSE)
    assert first.certificate.complete and len(first.modes) == 1 and calls == []
    monkeypatch.setattr(Winding, "zeros", lambda self: np.array([box.x1 + 1000.0 + 0j]))
    second = solver.solve(PAPER, box, COARSE)
    assert second.certificate.complete and calls == [1 + solver.EXTRA]
    assert abs(second.modes[0].omega - first.modes[0].omega) < 1e-9 * abs(first.modes[0].omega)


def test_a_batch_of_points_is_the_points_one_at_a_time():
    """T at more points than a batch holds (Operator.batch) is T at each alone, to rounding."""
    operator = Operator(PAPER, Resolution(6, 32, 14).reaching(PAPER, 150.0))
    assert MIN_BATCH < operator.batch <= MAX_BATCH
    z = np.linspace(1.0, 140.0, operator.batch + 5) + 30j
    together = operator.matrices(z)
    for i in (0, operator.batch - 1, operator.batch + 4):
        alone = operator.matrix(z[i])
        for a, b in zip(together, alone):
            assert np.abs(a[i] - b).max() <= 1e-13 * np.abs(b).max()


def test_an_operator_does_not_depend_on_the_operators_built_before():
    """The omega- and fluid-free rows of the series are shared by the operators of one
    geometry (a sweep's), in tables that grow as larger n_max are asked for: T is the same to
    the last bit whether its table was made for it or extended past it by an operator of
    another fluid."""
    from beamgen.tank.rules import Rules

    coarse = (6, 32)
    p = TankParameters(position=0.007)  # off centre: every block, both families of indices
    Rules.of.cache_clear()
    alone = Operator(p, Resolution(*coarse, 60)).matrices([300 + 5j, 40 + 80j])
    Operator(replace(p, viscosity=0.3), Resolution(*coarse, 130)).matrix(1.0)
    again = Operator(p, Resolution(*coarse, 60)).matrices([300 + 5j, 40 + 80j])
    assert all(np.array_equal(a, b) for a, b in zip(alone, again))
    assert Rules.of.cache_info().hits >= 2 and len(Rules.of(6, 32, p.immersion, p.tank_depth).tables) >= 3


def test_lower_half_plane_holds_no_zero_even_at_a_coarse_quadrature():
    """Passivity up to the third beam mode (in vacuo 11113 rad/s): the box |Re omega| <= 12000,
    -12000 <= Im omega <= -1 holds no zero of F, at 32 points as at 64: the exponentials of q
    are integrated against the basis exactly (beamgen.tank.product), so the quadrature does not
    enter there. The count can fail: the box's mirror image about the real axis, cut to
    150 <= Re omega <= 400, holds the first beam mode and counts it."""
    for points in (32, 64):
        F = CoupledModel(PAPER, Resolution(6, points, 51)).characteristic().at(None)
        assert winding_number(F, Box(-12000.0, 12000.0, -12000.0, -1.0).vertices()).count == 0
    assert winding_number(F, Box(150.0, 400.0, 1.0, 60.0).vertices()).count == 1


def test_the_hermitian_part_of_T_is_positive_definite_below_the_real_axis():
    """Passive by construction: where Im omega < 0, Re(c^H T c) > 0 for every c, so T is not
    singular there. The beam's j omega G_b = sum psi psi^T s/(m l (omega_k^2 + s^2)),
    s = j omega, has a real part >= 0 where Re s > 0; the fluid's Galerkin block (test functions
    equal to the trial ones) is the power put into a viscous fluid. Sampled on the passivity
    box, with the rest's cut from it (Resolution.reaching: beyond the cut the rest is expanded in
    omega, valid where |omega|/nu is small against k^2); and it can fail: at the first beam
    mode T is singular, so (T + T^H)/2 is not definite."""
    operator = Operator(PAPER, Resolution(6, 32, 51).reaching(PAPER, 2e4))

    def margin(omega: complex) -> float:
        T = operator.matrix(omega)[0]
        return float(np.linalg.eigvalsh((T + T.conj().T) / 2).min() / np.abs(T).max())

    depths = (-0.01, -1.0, -10.0, -100.0, -1e3, -1.2e4)
    grid = [complex(x, y) for x in np.linspace(-12000.0, 12000.0, 13) for y in depths]
    assert min(margin(w) for w in grid) > 1e-4
    root = solve(PAPER, Box(150.0, 400.0, 1.0, 60.0), operator.resolution, operator=operator).modes[0].omega
    assert margin(root) < -1e-3


SAMPLES = (-12000.0 - 0.01j, 240.0 - 1.0j, 3000.0 - 3000.0j, 0.0 - 12000.0j, 50.0 - 30.0j)


@pytest.mark.parametrize("parameters, resolution, beyond_dissipative", [
    (PAPER, Resolution(6, 32, 51), True), (TankParameters(position=0.007), Resolution(6, 32, 51), True),
    (PAPER, Resolution(4, 8, 15), False), (WATER, Resolution(), True)])
def test_the_steady_tail_is_positive_definite_and_the_rest_of_T_is_dissipative(parameters, resolution,
                                                                               beyond_dissipative):
    """T = tail + rest + kept: the tail (Operator.steady_tail, free of omega) is the steady sum
    over n > n_max and must be positive definite, which its discretisation is by a margin far
    above rounding (at the centre, off centre with every block, coarse, in water); it is
    symmetric to rounding. The kept indices' exact Green's functions and the beam's lossless
    compliance have a Hermitian part >= 0 below the real axis (sampled on the passivity box). The
    indices beyond n_max as T holds them, tail plus their unsteady rest (beamgen.tank.rest, its
    cut from the samples' reach), stand for a sum of dissipative terms, and are dissipative too,
    except in the coarse series: at n_max 15 (layer resolution 0.2 at 12000 1/s) they fall
    2e-4 of the tail short at -12000 - 0.01j (the rest's grid weights are not all positive)."""
    operator = Operator(parameters, resolution.reaching(parameters, 2e4))
    tail = operator.steady_tail()
    size = resolution.size
    assert np.abs(tail - tail.T).max() <= 1e-10 * np.abs(tail).max()
    assert operator.passivity_margin() > 1e-7
    short = []
    for omega in SAMPLES:
        beyond = tail.astype(complex)
        for block, (value, _) in operator.rest.values(np.array([omega])).items():
            part = slice(0, size) if block[0] == "x" else slice(size, 2 * size)
            beyond[part, part] += value[0]
        kept = operator.matrix(omega)[0] - beyond
        assert np.linalg.eigvalsh((kept + kept.conj().T) / 2).min() >= -1e-12 * np.abs(kept).max()
        short.append(np.linalg.eigvalsh((beyond + beyond.conj().T) / 2).min() / np.abs(tail).max())
    assert (min(short) >= 0) == beyond_dissipative


def test_the_passivity_margin_catches_an_error_in_the_steady_sum():
    """The tail is a small difference of the closed-form steady sum and its first terms: an
    error of 1e-3 in the sum's Galerkin matrix (as a poor quadrature of its smooth part would
    make) leaves it indefinite, and the margin says so."""
    assert Operator(PAPER, Resolution(6, 32, 51)).passivity_margin() > 0
    operator = Operator(PAPER, Resolution(6, 32, 51))
    for block in operator.blocks:
        operator._steady[block] = operator._steady[block] * (1 - 1e-3)
    assert operator.passivity_margin() < 0


def test_an_automatic_quadrature_is_raised_until_the_tail_is_positive_definite():
    """In water at n_max 3000, 64 points leave the tail indefinite (the quadrature's error of the
    steady sum decides its sign there); with_passive_quadrature doubles them once, and leaves
    a resolution whose margin is already positive as it is."""
    resolution = Resolution(12, 64, 3000)
    assert Operator(WATER, resolution).passivity_margin() < 0
    operator = with_passive_quadrature(WATER, resolution)
    assert operator.resolution == replace(resolution, points=128) and operator.passivity_margin() > 0
    assert with_passive_quadrature(PAPER, Resolution()).resolution == Resolution()


def test_cancelled_indices_grow_past_the_first_guess_until_two_hold_no_tank_mode():
    """Up to 21 1/s, nu beta_n^2 <= 21 only for n <= 2, but index 3's lowest tank mode lies at
    20.27 1/s: pole_indices takes index 3 in, and leaves a given n_poles as it is."""
    box = Box(-3.0, 5.0, 1.0, 21.0)
    assert certificate.pole_indices(PAPER, box) == (3, ((4, 0), (5, 0)))
    assert certificate.pole_indices(PAPER, box, n_poles=2) == (2, ((3, 1), (4, 0)))




def _water_fem(mode: int = 1) -> dict:
    """The FEM's water beam mode ``mode`` (cut mesh crowded to the beam, the tip and the bottom),
    at 32-128 cells and extrapolated: docs/coupled_water_fem.csv, from studies/coupled_water.py."""
    rows = list(csv.DictReader(open(ROOT / "docs" / "coupled_water_fem.csv")))
    return {r["cells"]: r for r in rows if r["mode"] == str(mode)}


def test_automatic_series_covers_the_stokes_layer_and_a_short_one_is_flagged():
    """Resolution.covering raises n_max just to LAYER_TARGET at the reach, never lowers it, and
    sets the rest's cut from the reach; glycerine's Table 1 needs no more than the default
    n_max. In water, n_max 100 (layer resolution 0.95 at beam mode 1) is within 5e-4 of the
    FEM's extrapolated Q with the cut from the region; with the rest's first-order part alone
    (no cut) it is more than 5% off, and flagged, and so is n_max 25 (0.24) with the cut."""
    reach = 3000.0
    automatic = Resolution().covering(WATER, reach)
    assert layer_resolution(WATER, automatic.n_max, reach) >= LAYER_TARGET
    assert layer_resolution(WATER, automatic.n_max - 1, reach) < LAYER_TARGET
    assert automatic.cut == Resolution().reaching(WATER, reach).cut
    assert Resolution(n_max=5000).covering(WATER, reach).n_max == 5000
    assert Resolution().covering(PAPER, 100.0) == Resolution().reaching(PAPER, 100.0)
    fem = float(_water_fem()["extrapolated"]["Q"])
    errors, flagged = [], []
    for resolution in (Resolution(8, 32, 100).reaching(WATER, 400.0), Resolution(8, 32, 100),
                       Resolution(8, 32, 25).reaching(WATER, 400.0)):
        model = CoupledModel(WATER, resolution)
        root, ok = batched_newton(lambda w, rows: model.log_and_dlog(w)[1], np.array([263.4 + 3.6j]), 1e-13, 1e-10,
                                  40)
        assert ok[0]
        errors.append(abs(root[0].real / (2 * root[0].imag) / fem - 1))
        flagged.append(model.operator.layer_resolution(root[0]) < LAYER_RESOLVED)
    assert errors[0] < 5e-4 and errors[1] > 0.05 and errors[2] > 0.01
    assert flagged == [False, True, True]


@pytest.mark.parametrize("number, box", [(1, Box(150.0, 400.0, -30.0, 60.0)), (2, Box(3000.0, 3300.0, -30.0, 60.0))])
def test_water_beam_modes_are_the_graded_fems_extrapolation(number, box):
    """Water's two beam modes, each certified at a coarse basis with the automatic series: within
    0.1% of the FEM's extrapolated Re omega and 1% of its Q (the issue's bounds; how far the
    default resolution lies from them is in docs/coupled_model.md), and resolved."""
    solution = solve(WATER, box, Resolution(8, 32).covering(WATER, box.reach))
    assert solution.certificate.complete and len(solution.modes) == 1
    mode, fem = solution.modes[0], _water_fem(number)["extrapolated"]
    assert abs(mode.omega.real / float(fem["omega_re"]) - 1) < 1e-3
    assert abs(mode.omega.real / (2 * mode.omega.imag) / float(fem["Q"]) - 1) < 1e-2
    assert mode.layer_resolved


def test_a_shallow_beam_tends_to_the_cantilever_like_one_over_log_immersion():
    """Stokes' paradox: a wetted length l_w at the tip (mode value psi(l) = 2 for int psi^2 = l)
    with its image across the surface loads the beam with Z = 2 pi mu/log(1/(k l_w)) to leading
    order (half the oscillating 2-D Stokes drag 4 pi mu/log(1/(k a)) of a small body, Stokes
    1851), so d = |omega/omega_1 - 1| = 4 pi mu/(m l omega_1 log(1/(k l_w))) and 1/d grows
    linearly in log(1/l_w) with slope m l omega_1/(4 pi mu), 18.5 in the paper's case. The
    model's slope between 3 um and 1 um is within 2% of it, below (the next order raises it
    towards the limit); no power law fits (d falls by only 16% over the decade)."""
    p = PAPER
    vacuum = float(cantilever.angular_frequency(1, p.E, p.width, p.thickness, p.rho_beam, p.length))
    distance = []
    for immersion in (3e-6, 1e-6):
        modes = solve(replace(p, immersion=immersion), Box(0.8 * vacuum, 1.2 * vacuum, -0.05 * vacuum, 0.3 * vacuum))
        assert modes.certificate_complete and len(modes.modes) == 1
        distance.append(abs(modes.modes[0].omega / vacuum - 1))
    slope = (1 / distance[1] - 1 / distance[0]) / np.log(3.0)
    predicted = p.rho_beam * p.thickness * p.length * vacuum / (4 * np.pi * p.viscosity)
    assert 0.98 * predicted < slope < predicted and 0.8 < distance[1] / distance[0] < 0.9


@pytest.mark.parametrize("n", [1.0, 3.0])
def test_the_tank_factor_at_q_zero_is_its_mean_about_it_and_a_contour_through_it_counts(n, monkeypatch):
    """f_n is entire where q = 0 (omega = j nu beta_n^2), but M_n is singular there and f_n'/f_n
    loses 1e-16 beta^2/|q^2| of itself beside it. tank_factor takes the mean of two points about
    it (model.MERGED): f_n'/f_n there equals its mean over a circle about the point (the mean
    value property) to 1e-7, a box edge through the point counts the box's tank modes as the
    edge just above does, and without the mean (MERGED 0) that count fails on the singular M_n."""
    from beamgen.tank import model

    nu = PAPER.kinematic_viscosity
    at = 1j * nu * (n * np.pi / PAPER.tank_width) ** 2
    circle = at + 1e-3 * abs(at) * np.exp(2j * np.pi * np.arange(16) / 16)
    mean = np.mean(model.tank_factor(PAPER, circle, n)[1])
    log, dlog = model.tank_factor(PAPER, at, n)
    assert np.isfinite(log) and abs(dlog - mean) < 1e-7 * abs(mean)
    factor = certificate._tank_factor(PAPER, n, False).at(None)
    through = winding_number(factor, Box(-1.0, 1.0, 0.5, at.imag).vertices()).count
    above = winding_number(factor, Box(-1.0, 1.0, 0.5, at.imag * (1 + 1e-4)).vertices()).count
    assert through == above
    monkeypatch.setattr(model, "MERGED", 0.0)
    with pytest.raises(np.linalg.LinAlgError):
        winding_number(factor, Box(-1.0, 1.0, 0.5, at.imag).vertices())
