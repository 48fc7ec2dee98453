"""Spectra of the strip model on the real frequency axis (`beamgen response`): the driven
response to a tip force, the thermal spectrum of the tip, and the four numbers that are each
called "the" resonance frequency and Q, at the tip or at any point of the beam.

* Driven: u(point)/F, F a harmonic force at the tip (beamgen.strip.model.frequency_response),
  Gamma evaluated at each frequency.
* Thermal: the fluctuation-dissipation theorem for the deflection at the point (or its slope,
  what an optical lever reads), one-sided, per Hz: S(f) = 4 k_B T (-Im H(omega))/omega, H the
  point's response to a force at the point (the slope's to a moment there)
  (Callen & Welton 1951; exp(+j omega t), so a passive H has Im H <= 0). Its integral over f is
  k_B T H(0), the static compliance there, a^3/(3 EI) at a from the clamp, times k_B T
  (Kramers-Kronig; tested).
* The definitions of f and Q, per mode:

  - root: Re(omega)/(2 pi) and Re(omega)/(2 Im(omega)) of the complex root (beamgen solve);
  - thermal peak: the local maximum of S(f) nearest the root, and f over the width at half
    that maximum;
  - driven peak: the same for |H(f)|^2;
  - SHO fit: the f0 and Q of a simple harmonic oscillator plus a white floor,
    P/((f^2 - f0^2)^2 + (f f0/Q)^2) + B, fitted to log S over f_root (1 -+ 1/Q_root) (the
    mode's window where Q_root <= 1);
  - closed form (fully immersed only): Sader (1998), for Q >> 1: f = f_vac (1 + T Gamma_r(f))^(-1/2),
    T = pi rho b/(4 rho_beam h), and Q = (4 rho_beam h/(pi rho b) + Gamma_r)/Gamma_i at f
    at that f.

  A width that does not fall to half on one side is None.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import least_squares

from ..parameters import ParameterError, StripParameters
from .model import StripModel, frequency_response, solve_strip

# What each definition of f and Q is, in words (`beamgen response` prints them beside the numbers).
DEFINITIONS = {
    "root": "Re(omega)/2pi and Re/(2 Im) of the complex root",
    "thermal_peak": "maximum of the thermal PSD; Q = f/(full width at half maximum)",
    "driven_peak": "maximum of |response/F|^2 for a tip force; Q = f/(full width at half maximum)",
    "sho_fit": "SHO + white floor fitted to the thermal PSD over f (1 -+ 1/Q)",
    "closed_form": "Sader (1998), Q >> 1, fully immersed only",
}
BOLTZMANN = 1.380649e-23  # J/K, exact since the 2019 SI
WINDOW_POINTS = 2001  # log-spaced frequencies per mode's window for its peaks and SHO fit


# what a spectrum is of: the deflection (m), read against a force, or the slope du/dt (rad,
# what an optical lever sees), read against a moment; and the units of each
OBSERVABLES = {"deflection": ("force", "m"), "slope": ("moment", "rad")}


def thermal_psd(parameters: StripParameters, frequency_hz: ArrayLike, temperature: float,
                hydro: str = "2d", point: float = 0.0, observable: str = "deflection") -> NDArray[np.float64]:
    """The thermal spectrum (one-sided, per Hz: m^2/Hz of the deflection, rad^2/Hz of the
    slope) at ``point`` (m from the tip) at each frequency > 0, from H there to its conjugate
    load there (OBSERVABLES)."""
    if observable not in OBSERVABLES:
        raise ParameterError(f"observable must be one of {', '.join(OBSERVABLES)}, got {observable!r}")
    f = np.asarray(frequency_hz, dtype=float)
    omega = 2 * np.pi * f
    response = frequency_response(parameters, omega, hydro, point, point, OBSERVABLES[observable][0], observable)
    return 4 * BOLTZMANN * temperature * (-response.imag) / omega


@dataclass(frozen=True)
class Definition:
    """One definition's f (Hz) and Q; either None where it does not exist."""

    frequency_hz: float | None
    quality_factor: float | None


@dataclass(frozen=True)
class Resonance:
    """The five definitions of one mode's f and Q."""

    mode: int
    root: Definition
    thermal_peak: Definition
    driven_peak: Definition
    sho_fit: Definition
    closed_form: Definition
    window_hz: tuple[float, float]

    def to_dict(self) -> dict:
        return asdict(self)


def _peak(f: NDArray[np.float64], power: NDArray[np.float64], near: float) -> Definition:
    """The local maximum of ``power`` on the grid f nearest ``near`` (refined by the parabola
    through its neighbours in log f), and f over its full width at half maximum; None where
    there is no interior maximum, or where it does not halve on both sides within the grid
    (a mode on the flank of a lower one)."""
    interior = np.flatnonzero((power[1:-1] > power[:-2]) & (power[1:-1] >= power[2:])) + 1
    if interior.size == 0:
        return Definition(None, None)
    i = int(interior[np.argmin(np.abs(np.log(f[interior] / near)))])
    x, y = np.log(f[i - 1:i + 2]), power[i - 1:i + 2]
    curvature = y[0] - 2 * y[1] + y[2]
    shift = 0.5 * (y[0] - y[2]) / curvature if curvature < 0 else 0.0
    peak_f = float(math.exp(x[1] + shift * (x[1] - x[0])))
    half = power[i] / 2
    below, above = np.flatnonzero(power[:i] < half), np.flatnonzero(power[i:] < half)
    if below.size == 0 or above.size == 0:
        return Definition(peak_f, None)
    j, k = below[-1], i + above[0]
    low = float(np.interp(half, power[j:j + 2], f[j:j + 2]))
    high = float(np.interp(half, power[k - 1:k + 1][::-1], f[k - 1:k + 1][::-1]))
    return Definition(peak_f, peak_f / (high - low))


def _sho_fit(f: NDArray[np.float64], psd: NDArray[np.float64], f0: float, q: float) -> Definition:
    """f0 and Q of P/((f^2 - f0^2)^2 + (f f0/Q)^2) + B fitted to log psd (from f0, q)."""
    def model(theta: NDArray[np.float64]) -> NDArray[np.float64]:
        log_p, log_f0, log_q, log_b = theta
        f0_, q_ = math.exp(log_f0), math.exp(log_q)
        return math.exp(log_p) / ((f**2 - f0_**2) ** 2 + (f * f0_ / q_) ** 2) + math.exp(log_b)

    peak = float(psd.max())
    start = np.log([peak * (f0**2 / q) ** 2, f0, q, max(float(psd.min()), 1e-6 * peak) / 10])
    fit = least_squares(lambda theta: np.log(model(theta)) - np.log(psd), start, xtol=1e-12, ftol=1e-12)
    return Definition(float(math.exp(fit.x[1])), float(math.exp(fit.x[2]))) if fit.success else Definition(None, None)


def _closed_form(parameters: StripParameters, k: int, model: StripModel) -> Definition:
    """Sader's (1998) Q >> 1 results, fully immersed; None otherwise."""
    p = parameters
    if p.immersion < p.length or not p.loaded:
        return Definition(None, None)
    t, vacuum = p.added_mass_ratio, p.vacuum_frequency(k)
    omega = vacuum
    for _ in range(200):
        gamma = complex(model.gamma(np.array([omega]))[0])
        new = vacuum / math.sqrt(1 + t * gamma.real)
        if abs(new - omega) <= 1e-14 * new:
            break
        omega = new
    else:
        return Definition(None, None)
    gamma = complex(model.gamma(np.array([omega]))[0])
    return Definition(omega / (2 * math.pi), (1 / t + gamma.real) / -gamma.imag)


def resonances(parameters: StripParameters, count: int, temperature: float = 293.15,
               hydro: str = "2d", point: float = 0.0, observable: str = "deflection") -> list[Resonance]:
    """The five definitions of f and Q for modes 1..``count``, the peaks and the SHO fit read
    at ``point`` (m from the tip); each mode's window runs between the geometric means of its
    root's frequency and its neighbours' (a third and three times the root's at the ends)."""
    if not parameters.loaded:
        raise ParameterError("response: the beam is dry (immersion or rho_fluid is 0); no fluid, no spectrum")
    found = solve_strip(parameters, count + 1, hydro=hydro)
    model = StripModel(parameters, hydro)
    roots = [m.frequency_hz for m in found]
    out = []
    for k in range(1, count + 1):
        f = roots[k - 1]
        low = math.sqrt(roots[k - 2] * f) if k > 1 else f / 3
        window = np.geomspace(low, math.sqrt(f * roots[k]), WINDOW_POINTS)
        psd = thermal_psd(parameters, window, temperature, hydro, point, observable)
        driven = np.abs(frequency_response(parameters, 2 * np.pi * window, hydro, point, read=observable)) ** 2
        root = found[k - 1]
        q = root.quality_factor
        near = (window >= f * (1 - 1 / q)) & (window <= f * (1 + 1 / q)) if q > 1 else np.ones(window.size, bool)
        out.append(Resonance(k, Definition(root.frequency_hz, q), _peak(window, psd, f), _peak(window, driven, f),
                             _sho_fit(window[near], psd[near], f, q), _closed_form(parameters, k, model),
                             (float(window[0]), float(window[-1]))))
    return out


def spectrum_rows(parameters: StripParameters, frequency_hz: ArrayLike, temperature: float = 293.15,
                  hydro: str = "2d", point: float = 0.0, observable: str = "deflection") -> list[dict]:
    """One row per frequency: the thermal spectrum of ``observable`` at ``point`` (m from the
    tip) and its driven response there per unit tip force: real, imaginary, modulus, phase
    (deg), each column named with its unit (m or rad)."""
    f = np.asarray(frequency_hz, dtype=float)
    if f.ndim != 1 or f.size < 2 or not np.all(np.isfinite(f)) or np.any(f <= 0):
        raise ParameterError("response: frequencies must be two or more finite values > 0 Hz")
    psd = thermal_psd(parameters, f, temperature, hydro, point, observable)
    driven = frequency_response(parameters, 2 * np.pi * f, hydro, point, read=observable)
    unit = OBSERVABLES[observable][1]
    return [{"frequency_hz": float(a), f"thermal_psd_{unit}2_per_hz": float(b),
             f"driven_re_{unit}_per_n": float(c.real), f"driven_im_{unit}_per_n": float(c.imag),
             f"driven_abs_{unit}_per_n": float(abs(c)), "driven_phase_deg": float(np.degrees(np.angle(c)))}
            for a, b, c in zip(f, psd, driven)]
