"""The coupled model's T recomputed at 30 digits in ball arithmetic (beamgen.tank.precise):
plain exponentials at every node and a 4 x 4 solve per index, against the double-precision
fast path (mirror images by division, Taylor moments near the ends, batched algebra); the
balls' width, which must be able to fail; and the verified residual of a mode, which must
also be able to fail."""

from __future__ import annotations

import numpy as np
import pytest
from flint import acb, arb, ctx

from beamgen import TankParameters
from beamgen.roots import Box
from beamgen.spectrum import solve
from beamgen.tank import precise
from beamgen.tank.operator import Operator, Resolution

SMALL = Resolution(4, 32, 15)
BEAM_BOX = Box(150.0, 400.0, 1.0, 60.0)  # the paper's first beam mode


@pytest.mark.parametrize("position, omega", [(None, 237.5 + 27j), (None, 3 + 20j), (0.007, 237.5 + 27j)])
def test_precise_matrix_is_the_fast_paths(position, omega):
    """At a beam mode's omega (q decays, the Taylor split in use) and on a fluid mode's side
    (q nearly imaginary: the exponentials oscillate along the segment); off centre, every
    block (xy and yx too)."""
    parameters = TankParameters() if position is None else TankParameters(position=position)
    operator = Operator(parameters, SMALL)
    assert len(operator.blocks) == (2 if position is None else 4)
    fast = operator.matrix(omega)[0]
    slow = np.array(precise.as_mpmath(precise.matrix(operator, omega)).tolist(), dtype=complex)
    assert np.abs(slow - fast).max() <= 1e-12 * np.abs(fast).max()


def test_balls_too_wide_for_the_digits_are_refused_and_more_guard_digits_narrow_them(monkeypatch):
    """Near the imaginary axis the node sums cancel about ten digits: without guard digits the
    balls are wider than 10**-30 of max |T_ij| and refused, with the default guard they pass."""
    operator = Operator(TankParameters(), SMALL)
    omega = 3 + 20j
    T = precise.matrix(operator, omega)
    entries = [T[i, j] for i in range(T.nrows()) for j in range(T.ncols())]
    largest = max(float(abs(e).mid()) for e in entries)
    assert max(float(max(e.real.rad(), e.imag.rad())) for e in entries) <= 1e-30 * largest
    monkeypatch.setattr(precise, "GUARD_DIGITS", (0,))
    with pytest.raises(precise.PrecisionLost, match="radius"):
        precise.matrix(operator, omega)


def test_the_exponentials_left_out_are_held_by_their_balls(monkeypatch):
    """exp(-q d) beyond the cut is a ball about 0 that still holds its value (checked at 60
    digits), the others are the exponentials; with the cut pulled down to Re(q) d = 5 the
    left-out terms are too large for 30 digits and T is refused at every guard."""
    q = acb(3000.0, 400.0)
    distances = np.array([1e-4, 1e-3, 0.02, 0.05])
    with ctx.workdps(42):
        row = precise._decays([q], (distances, [arb(float(d)) for d in distances]), precise._negligible(42))
    with ctx.workdps(60):
        exact = [(-q * arb(float(d))).exp() for d in distances]
    assert [row[0, k].overlaps(exact[k]) for k in range(4)] == [True] * 4
    assert row[0, 0].mid() != 0 and row[0, 3].mid() == 0 and float(row[0, 3].real.rad()) <= 1.01e-42
    operator = Operator(TankParameters(), SMALL)
    monkeypatch.setattr(precise, "_negligible", lambda digits: 5.0)
    with pytest.raises(precise.PrecisionLost, match="radius"):
        precise.matrix(operator, 237.5 + 27j)


def test_verified_residual_is_rounding_at_a_mode_and_not_beside_it():
    spectrum = solve(TankParameters(), model="tank", contour=BEAM_BOX, basis=SMALL.size,
                     quadrature=SMALL.points, n_max=SMALL.n_max, verify=True)
    mode = spectrum.modes[0]
    assert mode.verified_residual < 1e-13
    assert spectrum.to_dict()["modes"][0]["verified_residual"] == mode.verified_residual
    assert "verified:" in spectrum.summary
    operator = Operator(TankParameters(), SMALL)
    assert precise.residual(operator, mode.omega * (1 + 1e-6)) > 1e-9
