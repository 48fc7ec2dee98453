"""The generated NumPy module against lambdify, against its mpmath twin, and its safety."""

from __future__ import annotations

import mpmath
import numpy as np
import pytest
import sympy as sp

from beamgen import TankModel, TankParameters
from beamgen.cantilever import angular_frequency
from beamgen.derive import rigid_tank, tank
from beamgen.derive import symbols as s
from beamgen.generated_modules import load

ARGS = (s.omega, s.n) + s.TANK_PARAMETERS


@pytest.fixture(scope="module")
def module():
    return load("tank")


@pytest.fixture(scope="module")
def mp_module():
    return load("tank_mp")


def _numpy_phi(k, x):
    """phi_1 and phi_2 from their definitions (the sample points keep |x| away from 0)."""
    x = np.asarray(x, dtype=complex)
    return {1: np.expm1(x) / x, 2: (np.expm1(x) - x) / x**2}[int(k)]


def lambdified(expr):
    """A plain lambdify of the derived expression (no cse), with the auxiliaries computed
    here independently of the generated code."""
    aux = [s.beta, s.nu, s.EI, s.mass, s.Omega, s.q, s.dOmega, s.dq]
    f = sp.lambdify(list(ARGS) + aux, expr, modules=[{"Phi": _numpy_phi}, "numpy"])

    def call(omega, n, *params):
        values = dict(zip(ARGS, (omega, n) + tuple(params)))
        beta = n * np.pi / values[s.tank_width]
        nu = values[s.viscosity] / values[s.rho_fluid]
        EI = values[s.E] * values[s.width] * values[s.thickness] ** 3 / 12
        mass = values[s.rho_beam] * values[s.width] * values[s.thickness]
        Omega = (mass * omega**2 / EI + 0j) ** 0.25
        Omega = Omega * 1j ** np.mod(-np.floor(np.angle(Omega) / (np.pi / 2)), 4)  # into [0, pi/2)
        q = np.sqrt(beta**2 + 1j * omega / nu)
        return f(omega, n, *params, beta, nu, EI, mass, Omega, q, Omega / (2 * omega), 1j / (2 * nu * q))

    return call


def sample_points(rng, count):
    params = TankParameters().as_arguments()
    omegas = rng.uniform(-900, 900, count) + 1j * rng.uniform(-50, 300, count)
    return omegas, params


def relative_difference(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return np.max(np.abs(a - b)) / np.max(np.abs(b))


@pytest.mark.parametrize("name", ["augmented_matrix", "augmented_matrix_domega", "frequency_matrix", "log_scale",
                                  "rigid_tank_matrix", "rigid_tank_determinant", "rigid_tank_determinant_domega"])
def test_generated_equals_lambdify(module, name):
    """Generated (cse'd) code agrees with a plain lambdify of the same expressions to 1e-10."""
    system = tank.safe_system()
    expr = {"augmented_matrix": lambda: system.matrix,
            "augmented_matrix_domega": lambda: system.matrix.applyfunc(tank.d_domega),
            "frequency_matrix": lambda: system.frequency_matrix,
            "log_scale": lambda: system.log_scale,
            "rigid_tank_matrix": rigid_tank.matrix,
            "rigid_tank_determinant": rigid_tank.characteristic,
            "rigid_tank_determinant_domega": lambda: tank.d_domega(rigid_tank.characteristic())}[name]()
    reference = lambdified(expr)
    omegas, params = sample_points(np.random.default_rng(1), 6)
    worst = 0.0
    for omega in omegas:
        for n in (1, 2, 3):
            ours = getattr(module, name)(omega, n, *params)
            theirs = np.asarray(reference(omega, n, *params), dtype=complex)
            worst = max(worst, relative_difference(ours, theirs))
    assert worst <= 1e-10


def test_total_derivative_is_sympys_chain_rule():
    """tank.d_domega (one pass over the expression graph, memoised) equals the chain rule by
    sp.diff, d/domega + dq/domega d/dq + dOmega/domega d/dOmega, on entries of M9 from each
    kind of row and on the rigid tank's determinant, at random sample points."""
    system = tank.safe_system()
    chain = lambda e: sp.diff(e, s.omega) + sp.diff(e, s.q) * s.dq + sp.diff(e, s.Omega) * s.dOmega  # noqa: E731
    memo: dict = {}
    entries = [system.matrix[i, j] for i, j in ((0, 0), (2, 5), (5, 1), (7, 6), (3, 8), (8, 0), (8, 8))]
    entries.append(rigid_tank.characteristic())
    ours = lambdified(sp.Matrix([[tank.d_domega(e, memo) for e in entries]]))
    theirs = lambdified(sp.Matrix([[chain(e) for e in entries]]))
    omegas, params = sample_points(np.random.default_rng(2), 3)
    worst = max(relative_difference(ours(omega, n, *params), theirs(omega, n, *params))
                for omega in omegas for n in (1, 2))
    assert worst <= 1e-12


def test_broadcasting(module):
    """Functions broadcast over omega, n and every parameter."""
    params = list(TankParameters().as_arguments())
    omega = np.array([[100 + 10j], [300 + 1j]])
    params[6] = np.array([0.01, 0.1, 1.0])  # viscosity
    M = module.augmented_matrix(omega, 2, *params)
    assert M.shape == (2, 3, 9, 9) and M.dtype == np.complex128
    single = module.augmented_matrix(omega[1, 0], 2, *[p if np.ndim(p) == 0 else p[2] for p in params])
    assert np.allclose(M[1, 2], single, rtol=1e-14, atol=0)


def vacuum_mode(k: int, p: TankParameters) -> float:
    return angular_frequency(k, p.E, p.width, p.thickness, p.rho_beam, p.length)


def scan_points():
    """Viscosity 1e-3..10 Pa s; |omega| up to the 30th in-vacuo mode; upper half plane."""
    p = TankParameters()
    top = vacuum_mode(30, p)
    points = []
    for viscosity in (1e-3, 1e-2, 1e-1, 1.0, 10.0):
        for magnitude in np.geomspace(1.0, top, 5):
            for angle in (0.02, 0.5, 1.2, np.pi / 2, 2.5):
                for n in (1, 2, 7):
                    points.append((viscosity, magnitude * np.exp(1j * angle), n))
    return points


def stokes_ratio(viscosity: float, omega: complex, n: int, p: TankParameters) -> float:
    """nu beta^2/|omega|: large in the quasi-static corner where the two fluid families merge."""
    beta = n * np.pi / p.tank_width
    return viscosity / p.rho_fluid * beta**2 / abs(omega)


def test_scan_is_finite_and_matches_mpmath(module, mp_module):
    """No inf/NaN anywhere in viscosity 1e-3..10 Pa s and |omega| up to the 30th in-vacuo mode,
    and det(M9) agrees with the mpmath twin at 30 digits (same scaling) to 1e-9 everywhere
    through TankModel.

    The raw generated module loses about (nu beta^2/|omega|)^3 eps in the quasi-static corner,
    where the vortical and potential families merge (q -> beta); TankModel evaluates points with
    nu beta^2/|omega| > 100 by the mpmath twin. The test pins both: the raw module to 1e-9
    where the ratio is <= 100 and below 1e-2 beyond; TankModel to 1e-9 everywhere."""
    base = TankParameters()
    worst_regular, worst_corner, worst_model = 0.0, 0.0, 0.0
    models = {}
    for viscosity, omega, n in scan_points():
        params = TankParameters.from_mapping({"viscosity": viscosity}, base)
        args = params.as_arguments()
        M = module.augmented_matrix(omega, n, *args)
        assert np.isfinite(M).all(), (viscosity, omega, n)
        with mpmath.workdps(30):
            log_ref = complex(mpmath.log(mpmath.det(mp_module.augmented_matrix(omega, n, *args))))

        def error(matrix):
            sign, logabs = np.linalg.slogdet(matrix)
            assert sign != 0 and np.isfinite(logabs)
            return abs(np.exp(np.log(sign) + logabs - log_ref) - 1)

        raw = error(M)
        if stokes_ratio(viscosity, omega, n, params) <= 100:
            worst_regular = max(worst_regular, raw)
        else:
            worst_corner = max(worst_corner, raw)
        model = models.setdefault(viscosity, TankModel(params))
        worst_model = max(worst_model, error(model.augmented_matrix(omega, n)))
    assert worst_regular < 1e-9, worst_regular
    assert worst_corner < 1e-2, worst_corner
    assert worst_model < 1e-9, worst_model


def test_log_derivative_matches_finite_differences():
    """D'/D from the generated entry derivatives agrees with central differences of log D."""
    D = TankModel().characteristic()
    for omega, n in [(700 + 40j, 2), (30j + 5, 1), (2000 + 3j, 4)]:
        h = 1e-4 * abs(omega)
        fd = (D.log(omega + h, n) - D.log(omega - h, n)) / (2 * h)
        fd = fd.real + 1j * np.angle(np.exp(1j * fd.imag * 2 * h)) / (2 * h)
        assert abs(D.dlog(omega, n) - fd) <= 1e-5 * abs(fd)


def test_paper_log_derivative_matches_finite_differences():
    """d(log det M)/domega of the paper's 8x8 M (Schur complement of the generated M9 and its
    entry derivatives) agrees with central differences of log det M."""
    paper = TankModel(TankParameters(position=0.0071)).characteristic("paper")
    for omega, n in [(700 + 40j, 2), (30j + 5, 1), (2000 + 3j, 3)]:
        h = 1e-4 * abs(omega)
        fd = (paper.log(omega + h, n) - paper.log(omega - h, n)) / (2 * h)
        fd = fd.real + 1j * np.angle(np.exp(1j * fd.imag * 2 * h)) / (2 * h)
        assert abs(paper.dlog(omega, n) - fd) <= 1e-5 * abs(fd)


def test_blocked_evaluation_fills_every_entry():
    """TankModel evaluates long batches in blocks written into one array (``out=``): the
    result equals one unblocked call, structural zeros included, even over a stale buffer."""
    model = TankModel()
    rng = np.random.default_rng(7)
    omegas = rng.uniform(1, 2000, 3 * model.CHUNK + 5) + 1j * rng.uniform(0, 200, 3 * model.CHUNK + 5)
    blocked = model.augmented_matrix(omegas, 2)
    whole = load("tank").augmented_matrix(omegas, 2, *model.parameters.as_arguments())
    assert np.array_equal(blocked, whole)
    stale = np.full_like(whole, np.nan)
    load("tank").augmented_matrix(omegas, 2, *model.parameters.as_arguments(), out=stale)
    assert np.array_equal(stale, whole)


def test_phi_mixes_series_and_recursion(mp_module):
    """_phi uses the series where |x| < 1 and the recursion elsewhere, in one array: both
    agree with the mpmath twin's phi at 1e-14 on either side of |x| = 1."""
    rng = np.random.default_rng(3)
    x = rng.uniform(0.2, 3, 40) * np.exp(2j * np.pi * rng.uniform(size=40))
    generated = load("tank")._phi
    for k in (1, 2):
        values = generated(k, x)
        reference = np.array([complex(mp_module._phi(k, xi)) for xi in x])
        assert np.max(np.abs(values / reference - 1)) < 1e-14
        assert np.array_equal(values[:3], [generated(k, xi) for xi in x[:3]])
