"""The hydrodynamic function of a rectangular beam in an unbounded viscous fluid: Sader's 2-D
thin blade, and the published 3-D and finite-thickness tables (beamgen.strip.tables).

J. E. Sader, "Frequency response of cantilever beams immersed in viscous fluids with
applications to the atomic force microscope", J. Appl. Phys. 84, 64 (1998):

* Re = rho omega b^2/(4 eta) (Eq. 4);
* Gamma_circ = 1 + 4 i K1(-i sqrt(i Re))/(sqrt(i Re) K0(-i sqrt(i Re))) (Eq. 18), the exact
  function of a circular cylinder of diameter b;
* Gamma_rect = Omega(Re) Gamma_circ (Eq. 20), with Omega = Omega_r + i Omega_i the rational
  fits in tau = log10(Re) of Eq. (21a)-(21b), valid for 1e-6 <= Re <= 1e4.

Sader's time factor is exp(-i omega t). beamgen's is exp(+j omega t), so for real omega
the same physical load has the complex-conjugate amplitude: :func:`hydrodynamic_function`
returns conj(Gamma_Sader) = Gamma_r - j Gamma_i, with Gamma_i > 0 the damping; so do
:func:`gamma_three_d` and :func:`gamma_thick`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.special import kve

from ..parameters import ParameterError
from . import tables

# The hydrodynamic functions the strip model can load its wetted segment with.
HYDRO = {"2d": "Sader (1998): 2-D, infinitely thin blade (rational fit, 1e-6 <= Re <= 1e4)",
         "3d": "Van Eysden & Sader (2007): 3-D plate, the flexural wavenumber kappa = k width (table)",
         "thick": "Brumley, Willcox & Sader (2010): 2-D, thickness/width A <= 1 (table)"}

# Eq. (21a)-(21b), lowest power first. The tau^5 coefficient of Omega_i's numerator is
# -0.000044510, as in the independent public implementations we compared (among them a
# port of Sader's own Mathematica script); one other code family uses -0.000045510. The two
# differ by 0.65% in Omega_i at Re = 1e-6, 1.2% at 1e4 and < 0.2% for 1e-2 <= Re <= 1e2.
OMEGA_R_NUMERATOR = (0.91324, -0.48274, 0.46842, -0.12886, 0.044055, -0.0035117, 0.00069085)
OMEGA_R_DENOMINATOR = (1.0, -0.56964, 0.48690, -0.13444, 0.045155, -0.0035862, 0.00069085)
OMEGA_I_NUMERATOR = (-0.024134, -0.029256, 0.016294, -0.00010961, 0.000064577, -0.000044510)
OMEGA_I_DENOMINATOR = (1.0, -0.59702, 0.55182, -0.18357, 0.079156, -0.014369, 0.0028361)

REYNOLDS_RANGE = (1e-6, 1e4)  # where Eq. (21) was fitted


def reynolds(omega: ArrayLike, rho_fluid: float, viscosity: ArrayLike, width: float) -> NDArray[np.float64]:
    """Re = rho omega b^2/(4 eta), Eq. (4), for real angular frequency omega."""
    return rho_fluid * np.asarray(omega, dtype=float) * width**2 / (4 * viscosity)


def gamma_circular(re: ArrayLike) -> NDArray[np.complex128]:
    """Eq. (18), Sader's exp(-i omega t) convention; a complex Re continues it (:func:`continued`)."""
    root = np.sqrt(1j * np.asarray(re, dtype=complex))
    z = -1j * root  # kve = kv exp(z): the scaling cancels in the ratio and nothing underflows
    return 1 + 4j * kve(1, z) / (root * kve(0, z))


def omega_correction(re: ArrayLike) -> NDArray[np.complex128]:
    """Eq. (21a)-(21b): Omega(Re) = Omega_r + i Omega_i; at a complex Re, the same rational
    functions of the complex tau (their continuation off the real axis, where they were fitted)."""
    re = np.asarray(re)
    tau = np.log10(re.astype(complex) if np.iscomplexobj(re) else re.astype(float))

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


def continued(omega: ArrayLike, rho_fluid: float, viscosity: float, width: float) -> NDArray[np.complex128]:
    """:func:`hydrodynamic_function` continued analytically to complex omega: conj(Gamma_Sader(
    Re(conj omega))), the Schwarz reflection of Sader's function (exp(-i omega t): a decaying mode
    of beamgen's Im omega > 0 is Sader's conj(omega)). The strip model evaluates Gamma at Re omega
    instead; at Q of a few the two differ by tens of percent (docs/plate.md, Open fluid)."""
    re = rho_fluid * np.conj(np.asarray(omega, dtype=complex)) * width**2 / (4 * viscosity)
    return np.conj(gamma_rectangular(re))


def gamma_plate(kappa: ArrayLike, re: ArrayLike) -> NDArray[np.complex128]:
    """Gamma (Sader's convention) of an infinitely wide plate whose normal velocity varies as
    exp(i k x) along it, kappa = k b, re = rho omega b^2/eta (Van Eysden & Sader's Re): the
    large-kappa limit of their 3-D function, where the flow is 2-D in the plane of x and the
    normal. Derived here: stream function exp(i k x) (A exp(-k z) + B exp(-m z)) on each side,
    (m b)^2 = kappa^2 - i re; no slip gives k A + m B = 0; the B part carries no pressure, the A
    part p = -rho omega A exp(i k x); both faces push, so the force per length is
    (pi/4) rho omega^2 b^2 Gamma W with Gamma = 8/(pi kappa) / (1 - kappa/(m b)), evaluated as
    8 i (m b) (m b + kappa)/(pi kappa re), free of the cancellation in 1 - kappa/(m b) at small
    re. Inviscid (re -> inf): 8/(pi kappa); viscous (re -> 0): 12/(pi kappa) + i 16 kappa/(pi re)."""
    kappa, re = np.asarray(kappa, dtype=float), np.asarray(re, dtype=float)
    m = np.sqrt(kappa**2 - 1j * re)
    return 8j * m * (m + kappa) / (np.pi * kappa * re)


def gamma_three_d(omega: ArrayLike, rho_fluid: float, viscosity: ArrayLike, width: float,
                  kappa: ArrayLike, extend: bool = False) -> NDArray[np.complex128]:
    """Van Eysden & Sader's (2007) 3-D Gamma(kappa, Re) at real omega, in beamgen's convention;
    their Re = rho omega b^2/eta is four times Sader's (Eq. 4). TableRangeError outside their
    table; with ``extend``, above its largest Re the ratio to Sader's 2-D function frozen at
    that row (tables.frozen_ratio)."""
    re = 4 * reynolds(omega, rho_fluid, viscosity, width)
    what = "the 3-D hydrodynamic function"
    if extend:
        return np.conj(tables.frozen_ratio(tables.three_d(), re, kappa, lambda r: gamma_rectangular(r / 4), what))
    return np.conj(tables.checked(tables.three_d(), re, kappa, what,
                                  "; --extrapolate (API: extrapolate=True) extends it above its largest Re"))


def fit_range(hydro: str) -> tuple[float, float]:
    """Sader's Re (Eq. 4) where the hydrodynamic function ``hydro`` holds without
    extrapolation: Sader's fit, or the table's rows."""
    if hydro == "3d":
        low, high = tables.three_d().re_range
        return low / 4, high / 4
    return tables.thick().re_range if hydro == "thick" else REYNOLDS_RANGE


def gamma_thick(omega: ArrayLike, rho_fluid: float, viscosity: ArrayLike, width: float,
                aspect: float) -> NDArray[np.complex128]:
    """Brumley, Willcox & Sader's (2010) Gamma of a section of thickness/width ``aspect`` at real
    omega (Sader's Re, Eq. 4), in beamgen's convention. TableRangeError outside their table."""
    re = reynolds(omega, rho_fluid, viscosity, width)
    return np.conj(tables.checked(tables.thick(), re, aspect, "the finite-thickness hydrodynamic function"))


def check_hydro(model: str, hydro: str) -> None:
    """ParameterError unless ``hydro`` is one of HYDRO, and "2d" for a model other than strip
    (only the strip model takes a hydrodynamic function)."""
    if hydro not in HYDRO:
        raise ParameterError(f"unknown hydrodynamic function {hydro!r}; available: {', '.join(HYDRO)}")
    if hydro != "2d" and model != "strip":
        raise ParameterError("hydro applies to model strip only")
