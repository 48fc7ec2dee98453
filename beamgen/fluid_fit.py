"""Fluid density and viscosity from measured resonances: the data, the weighted least-squares
fit and its intervals, shared by the models that identify a fluid (beamgen.strip.identify, the
open-fluid strip; beamgen.tank.identify, the coupled tank model).

Each resonance is (mode k, frequency f in Hz, quality factor Q) with standard deviations; the
beam's geometry, material and immersion are known. The unknowns are p = (log rho, log eta), so
both stay positive. They minimise the weighted misfit
sum_k ((f_k(p) - f_k)/sigma_f)^2 + ((Q_k(p) - Q_k)/sigma_Q)^2, f_k and Q_k the model's, by
scipy.optimize.least_squares from the model's start. The covariance is (J^T W J)^-1 at the
optimum (linear propagation of the input deviations); the intervals are p +- 1.96 sigma mapped
back through exp, so they are about 95% ones where the model is close to linear over them.

The fit judges itself: with Gaussian deviations, chi^2 at the optimum follows the chi^2
distribution of 2N - 2 degrees of freedom (N resonances, two properties). A chi^2 beyond that
distribution's 1 - FIT_PROBABILITY quantile is no noise: the model cannot fit these data, and
the intervals mean nothing.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from .parameters import ParameterError

# Default standard deviations when a resonance gives none: relative, of f and of Q.
DEFAULT_SIGMA_F = 1e-4
DEFAULT_SIGMA_Q = 1e-2
# The misfit is judged against the chi^2 distribution's upper 1e-3 tail: a fit whose chi^2 is
# that improbable is no fit. With one resonance (no degree of freedom left, where an exact fit is
# expected) the quantile of one degree of freedom is used, chi^2 <= 10.8.
FIT_PROBABILITY = 1e-3


@dataclass(frozen=True)
class Resonance:
    """One measured resonance, the data of the identify functions (beamgen.strip.identify,
    beamgen.tank.identify).

    Parameters
    ----------
    k : int
        The mode, 1-based (1 is the fundamental flexural mode).
    frequency_hz : float
        Its measured frequency, Re(omega)/(2 pi) of the complex root.
    quality_factor : float
        Its measured Q = Re(omega)/(2 Im(omega)).
    sigma_f, sigma_q : float
        Their standard deviations (absolute, Hz and dimensionless).
    """

    k: int
    frequency_hz: float
    quality_factor: float
    sigma_f: float
    sigma_q: float

    @classmethod
    def parse(cls, text: str) -> Resonance:
        """MODE:FREQUENCY_HZ:Q or MODE:FREQUENCY_HZ:Q:SIGMA_F:SIGMA_Q."""
        parts = text.split(":")
        if len(parts) not in (3, 5):
            raise ParameterError(f"--resonance expects MODE:FREQUENCY_HZ:Q[:SIGMA_F:SIGMA_Q], got {text!r}")
        try:
            k = int(parts[0])
            values = [float(v) for v in parts[1:]]
        except ValueError:
            raise ParameterError(f"--resonance {text!r}: MODE must be an integer and the rest numbers") from None
        if k < 1 or not all(math.isfinite(v) and v > 0 for v in values):
            raise ParameterError(f"--resonance {text!r}: MODE must be >= 1 and f, Q, sigmas finite and > 0")
        f, q = values[:2]
        sigma_f, sigma_q = values[2:] if len(values) == 4 else (DEFAULT_SIGMA_F * f, DEFAULT_SIGMA_Q * q)
        if q <= 0.5:
            raise ParameterError(f"--resonance {text!r}: Q must be > 1/2 for a resonance")
        return cls(k, f, q, sigma_f, sigma_q)

    def text(self) -> str:
        """As :meth:`parse` reads it (the sigmas only where they are not the defaults)."""
        defaults = math.isclose(self.sigma_f, DEFAULT_SIGMA_F * self.frequency_hz) and math.isclose(
            self.sigma_q, DEFAULT_SIGMA_Q * self.quality_factor)
        sigmas = "" if defaults else f":{self.sigma_f:.6g}:{self.sigma_q:.6g}"
        return f"{self.k}:{self.frequency_hz:.10g}:{self.quality_factor:.10g}{sigmas}"


@dataclass(frozen=True)
class Estimate:
    """A fitted property: value and the interval [low, high]."""

    value: float
    low: float
    high: float

    def to_dict(self) -> dict[str, float]:
        return {"value": self.value, "low": self.low, "high": self.high}


@dataclass(frozen=True)
class Identification:
    """What identify returns: the two estimates and how well they fit."""

    rho_fluid: Estimate
    viscosity: Estimate
    chi2: float  # weighted misfit at the optimum
    resonances: int
    outside_fit: tuple[int, ...] = ()  # strip: modes whose Re at the estimate leaves hydrodynamic.fit_range
    # tank: what proves the modes at the estimate (beamgen.tank.identify); empty for the strip
    certificate: dict = field(default_factory=dict)

    @property
    def degrees_of_freedom(self) -> int:
        """2 data a resonance less the two fitted properties."""
        return 2 * self.resonances - 2

    @property
    def probability(self) -> float:
        """P(chi^2 >= this fit's) for Gaussian data that the model fits (of at least one
        degree of freedom, as FIT_PROBABILITY says)."""
        from scipy.stats import chi2

        return float(chi2.sf(self.chi2, max(self.degrees_of_freedom, 1)))

    @property
    def fits(self) -> bool:
        """Whether the misfit is what the data's deviations explain (probability >= FIT_PROBABILITY)."""
        return self.probability >= FIT_PROBABILITY


def check_resonances(resonances: list[Resonance], immersion: float, other: str = "") -> None:
    """ParameterError unless there is a resonance, no mode twice, and the beam is wetted;
    ``other``: what the model takes in their place, for the message."""
    if not resonances:
        raise ParameterError(f"identify needs at least one --resonance MODE:FREQUENCY_HZ:Q{other}")
    repeated = sorted(k for k, count in Counter(r.k for r in resonances).items() if count > 1)
    if repeated:
        raise ParameterError(f"mode {repeated[0]} is given twice: one --resonance a mode (for repeated "
                             f"measurements, their mean and its standard deviation)")
    if immersion == 0:
        raise ParameterError("immersion is 0: a dry beam's resonances carry no information on the fluid")


@dataclass(frozen=True)
class Data:
    """The resonances as the fit's vectors: the modes (sorted), the data (f, Q per resonance)
    with their deviations, and the rows of a forward model's (f, Q per mode) that they match."""

    orders: list[int]
    values: NDArray[np.float64]
    sigma: NDArray[np.float64]
    rows: NDArray[np.intp] = field(repr=False)

    @classmethod
    def of(cls, resonances: list[Resonance]) -> Data:
        orders = sorted({r.k for r in resonances})
        index = {k: i for i, k in enumerate(orders)}
        return cls(orders, np.array([v for r in resonances for v in (r.frequency_hz, r.quality_factor)]),
                   np.array([v for r in resonances for v in (r.sigma_f, r.sigma_q)]),
                   np.array([2 * index[r.k] + j for r in resonances for j in (0, 1)]))

    def residual(self, modelled: NDArray[np.float64]) -> NDArray[np.float64]:
        """(model - data)/sigma from the forward model's (f, Q) per mode of :attr:`orders`."""
        return (modelled[self.rows] - self.values) / self.sigma


def fitted(residual: Callable[[NDArray[np.float64]], NDArray[np.float64]], start: NDArray[np.float64],
           resonances: int, diff_step: float = 1e-6) -> tuple[Identification, NDArray[np.float64]]:
    """The weighted least-squares fit of the module docstring from ``start`` (log rho, log eta):
    the identification (without the model's own entries) and the optimum p. The Jacobian is
    the forward difference at ``diff_step`` of each |p| (scipy's), as noisy as the forward
    model over that step. ArithmeticError where the forward model failed during the fit;
    ParameterError where the data cannot fix both properties (parallel sensitivities, an
    interval wider than a factor e^5)."""
    from scipy.optimize import least_squares  # here: importing it costs a second, and only this needs it

    fit = least_squares(residual, start, x_scale=1.0, diff_step=diff_step, xtol=1e-12, ftol=1e-12, gtol=1e-12)
    J = fit.jac
    singular = np.linalg.svd(J, compute_uv=False)
    if singular[-1] <= 1e-8 * singular[0]:
        raise ParameterError("these resonances cannot determine both rho_fluid and viscosity "
                             "(their sensitivities are parallel); add a resonance of another mode")
    covariance = np.linalg.inv(J.T @ J)
    spread = 1.96 * np.sqrt(np.diag(covariance))
    if np.any(spread > 5.0):
        raise ParameterError("these resonances leave rho_fluid or viscosity undetermined (the 95% interval "
                             "spans more than a factor e^5); measure more precisely or add a mode")

    def estimate(i: int) -> Estimate:
        return Estimate(float(math.exp(fit.x[i])), float(math.exp(fit.x[i] - spread[i])),
                        float(math.exp(fit.x[i] + spread[i])))

    return Identification(estimate(0), estimate(1), float(2 * fit.cost), resonances), fit.x


def unfitted(p: NDArray[np.float64], resonances: int) -> Identification:
    """The identification where the fit ran off to fluids the model's modes do not continue to:
    the last trial, no interval, chi^2 infinite (no fluid fits)."""
    rho, eta = (float(math.exp(v)) for v in p)
    return Identification(Estimate(rho, math.nan, math.nan), Estimate(eta, math.nan, math.nan), math.inf, resonances)
