"""Evidence for the default index range of the tank model's search (solver.default_n_max,
beamgen.index_range).

    python studies/n_max_study.py [CASE ...] [--scan N] [--tail [--upto N]] [--loaded] [--slopes]
                                  [--margins] [--crossing]

For each CASE (names below; default: all) the default search runs (n = 1..default_n_max,
then on until three consecutive indices hold no root, then the tail counted). Then every
index up to three times the last one of the range is searched again, box by box, and the
indices beyond the stop that hold a root are printed beside those the tail's count flagged.
Always printed first: the zeros of the surface-layer function B of
index_range in |w| < 0.98 for D from 0.5 to 1000 (r = 1 and at most one surface root).

--scan N also searches the 3 mm case's indices from 3 x its stop to N, one by one, and
compares its unloaded surface roots with those of the coupled search. --tail checks the
tail's batched count (solver.search_tail) for the beam at 7.1 and 6 mm, immersed 10.2 and
3 mm: every index beyond the stop up to N (--upto, default 400) is searched again one by one
and the indices holding roots are compared with those the batch flagged (about a minute
per case for N = 400). --loaded puts the beam
at c = cot(beta x0) from -10 to 10 at n = 20, 40, 80 for three immersions and prints the
roots with |omega| < 0.6 nu beta^2 (the roots of loaded indices that the default range does
not bound; some minutes). --slopes measures, for four immersions, the smallest
|omega|/(c nu beta^2) of the purely damped roots of loaded indices (n = 10..100, c = 0.01..1),
the basis of index_range.NEAR_NODE_FACTOR, and their smallest |omega|/(nu beta^2) for
c = 1..100, the basis of index_range.LOADED_FRACTION (both: what the indices beyond the
counted tail rest on); in the paper's oil and in glycerol
(about 20 minutes). --margins counts (by the tail's screen) the region of R = 50 and
200 rad/s at n = 400, 800, 1600 and 3200, where the margins beyond the counted tail are
used, for c from the near-node bound to 100
and infinite, for the four immersions (margin_check; under a minute); --crossing follows the
damped root of n = 400 through omega = 0 as c falls (about 4 minutes). Not part of `make test` or
`make bench`.
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from beamgen import TankParameters  # noqa: E402
from beamgen.index_range import INDEX_CAP, NEAR_NODE_FACTOR, surface_rates  # noqa: E402
from beamgen.roots import Box  # noqa: E402
from beamgen.solver import default_n_max, excluded_corner, region_boxes, screen, search, search_box  # noqa: E402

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
    return [m.omega for box in region_boxes(parameters, radius) for m in search_box(parameters, box, n)[0]]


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


def loaded_branches(immersion: float) -> None:
    """The roots with |omega| < 0.6 nu beta^2 of indices n = 20, 40, 80 with the beam placed
    at c = cot(beta x0), for c from -10 to 10 (in units of nu beta^2)."""
    base = TankParameters(immersion=immersion)
    nu = base.viscosity / base.rho_fluid
    s0 = excluded_corner(base)
    for n in (20, 40, 80):
        beta = n * math.pi / base.tank_width
        scale = nu * beta**2
        for c in (1e-3, 1e-2, 3e-2, 0.1, 0.3, 1.0, 3.0, 10.0, -1e-3, -1e-2, -3e-2, -0.1, -0.3, -1.0, -3.0, -10.0):
            parameters = replace(base, position=math.atan2(1, c) / beta)
            low = max(s0 / scale, 3e-4)
            modes = search_box(parameters, Box(-0.01 * scale, 0.6 * scale, low * scale, 0.6 * scale), n)[0]
            roots = ", ".join(f"{m.omega.real / scale:.3g}{m.omega.imag / scale:+.3g}j" for m in modes) or "none"
            print(f"immersion {immersion:g} m, n = {n}, c = {c:+g}: roots / (nu beta^2) with Im >= {low:.2g}: {roots}",
                  flush=True)


def _at_cot(base: TankParameters, n: int, c: float) -> TankParameters:
    """``base`` with the beam placed where cot(beta_n x0) = c (c infinite: sin(beta_n x0) = 0)."""
    return replace(base, position=(math.atan2(1, c) if math.isfinite(c) else math.pi) / (n * math.pi / base.tank_width))


FAR_INDICES = (400, 800, 1600, 3200)  # where the margins beyond the counted tail are used


def surface_root_slopes(immersion: float, fluid: dict[str, float]) -> None:
    """For n = 10..100 with the beam placed at c = cot(beta x0): the smallest |omega|/(c nu beta^2)
    of a loaded index's purely damped roots for c = 0.01..1 (the near-node factor needs its
    inverse, index_range.NEAR_NODE_FACTOR), and the smallest |omega|/(nu beta^2) for c = 1..100
    (the tail's end needs it, index_range.LOADED_FRACTION)."""
    base = TankParameters(immersion=immersion, **fluid)
    nu = base.viscosity / base.rho_fluid
    s0 = excluded_corner(base)
    slope, rate = (math.inf, 0, 0.0), (math.inf, 0, 0.0)
    for n in range(10, 101, 5):
        beta = n * math.pi / base.tank_width
        scale = nu * beta**2
        for c in (0.01, 0.03, 0.1, 0.2, 0.3, 0.5, 1.0, 2.0, 5.0, 10.0, 100.0):
            parameters = _at_cot(base, n, c)
            low = max(s0, 3e-4 * scale)
            modes = search_box(parameters, Box(-0.01 * low, 0.01 * low, low, 0.6 * scale), n)[0]
            for m in modes:
                if c <= 1:
                    slope = min(slope, (abs(m.omega) / (c * scale), n, c))
                if c >= 1:
                    rate = min(rate, (abs(m.omega) / scale, n, c))
    print(f"{fluid or 'paper fluid'}, immersion {immersion:g} m, n = 10..100: smallest |omega|/(c nu beta^2) "
          "of a purely damped root "
          f"{slope[0]:.3g} (n = {slope[1]}, c = {slope[2]:g}; c = 0.01..1), smallest |omega|/(nu beta^2) "
          f"{rate[0]:.3g} (n = {rate[1]}, c = {rate[2]:g}; c = 1..100)", flush=True)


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
            parameters = _at_cot(base, n, c)
            boxes = region_boxes(parameters, radius)
            if screen(parameters, boxes, [n]):
                roots = [m.omega for box in boxes for m in search_box(parameters, box, n)[0]]
                beyond.append(f"n = {n}, c = {c:.3g}: {roots or 'count not zero, no root found'}")
    print(f"immersion {immersion:g} m, R = {radius:g}: {cases} (n, c) at or beyond the near-node bound, flagged: "
          f"{beyond or 'none'} [{time.perf_counter() - start:.0f} s]", flush=True)


def crossing() -> None:
    """How the purely damped root of a loaded index reaches omega = 0 as c falls, at n = 400
    (immersed 10.2 mm): the roots in |Re|, |Im| <= 500 rad/s for c = 4e-5..6e-5."""
    base = TankParameters()
    for c in np.linspace(4e-5, 6e-5, 11):
        parameters = _at_cot(base, 400, c)
        roots = search_box(parameters, Box(-500, 500, -500, 500), 400)[0]
        print(f"n = 400, c = {c:.3g}: " + ", ".join(f"{m.omega:.5g}" for m in roots), flush=True)


TAIL_CASES = ((TankParameters(position=0.0071), 50.0), (TankParameters(position=0.0071), 100.0),
                   (TankParameters(position=0.006), 100.0),
                   (TankParameters(immersion=0.003, position=0.0071), 50.0),
                   (TankParameters(immersion=0.003, position=0.0071), 200.0))


def tail_check(parameters: TankParameters, radius: float, upto: int) -> None:
    """Search every index beyond the stop up to ``upto`` one by one, against the tail's batch."""
    start = time.perf_counter()
    spectrum = search(parameters, radius)
    batch = time.perf_counter() - start
    held = {n: r for n in range(spectrum.n_max + 1, upto + 1) if (r := roots_of_index(parameters, radius, n))}
    flagged = [n for n in spectrum.tail_searched if n <= upto]
    verdict = "agree" if sorted(held) == flagged else f"DISAGREE (flagged {flagged})"
    print(f"immersion {parameters.immersion:g} m, position {parameters.position:g} m, R = {radius:g}: stop n = "
          f"{spectrum.n_max}, tail counted to {spectrum.screened_to} (search {batch:.1f} s); one by one to {upto}: "
          f"roots in {held or 'none'}: {verdict} [{time.perf_counter() - start:.0f} s]", flush=True)


def main(argv: list[str]) -> int:
    scan = None
    loaded, tail, slopes = "--loaded" in argv, "--tail" in argv, "--slopes" in argv
    margins, crossings = "--margins" in argv, "--crossing" in argv
    argv = [a for a in argv if a not in ("--loaded", "--tail", "--slopes", "--margins", "--crossing")]
    upto = INDEX_CAP
    if "--upto" in argv:
        at = argv.index("--upto")
        upto = int(argv[at + 1])
        argv = argv[:at] + argv[at + 2:]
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
    if tail:
        for parameters, radius in TAIL_CASES:
            tail_check(parameters, radius, upto)
    if loaded:
        for immersion in (0.003, 0.0102, 0.018):
            loaded_branches(immersion)
    if slopes:
        for fluid in ({}, {"viscosity": 1.0, "rho_fluid": 1260.0}):  # the paper's oil, glycerol
            for immersion in (0.003, 0.006, 0.0102, 0.018):
                surface_root_slopes(immersion, fluid)
    if margins:
        for immersion in (0.003, 0.006, 0.0102, 0.018):
            for radius in (50.0, 200.0):
                margin_check(immersion, radius)
    if crossings:
        crossing()
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
