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
