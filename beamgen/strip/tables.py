"""Published tables of the hydrodynamic function beyond Sader's 2-D thin blade, and their
interpolation.

* Van Eysden & Sader, J. Appl. Phys. 101, 044908 (2007): the 3-D function Gamma(kappa, Re) of
  a rectangular plate whose flexural deflection varies along its length with wavenumber
  kappa/width; rows log10(Re), Re = rho omega width^2/eta (four times Sader's), columns kappa.
* Brumley, Willcox & Sader, Phys. Fluids 22, 073102 (2010): the 2-D function of a rectangular
  section of thickness/width A; rows log10(Re), Re = rho omega width^2/(4 eta) (Sader's).

Both are in beamgen/strip/data/ as transcribed (each file's header names the transcription).
Both are in Sader's exp(-i omega t) convention: Gamma_r + i Gamma_i with Gamma_i > 0.

The real and the imaginary part are interpolated apart, each as log|value|, by a bicubic
spline (scipy's RectBivariateSpline) over (log10 Re, log(kappa + KAPPA_SHIFT)) or (log10 Re,
log(A + ASPECT_SHIFT)): the shifted logarithms spread the columns bunched at small kappa and A
evenly, which cuts the spline's largest leave-one-out error from 1.17 to 0.23 (3-D) and from
0.089 to 0.0019 (thick) against plain kappa and A. Each shift is the table's first nonzero
column; half of it gives 0.155 for the 3-D table, twice it 0.42 (studies/hydro_tables.py).
"""

from __future__ import annotations

import csv
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from importlib import resources

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.interpolate import RectBivariateSpline

from ..parameters import ParameterError

KAPPA_SHIFT = 0.125  # the first nonzero kappa column
ASPECT_SHIFT = 0.02  # the first nonzero A column
ASPECT_MAX = 1.0  # the thick table's columns A > 1 (thicker than wide) are not interpolated
# The stated interpolation error: the largest relative leave-one-out error (:func:`leave_one_out`,
# each interior column and row left out in turn, so at twice the table's spacing) of Gamma_r
# and Gamma_i. 3-D: overall, and for Re >= 1. Overall it sits at kappa <= 0.25 and Re < 1,
# between kappa = 0 and the first columns, where the 2-D function's logarithm (the Stokes
# paradox) meets the 3-D cut-off: below Re = 1 it is 0.11 at kappa = 0.25, 0.027 at 0.5 and 0.0093
# from 0.75 on. At the table's own spacing a cubic's error is about a sixteenth of these where
# the function is smooth.
LEAVE_ONE_OUT_3D = (0.23, 0.02)
LEAVE_ONE_OUT_THICK = 2e-3


@dataclass(frozen=True)
class Table:
    """One published table: log10(Re) rows, parameter columns, the real and imaginary parts."""

    log_re: NDArray[np.float64]
    columns: NDArray[np.float64]
    real: NDArray[np.float64]
    imag: NDArray[np.float64]


def read_table(name: str) -> Table:
    """The CSV ``name`` of beamgen/strip/data: '#' comment lines, a header
    part,log10Re,<p>=v,..., then rows 'real' and 'imag'."""
    text = resources.files("beamgen.strip").joinpath("data", name).read_text()
    rows = list(csv.reader(line for line in text.splitlines() if not line.startswith("#")))
    columns = np.array([float(head.split("=")[1]) for head in rows[0][2:]])
    parts: dict[str, dict[float, list[float]]] = {"real": {}, "imag": {}}
    for row in rows[1:]:
        parts[row[0]][float(row[1])] = [float(v) for v in row[2:]]
    log_re = np.array(sorted(parts["real"]))
    return Table(log_re, columns, np.array([parts["real"][x] for x in log_re]),
                 np.array([parts["imag"][x] for x in log_re]))


class Interpolant:
    """Gamma(Re, p) from a :class:`Table`: log Gamma_r and log Gamma_i each a bicubic spline in
    (log10 Re, log(p + shift)), over the rows and columns kept."""

    def __init__(self, table: Table, name: str, shift: float, rows: slice = slice(None),
                 columns: slice = slice(None)) -> None:
        self.table, self.name, self.shift = table, name, shift
        self.log_re, self.columns = table.log_re[rows], table.columns[columns]
        axis = np.log(self.columns + shift)
        self._splines = [RectBivariateSpline(self.log_re, axis, np.log(part[rows, columns]), kx=3, ky=3)
                         for part in (table.real, table.imag)]

    @property
    def re_range(self) -> tuple[float, float]:
        return float(10 ** self.log_re[0]), float(10 ** self.log_re[-1])

    @property
    def column_range(self) -> tuple[float, float]:
        return float(self.columns[0]), float(self.columns[-1])

    def __call__(self, re: ArrayLike, p: ArrayLike) -> NDArray[np.complex128]:
        """Gamma_r + i Gamma_i (Sader's convention) at each (Re, p), broadcast; no check of range."""
        x, y = np.broadcast_arrays(np.log10(np.asarray(re, dtype=float)),
                                   np.log(np.asarray(p, dtype=float) + self.shift))
        real, imag = (np.exp(spline(x, y, grid=False)) for spline in self._splines)
        return (real + 1j * imag).reshape(x.shape)


@cache
def three_d() -> Interpolant:
    """Van Eysden & Sader (2007), Re = rho omega b^2/eta, p = kappa."""
    return Interpolant(read_table("van_eysden_sader_2007_gamma.csv"), "kappa", KAPPA_SHIFT)


@cache
def thick() -> Interpolant:
    """Brumley, Willcox & Sader (2010), Re = rho omega b^2/(4 eta), p = A <= ASPECT_MAX. The
    table's last row (log10 Re = 100, the transcribing code's inviscid limit) is left out."""
    table = read_table("brumley_willcox_sader_2010_gamma.csv")
    finite = int(np.sum(table.log_re < 10))
    return Interpolant(table, "thickness/width", ASPECT_SHIFT, rows=slice(0, finite),
                       columns=slice(0, int(np.sum(table.columns <= ASPECT_MAX))))


class TableRangeError(ParameterError):
    """A point outside a published table: the table is not extrapolated."""


def checked(interpolant: Interpolant, re: ArrayLike, p: ArrayLike, what: str, hint: str = "") -> NDArray[np.complex128]:
    """``interpolant`` at (Re, p), NaN where either is NaN, or TableRangeError naming the first
    point outside its table."""
    re, p = np.broadcast_arrays(np.asarray(re, dtype=float), np.asarray(p, dtype=float))
    (r0, r1), (p0, p1) = interpolant.re_range, interpolant.column_range
    known = np.isfinite(re) & np.isfinite(p)
    outside = known & ~((r0 <= re) & (re <= r1) & (p0 <= p) & (p <= p1))
    if np.any(outside):
        i = np.flatnonzero(outside.ravel())[0]
        name = interpolant.name
        raise TableRangeError(f"{what}: Re = {re.ravel()[i]:.4g} and {name} = {p.ravel()[i]:.4g} lie outside its "
                              f"table ({r0:.3g} <= Re <= {r1:.3g}, {p0:g} <= {name} <= {p1:g}), which is not "
                              f"extrapolated{hint}")
    out = np.full(re.shape, np.nan + 0j)
    out[known] = interpolant(re[known], p[known])
    return out


Reference = Callable[[NDArray[np.float64]], NDArray[np.complex128]]


def frozen_ratio(interpolant: Interpolant, re: ArrayLike, p: ArrayLike, reference: Reference,
                 what: str) -> NDArray[np.complex128]:
    """``interpolant`` at (Re, p), and above the table's largest Re its ratio to ``reference``
    (a function of Re in the table's convention) frozen at that row, for the real and the
    imaginary part apart: Re reference(Re) Re Gamma(Re_top, p)/Re reference(Re_top), and the
    same for Im. The documented extension of the 3-D table to high Re,
    against the 2-D function: in the table itself it predicts the last row from the one before
    to 0.53% in Gamma_r and 0.8% in Gamma_i for kappa <= 2, 2.4% in Gamma_i at kappa = 3 and 6%
    at 5 (tests/test_hydro_tables.py). Below the table, or outside its
    columns, TableRangeError as :func:`checked`."""
    re, p = np.broadcast_arrays(np.asarray(re, dtype=float), np.asarray(p, dtype=float))
    top = interpolant.re_range[1]
    within = checked(interpolant, np.minimum(re, top), p, what)
    at_top, beyond = reference(np.full(re.shape, top)), reference(np.maximum(re, top))
    with np.errstate(invalid="ignore"):
        above = (within.real / at_top.real * beyond.real) + 1j * (within.imag / at_top.imag * beyond.imag)
    return np.where(re > top, above, within)


def leave_one_out(interpolant: Interpolant, along: str) -> NDArray[np.float64]:
    """The relative error of ``interpolant``'s scheme at each interior column (``along`` =
    "columns") or row ("rows") of its table when that column or row is left out: (2, rows,
    columns) for the real and imaginary parts, 0 on the edges and at the line left out's
    neighbours' ends. With the spacing doubled there, it bounds the error at the table's own
    spacing from above (a cubic's error falls as the spacing's fourth power)."""
    table, shift = interpolant.table, interpolant.shift
    log_re, columns = interpolant.log_re, interpolant.columns
    rows = np.flatnonzero(np.isin(table.log_re, log_re))
    cols = np.flatnonzero(np.isin(table.columns, columns))
    exact = np.stack([table.real[np.ix_(rows, cols)], table.imag[np.ix_(rows, cols)]])
    errors = np.zeros(exact.shape)
    count = len(cols) if along == "columns" else len(rows)
    for i in range(1, count - 1):
        keep = np.delete(np.arange(count), i)
        kept_rows, kept_cols = (rows, cols[keep]) if along == "columns" else (rows[keep], cols)
        reduced = Table(table.log_re[kept_rows], table.columns[kept_cols], table.real[np.ix_(kept_rows, kept_cols)],
                        table.imag[np.ix_(kept_rows, kept_cols)])
        at = Interpolant(reduced, interpolant.name, shift)
        if along == "columns":
            value = at(10 ** log_re, np.full(log_re.shape, columns[i]))
            errors[:, :, i] = np.abs(np.stack([value.real, value.imag]) / exact[:, :, i] - 1)
        else:
            value = at(np.full(columns.shape, 10 ** log_re[i]), columns)
            errors[:, i, :] = np.abs(np.stack([value.real, value.imag]) / exact[:, i, :] - 1)
    return errors
