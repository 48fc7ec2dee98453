"""The tank model's spectrum: certified roots of D(omega; n) over n = 1..n_max.

Search region (per n, omega in rad/s): the square [-e, R] x [-e, R] less the small square
[-e, s0] x [-e, s0] around omega = 0, with e = s0/100. It holds the real axis (undamped
modes), the positive imaginary axis (purely damped modes) and everything between. The
corner around omega = 0 is left out because there the local beam bases degenerate
(Omega l -> 0) and the quasi-static fluid families merge, so D is not evaluated reliably;
s0 is the |omega| where Omega times the shorter segment is 0.03, fixed by the beam alone and
the same for every R. The region is searched as two rectangles, A = [s0, R] x [-e, R] and
B = [-e, s0] x [s0, R]; a region grown from R to R' adds the two rectangles
[R, R'] x [-e, R'] and [-e, R] x [R, R'] (growth_boxes), so that solve's doubling of R
searches each part of the plane once.

n_max: the regular fluid roots of index n lie at |omega| >= ~nu beta_n^2 (beta_n = n pi/L), and
an index whose beam sits on a node line also has one purely damped surface root far below
(beamgen.paper.index_range gives both, and why). The default n_max covers n up to the largest n
with 0.4 nu beta_n^2 <= R and every n whose surface root is at least half the excluded
corner; the search then goes on until three consecutive indices hold no root. Loaded indices
can hold further roots this does not bound (docs/certification.md, n_max), so every loaded index beyond,
up to index_range.tail_end, and the near-node indices beyond that are then counted too, all in one batch
(search_tail); an index whose count is not zero is searched. ``n_max`` can be given
explicitly, and is then searched as given.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from ..cantilever import angular_frequency, frequencies_beyond
from ..mode import Mode
from ..parameters import TankParameters
from ..roots import Box
from .box_search import screen, search_box, tank_residual
from .index_range import (
    INDEX_CAP,
    index_range_basis,
    near_node_indices,
    regular_n_max,
    surface_n_max,
    tail_end,
    unloaded,
)
from .model import TankModel


@dataclass(frozen=True)
class Spectrum:
    parameters: TankParameters
    modes: list[Mode]
    radius: float
    n_max: int
    counted: int
    found: int
    n_max_given: bool = False  # n_max was the caller's, not the default range
    screened_to: int = 0  # every index in (n_max, screened_to] counted by search_tail; 0: none
    screened_near_node: tuple[int, ...] = ()  # near-node indices beyond screened_to counted too
    tail_searched: tuple[int, ...] = ()  # indices of the tail whose count was not zero: searched
    held: tuple[int, ...] = ()  # per index searched (n = 1, 2, ...; one entry in vacuo): roots not unloaded copies

    def certificate(self) -> dict:
        s0 = excluded_corner(self.parameters)
        return {
            "contour": {"shape": "square less a corner square, per n", "re_min": -s0 / 100, "re_max": self.radius,
                        "im_min": -s0 / 100, "im_max": self.radius, "excluded_corner": s0,
                        "n_min": 1 if self.n_max else None, "n_max": self.n_max or None},
            "counted": self.counted,
            "found": self.found,
            # indices that repeat the in-vacuo roots (the beam on their node line, unloaded_copies)
            "unloaded_indices": [n for n in range(1, self.n_max + 1) if unloaded(self.parameters, n)],
            # the indices beyond n_max counted by the argument principle (search_tail)
            "tail": {"n_min": self.n_max + 1, "n_max": self.screened_to,
                     "near_node": list(self.screened_near_node),
                     "searched": list(self.tail_searched)} if self.screened_to else None,
            # what the completeness of the indices searched rests on (index_range_basis)
            "index_range": index_range_basis(self.parameters, self.n_max_given),
        }


# Omega times the shorter beam segment below which the local beam bases degenerate and D is
# not evaluated reliably: the excluded corner (excluded_corner).
DEGENERATE_OMEGA_LENGTH = 0.03


def excluded_corner(parameters: TankParameters) -> float:
    """Side s0 (rad/s) of the square left out around omega = 0: the |omega| at which Omega
    times the shorter beam segment falls to DEGENERATE_OMEGA_LENGTH, Omega^4 = rho S omega^2/EI
    (the local bases degenerate). It does not depend on the search radius."""
    c = (parameters.rho_beam * parameters.width * parameters.thickness
         / (parameters.E * parameters.width * parameters.thickness**3 / 12)) ** 0.25
    shortest = min(parameters.immersion, parameters.length - parameters.immersion) or parameters.length
    return (DEGENERATE_OMEGA_LENGTH / (c * shortest)) ** 2


def region_boxes(parameters: TankParameters, radius: float) -> list[Box]:
    """The default search region of the module docstring as its two rectangles A and B."""
    e = (s0 := excluded_corner(parameters)) / 100
    return [Box(s0, radius, -e, radius), Box(-e, s0, s0, radius)]


def growth_boxes(parameters: TankParameters, inner: float, outer: float) -> list[Box]:
    """The region of radius ``outer`` less that of radius ``inner`` (> s0), as two rectangles:
    [inner, outer] x [-e, outer] and [-e, inner] x [inner, outer]."""
    e = excluded_corner(parameters) / 100
    return [Box(inner, outer, -e, outer), Box(-e, inner, inner, outer)]


def default_n_max(parameters: TankParameters, radius: float) -> int:
    """The regular range, widened to every index with a surface root above half the
    excluded corner (beamgen.paper.index_range)."""
    floor = excluded_corner(parameters) / 2
    return max(regular_n_max(parameters, radius), surface_n_max(parameters, floor, math.inf))


# With the default n_max, the search goes on past it until this many consecutive indices
# hold no root in the region (in-vacuo copies of an unloaded index aside, see unloaded_copies).
# studies/default_index_range.py searches each case again to three times its stop.
EMPTY_INDICES_TO_STOP = 3


def unloaded_copies(parameters: TankParameters, n: int, modes: list[Mode]) -> int:
    """How many of index n's roots are in-vacuo cantilever roots repeated because index n
    puts no load on the beam: where cos(beta_n x0) = 0 (the beam on a node line of the
    index, erratum 3) M9's last column vanishes above its corner, so D(omega; n) is the
    in-vacuo determinant times the fluid factor M9[8, 8], and every such n repeats the
    cantilever's roots. 0 for a loaded index."""
    if not unloaded(parameters, n):
        return 0
    p = parameters
    top = max((abs(m.omega) for m in modes), default=0.0)
    vacuum = np.array(frequencies_beyond(top, p.E, p.width, p.thickness, p.rho_beam, p.length))
    return sum(bool(np.min(np.abs(m.omega - vacuum) / vacuum) < 1e-8) for m in modes)


def search_index(parameters: TankParameters, boxes: list[Box], n: int | None, model: TankModel,
                 known: list[Mode] = (), verify: bool = True) -> tuple[list[Mode], int, int, int]:
    """search_box over each box for index n: the modes, counted, found, and how many of
    the counted are not unloaded in-vacuo copies (unloaded_copies). A root that two
    adjacent boxes both hold (on their shared edge, each box moved out by search_box) is
    one root: it is kept once and taken once off both counts; ``known``: roots of index n
    found before in an adjacent region, checked the same way. ``verify`` as in search_box."""
    modes: list[Mode] = []
    counted = found = held = 0
    for box in boxes:
        box_modes, box_counted, box_found = search_box(parameters, box, n, model, verify)
        twice = [m for m in box_modes if any(_same_root(m, k) for k in [*known, *modes])]
        box_modes = [m for m in box_modes if m not in twice]
        modes += box_modes
        counted += box_counted - len(twice)
        found += box_found - len(twice)
        held += box_counted - len(twice) - (unloaded_copies(parameters, n, box_modes) if n is not None else 0)
    return modes, counted, found, held


def _same_root(a: Mode, b: Mode) -> bool:
    return a.n == b.n and abs(a.omega - b.omega) <= 1e-9 * abs(a.omega)


def search(parameters: TankParameters, radius: float, n_max: int | None = None,
           boxes: list[Box] | None = None, tail: bool = True, previous: Spectrum | None = None,
           verify: bool = True) -> Spectrum:
    """All roots with Re(omega) >= 0 in the search region of ``radius`` (rad/s), for
    n = 1..n_max; without ``n_max``, for n = 1..default_n_max and then on until
    EMPTY_INDICES_TO_STOP consecutive indices hold no root, and then (``tail``) the indices
    beyond, by :func:`search_tail`. ``boxes``: a region of the caller's in place of the
    default one, ``radius`` then its reach max |omega|. ``previous``: the search of a
    smaller radius (default region, no tail), whose indices are then searched only in the
    growth_boxes between the two radii, its roots and counts kept. ``verify`` as in search_box."""
    model = TankModel(parameters)
    boxes = boxes or region_boxes(parameters, radius)
    grown = growth_boxes(parameters, previous.radius, radius) if previous else boxes
    modes: list[Mode] = list(previous.modes) if previous else []
    counted, found = (previous.counted, previous.found) if previous else (0, 0)
    held: list[int] = list(previous.held) if previous else []

    def one(n: int | None, index: int) -> int:
        """Search index n (the index-th searched); the number of its roots in the region that
        are not unloaded in-vacuo copies."""
        nonlocal counted, found
        old = index < len(held)
        index_modes, index_counted, index_found, index_held = search_index(
            parameters, grown if old else boxes, n, model, [m for m in modes if m.n == n] if old else [], verify)
        modes.extend(index_modes)
        counted += index_counted
        found += index_found
        if old:
            held[index] += index_held
        else:
            held.append(index_held)
        return held[index]

    if parameters.immersion == 0:  # no fluid load: the in-vacuo problem, no wavenumber index
        one(None, 0)
        last = 0
    else:
        last, empty = 0, 0
        floor = n_max or default_n_max(parameters, radius)
        while last < floor or (n_max is None and empty < EMPTY_INDICES_TO_STOP and last < INDEX_CAP):
            last += 1
            empty = 0 if one(last, last - 1) else empty + 1
    modes.sort(key=lambda m: abs(m.omega))
    spectrum = Spectrum(parameters, modes, radius, last, counted, found, n_max is not None, held=tuple(held))
    return search_tail(spectrum, boxes, verify) if tail else spectrum


def search_tail(spectrum: Spectrum, boxes: list[Box] | None = None, verify: bool = True) -> Spectrum:
    """``spectrum`` with the indices beyond its n_max accounted for: every loaded index up
    to index_range.tail_end and the near-node indices from there to ten times it counted in one batch
    (:func:`screen`), and each whose count is not zero searched in full. Its roots and
    counts join the spectrum's. The unloaded indices are not counted: beyond the range their
    surface root is below half the excluded corner (default_n_max) and their other roots in
    the region are the in-vacuo copies (unloaded_copies). Not for a given n_max (searched as
    given) or in vacuo. ``verify`` as in search_box."""
    p = spectrum.parameters
    if p.immersion == 0 or spectrum.n_max_given:
        return spectrum
    boxes = boxes or region_boxes(p, spectrum.radius)
    end = max(spectrum.n_max, tail_end(p, spectrum.radius))
    far = near_node_indices(p, spectrum.radius, end, 10 * end)
    # an unloaded index holds in-vacuo copies and its surface root, below s0/2 beyond the range
    loaded = [n for n in range(spectrum.n_max + 1, end + 1) if not unloaded(p, n)]
    flagged = screen(p, boxes, loaded + far)
    modes, counted, found = list(spectrum.modes), spectrum.counted, spectrum.found
    model = TankModel(p)
    for n in flagged:
        index_modes, index_counted, index_found, _ = search_index(p, boxes, n, model, verify=verify)
        modes += index_modes
        counted += index_counted
        found += index_found
    modes.sort(key=lambda m: abs(m.omega))
    return replace(spectrum, modes=modes, counted=counted, found=found, screened_to=end,
                   screened_near_node=tuple(far), tail_searched=tuple(flagged))


def solve(parameters: TankParameters, modes: int = 24, n_max: int | None = None,
          radius: float | None = None) -> Spectrum:
    """The first ``modes`` roots by |omega| outside the excluded corner; the radius doubles
    from 50 rad/s (in vacuo, half the first cantilever frequency) until the quarter disc
    |omega| <= R holds at least ``modes`` roots (or is the given ``radius``), each doubling
    searching only the region it adds (search's ``previous``), the tail (search_tail)
    counted once, at the last R. Since the corner does not grow with R, the spectrum for K
    modes is the first K of the spectrum for any larger K. ``n_max`` as in :func:`search`."""
    R = radius or (50.0 if parameters.immersion > 0 else 0.5123 * angular_frequency(1, parameters.E, parameters.width,
                                                                                   parameters.thickness,
                                                                                   parameters.rho_beam,
                                                                                   parameters.length))
    if radius is None:
        R = max(R, 2 * excluded_corner(parameters))  # the doubling's first region holds more than the corner
    spectrum = None
    while True:
        spectrum = search(parameters, R, n_max, tail=False, previous=spectrum, verify=False)
        inside = [m for m in spectrum.modes if abs(m.omega) <= R]
        if radius is not None or len(inside) >= modes:
            from .continuation import classify

            spectrum = search_tail(spectrum, verify=False)
            inside = [m for m in spectrum.modes if abs(m.omega) <= R]
            kept = inside[:modes] if radius is None else spectrum.modes
            kept = [replace(m, residual=tank_residual(parameters, m.omega, m.n), kind=k)
                    for m, k in zip(kept, classify(parameters, kept))]
            return replace(spectrum, modes=kept)
        R *= 2
