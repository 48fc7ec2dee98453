"""Continuation along viscosity: tracked roots equal an independent solve at the end point."""

from __future__ import annotations

import csv
from dataclasses import replace

import numpy as np

from beamgen import TankParameters
from beamgen.paper.continuation import track, write_csv
from beamgen.paper.solver import search_box, solve
from beamgen.roots import Box


def test_tracked_roots_match_independent_solve(tmp_path):
    start = TankParameters(viscosity=0.1, position=0.0071)
    modes = solve(start, 4).modes
    values = np.geomspace(0.1, 0.5, 25)
    result = track(start, "viscosity", values, modes)
    assert result.certified.all()
    end = replace(start, viscosity=0.5)
    for k, mode in enumerate(modes):
        w = result.omega[-1, k]
        box = Box(w.real - 0.05 * abs(w) - 1e-3, w.real + 0.05 * abs(w), w.imag * 0.95, w.imag * 1.05)
        found, counted, located = search_box(end, box, mode.n)
        assert counted == located == 1
        assert abs(found[0].omega - w) <= 1e-10 * abs(w)
    path = tmp_path / "sweep.csv"
    write_csv(result, path)
    rows = list(csv.DictReader(open(path)))
    assert len(rows) == 25 * 4 and {r["status"] for r in rows} == {"ok"}
    assert set(rows[0]) == {"viscosity", "mode", "n", "omega_re", "omega_im", "frequency_hz", "quality_factor",
                            "status"}


def test_coarse_steps_are_split_until_newton_converges():
    """Five viscosities over 0.05-0.2 Pa s are too far apart for Newton from the secant
    predictor alone; halving the failing steps reaches every point, on the same roots as a
    25-point track."""
    start = TankParameters(viscosity=0.05)
    modes = solve(start, 3).modes
    coarse = track(start, "viscosity", np.geomspace(0.05, 0.2, 5), modes)
    fine = track(start, "viscosity", np.geomspace(0.05, 0.2, 25), modes)
    assert coarse.certified.all() and fine.certified.all()
    assert np.max(np.abs(coarse.omega[-1] / fine.omega[-1] - 1)) < 1e-10


def test_step_certificate_flags_a_jump_to_another_branch():
    """The step's disk (radius twice the larger of the root's distances from the prediction and
    from the mode's last root) holds one zero when Newton lands on the zero nearest the
    prediction, and more when it lands on a farther zero of the same n, or when the mode came
    from that zero: a jump between branches cannot pass as certified."""
    from beamgen.paper.continuation import PaperPoint
    from beamgen.tracking import disk_radii

    start = TankParameters(viscosity=0.1)
    modes = [m for m in solve(start, 8).modes if m.n == 2][:2]
    assert len(modes) == 2
    a, b = (np.array([m.omega]) for m in modes)
    point, rows = PaperPoint(start, np.array([2])), np.array([0])
    near = point.count(a, disk_radii(a + 0.1 * (b - a), a, a), rows)
    jumped = point.count(a, disk_radii(b + 0.1 * (a - b), a, a), rows)
    moved = point.count(a, disk_radii(a, b, a), rows)
    assert near.tolist() == [1] and jumped[0] >= 2 and moved[0] >= 2
