"""How low do a loaded index's purely damped roots go, in units of c nu beta^2 and of nu beta^2?
(index_range.NEAR_NODE_FACTOR and index_range.LOADED_FRACTION.)

    python studies/near_node_slopes.py

For n = 10..100, four immersions, the paper's oil and glycerol: the smallest
|omega|/(c nu beta^2) for c = 0.01..1 (the near-node factor needs its inverse) and the
smallest |omega|/(nu beta^2) for c = 1..100 (the tail's end needs it). About 20 minutes.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from index_cases import at_cot  # noqa: E402

from beamgen import TankParameters  # noqa: E402
from beamgen.paper.solver import excluded_corner, search_box  # noqa: E402
from beamgen.roots import Box  # noqa: E402


def surface_root_slopes(immersion: float, fluid: dict[str, float]) -> None:
    """For n = 10..100 with the beam placed at c = cot(beta x0): the smallest |omega|/(c nu beta^2)
    of a loaded index's purely damped roots for c = 0.01..1 (the near-node factor needs its
    inverse, index_range.NEAR_NODE_FACTOR), and the smallest |omega|/(nu beta^2) for c = 1..100
    (the tail's end needs it, index_range.LOADED_FRACTION)."""
    base = TankParameters(immersion=immersion, **fluid)
    nu = base.viscosity / base.rho_fluid
    s0 = excluded_corner(base)
    slope, rate = (math.inf, 0, 0.0), (math.inf, 0, 0.0)
    for n in range(10, 101, 5):
        beta = n * math.pi / base.tank_width
        scale = nu * beta**2
        for c in (0.01, 0.03, 0.1, 0.2, 0.3, 0.5, 1.0, 2.0, 5.0, 10.0, 100.0):
            parameters = at_cot(base, n, c)
            low = max(s0, 3e-4 * scale)
            modes = search_box(parameters, Box(-0.01 * low, 0.01 * low, low, 0.6 * scale), n)[0]
            for m in modes:
                if c <= 1:
                    slope = min(slope, (abs(m.omega) / (c * scale), n, c))
                if c >= 1:
                    rate = min(rate, (abs(m.omega) / scale, n, c))
    print(f"{fluid or 'paper fluid'}, immersion {immersion:g} m, n = 10..100: smallest |omega|/(c nu beta^2) "
          "of a purely damped root "
          f"{slope[0]:.3g} (n = {slope[1]}, c = {slope[2]:g}; c = 0.01..1), smallest |omega|/(nu beta^2) "
          f"{rate[0]:.3g} (n = {rate[1]}, c = {rate[2]:g}; c = 1..100)", flush=True)


def main(argv: list[str]) -> int:
    for fluid in ({}, {"viscosity": 1.0, "rho_fluid": 1260.0}):  # the paper's oil, glycerol
        for immersion in (0.003, 0.006, 0.0102, 0.018):
            surface_root_slopes(immersion, fluid)
    return 0

if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
