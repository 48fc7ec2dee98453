"""Dense linear algebra that every model's determinant needs, over stacks of matrices."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray


def null_vector(matrix: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """Right singular vector of the smallest singular value, after column equilibration."""
    scale = np.linalg.norm(matrix, axis=0)
    scale[scale == 0] = 1.0
    _, _, vh = np.linalg.svd(matrix / scale)
    return vh[-1].conj() / scale


def singular_ratios(matrices: NDArray[np.complex128]) -> NDArray[np.float64]:
    """sigma_min/sigma_max of each matrix of a stack (..., n, n): at a zero of det, its distance
    to a singular matrix in units of its size."""
    singular = np.linalg.svd(matrices, compute_uv=False)
    return singular[..., -1] / singular[..., 0]


def trace_solve(M: NDArray[np.complex128], dM: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """tr(M^{-1} dM) over a stack; an exactly singular M (omega exactly at a root) gives inf."""
    flat_M, flat_dM = M.reshape(-1, *M.shape[-2:]), dM.reshape(-1, *dM.shape[-2:])
    return _trace_solve_flat(flat_M, flat_dM).reshape(M.shape[:-2])


def _trace_solve_flat(M: NDArray[np.complex128], dM: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """One batched solve; where some matrix is singular, halve the stack, so that k singular
    matrices cost about k log(size) small solves rather than one per matrix."""
    try:
        return np.trace(np.linalg.solve(M, dM), axis1=-2, axis2=-1)
    except np.linalg.LinAlgError:
        if M.shape[0] == 1:
            return np.array([np.inf], dtype=complex)
        half = M.shape[0] // 2
        return np.concatenate([_trace_solve_flat(M[:half], dM[:half]), _trace_solve_flat(M[half:], dM[half:])])


__all__ = ["null_vector", "trace_solve"]
