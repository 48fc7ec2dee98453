"""The 2-D model's series beyond n_max (beamgen.tank.rest): its unsteady rest stands for the
indices it replaces, is first order in omega near 0, has its ball twin, and puts double poles
(tank modes of wavenumbers the tank does not have) in det T, which a certified search must keep
out of its box, and which must show where it does not."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from beamgen.parameters import TankParameters
from beamgen.roots import Box, Characteristic, batched_newton, winding_number
from beamgen.tank import precise
from beamgen.tank.certificate import _tank_factor
from beamgen.tank.model import CoupledModel, tank_factor
from beamgen.tank.operator import Operator, Resolution
from beamgen.tank.solver import solve

PAPER = TankParameters()
WATER = TankParameters(viscosity=1e-3, rho_fluid=1000.0)
BEAM_MODES = (263.4 + 3.6j, 3155.5 + 10.4j)  # water's two beam modes


def _without_rest(operator: Operator) -> Operator:
    operator.rest.kinds = ()  # fluid_block then adds nothing beyond n_max
    return operator


@pytest.mark.parametrize("omega", BEAM_MODES)
def test_the_rest_stands_for_the_indices_beyond_n_max(omega):
    """In water T at n_max 100 (the series' last wavenumber 0.6-1.9 of the Stokes layer's) with
    the rest is T at n_max 1600 to 2e-5-8e-5 of its largest entry; without the rest (the steady
    sum alone beyond n_max) 30-500 times as far."""
    resolution = Resolution(8, 32, 100).reaching(WATER, 4000.0)
    reference = Operator(WATER, Resolution(8, 32, 1600).reaching(WATER, 4000.0)).matrix(omega)[0]
    scale = np.abs(reference).max()
    kept = np.abs(Operator(WATER, resolution).matrix(omega)[0] - reference).max() / scale
    left = np.abs(_without_rest(Operator(WATER, resolution)).matrix(omega)[0] - reference).max() / scale
    assert kept < 1e-4 and left > 30 * kept


def test_the_rest_is_first_order_in_omega_near_zero_and_its_derivative_is_its_value_s():
    """Where |omega|/nu is small against the grid's k^2 the rest is its first-order part:
    doubling omega doubles it (to 1%: its second-order part is |omega|/(nu k^2), 4e-3 at the
    first node). dT/domega of the rest is its value's derivative (central differences). The cut
    is from a region of |omega| <= 40: far below the region's reach the whole terms lose digits
    (at a ten-thousandth of it they are wrong: beamgen.tank.rest)."""
    operator = Operator(WATER, Resolution(8, 32, 100).reaching(WATER, 40.0))
    rest = operator.rest
    assert rest.wavenumbers.size > 5  # whole terms below the cut
    small = rest.values(np.array([0.5j, 1j]))
    for value, _ in small.values():
        assert np.abs(value[1] - 2 * value[0]).max() <= 1e-2 * np.abs(value[1]).max()
    h = 1e-3
    for block, (_, dvalue) in rest.values(np.array([263.4 + 3.6j])).items():
        ahead, behind = (rest.values(np.array([263.4 + 3.6j + d]))[block][0] for d in (h, -h))
        assert np.abs((ahead - behind) / (2 * h) - dvalue).max() <= 1e-6 * np.abs(dvalue).max()


@pytest.mark.parametrize("position", [None, 0.003])
def test_the_ball_twin_takes_the_rest_s_whole_terms(position):
    """tank.precise recomputes the rest in balls, its whole terms through the plate's ball twin of
    the kernel at a wavenumber: T agrees with the fast path to rounding where the rest has whole
    terms (the cut from a region of |omega| <= 400: whole terms far beyond the Stokes
    wavenumber lose (k/k_s)^2 of their digits), at the centre and off it (every block, the
    alternating part's node too), and the rest is a part of T the balls would miss without them."""
    water = WATER if position is None else replace(WATER, position=position)
    operator = Operator(water, Resolution(4, 32, 15).reaching(water, 400.0))
    assert operator.rest.wavenumbers.size > 5 and len(operator.rest.kinds) == (2 if position is None else 4)
    omega = 263.4 + 3.6j
    fast = operator.matrix(omega)[0]
    slow = np.array(precise.as_mpmath(precise.matrix(operator, omega)).tolist(), dtype=complex)
    assert np.abs(slow - fast).max() <= 1e-12 * np.abs(fast).max()
    without = _without_rest(Operator(water, Resolution(4, 32, 15).reaching(water, 400.0))).matrix(omega)[0]
    assert np.abs(without - fast).max() > 1e-4 * np.abs(fast).max()


@pytest.mark.parametrize("position", [0.007, 0.003])
def test_off_centre_the_alternating_part_keeps_the_short_series_as_accurate_as_at_the_centre(position, monkeypatch):
    """Off the centre the x-weights alternate along the lattice (the side walls' images): with
    their leading term (Abel's summation by parts) beam mode 1 in water at n_max = the Stokes
    wavenumber (layer resolution 1) lies within 5e-5 in Q of n_max 6 times as long, as at the
    centre (5.6e-5); with that term taken out, 4.4e-4 off at 7 mm from the wall, 2.0e-3 at 3 mm."""
    from beamgen.tank import rest

    water = replace(WATER, position=position)
    z = 263.4 + 3.6j
    short = math.ceil(water.tank_width / math.pi * math.sqrt(abs(z) / water.kinematic_viscosity))

    def quality(n_max: int) -> float:
        model = CoupledModel(water, Resolution(8, 32, n_max).reaching(water, 1.3 * abs(z)))
        roots, ok = batched_newton(lambda w, rows: model.log_and_dlog(w)[1], np.array([z]), 1e-13, 1e-10, 60)
        assert ok[0]
        return roots[0].real / (2 * roots[0].imag)

    reference = quality(6 * short)
    assert abs(quality(short) / reference - 1) < 5e-5
    monkeypatch.setattr(rest, "ALTERNATING", {block: (0.0, 0.0) for block in rest.ALTERNATING})
    assert abs(quality(short) / reference - 1) > 3e-4


COARSE = Resolution(4, 16, 10).reaching(PAPER, 500.0)  # n_max 10: the rest's whole terms from index 11 up


def _node_mode(operator: Operator) -> tuple[float, complex]:
    """The rest's first node (as an index) and its lowest tank mode."""
    node = float(operator.rest.wavenumbers[0] * PAPER.tank_width / np.pi)
    root, ok = batched_newton(lambda w, rows: tank_factor(PAPER, w, node)[1], np.array([271.39j]), 1e-14, 1e-10,
                              40)
    assert ok[0]
    return node, complex(root[0])


def test_each_node_of_the_rest_is_a_double_pole_of_det_T_with_zeros_of_its_own():
    """The rest's xx and yy blocks carry a node's tank mode with residues X X^T and Y Y^T, with
    no xy part to join them as an index's term does: around the first node's lowest tank mode
    det T (times the beam's factor) winds -2 and the node's tank factor +1; and beside it the
    coupled model has two zeros that are not the tank's (F with the node's factor squared
    counts them), which is why the rest's nodes are kept out of a search, not cancelled."""
    operator = Operator(PAPER, COARSE)
    node, mode = _node_mode(operator)
    assert COARSE.n_max < node < COARSE.n_max + 2
    model = CoupledModel(PAPER, COARSE, operator=operator)
    tiny = Box(mode.real - 1e-3, mode.real + 1e-3, mode.imag - 1e-3, mode.imag + 1e-3)
    assert winding_number(model.characteristic().at(0), tiny.vertices()).count == -2
    assert winding_number(_tank_factor(PAPER, node, False).at(None), tiny.vertices()).count == 1

    def both(w, _):
        log, dlog = model.log_and_dlog(w, COARSE.n_max)
        factor, dfactor = tank_factor(PAPER, w, node)
        return log + 2 * factor, dlog + 2 * dfactor

    squared = Characteristic(lambda w, p: both(w, p)[0], lambda w, p: both(w, p)[1], both).at(None)
    box = Box(-1.0, 1.0, mode.imag - 3.0, mode.imag + 3.0)
    assert winding_number(squared, box.vertices()).count == 2


def test_a_box_that_holds_a_node_s_tank_modes_is_not_certified_and_the_automatic_series_clears_it():
    """Above the rest's first node's lowest tank mode a box on the imaginary axis at n_max 10
    holds it: the certificate counts it among the rest's tank modes and fails. The automatic
    n_max (Resolution.covering with the box's top) holds every index with tank modes there and
    leaves the nodes' above it: certified."""
    node, mode = _node_mode(Operator(PAPER, COARSE))
    box = Box(-1.0, 1.0, mode.imag - 3.0, mode.imag + 3.0)
    held = solve(PAPER, box, COARSE)
    assert not held.certificate_complete and held.certificate.rest_modes >= 1
    automatic = solve(PAPER, box)
    assert automatic.certificate_complete and automatic.certificate.rest_modes == 0


def test_the_command_line_says_the_rest_holds_tank_modes_and_exits_1(capsys):
    """The same box from the command line at n_max 10: the summary names the rest's tank modes
    and asks for a longer series, and the run is incomplete (exit 1), not an empty contour."""
    from beamgen.cli import main

    node, mode = _node_mode(Operator(PAPER, COARSE))
    code = main(["solve", "--basis", "4", "--quadrature", "16", "--n-max", "10", "--no-verify",
                 f"--contour=-1:1:{mode.imag - 3.0:.4f}:{mode.imag + 3.0:.4f}"])
    out = capsys.readouterr().out
    assert code == 1 and "the series' rest holds 1 tank mode there: raise --n-max" in out and "INCOMPLETE" in out
