"""The exact 2-D hydrodynamic function of an infinitely thin blade, computed: the reference
that Sader's rational fit and the published tables' kappa = 0 and A = 0 columns are checked
against (tests/test_hydro_tables.py).

A blade of width b = 2a oscillates normal to itself with velocity U exp(-i omega t) (Sader's
convention) in unsteady Stokes flow. Its force density f(x) on the fluid solves the integral
equation of Tuck (J. Eng. Math. 3, 29 (1969)),

    int_{-a}^{a} G(x - x') f(x') dx' = U,   2 pi mu G(r) = K0(R) + K1(R)/R - 1/R^2,  R = lambda r,

lambda^2 = -i omega/nu (Re lambda > 0): G is the normal velocity at distance r along the blade
of a unit normal point force, u = (1/mu)(delta_ij lap H - d_i d_j H) F_j with
H = (K0(lambda r) + log r)/(2 pi lambda^2), the Brinkman Stokeslet (derived in the docstring of
:func:`kernel`). In units a = mu = U = 1 the only parameter is Sader's Re = omega a^2/nu =
rho omega b^2/(4 eta), and lambda = sqrt(-i Re).

Galerkin: f = sum_n c_n T_n(x)/sqrt(1 - x^2), the edge singularity of a thin plate, tested
with the same functions. G's logarithm, -(1/2) log r, is integrated exactly by the classical
int log|x - x'| T_n(x')/sqrt(1 - x'^2) dx' = -pi log 2 (n = 0), -(pi/n) T_n(x) (checked by
quadrature in the tests), the rest by Gauss-Chebyshev in both variables. The blade's total
force on the fluid is pi c_0; the fluid's on the blade is minus that, and equal to Sader's
load (pi/4) rho omega^2 b^2 Gamma W (his Eq. 9) with W = U/(-i omega), so Gamma = i c_0/Re.

The remainder has an r^2 log r term, so the quadrature converges like N^-3; two node counts
and a Richardson step give 1e-7 or better against 2048 nodes, and both tables' zero columns to
their six digits.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray
from scipy.special import kve

EULER = 0.5772156649015329
SERIES_BELOW = 0.01  # |R| below which the remainder is its series (error O(R^4 log R) < 1e-7)


def kernel(R: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """2 pi mu G = K0(R) + K1(R)/R - 1/R^2 + (1/2) log(R/2), the part that is left when the
    logarithm -(1/2) log(R/2) is taken out; at R = 0 its limit -EULER/2 - 1/4.

    H(r) = (K0(lambda r) + log r)/(2 pi lambda^2) solves lap lap H - lambda^2 lap H = -delta
    with lap H free of a delta; at a point r along the blade from a normal force,
    u_z = (F/mu) H''(r), and K1' = -K0 - K1/z gives H'' = (K0 + K1/R - 1/R^2)/(2 pi).
    Below SERIES_BELOW the series -EULER/2 - 1/4 + R^2 (11/64 - (3/16)(log(R/2) + EULER)), from
    the ascending series of K0 and K1 (Abramowitz & Stegun 9.6.13, 9.6.11; derived here and
    tested against scipy), replaces the cancelling sum."""
    R = np.asarray(R, dtype=complex)
    out = np.empty(R.shape, dtype=complex)
    small = np.abs(R) < SERIES_BELOW
    z = R[small]
    with np.errstate(divide="ignore", invalid="ignore"):
        log_half = np.log(z / 2)
        out[small] = -EULER / 2 - 0.25 + z**2 * (11 / 64 - 3 / 16 * (log_half + EULER))
    out[small & (R == 0)] = -EULER / 2 - 0.25
    z = R[~small]
    scale = np.exp(-z)  # kve = kv exp(z): nothing underflows at large |R|
    out[~small] = (kve(0, z) + kve(1, z) / z) * scale - 1 / z**2 + 0.5 * np.log(z / 2)
    return out


def _solve(re: float, nodes: int) -> complex:
    """Gamma at ``nodes`` Gauss-Chebyshev points (module docstring)."""
    lam = np.sqrt(-1j * re)
    theta = (2 * np.arange(1, nodes + 1) - 1) * np.pi / (2 * nodes)
    x, weight = np.cos(theta), np.pi / nodes
    functions = nodes // 2
    T = np.cos(np.outer(np.arange(functions), theta)) * weight  # T_m at the nodes, with the weight
    distance = np.abs(x[:, None] - x[None, :])
    # 2 pi G = -(1/2) log(lambda r/2) + kernel = -(1/2) log r + [kernel - (1/2) log(lambda/2)]
    smooth = kernel(lam * distance) - 0.5 * np.log(lam / 2)
    log_part = np.zeros((functions, functions))
    log_part[0, 0] = -math.pi * math.log(2) * math.pi  # int T_0 (-pi log 2)/sqrt(1 - x^2)
    n = np.arange(1, functions)
    log_part[n, n] = -(math.pi / n) * math.pi / 2
    A = (-0.5 * log_part + T @ smooth @ T.T) / (2 * math.pi)
    rhs = np.zeros(functions, dtype=complex)
    rhs[0] = math.pi  # int T_0 U/sqrt(1 - x^2)
    c0 = np.linalg.solve(A, rhs)[0]
    return complex(1j * c0 / re)


def nodes_for(re: float) -> int:
    """The larger node count for Re: 20 |lambda| rounded up to a power of 2, from 64 to 4096."""
    return int(min(4096, max(64, 2 ** math.ceil(math.log2(20 * math.sqrt(re))))))


def gamma_blade(re: float, nodes: int | None = None) -> tuple[complex, float]:
    """Gamma of the thin blade at Sader's Re (his exp(-i omega t) convention), and the
    Richardson step's size relative to it (an error estimate): from ``nodes`` and half as many
    (default :func:`nodes_for`), Gamma_N + (Gamma_N - Gamma_N/2)/7 for the N^-3 convergence."""
    if not (math.isfinite(re) and re > 0):
        raise ValueError(f"Re must be finite and > 0, got {re}")
    n = nodes or nodes_for(re)
    fine, coarse = _solve(re, n), _solve(re, n // 2)
    step = (fine - coarse) / 7
    return fine + step, abs(step) / abs(fine)
