"""The certified root finder on functions with known roots and multiplicities."""

from __future__ import annotations

import numpy as np
import pytest

from beamgen.roots import Box, ContourError, find_roots, winding_number


class Polynomial:
    """prod (z - r_k): log f and f'/f in closed form."""

    def __init__(self, roots):
        self.roots = np.asarray(roots, dtype=complex)

    def log_f(self, z):
        return np.sum(np.log(np.asarray(z)[..., None] - self.roots), axis=-1)

    def dlog_f(self, z):
        return np.sum(1.0 / (np.asarray(z)[..., None] - self.roots), axis=-1)


class Exponential:
    """exp(z) - 1 has the simple zeros 2 pi j k; log f computed stably enough for |z| < 40."""

    def log_f(self, z):
        return np.log(np.expm1(np.asarray(z, dtype=complex)))

    def dlog_f(self, z):
        z = np.asarray(z, dtype=complex)
        return np.exp(z) / np.expm1(z)


def test_simple_roots_are_found_and_counted():
    roots = [1 + 1j, 2 + 0.5j, -0.3 + 2j, 1.001 + 1j, 5 + 5j]
    result = find_roots(Polynomial(roots), Box(-1, 3, 0.1, 3))
    assert result.counted == 4 and result.found == 4 and not result.unresolved
    for r in roots[:4]:
        assert min(abs(np.array(result.roots) - r)) < 1e-12


def test_multiplicity_is_counted():
    """A double zero counts twice; it is reported unresolved, never as one simple root."""
    f = Polynomial([1 + 1j, 1 + 1j, 3 + 3j])
    assert winding_number(f, Box(0, 2, 0, 2).vertices()).count == 2
    result = find_roots(f, Box(0, 2, 0, 2))
    assert result.counted == 2 and result.found < 2 and result.unresolved


def test_transcendental_zeros():
    result = find_roots(Exponential(), Box(-1.1, 1.3, 0.5, 30))
    expected = 2j * np.pi * np.arange(1, 5)
    assert result.counted == 4 == result.found
    assert np.allclose(sorted(result.roots, key=lambda z: z.imag), expected, rtol=0, atol=1e-12)


def test_zero_on_the_contour_is_refused():
    with pytest.raises(ContourError):
        winding_number(Polynomial([1.0 + 0j]), Box(0, 1, -1, 1).vertices())
