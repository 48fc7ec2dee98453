"""The coupled tank model's characteristic function, made entire for certified counting.

det T(omega) (beamgen.tank.operator) is meromorphic: its poles are the in-vacuo cantilever's
modes (through the compliance's modal sum) and the modes of the tank with no beam (through the
reflections of every index n). Both are cancelled by known factors,

    F(omega) = det T(omega) prod_k (1 - omega^2/omega_k^2) prod_{n <= n_poles} f_n(omega),

with f_n = exp(q H) det M_n(q)/(q omega^2), M_n the 4x4 reflection matrix (generated
reflection_matrix). exp(q H) det M_n is odd in q (q -> -q swaps M_n's last two columns, up to
exp(q H) each), so f_n depends on q^2 only: entire in omega, with no branch cut. At omega = 0,
q = beta_n, and the solutions exp(+-q y) of (D^2 - beta^2)(D^2 - q^2) merge with exp(+-beta y):
det M_n has a double zero there (counted for n = 1..150 in tests/test_tank_coupled.py), which
omega^2 divides out. So f_n is zero exactly at the tank's modes of index n, and a contour may
enclose omega = 0. Which indices need cancelling, the solver finds by counting the zeros of f_n
in its box (beamgen.tank.certificate.pole_indices).

Off the imaginary axis, exp(q H) only adds a steady growth and turn (some 500 in modulus and
phase over a beam mode's box, which the argument principle must then sample finely). The
beam-less tank's modes are the eigenvalues of a self-adjoint Stokes operator, omega = j s with
s > 0, and q's branch cut lies on the same half axis; so on a contour that does not meet the
imaginary axis, det M_n/(q omega^2) alone (``cut=True``) is analytic inside and has the same
zeros. The solver uses it there.

F's zeros are the coupled modes, and a tank mode that the beam does not feel (a pole of det T
that is absent): the solver tells them apart by the smallest singular value of T.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..generated_modules import load
from ..parameters import TankParameters
from ..roots import Characteristic
from .operator import Operator, Resolution, wavenumbers

Array = NDArray[np.complex128]


def reflection_factor(M: Array, dM: Array, q: Array, dq: Array, depth: float, omega: Array, power: int,
                      cut: bool) -> tuple[Array, Array]:
    """log f and f'/f of f = exp(q H) det M/(q omega^power), M(omega) a reflection system on the
    exponentials exp(-q y), exp(-q (H - y)) with dM = dM/domega; with ``cut``, without exp(q H)
    (for contours off the imaginary axis, the module docstring)."""
    sign, log_det = np.linalg.slogdet(M)
    trace = np.trace(np.linalg.solve(M, dM), axis1=-2, axis2=-1)
    growth = 0.0 if cut else 1.0
    return (np.log(sign) + log_det + growth * q * depth - np.log(q) - power * np.log(omega),
            trace + growth * dq * depth - dq / q - power / omega)


# Within MERGED of q = 0 (|q^2| < MERGED k^2, about omega = j nu k^2 on the imaginary axis) the
# exponentials exp(+-q y) of a reflection system merge: f'/f, evaluated as it is, loses some
# 1e-16 k^2/|q^2| of itself (3.6e-3 at |q^2| = 1e-10 k^2), and M is singular at q = 0. The
# factors are entire there (the module docstring), so their values come from the mean of those at
# q^2 -+ 2j MERGED k^2, both at least MERGED out: exact to O((MERGED k^2/|q^2 - q_mode^2|)^2).
MERGED = 1e-6


def about_q_zero(evaluate: Callable[[Array, NDArray], tuple[Array, Array]], omega: ArrayLike, index: ArrayLike,
                 k2: ArrayLike, nu: float) -> tuple[Array, Array]:
    """``evaluate(omega, index)`` (log f and f'/f of a reflection factor at wavenumber^2 ``k2``,
    broadcast against omega and ``index``), but within MERGED of q = 0 the mean of two points
    about it, the log on the branch of the first."""
    omega, index, k2 = np.broadcast_arrays(np.asarray(omega, dtype=complex), np.asarray(index, dtype=float),
                                           np.asarray(k2, dtype=float))
    near = np.abs(k2 + 1j * omega / nu) < MERGED * k2
    if not near.any():
        return evaluate(omega, index)
    shift = np.where(near, 2 * MERGED * nu * k2, 0.0)  # q^2 moves by -+2j MERGED k^2
    log, dlog = (np.array(v, dtype=complex) for v in evaluate(omega + shift, index))  # near: moved to one side
    log_below, dlog_below = evaluate(omega[near] - shift[near], index[near])
    step = log_below - log[near]
    step.imag = (step.imag + np.pi) % (2 * np.pi) - np.pi  # the same branch of log f on both sides
    log[near] += step / 2
    dlog[near] = (dlog[near] + dlog_below) / 2
    return log[()], dlog[()]


def tank_factor(parameters: TankParameters, omega: ArrayLike, n: ArrayLike, cut: bool = False) -> tuple[Array, Array]:
    """log f_n and f_n'/f_n at omega (not 0) and the indices ``n``, broadcast against each other,
    f_n = exp(q H) det M_n/(q omega^2); with ``cut``, without exp(q H) (for contours off the
    imaginary axis, the module docstring). Near q = 0, :func:`about_q_zero`."""
    n = np.asarray(n, dtype=float)
    return about_q_zero(lambda w, index: _tank_factor(parameters, w, index, cut), omega, n,
                        (n * np.pi / parameters.tank_width) ** 2, parameters.kinematic_viscosity)


def _tank_factor(parameters: TankParameters, omega: Array, n: NDArray[np.float64], cut: bool) -> tuple[Array, Array]:
    p, module = parameters, load("tank_green")
    q, dq = wavenumbers(p, omega, n)
    M = module.reflection_matrix(omega, n, *p.as_arguments())
    dM = module.reflection_matrix_domega(omega, n, *p.as_arguments())
    return reflection_factor(M, dM, q, dq, p.tank_depth, omega, 2, cut)


class CoupledModel:
    """F(omega) of the module docstring, through log F and F'/F, for one set of parameters."""

    def __init__(self, parameters: TankParameters | None = None, resolution: Resolution = Resolution(),
                 n_poles: int = 0, cut: bool = False, operator: Operator | None = None) -> None:
        self.parameters = parameters or TankParameters()
        # an operator already built for these parameters and resolution may be passed in
        self.operator = operator or Operator(self.parameters, resolution)
        self.n_poles = n_poles  # indices 1..n_poles have their tank modes cancelled
        self.cut = cut  # the tank factors without exp(q H): for contours off the imaginary axis
        self._omega_k = self.operator.beam_frequencies

    def tank_factor(self, omega: ArrayLike, n: ArrayLike) -> tuple[Array, Array]:
        """:func:`tank_factor` for these parameters."""
        return tank_factor(self.parameters, omega, n, self.cut)

    def log_and_dlog(self, omega: ArrayLike, n_poles: ArrayLike | None = None) -> tuple[Array, Array]:
        """log F and F'/F at each omega; ``n_poles`` (broadcast against omega) replaces the
        model's count of cancelled indices point by point."""
        omega = np.asarray(omega, dtype=complex)
        cancelled = np.broadcast_to(self.n_poles if n_poles is None else np.asarray(n_poles, dtype=int), omega.shape)
        w, cancelled = omega.reshape(-1), cancelled.reshape(-1)
        logs, dlogs = self._coupling(w)
        beam = 1 - w[:, None] ** 2 / self._omega_k**2
        logs += np.sum(np.log(beam), axis=-1)
        dlogs += np.sum(-2 * w[:, None] / self._omega_k**2 / beam, axis=-1)
        for count in np.unique(cancelled[cancelled > 0]):
            rows = np.flatnonzero(cancelled == count)
            tank_log, tank_dlog = self.tank_factor(w[rows, None], np.arange(1, count + 1))
            logs[rows] += tank_log.sum(axis=-1)
            dlogs[rows] += tank_dlog.sum(axis=-1)
        return logs.reshape(omega.shape), dlogs.reshape(omega.shape)

    def _coupling(self, w: Array) -> tuple[Array, Array]:
        """log det T and its omega-derivative at the points ``w`` (1-d)."""
        T, dT = self.operator.matrices(w)
        sign, log = np.linalg.slogdet(T)
        return log + np.log(sign), np.trace(np.linalg.solve(T, dT), axis1=-2, axis2=-1)

    def characteristic(self) -> Characteristic:
        """F as a roots.Characteristic whose parameter is the count of cancelled indices (None:
        the model's own)."""
        return Characteristic(lambda w, p: self.log_and_dlog(w, p)[0], lambda w, p: self.log_and_dlog(w, p)[1],
                              lambda w, p: self.log_and_dlog(w, p))
