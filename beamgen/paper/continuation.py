"""Tracking the paper model's modes as one parameter varies (Figures 3-4 of the paper), by the
shared tracker (beamgen.tracking) on :class:`PaperPoint`.

Each mode keeps its fluid index n. Its corrector is Newton on D(.; n) (all tracked modes in one
batched evaluation per step), its disk counts the argument principle on D(.; n), and its search,
for a mode the continuation lost, the certified search of a square for that n
(beamgen.paper.box_search.search_box).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from functools import partial
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..parameters import TankParameters
from ..roots import Box, batched_newton, circle_counts
from ..table import mode_rows, write_table
from ..tracking import REPEATED, Rows, Tracked, Tracker, failures, search_squares, with_mirrors
from .box_search import search_box as search_square
from .box_search import tank_residual
from .model import TankModel

if TYPE_CHECKING:
    from ..mode import Mode


@dataclass(frozen=True)
class Track:
    name: str
    n: NDArray[np.int64]  # per mode
    tracked: Tracked

    @property
    def values(self) -> NDArray[np.float64]:
        return self.tracked.values

    @property
    def omega(self) -> NDArray[np.complex128]:
        return self.tracked.omega

    @property
    def status(self) -> NDArray[np.str_]:
        return self.tracked.status

    @property
    def certified(self) -> NDArray[np.bool_]:
        return self.tracked.certified


class PaperPoint:
    """The paper model at one parameter point, its modes' indices ``n`` (per row)."""

    def __init__(self, parameters: TankParameters, n: NDArray[np.int64]) -> None:
        self.parameters, self.n = parameters, n
        self.model = TankModel(parameters)
        self.D = self.model.characteristic()

    def correct(self, guess: NDArray[np.complex128], rows: Rows) -> tuple[NDArray[np.complex128], NDArray[np.str_]]:
        """Batched Newton on D/D' (roots.batched_newton). Converged: a step below 1e-13 |z|;
        where D is known to fewer digits (near omega = 0) a smallest step below 1e-8 |z| is
        accepted, as in roots.newton."""
        n = self.n[rows]
        root, converged = batched_newton(lambda w, r: self.D.dlog(w, n[r]), guess, 1e-13, 1e-8, 30)
        return root, failures(converged)

    def count(self, centres: NDArray[np.complex128], radii: NDArray[np.float64], rows: Rows) -> NDArray[np.int64]:
        n = self.n[rows]
        return circle_counts(lambda z, r: self.D.log(z, n[r, None]), lambda z, r: self.D.dlog(z, n[r, None]),
                             centres, radii, points=16)

    def check(self, roots: NDArray[np.complex128], rows: Rows) -> NDArray[np.str_]:
        return np.full(roots.size, "ok")

    def search(self, last: NDArray[np.complex128], reach: NDArray[np.float64], rows: Rows,
               taken: NDArray[np.complex128], move: NDArray[np.float64]
               ) -> tuple[NDArray[np.complex128], NDArray[np.bool_]]:
        def zeros_in(row: int, box: Box) -> list[complex] | None:
            found, counted, located = search_square(self.parameters, box, int(self.n[row]), self.model, verify=False)
            return with_mirrors([m.omega for m in found], box) if counted == located else None

        return search_squares(last, reach, rows, taken, move, zeros_in)

    def verification(self, roots: NDArray[np.complex128], rows: Rows) -> Callable[[], list[float]]:
        return partial(residuals, self.parameters, roots, [int(self.n[r]) for r in rows])


def residuals(parameters: TankParameters, roots: NDArray[np.complex128], n: list[int]) -> list[float]:
    """Each root's 30-digit residual of D(.; n) (beamgen.paper.box_search.tank_residual)."""
    return [tank_residual(parameters, complex(root), index) for root, index in zip(roots, n)]


def track(parameters: TankParameters, name: str, values, modes: list[Mode], verify: bool = False) -> Track:
    """Continue ``modes`` (roots at ``parameters``) along ``name`` = each of ``values``
    (``values[0]`` should be the parameter's value in ``parameters``) by beamgen.tracking;
    ``verify``: each row's residuals to verify (Tracked.verifications)."""
    n = np.array([m.n for m in modes], dtype=np.int64)
    roots = np.array([m.omega for m in modes], dtype=complex)
    result = Tracker(lambda value: PaperPoint(replace(parameters, **{name: value}), n),
                     verify=verify).track(values, roots)
    return Track(name, n, result)


def write_csv(result: Track, path: Path) -> None:
    """One row per parameter value and mode (beamgen.table), with each mode's n."""
    write_table(mode_rows({}, result.name, result.values, result.omega, result.status,
                          {"n": [int(n) for n in result.n]}), path)


def classify(parameters: TankParameters, modes: list[Mode], steps: int = 40) -> list[str]:
    """Mode kind by continuation to zero coupling: each root is continued along load_width
    from its value down to 1e-10 of it. With no load the characteristic function factors into
    the in-vacuo beam determinant times the fluid's mean-velocity factor, so the end point is
    either an in-vacuo cantilever frequency ("beam") or a root of the fluid factor ("fluid").
    A root that cannot be continued keeps Mode.provisional_kind (overdamped or oscillating)."""
    from ..cantilever import frequencies_beyond

    kinds = {id(m): m.provisional_kind for m in modes}
    # one of each root: an index on a node line holds copies of the in-vacuo modes (index_range)
    coupled = [m for i, m in enumerate(modes) if m.n is not None
               and not any(abs(m.omega - o.omega) <= REPEATED * abs(m.omega) for o in modes[:i] if o.n is not None)]
    if coupled:
        width = parameters.effective_load_width
        values = width * np.geomspace(1.0, 1e-10, steps)
        result = track(replace(parameters, load_width=width), "load_width", values, coupled)
        p = parameters
        top = max(abs(m.omega) for m in coupled)
        vacuum = np.array(frequencies_beyond(2 * top, p.E, p.width, p.thickness, p.rho_beam, p.length))
        for j, m in enumerate(coupled):
            if result.certified[:, j].all():
                end = result.omega[-1, j]
                kinds[id(m)] = "beam" if np.min(np.abs(end - vacuum) / vacuum) < 1e-6 else "fluid"
    for m in modes:  # a copy takes its root's kind
        twin = next((c for c in coupled if abs(m.omega - c.omega) <= REPEATED * abs(m.omega)), None)
        if m.n is not None and twin is not None:
            kinds[id(m)] = kinds[id(twin)]
    return [kinds[id(m)] for m in modes]
