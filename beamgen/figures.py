"""Figures of the paper's case: the viscosity sweep (Figures 3-4), mode shapes (Figure 2)
and a streamline plot (Figures 5-8). Needs matplotlib (the `plot` extra)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from .modes import mode_shape
from .parameters import TankParameters
from .solver import solve
from .sweep import track, write_csv


def _pyplot():
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as exc:
        raise RuntimeError("figures need matplotlib: pip install 'beamgen[plot]'") from exc
    return plt


def viscosity_figures(out: Path, parameters: TankParameters | None = None, points: int = 200) -> list[Path]:
    """CSV of 10 modes continued over viscosity 0.01-2 Pa s, and the odd and even orders as
    two PNGs (|omega| against viscosity; these modes are purely damped, |omega| = s)."""
    plt = _pyplot()
    start = replace(parameters or TankParameters(), viscosity=0.01)
    result = track(start, "viscosity", np.geomspace(0.01, 2.0, points), solve(start, 10).modes)
    out.mkdir(parents=True, exist_ok=True)
    written = [out / "viscosity_sweep.csv"]
    write_csv(result, written[0])
    for parity, name in ((1, "figure3_odd_modes.png"), (0, "figure4_even_modes.png")):
        fig, ax = plt.subplots(figsize=(6, 4))
        for k in range(result.n.size):
            if (k + 1) % 2 == parity:
                ax.loglog(result.values, np.abs(result.omega[:, k]), label=f"order {k + 1} (n = {result.n[k]})")
        ax.set_xlabel("dynamic viscosity (Pa s)")
        ax.set_ylabel("|omega| = decay rate s (1/s)")
        ax.set_title(("odd" if parity else "even") + " orders, tracked from 0.01 Pa s")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(out / name, dpi=110)
        plt.close(fig)
        written.append(out / name)
    return written


def mode_figures(out: Path, parameters: TankParameters | None = None) -> list[Path]:
    """Figure 2 (beam deflection of the first two modes that move the beam; for the paper's
    case the odd-n modes leave it at rest) and a streamline plot of mode 1."""
    plt = _pyplot()
    p = parameters or TankParameters()
    modes = solve(p, 12).modes
    out.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(4, 5))
    moving = [(i, m, s) for i, m in enumerate(modes, start=1)
              for s in [mode_shape(p, m.omega, m.n)] if np.abs(s.u).max() > 1e-6][:2]
    for i, m, shape in moving:
        ax.plot(shape.u.real, shape.y, label=f"mode {i}: omega = {m.omega.imag:.2f}j (n = {m.n})")
    ax.axhline(p.tank_depth, color="tab:blue", lw=0.8, ls="--", label="free surface")
    ax.set_xlabel("Re u (normalised)")
    ax.set_ylabel("y (m)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "figure2_mode_shapes.png", dpi=110)
    plt.close(fig)
    m = modes[0]
    shape = mode_shape(p, m.omega, m.n, grid=121)
    fig, ax = plt.subplots(figsize=(5, 5))
    ax.contour(shape.x_grid, shape.y_grid, shape.psi.real, levels=24, linewidths=0.8)
    ax.plot([p.position, p.position], [p.tank_depth - p.immersion, p.tank_depth], color="k", lw=2, label="beam")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"streamlines, Re psi, mode 1 (omega = {m.omega.imag:.2f}j, n = {m.n})")
    fig.tight_layout()
    fig.savefig(out / "streamlines_mode1.png", dpi=110)
    plt.close(fig)
    return [out / "figure2_mode_shapes.png", out / "streamlines_mode1.png"]
