"""The tank model of Abassi, El Baroudi & Razafimahery (2016), derived with SymPy.

Equation numbers refer to the paper. Geometry is general: the tank is
0 <= x <= tank_width, 0 <= y <= tank_depth (free surface at y = H = tank_depth); the
beam axis is at x = position, its free tip at y = a = H - immersion, the clamp at
y = b = a + length. Segment 1 (a <= y <= H) is wetted, segment 2 (H <= y <= b) is dry.

Two families of results come out of :func:`derive`:

* the paper's quantities in the paper's own (global-coordinate) form, used by the
  tests and for the errata: psi, phi, Phi, the stresses, the load, the particular
  solution, Upsilon, I1..I4, U(y) and the 8x8 matrix M of (F.1)-(F.3);
* the overflow-safe system that the code generator emits: the same equations in
  local coordinates per segment, with exponentially scaled bases, written as a 9x9
  matrix whose ninth unknown is the fluid amplitude (scaled by Phi's denominator) and
  whose ninth row is the mean velocity matching (38). Eliminating that unknown gives
  back the 8x8 matrix; the 9x9 determinant has none of the 8x8's poles.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import sympy as sp

from . import symbols as s
from .expform import assemble, bound_violations, differentiate, exp_terms, mean_terms

I = sp.I
H = s.tank_depth
x0 = s.position
tip = s.tank_depth - s.immersion  # a
clamp = tip + s.length  # b
dry_length = s.length - s.immersion

beta = s.beta  # n pi / L, (17)
nu = s.nu
alpha2 = -I * s.omega / nu  # (11) with exp(+j omega t): lap psi + alpha^2 psi = 0
lam = I * beta  # (17)
EI = s.EI
Omega4 = s.Omega**4  # stands for mass*omega**2/EI, (34)

# Real-part signs of the growth generators, for the branches the generated code uses:
# q = sqrt(beta^2 + j omega/nu) principal (Re q >= 0); Omega the fourth root of
# mass omega^2/EI in the closed first quadrant (Re Omega >= 0, Re(j Omega) <= 0).
GENERATORS = {s.q: 1, beta: 1, s.Omega: 1, I * s.Omega: -1}
# Exponential shift of the fluid terms: every wetted-segment exponential of
# den*(fluid field) is at most exp((q + beta) H) in modulus.
FLUID_SHIFT = (s.q + beta) * H


@dataclass(frozen=True)
class Fluid:
    """The fluid solution with one free amplitude A left, (14)-(30)."""

    psi: sp.Expr
    phi: sp.Expr
    vx: sp.Expr
    vy: sp.Expr
    pressure: sp.Expr
    sigma_xx: sp.Expr
    sigma_yy: sp.Expr
    sigma_xy: sp.Expr
    Phi: sp.Expr  # (25)
    Phi_numerator: sp.Expr
    Phi_denominator: sp.Expr
    no_slip: dict  # (B.2): B and D in terms of A and C


def potentials_general() -> tuple[sp.Expr, sp.Expr]:
    """psi and phi of (14)-(15), four amplitudes, delta still a free symbol."""
    psi = sp.sin(beta * s.x) * (s.A * sp.cos(s.delta * s.y) + s.B * sp.sin(s.delta * s.y))
    phi = sp.cos(beta * s.x) * (s.C * sp.cos(lam * s.y) + s.D * sp.sin(lam * s.y))
    return psi, phi


def velocity(psi: sp.Expr, phi: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """(12): v = grad(phi) + curl(0, 0, psi)."""
    return (sp.diff(phi, s.x) + sp.diff(psi, s.y), sp.diff(phi, s.y) - sp.diff(psi, s.x))


def stresses(phi: sp.Expr, vx: sp.Expr, vy: sp.Expr) -> tuple[sp.Expr, ...]:
    """(11), (13): p = -rho dphi/dt and sigma = -p I + eta (grad v + grad v^T)."""
    pressure = -(s.viscosity / nu) * I * s.omega * phi  # rho = eta/nu
    sxx = -pressure + 2 * s.viscosity * sp.diff(vx, s.x)
    syy = -pressure + 2 * s.viscosity * sp.diff(vy, s.y)
    sxy = s.viscosity * (sp.diff(vx, s.y) + sp.diff(vy, s.x))
    return pressure, sxx, syy, sxy


@cache
def fluid() -> Fluid:
    """Impose no slip at y = 0 (B.2) and sigma_yy = 0 at y = H (B.3, first half)."""
    psi, phi = potentials_general()
    vx, vy = velocity(psi, phi)
    at_bottom = [sp.expand(vx.subs(s.y, 0) / sp.sin(beta * s.x)),
                 sp.expand(vy.subs(s.y, 0) / sp.cos(beta * s.x))]
    no_slip = sp.solve(at_bottom, [s.B, s.D], dict=True)[0]
    _, _, syy, _ = stresses(phi, *velocity(psi, phi))
    syy_top = sp.expand(syy.subs(no_slip).subs(s.y, H) / sp.cos(beta * s.x))
    C_top = sp.solve(syy_top, s.C)[0]
    numerator, denominator = sp.fraction(sp.factor(sp.cancel(C_top / (s.A * beta))))
    one_amplitude = {**no_slip, s.C: s.A * beta * s.Phi_}
    one_amplitude = {k: sp.expand(v.subs(s.C, s.A * beta * s.Phi_)) for k, v in one_amplitude.items()}
    psi1 = psi.subs(one_amplitude)
    phi1 = phi.subs(one_amplitude)
    vx1, vy1 = velocity(psi1, phi1)
    pressure, sxx, syy, sxy = stresses(phi1, vx1, vy1)
    return Fluid(psi1, phi1, vx1, vy1, pressure, sxx, syy, sxy,
                 numerator / denominator, numerator, denominator, no_slip)


def with_Phi(expr: sp.Expr) -> sp.Expr:
    """Replace the symbol Phi by (25)."""
    return expr.subs(s.Phi_, fluid().Phi)


def times_denominator(expr: sp.Expr) -> sp.Expr:
    """den(Phi) * expr for ``expr`` linear in the symbol Phi, without dividing by den."""
    f = fluid()
    expr = sp.expand(expr)
    return sp.expand(expr.coeff(s.Phi_, 0) * f.Phi_denominator + expr.coeff(s.Phi_, 1) * f.Phi_numerator)


_ANTIDERIVATIVE = {
    sp.sin: lambda k, v: -sp.cos(k * v) / k,
    sp.cos: lambda k, v: sp.sin(k * v) / k,
    sp.sinh: lambda k, v: sp.cosh(k * v) / k,
    sp.cosh: lambda k, v: sp.sinh(k * v) / k,
}


def integrate_trig(expr: sp.Expr, v: sp.Symbol, lower: sp.Expr, upper: sp.Expr) -> sp.Expr:
    """int_lower^upper of a sum of c*F(k v), F in sin/cos/sinh/cosh, by linearity.

    Much faster than ``sp.integrate`` on these long sums, and it never returns the
    Piecewise case k = 0 (k is a wavenumber, nonzero by construction)."""
    total = sp.Integer(0)
    for term in sp.Add.make_args(sp.expand(expr)):
        coefficient, dependent = term.as_independent(v, as_Add=False)
        if dependent == 1:
            total += coefficient * (upper - lower)
            continue
        if dependent.func not in _ANTIDERIVATIVE:
            raise ValueError(f"cannot integrate {dependent}")
        k = sp.cancel(dependent.args[0] / v)
        F = _ANTIDERIVATIVE[dependent.func]
        total += coefficient * (F(k, upper) - F(k, lower))
    return total


@dataclass(frozen=True)
class Beam:
    """The wetted and dry segments, (31)-(40), in the paper's global coordinate y."""

    load: sp.Expr  # right side of (31): load_width*sigma_xx(x0, y)/EI, per unit amplitude A
    particular: sp.Expr  # (32), per unit A
    basis: tuple[sp.Expr, ...]  # f_i of (F.3)
    integrals: tuple[sp.Expr, ...]  # I_i of (E.2)
    Upsilon: sp.Expr  # (E.1), times sin(beta x0)
    U: sp.Expr  # (40)
    matrix: sp.Matrix  # M of (F.1)-(F.3)


@cache
def beam() -> Beam:
    """Solve (31) by undetermined coefficients, match velocities in the mean (36)-(38)."""
    f = fluid()
    load = sp.expand(s.load_width * f.sigma_xx.subs(s.x, x0) / EI / s.A)
    shapes = (sp.cos(s.delta * s.y), sp.sin(s.delta * s.y), sp.cosh(beta * s.y), sp.sinh(beta * s.y))
    c = sp.symbols("c0:4")
    trial = sum(ci * g for ci, g in zip(c, shapes))
    residual = sp.expand(sp.diff(trial, s.y, 4) - Omega4 * trial - load)
    equations = [residual.coeff(g) for g in shapes]
    solution = sp.solve(equations, c, dict=True)[0]
    particular = trial.subs(solution)
    basis = (sp.cos(s.Omega * s.y), sp.sin(s.Omega * s.y), sp.cosh(s.Omega * s.y), sp.sinh(s.Omega * s.y))
    integrals = tuple(integrate_trig(g, s.y, tip, H) for g in basis)
    # (36)-(38): integrate vx(x0, y) - j omega u1(y) over the wetted segment; the part
    # proportional to A is A*sin(beta x0)*Upsilon, the rest is -j omega sum X1_i I_i.
    vx_line = f.vx.subs(s.x, x0) / s.A
    Upsilon_sin = integrate_trig(vx_line - I * s.omega * particular, s.y, tip, H)
    amplitude = I * s.omega / Upsilon_sin  # A per unit sum X1_i I_i
    U = particular * amplitude
    g = [fi + Ii * U for fi, Ii in zip(basis, integrals)]
    u1 = sum(X * gi for X, gi in zip(s.X1, g))
    u2 = sum(X * fi for X, fi in zip(s.X2, basis))
    conditions = [sp.diff(u1, s.y, k).subs(s.y, H) - sp.diff(u2, s.y, k).subs(s.y, H) for k in range(4)]
    conditions += [sp.diff(u1, s.y, k).subs(s.y, tip) for k in (2, 3)]
    conditions += [sp.diff(u2, s.y, k).subs(s.y, clamp) for k in (0, 1)]
    unknowns = list(s.X1) + list(s.X2)
    matrix = sp.Matrix([[sp.diff(cond, X) for X in unknowns] for cond in conditions])
    return Beam(load, particular, basis, integrals, Upsilon_sin, U, matrix)


# --------------------------------------------------------------------------------------
# The overflow-safe 9x9 system that the generator emits.
# --------------------------------------------------------------------------------------

T_LOCAL = sp.Symbol("t", real=True)  # local coordinate along a beam segment
# Symbols whose presence in a function's argument makes it grow; only those functions
# are written as exponentials (cos(beta x0), a bounded phase, stays a coefficient).
GROWING = frozenset({s.q, s.Omega, s.y, T_LOCAL, s.tank_depth, s.immersion, s.length})
# What is known of each generator, for the boundedness proof (expform.bound_violations).
LIMITS = {s.q: "re+", beta: "re+", s.Omega: "quadrant1"}
# Vertices of the admissible geometry 0 < immersion <= tank_depth, immersion <= length
# (a linear form's sign is scale-free, so tank_depth = 1 is enough).
CORNERS = [{s.tank_depth: 1, s.immersion: i, s.length: i + extra} for i in (0, 1) for extra in (0, 1)]

# Local exponential basis of a beam segment of length l, coordinate 0 <= t <= l:
# exp(j Om t), exp(-j Om (t - l)), exp(-Om t), exp(Om (t - l)); each has modulus <= 1
# when Omega lies in the closed first quadrant. Rates of the four exponentials:
BASIS_RATES = (I * s.Omega, -I * s.Omega, -s.Omega, s.Omega)
# Rows of M9: (derivative order, where) for (41) at y = H and (42) at the tip.
CONTINUITY_ROWS = ((0, H), (1, H), (2, H), (3, H))
TIP_ROWS = ((2, tip), (3, tip))


def local_basis(t: sp.Symbol, seg: sp.Expr) -> tuple[sp.Expr, ...]:
    """Scaled exponential basis on one segment (replaces cos, sin, cosh, sinh of (F.3))."""
    return (sp.exp(I * s.Omega * t), sp.exp(-I * s.Omega * (t - seg)),
            sp.exp(-s.Omega * t), sp.exp(s.Omega * (t - seg)))


def basis_change(seg: sp.Expr, start: sp.Expr) -> sp.Matrix:
    """T with (cos, sin, cosh, sinh)(Omega (start + t)) = local_basis(t, seg) . T."""
    t = T_LOCAL
    local = local_basis(t, seg)
    paper = [g.subs(s.y, start + t) for g in (sp.cos(s.Omega * s.y), sp.sin(s.Omega * s.y),
                                             sp.cosh(s.Omega * s.y), sp.sinh(s.Omega * s.y))]
    T = sp.zeros(4, 4)
    for j, fj in enumerate(paper):
        for exponent, coefficient in exp_terms(fj, GROWING | {s.tank_depth}).items():
            for i, rate in enumerate(BASIS_RATES):
                if sp.expand(sp.diff(exponent, t) - rate) == 0:
                    offset = sp.expand(exponent - sp.log(local[i]).expand(force=True))
                    T[i, j] += coefficient * sp.exp(offset)
    return T


def basis_change_determinant(seg: sp.Expr) -> sp.Expr:
    """det T of :func:`basis_change`; independent of where the segment starts."""
    return sp.simplify(basis_change(seg, sp.Symbol("a0")).det())


@dataclass(frozen=True)
class SafeSystem:
    """The generated system: M9 (9x9) and how its determinant relates to the paper's."""

    matrix: sp.Matrix  # unknowns: X1 and X2 in the local bases, then the fluid amplitude
    frequency_matrix: sp.Matrix  # 8x8 Schur complement: the paper's M in the local bases
    log_scale: sp.Expr  # log D - log det(matrix), D = den(Phi) sin(beta x0) Upsilon det M / immersion
    paper_log_scale: sp.Expr  # log det M - log det(schur complement of matrix)


def _recollect(expr: sp.Expr) -> sp.Expr:
    """Merge exponentials that became equal after a substitution."""
    return assemble(exp_terms(expr, GROWING))


def fluid_terms(expr: sp.Expr, depths: tuple[sp.Expr, ...]) -> dict:
    """den(Phi) * expr (expr linear in Phi) with delta = j q, in exponential normal form;
    proves that every exponential, shifted by FLUID_SHIFT, is bounded for y in ``depths``."""
    terms = exp_terms(times_denominator(expr).subs(s.delta, I * s.q), GROWING)
    for exponent in terms:
        for where in depths:
            shifted = sp.expand(exponent - FLUID_SHIFT).subs(s.y, where)
            if bound_violations(shifted, LIMITS, CORNERS):
                raise AssertionError(f"unbounded fluid exponential exp({shifted})")
    return terms


def _fluid_column(particular: sp.Expr) -> list[sp.Expr]:
    """Column of the scaled amplitude A/(den(Phi) exp(-(q+beta)H)), rows as in M9."""
    up = fluid_terms(particular, (H, tip))
    rows = [_recollect(assemble(differentiate(up, s.y, k), FLUID_SHIFT).subs(s.y, where)) / s.Omega**k
            for k, where in CONTINUITY_ROWS + TIP_ROWS]
    rows += [sp.Integer(0), sp.Integer(0)]  # clamp rows: dry segment only
    rows.append(mean_terms(mismatch_terms(), s.y, tip, H, GENERATORS, FLUID_SHIFT))
    return rows


@cache
def mismatch_terms() -> dict:
    """vx(x0, y) - j omega u1(y) per unit of M9's ninth unknown, the integrand of (38)'s mean
    over the wetted segment, in exponential normal form (before the shift FLUID_SHIFT)."""
    line_velocity = fluid().vx.subs(s.x, x0) / s.A
    return fluid_terms(line_velocity - I * s.omega * beam().particular, (H, tip))


@cache
def safe_system() -> SafeSystem:
    """M9 in local scaled coordinates.

    Rows: (41) at y = H, (42) at the tip, (42) at the clamp, then (38) as the mean over
    the wetted segment of vx(x0, y) - j omega u1(y). Rows of derivative order k are
    divided by Omega**k. Eliminating the ninth unknown (a Schur complement) gives the
    paper's M in the local bases."""
    b = beam()
    t = T_LOCAL
    wet = local_basis(t, s.immersion)
    dry = local_basis(t, dry_length)
    M = sp.zeros(9, 9)
    for row, (k, _) in enumerate(CONTINUITY_ROWS):
        for i in range(4):
            M[row, i] = sp.diff(wet[i], t, k).subs(t, s.immersion) / s.Omega**k
            M[row, 4 + i] = -sp.diff(dry[i], t, k).subs(t, 0) / s.Omega**k
    for row, (k, _) in enumerate(TIP_ROWS, start=4):
        for i in range(4):
            M[row, i] = sp.diff(wet[i], t, k).subs(t, 0) / s.Omega**k
    for row, k in enumerate((0, 1), start=6):
        for i in range(4):
            M[row, 4 + i] = sp.diff(dry[i], t, k).subs(t, dry_length) / s.Omega**k
    for i in range(4):
        mean = mean_terms(exp_terms(wet[i], GROWING), t, 0, s.immersion, GENERATORS)
        M[8, i] = -I * s.omega * mean
    column = _fluid_column(b.particular)
    for row in range(9):
        M[row, 8] = column[row]
    detT = basis_change_determinant(s.immersion) * basis_change_determinant(dry_length)
    rows_scale = 12 * sp.log(s.Omega)  # sum of the derivative orders of the beam rows
    paper_log_scale = sp.expand(sp.expand_log(sp.log(detT), force=True) + rows_scale)
    log_scale = sp.expand(paper_log_scale + FLUID_SHIFT)
    schur = M[:8, :8] - M[:8, 8] * M[8, :8] / M[8, 8]
    return SafeSystem(M, schur, log_scale, paper_log_scale)


def d_domega(expr: sp.Expr) -> sp.Expr:
    """Total derivative in omega, through q(omega) and Omega(omega) (chain rule)."""
    return sp.diff(expr, s.omega) + sp.diff(expr, s.q) * s.dq + sp.diff(expr, s.Omega) * s.dOmega


@dataclass(frozen=True)
class Fields:
    """Mode shapes and fluid fields per unknown of M9 (multiply by M9's null vector)."""

    wet_row: sp.Matrix  # (1, 9): u(y) on the wetted segment, tip <= y <= H
    dry_row: sp.Matrix  # (1, 9): u(y) on the dry segment, H <= y <= clamp
    fluid: sp.Matrix  # (1, 3): psi, vx, vy at (x, y) per unit scaled amplitude A/(den exp(-(q+beta)H))


@cache
def fields() -> Fields:
    """u1, u2 of (32)-(33) and psi, vx, vy of (23)-(27), in the scaled unknowns of M9."""
    wet = local_basis(s.y - tip, s.immersion)
    dry = local_basis(s.y - H, dry_length)
    up = fluid_terms(beam().particular, (H, tip))
    wet_row = sp.Matrix([list(wet) + [0, 0, 0, 0] + [assemble(up, FLUID_SHIFT)]])
    dry_row = sp.Matrix([[0, 0, 0, 0] + list(dry) + [0]])
    f = fluid()
    # the whole depth of the tank, bottom to surface
    scaled = [assemble(fluid_terms(field / s.A, (0, H)), FLUID_SHIFT) for field in (f.psi, f.vx, f.vy)]
    return Fields(wet_row, dry_row, sp.Matrix([scaled]))
