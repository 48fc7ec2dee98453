"""How well are the published hydrodynamic tables interpolated, and how much does the scheme
move the 3-D function's frequency and Q changes? (beamgen.strip.tables: KAPPA_SHIFT,
ASPECT_SHIFT, LEAVE_ONE_OUT_3D, LEAVE_ONE_OUT_THICK.)

    python studies/hydro_tables.py

1. The spline's leave-one-out error (each interior column, then each row, left out in turn)
   for the column axes log(p + shift), shift = 0 meaning plain p, for both tables.
2. The 2-D -> 3-D change of f and Q for the silicon cantilevers 397 x 29 x 2 um (modes 1, 8)
   and 500 x 100 x 1 um (mode 2) fully immersed in water, by the bicubic spline and by a
   bilinear interpolation of log Gamma in (log10 Re, kappa).
3. The thin blade computed by beamgen.strip.blade against both tables' zero columns and
   against Sader's rational fit, over each table's whole range of Re.

About half a minute (the blade at Re >= 1e3 takes a few seconds a point).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from scipy.interpolate import RegularGridInterpolator

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from beamgen import StripParameters, solve  # noqa: E402
from beamgen.strip import tables  # noqa: E402
from beamgen.strip.blade import gamma_blade  # noqa: E402
from beamgen.strip.hydrodynamic import gamma_rectangular  # noqa: E402


class Shifted(tables.Interpolant):
    """The table's spline over log(p + shift), or over p itself for shift = 0."""

    def __init__(self, source: tables.Interpolant, shift: float) -> None:
        rows = slice(0, len(source.log_re))
        columns = slice(0, len(source.columns))
        if shift:
            super().__init__(source.table, source.name, shift, rows, columns)
        else:  # plain p: the spline's axis is p, which log(p + shift) - log(shift) approaches as shift grows
            super().__init__(source.table, source.name, 1e6, rows, columns)


class Bilinear:
    """log Gamma_r and log Gamma_i interpolated bilinearly in (log10 Re, kappa)."""

    def __init__(self, source: tables.Interpolant) -> None:
        self.name, self.re_range, self.column_range = source.name, source.re_range, source.column_range
        axes = (source.log_re, source.columns)
        self.parts = [RegularGridInterpolator(axes, np.log(part)) for part in (source.table.real, source.table.imag)]

    def __call__(self, re, p):
        points = np.stack(np.broadcast_arrays(np.log10(re), np.asarray(p, dtype=float)), axis=-1)
        real, imag = (np.exp(part(points)) for part in self.parts)
        return real + 1j * imag


def leave_one_out_table() -> None:
    print("leave-one-out error (max over Re and p, real and imaginary parts)")
    for name, source, shifts in (("3-D", tables.three_d(), (0.0, 0.0625, 0.125, 0.25, 1.0)),
                                 ("thick", tables.thick(), (0.0, 0.01, 0.02, 0.05, 0.2))):
        for shift in shifts:
            interpolant = Shifted(source, shift)
            error = np.maximum(tables.leave_one_out(interpolant, "columns"), tables.leave_one_out(interpolant, "rows"))
            label = "p" if shift == 0 else f"log(p + {shift:g})"
            print(f"  {name:5s} {label:16s} {error.max():.2e}")


def changes() -> None:
    silicon = {"E": 169e9, "rho_beam": 2330.0, "rho_fluid": 997.0, "viscosity": 8.9e-4}
    cases = (("397x29x2", StripParameters(**silicon, width=29e-6, thickness=2e-6, length=397e-6, immersion=397e-6),
              (1, 8)),
             ("500x100x1", StripParameters(**silicon, width=100e-6, thickness=1e-6, length=500e-6,
                                           immersion=500e-6), (2,)))
    spline = tables.three_d()
    print("2-D -> 3-D change of f and Q (%), by the spline and by bilinear log Gamma")
    for name, p, orders in cases:
        count = max(orders)
        two = solve(p, model="strip", modes=count).modes
        by = {}
        for label, interpolant in (("spline", spline), ("bilinear", Bilinear(spline))):
            tables.three_d = lambda interpolant=interpolant: interpolant
            by[label] = solve(p, model="strip", modes=count, hydro="3d").modes
        tables.three_d = lambda: spline
        for k in orders:
            line = ", ".join(f"{label} {100 * (m[k - 1].frequency_hz / two[k - 1].frequency_hz - 1):+.2f} / "
                             f"{100 * (m[k - 1].quality_factor / two[k - 1].quality_factor - 1):+.2f}"
                             for label, m in by.items())
            print(f"  {name} mode {k}: {line}")


def blade_against_the_tables() -> None:
    print("thin blade against the zero columns (real / imag, relative) and Sader's fit against the blade")
    for name, table, sader in (("3-D kappa = 0", tables.three_d().table, 0.25),
                               ("thick A = 0", tables.thick().table, 1.0)):
        worst_table, worst_fit = np.zeros(2), np.zeros(2)
        for x, real, imag in zip(table.log_re, table.real[:, 0], table.imag[:, 0]):
            if x > 10:  # the thick table's inviscid row
                continue
            re = sader * 10**x
            blade, _ = gamma_blade(re)
            fit = gamma_rectangular(re)
            worst_table = np.maximum(worst_table, [abs(blade.real / real - 1), abs(blade.imag / imag - 1)])
            worst_fit = np.maximum(worst_fit, [abs(fit.real / blade.real - 1), abs(fit.imag / blade.imag - 1)])
            print(f"  {name:14s} Sader Re {re:9.3g}: table {abs(blade.real / real - 1):.1e} / "
                  f"{abs(blade.imag / imag - 1):.1e}, fit {abs(fit.real / blade.real - 1):.1e} / "
                  f"{abs(fit.imag / blade.imag - 1):.1e}")
        print(f"  {name}: worst table {worst_table[0]:.1e} / {worst_table[1]:.1e}, "
              f"worst fit {worst_fit[0]:.1e} / {worst_fit[1]:.1e}")


if __name__ == "__main__":
    leave_one_out_table()
    changes()
    blade_against_the_tables()
