"""Evidence for the default index range of the tank model's search (solver.default_n_max).

For each case the default search runs (n = 1..default_n_max, then on until three
consecutive indices hold no root). Then every index up to three times the last one searched
is searched again, box by box, and the indices beyond the stop that hold a root are printed.

    python benchmarks/n_max_study.py [CASE ...] [--scan N]

CASE is one of the names below (default: all). --scan N also searches the 3 mm case's
indices from 3 x its stop to N, one by one, and prints those holding roots, and prints where
the quasi-static coefficient G of its unloaded fluid factor changes sign for continuous
n in [1, N]: M9[8, 8] ~ G(beta) eps^2 as eps = omega/(j nu beta^2) -> 0, evaluated by the
mpmath twin at eps = 1e-6 with the beam put on the node line of each n (x0 = L/(2n)). Not
part of `make test` or `make bench` (about 4 minutes for all cases on 2 cores).
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import replace
from pathlib import Path

import mpmath
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from beamgen import TankParameters  # noqa: E402
from beamgen.generated_modules import load  # noqa: E402
from beamgen.roots import Box  # noqa: E402
from beamgen.solver import default_n_max, excluded_corner, search, search_box  # noqa: E402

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
    s0 = excluded_corner(parameters, radius)
    boxes = [Box(s0, radius, -s0 / 100, radius), Box(-s0 / 100, s0, s0, radius)]
    return [m.omega for box in boxes for m in search_box(parameters, box, n)[0]]


def study(name: str) -> int:
    """Print the case's stop and the indices beyond it that hold roots; return the stop."""
    parameters, radius = CASES[name]
    start = time.perf_counter()
    spectrum = search(parameters, radius)
    stop = spectrum.n_max
    beyond = {n: roots_of_index(parameters, radius, n) for n in range(stop + 1, 3 * stop + 1)}
    held = {n: r for n, r in beyond.items() if r}
    nu = parameters.viscosity / parameters.rho_fluid
    listed = "; ".join(
        f"n = {n}: " + ", ".join(f"{w:.4g} ({abs(w) / (nu * (n * math.pi / parameters.tank_width) ** 2):.2g} nu beta^2)"
                                 for w in r) for n, r in held.items()) or "none"
    print(f"{name}: R = {radius:g} rad/s, default n_max {default_n_max(parameters, radius)}, stopped at n = {stop} "
          f"({spectrum.counted} roots); roots in n = {stop + 1}..{3 * stop}: {listed} "
          f"[{time.perf_counter() - start:.0f} s]", flush=True)
    return stop


def quasi_static_sign_changes(parameters: TankParameters, last: float, step: float = 0.1) -> list[float]:
    """Continuous n in [1, last] after which G of the unloaded fluid factor changes sign
    within ``step``."""
    twin, nu, L = load("tank_mp"), parameters.viscosity / parameters.rho_fluid, parameters.tank_width
    ns = np.arange(1.0, last + step / 2, step)
    signs = []
    for n in ns:
        omega = mpmath.mpc(0, 1e-6 * nu * (n * math.pi / L) ** 2)
        with mpmath.workdps(60):
            row = twin.augmented_matrix(omega, mpmath.mpf(n), *replace(parameters, position=L / (2 * n)).as_arguments())
            signs.append(mpmath.sign(mpmath.re(row[8, 8])))
    return [round(float(ns[i]), 2) for i in range(len(ns) - 1) if signs[i] != signs[i + 1]]


def main(argv: list[str]) -> int:
    scan = None
    if "--scan" in argv:
        at = argv.index("--scan")
        scan = int(argv[at + 1])
        argv = argv[:at] + argv[at + 2:]
    names = argv or list(CASES)
    unknown = [n for n in names if n not in CASES]
    if unknown:
        print(f"unknown case {unknown[0]!r}; cases: {', '.join(CASES)}", file=sys.stderr)
        return 2
    stops = {name: study(name) for name in names}
    if scan is not None:
        parameters, radius = CASES["immersed-3mm"]
        first = 3 * stops.get("immersed-3mm", search(parameters, radius).n_max) + 1
        held = [n for n in range(first, scan + 1) if roots_of_index(parameters, radius, n)]
        print(f"immersed-3mm, n = {first}..{scan}: indices holding roots: {held or 'none'}")
        changes = quasi_static_sign_changes(parameters, scan)
        print(f"immersed-3mm: G changes sign within 0.1 after n = {changes or 'nowhere'} (continuous n in [1, {scan}])")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
