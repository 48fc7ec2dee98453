"""Entire special functions used to keep generated expressions finite.

``Phi(k, x)`` is the k-th "phi function" of exponential integrators,
phi_k(x) = sum_{m>=0} x**m/(m+k)!, so phi_0 = exp and phi_1(x) = (exp(x) - 1)/x.
Integrals of exponentials over a segment are written as ``l*Phi(1, k*l)``, which is
finite at k = 0 and bounded by 1 when Re(k*l) <= 0 (phi_1(x) = int_0^1 exp(x t) dt).
Derivative: d/dx phi_k(x) = phi_k(x) - k*phi_{k+1}(x) (termwise from the series).
"""

from __future__ import annotations

import sympy as sp


class Phi(sp.Function):
    """phi_k(x) = sum_{m>=0} x**m/(m+k)! (entire in x, k a non-negative integer)."""

    nargs = 2

    @classmethod
    def eval(cls, k, x):
        if k.is_Integer and k == 0:
            return sp.exp(x)
        if x.is_zero:
            return 1 / sp.factorial(k)
        return None

    def fdiff(self, argindex=2):
        if argindex != 2:
            raise sp.ArgumentIndexError(self, argindex)
        k, x = self.args
        return Phi(k, x) - k * Phi(k + 1, x)

    def _eval_rewrite_as_exp(self, k, x, **kwargs):
        k = int(k)
        partial = sum(x**m / sp.factorial(m) for m in range(k))
        return (sp.exp(x) - partial) / x**k


class Moment(sp.Function):
    """m_j(b) = int_0^1 t**j exp(b t) dt for real b <= 0 (the means of the quasi-static
    fluid column, beamgen.derive.quasi_static): j! gamma(j + 1, -b)/(-b)**(j + 1) with the
    lower incomplete gamma function, 1/(j + 1) at b = 0."""

    nargs = 2

    @classmethod
    def eval(cls, j, b):
        if b.is_zero:
            return 1 / (j + 1)
        return None
