"""The plate model's series beyond its cut-offs, by its steady limit integrated over wavevectors.

The kernel is a double series over (n, m) (beamgen.plate.operator). Beyond n_max or m_max its
terms are close to their steady half-space limit (beamgen.derive.plate_green: poloidal and
toroidal free-space parts with their surface images, the bottom's reflections gone): they
differ by O((k_s/k)^2), k_s = sqrt(|omega|/nu) the Stokes wavenumber. So the terms left out are
replaced by that limit, and their sum by an integral over the wavevector (the lattice's spacing
pi/L and pi/W times the density; the midpoint rule's boundary half a step beyond the last term
kept). What the integral leaves out:

- the parts of the weights that alternate along the lattice (the images of the plate in the
  side walls: sin^2(alpha x0) - 1/2 and width.Width.smooth_pairs' rest), whose tails sum to
  about one term's size;
- the unsteady remainder O((k_s/k)^2) and the midpoint rule's O(h^2).

The steady Galerkin matrices Y_p(k), Y_t(k) along the length are computed on a geometric grid
of k by the product rules (beamgen.tank.product) and interpolated in log k; across the width,
J_a J_b is integrated over its oscillation with 6 Gauss nodes a half period, then by its
non-oscillating mean 1/(pi x) (DLMF 10.17.3) beyond OSCILLATIONS periods.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import ModuleType

import numpy as np
from numpy.typing import NDArray
from scipy import interpolate

from ..tank import product
from ..tank.operator import _Rules
from . import terms
from .width import Width

Real = NDArray[np.float64]
GRID_PER_DECADE = 30  # points of the log-k grid of the steady matrices (60 moves the modes by 1e-9)
REACH = 1e5  # the integrals stop at this many times their lower end (the rest: about 1e-4 of the tail)
RATIO = 2.0  # geometric panels in k (1.5, with twice the nodes, moves the modes by 1e-9)
OSCILLATIONS = 40  # periods of J_a J_b integrated node by node before its mean takes over (20: 6e-6)
NODES = 6  # Gauss nodes a panel
EPSILON = 1e-3  # first_order's step, in eps/k^2
CHUNK = 16  # x-wavenumbers of the tail summed at a time (their steady matrices at every gamma node)


TOROIDAL = "toroidal"  # the toroidal kernel's key beside the poloidal blocks


def steady_matrices(rules: _Rules, module: ModuleType, arguments: tuple, k: Real, kind: str) -> Real:
    """The steady Galerkin matrix along the length of one kernel at wavenumbers ``k``: a poloidal
    block (beamgen.derive.plate_green.POLOIDAL_BLOCKS) or TOROIDAL, int int phi_i(y) G(y, s)
    phi_j(s) dy ds for its steady half-space limit with its surface image: (k, size, size)."""
    size = rules.end_basis.shape[0]
    decay = product.decay(k, rules.r)
    top = rules.from_top
    if kind == TOROIDAL:
        both = decay @ (rules.correlation["above"] + rules.correlation["below"])
        value = module.toroidal_steady(0.0, k, *arguments).real[:, 0, None] * both
        image = module.toroidal_image(0.0, k, *arguments).real[:, 0]  # a 1x1 matrix is a row
        moment = product.decay(k, top) @ rules.end_basis.T
        return value.reshape(-1, size, size) + image[:, None, None] * np.einsum("ka,kb->kab", moment, moment)
    value = np.zeros((k.size, size * size))
    for side in ("above", "below"):
        coefficients = getattr(module, f"poloidal_{kind}_{side}_steady")(0.0, k, *arguments).real  # (k, powers)
        for power in range(coefficients.shape[-1]):
            value += coefficients[:, power, None] * ((decay * rules.r**power) @ rules.correlation[side])
    image = getattr(module, f"poloidal_{kind}_image")(0.0, k, *arguments).real  # (k, i, j)
    moments = np.stack([(product.decay(k, top) * top**i) @ rules.end_basis.T for i in range(image.shape[-1])],
                       axis=1)  # (k, i, size)
    return value.reshape(-1, size, size) + np.einsum("kij,kia,kjb->kab", image, moments, moments)


def first_order(rules: _Rules, module: ModuleType, arguments: tuple, nu: float, k: Real,
                kinds: tuple[str, ...]) -> dict[str, Real]:
    """dY/d(eps) at eps = j omega/nu = 0 of each kernel of ``kinds`` (as steady_matrices'), the
    O(k_s^2/k^2) part of each term beyond its steady limit: central differences of the whole
    terms (beamgen.plate.terms) at eps = +-EPSILON k^2 (omega = -+j nu eps, both off the tank's
    modes, which lie at eps of order -k^2 and below), whose bottom reflections are below rounding
    at the tail's wavenumbers. Their O(EPSILON^2) error is about 1e-6 of the derivative."""
    eps = EPSILON * k**2
    rows = np.concatenate([k, k])[:, None]
    omega = np.concatenate([-1j * nu * eps, 1j * nu * eps])
    weights = [("xx", np.zeros_like(rows), np.ones_like(rows)) if kind == TOROIDAL else (kind, np.ones_like(rows), None)
               for kind in kinds]
    sums = terms.wavevector_sums(rules, module, arguments, nu, omega, rows, weights, terms.free_integrals(rules, rows),
                                 terms.steady_moments(rules, rows))
    out = {}
    for kind, (value, _) in zip(kinds, sums):
        Y = value.real.reshape(2, k.size, *value.shape[-2:])
        out[kind] = (Y[0] - Y[1]) / (2 * eps[:, None, None])
    return out


class SteadyKernel:
    """Each kernel of ``kinds`` at any k in [low, high], its steady limit and first-order part, by
    cubic interpolation in log k of k Y_0(k) and k^3 Y_1(k)."""

    def __init__(self, rules: _Rules, module: ModuleType, arguments: tuple, nu: float, low: float,
                 high: float, kinds: tuple[str, ...] = ("xx", TOROIDAL)) -> None:
        decades = math.log10(high / low)
        log_k = np.linspace(math.log(low), math.log(high), max(8, math.ceil(GRID_PER_DECADE * decades)))
        k = np.exp(log_k)
        first = first_order(rules, module, arguments, nu, k, kinds)
        self.size = rules.end_basis.shape[0]
        self._splines = {kind: tuple(interpolate.CubicSpline(log_k, (k[:, None, None] ** power * Y).reshape(k.size, -1))
                                     for Y, power in ((steady_matrices(rules, module, arguments, k, kind), 1),
                                                      (first[kind], 3)))
                         for kind in kinds}

    def __call__(self, k: Real, kind: str) -> Real:
        """One kernel at ``k``: k.shape + (2, size, size), its steady limit and its first-order part."""
        log_k = np.log(k)
        values = [(s(log_k) / k[..., None] ** power).reshape(k.shape + (self.size, self.size))
                  for s, power in zip(self._splines[kind], (1, 3))]
        return np.stack(values, axis=-3)


def geometric(low: float) -> tuple[Real, Real]:
    """Nodes and weights for int_low^inf f, f smooth on the scale of its argument, up to REACH low."""
    panels = math.ceil(math.log(REACH) / math.log(RATIO))
    edges = low * RATIO ** np.arange(panels + 1)
    x, w = np.polynomial.legendre.leggauss(NODES)
    half = np.diff(edges)[:, None] / 2
    return ((edges[:-1, None] + half * (x + 1)).ravel(), (half * w).ravel())


def across(rows: Width, columns: Width, low: float) -> tuple[Real, Real, Real]:
    """Nodes, weights and smooth pair factors (nodes, rows' size, columns' size) for
    int_low^inf g(gamma) J_a J_b (width.Width.smooth_pairs of the two bases) dgamma: node by node
    over OSCILLATIONS periods 2 pi/b, then the geometric rule with J_a J_b's mean
    cos((a - b) pi/2)/(pi x), x = gamma b/2 (DLMF 10.17.3)."""
    x, w = np.polynomial.legendre.leggauss(NODES)
    step = math.pi / rows.width  # half a period
    edges = low + step * np.arange(2 * OSCILLATIONS + 1)
    near = (edges[:-1, None] + step / 2 * (x + 1)).ravel()
    near_w = np.tile(step / 2 * w, edges.size - 1)
    far, far_w = geometric(edges[-1])
    difference = (rows.orders[:, None] - columns.orders[None, :]) * math.pi / 2
    mean = (0.5 * np.cos(difference) * np.cos(difference + rows.phase - columns.phase)
            / (math.pi * far * rows.width / 2)[:, None, None])
    return (np.concatenate([near, far]), np.concatenate([near_w, far_w]),
            np.concatenate([rows.smooth_pairs(near, columns), mean]))


def _kron(Z: Real, Y: Real) -> Real:
    """The matrix of Z[a, b] Y[i, j] with unknowns ordered (a, i)."""
    return np.einsum("ab,ij->aibj", Z, Y).reshape(Z.shape[0] * Y.shape[0], -1)


@dataclass(frozen=True)
class Block:
    """One block of the kernel, velocity component ``rows`` of force component ``columns``
    (beamgen.plate.operator), as its tail needs it: their width bases, the kept x-indices'
    weights f_a f_b eps_n/L (f the sine or cosine of alpha x0) and whether those average to 1
    along the lattice (sin^2, cos^2) or to 0 (sin cos), and the kept z-modes' exact factors
    eps_m/W Proj_a Proj_b (modes, rows' size, columns' size)."""

    rows: str
    columns: str
    row_width: Width
    column_width: Width
    x_weights: Real
    x_mean: float
    mode_pairs: Real


def series_tail(kernel: SteadyKernel, blocks: list[Block], alpha: Real, alpha_end: float, modes: Real,
                gamma_end: float) -> list[Real]:
    """The tail of each block's double series beyond the kept terms (module docstring), its
    steady limit and its first-order part in eps = j omega/nu, (2, N, M) each:

    - kept z-modes (``modes``, their exact pair factors), x-indices beyond ``alpha_end``:
      (1/pi) int dalpha, times the x-weights' mean;
    - kept x-indices (``alpha``), z-modes beyond ``gamma_end``: (2/pi) int dgamma against the
      smooth pair factors;
    - both beyond: (1/pi) int dalpha (2/pi) int dgamma.

    The poloidal block and the toroidal kernel enter with terms.shares; each kernel is
    interpolated once a wavevector for every block. A spanning basis meets no mode beyond its
    own, so only the first applies."""
    size = kernel.size
    tails = [np.zeros((2, b.row_width.size * size, b.column_width.size * size)) for b in blocks]
    kinds = {terms.POLOIDAL_BLOCK[b.rows, b.columns] for b in blocks} | {TOROIDAL}
    a_nodes, a_weights = geometric(alpha_end)

    def kernels(al: Real, ga: Real) -> tuple[dict[str, Real], Real]:
        k = np.hypot(al, ga)
        return {kind: kernel(k, kind) for kind in kinds}, k

    def share(block: Block, values: dict[str, Real], al: Real, ga: Real) -> Real:
        """The block's kernels at the wavevectors (al, ga), broadcast, with their weights."""
        along, toroidal = terms.shares(block.rows, block.columns, al, ga)
        value = along[..., None, None, None] * values[terms.POLOIDAL_BLOCK[block.rows, block.columns]]
        return value if toroidal is None else value + toroidal[..., None, None, None] * values[TOROIDAL]

    for m, gamma in enumerate(modes):
        values, _ = kernels(a_nodes, gamma)
        for block, tail in zip(blocks, tails):
            if block.x_mean and block.row_width.size and block.column_width.size:
                Y = np.einsum("n,noij->oij", block.x_mean * a_weights / math.pi, share(block, values, a_nodes, gamma))
                tail += np.stack([_kron(block.mode_pairs[m], part) for part in Y])
    beyond = [(b, t) for b, t in zip(blocks, tails) if not b.row_width.spanning and b.row_width.size
              and b.column_width.size]
    if not beyond:
        return tails
    alphas = np.concatenate([alpha, a_nodes])
    cells = 2 * size**2  # both orders
    sums = []
    for block, _ in beyond:
        g_nodes, g_weights, pairs = across(block.row_width, block.column_width, gamma_end)
        weights = np.concatenate([block.x_weights, block.x_mean * a_weights / math.pi])[:, None] * (
            2 / math.pi * g_weights)  # (alpha, gamma)
        sums.append((weights, pairs.reshape(g_nodes.size, -1), np.zeros((cells, pairs[0].size))))
    for rows in np.array_split(np.arange(alphas.size), max(1, alphas.size // CHUNK)):
        al, ga = alphas[rows, None], g_nodes[None, :]  # every block's gamma nodes are the same
        values, _ = kernels(al, ga)
        for (block, _), (weights, pairs, summed) in zip(beyond, sums):
            Y = share(block, values, al, ga).reshape(rows.size, g_nodes.size, cells)
            # sum over alpha with the weights, then over gamma against the pair factors: (cells, pairs)
            summed += np.einsum("ag,agc->gc", weights[rows], Y).T @ pairs
    for (block, tail), (_, _, summed) in zip(beyond, sums):
        n, m = block.row_width.size, block.column_width.size
        tail += summed.reshape(2, size, size, n, m).transpose(0, 3, 1, 4, 2).reshape(2, n * size, m * size)
    return tails
