"""The strip model's modes: a cantilever partly immersed in an open body of fluid.

The wetted segment carries Sader's hydrodynamic load (beamgen.strip.hydrodynamic), the dry one
none; the frequency matrix is generated from beamgen.derive.strip. Gamma was fitted for real
Re, and is not analytic across its branch cut, so a complex root is found as a fixed point:
Gamma frozen at Gamma(Re(omega)), the frozen matrix's root by Newton on its generated
derivative, Gamma updated, until omega changes by less than 1e-13 |omega|. The root is
reached by continuation from the in-vacuo mode, the fluid load scaled by c = 0 -> 1.

Each root carries two numbers: the 30-digit residual |D/(omega D')| of the frozen problem
(mpmath twin) and the certificate of the frozen problem, its winding number (1) around a
box about the root. The fixed point itself is Sader's approximation: for Q >> 1 it is the
resonance of the frequency response (checked against :func:`frequency_response`).
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..generated_modules import load
from ..linalg import null_vector, trace_solve
from ..mode import Mode
from ..parameters import ParameterError, StripParameters
from ..roots import (
    Box,
    Characteristic,
    ContourError,
    batched_newton,
    find_roots,
    step_counts,
    trace_of_solve,
    verified_residual,
    winding_number,
)
from .hydrodynamic import (
    HYDRO,
    REYNOLDS_RANGE,
    fit_range,
    gamma_thick,
    gamma_three_d,
    hydrodynamic_function,
    reynolds,
)
from .tables import ASPECT_MAX, TableRangeError

KAPPA_ITERATIONS = 60  # StripModel._three_d: its contraction gains 1e-13 in about 25


class FitRangeError(ParameterError):
    """A mode's Reynolds number lies outside the range where Sader's Gamma was fitted."""


@dataclass(frozen=True)
class StripMode(Mode):
    """A mode of the strip model: a Mode (n None, kind beam) with its order, the frozen Gamma,
    Re and the winding number of the frozen problem around it."""

    order: int = 0  # k of the in-vacuo mode it continues
    gamma: complex = 0j  # Gamma(Re omega), beamgen's convention
    reynolds: float = 0.0
    counted: int = 0  # zeros of the frozen problem up to (1 + ORDER_SHELL) |omega| (order: k)
    below: int = 0  # and below (1 - ORDER_SHELL) |omega| (order: k - 1)
    kappa: float = math.nan  # the 3-D Gamma's kappa (StripModel.kappa); nan for the 2-D functions
    fit_range: tuple[float, float] = REYNOLDS_RANGE  # Sader's Re where its Gamma holds unextrapolated

    @property
    def order_certified(self) -> bool:
        return self.below == self.order - 1 and self.counted == self.order

    @property
    def in_fit_range(self) -> bool:
        return not self.gamma or self.fit_range[0] <= self.reynolds <= self.fit_range[1]

    def to_dict(self) -> dict:
        return {**super().to_dict(), "order": self.order, "reynolds": self.reynolds, "gamma_re": self.gamma.real,
                "gamma_im": self.gamma.imag, "reynolds_in_fit_range": self.in_fit_range,
                "order_below": self.below, "order_within": self.counted,
                "kappa": self.kappa if math.isfinite(self.kappa) else None}


class StripModel:
    """The generated strip matrix bound to one set of parameters and one hydrodynamic function
    (beamgen.strip.hydrodynamic.HYDRO: "2d", "3d" or "thick")."""

    def __init__(self, parameters: StripParameters, hydro: str = "2d", extrapolate: bool = False) -> None:
        if hydro not in HYDRO:
            raise ParameterError(f"unknown hydrodynamic function {hydro!r}; available: {', '.join(HYDRO)}")
        if hydro == "thick" and parameters.thickness > ASPECT_MAX * parameters.width:
            raise ParameterError(f"hydro thick: thickness/width = {parameters.thickness / parameters.width:.3g} "
                                 f"exceeds {ASPECT_MAX:g}, the table's largest interpolated aspect")
        # extrapolate: the 3-D table beyond its largest Re (hydrodynamic.gamma_three_d's extend)
        self.parameters, self.hydro, self.extrapolate = parameters, hydro, extrapolate
        self.viscosity: float | NDArray[np.float64] = parameters.viscosity  # one per point in a _Batch
        self._module = load("strip")

    def _arguments(self, hydro: ArrayLike) -> tuple:
        p = self.parameters
        hydro = np.asarray(hydro, dtype=complex)
        # [()] turns a 0-d array into a scalar (the mpmath twin takes scalars only)
        return (p.E, p.rho_beam, p.width, p.thickness, p.length, p.rho_fluid, p.immersion,
                hydro.real[()], hydro.imag[()])

    def at_rows(self, rows: NDArray[np.int64]) -> StripModel:
        """The model for the points ``rows`` of an evaluation: itself (one viscosity for all)."""
        return self

    def gamma(self, omega: ArrayLike, scale: ArrayLike = 1.0) -> NDArray[np.complex128]:
        """Gamma at each omega, evaluated at |Re omega| (0 when nothing is wetted or there is no
        fluid). ``scale``: the load's scale c (continuation from vacuum, :func:`from_vacuum`), which
        the 3-D function's wavenumber depends on (:meth:`_three_d`)."""
        p = self.parameters
        omega = np.asarray(omega, dtype=complex)
        w = np.abs(omega.real)
        if not p.loaded:
            return np.zeros(w.shape, dtype=complex)
        if self.hydro == "3d":
            return self._three_d(omega, scale)
        if self.hydro == "thick":
            return gamma_thick(w, p.rho_fluid, self.viscosity, p.width, p.thickness / p.width)
        return hydrodynamic_function(w, p.rho_fluid, self.viscosity, p.width)

    def _three_d(self, omega: NDArray[np.complex128], scale: ArrayLike) -> NDArray[np.complex128]:
        """The 3-D Gamma at kappa = k b, k the wetted segment's flexural wavenumber:
        k^4 = m (1 + c T Gamma) omega^2/EI (m = rho_beam b h, EI = E b h^3/12), so kappa is
        b (12 rho_beam/(E h^2))^(1/4) |omega|^(1/2) |1 + c T Gamma|^(1/4). Fully immersed, a root
        of the frozen problem has omega^2 (1 + T Gamma) = omega_vac,n^2, so kappa is Van Eysden &
        Sader's C_n b/length there exactly. Gamma depends on kappa and kappa on Gamma: iterated
        from the dry beam's kappa (a contraction: d log kappa/d log Gamma <= 1/4)."""
        p = self.parameters
        w = np.abs(omega.real)
        extend = self.extrapolate
        gamma = gamma_three_d(w, p.rho_fluid, self.viscosity, p.width, self.kappa(omega, 0j), extend)
        for _ in range(KAPPA_ITERATIONS):
            new = gamma_three_d(w, p.rho_fluid, self.viscosity, p.width, self.kappa(omega, gamma, scale), extend)
            if np.all(~np.isfinite(new) | (np.abs(new - gamma) <= 1e-13 * np.abs(new))):
                return new
            gamma = new
        raise ArithmeticError("the 3-D Gamma's wavenumber iteration did not settle")

    def kappa(self, omega: ArrayLike, gamma: ArrayLike, scale: ArrayLike = 1.0) -> NDArray[np.float64]:
        """kappa = k b of the wetted segment at omega loaded by scale * gamma (:meth:`_three_d`)."""
        p = self.parameters
        dry = p.width * (12 * p.rho_beam / (p.E * p.thickness**2)) ** 0.25 * np.sqrt(np.abs(omega))
        return dry * np.abs(1 + p.added_mass_ratio * np.asarray(scale, dtype=float) * gamma) ** 0.25

    def matrix(self, omega: ArrayLike, hydro: complex) -> NDArray[np.complex128]:
        return self._module.matrix(omega, *self._arguments(hydro))

    def log_derivative(self, omega: ArrayLike, hydro: complex) -> NDArray[np.complex128]:
        """D'/D at frozen Gamma (Jacobi's formula)."""
        module, args = self._module, self._arguments(hydro)
        prepared = module.prepare(omega, *args)
        return (trace_solve(module.matrix(omega, *args, prepared=prepared),
                            module.matrix_domega(omega, *args, prepared=prepared))
                + module.log_scale_domega(omega, *args, prepared=prepared))

    def log_f(self, omega: ArrayLike, hydro: complex) -> NDArray[np.complex128]:
        """log D, D the frozen determinant in the paper's bases (entire in omega)."""
        module, args = self._module, self._arguments(hydro)
        prepared = module.prepare(omega, *args)
        sign, logabs = np.linalg.slogdet(module.matrix(omega, *args, prepared=prepared))
        return np.log(sign) + logabs + module.log_scale(omega, *args, prepared=prepared)

    def characteristic(self) -> Characteristic:
        """D(omega; Gamma) of the problem frozen at Gamma, through log D and D'/D."""
        return Characteristic(self.log_f, self.log_derivative)


def _frozen_roots(model: StripModel, omega: ArrayLike, hydro: ArrayLike,
                  iterations: int = 60) -> tuple[NDArray[np.complex128], NDArray[np.bool_]]:
    """Newton on D(.; hydro) for every entry of omega at once (hydro broadcast against it;
    roots.batched_newton), and which entries converged. Converged: a step below 1e-14 |z|;
    where the heavily loaded wetted segment leaves D a few digits fewer (Q ~ 1, Re << 1) the
    steps stall at about 1e-13 |z|, and a smallest step below STALLED_STEP |z| is accepted (the
    30-digit residual says how good the root is)."""
    z = np.array(omega, dtype=complex, ndmin=1)
    h = np.broadcast_to(np.asarray(hydro, dtype=complex), z.shape)
    return batched_newton(lambda w, rows: model.log_derivative(w, h[rows]), z, 1e-14, STALLED_STEP, iterations)


def _newton(model: StripModel, omega: ArrayLike, hydro: ArrayLike, iterations: int = 60) -> NDArray[np.complex128]:
    """:func:`_frozen_roots`; ArithmeticError unless every entry converged."""
    z, converged = _frozen_roots(model, omega, hydro, iterations)
    if not converged.all():
        raise ArithmeticError("Newton did not converge on the frozen problem")
    return z


STALLED_STEP = 1e-11


def settle(model: StripModel, omega: ArrayLike, scale: ArrayLike = 1.0, iterations: int = 60
           ) -> tuple[NDArray[np.complex128], NDArray[np.complex128], NDArray[np.bool_]]:
    """omega with D(omega; scale Gamma(Re omega)) = 0 from each start, all at once; Gamma; and
    which entries settled (NaN where not: Newton failed, or the update did not settle).

    Gamma depends on Re(omega) alone, so the fixed point is one real equation per start,
    g(x) = Re z(Gamma(x)) - x = 0 with z the frozen problem's root: after the first plain
    update, secant steps on g (plain updates where the secant would move x by more than
    half), which keeps the count of updates small where Q ~ 1 and the plain update barely
    contracts. An entry stops once it has settled (omega changes by at most 1e-13 |omega|),
    so that each follows the path it would follow alone."""
    omega = np.array(omega, dtype=complex, ndmin=1)
    scale = np.broadcast_to(np.asarray(scale, dtype=float), omega.shape)
    roots = np.full(omega.shape, np.nan, dtype=complex)
    hydros = np.full(omega.shape, np.nan, dtype=complex)
    settled, active = np.zeros(omega.shape, dtype=bool), np.ones(omega.shape, dtype=bool)
    x_old, g_old = np.zeros(omega.shape), np.zeros(omega.shape)
    for iteration in range(iterations):
        rows = np.flatnonzero(active)
        if rows.size == 0:
            break
        here = model.at_rows(rows)  # a batch's entries settle at their own pace
        hydro = scale[rows] * here.gamma(omega[rows], scale[rows])
        new, converged = _frozen_roots(here, omega[rows], hydro)
        done = converged & (np.abs(new - omega[rows]) <= 1e-13 * np.abs(new))
        roots[rows[done]], hydros[rows[done]], settled[rows[done]] = new[done], hydro[done], True
        active[rows[~converged | done]] = False
        going = converged & ~done
        rows, new = rows[going], new[going]
        x, g = omega[rows].real, new.real - omega[rows].real
        start = new
        if iteration:
            with np.errstate(invalid="ignore", divide="ignore"):
                secant = x - g * (x - x_old[rows]) / (g - g_old[rows])
            usable = np.isfinite(secant) & (np.abs(secant - x) <= 0.5 * np.abs(x))
            start = np.where(usable, secant + 1j * new.imag, new)
        x_old[rows], g_old[rows] = x, g
        omega[rows] = start
    return roots, hydros, settled


def fixed_points(model: StripModel, omega: ArrayLike, scale: float = 1.0,
                 iterations: int = 60) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """:func:`settle`'s omega and Gamma; ArithmeticError unless every entry settled."""
    roots, hydro, settled = settle(model, omega, scale, iterations)
    if not settled.all():
        raise ArithmeticError("the Gamma update did not settle")
    return roots, hydro


def fixed_point(model: StripModel, omega: complex, scale: float = 1.0) -> tuple[complex, complex]:
    """:func:`fixed_points` for one start."""
    root, hydro = fixed_points(model, [omega], scale)
    return complex(root[0]), complex(hydro[0])


def _disk_counts(model: StripModel, guess: NDArray[np.complex128], root: NDArray[np.complex128],
                 scale: ArrayLike = 1.0) -> NDArray[np.int64]:
    """Zeros of the problem frozen at each root's Gamma (times ``scale``) in the step's disk
    (roots.step_counts)."""
    hydro = scale * model.gamma(root, scale)
    return step_counts(lambda z, rows: model.log_f(z, hydro[rows, None]),
                       lambda z, rows: model.log_derivative(z, hydro[rows, None]), guess, root)


class _Batch(StripModel):
    """The strip model at one viscosity per evaluation point (a flat batch of points)."""

    def __init__(self, parameters: StripParameters, viscosities: NDArray[np.float64], hydro: str = "2d") -> None:
        super().__init__(parameters, hydro)
        self.viscosity = viscosities

    def at_rows(self, rows: NDArray[np.int64]) -> _Batch:
        """The batch of the points ``rows`` alone."""
        subset = copy.copy(self)
        subset.viscosity = self.viscosity[rows]
        return subset


def strip_residual(model: StripModel, omega: complex, hydro: complex, digits: int = 30) -> float:
    """roots.verified_residual of the problem frozen at ``hydro``, by the mpmath twin."""
    twin = load("strip_mp")
    args = model._arguments(hydro)

    def log_derivative(z):
        return trace_of_solve(twin.matrix(z, *args), twin.matrix_domega(z, *args), 8) + twin.log_scale_domega(z, *args)

    return verified_residual(log_derivative, omega, digits)


# Continuation in the load scale c (0 -> 1) from the in-vacuo mode, in equal steps of
# lambda = log(1 + c a), a = T |Gamma| at the in-vacuo frequency (T: added_mass_ratio), the
# log of the wetted mass ratio, of which log omega changes by about -1/2 per unit. The first
# and largest step in lambda, the smallest before giving up; a certified step lets the next
# grow by GROWTH. A step is accepted when its fixed point lies within STEP_REACH |omega| of
# its prediction (a tenth of the relative gap of cantilever modes 30 and 31) and the disk
# around it holds one zero of its frozen problem.
FIRST_STEP, LARGEST_STEP, SMALLEST_STEP, GROWTH, STEP_REACH = 0.05, 0.2, 1e-7, 1.5, 6e-3


def from_vacuum(model: StripModel, orders: list[int]) -> list[tuple[complex, complex] | None]:
    """(omega, Gamma) of each mode k of ``orders``, continued from the in-vacuo mode k as the
    fluid load scale c grows from 0 to 1 (no order check: see :func:`modes`); None where the
    continuation stalls (a step below SMALLEST_STEP). The modes advance together, each with its
    own step: predicted by the fully immersed law omega ~ (1 + c T Gamma)^(-1/2) at the last
    Gamma, then by a secant of log omega in lambda, accepted as described at STEP_REACH, else
    halved."""
    parameters = model.parameters
    vacuum = np.array([parameters.vacuum_frequency(k) for k in orders], dtype=complex)
    omega, ok = _frozen_roots(model, vacuum, 0j)
    hydro = np.zeros(omega.shape, dtype=complex)
    if parameters.loaded:
        t = parameters.added_mass_ratio
        hydro = model.gamma(np.where(ok, omega, vacuum))
        a = t * np.abs(hydro)
        total = np.log1p(a)
        here, step = np.zeros(omega.shape), np.full(omega.shape, FIRST_STEP)
        before_here, before_omega = np.zeros(omega.shape), omega.copy()
        secant = np.zeros(omega.shape, dtype=bool)  # a step was taken: predict by the secant
        active = ok.copy()
        while active.any():
            rows = np.flatnonzero(active)
            there = np.minimum(total[rows], here[rows] + step[rows])
            scale, last_scale = np.expm1(there) / a[rows], np.expm1(here[rows]) / a[rows]
            w = omega[rows]
            with np.errstate(invalid="ignore", divide="ignore"):
                law = w * np.sqrt((1 + last_scale * t * hydro[rows]) / (1 + scale * t * hydro[rows]))
                line = w * (w / before_omega[rows]) ** ((there - here[rows]) / (here[rows] - before_here[rows]))
            guess = np.where(secant[rows], line, law)
            root, new_hydro, good = settle(model, guess, scale)
            good &= np.abs(root - guess) <= STEP_REACH * np.abs(root)
            if good.any():
                good[good] = _disk_counts(model, guess[good], root[good], scale[good]) == 1
            failed = rows[~good]
            step[failed] /= 2
            stalled = failed[step[failed] < SMALLEST_STEP]
            ok[stalled], active[stalled] = False, False
            moved = rows[good]
            before_here[moved], before_omega[moved], secant[moved] = here[moved], omega[moved], True
            omega[moved], hydro[moved], here[moved] = root[good], new_hydro[good], there[good]
            step[moved] = np.minimum(LARGEST_STEP, GROWTH * step[moved])
            active[moved] = here[moved] < total[moved]
    return [(complex(w), complex(h)) if good else None for w, h, good in zip(omega, hydro, ok)]


# Relative half-width of the shell (1 -+ ORDER_SHELL) |omega_k| of the order certificate;
# the polygons' chords fall short of their arcs by at most 1 - cos(pi/256) = 8e-5 of the radius.
ORDER_SHELL = 1e-3
ORDER_ARC = (-np.pi / 16, 3 * np.pi / 8)  # the sector's rays: every zero with Re > 0 has 0 <= arg < pi/4
ORDER_VERTICES = 56  # on the outer arc: 7 pi/16 / 56 = pi/128 each


def zero_free_radius(parameters: StripParameters, hydro: complex) -> float:
    """A radius below which the problem frozen at ``hydro`` has no zero: half the Rayleigh
    bound |omega|^2 >= omega_vac,1^2 / max(1, |1 + T Gamma|), T = pi rho b/(4 rho_beam h).
    It follows from omega^2 = u*Ku / u*Mu with u*Ku >= omega_vac,1^2 m int |u|^2 and
    |u*Mu| <= max(1, |1 + T Gamma|) m int |u|^2, m = rho_beam h b, the wetted mass per length
    being m (1 + T Gamma) (Sader 1998, Eq. 9)."""
    t = parameters.added_mass_ratio
    return 0.5 * parameters.vacuum_frequency(1) / float(np.sqrt(max(1.0, abs(1 + t * hydro))))


def sector(inner: float, outer: float) -> list[complex]:
    """Counter-clockwise polygon of the annular sector inner <= |omega| <= outer between the
    rays ORDER_ARC, its vertices on the arcs (ORDER_VERTICES on the outer one, 8 on the inner)."""
    low, high = ORDER_ARC
    out = outer * np.exp(1j * np.linspace(low, high, ORDER_VERTICES + 1))
    back = inner * np.exp(1j * np.linspace(high, low, 9))
    return [complex(z) for z in np.r_[out, back]]


@dataclass(frozen=True)
class Order:
    """The order certificate of one mode: zeros (Re > 0) of the problem frozen at its Gamma in
    the sector polygons of radius (1 - ORDER_SHELL) |omega| and (1 + ORDER_SHELL) |omega|;
    -1 where the contour could not be resolved."""

    below: int
    within: int

    def proves(self, k: int) -> bool:
        """below = k - 1 and within = k: the mode is the k-th zero of its frozen problem by
        |omega|, and the only one in the shell."""
        return self.below == k - 1 and self.within == k


def order_counts(model: StripModel, omega: complex, hydro: complex) -> Order:
    """The :class:`Order` of a root ``omega`` of the problem frozen at ``hydro``, by the
    argument principle on :func:`sector` polygons. Every zero with Re > 0 lies in
    0 <= arg < pi/4, since omega^2 = u*Ku / u*Mu and u*Mu has its argument in (-pi/2, 0]
    (Gamma_i >= 0, beamgen's sign)."""
    inner = zero_free_radius(model.parameters, hydro)
    frozen = model.characteristic().at(hydro)
    counts = []
    for radius in ((1 - ORDER_SHELL) * abs(omega), (1 + ORDER_SHELL) * abs(omega)):
        if radius <= inner:
            counts.append(0)
            continue
        try:
            counts.append(winding_number(frozen, sector(inner, radius)).count)
        except ContourError:
            counts.append(-1)
    return Order(*counts)


def frozen_zeros(model: StripModel, hydro: complex, reach: float) -> list[complex]:
    """The zeros with Re > 0 of the problem frozen at ``hydro`` in the box that holds the
    sector 0 <= arg < pi/4 from zero_free_radius out to ``reach``, sorted by |omega|.
    ArithmeticError if some are counted and not found."""
    inner = zero_free_radius(model.parameters, hydro)
    box = Box(inner * np.cos(np.pi / 4), reach, -1e-3 * inner, reach)
    result = find_roots(model.characteristic().at(hydro), box)
    if result.found != result.counted:
        raise ArithmeticError(f"frozen problem: counted {result.counted} zeros, found {result.found}")
    return sorted(result.roots, key=abs)


def kth_fixed_point(model: StripModel, k: int, omega: complex, iterations: int = 60) -> tuple[complex, complex]:
    """The fixed point omega = z_k(Gamma(Re omega)), z_k(Gamma) the k-th zero by |omega| of
    the problem frozen at Gamma (:func:`frozen_zeros`), iterated from ``omega``: the slow,
    sure path for a mode whose continuation failed its order certificate."""
    for _ in range(iterations):
        hydro = complex(model.gamma(omega))
        zeros = frozen_zeros(model, hydro, 2 * max(abs(omega), model.parameters.vacuum_frequency(k)))
        if len(zeros) < k:
            raise ArithmeticError(f"the frozen problem has fewer than {k} zeros in reach")
        new = complex(_newton(model, zeros[k - 1], hydro)[0])
        if abs(new - omega) <= 1e-13 * abs(new):
            return new, hydro
        omega = new
    raise ArithmeticError(f"the k-th zero iteration for mode {k} did not settle")


def modes(parameters: StripParameters, orders: list[int], model: StripModel | None = None,
          hydro: str = "2d", extrapolate: bool = False) -> list[StripMode]:
    """Modes ``orders``: by :func:`from_vacuum` (all at once), then each certified as the k-th
    zero of the problem frozen at its Gamma (:func:`order_counts`); where the continuation
    failed or landed on another order, by :func:`kth_fixed_point` from there. With their
    30-digit residuals and order counts. ``hydro`` (HYDRO) and ``extrapolate`` (StripModel)
    where no ``model`` is given."""
    model = model or StripModel(parameters, hydro, extrapolate)
    return [_certified(model, k, start) for k, start in zip(orders, starting_points(model, orders))]


def starting_points(model: StripModel, orders: list[int]) -> list[tuple[complex, complex] | None]:
    """(omega, Gamma) of each mode of ``orders`` as :func:`from_vacuum` gives it; with a
    tabulated Gamma ("3d", "thick"), the 2-D function's modes, each then settled on the
    table's Gamma (a table ends before the vacuum's Reynolds number of the higher modes,
    which the load's continuation from vacuum would pass through). None where either fails."""
    if model.hydro == "2d":
        return from_vacuum(model, orders)
    two_d = StripModel(model.parameters)
    two_d.viscosity = model.viscosity
    found = from_vacuum(two_d, orders)
    known = [i for i, start in enumerate(found) if start is not None]
    out: list[tuple[complex, complex] | None] = [None] * len(orders)
    if known:
        roots, hydros, settled = settle(model, [found[i][0] for i in known])
        for i, root, hydro, ok in zip(known, roots, hydros, settled):
            out[i] = (complex(root), complex(hydro)) if ok else None
    return out


def mode(parameters: StripParameters, k: int, model: StripModel | None = None, hydro: str = "2d") -> StripMode:
    """Mode k (:func:`modes`)."""
    return modes(parameters, [k], model, hydro)[0]


def in_vacuo(parameters: StripParameters, omega):
    """``omega`` with its imaginary part exactly 0 where no fluid loads the beam (immersion 0
    or rho_fluid 0): the cantilever's own problem is real, and its roots are real (root finders
    leave about 1e-16 |omega|, which made Q 4e15, or negative: a growing mode)."""
    return omega if parameters.loaded else np.real(omega) + 0j


def _certified(model: StripModel, k: int, start: tuple[complex, complex] | None) -> StripMode:
    parameters = model.parameters
    order = Order(-1, -1)
    omega, hydro = complex(parameters.vacuum_frequency(k)), 0j
    if start is not None:
        try:
            order = order_counts(model, *start)
            omega, hydro = start
        except ArithmeticError:
            pass
    if not order.proves(k):
        omega, hydro = kth_fixed_point(model, k, omega)
        order = order_counts(model, omega, hydro)
    omega = in_vacuo(parameters, omega)
    re = float(reynolds(abs(omega.real), parameters.rho_fluid, parameters.viscosity, parameters.width))
    kappa = float(model.kappa(omega, hydro)) if model.hydro == "3d" and parameters.loaded else math.nan
    return StripMode(omega, None, strip_residual(model, omega, hydro), "beam", k, hydro,
                     re if parameters.loaded else 0.0, order.within, order.below, kappa, fit_range(model.hydro))


def solve_strip(parameters: StripParameters, count: int, extrapolate: bool = False,
                hydro: str = "2d") -> list[StripMode]:
    """Modes 1..``count`` (:func:`modes`) with the hydrodynamic function ``hydro`` (HYDRO).
    Raises FitRangeError when a mode's Reynolds number lies outside where its Gamma holds
    (hydrodynamic.fit_range: Sader's fit, or a table's rows), unless ``extrapolate``, which
    also extends the 3-D table above its largest Re (hydrodynamic.gamma_three_d); and
    TableRangeError when a tabulated Gamma is asked for outside its table otherwise."""
    found = modes(parameters, list(range(1, count + 1)), hydro=hydro, extrapolate=extrapolate)
    outside = [m for m in found if not m.in_fit_range]
    if outside and not extrapolate:
        raise FitRangeError(outside_message(outside))
    return found


def modes_in_range(parameters: StripParameters, count: int,
                   hydro: str = "2d") -> tuple[list[StripMode], StripMode | None]:
    """Modes 1, 2, ... up to ``count``, stopping before the first whose Reynolds number lies
    outside where its Gamma holds (hydrodynamic.fit_range): the modes, and that first one (None
    where all ``count`` hold). FitRangeError where mode 1 is already outside; a tabulated Gamma
    that leaves its table stops the list there too."""
    model = StripModel(parameters, hydro, extrapolate=True)
    found: list[StripMode] = []
    for k in range(1, count + 1):
        try:
            (next_mode,) = modes(parameters, [k], model)
        except TableRangeError:
            next_mode = None
        if next_mode is None or not next_mode.in_fit_range:
            if not found:
                raise FitRangeError(outside_message([next_mode]) if next_mode is not None
                                    else "strip: mode 1 lies outside the tabulated Gamma")
            return found, next_mode
        found.append(next_mode)
    return found, None


def outside_message(outside: list[StripMode]) -> str:
    """One line naming the modes whose Re lies outside where their Gamma holds."""
    listed = ", ".join(f"{m.order} (Re = {m.reynolds:.3g})" for m in outside)
    low, high = outside[0].fit_range
    return (f"strip: mode{'s' if len(outside) > 1 else ''} {listed} outside {low:.3g} <= Re <= {high:.3g}, where "
            f"its Gamma was fitted or tabulated, and its extrapolation can make a mode grow; accept it with "
            f"--extrapolate (API: extrapolate=True)")


LOADS = ("force", "moment")
READS = ("deflection", "slope")


def frequency_response(parameters: StripParameters, omegas: ArrayLike, hydro: str = "2d", point: float = 0.0,
                       force_at: float = 0.0, load: str = "force", read: str = "deflection") -> NDArray[np.complex128]:
    """The deflection (``read`` = "deflection") or the slope du/dt ("slope") at ``point`` per
    unit ``load`` ("force", or "moment", conjugate to du/dt) at ``force_at``, both distances t
    from the tip (m), at real omegas, all at once, Gamma evaluated at each omega.

    At the tip the load is the free tip's shear or moment row, EI u'''(0) = F or EI u''(0) = -M.
    Inside a segment of wavenumber K a point force adds H(t - s) g(t - s) to its deflection,
    g = (sinh K t - sin K t)/(2 EI K^3): g, g', g'' vanish at t = s and EI g''' = 1 there, the
    jump a point force makes; a point moment adds -g' (g', g''' vanish, EI g'' = 1: a moment
    that does work on du/dt, t running towards the clamp, lowers u''). The rows at
    the segment's far end (the surface's continuity for the wetted one, the clamp for the dry
    one) take those values there to their right-hand side. g depends on K^4 only, so on no
    branch of K. At omega -> 0 the response tends to the static cantilever's; for a point's
    deflection under its own force, or its slope under its own moment, Im <= 0 (passive in
    exp(+j omega t))."""
    p = parameters
    for name, where in (("point", point), ("force_at", force_at)):
        if not 0.0 <= where <= p.length:
            raise ParameterError(f"{name} must be in [0, length] = [0, {p.length}] m from the tip, got {where}")
    if load not in LOADS or read not in READS:
        raise ParameterError(f"load must be one of {LOADS} and read one of {READS}, got {load!r} and {read!r}")
    model = StripModel(p, hydro)
    w = np.atleast_1d(np.asarray(omegas, dtype=float))
    gamma = model.gamma(w)
    args = model._arguments(gamma)
    EI = p.E * p.width * p.thickness**3 / 12
    Omega = (p.rho_beam * p.width * p.thickness / EI) ** 0.25 * np.sqrt(w)
    wet = force_at <= p.immersion
    # the loaded segment's K^4; (1 + T Gamma) is the wetted one's mass ratio (Sader 1998, Eq. 9)
    k4 = Omega**4 * ((1 + p.added_mass_ratio * gamma) if wet and p.loaded else 1.0)
    first = LOADS.index(load)  # the load's jump function is g's derivative of this order
    # a moment conjugate to du/dt, t running from the tip to the clamp, bends u'' the other way
    sign = 1.0 if load == "force" else -1.0
    rhs = np.zeros(w.shape + (8, 1), dtype=complex)
    if force_at == 0.0:
        rhs[:, 5 - first, 0] = sign / (EI * Omega ** (3 - first))  # the tip's u''' (force) or u'' (moment) row
    elif wet:  # the surface's continuity rows k = 0..3, at t = immersion of the wetted segment
        rhs[:, 0:4, 0] = -sign * _jump(k4, p.immersion - force_at, EI, first, 4) / Omega[:, None] ** np.arange(4)
    else:  # the clamp's rows k = 0, 1, at the dry segment's far end
        rhs[:, 6:8, 0] = -sign * _jump(k4, p.length - force_at, EI, first, 2) / Omega[:, None] ** np.arange(2)
    x = np.linalg.solve(model._module.matrix(w, *args), rhs)[..., 0]
    order = READS.index(read)
    u = np.sum(_row(model, w, np.full(w.shape, float(point)), args, order) * x, axis=-1)
    same = (point <= p.immersion) == wet or force_at == 0.0
    if force_at > 0.0 and same and point > force_at:
        u = u + sign * _jump(k4, point - force_at, EI, first + order, 1)[:, 0]
    return u


def _jump(k4: NDArray[np.complex128], t: float, EI: float, first: int, count: int) -> NDArray[np.complex128]:
    """Derivatives ``first`` .. ``first + count - 1`` of g at distance t past a unit point
    force, per frequency: g = (sinh K t - sin K t)/(2 K^3), then (cosh - cos)/(2 K^2),
    (sinh + sin)/(2 K), (cosh + cos)/2 and K (sinh - sin)/2 = K^4 g, over EI; K any fourth
    root of k4."""
    K = np.asarray(k4, dtype=complex) ** 0.25
    z = K * t
    values = [(np.sinh(z) - np.sin(z)) / (2 * K**3), (np.cosh(z) - np.cos(z)) / (2 * K**2),
              (np.sinh(z) + np.sin(z)) / (2 * K), (np.cosh(z) + np.cos(z)) / 2, K * (np.sinh(z) - np.sin(z)) / 2]
    return np.stack(values[first:first + count], axis=-1) / EI


def _row(model: StripModel, omega: ArrayLike, s: NDArray[np.float64], args: tuple,
         order: int = 0) -> NDArray[np.complex128]:
    """The generated rows that give u (``order`` 0) or du/dt (1) at distances ``s`` from the
    tip from the 8 coefficients: the wetted segment's up to the surface, the dry one's beyond."""
    module, immersion = model._module, model.parameters.immersion
    wet_row, dry_row = (module.wet_row, module.dry_row) if order == 0 else (module.wet_slope_row,
                                                                             module.dry_slope_row)
    wet = s <= immersion
    return np.where(wet[..., None], wet_row(omega, np.where(wet, s, 0.0), *args),
                    dry_row(omega, np.where(wet, 0.0, s - immersion), *args))


def shape(parameters: StripParameters, found: StripMode,
          points: int = 201) -> tuple[NDArray[np.float64], NDArray[np.complex128]]:
    """The strip model's mode shape, from the null vector of its matrix frozen at the mode's Gamma.

    Parameters
    ----------
    parameters : StripParameters
    found : StripMode
        A mode of ``beamgen.solve(model="strip")`` (or ``strip.mode``).
    points : int
        Points along the beam.

    Returns
    -------
    s, u : ndarray
        Distance from the free tip (m) and the complex deflection there, 1 at the tip.
    """
    model = StripModel(parameters)
    x = null_vector(model.matrix(found.omega, found.gamma))
    s = np.linspace(0.0, parameters.length, points)
    u = _row(model, found.omega, s, model._arguments(found.gamma)) @ x
    return s, u / u[0]
