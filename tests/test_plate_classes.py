"""The 3-D plate model's symmetry classes (beamgen.plate): in the 2-D limit they give the 2-D
model's Table 1 and its modes off centre; in the cube their fluid modes are certified and the
certificate can fail; the shapes, the flow and `reproduce --model plate`."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from beamgen.cli import main
from beamgen.parameters import TankParameters
from beamgen.plate import solver
from beamgen.plate.operator import Operator, Resolution
from beamgen.roots import Box
from beamgen.tank.model import CoupledModel
from beamgen.tank.operator import Operator as TankOperator
from beamgen.tank.operator import Resolution as TankResolution

CUBE = TankParameters(tank_length=TankParameters().tank_width)
COARSE = Resolution(size=6, width_size=2, n_max=40, m_max=20)


def test_the_2d_limit_gives_table_1_s_24_modes_in_two_classes():
    """With tank_length = width, the plate's 13 lowest modes of the beam class (f_x) and 11 of
    the class odd in x (f_y) are the 2-D model's Table 1, its 24 lowest modes, at the same
    discretisation, to 1e-6 (they agree to 1e-12): the first 13 where its F_x block is singular,
    the others where its F_y block is. Every mode is a fluid mode and every search certified."""
    from beamgen.tank.solver import lowest as tank_lowest

    p = TankParameters()
    size, n_max = 8, 60
    planar = TankResolution(size, 64, n_max).reaching(p, 200.0)  # one cut for the rest beyond n_max
    tank = tank_lowest(p, 24, planar)
    operator = TankOperator(p, planar)

    def singular(omega: complex, block: slice) -> bool:
        s = np.linalg.svd(operator.matrix(omega)[0][block, block], compute_uv=False)
        return s[-1] / s[0] < 1e-8

    for symmetry, block, count in (("beam", slice(0, size), 13), ("odd_x", slice(size, 2 * size), 11)):
        expected = [m.omega for m in tank.modes if singular(m.omega, block)]
        assert len(expected) == count
        plate = solver.lowest(p, count, Resolution(size=size, width_size=1, n_max=n_max, cut=planar.cut),
                              estimate=False, symmetry=symmetry)
        assert plate.certificate_complete and all(m.kind == "fluid" for m in plate.modes)
        np.testing.assert_allclose([m.omega for m in plate.modes], expected, rtol=1e-6)


def test_off_centre_in_x_the_2d_limit_is_the_2d_model_off_centre():
    """A plate at 0.3 of the tank's width in x couples f_x, f_y and f_z. In the 2-D limit (no f_z
    function across a spanning plate with one) T is the 2-D model's T off centre over W, both
    blocks and their coupling, to rounding, and beam modes 1-2 are its modes."""
    p = TankParameters(position=0.3 * TankParameters().tank_width)
    plate = Operator(p, Resolution(size=8, width_size=1, n_max=60))
    assert plate.components == ("x", "y", "z") and plate.unknowns == 16
    tank = TankOperator(p, TankResolution(8, 64, 60))
    omega = np.array([233.8 + 28.1j, 3085.7 + 90.6j])
    T, T2 = plate.matrices(omega)[0], tank.matrices(omega)[0]
    assert np.abs(T * p.width - T2).max() <= 1e-13 * np.abs(T2).max()
    assert np.abs(T2[:, :8, 8:]).max() > 1e-3 * np.abs(T2).max()  # the coupling is there
    for guess in omega:
        reference = solver.newton(CoupledModel(p, TankResolution(8, 64, 60)).operator, guess)
        assert abs(solver.newton(plate, guess) / reference - 1) <= 1e-10


@pytest.fixture(scope="module")
def cube_classes() -> dict[str, Operator]:
    coarse = Resolution(size=6, width_size=2, n_max=40, m_max=20)
    return {symmetry: Operator(CUBE, coarse, symmetry=symmetry) for symmetry in ("beam", "odd_z", "odd_x", "odd_xz")}


def test_cube_fluid_modes_of_every_class_are_certified(cube_classes):
    """The cube's 6 slowest fluid modes, over its four classes: one of the beam class and two odd
    across the width between 3 and 7 1/s, one odd in x between 8.5 and 10 and one odd in both
    between 3 and 4.5. Each box cancels the tank modes of its lowest wavenumbers and counts none
    beyond them. At this coarse resolution they lie within 0.3% of the FEM's order-4 values
    (docs/three_d.md); the sixth, odd in both at 10.13, is left out of the test for its cost."""
    expected = {"beam": (3.0, 7.0, [3.82354]), "odd_z": (3.0, 7.0, [5.16406, 5.83983]), "odd_x": (8.5, 10.0, [9.33363]),
                "odd_xz": (3.0, 4.5, [3.73612])}
    for symmetry, operator in cube_classes.items():
        low, high, rates = expected[symmetry]
        solution = solver.solve_box(operator, Box(-0.3, 0.3, low, high))
        certificate = solution.certificate
        assert certificate.complete and certificate.n_poles >= 1 and all(c == 0 for _, c in certificate.beyond)
        assert [m.kind for m in solution.modes] == ["fluid"] * len(rates)
        np.testing.assert_allclose([m.omega.imag for m in solution.modes], rates, rtol=3e-3)
        assert all(abs(m.omega.real) <= 1e-9 for m in solution.modes)


def test_a_wavenumber_left_uncancelled_fails_the_certificate(cube_classes, monkeypatch):
    """With its lowest wavenumber's tank modes left in F, the beam class's box counts the pole
    against the fluid mode's zero, and the check beyond the cancelled wavenumbers sees the tank
    modes it left out: the certificate is incomplete."""
    from beamgen.plate import model

    box = Box(-0.3, 0.3, 1.0, 7.0)
    operator = cube_classes["beam"]
    assert solver.solve_box(operator, box).certificate.complete
    monkeypatch.setattr(solver, "cancelled", lambda op, b: model.cancelled(op, b, keep=0))
    certificate = solver.solve_box(operator, box).certificate
    assert certificate.beyond[0][1] > 0 and not certificate.complete


@pytest.mark.parametrize("kind", ["poloidal", "toroidal"])
def test_the_pair_factors_have_no_zero_at_the_origin(kind):
    """f_p = exp(q H) det M_p/(q omega^2) (its double zero at omega = 0 divided out) and
    f_t = 2 cosh(q H) count no zero in a small square about omega = 0, at a wavenumber that is no
    2-D index; f_t's zeros are cosh(q H) = 0, omega = j nu (k^2 + (pi/2H)^2) for the lowest."""
    from beamgen.plate.model import pair_factor
    from beamgen.roots import Characteristic, winding_number

    p, k = CUBE, 251.3
    member = Characteristic(lambda w, _: pair_factor(p, w, k, kind)[0],
                            lambda w, _: pair_factor(p, w, k, kind)[1]).at(None)
    assert winding_number(member, Box(-0.5, 0.5, -0.5, 0.5).vertices()).count == 0
    if kind == "toroidal":
        s = p.kinematic_viscosity * (k**2 + (np.pi / (2 * p.tank_depth)) ** 2)
        assert winding_number(member, Box(-0.1, 0.1, 0.99 * s, 1.01 * s).vertices()).count == 1


def test_mode_shapes_are_the_2d_model_s_in_the_limit_and_at_rest_when_odd(cube_classes):
    """In the 2-D limit the plate's beam mode 1 bends the beam as the 2-D model's does (to 1e-8);
    in the cube its tip still moves most; a fluid mode odd across the width leaves the beam at
    rest; and --shapes gives the plate's shapes in its JSON."""
    from beamgen.plate.shapes import deflection
    from beamgen.tank.shapes import deflection as tank_deflection

    p = TankParameters()
    plate = Operator(p, Resolution(size=8, width_size=1, n_max=60))
    tank = TankOperator(p, TankResolution(8, 64, 60))
    omega = solver.newton(plate, 237.5 + 27.3j)
    mine, theirs = deflection(plate, omega, 41), tank_deflection(tank, omega, 41)
    assert not mine.at_rest and np.abs(mine.u - theirs.u).max() <= 1e-8
    cube = deflection(cube_classes["beam"], solver.newton(cube_classes["beam"], 295 + 60j), 41)
    assert np.argmax(np.abs(cube.u)) == 0 and np.abs(cube.u - theirs.u).max() > 1e-4
    odd = cube_classes["odd_z"]
    assert deflection(odd, solver.solve_box(odd, Box(-0.3, 0.3, 4.0, 5.5)).modes[0].omega).at_rest


def test_the_flow_is_the_2d_model_s_in_the_limit():
    """With tank_length = width the plate's flow is the 2-D model's at every z (vx, vy to 1e-10,
    vz 0): the same series, pair by pair, through the generated field functions."""
    from beamgen.plate.flow import flow
    from beamgen.tank.flow import flow as tank_flow

    p = TankParameters()
    plate = Operator(p, Resolution(size=8, width_size=1, n_max=60))
    omega = solver.newton(plate, 237.5 + 27.3j)
    x, y = np.linspace(0, p.tank_width, 9), np.linspace(0.001, p.tank_depth, 7)
    mine = flow(plate, omega, x, y, [0.001, 0.003])
    theirs = tank_flow(TankOperator(p, TankResolution(8, 64, 60)), omega, x, y, n_max=60)
    for z in range(2):
        assert np.abs(mine.vx[z] - theirs.vx).max() <= 1e-10 and np.abs(mine.vy[z] - theirs.vy).max() <= 1e-10
    assert np.abs(mine.vz).max() == 0


def test_the_cube_s_flow_meets_its_conditions(cube_classes):
    """Beam mode 1 in the cube: the velocity is zero at the bottom, vy and vz are zero on the
    plate's plane (its symmetry), the divergence vanishes (central differences,
    against the velocity's gradient), and on the plate vx follows the beam's deflection to 3%
    (pointwise: the Galerkin no-slip and the series' 1/n_max near the plate)."""
    from beamgen.plate.flow import flow
    from beamgen.plate.shapes import deflection

    p, operator = CUBE, cube_classes["beam"]
    omega = solver.newton(operator, 295 + 60j)
    edges = flow(operator, omega, [0.004, p.position, 0.015], [0.0, 0.005, p.tank_depth], [0.003, 0.0131], 60, 30)
    interior = np.abs(edges.vx[:, 1]).max()
    assert max(np.abs(v[:, 0]).max() for v in (edges.vx, edges.vy, edges.vz)) <= 1e-9 * interior
    assert max(np.abs(v[:, :, 1]).max() for v in (edges.vy, edges.vz)) <= 1e-12
    h, point = 1e-6, np.array([0.005, 0.008, 0.006])
    grid = [point[i] + h * np.array([-1.0, 0.0, 1.0]) for i in range(3)]
    f = flow(operator, omega, *grid, 60, 30)
    derivatives = [(f.vx[1, 1, 2] - f.vx[1, 1, 0]) / (2 * h), (f.vy[1, 2, 1] - f.vy[1, 0, 1]) / (2 * h),
                   (f.vz[2, 1, 1] - f.vz[0, 1, 1]) / (2 * h)]
    assert abs(sum(derivatives)) <= 1e-6 * max(abs(d) for d in derivatives)
    tip = p.tank_depth - p.immersion
    heights = tip + p.immersion * np.array([0.2, 0.4, 0.6, 0.8])
    shape = deflection(operator, omega, 2001)
    u = np.interp(heights - tip, shape.s, shape.u.real) + 1j * np.interp(heights - tip, shape.s, shape.u.imag)
    on_plate = flow(operator, omega, [p.position], heights, p.effective_z_position + p.width / 2 * np.array([0, 0.5]),
                    240, 120).vx[:, :, 0]
    assert np.abs(on_plate / on_plate[0, 1] - u / u[1]).max() <= 0.03


def test_the_flow_in_open_fluid_is_the_limit_of_ever_wider_tanks():
    """A fully immersed plate, beam mode 1: the flow about it in tanks 3 and 6 widths each way
    from it, scaled at one point, approaches open fluid's (the wavevector integral) by 7 times a
    doubling, to 5e-3 at 6 widths; in open fluid it is zero on the bottom and divergence-free,
    and in the half-space it is not zero there."""
    from beamgen.plate.flow import flow

    coarse = Resolution(size=6, width_size=2, n_max=30, m_max=30)
    immersed = replace(CUBE, immersion=CUBE.length, tank_depth=CUBE.length + 6 * CUBE.width)
    b = CUBE.width

    def about(p: TankParameters, operator: Operator) -> list[np.ndarray]:
        x = p.position + np.array([-0.6, -0.3, 0.3, 0.6]) * b
        z = p.effective_z_position + np.array([0.0, 0.3, 0.7]) * b
        f = flow(operator, solver.newton(operator, 253 + 57j), x, p.tank_depth - p.immersion * np.array([0.5, 0.9]), z)
        return [v / f.vx[0, 0, 1] for v in (f.vx, f.vy, f.vz)]

    open_fluid = Operator(immersed, coarse, "open")
    reference = about(immersed, open_fluid)
    gaps = []
    for margin in (3, 6):
        side = 2 * margin * b
        p = replace(immersed, tank_width=side, tank_length=side, position=side / 2)
        scaled = round(30 * side / CUBE.tank_width)  # the open operator's cut-off wavenumbers
        gaps.append(max(np.abs(v - r).max() for v, r in zip(about(p, Operator(p, replace(coarse, n_max=scaled,
                                                                                           m_max=scaled))), reference)))
    assert gaps[1] < 0.25 * gaps[0] and gaps[1] < 1e-2
    omega = solver.newton(open_fluid, 253 + 57j)
    p = immersed
    bottom = flow(open_fluid, omega, p.position + b * np.array([0.0, 0.5]), [0.0, p.tank_depth - p.immersion / 2],
                  [p.effective_z_position])
    assert max(np.abs(v[:, 0]).max() for v in (bottom.vx, bottom.vy, bottom.vz)) <= 1e-9 * np.abs(bottom.vx).max()
    h = 1e-7  # the integral's wavenumbers reach 4600 1/m: central differences need h well below 1/k
    point = np.array([p.position + 0.4 * b, p.tank_depth - 0.7 * p.immersion, p.effective_z_position + 0.3 * b])
    f = flow(open_fluid, omega, *[point[i] + h * np.array([-1.0, 0.0, 1.0]) for i in range(3)])
    derivatives = [(f.vx[1, 1, 2] - f.vx[1, 1, 0]) / (2 * h), (f.vy[1, 2, 1] - f.vy[1, 0, 1]) / (2 * h),
                   (f.vz[2, 1, 1] - f.vz[0, 1, 1]) / (2 * h)]
    assert abs(sum(derivatives)) <= 1e-6 * max(abs(d) for d in derivatives)
    half = Operator(immersed, coarse, "half-space")
    free = flow(half, solver.newton(half, 253 + 57j), [p.position + 0.5 * b], [0.0, p.tank_depth - p.immersion / 2],
                [p.effective_z_position])
    assert np.abs(free.vx[0, 0, 0]) > 1e-3 * np.abs(free.vx[0, 1, 0])


def test_reproduce_writes_the_plate_s_comparisons(tmp_path, monkeypatch):
    """`beamgen reproduce --model plate` at a coarse resolution (the default takes about 2
    minutes): Table 1 of the 2-D limit with 13 modes of the class even in x and 11 odd, the cube's
    two beam modes and 6 fluid modes in their four classes beside the FEM's, the flow figure, the
    sweep over tank_length, and report.md. Every verified residual is rounding: at most 1.3e-12,
    on the beam class's slowest fluid mode, where the sums cancel most."""
    import csv

    from beamgen import reproduce

    monkeypatch.setattr(reproduce, "PLATE_RESOLUTION", Resolution(size=5, width_size=1, n_max=20, m_max=10))
    assert main(["reproduce", "--model", "plate", "--out", str(tmp_path), "--resolution", "8", "--points", "2"]) == 0
    table = list(csv.DictReader(open(tmp_path / "table1.csv", encoding="utf-8")))
    assert len(table) == 24 and sorted(r["class"] for r in table) == ["beam"] * 13 + ["odd_x"] * 11
    cube = list(csv.DictReader(open(tmp_path / "cube.csv", encoding="utf-8")))
    assert [r["class"] for r in cube] == ["beam", "beam", "beam", "odd_z", "odd_z", "odd_x", "odd_xz", "odd_xz"]
    assert all(float(r["verified_residual"]) < 1e-11 for r in cube)
    swept = list(csv.DictReader(open(tmp_path / "beam_mode_tank_length.csv", encoding="utf-8")))
    assert len(swept) == 2 and all(r["status"] == "ok" for r in swept)
    assert all((tmp_path / name).stat().st_size > 10_000 for name in ("cube_flow_mode1.png",
                                                                       "beam_mode_tank_length.png"))
    assert "## The cube tank against the 3-D FEM" in (tmp_path / "report.md").read_text()


def test_the_flow_of_f_y_and_f_z():
    """With every component: off centre in x in the 2-D limit the flow is the 2-D model's off
    centre (vx, vy to 1e-10); in the cube a mode of the class odd in x (f_y and f_z) vanishes at
    the bottom, its vx vanishes on the plate's plane (its symmetry), and its divergence does."""
    from beamgen.plate.flow import flow
    from beamgen.tank.flow import flow as tank_flow

    p = TankParameters(position=0.3 * TankParameters().tank_width)
    plate = Operator(p, Resolution(size=8, width_size=1, n_max=60))
    omega = solver.newton(plate, 233.8 + 28.1j)
    x, y = np.linspace(0, p.tank_width, 9), np.linspace(0.001, p.tank_depth, 7)
    mine = flow(plate, omega, x, y, [0.001])
    theirs = tank_flow(TankOperator(p, TankResolution(8, 64, 60)), omega, x, y, n_max=60)
    assert np.abs(mine.vx[0] - theirs.vx).max() <= 1e-10 and np.abs(mine.vy[0] - theirs.vy).max() <= 1e-10
    operator = Operator(CUBE, COARSE, symmetry="odd_x")
    omega = solver.solve_box(operator, Box(-0.3, 0.3, 8.5, 10.0)).modes[0].omega
    edges = flow(operator, omega, [0.004, CUBE.position, 0.015], [0.0, 0.005], [0.003, 0.0131], 60, 30)
    interior = max(np.abs(v[:, 1]).max() for v in (edges.vx, edges.vy, edges.vz))
    assert max(np.abs(v[:, 0]).max() for v in (edges.vx, edges.vy, edges.vz)) <= 1e-9 * interior
    assert np.abs(edges.vx[:, :, 1]).max() <= 1e-12 * interior
    h, point = 1e-6, np.array([0.005, 0.008, 0.006])
    f = flow(operator, omega, *[point[i] + h * np.array([-1.0, 0.0, 1.0]) for i in range(3)], 60, 30)
    derivatives = [(f.vx[1, 1, 2] - f.vx[1, 1, 0]) / (2 * h), (f.vy[1, 2, 1] - f.vy[1, 0, 1]) / (2 * h),
                   (f.vz[2, 1, 1] - f.vz[0, 1, 1]) / (2 * h)]
    assert abs(sum(derivatives)) <= 1e-6 * max(abs(d) for d in derivatives)


def test_a_box_that_holds_the_tail_grid_s_tank_modes_is_not_certified(cube_classes):
    """The whole terms beyond the exact series (the tail's grid below its cut, the m = 0 rest's)
    are tanks at wavenumbers the tank does not have: a box on the imaginary axis around nu k^2 of
    the lowest of them holds their tank modes (beamgen.plate.model.rest_modes), and the same box
    off the axis none."""
    from beamgen.plate.model import rest_modes

    operator = cube_classes["beam"]
    s = CUBE.kinematic_viscosity * float(operator.rest_wavevectors()["poloidal"].min()) ** 2
    assert rest_modes(operator, Box(-0.3, 0.3, 0.8 * s, 1.2 * s)) >= 1
    assert rest_modes(operator, Box(0.3, 1.0, 0.8 * s, 1.2 * s)) == 0


def test_the_summary_names_the_tail_grid_s_tank_modes():
    """A box whose certificate counts tank modes of the whole terms beyond the series is
    INCOMPLETE, and the summary says where and what to raise."""
    from beamgen.plate.solver import PlateSolution, summary
    from beamgen.tank.certificate import Certificate

    certificate = Certificate(1, 1, 0, (), (), 0, rest_modes=2)
    solution = PlateSolution([], [Box(-0.3, 0.3, 250.0, 300.0)], [certificate], [COARSE], 48, margins=(1e-3,))
    text = summary(solution)
    assert not solution.certificate_complete and "INCOMPLETE" in text
    assert "2 tank modes of the whole terms beyond the series there (raise n_max and m_max)" in text
