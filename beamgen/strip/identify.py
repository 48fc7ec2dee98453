"""The inverse problem by the strip model: fluid density and viscosity from measured resonances
of a beam in open fluid (the fit and its intervals: beamgen.fluid_fit).

f_k and Q_k come from the strip model's modes (beamgen.strip), started from a coarse grid over
water-to-glycerol fluids (by the 2-D function whatever the model's). Where the fit fails its
chi^2 test, the data's mode numbers re-assigned in order of frequency are tried instead
(:func:`relabellings`).
"""

from __future__ import annotations

import math
from dataclasses import replace
from itertools import combinations

import numpy as np

from ..fluid_fit import Data, Identification, Resonance, check_resonances, fitted, unfitted
from ..parameters import ParameterError
from .hydrodynamic import fit_range, reynolds
from .model import StripModel, StripParameters, settle, starting_points

# Start grid: densities 500..2000 kg/m^3, viscosities 1e-4..10 Pa s.
START_RHO = np.geomspace(500.0, 2000.0, 4)
START_ETA = np.geomspace(1e-4, 10.0, 11)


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
    resonances : list of beamgen.fluid_fit.Resonance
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
    check_resonances(resonances, beam.immersion, ", or a thermal spectrum, --spectrum FILE.csv")
    data = Data.of(resonances)
    forward = _Forward(beam, data.orders, hydro)
    trials: list[np.ndarray] = []

    def residual(p: np.ndarray) -> np.ndarray:
        trials.append(p)
        return data.residual(forward(p))

    # the start: the best fluid of the grid by the 2-D function, which is cheap to continue from
    # vacuum over the whole grid and within a few percent of the tabulated ones
    start = forward if hydro == "2d" else _Forward(beam, data.orders)

    def misfit(p: np.ndarray) -> float:
        try:
            return float(np.sum(data.residual(start(p)) ** 2))
        except ArithmeticError:  # the continuation from vacuum stalled at an extreme fluid
            start.last.clear()
            return math.inf

    # trial fluids far out (f above the beam's in vacuo) overflow Gamma's Bessel ratios; the
    # continuation then stalls, which the start's misfit and the fit below both answer
    with np.errstate(all="ignore"):
        best = min((np.log([rho, eta]) for rho in START_RHO for eta in START_ETA), key=misfit)
        forward.last.clear()
        try:
            result, _ = fitted(residual, best, len(resonances))
        except ArithmeticError:  # the fit ran off to fluids no mode continues to: no fluid fits
            return unfitted(trials[-1], len(resonances))
    low, high = fit_range(hydro)
    outside = tuple(k for k in data.orders if not low <= reynolds(forward.last[k].real, result.rho_fluid.value,
                                                                   result.viscosity.value, beam.width) <= high)
    return replace(result, outside_fit=outside)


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
