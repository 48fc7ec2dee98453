"""`make bench`: speed ratios measured side by side in one run (never absolute claims).

1. det M9 on N complex omegas: generated vectorised module vs a scalar lambdify loop,
   against the floor numpy.linalg.det on N random 8x8 complex matrices.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from beamgen import TankModel  # noqa: E402


def best_of(fn, repeat: int = 3) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def bench_determinant(count: int = 100_000, loop_count: int = 300) -> list[tuple[str, float]]:
    import sympy as sp

    from beamgen.derive import symbols as s
    from beamgen.derive import tank

    model = TankModel()
    rng = np.random.default_rng(0)
    omegas = rng.uniform(1, 2000, count) + 1j * rng.uniform(0, 200, count)
    stack = rng.standard_normal((count, 8, 8)) + 1j * rng.standard_normal((count, 8, 8))

    t_floor = best_of(lambda: np.linalg.det(stack))
    t_generated = best_of(lambda: np.linalg.det(model.augmented_matrix(omegas, 2)))

    aux = [s.beta, s.nu, s.EI, s.mass, s.Omega, s.q]
    entries = sp.lambdify([s.omega, s.n, *s.TANK_PARAMETERS, *aux], tank.safe_system().matrix,
                          modules=[{"Phi": lambda k, x: np.expm1(x) / x}, "numpy"])
    module = model._module
    args = model.parameters.as_arguments()

    def scalar_loop():
        for w in omegas[:loop_count]:
            shape, *values = module._inputs(w, 2, *args)
            beta, nu, EI, mass, Omega, q = values[-8:-2]
            np.linalg.det(np.array(entries(w, 2, *args, beta, nu, EI, mass, Omega, q), dtype=complex))

    t_loop = best_of(scalar_loop, repeat=1) * count / loop_count
    return [
        ("numpy.linalg.det, 1e5 random 8x8 (floor)", 1.0),
        ("generated M9 + det, 1e5 omegas", t_generated / t_floor),
        ("scalar lambdify loop (extrapolated from %d)" % loop_count, t_loop / t_floor),
    ]


def main() -> int:
    rows = bench_determinant()
    width = max(len(name) for name, _ in rows)
    print(f"{'benchmark':<{width}}  time / floor")
    for name, ratio in rows:
        print(f"{name:<{width}}  {ratio:10.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
