# Generated from templates/numpy_module.py.jinja by `make regenerate`. Do not edit.
"""Strip model (Sader 1998 hydrodynamic load on the wetted segment): frequency matrix.

Vectorised NumPy evaluation. Every function takes omega (complex, rad/s) and the model parameters (SI units), broadcasts them against each
other and returns complex128 arrays; matrix-valued functions append their two axes.
"""

import numpy

ARGUMENTS = ("omega", "E", "rho_beam", "width", "thickness", "length", "rho_fluid", "immersion", "hydro_re", "hydro_im", )


def _branches(omega, EI, mass):
    """Omega in the closed first quadrant (Omega**4 = mass omega**2/EI), with its
    omega-derivative."""
    root = (mass / EI) ** 0.25 * numpy.sqrt(omega)
    Omega = numpy.where(root.imag < 0, 1j * root, root)
    with numpy.errstate(divide="ignore", invalid="ignore"):
        dOmega = Omega / (2 * omega)
    return Omega, dOmega


def prepare(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im):
    """The arguments as broadcast arrays and the quantities derived from them, which every
    function below forms first: formed once and passed as ``prepared`` to several functions
    of the same arguments, they are not formed again."""
    omega = numpy.asarray(omega, dtype=numpy.complex128)
    E = numpy.asarray(E, dtype=numpy.float64)
    rho_beam = numpy.asarray(rho_beam, dtype=numpy.float64)
    width = numpy.asarray(width, dtype=numpy.float64)
    thickness = numpy.asarray(thickness, dtype=numpy.float64)
    length = numpy.asarray(length, dtype=numpy.float64)
    rho_fluid = numpy.asarray(rho_fluid, dtype=numpy.float64)
    immersion = numpy.asarray(immersion, dtype=numpy.float64)
    hydro_re = numpy.asarray(hydro_re, dtype=numpy.float64)
    hydro_im = numpy.asarray(hydro_im, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(omega.shape, E.shape, rho_beam.shape, width.shape, thickness.shape, length.shape, rho_fluid.shape, immersion.shape, hydro_re.shape, hydro_im.shape, )
    EI = (1/12)*E*thickness**3*width
    mass = rho_beam*thickness*width
    wet_ratio = (1 + (1/4)*numpy.pi*rho_fluid*width**2*(1j*hydro_im + hydro_re)/mass)**(1/4)
    Omega, dOmega = _branches(omega, EI, mass)
    # value[()] makes a 0-d array a NumPy scalar and leaves an array as it is: at a single
    # point the functions' operations then take NumPy's scalar path (0.3 ms, not 0.4, for M9)
    return (shape, *(value[()] for value in (omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, EI, mass, wet_ratio, Omega, dOmega)))


def matrix(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, *, out=None, prepared=None):
    """8x8 of the free tip, the surface continuity and the clamp, local scaled bases, Gamma frozen.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega and parameters, to skip forming it again."""
    (shape, omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, EI, mass, wet_ratio, Omega, dOmega) = prepared if prepared is not None else prepare(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im)
    _c0 = 1j*wet_ratio
    _c1 = Omega*immersion
    _c2 = numpy.exp(_c0*_c1)
    _c3 = numpy.exp(-_c1*wet_ratio)
    _c4 = immersion - length
    _c5 = Omega*_c4
    _k0 = -1j
    _c6 = numpy.exp(_c5*_k0)
    _c7 = -numpy.exp(_c5)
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
    _k1 = -_c4
    _c18 = Omega*_k1
    _c19 = numpy.exp(1j*_c18)
    _c20 = numpy.exp(-_c18)
    if out is None:
        out = numpy.zeros(shape + (8, 8), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 4, 4] = 0
        out[..., 4, 5] = 0
        out[..., 4, 6] = 0
        out[..., 4, 7] = 0
        out[..., 5, 4] = 0
        out[..., 5, 5] = 0
        out[..., 5, 6] = 0
        out[..., 5, 7] = 0
        out[..., 6, 0] = 0
        out[..., 6, 1] = 0
        out[..., 6, 2] = 0
        out[..., 6, 3] = 0
        out[..., 7, 0] = 0
        out[..., 7, 1] = 0
        out[..., 7, 2] = 0
        out[..., 7, 3] = 0
    out[..., 0, 0] = _c2
    out[..., 0, 1] = 1
    out[..., 0, 2] = _c3
    out[..., 0, 3] = 1
    out[..., 0, 4] = -1
    out[..., 0, 5] = -_c6
    out[..., 0, 6] = -1
    out[..., 0, 7] = _c7
    out[..., 1, 0] = _c0*_c2
    out[..., 1, 1] = -_c0
    out[..., 1, 2] = -_c3*wet_ratio
    out[..., 1, 3] = wet_ratio
    out[..., 1, 4] = _c8
    out[..., 1, 5] = _c9
    out[..., 1, 6] = 1
    out[..., 1, 7] = _c7
    out[..., 2, 0] = _c11
    out[..., 2, 1] = _c12
    out[..., 2, 2] = _c13
    out[..., 2, 3] = _c10
    out[..., 2, 4] = 1
    out[..., 2, 5] = _c6
    out[..., 2, 6] = -1
    out[..., 2, 7] = _c7
    out[..., 3, 0] = -_c16
    out[..., 3, 1] = _c15
    out[..., 3, 2] = -_c17
    out[..., 3, 3] = _c14
    out[..., 3, 4] = 1j
    out[..., 3, 5] = -_c9
    out[..., 3, 6] = 1
    out[..., 3, 7] = _c7
    out[..., 4, 0] = _c12
    out[..., 4, 1] = _c11
    out[..., 4, 2] = _c10
    out[..., 4, 3] = _c13
    out[..., 5, 0] = -_c15
    out[..., 5, 1] = _c16
    out[..., 5, 2] = -_c14
    out[..., 5, 3] = _c17
    out[..., 6, 4] = _c19
    out[..., 6, 5] = 1
    out[..., 6, 6] = _c20
    out[..., 6, 7] = 1
    out[..., 7, 4] = 1j*_c19
    out[..., 7, 5] = _c8
    out[..., 7, 6] = -_c20
    out[..., 7, 7] = 1
    return out


def matrix_domega(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, *, out=None, prepared=None):
    """d(matrix)/d(omega) at fixed Gamma.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega and parameters, to skip forming it again."""
    (shape, omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, EI, mass, wet_ratio, Omega, dOmega) = prepared if prepared is not None else prepare(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im)
    _c0 = immersion*wet_ratio
    _c1 = Omega*_c0
    _c2 = dOmega*numpy.exp(1j*_c1)
    _c3 = dOmega*numpy.exp(-_c1)
    _c4 = immersion - length
    _c5 = Omega*_c4
    _c6 = _c4*dOmega
    _k0 = -1j
    _c7 = _c6*numpy.exp(_c5*_k0)
    _c8 = 1j*_c7
    _c9 = -_c6*numpy.exp(_c5)
    _c10 = immersion*wet_ratio**2
    _c11 = wet_ratio**3
    _c12 = _c2*immersion
    _c13 = _c11*_c12*_k0
    _c14 = _c3*immersion
    _c15 = -_c11*_c14
    _c16 = wet_ratio**4
    _c17 = _c12*_c16
    _c18 = _c14*_c16
    _c19 = -_c4
    _c20 = Omega*_c19
    _c21 = _c19*dOmega
    _c22 = _c21*numpy.exp(1j*_c20)
    _c23 = _c21*numpy.exp(-_c20)
    if out is None:
        out = numpy.zeros(shape + (8, 8), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 1] = 0
        out[..., 0, 3] = 0
        out[..., 0, 4] = 0
        out[..., 0, 6] = 0
        out[..., 1, 1] = 0
        out[..., 1, 3] = 0
        out[..., 1, 4] = 0
        out[..., 1, 6] = 0
        out[..., 2, 1] = 0
        out[..., 2, 3] = 0
        out[..., 2, 4] = 0
        out[..., 2, 6] = 0
        out[..., 3, 1] = 0
        out[..., 3, 3] = 0
        out[..., 3, 4] = 0
        out[..., 3, 6] = 0
        out[..., 4, 0] = 0
        out[..., 4, 2] = 0
        out[..., 4, 4] = 0
        out[..., 4, 5] = 0
        out[..., 4, 6] = 0
        out[..., 4, 7] = 0
        out[..., 5, 0] = 0
        out[..., 5, 2] = 0
        out[..., 5, 4] = 0
        out[..., 5, 5] = 0
        out[..., 5, 6] = 0
        out[..., 5, 7] = 0
        out[..., 6, 0] = 0
        out[..., 6, 1] = 0
        out[..., 6, 2] = 0
        out[..., 6, 3] = 0
        out[..., 6, 5] = 0
        out[..., 6, 7] = 0
        out[..., 7, 0] = 0
        out[..., 7, 1] = 0
        out[..., 7, 2] = 0
        out[..., 7, 3] = 0
        out[..., 7, 5] = 0
        out[..., 7, 7] = 0
    out[..., 0, 0] = 1j*_c0*_c2
    out[..., 0, 2] = -_c0*_c3
    out[..., 0, 5] = _c8
    out[..., 0, 7] = _c9
    out[..., 1, 0] = -_c10*_c2
    out[..., 1, 2] = _c10*_c3
    out[..., 1, 5] = _c7
    out[..., 1, 7] = _c9
    out[..., 2, 0] = _c13
    out[..., 2, 2] = _c15
    out[..., 2, 5] = -_c8
    out[..., 2, 7] = _c9
    out[..., 3, 0] = _c17
    out[..., 3, 2] = _c18
    out[..., 3, 5] = -_c7
    out[..., 3, 7] = _c9
    out[..., 4, 1] = _c13
    out[..., 4, 3] = _c15
    out[..., 5, 1] = -_c17
    out[..., 5, 3] = -_c18
    out[..., 6, 4] = 1j*_c22
    out[..., 6, 6] = -_c23
    out[..., 7, 4] = -_c22
    out[..., 7, 6] = _c23
    return out


def log_scale(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, *, out=None, prepared=None):
    """log D - log det(matrix): D, the determinant in the paper's bases, is entire in omega.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega and parameters, to skip forming it again."""
    (shape, omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, EI, mass, wet_ratio, Omega, dOmega) = prepared if prepared is not None else prepare(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im)
    _k0 = -immersion + length
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = Omega*(1 - 1j)*(_k0 + immersion*wet_ratio)
    return out


def log_scale_domega(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, *, out=None, prepared=None):
    """d(log_scale)/d(omega) at fixed Gamma.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega and parameters, to skip forming it again."""
    (shape, omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, EI, mass, wet_ratio, Omega, dOmega) = prepared if prepared is not None else prepare(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im)
    _k0 = -immersion + length
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = dOmega*(1 - 1j)*(_k0 + immersion*wet_ratio)
    return out


def wet_row(omega, t, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, *, out=None, prepared=None):
    """Row r(t) with u = r(t) . X on the wetted segment, t from the tip.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega and parameters, to skip forming it again."""
    (shape, omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, EI, mass, wet_ratio, Omega, dOmega) = prepared if prepared is not None else prepare(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im)
    t = numpy.asarray(t, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, t.shape, )
    _c0 = Omega*wet_ratio
    _c1 = _c0*t
    _c2 = _c0*(-immersion + t)
    _k0 = -1j
    if out is None:
        out = numpy.zeros(shape + (8,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 4] = 0
        out[..., 5] = 0
        out[..., 6] = 0
        out[..., 7] = 0
    out[..., 0] = numpy.exp(1j*_c1)
    out[..., 1] = numpy.exp(_c2*_k0)
    out[..., 2] = numpy.exp(-_c1)
    out[..., 3] = numpy.exp(_c2)
    return out


def dry_row(omega, t, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, *, out=None, prepared=None):
    """Row r(t) with u = r(t) . X on the dry segment, t from the surface.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega and parameters, to skip forming it again."""
    (shape, omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, EI, mass, wet_ratio, Omega, dOmega) = prepared if prepared is not None else prepare(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im)
    t = numpy.asarray(t, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, t.shape, )
    _c0 = Omega*t
    _k0 = immersion - length
    _c1 = Omega*(_k0 + t)
    _k1 = -1j
    if out is None:
        out = numpy.zeros(shape + (8,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0] = 0
        out[..., 1] = 0
        out[..., 2] = 0
        out[..., 3] = 0
    out[..., 4] = numpy.exp(1j*_c0)
    out[..., 5] = numpy.exp(_c1*_k1)
    out[..., 6] = numpy.exp(-_c0)
    out[..., 7] = numpy.exp(_c1)
    return out


def wet_slope_row(omega, t, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, *, out=None, prepared=None):
    """Row r'(t) with du/dt = r'(t) . X on the wetted segment, t from the tip.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega and parameters, to skip forming it again."""
    (shape, omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, EI, mass, wet_ratio, Omega, dOmega) = prepared if prepared is not None else prepare(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im)
    t = numpy.asarray(t, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, t.shape, )
    _c0 = Omega*wet_ratio
    _c1 = _c0*t
    _c2 = 1j*_c0
    _c3 = _c0*(-immersion + t)
    _k0 = -1j
    if out is None:
        out = numpy.zeros(shape + (8,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 4] = 0
        out[..., 5] = 0
        out[..., 6] = 0
        out[..., 7] = 0
    out[..., 0] = _c2*numpy.exp(1j*_c1)
    out[..., 1] = -_c2*numpy.exp(_c3*_k0)
    out[..., 2] = -_c0*numpy.exp(-_c1)
    out[..., 3] = _c0*numpy.exp(_c3)
    return out


def dry_slope_row(omega, t, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, *, out=None, prepared=None):
    """Row r'(t) with du/dt = r'(t) . X on the dry segment, t from the surface.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega and parameters, to skip forming it again."""
    (shape, omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im, EI, mass, wet_ratio, Omega, dOmega) = prepared if prepared is not None else prepare(omega, E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im)
    t = numpy.asarray(t, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, t.shape, )
    _c0 = Omega*t
    _c1 = 1j*Omega
    _k0 = immersion - length
    _c2 = Omega*(_k0 + t)
    _k1 = -1j
    if out is None:
        out = numpy.zeros(shape + (8,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0] = 0
        out[..., 1] = 0
        out[..., 2] = 0
        out[..., 3] = 0
    out[..., 4] = _c1*numpy.exp(1j*_c0)
    out[..., 5] = -_c1*numpy.exp(_c2*_k1)
    out[..., 6] = -Omega*numpy.exp(-_c0)
    out[..., 7] = Omega*numpy.exp(_c2)
    return out
