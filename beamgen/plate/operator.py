"""The 3-D plate model's operator T(omega) on the wetted rectangle of the plate, in a tensor basis.

The unknown is the force density f_x(y, z) that the plate (the beam's wetted part, centred in x)
exerts on the fluid: sum c_ai psi_a(z) phi_i(y), phi_i the 2-D model's Jacobi functions along
the length (beamgen.tank.basis), psi_a across the width (beamgen.plate.width). No slip on both
faces, tested with the same functions, reads int K f = j omega u(y), u = -int G_b F,
F(y) = int f dz the load per unit length; so T = K + j omega G_b (psi_0's block alone carries the
beam: it is the one with int psi dz = 1).

K's kernel is the slip-walled tank's double series (beamgen.derive.plate_green),

    K = sum_n sum_m (2/L) sin^2(alpha_n x0) (eps_m/W) cos(gamma_m z) cos(gamma_m z')
        [(alpha_n/k)^2 G_p(k) + (gamma_m/k)^2 G_t(k)],   k = sqrt(alpha_n^2 + gamma_m^2),

G_p the 2-D model's xx kernel at beta = k without its weights, G_t the toroidal one. Its parts:

- **m = 0** is the 2-D model's kernel per unit depth over W: beamgen.tank.operator's xx block,
  with its closed-form steady sum over n (Kummer). With tank_length = width it is all there is,
  and T is the 2-D model's T over W (psi_0 alone, the 2-D limit).
- **1 <= m <= m_max, n <= n_max**: each term exactly, its exponentials integrated against the
  basis by the 2-D model's product rules (tank.operator.stokes_part, reflected_sum).
- **The rest**: the steady limit and its first-order part in j omega/nu, integrated over the
  wavevectors (beamgen.plate.tail).

In open fluid (``container="open"``) the sums over n and m become integrals over the wavevector
(:func:`open_nodes`), and there is no separate m = 0 part.

Only a plate centred in x is taken: there f_x decouples from f_y and f_z (the symmetry of the
beam's modes), which an off-centre plate would need.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from types import ModuleType

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..generated_modules import load
from ..parameters import ParameterError, TankParameters
from ..tank.operator import Operator as PlanarOperator
from ..tank.operator import Resolution as PlanarResolution
from ..tank.operator import check_wetted
from . import tail, terms
from .width import Width

Matrix = NDArray[np.complex128]
BATCH = 2  # points of T evaluated together: each holds the exponentials of every (n, m) pair
# the exact series' last wavenumbers over the Stokes layer's (Resolution.covering). With the
# tail's first-order part, beam mode 2 in the cube tank moves under 1e-5 in Im omega from
# m_max 60 (1.3 times the layer's) to 240, and 1e-4 from n_max 120 to 240 (docs/plate.md)
LAYER_TARGET = 2.0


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

    def covering(self, parameters: TankParameters, reach: float) -> Resolution:
        """This resolution with n_max and m_max raised, where they are short, so that the last
        wavenumber kept exactly in x and in z is LAYER_TARGET times the Stokes wavenumber
        sqrt(|omega|/nu) of every |omega| <= ``reach``: below it the tail's steady limit is
        off by O((k_s/k)^2) (beamgen.plate.tail)."""
        stokes = math.sqrt(reach / parameters.kinematic_viscosity)
        n = math.ceil(LAYER_TARGET * stokes * parameters.tank_width / math.pi)
        m = math.ceil(LAYER_TARGET * stokes * parameters.effective_tank_length / math.pi)
        return replace(self, n_max=max(self.n_max, n), m_max=max(self.m_max, m))

    @property
    def planar(self) -> PlanarResolution:
        """The resolution of the m = 0 part (the 2-D model's operator)."""
        return PlanarResolution(self.size, self.points, self.n_max, self.beam_modes)


def check_centred_in_x(parameters: TankParameters) -> None:
    """ParameterError unless the plate lies at the tank's mid-width in x (module docstring)."""
    L = parameters.tank_width
    if abs(parameters.position - L / 2) > 1e-12 * L:
        raise ParameterError(f"model plate takes a plate centred in x (position = tank_width/2 = {L / 2:g} m), got "
                             f"position = {parameters.position:g} m: off centre the force's y- and z-components "
                             "join, which the model does not yet carry")


def check_geometry(parameters: TankParameters) -> None:
    """ParameterError unless the model takes this plate: wetted, centred in x, its edges clear of
    the walls or spanning the tank (beamgen.plate.width)."""
    if parameters.immersion == 0:
        raise ParameterError("model plate needs a wetted plate (immersion > 0); at immersion 0 use --model tank")
    check_centred_in_x(parameters)
    check_wetted(parameters)
    Width.of(parameters, 1)


CONTAINERS = ("tank", "open")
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
    tank_depth below it). Open, the double series becomes an integral over the wavevector: the
    exact region alpha, gamma <= n_max pi/tank_width (tank_width only sets that scale) by
    open_nodes' rules, and the tail beyond it as in a tank. The 2-D model's m = 0 part is then
    not used: the integral has no separate zero mode."""

    def __init__(self, parameters: TankParameters, resolution: Resolution = Resolution(),
                 container: str = "tank", symmetry: str = "beam") -> None:
        if container not in CONTAINERS:
            raise ParameterError(f"container must be one of {', '.join(CONTAINERS)}, got {container!r}")
        self.open = container == "open"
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
        planar = replace(p, tank_length=None, z_position=None, position=p.tank_width / 2)
        self._planar = PlanarOperator(planar, resolution.planar)
        self._rules = self._planar.rules
        self._module = load("plate_green")
        self._arguments = p.as_arguments()
        L = p.tank_width
        if self.open:
            self.width = Width(False, np.arange(0, 2 * resolution.width_size, 2), p.width, 0.0, math.inf)
            alpha_end = gamma_end = resolution.n_max * math.pi / L
            self._alpha, weights = open_nodes(alpha_end, 0.0)
            self._x_weight = weights / math.pi
            self._gamma, weights = open_nodes(gamma_end, 2 * math.pi / p.width)
            self._pairs = 2 / math.pi * weights[:, None, None] * self.width.smooth_pairs(self._gamma)
        else:
            self.width = Width.of(p, resolution.width_size, symmetry)
            W = p.effective_tank_length
            n = np.arange(1, resolution.n_max + 1, 2)  # the odd indices: sin(alpha_n L/2) = +-1, the even ones 0
            self._alpha = n * math.pi / L
            self._x_weight = 2 / L * np.sin(self._alpha * p.position) ** 2
            m = self.width.modes(resolution.m_max)
            self._gamma = m * math.pi / W
            P = self.width.projections(self._gamma)  # (modes, size)
            self._pairs = 2 / W * P[:, :, None] * P[:, None, :]  # eps_m/W P_a P_b, m >= 1
            alpha_end = (n[-1] + 1) * math.pi / L  # the midpoint past the last odd n kept
            step = self.width.mode_step  # and past the last z-mode kept, to the next of the basis' parity
            gamma_end = ((m[-1] if m.size else 0) + step / 2) * math.pi / W
        means = self.width.means()
        self._mean_pairs = np.outer(means, means)  # int psi_a int psi_b: the beam's and m = 0's z-factor
        # per z-mode (or gamma node): the wavenumbers of its pairs and the omega-free parts of their terms
        self._k = np.hypot(self._alpha[None, :], self._gamma[:, None])  # (modes, indices)
        self._free = terms.free_integrals(self._rules, self._k)
        self._steady_moments = terms.steady_moments(self._rules, self._k)
        self._tail = self._series_tail(alpha_end, gamma_end)

    @property
    def planar(self) -> PlanarOperator:
        """The 2-D model's operator, whose xx block is the m = 0 part."""
        return self._planar

    @property
    def module(self) -> ModuleType:
        """The generated plate_green module the kernel is evaluated by."""
        return self._module

    @property
    def beam_frequencies(self) -> NDArray[np.float64]:
        """omega_k of the compliance's modal sum: the poles it puts in T."""
        return self._planar.beam_frequencies

    @property
    def unknowns(self) -> int:
        return self.resolution.size * self.width.size

    def wavevectors(self) -> dict[str, NDArray[np.float64]]:
        """The wavenumber k of every pair of the exact series that enters T, per kind of its tank
        modes (beamgen.plate.model): "poloidal" for every pair (m = 0's with a basis that has a
        mean), "toroidal" for m >= 1. Empty in open fluid, which has no series."""
        if self.open:
            return {"poloidal": np.zeros(0), "toroidal": np.zeros(0)}
        planar = self._alpha if np.any(self.width.means()) else np.zeros(0)
        k = self._k.ravel()
        return {"poloidal": np.concatenate([planar, k]), "toroidal": k}

    def _series_tail(self, alpha_end: float, gamma_end: float) -> NDArray[np.float64]:
        """beamgen.plate.tail's tail beyond ``alpha_end`` and ``gamma_end``."""
        p = self.parameters
        high = 2 * tail.REACH * max(alpha_end, gamma_end) * tail.RATIO
        kernel = tail.SteadyKernel(self._rules, self._module, self._arguments, p.kinematic_viscosity,
                                   0.5 * min(alpha_end, gamma_end), high)
        return tail.series_tail(kernel, self.width, self._x_weight, self._alpha, alpha_end, self._gamma,
                                self._pairs, gamma_end)

    def _modes(self, omega: NDArray[np.complex128]) -> tuple[Matrix, Matrix]:
        """For each kept z-mode, the sum over the kept x-indices of its terms, weights (2/L)
        sin^2, (alpha/k)^2 and (gamma/k)^2 included: (points, modes, size, size), and the
        omega-derivative. The points and modes share one evaluation (terms.wavevector_sums)."""
        points, modes = omega.size, self._k.shape[0]

        def rows(a: NDArray) -> NDArray:  # (modes, indices, ...) -> (points * modes, indices, ...)
            return np.broadcast_to(a, (points,) + a.shape).reshape((points * modes,) + a.shape[1:])

        along = self._x_weight * (self._alpha / self._k) ** 2
        across = self._x_weight * (self._gamma[:, None] / self._k) ** 2
        value, dvalue = terms.wavevector_sums(
            self._rules, self._module, self._arguments, self.parameters.kinematic_viscosity,
            np.repeat(omega, modes), rows(self._k), rows(along), rows(across),
            {side: rows(free) for side, free in self._free.items()}, rows(self._steady_moments))
        size = self.resolution.size
        return value.reshape(points, modes, size, size), dvalue.reshape(points, modes, size, size)

    def matrices(self, omega: ArrayLike) -> tuple[Matrix, Matrix]:
        """T and dT/domega at each of the points ``omega`` (1-D): (points, N, N), N = width
        functions x length functions, ordered (a, i)."""
        omega = np.asarray(omega, dtype=complex).reshape(-1)
        size, wide = self.resolution.size, self.width.size
        N = size * wide
        T = np.zeros((omega.size, N, N), dtype=complex)
        dT = np.zeros_like(T)
        planar = self._planar
        compliance, shapes = planar.compliance, planar.beam_shapes
        W, b = self.parameters.effective_tank_length, self.parameters.width

        def add(Z: NDArray[np.float64], Y: Matrix, dY: Matrix, part: slice) -> None:
            T[part] += np.einsum("ab,pij->paibj", Z, Y).reshape(-1, N, N)
            dT[part] += np.einsum("ab,pij->paibj", Z, dY).reshape(-1, N, N)

        for start in range(0, omega.size, BATCH):
            part = slice(start, start + BATCH)
            w = omega[part]
            if not self.open:  # the 2-D model's m = 0 part
                fluid, dfluid = planar.fluid_block("xx", w)
                add(self._mean_pairs / W, fluid, dfluid, part)
            weight, dweight = compliance.weights(w[:, None])
            beam = [(shapes * v[:, None, :]) @ shapes.T for v in (weight, dweight)]
            add(self._mean_pairs / b, *beam, part)
            if self._gamma.size:
                Y, dY = self._modes(w)
                T[part] += np.einsum("mab,pmij->paibj", self._pairs, Y).reshape(-1, N, N)
                dT[part] += np.einsum("mab,pmij->paibj", self._pairs, dY).reshape(-1, N, N)
            # the tail: its steady limit and its first-order part in eps = j omega/nu
            eps = 1j * w / self.parameters.kinematic_viscosity
            T[part] += self._tail[0] + eps[:, None, None] * self._tail[1]
            dT[part] += 1j / self.parameters.kinematic_viscosity * self._tail[1]
        return T, dT

    def matrix(self, omega: complex) -> tuple[Matrix, Matrix]:
        """T(omega) and dT/domega at one point (:meth:`matrices`)."""
        T, dT = self.matrices([omega])
        return T[0], dT[0]

    def smallest_singular_ratio(self, omega: complex) -> float:
        """sigma_min/sigma_max of T(omega): near rounding at a mode."""
        singular = np.linalg.svd(self.matrix(omega)[0], compute_uv=False)
        return float(singular[-1] / singular[0])
