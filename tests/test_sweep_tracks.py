"""Sweeps of the default model that never repeat a mode: every row of a tracked sweep of the
coupled tank model has its root, that root is the certified search's at its point, and no two
rows of one point are equal; over viscosity (the sweep that once reported mode 1's root twice),
immersion and density, for the slowest fluid modes and the two beam modes; in process and on
Dask alike; and verified on request. At a coarse resolution, for speed: the tracker does not
depend on it."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

import beamgen
from beamgen.parameters import TankParameters
from beamgen.roots import Box
from beamgen.tank import solver
from beamgen.tank.operator import Resolution

PAPER = TankParameters()
# each with one cut for the rest beyond n_max (Resolution.cut), so that a sweep's points and the
# searches it is checked against evaluate one T
COARSE = Resolution(4, 16, 10).reaching(PAPER, 100.0)  # resolves the slow fluid modes' Stokes layers
BEAM = Resolution(6, 32, 120).reaching(PAPER, 6000.0)  # the beam modes' too
BEAM_MODES = Box(150.0, 4000.0, 1.0, 400.0)  # beam modes 1 and 2 of the paper's case, and nothing else


def roots_of(rows: list[dict], name: str, value: float) -> np.ndarray:
    return np.array([complex(r["omega_re"], r["omega_im"]) for r in rows if r[name] == value])


def check_rows(rows: list[dict], name: str, solved) -> None:
    """Every row valued and certified, each point's roots those the certified search finds there
    (``solved(value)``), to 1e-8, in the tracked order, and no two equal."""
    assert all(r["status"] == "ok" for r in rows)
    for value in dict.fromkeys(r[name] for r in rows):
        tracked = roots_of(rows, name, value)
        assert np.isfinite(tracked).all()
        gaps = np.abs(tracked[:, None] - tracked[None, :]) + np.eye(tracked.size) * np.abs(tracked).max()
        assert gaps.min() > 1e-6 * np.abs(tracked).max()
        found = solved(value)
        assert len(found) == tracked.size
        assert np.all(np.abs(np.sort_complex(tracked) / np.sort_complex(found) - 1) < 1e-8), value


def lowest(parameters: TankParameters, count: int) -> np.ndarray:
    found = solver.lowest(parameters, count, COARSE)
    assert found.certificate_complete
    return np.array([m.omega for m in found.modes])


def beam_modes(parameters: TankParameters) -> np.ndarray:
    found = solver.solve(parameters, BEAM_MODES, BEAM)
    assert found.certificate_complete and len(found.modes) == 2
    return np.array([m.omega for m in found.modes])


def test_the_viscosity_sweep_that_repeated_mode_1():
    """`beamgen sweep --vary viscosity=0.05:0.5:6:log --modes 3`: mode 2 lies near a tank mode
    (8.95j by 10.02j, where Newton on det T wandered off), and the decay rates grow tenfold."""
    vary = {"viscosity": np.geomspace(0.05, 0.5, 6)}
    rows = beamgen.sweep(replace(PAPER, viscosity=0.05), vary=vary, modes=3, resolution=COARSE)
    check_rows(rows, "viscosity", lambda v: lowest(replace(PAPER, viscosity=v), 3))


def slow(*values):
    return pytest.param(*values, marks=pytest.mark.slow)


@pytest.mark.parametrize("name, values", [("immersion", np.linspace(0.0095, 0.011, 3)),
                                          ("rho_fluid", np.linspace(800.0, 1200.0, 3)),
                                          slow("immersion", np.linspace(0.008, 0.014, 5))])
def test_the_slowest_fluid_modes_over_immersion_and_density(name, values):
    rows = beamgen.sweep(replace(PAPER, **{name: values[0]}), vary={name: values}, modes=3, resolution=COARSE)
    check_rows(rows, name, lambda v: lowest(replace(PAPER, **{name: v}), 3))


@pytest.mark.parametrize("name, values", [("immersion", np.linspace(0.009, 0.012, 3)),
                                          ("rho_fluid", np.linspace(800.0, 1200.0, 3)),
                                          ("viscosity", np.geomspace(0.1, 0.2, 3)),
                                          slow("viscosity", np.geomspace(0.05, 0.5, 4)),
                                          slow("immersion", np.linspace(0.008, 0.014, 5))])
def test_the_two_beam_modes_over_immersion_density_and_viscosity(name, values):
    rows = beamgen.sweep(replace(PAPER, **{name: values[0]}), vary={name: values}, contour=BEAM_MODES,
                         resolution=BEAM)
    check_rows(rows, name, lambda v: beam_modes(replace(PAPER, **{name: v})))


def test_the_dask_scheduler_gives_the_same_rows():
    """Two immersions (the outer axis), each a task on a LocalCluster, the density tracked
    within: rows, values and statuses of the two beam modes equal the in-process run's exactly."""
    from distributed import LocalCluster

    vary = {"immersion": [0.009, 0.012], "rho_fluid": [900.0, 1100.0]}
    here = beamgen.sweep(PAPER, vary=vary, contour=BEAM_MODES, resolution=BEAM)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=False) as cluster:
        there = beamgen.sweep(PAPER, vary=vary, contour=BEAM_MODES, resolution=BEAM,
                              scheduler=cluster.scheduler_address)
    assert there == here and all(r["status"] == "ok" for r in here)


def test_verify_adds_each_roots_residual_in_high_precision():
    """--verify: a residual column, sigma_min/sigma_max of T in ball arithmetic at each root
    (as `beamgen solve` reports it), verified in worker processes; tiny at every root, and the
    residual of a point moved off its root is not."""
    from beamgen.tank import precise
    from beamgen.tank.operator import Operator

    vary = {"viscosity": [0.1, 0.12]}
    rows = beamgen.sweep(PAPER, vary=vary, modes=2, resolution=COARSE, verify=True, workers=2)
    assert [r["status"] for r in rows] == ["ok"] * 4
    assert all(0 <= r["residual"] < 1e-9 for r in rows)
    off = precise.residual(Operator(PAPER, COARSE), complex(rows[0]["omega_re"], rows[0]["omega_im"] * 1.01))
    assert off > 1e3 * rows[0]["residual"]
