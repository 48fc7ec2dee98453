"""A mode found by any model: a complex root omega (rad/s, exp(+j omega t)) with its
residual, read as frequency (Hz) and quality factor."""

from __future__ import annotations

import math
from dataclasses import dataclass

AXIS = 1e-9  # |Re omega| below this times |omega|: purely damped, on the imaginary axis


def on_axes(omega: complex) -> complex:
    """omega with a real part below AXIS |omega| set to 0 (a purely damped mode, on the axis by
    symmetry; root finders leave ~1e-13 |omega|), and an imaginary part below 1e-12 |omega| set
    to 0 (an undamped one, in vacuo)."""
    if abs(omega.real) <= AXIS * abs(omega):
        omega = complex(0.0, omega.imag)
    if abs(omega.imag) <= 1e-12 * abs(omega):
        omega = complex(omega.real, 0.0)
    return omega


@dataclass(frozen=True)
class Mode:
    """One coupled root, exp(+j omega t) convention."""

    omega: complex
    n: int | None  # fluid wavenumber index; None for the in-vacuo problem (immersion = 0)
    residual: float
    kind: str = ""  # "beam" or "fluid", see continuation.classify; "" means not classified yet

    @property
    def frequency_hz(self) -> float:
        return self.omega.real / (2 * math.pi)

    @property
    def quality_factor(self) -> float:
        return self.omega.real / (2 * self.omega.imag) if self.omega.imag != 0 else math.inf

    @property
    def provisional_kind(self) -> str:
        """Fallback when continuation fails: 'fluid' if overdamped (Q < 1/2), else 'beam'."""
        if self.n is None:
            return "beam"
        return "fluid" if self.omega.real < self.omega.imag else "beam"

    def to_dict(self) -> dict:
        return {
            "omega_re": self.omega.real, "omega_im": self.omega.imag,
            "frequency_hz": self.frequency_hz,
            "quality_factor": self.quality_factor if math.isfinite(self.quality_factor) else None,
            "n": self.n, "kind": self.kind or self.provisional_kind, "residual": self.residual,
        }


__all__ = ["Mode"]
