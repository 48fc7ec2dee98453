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


def grid_lines(low: float, split: float, high: float, cells: int, grading: float = GRADING) -> NDArray[np.float64]:
    """Grid lines over [low, high] with one at ``split``, about ``cells`` cells in all,
    crowded towards ``split`` as t**grading (t the distance from it, in [0, 1])."""
    if split <= low or split >= high:
        return np.linspace(low, high, max(cells, 2) + 1)
    first = max(1, round(cells * (split - low) / (high - low)))
    second = max(1, cells - first)
    below = split - (split - low) * np.linspace(1.0, 0.0, first + 1) ** grading
    above = split + (high - split) * np.linspace(0.0, 1.0, second + 1) ** grading
    return np.concatenate([below, above[1:]])


def build(parameters: TankParameters, resolution: int, grading: float = GRADING) -> CutMesh:
    """Triangulate the tank with ``resolution`` cells across its width (at least 4)."""
    W, H = parameters.tank_width, parameters.tank_depth
    x0, tip = parameters.position, H - parameters.immersion
    xs = grid_lines(0.0, x0, W, resolution, grading)
    ys = grid_lines(0.0, tip, H, max(2, round(resolution * H / W)), grading)
    nx, ny = len(xs), len(ys)
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    points = [X.ravel(), Y.ravel()]
    index = np.arange(nx * ny).reshape(nx, ny)
    beam_column = int(np.argmin(np.abs(xs - x0)))
    wet = np.flatnonzero(ys > tip + 1e-12 * H) if parameters.immersion > 0 else np.array([], dtype=int)
    right = index.copy()
    if wet.size:
        doubled = nx * ny + np.arange(wet.size)
        right[beam_column, wet] = doubled
        points[0] = np.concatenate([points[0], np.full(wet.size, x0)])
        points[1] = np.concatenate([points[1], ys[wet]])
    triangles = []
    for i in range(nx - 1):
        ids = right if i >= beam_column else index
        for j in range(ny - 1):
            a, b, c, d = ids[i, j], ids[i + 1, j], ids[i + 1, j + 1], ids[i, j + 1]
            if (i + j) % 2 == 0:
                triangles += [(a, b, c), (a, c, d)]
            else:
                triangles += [(a, b, d), (b, c, d)]
    mesh = MeshTri(np.array(points), np.array(triangles, dtype=np.int64).T)
    boundary = mesh.boundary_facets()
    mid = mesh.p[:, mesh.facets[:, boundary]].mean(axis=1)
    scale = 1e-9 * W

    def where(mask: NDArray[np.bool_]) -> NDArray[np.int64]:
        return boundary[mask]

    cut = where((np.abs(mid[0] - x0) < scale) & (mid[1] > tip))
    return CutMesh(
        mesh=mesh,
        tip=tip,
        cut_facets=cut,
        bottom_facets=where(mid[1] < scale),
        wall_facets=where((mid[0] < scale) | (mid[0] > W - scale)),
        surface_facets=where(mid[1] > H - scale),
    )
