"""The finite-element reference on the paper's case: mesh convergence and time per level,
with the wetted beam as a cut (zero thickness) and as a slot of its thickness, and Table 1
four ways (our analytic model, the two FEM variants, the paper's two columns).

    python benchmarks/fem_study.py [LEVEL ...]      (default levels 16 32 64 128)

Writes docs/fem_convergence.md and docs/fem_convergence.csv. Discretisation error per mode
is estimated by Richardson extrapolation from the three finest levels (observed order
p = log2(|w1 - w2|/|w2 - w3|), w* = w3 + (w3 - w2)/(2^p - 1)); where the changes do not
shrink the estimate falls back to |w3 - w2|.
"""

from __future__ import annotations

import csv
import math
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from beamgen import TankParameters  # noqa: E402
from beamgen.cantilever import angular_frequency  # noqa: E402
from beamgen.fem.eigen import beam_modes, lowest  # noqa: E402
from beamgen.fem.model import assemble  # noqa: E402
from beamgen.paper.solver import solve  # noqa: E402
from beamgen.paper.table1 import TABLE1_FEM, TABLE1_PRESENT  # noqa: E402

MODES = 24


def extrapolate(w1: float, w2: float, w3: float) -> tuple[float, float, float]:
    """(extrapolated value, observed order, error estimate of w3)."""
    d12, d23 = abs(w2 - w1), abs(w3 - w2)
    if d23 == 0:
        return w3, math.inf, 0.0
    if d12 <= d23:  # not yet in the asymptotic range: no extrapolation
        return w3, math.nan, d23
    order = math.log2(d12 / d23)
    limit = w3 + (w3 - w2) / (2**order - 1)
    return limit, order, abs(w3 - limit)


def converge(p: TankParameters, levels: list[int], shape: str) -> dict:
    """The lowest MODES decay rates at each level, the time per level and the extrapolation."""
    rows, seconds, unknowns = {}, {}, {}
    for N in levels:
        start = time.perf_counter()
        pencil = assemble(p, N, shape)
        found = lowest(pencil, MODES)
        seconds[N] = time.perf_counter() - start
        unknowns[N] = pencil.A.shape[0]
        rows[N] = np.array([m.omega.imag for m in found])
        print(f"{shape} N = {N:4d}: {unknowns[N]:7d} unknowns, {seconds[N]:6.1f} s, "
              f"{sum(abs(m.omega.real) > 0 for m in found)} not purely damped", flush=True)
    estimates = [extrapolate(*(rows[N][i] for N in levels[-3:])) for i in range(MODES)]
    return {"rows": rows, "seconds": seconds, "unknowns": unknowns,
            "limit": np.array([e[0] for e in estimates]), "order": [e[1] for e in estimates]}


def convergence_lines(study: dict, levels: list[int], title: str) -> list[str]:
    rows, limit = study["rows"], study["limit"]
    lines = [f"### {title}", "",
             "| level (cells across) | " + " | ".join(str(N) for N in levels) + " |",
             "|---|" + "---|" * len(levels),
             "| unknowns | " + " | ".join(str(study["unknowns"][N]) for N in levels) + " |",
             f"| time to {MODES} modes, ratio to level {levels[0]} | "
             + " | ".join(f"{study['seconds'][N] / study['seconds'][levels[0]]:.1f}" for N in levels) + " |",
             "",
             "| order | " + " | ".join(f"N = {N}" for N in levels)
             + f" | extrapolated | observed order | est. error N = {levels[-1]} | est. error N = {levels[-2]} |",
             "|---|" + "---|" * (len(levels) + 4)]
    errors = {N: np.abs(rows[N] - limit) / limit for N in levels[-2:]}
    for i in range(MODES):
        lines.append(f"| {i + 1} | " + " | ".join(f"{rows[N][i]:.3f}" for N in levels)
                     + f" | {limit[i]:.3f} | {study['order'][i]:.2f} | {100 * errors[levels[-1]][i]:.3f}% "
                       f"| {100 * errors[levels[-2]][i]:.3f}% |")
    lines += ["", f"Worst estimated discretisation error: {100 * errors[levels[-1]].max():.3f}% at N = {levels[-1]}, "
                  f"{100 * errors[levels[-2]].max():.3f}% at N = {levels[-2]}.", ""]
    return lines


def main(levels: list[int]) -> int:
    p = TankParameters()
    cut = converge(p, levels, "cut")
    slot = converge(p, levels, "slot")
    analytic = solve(p, MODES)
    ours = [abs(m.omega) for m in analytic.modes]
    beam_levels = levels[:-1]
    beams = {N: beam_modes(assemble(p, N), p, 2) for N in beam_levels}
    vacuo = [angular_frequency(k, p.E, p.width, p.thickness, p.rho_beam, p.length) for k in (1, 2)]

    out = ROOT / "docs"
    with open(out / "fem_convergence.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["order"] + [f"cut_N{N}" for N in levels] + ["cut_extrapolated"]
                        + [f"slot_N{N}" for N in levels] + ["slot_extrapolated", "analytic_tank", "analytic_n",
                                                            "paper_present", "paper_fem"])
        for i in range(MODES):
            writer.writerow([i + 1] + [f"{cut['rows'][N][i]:.6f}" for N in levels] + [f"{cut['limit'][i]:.6f}"]
                            + [f"{slot['rows'][N][i]:.6f}" for N in levels] + [f"{slot['limit'][i]:.6f}"]
                            + [f"{ours[i]:.6f}", analytic.modes[i].n, TABLE1_PRESENT[i], TABLE1_FEM[i]])
    lines = ["# Finite-element reference: the paper's case", "",
             "Made by `python benchmarks/fem_study.py " + " ".join(map(str, levels)) + "` (run by `make bench`).",
             "Decay rates s (1/s) of the purely damped modes omega = j s, sorted by |omega|. `cut`: the wetted",
             "beam is a line cut into the mesh (zero thickness); `slot`: a slot of the beam's thickness.", "",
             "## Mesh convergence", ""]
    lines += convergence_lines(cut, levels, "Beam as a cut")
    lines += convergence_lines(slot, levels, "Beam as a slot of its thickness")
    lines += ["## Table 1 four ways", "",
              "| order | analytic model (ours), (n) | FEM cut | FEM slot | paper Present | paper FEM (COMSOL) "
              "| cut - COMSOL | slot - Present |",
              "|---|---|---|---|---|---|---|---|"]
    for i in range(MODES):
        c, s_ = cut["limit"][i], slot["limit"][i]
        lines.append(f"| {i + 1} | {ours[i]:.2f} ({analytic.modes[i].n}) | {c:.3f} | {s_:.3f} "
                     f"| {TABLE1_PRESENT[i]:.2f} "
                     f"| {TABLE1_FEM[i]:.2f} | {100 * (c / TABLE1_FEM[i] - 1):+.2f}% "
                     f"| {100 * (s_ / TABLE1_PRESENT[i] - 1):+.2f}% |")
    worst_cut = max(abs(cut["limit"][i] / TABLE1_FEM[i] - 1) for i in range(MODES))
    worst_slot = max(abs(slot["limit"][i] / TABLE1_PRESENT[i] - 1) for i in range(MODES))
    lines += ["", f"Largest |cut - COMSOL|: {100 * worst_cut:.2f}%; largest |slot - Present|: {100 * worst_slot:.2f}%.",
              "", "## Beam-dominated modes (beam as a cut)", "",
              "| k | in vacuo (rad/s) | " + " | ".join(f"N = {N}" for N in beam_levels)
              + " | f (Hz) | Q | beam share |",
              "|---|---|" + "---|" * (len(beam_levels) + 3)]
    for k in range(2):
        last = beams[beam_levels[-1]][k]
        lines.append(f"| {k + 1} | {vacuo[k]:.2f} | "
                     + " | ".join(f"{beams[N][k].omega.real:.2f} + {beams[N][k].omega.imag:.2f}j" for N in beam_levels)
                     + f" | {last.omega.real / (2 * math.pi):.2f} | {last.omega.real / (2 * last.omega.imag):.2f} "
                       f"| {last.beam_share:.3f} |")
    (out / "fem_convergence.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main([int(a) for a in sys.argv[1:]] or [16, 32, 64, 128]))
