"""The figure commands write their files (small sweep, for speed)."""

from __future__ import annotations

import collections
import contextlib
import csv

import pytest


@contextlib.contextmanager
def _reproduce(out, arguments: list[str], **patches):
    """`beamgen reproduce --out OUT *arguments` with ``patches`` set on beamgen.reproduce: the
    folder and the figures drawn, each by its file's name (kept from matplotlib.pyplot.close
    for the checks of what was drawn, and closed after)."""
    import matplotlib.pyplot as plt

    from beamgen import reproduce
    from beamgen.cli import main

    kept: list = []
    with pytest.MonkeyPatch.context() as patch:
        for name, value in patches.items():
            patch.setattr(reproduce, name, value)
        patch.setattr(plt, "close", kept.append)
        assert main(["reproduce", "--out", str(out), *arguments]) == 0
    try:
        yield out, {fig.get_label(): fig for fig in kept}
    finally:
        for fig in kept:
            plt.close(fig)


@pytest.fixture(scope="module")
def paper_run(tmp_path_factory, paper_spectrum):
    """`beamgen reproduce --model paper --resolution 8 --points 20` once: every figure function of
    the paper's model runs inside it. Its Table 1 is the session's paper_spectrum (the same
    solve, made once per run: conftest). The folder and the figures drawn."""
    from beamgen import reproduce
    from beamgen.parameters import TankParameters

    original = reproduce.solve

    def solve(parameters, modes):
        same = parameters == TankParameters() and modes == len(paper_spectrum.modes)
        return paper_spectrum if same else original(parameters, modes)

    out = tmp_path_factory.mktemp("reproduce") / "paper"
    with _reproduce(out, ["--model", "paper", "--resolution", "8", "--points", "20"], solve=solve) as run:
        yield run


@pytest.fixture(scope="module")
def reproduced(paper_run):
    return paper_run[0]


@pytest.fixture(scope="module")
def coupled_run(tmp_path_factory):
    """`beamgen reproduce` (the coupled model) with a coarse FEM, a coarse coupled resolution and
    its beam-mode sweep over two viscosities of a short range: the defaults take minutes. The
    folder and the figures drawn."""
    from beamgen.tank.operator import Resolution

    out = tmp_path_factory.mktemp("reproduce") / "coupled"
    # Table 1 at a coarse resolution, within 4.3e-4 of the default (docs/coupled_model.md)
    with _reproduce(out, ["--resolution", "8", "--points", "2"], BEAM_VISCOSITIES=(0.1, 0.12),
                    TABLE1_RESOLUTION=Resolution(6, 32, 50)) as run:
        yield run


@pytest.fixture(scope="module")
def coupled_reproduced(coupled_run):
    return coupled_run[0]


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
    """Oscillating modes get frequency and Q panels (the Q panel holds the point in vacuo too,
    Q infinite, drawn on its edge), purely damped ones a decay-rate panel; a sweep with no
    damping at all has no Q panel."""
    from beamgen.figures import sweep_panels

    strip = [_row(633.3 + 0j), _row(262.0 + 47.6j), _row(2881.5 + 125.3j, 2)]
    assert [column for _, column, _ in sweep_panels(strip)] == ["frequency_hz", "quality_factor"]
    assert sweep_panels(strip)[0][2].startswith("frequency $")
    assert len(sweep_panels(strip)[1][0]) == 3
    assert [column for _, column, _ in sweep_panels(strip[:1])] == ["frequency_hz"]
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
    # viscosity in mPa s
    assert [list(line.get_xdata()) for line in lines if line.get_marker() != "x"] == [[100, 200]]
    assert [list(line.get_xdata()) for line in crosses] == [[pytest.approx(300)]]


# The figure style (issue 35, item 6): every figure is drawn, then read back from its canvas.

def _shown_tick_labels(axis) -> list:
    """The tick labels ``axis`` shows: visible, not empty, their tick inside the view."""
    low, high = sorted(axis.get_view_interval())
    span = high - low
    labels = []
    for tick in axis.get_major_ticks() + axis.get_minor_ticks():
        inside = low - 1e-9 * span <= tick.get_loc() <= high + 1e-9 * span
        labels += [label for label in (tick.label1, tick.label2)
                   if inside and label.get_visible() and label.get_text()]
    return labels


def _tick_faults(fig) -> list[str]:
    """What is wrong with ``fig``'s tick labels, drawn: two labels of an axis that overlap, and
    a label in the form a x 10^b on an axis spanning less than 3 decades."""
    import numpy as np

    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    faults = []
    for ax in fig.axes:
        for name, axis in (("x", ax.xaxis), ("y", ax.yaxis)):
            labels = _shown_tick_labels(axis)
            boxes = [label.get_window_extent(renderer) for label in labels]
            faults += [f"{fig.get_label()} {name}: {labels[i].get_text()!r} overlaps {labels[j].get_text()!r}"
                       for i in range(len(boxes)) for j in range(i + 1, len(boxes)) if boxes[i].overlaps(boxes[j])]
            low, high = sorted(axis.get_view_interval())
            decades = np.log10(high / low) if axis.get_scale() == "log" else 0.0
            if decades < 3:
                faults += [f"{fig.get_label()} {name}: {label.get_text()!r}" for label in labels
                           if "times10^" in label.get_text().replace(" ", "").replace("\\", "")]
    return faults


def _figure_lines(fig) -> list[str]:
    """Every line of text in ``fig``'s titles and figure texts."""
    texts = [*fig.texts, *([fig._suptitle] if fig._suptitle else []), *(ax.title for ax in fig.axes)]
    return [line for text in texts for line in text.get_text().split("\n") if line]


@pytest.fixture(scope="module")
def strip_sweep():
    """A strip sweep over immersion 0-200 um (in metres: the axis users saw as one string of
    digits) at two viscosities, modes 1-2: at immersion 0 there is no fluid on the beam (Q
    infinite, Im omega 0)."""
    from beamgen.grid import Vary, run
    from beamgen.parameters import StripParameters

    ranges = [Vary("viscosity", (0.01, 1.0)), Vary("immersion", tuple(float(v) for v in
                                                                       [0, 2.5e-5, 5e-5, 1e-4, 1.5e-4, 2e-4]))]
    return run("strip", StripParameters(), ranges, 2)


def _drawn_sweep(rows, names, tmp_path, monkeypatch):
    import matplotlib.pyplot as plt

    from beamgen.figures import sweep_figure

    kept = []
    monkeypatch.setattr(plt, "close", kept.append)
    sweep_figure(rows, names, tmp_path / "sweep.png", "test")
    return kept[0]


def test_strip_immersion_sweep_reads_in_micrometres_and_shows_q_infinite(strip_sweep, tmp_path, monkeypatch):
    """The sweep figure over immersion 0-200 um: the axis in um with no two tick labels
    overlapping; the points of immersion 0 (Q infinite: no fluid) are each drawn on the Q
    panel's top edge, one marker per mode and viscosity, and the legend says what they are."""
    assert sum(r["immersion"] == 0 and r["quality_factor"] == float("inf") for r in strip_sweep) == 4
    fig = _drawn_sweep(strip_sweep, ["viscosity", "immersion"], tmp_path, monkeypatch)
    assert _tick_faults(fig) == []
    frequency, q = fig.axes[:2]
    assert "(µm)" in q.get_xlabel()
    on_top = [line for line in q.get_lines() if line.get_marker() == "^"]
    assert sorted(x for line in on_top for x in line.get_xdata()) == [0.0] * 4
    assert all(list(line.get_ydata()) == [1.0] * len(line.get_xdata()) for line in on_top)
    legend = [text.get_text() for ax in fig.axes if ax.get_legend() for text in ax.get_legend().get_texts()]
    assert any(r"Q = \infty" in text for text in legend)


def test_sweep_tick_labels_on_a_log_axis_of_two_decades(tmp_path, monkeypatch):
    """A sweep over viscosity 0.02-2 Pa s (log), frequency 25-500 Hz and Q 1-30 (log, less
    than 3 decades each): plain numbers, no a x 10^b, and no two labels overlapping."""
    import numpy as np

    viscosity = np.geomspace(0.02, 2.0, 12)
    rows = [{**_row(2 * np.pi * f * (1 + 1j / (2 * q)), mode), "viscosity": v}
            for mode, (f0, q0) in enumerate(((25.0, 1.0), (500.0, 30.0)), start=1)
            for v, f, q in zip(viscosity, np.linspace(f0 * 1.2, f0, 12), np.geomspace(q0 * 1.5, q0, 12))]
    fig = _drawn_sweep(rows, ["viscosity"], tmp_path, monkeypatch)
    assert _tick_faults(fig) == []
    assert [ax.get_yscale() for ax in fig.axes[:2]] == ["log", "log"] and fig.axes[0].get_xscale() == "log"


def test_response_figure_over_25_to_500_hz(tmp_path, monkeypatch):
    """`beamgen response --plot` over 25-500 Hz: a log frequency axis read as plain numbers
    (100, 200, ...; never 2 x 10^2), no tick labels overlapping, and the caption's every
    parameter whole on its line, with its unit."""
    import matplotlib.pyplot as plt

    from beamgen.cli import main
    from beamgen.parameters import StripParameters

    kept = []
    monkeypatch.setattr(plt, "close", kept.append)
    path = tmp_path / "response.png"
    assert main(["response", "--from", "25", "--to", "500", "--points", "60", "--plot", str(path)]) == 0
    fig = kept[0]
    assert _tick_faults(fig) == []
    frequency = fig.axes[-1].xaxis
    assert frequency.get_scale() == "log"
    assert {"100", "200"} <= {label.get_text() for label in _shown_tick_labels(frequency)}
    _check_caption(_figure_lines(fig), set(StripParameters().to_dict()) | {"temperature"})
    assert b"matplotlib" not in path.read_bytes()  # no version in the PNG: committed figures stay put


def _check_caption(lines: list[str], names: set[str]) -> None:
    """Each of ``names`` appears once in ``lines`` as a whole item "name = value unit" (the unit
    there for each parameter that has one), never broken across two lines."""
    import re

    from beamgen.parameters import UNITS

    item = re.compile(r"(?P<name>[A-Za-z_]+) = (?P<value>-?\d[\d.]*(?:e[+-]?\d+)?)(?: (?P<unit>[^,;]+))?")
    found = {}
    for line in lines:
        for part in re.split(r"[,;] ", line.rstrip(",;")):
            if "=" in part:
                match = item.fullmatch(part.split(": ")[-1])
                assert match, f"a parameter broken across lines: {part!r} in {line!r}"
                found[match["name"]] = match["unit"]
    assert set(found) == names
    assert all(found[name] for name in names if name in UNITS or name == "temperature")


def test_sweep_caption_keeps_each_value_with_its_unit(tmp_path, monkeypatch):
    """`beamgen sweep --plot` of the tank model (eleven fixed parameters, several lines): every
    fixed parameter whole on its line, with its unit."""
    import matplotlib.pyplot as plt

    from beamgen.cli import main
    from beamgen.parameters import TankParameters

    kept = []
    monkeypatch.setattr(plt, "close", kept.append)
    captured = {}
    from beamgen import grid

    def run(model, base, ranges, modes, *args, **kwargs):
        captured["base"] = base
        return [{**_row(260.0 + 20.0j, 1), "viscosity": v} for v in (0.1, 0.2)]

    monkeypatch.setattr(grid, "run", run)
    assert main(["sweep", "--vary", "viscosity=0.1:0.2:2", "--modes", "1", "--plot", str(tmp_path / "s.png"),
                 "--quiet"]) == 0
    lines = _figure_lines(kept[0])
    assert len(lines) >= 3
    _check_caption(lines, set(TankParameters().to_dict()) - {"viscosity"})


def test_paper_figures_read_well(paper_run):
    """The paper model's figures (3-4, 2, the streamlines): no two tick labels overlap, no
    a x 10^b label on an axis of less than 3 decades; Figure 2's shapes are normalised as
    labelled (largest |u| = 1, no offset such as 1e-5 on the axis); the streamlines have a
    colour bar of the speed."""
    _, figures = paper_run
    assert set(figures) == {"figure3_odd_modes.png", "figure4_even_modes.png", "figure2_mode_shapes.png",
                            "streamlines_mode1.png"}
    assert [fault for fig in figures.values() for fault in _tick_faults(fig)] == []
    shapes = figures["figure2_mode_shapes.png"].axes[0]
    curves = [line for line in shapes.get_lines() if len(line.get_xdata()) > 2]
    assert len(curves) == 2
    assert all(max(abs(x) for x in line.get_xdata()) == pytest.approx(1.0, abs=1e-9) for line in curves)
    assert shapes.xaxis.get_offset_text().get_text() == ""
    _check_colour_bar(figures["streamlines_mode1.png"])


def _check_colour_bar(fig) -> None:
    bars = [ax for ax in fig.axes if ax.get_label() == "<colorbar>"]
    assert len(bars) == 1 and "speed" in bars[0].get_ylabel()


def test_coupled_figures_read_well(coupled_run):
    """The coupled model's figures (2, 5-8 and the beam modes over viscosity): no two tick
    labels overlap, no a x 10^b label on an axis of less than 3 decades; each streamline figure
    has one colour bar, of the speed."""
    _, figures = coupled_run
    streamlines = [fig for name, fig in figures.items() if name.startswith("streamlines_modes_")]
    assert len(streamlines) == 4 and {"figure2_beam_deflection.png", "beam_modes_viscosity.png"} <= set(figures)
    assert [fault for fig in figures.values() for fault in _tick_faults(fig)] == []
    for fig in streamlines:
        _check_colour_bar(fig)


def test_si_prefixes_and_scales():
    """The prefix puts the largest value in [1, 1000) (compound units keep theirs); an axis is
    logarithmic for positive data spanning more than a factor 10."""
    from beamgen.figures import quantity, scale_for, si_unit

    assert si_unit("m", [0.0, 0.0306]) == (pytest.approx(1e3), "mm")
    assert si_unit("m", [2e-4]) == (pytest.approx(1e6), "µm")
    assert si_unit("Hz", [25.0, 500.0]) == (1.0, "Hz")
    assert si_unit("kg/m^3", [9450.0]) == (1.0, "kg/m^3")
    assert [quantity(v, u) for v, u in ((200e9, "Pa"), (1.27e-4, "m"), (0.1, "Pa s"), (965.0, "kg/m^3"))] == [
        "200 GPa", "127 µm", "100 mPa s", "965 kg/m$^{3}$"]
    assert [scale_for(v) for v in ([25, 500], [0.1, 0.12], [0.0, 0.03], [-1.0, 100.0])] == [
        "log", "linear", "linear", "linear"]
