"""One result type for every model, and :func:`solve`, the public entry point that the CLI's
``beamgen solve`` is a thin layer over."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace
from functools import partial
from typing import Any

import numpy as np

from .parameters import CONTAINERS, ParameterError, StripParameters, TankParameters, parameter_class

MODELS = {"tank": "the coupled tank model (no slip on both faces, every wavenumber coupled)",
          "paper": "the analytic model of Abassi et al. (2016), its equations as printed",
          "fem": "the finite-element reference (scikit-fem)",
          "fem3d": "the 3-D finite-element reference, a beam of finite width in a box tank (NGSolve)",
          "plate": "the 3-D coupled model of a plate in a slip-walled box tank (its beam modes)",
          "strip": "Sader's hydrodynamic-function model of a beam in open fluid"}
# The options each model accepts beside its parameters (solve's keyword arguments).
OPTIONS = {"tank": ("contour", "basis", "quadrature", "n_max", "verify", "workers", "tolerance"),
           "paper": ("n_max", "contour"),
           "fem": ("resolution", "target", "beam_shape", "count", "walls"),
           "fem3d": ("resolution", "order", "grading", "target", "beam_shape", "count", "walls", "estimate"),
           "plate": ("contour", "basis", "width_basis", "n_max", "m_max", "estimate", "container", "symmetry",
                     "lowest", "verify"),
           "strip": ("extrapolate", "hydro")}


@dataclass(frozen=True)
class Spectrum:
    """Modes of one model with the certificate of their search.

    Attributes
    ----------
    model : str
        ``"tank"``, ``"paper"``, ``"fem"``, ``"fem3d"``, ``"plate"`` or ``"strip"``.
    parameters : TankParameters or StripParameters
        Every value used.
    modes : list
        Sorted by abs(omega); each has ``omega`` (rad/s, exp(+j omega t)), ``frequency_hz``,
        ``quality_factor``, ``n``, ``kind``, ``residual`` and ``to_dict()``.
    certificate : dict
        What the search proves: ``contour``, ``counted`` and ``found`` (the argument
        principle's count and the roots located), and the model's own entries.
    summary : str
        The certificate in one or two lines of words.
    settings : dict
        Options reported beside the parameters (fem: ``resolution``, ``beam_shape``).
    native : object
        The model's own result (``beamgen.tank.certificate.Solution``, ``beamgen.paper.solver.Spectrum``,
        a list of ``StripMode``, a ``FemResult``, a ``PlateSolution``), for what this type does not carry.
    """

    model: str
    parameters: TankParameters | StripParameters
    modes: list
    certificate: dict
    summary: str
    settings: dict = field(default_factory=dict)
    native: Any = None

    @property
    def counted(self) -> int | None:
        return self.certificate.get("counted")

    @property
    def found(self) -> int | None:
        return self.certificate.get("found")

    @property
    def accounted(self) -> int | None:
        """The zeros the search accounts for: the roots found, and for the coupled model also
        the zeros of F that are tank modes the beam does not feel (``uncoupled``)."""
        return None if self.found is None else self.found + self.certificate.get("uncoupled", 0)

    @property
    def complete(self) -> bool:
        """The count is a number and equals the zeros accounted for (the FEM's, also resolved)."""
        return (self.counted is not None and self.counted == self.accounted
                and self.certificate.get("complete") is not False)

    @property
    def incomplete(self) -> bool:
        """The certificate shows a failure: its ``complete`` is False or its count is not the
        zeros accounted for (the FEM's --no-count has no count: neither complete nor incomplete)."""
        failed = self.certificate.get("complete") is False
        return failed or (self.counted is not None and self.found is not None and self.counted != self.accounted)

    def to_dict(self) -> dict:
        """The JSON contract of ``beamgen solve --json``."""
        return {"model": self.model, "parameters": {**self.parameters.to_dict(), **self.settings},
                "modes": [m.to_dict() for m in self.modes], "certificate": self.certificate}


DEFAULT_MODES = 24  # modes asked for where none are named (the strip model: up to where Gamma holds)


def solve(parameters: TankParameters | StripParameters | None = None, *, model: str = "tank",
          modes: int | None = None, **options: Any) -> Spectrum:
    """The ``modes`` lowest modes of ``model`` for ``parameters``, certified.

    Parameters
    ----------
    parameters : TankParameters or StripParameters, optional
        Default: the paper's validation case (Abassi et al. 2016, Sec. 3) in the model's
        parameter class (``StripParameters`` for ``"strip"``, ``TankParameters`` otherwise).
    model : {"tank", "paper", "fem", "strip"}
        ``"tank"``: the coupled tank model, the zeros of the entire F = det T(omega) times its
        known poles' factors (docs/coupled_model.md), counted by the argument principle.
        ``"paper"``: the roots of the paper's frequency equation (its (F.1)-(F.3) as the entire
        D = det M9 exp(log_scale)), by the argument principle per fluid index n.
        ``"fem"``: the finite-element pencil A x = lam B x, its disc counted.
        ``"fem3d"``: the same in three dimensions, per symmetry class of the quarter tank.
        ``"strip"``: the fixed points of Sader's Gamma on the wetted segment, each order proven.
    modes : int, optional
        How many, by abs(omega) (fem: nearest ``target``). Default DEFAULT_MODES (24); for the
        strip model, modes 1..24 up to the last whose Reynolds number lies where Gamma holds (the
        summary names the first beyond).
    **options
        tank: ``contour`` (a ``beamgen.roots.Box``: every mode in it, in place of the lowest
        ``modes``), ``basis`` (functions per force component, 2..32, default 12),
        ``quadrature`` (Gauss-Jacobi points, default 64), ``n_max`` (the series' last index,
        default 50, raised to resolve the Stokes layer over the region searched), ``verify``
        (bool, default True: each mode's ``verified_residual``, sigma_min/sigma_max of T
        recomputed at beamgen.tank.precise.VERIFY_DIGITS (20) digits in ball arithmetic, NaN
        where its balls stay too wide; about 0.03 s a mode at the default resolution, more with
        n_max),
        ``tolerance`` (float: the basis, quadrature and series chosen, in place of ``basis`` and
        ``quadrature``, as the first of TOLERANCE_LADDER whose largest error estimate is at most
        this; an estimate, not a bound),
        ``workers`` (processes verifying, where that saves more than starting them; default 1,
        here: forked where the platform forks, else spawned, and spawned processes import the
        calling script again, which then needs an ``if __name__ == "__main__":`` guard;
        ``beamgen solve`` uses the cores);
        paper: ``n_max`` (int, the largest index searched), ``contour`` (as for tank);
        fem: ``resolution`` (cells across the tank, 4..512, default 64), ``target``
        (complex rad/s, default 0), ``beam_shape`` ("cut" or "slot"), ``count`` (bool,
        default True), ``walls`` ("slip", the default and the analytic models' side walls, or
        "no-slip"); fem3d: ``resolution`` (elements across the tank, 2..64, default 8), ``order``
        (the velocity's, 2..4, default 2), ``grading`` (geometric refinement levels at the plate's
        singular edges, 0..6, default 2), ``target``, ``count`` and ``walls`` as for fem,
        ``beam_shape`` ("cut" or "slot"), ``estimate`` (bool, default True: each mode's move on a
        coarser mesh, its ``error_estimate``);
        plate: ``contour`` (a Box: every mode in it, in place of the ``modes`` lowest beam modes,
        default 2, each in a box about its in-vacuo frequency), ``lowest`` (the K lowest modes by
        |omega|, fluid and beam, none missing, in their place), ``symmetry`` ("beam", the
        default, "odd_z", "odd_x" or "odd_xz": a centred plate's class of flows,
        beamgen.plate.width), ``basis`` (functions along the length, 2..32, default 10),
        ``width_basis`` (across the width, 1..16, default 4),
        ``n_max`` and ``m_max`` (the series' last x-index and z-mode kept exactly; default 120
        and 60, raised to cover the Stokes layer), ``estimate`` (bool, default True: each mode's
        move at a finer resolution), ``container`` ("tank", the default; "open": no side walls,
        the tank's position, tank_length and z_position unused; "half-space": open, no bottom),
        ``verify`` (bool, default True: each mode's residual with T recomputed at
        VERIFY_DIGITS digits, beamgen.plate.precise, about 1 s a mode);
        strip: ``extrapolate`` (bool: accept Reynolds numbers outside where Gamma holds, and
        extend the 3-D table above its largest Re; beamgen.strip.tables.frozen_ratio),
        ``hydro`` (the hydrodynamic function: "2d", Sader's thin blade, the default; "3d", Van
        Eysden & Sader's plate table at each mode's kappa; "thick", Brumley, Willcox & Sader's
        table at thickness/width; beamgen.strip.hydrodynamic.HYDRO).

    Returns
    -------
    Spectrum

    Raises
    ------
    ParameterError
        An unknown model or option, a value out of range, parameters of the other class.
    ImportError
        ``"fem"`` without scikit-fem (the ``fem`` extra); ``"fem3d"`` without NGSolve (``fem3d``).
    """
    if model not in MODELS:
        raise ParameterError(f"unknown model {model!r}; available: {', '.join(MODELS)}")
    if modes is not None and (isinstance(modes, bool) or not isinstance(modes, int) or modes < 1):
        raise ParameterError(f"modes must be an integer >= 1, got {modes!r}")
    foreign = sorted(set(options) - set(OPTIONS[model]))
    if foreign:
        owners = {name: [m for m, names in OPTIONS.items() if name in names] for name in foreign}
        raise ParameterError(", ".join(f"{name} applies to model {' or '.join(owners[name])} only" if owners[name]
                                       else f"unknown option {name!r}" for name in foreign))
    kind = parameter_class(model)
    parameters = kind() if parameters is None else parameters
    if type(parameters) is not kind:
        raise ParameterError(f"model {model} takes {kind.__name__}, got {type(parameters).__name__}")
    if model not in ("strip", "fem3d", "plate"):
        parameters.check_planar(model)
    if modes is None and model not in ("strip", "plate"):
        modes = DEFAULT_MODES
    return {"tank": _tank, "paper": _paper, "fem": _fem, "fem3d": _fem3d, "plate": _plate,
            "strip": _strip}[model](parameters, modes, **options)


def _index_scope(spectrum) -> str:
    """n = 1..N, and the tail counted beyond it (solver.search_tail)."""
    scope = "n = 1.." + str(spectrum.n_max) if spectrum.n_max else "in vacuo"
    if spectrum.screened_to:
        scope += f", loaded n = {spectrum.n_max + 1}..{spectrum.screened_to} counted"
        if spectrum.screened_near_node:
            near = spectrum.screened_near_node
            scope += f" and {len(near)} near-node indices up to n = {max(near)}"
        if spectrum.tail_searched:
            scope += f" ({len(spectrum.tail_searched)} searched in full: {', '.join(map(str, spectrum.tail_searched))})"
    return scope


# What the summary says of the indices beyond the last one searched, by index_range_basis.
INDEX_RANGE_NOTES = {
    "given": "n = {n} as given; higher indices not searched",
    "counted+evidence": "beyond n = {n}, no root by derivation (unloaded indices) and in every case searched "
                        "(the others)",
    "counted+margin": "off centre, beyond n = {n} only the near-node indices are counted; the others are covered by "
                      "a margin over measured moves, not proven root-free",
}


def _index_range_line(spectrum, certificate: dict) -> str:
    note = INDEX_RANGE_NOTES.get(certificate["index_range"])
    if not note:
        return ""
    return f"\nindex range: {note.format(n=spectrum.screened_to or spectrum.n_max)} (docs/certification.md, n_max)"


def _paper(parameters: TankParameters, modes: int, n_max: int | None = None, contour=None) -> Spectrum:
    from .paper import solver

    if n_max is not None and (isinstance(n_max, bool) or not isinstance(n_max, int) or n_max < 1):
        raise ParameterError(f"n_max must be an integer >= 1, got {n_max!r}")
    if contour is not None:
        box = contour
        s0 = solver.excluded_corner(parameters)
        if parameters.immersion > 0 and box.x0 < s0 and box.x1 > -s0 and box.y0 < s0 and box.y1 > -s0:
            raise ParameterError(f"contour {box.x0:g}:{box.x1:g}:{box.y0:g}:{box.y1:g} reaches into the excluded "
                                 f"corner |Re|, |Im| < {s0:.3g} rad/s around 0, where the paper model's "
                                 "determinant is not evaluated reliably; keep the contour outside it")
        reach = max(abs(box.x0), abs(box.x1), abs(box.y0), abs(box.y1))
        found = solver.search(parameters, reach, n_max, boxes=[box])
        if found.counted == 0:
            raise ParameterError(f"contour {box.x0:g}:{box.x1:g}:{box.y0:g}:{box.y1:g}: the argument principle "
                                 f"counts no roots there ({_index_scope(found)}); widen it")
        certificate = found.certificate()
        certificate["contour"] = {"shape": "rectangle, per n", "re_min": box.x0, "re_max": box.x1, "im_min": box.y0,
                                  "im_max": box.y1, "n_min": 1 if found.n_max else None,
                                  "n_max": found.n_max or None}
        summary = (f"certificate: argument principle counted {found.counted} roots, found {found.found} "
                   f"in the contour ({_index_scope(found)})")
    else:
        found = solver.solve(parameters, modes, n_max=n_max)
        certificate = found.certificate()
        summary = (f"certificate: argument principle counted {certificate['counted']} roots, found "
                   f"{certificate['found']} ({_index_scope(found)}, region |Re|,|Im| <= {found.radius:g} rad/s "
                   f"less the corner {certificate['contour']['excluded_corner']:.3g} rad/s around 0)")
    return Spectrum("paper", parameters, found.modes, certificate, summary + _index_range_line(found, certificate),
                    native=found)


def _integer(name: str, value, low: int, high: int, flag: str) -> None:
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        raise ParameterError(f"{name} ({flag}) must be an integer in [{low}, {high}], got {value!r}")


# (basis functions, quadrature points, series, Resolution.whole, Resolution.per_decade) that a
# tolerance climbs, coarse to fine: n_max starts from the series and is raised to cover the region
# searched, as by default (the rest beyond it carries the layer on; the estimate doubles it, and
# refines a coarse rest's cut and grid up to the default's). The default resolution is the
# fourth. Table 1's 24 modes: largest error estimates 4.4e-4, 2.6e-5, 3.8e-6, 2.3e-6, 8.9e-7 and
# 4.0e-7; certified searches with their estimates of 0.10, 0.13, 0.21, 0.31, 0.35 and 2.4 s (one
# thread, a second run). The first two rungs' coarse rest moves their modes by under 1e-6 (in
# water at n_max 100, 1.1e-5); at the default rest they took 0.15 and 0.24 s. With n_max 50 on
# every rung the first three took 0.32, 0.68 and 1.26 s, their modes 1.9e-5, 3.2e-6 and 4.1e-7
# from these. At 4 functions a mode finds no partner at the finer one.
TOLERANCE_LADDER = ((6, 32, 12, 4.0, 8), (8, 48, 20, 4.0, 8), (10, 64, 30, 10.0, 15), (12, 64, 50, 10.0, 15),
                    (14, 96, 50, 10.0, 15), (16, 128, 50, 10.0, 15))


@dataclass(frozen=True)
class _Search:
    """The coupled model's certified search at one resolution, with each mode's error estimate."""

    operator: Any
    found: list
    boxes: list
    certificates: list
    where: str

    @property
    def complete(self) -> bool:
        return all(c.complete for c in self.certificates)

    @property
    def worst(self) -> float:
        return max((m.error_estimate for m in self.found), default=0.0)


def _tank(parameters: TankParameters, modes: int, contour=None, basis: int | None = None,
          quadrature: int | None = None, n_max: int | None = None, verify: bool = True,
          workers: int | None = None, tolerance: float | None = None) -> Spectrum:
    from .tank import dry

    wetted = parameters.immersion > 0  # else the beam is out of the fluid (beamgen.tank.dry)
    if not wetted and (basis, quadrature, n_max) != (None, None, None):
        raise ParameterError("basis, quadrature and n_max discretise the wetted segment; at immersion 0 there is none")
    if contour is not None and _on_the_axis(contour):
        raise ParameterError(f"contour {contour.x0:g}:{contour.x1:g}:{contour.y0:g}:{contour.y1:g}: an edge lies on "
                             f"the imaginary axis or passes through 0, where the purely damped modes and q's branch "
                             f"point lie; move it off (e.g. --contour=-1:{contour.x1:g}:-1:{contour.y1:g})")
    if workers is not None:
        _integer("workers", workers, 1, 1024, "--workers")
    if tolerance is not None:
        if isinstance(tolerance, bool) or not isinstance(tolerance, (int, float)) or not 1e-12 <= tolerance < 1:
            raise ParameterError(f"tolerance (--tolerance) must be a number in [1e-12, 1), got {tolerance!r}")
        if (basis, quadrature) != (None, None):
            raise ParameterError("tolerance chooses basis and quadrature: give one or the other")
    search, note = (_tank_to_tolerance(parameters, modes, contour, n_max, tolerance) if tolerance is not None and wetted
                    else (_tank_search(parameters, modes, contour, basis, quadrature, n_max), ""))
    operator, found, boxes, certificates = search.operator, search.found, search.boxes, search.certificates
    resolution = operator.resolution if wetted else None
    if verify:
        verified = (_verified_all(parameters, operator, found, workers) if wetted
                    else [dry.verified_residual(parameters, m) for m in found])
        found = [replace(m, verified_residual=v) for m, v in zip(found, verified)]
    certificate = _coupled_certificate(boxes, certificates, "rectangle" if contour is not None
                                       else "square holding |omega| <= its side",
                                       operator.passivity_margin() if wetted else None)
    settings = {"basis": resolution.size, "quadrature": resolution.points, "n_max": resolution.n_max,
                "rest_cut": resolution.cut, "rest_per_decade": resolution.per_decade} if wetted else {}
    if tolerance is not None:
        settings["tolerance"] = tolerance
    return Spectrum("tank", parameters, found, certificate,
                    _coupled_summary(certificate, certificates, search.where, found, resolution, verify) + note,
                    settings, certificates)


def _tank_to_tolerance(parameters: TankParameters, modes: int, contour, n_max: int | None,
                       tolerance: float) -> tuple[_Search, str]:
    """The search at the first rung of TOLERANCE_LADDER that is complete and whose largest error
    estimate is at most ``tolerance`` (else the last rung's), and a summary line saying which.
    A given ``n_max`` serves every rung."""
    for size, points, series, whole, per_decade in TOLERANCE_LADDER:
        search = _tank_search(parameters, modes, contour, size, points, n_max, (series, whole, per_decade))
        if search.complete and search.worst <= tolerance:
            break
    reached = search.complete and search.worst <= tolerance
    chosen = search.operator.resolution
    rung = f"basis {chosen.size}, quadrature {chosen.points}, n_max {chosen.n_max}"
    return search, (f"\ntolerance {tolerance:g}: {rung}, the coarsest of the {len(TOLERANCE_LADDER)} resolutions "
                    f"(TOLERANCE_LADDER) where every mode's error estimate is at most that" if reached else
                    f"\ntolerance {tolerance:g} NOT reached: at the finest resolution ({rung}) the largest error "
                    f"estimate is {search.worst:.1e}")


def _tank_search(parameters: TankParameters, modes: int, contour, basis: int | None, quadrature: int | None,
                 n_max: int | None, series: tuple[int, float, int] | None = None) -> _Search:
    """The certified search of the coupled model (beamgen.tank.solver) at its resolution, T
    built once for it and the verification, and each mode's error estimate; at immersion 0,
    the closed forms' (beamgen.tank.dry: no operator, no estimate)."""
    from .tank.accuracy import error_estimates
    from .tank.solver import lowest
    from .tank.solver import solve as solve_tank

    wetted = parameters.immersion > 0
    operator = _tank_operator(parameters, modes, contour, basis, quadrature, n_max, series) if wetted else None
    resolution = operator.resolution if wetted else None
    if contour is not None:
        solution = solve_tank(parameters, contour, resolution, operator=operator)
        if solution.certificate.counted == 0 and solution.certificate.complete:
            raise ParameterError(f"contour {contour.x0:g}:{contour.x1:g}:{contour.y0:g}:{contour.y1:g}: the argument "
                                 f"principle counts no modes there; widen it")
        found, boxes, certificates, where = solution.modes, [contour], [solution.certificate], "in the contour"
    else:
        lowest_modes = lowest(parameters, modes, resolution, operator=operator)
        found, boxes, certificates = lowest_modes.modes, lowest_modes.boxes, lowest_modes.certificates
        where = f"in the square {boxes[0].x0:.4g} <= Re, Im <= {lowest_modes.reach:.4g} rad/s"
    if wetted:
        moved = error_estimates(parameters, resolution, np.array([m.omega for m in found]))
        found = [replace(m, error_estimate=float(e)) for m, e in zip(found, moved)]
    return _Search(operator, found, boxes, certificates, where)


# What starting the verification's processes costs, in seconds. Forked (beamgen.parallel.forked_map,
# where the platform forks), each inherits the operator with its balls' one-time parts: a pool of
# two takes 7 ms to start and return. Spawned, each imports beamgen and builds its operator again
# (two processes verifying one mode each take 0.79 s, one mode here 0.32 s with its operator).
# The first two modes are verified here, the second timed; the others go to processes only where
# they would save more than this: at the default resolution a mode of the paper's case takes
# 0.03 s, so Table 1's 22 others are forked on two cores, and stay here where only spawning is.
FORK = 0.02
SPAWN = 0.5


def _verified_all(parameters: TankParameters, operator, found: list, workers: int | None) -> list[float]:
    """Each mode's verified residual (beamgen.tank.track.verified_residual): the first two here,
    and the others in ``workers`` processes (default 1: here), where the second's time says that
    saves more than starting them (FORK, else SPAWN): forked, each takes the next mode not yet
    verified; spawned, each every workers-th mode at the operator's resolution."""
    from .parallel import can_fork, forked_map, run_tasks
    from .tank.track import residuals, verified_residual

    verified = [verified_residual(operator, m.omega) for m in found[:1]]  # its balls' one-time parts made
    start = time.perf_counter()
    verified += [verified_residual(operator, m.omega) for m in found[1:2]]
    each = time.perf_counter() - start
    others = [m.omega for m in found[2:]]
    count = min(workers or 1, len(others))
    saving = each * len(others) * (1 - 1 / count) if count > 1 else 0.0
    if can_fork() and saving > FORK:
        return verified + forked_map(verified_residual, operator, others, count)
    if saving <= SPAWN:
        return verified + [verified_residual(operator, omega) for omega in others]
    shares = [others[i::count] for i in range(count)]
    results = run_tasks([partial(residuals, parameters, [operator.resolution] * len(share), False, share)
                         for share in shares], workers=count)
    rest = [math.nan] * len(others)
    for i, values in enumerate(results):
        rest[i::count] = values
    return verified + rest


def _on_the_axis(box) -> bool:
    """An edge of ``box`` on the half axis omega = j s, s >= 0 (the coupled model's purely damped
    modes, the tank's own and q's branch cut), or through omega = 0."""
    vertical = (box.x0 == 0 or box.x1 == 0) and box.y1 >= 0
    horizontal = (box.y0 == 0 or box.y1 == 0) and box.x0 <= 0 <= box.x1
    return vertical or horizontal


def _tank_operator(parameters: TankParameters, modes: int, contour, basis: int | None, quadrature: int | None,
                   n_max: int | None, series: tuple[int, float, int] | None = None):
    """The coupled model's operator for a search: the resolution given, or the default with
    n_max (from ``series``' first entry, else the default's) raised to cover the region searched
    (the Stokes layer resolved there) and the quadrature raised until the steady tail is positive
    definite (passivity). ``series``: a rung's (n_max, Resolution.whole, Resolution.per_decade)."""
    from .tank.certificate import off_axis
    from .tank.operator import MAX_POINTS, Operator, Resolution, with_passive_quadrature
    from .tank.solver import corner, first_reach

    default = Resolution()
    start, whole, per_decade = series or (default.n_max, default.whole, default.per_decade)
    resolution = Resolution(default.size if basis is None else basis,
                            default.points if quadrature is None else quadrature,
                            start if n_max is None else n_max, whole=whole, per_decade=per_decade)
    _integer("basis", resolution.size, 2, 32, "--basis")
    _integer("quadrature", resolution.points, 2 * resolution.size, MAX_POINTS, "--quadrature")
    _integer("n_max", resolution.n_max, 1, 20000, "--n-max")
    if contour is not None:
        reach, top = contour.reach, 0.0 if off_axis(contour) else contour.y1
    else:
        top = first_reach(parameters, modes)  # the square beamgen.tank.solver.lowest searches first
        reach = corner(top)
    # n_max covering the region, or the one given with the rest's cut from the region (Resolution.cut)
    resolution = (resolution.covering(parameters, reach, top) if n_max is None
                  else resolution.reaching(parameters, reach))
    return Operator(parameters, resolution) if quadrature is not None else with_passive_quadrature(
        parameters, resolution)


def _coupled_certificate(boxes: list, certificates: list, shape: str, passivity_margin: float | None) -> dict:
    """The coupled model's certificate in the JSON contract: the region's bounds, the totals,
    and each box searched with its count, the indices whose beam-less tank modes F cancels
    there, the next two with their tank modes in the box (0 certifies), the zeros of F that are
    tank modes the beam does not feel (and their total, ``uncoupled``: counted is found plus
    it), and the tank modes of the series' rest in the box (``rest_modes``, 0 certifies:
    beamgen.tank.certificate.rest_modes); and the operator's passivity margin
    (beamgen.tank.operator.Operator.passivity_margin: positive, T has no zero below the real axis;
    None at immersion 0, where there is no T)."""
    return {
        "passivity_margin": passivity_margin,
        "contour": {"shape": shape, "re_min": min(b.x0 for b in boxes), "re_max": max(b.x1 for b in boxes),
                    "im_min": min(b.y0 for b in boxes), "im_max": max(b.y1 for b in boxes)},
        "counted": sum(c.counted for c in certificates),
        "found": sum(c.found for c in certificates),
        "uncoupled": sum(len(c.uncoupled) for c in certificates),
        "complete": all(c.complete for c in certificates),
        "boxes": [{"re_min": b.x0, "re_max": b.x1, "im_min": b.y0, "im_max": b.y1, "counted": c.counted,
                   "found": c.found, "cancelled_indices": c.n_poles,
                   "beyond": [{"n": n, "tank_modes": k} for n, k in c.beyond],
                   "uncoupled": [{"omega_re": w.real, "omega_im": w.imag} for w in c.uncoupled],
                   "rest_modes": c.rest_modes, "unresolved": c.unresolved, "complete": c.complete}
                  for b, c in zip(boxes, certificates)],
    }


def _verification(modes: list, verify: bool, what: str) -> str:
    """The summary's lines on the verified residuals: the largest (of ``what``, its ``{digits}``
    beamgen.tank.precise.VERIFY_DIGITS), and with ``verify`` the modes that could not be verified."""
    out = ""
    verified = [m.verified_residual for m in modes if math.isfinite(m.verified_residual)]
    unverified = [i for i, m in enumerate(modes, start=1) if not math.isfinite(m.verified_residual)]
    if not verified and not (verify and unverified):
        return out
    from .tank.precise import VERIFY_DIGITS  # Arb's binding: imported where a residual was verified

    if verified:
        out += (f"\nverified: sigma_min/sigma_max of {what.format(digits=VERIFY_DIGITS)} is at most "
                f"{max(verified):.1e} over {len(verified)} mode{'s' if len(verified) > 1 else ''}")
    if verify and unverified:
        out += (f"\nNOT VERIFIED at modes {unverified}: T's balls stay wider than {VERIFY_DIGITS} digits allow at "
                f"every guard (verified_residual null)")
    return out


def _coupled_summary(certificate: dict, certificates: list, where: str, modes: list, resolution,
                     verify: bool) -> str:
    """The certificate in words, then the largest error estimate and the passivity margin (or,
    with ``resolution`` None, what immersion 0 means), the largest verified residual and, with
    ``verify``, the modes it could not verify, and the modes whose Stokes layer the series does
    not resolve."""
    from .tank.accuracy import finer
    from .tank.operator import LAYER_RESOLVED

    uncoupled = sum(len(c.uncoupled) for c in certificates)
    clear = all(k == 0 for c in certificates for _, k in c.beyond)
    rest = sum(c.rest_modes for c in certificates)
    summary = (f"certificate: argument principle counted {certificate['counted']} zeros of F, found "
               f"{certificate['found']} modes"
               + (f" and {uncoupled} tank modes the beam does not feel" if uncoupled else "")
               + f" {where} ({len(certificates)} box{'es' if len(certificates) > 1 else ''}, indices up to "
               + f"{max(c.n_poles for c in certificates)} cancelled"
               + (", the next two hold no tank mode)" if clear else ", a later index holds tank modes it leaves "
                  "uncancelled)")
               + ("" if not rest else f"; the series' rest holds {rest} tank mode{'s' if rest > 1 else ''} there: "
                  "raise --n-max")
               + ("" if certificate["complete"] else "; INCOMPLETE"))
    if resolution is None:  # immersion 0 (beamgen.tank.dry)
        summary += ("\nimmersion 0: the beam is out of the fluid; the modes are the cantilever's in vacuo (on the real "
                    "axis) and the tank's own (on the positive imaginary axis), in closed form, nothing discretised")
    else:
        if modes:
            worst = max(range(len(modes)), key=lambda i: modes[i].error_estimate)
            refined, largest = finer(resolution), modes[worst].error_estimate
            summary += (f"\ndiscretisation: the modes move by at most {largest:.1e} (mode {worst + 1}) at "
                        f"{refined.size} functions, {refined.points} points and n <= {refined.n_max}"
                        + ("" if math.isfinite(largest) else " (inf: no mode near it there; refine)"))
        margin = certificate["passivity_margin"]
        summary += (f"\npassivity: the steady tail for n > {resolution.n_max} is positive definite (smallest "
                    f"eigenvalue {margin:.1e} of the largest)" if margin > 0 else
                    f"\npassivity: NOT SHOWN, the steady tail for n > {resolution.n_max} is not positive definite "
                    f"(smallest eigenvalue {margin:.1e} of the largest)")
    summary += _verification(modes, verify, "T recomputed at {digits} digits (no fast path)" if resolution is not None
                             else "each mode's 2 x 2 or 4 x 4 recomputed at 30 digits")
    thin = [i for i, m in enumerate(modes, start=1) if not m.layer_resolved]
    if thin:
        summary += (f"\nStokes layer under-resolved at modes {thin} (layer_resolution < {LAYER_RESOLVED:g}: expect "
                    f"errors above 1e-4; raise --n-max)")
    return summary


def _fem(parameters: TankParameters, modes: int, resolution: int | None = None, target: complex = 0j,
         beam_shape: str | None = None, count: bool = True, walls: str = "slip") -> Spectrum:
    from .fem.eigen import DEFAULT_RESOLUTION, solve_fem
    from .fem.mesh import BEAMS

    resolution = DEFAULT_RESOLUTION if resolution is None else resolution
    if isinstance(resolution, bool) or not isinstance(resolution, int) or not 4 <= resolution <= 512:
        raise ParameterError(f"resolution (--resolution) must be in [4, 512] cells across the tank, "
                             f"got {resolution!r}")
    shape = beam_shape or BEAMS[0]
    if shape not in BEAMS:
        raise ParameterError(f"beam_shape (--beam-shape) must be one of {', '.join(BEAMS)}, got {shape!r}")
    target = complex(target)
    if not (math.isfinite(target.real) and math.isfinite(target.imag)):
        raise ParameterError(f"target (--target) must be finite, got {target}")
    result = solve_fem(parameters, modes, resolution, target, shape, count=count, walls=walls)
    tally = result.count
    counted = (f"the argument principle counted {tally.counted} ({tally.points} points, "
               f"{'resolved' if tally.resolved else 'UNRESOLVED'})" if tally else "not counted (--no-count)")
    summary = (f"fem: {result.unknowns} unknowns ({resolution} cells across, beam as a {shape}, {walls} side walls); "
               f"in the disc "
               f"|omega - {target:g}| < {result.radius:.4g} rad/s {result.found_by} found "
               f"{tally.found if tally else 'the'} eigenvalues (the {len(result.modes)} listed and their mirrors), "
               f"{counted}")
    return Spectrum("fem", parameters, result.modes, result.certificate(), summary,
                    {"resolution": resolution, "beam_shape": shape, "walls": walls}, result)


def _fem3d(parameters: TankParameters, modes: int, resolution: int | None = None, order: int | None = None,
           grading: int | None = None, target: complex = 0j, beam_shape: str | None = None, count: bool = True,
           walls: str = "slip", estimate: bool = True) -> Spectrum:
    from .fem3d.solve import DEFAULT_GRADING, DEFAULT_ORDER, DEFAULT_RESOLUTION, solve_fem3d

    resolution = DEFAULT_RESOLUTION if resolution is None else resolution
    order = DEFAULT_ORDER if order is None else order
    grading = DEFAULT_GRADING if grading is None else grading
    _integer("resolution", resolution, 2, 64, "--resolution")
    _integer("order", order, 2, 4, "--order")
    _integer("grading", grading, 0, 6, "--grading")
    shape = beam_shape or "cut"
    target = complex(target)
    if not (math.isfinite(target.real) and math.isfinite(target.imag)):
        raise ParameterError(f"target (--target) must be finite, got {target}")
    result = solve_fem3d(parameters, modes, resolution, order, grading, target, count, walls, estimate=estimate,
                         beam_shape=shape)
    classes = ", ".join(f"{name} none (purely damped)" if c.eigensolver == "self-adjoint"
                        else f"{name} {c.count.counted}/{c.count.found}" if c.count else f"{name} not counted"
                        for name, c in result.classes.items())
    summary = (f"fem3d: {result.unknowns} unknowns over {len(result.classes)} symmetry classes of the quarter tank "
               f"({resolution} elements across, order {order}, {grading} grading levels, beam as a {shape}, "
               f"{walls} side walls); "
               f"in the disc |omega - {target:g}| < {result.radius:.4g} rad/s, counted/found per class: {classes}")
    return Spectrum("fem3d", parameters, result.modes, result.certificate(), summary,
                    {"resolution": resolution, "order": order, "grading": grading, "beam_shape": shape,
                     "walls": walls}, result)


def _plate(parameters: TankParameters, modes: int | None, contour=None, basis: int | None = None,
           width_basis: int | None = None, n_max: int | None = None, m_max: int | None = None,
           estimate: bool = True, container: str = "tank", symmetry: str = "beam",
           lowest: int | None = None, verify: bool = True) -> Spectrum:
    from .plate.operator import Resolution
    from .plate.solver import lowest as lowest_modes
    from .plate.solver import solve as solve_plate
    from .plate.solver import summary

    if parameters.immersion == 0:
        raise ParameterError("model plate needs a wetted plate (immersion > 0); at immersion 0 use --model tank")
    if sum(x is not None for x in (contour, modes, lowest)) > 1:
        raise ParameterError("model plate takes one of --contour, --modes and --lowest")
    if lowest is not None:
        _integer("lowest", lowest, 1, 50, "--lowest")
        if container != "tank":
            raise ParameterError("--lowest searches a tank's fluid modes; open fluid has none (its spectrum is "
                                 "continuous): use --modes")
    modes = 2 if modes is None else modes
    _integer("modes", modes, 1, 10, "--modes")
    default = Resolution()
    for name, value, low, high, flag in (("basis", basis, 2, 32, "--basis"), ("width_basis", width_basis, 1, 16,
                                         "--width-basis"), ("n_max", n_max, 1, 4000, "--n-max"),
                                         ("m_max", m_max, 0, 4000, "--m-max")):
        if value is not None:
            _integer(name, value, low, high, flag)
    resolution = Resolution(size=basis or default.size, width_size=width_basis or default.width_size,
                            n_max=n_max or default.n_max, m_max=default.m_max if m_max is None else m_max)
    if container not in CONTAINERS:
        raise ParameterError(f"container must be one of {', '.join(CONTAINERS)}, got {container!r}")
    if container != "tank" and m_max is not None:
        raise ParameterError("m_max (--m-max) counts a tank's z-modes; open fluid has none (n_max sets its cut-off)")
    if lowest is not None:
        solution = lowest_modes(parameters, lowest, resolution, estimate, symmetry, verify)
        shape = f"the squares -reach/100 <= Re omega, Im omega <= reach of the {lowest} lowest modes"
    else:
        solution = solve_plate(parameters, modes, resolution, [contour] if contour is not None else None, estimate,
                               cover=(n_max, m_max) == (None, None), container=container, symmetry=symmetry,
                               verify=verify)
        shape = "rectangle" if contour is not None else "a box about each in-vacuo beam mode"
    certificate = _coupled_certificate(solution.boxes, solution.certificates, shape, solution.passivity_margin)
    verified = _verification(solution.modes, verify, "T recomputed at {digits} digits (no fast path)")
    return Spectrum("plate", parameters, solution.modes, certificate, summary(solution) + verified,
                    {"basis": resolution.size, "width_basis": resolution.width_size, "container": container,
                     "symmetry": symmetry, "n_max": max(r.n_max for r in solution.resolutions),
                     "m_max": max(r.m_max for r in solution.resolutions)}, solution)


def _strip(parameters: StripParameters, modes: int | None, extrapolate: bool = False, hydro: str = "2d") -> Spectrum:
    from .strip.model import ORDER_SHELL, modes_in_range, outside_message, solve_strip

    beyond = None
    if modes is None and not extrapolate:
        found, beyond = modes_in_range(parameters, DEFAULT_MODES, hydro)
    else:
        found = solve_strip(parameters, modes or DEFAULT_MODES, extrapolate=extrapolate, hydro=hydro)
    certified = [m for m in found if m.order_certified]
    certificate = {
        "method": "fixed point Gamma = Gamma(Re omega), continued from the in-vacuo modes with adaptive steps; "
                  "order: for each mode k the problem frozen at its Gamma has k - 1 zeros with Re > 0 below "
                  f"(1 - {ORDER_SHELL:g}) |omega_k| and k below (1 + {ORDER_SHELL:g}) |omega_k| "
                  "(argument principle on sector polygons)",
        "contour": {"shape": "sector 0 <= arg(omega) < pi/4 of the last mode's frozen problem, per mode",
                    "radius": (1 + ORDER_SHELL) * abs(found[-1].omega)},
        # zeros the last mode's frozen problem holds up to it, and the modes whose order is proven
        "counted": found[-1].counted,
        "found": len(certified),
        "orders_certified": [m.order for m in certified],
    }
    outside = [m for m in found if not m.in_fit_range]
    summary = (f"strip, Gamma {hydro}: argument principle counted {found[-1].counted} zeros up to mode "
               f"{found[-1].order} of its frozen problem; {len(certified)} of {len(found)} modes proven to be "
               f"modes 1..{len(found)} in order"
               + (f"; modes {[m.order for m in outside]} lie outside Re in [{outside[0].fit_range[0]:.3g}, "
                  f"{outside[0].fit_range[1]:.3g}], Gamma extrapolated (--extrapolate)" if outside else "")
               + (f"\nstopped at mode {len(found)} of {DEFAULT_MODES}: "
                  + outside_message([beyond]).removeprefix("strip: ") if beyond is not None else ""))
    return Spectrum("strip", parameters, found, certificate, summary, {"hydro": hydro}, native=found)


__all__ = ["MODELS", "OPTIONS", "Spectrum", "solve"]
