"""The coupled tank model's kernel, derived: the tank's Green's function of one index n.

The coupled model (no slip on both faces of the beam, every wavenumber coupled) loads the
fluid with the force density F(y) = (F_x, F_y) that the beam exerts along its wetted
segment, x = position, tip <= y <= H. With slip side walls (6) every field is a series in
x with beta = n pi/L (17): vx = sin(beta x) X(y), vy = cos(beta x) Y(y),
p = cos(beta x) P(y), and a force (a sin(beta x), b cos(beta x)) per unit volume.

For one n, the unsteady Stokes equations (exp(+j omega t), k^2 = j omega/nu, q^2 = beta^2 + k^2,
as in (17) with the paper's delta = j q) are

    x-momentum   eta k^2 X = eta (X'' - beta^2 X) + beta P + a
    y-momentum   eta k^2 Y = eta (Y'' - beta^2 Y) - P' + b
    continuity   beta X + Y' = 0,

so that X = -Y'/beta and, away from x-forces, P = eta (Y''' - q^2 Y')/beta^2 (x-momentum);
then y-momentum reads (eta/beta^2) L Y = b with L = (D^2 - beta^2)(D^2 - q^2), and an x-force
enters as L Y = beta a'/eta. :func:`equations` derives these from the momentum equations.

Gamma(y, s) solves L Gamma = delta(y - s) with the tank's conditions (:func:`conditions`):
no slip at the bottom (7), Gamma(0) = Gamma'(0) = 0; the traction-free surface (8),
sigma_xy = 0: Gamma'' + beta^2 Gamma = 0 and sigma_yy = 0: Gamma''' - (q^2 + 2 beta^2) Gamma' = 0
at y = H. Then a vertical point force at s gives Y = (beta^2/eta) Gamma, a horizontal one
Y = -(beta/eta) dGamma/ds, and X = -Y'/beta in both cases (:func:`responses`).

Gamma is the free-space part G0(y - s), the solution of L G0 = delta on the whole line that
decays away from s, plus the bottom and surface reflections: a combination of the four
homogeneous solutions in a scaled basis that stays bounded for Re q >= 0,
exp(-beta y), exp(-beta (H - y)), exp(-q y), exp(-q (H - y)), whose coefficients solve the
4x4 system of the conditions (:func:`reflection_system`). That 4x4 is singular exactly at the
modes of the tank with no beam (its determinant against beamgen.derive.rigid_tank's is
checked in tests/test_tank_green.py): those are the poles of Gamma.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import sympy as sp

from . import symbols as s

H = s.tank_depth
beta, q, y = s.beta, s.q, s.y
source = sp.Symbol("source", positive=True)  # s, the height of the point force
eta = s.viscosity
k2 = q**2 - beta**2  # j omega/nu
Y = sp.Function("Y")


def operator(f: sp.Expr, v: sp.Symbol = y) -> sp.Expr:
    """L f = (D^2 - beta^2)(D^2 - q^2) f."""
    g = sp.diff(f, v, 2) - q**2 * f
    return sp.diff(g, v, 2) - beta**2 * g


@dataclass(frozen=True)
class Equations:
    """The one-index equations for the vertical amplitude Y(y), from the momentum equations."""

    X: sp.Expr  # from continuity
    P: sp.Expr  # from x-momentum, without x-force
    y_momentum: sp.Expr  # eta k^2 Y - eta (Y'' - beta^2 Y) + P' = b: its left side
    shear: sp.Expr  # sigma_xy/(eta sin(beta x)) at any y
    normal: sp.Expr  # sigma_yy/cos(beta x) at any y


@cache
def equations() -> Equations:
    """X, P and the stresses of the surface in terms of Y; y-momentum's left side."""
    Yf = Y(y)
    X = -sp.diff(Yf, y) / beta
    # x-momentum without force: beta P = eta k^2 X - eta (X'' - beta^2 X)
    P = sp.expand((eta * k2 * X - eta * (sp.diff(X, y, 2) - beta**2 * X)) / beta)
    y_momentum = sp.expand(eta * k2 * Yf - eta * (sp.diff(Yf, y, 2) - beta**2 * Yf) + sp.diff(P, y))
    # (13): sigma_xy = eta (d vx/dy + d vy/dx), sigma_yy = -p + 2 eta d vy/dy
    shear = sp.expand(sp.diff(X, y) - beta * Yf)
    normal = sp.expand(-P + 2 * eta * sp.diff(Yf, y))
    return Equations(X, P, y_momentum, shear, normal)


def conditions(f: sp.Expr) -> tuple[sp.Expr, ...]:
    """The four conditions on a function f(y) standing for Y: vy = 0 and vx = 0 at y = 0,
    sigma_xy = 0 and sigma_yy = 0 at y = H (the latter two scaled to Gamma'' + beta^2 Gamma
    and Gamma''' - (q^2 + 2 beta^2) Gamma')."""
    e = equations()

    def on(expr: sp.Expr) -> sp.Expr:
        return expr.subs(Y(y), f).doit()

    return (f.subs(y, 0), sp.diff(f, y).subs(y, 0),
            sp.expand(-beta * on(e.shear)).subs(y, H), sp.expand(-beta**2 / eta * on(e.normal)).subs(y, H))


def free_space_side(sign: int) -> sp.Expr:
    """G0(y - s) on one side of the source, y > s (sign 1) or y < s (sign -1): L G0 = delta,
    decaying for Re q > 0; the difference of the second-order Green's functions
    -exp(-a |y - s|)/(2a), a = beta, q, over q^2 - beta^2 (partial fractions of L)."""
    distance = sign * (y - source)
    return (sp.exp(-beta * distance) / (2 * beta) - sp.exp(-q * distance) / (2 * q)) / k2


BASIS = (sp.exp(-beta * y), sp.exp(-beta * (H - y)), sp.exp(-q * y), sp.exp(-q * (H - y)))
COEFFICIENTS = sp.symbols("c1:5")


@dataclass(frozen=True)
class ReflectionSystem:
    """M c = r: the conditions on sum c_i BASIS_i equal minus those on G0 (bottom: y < s,
    surface: y > s)."""

    matrix: sp.Matrix
    rhs: sp.Matrix


@cache
def reflection_system() -> ReflectionSystem:
    rows = [[sp.simplify(entry) for entry in condition] for condition in zip(*(conditions(b) for b in BASIS))]
    below, above = conditions(free_space_side(-1)), conditions(free_space_side(1))
    rhs = [-below[0], -below[1], -above[2], -above[3]]
    return ReflectionSystem(sp.Matrix(rows), sp.Matrix([sp.powsimp(sp.expand(r)) for r in rhs]))


@cache
def half_space_system() -> ReflectionSystem:
    """:func:`reflection_system` for a half-space under the traction-free surface, no bottom:
    exp(-beta y) and exp(-q y) grow without bound as y -> -inf, so their coefficients vanish (the
    first two rows); the surface's two conditions are the tank's."""
    full = reflection_system()
    rows = [[1, 0, 0, 0], [0, 0, 1, 0], *full.matrix.tolist()[2:]]
    return ReflectionSystem(sp.Matrix(rows), sp.Matrix([0, 0, *full.rhs[2:]]))


def green(coefficients: tuple[sp.Expr, ...] = COEFFICIENTS) -> tuple[sp.Expr, sp.Expr]:
    """Gamma below and above the source, given the reflection coefficients."""
    reflected = sum(c * b for c, b in zip(coefficients, BASIS))
    return free_space_side(-1) + reflected, free_space_side(1) + reflected


@dataclass(frozen=True)
class Responses:
    """Velocity amplitudes (X, Y) at y of a unit point force at s, of index n, from Gamma(y, s)."""

    vertical: tuple[sp.Expr, sp.Expr]  # force (0, 1): Y = beta^2 Gamma/eta, X = -Y'/beta
    horizontal: tuple[sp.Expr, sp.Expr]  # force (1, 0): Y = -beta dGamma/ds/eta, X = -Y'/beta


def responses(gamma: sp.Expr) -> Responses:
    Yv = beta**2 * gamma / eta
    Yh = -beta * sp.diff(gamma, source) / eta
    return Responses((-sp.diff(Yv, y) / beta, Yv), (-sp.diff(Yh, y) / beta, Yh))


# The large-index limit, for the Kummer subtraction of the series over n. As beta -> inf at fixed
# k, q -> beta and Gamma tends to the steady (k = 0) Green's function of the half space below the
# surface: the bottom's reflections decay like exp(-beta (y + s)) <= exp(-2 beta tip), so they
# drop out of the limit on the wetted segment; what remains is the steady free-space part and
# its image in the traction-free surface.


def steady_free_space_side(sign: int) -> sp.Expr:
    """G_s on one side of the source (sign as in :func:`free_space_side`): the k -> 0 limit of
    G0, (1 + beta |r|) exp(-beta |r|)/(4 beta^3), which solves (D^2 - beta^2)^2 G_s = delta."""
    distance = sign * (y - source)
    return (1 + beta * distance) * sp.exp(-beta * distance) / (4 * beta**3)


@cache
def steady_half_space() -> tuple[sp.Expr, sp.Expr]:
    """Gamma_s below and above the source: G_s plus its surface image
    (A + B beta (H - y)) exp(-beta (H - y)), A and B from sigma_xy = sigma_yy = 0 at y = H
    with q = beta."""
    A, B = sp.symbols("A B")
    image = (A + B * beta * (H - y)) * sp.exp(-beta * (H - y))
    rows = [c.subs(q, beta) for c in conditions(steady_free_space_side(1) + image)[2:]]
    solution = sp.solve(rows, [A, B], dict=True)[0]
    image = image.subs({A: sp.simplify(solution[A]), B: sp.simplify(solution[B])})
    return steady_free_space_side(-1) + image, steady_free_space_side(1) + image


# The x-weights of the four kernel blocks (velocity a from force b: "ab"), from the series of
# a point force at x = position: F_x delta(x - x0) = sum (2/L) sin(beta x0) sin(beta x) F_x, and
# F_y likewise with cos (n >= 1; n = 0 carries no velocity).
x0 = s.position
L = s.tank_width


def block_weights() -> dict[str, sp.Expr]:
    sin0, cos0 = sp.sin(beta * x0), sp.cos(beta * x0)
    return {"xx": 2 * sin0**2 / L, "xy": 2 * sin0 * cos0 / L, "yx": 2 * sin0 * cos0 / L, "yy": 2 * cos0**2 / L}


def block_terms(gamma: sp.Expr) -> dict[str, sp.Expr]:
    """The n-th term of each kernel block for Gamma = ``gamma`` (one side of the source)."""
    r = responses(gamma)
    velocity = {"xx": r.horizontal[0], "yx": r.horizontal[1], "xy": r.vertical[0], "yy": r.vertical[1]}
    weights = block_weights()
    return {block: weights[block] * velocity[block] for block in velocity}


index = sp.Symbol("index", positive=True, integer=True)  # n, in the sums


def _polylog_sum(term: sp.Expr) -> sp.Expr:
    """sum over n >= 1 of ``term``, a sum of c n^p exp(-n theta) with p in {-1, 0, 1, 2}:
    c Li_{-p}(w), w = exp(-theta): -log(1 - w), w/(1 - w), w/(1 - w)^2, w (1 + w)/(1 - w)^3."""
    closed = {-1: lambda w: -sp.log(1 - w), 0: lambda w: w / (1 - w), 1: lambda w: w / (1 - w) ** 2,
              2: lambda w: w * (1 + w) / (1 - w) ** 3}
    total = sp.Integer(0)
    for piece in sp.Add.make_args(sp.expand(sp.powsimp(sp.expand(term), combine="exp"))):
        exponent = sum((sp.log(f).expand(force=True) if isinstance(f, sp.exp) else 0)
                       for f in sp.Mul.make_args(piece))
        coefficient = sp.powsimp(piece * sp.exp(-exponent))
        rate = -sp.diff(exponent, index)
        if sp.expand(exponent + rate * index) != 0:
            raise ValueError(f"exponent {exponent} is not linear in n")
        powers = [f.exp if f.is_Pow and f.base == index else (1 if f == index else 0)
                  for f in sp.Mul.make_args(coefficient)]
        power = sum(powers)
        c = coefficient / index**power
        if c.has(index):
            raise ValueError(f"coefficient {coefficient} is not c n^p")
        total += c * closed[int(power)](sp.exp(-rate))
    return total


@cache
def asymptotic_sums() -> dict[tuple[str, int], tuple[sp.Expr, sp.Expr]]:
    """For each block and side of the source (-1: y < s, 1: y > s): the large-n term of the
    series (Gamma_s in place of Gamma, beta = n pi/L) and its sum over n >= 1 in closed form."""
    out = {}
    for sign, gamma in zip((-1, 1), steady_half_space()):
        for block, term in block_terms(gamma).items():
            term_n = sp.expand(term.subs(beta, index * sp.pi / L).rewrite(sp.exp))
            out[(block, sign)] = (term_n, _polylog_sum(term_n))
    return out


# What the generator emits (beamgen.codegen.regenerate.tank_green_spec). The block "ab" of index n
# is (2/L) w_a w_b A_a B_b Gamma with w_x = sin(beta x0), w_y = cos(beta x0) (block_weights),
# A_x f = -f_y/beta, A_y f = f (the velocity component from Y, :func:`responses`) and
# B_x f = -beta f_s/eta, B_y f = beta^2 f/eta (the force component). Gamma's reflected part is
# sum_i A_a(BASIS_i) c_i with M c = rhs: the weights w_a (2/L) go with the basis row and w_b with
# the right-hand side, so that row . M^-1 rhs is the block's reflected part, weights included.
COMPONENTS = ("x", "y")
SIDES = {-1: "below", 1: "above"}


def _weight(component: str) -> sp.Expr:
    return sp.sin(beta * x0) if component == "x" else sp.cos(beta * x0)


def _velocity(component: str, f: sp.Expr) -> sp.Expr:
    return -sp.diff(f, y) / beta if component == "x" else f


def _force(component: str, f: sp.Expr) -> sp.Expr:
    return -beta * sp.diff(f, source) / eta if component == "x" else beta**2 * f / eta


def bounded(expr: sp.Expr) -> sp.Expr:
    """``expr`` as a sum of c exp(E), one exponential per term with its exponent combined and
    equal exponents collected: exp(q s)/exp(q H) becomes exp(q (s - H)). Each exponent is then
    <= 0 in real part for 0 <= y, s <= H, where the quotient form overflows once q H > 709."""
    groups: dict[sp.Expr, sp.Expr] = {}
    for term in sp.Add.make_args(sp.expand(expr)):
        exponent, rest = sp.Integer(0), sp.Integer(1)
        for factor in sp.Mul.make_args(sp.powsimp(sp.factor(term), combine="exp")):
            if isinstance(factor, sp.exp):
                exponent += factor.args[0]
            elif factor.is_Pow and isinstance(factor.base, sp.exp):
                exponent += factor.base.args[0] * factor.exp
            else:
                rest *= factor
        key = sp.expand(exponent)
        groups[key] = groups.get(key, sp.Integer(0)) + rest
    return sp.Add(*(sp.factor(c) * sp.exp(sp.factor(e)) for e, c in sorted(groups.items(), key=str) if c != 0))


@dataclass(frozen=True)
class KernelFunction:
    """One generated function of the kernel: its name, docstring, value, extra coordinates and
    whether the runtime needs its omega-derivative (the generator then emits NAME_domega too)."""

    name: str
    doc: str
    value: sp.Expr | sp.Matrix
    extra: tuple[sp.Symbol, ...]
    derivative: bool = True


# What beamgen.tank.precise recomputes in ball arithmetic (generated/tank_green_arb.py): the
# reflection system and the direct parts' omega-dependent coefficients.
CHECKED = ("reflection_matrix", *(f"reflection_{k}_{c}" for k in ("source", "row") for c in COMPONENTS),
           *(f"direct_{a}{b}_{side}_{part}" for a in COMPONENTS for b in COMPONENTS
             for side in SIDES.values() for part in ("stokes", "free")))


@cache
def kernel_functions() -> tuple[KernelFunction, ...]:
    """Everything the runtime needs to sum the kernel's series over n (weights included). Each
    term is a coefficient of (omega, n) times a known exponential and a power of the distances,
    so that the runtime integrates the exponentials against the basis by product rules
    (beamgen.tank.product) and takes only the coefficients from here."""
    system = reflection_system()
    out = [KernelFunction("reflection_matrix",
                          "M (4x4): the tank's four conditions on the reflection basis; singular at "
                          "the modes of the tank with no beam.", system.matrix, ())]
    for b in COMPONENTS:
        rhs = [exponential_coefficients(bounded(_weight(b) * _force(b, r)), source) for r in system.rhs]
        out.append(KernelFunction(f"reflection_source_{b}",
                                  f"S (4x4): w_{b} B_{b} of minus the free-space part's conditions for a unit "
                                  f"force along {b} at height source is S @ BASIS(source), BASIS = exp(-beta s), "
                                  "exp(-beta (H - s)), exp(-q s), exp(-q (H - s)).", sp.Matrix(rhs), ()))
    for a in COMPONENTS:
        row = exponential_coefficients(sum(bounded(2 / L * _weight(a) * _velocity(a, e)) for e in BASIS), y)
        out.append(KernelFunction(f"reflection_row_{a}",
                                  f"(2/L) w_{a} A_{a} of the reflection basis is this times BASIS(y): the "
                                  f"{a}-velocity row.", sp.Matrix([row]), ()))
    sums = asymptotic_sums()
    for a in COMPONENTS:
        for b in COMPONENTS:
            split = direct_split(a + b)
            for sign, side in SIDES.items():
                name = f"direct_{a}{b}_{side}"
                about = f"Block {a}{b}, y {side} the source, the free-space part less its steady half-space limit"
                out.append(KernelFunction(f"{name}_stokes", f"{about}: the coefficient of exp(-q |y - s|).",
                                          split[side].stokes, ()))
                out.append(KernelFunction(f"{name}_free", f"{about}: entry m is the coefficient of "
                                          "|y - s|^m exp(-beta |y - s|).", sp.Matrix([split[side].free]), ()))
                out.append(KernelFunction(
                    f"{name}_steady", f"Block {a}{b}, y {side} the source, the steady half-space limit alone: "
                    "entry m is the coefficient of |y - s|^m exp(-beta |y - s|) (omega unused; its surface "
                    "image is minus direct_image).", sp.Matrix([steady_split(a + b)[side].free]), (),
                    derivative=False))
                out.append(KernelFunction(
                    f"steady_sum_{a}{b}_{side}",
                    f"Block {a}{b}, y {side} the source: the steady half-space limit summed over "
                    "n >= 1 in closed form (omega and n unused).", sums[(a + b, sign)][1], (y, source),
                    derivative=False))
            out.append(KernelFunction(
                f"direct_{a}{b}_image", f"Block {a}{b}, minus the steady limit's surface image, the same on both "
                "sides of the source: entry (k, l) is the coefficient of (H - y)^k (H - s)^l "
                "exp(-beta (2 H - y - s)) (omega unused).", split["above"].image, (), derivative=False))
    out += field_functions()
    return tuple(out)


def field_functions() -> list[KernelFunction]:
    """The fluid's velocity amplitudes (X, Y) of index n at any height y (vx = sin(beta x) X,
    vy = cos(beta x) Y, :func:`responses`) of a unit force along b at (position, source): the
    free-space part on each side of the source and the reflection basis, with the weights of
    the force (2/L) w_b but not of the observation point, whose sin or cos(beta x) the runtime
    applies (beamgen.tank.flow). The reflections' coefficients are those of the kernel,
    reflection_matrix^-1 reflection_rhs_b. Only mode fields need these: no omega-derivative."""
    out = []
    for a in COMPONENTS:
        row = [bounded(2 / L * _velocity(a, e)) for e in BASIS]
        out.append(KernelFunction(f"field_basis_{a}", f"(2/L) A_{a} of the reflection basis at height y, "
                                  "without the observation point's weight.", sp.Matrix([row]), (y,), derivative=False))
    for a in COMPONENTS:
        for b in COMPONENTS:
            for sign, side in SIDES.items():
                value = bounded(2 / L * _weight(b) * _velocity(a, _force(b, free_space_side(sign))))
                out.append(KernelFunction(
                    f"field_{a}{b}_{side}", f"The {a}-velocity amplitude at height y {side} a unit force along {b} "
                    "at height source: the free-space part, without the observation point's weight.",
                    value, (y, source), derivative=False))
    return out


def _exponential(term: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """A product's exponent (its exponentials' arguments added, expanded) and the rest."""
    exponentials = [f for f in sp.Mul.make_args(term) if isinstance(f, sp.exp)]
    return sp.expand(sum((f.args[0] for f in exponentials), sp.Integer(0))), term / sp.Mul(*exponentials)


def exponential_coefficients(expr: sp.Expr, v: sp.Symbol) -> list[sp.Expr]:
    """c_e with ``expr`` = sum_e c_e BASIS_e(v) and each c_e free of v (``expr`` in
    :func:`bounded` form; 0 has none). Raises if a term has another exponential or depends on v
    otherwise."""
    exponents = [sp.expand(_exponential(e.subs(y, v))[0]) for e in BASIS]
    out = [sp.Integer(0)] * len(BASIS)
    for term in sp.Add.make_args(expr) if expr != 0 else ():
        exponent, rest = _exponential(term)
        if exponent not in exponents or rest.has(v):
            raise ValueError(f"term {term} is not a coefficient times a basis exponential in {v}")
        out[exponents.index(exponent)] += rest
    return [sp.factor(c) for c in out]


@dataclass(frozen=True)
class Separated:
    """A direct term on one side of the source as stokes exp(-q |y - s|)
    + sum_m free[m] |y - s|^m exp(-beta |y - s|)
    + sum_kl image[k, l] (H - y)^k (H - s)^l exp(-beta (2 H - y - s)), every coefficient free
    of y and s."""

    stokes: sp.Expr
    free: tuple[sp.Expr, ...]
    image: sp.Matrix


_U, _V, _R = sp.symbols("U V R")  # H - y, H - s and |y - s|, in :func:`separate`


def separate(expr: sp.Expr, sign: int) -> Separated:
    """Split a :func:`bounded` form on one side of the source (``sign`` as in
    :func:`free_space_side`) into :class:`Separated`. Raises if a term has another exponential
    or is not a polynomial in the distance its exponential measures."""
    distance = sign * (y - source)  # |y - s| on this side
    kinds = {"stokes": sp.expand(-q * distance), "free": sp.expand(-beta * distance),
             "image": sp.expand(-beta * (2 * H - y - source))}
    stokes, free, image = sp.Integer(0), {}, {}
    for term in sp.Add.make_args(expr):
        exponent, rest = _exponential(term)
        if exponent == kinds["stokes"] and not (rest.has(y) or rest.has(source)):
            stokes += rest
        elif exponent == kinds["free"]:
            _collect(free, rest.subs(y, source + sign * _R), (_R,), term)
        elif exponent == kinds["image"]:
            _collect(image, rest.subs({y: H - _U, source: H - _V}), (_U, _V), term)
        else:
            raise ValueError(f"term {term} does not separate")
    order = max((k for pair in image for k in pair), default=0) + 1
    return Separated(sp.factor(stokes),
                     tuple(sp.factor(free.get((m,), 0)) for m in range(max((m for m, in free), default=0) + 1)),
                     sp.Matrix(order, order, lambda k, m: sp.factor(image.get((k, m), 0))))


def _collect(into: dict, local: sp.Expr, variables: tuple[sp.Symbol, ...], term: sp.Expr) -> None:
    """Add the coefficients of ``local``, a polynomial in ``variables``, to ``into`` by powers."""
    local = sp.expand(local)
    if local.has(y) or local.has(source):
        raise ValueError(f"term {term} is not a polynomial in the distances")
    for powers, c in sp.Poly(local, *variables).terms():
        into[powers] = into.get(powers, sp.Integer(0)) + c


def _separated_term(block: str, gamma: sp.Expr, sign: int) -> Separated:
    """The block's term (weights, velocity a of a force b) for Gamma = ``gamma`` on one side of
    the source, separated (:func:`separate`)."""
    a, b = block
    return separate(bounded(2 / L * _weight(a) * _weight(b) * _velocity(a, _force(b, gamma))), sign)


@cache
def direct_split(block: str) -> dict[str, Separated]:
    """The block's direct term, the free-space part less its steady half-space limit, separated
    on each side of the source; the surface image, the same on both sides, is checked to be."""
    steady = steady_half_space()
    out = {side: _separated_term(block, free_space_side(sign) - steady[(sign + 1) // 2], sign)
           for sign, side in SIDES.items()}
    if out["above"].image.shape != out["below"].image.shape or any(
            sp.simplify(d) != 0 for d in out["above"].image - out["below"].image):
        raise ValueError(f"block {block}: the surface image differs between the two sides")
    return out


@cache
def steady_split(block: str) -> dict[str, Separated]:
    """The block's steady half-space limit (its term of index n, weights included) separated on
    each side of the source like :func:`direct_split`: no exp(-q |y - s|) part, the same
    powers of |y - s| as the direct term's, and the surface image the direct term's negative
    (checked). The runtime sums it over n <= n_max to find the part of the closed-form steady
    sum that the series leaves to it (beamgen.tank.operator.Operator.steady_tail)."""
    steady = steady_half_space()
    direct = direct_split(block)
    out = {}
    for sign, side in SIDES.items():
        split = _separated_term(block, steady[(sign + 1) // 2], sign)
        if split.stokes != 0 or len(split.free) != len(direct[side].free) or any(
                sp.simplify(d) != 0 for d in split.image + direct[side].image):
            raise ValueError(f"block {block}, {side}: the steady limit does not separate as the direct term does")
        out[side] = split
    return out
