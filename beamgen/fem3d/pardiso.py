"""MKL PARDISO on a complex symmetric SciPy matrix, through its C interface (ctypes).

The 3-D pencil's shifted matrices are complex symmetric once the beam's rows are negated
(beamgen.fem3d.factor), and PARDISO's matrix type 6 factorises them as L D L^T with
Bunch-Kaufman pivoting after a METIS ordering, on the upper triangle alone: half the memory
and a third of the solve time of a general factorisation of their real 2n form, the only form
NGSolve's Python binding takes (studies/three_d.md). No maintained Python package binds
PARDISO for complex matrices installably (pypardiso is real only, pydiso builds from MKL's
headers), so this is the binding, of the routine and parameters documented in Intel's oneMKL
Developer Reference ("pardiso", "pardiso iparm Parameter"). The library is the ``mkl`` wheel's
libmkl_rt, in its default 32-bit integer interface.

Where the factors would not fit in memory, PARDISO keeps them on disc (its out-of-core mode,
iparm[59] = 1: in core while the factors need less than MKL_PARDISO_OOC_MAX_CORE_SIZE MB).
Unless the caller has set them, :func:`out_of_core_settings` sets that size to OOC_SHARE of
this machine's memory, and the files' place (MKL_PARDISO_OOC_PATH, a folder that must exist,
where PARDISO writes files of fixed names) to a folder of this process' own under the system's
temporary directory, removed at exit (Intel's "How to use Intel MKL OOC PARDISO").
"""

from __future__ import annotations

import atexit
import ctypes
import importlib.metadata
import os
import shutil
import tempfile
from functools import cache

import numpy as np
import scipy.sparse as sps
from numpy.typing import NDArray

COMPLEX_SYMMETRIC = 6  # PARDISO's mtype
ANALYSE_FACTOR, SOLVE, RELEASE = 12, 33, -1  # its phases
_INT = ctypes.c_int32
# The share of physical memory the factors may take in core before PARDISO moves them to disc.
OOC_SHARE = 0.6


@cache
def library() -> ctypes.CDLL | None:
    """The ``mkl`` wheel's libmkl_rt, or None where that wheel is not installed."""
    try:
        files = importlib.metadata.distribution("mkl").files or []
    except importlib.metadata.PackageNotFoundError:
        return None
    for file in files:
        if "libmkl_rt.so" in str(file):
            found = ctypes.CDLL(str(file.locate()))
            found.pardiso.restype = None
            return found
    return None


def _parameters() -> NDArray[np.int32]:
    """iparm, 0-based as in the C reference; every entry not set is 0."""
    iparm = np.zeros(64, dtype=np.int32)
    iparm[0] = 1  # these values, not PARDISO's defaults
    iparm[1] = 2  # METIS nested dissection
    iparm[7] = 4  # up to 4 steps of iterative refinement
    iparm[9] = 8  # pivots perturbed to 1e-8 of the largest (1e-13 left residuals of 1e-7)
    iparm[10] = 1  # symmetric scaling and
    iparm[12] = 1  # weighted matching, advised for symmetric indefinite matrices
    iparm[20] = 1  # 1x1 and 2x2 Bunch-Kaufman pivots
    iparm[34] = 1  # 0-based indices
    iparm[59] = 1  # out of core where the factors exceed MKL_PARDISO_OOC_MAX_CORE_SIZE
    return iparm


@cache
def _own_folder() -> str:
    """A temporary folder for this process' out-of-core files, removed at exit."""
    folder = tempfile.mkdtemp(prefix="beamgen_pardiso_")
    atexit.register(shutil.rmtree, folder, True)
    return folder


def out_of_core_settings() -> dict[str, str]:
    """PARDISO's out-of-core environment, each variable the caller has not set given its
    default here (in os.environ, where MKL reads it): the in-core limit OOC_SHARE of the
    physical memory (in MB), and the files in a folder of this process' own (PARDISO deletes
    them when a factorisation is released, unless MKL_PARDISO_OOC_KEEP_FILE is 0)."""
    memory_mb = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") // 2**20
    os.environ.setdefault("MKL_PARDISO_OOC_MAX_CORE_SIZE", str(int(OOC_SHARE * memory_mb)))
    if "MKL_PARDISO_OOC_PATH" not in os.environ:
        os.environ["MKL_PARDISO_OOC_PATH"] = _own_folder()
    return {name: os.environ[name] for name in ("MKL_PARDISO_OOC_MAX_CORE_SIZE", "MKL_PARDISO_OOC_PATH")}


class ComplexSymmetricLU:
    """A PARDISO factorisation of a complex symmetric matrix, with ``solve(b)``."""

    def __init__(self, matrix: sps.spmatrix) -> None:
        lib = library()
        if lib is None:
            raise RuntimeError("PARDISO needs the mkl wheel: pip install mkl")
        self.lib = lib
        n = matrix.shape[0]
        upper = sps.triu(matrix, format="coo")
        diagonal = np.arange(n)  # every diagonal entry stored, zero or not, as PARDISO requires
        upper = sps.coo_matrix((np.concatenate([upper.data, np.zeros(n)]),
                                (np.concatenate([upper.row, diagonal]), np.concatenate([upper.col, diagonal]))),
                               shape=(n, n)).tocsr()
        upper.sum_duplicates()
        upper.sort_indices()
        self.data = np.ascontiguousarray(upper.data, dtype=np.complex128)
        self.pointers = np.ascontiguousarray(upper.indptr, dtype=np.int32)
        self.columns = np.ascontiguousarray(upper.indices, dtype=np.int32)
        self.n = n
        self.handle = (ctypes.c_void_p * 64)()
        self.iparm = _parameters()
        out_of_core_settings()
        self._call(ANALYSE_FACTOR, np.zeros(n, complex), np.zeros(n, complex))

    def _call(self, phase: int, b: NDArray[np.complex128], x: NDArray[np.complex128]) -> None:
        error = _INT(0)
        self.lib.pardiso(self.handle, ctypes.byref(_INT(1)), ctypes.byref(_INT(1)),
                         ctypes.byref(_INT(COMPLEX_SYMMETRIC)), ctypes.byref(_INT(phase)), ctypes.byref(_INT(self.n)),
                         self.data.ctypes.data_as(ctypes.c_void_p), self.pointers.ctypes.data_as(ctypes.c_void_p),
                         self.columns.ctypes.data_as(ctypes.c_void_p), None, ctypes.byref(_INT(1)),
                         self.iparm.ctypes.data_as(ctypes.c_void_p), ctypes.byref(_INT(0)),
                         b.ctypes.data_as(ctypes.c_void_p), x.ctypes.data_as(ctypes.c_void_p), ctypes.byref(error))
        if error.value:
            raise RuntimeError(f"PARDISO failed in phase {phase} with error {error.value}")

    def solve(self, b: NDArray) -> NDArray[np.complex128]:
        rhs = np.ascontiguousarray(b, dtype=np.complex128)
        x = np.zeros(self.n, dtype=np.complex128)
        self._call(SOLVE, rhs, x)
        return x

    def __del__(self) -> None:
        if getattr(self, "handle", None) is not None:
            dummy = np.zeros(1, complex)
            self._call(RELEASE, dummy, dummy)


__all__ = ["ComplexSymmetricLU", "OOC_SHARE", "library", "out_of_core_settings"]
