"""Certified roots of the paper model's D(omega; n) in one box, with their residuals in high
precision, and the screening count of many indices at once (beamgen.paper.solver searches
its regions with these; beamgen.paper.continuation finds a lost mode again with them)."""

from __future__ import annotations

import math

import numpy as np

from ..generated_modules import load
from ..mode import AXIS, Mode, on_axes
from ..parameters import TankParameters
from ..roots import Box, ContourError, find_roots, trace_of_solve, verified_residual, winding_numbers
from .model import TankModel


def tank_residual(parameters: TankParameters, omega: complex, n: int | None, digits: int = 30) -> float:
    """roots.verified_residual of D(omega; n) (M9 with its log_scale; in vacuo the beam
    block M8), by the mpmath twin."""
    twin = load("tank_mp")
    arguments = parameters.as_arguments()
    size, scale = (8, twin.paper_log_scale_domega) if n is None else (9, twin.log_scale_domega)

    def log_derivative(z):
        inputs = twin.prepare(z, n or 1, *arguments)  # shared by the three functions
        return (trace_of_solve(twin.augmented_matrix(z, n or 1, *arguments, prepared=inputs),
                               twin.augmented_matrix_domega(z, n or 1, *arguments, prepared=inputs), size)
                + scale(z, n or 1, *arguments, prepared=inputs))

    return verified_residual(log_derivative, omega, digits)


# The screening counts (search_box, search_tail) evaluate points in float64 up to these
# nu beta^2/|omega|: the plain form to the first (about 4 digits left), the quasi-static
# form to the second; beyond, the mpmath twin. D of the quasi-static form against the twin
# at ratio 1e8: 4e-4 relative at worst (n = 20, immersed 10.2 mm), 1e-8 or better for
# n >= 300 (tests/test_solver.py); a count needs the error below |D|, i.e. below 1.
SCREEN_RATIOS = (1e4, 1e8)


def screen(parameters: TankParameters, boxes: list[Box], indices: list[int]) -> list[int]:
    """The indices among ``indices`` that the argument principle does not find root-free in
    every box, with the quasi-static points left to float64 up to SCREEN_RATIOS; every index
    and box tracked in one batch (roots.winding_numbers). With 4 digits the sampled phase is
    off by about 1e-4 rad, far inside the 0.3 rad that each step is checked to, so a count is
    the count; where the digits run out the check fails, and the index is returned."""
    if not indices:
        return []
    plain, form = SCREEN_RATIOS
    model = TankModel(parameters, quasi_static_ratio=plain, mpmath_ratio=form)
    row_n = np.repeat(np.asarray(indices, dtype=float), len(boxes))
    polygons = [box.vertices() for _ in indices for box in boxes]
    D = model.characteristic()
    counts = winding_numbers(lambda z, rows: D.log_and_dlog(z, row_n[rows]), polygons)
    return sorted({int(row_n[i]) for i, count in enumerate(counts)
                   if isinstance(count, ContourError) or count.count != 0})


def _quasi_static_somewhere(model: TankModel, box: Box, n: int) -> bool:
    """Some point of ``box`` is quasi-static for ``model``: the one nearest omega = 0 is."""
    nearest = complex(max(box.x0, 0.0, -box.x1), max(box.y0, 0.0, -box.y1))
    return bool(model.quasi_static(nearest, n))


def search_box(parameters: TankParameters, box: Box, n: int | None,
               model: TankModel | None = None, verify: bool = True) -> tuple[list[Mode], int, int]:
    """Every root of D(.; n) in ``box`` (user-given contour): modes with Re >= 0, counted, found.
    A box with quasi-static points that a screening count finds empty (:func:`screen`) is
    settled by that count. ``verify=False`` leaves each residual NaN, for a caller that
    verifies only the modes it keeps (:func:`solve`)."""
    model = model or TankModel(parameters)
    if n is not None and _quasi_static_somewhere(model, box, n) and not screen(parameters, [box], [n]):
        return [], 0, 0
    function = model.characteristic("vacuum" if n is None else "coupled").at(n)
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
        if root.real < -AXIS * abs(root):
            continue  # mirror image -conj(omega) of a root with Re > 0
        root = on_axes(root)
        modes.append(Mode(root, n, tank_residual(parameters, root, n) if verify else math.nan))
    return modes, result.counted, result.found
