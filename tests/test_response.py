"""`beamgen response` (beamgen.strip.response): the thermal spectrum obeys the
fluctuation-dissipation sum rule, the driven response its static limits, and the definitions
of f and Q agree where Q is large and part where it is small."""

from __future__ import annotations

import json

import numpy as np
import pytest
from scipy.integrate import simpson

from beamgen import StripParameters
from beamgen.cli import main
from beamgen.strip.model import frequency_response, mode
from beamgen.strip.response import BOLTZMANN, resonances, thermal_psd

AFM = {"E": 169e9, "rho_beam": 2330.0, "width": 29e-6, "thickness": 2e-6, "length": 397e-6, "immersion": 397e-6}


def compliance(p: StripParameters) -> float:
    return p.length**3 / (3 * p.E * p.width * p.thickness**3 / 12)


@pytest.mark.parametrize("immersion", [1.02e-2, 3.06e-2])
def test_thermal_spectrum_integrates_to_kt_times_the_static_compliance(immersion):
    """int S df = k_B T H(0) = k_B T L^3/(3 EI) (Kramers-Kronig on a passive H): up to 300 f_1
    the paper's beam in oil gives it to 5e-5 (the rest lies beyond), partly and fully immersed;
    and S > 0 everywhere (passive)."""
    p = StripParameters(immersion=immersion)
    f1 = mode(p, 1).frequency_hz
    f = np.geomspace(f1 / 1e4, 300 * f1, 40001)
    psd = thermal_psd(p, f, 300.0)
    assert np.all(psd > 0)
    total = simpson(psd * f, x=np.log(f))
    assert total / (BOLTZMANN * 300.0 * compliance(p)) == pytest.approx(1.0, abs=1.5e-4)


def test_driven_response_has_the_cantilevers_static_deflections():
    """At omega -> 0 a tip force F bends the tip by F L^3/(3 EI) and the point a from the
    clamp by F a^2 (3 L - a)/(6 EI); here a = L/2, read at L/2 from the tip. (At 1e-4 rad/s
    the oil's viscous load, which vanishes like omega, still moves them by 8e-8.)"""
    p = StripParameters()
    tip, middle = frequency_response(p, [1e-4]), frequency_response(p, [1e-4], point=p.length / 2)
    assert tip[0].real == pytest.approx(compliance(p), rel=1e-6)
    assert middle[0].real == pytest.approx(compliance(p) * 5 / 16, rel=1e-6)


def test_definitions_agree_at_high_q_and_part_at_low_q():
    """In air (Q about 50) the root, both peaks, the SHO fit and Sader's closed form give f
    within 1e-3 of each other and Q within 5%; in water (Q about 2) they spread over 12% in f,
    the driven peak below the root and the thermal peak above it, as for an oscillator."""
    air = resonances(StripParameters(**AFM, rho_fluid=1.2, viscosity=1.8e-5), 1)[0]
    names = ("root", "thermal_peak", "driven_peak", "sho_fit", "closed_form")
    f = [getattr(air, name).frequency_hz for name in names]
    q = [getattr(air, name).quality_factor for name in names]
    assert air.root.quality_factor > 30
    assert max(f) / min(f) - 1 < 1e-3 and max(q) / min(q) - 1 < 0.05
    water = resonances(StripParameters(**AFM, rho_fluid=997.0, viscosity=8.9e-4), 1)[0]
    f = [getattr(water, name).frequency_hz for name in names]
    assert 0.08 < max(f) / min(f) - 1 < 0.15
    assert water.driven_peak.frequency_hz < water.root.frequency_hz < water.thermal_peak.frequency_hz


def test_cli_response_writes_the_rows_and_names_the_definitions(tmp_path, capsys):
    out = tmp_path / "spectrum.csv"
    argv = ["response", "--modes", "1", "--points", "50", "--out", str(out), "--json"]
    assert main(argv) == 0
    document = json.loads(capsys.readouterr().out)
    assert set(document["definitions"]) == {"root", "thermal_peak", "driven_peak", "sho_fit", "closed_form"}
    first = document["resonances"][0]
    assert first["root"]["frequency_hz"] == pytest.approx(mode(StripParameters(), 1).frequency_hz)
    lines = out.read_text().splitlines()
    assert lines[0].startswith("frequency_hz,thermal_psd_m2_per_hz,driven_re_m_per_n") and len(lines) == 51


@pytest.mark.parametrize("argv", [["response", "--from", "100", "--to", "10"],
                                  ["response", "--point", "1"],
                                  ["response", "--set", "immersion=0"],
                                  ["response", "--temperature", "-1"],
                                  ["response", "--hydro", "5d"]])
def test_cli_response_refuses_bad_input_in_one_line(argv, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.startswith("beamgen: error:")
