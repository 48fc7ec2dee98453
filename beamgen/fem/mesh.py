"""The tank's triangulation, cut along the wetted beam.

The tank 0 <= x <= tank_width, 0 <= y <= tank_depth is split into a tensor grid whose
lines include x = position (the beam's axis) and y = tip (its free end), each cell into two
triangles with alternating diagonals, so that no triangle has two edges on the rigid walls.
Vertices on the beam above the tip are doubled: cells left of the beam use one copy and
cells right of it the other, so that a continuous pressure may jump across the beam. The
tip vertex is shared (the cut ends there).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from skfem import MeshTri

from ..parameters import TankParameters


@dataclass(frozen=True)
class CutMesh:
    """The triangulation and where the beam and the walls lie in it."""

    mesh: MeshTri
    tip: float  # y of the beam's free end
    cut_facets: NDArray[np.int64]  # facets on either face of the wetted beam
    bottom_facets: NDArray[np.int64]
    wall_facets: NDArray[np.int64]  # x = 0 and x = tank_width
    surface_facets: NDArray[np.int64]


GRADING = 2.0
BEAMS = ("cut", "slot")  # the wetted beam as a line cut into the mesh, or as a slot of its thickness


def grid_lines(breaks: list[float], cells: int, grading: float = GRADING, first: bool = False) -> NDArray[np.float64]:
    """Grid lines through every break, about ``cells`` cells in all, shared out by length
    and crowded towards the interior breaks (the beam's lines) as t**grading; with ``first``
    towards the first break too (the no-slip bottom, whose Stokes layer is as thin as the
    beam's)."""
    total = breaks[-1] - breaks[0]
    lines = [breaks[0]]
    last = len(breaks) - 2
    for k, (a, b) in enumerate(zip(breaks[:-1], breaks[1:])):
        t = np.linspace(0.0, 1.0, max(1, round(cells * (b - a) / total)) + 1)
        if 0 < k < last or (k == 0 and first and last > 0):
            t = t**grading / (t**grading + (1 - t) ** grading)
        elif k > 0:
            t = t**grading
        elif k < last:
            t = 1 - (1 - t) ** grading
        lines.extend(a + (b - a) * t[1:])
    return np.array(lines)


def build(parameters: TankParameters, resolution: int, grading: float = GRADING, beam: str = "cut",
          bottom: bool = False) -> CutMesh:
    """Triangulate the tank with ``resolution`` cells across its width (at least 4).

    beam = "cut": the wetted beam is the line x = position, tip <= y <= H, with the vertices
    on it doubled. beam = "slot": it is the rectangle |x - position| <= thickness/2,
    tip <= y <= H, left out of the fluid (the beam's true cross-section). ``bottom``: the rows
    crowd towards the bottom too (for a thin Stokes layer, as in water)."""
    W, H = parameters.tank_width, parameters.tank_depth
    x0, tip = parameters.position, H - parameters.immersion
    half = parameters.thickness / 2 if beam == "slot" else 0.0
    x_breaks = [0.0, x0 - half, x0 + half, W] if half else [0.0, x0, W]
    xs = grid_lines(x_breaks, resolution, grading)
    y_breaks = [0.0, tip, H] if parameters.immersion > 0 else [0.0, H]
    ys = grid_lines(y_breaks, max(2, round(resolution * H / W)), grading, first=bottom)
    nx, ny = len(xs), len(ys)
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    points = [X.ravel(), Y.ravel()]
    index = np.arange(nx * ny).reshape(nx, ny)
    beam_column = int(np.argmin(np.abs(xs - x0)))
    wet = np.flatnonzero(ys > tip + 1e-12 * H) if parameters.immersion > 0 else np.array([], dtype=int)
    right = index.copy()
    if wet.size and not half:
        doubled = nx * ny + np.arange(wet.size)
        right[beam_column, wet] = doubled
        points[0] = np.concatenate([points[0], np.full(wet.size, x0)])
        points[1] = np.concatenate([points[1], ys[wet]])
    tol = 1e-9 * W
    triangles = []
    for i in range(nx - 1):
        ids = right if i >= beam_column else index
        in_slot = half and xs[i] >= x0 - half - tol and xs[i + 1] <= x0 + half + tol
        for j in range(ny - 1):
            if in_slot and ys[j] >= tip - tol and parameters.immersion > 0:
                continue
            a, b, c, d = ids[i, j], ids[i + 1, j], ids[i + 1, j + 1], ids[i, j + 1]
            if (i + j) % 2 == 0:
                triangles += [(a, b, c), (a, c, d)]
            else:
                triangles += [(a, b, d), (b, c, d)]
    used = np.unique(np.array(triangles))
    renumber = np.full(len(points[0]), -1)
    renumber[used] = np.arange(used.size)
    points = np.array(points)[:, used]
    triangles = renumber[np.array(triangles, dtype=np.int64)]
    mesh = MeshTri(np.ascontiguousarray(points), np.ascontiguousarray(triangles.T))
    boundary = mesh.boundary_facets()
    mid = mesh.p[:, mesh.facets[:, boundary]].mean(axis=1)
    scale = tol

    def where(mask: NDArray[np.bool_]) -> NDArray[np.int64]:
        return boundary[mask]

    cut = where((np.abs(mid[0] - x0) < half + scale) & (mid[1] > tip - scale) & (mid[1] < H - scale))
    return CutMesh(
        mesh=mesh,
        tip=tip,
        cut_facets=cut,
        bottom_facets=where(mid[1] < scale),
        wall_facets=where((mid[0] < scale) | (mid[0] > W - scale)),
        surface_facets=where(mid[1] > H - scale),
    )
