"""Mode shapes and fluid fields: the boundary conditions they were built to satisfy."""

from __future__ import annotations

import numpy as np
import pytest

from beamgen import TankParameters
from beamgen.cantilever import eigenvalue
from beamgen.paper.shapes import mode_shape
from beamgen.paper.solver import solve


@pytest.fixture(scope="module")
def case():
    p = TankParameters(position=0.0071)
    spectrum = solve(p, 4)
    return p, spectrum.modes


def test_fluid_field_no_slip_bottom_and_slip_walls(case):
    """(6)-(7): v = 0 at y = 0; vx = 0 at x = 0 and x = L."""
    p, modes = case
    for m in modes:
        shape = mode_shape(p, m.omega, m.n)
        scale = max(np.abs(shape.vx).max(), np.abs(shape.vy).max())
        assert np.abs(shape.vx[0]).max() <= 1e-9 * scale and np.abs(shape.vy[0]).max() <= 1e-9 * scale
        assert np.abs(shape.vx[:, [0, -1]]).max() <= 1e-9 * scale


def test_mean_velocity_matching_38(case):
    """The ninth row: mean of vx(x0, y) over the wetted segment = j omega mean of u1."""
    p, modes = case
    for m in modes:
        # x0 = 7.1 mm is 71/204 of the width: 205 points across x put a column on it; 2041
        # along y resolve the mean
        shape = mode_shape(p, m.omega, m.n, points=4001, grid=(205, 2041))
        column = np.argmin(np.abs(shape.x_grid - p.position))
        assert abs(shape.x_grid[column] - p.position) < 1e-5  # grid passes through x0 closely
        wet = shape.y_grid >= p.tank_depth - p.immersion
        fluid = np.trapezoid(shape.vx[wet, column], shape.y_grid[wet]) / p.immersion
        beam_wet = shape.y <= p.tank_depth
        beam = 1j * m.omega * np.trapezoid(shape.u[beam_wet], shape.y[beam_wet]) / p.immersion
        # the mean is a small difference of a varying profile: compare on the profile's scale
        assert abs(fluid - beam) <= 1e-5 * np.abs(shape.vx[wet, column]).max()


def test_vacuum_mode_shape_is_the_cantilever():
    """immersion = 0, first mode: u(y) = cosh - cos - sigma (sinh - sin) of (beta l) s/l with s the
    distance from the clamp, sigma = (cosh + cos)/(sinh + sin)(beta l)."""
    p = TankParameters(immersion=0.0)
    spectrum = solve(p, 1)
    shape = mode_shape(p, spectrum.modes[0].omega, None)
    bl = float(eigenvalue(1))
    s = (shape.y[-1] - shape.y) / p.length
    sigma = (np.cosh(bl) + np.cos(bl)) / (np.sinh(bl) + np.sin(bl))
    exact = np.cosh(bl * s) - np.cos(bl * s) - sigma * (np.sinh(bl * s) - np.sin(bl * s))
    exact /= exact[0]
    assert np.allclose(shape.u, exact, atol=1e-9)
