"""`beamgen identify --spectrum` (beamgen.strip.spectrum_fit): the fluid from a thermal
spectrum by maximum likelihood, its intervals' coverage over seeded noisy spectra from Q = 1
to Q = 100, and the file reader's contract."""

from __future__ import annotations

import json

import numpy as np
import pytest

from beamgen import StripParameters
from beamgen.cli import main
from beamgen.strip.model import mode
from beamgen.strip.response import thermal_psd
from beamgen.strip.spectrum_fit import MeasuredSpectrum, Reading, identify_spectrum

SCALE, AVERAGES, DRAWS = 2.5, 20, 50


def afm(thickness: float, rho_fluid: float, viscosity: float) -> StripParameters:
    return StripParameters(E=169e9, rho_beam=2330.0, width=29e-6, thickness=thickness, length=397e-6,
                           immersion=397e-6, rho_fluid=rho_fluid, viscosity=viscosity)


# A 397 x 29 um silicon cantilever: 2 um thick in a water-glycerol mix (Q 1.0) and in water
# (Q 2.0), 3 um thick in air (Q about 110).
CASES = {"Q1": afm(2e-6, 1150.0, 8e-3), "Q2": afm(2e-6, 997.0, 8.9e-4), "Q100": afm(3e-6, 1.2, 1.8e-5)}


@pytest.mark.parametrize("case", sorted(CASES))
def test_noisy_spectra_give_the_fluid_back_inside_their_intervals(case):
    """50 seeded averaged periodograms (each bin the model times a chi-squared variable of 2K
    = 40 degrees of freedom over 40), with an unknown scale 2.5 and a white floor of 1e-3 of the
    peak, 200 bins over the resonance (f_1/5..2.5 f_1, or f_1 (1 -+ 5/Q) where Q > 20, 20 bins
    a linewidth): the 95% intervals hold the true density, viscosity, scale and floor (most often
    an upper limit: 1e-3 of the peak is barely seen) in at least 90% of the draws, and K is
    estimated within 20%. (With 10 bins a linewidth at Q = 110 they held them in 86-88%: the
    intervals are asymptotic, and need the peak resolved; docs/strip.md.)"""
    p = CASES[case]
    root = mode(p, 1)
    f1, q = root.frequency_hz, root.quality_factor
    assert {"Q1": 0.8 < q < 1.2, "Q2": 1.8 < q < 2.3, "Q100": 80 < q < 150}[case]
    f = np.linspace(f1 * (1 - 5 / q), f1 * (1 + 5 / q), 200) if q > 20 else np.linspace(f1 / 5, 2.5 * f1, 200)
    expected = SCALE * thermal_psd(p, f, 300.0)
    floor = 1e-3 * expected.max()
    expected += floor
    rng = np.random.default_rng(2026)
    inside, averages = [], []
    for _ in range(DRAWS):
        data = expected * rng.gamma(AVERAGES, 1 / AVERAGES, size=f.size)
        fit = identify_spectrum(p, MeasuredSpectrum.checked(f, data), Reading(300.0))
        inside.append((fit.rho_fluid.low <= p.rho_fluid <= fit.rho_fluid.high,
                       fit.viscosity.low <= p.viscosity <= fit.viscosity.high,
                       fit.scale.low <= SCALE <= fit.scale.high,
                       fit.floor.low <= floor <= fit.floor.high))  # an upper limit [0, high] or an interval
        averages.append(fit.averages)
    coverage = np.mean(inside, axis=0)
    assert np.all(coverage >= 0.9), coverage
    assert np.median(averages) == pytest.approx(AVERAGES, rel=0.2)


@pytest.mark.parametrize("hydro, reading", [("2d", []), ("3d", []), ("2d", ["--observable", "slope"]),
                                             ("2d", ["--point", "0.004"])])
def test_a_spectrum_written_by_response_is_read_back_to_its_fluid(tmp_path, capsys, hydro, reading):
    """`beamgen response --out` writes the model's thermal spectrum; `identify --spectrum` on
    that file, read as it was written, gives the fluid back to 1e-6, the scale 1 and no floor:
    of the tip's deflection, with "3d" (its start grid and steps pass fluids beyond the table,
    which are skipped), of the slope an optical lever reads, and of another point."""
    out = tmp_path / "thermal.csv"
    assert main(["response", "--modes", "1", "--points", "300", "--temperature", "300", "--hydro", hydro,
                 *reading, "--out", str(out)]) == 0
    capsys.readouterr()
    assert main(["identify", "--spectrum", str(out), "--temperature", "300", "--hydro", hydro, *reading,
                 "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    truth = StripParameters()
    assert result["rho_fluid"]["value"] == pytest.approx(truth.rho_fluid, rel=1e-6)
    assert result["viscosity"]["value"] == pytest.approx(truth.viscosity, rel=1e-6)
    assert result["scale"]["value"] == pytest.approx(1.0, rel=1e-6)
    # no floor in the data: B >= 0 (it was -1.6e-39 on an AFM beam), given as an upper limit
    assert 0 <= result["floor"]["value"] < 1e-9 * MeasuredSpectrum.read(out).psd.max()
    assert result["floor_upper_limit"] and result["floor"]["low"] == 0


def test_noise_free_afm_spectrum_has_a_floor_of_zero_as_an_upper_limit(tmp_path, capsys):
    """The AFM beam in water, noise-free: B >= 0 (it was -1.6e-39), given as an upper limit; scale 1
    read as "the data are in m^2/Hz", and a scatter no periodogram has, said in words."""
    p = CASES["Q2"]
    f1 = mode(p, 1).frequency_hz
    f = np.linspace(f1 / 5, 2.5 * f1, 200)
    path = tmp_path / "afm.csv"
    path.write_text("frequency_hz,psd\n" + "".join(f"{x:.17g},{y:.17g}\n" for x, y in zip(f, thermal_psd(p, f, 300.0))))
    beam = [f"--set={k}={v!r}" for k, v in p.to_dict().items()]
    assert main(["identify", "--spectrum", str(path), "--temperature", "300", *beam]) == 0
    out = capsys.readouterr().out
    assert "the data are in m^2/Hz" in out and "floor < " in out and "noise-free" in out
    fit = identify_spectrum(p, MeasuredSpectrum.read(path), Reading(300.0))
    assert 0 <= fit.floor.value < fit.floor.high and fit.floor_upper_limit and fit.floor.low == 0


@pytest.mark.parametrize("separator", [",", ";", "\t", " "])
def test_the_reader_takes_common_separators_and_column_names(tmp_path, separator):
    f = np.linspace(1.0, 20.0, 12)
    path = tmp_path / "s.txt"
    lines = ["# exported by an instrument", separator.join(["Freq", "other", "PSD"])]
    lines += [separator.join(f"{v:.6g}" for v in (x, 0.0, 1.0 / x)) for x in f]
    path.write_text("\n".join(lines) + "\n")
    read = MeasuredSpectrum.read(path)
    assert np.allclose(read.frequency_hz, f, rtol=1e-5) and np.allclose(read.psd, 1 / f, rtol=1e-5)


@pytest.mark.parametrize("content, argv", [
    ("frequency_hz,amplitude\n1,2\n", []),  # no psd column
    ("frequency_hz,psd\n" + "".join(f"{10 - i},{1}\n" for i in range(12)), []),  # decreasing
    ("frequency_hz,psd\n" + "".join(f"{i + 1},{-1}\n" for i in range(12)), []),  # negative psd
    ("frequency_hz,psd\n1,1\n2,1\n", []),  # too few
    ("frequency_hz,psd\n" + "".join(f"{i + 1},{1}\n" for i in range(12)), ["--resonance", "1:41:2"]),
    ("frequency_hz,psd\n" + "".join(f"{i + 1},{1}\n" for i in range(12)), ["--window", "5"]),
])
def test_bad_spectra_and_options_get_one_line_and_exit_2(tmp_path, capsys, content, argv):
    path = tmp_path / "bad.csv"
    path.write_text(content)
    assert main(["identify", "--spectrum", str(path), *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.startswith("beamgen: error:")


def test_window_and_averages_need_a_spectrum(capsys):
    assert main(["identify", "--resonance", "1:41.69:2.75", "--averages", "4"]) == 2
    assert "--spectrum" in capsys.readouterr().err
