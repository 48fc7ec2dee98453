"""The 3-D plate model (beamgen.plate) against the 3-D FEM and the 2-D models. Findings: docs/plate.md.

    python studies/plate.py limit     # the 2-D limit (tank_length = width) against the 2-D coupled model
    python studies/plate.py cube      # the cube tank: convergence in each resolution parameter, cost
    python studies/plate.py map       # docs/three_d.csv's cases (tank_length, immersion) against fem3d
    python studies/plate.py offcentre FILE [--fem ORDER [--modes 1,2]] # the plate off centre in z or x, against
                                      # fem3d's whole tank (FILE: its runs; --fem: run it at ORDER first)
    python studies/plate.py immersion [--fem] # immersions 1/6 and 2/3 against fem3d at order 4
    python studies/plate.py open      # fully immersed plates in open fluid, against strip --hydro 3d and fem3d
    python studies/plate.py halfspace # the half-space (no bottom) as the limit of ever deeper bottoms
    python studies/plate.py fluid     # the fluid's own modes: the 2-D limit's Table 1, the cube's against fem3d
    python studies/plate.py flow      # docs/plate_flow.png: beam mode 1's flow in the cube, in two planes

Times are wall seconds of one thread (OMP_NUM_THREADS=1) on a shared 2-core machine.
"""

from __future__ import annotations

import csv
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from beamgen.parameters import TankParameters
from beamgen.plate import reference
from beamgen.plate.operator import Operator, Resolution
from beamgen.plate.solver import lowest, newton, solve
from beamgen.roots import Box
from beamgen.tank.model import CoupledModel
from beamgen.tank.operator import Resolution as TankResolution

PAPER = TankParameters()
CUBE = replace(PAPER, tank_length=PAPER.tank_width)
DOCS = Path(__file__).resolve().parents[1] / "docs"
# the 3-D FEM's cube values (docs/three_d.md): beam modes on its finest mesh, fluid modes at orders 2-4
FEM_CUBE, FEM_FLUID, FLUID_BOXES = reference.BEAM_MODES, reference.FLUID_MODES, reference.FLUID_BOXES
GUESSES = (295 + 60j, 3249 + 121j)


def geometric_limit(values: tuple[float, float, float]) -> float:
    """The limit of a sequence whose differences shrink geometrically, from its last three terms."""
    first, second = values[1] - values[0], values[2] - values[1]
    return values[2] + second * (second / first) / (1 - second / first)


def quality(omega: complex) -> float:
    return omega.real / (2 * omega.imag)


def differences(omega: complex, other: complex) -> str:
    return f"{omega.real / other.real - 1:+.1e} in Re omega, {quality(omega) / quality(other) - 1:+.1e} in Q"


def study_limit() -> None:
    """tank_length = width: the plate spans the tank, and only m = 0 lives."""
    for width_size in (1, 3):
        operator = Operator(PAPER, Resolution(size=12, width_size=width_size, n_max=200))
        tank = CoupledModel(PAPER, TankResolution(12, 64, 200)).operator
        for guess in (237.6 + 27.3j, 3088.1 + 89.6j):
            mine, theirs = newton(operator, guess), newton(tank, guess)
            print(f"width functions {width_size}: plate {mine:.6f}, tank {theirs:.6f}, |relative| "
                  f"{abs(mine / theirs - 1):.1e}", flush=True)


def study_cube() -> None:
    """Each resolution parameter moved from a reference (12, 5, 240, 240), and the cost of a mode
    by Newton from a guess (the operator built, then its zero) at each."""
    reference = Resolution(size=12, width_size=5, n_max=240, m_max=240)
    variants = [reference] + [replace(reference, **{name: value}) for name, values in
                              (("size", (8, 10)), ("width_size", (3, 4)), ("n_max", (120,)), ("m_max", (60, 120, 180)))
                              for value in values]
    base = None
    for resolution in variants:
        start = time.perf_counter()
        operator = Operator(CUBE, resolution)
        modes = [newton(operator, guess) for guess in GUESSES]
        seconds = time.perf_counter() - start
        base = base or modes
        moves = ", ".join(f"mode {k}: {omega:.4f} (move {abs(omega / b - 1):.1e}; against the FEM "
                          f"{differences(omega, fem)})"
                          for k, (omega, b, fem) in enumerate(zip(modes, base, FEM_CUBE), 1))
        print(f"{resolution.size} x {resolution.width_size}, n_max {resolution.n_max}, m_max {resolution.m_max}: "
              f"{moves}; {seconds:.1f} s", flush=True)
    start = time.perf_counter()
    solution = solve(CUBE, 2)
    print(f"certified default solve, both beam modes with their error estimates: {time.perf_counter() - start:.1f} s; "
          + "; ".join(f"{m.omega:.4f} (estimate {m.error_estimate:.1e})" for m in solution.modes), flush=True)


def study_map() -> None:
    """docs/three_d.csv's cases (written by studies/three_d.py map, fem3d at order 3, about 1e-3
    from converged) with the plate model's default, certified."""
    rows = list(csv.DictReader((DOCS / "three_d.csv").open(encoding="utf-8")))
    deep = replace(CUBE, tank_depth=PAPER.length)
    for series, value in dict.fromkeys((r["series"], r["value"]) for r in rows):
        v = float(value)
        parameters = (replace(PAPER, tank_length=v * PAPER.width) if series == "tank_length"
                      else replace(deep, immersion=v * PAPER.length))
        start = time.perf_counter()
        solution = solve(parameters, 2, estimate=False)
        seconds = time.perf_counter() - start
        for row, mode in zip((r for r in rows if (r["series"], r["value"]) == (series, value)), solution.modes):
            fem = complex(float(row["fem3d_re"]), float(row["fem3d_im"]))
            tank = complex(float(row["tank_re"]), float(row["tank_im"]))
            print(f"{series} = {v:.3g}, beam mode {row['mode']}: plate {mode.omega:.3f}, fem3d {fem:.3f}: "
                  f"{differences(mode.omega, fem)}; tank {differences(tank, mode.omega)} from the plate; "
                  f"certified {solution.certificate_complete}; {seconds:.0f} s for both", flush=True)


def study_immersion(*flags: str) -> None:
    """Immersions 1/6 and 2/3 of the length (docs/three_d.csv's cube, fluid as deep as the beam is
    long): the plate model's default against fem3d at order 4 (docs/plate_immersion_fem3d.csv);
    with --fem, the FEM runs again first (inverse iteration from the order-3 values, no count;
    about 6 GB and 20-50 s a mode) and prints its rows."""
    from beamgen.fem3d.solve import solve_fem3d

    deep = replace(CUBE, tank_depth=PAPER.length)
    path = DOCS / "plate_immersion_fem3d.csv"
    rows = list(csv.DictReader(path.open(encoding="utf-8")))
    if "--fem" in flags:
        order3 = {(r["value"], r["mode"]): complex(float(r["fem3d_re"]), float(r["fem3d_im"]))
                  for r in csv.DictReader((DOCS / "three_d.csv").open(encoding="utf-8")) if r["series"] == "immersion"}
        for r in rows:
            start = time.perf_counter()
            parameters = replace(deep, immersion=float(r["immersion"]) * PAPER.length)
            mode = solve_fem3d(parameters, 1, 8, 4, 4, order3[(r["immersion"], r["mode"])], count=False,
                               symmetries=("beam",), estimate=False).modes[0].omega
            print(f"{r['immersion']},{r['mode']},4,{mode.real:.4f},{mode.imag:.4f},{time.perf_counter() - start:.0f}",
                  flush=True)
    for value in dict.fromkeys(r["immersion"] for r in rows):
        start = time.perf_counter()
        solution = solve(replace(deep, immersion=float(value) * PAPER.length), 2)
        seconds = time.perf_counter() - start
        for r in (r for r in rows if r["immersion"] == value):
            mode = solution.modes[int(r["mode"]) - 1]
            fem = complex(float(r["omega_re"]), float(r["omega_im"]))
            print(f"immersion {float(value):.3g}, beam mode {r['mode']}: plate {mode.omega:.4f} (estimate "
                  f"{mode.error_estimate:.1e}), fem3d order 4 {fem:.4f}: {differences(mode.omega, fem)}; plate "
                  f"certified {solution.certificate_complete}, {seconds:.0f} s for both", flush=True)


def _fem_offcentre(parameters: TankParameters, order: int, target: complex) -> dict:
    """fem3d's beam mode nearest ``target`` on the whole tank (8 elements across, 4 grading
    levels, inverse iteration, no count) at ``order``, with its cost: run in a process of its
    own, so that its peak memory is its own."""
    import resource

    from beamgen.fem3d.solve import solve_fem3d

    start = time.perf_counter()
    result = solve_fem3d(parameters, 1, 8, order, 4, target, count=False, estimate=False)
    (mode,) = result.modes
    seconds = time.perf_counter() - start
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1e6
    return {"order": order, "resolution": 8, "grading": 4, "unknowns": result.unknowns,
            "omega_re": f"{mode.omega.real:.6f}", "omega_im": f"{mode.omega.imag:.6f}",
            "q": f"{mode.omega.real / (2 * mode.omega.imag):.6f}", "seconds": f"{seconds:.1f}",
            "wall_s": f"{seconds:.1f}", "peak_gb": f"{peak:.3f}", "peak_rss_gb": f"{peak:.3f}"}


def study_offcentre(path: str = "offcentre.csv", *flags: str) -> None:
    """The plate off centre, in z or in x, against fem3d rows (z_position or position, order, mode,
    omega_re, omega_im; the column names the coordinate). With ``--fem ORDER`` (and ``--modes
    1,2``, default both), the FEM runs first at ORDER from each position's order-3 row (whole
    tank, inverse iteration, no count; at order 4 PARDISO keeps its factors out of core where
    they outgrow memory, beamgen.fem3d.pardiso), each in a process of its own, and its rows are
    appended to the file."""
    from concurrent.futures import ProcessPoolExecutor

    rows = list(csv.DictReader(open(path, encoding="utf-8")))
    name = "z_position" if "z_position" in rows[0] else "position"
    if "--fem" in flags:
        order = int(flags[flags.index("--fem") + 1])
        modes = flags[flags.index("--modes") + 1].split(",") if "--modes" in flags else ["1", "2"]
        fields = list(rows[0])
        for r in [r for r in rows if r["order"] == "3" and r["mode"] in modes]:
            parameters = replace(CUBE, **{name: float(r[name])})
            with ProcessPoolExecutor(max_workers=1) as own:
                run = own.submit(_fem_offcentre, parameters, order,
                                 complex(float(r["omega_re"]), float(r["omega_im"]))).result()
            new = {name: r[name], "mode": r["mode"], **run}
            with open(path, "a", encoding="utf-8", newline="") as out:
                csv.DictWriter(out, fields, extrasaction="ignore").writerow(new)
            print(f"{name} {r[name]}, beam mode {r['mode']}, order {order}: {run}", flush=True)
            rows.append(new)
    for value in sorted({r[name] for r in rows}):
        centred = abs(float(value) - CUBE.tank_width / 2) <= 1e-9
        parameters = CUBE if centred else replace(CUBE, **{name: float(value)})
        start = time.perf_counter()
        solution = solve(parameters, 2)
        seconds = time.perf_counter() - start
        for r in (r for r in rows if r[name] == value):
            mode = solution.modes[int(r["mode"]) - 1]
            fem = complex(float(r["omega_re"]), float(r["omega_im"]))
            print(f"{name} {value}, order {r['order']}, beam mode {r['mode']}: plate {mode.omega:.4f} (estimate "
                  f"{mode.error_estimate:.1e}), fem3d {fem:.4f}: {differences(mode.omega, fem)}; {seconds:.0f} s",
                  flush=True)


def strip_modes(parameters: TankParameters, hydro: str, count: int) -> list[complex]:
    from beamgen import solve as solve_any
    from beamgen.parameters import StripParameters

    strip = StripParameters(**{k: getattr(parameters, k) for k in ("E", "rho_beam", "width", "thickness", "length",
                                                                   "rho_fluid", "viscosity", "immersion")})
    return [m.omega for m in solve_any(strip, model="strip", modes=count, hydro=hydro, extrapolate=True).modes]


def continued_strip_modes(parameters: TankParameters, hydro: str, start: list[complex]) -> list[complex]:
    """strip's modes with Gamma continued to the complex omega of the mode, each from ``start``:
    "2d", Sader's function continued (beamgen.strip.hydrodynamic.continued) in place of
    Gamma(Re omega); "3d", Van Eysden & Sader's table at Re omega times the 2-D function's
    continued-to-real ratio there (an estimate: the table itself is known on the real axis only)."""
    from beamgen.parameters import StripParameters
    from beamgen.strip.hydrodynamic import continued, hydrodynamic_function
    from beamgen.strip.model import StripModel, fixed_point

    class Continued(StripModel):
        def gamma(self, omega, scale=1.0):
            p = self.parameters
            ratio = (continued(omega, p.rho_fluid, p.viscosity, p.width)
                     / hydrodynamic_function(np.abs(np.real(omega)), p.rho_fluid, p.viscosity, p.width))
            return ratio * super().gamma(omega, scale)

    strip = StripParameters(**{k: getattr(parameters, k) for k in ("E", "rho_beam", "width", "thickness", "length",
                                                                   "rho_fluid", "viscosity", "immersion")})
    return [fixed_point(Continued(strip, hydro, extrapolate=True), w)[0] for w in start]


def study_open() -> None:
    """Fully immersed plates (the clamp at the surface) in open fluid over a bottom 10 widths below
    the tip: the paper's beam (length/width 6.65) and two narrower ones (10, 20), beam modes 1-3,
    against strip --hydro 3d and 2d; the paper's also in fem3d's tank with walls 4 and 6 widths
    away (docs/three_d.md's open-fluid runs, order 3); and length/width 10 in water. Strip's 2-D
    Gamma also continued to each mode's complex omega (:func:`continued_strip_modes`)."""
    water = {"rho_fluid": 1000.0, "viscosity": 1e-3}
    for aspect, fluid in ((PAPER.length / PAPER.width, {}), (10.0, {}), (20.0, {}), (10.0, water)):
        width = PAPER.length / aspect
        parameters = replace(PAPER, width=width, immersion=PAPER.length, tank_depth=PAPER.length + 10 * width,
                             **fluid)
        start = time.perf_counter()
        solution = solve(parameters, 3, container="open")
        seconds = time.perf_counter() - start
        strips = {hydro: strip_modes(parameters, hydro, 3) for hydro in ("3d", "2d")}
        strips.update({f"{hydro} continued": continued_strip_modes(parameters, hydro, strips[hydro])
                       for hydro in ("3d", "2d")})
        for k, mode in enumerate(solution.modes, start=1):
            against = "; ".join(f"strip {hydro} {w[k - 1]:.2f}: {differences(w[k - 1], mode.omega)}"
                                for hydro, w in strips.items())
            print(f"length/width {aspect:.3g}{', water' if fluid else ''}, beam mode {k}: plate {mode.omega:.3f} "
                  f"(Q {quality(mode.omega):.4f}, "
                  f"estimate {mode.error_estimate:.1e}); {against}; certified {solution.certificate_complete}, "
                  f"{seconds:.0f} s", flush=True)
    for margin in (4.0, 6.0):
        side = 2 * margin * PAPER.width
        parameters = replace(PAPER, immersion=PAPER.length, tank_width=side, tank_length=side, position=side / 2,
                             tank_depth=PAPER.length + margin * PAPER.width)
        solution = solve(parameters, 2)
        print(f"the paper's beam, walls {margin:g} widths away (fem3d's tank): "
              + ", ".join(f"{m.omega:.3f} (Q {quality(m.omega):.4f})" for m in solution.modes), flush=True)


def study_halfspace() -> None:
    """The paper's beam fully immersed over ever deeper bottoms against the half-space (no
    bottom), beam mode 1 at 6 x 2 functions and n_max 40; the half-space's surface placed twice."""
    coarse = Resolution(size=6, width_size=2, n_max=40, m_max=20)

    def immersed(depth: float) -> TankParameters:
        return replace(PAPER, immersion=PAPER.length, tank_depth=PAPER.length + depth * PAPER.width)

    half = [newton(Operator(immersed(d), coarse, "half-space"), 254 + 57j) for d in (2.0, 10.0)]
    print(f"half-space: {half[0]:.8f}; with the surface placed 10 widths above the tip in place of 2: "
          f"{abs(half[1] / half[0] - 1):.1e} apart")
    for depth in (2.0, 5.0, 10.0, 20.0, 40.0):
        omega = newton(Operator(immersed(depth), coarse, "open"), 254 + 57j)
        print(f"bottom {depth:g} widths below the tip: {omega:.8f}, {abs(omega / half[0] - 1):.1e} from the half-space",
              flush=True)


def study_fluid() -> None:
    """The 2-D limit's lowest modes of the classes even and odd in x against the 2-D model's
    Table 1 (its F_x and F_y modes), then the cube's 6 slowest fluid modes, in their four
    classes, against the FEM at each resolution."""
    from beamgen.tank.solver import lowest as tank_lowest

    table = [m.omega for m in tank_lowest(PAPER, 24).modes]
    for symmetry, count in (("beam", 13), ("odd_x", 11)):
        start = time.perf_counter()
        found = lowest(PAPER, count, Resolution(width_size=1), estimate=False, symmetry=symmetry)
        worst = max(min(abs(m.omega / t - 1) for t in table) for m in found.modes)
        print(f"2-D limit: the plate's {count} lowest of class {symmetry}, certified {found.certificate_complete}, "
              f"each within {worst:.1e} of one of the tank model's 24 (default resolutions), "
              f"{time.perf_counter() - start:.1f} s", flush=True)
    for resolution in (Resolution(size=8, width_size=3), Resolution(), Resolution(size=12, width_size=5),
                       Resolution(size=12, width_size=5, m_max=120)):
        for symmetry, (order2, order3, order4) in FEM_FLUID.items():
            limits = [geometric_limit(orders) for orders in zip(order2, order3, order4)]
            start = time.perf_counter()
            solution = solve(CUBE, resolution=resolution, boxes=[Box(-0.3, 0.3, *FLUID_BOXES[symmetry])],
                             symmetry=symmetry, cover=False)
            seconds = time.perf_counter() - start
            rates = [m.omega.imag for m in solution.modes]
            print(f"{resolution.size} x {resolution.width_size}, m_max {resolution.m_max}, {symmetry}: "
                  + ", ".join(f"{s:.5f} (FEM order 4 {s / f - 1:+.1e}, order 3 {s / g - 1:+.1e}, extrapolated "
                              f"{e:.5f} {s / e - 1:+.1e}, estimate {m.error_estimate:.1e})"
                              for s, f, g, e, m in zip(rates, order4, order3, limits, solution.modes))
                  + f"; certified {solution.certificate_complete}, {seconds:.1f} s", flush=True)


def study_flow() -> None:
    """Beam mode 1 in the cube: its flow through the plate's mid-width and across the wetted
    plate half way down, written to docs/plate_flow.png."""
    import numpy as np

    from beamgen.figures import plate_flow_figure
    from beamgen.plate.flow import flow

    start = time.perf_counter()
    operator = Operator(CUBE)
    omega = newton(operator, GUESSES[0])
    x, z = np.linspace(0, CUBE.tank_width, 61), np.linspace(0, CUBE.effective_tank_length, 61)
    y = np.linspace(0, CUBE.tank_depth, 61)
    middle = CUBE.tank_depth - CUBE.immersion / 2
    vertical = flow(operator, omega, x, y, [CUBE.effective_z_position])
    horizontal = flow(operator, omega, x, [middle], z)
    path = plate_flow_figure(DOCS / "plate_flow.png", CUBE, omega, vertical, horizontal)
    print(f"{path.name}: beam mode 1 at {omega:.4f}, {time.perf_counter() - start:.1f} s")


STUDIES = {"limit": study_limit, "cube": study_cube, "map": study_map, "offcentre": study_offcentre, "open": study_open,
           "halfspace": study_halfspace, "immersion": study_immersion,
           "fluid": study_fluid, "flow": study_flow}

if __name__ == "__main__":
    if len(sys.argv) < 2 or sys.argv[1] not in STUDIES:
        raise SystemExit(f"usage: python studies/plate.py {{{'|'.join(STUDIES)}}}")
    STUDIES[sys.argv[1]](*sys.argv[2:])
