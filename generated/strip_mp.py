# Generated from templates/mpmath_module.py.jinja by `make regenerate`. Do not edit.
"""Strip model (Sader 1998 hydrodynamic load on the wetted segment): frequency matrix.

High-precision twin of the NumPy module: scalar arguments, mpmath arithmetic at the
working precision the caller sets (``mpmath.mp.dps``). Matrix-valued functions return
``mpmath.matrix``, vector-valued ones a list. ``prepare`` forms the inputs every function
forms first; passed as ``prepared`` to several functions of the same arguments, at the same
precision, they are not formed again.
"""

import mpmath

ARGUMENTS = ("omega", "E", "rho_beam", "width", "thickness", "length", "rho_fluid", "immersion", "hydro_re", "hydro_im", )


def _branches(omega, EI, mass):
    """The same branch as the NumPy module's ``_branches``."""
    root = mpmath.root(mass / EI, 4) * mpmath.sqrt(omega)
    Omega = 1j * root if mpmath.im(root) < 0 else root
    return Omega, Omega / (2 * omega)


def prepare(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im):
    """The arguments as mpmath numbers and the quantities derived from them."""
    omega = mpmath.mpc(omega)
    E = mpmath.mpf(E)
    rho_beam = mpmath.mpf(rho_beam)
    width = mpmath.mpf(width)
    thickness = mpmath.mpf(thickness)
    length = mpmath.mpf(length)
    rho_fluid = mpmath.mpf(rho_fluid)
    immersion = mpmath.mpf(immersion)
    hydro_re = mpmath.mpf(hydro_re)
    hydro_im = mpmath.mpf(hydro_im)
    EI = (mpmath.mpf(1)/mpmath.mpf(12))*E*thickness**3*width
    mass = rho_beam*thickness*width
    wet_ratio = (1 + (mpmath.mpf(1)/mpmath.mpf(4))*mpmath.pi*rho_fluid*width**2*(1j*hydro_im + hydro_re)/mass)**(mpmath.mpf(1)/mpmath.mpf(4))
    Omega, dOmega = _branches(omega, EI, mass)
    return (omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, EI, mass, wet_ratio, Omega, dOmega)


def matrix(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, *, prepared=None):
    """8x8 of the free tip, the surface continuity and the clamp, local scaled bases, Gamma frozen."""
    if prepared is None:
        prepared = prepare(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im)
    (omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, EI, mass, wet_ratio, Omega, dOmega) = prepared
    _c0 = 1j*wet_ratio
    _c1 = Omega*immersion
    _c2 = mpmath.exp(_c0*_c1)
    _c3 = mpmath.exp(-_c1*wet_ratio)
    _c4 = immersion - length
    _c5 = Omega*_c4
    _c6 = mpmath.exp(-1j*_c5)
    _c7 = -mpmath.exp(_c5)
    _c8 = -1j
    _c9 = 1j*_c6
    _c10 = wet_ratio**2
    _c11 = -_c10*_c2
    _c12 = -_c10
    _c13 = _c10*_c3
    _c14 = wet_ratio**3
    _c15 = 1j*_c14
    _c16 = _c15*_c2
    _c17 = _c14*_c3
    _c18 = -Omega*_c4
    _c19 = mpmath.exp(1j*_c18)
    _c20 = mpmath.exp(-_c18)
    out = mpmath.matrix(8, 8)
    out[0, 0] = _c2
    out[0, 1] = 1
    out[0, 2] = _c3
    out[0, 3] = 1
    out[0, 4] = -1
    out[0, 5] = -_c6
    out[0, 6] = -1
    out[0, 7] = _c7
    out[1, 0] = _c0*_c2
    out[1, 1] = -_c0
    out[1, 2] = -_c3*wet_ratio
    out[1, 3] = wet_ratio
    out[1, 4] = _c8
    out[1, 5] = _c9
    out[1, 6] = 1
    out[1, 7] = _c7
    out[2, 0] = _c11
    out[2, 1] = _c12
    out[2, 2] = _c13
    out[2, 3] = _c10
    out[2, 4] = 1
    out[2, 5] = _c6
    out[2, 6] = -1
    out[2, 7] = _c7
    out[3, 0] = -_c16
    out[3, 1] = _c15
    out[3, 2] = -_c17
    out[3, 3] = _c14
    out[3, 4] = 1j
    out[3, 5] = -_c9
    out[3, 6] = 1
    out[3, 7] = _c7
    out[4, 0] = _c12
    out[4, 1] = _c11
    out[4, 2] = _c10
    out[4, 3] = _c13
    out[5, 0] = -_c15
    out[5, 1] = _c16
    out[5, 2] = -_c14
    out[5, 3] = _c17
    out[6, 4] = _c19
    out[6, 5] = 1
    out[6, 6] = _c20
    out[6, 7] = 1
    out[7, 4] = 1j*_c19
    out[7, 5] = _c8
    out[7, 6] = -_c20
    out[7, 7] = 1
    return out


def matrix_domega(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, *, prepared=None):
    """d(matrix)/d(omega) at fixed Gamma."""
    if prepared is None:
        prepared = prepare(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im)
    (omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, EI, mass, wet_ratio, Omega, dOmega) = prepared
    _c0 = immersion*wet_ratio
    _c1 = Omega*_c0
    _c2 = dOmega*mpmath.exp(1j*_c1)
    _c3 = dOmega*mpmath.exp(-_c1)
    _c4 = immersion - length
    _c5 = Omega*_c4
    _c6 = _c4*dOmega
    _c7 = _c6*mpmath.exp(-1j*_c5)
    _c8 = 1j*_c7
    _c9 = -_c6*mpmath.exp(_c5)
    _c10 = immersion*wet_ratio**2
    _c11 = wet_ratio**3
    _c12 = _c2*immersion
    _c13 = -1j*_c11*_c12
    _c14 = _c3*immersion
    _c15 = -_c11*_c14
    _c16 = wet_ratio**4
    _c17 = _c12*_c16
    _c18 = _c14*_c16
    _c19 = -_c4
    _c20 = Omega*_c19
    _c21 = _c19*dOmega
    _c22 = _c21*mpmath.exp(1j*_c20)
    _c23 = _c21*mpmath.exp(-_c20)
    out = mpmath.matrix(8, 8)
    out[0, 0] = 1j*_c0*_c2
    out[0, 2] = -_c0*_c3
    out[0, 5] = _c8
    out[0, 7] = _c9
    out[1, 0] = -_c10*_c2
    out[1, 2] = _c10*_c3
    out[1, 5] = _c7
    out[1, 7] = _c9
    out[2, 0] = _c13
    out[2, 2] = _c15
    out[2, 5] = -_c8
    out[2, 7] = _c9
    out[3, 0] = _c17
    out[3, 2] = _c18
    out[3, 5] = -_c7
    out[3, 7] = _c9
    out[4, 1] = _c13
    out[4, 3] = _c15
    out[5, 1] = -_c17
    out[5, 3] = -_c18
    out[6, 4] = 1j*_c22
    out[6, 6] = -_c23
    out[7, 4] = -_c22
    out[7, 6] = _c23
    return out


def log_scale(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, *, prepared=None):
    """log D - log det(matrix): D, the determinant in the paper's bases, is entire in omega."""
    if prepared is None:
        prepared = prepare(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im)
    (omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, EI, mass, wet_ratio, Omega, dOmega) = prepared
    return Omega*(1 - 1j)*(immersion*wet_ratio - immersion + length)


def log_scale_domega(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, *, prepared=None):
    """d(log_scale)/d(omega) at fixed Gamma."""
    if prepared is None:
        prepared = prepare(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im)
    (omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, EI, mass, wet_ratio, Omega, dOmega) = prepared
    return dOmega*(1 - 1j)*(immersion*wet_ratio - immersion + length)


def wet_row(omega, t, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, *, prepared=None):
    """Row r(t) with u = r(t) . X on the wetted segment, t from the tip."""
    if prepared is None:
        prepared = prepare(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im)
    (omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, EI, mass, wet_ratio, Omega, dOmega) = prepared
    t = mpmath.mpf(t)
    _c0 = Omega*wet_ratio
    _c1 = _c0*t
    _c2 = _c0*(-immersion + t)
    out = [mpmath.mpc(0)] * 8
    out[0] = mpmath.exp(1j*_c1)
    out[1] = mpmath.exp(-1j*_c2)
    out[2] = mpmath.exp(-_c1)
    out[3] = mpmath.exp(_c2)
    return out


def dry_row(omega, t, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, *, prepared=None):
    """Row r(t) with u = r(t) . X on the dry segment, t from the surface."""
    if prepared is None:
        prepared = prepare(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im)
    (omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, EI, mass, wet_ratio, Omega, dOmega) = prepared
    t = mpmath.mpf(t)
    _c0 = Omega*t
    _c1 = Omega*(immersion - length + t)
    out = [mpmath.mpc(0)] * 8
    out[4] = mpmath.exp(1j*_c0)
    out[5] = mpmath.exp(-1j*_c1)
    out[6] = mpmath.exp(-_c0)
    out[7] = mpmath.exp(_c1)
    return out


def wet_slope_row(omega, t, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, *, prepared=None):
    """Row r'(t) with du/dt = r'(t) . X on the wetted segment, t from the tip."""
    if prepared is None:
        prepared = prepare(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im)
    (omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, EI, mass, wet_ratio, Omega, dOmega) = prepared
    t = mpmath.mpf(t)
    _c0 = Omega*wet_ratio
    _c1 = _c0*t
    _c2 = 1j*_c0
    _c3 = _c0*(-immersion + t)
    out = [mpmath.mpc(0)] * 8
    out[0] = _c2*mpmath.exp(1j*_c1)
    out[1] = -_c2*mpmath.exp(-1j*_c3)
    out[2] = -_c0*mpmath.exp(-_c1)
    out[3] = _c0*mpmath.exp(_c3)
    return out


def dry_slope_row(omega, t, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, *, prepared=None):
    """Row r'(t) with du/dt = r'(t) . X on the dry segment, t from the surface."""
    if prepared is None:
        prepared = prepare(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im)
    (omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, EI, mass, wet_ratio, Omega, dOmega) = prepared
    t = mpmath.mpf(t)
    _c0 = Omega*t
    _c1 = 1j*Omega
    _c2 = Omega*(immersion - length + t)
    out = [mpmath.mpc(0)] * 8
    out[4] = _c1*mpmath.exp(1j*_c0)
    out[5] = -_c1*mpmath.exp(-1j*_c2)
    out[6] = -Omega*mpmath.exp(-_c0)
    out[7] = Omega*mpmath.exp(_c2)
    return out
