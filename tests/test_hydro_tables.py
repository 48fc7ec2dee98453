"""The strip model's tabulated hydrodynamic functions (beamgen.strip.tables): the published
tables against the thin blade and the infinite plate computed and derived here, the stated
interpolation error, what the 3-D and thick functions change, and the errors outside a table."""

from __future__ import annotations

import json
import math
from dataclasses import replace

import numpy as np
import pytest

from beamgen import StripParameters, solve
from beamgen.cantilever import eigenvalue
from beamgen.cli import main
from beamgen.strip import tables
from beamgen.strip.blade import gamma_blade, kernel
from beamgen.strip.hydrodynamic import gamma_plate, gamma_rectangular, gamma_three_d
from beamgen.strip.identify import Resonance, identify
from beamgen.strip.model import StripModel

SILICON = {"E": 169e9, "rho_beam": 2330.0}
WATER = {"rho_fluid": 997.0, "viscosity": 8.9e-4}


def beam(width: float, thickness: float, length: float, immersion: float | None = None) -> StripParameters:
    return StripParameters(**SILICON, **WATER, width=width, thickness=thickness, length=length,
                           immersion=length if immersion is None else immersion)


def test_zero_kappa_and_zero_thickness_columns_are_the_thin_blade():
    """kappa = 0 (3-D table, Re four times Sader's) and A = 0 (thick table) are the 2-D thin
    blade: computed here (beamgen.strip.blade, Tuck's integral equation), it gives both columns
    to their six digits (5e-6) for Sader's Re <= 100 (to 1e3: studies/hydro_tables.py). Sader's
    rational fit, the default 2-D function, is within 1.5e-4 of the blade there in Gamma_r and
    Gamma_i; above, its Gamma_i runs low (7.6e-4 at Re = 1e3)."""
    three_d, thick = tables.three_d().table, tables.thick().table
    for log_re, real, imag in ((three_d.log_re - math.log10(4), three_d.real[:, 0], three_d.imag[:, 0]),
                               (thick.log_re[:-1], thick.real[:-1, 0], thick.imag[:-1, 0])):
        for x, r, i in zip(log_re, real, imag):
            if x > 2:
                continue
            blade, estimate = gamma_blade(10**x)
            assert estimate < 1e-4
            assert abs(blade.real / r - 1) < 5e-6 and abs(blade.imag / i - 1) < 5e-6, x
            fit = gamma_rectangular(10**x)
            assert abs(fit.real / blade.real - 1) < 1.5e-4 and abs(fit.imag / blade.imag - 1) < 1.5e-4, x


def test_the_blade_kernel_and_its_log_identity():
    """The blade's kernel series below SERIES_BELOW joins scipy's Bessel functions (1e-9), and
    the identity its Galerkin rests on, int log|x - y| T_n(y)/sqrt(1 - y^2) dy = -pi log 2
    (n = 0), -(pi/n) T_n(x), holds by quadrature (the substitution y = cos t removes the
    weight; 1e-8)."""
    from scipy.integrate import quad
    from scipy.special import kv

    for r in (0.0099, 0.005):
        for phase in (1.0, np.exp(-1j * np.pi / 4)):
            z = np.array([r * phase])
            exact = kv(0, z) + kv(1, z) / z - 1 / z**2 + 0.5 * np.log(z / 2)
            assert abs(kernel(z) - exact)[0] < 1e-9
    x = 0.37
    for n in range(4):
        value = quad(lambda t: math.log(abs(x - math.cos(t))) * math.cos(n * t), 0, math.pi,
                     points=[math.acos(x)], limit=200)[0]
        expected = -math.pi * math.log(2) if n == 0 else -(math.pi / n) * math.cos(n * math.acos(x))
        assert value == pytest.approx(expected, abs=1e-8)


def test_large_kappa_columns_tend_to_the_infinite_plate():
    """The infinite plate (gamma_plate, derived in its docstring) is the 3-D function's
    large-kappa limit: at low Re the table's Gamma_r is the plate's 12/(pi kappa) to 1e-3 for
    kappa >= 5, its Gamma_i the plate's times 1 + 1/kappa (the edges); over all Re the
    distance from the plate falls as kappa grows (Gamma_r: 17%, 7.4%, 2.8% at kappa = 5, 10, 20),
    and the plate itself tends to the inviscid 8/(pi kappa)."""
    table = tables.three_d().table
    re = 10**table.log_re
    worst = []
    for j, kappa in enumerate(table.columns):
        if kappa < 5:
            continue
        plate = gamma_plate(kappa, re)
        viscous = table.log_re <= 0
        assert np.max(np.abs(table.real[viscous, j] / plate.real[viscous] - 1)) < 1e-3
        assert np.max(np.abs(table.imag[viscous, j] / (plate.imag[viscous] * (1 + 1 / kappa)) - 1)) < 1e-3
        worst.append(np.max(np.abs(table.real[:, j] / plate.real - 1)))
    assert all(later < earlier for earlier, later in zip(worst, worst[1:])) and worst[-1] < 0.03
    assert gamma_plate(20.0, 1e14).real == pytest.approx(8 / (20 * math.pi), rel=1e-5)


def test_interpolation_error_is_the_stated_one():
    """The spline's leave-one-out error (each interior column and row left out in turn, so at
    twice the spacing) is the error stated in beamgen.strip.tables, and no smaller: 3-D 0.23
    overall (at kappa <= 0.25 and Re < 1, beside the 2-D limit's logarithm; 0.027 from kappa =
    0.5 on), 0.02 for Re >= 1; thick 2e-3."""
    three_d = tables.three_d()
    error = np.maximum(tables.leave_one_out(three_d, "columns"), tables.leave_one_out(three_d, "rows"))
    viscous = three_d.log_re < 0
    assert 0.1 < error.max() <= tables.LEAVE_ONE_OUT_3D[0]
    assert 0.01 < error[:, ~viscous, :].max() <= tables.LEAVE_ONE_OUT_3D[1]
    assert error[:, viscous][:, :, three_d.columns >= 0.5].max() < 0.03
    thick = tables.thick()
    error = np.maximum(tables.leave_one_out(thick, "columns"), tables.leave_one_out(thick, "rows"))
    assert 1e-3 < error.max() <= tables.LEAVE_ONE_OUT_THICK


def test_thickness_changes_gamma_as_published():
    """A = 0.02-0.1 changes Gamma_r by +0.5..+10.5% and Gamma_i by -9..+3% over the table's Re
    (Brumley, Willcox & Sader 2010), read through the interpolant at the tabulated aspects."""
    thick = tables.thick()
    re = 10**thick.log_re
    zero = thick(re, 0.0)
    real = np.stack([thick(re, a).real / zero.real for a in (0.02, 0.05, 0.1)])
    assert real.min() - 1 == pytest.approx(0.0053, abs=5e-4)
    assert real.max() - 1 == pytest.approx(0.1048, abs=5e-4)
    imag = np.stack([thick(re, a).imag / zero.imag for a in (0.02, 0.05, 0.1)])
    assert imag.min() - 1 == pytest.approx(-0.0915, abs=5e-4)
    assert imag.max() - 1 == pytest.approx(0.0305, abs=5e-4)


@pytest.fixture(scope="module")
def two_and_three_d():
    """Modes 1..8 of the 397 x 29 x 2 um and 1..2 of the 500 x 100 x 1 um silicon cantilevers
    in water, fully immersed, by the 2-D and the 3-D function."""
    cases = {"397x29x2": (beam(29e-6, 2e-6, 397e-6), 8), "500x100x1": (beam(100e-6, 1e-6, 500e-6), 2)}
    return {name: (p, solve(p, model="strip", modes=k).modes, solve(p, model="strip", modes=k, hydro="3d").modes)
            for name, (p, k) in cases.items()}


def test_fully_immersed_kappa_is_the_in_vacuo_wavenumber(two_and_three_d):
    """Fully immersed, the wetted segment's kappa (StripModel.kappa) at each root is Van Eysden
    & Sader's C_n b/L exactly."""
    for p, _, three in two_and_three_d.values():
        for m in three:
            assert m.kappa == pytest.approx(eigenvalue(m.order) * p.width / p.length, rel=1e-10)


def test_three_d_raises_frequency_and_q_as_published(two_and_three_d):
    """The 3-D function against the 2-D one (issue figures: +0.35% / +0.9% for mode 1 and
    +13% / +23% for mode 8 of the 397 um beam; +7% / +10% at mode 2 of the 500 um one). Ours:
    +0.52% / +0.84%, +13.1% / +23.4%, and +7.8% / +9.5%. The last pair is given to one digit;
    with a linear interpolation of the same table we get +7.7% / +9.5%, so the gap is not our
    spline's (docs/strip.md)."""
    def changes(name: str, k: int) -> tuple[float, float]:
        _, two, three = two_and_three_d[name]
        a, b = two[k - 1], three[k - 1]
        return 100 * (b.frequency_hz / a.frequency_hz - 1), 100 * (b.quality_factor / a.quality_factor - 1)

    for (name, k), (f, q), tolerance in ((("397x29x2", 1), (0.35, 0.9), 0.5), (("397x29x2", 8), (13, 23), 0.5),
                                         (("500x100x1", 2), (7, 10), 1.0)):
        df, dq = changes(name, k)
        assert df == pytest.approx(f, abs=tolerance) and dq == pytest.approx(q, abs=tolerance)
    rises = [changes("397x29x2", k) for k in range(1, 9)]
    assert all(b[0] > a[0] and b[1] > a[1] for a, b in zip(rises, rises[1:]))  # more 3-D the higher the mode


def test_partial_immersion_kappa_exceeds_the_in_vacuo_one():
    """A tenth immersed, the dry beam keeps the frequency near its own while the wetted tip
    carries the added mass, so the tip's flexural wavenumber, and kappa, exceeds the in-vacuo
    C_n b/L (by 25-48% for modes 1-3; half immersed by 1-26%); the modes are certified in order
    as with the 2-D function."""
    p = beam(29e-6, 2e-6, 397e-6, immersion=397e-6 / 10)
    found = solve(p, model="strip", modes=3, hydro="3d")
    assert found.complete
    for m in found.modes:
        assert m.kappa > 1.2 * eigenvalue(m.order) * p.width / p.length


def test_outside_a_table_is_a_clear_error(capsys):
    """No silent extrapolation: a point beyond a table raises TableRangeError naming it, and
    the CLI prints one line and exits 2; so does thick for a beam thicker than wide, and
    --hydro for a model other than strip."""
    with pytest.raises(tables.TableRangeError, match="outside its table"):
        gamma_three_d(1e9, 1000.0, 1e-3, 1e-4, 0.5)
    with pytest.raises(tables.TableRangeError, match="kappa = 25"):
        gamma_three_d(1e3, 1000.0, 1e-3, 1e-4, 25.0)
    water = ["--set", "rho_fluid=997", "--set", "viscosity=8.9e-4"]
    cases = [["solve", "--model", "strip", "--hydro", "3d", "--modes", "2", *water],  # the paper's 4.6 mm beam
             ["solve", "--model", "strip", "--hydro", "thick", "--set", "thickness=5e-3"],
             ["solve", "--model", "tank", "--hydro", "3d"],
             ["solve", "--model", "strip", "--hydro", "4d"]]
    for argv in cases:
        assert main(argv) == 2
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and "Traceback" not in err
    assert StripModel(StripParameters(), "thick").hydro == "thick"


def test_identify_with_the_three_d_function_gives_back_the_fluid():
    """Resonances computed with the 3-D function give the fluid back through identify with it."""
    p = beam(29e-6, 2e-6, 397e-6)
    modes = solve(p, model="strip", modes=2, hydro="3d").modes
    data = [Resonance(m.order, m.frequency_hz, m.quality_factor, 1e-5 * m.frequency_hz, 1e-4 * m.quality_factor)
            for m in modes]
    same = identify(p, data, hydro="3d")
    assert same.rho_fluid.value == pytest.approx(WATER["rho_fluid"], rel=1e-4)
    assert same.viscosity.value == pytest.approx(WATER["viscosity"], rel=1e-4)


def test_sweep_takes_the_hydrodynamic_function():
    """`sweep --hydro 3d` tracks the strip modes with the 3-D function (certified rows, above
    the 2-D ones in f), and a model other than strip refuses it."""
    from beamgen import sweep
    from beamgen.parameters import ParameterError

    p = beam(29e-6, 2e-6, 397e-6)
    rows = {h: sweep(p, model="strip", vary={"viscosity": [8e-4, 9e-4, 1e-3]}, modes=2, hydro=h) for h in ("2d", "3d")}
    assert all(r["status"] == "ok" for r in rows["3d"])
    assert all(b["frequency_hz"] > a["frequency_hz"] for a, b in zip(rows["2d"], rows["3d"]))
    with pytest.raises(ParameterError, match="strip only"):
        sweep(model="paper", vary={"viscosity": [0.1]}, hydro="3d")


def test_a_sweep_that_leaves_the_table_says_so():
    """Continued in viscosity from 0.08 up to 4 Pa s, the 397 um beam's mode 1 stays in the 3-D
    table up to 1.2 Pa s (Sader's Re 4.8e-5 at 1 Pa s, the table's 1e-4 being four times that),
    each row the mode solved at its point; from 2.2 Pa s its Re lies below the table: those rows
    are `outside-table`, with no root. (The grid's upper half: from 1e-3 Pa s the sweep costs
    20 s more, each 3-D step being slow, and tests nothing more.)"""
    from beamgen import sweep
    from beamgen.strip.model import mode

    p = beam(29e-6, 2e-6, 397e-6)
    rows = sweep(p, model="strip", vary={"viscosity": np.geomspace(1e-3, 4.0, 15)[8:]}, modes=1, hydro="3d")
    assert [r["status"] for r in rows] == ["ok"] * 5 + ["outside-table"] * 2
    assert np.isnan(rows[-1]["omega_re"])
    solved = mode(replace(p, viscosity=rows[4]["viscosity"]), 1, hydro="3d").omega
    assert abs(complex(rows[4]["omega_re"], rows[4]["omega_im"]) / solved - 1) < 1e-10


def test_the_high_re_extension_predicts_the_tables_last_row():
    """Above its largest Re the 3-D table is extended by its ratio to Sader's 2-D function,
    frozen at that row, part by part (tables.frozen_ratio, with extrapolate). Built from the
    table without its last row (Re = 1e4), the extension predicts that row to 0.53% in Gamma_r
    and 0.8% in Gamma_i for kappa <= 2; at larger kappa the 3-D correction still moves with Re
    at the table's end (Gamma_i: 2.4% at kappa = 3, 6% at 5), so the error grows with kappa."""
    full = tables.three_d()
    table = full.table
    cut = tables.Table(table.log_re[:-1], table.columns, table.real[:-1], table.imag[:-1])
    shorter = tables.Interpolant(cut, full.name, full.shift)
    kappa = table.columns
    predicted = tables.frozen_ratio(shorter, np.full(kappa.size, 1e4), kappa, lambda r: gamma_rectangular(r / 4),
                                    "test")
    small = kappa <= 2
    assert np.max(np.abs(predicted.real[small] / table.real[-1, small] - 1)) < 6e-3
    assert np.max(np.abs(predicted.imag[small] / table.imag[-1, small] - 1)) < 1e-2
    assert abs(predicted.imag[kappa == 5][0] / table.imag[-1, kappa == 5][0] - 1) > 0.03


def test_extrapolate_extends_the_3d_table_and_flags_the_modes_beyond(capsys):
    """The paper's 4.6 mm beam in water: mode 2 lies above the 3-D table. Without --extrapolate
    the solve stops (exit 2, naming --extrapolate); with it both modes are solved and certified,
    mode 2 flagged outside the table's range."""
    water = ["--set", "rho_fluid=997", "--set", "viscosity=8.9e-4"]
    assert main(["solve", "--model", "strip", "--hydro", "3d", "--modes", "2", *water]) == 2
    assert "--extrapolate" in capsys.readouterr().err
    assert main(["solve", "--model", "strip", "--hydro", "3d", "--modes", "2", *water, "--extrapolate", "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert [m["reynolds_in_fit_range"] for m in document["modes"]] == [True, False]
    assert document["certificate"]["orders_certified"] == [1, 2]
