"""The plate model's characteristic function, made entire for certified counting on the imaginary axis.

det T(omega) (beamgen.plate.operator) is meromorphic. Its poles are the in-vacuo cantilever's
modes and, for every horizontal wavevector (alpha_n, gamma_m) of the exact series, the modes of
the tank with no plate at its wavenumber k: poloidal ones (the 2-D model's 4x4 reflections at
beta = k) and, for m >= 1, toroidal ones (the 2x2 reflections of beamgen.derive.plate_green,
exp(-q y) and exp(-q (H - y)) held at the bottom and free of stress at the surface). Both are
cancelled by known factors,

    F = det T prod_k (1 - omega^2/omega_k^2) prod_pairs f_p(k) f_t(k),
    f_p = exp(q H) det M_p/(q omega^2),   f_t = exp(q H) det M_t/q = 2 cosh(q H),

each even in q and so entire in omega (beamgen.tank.model: f_p is the 2-D model's tank factor at
beta = k, its double zero at omega = 0 divided out; f_t has no zero there). These modes are
those of self-adjoint Stokes problems, omega = j s with s > 0: off the imaginary axis no factor
is needed (beamgen.plate.solver). The whole terms beyond the exact series (the tail's grid below
its cut, and the m = 0 part's rest, beamgen.tank.rest) have tank modes too, at wavenumbers the
tank does not have, and the coupled model has zeros beside them that are not the tank's: they
are not cancelled but kept out of a certified box (:func:`rest_modes`); above the cut the tail
is linear in omega and adds no pole.

Which wavevectors a box needs, :func:`cancelled` finds by counting the zeros of their factors in
it, as beamgen.tank.certificate.pole_indices does by index: the factors depend on |k| alone, so
the count runs over the exact series' distinct wavenumbers in ascending order.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..generated_modules import load
from ..parameters import ParameterError, TankParameters
from ..roots import Box, Characteristic, winding_number
from ..tank.certificate import off_axis
from ..tank.model import CoupledModel, about_q_zero, reflection_factor
from .operator import Operator

Array = NDArray[np.complex128]
KINDS = ("poloidal", "toroidal")
POWERS = {"poloidal": 2, "toroidal": 0}  # the powers of omega divided out (module docstring)
SAME = 1e-10  # wavenumbers within this relative distance are one (their pairs share their tank modes)


def pair_factor(parameters: TankParameters, omega: ArrayLike, k: ArrayLike, kind: str,
                cut: bool = False) -> tuple[Array, Array]:
    """log f and f'/f of one kind's factor (module docstring) at omega (not 0) and the wavenumbers
    ``k``, broadcast; with ``cut``, without exp(q H). Near q = 0, tank.model.about_q_zero."""
    k = np.asarray(k, dtype=float)
    return about_q_zero(lambda w, wavenumber: _pair_factor(parameters, w, wavenumber, kind, cut), omega, k, k**2,
                        parameters.kinematic_viscosity)


def _pair_factor(parameters: TankParameters, omega: Array, k: NDArray[np.float64], kind: str,
                 cut: bool) -> tuple[Array, Array]:
    p, module = parameters, load("plate_green")
    q = np.sqrt(k**2 + 1j * omega / p.kinematic_viscosity)
    dq = 1j / (2 * p.kinematic_viscosity * q)
    M = getattr(module, f"{kind}_matrix")(omega, k, *p.as_arguments())
    dM = getattr(module, f"{kind}_matrix_domega")(omega, k, *p.as_arguments())
    return reflection_factor(M, dM, q, dq, p.tank_depth, omega, POWERS[kind], cut)


def rest_modes(operator: Operator, box: Box) -> int:
    """The tank modes in ``box`` of the whole terms beyond the exact series
    (Operator.rest_wavevectors), zeros of their pair factors: poles of T that F does not cancel;
    a certified box holds none. 0 off the imaginary axis, where they do not lie."""
    if off_axis(box):
        return 0
    total = 0
    for kind, ks in operator.rest_wavevectors().items():
        for k in ks:
            def both(w, _, k=float(k), kind=kind):
                return pair_factor(operator.parameters, w, k, kind)

            member = Characteristic(lambda w, _: both(w, _)[0], lambda w, _: both(w, _)[1], both).at(None)
            total += winding_number(member, box.vertices()).count
    return total


@dataclass(frozen=True)
class Poles:
    """The factors F carries in a box: the wavenumber of each cancelled pair, per kind, with
    repeats (one factor a pair), and the certificate's check beyond them."""

    poloidal: NDArray[np.float64]
    toroidal: NDArray[np.float64]
    cancelled: int  # the distinct wavenumbers cancelled: the lowest ``cancelled`` of the exact series
    beyond: tuple[tuple[int, int], ...]  # (rank of the next distinct wavenumbers, their tank modes in the box)

    @staticmethod
    def none() -> Poles:
        return Poles(np.zeros(0), np.zeros(0), 0, ())


def _distinct(k: NDArray[np.float64]) -> NDArray[np.float64]:
    """The sorted distinct values of ``k``, to SAME."""
    k = np.sort(k)
    return k[np.concatenate([[True], np.diff(k) > SAME * k[1:]])] if k.size else k


def cancelled(operator: Operator, box: Box, keep: int | None = None) -> Poles:
    """The exact pairs whose tank modes F must cancel in ``box``: those of the distinct wavenumbers
    up to the largest k with nu k^2 <= the box's top (where a wavenumber's modes begin for large k),
    grown until the next two distinct wavenumbers hold none in the box. ParameterError where that
    runs past the exact series (raise n_max and m_max). A given ``keep`` (the count of distinct
    wavenumbers cancelled) is taken as it is: a test leaves one out on purpose."""
    p = operator.parameters
    pairs = operator.wavevectors()
    groups = _distinct(np.concatenate(list(pairs.values())))
    vertices = box.vertices()

    def count(k: float) -> int:
        total = 0
        for kind, ks in pairs.items():
            if np.any(np.abs(ks - k) <= SAME * k):
                def both(w, _, kind=kind):
                    return pair_factor(p, w, k, kind)

                member = Characteristic(lambda w, _: both(w, _)[0], lambda w, _: both(w, _)[1], both).at(None)
                total += winding_number(member, vertices).count
        return total

    top = max(box.y1, 0.0)
    grow = keep is None
    last = int(np.searchsorted(groups, math.sqrt(top / p.kinematic_viscosity), side="right")) if grow else keep
    counts = [count(k) for k in groups[last:last + 2]]
    while grow and len(counts) == 2 and any(counts):
        last += 1
        counts = counts[1:] + ([count(groups[last + 1])] if last + 1 < groups.size else [])
    if len(counts) < 2:
        raise ParameterError(f"the box's tank modes reach past the plate model's exact series (its last "
                             f"wavenumber {groups[-1]:.4g} 1/m); raise n_max and m_max")
    bound = groups[last - 1] * (1 + SAME) if last else -1.0
    beyond = tuple((last + 1 + i, c) for i, c in enumerate(counts))
    return Poles(pairs["poloidal"][pairs["poloidal"] <= bound], pairs["toroidal"][pairs["toroidal"] <= bound],
                 last, beyond)


class PlateModel(CoupledModel):
    """F(omega) of the module docstring for one operator, with the pair factors of ``poles``;
    ``cut``: the factors without exp(q H), for boxes off the imaginary axis."""

    def __init__(self, operator: Operator, poles: Poles | None = None, cut: bool = True) -> None:
        super().__init__(operator.parameters, operator=operator, cut=cut)
        self.poles = poles or Poles.none()

    def log_and_dlog(self, omega: ArrayLike, n_poles: ArrayLike | None = None) -> tuple[Array, Array]:
        """log F and F'/F at each omega (``n_poles`` is the 2-D model's; the plate's are ``poles``)."""
        logs, dlogs = super().log_and_dlog(omega)
        w = np.asarray(omega, dtype=complex)
        for kind in KINDS:
            k = getattr(self.poles, kind)
            if k.size:
                log, dlog = pair_factor(self.parameters, w[..., None], k, kind, self.cut)
                logs, dlogs = logs + log.sum(axis=-1), dlogs + dlog.sum(axis=-1)
        return logs, dlogs


__all__ = ["PlateModel", "Poles", "cancelled", "pair_factor", "rest_modes"]
