"""The plate model's T recomputed at VERIFY_DIGITS (20) digits in ball arithmetic (beamgen.plate.precise): the
generated ball twin (generated/plate_green_arb.py) against the mpmath twin, the whole T against
the double-precision fast path in every arrangement of the force's components, the balls'
width (which must be able to fail), and the verified residual of a mode (which must too)."""

from __future__ import annotations

import json
import math

import mpmath
import numpy as np
import pytest
from flint import acb, ctx
from test_tank_precise import _entries  # a generated function's value as a flat list

from beamgen.cli import main
from beamgen.derive.plate_green import CHECKED
from beamgen.generated_modules import load
from beamgen.parameters import TankParameters
from beamgen.plate import precise, solver
from beamgen.plate.operator import Operator, Resolution
from beamgen.tank import precise as planar_precise
from beamgen.tank.precise import as_mpmath

pytestmark = pytest.mark.xdist_group("plate_precise")

CUBE = TankParameters(tank_length=TankParameters().tank_width)
SMALL = Resolution(size=6, width_size=2, points=32, n_max=20, m_max=10)


@pytest.mark.parametrize("parameters, container, symmetry, omega", [
    (CUBE, "tank", "beam", 295 + 60j),  # f_x; q decays
    (CUBE, "tank", "odd_x", 3 + 20j),  # f_y and f_z, near the fluid modes: q nearly imaginary
    (TankParameters(tank_length=CUBE.tank_width, position=0.3 * CUBE.tank_width), "tank", "beam", 295 + 60j),
    (TankParameters(tank_length=CUBE.tank_width, z_position=0.006), "tank", "beam", 295 + 60j),
    (TankParameters(), "open", "beam", 295 + 60j),
    (TankParameters(), "half-space", "beam", 295 + 60j)])
def test_precise_matrix_is_the_fast_paths(parameters, container, symmetry, omega):
    """Centred (f_x alone, or f_y and f_z), off centre in x (all three, nine blocks), off centre
    in z (every order across the width), open fluid (the wavevector integral's nodes) and the
    half-space (its reflections; its terms grow like 1/k towards k = 0, and the fast path keeps
    about 12 digits there). The tail's cut is set from |omega| as a search sets it from its box
    (Resolution.reaching)."""
    operator = Operator(parameters, SMALL.reaching(parameters, abs(omega)), container, symmetry)
    fast = operator.matrix(omega)[0]
    slow = np.array(as_mpmath(precise.matrix(operator, omega)).tolist(), dtype=complex)
    assert np.abs(slow - fast).max() <= (1e-11 if container == "half-space" else 1e-12) * np.abs(fast).max()


def test_whole_terms_far_beyond_the_stokes_wavenumber_lose_digits():
    """Why the tail's cut follows the region searched: near the fluid modes (|omega| 20) with
    the cut at 15 times the last x-wavenumber kept (100 Stokes wavenumbers), the fast path's whole
    terms lose (k/k_s)^2 of their digits to the free-space part's two exponentials, and T is
    1e-11 off the balls; with the cut from |omega| (Resolution.reaching) it is not."""
    omega = 3 + 20j
    errors = []
    for resolution in (SMALL, SMALL.reaching(CUBE, abs(omega))):
        operator = Operator(CUBE, resolution, "tank", "odd_x")
        fast = operator.matrix(omega)[0]
        slow = np.array(as_mpmath(precise.matrix(operator, omega)).tolist(), dtype=complex)
        errors.append(np.abs(slow - fast).max() / np.abs(fast).max())
    assert errors[0] > 1e-12 > errors[1]


@pytest.mark.parametrize("omega, k", [(295 + 60j, 154.0), (295 + 60j, 9240.0), (3 + 20j, 307.9)])
def test_ball_twin_holds_the_mpmath_twins_values(omega, k):
    """Every coefficient the check takes from generated/plate_green_arb.py, at 40 digits, is a
    ball that holds the mpmath twin's value at 60 digits, narrower than 1e-35 of its largest entry."""
    arguments = CUBE.as_arguments()
    balls, twin = load("plate_green_arb"), load("plate_green_mp")
    for name in CHECKED:
        with mpmath.workdps(60), ctx.workdps(60):
            expected = [acb(v) for v in _entries(getattr(twin, name)(mpmath.mpc(omega), mpmath.mpf(k), *arguments))]
        with ctx.workdps(40):
            values = [acb(v) for v in _entries(getattr(balls, name)(omega, k, *arguments))]  # exact zeros as 0
        assert len(values) == len(expected) and all(b.overlaps(e) for b, e in zip(values, expected)), name
        scale = max(float(abs(e).mid()) for e in expected)
        assert max(float(max(b.real.rad(), b.imag.rad())) for b in values) <= 1e-35 * scale, name


def test_balls_too_wide_for_the_digits_are_refused(monkeypatch):
    """Near the fluid modes the sums cancel: without guard digits T's balls are wider than
    10**-VERIFY_DIGITS of its largest entry, and the verification says so (NaN, not a number it lacks)."""
    operator = Operator(CUBE, SMALL, symmetry="odd_x")
    monkeypatch.setattr(planar_precise, "GUARD_DIGITS", (0,))
    with pytest.raises(planar_precise.PrecisionLost, match="radius"):
        precise.matrix(operator, 3 + 20j)
    assert math.isnan(precise.verified_residual(operator, 3 + 20j))


def test_verified_residual_is_rounding_at_a_mode_and_not_beside_it():
    operator = Operator(CUBE, SMALL)
    omega = solver.newton(operator, 295 + 60j)
    assert precise.residual(operator, omega) < 1e-13
    assert precise.residual(operator, omega * (1 + 1e-6)) > 1e-9


def test_cli_verifies_each_mode_and_says_where_it_cannot(capsys, monkeypatch):
    argv = ["solve", "--model", "plate", "--set", f"tank_length={CUBE.tank_width}", "--basis", "6",
            "--width-basis", "2", "--n-max", "20", "--m-max", "10", "--modes", "1", "--no-estimate"]
    assert main(argv + ["--json"]) == 0
    assert json.loads(capsys.readouterr().out)["modes"][0]["verified_residual"] < 1e-13
    assert main(argv) == 0
    assert "verified: sigma_min/sigma_max of T recomputed at 20 digits" in capsys.readouterr().out
    assert main(argv + ["--no-verify", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["modes"][0]["verified_residual"] is None
    monkeypatch.setattr(planar_precise, "GUARD_DIGITS", (0,))
    monkeypatch.setattr(planar_precise, "_negligible", lambda digits: 5.0)  # the exponentials left out: too large
    assert main(argv) == 0
    assert "NOT VERIFIED at modes [1]" in capsys.readouterr().out
    assert main(argv + ["--json"]) == 0
    assert json.loads(capsys.readouterr().out)["modes"][0]["verified_residual"] is None
