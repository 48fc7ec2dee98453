"""The plate model's basis across the plate's width, and its projections on the tank's z-modes.

The force density is a sum of c_ai psi_a(z) phi_i(y): phi_i the 2-D model's Jacobi functions
along the wetted length (beamgen.tank.basis), psi_a across the width. The tank's slip walls at
z = 0 and W make the kernel a series in cos(gamma_m z), gamma_m = m pi/W, so the basis enters
through its projections P_a(gamma) = int psi_a(z) cos(gamma z) dz.

- **Free edges** (the plate clear of both walls): psi_a = (2/(pi b)) T_a(t)/sqrt(1 - t^2),
  t = 2 (z - z0)/b, Chebyshev-weighted with a plate edge's r^-1/2 at both edges. Then
  P_a(gamma) = J_a(gamma b/2) cos(gamma z0 + a pi/2), from
  int T_a(t) exp(j x t)/sqrt(1 - t^2) dt = pi j^a J_a(x) (DLMF 10.9.2).
- **Spanning** (b = W, the 2-D limit): psi_a = cos(gamma_a z)/W, the z-modes themselves, so that
  P_a(gamma_m) = delta_am/eps_m (eps_0 = 1, else 2) and only the m of the basis' orders enter.

Both are scaled so that int psi_0 dz = 1 and int psi_a dz = 0 for a >= 1: the beam, which moves
as a whole across its width, feels psi_0 alone. A plate centred in the tank (z0 = W/2) splits
the flows into two classes, named as beamgen.fem3d's symmetries: "beam", even in z about the
mid-width (the even a and the even m), which holds the beam's modes; and "odd_z", odd in z (the
odd a and m), where the plate holds still and only the fluid's own modes live. Off centre the
classes mix: every a is kept, twice as many.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy import special

from ..parameters import ParameterError, TankParameters

# the smallest gap between a free edge and its wall, as a fraction of the width: below it, the
# wall's image touches the edge and the Chebyshev basis' r^-1/2 no longer holds there
MIN_GAP = 0.02
SPANNING = 1e-12  # |W - b| <= this times W: the plate spans the tank
SYMMETRIES = ("beam", "odd_z")  # the classes of a centred plate (module docstring)


@dataclass(frozen=True)
class Width:
    """The basis across the width: its kind, its functions' orders a and the modes m it meets."""

    spanning: bool
    orders: NDArray[np.int64]  # a of each function
    width: float  # b
    centre: float  # z0
    tank_length: float  # W

    @staticmethod
    def of(parameters: TankParameters, size: int, symmetry: str = "beam") -> Width:
        """``size`` functions for the plate of ``parameters``: spanning when b = W; when the plate
        is centred, the orders of its ``symmetry`` class (module docstring), else every order.
        ParameterError where an edge nearly touches a wall, or for a class off centre."""
        p = parameters
        W, b, z0 = p.effective_tank_length, p.width, p.effective_z_position
        check_symmetry(symmetry)
        first = SYMMETRIES.index(symmetry)  # the lowest order of the class: 0 even, 1 odd
        if symmetry != "beam" and not centred(p):
            raise ParameterError(f"symmetry {symmetry} needs the plate centred across the tank (z_position = "
                                 f"tank_length/2 = {W / 2:g} m): off centre the classes mix")
        if abs(W - b) <= SPANNING * W:
            return Width(True, np.arange(first, first + 2 * size, 2), b, z0, W)
        gap = min(z0 - b / 2, W - z0 - b / 2)
        if gap < MIN_GAP * b:
            raise ParameterError(f"model plate needs the plate's edges clear of the tank's walls (a gap of at least "
                                 f"{MIN_GAP:g} of the width, {MIN_GAP * b:.3g} m) or spanning the tank "
                                 f"(tank_length = width); the gap is {gap:.3g} m")
        # centred, the even orders alone; off centre every order, twice as many, so that the
        # even part is resolved as well as centred (beam mode 2 off centre moved 3.5e-4 from 4 to
        # 6 orders, and 6e-6 from 6 to 8; docs/plate.md)
        orders = np.arange(first, first + 2 * size, 2) if centred(p) else np.arange(2 * size)
        return Width(False, orders, b, z0, W)

    @property
    def size(self) -> int:
        return self.orders.size

    @property
    def mode_step(self) -> int:
        """The step between the z-modes that meet the basis: 2 where its orders share one parity
        (a centred plate: the other parity's modes vanish), else 1."""
        return 2 if np.all(self.orders % 2 == self.orders[0] % 2) else 1

    def modes(self, m_max: int) -> NDArray[np.int64]:
        """The indices m of the z-modes the series keeps: 1..m_max (m = 0 is the 2-D part) with
        the basis' parity; spanning, only its orders."""
        if self.spanning:
            return self.orders[(self.orders >= 1) & (self.orders <= m_max)]
        start = 2 - self.orders[0] % 2 if self.mode_step == 2 else 1
        return np.arange(start, m_max + 1, self.mode_step)

    def projections(self, gamma: NDArray[np.float64]) -> NDArray[np.float64]:
        """P_a(gamma) for every function: gamma.shape + (size,). Spanning, only at the modes."""
        gamma = np.asarray(gamma, dtype=float)
        if self.spanning:
            m = np.rint(gamma * self.tank_length / math.pi)
            eps = np.where(m == 0, 1.0, 2.0)
            return (m[..., None] == self.orders).astype(float) / eps[..., None]
        x = gamma[..., None] * self.width / 2
        return special.jv(self.orders, x) * np.cos(gamma[..., None] * self.centre + self.orders * math.pi / 2)

    def smooth_pairs(self, gamma: NDArray[np.float64]) -> NDArray[np.float64]:
        """The part of P_a P_b that varies slowly from mode to mode (free edges):
        J_a J_b cos((a - b) pi/2)/2. The rest, J_a J_b cos(2 gamma z0 + (a + b) pi/2)/2, is the
        walls' image of the plate; it alternates along the modes and sums to little in a tail.
        gamma.shape + (size, size)."""
        J = special.jv(self.orders, np.asarray(gamma, dtype=float)[..., None] * self.width / 2)
        sign = np.cos((self.orders[:, None] - self.orders[None, :]) * math.pi / 2)
        return 0.5 * J[..., :, None] * J[..., None, :] * sign

    def means(self) -> NDArray[np.float64]:
        """int psi_a dz: 1 for a = 0, else 0."""
        return (self.orders == 0).astype(float)


def check_symmetry(symmetry: str) -> None:
    """ParameterError unless ``symmetry`` is a class the model carries (SYMMETRIES)."""
    if symmetry not in SYMMETRIES:
        raise ParameterError(f"model plate's symmetry must be one of {', '.join(SYMMETRIES)}, got {symmetry!r} "
                             "(the classes odd in x need the force's y- and z-components)")


def centred(parameters: TankParameters) -> bool:
    """The plate's mid-width at the tank's mid-length, to rounding."""
    W = parameters.effective_tank_length
    return abs(parameters.effective_z_position - W / 2) <= 1e-12 * W
