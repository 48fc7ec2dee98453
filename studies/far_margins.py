"""Do the margins measured at n = 10..100 hold where they are used, beyond n = 400?
(index_range.NEAR_NODE_FACTOR and LOADED_FRACTION beyond INDEX_CAP.)

    python studies/far_margins.py

At n = 400, 800, 1600, 3200, four immersions, R = 50 and 200 rad/s, the beam at c from the
near-node bound to 100 and infinite: the region is counted by the tail's screen, and any
count that is not zero is searched. About 15-20 s per immersion and R, 2-3 minutes in all.
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from index_cases import FAR_INDICES, at_cot  # noqa: E402

from beamgen import TankParameters  # noqa: E402
from beamgen.paper.index_range import NEAR_NODE_FACTOR  # noqa: E402
from beamgen.paper.solver import region_boxes, screen, search_box  # noqa: E402


def margin_check(immersion: float, radius: float) -> None:
    """The margins beyond the counted tail where they are used: for n = FAR_INDICES, the
    beam placed at c = cot(beta x0) = +-k c_nn (c_nn = NEAR_NODE_FACTOR R/(nu beta^2), the
    near-node bound; k = 1, 3, 10, 100), +-0.01, +-0.1, +-1, +-10, +-100 and infinite, the
    region of R counted by the tail's screen (solver.screen): each (n, c) whose count is not
    zero is printed with what a full search finds there."""
    start = time.perf_counter()
    base = TankParameters(immersion=immersion)
    nu = base.viscosity / base.rho_fluid
    beyond, cases = [], 0
    for n in FAR_INDICES:
        near = NEAR_NODE_FACTOR * radius / (nu * (n * math.pi / base.tank_width) ** 2)
        values = [k * near for k in (1, 3, 10, 100)] + [0.01, 0.1, 1.0, 10.0, 100.0]
        for c in [v for v in values for v in (v, -v)] + [math.inf]:
            cases += 1
            parameters = at_cot(base, n, c)
            boxes = region_boxes(parameters, radius)
            if screen(parameters, boxes, [n]):
                roots = [m.omega for box in boxes for m in search_box(parameters, box, n)[0]]
                beyond.append(f"n = {n}, c = {c:.3g}: {roots or 'count not zero, no root found'}")
    print(f"immersion {immersion:g} m, R = {radius:g}: {cases} (n, c) at or beyond the near-node bound, flagged: "
          f"{beyond or 'none'} [{time.perf_counter() - start:.0f} s]", flush=True)


def main(argv: list[str]) -> int:
    for immersion in (0.003, 0.006, 0.0102, 0.018):
        for radius in (50.0, 200.0):
            margin_check(immersion, radius)
    return 0

if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
