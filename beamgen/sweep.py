"""Tracking modes by continuation as one parameter varies (Figures 3-4 of the paper).

Each mode keeps its fluid index n. From one parameter value to the next, the root is
predicted by a secant step through the last two roots in (log parameter, log omega) and
corrected by Newton steps on D/D' (all tracked modes in one batched evaluation per step). A point whose Newton iteration
does not converge is recorded with status "no-convergence" and the mode keeps its last root
as the next prediction; the sweep goes on.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from .parameters import TankParameters
from .tank_model import TankModel

if TYPE_CHECKING:
    from .solver import Mode


@dataclass(frozen=True)
class Track:
    name: str
    values: NDArray[np.float64]
    n: NDArray[np.int64]  # per mode
    omega: NDArray[np.complex128]  # (len(values), modes)
    converged: NDArray[np.bool_]


def _newton(model: TankModel, z: NDArray[np.complex128], n: NDArray[np.int64], iterations: int = 30):
    """Batched Newton on D/D'. Converged: a step below 1e-13 |z|; where D is known to fewer
    digits (near omega = 0) a final step below 1e-8 |z| is accepted, as in roots.newton."""
    done = np.zeros(z.shape, dtype=bool)
    failed = ~np.isfinite(z)
    last = np.full(z.shape, np.inf)
    z = z.copy()
    for _ in range(iterations):
        active = ~(done | failed)
        if not active.any():
            break
        with np.errstate(all="ignore"):
            step = 1.0 / model.log_derivative(z[active], n[active])
        bad = ~np.isfinite(step)
        idx = np.flatnonzero(active)
        failed[idx[bad]] = True
        good = idx[~bad]
        z[good] = z[good] - step[~bad]
        last[good] = np.abs(step[~bad])
        done[good] = np.abs(step[~bad]) <= 1e-13 * np.abs(z[good])
    return z, ~failed & (done | (last <= 1e-8 * np.abs(z)))


def track(parameters: TankParameters, name: str, values, modes: list[Mode]) -> Track:
    """Continue ``modes`` (roots at ``parameters``) along ``name`` = each of ``values``
    (``values[0]`` should be the parameter's value in ``parameters``). Steps must be small
    enough for Newton to stay on its branch (200 log-spaced points over 0.01-2 Pa s are);
    two modes of the same n that land on one root are both marked unconverged there."""
    values = np.asarray(values, dtype=float)
    n = np.array([m.n for m in modes], dtype=np.int64)
    omega = np.empty((values.size, n.size), dtype=complex)
    converged = np.zeros((values.size, n.size), dtype=bool)
    current = np.array([m.omega for m in modes], dtype=complex)
    before, here, last = current, float(getattr(parameters, name)), None
    for i, value in enumerate(values):
        model = TankModel(replace(parameters, **{name: float(value)}))
        guess = current
        if last is not None and min(last, here, value) > 0 and last != here:
            # secant predictor in (log parameter, log omega): exact for omega proportional
            # to a power of the parameter, as viscous decay rates are
            guess = current * (current / before) ** (np.log(value / here) / np.log(here / last))
        root, ok = _newton(model, guess, n)
        root = np.where(np.abs(root.real) <= 1e-9 * np.abs(root), 1j * root.imag, root)
        for a in range(n.size):
            for b in range(a + 1, n.size):
                if n[a] == n[b] and abs(root[a] - root[b]) <= 1e-8 * abs(root[a]):
                    ok[a] = ok[b] = False
        omega[i], converged[i] = np.where(ok, root, np.nan), ok
        if value != here:
            before, last = current, here
        current, here = np.where(ok, root, current), float(value)
    return Track(name, values, n, omega, converged)


def write_csv(result: Track, path: Path) -> None:
    """One row per parameter value and mode, the columns of the sweep contract."""
    with open(path, "w", newline="", encoding="utf-8") as handle:
        out = csv.writer(handle)
        out.writerow([result.name, "mode", "n", "omega_re", "omega_im", "frequency_hz", "quality_factor", "status"])
        for i, value in enumerate(result.values):
            for k in range(result.n.size):
                w = result.omega[i, k]
                ok = bool(result.converged[i, k])
                q = w.real / (2 * w.imag) if ok and w.imag != 0 else ""
                out.writerow([f"{value:.6g}", k + 1, int(result.n[k]), f"{w.real:.10g}" if ok else "",
                              f"{w.imag:.10g}" if ok else "", f"{w.real / (2 * np.pi):.10g}" if ok else "",
                              f"{q:.6g}" if q != "" else "", "ok" if ok else "no-convergence"])


def classify(parameters: TankParameters, modes: list[Mode], steps: int = 40) -> list[str]:
    """Mode kind by continuation to zero coupling: each root is continued along load_width
    from its value down to 1e-10 of it. With no load the characteristic function factors into
    the in-vacuo beam determinant times the fluid's mean-velocity factor, so the end point is
    either an in-vacuo cantilever frequency ("beam") or a root of the fluid factor ("fluid").
    A root that cannot be continued keeps Mode.provisional_kind (overdamped or oscillating)."""
    from .cantilever import angular_frequency

    coupled = [m for m in modes if m.n is not None]
    kinds = {id(m): m.provisional_kind for m in modes}
    if coupled:
        width = parameters.effective_load_width
        values = width * np.geomspace(1.0, 1e-10, steps)
        result = track(replace(parameters, load_width=width), "load_width", values, coupled)
        p = parameters
        top = max(abs(m.omega) for m in coupled)
        vacuum = []
        k = 1
        while True:
            w = angular_frequency(k, p.E, p.width, p.thickness, p.rho_beam, p.length)
            vacuum.append(w)
            if w > 2 * top:
                break
            k += 1
        vacuum = np.array(vacuum)
        for j, m in enumerate(coupled):
            if result.converged[:, j].all():
                end = result.omega[-1, j]
                kinds[id(m)] = "beam" if np.min(np.abs(end - vacuum) / vacuum) < 1e-6 else "fluid"
    return [kinds[id(m)] for m in modes]
