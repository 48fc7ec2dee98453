"""How much does the near-node bound spare? The purely damped root of n = 400 followed
through omega = 0 as c = cot(beta x0) falls (index_range.NEAR_NODE_FACTOR).

    python studies/zero_crossing.py

Immersed 10.2 mm: the roots in |Re|, |Im| <= 500 rad/s for c = 4e-5..6e-5. About 4 minutes.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from index_cases import at_cot  # noqa: E402

from beamgen import TankParameters  # noqa: E402
from beamgen.paper.solver import search_box  # noqa: E402
from beamgen.roots import Box  # noqa: E402


def crossing() -> None:
    """How the purely damped root of a loaded index reaches omega = 0 as c falls, at n = 400
    (immersed 10.2 mm): the roots in |Re|, |Im| <= 500 rad/s for c = 4e-5..6e-5."""
    base = TankParameters()
    for c in np.linspace(4e-5, 6e-5, 11):
        parameters = at_cot(base, 400, c)
        roots = search_box(parameters, Box(-500, 500, -500, 500), 400)[0]
        print(f"n = 400, c = {c:.3g}: " + ", ".join(f"{m.omega:.5g}" for m in roots), flush=True)


def main(argv: list[str]) -> int:
    crossing()
    return 0

if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
