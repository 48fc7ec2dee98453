"""Does the coupled tank model reproduce Table 1? A prototype of its formulation, before it is generated.

Question: with no slip on both faces of the beam and every wavenumber coupled (issue 16's
model), do the 24 lowest modes of the paper's case agree with the project's converged
cut-mesh FEM (docs/fem_convergence.csv, extrapolated column)?

Method (beamgen.derive.tank_green, evaluated here through SymPy's lambdify, so this script
needs the `derive` extra). The beam is at the centre, so the unknown force density splits
into two families that do not couple:
- F_y with even n: the beam stays at rest and acts as a no-slip barrier;
- F_x with odd n: the beam moves, and the clamped-free cantilever's compliance (modal sum,
  30 modes, per unit depth: E h^3/12 and rho_beam h) adds j omega G_b to the kernel.
For each family, a Galerkin matrix in the basis T_i(t)/sqrt(1 - t^2) on the wetted segment:
- the kernel is the closed-form sum of its large-index limit (the steady half-space Green's
  function). Its log|y - s|, coefficient -1/(4 pi eta), is integrated exactly in that basis;
  the rest goes by Gauss-Chebyshev quadrature;
- plus the remainder series sum over n of (Gamma_n - Gamma_s), on the same quadrature grid.
The modes are the purely damped omega = j s where det = 0. Found by a scan in s and Brent,
with poles (the tank's modes with no beam) told apart by |det| growing towards them. A scan
misses a zero that lies next to a pole, as one does at 44.5 1/s (0.06 1/s apart), so the
scan is refined there.

Cost: the scan at the coarse resolution (6 functions, 32 points, n <= 101) and the polish
at the fine one (8, 48, n <= 200): about 8 minutes on one core; `--coarse` skips the polish (7).
Backs: the formulation of the coupled model (issue 16), and the remark in docs/derivation.md
that it reproduces Table 1. Run: python studies/coupled_table1.py [--coarse]
"""

from __future__ import annotations

import csv
import sys
from pathlib import Path

import numpy as np
import sympy as sp
from numpy.polynomial import chebyshev
from scipy.optimize import brentq

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from beamgen.cantilever import eigenvalue  # noqa: E402
from beamgen.derive import tank_green as g  # noqa: E402
from beamgen.parameters import TankParameters  # noqa: E402

P = TankParameters()
L, H, X0, ETA = P.tank_width, P.tank_depth, P.position, P.viscosity
TIP, WET, NU = P.tank_depth - P.immersion, P.immersion, P.kinematic_viscosity
EI, MASS = P.E * P.thickness**3 / 12, P.rho_beam * P.thickness  # per unit depth
STOKESLET_LOG = -1 / (4 * np.pi * ETA)  # both blocks: velocity ~ -log r/(4 pi eta) along the line


def pieces(block: str) -> dict:
    """The block's kernel as numbers: free-space sides, reflection basis and right-hand side,
    steady sides and the closed-form sums, each with the derivatives the block needs."""
    system = g.reflection_system()
    if block == "xx":  # x-velocity of an x-force: d/dy d/ds Gamma/eta
        def op(e):
            return sp.diff(e, g.y, g.source)
        op_y, op_s = (lambda e: sp.diff(e, g.y)), (lambda e: sp.diff(e, g.source))
    else:  # y-velocity of a y-force: beta^2 Gamma/eta
        def op(e):
            return e
        op_y = op_s = op
    sums = g.asymptotic_sums()
    return {
        "side": [sp.lambdify((g.beta, g.q, g.y, g.source), op(e), "numpy")
                 for e in (g.free_space_side(-1), g.free_space_side(1))],
        "steady": [sp.lambdify((g.beta, g.H, g.y, g.source), op(e), "numpy") for e in g.steady_half_space()],
        "basis": sp.lambdify((g.beta, g.q, g.H, g.y), sp.Matrix([list(g.BASIS)]).applyfunc(op_y), "numpy"),
        "rhs": sp.lambdify((g.beta, g.q, g.H, g.source), system.rhs.applyfunc(op_s), "numpy"),
        "matrix": sp.lambdify((g.beta, g.q, g.H), system.matrix, "numpy"),
        "sum": [sp.lambdify((g.y, g.source, g.H, g.L, g.x0, g.eta), sums[(block, sign)][1], "numpy")
                for sign in (-1, 1)],
        "factor": (lambda beta: 1 / ETA) if block == "xx" else (lambda beta: beta**2 / ETA),
        "first_n": 1 if block == "xx" else 2,
    }


def stacked(values, shape) -> np.ndarray:
    return np.array([np.broadcast_to(np.asarray(v, dtype=complex), shape) for v in values])


def remainder(k: dict, omega: complex, Y: np.ndarray, S: np.ndarray, n_max: int) -> np.ndarray:
    """sum over the family's n <= n_max of (2/L) factor (Gamma_n - Gamma_s), derivatives applied."""
    above = Y > S
    total = np.zeros(Y.shape, dtype=complex)
    for n in range(k["first_n"], n_max + 1, 2):
        beta = n * np.pi / L
        q = np.sqrt(beta**2 + 1j * omega / NU + 0j)
        # the x-force's reflections carry exp(q s)^2 in a denominator: above n of about 110 it
        # overflows, and those terms (below 1e-150) come out 0, their value to double precision
        with np.errstate(over="ignore"):
            rhs = stacked(k["rhs"](beta, q, H, S)[:, 0], S.shape).reshape(4, -1)
        c = np.linalg.solve(np.array(k["matrix"](beta, q, H), dtype=complex), rhs).reshape((4,) + S.shape)
        reflected = np.sum(c * stacked(k["basis"](beta, q, H, Y)[0], Y.shape), axis=0)
        gamma = np.where(above, k["side"][1](beta, q, Y, S), k["side"][0](beta, q, Y, S)) + reflected
        steady = np.where(above, k["steady"][1](beta, H, Y, S), k["steady"][0](beta, H, Y, S))
        total += (2 / L) * k["factor"](beta) * (gamma - steady)
    return total


# beta_k l of the clamped-free modes, from the project's cantilever (30 modes: the compliance's
# modal sum converges like k^-4)
LAMBDA = np.array([float(eigenvalue(k)) for k in range(1, 31)])


def cantilever_modes(y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Clamped-free modes psi_k(y) (int psi^2 = length; xi from the clamp) and omega_k, in the
    form (cosh x - sigma sinh x) = ((1 - sigma) e^x + (1 + sigma) e^-x)/2 that does not overflow."""
    lam = LAMBDA
    x = lam[:, None] * (TIP + P.length - y[None, :]) / P.length
    one_minus_sigma = ((np.sin(lam) - np.cos(lam) - np.exp(-lam)) / (np.sinh(lam) + np.sin(lam)))[:, None]
    sigma = 1 - one_minus_sigma
    psi = 0.5 * (one_minus_sigma * np.exp(x) + (1 + sigma) * np.exp(-x)) - np.cos(x) + sigma * np.sin(x)
    return psi, (lam / P.length) ** 2 * np.sqrt(EI / MASS)


def galerkin(k: dict, omega: complex, size: int, points: int, n_max: int, beam: bool) -> np.ndarray:
    t = np.cos((2 * np.arange(1, points + 1) - 1) * np.pi / (2 * points))  # Gauss-Chebyshev nodes
    y = TIP + (1 + t) * WET / 2
    Y, S = np.meshgrid(y, y, indexing="ij")
    T = chebyshev.chebvander(t, size - 1).T
    diagonal = np.eye(points, dtype=bool)
    summed = np.empty(Y.shape, dtype=complex)
    above, below = Y > S, (Y < S)
    summed[above] = k["sum"][1](Y[above], S[above], H, L, X0, ETA)
    summed[below] = k["sum"][0](Y[below], S[below], H, L, X0, ETA)
    h = 1e-7 * WET  # the diagonal of the smooth part: the mean of its two one-sided values
    summed[diagonal] = 0.5 * (k["sum"][1](y + h, y, H, L, X0, ETA) + k["sum"][0](y - h, y, H, L, X0, ETA))
    distance = np.where(diagonal, h, np.abs(Y - S))
    kernel = summed - STOKESLET_LOG * np.log(distance) + remainder(k, omega, Y, S, n_max)
    if beam:
        psi, omega_k = cantilever_modes(y)
        kernel = kernel + 1j * omega * (psi.T / (MASS * P.length * (omega_k**2 - omega**2))) @ psi
    weight = (np.pi / points) * (WET / 2)
    # the log's exact integrals: int int T_i T_j log|t - tau| / sqrt.. sqrt.. = -pi^2 log 2 (i = j = 0),
    # -pi^2/(2i) (i = j >= 1), 0 otherwise; log|y - s| = log(WET/2) + log|t - tau|
    exact = np.diag([-np.pi**2 * np.log(2)] + [-np.pi**2 / (2 * i) for i in range(1, size)])
    exact[0, 0] += np.pi**2 * np.log(WET / 2)
    return weight**2 * (T @ kernel @ T.T) + STOKESLET_LOG * (WET / 2) ** 2 * exact


COARSE, FINE = (6, 32, 101), (8, 48, 200)  # (basis size, quadrature points, largest n)


def zeros(block: str, fine: bool) -> list[float]:
    """The family's zeros s < 100: scanned at the coarse resolution in steps of 0.25 1/s (and of
    0.01 around 44.5; at 0.5 the zero at 20.04, next to a pole, is missed), then, with ``fine``,
    polished at the fine one."""
    k = pieces(block)

    def det(s: float, resolution: tuple[int, int, int]) -> float:
        sign, log = np.linalg.slogdet(galerkin(k, 1j * s, *resolution, block == "xx").real)
        return sign * np.exp(log - 60)

    def polish(det, root: float) -> float:
        """The fine resolution's zero nearest the coarse one: the narrowest bracket (0.05% up to
        0.5%) with a sign change, and |det| growing away from what Brent finds there."""
        for width in (5e-4, 1e-3, 2e-3, 5e-3):
            lo, hi = root * (1 - width), root * (1 + width)
            if np.sign(det(lo, FINE)) != np.sign(det(hi, FINE)):
                fine = brentq(det, lo, hi, args=(FINE,), xtol=1e-11)
                if abs(det(fine * (1 + 1e-5), FINE)) < abs(det(fine * (1 + 1e-4), FINE)):
                    return fine
        raise ArithmeticError(f"no zero of the fine resolution within 0.5% of {root}")

    grid = np.unique(np.concatenate([np.arange(2.0, 100.0, 0.25), np.linspace(44.3, 44.7, 41)]))
    values = [det(s, COARSE) for s in grid]
    found = []
    for lo, hi, a, b in zip(grid, grid[1:], values, values[1:]):
        if np.sign(a) == np.sign(b):
            continue
        root = brentq(det, lo, hi, args=(COARSE,), xtol=1e-11)
        if abs(det(root * (1 + 1e-5), COARSE)) >= abs(det(root * (1 + 1e-4), COARSE)):
            continue  # |det| falls away from it: a pole (a mode of the tank with no beam)
        if fine:
            root = polish(det, root)
        found.append(root)
    return found


def main() -> None:
    fine = "--coarse" not in sys.argv
    rows = list(csv.DictReader(open(ROOT / "docs" / "fem_convergence.csv")))
    fem = np.array([float(r["cut_extrapolated"]) for r in rows])
    comsol = np.array([float(r["paper_fem"]) for r in rows])
    families = {"beam moves (F_x, odd n)": zeros("xx", fine), "beam at rest (F_y, even n)": zeros("yy", fine)}
    ours = sorted((s, name) for name, found in families.items() for s in found)
    size, points, n_max = FINE if fine else COARSE
    print(f"basis {size}, quadrature {points}, n <= {n_max}; {len(ours)} zeros below 100 1/s")
    print("| order | coupled s (1/s) | family | FEM extrapolated | difference | paper COMSOL | difference |")
    print("|---|---|---|---|---|---|---|")
    worst, unmatched = 0.0, []
    for i, (reference, paper) in enumerate(zip(fem, comsol)):
        s, name = min(ours, key=lambda found: abs(found[0] - reference))
        if abs(s / reference - 1) > 5e-3:
            unmatched.append(i + 1)
            continue
        worst = max(worst, abs(s / reference - 1))
        print(f"| {i + 1} | {s:.4f} | {name} | {reference:.4f} | {s / reference - 1:+.4%} | {paper:.2f} | "
              f"{s / paper - 1:+.2%} |")
    print(f"\nworst difference from the FEM {worst:.3%}; FEM modes with no zero within 0.5%: {unmatched or 'none'}")


if __name__ == "__main__":
    main()
