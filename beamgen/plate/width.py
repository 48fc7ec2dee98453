"""The plate model's basis across the plate's width, and its projections on the tank's z-modes.

The force density is a sum of c_ai psi_a(z) phi_i(y): phi_i the 2-D model's Jacobi functions
along the wetted length (beamgen.tank.basis), psi_a across the width. The tank's slip walls at
z = 0 and W make the kernel a series in cos(gamma_m z), gamma_m = m pi/W, so the basis enters
through its projections P_a(gamma) = int psi_a(z) cos(gamma z) dz.

- **Free edges** (the plate clear of both walls): psi_a = (2/(pi b)) T_a(t)/sqrt(1 - t^2),
  t = 2 (z - z0)/b, Chebyshev-weighted with a plate edge's r^-1/2 at both edges. Then
  P_a(gamma) = J_a(gamma b/2) cos(gamma z0 + a pi/2), from
  int T_a(t) exp(j x t)/sqrt(1 - t^2) dt = pi j^a J_a(x) (DLMF 10.9.2). The force's z-component
  meets sin(gamma_m z) instead: S_a(gamma) = J_a(gamma b/2) sin(gamma z0 + a pi/2).
- **Spanning** (b = W, the 2-D limit): psi_a = cos(gamma_a z)/W (sin(gamma_a z)/W for the
  z-component, a >= 1), the z-modes themselves, so that P_a(gamma_m) = delta_am/eps_m (eps_0 = 1,
  else 2) and only the m of the basis' orders enter.

Both are scaled so that int psi_0 dz = 1 and int psi_a dz = 0 for a >= 1: the beam, which moves
as a whole across its width, feels f_x's psi_0 alone. A plate centred in the tank splits the
flows into symmetry classes, named as beamgen.fem3d's (SYMMETRIES):

- across the width (z0 = W/2): even in z ("beam", "odd_x"): f_x and f_y even (the even a and m),
  f_z odd; or odd ("odd_z", "odd_xz"): the other parities. Off centre in z every a is kept,
  twice as many;
- across the plate's plane (x0 = L/2): f_x alone ("beam", "odd_z": its modes hold the beam's),
  or f_y and f_z alone ("odd_x", "odd_xz": the plate holds still). Off centre in x all three
  components couple (:func:`components`).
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
SYMMETRIES = ("beam", "odd_z", "odd_x", "odd_xz")  # the classes of a centred plate (module docstring)
COMPONENTS = ("x", "y", "z")


@dataclass(frozen=True)
class Width:
    """The basis across the width: its kind, its functions' orders a and the modes m it meets."""

    spanning: bool
    orders: NDArray[np.int64]  # a of each function
    width: float  # b
    centre: float  # z0
    tank_length: float  # W
    sine: bool = False  # the z-component's basis, which meets sin(gamma z)

    @staticmethod
    def of(parameters: TankParameters, size: int, symmetry: str = "beam", component: str = "x") -> Width:
        """``size`` functions of one component of the force for the plate of ``parameters``:
        spanning when b = W; when the plate is centred in z, the orders of its ``symmetry``
        class (module docstring), else every order. ParameterError where an edge nearly touches a
        wall, or for a class odd in z off centre."""
        p = parameters
        W, b, z0 = p.effective_tank_length, p.width, p.effective_z_position
        check_symmetry(symmetry)
        odd = symmetry in ("odd_z", "odd_xz")
        if odd and not centred(p):
            raise ParameterError(f"symmetry {symmetry} needs the plate centred across the tank (z_position = "
                                 f"tank_length/2 = {W / 2:g} m): off centre the classes mix")
        sine = component == "z"
        first = int(odd)  # the lowest order of f_x's and f_y's class: 0 even, 1 odd
        if abs(W - b) <= SPANNING * W:
            orders = np.arange(first, first + 2 * size, 2)
            return Width(True, orders[orders >= 1] if sine else orders, b, z0, W, sine)
        gap = min(z0 - b / 2, W - z0 - b / 2)
        if gap < MIN_GAP * b:
            raise ParameterError(f"model plate needs the plate's edges clear of the tank's walls (a gap of at least "
                                 f"{MIN_GAP:g} of the width, {MIN_GAP * b:.3g} m) or spanning the tank "
                                 f"(tank_length = width); the gap is {gap:.3g} m")
        # centred, the even orders alone; off centre every order, twice as many, so that the
        # even part is resolved as well as centred (beam mode 2 off centre moved 3.5e-4 from 4 to
        # 6 orders, and 6e-6 from 6 to 8; docs/plate.md)
        first ^= int(sine)  # f_z is odd where f_x and f_y are even
        orders = np.arange(first, first + 2 * size, 2) if centred(p) else np.arange(2 * size)
        return Width(False, orders, b, z0, W, sine)

    @property
    def size(self) -> int:
        return self.orders.size

    @property
    def mode_step(self) -> int:
        """The step between the z-modes that meet the basis: 2 where its orders share one parity
        (a centred plate: the other parity's modes vanish), else 1."""
        return 2 if self.size and np.all(self.orders % 2 == self.orders[0] % 2) else 1

    def modes(self, m_max: int) -> NDArray[np.int64]:
        """The indices m of the z-modes the series keeps: 1..m_max (m = 0 is the 2-D part) with
        the basis' parity (a sine's the other one's); spanning, only its orders."""
        if self.spanning:
            return self.orders[(self.orders >= 1) & (self.orders <= m_max)]
        if not self.size:
            return np.zeros(0, dtype=int)
        start = 2 - (self.orders[0] + self.sine) % 2 if self.mode_step == 2 else 1
        return np.arange(start, m_max + 1, self.mode_step)

    @property
    def phase(self) -> float:
        """The projection's phase: P_a = J_a cos(theta_a), S_a = J_a cos(theta_a - pi/2)."""
        return -math.pi / 2 if self.sine else 0.0

    def projections(self, gamma: NDArray[np.float64]) -> NDArray[np.float64]:
        """P_a(gamma) (S_a for the z-component) for every function: gamma.shape + (size,).
        Spanning, only at the modes."""
        gamma = np.asarray(gamma, dtype=float)
        if self.spanning:
            m = np.rint(gamma * self.tank_length / math.pi)
            eps = np.where(m == 0, 1.0, 2.0)
            return (m[..., None] == self.orders).astype(float) / eps[..., None]
        x = gamma[..., None] * self.width / 2
        return special.jv(self.orders, x) * np.cos(gamma[..., None] * self.centre + self.orders * math.pi / 2
                                                   + self.phase)

    def smooth_pairs(self, gamma: NDArray[np.float64], other: Width | None = None) -> NDArray[np.float64]:
        """The part of this basis' projection times ``other``'s (default: this one's) that varies
        slowly from mode to mode (free edges): J_a J_b cos((a - b) pi/2 + phase - other's phase)/2.
        The rest, J_a J_b cos(2 gamma z0 + (a + b) pi/2 + both phases)/2, is the walls' image of the
        plate; it alternates along the modes and sums to little in a tail. gamma.shape + (size,
        other's size)."""
        other = other or self
        gamma = np.asarray(gamma, dtype=float)[..., None] * self.width / 2
        J, K = special.jv(self.orders, gamma), special.jv(other.orders, gamma)
        sign = np.cos((self.orders[:, None] - other.orders[None, :]) * math.pi / 2 + self.phase - other.phase)
        return 0.5 * J[..., :, None] * K[..., None, :] * sign

    def means(self) -> NDArray[np.float64]:
        """int psi_a dz: 1 for a = 0, else 0 (and 0 for the z-component's sines)."""
        return ((self.orders == 0) & (not self.sine)).astype(float)


def check_symmetry(symmetry: str) -> None:
    """ParameterError unless ``symmetry`` is a class the model carries (SYMMETRIES)."""
    if symmetry not in SYMMETRIES:
        raise ParameterError(f"model plate's symmetry must be one of {', '.join(SYMMETRIES)}, got {symmetry!r}")


def components(parameters: TankParameters, symmetry: str) -> tuple[str, ...]:
    """The force's components in the class (module docstring): f_x alone, or f_y and f_z, for
    a plate centred in x; all three off centre, where only the classes even in x are taken."""
    L = parameters.tank_width
    odd_x = symmetry in ("odd_x", "odd_xz")
    if abs(parameters.position - L / 2) <= 1e-12 * L:
        return ("y", "z") if odd_x else ("x",)
    if odd_x:
        raise ParameterError(f"symmetry {symmetry} needs the plate centred in x (position = tank_width/2 = "
                             f"{L / 2:g} m): off centre in x the force's components all couple")
    return COMPONENTS


def centred(parameters: TankParameters) -> bool:
    """The plate's mid-width at the tank's mid-length, to rounding."""
    W = parameters.effective_tank_length
    return abs(parameters.effective_z_position - W / 2) <= 1e-12 * W
