"""The 2-D model's series beyond n_max: the unsteady rest of its terms, from a grid in the wavenumber.

The operator's series (beamgen.tank.operator) holds every index's steady half-space limit in
closed form, and the terms less those limits for n <= n_max. The indices beyond n_max still
differ from their limits by O(1) near the Stokes wavenumber k_s = sqrt(|omega|/nu) and by
O(k_s^2/k^2) beyond it, so a series without this rest must reach several k_s (four times: in
water 1046-1540 indices for the paper's two beam modes). Here that rest is

    sum_{n > n_max} w_a w_b (Y(beta_n) - Y_0(beta_n))  ~  (1/pi) int_{alpha_end}^inf (Y - Y_0) d alpha,

Y the Galerkin matrix of one term without its x-weights (the poloidal kernel of
beamgen.derive.plate_green at gamma = 0, the 2-D model's term at beta = k) and Y_0 its steady
limit: the midpoint rule over the lattice, whose boundary lies half a step beyond the last
index kept (a whole step at the centre, where a block keeps every other index), with the
x-weights 2 w_a w_b/L replaced by their mean over the lattice (1 for xx and yy, 0 for xy and
yx); off the centre, the part that alternates along it (the beam's images in the side walls,
-cos, +cos and sin of 2 beta x0) by its leading term at the first index beyond the series
(:data:`ALTERNATING`). The grid, interpolation and limits are beamgen.plate.tail's: the whole
term at the grid's wavenumbers below a cut, its first- and second-order parts in
eps = j omega/nu above (their rest is (k_s/k)^6, 1e-6 of the term at the cut,
tank.operator.WHOLE Stokes wavenumbers of the region searched). The rest is zero at omega = 0,
so the steady tail and the passivity margin do not change.

The whole terms at the grid's wavenumbers below the cut are those of a tank, with its modes
(poles of T) on the positive imaginary axis from about nu k^2: the tank modes of wavenumbers
the tank does not have, in place of those of the indices beyond n_max. At each of them the xx
and the yy rest have residues X X^T and Y Y^T of the mode's shape (X, Y), with no xy part to
join them as an index's term does, so det T has a double pole there, and the coupled model
zeros near it that are not the tank's. So they are kept out of the regions searched, not
cancelled: a region that meets the imaginary axis takes n_max high enough
(tank.operator.AXIS_TARGET), and beamgen.tank.certificate counts the nodes' tank modes in a
box, which must be none. Off the axis they do not enter.
"""

from __future__ import annotations

import math
from dataclasses import replace
from types import ModuleType

import numpy as np
from numpy.typing import NDArray

from ..generated_modules import load
from ..parameters import TankParameters
from ..plate import tail, terms
from .rules import Rules

Matrix = NDArray[np.complex128]
BLOCKS = ("xx", "yy")  # the blocks whose x-weights have a mean (sin^2, cos^2); xy and yx average to 0


def boundary(n: NDArray[np.float64], width: float) -> float:
    """The midpoint rule's lower end in alpha for the indices beyond the last of ``n``: half a
    step past it, a step being 2 where ``n`` keeps every other index (a centred plate)."""
    return (float(n[-1]) + _step(n) / 2) * math.pi / width


def _unit_tables(rules: Rules, module: ModuleType, arguments: tuple, k: NDArray[np.float64],
                 kinds: tuple[str, ...]) -> dict[str, tuple[NDArray[np.float64], ...]]:
    """Per kind, Y_0 and the expansion's Y_1, Y_2 (beamgen.plate.tail.steady_matrices,
    expansion) at the grid ``k`` for a fluid of unit viscosity and density (``arguments``): in
    a fluid of viscosity eta each is this over eta, eps = j omega rho/eta carrying the rest (the
    Stokes equations over eta: eps u - Laplacian u + grad(p/eta) = f/eta). Kept among the rules'
    tables, so that a sweep over the fluid computes them once."""
    key = ("rest", kinds, arguments, k[0], k.size)
    table = rules.tables.get(key)
    if table is None:
        derivatives = tail.expansion(rules, module, arguments, 1.0, k, kinds)
        table = rules.tables[key] = {kind: (tail.steady_matrices(rules, module, arguments, k, kind),
                                            *derivatives[kind]) for kind in kinds}
    return table


def _step(n: NDArray[np.float64]) -> int:
    """2 where the indices ``n`` are every other one (a block at the centre), else 1."""
    return 2 if n.size > 1 and np.all(np.diff(n) == 2) else 1


# the sign of Re z^n (xx, yy) or the part Im z^n (xy, yx) in each block's x-weight 2 w_a w_b over
# its mean, z = exp(2 j pi x0/L): 2 sin^2 = 1 - cos, 2 cos^2 = 1 + cos, 2 sin cos = sin
ALTERNATING = {"xx": (-1.0, 0.0), "yy": (1.0, 0.0), "xy": (0.0, 1.0), "yx": (0.0, 1.0)}


class Rest:
    """The rest of the module docstring for one operator's blocks: per block, the grid's
    interpolation weights c_j integrated from its boundary, so that the mean part is
    sum_j c_j k_j (Y(k_j) - Y_0(k_j)), and off the centre the alternating part's leading term
    at the first index beyond the series (:data:`ALTERNATING`); the whole terms below ``cut``, the
    expansion's two terms above. ``wavenumbers`` and ``node_weights`` are the whole terms'
    wavenumbers (their tank modes poles of T) and each block's weights on them."""

    def __init__(self, rules: Rules, parameters: TankParameters, indices: dict[str, NDArray[np.float64]],
                 cut: float, per_decade: int = tail.GRID_PER_DECADE) -> None:
        self._rules, self._nu = rules, parameters.kinematic_viscosity
        self._module: ModuleType = load("plate_green")
        self._arguments = parameters.as_arguments()
        width = parameters.tank_width
        ends = {block: boundary(indices[block], width) for block in BLOCKS if block in indices}
        # from the last block's boundary, so that no node is a kept index (at the centre the xx
        # block's boundary is an index the yy block keeps); the other block's integral starts up to
        # one index below it, where the interpolation extends its first interval
        grid = tail.Grid(max(ends.values()), 2 * tail.REACH * tail.RATIO * max(ends.values()), per_decade)
        k = grid.k
        grid_weights = {}  # per block, c_j k_j at the grid
        for block, end in ends.items():
            nodes, w = tail.geometric(end)
            grid_weights[block] = k * np.einsum("n,nj->j", w / math.pi, grid.weights(nodes))
        # off the centre the x-weights' part that alternates along the lattice, sum_{n > N} z^n D(n),
        # by its leading term (Abel's summation by parts) D(N + 1) z^(N + 1)/(1 - z): D changes over
        # many indices (the Stokes wavenumber's), so the next term is some 1/|1 - z| of that share
        z = np.exp(2j * math.pi * parameters.position / width)
        alternating = {}  # per block, (wavenumber, weight)
        for block, n in indices.items():
            if _step(n) == 1 and abs(1 - z) > 1e-12:
                share = z ** (n[-1] + 1) / (1 - z) / width
                real, imaginary = ALTERNATING[block]
                alternating[block] = ((n[-1] + 1) * math.pi / width, real * share.real + imaginary * share.imag)
        self.kinds = tuple(dict.fromkeys([*ends, *alternating]))
        extra = np.unique([wavenumber for wavenumber, _ in alternating.values()])
        every = np.concatenate([k, extra])  # the grid, then the alternating parts' wavenumbers
        weights = {kind: np.zeros(every.size) for kind in self.kinds}
        for kind, w in grid_weights.items():
            weights[kind][:k.size] = w
        for kind, (wavenumber, w) in alternating.items():
            weights[kind][k.size + int(np.searchsorted(extra, wavenumber))] += w
        unit = _unit_tables(rules, self._module, replace(parameters, rho_fluid=1.0, viscosity=1.0).as_arguments(),
                            every, self.kinds)
        near = every < cut
        far = ~near

        def summed(kind: str, part: int, where: NDArray[np.bool_]) -> NDArray[np.float64]:
            return np.einsum("j,jab->ab", weights[kind][where], unit[kind][part][where]) / parameters.viscosity

        # at every omega: -sum_near w_j Y_0 (the limit the closed-form sum already holds), and
        # sum_far w_j (eps Y_1 + eps^2 Y_2), eps = j omega/nu
        self.constant = {kind: -summed(kind, 0, near) for kind in self.kinds}
        self.first = {kind: summed(kind, 1, far) for kind in self.kinds}
        self.second = {kind: summed(kind, 2, far) for kind in self.kinds}
        self.wavenumbers = every[near]
        self.node_weights = {kind: weights[kind][near] for kind in self.kinds}
        # the nodes' integrals of exp(-k |y - s|) per side (nodes, size^2) and moments (nodes, 2, size)
        self.integrals = (terms.free_integrals(rules, self.wavenumbers), terms.steady_moments(rules, self.wavenumbers))
        self._last: tuple[bytes, dict[str, tuple[Matrix, Matrix]]] | None = None

    def values(self, omega: NDArray[np.complex128]) -> dict[str, tuple[Matrix, Matrix]]:
        """Per block of :attr:`kinds`, the rest at each of the points ``omega`` and its
        omega-derivative: (points, size, size). The blocks share one evaluation of the whole
        terms, kept for the next block's call at the same points."""
        key = omega.tobytes()
        if self._last is not None and self._last[0] == key:
            return self._last[1]
        eps = (1j * omega / self._nu)[:, None, None]
        out = {kind: (self.constant[kind][None] + eps * self.first[kind][None] + eps**2 * self.second[kind][None],
                      1j / self._nu * (self.first[kind][None] + 2 * eps * self.second[kind][None]))
                 for kind in self.kinds}
        k = self.wavenumbers
        if k.size:
            # the nodes as one row's indices, weighted c_j k_j: summed inside the product rules
            points = omega.size
            rows = np.broadcast_to(k, (points, k.size))
            free, moments = self.integrals
            weights = [(kind, np.broadcast_to(self.node_weights[kind], rows.shape), None) for kind in self.kinds]
            sums = terms.wavevector_sums(self._rules, self._module, self._arguments, self._nu, omega, rows, weights,
                                         {side: np.broadcast_to(v, (points,) + v.shape) for side, v in free.items()},
                                         np.broadcast_to(moments, (points,) + moments.shape))
            for kind, (value, dvalue) in zip(self.kinds, sums):
                out[kind][0][...] += value
                out[kind][1][...] += dvalue
        self._last = (key, out)
        return out
