"""The plate model's series terms along the length: for each horizontal wavevector k, the Galerkin
matrices of its poloidal and toroidal Green's functions (beamgen.derive.plate_green), their
exponentials integrated against the length basis by the 2-D model's product rules
(beamgen.tank.operator.stokes_part, exponential_moments, reflected_sum).

Arrays come in rows, each with its own omega and a set of wavevectors (indices) whose weighted
terms the row sums: the product rules and the reflections sum over the last axis alone, so rows
are independent. The operator's rows are (point, z-mode) with the x-indices as indices; the
tail's are single wavevectors.
"""

from __future__ import annotations

from types import ModuleType

import numpy as np
from numpy.typing import NDArray

from ..tank import product
from ..tank.rules import Rules, exponential_moments, reflected_sum, stokes_part

Matrix = NDArray[np.complex128]
SIDES = ("above", "below")
TOROIDAL = "toroidal"  # the key of the toroidal system among a row's solved sources
# the poloidal block of a pair (velocity component, force component) of the plate's force:
# the horizontal ones act through U (along the wavevector), y through C (beamgen.derive.plate_green)
POLOIDAL_BLOCK = {(a, b): ("y" if a == "y" else "x") + ("y" if b == "y" else "x") for a in "xyz" for b in "xyz"}


def shares(a: str, b: str, alpha: NDArray, gamma: NDArray) -> tuple[NDArray, NDArray | None]:
    """The weights of G_p (the block POLOIDAL_BLOCK[a, b]) and G_t in the velocity a of a force b
    at the wavevectors (alpha, gamma): a horizontal component puts (alpha, gamma)/k of itself
    along the wavevector and (gamma, -alpha)/k across it, y is along C alone
    (beamgen.derive.plate_green). The toroidal weight is None unless both are horizontal."""
    k = np.hypot(alpha, gamma)
    along = {"x": alpha / k, "z": gamma / k, "y": 1.0}
    across = {"x": gamma / k, "z": -alpha / k}
    toroidal = across[a] * across[b] if a != "y" and b != "y" else None
    return along[a] * along[b] * np.ones_like(k), toroidal


def free_integrals(rules: Rules, k: NDArray[np.float64]) -> dict[str, NDArray[np.float64]]:
    """int int_side phi_i phi_j exp(-k |y - s|) for each wavenumber: k.shape + (size^2,), per side."""
    out = {}
    for side in SIDES:
        columns = rules.correlation[side]
        out[side] = (product.decay(k.ravel(), rules.r) @ columns).reshape(k.shape + columns.shape[1:])
    return out


def steady_moments(rules: Rules, k: NDArray[np.float64]) -> NDArray[np.float64]:
    """int phi_i exp(-k y) and int phi_i exp(-k (H - y)) for each wavenumber: k.shape + (2, size)."""
    flat, end = k.ravel(), rules.end_basis.T
    moments = np.stack([np.exp(-flat * rules.tip)[:, None] * (product.decay(flat, rules.from_tip) @ end),
                        product.decay(flat, rules.from_top) @ end], axis=1)
    return moments.reshape(k.shape + moments.shape[-2:])


def systems(half: bool) -> tuple[str, str]:
    """The generated reflection systems' prefixes, poloidal and toroidal: the tank's (no slip at
    the bottom) or, ``half``, the half-space's (no bottom: beamgen.derive.tank_green.half_space_system)."""
    return ("poloidal_half", "toroidal_half") if half else ("poloidal", "toroidal")


def _reflection_weights(f, block: str, along: NDArray, across: NDArray | None,
                        solved: dict, half: bool = False) -> tuple[Matrix, Matrix]:
    """The poloidal block's reflections' weights (tank.operator.reflection_weights on the
    generated 4x4 system: the row of its velocity, the source of its force) times ``along``,
    plus, where ``across`` is given, the toroidal ones times it: its 2x2 system on the
    q-exponentials, inverted in closed form, its row 1 on both. ``solved`` keeps M^-1 S per
    source (and the toroidal one) for the next block of the same rows. ``half``: the systems
    of :func:`systems`."""
    a, b = block
    poloidal, toroidal = systems(half)
    if b not in solved:
        M, dM, S, dS = (f(name) for name in (f"{poloidal}_matrix", f"{poloidal}_matrix_domega",
                                             f"{poloidal}_source_{b}", f"{poloidal}_source_{b}_domega"))
        P = np.linalg.solve(M, S)
        solved[b] = (P, np.linalg.solve(M, dS - dM @ P))
    P, dP = solved[b]
    weight = along[..., None]
    R, dR = (weight * f(f"poloidal_row_{a}"))[..., None], (weight * f(f"poloidal_row_{a}_domega"))[..., None]
    Q, dQ = R * P, dR * P + R * dP
    if across is None:
        return Q, dQ
    if TOROIDAL not in solved:
        M, dM = f(f"{toroidal}_matrix"), f(f"{toroidal}_matrix_domega")
        S, dS = f(f"{toroidal}_source"), f(f"{toroidal}_source_domega")
        inverse = np.stack([np.stack([M[..., 1, 1], -M[..., 0, 1]], axis=-1),
                            np.stack([-M[..., 1, 0], M[..., 0, 0]], axis=-1)], axis=-2)
        inverse /= (M[..., 0, 0] * M[..., 1, 1] - M[..., 0, 1] * M[..., 1, 0])[..., None, None]
        P = inverse @ S
        solved[TOROIDAL] = (P, inverse @ (dS - dM @ P))
    P, dP = solved[TOROIDAL]
    weight = across[..., None, None]
    return (Q + np.concatenate([np.zeros_like(P), weight * P], axis=-2),
            dQ + np.concatenate([np.zeros_like(dP), weight * dP], axis=-2))


def wavevector_sums(rules: Rules, module: ModuleType, arguments: tuple, nu: float, omega: NDArray[np.complex128],
                    k: NDArray[np.float64], weights: list[tuple[str, NDArray[np.float64], NDArray[np.float64] | None]],
                    free: dict[str, NDArray[np.float64]], moments: NDArray[np.float64],
                    half: bool = False) -> list[tuple[Matrix, Matrix]]:
    """For each (block, along, across) of ``weights``: the sum over each row's indices of
    along G_p(k) + across G_t(k) at the row's omega, G_p the poloidal ``block``
    (beamgen.derive.plate_green.POLOIDAL_BLOCKS) and G_t the toroidal kernel (only with the
    horizontal block "xx"; across None: none), as Galerkin matrices along the length, and the
    omega-derivative: (rows, size, size) each. The sums share the generated functions' values,
    the exponentials and their moments. ``omega``: (rows,); ``k``, ``along``, ``across``: (rows,
    indices); ``free`` and ``moments``: :func:`free_integrals` and :func:`steady_moments` of ``k``;
    ``half``: the half-space's reflections in place of the tank's (:func:`systems`)."""
    size = rules.end_basis.shape[0]
    w = omega[:, None]
    q = np.sqrt(k**2 + 1j * w / nu)
    dq = 1j / (2 * nu * q)
    prepared = module.prepare(w, k, *arguments)
    values: dict[str, NDArray[np.complex128]] = {}

    def f(name: str) -> NDArray[np.complex128]:
        if name not in values:
            values[name] = getattr(module, name)(w, k, *arguments, prepared=prepared)
        return values[name]

    exponentials = rules.separation.exponentials(q.ravel())
    E, dE = exponential_moments(rules, q, dq, moments)
    solved: dict = {}
    out = []
    for block, along, across in weights:
        def stokes(side: str, d: str) -> NDArray[np.complex128]:
            value = along * f(f"poloidal_{block}_{side}_stokes{d}")
            return value if across is None else value + across * f(f"toroidal_stokes{d}")

        value, dvalue = stokes_part(rules, {side: (stokes(side, ""), stokes(side, "_domega")) for side in SIDES}, q,
                                    dq, size, exponentials)
        for side in SIDES:
            name = f"poloidal_{block}_{side}_free"
            c = np.stack([f(name)[..., 0], f(f"{name}_domega")[..., 0]], axis=1)
            part = np.einsum("rdn,rnc->rdc", c * along[:, None, :], free[side])
            value += part[:, 0].reshape(-1, size, size)
            dvalue += part[:, 1].reshape(-1, size, size)
        Q, dQ = _reflection_weights(f, block, along, across, solved, half)
        part, dpart = reflected_sum(E, dE, Q, dQ)
        out.append((value + part, dvalue + dpart))
    return out
