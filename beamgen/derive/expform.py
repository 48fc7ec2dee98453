"""Exponential normal form: the tool that makes the tank model's terms overflow-safe.

A trigonometric/hyperbolic expression is rewritten as a sum of exponentials
sum_k c_k exp(E_k), where each exponent E_k is linear in a few "growth generators"
(q, beta, Omega, I*Omega) whose real-part signs are known. Identical exponentials are
collected symbolically, so huge terms that cancel exactly (such as the e^{q(H+y)} terms
of den*P) cancel before any number is computed. Multiplying by exp(-S) for a suitable
S then leaves only exponentials of non-positive real part on the stated domain.
Means over a segment become ``Phi(1, k*l)`` terms written from the end where
the exponential is largest, so they never overflow either.
"""

from __future__ import annotations

from collections.abc import Mapping

import sympy as sp

from .functions import Phi

ExpTerms = dict[sp.Expr, sp.Expr]


# Exponential forms of the functions that grow: F(u) = sum of c*exp(r*u).
_AS_EXPONENTIALS = {
    sp.exp: ((1, 1),),
    sp.cosh: ((1, sp.Rational(1, 2)), (-1, sp.Rational(1, 2))),
    sp.sinh: ((1, sp.Rational(1, 2)), (-1, -sp.Rational(1, 2))),
    sp.cos: ((sp.I, sp.Rational(1, 2)), (-sp.I, sp.Rational(1, 2))),
    sp.sin: ((sp.I, -sp.I / 2), (-sp.I, sp.I / 2)),
}


def _product(left: ExpTerms, right: ExpTerms) -> ExpTerms:
    out: ExpTerms = {}
    for e1, c1 in left.items():
        for e2, c2 in right.items():
            e = sp.expand(e1 + e2)
            out[e] = out.get(e, sp.Integer(0)) + c1 * c2
    return out


def _grows(expr: sp.Expr, growing: frozenset) -> bool:
    return any(f.args[0].free_symbols & growing
               for f in expr.atoms(*_AS_EXPONENTIALS))


def _collect(expr: sp.Expr, growing: frozenset) -> ExpTerms:
    if not _grows(expr, growing):
        return {sp.Integer(0): expr}
    if expr.is_Add:
        out: ExpTerms = {}
        for arg in expr.args:
            for e, c in _collect(arg, growing).items():
                out[e] = out.get(e, sp.Integer(0)) + c
        return out
    if expr.is_Mul:
        out = {sp.Integer(0): sp.Integer(1)}
        for arg in expr.args:
            out = _product(out, _collect(arg, growing))
        return out
    if expr.is_Pow and expr.exp.is_Integer and expr.exp > 0:
        base = _collect(expr.base, growing)
        out = {sp.Integer(0): sp.Integer(1)}
        for _ in range(int(expr.exp)):
            out = _product(out, base)
        return out
    if expr.func in _AS_EXPONENTIALS:
        u = sp.expand(expr.args[0])
        return {sp.expand(r * u): c for r, c in _AS_EXPONENTIALS[expr.func]}
    raise ValueError(f"cannot write {expr} as a sum of exponentials")


def exp_terms(expr: sp.Expr, growing: frozenset) -> ExpTerms:
    """Split ``expr`` into {exponent: coefficient}, exactly cancelling terms removed.

    Only functions whose argument involves a symbol of ``growing`` are expanded into
    exponentials; everything else (cos(beta x0), rational factors) is a coefficient.
    ``expr`` must be a polynomial in such functions (no growing function divides)."""
    result: ExpTerms = {}
    for exponent, coefficient in _collect(expr, growing).items():
        numerator, denominator = sp.fraction(sp.together(coefficient))
        numerator = sp.expand(numerator)
        if numerator != 0:
            result[exponent] = numerator / denominator
    return {e: result[e] for e in sp.ordered(result)}


def real_part_sign(rate: sp.Expr, generators: Mapping[sp.Expr, int]) -> int:
    """Sign (+1/-1) of Re(rate), for ``rate`` a positive or negative rational multiple of
    one generator whose real-part sign is given (+1: Re >= 0, -1: Re <= 0)."""
    for generator, sign in generators.items():
        ratio = sp.simplify(rate / generator)
        if ratio.is_Rational and ratio != 0:
            return sign * (1 if ratio > 0 else -1)
    raise ValueError(f"exponential rate {rate} is not a multiple of a known generator")


def assemble(terms: ExpTerms, shift: sp.Expr = sp.Integer(0)) -> sp.Expr:
    """sum_k c_k exp(E_k - shift)."""
    return sp.Add(*[c * sp.exp(sp.expand(e - shift)) for e, c in terms.items()])


def mean_terms(
    terms: ExpTerms,
    variable: sp.Symbol,
    lower: sp.Expr,
    upper: sp.Expr,
    generators: Mapping[sp.Expr, int],
    shift: sp.Expr = sp.Integer(0),
) -> sp.Expr:
    """Mean over [lower, upper] of sum_k c_k exp(E_k - shift) d(variable), term by term.

    For E = r*variable + E0 with Re(r) >= 0 the term is written from the upper end,
    exp(E(upper) - shift) * phi_1(-r l); otherwise from the lower end. Either way every
    factor is bounded when exp(E - shift) is bounded on the interval, and the mean stays
    finite as the interval shrinks to a point (phi_1(0) = 1).
    """
    width = sp.expand(upper - lower)
    pieces = []
    for exponent, coefficient in terms.items():
        rate = sp.expand(sp.diff(exponent, variable))
        if sp.diff(rate, variable) != 0:
            raise ValueError("exponent is not linear in the averaging variable")
        if rate == 0:
            pieces.append(coefficient * sp.exp(sp.expand(exponent - shift)))
            continue
        if real_part_sign(rate, generators) > 0:
            end, argument = upper, -rate * width
        else:
            end, argument = lower, rate * width
        pieces.append(coefficient * sp.exp(sp.expand(exponent.subs(variable, end) - shift))
                      * Phi(1, sp.expand(argument)))
    return sp.Add(*pieces)


def differentiate(terms: ExpTerms, variable: sp.Symbol, order: int) -> ExpTerms:
    """The order-th derivative of sum_k c_k exp(E_k), each E_k linear in ``variable``."""
    return {e: c * sp.diff(e, variable) ** order for e, c in terms.items()}


def bound_violations(exponent: sp.Expr, limits: Mapping[sp.Expr, str], corners) -> list:
    """Where exp(exponent) may exceed modulus 1: a list of (generator, corner) pairs.

    ``exponent`` is linear in the generators; ``limits`` says what is known of each:
    "re+" (Re >= 0, Im free: its coefficient must be real and <= 0) or "quadrant1"
    (Re >= 0 and Im >= 0: Re(coefficient) <= 0 and Im(coefficient) >= 0). Coefficients
    are linear in lengths and are checked at every vertex in ``corners`` of the
    admissible geometry. What is left after the generators must be a pure phase."""
    bad = []
    rest = sp.expand(exponent)
    for generator, kind in limits.items():
        coefficient = rest.coeff(generator)
        rest = sp.expand(rest - coefficient * generator)
        for corner in corners:
            value = complex(coefficient.subs(corner))
            if kind == "re+":
                ok = abs(value.imag) < 1e-12 and value.real <= 1e-12
            else:
                ok = value.real <= 1e-12 and value.imag >= -1e-12
            if not ok:
                bad.append((generator, corner))
    if rest != 0 and not (sp.I * rest).is_real:
        bad.append((rest, None))
    return bad
