"""An estimate of each coupled mode's discretisation error: how far the mode moves when the
discretisation is refined (FINER_BASIS more functions per force component, FINER_POINTS times
the quadrature points, FINER_INDICES times the series' last index, and a rest coarser than the
default's, FINER_REST times its cut and grid up to the default's). At (6, 32, 25) it lies
within a factor 3 of the move of Table 1's five lowest modes to (10, 96, 200)
(tests/test_tank_track.py); at the default, beam mode 2 moves 4.5e-3 and lies 6.3e-3 from
the FEM (docs/coupled_model.md)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from numpy.typing import NDArray

from ..parameters import TankParameters
from ..roots import moved_zeros
from .model import CoupledModel
from .operator import WHOLE, Resolution

FINER_BASIS = 2
FINER_POINTS = 1.5
FINER_INDICES = 2
FINER_REST = 2
# the estimate's Newton stops at a step below this share of its first, the move it measures
# (roots.moved_zeros): the estimate is then known to about that share
ESTIMATE_SHARE = 1e-2


def _toward(value: float, default: float) -> float:
    """FINER_REST times a rest setting below the default's, up to it; one at or above it, kept."""
    return value if value >= default else min(FINER_REST * value, default)


def finer(resolution: Resolution) -> Resolution:
    """The refined resolution the estimate compares with."""
    whole = _toward(resolution.whole, WHOLE)
    cut = None if resolution.cut is None else resolution.cut * whole / resolution.whole
    return replace(resolution, size=resolution.size + FINER_BASIS,
                   points=int(round(resolution.points * FINER_POINTS)), n_max=resolution.n_max * FINER_INDICES,
                   whole=whole, cut=cut, per_decade=int(_toward(resolution.per_decade, Resolution().per_decade)))


def error_estimates(parameters: TankParameters, resolution: Resolution,
                    roots: NDArray[np.complex128]) -> NDArray[np.float64]:
    """|omega' / omega - 1| per root, omega' the zero of det T at :func:`finer` that Newton
    reaches from omega (to ESTIMATE_SHARE of its first step); inf where it does not converge,
    or lands nearer another of the roots (or a root's mirror image -conj(omega)) than half their
    distance: the coarse mode is then too far from converged to be paired with a finer one."""
    roots = np.asarray(roots, dtype=complex)
    if roots.size == 0:
        return np.zeros(0)
    model = CoupledModel(parameters, finer(resolution))
    moved, ok = moved_zeros(lambda w, rows: model.log_and_dlog(w)[1], roots, ESTIMATE_SHARE)
    others = np.concatenate([roots, -roots.conj()])
    gaps = np.abs(roots[:, None] - others[None, :])
    gaps[gaps <= 1e-9 * np.abs(roots)[:, None]] = np.inf  # the root itself (and its mirror on the axis)
    near = np.abs(moved - roots) < 0.5 * gaps.min(axis=1)
    return np.where(ok & near, np.abs(moved / roots - 1), np.inf)
