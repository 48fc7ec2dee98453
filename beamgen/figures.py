"""Every figure beamgen draws, and the only module that imports matplotlib (the `plot`
extra): the figure of a sweep, the paper's case by its equations (the viscosity sweep, Figures
3-4; mode shapes, Figure 2; streamlines, Figures 5-8) and the coupled model's Figures 2 and 5-8."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .mode import Mode
from .paper.continuation import track, write_csv
from .paper.shapes import mode_shape
from .paper.solver import solve
from .parameters import UNITS, TankParameters
from .table import LAYER_UNRESOLVED, VALUED

if TYPE_CHECKING:
    from .tank.flow import Flow
    from .tank.shapes import Deflection


def _pyplot():
    """matplotlib.pyplot on the Agg backend; ImportError naming the extra without it."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as exc:
        raise ImportError("figures need matplotlib: pip install 'beamgen[plot]'") from exc
    return plt


def _axis_label(name: str) -> str:
    return f"{name} ({UNITS[name][0]})" if name in UNITS else name


def sweep_panels(rows: list[dict]) -> list[tuple[list[dict], str, str]]:
    """(rows, column, axis label) of each panel of a sweep figure that has points: frequency
    and Q of the oscillating points (Q only where they decay: in vacuo it is infinite), and the
    decay rate of the purely damped ones."""
    size = {id(r): abs(complex(r["omega_re"], r["omega_im"])) for r in rows}
    oscillating = [r for r in rows if r["omega_re"] > 1e-9 * size[id(r)]]
    decaying = [r for r in oscillating if r["omega_im"] > 1e-12 * size[id(r)]]
    damped = [r for r in rows if r["omega_re"] <= 1e-9 * size[id(r)]]
    panels = [(oscillating, "frequency_hz", "frequency Re(omega)/2 pi (Hz)"),
              (decaying, "quality_factor", "Q = Re(omega)/(2 Im(omega))"),
              (damped, "omega_im", "decay rate Im(omega) (1/s), purely damped modes")]
    return [panel for panel in panels if panel[0]] or panels[:1]


def sweep_figure(rows: list[dict], names: list[str], path: Path, title: str) -> Path:
    """The sweep's modes against its continuation axis (the last of ``names``): frequency
    (Hz) and Q of the oscillating points (Q where they decay), the decay rate Im omega (1/s)
    of the purely damped ones (omega = j s), one panel each; line style by mode, colour by the
    other varied parameters (a labelled colour scale for one, numbered combinations for
    several). Failed points are left out; certified points that the coupled model marks
    ``layer-unresolved`` (its series short of the Stokes layer) are drawn as faint
    crosses, off the lines."""
    plt = _pyplot()
    from matplotlib import cm, colors

    inner, outer = names[-1], names[:-1]
    good = [r for r in rows if r["status"] in VALUED]
    panels = sweep_panels(good)
    combinations = sorted({tuple(r[n] for n in outer) for r in rows})
    if len(outer) == 1:
        low, high = combinations[0][0], combinations[-1][0]
        scale = colors.LogNorm if low > 0 and high > 10 * low else colors.Normalize
        norm, colour_label = scale(low, high if high > low else low + 1), _axis_label(outer[0])
        colour_of = {c: cm.viridis(norm(c[0])) for c in combinations}
    else:
        norm = colors.Normalize(0, max(len(combinations) - 1, 1))
        colour_label = "combination of " + ", ".join(outer) if outer else ""
        colour_of = {c: cm.viridis(norm(i)) for i, c in enumerate(combinations)}
    styles = ["-", "--", ":", "-."]
    fig, axes = plt.subplots(len(panels), 1, figsize=(6.4, 2.6 * len(panels) + 1.0), sharex=True, squeeze=False,
                             layout="constrained")
    modes = sorted({r["mode"] for r in rows})
    axis = [r[inner] for r in rows]
    logarithmic = min(axis) > 0 and max(axis) > 10 * min(axis)
    for ax, (chosen, column, label) in zip(axes[:, 0], panels):
        for combination in combinations:
            for mode in modes:
                mine = [r for r in chosen if r["mode"] == mode and tuple(r[n] for n in outer) == combination]
                sure = [r for r in mine if r["status"] == "ok"]
                faint = [r for r in mine if r["status"] == LAYER_UNRESOLVED]
                if sure:
                    ax.plot([r[inner] for r in sure], [r[column] for r in sure], styles[(mode - 1) % 4],
                            color=colour_of[combination], lw=1.2)
                if faint:
                    ax.plot([r[inner] for r in faint], [r[column] for r in faint], "x", ms=3, alpha=0.4,
                            color=colour_of[combination])
        ax.set_ylabel(label, fontsize=8)
        if logarithmic:
            ax.set_xscale("log")
        if chosen and all(r[column] > 0 for r in chosen):
            ax.set_yscale("log")
    axes[-1, 0].set_xlabel(_axis_label(inner))
    handles = [plt.Line2D([], [], color="k", ls=styles[(m - 1) % 4], label=f"mode {m}") for m in modes]
    if any(r["status"] == LAYER_UNRESOLVED for r in good):
        handles.append(plt.Line2D([], [], color="k", ls="", marker="x", ms=3, alpha=0.4,
                                  label="Stokes layer unresolved"))
    axes[0, 0].legend(handles=handles, fontsize=7)
    if outer:
        bar = fig.colorbar(cm.ScalarMappable(norm=norm, cmap="viridis"), ax=axes[:, 0].tolist())
        bar.set_label(colour_label, fontsize=8)
    fig.suptitle(title, fontsize=8)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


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


def coupled_deflection_figure(path: Path, parameters: TankParameters,
                              modes: list[tuple[int, complex, Deflection]]) -> Path:
    """The paper's Figure 2 from the coupled model: Re u along the beam (its height y, tip to
    clamp) for each (order, omega, beamgen.tank.shapes.Deflection) of ``modes``, with the free
    surface marked."""
    plt = _pyplot()
    p = parameters
    fig, ax = plt.subplots(figsize=(4, 5))
    for order, omega, shape in modes:
        ax.plot(shape.u.real, p.tank_depth - p.immersion + shape.s,
                label=f"mode {order}: omega = {omega.real:.2f} + {omega.imag:.2f}j rad/s")
    ax.axhline(p.tank_depth, color="tab:blue", lw=0.8, ls="--", label="free surface")
    ax.set_xlabel("Re u (largest |u| = 1)")
    ax.set_ylabel("height y above the tank's bottom (m)")
    ax.set_title("coupled tank model: beam deflection", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def coupled_streamline_figures(out: Path, parameters: TankParameters,
                               modes: list[tuple[int, complex, Flow, Deflection]], per_figure: int = 6) -> list[Path]:
    """The paper's Figures 5-8 from the coupled model: for each (order, omega, flow, deflection)
    of ``modes``, the streamlines (contours of Re psi, the negative ones dashed) and the beam,
    drawn deflected by Re u (its largest swing a tenth of the tank's width) where the mode
    moves it; ``per_figure`` panels a figure, written as streamlines_modes_<first>-<last>.png."""
    plt = _pyplot()
    p = parameters
    mm = 1e3  # the axes in mm
    written = []
    for start in range(0, len(modes), per_figure):
        chunk = modes[start:start + per_figure]
        columns = 3
        rows = -(-len(chunk) // columns)
        fig, axes = plt.subplots(rows, columns, figsize=(3.2 * columns, 3.3 * rows), squeeze=False)
        for ax, (order, omega, field, shape) in zip(axes.ravel(), chunk):
            ax.contour(mm * field.x, mm * field.y, field.psi.real, levels=20, colors="tab:blue", linewidths=0.6)
            height = p.tank_depth - p.immersion + shape.s
            visible = height <= p.tank_depth
            swing = 0.0 if shape.at_rest else 0.1 * p.tank_width
            ax.plot(mm * (p.position + swing * shape.u.real[visible]), mm * height[visible], color="k", lw=2)
            ax.set_aspect("equal")
            ax.set_xlabel("x (mm)", fontsize=7)
            ax.set_ylabel("y (mm)", fontsize=7)
            ax.set_title(f"mode {order}: omega = {omega.real:.4g} + {omega.imag:.4g}j rad/s"
                         + (", beam at rest" if shape.at_rest else ""), fontsize=7)
            ax.tick_params(labelsize=6)
        for ax in axes.ravel()[len(chunk):]:
            ax.set_axis_off()
        fig.suptitle("coupled tank model: streamlines (Re psi) and the beam", fontsize=9)
        fig.tight_layout()
        path = out / f"streamlines_modes_{chunk[0][0]}-{chunk[-1][0]}.png"
        fig.savefig(path, dpi=90)
        plt.close(fig)
        written.append(path)
    return written


def mode_figures(out: Path, parameters: TankParameters | None = None, modes: list[Mode] | None = None) -> list[Path]:
    """Figure 2 (beam deflection of the first two modes that move the beam; for the paper's
    case the odd-n modes leave it at rest) and a streamline plot of mode 1, from ``modes``
    (default: the 12 lowest, solved here)."""
    plt = _pyplot()
    p = parameters or TankParameters()
    modes = modes if modes is not None else solve(p, 12).modes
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


def response_figure(rows: list[dict], found: list, path: Path, title: str, unit: str = "m") -> Path:
    """`beamgen response --plot`: the thermal spectrum (log-log) over the driven
    response's modulus and phase, each mode's root, thermal peak and SHO-fit frequencies
    marked; ``unit``: m for the deflection, rad for the slope."""
    plt = _pyplot()
    f = np.array([r["frequency_hz"] for r in rows])
    fig, (thermal, modulus, phase) = plt.subplots(3, 1, figsize=(7, 8), sharex=True,
                                                  gridspec_kw={"height_ratios": [2, 2, 1]})
    thermal.loglog(f, [r[f"thermal_psd_{unit}2_per_hz"] for r in rows], color="k", lw=1)
    modulus.loglog(f, [r[f"driven_abs_{unit}_per_n"] for r in rows], color="k", lw=1)
    phase.semilogx(f, [r["driven_phase_deg"] for r in rows], color="k", lw=1)
    marks = (("root", "root", "C0", "-"), ("thermal_peak", "thermal peak", "C1", "--"),
             ("driven_peak", "driven peak", "C2", ":"), ("sho_fit", "SHO fit", "C3", "-."))
    for key, label, color, style in marks:
        for j, resonance in enumerate(found):
            value = getattr(resonance, key).frequency_hz
            if value is not None and f[0] <= value <= f[-1]:
                for axis in (thermal, modulus, phase):
                    axis.axvline(value, color=color, ls=style, lw=0.8, label=label if j == 0 and axis is thermal
                                 else None)
    thermal.set_ylabel(f"thermal PSD ({unit}$^2$/Hz)")
    modulus.set_ylabel(f"|response/F| ({unit}/N)")
    phase.set_ylabel("phase (deg)")
    phase.set_xlabel("frequency (Hz)")
    thermal.legend(fontsize=8)
    thermal.set_title(title, fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
