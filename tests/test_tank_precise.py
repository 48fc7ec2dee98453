"""The coupled model's T recomputed at VERIFY_DIGITS (20) digits in ball arithmetic (beamgen.tank.precise):
the generated ball twin's coefficients (generated/tank_green_arb.py) against the mpmath twin,
the Taylor polynomials with their remainders near the ends of each segment and exponentials
elsewhere, a 4 x 4 solve per index, against the double-precision fast path (mirror images by
division, Taylor moments near the ends, batched algebra); the balls' width, which must be able
to fail; and the verified residual of a mode, which must also be able to fail."""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
from flint import acb, arb, ctx

from beamgen import TankParameters
from beamgen.derive.tank_green import CHECKED
from beamgen.generated_modules import load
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
    balls are wider than 10**-VERIFY_DIGITS of max |T_ij| and refused, with the default guard they
    pass; asked for 30 digits, they hold those."""
    operator = Operator(TankParameters(), SMALL)
    omega = 3 + 20j
    T = precise.matrix(operator, omega)
    entries = [T[i, j] for i in range(T.nrows()) for j in range(T.ncols())]
    largest = max(float(abs(e).mid()) for e in entries)
    assert max(float(max(e.real.rad(), e.imag.rad())) for e in entries) <= 10.0 ** -precise.VERIFY_DIGITS * largest
    T = precise.matrix(operator, omega, 30)
    entries = [T[i, j] for i in range(T.nrows()) for j in range(T.ncols())]
    assert max(float(max(e.real.rad(), e.imag.rad())) for e in entries) <= 1e-30 * largest
    monkeypatch.setattr(precise, "GUARD_DIGITS", (0,))
    with pytest.raises(precise.PrecisionLost, match="radius"):
        precise.matrix(operator, omega)


def test_the_exponentials_left_out_are_held_by_their_balls(monkeypatch):
    """exp(-q d) beyond the cut is a ball about 0 that still holds its value (checked at 60
    digits), the others are the exponentials; with the cut pulled down to Re(q) d = 5 the
    left-out terms are too large for VERIFY_DIGITS digits and T is refused at every guard."""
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


@pytest.mark.parametrize("fork", [True, False])
def test_verification_in_processes_is_the_serial_one(monkeypatch, fork):
    """Where the second mode's time says processes save more than starting them (spectrum.FORK
    and SPAWN, here made 0), the others are verified in processes: forked where the platform
    forks (each inheriting the operator), else spawned, each every workers-th mode; either way
    the same numbers, in the modes' order, as one process gives."""
    from beamgen import parallel as pool
    from beamgen import spectrum

    options = {"basis": SMALL.size, "quadrature": SMALL.points, "n_max": SMALL.n_max}
    serial = solve(TankParameters(), model="tank", modes=8, workers=1, **options)
    monkeypatch.setattr(spectrum, "FORK", 0.0)
    monkeypatch.setattr(spectrum, "SPAWN", 0.0)
    if not fork:
        monkeypatch.setattr(pool, "can_fork", lambda: False)
    elif not pool.can_fork():
        pytest.skip("this platform does not fork")
    started, forked_map, run_tasks = [], pool.forked_map, pool.run_tasks
    monkeypatch.setattr(pool, "forked_map", lambda function, state, items, workers: started.append(("fork", workers))
                        or forked_map(function, state, items, workers))
    monkeypatch.setattr(pool, "run_tasks", lambda tasks, client=None, workers=None: started.append(("spawn", workers))
                        or run_tasks(tasks, client, workers))
    parallel = solve(TankParameters(), model="tank", modes=8, workers=3, **options)
    assert started == [("fork" if fork else "spawn", 3)]
    assert [m.omega for m in parallel.modes] == [m.omega for m in serial.modes]
    values = [m.verified_residual for m in serial.modes]
    assert all(v < 1e-11 for v in values) and [m.verified_residual for m in parallel.modes] == values


def test_a_script_without_a_main_guard_solves_with_verification(tmp_path):
    """beamgen.solve verifies here by default: a plain script (no ``if __name__ ==
    "__main__":``, which spawned processes would run again) solves 8 modes, verified."""
    import subprocess
    import sys

    script = tmp_path / "plain.py"
    script.write_text("from beamgen import solve\n"
                      f"s = solve(modes=8, basis={SMALL.size}, quadrature={SMALL.points}, n_max={SMALL.n_max})\n"
                      "print(sum(m.verified_residual < 1e-11 for m in s.modes))\n")
    done = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0 and done.stdout.strip() == "8", done.stderr[-2000:]


@pytest.mark.parametrize("position, omega, n", [(None, 237.5 + 27j, 1), (None, 237.5 + 27j, 57),
                                                (None, 3 + 20j, 4), (0.007, 44.5 + 0.3j, 3)])
def test_ball_twin_holds_the_mpmath_twins_values(position, omega, n):
    """Every coefficient the check takes from generated/tank_green_arb.py, at 40 digits, is a
    ball that holds the mpmath twin's value at 60 digits, and where the check uses it narrower
    than 1e-35 of the function's largest entry (an entry that cancels to far below the others
    keeps their absolute error)."""
    parameters = TankParameters() if position is None else TankParameters(position=position)
    arguments = parameters.as_arguments()
    balls, twin = load("tank_green_arb"), load("tank_green_mp")
    with mpmath.workdps(60), ctx.workdps(60):
        expected = {name: [acb(v) for v in _entries(getattr(twin, name)(mpmath.mpc(omega), n, *arguments))]
                    for name in CHECKED}
    with ctx.workdps(40):
        for name in CHECKED:
            values = _entries(getattr(balls, name)(omega, n, *arguments))
            assert len(values) == len(expected[name]), name
            assert all(ball.overlaps(exact) for ball, exact in zip(values, expected[name])), name
            if _weighted(name, n, position):
                scale = max(float(abs(exact).mid()) for exact in expected[name])
                assert max(float(max(ball.real.rad(), ball.imag.rad())) for ball in values) <= 1e-35 * scale, name


def _weighted(name: str, n: int, position: float | None) -> bool:
    """Whether the check uses ``name`` at index n: with the beam at the centre the weight
    cos(beta_n x0) of the y components vanishes at odd n and sin(beta_n x0) of the x ones at
    even n, so those functions are zero balls there (held, but with nothing to be narrow about)."""
    if position is not None or name == "reflection_matrix":
        return True
    component = "x" if n % 2 else "y"
    return name.endswith(f"_{component}") or f"_{component}{component}_" in name


def _entries(value) -> list:
    """A generated function's value (a scalar, a list, an mpmath matrix or an acb_mat) as a flat list."""
    if isinstance(value, mpmath.matrix):
        return [value[i, j] for i in range(value.rows) for j in range(value.cols)]
    if hasattr(value, "entries"):
        return value.entries()
    return list(value) if isinstance(value, list) else [value]


def test_taylor_polynomials_near_the_ends_hold_the_exponentials_and_need_their_remainder(monkeypatch):
    """Within reach of either end of a segment exp(-q d) comes from a Taylor polynomial whose
    remainder is a ball: each entry of X L (X_nk = exp(-q_n d_k)) holds the sum of the
    exponentials at 60 digits. With three terms the remainder widens the balls to hold it
    still; with three terms and no remainder they miss it."""
    span = 0.0102
    distances = np.array([0.0, 3e-6, 1e-5, 4e-3, span - 1e-5, span - 3e-6, span])
    weights = {"w": np.random.default_rng(7).standard_normal((distances.size, 3))}
    q = [acb(3000.0, 400.0), acb(20000.0, -50.0)]
    reach = 2.0 ** math.floor(math.log2(precise.TAYLOR_REACH / 20000.0))
    with ctx.workdps(60):
        exact = [[sum((-qn * arb(float(d))).exp() * float(weights["w"][k, j]) for k, d in enumerate(distances))
                  for j in range(3)] for qn in q]

    def product(terms: int):
        with ctx.workdps(42):
            split = precise._Split.of(distances, weights, reach, terms)
            return split, precise._Expansion(split, q, precise._negligible(42)).times("w")

    split, held = product(precise._taylor_terms(precise.TAYLOR_REACH, 42))
    assert split.far[0].size == 3  # two nodes near each end
    assert all(held[n, j].overlaps(exact[n][j]) for n in range(2) for j in range(3))
    assert max(float(held[n, j].real.rad()) for n in range(2) for j in range(3)) < 1e-38
    _, wide = product(3)
    assert all(wide[n, j].overlaps(exact[n][j]) for n in range(2) for j in range(3))
    assert max(float(wide[n, j].real.rad()) for n in range(2) for j in range(3)) > 1e-6
    monkeypatch.setattr(precise, "_remainder", lambda reach, terms: arb(0))
    _, missed = product(3)
    assert not all(missed[n, j].overlaps(exact[n][j]) for n in range(2) for j in range(3))
