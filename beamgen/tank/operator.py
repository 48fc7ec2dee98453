"""The coupled tank model's operator T(omega) on the wetted segment, in a Galerkin basis.

The unknown is the force density F = (F_x, F_y) that the beam exerts on the fluid along its
wetted segment (x = position, tip <= y <= H). Each component is sum_i c_i phi_i(t),
t = 2 (y - tip)/immersion - 1, phi_i = P_i^(a, b)(t) (1 - t)^a (1 + t)^b (Jacobi polynomials)
with the traction jump's end behaviour: b = -1/2 at the tip (a plate's edge) and
a = lambda - 2 = -0.405388 at the surface, the 90-degree corner between the no-slip beam and
the traction-free surface (lambda the Stokes corner exponent, beamgen.derive.corner).
No slip on both faces, tested with the same functions (Galerkin), reads
int K(y, s) F(s) ds = (j omega u(y), 0) with u = -int G_b F_x, so the operator is
T = K + j omega G_b, G_b on the xx block (beamgen.tank.beam).

K_ab(y, s) (velocity a of a force b) is the series over n of the tank's Green's function
(beamgen.derive.tank_green), summed by Kummer's method:

- the steady half-space limit of every term, summed over n >= 1 in closed form (generated
  steady_sum_*), independent of omega. Its log singularity on the diagonal,
  -log|y - s|/(4 pi eta) in the xx and yy blocks (the 2-D Stokeslet), is integrated through
  the basis' correlation (:func:`log_integrals`); the rest, smooth, by Gauss-Jacobi
  quadrature with ``points`` nodes;
- the remainder, sum over n <= n_max of the term less its limit: exponentials of the
  distances times coefficients of (omega, n) (generated direct_* and reflection_*), whose
  exponentials are integrated against the basis by graded product rules
  (beamgen.tank.product). So a Stokes layer sqrt(2 nu/|omega|) much thinner than the
  quadrature's spacing, as in water, is integrated as well as a thick one; what grows at low
  viscosity is the series' n_max (:func:`layer_resolution`).

Blocks whose x-weight sin or cos of beta x0 vanishes to rounding for an index are skipped there
(at the centre: xx keeps the odd n, yy the even n, xy and yx none).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from types import ModuleType

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..generated_modules import load
from ..parameters import ParameterError, TankParameters
from ..plate import tail
from . import product
from .basis import CORNER, TIP
from .beam import Compliance
from .rest import Rest
from .rules import (
    LOG_SIZE,
    SIDES,
    Array,
    Matrix,
    Rules,
    exponential_moments,
    real_product,
    reflected_sum,
    reflection_weights,
    stokes_part,
)

# The smallest immersion taken, as a fraction of the tank depth. The nodes' heights y are
# doubles near the depth, so distances along the segment lose depth/immersion in relative
# accuracy, and below about 5e-6 of the depth the steady tail is no longer positive definite
# (passivity_margin; measured in four tanks of width 5-82 mm and depth 20-82 mm)
MIN_IMMERSION = 2e-5
COMPONENTS = ("x", "y")
ZERO_WEIGHT = 1e-12  # |w_a w_b| below this: the block's term of that index is zero to rounding
LOG_BLOCKS = ("xx", "yy")  # the blocks whose kernel has the Stokeslet's log on the diagonal
# The Stokes layer's resolution (Operator.layer_resolution): the series' last wavenumber
# beta_n_max over the layer's sqrt(|omega|/nu). Beyond n_max the rest (beamgen.tank.rest) takes
# the whole terms up to the cut and their expansion in omega beyond, so the series needs to reach
# the layer's wavenumber about once: LAYER_TARGET is what an automatic n_max
# (Resolution.covering) reaches, and a mode below LAYER_RESOLVED is flagged. In water, beam mode
# 1 is 6e-5 off in Q at 1 and 1.5e-3 at 0.5, mode 2 3e-5 and 4e-3 (studies/coupled_water.py).
# The expansion alone (no whole terms) needs the exact terms to reach EXACT_REACH times further
# for as much: at layer resolution 2, 1e-3 in Q
LAYER_RESOLVED = 0.5
LAYER_TARGET = 1.0
EXACT_REACH = 8.0
# The rest's nodes are tank modes of their own (non-integer wavenumbers, beamgen.tank.rest), on
# the imaginary axis from about nu beta^2 of the first: a region that meets the axis keeps them
# above it when n_max reaches AXIS_TARGET times the Stokes wavenumber of its top, which then
# holds every index whose tank modes lie there (an index's lowest lies at 0.9-1 nu beta_n^2;
# 2, so that the square of beamgen.tank.solver.lowest may grow twice by 1.5)
AXIS_TARGET = 2.0
# the rest beyond n_max (beamgen.tank.rest) takes whole terms up to WHOLE times the Stokes
# wavenumber of the region searched, and their steady limit and first- and second-order parts
# in eps = j omega/nu beyond (their rest is (k_s/k)^6, 1e-6 of the term at WHOLE): there the
# whole term and its steady limit agree to (k_s/k)^2, so the whole term's rounding grows like
# (k/k_s)^2. Each operator places its cut once (Resolution.cut), so that T stays analytic in omega
WHOLE = 10.0
MAX_POINTS = 1024  # the most quadrature points with_passive_quadrature takes (and --quadrature accepts)
# points of T evaluated together (Operator.matrices): BATCH_TERMS over the terms a point takes
# (its largest block's indices and the rest's whole terms), between MIN_BATCH and MAX_BATCH. One
# call costs about 1.3 ms beside its points, and a large batch's arrays outgrow the caches: one
# thread's time a point at batches of 16, 32, 64 and 128 was 0.24, 0.19, 0.17 and 0.17 ms at 6
# functions and n_max 14, 0.45, 0.40, 0.38 and 0.39 ms at the default, and in water at n_max 400
# 2.4, 2.6, 2.6 and 3.6 ms (there the exponentials take some tens of megabytes)
BATCH_TERMS = 2048
MIN_BATCH = 16
MAX_BATCH = 128


def check_wetted(parameters: TankParameters) -> None:
    """ParameterError unless the immersion is at least MIN_IMMERSION of the tank depth. T lives on
    the wetted segment: at immersion 0 there is none (beamgen.tank.dry solves that case)."""
    if parameters.immersion == 0:
        raise ParameterError("the coupled operator needs a wetted segment (immersion > 0)")
    if parameters.immersion < MIN_IMMERSION * parameters.tank_depth:
        raise ParameterError(f"model tank takes immersion 0 (the beam out of the fluid) or at least "
                             f"{MIN_IMMERSION:g} of the tank depth "
                             f"({MIN_IMMERSION * parameters.tank_depth:.3g} m here), got {parameters.immersion:g} m: "
                             f"below it the operator loses accuracy (its passivity margin turns negative)")


@dataclass(frozen=True)
class Resolution:
    """The discretisation: basis functions per force component, quadrature nodes of the
    smooth steady part and of the beam's compliance, the largest index of the remainder
    series, and the terms of the cantilever's modal sum."""

    size: int = 12
    points: int = 64
    n_max: int = 50
    beam_modes: int = 30
    # the rest beyond n_max takes whole terms below this wavenumber (1/m), their first- and
    # second-order parts in omega above (beamgen.tank.rest). None: the expansion everywhere, which
    # is enough where the series covers the layer several times over; :meth:`reaching` sets it
    # from the region searched, as the solvers do
    cut: float | None = None
    # the cut that :meth:`reaching` places, in Stokes wavenumbers of the reach, and the rest's grid
    # points a decade in the wavenumber (beamgen.plate.tail.Grid); coarser than the defaults, the
    # rest is cheaper and its error larger (spectrum.TOLERANCE_LADDER's coarse rungs)
    whole: float = WHOLE
    per_decade: int = tail.GRID_PER_DECADE

    def reaching(self, parameters: TankParameters, reach: float) -> Resolution:
        """This resolution with the rest's cut at :attr:`whole` times the Stokes wavenumber
        sqrt(reach/nu): a whole term far beyond the Stokes wavenumber of a slow mode loses
        (k/k_s)^2 of its digits to rounding, which the default WHOLE keeps near 1e-14 at the reach."""
        return replace(self, cut=self.whole * math.sqrt(reach / parameters.kinematic_viscosity))

    def covering(self, parameters: TankParameters, reach: float, top: float = 0.0) -> Resolution:
        """This resolution with n_max raised, where it is short, to resolve the Stokes layer of
        every |omega| <= ``reach`` (layer_resolution(parameters, n_max, reach) >= LAYER_TARGET)
        and, for a region that meets the imaginary axis up to Im omega = ``top``, to hold every
        index with tank modes there (layer_resolution at ``top`` >= AXIS_TARGET, which leaves
        the rest's nodes' tank modes above it); the rest's cut from ``reach``."""
        stokes = max(LAYER_TARGET * math.sqrt(reach), AXIS_TARGET * math.sqrt(max(top, 0.0)))
        needed = math.ceil(parameters.tank_width / math.pi * stokes / math.sqrt(parameters.kinematic_viscosity))
        return replace(self, n_max=max(self.n_max, needed)).reaching(parameters, reach)


def log_integrals(size: int, a: float = CORNER, b: float = TIP) -> NDArray[np.float64]:
    """int int phi_i(t) phi_j(tau) log|t - tau| dt dtau in the basis of :func:`basis`: the
    basis' correlation C_ij(rho) (beamgen.tank.product) against log rho, plus its transpose
    (the triangle tau > t). Near rho = 0 the integrand goes like log^2 rho; the rule's graded
    panels leave under 1e-11 of it. The basis is hierarchical, so this is the leading block of
    the matrix for more functions, and the correlation of LOG_SIZE functions serves both."""
    correlation = product.correlation(max(size, LOG_SIZE), a, b)
    L = np.einsum("r,rij->ij", correlation.w * np.log(correlation.rho), correlation.values[:, :size, :size])
    return L + L.T


def wavenumbers(parameters: TankParameters, omega: complex, n: NDArray[np.float64]) -> tuple[Array, Array]:
    """q = sqrt(beta_n^2 + j omega/nu) on the principal branch (the generated modules' branch)
    and dq/domega, for the indices ``n``."""
    q = np.sqrt((n * np.pi / parameters.tank_width) ** 2 + 1j * omega / parameters.kinematic_viscosity)
    return q, 1j / (2 * parameters.kinematic_viscosity * q)


def layer_resolution(parameters: TankParameters, n_max: int, omega: complex) -> float:
    """beta_n_max sqrt(nu/|omega|): the series' last wavenumber over the Stokes layer's. Below
    LAYER_RESOLVED the rest beyond n_max (beamgen.tank.rest), an integral over the wavenumber in
    place of the sum, loses accuracy (the exponentials themselves are integrated at any |omega|
    by the product rules)."""
    return n_max * math.pi / parameters.tank_width * math.sqrt(parameters.kinematic_viscosity / abs(omega))


class Operator:
    """T(omega) and dT/domega for one set of parameters at one resolution."""

    def __init__(self, parameters: TankParameters, resolution: Resolution = Resolution()) -> None:
        parameters.check_planar("tank")
        check_wetted(parameters)
        self.parameters, self.resolution = parameters, resolution
        p = parameters
        self._module = load("tank_green")
        self._arguments = p.as_arguments()
        self._rules = rules = Rules.of(resolution.size, resolution.points, p.immersion, p.tank_depth)
        self.y, self._tip = rules.y, rules.tip
        n = np.arange(1, resolution.n_max + 1)
        beta = n * np.pi / p.tank_width
        weight = {"x": np.sin(beta * p.position), "y": np.cos(beta * p.position)}
        self._indices = {}
        for a in COMPONENTS:
            for b in COMPONENTS:
                active = n[np.abs(weight[a] * weight[b]) > ZERO_WEIGHT]
                if active.size:
                    self._indices[a + b] = active.astype(float)
        self._steady = {block: self._steady_block(block) for block in self._indices}
        self._free = {(block, side): self._free_integrals(block, side) for block in self._indices for side in SIDES}
        self._image = {block: self._image_block(block) for block in self._indices}
        self._beta_moments = {block: self._steady_moments(n) for block, n in self._indices.items()}
        self._rest = Rest(rules, p, self._indices, resolution.cut or 0.0, resolution.per_decade)
        beam = Compliance(p, self.y, resolution.beam_modes)
        self._beam = beam
        self._beam_shapes = rules.projection @ beam.shapes.T  # (size, modes)
        self._margin: float | None = None  # passivity_margin, formed on first use

    @property
    def rules(self) -> Rules:
        """The parts fixed by the basis, the quadrature and the wetted segment (:class:`Rules`)."""
        return self._rules

    @property
    def rest(self) -> Rest:
        """The series' rest beyond n_max (beamgen.tank.rest.Rest)."""
        return self._rest

    @property
    def blocks(self) -> tuple[str, ...]:
        """The blocks with at least one index of nonzero weight."""
        return tuple(self._indices)

    @property
    def module(self) -> ModuleType:
        """The generated kernel module (generated/tank_green.py)."""
        return self._module

    @property
    def beam_frequencies(self) -> NDArray[np.float64]:
        """omega_k of the compliance's modal sum: the poles it puts in T."""
        return self._beam.omega_k

    @property
    def compliance(self) -> Compliance:
        """The beam's compliance per unit depth (beamgen.tank.beam) at the quadrature's nodes."""
        return self._beam

    @property
    def beam_shapes(self) -> Matrix:
        """int phi_i psi_k over the wetted segment: (size, beam modes)."""
        return self._beam_shapes

    def parts(self) -> dict:
        """The omega-free parts T is assembled from, for beamgen.tank.precise: the blocks'
        indices, steady blocks and surface images; the correlation's nodes r (|y - s|) and its
        rows per side; the free-space shapes' integrals; the end rule's basis rows and the
        distances y - tip, H - y of its nodes; the height of the tip; the moments of
        exp(-beta y) and exp(-beta (H - y)); the beam's projected shapes, frequencies and
        modal mass."""
        return {"indices": self._indices, "steady": self._steady, "image": self._image, "r": self._rules.r,
                "correlation": self._rules.correlation, "free": self._free, "end_basis": self._rules.end_basis,
                "from_tip": self._rules.from_tip, "from_top": self._rules.from_top, "tip": np.float64(self._tip),
                "beta_moments": self._beta_moments, "beam_shapes": self._beam_shapes,
                "beam_frequencies": self._beam.omega_k, "modal_mass": self._beam.modal_mass}

    def steady_tail(self) -> NDArray[np.float64]:
        """What T holds for the indices n > n_max, free of omega: the closed-form steady sum
        less its terms n <= n_max (their direct parts from the generated direct_*_steady
        coefficients against the free-space integrals, their surface images by the image
        block), (2 size, 2 size), components as in :meth:`matrices`. Its exact value is the
        Galerkin matrix of the steady half-space Green's functions of n > n_max, positive
        definite; :meth:`passivity_margin` checks the discretised one."""
        size = self.resolution.size
        tail = np.zeros((2 * size, 2 * size))
        for block, n in self._indices.items():
            value = self._steady[block] + self._image[block]
            for side in SIDES:
                coefficients = getattr(self._module, f"direct_{block}_{side}_steady")(0.0, n, *self._arguments)
                terms = real_product(coefficients.reshape(1, -1), self._free[(block, side)])
                value = value - terms.reshape(size, size)
            rows = slice(0, size) if block[0] == "x" else slice(size, 2 * size)
            cols = slice(0, size) if block[1] == "x" else slice(size, 2 * size)
            tail[rows, cols] = value.real
        return tail

    def passivity_margin(self) -> float:
        """The smallest eigenvalue of :meth:`steady_tail`'s symmetric part over its largest in
        modulus. Re(c^H T c) is that part's quadratic form plus the kept indices' terms' (the
        exact index-n Green's functions, integrated by the product rules, dissipative where
        Im omega < 0) plus the beam's (lossless): a positive margin, well above the product
        rules' error, keeps T regular below the real axis (docs/coupled_model.md, Passivity)."""
        if self._margin is None:
            tail = self.steady_tail()
            values = np.linalg.eigvalsh((tail + tail.T) / 2)
            self._margin = float(values[0] / np.abs(values).max())
        return self._margin

    def layer_resolution(self, omega: complex) -> float:
        """:func:`layer_resolution` at this operator's parameters and series, or where its exact
        terms stop (the series', or the rest's whole terms up to its cut) over EXACT_REACH Stokes
        wavenumbers, whichever is less: beyond them the rest is its first-order part alone."""
        series = layer_resolution(self.parameters, self.resolution.n_max, omega)
        whole = (self.resolution.cut or 0.0) * math.sqrt(self.parameters.kinematic_viscosity / abs(omega))
        return min(series, max(series, whole) / EXACT_REACH)

    def _project(self, kernel: Matrix) -> Matrix:
        return self._rules.projection @ kernel @ self._rules.projection.T

    def _transform(self, values: Array) -> Array:
        """int phi_i(y) g(y) dy for g given at the end rule's nodes, one row per index: (n, size)."""
        return values @ self._rules.end_basis.T

    def _free_integrals(self, block: str, side: str) -> Matrix:
        """int int_side phi_i(y) phi_j(s) |y - s|^m exp(-beta_n |y - s|) dy ds, free of omega:
        one row per (index, power), the size x size matrix flattened along it. A coefficient
        vector of direct_{block}_{side}_free times them is the free-space shapes' Galerkin matrix."""
        rules, width = self._rules, self.parameters.tank_width
        # the number of powers, read at an arbitrary omega
        powers = getattr(self._module, f"direct_{block}_{side}_free")(1j, 1.0, *self._arguments).shape[-1]

        def integrals(n: NDArray[np.float64]) -> Array:
            decay = product.decay(n * np.pi / width, rules.r)
            rows = np.stack([decay * rules.r**m for m in range(powers)], axis=1)  # (n, m, r)
            return (rows.reshape(-1, rules.r.size) @ rules.correlation[side]).real.reshape(n.size, powers, -1)
        table = rules.per_index(("free", width, side, powers), self._indices[block], integrals)
        return table.reshape(-1, table.shape[-1])

    def _image_block(self, block: str) -> Matrix:
        """The Galerkin matrix of the direct terms' surface images summed over n <= n_max,
        sum_kl image[k, l] (H - y)^k (H - s)^l exp(-beta (2 H - y - s)): separable, and free of omega."""
        n, width, top = self._indices[block], self.parameters.tank_width, self._rules.from_top
        coefficients = getattr(self._module, f"direct_{block}_image")(0.0, n, *self._arguments).real  # (n, k, l)
        powers = coefficients.shape[-1]

        def moments_of(n: NDArray[np.float64]) -> Array:
            decay = product.decay(n * np.pi / width, top)
            return np.stack([self._transform(decay * top**k) for k in range(powers)], axis=1)
        moments = self._rules.per_index(("image", width, powers), n, moments_of)
        return np.einsum("nkl,nki,nlj->ij", coefficients, moments, moments).astype(complex)

    def _steady_block(self, block: str) -> Matrix:
        """The Galerkin matrix of the block's closed-form sum (omega-independent)."""
        p = self.parameters
        # off the diagonal at the nodes; on it, the mean of the two one-sided values a hair away
        # (the sum less its log is continuous there, and the log is integrated exactly)
        h = 1e-7 * p.immersion
        Y, S = np.meshgrid(self.y, self.y, indexing="ij")  # rows y, columns s
        summed = np.zeros(Y.shape, dtype=complex)
        for side, mask, shift in (("above", Y > S, h), ("below", Y < S, -h)):
            function = getattr(self._module, f"steady_sum_{block}_{side}")
            summed[mask] = function(1.0, 1.0, Y[mask], S[mask], *self._arguments)
            summed[np.diag_indices(self.y.size)] += 0.5 * function(1.0, 1.0, self.y + shift, self.y, *self._arguments)
        if block not in LOG_BLOCKS:
            return self._project(summed)
        log = -1 / (4 * np.pi * p.viscosity)
        distance = self._rules.distance.copy()
        np.fill_diagonal(distance, h)
        half = p.immersion / 2
        # log|y - s| = log(immersion/2) + log|t - tau|
        exact = log_integrals(self.resolution.size) + np.log(half) * np.outer(self._rules.means, self._rules.means)
        return self._project(summed - log * np.log(distance)) + log * half**2 * exact

    def _kernel(self, omega: Array, n: NDArray[np.float64]) -> Callable[[str], Array]:
        """The generated kernel functions at (omega, the indices ``n``), broadcast against each
        other, by name, sharing one prepare() of their arguments."""
        module, args = self._module, self._arguments
        prepared = module.prepare(omega, n, *args)
        return lambda name: getattr(module, name)(omega, n, *args, prepared=prepared)

    def _direct(self, block: str, kernel: Callable[[str], Array], q: Array, dq: Array) -> tuple[Matrix, Matrix]:
        """The Galerkin matrix of the direct terms of the block's indices n <= n_max: the
        Stokes part c_n exp(-q_n |y - s|) and the free-space shapes, both integrated against the
        basis' correlation (beamgen.tank.product), and the surface images; with the
        omega-derivative. Below the source the correlation is the transpose of above's.
        ``q``: (points, indices); the matrices: (points, size, size)."""
        points, size = q.shape[0], self.resolution.size
        stokes = {side: (kernel(f"direct_{block}_{side}_stokes"), kernel(f"direct_{block}_{side}_stokes_domega"))
                  for side in SIDES}
        value, dvalue = stokes_part(self._rules, stokes, q, dq, size)
        value = value + self._image[block][None]
        for side in SIDES:
            coefficients = np.stack([kernel(f"direct_{block}_{side}_free{d}").reshape(points, -1)
                                     for d in ("", "_domega")], axis=1)
            free = real_product(coefficients.reshape(2 * points, -1), self._free[(block, side)]).reshape(points, 2, -1)
            value += free[:, 0].reshape(points, size, size)
            dvalue += free[:, 1].reshape(points, size, size)
        return value, dvalue

    def _steady_moments(self, n: NDArray[np.float64]) -> Array:
        """int phi_i(y) exp(-beta y) dy and int phi_i(y) exp(-beta (H - y)) dy, the first two
        entries of the reflection basis against the basis: (n, 2, size), free of omega."""
        rules, width = self._rules, self.parameters.tank_width

        def moments_of(n: NDArray[np.float64]) -> Array:
            beta = n * np.pi / width
            return np.stack([np.exp(-beta * rules.tip)[:, None] * self._transform(product.decay(beta, rules.from_tip)),
                             self._transform(product.decay(beta, rules.from_top))], axis=1)
        return rules.per_index(("beta", width), n, moments_of)

    def _exponential_moments(self, q: Array, dq: Array, steady: Array) -> tuple[Array, Array]:
        """:func:`exponential_moments` on this operator's rules."""
        return exponential_moments(self._rules, q, dq, steady)

    def moments(self, omega: complex, n: NDArray[np.float64]) -> Array:
        """int phi_i(y) BASIS_e(y) dy for the indices ``n`` at ``omega``: (n, 4, size)."""
        q, dq = wavenumbers(self.parameters, omega, n)
        return self._exponential_moments(q, dq, self._steady_moments(n))[0]

    def _reflected(self, block: str, kernel: Callable[[str], Array], q: Array, dq: Array) -> tuple[Matrix, Matrix]:
        """The Galerkin matrix of the bottom's and the surface's reflections of the block's
        indices n <= n_max, row_a(y) M^-1 S_b BASIS(s) (generated reflection_row, _matrix and
        _source), BASIS integrated against the basis on both sides (:meth:`_exponential_moments`); with
        the omega-derivative: sum_n E^T Q E with Q = diag(row) M^-1 S (4 x 4) and E the moments.
        ``q``: (points, indices); the matrices: (points, size, size)."""
        a, b = block
        E, dE = self._exponential_moments(q, dq, self._beta_moments[block])
        Q, dQ = reflection_weights((kernel(f"reflection_row_{a}"), kernel(f"reflection_row_{a}_domega")),
                                   (kernel("reflection_matrix"), kernel("reflection_matrix_domega")),
                                   (kernel(f"reflection_source_{b}"), kernel(f"reflection_source_{b}_domega")))
        return reflected_sum(E, dE, Q, dQ)

    def _remainder(self, block: str, omega: Array) -> tuple[Matrix, Matrix]:
        """The Galerkin matrix of sum over the block's indices n <= n_max of (term - steady
        limit), and its omega-derivative, at each of the points ``omega``: (points, size, size)."""
        n = self._indices[block]
        w = omega[:, None]
        q, dq = wavenumbers(self.parameters, w, n)
        kernel = self._kernel(w, n)
        direct, ddirect = self._direct(block, kernel, q, dq)
        reflected, dreflected = self._reflected(block, kernel, q, dq)
        return direct + reflected, ddirect + dreflected

    def fluid_block(self, block: str, omega: Array) -> tuple[Matrix, Matrix]:
        """The fluid kernel's Galerkin block ``block`` (no beam) and its omega-derivative at
        each of the points ``omega`` (1-D): the closed-form steady sum plus the remainder,
        (points, size, size)."""
        value, dvalue = self._remainder(block, omega)
        if block in self._rest.kinds:
            rest, drest = self._rest.values(omega)[block]
            value, dvalue = value + rest, dvalue + drest
        return self._steady[block] + value, dvalue

    @property
    def batch(self) -> int:
        """The points of T evaluated together (BATCH_TERMS)."""
        terms = max(n.size for n in self._indices.values()) + self._rest.wavenumbers.size
        return min(MAX_BATCH, max(MIN_BATCH, BATCH_TERMS // terms))

    def matrices(self, omega: ArrayLike) -> tuple[Matrix, Matrix]:
        """T and dT/domega at each of the points ``omega`` (1-D): (points, 2 size, 2 size),
        components (x, y) in that order, each ``size`` rows. :attr:`batch` points at a time share
        every step, so a batch costs much less than its points one at a time."""
        omega = np.asarray(omega, dtype=complex).reshape(-1)
        size = self.resolution.size
        T = np.zeros((omega.size, 2 * size, 2 * size), dtype=complex)
        dT = np.zeros_like(T)
        shapes = self._beam_shapes
        batch = self.batch
        for start in range(0, omega.size, batch):
            part = slice(start, start + batch)
            w = omega[part]
            for block in self._indices:
                rows = slice(0, size) if block[0] == "x" else slice(size, 2 * size)
                cols = slice(0, size) if block[1] == "x" else slice(size, 2 * size)
                value, dvalue = self.fluid_block(block, w)
                if block == "xx":
                    weight, dweight = self._beam.weights(w[:, None])
                    value = value + (shapes * weight[:, None, :]) @ shapes.T
                    dvalue = dvalue + (shapes * dweight[:, None, :]) @ shapes.T
                T[part, rows, cols] = value
                dT[part, rows, cols] = dvalue
        return T, dT

    def matrix(self, omega: complex) -> tuple[Matrix, Matrix]:
        """T(omega) and dT/domega at one point (:meth:`matrices`)."""
        T, dT = self.matrices([omega])
        return T[0], dT[0]


def with_passive_quadrature(parameters: TankParameters, resolution: Resolution) -> Operator:
    """The operator at ``resolution``, its quadrature doubled (up to MAX_POINTS) while its
    passivity margin is not positive. The steady tail is a small difference of the
    closed-form steady sum, whose smooth part Gauss-Jacobi integrates, and its first n_max
    terms, which the product rules integrate; as n_max grows the tail shrinks and the
    quadrature's error decides its sign. In the paper's geometry at 64 points the margin is
    1.9e-8 at n_max 2000 and -7.2e-7 at 3000, in oil as in water (the steady parts scale as
    1/viscosity, so the margin is the fluid's alone); 128 points keep it positive up to 5000
    at least (studies/passivity_margin.py)."""
    operator = Operator(parameters, resolution)
    while operator.passivity_margin() <= 0 and 2 * resolution.points <= MAX_POINTS:
        resolution = replace(resolution, points=2 * resolution.points)
        operator = Operator(parameters, resolution)
    return operator
