"""The 3-D plate model's kernel, derived: the tank's Green's function of one horizontal wavevector.

The plate (the beam's wetted part, x = position, tip <= y <= H, a width across z) sits in a
tank with slip side walls in x (0, L) and in z (0, W): every field is a double series with
alpha_n = n pi/L and gamma_m = m pi/W (the 2-D model's (6) and (17) in both directions),

    vx = sin(alpha x) cos(gamma z) A(y),  vz = cos(alpha x) sin(gamma z) B(y),
    vy = cos(alpha x) cos(gamma z) C(y),  p = cos(alpha x) cos(gamma z) P(y).

With k = sqrt(alpha^2 + gamma^2), resolve the horizontal amplitudes along and across the
wavevector: U = (alpha A + gamma B)/k, V = (gamma A - alpha B)/k (:func:`resolved`).

- (U, C, P) obey the 2-D model's one-index equations and conditions with beta = k
  (beamgen.derive.tank_green): continuity k U + C' = 0, the same momentum equations, no slip at
  the bottom, sigma_xy's and sigma_yy's surface conditions. So U's response to a force along the
  wavevector is the 2-D kernel's xx term at beta = k, without its x-weights: :func:`poloidal`.
- V obeys a scalar equation of its own, eta (V'' - q^2 V) = -f (q^2 = k^2 + j omega/nu), with
  V(0) = 0 (no slip) and V'(H) = 0 (the surface's two shear stresses): :func:`toroidal`, a 2x2
  reflection system.

A force density f_x(y, z) on the plate gives A = (alpha/k)^2 U_1 + (gamma/k)^2 V_1 per unit of the
force's (n, m) amplitude, U_1 and V_1 the two responses; f_z (cos sin) puts gamma/k of itself along
the wavevector and -alpha/k across it; f_y (cos cos) is the 2-D model's vertical force at beta = k,
poloidal alone. beamgen.plate.operator weights and sums the blocks (:data:`POLOIDAL_BLOCKS`).
:func:`momentum_residuals` checks the resolution against the 3-D equations (tested).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import sympy as sp

from . import symbols as s
from . import tank_green as g

alpha, gamma = sp.symbols("alpha gamma", positive=True)
z = sp.Symbol("z", real=True)
A, B, C, P = (sp.Function(name)(g.y) for name in ("A", "B", "C", "P"))
k = g.beta  # the horizontal wavenumber takes the 2-D model's beta: the generated module's input


@dataclass(frozen=True)
class Residuals:
    """The 3-D Stokes equations' residuals for the double-series ansatz, per unit of each
    trigonometric factor (free of x and z), and the surface's stresses."""

    x_momentum: sp.Expr
    z_momentum: sp.Expr
    y_momentum: sp.Expr
    continuity: sp.Expr
    shear_x: sp.Expr  # sigma_xy at y, per sin(alpha x) cos(gamma z) and eta
    shear_z: sp.Expr  # sigma_zy at y, per cos(alpha x) sin(gamma z) and eta
    normal: sp.Expr  # sigma_yy per cos cos


def momentum_residuals(fx: sp.Expr = sp.Integer(0), fz: sp.Expr = sp.Integer(0),
                       fy: sp.Expr = sp.Integer(0)) -> Residuals:
    """rho j omega v - (eta lap v - grad p + f) and div v for the ansatz of the module docstring,
    with a force (fx sin cos, fy cos cos, fz cos sin) per unit volume, divided by the trigonometric factors:
    eta k^2 v is rho j omega v, as in tank_green (k^2 there is j omega/nu = q^2 - beta^2)."""
    x, eta, q = s.x, g.eta, g.q
    stokes = q**2 - alpha**2 - gamma**2  # j omega/nu
    sx, cx, sz, cz = sp.sin(alpha * x), sp.cos(alpha * x), sp.sin(gamma * z), sp.cos(gamma * z)
    vx, vy, vz, p = sx * cz * A, cx * cz * C, cx * sz * B, cx * cz * P

    def lap(f: sp.Expr) -> sp.Expr:
        return sp.diff(f, x, 2) + sp.diff(f, g.y, 2) + sp.diff(f, z, 2)

    rx = eta * stokes * vx - eta * lap(vx) + sp.diff(p, x) - fx * sx * cz
    rz = eta * stokes * vz - eta * lap(vz) + sp.diff(p, z) - fz * cx * sz
    ry = eta * stokes * vy - eta * lap(vy) + sp.diff(p, g.y) - fy * cx * cz
    div = sp.diff(vx, x) + sp.diff(vy, g.y) + sp.diff(vz, z)
    return Residuals(sp.simplify(rx / (sx * cz)), sp.simplify(rz / (cx * sz)), sp.simplify(ry / (cx * cz)),
                     sp.simplify(div / (cx * cz)),
                     sp.simplify((sp.diff(vx, g.y) + sp.diff(vy, x)) / (sx * cz)),
                     sp.simplify((sp.diff(vz, g.y) + sp.diff(vy, z)) / (cx * sz)),
                     sp.simplify((-p + 2 * eta * sp.diff(vy, g.y)) / (cx * cz)))


def resolved(U: sp.Expr, V: sp.Expr) -> dict[sp.Expr, sp.Expr]:
    """A and B from the amplitudes along (U) and across (V) the horizontal wavevector:
    A = (alpha U + gamma V)/k, B = (gamma U - alpha V)/k, k = sqrt(alpha^2 + gamma^2)."""
    wavenumber = sp.sqrt(alpha**2 + gamma**2)
    return {A: (alpha * U + gamma * V) / wavenumber, B: (gamma * U - alpha * V) / wavenumber}


# The toroidal problem: eta (V'' - q^2 V) = -delta(y - s), V(0) = 0, V'(H) = 0.
TOROIDAL_BASIS = g.BASIS[2:]  # exp(-q y), exp(-q (H - y))


def toroidal_operator(f: sp.Expr) -> sp.Expr:
    """eta (f'' - q^2 f): minus the force that drives a toroidal amplitude f."""
    return g.eta * (sp.diff(f, g.y, 2) - g.q**2 * f)


def toroidal_conditions(f: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """No slip at the bottom, f(0) = 0; both surface shear stresses zero, f'(H) = 0."""
    return f.subs(g.y, 0), sp.diff(f, g.y).subs(g.y, g.H)


def toroidal_free_side(sign: int, wavenumber: sp.Expr = g.q) -> sp.Expr:
    """The free-space part on one side of the source (sign as in tank_green.free_space_side),
    exp(-q |y - s|)/(2 eta q); at ``wavenumber`` k, the steady one."""
    return sp.exp(-wavenumber * sign * (g.y - g.source)) / (2 * g.eta * wavenumber)


@dataclass(frozen=True)
class ToroidalSystem:
    """M c = r for the reflections c1 exp(-q y) + c2 exp(-q (H - y)): the bottom's condition
    (y < s) and the surface's (y > s) on them equal minus those on the free-space part."""

    matrix: sp.Matrix
    rhs: sp.Matrix


@cache
def toroidal_system() -> ToroidalSystem:
    rows = [[sp.simplify(entry) for entry in condition] for condition in
            zip(*(toroidal_conditions(b) for b in TOROIDAL_BASIS))]
    below, above = toroidal_conditions(toroidal_free_side(-1)), toroidal_conditions(toroidal_free_side(1))
    rhs = [-below[0], -above[1]]
    return ToroidalSystem(sp.Matrix(rows), sp.Matrix([sp.powsimp(sp.expand(r)) for r in rhs]))


@cache
def toroidal_half_system() -> ToroidalSystem:
    """:func:`toroidal_system` for a half-space under the surface, no bottom: exp(-q y) grows
    without bound below, so its coefficient vanishes; the surface's condition is the tank's."""
    full = toroidal_system()
    return ToroidalSystem(sp.Matrix([[1, 0], full.matrix.tolist()[1]]), sp.Matrix([0, full.rhs[1]]))


def toroidal(coefficients: tuple[sp.Expr, sp.Expr]) -> tuple[sp.Expr, sp.Expr]:
    """The toroidal Green's function below and above the source, given the reflections."""
    reflected = sum(c * b for c, b in zip(coefficients, TOROIDAL_BASIS))
    return toroidal_free_side(-1) + reflected, toroidal_free_side(1) + reflected


@cache
def toroidal_steady() -> tuple[sp.Expr, sp.Expr]:
    """The large-k limit on the wetted plate: the steady (q = k) free-space part and its image
    in the traction-free surface, which keeps f'(H) = 0: the bottom's reflection decays like
    exp(-k (y + s)) and drops out, as in tank_green.steady_half_space."""
    a = sp.Symbol("a")
    image = a * sp.exp(-k * (g.H - g.y))
    solution = sp.solve(toroidal_conditions(toroidal_free_side(1, k) + image)[1], a)[0]
    image = image.subs(a, sp.simplify(solution))
    return toroidal_free_side(-1, k) + image, toroidal_free_side(1, k) + image


def poloidal(a: str, b: str, gamma_: sp.Expr) -> sp.Expr:
    """The poloidal velocity a (x: U along the wavevector, y: C vertical) of a unit force b (x:
    along the wavevector, y: vertical), from the 2-D model's Gamma at beta = k: the block ab of
    tank_green without its x-weights."""
    return g._velocity(a, g._force(b, gamma_))


def _separated(expr: sp.Expr, sign: int) -> g.Separated:
    return g.separate(g.bounded(expr), sign)


POLOIDAL_BLOCKS = tuple(a + b for a in g.COMPONENTS for b in g.COMPONENTS)  # velocity a of a force b
# the functions of the ball twin (generated/plate_green_arb.py): those whose values the plate's
# T takes at each omega (beamgen.plate.precise)
CHECKED = (*(f"{system}_matrix" for system in ("poloidal", "poloidal_half", "toroidal", "toroidal_half")),
           *(f"poloidal_{kind}_{c}" for kind in ("source", "half_source", "row") for c in g.COMPONENTS),
           *(f"poloidal_{block}_{side}_{part}" for block in POLOIDAL_BLOCKS for side in g.SIDES.values()
             for part in ("stokes", "free")),
           "toroidal_source", "toroidal_half_source", "toroidal_stokes")


@cache
def kernel_functions() -> tuple[g.KernelFunction, ...]:
    """What beamgen.plate.operator needs for each wavevector, as coefficients of (omega, k)
    times known exponentials (tank_green's forms, integrated by the product rules): the
    poloidal reflection system (tank_green's M, unweighted sources and rows), each poloidal
    block's free-space part whole (its exp(-q |y - s|) and |y - s|^m exp(-k |y - s|)
    coefficients) and its steady half-space limit (for the series' tail), and the same for
    the toroidal part."""
    out = []
    for system, prefix, what in ((g.reflection_system(), "poloidal", "tank_green's reflection system"),
                                 (g.half_space_system(), "poloidal_half", "the half-space's (no bottom)")):
        out.append(g.KernelFunction(f"{prefix}_matrix", f"M (4x4): {what} at beta = k.", system.matrix, ()))
        for b in g.COMPONENTS:
            out.append(g.KernelFunction(f"{prefix}_source_{b}", f"S (4x4): minus the free-space part's conditions "
                                        f"for a unit force {'along the wavevector' if b == 'x' else 'along y'} at "
                                        f"height source is S @ BASIS(source); {what}.",
                                        sp.Matrix([g.exponential_coefficients(g.bounded(g._force(b, r)), g.source)
                                                   for r in system.rhs]), ()))
    for a in g.COMPONENTS:
        out.append(g.KernelFunction(f"poloidal_row_{a}", f"The {'along-wavevector' if a == 'x' else 'vertical'} "
                                    "velocity of the reflection basis is this times BASIS(y).",
                                    sp.Matrix([g.exponential_coefficients(
                                        sum(g.bounded(g._velocity(a, e)) for e in g.BASIS), g.y)]), ()))
    steady = g.steady_half_space()
    for block in POLOIDAL_BLOCKS:
        for sign, side in g.SIDES.items():
            whole = _separated(poloidal(*block, g.free_space_side(sign)), sign)
            limit = _separated(poloidal(*block, steady[(sign + 1) // 2]), sign)
            about = f"Poloidal block {block}, y {side} the source"
            out += [g.KernelFunction(f"poloidal_{block}_{side}_stokes", f"{about}: the coefficient of exp(-q |y - s|).",
                                     whole.stokes, ()),
                    g.KernelFunction(f"poloidal_{block}_{side}_free", f"{about}: entry m is the coefficient of "
                                     "|y - s|^m exp(-k |y - s|).", sp.Matrix([whole.free]), ()),
                    g.KernelFunction(f"poloidal_{block}_{side}_steady", f"{about}, the steady half-space limit: "
                                     "entry m is the coefficient of |y - s|^m exp(-k |y - s|) (omega unused).",
                                     sp.Matrix([limit.free]), (), derivative=False)]
            if sign == 1:
                out.append(g.KernelFunction(f"poloidal_{block}_image", f"Poloidal block {block}'s steady limit's "
                                            "surface image: entry (i, j) is the coefficient of (H - y)^i (H - s)^j "
                                            "exp(-k (2 H - y - s)) (omega unused).", limit.image, (),
                                            derivative=False))
    for torus, prefix, what in ((toroidal_system(), "toroidal", "singular at the tank's toroidal modes"),
                                (toroidal_half_system(), "toroidal_half", "the half-space's (no bottom)")):
        out += [g.KernelFunction(f"{prefix}_matrix", f"M (2x2): the toroidal conditions on exp(-q y), "
                                 f"exp(-q (H - y)); {what}.", torus.matrix, ()),
                g.KernelFunction(f"{prefix}_source", "S (2x4): minus the free-space part's conditions for a unit "
                                 "force at height source is S @ BASIS(source) (only the q-exponentials enter); "
                                 f"{what}.",
                                 sp.Matrix([g.exponential_coefficients(g.bounded(r), g.source) for r in torus.rhs]),
                                 ())]
    out += [g.KernelFunction("toroidal_stokes", "The toroidal free-space part: the coefficient of exp(-q |y - s|).",
                             _separated(toroidal_free_side(1), 1).stokes, ())]
    limit = _separated(toroidal_steady()[1], 1)
    out += [g.KernelFunction("toroidal_steady", "The toroidal steady limit: entry m is the coefficient of "
                             "|y - s|^m exp(-k |y - s|) (omega unused).", sp.Matrix([limit.free]), (),
                             derivative=False),
            g.KernelFunction("toroidal_image", "The toroidal steady limit's surface image: entry (i, j) is the "
                             "coefficient of (H - y)^i (H - s)^j exp(-k (2 H - y - s)) (omega unused).",
                             limit.image, (), derivative=False)]
    return tuple(out) + field_functions()


def field_functions() -> tuple[g.KernelFunction, ...]:
    """The velocity amplitudes of one wavevector at any height y (beamgen.plate.flow), as
    tank_green.field_functions without weights: the poloidal U (x) and C (y) of a unit force
    along the wavevector (x) or along y at height source (block ab: velocity a, force b), and
    the toroidal V of a unit force across it; each the free-space part on either side of the
    source, and the reflection basis at y (its coefficients are the kernel's, M^-1 S). Only mode
    fields need these: no omega-derivative."""
    out = [g.KernelFunction(f"poloidal_field_basis_{a}", f"The poloidal {'U' if a == 'x' else 'C'} of the "
                            "reflection basis at height y.", sp.Matrix([[g.bounded(g._velocity(a, e))
                                                                          for e in g.BASIS]]), (g.y,),
                            derivative=False) for a in g.COMPONENTS]
    out.append(g.KernelFunction("toroidal_field_basis", "The toroidal V of its reflection basis at height y.",
                                sp.Matrix([TOROIDAL_BASIS]), (g.y,), derivative=False))
    for sign, side in g.SIDES.items():
        out += [g.KernelFunction(f"poloidal_field_{a}{b}_{side}", f"The poloidal {'U' if a == 'x' else 'C'} at "
                                 f"height y {side} a unit force {'along the wavevector' if b == 'x' else 'along y'} "
                                 "at height source: the free-space part.",
                                 g.bounded(poloidal(a, b, g.free_space_side(sign))), (g.y, g.source),
                                 derivative=False) for a in g.COMPONENTS for b in g.COMPONENTS]
        out.append(g.KernelFunction(f"toroidal_field_{side}", f"The toroidal V at height y {side} a unit force "
                                    "across the wavevector at height source: the free-space part.",
                                    toroidal_free_side(sign), (g.y, g.source), derivative=False))
    return tuple(out)
