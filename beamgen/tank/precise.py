"""The coupled model's T(omega) again, in high precision: an independent check of a root.

beamgen.tank.operator evaluates T in double precision through the fast path of
beamgen.tank.product (a node's mirror image by a division, the nodes near the ends by Taylor
moments) and batched linear algebra. Here every omega-dependent part of T is computed again
from the generated mpmath twins (generated/tank_green_mp.py) at ``digits`` digits, with a plain
exponential at every node of the product rules and a 4 x 4 solve per index:

- the direct terms: sum_n c_n exp(-q_n r) at the correlation's nodes, against the correlation,
  and the free-space shapes' coefficients against their integrals;
- the reflections: the moments int phi_i exp(-q (y - tip)) and int phi_i exp(-q (H - y)) by
  the end rule, then E^T diag(row) M^-1 S E per index;
- the beam: j omega G_b's modal weights.

The omega-free parts (the steady blocks, the free-space shapes' and the surface images'
integrals, the basis' moments of exp(-beta y), the rules' nodes and weights, the beam's
shapes) are the operator's, taken as exact: this checks the evaluation of the discretised
problem, not the discretisation (beamgen.tank.accuracy estimates that). The residual of a
root is sigma_min/sigma_max of this T there.
"""

from __future__ import annotations

import mpmath
import numpy as np

from ..generated_modules import load
from .operator import SIDES, Operator


def _mp(values: np.ndarray) -> list:
    """A numpy array as nested lists of mpmath numbers (exact: each double is representable)."""
    if values.ndim == 0:
        return mpmath.mpmathify(complex(values)) if np.iscomplexobj(values) else mpmath.mpf(float(values))
    return [_mp(v) for v in values]


def matrix(operator: Operator, omega: complex, digits: int = 30) -> mpmath.matrix:
    """T(omega) at ``digits`` digits, components (x, y) as in Operator.matrix."""
    parts = operator.parts()
    p, size = operator.parameters, operator.resolution.size
    module = load("tank_green_mp")
    arguments = p.as_arguments()
    with mpmath.workdps(digits):
        w = mpmath.mpc(omega)
        nu = mpmath.mpf(p.viscosity) / mpmath.mpf(p.rho_fluid)
        r, from_tip, from_top, tip = (_mp(parts[k]) for k in ("r", "from_tip", "from_top", "tip"))
        end_basis = _mp(parts["end_basis"])
        # the correlation's columns, one per (i, j) entry, and the free-space shapes' likewise
        columns = {side: list(zip(*_mp(parts["correlation"][side]))) for side in SIDES}
        T = mpmath.zeros(2 * size, 2 * size)
        for block, indices in parts["indices"].items():
            a, b = block
            value = mpmath.matrix(_mp(parts["steady"][block] + parts["image"][block]))
            for side in SIDES:
                shaped = list(zip(*_mp(parts["free"][(block, side)])))
                summed = [mpmath.mpc(0)] * len(r)
                coefficients = []
                for n in indices:
                    n = int(n)
                    q = mpmath.sqrt((mpmath.pi * n / p.tank_width) ** 2 + 1j * w / nu)
                    c = getattr(module, f"direct_{block}_{side}_stokes")(w, n, *arguments)
                    summed = [s + c * mpmath.exp(-q * rk) for s, rk in zip(summed, r)]
                    coefficients += list(getattr(module, f"direct_{block}_{side}_free")(w, n, *arguments))
                entries = [mpmath.fdot(summed, column) + mpmath.fdot(coefficients, free)
                           for column, free in zip(columns[side], shaped)]
                for k, entry in enumerate(entries):
                    value[k // size, k % size] += entry
            steady_moments = parts["beta_moments"][block]
            for k, n in enumerate(indices):
                n = int(n)
                q = mpmath.sqrt((mpmath.pi * n / p.tank_width) ** 2 + 1j * w / nu)
                up = [mpmath.exp(-q * d) for d in from_tip]
                down = [mpmath.exp(-q * d) for d in from_top]
                bottom = mpmath.exp(-q * tip)
                E = mpmath.matrix(4, size)
                for i in range(size):
                    E[0, i], E[1, i] = (mpmath.mpf(float(x)) for x in steady_moments[k, :, i])
                    E[2, i] = bottom * mpmath.fdot(end_basis[i], up)
                    E[3, i] = mpmath.fdot(end_basis[i], down)
                M = module.reflection_matrix(w, n, *arguments)
                row = getattr(module, f"reflection_row_{a}")(w, n, *arguments)
                S = getattr(module, f"reflection_source_{b}")(w, n, *arguments)
                P = mpmath.inverse(M) * S
                Q = mpmath.matrix(4, 4)
                for i in range(4):
                    for j in range(4):
                        Q[i, j] = row[i] * P[i, j]
                value += E.T * Q * E
            if block == "xx":
                shapes = _mp(parts["beam_shapes"])
                weights = [1j * w / (mpmath.mpf(parts["modal_mass"]) * (mpmath.mpf(float(wk)) ** 2 - w**2))
                           for wk in parts["beam_frequencies"]]
                for i in range(size):
                    for j in range(size):
                        value[i, j] += mpmath.fdot([wk * si for wk, si in zip(weights, shapes[i])], shapes[j])
            rows = 0 if a == "x" else size
            cols = 0 if b == "x" else size
            for i in range(size):
                for j in range(size):
                    T[rows + i, cols + j] = value[i, j]
    return T


def residual(operator: Operator, omega: complex, digits: int = 30) -> float:
    """sigma_min/sigma_max of :func:`matrix` at ``omega``: at a mode, the distance to a
    singular T in units of its size, computed without the double-precision fast path."""
    with mpmath.workdps(digits):
        singular = mpmath.svd_c(matrix(operator, omega, digits), compute_uv=False)
        values = [abs(s) for s in singular]
        return float(min(values) / max(values))
