"""The one tracker of every model's sweep (beamgen.tracking), on a function whose zeros are
known exactly, j p a_k for a parameter p: each guarantee kept, and each broken on purpose to
see the certificate notice it (a step too long, a predictor that jumps to the neighbour, a
corrector that puts two modes on one root, two modes started on one root, a lost mode)."""

from __future__ import annotations

from functools import partial

import numpy as np
import pytest

from beamgen import tracking
from beamgen.tracking import Tracker, nearest, search_box, secant

RATES = np.array([1.0, 1.3, 3.0])  # zeros j p a_k: like viscous decay rates, the first two close


def zeros(p: float) -> np.ndarray:
    return 1j * p * RATES


class Exact:
    """f(z; p) = prod_k (z - j p a_k) at one p, as a tracking.Point. ``broken``: a corrector
    that sends every mode to mode 2's zero; ``lose``: a value where mode 1's corrector fails;
    ``searches``: whether the model has a search; ``blind``: disk counts that always say 1."""

    def __init__(self, p: float, broken: bool = False, lose: float | None = None, searches: bool = True,
                 blind: bool = False) -> None:
        self.p, self.broken, self.lose, self.searches, self.blind = p, broken, lose, searches, blind

    def correct(self, guess, rows):
        z = np.array(guess, dtype=complex)
        with np.errstate(all="ignore"):
            for _ in range(60):
                d = np.sum(1 / (z[:, None] - zeros(self.p)[None, :]), axis=1)
                z = z - np.where(np.isfinite(d) & (d != 0), 1 / d, 0)
        why = np.full(z.size, "", dtype=object)
        if self.broken:
            z = np.full(z.size, zeros(self.p)[1])
        if self.lose == self.p:
            why[rows == 0] = tracking.NO_CONVERGENCE
        return z, why.astype(str)

    def count(self, centres, radii, rows):
        if self.blind:
            return np.ones(centres.size, dtype=int)
        return np.array([np.sum(np.abs(zeros(self.p) - c) < r) for c, r in zip(centres, radii)])

    def check(self, roots, rows):
        return np.full(roots.size, "ok")

    def search(self, last, reach, rows, taken, move):
        if not self.searches:
            return None
        found = [nearest([z for z in zeros(self.p) if search_box(complex(c), r).contains(z)], complex(c), r, taken, m)
                 for c, r, m in zip(last, reach, move)]
        return np.array([z for z, _ in found]), np.array([ok for _, ok in found])

    def verification(self, roots, rows):
        return partial(list, np.zeros(roots.size))


VALUES = np.geomspace(1.0, 10.0, 6)


def exact_track(values, modes):
    return np.array([zeros(p)[modes] for p in values])


def assert_ok_rows_exact(result, modes):
    """Whatever the tracker could not certify, every row it marks ok holds the mode's own zero."""
    ok = result.status == "ok"
    assert np.allclose(result.omega[ok], exact_track(result.values, modes)[ok], rtol=1e-12)


def test_the_tracked_modes_are_the_exact_zeros_at_every_point():
    result = Tracker(Exact).track(VALUES, zeros(1.0))
    assert (result.status == "ok").all() and not result.searched.any()
    assert np.allclose(result.omega, exact_track(VALUES, [0, 1, 2]), rtol=1e-12)


def test_a_step_too_long_to_certify_is_subdivided():
    """One step from p = 1 to 10 moves the two close zeros nine times their gap: the step is
    cut into substeps until each certifies, and lands on the exact zeros. With no room to
    subdivide (floor 1) and no search, the step stays uncertified and its roots are left out."""
    long = Tracker(Exact).track([1.0, 10.0], zeros(1.0)[:2])
    assert (long.status == "ok").all() and long.steps > 4
    assert np.allclose(long.omega[-1], zeros(10.0)[:2], rtol=1e-12)
    stuck = Tracker(partial(Exact, searches=False), floor=1.0).track([1.0, 10.0], zeros(1.0)[:2])
    assert stuck.status[1].tolist() == ["uncertified", "uncertified"] and np.isnan(stuck.omega[1]).all()


def jumping(last, before, at, at_before, value):
    """The secant, except that mode 1's prediction is its neighbour's exact zero."""
    guess = secant(last, before, at, at_before, value)
    guess[0] = zeros(value)[1] if guess.size > 1 else zeros(value)[1]
    return guess


def test_a_predictor_that_jumps_to_the_neighbour_is_caught():
    """Mode 1 predicted onto mode 2's zero: whether mode 2 is tracked (two modes on one root) or
    not (the step's disk holds mode 1's own zero too), mode 1 never stands there. Without a
    search it is left out from the second point on, and no row marked ok is wrong; with one it
    is found again, exact."""
    for modes in ([0, 1], [0]):
        blind = Tracker(partial(Exact, searches=False), predictor=jumping).track(VALUES, zeros(1.0)[modes])
        assert (blind.status[1:, 0] != "ok").all() and np.isnan(blind.omega[1:, 0]).all()
        assert_ok_rows_exact(blind, modes)
        found = Tracker(Exact, predictor=jumping).track(VALUES, zeros(1.0)[modes])
        assert (found.status == "ok").all() and found.searched[1:, 0].all()
        assert np.allclose(found.omega, exact_track(VALUES, modes), rtol=1e-12)


def test_two_modes_never_stand_on_one_root():
    """A corrector that puts every mode on mode 2's zero: the disks of modes 1 and 3 hold their
    own zeros too, and they never stand (nor does mode 2 where their moves widen its disk); with
    the disk counts blinded as well, the three stand on one root, and none of them does. No row
    marked ok holds another mode's zero, and the search gives each its own zero back."""
    for blind in (False, True):
        hurt = Tracker(partial(Exact, broken=True, blind=blind, searches=False)).track(VALUES, zeros(1.0))
        for i in range(VALUES.size):
            ok = hurt.omega[i][hurt.status[i] == "ok"]
            assert ok.size == np.unique(np.round(ok, 9)).size
        assert (hurt.status[1:, [0, 2]] != "ok").all()
        assert_ok_rows_exact(hurt, [0, 1, 2])
        if blind:
            assert (hurt.status[1:, 1] == "repeated").all()
        found = Tracker(partial(Exact, broken=True, blind=blind)).track(VALUES, zeros(1.0))
        assert (found.status == "ok").all() and np.allclose(found.omega, exact_track(VALUES, [0, 1, 2]), rtol=1e-12)


def test_two_modes_started_on_one_root_are_refused():
    with pytest.raises(ArithmeticError, match="modes 1 and 2 start on one root"):
        Tracker(Exact).track(VALUES, zeros(1.0)[[0, 0, 2]])


def test_a_lost_mode_is_found_again_by_the_search():
    """Mode 1's corrector fails at one point, in every substep: the search finds it there."""
    result = Tracker(partial(Exact, lose=VALUES[3])).track(VALUES, zeros(1.0))
    assert (result.status == "ok").all() and result.searched[3].tolist() == [True, False, False]
    assert np.allclose(result.omega, exact_track(VALUES, [0, 1, 2]), rtol=1e-12)
    blind = Tracker(partial(Exact, lose=VALUES[3], searches=False)).track(VALUES, zeros(1.0))
    assert blind.status[3].tolist() == ["no-convergence", "ok", "ok"] and (blind.status[4:] == "ok").all()


def test_nearest_certifies_only_a_lone_zero_inside_its_square():
    taken = np.array([], dtype=complex)
    assert nearest([1.0, 5.0], 1.1, 1.0, taken) == (1.0, True)
    assert nearest([1.0, 0.85], 1.1, 1.0, taken)[1] is False  # another zero within twice its move
    assert nearest([1.0], 1.6, 1.0, taken)[1] is False  # its disk leaves the square
    assert nearest([1.0, 3.0], 1.1, 5.0, np.array([1.0]))[0] == 3.0  # a taken root is skipped


def test_every_model_tracks_with_the_one_tracker():
    """The tank, paper and strip tracks are the core's Tracker on their own Points."""
    from beamgen.paper import continuation
    from beamgen.strip import track as strip_track
    from beamgen.tank import track as tank_track

    for module in (tank_track, continuation, strip_track):
        assert module.Tracker is Tracker


def test_a_parameter_bound_on_the_moves_widens_the_disks():
    """With the bound that no zero's log moves faster than the parameter's (exact here, the
    zeros being proportional to p), a long step is cut at least as finely as by the modes' own
    moves, and lands on the same exact zeros."""
    own = Tracker(Exact).track([1.0, 10.0], zeros(1.0)[:2])
    bound = Tracker(Exact, sensitivity=1.0).track([1.0, 10.0], zeros(1.0)[:2])
    assert (own.status == "ok").all() and (bound.status == "ok").all() and bound.steps >= own.steps
    assert np.allclose(bound.omega, own.omega, rtol=1e-12)
    assert tracking.parameter_move(np.array([1.0]), np.e, 1.0) == pytest.approx(np.e - 1)
