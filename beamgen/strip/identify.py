"""The inverse problem: fluid density and viscosity from measured resonances (strip model).

Each resonance is (mode k, frequency f in Hz, quality factor Q) with standard deviations;
the beam's geometry, material and immersion are known. The unknowns are p = (log rho,
log eta), so both stay positive. They minimise the weighted misfit
sum_k ((f_k(p) - f_k)/sigma_f)^2 + ((Q_k(p) - Q_k)/sigma_Q)^2, with f_k and Q_k from the strip
model's modes (beamgen.strip): a coarse grid over water-to-glycerol fluids for the start (by
the 2-D function whatever the model's), then scipy.optimize.least_squares. The covariance
is (J^T W J)^-1 at the optimum (linear propagation of the input deviations); the intervals
are p +- 1.96 sigma mapped back through exp, so they are about 95% ones where the model is
close to linear over them.

The fit judges itself: with Gaussian deviations, chi^2 at the optimum follows the chi^2
distribution of 2N - 2 degrees of freedom (N resonances, two properties). A chi^2 beyond that
distribution's 1 - FIT_PROBABILITY quantile is no noise: the model cannot fit these data, the
intervals mean nothing, and the data's mode numbers re-assigned in order of frequency are
tried instead (:func:`relabellings`).
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, replace
from itertools import combinations

import numpy as np

from ..parameters import ParameterError
from .hydrodynamic import fit_range, reynolds
from .model import StripModel, StripParameters, settle, starting_points

# Default standard deviations when a resonance gives none: relative, of f and of Q.
DEFAULT_SIGMA_F = 1e-4
DEFAULT_SIGMA_Q = 1e-2
# The misfit is judged against the chi^2 distribution's upper 1e-3 tail: a fit whose chi^2 is
# that improbable is no fit. With one resonance (no degree of freedom left, where an exact fit is
# expected) the quantile of one degree of freedom is used, chi^2 <= 10.8.
FIT_PROBABILITY = 1e-3
# Start grid: densities 500..2000 kg/m^3, viscosities 1e-4..10 Pa s.
START_RHO = np.geomspace(500.0, 2000.0, 4)
START_ETA = np.geomspace(1e-4, 10.0, 11)


@dataclass(frozen=True)
class Resonance:
    """One measured resonance, the data of :func:`identify`.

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
    outside_fit: tuple[int, ...] = ()  # modes whose Re at the estimate lies outside hydrodynamic.fit_range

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


class _Forward:
    """f_k and Q_k for trial (log rho, log eta), each mode continued from the last solution."""

    def __init__(self, beam: StripParameters, orders: list[int], hydro: str = "2d") -> None:
        self.beam, self.orders, self.hydro = beam, orders, hydro
        self.last: dict[int, complex] = {}

    def __call__(self, p: np.ndarray) -> np.ndarray:
        trial = replace(self.beam, rho_fluid=float(math.exp(p[0])), viscosity=float(math.exp(p[1])))
        model = StripModel(trial, self.hydro)
        known = [k for k in self.orders if k in self.last]
        roots, _, settled = settle(model, [self.last[k] for k in known])
        self.last = {k: complex(root) for k, root, ok in zip(known, roots, settled) if ok}
        again = [k for k in self.orders if k not in self.last]
        for k, start in zip(again, starting_points(model, again) if again else []):
            if start is None:
                raise ArithmeticError(f"continuation of mode {k} from vacuum stalled")
            self.last[k] = start[0]
        return np.array([value for k in self.orders
                         for value in (self.last[k].real / (2 * math.pi), self.last[k].real / (2 * self.last[k].imag))])


def identify(beam: StripParameters, resonances: list[Resonance], hydro: str = "2d") -> Identification:
    """The fluid's density and viscosity from measured resonances of a partly immersed beam.

    Weighted least squares in (log rho_fluid, log viscosity) of the strip model's f and Q
    (Sader 1998, Eq. 9 on the wetted segment) against the data, started from the best of a
    grid of fluids.

    Parameters
    ----------
    beam : StripParameters
        The beam and its immersion; its rho_fluid and viscosity are ignored.
    resonances : list of Resonance
        Mode order, f (Hz), Q and their standard deviations; two or more numbers in all.
    hydro : {"2d", "3d", "thick"}
        The hydrodynamic function of the forward model (beamgen.strip.hydrodynamic.HYDRO).

    Returns
    -------
    Identification
        ``rho_fluid`` and ``viscosity`` (each an ``Estimate``: value and 95% interval
        exp(p +- 1.96 sigma_p) from (J^T W J)^-1), ``chi2`` (the weighted misfit) and
        ``outside_fit`` (modes whose Reynolds number leaves hydrodynamic.fit_range at the estimate).

    Raises
    ------
    ParameterError
        Where the data cannot fix both properties (a dry beam, parallel sensitivities, an
        interval wider than a factor e^5).
    """
    from scipy.optimize import least_squares  # here: importing it costs a second, and only this needs it

    if not resonances:
        raise ParameterError("identify needs at least one --resonance MODE:FREQUENCY_HZ:Q, or a thermal "
                             "spectrum, --spectrum FILE.csv")
    repeated = sorted(k for k, count in Counter(r.k for r in resonances).items() if count > 1)
    if repeated:
        raise ParameterError(f"mode {repeated[0]} is given twice: one --resonance a mode (for repeated "
                             f"measurements, their mean and its standard deviation)")
    if beam.immersion == 0:
        raise ParameterError("immersion is 0: a dry beam's resonances carry no information on the fluid")
    orders = sorted({r.k for r in resonances})
    data = np.array([v for r in resonances for v in (r.frequency_hz, r.quality_factor)])
    sigma = np.array([v for r in resonances for v in (r.sigma_f, r.sigma_q)])
    index = {k: i for i, k in enumerate(orders)}
    rows = np.array([2 * index[r.k] + j for r in resonances for j in (0, 1)])
    forward = _Forward(beam, orders, hydro)

    trials: list[np.ndarray] = []

    def residual(p: np.ndarray) -> np.ndarray:
        trials.append(p)
        return (forward(p)[rows] - data) / sigma

    # the start: the best fluid of the grid by the 2-D function, which is cheap to continue from
    # vacuum over the whole grid and within a few percent of the tabulated ones
    start = forward if hydro == "2d" else _Forward(beam, orders)

    def misfit(p: np.ndarray) -> float:
        try:
            return float(np.sum(((start(p)[rows] - data) / sigma) ** 2))
        except ArithmeticError:  # the continuation from vacuum stalled at an extreme fluid
            start.last.clear()
            return math.inf

    # trial fluids far out (f above the beam's in vacuo) overflow Gamma's Bessel ratios; the
    # continuation then stalls, which the start's misfit and the fit below both answer
    with np.errstate(all="ignore"):
        best = min((np.log([rho, eta]) for rho in START_RHO for eta in START_ETA), key=misfit)
        forward.last.clear()
        try:
            fit = least_squares(residual, best, x_scale=1.0, diff_step=1e-6, xtol=1e-12, ftol=1e-12, gtol=1e-12)
        except ArithmeticError:  # the fit ran off to fluids no mode continues to: no fluid fits
            rho, eta = (float(math.exp(v)) for v in trials[-1])
            return Identification(Estimate(rho, math.nan, math.nan), Estimate(eta, math.nan, math.nan), math.inf,
                                  len(resonances))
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

    rho, eta = estimate(0), estimate(1)
    low, high = fit_range(hydro)
    outside = tuple(k for k in orders
                    if not low <= reynolds(forward.last[k].real, rho.value, eta.value, beam.width) <= high)
    return Identification(rho, eta, float(2 * fit.cost), len(resonances), outside)


def relabellings(beam: StripParameters, resonances: list[Resonance],
                 hydro: str = "2d") -> list[tuple[list[Resonance], Identification]]:
    """The other mode numbers that fit: the resonances sorted by frequency, given each rising
    set of orders from 1 to one above their largest (the strip model's modes rise with k), each
    identified; those that fit, best (least chi^2) first."""
    ordered = sorted(resonances, key=lambda r: r.frequency_hz)
    given = tuple(r.k for r in ordered)
    fitted = []
    for orders in combinations(range(1, max(given) + 2), len(ordered)):
        if orders == given:
            continue
        relabelled = [replace(r, k=k) for r, k in zip(ordered, orders)]
        try:
            result = identify(beam, relabelled, hydro)
        except (ParameterError, ArithmeticError):
            continue
        if result.fits:
            fitted.append((relabelled, result))
    return sorted(fitted, key=lambda pair: pair[1].chi2)
