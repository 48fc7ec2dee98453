"""Product integration: the Galerkin integrals of the kernel's exponentials against the basis.

The kernel's terms of index n are exponentials times powers of the distances:
exp(-kappa |y - s|) (the free-space part, kappa = q or beta), exp(-kappa (H - y)) and
exp(-kappa (y - tip)) (the surface and the bottom, in the reflections and the surface image).
In water the Stokes layer 1/Re(q) is a fraction of a quadrature node's spacing, so these are
integrated here against the basis phi_i of beamgen.tank.basis by rules graded geometrically
towards the points where they vary fastest, which are also where the basis is singular (the
segment's ends, and the diagonal y = s). The rules are fixed, so every integral is a sum over
the same nodes for any kappa with Re kappa >= 0:

- the 1-D transforms int phi_i(y) (H - y)^k exp(-kappa (H - y)) dy and its twin at the tip
  (:class:`EndRule`);
- the triangle integrals int int_{y > s} phi_i(y) phi_j(s) (y - s)^m exp(-kappa (y - s)) dy ds
  = int_0^l r^m exp(-kappa r) C_ij(r) dr, with C_ij(r) = int phi_i(s + r) phi_j(s) ds the
  basis' correlation, which is free of omega and of kappa (:func:`correlation`).

The correlation goes like log r at r = 0 (both tip exponents are -1/2) and like
(l - r)^(1 + a + b) at r = l; the graded rules resolve both.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np
from numpy.typing import NDArray
from scipy import special

from .basis import basis

Array = NDArray[np.float64]
# The graded rules: (panels, ratio, Gauss nodes per panel); the panels shrink by the ratio
# towards the singular point. Inside the correlation (computed once) they halve 46 times, to
# 2^-46 of the segment, so that the factors that meet as r -> 0 stay resolved. The correlation's
# rule in r, applied at every omega, has panels of ratio 4 with 12 nodes (23 of them, to 2^-46,
# where its log singularity leaves less than 1e-12): 40% fewer nodes than halving with 10, and
# T moves by under 1e-9. The end rule halves 24 times with 10 nodes: its first panel then needs
# only |kappa| immersion 2^-25 < 1 to hold a smooth exponential (water's beam mode 2 has |q|
# immersion of about 560); ratio 4 with 12 nodes there is off by 2e-9 at kappa = 40 + 40j
# (tests/test_tank_product.py holds it to 1e-12)
INNER = (46, 2.0, 10)
SEPARATION = (23, 4.0, 12)
END = (24, 2.0, 10)
# exp(-x) with Re x beyond this is left out as zero: below 1e-19 of the O(1) terms beside it,
# and computed it would underflow through the slow path of exp
CUTOFF = 45.0
# Mirrored: exp(-kappa d) with |kappa| d <= TAYLOR_REACH by TAYLOR_TERMS terms of its Taylor
# series, truncated at 0.25^14/14! < 1e-19 of the leading term
TAYLOR_REACH = 0.25
TAYLOR_TERMS = 14
# Mirrored keeps the matrices of this many splits (about 1 MB each); an operator's rules serve a
# whole sweep (beamgen.tank.operator.Rules.of), whose rates meet many splits
KEPT_MATRICES = 32
CHUNK = 64  # correlation nodes per vectorised batch (memory: CHUNK x 2 (panels + 1) nodes x size, INNER)


@cache
def graded(exponent: float, rule: tuple[int, float, int] = INNER) -> tuple[Array, Array]:
    """Nodes u in (0, 1] and weights w with sum w f(u) = int_0^1 u^exponent f(u) du for f smooth
    on each panel [ratio^-(k+1), ratio^-k], k < panels (Gauss-Legendre, u^exponent in the
    weights) and on the last, [0, ratio^-panels] (Gauss-Jacobi with the weight u^exponent);
    ``rule`` = (panels, ratio, nodes per panel)."""
    panels, ratio, order = rule
    x, w = special.roots_legendre(order)
    nodes, weights = [], []
    for k in range(panels):
        lo, hi = ratio ** -(k + 1), ratio**-k
        u = lo + (hi - lo) * (x + 1) / 2
        nodes.append(u)
        weights.append(w * (hi - lo) / 2 * u**exponent)
    xj, wj = special.roots_jacobi(order, 0.0, exponent)  # the weight (1 + x)^exponent on [-1, 1]
    d = ratio**-panels
    nodes.append(d * (xj + 1) / 2)
    weights.append(wj * (d / 2) ** (exponent + 1))
    return np.concatenate(nodes), np.concatenate(weights)


def decay(rate: NDArray, distance: Array) -> NDArray:
    """exp(-rate_n distance_k): shape (len(rate), len(distance)), real for a real rate, zero
    where Re(rate distance) exceeds CUTOFF (Re rate >= 0 and distance >= 0)."""
    exponent = -np.multiply.outer(rate, distance)
    out = np.zeros(exponent.shape, dtype=exponent.dtype)
    return np.exp(exponent, out=out, where=exponent.real > -CUTOFF)


def mirrored(rate: NDArray, near: Array, span: float) -> tuple[NDArray, NDArray]:
    """:func:`decay` at the distances ``near`` (each at most span/2) and at their mirror images
    span - near. The second is exp(-rate span)/exp(-rate near), one division in place of a
    complex exponential, which costs some 20 times more (the rules below are symmetric, so this
    halves the exponentials of T). Where the mirror's exponential is kept, Re(rate near) is
    below CUTOFF too, so the divisor is not zero; where exp(-rate span) underflows, the mirror's
    exponent is beyond CUTOFF."""
    close = decay(rate, near)
    with np.errstate(under="ignore"):
        whole = np.exp(-rate * span)[:, None]
    far = np.zeros_like(close)
    np.divide(whole, close, out=far, where=np.multiply.outer(rate.real, span - near) < CUTOFF)
    return close, far


class Mirrored:
    """S(kappa) = sum_k exp(-kappa d_k) X_k + exp(-kappa (span - d_k)) Y_k for many rates kappa
    at once, for fixed distances d_k <= span/2 and real matrices X_k, Y_k (the rows of X and Y):
    a product rule applied to the exponentials of a node and of its mirror image.

    The graded rules crowd their nodes towards d = 0, where exp(-kappa d) is nearly 1; there
    the exponentials, some 20 times dearer than a product, are replaced by their Taylor series
    in kappa d, whose moments sum_k d_k^j X_k over the nodes below a split are summed in advance
    (and those of Y, with exp(-kappa span) exp(kappa d)). The split is the largest d with
    max |kappa| d <= TAYLOR_REACH; the rule is the same, only its exponentials are
    evaluated otherwise, to within the series' truncation."""

    def __init__(self, distances: Array, span: float, X: Array, Y: Array) -> None:
        order = np.argsort(distances)
        self.distances, self.span = distances[order], span
        self._X, self._Y = X[order], Y[order]
        powers = self.distances[None, :, None] ** np.arange(TAYLOR_TERMS)[:, None, None]
        zero = np.zeros((TAYLOR_TERMS, 1, X.shape[1]))
        # [:, p]: the moments of the nodes below index p
        self._moments = tuple(np.concatenate([zero, np.cumsum(powers * M, axis=1)], axis=1) for M in (self._X, self._Y))
        self._matrices: dict[tuple[int, bool], Array] = {}

    def exponentials(self, rate: NDArray) -> tuple[NDArray, tuple[int, bool]]:
        """The rows G (one per rate) and the key (split p, mirrors kept) with
        S(rate) = G @ matrix(key). Where every mirror image lies beyond CUTOFF for every rate
        (a thin Stokes layer: water), the mirrors and their moments are left out of both."""
        with np.errstate(divide="ignore"):  # all rates zero: every node by the series
            reach = TAYLOR_REACH / np.abs(rate).max()
        split = int(np.searchsorted(self.distances, reach, side="right"))
        steps = np.multiply.outer(rate, 1 / np.arange(1, TAYLOR_TERMS))  # kappa/j
        series = np.cumprod(np.concatenate([np.ones((rate.size, 1)), steps], axis=1), axis=1)  # kappa^j/j!
        sign = (-1.0) ** np.arange(TAYLOR_TERMS)
        nearest_mirror = self.span - (self.distances[-1] if self.distances.size else 0.0)
        if rate.real.min() * nearest_mirror > CUTOFF:  # exp(-rate (span - d)) and exp(-rate span) all zero
            return np.concatenate([decay(rate, self.distances[split:]), series * sign], axis=1), (split, False)
        close, far = mirrored(rate, self.distances[split:], self.span)
        with np.errstate(under="ignore"):
            whole = np.exp(-rate * self.span)[:, None]
        return np.concatenate([close, far, series * sign, whole * series], axis=1), (split, True)

    def matrix(self, key: tuple[int, bool]) -> Array:
        """The rows that :meth:`exponentials`' G multiplies at ``key``: X and Y of the nodes
        beyond the split, then the moments of those below (X's alone without the mirrors)."""
        if key not in self._matrices:
            if len(self._matrices) >= KEPT_MATRICES:  # a long sweep meets many splits
                self._matrices.clear()
            split, mirrors = key
            parts = ([self._X[split:], self._Y[split:], self._moments[0][:, split], self._moments[1][:, split]]
                     if mirrors else [self._X[split:], self._moments[0][:, split]])
            self._matrices[key] = np.concatenate(parts)
        return self._matrices[key]


@dataclass(frozen=True)
class EndRule:
    """A rule on t in [-1, 1] for int (1 - t)^a (1 + t)^b g(t) dt, graded towards both ends:
    nodes ``t``, weights ``w`` (the weight function included), and the nodes' distances
    1 + t from the tip and 1 - t from the surface, each exact where it is small. The first
    ``tip_nodes`` nodes are the tip's half, t <= 0; the rest the surface's."""

    t: Array
    w: Array
    from_tip: Array
    from_top: Array
    tip_nodes: int

    @property
    def near(self) -> Array:
        """Each node's distance to its half's end: from_tip on the tip's half, from_top on the
        surface's; the other distance is 2 minus it (:func:`mirrored`)."""
        return np.concatenate([self.from_tip[:self.tip_nodes], self.from_top[self.tip_nodes:]])


@cache
def end_rule(a: float, b: float) -> EndRule:
    """:class:`EndRule` split at t = 0: u = 1 + t graded at the tip (weight u^b, the factor
    (2 - u)^a smooth there) and v = 1 - t at the surface (weight v^a)."""
    u, wu = graded(b, END)
    v, wv = graded(a, END)
    return EndRule(np.concatenate([-1 + u, 1 - v]), np.concatenate([wu * (2 - u) ** a, wv * (2 - v) ** b]),
                   np.concatenate([u, 2 - v]), np.concatenate([2 - u, v]), u.size)


@dataclass(frozen=True)
class Correlation:
    """C_ij(rho) = int phi_i(tau + rho) phi_j(tau) dtau on t in [-1, 1] (so rho in (0, 2)) at
    the nodes ``rho`` of a rule with weights ``w`` for int_0^2 f(rho) C(rho) drho, graded
    towards both ends; ``values`` has shape (len(rho), size, size). The rule is symmetric: its
    second half of nodes is 2 minus the first (:func:`mirrored`)."""

    rho: Array
    w: Array
    values: Array

    @property
    def near(self) -> Array:
        """The first half of the nodes, rho <= 1."""
        return self.rho[:self.rho.size // 2]


@cache
def correlation(size: int, a: float, b: float) -> Correlation:
    """:class:`Correlation` of the basis of beamgen.tank.basis with ``size`` functions.

    For each rho the integral over tau in [-1, 1 - rho] is split at its middle; the left half
    is graded towards tau = -1 (the weight (1 + tau)^b exact), the right half towards
    tau = 1 - rho (the weight (1 - tau - rho)^a exact). The other singular factors,
    (1 + tau + rho)^b and (1 - tau)^a, sit a distance rho outside the interval, which the
    geometric panels resolve."""
    r0, w0 = graded(0.0, SEPARATION)
    rho = np.concatenate([r0, 2 - r0])  # [0, 1] graded to 0 (the log), [1, 2] to 2
    weights = np.concatenate([w0, w0])
    u, wu = graded(b)
    v, wv = graded(a)
    values = np.empty((rho.size, size, size))
    for start in range(0, rho.size, CHUNK):
        r = rho[start:start + CHUNK, None]
        h = 1 - r / 2  # half the interval's length
        left = -1 + h * u[None, :]  # tau on the left half; (1 + tau)^b = (h u)^b
        right = 1 - r - h * v[None, :]  # tau on the right half; (1 - tau - rho)^a = (h v)^a
        tau = np.concatenate([left, right], axis=1)
        w = np.concatenate([
            wu * h ** (1 + b) * (1 - left) ** a * (1 - left - r) ** a * (1 + left + r) ** b,
            wv * h ** (1 + a) * (1 + right + r) ** b * (1 - right) ** a * (1 + right) ** b], axis=1)
        lower = basis(size, tau, a, b)  # phi_j's polynomial at tau
        upper = basis(size, tau + r, a, b)  # phi_i's at tau + rho
        values[start:start + CHUNK] = np.einsum("irk,jrk,rk->rij", upper, lower, w, optimize=True)
    return Correlation(rho, weights, values)
