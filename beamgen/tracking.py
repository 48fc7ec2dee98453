"""Modes followed along one parameter: the one tracker of every model's sweep (the tank
model's, beamgen.tank.track; the paper's, beamgen.paper.continuation; the strip's,
beamgen.strip.track).

A model hands the tracker one :class:`Point` per parameter value: its corrector (Newton or a
fixed-point iteration from predictions), its disk counts (the argument principle on circles),
its own checks and, where it has one, a certified search. The rest is the same for every model:

- **Prediction.** Each mode from its own last two certified roots: a secant in
  (log parameter, log omega) where the values are positive (exact for omega proportional to a
  power of the parameter, as viscous decay rates are), else in (parameter, omega).
- **The step certificate.** The corrected root z' of a mode last certified at z passes when the
  disk centred on z' of radius 2 max(|z' - prediction|, |z' - z|, m max(|z'|, |z|)) holds exactly
  one zero of the mode's function (:func:`disk_radii`); m, how far relative to its modulus the
  step may have moved any zero, is the step's largest relative move |z'/z - 1| among its modes
  (or, where the caller knows more, :func:`parameter_move`'s bound from the parameter's change).
  Then z' is the zero nearest the prediction, and it is the mode's own if no zero moved further
  than m allows: the mode's own zero lies within m |z| of z, so within the disk. A predictor
  that lands on a neighbour leaves the mode's own zero in the disk, which counts two; so does a
  neighbour that moved into the mode's place. Without m such a neighbour gets through where
  zeros move far: in the first step of Figure 3's sweep (0.01 -> 0.0132 Pa s) Newton took the
  paper's index-4 mode at 4.178j to 4.184j, the new place of the index-4 mode that lay at
  3.166j, while its own moved to 5.52j. What m does not bound is an untracked zero that moves
  much faster than every tracked one (a fluid mode sweeping past a tracked beam mode).
- **The set.** No two modes stand on one root (within REPEATED relative), whatever index or
  order the model gives them: both are taken again (:func:`repeated`).
- **Subdivision.** A mode that fails a step is taken again from its last root in shorter steps,
  halved on each failure down to FLOOR of the grid's step and doubled after each success, up to
  0.8 of the shortest that failed.
- **Search.** A mode still failing a substep at the floor is sought there by the model's
  certified search, where it has one (the tank and paper models take the zero nearest the mode's
  last root, certified as :func:`nearest` says), and goes on from what it finds. A mode that the
  search does not find either is marked, and goes on from its last root at the next grid point.

The certificate is conditional, as every continuation's is without a proven bound on how fast
the zeros move with the parameter: a mode is the branch it was if no zero moved further than m
allows within the step. Subdividing down to the floor is what makes that plausible.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .mode import AXIS
from .roots import Box
from .table import CERTIFIED

Roots = NDArray[np.complex128]
Rows = NDArray[np.intp]

FLOOR = 1 / 64  # the shortest substep, as a fraction of the grid step it divides
REPEATED = 1e-8  # two roots closer than this times |omega| are one
GUARD = 2.0  # the step certificate's disk: this many times the distance a zero may have moved
SEARCH_GROWTH = 3  # a search's square grows fourfold this many times less one where it certifies none
NO_CONVERGENCE, UNCERTIFIED, REPEAT = "no-convergence", "uncertified", "repeated"


class Point(Protocol):
    """A model at one parameter value, as the tracker sees it. ``rows`` name the modes (columns
    of the track) that an array's entries belong to: a model whose modes carry their own
    function (the paper's index n, the strip's order k) reads them."""

    def correct(self, guess: Roots, rows: Rows) -> tuple[Roots, NDArray[np.str_]]:
        """Roots from the predictions ``guess``, and per root "" where it converged, else why
        not (NO_CONVERGENCE, or a model's own reason)."""
        ...

    def count(self, centres: Roots, radii: NDArray[np.float64], rows: Rows) -> NDArray[np.int64]:
        """Zeros of each mode's function in the disk |z - centre| < radius; -1 unresolved."""
        ...

    def check(self, roots: Roots, rows: Rows) -> NDArray[np.str_]:
        """The model's own verdict on certified roots: "ok", a mark that keeps the root (one of
        beamgen.table.CERTIFIED), or a failure (the root is left out and the step taken again)."""
        ...

    def search(self, last: Roots, reach: NDArray[np.float64], rows: Rows, taken: Roots,
               move: NDArray[np.float64]) -> tuple[Roots, NDArray[np.bool_]] | None:
        """The modes ``rows``, lost by continuation, found by a certified search near their last
        roots (within ``reach``), none on a root of ``taken``: the roots and which are certified
        the modes they were (:func:`nearest`, with each step's parameter_move ``move``). None
        where the model has no search."""
        ...

    def verification(self, roots: Roots, rows: Rows) -> Callable[[], list[float]]:
        """A task, picklable so that another process may run it, that returns each root's
        residual recomputed in high precision (the model's own, as `beamgen solve` reports it;
        NaN where it cannot be verified)."""
        ...


Predictor = Callable[[Roots, Roots, NDArray[np.float64], NDArray[np.float64], float], Roots]


def secant(last: Roots, before: Roots, at: NDArray[np.float64], at_before: NDArray[np.float64],
           value: float) -> Roots:
    """Each mode's prediction at ``value`` from its last two certified roots (``last`` at
    ``at``, ``before`` at ``at_before``): a secant in (log parameter, log omega) where the three
    values are positive, else in (parameter, omega); the last root where there is no step yet."""
    with np.errstate(all="ignore"):
        logs = (np.minimum(np.minimum(at, at_before), value) > 0) & (before != 0) & (last != 0)
        ratio = np.log(value / at) / np.log(at / at_before)
        geometric = last * (last / before) ** ratio
        linear = last + (last - before) * (value - at) / (at - at_before)
        guess = np.where(logs, geometric, linear)
    return np.where((at != at_before) & np.isfinite(guess), guess, last)


def failures(converged: NDArray[np.bool_]) -> NDArray[np.str_]:
    """A corrector's verdict (Point.correct) from which entries converged."""
    return np.where(converged, "", NO_CONVERGENCE)


def snap_to_axis(root: Roots) -> Roots:
    """Roots with |Re| <= AXIS |omega| put on the imaginary axis (purely damped by symmetry)."""
    return np.where(np.abs(root.real) <= AXIS * np.abs(root), 1j * root.imag, root)


def repeated(root: Roots) -> NDArray[np.bool_]:
    """Which entries share a root (within REPEATED relative) with another entry."""
    gap = np.abs(root[:, None] - root[None, :])
    close = gap <= REPEATED * np.abs(root)[:, None]
    np.fill_diagonal(close, False)
    return close.any(axis=1)


def parameter_move(start: NDArray[np.float64], value: float, sensitivity: float = 1.0) -> NDArray[np.float64]:
    """How far a step from ``start`` to ``value`` may move any zero, relative to its modulus,
    if no zero's log moves further than ``sensitivity`` times the parameter's:
    exp(sensitivity |log(value/start)|) - 1 for positive values (a viscous decay rate,
    proportional to the viscosity, moves exactly that far at sensitivity 1), else that times the
    parameter's relative change."""
    with np.errstate(all="ignore"):
        logs = np.expm1(sensitivity * np.abs(np.log(value / start)))
        linear = sensitivity * np.abs(value - start) / np.maximum(np.maximum(np.abs(value), np.abs(start)), 1e-300)
    return np.where((start > 0) & (value > 0), logs, linear)


def disk_radii(guess: Roots, last: Roots, root: Roots, move: ArrayLike = 0.0) -> NDArray[np.float64]:
    """The step certificate's disk radii: GUARD times the largest of the root's distances from
    its prediction and from the mode's last root, and ``move`` (:func:`parameter_move`) times
    the larger of |root| and |last|; at least 1e-6 |root|."""
    distance = np.maximum(np.abs(root - guess), np.abs(root - last))
    distance = np.maximum(distance, move * np.maximum(np.abs(root), np.abs(last)))
    return np.maximum(GUARD * distance, 1e-6 * np.abs(root))


def search_box(centre: complex, reach: float) -> Box:
    """The square of half-side ``reach`` around ``centre`` that a model's search covers."""
    return Box(centre.real - reach, centre.real + reach, centre.imag - reach, centre.imag + reach)


def nearest(zeros: Sequence[complex], last: complex, reach: float, taken: Roots, move: float = 0.0
            ) -> tuple[complex, bool]:
    """The zero of ``zeros`` (every zero within ``reach`` of ``last``, as a complete search
    gives them) nearest ``last`` and not on a root of ``taken``; NaN if none. Certified by the
    step certificate with the last root as prediction (:func:`disk_radii`, ``move`` the step's
    parameter_move), its disk inside the searched square."""
    free = [z for z in zeros if not np.any(np.abs(taken - z) <= REPEATED * abs(z))]
    if not free:
        return complex(np.nan, np.nan), False
    best = min(free, key=lambda z: abs(z - last))
    radius = float(disk_radii(np.array(last), np.array(last), np.array(best), move))
    alone = sum(abs(z - best) < radius for z in zeros) == 1
    return best, bool(alone and abs(best - last) + radius <= reach)


def search_squares(last: Roots, reach: NDArray[np.float64], rows: Rows, taken: Roots, move: NDArray[np.float64],
                   zeros_in: Callable[[int, Box], list[complex] | None]) -> tuple[Roots, NDArray[np.bool_]]:
    """Point.search for a model whose search finds every zero of a square: ``zeros_in(row,
    box)`` those of mode ``row``'s function in ``box`` (None where the count is not complete).
    Each lost mode takes the zero :func:`nearest` its last root, none taken twice."""
    roots, certified = np.full(last.size, np.nan, dtype=complex), np.zeros(last.size, dtype=bool)
    for j, row in enumerate(rows):
        box = search_box(complex(last[j]), float(reach[j]))
        zeros = zeros_in(int(row), box)
        if zeros is not None:
            roots[j], certified[j] = nearest(zeros, complex(last[j]), float(reach[j]),
                                             np.r_[taken, roots[:j][certified[:j]]], float(move[j]))
    return roots, certified


@dataclass(frozen=True)
class Tracked:
    """Modes (columns) along a parameter's values (rows)."""

    values: NDArray[np.float64]
    omega: Roots  # NaN where the status is not one of CERTIFIED
    status: NDArray[np.str_]
    searched: NDArray[np.bool_]  # the root came from the model's search, continuation having failed
    steps: int  # corrector calls, substeps included
    # with verify: (row of values, the modes, Point.verification's task) for each row with roots
    verifications: tuple[tuple[int, Rows, Callable[[], list[float]]], ...] = ()

    @property
    def certified(self) -> NDArray[np.bool_]:
        return np.isin(self.status, CERTIFIED)


class _State:
    """Each mode's last two certified roots and the values they were certified at."""

    def __init__(self, roots: Roots, value: float) -> None:
        self.last, self.before = roots.copy(), roots.copy()
        self.at, self.at_before = np.full(roots.size, value), np.full(roots.size, value)

    def advance(self, rows: Rows, roots: Roots, value: float) -> None:
        moved = rows[self.at[rows] != value]
        self.before[moved], self.at_before[moved] = self.last[moved], self.at[moved]
        self.last[rows], self.at[rows] = roots, value

    def copy(self) -> _State:
        other = _State(self.last, 0.0)
        other.before, other.at, other.at_before = self.before.copy(), self.at.copy(), self.at_before.copy()
        return other

    def restore(self, rows: Rows, saved: _State) -> None:
        for name in ("last", "before", "at", "at_before"):
            getattr(self, name)[rows] = getattr(saved, name)[rows]


class Tracker:
    """One continuation (module docstring): ``at(value)`` gives the model's Point there;
    ``floor``, the shortest substep as a fraction of a grid step; ``predictor``, :func:`secant`
    unless a test breaks it on purpose; ``verify``, each row's verification task (not run);
    ``sensitivity``, a bound on d log omega / d log parameter for every zero
    (:func:`parameter_move`; 0: none known, the step's own moves bound it)."""

    def __init__(self, at: Callable[[float], Point], floor: float = FLOOR, predictor: Predictor = secant,
                 verify: bool = False, sensitivity: float = 0.0) -> None:
        self.at, self.floor, self.predictor, self.verify = at, floor, predictor, verify
        self.sensitivity = sensitivity
        self.steps = 0
        self.found: dict[int, str] = {}  # the modes the search found at this grid point's substeps

    def _step(self, point: Point, rows: Rows, value: float, state: _State) -> tuple[Roots, NDArray[np.str_]]:
        """One corrector step of ``rows`` to ``value``: their roots and statuses (CERTIFIED ones
        certified; the state is not changed)."""
        self.steps += 1
        guess = self.predictor(state.last[rows], state.before[rows], state.at[rows], state.at_before[rows], value)
        root, why = point.correct(guess, rows)
        root = snap_to_axis(np.asarray(root, dtype=complex))
        status = np.where(why == "", UNCERTIFIED, why).astype(object)
        mine = np.flatnonzero(why == "")
        last = state.last[rows]
        if mine.size:
            # the bound, or the step's largest relative move where a mode moved further than it
            move = np.maximum(parameter_move(state.at[rows[mine]], value, self.sensitivity),
                              np.max(np.abs(root[mine] / last[mine] - 1)))
            counted = point.count(root[mine], disk_radii(guess[mine], last[mine], root[mine], move), rows[mine])
            mine = mine[counted == 1]
        if mine.size:
            status[mine] = point.check(root[mine], rows[mine])
        kept = np.isin(status, CERTIFIED)  # two certified modes on one root: neither stands
        status[kept] = np.where(repeated(root[kept]), REPEAT, status[kept])
        return root, status.astype(str)

    def _reach(self, rows: Rows, start: float, value: float, point: Point, state: _State,
               marks: dict[int, str]) -> None:
        """Take ``rows`` (certified at ``start``) to ``value`` together in substeps (in log
        parameter where both ends are positive): a substep stands when every row passes it;
        else it is halved, and at the floor the rows that still fail are left behind. A success
        doubles the next substep, up to 0.8 of the shortest that failed. The rows that reach
        ``value`` have their roots in ``state``, and their status there in ``marks`` (a row left
        behind keeps the status it had at ``value``)."""
        logs = min(start, value) > 0
        x, x1 = (math.log(start), math.log(value)) if logs else (start, value)
        shortest = self.floor * abs(x1 - x)
        close = 1e-9 * abs(x1 - x)  # a substep ending this near the end is the end
        length, failed = (x1 - x) / 2, math.inf  # failed: the shortest substep that failed
        going = np.asarray(rows, dtype=np.intp)
        while going.size:
            t = x1 if (x + length - x1) * (x1 - x) >= -close * abs(x1 - x) else x + length
            here = value if t == x1 else (math.exp(t) if logs else t)
            at = point if t == x1 else self.at(here)
            root, status = self._step(at, going, here, state)
            good = np.isin(status, CERTIFIED)
            if not good.all() and abs(length) / 2 >= shortest:
                failed, length = min(failed, abs(length)), length / 2
                continue
            state.advance(going[good], root[good], here)
            if not good.all():  # at the floor: the model's search, for the rows that fail
                kept = np.setdiff1d(np.flatnonzero(state.at == here), going[~good])
                found = self._search(at, state, going[~good], here, kept)
                self.found.update(found)
                status[~good] = [found.get(int(r), m) for r, m in zip(going[~good], status[~good])]
                good = np.isin(status, CERTIFIED) & (state.at[going] == here)
            if t == x1:
                marks.update({int(r): str(m) for r, m in zip(going, status)})
            if t == x1 or not good.any():
                break
            # doubled after a success, but kept below the shortest substep that failed
            going, x = going[good], t
            length = math.copysign(min(2 * abs(length), max(abs(length), 0.8 * failed)), length)

    def track(self, values: ArrayLike, roots: ArrayLike) -> Tracked:
        """``roots`` (the modes at ``values[0]``, distinct) followed along ``values``."""
        values = np.asarray(values, dtype=float)
        roots = np.asarray(roots, dtype=complex)
        if repeated(roots).any():
            pair = np.flatnonzero(repeated(roots))[:2] + 1
            raise ArithmeticError(f"modes {pair[0]} and {pair[1]} start on one root")
        omega = np.full((values.size, roots.size), np.nan, dtype=complex)
        status = np.full(omega.shape, UNCERTIFIED, dtype=object)
        searched = np.zeros(omega.shape, dtype=bool)
        tasks: list[tuple[int, Rows, Callable[[], list[float]]]] = []
        state = _State(roots, float(values[0]))
        every = np.arange(roots.size, dtype=np.intp)
        for i, value in enumerate(float(v) for v in values):
            point, saved = self.at(value), state.copy()
            root, first = self._step(point, every, value, state)
            good = np.isin(first, CERTIFIED)
            state.advance(every[good], root[good], value)
            marks = {int(r): str(m) for r, m in zip(every, first)}
            self.found = {}
            for start in np.unique(state.at[~good]):
                if start != value:
                    self._reach(every[~good & (state.at == start)], float(start), value, point, state, marks)
            # the set at this point: each mode on a root of its own, else both are taken again
            standing = (state.at == value) & (good | (i > 0))  # at the first value, every mode is there
            clash = standing & repeated(np.where(standing, state.last, np.nan))
            state.restore(every[clash], saved)
            marks.update({int(r): REPEAT for r in every[clash]})
            standing &= ~clash
            searched[i] = [r in self.found and standing[r] for r in range(every.size)]
            lost = every[~standing]
            if lost.size:
                found = self._search(point, state, lost, value, every[standing])
                marks.update(found)
                for r, mark in found.items():
                    standing[r] = searched[i, r] = mark in CERTIFIED
            status[i] = [m if standing[r] or m not in CERTIFIED else UNCERTIFIED for r, m in sorted(marks.items())]
            omega[i, standing] = state.last[standing]
            if self.verify and standing.any():
                tasks.append((i, every[standing], point.verification(state.last[standing], every[standing])))
        return Tracked(values, omega, status.astype(str), searched, self.steps, tuple(tasks))

    def _search(self, point: Point, state: _State, lost: Rows, value: float, kept: Rows) -> dict[int, str]:
        """The model's certified search for the ``lost`` modes at ``value``, near their last
        roots: within 2 (1 + GUARD) times the largest of their last move, their predicted one and
        the step's bound (parameter_move), then four times wider where that certifies none
        (SEARCH_GROWTH). The status of each mode it found (its root now in ``state`` where that
        is certified)."""
        last = state.last[lost]
        guess = self.predictor(last, state.before[lost], state.at[lost], state.at_before[lost], value)
        bound = parameter_move(state.at[lost], value, self.sensitivity)
        move = np.maximum(np.maximum(np.abs(guess - last), np.abs(last - state.before[lost])), bound * np.abs(last))
        reach = 2 * (1 + GUARD) * np.maximum(np.where(np.isfinite(move), move, 0.0), 1e-3 * np.abs(last))
        taken = state.last[kept]
        marks: dict[int, str] = {}
        for _ in range(SEARCH_GROWTH):  # squares four times wider where none is certified
            result = point.search(last, reach, lost, taken, bound)
            if result is None:
                break
            root, certified = result
            root = snap_to_axis(np.asarray(root, dtype=complex))
            good = np.asarray(certified, dtype=bool) & np.isfinite(root) & ~repeated(np.r_[taken, root])[taken.size:]
            found = lost[good]
            checked = point.check(root[good], found) if found.size else np.array([], dtype=str)
            standing = np.isin(checked, CERTIFIED)
            state.advance(found[standing], root[good][standing], value)
            marks.update({int(r): str(m) for r, m in zip(found, checked)})
            taken = np.r_[taken, root[good][standing]]
            rest = ~good
            if not rest.any():
                break
            last, reach, lost, bound = last[rest], 4 * reach[rest], lost[rest], bound[rest]
        return marks


def with_mirrors(zeros: Sequence[complex], box: Box) -> list[complex]:
    """``zeros`` (a search's modes, Re omega >= 0) with their mirror images -conj(omega) that lie
    in ``box``: the zeros of a function with f(-conj(omega)) = conj(f(omega)) there."""
    mirrors = [-z.conjugate() for z in zeros if abs(z.real) > AXIS * abs(z) and box.contains(-z.conjugate())]
    return list(zeros) + mirrors
