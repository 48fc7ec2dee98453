"""How well does the coupled tank model resolve water's thin Stokes layers?

Question: the paper's beam and tank filled with water (viscosity 1e-3 Pa s, 1000 kg/m^3). The
Stokes layer sqrt(2 nu/|omega|) of the two beam modes is 87 and 25 micrometres, against a
10 mm wetted length. How do the two beam modes converge with the basis size and with the
series' cut-off n_max, measured by layer_resolution = beta_n_max sqrt(nu/|omega|); what does
the certified default solve give, and in what time; and where does the FEM (cut mesh, rows
crowded to the bottom as well as to the beam) converge to?

Method: Newton on det T from rough guesses, the rest's cut from 1.3 |omega|, at sizes 8-14 and
at layer_resolution 0.5-4 (n_max from it), against 16 functions at 8;
`beamgen.tank.solver.solve` on a box around beam mode 1 at the automatic resolution; the FEM's
two beam modes by inverse iteration from a shift at 32 to 128 cells across (mode 2 to 256),
and Richardson's extrapolation from the last three at the order they show.

Cost: about 25 minutes on one core (the FEM at 256 cells most of it). Backs: LAYER_RESOLVED
and LAYER_TARGET of beamgen/tank/operator.py and the water section of docs/coupled_model.md.
Run: python studies/coupled_water.py
"""

from __future__ import annotations

import csv
import math
import sys
import time
from pathlib import Path

import numpy as np
from scipy import optimize

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from beamgen.fem.eigen import inverse_iteration  # noqa: E402
from beamgen.fem.model import assemble  # noqa: E402
from beamgen.parameters import TankParameters  # noqa: E402
from beamgen.roots import Box, batched_newton  # noqa: E402
from beamgen.tank.model import CoupledModel  # noqa: E402
from beamgen.tank.operator import Resolution  # noqa: E402
from beamgen.tank.solver import solve  # noqa: E402

WATER = TankParameters(viscosity=1e-3, rho_fluid=1000.0)
GUESSES = {"beam mode 1": complex(263.4, 3.6), "beam mode 2": complex(3155.5, 10.4)}
# FEM cells across per beam mode: mode 2's Q is still far from its asymptotic rate at 128
# cells (its increments shrink like h^0.4 there), so it goes on to 256
FEM_LEVELS = {"beam mode 1": (32, 48, 64, 96, 128), "beam mode 2": (32, 48, 64, 96, 128, 160, 192, 256)}


def newton(resolution: Resolution, z: complex) -> complex:
    """Newton on det T from ``z``, the rest's cut from a reach of 1.3 |z| (Resolution.reaching)."""
    model = CoupledModel(WATER, resolution.reaching(WATER, 1.3 * abs(z)))
    roots, ok = batched_newton(lambda w, rows: model.log_and_dlog(w)[1], np.array([z]), 1e-13, 1e-10, 60)
    if not ok[0]:
        raise ArithmeticError(f"Newton did not converge from {z} at {resolution}")
    return complex(roots[0])


def indices(ratio: float, omega: complex) -> int:
    """n_max with layer_resolution = ratio at |omega|."""
    return math.ceil(ratio * WATER.tank_width / math.pi * math.sqrt(abs(omega) / WATER.kinematic_viscosity))


def quality(omega: complex) -> float:
    return omega.real / (2 * omega.imag)


def coupled() -> None:
    reference = {name: newton(Resolution(16, 64, indices(8, z)), z) for name, z in GUESSES.items()}
    print("reference (16 functions, layer_resolution 8):",
          ", ".join(f"{name} {w:.5f} (Q {quality(w):.3f})" for name, w in reference.items()))
    print("\n| size | layer_resolution | beam mode 1: Re omega error | Q error | beam mode 2: Re omega error "
          "| Q error |")
    print("|---|---|---|---|---|---|")
    for size, ratio in [(12, 0.5), (12, 1), (12, 2), (12, 4), (8, 1), (10, 1), (14, 1)]:
        cells = []
        for z in reference.values():
            w = newton(Resolution(size, 64, indices(ratio, z)), z)
            cells += [f"{abs(w.real / z.real - 1):.1e}", f"{abs(quality(w) / quality(z) - 1):.1e}"]
        print(f"| {size} | {ratio} | " + " | ".join(cells) + " |")
    start = time.perf_counter()
    solution = solve(WATER, Box(150.0, 400.0, -30.0, 60.0))
    mode, c = solution.modes[0], solution.certificate
    print(f"\ncertified solve of 150 <= Re omega <= 400, -30 <= Im omega <= 60 at the automatic resolution: "
          f"{mode.omega:.5f} (Q {quality(mode.omega):.3f}), counted {c.counted}, found {c.found}, "
          f"complete {c.complete}, {time.perf_counter() - start:.1f} s")


def fem() -> None:
    """The FEM's two beam modes at 32-128 cells (mode 2 to 256), printed and written to docs/coupled_water_fem.csv
    (tests/test_tank_coupled.py holds the coupled model to their extrapolations)."""
    rows = []
    for number, (name, guess) in enumerate(GUESSES.items(), start=1):
        print(f"\n| FEM cells across (unknowns) | {name} (rad/s) | Q | time |")
        print("|---|---|---|---|")
        found = []
        for cells in FEM_LEVELS[name]:
            start = time.perf_counter()
            pencil = assemble(WATER, cells, bottom=True)
            mode = inverse_iteration(pencil, 1j * guess)
            if mode is None:
                print(f"| {cells} | inverse iteration did not converge | | |")
                continue
            found.append((cells, mode.omega))
            rows.append({"mode": number, "cells": cells, "unknowns": pencil.A.shape[0], "omega_re": mode.omega.real,
                         "omega_im": mode.omega.imag, "Q": quality(mode.omega)})
            print(f"| {cells} ({pencil.A.shape[0]}) | {mode.omega:.5f} | {quality(mode.omega):.4f} | "
                  f"{time.perf_counter() - start:.0f} s |", flush=True)
        if len(found) >= 3:
            rows.append(extrapolation(number, found[-3:]))
    with open(ROOT / "docs" / "coupled_water_fem.csv", "w", newline="") as out:
        writer = csv.DictWriter(out, fieldnames=["mode", "cells", "unknowns", "omega_re", "omega_im", "Q"])
        writer.writeheader()
        writer.writerows(rows)


def extrapolation(number: int, levels: list[tuple[int, complex]]) -> dict:
    """Richardson's extrapolation of Re omega and Q from three levels, e(h) = C h^-p with p
    from (x - y)/(y - z)."""
    (h1, a), (h2, b), (h3, c) = levels
    extrapolated = {"mode": number, "cells": "extrapolated", "unknowns": "", "omega_im": ""}
    for label, f in (("omega_re", lambda w: w.real), ("Q", quality)):
        x, y, z = f(a), f(b), f(c)
        order = optimize.brentq(lambda p: (h1**-p - h2**-p) / (h2**-p - h3**-p) - (x - y) / (y - z), 0.2, 8)
        limit = z - (y - z) * h3**-order / (h2**-order - h3**-order)
        print(f"FEM {label}: order {order:.2f} over {h1}, {h2}, {h3} cells, extrapolated {limit:.4f}")
        extrapolated[label] = limit
    return extrapolated


if __name__ == "__main__":
    coupled()
    fem()
