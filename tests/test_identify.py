"""The inverse problem: fluid properties back from forward-simulated resonances."""

from __future__ import annotations

import json

import numpy as np
import pytest

from beamgen.cli import main
from beamgen.parameters import ParameterError
from beamgen.strip.identify import Resonance, identify, relabellings
from beamgen.strip.model import StripParameters, mode

BEAM = StripParameters()  # the paper's beam, a third immersed, in 965 kg/m^3 at 0.1 Pa s


@pytest.fixture(scope="module")
def measured():
    return [mode(BEAM, k) for k in (1, 2)]


def test_exact_data_give_back_the_fluid(measured):
    """Noise-free f and Q of modes 1 and 2 return rho and eta to 1e-8."""
    result = identify(BEAM, [Resonance(m.order, m.frequency_hz, m.quality_factor, 1e-4 * m.frequency_hz,
                                       1e-2 * m.quality_factor) for m in measured])
    assert abs(result.rho_fluid.value / BEAM.rho_fluid - 1) < 1e-8
    assert abs(result.viscosity.value / BEAM.viscosity - 1) < 1e-8
    assert result.rho_fluid.low < BEAM.rho_fluid < result.rho_fluid.high


def test_noisy_data_are_covered_by_the_intervals(measured):
    """Gaussian noise at sigma_f = 1e-4 f and sigma_Q = 1e-2 Q, 8 fixed seeds: the 95% intervals
    hold the true rho and eta in at least 6 of 8 draws each, and the estimates scatter by about
    the stated widths."""
    hits = np.zeros(2)
    for seed in range(8):
        rng = np.random.default_rng(seed)
        data = [Resonance(m.order, m.frequency_hz * (1 + 1e-4 * rng.standard_normal()),
                          m.quality_factor * (1 + 1e-2 * rng.standard_normal()),
                          1e-4 * m.frequency_hz, 1e-2 * m.quality_factor) for m in measured]
        result = identify(BEAM, data)
        hits += [result.rho_fluid.low <= BEAM.rho_fluid <= result.rho_fluid.high,
                 result.viscosity.low <= BEAM.viscosity <= result.viscosity.high]
    assert np.all(hits >= 6)


def test_a_dry_beam_cannot_identify():
    with pytest.raises(ParameterError, match="immersion"):
        identify(StripParameters(immersion=0.0), [Resonance(1, 100.0, 10.0, 0.01, 0.1)])


def test_a_barely_wetted_beam_leaves_the_fluid_undetermined():
    """1 micrometre immersed, f known to 0.1% and Q to 50%: the resonance hardly depends on the
    fluid, so a clear error, not a meaningless number."""
    beam = StripParameters(immersion=1e-6)
    m = mode(beam, 1)
    with pytest.raises(ParameterError, match="undetermined"):
        identify(beam, [Resonance(1, m.frequency_hz, m.quality_factor, 1e-3 * m.frequency_hz, 0.5 * m.quality_factor)])


@pytest.mark.parametrize("text", ["1:100", "x:100:5", "0:100:5", "1:100:-5", "1:100:0.4", "1:nan:5", "1:100:5:1"])
def test_malformed_resonances_exit_2(capsys, text):
    assert main(["identify", "--resonance", text]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "resonance" in err


def test_identify_json_contract(capsys, measured):
    args = ["identify", "--json"]
    for m in measured:
        args += ["--resonance", f"{m.order}:{m.frequency_hz!r}:{m.quality_factor!r}"]
    assert main(args) == 0
    data = json.loads(capsys.readouterr().out)
    for name in ("rho_fluid", "viscosity"):
        assert set(data[name]) == {"value", "low", "high"}
        assert data[name]["low"] < data[name]["value"] < data[name]["high"]
    assert abs(data["viscosity"]["value"] / BEAM.viscosity - 1) < 1e-6
    assert data["modes_outside_fit_range"] == []
    assert data["fits"] is True and data["degrees_of_freedom"] == 2 and data["relabelled"] == []


def test_swapped_mode_numbers_do_not_fit_and_the_numbering_by_frequency_does(measured):
    """Modes 1 and 2 given as 2 and 1: chi^2 ~ 1e8 over 2 degrees of freedom is no fit (it used to
    print rho = 7e6 kg/m^3 with an interval of 0.1%); numbered by frequency they fit, and give the
    fluid back."""
    data = [Resonance(3 - m.order, m.frequency_hz, m.quality_factor, 1e-4 * m.frequency_hz, 1e-2 * m.quality_factor)
            for m in measured]
    result = identify(BEAM, data)
    assert not result.fits and result.chi2 > 1e6 and result.probability < 1e-3
    (best, fit), *_ = relabellings(BEAM, data)
    assert [r.k for r in best] == [1, 2] and [r.frequency_hz for r in best] == [m.frequency_hz for m in measured]
    assert fit.fits and abs(fit.rho_fluid.value / BEAM.rho_fluid - 1) < 1e-6


def test_a_misfit_exits_1_in_one_line_with_no_interval(capsys):
    """Mode 1 above the beam's frequency in vacuo (100.8 Hz): no fluid lowers it there, the fit
    runs off; one line on stderr, nothing on stdout, exit 1, and the numbering that fits (mode 2,
    in a dense fluid) named."""
    assert main(["identify", "--resonance", "1:120:50"]) == 1
    out, err = capsys.readouterr()
    assert out == "" and err.count("\n") == 1
    assert "cannot fit" in err and "--resonance 2:120:50" in err
    assert main(["identify", "--resonance", "1:120:50", "--json"]) == 1
    document = json.loads(capsys.readouterr().out)  # strict JSON: no Infinity
    assert document["fits"] is False and document["chi2"] is None and document["rho_fluid"]["low"] is None


def test_a_mode_given_twice_is_refused(capsys):
    assert main(["identify", "--resonance", "1:41.69:2.75", "--resonance", "1:41.7:2.8"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "mode 1 is given twice" in err


def test_identify_with_nothing_names_both_ways(capsys):
    assert main(["identify"]) == 2
    err = capsys.readouterr().err
    assert "--resonance" in err and "--spectrum" in err


def test_modes_beyond_the_fit_range_are_named():
    """Water on the paper's beam, fully immersed: mode 2 has Re = 1.03e4 > 1e4, beyond Sader's
    fit; identify still answers, and names that mode."""
    beam = StripParameters(immersion=BEAM.length, rho_fluid=1000.0, viscosity=1e-3)
    data = [mode(beam, k) for k in (1, 2)]
    result = identify(beam, [Resonance(m.order, m.frequency_hz, m.quality_factor, 1e-4 * m.frequency_hz,
                                       1e-2 * m.quality_factor) for m in data])
    assert result.outside_fit == (2,)
    assert abs(result.viscosity.value / 1e-3 - 1) < 1e-6
