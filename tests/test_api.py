"""The public API: one solve for every model returning one Spectrum type, whose to_dict() is
exactly what `beamgen solve --json` prints; sweep; clear errors."""

from __future__ import annotations

import json
import re

import pytest

import beamgen
from beamgen import ParameterError, Spectrum, StripParameters, TankParameters, solve
from beamgen.cli import main


def test_every_public_name_is_documented():
    for name in beamgen.__all__:
        assert getattr(beamgen, name).__doc__, name


@pytest.mark.parametrize("model, options, argv", [
    ("strip", {}, ["--model", "strip", "--modes", "2"]),
    ("fem", {"resolution": 8}, ["--model", "fem", "--resolution", "8", "--modes", "2"]),
    ("paper", {"n_max": 2}, ["--model", "paper", "--n-max", "2", "--modes", "2"]),
    ("tank", {"basis": 4, "quadrature": 16, "n_max": 10}, ["--basis", "4", "--quadrature", "16", "--n-max", "10",
                                                           "--modes", "2"]),
])
def test_solve_is_what_the_cli_prints(capsys, model, options, argv):
    spectrum = solve(model=model, modes=2, **options)
    assert isinstance(spectrum, Spectrum) and spectrum.model == model and spectrum.complete
    assert len(spectrum.modes) == 2 and spectrum.counted == spectrum.found
    assert main(["solve", *argv, "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == json.loads(json.dumps(spectrum.to_dict()))


@pytest.mark.parametrize("kwargs, words", [
    ({"model": "nope"}, "unknown model"),
    ({"model": "strip", "n_max": 3}, "n_max applies to model tank or paper or plate only"),
    ({"model": "paper", "basis": 3}, "basis applies to model tank or plate only"),
    ({"basis": 1}, "basis (--basis) must be an integer in [2, 32]"),
    ({"basis": 8, "quadrature": 10}, "quadrature (--quadrature) must be an integer in [16, 1024]"),
    ({"parameters": TankParameters(immersion=0.0), "n_max": 10}, "at immersion 0 there is none"),
    ({"model": "fem", "colour": 3}, "unknown option 'colour'"),
    ({"parameters": StripParameters(), "model": "tank"}, "takes TankParameters"),
    ({"model": "fem", "resolution": 2}, "resolution (--resolution) must be in [4, 512]"),
    ({"modes": 0}, "modes must be an integer >= 1"),
])
def test_bad_calls_are_parameter_errors(kwargs, words):
    with pytest.raises(ParameterError, match=re.escape(words)):
        solve(**kwargs)


def test_sweep_rows():
    rows = beamgen.sweep(StripParameters(), model="strip", vary={"viscosity": [0.05, 0.1]}, modes=1)
    assert [r["viscosity"] for r in rows] == [0.05, 0.1] and {r["status"] for r in rows} == {"ok"}
    with pytest.raises(ParameterError, match="unknown parameter"):
        beamgen.sweep(TankParameters(), vary={"colour": [1.0]})
    with pytest.raises(ParameterError, match="reaches immersion=0: model tank tracks no mode"):
        beamgen.sweep(TankParameters(), vary={"immersion": [0.0, 0.01]})


def test_the_coupled_operator_refuses_a_dry_or_nearly_dry_beam(monkeypatch):
    """At immersion 0 there is no wetted segment (beamgen.tank.dry solves that case without
    T), and below MIN_IMMERSION of the depth the
    steady tail loses its positive definiteness: with the floor lifted, 1e-7 m (4.9e-6 of the
    depth) gives a negative margin where 1e-6 m does not. A clear error, not NaNs from the
    kernel or a non-passive operator."""
    from beamgen.tank import operator

    with pytest.raises(ParameterError, match="immersion > 0"):
        operator.Operator(TankParameters(immersion=0.0))
    floor = operator.MIN_IMMERSION * TankParameters().tank_depth
    with pytest.raises(ParameterError, match="of the tank depth"):
        operator.Operator(TankParameters(immersion=0.99 * floor))
    monkeypatch.setattr(operator, "MIN_IMMERSION", 0.0)
    assert operator.Operator(TankParameters(immersion=1e-6)).passivity_margin() > 0
    assert operator.Operator(TankParameters(immersion=1e-7)).passivity_margin() < 0
    assert 1e-7 < floor < 1e-6


def test_the_2d_models_refuse_a_third_dimension_in_the_api_too():
    """Built directly, as a user of the API may: the paper's model, the coupled tank's operator
    and the FEM's pencil refuse tank_length != width (they would compute the 2-D problem)."""
    import pytest

    from beamgen import TankModel, TankParameters
    from beamgen.fem.model import assemble
    from beamgen.parameters import ParameterError
    from beamgen.tank.operator import Operator

    wide = TankParameters(tank_length=2.04e-2)
    for build in (lambda: TankModel(wide), lambda: Operator(wide), lambda: assemble(wide, 4)):
        with pytest.raises(ParameterError, match="is 2-D"):
            build()
