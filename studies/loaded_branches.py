"""Where do the roots of a loaded index go as the beam moves off a node line? (The moves that
the default range does not bound, docs/certification.md.)

    python studies/loaded_branches.py

The beam placed at c = cot(beta x0) from -10 to 10 at n = 20, 40, 80 for three immersions;
prints the roots with |omega| < 0.6 nu beta^2. Some minutes.
"""

from __future__ import annotations

import math
import sys
from dataclasses import replace
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from beamgen import TankParameters  # noqa: E402
from beamgen.paper.solver import excluded_corner, search_box  # noqa: E402
from beamgen.roots import Box  # noqa: E402


def loaded_branches(immersion: float) -> None:
    """The roots with |omega| < 0.6 nu beta^2 of indices n = 20, 40, 80 with the beam placed
    at c = cot(beta x0), for c from -10 to 10 (in units of nu beta^2)."""
    base = TankParameters(immersion=immersion)
    nu = base.viscosity / base.rho_fluid
    s0 = excluded_corner(base)
    for n in (20, 40, 80):
        beta = n * math.pi / base.tank_width
        scale = nu * beta**2
        for c in (1e-3, 1e-2, 3e-2, 0.1, 0.3, 1.0, 3.0, 10.0, -1e-3, -1e-2, -3e-2, -0.1, -0.3, -1.0, -3.0, -10.0):
            parameters = replace(base, position=math.atan2(1, c) / beta)
            low = max(s0 / scale, 3e-4)
            modes = search_box(parameters, Box(-0.01 * scale, 0.6 * scale, low * scale, 0.6 * scale), n)[0]
            roots = ", ".join(f"{m.omega.real / scale:.3g}{m.omega.imag / scale:+.3g}j" for m in modes) or "none"
            print(f"immersion {immersion:g} m, n = {n}, c = {c:+g}: roots / (nu beta^2) with Im >= {low:.2g}: {roots}",
                  flush=True)


def main(argv: list[str]) -> int:
    for immersion in (0.003, 0.0102, 0.018):
        loaded_branches(immersion)
    return 0

if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
