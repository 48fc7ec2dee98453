"""Certified complex roots of an entire function given by its logarithm.

The function is seen through two vectorised callables: ``log_f(z)`` (log f, any branch of
the imaginary part) and ``dlog_f(z)`` (f'/f). The number of zeros inside a polygon is its
winding number, obtained by tracking arg f along the boundary: consecutive samples must
agree with the trapezoidal integral of f'/f between them (to 0.3 rad in phase and modulus),
or the interval is cut into pieces. Regions holding one zero are polished by Newton steps
z <- z - f/f'; regions holding more are quadrisected. The count is the certificate: a
search succeeds only when every counted zero has been found.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Protocol

import mpmath
import numpy as np
from numpy.typing import ArrayLike, NDArray

Array = NDArray[np.complex128]


class LogAnalytic(Protocol):
    """An entire function of omega seen through its logarithm and log-derivative."""

    def log_f(self, z: Array) -> Array: ...

    def dlog_f(self, z: Array) -> Array: ...


@dataclass(frozen=True)
class Characteristic:
    """A family f(omega; p) of analytic functions of omega, p a model's own parameter (the
    tank's index n, the strip's frozen Gamma), seen through ``log(omega, p)`` = log f and
    ``dlog(omega, p)`` = f'/f, vectorised over broadcast(omega, p); ``log_and_dlog`` computes
    both at once where that shares work. ``at(p)`` is one member, for the root finders."""

    log: Callable[[ArrayLike, Any], Array]
    dlog: Callable[[ArrayLike, Any], Array]
    both: Callable[[ArrayLike, Any], tuple[Array, Array]] | None = None

    def log_and_dlog(self, omega: ArrayLike, p: Any) -> tuple[Array, Array]:
        return self.both(omega, p) if self.both is not None else (self.log(omega, p), self.dlog(omega, p))

    def at(self, p: Any) -> Member:
        return Member(self, p)


@dataclass(frozen=True)
class Member:
    """f(.; p) of a Characteristic at one p: a LogAnalytic."""

    family: Characteristic
    p: Any

    def log_f(self, z: ArrayLike) -> Array:
        return self.family.log(z, self.p)

    def dlog_f(self, z: ArrayLike) -> Array:
        return self.family.dlog(z, self.p)

    def log_and_dlog(self, z: ArrayLike) -> tuple[Array, Array]:
        return self.family.log_and_dlog(z, self.p)


def log_and_dlog(function: LogAnalytic, z: Array) -> tuple[Array, Array]:
    """log f and f'/f at z, in one call where ``function`` offers ``log_and_dlog`` (sharing
    the work of the two)."""
    both = getattr(function, "log_and_dlog", None)
    return both(z) if both is not None else (function.log_f(z), function.dlog_f(z))


class ContourError(RuntimeError):
    """The boundary could not be resolved (a zero lies on or too near it)."""


@dataclass(frozen=True)
class Box:
    """The closed rectangle [x0, x1] x [y0, y1] of the complex plane."""

    x0: float
    x1: float
    y0: float
    y1: float

    def vertices(self) -> list[complex]:
        return [complex(self.x0, self.y0), complex(self.x1, self.y0), complex(self.x1, self.y1),
                complex(self.x0, self.y1)]

    def contains(self, z, slack: float = 0.0):
        """Whether z (a number or an array, entry by entry) lies in the box widened by ``slack``."""
        z = np.asarray(z)
        inside = (self.x0 - slack <= z.real) & (z.real <= self.x1 + slack) & (self.y0 - slack <= z.imag) & (
            z.imag <= self.y1 + slack)
        return bool(inside) if inside.ndim == 0 else inside

    @property
    def size(self) -> float:
        return max(self.x1 - self.x0, self.y1 - self.y0)

    @property
    def reach(self) -> float:
        """The largest |z| in the box (at a corner)."""
        return max(abs(v) for v in self.vertices())

    def split(self) -> list[Box]:
        # Off-centre cuts, so that symmetric roots (on the imaginary axis) are not cut through.
        xm = self.x0 + 0.5123 * (self.x1 - self.x0)
        ym = self.y0 + 0.4871 * (self.y1 - self.y0)
        return [Box(self.x0, xm, self.y0, ym), Box(xm, self.x1, self.y0, ym),
                Box(self.x0, xm, ym, self.y1), Box(xm, self.x1, ym, self.y1)]


def power_sum(points: Array, logs: Array, dlogs: Array, centre: complex, k: int) -> complex:
    """(1/2 pi j) contour integral of (z - centre)^k f'/f dz over the closed sampled path:
    the sum of (z_i - centre)^k over the zeros inside (less the poles'). By parts, g = (z - c)^k:
    it is g(start) (L_end - L_start)/(2 pi j) - (1/2 pi j) contour integral of g'(z) L(z) dz,
    L = log f continuous along the path (``logs``, unwrapped). Each step's integral of
    h = g' L is the trapezoidal rule with its Hermite end correction, dz^2/12 (h'(a) - h'(b)),
    h' = g'' L + g' f'/f: fourth order in the step. Near a zero L varies like log(z - z_0),
    smoother than f'/f's 1/(z - z_0). In the cube tank in water, beam mode 2's box (its count's
    33 points, the plate at 6 x 2 functions, n = m = 150) gets its mean within 1.8 rad/s of the
    mode, where the trapezoidal rule on (z - c) f'/f put it 99 off; beam mode 1's within 0.03
    where that put it 11 off."""
    z, step = points - centre, np.diff(points)
    L = logs - logs[0]
    g1 = k * z ** (k - 1)
    g2 = k * (k - 1) * z ** (k - 2) if k > 1 else np.zeros_like(z)
    h, dh = g1 * L, g2 * L + g1 * dlogs
    integral = np.sum(0.5 * (h[1:] + h[:-1]) * step + step**2 / 12 * (dh[:-1] - dh[1:]))
    return complex(z[0] ** k * L[-1] / (2j * np.pi) - integral / (2j * np.pi))


@dataclass
class Winding:
    """Result of tracking arg f around a closed polygon."""

    count: int
    points: Array  # the closed sample path, last point = first point
    mean_zero: complex  # mean of the zeros inside (first moment, :func:`power_sum`)
    evaluations: int
    dlogs: Array | None = None  # f'/f at ``points``
    logs: Array | None = None  # log f at ``points``, continuous along the path

    def zeros(self) -> Array:
        """Estimates of the zeros inside: the roots of the polynomial whose power sums about the
        mean, p_k (:func:`power_sum`), are the zeros' (Newton's identities; Delves and Lyness
        1967). Starting points for Newton, good for a few zeros: the power sums lose digits as
        the count grows."""
        if self.count <= 1 or self.dlogs is None or self.logs is None:
            return np.array([self.mean_zero] * self.count, dtype=complex)
        power = [power_sum(self.points, self.logs, self.dlogs, self.mean_zero, k) for k in range(1, self.count + 1)]
        elementary = [1.0 + 0j]
        for k in range(1, self.count + 1):
            elementary.append(sum((-1) ** (i - 1) * elementary[k - i] * power[i - 1] for i in range(1, k + 1)) / k)
        return self.mean_zero + np.roots([(-1) ** k * e for k, e in enumerate(elementary)])


def _phase_steps(step: Array, logs: Array, dlogs: Array) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """The change of arg f over each step of a sampled path (along the last axis), and
    which steps are unresolved: where the sampled change of log f and the trapezoidal
    integral of f'/f over the step differ by more than 0.3 (phase or modulus), or the phase
    turns by more than 1 over it. The modulus may change by more: a steady growth of log |f|
    (exp(q H) in the coupled tank model's F, some 500 over a beam mode's box) does not make
    the phase ambiguous, and a zero near the path fails the phase tests too."""
    trap = 0.5 * (dlogs[..., 1:] + dlogs[..., :-1]) * step
    jump = np.diff(logs, axis=-1)
    phase = np.angle(np.exp(1j * jump.imag))
    bad = (np.abs(phase - trap.imag) > 0.3) | (np.abs(jump.real - trap.real) > 0.3) | (np.abs(trap.imag) > 1.0)
    return phase, bad


def circle_counts(log_f: Callable[[Array, NDArray[np.intp]], Array] | None,
                  dlog_f: Callable[[Array, NDArray[np.intp]], Array] | None,
                  centres: Array, radii: NDArray[np.float64], points: int = 32,
                  max_points: int = 1024, both: Callable | None = None) -> NDArray[np.int64]:
    """Zeros of f inside each circle |z - centres[i]| = radii[i], all circles in one batch.

    ``log_f(z, rows)`` and ``dlog_f(z, rows)`` take z of shape (len(rows), K), row j on the
    circle ``rows[j]``, so that f may differ from circle to circle; ``both(z, rows)``, where
    given, computes the two at once in their place. A circle whose samples
    fail the resolution test of :func:`winding_number` is sampled again with twice the
    points; -1 where it is still unresolved at ``max_points`` or the count is not an integer."""
    counts = np.full(centres.shape, -1, dtype=np.int64)
    rows = np.arange(centres.size)
    while rows.size and points <= max_points:
        turn = np.exp(2j * np.pi * np.arange(points + 1) / points)
        turn[-1] = 1.0
        path = centres[rows, None] + radii[rows, None] * turn
        sampled = path[:, :-1]  # the last point closes the circle: its values are the first's
        with np.errstate(all="ignore"):
            logs, dlogs = both(sampled, rows) if both is not None else (log_f(sampled, rows), dlog_f(sampled, rows))
        logs, dlogs = (np.concatenate([v, v[:, :1]], axis=1) for v in (logs, dlogs))
        phase, bad = _phase_steps(np.diff(path, axis=-1), logs, dlogs)
        done = np.isfinite(logs).all(axis=-1) & np.isfinite(dlogs).all(axis=-1) & ~bad.any(axis=-1)
        total = phase.sum(axis=-1) / (2 * np.pi)
        whole = done & (np.abs(total - np.round(total)) <= 0.1)
        counts[rows[whole]] = np.round(total[whole]).astype(np.int64)
        rows, points = rows[~done], 2 * points
    return counts


def _closed_path(vertices: list[complex], per_edge: int) -> Array:
    closed = vertices + [vertices[0]]
    t = np.linspace(0.0, 1.0, per_edge, endpoint=False)
    return np.concatenate([a + (b - a) * t for a, b in zip(closed[:-1], closed[1:])] + [np.array([closed[0]])])


def _winding(vertices: list[complex], path: Array, logs: Array, dlogs: Array, phase: NDArray[np.float64],
             evaluations: int) -> Winding | ContourError:
    """The count and the mean of the zeros from a resolved path."""
    total = phase.sum() / (2 * np.pi)
    count = int(round(total))
    if abs(total - count) > 0.1:
        return ContourError(f"winding number {total:.3f} is not close to an integer")
    # log f continuous along the path, from the resolved changes of its phase
    continuous = logs[0] + np.concatenate([[0.0], np.cumsum(np.diff(logs).real + 1j * phase)])
    # Mean of the zeros: c + (sum of z_i - c)/count, c the centroid of the vertices, so that the
    # quadrature's error scales with the region's size, not with |c|
    centre = complex(np.mean(vertices))
    mean = centre + power_sum(path, continuous, dlogs, centre, 1) / count if count else centre
    return Winding(count, path, complex(mean), evaluations, dlogs, continuous)


RowFunction = Callable[[Array, NDArray[np.intp]], tuple[Array, Array]]

# An unresolved step is cut into 2 to MAX_PIECES equal pieces at once, as many as its own
# samples ask for (_insertion_keys): the rounds of refinement, each one call of the function,
# fell from 6.7 to 3.4 per polygon in the paper model's searches (1364 to 681 over
# tests/test_solver.py's far-index screen) for 2% more points.
MAX_PIECES = 8


def _insertion_keys(path: Array, logs: Array, dlogs: Array, bad: NDArray[np.bool_]) -> NDArray[np.float64]:
    """Where to sample the unresolved steps next, as positions along the path (step j + t,
    0 < t < 1). A step is cut into k pieces such that each would turn the phase by at most
    0.8 rad by the trapezoidal f'/f, and that the step's disagreement between the sampled
    and the integrated change of log f, which falls as the cube of the step, would fall to
    0.2 (the resolution test asks 0.3 and 1): k in [2, MAX_PIECES]. Far from a zero the
    pieces then pass in one round; near one the estimate is poor, and the next round cuts
    again."""
    index = np.flatnonzero(bad)
    trap = 0.5 * (dlogs[1:][index] + dlogs[:-1][index]) * np.diff(path)[index]
    jump = np.diff(logs)[index]
    miss = np.maximum(np.abs(np.angle(np.exp(1j * jump.imag)) - trap.imag), np.abs(jump.real - trap.real))
    need = np.maximum(np.abs(trap.imag) / 0.8, np.cbrt(miss / 0.2))
    pieces = np.clip(np.ceil(need), 2, MAX_PIECES).astype(np.intp)
    return np.concatenate([j + np.arange(1, k) / k for j, k in zip(index, pieces)])


def _points_at(path: Array, keys: NDArray[np.float64]) -> Array:
    """The points of the path at positions ``keys`` (step j + t: t of the way along step j)."""
    j = np.floor(keys).astype(np.intp)
    return path[j] + (keys - j) * (path[j + 1] - path[j])

# A step of the sampled path this much shorter than the perimeter that is still unresolved
# stops the refinement: the path passes through a zero (or a pole), and cutting towards it
# would add a few points per round without end (some 1e4 rounds to reach max_points).
SHORTEST_STEP = 1e-12


def winding_numbers(evaluate: RowFunction, polygons: list[list[complex]], per_edge: int = 16,
                    max_points: int = 200_000) -> list[Winding | ContourError]:
    """Zeros minus poles of f inside each polygon (counter-clockwise vertices), all polygons
    tracked together: ``evaluate(z, rows)`` gives log f and f'/f at the points z, point i on
    polygon ``rows[i]`` (f may differ from polygon to polygon), and each round of refinement
    of the unresolved steps of every polygon is one call. A polygon that cannot be resolved
    gets its ContourError in place of its Winding."""
    paths = [_closed_path(vertices, per_edge) for vertices in polygons]
    rows = np.concatenate([np.full(path.size, i, dtype=np.intp) for i, path in enumerate(paths)])
    logs_all, dlogs_all = evaluate(np.concatenate(paths), rows)
    cuts = np.cumsum([path.size for path in paths])[:-1]
    logs, dlogs = np.split(logs_all, cuts), np.split(dlogs_all, cuts)
    evaluations = [path.size for path in paths]
    perimeters = [float(np.abs(np.diff(path)).sum()) for path in paths]
    results: list[Winding | ContourError | None] = [None] * len(polygons)
    while True:
        pending: list[tuple[int, NDArray[np.bool_]]] = []
        for i, path in enumerate(paths):
            if results[i] is not None:
                continue
            if not (np.isfinite(logs[i]).all() and np.isfinite(dlogs[i]).all()):
                results[i] = ContourError("f or f'/f is not finite on the contour")
                continue
            step = np.diff(path)
            phase, bad = _phase_steps(step, logs[i], dlogs[i])
            if not bad.any():
                results[i] = _winding(polygons[i], path, logs[i], dlogs[i], phase, evaluations[i])
            elif path.size + MAX_PIECES * bad.sum() > max_points or (
                    np.abs(step[bad]).min() < SHORTEST_STEP * perimeters[i]):
                results[i] = ContourError("contour not resolved: a zero may lie on it")
            else:
                pending.append((i, bad))
        if not pending:
            return [result for result in results if result is not None]
        keys = [_insertion_keys(paths[i], logs[i], dlogs[i], bad) for i, bad in pending]
        mids = [_points_at(paths[i], key) for (i, _), key in zip(pending, keys)]
        mid_rows = np.concatenate([np.full(mid.size, i, dtype=np.intp) for (i, _), mid in zip(pending, mids)])
        mid_logs_all, mid_dlogs_all = evaluate(np.concatenate(mids), mid_rows)
        cuts = np.cumsum([mid.size for mid in mids])[:-1]
        for (i, _), key, mid, mid_logs, mid_dlogs in zip(pending, keys, mids, np.split(mid_logs_all, cuts),
                                                         np.split(mid_dlogs_all, cuts)):
            evaluations[i] += mid.size
            order = np.concatenate([np.arange(paths[i].size), key])
            sort = np.argsort(order, kind="stable")
            paths[i] = np.concatenate([paths[i], mid])[sort]
            logs[i] = np.concatenate([logs[i], mid_logs])[sort]
            dlogs[i] = np.concatenate([dlogs[i], mid_dlogs])[sort]


def winding_number(function: LogAnalytic, vertices: list[complex], per_edge: int = 16,
                   max_points: int = 200_000) -> Winding:
    """Zeros minus poles of f inside the polygon (counter-clockwise vertices)."""
    result = winding_numbers(lambda z, rows: log_and_dlog(function, z), [vertices], per_edge, max_points)[0]
    if isinstance(result, ContourError):
        raise result
    return result


@dataclass
class Search:
    """Roots found in a region, with the argument-principle certificate."""

    roots: list[complex] = field(default_factory=list)
    counted: int = 0
    unresolved: list[Box] = field(default_factory=list)
    evaluations: int = 0

    @property
    def found(self) -> int:
        return len(self.roots)


def newton(function: LogAnalytic, guesses: Array, box: Box, iterations: int = 40) -> list[complex | None]:
    """Newton on f/f' from each guess, all at once (:func:`batched_newton`); per guess, the
    converged root if every iterate stays in ``box`` (with slack 5% of its size), else None.

    Converged: a step below 1e-14 max(|z|, box size). Where f is only known to a few digits
    fewer (near omega = 0 in the tank model), the steps stall at the noise level; then the
    best iterate is accepted if its step fell below 1e-8 of that (the caller's
    high-precision residual says how good it is)."""
    slack = 0.05 * box.size
    roots, converged = batched_newton(lambda w, rows: function.dlog_f(w), np.asarray(guesses, dtype=complex),
                                      1e-14, 1e-8, iterations, floor=box.size,
                                      inside=lambda w: box.contains(w, slack))
    return [complex(root) if ok else None for root, ok in zip(roots, converged)]


# Newton converges quadratically (linearly, by halves, at a double zero) until its steps reach
# f's rounding; there they wander at random. A step below `accept` that is no shorter than
# this fraction of the one before ends the entry: the tank model's contour guesses converge in
# two steps, and running on to the iteration limit would cost 40 evaluations of T each
STALL = 0.75
# the quadratic forecast of batched_newton's next step, s^3/s_prev^2, is trusted once the step
# before was below this (relative): Newton is then in its quadratic regime for zeros more than
# 1% of |z| apart (s_prev under a tenth of the gap)
FORECAST_FROM = 1e-3


def batched_newton(log_derivative: Callable[[Array, NDArray[np.intp]], Array], z: Array,
                   tolerance: float | NDArray[np.float64],
                   accept: float, iterations: int, floor: float = 0.0,
                   inside: Callable[[Array], NDArray[np.bool_]] | None = None,
                   forecast: bool = False) -> tuple[Array, NDArray[np.bool_]]:
    """Newton z <- z - f/f' on every entry at once, ``log_derivative(z[rows], rows)`` giving
    f'/f there: the one Newton of the project (roots of the tank and strip models, their
    continuations, :func:`newton` in the contour search).

    Steps are measured relative to max(|z|, ``floor``). An entry is done when its step falls
    below ``tolerance`` (a number, or one per entry), or, with ``forecast``, when the next one
    would by quadratic convergence: s^3/s_prev^2 from this step s and the one before, once
    s_prev is below FORECAST_FROM, the error left after s. That saves the last step, which is
    down at the noise, where a caller needs the root to the tolerance, not to its last digit.
    It is done too when f'/f is infinite (z is a zero to working precision). It stops when its
    step is below ``accept`` and no shorter than STALL times the one before (the steps have
    reached f's rounding noise, where Newton no longer converges); it fails when its step
    is not finite or when an iterate leaves ``inside`` (a predicate on z). Returns, per entry,
    the iterate (the last if done, else the one after the smallest step) and whether it
    converged: done, or not failed with a smallest step below ``accept`` (the caller's
    high-precision residual says how good the root is)."""
    z = np.array(z, dtype=complex, ndmin=1)
    done, stalled = np.zeros(z.shape, dtype=bool), np.zeros(z.shape, dtype=bool)
    failed = ~np.isfinite(z)
    best, best_step = z.copy(), np.full(z.shape, np.inf)
    previous = np.full(z.shape, np.inf)
    tolerances = np.broadcast_to(np.asarray(tolerance, dtype=float), z.shape)
    for _ in range(iterations):
        rows = np.flatnonzero(~(done | failed | stalled))
        if rows.size == 0:
            break
        with np.errstate(all="ignore"):
            d = log_derivative(z[rows], rows)
            step = np.where(np.isinf(d), 0, 1 / d)
            moved = z[rows] - step
        ok = np.isfinite(step)
        if inside is not None:
            ok &= np.asarray(inside(moved), dtype=bool)
        failed[rows[~ok]] = True
        rows, step, moved = rows[ok], step[ok], moved[ok]
        z[rows] = moved
        relative = np.abs(step) / np.maximum(np.abs(moved), floor)
        trusted = forecast & (previous[rows] <= FORECAST_FROM)
        limit = tolerances[rows]
        done[rows] = (relative <= limit) | (trusted & (relative**3 <= limit * previous[rows]**2))
        stalled[rows] = (relative <= accept) & (relative >= STALL * previous[rows])
        previous[rows] = relative
        smaller = relative < best_step[rows]
        best[rows[smaller]], best_step[rows[smaller]] = moved[smaller], relative[smaller]
    return np.where(done | failed, z, best), ~failed & (done | (best_step <= accept))


def moved_zeros(log_derivative: Callable[[Array, NDArray[np.intp] | None], Array], z: Array, share: float,
                iterations: int = 30) -> tuple[Array, NDArray[np.bool_]]:
    """The zeros that Newton reaches from ``z`` where only the distance moved matters (an error
    estimate's): after a first step, :func:`batched_newton` runs on until a step is below
    ``share`` of that first one (or 1e-13 relative), so the distance is known to about that
    share. Returns the zeros and whether each converged."""
    z = np.array(z, dtype=complex, ndmin=1)
    with np.errstate(all="ignore"):
        d = log_derivative(z, None)
        first = z - np.where(np.isinf(d), 0, 1 / d)
        tolerance = np.nan_to_num(share * np.abs(first - z) / np.abs(z), nan=0.0)
    return batched_newton(log_derivative, first, np.maximum(tolerance, 1e-13), 1e-8, iterations - 1, forecast=True)


def find_roots(function: LogAnalytic, box: Box, min_size: float | None = None, depth: int = 0,
               polish: int = 1, winding: Winding | None = None) -> Search:
    """Every zero of f in ``box``, by counting, quadrisection and Newton polishing.

    A region holding up to ``polish`` zeros is polished from the estimates of
    :meth:`Winding.zeros` (one zero: from the mean); it is accepted when every Newton run
    converges inside the region to a different zero, and quadrisected otherwise, the four
    quarters counted in one batch (:func:`winding_numbers`; ``winding``: a quarter's count)."""
    min_size = min_size if min_size is not None else 1e-9 * max(box.size, 1.0)
    result = Search()
    winding = winding or winding_number(function, box.vertices())
    result.evaluations += winding.evaluations
    result.counted = winding.count
    if winding.count == 0:
        return result
    if winding.count <= polish:
        kept = accepted(newton(function, winding.zeros(), box), box, winding.count)
        if kept is not None:
            result.roots += kept
            return result
    if box.size < min_size or depth > 16:
        result.unresolved.append(box)
        return result
    children = box.split()
    counts = winding_numbers(lambda z, rows: log_and_dlog(function, z), [child.vertices() for child in children])
    for child, count in zip(children, counts):
        if isinstance(count, ContourError):
            result.unresolved.append(child)
            continue
        sub = find_roots(function, child, min_size, depth + 1, polish, count)
        result.roots += sub.roots
        result.unresolved += sub.unresolved
        result.evaluations += sub.evaluations
    # The parent's count is the certificate; children only locate. Distinct zeros that
    # outnumber it prove it missed turns of the phase between two samples (two zeros close to
    # one step of the path): it is counted again from denser samples (RECOUNT_PER_EDGE).
    for per_edge in RECOUNT_PER_EDGE:
        if result.found <= result.counted:
            break
        winding = winding_number(function, box.vertices(), per_edge)
        result.evaluations += winding.evaluations
        result.counted = winding.count
    return result


# Samples per edge of the recounts of find_roots (the first count takes 16).
RECOUNT_PER_EDGE = (64, 256)


def accepted(roots: list[complex | None], box: Box, count: int) -> list[complex] | None:
    """``roots`` (None: a Newton run that failed) if they are ``count`` converged zeros inside
    ``box``, no two closer than 1e-8 of its size (two runs on one zero); else None."""
    inside = [r for r in roots if r is not None and box.contains(r, 1e-12 * max(abs(r), 1.0))]
    if len(inside) != count:
        return None
    if any(abs(a - b) <= 1e-8 * box.size for i, a in enumerate(inside) for b in inside[i + 1:]):
        return None
    return inside


def trace_of_solve(M, dM, size: int):
    """tr(M^-1 dM) of the leading ``size`` x ``size`` blocks, in mpmath: (log det M)'. Only
    the diagonal of the product is formed (size^2 products, not size^3)."""
    inverse = mpmath.inverse(M[:size, :size])
    return mpmath.fdot((inverse[i, k], dM[k, i]) for i in range(size) for k in range(size))


def verified_residual(log_derivative: Callable, omega: complex, digits: int = 30) -> float:
    """|f/(omega f')| at the root ``omega``, with f'/f = ``log_derivative(z)`` evaluated at
    ``digits`` digits (an mpmath twin): the relative Newton correction still due, an estimate
    of the root's relative error that does not depend on how f is scaled."""
    with mpmath.workdps(digits):
        z = mpmath.mpc(omega)
        return float(1 / abs(z * log_derivative(z)))


def step_radii(guess: NDArray[np.complex128], root: NDArray[np.complex128]) -> NDArray[np.float64]:
    """The radius of each step's disk: twice the root's distance from its prediction, at least
    1e-6 |root|."""
    return np.maximum(2 * np.abs(root - guess), 1e-6 * np.abs(root))


def step_counts(log_f: Callable | None, dlog_f: Callable | None, guess: NDArray[np.complex128],
                root: NDArray[np.complex128], both: Callable | None = None, points: int = 16) -> NDArray[np.int64]:
    """The step certificate: zeros of f (``log_f(z, rows)``, ``dlog_f(z, rows)`` or ``both``
    as in roots.circle_counts, starting from ``points`` samples a circle) in the disk of
    :func:`step_radii` around each root, so that a count of 1 makes it the zero nearest the
    prediction."""
    return circle_counts(log_f, dlog_f, root, step_radii(guess, root), points=points, both=both)
