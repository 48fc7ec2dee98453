"""Are the tank model's identification intervals right under noise?

Question: beamgen.tank.identify gives 95% intervals for rho_fluid and viscosity from the
covariance (J^T W J)^-1 at the optimum. With Gaussian noise on the data at the stated deviations,
do they hold the true fluid about 95% of the time, and does chi^2 follow its distribution
(mean 2N - 2 for N resonances)?

Method: the model's own beam modes 1 and 2 (their boxes' certified search at the default
resolution) for two fluids, water (1000 kg/m^3, 1e-3 Pa s) and a viscous one (1260 kg/m^3,
0.3 Pa s); DRAWS draws of noise at sigma_f = 1e-4 f and sigma_Q = 1e-2 Q (the defaults), each
identified. Reported per fluid: how often each interval holds the truth, the estimates' scatter
against the intervals' half-widths / 1.96, and chi^2's mean.

With ``exact``: the noise-free round trips of the docs' table instead (ROUND_TRIPS: each
fluid from the given modes, the error of each estimate and the time). With ``span``: the same
over SPAN_RHO x SPAN_ETA, from modes 1-2 and from mode 1 alone (from mode 2 alone where mode 1
is too damped for its box), then the cases beyond the start grid and off centre (BEYOND).

Cost: about 2-4 s a draw on one core; 2 x 20 draws about 2.5 minutes; ``exact`` about 20 s,
``span`` about 1.5 minutes.
Backs: the round trips and the intervals of docs/coupled_model.md (The fluid from resonances).
Run: python studies/tank_identify.py [DRAWS [FLUID ...]] | exact | span
"""

from __future__ import annotations

import sys
import time
from dataclasses import replace

import numpy as np

from beamgen.fluid_fit import Resonance
from beamgen.parameters import ParameterError, TankParameters
from beamgen.spectrum import solve
from beamgen.tank.beam import beam_boxes
from beamgen.tank.identify import identify

PAPER = TankParameters()
FLUIDS = {"water": (1000.0, 1e-3), "viscous": (1260.0, 0.3)}
# (rho, eta, the modes given) of the noise-free round trips
ROUND_TRIPS = [(1260.0, 0.3, (1, 2)), (600.0, 0.5, (1, 2)), (1000.0, 1e-2, (1, 2)), (1000.0, 1e-3, (1, 2)),
               (1000.0, 1e-3, (1,)), (1500.0, 3e-3, (1,))]
SPAN_RHO, SPAN_ETA = (600.0, 1000.0, 1800.0), (1e-3, 3e-2, 0.8)
# (the beam and tank, rho, eta, the modes given): beyond the start grid, and off centre in a wider tank
BEYOND = [(PAPER, 900.0, 2.0, (2,)), (PAPER, 800.0, 3e-4, (1,)),
          (replace(PAPER, position=0.007, tank_width=0.03), 1100.0, 5e-3, (1, 2))]


def modes(fluid: TankParameters) -> list[tuple[float, float] | None]:
    """(f, Q) of beam modes 1 and 2 from their boxes' certified search; None where the box holds
    no beam mode (too damped)."""
    out = []
    for box in beam_boxes(fluid, 2):
        try:
            beams = [m for m in solve(fluid, model="tank", contour=box, verify=False).modes if m.kind == "beam"]
        except ParameterError:  # the box holds no zero
            beams = []
        out.append((beams[0].frequency_hz, beams[0].quality_factor) if len(beams) == 1 else None)
    return out


def round_trip(base: TankParameters, rho: float, eta: float, given: tuple[int, ...]) -> bool:
    """The fluid back from the model's own modes ``given``, printed; False where one of them
    lies outside its box."""
    exact = modes(replace(base, rho_fluid=rho, viscosity=eta))
    data = [Resonance(k, f, q, 1e-4 * f, 1e-2 * q) for k, fq in enumerate(exact, start=1)
            if k in given and fq is not None for f, q in [fq]]
    if len(data) < len(given):
        print(f"{rho:g} kg/m^3, {eta:g} Pa s, modes {list(given)}: a mode lies outside its box")
        return False
    start = time.perf_counter()
    result = identify(base, data)
    print(f"{rho:g} kg/m^3, {eta:g} Pa s, modes {list(given)}: rho {abs(result.rho_fluid.value / rho - 1):.1e}, "
          f"eta {abs(result.viscosity.value / eta - 1):.1e}, fits {result.fits}, {time.perf_counter() - start:.1f} s")
    return True


def round_trips() -> None:
    for rho, eta, given in ROUND_TRIPS:
        round_trip(PAPER, rho, eta, given)


def span() -> None:
    for rho in SPAN_RHO:
        for eta in SPAN_ETA:
            if not round_trip(PAPER, rho, eta, (1, 2)) | round_trip(PAPER, rho, eta, (1,)):
                round_trip(PAPER, rho, eta, (2,))  # mode 1 too damped for its box: mode 2 alone
    for base, rho, eta, given in BEYOND:
        round_trip(base, rho, eta, given)


def main(draws: int, names: list[str]) -> None:
    for name in names:
        rho, eta = FLUIDS[name]
        exact = modes(replace(PAPER, rho_fluid=rho, viscosity=eta))
        held, estimates, widths, chi2 = np.zeros(2), [], [], []
        start = time.perf_counter()
        for seed in range(draws):
            rng = np.random.default_rng(seed)
            data = [Resonance(k, f * (1 + 1e-4 * rng.standard_normal()), q * (1 + 1e-2 * rng.standard_normal()),
                              1e-4 * f, 1e-2 * q) for k, (f, q) in enumerate(exact, start=1)]
            result = identify(PAPER, data)
            for i, (e, truth) in enumerate(((result.rho_fluid, rho), (result.viscosity, eta))):
                held[i] += e.low <= truth <= e.high
            estimates.append([np.log(result.rho_fluid.value / rho), np.log(result.viscosity.value / eta)])
            widths.append([np.log(result.rho_fluid.high / result.rho_fluid.value) / 1.96,
                           np.log(result.viscosity.high / result.viscosity.value) / 1.96])
            chi2.append(result.chi2)
        spent = time.perf_counter() - start
        scatter, stated = np.std(estimates, axis=0), np.mean(widths, axis=0)
        print(f"{name}: {draws} draws, {spent / draws:.1f} s each; intervals hold rho {held[0]:.0f}/{draws}, "
              f"eta {held[1]:.0f}/{draws}; scatter of log rho {scatter[0]:.2e} against stated {stated[0]:.2e}, "
              f"of log eta {scatter[1]:.2e} against {stated[1]:.2e}; mean chi^2 {np.mean(chi2):.2f} (expected 2)")


if __name__ == "__main__":
    if sys.argv[1:] == ["exact"]:
        round_trips()
    elif sys.argv[1:] == ["span"]:
        span()
    else:
        main(int(sys.argv[1]) if len(sys.argv) > 1 else 20, sys.argv[2:] or list(FLUIDS))
