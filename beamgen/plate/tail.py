"""The plate model's series beyond its cut-offs, by its whole kernel integrated over wavevectors.

The kernel is a double series over (n, m) (beamgen.plate.operator). Beyond n_max or m_max its
terms are smooth functions of the wavenumber k, so their sum becomes an integral over the
wavevector (the lattice's spacing pi/L and pi/W times the density; the midpoint rule's
boundary half a step beyond the last term kept). The integrand is the whole unsteady term:
near the Stokes wavenumber k_s = sqrt(|omega|/nu) it differs from its steady limit by O(1), and
an expansion about that limit in j omega/nu does not converge there, so a tail of the steady
limit and its first-order part needed the exact series out to twice k_s (in water, 353 indices
each way for the paper's beam mode 1, docs/plate.md). Far beyond k_s the whole term and its
steady limit agree to many digits, which the whole term loses to rounding: above about WHOLE
k_s the tail takes the steady limit and its first-order part (:func:`first_order`) instead.

Each kernel's Galerkin matrix Y(k) along the length is known at the wavenumbers k_j of a
geometric :class:`Grid` and between them by cubic interpolation of k Y(k) in log k, linear in
the values: Y(k) = sum_j b_j(k) k_j Y(k_j). So the tail of each block is sum_j Z_j (x) k_j Y(k_j)
with Z_j (rows' width size by columns') free of omega (:func:`series_tail`), and at each omega
only the J values Y(k_j, omega) are new (beamgen.plate.operator). The m = 0 part is the 2-D
model's, with its own rest beyond n_max on the same rule (beamgen.tank.rest). What the integral
leaves out:

- the parts of the weights that alternate along the lattice (the images of the plate in the
  side walls: sin^2(alpha x0) - 1/2 and width.Width.smooth_pairs' rest), whose tails sum to
  about one term's size;
- the midpoint rule's O(h^2) and the interpolation's error.

Across the width, J_a J_b is integrated over its oscillation with 6 Gauss nodes a half period,
then by its non-oscillating mean 1/(pi x) (DLMF 10.17.3) beyond OSCILLATIONS periods.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import ModuleType

import numpy as np
from numpy.typing import NDArray
from scipy import interpolate

from ..tank import product
from ..tank.rules import Rules
from . import terms
from .width import Width

Real = NDArray[np.float64]
GRID_PER_DECADE = 15  # points of the log-k grid a decade (30 moves beam mode 1 by 9e-8 in oil, its Q by 7e-7 in water)
REACH = 1e5  # the integrals stop at this many times their lower end (the rest: about 1e-4 of the tail)
RATIO = 2.0  # geometric panels in k (1.5, with twice the nodes, moves the modes by 1e-9)
OSCILLATIONS = 40  # periods of J_a J_b integrated node by node before its mean takes over (20: 6e-6)
NODES = 6  # Gauss nodes a panel
EPSILON = 1e-2  # expansion's step, in eps/k^2
FIRST_EPSILON = 1e-3  # first_order's step
# the grid's wavenumbers above WHOLE times the Stokes wavenumber take the steady limit and its
# first-order part in eps = j omega/nu (their rest is (k_s/k)^4, below 1.3e-6 of the term):
# there the whole term and its steady limit agree to (k_s/k)^2, so the whole term's rounding
# grows like (k/k_s)^2 (1e-13 at WHOLE). The operator places the cut once, from its series
# (beamgen.plate.operator), so that T stays analytic in omega; the m = 0 part's rest
# (beamgen.tank.rest) takes its second-order part too, and splits at the same cut
WHOLE = 30.0
CHUNK = 16  # x-wavenumbers of the tail summed at a time (their interpolation weights at every gamma node)


TOROIDAL = "toroidal"  # the toroidal kernel's key beside the poloidal blocks


def steady_matrices(rules: Rules, module: ModuleType, arguments: tuple, k: Real, kind: str) -> Real:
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


def kernel_terms(rules: Rules, module: ModuleType, arguments: tuple, nu: float, omega: NDArray[np.complex128],
                 k: Real, kinds: tuple[str, ...], half: bool = False,
                 integrals: tuple[dict[str, Real], Real] | None = None) -> dict[str, tuple[NDArray, NDArray]]:
    """The whole term of each kernel of ``kinds`` (a poloidal block or TOROIDAL) at the
    wavevectors ``k`` (rows, each at its ``omega``), as Galerkin matrices along the length, and
    the omega-derivative: (rows, size, size) each (terms.wavevector_sums, one wavevector a row;
    ``half``: the half-space's reflections). ``integrals``: terms.free_integrals and
    steady_moments of ``k`` as a column, where they are at hand (they are free of omega)."""
    rows = np.asarray(k, dtype=float)[:, None]
    weights = [("xx", np.zeros_like(rows), np.ones_like(rows)) if kind == TOROIDAL else (kind, np.ones_like(rows), None)
               for kind in kinds]
    free, moments = integrals or (terms.free_integrals(rules, rows), terms.steady_moments(rules, rows))
    sums = terms.wavevector_sums(rules, module, arguments, nu, omega, rows, weights, free, moments, half)
    return dict(zip(kinds, sums))


def first_order(rules: Rules, module: ModuleType, arguments: tuple, nu: float, k: Real,
                kinds: tuple[str, ...]) -> dict[str, Real]:
    """dY/d(eps) at eps = j omega/nu = 0 of each kernel of ``kinds`` (as steady_matrices'), the
    O(k_s^2/k^2) part of each term beyond its steady limit, by the central difference of the
    whole terms at eps = +-FIRST_EPSILON k^2 (as :func:`expansion`'s): its O(FIRST_EPSILON^2)
    error is about 1e-6 of the derivative, two evaluations where the expansion takes four."""
    e = FIRST_EPSILON * k**2
    out = {}
    for kind, (value, _) in kernel_terms(rules, module, arguments, nu, -1j * nu * np.concatenate([e, -e]),
                                         np.tile(k, 2), kinds).items():
        plus, minus = value.real.reshape(2, k.size, *value.shape[-2:])
        out[kind] = (plus - minus) / (2 * e[:, None, None])
    return out


def expansion(rules: Rules, module: ModuleType, arguments: tuple, nu: float, k: Real,
              kinds: tuple[str, ...]) -> dict[str, tuple[Real, Real]]:
    """The first two derivatives in eps = j omega/nu at eps = 0 of each kernel of ``kinds`` (as
    steady_matrices'), Y_1 = dY/d(eps) and Y_2 = (1/2) d^2Y/d(eps)^2: the O(k_s^2/k^2) and
    O(k_s^4/k^4) parts of each term beyond its steady limit. Central differences of the whole
    terms at eps = +-e, +-2e, e = EPSILON k^2 (omega = -+j nu eps, off the tank's modes, which lie
    at eps of order -k^2 and below), whose bottom reflections are below rounding at the tail's
    wavenumbers. The whole terms lose (k/k_s)^2 = 1/EPSILON of their digits to rounding at these
    eps, so Y_1 holds to O(e^4) and 1e-14/e, about 1e-8 of it, and Y_2 to O(e^2) and
    1e-14/e^2, about 1e-4 of it: in T, under 1e-12 of the term beyond the cut."""
    e = EPSILON * k**2
    steps = np.concatenate([e, -e, 2 * e, -2 * e])
    out = {}
    for kind, (value, _) in kernel_terms(rules, module, arguments, nu, -1j * nu * steps, np.tile(k, 4),
                                         kinds).items():
        plus, minus, plus2, minus2 = value.real.reshape(4, k.size, *value.shape[-2:])
        d = e[:, None, None]
        out[kind] = ((8 * (plus - minus) - (plus2 - minus2)) / (12 * d),
                     ((plus2 + minus2) - (plus + minus)) / (6 * d**2))
    return out


class Grid:
    """Wavenumbers k_j, geometric from ``low`` to ``high``, ``per_decade`` a decade (at least 8),
    and the weights b_j(k) of cubic interpolation in log k of k Y(k) at them (Y ~ 1/k at large k):
    Y(k) = sum_j b_j(k) k_j Y(k_j)."""

    def __init__(self, low: float, high: float, per_decade: int = GRID_PER_DECADE) -> None:
        decades = math.log10(high / low)
        log_k = np.linspace(math.log(low), math.log(high), max(8, math.ceil(per_decade * decades)))
        self.k = np.exp(log_k)
        self._spline = interpolate.CubicSpline(log_k, np.eye(log_k.size))

    def weights(self, k: Real) -> Real:
        """b_j(k): k.shape + (J,)."""
        k = np.asarray(k, dtype=float)
        return self._spline(np.log(k)) / k[..., None]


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


def series_tail(grid: Grid, blocks: list[Block], alpha: Real, alpha_end: float, modes: Real,
                gamma_end: float) -> list[dict[str, Real]]:
    """The weights of each block's tail beyond the kept terms (module docstring): per kernel
    (the block's poloidal one, and TOROIDAL where its components are horizontal), Z (J, the
    rows' width size, the columns'), so that the tail is sum_j Z_j (x) k_j Y(k_j):

    - kept z-modes (``modes``, their exact pair factors), x-indices beyond ``alpha_end``:
      (1/pi) int dalpha, times the x-weights' mean;
    - kept x-indices (``alpha``), z-modes beyond ``gamma_end``: (2/pi) int dgamma against the
      smooth pair factors;
    - both beyond: (1/pi) int dalpha (2/pi) int dgamma.

    The poloidal block and the toroidal kernel enter with terms.shares. A spanning basis meets
    no mode beyond its own, so only the first applies."""
    tails: list[dict[str, Real]] = [{} for _ in blocks]
    a_nodes, a_weights = geometric(alpha_end)

    def add(i: int, kind: str, Z: Real) -> None:
        tails[i][kind] = tails[i][kind] + Z if kind in tails[i] else Z

    def shared(block: Block, al: Real, ga: Real, b: Real) -> list[tuple[str, Real]]:
        """The block's kernels' interpolation weights ``b`` (..., J) at the wavevectors (al, ga),
        broadcast, times their shares."""
        along, toroidal = terms.shares(block.rows, block.columns, al, ga)
        out = [(terms.POLOIDAL_BLOCK[block.rows, block.columns], along[..., None] * b)]
        return out if toroidal is None else out + [(TOROIDAL, toroidal[..., None] * b)]

    live = [i for i, b in enumerate(blocks) if b.row_width.size and b.column_width.size]
    for m, gamma in enumerate(modes):
        b = grid.weights(np.hypot(a_nodes, gamma))  # (nodes, J)
        for i in (i for i in live if blocks[i].x_mean):
            block = blocks[i]
            for kind, weighted in shared(block, a_nodes, gamma, b):
                c = np.einsum("n,nj->j", block.x_mean * a_weights / math.pi, weighted)
                add(i, kind, c[:, None, None] * block.mode_pairs[m][None])
    beyond = [i for i in live if not blocks[i].row_width.spanning]
    if not beyond:
        return tails
    alphas = np.concatenate([alpha, a_nodes])
    rules = {}  # per block beyond: its weights (alpha, gamma), its pair factors, its sums per kernel
    for i in beyond:
        block = blocks[i]
        g_nodes, g_weights, pairs = across(block.row_width, block.column_width, gamma_end)
        weights = np.concatenate([block.x_weights, block.x_mean * a_weights / math.pi])[:, None] * (
            2 / math.pi * g_weights)  # (alpha, gamma)
        rules[i] = (weights, pairs, {})
    for rows in np.array_split(np.arange(alphas.size), max(1, alphas.size // CHUNK)):
        al, ga = alphas[rows, None], g_nodes[None, :]  # every block's gamma nodes are the same
        b = grid.weights(np.hypot(al, ga))  # (alpha, gamma, J)
        for i in beyond:
            weights, _, summed = rules[i]
            for kind, weighted in shared(blocks[i], al, ga, b):
                # sum over alpha with the weights: (gamma, J)
                part = np.einsum("ag,agj->gj", weights[rows], weighted)
                summed[kind] = summed[kind] + part if kind in summed else part
    for i in beyond:
        _, pairs, summed = rules[i]
        for kind, part in summed.items():
            add(i, kind, np.einsum("gj,gab->jab", part, pairs))
    return tails
