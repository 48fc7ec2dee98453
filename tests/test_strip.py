"""The strip model (Sader 1998 load on the wetted segment): derivation, limits, closed forms."""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
import sympy as sp
from conftest import close, evaluate

from beamgen.derive import strip as derivation
from beamgen.derive import symbols as s
from beamgen.generated_modules import load
from beamgen.strip.hydrodynamic import gamma_circular, hydrodynamic_function, omega_correction, reynolds
from beamgen.strip.model import StripModel, StripParameters, _newton, frequency_response, mode, solve_strip

PAPER_BEAM = StripParameters()


def test_segment_bases_solve_the_beam_equation():
    """Each wetted basis function solves EI u'''' = (mass + (pi/4) rho b^2 Gamma) omega^2 u, each
    dry one EI u'''' = mass omega^2 u (Sader 1998, Eq. 9; the paper's (1) and (34))."""
    t, a, l = derivation.T, s.immersion, s.length - s.immersion
    K4 = (s.wet_ratio * s.Omega) ** 4
    for g in derivation.basis(s.wet_ratio * s.Omega, t, a):
        assert sp.simplify(sp.diff(g, t, 4) - K4 * g) == 0
    for g in derivation.basis(s.Omega, t, l):
        assert sp.simplify(sp.diff(g, t, 4) - s.Omega**4 * g) == 0
    added = sp.pi / 4 * s.rho_fluid * s.width**2 * (s.hydro_re + sp.I * s.hydro_im)
    assert sp.simplify(s.STRIP_DERIVED[s.wet_ratio] ** 4 - (s.mass + added) / s.mass) == 0


def _point(seed: int) -> dict:
    rng = np.random.default_rng(seed)
    values = {s.E: "2", s.rho_beam: "1.5", s.width: "0.8", s.thickness: "0.6", s.length: "1.7", s.rho_fluid: "1.1",
              s.immersion: "0.6", s.hydro_re: "1.3", s.hydro_im: "-0.4"}
    p = {sym: mpmath.mpf(v) for sym, v in values.items()}  # mpf, so no input is rounded to double
    p[s.omega] = mpmath.mpc(*rng.uniform(0.5, 3, 2))
    for sym, expr in s.STRIP_DERIVED.items():
        p[sym] = evaluate(expr, p)
    p[s.Omega] = mpmath.root(p[s.mass] * p[s.omega] ** 2 / p[s.EI], 4)
    return p


@pytest.mark.parametrize("seed", range(3))
def test_determinant_depends_on_omega_only_through_omega_fourth(seed):
    """D = det(matrix) exp(log_scale) is the same for Omega and j Omega (40 digits): no branch
    cut, so the argument principle applies to the frozen problem."""
    system = derivation.system()
    point = _point(seed)
    D = evaluate(system.matrix, point)
    first = mpmath.det(D) * mpmath.exp(evaluate(system.log_scale, point))
    point[s.Omega] = 1j * point[s.Omega]
    second = mpmath.det(evaluate(system.matrix, point)) * mpmath.exp(evaluate(system.log_scale, point))
    assert close(first, second)


def test_root_satisfies_the_end_and_surface_conditions():
    """At a mode, the null vector's u(t) has u'' = u''' = 0 at the tip, u = u' = 0 at the clamp
    and continuous u..u''' at the surface to 1e-25 (the root polished at 40 digits first): the
    matrix rows are those conditions."""
    m = mode(PAPER_BEAM, 1)
    twin = load("strip_mp")
    args = StripModel(PAPER_BEAM)._arguments(m.gamma)
    with mpmath.workdps(40):
        root = mpmath.findroot(lambda z: mpmath.det(twin.matrix(z, *args)), mpmath.mpc(m.omega))
        M = twin.matrix(root, *args)
        U, S, V = mpmath.svd_c(M)
        x = V.H[:, 7]
        t = derivation.T
        values = {sym: mpmath.mpf(v) for sym, v in zip(s.STRIP_PARAMETERS, args)}
        values.update({s.omega: root})
        for sym, expr in s.STRIP_DERIVED.items():
            values[sym] = evaluate(expr, values)
        values[s.Omega] = mpmath.root(values[s.mass] * values[s.omega] ** 2 / values[s.EI], 4)
        system = derivation.system()
        wet = sum(system.wet_row[0, i] * x[i] for i in range(8))
        dry = sum(system.dry_row[0, i] * x[i] for i in range(8))
        scale = max(abs(x[i]) for i in range(8))
        a, dry_length = s.immersion, s.length - s.immersion  # evaluated in mpmath, not in double
        checks = [sp.diff(wet, t, k).subs(t, 0) for k in (2, 3)]
        checks += [sp.diff(dry, t, k).subs(t, dry_length) for k in (0, 1)]
        checks += [sp.diff(wet, t, k).subs(t, a) - sp.diff(dry, t, k).subs(t, 0) for k in range(4)]
        Om = values[s.Omega]
        for k, c in zip((2, 3, 0, 1, 0, 1, 2, 3), checks):
            assert abs(evaluate(c, values)) / abs(Om) ** k <= 1e-25 * scale


@pytest.mark.parametrize("parameters", [StripParameters(rho_fluid=0.0), StripParameters(immersion=0.0)])
def test_no_fluid_is_the_cantilever(parameters):
    """rho_fluid = 0 or immersion = 0: modes 1-3 are the clamped-free cantilever's to 1e-12,
    each proven the k-th zero of its (unloaded) problem."""
    for m in solve_strip(parameters, 3):
        assert abs(m.omega / parameters.vacuum_frequency(m.order) - 1) < 1e-12
        assert m.order_certified and (m.below, m.counted) == (m.order - 1, m.order)


def test_convention_and_damping_sign():
    """Gamma in exp(+j omega t) is conj(Sader's): Im < 0; the modes then decay, Im(omega) > 0."""
    gamma = hydrodynamic_function(500.0, 965.0, 0.1, 4.6e-3)
    assert gamma.real > 0 and gamma.imag < 0
    for m in solve_strip(PAPER_BEAM, 3):
        assert m.omega.imag > 0 and m.order_certified and m.residual < 1e-13


def test_hydrodynamic_function_limits():
    """Gamma_circ -> 1 + 2 sqrt(2) (1 + i)/sqrt(Re) for Re >> 1 (K1/K0 -> 1 + 1/(2z)); the fit
    Omega(Re) at Re = 1 (tau = 0) is the ratio of the constant terms of Eq. (21)."""
    re = 1e8
    assert abs(gamma_circular(re) - (1 + 2 * math.sqrt(2) * (1 + 1j) / math.sqrt(re))) < 1e-3 / math.sqrt(re)
    assert omega_correction(1.0) == pytest.approx(0.91324 - 0.024134j, rel=1e-12)
    assert reynolds(2.0, 1000.0, 1e-3, 1e-3) == pytest.approx(1000.0 * 2.0 * 1e-6 / 4e-3)


def test_the_continued_gamma_is_the_real_one_on_the_axis_and_analytic_off_it():
    """hydrodynamic.continued: Gamma(Re omega) itself at real omega, from water to Re 1e-3; at
    complex omega its derivative along the real and the imaginary directions agree (Cauchy-Riemann),
    and it differs from Gamma(Re omega) by more than 10% at Q = 1.3 (Im omega = 0.4 Re omega)."""
    from beamgen.strip.hydrodynamic import continued

    for omega, viscosity in ((300.0, 1e-3), (3000.0, 0.1), (20.0, 1.0)):
        assert continued(omega, 1000.0, viscosity, 1e-3) == pytest.approx(
            hydrodynamic_function(omega, 1000.0, viscosity, 1e-3), rel=1e-14)
    args, h = (965.0, 0.1, 2e-3), 1e-3
    for z in (280 + 110j, 2400 + 370j):
        along = (continued(z + h, *args) - continued(z - h, *args)) / (2 * h)
        across = (continued(z + 1j * h, *args) - continued(z - 1j * h, *args)) / (2j * h)
        assert abs(along - across) <= 1e-6 * abs(along)
    z = 280 + 110j
    assert abs(continued(z, *args) / hydrodynamic_function(z.real, *args) - 1) > 0.1


@pytest.mark.parametrize("viscosity, k, frequency_bound, q_bound", [(1e-3, 1, 2e-3, 2e-3), (1e-3, 2, 5e-4, 5e-4)])
def test_full_immersion_agrees_with_sader_closed_forms(viscosity, k, frequency_bound, q_bound):
    """Full immersion in water: omega_R/omega_vac = (1 + pi rho b Gamma_r/(4 rho_beam h))^(-1/2) and
    Q = (4 rho_beam h/(pi rho b) + Gamma_r)/Gamma_i (Sader 1998, Eqs. 33, 35) hold where Q >> 1."""
    f = StripParameters(immersion=PAPER_BEAM.length, viscosity=viscosity, rho_fluid=1000.0)
    m = mode(f, k)
    T = 4 * f.rho_beam * f.thickness / (math.pi * f.rho_fluid * f.width)
    ratio = (1 + m.gamma.real / T) ** -0.5
    Q = (T + m.gamma.real) / (-m.gamma.imag)
    assert abs(m.omega.real / f.vacuum_frequency(k) / ratio - 1) < frequency_bound
    assert abs(m.quality_factor / Q - 1) < q_bound


def test_closed_forms_drift_where_q_is_small():
    """At Q = 2.6 (0.1 Pa s, mode 1) the closed forms, which neglect Gamma_i against the mass
    term, are off: frequency ratio by 5.8%, Q by 3.9% (our fixed point is the reference)."""
    f = StripParameters(immersion=PAPER_BEAM.length)
    m = mode(f, 1)
    T = 4 * f.rho_beam * f.thickness / (math.pi * f.rho_fluid * f.width)
    ratio = (1 + m.gamma.real / T) ** -0.5
    Q = (T + m.gamma.real) / (-m.gamma.imag)
    assert 0.05 < ratio / (m.omega.real / f.vacuum_frequency(1)) - 1 < 0.06
    assert 0.035 < m.quality_factor / Q - 1 < 0.045


def test_inviscid_limit_is_the_added_mass_ratio():
    """Gamma = 1 (inviscid, Re -> infinity), full immersion: omega/omega_vac =
    (1 + pi rho b/(4 rho_beam h))^(-1/2) to 1e-12."""
    f = StripParameters(immersion=PAPER_BEAM.length, rho_fluid=1000.0)
    w0 = f.vacuum_frequency(1)
    w = complex(_newton(StripModel(f), complex(0.6 * w0), 1.0 + 0j)[0])
    assert abs(w / w0 - (1 + math.pi * f.rho_fluid * f.width / (4 * f.rho_beam * f.thickness)) ** -0.5) < 1e-12


def test_frequency_falls_with_immersion():
    """Mode 1's Re(omega) decreases strictly from the dry cantilever to full immersion."""
    depths = np.linspace(0, PAPER_BEAM.length, 7)
    frequencies = [mode(StripParameters(immersion=a), 1).omega.real for a in depths]
    assert all(b < a for a, b in zip(frequencies, frequencies[1:]))


def test_root_matches_the_frequency_response():
    """Mode 2 of the paper's beam at 1/3 immersion (Q = 11.5): the tip response to a tip force on
    the real axis, Gamma evaluated at each omega, peaks within 0.3% of Re(omega), and its
    half-power width gives Q within 2%."""
    m = mode(PAPER_BEAM, 2)
    omegas = np.linspace(0.7 * m.omega.real, 1.3 * m.omega.real, 4001)
    power = np.abs(frequency_response(PAPER_BEAM, omegas)) ** 2
    peak = omegas[np.argmax(power)]
    band = omegas[power >= power.max() / 2]
    assert abs(peak / m.omega.real - 1) < 3e-3
    assert abs(peak / (band[-1] - band[0]) / m.quality_factor - 1) < 2e-2


def test_viscosity_sweep_matches_independent_solves():
    """sweep_viscosity (coarse continuation, then one batched solve) equals mode() at every
    sampled point to 1e-10 relative, full immersion in 1e-3..1 Pa s, modes 1-3."""
    from dataclasses import replace

    from beamgen.strip.track import sweep_viscosity

    beam = StripParameters(immersion=PAPER_BEAM.length, rho_fluid=1000.0)
    etas = np.geomspace(1e-3, 1.0, 40)
    track = sweep_viscosity(beam, etas, [1, 2, 3])
    for i in (7, 23, 39):
        for j, k in enumerate((1, 2, 3)):
            exact = mode(replace(beam, viscosity=float(etas[i])), k).omega
            assert abs(track[i, j] / exact - 1) < 1e-10


def test_a_batch_whose_entries_settle_at_different_steps():
    """One viscosity per point: a start already at its fixed point settles at once while the
    other, 1% off, needs more updates; each keeps its own viscosity to the end (this crashed
    with a shape mismatch once the first left the batch)."""
    from dataclasses import replace

    from beamgen.strip.model import _Batch, settle

    beam = StripParameters(immersion=PAPER_BEAM.length, rho_fluid=1000.0)
    etas = np.array([1e-3, 1e-2])
    exact = np.array([mode(replace(beam, viscosity=float(eta)), 1).omega for eta in etas])
    roots, _, settled = settle(_Batch(beam, etas), np.array([exact[0], exact[1] * 1.01]))
    assert settled.all() and np.all(np.abs(roots / exact - 1) < 1e-10)


def test_a_mode_whose_fixed_point_fails_is_found_again_by_its_search(monkeypatch):
    """A step whose fixed point fails for mode 2 at one immersion, batched, alone and in every
    substep, leaves that mode to the strip model's search (its 2nd mode by order, certified by the
    order count): every row then has its root, equal to an undisturbed track to 1e-10, and only
    that one came from the search."""
    import beamgen.strip.model as strip_module
    import beamgen.strip.track as strip_track

    depths = np.linspace(0.004, 0.012, 6)
    clean = strip_track.track(PAPER_BEAM, "immersion", depths, [1, 2]).omega
    original = strip_module.fixed_points

    def failing(model, omega, *args, **kwargs):
        starts = np.atleast_1d(omega)
        if model.parameters.immersion == depths[2] and np.any(np.abs(starts - clean[2, 1]) < 0.1 * abs(clean[2, 1])):
            raise ArithmeticError("injected failure")
        return original(model, omega, *args, **kwargs)

    monkeypatch.setattr(strip_track, "fixed_points", failing)
    monkeypatch.setattr(strip_track, "fixed_point", lambda model, omega, scale=1.0: (
        (_ for _ in ()).throw(ArithmeticError("injected")) if model.parameters.immersion == depths[2]
        and abs(omega - clean[2, 1]) < 0.1 * abs(clean[2, 1]) else strip_module.fixed_point(model, omega, scale)))
    hurt = strip_track.track(PAPER_BEAM, "immersion", depths, [1, 2])
    assert (hurt.status == "ok").all() and np.flatnonzero(hurt.searched.ravel()).tolist() == [5]
    assert np.all(np.abs(hurt.omega / clean - 1) < 1e-10)


def test_mode_shape_fully_immersed_is_the_cantilever_shape():
    """Full immersion loads the beam uniformly, so mode 1's shape is the in-vacuo cantilever's,
    phi(s) with s from the tip (clamp at s = L), to 1e-8; it vanishes at the clamp."""
    from beamgen.cantilever import eigenvalue
    from beamgen.strip.model import shape

    f = StripParameters(immersion=PAPER_BEAM.length)
    s_, u = shape(f, mode(f, 1))
    b = float(eigenvalue(1)) / f.length
    z = f.length - s_  # distance from the clamp
    sigma = (math.cosh(b * f.length) + math.cos(b * f.length)) / (math.sinh(b * f.length) + math.sin(b * f.length))
    phi = np.cosh(b * z) - np.cos(b * z) - sigma * (np.sinh(b * z) - np.sin(b * z))
    assert np.max(np.abs(u - phi / phi[0])) < 1e-8
    assert abs(u[-1]) < 1e-10


def test_mode_shape_partly_immersed_is_smooth_at_the_surface():
    """A third immersed: u and its slope are continuous through the surface (finite differences
    from both sides agree), and the shape is normalised to 1 at the tip."""
    from beamgen.strip.model import shape

    s_, u = shape(PAPER_BEAM, mode(PAPER_BEAM, 2), points=3061)
    i = int(np.argmin(np.abs(s_ - PAPER_BEAM.immersion)))
    h = s_[1] - s_[0]
    left, right = (u[i] - u[i - 1]) / h, (u[i + 1] - u[i]) / h
    assert abs(u[0] - 1) < 1e-15 and abs(left - right) < 1e-2 * abs(left)


def test_modes_continued_together_follow_their_own_paths():
    """from_vacuum advances several modes at once, each with its own step; settle iterates
    several fixed points at once, each frozen once settled. Batched, every entry ends where it
    ends alone (to 1e-14), and an entry that cannot settle (a start at NaN) is marked as such
    without disturbing the others."""
    from beamgen.strip.model import from_vacuum, settle

    model = StripModel(StripParameters(viscosity=0.5))
    together = from_vacuum(model, [1, 2, 3])
    alone = [from_vacuum(model, [k])[0] for k in (1, 2, 3)]
    for (w, h), (w1, h1) in zip(together, alone):
        assert abs(w - w1) <= 1e-14 * abs(w1) and abs(h - h1) <= 1e-14 * abs(h1)
    starts = [w * (1 + 0.01j) for w, _ in alone]
    roots, _, settled = settle(model, [starts[0], complex("nan+nanj"), starts[2]])
    assert settled.tolist() == [True, False, True] and np.isnan(roots[1])
    for start, root in zip((starts[0], starts[2]), (roots[0], roots[2])):
        single, _, ok = settle(model, [start])
        assert ok[0] and abs(root - single[0]) <= 1e-14 * abs(root)
