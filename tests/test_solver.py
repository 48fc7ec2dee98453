"""The tank model's certified spectrum, and its vacuum limit."""

from __future__ import annotations

import pytest

from beamgen import TankModel, TankParameters
from beamgen.cantilever import angular_frequency
from beamgen.paper.solver import search_box, solve
from beamgen.roots import Box


def test_paper_case_is_certified(paper_spectrum):
    """Every root the argument principle counts is found, each verified at 30 digits."""
    assert paper_spectrum.counted == paper_spectrum.found
    assert len(paper_spectrum.modes) == 24
    assert all(m.residual < 1e-10 for m in paper_spectrum.modes)
    magnitudes = [abs(m.omega) for m in paper_spectrum.modes]
    assert magnitudes == sorted(magnitudes)


def test_roots_are_zeros_of_D_not_poles(paper_spectrum):
    """log|D| at each root is far below its value a little way off: a zero, not a pole."""
    D = TankModel().characteristic()
    for m in paper_spectrum.modes[:8]:
        at = D.log(m.omega, m.n).real
        off = D.log(m.omega + 1e-3 * abs(m.omega), m.n).real
        assert at < off - 10


def test_low_spectrum_is_purely_damped(paper_spectrum):
    """For the paper's case, the 24 roots of smallest |omega| are purely damped, omega = j s
    (s > 0): decaying, non-oscillating modes."""
    for m in paper_spectrum.modes:
        assert m.omega.real == 0.0 and m.omega.imag > 0 and m.kind == "fluid"


def test_vacuum_limit_first_30_modes():
    """immersion = 0: the classical clamped-free cantilever to 1e-10, modes 1..30. Each mode is
    searched in its own box; the count in the box must be exactly one."""
    p = TankParameters(immersion=0.0)
    model = TankModel(p)
    worst = 0.0
    for k in range(1, 31):
        exact = angular_frequency(k, p.E, p.width, p.thickness, p.rho_beam, p.length)
        box = Box(0.97 * exact, 1.02 * exact, -0.011 * exact, 0.013 * exact)
        modes, counted, found = search_box(p, box, None, model)
        assert counted == found == 1, k
        worst = max(worst, abs(modes[0].omega - exact) / exact)
    assert worst < 1e-10, worst


def test_position_off_centre_gives_certified_spectrum():
    spectrum = solve(TankParameters(position=0.007), 6)
    assert spectrum.counted == spectrum.found and len(spectrum.modes) == 6


def test_kind_by_continuation_to_zero_coupling():
    """Off centre and at low viscosity, n = 2 has a coupled beam mode below the in-vacuo
    633.3 rad/s; continued to zero load it ends on the cantilever's first mode: 'beam'.
    The purely damped low roots (of n = 1, 2) end on the fluid factor: 'fluid'."""
    from beamgen.paper.continuation import classify

    p = TankParameters(position=0.0071, viscosity=0.01)
    modes, counted, found = search_box(p, Box(300, 1000, -0.1, 300), 2)
    assert counted == found == 1
    beam = modes[0]
    assert 550 < beam.omega.real < 633 and beam.omega.imag > 0  # lowered and damped by the fluid
    low = solve(p, 3, n_max=2).modes
    assert all(m.omega.real == 0 for m in low)
    assert classify(p, [beam] + low) == ["beam", "fluid", "fluid", "fluid"]


def test_default_index_range_ends_with_empty_indices(paper_spectrum):
    """Without --n-max the search runs past default_n_max until three consecutive
    indices hold no root: no reported root has one of the last three indices searched."""
    from beamgen.paper.solver import default_n_max

    assert paper_spectrum.n_max >= default_n_max(paper_spectrum.parameters, paper_spectrum.radius)
    assert max(m.n for m in paper_spectrum.modes) <= paper_spectrum.n_max - 3


@pytest.mark.parametrize("position, n_max, upto", [(0.0102, 10, 40), (0.0071, 10, 90)])
def test_no_roots_far_beyond_the_default_index_range(position, n_max, upto):
    """Evidence for the default index range, by the screening count that certifies a tail
    (every index and box in one batch): in the default region of R = 100 rad/s no index from 7
    up to four times the default range (10, the regular one) holds a root with the beam at
    the centre, nor up to nine times it with the beam off centre; it flags 1..6, which do."""
    from beamgen.paper.solver import default_n_max, region_boxes, screen

    p = TankParameters(position=position)
    R = 100.0
    boxes = region_boxes(p, R)
    assert default_n_max(p, R) == n_max
    assert screen(p, boxes, list(range(1, upto + 1))) == [1, 2, 3, 4, 5, 6]


def test_unloaded_index_repeats_the_cantilever_and_counts_as_empty():
    """With the beam at the centre, odd n put no load on it: D(.; n) holds the in-vacuo
    633.3 rad/s root exactly, and the stopping rule counts it as a copy, not as a root of
    the index (otherwise every odd n would keep the search going up to n = 400). A loaded
    index (even n, or the beam off centre) has no copies."""
    from dataclasses import replace

    from beamgen.paper.solver import unloaded_copies

    centred = TankParameters()
    p = centred
    vacuum = angular_frequency(1, p.E, p.width, p.thickness, p.rho_beam, p.length)
    box = Box(0.95 * vacuum, 1.05 * vacuum, -1.0, 40.0)
    for n in (1, 3):
        modes, counted, found = search_box(centred, box, n)
        assert counted == found == 1 and abs(modes[0].omega / vacuum - 1) < 1e-10
        assert unloaded_copies(centred, n, modes) == 1
    assert unloaded_copies(centred, 2, modes) == 0
    assert unloaded_copies(replace(centred, position=0.0071), 1, modes) == 0


def test_screening_count_agrees_with_the_full_count():
    """search_box settles an empty box by a count with the quasi-static points in float64 up
    to SCREEN_RATIOS. Immersed 3 mm, n = 80 (nu beta^2 = 15724 1/s, so the region R = 200 is
    quasi-static), the beam placed at cot(beta x0) = 0.01 (a root at about 99j rad/s) and
    at -0.01 (none): the screen's count is zero exactly where the count with every
    quasi-static point in mpmath is."""
    import math
    from dataclasses import replace

    from beamgen.paper.solver import region_boxes, screen
    from beamgen.roots import winding_number

    base, R, n = TankParameters(immersion=0.003), 200.0, 80
    beta = n * math.pi / base.tank_width
    empty = []
    for c in (0.01, -0.01):
        p = replace(base, position=math.atan2(1, c) / beta)
        model = TankModel(p)
        for box in region_boxes(p, R):
            full = winding_number(model.characteristic().at(n), box.vertices()).count
            assert (screen(p, [box], [n]) == []) == (full == 0), (c, box)
            empty.append(full == 0)
    assert not all(empty) and any(empty)


@pytest.mark.parametrize("n", [20, 40, 80, 160])
def test_float64_keeps_its_digits_up_to_the_screening_ratios(n):
    """What the screen relies on: at nu beta^2/|omega| = SCREEN_RATIOS[0] the plain float64 D
    is within 1e-3 of the D whose quasi-static points are redone (measured: <= 8e-5), and at
    SCREEN_RATIOS[1] the quasi-static form's D within 1e-3 (measured: <= 1.3e-5 here, at
    n = 40; 4e-4 at worst, n = 20 immersed 10.2 mm). A count needs it below 1."""
    import math

    import numpy as np

    from beamgen.paper.box_search import SCREEN_RATIOS

    p = TankParameters(immersion=0.003, position=0.0071)
    plain, form = SCREEN_RATIOS
    exact = TankModel(p, mpmath_ratio=1.0)  # every quasi-static point by the mpmath twin
    for ratio, fast, tolerance in ((plain, TankModel(p, quasi_static_ratio=math.inf), 1e-3),
                                   (form, TankModel(p, mpmath_ratio=math.inf), 1e-3)):
        scale = p.viscosity / p.rho_fluid * (n * math.pi / p.tank_width) ** 2 / ratio
        omega = scale * np.array([1j, 0.6 + 0.8j, 1.0])
        error = np.exp(fast.characteristic().log(omega, n) - exact.characteristic().log(omega, n)) - 1
        assert np.max(np.abs(error)) < tolerance, ratio


def test_log_and_derivative_together_equal_each_alone():
    """log_and_dlog of the characteristic (one evaluation of M9 for both, what the contour
    tracking uses) gives log D and D'/D of the separate calls, plain, quasi-static and
    mpmath points alike (n = 30: nu beta^2 = 2219 1/s)."""
    import numpy as np

    model = TankModel(TankParameters(position=0.0071))
    omega = np.array([5.0 + 3j, 0.01 + 20j, 2.0 + 0.5j, 0.05j, 300.0 + 1j])
    D = model.characteristic()
    log_d, dlog_d = D.log_and_dlog(omega, 30)
    assert np.allclose(log_d, D.log(omega, 30), rtol=1e-13, atol=0)
    assert np.allclose(dlog_d, D.dlog(omega, 30), rtol=1e-13, atol=0)
