# Generated from templates/mpmath_module.py.jinja by `make regenerate`. Do not edit.
"""Coupled tank model: the tank's Green's function of index n, summed by Kummer's method.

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
    beta = mpmath.pi*n/tank_width
    nu = viscosity/rho_fluid
    EI = (mpmath.mpf(1)/mpmath.mpf(12))*E*thickness**3*width
    mass = rho_beam*thickness*width
    Omega, q, dOmega, dq = _branches(omega, beta, nu, EI, mass)
    return (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq)


def reflection_matrix(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """M (4x4): the tank's four conditions on the reflection basis; singular at the modes of the tank with no beam."""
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


def reflection_matrix_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(reflection_matrix)/d(omega)."""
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


def reflection_source_x(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """S (4x4): w_x B_x of minus the free-space part's conditions for a unit force along x at height source is S @ BASIS(source), BASIS = exp(-beta s), exp(-beta (H - s)), exp(-q s), exp(-q (H - s))."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = mpmath.sin(beta*position)/(viscosity*(-beta + q)*(beta + q))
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


def reflection_source_x_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(reflection_source_x)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 1/viscosity
    _c1 = mpmath.sin(beta*position)
    _c2 = _c0*_c1*dq
    _c3 = (mpmath.mpf(1)/mpmath.mpf(2))*_c2
    _c4 = _c3*beta
    _c5 = beta + q
    _c6 = 1/_c5
    _c7 = -beta + q
    _c8 = _c7**(-2)
    _c9 = _c6*_c8
    _c10 = _c4*_c9
    _c11 = 1/_c7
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
    out = mpmath.matrix(4, 4)
    out[0, 0] = _c14
    out[0, 2] = -_c14
    out[1, 0] = _c17 + _c18
    out[1, 2] = (mpmath.mpf(1)/mpmath.mpf(2))*_c0*_c1*_c11*_c6*beta*dq - _c10*q - _c13*q
    out[2, 1] = -_c21 - _c22
    out[2, 3] = _c10*_c23 - _c11*_c2*_c6*beta*q + _c13*_c23
    out[3, 1] = _c0*_c1*_c11*_c15*_c6*dq*q - _c17*_c23 - _c18*_c23
    out[3, 3] = -_c11*_c20 + _c21*q + _c22*q
    return out


def reflection_source_y(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """S (4x4): w_y B_y of minus the free-space part's conditions for a unit force along y at height source is S @ BASIS(source), BASIS = exp(-beta s), exp(-beta (H - s)), exp(-q s), exp(-q (H - s))."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = mpmath.cos(beta*position)/(viscosity*(-beta + q)*(beta + q))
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


def reflection_source_y_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(reflection_source_y)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = 1/_c0
    _c2 = -beta + q
    _c3 = _c1/_c2**2
    _c4 = (mpmath.mpf(1)/mpmath.mpf(2))*_c3
    _c5 = 1/viscosity
    _c6 = mpmath.cos(beta*position)
    _c7 = _c5*_c6*dq
    _c8 = _c7*beta
    _c9 = 1/_c2
    _c10 = _c9/_c0**2
    _c11 = (mpmath.mpf(1)/mpmath.mpf(2))*_c10
    _c12 = q**2
    _c13 = beta**2
    _c14 = _c13*_c7
    _c15 = _c1*_c14*_c9
    _c16 = (mpmath.mpf(1)/mpmath.mpf(2))*_c15/_c12
    _c17 = 1/q
    _c18 = _c14*_c4
    _c19 = _c17*_c18
    _c20 = _c11*_c14
    _c21 = _c17*_c20
    _c22 = _c18 + _c20
    _c23 = _c7*beta**3
    _c24 = _c12 + _c13
    _c25 = _c7*beta**4
    out = mpmath.matrix(4, 4)
    out[0, 0] = _c11*_c8 + _c4*_c8
    out[0, 2] = -_c16 - _c19 - _c21
    out[1, 0] = _c22
    out[1, 2] = -_c22
    out[2, 1] = _c10*_c23 + _c23*_c3
    out[2, 3] = _c1*_c13*_c5*_c6*_c9*dq - _c16*_c24 - _c19*_c24 - _c21*_c24
    out[3, 1] = -_c15*q + _c18*_c24 + _c20*_c24
    out[3, 3] = -_c10*_c25 - _c25*_c3
    return out


def reflection_row_x(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """(2/L) w_x A_x of the reflection basis is this times BASIS(y): the x-velocity row."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 2*mpmath.sin(beta*position)/tank_width
    _c1 = _c0*q/beta
    out = [mpmath.mpc(0)] * 4
    out[0] = _c0
    out[1] = -_c0
    out[2] = _c1
    out[3] = -_c1
    return out


def reflection_row_x_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(reflection_row_x)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 2*dq*mpmath.sin(beta*position)/(beta*tank_width)
    out = [mpmath.mpc(0)] * 4
    out[2] = _c0
    out[3] = -_c0
    return out


def reflection_row_y(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """(2/L) w_y A_y of the reflection basis is this times BASIS(y): the y-velocity row."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 2*mpmath.cos(beta*position)/tank_width
    out = [mpmath.mpc(0)] * 4
    out[0] = _c0
    out[1] = _c0
    out[2] = _c0
    out[3] = _c0
    return out


def reflection_row_y_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(reflection_row_y)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    out = [mpmath.mpc(0)] * 4
    return out


def direct_xx_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xx, y below the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return q*mpmath.sin(beta*position)**2/(tank_width*viscosity*(-beta + q)*(beta + q))


def direct_xx_below_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(direct_xx_below_stokes)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 1/tank_width
    _c1 = 1/viscosity
    _c2 = beta + q
    _c3 = 1/_c2
    _c4 = mpmath.sin(beta*position)**2
    _c5 = -beta + q
    _c6 = 1/_c5
    return _c0*_c1*_c3*_c4*_c6*dq - _c0*_c1*_c3*_c4*dq*q/_c5**2 - _c0*_c1*_c4*_c6*dq*q/_c2**2


def direct_xx_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xx, y below the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = (mpmath.mpf(1)/mpmath.mpf(2))*mpmath.sin(beta*position)**2/(tank_width*viscosity)
    out = [mpmath.mpc(0)] * 2
    out[0] = -_c0*(beta**2 + q**2)/(beta*(-beta + q)*(beta + q))
    out[1] = _c0
    return out


def direct_xx_below_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(direct_xx_below_free)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = -beta + q
    _c1 = 1/_c0
    _c2 = 1/beta
    _c3 = 1/tank_width
    _c4 = 1/viscosity
    _c5 = beta + q
    _c6 = mpmath.sin(beta*position)**2
    _c7 = _c2*_c3*_c4*_c6*dq/_c5
    _c8 = (mpmath.mpf(1)/mpmath.mpf(2))*beta**2 + (mpmath.mpf(1)/mpmath.mpf(2))*q**2
    out = [mpmath.mpc(0)] * 2
    out[0] = _c1*_c2*_c3*_c4*_c6*_c8*dq/_c5**2 - _c1*_c7*q + _c7*_c8/_c0**2
    return out


def direct_xx_below_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xx, y below the source, the steady half-space limit alone: entry m is the coefficient of |y - s|^m exp(-beta |y - s|) (omega unused; its surface image is minus direct_image)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = (mpmath.mpf(1)/mpmath.mpf(2))*mpmath.sin(beta*position)**2/(tank_width*viscosity)
    out = [mpmath.mpc(0)] * 2
    out[0] = _c0/beta
    out[1] = -_c0
    return out


def steady_sum_xx_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xx, y below the source: the steady half-space limit summed over n >= 1 in closed form (omega and n unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = 1/tank_width
    _c1 = mpmath.pi*_c0
    _c2 = _c1*source
    _c3 = -mpmath.pi*_c0*y
    _c4 = _c2 + _c3
    _c5 = mpmath.exp(-_c4)
    _c6 = 1 - _c5
    _c7 = 1/viscosity
    _c8 = _c7/mpmath.pi
    _c9 = (mpmath.mpf(1)/mpmath.mpf(4))*_c8
    _c10 = _c1*y
    _c11 = 2*_c1
    _c12 = _c11*tank_depth
    _c13 = _c10 - _c12 + _c2
    _c14 = mpmath.exp(_c13)
    _c15 = 1 - _c14
    _c16 = 1j*_c11*position
    _c17 = mpmath.exp(-_c16 - _c4)
    _c18 = 1 - _c17
    _c19 = (mpmath.mpf(1)/mpmath.mpf(8))*_c8
    _c20 = _c16 - _c2
    _c21 = mpmath.exp(_c10 + _c20)
    _c22 = 1 - _c21
    _c23 = mpmath.exp(-_c12 - _c20 - _c3)
    _c24 = 1 - _c23
    _c25 = mpmath.exp(_c13 + _c16)
    _c26 = 1 - _c25
    _c27 = _c0*_c7
    _c28 = _c27*source
    _c29 = (mpmath.mpf(1)/mpmath.mpf(4))*_c28
    _c30 = _c5/_c6
    _c31 = _c27*y
    _c32 = (mpmath.mpf(1)/mpmath.mpf(4))*_c31
    _c33 = 1/_c15
    _c34 = _c14*_c33
    _c35 = _c27*tank_depth
    _c36 = (mpmath.mpf(1)/mpmath.mpf(2))*_c14
    _c37 = _c36/_c15**2
    _c38 = mpmath.pi*_c7/tank_width**2
    _c39 = _c38*source*tank_depth
    _c40 = _c38*y
    _c41 = _c37*_c40
    _c42 = _c38*tank_depth**2
    _c43 = _c17/_c18
    _c44 = (mpmath.mpf(1)/mpmath.mpf(8))*_c28
    _c45 = _c21/_c22
    _c46 = (mpmath.mpf(1)/mpmath.mpf(8))*_c31
    _c47 = _c23/_c24
    _c48 = _c25/_c26
    _c49 = (mpmath.mpf(1)/mpmath.mpf(4))*_c35
    _c50 = _c23/_c24**2
    _c51 = (mpmath.mpf(1)/mpmath.mpf(4))*_c39
    _c52 = _c25/_c26**2
    _c53 = (mpmath.mpf(1)/mpmath.mpf(4))*_c40
    _c54 = _c53*source
    _c55 = _c53*tank_depth
    _c56 = (mpmath.mpf(1)/mpmath.mpf(4))*_c42
    return _c19*mpmath.log(_c18) + _c19*mpmath.log(_c22) + _c19*mpmath.log(_c24) + _c19*mpmath.log(_c26) - _c29*_c30 + _c29*_c34 + _c30*_c32 + _c32*_c34 - _c33*_c35*_c36 - _c37*_c39 + _c37*_c42 + _c41*source - _c41*tank_depth + _c43*_c44 - _c43*_c46 + _c44*_c45 - _c44*_c47 - _c44*_c48 - _c45*_c46 - _c46*_c47 - _c46*_c48 + _c47*_c49 + _c48*_c49 + _c50*_c51 - _c50*_c54 + _c50*_c55 - _c50*_c56 + _c51*_c52 - _c52*_c54 + _c52*_c55 - _c52*_c56 - _c9*mpmath.log(_c15) - _c9*mpmath.log(_c6)


def direct_xx_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xx, y above the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return q*mpmath.sin(beta*position)**2/(tank_width*viscosity*(-beta + q)*(beta + q))


def direct_xx_above_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(direct_xx_above_stokes)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = 1/tank_width
    _c1 = 1/viscosity
    _c2 = beta + q
    _c3 = 1/_c2
    _c4 = mpmath.sin(beta*position)**2
    _c5 = -beta + q
    _c6 = 1/_c5
    return _c0*_c1*_c3*_c4*_c6*dq - _c0*_c1*_c3*_c4*dq*q/_c5**2 - _c0*_c1*_c4*_c6*dq*q/_c2**2


def direct_xx_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xx, y above the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = (mpmath.mpf(1)/mpmath.mpf(2))*mpmath.sin(beta*position)**2/(tank_width*viscosity)
    out = [mpmath.mpc(0)] * 2
    out[0] = -_c0*(beta**2 + q**2)/(beta*(-beta + q)*(beta + q))
    out[1] = _c0
    return out


def direct_xx_above_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(direct_xx_above_free)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = -beta + q
    _c1 = 1/_c0
    _c2 = 1/beta
    _c3 = 1/tank_width
    _c4 = 1/viscosity
    _c5 = beta + q
    _c6 = mpmath.sin(beta*position)**2
    _c7 = _c2*_c3*_c4*_c6*dq/_c5
    _c8 = (mpmath.mpf(1)/mpmath.mpf(2))*beta**2 + (mpmath.mpf(1)/mpmath.mpf(2))*q**2
    out = [mpmath.mpc(0)] * 2
    out[0] = _c1*_c2*_c3*_c4*_c6*_c8*dq/_c5**2 - _c1*_c7*q + _c7*_c8/_c0**2
    return out


def direct_xx_above_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xx, y above the source, the steady half-space limit alone: entry m is the coefficient of |y - s|^m exp(-beta |y - s|) (omega unused; its surface image is minus direct_image)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = (mpmath.mpf(1)/mpmath.mpf(2))*mpmath.sin(beta*position)**2/(tank_width*viscosity)
    out = [mpmath.mpc(0)] * 2
    out[0] = _c0/beta
    out[1] = -_c0
    return out


def steady_sum_xx_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xx, y above the source: the steady half-space limit summed over n >= 1 in closed form (omega and n unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = 1/tank_width
    _c1 = mpmath.pi*_c0
    _c2 = _c1*source
    _c3 = _c1*y
    _c4 = -_c3
    _c5 = _c2 + _c4
    _c6 = mpmath.exp(_c5)
    _c7 = 1 - _c6
    _c8 = 1/viscosity
    _c9 = _c8/mpmath.pi
    _c10 = (mpmath.mpf(1)/mpmath.mpf(4))*_c9
    _c11 = 2*_c1
    _c12 = _c11*tank_depth
    _c13 = -_c12 + _c2 + _c3
    _c14 = mpmath.exp(_c13)
    _c15 = 1 - _c14
    _c16 = 1j*_c11*position
    _c17 = -mpmath.pi*_c0*source + _c16
    _c18 = mpmath.exp(-_c17 - _c3)
    _c19 = 1 - _c18
    _c20 = (mpmath.mpf(1)/mpmath.mpf(8))*_c9
    _c21 = mpmath.exp(_c16 + _c5)
    _c22 = 1 - _c21
    _c23 = mpmath.exp(-_c12 - _c17 - _c4)
    _c24 = 1 - _c23
    _c25 = mpmath.exp(_c13 + _c16)
    _c26 = 1 - _c25
    _c27 = _c6/_c7
    _c28 = _c0*_c8
    _c29 = _c28*source
    _c30 = (mpmath.mpf(1)/mpmath.mpf(4))*_c29
    _c31 = _c28*y
    _c32 = (mpmath.mpf(1)/mpmath.mpf(4))*_c31
    _c33 = 1/_c15
    _c34 = _c14*_c33
    _c35 = _c28*tank_depth
    _c36 = (mpmath.mpf(1)/mpmath.mpf(2))*_c14
    _c37 = _c36/_c15**2
    _c38 = mpmath.pi*_c8/tank_width**2
    _c39 = _c38*source*tank_depth
    _c40 = _c38*y
    _c41 = _c37*_c40
    _c42 = _c38*tank_depth**2
    _c43 = _c18/_c19
    _c44 = (mpmath.mpf(1)/mpmath.mpf(8))*_c29
    _c45 = _c21/_c22
    _c46 = (mpmath.mpf(1)/mpmath.mpf(8))*_c31
    _c47 = _c23/_c24
    _c48 = _c25/_c26
    _c49 = (mpmath.mpf(1)/mpmath.mpf(4))*_c35
    _c50 = _c23/_c24**2
    _c51 = (mpmath.mpf(1)/mpmath.mpf(4))*_c39
    _c52 = _c25/_c26**2
    _c53 = (mpmath.mpf(1)/mpmath.mpf(4))*_c40
    _c54 = _c53*source
    _c55 = _c53*tank_depth
    _c56 = (mpmath.mpf(1)/mpmath.mpf(4))*_c42
    return -_c10*mpmath.log(_c15) - _c10*mpmath.log(_c7) + _c20*mpmath.log(_c19) + _c20*mpmath.log(_c22) + _c20*mpmath.log(_c24) + _c20*mpmath.log(_c26) + _c27*_c30 - _c27*_c32 + _c30*_c34 + _c32*_c34 - _c33*_c35*_c36 - _c37*_c39 + _c37*_c42 + _c41*source - _c41*tank_depth - _c43*_c44 + _c43*_c46 - _c44*_c45 - _c44*_c47 - _c44*_c48 + _c45*_c46 - _c46*_c47 - _c46*_c48 + _c47*_c49 + _c48*_c49 + _c50*_c51 - _c50*_c54 + _c50*_c55 - _c50*_c56 + _c51*_c52 - _c52*_c54 + _c52*_c55 - _c52*_c56


def direct_xx_image(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xx, minus the steady limit's surface image, the same on both sides of the source: entry (k, l) is the coefficient of (H - y)^k (H - s)^l exp(-beta (2 H - y - s)) (omega unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = mpmath.sin(beta*position)**2/(tank_width*viscosity)
    _c1 = (mpmath.mpf(1)/mpmath.mpf(2))*_c0
    out = mpmath.matrix(2, 2)
    out[0, 0] = -_c1/beta
    out[0, 1] = _c1
    out[1, 0] = _c1
    out[1, 1] = -_c0*beta
    return out


def direct_xy_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xy, y below the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    return beta*mpmath.sin(_c0)*mpmath.cos(_c0)/(tank_width*viscosity*(-beta + q)*(beta + q))


def direct_xy_below_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(direct_xy_below_stokes)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = beta*position
    _c3 = beta*dq*mpmath.sin(_c2)*mpmath.cos(_c2)/(tank_width*viscosity)
    return -_c3/(_c0*_c1**2) - _c3/(_c0**2*_c1)


def direct_xy_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xy, y below the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    _c1 = mpmath.sin(_c0)*mpmath.cos(_c0)/(tank_width*viscosity)
    out = [mpmath.mpc(0)] * 2
    out[0] = -_c1*beta/((-beta + q)*(beta + q))
    out[1] = (mpmath.mpf(1)/mpmath.mpf(2))*_c1
    return out


def direct_xy_below_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(direct_xy_below_free)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = beta*position
    _c3 = beta*dq*mpmath.sin(_c2)*mpmath.cos(_c2)/(tank_width*viscosity)
    out = [mpmath.mpc(0)] * 2
    out[0] = _c3/(_c0*_c1**2) + _c3/(_c0**2*_c1)
    return out


def direct_xy_below_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xy, y below the source, the steady half-space limit alone: entry m is the coefficient of |y - s|^m exp(-beta |y - s|) (omega unused; its surface image is minus direct_image)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    out = [mpmath.mpc(0)] * 2
    out[1] = -mpmath.mpf(1)/mpmath.mpf(2)*mpmath.sin(_c0)*mpmath.cos(_c0)/(tank_width*viscosity)
    return out


def steady_sum_xy_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xy, y below the source: the steady half-space limit summed over n >= 1 in closed form (omega and n unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = 1/tank_width
    _c1 = mpmath.pi*_c0
    _c2 = _c1*source
    _c3 = 2*_c1
    _c4 = 1j*_c3*position
    _c5 = -mpmath.pi*_c0*y + _c4
    _c6 = mpmath.exp(-_c2 - _c5)
    _c7 = 1/(1 - _c6)
    _c8 = (mpmath.mpf(1)/mpmath.mpf(8))*_c0
    _c9 = 1/viscosity
    _c10 = 1j*_c9
    _c11 = _c10*source
    _c12 = _c11*_c8
    _c13 = -_c2
    _c14 = _c1*y + _c4
    _c15 = mpmath.exp(_c13 + _c14)
    _c16 = 1/(1 - _c15)
    _c17 = _c10*y
    _c18 = _c17*_c8
    _c19 = _c3*tank_depth
    _c20 = mpmath.exp(-_c13 - _c19 - _c5)
    _c21 = 1 - _c20
    _c22 = 1/_c21
    _c23 = mpmath.exp(_c14 - _c19 + _c2)
    _c24 = 1 - _c23
    _c25 = 1/_c24
    _c26 = tank_width**(-2)
    _c27 = _c21**(-2)
    _c28 = _c24**(-2)
    _c29 = _c23*_c28*tank_depth
    _c30 = (mpmath.mpf(1)/mpmath.mpf(4))*mpmath.pi*_c26
    _c31 = _c20*_c27
    _c32 = _c17*_c30
    _c33 = tank_depth**2
    return (mpmath.mpf(1)/mpmath.mpf(8))*1j*_c0*_c15*_c16*_c9*source + (mpmath.mpf(1)/mpmath.mpf(8))*1j*_c0*_c20*_c22*_c9*y + (mpmath.mpf(1)/mpmath.mpf(8))*1j*_c0*_c23*_c25*_c9*source + (mpmath.mpf(1)/mpmath.mpf(8))*1j*_c0*_c6*_c7*_c9*y - _c10*_c30*_c31*_c33 - _c11*_c29*_c30 - _c12*_c20*_c22 - _c12*_c6*_c7 - _c15*_c16*_c18 - _c18*_c23*_c25 + (mpmath.mpf(1)/mpmath.mpf(4))*1j*mpmath.pi*_c20*_c26*_c27*_c9*source*tank_depth + (mpmath.mpf(1)/mpmath.mpf(4))*1j*mpmath.pi*_c20*_c26*_c27*_c9*tank_depth*y + (mpmath.mpf(1)/mpmath.mpf(4))*1j*mpmath.pi*_c23*_c26*_c28*_c33*_c9 + (mpmath.mpf(1)/mpmath.mpf(4))*1j*mpmath.pi*_c23*_c26*_c28*_c9*source*y - _c29*_c32 - _c31*_c32*source


def direct_xy_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xy, y above the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    return -beta*mpmath.sin(_c0)*mpmath.cos(_c0)/(tank_width*viscosity*(-beta + q)*(beta + q))


def direct_xy_above_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(direct_xy_above_stokes)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = beta*position
    _c3 = beta*dq*mpmath.sin(_c2)*mpmath.cos(_c2)/(tank_width*viscosity)
    return _c3/(_c0*_c1**2) + _c3/(_c0**2*_c1)


def direct_xy_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xy, y above the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    _c1 = mpmath.sin(_c0)*mpmath.cos(_c0)/(tank_width*viscosity)
    out = [mpmath.mpc(0)] * 2
    out[0] = _c1*beta/((-beta + q)*(beta + q))
    out[1] = -mpmath.mpf(1)/mpmath.mpf(2)*_c1
    return out


def direct_xy_above_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(direct_xy_above_free)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = beta*position
    _c3 = beta*dq*mpmath.sin(_c2)*mpmath.cos(_c2)/(tank_width*viscosity)
    out = [mpmath.mpc(0)] * 2
    out[0] = -_c3/(_c0*_c1**2) - _c3/(_c0**2*_c1)
    return out


def direct_xy_above_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xy, y above the source, the steady half-space limit alone: entry m is the coefficient of |y - s|^m exp(-beta |y - s|) (omega unused; its surface image is minus direct_image)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    out = [mpmath.mpc(0)] * 2
    out[1] = (mpmath.mpf(1)/mpmath.mpf(2))*mpmath.sin(_c0)*mpmath.cos(_c0)/(tank_width*viscosity)
    return out


def steady_sum_xy_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xy, y above the source: the steady half-space limit summed over n >= 1 in closed form (omega and n unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = 1/tank_width
    _c1 = mpmath.pi*_c0
    _c2 = _c1*y
    _c3 = 2*_c1
    _c4 = 1j*_c3*position
    _c5 = -mpmath.pi*_c0*source + _c4
    _c6 = mpmath.exp(-_c2 - _c5)
    _c7 = 1/(1 - _c6)
    _c8 = (mpmath.mpf(1)/mpmath.mpf(8))*_c0
    _c9 = 1/viscosity
    _c10 = 1j*_c9
    _c11 = _c10*source
    _c12 = _c11*_c8
    _c13 = -_c2
    _c14 = _c1*source + _c4
    _c15 = mpmath.exp(_c13 + _c14)
    _c16 = 1/(1 - _c15)
    _c17 = _c10*y
    _c18 = _c17*_c8
    _c19 = _c3*tank_depth
    _c20 = mpmath.exp(-_c13 - _c19 - _c5)
    _c21 = 1 - _c20
    _c22 = 1/_c21
    _c23 = mpmath.exp(_c14 - _c19 + _c2)
    _c24 = 1 - _c23
    _c25 = 1/_c24
    _c26 = tank_width**(-2)
    _c27 = _c21**(-2)
    _c28 = _c24**(-2)
    _c29 = _c23*_c28*tank_depth
    _c30 = (mpmath.mpf(1)/mpmath.mpf(4))*mpmath.pi*_c26
    _c31 = _c20*_c27
    _c32 = _c17*_c30
    _c33 = tank_depth**2
    return (mpmath.mpf(1)/mpmath.mpf(8))*1j*_c0*_c15*_c16*_c9*source + (mpmath.mpf(1)/mpmath.mpf(8))*1j*_c0*_c20*_c22*_c9*y + (mpmath.mpf(1)/mpmath.mpf(8))*1j*_c0*_c23*_c25*_c9*source + (mpmath.mpf(1)/mpmath.mpf(8))*1j*_c0*_c6*_c7*_c9*y - _c10*_c30*_c31*_c33 - _c11*_c29*_c30 - _c12*_c20*_c22 - _c12*_c6*_c7 - _c15*_c16*_c18 - _c18*_c23*_c25 + (mpmath.mpf(1)/mpmath.mpf(4))*1j*mpmath.pi*_c20*_c26*_c27*_c9*source*tank_depth + (mpmath.mpf(1)/mpmath.mpf(4))*1j*mpmath.pi*_c20*_c26*_c27*_c9*tank_depth*y + (mpmath.mpf(1)/mpmath.mpf(4))*1j*mpmath.pi*_c23*_c26*_c28*_c33*_c9 + (mpmath.mpf(1)/mpmath.mpf(4))*1j*mpmath.pi*_c23*_c26*_c28*_c9*source*y - _c29*_c32 - _c31*_c32*source


def direct_xy_image(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block xy, minus the steady limit's surface image, the same on both sides of the source: entry (k, l) is the coefficient of (H - y)^k (H - s)^l exp(-beta (2 H - y - s)) (omega unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    _c1 = mpmath.sin(_c0)*mpmath.cos(_c0)/(tank_width*viscosity)
    _c2 = (mpmath.mpf(1)/mpmath.mpf(2))*_c1
    out = mpmath.matrix(2, 2)
    out[0, 1] = -_c2
    out[1, 0] = _c2
    out[1, 1] = _c1*beta
    return out


def direct_yx_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yx, y below the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    return -beta*mpmath.sin(_c0)*mpmath.cos(_c0)/(tank_width*viscosity*(-beta + q)*(beta + q))


def direct_yx_below_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(direct_yx_below_stokes)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = beta*position
    _c3 = beta*dq*mpmath.sin(_c2)*mpmath.cos(_c2)/(tank_width*viscosity)
    return _c3/(_c0*_c1**2) + _c3/(_c0**2*_c1)


def direct_yx_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yx, y below the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    _c1 = mpmath.sin(_c0)*mpmath.cos(_c0)/(tank_width*viscosity)
    out = [mpmath.mpc(0)] * 2
    out[0] = _c1*beta/((-beta + q)*(beta + q))
    out[1] = -mpmath.mpf(1)/mpmath.mpf(2)*_c1
    return out


def direct_yx_below_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(direct_yx_below_free)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = beta*position
    _c3 = beta*dq*mpmath.sin(_c2)*mpmath.cos(_c2)/(tank_width*viscosity)
    out = [mpmath.mpc(0)] * 2
    out[0] = -_c3/(_c0*_c1**2) - _c3/(_c0**2*_c1)
    return out


def direct_yx_below_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yx, y below the source, the steady half-space limit alone: entry m is the coefficient of |y - s|^m exp(-beta |y - s|) (omega unused; its surface image is minus direct_image)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    out = [mpmath.mpc(0)] * 2
    out[1] = (mpmath.mpf(1)/mpmath.mpf(2))*mpmath.sin(_c0)*mpmath.cos(_c0)/(tank_width*viscosity)
    return out


def steady_sum_yx_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yx, y below the source: the steady half-space limit summed over n >= 1 in closed form (omega and n unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = 1/tank_width
    _c1 = 1/viscosity
    _c2 = mpmath.pi*_c0
    _c3 = _c2*source
    _c4 = 2*_c2
    _c5 = 1j*_c4*position
    _c6 = -mpmath.pi*_c0*y + _c5
    _c7 = mpmath.exp(-_c3 - _c6)
    _c8 = 1/(1 - _c7)
    _c9 = -_c3
    _c10 = _c2*y + _c5
    _c11 = mpmath.exp(_c10 + _c9)
    _c12 = 1/(1 - _c11)
    _c13 = (mpmath.mpf(1)/mpmath.mpf(8))*_c0
    _c14 = 1j*_c1
    _c15 = _c14*source
    _c16 = _c13*_c15
    _c17 = _c14*y
    _c18 = _c13*_c17
    _c19 = _c4*tank_depth
    _c20 = mpmath.exp(-_c19 - _c6 - _c9)
    _c21 = 1 - _c20
    _c22 = 1/_c21
    _c23 = mpmath.exp(_c10 - _c19 + _c3)
    _c24 = 1 - _c23
    _c25 = 1/_c24
    _c26 = tank_width**(-2)
    _c27 = _c21**(-2)
    _c28 = _c24**(-2)
    _c29 = _c23*_c28*tank_depth
    _c30 = (mpmath.mpf(1)/mpmath.mpf(4))*mpmath.pi*_c26
    _c31 = _c20*_c27
    _c32 = _c17*_c30
    _c33 = tank_depth**2
    return (mpmath.mpf(1)/mpmath.mpf(8))*1j*_c0*_c1*_c11*_c12*y + (mpmath.mpf(1)/mpmath.mpf(8))*1j*_c0*_c1*_c20*_c22*source + (mpmath.mpf(1)/mpmath.mpf(8))*1j*_c0*_c1*_c23*_c25*y + (mpmath.mpf(1)/mpmath.mpf(8))*1j*_c0*_c1*_c7*_c8*source + (mpmath.mpf(1)/mpmath.mpf(4))*1j*mpmath.pi*_c1*_c20*_c26*_c27*source*tank_depth + (mpmath.mpf(1)/mpmath.mpf(4))*1j*mpmath.pi*_c1*_c20*_c26*_c27*tank_depth*y + (mpmath.mpf(1)/mpmath.mpf(4))*1j*mpmath.pi*_c1*_c23*_c26*_c28*_c33 + (mpmath.mpf(1)/mpmath.mpf(4))*1j*mpmath.pi*_c1*_c23*_c26*_c28*source*y - _c11*_c12*_c16 - _c14*_c30*_c31*_c33 - _c15*_c29*_c30 - _c16*_c23*_c25 - _c18*_c20*_c22 - _c18*_c7*_c8 - _c29*_c32 - _c31*_c32*source


def direct_yx_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yx, y above the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    return beta*mpmath.sin(_c0)*mpmath.cos(_c0)/(tank_width*viscosity*(-beta + q)*(beta + q))


def direct_yx_above_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(direct_yx_above_stokes)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = beta*position
    _c3 = beta*dq*mpmath.sin(_c2)*mpmath.cos(_c2)/(tank_width*viscosity)
    return -_c3/(_c0*_c1**2) - _c3/(_c0**2*_c1)


def direct_yx_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yx, y above the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    _c1 = mpmath.sin(_c0)*mpmath.cos(_c0)/(tank_width*viscosity)
    out = [mpmath.mpc(0)] * 2
    out[0] = -_c1*beta/((-beta + q)*(beta + q))
    out[1] = (mpmath.mpf(1)/mpmath.mpf(2))*_c1
    return out


def direct_yx_above_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(direct_yx_above_free)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta + q
    _c1 = -beta + q
    _c2 = beta*position
    _c3 = beta*dq*mpmath.sin(_c2)*mpmath.cos(_c2)/(tank_width*viscosity)
    out = [mpmath.mpc(0)] * 2
    out[0] = _c3/(_c0*_c1**2) + _c3/(_c0**2*_c1)
    return out


def direct_yx_above_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yx, y above the source, the steady half-space limit alone: entry m is the coefficient of |y - s|^m exp(-beta |y - s|) (omega unused; its surface image is minus direct_image)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    out = [mpmath.mpc(0)] * 2
    out[1] = -mpmath.mpf(1)/mpmath.mpf(2)*mpmath.sin(_c0)*mpmath.cos(_c0)/(tank_width*viscosity)
    return out


def steady_sum_yx_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yx, y above the source: the steady half-space limit summed over n >= 1 in closed form (omega and n unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = 1/tank_width
    _c1 = 1/viscosity
    _c2 = mpmath.pi*_c0
    _c3 = _c2*y
    _c4 = 2*_c2
    _c5 = 1j*_c4*position
    _c6 = -mpmath.pi*_c0*source + _c5
    _c7 = mpmath.exp(-_c3 - _c6)
    _c8 = 1/(1 - _c7)
    _c9 = -_c3
    _c10 = _c2*source + _c5
    _c11 = mpmath.exp(_c10 + _c9)
    _c12 = 1/(1 - _c11)
    _c13 = (mpmath.mpf(1)/mpmath.mpf(8))*_c0
    _c14 = 1j*_c1
    _c15 = _c14*source
    _c16 = _c13*_c15
    _c17 = _c14*y
    _c18 = _c13*_c17
    _c19 = _c4*tank_depth
    _c20 = mpmath.exp(-_c19 - _c6 - _c9)
    _c21 = 1 - _c20
    _c22 = 1/_c21
    _c23 = mpmath.exp(_c10 - _c19 + _c3)
    _c24 = 1 - _c23
    _c25 = 1/_c24
    _c26 = tank_width**(-2)
    _c27 = _c21**(-2)
    _c28 = _c24**(-2)
    _c29 = _c23*_c28*tank_depth
    _c30 = (mpmath.mpf(1)/mpmath.mpf(4))*mpmath.pi*_c26
    _c31 = _c20*_c27
    _c32 = _c17*_c30
    _c33 = tank_depth**2
    return (mpmath.mpf(1)/mpmath.mpf(8))*1j*_c0*_c1*_c11*_c12*y + (mpmath.mpf(1)/mpmath.mpf(8))*1j*_c0*_c1*_c20*_c22*source + (mpmath.mpf(1)/mpmath.mpf(8))*1j*_c0*_c1*_c23*_c25*y + (mpmath.mpf(1)/mpmath.mpf(8))*1j*_c0*_c1*_c7*_c8*source + (mpmath.mpf(1)/mpmath.mpf(4))*1j*mpmath.pi*_c1*_c20*_c26*_c27*source*tank_depth + (mpmath.mpf(1)/mpmath.mpf(4))*1j*mpmath.pi*_c1*_c20*_c26*_c27*tank_depth*y + (mpmath.mpf(1)/mpmath.mpf(4))*1j*mpmath.pi*_c1*_c23*_c26*_c28*_c33 + (mpmath.mpf(1)/mpmath.mpf(4))*1j*mpmath.pi*_c1*_c23*_c26*_c28*source*y - _c11*_c12*_c16 - _c14*_c30*_c31*_c33 - _c15*_c29*_c30 - _c16*_c23*_c25 - _c18*_c20*_c22 - _c18*_c7*_c8 - _c29*_c32 - _c31*_c32*source


def direct_yx_image(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yx, minus the steady limit's surface image, the same on both sides of the source: entry (k, l) is the coefficient of (H - y)^k (H - s)^l exp(-beta (2 H - y - s)) (omega unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta*position
    _c1 = mpmath.sin(_c0)*mpmath.cos(_c0)/(tank_width*viscosity)
    _c2 = (mpmath.mpf(1)/mpmath.mpf(2))*_c1
    out = mpmath.matrix(2, 2)
    out[0, 1] = _c2
    out[1, 0] = -_c2
    out[1, 1] = _c1*beta
    return out


def direct_yy_below_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yy, y below the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return -beta**2*mpmath.cos(beta*position)**2/(q*tank_width*viscosity*(-beta + q)*(beta + q))


def direct_yy_below_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(direct_yy_below_stokes)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta**2
    _c1 = 1/tank_width
    _c2 = 1/viscosity
    _c3 = beta + q
    _c4 = 1/_c3
    _c5 = mpmath.cos(beta*position)**2
    _c6 = -beta + q
    _c7 = 1/_c6
    _c8 = _c0*_c1*_c2*_c5*dq/q
    return _c0*_c1*_c2*_c4*_c5*_c7*dq/q**2 + _c4*_c8/_c6**2 + _c7*_c8/_c3**2


def direct_yy_below_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yy, y below the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = (mpmath.mpf(1)/mpmath.mpf(2))*mpmath.cos(beta*position)**2/(tank_width*viscosity)
    out = [mpmath.mpc(0)] * 2
    out[0] = -_c0*(-3*beta**2 + q**2)/(beta*(-beta + q)*(beta + q))
    out[1] = -_c0
    return out


def direct_yy_below_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(direct_yy_below_free)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = -beta + q
    _c1 = 1/_c0
    _c2 = 1/beta
    _c3 = 1/tank_width
    _c4 = 1/viscosity
    _c5 = beta + q
    _c6 = mpmath.cos(beta*position)**2
    _c7 = _c2*_c3*_c4*_c6*dq/_c5
    _c8 = -mpmath.mpf(3)/mpmath.mpf(2)*beta**2 + (mpmath.mpf(1)/mpmath.mpf(2))*q**2
    out = [mpmath.mpc(0)] * 2
    out[0] = _c1*_c2*_c3*_c4*_c6*_c8*dq/_c5**2 - _c1*_c7*q + _c7*_c8/_c0**2
    return out


def direct_yy_below_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yy, y below the source, the steady half-space limit alone: entry m is the coefficient of |y - s|^m exp(-beta |y - s|) (omega unused; its surface image is minus direct_image)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = (mpmath.mpf(1)/mpmath.mpf(2))*mpmath.cos(beta*position)**2/(tank_width*viscosity)
    out = [mpmath.mpc(0)] * 2
    out[0] = _c0/beta
    out[1] = _c0
    return out


def steady_sum_yy_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yy, y below the source: the steady half-space limit summed over n >= 1 in closed form (omega and n unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = 1/tank_width
    _c1 = mpmath.pi*_c0
    _c2 = _c1*source
    _c3 = -mpmath.pi*_c0*y
    _c4 = _c2 + _c3
    _c5 = mpmath.exp(-_c4)
    _c6 = 1 - _c5
    _c7 = 1/viscosity
    _c8 = _c7/mpmath.pi
    _c9 = (mpmath.mpf(1)/mpmath.mpf(4))*_c8
    _c10 = _c1*y
    _c11 = 2*_c1
    _c12 = _c11*tank_depth
    _c13 = _c10 - _c12 + _c2
    _c14 = mpmath.exp(_c13)
    _c15 = 1 - _c14
    _c16 = 1j*_c11*position
    _c17 = mpmath.exp(-_c16 - _c4)
    _c18 = 1 - _c17
    _c19 = (mpmath.mpf(1)/mpmath.mpf(8))*_c8
    _c20 = _c16 - _c2
    _c21 = mpmath.exp(_c10 + _c20)
    _c22 = 1 - _c21
    _c23 = mpmath.exp(-_c12 - _c20 - _c3)
    _c24 = 1 - _c23
    _c25 = mpmath.exp(_c13 + _c16)
    _c26 = 1 - _c25
    _c27 = 1/_c6
    _c28 = _c0*_c7
    _c29 = (mpmath.mpf(1)/mpmath.mpf(4))*_c28
    _c30 = _c29*y
    _c31 = 1/_c15
    _c32 = _c14*_c31
    _c33 = _c15**(-2)
    _c34 = (mpmath.mpf(1)/mpmath.mpf(2))*_c14*_c33
    _c35 = tank_width**(-2)
    _c36 = mpmath.pi*_c35*_c7
    _c37 = _c36*source*tank_depth
    _c38 = _c36*y
    _c39 = tank_depth**2
    _c40 = 1/_c18
    _c41 = 1/_c22
    _c42 = (mpmath.mpf(1)/mpmath.mpf(8))*_c28
    _c43 = _c42*y
    _c44 = 1/_c24
    _c45 = _c23*_c44
    _c46 = _c42*source
    _c47 = 1/_c26
    _c48 = _c25*_c47
    _c49 = _c24**(-2)
    _c50 = (mpmath.mpf(1)/mpmath.mpf(4))*_c23*_c49
    _c51 = _c26**(-2)
    _c52 = (mpmath.mpf(1)/mpmath.mpf(4))*_c25*_c51
    _c53 = _c38*tank_depth
    return (mpmath.mpf(1)/mpmath.mpf(2))*_c0*_c14*_c31*_c7*tank_depth + (mpmath.mpf(1)/mpmath.mpf(8))*_c0*_c17*_c40*_c7*source + (mpmath.mpf(1)/mpmath.mpf(8))*_c0*_c21*_c41*_c7*source + (mpmath.mpf(1)/mpmath.mpf(4))*_c0*_c23*_c44*_c7*tank_depth + (mpmath.mpf(1)/mpmath.mpf(4))*_c0*_c25*_c47*_c7*tank_depth + (mpmath.mpf(1)/mpmath.mpf(4))*_c0*_c27*_c5*_c7*source + (mpmath.mpf(1)/mpmath.mpf(2))*mpmath.pi*_c14*_c33*_c35*_c39*_c7 + (mpmath.mpf(1)/mpmath.mpf(2))*mpmath.pi*_c14*_c33*_c35*_c7*source*y - _c17*_c40*_c43 - _c19*mpmath.log(_c18) - _c19*mpmath.log(_c22) - _c19*mpmath.log(_c24) - _c19*mpmath.log(_c26) - _c21*_c41*_c43 + (mpmath.mpf(1)/mpmath.mpf(4))*mpmath.pi*_c23*_c35*_c39*_c49*_c7 + (mpmath.mpf(1)/mpmath.mpf(4))*mpmath.pi*_c23*_c35*_c49*_c7*source*y + (mpmath.mpf(1)/mpmath.mpf(4))*mpmath.pi*_c25*_c35*_c39*_c51*_c7 + (mpmath.mpf(1)/mpmath.mpf(4))*mpmath.pi*_c25*_c35*_c51*_c7*source*y - _c27*_c30*_c5 - _c29*_c32*source - _c30*_c32 - _c34*_c37 - _c34*_c38*tank_depth - _c37*_c50 - _c37*_c52 - _c43*_c45 - _c43*_c48 - _c45*_c46 - _c46*_c48 - _c50*_c53 - _c52*_c53 - _c9*mpmath.log(_c15) - _c9*mpmath.log(_c6)


def direct_yy_above_stokes(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yy, y above the source, the free-space part less its steady half-space limit: the coefficient of exp(-q |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    return -beta**2*mpmath.cos(beta*position)**2/(q*tank_width*viscosity*(-beta + q)*(beta + q))


def direct_yy_above_stokes_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(direct_yy_above_stokes)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = beta**2
    _c1 = 1/tank_width
    _c2 = 1/viscosity
    _c3 = beta + q
    _c4 = 1/_c3
    _c5 = mpmath.cos(beta*position)**2
    _c6 = -beta + q
    _c7 = 1/_c6
    _c8 = _c0*_c1*_c2*_c5*dq/q
    return _c0*_c1*_c2*_c4*_c5*_c7*dq/q**2 + _c4*_c8/_c6**2 + _c7*_c8/_c3**2


def direct_yy_above_free(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yy, y above the source, the free-space part less its steady half-space limit: entry m is the coefficient of |y - s|^m exp(-beta |y - s|)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = (mpmath.mpf(1)/mpmath.mpf(2))*mpmath.cos(beta*position)**2/(tank_width*viscosity)
    out = [mpmath.mpc(0)] * 2
    out[0] = -_c0*(-3*beta**2 + q**2)/(beta*(-beta + q)*(beta + q))
    out[1] = -_c0
    return out


def direct_yy_above_free_domega(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """d(direct_yy_above_free)/d(omega)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = -beta + q
    _c1 = 1/_c0
    _c2 = 1/beta
    _c3 = 1/tank_width
    _c4 = 1/viscosity
    _c5 = beta + q
    _c6 = mpmath.cos(beta*position)**2
    _c7 = _c2*_c3*_c4*_c6*dq/_c5
    _c8 = -mpmath.mpf(3)/mpmath.mpf(2)*beta**2 + (mpmath.mpf(1)/mpmath.mpf(2))*q**2
    out = [mpmath.mpc(0)] * 2
    out[0] = _c1*_c2*_c3*_c4*_c6*_c8*dq/_c5**2 - _c1*_c7*q + _c7*_c8/_c0**2
    return out


def direct_yy_above_steady(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yy, y above the source, the steady half-space limit alone: entry m is the coefficient of |y - s|^m exp(-beta |y - s|) (omega unused; its surface image is minus direct_image)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = (mpmath.mpf(1)/mpmath.mpf(2))*mpmath.cos(beta*position)**2/(tank_width*viscosity)
    out = [mpmath.mpc(0)] * 2
    out[0] = _c0/beta
    out[1] = _c0
    return out


def steady_sum_yy_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yy, y above the source: the steady half-space limit summed over n >= 1 in closed form (omega and n unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = 1/tank_width
    _c1 = mpmath.pi*_c0
    _c2 = _c1*source
    _c3 = _c1*y
    _c4 = -_c3
    _c5 = _c2 + _c4
    _c6 = mpmath.exp(_c5)
    _c7 = 1 - _c6
    _c8 = 1/viscosity
    _c9 = _c8/mpmath.pi
    _c10 = (mpmath.mpf(1)/mpmath.mpf(4))*_c9
    _c11 = 2*_c1
    _c12 = _c11*tank_depth
    _c13 = -_c12 + _c2 + _c3
    _c14 = mpmath.exp(_c13)
    _c15 = 1 - _c14
    _c16 = 1j*_c11*position
    _c17 = -mpmath.pi*_c0*source + _c16
    _c18 = mpmath.exp(-_c17 - _c3)
    _c19 = 1 - _c18
    _c20 = (mpmath.mpf(1)/mpmath.mpf(8))*_c9
    _c21 = mpmath.exp(_c16 + _c5)
    _c22 = 1 - _c21
    _c23 = mpmath.exp(-_c12 - _c17 - _c4)
    _c24 = 1 - _c23
    _c25 = mpmath.exp(_c13 + _c16)
    _c26 = 1 - _c25
    _c27 = _c0*_c8
    _c28 = (mpmath.mpf(1)/mpmath.mpf(4))*_c27
    _c29 = _c28*source
    _c30 = 1/_c7
    _c31 = 1/_c15
    _c32 = _c14*_c31
    _c33 = _c15**(-2)
    _c34 = (mpmath.mpf(1)/mpmath.mpf(2))*_c14*_c33
    _c35 = tank_width**(-2)
    _c36 = mpmath.pi*_c35*_c8
    _c37 = _c36*source*tank_depth
    _c38 = _c36*y
    _c39 = tank_depth**2
    _c40 = (mpmath.mpf(1)/mpmath.mpf(8))*_c27
    _c41 = _c40*source
    _c42 = 1/_c19
    _c43 = 1/_c22
    _c44 = 1/_c24
    _c45 = _c23*_c44
    _c46 = 1/_c26
    _c47 = _c25*_c46
    _c48 = _c40*y
    _c49 = _c24**(-2)
    _c50 = (mpmath.mpf(1)/mpmath.mpf(4))*_c23*_c49
    _c51 = _c26**(-2)
    _c52 = (mpmath.mpf(1)/mpmath.mpf(4))*_c25*_c51
    _c53 = _c38*tank_depth
    return (mpmath.mpf(1)/mpmath.mpf(2))*_c0*_c14*_c31*_c8*tank_depth + (mpmath.mpf(1)/mpmath.mpf(8))*_c0*_c18*_c42*_c8*y + (mpmath.mpf(1)/mpmath.mpf(8))*_c0*_c21*_c43*_c8*y + (mpmath.mpf(1)/mpmath.mpf(4))*_c0*_c23*_c44*_c8*tank_depth + (mpmath.mpf(1)/mpmath.mpf(4))*_c0*_c25*_c46*_c8*tank_depth + (mpmath.mpf(1)/mpmath.mpf(4))*_c0*_c30*_c6*_c8*y - _c10*mpmath.log(_c15) - _c10*mpmath.log(_c7) + (mpmath.mpf(1)/mpmath.mpf(2))*mpmath.pi*_c14*_c33*_c35*_c39*_c8 + (mpmath.mpf(1)/mpmath.mpf(2))*mpmath.pi*_c14*_c33*_c35*_c8*source*y - _c18*_c41*_c42 - _c20*mpmath.log(_c19) - _c20*mpmath.log(_c22) - _c20*mpmath.log(_c24) - _c20*mpmath.log(_c26) - _c21*_c41*_c43 + (mpmath.mpf(1)/mpmath.mpf(4))*mpmath.pi*_c23*_c35*_c39*_c49*_c8 + (mpmath.mpf(1)/mpmath.mpf(4))*mpmath.pi*_c23*_c35*_c49*_c8*source*y + (mpmath.mpf(1)/mpmath.mpf(4))*mpmath.pi*_c25*_c35*_c39*_c51*_c8 + (mpmath.mpf(1)/mpmath.mpf(4))*mpmath.pi*_c25*_c35*_c51*_c8*source*y - _c28*_c32*y - _c29*_c30*_c6 - _c29*_c32 - _c34*_c37 - _c34*_c38*tank_depth - _c37*_c50 - _c37*_c52 - _c41*_c45 - _c41*_c47 - _c45*_c48 - _c47*_c48 - _c50*_c53 - _c52*_c53


def direct_yy_image(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """Block yy, minus the steady limit's surface image, the same on both sides of the source: entry (k, l) is the coefficient of (H - y)^k (H - s)^l exp(-beta (2 H - y - s)) (omega unused)."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    _c0 = mpmath.cos(beta*position)**2/(tank_width*viscosity)
    _c1 = (mpmath.mpf(1)/mpmath.mpf(2))*_c0
    _c2 = -_c1
    out = mpmath.matrix(2, 2)
    out[0, 0] = -_c1/beta
    out[0, 1] = _c2
    out[1, 0] = _c2
    out[1, 1] = -_c0*beta
    return out


def field_basis_x(omega, n, y, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """(2/L) A_x of the reflection basis at height y, without the observation point's weight."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    _c0 = 2/tank_width
    _c1 = -tank_depth + y
    _c2 = _c0*q/beta
    out = [mpmath.mpc(0)] * 4
    out[0] = _c0*mpmath.exp(-beta*y)
    out[1] = -_c0*mpmath.exp(_c1*beta)
    out[2] = _c2*mpmath.exp(-q*y)
    out[3] = -_c2*mpmath.exp(_c1*q)
    return out


def field_basis_y(omega, n, y, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """(2/L) A_y of the reflection basis at height y, without the observation point's weight."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    _c0 = 2/tank_width
    _c1 = -tank_depth + y
    out = [mpmath.mpc(0)] * 4
    out[0] = _c0*mpmath.exp(-beta*y)
    out[1] = _c0*mpmath.exp(_c1*beta)
    out[2] = _c0*mpmath.exp(-q*y)
    out[3] = _c0*mpmath.exp(_c1*q)
    return out


def field_xx_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The x-velocity amplitude at height y below a unit force along x at height source: the free-space part, without the observation point's weight."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = -source + y
    _c1 = 1/tank_width
    _c2 = 1/viscosity
    _c3 = 1/(beta + q)
    _c4 = 1/(-beta + q)
    _c5 = mpmath.sin(beta*position)
    return -_c1*_c2*_c3*_c4*_c5*beta*mpmath.exp(_c0*beta) + _c1*_c2*_c3*_c4*_c5*q*mpmath.exp(_c0*q)


def field_xx_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The x-velocity amplitude at height y above a unit force along x at height source: the free-space part, without the observation point's weight."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = -source + y
    _c1 = 1/tank_width
    _c2 = 1/viscosity
    _c3 = 1/(beta + q)
    _c4 = 1/(-beta + q)
    _c5 = mpmath.sin(beta*position)
    return -_c1*_c2*_c3*_c4*_c5*beta*mpmath.exp(-_c0*beta) + _c1*_c2*_c3*_c4*_c5*q*mpmath.exp(-_c0*q)


def field_xy_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The x-velocity amplitude at height y below a unit force along y at height source: the free-space part, without the observation point's weight."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = -source + y
    _c1 = 1/tank_width
    _c2 = 1/viscosity
    _c3 = 1/(beta + q)
    _c4 = 1/(-beta + q)
    _c5 = mpmath.cos(beta*position)
    return -_c1*_c2*_c3*_c4*_c5*beta*mpmath.exp(_c0*beta) + _c1*_c2*_c3*_c4*_c5*beta*mpmath.exp(_c0*q)


def field_xy_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The x-velocity amplitude at height y above a unit force along y at height source: the free-space part, without the observation point's weight."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = -source + y
    _c1 = 1/tank_width
    _c2 = 1/viscosity
    _c3 = 1/(beta + q)
    _c4 = 1/(-beta + q)
    _c5 = mpmath.cos(beta*position)
    return -_c1*_c2*_c3*_c4*_c5*beta*mpmath.exp(-_c0*q) + _c1*_c2*_c3*_c4*_c5*beta*mpmath.exp(-_c0*beta)


def field_yx_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The y-velocity amplitude at height y below a unit force along x at height source: the free-space part, without the observation point's weight."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = -source + y
    _c1 = beta*mpmath.sin(beta*position)/(tank_width*viscosity*(-beta + q)*(beta + q))
    return _c1*mpmath.exp(_c0*beta) - _c1*mpmath.exp(_c0*q)


def field_yx_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The y-velocity amplitude at height y above a unit force along x at height source: the free-space part, without the observation point's weight."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = -source + y
    _c1 = beta*mpmath.sin(beta*position)/(tank_width*viscosity*(-beta + q)*(beta + q))
    return _c1*mpmath.exp(-_c0*q) - _c1*mpmath.exp(-_c0*beta)


def field_yy_below(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The y-velocity amplitude at height y below a unit force along y at height source: the free-space part, without the observation point's weight."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = 1/tank_width
    _c1 = 1/viscosity
    _c2 = mpmath.cos(beta*position)
    _c3 = 1/(beta + q)
    _c4 = 1/(-beta + q)
    _c5 = -source + y
    return -_c0*_c1*_c2*_c3*_c4*beta**2*mpmath.exp(_c5*q)/q + _c0*_c1*_c2*_c3*_c4*beta*mpmath.exp(_c5*beta)


def field_yy_above(omega, n, y, source, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, *, prepared=None):
    """The y-velocity amplitude at height y above a unit force along y at height source: the free-space part, without the observation point's weight."""
    if prepared is None:
        prepared = prepare(omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width)
    (omega, n, E, rho_beam, width, thickness, length, rho_fluid, viscosity, immersion, tank_width, tank_depth, position, load_width, beta, nu, EI, mass, Omega, q, dOmega, dq) = prepared
    y = mpmath.mpf(y)
    source = mpmath.mpf(source)
    _c0 = 1/tank_width
    _c1 = 1/viscosity
    _c2 = mpmath.cos(beta*position)
    _c3 = 1/(beta + q)
    _c4 = 1/(-beta + q)
    _c5 = -source + y
    return -_c0*_c1*_c2*_c3*_c4*beta**2*mpmath.exp(-_c5*q)/q + _c0*_c1*_c2*_c3*_c4*beta*mpmath.exp(-_c5*beta)
