"""Mode shapes, fluid fields and the energy share of a coupled mode.

At a root omega of D(.; n) the 9x9 system M9 X = 0 has a null vector X (beam coefficients
in the local bases and the scaled fluid amplitude). The generated rows give the deflection
u(y) = row(y) . X along the beam, (32)-(33), and the generated fluid field gives psi, vx, vy
of (23)-(27) anywhere in the tank. Kinetic energies, per cycle amplitude:

    beam  = 1/2 rho_beam S |omega|^2 int |u|^2 dy
    fluid = 1/2 rho_fluid load_width int int |v|^2 dx dy   (the 2-D field spans load_width)

``beam_energy_share`` = beam/(beam + fluid). (In the paper's mean-matching model the fluid in
the whole tank is driven by the beam's mean velocity, so even the in-vacuo-like mode at
633 rad/s of odd n has a small beam share; see docs/certification.md, "Kind".)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..generated_modules import load
from ..linalg import null_vector
from ..parameters import TankParameters
from .model import TankModel


@dataclass(frozen=True)
class ModeShape:
    y: NDArray[np.float64]  # along the beam, tip to clamp (m)
    u: NDArray[np.complex128]  # deflection; the largest displacement, beam or fluid, is 1
    x_grid: NDArray[np.float64]
    y_grid: NDArray[np.float64]
    psi: NDArray[np.complex128]  # stream function, same normalisation as u
    vx: NDArray[np.complex128]
    vy: NDArray[np.complex128]
    beam_energy_share: float


def mode_shape(parameters: TankParameters, omega: complex, n: int | None, points: int = 201,
               grid: int | tuple[int, int] = 61) -> ModeShape:
    """Beam deflection and fluid field of the tank model's mode at ``omega``.

    From the null vector of M9 at the root: u(y) on each beam segment (the paper's (41)-(42)
    bases) and the fluid field psi, vx, vy of (23)-(27) on a tank grid.

    Parameters
    ----------
    parameters : TankParameters
    omega : complex
        A root (rad/s), e.g. ``spectrum.modes[k].omega``.
    n : int or None
        Its fluid wavenumber index; None in vacuo.
    points : int
        Points along the beam.
    grid : int or (int, int)
        Grid points across the tank per direction, or (across x, across y).

    Returns
    -------
    ModeShape
        ``y`` and ``u`` along the beam, ``psi``, ``vx``, ``vy`` on the grid, and
        ``beam_energy_share``.
    """
    model = TankModel(parameters)
    module = load("tank")
    args = parameters.as_arguments()
    p = parameters
    index = n or 1
    M = model.augmented_matrix(omega, index)
    if n is None:  # in vacuo: the beam block alone, no fluid amplitude
        X = np.concatenate([null_vector(M[:8, :8]), [0.0]])
    else:
        X = null_vector(M)
    tip, surface, clamp = p.tank_depth - p.immersion, p.tank_depth, p.tank_depth - p.immersion + p.length
    y = np.linspace(tip, clamp, points)
    wet = y <= surface
    u = np.empty(points, dtype=complex)
    u[wet] = module.wet_shape_row(omega, index, y[wet], *args) @ X
    u[~wet] = module.dry_shape_row(omega, index, y[~wet], *args) @ X
    nx, ny = (grid, grid) if isinstance(grid, int) else grid
    x_grid = np.linspace(0.0, p.tank_width, nx)
    y_grid = np.linspace(0.0, p.tank_depth, ny)
    field = module.fluid_field(omega, index, x_grid[None, :], y_grid[:, None], *args) * X[8]
    # Normalise by the largest displacement amplitude, of the beam (|u|) or of the fluid
    # (|v|/|omega|), with the phase of that largest value.
    displacement = np.abs(field[..., 1:]).max(axis=-1) / abs(omega)
    if np.abs(u).max() >= displacement.max():
        norm = u[np.argmax(np.abs(u))]
    else:
        i = np.unravel_index(np.argmax(displacement), displacement.shape)
        v = field[i][1:][np.argmax(np.abs(field[i][1:]))]
        norm = abs(v) / abs(omega) * np.exp(1j * np.angle(v))
    u, field = u / norm, field / norm
    psi, vx, vy = field[..., 0], field[..., 1], field[..., 2]
    beam_energy = 0.5 * p.rho_beam * p.width * p.thickness * abs(omega) ** 2 * np.trapezoid(np.abs(u) ** 2, y)
    speed2 = np.abs(vx) ** 2 + np.abs(vy) ** 2
    across = np.trapezoid(speed2, x_grid, axis=1)
    fluid_energy = 0.5 * p.rho_fluid * p.effective_load_width * np.trapezoid(across, y_grid)
    share = float(beam_energy / (beam_energy + fluid_energy)) if n is not None else 1.0
    return ModeShape(y, u, x_grid, y_grid, psi, vx, vy, share)
