"""The 3-D plate model's operator T(omega) on the wetted rectangle of the plate, in a tensor basis.

The unknown is the force density f(y, z) that the plate (the beam's wetted part) exerts on the
fluid: each component c in the class's (beamgen.plate.width.components) is sum c_ai psi_a(z)
phi_i(y), phi_i the 2-D model's Jacobi functions along the wetted length (beamgen.tank.basis),
psi_a across the width (beamgen.plate.width, a sine basis for f_z). No slip on both faces, tested
with the same functions, reads int K f = j omega (u(y), 0, 0), u = -int G_b F, F(y) = int f_x dz
the load per unit length; so T = K + j omega G_b on f_x's psi_0 block (the one function with
int psi dz = 1), which alone carries the beam.

K's kernel is the slip-walled tank's double series (beamgen.derive.plate_green): the block of the
velocity a of a force b is

    K_ab = sum_n sum_m (eps_n/L) f_a f_b (eps_m/W) Proj_a Proj_b [w_p G_p(k) + w_t G_t(k)],

k = sqrt(alpha_n^2 + gamma_m^2), f_x = sin(alpha_n x0), f_y = f_z = cos(alpha_n x0), Proj the
projections on cos(gamma_m z) (on sin for z), G_p the poloidal block terms.POLOIDAL_BLOCK[a, b]
(the 2-D model's at beta = k without its weights), G_t the toroidal kernel, w_p and w_t
terms.shares. Its parts:

- **m = 0** is the 2-D model's kernel per unit depth over W: beamgen.tank.operator's blocks,
  with their closed-form steady sums over n (Kummer) and their unsteady rest beyond n_max
  (beamgen.tank.rest, its cut the plate's scaled to the 2-D model's rule). With tank_length =
  width it is all there is, and T is the 2-D model's T over W (psi_0 alone, the 2-D limit).
- **1 <= m <= m_max, n <= n_max**: each term exactly, its exponentials integrated against the
  basis by the 2-D model's product rules (tank.operator.stokes_part, reflected_sum).
- **The rest**: the whole terms integrated over the wavevectors, from the kernels' values at
  the tail's grid of wavenumbers at each omega (beamgen.plate.tail).

A plate centred in x keeps f_x alone with the odd n, or f_y and f_z with the even n (n = 0
among them); off centre all three couple over every n. In open fluid (``container="open"``) the
sums over n and m become integrals over the wavevector (:func:`open_nodes`), f_x alone (the
plate is a plane of symmetry there), and there is no separate m = 0 part; ``"half-space"`` is
the same with no bottom (the half-space's reflection systems, beamgen.plate.terms.systems).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from types import ModuleType
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..generated_modules import load
from ..parameters import CONTAINERS, ParameterError, TankParameters
from ..tank.operator import WHOLE as PLANAR_WHOLE
from ..tank.operator import Operator as PlanarOperator
from ..tank.operator import Resolution as PlanarResolution
from ..tank.operator import check_wetted
from . import tail, terms
from .width import Width, components

Matrix = NDArray[np.complex128]
# Points of T evaluated together: each holds the exponentials of every (n, m) pair kept, and
# batches of about PAIR_POINTS pairs in all ran fastest (in the cube, one thread: 200 pairs 2.3 ms
# a point at 5 points against 2.7 ms at 2; 1,800 pairs, the default, 17 ms at 1 against 22 ms at 2)
PAIR_POINTS = 1000
MAX_BATCH = 8
# the tails' fluid-free parts kept (Operator._fluidless), the oldest dropped first
TAILS_KEPT = 8


class _Fluidless(NamedTuple):
    """The tail's parts free of the fluid, under a megabyte: its grid and weights
    (tail.series_tail), a unit fluid's k Y_0 and k Y_1 of each kernel at the grid, and the grid's
    integrals (terms.free_integrals, steady_moments)."""

    grid: tail.Grid
    tail: list[dict[str, NDArray]]
    unit_limits: dict[str, tuple[NDArray, NDArray]]
    grid_integrals: tuple[dict[str, NDArray], NDArray]


_TAILS: dict[tuple, _Fluidless] = {}
# the exact series' last wavenumbers over the Stokes layer's (Resolution.covering), in x and in
# z. The tail takes the whole kernel beyond them (beamgen.plate.tail, and beamgen.tank.rest for
# m = 0), so covering the layer once is enough: in water, beam mode 1 moves 2.9e-7 in Re omega
# and 3.4e-6 in Q from n_max 278 to 139, and mode 2 2e-8 and 3.9e-6 from 841 to 420 (docs/plate.md)
LAYER_TARGET = 1.0


@dataclass(frozen=True)
class Resolution:
    """The discretisation: functions along the length (``size``) and across the width
    (``width_size``), the quadrature of the 2-D part's smooth steady sum, the largest indices
    kept exactly in x and z, and the terms of the cantilever's modal sum."""

    size: int = 10
    width_size: int = 4
    points: int = 64
    n_max: int = 120
    m_max: int = 60
    beam_modes: int = 30
    # the tail's grid takes whole terms below this wavenumber (1/m), the steady limit and its
    # first-order part above (beamgen.plate.tail); None: tail.WHOLE/2 times the last x-wavenumber
    # kept, and none in the m = 0 part's rest (beamgen.tank.operator.Resolution.cut);
    # :meth:`reaching` sets it from the region searched
    cut: float | None = None

    def reaching(self, parameters: TankParameters, reach: float) -> Resolution:
        """This resolution with the tail's cut at tail.WHOLE times the Stokes wavenumber
        sqrt(reach/nu): whole terms far beyond the Stokes wavenumber of a slow mode lose
        (k/k_s)^2 of their digits to rounding, which the cut keeps near 1e-13."""
        return replace(self, cut=tail.WHOLE * math.sqrt(reach / parameters.kinematic_viscosity))

    def covering(self, parameters: TankParameters, reach: float) -> Resolution:
        """This resolution with n_max and m_max raised, where they are short, so that the last
        wavenumber kept exactly in x and in z is LAYER_TARGET times the Stokes wavenumber
        sqrt(|omega|/nu) of every |omega| <= ``reach``; the tail's cut from ``reach`` (:meth:`reaching`)."""
        stokes = math.sqrt(reach / parameters.kinematic_viscosity)
        n = math.ceil(LAYER_TARGET * stokes * parameters.tank_width / math.pi)
        m = math.ceil(LAYER_TARGET * stokes * parameters.effective_tank_length / math.pi)
        return replace(self, n_max=max(self.n_max, n), m_max=max(self.m_max, m)).reaching(parameters, reach)

    @property
    def planar(self) -> PlanarResolution:
        """The resolution of the m = 0 part (the 2-D model's operator), its rest's cut at the same
        Stokes wavenumber's multiple as the 2-D model's own (tank.operator.WHOLE, with its
        second-order part, against the tail's tail.WHOLE)."""
        cut = None if self.cut is None else self.cut * PLANAR_WHOLE / tail.WHOLE
        return PlanarResolution(self.size, self.points, self.n_max, self.beam_modes, cut)


def check_geometry(parameters: TankParameters) -> None:
    """ParameterError unless the model takes this plate: wetted, its edges clear of the walls or
    spanning the tank (beamgen.plate.width)."""
    if parameters.immersion == 0:
        raise ParameterError("model plate needs a wetted plate (immersion > 0); at immersion 0 use --model tank")
    check_wetted(parameters)
    Width.of(parameters, 1)


def x_indices(components: tuple[str, ...], n_max: int) -> NDArray[np.int64]:
    """The x-indices n <= n_max the components meet: centred in x, f_x the odd n and f_y, f_z the
    even n (cos(alpha_n L/2) = +-1), 0 among them; off centre, all three every n."""
    n = np.arange(0, n_max + 1)
    if "x" not in components:
        return n[n % 2 == 0]
    return n[n % 2 == 1] if len(components) == 1 else n


def x_factors(component: str, alpha: NDArray[np.float64], x0: float) -> NDArray[np.float64]:
    """f_c(alpha x0) of the module docstring: the sine for x, the cosine for y and z."""
    return np.sin(alpha * x0) if component == "x" else np.cos(alpha * x0)


GRADED_PANELS = 10  # open_nodes' geometric panels towards 0 (the first 2^-10 of its range; 16 moves the modes by 1e-9)
OPEN_NODES = 4  # Gauss nodes a panel (6 moves the modes by 1.4e-6)


def open_nodes(end: float, period: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Nodes and weights for int_0^end g: geometric panels of ratio 2 towards 0 (the kernel
    depends on the wavevector's direction there) up to ``period`` (or end/2 where 0), then panels
    of half ``period`` up to ``end`` (J_a J_b oscillates with period 2 pi/b across the width)."""
    x, w = np.polynomial.legendre.leggauss(OPEN_NODES)
    graded_end = min(period, end) if period else end / 2
    edges = [0.0, *(graded_end * 2.0 ** -np.arange(GRADED_PANELS, -1, -1))]
    if graded_end < end:
        step = period / 2 if period else end - graded_end
        edges += list(np.linspace(graded_end, end, max(1, math.ceil((end - graded_end) / step)) + 1)[1:])
    edges = np.array(edges)
    half = np.diff(edges)[:, None] / 2
    return (edges[:-1, None] + half * (x + 1)).ravel(), (half * w).ravel()


class Operator:
    """T(omega) and dT/domega of the plate model for one set of parameters at one resolution.

    ``container``: "tank", the slip-walled box of the parameters; or "open", no side walls (the
    fluid unbounded in x and z, under its free surface and over the no-slip bottom at
    tank_depth below it); or "half-space", open with no bottom (tank_depth then only places the
    surface). Open, the double series becomes an integral over the wavevector: the
    exact region alpha, gamma <= n_max pi/tank_width (tank_width only sets that scale) by
    open_nodes' rules, and the tail beyond it as in a tank. The 2-D model's m = 0 part is then
    not used: the integral has no separate zero mode. ``symmetry``: the class of flows
    (beamgen.plate.width), which sets the force's components and their bases."""

    def __init__(self, parameters: TankParameters, resolution: Resolution = Resolution(),
                 container: str = "tank", symmetry: str = "beam") -> None:
        if container not in CONTAINERS:
            raise ParameterError(f"container must be one of {', '.join(CONTAINERS)}, got {container!r}")
        self.open = container != "tank"
        self.half = container == "half-space"
        if self.open:
            check_wetted(parameters)
            if symmetry != "beam":
                raise ParameterError(f"symmetry {symmetry} holds only the fluid's own modes, which open fluid "
                                     "does not have (its spectrum is continuous)")
        else:
            check_geometry(parameters)
        self.parameters, self.resolution, self.container = parameters, resolution, container
        self.symmetry = symmetry
        p = parameters
        self.components = ("x",) if self.open else components(p, symmetry)
        planar = replace(p, tank_length=None, z_position=None, position=p.tank_width / 2 if self.open else p.position)
        # the m = 0 part's rest beyond n_max (beamgen.tank.rest) splits at the resolution's cut,
        # scaled to the 2-D model's multiple of the Stokes wavenumber (Resolution.planar)
        self._planar = PlanarOperator(planar, resolution.planar)
        self._rules = self._planar.rules
        self._module = load("plate_green")
        self._arguments = p.as_arguments()
        L = p.tank_width
        if self.open:
            self.widths = {"x": Width(False, np.arange(0, 2 * resolution.width_size, 2), p.width, 0.0, math.inf)}
            alpha_end = gamma_end = resolution.n_max * math.pi / L
            self._alpha, weights = open_nodes(alpha_end, 0.0)
            x_weights = {("x", "x"): weights / math.pi}
            self._gamma, gamma_weights = open_nodes(gamma_end, 2 * math.pi / p.width)
            self.open_weights = (weights, gamma_weights)  # the exact region's rules in alpha and gamma
            width = self.widths["x"]
            mode_pairs = {("x", "x"): 2 / math.pi * gamma_weights[:, None, None] * width.smooth_pairs(self._gamma)}
            means = {}
        else:
            self.widths = {c: Width.of(p, resolution.width_size, symmetry, c) for c in self.components}
            n = x_indices(self.components, resolution.n_max)
            self._alpha = n * math.pi / L
            W = p.effective_tank_length
            m = np.unique(np.concatenate([w.modes(resolution.m_max) for w in self.widths.values()]))
            self._gamma = m * math.pi / W
            eps = np.where(n == 0, 1.0, 2.0)
            x_weights = {(a, b): eps / L * x_factors(a, self._alpha, p.position) * x_factors(b, self._alpha, p.position)
                         for a in self.components for b in self.components}
            projections = {c: w.projections(self._gamma) for c, w in self.widths.items()}  # (modes, size)
            mode_pairs = {(a, b): 2 / W * projections[a][:, :, None] * projections[b][:, None, :]
                          for a in self.components for b in self.components}
            # the midpoint past the last n kept, to the next of its parity
            alpha_end = (n[-1] + (1 if n.size > 1 and n[1] - n[0] == 2 else 0.5)) * math.pi / L
            step = 2 if m.size > 1 and np.all(m % 2 == m[0] % 2) else next(iter(self.widths.values())).mode_step
            gamma_end = ((m[-1] if m.size else 0) + step / 2) * math.pi / W  # and past the last z-mode kept
            means = {c: w.means() for c, w in self.widths.items() if c != "z" and np.any(w.means())}
        self._means = means  # the components whose basis has a mean, and their means (m = 0 and the beam)
        self._offsets = np.cumsum([0] + [self.widths[c].size * resolution.size for c in self.components])
        # the blocks the series holds: velocity a of force b, their x-weights and z-modes' factors
        # the blocks on and above the diagonal: the kernel is reciprocal, K_ba = K_ab^T (tank_green's
        # symmetry, and the Galerkin matrices' to 1e-9 when each is formed on its own), so those
        # below are the transposes (:meth:`place`)
        self._blocks = [tail.Block(a, b, self.widths[a], self.widths[b], x_weights[a, b],
                                   float(a == b or {a, b} == {"y", "z"}), mode_pairs[a, b])
                        for i, a in enumerate(self.components) for b in self.components[i:]
                        if self.widths[a].size and self.widths[b].size and np.any(np.abs(x_weights[a, b]) > 1e-14)]
        self._k = np.hypot(self._alpha[None, :], self._gamma[:, None])  # (modes, indices)
        self._free = terms.free_integrals(self._rules, self._k)
        self._steady_moments = terms.steady_moments(self._rules, self._k)
        fluidless = self._fluidless(alpha_end, gamma_end)
        self._grid, self._tail, self._grid_integrals = fluidless.grid, fluidless.tail, fluidless.grid_integrals
        # the grid's wavenumbers below this take the whole term, those above the steady limit and
        # its first-order part (Resolution.cut), one split for every omega, so that T stays analytic;
        # without a region, tail.WHOLE/2 times the last x-wavenumber kept (a series covering the layer twice)
        self._cut = tail.WHOLE / 2 * alpha_end if resolution.cut is None else resolution.cut
        # k Y_0 and k Y_1 of each kernel at the grid: the tail's terms far beyond the Stokes wavenumber,
        # a unit fluid's over the viscosity (the kernels at a given j omega/nu go as 1/eta)
        self._grid_limits = {kind: (Y0 / p.viscosity, Y1 / p.viscosity)
                             for kind, (Y0, Y1) in fluidless.unit_limits.items()}

    @property
    def planar(self) -> PlanarOperator:
        """The 2-D model's operator, whose blocks are the m = 0 part."""
        return self._planar

    @property
    def module(self) -> ModuleType:
        """The generated plate_green module the kernel is evaluated by."""
        return self._module

    @property
    def width(self) -> Width:
        """f_x's basis across the width (the beam's component), or the first component's."""
        return self.widths.get("x") or self.widths[self.components[0]]

    @property
    def beam_frequencies(self) -> NDArray[np.float64]:
        """omega_k of the compliance's modal sum: the poles it puts in T."""
        return self._planar.beam_frequencies

    @property
    def unknowns(self) -> int:
        return int(self._offsets[-1])

    def part(self, component: str) -> slice:
        """The unknowns of one component of the force, ordered (a, i)."""
        c = self.components.index(component)
        return slice(int(self._offsets[c]), int(self._offsets[c + 1]))

    def parts(self) -> dict:
        """The omega-free parts T is assembled from, for beamgen.plate.precise: the kernel's
        blocks (tail.Block), the wavevectors (alpha, gamma, k), the k-exponentials' integrals
        against the length basis (terms.free_integrals, terms.steady_moments), the components
        whose basis has a mean, and the tail: each block's weights per kernel
        (tail.series_tail), its grid's wavenumbers, k Y_0 and k Y_1 of each kernel there, which
        take the whole term, and the grid's integrals (terms.free_integrals, steady_moments of its wavenumbers)."""
        return {"blocks": self._blocks, "alpha": self._alpha, "gamma": self._gamma, "k": self._k,
                "free": self._free, "steady_moments": self._steady_moments, "means": self._means,
                "tail": self._tail, "grid": self._grid.k, "grid_limits": self._grid_limits,
                "near": self._grid.k < self._cut,
                "grid_integrals": self._grid_integrals}

    @property
    def kinds(self) -> tuple[str, ...]:
        """The kernels the tail takes at its grid: the blocks' poloidal ones, then the toroidal."""
        return tuple(dict.fromkeys(kind for weights in self._tail for kind in weights))

    def steady_tail(self) -> NDArray[np.float64]:
        """What T holds beyond its exact terms, at omega -> 0: the 2-D part's steady sum over
        n > n_max (tank.operator.Operator.steady_tail) on the width basis' means, plus the tail
        with each kernel's steady half-space limit (tail.steady_matrices) at its grid: (N, N)."""
        steady = np.zeros((self.unknowns, self.unknowns))
        for block, weights in zip(self._blocks, self._tail):
            for kind, Z in weights.items():
                self.place(steady, block, self._contract(Z, self._grid_limits[kind][0]))
        if self._means:
            planar, size = self._planar.steady_tail(), self.resolution.size
            rows = {"x": slice(0, size), "y": slice(size, 2 * size)}
            W = self.parameters.effective_tank_length
            for a, mean_a in self._means.items():
                for c, mean_c in self._means.items():
                    block = planar[rows[a], rows[c]]
                    steady[self.part(a), self.part(c)] += np.kron(np.outer(mean_a, mean_c) / W, block)
        return steady

    def passivity_margin(self) -> float:
        """The smallest eigenvalue of :meth:`steady_tail`'s symmetric part over its largest in
        modulus. The exact terms (and the tail's, whole terms at its grid) are dissipative below
        the real axis and the beam is lossless (tank.operator.Operator.passivity_margin), so a
        positive margin, well above the rules' error, keeps T regular there."""
        steady = self.steady_tail()
        values = np.linalg.eigvalsh((steady + steady.T) / 2)
        return float(values[0] / np.abs(values).max())

    @staticmethod
    def _contract(Z: NDArray[np.float64], Y: NDArray) -> NDArray:
        """sum_j Z_j (x) Y_j, unknowns ordered (a, i): Z (J, n, m), Y (..., J, size, size) ->
        (..., n size, m size)."""
        n, m, size = Z.shape[1], Z.shape[2], Y.shape[-1]
        return np.einsum("jab,...jik->...aibk", Z, Y).reshape(Y.shape[:-3] + (n * size, m * size))

    def place(self, matrices: NDArray, block: tail.Block, value: NDArray) -> None:
        """Add one block's value (..., its rows, its columns) into ``matrices`` (..., N, N), and
        its transpose in the mirror block below the diagonal."""
        rows, columns = self.part(block.rows), self.part(block.columns)
        matrices[..., rows, columns] += value
        if block.rows != block.columns:
            matrices[..., columns, rows] += np.swapaxes(value, -1, -2)

    def wavevectors(self) -> dict[str, NDArray[np.float64]]:
        """The wavenumber k of every term of the exact series, per kind of its tank modes
        (beamgen.plate.model): "poloidal" for every pair (m = 0's where a component's basis has a
        mean, n >= 1), "toroidal" for n, m >= 1 where a horizontal component is. Empty in open
        fluid, which has no series."""
        if self.open:
            return {"poloidal": np.zeros(0), "toroidal": np.zeros(0)}
        planar = self._alpha[self._alpha > 0] if self._means else np.zeros(0)
        k = self._k.ravel()
        horizontal = {"x", "z"} & set(self.components)
        toroidal = np.hypot(*np.meshgrid(self._alpha[self._alpha > 0], self._gamma)).ravel() if horizontal else k[:0]
        return {"poloidal": np.concatenate([planar, k]), "toroidal": toroidal}

    def rest_wavevectors(self) -> dict[str, NDArray[np.float64]]:
        """The wavenumbers of the whole terms beyond the exact series, per kind: the tail's grid
        below its cut (beamgen.plate.tail) for each kind it takes, and the m = 0 part's rest's
        (beamgen.tank.rest). Their tank modes are poles of T at wavenumbers the tank does not
        have, with zeros of the coupled model beside them: a certified box holds none
        (beamgen.plate.model.rest_modes)."""
        if self.open:
            return {"poloidal": np.zeros(0), "toroidal": np.zeros(0)}
        grid = self._grid.k[self._grid.k < self._cut]
        kinds = self.kinds
        planar = self._planar.rest.wavenumbers if self._means else np.zeros(0)
        return {"poloidal": np.concatenate([planar, grid if set(kinds) - {tail.TOROIDAL} else grid[:0]]),
                "toroidal": grid if tail.TOROIDAL in kinds else grid[:0]}

    def _fluidless(self, alpha_end: float, gamma_end: float) -> _Fluidless:
        """The tail's parts free of the fluid (:class:`_Fluidless`), kept for the next operator
        of the same geometry and resolution (TAILS_KEPT of them: a search after a Newton run, a
        sweep over the fluid whose series stays the same). The series tail's weights run beyond
        ``alpha_end`` and ``gamma_end`` (beamgen.plate.tail)."""
        unit_fluid = replace(self.parameters, rho_fluid=1.0, viscosity=1.0)
        key = (unit_fluid, replace(self.resolution, cut=None), self.container, self.symmetry)
        if key not in _TAILS:
            spanning = all(b.row_width.spanning for b in self._blocks)  # no z-modes beyond the kept ones
            low = 0.5 * (alpha_end if spanning else min(alpha_end, gamma_end))
            grid = tail.Grid(low, 2 * tail.REACH * max(alpha_end, gamma_end) * tail.RATIO)
            weights = tail.series_tail(grid, self._blocks, self._alpha, alpha_end, self._gamma, gamma_end)
            kinds = tuple(dict.fromkeys(kind for block in weights for kind in block))  # as :attr:`kinds`
            k, unit = grid.k, unit_fluid.as_arguments()
            first = tail.first_order(self._rules, self._module, unit, 1.0, k, kinds)
            limits = {kind: (k[:, None, None] * tail.steady_matrices(self._rules, self._module, unit, k, kind),
                             k[:, None, None] * first[kind]) for kind in kinds}
            column = k[:, None]  # the grid's omega-free integrals, for its whole terms at every omega
            if len(_TAILS) >= TAILS_KEPT:
                _TAILS.pop(next(iter(_TAILS)))
            _TAILS[key] = _Fluidless(grid, weights, limits, (terms.free_integrals(self._rules, column),
                                                             terms.steady_moments(self._rules, column)))
        return _TAILS[key]

    def _tail_values(self, omega: NDArray[np.complex128]) -> dict[str, tuple[Matrix, Matrix]]:
        """k_j Y(k_j) of each kernel the tail takes at its grid, at each of the points ``omega``:
        (points, J, size, size), and the omega-derivative. The whole terms (tail.kernel_terms) below
        the cut (``near``), the steady limit and its first-order part above."""
        nu = self.parameters.kinematic_viscosity
        k = self._grid.k
        eps = 1j * omega / nu
        values = {kind: (Y0[None] + eps[:, None, None, None] * Y1[None],
                         np.broadcast_to(1j / nu * Y1, (omega.size,) + Y1.shape).copy())
                  for kind, (Y0, Y1) in self._grid_limits.items()}
        near = np.broadcast_to(k < self._cut, (omega.size, k.size))  # (points, J)
        if near.any():
            points, nodes = np.nonzero(near)
            free, moments = self._grid_integrals
            whole = tail.kernel_terms(self._rules, self._module, self._arguments, nu, omega[points], k[nodes],
                                      self.kinds, self.half, ({side: v[nodes] for side, v in free.items()},
                                                              moments[nodes]))
            for kind, (value, dvalue) in whole.items():
                values[kind][0][points, nodes] = k[nodes, None, None] * value
                values[kind][1][points, nodes] = k[nodes, None, None] * dvalue
        return values

    def _modes(self, omega: NDArray[np.complex128]) -> list[tuple[Matrix, Matrix]]:
        """For each block and each kept z-mode, the sum over the kept x-indices of its terms,
        weights included: (points, modes, size, size), and the omega-derivative. The points,
        modes and blocks share one evaluation (terms.wavevector_sums)."""
        points, modes = omega.size, self._k.shape[0]

        def rows(a: NDArray) -> NDArray:  # (modes, indices, ...) -> (points * modes, indices, ...)
            return np.broadcast_to(a, (points,) + a.shape).reshape((points * modes,) + a.shape[1:])

        weights = []
        for block in self._blocks:
            along, across = terms.shares(block.rows, block.columns, self._alpha[None, :], self._gamma[:, None])
            weights.append((terms.POLOIDAL_BLOCK[block.rows, block.columns], rows(block.x_weights * along),
                            None if across is None else rows(block.x_weights * across)))
        sums = terms.wavevector_sums(self._rules, self._module, self._arguments, self.parameters.kinematic_viscosity,
                                     np.repeat(omega, modes), rows(self._k), weights,
                                     {side: rows(free) for side, free in self._free.items()},
                                     rows(self._steady_moments), self.half)
        size = self.resolution.size
        return [(value.reshape(points, modes, size, size), dvalue.reshape(points, modes, size, size))
                for value, dvalue in sums]

    def matrices(self, omega: ArrayLike) -> tuple[Matrix, Matrix]:
        """T and dT/domega at each of the points ``omega`` (1-D): (points, N, N), the components
        in turn (:meth:`part`), each ordered (a, i): width function, length function."""
        omega = np.asarray(omega, dtype=complex).reshape(-1)
        N = self.unknowns
        T = np.zeros((omega.size, N, N), dtype=complex)
        dT = np.zeros_like(T)
        planar = self._planar
        compliance, shapes = planar.compliance, planar.beam_shapes
        W, b = self.parameters.effective_tank_length, self.parameters.width

        def add(rows: slice, columns: slice, Z: NDArray[np.float64], Y: Matrix, dY: Matrix, part: slice) -> None:
            n, m = Z.shape
            T[part, rows, columns] += np.einsum("ab,pij->paibj", Z, Y).reshape(-1, n * Y.shape[-1], m * Y.shape[-1])
            dT[part, rows, columns] += np.einsum("ab,pij->paibj", Z, dY).reshape(-1, n * Y.shape[-1], m * Y.shape[-1])

        batch = max(1, min(MAX_BATCH, round(PAIR_POINTS / max(self._k.size, 1))))
        for start in range(0, omega.size, batch):
            part = slice(start, start + batch)
            w = omega[part]
            if not self.open:  # the 2-D model's m = 0 part
                for a, mean_a in self._means.items():
                    for c, mean_c in self._means.items():
                        if a + c in planar.blocks:
                            fluid, dfluid = planar.fluid_block(a + c, w)
                            add(self.part(a), self.part(c), np.outer(mean_a, mean_c) / W, fluid, dfluid, part)
            if "x" in self.components:
                weight, dweight = compliance.weights(w[:, None])
                beam = [(shapes * v[:, None, :]) @ shapes.T for v in (weight, dweight)]
                means = self.widths["x"].means()
                add(self.part("x"), self.part("x"), np.outer(means, means) / b, *beam, part)
            if self._gamma.size:
                for block, (Y, dY) in zip(self._blocks, self._modes(w)):
                    n, m = block.row_width.size, block.column_width.size
                    size = self.resolution.size
                    for matrices, values in ((T, Y), (dT, dY)):
                        self.place(matrices[part], block, np.einsum("mab,pmij->paibj", block.mode_pairs,
                                                                     values).reshape(-1, n * size, m * size))
            # the tail: the whole terms, from the kernels at the tail's grid
            values = self._tail_values(w)
            for block, weights in zip(self._blocks, self._tail):
                for kind, Z in weights.items():
                    Y, dY = values[kind]
                    self.place(T[part], block, self._contract(Z, Y))
                    self.place(dT[part], block, self._contract(Z, dY))
        return T, dT

    def matrix(self, omega: complex) -> tuple[Matrix, Matrix]:
        """T(omega) and dT/domega at one point (:meth:`matrices`)."""
        T, dT = self.matrices([omega])
        return T[0], dT[0]
