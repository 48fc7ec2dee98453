"""Tracked modes as rows, and the one writer of those rows (CSV, or Parquet with pyarrow).

A row is one parameter point and one mode: the varied parameters, ``mode`` (its order, from
1), the model's own columns (the tank model's ``n``), ``omega_re``, ``omega_im`` (rad/s),
``frequency_hz`` = Re(omega)/2 pi, ``quality_factor`` = Re(omega)/(2 Im(omega)) and
``status``; omega's columns are NaN (an empty CSV cell) where the status is not one of VALUED.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from .parameters import ParameterError

# A certified point of the coupled tank model whose series does not resolve the Stokes layer
# (its n_max, Operator.layer_resolution; beamgen.tank.track): its root is kept, marked.
LAYER_UNRESOLVED = "layer-unresolved"
# A step of the coupled tank model whose operator is not shown passive (its steady tail's
# margin <= 0, beamgen.tank.operator.Operator.passivity_margin): not certified, its root left out.
NOT_PASSIVE = "not-passive"
VALUED = ("ok", LAYER_UNRESOLVED)  # the statuses whose rows carry their omega
# A certified point of the strip model whose Reynolds number lies outside where its Gamma holds
# (beamgen.strip.track): the tracker keeps its root, a table leaves it out.
OUTSIDE_FIT = "outside-fit"
CERTIFIED = (*VALUED, OUTSIDE_FIT)  # the statuses of certified roots (beamgen.tracking)


def mode_rows(point: Mapping[str, float], name: str, values: Sequence[float], omegas: NDArray[np.complex128],
              status: NDArray[np.str_], extra: Mapping[str, Sequence] | None = None) -> list[dict]:
    """Rows of modes (columns of ``omegas``) tracked along ``name`` = ``values`` (its rows)
    at the fixed ``point``; ``extra``: per-mode columns such as the tank model's n."""
    rows = []
    for i, value in enumerate(values):
        for k in range(omegas.shape[1]):
            w = complex(omegas[i, k])  # plain floats in the rows, not NumPy scalars
            good = status[i, k] in VALUED
            rows.append({**point, name: float(value), "mode": k + 1,
                         **{column: per_mode[k] for column, per_mode in (extra or {}).items()},
                         "omega_re": w.real if good else math.nan, "omega_im": w.imag if good else math.nan,
                         "frequency_hz": w.real / (2 * math.pi) if good else math.nan,
                         # an undamped mode (no fluid) has Q infinite, written inf
                         "quality_factor": (w.real / (2 * w.imag) if w.imag != 0 else math.inf) if good else math.nan,
                         "status": str(status[i, k])})
    return rows


def write_table(rows: list[dict], path: Path) -> None:
    """The rows, columns in their order, as CSV (floats to 10 digits), or as Parquet when the
    name ends in .parquet (needs pyarrow)."""
    columns = list(rows[0]) if rows else []
    if path.suffix == ".parquet":
        try:
            import pyarrow as pa
            import pyarrow.parquet as pq
        except ImportError:
            raise ParameterError("--out *.parquet needs pyarrow (pip install pyarrow); or write .csv") from None
        pq.write_table(pa.table({c: [r[c] for r in rows] for c in columns}), path)
        return
    with open(path, "w", newline="", encoding="utf-8") as handle:
        out = csv.writer(handle)
        out.writerow(columns)
        for r in rows:
            out.writerow(["" if isinstance(r[c], float) and math.isnan(r[c]) else
                          (f"{r[c]:.10g}" if isinstance(r[c], float) else r[c]) for c in columns])


__all__ = ["CERTIFIED", "LAYER_UNRESOLVED", "NOT_PASSIVE", "OUTSIDE_FIT", "VALUED", "mode_rows", "write_table"]
