"""Every figure beamgen draws, and the only module that imports matplotlib (the `plot`
extra): the figure of a sweep, the paper's case by its equations (the viscosity sweep, Figures
3-4; mode shapes, Figure 2; streamlines, Figures 5-8) and the coupled model's Figures 2 and 5-8."""

from __future__ import annotations

import re
from collections.abc import Mapping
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


# The figure style, one for every figure: lengths and the like with an SI prefix, log or linear
# axes by the data's range, log axes of less than 3 decades read as plain numbers, mathtext
# labels, the fixed parameters in a caption wrapped between its items.
PREFIXES = {-9: "n", -6: "µ", -3: "m", 0: "", 3: "k", 6: "M", 9: "G"}
# units that take an SI prefix; compound ones (kg/m^3, 1/s, m^2/Hz) are shown as they are
PREFIXED = frozenset({"m", "Pa", "Pa s", "Hz", "s", "N"})
# a parameter's symbol on an axis, after its name, where the project has one
SYMBOLS = {"E": "$E$", "rho_beam": r"$\rho_\mathrm{beam}$", "rho_fluid": r"$\rho_\mathrm{fluid}$",
           "viscosity": r"$\eta$", "tank_width": "$L$", "tank_depth": "$H$", "temperature": "$T$"}
# units of what a caption or an axis may show beside the parameters
EXTRA_UNITS = {"temperature": "K"}
# an axis is logarithmic where its data are positive and span more than this factor
LOG_SPAN = 10.0
CAPTION_WIDTH = 100


def unit_text(unit: str) -> str:
    """``unit`` for a label: powers as mathtext superscripts (kg/m^3 -> kg/m$^{3}$)."""
    return re.sub(r"\^(-?\d+)", r"$^{\1}$", unit)


def si_unit(unit: str, values) -> tuple[float, str]:
    """(factor, prefixed unit) for ``values`` in ``unit``: the SI prefix that puts the largest
    finite |value| in [1, 1000) (values times factor are in the prefixed unit); a unit not in
    PREFIXED keeps factor 1."""
    size = np.abs(np.asarray(values, dtype=float).ravel())
    size = size[np.isfinite(size) & (size > 0)]
    if unit not in PREFIXED or not size.size:
        return 1.0, unit
    exponent = int(np.clip(3 * np.floor(np.log10(size.max()) / 3 + 1e-9), min(PREFIXES), max(PREFIXES)))
    return 10.0 ** -exponent, PREFIXES[exponent] + unit


def quantity(value: float | str, unit: str) -> str:
    """``value`` in ``unit`` with its SI prefix and up to 6 significant digits, "4.6 mm"; a value
    that is no number (walls = slip) as it is."""
    if isinstance(value, str) or not unit:
        return f"{value:.6g}" if isinstance(value, (int, float)) else str(value)
    factor, shown = si_unit(unit, [value])
    return f"{value * factor:.6g} {unit_text(shown)}"


def parameter_unit(name: str) -> str:
    """The SI unit of a parameter (or of what a caption lists, the temperature), "" if none."""
    return UNITS[name][0] if name in UNITS else EXTRA_UNITS.get(name, "")


def parameter_axis(name: str, values) -> tuple[float, str]:
    """(factor, label) of an axis or colour bar of the parameter ``name`` over ``values``:
    "immersion (mm)", "viscosity $\\eta$ (Pa s)"; the data times factor are in its unit."""
    factor, unit = si_unit(parameter_unit(name), values)
    label = " ".join(filter(None, (name, SYMBOLS.get(name))))
    return factor, f"{label} ({unit_text(unit)})" if unit else label


def scale_for(values) -> str:
    """The scale of an axis over ``values``: "log" where they are finite, positive and span more
    than LOG_SPAN, else "linear"."""
    data = np.asarray(values, dtype=float).ravel()
    data = data[np.isfinite(data)]
    positive = data.size > 0 and bool(np.all(data > 0))
    return "log" if positive and data.max() > LOG_SPAN * data.min() else "linear"


def _plain(value: float, _position=None) -> str:
    """A tick's number as written by hand, 0.02 or 500; 2e-07 out of [1e-4, 1e6)."""
    if 1e-4 <= abs(value) < 1e6:
        return np.format_float_positional(value, precision=6, unique=True, trim="-")
    return f"{value:g}"


def style_axis(axis) -> None:
    """The ticks of a matplotlib ``axis`` (call once its limits are set). A log axis of less
    than 3 decades reads as plain numbers at 1, 2 and 5 a decade (and 3 under 1.5 decades,
    every digit under 0.7), one of 3-4 decades within [1e-4, 1e6] at 1 and 3; over more,
    powers of ten; no minor tick is labelled. A linear axis has no offset."""
    from matplotlib import ticker

    if axis.get_scale() != "log":
        axis.set_major_formatter(ticker.ScalarFormatter(useOffset=False, useMathText=True))
        return
    low, high = sorted(axis.get_view_interval())
    decades = np.log10(high / low) if low > 0 else np.inf
    if decades < 3 or (decades < 4 and 1e-4 <= low and high <= 1e6):
        subs = ((1.0, 3.0) if decades >= 3 else (1.0, 2.0, 5.0) if decades >= 1.5 else (1.0, 2.0, 3.0, 5.0)
                if decades >= 0.7 else tuple(float(k) for k in range(1, 10)))
        axis.set_major_locator(ticker.LogLocator(subs=subs))
        axis.set_major_formatter(ticker.FuncFormatter(_plain))
    else:
        axis.set_major_locator(ticker.LogLocator())
        axis.set_major_formatter(ticker.LogFormatterSciNotation())
    axis.set_minor_formatter(ticker.NullFormatter())


def style(*axes) -> None:
    """style_axis on both axes of each matplotlib Axes of ``axes``."""
    for ax in axes:
        style_axis(ax.xaxis)
        style_axis(ax.yaxis)


def _visible_length(text: str) -> int:
    """About how many characters ``text`` takes drawn: a mathtext command as one, no markup."""
    return len(re.sub(r"[${}^_]", "", re.sub(r"\\[A-Za-z]+", "x", text)))


def caption(heading: str, fixed: Mapping[str, float | str], width: int = CAPTION_WIDTH) -> str:
    """``heading``, then the ``fixed`` parameters as "name = value unit" with SI prefixes
    (thickness = 127 µm), wrapped to lines of about ``width`` characters between items only:
    a value never leaves its name or its unit."""
    items = [f"{name} = {quantity(value, parameter_unit(name))}" for name, value in fixed.items()]
    lines, line = [heading], ""
    for item in items:
        if line and _visible_length(f"{line}, {item}") > width:
            lines.append(line + ",")
            line = item
        else:
            line = f"{line}, {item}" if line else item
    return "\n".join([*lines, line] if line else lines)


def omega_text(omega: complex) -> str:
    """A root as mathtext, "$\\omega$ = 237.6 + 27.3j rad/s" (its imaginary part alone where
    the real part is nought to 1e-9 of it)."""
    im = f"{omega.imag:.4g}" + r"\,\mathrm{j}"
    value = im if abs(omega.real) <= 1e-9 * abs(omega) else f"{omega.real:.4g} + {im}"
    return rf"$\omega = {value}$ rad/s"


def _save(fig, path: Path, dpi: int) -> Path:
    """Write ``fig`` (labelled with the file's name) to ``path`` with no software version in
    the PNG, so that a committed figure changes only where its drawing does, and close it."""
    fig.set_label(path.name)
    fig.savefig(path, dpi=dpi, metadata={"Software": None})
    _pyplot().close(fig)
    return path


# the unit of each sweep panel's column, before its SI prefix
PANEL_UNITS = {"frequency_hz": "Hz", "quality_factor": "", "omega_im": "1/s"}
Q_INFINITE = r"$Q = \infty$: undamped (no fluid on the beam)"


def sweep_panels(rows: list[dict]) -> list[tuple[list[dict], str, str]]:
    """(rows, column, label without unit) of each panel of a sweep figure that has points:
    frequency of the oscillating points; Q of them all where any decays (those that do not,
    Q infinite, as in vacuo or at immersion 0, are drawn on its top edge); and the decay rate
    of the purely damped ones."""
    size = {id(r): abs(complex(r["omega_re"], r["omega_im"])) for r in rows}
    oscillating = [r for r in rows if r["omega_re"] > 1e-9 * size[id(r)]]
    decaying = [r for r in oscillating if r["omega_im"] > 1e-12 * size[id(r)]]
    damped = [r for r in rows if r["omega_re"] <= 1e-9 * size[id(r)]]
    panels = [(oscillating, "frequency_hz", r"frequency $\mathrm{Re}\,\omega/2\pi$"),
              (oscillating if decaying else [], "quality_factor", r"$Q = \mathrm{Re}\,\omega/2\,\mathrm{Im}\,\omega$"),
              (damped, "omega_im", r"decay rate $\mathrm{Im}\,\omega$, purely damped modes")]
    return [panel for panel in panels if panel[0]] or panels[:1]


def _colours(names: list[str], combinations: list[tuple]):
    """(norm, colour bar label, colour of each combination) of a sweep's outer parameters: a
    scale of the one (in its prefixed unit), or the combinations numbered."""
    from matplotlib import cm, colors

    if len(names) == 1:
        factor, label = parameter_axis(names[0], [c[0] for c in combinations])
        low, high = factor * combinations[0][0], factor * combinations[-1][0]
        scale = colors.LogNorm if scale_for([low, high]) == "log" else colors.Normalize
        norm = scale(low, high if high > low else low + 1)
        return norm, label, {c: cm.viridis(norm(factor * c[0])) for c in combinations}
    norm = colors.Normalize(0, max(len(combinations) - 1, 1))
    label = "combination of " + ", ".join(names) if names else ""
    return norm, label, {c: cm.viridis(norm(i)) for i, c in enumerate(combinations)}


def sweep_figure(rows: list[dict], names: list[str], path: Path, title: str) -> Path:
    """The sweep's modes against its continuation axis (the last of ``names``): frequency
    (Hz) and Q of the oscillating points (Q infinite as a marker on the panel's top edge), the
    decay rate Im omega (1/s) of the purely damped ones (omega = j s), one panel each; line
    style by mode, colour by the other varied parameters (a labelled colour scale for one,
    numbered combinations for several); ``title`` over it (see caption). Failed points are left
    out; certified points that the coupled model marks ``layer-unresolved`` (its series short
    of the Stokes layer) are drawn as faint crosses, off the lines."""
    plt = _pyplot()
    from matplotlib import cm
    from matplotlib.transforms import blended_transform_factory

    inner, outer = names[-1], names[:-1]
    good = [r for r in rows if r["status"] in VALUED]
    panels = sweep_panels(good)
    combinations = sorted({tuple(r[n] for n in outer) for r in rows})
    norm, colour_label, colour_of = _colours(outer, combinations)
    styles = ["-", "--", ":", "-."]
    fig, axes = plt.subplots(len(panels), 1, figsize=(6.4, 2.6 * len(panels) + 1.0), sharex=True, squeeze=False,
                             layout="constrained")
    modes = sorted({r["mode"] for r in rows})
    x_factor, x_label = parameter_axis(inner, [r[inner] for r in rows])
    infinite = []
    for ax, (chosen, column, label) in zip(axes[:, 0], panels):
        finite = [r for r in chosen if np.isfinite(r[column])]
        factor, unit = si_unit(PANEL_UNITS[column], [r[column] for r in finite])
        top = blended_transform_factory(ax.transData, ax.transAxes)
        for combination in combinations:
            for mode in modes:
                mine = [r for r in chosen if r["mode"] == mode and tuple(r[n] for n in outer) == combination]
                sure = [r for r in mine if r["status"] == "ok" and np.isfinite(r[column])]
                faint = [r for r in mine if r["status"] == LAYER_UNRESOLVED and np.isfinite(r[column])]
                off = [x_factor * r[inner] for r in mine if not np.isfinite(r[column])]
                if sure:
                    ax.plot([x_factor * r[inner] for r in sure], [factor * r[column] for r in sure],
                            styles[(mode - 1) % 4], color=colour_of[combination], lw=1.2)
                if faint:
                    ax.plot([x_factor * r[inner] for r in faint], [factor * r[column] for r in faint], "x", ms=3,
                            alpha=0.4, color=colour_of[combination])
                if off:
                    ax.plot(off, [1.0] * len(off), ls="", marker="^", ms=6, mec="k", mew=0.5,
                            color=colour_of[combination], transform=top, clip_on=False)
                    infinite += off
        ax.set_ylabel(f"{label} ({unit_text(unit)})" if unit else label, fontsize=8)
        ax.set_xscale(scale_for([x_factor * r[inner] for r in rows]))
        ax.set_yscale(scale_for([factor * r[column] for r in finite]))
    axes[-1, 0].set_xlabel(x_label)
    handles = [plt.Line2D([], [], color="k", ls=styles[(m - 1) % 4], label=f"mode {m}") for m in modes]
    if any(r["status"] == LAYER_UNRESOLVED for r in good):
        handles.append(plt.Line2D([], [], color="k", ls="", marker="x", ms=3, alpha=0.4,
                                  label="Stokes layer unresolved"))
    if infinite:
        handles.append(plt.Line2D([], [], color="w", mec="k", mew=0.5, ls="", marker="^", ms=6, label=Q_INFINITE))
    axes[0, 0].legend(handles=handles, fontsize=7)
    style(*axes[:, 0])
    if outer:
        bar = fig.colorbar(cm.ScalarMappable(norm=norm, cmap="viridis"), ax=axes[:, 0].tolist())
        bar.set_label(colour_label, fontsize=8)
        style_axis(bar.ax.yaxis)
    fig.suptitle(title, fontsize=8)
    return _save(fig, path, 120)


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
        fig, ax = plt.subplots(figsize=(6, 4), layout="constrained")
        for k in range(result.n.size):
            if (k + 1) % 2 == parity:
                ax.plot(result.values, np.abs(result.omega[:, k]), label=f"order {k + 1} ($n$ = {result.n[k]})")
        ax.set_xscale(scale_for(result.values))
        ax.set_yscale(scale_for(np.abs(result.omega)))
        ax.set_xlabel(parameter_axis("viscosity", result.values)[1])
        ax.set_ylabel(r"$|\omega|$ = decay rate $s$ (1/s)")
        ax.set_title(("odd" if parity else "even") + " orders, tracked from 10 mPa s", fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        style(ax)
        written.append(_save(fig, out / name, 110))
    return written


def _deflection_axes(ax, heights: list, depth: float) -> None:
    """The axes of a Figure 2: Re u (largest |u| = 1) against the height (m) drawn in its
    prefixed unit, the free surface at ``depth`` (m) marked."""
    factor, unit = si_unit("m", np.concatenate(heights))
    ax.axhline(factor * depth, color="tab:blue", lw=0.8, ls="--", label="free surface")
    ax.set_xlabel(r"$\mathrm{Re}\,u$ (largest $|u|$ = 1)")
    ax.set_ylabel(f"height $y$ above the tank's bottom ({unit})")
    ax.legend(fontsize=7)
    style(ax)


def coupled_deflection_figure(path: Path, parameters: TankParameters,
                              modes: list[tuple[int, complex, Deflection]]) -> Path:
    """The paper's Figure 2 from the coupled model: Re u along the beam (its height y, tip to
    clamp) for each (order, omega, beamgen.tank.shapes.Deflection) of ``modes``, with the free
    surface marked."""
    plt = _pyplot()
    p = parameters
    fig, ax = plt.subplots(figsize=(4.4, 5), layout="constrained")
    heights = [p.tank_depth - p.immersion + shape.s for _, _, shape in modes]
    factor, _ = si_unit("m", np.concatenate(heights))
    for (order, omega, shape), height in zip(modes, heights):
        ax.plot(shape.u.real, factor * height, label=f"mode {order}: {omega_text(omega)}")
    ax.set_title("coupled tank model: beam deflection", fontsize=9)
    _deflection_axes(ax, heights, p.tank_depth)
    return _save(fig, path, 110)


def _speed(vx, vy):
    """The speed of the flow drawn (Re of the velocity, as Re psi), its largest 1."""
    speed = np.hypot(np.real(vx), np.real(vy))
    return speed / speed.max() if speed.max() > 0 else speed


SPEED_LABEL = r"speed $|\mathrm{Re}\,\mathbf{v}|$ (largest = 1)"


def _streamlines(ax, x, y, psi, speed, factor: float):
    """Contours of Re psi (the negative ones dashed) over the speed's colour, on x, y (m)
    drawn times ``factor``; the speed's image, for its colour bar."""
    x, y = factor * np.asarray(x), factor * np.asarray(y)
    # the grid's nodes as the image's pixel centres, bilinearly interpolated: the look of Gouraud
    # shading at a fraction of its drawing time
    dx, dy = (x[-1] - x[0]) / (x.size - 1), (y[-1] - y[0]) / (y.size - 1)
    image = ax.imshow(speed, extent=(x[0] - dx / 2, x[-1] + dx / 2, y[0] - dy / 2, y[-1] + dy / 2), origin="lower",
                      interpolation="bilinear", cmap="Oranges", vmin=0.0, vmax=1.0)
    ax.contour(x, y, np.real(psi), levels=20, colors="0.15", linewidths=0.6)
    ax.set_xlim(x[0], x[-1])
    ax.set_ylim(y[0], y[-1])
    ax.set_aspect("equal")
    return image


def coupled_streamline_figures(out: Path, parameters: TankParameters,
                               modes: list[tuple[int, complex, Flow, Deflection]], per_figure: int = 6) -> list[Path]:
    """The paper's Figures 5-8 from the coupled model: for each (order, omega, flow, deflection)
    of ``modes``, the streamlines (contours of Re psi, the negative ones dashed) over the speed
    (a colour bar), and the beam, drawn deflected by Re u (its largest swing a tenth of the
    tank's width) where the mode moves it; ``per_figure`` panels a figure, written as
    streamlines_modes_<first>-<last>.png."""
    plt = _pyplot()
    p = parameters
    factor, unit = si_unit("m", [p.tank_width, p.tank_depth])
    written = []
    for start in range(0, len(modes), per_figure):
        chunk = modes[start:start + per_figure]
        columns = 3
        rows = -(-len(chunk) // columns)
        # fixed margins, not the constrained layout: with 6 panels of ticks it took more than half
        # of a figure's drawing time
        fig, axes = plt.subplots(rows, columns, figsize=(3.2 * columns + 0.8, 3.3 * rows), squeeze=False,
                                 gridspec_kw={"left": 0.06, "right": 0.86, "bottom": 0.1 / rows, "top": 1 - 0.22 / rows,
                                              "wspace": 0.35, "hspace": 0.4})
        for ax, (order, omega, field, shape) in zip(axes.ravel(), chunk):
            image = _streamlines(ax, field.x, field.y, field.psi, _speed(field.vx, field.vy), factor)
            height = p.tank_depth - p.immersion + shape.s
            visible = height <= p.tank_depth
            swing = 0.0 if shape.at_rest else 0.1 * p.tank_width
            ax.plot(factor * (p.position + swing * shape.u.real[visible]), factor * height[visible], color="k", lw=2)
            ax.set_xlabel(f"$x$ ({unit})", fontsize=7)
            ax.set_ylabel(f"$y$ ({unit})", fontsize=7)
            ax.set_title(f"mode {order}: {omega_text(omega)}" + (", beam at rest" if shape.at_rest else ""),
                         fontsize=7)
            ax.tick_params(labelsize=6)
            style(ax)
        for ax in axes.ravel()[len(chunk):]:
            ax.set_axis_off()
        bar = fig.colorbar(image, cax=fig.add_axes((0.89, 0.15, 0.015, 0.7), label="<colorbar>"))
        bar.set_label(SPEED_LABEL, fontsize=7)
        bar.ax.tick_params(labelsize=6)
        fig.suptitle(r"coupled tank model: streamlines (contours of $\mathrm{Re}\,\psi$) and the beam", fontsize=9)
        written.append(_save(fig, out / f"streamlines_modes_{chunk[0][0]}-{chunk[-1][0]}.png", 90))
    return written


def mode_figures(out: Path, parameters: TankParameters | None = None, modes: list[Mode] | None = None) -> list[Path]:
    """Figure 2 (beam deflection of the first two modes that move the beam, each scaled to its
    largest |u| = 1; for the paper's case the odd-n modes leave it at rest) and a streamline
    plot of mode 1 over its speed, from ``modes`` (default: the 12 lowest, solved here)."""
    plt = _pyplot()
    p = parameters or TankParameters()
    modes = modes if modes is not None else solve(p, 12).modes
    out.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(4.4, 5), layout="constrained")
    moving = [(i, m, s) for i, m in enumerate(modes, start=1)
              for s in [mode_shape(p, m.omega, m.n)] if np.abs(s.u).max() > 1e-6][:2]
    heights = [shape.y for _, _, shape in moving] or [np.array([p.tank_depth])]
    factor, _ = si_unit("m", np.concatenate(heights))
    for i, m, shape in moving:
        # mode_shape scales the largest displacement, beam or fluid, to 1: the beam's is 1 here
        u = shape.u / shape.u[np.argmax(np.abs(shape.u))]
        ax.plot(u.real, factor * shape.y, label=f"mode {i}: {omega_text(m.omega)} ($n$ = {m.n})")
    ax.set_title("the paper's equations: beam deflection", fontsize=9)
    _deflection_axes(ax, heights, p.tank_depth)
    written = [_save(fig, out / "figure2_mode_shapes.png", 110)]
    m = modes[0]
    shape = mode_shape(p, m.omega, m.n, grid=121)
    factor, unit = si_unit("m", [p.tank_width, p.tank_depth])
    fig, ax = plt.subplots(figsize=(5.4, 5), layout="constrained")
    image = _streamlines(ax, shape.x_grid, shape.y_grid, shape.psi, _speed(shape.vx, shape.vy), factor)
    ax.plot([factor * p.position] * 2, [factor * (p.tank_depth - p.immersion), factor * p.tank_depth], color="k", lw=2,
            label="beam")
    ax.set_xlabel(f"$x$ ({unit})")
    ax.set_ylabel(f"$y$ ({unit})")
    ax.set_title(rf"streamlines ($\mathrm{{Re}}\,\psi$), mode 1: {omega_text(m.omega)}, $n$ = {m.n}", fontsize=9)
    style(ax)
    fig.colorbar(image, ax=ax, shrink=0.8).set_label(SPEED_LABEL, fontsize=8)
    written.append(_save(fig, out / "streamlines_mode1.png", 110))
    return written


def response_figure(rows: list[dict], found: list, path: Path, title: str, unit: str = "m") -> Path:
    """`beamgen response --plot`: the thermal spectrum over the driven response's modulus and
    phase against frequency (log or linear axes by their range), each mode's root, thermal peak
    and SHO-fit frequencies marked; ``unit``: m for the deflection, rad for the slope;
    ``title`` over it (see caption)."""
    plt = _pyplot()
    f = np.array([r["frequency_hz"] for r in rows])
    factor, f_unit = si_unit("Hz", f)
    fig, (thermal, modulus, phase) = plt.subplots(3, 1, figsize=(7, 8), sharex=True, layout="constrained",
                                                  gridspec_kw={"height_ratios": [2, 2, 1]})
    curves = ((thermal, f"thermal_psd_{unit}2_per_hz"), (modulus, f"driven_abs_{unit}_per_n"),
              (phase, "driven_phase_deg"))
    for axis, column in curves:
        values = [r[column] for r in rows]
        axis.plot(factor * f, values, color="k", lw=1)
        axis.set_xscale(scale_for(f))
        axis.set_yscale(scale_for(values) if axis is not phase else "linear")
    marks = (("root", "root", "C0", "-"), ("thermal_peak", "thermal peak", "C1", "--"),
             ("driven_peak", "driven peak", "C2", ":"), ("sho_fit", "SHO fit", "C3", "-."))
    for key, label, color, style_ in marks:
        for j, resonance in enumerate(found):
            value = getattr(resonance, key).frequency_hz
            if value is not None and f[0] <= value <= f[-1]:
                for axis in (thermal, modulus, phase):
                    axis.axvline(factor * value, color=color, ls=style_, lw=0.8,
                                 label=label if j == 0 and axis is thermal else None)
    symbol = "u" if unit == "m" else r"\theta"
    thermal.set_ylabel(f"thermal PSD $S_{symbol}$ ({unit}$^2$/Hz)")
    modulus.set_ylabel(f"$|{symbol}/F|$ ({unit}/N)")
    phase.set_ylabel(f"phase of ${symbol}/F$ (°)")
    phase.set_xlabel(f"frequency $f$ ({f_unit})")
    thermal.legend(fontsize=8)
    style(thermal, modulus, phase)
    fig.suptitle(title, fontsize=8)
    return _save(fig, path, 120)


def plate_flow_figure(path: Path, parameters: TankParameters, omega: complex, vertical, horizontal,
                      arrows: int = 15) -> Path:
    """A plate model's mode in two planes (beamgen.plate.flow.Flow each): ``vertical``, x-y at
    one z (its first), and ``horizontal``, x-z at one height (its first y). Each panel is the
    speed |Re v| in the plane (largest 1) with arrows of Re v along it (every ``arrows``-th
    node), and the plate where it meets the plane."""
    plt = _pyplot()
    p = parameters
    factor, unit = si_unit("m", [p.tank_width, p.tank_depth, p.effective_tank_length])
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.6), layout="constrained")
    tip = p.tank_depth - p.immersion
    z0, half = p.effective_z_position, p.width / 2
    panels = ((vertical.x, vertical.y, vertical.vx[0], vertical.vy[0], "y", ([p.position] * 2, [tip, p.tank_depth]),
               f"x-y plane at z = {factor * vertical.z[0]:.3g} {unit}"),
              (horizontal.x, horizontal.z, horizontal.vx[:, 0], horizontal.vz[:, 0], "z",
               ([p.position] * 2, [z0 - half, z0 + half]), f"x-z plane at y = {factor * horizontal.y[0]:.3g} {unit}"))
    for ax, (a, b, va, vb, name, plate, title) in zip(axes, panels):
        speed = _speed(va, vb)
        A, B = np.meshgrid(factor * a, factor * b)
        image = ax.pcolormesh(A, B, speed, shading="auto", cmap="Oranges", vmin=0.0, vmax=1.0, rasterized=True)
        step = max(1, a.size // arrows)
        ua, ub = np.real(va)[::step, ::step], np.real(vb)[::step, ::step]
        longest = np.hypot(ua, ub).max() or 1.0  # drawn as 0.9 of the arrows' spacing
        ax.quiver(A[::step, ::step], B[::step, ::step], ua, ub, color="0.2", scale_units="xy", angles="xy",
                  scale=longest / (0.9 * factor * (a[step] - a[0])), width=0.003)
        ax.plot(factor * np.array(plate[0]), factor * np.array(plate[1]), color="k", lw=2.5)
        ax.set_aspect("equal")
        ax.set_xlabel(f"$x$ ({unit})")
        ax.set_ylabel(f"${name}$ ({unit})")
        ax.set_title(title, fontsize=9)
        style(ax)
    fig.colorbar(image, ax=list(axes), shrink=0.8).set_label(SPEED_LABEL, fontsize=8)
    fig.suptitle(f"plate model: the flow of the mode at {omega_text(omega)}", fontsize=10)
    return _save(fig, path, 100)
