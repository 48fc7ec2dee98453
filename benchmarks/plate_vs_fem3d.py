"""The plate model against the 3-D FEM, side by side, for beam mode 1 of the paper's beam in the cube
tank. Run: python benchmarks/plate_vs_fem3d.py [--order4] (one BLAS thread, as make test).

- The FEM: inverse iteration near 295+60j in the beam's class, without its count (its fastest
  path), at order 3 (about 1e-3 from its finest mesh) and, with --order4, at order 4 (2.9e-5 from
  it, 6 GB).
- The plate model: Newton from the same guess, the operator built (its uncertified path), and the
  certified search of the mode's box, without and with its error estimate (the FEM's run has
  neither a count nor an estimate), each at a coarse resolution whose error is about the FEM's at
  order 3 and at the default. The searches after the Newton run take its operator's fluid-free
  parts (the series tail and the grid's tables, kept by beamgen.plate.operator); one coarse
  search builds them again.

Every accuracy is the distance to the FEM's finest mesh (docs/three_d.md, 295.050+60.259j); the
two models differ by 2.8e-4 at their finest.
"""

from __future__ import annotations

import sys
import time
from dataclasses import replace

from beamgen.fem3d.solve import solve_fem3d
from beamgen.parameters import TankParameters
from beamgen.plate import operator as operator_module
from beamgen.plate.operator import Operator, Resolution
from beamgen.plate.solver import beam_boxes, newton, solve

CUBE = replace(TankParameters(), tank_length=TankParameters().tank_width)
FINEST = 295.050 + 60.259j  # the FEM's finest mesh (order 4, 12 across, 5 levels; docs/three_d.md)
GUESS = 295 + 60j
COARSE = Resolution(size=6, width_size=2, n_max=40, m_max=20)


def timed(run) -> tuple[complex, float]:
    start = time.perf_counter()
    omega = run()
    return omega, time.perf_counter() - start


def fem3d(order: int) -> complex:
    result = solve_fem3d(CUBE, 1, 8, order, 4, GUESS, count=False, symmetries=("beam",), estimate=False)
    return result.modes[0].omega


def plate_newton(resolution: Resolution) -> complex:
    return newton(Operator(CUBE, resolution), GUESS)


def plate_certified(resolution: Resolution, estimate: bool = True, cold: bool = False) -> complex:
    """The certified search; after the Newton run, whose operator's fluid-free parts are kept
    for it, or with ``cold`` without them, as for a geometry met first."""
    if cold:
        operator_module._TAILS.clear()
    solution = solve(CUBE, 1, resolution, cover=False, estimate=estimate)
    assert solution.certificate_complete
    return solution.modes[0].omega


def main(order4: bool) -> None:
    rows = [("fem3d order 3, no count", lambda: fem3d(3))]
    if order4:
        rows.append(("fem3d order 4, no count", lambda: fem3d(4)))
    rows += [("plate coarse (6 x 2, n 40, m 20), Newton", lambda: plate_newton(COARSE)),
             ("plate coarse, certified", lambda: plate_certified(COARSE, estimate=False)),
             ("plate coarse, certified, its fluid-free parts built again",
              lambda: plate_certified(COARSE, False, True)),
             ("plate coarse, certified with its estimate", lambda: plate_certified(COARSE)),
             ("plate default, Newton", lambda: plate_newton(Resolution())),
             ("plate default, certified with its estimate", lambda: plate_certified(Resolution()))]
    results = [(name, *timed(run)) for name, run in rows]
    base = results[0][2]
    print(f"beam mode 1 in the cube tank; box {beam_boxes(CUBE, 1)[0]}; ratios against {results[0][0]}")
    for name, omega, seconds in results:
        print(f"  {name:58s} {omega:.4f}  from the FEM's finest {abs(omega / FINEST - 1):.1e}  "
              f"{seconds:6.1f} s  ratio {seconds / base:.3f}")


if __name__ == "__main__":
    main("--order4" in sys.argv[1:])
