"""Product integration of the kernel's exponentials against the coupled model's basis
(beamgen.tank.product), each rule against an independent value: mpmath quadrature, a closed
form, or an exact identity."""

from __future__ import annotations

import mpmath
import numpy as np
import pytest
from scipy import special

from beamgen.tank import product
from beamgen.tank.basis import CORNER, TIP, basis, norms

SIZE = 4


def _polynomial(i: int, t: mpmath.mpf) -> mpmath.mpf:
    return mpmath.jacobi(i, CORNER, TIP, t) / norms(SIZE, CORNER, TIP)[i]


def _correlation_exact(i: int, j: int, r: mpmath.mpf) -> mpmath.mpf:
    """C_ij(r) by mpmath in the variables u = 1 + tau and v = 1 - r - tau, in which the
    endpoint factors are exact (tau itself rounds 1 + tau to zero next to the tip)."""
    a, b, h = CORNER, TIP, 1 - r / 2

    def left(u):
        return (_polynomial(j, u - 1) * (2 - u) ** a * u**b * _polynomial(i, u - 1 + r) * (2 - u - r) ** a
                * (u + r) ** b)

    def right(v):
        return (_polynomial(j, 1 - r - v) * (r + v) ** a * (2 - r - v) ** b * _polynomial(i, 1 - v) * v**a
                * (2 - v) ** b)

    # breakpoints at r, 10 r, 100 r, ..., where the factors that meet at r = 0 vary, and near
    # the endpoint singularity
    points = [0] + sorted({r * 10**k for k in range(16) if r * 10**k < h} | {x for x in (1e-6, 1e-3) if x < h}) + [h]
    return mpmath.quad(left, points) + mpmath.quad(right, points)


@pytest.mark.parametrize("target", [1e-7, 0.3, 1.99])
def test_correlation_is_mpmaths_at_near_singular_and_ordinary_distances(target):
    """Near rho = 0 the factors (1 + tau)^b and (1 + tau + rho)^b nearly meet (C goes like
    log rho); near rho = 2 the interval shrinks to a point."""
    C = product.correlation(SIZE, CORNER, TIP)
    k = int(np.argmin(np.abs(C.rho - target)))
    with mpmath.workdps(18):
        for i, j in ((1, 2), (3, 0)):
            want = float(_correlation_exact(i, j, mpmath.mpf(C.rho[k])))
            assert abs(C.values[k, i, j] - want) <= 1e-11 * abs(want), (i, j)


@pytest.mark.parametrize("kappa", [0.0, 1.0, 40 + 40j, 3e3 + 3e3j, 1e5])
def test_end_rule_gives_kummers_function(kappa):
    """int (1 - t)^a (1 + t)^b exp(-kappa (1 - t)) dt = 2^(a + b + 1) B(a + 1, b + 1)
    M(a + 1, a + b + 2, -2 kappa) (M Kummer's confluent function), from t = 1 - 2 x; and
    its twin at the tip. Large kappa is the Stokes layer of water's beam modes."""
    a, b = CORNER, TIP
    rule = product.end_rule(a, b)
    with mpmath.workdps(30):
        for near, far, distance in ((a, b, rule.from_top), (b, a, rule.from_tip)):
            want = complex(2 ** (near + far + 1) * mpmath.beta(near + 1, far + 1)
                           * mpmath.hyp1f1(near + 1, near + far + 2, -2 * mpmath.mpc(kappa)))
            got = np.sum(rule.w * np.exp(-kappa * distance))
            assert abs(got - want) <= 1e-12 * abs(want), (near, kappa)


def test_correlation_integrates_to_the_product_of_the_basis_means():
    """int_0^2 C_ij + C_ji drho covers the square [-1, 1]^2: (int phi_i)(int phi_j)."""
    C = product.correlation(SIZE, CORNER, TIP)
    total = np.einsum("r,rij->ij", C.w, C.values)
    t, w = special.roots_jacobi(40, CORNER, TIP)
    means = basis(SIZE, t) @ w
    assert np.abs(total + total.T - np.outer(means, means)).max() <= 1e-12


def test_triangle_integral_of_legendre_polynomials_is_the_duffy_rule():
    """With a = b = 0 the basis is Legendre's and the triangle integral
    int int_{t > tau} P_i(t) P_j(tau) exp(-kappa (t - tau)) is smooth: a tensor Gauss rule on the
    triangle mapped to the square (Duffy) gives it to rounding, against the correlation's
    Laplace transform."""
    kappa = 5 + 5j
    C = product.correlation(SIZE, 0.0, 0.0)
    got = np.einsum("r,r,rij->ij", C.w, np.exp(-kappa * C.rho), C.values)
    x, w = special.roots_legendre(40)
    u, v = np.meshgrid((x + 1) / 2, (x + 1) / 2, indexing="ij")
    weights = np.outer(w, w) / 4
    # the triangle -1 <= tau <= t <= 1 as t = -1 + 2 u, tau = -1 + 2 u v, 0 <= u, v <= 1
    t, tau = -1 + 2 * u, -1 + 2 * u * v
    jacobian = 4 * u
    P = basis(SIZE, t, 0.0, 0.0)
    Q = basis(SIZE, tau, 0.0, 0.0)
    want = np.einsum("ikl,jkl,kl->ij", P, Q, weights * jacobian * np.exp(-kappa * (t - tau)))
    assert np.abs(got - want).max() <= 1e-12 * np.abs(want).max()


@pytest.mark.parametrize("rates", [
    np.array([1e-3, 0.5 + 0.2j]),  # every node by the Taylor series
    np.array([1.0, 20 + 5j, 3 + 8j, 230 + 230j]),  # the series, exponentials and their mirrors
    np.array([50.0, 3e3 + 3e3j, 1e4 + 1e4j, 4e2 - 1e2j]),  # most mirrors below CUTOFF, exp(-kappa span) under
    np.array([60.0, 3e3 + 3e3j, 1e4 + 1e4j]),  # every mirror beyond CUTOFF: left out
])
def test_mirrored_sum_is_the_plain_exponential_sum(rates):
    """Mirrored (the mirror images by division, the nodes near d = 0 by their Taylor moments)
    against numpy's exponentials at every node and mirror, on the correlation rule's distances."""
    C = product.correlation(SIZE, CORNER, TIP)
    d = C.near
    rng = np.random.default_rng(7)
    X, Y = rng.standard_normal((d.size, 3)), rng.standard_normal((d.size, 3))
    mirrored = product.Mirrored(d, 2.0, X, Y)
    G, (split, mirrors) = mirrored.exponentials(rates)
    got = G @ mirrored.matrix((split, mirrors))
    with np.errstate(under="ignore"):
        want = np.exp(-np.multiply.outer(rates, d)) @ X + np.exp(-np.multiply.outer(rates, 2 - d)) @ Y
    assert 0 < split <= d.size
    assert mirrors == (rates.real.min() * (2 - d.max()) <= product.CUTOFF)
    assert np.abs(got - want).max() <= 1e-13 * np.abs(want).max()
