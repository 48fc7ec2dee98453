"""The `beamgen` command line (contract in the project's design notes).

    beamgen solve [--model NAME] [--config FILE.toml] [--set NAME=VALUE]... [--modes K] [--hydro 2d|3d|thick] [--json]
    beamgen sweep [--model tank|paper|strip] [--contour R0:R1:I0:I1] --vary NAME=START:STOP:COUNT[:log]...
                  [--out FILE.csv] [--plot FILE.png] [--verify] [--scheduler local|tcp://HOST:PORT] [--workers N]
    beamgen identify --resonance MODE:FREQUENCY_HZ:Q[:SIGMA_F:SIGMA_Q]... [--set NAME=VALUE]... [--hydro H] [--json]
    beamgen identify --spectrum FILE.csv [--window F0:F1] [--averages K] [--temperature T] [--point S]
                     [--observable deflection|slope] [--set NAME=VALUE]... [--hydro H] [--json]
    beamgen response [--set NAME=VALUE]... [--hydro H] [--modes K] [--from HZ --to HZ] [--point S]
                     [--observable deflection|slope] [--temperature T] [--out FILE.csv] [--plot FILE.png] [--json]
    beamgen reproduce [--model tank|paper|plate] [--out FOLDER] [--resolution N] [--points N]
    beamgen regenerate

User errors (bad numbers, unknown names, unreadable files) print one line on stderr and
exit with status 2; an incomplete certificate, or valid input the solver cannot answer, exits 1.
"""

from __future__ import annotations

import argparse
import collections
import json
import math
import sys
from collections.abc import Sequence
from pathlib import Path

from numpy.linalg import LinAlgError

from .config import with_config
from .extras import require
from .parallel import default_workers
from .parameters import CONTAINERS, BeamInFluid, ParameterError, TankParameters, parameter_class
from .spectrum import MODELS, Spectrum, solve

HYDRO_HELP = ("strip: the hydrodynamic function, 2d (Sader's thin blade, default), 3d (Van Eysden & Sader's "
              "plate table) or thick (Brumley, Willcox & Sader's table at thickness/width)")


CONFIG_HELP = ("TOML file of parameters (NAME = VALUE, at the top level or in [beam], [fluid], [tank]) and of "
               "this command's options by their long names (model = \"strip\", modes = 6); the command line wins")


def check_temperature(kelvin: float) -> None:
    if not (math.isfinite(kelvin) and kelvin > 0):
        raise UsageError(f"--temperature must be > 0 K, got {kelvin}")


def check_hydro(model: str, hydro: str) -> None:
    """beamgen.strip.hydrodynamic.check_hydro, imported when a command needs it (it loads SciPy's
    interpolation and the strip's tables, which the other commands do not); the default "2d"
    for another model needs neither."""
    if hydro == "2d" and model != "strip":
        return
    from .strip.hydrodynamic import check_hydro as check

    check(model, hydro)


class UsageError(Exception):
    """A mistake on the command line or in a config file."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # argparse would exit 2 with usage; keep one clear line
        raise UsageError(message)


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="beamgen", description="Vibration of a cantilever partially immersed in a viscous fluid.")
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    solve = commands.add_parser("solve", help="coupled complex frequencies of the paper's case or your own")
    solve.add_argument("--model", default="tank", help="tank (default: the coupled tank model), paper (the paper's "
                                                       "equations as printed), fem, fem3d, plate or strip")
    solve.add_argument("--config", type=Path, help=CONFIG_HELP)
    solve.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="override one parameter")
    solve.add_argument("--modes", type=int, help="number of modes, by |omega| (default 24; strip: up to 24, "
                       "as far as its Gamma holds; plate: beam modes, default 2)")
    solve.add_argument("--n-max", type=int,
                       help="tank: the last index of the kernel's series (default: 200, or more where the "
                            "Stokes layer needs it); paper: the largest fluid wavenumber index searched "
                            "(default: see docs/certification.md); plate: the last x-index kept exactly "
                            "(default 120, or more where the Stokes layer needs it)")
    solve.add_argument("--m-max", type=int, help="plate: the last z-mode kept exactly (default 60, or more where the "
                                                 "Stokes layer needs it)")
    solve.add_argument("--width-basis", type=int, help="plate: basis functions across the plate's width (default 4)")
    solve.add_argument("--symmetry", help="plate: the class of a centred plate's flows, 'beam' (default: f_x even "
                                          "across the width, with the beam's modes), 'odd_z' (f_x odd across it), "
                                          "'odd_x' or 'odd_xz' (f_y and f_z, for a plate centred in x): the last "
                                          "three hold the fluid's own modes alone")
    solve.add_argument("--lowest", type=int, metavar="K",
                       help="plate: the K lowest modes by |omega|, fluid and beam, none missing (in place of "
                            "--modes' boxes about the beam modes)")
    solve.add_argument("--container", help="plate: 'tank' (default, the slip-walled box of the parameters), 'open' "
                                           "(no side walls: the fluid unbounded across, over the bottom at tank_depth) "
                                           "or 'half-space' (open, no bottom)")
    solve.add_argument("--basis", type=int, help="tank: basis functions per force component (default 12); plate: "
                                                 "along the wetted length (default 10)")
    solve.add_argument("--quadrature", type=int,
                       help="tank: Gauss-Jacobi points of the kernel's smooth steady part (default 64)")
    solve.add_argument("--verify", action=argparse.BooleanOptionalAction,
                       help="tank and plate: each mode's residual recomputed at 20 digits in ball arithmetic "
                            "(verified_residual; on by default, ~0.03 s a mode at tank's default resolution, "
                            "about 1 s at plate's)")
    solve.add_argument("--tolerance", type=float,
                       help="tank: the coarsest basis, quadrature and series (of six, 6, 32 and n_max 12 to 16, 128 "
                            "and 50) at which every mode's error estimate is at most this, e.g. 1e-4; in place of "
                            "--basis and --quadrature")
    solve.add_argument("--workers", type=int, help="tank: processes that verify the modes (default: the cores, "
                                                   "from 8 modes on)")
    solve.add_argument("--resolution", type=int, help="fem: cells across the tank width (default 64); fem3d: "
                                                      "elements across it (default 8)")
    solve.add_argument("--order", type=int, help="fem3d: the velocity's polynomial order, 2-4 (default 3)")
    solve.add_argument("--grading", type=int, help="fem3d: levels of geometric refinement at the plate's singular "
                                                   "edges, 0-6 (default 4)")
    solve.add_argument("--no-estimate", action="store_true",
                       help="fem3d, plate: skip each mode's error estimate (its move on a coarser mesh, or at a "
                            "finer resolution)")
    solve.add_argument("--beam-shape", help="fem: the wetted beam as a 'cut' (zero thickness, default) or a 'slot' "
                                            "of its thickness")
    solve.add_argument("--walls", help="fem: the side walls, 'slip' (u.n = 0, no tangential traction; default, as "
                                       "in every model) or 'no-slip' (u = 0)")
    solve.add_argument("--target", help="fem: the modes nearest this omega (rad/s, complex allowed: 240+28j); "
                                        "default 0, the lowest |omega|")
    solve.add_argument("--no-count", action="store_true",
                       help="fem: skip the argument-principle count of the disc (counted: null); the count costs "
                            "2-7x the solve at the default resolution (docs/fem_count.md)")
    solve.add_argument("--contour", metavar="RE_MIN:RE_MAX:IM_MIN:IM_MAX",
                       help="tank, paper, plate: every root in this rectangle (rad/s), instead of the lowest "
                            "--modes")
    solve.add_argument("--shapes", type=int, metavar="POINTS",
                       help="tank, paper, plate, strip: add each mode's shape u(s), s from the tip, at POINTS "
                            "points to --json")
    solve.add_argument("--extrapolate", action="store_true",
                       help="strip: accept modes whose Reynolds number lies outside Sader's fit (1e-6..1e4) or "
                            "a table's rows; with --hydro 3d, extend the table above its largest Re")
    solve.add_argument("--hydro", default="2d", help=HYDRO_HELP)
    solve.add_argument("--json", action="store_true", help="one JSON object on stdout")
    solve.add_argument("--paper-table", action="store_true", help="print the paper's Table 1 beside the modes")
    sweep = commands.add_parser("sweep", help="modes tracked over a grid of parameters")
    sweep.add_argument("--model", default="tank", help="tank (default), paper, strip, fem3d or plate (their beam "
                                                       "modes)")
    sweep.add_argument("--config", type=Path, help=CONFIG_HELP)
    sweep.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="override one parameter")
    sweep.add_argument("--vary", action="append", default=[], metavar="NAME=START:STOP:COUNT[:log]",
                       help="a range; the grid is their product, continued along the last one")
    sweep.add_argument("--modes", type=int, default=5, help="modes tracked (default 5)")
    sweep.add_argument("--contour", metavar="RE_MIN:RE_MAX:IM_MIN:IM_MAX",
                       help="tank: track every mode in this rectangle (rad/s) at the first point, in place of "
                            "the lowest --modes")
    sweep.add_argument("--hydro", default="2d", help=HYDRO_HELP)
    sweep.add_argument("--container", help="plate: 'tank' (default), 'open' (no side walls, over the bottom at "
                                           "tank_depth) or 'half-space' (open, no bottom)")
    sweep.add_argument("--resolution", type=int, help="fem3d: elements across the tank (default 8)")
    sweep.add_argument("--order", type=int, help="fem3d: the velocity's polynomial order, 2-4 (default 2)")
    sweep.add_argument("--grading", type=int, help="fem3d: grading levels at the plate's singular edges (default 2)")
    sweep.add_argument("--out", type=Path, help="table, one row per point and mode (.csv, or .parquet with pyarrow)")
    sweep.add_argument("--plot", type=Path, help="PNG of the tracked modes' frequency and Q (or decay rate) "
                                                 "against the last --vary (needs matplotlib)")
    sweep.add_argument("--quiet", action="store_true", help="no progress bar")
    sweep.add_argument("--scheduler", help="run on Dask: 'local' (a LocalCluster) or tcp://HOST:PORT")
    sweep.add_argument("--workers", type=int, help="with --scheduler local: worker processes; with --verify alone: "
                       "verifying processes (default: the cores)")
    sweep.add_argument("--verify", action="store_true", help="a residual column: each root's residual recomputed "
                       "in high precision, in parallel over the grid's points")
    identify = commands.add_parser("identify", help="fluid density and viscosity from measured resonances "
                                                    "(strip model, or the coupled tank model)")
    identify.add_argument("--model", default="strip", choices=("strip", "tank"),
                          help="strip (default: the beam in open fluid) or tank (the coupled tank model: the beam "
                               "in its tank, mode k the beam mode about its k-th frequency in vacuo)")
    identify.add_argument("--resonance", action="append", default=[], metavar="MODE:FREQUENCY_HZ:Q[:SIGMA_F:SIGMA_Q]",
                          help="a measured resonance; default sigmas 1e-4 f and 1e-2 Q")
    identify.add_argument("--config", type=Path, help=CONFIG_HELP)
    identify.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="a beam parameter")
    identify.add_argument("--spectrum", type=Path, metavar="FILE.csv",
                          help="a measured thermal spectrum of the tip (columns frequency_hz,psd; a header line) "
                               "in place of --resonance")
    identify.add_argument("--window", metavar="F0:F1", help="with --spectrum: fit only F0 <= f <= F1 (Hz)")
    identify.add_argument("--averages", type=float,
                          help="with --spectrum: spectra averaged per bin (default: estimated from the scatter)")
    identify.add_argument("--temperature", type=float, default=293.15, help="with --spectrum: K (default 293.15)")
    identify.add_argument("--point", type=float, default=0.0, help="with --spectrum: where it was read, m from the tip")
    identify.add_argument("--observable", default="deflection", choices=("deflection", "slope"),
                          help="with --spectrum: of the deflection (default) or of the slope (optical lever)")
    identify.add_argument("--hydro", default="2d", help=HYDRO_HELP)
    identify.add_argument("--json", action="store_true", help="one JSON object on stdout")
    response = commands.add_parser("response", help="thermal and driven spectra of the strip model, and what f "
                                                    "and Q each definition gives")
    response.add_argument("--config", type=Path, help=CONFIG_HELP)
    response.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="override one parameter")
    response.add_argument("--hydro", default="2d", help=HYDRO_HELP)
    response.add_argument("--modes", type=int, default=2, help="modes whose f and Q are reported (default 2)")
    response.add_argument("--from", dest="f_from", type=float, help="lowest frequency, Hz (default: mode 1's / 10)")
    response.add_argument("--to", dest="f_to", type=float, help="highest frequency, Hz (default: 2x the last mode's)")
    response.add_argument("--points", type=int, default=2000, help="log-spaced frequencies (default 2000)")
    response.add_argument("--point", type=float, default=0.0,
                          help="where the spectra are read, m from the tip (default 0); the drive is at the tip")
    response.add_argument("--temperature", type=float, default=293.15, help="K (default 293.15)")
    response.add_argument("--observable", default="deflection", choices=("deflection", "slope"),
                          help="the deflection (m, default) or its slope (rad, what an optical lever reads)")
    response.add_argument("--out", type=Path, help="CSV, one row per frequency")
    response.add_argument("--plot", type=Path, help="PNG of the thermal spectrum and the driven response")
    response.add_argument("--json", action="store_true", help="one JSON object on stdout (not the rows)")
    reproduce = commands.add_parser("reproduce", help="every comparison with the paper into one folder")
    reproduce.add_argument("--out", type=Path, default=Path("paper_comparison"),
                           help="folder (default paper_comparison)")
    reproduce.add_argument("--resolution", type=int, default=64, help="FEM cells across the tank (default 64)")
    reproduce.add_argument("--model", default="tank", help="tank (the coupled model, default), paper, or plate (the "
                                                        "3-D plate model: its 2-D limit and the cube tank)")
    reproduce.add_argument("--points", type=int, default=None,
                           help="points of the sweep: the tank model's beam modes over 0.02-2 Pa s (default "
                                "30 viscosities), the paper model's 10 lowest over 0.01-2 Pa s (default 200), "
                                "the plate's beam mode 1 over tank_length (default 8)")
    commands.add_parser("regenerate", help="rewrite generated/ from the derivation (needs SymPy)")
    parser.set_defaults(commands=commands.choices)  # each command's parser, for its --config file
    return parser


def check_outputs(table: Path | None, plot: Path | None) -> None:
    """What writing ``table`` (--out: .parquet needs pyarrow) and ``plot`` (--plot: the plot
    extra) needs, checked before any work."""
    if plot is not None:
        require("plot", "--plot")
    if table is not None and table.suffix == ".parquet":
        require("pyarrow", "--out *.parquet")


def parse_value(name: str, text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise UsageError(f"--set {name}: {text!r} is not a number") from None
    if not math.isfinite(value):
        raise UsageError(f"--set {name}: value must be finite, got {text}")
    return value


def load_parameters(args: argparse.Namespace, settings: Sequence[str], kind: type[BeamInFluid] = TankParameters):
    """The parameters of --config's file (beamgen.config) overridden by ``settings`` (NAME=VALUE)."""
    values = dict(getattr(args, "config_parameters", {}))
    for item in settings:
        name, sep, text = item.partition("=")
        if not sep or not name:
            raise UsageError(f"--set expects NAME=VALUE, got {item!r}")
        values[name.strip()] = parse_value(name.strip(), text.strip())
    return kind.from_mapping(values)


def run_solve(args: argparse.Namespace) -> int:
    if args.model not in MODELS:
        raise UsageError(f"unknown model {args.model!r}; available: {', '.join(MODELS)}")
    if args.modes is not None and args.modes < 1:
        raise UsageError(f"--modes must be >= 1, got {args.modes}")
    if args.n_max is not None and args.n_max < 1:
        raise UsageError(f"--n-max must be >= 1, got {args.n_max}")
    if args.paper_table and args.model not in ("tank", "paper"):
        raise UsageError("--paper-table applies to --model tank or paper only")
    if args.shapes is not None and (args.model in ("fem", "fem3d") or not args.json
                                    or not 2 <= args.shapes <= 10_000):
        raise UsageError("--shapes POINTS (2..10000) goes with --json and --model tank, paper, plate or strip")
    if args.extrapolate and args.model != "strip":
        raise UsageError("--extrapolate applies to --model strip only")
    check_hydro(args.model, args.hydro)
    if args.contour is not None and args.model not in ("tank", "paper", "plate"):
        raise UsageError("--contour applies to --model tank, paper or plate only")
    if args.model not in ("fem", "fem3d") and ((args.resolution, args.target, args.beam_shape, args.walls)
                                               != (None,) * 4 or args.no_count):
        raise UsageError("--resolution, --target, --beam-shape, --walls and --no-count apply to --model fem or fem3d "
                         "only (the tank and paper models' series need slip side walls)")
    if args.model != "fem3d" and (args.order, args.grading) != (None, None):
        raise UsageError("--order and --grading apply to --model fem3d only")
    if args.no_estimate and args.model not in ("fem3d", "plate"):
        raise UsageError("--no-estimate applies to --model fem3d or plate only")
    if args.n_max is not None and args.model not in ("tank", "paper", "plate"):
        raise UsageError("--n-max applies to --model tank, paper or plate only")
    if args.model != "plate" and (args.m_max, args.width_basis, args.container, args.symmetry,
                                  args.lowest) != (None,) * 5:
        raise UsageError("--m-max, --width-basis, --container, --symmetry and --lowest apply to --model plate only")
    if args.basis is not None and args.model not in ("tank", "plate"):
        raise UsageError("--basis applies to --model tank or plate only")
    if args.model != "tank" and (args.quadrature, args.workers, args.tolerance) != (None,) * 3:
        raise UsageError("--quadrature, --tolerance and --workers apply to --model tank only")
    if args.model not in ("tank", "plate") and args.verify is not None:
        raise UsageError("--verify/--no-verify apply to --model tank or plate only")
    if args.model in ("fem", "fem3d"):
        require(args.model, f"--model {args.model}")
    parameters = load_parameters(args, args.set, parameter_class(args.model))
    paper_case = TankParameters().to_dict()
    changed = [f"{k}={v:g}" for k, v in parameters.to_dict().items() if v != paper_case.get(k)]
    if args.paper_table and changed:
        raise UsageError(f"--paper-table sets Table 1 beside the paper's case only; these differ: {', '.join(changed)}")
    contour = None if args.contour is None else parse_contour(args.contour)
    options = {"tank": {"contour": contour, "basis": args.basis, "quadrature": args.quadrature, "n_max": args.n_max,
                        "tolerance": args.tolerance,
                        "verify": args.verify is not False,
                        # the command is a guarded main module, so processes may be spawned from it
                        "workers": args.workers if args.workers is not None else default_workers()},
               "paper": {"n_max": args.n_max, "contour": contour},
               "fem": {"resolution": args.resolution, "target": parse_target(args.target),
                       "beam_shape": args.beam_shape, "count": not args.no_count, "walls": args.walls or "slip"},
               "fem3d": {"resolution": args.resolution, "order": args.order, "grading": args.grading,
                         "target": parse_target(args.target), "beam_shape": args.beam_shape,
                         "count": not args.no_count, "walls": args.walls or "slip", "estimate": not args.no_estimate},
               "plate": {"contour": contour, "basis": args.basis, "width_basis": args.width_basis, "n_max": args.n_max,
                         "m_max": args.m_max, "estimate": not args.no_estimate,
                         "container": args.container or "tank", "symmetry": args.symmetry or "beam",
                         "lowest": args.lowest, "verify": args.verify is not False},
               "strip": {"extrapolate": args.extrapolate, "hydro": args.hydro}}[args.model]
    spectrum = solve(parameters, model=args.model, modes=args.modes, **options)
    if args.json:
        document = spectrum.to_dict()
        if args.shapes:
            for entry, shape in zip(document["modes"], mode_shapes(spectrum, args.shapes)):
                entry["shape"] = shape
        print(json.dumps(document, indent=2))
    else:
        print_table(spectrum.modes, spectrum.summary, args.paper_table)
    certificate = spectrum.certificate
    if spectrum.incomplete:
        print(f"beamgen: incomplete: counted {certificate['counted']}, found {certificate['found']}"
              + (f" and {certificate['uncoupled']} tank modes the beam does not feel" if certificate.get("uncoupled")
                 else "")
              + ("" if certificate.get("count_resolved", True) else " (the count is unresolved)"), file=sys.stderr)
        return 1
    return 0


def parse_contour(text: str):
    from .roots import Box

    parts = text.split(":")
    try:
        x0, x1, y0, y1 = (float(v) for v in parts)
    except ValueError:
        raise UsageError(f"--contour expects RE_MIN:RE_MAX:IM_MIN:IM_MAX in rad/s, got {text!r}") from None
    if not all(math.isfinite(v) for v in (x0, x1, y0, y1)) or x0 >= x1 or y0 >= y1:
        raise UsageError(f"--contour {text!r}: need finite RE_MIN < RE_MAX and IM_MIN < IM_MAX")
    return Box(x0, x1, y0, y1)


def mode_shapes(spectrum: Spectrum, points: int) -> list[dict]:
    """The JSON entry of each mode's shape: distance from the tip s and the deflection u there
    (tank: also whether the mode leaves the beam at rest, where u is 0)."""
    parameters = spectrum.parameters
    if spectrum.model == "tank":
        from .tank import dry
        from .tank.operator import Operator, Resolution
        from .tank.shapes import deflection

        settings = spectrum.settings
        if parameters.immersion == 0:  # the beam out of the fluid: the cantilever's shapes, or at rest
            shapes = [dry.deflection(parameters, m, points) for m in spectrum.modes]
        else:
            operator = Operator(parameters, Resolution(settings["basis"], settings["quadrature"], settings["n_max"],
                                                       cut=settings["rest_cut"],
                                                       per_decade=settings["rest_per_decade"]))
            shapes = [deflection(operator, m.omega, points) for m in spectrum.modes]
        return [{"s": d.s.tolist(), "u_re": d.u.real.tolist(), "u_im": d.u.imag.tolist(), "beam_at_rest": d.at_rest}
                for d in shapes]
    if spectrum.model == "plate":
        from .plate.operator import Operator
        from .plate.shapes import deflection

        solution, operators = spectrum.native, {}
        shapes = []
        for m in spectrum.modes:  # each mode at the resolution of the box that found it
            resolution = next(r for box, r in zip(solution.boxes, solution.resolutions)
                              if box.contains(m.omega, 1e-9 * box.size))
            operator = operators.get(resolution) or operators.setdefault(
                resolution, Operator(parameters, resolution, solution.container, solution.symmetry))
            shapes.append(deflection(operator, m.omega, points))
        return [{"s": d.s.tolist(), "u_re": d.u.real.tolist(), "u_im": d.u.imag.tolist(), "beam_at_rest": d.at_rest}
                for d in shapes]
    entries = []
    for m in spectrum.modes:
        if spectrum.model == "paper":
            from .paper.shapes import mode_shape

            paper = mode_shape(parameters, m.omega, m.n, points)
            s, u = paper.y - (parameters.tank_depth - parameters.immersion), paper.u
        else:
            from .strip.model import shape

            s, u = shape(parameters, m, points)
        entries.append({"s": s.tolist(), "u_re": u.real.tolist(), "u_im": u.imag.tolist()})
    return entries


def parse_target(text: str | None) -> complex:
    if text is None:
        return 0j
    try:
        value = complex(text.replace(" ", ""))
    except ValueError:
        raise UsageError(f"--target: {text!r} is not a number (rad/s, e.g. 633 or 240+28j)") from None
    if not (math.isfinite(value.real) and math.isfinite(value.imag)):
        raise UsageError(f"--target must be finite, got {text}")
    return value


def run_sweep(args: argparse.Namespace) -> int:
    from .grid import Vary, check_corners, run
    from .table import write_table

    if args.model not in ("tank", "paper", "strip", "fem3d", "plate"):
        raise UsageError(f"sweep supports --model tank, paper, strip, fem3d or plate, got {args.model!r}")
    mesh = fem3d_mesh(args)
    if args.contour is not None and args.model != "tank":
        raise UsageError("sweep --contour applies to --model tank only")
    check_hydro(args.model, args.hydro)
    contour = None if args.contour is None else parse_contour(args.contour)
    if not args.vary:
        raise UsageError("sweep needs at least one --vary NAME=START:STOP:COUNT[:log]")
    if not 1 <= args.modes <= 50:
        raise UsageError(f"--modes must be in [1, 50] for a sweep, got {args.modes}")
    known = set(parameter_class(args.model)().to_dict())
    ranges = [Vary.parse(text, known) for text in args.vary]
    names = [r.name for r in ranges]
    if len(set(names)) != len(names):
        raise UsageError(f"--vary names a parameter twice: {', '.join(names)}")
    # the varied values replace the base point's before it is checked (a default immersion
    # longer than a --set length is no objection to a sweep that varies the immersion)
    base = load_parameters(args, [*args.set, *(f"{r.name}={float(r.values[0])!r}" for r in ranges)],
                           parameter_class(args.model))
    if args.container is not None and args.model != "plate":
        raise UsageError("sweep --container applies to --model plate only")
    container = args.container or "tank"
    if container not in CONTAINERS:
        raise UsageError(f"--container must be one of {', '.join(CONTAINERS)}, got {container!r}")
    check_corners(base, ranges, args.model, container)
    check_outputs(args.out, args.plot)
    if args.scheduler is not None:
        require("dask", "--scheduler")
    for out in (args.out, args.plot):
        if out is not None and not out.parent.exists():
            raise UsageError(f"cannot write {out}: folder {out.parent} does not exist")
    if args.workers is not None and ((args.scheduler != "local" and not args.verify) or args.workers < 1):
        raise UsageError("--workers N (N >= 1) goes with --scheduler local or --verify")
    if args.scheduler not in (None, "local") and not args.scheduler.startswith("tcp://"):
        raise UsageError(f"--scheduler must be 'local' or tcp://HOST:PORT, got {args.scheduler!r}")
    from tqdm import tqdm

    total = math.prod(len(r.values) for r in ranges)
    with tqdm(total=total, unit="point", disable=args.quiet or not sys.stderr.isatty()) as bar:
        workers = args.workers if args.workers is not None or args.scheduler else default_workers()
        rows = run(args.model, base, ranges, args.modes, args.scheduler, workers, bar.update, contour, args.hydro,
                   args.verify, mesh, container)
    if args.out:
        write_table(rows, args.out)
    if args.plot:
        fixed = {k: v for k, v in base.to_dict().items() if k not in names}
        from .figures import caption, sweep_figure

        sweep_figure(rows, names, args.plot, caption(f"beamgen sweep, model {args.model}; fixed:", fixed))
    tally = collections.Counter(r["status"] for r in rows if r["status"] != "ok")
    failures = ", ".join(f"{count} {status}" for status, count in sorted(tally.items())) or "none failed"
    print(f"sweep: {len(rows)} rows ({total} points x {len(rows) // total if total else 0} modes), {failures}"
          + written(args.out, args.plot))
    return 0


def fem3d_mesh(args: argparse.Namespace):
    """sweep's fem3d mesh (beamgen.fem3d.track.Mesh3d) from --resolution, --order and --grading,
    each checked; None for the other models, which refuse those options. fem3d refuses --verify."""
    given = (args.resolution, args.order, args.grading)
    if args.model != "fem3d":
        if given != (None,) * 3:
            raise UsageError("sweep --resolution, --order and --grading apply to --model fem3d only")
        return None
    require("fem3d", "sweep --model fem3d")
    if args.verify:
        raise UsageError("sweep --verify does not apply to --model fem3d: its residual is each mode's backward error")
    from .fem3d.track import Mesh3d

    mesh = Mesh3d(*(value if value is not None else default
                    for value, default in zip(given, (Mesh3d.resolution, Mesh3d.order, Mesh3d.grading))))
    for name, value, low, high in (("--resolution", mesh.resolution, 2, 64), ("--order", mesh.order, 2, 4),
                                   ("--grading", mesh.grading, 0, 6)):
        if not low <= value <= high:
            raise UsageError(f"sweep {name} must be in [{low}, {high}], got {value}")
    return mesh


def written(*paths: Path | None) -> str:
    """'; wrote A and B' of the files written, or ''."""
    done = [str(p) for p in paths if p is not None]
    return f"; wrote {' and '.join(done)}" if done else ""


def run_response(args: argparse.Namespace) -> int:
    import numpy as np

    from .strip.response import DEFINITIONS, OBSERVABLES, resonances, spectrum_rows
    from .table import write_table

    check_hydro("strip", args.hydro)
    check_temperature(args.temperature)
    if not 1 <= args.modes <= 20:
        raise UsageError(f"--modes must be in [1, 20] for a response, got {args.modes}")
    if not 2 <= args.points <= 1_000_000:
        raise UsageError(f"--points must be in [2, 1000000], got {args.points}")
    for out in (args.out, args.plot):
        if out is not None and not out.parent.exists():
            raise UsageError(f"cannot write {out}: folder {out.parent} does not exist")
    check_outputs(args.out, args.plot)
    beam = load_parameters(args, args.set, parameter_class("strip"))
    found = resonances(beam, args.modes, args.temperature, args.hydro, args.point, args.observable)
    low = args.f_from if args.f_from is not None else found[0].root.frequency_hz / 10
    high = args.f_to if args.f_to is not None else 2 * found[-1].root.frequency_hz
    if not (math.isfinite(low) and math.isfinite(high) and 0 < low < high):
        raise UsageError(f"--from and --to must satisfy 0 < from < to, got {low:g} and {high:g} Hz")
    rows = spectrum_rows(beam, np.geomspace(low, high, args.points), args.temperature, args.hydro, args.point,
                         args.observable)
    if args.out:
        write_table(rows, args.out)
    if args.plot:
        from .figures import caption, quantity, response_figure

        title = caption(f"beamgen response, strip model, Gamma {args.hydro}, driven at the tip, {args.observable} read "
                        f"at {quantity(args.point, 'm')} from it;", {"temperature": args.temperature, **beam.to_dict()})
        response_figure(rows, found, args.plot, title, OBSERVABLES[args.observable][1])
    if args.json:
        print(json.dumps({"model": "strip", "hydro": args.hydro, "parameters": beam.to_dict(),
                          "temperature": args.temperature, "point": args.point, "observable": args.observable,
                          "definitions": DEFINITIONS, "resonances": [r.to_dict() for r in found]}, indent=2))
        return 0
    print("mode  definition     f (Hz)          Q")
    for r in found:
        for key, label in DEFINITIONS.items():
            d = getattr(r, key)
            f = "-" if d.frequency_hz is None else f"{d.frequency_hz:.6g}"
            q = "-" if d.quality_factor is None else f"{d.quality_factor:.4g}"
            print(f"{r.mode:>4}  {key:<13} {f:>10} {q:>10}   {label}")
    print(f"{len(rows)} frequencies {low:.4g}..{high:.4g} Hz" + written(args.out, args.plot))
    return 0


def run_reproduce(args: argparse.Namespace) -> int:
    from .reproduce import reproduce

    if not 4 <= args.resolution <= 512:
        raise UsageError(f"--resolution must be in [4, 512], got {args.resolution}")
    if args.model not in ("tank", "paper", "plate"):
        raise UsageError(f"reproduce supports --model tank, paper or plate, got {args.model!r}")
    if args.points is not None and not 2 <= args.points <= 10_000:
        raise UsageError(f"--points must be in [2, 10000], got {args.points}")
    if args.out.exists() and not args.out.is_dir():
        raise UsageError(f"--out {args.out} exists and is not a folder")
    require("plot", "reproduce (its figures)")
    files = reproduce(args.out, args.resolution, args.points, args.model)
    print(f"reproduce: wrote {len(files)} files to {args.out}")
    return 0


def run_identify_spectrum(args: argparse.Namespace, beam) -> int:
    from .strip.spectrum_fit import MeasuredSpectrum, Reading, identify_spectrum

    if args.resonance:
        raise UsageError("identify takes --resonance or --spectrum, not both")
    check_temperature(args.temperature)
    measured = MeasuredSpectrum.read(args.spectrum)
    if args.window is not None:
        try:
            low, high = (float(v) for v in args.window.split(":"))
        except ValueError:
            raise UsageError(f"--window expects F0:F1 in Hz, got {args.window!r}") from None
        if not 0 <= low < high:
            raise UsageError(f"--window F0:F1 needs 0 <= F0 < F1, got {args.window!r}")
        measured = measured.window(low, high)
    reading = Reading(args.temperature, args.hydro, args.point, args.observable)
    result = identify_spectrum(beam, measured, reading, args.averages)
    if args.json:
        print(json.dumps({"model": "strip", "hydro": args.hydro, "parameters": beam.to_dict(),
                          "temperature": args.temperature, "point": args.point, "observable": args.observable,
                          **result.to_dict()}, indent=2))
        return 0
    squared, unit, prefix = ("rad^2/Hz", "urad", 1e6) if args.observable == "slope" else ("m^2/Hz", "nm", 1e9)
    for name, e, unit_of in (("rho_fluid", result.rho_fluid, "kg/m^3"), ("viscosity", result.viscosity, "Pa s"),
                             ("scale", result.scale, f"data units per {squared}")):
        print(f"{name:>10} = {e.value:.6g} {unit_of}   95% interval [{e.low:.6g}, {e.high:.6g}]")
    a = result.scale
    if a.low * (1 - 1e-9) <= 1 <= a.high * (1 + 1e-9):
        print(f"{'':>10}   the data are in {squared}")
    else:
        sensitivity = prefix / math.sqrt(a.value)
        print(f"{'':>10}   for data in V^2/Hz, a sensitivity 1/sqrt(scale) = {sensitivity:.4g} {unit}/V")
    floor = result.floor
    print(f"{'floor':>10} " + (f"< {floor.high:.3g} data units (95% upper limit: the data show no floor)"
                               if result.floor_upper_limit else
                               f"= {floor.value:.6g} data units   95% interval [{floor.low:.6g}, {floor.high:.6g}]"))
    source = "estimated from the scatter" if result.averages_estimated else "given"
    smooth = "; no periodogram scatters this little: noise-free or smoothed data" if result.scatter < 1e-3 else ""
    print(f"averages K = {result.averages:.3g} ({source}: the data scatter {result.scatter:.2g} rms about the model"
          f"{smooth})")
    print(f"{result.points} bins, maximum likelihood of the averaged periodogram (strip model, Gamma {args.hydro})")
    return 0


def fit_entries(result) -> dict:
    """The JSON entries of an identification (beamgen.fluid_fit.Identification) common to the
    models: the estimates (no interval where the model does not fit), chi^2 (null where the fit
    ran off to fluids no mode continues to), its degrees of freedom and probability."""
    def estimate(e) -> dict:
        return e.to_dict() if result.fits else {"value": e.value, "low": None, "high": None}

    return {"rho_fluid": estimate(result.rho_fluid), "viscosity": estimate(result.viscosity),
            "chi2": result.chi2 if math.isfinite(result.chi2) else None,
            "degrees_of_freedom": result.degrees_of_freedom, "probability": result.probability,
            "fits": result.fits, "resonances": result.resonances}


def misfit_text(result, note: str = "") -> str:
    """chi^2 over its degrees of freedom and its probability, ``note`` inside the parentheses."""
    return (f"chi^2 = {result.chi2:.3g} over {result.degrees_of_freedom} degrees of freedom "
            f"(probability {result.probability:.2g}{note})")


def print_fit(result, model: str) -> None:
    """The estimates with their intervals, and the misfit."""
    for name, e, unit in (("rho_fluid", result.rho_fluid, "kg/m^3"), ("viscosity", result.viscosity, "Pa s")):
        print(f"{name:>10} = {e.value:.6g} {unit}   95% interval [{e.low:.6g}, {e.high:.6g}]")
    print(f"misfit {misfit_text(result, '; ' + model)}")


def run_identify_tank(args: argparse.Namespace, parameters) -> int:
    from .fluid_fit import Resonance
    from .tank.identify import identify

    if args.spectrum is not None or (args.window, args.averages, args.point, args.observable) != (
            None, None, 0.0, "deflection"):
        raise UsageError("--spectrum, --window, --averages, --point and --observable go with --model strip")
    result = identify(parameters, [Resonance.parse(text) for text in args.resonance])
    if args.json:
        print(json.dumps({"model": "tank", "parameters": parameters.to_dict(), **fit_entries(result),
                          "certificate": result.certificate or None}, indent=2))
        return 0 if result.fits else 1
    if not result.fits:
        print(f"beamgen: the tank model cannot fit these resonances: {misfit_text(result)}", file=sys.stderr)
        return 1
    print_fit(result, "coupled tank model")
    for mode in result.certificate["modes"]:
        omega = complex(mode["omega_re"], mode["omega_im"])
        box = mode["box"]
        print(f"mode {mode['mode']}: {omega.real / (2 * math.pi):.6g} Hz, Q {omega.real / (2 * omega.imag):.5g} at the "
              f"estimate; certified: the argument principle counted {mode['counted']} zero(s) of F, found "
              f"{mode['found']}, in {box['re_min']:.4g}:{box['re_max']:.4g}:{box['im_min']:.4g}:{box['im_max']:.4g}, "
              f"one beam mode; " + ("not verified (its balls stay too wide)" if mode["verified_residual"] is None
                                    else f"verified residual {mode['verified_residual']:.1e}"))
    return 0


def run_identify(args: argparse.Namespace) -> int:
    from .strip.identify import Resonance, identify, relabellings

    check_hydro(args.model, args.hydro)
    beam = load_parameters(args, args.set, parameter_class(args.model))
    if args.model == "tank":
        return run_identify_tank(args, beam)
    if args.spectrum is not None:
        return run_identify_spectrum(args, beam)
    if (args.window, args.averages, args.point, args.observable) != (None, None, 0.0, "deflection"):
        raise UsageError("--window, --averages, --point and --observable go with --spectrum")
    resonances = [Resonance.parse(text) for text in args.resonance]
    result = identify(beam, resonances, args.hydro)
    others = [] if result.fits else relabellings(beam, resonances, args.hydro)
    if args.json:
        print(json.dumps({"model": "strip", "hydro": args.hydro, "parameters": beam.to_dict(), **fit_entries(result),
                          "modes_outside_fit_range": list(result.outside_fit),
                          "relabelled": [{"resonances": [r.text() for r in data], "chi2": fit.chi2}
                                         for data, fit in others]}, indent=2))
        return 0 if result.fits else 1
    if not result.fits:
        hint = (f"; numbered by frequency as {', '.join(str(r.k) for r in others[0][0])} they fit "
                f"(chi^2 = {others[0][1].chi2:.3g}): " + " ".join(f"--resonance {r.text()}" for r in others[0][0])
                if others else "; no other numbering of these modes fits either")
        print(f"beamgen: the strip model cannot fit these resonances: {misfit_text(result)}{hint}", file=sys.stderr)
        return 1
    print_fit(result, "strip model")
    if result.outside_fit:
        from .strip.hydrodynamic import fit_range

        low, high = fit_range(args.hydro)
        print(f"note: modes {list(result.outside_fit)} lie outside {low:.3g} <= Re <= {high:.3g}, where their "
              f"Gamma was fitted or tabulated; it is extrapolated there")
    return 0


def print_table(modes, footer: str, paper_table: bool) -> None:
    """The modes as a text table whose columns are as wide as their widest value (an AFM beam's
    |omega| of 1e6 rad/s included), right-aligned, one space apart."""
    from .paper.table1 import TABLE1_FEM, TABLE1_PRESENT

    header = ["#", "n", "Re omega", "Im omega", "|omega|", "f (Hz)", "Q", "kind", "residual"]
    rows = []
    for i, m in enumerate(modes, start=1):
        rows.append([str(i), "-" if m.n is None else str(m.n), f"{m.omega.real:.4f}", f"{m.omega.imag:.4f}",
                     f"{abs(m.omega):.4f}", f"{m.frequency_hz:.3f}",
                     f"{m.quality_factor:.3f}" if math.isfinite(m.quality_factor) else "inf",
                     m.kind or m.provisional_kind, f"{m.residual:.1e}"])
    if paper_table:
        header += ["|", "Table 1 Present", "FEM"]
        rows = [row + (["|", f"{TABLE1_PRESENT[i]:.2f}", f"{TABLE1_FEM[i]:.2f}"] if i < len(TABLE1_PRESENT)
                       else []) for i, row in enumerate(rows)]
    # the widths of today's paper case as the least, so that its table reads as it always has
    widths = [max(least, *(len(row[c]) for row in rows if c < len(row))) if rows else least
              for c, least in enumerate([3, 3, 12, 12, 10, 9, 8, 6, 9, 1, 15, 7][:len(header)])]
    widths = [max(w, len(h)) for w, h in zip(widths, header)]
    for row in [header, *rows]:
        print(" ".join(value.rjust(w) for value, w in zip(row, widths)))
    print(footer)


def run_regenerate() -> int:
    require("derive", "regenerate")
    from .codegen.regenerate import main as regenerate

    return regenerate()


def main(argv: Sequence[str] | None = None) -> int:
    try:
        words = list(sys.argv[1:] if argv is None else argv)
        args = build_parser().parse_args(words)
        if getattr(args, "config", None) is not None:
            args = with_config(args.commands[args.command], args.command, words[1:], args)
        if args.command == "solve":
            return run_solve(args)
        if args.command == "identify":
            return run_identify(args)
        if args.command == "sweep":
            return run_sweep(args)
        if args.command == "reproduce":
            return run_reproduce(args)
        if args.command == "response":
            return run_response(args)
        return run_regenerate()
    except (UsageError, ParameterError) as exc:
        print(f"beamgen: error: {exc}", file=sys.stderr)
        return 2
    except (ArithmeticError, RuntimeError, LinAlgError) as exc:  # valid input the solver could not answer
        # (RuntimeError: a contour the argument principle could not resolve, beamgen.roots.ContourError)
        print(f"beamgen: solver failed: {str(exc).splitlines()[0] if str(exc) else type(exc).__name__}",
              file=sys.stderr)
        return 1


if __name__ == "__main__":
    raise SystemExit(main())
