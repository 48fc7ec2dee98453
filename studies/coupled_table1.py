"""Does the coupled tank model reproduce Table 1, and how fast does it converge?

Question: with no slip on both faces of the beam and every wavenumber coupled (beamgen.tank),
do the 24 lowest modes of the paper's case agree with the project's converged cut-mesh FEM
(docs/fem_convergence.csv, extrapolated column) and with the paper's COMSOL column; how does
each mode move with the basis size, the quadrature and the index cut-off; and where is the
first beam mode?

Method: beamgen.tank.solver.solve on the box -3 <= Re omega <= 5, 1 <= Im omega <= 99 at the
default resolution (certified: counted == found, the indices beyond the cancelled ones
checked). A mode's family is read from T's null vector: no F_x means the beam stays at rest.
Then Newton (on det T, from the certified root) at other resolutions, one parameter at a
time, for four of the modes and for the two beam modes (near 237.6 + 27.3j and
3088.2 + 89.7j rad/s).

Cost: about 3 s on one core (the certified solve under 1 s, the rest the convergence
runs). Backs: the Table 1 and convergence figures of docs/coupled_model.md. Run: python studies/coupled_table1.py
"""

from __future__ import annotations

import csv
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from beamgen.parameters import TankParameters  # noqa: E402
from beamgen.roots import Box, batched_newton  # noqa: E402
from beamgen.tank.operator import Operator, Resolution  # noqa: E402
from beamgen.tank.solver import solve  # noqa: E402

PAPER = TankParameters()
DEFAULT = Resolution()


def newton(resolution: Resolution, z: complex) -> complex:
    """The zero of det T nearest z, by the project's Newton on (det T)'/det T = tr(T^-1 dT), the
    rest's cut from a reach of 1.5 |z| (Resolution.reaching), as a search around z would set it."""
    operator = Operator(PAPER, resolution.reaching(PAPER, 1.5 * abs(z)))
    def log_derivative(w, rows):
        return np.array([np.trace(np.linalg.solve(*operator.matrix(x))) for x in w])

    roots, converged = batched_newton(log_derivative, np.array([z]), 1e-13, 1e-11, 40)
    if not converged[0]:
        raise ArithmeticError(f"Newton did not converge from {z}")
    return complex(roots[0])


def table() -> list[complex]:
    rows = list(csv.DictReader(open(ROOT / "docs" / "fem_convergence.csv")))
    fem = [float(r["cut_extrapolated"]) for r in rows]
    comsol = [float(r["paper_fem"]) for r in rows]
    start = time.perf_counter()
    solution = solve(PAPER, Box(-3.0, 5.0, 1.0, 99.0), DEFAULT)
    c = solution.certificate
    print(f"certified solve at {DEFAULT}: {time.perf_counter() - start:.0f} s; counted {c.counted}, "
          f"found {c.found}, complete {c.complete}, indices 1..{c.n_poles} cancelled, beyond {c.beyond}")
    operator = Operator(PAPER, DEFAULT)
    print("\n| order | coupled s (1/s) | family | FEM extrapolated | difference | paper COMSOL | difference |")
    print("|---|---|---|---|---|---|---|")
    for i, (mode, reference, paper) in enumerate(zip(solution.modes, fem, comsol), start=1):
        s = mode.omega.imag
        null = np.linalg.svd(operator.matrix(mode.omega)[0])[2][-1]
        family = "beam at rest (F_y)" if np.linalg.norm(null[: DEFAULT.size]) < 1e-6 else "beam moves (F_x)"
        print(f"| {i} | {s:.4f} | {family} | {reference:.4f} | {100 * (s / reference - 1):+.4f}% "
              f"| {paper:.2f} | {100 * (s / paper - 1):+.2f}% |")
    return [m.omega for m in solution.modes]


def convergence(roots: list[complex]) -> None:
    picks = {"mode 1": roots[0], "mode 3": roots[2], "mode 13": roots[12], "mode 21": roots[20],
             "beam mode 1": complex(237.6, 27.27), "beam mode 2": complex(3088.2, 89.7)}
    variants = [("size", [8, 10, 14, 16]), ("points", [32, 48, 96, 144]), ("n_max", [25, 100, 200, 800])]
    print("\nRelative change of each root from the default resolution, one parameter varied at a time:")
    print("| parameter | value | " + " | ".join(picks) + " |")
    print("|---|---|" + "---|" * len(picks))
    reference = {name: newton(DEFAULT, z) for name, z in picks.items()}
    for field, values in variants:
        for value in values:
            resolution = replace(DEFAULT, **{field: value})
            cells = [f"{abs(newton(resolution, z) / reference[name] - 1):.1e}" for name, z in reference.items()]
            print(f"| {field} | {value} | " + " | ".join(cells) + " |")
    for name in ("beam mode 1", "beam mode 2"):
        beam = reference[name]
        print(f"\n{name} at the default resolution: omega = {beam.real:.4f} + {beam.imag:.4f}j rad/s, "
              f"Q = {beam.real / (2 * beam.imag):.4f}")


if __name__ == "__main__":
    convergence(table())
