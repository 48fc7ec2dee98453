"""Is the coupled tank model's flow the FEM's, away from the beam?

Question: for the four lowest modes of the paper's case, how far is the velocity of
beamgen.tank.flow from the FEM's (beam as a cut) at 32 and 64 cells, and does the difference
fall as the FEM's mesh is refined (then it is mostly the FEM's error)? And how large would it
be without the tank's reflections (the bottom and the surface): the size of what the check
can see.

Method: the coupled model's four lowest modes (beamgen.tank.solver.lowest, default
resolution); for each, the FEM's mode by inverse iteration from the coupled omega
(beamgen.fem.eigen.inverse_iteration) and its velocity at 56 points of a 9 x 7 grid at least
2 mm from the beam's line (beamgen.fem.fields.velocity_at); the relative difference
|a v_coupled - v_fem|/|v_fem| with the one complex factor a that minimises it. The last rows
drop the reflections (field_basis_* set to zero) for modes 1 and 2.

Cost: about a minute on one core. Backs: the table of "The flow" in docs/coupled_model.md and
the 1% bound of tests/test_tank_flow.py.
Run: python studies/coupled_flow.py
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from beamgen.fem.eigen import inverse_iteration  # noqa: E402
from beamgen.fem.fields import velocity_at  # noqa: E402
from beamgen.fem.model import assemble  # noqa: E402
from beamgen.parameters import TankParameters  # noqa: E402
from beamgen.tank.flow import flow  # noqa: E402
from beamgen.tank.operator import Operator  # noqa: E402
from beamgen.tank.solver import lowest  # noqa: E402


def difference(operator: Operator, pencil, omega: complex, x, y, points) -> float:
    reference = inverse_iteration(pencil, 1j * omega)
    ours = flow(operator, omega, x, y)
    mine = np.concatenate([ours.vx.ravel(), ours.vy.ravel()])
    theirs = np.concatenate(velocity_at(pencil, reference, points))
    factor = np.vdot(mine, theirs) / np.vdot(mine, mine)
    return float(np.linalg.norm(factor * mine - theirs) / np.linalg.norm(theirs))


def main() -> None:
    p = TankParameters()
    operator = Operator(p)
    omegas = [m.omega for m in lowest(p, 4, operator=operator).modes]
    x = np.linspace(0.001, p.tank_width - 0.001, 9)
    x = x[np.abs(x - p.position) >= 0.002]
    y = np.linspace(0.001, p.tank_depth - 0.001, 7)
    points = np.vstack([a.ravel() for a in np.meshgrid(x, y)])
    pencils = {cells: assemble(p, cells) for cells in (32, 64)}
    print("| mode | omega (rad/s) | FEM 32 cells | FEM 64 cells |")
    print("|---|---|---|---|")
    for k, omega in enumerate(omegas, start=1):
        cells = " | ".join(f"{difference(operator, pencils[c], omega, x, y, points):.1e}" for c in (32, 64))
        print(f"| {k} | {omega:.4f} | {cells} |")
    module = operator.module
    for name in ("field_basis_x", "field_basis_y"):
        original = getattr(module, name)
        setattr(module, name, lambda *a, _f=original, **k: 0 * _f(*a, **k))
    for k, omega in enumerate(omegas[:2], start=1):
        print(f"without the reflections, mode {k}, FEM 32 cells: "
              f"{difference(operator, pencils[32], omega, x, y, points):.2f}")


if __name__ == "__main__":
    main()
