"""The inverse problem by the coupled tank model: fluid density and viscosity from measured
resonances of the beam in its tank (the fit and its intervals: beamgen.fluid_fit).

Mode k is the beam mode of the k-th box about the beam's in-vacuo frequencies
(beamgen.tank.beam.beam_boxes). The start is the best fluid of a grid, START_RHO x START_ETA:
at each density the modes are found by the certified search of their boxes at START_FROM Pa s,
then continued along the viscosity both ways by Newton. The fit continues each mode by Newton
on det T from the trial before (:class:`_Forward`, the path halved where a root jumps), at one
resolution, the default covering the modes' Stokes layers at the fluid it starts from
(Resolution.covering); where the estimate's layers need more, the fit is run again from there
at theirs. At the estimate each box is searched again, certified at the fit's resolution: it
must hold one beam mode, the one fitted, else the identification is refused.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
from numpy.typing import NDArray

from ..fluid_fit import Data, Identification, Resonance, check_resonances, fitted, unfitted
from ..parameters import ParameterError, TankParameters
from ..roots import Box, batched_newton
from .beam import beam_boxes
from .model import CoupledModel
from .operator import Resolution
from .solver import solve
from .track import REACH, residuals

# Start grid: the strip's densities, and viscosities from water to 1 Pa s, where the paper's
# beam's modes stay underdamped (Q of beam mode 1 about 1 at 1 Pa s); each density's modes are
# searched at START_FROM, the paper's oil, where the series is short, and continued from there
START_RHO = np.geomspace(500.0, 2000.0, 4)
START_ETA = np.geomspace(1e-3, 1.0, 7)
START_FROM = 0.1
# A trial's Newton root that moved more than this share of |omega| from the trial before is
# taken as a jump to another zero: the path from there is halved, up to HALVINGS times
JUMP = 0.2
HALVINGS = 8
ROUNDS = 3  # the fit at most this many times, each at the resolution its last estimate asks
NEIGHBOURS = 3  # the boxes beyond the highest mode given that a misnumbered resonance is looked up in
# each datum's weighted misfit at a trial fluid the modes do not continue to (the path halved
# HALVINGS times without a root that stays in its box): least squares then takes a shorter step
PENALTY = 1e8
# the Jacobian's step in log rho and log eta, of each |p|. From one fluid to the next water's
# beam mode 1 carries T's rounding, some 1e-9 of |omega| (at a fixed fluid Newton repeats it to
# 1e-12), and Q (Im omega 1/70 of Re) magnifies it: there dQ/dlog(eta) came out -16.83 at 1e-6, against -16.58 at
# 1e-5 and -16.56 at 1e-4, and the intervals moved by 10% between runs; at 1e-4 they agree to 3e-6
DIFF_STEP = 1e-4


def _series(fluid: TankParameters, roots: NDArray[np.complex128]) -> Resolution:
    """The default resolution covering the Stokes layers of ``roots`` in ``fluid`` (REACH times
    their largest |omega|, as the tracker covers its modes)."""
    return Resolution().covering(fluid, REACH * float(np.abs(roots).max()))


def _beam_modes(parameters: TankParameters, boxes: list[Box], resolution: Resolution | None = None) -> list[dict]:
    """Per box, the certified search's count, the zeros found and its beam modes (kind "beam")."""
    out = []
    for box in boxes:
        solution = solve(parameters, box, resolution)
        beams = [m.omega for m in solution.modes if m.kind == "beam"]
        out.append({"box": box, "complete": solution.certificate.complete, "counted": solution.certificate.counted,
                    "found": solution.certificate.found, "beam": beams})
    return out


class _Forward:
    """f_k and Q_k at trial (log rho, log eta): each mode by Newton on det T from its root at
    the trial before, at one resolution. Not on F, whose tank factors (beamgen.tank.model) grow
    like exp(q H) across a beam mode's box: from 1% off, Newton on F with the tracker's cancelled
    indices did not converge where on det T it does (the tank modes, its poles, lie on the
    imaginary axis, far from a beam mode)."""

    def __init__(self, base: TankParameters, boxes: list[Box], resolution: Resolution, p: NDArray[np.float64],
                 roots: NDArray[np.complex128]) -> None:
        self.base, self.boxes, self.resolution = base, boxes, resolution
        self.p, self.roots = np.asarray(p, dtype=float), np.asarray(roots, dtype=complex)

    def _newton(self, p: NDArray[np.float64], guess: NDArray[np.complex128]) -> NDArray[np.complex128] | None:
        here = replace(self.base, rho_fluid=float(math.exp(p[0])), viscosity=float(math.exp(p[1])))
        model = CoupledModel(here, self.resolution)
        root, converged = batched_newton(lambda w, rows: model.log_and_dlog(w)[1], guess, 1e-13, 1e-8, 30,
                                         forecast=True)
        kept = (converged & (np.abs(root - guess) <= JUMP * np.abs(guess))
                & np.array([box.contains(z) for box, z in zip(self.boxes, root)]))
        return root if kept.all() else None

    def __call__(self, p: NDArray[np.float64]) -> NDArray[np.float64]:
        p = np.asarray(p, dtype=float)
        path, roots, done = [p], self.roots, self.p
        while path:
            target = path[-1]
            moved = self._newton(target, roots)
            if moved is not None:
                roots, done = moved, path.pop()
                continue
            if len(path) > HALVINGS:
                raise ArithmeticError(f"the modes do not continue from {np.exp(self.p)} to {np.exp(p)}")
            path.append((done + target) / 2)
        self.p, self.roots = done, roots
        return np.array([v for z in roots for v in (z.real / (2 * math.pi), z.real / (2 * z.imag))])


def _start(base: TankParameters, boxes: list[Box], data: Data) -> tuple[NDArray[np.float64], NDArray[np.complex128]]:
    """The grid's best fluid (log rho, log eta) and its modes: at each density the boxes'
    certified search at START_FROM, then each mode by :class:`_Forward` along the viscosity both
    ways, at a resolution covering the grid's thinnest layers. Best by the relative misfits,
    sum log^2(model/data) of f and Q alike: on a grid this coarse the weighted misfit, its f
    known a hundred times better than its Q, picks the density that fits f at any viscosity
    (water's beam mode 1 alone: 794 kg/m^3 at 0.1 Pa s, from which the fit runs off).
    ArithmeticError where no grid fluid has every mode."""
    down, up = START_ETA[START_ETA <= START_FROM][::-1], START_ETA[START_ETA >= START_FROM]
    best, best_misfit, best_roots = None, math.inf, None
    for rho in START_RHO:
        here = replace(base, rho_fluid=float(rho), viscosity=START_FROM)
        found = _beam_modes(here, boxes)
        if not all(f["complete"] and len(f["beam"]) == 1 for f in found):
            continue
        roots = np.array([f["beam"][0] for f in found])
        resolution = _series(replace(here, viscosity=float(START_ETA.min())), roots)
        for values in (down, up):
            forward = _Forward(base, boxes, resolution, np.log([rho, START_FROM]), roots)
            for eta in values:
                try:
                    modelled = forward(np.log([rho, eta]))
                except ArithmeticError:  # the modes leave their boxes (overdamped) or jump: no further
                    break
                misfit = float(np.sum(np.log(modelled[data.rows] / data.values) ** 2))
                if misfit < best_misfit:
                    best, best_misfit, best_roots = np.log([rho, eta]), misfit, forward.roots
    if best is None:
        raise ArithmeticError("no fluid of the start grid holds one beam mode in each box")
    return best, best_roots


def identify(parameters: TankParameters, resonances: list[Resonance]) -> Identification:
    """The fluid's density and viscosity from measured resonances of the beam in its tank.

    Weighted least squares in (log rho_fluid, log viscosity) of the coupled tank model's f and
    Q (docs/coupled_model.md) against the data, from the best of a grid of fluids, each mode
    continued by Newton; at the estimate, each mode's box searched again, certified.

    Parameters
    ----------
    parameters : TankParameters
        The beam, its immersion and its tank; rho_fluid and viscosity are ignored.
    resonances : list of beamgen.fluid_fit.Resonance
        Mode order (the k-th beam mode: the one in the k-th box of beamgen.tank.beam.beam_boxes),
        f (Hz), Q and their standard deviations.

    Returns
    -------
    Identification
        ``rho_fluid`` and ``viscosity`` with their 95% intervals, ``chi2``, and ``certificate``:
        per mode its ``box`` (re_min, re_max, im_min, im_max), the certified search's
        ``counted`` and ``found`` there at the estimate, the beam mode's ``omega_re`` and
        ``omega_im`` and its ``verified_residual`` (sigma_min/sigma_max of T at 20 digits, None
        where its balls stay too wide); the fit's ``resolution`` (basis, quadrature, n_max), and
        ``layers_covered``: whether it covers the estimate's Stokes layers (Resolution.covering;
        else the last of ROUNDS fits asked for more).

    Raises
    ------
    ParameterError
        As beamgen.fluid_fit (no resonance, a mode twice, a dry beam, data that cannot fix both
        properties), where a resonance's frequency lies outside its mode's box, or where a box at
        the estimate does not hold one beam mode.
    """
    check_resonances(resonances, parameters.immersion)
    data = Data.of(resonances)
    every = beam_boxes(parameters, max(data.orders) + NEIGHBOURS)
    boxes = [every[k - 1] for k in data.orders]
    for r in resonances:
        box, omega = every[r.k - 1], 2 * math.pi * r.frequency_hz
        if not box.x0 <= omega <= box.x1:
            holders = [k for k, other in enumerate(every, start=1) if other.x0 <= omega <= other.x1]
            where = f"it lies in the box of mode {holders[0]}" if holders else "it lies in no mode's box"
            raise ParameterError(f"mode {r.k} at {r.frequency_hz:.6g} Hz lies outside its box, "
                                 f"{box.x0 / (2 * math.pi):.4g}-{box.x1 / (2 * math.pi):.4g} Hz (0.3-1.05 of its "
                                 f"frequency in vacuo; the tank model numbers the beam modes by those): {where}")
    try:
        p, roots = _start(parameters, boxes, data)
    except ArithmeticError as error:
        raise ParameterError(f"identify by the tank model: {error}") from None
    for _ in range(ROUNDS):
        fluid = replace(parameters, rho_fluid=float(math.exp(p[0])), viscosity=float(math.exp(p[1])))
        resolution = _series(fluid, roots)
        forward = _Forward(parameters, boxes, resolution, p, roots)
        trials: list[NDArray[np.float64]] = []

        def residual(q: NDArray[np.float64]) -> NDArray[np.float64]:
            trials.append(q)
            try:
                return data.residual(forward(q))
            except ArithmeticError:  # a trial the modes do not continue to: the trust region draws back
                return np.full(data.values.size, PENALTY)

        with np.errstate(all="ignore"):
            result, p = fitted(residual, p, len(resonances), DIFF_STEP)
        if not math.isfinite(result.chi2) or result.chi2 >= PENALTY:
            return unfitted(trials[-1], len(resonances))
        forward(p)
        roots = forward.roots
        estimate = replace(parameters, rho_fluid=result.rho_fluid.value, viscosity=result.viscosity.value)
        covered = _series(estimate, roots).n_max <= resolution.n_max
        if covered:
            break
    certificate = _certificate(estimate, boxes, resolution, data.orders, roots)
    return replace(result, certificate={**certificate, "layers_covered": covered})


def _certificate(estimate: TankParameters, boxes: list[Box], resolution: Resolution, orders: list[int],
                 roots: NDArray[np.complex128]) -> dict:
    """Each box searched, certified, at the estimate and the fit's resolution: it must be
    complete and hold one beam mode, the fitted root (to 1e-8 of |omega|), whose residual is
    then verified in ball arithmetic (beamgen.tank.track.residuals)."""
    modes = []
    verified = residuals(estimate, [resolution] * len(roots), False, roots)
    for k, found, root, residual in zip(orders, _beam_modes(estimate, boxes, resolution), roots, verified):
        box = found["box"]
        if not (found["complete"] and len(found["beam"]) == 1 and abs(found["beam"][0] - root) <= 1e-8 * abs(root)):
            raise ParameterError(f"at the estimate, mode {k}'s box {box.x0:.4g}:{box.x1:.4g}:{box.y0:.4g}:{box.y1:.4g}"
                                 f" holds beam modes {found['beam']} ({found['counted']} zeros counted, "
                                 f"{found['found']} found), not the one fitted, {root:.6g}")
        modes.append({"mode": k, "box": {"re_min": box.x0, "re_max": box.x1, "im_min": box.y0, "im_max": box.y1},
                      "counted": found["counted"], "found": found["found"], "omega_re": root.real,
                      "omega_im": root.imag, "verified_residual": residual if math.isfinite(residual) else None})
    return {"modes": modes, "resolution": {"basis": resolution.size, "quadrature": resolution.points,
                                           "n_max": resolution.n_max}}
