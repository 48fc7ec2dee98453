"""The finite-element count: the argument principle on det(A - lam B) against a dense
eigensolver, and its failure when the eigenvalues it is given miss one."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sl

from beamgen import TankParameters
from beamgen.fem.count import count_inside, log_det, permutation_parity
from beamgen.fem.eigen import nearest, scaled, solve_fem
from beamgen.fem.model import assemble

COARSE = 8  # cells across: 643 unknowns, small enough for a dense eigensolver


@pytest.fixture(scope="module")
def pencil():
    return assemble(TankParameters(), COARSE)


@pytest.fixture(scope="module")
def every_eigenvalue(pencil):
    """Every finite lam of the pencil, by LAPACK's QZ on the dense matrices."""
    _, A, B = scaled(pencil, 0j)
    values = sl.eigvals(A.toarray(), B.toarray())
    return values[np.isfinite(values)]


def test_log_det_is_numpys_slogdet():
    rng = np.random.default_rng(3)
    import scipy.sparse as sps

    A = sps.random(30, 30, density=0.3, random_state=rng) + sps.eye(30)
    B = sps.diags(rng.random(30))
    z = 0.7 + 1.3j
    sign, magnitude = np.linalg.slogdet((A - z * B).toarray())
    value = log_det(A.tocsc(), B.tocsc(), z)
    assert value.real == pytest.approx(magnitude, rel=1e-12)
    assert abs(np.exp(1j * value.imag) - sign) < 1e-10


def test_permutation_parity():
    assert permutation_parity(np.array([0, 1, 2])) == 0
    assert permutation_parity(np.array([1, 0, 2])) == 1
    assert permutation_parity(np.array([1, 2, 0])) == 0


@pytest.mark.parametrize("target, modes", [(0j, 3), (0j, 8), (240 + 28j, 1), (400 + 0j, 3)])
def test_count_is_the_dense_eigensolvers(pencil, every_eigenvalue, target, modes):
    """solve_fem's count of its disc equals the number of QZ eigenvalues in it, on the real
    axis's symmetric circle (target 0) and off it; ARPACK found them all."""
    result = solve_fem(TankParameters(), modes, COARSE, target)
    inside = int(np.sum(abs(-1j * every_eigenvalue - target) < result.radius))
    assert result.complete and result.count.resolved
    assert result.count.counted == result.count.found == inside
    assert len(result.modes) == modes


@pytest.mark.parametrize("missed", [0, 1])
def test_the_count_sees_an_eigenvalue_arpack_missed(pencil, missed):
    """Deflating all but one of the eigenvalues in the disc, the count stays the disc's:
    the missing one (deep inside, 0; near the edge, 1) leaves the residual phase unresolved,
    and the count does not equal what was found."""
    raw = nearest(pencil, 0j, 40)
    result = solve_fem(TankParameters(), 3, COARSE)
    lam = sorted((1j * m.omega for m in raw), key=abs)
    known = np.array(lam[:missed] + lam[missed + 1:])
    _, A, B = scaled(pencil, 0j)
    count = count_inside(A, B, 0j, result.radius, known)
    assert not count.resolved and count.found == result.count.found - 1
    if missed == 0:  # deep inside: the winding is clean
        assert count.counted == result.count.counted
