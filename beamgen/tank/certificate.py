"""What a certified search of the coupled tank model finds: its modes, its certificate, and the
indices whose tank modes its F cancels in a box (beamgen.tank.solver at immersion > 0,
beamgen.tank.dry at immersion 0)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from ..mode import Mode
from ..parameters import TankParameters
from ..roots import Box, Characteristic, winding_number
from .model import tank_factor
from .operator import LAYER_RESOLVED

POLISH = 4  # regions with up to this many zeros are polished from their moments (roots.find_roots)


def pole_indices(parameters: TankParameters, box: Box, n_poles: int | None = None,
                 last: int = 1000) -> tuple[int, tuple[tuple[int, int], ...]]:
    """The indices 1..N whose tank modes F cancels, and (n, tank modes in the box) for the two
    indices after N. N starts from the largest n with nu beta_n^2 <= the box's top (where the
    modes of an index begin for large n; not a bound: in the paper's case index 3's lowest mode
    lies at 20.27 1/s, below nu beta_3^2 = 22.12) and grows until those two hold none, up to
    ``last``. A given ``n_poles`` is taken as it is (a test leaves an index out on purpose)."""
    def count(n: int) -> int:
        return winding_number(_tank_factor(parameters, n, off_axis(box)).at(None), box.vertices()).count

    grow = n_poles is None
    if n_poles is None:
        top = max(box.y1, 0.0)  # the tank's modes lie on the positive imaginary axis
        n_poles = int(math.floor(parameters.tank_width / math.pi * math.sqrt(top / parameters.kinematic_viscosity)))
    beyond = ((n_poles + 1, count(n_poles + 1)), (n_poles + 2, count(n_poles + 2)))
    while grow and any(c for _, c in beyond) and n_poles < last:
        n_poles += 1
        beyond = (beyond[1], (n_poles + 2, count(n_poles + 2)))
    return n_poles, beyond


def rest_modes(parameters: TankParameters, box: Box, wavenumbers: NDArray[np.float64]) -> int:
    """The tank modes in ``box`` of the series' rest's nodes (beamgen.tank.rest: the wavenumbers
    of its whole terms), zeros of their tank factors: poles of T that F does not cancel, and
    near which the coupled model has zeros that are not the tank's; so a certified box holds
    none. 0 off the imaginary axis, where they do not lie."""
    if off_axis(box):
        return 0
    indices = np.asarray(wavenumbers, dtype=float) * parameters.tank_width / math.pi
    return sum(winding_number(_tank_factor(parameters, float(n), False).at(None), box.vertices()).count
               for n in indices)


@dataclass(frozen=True)
class CoupledMode(Mode):
    """A mode with the Stokes layer's resolution at it (Operator.layer_resolution) and, once
    estimated, how far it moves at a finer resolution (beamgen.tank.accuracy) and its residual
    recomputed in high precision (beamgen.tank.precise)."""

    layer_resolution: float = math.inf  # inf: no series to resolve it (immersion 0, beamgen.tank.dry)
    error_estimate: float = math.nan  # beamgen.tank.accuracy; nan: not estimated
    verified_residual: float = math.nan  # beamgen.tank.precise; nan: not verified

    @property
    def layer_resolved(self) -> bool:
        return self.layer_resolution >= LAYER_RESOLVED

    def to_dict(self) -> dict:
        estimate = self.error_estimate if math.isfinite(self.error_estimate) else None
        verified = self.verified_residual if math.isfinite(self.verified_residual) else None
        layer = self.layer_resolution if math.isfinite(self.layer_resolution) else None  # None: no series (dry)
        return {**super().to_dict(), "layer_resolution": layer,
                "layer_resolved": self.layer_resolved, "error_estimate": estimate, "verified_residual": verified}


@dataclass(frozen=True)
class Certificate:
    """What the search counted and found, and what it checked beyond its cancelled indices."""

    counted: int
    found: int
    n_poles: int  # indices 1..n_poles have their tank modes cancelled in F
    beyond: tuple[tuple[int, int], ...]  # (n, tank modes of index n in the box) for the next indices
    uncoupled: tuple[complex, ...]  # zeros of F where T is regular: tank modes the beam does not feel
    unresolved: int
    rest_modes: int = 0  # tank modes of the series' rest's nodes in the box (:func:`rest_modes`): must be 0

    @property
    def complete(self) -> bool:
        return (self.counted == self.found + len(self.uncoupled) and self.unresolved == 0
                and all(count == 0 for _, count in self.beyond) and self.rest_modes == 0)


@dataclass(frozen=True)
class Solution:
    modes: list[CoupledMode] = field(default_factory=list)  # Re omega >= 0 (mirror images left out)
    certificate: Certificate | None = None

    @property
    def certificate_complete(self) -> bool:
        return self.certificate is not None and self.certificate.complete


def off_axis(box: Box) -> bool:
    """The box does not meet the imaginary axis, where the tank's own modes and q's branch cut
    lie: F may leave out exp(q H) there (beamgen.tank.model)."""
    return box.x0 > 0 or box.x1 < 0


def _tank_factor(parameters: TankParameters, n: float, cut: bool) -> Characteristic:
    def both(omega, p):
        return tank_factor(parameters, np.asarray(omega, dtype=complex), n, cut)
    return Characteristic(lambda w, p: both(w, p)[0], lambda w, p: both(w, p)[1], both)
