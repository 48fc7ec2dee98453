"""The 3-D finite-element reference (beamgen.fem3d): its beam tie, its symmetry classes, its
2-D limit against the 2-D coupled model, and its certificate's ability to fail. Small meshes
only; the converged runs are studies/three_d.py's."""

from __future__ import annotations

import os
from dataclasses import replace

import numpy as np
import pytest

from beamgen import solve
from beamgen.cli import main
from beamgen.fem.count import count_inside
from beamgen.fem.eigen import nearest, scaled
from beamgen.fem.model import beam_blocks, beam_nodes
from beamgen.fem3d.mesh import build
from beamgen.fem3d.model import SYMMETRIES, _dirichlet, assemble, hermite
from beamgen.fem3d.solve import solve_fem3d
from beamgen.parameters import TankParameters
from beamgen.roots import Box

ngsolve = pytest.importorskip("ngsolve")

PAPER = TankParameters()


def test_the_hermite_cubics_are_skfems():
    """hermite(nodes, i, slope) is the skfem ElementLineHermite basis function of that unknown
    (value and derivative at node i), the one the beam's matrices are assembled in."""
    nodes = beam_nodes(PAPER, 8)
    beam, _, _, _ = beam_blocks(PAPER, nodes, PAPER.width)
    mesh = build(PAPER, 4, 0).mesh
    wetted = nodes[nodes <= PAPER.tank_depth]  # the nodes themselves too: the tip's and the surface's lie on
    heights = np.concatenate([wetted, np.random.default_rng(1).uniform(nodes[0], PAPER.tank_depth, 12)])  # edges
    probes = beam.probes(heights[None, :]).toarray()  # (points, unknowns)
    for slope in (0, 1):
        for node, dof in enumerate(beam.nodal_dofs[slope]):
            cf = hermite(nodes, node, bool(slope))
            values = [cf(mesh(PAPER.position / 2, y, 1e-4)) for y in heights]
            np.testing.assert_allclose(values, probes[:, dof], atol=1e-12 * max(1.0, np.abs(probes[:, dof]).max()))


def test_the_symmetry_classes_hold_what_their_parities_say():
    """On the plate's plane an odd u_x vanishes, else u_y and u_z do; on the mid-width plane an
    odd flow's u_x and u_y vanish, else u_z; only the beam's class ties the plate to the beam."""
    held = {s: _dirichlet("slip", s) for s in SYMMETRIES}
    assert "mid_x" not in held["beam"]["dirichletx"] and "mid_x" in held["beam"]["dirichlety"]
    assert "mid_x" in held["odd_x"]["dirichletx"] and "mid_x" not in held["odd_x"]["dirichletz"]
    assert "mid_z" in held["odd_z"]["dirichletx"] and "mid_z" not in held["odd_z"]["dirichletz"]
    assert "mid_z" in held["beam"]["dirichletz"] and "mid_z" not in held["beam"]["dirichlety"]
    assert all("wall_z" in h for h in _dirichlet("no-slip", "beam").values())
    assert assemble(PAPER, 6, 2, 0, symmetry="beam").beam_dofs > 0
    assert assemble(PAPER, 6, 2, 0, symmetry="odd_x").beam_dofs == 0


@pytest.fixture(scope="module")
def planar():
    """The paper's case with tank_length = width (the 2-D limit), a coarse mesh."""
    return solve(PAPER, model="fem3d", modes=4, resolution=8, order=2, grading=2), \
        solve(PAPER, model="fem3d", modes=1, resolution=8, order=2, grading=2, target=237 + 27j)


def test_the_2d_limit_gives_the_2d_models_modes(planar):
    """With tank_length = width and slip walls the flow does not vary across the width: the 3-D
    FEM's 4 slowest fluid modes and beam mode 1 are the 2-D coupled model's, to this coarse
    mesh's error (measured 0.2-0.4%; 0.1% needs the study's meshes, docs/three_d.md)."""
    fluid, beam = planar
    reference = solve(PAPER, model="tank", modes=4, verify=False)
    assert fluid.complete and beam.complete
    np.testing.assert_allclose([m.omega for m in fluid.modes], [m.omega for m in reference.modes], rtol=1e-2)
    tank = solve(PAPER, model="tank", verify=False, contour=Box(200, 300, 1, 60))
    (mode,) = beam.modes
    assert mode.kind == "beam" and mode.symmetry == "beam"
    assert abs(mode.omega / tank.modes[0].omega - 1) < 1e-2
    assert abs(mode.omega.imag / tank.modes[0].omega.imag - 1) < 2e-2
    assert 1e-4 < mode.error_estimate < 5e-2 and mode.residual < 1e-9
    assert {m.symmetry for m in fluid.modes} == {"beam", "odd_x"}  # both of the 2-D problem's classes


def test_the_json_contract(planar, capsys):
    """solve --model fem3d --json: the common keys, each mode's class and error estimate, and
    the per-class counts adding up to the certificate's."""
    fluid, _ = planar
    document = fluid.to_dict()
    assert document["model"] == "fem3d" and document["parameters"]["tank_length"] == PAPER.width
    assert all({"omega_re", "omega_im", "symmetry", "error_estimate", "residual"} <= set(m) for m in document["modes"])
    certificate = document["certificate"]
    assert certificate["counted"] == sum(c["counted"] for c in certificate["classes"].values())
    assert set(certificate["classes"]) == {"beam", "odd_x"}


def test_a_class_with_the_plate_at_rest_is_proved_empty_off_the_axis(planar):
    """Near a beam mode the odd_x class is not searched: its pencil is self-adjoint, so its modes
    are purely damped, and the beam class's disc, off the imaginary axis, holds none of them. A
    disc that reaches the axis, or the beam's own pencil, gets no such proof."""
    from beamgen.fem3d.solve import off_axis

    _, beam = planar
    assert beam.certificate["classes"]["odd_x"]["eigensolver"] == "self-adjoint"
    fluid = assemble(PAPER, 6, 2, 0, symmetry="odd_x")
    assert off_axis(fluid, 237 + 27j, 5.0).count.counted == 0
    assert off_axis(fluid, 237 + 27j, 240.0) is None
    assert off_axis(assemble(PAPER, 6, 2, 0, symmetry="beam"), 237 + 27j, 5.0) is None
    found = nearest(fluid, 0.0, 6)
    assert max(abs(m.omega.real) for m in found) <= 1e-9 * max(abs(m.omega) for m in found)


def test_a_missing_eigenvalue_is_counted():
    """The count of a 3-D class notices an eigenvalue left out of those found (the certificate can fail)."""
    pencil = assemble(PAPER, 6, 2, 0, symmetry="beam")
    found = nearest(pencil, 0.0, 12)
    lam = np.array(sorted((1j * m.omega for m in found), key=abs))
    radius = float(np.sqrt(abs(lam[4]) * abs(lam[5])))
    _, A, B = scaled(pencil, 0.0)
    whole = count_inside(A, B, 0.0, radius, lam)
    assert whole.resolved and whole.counted == whole.found == 5
    short = count_inside(A, B, 0.0, radius, np.delete(lam, 2))
    assert short.counted == 5 and short.found == 4


def test_the_whole_tank_is_the_quarter_and_the_2d_model_off_centre():
    """The whole tank (no symmetry, the pressure doubled across the plate) gives the quarter's
    beam mode for a centred plate, and off centre in the 2-D limit the 2-D model's, each to this
    coarse mesh's error (measured 0.15% and 0.3%)."""
    def beam_mode(parameters, symmetries, target):
        result = solve_fem3d(parameters, 1, 8, 2, 2, target, count=False, symmetries=symmetries, estimate=False)
        assert result.modes[0].kind == "beam"
        return result.modes[0].omega

    whole, quarter = (beam_mode(PAPER, s, 237 + 27j) for s in (("whole",), ("beam",)))
    assert abs(whole / quarter - 1) < 5e-3
    aside = replace(PAPER, position=0.3 * PAPER.tank_width)
    tank = solve(aside, model="tank", verify=False, contour=Box(150, 400, 1, 120)).modes[0].omega
    moved = beam_mode(aside, None, tank)
    assert abs(moved / tank - 1) < 1e-2 and abs(moved / whole - 1) > 3 * abs(moved / tank - 1)


def test_the_slot_in_the_2d_limit_is_the_2d_fems():
    """The beam as a slot of its thickness (three wetted faces moving as its rigid cross-section)
    gives the 2-D FEM's slot in the 2-D limit, to this coarse mesh's error (measured 1e-4 in Re
    omega and 3e-4 in Im at order 2; 4.4e-4 and 1e-4 at order 3, docs/three_d.md)."""
    two_d = solve(PAPER, model="fem", modes=1, target=237 + 27j, beam_shape="slot", resolution=32, count=False)
    three_d = solve_fem3d(PAPER, 1, 8, 2, 2, two_d.modes[0].omega, count=False, symmetries=("beam",),
                          estimate=False, beam_shape="slot")
    (mode,) = three_d.modes
    assert mode.kind == "beam" and abs(mode.omega / two_d.modes[0].omega - 1) < 3e-3
    assert abs(mode.omega.imag / two_d.modes[0].omega.imag - 1) < 1e-2


def test_the_factorisations_agree_and_pardiso_refuses_an_asymmetric_pencil():
    """MKL's complex symmetric PARDISO (the beam rows negated) and NGSolve's UMFPACK on the real
    form solve the shifted pencil as SuperLU does; a matrix that the negation does not make
    symmetric is refused by PARDISO, not mis-solved."""
    from beamgen.fem3d.factor import factoriser
    from beamgen.fem3d.pardiso import library

    if library() is None:
        pytest.skip("the mkl wheel is not installed here (it is on x86-64, with the fem3d extra)")

    pencil = assemble(PAPER, 6, 2, 0, symmetry="beam")
    _, A, B = scaled(pencil, 1j * (237 + 27j))
    matrix = (A - 1j * (237 + 27j) * B).tocsc()
    b = np.random.default_rng(2).standard_normal(matrix.shape[0]) + 0j
    methods = ("superlu", "pardiso", "umfpack")
    x = [factoriser(matrix.shape[0], pencil.beam_dofs, method)(matrix).solve(b) for method in methods]
    assert all(np.linalg.norm(other - x[0]) < 1e-7 * np.linalg.norm(x[0]) for other in x[1:])
    with pytest.raises(RuntimeError, match="not symmetric"):
        factoriser(matrix.shape[0], 0, "pardiso")(matrix)


@pytest.mark.parametrize("argv, message", [
    (["--beam-shape", "box"], "beam_shape (--beam-shape) must be one of cut, slot"),
    (["--order", "5"], "order (--order) must be an integer in [2, 4]"),
    (["--walls", "sticky"], "walls (--walls) must be one of"),
    (["--set", "immersion=0"], "immersion must be in (0, tank_depth)"),
])
def test_bad_input_is_one_line_and_exit_2(capsys, argv, message):
    assert main(["solve", "--model", "fem3d", *argv]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1


def test_a_sweep_follows_the_beam_mode_and_its_checks_can_fail():
    """sweep --model fem3d: beam mode 1 tracked over two immersions is each point's own beam mode;
    a step that lands on a fluid mode fails the beam-share check, and a disk that holds a second
    eigenvalue does not count one (the step certificate's two guarantees, broken on purpose)."""
    from beamgen.fem3d.track import FLUID_MODE, Fem3dPoint, Mesh3d, track

    mesh = Mesh3d(6, 2, 1)
    tracked = track(PAPER, "immersion", [0.0102, 0.0112], 1, mesh)
    assert (tracked.status == "ok").all()
    for value, omega in zip((0.0102, 0.0112), tracked.omega[:, 0]):
        direct = solve_fem3d(replace(PAPER, immersion=value), 1, 6, 2, 1, omega * 1.001, count=False,
                             symmetries=("beam",), estimate=False).modes[0].omega
        assert abs(direct / omega - 1) < 1e-8
    point = Fem3dPoint(mesh.pencil(PAPER))
    roots, why = point.correct(np.array([tracked.omega[0, 0], 4.9j]), np.arange(2))
    assert list(why) == ["", ""] and list(point.check(roots, np.arange(2))) == ["ok", FLUID_MODE]
    assert point.count(roots[:1], np.array([1e-2 * abs(roots[0])]), np.arange(1))[0] == 1
    slowest = roots[1:]  # the slowest fluid mode, near 4.9j; the class's next lies near 20.1j
    assert point.count(slowest, np.array([5.0]), np.arange(1))[0] == 1
    assert point.count(slowest, np.array([17.0]), np.arange(1))[0] != 1  # unresolved (-1): the step fails


@pytest.mark.parametrize("argv, message", [
    (["--model", "fem3d", "--verify"], "sweep --verify does not apply to --model fem3d"),
    (["--model", "fem3d", "--order", "9"], "sweep --order must be in [2, 4]"),
    (["--model", "tank", "--grading", "2"], "apply to --model fem3d only"),
    (["--model", "fem3d", "--set", "immersion=0.0204"], "immersion must be in (0, tank_depth)"),
])
def test_a_bad_sweep_is_one_line_and_exit_2(capsys, argv, message):
    assert main(["sweep", *argv, "--vary", "viscosity=0.1:0.2:2", "--quiet"]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1


OUT_OF_CORE = """
import sys
import numpy as np, scipy.sparse as sps
from beamgen.fem3d.pardiso import ComplexSymmetricLU
m = 30  # a 3-D Laplacian, shifted and made complex: factors of about 50-70 MB
one, step = sps.identity(m), sps.diags([-1.0, 2.0, -1.0], [-1, 0, 1], (m, m))
laplacian = sps.kron(sps.kron(step, one), one) + sps.kron(sps.kron(one, step), one) + sps.kron(sps.kron(one, one), step)
A = (laplacian * (1 + 0.3j) - 0.5 * sps.identity(m ** 3)).tocsc()
b = np.random.default_rng(1).standard_normal(m ** 3) + 0j
x = ComplexSymmetricLU(A).solve(b)
print(np.abs(A @ x - b).max() / np.abs(b).max())
"""


@pytest.mark.parametrize("limit_mb, on_disc", [(60, True), (2000, False)])
def test_pardiso_moves_its_factors_to_disc_beyond_the_limit_and_solves_alike(tmp_path, limit_mb, on_disc):
    """Beyond MKL_PARDISO_OOC_MAX_CORE_SIZE PARDISO keeps its factors in files in
    MKL_PARDISO_OOC_PATH (here kept after, MKL_PARDISO_OOC_KEEP_FILE 0, to be seen), and solves as
    in core; under it, no file is written."""
    import subprocess
    import sys

    from beamgen.fem3d.pardiso import library

    if library() is None:
        pytest.skip("the mkl wheel is not installed here (it is on x86-64, with the fem3d extra)")
    env = dict(os.environ, MKL_PARDISO_OOC_MAX_CORE_SIZE=str(limit_mb), MKL_PARDISO_OOC_PATH=str(tmp_path),
               MKL_PARDISO_OOC_KEEP_FILE="0", MKL_NUM_THREADS="1")
    done = subprocess.run([sys.executable, "-W", "ignore", "-c", OUT_OF_CORE], env=env, capture_output=True,
                          text=True, check=True)
    assert float(done.stdout) < 1e-12
    assert bool(list(tmp_path.glob("mkl_pardiso_*.bin"))) == on_disc


def test_out_of_core_defaults_fill_only_what_is_unset(monkeypatch):
    from beamgen.fem3d import pardiso

    monkeypatch.delenv("MKL_PARDISO_OOC_PATH", raising=False)
    monkeypatch.setenv("MKL_PARDISO_OOC_MAX_CORE_SIZE", "1234")
    settings = pardiso.out_of_core_settings()
    assert settings["MKL_PARDISO_OOC_MAX_CORE_SIZE"] == "1234" and os.path.isdir(settings["MKL_PARDISO_OOC_PATH"])
    monkeypatch.delenv("MKL_PARDISO_OOC_MAX_CORE_SIZE")
    assert int(pardiso.out_of_core_settings()["MKL_PARDISO_OOC_MAX_CORE_SIZE"]) > 100
