"""`--modes K` is the K lowest modes: none missing, none repeated, in order, for the tank and
strip models; and each certificate notices when that is broken on purpose."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from beamgen.cantilever import angular_frequency
from beamgen.paper.solver import excluded_corner, solve
from beamgen.parameters import TankParameters
from beamgen.strip.hydrodynamic import gamma_rectangular, reynolds

# Beams from AFM cantilevers to the paper's: silicon 397 x 29 x 2 um and 500 x 100 x 1 um
# (E = 169 GPa, 2330 kg/m^3), and the paper's steel strip.
SILICON = {"E": 169e9, "rho_beam": 2330.0}
BEAMS = {
    "paper": {},
    "si-397x29x2": {**SILICON, "width": 29e-6, "thickness": 2e-6, "length": 397e-6},
    "si-500x100x1": {**SILICON, "width": 100e-6, "thickness": 1e-6, "length": 500e-6},
}
FLUIDS = {"air": (1.2, 1.8e-5), "water": (997.0, 8.9e-4), "oil": (965.0, 0.1), "glycerol": (1260.0, 1.0)}


@pytest.fixture(scope="module")
def paper_24_and_40(paper_spectrum):
    return paper_spectrum, solve(TankParameters(), 40)


def test_the_corner_does_not_grow_with_the_radius(paper_24_and_40):
    """The square left out around omega = 0 is fixed by the beam (Omega times the shorter
    segment = 0.03: 1.459 rad/s for the paper's case) and is the same at R = 100 and R = 200;
    the certificate names it in rad/s."""
    small, large = paper_24_and_40
    assert small.radius < large.radius
    corner = excluded_corner(TankParameters())
    corners = [spectrum.certificate()["contour"]["excluded_corner"] for spectrum in (small, large)]
    assert corners == [corner, corner]
    stiffness_per_mass = 200e9 * 1.27e-4**2 / (12 * 9450)  # EI/(rho S) of the paper's beam
    assert abs(corner / ((0.03 / 1.02e-2) ** 2 * stiffness_per_mass**0.5) - 1) < 1e-12


def test_forty_modes_hold_the_twenty_four(paper_24_and_40):
    """The spectrum of K = 40 starts with the spectrum of K = 24, root for root, to 1e-10, both
    certified (counted = found), and each is sorted by |omega| with no root repeated."""
    small, large = paper_24_and_40
    assert small.counted == small.found and large.counted == large.found
    assert len(small.modes) == 24 and len(large.modes) == 40
    for a, b in zip(small.modes, large.modes[:24]):
        assert a.n == b.n and abs(a.omega - b.omega) <= 1e-10 * abs(a.omega)
    w = [abs(m.omega) for m in large.modes]
    assert w == sorted(w)
    assert all(abs(a.omega - b.omega) > 1e-8 * abs(a.omega) for a, b in zip(large.modes, large.modes[1:])
               if a.n == b.n)


def test_in_vacuo_thirty_modes_are_the_cantilever_modes_one_to_thirty():
    """immersion = 0, K = 30: the 30 roots are the clamped-free cantilever's modes 1..30
    (1 + cos cosh = 0, solved alone in mpmath) to 1e-10, the first at 633.3 rad/s."""
    p = replace(TankParameters(), immersion=0.0)
    spectrum = solve(p, 30)
    exact = [angular_frequency(k, p.E, p.width, p.thickness, p.rho_beam, p.length) for k in range(1, 31)]
    assert len(spectrum.modes) == 30 and spectrum.counted == spectrum.found
    for m, w in zip(spectrum.modes, exact):
        assert abs(m.omega - w) <= 1e-10 * w


def test_growing_the_radius_searches_only_the_added_region(monkeypatch):
    """solve's doubling of R searches, for an index already searched, only the two rectangles
    it adds: the union of the pieces searched is the region of the last R, each part once."""
    import beamgen.paper.solver as solver

    searched = []
    original = solver.search_box

    def spy(parameters, box, n, model=None, verify=True):
        searched.append((n, box))
        return original(parameters, box, n, model, verify)

    monkeypatch.setattr(solver, "search_box", spy)
    p = replace(TankParameters(), immersion=0.0)
    spectrum = solver.solve(p, 3)
    areas = sum((b.x1 - b.x0) * (b.y1 - b.y0) for _, b in searched)
    whole = sum((b.x1 - b.x0) * (b.y1 - b.y0) for b in solver.region_boxes(p, spectrum.radius))
    assert len(searched) > 2 and abs(areas / whole - 1) < 1e-12


def test_a_root_on_a_shared_edge_is_one_root(monkeypatch):
    """Two adjacent boxes that both hold a root (each moved out over their shared edge) give it
    once: search_index keeps one copy and takes one off both counts."""
    import beamgen.paper.solver as solver
    from beamgen.paper.model import TankModel
    from beamgen.roots import Box

    p = replace(TankParameters(), immersion=0.0)
    w1 = angular_frequency(1, p.E, p.width, p.thickness, p.rho_beam, p.length)
    boxes = [Box(0.5 * w1, w1 * 1.001, -1.0, 10.0), Box(w1 * 0.999, 2 * w1, -1.0, 10.0)]  # overlapping at w1
    modes, counted, found, held = solver.search_index(p, boxes, None, TankModel(p))
    assert len(modes) == 1 and counted == found == held == 1


# The strip model -------------------------------------------------------------------------


def _strip(beam: str, fluid: str, fraction: float):
    from beamgen.strip.model import StripParameters

    rho, eta = FLUIDS[fluid]
    length = BEAMS[beam].get("length", 0.0306)
    return StripParameters(**BEAMS[beam], rho_fluid=rho, viscosity=eta, immersion=fraction * length)


def _scalar_fixed_point(parameters, k: int, start: complex) -> complex:
    """omega = omega_vac,k / sqrt(1 + T conj(Gamma_Sader(Re omega))), T = pi rho b/(4 rho_beam h):
    full immersion, iterated alone from ``start`` (independent of the strip matrix)."""
    p = parameters
    T = np.pi * p.rho_fluid * p.width / (4 * p.rho_beam * p.thickness)
    omega = start
    for _ in range(500):
        gamma = np.conj(gamma_rectangular(reynolds(omega.real, p.rho_fluid, p.viscosity, p.width)))
        new = complex(p.vacuum_frequency(k) / np.sqrt(1 + T * gamma))
        if abs(new - omega) <= 1e-15 * abs(new):
            return new
        omega = new
    raise AssertionError("the scalar fixed point did not settle")


@pytest.mark.parametrize("beam", list(BEAMS))
def test_strip_full_immersion_in_water_is_the_scalar_fixed_point(beam):
    """Fully immersed in water, K = 30: mode k is the scalar fixed point of order k to 1e-10
    for three beams (the paper's lost orders 9 and 10 and listed 7918 Hz twice; the 397 um
    cantilever lost orders 6 and 10; the 500 um one orders 2 and 6). Every order is proven
    by its frozen problem's counts (k - 1 below, k within the shell)."""
    from beamgen.strip.model import solve_strip

    p = _strip(beam, "water", 1.0)
    modes = solve_strip(p, 30, extrapolate=True)
    assert [m.order for m in modes] == list(range(1, 31))
    assert all(m.order_certified for m in modes)
    for m in modes:
        exact = _scalar_fixed_point(p, m.order, complex(p.vacuum_frequency(m.order)))
        assert abs(m.omega - exact) <= 1e-10 * abs(exact)


# Every beam in every fluid is the slow study; the default run takes one fluid per beam.
QUICK = [("paper", "oil"), ("si-397x29x2", "water"), ("si-500x100x1", "air")]
EVERY = [pytest.param(b, f, marks=pytest.mark.slow) for b in BEAMS for f in FLUIDS if (b, f) not in QUICK]


@pytest.mark.parametrize("beam, fluid", QUICK + EVERY)
def test_strip_partial_immersion_orders_are_distinct_and_proven(beam, fluid):
    """A third immersed, K = 30, air to glycerol: modes 1..30 in order, distinct, |omega|
    increasing, each order proven by the argument principle on its frozen problem."""
    from beamgen.strip.model import solve_strip

    modes = solve_strip(_strip(beam, fluid, 1 / 3), 30, extrapolate=True)
    w = [abs(m.omega) for m in modes]
    assert all(a < b for a, b in zip(w, w[1:]))
    assert all(m.order_certified for m in modes)


def test_strip_order_certificate_sees_a_jump_to_a_neighbour(monkeypatch):
    """A continuation that lands on the neighbour (order k + 1 for k) is refused by the order
    certificate, and mode() then finds order k by the k-th zero iteration; with that path
    broken too, the mode is reported uncertified and the CLI's counted and found differ."""
    import beamgen.strip.model as strip

    p = _strip("si-500x100x1", "water", 1.0)
    model = strip.StripModel(p)
    right = strip.mode(p, 2, model)
    neighbour = strip.mode(p, 3, model)
    original = strip.from_vacuum
    monkeypatch.setattr(strip, "from_vacuum", lambda m, orders: original(m, [k + 1 if k == 2 else k for k in orders]))
    jumped = strip.order_counts(model, neighbour.omega, neighbour.gamma)
    assert not jumped.proves(2) and jumped.proves(3)
    recovered = strip.mode(p, 2, model)
    assert recovered.order_certified and abs(recovered.omega - right.omega) <= 1e-10 * abs(right.omega)
    monkeypatch.setattr(strip, "kth_fixed_point", lambda m, k, omega: (neighbour.omega, neighbour.gamma))
    broken = strip.mode(p, 2, model)
    assert not broken.order_certified and (broken.below, broken.counted) == (2, 3)


def test_strip_order_certificate_fails_in_the_cli(monkeypatch, capsys):
    """`beamgen solve --model strip --json` reports counted != found when an order is not proven,
    and exits 1."""
    import beamgen.strip.model as strip
    from beamgen.cli import main

    original = strip.modes

    def swapped(parameters, orders, model=None, hydro="2d", extrapolate=False):
        return [replace(m, below=m.below + 1) if m.order == 2 else m
                for m in original(parameters, orders, model, hydro, extrapolate)]

    monkeypatch.setattr(strip, "modes", swapped)
    assert main(["solve", "--model", "strip", "--modes", "3", "--json"]) == 1
    certificate = json.loads(capsys.readouterr().out)["certificate"]
    assert certificate["counted"] == 3 and certificate["found"] == 2 and certificate["orders_certified"] == [1, 3]


def test_strip_outside_the_fit_is_an_error_unless_extrapolation_is_asked(capsys):
    """A 10 m x 10 m x 0.238 m steel plate in water has Re ~ 1e8, beyond Sader's fit (1e-6..1e4),
    where the fitted Gamma_i turns negative: the CLI says which mode in one line and exits 2;
    with --extrapolate it answers, and the mode is flagged outside the fit range."""
    from beamgen.cli import main

    plate = ["--set", "length=10", "--set", "width=10", "--set", "thickness=0.238", "--set", "immersion=10",
             "--set", "rho_fluid=1000", "--set", "viscosity=1e-3", "--set", "rho_beam=7850", "--set", "E=200e9"]
    assert main(["solve", "--model", "strip", "--modes", "1", *plate]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "mode 1 (Re = " in err[0] and "--extrapolate" in err[0]
    assert main(["solve", "--model", "strip", "--modes", "1", "--extrapolate", "--json", *plate]) == 0
    (mode,) = json.loads(capsys.readouterr().out)["modes"]
    assert mode["reynolds"] > 1e7 and mode["reynolds_in_fit_range"] is False


def test_strip_track_flags_a_step_onto_another_order(monkeypatch):
    """Along a sweep, a step whose root is another order's is caught: by the step's disk (it
    holds the mode's own zero too) and, with the disk blinded and the other order untracked, by
    the order certificate ('out-of-order'). Without a search the row is NaN and the mode goes on
    from its last root; with the strip model's search (its k-th mode) the row gets its root
    back. No row marked ok is ever another mode's."""
    import beamgen.strip.model as strip
    import beamgen.strip.track as strip_track

    p = _strip("paper", "water", 1 / 3)
    depths = np.linspace(0.009, 0.011, 4)
    clean = strip_track.track(p, "immersion", depths, [1, 2])
    assert (clean.status == "ok").all()
    original = strip.fixed_points

    def jump(model, omega, *args, **kwargs):
        roots, hydro = original(model, omega, *args, **kwargs)
        if model.parameters.immersion == depths[2] and abs(roots[0] / clean.omega[2, 0] - 1) < 1e-6:
            roots = np.r_[clean.omega[2, 1], roots[1:]]  # mode 1 lands on mode 2
        return roots, hydro

    monkeypatch.setattr(strip_track, "fixed_points", jump)
    found = strip_track.track(p, "immersion", depths, [1, 2])
    # mode 1's jump widens mode 2's disk too (the step's largest move): both are searched there
    assert (found.status == "ok").all() and found.searched[2, 0]
    assert np.all(np.abs(found.omega / clean.omega - 1) < 1e-10)
    monkeypatch.setattr(strip_track.StripPoint, "search", lambda self, *args: None)
    hurt = strip_track.track(p, "immersion", depths, [1, 2])
    assert hurt.status[2, 0] == "uncertified" and np.isnan(hurt.omega[2, 0])
    assert hurt.status[3].tolist() == ["ok", "ok"]
    ok = hurt.status == "ok"
    assert np.all(np.abs(hurt.omega[ok] / clean.omega[ok] - 1) < 1e-10)
    # with the disk check blinded and mode 2 untracked, the order certificate alone catches it
    monkeypatch.setattr(strip_track.StripPoint, "count", lambda self, centres, radii, rows: np.ones(centres.size, int))
    alone = strip_track.track(p, "immersion", depths, [1])
    assert alone.status[:, 0].tolist() == ["ok", "ok", "out-of-order", "ok"] and np.isnan(alone.omega[2, 0])
    assert abs(alone.omega[3, 0] / clean.omega[3, 0] - 1) < 1e-10
