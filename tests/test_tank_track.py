"""The coupled tank model's searches beyond one box: the lowest modes of a growing square
(beamgen.tank.solver.lowest), the tank factors near omega = 0 and off the axis, and the
continuation of its modes (beamgen.tank.track), whose step certificate must catch a jump."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from beamgen.parameters import TankParameters
from beamgen.roots import Box, batched_newton, winding_number
from beamgen.tank import accuracy, certificate, solver
from beamgen.tank.accuracy import error_estimates, finer
from beamgen.tank.model import CoupledModel
from beamgen.tank.operator import Operator, Resolution
from beamgen.tank.track import TankPoint, track
from beamgen.tracking import disk_radii

PAPER = TankParameters()
COARSE = Resolution(4, 16, 10)


@pytest.mark.parametrize("n", [1, 5, 20, 60, 150])
def test_tank_factor_has_no_zero_at_the_origin(n):
    """det M_n has a double zero at omega = 0 (q = beta_n), which f_n divides out: a square of
    half-side nu beta_n^2/2 around the origin (below index n's lowest tank mode, near 0.91
    nu beta_n^2) holds no zero of f_n. With omega in place of omega^2 it would hold one."""
    h = 0.5 * PAPER.kinematic_viscosity * (n * np.pi / PAPER.tank_width) ** 2
    f = certificate._tank_factor(PAPER, n, cut=False).at(None)
    assert winding_number(f, Box(-h, h, -h, h).vertices()).count == 0


def test_both_forms_of_the_tank_factors_count_the_same_off_the_axis():
    """Off the imaginary axis F may leave out exp(q H): the box around the first beam mode holds
    one zero either way."""
    box = Box(150.0, 400.0, 5.0, 60.0)
    counts = [winding_number(CoupledModel(PAPER, COARSE, 4, cut=cut).characteristic().at(None),
                             box.vertices()).count for cut in (False, True)]
    assert counts == [1, 1] and certificate.off_axis(box) and not certificate.off_axis(Box(-1.0, 1.0, 1.0, 2.0))


def test_lowest_modes_grow_the_square_by_strips_until_enough_lie_within():
    """From a reach of 10 1/s (one mode within) the square grows to 22.5 (three): five boxes,
    every one certified, and the modes those of one search of the whole square."""
    resolution = COARSE.reaching(PAPER, 40.0)  # one operator, the rest's cut for the largest square
    found = solver.lowest(PAPER, 3, resolution, reach=10.0)
    assert found.certificate_complete and found.reach == pytest.approx(22.5) and len(found.boxes) == 5
    whole = solver.solve(PAPER, Box(-0.1, 22.5, -0.1, 22.5), resolution)
    assert [m.omega for m in found.modes] == pytest.approx([m.omega for m in whole.modes[:3]], rel=1e-9)
    assert all(abs(m.omega) <= found.reach for m in found.modes)


def test_lowest_stops_at_an_incomplete_box(monkeypatch):
    """A box whose certificate fails ends the search: the result says so, and is not grown past."""
    original = solver.solve

    def lossy(*args, **kwargs):
        solution = original(*args, **kwargs)
        c = solution.certificate
        return replace(solution, certificate=replace(c, found=c.found - 1) if c.found else c)

    monkeypatch.setattr(solver, "solve", lossy)
    found = solver.lowest(PAPER, 3, COARSE, reach=10.0)
    assert not found.certificate_complete and len(found.boxes) == 1


def test_the_step_certificate_catches_a_jump_to_the_neighbouring_mode():
    """Two of the paper's modes lie 0.82 1/s apart (20.04j, 20.86j). A root reached from a
    prediction near it counts 1 in its disk; the same root reached from a prediction near its
    neighbour counts both, and so does a root that moved from its neighbour's place."""
    point = TankPoint(PAPER, [COARSE], passive=False)
    modes = solver.solve(PAPER, Box(-1.0, 1.0, 19.5, 21.5), COARSE).modes
    a, b = (np.array([m.omega]) for m in modes)
    rows = np.array([0])
    near = point.count(a, disk_radii(a + 0.1 * (b - a), a, a), rows)
    jumped = point.count(a, disk_radii(b + 0.1 * (a - b), a, a), rows)
    moved = point.count(a, disk_radii(a, b, a), rows)
    assert near.tolist() == [1] and jumped[0] >= 2 and moved[0] >= 2


@pytest.mark.parametrize("n_max, status", [(3, "layer-unresolved"), (40, "ok")])
def test_the_first_beam_mode_is_continued_in_viscosity_to_an_independent_solve(n_max, status):
    """Every step certified, the end equal to a search of its own; with n_max = 3 the series
    stops short of the Stokes layer (layer_resolution 0.3-0.42 over 0.1-0.2 Pa s, 4 with n_max = 40),
    and every point says so."""
    resolution = Resolution(4, 32, n_max)
    start = solver.solve(PAPER, Box(150.0, 400.0, 5.0, 60.0), resolution).modes
    values = np.geomspace(0.1, 0.2, 4)
    result = track(PAPER, "viscosity", values, np.array([m.omega for m in start]), resolution)
    omega, found = result.omega, result.status
    assert (found == status).all()
    end = solver.solve(replace(PAPER, viscosity=0.2), Box(150.0, 400.0, 5.0, 80.0), resolution).modes
    assert len(end) == 1 and abs(omega[-1, 0] / end[0].omega - 1) < 1e-9


def test_a_step_whose_operator_is_not_shown_passive_is_not_certified(monkeypatch):
    """The sweep checks each step's passivity margin: with the margin made negative above
    0.15 Pa s on purpose, those steps are marked not-passive and carry no root, the others
    stay certified."""
    resolution = Resolution(4, 32, 40)
    start = solver.solve(PAPER, Box(150.0, 400.0, 5.0, 60.0), resolution).modes
    real = Operator.passivity_margin
    monkeypatch.setattr(Operator, "passivity_margin",
                        lambda self: -1e-6 if self.parameters.viscosity > 0.15 else real(self))
    values = np.geomspace(0.1, 0.2, 4)
    result = track(PAPER, "viscosity", values, np.array([m.omega for m in start]), resolution)
    omega, found = result.omega, result.status
    assert found[:, 0].tolist() == ["ok", "ok", "not-passive", "not-passive"]
    assert np.isfinite(omega[:2]).all() and np.isnan(omega[2:]).all()


def test_error_estimates_track_the_distance_to_a_much_finer_resolution():
    """The estimate (the move at 2 more functions, 1.5x the points, 2x the indices) of the five
    lowest modes at (6, 32, 25) lies within a factor 3 of each mode's move to (10, 96, 200)."""
    resolution = Resolution(6, 32, 25)
    roots = np.array([m.omega for m in solver.solve(PAPER, Box(-1.0, 1.0, 1.0, 26.0), resolution).modes])
    estimates = error_estimates(PAPER, resolution, roots)
    fine = CoupledModel(PAPER, Resolution(10, 96, 200))
    moved, ok = batched_newton(lambda w, rows: fine.log_and_dlog(w)[1], roots, 1e-13, 1e-8, 30)
    distance = np.abs(moved / roots - 1)
    assert roots.size == 5 and ok.all() and np.all(estimates < 3 * distance) and np.all(distance < 3 * estimates)


def test_the_estimate_stops_newton_at_a_share_of_its_move(monkeypatch):
    """Newton on the finer resolution stops at ESTIMATE_SHARE of its first step: the estimates
    of the five lowest modes at (6, 32, 25) are those of a Newton run to 1e-13, to 1%, from
    fewer evaluations of T."""
    resolution = Resolution(6, 32, 25)
    roots = np.array([m.omega for m in solver.solve(PAPER, Box(-1.0, 1.0, 1.0, 26.0), resolution).modes])
    points = []
    original = CoupledModel.log_and_dlog
    monkeypatch.setattr(CoupledModel, "log_and_dlog", lambda self, w: (points.append(np.size(w)), original(self, w))[1])
    quick, evaluations = error_estimates(PAPER, resolution, roots), sum(points)
    monkeypatch.setattr(accuracy, "ESTIMATE_SHARE", 0.0)
    points.clear()
    full = error_estimates(PAPER, resolution, roots)
    assert np.all(np.abs(quick / full - 1) < 1e-2) and evaluations < sum(points)


def test_an_estimate_that_cannot_be_paired_with_its_finer_mode_is_infinite():
    """A root is paired with the finer mode Newton reaches from it only if that lies nearer it
    than half the distance to the next root: a second root put 1e-6 beside the lowest mode
    (as a coarse pair of modes too close to tell apart would be) leaves neither paired."""
    resolution = Resolution(6, 32, 25)
    lowest_root = solver.solve(PAPER, Box(-1.0, 1.0, 1.0, 8.0), resolution).modes[0].omega
    estimates = error_estimates(PAPER, resolution, np.array([lowest_root, lowest_root * (1 + 1e-6)]))
    assert np.isinf(estimates).all()
    assert np.isfinite(error_estimates(PAPER, resolution, np.array([lowest_root]))).all()


def test_the_finer_resolution_refines_a_coarse_rest_up_to_the_default_and_keeps_the_default():
    coarse = Resolution(6, 32, 12, cut=300.0, whole=4.0, per_decade=8)
    refined = finer(coarse)
    assert (refined.size, refined.points, refined.n_max) == (8, 48, 24)
    assert (refined.whole, refined.cut, refined.per_decade) == (8.0, 600.0, 15)
    default = Resolution(cut=300.0)
    assert (finer(default).whole, finer(default).cut, finer(default).per_decade) == (default.whole, 300.0, 15)


def test_the_estimate_holds_the_move_of_a_coarse_rest(monkeypatch):
    """With the basis, quadrature and series held, the estimate is the mode's move when the
    rest alone is refined: in water at n_max 100, a grid of 8 points a decade moves beam mode 1
    by about 1e-5 from the default's 15, and its cut at 4 Stokes wavenumbers in place of 8."""
    water = TankParameters(viscosity=1e-3, rho_fluid=1000.0)
    coarse = Resolution(8, 32, 100, whole=4.0, per_decade=8).reaching(water, 4000.0)
    model = CoupledModel(water, coarse)
    root, ok = batched_newton(lambda w, rows: model.log_and_dlog(w)[1], np.array([263.4 + 3.6j]), 1e-13, 1e-10, 40)
    refined = CoupledModel(water, replace(coarse, whole=8.0, cut=2 * coarse.cut, per_decade=15))
    moved, _ = batched_newton(lambda w, rows: refined.log_and_dlog(w)[1], root, 1e-13, 1e-10, 40)
    for name, value in (("FINER_BASIS", 0), ("FINER_POINTS", 1.0), ("FINER_INDICES", 1)):
        monkeypatch.setattr(accuracy, name, value)
    estimate = error_estimates(water, coarse, root)[0]
    assert ok[0] and 3e-6 < estimate < 1e-4
    assert estimate == pytest.approx(abs(moved[0] / root[0] - 1), rel=1e-3)


def test_a_tolerance_takes_the_coarsest_resolution_that_meets_it():
    """--tolerance climbs TOLERANCE_LADDER: the resolution it stops at has every error estimate
    within the tolerance, and the one below it does not; the summary and settings say so."""
    from beamgen.spectrum import TOLERANCE_LADDER, _tank_search, solve

    tolerance = 1e-5  # the 4 lowest modes' largest estimate: 3.7e-5 at (6, 32), 7.1e-6 at (8, 48)
    spectrum = solve(TankParameters(), model="tank", modes=4, tolerance=tolerance, verify=False)
    rung = [r[:2] for r in TOLERANCE_LADDER].index((spectrum.settings["basis"], spectrum.settings["quadrature"]))
    assert rung > 0 and spectrum.settings["tolerance"] == tolerance and spectrum.complete
    assert max(m.error_estimate for m in spectrum.modes) <= tolerance
    assert spectrum.settings["n_max"] >= TOLERANCE_LADDER[rung][2]  # the rung's series, raised to cover the layer
    size, points, *series = TOLERANCE_LADDER[rung - 1]
    below = _tank_search(TankParameters(), 4, None, size, points, None, tuple(series))
    assert below.worst > tolerance
    assert f"tolerance {tolerance:g}: basis {spectrum.settings['basis']}" in spectrum.summary


def test_a_tolerance_out_of_reach_is_said(monkeypatch):
    from beamgen import spectrum

    monkeypatch.setattr(spectrum, "TOLERANCE_LADDER", ((6, 32, 12, 4.0, 8),))
    result = spectrum.solve(TankParameters(), model="tank", modes=2, tolerance=1e-9, verify=False)
    assert "tolerance 1e-09 NOT reached" in result.summary and result.settings["basis"] == 6
