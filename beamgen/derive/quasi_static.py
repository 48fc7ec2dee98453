"""The fluid column of M9 rewritten for the quasi-static regime, |omega| << nu beta^2.

There q = sqrt(beta^2 + j omega/nu) tends to beta: the vortical (q) and potential (beta)
families of (14)-(15) merge, and the terms of each entry of M9's fluid column cancel. In
floating point that loses about 3 digits per decade of nu beta^2/|omega|.

Here the cancellation is carried out symbolically. With e = q - beta, each entry
sum_k c_k exp(E_k) is grouped by what is left of E_k when e is set to 0. In a group,
exp(E_k) = exp(key) exp(a_k e) with exp(a e) = 1 + a e + (a e)^2 phi_2(a e), so

    group = exp(key) [sum_k c_k (1 + a_k e)  +  e^2 sum_k c_k a_k^2 phi_2(a_k e)].

The first sum, with j omega = nu (q^2 - beta^2) = nu e (2 beta + e) and q = beta + e,
is a rational function whose numerator's terms e^0 and e^1 vanish identically (checked
here; an AssertionError otherwise); dividing them out leaves e^2 times terms of full
size. The mean velocity entry gets the same under its mean (quasi_static_mean). The
generated code gets e as j omega/(nu (q + beta)), free of cancellation; TankModel uses this
form where nu beta^2/|omega| > 100.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from . import symbols as s
from . import tank
from .expform import exp_terms, real_part_sign
from .functions import Moment, Phi

# q - beta, as its own symbol while the cancellation is carried out
excess = sp.Symbol("q_excess")
ORDER = 2  # the terms e^0 .. e^(ORDER-1) of every group cancel (module docstring)


def _groups(terms: dict, shift: sp.Expr = sp.Integer(0)) -> dict[sp.Expr, list[tuple[sp.Expr, sp.Expr]]]:
    """{key: [(a_k, c_k)]} with exp(E_k - shift) = exp(key + a_k e), E_k the exponents of ``terms``."""
    groups: dict[sp.Expr, list[tuple[sp.Expr, sp.Expr]]] = {}
    for exponent, coefficient in terms.items():
        shifted = sp.expand((exponent - shift).subs(s.q, s.beta + excess))
        rate = shifted.coeff(excess)
        groups.setdefault(sp.expand(shifted - rate * excess), []).append((rate, coefficient))
    return groups


def _cancelled(expr: sp.Expr) -> sp.Expr:
    """``expr`` / e^ORDER, where ``expr`` vanishes to that order once j omega = nu e (2 beta + e)
    and q = beta + e: its numerator's low-order terms are checked to vanish and divided out."""
    expr = expr.subs(s.omega, -sp.I * s.nu * (s.q**2 - s.beta**2)).subs(s.q, s.beta + excess)
    numerator, denominator = sp.fraction(sp.together(expr))
    poly = sp.Poly(sp.expand(numerator), excess)
    if any(sp.expand(poly.coeff_monomial(excess**m)) != 0 for m in range(ORDER)):
        raise AssertionError("a group of the fluid column does not cancel to order e^2")
    reduced = sum(c * excess ** (m - ORDER) for (m,), c in poly.terms())
    return sp.collect(sp.expand(reduced), excess) / denominator


def quasi_static_form(expr: sp.Expr, growing: frozenset) -> sp.Expr:
    """``expr`` (a sum of exponentials in q, beta, ...) as sum over groups of
    exp(key) e^2 [cancelled part + sum_k c_k a_k^2 phi_2(a_k e)], e = q - beta."""
    pieces = []
    for key, items in _groups(exp_terms(expr, growing)).items():
        taylor = sum(c * (1 + a * excess) for a, c in items)
        remainder = sum(c * a**ORDER * Phi(ORDER, a * excess) for a, c in items if a != 0)
        pieces.append(sp.exp(key) * excess**ORDER * (_cancelled(taylor) + remainder))
    return sp.Add(*pieces)


SERIES_TERMS = 10  # J below: enough for 1e-16 where nu beta^2/|omega| >= 100 (|gamma e| <= beta d/200)


def quasi_static_mean(terms: dict, lower: sp.Expr, upper: sp.Expr, shift: sp.Expr) -> sp.Expr:
    """Mean over lower <= y <= upper of sum_k c_k exp(E_k - shift) (expform.mean_terms), in the
    quasi-static form. Per group, from the end where exp(key) is largest, y = end -+ d t:
    exp(a_k e) = exp((alpha_k + gamma_k t) e), and with h(z) = z^2 phi_2(z e),

        mean = exp(key(end)) e^2 [A m_0(b) + B m_1(b) + sum_k c_k (h(alpha_k) m_0(b)
               + gamma_k h'(alpha_k) m_1(b) + exp(alpha_k e) sum_{j=2}^{J} gamma_k^j e^{j-2} m_j(b)/j!)],

    the Taylor series of h(alpha + gamma t) in t (h'' = exp(z e), h^(j) = e^{j-2} exp(z e)),
    m_j(b) = int_0^1 t^j exp(b t) dt (Moment), A e^2 = sum_k c_k (1 + alpha_k e) and
    B e^2 = e sum_k c_k gamma_k cancelled symbolically. The series gains |gamma e|/max(1, |b|)
    per term: at most beta d/(2 nu beta^2/|omega|)/(beta d) or beta d/200."""
    width = sp.expand(upper - lower)
    pieces = []
    for key, items in _groups(terms, shift).items():
        rate = sp.diff(key, s.y)
        end, step = (upper, -width) if rate == 0 or real_part_sign(rate, tank.GENERATORS) > 0 else (lower, width)
        b = sp.expand(rate * step)
        alpha = [sp.expand(a.subs(s.y, end)) for a, _ in items]
        gamma = [sp.expand(sp.diff(a, s.y) * step) for a, _ in items]
        coefficients = [c for _, c in items]
        A = _cancelled(sum(c * (1 + al * excess) for c, al in zip(coefficients, alpha)))
        B = _cancelled(excess * sum(c * g for c, g in zip(coefficients, gamma)))
        rest = 0
        for c, al, g in zip(coefficients, alpha, gamma):
            series = sum(g**j * excess ** (j - 2) * Moment(j, b) / sp.factorial(j) for j in range(2, SERIES_TERMS + 1))
            rest += c * (al**2 * Phi(2, al * excess) * Moment(0, b) + g * al * Phi(1, al * excess) * Moment(1, b)
                         + (sp.exp(al * excess) * series if g != 0 else 0))
        scale = sp.exp(sp.expand(key.subs(s.y, end))) * excess**ORDER
        pieces.append(scale * (A * Moment(0, b) + B * Moment(1, b) + rest))
    return sp.Add(*pieces)


def with_excess(expr: sp.Expr) -> sp.Expr:
    """e = q - beta written as j omega/(nu (q + beta)): no cancellation when q ~ beta."""
    return expr.subs(excess, sp.I * s.omega / (s.nu * (s.q + s.beta)))


FLUID_ROWS = range(6)  # M9's rows whose fluid entry is rewritten: (41) at y = H and (42) at the tip


@cache
def quasi_static_matrix() -> sp.Matrix:
    """M9 (tank.safe_system) with its fluid column in the quasi-static form: rows 0-5 by
    quasi_static_form, the mean velocity entry M9[8, 8] by quasi_static_mean."""
    matrix = tank.safe_system().matrix.copy()
    for row in FLUID_ROWS:
        matrix[row, 8] = with_excess(quasi_static_form(matrix[row, 8], tank.GROWING))
    matrix[8, 8] = with_excess(quasi_static_mean(tank.mismatch_terms(), tank.tip, tank.H, tank.FLUID_SHIFT))
    return matrix
