"""Locating the zeros of det T(omega) inside a box from contour integrals of T^-1.

Beyn's method (W.-J. Beyn, Linear Algebra Appl. 436, 2012) with the block-Hankel moments of
Sakurai and Sugiura (J. Comput. Appl. Math. 159, 2003), so that a box may hold more zeros than
T has columns: with the moments A_p = (1/2 pi j) contour integral of zeta^p T^-1 V dz
(zeta = (z - c)/r the box's scaled coordinate, V random columns), the block-Hankel matrices
H0 = [A_(i+j)] and H1 = [A_(i+j+1)] give, through the truncated SVD of H0, a small matrix whose
eigenvalues are the zeros' zeta. The integrals use Gauss-Legendre nodes on each edge. These are
estimates for Newton; the argument-principle count of beamgen.tank.solver stays the certificate.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from ..roots import Box

Array = NDArray[np.complex128]
SPACING = 0.25  # Gauss-Legendre nodes per edge: about one per SPACING x the box's width


def estimates(matrices: Callable[[Array], Array], box: Box, count: int, seed: int = 0) -> Array:
    """``count`` estimates of the zeros of det T(z) inside ``box`` (T^-1's poles);
    ``matrices(z)`` gives T at each point of z, stacked."""
    if count == 0:
        return np.zeros(0, dtype=complex)
    corners = box.vertices()
    width = min(box.x1 - box.x0, box.y1 - box.y0)
    points, weights = [], []
    for a, b in zip(corners, corners[1:] + corners[:1]):
        nodes = max(16, math.ceil(abs(b - a) / (SPACING * width)))
        x, w = np.polynomial.legendre.leggauss(nodes)
        points.append((a + b) / 2 + (b - a) / 2 * x)
        weights.append((b - a) / 2 * w)
    z, dz = np.concatenate(points), np.concatenate(weights)
    centre, radius = complex(np.mean(corners)), box.size / 2
    zeta = (z - centre) / radius
    T = matrices(z)
    size = T.shape[-1]
    blocks = math.ceil((count + 1) / size)  # block-Hankel order K: rank up to K x size >= count
    rng = np.random.default_rng(seed)
    V = rng.standard_normal((size, size)) + 1j * rng.standard_normal((size, size))
    moments = np.zeros((2 * blocks, size, size), dtype=complex)
    for value, step, scaled in zip(T, dz, zeta):
        solved = np.linalg.solve(value, V) * (step / radius / (2j * np.pi))
        for p in range(2 * blocks):
            moments[p] += scaled**p * solved
    H0 = np.block([[moments[i + j] for j in range(blocks)] for i in range(blocks)])
    H1 = np.block([[moments[i + j + 1] for j in range(blocks)] for i in range(blocks)])
    U, sigma, Wh = np.linalg.svd(H0)
    U0, W0 = U[:, :count], Wh[:count].conj().T
    small = U0.conj().T @ H1 @ W0 / sigma[:count]
    return centre + radius * np.linalg.eigvals(small)
