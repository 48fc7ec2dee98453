"""The `beamgen` command line: the JSON contract and clear errors with exit status 2."""

from __future__ import annotations

import json
import math
import re

import numpy as np
import pytest

from beamgen.cli import main
from beamgen.paper.index_range import index_range_basis
from beamgen.parameters import TankParameters


def run(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


COARSE = ("--basis", "4", "--quadrature", "16", "--n-max", "10")  # the coupled model, cheaply


def test_coupled_json_contract(capsys):
    """The default model, the coupled tank model, speaks the contract: the same mode fields
    (with the Stokes layer's resolution added), and a certificate whose boxes tile the square
    that holds |omega| <= its side."""
    code, out, _ = run(capsys, "solve", "--modes", "3", *COARSE, "--json")
    data = json.loads(out)
    assert code == 0 and data["model"] == "tank" and len(data["modes"]) == 3
    assert {"basis": 4, "quadrature": 16, "n_max": 10}.items() <= data["parameters"].items()
    for mode in data["modes"]:
        assert set(mode) == {"omega_re", "omega_im", "frequency_hz", "quality_factor", "n", "kind", "residual",
                             "layer_resolution", "layer_resolved", "error_estimate", "verified_residual"}
        assert mode["n"] is None and mode["residual"] < 1e-9 and mode["verified_residual"] < 1e-9  # on by default
    # the estimates: the move at a finer resolution (beamgen.tank.accuracy)
    assert all(0 < m["error_estimate"] < 1e-2 for m in data["modes"])
    cert = data["certificate"]
    assert cert["complete"] and cert["counted"] == cert["found"] >= 3
    assert cert["counted"] == sum(box["counted"] for box in cert["boxes"])
    assert 0 < cert["passivity_margin"] < 1  # the steady tail positive definite (Operator.passivity_margin)
    contour = cert["contour"]
    assert contour["re_min"] == contour["im_min"] < 0 < contour["re_max"] == contour["im_max"]
    assert all(abs(complex(m["omega_re"], m["omega_im"])) <= contour["re_max"] for m in data["modes"])
    assert all(entry["tank_modes"] == 0 for box in cert["boxes"] for entry in box["beyond"])
    assert all(box["rest_modes"] == 0 for box in cert["boxes"])


def test_verification_is_on_by_default_off_on_request_and_says_which_modes_it_could_not_verify(capsys, monkeypatch):
    """--no-verify leaves the double-precision residual alone (verified_residual null); where
    T's balls stay too wide at every guard the mode is left unverified and the summary names it."""
    from beamgen.tank import precise

    code, out, _ = run(capsys, "solve", "--modes", "2", *COARSE, "--no-verify", "--json")
    assert code == 0 and [m["verified_residual"] for m in json.loads(out)["modes"]] == [None, None]
    calls, original = [], precise.residual

    def lose_the_second(operator, omega, digits=30):
        calls.append(omega)
        if len(calls) == 2:
            raise precise.PrecisionLost("too wide")
        return original(operator, omega, digits)

    monkeypatch.setattr(precise, "residual", lose_the_second)
    code, out, _ = run(capsys, "solve", "--modes", "2", *COARSE)
    assert code == 0 and "NOT VERIFIED at modes [2]" in out and "verified: sigma_min/sigma_max" in out


def test_tank_modes_the_beam_does_not_feel_are_accounted_for_not_missing(capsys, monkeypatch):
    """In a tank 500 times as deep as wide the index-1 tank modes crowd 1e-4 1/s apart, and the
    beam barely feels them: sigma_min/sigma_max of T at their zeros of F is 1e-12 to 5e-10.
    With the line between a mode and a regular T (tank.solver.SINGULAR) drawn at 1e-11, the
    zeros above it are tank modes the beam does not feel: counted and accounted for, the run
    complete (exit 0), counted = found + uncoupled."""
    from beamgen.tank import solver

    monkeypatch.setattr(solver, "SINGULAR", 1e-11)
    code, out, err = run(capsys, "solve", "--set", "tank_depth=10", "--contour=-0.002:0.002:2.4572:2.4580",
                         "--no-verify", "--json")
    cert = json.loads(out)["certificate"]
    assert code == 0 and "incomplete" not in err
    assert cert["uncoupled"] >= 1 and cert["counted"] == cert["found"] + cert["uncoupled"] and cert["complete"]


def test_paper_json_contract(capsys):
    code, out, _ = run(capsys, "solve", "--model", "paper", "--modes", "3", "--json")
    assert code == 0
    data = json.loads(out)
    assert data["model"] == "paper"
    assert set(data["parameters"]) >= {"E", "rho_beam", "width", "thickness", "length", "rho_fluid", "viscosity",
                                       "immersion", "tank_width", "tank_depth", "position"}
    assert len(data["modes"]) == 3
    for mode in data["modes"]:
        assert set(mode) == {"omega_re", "omega_im", "frequency_hz", "quality_factor", "n", "kind", "residual"}
    cert = data["certificate"]
    assert isinstance(cert["counted"], int) and cert["counted"] == cert["found"]
    assert "contour" in cert
    # the beam at the centre sits on the node lines of the odd indices
    assert cert["unloaded_indices"] == list(range(1, cert["contour"]["n_max"] + 1, 2))
    assert cert["tail"] == {"n_min": cert["contour"]["n_max"] + 1, "n_max": 400, "near_node": [], "searched": []}


@pytest.fixture
def solve_once(monkeypatch):
    """The CLI's solve, each case computed once: a test that prints one spectrum both as a table
    and as JSON reads the same roots twice without solving twice."""
    import beamgen.cli as cli

    done = {}

    def cached(parameters, **options):
        key = (parameters, repr(sorted(options.items())))
        if key not in done:
            done[key] = original(parameters, **options)
        return done[key]

    original = cli.solve
    monkeypatch.setattr(cli, "solve", cached)


def test_the_tail_is_counted_and_named(capsys, solve_once):
    """Every loaded index beyond the range up to 400 is counted, and named in the certificate
    and the footer. Centred, every index is unloaded or has cot(beta_n x0) infinite: no
    near-node index beyond 400. With the beam at 7.12345 mm (R = 50) the near-node indices
    beyond 400 are n = 431, 494 and 1356, counted too."""
    _, centred, _ = run(capsys, "solve", "--model", "paper", "--modes", "2")
    code, out, _ = run(capsys, "solve", "--model", "paper", "--modes", "2", "--set", "position=0.00712345", "--json")
    _, off_centre, _ = run(capsys, "solve", "--model", "paper", "--modes", "2", "--set", "position=0.00712345")
    cert = json.loads(out)["certificate"]
    tail = cert["tail"]
    assert tail["n_min"] == cert["contour"]["n_max"] + 1 and tail["n_max"] == 400 and tail["searched"] == []
    assert tail["near_node"] == [431, 494, 1356] and cert["counted"] == cert["found"]
    assert f"loaded n = {tail['n_min']}..400 counted and 3 near-node indices up to n = 1356" in off_centre
    assert "..400 counted" in centred and "near-node indices" not in centred
    # and each says what the indices beyond rest on
    assert cert["index_range"] == "counted+margin" and "not proven root-free" in off_centre
    assert "beyond n = 400, no root by derivation" in centred


def test_a_given_n_max_is_searched_as_given(capsys):
    """--n-max N searches n = 1..N and nothing beyond, no tail counted; the certificate says
    the range was given."""
    code, out, _ = run(capsys, "solve", "--model", "paper", "--modes", "1", "--n-max", "3", "--set", "position=0.0071",
                       "--json")
    cert = json.loads(out)["certificate"]
    assert code == 0 and cert["index_range"] == "given" and cert["contour"]["n_max"] == 3
    assert cert["tail"] is None


def test_index_range_basis_of_each_case():
    """counted+evidence only with the beam at the centre; a given n_max, or no fluid, says so."""
    assert index_range_basis(TankParameters(), given=False) == "counted+evidence"
    assert index_range_basis(TankParameters(position=0.0071), given=False) == "counted+margin"
    assert index_range_basis(TankParameters(position=0.0071), given=True) == "given"
    assert index_range_basis(TankParameters(immersion=0.0), given=False) == "none"


def test_user_contour_searches_like_solve(capsys):
    """--contour goes past the default range like solve: immersed 3 mm with the beam at
    7.1 mm, the rectangle 30 < Im omega < 35 holds 30.50j (n = 2) and 32.67j (n = 30, far
    beyond the range, test_index_range), which the tail's count finds. With a near-node
    search of factor 10 in place of the tail's count, the reach 35 rad/s left n = 30 out:
    found 1, and the certificate said complete."""
    code, out, _ = run(capsys, "solve", "--model", "paper", "--contour=-1:1:30:35", "--set", "immersion=0.003",
                       "--set", "position=0.0071", "--json")
    data = json.loads(out)
    cert = data["certificate"]
    assert code == 0 and cert["counted"] == cert["found"] == 2 and cert["index_range"] == "counted+margin"
    assert sorted(m["n"] for m in data["modes"]) == [2, 30]
    assert cert["tail"]["searched"] == [30] and cert["contour"]["n_max"] < 30


def test_fem_json_contract(capsys):
    """--model fem speaks the same contract; its disc is counted by the argument principle."""
    code, out, _ = run(capsys, "solve", "--model", "fem", "--resolution", "8", "--modes", "3", "--json")
    assert code == 0
    data = json.loads(out)
    assert data["model"] == "fem" and data["parameters"]["resolution"] == 8
    assert data["parameters"]["beam_shape"] == "cut"
    assert len(data["modes"]) == 3 and all(m["n"] is None and m["kind"] == "fluid" for m in data["modes"])
    assert [m["omega_re"] for m in data["modes"]] == [0.0, 0.0, 0.0]
    cert = data["certificate"]
    assert isinstance(cert["counted"], int) and cert["counted"] == cert["found"] >= 3 and cert["complete"]
    assert cert["count_resolved"] and cert["listed"] == 3


def test_fem_without_the_count(capsys):
    """--no-count: the same modes, counted null, and the text says so."""
    code, out, _ = run(capsys, "solve", "--model", "fem", "--resolution", "8", "--modes", "2", "--no-count")
    assert code == 0 and "not counted (--no-count)" in out


def test_fem_incomplete_count_exits_1(capsys, monkeypatch):
    """When the count and ARPACK disagree (here an ARPACK that always misses the lowest
    eigenvalue), the modes are still printed, and the exit status is 1 with one line why."""
    from beamgen.fem import eigen

    real = eigen.nearest
    monkeypatch.setattr(eigen, "nearest", lambda p, s, k: sorted(real(p, s, k), key=lambda m: abs(m.omega))[1:])
    code, out, err = run(capsys, "solve", "--model", "fem", "--resolution", "8", "--modes", "2", "--json")
    cert = json.loads(out)["certificate"]
    assert code == 1 and cert["complete"] is False and cert["counted"] != cert["found"]
    assert err.strip().startswith("beamgen: incomplete: counted")


def test_paper_count_that_the_roots_do_not_match_exits_1(capsys, monkeypatch):
    """A paper-model search whose root finder loses a root (here a find_roots that drops the
    last one) prints what it found, and exits 1 with one line: counted is not found."""
    from dataclasses import replace

    from beamgen.paper import box_search

    real = box_search.find_roots
    monkeypatch.setattr(box_search, "find_roots", lambda f, box: replace(r := real(f, box), roots=r.roots[:-1]))
    code, out, err = run(capsys, "solve", "--model", "paper", "--contour=-0.1:60:2:60", "--n-max", "1", "--json")
    cert = json.loads(out)["certificate"]
    assert code == 1 and cert["counted"] == cert["found"] + 1 >= 2
    assert err.strip().startswith("beamgen: incomplete: counted")


def test_fem_target_finds_the_beam_mode(capsys):
    """--target near the in-vacuo 633 rad/s: the first beam-dominated mode, strongly lowered
    by the fluid's added mass."""
    code, out, _ = run(capsys, "solve", "--model", "fem", "--resolution", "8", "--modes", "1", "--target", "400",
                       "--json")
    mode = json.loads(out)["modes"][0]
    assert code == 0 and mode["kind"] == "beam" and 100 < mode["omega_re"] < 633 and mode["omega_im"] > 0


def test_strip_json_contract(capsys):
    """--model strip: the same contract; both orders proven (counted = found = 2)."""
    code, out, _ = run(capsys, "solve", "--model", "strip", "--modes", "2", "--json")
    data = json.loads(out)
    assert code == 0 and data["model"] == "strip" and "tank_width" not in data["parameters"]
    assert [m["kind"] for m in data["modes"]] == ["beam", "beam"]
    assert all(m["omega_im"] > 0 and m["residual"] < 1e-12 for m in data["modes"])
    assert data["certificate"]["counted"] == data["certificate"]["found"] == 2


def test_strip_default_gives_the_modes_where_its_gamma_holds(capsys):
    """`beamgen solve --model strip` with no --modes: modes 1..12, each within Sader's fit
    (Re <= 1e4), and one line on mode 13, the first beyond it; with --shapes (the documented
    example) too. Asked for 24 by name, it still refuses them without --extrapolate (exit 2)."""
    code, out, _ = run(capsys, "solve", "--model", "strip")
    assert code == 0 and "stopped at mode 12 of 24: mode 13 (Re = 1.09e+04) outside" in out
    code, out, _ = run(capsys, "solve", "--model", "strip", "--shapes", "101", "--json")
    data = json.loads(out)
    assert code == 0 and [m["order"] for m in data["modes"]] == list(range(1, 13))
    assert all(m["reynolds_in_fit_range"] for m in data["modes"]) and len(data["modes"][0]["shape"]["s"]) == 101
    code, _, err = run(capsys, "solve", "--model", "strip", "--modes", "24")
    assert code == 2 and "--extrapolate" in err


@pytest.mark.parametrize("setting", ["immersion=0", "rho_fluid=0"])
def test_strip_without_fluid_is_undamped_exactly(capsys, setting):
    """No fluid on the beam: Im omega exactly 0 and Q infinite (null in JSON), as in the paper's
    model, not 4e15 or a negative 1e32 (a growing mode) from a root finder's last digit."""
    code, out, _ = run(capsys, "solve", "--model", "strip", "--set", setting, "--modes", "3", "--json")
    modes = json.loads(out)["modes"]
    assert code == 0 and all(m["omega_im"] == 0.0 and m["quality_factor"] is None for m in modes)


def test_a_strip_sweep_from_no_fluid_has_infinite_q():
    import beamgen

    rows = beamgen.sweep(model="strip", vary={"immersion": [0.0, 0.005]}, modes=2)
    assert [r["status"] for r in rows] == ["ok"] * 4
    assert [r["quality_factor"] for r in rows[:2]] == [math.inf, math.inf] and rows[0]["omega_im"] == 0.0
    assert all(0 < r["quality_factor"] < math.inf for r in rows[2:])


def test_user_contour(capsys):
    """--contour: every root in the rectangle, certified (counted = found), here the purely
    damped roots of n = 1..3 with 5 < Im omega < 30 near the imaginary axis."""
    code, out, _ = run(capsys, "solve", "--model", "paper", "--contour=-1:3:5:30", "--n-max", "3", "--json")
    data = json.loads(out)
    assert code == 0 and data["certificate"]["counted"] == data["certificate"]["found"] == len(data["modes"]) > 0
    assert all(5 < m["omega_im"] < 30 and m["n"] in (1, 2, 3) for m in data["modes"])


def test_user_contour_of_the_coupled_model(capsys):
    """--contour for the coupled model: here the rectangle around the first beam mode, off the
    imaginary axis; one mode, certified, and the beam moves in it."""
    code, out, _ = run(capsys, "solve", "--contour=150:400:5:60", *COARSE, "--shapes", "11", "--json")
    data = json.loads(out)
    cert = data["certificate"]
    assert code == 0 and cert["complete"] and cert["counted"] == cert["found"] == len(data["modes"]) == 1
    mode = data["modes"][0]
    assert mode["kind"] == "beam" and 150 < mode["omega_re"] < 400 and not mode["shape"]["beam_at_rest"]
    assert cert["contour"] == {"shape": "rectangle", "re_min": 150.0, "re_max": 400.0, "im_min": 5.0, "im_max": 60.0}


def test_the_coupled_shapes_come_from_the_operator_searched(capsys):
    """--shapes builds T again from the JSON's parameters, the rest's cut and grid among them:
    the mode is a zero of that T (sigma_min/sigma_max far below SINGULAR). In water the T
    without its cut (the rest's expansion at every node) leaves 1e-6 there."""
    from beamgen.linalg import singular_ratios
    from beamgen.parameters import TankParameters
    from beamgen.tank.operator import Operator, Resolution
    from beamgen.tank.solver import SINGULAR

    water = ("--set", "viscosity=1e-3", "--set", "rho_fluid=1000")
    code, out, _ = run(capsys, "solve", "--contour=150:400:1:60", *water, "--basis", "6", "--quadrature", "32",
                       "--no-verify", "--shapes", "11", "--json")
    data = json.loads(out)
    used = data["parameters"]
    parameters = TankParameters(**{name: used[name] for name in TankParameters().to_dict()})
    omega = complex(data["modes"][0]["omega_re"], data["modes"][0]["omega_im"])
    resolution = Resolution(used["basis"], used["quadrature"], used["n_max"])
    searched = Resolution(used["basis"], used["quadrature"], used["n_max"], cut=used["rest_cut"],
                          per_decade=used["rest_per_decade"])
    ratio = {r: singular_ratios(Operator(parameters, r).matrices([omega])[0])[0] for r in (resolution, searched)}
    assert code == 0 and ratio[searched] < 1e-3 * SINGULAR < SINGULAR < ratio[resolution]


@pytest.mark.parametrize("model, options", [("paper", ("--set", "immersion=0")), ("tank", COARSE),
                                            ("strip", ("--set", "immersion=0.0102"))])
def test_shapes_in_json(capsys, model, options):
    """--shapes: each mode carries u(s) from the tip (s = 0) to the clamp (s = length), zero
    there (the paper's case in vacuo: its lowest wet modes leave the beam at rest; the coupled
    model's lowest mode moves the beam)."""
    code, out, _ = run(capsys, "solve", "--model", model, *options, "--modes", "1", "--shapes", "51", "--json")
    data = json.loads(out)
    shape = data["modes"][0]["shape"]
    assert code == 0 and len(shape["s"]) == len(shape["u_re"]) == 51
    assert shape["s"][0] == pytest.approx(0.0, abs=1e-12) and shape["s"][-1] == pytest.approx(0.0306)
    u = np.array(shape["u_re"]) + 1j * np.array(shape["u_im"])
    assert abs(u[-1]) < 1e-6 * np.max(np.abs(u))


@pytest.mark.parametrize("options", [COARSE, ("--model", "paper")])
def test_solve_table(capsys, options):
    code, out, _ = run(capsys, "solve", "--modes", "2", *options, "--paper-table")
    assert code == 0 and "certificate" in out and "Table 1" in out


AFM = ["--set=E=169e9", "--set=rho_beam=2330", "--set=width=29e-6", "--set=thickness=2e-6", "--set=length=397e-6",
       "--set=immersion=397e-6", "--set=rho_fluid=997", "--set=viscosity=8.9e-4"]


def test_table_columns_fit_their_values(capsys):
    """An AFM beam's modes reach |omega| = 1e6 rad/s: every row still splits into its nine
    columns, and each column's values end where its header does (they ran together)."""
    code, out, _ = run(capsys, "solve", "--model", "strip", *AFM, "--modes", "5")
    lines = out.splitlines()[:6]
    assert code == 0 and max(abs(float(line.split()[4])) for line in lines[1:]) > 1e6
    ends = [[m.end() for m in re.finditer(r"\S+", line)] for line in lines]
    assert all(len(e) == 9 for e in ends[1:]) and all(e == ends[1] for e in ends[1:])
    header = lines[0].replace("f (Hz)", "f_(Hz)").replace("Re omega", "Re_omega").replace("Im omega", "Im_omega")
    header_ends = [m.end() for m in re.finditer(r"\S+", header)]
    assert header_ends == ends[1]


def test_config_file(tmp_path, capsys):
    """--config reads the parameters from TOML (n <= 3 only: the tail beyond is tested above)."""
    config = tmp_path / "case.toml"
    config.write_text("viscosity = 0.5\nposition = 0.008\n")
    code, out, _ = run(capsys, "solve", "--model", "paper", "--config", str(config), "--modes", "1", "--n-max", "3",
                       "--json")
    parameters = json.loads(out)["parameters"]
    assert code == 0 and parameters["viscosity"] == 0.5 and parameters["position"] == 0.008


@pytest.mark.parametrize("argv,needle", [
    (["solve", "--set", "length=-1"], "length"),
    (["solve", "--set", "thickness=0"], "thickness"),
    (["solve", "--set", "immersion=0.5"], "immersion"),
    (["solve", "--set", "position=0.03"], "position"),
    (["solve", "--set", "viscosity=nan"], "viscosity"),
    (["solve", "--set", "viscosity=-0.1"], "viscosity"),
    (["solve", "--set", "rho_fluid=-1"], "rho_fluid"),
    (["solve", "--set", "tank_depth=0.005"], "immersion"),
    (["solve", "--set", "rho_fluid=inf"], "rho_fluid"),
    (["solve", "--set", "E=abc"], "E"),
    (["solve", "--set", "colour=1"], "colour"),
    (["solve", "--set", "novalue"], "NAME=VALUE"),
    (["solve", "--model", "nope"], "nope"),
    (["solve", "--model", "strip", "--set", "position=0.01"], "position"),
    (["solve", "--model", "strip", "--set", "immersion=0.04"], "immersion"),
    (["solve", "--model", "strip", "--set", "rho_fluid=-1"], "rho_fluid"),
    (["solve", "--model", "strip", "--paper-table"], "paper-table"),
    (["solve", "--paper-table", "--set", "immersion=0"], "these differ: immersion=0"),
    (["identify"], "resonance"),
    (["solve", "--shapes", "20"], "shapes"),
    (["solve", "--model", "fem", "--shapes", "20", "--json"], "shapes"),
    (["solve", "--contour", "1:2:x:4"], "contour"),
    (["solve", "--contour", "5:1:0:4"], "contour"),
    (["solve", "--model", "paper", "--contour", "200:300:0.5:3", "--n-max", "2"], "no roots"),
    (["solve", "--model", "paper", "--contour=-1:3:-1:30"], "excluded corner"),
    (["solve", "--contour", "1000:1100:0.5:3", *COARSE], "no modes"),
    (["solve", "--contour", "0:100:1:30"], "imaginary axis"),
    (["solve", "--contour=-5:5:0:30"], "passes through 0"),
    (["solve", "--model", "paper", "--basis", "4"], "basis"),
    (["solve", "--basis", "1"], "basis"),
    (["solve", "--quadrature", "4"], "quadrature"),
    (["solve", "--set", "immersion=0", "--basis", "4"], "immersion 0"),
    (["solve", "--set", "immersion=1e-12"], "at least 2e-05 of the tank depth"),
    (["sweep", "--vary", "immersion=0:0.01:3"], "immersion 0"),
    (["sweep", "--vary", "immersion=1e-7:0.01:3"], "at least 2e-05 of the tank depth"),
    (["sweep", "--model", "paper", "--set", "immersion=0", "--vary", "viscosity=0.1:0.2:2"], "immersion 0"),
    (["solve", "--model", "fem", "--n-max", "4"], "n-max"),
    (["solve", "--model", "paper", "--verify"], "verify"),
    (["solve", "--model", "strip", "--no-verify"], "verify"),
    (["solve", "--model", "strip", "--contour", "1:2:3:4"], "contour"),
    (["solve", "--model", "fem", "--resolution", "3"], "resolution"),
    (["solve", "--model", "fem", "--target", "abc"], "target"),
    (["reproduce", "--points", "1"], "points"),
    (["reproduce", "--model", "strip"], "model"),
    (["solve", "--resolution", "16"], "fem"),
    (["solve", "--no-count"], "fem"),
    (["solve", "--model", "fem", "--beam-shape", "round"], "beam-shape"),
    (["solve", "--walls", "no-slip"], "the tank and paper models' series need slip side walls"),
    (["solve", "--tolerance", "1e-4", "--basis", "8"], "tolerance chooses basis and quadrature"),
    (["solve", "--model", "paper", "--tolerance", "1e-4"], "--tolerance"),
    (["solve", "--tolerance", "0"], "tolerance (--tolerance) must be a number in [1e-12, 1)"),
    (["solve", "--model", "fem", "--walls", "rough"], "walls"),
    (["solve", "--set", "tank_length=0.0204"], "model tank is 2-D"),
    (["solve", "--model", "fem", "--set", "tank_length=0.0204"], "model fem is 2-D"),
    (["solve", "--model", "paper", "--set", "tank_length=0.0204"], "model paper is 2-D"),
    (["solve", "--set", "tank_length=0.001"], "tank_length must be >= width"),
    (["solve", "--set", "z_position=0.001"], "z_position must be in"),
    (["sweep", "--vary", "tank_length=0.0046:0.0204:3"], "model tank is 2-D"),
    (["solve", "--model", "fem", "--set", "immersion=0.0204"], "immersion"),
    (["solve", "--model", "fem", "--set", "load_width=1"], "load_width"),
    (["solve", "--modes", "0"], "modes"),
    (["solve", "--config", "/nonexistent/x.toml"], "config"),
    (["solve", "--bogus"], "bogus"),
    (["frobnicate"], "frobnicate"),
])
def test_bad_input_exits_2_with_one_line(capsys, argv, needle):
    code, _, err = run(capsys, *argv)
    assert code == 2
    assert err.count("\n") == 1 and needle in err


def test_malformed_toml(tmp_path, capsys):
    config = tmp_path / "bad.toml"
    config.write_text("viscosity = = 1\n")
    code, _, err = run(capsys, "solve", "--config", str(config))
    assert code == 2 and "TOML" in err


def test_a_solver_failure_is_one_line_and_exit_1(monkeypatch, capsys):
    """Valid input the solver cannot answer (here a stalled continuation, injected): one line
    on stderr naming the failure, exit status 1, no traceback."""
    import beamgen.strip.model as strip

    def stalled(*args, **kwargs):
        raise ArithmeticError("continuation of mode 1 from vacuum stalled at load scale 0.5")

    monkeypatch.setattr(strip, "solve_strip", stalled)
    assert main(["solve", "--model", "strip", "--modes", "1"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["beamgen: solver failed: continuation of mode 1 from vacuum stalled at load scale 0.5"]


def test_an_unresolved_contour_is_a_solver_failure_too(monkeypatch, capsys):
    """A contour the argument principle cannot resolve (a zero on it; seen in a tank 100 m
    deep) is one line and exit status 1, not a traceback."""
    import beamgen.tank.solver as solver
    from beamgen.roots import ContourError

    def unresolved(*args, **kwargs):
        raise ContourError("contour not resolved: a zero may lie on it")

    monkeypatch.setattr(solver, "lowest", unresolved)
    assert main(["solve", "--modes", "1", *COARSE]) == 1
    assert capsys.readouterr().err.strip().splitlines() == ["beamgen: solver failed: contour not resolved: a zero "
                                                            "may lie on it"]


def test_a_sweep_plot_alone_is_named_as_written(tmp_path, capsys):
    """`sweep --plot x.png` without --out printed 'none failed, x.png'."""
    plot = tmp_path / "x.png"
    code, out, _ = run(capsys, "sweep", "--model", "strip", "--vary", "viscosity=0.5:1:2", "--modes", "1", "--quiet",
                       "--plot", str(plot))
    assert code == 0 and out.strip().endswith(f"none failed; wrote {plot}") and plot.stat().st_size > 0


def test_the_third_dimension_defaults_to_the_2d_problem(capsys):
    """tank_length defaults to width (the beam spans the tank) and z_position to its centre;
    given so, they change nothing, and the JSON names them."""
    code, out, _ = run(capsys, "solve", "--model", "paper", "--modes", "1", "--json")
    plain = json.loads(out)
    code2, out2, _ = run(capsys, "solve", "--model", "paper", "--modes", "1", "--json", "--set", "tank_length=4.6e-3",
                         "--set", "z_position=2.3e-3")
    given = json.loads(out2)
    assert code == code2 == 0 and plain["parameters"]["tank_length"] == 4.6e-3
    assert plain["parameters"]["z_position"] == 2.3e-3 and given["modes"] == plain["modes"]


def test_fem_no_slip_walls(capsys):
    code, out, _ = run(capsys, "solve", "--model", "fem", "--resolution", "8", "--modes", "2", "--walls", "no-slip",
                       "--json")
    document = json.loads(out)
    assert code == 0 and document["parameters"]["walls"] == "no-slip" and len(document["modes"]) == 2
