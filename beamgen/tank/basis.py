"""The coupled model's Galerkin basis: Jacobi polynomials with the force density's end behaviour.

On t in [-1, 1] (t = 2 (y - tip)/immersion - 1 along the wetted segment),
phi_i = P_i^(a, b)(t) (1 - t)^a (1 + t)^b/norm_i with b = -1/2 at the tip, a plate's edge, and
a = lambda - 2 at the surface, the 90-degree corner between the no-slip beam and the
traction-free surface (lambda the Stokes corner exponent, beamgen.derive.corner). norm_i makes
the polynomials orthonormal in the weight (1 - t)^a (1 + t)^b.
"""

from __future__ import annotations

from functools import cache

import numpy as np
from numpy.typing import NDArray
from scipy import special

TIP = -0.5  # the basis' exponent at the tip (t = -1)
# the basis' exponent at the surface (t = 1): lambda - 2, lambda = 1.5946116440568356 the root of
# the 90-degree no-slip/traction-free corner's eigen-equation (beamgen.derive.corner, tested)
CORNER = 1.5946116440568356 - 2


@cache
def norms(size: int, a: float, b: float) -> NDArray[np.float64]:
    """The norms of P_i^(a, b), i < size, in the weight (1 - t)^a (1 + t)^b."""
    nodes, weights = special.roots_jacobi(size + 1, a, b)  # exact for degree <= 2 size + 1
    return np.sqrt([np.sum(weights * special.eval_jacobi(i, a, b, nodes) ** 2) for i in range(size)])


def basis(size: int, t: NDArray[np.float64], a: float = CORNER, b: float = TIP) -> NDArray[np.float64]:
    """P_i^(a, b)(t) for i < size, normalised in the weight's inner product: shape
    (size,) + t.shape. phi_i is this times (1 - t)^a (1 + t)^b. By the three-term recurrence
    (DLMF 18.9.2), some 30 times faster than scipy.special.eval_jacobi degree by degree."""
    t = np.asarray(t, dtype=float)
    P = np.empty((size,) + t.shape)
    P[0] = 1.0
    if size > 1:
        P[1] = (a + 1) + (a + b + 2) * (t - 1) / 2
    for n in range(2, size):
        c = 2 * n + a + b
        P[n] = ((c - 1) * (c * (c - 2) * t + a * a - b * b) * P[n - 1]
                - 2 * (n + a - 1) * (n + b - 1) * c * P[n - 2]) / (2 * n * (n + a + b) * (c - 2))
    return P / norms(size, a, b).reshape((size,) + (1,) * t.ndim)
