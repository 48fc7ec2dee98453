"""The classical clamped-free Euler-Bernoulli cantilever in vacuum (the reference limit).

beta_k l solves 1 + cos(x) cosh(x) = 0, solved here in the equivalent, well-conditioned
form cos(x) + 1/cosh(x) = 0 near (k - 1/2) pi; omega_k = (beta_k l)^2 sqrt(EI/(rho S))/l^2.
"""

from __future__ import annotations

import math
from functools import cache

import mpmath


@cache  # the coupled model's compliance asks for the first 30 at every operator it builds
def eigenvalue(k: int, digits: int = 30) -> mpmath.mpf:
    """beta_k l of the k-th clamped-free mode (k >= 1)."""
    if k < 1:
        raise ValueError(f"mode index must be >= 1, got {k}")
    start = mpmath.mpf("1.8751040687119611664453082410782141625701117335311") if k == 1 else (k - 0.5) * mpmath.pi
    with mpmath.workdps(digits + 10):
        return +mpmath.findroot(lambda x: mpmath.cos(x) + mpmath.sech(x), start)


def angular_frequency(k: int, E: float, width: float, thickness: float, rho_beam: float, length: float) -> float:
    """omega_k (rad/s) of the clamped-free cantilever of rectangular section."""
    EI = E * width * thickness**3 / 12
    mass = rho_beam * width * thickness
    return float(eigenvalue(k)) ** 2 * math.sqrt(EI / mass) / length**2


def frequencies_beyond(top: float, E: float, width: float, thickness: float, rho_beam: float,
                       length: float) -> list[float]:
    """omega_1, omega_2, ... up to and including the first one above ``top`` (rad/s)."""
    found = [angular_frequency(1, E, width, thickness, rho_beam, length)]
    while found[-1] <= top:
        found.append(angular_frequency(len(found) + 1, E, width, thickness, rho_beam, length))
    return found
