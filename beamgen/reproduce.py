"""`beamgen reproduce`: every comparison with the paper, regenerated into one folder.

``--model tank`` (the default), the coupled tank model: table1.md and table1.csv (its 24
lowest modes with the family each belongs to, the finite-element reference with the beam as a
cut and as a slot, the paper's Present and FEM columns), the deflection of its first two modes
that move the beam (the paper's Figure 2), the streamlines of the 24 modes with the beam
(Figures 5-8), its two beam modes continued over viscosity in Hz and Q (what the paper's
Figures 3-4 plot) with their CSV, and report.md.

``--model paper``, the paper's equations as derived: the same table with their roots, Figures
3-4 as tracked decay rates with their CSV, Figure 2 and a streamline plot (Figures 5-8), and
report.md with the errata.

``--model plate``, the 3-D plate model: Table 1 in its 2-D limit (tank_length = width), its 24
lowest modes from the classes even and odd in x; the cube tank's two beam modes and 6 slowest
fluid modes beside the 3-D FEM's (cube.md, cube.csv); beam mode 1's flow in the cube; its first
beam mode over tank_length from 1.05 widths to the cube (CSV and figure); and report.md.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from .figures import (
    coupled_deflection_figure,
    coupled_streamline_figures,
    mode_figures,
    sweep_figure,
    viscosity_figures,
)
from .paper.solver import solve
from .paper.table1 import ERRATA, TABLE1_FEM, TABLE1_PRESENT
from .parameters import TankParameters
from .plate.operator import Resolution as PlateResolution
from .roots import Box
from .table import LAYER_UNRESOLVED, VALUED, write_table
from .tank.operator import Resolution

MODES = len(TABLE1_PRESENT)
# The coupled model's beam-mode sweep: the viscosities of docs/coupled_model.md's figure, and a
# box that holds the paper's first two beam modes over them and no other mode (at 0.1 Pa s they
# are 237.6 + 27.3j and 3088 + 90j rad/s; the Table 1 modes lie on the imaginary axis, Re = 0)
BEAM_VISCOSITIES = (0.02, 2.0)
BEAM_BOX = Box(150.0, 3500.0, 1.0, 300.0)
DEFAULT_POINTS = {"tank": 30, "paper": 200, "plate": 8}
# The streamline figures' grid and series: psi moves by at most 4.4e-4 of its largest value from
# these to 200 indices and 512 nodes (modes 1, 2, 3, 13, 24; docs/coupled_model.md, "The flow")
FLOW_GRID, FLOW_INDICES, FLOW_NODES = 41, 100, 256
# The coupled model's resolution for Table 1, its shapes and flows: the default (the tests use a
# coarser one)
TABLE1_RESOLUTION = Resolution()


@dataclass(frozen=True)
class Column:
    """One column of Table 1: its CSV name, its Markdown title and format, a value per order."""

    name: str
    title: str
    values: list
    format: str = "{:.3f}"


def fem_columns(resolution: int) -> tuple[list[Column], str]:
    """The FEM's decay rates of the 24 lowest modes, beam as a cut and as a slot, and a note
    (empty, or why the columns are missing: no scikit-fem)."""
    try:
        from .fem.eigen import solve_fem
    except ImportError:
        return [], "The finite-element columns need scikit-fem (pip install 'beamgen[fem]')."
    p = TankParameters()
    return [Column(f"fem_{shape}", f"FEM, beam as a {shape} (N = {resolution})",
                   [m.omega.imag for m in solve_fem(p, MODES, resolution, 0j, shape).modes])
            for shape in ("cut", "slot")], ""


def table1(out: Path, resolution: int, model: list[Column]) -> str:
    """Table 1: the ``model`` columns, the FEM's and the paper's two, into table1.csv and
    table1.md; returns the Markdown."""
    fem, note = fem_columns(resolution)
    columns = [*model, *fem, Column("paper_present", "paper Present", list(TABLE1_PRESENT), "{:.2f}"),
               Column("paper_fem", "paper FEM (COMSOL)", list(TABLE1_FEM), "{:.2f}")]
    orders = range(min(len(c.values) for c in columns))
    write_table([{"order": i + 1, **{c.name: c.values[i] for c in columns}} for i in orders], out / "table1.csv")
    markdown = markdown_table(["order", *(c.title for c in columns)],
                              [[str(i + 1), *(c.format.format(c.values[i]) for c in columns)] for i in orders])
    markdown += ("\n" + note + "\n" if note else "")
    (out / "table1.md").write_text(markdown, encoding="utf-8")
    return markdown


def markdown_table(header: list[str], rows: list[list[str]]) -> str:
    """A Markdown table of the cells given, its lines ended."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    return "\n".join(lines + ["| " + " | ".join(row) + " |" for row in rows]) + "\n"


def reproduce(out: Path, resolution: int = 64, points: int | None = None, model: str = "tank") -> list[Path]:
    """Everything into ``out`` for ``model`` ("tank", "paper" or "plate"), the 2-D FEM at
    ``resolution`` cells across and the sweep at ``points`` values (viscosities; the plate's
    tank lengths; default DEFAULT_POINTS); the list of files written."""
    out.mkdir(parents=True, exist_ok=True)
    count = points or DEFAULT_POINTS[model]
    return {"tank": _coupled, "paper": _paper, "plate": _plate}[model](out, resolution, count)


def _coupled(out: Path, resolution: int, points: int) -> list[Path]:
    from .grid import Vary, run
    from .tank.flow import flow
    from .tank.operator import Operator
    from .tank.shapes import deflection
    from .tank.solver import lowest

    p = TankParameters()
    operator = Operator(p, TABLE1_RESOLUTION)
    found = lowest(p, MODES, TABLE1_RESOLUTION, operator=operator)
    shapes = [deflection(operator, m.omega) for m in found.modes]
    family = ["beam at rest" if shape.at_rest else "beam moves" for shape in shapes]
    markdown = table1(out, resolution, [
        Column("coupled_s", "coupled model s (1/s)", [abs(m.omega) for m in found.modes], "{:.4f}"),
        Column("family", "family", family, "{}")])
    moving = [(i, m.omega, shape) for i, (m, shape) in enumerate(zip(found.modes, shapes), start=1)
              if not shape.at_rest][:2]
    figure2 = coupled_deflection_figure(out / "figure2_beam_deflection.png", p, moving)
    x, y = np.linspace(0, p.tank_width, FLOW_GRID), np.linspace(0, p.tank_depth, FLOW_GRID)
    flows = [(i, m.omega, flow(operator, m.omega, x, y, FLOW_INDICES, FLOW_NODES), shape)
             for i, (m, shape) in enumerate(zip(found.modes, shapes), start=1)]
    streamlines = coupled_streamline_figures(out, p, flows)
    low, high = BEAM_VISCOSITIES
    rows = run("tank", p, [Vary("viscosity", tuple(np.geomspace(low, high, points)))], 2, contour=BEAM_BOX)
    write_table(rows, out / "beam_modes_viscosity.csv")
    sweep = sweep_figure(rows, ["viscosity"], out / "beam_modes_viscosity.png",
                         f"coupled tank model, paper's case: its first two beam modes over {low:g}-{high:g} Pa s")
    valued = sum(r["status"] in VALUED for r in rows)
    unresolved = sum(r["status"] == LAYER_UNRESOLVED for r in rows)
    report = [
        "# beamgen's coupled tank model and Abassi, El Baroudi & Razafimahery (2016)", "",
        "Regenerated by `beamgen reproduce` (the coupled model; `--model paper` for the paper's equations).", "",
        "## Table 1", "",
        "Decay rates s (1/s) of the 24 lowest modes, omega = j s. The family is read from T's null vector: "
        "the beam moves (F_x) or stays at rest as a no-slip barrier (F_y).", "", markdown,
        "## Figure 2", "",
        "Deflection of the first two modes that move the beam, tip to clamp.", "",
        "![beam deflection](figure2_beam_deflection.png)", "",
        "## The beam modes against viscosity (what Figures 3-4 plot)", "",
        f"The first two beam modes, found in the box {BEAM_BOX.x0:g} <= Re omega <= {BEAM_BOX.x1:g}, "
        f"{BEAM_BOX.y0:g} <= Im omega <= {BEAM_BOX.y1:g} rad/s at {low:g} Pa s and continued over {points} "
        f"viscosities to {high:g} Pa s (`beam_modes_viscosity.csv`); {valued} of {len(rows)} points certified"
        + (f", {unresolved} of them marked `{LAYER_UNRESOLVED}` (drawn as crosses): the kernel's series stops "
           "short of the Stokes layer there." if unresolved else ", each with its Stokes layer resolved."), "",
        "![beam modes against viscosity](beam_modes_viscosity.png)", "",
        "## Figures 5-8", "",
        "Streamlines (contours of Re psi) of the 24 modes, with the beam drawn deflected where the mode moves "
        "it; the fluid's velocity is the tank's Green's function applied to the beam's force density.", "",
        *[f"![streamlines]({path.name})" for path in streamlines], "",
        "The paper's equations give other roots and fields: `beamgen reproduce --model paper` "
        "(docs/paper_review.md lists the errata).",
    ]
    (out / "report.md").write_text("\n".join(report) + "\n", encoding="utf-8")
    return [out / "table1.md", out / "table1.csv", figure2, *streamlines, out / "beam_modes_viscosity.csv", sweep,
            out / "report.md"]


def _paper(out: Path, resolution: int, points: int) -> list[Path]:
    analytic = solve(TankParameters(), MODES)
    markdown = table1(out, resolution, [
        Column("analytic_s", "analytic model s", [abs(m.omega) for m in analytic.modes], "{:.2f}"),
        Column("analytic_n", "n", [m.n for m in analytic.modes], "{}")])
    figures = viscosity_figures(out, points=points) + mode_figures(out, modes=analytic.modes[:12])
    report = [
        "# beamgen and Abassi, El Baroudi & Razafimahery (2016)", "",
        "Regenerated by `beamgen reproduce --model paper`. Decay rates s in 1/s of the purely damped modes "
        "omega = j s.", "",
        "## Table 1", "", markdown,
        "The finite-element reference reproduces the paper's COMSOL column (beam as a cut) and its Present "
        "column (beam as a slot of its thickness); the analytic model derived from the paper's equations "
        "reproduces neither (docs/paper_review.md says why).", "",
        "## Figures", "",
        f"Figures 3 and 4: the analytic model's 10 lowest modes continued over {points} viscosities 0.01-2 "
        "Pa s (`viscosity_sweep.csv`); they are purely damped, so |omega| is a decay rate.", "",
        "![odd orders](figure3_odd_modes.png) ![even orders](figure4_even_modes.png)", "",
        "Figure 2 and the streamlines of mode 1 (analytic model):", "",
        "![mode shapes](figure2_mode_shapes.png) ![streamlines](streamlines_mode1.png)", "",
        "## Errata of the paper", "",
    ]
    report += [f"{i}. **{title}.** {text} ({test})." for i, (title, text, test) in enumerate(ERRATA, start=1)]
    (out / "report.md").write_text("\n".join(report) + "\n", encoding="utf-8")
    return [out / "table1.md", out / "table1.csv", *figures, out / "report.md"]


# The plate model's resolution for its reproduction: the default (the tests use a coarser one),
# and its sweep's first tank length in plate widths (gaps under 2% of the width are refused)
PLATE_RESOLUTION = PlateResolution()
SWEEP_FROM = 1.05


def _plate(out: Path, resolution: int, points: int) -> list[Path]:
    from .figures import plate_flow_figure
    from .grid import Vary, run
    from .plate import reference
    from .plate.flow import flow
    from .plate.operator import Operator as PlateOperator
    from .plate.solver import lowest, solve

    limit = TankParameters()
    classes = [(m, symmetry) for symmetry, count in (("beam", 13), ("odd_x", 11))
               for m in lowest(limit, count, replace(PLATE_RESOLUTION, width_size=1), False, symmetry).modes]
    classes.sort(key=lambda pair: abs(pair[0].omega))
    markdown = table1(out, resolution, [
        Column("plate_s", "plate model s (1/s)", [abs(m.omega) for m, _ in classes], "{:.4f}"),
        Column("class", "class", [symmetry for _, symmetry in classes], "{}")])
    cube = replace(limit, tank_length=limit.tank_width)
    rows = []
    beam = solve(cube, 2, PLATE_RESOLUTION, cover=PLATE_RESOLUTION == PlateResolution(), verify=True)
    for order, (m, fem) in enumerate(zip(beam.modes, reference.BEAM_MODES), start=1):
        rows.append({"mode": f"beam {order}", "class": "beam", "plate_re": m.omega.real, "plate_im": m.omega.imag,
                     "estimate": m.error_estimate, "verified_residual": m.verified_residual, "fem3d_re": fem.real,
                     "fem3d_im": fem.imag})
    for symmetry, (low, high) in reference.FLUID_BOXES.items():
        found = solve(cube, resolution=PLATE_RESOLUTION, boxes=[Box(-0.3, 0.3, low, high)], symmetry=symmetry,
                      cover=False, verify=True)
        for m, fem in zip(found.modes, reference.FLUID_MODES[symmetry][-1]):
            rows.append({"mode": "fluid", "class": symmetry, "plate_re": 0.0, "plate_im": m.omega.imag,
                         "estimate": m.error_estimate, "verified_residual": m.verified_residual, "fem3d_re": 0.0,
                         "fem3d_im": fem})
    write_table(rows, out / "cube.csv")
    cells = []
    for r in rows:
        mine, theirs = complex(r["plate_re"], r["plate_im"]), complex(r["fem3d_re"], r["fem3d_im"])
        shown = [f"{w:.4f}" if w.real else f"{w.imag:.5f}j" for w in (mine, theirs)]
        cells.append([r["mode"], r["class"], shown[0], f"{r['estimate']:.1e}", f"{r['verified_residual']:.1e}",
                      shown[1], f"{abs(mine / theirs - 1):.1e}"])
    cube_table = markdown_table(["mode", "class", "plate model (rad/s)", "its error estimate",
                                 "residual at 30 digits", "3-D FEM (rad/s)", "relative difference"], cells)
    (out / "cube.md").write_text(cube_table, encoding="utf-8")
    operator = PlateOperator(cube, PLATE_RESOLUTION)
    omega = beam.modes[0].omega
    x, z = np.linspace(0, cube.tank_width, FLOW_GRID), np.linspace(0, cube.effective_tank_length, FLOW_GRID)
    vertical = flow(operator, omega, x, np.linspace(0, cube.tank_depth, FLOW_GRID), [cube.effective_z_position])
    horizontal = flow(operator, omega, x, [cube.tank_depth - cube.immersion / 2], z)
    figure = plate_flow_figure(out / "cube_flow_mode1.png", cube, omega, vertical, horizontal)
    lengths = tuple(np.linspace(SWEEP_FROM * cube.width, cube.tank_width, points))
    swept = run("plate", replace(cube, tank_length=lengths[0]), [Vary("tank_length", lengths)], 1,
                resolution=None if PLATE_RESOLUTION == PlateResolution() else PLATE_RESOLUTION)
    write_table(swept, out / "beam_mode_tank_length.csv")
    sweep = sweep_figure(swept, ["tank_length"], out / "beam_mode_tank_length.png",
                         "plate model, paper's beam: beam mode 1 over the tank's length across the beam")
    report = [
        "# beamgen's 3-D plate model and Abassi, El Baroudi & Razafimahery (2016)", "",
        "Regenerated by `beamgen reproduce --model plate` (docs/plate.md).", "",
        "## Table 1 in the 2-D limit", "",
        "With tank_length = width the plate spans the tank and the plate model is the 2-D coupled model: "
        "its 24 lowest modes, from the class even in x (f_x) and the class odd in x (f_y).", "", markdown,
        "## The cube tank against the 3-D FEM", "",
        "The paper's beam in a tank 20.4 mm each way: both beam modes (the FEM's finest mesh) and the 6 slowest "
        "fluid modes in their four symmetry classes (the FEM at order 4), each box certified and each mode's "
        "residual verified with T recomputed in ball arithmetic.", "", cube_table,
        "Beam mode 1's flow through the plate's mid-width and across it half way down:", "",
        f"![flow]({figure.name})", "",
        "## Beam mode 1 over the tank's length", "",
        f"From {SWEEP_FROM:g} plate widths to the cube, {points} points (`beam_mode_tank_length.csv`).", "",
        f"![beam mode 1 over tank_length]({sweep.name})",
    ]
    (out / "report.md").write_text("\n".join(report) + "\n", encoding="utf-8")
    return [out / "table1.md", out / "table1.csv", out / "cube.md", out / "cube.csv", figure,
            out / "beam_mode_tank_length.csv", sweep, out / "report.md"]
