"""The strip model's modes: a cantilever partly immersed in an open body of fluid.

The wetted segment carries Sader's hydrodynamic load (beamgen.hydrodynamic), the dry one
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

from dataclasses import dataclass, replace
from typing import ClassVar

import mpmath
import numpy as np
from numpy.typing import ArrayLike, NDArray

from .cantilever import angular_frequency
from .generated_modules import load
from .hydrodynamic import REYNOLDS_RANGE, hydrodynamic_function, reynolds
from .modes import null_vector
from .parameters import BeamInFluid, ParameterError
from .roots import Box, winding_number
from .solver import Mode
from .sweep import step_counts, step_status
from .tank_model import _trace_solve


@dataclass(frozen=True)
class StripParameters(BeamInFluid):
    """Parameters of the strip model (SI): the shared ones, no tank. rho_fluid = 0 is allowed
    (no fluid); immersion runs from 0 to the whole length."""

    POSITIVE: ClassVar[tuple[str, ...]] = ("E", "rho_beam", "width", "thickness", "length", "viscosity")
    MODEL: ClassVar[str] = " for the strip model (open fluid, no tank)"

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.rho_fluid < 0:
            raise ParameterError(f"rho_fluid must be >= 0 kg/m^3, got {self.rho_fluid}")
        if not 0 <= self.immersion <= self.length:
            raise ParameterError(f"immersion must be in [0, length] = [0, {self.length}] m, got {self.immersion}")

    @property
    def loaded(self) -> bool:
        return self.rho_fluid > 0 and self.immersion > 0

    def vacuum_frequency(self, k: int) -> float:
        return angular_frequency(k, self.E, self.width, self.thickness, self.rho_beam, self.length)


@dataclass(frozen=True)
class StripMode(Mode):
    """A mode of the strip model: a Mode (n None, kind beam) with its order, the frozen Gamma,
    Re and the winding number of the frozen problem around it."""

    order: int = 0  # k of the in-vacuo mode it continues
    gamma: complex = 0j  # Gamma(Re omega), beamgen's convention
    reynolds: float = 0.0
    counted: int = 0

    @property
    def in_fit_range(self) -> bool:
        return not self.gamma or REYNOLDS_RANGE[0] <= self.reynolds <= REYNOLDS_RANGE[1]

    def to_dict(self) -> dict:
        return {**super().to_dict(), "order": self.order, "reynolds": self.reynolds, "gamma_re": self.gamma.real,
                "gamma_im": self.gamma.imag, "reynolds_in_fit_range": self.in_fit_range}


class StripModel:
    """The generated strip matrix bound to one set of parameters."""

    def __init__(self, parameters: StripParameters) -> None:
        self.parameters = parameters
        self._module = load("strip")

    def _arguments(self, hydro: ArrayLike) -> tuple:
        p = self.parameters
        hydro = np.asarray(hydro, dtype=complex)
        # [()] turns a 0-d array into a scalar (the mpmath twin takes scalars only)
        return (p.E, p.rho_beam, p.width, p.thickness, p.length, p.rho_fluid, p.immersion, hydro.real[()], hydro.imag[()])

    def gamma(self, omega_real: ArrayLike) -> NDArray[np.complex128]:
        """Gamma at real angular frequencies; 0 when nothing is wetted or there is no fluid."""
        p = self.parameters
        w = np.abs(np.asarray(omega_real, dtype=float))
        if not p.loaded:
            return np.zeros(w.shape, dtype=complex)
        return hydrodynamic_function(w, p.rho_fluid, p.viscosity, p.width)

    def matrix(self, omega: ArrayLike, hydro: complex) -> NDArray[np.complex128]:
        return self._module.matrix(omega, *self._arguments(hydro))

    def log_derivative(self, omega: ArrayLike, hydro: complex) -> NDArray[np.complex128]:
        """D'/D at frozen Gamma (Jacobi's formula)."""
        args = self._arguments(hydro)
        return (_trace_solve(self._module.matrix(omega, *args), self._module.matrix_domega(omega, *args))
                + self._module.log_scale_domega(omega, *args))

    def log_f(self, omega: ArrayLike, hydro: complex) -> NDArray[np.complex128]:
        """log D, D the frozen determinant in the paper's bases (entire in omega)."""
        sign, logabs = np.linalg.slogdet(self.matrix(omega, hydro))
        return np.log(sign) + logabs + self._module.log_scale(omega, *self._arguments(hydro))


class _Frozen:
    """The frozen problem seen through log D and D'/D, for the winding number."""

    def __init__(self, model: StripModel, hydro: complex) -> None:
        self.model, self.hydro = model, hydro

    def log_f(self, z):
        return self.model.log_f(z, self.hydro)

    def dlog_f(self, z):
        return self.model.log_derivative(z, self.hydro)


def _newton(model: StripModel, omega: ArrayLike, hydro: ArrayLike, iterations: int = 60) -> NDArray[np.complex128]:
    """Newton on D(.; hydro) for every entry of omega at once (hydro broadcast against it)."""
    z = np.array(omega, dtype=complex, ndmin=1)
    h = np.broadcast_to(np.asarray(hydro, dtype=complex), z.shape)
    done = np.zeros(z.shape, dtype=bool)
    for _ in range(iterations):
        active = np.flatnonzero(~done)
        d = model.log_derivative(z[active], h[active])
        finite = np.isfinite(d)  # D'/D infinite: z is a zero to working precision
        step = np.where(finite, 1 / np.where(finite, d, 1), 0)
        z[active] -= step
        done[active] = ~finite | (np.abs(step) <= 1e-14 * np.abs(z[active]))
        if done.all():
            return z
    raise ArithmeticError("Newton did not converge on the frozen problem")


def fixed_points(model: StripModel, omega: ArrayLike, scale: float = 1.0,
                 iterations: int = 60) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """omega with D(omega; scale Gamma(Re omega)) = 0 from each start, all at once; and Gamma."""
    omega = np.array(omega, dtype=complex, ndmin=1)
    for _ in range(iterations):
        hydro = scale * model.gamma(omega.real)
        new = _newton(model, omega, hydro)
        if np.all(np.abs(new - omega) <= 1e-13 * np.abs(new)):
            return new, hydro
        omega = new
    raise ArithmeticError("the Gamma update did not settle")


def fixed_point(model: StripModel, omega: complex, scale: float = 1.0) -> tuple[complex, complex]:
    """:func:`fixed_points` for one start."""
    root, hydro = fixed_points(model, [omega], scale)
    return complex(root[0]), complex(hydro[0])


@dataclass(frozen=True)
class StripTrack:
    """Modes of the strip model continued along one parameter."""

    values: NDArray[np.float64]
    omega: NDArray[np.complex128]  # (len(values), modes); NaN where the status is not "ok"
    converged: NDArray[np.bool_]
    counted: NDArray[np.int64]  # zeros of the frozen problem in the step's disk (1 certifies)

    @property
    def status(self) -> NDArray[np.str_]:
        return step_status(self.converged, self.counted)


def track(parameters: StripParameters, name: str, values: ArrayLike, orders: list[int],
          starts: ArrayLike | None = None) -> StripTrack:
    """Modes ``orders`` (columns) continued along ``name`` = each of ``values`` (rows), all
    advanced together from a linear predictor in the parameter (in its logarithm where the
    values are positive); ``starts``: the modes at values[0], if known. Where the batched
    step fails, each mode is tried alone. Each step is certified like the tank model's
    (beamgen.sweep): the disk around the new root, as in ``step_counts``, holds exactly
    one zero of the problem frozen at the root's Gamma. A mode that fails either way is NaN
    on that row and goes on from its last root."""
    values = np.asarray(values, dtype=float)
    x = np.log(values) if np.all(values > 0) else values
    out = np.empty((values.size, len(orders)), dtype=complex)
    converged = np.ones(out.shape, dtype=bool)
    counted = np.zeros(out.shape, dtype=np.int64)
    first = StripModel(replace(parameters, **{name: float(values[0])}))
    out[0] = starts if starts is not None else [from_vacuum(first, k)[0] for k in orders]
    counted[0] = _disk_counts(first, out[0], out[0])  # the smallest disk: a simple zero
    known, known_x = out[0].copy(), np.full(len(orders), x[0])  # each mode's last root, and the one before
    before, before_x = known.copy(), known_x.copy()
    for i in range(1, values.size):
        with np.errstate(invalid="ignore", divide="ignore"):
            slope = (known - before) / (known_x - before_x)
        guess = np.where(known_x != before_x, known + slope * (x[i] - known_x), known)
        model = StripModel(replace(parameters, **{name: float(values[i])}))
        try:
            root = fixed_points(model, guess)[0]
        except ArithmeticError:
            root = np.array([_fixed_point_or_nan(model, g) for g in guess])
        converged[i] = np.isfinite(root)
        mine = np.flatnonzero(converged[i])
        if mine.size:
            counted[i, mine] = _disk_counts(model, guess[mine], root[mine])
        good = converged[i] & (counted[i] == 1)
        out[i] = np.where(good, root, np.nan)
        before[good], before_x[good] = known[good], known_x[good]
        known[good], known_x[good] = root[good], x[i]
    return StripTrack(values, out, converged, counted)


def _disk_counts(model: StripModel, guess: NDArray[np.complex128], root: NDArray[np.complex128]) -> NDArray[np.int64]:
    """Zeros of the problem frozen at each root's Gamma in the step's disk (sweep.step_counts)."""
    hydro = model.gamma(root.real)
    return step_counts(lambda z, rows: model.log_f(z, hydro[rows, None]),
                       lambda z, rows: model.log_derivative(z, hydro[rows, None]), guess, root)


def _fixed_point_or_nan(model: StripModel, omega: complex) -> complex:
    try:
        return fixed_point(model, omega)[0]
    except ArithmeticError:
        return complex(np.nan, np.nan)


def sweep_viscosity(parameters: StripParameters, viscosities: ArrayLike, orders: list[int],
                    coarse_decades: float = 0.15, starts: ArrayLike | None = None) -> NDArray[np.complex128]:
    """omega of modes ``orders`` (columns) at each viscosity (rows, monotonic).

    Viscosities about ``coarse_decades`` apart are reached by :func:`track`; the points
    between are then solved all at once from the interpolation of that track. A point whose
    fixed point lands more than 2% from its interpolated start is refused (it may have jumped
    to another mode): pass a smaller ``coarse_decades``."""
    etas = np.asarray(viscosities, dtype=float)
    decades = np.abs(np.log10(etas[-1] / etas[0])) / max(etas.size - 1, 1)
    stride = max(1, int(coarse_decades / decades)) if decades > 0 else etas.size
    coarse = np.unique(np.r_[np.arange(0, etas.size, stride), etas.size - 1])
    coarse_track = track(parameters, "viscosity", etas[coarse], orders, starts).omega
    x, xs = np.log(etas[coarse]), np.log(etas)
    guess = np.stack([np.interp(xs, x, coarse_track[:, j].real) + 1j * np.interp(xs, x, coarse_track[:, j].imag)
                      for j in range(len(orders))], axis=1)
    batch = _Batch(parameters, np.repeat(etas, len(orders)))
    out = fixed_points(batch, guess.ravel())[0].reshape(guess.shape)
    if np.any(np.abs(out - guess) > 0.02 * np.abs(guess)):
        raise ArithmeticError("a sweep point moved more than 2% from its interpolated start; "
                              "use a smaller coarse_decades")
    return out


class _Batch(StripModel):
    """The strip model at one viscosity per evaluation point (a flat batch of points)."""

    def __init__(self, parameters: StripParameters, viscosities: NDArray[np.float64]) -> None:
        super().__init__(parameters)
        self.viscosities = viscosities

    def gamma(self, omega_real: ArrayLike) -> NDArray[np.complex128]:
        p = self.parameters
        return hydrodynamic_function(np.abs(omega_real), p.rho_fluid, self.viscosities, p.width)


def verified_residual(model: StripModel, omega: complex, hydro: complex, digits: int = 30) -> float:
    """|D/(omega D')| of the frozen problem at ``digits`` digits."""
    twin = load("strip_mp")
    args = model._arguments(hydro)
    with mpmath.workdps(digits):
        z = mpmath.mpc(omega)
        product = mpmath.inverse(twin.matrix(z, *args)) * twin.matrix_domega(z, *args)
        dlog = sum(product[i, i] for i in range(8)) + twin.log_scale_domega(z, *args)
        return float(1 / abs(z * dlog))


def from_vacuum(model: StripModel, k: int, steps: int = 8) -> tuple[complex, complex]:
    """omega and Gamma of mode k, continued from the in-vacuo mode k as the fluid load grows
    from 0 to 1 in ``steps`` steps (no checks: see :func:`mode`)."""
    parameters = model.parameters
    omega, hydro = complex(parameters.vacuum_frequency(k)), 0j
    if not parameters.loaded:
        return complex(_newton(model, omega, 0j)[0]), hydro
    for scale in np.linspace(0.0, 1.0, steps + 1)[1:]:
        omega, hydro = fixed_point(model, omega, float(scale))
    return omega, hydro


def mode(parameters: StripParameters, k: int, steps: int = 8, model: StripModel | None = None) -> StripMode:
    """Mode k by :func:`from_vacuum`, with its 30-digit residual and its frozen problem's count."""
    model = model or StripModel(parameters)
    omega, hydro = from_vacuum(model, k, steps)
    side = 0.02 * abs(omega)
    box = Box(omega.real - side, omega.real + side * 1.1, omega.imag - side * 0.9, omega.imag + side)
    counted = winding_number(_Frozen(model, hydro), box.vertices()).count
    re = float(reynolds(abs(omega.real), parameters.rho_fluid, parameters.viscosity, parameters.width))
    return StripMode(omega, None, verified_residual(model, omega, hydro), "beam", k, hydro,
                     re if parameters.loaded else 0.0, counted)


def solve_strip(parameters: StripParameters, modes: int) -> list[StripMode]:
    """The first ``modes`` modes, by continuation from modes 1..``modes`` in vacuo."""
    model = StripModel(parameters)
    return [mode(parameters, k, model=model) for k in range(1, modes + 1)]


def frequency_response(parameters: StripParameters, omegas: ArrayLike) -> NDArray[np.complex128]:
    """Tip deflection per unit tip force at real omegas, all at once, Gamma evaluated at each
    omega: the free-tip shear row carries the force, EI u'''(0) = F (the other rows are
    unchanged); the tip is t = 0 of the wetted segment (of zero length when dry)."""
    p = parameters
    model = StripModel(p)
    module = load("strip")
    w = np.atleast_1d(np.asarray(omegas, dtype=float))
    args = model._arguments(model.gamma(w))
    EI = p.E * p.width * p.thickness**3 / 12
    Omega = (p.rho_beam * p.width * p.thickness / EI) ** 0.25 * np.sqrt(w)
    rhs = np.zeros(w.shape + (8, 1), dtype=complex)
    rhs[:, 5, 0] = 1 / (EI * Omega**3)
    x = np.linalg.solve(module.matrix(w, *args), rhs)[..., 0]
    return np.sum(module.wet_row(w, 0.0, *args) * x, axis=-1)


def shape(parameters: StripParameters, found: StripMode, points: int = 201) -> tuple[NDArray[np.float64], NDArray[np.complex128]]:
    """The mode shape: distance from the tip (m) and u there, from the frozen matrix's null
    vector, scaled so that the tip deflection is 1."""
    model = StripModel(parameters)
    args = model._arguments(found.gamma)
    x = null_vector(model.matrix(found.omega, found.gamma))
    s = np.linspace(0.0, parameters.length, points)
    module = load("strip")
    wet = s <= parameters.immersion
    u = np.empty(points, dtype=complex)
    u[wet] = module.wet_row(found.omega, s[wet], *args) @ x
    u[~wet] = module.dry_row(found.omega, s[~wet] - parameters.immersion, *args) @ x
    return s, u / u[0]
