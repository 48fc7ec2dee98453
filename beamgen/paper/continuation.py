"""Tracking modes by continuation as one parameter varies (Figures 3-4 of the paper).

Each mode keeps its fluid index n. From one parameter value to the next, the root is
predicted (beamgen.continuation) and corrected by Newton steps on D/D' (all tracked modes in
one batched evaluation per step). Each step is certified by the argument principle: the disk
centred on the new root with radius twice its distance from the prediction (at least 1e-6 of
|omega|) must hold exactly one zero of D(.; n). Then the root is simple and is the zero
nearest the prediction, so the track has not jumped to another branch. Where Newton fails or
the count is not 1 the step is halved, up to five times. A point still failing is recorded with status
"no-convergence" or "uncertified" and the mode keeps its last root as the next
prediction; the sweep goes on.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..continuation import continue_roots, distinct, snap_to_axis
from ..parameters import TankParameters
from ..roots import batched_newton, step_counts, step_status
from ..table import mode_rows, write_table
from .model import TankModel

if TYPE_CHECKING:
    from ..mode import Mode


@dataclass(frozen=True)
class Track:
    name: str
    values: NDArray[np.float64]
    n: NDArray[np.int64]  # per mode
    omega: NDArray[np.complex128]  # (len(values), modes); NaN where the status is not "ok"
    converged: NDArray[np.bool_]  # Newton converged (to a root distinct from the other modes')
    counted: NDArray[np.int64]  # zeros in the step's disk; 1 certifies, -1 unresolved, 0 unchecked

    @property
    def certified(self) -> NDArray[np.bool_]:
        return self.converged & (self.counted == 1)

    @property
    def status(self) -> NDArray[np.str_]:
        return step_status(self.converged, self.counted)


def _newton(model: TankModel, z: NDArray[np.complex128], n: NDArray[np.int64], iterations: int = 30):
    """Batched Newton on D/D' (roots.batched_newton). Converged: a step below 1e-13 |z|; where
    D is known to fewer digits (near omega = 0) a smallest step below 1e-8 |z| is accepted, as in
    roots.newton."""
    D = model.characteristic()
    return batched_newton(lambda w, rows: D.dlog(w, n[rows]), z, 1e-13, 1e-8, iterations)


def corrector(n: NDArray[np.int64]):
    """The paper model's step: Newton on D(.; n) from the prediction, then the disk count of
    each converged root (beamgen.continuation)."""
    def correct(parameters: TankParameters, guess: NDArray[np.complex128]):
        model = TankModel(parameters)
        root, ok = _newton(model, guess, n)
        root = snap_to_axis(root)
        ok = distinct(root, ok, n)
        return root, ok, _certify(model, n, guess, root, ok)
    return correct


def _certify(model: TankModel, n: NDArray[np.int64], guess: NDArray[np.complex128], root: NDArray[np.complex128],
             ok: NDArray[np.bool_]) -> NDArray[np.int64]:
    """Zeros of D(.; n) in the disk |omega - root| < max(2 |root - guess|, 1e-6 |root|),
    for the converged modes (0 for the others)."""
    counted = np.zeros(root.shape, dtype=np.int64)
    mine = np.flatnonzero(ok)
    if mine.size:
        n, D = n[mine], model.characteristic()
        counted[mine] = step_counts(lambda z, rows: D.log(z, n[rows, None]),
                                    lambda z, rows: D.dlog(z, n[rows, None]), guess[mine], root[mine])
    return counted


def track(parameters: TankParameters, name: str, values, modes: list[Mode]) -> Track:
    """Continue ``modes`` (roots at ``parameters``) along ``name`` = each of ``values``
    (``values[0]`` should be the parameter's value in ``parameters``). Where Newton fails from
    one value to the next, or the step's disk does not hold exactly one zero, the step is
    halved, up to five times; two modes of the same n that land on one root are both marked
    unconverged there."""
    values = np.asarray(values, dtype=float)
    n = np.array([m.n for m in modes], dtype=np.int64)
    roots = np.array([m.omega for m in modes], dtype=complex)
    omega, converged, counted = continue_roots(corrector(n), parameters, name, values, roots)
    return Track(name, values, n, omega, converged, counted)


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

    coupled = [m for m in modes if m.n is not None]
    kinds = {id(m): m.provisional_kind for m in modes}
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
    return [kinds[id(m)] for m in modes]
