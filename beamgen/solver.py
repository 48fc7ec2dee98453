"""The tank model's spectrum: certified roots of D(omega; n) over n = 1..n_max.

Search region (per n, omega in rad/s): the square [-e, R] x [-e, R] less the small square
[-e, s0] x [-e, s0] around omega = 0, with e = s0/100. It holds the real axis (undamped
modes), the positive imaginary axis (purely damped modes) and everything between. The
corner around omega = 0 is left out because there the local beam bases degenerate
(Omega l -> 0) and the quasi-static fluid families merge, so D is not evaluated reliably;
s0 is R/100 and at least the |omega| where Omega times the shorter segment is 0.03. The
region is searched as two rectangles, A = [s0, R] x [-e, R] and B = [-e, s0] x [s0, R].

n_max: the regular fluid roots of index n lie at |omega| >= ~nu beta_n^2 (beta_n = n pi/L), and
an index whose beam sits on a node line also has one purely damped surface root far below
(beamgen.index_range gives both, and why). The default n_max covers n up to the largest n
with 0.4 nu beta_n^2 <= R and every n whose surface root is at least half the excluded
corner; the search then goes on until three consecutive indices hold no root. Loaded indices
can hold further roots this does not bound (README, n_max); the search also covers the
indices where they could be (``near_node``), and ``n_max`` can be given explicitly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import mpmath
import numpy as np

from .cantilever import angular_frequency, frequencies_beyond
from .generated_modules import load
from .index_range import (INDEX_CAP, index_range_basis, loaded_n_max, near_node_indices, regular_n_max, surface_n_max,
                          unloaded)
from .parameters import TankParameters
from .roots import Box, ContourError, find_roots, winding_number
from .tank_model import TankModel


@dataclass(frozen=True)
class Mode:
    """One coupled root, exp(+j omega t) convention."""

    omega: complex
    n: int | None  # fluid wavenumber index; None for the in-vacuo problem (immersion = 0)
    residual: float
    kind: str = ""  # "beam" or "fluid", see sweep.classify; "" means not classified yet

    @property
    def frequency_hz(self) -> float:
        return self.omega.real / (2 * math.pi)

    @property
    def quality_factor(self) -> float:
        return self.omega.real / (2 * self.omega.imag) if self.omega.imag != 0 else math.inf

    @property
    def provisional_kind(self) -> str:
        """Fallback when continuation fails: 'fluid' if overdamped (Q < 1/2), else 'beam'."""
        if self.n is None:
            return "beam"
        return "fluid" if self.omega.real < self.omega.imag else "beam"

    def to_dict(self) -> dict:
        return {
            "omega_re": self.omega.real, "omega_im": self.omega.imag,
            "frequency_hz": self.frequency_hz,
            "quality_factor": self.quality_factor if math.isfinite(self.quality_factor) else None,
            "n": self.n, "kind": self.kind or self.provisional_kind, "residual": self.residual,
        }


@dataclass(frozen=True)
class Spectrum:
    parameters: TankParameters
    modes: list[Mode]
    radius: float
    n_max: int
    counted: int
    found: int
    near_node_searched: tuple[int, ...] = ()  # indices beyond n_max searched as well (search)
    n_max_given: bool = False  # n_max was the caller's, not the default range

    def certificate(self) -> dict:
        s0 = excluded_corner(self.parameters, self.radius)
        return {
            "contour": {"shape": "square less a corner square, per n", "re_min": -s0 / 100, "re_max": self.radius,
                        "im_min": -s0 / 100, "im_max": self.radius, "excluded_corner": s0,
                        "n_min": 1 if self.n_max else None, "n_max": self.n_max or None},
            "counted": self.counted,
            "found": self.found,
            # indices that repeat the in-vacuo roots (the beam on their node line, unloaded_copies)
            "unloaded_indices": [n for n in range(1, self.n_max + 1) if unloaded(self.parameters, n)],
            # loaded indices beyond n_max that may hold roots (README, n_max): searched or not
            "near_node_searched": list(self.near_node_searched),
            "near_node_indices": [n for n in near_node_indices(self.parameters, self.radius, self.n_max)
                                  if n not in self.near_node_searched] if self.n_max else [],
            # what the completeness of the indices searched rests on (index_range_basis)
            "index_range": index_range_basis(self.parameters, self.n_max_given),
        }


class _Characteristic:
    """D(omega; n) of the tank model seen through log D and D'/D; n None: in vacuo."""

    def __init__(self, model: TankModel, n: int | None) -> None:
        self.model, self.n = model, n

    def log_f(self, z):
        if self.n is None:
            return self.model.log_vacuum(z)
        return self.model.log_characteristic(z, self.n)

    def dlog_f(self, z):
        if self.n is None:
            return self.model.log_derivative_vacuum(z)
        return self.model.log_derivative(z, self.n)

    def log_and_dlog(self, z):
        if self.n is None:
            return self.model.log_vacuum(z), self.model.log_derivative_vacuum(z)
        return self.model.log_characteristic_and_derivative(z, self.n)


def verified_residual(parameters: TankParameters, omega: complex, n: int | None, digits: int = 30) -> float:
    """|D/(omega D')| at the root, evaluated by the mpmath twin at ``digits`` digits: the
    relative size of the Newton correction still due, i.e. an estimate of the root's
    relative error that does not depend on how D is scaled."""
    mp_module = load("tank_mp")
    arguments = parameters.as_arguments()
    size = 8 if n is None else 9
    with mpmath.workdps(digits):
        z = mpmath.mpc(omega)
        M = mp_module.augmented_matrix(z, n or 1, *arguments)[:size, :size]
        dM = mp_module.augmented_matrix_domega(z, n or 1, *arguments)[:size, :size]
        product = mpmath.inverse(M) * dM
        scale = mp_module.paper_log_scale_domega if n is None else mp_module.log_scale_domega
        dlog = sum(product[i, i] for i in range(size)) + scale(z, n or 1, *arguments)
        return float(1 / abs(z * dlog))


# The screening count of search_box evaluates points in float64 up to these nu beta^2/|omega|:
# the plain form to the first (about 4 digits left), the quasi-static form to the second
# (about 7, TankModel); beyond, the mpmath twin.
SCREEN_RATIOS = (1e4, 1e6)


def _screened_empty(parameters: TankParameters, box: Box, n: int) -> bool:
    """The argument principle counts no zero of D(.; n) in ``box`` when the quasi-static
    points are left to float64 up to SCREEN_RATIOS. With 4 digits the sampled phase is off by
    about 1e-4 rad, far inside the 0.3 rad that each step is checked to, so the count is the
    count; where the digits run out the check fails, and the box goes to the full search."""
    plain, form = SCREEN_RATIOS
    screen = _Characteristic(TankModel(parameters, quasi_static_ratio=plain, mpmath_ratio=form), n)
    try:
        return winding_number(screen, box.vertices()).count == 0
    except ContourError:
        return False


def _quasi_static_somewhere(model: TankModel, box: Box, n: int) -> bool:
    """Some point of ``box`` is quasi-static for ``model``: the one nearest omega = 0 is."""
    nearest = complex(max(box.x0, 0.0, -box.x1), max(box.y0, 0.0, -box.y1))
    return bool(model.quasi_static(nearest, n))


def search_box(parameters: TankParameters, box: Box, n: int | None, model: TankModel | None = None) -> tuple[list[Mode], int, int]:
    """Every root of D(.; n) in ``box`` (user-given contour): modes with Re >= 0, counted, found.
    A box with quasi-static points that a screening count finds empty (_screened_empty) is
    settled by that count."""
    model = model or TankModel(parameters)
    if n is not None and _quasi_static_somewhere(model, box, n) and _screened_empty(parameters, box, n):
        return [], 0, 0
    function = _Characteristic(model, n)
    for attempt in range(4):
        try:
            result = find_roots(function, box)
            break
        except ContourError:
            if attempt == 3:
                raise
            grow = 1e-3 * (attempt + 1) * box.size  # a root on the boundary: move the boundary
            box = Box(box.x0 - grow * 0.31, box.x1 + grow, box.y0 - grow * 0.17, box.y1 + grow * 0.73)
    modes = []
    for root in result.roots:
        if root.real < -1e-9 * abs(root):
            continue  # mirror image -conj(omega) of a root with Re > 0
        if abs(root.real) <= 1e-9 * abs(root):
            root = complex(0.0, root.imag)  # purely damped: on the axis by symmetry
        if abs(root.imag) <= 1e-12 * abs(root):
            root = complex(root.real, 0.0)  # undamped (in vacuo): on the real axis
        modes.append(Mode(root, n, verified_residual(parameters, root, n)))
    return modes, result.counted, result.found


def excluded_corner(parameters: TankParameters, radius: float) -> float:
    """Side s0 of the square left out around omega = 0: R/100, and at least the |omega| at
    which Omega times the shorter beam segment falls to 0.03 (the local bases degenerate)."""
    c = (parameters.rho_beam * parameters.width * parameters.thickness
         / (parameters.E * parameters.width * parameters.thickness**3 / 12)) ** 0.25
    shortest = min(parameters.immersion, parameters.length - parameters.immersion) or parameters.length
    return max(radius / 100, (0.03 / (c * shortest)) ** 2)


def default_n_max(parameters: TankParameters, radius: float) -> int:
    """The regular range, widened to every index with a surface root above half the
    excluded corner and, off centre, to the loaded range (beamgen.index_range)."""
    floor = excluded_corner(parameters, radius) / 2
    return max(regular_n_max(parameters, radius), surface_n_max(parameters, floor, math.inf),
               loaded_n_max(parameters, radius))


# With the default n_max, the search goes on past it until this many consecutive indices
# hold no root in the region (in-vacuo copies of an unloaded index aside, see unloaded_copies).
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


def search(parameters: TankParameters, radius: float, n_max: int | None = None,
           near_node: bool = True, boxes: list[Box] | None = None) -> Spectrum:
    """All roots with Re(omega) >= 0 in the search region of ``radius`` (rad/s), for
    n = 1..n_max; without ``n_max``, for n = 1..default_n_max and then on until
    EMPTY_INDICES_TO_STOP consecutive indices hold no root. ``near_node`` (default): then
    also every index of index_range.near_node_indices beyond the last one. ``boxes``: a region
    of the caller's in place of the default one, ``radius`` then its reach max |omega|."""
    model = TankModel(parameters)
    if boxes is None:
        s0 = excluded_corner(parameters, radius)
        e = s0 / 100
        boxes = [Box(s0, radius, -e, radius), Box(-e, s0, s0, radius)]
    modes: list[Mode] = []
    counted = found = 0

    def one(n: int | None) -> int:
        """Search index n; the number of its roots that are not unloaded in-vacuo copies."""
        nonlocal counted, found, modes
        held = 0
        for box in boxes:
            box_modes, box_counted, box_found = search_box(parameters, box, n, model)
            modes += box_modes
            counted += box_counted
            found += box_found
            held += box_counted - (unloaded_copies(parameters, n, box_modes) if n is not None else 0)
        return held

    extra: list[int] = []
    if parameters.immersion == 0:  # no fluid load: the in-vacuo problem, no wavenumber index
        one(None)
        last = 0
    else:
        last, empty = 0, 0
        floor = n_max or default_n_max(parameters, radius)
        while last < floor or (n_max is None and empty < EMPTY_INDICES_TO_STOP and last < INDEX_CAP):
            last += 1
            empty = 0 if one(last) else empty + 1
        if near_node and n_max is None:  # a given n_max is searched as given
            extra = near_node_indices(parameters, radius, last)
            for n in extra:
                one(n)
    modes.sort(key=lambda m: abs(m.omega))
    return Spectrum(parameters, modes, radius, last, counted, found, tuple(extra), n_max is not None)


def solve(parameters: TankParameters, modes: int = 24, n_max: int | None = None,
          radius: float | None = None, near_node: bool = True) -> Spectrum:
    """The first ``modes`` roots by |omega|; the radius doubles from 10 rad/s until the
    quarter disc |omega| <= R holds at least ``modes`` roots (or is the given ``radius``).
    ``n_max`` and ``near_node`` as in :func:`search`."""
    R = radius or (50.0 if parameters.immersion > 0 else 0.5123 * angular_frequency(1, parameters.E, parameters.width,
                                                                                   parameters.thickness,
                                                                                   parameters.rho_beam,
                                                                                   parameters.length))
    while True:
        spectrum = search(parameters, R, n_max, near_node)
        inside = [m for m in spectrum.modes if abs(m.omega) <= R]
        if radius is not None or len(inside) >= modes:
            from .sweep import classify

            kept = inside[:modes] if radius is None else spectrum.modes
            kept = [replace(m, kind=k) for m, k in zip(kept, classify(parameters, kept))]
            return replace(spectrum, modes=kept)
        R *= 2
