"""The coupled model's flow (beamgen.tank.flow) against the FEM's velocity, and its boundary
conditions."""

from __future__ import annotations

import numpy as np
import pytest

from beamgen import TankParameters
from beamgen.fem.eigen import inverse_iteration
from beamgen.fem.fields import velocity_at
from beamgen.fem.model import assemble
from beamgen.tank.flow import flow
from beamgen.tank.operator import Operator
from beamgen.tank.solver import lowest


@pytest.fixture(scope="module")
def case():
    """The paper's case: its operator and two lowest modes, one that moves the beam (1) and one
    that leaves it at rest (2)."""
    p = TankParameters()
    return p, Operator(p), [m.omega for m in lowest(p, 2).modes]


def test_flow_is_the_fems_velocity_away_from_the_beam(case):
    """At 56 points of the tank off the beam's line (at least 2 mm from it), the velocity of
    modes 1 and 2 equals the FEM's (32 cells, its mode by inverse iteration from the coupled
    model's omega) up to one complex factor, to 1%: the FEM at 32 cells is itself 0.1% off in
    omega, and the two fields agree to 0.1% and 0.4% (docs/coupled_model.md)."""
    p, operator, omegas = case
    x = np.linspace(0.001, p.tank_width - 0.001, 9)
    x = x[np.abs(x - p.position) >= 0.002]
    y = np.linspace(0.001, p.tank_depth - 0.001, 7)
    points = np.vstack([a.ravel() for a in np.meshgrid(x, y)])
    pencil = assemble(p, 32)
    for omega in omegas:
        reference = inverse_iteration(pencil, 1j * omega)
        assert abs(reference.omega / omega - 1) < 2e-3
        ours = flow(operator, omega, x, y)
        mine = np.concatenate([ours.vx.ravel(), ours.vy.ravel()])
        theirs = np.concatenate(velocity_at(pencil, reference, points))
        factor = np.vdot(mine, theirs) / np.vdot(mine, mine)
        assert np.linalg.norm(factor * mine - theirs) <= 1e-2 * np.linalg.norm(theirs)


def test_no_slip_at_the_bottom_and_slip_at_the_walls(case):
    """v = 0 at the bottom (the reflections meet the tank's conditions) and vx = 0 at the
    side walls, for both modes; the largest |v| on the grid is 1."""
    p, operator, omegas = case
    x, y = np.linspace(0, p.tank_width, 21), np.linspace(0, p.tank_depth, 21)
    for omega in omegas:
        field = flow(operator, omega, x, y, 50, 128)
        assert max(np.abs(field.vx).max(), np.abs(field.vy).max()) == pytest.approx(1.0)
        assert np.abs(field.vx[0]).max() < 1e-9 and np.abs(field.vy[0]).max() < 1e-9
        assert np.abs(field.vx[:, [0, -1]]).max() < 1e-12


def test_the_scaling_picks_the_same_point_of_a_symmetric_flow(case):
    """Mode 2 (the beam at rest) is mirror-symmetric: its largest |v| sits at two mirror points,
    equal to rounding. The scaling takes the first of them, so that two series lengths give the
    same flow, not its negative (the two differ by the series' error, 7e-4 here, not by 2)."""
    p, operator, omegas = case
    x, y = np.linspace(0, p.tank_width, 21), np.linspace(0, p.tank_depth, 21)
    coarse, fine = flow(operator, omegas[1], x, y, 50, 128), flow(operator, omegas[1], x, y, 100, 256)
    assert np.abs(coarse.psi - fine.psi).max() <= 1e-2 * np.abs(fine.psi).max()
