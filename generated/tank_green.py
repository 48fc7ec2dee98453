# Generated from templates/numpy_module.py.jinja by `make regenerate`. Do not edit.
"""Coupled tank model: the tank's Green's function of index n, summed by Kummer's method.

Vectorised NumPy evaluation. Every function takes omega (complex, rad/s), the fluid
wavenumber index n and the model parameters (SI units), broadcasts them against each
other and returns complex128 arrays; matrix-valued functions append their two axes.
"""

import numpy

ARGUMENTS = ("omega", "n", "E", "rho_beam", "width", "thickness", "length", "rho_fluid", "viscosity", "immersion", "tank_width", "tank_depth", "position", "load_width", )


def _branches(omega, beta, nu, EI, mass):
    """Omega in the closed first quadrant (Omega**4 = mass omega**2/EI) and the principal
    q = sqrt(beta**2 + j omega/nu), with their omega-derivatives."""
    root = (mass / EI) ** 0.25 * numpy.sqrt(omega)
    Omega = numpy.where(root.imag < 0, 1j * root, root)
    q = numpy.sqrt(beta**2 + 1j * omega / nu)
    with numpy.errstate(divide="ignore", invalid="ignore"):
        dOmega = Omega / (2 * omega)
        dq = 1j / (2 * nu * q)
    return Omega, q, dOmega, dq


def prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width):
    """The arguments as broadcast arrays and the quantities derived from them, which every
    function below forms first: formed once and passed as ``prepared`` to several functions
    of the same arguments, they are not formed again."""
    omega = numpy.asarray(omega, dtype=numpy.complex128)
    n = numpy.asarray(n, dtype=numpy.float64)
    E = numpy.asarray(E, dtype=numpy.float64)
    rho_beam = numpy.asarray(rho_beam, dtype=numpy.float64)
    width = numpy.asarray(width, dtype=numpy.float64)
    thickness = numpy.asarray(thickness, dtype=numpy.float64)
    length = numpy.asarray(length, dtype=numpy.float64)
    rho_fluid = numpy.asarray(rho_fluid, dtype=numpy.float64)
    viscosity = numpy.asarray(viscosity, dtype=numpy.float64)
    immersion = numpy.asarray(immersion, dtype=numpy.float64)
    tank_width = numpy.asarray(tank_width, dtype=numpy.float64)
    tank_depth = numpy.asarray(tank_depth, dtype=numpy.float64)
    position = numpy.asarray(position, dtype=numpy.float64)
    load_width = numpy.asarray(load_width, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(omega.shape, n.shape, E.shape, rho_beam.shape, width.shape, thickness.shape, length.shape, rho_fluid.shape, viscosity.shape, immersion.shape, tank_width.shape, tank_depth.shape, position.shape, load_width.shape, )
    beta = numpy.pi*n/tank_width
    nu = viscosity/rho_fluid
    EI = (1/12)*E*thickness**3*width
    mass = rho_beam*thickness*width
    Omega, q, dOmega, dq = _branches(omega, beta, nu, EI, mass)
    # value[()] makes a 0-d array a NumPy scalar and leaves an array as it is: at a single
    # point the functions' operations then take NumPy's scalar path (0.3 ms, not 0.4, for M9)
    return (shape, *(value[()] for value in (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq)))


def reflection_matrix(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """M (4x4): the tank's four conditions on the reflection basis; singular at the modes of the tank with no beam.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = numpy.exp(-beta*tank_depth)
    _k0 = -tank_depth
    _c1 = numpy.exp(_k0*q)
    _c2 = _c0*beta
    _c3 = _c1*q
    _c4 = beta**2
    _c5 = 2*_c4
    _c6 = _c4 + q**2
    _k1 = -beta
    _k2 = -_c5
    if out is None:
        out = numpy.zeros(shape + (4, 4), dtype=numpy.complex128)
    out[..., 0, 0] = 1
    out[..., 0, 1] = _c0
    out[..., 0, 2] = 1
    out[..., 0, 3] = _c1
    out[..., 1, 0] = -beta
    out[..., 1, 1] = _c2
    out[..., 1, 2] = -q
    out[..., 1, 3] = _c3
    out[..., 2, 0] = _c0*_c5
    out[..., 2, 1] = _c5
    out[..., 2, 2] = _c1*_c6
    out[..., 2, 3] = _c6
    out[..., 3, 0] = _c2*_c6
    out[..., 3, 1] = _c6*_k1
    out[..., 3, 2] = _c3*_c5
    out[..., 3, 3] = _k2*q
    return out


def reflection_matrix_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(reflection_matrix)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = q*tank_depth
    _c1 = numpy.exp(-_c0)
    _c2 = _c1*dq
    _c3 = _c2*tank_depth
    _c4 = _c0*_c2
    _c5 = beta**2
    _c6 = 2*dq
    _c7 = _c6*q
    _c8 = _c7*beta
    _k0 = -2*_c5
    _k1 = 2*_c5
    _k2 = -_c5
    if out is None:
        out = numpy.zeros(shape + (4, 4), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 0] = 0
        out[..., 0, 1] = 0
        out[..., 0, 2] = 0
        out[..., 1, 0] = 0
        out[..., 1, 1] = 0
        out[..., 2, 0] = 0
        out[..., 2, 1] = 0
    out[..., 0, 3] = -_c3
    out[..., 1, 2] = -dq
    out[..., 1, 3] = _c1*dq - _c4
    out[..., 2, 2] = 2*_c2*q - _c3*(_c5 + q**2)
    out[..., 2, 3] = _c7
    out[..., 3, 0] = _c8*numpy.exp(-beta*tank_depth)
    out[..., 3, 1] = -_c8
    out[..., 3, 2] = _c1*_k1*dq + _c4*_k0
    out[..., 3, 3] = _c6*_k2
    return out


def reflection_source_x(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """S (4x4): w_x B_x of minus the free-space part's conditions for a unit force along x at height source is S @ BASIS(source), BASIS = exp(-beta s), exp(-beta (H - s)), exp(-q s), exp(-q (H - s)).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = numpy.sin(beta*position)/viscosity
    _c0 = _k0/((-beta + q)*(beta + q))
    _c1 = (1/2)*_c0
    _c2 = _c1*beta
    _c3 = beta**2
    _c4 = _c1*_c3
    _c5 = _c0*beta**3
    _c6 = _c3 + q**2
    if out is None:
        out = numpy.zeros(shape + (4, 4), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 1] = 0
        out[..., 0, 3] = 0
        out[..., 1, 1] = 0
        out[..., 1, 3] = 0
        out[..., 2, 0] = 0
        out[..., 2, 2] = 0
        out[..., 3, 0] = 0
        out[..., 3, 2] = 0
    out[..., 0, 0] = -_c2
    out[..., 0, 2] = _c2
    out[..., 1, 0] = -_c4
    out[..., 1, 2] = _c2*q
    out[..., 2, 1] = _c5
    out[..., 2, 3] = -_c2*_c6
    out[..., 3, 1] = _c4*_c6
    out[..., 3, 3] = -_c5*q
    return out


def reflection_source_x_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(reflection_source_x)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = viscosity**(-1.0)
    _c1 = numpy.sin(beta*position)
    _k0 = _c0*_c1
    _c2 = _k0*dq
    _c3 = (1/2)*_c2
    _c4 = _c3*beta
    _c5 = beta + q
    _c6 = _c5**(-1.0)
    _c7 = -beta + q
    _c8 = _c7**(-2.0)
    _c9 = _c6*_c8
    _c10 = _c4*_c9
    _c11 = _c7**(-1.0)
    _c12 = _c11/_c5**2
    _c13 = _c12*_c4
    _c14 = _c10 + _c13
    _c15 = beta**2
    _c16 = _c15*_c3
    _c17 = _c16*_c9
    _c18 = _c12*_c16
    _c19 = _c2*beta**3
    _c20 = _c19*_c6
    _c21 = _c20*_c8
    _c22 = _c12*_c19
    _c23 = _c15 + q**2
    _k1 = (1/2)*_c0*_c1*beta
    _k2 = -beta
    _k3 = _c0*_c1*_c15
    if out is None:
        out = numpy.zeros(shape + (4, 4), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 1] = 0
        out[..., 0, 3] = 0
        out[..., 1, 1] = 0
        out[..., 1, 3] = 0
        out[..., 2, 0] = 0
        out[..., 2, 2] = 0
        out[..., 3, 0] = 0
        out[..., 3, 2] = 0
    out[..., 0, 0] = _c14
    out[..., 0, 2] = -_c14
    out[..., 1, 0] = _c17 + _c18
    out[..., 1, 2] = -_c10*q + _c11*_c6*_k1*dq - _c13*q
    out[..., 2, 1] = -_c21 - _c22
    out[..., 2, 3] = _c10*_c23 + _c11*_c2*_c6*_k2*q + _c13*_c23
    out[..., 3, 1] = _c11*_c6*_k3*dq*q - _c17*_c23 - _c18*_c23
    out[..., 3, 3] = -_c11*_c20 + _c21*q + _c22*q
    return out


def reflection_source_y(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """S (4x4): w_y B_y of minus the free-space part's conditions for a unit force along y at height source is S @ BASIS(source), BASIS = exp(-beta s), exp(-beta (H - s)), exp(-q s), exp(-q (H - s)).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = numpy.cos(beta*position)/viscosity
    _c0 = _k0/((-beta + q)*(beta + q))
    _c1 = (1/2)*_c0
    _c2 = beta**2
    _c3 = _c1*_c2
    _c4 = _c3/q
    _c5 = _c2 + q**2
    _k1 = -beta
    _k2 = -beta**3
    if out is None:
        out = numpy.zeros(shape + (4, 4), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 1] = 0
        out[..., 0, 3] = 0
        out[..., 1, 1] = 0
        out[..., 1, 3] = 0
        out[..., 2, 0] = 0
        out[..., 2, 2] = 0
        out[..., 3, 0] = 0
        out[..., 3, 2] = 0
    out[..., 0, 0] = _c1*_k1
    out[..., 0, 2] = _c4
    out[..., 1, 0] = -_c3
    out[..., 1, 2] = _c3
    out[..., 2, 1] = _c0*_k2
    out[..., 2, 3] = _c4*_c5
    out[..., 3, 1] = -_c3*_c5
    out[..., 3, 3] = _c0*beta**4
    return out


def reflection_source_y_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(reflection_source_y)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = _c0**(-1.0)
    _c2 = -beta + q
    _c3 = _c1/_c2**2
    _c4 = (1/2)*_c3
    _c5 = viscosity**(-1.0)
    _c6 = numpy.cos(beta*position)
    _k0 = _c5*_c6
    _c7 = _k0*dq
    _c8 = _c7*beta
    _c9 = _c2**(-1.0)
    _c10 = _c9/_c0**2
    _c11 = (1/2)*_c10
    _c12 = q**2
    _c13 = beta**2
    _c14 = _c13*_c7
    _c15 = _c1*_c14*_c9
    _c16 = (1/2)*_c15/_c12
    _c17 = q**(-1.0)
    _c18 = _c14*_c4
    _c19 = _c17*_c18
    _c20 = _c11*_c14
    _c21 = _c17*_c20
    _c22 = _c18 + _c20
    _c23 = _c7*beta**3
    _c24 = _c12 + _c13
    _c25 = _c7*beta**4
    _k1 = _c13*_c5*_c6
    if out is None:
        out = numpy.zeros(shape + (4, 4), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 1] = 0
        out[..., 0, 3] = 0
        out[..., 1, 1] = 0
        out[..., 1, 3] = 0
        out[..., 2, 0] = 0
        out[..., 2, 2] = 0
        out[..., 3, 0] = 0
        out[..., 3, 2] = 0
    out[..., 0, 0] = _c11*_c8 + _c4*_c8
    out[..., 0, 2] = -_c16 - _c19 - _c21
    out[..., 1, 0] = _c22
    out[..., 1, 2] = -_c22
    out[..., 2, 1] = _c10*_c23 + _c23*_c3
    out[..., 2, 3] = _c1*_c9*_k1*dq - _c16*_c24 - _c19*_c24 - _c21*_c24
    out[..., 3, 1] = -_c15*q + _c18*_c24 + _c20*_c24
    out[..., 3, 3] = -_c10*_c25 - _c25*_c3
    return out


def reflection_row_x(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """(2/L) w_x A_x of the reflection basis is this times BASIS(y): the x-velocity row.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = 2*numpy.sin(beta*position)/tank_width
    _k0 = _c0/beta
    _c1 = _k0*q
    if out is None:
        out = numpy.zeros(shape + (4,), dtype=numpy.complex128)
    out[..., 0] = _c0
    out[..., 1] = -_c0
    out[..., 2] = _c1
    out[..., 3] = -_c1
    return out


def reflection_row_x_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(reflection_row_x)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = 2*numpy.sin(beta*position)/(beta*tank_width)
    _c0 = _k0*dq
    if out is None:
        out = numpy.zeros(shape + (4,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0] = 0
        out[..., 1] = 0
    out[..., 2] = _c0
    out[..., 3] = -_c0
    return out


def reflection_row_y(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """(2/L) w_y A_y of the reflection basis is this times BASIS(y): the y-velocity row.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = 2*numpy.cos(beta*position)/tank_width
    if out is None:
        out = numpy.zeros(shape + (4,), dtype=numpy.complex128)
    out[..., 0] = _c0
    out[..., 1] = _c0
    out[..., 2] = _c0
    out[..., 3] = _c0
    return out


def reflection_row_y_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(reflection_row_y)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    if out is None:
        out = numpy.zeros(shape + (4,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0] = 0
        out[..., 1] = 0
        out[..., 2] = 0
        out[..., 3] = 0
    return out


def direct_xx_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block xx, y below the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = numpy.sin(beta*position)**2/(tank_width*viscosity)
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _k0*q/((-beta + q)*(beta + q))
    return out


def direct_xx_below_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(direct_xx_below_stokes)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = tank_width**(-1.0)
    _c1 = viscosity**(-1.0)
    _c2 = beta + q
    _c3 = _c2**(-1.0)
    _c4 = numpy.sin(beta*position)**2
    _c5 = -beta + q
    _c6 = _c5**(-1.0)
    _k0 = _c0*_c1*_c4
    _k1 = -_c0*_c1*_c4
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c3*_c6*_k0*dq + _c3*_k1*dq*q/_c5**2 + _c6*_k1*dq*q/_c2**2
    return out


def direct_xx_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block xx, y below the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = (1/2)*numpy.sin(beta*position)**2/(tank_width*viscosity)
    _k0 = -_c0/beta
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    out[..., 0] = _k0*(beta**2 + q**2)/((-beta + q)*(beta + q))
    out[..., 1] = _c0
    return out


def direct_xx_below_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(direct_xx_below_free)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = -beta + q
    _c1 = _c0**(-1.0)
    _c2 = beta**(-1.0)
    _c3 = tank_width**(-1.0)
    _c4 = viscosity**(-1.0)
    _c5 = beta + q
    _c6 = numpy.sin(beta*position)**2
    _k0 = _c2*_c3*_c4*_c6
    _c7 = _k0*dq/_c5
    _c8 = (1/2)*beta**2 + (1/2)*q**2
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 1] = 0
    out[..., 0] = -_c1*_c7*q + _c1*_c8*_k0*dq/_c5**2 + _c7*_c8/_c0**2
    return out


def direct_xx_below_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block xx, y below the source, the steady half-space limit alone: entry m is the coefficient of |y - s|^m exp(-beta |y - s|) (omega unused; its surface image is minus direct_image).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = (1/2)*numpy.sin(beta*position)**2/(tank_width*viscosity)
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    out[..., 0] = _c0/beta
    out[..., 1] = -_c0
    return out


def steady_sum_xx_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block xx, y below the source: the steady half-space limit summed over n >= 1 in closed form (omega and n unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = tank_width**(-1.0)
    _c1 = numpy.pi*_c0
    _c2 = _c1*source
    _k0 = -numpy.pi*_c0
    _c3 = _k0*y
    _c4 = _c2 + _c3
    _c5 = numpy.exp(-_c4)
    _c6 = 1 - _c5
    _c7 = viscosity**(-1.0)
    _c8 = _c7/numpy.pi
    _c9 = (1/4)*_c8
    _c10 = _c1*y
    _c11 = 2*_c1
    _c12 = _c11*tank_depth
    _c13 = _c10 - _c12 + _c2
    _c14 = numpy.exp(_c13)
    _c15 = 1 - _c14
    _c16 = 1j*_c11*position
    _c17 = numpy.exp(-_c16 - _c4)
    _c18 = 1 - _c17
    _c19 = (1/8)*_c8
    _c20 = _c16 - _c2
    _c21 = numpy.exp(_c10 + _c20)
    _c22 = 1 - _c21
    _c23 = numpy.exp(-_c12 - _c20 - _c3)
    _c24 = 1 - _c23
    _c25 = numpy.exp(_c13 + _c16)
    _c26 = 1 - _c25
    _c27 = _c0*_c7
    _c28 = _c27*source
    _c29 = (1/4)*_c28
    _c30 = _c5/_c6
    _c31 = _c27*y
    _c32 = (1/4)*_c31
    _c33 = _c15**(-1.0)
    _c34 = _c14*_c33
    _c35 = _c27*tank_depth
    _c36 = (1/2)*_c14
    _c37 = _c36/_c15**2
    _c38 = numpy.pi*_c7/tank_width**2
    _k1 = _c38*tank_depth
    _c39 = _k1*source
    _c40 = _c38*y
    _c41 = _c37*_c40
    _c42 = _c38*tank_depth**2
    _c43 = _c17/_c18
    _c44 = (1/8)*_c28
    _c45 = _c21/_c22
    _c46 = (1/8)*_c31
    _c47 = _c23/_c24
    _c48 = _c25/_c26
    _c49 = (1/4)*_c35
    _c50 = _c23/_c24**2
    _c51 = (1/4)*_c39
    _c52 = _c25/_c26**2
    _c53 = (1/4)*_c40
    _c54 = _c53*source
    _c55 = _c53*tank_depth
    _c56 = (1/4)*_c42
    _k2 = -tank_depth
    _k3 = -_c56
    _k4 = -_c9
    _k5 = -_c35
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c19*numpy.log(_c18) + _c19*numpy.log(_c22) + _c19*numpy.log(_c24) + _c19*numpy.log(_c26) - _c29*_c30 + _c29*_c34 + _c30*_c32 + _c32*_c34 + _c33*_c36*_k5 - _c37*_c39 + _c37*_c42 + _c41*_k2 + _c41*source + _c43*_c44 - _c43*_c46 + _c44*_c45 - _c44*_c47 - _c44*_c48 - _c45*_c46 - _c46*_c47 - _c46*_c48 + _c47*_c49 + _c48*_c49 + _c50*_c51 - _c50*_c54 + _c50*_c55 + _c50*_k3 + _c51*_c52 - _c52*_c54 + _c52*_c55 + _c52*_k3 + _k4*numpy.log(_c15) + _k4*numpy.log(_c6)
    return out


def direct_xx_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block xx, y above the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = numpy.sin(beta*position)**2/(tank_width*viscosity)
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _k0*q/((-beta + q)*(beta + q))
    return out


def direct_xx_above_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(direct_xx_above_stokes)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = tank_width**(-1.0)
    _c1 = viscosity**(-1.0)
    _c2 = beta + q
    _c3 = _c2**(-1.0)
    _c4 = numpy.sin(beta*position)**2
    _c5 = -beta + q
    _c6 = _c5**(-1.0)
    _k0 = _c0*_c1*_c4
    _k1 = -_c0*_c1*_c4
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c3*_c6*_k0*dq + _c3*_k1*dq*q/_c5**2 + _c6*_k1*dq*q/_c2**2
    return out


def direct_xx_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block xx, y above the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = (1/2)*numpy.sin(beta*position)**2/(tank_width*viscosity)
    _k0 = -_c0/beta
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    out[..., 0] = _k0*(beta**2 + q**2)/((-beta + q)*(beta + q))
    out[..., 1] = _c0
    return out


def direct_xx_above_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(direct_xx_above_free)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = -beta + q
    _c1 = _c0**(-1.0)
    _c2 = beta**(-1.0)
    _c3 = tank_width**(-1.0)
    _c4 = viscosity**(-1.0)
    _c5 = beta + q
    _c6 = numpy.sin(beta*position)**2
    _k0 = _c2*_c3*_c4*_c6
    _c7 = _k0*dq/_c5
    _c8 = (1/2)*beta**2 + (1/2)*q**2
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 1] = 0
    out[..., 0] = -_c1*_c7*q + _c1*_c8*_k0*dq/_c5**2 + _c7*_c8/_c0**2
    return out


def direct_xx_above_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block xx, y above the source, the steady half-space limit alone: entry m is the coefficient of |y - s|^m exp(-beta |y - s|) (omega unused; its surface image is minus direct_image).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = (1/2)*numpy.sin(beta*position)**2/(tank_width*viscosity)
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    out[..., 0] = _c0/beta
    out[..., 1] = -_c0
    return out


def steady_sum_xx_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block xx, y above the source: the steady half-space limit summed over n >= 1 in closed form (omega and n unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = tank_width**(-1.0)
    _c1 = numpy.pi*_c0
    _c2 = _c1*source
    _c3 = _c1*y
    _c4 = -_c3
    _c5 = _c2 + _c4
    _c6 = numpy.exp(_c5)
    _c7 = 1 - _c6
    _c8 = viscosity**(-1.0)
    _c9 = _c8/numpy.pi
    _c10 = (1/4)*_c9
    _c11 = 2*_c1
    _c12 = _c11*tank_depth
    _c13 = -_c12 + _c2 + _c3
    _c14 = numpy.exp(_c13)
    _c15 = 1 - _c14
    _c16 = 1j*_c11*position
    _k0 = -numpy.pi*_c0
    _c17 = _c16 + _k0*source
    _c18 = numpy.exp(-_c17 - _c3)
    _c19 = 1 - _c18
    _c20 = (1/8)*_c9
    _c21 = numpy.exp(_c16 + _c5)
    _c22 = 1 - _c21
    _c23 = numpy.exp(-_c12 - _c17 - _c4)
    _c24 = 1 - _c23
    _c25 = numpy.exp(_c13 + _c16)
    _c26 = 1 - _c25
    _c27 = _c6/_c7
    _c28 = _c0*_c8
    _c29 = _c28*source
    _c30 = (1/4)*_c29
    _c31 = _c28*y
    _c32 = (1/4)*_c31
    _c33 = _c15**(-1.0)
    _c34 = _c14*_c33
    _c35 = _c28*tank_depth
    _c36 = (1/2)*_c14
    _c37 = _c36/_c15**2
    _c38 = numpy.pi*_c8/tank_width**2
    _k1 = _c38*tank_depth
    _c39 = _k1*source
    _c40 = _c38*y
    _c41 = _c37*_c40
    _c42 = _c38*tank_depth**2
    _c43 = _c18/_c19
    _c44 = (1/8)*_c29
    _c45 = _c21/_c22
    _c46 = (1/8)*_c31
    _c47 = _c23/_c24
    _c48 = _c25/_c26
    _c49 = (1/4)*_c35
    _c50 = _c23/_c24**2
    _c51 = (1/4)*_c39
    _c52 = _c25/_c26**2
    _c53 = (1/4)*_c40
    _c54 = _c53*source
    _c55 = _c53*tank_depth
    _c56 = (1/4)*_c42
    _k2 = -_c10
    _k3 = -tank_depth
    _k4 = -_c56
    _k5 = -_c35
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c20*numpy.log(_c19) + _c20*numpy.log(_c22) + _c20*numpy.log(_c24) + _c20*numpy.log(_c26) + _c27*_c30 - _c27*_c32 + _c30*_c34 + _c32*_c34 + _c33*_c36*_k5 - _c37*_c39 + _c37*_c42 + _c41*_k3 + _c41*source - _c43*_c44 + _c43*_c46 - _c44*_c45 - _c44*_c47 - _c44*_c48 + _c45*_c46 - _c46*_c47 - _c46*_c48 + _c47*_c49 + _c48*_c49 + _c50*_c51 - _c50*_c54 + _c50*_c55 + _c50*_k4 + _c51*_c52 - _c52*_c54 + _c52*_c55 + _c52*_k4 + _k2*numpy.log(_c15) + _k2*numpy.log(_c7)
    return out


def direct_xx_image(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block xx, minus the steady limit's surface image, the same on both sides of the source: entry (k, l) is the coefficient of (H - y)^k (H - s)^l exp(-beta (2 H - y - s)) (omega unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = numpy.sin(beta*position)**2/(tank_width*viscosity)
    _c1 = (1/2)*_c0
    if out is None:
        out = numpy.zeros(shape + (2, 2), dtype=numpy.complex128)
    out[..., 0, 0] = -_c1/beta
    out[..., 0, 1] = _c1
    out[..., 1, 0] = _c1
    out[..., 1, 1] = -_c0*beta
    return out


def direct_xy_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block xy, y below the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta*position
    _k0 = beta*numpy.sin(_c0)*numpy.cos(_c0)/(tank_width*viscosity)
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _k0/((-beta + q)*(beta + q))
    return out


def direct_xy_below_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(direct_xy_below_stokes)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = beta*position
    _k0 = beta*numpy.sin(_c2)*numpy.cos(_c2)/(tank_width*viscosity)
    _c3 = _k0*dq
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = -_c3/(_c0*_c1**2) - _c3/(_c0**2*_c1)
    return out


def direct_xy_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block xy, y below the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta*position
    _c1 = numpy.sin(_c0)*numpy.cos(_c0)/(tank_width*viscosity)
    _k0 = -_c1*beta
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    out[..., 0] = _k0/((-beta + q)*(beta + q))
    out[..., 1] = (1/2)*_c1
    return out


def direct_xy_below_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(direct_xy_below_free)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = beta*position
    _k0 = beta*numpy.sin(_c2)*numpy.cos(_c2)/(tank_width*viscosity)
    _c3 = _k0*dq
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 1] = 0
    out[..., 0] = _c3/(_c0*_c1**2) + _c3/(_c0**2*_c1)
    return out


def direct_xy_below_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block xy, y below the source, the steady half-space limit alone: entry m is the coefficient of |y - s|^m exp(-beta |y - s|) (omega unused; its surface image is minus direct_image).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta*position
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0] = 0
    out[..., 1] = -1/2*numpy.sin(_c0)*numpy.cos(_c0)/(tank_width*viscosity)
    return out


def steady_sum_xy_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block xy, y below the source: the steady half-space limit summed over n >= 1 in closed form (omega and n unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = tank_width**(-1.0)
    _c1 = numpy.pi*_c0
    _c2 = _c1*source
    _c3 = 2*_c1
    _c4 = 1j*_c3*position
    _k0 = -numpy.pi*_c0
    _c5 = _c4 + _k0*y
    _c6 = numpy.exp(-_c2 - _c5)
    _c7 = (1 - _c6)**(-1.0)
    _c8 = (1/8)*_c0
    _c9 = viscosity**(-1.0)
    _c10 = 1j*_c9
    _c11 = _c10*source
    _c12 = _c11*_c8
    _c13 = -_c2
    _c14 = _c1*y + _c4
    _c15 = numpy.exp(_c13 + _c14)
    _c16 = (1 - _c15)**(-1.0)
    _c17 = _c10*y
    _c18 = _c17*_c8
    _c19 = _c3*tank_depth
    _c20 = numpy.exp(-_c13 - _c19 - _c5)
    _c21 = 1 - _c20
    _c22 = _c21**(-1.0)
    _c23 = numpy.exp(_c14 - _c19 + _c2)
    _c24 = 1 - _c23
    _c25 = _c24**(-1.0)
    _c26 = tank_width**(-2.0)
    _c27 = _c21**(-2.0)
    _c28 = _c24**(-2.0)
    _c29 = _c23*_c28*tank_depth
    _c30 = (1/4)*numpy.pi*_c26
    _c31 = _c20*_c27
    _c32 = _c17*_c30
    _c33 = tank_depth**2
    _k1 = -_c30
    _k2 = -_c10*_c30*_c33
    _k3 = (1/8)*1j*_c0*_c9
    _k4 = (1/4)*1j*numpy.pi*_c26*_c33*_c9
    _k5 = (1/4)*1j*numpy.pi*_c26*_c9*tank_depth
    _k6 = (1/4)*1j*numpy.pi*_c26*_c9
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c11*_c29*_k1 - _c12*_c20*_c22 - _c12*_c6*_c7 - _c15*_c16*_c18 + _c15*_c16*_k3*source - _c18*_c23*_c25 + _c20*_c22*_k3*y + _c20*_c27*_k5*source + _c20*_c27*_k5*y + _c23*_c25*_k3*source + _c23*_c28*_k4 + _c23*_c28*_k6*source*y - _c29*_c32 - _c31*_c32*source + _c31*_k2 + _c6*_c7*_k3*y
    return out


def direct_xy_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block xy, y above the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta*position
    _k0 = -beta*numpy.sin(_c0)*numpy.cos(_c0)/(tank_width*viscosity)
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _k0/((-beta + q)*(beta + q))
    return out


def direct_xy_above_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(direct_xy_above_stokes)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = beta*position
    _k0 = beta*numpy.sin(_c2)*numpy.cos(_c2)/(tank_width*viscosity)
    _c3 = _k0*dq
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c3/(_c0*_c1**2) + _c3/(_c0**2*_c1)
    return out


def direct_xy_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block xy, y above the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta*position
    _c1 = numpy.sin(_c0)*numpy.cos(_c0)/(tank_width*viscosity)
    _k0 = _c1*beta
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    out[..., 0] = _k0/((-beta + q)*(beta + q))
    out[..., 1] = -1/2*_c1
    return out


def direct_xy_above_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(direct_xy_above_free)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = beta*position
    _k0 = beta*numpy.sin(_c2)*numpy.cos(_c2)/(tank_width*viscosity)
    _c3 = _k0*dq
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 1] = 0
    out[..., 0] = -_c3/(_c0*_c1**2) - _c3/(_c0**2*_c1)
    return out


def direct_xy_above_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block xy, y above the source, the steady half-space limit alone: entry m is the coefficient of |y - s|^m exp(-beta |y - s|) (omega unused; its surface image is minus direct_image).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta*position
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0] = 0
    out[..., 1] = (1/2)*numpy.sin(_c0)*numpy.cos(_c0)/(tank_width*viscosity)
    return out


def steady_sum_xy_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block xy, y above the source: the steady half-space limit summed over n >= 1 in closed form (omega and n unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = tank_width**(-1.0)
    _c1 = numpy.pi*_c0
    _c2 = _c1*y
    _c3 = 2*_c1
    _c4 = 1j*_c3*position
    _k0 = -numpy.pi*_c0
    _c5 = _c4 + _k0*source
    _c6 = numpy.exp(-_c2 - _c5)
    _c7 = (1 - _c6)**(-1.0)
    _c8 = (1/8)*_c0
    _c9 = viscosity**(-1.0)
    _c10 = 1j*_c9
    _c11 = _c10*source
    _c12 = _c11*_c8
    _c13 = -_c2
    _c14 = _c1*source + _c4
    _c15 = numpy.exp(_c13 + _c14)
    _c16 = (1 - _c15)**(-1.0)
    _c17 = _c10*y
    _c18 = _c17*_c8
    _c19 = _c3*tank_depth
    _c20 = numpy.exp(-_c13 - _c19 - _c5)
    _c21 = 1 - _c20
    _c22 = _c21**(-1.0)
    _c23 = numpy.exp(_c14 - _c19 + _c2)
    _c24 = 1 - _c23
    _c25 = _c24**(-1.0)
    _c26 = tank_width**(-2.0)
    _c27 = _c21**(-2.0)
    _c28 = _c24**(-2.0)
    _c29 = _c23*_c28*tank_depth
    _c30 = (1/4)*numpy.pi*_c26
    _c31 = _c20*_c27
    _c32 = _c17*_c30
    _c33 = tank_depth**2
    _k1 = -_c30
    _k2 = -_c10*_c30*_c33
    _k3 = (1/8)*1j*_c0*_c9
    _k4 = (1/4)*1j*numpy.pi*_c26*_c33*_c9
    _k5 = (1/4)*1j*numpy.pi*_c26*_c9*tank_depth
    _k6 = (1/4)*1j*numpy.pi*_c26*_c9
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c11*_c29*_k1 - _c12*_c20*_c22 - _c12*_c6*_c7 - _c15*_c16*_c18 + _c15*_c16*_k3*source - _c18*_c23*_c25 + _c20*_c22*_k3*y + _c20*_c27*_k5*source + _c20*_c27*_k5*y + _c23*_c25*_k3*source + _c23*_c28*_k4 + _c23*_c28*_k6*source*y - _c29*_c32 - _c31*_c32*source + _c31*_k2 + _c6*_c7*_k3*y
    return out


def direct_xy_image(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block xy, minus the steady limit's surface image, the same on both sides of the source: entry (k, l) is the coefficient of (H - y)^k (H - s)^l exp(-beta (2 H - y - s)) (omega unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta*position
    _c1 = numpy.sin(_c0)*numpy.cos(_c0)/(tank_width*viscosity)
    _c2 = (1/2)*_c1
    if out is None:
        out = numpy.zeros(shape + (2, 2), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 0] = 0
    out[..., 0, 1] = -_c2
    out[..., 1, 0] = _c2
    out[..., 1, 1] = _c1*beta
    return out


def direct_yx_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block yx, y below the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta*position
    _k0 = -beta*numpy.sin(_c0)*numpy.cos(_c0)/(tank_width*viscosity)
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _k0/((-beta + q)*(beta + q))
    return out


def direct_yx_below_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(direct_yx_below_stokes)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = beta*position
    _k0 = beta*numpy.sin(_c2)*numpy.cos(_c2)/(tank_width*viscosity)
    _c3 = _k0*dq
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c3/(_c0*_c1**2) + _c3/(_c0**2*_c1)
    return out


def direct_yx_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block yx, y below the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta*position
    _c1 = numpy.sin(_c0)*numpy.cos(_c0)/(tank_width*viscosity)
    _k0 = _c1*beta
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    out[..., 0] = _k0/((-beta + q)*(beta + q))
    out[..., 1] = -1/2*_c1
    return out


def direct_yx_below_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(direct_yx_below_free)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = beta*position
    _k0 = beta*numpy.sin(_c2)*numpy.cos(_c2)/(tank_width*viscosity)
    _c3 = _k0*dq
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 1] = 0
    out[..., 0] = -_c3/(_c0*_c1**2) - _c3/(_c0**2*_c1)
    return out


def direct_yx_below_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block yx, y below the source, the steady half-space limit alone: entry m is the coefficient of |y - s|^m exp(-beta |y - s|) (omega unused; its surface image is minus direct_image).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta*position
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0] = 0
    out[..., 1] = (1/2)*numpy.sin(_c0)*numpy.cos(_c0)/(tank_width*viscosity)
    return out


def steady_sum_yx_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block yx, y below the source: the steady half-space limit summed over n >= 1 in closed form (omega and n unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = tank_width**(-1.0)
    _c1 = viscosity**(-1.0)
    _c2 = numpy.pi*_c0
    _c3 = _c2*source
    _c4 = 2*_c2
    _c5 = 1j*_c4*position
    _k0 = -numpy.pi*_c0
    _c6 = _c5 + _k0*y
    _c7 = numpy.exp(-_c3 - _c6)
    _c8 = (1 - _c7)**(-1.0)
    _c9 = -_c3
    _c10 = _c2*y + _c5
    _c11 = numpy.exp(_c10 + _c9)
    _c12 = (1 - _c11)**(-1.0)
    _c13 = (1/8)*_c0
    _c14 = 1j*_c1
    _c15 = _c14*source
    _c16 = _c13*_c15
    _c17 = _c14*y
    _c18 = _c13*_c17
    _c19 = _c4*tank_depth
    _c20 = numpy.exp(-_c19 - _c6 - _c9)
    _c21 = 1 - _c20
    _c22 = _c21**(-1.0)
    _c23 = numpy.exp(_c10 - _c19 + _c3)
    _c24 = 1 - _c23
    _c25 = _c24**(-1.0)
    _c26 = tank_width**(-2.0)
    _c27 = _c21**(-2.0)
    _c28 = _c24**(-2.0)
    _c29 = _c23*_c28*tank_depth
    _c30 = (1/4)*numpy.pi*_c26
    _c31 = _c20*_c27
    _c32 = _c17*_c30
    _c33 = tank_depth**2
    _k1 = -_c30
    _k2 = -_c14*_c30*_c33
    _k3 = (1/8)*1j*_c0*_c1
    _k4 = (1/4)*1j*numpy.pi*_c1*_c26*_c33
    _k5 = (1/4)*1j*numpy.pi*_c1*_c26*tank_depth
    _k6 = (1/4)*1j*numpy.pi*_c1*_c26
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = -_c11*_c12*_c16 + _c11*_c12*_k3*y + _c15*_c29*_k1 - _c16*_c23*_c25 - _c18*_c20*_c22 - _c18*_c7*_c8 + _c20*_c22*_k3*source + _c20*_c27*_k5*source + _c20*_c27*_k5*y + _c23*_c25*_k3*y + _c23*_c28*_k4 + _c23*_c28*_k6*source*y - _c29*_c32 - _c31*_c32*source + _c31*_k2 + _c7*_c8*_k3*source
    return out


def direct_yx_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block yx, y above the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta*position
    _k0 = beta*numpy.sin(_c0)*numpy.cos(_c0)/(tank_width*viscosity)
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _k0/((-beta + q)*(beta + q))
    return out


def direct_yx_above_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(direct_yx_above_stokes)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = beta*position
    _k0 = beta*numpy.sin(_c2)*numpy.cos(_c2)/(tank_width*viscosity)
    _c3 = _k0*dq
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = -_c3/(_c0*_c1**2) - _c3/(_c0**2*_c1)
    return out


def direct_yx_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block yx, y above the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta*position
    _c1 = numpy.sin(_c0)*numpy.cos(_c0)/(tank_width*viscosity)
    _k0 = -_c1*beta
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    out[..., 0] = _k0/((-beta + q)*(beta + q))
    out[..., 1] = (1/2)*_c1
    return out


def direct_yx_above_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(direct_yx_above_free)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = beta*position
    _k0 = beta*numpy.sin(_c2)*numpy.cos(_c2)/(tank_width*viscosity)
    _c3 = _k0*dq
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 1] = 0
    out[..., 0] = _c3/(_c0*_c1**2) + _c3/(_c0**2*_c1)
    return out


def direct_yx_above_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block yx, y above the source, the steady half-space limit alone: entry m is the coefficient of |y - s|^m exp(-beta |y - s|) (omega unused; its surface image is minus direct_image).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta*position
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0] = 0
    out[..., 1] = -1/2*numpy.sin(_c0)*numpy.cos(_c0)/(tank_width*viscosity)
    return out


def steady_sum_yx_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block yx, y above the source: the steady half-space limit summed over n >= 1 in closed form (omega and n unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = tank_width**(-1.0)
    _c1 = viscosity**(-1.0)
    _c2 = numpy.pi*_c0
    _c3 = _c2*y
    _c4 = 2*_c2
    _c5 = 1j*_c4*position
    _k0 = -numpy.pi*_c0
    _c6 = _c5 + _k0*source
    _c7 = numpy.exp(-_c3 - _c6)
    _c8 = (1 - _c7)**(-1.0)
    _c9 = -_c3
    _c10 = _c2*source + _c5
    _c11 = numpy.exp(_c10 + _c9)
    _c12 = (1 - _c11)**(-1.0)
    _c13 = (1/8)*_c0
    _c14 = 1j*_c1
    _c15 = _c14*source
    _c16 = _c13*_c15
    _c17 = _c14*y
    _c18 = _c13*_c17
    _c19 = _c4*tank_depth
    _c20 = numpy.exp(-_c19 - _c6 - _c9)
    _c21 = 1 - _c20
    _c22 = _c21**(-1.0)
    _c23 = numpy.exp(_c10 - _c19 + _c3)
    _c24 = 1 - _c23
    _c25 = _c24**(-1.0)
    _c26 = tank_width**(-2.0)
    _c27 = _c21**(-2.0)
    _c28 = _c24**(-2.0)
    _c29 = _c23*_c28*tank_depth
    _c30 = (1/4)*numpy.pi*_c26
    _c31 = _c20*_c27
    _c32 = _c17*_c30
    _c33 = tank_depth**2
    _k1 = -_c30
    _k2 = -_c14*_c30*_c33
    _k3 = (1/8)*1j*_c0*_c1
    _k4 = (1/4)*1j*numpy.pi*_c1*_c26*_c33
    _k5 = (1/4)*1j*numpy.pi*_c1*_c26*tank_depth
    _k6 = (1/4)*1j*numpy.pi*_c1*_c26
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = -_c11*_c12*_c16 + _c11*_c12*_k3*y + _c15*_c29*_k1 - _c16*_c23*_c25 - _c18*_c20*_c22 - _c18*_c7*_c8 + _c20*_c22*_k3*source + _c20*_c27*_k5*source + _c20*_c27*_k5*y + _c23*_c25*_k3*y + _c23*_c28*_k4 + _c23*_c28*_k6*source*y - _c29*_c32 - _c31*_c32*source + _c31*_k2 + _c7*_c8*_k3*source
    return out


def direct_yx_image(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block yx, minus the steady limit's surface image, the same on both sides of the source: entry (k, l) is the coefficient of (H - y)^k (H - s)^l exp(-beta (2 H - y - s)) (omega unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta*position
    _c1 = numpy.sin(_c0)*numpy.cos(_c0)/(tank_width*viscosity)
    _c2 = (1/2)*_c1
    if out is None:
        out = numpy.zeros(shape + (2, 2), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 0] = 0
    out[..., 0, 1] = _c2
    out[..., 1, 0] = -_c2
    out[..., 1, 1] = _c1*beta
    return out


def direct_yy_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block yy, y below the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = -beta**2*numpy.cos(beta*position)**2/(tank_width*viscosity)
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _k0/(q*(-beta + q)*(beta + q))
    return out


def direct_yy_below_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(direct_yy_below_stokes)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta**2
    _c1 = tank_width**(-1.0)
    _c2 = viscosity**(-1.0)
    _c3 = beta + q
    _c4 = _c3**(-1.0)
    _c5 = numpy.cos(beta*position)**2
    _c6 = -beta + q
    _c7 = _c6**(-1.0)
    _k0 = _c0*_c1*_c2*_c5
    _c8 = _k0*dq/q
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c4*_c7*_k0*dq/q**2 + _c4*_c8/_c6**2 + _c7*_c8/_c3**2
    return out


def direct_yy_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block yy, y below the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = (1/2)*numpy.cos(beta*position)**2/(tank_width*viscosity)
    _k0 = -_c0/beta
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    out[..., 0] = _k0*(-3*beta**2 + q**2)/((-beta + q)*(beta + q))
    out[..., 1] = -_c0
    return out


def direct_yy_below_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(direct_yy_below_free)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = -beta + q
    _c1 = _c0**(-1.0)
    _c2 = beta**(-1.0)
    _c3 = tank_width**(-1.0)
    _c4 = viscosity**(-1.0)
    _c5 = beta + q
    _c6 = numpy.cos(beta*position)**2
    _k0 = _c2*_c3*_c4*_c6
    _c7 = _k0*dq/_c5
    _c8 = -3/2*beta**2 + (1/2)*q**2
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 1] = 0
    out[..., 0] = -_c1*_c7*q + _c1*_c8*_k0*dq/_c5**2 + _c7*_c8/_c0**2
    return out


def direct_yy_below_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block yy, y below the source, the steady half-space limit alone: entry m is the coefficient of |y - s|^m exp(-beta |y - s|) (omega unused; its surface image is minus direct_image).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = (1/2)*numpy.cos(beta*position)**2/(tank_width*viscosity)
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    out[..., 0] = _c0/beta
    out[..., 1] = _c0
    return out


def steady_sum_yy_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block yy, y below the source: the steady half-space limit summed over n >= 1 in closed form (omega and n unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = tank_width**(-1.0)
    _c1 = numpy.pi*_c0
    _c2 = _c1*source
    _k0 = -numpy.pi*_c0
    _c3 = _k0*y
    _c4 = _c2 + _c3
    _c5 = numpy.exp(-_c4)
    _c6 = 1 - _c5
    _c7 = viscosity**(-1.0)
    _c8 = _c7/numpy.pi
    _c9 = (1/4)*_c8
    _c10 = _c1*y
    _c11 = 2*_c1
    _c12 = _c11*tank_depth
    _c13 = _c10 - _c12 + _c2
    _c14 = numpy.exp(_c13)
    _c15 = 1 - _c14
    _c16 = 1j*_c11*position
    _c17 = numpy.exp(-_c16 - _c4)
    _c18 = 1 - _c17
    _c19 = (1/8)*_c8
    _c20 = _c16 - _c2
    _c21 = numpy.exp(_c10 + _c20)
    _c22 = 1 - _c21
    _c23 = numpy.exp(-_c12 - _c20 - _c3)
    _c24 = 1 - _c23
    _c25 = numpy.exp(_c13 + _c16)
    _c26 = 1 - _c25
    _c27 = _c6**(-1.0)
    _c28 = _c0*_c7
    _c29 = (1/4)*_c28
    _c30 = _c29*y
    _c31 = _c15**(-1.0)
    _c32 = _c14*_c31
    _c33 = _c15**(-2.0)
    _c34 = (1/2)*_c14*_c33
    _c35 = tank_width**(-2.0)
    _c36 = numpy.pi*_c35*_c7
    _k1 = _c36*tank_depth
    _c37 = _k1*source
    _c38 = _c36*y
    _c39 = tank_depth**2
    _c40 = _c18**(-1.0)
    _c41 = _c22**(-1.0)
    _c42 = (1/8)*_c28
    _c43 = _c42*y
    _c44 = _c24**(-1.0)
    _c45 = _c23*_c44
    _c46 = _c42*source
    _c47 = _c26**(-1.0)
    _c48 = _c25*_c47
    _c49 = _c24**(-2.0)
    _c50 = (1/4)*_c23*_c49
    _c51 = _c26**(-2.0)
    _c52 = (1/4)*_c25*_c51
    _c53 = _c38*tank_depth
    _k2 = -_c19
    _k3 = -_c9
    _k4 = -_c29
    _k5 = -tank_depth
    _k6 = (1/2)*_c0*_c7*tank_depth
    _k7 = (1/4)*_c0*_c7*tank_depth
    _k8 = (1/4)*_c0*_c7
    _k9 = (1/8)*_c0*_c7
    _k10 = (1/2)*numpy.pi*_c35*_c39*_c7
    _k11 = (1/4)*numpy.pi*_c35*_c39*_c7
    _k12 = (1/2)*numpy.pi*_c35*_c7
    _k13 = (1/4)*numpy.pi*_c35*_c7
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c14*_c31*_k6 + _c14*_c33*_k10 + _c14*_c33*_k12*source*y - _c17*_c40*_c43 + _c17*_c40*_k9*source - _c21*_c41*_c43 + _c21*_c41*_k9*source + _c23*_c44*_k7 + _c23*_c49*_k11 + _c23*_c49*_k13*source*y + _c25*_c47*_k7 + _c25*_c51*_k11 + _c25*_c51*_k13*source*y - _c27*_c30*_c5 + _c27*_c5*_k8*source - _c30*_c32 + _c32*_k4*source - _c34*_c37 + _c34*_c38*_k5 - _c37*_c50 - _c37*_c52 - _c43*_c45 - _c43*_c48 - _c45*_c46 - _c46*_c48 - _c50*_c53 - _c52*_c53 + _k2*numpy.log(_c18) + _k2*numpy.log(_c22) + _k2*numpy.log(_c24) + _k2*numpy.log(_c26) + _k3*numpy.log(_c15) + _k3*numpy.log(_c6)
    return out


def direct_yy_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block yy, y above the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = -beta**2*numpy.cos(beta*position)**2/(tank_width*viscosity)
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _k0/(q*(-beta + q)*(beta + q))
    return out


def direct_yy_above_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(direct_yy_above_stokes)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta**2
    _c1 = tank_width**(-1.0)
    _c2 = viscosity**(-1.0)
    _c3 = beta + q
    _c4 = _c3**(-1.0)
    _c5 = numpy.cos(beta*position)**2
    _c6 = -beta + q
    _c7 = _c6**(-1.0)
    _k0 = _c0*_c1*_c2*_c5
    _c8 = _k0*dq/q
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c4*_c7*_k0*dq/q**2 + _c4*_c8/_c6**2 + _c7*_c8/_c3**2
    return out


def direct_yy_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block yy, y above the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = (1/2)*numpy.cos(beta*position)**2/(tank_width*viscosity)
    _k0 = -_c0/beta
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    out[..., 0] = _k0*(-3*beta**2 + q**2)/((-beta + q)*(beta + q))
    out[..., 1] = -_c0
    return out


def direct_yy_above_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(direct_yy_above_free)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = -beta + q
    _c1 = _c0**(-1.0)
    _c2 = beta**(-1.0)
    _c3 = tank_width**(-1.0)
    _c4 = viscosity**(-1.0)
    _c5 = beta + q
    _c6 = numpy.cos(beta*position)**2
    _k0 = _c2*_c3*_c4*_c6
    _c7 = _k0*dq/_c5
    _c8 = -3/2*beta**2 + (1/2)*q**2
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 1] = 0
    out[..., 0] = -_c1*_c7*q + _c1*_c8*_k0*dq/_c5**2 + _c7*_c8/_c0**2
    return out


def direct_yy_above_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block yy, y above the source, the steady half-space limit alone: entry m is the coefficient of |y - s|^m exp(-beta |y - s|) (omega unused; its surface image is minus direct_image).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = (1/2)*numpy.cos(beta*position)**2/(tank_width*viscosity)
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    out[..., 0] = _c0/beta
    out[..., 1] = _c0
    return out


def steady_sum_yy_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block yy, y above the source: the steady half-space limit summed over n >= 1 in closed form (omega and n unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = tank_width**(-1.0)
    _c1 = numpy.pi*_c0
    _c2 = _c1*source
    _c3 = _c1*y
    _c4 = -_c3
    _c5 = _c2 + _c4
    _c6 = numpy.exp(_c5)
    _c7 = 1 - _c6
    _c8 = viscosity**(-1.0)
    _c9 = _c8/numpy.pi
    _c10 = (1/4)*_c9
    _c11 = 2*_c1
    _c12 = _c11*tank_depth
    _c13 = -_c12 + _c2 + _c3
    _c14 = numpy.exp(_c13)
    _c15 = 1 - _c14
    _c16 = 1j*_c11*position
    _k0 = -numpy.pi*_c0
    _c17 = _c16 + _k0*source
    _c18 = numpy.exp(-_c17 - _c3)
    _c19 = 1 - _c18
    _c20 = (1/8)*_c9
    _c21 = numpy.exp(_c16 + _c5)
    _c22 = 1 - _c21
    _c23 = numpy.exp(-_c12 - _c17 - _c4)
    _c24 = 1 - _c23
    _c25 = numpy.exp(_c13 + _c16)
    _c26 = 1 - _c25
    _c27 = _c0*_c8
    _c28 = (1/4)*_c27
    _c29 = _c28*source
    _c30 = _c7**(-1.0)
    _c31 = _c15**(-1.0)
    _c32 = _c14*_c31
    _c33 = _c15**(-2.0)
    _c34 = (1/2)*_c14*_c33
    _c35 = tank_width**(-2.0)
    _c36 = numpy.pi*_c35*_c8
    _k1 = _c36*tank_depth
    _c37 = _k1*source
    _c38 = _c36*y
    _c39 = tank_depth**2
    _c40 = (1/8)*_c27
    _c41 = _c40*source
    _c42 = _c19**(-1.0)
    _c43 = _c22**(-1.0)
    _c44 = _c24**(-1.0)
    _c45 = _c23*_c44
    _c46 = _c26**(-1.0)
    _c47 = _c25*_c46
    _c48 = _c40*y
    _c49 = _c24**(-2.0)
    _c50 = (1/4)*_c23*_c49
    _c51 = _c26**(-2.0)
    _c52 = (1/4)*_c25*_c51
    _c53 = _c38*tank_depth
    _k2 = -_c10
    _k3 = -_c20
    _k4 = -_c28
    _k5 = -tank_depth
    _k6 = (1/2)*_c0*_c8*tank_depth
    _k7 = (1/4)*_c0*_c8*tank_depth
    _k8 = (1/4)*_c0*_c8
    _k9 = (1/8)*_c0*_c8
    _k10 = (1/2)*numpy.pi*_c35*_c39*_c8
    _k11 = (1/4)*numpy.pi*_c35*_c39*_c8
    _k12 = (1/2)*numpy.pi*_c35*_c8
    _k13 = (1/4)*numpy.pi*_c35*_c8
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c14*_c31*_k6 + _c14*_c33*_k10 + _c14*_c33*_k12*source*y - _c18*_c41*_c42 + _c18*_c42*_k9*y - _c21*_c41*_c43 + _c21*_c43*_k9*y + _c23*_c44*_k7 + _c23*_c49*_k11 + _c23*_c49*_k13*source*y + _c25*_c46*_k7 + _c25*_c51*_k11 + _c25*_c51*_k13*source*y - _c29*_c30*_c6 - _c29*_c32 + _c30*_c6*_k8*y + _c32*_k4*y - _c34*_c37 + _c34*_c38*_k5 - _c37*_c50 - _c37*_c52 - _c41*_c45 - _c41*_c47 - _c45*_c48 - _c47*_c48 - _c50*_c53 - _c52*_c53 + _k2*numpy.log(_c15) + _k2*numpy.log(_c7) + _k3*numpy.log(_c19) + _k3*numpy.log(_c22) + _k3*numpy.log(_c24) + _k3*numpy.log(_c26)
    return out


def direct_yy_image(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Block yy, minus the steady limit's surface image, the same on both sides of the source: entry (k, l) is the coefficient of (H - y)^k (H - s)^l exp(-beta (2 H - y - s)) (omega unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = numpy.cos(beta*position)**2/(tank_width*viscosity)
    _c1 = (1/2)*_c0
    _c2 = -_c1
    if out is None:
        out = numpy.zeros(shape + (2, 2), dtype=numpy.complex128)
    out[..., 0, 0] = -_c1/beta
    out[..., 0, 1] = _c2
    out[..., 1, 0] = _c2
    out[..., 1, 1] = -_c0*beta
    return out


def field_basis_x(omega, n, y, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """(2/L) A_x of the reflection basis at height y, without the observation point's weight.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, )
    _c0 = 2/tank_width
    _c1 = -tank_depth + y
    _k0 = _c0/beta
    _c2 = _k0*q
    _k1 = -beta
    _k2 = -_c0
    if out is None:
        out = numpy.zeros(shape + (4,), dtype=numpy.complex128)
    out[..., 0] = _c0*numpy.exp(_k1*y)
    out[..., 1] = _k2*numpy.exp(_c1*beta)
    out[..., 2] = _c2*numpy.exp(-q*y)
    out[..., 3] = -_c2*numpy.exp(_c1*q)
    return out


def field_basis_y(omega, n, y, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """(2/L) A_y of the reflection basis at height y, without the observation point's weight.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, )
    _c0 = 2/tank_width
    _c1 = -tank_depth + y
    _k0 = -beta
    if out is None:
        out = numpy.zeros(shape + (4,), dtype=numpy.complex128)
    out[..., 0] = _c0*numpy.exp(_k0*y)
    out[..., 1] = _c0*numpy.exp(_c1*beta)
    out[..., 2] = _c0*numpy.exp(-q*y)
    out[..., 3] = _c0*numpy.exp(_c1*q)
    return out


def field_xx_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The x-velocity amplitude at height y below a unit force along x at height source: the free-space part, without the observation point's weight.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = -source + y
    _c1 = tank_width**(-1.0)
    _c2 = viscosity**(-1.0)
    _c3 = (beta + q)**(-1.0)
    _c4 = (-beta + q)**(-1.0)
    _c5 = numpy.sin(beta*position)
    _k0 = _c1*_c2*_c5
    _k1 = -_c1*_c2*_c5*beta
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c3*_c4*_k0*q*numpy.exp(_c0*q) + _c3*_c4*_k1*numpy.exp(_c0*beta)
    return out


def field_xx_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The x-velocity amplitude at height y above a unit force along x at height source: the free-space part, without the observation point's weight.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = -source + y
    _c1 = tank_width**(-1.0)
    _c2 = viscosity**(-1.0)
    _c3 = (beta + q)**(-1.0)
    _c4 = (-beta + q)**(-1.0)
    _c5 = numpy.sin(beta*position)
    _k0 = _c1*_c2*_c5
    _k1 = -beta
    _k2 = -_c1*_c2*_c5*beta
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c3*_c4*_k0*q*numpy.exp(-_c0*q) + _c3*_c4*_k2*numpy.exp(_c0*_k1)
    return out


def field_xy_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The x-velocity amplitude at height y below a unit force along y at height source: the free-space part, without the observation point's weight.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = -source + y
    _c1 = tank_width**(-1.0)
    _c2 = viscosity**(-1.0)
    _c3 = (beta + q)**(-1.0)
    _c4 = (-beta + q)**(-1.0)
    _c5 = numpy.cos(beta*position)
    _k0 = _c1*_c2*_c5*beta
    _k1 = -_c1*_c2*_c5*beta
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c3*_c4*_k0*numpy.exp(_c0*q) + _c3*_c4*_k1*numpy.exp(_c0*beta)
    return out


def field_xy_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The x-velocity amplitude at height y above a unit force along y at height source: the free-space part, without the observation point's weight.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = -source + y
    _c1 = tank_width**(-1.0)
    _c2 = viscosity**(-1.0)
    _c3 = (beta + q)**(-1.0)
    _c4 = (-beta + q)**(-1.0)
    _c5 = numpy.cos(beta*position)
    _k0 = -beta
    _k1 = _c1*_c2*_c5*beta
    _k2 = -_c1*_c2*_c5*beta
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c3*_c4*_k1*numpy.exp(_c0*_k0) + _c3*_c4*_k2*numpy.exp(-_c0*q)
    return out


def field_yx_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The y-velocity amplitude at height y below a unit force along x at height source: the free-space part, without the observation point's weight.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = -source + y
    _k0 = beta*numpy.sin(beta*position)/(tank_width*viscosity)
    _c1 = _k0/((-beta + q)*(beta + q))
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c1*numpy.exp(_c0*beta) - _c1*numpy.exp(_c0*q)
    return out


def field_yx_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The y-velocity amplitude at height y above a unit force along x at height source: the free-space part, without the observation point's weight.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = -source + y
    _k0 = beta*numpy.sin(beta*position)/(tank_width*viscosity)
    _c1 = _k0/((-beta + q)*(beta + q))
    _k1 = -beta
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = -_c1*numpy.exp(_c0*_k1) + _c1*numpy.exp(-_c0*q)
    return out


def field_yy_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The y-velocity amplitude at height y below a unit force along y at height source: the free-space part, without the observation point's weight.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = tank_width**(-1.0)
    _c1 = viscosity**(-1.0)
    _c2 = numpy.cos(beta*position)
    _c3 = (beta + q)**(-1.0)
    _c4 = (-beta + q)**(-1.0)
    _c5 = -source + y
    _k0 = _c0*_c1*_c2*beta
    _k1 = -_c0*_c1*_c2*beta**2
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c3*_c4*_k0*numpy.exp(_c5*beta) + _c3*_c4*_k1*numpy.exp(_c5*q)/q
    return out


def field_yy_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The y-velocity amplitude at height y above a unit force along y at height source: the free-space part, without the observation point's weight.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = tank_width**(-1.0)
    _c1 = viscosity**(-1.0)
    _c2 = numpy.cos(beta*position)
    _c3 = (beta + q)**(-1.0)
    _c4 = (-beta + q)**(-1.0)
    _c5 = -source + y
    _k0 = -beta
    _k1 = _c0*_c1*_c2*beta
    _k2 = -_c0*_c1*_c2*beta**2
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c3*_c4*_k1*numpy.exp(_c5*_k0) + _c3*_c4*_k2*numpy.exp(-_c5*q)/q
    return out
