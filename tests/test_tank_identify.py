"""The inverse problem by the coupled tank model (beamgen.tank.identify): fluids back from the
beam modes the model itself gives, each certified at the estimate, and a certificate that
refuses a box holding another beam mode."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from beamgen.cli import main
from beamgen.fluid_fit import Resonance
from beamgen.parameters import ParameterError, TankParameters
from beamgen.spectrum import solve
from beamgen.tank import identify as tank_identify
from beamgen.tank.beam import beam_boxes

PAPER = TankParameters()  # the paper's beam and tank; its fluid is what identify must find


def measured(fluid: TankParameters, modes: int) -> list[Resonance]:
    """The beam modes 1..modes of the certified search of their boxes, as resonances with the
    default deviations (1e-4 f, 1e-2 Q)."""
    out = []
    for k, box in enumerate(beam_boxes(fluid, modes), start=1):
        (beam,) = [m for m in solve(fluid, model="tank", contour=box, verify=False).modes if m.kind == "beam"]
        out.append(Resonance(k, beam.frequency_hz, beam.quality_factor, 1e-4 * beam.frequency_hz,
                             1e-2 * beam.quality_factor))
    return out


def test_two_beam_modes_give_back_a_viscous_fluid_each_certified_at_the_estimate():
    """1260 kg/m^3 and 0.3 Pa s from beam modes 1 and 2: back to 1e-6, inside the intervals, the
    fit exact (chi^2 near 0); at the estimate each mode's box holds one beam mode, the one fitted."""
    fluid = replace(PAPER, rho_fluid=1260.0, viscosity=0.3)
    result = tank_identify.identify(PAPER, measured(fluid, 2))
    assert abs(result.rho_fluid.value / 1260.0 - 1) < 1e-6 and abs(result.viscosity.value / 0.3 - 1) < 1e-6
    assert result.rho_fluid.low < 1260.0 < result.rho_fluid.high and result.viscosity.low < 0.3 < result.viscosity.high
    assert result.fits and result.chi2 < 1e-6 and result.certificate["layers_covered"]
    modes = result.certificate["modes"]
    assert [m["mode"] for m in modes] == [1, 2] and all(m["counted"] == m["found"] >= 1 for m in modes)
    assert all(m["verified_residual"] < 1e-10 for m in modes)  # each root's T singular, in ball arithmetic


def test_water_from_beam_mode_1_alone():
    """One resonance fixes both properties (no degree of freedom left): water's beam mode 1 gives
    back 1000 kg/m^3 to 1e-5 and 1e-3 Pa s to 1e-3 (the data's resolution and the fit's differ:
    each covers its own fluid's layer). The grid's best by the weighted misfit would be 794 kg/m^3
    at 0.1 Pa s, from which the fit runs off (beamgen.tank.identify._start)."""
    water = replace(PAPER, rho_fluid=1000.0, viscosity=1e-3)
    result = tank_identify.identify(PAPER, measured(water, 1))
    assert abs(result.rho_fluid.value / 1000.0 - 1) < 1e-5 and abs(result.viscosity.value / 1e-3 - 1) < 1e-3
    assert result.fits and result.degrees_of_freedom == 0


def test_a_fluid_thinner_than_the_start_grid_is_fitted_again_at_its_own_layer():
    """800 kg/m^3 at 3e-4 Pa s lies below the start grid's water: the first fit's series covers
    the start's Stokes layer, not the estimate's, so the fit runs again at the estimate's; the
    certificate's series covers it, and the fluid comes back to 1e-5 and 1e-3."""
    from beamgen.tank.operator import Resolution
    from beamgen.tank.track import REACH

    thin = replace(PAPER, rho_fluid=800.0, viscosity=3e-4)
    result = tank_identify.identify(PAPER, measured(thin, 1))
    (mode,) = result.certificate["modes"]
    needed = Resolution().covering(thin, REACH * abs(complex(mode["omega_re"], mode["omega_im"]))).n_max
    start_layer = Resolution().covering(replace(thin, viscosity=1e-3), REACH * abs(complex(mode["omega_re"],
                                                                                              mode["omega_im"]))).n_max
    assert start_layer < needed <= result.certificate["resolution"]["n_max"] and result.certificate["layers_covered"]
    assert abs(result.rho_fluid.value / 800.0 - 1) < 1e-5 and abs(result.viscosity.value / 3e-4 - 1) < 1e-3


def test_modes_of_two_fluids_do_not_fit_and_the_command_says_so(capsys):
    """Beam mode 1 of 1260 kg/m^3 at 0.3 Pa s with beam mode 2 of water: no fluid gives both,
    chi^2 lies far beyond its distribution's tail, and `identify` exits 1 with one line."""
    viscous = measured(replace(PAPER, rho_fluid=1260.0, viscosity=0.3), 1)
    water = measured(replace(PAPER, rho_fluid=1000.0, viscosity=1e-3), 2)[1:]
    assert main(["identify", "--model", "tank", *(f"--resonance={r.text()}" for r in viscous + water)]) == 1
    err = capsys.readouterr().err
    assert "the tank model cannot fit these resonances" in err
    assert float(err.split("chi^2 = ")[1].split()[0]) > 100


def test_a_box_that_holds_another_beam_mode_at_the_estimate_is_refused(monkeypatch):
    """The certificate breaks on purpose: at the estimate (the searches at the fit's resolution)
    each box reports a second beam mode beside the one fitted, and identify refuses."""
    searched = tank_identify._beam_modes

    def with_a_second(parameters, boxes, resolution=None):
        found = searched(parameters, boxes, resolution)
        if resolution is not None:  # the estimate's searches, not the start's
            for entry in found:
                entry["beam"] = entry["beam"] + [entry["beam"][0] * 1.01]
        return found

    monkeypatch.setattr(tank_identify, "_beam_modes", with_a_second)
    fluid = replace(PAPER, rho_fluid=1260.0, viscosity=0.3)
    with pytest.raises(ParameterError, match="holds beam modes"):
        tank_identify.identify(PAPER, measured(fluid, 1))


def test_identify_model_tank_on_the_command_line(capsys):
    """`beamgen identify --model tank`: the JSON carries the estimate and each mode's certificate;
    options of the strip's spectrum fit, or a hydrodynamic function, are refused with status 2."""
    fluid = replace(PAPER, rho_fluid=1260.0, viscosity=0.3)
    (data,) = measured(fluid, 1)
    assert main(["identify", "--model", "tank", "--resonance", data.text(), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["model"] == "tank" and out["fits"] and abs(out["viscosity"]["value"] / 0.3 - 1) < 1e-5
    (mode,) = out["certificate"]["modes"]
    assert mode["mode"] == 1 and mode["counted"] == mode["found"] >= 1
    assert np.isclose(complex(mode["omega_re"], mode["omega_im"]).real / (2 * np.pi), data.frequency_hz, rtol=1e-6)
    assert main(["identify", "--model", "tank", "--resonance", f"2:{data.frequency_hz}:{data.quality_factor}"]) == 2
    assert "lies in the box of mode 1" in capsys.readouterr().err  # mode 1's frequency given as mode 2's
    for extra in (["--spectrum", "x.csv"], ["--hydro", "3d"]):
        assert main(["identify", "--model", "tank", "--resonance", data.text(), *extra]) == 2
        assert "beamgen: error:" in capsys.readouterr().err
