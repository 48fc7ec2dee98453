# Generated from templates/arb_module.py.jinja by `make regenerate`. Do not edit.
"""Coupled tank model: the tank's Green's function of index n, summed by Kummer's method.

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
    beta = acb.pi()*n/tank_width
    nu = viscosity/rho_fluid
    EI = (acb(1)/12)*E*thickness**3*width
    mass = rho_beam*thickness*width
    Omega, q, dOmega, dq = _branches(omega, beta, nu, EI, mass)
    return (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq)


def reflection_matrix(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """M (4x4): the tank's four conditions on the reflection basis; singular at the modes of the tank with no beam."""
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


def reflection_source_x(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """S (4x4): w_x B_x of minus the free-space part's conditions for a unit force along x at height source is S @ BASIS(source), BASIS = exp(-beta s), exp(-beta (H - s)), exp(-q s), exp(-q (H - s))."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = acb.sin(beta*position)/(viscosity*(-beta + q)*(beta + q))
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


def reflection_source_y(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """S (4x4): w_y B_y of minus the free-space part's conditions for a unit force along y at height source is S @ BASIS(source), BASIS = exp(-beta s), exp(-beta (H - s)), exp(-q s), exp(-q (H - s))."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = acb.cos(beta*position)/(viscosity*(-beta + q)*(beta + q))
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


def reflection_row_x(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """(2/L) w_x A_x of the reflection basis is this times BASIS(y): the x-velocity row."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 2*acb.sin(beta*position)/tank_width
    _c1 = _c0*q/beta
    out = [acb(0)] * 4
    out[0] = _c0
    out[1] = -_c0
    out[2] = _c1
    out[3] = -_c1
    return out


def reflection_row_y(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """(2/L) w_y A_y of the reflection basis is this times BASIS(y): the y-velocity row."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 2*acb.cos(beta*position)/tank_width
    out = [acb(0)] * 4
    out[0] = _c0
    out[1] = _c0
    out[2] = _c0
    out[3] = _c0
    return out


def direct_xx_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xx, y below the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return q*acb.sin(beta*position)**2/(tank_width*viscosity*(-beta + q)*(beta + q))


def direct_xx_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xx, y below the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = (acb(1)/2)*acb.sin(beta*position)**2/(tank_width*viscosity)
    out = [acb(0)] * 2
    out[0] = -_c0*(beta**2 + q**2)/(beta*(-beta + q)*(beta + q))
    out[1] = _c0
    return out


def direct_xx_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xx, y above the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return q*acb.sin(beta*position)**2/(tank_width*viscosity*(-beta + q)*(beta + q))


def direct_xx_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xx, y above the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = (acb(1)/2)*acb.sin(beta*position)**2/(tank_width*viscosity)
    out = [acb(0)] * 2
    out[0] = -_c0*(beta**2 + q**2)/(beta*(-beta + q)*(beta + q))
    out[1] = _c0
    return out


def direct_xy_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xy, y below the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    return beta*acb.sin(_c0)*acb.cos(_c0)/(tank_width*viscosity*(-beta + q)*(beta + q))


def direct_xy_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xy, y below the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    _c1 = acb.sin(_c0)*acb.cos(_c0)/(tank_width*viscosity)
    out = [acb(0)] * 2
    out[0] = -_c1*beta/((-beta + q)*(beta + q))
    out[1] = (acb(1)/2)*_c1
    return out


def direct_xy_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xy, y above the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    return -beta*acb.sin(_c0)*acb.cos(_c0)/(tank_width*viscosity*(-beta + q)*(beta + q))


def direct_xy_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xy, y above the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    _c1 = acb.sin(_c0)*acb.cos(_c0)/(tank_width*viscosity)
    out = [acb(0)] * 2
    out[0] = _c1*beta/((-beta + q)*(beta + q))
    out[1] = -acb(1)/2*_c1
    return out


def direct_yx_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yx, y below the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    return -beta*acb.sin(_c0)*acb.cos(_c0)/(tank_width*viscosity*(-beta + q)*(beta + q))


def direct_yx_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yx, y below the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    _c1 = acb.sin(_c0)*acb.cos(_c0)/(tank_width*viscosity)
    out = [acb(0)] * 2
    out[0] = _c1*beta/((-beta + q)*(beta + q))
    out[1] = -acb(1)/2*_c1
    return out


def direct_yx_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yx, y above the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    return beta*acb.sin(_c0)*acb.cos(_c0)/(tank_width*viscosity*(-beta + q)*(beta + q))


def direct_yx_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yx, y above the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    _c1 = acb.sin(_c0)*acb.cos(_c0)/(tank_width*viscosity)
    out = [acb(0)] * 2
    out[0] = -_c1*beta/((-beta + q)*(beta + q))
    out[1] = (acb(1)/2)*_c1
    return out


def direct_yy_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yy, y below the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return -beta**2*acb.cos(beta*position)**2/(q*tank_width*viscosity*(-beta + q)*(beta + q))


def direct_yy_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yy, y below the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = (acb(1)/2)*acb.cos(beta*position)**2/(tank_width*viscosity)
    out = [acb(0)] * 2
    out[0] = -_c0*(-3*beta**2 + q**2)/(beta*(-beta + q)*(beta + q))
    out[1] = -_c0
    return out


def direct_yy_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yy, y above the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return -beta**2*acb.cos(beta*position)**2/(q*tank_width*viscosity*(-beta + q)*(beta + q))


def direct_yy_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yy, y above the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = (acb(1)/2)*acb.cos(beta*position)**2/(tank_width*viscosity)
    out = [acb(0)] * 2
    out[0] = -_c0*(-3*beta**2 + q**2)/(beta*(-beta + q)*(beta + q))
    out[1] = -_c0
    return out
