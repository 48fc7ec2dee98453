"""The strip model's modes continued along one parameter (`beamgen sweep --model strip`), by
the shared tracker (beamgen.tracking) on :class:`StripPoint`.

Mode k of the track is the k-th mode of the beam (its order). Its corrector is the Gamma fixed
point (beamgen.strip.model.settle), all modes at once and, where that fails, each alone; its
disk counts are the argument principle on the problem frozen at each root's Gamma; its check is
the order certificate (beamgen.strip.model.order_counts), which proves the root the k-th zero of
its frozen problem, so that a mode never takes a neighbour's place ("out-of-order" where it does
not), and marks "outside-fit" a root whose Reynolds number lies outside where Gamma holds (kept).
A step whose tabulated Gamma leaves its table fails as "outside-table". The search, for a mode
the continuation lost, is the k-th fixed point (beamgen.strip.model.kth_fixed_point), certified
by its order.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from functools import partial

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..parameters import StripParameters
from ..roots import circle_counts
from ..table import OUTSIDE_FIT
from ..tracking import NO_CONVERGENCE, Rows, Tracked, Tracker
from .hydrodynamic import fit_range, reynolds
from .model import StripModel, _Batch, fixed_point, fixed_points, in_vacuo, modes, order_counts, strip_residual
from .tables import TableRangeError

OUT_OF_ORDER, OUTSIDE_TABLE = "out-of-order", "outside-table"


class StripPoint:
    """The strip model at one parameter point; ``orders[row]`` is the order of mode ``row``."""

    def __init__(self, model: StripModel, orders: list[int]) -> None:
        self.model, self.orders = model, orders
        # orders whose continuation from vacuum failed here: it does not depend on the search's
        # reach, so the tracker's wider retries (SEARCH_GROWTH) would only repeat it
        self.unreachable: set[int] = set()

    def correct(self, guess: NDArray[np.complex128], rows: Rows) -> tuple[NDArray[np.complex128], NDArray[np.str_]]:
        try:
            return in_vacuo(self.model.parameters, fixed_points(self.model, guess)[0]), np.full(guess.size, "")
        except (ArithmeticError, TableRangeError):
            pass
        roots, why = np.full(guess.size, np.nan, dtype=complex), np.full(guess.size, "", dtype=object)
        for j, g in enumerate(guess):
            try:
                roots[j] = in_vacuo(self.model.parameters, fixed_point(self.model, complex(g))[0])
            except ArithmeticError:
                why[j] = NO_CONVERGENCE
            except TableRangeError:
                why[j] = OUTSIDE_TABLE
        return roots, why.astype(str)

    def count(self, centres: NDArray[np.complex128], radii: NDArray[np.float64], rows: Rows) -> NDArray[np.int64]:
        """Zeros of the problem frozen at each root's Gamma in its disk."""
        hydro = self.model.gamma(centres)
        return circle_counts(lambda z, r: self.model.log_f(z, hydro[r, None]),
                             lambda z, r: self.model.log_derivative(z, hydro[r, None]), centres, radii, points=16)

    def check(self, roots: NDArray[np.complex128], rows: Rows) -> NDArray[np.str_]:
        model, p = self.model, self.model.parameters
        frozen = model.gamma(roots)
        low, high = fit_range(model.hydro)
        re = reynolds(np.abs(roots.real), p.rho_fluid, p.viscosity, p.width)
        status = np.where(~p.loaded | ((low <= re) & (re <= high)), "ok", OUTSIDE_FIT).astype(object)
        for j, (root, row) in enumerate(zip(roots, rows)):
            if not order_counts(model, complex(root), complex(frozen[j])).proves(self.orders[row]):
                status[j] = OUT_OF_ORDER
        return status.astype(str)

    def search(self, last: NDArray[np.complex128], reach: NDArray[np.float64], rows: Rows,
               taken: NDArray[np.complex128], move: NDArray[np.float64]
               ) -> tuple[NDArray[np.complex128], NDArray[np.bool_]]:
        roots, certified = np.full(last.size, np.nan, dtype=complex), np.zeros(last.size, dtype=bool)
        for j, row in enumerate(rows):
            if self.orders[row] in self.unreachable:
                continue
            try:
                (found,) = modes(self.model.parameters, [self.orders[row]], self.model)
            except (ArithmeticError, TableRangeError):
                self.unreachable.add(self.orders[row])
                continue
            roots[j], certified[j] = found.omega, found.order_certified
        return roots, certified


    def verification(self, roots: NDArray[np.complex128], rows: Rows) -> Callable[[], list[float]]:
        return partial(residuals, self.model.parameters, self.model.hydro, roots)


def residuals(parameters: StripParameters, hydro: str, roots: NDArray[np.complex128]) -> list[float]:
    """Each root's 30-digit residual of the problem frozen at its Gamma (strip_residual)."""
    model = StripModel(parameters, hydro)
    return [strip_residual(model, complex(root), complex(model.gamma(root))) for root in roots]


def track(parameters: StripParameters, name: str, values: ArrayLike, orders: list[int],
          starts: ArrayLike | None = None, hydro: str = "2d", verify: bool = False) -> Tracked:
    """Modes ``orders`` (columns) continued along ``name`` = each of ``values`` (rows) by
    beamgen.tracking; ``starts``: the modes at values[0], if known (else
    beamgen.strip.model.modes). ``hydro``: the hydrodynamic function (HYDRO). ``verify``: each
    row's residuals to verify (Tracked.verifications)."""
    values = np.asarray(values, dtype=float)

    def at(value: float) -> StripPoint:
        return StripPoint(StripModel(replace(parameters, **{name: value}), hydro), orders)

    if starts is None:
        first = at(float(values[0])).model
        starts = [m.omega for m in modes(first.parameters, orders, first)]
    return Tracker(at, verify=verify).track(values, starts)


def sweep_viscosity(parameters: StripParameters, viscosities: ArrayLike, orders: list[int],
                    coarse_decades: float = 0.15, starts: ArrayLike | None = None,
                    hydro: str = "2d") -> NDArray[np.complex128]:
    """omega of modes ``orders`` (columns) at each viscosity (rows, monotonic).

    Viscosities about ``coarse_decades`` apart are reached by :func:`track`; the points
    between are then solved all at once from the interpolation of that track. A point whose
    fixed point lands more than 2% from its interpolated start is refused (it may have jumped
    to another mode): pass a smaller ``coarse_decades``."""
    etas = np.asarray(viscosities, dtype=float)
    decades = np.abs(np.log10(etas[-1] / etas[0])) / max(etas.size - 1, 1)
    stride = max(1, int(coarse_decades / decades)) if decades > 0 else etas.size
    coarse = np.unique(np.r_[np.arange(0, etas.size, stride), etas.size - 1])
    coarse_track = track(parameters, "viscosity", etas[coarse], orders, starts, hydro).omega
    if not np.isfinite(coarse_track).all():
        raise ArithmeticError("the coarse track of the viscosity sweep lost a mode")
    x, xs = np.log(etas[coarse]), np.log(etas)
    guess = np.stack([np.interp(xs, x, coarse_track[:, j].real) + 1j * np.interp(xs, x, coarse_track[:, j].imag)
                      for j in range(len(orders))], axis=1)
    batch = _Batch(parameters, np.repeat(etas, len(orders)), hydro)
    out = fixed_points(batch, guess.ravel())[0].reshape(guess.shape)
    if np.any(np.abs(out - guess) > 0.02 * np.abs(guess)):
        raise ArithmeticError("a sweep point moved more than 2% from its interpolated start; "
                              "use a smaller coarse_decades")
    return out
