"""How many eigenvalues the finite-element pencil has in a disc, without ARPACK.

The count is the argument principle on f(z) = det(A - z B), read from sparse LU
factorisations at N points of the circle |z - sigma| = radius (z = lam = j omega). Two
transformations keep N small; neither can change the count:

* **Deflation.** g(z) = f(z) / prod_i (z - lam_i) over the eigenvalues lam_i some other
  method returned (ARPACK). Each lam_i inside the circle takes one off the winding, so
  winding(g) = counted - found inside; g is analytic and zero-free inside exactly when
  nothing was missed.
* **Harmonic conjugate.** The thousands of eigenvalues outside the circle (the fluid's
  decay rates, up to the mesh's largest) make arg g sweep tens of radians around the circle,
  too fast to unwrap from a few points. They are all outside, so they contribute an
  analytic function to log g inside the circle, whose imaginary part on the circle is the
  Hilbert transform of its real part. log |g| needs no unwrapping, so the residual phase
  delta = arg g - H[log |g|] (H by FFT of the samples) is constant when g has no zeros inside,
  and winds once around each missing zero.

The samples are accepted ("resolved") when every step of delta between neighbours is below
SMOOTH_STEP. A missing zero makes delta wind by 2 pi, so some step is then at least
2 pi / N > SMOOTH_STEP: resolved means nothing is missing. Otherwise N doubles (the old
points are kept) up to MAX_POINTS, and an unresolved count is the winding of delta there. For a real pencil and a
centre on the real lam axis (target 0 or purely imaginary) det(A - conj(z) B) =
conj(det(A - z B)), so only half the circle is factorised.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sps
from numpy.typing import NDArray
from scipy.sparse.linalg import splu

FIRST_POINTS = 4
MAX_POINTS = 32
SMOOTH_STEP = 0.05  # rad; MAX_POINTS * SMOOTH_STEP < 2 pi, so a resolved delta cannot wind


@dataclass(frozen=True)
class Count:
    """The argument principle's answer on one circle."""

    counted: int  # eigenvalues of the pencil inside the circle
    found: int  # of the given eigenvalues, those inside
    points: int  # points on the circle (LU factorisations: about half of them on a real pencil's symmetric circle)
    factorisations: int
    resolved: bool  # the residual phase was resolved (every step below SMOOTH_STEP)
    largest_step: float  # rad, the residual phase's largest step between neighbouring points


def permutation_parity(perm: NDArray[np.int_]) -> int:
    """0 for an even permutation, 1 for an odd one (n minus the number of cycles, mod 2)."""
    seen = np.zeros(len(perm), dtype=bool)
    cycles = 0
    for start in range(len(perm)):
        if not seen[start]:
            cycles += 1
            k = start
            while not seen[k]:
                seen[k] = True
                k = perm[k]
    return (len(perm) - cycles) % 2


def log_det(A: sps.csc_matrix, B: sps.csc_matrix, z: complex) -> complex:
    """log det(A - z B) (imaginary part mod 2 pi) from a sparse LU: P_r (A - zB) P_c = L U
    with L unit lower triangular, so det = sign(P_r) sign(P_c) prod diag(U)."""
    real = complex(z).imag == 0
    matrix = (A - z.real * B if real else A - z * B).astype(np.float64 if real else np.complex128)
    lu = splu(matrix.tocsc(), permc_spec="COLAMD")
    diagonal = lu.U.diagonal().astype(np.complex128)
    sign = permutation_parity(lu.perm_r) + permutation_parity(lu.perm_c)
    return complex(np.sum(np.log(diagonal)) + 1j * np.pi * sign)


def residual_phase(samples: NDArray[np.complex128]) -> NDArray[np.float64]:
    """arg g minus the harmonic conjugate of log |g| at N equally spaced points, wrapped."""
    n = len(samples)
    coefficients = np.fft.fft(samples.real)
    frequency = np.fft.fftfreq(n, 1.0 / n)
    analytic = np.where(frequency > 0, 2.0, np.where(frequency < 0, 0.0, 1.0)) * coefficients
    analytic[n // 2] = coefficients[n // 2]  # the Nyquist term is its own conjugate
    conjugate = np.fft.ifft(analytic).imag
    return np.angle(np.exp(1j * (samples.imag - conjugate)))


def count_inside(A: sps.csc_matrix, B: sps.csc_matrix, sigma: complex, radius: float,
                 known: NDArray[np.complex128], max_points: int = MAX_POINTS) -> Count:
    """Eigenvalues of A x = lam B x with |lam - sigma| < radius, by the argument principle on
    det(A - z B) deflated by the ``known`` eigenvalues (module docstring). ``A`` and ``B``
    are real; ``known`` holds lam values, with the conjugates of any complex ones added here
    when the circle is symmetric. At most ``max_points`` (a power of 2, FIRST_POINTS..MAX_POINTS)."""
    symmetric = complex(sigma).imag == 0
    known = np.asarray(known, dtype=np.complex128)
    if symmetric:  # the conjugate of an eigenvalue of a real pencil is one too
        extra = [np.conj(v) for v in known if abs(v.imag) > 0 and not np.any(np.isclose(known, np.conj(v), rtol=1e-9))]
        known = np.concatenate([known, np.asarray(extra, dtype=np.complex128)])
    found = int(np.sum(abs(known - sigma) < radius))
    values: dict[int, complex] = {}  # by position on the finest grid: index k of MAX_POINTS
    factorisations = 0
    points = FIRST_POINTS
    while True:
        stride = MAX_POINTS // points
        for k in range(0, MAX_POINTS, stride):
            if k in values:
                continue
            mirror = (MAX_POINTS // 2 - k) % MAX_POINTS  # conj(z_k) = z_mirror when symmetric
            if symmetric and mirror in values:  # g(conj z) = conj g(z): known is closed under conj
                values[k] = np.conj(values[mirror])
                continue
            quarter = MAX_POINTS // 4
            unit = (1.0, 1j, -1.0, -1j)[k // quarter] if k % quarter == 0 else np.exp(2j * np.pi * k / MAX_POINTS)
            z = sigma + 1j * radius * unit  # exactly real at a quarter and three quarters when sigma is
            values[k] = log_det(A, B, z) - np.sum(np.log(z - known))
            factorisations += 1
        samples = np.array([values[k] for k in range(0, MAX_POINTS, stride)])
        delta = residual_phase(samples)
        steps = np.angle(np.exp(1j * np.diff(np.append(delta, delta[0]))))
        largest = float(np.max(np.abs(steps)))
        resolved = largest < SMOOTH_STEP
        if resolved or points >= max_points:
            missing = int(round(float(np.sum(steps)) / (2 * np.pi)))
            return Count(found + missing, found, points, factorisations, resolved, largest)
        points *= 2


__all__ = ["Count", "count_inside", "log_det", "residual_phase", "FIRST_POINTS", "MAX_POINTS", "SMOOTH_STEP"]
