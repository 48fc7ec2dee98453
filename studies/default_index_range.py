"""Does the default index range of the tank search hold every root? (solver.default_n_max,
index_range.regular_n_max and surface_n_max, solver.EMPTY_INDICES_TO_STOP.)

    python studies/default_index_range.py [CASE ...] [--scan N]

First the zeros of the surface-layer function B of index_range in |w| < 0.98 for D from 0.5
to 1000 (the basis of the regular index's factor 0.4: none but omega = 0 and at most one
surface root). Then for each CASE (index_cases.CASES; default: all) the default search runs,
and every index up to three times its stop is searched again, box by box: the indices beyond
the stop that hold a root are printed beside those the tail's count flagged. --scan N also
searches the 3 mm case's indices from 3 x its stop to N, and compares its unloaded surface
roots (index_range.surface_rates) with the coupled search's. About 40 s with --scan 200.
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from index_cases import CASES, roots_of_index  # noqa: E402

from beamgen import TankParameters  # noqa: E402
from beamgen.paper.index_range import surface_rates  # noqa: E402
from beamgen.paper.solver import default_n_max, excluded_corner, search  # noqa: E402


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
          f"({spectrum.counted} roots, tail to n = {spectrum.screened_to} flagged {list(spectrum.tail_searched)}); "
          f"roots in n = {stop + 1}..{3 * stop}: {listed} [{time.perf_counter() - start:.0f} s]", flush=True)
    return stop


DEPTHS = (0.5, 1, 2, 3, 5, 8, 12, 20, 40, 80, 160, 320, 1000)


def surface_layer_zero_counts(radius: float = 0.98, points: int = 40000) -> dict[float, int]:
    """Zeros of B(r; D) of index_range in |w| < radius (r = sqrt(1 + j w)), for each D in
    DEPTHS, by the winding of B along the circle |w| = radius (B is analytic inside)."""
    r = np.sqrt(1 + 1j * radius * np.exp(2j * np.pi * np.linspace(0.0, 1.0, points)))
    counts = {}
    for D in DEPTHS:
        phase = np.unwrap(np.angle(-(r - 1) ** 2 - 2 * r * np.exp(-D) + (1 + r**2) * np.exp(-r * D)))
        counts[D] = int(round((phase[-1] - phase[0]) / (2 * np.pi)))
    return counts


def surface_roots_against_search(parameters: TankParameters, radius: float, indices: range) -> str:
    """Each index's unloaded surface rate beside the purely damped roots its search finds."""
    lines = []
    for n in indices:
        predicted = surface_rates(parameters, n, excluded_corner(parameters), radius)
        found = [w.imag for w in roots_of_index(parameters, radius, n) if w.real == 0]
        if predicted or found:
            lines.append(f"n = {n}: " + ", ".join(f"{s:.4f}" for s in predicted) + " predicted; "
                         + (", ".join(f"{s:.4f}" for s in found) or "none") + " found")
    return "; ".join(lines) or "none"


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
    print(f"zeros of B in |w| < 0.98, by D: {surface_layer_zero_counts()}", flush=True)
    stops = {name: study(name) for name in names}
    if scan is not None:
        parameters, radius = CASES["immersed-3mm"]
        first = 3 * stops.get("immersed-3mm", search(parameters, radius).n_max) + 1
        held = [n for n in range(first, scan + 1) if roots_of_index(parameters, radius, n)]
        print(f"immersed-3mm, n = {first}..{scan}: indices holding roots: {held or 'none'}")
        print(f"immersed-3mm, surface roots (rad/s): {surface_roots_against_search(parameters, radius, range(1, 25))}")
        shifted = replace(parameters, position=0.0071)
        print(f"immersed-3mm, beam at 7.1 mm (loaded), surface roots (rad/s): "
              f"{surface_roots_against_search(shifted, radius, range(1, 25))}")
    return 0

if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
