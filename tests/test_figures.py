"""The figure commands write their files (small sweep, for speed)."""

from __future__ import annotations

import csv

from beamgen.figures import mode_figures, viscosity_figures


def test_viscosity_figures(tmp_path):
    written = viscosity_figures(tmp_path)
    assert [p.name for p in written] == ["viscosity_sweep.csv", "figure3_odd_modes.png", "figure4_even_modes.png"]
    rows = list(csv.DictReader(open(written[0])))
    assert len(rows) == 2000 and all(r["status"] == "ok" for r in rows)
    assert all(p.stat().st_size > 10_000 for p in written[1:])


def test_mode_figures(tmp_path):
    written = mode_figures(tmp_path)
    assert all(p.stat().st_size > 10_000 for p in written)


def test_reproduce_writes_every_comparison(tmp_path):
    """`beamgen reproduce`: Table 1 as Markdown and CSV (24 rows, with both FEM columns), the
    figures and report.md with every erratum."""
    from beamgen.cli import main
    from beamgen.paper import ERRATA

    out = tmp_path / "paper"
    assert main(["reproduce", "--out", str(out), "--resolution", "8"]) == 0
    rows = list(csv.DictReader((out / "table1.csv").open()))
    assert len(rows) == 24 and {"fem_cut", "fem_slot", "paper_present", "paper_fem"} <= set(rows[0])
    for name in ("figure2_mode_shapes.png", "figure3_odd_modes.png", "figure4_even_modes.png",
                 "streamlines_mode1.png", "viscosity_sweep.csv", "table1.md"):
        assert (out / name).stat().st_size > 0
    report = (out / "report.md").read_text()
    assert all(title in report for title, _, _ in ERRATA)
