"""The figure commands write their files (small sweep, for speed)."""

from __future__ import annotations

import collections
import csv

import pytest


@pytest.fixture(scope="module")
def reproduced(tmp_path_factory, paper_spectrum):
    """`beamgen reproduce --model paper --resolution 8 --points 20` once: every figure function of
    the paper's model runs inside it. Its Table 1 is the session's paper_spectrum (the same
    solve, made once per run: conftest)."""
    from beamgen import reproduce
    from beamgen.cli import main
    from beamgen.parameters import TankParameters

    original = reproduce.solve

    def solve(parameters, modes):
        same = parameters == TankParameters() and modes == len(paper_spectrum.modes)
        return paper_spectrum if same else original(parameters, modes)

    out = tmp_path_factory.mktemp("reproduce") / "paper"
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(reproduce, "solve", solve)
        assert main(["reproduce", "--model", "paper", "--out", str(out), "--resolution", "8", "--points", "20"]) == 0
    return out


@pytest.fixture(scope="module")
def coupled_reproduced(tmp_path_factory):
    """`beamgen reproduce` (the coupled model) with a coarse FEM, a coarse coupled resolution and
    its beam-mode sweep over two viscosities of a short range: the defaults take minutes."""
    from beamgen import reproduce
    from beamgen.cli import main
    from beamgen.tank.operator import Resolution

    out = tmp_path_factory.mktemp("reproduce") / "coupled"
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(reproduce, "BEAM_VISCOSITIES", (0.1, 0.12))
        # Table 1 at a coarse resolution, within 4.3e-4 of the default (docs/coupled_model.md)
        patch.setattr(reproduce, "TABLE1_RESOLUTION", Resolution(6, 32, 50))
        assert main(["reproduce", "--out", str(out), "--resolution", "8", "--points", "2"]) == 0
    return out


def test_coupled_table1_has_both_families_and_meets_comsol(coupled_reproduced):
    """The coupled model's Table 1: 13 modes move the beam and 11 leave it at rest, as in the
    FEM, and every decay rate lies within 0.7% of the paper's COMSOL column; Figure 2 and the
    streamlines of the 24 modes, six to a figure (Figures 5-8), are drawn."""
    rows = list(csv.DictReader(open(coupled_reproduced / "table1.csv")))
    assert len(rows) == 24 and {"coupled_s", "family", "fem_cut", "fem_slot", "paper_fem"} <= set(rows[0])
    assert collections.Counter(r["family"] for r in rows) == {"beam moves": 13, "beam at rest": 11}
    assert max(abs(float(r["coupled_s"]) / float(r["paper_fem"]) - 1) for r in rows) <= 0.007
    assert (coupled_reproduced / "figure2_beam_deflection.png").stat().st_size > 10_000
    streamlines = sorted(coupled_reproduced.glob("streamlines_modes_*.png"))
    assert [path.name for path in streamlines] == [f"streamlines_modes_{k}-{k + 5}.png" for k in (1, 13, 19, 7)]
    assert all(path.stat().st_size > 10_000 for path in streamlines)


def test_coupled_beam_modes_slow_down_and_lose_q_as_the_fluid_thickens(coupled_reproduced):
    """Both beam modes are certified at both viscosities (every row valued), and both their
    frequency and their Q fall from 0.1 to 0.12 Pa s; the figure and the report are written,
    the report naming what it does not reproduce."""
    from beamgen.table import VALUED

    rows = list(csv.DictReader(open(coupled_reproduced / "beam_modes_viscosity.csv")))
    assert len(rows) == 4 and all(r["status"] in VALUED for r in rows)
    for mode in ("1", "2"):
        low, high = sorted((r for r in rows if r["mode"] == mode), key=lambda r: float(r["viscosity"]))
        assert float(high["frequency_hz"]) < float(low["frequency_hz"])
        assert float(high["quality_factor"]) < float(low["quality_factor"])
    assert (coupled_reproduced / "beam_modes_viscosity.png").stat().st_size > 10_000
    assert "Figures 5-8" in (coupled_reproduced / "report.md").read_text()


def test_viscosity_figures(reproduced):
    """The Figure 3-4 sweep: 10 modes over the 20 viscosities asked for, every point certified, and its two PNGs."""
    rows = list(csv.DictReader(open(reproduced / "viscosity_sweep.csv")))
    assert len(rows) == 200 and all(r["status"] == "ok" for r in rows)
    assert all((reproduced / name).stat().st_size > 10_000 for name in ("figure3_odd_modes.png",
                                                                         "figure4_even_modes.png"))


def test_mode_figures(reproduced):
    assert all((reproduced / name).stat().st_size > 10_000 for name in ("figure2_mode_shapes.png",
                                                                         "streamlines_mode1.png"))


def test_reproduce_writes_every_comparison(reproduced):
    """`beamgen reproduce`: Table 1 as Markdown and CSV (24 rows, with both FEM columns), the
    figures and report.md with every erratum."""
    from beamgen.paper.table1 import ERRATA

    rows = list(csv.DictReader((reproduced / "table1.csv").open()))
    assert len(rows) == 24 and {"fem_cut", "fem_slot", "paper_present", "paper_fem"} <= set(rows[0])
    assert (reproduced / "table1.md").stat().st_size > 0
    report = (reproduced / "report.md").read_text()
    assert all(title in report for title, _, _ in ERRATA)


def _row(omega: complex, mode: int = 1) -> dict:
    q = omega.real / (2 * omega.imag) if omega.imag else float("inf")
    return {"mode": mode, "omega_re": omega.real, "omega_im": omega.imag, "frequency_hz": omega.real / 6.283,
            "quality_factor": q, "status": "ok"}


def test_sweep_panels_by_kind_of_mode():
    """Oscillating modes get frequency and Q panels (no Q point in vacuo), purely damped ones
    a decay-rate panel."""
    from beamgen.figures import sweep_panels

    strip = [_row(633.3 + 0j), _row(262.0 + 47.6j), _row(2881.5 + 125.3j, 2)]
    labels = [label for _, _, label in sweep_panels(strip)]
    assert labels == ["frequency Re(omega)/2 pi (Hz)", "Q = Re(omega)/(2 Im(omega))"]
    assert len(sweep_panels(strip)[1][0]) == 2
    tank = [_row(2.82j), _row(4.13j, 2)]
    assert [column for _, column, _ in sweep_panels(tank)] == ["omega_im"]
    assert len(sweep_panels(strip + tank)) == 3


def test_sweep_plot_through_the_cli(tmp_path, capsys):
    """--plot draws the two-panel figure with the other varied parameter as a colour scale."""
    from beamgen.cli import main

    path = tmp_path / "grid.png"
    code = main(["sweep", "--model", "strip", "--vary", "viscosity=0.01:1:2:log", "--vary", "immersion=0.01:0.02:3",
                 "--modes", "1", "--plot", str(path), "--quiet"])
    assert code == 0 and path.stat().st_size > 10_000


def test_sweep_figure_draws_flagged_points_apart(tmp_path, monkeypatch):
    """A coupled-model point certified but `layer-unresolved` is drawn as a faint cross, off its
    mode's line; a failed point is not drawn at all."""
    import matplotlib.pyplot as plt

    from beamgen.figures import sweep_figure
    from beamgen.table import LAYER_UNRESOLVED

    rows = [{**_row(260.0 + 20.0j * k), "viscosity": 0.1 * k, "status": status}
            for k, status in ((1, "ok"), (2, "ok"), (3, LAYER_UNRESOLVED), (4, "failed: no"))]
    drawn = []
    monkeypatch.setattr(plt, "close", drawn.append)
    sweep_figure(rows, ["viscosity"], tmp_path / "flagged.png", "test")
    lines = drawn[0].axes[0].get_lines()
    crosses = [line for line in lines if line.get_marker() == "x" and len(line.get_xdata())]
    assert [list(line.get_xdata()) for line in lines if line.get_marker() != "x"] == [[0.1, 0.2]]
    assert [list(line.get_xdata()) for line in crosses] == [[pytest.approx(0.3)]]
