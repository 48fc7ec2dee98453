"""Sader's hydrodynamic function of a rectangular beam in an unbounded viscous fluid.

J. E. Sader, "Frequency response of cantilever beams immersed in viscous fluids with
applications to the atomic force microscope", J. Appl. Phys. 84, 64 (1998):

* Re = rho omega b^2/(4 eta) (Eq. 4);
* Gamma_circ = 1 + 4 i K1(-i sqrt(i Re))/(sqrt(i Re) K0(-i sqrt(i Re))) (Eq. 18), the exact
  function of a circular cylinder of diameter b;
* Gamma_rect = Omega(Re) Gamma_circ (Eq. 20), with Omega = Omega_r + i Omega_i the rational
  fits in tau = log10(Re) of Eq. (21a)-(21b), valid for 1e-6 <= Re <= 1e4.

Sader's time factor is exp(-i omega t). beamgen's is exp(+j omega t), so for real omega
the same physical load has the complex-conjugate amplitude: :func:`hydrodynamic_function`
returns conj(Gamma_Sader) = Gamma_r - j Gamma_i, with Gamma_i > 0 the damping.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.special import kve

# Eq. (21a)-(21b), lowest power first. The tau^5 coefficient of Omega_i's numerator is
# -0.000044510, as in the independent public implementations we compared (among them a
# port of Sader's own Mathematica script); one other code family uses -0.000045510. The two
# differ by 0.65% in Omega_i at Re = 1e-6, 1.2% at 1e4 and < 0.2% for 1e-2 <= Re <= 1e2.
OMEGA_R_NUMERATOR = (0.91324, -0.48274, 0.46842, -0.12886, 0.044055, -0.0035117, 0.00069085)
OMEGA_R_DENOMINATOR = (1.0, -0.56964, 0.48690, -0.13444, 0.045155, -0.0035862, 0.00069085)
OMEGA_I_NUMERATOR = (-0.024134, -0.029256, 0.016294, -0.00010961, 0.000064577, -0.000044510)
OMEGA_I_DENOMINATOR = (1.0, -0.59702, 0.55182, -0.18357, 0.079156, -0.014369, 0.0028361)

REYNOLDS_RANGE = (1e-6, 1e4)  # where Eq. (21) was fitted


def reynolds(omega: ArrayLike, rho_fluid: float, viscosity: float, width: float) -> NDArray[np.float64]:
    """Re = rho omega b^2/(4 eta), Eq. (4), for real angular frequency omega."""
    return rho_fluid * np.asarray(omega, dtype=float) * width**2 / (4 * viscosity)


def gamma_circular(re: ArrayLike) -> NDArray[np.complex128]:
    """Eq. (18), Sader's exp(-i omega t) convention."""
    root = np.sqrt(1j * np.asarray(re, dtype=float))
    z = -1j * root  # kve = kv exp(z): the scaling cancels in the ratio and nothing underflows
    return 1 + 4j * kve(1, z) / (root * kve(0, z))


def omega_correction(re: ArrayLike) -> NDArray[np.complex128]:
    """Eq. (21a)-(21b): Omega(Re) = Omega_r + i Omega_i."""
    tau = np.log10(np.asarray(re, dtype=float))

    def ratio(numerator, denominator):
        return np.polyval(numerator[::-1], tau) / np.polyval(denominator[::-1], tau)

    return ratio(OMEGA_R_NUMERATOR, OMEGA_R_DENOMINATOR) + 1j * ratio(OMEGA_I_NUMERATOR, OMEGA_I_DENOMINATOR)


def gamma_rectangular(re: ArrayLike) -> NDArray[np.complex128]:
    """Eq. (20), Sader's convention: Gamma_r + i Gamma_i, Gamma_i > 0."""
    return omega_correction(re) * gamma_circular(re)


def hydrodynamic_function(omega: ArrayLike, rho_fluid: float, viscosity: float, width: float) -> NDArray[np.complex128]:
    """Gamma of a rectangular beam in beamgen's exp(+j omega t) convention, at real omega:
    conj(Gamma_Sader) = Gamma_r - j Gamma_i."""
    return np.conj(gamma_rectangular(reynolds(omega, rho_fluid, viscosity, width)))
