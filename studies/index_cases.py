"""What the index-range studies share: their cases and two helpers. Not a study itself."""

from __future__ import annotations

import math
import sys
from dataclasses import replace
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from beamgen import TankParameters  # noqa: E402
from beamgen.paper.solver import region_boxes, search_box  # noqa: E402

# name: (parameters, R in rad/s); the paper's beam, tank and oil unless changed
CASES = {
    "water": (TankParameters(viscosity=1e-3, rho_fluid=1000.0), 5.0),
    "glycerol": (TankParameters(viscosity=1.0, rho_fluid=1260.0), 200.0),
    "wide-tank": (TankParameters(tank_width=0.04, position=0.013), 50.0),
    "immersed-3mm": (TankParameters(immersion=0.003), 50.0),
    "off-centre-18mm": (TankParameters(immersion=0.018, position=0.006), 50.0),
}


def roots_of_index(parameters: TankParameters, radius: float, n: int) -> list[complex]:
    """The roots of D(.; n) in the solver's region of ``radius``, by the same two boxes."""
    return [m.omega for box in region_boxes(parameters, radius) for m in search_box(parameters, box, n)[0]]


def at_cot(base: TankParameters, n: int, c: float) -> TankParameters:
    """``base`` with the beam placed where cot(beta_n x0) = c (c infinite: sin(beta_n x0) = 0)."""
    return replace(base, position=(math.atan2(1, c) if math.isfinite(c) else math.pi) / (n * math.pi / base.tank_width))


FAR_INDICES = (400, 800, 1600, 3200)  # where the margins beyond the counted tail are used
