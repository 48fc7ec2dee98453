"""Parameter grids for `beamgen sweep`: --vary specs, per-point continuation, tables.

A grid is the Cartesian product of the --vary ranges. The last one is the continuation axis:
for every combination of the others the modes are solved at its first value (certified for
the tank model) and continued along it (beamgen.sweep.track for the tank, beamgen.strip.track
for the strip model). A point where that fails is recorded with its status; the rest of the
grid goes on.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Callable, Iterator

import numpy as np

from .parameters import BeamInFluid, ParameterError

COLUMNS = ("mode", "omega_re", "omega_im", "frequency_hz", "quality_factor", "status")


@dataclass(frozen=True)
class Vary:
    """One --vary NAME=START:STOP:COUNT[:log] range."""

    name: str
    values: tuple[float, ...]

    @classmethod
    def parse(cls, text: str, known: set[str]) -> "Vary":
        name, sep, spec = text.partition("=")
        name = name.strip()
        parts = spec.split(":")
        if not sep or not name or len(parts) not in (3, 4) or (len(parts) == 4 and parts[3] not in ("lin", "log")):
            raise ParameterError(f"--vary expects NAME=START:STOP:COUNT[:lin|log], got {text!r}")
        if name not in known:
            raise ParameterError(f"--vary: unknown parameter {name!r}; known: {', '.join(sorted(known))}")
        try:
            start, stop, count = float(parts[0]), float(parts[1]), int(parts[2])
        except ValueError:
            raise ParameterError(f"--vary {text!r}: START and STOP must be numbers and COUNT an integer") from None
        if not (math.isfinite(start) and math.isfinite(stop)) or not 1 <= count <= 100_000:
            raise ParameterError(f"--vary {text!r}: START, STOP must be finite and COUNT in [1, 100000]")
        if len(parts) == 4 and parts[3] == "log":
            if start <= 0 or stop <= 0:
                raise ParameterError(f"--vary {text!r}: a log range needs START and STOP > 0")
            return cls(name, tuple(np.geomspace(start, stop, count)))
        return cls(name, tuple(np.linspace(start, stop, count)))


def check_corners(base: BeamInFluid, ranges: list[Vary]) -> None:
    """Refuse a grid that leaves the allowed parameter region before anything is solved.
    Every parameter constraint is linear (x > 0, immersion <= length, 0 < position <
    tank_width, ...), so the region is convex and the corners of the box of ranges decide."""
    for corner in itertools.product(*[(min(r.values), max(r.values)) for r in ranges]):
        point = {r.name: float(v) for r, v in zip(ranges, corner)}
        try:
            replace(base, **point)
        except ParameterError as exc:
            where = ", ".join(f"{name}={value:g}" for name, value in point.items())
            raise ParameterError(f"--vary reaches {where}: {exc}") from None


def outer_points(ranges: list[Vary]) -> Iterator[dict[str, float]]:
    """Every combination of all but the last range."""
    for combination in itertools.product(*[r.values for r in ranges[:-1]]):
        yield {r.name: float(v) for r, v in zip(ranges[:-1], combination)}


def _rows(point: dict[str, float], inner: Vary, omegas: np.ndarray, status: np.ndarray) -> list[dict]:
    rows = []
    for i, value in enumerate(inner.values):
        for k in range(omegas.shape[1]):
            w = omegas[i, k]
            good = status[i, k] == "ok"
            rows.append({**point, inner.name: float(value), "mode": k + 1,
                         "omega_re": w.real if good else math.nan, "omega_im": w.imag if good else math.nan,
                         "frequency_hz": w.real / (2 * math.pi) if good else math.nan,
                         "quality_factor": w.real / (2 * w.imag) if good and w.imag != 0 else math.nan,
                         "status": str(status[i, k])})
    return rows


def _tank_track(parameters, inner: Vary, modes: int) -> tuple[np.ndarray, np.ndarray]:
    from .solver import solve
    from .sweep import track

    start = solve(parameters, modes).modes
    result = track(parameters, inner.name, inner.values, start)
    return result.omega, result.status


def _strip_track(parameters, inner: Vary, modes: int) -> tuple[np.ndarray, np.ndarray]:
    from .strip import track

    result = track(parameters, inner.name, inner.values, list(range(1, modes + 1)))
    return result.omega, result.status


TRACKS: dict[str, Callable] = {"tank": _tank_track, "strip": _strip_track}


def sweep_point(model: str, base: BeamInFluid, point: dict[str, float], inner: Vary, modes: int) -> list[dict]:
    """The rows of one outer point: its modes continued along the inner range; a failure
    (a bad parameter value, no convergence) becomes that point's status, not an exception."""
    try:
        parameters = replace(base, **point, **{inner.name: inner.values[0]})
        omegas, status = TRACKS[model](parameters, inner, modes)
        return _rows(point, inner, omegas, status)
    except (ParameterError, ArithmeticError, RuntimeError, np.linalg.LinAlgError) as exc:
        empty = np.full((len(inner.values), modes), np.nan, dtype=complex)
        reason = str(exc).splitlines()[0][:120] if str(exc) else type(exc).__name__
        return _rows(point, inner, empty, np.full(empty.shape, f"failed: {reason}"))


def write_table(rows: list[dict], names: list[str], path: Path) -> None:
    """CSV, or Parquet when the name ends in .parquet (needs pyarrow)."""
    columns = names + list(COLUMNS)
    if path.suffix == ".parquet":
        try:
            import pyarrow as pa
            import pyarrow.parquet as pq
        except ImportError:
            raise ParameterError("--out *.parquet needs pyarrow (pip install pyarrow); or write .csv") from None
        pq.write_table(pa.table({c: [r[c] for r in rows] for c in columns}), path)
        return
    import csv

    with open(path, "w", newline="", encoding="utf-8") as handle:
        out = csv.writer(handle)
        out.writerow(columns)
        for r in rows:
            out.writerow(["" if isinstance(r[c], float) and math.isnan(r[c]) else
                          (f"{r[c]:.10g}" if isinstance(r[c], float) else r[c]) for c in columns])


def plot(rows: list[dict], names: list[str], path: Path) -> None:
    """|omega| of every tracked mode against the continuation parameter, one line per outer
    point and mode (log axes where the values are positive)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    inner, outer = names[-1], names[:-1]
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    keys = sorted({(tuple(r[n] for n in outer), r["mode"]) for r in rows})
    for key in keys:
        mine = [r for r in rows if (tuple(r[n] for n in outer), r["mode"]) == key]
        x = np.array([r[inner] for r in mine])
        y = np.abs(np.array([r["omega_re"] + 1j * r["omega_im"] for r in mine]))
        label = f"mode {key[1]}" + "".join(f", {n}={v:g}" for n, v in zip(outer, key[0]))
        ax.plot(x, y, label=label if len(keys) <= 12 else None)
    if all(r[inner] > 0 for r in rows):
        ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(inner)
    ax.set_ylabel("|omega| (rad/s)")
    if len(keys) <= 12:
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def run(model: str, base: BeamInFluid, ranges: list[Vary], modes: int, scheduler: str | None = None,
        workers: int | None = None, progress: Callable[[int], None] | None = None) -> list[dict]:
    """Every row of the grid, in grid order. ``scheduler``: None (in this process), "local"
    (a new Dask LocalCluster of ``workers`` processes) or the address of a running Dask
    scheduler ("tcp://host:port"). One task per outer point; the rows are the same either way."""
    points = list(outer_points(ranges))
    inner = ranges[-1]
    tick = progress or (lambda count: None)
    if scheduler is None:
        rows: list[dict] = []
        for point in points:
            rows += sweep_point(model, base, point, inner, modes)
            tick(len(inner.values))
        return rows
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise ParameterError("--scheduler needs Dask: pip install 'beamgen[dask]'") from None
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1) if scheduler == "local" else None
    try:
        with Client(cluster or scheduler, timeout="20s") as client:
            futures = client.map(sweep_point, [model] * len(points), [base] * len(points), points,
                                 [inner] * len(points), [modes] * len(points), pure=False)
            for _ in as_completed(futures):
                tick(len(inner.values))
            return [row for part in client.gather(futures) for row in part]
    except OSError as exc:
        raise ParameterError(f"--scheduler {scheduler}: cannot connect ({exc})") from None
    finally:
        if cluster is not None:
            cluster.close()
