"""Does the coupled tank model's first beam mode tend to the cantilever in vacuo as the
immersion goes to zero, and how fast?

Question: as the wetted length l_w falls from 1 mm to 1 um (the paper's is 10.2 mm), does beam mode 1
of the coupled model approach the in-vacuo omega_1 = (1.8751/l)^2 sqrt(EI/m), and at what rate
in l_w? In a 2-D Stokes flow the force on a small body falls only like 1/log(1/(|k| l_w))
(Stokes' paradox, the oscillating form), so no power of l_w is expected: if the distance d
goes like A/log(B/l_w), then 1/d is linear in log(1/l_w).

Method: beamgen.tank.solver.solve at the default resolution on a box around omega_1 (certified),
for each immersion; prints the mode, its relative distance from omega_1 and the local rate
d log|omega - omega_1| / d log l_w. At immersion = 0 itself the model gives omega_1 exactly
(beamgen.tank.dry). The last
column is the slope of 1/d against log(1/l_w) between neighbouring rows, and the last line its
leading-order limit: the wetted segment at the tip (where the mode, normalised to int psi^2 = l,
is psi(l) = 2) and its image across the surface carry the force Z u' with Z = 2 pi mu/log(1/(k l_w))
(the 2-D oscillating Stokes drag of a small body, Stokes 1851), so that
omega - omega_1 = j Z psi(l)^2/(2 m l) and the slope is m l omega_1/(4 pi mu).

Cost: a few seconds. Backs: the immersion -> 0 row of docs/coupled_model.md.
Run: python studies/coupled_shallow.py
"""

from __future__ import annotations

import math
import sys
from dataclasses import replace
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from beamgen.cantilever import angular_frequency  # noqa: E402
from beamgen.parameters import TankParameters  # noqa: E402
from beamgen.roots import Box  # noqa: E402
from beamgen.tank.solver import solve  # noqa: E402

IMMERSIONS = (0.001, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6)


def main() -> None:
    p = TankParameters()
    vacuum = angular_frequency(1, p.E, p.width, p.thickness, p.rho_beam, p.length)
    print(f"in vacuo omega_1 = {vacuum:.6f} rad/s")
    print("| immersion (m) | beam mode 1 (rad/s) | certified | d = abs(omega / omega_1 - 1) | local power "
          "of l_w | slope of 1/d in log(1/l_w) |")
    print("|---|---|---|---|---|---|")
    last = None
    for immersion in IMMERSIONS:
        q = replace(p, immersion=immersion)
        found = solve(q, Box(0.8 * vacuum, 1.2 * vacuum, -0.05 * vacuum, 0.3 * vacuum))
        beam = [m for m in found.modes if m.omega.real > 0]
        if len(beam) != 1:
            print(f"| {immersion:g} | {len(beam)} modes in the box | {found.certificate.complete} | | |")
            continue
        omega = beam[0].omega
        distance = abs(omega / vacuum - 1)
        rate = slope = ""
        if last is not None:
            rate = f"{math.log(distance / last[1]) / math.log(immersion / last[0]):.2f}"
            slope = f"{(1 / distance - 1 / last[1]) / math.log(last[0] / immersion):.1f}"
        print(f"| {immersion:g} | {omega.real:.6f}{omega.imag:+.6f}j | {found.certificate.complete} | {distance:.2e} "
              f"| {rate} | {slope} |")
        last = (immersion, distance)
    mass = p.rho_beam * p.thickness
    print(f"leading-order slope m l omega_1/(4 pi mu) = {mass * p.length * vacuum / (4 * math.pi * p.viscosity):.2f}")


if __name__ == "__main__":
    main()
