"""The coupled tank model at immersion 0: the beam out of the fluid.

With nothing wetted, T has no unknowns and the beam and the fluid no longer meet. F of
beamgen.tank.model reduces to

    F_0(omega) = prod_{k <= K} (1 - omega^2/omega_k^2) prod_{n <= N} f_n(omega),

the in-vacuo cantilever's factor (omega_k = (beta_k l)^2 sqrt(EI/m)/l^2, beamgen.cantilever;
K: every omega_k up to the first beyond the box) times the beam-less tank's f_n. Its zeros are
the cantilever's modes and the tank's own, exactly (closed forms, nothing discretised). They
are counted and certified as at immersion > 0 (beamgen.tank.solver): N from pole_indices,
the next two indices holding no tank mode. Each mode's residual is sigma_min/sigma_max of the
matrix it makes singular: the cantilever's 2 x 2 of its free end's conditions, or the tank's
4 x 4 reflection matrix M_n of its index n. The coupled model approaches this limit only
logarithmically in the immersion (docs/coupled_model.md, Shallow immersion).
"""

from __future__ import annotations

import mpmath
import numpy as np
from numpy.typing import NDArray

from ..cantilever import frequencies_beyond
from ..generated_modules import load
from ..mode import AXIS, on_axes
from ..parameters import TankParameters
from ..roots import Box, find_roots
from .beam import Compliance
from .certificate import POLISH, Certificate, CoupledMode, Solution, off_axis, pole_indices
from .model import Array, CoupledModel
from .shapes import Deflection


class DryModel(CoupledModel):
    """F_0 of the module docstring, with the cantilever's modes up to and just beyond ``reach``."""

    def __init__(self, parameters: TankParameters, n_poles: int, cut: bool, reach: float) -> None:
        p = self.parameters = parameters
        self.n_poles, self.cut, self.operator = n_poles, cut, None
        self._omega_k = np.array(frequencies_beyond(reach, p.E, p.width, p.thickness, p.rho_beam, p.length))

    def _coupling(self, w: Array) -> tuple[Array, Array]:
        return np.zeros(w.shape, dtype=complex), np.zeros(w.shape, dtype=complex)


def _free_end(parameters: TankParameters, omega: complex | mpmath.mpc, lib=np) -> list:
    """The clamped-free cantilever's 2 x 2 (u = A (cosh - cos) + B (sinh - sin) in x = beta y,
    u'' = u''' = 0 at the free end; the classical Euler-Bernoulli frequency matrix, e.g. Rao,
    Vibration of Continuous Systems, 2007, Sec. 11.5), x = beta l with beta^4 = m omega^2/EI, in ``lib``
    (numpy or mpmath); its determinant is 2 (1 + cos x cosh x)."""
    p = parameters
    x = (p.rho_beam * p.thickness * omega**2 / (p.E * p.thickness**3 / 12)) ** 0.25 * p.length
    c, ch, s, sh = lib.cos(x), lib.cosh(x), lib.sin(x), lib.sinh(x)
    return [[c + ch, s + sh], [sh - s, c + ch]]


def _ratio(matrix: NDArray[np.complex128]) -> NDArray[np.float64]:
    values = np.linalg.svd(matrix, compute_uv=False)
    return values[..., -1] / values[..., 0]


def solve_dry(parameters: TankParameters, box: Box, n_poles: int | None = None) -> Solution:
    """Every mode in ``box`` at immersion 0, as beamgen.tank.solver.solve: the cantilever's
    ("beam", n None) and the tank's ("fluid", n its index), sorted by |omega|, certified."""
    p = parameters
    n_poles, beyond = pole_indices(p, box, n_poles)
    model = DryModel(p, n_poles, off_axis(box), box.reach)
    search = find_roots(model.characteristic().at(None), box, polish=POLISH)
    n = np.arange(1, n_poles + 1)
    module, modes = load("tank_green"), []
    for root in (r for r in search.roots if r.real >= -AXIS * abs(r)):  # Re < 0: mirror images
        beam = float(_ratio(np.array(_free_end(p, root), dtype=complex)))
        tank = _ratio(module.reflection_matrix(root, n.astype(float), *p.as_arguments())) if n.size else np.array([])
        if tank.size and tank.min() < beam:
            modes.append(CoupledMode(on_axes(root), int(n[np.argmin(tank)]), float(tank.min()), "fluid"))
        else:
            modes.append(CoupledMode(on_axes(root), None, beam, "beam"))
    certificate = Certificate(search.counted, len(search.roots), n_poles, beyond, (), len(search.unresolved))
    return Solution(sorted(modes, key=lambda m: abs(m.omega)), certificate)


def verified_residual(parameters: TankParameters, mode: CoupledMode, digits: int = 30) -> float:
    """The mode's residual recomputed at ``digits`` digits: its 2 x 2 or M_n by mpmath (the
    generated twin for M_n), sigma_min/sigma_max by mpmath's SVD."""
    with mpmath.workdps(digits):
        omega = mpmath.mpc(mode.omega)
        if mode.n is None:
            matrix = mpmath.matrix(_free_end(parameters, omega, mpmath))
        else:
            matrix = load("tank_green_mp").reflection_matrix(omega, mode.n, *parameters.as_arguments())
        values = mpmath.svd_c(matrix, compute_uv=False)
        return float(min(values) / max(values))


def deflection(parameters: TankParameters, mode: CoupledMode, points: int = 201) -> Deflection:
    """u along the beam, tip to clamp: the cantilever's shape for a beam mode (its nearest
    omega_k), zero for a tank mode (the beam out of the fluid stays at rest)."""
    p = parameters
    s = np.linspace(0.0, p.length, points)
    if mode.kind != "beam":
        return Deflection(s, np.zeros(points, dtype=complex), True)
    omega_k = np.array(frequencies_beyond(abs(mode.omega), p.E, p.width, p.thickness, p.rho_beam, p.length))
    k = int(np.argmin(np.abs(omega_k - abs(mode.omega)))) + 1
    u = Compliance(p, p.tank_depth + s, k).shapes[k - 1].astype(complex)
    return Deflection(s, u / u[np.argmax(np.abs(u))], False)

