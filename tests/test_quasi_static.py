"""The quasi-static form of M9's fluid column (beamgen.derive.quasi_static): the same
function as the plain form, and accurate in float64 where the plain form is not."""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest

from beamgen.generated_modules import load
from beamgen.parameters import TankParameters

NUMPY, TWIN = load("tank"), load("tank_mp")
CASES = [(position, n) for position in (0.006, 0.0071, 0.0102) for n in (20, 41, 300)]


def _omega(p: TankParameters, n: int, ratio: float, direction: complex = 0.6 + 0.8j) -> complex:
    """A point with nu beta_n^2/|omega| = ratio."""
    return p.viscosity / p.rho_fluid * (n * math.pi / p.tank_width) ** 2 / ratio * direction


@pytest.mark.parametrize("position, n", CASES)
def test_quasi_static_twin_equals_the_plain_twin(position, n):
    """At 50 digits the two forms of M9 and of its derivative agree entry by entry to the
    truncation of quasi_static_mean's series, which gains 1/(2 ratio) a term: below 1e-17 of
    the largest entry at ratio 100 (measured 1e-19), far below float64's 1e-16."""
    p = TankParameters(position=position)
    a = p.as_arguments()
    rng = np.random.default_rng(n)
    with mpmath.workdps(50):
        for ratio in (100.0, 1e4):
            z = mpmath.mpc(_omega(p, n, ratio, complex(*rng.uniform(0.1, 1.0, 2))))
            for plain, form in (("augmented_matrix", "augmented_matrix_quasi_static"),
                                ("augmented_matrix_domega", "augmented_matrix_quasi_static_domega")):
                A, B = getattr(TWIN, plain)(z, n, *a), getattr(TWIN, form)(z, n, *a)
                scale = max(abs(A[i, j]) for i in range(9) for j in range(9))
                worst = max(abs(A[i, j] - B[i, j]) for i in range(9) for j in range(9))
                assert worst <= 1e-17 * scale, (plain, ratio)


@pytest.mark.parametrize("position, n", CASES)
def test_quasi_static_form_keeps_its_digits_in_float64(position, n):
    """det M9 in float64 against the twin at 60 digits: the quasi-static form within 1e-12,
    1e-9 and 1e-6 at ratios 1e2, 1e4, 1e6 (measured: 1e-13, 2e-10, 2e-7 at worst), where
    the plain form loses about 3 digits per decade (1e-4 already at 1e4 in most cases)."""
    p = TankParameters(position=position)
    a = p.as_arguments()
    for ratio, tolerance in ((1e2, 1e-12), (1e4, 1e-9), (1e6, 1e-6)):
        w = _omega(p, n, ratio)
        with mpmath.workdps(60):
            exact = complex(mpmath.det(TWIN.augmented_matrix(mpmath.mpc(w), n, *a)))
        fast = np.linalg.det(NUMPY.augmented_matrix_quasi_static(w, n, *a))
        assert abs(fast / exact - 1) < tolerance, ratio


@pytest.mark.parametrize("j", [0, 1, 2, 5, 10])
def test_moment_function(j):
    """m_j(b) = int_0^1 t^j e^(b t) dt (series for |b| < 1, incomplete gamma beyond) against
    the closed form j!/(-b)^(j+1) (1 - e^b sum_{m<=j} (-b)^m/m!) at 40 digits, across the
    switch and far into the decay."""
    for b in (-0.3, -0.999, -1.0, -1.5, -30.0, -1000.0):
        with mpmath.workdps(40 + j):
            x = -mpmath.mpf(b)
            exact = mpmath.factorial(j) / x ** (j + 1) * (1 - mpmath.exp(-x) * sum(x**m / mpmath.factorial(m)
                                                                                     for m in range(j + 1)))
            assert abs(TWIN._moment(j, b) / exact - 1) < mpmath.mpf(10) ** -25, b
        assert abs(float(NUMPY._moment(j, b)) / float(exact) - 1) < 1e-13, b
    assert NUMPY._moment(j, 0.0) == 1 / (j + 1) and TWIN._moment(j, 0) * (j + 1) == 1
