# Generated from templates/mpmath_module.py.jinja by `make regenerate`. Do not edit.
"""3-D plate model: the slip-walled tank's Green's function of one horizontal wavevector.

High-precision twin of the NumPy module: scalar arguments, mpmath arithmetic at the
working precision the caller sets (``mpmath.mp.dps``). Matrix-valued functions return
``mpmath.matrix``, vector-valued ones a list. ``prepare`` forms the inputs every function
forms first; passed as ``prepared`` to several functions of the same arguments, at the same
precision, they are not formed again.
"""

import mpmath

ARGUMENTS = ("omega", "n", "E", "rho_beam", "width", "thickness", "length", "rho_fluid", "viscosity", "immersion", "tank_width", "tank_depth", "position", "load_width", )


def _branches(omega, beta, nu, EI, mass):
    """The same branches as the NumPy module's ``_branches``."""
    root = mpmath.root(mass / EI, 4) * mpmath.sqrt(omega)
    Omega = 1j * root if mpmath.im(root) < 0 else root
    q = mpmath.sqrt(beta**2 + 1j * omega / nu)
    return Omega, q, Omega / (2 * omega), 1j / (2 * nu * q)


def prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width):
    """The arguments as mpmath numbers and the quantities derived from them."""
    omega = mpmath.mpc(omega)
    n = mpmath.mpf(n)
    E = mpmath.mpf(E)
    rho_beam = mpmath.mpf(rho_beam)
    width = mpmath.mpf(width)
    thickness = mpmath.mpf(thickness)
    length = mpmath.mpf(length)
    rho_fluid = mpmath.mpf(rho_fluid)
    viscosity = mpmath.mpf(viscosity)
    immersion = mpmath.mpf(immersion)
    tank_width = mpmath.mpf(tank_width)
    tank_depth = mpmath.mpf(tank_depth)
    position = mpmath.mpf(position)
    load_width = mpmath.mpf(load_width)
    beta = n
    nu = viscosity/rho_fluid
    EI = (mpmath.mpf(1)/mpmath.mpf(12))*E*thickness**3*width
    mass = rho_beam*thickness*width
    Omega, q, dOmega, dq = _branches(omega, beta, nu, EI, mass)
    return (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq)


def poloidal_matrix(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """M (4x4): tank_green's reflection system at beta = k."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = mpmath.exp(-beta*tank_depth)
    _c1 = mpmath.exp(-q*tank_depth)
    _c2 = _c0*beta
    _c3 = _c1*q
    _c4 = beta**2
    _c5 = 2*_c4
    _c6 = _c4 + q**2
    out = mpmath.matrix(4, 4)
    out[0, 0] = 1
    out[0, 1] = _c0
    out[0, 2] = 1
    out[0, 3] = _c1
    out[1, 0] = -beta
    out[1, 1] = _c2
    out[1, 2] = -q
    out[1, 3] = _c3
    out[2, 0] = _c0*_c5
    out[2, 1] = _c5
    out[2, 2] = _c1*_c6
    out[2, 3] = _c6
    out[3, 0] = _c2*_c6
    out[3, 1] = -_c6*beta
    out[3, 2] = _c3*_c5
    out[3, 3] = -_c5*q
    return out


def poloidal_matrix_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_matrix)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = q*tank_depth
    _c1 = mpmath.exp(-_c0)
    _c2 = _c1*dq
    _c3 = _c2*tank_depth
    _c4 = _c0*_c2
    _c5 = beta**2
    _c6 = 2*dq
    _c7 = _c6*q
    _c8 = _c7*beta
    out = mpmath.matrix(4, 4)
    out[0, 3] = -_c3
    out[1, 2] = -dq
    out[1, 3] = _c1*dq - _c4
    out[2, 2] = 2*_c2*q - _c3*(_c5 + q**2)
    out[2, 3] = _c7
    out[3, 0] = _c8*mpmath.exp(-beta*tank_depth)
    out[3, 1] = -_c8
    out[3, 2] = 2*_c1*_c5*dq - 2*_c4*_c5
    out[3, 3] = -_c5*_c6
    return out


def poloidal_source_x(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """S (4x4): minus the free-space part's conditions for a unit force along the wavevector at height source is S @ BASIS(source); tank_green's reflection system."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 1/(viscosity*(-beta + q)*(beta + q))
    _c1 = (mpmath.mpf(1)/mpmath.mpf(2))*_c0
    _c2 = _c1*beta
    _c3 = beta**2
    _c4 = _c1*_c3
    _c5 = _c0*beta**3
    _c6 = _c3 + q**2
    out = mpmath.matrix(4, 4)
    out[0, 0] = -_c2
    out[0, 2] = _c2
    out[1, 0] = -_c4
    out[1, 2] = _c2*q
    out[2, 1] = _c5
    out[2, 3] = -_c2*_c6
    out[3, 1] = _c4*_c6
    out[3, 3] = -_c5*q
    return out


def poloidal_source_x_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_source_x)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 1/viscosity
    _c1 = _c0*dq
    _c2 = (mpmath.mpf(1)/mpmath.mpf(2))*_c1
    _c3 = _c2*beta
    _c4 = beta + q
    _c5 = 1/_c4
    _c6 = -beta + q
    _c7 = _c6**(-2)
    _c8 = _c5*_c7
    _c9 = _c3*_c8
    _c10 = 1/_c6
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
    out = mpmath.matrix(4, 4)
    out[0, 0] = _c13
    out[0, 2] = -_c13
    out[1, 0] = _c16 + _c17
    out[1, 2] = (mpmath.mpf(1)/mpmath.mpf(2))*_c0*_c10*_c5*beta*dq - _c12*q - _c9*q
    out[2, 1] = -_c20 - _c21
    out[2, 3] = -_c1*_c10*_c5*beta*q + _c12*_c22 + _c22*_c9
    out[3, 1] = _c0*_c10*_c14*_c5*dq*q - _c16*_c22 - _c17*_c22
    out[3, 3] = -_c10*_c19 + _c20*q + _c21*q
    return out


def poloidal_source_y(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """S (4x4): minus the free-space part's conditions for a unit force along y at height source is S @ BASIS(source); tank_green's reflection system."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 1/(viscosity*(-beta + q)*(beta + q))
    _c1 = (mpmath.mpf(1)/mpmath.mpf(2))*_c0
    _c2 = beta**2
    _c3 = _c1*_c2
    _c4 = _c3/q
    _c5 = _c2 + q**2
    out = mpmath.matrix(4, 4)
    out[0, 0] = -_c1*beta
    out[0, 2] = _c4
    out[1, 0] = -_c3
    out[1, 2] = _c3
    out[2, 1] = -_c0*beta**3
    out[2, 3] = _c4*_c5
    out[3, 1] = -_c3*_c5
    out[3, 3] = _c0*beta**4
    return out


def poloidal_source_y_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_source_y)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = 1/_c0
    _c2 = -beta + q
    _c3 = _c1/_c2**2
    _c4 = (mpmath.mpf(1)/mpmath.mpf(2))*_c3
    _c5 = 1/viscosity
    _c6 = _c5*dq
    _c7 = _c6*beta
    _c8 = 1/_c2
    _c9 = _c8/_c0**2
    _c10 = (mpmath.mpf(1)/mpmath.mpf(2))*_c9
    _c11 = q**2
    _c12 = beta**2
    _c13 = _c12*_c6
    _c14 = _c1*_c13*_c8
    _c15 = (mpmath.mpf(1)/mpmath.mpf(2))*_c14/_c11
    _c16 = 1/q
    _c17 = _c13*_c4
    _c18 = _c16*_c17
    _c19 = _c10*_c13
    _c20 = _c16*_c19
    _c21 = _c17 + _c19
    _c22 = _c6*beta**3
    _c23 = _c11 + _c12
    _c24 = _c6*beta**4
    out = mpmath.matrix(4, 4)
    out[0, 0] = _c10*_c7 + _c4*_c7
    out[0, 2] = -_c15 - _c18 - _c20
    out[1, 0] = _c21
    out[1, 2] = -_c21
    out[2, 1] = _c22*_c3 + _c22*_c9
    out[2, 3] = _c1*_c12*_c5*_c8*dq - _c15*_c23 - _c18*_c23 - _c20*_c23
    out[3, 1] = -_c14*q + _c17*_c23 + _c19*_c23
    out[3, 3] = -_c24*_c3 - _c24*_c9
    return out


def poloidal_half_matrix(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """M (4x4): the half-space's (no bottom) at beta = k."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = mpmath.exp(-beta*tank_depth)
    _c1 = beta**2
    _c2 = 2*_c1
    _c3 = mpmath.exp(-q*tank_depth)
    _c4 = _c1 + q**2
    _c5 = _c2*q
    out = mpmath.matrix(4, 4)
    out[0, 0] = 1
    out[1, 2] = 1
    out[2, 0] = _c0*_c2
    out[2, 1] = _c2
    out[2, 2] = _c3*_c4
    out[2, 3] = _c4
    out[3, 0] = _c0*_c4*beta
    out[3, 1] = -_c4*beta
    out[3, 2] = _c3*_c5
    out[3, 3] = -_c5
    return out


def poloidal_half_matrix_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_half_matrix)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = q*tank_depth
    _c1 = mpmath.exp(-_c0)
    _c2 = 2*dq
    _c3 = _c2*q
    _c4 = beta**2
    _c5 = _c3*beta
    _c6 = _c2*_c4
    out = mpmath.matrix(4, 4)
    out[2, 2] = _c1*_c3 - _c1*dq*tank_depth*(_c4 + q**2)
    out[2, 3] = _c3
    out[3, 0] = _c5*mpmath.exp(-beta*tank_depth)
    out[3, 1] = -_c5
    out[3, 2] = -_c0*_c1*_c6 + 2*_c1*_c4*dq
    out[3, 3] = -_c6
    return out


def poloidal_half_source_x(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """S (4x4): minus the free-space part's conditions for a unit force along the wavevector at height source is S @ BASIS(source); the half-space's (no bottom)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 1/(viscosity*(-beta + q)*(beta + q))
    _c1 = _c0*beta**3
    _c2 = beta**2
    _c3 = (mpmath.mpf(1)/mpmath.mpf(2))*_c0*(_c2 + q**2)
    out = mpmath.matrix(4, 4)
    out[2, 1] = _c1
    out[2, 3] = -_c3*beta
    out[3, 1] = _c2*_c3
    out[3, 3] = -_c1*q
    return out


def poloidal_half_source_x_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_half_source_x)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = -beta + q
    _c1 = _c0**(-2)
    _c2 = beta + q
    _c3 = 1/_c2
    _c4 = 1/viscosity
    _c5 = _c4*dq
    _c6 = _c5*beta**3
    _c7 = _c3*_c6
    _c8 = _c1*_c7
    _c9 = 1/_c0
    _c10 = _c9/_c2**2
    _c11 = _c10*_c6
    _c12 = _c5*beta
    _c13 = _c12*_c3
    _c14 = beta**2
    _c15 = (mpmath.mpf(1)/mpmath.mpf(2))*_c14 + (mpmath.mpf(1)/mpmath.mpf(2))*q**2
    _c16 = _c1*_c15
    _c17 = _c10*_c15
    _c18 = _c14*_c5
    out = mpmath.matrix(4, 4)
    out[2, 1] = -_c11 - _c8
    out[2, 3] = _c12*_c17 + _c13*_c16 - _c13*_c9*q
    out[3, 1] = _c14*_c3*_c4*_c9*dq*q - _c16*_c18*_c3 - _c17*_c18
    out[3, 3] = _c11*q - _c7*_c9 + _c8*q
    return out


def poloidal_half_source_y(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """S (4x4): minus the free-space part's conditions for a unit force along y at height source is S @ BASIS(source); the half-space's (no bottom)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 1/(viscosity*(-beta + q)*(beta + q))
    _c1 = beta**2
    _c2 = (mpmath.mpf(1)/mpmath.mpf(2))*_c0*_c1*(_c1 + q**2)
    out = mpmath.matrix(4, 4)
    out[2, 1] = -_c0*beta**3
    out[2, 3] = _c2/q
    out[3, 1] = -_c2
    out[3, 3] = _c0*beta**4
    return out


def poloidal_half_source_y_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_half_source_y)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 1/viscosity
    _c1 = _c0*dq
    _c2 = _c1*beta**3
    _c3 = beta + q
    _c4 = 1/_c3
    _c5 = -beta + q
    _c6 = _c4/_c5**2
    _c7 = 1/_c5
    _c8 = _c7/_c3**2
    _c9 = beta**2
    _c10 = q**2
    _c11 = _c1*_c9
    _c12 = _c11*_c4*_c7
    _c13 = (mpmath.mpf(1)/mpmath.mpf(2))*_c10 + (mpmath.mpf(1)/mpmath.mpf(2))*_c9
    _c14 = 1/q
    _c15 = _c11*_c13
    _c16 = _c15*_c6
    _c17 = _c15*_c8
    _c18 = _c1*beta**4
    out = mpmath.matrix(4, 4)
    out[2, 1] = _c2*_c6 + _c2*_c8
    out[2, 3] = _c0*_c4*_c7*_c9*dq - _c14*_c16 - _c14*_c17 - _c12*_c13/_c10
    out[3, 1] = -_c12*q + _c16 + _c17
    out[3, 3] = -_c18*_c6 - _c18*_c8
    return out


def poloidal_row_x(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The along-wavevector velocity of the reflection basis is this times BASIS(y)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = q/beta
    out = [mpmath.mpc(0)] * 4
    out[0] = 1
    out[1] = -1
    out[2] = _c0
    out[3] = -_c0
    return out


def poloidal_row_x_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_row_x)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = dq/beta
    out = [mpmath.mpc(0)] * 4
    out[2] = _c0
    out[3] = -_c0
    return out


def poloidal_row_y(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The vertical velocity of the reflection basis is this times BASIS(y)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [mpmath.mpc(0)] * 4
    out[0] = 1
    out[1] = 1
    out[2] = 1
    out[3] = 1
    return out


def poloidal_row_y_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_row_y)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [mpmath.mpc(0)] * 4
    return out


def poloidal_xx_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xx, y below the source: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return (mpmath.mpf(1)/mpmath.mpf(2))*q/(viscosity*(-beta + q)*(beta + q))


def poloidal_xx_below_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_xx_below_stokes)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 1/viscosity
    _c1 = beta + q
    _c2 = 1/_c1
    _c3 = -beta + q
    _c4 = 1/_c3
    return (mpmath.mpf(1)/mpmath.mpf(2))*_c0*_c2*_c4*dq - mpmath.mpf(1)/mpmath.mpf(2)*_c0*_c2*dq*q/_c3**2 - mpmath.mpf(1)/mpmath.mpf(2)*_c0*_c4*dq*q/_c1**2


def poloidal_xx_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xx, y below the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [mpmath.mpc(0)] * 1
    out[0] = -mpmath.mpf(1)/mpmath.mpf(2)*beta/(viscosity*(-beta + q)*(beta + q))
    return out


def poloidal_xx_below_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_xx_below_free)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = (mpmath.mpf(1)/mpmath.mpf(2))*beta*dq/viscosity
    out = [mpmath.mpc(0)] * 1
    out[0] = _c2/(_c0*_c1**2) + _c2/(_c0**2*_c1)
    return out


def poloidal_xx_below_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xx, y below the source, the steady half-space limit: entry m is the coefficient of |y - s|^m exp(-k |y - s|) (omega unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = (mpmath.mpf(1)/mpmath.mpf(4))/viscosity
    out = [mpmath.mpc(0)] * 2
    out[0] = _c0/beta
    out[1] = -_c0
    return out


def poloidal_xx_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xx, y above the source: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return (mpmath.mpf(1)/mpmath.mpf(2))*q/(viscosity*(-beta + q)*(beta + q))


def poloidal_xx_above_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_xx_above_stokes)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 1/viscosity
    _c1 = beta + q
    _c2 = 1/_c1
    _c3 = -beta + q
    _c4 = 1/_c3
    return (mpmath.mpf(1)/mpmath.mpf(2))*_c0*_c2*_c4*dq - mpmath.mpf(1)/mpmath.mpf(2)*_c0*_c2*dq*q/_c3**2 - mpmath.mpf(1)/mpmath.mpf(2)*_c0*_c4*dq*q/_c1**2


def poloidal_xx_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xx, y above the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [mpmath.mpc(0)] * 1
    out[0] = -mpmath.mpf(1)/mpmath.mpf(2)*beta/(viscosity*(-beta + q)*(beta + q))
    return out


def poloidal_xx_above_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_xx_above_free)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = (mpmath.mpf(1)/mpmath.mpf(2))*beta*dq/viscosity
    out = [mpmath.mpc(0)] * 1
    out[0] = _c2/(_c0*_c1**2) + _c2/(_c0**2*_c1)
    return out


def poloidal_xx_above_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xx, y above the source, the steady half-space limit: entry m is the coefficient of |y - s|^m exp(-k |y - s|) (omega unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = (mpmath.mpf(1)/mpmath.mpf(4))/viscosity
    out = [mpmath.mpc(0)] * 2
    out[0] = _c0/beta
    out[1] = -_c0
    return out


def poloidal_xx_image(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xx's steady limit's surface image: entry (i, j) is the coefficient of (H - y)^i (H - s)^j exp(-k (2 H - y - s)) (omega unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 1/viscosity
    _c1 = (mpmath.mpf(1)/mpmath.mpf(4))*_c0
    _c2 = -_c1
    out = mpmath.matrix(2, 2)
    out[0, 0] = _c1/beta
    out[0, 1] = _c2
    out[1, 0] = _c2
    out[1, 1] = (mpmath.mpf(1)/mpmath.mpf(2))*_c0*beta
    return out


def poloidal_xy_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xy, y below the source: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return (mpmath.mpf(1)/mpmath.mpf(2))*beta/(viscosity*(-beta + q)*(beta + q))


def poloidal_xy_below_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_xy_below_stokes)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = (mpmath.mpf(1)/mpmath.mpf(2))*beta*dq/viscosity
    return -_c2/(_c0*_c1**2) - _c2/(_c0**2*_c1)


def poloidal_xy_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xy, y below the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [mpmath.mpc(0)] * 1
    out[0] = -mpmath.mpf(1)/mpmath.mpf(2)*beta/(viscosity*(-beta + q)*(beta + q))
    return out


def poloidal_xy_below_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_xy_below_free)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = (mpmath.mpf(1)/mpmath.mpf(2))*beta*dq/viscosity
    out = [mpmath.mpc(0)] * 1
    out[0] = _c2/(_c0*_c1**2) + _c2/(_c0**2*_c1)
    return out


def poloidal_xy_below_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xy, y below the source, the steady half-space limit: entry m is the coefficient of |y - s|^m exp(-k |y - s|) (omega unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [mpmath.mpc(0)] * 2
    out[1] = -(mpmath.mpf(1)/mpmath.mpf(4))/viscosity
    return out


def poloidal_xy_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xy, y above the source: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return -mpmath.mpf(1)/mpmath.mpf(2)*beta/(viscosity*(-beta + q)*(beta + q))


def poloidal_xy_above_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_xy_above_stokes)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = (mpmath.mpf(1)/mpmath.mpf(2))*beta*dq/viscosity
    return _c2/(_c0*_c1**2) + _c2/(_c0**2*_c1)


def poloidal_xy_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xy, y above the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [mpmath.mpc(0)] * 1
    out[0] = (mpmath.mpf(1)/mpmath.mpf(2))*beta/(viscosity*(-beta + q)*(beta + q))
    return out


def poloidal_xy_above_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_xy_above_free)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = (mpmath.mpf(1)/mpmath.mpf(2))*beta*dq/viscosity
    out = [mpmath.mpc(0)] * 1
    out[0] = -_c2/(_c0*_c1**2) - _c2/(_c0**2*_c1)
    return out


def poloidal_xy_above_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xy, y above the source, the steady half-space limit: entry m is the coefficient of |y - s|^m exp(-k |y - s|) (omega unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [mpmath.mpc(0)] * 2
    out[1] = (mpmath.mpf(1)/mpmath.mpf(4))/viscosity
    return out


def poloidal_xy_image(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xy's steady limit's surface image: entry (i, j) is the coefficient of (H - y)^i (H - s)^j exp(-k (2 H - y - s)) (omega unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 1/viscosity
    _c1 = (mpmath.mpf(1)/mpmath.mpf(4))*_c0
    out = mpmath.matrix(2, 2)
    out[0, 1] = _c1
    out[1, 0] = -_c1
    out[1, 1] = -mpmath.mpf(1)/mpmath.mpf(2)*_c0*beta
    return out


def poloidal_yx_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yx, y below the source: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return -mpmath.mpf(1)/mpmath.mpf(2)*beta/(viscosity*(-beta + q)*(beta + q))


def poloidal_yx_below_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_yx_below_stokes)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = (mpmath.mpf(1)/mpmath.mpf(2))*beta*dq/viscosity
    return _c2/(_c0*_c1**2) + _c2/(_c0**2*_c1)


def poloidal_yx_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yx, y below the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [mpmath.mpc(0)] * 1
    out[0] = (mpmath.mpf(1)/mpmath.mpf(2))*beta/(viscosity*(-beta + q)*(beta + q))
    return out


def poloidal_yx_below_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_yx_below_free)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = (mpmath.mpf(1)/mpmath.mpf(2))*beta*dq/viscosity
    out = [mpmath.mpc(0)] * 1
    out[0] = -_c2/(_c0*_c1**2) - _c2/(_c0**2*_c1)
    return out


def poloidal_yx_below_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yx, y below the source, the steady half-space limit: entry m is the coefficient of |y - s|^m exp(-k |y - s|) (omega unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [mpmath.mpc(0)] * 2
    out[1] = (mpmath.mpf(1)/mpmath.mpf(4))/viscosity
    return out


def poloidal_yx_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yx, y above the source: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return (mpmath.mpf(1)/mpmath.mpf(2))*beta/(viscosity*(-beta + q)*(beta + q))


def poloidal_yx_above_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_yx_above_stokes)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = (mpmath.mpf(1)/mpmath.mpf(2))*beta*dq/viscosity
    return -_c2/(_c0*_c1**2) - _c2/(_c0**2*_c1)


def poloidal_yx_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yx, y above the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [mpmath.mpc(0)] * 1
    out[0] = -mpmath.mpf(1)/mpmath.mpf(2)*beta/(viscosity*(-beta + q)*(beta + q))
    return out


def poloidal_yx_above_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_yx_above_free)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = (mpmath.mpf(1)/mpmath.mpf(2))*beta*dq/viscosity
    out = [mpmath.mpc(0)] * 1
    out[0] = _c2/(_c0*_c1**2) + _c2/(_c0**2*_c1)
    return out


def poloidal_yx_above_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yx, y above the source, the steady half-space limit: entry m is the coefficient of |y - s|^m exp(-k |y - s|) (omega unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [mpmath.mpc(0)] * 2
    out[1] = -(mpmath.mpf(1)/mpmath.mpf(4))/viscosity
    return out


def poloidal_yx_image(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yx's steady limit's surface image: entry (i, j) is the coefficient of (H - y)^i (H - s)^j exp(-k (2 H - y - s)) (omega unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 1/viscosity
    _c1 = (mpmath.mpf(1)/mpmath.mpf(4))*_c0
    out = mpmath.matrix(2, 2)
    out[0, 1] = -_c1
    out[1, 0] = _c1
    out[1, 1] = -mpmath.mpf(1)/mpmath.mpf(2)*_c0*beta
    return out


def poloidal_yy_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yy, y below the source: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return -mpmath.mpf(1)/mpmath.mpf(2)*beta**2/(q*viscosity*(-beta + q)*(beta + q))


def poloidal_yy_below_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_yy_below_stokes)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta**2
    _c1 = 1/viscosity
    _c2 = beta + q
    _c3 = 1/_c2
    _c4 = -beta + q
    _c5 = 1/_c4
    _c6 = (mpmath.mpf(1)/mpmath.mpf(2))*_c0*_c1*dq/q
    return (mpmath.mpf(1)/mpmath.mpf(2))*_c0*_c1*_c3*_c5*dq/q**2 + _c3*_c6/_c4**2 + _c5*_c6/_c2**2


def poloidal_yy_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yy, y below the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [mpmath.mpc(0)] * 1
    out[0] = (mpmath.mpf(1)/mpmath.mpf(2))*beta/(viscosity*(-beta + q)*(beta + q))
    return out


def poloidal_yy_below_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_yy_below_free)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = (mpmath.mpf(1)/mpmath.mpf(2))*beta*dq/viscosity
    out = [mpmath.mpc(0)] * 1
    out[0] = -_c2/(_c0*_c1**2) - _c2/(_c0**2*_c1)
    return out


def poloidal_yy_below_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yy, y below the source, the steady half-space limit: entry m is the coefficient of |y - s|^m exp(-k |y - s|) (omega unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = (mpmath.mpf(1)/mpmath.mpf(4))/viscosity
    out = [mpmath.mpc(0)] * 2
    out[0] = _c0/beta
    out[1] = _c0
    return out


def poloidal_yy_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yy, y above the source: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return -mpmath.mpf(1)/mpmath.mpf(2)*beta**2/(q*viscosity*(-beta + q)*(beta + q))


def poloidal_yy_above_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_yy_above_stokes)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta**2
    _c1 = 1/viscosity
    _c2 = beta + q
    _c3 = 1/_c2
    _c4 = -beta + q
    _c5 = 1/_c4
    _c6 = (mpmath.mpf(1)/mpmath.mpf(2))*_c0*_c1*dq/q
    return (mpmath.mpf(1)/mpmath.mpf(2))*_c0*_c1*_c3*_c5*dq/q**2 + _c3*_c6/_c4**2 + _c5*_c6/_c2**2


def poloidal_yy_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yy, y above the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [mpmath.mpc(0)] * 1
    out[0] = (mpmath.mpf(1)/mpmath.mpf(2))*beta/(viscosity*(-beta + q)*(beta + q))
    return out


def poloidal_yy_above_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(poloidal_yy_above_free)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = (mpmath.mpf(1)/mpmath.mpf(2))*beta*dq/viscosity
    out = [mpmath.mpc(0)] * 1
    out[0] = -_c2/(_c0*_c1**2) - _c2/(_c0**2*_c1)
    return out


def poloidal_yy_above_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yy, y above the source, the steady half-space limit: entry m is the coefficient of |y - s|^m exp(-k |y - s|) (omega unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = (mpmath.mpf(1)/mpmath.mpf(4))/viscosity
    out = [mpmath.mpc(0)] * 2
    out[0] = _c0/beta
    out[1] = _c0
    return out


def poloidal_yy_image(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yy's steady limit's surface image: entry (i, j) is the coefficient of (H - y)^i (H - s)^j exp(-k (2 H - y - s)) (omega unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 1/viscosity
    _c1 = (mpmath.mpf(1)/mpmath.mpf(4))*_c0
    out = mpmath.matrix(2, 2)
    out[0, 0] = _c1/beta
    out[0, 1] = _c1
    out[1, 0] = _c1
    out[1, 1] = (mpmath.mpf(1)/mpmath.mpf(2))*_c0*beta
    return out


def toroidal_matrix(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """M (2x2): the toroidal conditions on exp(-q y), exp(-q (H - y)); singular at the tank's toroidal modes."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = mpmath.exp(-q*tank_depth)
    out = mpmath.matrix(2, 2)
    out[0, 0] = 1
    out[0, 1] = _c0
    out[1, 0] = -_c0*q
    out[1, 1] = q
    return out


def toroidal_matrix_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(toroidal_matrix)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = q*tank_depth
    _c1 = dq*mpmath.exp(-_c0)
    out = mpmath.matrix(2, 2)
    out[0, 1] = -_c1*tank_depth
    out[1, 0] = _c0*_c1 - _c1
    out[1, 1] = dq
    return out


def toroidal_source(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """S (2x4): minus the free-space part's conditions for a unit force at height source is S @ BASIS(source) (only the q-exponentials enter); singular at the tank's toroidal modes."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = (mpmath.mpf(1)/mpmath.mpf(2))/viscosity
    out = mpmath.matrix(2, 4)
    out[0, 2] = -_c0/q
    out[1, 3] = _c0
    return out


def toroidal_source_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(toroidal_source)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = mpmath.matrix(2, 4)
    out[0, 2] = (mpmath.mpf(1)/mpmath.mpf(2))*dq/(q**2*viscosity)
    return out


def toroidal_half_matrix(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """M (2x2): the toroidal conditions on exp(-q y), exp(-q (H - y)); the half-space's (no bottom)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = mpmath.matrix(2, 2)
    out[0, 0] = 1
    out[1, 0] = -q*mpmath.exp(-q*tank_depth)
    out[1, 1] = q
    return out


def toroidal_half_matrix_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(toroidal_half_matrix)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = q*tank_depth
    _c1 = dq*mpmath.exp(-_c0)
    out = mpmath.matrix(2, 2)
    out[1, 0] = _c0*_c1 - _c1
    out[1, 1] = dq
    return out


def toroidal_half_source(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """S (2x4): minus the free-space part's conditions for a unit force at height source is S @ BASIS(source) (only the q-exponentials enter); the half-space's (no bottom)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = mpmath.matrix(2, 4)
    out[1, 3] = (mpmath.mpf(1)/mpmath.mpf(2))/viscosity
    return out


def toroidal_half_source_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(toroidal_half_source)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = mpmath.matrix(2, 4)
    return out


def toroidal_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The toroidal free-space part: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return (mpmath.mpf(1)/mpmath.mpf(2))/(q*viscosity)


def toroidal_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(toroidal_stokes)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return -mpmath.mpf(1)/mpmath.mpf(2)*dq/(q**2*viscosity)


def toroidal_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The toroidal steady limit: entry m is the coefficient of |y - s|^m exp(-k |y - s|) (omega unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [mpmath.mpc(0)] * 1
    out[0] = (mpmath.mpf(1)/mpmath.mpf(2))/(beta*viscosity)
    return out


def toroidal_image(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The toroidal steady limit's surface image: entry (i, j) is the coefficient of (H - y)^i (H - s)^j exp(-k (2 H - y - s)) (omega unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [mpmath.mpc(0)] * 1
    out[0] = (mpmath.mpf(1)/mpmath.mpf(2))/(beta*viscosity)
    return out


def poloidal_field_basis_x(omega, n, y, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The poloidal U of the reflection basis at height y."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    _c0 = -tank_depth + y
    _c1 = q/beta
    out = [mpmath.mpc(0)] * 4
    out[0] = mpmath.exp(-beta*y)
    out[1] = -mpmath.exp(_c0*beta)
    out[2] = _c1*mpmath.exp(-q*y)
    out[3] = -_c1*mpmath.exp(_c0*q)
    return out


def poloidal_field_basis_y(omega, n, y, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The poloidal C of the reflection basis at height y."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    _c0 = -tank_depth + y
    out = [mpmath.mpc(0)] * 4
    out[0] = mpmath.exp(-beta*y)
    out[1] = mpmath.exp(_c0*beta)
    out[2] = mpmath.exp(-q*y)
    out[3] = mpmath.exp(_c0*q)
    return out


def toroidal_field_basis(omega, n, y, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The toroidal V of its reflection basis at height y."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    out = [mpmath.mpc(0)] * 2
    out[0] = mpmath.exp(-q*y)
    out[1] = mpmath.exp(-q*(tank_depth - y))
    return out


def poloidal_field_xx_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The poloidal U at height y below a unit force along the wavevector at height source: the free-space part."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = -source + y
    _c1 = 1/viscosity
    _c2 = 1/(beta + q)
    _c3 = 1/(-beta + q)
    return -mpmath.mpf(1)/mpmath.mpf(2)*_c1*_c2*_c3*beta*mpmath.exp(_c0*beta) + (mpmath.mpf(1)/mpmath.mpf(2))*_c1*_c2*_c3*q*mpmath.exp(_c0*q)


def poloidal_field_xy_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The poloidal U at height y below a unit force along y at height source: the free-space part."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = -source + y
    _c1 = 1/viscosity
    _c2 = 1/(beta + q)
    _c3 = 1/(-beta + q)
    return -mpmath.mpf(1)/mpmath.mpf(2)*_c1*_c2*_c3*beta*mpmath.exp(_c0*beta) + (mpmath.mpf(1)/mpmath.mpf(2))*_c1*_c2*_c3*beta*mpmath.exp(_c0*q)


def poloidal_field_yx_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The poloidal C at height y below a unit force along the wavevector at height source: the free-space part."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = -source + y
    _c1 = (mpmath.mpf(1)/mpmath.mpf(2))*beta/(viscosity*(-beta + q)*(beta + q))
    return _c1*mpmath.exp(_c0*beta) - _c1*mpmath.exp(_c0*q)


def poloidal_field_yy_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The poloidal C at height y below a unit force along y at height source: the free-space part."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = 1/viscosity
    _c1 = 1/(beta + q)
    _c2 = 1/(-beta + q)
    _c3 = -source + y
    return -mpmath.mpf(1)/mpmath.mpf(2)*_c0*_c1*_c2*beta**2*mpmath.exp(_c3*q)/q + (mpmath.mpf(1)/mpmath.mpf(2))*_c0*_c1*_c2*beta*mpmath.exp(_c3*beta)


def toroidal_field_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The toroidal V at height y below a unit force across the wavevector at height source: the free-space part."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    return (mpmath.mpf(1)/mpmath.mpf(2))*mpmath.exp(q*(-source + y))/(q*viscosity)


def poloidal_field_xx_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The poloidal U at height y above a unit force along the wavevector at height source: the free-space part."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = -source + y
    _c1 = 1/viscosity
    _c2 = 1/(beta + q)
    _c3 = 1/(-beta + q)
    return -mpmath.mpf(1)/mpmath.mpf(2)*_c1*_c2*_c3*beta*mpmath.exp(-_c0*beta) + (mpmath.mpf(1)/mpmath.mpf(2))*_c1*_c2*_c3*q*mpmath.exp(-_c0*q)


def poloidal_field_xy_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The poloidal U at height y above a unit force along y at height source: the free-space part."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = 1/viscosity
    _c1 = 1/(beta + q)
    _c2 = 1/(-beta + q)
    _c3 = -source + y
    return -mpmath.mpf(1)/mpmath.mpf(2)*_c0*_c1*_c2*beta*mpmath.exp(-_c3*q) + (mpmath.mpf(1)/mpmath.mpf(2))*_c0*_c1*_c2*beta*mpmath.exp(-_c3*beta)


def poloidal_field_yx_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The poloidal C at height y above a unit force along the wavevector at height source: the free-space part."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = -source + y
    _c1 = (mpmath.mpf(1)/mpmath.mpf(2))*beta/(viscosity*(-beta + q)*(beta + q))
    return _c1*mpmath.exp(-_c0*q) - _c1*mpmath.exp(-_c0*beta)


def poloidal_field_yy_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The poloidal C at height y above a unit force along y at height source: the free-space part."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = 1/viscosity
    _c1 = 1/(beta + q)
    _c2 = 1/(-beta + q)
    _c3 = -source + y
    return -mpmath.mpf(1)/mpmath.mpf(2)*_c0*_c1*_c2*beta**2*mpmath.exp(-_c3*q)/q + (mpmath.mpf(1)/mpmath.mpf(2))*_c0*_c1*_c2*beta*mpmath.exp(-_c3*beta)


def toroidal_field_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The toroidal V at height y above a unit force across the wavevector at height source: the free-space part."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    return (mpmath.mpf(1)/mpmath.mpf(2))*mpmath.exp(-q*(-source + y))/(q*viscosity)
