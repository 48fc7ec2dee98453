"""The overflow-safe system that is generated: same determinant as the paper's, analytic."""

from __future__ import annotations

import mpmath
import pytest
import sympy as sp
from conftest import SEEDS, close, evaluate, random_point

from beamgen.derive import symbols as s
from beamgen.derive import tank
from beamgen.derive.expform import bound_violations


@pytest.fixture(scope="module")
def system():
    return tank.safe_system()


def paper_characteristic(p):
    """den(Phi) * sin(beta x0) Upsilon * det M / immersion, M of (F.1)-(F.3) in global bases."""
    b = tank.beam()
    M = evaluate(tank.with_Phi(b.matrix), p)
    upsilon_sin = evaluate(tank.with_Phi(b.Upsilon), p)
    den = evaluate(tank.fluid().Phi_denominator, p)
    return den * upsilon_sin * mpmath.det(M) / p[s.immersion], mpmath.det(M)


def safe_characteristic(system, p):
    return mpmath.det(evaluate(system.matrix, p)) * mpmath.exp(evaluate(system.log_scale, p))


@pytest.mark.parametrize("seed,upper", SEEDS)
def test_determinant_equals_paper_times_known_factor(system, seed, upper):
    """det(M9) exp(log_scale) = den(Phi) sin(beta x0) Upsilon det M / immersion, both half planes."""
    p = random_point(seed, upper)
    expected, _ = paper_characteristic(p)
    assert close(safe_characteristic(system, p), expected, mpmath.mpf(10) ** -22)


@pytest.mark.parametrize("seed,upper", SEEDS[:4])
def test_schur_complement_is_paper_M(system, seed, upper):
    """Eliminating the fluid amplitude from M9 gives (F.1)-(F.3): det M = det(M8) exp(paper_log_scale)."""
    p = random_point(seed, upper)
    _, det_paper = paper_characteristic(p)
    ours = mpmath.det(evaluate(system.frequency_matrix, p)) * mpmath.exp(evaluate(system.paper_log_scale, p))
    assert close(ours, det_paper, mpmath.mpf(10) ** -22)


@pytest.mark.parametrize("seed", range(3))
def test_characteristic_function_has_no_branch(system, seed):
    """D depends on q and Omega only through q^2 and Omega^4: flipping q or rotating Omega by j
    (another branch of each square/fourth root) leaves det(M9) exp(log_scale) unchanged, so D
    is single-valued in omega and the argument principle can be applied to it."""
    p = random_point(seed, True)
    reference = safe_characteristic(system, p)
    for change in ({s.q: -p[s.q], s.delta: -p[s.delta]}, {s.Omega: 1j * p[s.Omega]}, {s.Omega: -p[s.Omega]}):
        assert close(safe_characteristic(system, p | change), reference, mpmath.mpf(10) ** -22)


def test_boundedness_check_can_fail():
    """The proof that every scaled exponential is bounded rejects an unbounded one."""
    assert bound_violations(s.q * (s.tank_depth - tank.tip) - s.q * s.immersion, tank.LIMITS, tank.CORNERS) == []
    assert bound_violations(s.q * s.tank_depth, tank.LIMITS, tank.CORNERS) != []
    assert bound_violations(-s.Omega * s.immersion * (1 + sp.I), tank.LIMITS, tank.CORNERS) != []
