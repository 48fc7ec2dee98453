"""Runtime evaluation of the tank model's generated frequency matrices.

The characteristic function is D(omega; n) = den(Phi) sin(beta x0) Upsilon det M/immersion, with M
the paper's 8x8 matrix (F.1)-(F.3). D = det(M9) exp(log_scale) where M9 is the generated,
overflow-safe 9x9 matrix. D is entire in omega: the 9x9 form carries none of the poles
of det M (Upsilon = 0, den(Phi) = 0, tan(beta x0) = 0 or infinite), and its Omega^4 = delta^4
and Omega^4 = lambda^4 singularities are removable. Everything works on log D, which stays
finite where D itself would overflow.
"""

from __future__ import annotations

from collections.abc import Callable

import mpmath
import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..generated_modules import load
from ..linalg import trace_solve
from ..parameters import TankParameters
from ..roots import Characteristic

# The generated functions that have a quasi-static form (beamgen.derive.quasi_static).
QUASI_STATIC_FORMS = {"augmented_matrix": "augmented_matrix_quasi_static",
                      "augmented_matrix_domega": "augmented_matrix_quasi_static_domega"}


class TankModel:
    """The generated equations of the paper's model bound to one set of parameters.

    Parameters
    ----------
    parameters : TankParameters, optional
        The beam, fluid and tank (default: the paper's case, Sec. 3).
    quasi_static_ratio, mpmath_ratio : float
        Above these nu beta^2/|omega| a point is evaluated in the quasi-static form of M9,
        then by the mpmath twin (defaults: where each keeps its digits; see below).

    Notes
    -----
    ``augmented_matrix`` is M9, the paper's conditions (41)-(42) with the mean velocity
    matching (38) as a ninth row; ``frequency_matrix`` is the paper's M of (F.1)-(F.3);
    ``characteristic(kind)`` gives log f and f'/f of the entire characteristic function
    (``"coupled"``), of det M (``"paper"``), of the beam in vacuo (``"vacuum"``) or of the
    tank with no beam (``"rigid"``).
    """

    # Beyond this nu beta^2/|omega| the plain form of the generated fluid column loses digits
    # (the vortical and potential families merge as q -> beta, about 3 digits per decade
    # beyond 1): such points get the quasi-static form of M9 (beamgen.derive.quasi_static),
    # and beyond mpmath_ratio the mpmath twin.
    QUASI_STATIC_RATIO = 100.0
    # det M9 in the quasi-static form against the mpmath twin, worst of 9 cases (n = 20, 41,
    # 300; beam at 6, 7.1, 10.2 mm; tests/test_quasi_static.py): 1e-13 at a ratio of 1e2,
    # 2e-10 at 1e4, 2e-7 at 1e6
    MPMATH_RATIO = 1e4
    CHUNK = 4096  # points per block of a large evaluation

    def __init__(self, parameters: TankParameters | None = None, quasi_static_ratio: float = QUASI_STATIC_RATIO,
                 mpmath_ratio: float = MPMATH_RATIO) -> None:
        """Ratios above the defaults trade digits for speed: the plain form up to 1e4 keeps
        about 4 digits, the quasi-static form up to 1e6 about 7; enough to count zeros
        (solver.search_box), not to polish them."""
        self.parameters = parameters or TankParameters()
        self.parameters.check_planar("paper")
        self.quasi_static_ratio = quasi_static_ratio
        self.mpmath_ratio = mpmath_ratio
        self._module = load("tank")
        self._arguments = self.parameters.as_arguments()

    def augmented_matrix(self, omega: ArrayLike, n: ArrayLike) -> NDArray[np.complex128]:
        """M9, shape broadcast(omega, n) + (9, 9)."""
        return self._evaluate(("augmented_matrix",), omega, n)

    def _evaluate(self, names: tuple[str, ...], omega: ArrayLike, n: ArrayLike,
                  reduce: Callable[..., NDArray] | None = None) -> NDArray:
        """Generated functions at the points of broadcast(omega, n), CHUNK points at a time
        (blocks that stay in cache), quasi-static points redone (_redo_quasi_static).

        Without ``reduce``: the one function's values, each block written in place into the
        result. With ``reduce``: reduce(*blocks) per block, the blocks held in buffers that
        are reused from block to block, so the full matrices never exist at once."""
        omega_b, n_b = np.broadcast_arrays(np.asarray(omega, dtype=complex), np.asarray(n, dtype=float))
        w, k = omega_b.ravel(), n_b.ravel()
        # a single n stays a scalar, so that everything of n alone is computed once per block;
        # a single point is evaluated as scalars (0-d): NumPy's operations on them cost 2.5
        # times less than on arrays of one entry (a Newton step's point)
        single = w.size == 1
        points = (lambda part: w[0]) if single else (lambda part: w[part])
        n_of = (lambda part: n if np.ndim(n) == 0 else k[0]) if single else (
            (lambda part: n) if np.ndim(n) == 0 else (lambda part: k[part]))
        functions = [getattr(self._module, name) for name in names]
        hard = self.quasi_static(w, k)
        buffers: list[NDArray | None] = [None] * len(names)
        result = None
        for start in range(0, max(w.size, 1), self.CHUNK):
            part = slice(start, start + self.CHUNK)
            size = w[part].size
            blocks = []
            prepared = self._module.prepare(points(part), n_of(part), *self._arguments)
            for j, function in enumerate(functions):
                if single:
                    target = None
                elif reduce is None:
                    target = None if result is None else result[part]
                else:
                    target = None if buffers[j] is None else buffers[j][:size]
                block = function(points(part), n_of(part), *self._arguments, out=target, prepared=prepared)
                block = block[None] if single else block
                self._redo_quasi_static(names[j], block, w[part], k[part], hard[part])
                if reduce is not None and buffers[j] is None:
                    buffers[j] = block
                blocks.append(block)
            value = blocks[0] if reduce is None else reduce(*blocks)
            if result is None:
                result = np.empty((w.size,) + value.shape[1:], dtype=value.dtype)
            if reduce is not None or start == 0:
                result[part] = value
        return result.reshape(omega_b.shape + result.shape[1:])

    def ratio(self, omega: ArrayLike, n: ArrayLike) -> NDArray[np.float64]:
        """nu beta_n^2/|omega|: how quasi-static each point is."""
        p = self.parameters
        beta = np.asarray(n, dtype=float) * np.pi / p.tank_width
        with np.errstate(divide="ignore", invalid="ignore"):
            return p.kinematic_viscosity * beta**2 / np.abs(np.asarray(omega))

    def quasi_static(self, omega: ArrayLike, n: ArrayLike) -> NDArray[np.bool_]:
        """Points with ratio beyond quasi_static_ratio (the quasi-static form or the twin)."""
        return self.ratio(omega, n) > self.quasi_static_ratio

    def needs_twin(self, omega: ArrayLike, n: ArrayLike) -> NDArray[np.bool_]:
        """Points with ratio beyond mpmath_ratio (evaluated by the mpmath twin)."""
        return self.ratio(omega, n) > self.mpmath_ratio

    def _redo_quasi_static(self, name: str, block: NDArray, omega: NDArray[np.complex128], n: NDArray[np.float64],
                           hard: NDArray[np.bool_]) -> None:
        """Overwrite the quasi-static points of ``block``: by the quasi-static form where it
        exists and the ratio is at most mpmath_ratio, otherwise by the mpmath twin, at
        20 + 3 log10(ratio) digits (the plain form's loss)."""
        if not hard.any():
            return
        form = getattr(self._module, QUASI_STATIC_FORMS[name]) if name in QUASI_STATIC_FORMS else None
        if form is not None:
            medium = hard & ~self.needs_twin(omega, n)
            if medium.any():
                block[medium] = form(omega[medium], n[medium], *self._arguments)
            hard = hard & ~medium
        twin = getattr(load("tank_mp"), name)
        for i in np.flatnonzero(hard):
            with mpmath.workdps(int(20 + 3 * np.log10(min(self.ratio(omega[i], n[i]), 1e30)))):
                exact = twin(mpmath.mpc(omega[i]), int(n[i]), *self._arguments)
                block[i] = np.array(exact.tolist(), dtype=complex)

    def frequency_matrix(self, omega: ArrayLike, n: ArrayLike) -> NDArray[np.complex128]:
        """The paper's M (F.1)-(F.3) in local scaled bases, shape (..., 8, 8)."""
        return self._evaluate(("frequency_matrix",), omega, n)

    def characteristic(self, kind: str = "coupled") -> Characteristic:
        """One of the model's characteristic functions f(omega; n), as log f and f'/f
        vectorised over broadcast(omega, n) (``.at(n)`` for the root finders):

        - ``"coupled"``: D = det(M9) exp(log_scale), entire; its zeros are the coupled
          frequencies (derivative by Jacobi's formula, tr(M9^-1 dM9/domega), by LU solve);
        - ``"paper"``: det M of the paper's 8x8 (F.1)-(F.3) in its global bases (F.3); its
          derivative from the generated entry derivatives of M9 through the Schur complement;
        - ``"vacuum"``: the beam with no fluid load, det of M9's beam block (conditions
          (41)-(42)) in the paper's global bases; n is ignored;
        - ``"rigid"``: the tank with no beam, det of its 4x4 (beamgen.derive.rigid_tank) over
          omega^2 (the 4x4's double zero at omega = 0 taken out), from its overflow-safe form.
        """
        if kind == "rigid":
            m, a = self._module, self._arguments
            return Characteristic(
                lambda omega, n: (np.log(m.rigid_tank_determinant(omega, n, *a)) + m.rigid_tank_log_scale(omega, n, *a)
                                  - 2 * np.log(np.asarray(omega, dtype=complex))),
                lambda omega, n: (m.rigid_tank_determinant_domega(omega, n, *a) / m.rigid_tank_determinant(omega, n, *a)
                                  + m.rigid_tank_log_scale_domega(omega, n, *a) - 2 / np.asarray(omega, dtype=complex)))
        if kind not in _DETERMINANTS:
            raise ValueError(f"unknown characteristic {kind!r}; known: {', '.join([*_DETERMINANTS, 'rigid'])}")
        log_matrix, block, scale, fixed_n = _DETERMINANTS[kind]
        value, derivative = getattr(self._module, scale), getattr(self._module, scale + "_domega")
        pair = ("augmented_matrix", "augmented_matrix_domega")

        def index(n: ArrayLike) -> ArrayLike:
            return 1 if fixed_n else n

        def log(omega: ArrayLike, n: ArrayLike) -> NDArray[np.complex128]:
            reduce = _log_det if log_matrix == "frequency_matrix" else (lambda M9: _log_det(block(M9)))
            return self._evaluate((log_matrix,), omega, index(n), reduce) + value(omega, index(n), *self._arguments)

        def dlog(omega: ArrayLike, n: ArrayLike) -> NDArray[np.complex128]:
            return (self._evaluate(pair, omega, index(n), lambda M9, dM9: trace_solve(*block(M9, dM9)))
                    + derivative(omega, index(n), *self._arguments))

        def both(omega: ArrayLike, n: ArrayLike) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
            def reduce(M9: NDArray[np.complex128], dM9: NDArray[np.complex128]) -> NDArray[np.complex128]:
                A, dA = block(M9, dM9)
                return np.stack([_log_det(A), trace_solve(A, dA)], axis=-1)

            values, a = self._evaluate(pair, omega, index(n), reduce), self._arguments
            return values[..., 0] + value(omega, index(n), *a), values[..., 1] + derivative(omega, index(n), *a)

        return Characteristic(log, dlog, None if log_matrix == "frequency_matrix" else both)


def _whole(M9: NDArray[np.complex128], dM9: NDArray[np.complex128] | None = None):
    """M9 itself (and its derivative)."""
    return M9 if dM9 is None else (M9, dM9)


def _beam_block(M9: NDArray[np.complex128], dM9: NDArray[np.complex128] | None = None):
    """M9's 8x8 beam block, the conditions (41)-(42) with no fluid load (and its derivative)."""
    return M9[..., :8, :8] if dM9 is None else (M9[..., :8, :8], dM9[..., :8, :8])


def _schur(M9: NDArray[np.complex128], dM9: NDArray[np.complex128]):
    """The paper's M = A - c r/d, M9 = [[A, c], [r, d]], and dM = dA - (dc r + c dr)/d + c r dd/d^2."""
    A, c, r, d = M9[..., :8, :8], M9[..., :8, 8:], M9[..., 8:, :8], M9[..., 8:, 8:]
    dA, dc, dr, dd = dM9[..., :8, :8], dM9[..., :8, 8:], dM9[..., 8:, :8], dM9[..., 8:, 8:]
    return A - c @ r / d, dA - (dc @ r + c @ dr) / d + c @ r * dd / d**2


# kind: (generated matrix whose log det gives log f, the block of M9 whose determinant is f
# (with its derivative, for f'/f), the generated scale added to log det, n fixed to 1)
_DETERMINANTS = {
    "coupled": ("augmented_matrix", _whole, "log_scale", False),
    "paper": ("frequency_matrix", _schur, "paper_log_scale", False),
    "vacuum": ("augmented_matrix", _beam_block, "paper_log_scale", True),
}


def _log_det(M: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """log det over a stack: log of det where det is a normal floating-point number (the
    scaled matrices keep it so almost everywhere), slogdet where it over- or underflows."""
    with np.errstate(all="ignore"):
        det = np.linalg.det(M)
        out = np.log(det)
    extreme = ~np.isfinite(out) | (np.abs(det) < 1e-280)
    if extreme.any():
        sign, logabs = np.linalg.slogdet(M[extreme])
        with np.errstate(divide="ignore"):
            out[extreme] = np.log(sign) + logabs
    return out
