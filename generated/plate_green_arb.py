# Generated from templates/arb_module.py.jinja by `make regenerate`. Do not edit.
"""3-D plate model: the slip-walled tank's Green's function of one horizontal wavevector.

Ball-arithmetic twin of the NumPy module, for the checks that bound their own error: scalar
arguments, Arb's complex balls (python-flint's acb) at the working precision the caller sets
(``flint.ctx``). Each value is a ball that holds the exact value of its expression at the
arguments, the doubles given taken as exact. Only the functions a check needs are here.
Matrix-valued functions return ``acb_mat``, vector-valued ones a list; ``prepare`` as in the
mpmath twin.
"""

from flint import acb, acb_mat

ARGUMENTS = ("omega", "n", "E", "rho_beam", "width", "thickness", "length", "rho_fluid", "viscosity", "immersion", "tank_width", "tank_depth", "position", "load_width", )


def _branches(omega, beta, nu, EI, mass):
    """The NumPy module's branches; a ball on both sides of the choice of Omega is refused."""
    root = acb.root(mass / EI, 4) * acb.sqrt(omega)
    if root.imag < 0:
        Omega = 1j * root
    elif root.imag >= 0:
        Omega = root
    else:
        raise ArithmeticError(f"the branch of Omega at omega = {omega} is not decided at this precision")
    q = acb.sqrt(beta**2 + 1j * omega / nu)
    return Omega, q, Omega / (2 * omega), 1j / (2 * nu * q)


def prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width):
    """The arguments as balls and the quantities derived from them."""
    omega = acb(omega)
    n = acb(n)
    E = acb(E)
    rho_beam = acb(rho_beam)
    width = acb(width)
    thickness = acb(thickness)
    length = acb(length)
    rho_fluid = acb(rho_fluid)
    viscosity = acb(viscosity)
    immersion = acb(immersion)
    tank_width = acb(tank_width)
    tank_depth = acb(tank_depth)
    position = acb(position)
    load_width = acb(load_width)
    beta = n
    nu = viscosity/rho_fluid
    EI = (acb(1)/12)*E*thickness**3*width
    mass = rho_beam*thickness*width
    Omega, q, dOmega, dq = _branches(omega, beta, nu, EI, mass)
    return (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq)


def poloidal_matrix(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """M (4x4): tank_green's reflection system at beta = k."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = acb.exp(-beta*tank_depth)
    _c1 = acb.exp(-q*tank_depth)
    _c2 = _c0*beta
    _c3 = _c1*q
    _c4 = beta**2
    _c5 = 2*_c4
    _c6 = _c4 + q**2
    out = acb_mat(4, 4)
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


def poloidal_source_x(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """S (4x4): minus the free-space part's conditions for a unit force along the wavevector at height source is S @ BASIS(source); tank_green's reflection system."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 1/(viscosity*(-beta + q)*(beta + q))
    _c1 = (acb(1)/2)*_c0
    _c2 = _c1*beta
    _c3 = beta**2
    _c4 = _c1*_c3
    _c5 = _c0*beta**3
    _c6 = _c3 + q**2
    out = acb_mat(4, 4)
    out[0, 0] = -_c2
    out[0, 2] = _c2
    out[1, 0] = -_c4
    out[1, 2] = _c2*q
    out[2, 1] = _c5
    out[2, 3] = -_c2*_c6
    out[3, 1] = _c4*_c6
    out[3, 3] = -_c5*q
    return out


def poloidal_source_y(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """S (4x4): minus the free-space part's conditions for a unit force along y at height source is S @ BASIS(source); tank_green's reflection system."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 1/(viscosity*(-beta + q)*(beta + q))
    _c1 = (acb(1)/2)*_c0
    _c2 = beta**2
    _c3 = _c1*_c2
    _c4 = _c3/q
    _c5 = _c2 + q**2
    out = acb_mat(4, 4)
    out[0, 0] = -_c1*beta
    out[0, 2] = _c4
    out[1, 0] = -_c3
    out[1, 2] = _c3
    out[2, 1] = -_c0*beta**3
    out[2, 3] = _c4*_c5
    out[3, 1] = -_c3*_c5
    out[3, 3] = _c0*beta**4
    return out


def poloidal_half_matrix(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """M (4x4): the half-space's (no bottom) at beta = k."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = acb.exp(-beta*tank_depth)
    _c1 = beta**2
    _c2 = 2*_c1
    _c3 = acb.exp(-q*tank_depth)
    _c4 = _c1 + q**2
    _c5 = _c2*q
    out = acb_mat(4, 4)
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


def poloidal_half_source_x(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """S (4x4): minus the free-space part's conditions for a unit force along the wavevector at height source is S @ BASIS(source); the half-space's (no bottom)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 1/(viscosity*(-beta + q)*(beta + q))
    _c1 = _c0*beta**3
    _c2 = beta**2
    _c3 = (acb(1)/2)*_c0*(_c2 + q**2)
    out = acb_mat(4, 4)
    out[2, 1] = _c1
    out[2, 3] = -_c3*beta
    out[3, 1] = _c2*_c3
    out[3, 3] = -_c1*q
    return out


def poloidal_half_source_y(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """S (4x4): minus the free-space part's conditions for a unit force along y at height source is S @ BASIS(source); the half-space's (no bottom)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 1/(viscosity*(-beta + q)*(beta + q))
    _c1 = beta**2
    _c2 = (acb(1)/2)*_c0*_c1*(_c1 + q**2)
    out = acb_mat(4, 4)
    out[2, 1] = -_c0*beta**3
    out[2, 3] = _c2/q
    out[3, 1] = -_c2
    out[3, 3] = _c0*beta**4
    return out


def poloidal_row_x(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The along-wavevector velocity of the reflection basis is this times BASIS(y)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = q/beta
    out = [acb(0)] * 4
    out[0] = 1
    out[1] = -1
    out[2] = _c0
    out[3] = -_c0
    return out


def poloidal_row_y(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The vertical velocity of the reflection basis is this times BASIS(y)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [acb(0)] * 4
    out[0] = 1
    out[1] = 1
    out[2] = 1
    out[3] = 1
    return out


def poloidal_xx_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xx, y below the source: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return (acb(1)/2)*q/(viscosity*(-beta + q)*(beta + q))


def poloidal_xx_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xx, y below the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [acb(0)] * 1
    out[0] = -acb(1)/2*beta/(viscosity*(-beta + q)*(beta + q))
    return out


def poloidal_xx_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xx, y above the source: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return (acb(1)/2)*q/(viscosity*(-beta + q)*(beta + q))


def poloidal_xx_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xx, y above the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [acb(0)] * 1
    out[0] = -acb(1)/2*beta/(viscosity*(-beta + q)*(beta + q))
    return out


def poloidal_xy_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xy, y below the source: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return (acb(1)/2)*beta/(viscosity*(-beta + q)*(beta + q))


def poloidal_xy_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xy, y below the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [acb(0)] * 1
    out[0] = -acb(1)/2*beta/(viscosity*(-beta + q)*(beta + q))
    return out


def poloidal_xy_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xy, y above the source: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return -acb(1)/2*beta/(viscosity*(-beta + q)*(beta + q))


def poloidal_xy_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block xy, y above the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [acb(0)] * 1
    out[0] = (acb(1)/2)*beta/(viscosity*(-beta + q)*(beta + q))
    return out


def poloidal_yx_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yx, y below the source: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return -acb(1)/2*beta/(viscosity*(-beta + q)*(beta + q))


def poloidal_yx_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yx, y below the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [acb(0)] * 1
    out[0] = (acb(1)/2)*beta/(viscosity*(-beta + q)*(beta + q))
    return out


def poloidal_yx_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yx, y above the source: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return (acb(1)/2)*beta/(viscosity*(-beta + q)*(beta + q))


def poloidal_yx_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yx, y above the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [acb(0)] * 1
    out[0] = -acb(1)/2*beta/(viscosity*(-beta + q)*(beta + q))
    return out


def poloidal_yy_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yy, y below the source: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return -acb(1)/2*beta**2/(q*viscosity*(-beta + q)*(beta + q))


def poloidal_yy_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yy, y below the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [acb(0)] * 1
    out[0] = (acb(1)/2)*beta/(viscosity*(-beta + q)*(beta + q))
    return out


def poloidal_yy_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yy, y above the source: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return -acb(1)/2*beta**2/(q*viscosity*(-beta + q)*(beta + q))


def poloidal_yy_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Poloidal block yy, y above the source: entry m is the coefficient of |y - s|^m exp(-k |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [acb(0)] * 1
    out[0] = (acb(1)/2)*beta/(viscosity*(-beta + q)*(beta + q))
    return out


def toroidal_matrix(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """M (2x2): the toroidal conditions on exp(-q y), exp(-q (H - y)); singular at the tank's toroidal modes."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = acb.exp(-q*tank_depth)
    out = acb_mat(2, 2)
    out[0, 0] = 1
    out[0, 1] = _c0
    out[1, 0] = -_c0*q
    out[1, 1] = q
    return out


def toroidal_source(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """S (2x4): minus the free-space part's conditions for a unit force at height source is S @ BASIS(source) (only the q-exponentials enter); singular at the tank's toroidal modes."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = (acb(1)/2)/viscosity
    out = acb_mat(2, 4)
    out[0, 2] = -_c0/q
    out[1, 3] = _c0
    return out


def toroidal_half_matrix(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """M (2x2): the toroidal conditions on exp(-q y), exp(-q (H - y)); the half-space's (no bottom)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = acb_mat(2, 2)
    out[0, 0] = 1
    out[1, 0] = -q*acb.exp(-q*tank_depth)
    out[1, 1] = q
    return out


def toroidal_half_source(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """S (2x4): minus the free-space part's conditions for a unit force at height source is S @ BASIS(source) (only the q-exponentials enter); the half-space's (no bottom)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = acb_mat(2, 4)
    out[1, 3] = (acb(1)/2)/viscosity
    return out


def toroidal_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The toroidal free-space part: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return (acb(1)/2)/(q*viscosity)
