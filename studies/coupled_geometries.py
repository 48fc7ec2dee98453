"""Does the coupled tank model agree with the FEM away from the paper's symmetric case?

Question: off centre (all four force blocks coupled, no family split) and in a tank of other
proportions, do the coupled model's lowest modes agree with the FEM (beam as a cut) as they do
for Table 1, and does the FEM's own mesh change say how far the FEM is from converged?

Method: for each case, beamgen.solve(model="tank", modes=8) at the default resolution
(certified), and the FEM's 8 lowest at 32, 64 and 128 cells across (certified counts off, to
keep it short: the FEM here is the reference, not the subject), extrapolated by Richardson at
the order each mode shows over the three levels. Prints each mode's decay rate (or omega),
that order and the relative differences.

Cost: about a minute on one core, most of it the FEM at 128 cells.
Backs: the off-centre and tank-size rows of docs/coupled_model.md. Run:
python studies/coupled_geometries.py
"""

from __future__ import annotations

import math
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
LEVELS = (32, 64, 128)  # FEM cells across the tank


def relative(a: complex, b: complex) -> float:
    """a/b - 1, signed for two decay rates (both on the imaginary axis), else its modulus."""
    return a.imag / b.imag - 1 if a.real == b.real == 0 else abs(a / b - 1)


def observed_order(coarse: complex, middle: complex, fine: complex) -> float:
    """p with |coarse - middle| / |middle - fine| = 2^p (each level twice the cells)."""
    return math.log2(abs(coarse - middle) / abs(middle - fine))


def main() -> None:
    for name, parameters in CASES.items():
        start = time.perf_counter()
        coupled = solve(parameters, model="tank", modes=MODES)
        t_coupled = time.perf_counter() - start
        fem, seconds = {}, {}
        for resolution in LEVELS:
            start = time.perf_counter()
            fem[resolution] = [m.omega for m in solve_fem(parameters, MODES, resolution, count=False).modes]
            seconds[resolution] = time.perf_counter() - start
        print(f"\n{name}: coupled {t_coupled:.0f} s (complete {coupled.complete}), "
              + ", ".join(f"FEM {r} {seconds[r]:.0f} s" for r in LEVELS))
        print("| mode | coupled omega (rad/s) | FEM 128 | FEM order | FEM extrapolated | coupled / FEM 128 - 1 "
              "| coupled / extrapolated - 1 | FEM 64 / FEM 128 - 1 |")
        print("|---|---|---|---|---|---|---|---|")
        worst = [0.0, 0.0]
        for k, (c, f32, f64, f128) in enumerate(zip(coupled.modes, *(fem[r] for r in LEVELS)), start=1):
            a = c.omega
            order = observed_order(f32, f64, f128)
            e = f128 + (f128 - f64) / (2**order - 1)
            worst = [max(worst[0], abs(a / f128 - 1)), max(worst[1], abs(a / e - 1))]
            print(f"| {k} | {a.real:.4f}{a.imag:+.4f}j | {f128.real:.4f}{f128.imag:+.4f}j | {order:.2f} "
                  f"| {e.real:.4f}{e.imag:+.4f}j | {relative(a, f128):+.1e} | {relative(a, e):+.1e} "
                  f"| {relative(f64, f128):+.1e} |")
        print(f"largest |coupled / FEM 128 - 1| {worst[0]:.1e}, |coupled / extrapolated - 1| {worst[1]:.1e}")


if __name__ == "__main__":
    main()
