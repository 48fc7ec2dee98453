"""Fluid density and viscosity from a measured thermal spectrum (`beamgen identify --spectrum`).

The data are an averaged periodogram P_i at frequencies f_i (one-sided, per Hz). Averaged over
K spectra, each P_i is its expectation S_i times a chi-squared variable with 2K degrees of
freedom over 2K: a Gamma variable of shape K and mean S_i. The model is

    S(f) = A S_th(f; rho, eta) + B,

S_th the strip model's thermal spectrum of the tip (beamgen.strip.response.thermal_psd), A the
scale between the data's units and m^2/Hz (a detector's sensitivity squared; 1 for a spectrum
in m^2/Hz at the stated temperature) and B the white noise floor. The unknowns are
theta = (log rho, log eta, log A, B/median(P)). They maximise the likelihood,
-log L = K sum(P_i/S_i + log S_i) + const, by least squares on the deviance residuals
(_deviance), whose minimum is the likelihood's maximum whatever K is. The expected information
is K J^T J with J_i = d log S_i/d theta. K is given, or estimated at the optimum from the
scatter, 1/K = sum((P_i/S_i - 1)^2)/(n - 4). The intervals are theta +- 1.96 sigma from
(K J^T J)^-1, mapped back through exp. The floor is fitted as it is (not its log). Noise only
adds power, so B >= 0: a maximum below 0 is fitted again with B held at 0, and where B's
interval reaches 0 the data do not show it; it is then reported as an upper limit,
B + 1.645 sigma (one-sided 95%). No SHO model stands between the data and the fluid.
"""

from __future__ import annotations

import csv
import functools
import io
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..fluid_fit import Estimate
from ..parameters import ParameterError, StripParameters
from .response import thermal_psd
from .tables import TableRangeError

FREQUENCY_NAMES = ("frequency_hz", "frequency", "freq", "f", "frequency (hz)", "freq_hz")
PSD_NAMES = ("psd", "thermal_psd_m2_per_hz", "thermal_psd_rad2_per_hz", "psd_m2_per_hz", "psd_rad2_per_hz",
             "psd_v2_per_hz", "power", "s")
STEP = 1e-6  # the finite-difference step in log rho and log eta
# Start grid, gases to glycerol: densities 1..2000 kg/m^3, viscosities 1e-5..10 Pa s.
START_RHO = np.geomspace(1.0, 2000.0, 4)
START_ETA = np.geomspace(1e-5, 10.0, 7)


@dataclass(frozen=True)
class MeasuredSpectrum:
    """Frequencies (Hz, increasing) and PSD values (> 0) of a measured thermal spectrum."""

    frequency_hz: NDArray[np.float64]
    psd: NDArray[np.float64]

    @classmethod
    def read(cls, path: Path) -> MeasuredSpectrum:
        """A CSV with a header line naming a frequency column (frequency_hz, frequency, freq, f)
        and a PSD column (psd, thermal_psd_m2_per_hz or _rad2_per_hz, psd_m2_per_hz, psd_rad2_per_hz,
        psd_v2_per_hz, power, s),
        any case; separated by commas, semicolons, tabs or spaces; lines starting with '#'
        skipped (so `beamgen response --out` files are read as they are)."""
        try:
            text = Path(path).read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise ParameterError(f"--spectrum {path}: cannot read it ({exc})") from None
        lines = [line for line in text.splitlines() if line.strip() and not line.lstrip().startswith("#")]
        if len(lines) < 2:
            raise ParameterError(f"--spectrum {path}: needs a header line and data lines")
        dialect = ";" if ";" in lines[0] else "\t" if "\t" in lines[0] else "," if "," in lines[0] else None
        rows = ([line.split() for line in lines] if dialect is None
                else list(csv.reader(io.StringIO("\n".join(lines)), delimiter=dialect)))
        header = [name.strip().lower() for name in rows[0]]
        column = {}
        for key, names in (("frequency", FREQUENCY_NAMES), ("psd", PSD_NAMES)):
            found = [i for i, name in enumerate(header) if name in names]
            if not found:
                raise ParameterError(f"--spectrum {path}: no {key} column in the header {rows[0]}; "
                                     f"name it one of {', '.join(names)}")
            column[key] = found[0]
        try:
            values = np.array([[float(row[column["frequency"]]), float(row[column["psd"]])] for row in rows[1:]])
        except (ValueError, IndexError):
            raise ParameterError(f"--spectrum {path}: every data line needs a number in both columns") from None
        return cls.checked(values[:, 0], values[:, 1], str(path))

    @classmethod
    def checked(cls, frequency_hz, psd, where: str = "spectrum") -> MeasuredSpectrum:
        f, p = np.asarray(frequency_hz, dtype=float), np.asarray(psd, dtype=float)
        if f.ndim != 1 or f.shape != p.shape or f.size < 10:
            raise ParameterError(f"{where}: needs ten or more (frequency, psd) pairs")
        if not (np.all(np.isfinite(f)) and np.all(np.isfinite(p)) and np.all(f > 0) and np.all(p > 0)):
            raise ParameterError(f"{where}: frequencies and PSD values must be finite and > 0")
        if np.any(np.diff(f) <= 0):
            raise ParameterError(f"{where}: frequencies must increase")
        return cls(f, p)

    def window(self, low: float, high: float) -> MeasuredSpectrum:
        keep = (self.frequency_hz >= low) & (self.frequency_hz <= high)
        return self.checked(self.frequency_hz[keep], self.psd[keep], f"window {low:g}..{high:g} Hz")


@dataclass(frozen=True)
class SpectrumFit:
    """What :func:`identify_spectrum` returns."""

    rho_fluid: Estimate
    viscosity: Estimate
    scale: Estimate  # A: data units per m^2/Hz
    floor: Estimate  # B, in the data's units; an upper limit [0, high] where floor_upper_limit
    averages: float  # K, given or estimated
    averages_estimated: bool
    points: int
    evaluations: int  # of the residuals by least_squares
    floor_upper_limit: bool = False  # the data do not show a floor: high is its 95% upper limit

    @property
    def scatter(self) -> float:
        """The relative rms scatter of the data about the model that K means, 1/sqrt(K)."""
        return 1 / math.sqrt(self.averages)

    def to_dict(self) -> dict:
        return {"rho_fluid": self.rho_fluid.to_dict(), "viscosity": self.viscosity.to_dict(),
                "scale": self.scale.to_dict(), "floor": self.floor.to_dict(),
                "floor_upper_limit": self.floor_upper_limit, "averages": self.averages,
                "averages_estimated": self.averages_estimated, "scatter": self.scatter, "points": self.points,
                "evaluations": self.evaluations}


@dataclass(frozen=True)
class Reading:
    """What the spectrum was measured of: the temperature (K), the hydrodynamic function, the
    point (m from the tip) and the observable (beamgen.strip.response.OBSERVABLES)."""

    temperature: float = 293.15
    hydro: str = "2d"
    point: float = 0.0
    observable: str = "deflection"


def _thermal(beam: StripParameters, f: NDArray[np.float64], log_rho: float, log_eta: float,
             reading: Reading) -> NDArray[np.float64]:
    trial = StripParameters(**{**beam.to_dict(), "rho_fluid": float(np.exp(np.clip(log_rho, -50, 50))),
                               "viscosity": float(np.exp(np.clip(log_eta, -50, 50)))})
    return thermal_psd(trial, f, reading.temperature, reading.hydro, reading.point, reading.observable)


def _deviance(data: NDArray[np.float64], model: NDArray[np.float64]) -> NDArray[np.float64]:
    """The Gamma likelihood's deviance residuals over sqrt(K), sign(P - S) sqrt(2 (P/S - 1 -
    log(P/S))): K times their sum of squares is 2 (-log L) up to a constant, so least squares
    on them is the maximum-likelihood fit whatever K is (the deviance of a Gamma generalised
    linear model; McCullagh & Nelder, Generalized Linear Models)."""
    ratio = data / model
    return np.sign(ratio - 1) * np.sqrt(2 * np.maximum(ratio - 1 - np.log(ratio), 0.0))


def _deviance_slope(data: NDArray[np.float64], model: NDArray[np.float64]) -> NDArray[np.float64]:
    """d(deviance residual)/dS: (S - P)/(d S^2), which tends to -P/S^2 as P -> S."""
    d = _deviance(data, model)
    near = np.abs(d) < 1e-6
    with np.errstate(divide="ignore", invalid="ignore"):
        slope = (model - data) / (d * model**2)
    return np.where(near, -data / model**2, slope)


@functools.lru_cache(maxsize=8)
def _start_shapes(beam: StripParameters, frequencies: bytes,
                  reading: Reading) -> tuple[tuple[float, float, NDArray[np.float64]], ...]:
    """(rho, eta, thermal shape) of each fluid of the start grid with a finite shape, at the
    frequencies ``np.frombuffer(frequencies)``: the same for every spectrum of one beam,
    window and reading, so a series of them (or a coverage study) computes them once."""
    f = np.frombuffer(frequencies)
    grid = []
    for rho in START_RHO:
        for eta in START_ETA:
            try:
                shape = _thermal(beam, f, math.log(rho), math.log(eta), reading)
            except TableRangeError:  # a tabulated Gamma's table does not reach this fluid
                continue
            if np.all(np.isfinite(shape)):
                shape.flags.writeable = False
                grid.append((float(rho), float(eta), shape))
    return tuple(grid)


def _start(beam: StripParameters, f: NDArray[np.float64], data: NDArray[np.float64], reading: Reading,
           level: float) -> NDArray[np.float64]:
    """theta of the grid fluid whose thermal shape fits best, each with its A, B >= 0 from the
    non-negative least squares of (A S_th + B - P)/P (the deviance to second order)."""
    from scipy.optimize import nnls

    best, theta = math.inf, None
    for rho, eta, shape in _start_shapes(beam, np.asarray(f, dtype=float).tobytes(), reading):
        a, b = nnls(np.stack([shape / data, np.ones(f.size) / data], axis=1), np.ones(f.size))[0]
        model = a * shape + b
        if a <= 0 or np.any(model <= 0):
            continue
        misfit = float(np.sum(_deviance(data, model) ** 2))
        if misfit < best:
            # a floor of at least 1e-3 of the median datum: the fit starts off its boundary
            best, theta = misfit, np.array([math.log(rho), math.log(eta), math.log(a), max(b / level, 1e-3)])
    if theta is None:
        raise ParameterError("identify: no fluid of the start grid gives a positive model spectrum")
    return theta


def identify_spectrum(beam: StripParameters, measured: MeasuredSpectrum, reading: Reading = Reading(),
                      averages: float | None = None) -> SpectrumFit:
    """The fluid's density and viscosity, with the spectrum's scale and noise floor, from a
    measured thermal spectrum, by maximum likelihood (module docstring).

    Parameters
    ----------
    beam : StripParameters
        The beam and its immersion; its rho_fluid and viscosity are ignored.
    measured : MeasuredSpectrum
        The spectrum over the window to fit.
    reading : Reading
        The temperature, the hydrodynamic function, the point and the observable (the
        deflection, or the slope an optical lever reads) the spectrum is of; the tip's
        deflection at 293.15 K by Sader's 2-D function by default.
    averages : float, optional
        K, the spectra averaged per bin (more for bins merged); estimated from the scatter if None.

    Returns
    -------
    SpectrumFit
        Each of rho_fluid, viscosity and scale an ``Estimate`` with its 95% interval (from
        the log); the floor's is linear, and [0, its 95% upper limit] where the data do not show it.
    """
    from scipy.optimize import least_squares

    if not beam.loaded:
        raise ParameterError("identify: immersion is 0: a dry beam's spectrum carries no information on the fluid")
    if averages is not None and not (math.isfinite(averages) and averages >= 1):
        raise ParameterError(f"--averages must be >= 1, got {averages}")
    f, data = measured.frequency_hz, measured.psd
    level = float(np.median(data))

    def model_of(theta: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        shape = _thermal(beam, f, theta[0], theta[1], reading)
        with np.errstate(over="ignore"):
            return np.exp(theta[2]) * shape + theta[3] * level, shape

    def residuals(theta: NDArray[np.float64]) -> NDArray[np.float64]:
        try:
            model = model_of(theta)[0]
        except TableRangeError:  # a trial fluid beyond a tabulated Gamma's table: no model there
            return np.full(f.size, 1e10)
        usable = np.all(np.isfinite(model)) and np.all(model > 0)
        return _deviance(data, model) if usable else np.full(f.size, 1e10)

    def slopes(theta: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """S and dS/dtheta: log rho and log eta by forward differences, A and b exactly."""
        model, shape = model_of(theta)
        columns = [(model_of(theta + STEP * np.eye(4)[i])[0] - model) / STEP for i in (0, 1)]
        return model, np.stack(columns + [math.exp(theta[2]) * shape, np.full(f.size, level)], axis=1)

    def jacobian(theta: NDArray[np.float64]) -> NDArray[np.float64]:
        model, dS = slopes(theta)
        return _deviance_slope(data, model)[:, None] * dS

    def fitted(start: NDArray[np.float64], free: NDArray[np.bool_]) -> tuple[object, NDArray[np.float64]]:
        """The maximum likelihood over theta[free], the others held at start's."""
        def full(x: NDArray[np.float64]) -> NDArray[np.float64]:
            theta = start.copy()
            theta[free] = x
            return theta

        fit = least_squares(lambda x: residuals(full(x)), start[free], jac=lambda x: jacobian(full(x))[:, free],
                            x_scale="jac", xtol=1e-12, ftol=1e-12, gtol=1e-12, max_nfev=200)
        return fit, full(fit.x)

    fit, theta = fitted(_start(beam, f, data, reading, level), np.ones(4, dtype=bool))
    if theta[3] < 0:  # the likelihood peaks below B = 0: over B >= 0 (noise adds power) it peaks on the bound
        fit, theta = fitted(np.append(theta[:3], 0.0), np.array([True, True, True, False]))
    model, dS = slopes(theta)
    estimated = averages is None
    # 1/K is the variance of P/S; the four fitted parameters take four degrees of freedom
    k = (f.size - 4) / float(np.sum((data / model - 1) ** 2)) if estimated else float(averages)
    J = dS / model[:, None]  # d log S/d theta
    information = k * J.T @ J
    if not fit.success or np.linalg.cond(information) > 1e12:
        raise ParameterError("identify: this spectrum cannot fix rho_fluid, viscosity, scale and floor together "
                             "(their sensitivities are parallel); widen the window around the resonance")
    sigma = np.sqrt(np.diag(np.linalg.inv(information)))
    spread = 1.96 * sigma

    def estimate(i: int) -> Estimate:
        return Estimate(float(math.exp(theta[i])), float(math.exp(theta[i] - spread[i])),
                        float(math.exp(theta[i] + spread[i])))

    limit = bool(theta[3] <= spread[3])  # the interval would reach the bound B = 0
    floor = (Estimate(float(theta[3] * level), 0.0, float((theta[3] + 1.645 * sigma[3]) * level)) if limit else
             Estimate(float(theta[3] * level), float((theta[3] - spread[3]) * level),
                      float((theta[3] + spread[3]) * level)))
    return SpectrumFit(estimate(0), estimate(1), estimate(2), floor, k, estimated, f.size, int(fit.nfev), limit)
