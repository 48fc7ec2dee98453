"""The 3-D plate model (beamgen.plate): its 2-D limit is the 2-D tank model, its certified search
in the cube tank finds the beam mode and can fail, and its tail and basis converge."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from beamgen.cli import main
from beamgen.parameters import ParameterError, TankParameters
from beamgen.plate import solver
from beamgen.plate.operator import Operator, Resolution
from beamgen.plate.width import Width
from beamgen.roots import Box, Search
from beamgen.tank.model import CoupledModel
from beamgen.tank.operator import Operator as TankOperator
from beamgen.tank.operator import Resolution as TankResolution

CUBE = TankParameters(tank_length=TankParameters().tank_width)
COARSE = Resolution(size=6, width_size=2, n_max=40, m_max=20)


def test_the_2d_limit_is_the_tank_model_over_its_width():
    """With tank_length = width the plate spans the tank, only the m = 0 terms live, and T is
    the 2-D model's F_x block over W, value and derivative, to rounding; more functions across
    add blocks of their own z-mode that leave the beam modes where they were."""
    p = TankParameters()
    plate = Operator(p, Resolution(size=8, width_size=1, n_max=60))
    tank = TankOperator(p, TankResolution(8, 64, 60))
    omega = np.array([237.5 + 27.3j, 3088.0 + 90.0j, -40.0 + 3.0j])
    T, dT = plate.matrices(omega)
    T2, dT2 = tank.matrices(omega)
    assert np.abs(T * p.width - T2[:, :8, :8]).max() <= 1e-13 * np.abs(T2).max()
    assert np.abs(dT * p.width - dT2[:, :8, :8]).max() <= 1e-13 * np.abs(dT2).max()
    wider = Operator(p, Resolution(size=8, width_size=3, n_max=60))
    for guess in (237.5 + 27.3j, 3088.0 + 90.0j):
        reference = solver.newton(CoupledModel(p, TankResolution(8, 64, 60)).operator, guess)
        assert abs(solver.newton(wider, guess) / reference - 1) <= 1e-6


def test_the_width_basis_projects_as_its_closed_form():
    """P_a(gamma) = J_a(gamma b/2) cos(gamma z0 + a pi/2) against a direct quadrature of
    T_a(t)/sqrt(1 - t^2) cos(gamma z), off centre; int psi_0 dz = 1."""
    p = replace(CUBE, z_position=0.008)
    width = Width.of(p, 3)
    gamma = np.array([0.0, 300.0, 2500.0])
    theta = (np.arange(4000) + 0.5) * np.pi / 4000  # t = cos(theta): Gauss-Chebyshev
    z = width.centre + width.width / 2 * np.cos(theta)
    direct = [[np.pi / 4000 * np.sum(2 / (np.pi * width.width) * np.cos(a * theta) * np.cos(g * z))
               * width.width / 2 for a in width.orders] for g in gamma]
    np.testing.assert_allclose(width.projections(gamma), direct, atol=1e-12)
    assert width.orders.tolist() == list(range(6))  # off centre: every order, twice as many
    assert width.means().tolist() == [1.0] + [0.0] * 5
    sine = Width.of(p, 3, component="z")  # f_z meets sin(gamma z): S_a = J_a(gamma b/2) sin(gamma z0 + a pi/2)
    direct = [[np.pi / 4000 * np.sum(2 / (np.pi * width.width) * np.cos(a * theta) * np.sin(g * z))
               * width.width / 2 for a in sine.orders] for g in gamma]
    np.testing.assert_allclose(sine.projections(gamma), direct, atol=1e-12)
    assert not np.any(sine.means())
    # centred, f_z has the other parity of f_x's and f_y's, and meets the same z-modes
    classes = {s: {c: Width.of(CUBE, 2, s, c) for c in "xyz"} for s in ("beam", "odd_z")}
    assert [classes["beam"][c].orders.tolist() for c in "xyz"] == [[0, 2], [0, 2], [1, 3]]
    assert [classes["odd_z"][c].orders.tolist() for c in "xyz"] == [[1, 3], [1, 3], [0, 2]]
    for widths in classes.values():
        assert widths["x"].modes(8).tolist() == widths["z"].modes(8).tolist()


def test_an_edge_against_a_wall_is_refused():
    with pytest.raises(ParameterError, match="clear of the tank's walls"):
        Width.of(replace(CUBE, z_position=CUBE.width / 2 + 1e-6), 3)
    with pytest.raises(ParameterError, match="centred in x"):
        Operator(replace(CUBE, position=0.009), COARSE, symmetry="odd_x")


@pytest.fixture(scope="module")
def cube_operator() -> Operator:
    return Operator(CUBE, COARSE)


def test_cube_beam_mode_is_certified(cube_operator):
    """The first beam mode's box counts one zero and finds it, with a residual at rounding, and
    lies within 1% of the converged plate value (295.13 + 60.26j, docs/plate.md) at this
    coarse resolution."""
    box = solver.beam_boxes(CUBE, 1)[0]
    solution = solver.solve_box(cube_operator, box)
    assert solution.certificate.complete and solution.certificate.counted == 1
    (mode,) = solution.modes
    assert mode.residual <= 1e-12
    assert abs(mode.omega - (295.13 + 60.26j)) <= 0.01 * 295


def test_the_count_sees_the_beam_poles_and_a_lost_zero(cube_operator, monkeypatch):
    """Left in F, the compliance's pole at the first in-vacuo frequency cancels the mode's zero
    in the count (0, not 1); and a search that loses the zero it counted is incomplete."""
    box = solver.beam_boxes(CUBE, 1)[0]

    class Uncancelled:
        def __init__(self, operator):
            self.parameters, self.matrices = operator.parameters, operator.matrices
            self.beam_frequencies = np.array([1e30])
    member = CoupledModel(CUBE, operator=Uncancelled(cube_operator), cut=True).characteristic().at(None)
    from beamgen.roots import winding_number
    assert winding_number(member, box.vertices(), solver.PER_EDGE).count == 0
    monkeypatch.setattr(solver, "_located", lambda model, member, box, per_edge: Search([], 1, [], 0))
    assert not solver.solve_box(cube_operator, box).certificate.complete


def test_open_fluid_refuses_a_box_on_the_imaginary_axis():
    """Open fluid has no fluid modes (its spectrum is continuous on the axis): its search is
    refused there, and so is the odd class, which would hold nothing else."""
    immersed = replace(CUBE, immersion=CUBE.length, tank_depth=2 * CUBE.length)
    operator = Operator(immersed, COARSE, container="open")
    with pytest.raises(ParameterError, match="off the imaginary axis"):
        solver.solve_box(operator, Box(-10, 300, 1, 100))
    with pytest.raises(ParameterError, match="continuous"):
        Operator(immersed, COARSE, container="open", symmetry="odd_z")


def test_the_tail_carries_what_the_exact_series_leaves():
    """Doubling m_max from 40 (about the Stokes layer's wavenumber) moves the mode less than a
    twentieth as far with the tail as without it."""
    operators = [Operator(CUBE, replace(COARSE, m_max=m)) for m in (40, 80)]
    moves = []
    for keep in (True, False):
        roots = []
        for op in operators:
            whole = op._tail
            if not keep:
                op._tail = [{} for _ in whole]
            roots.append(solver.newton(op, 295 + 60j))
            op._tail = whole
        moves.append(abs(roots[1] - roots[0]))
    assert moves[0] < 0.05 * moves[1]


def test_the_tail_s_whole_kernel_lets_a_short_series_serve_in_water(monkeypatch):
    """In water (Stokes wavenumber 1.7e4 1/m; m_max 30 reaches 0.27 of it, 120 1.1 times) beam
    mode 1 moves 4.5e-5 in Re omega and 1.2e-3 in Q from m_max 30 to 120 with the tail's whole
    kernel. With its steady limit and first-order part alone (tail.WHOLE = 0), m_max 120 is
    still 5.5e-4 off in Re omega, and at 30 Newton does not find the mode at all."""
    from beamgen.plate import tail

    water = replace(CUBE, rho_fluid=1000.0, viscosity=1e-3)
    resolutions = [Resolution(size=6, width_size=2, points=32, n_max=280, m_max=m) for m in (30, 120)]

    def roots() -> list[complex]:
        out = []
        for resolution in resolutions:
            try:
                out.append(solver.newton(Operator(water, resolution), 364 + 9.2j))
            except ArithmeticError:
                out.append(complex("nan"))
        return out

    whole = roots()
    quality = [w.real / (2 * w.imag) for w in whole]
    assert abs(whole[0].real / whole[1].real - 1) < 1e-4 and abs(quality[0] / quality[1] - 1) < 2e-3
    monkeypatch.setattr(tail, "WHOLE", 0.0)
    limits = roots()
    assert abs(limits[1].real / whole[1].real - 1) > 3e-4
    assert not abs(limits[0] / whole[1] - 1) < 1e-2  # lost (or NaN)


def test_cli_solves_the_cube_and_refuses_bad_input(capsys):
    argv = ["solve", "--model", "plate", "--set", f"tank_length={CUBE.tank_width}", "--basis", "6",
            "--width-basis", "2", "--n-max", "40", "--m-max", "20"]
    assert main(argv + ["--modes", "1", "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert document["model"] == "plate" and document["certificate"]["complete"]
    assert document["modes"][0]["error_estimate"] is not None
    for extra, message in ((["--set", "position=0.009", "--symmetry", "odd_x", "--contour=-1:1:1:5"], "centred in x"),
                           (["--modes", "1", "--contour=-10:300:1:100"], "one of --contour, --modes and --lowest"),
                           (["--quadrature", "32"], "apply to --model tank only"),
                           (["--container", "lake"], "container must be one of")):
        assert main(argv + extra) == 2
        assert message in capsys.readouterr().err
    assert main(argv[:5] + ["--container", "open", "--contour=-10:300:1:100"]) == 2
    assert "off the imaginary axis" in capsys.readouterr().err
    for extra, message in ((["--symmetry", "even_x"], "symmetry must be one of"),
                           (["--symmetry", "odd_z"], "holds no beam mode"),
                           (["--lowest", "2", "--container", "open"], "open fluid has none")):
        assert main(argv[:5] + extra) == 2
        assert message in capsys.readouterr().err
    assert main(["solve", "--model", "tank", "--lowest", "2"]) == 2
    assert "apply to --model plate only" in capsys.readouterr().err


def test_sweep_tracks_the_beam_mode_and_its_disks_count():
    """tank_length from 2 to 2.6 widths at a coarse resolution: every step certified, the mode
    rising towards the cube's; a disk about the mode counts 1, one beside it 0, one that reaches
    the imaginary axis is not counted (-1)."""
    from beamgen.plate.track import PlatePoint, track

    base = replace(CUBE, tank_length=2 * CUBE.width)
    tracked = track(base, "tank_length", np.linspace(2, 2.6, 3) * CUBE.width, 1, COARSE)
    assert all(s == "ok" for s in tracked.status.ravel())
    roots = tracked.omega[:, 0]
    assert roots[0].real < roots[-1].real < 296
    point = PlatePoint(base, [COARSE])
    counts = point.count(np.array([roots[0], roots[0] + 40, roots[0]]), np.array([5.0, 5.0, 400.0]),
                         np.zeros(3, dtype=np.intp))
    assert counts.tolist() == [1, 0, -1]


def test_no_mode_grows_below_the_real_axis(cube_operator):
    """The mirror image of beam mode 1's box below the real axis holds no zero of F (a growing
    mode would be counted there); the same count above it finds the mode."""
    from beamgen.roots import winding_number

    box = solver.beam_boxes(CUBE, 1)[0]
    member = CoupledModel(CUBE, operator=cube_operator, cut=True).characteristic().at(None)
    below = Box(box.x0, box.x1, -box.y1, -1.0)
    assert winding_number(member, below.vertices()).count == 0
    assert winding_number(member, Box(box.x0, box.x1, 1.0, box.y1).vertices()).count == 1


def test_the_passivity_margin_is_positive_and_can_fail(cube_operator, capsys, monkeypatch):
    """The series beyond its exact terms, in its steady limit, is symmetric and positive
    definite; a tail that is not is reported so."""
    steady = cube_operator.steady_tail()
    assert np.abs(steady - steady.T).max() <= 1e-10 * np.abs(steady).max()
    assert cube_operator.passivity_margin() > 0
    argv = ["solve", "--model", "plate", "--set", f"tank_length={CUBE.tank_width}", "--basis", "6", "--width-basis",
            "2", "--n-max", "40", "--m-max", "20", "--modes", "1", "--no-estimate", "--no-verify"]
    assert main(argv + ["--json"]) == 0
    assert json.loads(capsys.readouterr().out)["certificate"]["passivity_margin"] > 0
    monkeypatch.setattr(Operator, "steady_tail", lambda self: -steady)
    assert main(argv) == 0
    assert "NOT SHOWN positive definite" in capsys.readouterr().out


def test_the_half_space_is_the_limit_of_ever_deeper_bottoms(capsys):
    """Open fluid over a bottom 5, 10 and 20 widths below the tip: beam mode 1's steps shrink
    (about 3.5 times a doubling) towards the half-space's (container half-space, no bottom), which
    does not depend on where tank_depth places the surface; the CLI takes it."""
    coarse = Resolution(size=6, width_size=2, n_max=20, m_max=10)
    immersed = replace(CUBE, immersion=CUBE.length, tank_depth=CUBE.length + 2 * CUBE.width)
    roots = [solver.newton(Operator(replace(immersed, tank_depth=CUBE.length + d * CUBE.width), coarse, "open"),
                           254 + 57j) for d in (5, 10, 20)]
    half = [solver.newton(Operator(replace(immersed, tank_depth=CUBE.length + d * CUBE.width), coarse, "half-space"),
                          254 + 57j) for d in (2, 10)]
    assert abs(half[1] / half[0] - 1) < 1e-12
    distances = np.abs(np.array(roots) - half[0])
    assert distances[1] < 0.4 * distances[0] and distances[2] < 0.4 * distances[1]
    assert distances[2] < 1e-6 * abs(half[0])
    argv = ["solve", "--model", "plate", "--set", f"immersion={CUBE.length}", "--set",
            f"tank_depth={CUBE.length * 1.2}", "--basis", "6", "--width-basis", "2", "--n-max", "20", "--modes", "1",
            "--no-estimate", "--no-verify", "--json"]
    assert main(argv + ["--container", "half-space"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert document["parameters"]["container"] == "half-space" and document["certificate"]["complete"]
    assert abs(complex(document["modes"][0]["omega_re"], document["modes"][0]["omega_im"]) / half[0] - 1) < 1e-9
    assert main(argv + ["--container", "lake"]) == 2
    assert "tank, open, half-space" in capsys.readouterr().err


def test_cli_gives_the_plate_s_shapes_and_fluid_modes(capsys):
    argv = ["solve", "--model", "plate", "--set", f"tank_length={CUBE.tank_width}", "--basis", "6",
            "--width-basis", "2", "--n-max", "40", "--m-max", "20", "--no-estimate", "--json"]
    assert main(argv + ["--contour=-0.3:0.3:3:6", "--shapes", "5"]) == 0
    document = json.loads(capsys.readouterr().out)
    (mode,) = document["modes"]
    assert mode["kind"] == "fluid" and len(mode["shape"]["s"]) == 5 and not mode["shape"]["beam_at_rest"]
    assert document["certificate"]["boxes"][0]["cancelled_indices"] >= 1
    assert main(argv + ["--lowest", "1", "--symmetry", "odd_z"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert document["parameters"]["symmetry"] == "odd_z" and document["certificate"]["complete"]
    assert 5.1 < document["modes"][0]["omega_im"] < 5.2


def test_a_viscosity_sweep_in_open_fluid_follows_independent_solves():
    """A fully immersed plate in open fluid (container open), beam mode 1 over three viscosities
    by the tracker: every step certified and verified, each root the one Newton finds alone at its
    point; the CLI's sweep takes --container for the plate model only."""
    from beamgen.grid import sweep

    coarse = Resolution(size=5, width_size=1, n_max=20, m_max=20)
    immersed = replace(CUBE, immersion=CUBE.length, tank_depth=CUBE.length + 6 * CUBE.width)
    viscosities = [0.1, 0.13, 0.16]
    rows = sweep(immersed, model="plate", vary={"viscosity": viscosities}, modes=1, resolution=coarse,
                 container="open", verify=True, workers=1)
    assert [r["status"] for r in rows] == ["ok"] * 3
    assert all(r["residual"] < 1e-12 for r in rows)  # each row verified in ball arithmetic (plate.precise)
    for r, eta in zip(rows, viscosities):
        alone = solver.newton(Operator(replace(immersed, viscosity=eta), coarse, container="open"),
                              complex(r["omega_re"], r["omega_im"]))
        assert abs(complex(r["omega_re"], r["omega_im"]) / alone - 1) <= 1e-8
    with pytest.raises(ParameterError, match="container applies to model plate only"):
        sweep(immersed, model="tank", vary={"viscosity": viscosities}, container="open")
    assert main(["sweep", "--model", "tank", "--container", "open", "--vary", "viscosity=0.1:0.2:2"]) == 2


@pytest.mark.parametrize("kind", ["poloidal", "toroidal"])
def test_the_pair_factors_at_q_zero_are_their_mean_about_it(kind, monkeypatch):
    """At q = 0 (omega = j nu k^2, the wavevector (1, 2)) each kind's reflection system is singular
    and its factor entire: pair_factor takes the mean of two points about it (tank.model.MERGED),
    which equals the mean over a circle about it (the mean value property) to 1e-7; without it
    (MERGED 0) the point is refused."""
    from beamgen.plate.model import pair_factor
    from beamgen.tank import model

    k = np.hypot(np.pi / CUBE.tank_width, 2 * np.pi / CUBE.tank_length)
    at = 1j * CUBE.kinematic_viscosity * k**2
    circle = at + 1e-3 * abs(at) * np.exp(2j * np.pi * np.arange(16) / 16)
    mean = np.mean(pair_factor(CUBE, circle, k, kind)[1])
    log, dlog = pair_factor(CUBE, at, k, kind)
    assert np.isfinite(log) and abs(dlog - mean) < 1e-7 * abs(mean)
    monkeypatch.setattr(model, "MERGED", 0.0)
    with pytest.raises(np.linalg.LinAlgError):
        pair_factor(CUBE, at, k, kind)


def test_the_fluid_free_parts_are_kept_for_another_fluid_and_built_again_for_another_geometry():
    """The tail's weights and the grid's integrals are free of the fluid, and its limits a unit
    fluid's over the viscosity: an operator for water in the cube takes the oil operator's (the
    same objects), its limits are water's own (tail.first_order and steady_matrices with water's
    arguments: the steady one to 1e-12, the first-order one within its central difference's
    rounding), and its T is the one it has with all built afresh; a longer tank builds
    its own."""
    from beamgen.plate import operator as plate_operator
    from beamgen.plate import tail

    resolution = Resolution(size=4, width_size=2, n_max=20, m_max=10)
    oil = Operator(CUBE, resolution)
    water = replace(CUBE, viscosity=1e-3, rho_fluid=1000.0)
    kept = Operator(water, resolution)
    assert kept._tail is oil._tail and kept._grid_integrals is oil._grid_integrals
    k, arguments = kept._grid.k, water.as_arguments()
    first = tail.first_order(kept._rules, kept._module, arguments, water.kinematic_viscosity, k, kept.kinds)
    for kind, (Y0, Y1) in kept._grid_limits.items():
        steady = k[:, None, None] * tail.steady_matrices(kept._rules, kept._module, arguments, k, kind)
        assert np.abs(Y0 - steady).max() <= 1e-12 * np.abs(steady).max()
        # the central difference's rounding differs between the two fluids: within its 1e-6
        assert np.abs(Y1 - k[:, None, None] * first[kind]).max() <= 1e-5 * np.abs(Y1).max()
    plate_operator._TAILS.clear()
    fresh = Operator(water, resolution)
    assert fresh._tail is not oil._tail
    assert np.array_equal(kept.matrices([300 + 20j])[0], fresh.matrices([300 + 20j])[0])
    longer = Operator(replace(CUBE, tank_length=2 * CUBE.tank_length), resolution)
    assert longer._tail is not fresh._tail
