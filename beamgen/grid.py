"""Parameter grids for `beamgen sweep`: --vary specs, per-point continuation, tables.

A grid is the Cartesian product of the --vary ranges. The last one is the continuation axis:
for every combination of the others the modes are solved at its first value (certified) and
continued along it by the one tracker of every model (beamgen.tracking).
A point where that fails is recorded with its status; the rest of the grid goes on.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import ArrayLike

from .parallel import run_tasks
from .parameters import CONTAINERS, BeamInFluid, ParameterError, parameter_class
from .table import mode_rows
from .tracking import Tracked


@dataclass(frozen=True)
class Vary:
    """One --vary NAME=START:STOP:COUNT[:log] range."""

    name: str
    values: tuple[float, ...]

    @classmethod
    def parse(cls, text: str, known: set[str]) -> Vary:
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


def check_corners(base: BeamInFluid, ranges: list[Vary], model: str, container: str = "tank") -> None:
    """Refuse a grid that leaves the allowed parameter region before anything is solved.
    Every parameter constraint is linear (x > 0, immersion <= length, 0 < position <
    tank_width, ...), so the region is convex and the corners of the box of ranges decide.
    Model tank's immersion has a floor above 0 (beamgen.tank.operator.check_wetted), and
    models tank and paper track no mode from or to immersion 0. Model plate in open fluid
    (``container``) has no walls to clear."""
    for corner in itertools.product(*[(min(r.values), max(r.values)) for r in ranges]):
        point = {r.name: float(v) for r, v in zip(ranges, corner)}
        try:
            here = replace(base, **point)
            if model in ("tank", "paper"):
                here.check_planar(model)
            if model == "fem3d":
                from .fem3d.mesh import check_geometry

                check_geometry(here)
            if model in ("tank", "plate") and here.immersion > 0:
                from .tank.operator import check_wetted

                check_wetted(here)
            if model == "plate" and container == "tank":
                from .plate.operator import check_geometry

                check_geometry(here)
            if model in ("tank", "paper") and here.immersion == 0:
                raise ParameterError(f"model {model} tracks no mode from or to immersion 0 (" + (
                    "the beam leaves the fluid there, and its modes approach it like 1/log(1/immersion)"
                    if model == "tank" else "in vacuo its modes carry no fluid index n to continue")
                    + "); start above 0, or solve immersion 0 alone")
        except ParameterError as exc:
            where = ", ".join(f"{name}={value:g}" for name, value in point.items())
            raise ParameterError(f"the sweep reaches {where}: {exc}") from None


def outer_points(ranges: list[Vary]) -> Iterator[dict[str, float]]:
    """Every combination of all but the last range."""
    for combination in itertools.product(*[r.values for r in ranges[:-1]]):
        yield {r.name: float(v) for r, v in zip(ranges[:-1], combination)}


def _tank_track(parameters, inner: Vary, modes: int, contour=None, hydro: str = "2d", verify: bool = False,
                resolution=None, container: str = "tank") -> Tracked:
    from .tank.solver import lowest, solve
    from .tank.track import track

    found = (solve(parameters, contour, resolution) if contour is not None
             else lowest(parameters, modes, resolution))
    if not found.certificate_complete:
        raise ArithmeticError("the first point's search is not certified complete")
    start = found.modes
    if not start:
        raise ParameterError("the contour holds no mode at the first point")
    return track(parameters, inner.name, inner.values, np.array([m.omega for m in start]), resolution, verify)


def _paper_track(parameters, inner: Vary, modes: int, contour=None, hydro: str = "2d", verify: bool = False,
                 resolution=None, container: str = "tank") -> Tracked:
    from .paper.continuation import track
    from .paper.solver import solve

    start = solve(parameters, modes).modes
    return track(parameters, inner.name, inner.values, start, verify=verify).tracked


def _strip_track(parameters, inner: Vary, modes: int, contour=None, hydro: str = "2d", verify: bool = False,
                 resolution=None, container: str = "tank") -> Tracked:
    from .strip.track import track

    return track(parameters, inner.name, inner.values, list(range(1, modes + 1)), hydro=hydro, verify=verify)


def _plate_track(parameters, inner: Vary, modes: int, contour=None, hydro: str = "2d", verify: bool = False,
                 resolution=None, container: str = "tank") -> Tracked:
    """``resolution``: a beamgen.plate.operator.Resolution (None: the default, raised per mode);
    ``container``: the tank of the parameters, "open" fluid or the "half-space" (beamgen.plate.operator)."""
    from .plate.track import track

    return track(parameters, inner.name, inner.values, modes, resolution, container, verify)


def _fem3d_track(parameters, inner: Vary, modes: int, contour=None, hydro: str = "2d", verify: bool = False,
                 resolution=None, container: str = "tank") -> Tracked:
    """``resolution``: a beamgen.fem3d.track.Mesh3d (None: its defaults)."""
    from .fem3d.track import track

    return track(parameters, inner.name, inner.values, modes, resolution)


TRACKS: dict[str, Callable[..., Tracked]] = {"tank": _tank_track, "paper": _paper_track, "strip": _strip_track,
                                             "fem3d": _fem3d_track, "plate": _plate_track}
# (rows of the point that a task verifies, the task): beamgen.tracking.Point.verification
Task = tuple[list[int], Callable[[], list[float]]]


def sweep_point(model: str, base: BeamInFluid, point: dict[str, float], inner: Vary, modes: int,
                contour=None, hydro: str = "2d", verify: bool = False,
                resolution=None, container: str = "tank") -> tuple[list[dict], list[Task]]:
    """The rows of one outer point, its modes continued along the inner range, and (with
    ``verify``) the tasks that verify their roots; a failure (a bad parameter value, no
    convergence) becomes that point's status, not an exception."""
    try:
        parameters = replace(base, **point, **{inner.name: inner.values[0]})
        result = TRACKS[model](parameters, inner, modes, contour, hydro, verify, resolution, container)
        width = result.omega.shape[1]
        tasks = [([i * width + int(k) for k in columns], task) for i, columns, task in result.verifications]
        return mode_rows(point, inner.name, inner.values, result.omega, result.status), tasks
    except (ParameterError, ArithmeticError, RuntimeError, np.linalg.LinAlgError) as exc:
        empty = np.full((len(inner.values), modes), np.nan, dtype=complex)
        reason = str(exc).splitlines()[0][:120] if str(exc) else type(exc).__name__
        return mode_rows(point, inner.name, inner.values, empty, np.full(empty.shape, f"failed: {reason}")), []


def verify_rows(rows: list[dict], tasks: list[Task], client=None, workers: int | None = None) -> None:
    """Give every row its ``residual`` (NaN where it has no root or cannot be verified): the
    tasks run in parallel, on the Dask ``client`` where there is one, else in a pool of
    ``workers`` processes (beamgen.parallel.run_tasks), else here (one task, or workers 1 or None)."""
    results = run_tasks([task for _, task in tasks], client, workers)
    for row in rows:
        row["residual"] = math.nan
    for (indices, _), values in zip(tasks, results):
        for index, value in zip(indices, values):
            rows[index]["residual"] = float(value)


def run(model: str, base: BeamInFluid, ranges: list[Vary], modes: int, scheduler: str | None = None,
        workers: int | None = None, progress: Callable[[int], None] | None = None, contour=None,
        hydro: str = "2d", verify: bool = False, resolution=None, container: str = "tank") -> list[dict]:
    """Every row of the grid, in grid order. ``scheduler``: None (in this process), "local"
    (a new Dask LocalCluster of ``workers`` processes) or the address of a running Dask
    scheduler ("tcp://host:port"). One task per outer point; the rows are the same either way.
    ``verify``: a ``residual`` column, verified in parallel over the grid's points
    (:func:`verify_rows`: on the Dask cluster, else in ``workers`` processes)."""
    points = list(outer_points(ranges))
    inner = ranges[-1]
    tick = progress or (lambda count: None)

    def gathered(parts: list[tuple[list[dict], list[Task]]]) -> tuple[list[dict], list[Task]]:
        rows: list[dict] = []
        tasks: list[Task] = []
        for part_rows, part_tasks in parts:
            tasks += [([len(rows) + i for i in indices], task) for indices, task in part_tasks]
            rows += part_rows
        return rows, tasks

    if scheduler is None:
        parts = []
        for point in points:
            parts.append(sweep_point(model, base, point, inner, modes, contour, hydro, verify, resolution,
                                     container))
            tick(len(inner.values))
        rows, tasks = gathered(parts)
        if verify:
            verify_rows(rows, tasks, workers=workers)
        return rows
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise ParameterError("--scheduler needs Dask: pip install 'beamgen[dask]'") from None
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1) if scheduler == "local" else None
    try:
        with Client(cluster or scheduler, timeout="20s") as client:
            futures = client.map(sweep_point, [model] * len(points), [base] * len(points), points,
                                 [inner] * len(points), [modes] * len(points), [contour] * len(points),
                                 [hydro] * len(points), [verify] * len(points), [resolution] * len(points),
                                 [container] * len(points), pure=False)
            for _ in as_completed(futures):
                tick(len(inner.values))
            rows, tasks = gathered(client.gather(futures))
            if verify:
                verify_rows(rows, tasks, client)
            return rows
    except OSError as exc:
        raise ParameterError(f"--scheduler {scheduler}: cannot connect ({exc})") from None
    finally:
        if cluster is not None:
            cluster.close()


def sweep(parameters: BeamInFluid | None = None, *, model: str = "tank", vary: Mapping[str, ArrayLike],
          modes: int = 3, scheduler: str | None = None, workers: int | None = None, contour=None,
          hydro: str = "2d", verify: bool = False, resolution=None, container: str = "tank") -> list[dict]:
    """The lowest ``modes`` modes (or those in ``contour``) tracked over a grid of parameters.

    Parameters
    ----------
    parameters : TankParameters or StripParameters, optional
        The fixed values (default: the paper's case in the model's parameter class).
    model : {"tank", "paper", "strip", "fem3d", "plate"}
        fem3d tracks beam modes 1..``modes`` (beamgen.fem3d.track). Every model's modes are
        followed by the one tracker (beamgen.tracking): a secant
        predictor, the model's corrector, a disk count that certifies each step, no two modes on
        one root, failing steps subdivided, and a lost mode found again by the model's search.
    vary : mapping of parameter name to values
        The grid is their product; the last one is the continuation axis.
    modes : int
        Modes tracked from the first value of the continuation axis.
    scheduler, workers
        None (in this process), "local" (a Dask LocalCluster of ``workers`` processes) or a
        running scheduler's "tcp://host:port". With no scheduler, ``workers`` processes verify
        (default 1, here; a script that asks for more needs an ``if __name__ == "__main__":``
        guard, as spawned processes import it again).
    verify : bool
        Add a ``residual`` column, each root's residual recomputed in high precision (the
        model's own, as ``beamgen.solve`` reports it), in parallel over the grid's points.
    contour : beamgen.roots.Box, optional
        tank only: track every mode in this rectangle at the first point (a beam mode, say)
        in place of the lowest ``modes``; ``modes`` then only shapes a failed point's rows.
    hydro : {"2d", "3d", "thick"}
        strip only: the hydrodynamic function (beamgen.strip.hydrodynamic.HYDRO).
    resolution : a tank.operator or plate.operator Resolution, or a fem3d.track.Mesh3d, optional
        tank: the discretisation at every point (a coarse one for a quick look); default,
        each mode's n_max raised to resolve its Stokes layer and the quadrature until T is passive.
        fem3d: the mesh at every point (default Mesh3d(): order 2, 2 grading levels, about 1e-2
        from the converged values; docs/three_d.md). plate: its resolution at every point
        (default: each mode's series raised to its Stokes layer).
    container : {"tank", "open", "half-space"}
        plate only: the tank of the parameters (default), open fluid (no side walls, over the
        bottom) or the half-space (open, no bottom).

    Returns
    -------
    list of dict
        One row per point and mode, in grid order: the varied parameters, ``mode``,
        ``omega_re``, ``omega_im``, ``frequency_hz``, ``quality_factor``, ``status``
        (``ok``, ``no-convergence``, ``uncertified``, ``repeated``, ``out-of-order``,
        ``outside-fit``, ``outside-table``, ``layer-unresolved``, ``not-passive`` or
        ``failed: <reason>``) and, with ``verify``, ``residual``.
    """
    if model not in TRACKS:
        raise ParameterError(f"sweep: model must be one of {', '.join(TRACKS)}, got {model!r}")
    base = parameter_class(model)() if parameters is None else parameters
    known = set(base.to_dict())
    ranges = []
    for name, values in vary.items():
        if name not in known:
            raise ParameterError(f"sweep: unknown parameter {name!r}; known: {', '.join(sorted(known))}")
        values = tuple(float(v) for v in np.atleast_1d(values))
        if not values or not all(math.isfinite(v) for v in values):
            raise ParameterError(f"sweep: {name} needs one or more finite values")
        ranges.append(Vary(name, values))
    if not ranges:
        raise ParameterError("sweep: vary at least one parameter")
    if contour is not None and model != "tank":
        raise ParameterError("sweep: contour applies to model tank only")
    if resolution is not None and model not in ("tank", "fem3d", "plate"):
        raise ParameterError("sweep: resolution applies to model tank, fem3d or plate only")
    if container != "tank" and model != "plate":
        raise ParameterError("sweep: container applies to model plate only")
    if container not in CONTAINERS:
        raise ParameterError(f"sweep: container must be one of {', '.join(CONTAINERS)}, got {container!r}")
    if verify and model == "fem3d":
        raise ParameterError("sweep: verify does not apply to model fem3d (its residual is each mode's backward error, "
                             "in double precision)")
    from .strip.hydrodynamic import check_hydro

    check_hydro(model, hydro)
    check_corners(base, ranges, model, container)
    return run(model, base, ranges, modes, scheduler, workers, contour=contour, hydro=hydro, verify=verify,
               resolution=resolution, container=container)
