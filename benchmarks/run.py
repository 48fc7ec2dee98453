"""`make bench`: speed ratios measured side by side in one run (never absolute claims).

1. det M9 on 1e5 complex omegas: the generated vectorised module, against a scalar
   lambdify loop and against the floor, numpy.linalg.det on 1e5 random 8x8 complex matrices.
2. Certified roots of the paper's case (n = 2, the box [-1.3, 40] x [s0, 40] rad/s, which
   holds 3 purely damped roots): beamgen's finder against cxroots on the lambdified
   determinant and its derivative, both to their default tolerances.
3. The Figure 3-4 sweep: 10 modes continued over 200 viscosities (seconds).
4. The strip model: a full-immersion viscosity sweep, 200 points x 5 modes, against the
   same continuation on a plain lambdified determinant.
5. The strip model's 3-D and thickness tables against Sader's 2-D function (4 modes), and
   `identify --spectrum` (a 200-bin thermal spectrum) against `identify` from two resonances.
6. `beamgen sweep` on Dask LocalClusters of 1 and 2 workers against the in-process run.
7. The coupled tank model's certified 24 modes of the paper's case (beamgen.tank, default
   resolution) against the FEM's certified 24 at 64 cells, with each one's largest deviation
   from the extrapolated FEM (docs/fem_convergence.csv), and the same with every residual
   verified in ball arithmetic (--verify), in processes and in one; each also against the FEM
   without its count (--no-count, its fastest run); and water's first beam mode by both,
   the FEM at 128 cells, each with its deviation from the FEM's extrapolation
   (docs/coupled_water_fem.csv).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from beamgen import TankModel, TankParameters  # noqa: E402


def best_of(fn, repeat: int = 3) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


class Lambdified:
    """The baseline: a plain SymPy lambdify of the derived M9, dM9/domega and log_scale,
    called one omega at a time."""

    def __init__(self, model: TankModel, n: int) -> None:
        import sympy as sp

        from beamgen.derive import symbols as s
        from beamgen.derive import tank

        system = tank.safe_system()
        names = [s.omega, s.n, *s.TANK_PARAMETERS, s.beta, s.nu, s.EI, s.mass, s.Omega, s.q, s.dOmega, s.dq]
        phi = {"Phi": lambda k, x: np.expm1(x) / x if int(k) == 1 else (np.expm1(x) - x) / x**2}
        self.M = sp.lambdify(names, system.matrix, modules=[phi, "numpy"])
        self.dM = sp.lambdify(names, system.matrix.applyfunc(tank.d_domega), modules=[phi, "numpy"])
        self.log_scale = sp.lambdify(names, system.log_scale, modules=[phi, "numpy"])
        self.dlog_scale = sp.lambdify(names, tank.d_domega(system.log_scale), modules=[phi, "numpy"])
        self.model, self.n = model, n
        self.args = model.parameters.as_arguments()
        self.calls = 0

    def _values(self, w):
        _, *values = self.model._module.prepare(w, self.n, *self.args)
        return (w, self.n, *self.args, *values[-8:])

    def f(self, w):
        self.calls += 1
        v = self._values(w)
        # D scaled by a constant so that it stays in floating-point range for cxroots
        return np.linalg.det(np.array(self.M(*v), dtype=complex)) * np.exp(self.log_scale(*v) - 40)

    def df(self, w):
        v = self._values(w)
        M = np.array(self.M(*v), dtype=complex)
        dM = np.array(self.dM(*v), dtype=complex)
        return self.f(w) * (np.trace(np.linalg.solve(M, dM)) + self.dlog_scale(*v))


def bench_determinant(count: int = 100_000, loop_count: int = 300) -> list[tuple[str, float]]:
    model = TankModel()
    D = model.characteristic()
    rng = np.random.default_rng(0)
    omegas = rng.uniform(1, 2000, count) + 1j * rng.uniform(0, 200, count)
    stack = rng.standard_normal((count, 8, 8)) + 1j * rng.standard_normal((count, 8, 8))
    # interleaved, best of 7 each: this machine's speed drifts by tens of percent between runs
    t_floor, t_generated, t_whole = np.inf, np.inf, np.inf
    for _ in range(7):
        t_floor = min(t_floor, best_of(lambda: np.linalg.det(stack), repeat=1))
        # the solver's path: M9 block by block in a reused buffer, slogdet per block, + log_scale
        t_generated = min(t_generated, best_of(lambda: D.log(omegas, 2), repeat=1))
        # all 1e5 matrices first, then one det
        t_whole = min(t_whole, best_of(lambda: np.linalg.det(model.augmented_matrix(omegas, 2)), repeat=1))
    baseline = Lambdified(model, 2)
    t_loop = best_of(lambda: [baseline.f(w) for w in omegas[:loop_count]], repeat=1) * count / loop_count
    return [
        ("det: numpy.linalg.det, 1e5 random 8x8 (floor)", 1.0),
        ("det: generated log D = log det M9 + log_scale, 1e5 omegas", t_generated / t_floor),
        ("det: generated M9 for all 1e5 omegas, then det", t_whole / t_floor),
        (f"det: scalar lambdify loop (extrapolated from {loop_count})", t_loop / t_floor),
    ]


def bench_roots() -> list[tuple[str, float]]:
    try:
        from cxroots import Rectangle
    except ImportError:
        return [("roots: cxroots not installed (pip install cxroots)", float("nan"))]
    from beamgen.paper.solver import excluded_corner, search_box
    from beamgen.roots import Box

    p = TankParameters()
    model = TankModel(p)
    R, n = 40.0, 2
    s0 = excluded_corner(p)
    box = Box(-1.3, R, s0, R)
    start = time.perf_counter()
    ours, counted, found = search_box(p, box, n, model)
    t_ours = time.perf_counter() - start
    baseline = Lambdified(model, n)
    start = time.perf_counter()
    theirs = Rectangle([box.x0, box.x1], [box.y0, box.y1]).roots(baseline.f, baseline.df)
    t_cx = time.perf_counter() - start
    agree = max(min(abs(m.omega - r) / abs(r) for r in theirs.roots) for m in ours)
    print(f"roots: beamgen counted {counted}, found {found}; cxroots found {len(theirs.roots)} "
          f"({baseline.calls} scalar calls); largest relative difference {agree:.1e}")
    return [("roots: beamgen certified search, n = 2, R = 40", 1.0),
            ("roots: cxroots on the lambdified determinant", t_cx / t_ours)]


def bench_sweep() -> list[tuple[str, float]]:
    """Figures 3-4 workload: 10 modes continued over 200 log-spaced viscosities, 0.01-2 Pa s.
    Its target is absolute (under 5 s on these 2-core machines), so seconds are printed."""
    from beamgen.paper.continuation import track
    from beamgen.paper.solver import solve

    start = TankParameters(viscosity=0.01)
    modes = solve(start, 10).modes
    t0 = time.perf_counter()
    result = track(start, "viscosity", np.geomspace(0.01, 2, 200), modes)
    seconds = time.perf_counter() - t0
    print(f"sweep: {result.certified.mean():.0%} of 2000 points converged and certified")
    return [("sweep: 10 modes x 200 viscosities, seconds (target < 5)", seconds)]


def bench_strip() -> list[tuple[str, float]]:
    """Strip model, full immersion: the first 5 modes continued over 200 log-spaced viscosities
    (0.001-1 Pa s), each a Gamma fixed point, against the same continuation driven by a secant
    root finder on a plain lambdified determinant called one omega at a time."""
    import math
    from dataclasses import replace

    import scipy.optimize
    import sympy as sp

    from beamgen.derive import strip as derivation
    from beamgen.derive import symbols as s
    from beamgen.strip.model import StripModel, StripParameters, mode
    from beamgen.strip.track import sweep_viscosity

    beam = StripParameters(immersion=StripParameters().length, rho_fluid=1000.0, viscosity=1e-3)
    viscosities = np.geomspace(1e-3, 1.0, 200)
    starts = [mode(beam, k).omega for k in range(1, 6)]  # both runs start from these

    def ours() -> None:
        sweep_viscosity(beam, viscosities, [1, 2, 3, 4, 5], starts=starts)

    system = derivation.system()
    names = [s.omega, *s.STRIP_PARAMETERS, s.EI, s.mass, s.wet_ratio, s.Omega]
    plain = sp.lambdify(names, system.matrix, modules="numpy")

    def theirs() -> None:
        for start in starts:
            omega = start
            for eta in viscosities:
                model = StripModel(replace(beam, viscosity=float(eta)))
                for _ in range(60):
                    hydro = model.gamma(omega.real)
                    args = model._arguments(hydro)
                    EI = beam.E * beam.width * beam.thickness**3 / 12
                    mass = beam.rho_beam * beam.width * beam.thickness
                    ratio = (1 + math.pi / 4 * beam.rho_fluid * beam.width**2 * hydro / mass) ** 0.25

                    def det(w):
                        Omega = (mass * w**2 / EI) ** 0.25
                        return np.linalg.det(np.array(plain(w, *args, EI, mass, ratio, Omega), dtype=complex))

                    new = complex(scipy.optimize.newton(det, omega, tol=1e-12 * abs(omega), maxiter=100))
                    done = abs(new - omega) <= 1e-13 * abs(new)
                    omega = new
                    if done:
                        break

    t_ours = best_of(ours, repeat=1)
    t_theirs = best_of(theirs, repeat=1)
    print(f"strip sweep: beamgen {t_ours:.2f} s for 1000 fixed points")
    return [("strip: 5 modes x 200 viscosities, generated + Newton", 1.0),
            ("strip: the same with a secant on a lambdified determinant", t_theirs / t_ours)]


def bench_hydro() -> list[tuple[str, float]]:
    """The strip model's tabulated hydrodynamic functions and its spectrum fit: 4 modes of a
    397 x 29 x 2 um silicon cantilever in water by the 2-D, 3-D and thick functions; and the
    fluid identified from its two first resonances (f, Q) against the same fluid from a
    200-bin noisy thermal spectrum (`identify --spectrum`)."""
    from beamgen import StripParameters, solve
    from beamgen.strip.identify import Resonance, identify
    from beamgen.strip.response import thermal_psd
    from beamgen.strip.spectrum_fit import MeasuredSpectrum, Reading, identify_spectrum

    beam = StripParameters(E=169e9, rho_beam=2330.0, width=29e-6, thickness=2e-6, length=397e-6, immersion=397e-6,
                           rho_fluid=997.0, viscosity=8.9e-4)
    times = {hydro: best_of(lambda hydro=hydro: solve(beam, model="strip", modes=4, hydro=hydro))
             for hydro in ("2d", "3d", "thick")}
    modes = solve(beam, model="strip", modes=2).modes
    resonances = [Resonance(m.order, m.frequency_hz, m.quality_factor, 1e-4 * m.frequency_hz, 1e-2 * m.quality_factor)
                  for m in modes]
    f1 = modes[0].frequency_hz
    f = np.linspace(f1 / 5, 2.5 * f1, 200)
    expected = thermal_psd(beam, f, 300.0)
    data = expected * np.random.default_rng(1).gamma(20, 1 / 20, size=f.size) + 1e-3 * expected.max()
    t_resonances = best_of(lambda: identify(beam, resonances))
    t_spectrum = best_of(lambda: identify_spectrum(beam, MeasuredSpectrum.checked(f, data), Reading(300.0)))
    print(f"hydro: 4 strip modes in {times['2d']:.2f} s (2d); identify from resonances {t_resonances:.2f} s, "
          f"from a spectrum {t_spectrum:.2f} s")
    return [("hydro: 4 strip modes, Sader's 2-D function (time)", 1.0),
            ("hydro: the same, 3-D table", times["3d"] / times["2d"]),
            ("hydro: the same, thick table", times["thick"] / times["2d"]),
            ("identify: from 2 resonances (time)", 1.0),
            ("identify: from a 200-bin thermal spectrum", t_spectrum / t_resonances)]


def bench_dask() -> list[tuple[str, float]]:
    """`beamgen sweep` throughput: a 24 x 40 strip grid (3 modes), in process and on Dask
    LocalClusters of 1 and 2 worker processes (started before the clock; one task per row
    of the grid)."""
    try:
        from distributed import LocalCluster
    except ImportError:
        return [("dask: distributed not installed (pip install 'beamgen[dask]')", float("nan"))]
    from beamgen.grid import Vary, run
    from beamgen.strip.model import StripParameters

    known = set(StripParameters().to_dict())
    ranges = [Vary.parse("rho_fluid=700:1300:24", known), Vary.parse("viscosity=0.01:1:40:log", known)]
    t_here = best_of(lambda: run("strip", StripParameters(), ranges, 3), repeat=1)
    times = {}
    for workers in (1, 2):
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True) as cluster:
            address = cluster.scheduler_address
            run("strip", StripParameters(), ranges[:1] + [Vary("viscosity", (0.1,))], 1, scheduler=address)  # warm
            times[workers] = best_of(lambda: run("strip", StripParameters(), ranges, 3, scheduler=address), repeat=1)
    print(f"dask: in process {t_here:.2f} s, 1 worker {times[1]:.2f} s, 2 workers {times[2]:.2f} s; "
          f"parallel efficiency at 2 workers {times[1] / (2 * times[2]):.0%}")
    return [("dask: sweep in process (time)", 1.0),
            ("dask: LocalCluster, 1 worker", times[1] / t_here),
            ("dask: LocalCluster, 2 workers", times[2] / t_here),
            ("dask: parallel efficiency at 2 workers (t1 / (2 t2))", times[1] / (2 * times[2]))]


def bench_coupled() -> list[tuple[str, float]]:
    """Table 1 by the coupled model (`beamgen solve`'s search of the 24 lowest modes, without and
    with the verified residuals, after a first solve that builds its tables) and by the FEM,
    each certified, one after the other; then
    water's first beam mode by the coupled model (certified in its box and verified, as
    `beamgen solve` does) and by the FEM at 128 cells (inverse iteration alone), each
    with its deviation from the FEM's extrapolation (docs/coupled_water_fem.csv); then the
    water sweep of both beam modes over 50 viscosities, in seconds."""
    import csv

    from beamgen.fem.eigen import inverse_iteration, solve_fem
    from beamgen.fem.model import assemble
    from beamgen.grid import sweep
    from beamgen.parallel import default_workers
    from beamgen.roots import Box
    from beamgen.spectrum import solve

    docs = Path(__file__).resolve().parents[1] / "docs"
    rows = csv.DictReader(open(docs / "fem_convergence.csv"))
    reference = np.array([float(r["cut_extrapolated"]) for r in rows])
    start = time.perf_counter()
    fem = solve_fem(TankParameters(), 24, resolution=64)
    t_fem = time.perf_counter() - start
    start = time.perf_counter()
    solve_fem(TankParameters(), 24, resolution=64, count=False)  # the peer's fastest run: --no-count
    t_fem_fast = time.perf_counter() - start
    # both warm: the FEM's fastest run follows its first; the coupled model's first solve builds its
    # product rules and the rest's tables (about 0.3 s), kept for the runs after it
    solve(TankParameters(), model="tank", modes=3, verify=True)
    start = time.perf_counter()
    coupled = solve(TankParameters(), model="tank", modes=24, verify=False)
    t_coupled = time.perf_counter() - start
    start = time.perf_counter()
    verified = solve(TankParameters(), model="tank", modes=24, verify=True, workers=default_workers())
    t_verified = time.perf_counter() - start
    start = time.perf_counter()
    solve(TankParameters(), model="tank", modes=24, verify=True, workers=1)
    t_verified_serial = time.perf_counter() - start
    # at the FEM-64's error: the first run builds its rungs' product rules and tables, the second keeps them
    start = time.perf_counter()
    solve(TankParameters(), model="tank", modes=24, tolerance=5e-4, verify=False)
    t_tolerant_first = time.perf_counter() - start
    start = time.perf_counter()
    tolerant = solve(TankParameters(), model="tank", modes=24, tolerance=5e-4, verify=False)
    t_tolerant = time.perf_counter() - start
    print(f"coupled with --verify: {t_verified:.1f} s, largest verified residual "
          f"{max(m.verified_residual for m in verified.modes):.1e}")

    def deviation(modes) -> float:
        return float(np.max(np.abs(np.array([m.omega.imag for m in modes[:24]]) / reference - 1)))

    print(f"coupled: FEM 64 {t_fem:.1f} s, complete {fem.complete}, largest deviation {deviation(fem.modes):.1e}; "
          f"coupled {t_coupled:.1f} s, complete {coupled.complete}, "
          f"largest deviation {deviation(coupled.modes):.1e}; with --tolerance 5e-4 {t_tolerant_first:.3f} s and "
          f"again {t_tolerant:.3f} s, "
          f"largest deviation {deviation(tolerant.modes):.1e}")

    water = TankParameters(viscosity=1e-3, rho_fluid=1000.0)
    extrapolated = next(r for r in csv.DictReader(open(docs / "coupled_water_fem.csv"))
                        if (r["mode"], r["cells"]) == ("1", "extrapolated"))
    re, q = float(extrapolated["omega_re"]), float(extrapolated["Q"])

    def errors(omega: complex) -> str:
        return f"Re omega {abs(omega.real / re - 1):.1e}, Q {abs(omega.real / (2 * omega.imag) / q - 1):.1e}"

    start = time.perf_counter()
    fem_mode = inverse_iteration(assemble(water, 128, bottom=True), 1j * (263.4 + 3.6j))
    t_fem_water = time.perf_counter() - start
    start = time.perf_counter()
    beam = solve(water, model="tank", contour=Box(150.0, 400.0, -30.0, 60.0))  # verified, as by default
    t_water = time.perf_counter() - start
    start = time.perf_counter()
    solve(water, model="tank", contour=Box(150.0, 400.0, -30.0, 60.0), verify=False)
    t_water_certified = time.perf_counter() - start
    print(f"water beam mode 1: FEM 128 {t_fem_water:.1f} s, {errors(fem_mode.omega)}; coupled {t_water:.1f} s, "
          f"complete {beam.complete}, {errors(beam.modes[0].omega)}")

    # `beamgen sweep --contour=150:3500:1:300 --set rho_fluid=1000 --vary viscosity=1e-3:1:50:log`
    start = time.perf_counter()
    rows = sweep(TankParameters(rho_fluid=1000.0), vary={"viscosity": np.geomspace(1e-3, 1.0, 50)},
                 contour=Box(150.0, 3500.0, 1.0, 300.0))
    t_sweep = time.perf_counter() - start
    print(f"water sweep: {len(rows)} rows, {sum(r['status'] == 'ok' for r in rows)} certified and resolved")
    return [("coupled: FEM, 64 cells, 24 modes certified (time)", 1.0),
            ("coupled: coupled tank model, 24 modes certified", t_coupled / t_fem),
            ("coupled: the same, each residual verified in ball arithmetic, in processes (the default)",
             t_verified / t_fem),
            ("coupled: FEM, 64 cells, 24 modes without its count (its fastest; time)", 1.0),
            ("coupled: coupled tank model, 24 modes certified", t_coupled / t_fem_fast),
            ("coupled: the same, verified in processes (beamgen solve's default)", t_verified / t_fem_fast),
            ("coupled: the same, verified in one process (--workers 1)", t_verified_serial / t_fem_fast),
            ("coupled: at the FEM's accuracy, --tolerance 5e-4 --no-verify, a second run", t_tolerant / t_fem_fast),
            ("coupled: the same, its first run (the rungs' rules built)", t_tolerant_first / t_fem_fast),
            ("coupled: water beam mode 1, FEM at 128 cells (time)", 1.0),
            ("coupled: the same by the coupled model, certified (--no-verify)", t_water_certified / t_fem_water),
            ("coupled: the same, certified and verified", t_water / t_fem_water),
            ("coupled: 2 beam modes x 50 viscosities 1e-3..1 Pa s, certified, seconds", t_sweep)]


def main() -> int:
    rows = (bench_determinant() + bench_roots() + bench_sweep() + bench_strip() + bench_hydro() + bench_dask()
            + bench_coupled())
    width = max(len(name) for name, _ in rows)
    print(f"{'benchmark':<{width}}  ratio")
    for name, ratio in rows:
        print(f"{name:<{width}}  {ratio:10.3g}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
