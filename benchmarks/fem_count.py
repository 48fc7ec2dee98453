"""The cost of the finite-element count against the solve itself, side by side.

    python benchmarks/fem_count.py [LEVEL ...]      (default levels 16 32)

For each mesh level and case, solve_fem without the count and with it, best of two runs
each, on the paper's case. Writes docs/fem_count.md, keeping the rows of levels not rerun.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from beamgen import TankParameters  # noqa: E402
from beamgen.fem.eigen import solve_fem  # noqa: E402

CASES = [(0j, 24), (0j, 3), (240 + 28j, 1), (240 + 28j, 2)]  # (target rad/s, modes)


def best_time(run, repeat: int = 2):
    best, result = float("inf"), None
    for _ in range(repeat):
        start = time.perf_counter()
        result = run()
        best = min(best, time.perf_counter() - start)
    return best, result


def kept_rows(path: Path, levels: list[int]) -> list[str]:
    """The table rows already in ``path`` for other levels (a level is the row's first cell)."""
    if not path.exists():
        return []
    rows = [line for line in path.read_text(encoding="utf-8").splitlines() if line.startswith("| ")]
    return [r for r in rows if r.split("|")[1].strip().isdigit() and int(r.split("|")[1]) not in levels]


def main(levels: list[int]) -> None:
    p = TankParameters()
    out = ROOT / "docs" / "fem_count.md"
    rows = kept_rows(out, levels)
    for level in levels:
        for target, modes in CASES:
            plain, _ = best_time(lambda: solve_fem(p, modes, level, target, count=False))
            counted, result = best_time(lambda: solve_fem(p, modes, level, target))
            c = result.count
            rows.append(f"| {level} | {result.unknowns} | {target:g} | {modes} | {result.radius:.4g} | {c.counted} | "
                        f"{c.found} | {'yes' if c.resolved else 'NO'} | {c.points} | {c.factorisations} | "
                        f"{plain:.2f} | {counted:.2f} | {counted / plain:.2f} |")
            print(rows[-1], flush=True)
    text = ["# The finite-element count: what it costs", "",
            "Written by `python benchmarks/fem_count.py [LEVEL ...]` (`make bench` runs levels 16 and 32;",
            "each run replaces the rows of its levels).",
            "The paper's case; times are the best of two runs on one machine, so only their ratio carries over.",
            "`solve` is `solve_fem(..., count=False)` (`--no-count`), `solve + count` the default. Points and",
            "factorisations are those of the count that was kept (a first try on at most 8 points, then ARPACK",
            "asked for four times as many eigenvalues and up to 32 points).", "",
            "| cells | unknowns | target (rad/s) | modes | disc radius (rad/s) | counted | found | resolved | points "
            "| LUs | solve (s) | solve + count (s) | ratio |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
            *sorted(rows, key=lambda r: int(r.split("|")[1])), ""]
    out.write_text("\n".join(text), encoding="utf-8")


if __name__ == "__main__":
    main([int(v) for v in sys.argv[1:]] or [16, 32])
