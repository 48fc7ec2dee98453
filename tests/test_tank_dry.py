"""The coupled tank model at immersion 0 (beamgen.tank.dry): the beam out of the fluid gives the
cantilever in vacuo and the tank's own modes, each against an independent computation, with a
certificate that must be able to fail."""

from __future__ import annotations

import json

import numpy as np

from beamgen import cantilever
from beamgen.cli import main
from beamgen.paper import rigid_tank
from beamgen.parameters import TankParameters
from beamgen.roots import Box
from beamgen.spectrum import solve
from beamgen.tank.dry import solve_dry

DRY = TankParameters(immersion=0.0)


def _vacuum(k: int) -> float:
    """omega_k of the cantilever in vacuo from its own 30-digit eigenvalue (beamgen.cantilever)."""
    return cantilever.angular_frequency(k, DRY.E, DRY.width, DRY.thickness, DRY.rho_beam, DRY.length)


def test_the_beam_modes_are_the_cantilever_in_vacuo():
    """The three lowest beam modes, certified in one box that also holds tank modes, equal the
    in-vacuo cantilever to 1e-12 and carry verified residuals at rounding."""
    spectrum = solve(DRY, contour=Box(100.0, 1.1 * _vacuum(3), -1.0, 40.0), verify=True)
    beams = [m for m in spectrum.modes if m.kind == "beam"]
    assert spectrum.complete and len(beams) == 3 and all(m.n is None for m in beams)
    for k, m in enumerate(beams, start=1):
        assert abs(m.omega / _vacuum(k) - 1) < 1e-12 and m.residual < 1e-14 and m.verified_residual < 1e-15


def test_the_tank_modes_are_the_rigid_tanks():
    """The twelve lowest modes are the tank's own, one for one (index and omega to 1e-10) with
    the rigid tank of the paper's model (beamgen.paper.rigid_tank: another derivation, the
    paper's potential and vortical parts in place of the Green's function's 4 x 4)."""
    spectrum = solve(DRY, modes=12)
    reference, _, _ = rigid_tank.modes(DRY, 1.001 * abs(spectrum.modes[-1].omega))
    assert spectrum.complete and [m.kind for m in spectrum.modes] == ["fluid"] * 12
    assert [m.n for m in spectrum.modes] == [m.n for m in reference[:12]]
    assert np.allclose([m.omega for m in spectrum.modes], [m.omega for m in reference[:12]], rtol=1e-10, atol=0)
    assert "immersion 0: the beam is out of the fluid" in spectrum.summary


def test_the_certificate_fails_when_an_index_is_left_out():
    """With index 2's tank modes left out of F, the count misses them and the next index
    after the cancelled one is seen to hold tank modes in the box: not complete."""
    box = Box(-0.3, 30.0, -0.3, 30.0)
    whole, short = solve_dry(DRY, box), solve_dry(DRY, box, n_poles=1)
    assert whole.certificate_complete and not short.certificate_complete
    assert short.certificate.beyond[0][0] == 2 and short.certificate.beyond[0][1] > 0


def test_the_json_at_immersion_zero_is_strict_and_has_the_shapes(capsys):
    """No Infinity in the JSON (no layer to resolve, Q of an undamped mode), no passivity
    margin (there is no T), the beam mode's shape is the cantilever's (u = 0 at the clamp, 1 at
    the tip), a tank mode leaves the beam at rest."""
    assert main(["solve", "--set", "immersion=0", "--contour=-1:800:-1:10", "--json", "--shapes", "11"]) == 0

    def refuse(name):
        raise ValueError(f"non-standard JSON constant {name}")

    document = json.loads(capsys.readouterr().out, parse_constant=refuse)
    assert document["certificate"]["passivity_margin"] is None and "basis" not in document["parameters"]
    kinds = {m["kind"]: m for m in document["modes"]}
    beam, fluid = kinds["beam"], kinds["fluid"]
    assert beam["shape"]["u_re"][0] == 1.0 and abs(beam["shape"]["u_re"][-1]) < 1e-12
    assert beam["quality_factor"] is None and beam["layer_resolution"] is None
    assert fluid["shape"]["beam_at_rest"] and not any(fluid["shape"]["u_re"])
