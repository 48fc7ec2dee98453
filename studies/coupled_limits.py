"""Does the coupled tank model stay finite and certified at the ends of its parameter ranges?

Question: the paper's case with the viscosity at 1e-3 and 10 Pa s, and with the immersion at
5% and 95% of the tank's depth (the tip 0.97 mm from the bottom). Does `beamgen.solve` certify
the four lowest modes there, and the first beam mode in a box around it?

Method: beamgen.solve(model="tank") at the default resolution (the series automatic), the four
lowest modes, then the modes of a wide box around the strip model's first beam mode (Sader's
hydrodynamic function, the same beam in open fluid): 0.2 to 1.5 times its Re omega.

Cost: about 2 minutes on one core. Backs: the limits paragraph of docs/coupled_model.md.
Run: python studies/coupled_limits.py
"""

from __future__ import annotations

import sys
import time
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import beamgen  # noqa: E402
from beamgen import TankParameters  # noqa: E402
from beamgen.parameters import ParameterError  # noqa: E402
from beamgen.roots import Box  # noqa: E402

PAPER = TankParameters()
CASES = {"viscosity 1e-3 Pa s": {"viscosity": 1e-3}, "viscosity 10 Pa s": {"viscosity": 10.0},
         "immersion 5%": {"immersion": 0.05 * PAPER.tank_depth},
         "immersion 95%": {"immersion": 0.95 * PAPER.tank_depth}}


def beam_box(parameters: TankParameters) -> Box:
    """A box around the strip model's first beam mode for the same beam and fluid."""
    strip = beamgen.solve(beamgen.StripParameters(**{k: getattr(parameters, k) for k in (
        "E", "rho_beam", "width", "thickness", "length", "rho_fluid", "viscosity", "immersion")}),
        model="strip", modes=1)
    w = strip.modes[0].omega
    # wide: in the tank the mode can lie far below the open fluid's (at 95% immersion, with the
    # tip 1 mm from the bottom, at less than half of it)
    return Box(0.2 * w.real, 1.5 * w.real, -0.05 * w.real, 1.5 * w.real)


def main() -> None:
    print("| case | four lowest (1/s or rad/s) | certified | time | first beam mode (rad/s) | Q | certified | time |")
    print("|---|---|---|---|---|---|---|---|")
    for name, change in CASES.items():
        p = replace(PAPER, **change)
        start = time.perf_counter()
        low = beamgen.solve(p, model="tank", modes=4)
        t_low = time.perf_counter() - start
        box = beam_box(p)
        start = time.perf_counter()
        try:
            beam = beamgen.solve(p, model="tank", contour=box)
        except ParameterError:  # the count found no zero in the box: no oscillating beam mode there
            beam = None
        t_beam = time.perf_counter() - start
        lowest = ", ".join(f"{m.omega.imag:.4g}j" if m.omega.real == 0 else f"{m.omega:.4g}" for m in low.modes)
        oscillating = [m for m in beam.modes if m.omega.real > 0] if beam else []
        first = min(oscillating, key=lambda m: abs(m.omega)) if oscillating else None
        where = f"{box.x0:.3g} <= Re <= {box.x1:.3g}, {box.y0:.3g} <= Im <= {box.y1:.3g}"
        beam_cells = (f"{first.omega:.4f} | {first.quality_factor:.3f} | {beam.complete}" if first
                      else f"none in {where} (counted 0) | | ")
        print(f"| {name} | {lowest} | {low.complete} | {t_low:.0f} s | {beam_cells} | {t_beam:.0f} s |", flush=True)


if __name__ == "__main__":
    main()
