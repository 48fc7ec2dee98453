# Generated from templates/numpy_module.py.jinja by `make regenerate`. Do not edit.
"""3-D plate model: the slip-walled tank's Green's function of one horizontal wavevector.

Vectorised NumPy evaluation. Every function takes omega (complex, rad/s), the horizontal
wavenumber k as n (1/m) and the model parameters (SI units), broadcasts them against each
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
    beta = n
    nu = viscosity/rho_fluid
    EI = (1/12)*E*thickness**3*width
    mass = rho_beam*thickness*width
    Omega, q, dOmega, dq = _branches(omega, beta, nu, EI, mass)
    # value[()] makes a 0-d array a NumPy scalar and leaves an array as it is: at a single
    # point the functions' operations then take NumPy's scalar path (0.3 ms, not 0.4, for M9)
    return (shape, *(value[()] for value in (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq)))


def poloidal_matrix(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """M (4x4): tank_green's reflection system at beta = k.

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


def poloidal_matrix_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_matrix)/d(omega).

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


def poloidal_source_x(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """S (4x4): minus the free-space part's conditions for a unit force along the wavevector at height source is S @ BASIS(source); tank_green's reflection system.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = 1/(viscosity*(-beta + q)*(beta + q))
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


def poloidal_source_x_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_source_x)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = viscosity**(-1.0)
    _c1 = _c0*dq
    _c2 = (1/2)*_c1
    _c3 = _c2*beta
    _c4 = beta + q
    _c5 = _c4**(-1.0)
    _c6 = -beta + q
    _c7 = _c6**(-2.0)
    _c8 = _c5*_c7
    _c9 = _c3*_c8
    _c10 = _c6**(-1.0)
    _c11 = _c10/_c4**2
    _c12 = _c11*_c3
    _c13 = _c12 + _c9
    _c14 = beta**2
    _c15 = _c14*_c2
    _c16 = _c15*_c8
    _c17 = _c11*_c15
    _c18 = _c1*beta**3
    _c19 = _c18*_c5
    _c20 = _c19*_c7
    _c21 = _c11*_c18
    _c22 = _c14 + q**2
    _k0 = (1/2)*_c0*beta
    _k1 = -beta
    _k2 = _c0*_c14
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
    out[..., 0, 0] = _c13
    out[..., 0, 2] = -_c13
    out[..., 1, 0] = _c16 + _c17
    out[..., 1, 2] = _c10*_c5*_k0*dq - _c12*q - _c9*q
    out[..., 2, 1] = -_c20 - _c21
    out[..., 2, 3] = _c1*_c10*_c5*_k1*q + _c12*_c22 + _c22*_c9
    out[..., 3, 1] = _c10*_c5*_k2*dq*q - _c16*_c22 - _c17*_c22
    out[..., 3, 3] = -_c10*_c19 + _c20*q + _c21*q
    return out


def poloidal_source_y(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """S (4x4): minus the free-space part's conditions for a unit force along y at height source is S @ BASIS(source); tank_green's reflection system.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = 1/(viscosity*(-beta + q)*(beta + q))
    _c1 = (1/2)*_c0
    _c2 = beta**2
    _c3 = _c1*_c2
    _c4 = _c3/q
    _c5 = _c2 + q**2
    _k0 = -beta
    _k1 = -beta**3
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
    out[..., 0, 0] = _c1*_k0
    out[..., 0, 2] = _c4
    out[..., 1, 0] = -_c3
    out[..., 1, 2] = _c3
    out[..., 2, 1] = _c0*_k1
    out[..., 2, 3] = _c4*_c5
    out[..., 3, 1] = -_c3*_c5
    out[..., 3, 3] = _c0*beta**4
    return out


def poloidal_source_y_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_source_y)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = _c0**(-1.0)
    _c2 = -beta + q
    _c3 = _c1/_c2**2
    _c4 = (1/2)*_c3
    _c5 = viscosity**(-1.0)
    _c6 = _c5*dq
    _c7 = _c6*beta
    _c8 = _c2**(-1.0)
    _c9 = _c8/_c0**2
    _c10 = (1/2)*_c9
    _c11 = q**2
    _c12 = beta**2
    _c13 = _c12*_c6
    _c14 = _c1*_c13*_c8
    _c15 = (1/2)*_c14/_c11
    _c16 = q**(-1.0)
    _c17 = _c13*_c4
    _c18 = _c16*_c17
    _c19 = _c10*_c13
    _c20 = _c16*_c19
    _c21 = _c17 + _c19
    _c22 = _c6*beta**3
    _c23 = _c11 + _c12
    _c24 = _c6*beta**4
    _k0 = _c12*_c5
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
    out[..., 0, 0] = _c10*_c7 + _c4*_c7
    out[..., 0, 2] = -_c15 - _c18 - _c20
    out[..., 1, 0] = _c21
    out[..., 1, 2] = -_c21
    out[..., 2, 1] = _c22*_c3 + _c22*_c9
    out[..., 2, 3] = _c1*_c8*_k0*dq - _c15*_c23 - _c18*_c23 - _c20*_c23
    out[..., 3, 1] = -_c14*q + _c17*_c23 + _c19*_c23
    out[..., 3, 3] = -_c24*_c3 - _c24*_c9
    return out


def poloidal_half_matrix(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """M (4x4): the half-space's (no bottom) at beta = k.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = numpy.exp(-beta*tank_depth)
    _c1 = beta**2
    _c2 = 2*_c1
    _k0 = -tank_depth
    _c3 = numpy.exp(_k0*q)
    _c4 = _c1 + q**2
    _c5 = _c2*q
    _k1 = _c0*beta
    _k2 = -beta
    if out is None:
        out = numpy.zeros(shape + (4, 4), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 1] = 0
        out[..., 0, 2] = 0
        out[..., 0, 3] = 0
        out[..., 1, 0] = 0
        out[..., 1, 1] = 0
        out[..., 1, 3] = 0
    out[..., 0, 0] = 1
    out[..., 1, 2] = 1
    out[..., 2, 0] = _c0*_c2
    out[..., 2, 1] = _c2
    out[..., 2, 2] = _c3*_c4
    out[..., 2, 3] = _c4
    out[..., 3, 0] = _c4*_k1
    out[..., 3, 1] = _c4*_k2
    out[..., 3, 2] = _c3*_c5
    out[..., 3, 3] = -_c5
    return out


def poloidal_half_matrix_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_half_matrix)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = q*tank_depth
    _c1 = numpy.exp(-_c0)
    _c2 = 2*dq
    _c3 = _c2*q
    _c4 = beta**2
    _c5 = _c3*beta
    _c6 = _c2*_c4
    _k0 = -tank_depth
    _k1 = 2*_c4
    if out is None:
        out = numpy.zeros(shape + (4, 4), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 0] = 0
        out[..., 0, 1] = 0
        out[..., 0, 2] = 0
        out[..., 0, 3] = 0
        out[..., 1, 0] = 0
        out[..., 1, 1] = 0
        out[..., 1, 2] = 0
        out[..., 1, 3] = 0
        out[..., 2, 0] = 0
        out[..., 2, 1] = 0
    out[..., 2, 2] = _c1*_c3 + _c1*_k0*dq*(_c4 + q**2)
    out[..., 2, 3] = _c3
    out[..., 3, 0] = _c5*numpy.exp(-beta*tank_depth)
    out[..., 3, 1] = -_c5
    out[..., 3, 2] = -_c0*_c1*_c6 + _c1*_k1*dq
    out[..., 3, 3] = -_c6
    return out


def poloidal_half_source_x(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """S (4x4): minus the free-space part's conditions for a unit force along the wavevector at height source is S @ BASIS(source); the half-space's (no bottom).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = 1/(viscosity*(-beta + q)*(beta + q))
    _c1 = _c0*beta**3
    _c2 = beta**2
    _c3 = (1/2)*_c0*(_c2 + q**2)
    _k0 = -beta
    if out is None:
        out = numpy.zeros(shape + (4, 4), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 0] = 0
        out[..., 0, 1] = 0
        out[..., 0, 2] = 0
        out[..., 0, 3] = 0
        out[..., 1, 0] = 0
        out[..., 1, 1] = 0
        out[..., 1, 2] = 0
        out[..., 1, 3] = 0
        out[..., 2, 0] = 0
        out[..., 2, 2] = 0
        out[..., 3, 0] = 0
        out[..., 3, 2] = 0
    out[..., 2, 1] = _c1
    out[..., 2, 3] = _c3*_k0
    out[..., 3, 1] = _c2*_c3
    out[..., 3, 3] = -_c1*q
    return out


def poloidal_half_source_x_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_half_source_x)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = -beta + q
    _c1 = _c0**(-2.0)
    _c2 = beta + q
    _c3 = _c2**(-1.0)
    _c4 = viscosity**(-1.0)
    _c5 = _c4*dq
    _c6 = _c5*beta**3
    _c7 = _c3*_c6
    _c8 = _c1*_c7
    _c9 = _c0**(-1.0)
    _c10 = _c9/_c2**2
    _c11 = _c10*_c6
    _c12 = _c5*beta
    _c13 = _c12*_c3
    _c14 = beta**2
    _c15 = (1/2)*_c14 + (1/2)*q**2
    _c16 = _c1*_c15
    _c17 = _c10*_c15
    _c18 = _c14*_c5
    _k0 = _c14*_c4
    if out is None:
        out = numpy.zeros(shape + (4, 4), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 0] = 0
        out[..., 0, 1] = 0
        out[..., 0, 2] = 0
        out[..., 0, 3] = 0
        out[..., 1, 0] = 0
        out[..., 1, 1] = 0
        out[..., 1, 2] = 0
        out[..., 1, 3] = 0
        out[..., 2, 0] = 0
        out[..., 2, 2] = 0
        out[..., 3, 0] = 0
        out[..., 3, 2] = 0
    out[..., 2, 1] = -_c11 - _c8
    out[..., 2, 3] = _c12*_c17 + _c13*_c16 - _c13*_c9*q
    out[..., 3, 1] = -_c16*_c18*_c3 - _c17*_c18 + _c3*_c9*_k0*dq*q
    out[..., 3, 3] = _c11*q - _c7*_c9 + _c8*q
    return out


def poloidal_half_source_y(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """S (4x4): minus the free-space part's conditions for a unit force along y at height source is S @ BASIS(source); the half-space's (no bottom).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = 1/(viscosity*(-beta + q)*(beta + q))
    _c1 = beta**2
    _k0 = (1/2)*_c1
    _c2 = _c0*_k0*(_c1 + q**2)
    _k1 = -beta**3
    if out is None:
        out = numpy.zeros(shape + (4, 4), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 0] = 0
        out[..., 0, 1] = 0
        out[..., 0, 2] = 0
        out[..., 0, 3] = 0
        out[..., 1, 0] = 0
        out[..., 1, 1] = 0
        out[..., 1, 2] = 0
        out[..., 1, 3] = 0
        out[..., 2, 0] = 0
        out[..., 2, 2] = 0
        out[..., 3, 0] = 0
        out[..., 3, 2] = 0
    out[..., 2, 1] = _c0*_k1
    out[..., 2, 3] = _c2/q
    out[..., 3, 1] = -_c2
    out[..., 3, 3] = _c0*beta**4
    return out


def poloidal_half_source_y_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_half_source_y)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = viscosity**(-1.0)
    _c1 = _c0*dq
    _c2 = _c1*beta**3
    _c3 = beta + q
    _c4 = _c3**(-1.0)
    _c5 = -beta + q
    _c6 = _c4/_c5**2
    _c7 = _c5**(-1.0)
    _c8 = _c7/_c3**2
    _c9 = beta**2
    _c10 = q**2
    _c11 = _c1*_c9
    _c12 = _c11*_c4*_c7
    _c13 = (1/2)*_c10 + (1/2)*_c9
    _c14 = q**(-1.0)
    _c15 = _c11*_c13
    _c16 = _c15*_c6
    _c17 = _c15*_c8
    _c18 = _c1*beta**4
    _k0 = _c0*_c9
    if out is None:
        out = numpy.zeros(shape + (4, 4), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 0] = 0
        out[..., 0, 1] = 0
        out[..., 0, 2] = 0
        out[..., 0, 3] = 0
        out[..., 1, 0] = 0
        out[..., 1, 1] = 0
        out[..., 1, 2] = 0
        out[..., 1, 3] = 0
        out[..., 2, 0] = 0
        out[..., 2, 2] = 0
        out[..., 3, 0] = 0
        out[..., 3, 2] = 0
    out[..., 2, 1] = _c2*_c6 + _c2*_c8
    out[..., 2, 3] = -_c14*_c16 - _c14*_c17 + _c4*_c7*_k0*dq - _c12*_c13/_c10
    out[..., 3, 1] = -_c12*q + _c16 + _c17
    out[..., 3, 3] = -_c18*_c6 - _c18*_c8
    return out


def poloidal_row_x(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The along-wavevector velocity of the reflection basis is this times BASIS(y).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = q/beta
    if out is None:
        out = numpy.zeros(shape + (4,), dtype=numpy.complex128)
    out[..., 0] = 1
    out[..., 1] = -1
    out[..., 2] = _c0
    out[..., 3] = -_c0
    return out


def poloidal_row_x_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_row_x)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = dq/beta
    if out is None:
        out = numpy.zeros(shape + (4,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0] = 0
        out[..., 1] = 0
    out[..., 2] = _c0
    out[..., 3] = -_c0
    return out


def poloidal_row_y(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The vertical velocity of the reflection basis is this times BASIS(y).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    if out is None:
        out = numpy.zeros(shape + (4,), dtype=numpy.complex128)
    out[..., 0] = 1
    out[..., 1] = 1
    out[..., 2] = 1
    out[..., 3] = 1
    return out


def poloidal_row_y_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_row_y)/d(omega).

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


def poloidal_xx_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block xx, y below the source: the coefficient of exp(-q |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = (1/2)/viscosity
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _k0*q/((-beta + q)*(beta + q))
    return out


def poloidal_xx_below_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_xx_below_stokes)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = viscosity**(-1.0)
    _c1 = beta + q
    _c2 = _c1**(-1.0)
    _c3 = -beta + q
    _c4 = _c3**(-1.0)
    _k0 = (1/2)*_c0
    _k1 = -1/2*_c0
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c2*_c4*_k0*dq + _c2*_k1*dq*q/_c3**2 + _c4*_k1*dq*q/_c1**2
    return out


def poloidal_xx_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block xx, y below the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = -1/2*beta/viscosity
    if out is None:
        out = numpy.zeros(shape + (1,), dtype=numpy.complex128)
    out[..., 0] = _k0/((-beta + q)*(beta + q))
    return out


def poloidal_xx_below_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_xx_below_free)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = -beta + q
    _k0 = (1/2)*beta/viscosity
    _c2 = _k0*dq
    if out is None:
        out = numpy.zeros(shape + (1,), dtype=numpy.complex128)
    out[..., 0] = _c2/(_c0*_c1**2) + _c2/(_c0**2*_c1)
    return out


def poloidal_xx_below_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block xx, y below the source, the steady half-space limit: entry m is the coefficient of |y - s|^m exp(-k |y - s|) (omega unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = (1/4)/viscosity
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    out[..., 0] = _c0/beta
    out[..., 1] = -_c0
    return out


def poloidal_xx_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block xx, y above the source: the coefficient of exp(-q |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = (1/2)/viscosity
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _k0*q/((-beta + q)*(beta + q))
    return out


def poloidal_xx_above_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_xx_above_stokes)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = viscosity**(-1.0)
    _c1 = beta + q
    _c2 = _c1**(-1.0)
    _c3 = -beta + q
    _c4 = _c3**(-1.0)
    _k0 = (1/2)*_c0
    _k1 = -1/2*_c0
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c2*_c4*_k0*dq + _c2*_k1*dq*q/_c3**2 + _c4*_k1*dq*q/_c1**2
    return out


def poloidal_xx_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block xx, y above the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = -1/2*beta/viscosity
    if out is None:
        out = numpy.zeros(shape + (1,), dtype=numpy.complex128)
    out[..., 0] = _k0/((-beta + q)*(beta + q))
    return out


def poloidal_xx_above_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_xx_above_free)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = -beta + q
    _k0 = (1/2)*beta/viscosity
    _c2 = _k0*dq
    if out is None:
        out = numpy.zeros(shape + (1,), dtype=numpy.complex128)
    out[..., 0] = _c2/(_c0*_c1**2) + _c2/(_c0**2*_c1)
    return out


def poloidal_xx_above_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block xx, y above the source, the steady half-space limit: entry m is the coefficient of |y - s|^m exp(-k |y - s|) (omega unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = (1/4)/viscosity
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    out[..., 0] = _c0/beta
    out[..., 1] = -_c0
    return out


def poloidal_xx_image(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block xx's steady limit's surface image: entry (i, j) is the coefficient of (H - y)^i (H - s)^j exp(-k (2 H - y - s)) (omega unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = viscosity**(-1.0)
    _c1 = (1/4)*_c0
    _c2 = -_c1
    if out is None:
        out = numpy.zeros(shape + (2, 2), dtype=numpy.complex128)
    out[..., 0, 0] = _c1/beta
    out[..., 0, 1] = _c2
    out[..., 1, 0] = _c2
    out[..., 1, 1] = (1/2)*_c0*beta
    return out


def poloidal_xy_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block xy, y below the source: the coefficient of exp(-q |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = (1/2)*beta/viscosity
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _k0/((-beta + q)*(beta + q))
    return out


def poloidal_xy_below_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_xy_below_stokes)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = -beta + q
    _k0 = (1/2)*beta/viscosity
    _c2 = _k0*dq
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = -_c2/(_c0*_c1**2) - _c2/(_c0**2*_c1)
    return out


def poloidal_xy_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block xy, y below the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = -1/2*beta/viscosity
    if out is None:
        out = numpy.zeros(shape + (1,), dtype=numpy.complex128)
    out[..., 0] = _k0/((-beta + q)*(beta + q))
    return out


def poloidal_xy_below_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_xy_below_free)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = -beta + q
    _k0 = (1/2)*beta/viscosity
    _c2 = _k0*dq
    if out is None:
        out = numpy.zeros(shape + (1,), dtype=numpy.complex128)
    out[..., 0] = _c2/(_c0*_c1**2) + _c2/(_c0**2*_c1)
    return out


def poloidal_xy_below_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block xy, y below the source, the steady half-space limit: entry m is the coefficient of |y - s|^m exp(-k |y - s|) (omega unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0] = 0
    out[..., 1] = -(1/4)/viscosity
    return out


def poloidal_xy_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block xy, y above the source: the coefficient of exp(-q |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = -1/2*beta/viscosity
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _k0/((-beta + q)*(beta + q))
    return out


def poloidal_xy_above_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_xy_above_stokes)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = -beta + q
    _k0 = (1/2)*beta/viscosity
    _c2 = _k0*dq
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c2/(_c0*_c1**2) + _c2/(_c0**2*_c1)
    return out


def poloidal_xy_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block xy, y above the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = (1/2)*beta/viscosity
    if out is None:
        out = numpy.zeros(shape + (1,), dtype=numpy.complex128)
    out[..., 0] = _k0/((-beta + q)*(beta + q))
    return out


def poloidal_xy_above_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_xy_above_free)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = -beta + q
    _k0 = (1/2)*beta/viscosity
    _c2 = _k0*dq
    if out is None:
        out = numpy.zeros(shape + (1,), dtype=numpy.complex128)
    out[..., 0] = -_c2/(_c0*_c1**2) - _c2/(_c0**2*_c1)
    return out


def poloidal_xy_above_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block xy, y above the source, the steady half-space limit: entry m is the coefficient of |y - s|^m exp(-k |y - s|) (omega unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0] = 0
    out[..., 1] = (1/4)/viscosity
    return out


def poloidal_xy_image(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block xy's steady limit's surface image: entry (i, j) is the coefficient of (H - y)^i (H - s)^j exp(-k (2 H - y - s)) (omega unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = viscosity**(-1.0)
    _c1 = (1/4)*_c0
    if out is None:
        out = numpy.zeros(shape + (2, 2), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 0] = 0
    out[..., 0, 1] = _c1
    out[..., 1, 0] = -_c1
    out[..., 1, 1] = -1/2*_c0*beta
    return out


def poloidal_yx_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block yx, y below the source: the coefficient of exp(-q |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = -1/2*beta/viscosity
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _k0/((-beta + q)*(beta + q))
    return out


def poloidal_yx_below_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_yx_below_stokes)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = -beta + q
    _k0 = (1/2)*beta/viscosity
    _c2 = _k0*dq
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c2/(_c0*_c1**2) + _c2/(_c0**2*_c1)
    return out


def poloidal_yx_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block yx, y below the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = (1/2)*beta/viscosity
    if out is None:
        out = numpy.zeros(shape + (1,), dtype=numpy.complex128)
    out[..., 0] = _k0/((-beta + q)*(beta + q))
    return out


def poloidal_yx_below_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_yx_below_free)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = -beta + q
    _k0 = (1/2)*beta/viscosity
    _c2 = _k0*dq
    if out is None:
        out = numpy.zeros(shape + (1,), dtype=numpy.complex128)
    out[..., 0] = -_c2/(_c0*_c1**2) - _c2/(_c0**2*_c1)
    return out


def poloidal_yx_below_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block yx, y below the source, the steady half-space limit: entry m is the coefficient of |y - s|^m exp(-k |y - s|) (omega unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0] = 0
    out[..., 1] = (1/4)/viscosity
    return out


def poloidal_yx_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block yx, y above the source: the coefficient of exp(-q |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = (1/2)*beta/viscosity
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _k0/((-beta + q)*(beta + q))
    return out


def poloidal_yx_above_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_yx_above_stokes)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = -beta + q
    _k0 = (1/2)*beta/viscosity
    _c2 = _k0*dq
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = -_c2/(_c0*_c1**2) - _c2/(_c0**2*_c1)
    return out


def poloidal_yx_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block yx, y above the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = -1/2*beta/viscosity
    if out is None:
        out = numpy.zeros(shape + (1,), dtype=numpy.complex128)
    out[..., 0] = _k0/((-beta + q)*(beta + q))
    return out


def poloidal_yx_above_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_yx_above_free)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = -beta + q
    _k0 = (1/2)*beta/viscosity
    _c2 = _k0*dq
    if out is None:
        out = numpy.zeros(shape + (1,), dtype=numpy.complex128)
    out[..., 0] = _c2/(_c0*_c1**2) + _c2/(_c0**2*_c1)
    return out


def poloidal_yx_above_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block yx, y above the source, the steady half-space limit: entry m is the coefficient of |y - s|^m exp(-k |y - s|) (omega unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0] = 0
    out[..., 1] = -(1/4)/viscosity
    return out


def poloidal_yx_image(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block yx's steady limit's surface image: entry (i, j) is the coefficient of (H - y)^i (H - s)^j exp(-k (2 H - y - s)) (omega unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = viscosity**(-1.0)
    _c1 = (1/4)*_c0
    if out is None:
        out = numpy.zeros(shape + (2, 2), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 0] = 0
    out[..., 0, 1] = -_c1
    out[..., 1, 0] = _c1
    out[..., 1, 1] = -1/2*_c0*beta
    return out


def poloidal_yy_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block yy, y below the source: the coefficient of exp(-q |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = -1/2*beta**2/viscosity
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _k0/(q*(-beta + q)*(beta + q))
    return out


def poloidal_yy_below_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_yy_below_stokes)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta**2
    _c1 = viscosity**(-1.0)
    _c2 = beta + q
    _c3 = _c2**(-1.0)
    _c4 = -beta + q
    _c5 = _c4**(-1.0)
    _k0 = (1/2)*_c0*_c1
    _c6 = _k0*dq/q
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c3*_c5*_k0*dq/q**2 + _c3*_c6/_c4**2 + _c5*_c6/_c2**2
    return out


def poloidal_yy_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block yy, y below the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = (1/2)*beta/viscosity
    if out is None:
        out = numpy.zeros(shape + (1,), dtype=numpy.complex128)
    out[..., 0] = _k0/((-beta + q)*(beta + q))
    return out


def poloidal_yy_below_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_yy_below_free)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = -beta + q
    _k0 = (1/2)*beta/viscosity
    _c2 = _k0*dq
    if out is None:
        out = numpy.zeros(shape + (1,), dtype=numpy.complex128)
    out[..., 0] = -_c2/(_c0*_c1**2) - _c2/(_c0**2*_c1)
    return out


def poloidal_yy_below_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block yy, y below the source, the steady half-space limit: entry m is the coefficient of |y - s|^m exp(-k |y - s|) (omega unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = (1/4)/viscosity
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    out[..., 0] = _c0/beta
    out[..., 1] = _c0
    return out


def poloidal_yy_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block yy, y above the source: the coefficient of exp(-q |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = -1/2*beta**2/viscosity
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _k0/(q*(-beta + q)*(beta + q))
    return out


def poloidal_yy_above_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_yy_above_stokes)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta**2
    _c1 = viscosity**(-1.0)
    _c2 = beta + q
    _c3 = _c2**(-1.0)
    _c4 = -beta + q
    _c5 = _c4**(-1.0)
    _k0 = (1/2)*_c0*_c1
    _c6 = _k0*dq/q
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c3*_c5*_k0*dq/q**2 + _c3*_c6/_c4**2 + _c5*_c6/_c2**2
    return out


def poloidal_yy_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block yy, y above the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = (1/2)*beta/viscosity
    if out is None:
        out = numpy.zeros(shape + (1,), dtype=numpy.complex128)
    out[..., 0] = _k0/((-beta + q)*(beta + q))
    return out


def poloidal_yy_above_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(poloidal_yy_above_free)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = beta + q
    _c1 = -beta + q
    _k0 = (1/2)*beta/viscosity
    _c2 = _k0*dq
    if out is None:
        out = numpy.zeros(shape + (1,), dtype=numpy.complex128)
    out[..., 0] = -_c2/(_c0*_c1**2) - _c2/(_c0**2*_c1)
    return out


def poloidal_yy_above_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block yy, y above the source, the steady half-space limit: entry m is the coefficient of |y - s|^m exp(-k |y - s|) (omega unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = (1/4)/viscosity
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    out[..., 0] = _c0/beta
    out[..., 1] = _c0
    return out


def poloidal_yy_image(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """Poloidal block yy's steady limit's surface image: entry (i, j) is the coefficient of (H - y)^i (H - s)^j exp(-k (2 H - y - s)) (omega unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = viscosity**(-1.0)
    _c1 = (1/4)*_c0
    if out is None:
        out = numpy.zeros(shape + (2, 2), dtype=numpy.complex128)
    out[..., 0, 0] = _c1/beta
    out[..., 0, 1] = _c1
    out[..., 1, 0] = _c1
    out[..., 1, 1] = (1/2)*_c0*beta
    return out


def toroidal_matrix(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """M (2x2): the toroidal conditions on exp(-q y), exp(-q (H - y)); singular at the tank's toroidal modes.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = -tank_depth
    _c0 = numpy.exp(_k0*q)
    if out is None:
        out = numpy.zeros(shape + (2, 2), dtype=numpy.complex128)
    out[..., 0, 0] = 1
    out[..., 0, 1] = _c0
    out[..., 1, 0] = -_c0*q
    out[..., 1, 1] = q
    return out


def toroidal_matrix_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(toroidal_matrix)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = q*tank_depth
    _c1 = dq*numpy.exp(-_c0)
    _k0 = -tank_depth
    if out is None:
        out = numpy.zeros(shape + (2, 2), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 0] = 0
    out[..., 0, 1] = _c1*_k0
    out[..., 1, 0] = _c0*_c1 - _c1
    out[..., 1, 1] = dq
    return out


def toroidal_source(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """S (2x4): minus the free-space part's conditions for a unit force at height source is S @ BASIS(source) (only the q-exponentials enter); singular at the tank's toroidal modes.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = (1/2)/viscosity
    _k0 = -_c0
    if out is None:
        out = numpy.zeros(shape + (2, 4), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 0] = 0
        out[..., 0, 1] = 0
        out[..., 0, 3] = 0
        out[..., 1, 0] = 0
        out[..., 1, 1] = 0
        out[..., 1, 2] = 0
    out[..., 0, 2] = _k0/q
    out[..., 1, 3] = _c0
    return out


def toroidal_source_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(toroidal_source)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = (1/2)/viscosity
    if out is None:
        out = numpy.zeros(shape + (2, 4), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 0] = 0
        out[..., 0, 1] = 0
        out[..., 0, 3] = 0
        out[..., 1, 0] = 0
        out[..., 1, 1] = 0
        out[..., 1, 2] = 0
        out[..., 1, 3] = 0
    out[..., 0, 2] = _k0*dq/q**2
    return out


def toroidal_half_matrix(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """M (2x2): the toroidal conditions on exp(-q y), exp(-q (H - y)); the half-space's (no bottom).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = -tank_depth
    if out is None:
        out = numpy.zeros(shape + (2, 2), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 1] = 0
    out[..., 0, 0] = 1
    out[..., 1, 0] = -q*numpy.exp(_k0*q)
    out[..., 1, 1] = q
    return out


def toroidal_half_matrix_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(toroidal_half_matrix)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _c0 = q*tank_depth
    _c1 = dq*numpy.exp(-_c0)
    if out is None:
        out = numpy.zeros(shape + (2, 2), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 0] = 0
        out[..., 0, 1] = 0
    out[..., 1, 0] = _c0*_c1 - _c1
    out[..., 1, 1] = dq
    return out


def toroidal_half_source(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """S (2x4): minus the free-space part's conditions for a unit force at height source is S @ BASIS(source) (only the q-exponentials enter); the half-space's (no bottom).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    if out is None:
        out = numpy.zeros(shape + (2, 4), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 0] = 0
        out[..., 0, 1] = 0
        out[..., 0, 2] = 0
        out[..., 0, 3] = 0
        out[..., 1, 0] = 0
        out[..., 1, 1] = 0
        out[..., 1, 2] = 0
    out[..., 1, 3] = (1/2)/viscosity
    return out


def toroidal_half_source_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(toroidal_half_source)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    if out is None:
        out = numpy.zeros(shape + (2, 4), dtype=numpy.complex128)
    else:  # the structural zeros, which the entries below leave alone
        out[..., 0, 0] = 0
        out[..., 0, 1] = 0
        out[..., 0, 2] = 0
        out[..., 0, 3] = 0
        out[..., 1, 0] = 0
        out[..., 1, 1] = 0
        out[..., 1, 2] = 0
        out[..., 1, 3] = 0
    return out


def toroidal_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The toroidal free-space part: the coefficient of exp(-q |y - s|).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = (1/2)/viscosity
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _k0/q
    return out


def toroidal_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """d(toroidal_stokes)/d(omega).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    _k0 = -(1/2)/viscosity
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _k0*dq/q**2
    return out


def toroidal_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The toroidal steady limit: entry m is the coefficient of |y - s|^m exp(-k |y - s|) (omega unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    if out is None:
        out = numpy.zeros(shape + (1,), dtype=numpy.complex128)
    out[..., 0] = (1/2)/(beta*viscosity)
    return out


def toroidal_image(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The toroidal steady limit's surface image: entry (i, j) is the coefficient of (H - y)^i (H - s)^j exp(-k (2 H - y - s)) (omega unused).

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    if out is None:
        out = numpy.zeros(shape + (1,), dtype=numpy.complex128)
    out[..., 0] = (1/2)/(beta*viscosity)
    return out


def poloidal_field_basis_x(omega, n, y, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The poloidal U of the reflection basis at height y.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, )
    _c0 = -tank_depth + y
    _c1 = q/beta
    _k0 = -beta
    if out is None:
        out = numpy.zeros(shape + (4,), dtype=numpy.complex128)
    out[..., 0] = numpy.exp(_k0*y)
    out[..., 1] = -numpy.exp(_c0*beta)
    out[..., 2] = _c1*numpy.exp(-q*y)
    out[..., 3] = -_c1*numpy.exp(_c0*q)
    return out


def poloidal_field_basis_y(omega, n, y, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The poloidal C of the reflection basis at height y.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, )
    _c0 = -tank_depth + y
    _k0 = -beta
    if out is None:
        out = numpy.zeros(shape + (4,), dtype=numpy.complex128)
    out[..., 0] = numpy.exp(_k0*y)
    out[..., 1] = numpy.exp(_c0*beta)
    out[..., 2] = numpy.exp(-q*y)
    out[..., 3] = numpy.exp(_c0*q)
    return out


def toroidal_field_basis(omega, n, y, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The toroidal V of its reflection basis at height y.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, )
    if out is None:
        out = numpy.zeros(shape + (2,), dtype=numpy.complex128)
    out[..., 0] = numpy.exp(-q*y)
    out[..., 1] = numpy.exp(-q*(tank_depth - y))
    return out


def poloidal_field_xx_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The poloidal U at height y below a unit force along the wavevector at height source: the free-space part.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = -source + y
    _c1 = viscosity**(-1.0)
    _c2 = (beta + q)**(-1.0)
    _c3 = (-beta + q)**(-1.0)
    _k0 = (1/2)*_c1
    _k1 = -1/2*_c1*beta
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c2*_c3*_k0*q*numpy.exp(_c0*q) + _c2*_c3*_k1*numpy.exp(_c0*beta)
    return out


def poloidal_field_xy_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The poloidal U at height y below a unit force along y at height source: the free-space part.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = -source + y
    _c1 = viscosity**(-1.0)
    _c2 = (beta + q)**(-1.0)
    _c3 = (-beta + q)**(-1.0)
    _k0 = (1/2)*_c1*beta
    _k1 = -1/2*_c1*beta
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c2*_c3*_k0*numpy.exp(_c0*q) + _c2*_c3*_k1*numpy.exp(_c0*beta)
    return out


def poloidal_field_yx_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The poloidal C at height y below a unit force along the wavevector at height source: the free-space part.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = -source + y
    _k0 = (1/2)*beta/viscosity
    _c1 = _k0/((-beta + q)*(beta + q))
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c1*numpy.exp(_c0*beta) - _c1*numpy.exp(_c0*q)
    return out


def poloidal_field_yy_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The poloidal C at height y below a unit force along y at height source: the free-space part.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = viscosity**(-1.0)
    _c1 = (beta + q)**(-1.0)
    _c2 = (-beta + q)**(-1.0)
    _c3 = -source + y
    _k0 = (1/2)*_c0*beta
    _k1 = -1/2*_c0*beta**2
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c1*_c2*_k0*numpy.exp(_c3*beta) + _c1*_c2*_k1*numpy.exp(_c3*q)/q
    return out


def toroidal_field_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The toroidal V at height y below a unit force across the wavevector at height source: the free-space part.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _k0 = (1/2)/viscosity
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _k0*numpy.exp(q*(-source + y))/q
    return out


def poloidal_field_xx_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The poloidal U at height y above a unit force along the wavevector at height source: the free-space part.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = -source + y
    _c1 = viscosity**(-1.0)
    _c2 = (beta + q)**(-1.0)
    _c3 = (-beta + q)**(-1.0)
    _k0 = (1/2)*_c1
    _k1 = -beta
    _k2 = -1/2*_c1*beta
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c2*_c3*_k0*q*numpy.exp(-_c0*q) + _c2*_c3*_k2*numpy.exp(_c0*_k1)
    return out


def poloidal_field_xy_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The poloidal U at height y above a unit force along y at height source: the free-space part.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = viscosity**(-1.0)
    _c1 = (beta + q)**(-1.0)
    _c2 = (-beta + q)**(-1.0)
    _c3 = -source + y
    _k0 = -beta
    _k1 = (1/2)*_c0*beta
    _k2 = -1/2*_c0*beta
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c1*_c2*_k1*numpy.exp(_c3*_k0) + _c1*_c2*_k2*numpy.exp(-_c3*q)
    return out


def poloidal_field_yx_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The poloidal C at height y above a unit force along the wavevector at height source: the free-space part.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = -source + y
    _k0 = (1/2)*beta/viscosity
    _c1 = _k0/((-beta + q)*(beta + q))
    _k1 = -beta
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = -_c1*numpy.exp(_c0*_k1) + _c1*numpy.exp(-_c0*q)
    return out


def poloidal_field_yy_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The poloidal C at height y above a unit force along y at height source: the free-space part.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _c0 = viscosity**(-1.0)
    _c1 = (beta + q)**(-1.0)
    _c2 = (-beta + q)**(-1.0)
    _c3 = -source + y
    _k0 = -beta
    _k1 = (1/2)*_c0*beta
    _k2 = -1/2*_c0*beta**2
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _c1*_c2*_k1*numpy.exp(_c3*_k0) + _c1*_c2*_k2*numpy.exp(-_c3*q)/q
    return out


def toroidal_field_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, out=None, prepared=None):
    """The toroidal V at height y above a unit force across the wavevector at height source: the free-space part.

    ``out``: an array of the result's shape to write into (it is overwritten in full).
    ``prepared``: prepare() of the same omega, n and parameters, to skip forming it again."""
    (shape, omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared if prepared is not None else prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    y = numpy.asarray(y, dtype=numpy.float64)
    source = numpy.asarray(source, dtype=numpy.float64)
    shape = numpy.broadcast_shapes(shape, y.shape, source.shape, )
    _k0 = (1/2)/viscosity
    if out is None:
        out = numpy.zeros(shape, dtype=numpy.complex128)
    out[...] = _k0*numpy.exp(-q*(-source + y))/q
    return out
