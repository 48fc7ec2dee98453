"""A mode found by any model: a complex root omega (rad/s, exp(+j omega t)) with its
residual, read as frequency (Hz) and quality factor."""

from __future__ import annotations

import math
from dataclasses import dataclass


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
