"""Certified modes of the coupled tank model in a box of the omega plane.

The count is the argument principle on the entire F of beamgen.tank.model; it is complete
when every zero counted is found, and when the first two indices whose tank modes F leaves
uncancelled hold none in the box (:func:`pole_indices`). A zero of F where T is not
singular is a tank mode that the beam does not feel; it is reported apart, not as a mode.
The zeros are located by beamgen.tank.locate and polished by Newton on F; quadrisection
(roots.find_roots) is the fallback when that does not give as many distinct zeros as counted.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..mode import AXIS, Mode, on_axes
from ..parameters import TankParameters
from ..roots import Box, Characteristic, Search, accepted, batched_newton, find_roots, winding_number
from .locate import estimates
from .model import CoupledModel, tank_factor
from .operator import Resolution

SINGULAR = 1e-9  # sigma_min/sigma_max of T below this: T is singular there, a mode
POLISH = 4  # regions with up to this many zeros are polished from their moments (roots.find_roots)


def pole_indices(parameters: TankParameters, box: Box, n_poles: int | None = None,
                 last: int = 1000) -> tuple[int, tuple[tuple[int, int], ...]]:
    """The indices 1..N whose tank modes F cancels, and (n, tank modes in the box) for the two
    indices after N. N starts from the largest n with nu beta_n^2 <= the box's top (where the
    modes of an index begin for large n; not a bound: in the paper's case index 3's lowest mode
    lies at 20.27 1/s, below nu beta_3^2 = 22.12) and grows until those two hold none, up to
    ``last``. A given ``n_poles`` is taken as it is (a test leaves an index out on purpose)."""
    def count(n: int) -> int:
        return winding_number(_tank_factor(parameters, n).at(None), box.vertices()).count

    grow = n_poles is None
    if n_poles is None:
        n_poles = int(math.floor(parameters.tank_width / math.pi * math.sqrt(box.y1 / parameters.kinematic_viscosity)))
    beyond = ((n_poles + 1, count(n_poles + 1)), (n_poles + 2, count(n_poles + 2)))
    while grow and any(c for _, c in beyond) and n_poles < last:
        n_poles += 1
        beyond = (beyond[1], (n_poles + 2, count(n_poles + 2)))
    return n_poles, beyond


@dataclass(frozen=True)
class Certificate:
    """What the search counted and found, and what it checked beyond its cancelled indices."""

    counted: int
    found: int
    n_poles: int  # indices 1..n_poles have their tank modes cancelled in F
    beyond: tuple[tuple[int, int], ...]  # (n, tank modes of index n in the box) for the next indices
    uncoupled: tuple[complex, ...]  # zeros of F where T is regular: tank modes the beam does not feel
    unresolved: int

    @property
    def complete(self) -> bool:
        return (self.counted == self.found + len(self.uncoupled) and self.unresolved == 0
                and all(count == 0 for _, count in self.beyond))


@dataclass(frozen=True)
class Solution:
    modes: list[Mode] = field(default_factory=list)  # Re omega >= 0 (the mirror images left out)
    certificate: Certificate | None = None


def _tank_factor(parameters: TankParameters, n: int) -> Characteristic:
    def both(omega, p):
        omega = np.atleast_1d(np.asarray(omega, dtype=complex))
        values = [tank_factor(parameters, w, [n]) for w in omega]
        return np.array([v[0][0] for v in values]), np.array([v[1][0] for v in values])
    return Characteristic(lambda w, p: both(w, p)[0], lambda w, p: both(w, p)[1], both)


def _located(model: CoupledModel, member, box: Box) -> Search | None:
    """The box's zeros from its count and the contour estimates of beamgen.tank.locate, each
    polished by Newton on F; None unless every one converges inside the box to a different
    zero, so that the caller falls back on quadrisection."""
    winding = winding_number(member, box.vertices())
    guesses = estimates(lambda z: model.operator.matrix(z)[0], box, winding.count)
    roots, converged = batched_newton(lambda z, rows: member.dlog_f(z), guesses, 1e-14, 1e-8, 40,
                                      floor=box.size, inside=lambda z: box.contains(z, 0.05 * box.size))
    kept = accepted([complex(r) if ok else None for r, ok in zip(roots, converged)], box, winding.count)
    return None if kept is None else Search(kept, winding.count, [], winding.evaluations)


def solve(parameters: TankParameters, box: Box, resolution: Resolution = Resolution(),
          n_poles: int | None = None) -> Solution:
    """Every mode of the coupled model in ``box``, sorted by |omega|, with the certificate.
    ``n_poles`` (default: :func:`pole_indices`) is exposed so that a test can leave an index's
    tank modes uncancelled and see the certificate fail."""
    n_poles, beyond = pole_indices(parameters, box, n_poles, resolution.n_max)
    model = CoupledModel(parameters, resolution, n_poles)
    member = model.characteristic().at(None)
    search = _located(model, member, box) or find_roots(member, box, polish=POLISH)
    found, uncoupled = [], []
    for root in search.roots:
        ratio = model.operator.smallest_singular_ratio(root)
        (found if ratio <= SINGULAR else uncoupled).append((root, ratio))
    # the modes come in pairs omega, -conj(omega): those with Re omega < 0 are mirror images
    modes = [Mode(on_axes(root), None, ratio, "fluid" if root.real < root.imag else "beam")
             for root, ratio in found if root.real >= -AXIS * abs(root)]
    certificate = Certificate(search.counted, len(found), n_poles, beyond, tuple(r for r, _ in uncoupled),
                              len(search.unresolved))
    return Solution(sorted(modes, key=lambda m: abs(m.omega)), certificate)
