"""Does the coupled tank model agree with the FEM away from the paper's symmetric case?

Question: off centre (all four force blocks coupled, no family split) and in a tank of other
proportions, do the coupled model's lowest modes agree with the FEM (beam as a cut) as they do
for Table 1, and does the FEM's own mesh change say how far the FEM is from converged?

Method: for each case, beamgen.solve(model="tank", modes=8) at the default resolution
(certified), and the FEM's 8 lowest at 32 and 64 cells across (certified counts off, to keep
it short: the FEM here is the reference, not the subject). Prints each mode's decay rate (or
omega) and the relative differences.

Cost: about 5 minutes on one core, most of it the FEM at 64 cells.
Backs: the off-centre and tank-size rows of docs/coupled_model.md. Run:
python studies/coupled_geometries.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from beamgen.fem.eigen import solve_fem  # noqa: E402
from beamgen.parameters import TankParameters  # noqa: E402
from beamgen.spectrum import solve  # noqa: E402

CASES = {
    "off centre, x0 = 7.1 mm": TankParameters(position=0.0071),
    "wider and deeper tank, 30 x 25 mm, x0 = 12 mm": TankParameters(tank_width=0.03, tank_depth=0.025,
                                                                    position=0.012),
}
MODES = 8
ORDER = 1.75


def relative(a: complex, b: complex) -> float:
    """a/b - 1, signed for two decay rates (both on the imaginary axis), else its modulus."""
    return a.imag / b.imag - 1 if a.real == b.real == 0 else abs(a / b - 1)


def main() -> None:
    for name, parameters in CASES.items():
        start = time.perf_counter()
        coupled = solve(parameters, model="tank", modes=MODES)
        t_coupled = time.perf_counter() - start
        fem = {}
        for resolution in (32, 64):
            start = time.perf_counter()
            fem[resolution] = solve_fem(parameters, MODES, resolution, count=False).modes
            fem[f"t{resolution}"] = time.perf_counter() - start
        print(f"\n{name}: coupled {t_coupled:.0f} s (complete {coupled.complete}), FEM 32 {fem['t32']:.0f} s, "
              f"FEM 64 {fem['t64']:.0f} s")
        print("| mode | coupled omega (rad/s) | FEM 64 | FEM extrapolated | coupled / FEM 64 - 1 "
              "| coupled / extrapolated - 1 | FEM 32 / FEM 64 - 1 |")
        print("|---|---|---|---|---|---|---|")
        worst = [0.0, 0.0]
        for k, (c, f64, f32) in enumerate(zip(coupled.modes, fem[64], fem[32]), start=1):
            a, b, d = c.omega, f64.omega, f32.omega
            # Richardson at the order the cut-mesh FEM shows for Table 1 (1.4-2.3, docs/fem_convergence.md)
            e = b + (b - d) / (2**ORDER - 1)
            worst = [max(worst[0], abs(a / b - 1)), max(worst[1], abs(a / e - 1))]
            print(f"| {k} | {a.real:.4f}{a.imag:+.4f}j | {b.real:.4f}{b.imag:+.4f}j | {e.real:.4f}{e.imag:+.4f}j "
                  f"| {relative(a, b):+.1e} | {relative(a, e):+.1e} | {relative(d, b):+.1e} |")
        print(f"largest |coupled / FEM 64 - 1| {worst[0]:.1e}, |coupled / extrapolated - 1| {worst[1]:.1e}")

if __name__ == "__main__":
    main()
