"""Where does the coupled model's discretised steady tail stop being positive definite?

Question: Operator.passivity_margin is the smallest eigenvalue of the omega-free part of T that
stands for the indices n > n_max (the closed-form steady sum less its first n_max terms) over
its largest. Exactly, that part is positive definite. How does the discretised margin move
with the series' cut-off n_max and the quadrature's points, in the paper's oil and in water;
where does it turn negative; and which part of the difference, the steady sum (Gauss-Jacobi
quadrature) or its first terms (product rules), moves with the points?

Method: Operator(parameters, Resolution(12, points, n_max)).passivity_margin() over n_max from
200 to 5000 and points 64 to 512; then, at n_max 5000, the largest change of the steady sum's
Galerkin matrix and of its first terms' between 64 and 512 points, in units of the tail's
largest entry.

Finding: the margin is the same in oil and in water to three digits (the steady parts scale as
1/viscosity), falls like n_max^-2 and turns negative between 2000 and 3000 at 64 points; 128
points keep it positive to 5000. The steady sum moves by 13% of the tail (xx) between 64 and
512 points, its first terms by 2e-13: the quadrature decides the sign.

Cost: about 10 s on two cores. Backs: with_passive_quadrature of
beamgen/tank/operator.py (doubling the points while the margin is not positive) and the
Passivity section of docs/coupled_model.md.
Run: python studies/passivity_margin.py
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from beamgen.parameters import TankParameters  # noqa: E402
from beamgen.tank.operator import Operator, Resolution  # noqa: E402

CUTOFFS = (200, 1000, 1537, 2000, 3000, 4000, 5000)
POINTS = (64, 128, 256, 512)
FLUIDS = {"oil (the paper's)": TankParameters(), "water": TankParameters(viscosity=1e-3, rho_fluid=1000.0)}


def parts(operator: Operator) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Per block, the steady sum's Galerkin matrix (with the images) and the tail: their
    difference is the first n_max terms by the product rules."""
    size = operator.resolution.size
    tail = operator.steady_tail()
    out = {}
    for block in operator.blocks:
        rows = slice(0, size) if block[0] == "x" else slice(size, 2 * size)
        cols = slice(0, size) if block[1] == "x" else slice(size, 2 * size)
        summed = (operator._steady[block] + operator._image[block]).real
        out[block] = (summed, tail[rows, cols])
    return out


def main() -> None:
    for name, parameters in FLUIDS.items():
        print(f"\n{name}: passivity margin by n_max (rows) and quadrature points (columns)")
        print("n_max  " + "".join(f"{p:>12d}" for p in POINTS))
        for n_max in CUTOFFS:
            margins = [Operator(parameters, Resolution(12, p, n_max)).passivity_margin() for p in POINTS]
            print(f"{n_max:5d}  " + "".join(f"{m:12.2e}" for m in margins))
    water = FLUIDS["water"]
    coarse, fine = (parts(Operator(water, Resolution(12, p, 5000))) for p in (64, 512))
    print("\nwater, n_max 5000, 64 against 512 points, change over the tail's largest entry:")
    for block in coarse:
        (sum_64, tail_64), (sum_512, tail_512) = coarse[block], fine[block]
        scale = np.abs(tail_512).max()
        if scale == 0:
            continue
        terms_64, terms_512 = sum_64 - tail_64, sum_512 - tail_512
        print(f"  {block}: steady sum {np.abs(sum_64 - sum_512).max() / scale:.2e}, "
              f"first terms {np.abs(terms_64 - terms_512).max() / scale:.2e}")


if __name__ == "__main__":
    main()
