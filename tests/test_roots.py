"""The certified root finder on functions with known roots and multiplicities."""

from __future__ import annotations

import numpy as np
import pytest

from beamgen.roots import (
    Box,
    ContourError,
    batched_newton,
    circle_counts,
    find_roots,
    moved_zeros,
    winding_number,
    winding_numbers,
)


class Polynomial:
    """prod (z - r_k): log f and f'/f in closed form."""

    def __init__(self, roots):
        self.roots = np.asarray(roots, dtype=complex)

    def log_f(self, z):
        return np.sum(np.log(np.asarray(z)[..., None] - self.roots), axis=-1)

    def dlog_f(self, z):
        return np.sum(1.0 / (np.asarray(z)[..., None] - self.roots), axis=-1)


class Exponential:
    """exp(z) - 1 has the simple zeros 2 pi j k; log f computed stably enough for |z| < 40."""

    def log_f(self, z):
        return np.log(np.expm1(np.asarray(z, dtype=complex)))

    def dlog_f(self, z):
        z = np.asarray(z, dtype=complex)
        return np.exp(z) / np.expm1(z)


def test_simple_roots_are_found_and_counted():
    roots = [1 + 1j, 2 + 0.5j, -0.3 + 2j, 1.001 + 1j, 5 + 5j]
    result = find_roots(Polynomial(roots), Box(-1, 3, 0.1, 3))
    assert result.counted == 4 and result.found == 4 and not result.unresolved
    for r in roots[:4]:
        assert min(abs(np.array(result.roots) - r)) < 1e-12


def test_a_pair_of_zeros_that_one_step_hides_is_recounted():
    """Two zeros 0.01 inside a long edge, between two of its first samples: the phase turns
    by about 2 pi over that step and the first count says 2 of the 3. The zeros found
    outnumber it, and the recount from denser samples makes the certificate whole."""
    f, box = Polynomial([10.2j, 10.9j, 30j]), Box(-0.01, 1.0, 0.0, 48.0)
    assert winding_number(f, box.vertices()).count == 2  # the miss that the recount repairs
    result = find_roots(f, box)
    assert result.counted == result.found == 3
    assert np.allclose(sorted(result.roots, key=lambda z: z.imag), [10.2j, 10.9j, 30j], rtol=0, atol=1e-12)


def test_multiplicity_is_counted():
    """A double zero counts twice; it is reported unresolved, never as one simple root."""
    f = Polynomial([1 + 1j, 1 + 1j, 3 + 3j])
    assert winding_number(f, Box(0, 2, 0, 2).vertices()).count == 2
    result = find_roots(f, Box(0, 2, 0, 2))
    assert result.counted == 2 and result.found < 2 and result.unresolved


def test_transcendental_zeros():
    result = find_roots(Exponential(), Box(-1.1, 1.3, 0.5, 30))
    expected = 2j * np.pi * np.arange(1, 5)
    assert result.counted == 4 == result.found
    assert np.allclose(sorted(result.roots, key=lambda z: z.imag), expected, rtol=0, atol=1e-12)


def test_moments_locate_a_few_zeros_and_polishing_from_them_saves_evaluations():
    """The power sums' polynomial puts its roots near the zeros; polished from it, a region with
    four zeros needs no quadrisection and far fewer evaluations, with the same roots."""
    roots = [1 + 1j, 2 + 0.5j, -0.3 + 2j, 1.2 + 1.3j]
    box = Box(-1, 3, 0.1, 3)
    estimates = winding_number(Polynomial(roots), box.vertices()).zeros()
    assert max(min(abs(estimates - r)) for r in roots) < 0.05 * box.size  # good enough to start Newton
    plain, polished = find_roots(Polynomial(roots), box), find_roots(Polynomial(roots), box, polish=4)
    assert polished.counted == polished.found == plain.found == 4
    assert np.allclose(sorted(polished.roots, key=abs), sorted(plain.roots, key=abs), rtol=0, atol=1e-12)
    assert polished.evaluations < plain.evaluations / 2


def test_power_sums_by_parts_hold_a_zero_near_the_edge_where_the_trapezoidal_rule_does_not():
    """One zero 2% of the side from the bottom edge of a wide box, on the count's own sparse
    path: the mean from log f by parts (roots.power_sum, Hermite-corrected) lies within 1e-3 of
    the side of it, where the trapezoidal rule on (z - c) f'/f (the estimate before) lies 0.5%
    or more off; on two zeros' path (26 points) the second power sum is within 1e-3 of
    sum (z_i - c)^2, where the trapezoidal rule is 1e-2 or more off."""
    from beamgen.roots import power_sum

    box = Box(0.0, 10.0, 0.0, 6.0)
    zero = 6.3 + 0.2j
    winding = winding_number(Polynomial([zero]), box.vertices(), per_edge=6)
    assert winding.count == 1
    assert abs(winding.mean_zero - zero) < 1e-3 * box.size
    z, path = winding.points - 5.0, winding.points
    zf = z * winding.dlogs
    trapezoid = 5.0 + 0.5 * np.sum((zf[1:] + zf[:-1]) * np.diff(path)) / (2j * np.pi)
    assert abs(trapezoid - zero) > 5e-3 * box.size
    pair = [2.0 + 3.0j, 7.5 + 1.0j]
    two = winding_number(Polynomial(pair), box.vertices(), per_edge=6)
    centre = 4.0 + 2.0j
    exact = sum((r - centre) ** 2 for r in pair)
    assert abs(power_sum(two.points, two.logs, two.dlogs, centre, 2) - exact) < 1e-3 * abs(exact)
    g = (two.points - centre) ** 2 * two.dlogs
    trapezoid = 0.5 * np.sum((g[1:] + g[:-1]) * np.diff(two.points)) / (2j * np.pi)
    assert abs(trapezoid - exact) > 1e-2 * abs(exact)


def test_a_double_zero_is_not_taken_for_two_when_polishing():
    """Both Newton runs land on the one double zero: not distinct, so the region is split and
    finally reported unresolved, as without polishing."""
    result = find_roots(Polynomial([1 + 1j, 1 + 1j]), Box(0, 2, 0, 2), polish=4)
    assert result.counted == 2 and result.found < 2 and result.unresolved


def test_zero_on_the_contour_is_refused():
    with pytest.raises(ContourError):
        winding_number(Polynomial([1.0 + 0j]), Box(0, 1, -1, 1).vertices())


def test_a_zero_on_an_edge_stops_the_refinement_early():
    """A zero on an edge to float precision, never hit by a sample: the refinement closes in
    on it until a step is SHORTEST_STEP of the perimeter. Without that stop it added a point
    per round towards max_points (the paper model's --contour 0:60:2:60 took minutes)."""
    f = Polynomial([1e-20 + 1j / 3])  # 1e-20 off the edge: never a sample, f finite on it
    calls = []
    refused = winding_numbers(lambda z, rows: (calls.append(z.size), (f.log_f(z), f.dlog_f(z)))[1],
                              [Box(0, 1, -1, 1).vertices()])[0]
    assert isinstance(refused, ContourError) and sum(calls) < 1000 and len(calls) < 60


def test_circle_counts_match_the_known_zeros():
    """Batched disk counts of a polynomial with a double zero and a cluster, each circle with
    its own function (a second polynomial on odd rows), against counting by hand."""
    even = Polynomial([0, 0, 1 + 1j, 1.0001 + 1j, 3j])
    odd = Polynomial([2, -2])

    def pick(method):
        def call(z, rows):
            out = np.empty(z.shape, dtype=complex)
            out[rows % 2 == 0] = getattr(even, method)(z[rows % 2 == 0])
            out[rows % 2 == 1] = getattr(odd, method)(z[rows % 2 == 1])
            return out
        return call

    centres = np.array([0.1, 0, 1 + 1j, 1 + 1j, 1j, 2.5, 0.5, 0.5j], dtype=complex)
    radii = np.array([0.5, 1.0, 1e-3, 3.0, 1.2, 0.9, 0.6, 1.0])
    expected = [2, 0, 2, 1, 4, 1, 2, 0]
    counts = circle_counts(pick("log_f"), pick("dlog_f"), centres, radii)
    assert counts.tolist() == expected


def test_circle_counts_refuse_a_zero_on_the_circle():
    """A zero on the boundary cannot be resolved: -1, never a count."""
    f = Polynomial([1.0])
    counts = circle_counts(lambda z, rows: f.log_f(z), lambda z, rows: f.dlog_f(z),
                           np.array([0j]), np.array([1.0]))
    assert counts.tolist() == [-1]


def test_batched_winding_numbers_track_each_polygon_alone():
    """winding_numbers over polygons with a function of their own each (f_k with k zeros
    near the polygon k, refined where they crowd the boundary) gives, row by row, the count
    and the evaluations of winding_number on that polygon alone; a zero on a polygon is that
    polygon's ContourError only."""
    from beamgen.roots import winding_numbers

    functions = [Polynomial([0.5 + 0.5j + 0.3 * k + 0.49j * (i % 2) for i in range(k)] + [5j]) for k in range(6)]
    polygons = [Box(0.3 * k, 0.3 * k + 1, 0, 1).vertices() for k in range(6)]
    functions.append(Polynomial([1.0 + 0j]))
    polygons.append(Box(0, 1, -1, 1).vertices())

    def evaluate(z, rows):
        out = [np.empty(z.shape, complex), np.empty(z.shape, complex)]
        for k in set(rows.tolist()):
            at = rows == k
            out[0][at], out[1][at] = functions[k].log_f(z[at]), functions[k].dlog_f(z[at])
        return out[0], out[1]

    results = winding_numbers(evaluate, polygons)
    for k, (f, vertices, result) in enumerate(zip(functions[:-1], polygons, results)):
        alone = winding_number(f, vertices)
        assert result.count == alone.count == k and result.evaluations == alone.evaluations
        assert np.array_equal(result.points, alone.points)
    assert isinstance(results[-1], ContourError)


def test_newton_stops_where_its_steps_reach_the_noise():
    """f = z - z0 + delta with a random delta of 1e-12 |z0| at every evaluation (f known to 12
    digits): the steps fall to about 1e-12 and then wander. Each entry stops within a few
    iterations of that, not at the limit of 40, and converges to its zero to the noise level."""
    zeros = np.array([1.0 + 2.0j, -3.0 + 0.5j, 10.0j])
    rng = np.random.default_rng(1)
    calls = []

    def noisy(z, rows):
        calls.append(z.size)
        delta = 1e-12 * np.abs(zeros[rows]) * (rng.standard_normal(z.size) + 1j * rng.standard_normal(z.size))
        return 1 / (z - zeros[rows] + delta)

    roots, converged = batched_newton(noisy, zeros + 0.1, 1e-14, 1e-8, 40)
    assert converged.all() and np.all(np.abs(roots - zeros) < 1e-10 * np.abs(zeros))
    assert len(calls) <= 8


def test_newton_with_its_forecast_saves_the_last_step_and_not_where_the_steps_are_far():
    """exp(z) - exp(z0) has a simple zero at z0: Newton from 0.01 off converges quadratically, and
    the forecast s^3/s_prev^2 stops it a step earlier at the same root to 1e-14. From 0.5 off
    the first step is beyond FORECAST_FROM, so its ratio to the second forecasts nothing."""
    zero = 1.0 + 2.0j
    calls = {True: [], False: []}

    def run(start: complex, forecast: bool):
        def dlog(z, rows):
            calls[forecast].append(z.size)
            return np.exp(z) / (np.exp(z) - np.exp(zero))
        return batched_newton(dlog, np.array([start]), 1e-14, 1e-8, 40, forecast=forecast)

    plain, quick = run(zero + 0.01, False), run(zero + 0.01, True)
    assert plain[1][0] and quick[1][0] and abs(quick[0][0] - zero) < 1e-14 * abs(zero)
    assert len(calls[True]) == len(calls[False]) - 1
    calls = {True: [], False: []}
    slow = batched_newton(lambda z, rows: (calls[True].append(1), np.exp(z) / (np.exp(z) - np.exp(zero)))[1],
                          np.array([zero + 0.5]), 1e-14, 1e-8, 40, forecast=True)
    assert slow[1][0] and abs(slow[0][0] - zero) < 1e-14 * abs(zero) and len(calls[True]) >= 4


def test_moved_zeros_know_the_distance_moved_to_their_share():
    """From 0.1 off a simple zero, the distance moved is the true one to the share asked for,
    and a share of 0 runs Newton to 1e-13."""
    zero = 1.0 + 2.0j
    dlog = lambda z, rows: np.exp(z) / (np.exp(z) - np.exp(zero))  # noqa: E731
    start = np.array([zero * (1 + 1e-1)])  # the first step alone is 5% short
    for share in (1e-2, 0.0):
        moved, ok = moved_zeros(dlog, start, share)
        assert ok[0] and abs(abs(moved[0] - start[0]) / abs(zero - start[0]) - 1) <= max(share, 1e-9)


def test_newton_runs_on_at_a_double_zero():
    """At a double zero Newton's steps halve each time: that is convergence, not noise, and
    the entry runs until its step is below the tolerance."""
    roots, converged = batched_newton(lambda z, rows: 2 / (z - 1), np.array([1.5 + 0.5j]), 1e-14, 1e-8, 80)
    assert converged[0] and abs(roots[0] - 1) < 1e-13



class Chirp(Polynomial):
    """exp(a z^2) prod (z - r_k): the phase turns ever faster along the real axis, as the
    tank model's D does with exp(q H), and a few zeros inside."""

    def __init__(self, a, roots):
        super().__init__(roots)
        self.a = a

    def log_f(self, z):
        return self.a * np.asarray(z) ** 2 + super().log_f(z)

    def dlog_f(self, z):
        return 2 * self.a * np.asarray(z) + super().dlog_f(z)


def test_a_step_is_cut_into_the_pieces_its_samples_ask_for(monkeypatch):
    """A fast-turning phase (Chirp, 300 j z^2 over the unit square) beside a zero cluster:
    cutting each unresolved step into the pieces its own samples ask for gives the counts of
    plain bisection (MAX_PIECES = 2) in at most half its rounds of evaluation, with no more
    points, and every step of the final path passes the resolution test."""
    import beamgen.roots as roots

    functions = [Chirp(300j, [0.5 + 0.5j, 0.2 + 0.8j, 0.7 + 0.1j]), Polynomial([0.5 + 0.5j, 0.52 + 0.5j, 3 + 3j])]
    polygons = [Box(0, 1, 0, 1).vertices(), Box(0.4, 0.6, 0.4, 0.6).vertices()]

    def run():
        rounds = []

        def evaluate(z, rows):
            rounds.append(z.size)
            out = [np.empty(z.shape, complex), np.empty(z.shape, complex)]
            for k in (0, 1):
                at = rows == k
                out[0][at], out[1][at] = functions[k].log_f(z[at]), functions[k].dlog_f(z[at])
            return out[0], out[1]

        return winding_numbers(evaluate, polygons), rounds

    cut, cut_rounds = run()
    monkeypatch.setattr(roots, "MAX_PIECES", 2)
    halved, halved_rounds = run()
    assert [w.count for w in cut] == [w.count for w in halved] == [3, 2]
    assert 2 * len(cut_rounds) <= len(halved_rounds) and sum(cut_rounds) <= sum(halved_rounds)
    for f, w in zip(functions, cut):
        _, bad = roots._phase_steps(np.diff(w.points), f.log_f(w.points), f.dlog_f(w.points))
        assert not bad.any()
