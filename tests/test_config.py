"""A TOML config file holds a command's parameters (top level, or in [beam], [fluid], [tank])
and its options (model, modes, hydro, ...); the command line wins; every bad key gets one line."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from beamgen.cli import main

AFM = """
model = "strip"
modes = 2
hydro = "2d"
json = true

[beam]
E = 169e9
rho_beam = 2330
width = 29e-6
thickness = 2e-6
length = 397e-6

[fluid]
rho_fluid = 997
viscosity = 8.9e-4
immersion = 397e-6
"""


def solve_with(tmp_path, capsys, text: str, *argv: str) -> tuple[int, str, str]:
    path = tmp_path / "case.toml"
    path.write_text(text)
    code = main(["solve", "--config", str(path), *argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_the_model_its_options_and_tables_of_parameters(tmp_path, capsys):
    """model = "strip" and a [beam] table were refused ("model must be a number")."""
    code, out, _ = solve_with(tmp_path, capsys, AFM)
    document = json.loads(out)
    assert code == 0 and document["model"] == "strip" and len(document["modes"]) == 2
    assert document["parameters"]["width"] == 29e-6 and document["parameters"]["viscosity"] == 8.9e-4


def test_the_command_line_wins_over_the_file(tmp_path, capsys):
    code, out, _ = solve_with(tmp_path, capsys, AFM, "--modes", "1", "--set", "viscosity=1e-3")
    document = json.loads(out)
    assert code == 0 and len(document["modes"]) == 1 and document["parameters"]["viscosity"] == 1e-3


def test_a_sweep_from_its_file(tmp_path, capsys):
    path = tmp_path / "sweep.toml"
    path.write_text('model = "strip"\nvary = ["viscosity=0.5:1:2"]\nmodes = 1\nquiet = true\n')
    assert main(["sweep", "--config", str(path)]) == 0
    assert capsys.readouterr().out.startswith("sweep: 2 rows (2 points x 1 modes)")


@pytest.mark.parametrize("text, needle", [
    ("mdoes = 3\n", "unknown key 'mdoes': not a parameter (E, "),
    ("modes = 'six'\n", "modes must be an integer, got 'six'"),
    ("verify = 'no'\n", "verify must be true or false"),
    ("viscosity = 'thick'\n", "viscosity must be a number (Pa s), got 'thick'"),
    ("[flud]\nviscosity = 1\n", "[flud] is not a table of parameters"),
    ("[beam]\nwidht = 1e-3\n", "[beam] 'widht' is not a parameter"),
    ("viscosity = 1\n[fluid]\nviscosity = 2\n", "viscosity is given twice"),
    ("model = 3\n", "unknown model '3'"),
    ("set = ['viscosity=1']\n", "unknown key 'set'"),
    ("modes = \n", "not valid TOML"),
])
def test_a_bad_key_is_named_in_one_line(tmp_path, capsys, text, needle):
    code, out, err = solve_with(tmp_path, capsys, text)
    assert code == 2 and out == "" and err.count("\n") == 1 and needle in err, err


def test_an_unreadable_file(tmp_path, capsys):
    assert main(["solve", "--config", str(tmp_path / "missing.toml")]) == 2
    assert "cannot read" in capsys.readouterr().err


def test_the_docs_example_file_runs(tmp_path, capsys):
    """docs/cli.md's ```toml block is a config that solve takes as it stands."""
    page = (Path(__file__).resolve().parents[1] / "docs" / "cli.md").read_text(encoding="utf-8")
    (example,) = re.findall(r"^```toml\n(.*?)^```", page, re.S | re.M)
    code, out, _ = solve_with(tmp_path, capsys, example, "--json")
    document = json.loads(out)
    assert code == 0 and document["model"] == "strip" and len(document["modes"]) == 6
    assert document["parameters"]["hydro"] == "3d" and document["parameters"]["thickness"] == 2e-6
