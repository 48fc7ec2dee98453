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


@pytest.mark.parametrize("immersion, point, top", [(1.02e-2, 0.0, 300), (3.06e-2, 0.0, 300), (1.02e-2, 0.02, 1000)])
def test_thermal_spectrum_integrates_to_kt_times_the_static_compliance(immersion, point, top):
    """int S df = k_B T H(0) = k_B T a^3/(3 EI), a the point's distance from the clamp
    (Kramers-Kronig on a passive H): the paper's beam in oil gives it to 1.5e-4 at the tip up to
    300 f_1, partly and fully immersed, and at a point of the dry segment up to 1000 f_1 (the
    higher modes weigh more there: 8e-4 short at 300 f_1); S > 0 everywhere."""
    p = StripParameters(immersion=immersion)
    f1 = mode(p, 1).frequency_hz
    f = np.geomspace(f1 / 1e4, top * f1, 40001)
    psd = thermal_psd(p, f, 300.0, point=point)
    assert np.all(psd > 0)
    total = simpson(psd * f, x=np.log(f))
    static = (p.length - point) ** 3 / (3 * p.E * p.width * p.thickness**3 / 12)
    assert total / (BOLTZMANN * 300.0 * static) == pytest.approx(1.0, abs=1.5e-4)


def test_driven_response_has_the_cantilevers_static_deflections():
    """As omega -> 0 a unit force at b from the clamp bends the point a from it by
    min(a, b)^2 (3 max(a, b) - min(a, b))/(6 EI), for points and forces on either segment. (The
    8x8 loses digits there, where its four exponentials merge: 1e-8 at 1e-3 rad/s.)"""
    p = StripParameters()
    EI = p.E * p.width * p.thickness**3 / 12
    for point, force in ((0.0, 0.0), (p.length / 2, 0.0), (0.005, 0.02), (0.02, 0.005), (0.015, 0.015)):
        a, b = sorted((p.length - point, p.length - force))
        static = a**2 * (3 * b - a) / (6 * EI)
        assert frequency_response(p, [1e-3], point=point, force_at=force)[0].real == pytest.approx(static, rel=1e-7)


def test_slopes_and_moments_are_reciprocal_static_and_passive():
    """The slope du/dt (what an optical lever reads) against a point moment: the slope at a
    under a force at b is the deflection at b under a moment at a, and slopes under moments are
    reciprocal too (1e-11); statically a moment at a from the clamp turns the beam there by
    a/EI, a tip force by -(2 L x - x^2)/(2 EI) at x from the clamp (t runs from the tip); and a
    point's slope under its own moment has Im <= 0. The slope rows are the t-derivatives of the
    deflection rows (finite differences, 1e-6)."""
    p = StripParameters()
    EI = p.E * p.width * p.thickness**3 / 12
    omega = np.array([1.0, 262.0, 2900.0])
    for a, b in ((0.005, 0.02), (0.0, 0.015), (0.012, 0.025), (0.003, 0.0)):
        slope = frequency_response(p, omega, point=a, force_at=b, read="slope")
        assert np.max(np.abs(slope / frequency_response(p, omega, point=b, force_at=a, load="moment") - 1)) < 1e-11
        turn = frequency_response(p, omega, point=a, force_at=b, load="moment", read="slope")
        back = frequency_response(p, omega, point=b, force_at=a, load="moment", read="slope")
        assert np.max(np.abs(turn / back - 1)) < 1e-11
    for s in (0.0, 0.005, 0.02):
        own = frequency_response(p, [1e-2], point=s, force_at=s, load="moment", read="slope")[0]
        assert own.real == pytest.approx((p.length - s) / EI, rel=1e-6)
        x = p.length - s
        tip = frequency_response(p, [1e-2], point=s, read="slope")[0]
        assert tip.real == pytest.approx(-(2 * p.length * x - x**2) / (2 * EI), rel=1e-6)
        assert np.all(frequency_response(p, np.geomspace(1, 1e4, 300), point=s, force_at=s, load="moment",
                                         read="slope").imag < 0)
    from beamgen.generated_modules import load
    from beamgen.strip.model import StripModel

    module, args = load("strip"), StripModel(p)._arguments(1.3 - 0.4j)
    for row, slope_row, t in ((module.wet_row, module.wet_slope_row, 0.004),
                              (module.dry_row, module.dry_slope_row, 0.01)):
        h = 1e-7
        numeric = (row(300.0, t + h, *args) - row(300.0, t - h, *args)) / (2 * h)
        exact = slope_row(300.0, t, *args)
        assert np.max(np.abs(numeric - exact)) < 1e-6 * np.max(np.abs(exact))


def test_point_forces_are_reciprocal_and_passive():
    """Maxwell-Betti: the deflection at a of a force at b is that at b of a force at a, to 1e-11
    at the beam's frequencies, for pairs within and across the segments (the tip included);
    and a point's response to its own force has Im <= 0 (it absorbs power)."""
    p = StripParameters()
    omega = np.array([1.0, 100.0, 262.0, 2900.0, 3e4])
    for a, b in ((0.005, 0.02), (0.003, 0.008), (0.0, 0.015), (0.012, 0.025)):
        forward = frequency_response(p, omega, point=a, force_at=b)
        assert np.max(np.abs(forward / frequency_response(p, omega, point=b, force_at=a) - 1)) < 1e-11
    for s in (0.003, 0.015, 0.025):
        assert np.all(frequency_response(p, np.geomspace(1, 1e4, 300), point=s, force_at=s).imag < 0)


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
