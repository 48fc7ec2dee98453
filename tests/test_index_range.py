"""The default index range: the unloaded fluid factor, its surface roots, and the search
that uses them (beamgen.paper.index_range)."""

from __future__ import annotations

import math
import random
from dataclasses import replace

import mpmath
import pytest

from beamgen import TankParameters
from beamgen.generated_modules import load
from beamgen.paper.index_range import (
    NEAR_NODE_FACTOR,
    asymptotic_surface_rate,
    fluid_factor,
    near_node_indices,
    regular_n_max,
    surface_rates,
)
from beamgen.paper.solver import default_n_max, search, search_box
from beamgen.parameters import UNITS
from beamgen.roots import Box

SHALLOW = TankParameters(immersion=0.003)  # beam at the centre: the odd indices are unloaded


@pytest.mark.parametrize("n", [3, 11, 24])
def test_fluid_factor_is_the_generated_corner_entry(n):
    """g(r) of index_range is M9[8, 8] of the generated twin for an unloaded index, up to a
    factor free of omega (and the twin's scaling exp(-(q + beta) H)): the ratio is the same
    at random complex omega to 30 digits."""
    p = replace(SHALLOW, position=SHALLOW.tank_width / (2 * n))
    twin = load("tank_mp")
    rng = random.Random(n)
    with mpmath.workdps(60):
        nu = mpmath.mpf(p.viscosity) / p.rho_fluid
        arguments = list(p.as_arguments())
        arguments[list(UNITS).index("position")] = mpmath.mpf(p.tank_width) / (2 * n)  # cos(beta x0) = 0
        beta = n * mpmath.pi / p.tank_width
        h, t = beta * p.tank_depth, beta * (mpmath.mpf(p.tank_depth) - p.immersion)
        ratios = []
        for _ in range(4):
            omega = mpmath.mpc(rng.uniform(-50, 400), rng.uniform(-5, 400))
            q = mpmath.sqrt(beta**2 + 1j * omega / nu)
            corner = twin.augmented_matrix(omega, n, *arguments)[8, 8]
            ratios.append(corner / (fluid_factor(q / beta, h, t) * mpmath.exp(-(q + beta) * p.tank_depth)))
        assert max(abs(r / ratios[0] - 1) for r in ratios[1:]) < 1e-30


@pytest.mark.parametrize("n", [5, 7, 9, 11, 13])
def test_surface_rate_is_a_root_of_the_unloaded_index(n):
    """The predicted decay rate s is a root j s of D(.; n) to 1e-9, alone in a box around it."""
    (s,) = surface_rates(SHALLOW, n, 20.0, 100.0)
    modes, counted, found = search_box(SHALLOW, Box(-0.01 * s, 0.01 * s, 0.9 * s, 1.1 * s), n)
    assert counted == found == 1
    assert abs(modes[0].omega - 1j * s) < 1e-9 * s


def test_surface_rate_tends_to_its_asymptote():
    """s / (4 nu beta^2 D e^{-D}) -> 1 as D = beta d grows; the error falls with D."""
    errors = [abs(surface_rates(SHALLOW, n, 1e-6, 1e4)[0] / asymptotic_surface_rate(SHALLOW, n) - 1)
              for n in (9, 15, 21)]
    assert errors[0] > errors[1] > errors[2] and errors[2] < 0.01


def test_default_range_reaches_the_shallow_surface_roots():
    """Immersed 3 mm, R = 50 rad/s: the regular rule alone stops at n = 7, but the surface
    roots of the unloaded n = 11 and 13 (40.86 and 25.88 rad/s) lie in the region; the
    default range covers them and the search finds them."""
    R = 50.0
    assert regular_n_max(SHALLOW, R) == 7 and default_n_max(SHALLOW, R) >= 13
    spectrum = search(SHALLOW, R)
    assert spectrum.counted == spectrum.found
    for n in (11, 13):
        (s,) = surface_rates(SHALLOW, n, 1.0, R)
        assert any(m.n == n and abs(m.omega - 1j * s) < 1e-9 * s for m in spectrum.modes)


def test_regular_range_is_the_viscous_scale():
    """0.4 nu beta_n^2 <= R at n_max and not at n_max + 1."""
    p, R = TankParameters(), 100.0
    nu = p.viscosity / p.rho_fluid
    n = regular_n_max(p, R)
    assert 0.4 * nu * (n * math.pi / p.tank_width) ** 2 <= R < 0.4 * nu * ((n + 1) * math.pi / p.tank_width) ** 2


def test_near_node_indices_follow_the_stated_criterion():
    """Listed: loaded n beyond start with |cot(beta_n x0)| <= NEAR_NODE_FACTOR R/(nu beta_n^2); the exactly
    unloaded n (here x0/L = 0.45: n = 10, 30, 50, ...) and far-from-node n are not."""
    p = TankParameters(position=0.45 * 0.0204)
    R, start = 50.0, 7
    nu = p.viscosity / p.rho_fluid
    listed = near_node_indices(p, R, start, 400)
    for n in range(start + 1, 401):
        beta = n * math.pi / p.tank_width
        c = math.cos(beta * p.position) / math.sin(beta * p.position)
        near = abs(math.cos(beta * p.position)) > 1e-12 and abs(c) <= NEAR_NODE_FACTOR * R / (nu * beta**2)
        assert (n in listed) == near, n
    assert 30 not in listed and 12 in listed


def test_surface_rate_in_a_deep_tank_is_that_of_the_surface_layer():
    """With the tip 17 mm or more above the bottom, the bottom's share of g is e^{-2 beta a}
    (< 1e-25 here), so a 1 m deep tank gives the surface root of the 20.4 mm one. At h = beta H
    = 1694 this needs the cancellation-free form of g (terms of e^{2h} = e^{3388} combined)."""
    deep = replace(SHALLOW, tank_depth=1.0)
    (s,), (s_deep,) = surface_rates(SHALLOW, 11, 1.0, 100.0), surface_rates(deep, 11, 1.0, 100.0)
    assert abs(s_deep / s - 1) < 1e-12


def test_root_beyond_the_default_range_is_found_by_the_tail_count():
    """Immersed 3 mm with the beam at 7.1 mm, R = 50 rad/s: the regular and surface ranges
    stop at n = 17, and of n = 18..200 only n = 30 (cot(beta x0) = 0.19) holds a root in the
    region, 32.67j rad/s (studies/tail_count.py). The count of the tail flags n = 30
    alone, and its search finds the root."""
    from beamgen.paper.index_range import surface_n_max
    from beamgen.paper.solver import excluded_corner

    p, R = replace(SHALLOW, position=0.0071), 50.0
    assert max(regular_n_max(p, R), surface_n_max(p, excluded_corner(p) / 2, math.inf)) == 17
    spectrum = search(p, R)
    (root,) = [m for m in spectrum.modes if m.n == 30]
    assert root.omega.real == 0 and abs(root.omega.imag - 32.6655) < 1e-3 and root.residual < 1e-6
    assert spectrum.n_max < 30 and spectrum.tail_searched == (30,) and spectrum.screened_to == 400
    assert spectrum.counted == spectrum.found


def test_tail_end_covers_the_loaded_fraction():
    """The counted tail ends at 400, or later where LOADED_FRACTION nu beta_n^2 <= R holds
    further out (water at R = 2000 rad/s: n = 2053), and never beyond TAIL_CAP."""
    from beamgen.paper.index_range import INDEX_CAP, LOADED_FRACTION, TAIL_CAP, tail_end

    assert tail_end(TankParameters(), 100.0) == INDEX_CAP
    water, R = TankParameters(viscosity=1e-3, rho_fluid=1000.0), 2000.0
    n = tail_end(water, R)
    nu = water.viscosity / water.rho_fluid
    rate = [LOADED_FRACTION * nu * (k * math.pi / water.tank_width) ** 2 for k in (n, n + 1)]
    assert n == 2053 and rate[0] <= R < rate[1]
    assert tail_end(water, 1e9) == TAIL_CAP


def test_tail_screen_does_not_pass_a_far_index_with_a_root_in_the_region():
    """n = 400 with the beam placed at cot(beta x0) = 4.447e-5, just past where its pair of
    purely damped roots meets at omega = 0 (`studies/zero_crossing.py`): the root 26.17j lies
    in the region of R = 50. The screen does not pass the index (in float64 its contour does
    not resolve there) and the full search finds the root."""
    from beamgen.paper.solver import region_boxes, screen

    base, n = TankParameters(), 400
    p = replace(base, position=math.atan2(1, 4.447e-5) / (n * math.pi / base.tank_width))
    boxes = region_boxes(p, 50.0)
    assert screen(p, boxes, [n]) == [n]
    (root,) = [m for box in boxes for m in search_box(p, box, n)[0]]
    assert root.omega.real == 0 and abs(root.omega.imag - 26.1653) < 1e-3 and root.residual < 1e-6
