"""`beamgen sweep`: --vary specs, the table, per-point failures, and a parser that never
crashes (hypothesis)."""

from __future__ import annotations

import csv
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from beamgen.cli import UsageError, build_parser, main, parse_value
from beamgen.grid import Vary, sweep_point
from beamgen.parameters import ParameterError
from beamgen.strip.identify import Resonance
from beamgen.strip.model import StripParameters, mode

KNOWN = set(StripParameters().to_dict())


def test_vary_ranges():
    v = Vary.parse("viscosity=0.01:1:3:log", KNOWN)
    assert v.name == "viscosity" and v.values == pytest.approx((0.01, 0.1, 1.0))
    assert Vary.parse("immersion=0:0.02:5", KNOWN).values == pytest.approx((0, 0.005, 0.01, 0.015, 0.02))


@pytest.mark.parametrize("text", ["viscosity", "viscosity=1:2", "viscosity=1:2:x", "viscosity=0:1:5:log",
                                  "viscosity=1:2:3:cubic", "colour=1:2:3", "viscosity=nan:1:3", "viscosity=1:2:0"])
def test_malformed_vary_is_refused(text):
    with pytest.raises(ParameterError):
        Vary.parse(text, KNOWN)


def test_strip_sweep_table(tmp_path, capsys):
    """Two ranges: one row per point and mode with the contract's columns; every value equals an
    independent solve of that point."""
    out = tmp_path / "grid.csv"
    code = main(["sweep", "--model", "strip", "--vary", "viscosity=0.05:0.2:2:log", "--vary",
                 "immersion=0.01:0.02:3", "--modes", "2", "--out", str(out), "--quiet"])
    assert code == 0
    rows = list(csv.DictReader(out.open()))
    assert len(rows) == 2 * 3 * 2
    assert list(rows[0]) == ["viscosity", "immersion", "mode", "omega_re", "omega_im", "frequency_hz",
                             "quality_factor", "status"]
    for row in rows[::5]:
        exact = mode(StripParameters(viscosity=float(row["viscosity"]), immersion=float(row["immersion"])),
                     int(row["mode"])).omega
        assert row["status"] == "ok"
        assert abs(complex(float(row["omega_re"]), float(row["omega_im"])) / exact - 1) < 1e-9


def test_sweep_verify_writes_each_roots_residual(tmp_path):
    """`beamgen sweep --verify --workers 2`: a residual column, verified in two worker processes,
    equal to the residuals verified here in one (beamgen.sweep(workers=1)) and to the strip
    model's own 30-digit residual of each row's root."""
    import beamgen
    from beamgen.strip.model import StripModel, strip_residual

    out = tmp_path / "verified.csv"
    code = main(["sweep", "--model", "strip", "--vary", "viscosity=0.05:0.2:3:log", "--modes", "2", "--verify",
                 "--workers", "2", "--out", str(out), "--quiet"])
    written = list(csv.DictReader(out.open()))
    assert code == 0 and list(written[0])[-1] == "residual" and len(written) == 6
    here = beamgen.sweep(StripParameters(), model="strip", vary={"viscosity": np.geomspace(0.05, 0.2, 3)},
                         modes=2, verify=True, workers=1)
    for row, mine in zip(written, here):
        model = StripModel(StripParameters(viscosity=mine["viscosity"]))
        omega = complex(mine["omega_re"], mine["omega_im"])
        assert mine["residual"] == pytest.approx(strip_residual(model, omega, complex(model.gamma(omega))), rel=1e-9)
        assert float(row["residual"]) == pytest.approx(mine["residual"], rel=1e-6) and mine["residual"] < 1e-12


def test_the_varied_values_replace_the_base_point_before_it_is_checked(capsys):
    """A 5 mm beam swept over immersions 0..5 mm: the default immersion (10.2 mm, longer than the
    beam) is replaced by the sweep's before the base point is checked; it was refused with
    'immersion must be in [0, 0.005] m, got 0.0102'."""
    code = main(["sweep", "--model", "strip", "--set", "length=0.005", "--vary", "immersion=0:0.005:3",
                 "--modes", "1", "--quiet"])
    assert code == 0 and "3 rows" in capsys.readouterr().out


def test_a_failing_point_is_recorded_not_fatal():
    """An outer point with an impossible value (immersion beyond the beam) gets a 'failed: ...'
    status on its rows; the function returns normally."""
    inner = Vary.parse("viscosity=0.05:0.1:2", KNOWN)
    rows, _ = sweep_point("strip", StripParameters(), {"immersion": 1.0}, inner, 2)
    assert len(rows) == 4 and all(r["status"].startswith("failed: immersion") for r in rows)
    assert all(math.isnan(r["omega_re"]) for r in rows)


@pytest.mark.parametrize("argv, needle", [
    (["sweep"], "--vary"),
    (["sweep", "--vary", "viscosity=1:2"], "--vary"),
    (["sweep", "--model", "fem", "--vary", "viscosity=1:2:3"], "fem"),
    (["sweep", "--vary", "viscosity=1:2:3", "--vary", "viscosity=1:2:3"], "twice"),
    (["sweep", "--vary", "viscosity=1:2:3", "--out", "/nonexistent/dir/x.csv"], "nonexistent"),
    (["sweep", "--model", "strip", "--vary", "tank_width=1:2:3"], "tank_width"),
    (["sweep", "--vary", "viscosity=1:2:3", "--scheduler", "udp:x"], "scheduler"),
    (["sweep", "--vary", "viscosity=1:2:3", "--workers", "2"], "workers"),
    (["sweep", "--vary", "viscosity=0.1:0.2:2", "--vary", "immersion=0.01:0.03:3"], "immersion must be in [0, "),
    (["sweep", "--vary", "position=0.001:0.03:4"], "position must be in (0, tank_width)"),
])
def test_sweep_usage_errors_exit_2(capsys, argv, needle):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and needle in err


COMMAND_WORDS = st.sampled_from(["solve", "sweep", "identify", "response", "regenerate", "--set", "--vary", "--model",
                                 "--modes", "--config", "--resonance", "--spectrum", "--window", "--hydro",
                                 "--observable", "--point", "--json", "--out", "=", ":", "nan", "-1"])


@settings(max_examples=300, deadline=None)
@given(st.lists(st.one_of(st.text(max_size=12), COMMAND_WORDS, st.floats().map(repr)), max_size=6))
def test_parser_never_raises_uncaught(argv):
    """Random words and numbers: parsing either succeeds or is a UsageError (exit 2), never
    another exception."""
    try:
        build_parser().parse_args(argv)
    except UsageError:
        pass


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=30), st.text(max_size=30))
def test_value_and_spec_parsers_never_raise_uncaught(name, text):
    """--set values, --vary specs and --resonance specs: a value or a clear ParameterError/UsageError."""
    for call in (lambda: parse_value(name, text), lambda: Vary.parse(f"{name}={text}", KNOWN),
                 lambda: Resonance.parse(text)):
        try:
            call()
        except (UsageError, ParameterError):
            pass


@settings(max_examples=100, deadline=None)
@given(st.lists(st.text(max_size=10), min_size=1, max_size=4).filter(
    lambda a: a[0] not in ("solve", "sweep", "identify", "response", "reproduce", "regenerate")))
def test_main_answers_garbage_with_exit_2(argv):
    """Anything that is not a command: exit status 2, no traceback."""
    assert main(argv) == 2


def test_dask_local_cluster_gives_the_same_rows():
    """The grid on a Dask LocalCluster (2 workers, threads) equals the in-process run, row by row."""
    from distributed import LocalCluster

    from beamgen.grid import run

    ranges = [Vary.parse("rho_fluid=800:1200:3", KNOWN), Vary.parse("viscosity=0.05:0.1:3:log", KNOWN)]
    here = run("strip", StripParameters(), ranges, 2)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=False) as cluster:
        there = run("strip", StripParameters(), ranges, 2, scheduler=cluster.scheduler_address)
    assert len(here) == len(there) == 3 * 3 * 2
    for a, b in zip(here, there):
        assert a == b


def test_parquet_output_or_a_clear_error(tmp_path, capsys):
    """--out *.parquet writes Parquet when pyarrow is installed, and otherwise says so (exit 2)."""
    out = tmp_path / "grid.parquet"
    code = main(["sweep", "--model", "strip", "--vary", "viscosity=0.05:0.1:2", "--modes", "1", "--out", str(out),
                 "--quiet"])
    try:
        import pyarrow.parquet as pq
    except ImportError:
        assert code == 2 and "pyarrow" in capsys.readouterr().err
        return
    assert code == 0 and pq.read_table(out).num_rows == 2


SMALL_GRID = ["sweep", "--model", "strip", "--vary", "rho_fluid=900:1100:2", "--vary", "viscosity=0.05:0.1:2:log",
              "--modes", "1"]


def test_tcp_scheduler_and_local_cluster_write_the_in_process_table(tmp_path):
    """`--scheduler tcp://HOST:PORT` on a running scheduler, and `--scheduler local` (its own
    LocalCluster of worker processes), write byte-identical tables to the in-process run."""
    from distributed import LocalCluster

    tables = {}
    assert main(SMALL_GRID + ["--out", str(tmp_path / "here.csv"), "--quiet"]) == 0
    tables["here"] = (tmp_path / "here.csv").read_bytes()
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=False, protocol="tcp://") as cluster:
        assert cluster.scheduler_address.startswith("tcp://")
        assert main(SMALL_GRID + ["--out", str(tmp_path / "tcp.csv"), "--quiet",
                                  "--scheduler", cluster.scheduler_address]) == 0
    assert main(SMALL_GRID + ["--out", str(tmp_path / "local.csv"), "--quiet", "--scheduler", "local",
                              "--workers", "1"]) == 0
    assert (tmp_path / "tcp.csv").read_bytes() == tables["here"]
    assert (tmp_path / "local.csv").read_bytes() == tables["here"]


@pytest.mark.parametrize("terminal, quiet, shown", [(True, False, True), (True, True, False), (False, False, False)])
def test_progress_bar_only_on_a_terminal_and_not_quiet(monkeypatch, capsys, terminal, quiet, shown):
    """tqdm draws on stderr when it is a terminal, and not under --quiet or when it is not one."""
    import sys

    monkeypatch.setattr(sys.stderr, "isatty", lambda: terminal, raising=False)
    assert main(SMALL_GRID + (["--quiet"] if quiet else [])) == 0
    err = capsys.readouterr().err
    assert ("4/4" in err and "point" in err) == shown


def test_api_rows_hold_plain_python_values():
    """beamgen.sweep's rows print as plain numbers: no np.float64(...) in them, over an outer
    and an inner range given as NumPy arrays."""
    import beamgen

    rows = beamgen.sweep(beamgen.StripParameters(), model="strip", modes=1,
                         vary={"immersion": np.array([0.005, 0.01]), "viscosity": np.array([0.5, 1.0])})
    assert len(rows) == 4
    assert all(type(value) in (float, int, str) for row in rows for value in row.values()), rows[0]
