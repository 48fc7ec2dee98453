"""Does the tail's batched count flag exactly the indices that hold roots? (solver.search_tail,
index_range.tail_end, INDEX_CAP.)

    python studies/tail_count.py [--upto N]

For the beam at 7.1 and 6 mm, immersed 10.2 and 3 mm, every index beyond the stop up to N
(default INDEX_CAP = 400) is searched again one by one, and the indices holding roots are
compared with those the batch flagged. About a minute per case for N = 400.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from index_cases import roots_of_index  # noqa: E402

from beamgen import TankParameters  # noqa: E402
from beamgen.paper.index_range import INDEX_CAP  # noqa: E402
from beamgen.paper.solver import search  # noqa: E402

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
    upto = int(argv[argv.index("--upto") + 1]) if "--upto" in argv else INDEX_CAP
    for parameters, radius in TAIL_CASES:
        tail_check(parameters, radius, upto)
    return 0

if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
