"""Modes of the tank with no beam: the analytic reference of the finite-element fluid.

f(omega; n) = det R(omega; n)/omega^2, R the generated 4x4 of the fluid's boundary
conditions (beamgen.derive.rigid_tank). det R has a double zero at omega = 0 for every n
(p = -rho j omega phi leaves the potential part without pressure there; proved by the
series of det R in tests/test_rigid_tank.py); dividing by omega^2 removes it, so f is entire
and nonzero at 0, and every root of f is a mode. Roots are certified by the argument
principle like the coupled model's (beamgen.roots), per n, in the square
[-R/100, R] x [-R/100, R].
"""

from __future__ import annotations

from ..generated_modules import load
from ..mode import Mode
from ..parameters import TankParameters
from ..roots import Box, ContourError, find_roots, verified_residual
from .index_range import regular_n_max
from .model import TankModel
from .solver import EMPTY_INDICES_TO_STOP


def rigid_residual(parameters: TankParameters, omega: complex, n: int, digits: int = 30) -> float:
    """roots.verified_residual of the rigid tank's f = det/omega^2, by the mpmath twin."""
    twin = load("tank_mp")
    arguments = parameters.as_arguments()

    def log_derivative(z):
        return (twin.rigid_tank_determinant_domega(z, n, *arguments) / twin.rigid_tank_determinant(z, n, *arguments)
                + twin.rigid_tank_log_scale_domega(z, n, *arguments) - 2 / z)

    return verified_residual(log_derivative, omega, digits)


def modes(parameters: TankParameters, radius: float) -> tuple[list[Mode], int, int]:
    """Every mode with |Re|, Im <= ``radius`` and Re >= 0, sorted by |omega|, with the
    counted and found totals. Indices n = 1.. are searched up to index_range.regular_n_max
    (no beam, so no surface roots) and on until EMPTY_INDICES_TO_STOP consecutive ones hold
    none (as the coupled model)."""
    rigid = TankModel(parameters).characteristic("rigid")
    box = Box(-radius / 100, radius, -radius / 100, radius)
    found: list[Mode] = []
    counted = total = 0
    n, empty, floor = 0, 0, regular_n_max(parameters, radius)
    while n < floor or empty < EMPTY_INDICES_TO_STOP:
        n += 1
        search = find_roots(rigid.at(n), box)
        if search.counted != search.found:
            raise ContourError(f"rigid tank, n = {n}: counted {search.counted} roots, found {search.found}")
        counted += search.counted
        total += search.found
        empty = 0 if search.counted else empty + 1
        for root in search.roots:
            if root.real >= -1e-9 * abs(root):
                root = complex(0.0, root.imag) if abs(root.real) <= 1e-9 * abs(root) else root
                found.append(Mode(root, n, rigid_residual(parameters, root, n), "fluid"))
    return sorted(found, key=lambda m: abs(m.omega)), counted, total
