"""Shared helpers: random complex evaluation points for the symbolic checks, and the paper's
spectrum (solved once per run)."""

from __future__ import annotations

import random

import mpmath
import pytest
import sympy as sp

from beamgen.derive import symbols as s

DPS = 40  # digits for every mpmath check of a closed form


# The files whose checks derive the same SymPy expressions (beamgen.derive caches each per
# process), the drift check's in-process regeneration among them: `make test` (--dist loadgroup)
# runs them on one worker, so each derivation is made once per run. The files that use the
# session's paper_spectrum (7 s) share a worker likewise. Every other file is a group of its
# own, as with --dist loadfile.
SYMBOLIC = frozenset({
    "test_beam_derivation.py", "test_codegen.py", "test_errata.py", "test_fluid_derivation.py",
    "test_generated.py", "test_quasi_static.py", "test_rigid_tank.py", "test_safe_system.py",
    "test_tank_green.py", "test_plate_green.py",
})
PAPER_SPECTRUM = frozenset({"test_complete_spectra.py", "test_figures.py", "test_solver.py"})


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    for item in items:
        name = item.path.name
        group = "symbolic" if name in SYMBOLIC else "paper-spectrum" if name in PAPER_SPECTRUM else name
        item.add_marker(pytest.mark.xdist_group(group))


@pytest.fixture(scope="session")
def paper_spectrum():
    """The tank model's 24 lowest modes of the paper's case."""
    from beamgen.paper.solver import solve
    from beamgen.parameters import TankParameters

    return solve(TankParameters(), 24)


@pytest.fixture(autouse=True)
def _precision():
    with mpmath.workdps(DPS):
        yield


def random_point(seed: int, upper: bool = True) -> dict:
    """Random parameters of order one and a random complex omega, with consistent
    auxiliaries: beta, nu, EI, mass, Omega (any fourth root), q and delta = j q."""
    rng = random.Random(seed)
    u = lambda lo, hi: mpmath.mpf(rng.uniform(lo, hi))  # noqa: E731
    p = {
        s.E: u(1, 3), s.rho_beam: u(1, 3), s.width: u(0.5, 1.5), s.thickness: u(0.5, 1.5),
        s.rho_fluid: u(0.5, 2), s.viscosity: u(0.2, 2), s.tank_width: u(1, 2), s.tank_depth: u(1, 2),
        s.load_width: u(0.5, 1.5), s.n: rng.randint(1, 3), s.A: 1,
    }
    p[s.immersion] = p[s.tank_depth] * u(0.2, 0.9)
    p[s.length] = p[s.immersion] + u(0.3, 1.5)
    p[s.position] = p[s.tank_width] * u(0.1, 0.9)
    sign = 1 if upper else -1
    p[s.omega] = mpmath.mpc(rng.uniform(-3, 3), sign * rng.uniform(0.2, 3))
    for sym, expr in s.DERIVED.items():
        p[sym] = evaluate(expr, p)
    p[s.Omega] = mpmath.root(p[s.mass] * p[s.omega] ** 2 / p[s.EI], 4)
    p[s.q] = mpmath.sqrt(p[s.beta] ** 2 + 1j * p[s.omega] / p[s.nu])
    p[s.delta] = 1j * p[s.q]
    return p


_LAMBDIFIED: dict = {}  # (expression, argument names) -> its mpmath function, made once per run


def evaluate(expr, point: dict):
    """Evaluate a SymPy expression (or Matrix) at ``point`` with mpmath. The lambdified
    function is kept: lambdify costs seconds on M9, and the checks evaluate the same
    expressions at several random points."""

    names = tuple(sorted(point, key=str))
    key = (sp.ImmutableMatrix(expr) if isinstance(expr, sp.MatrixBase) else expr, names)
    f = _LAMBDIFIED.get(key)
    if f is None:
        f = _LAMBDIFIED[key] = sp.lambdify(names, expr, modules=[{"Phi": mp_phi}, "mpmath"])
    return f(*[point[k] for k in names])


def mp_phi(k, x):
    """phi_k(x) in mpmath, from its definition (exp(x) - sum_{m<k} x^m/m!)/x^k."""
    k = int(k)
    partial = sum(x**m / mpmath.factorial(m) for m in range(k))
    return (mpmath.exp(x) - partial) / x**k


def close(a, b, tol=mpmath.mpf(10) ** (-25)) -> bool:
    """|a - b| <= tol * max(|a|, |b|, tiny)."""
    scale = max(abs(a), abs(b), mpmath.mpf(10) ** (-DPS))
    return abs(a - b) <= tol * scale


SEEDS = [(seed, upper) for seed in range(3) for upper in (True, False)]
