"""Model parameters: names, units, the paper's case as defaults, and validation.

Names follow the project-wide contract (CLI ``--set NAME=VALUE``, TOML, Python API).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass, fields, replace
from typing import Any, ClassVar

from .cantilever import angular_frequency


class ParameterError(ValueError):
    """A parameter value that a user supplied and that the model cannot accept."""


# name: (unit, meaning). Defaults are the validation case of Abassi et al. (2016), Sec. 3.
UNITS = {
    "E": ("Pa", "Young's modulus"),
    "rho_beam": ("kg/m^3", "beam density"),
    "width": ("m", "beam width"),
    "thickness": ("m", "beam thickness"),
    "length": ("m", "beam length, clamp to free tip"),
    "rho_fluid": ("kg/m^3", "fluid density"),
    "viscosity": ("Pa s", "dynamic viscosity"),
    "immersion": ("m", "submerged length, from the free tip"),
    "tank_width": ("m", "tank width (L of the paper)"),
    "tank_depth": ("m", "fluid depth"),
    "position": ("m", "x of the beam axis in the tank"),
    "load_width": ("m", "length turning sigma_xx into a load per unit length (default: width)"),
    "tank_length": ("m", "tank extent across the beam's width, z (default: width, the 2-D problem)"),
    "z_position": ("m", "z of the beam's mid-width in the tank (default: centred)"),
}
# The parameters of the generated functions, in the order of their arguments after omega and n
# (beamgen.derive.symbols.TANK_PARAMETERS): the 2-D tank's, which has no third dimension.
ARGUMENTS = ("E", "rho_beam", "width", "thickness", "length", "rho_fluid", "viscosity", "immersion", "tank_width",
             "tank_depth", "position", "load_width")
# The fluid around the plate model's plate (beamgen.plate.operator): the slip-walled tank of the
# parameters; "open", no side walls, over the no-slip bottom at tank_depth; "half-space", no bottom.
CONTAINERS = ("tank", "open", "half-space")


@dataclass(frozen=True)
class BeamInFluid:
    """The beam and fluid parameters every model shares (SI); the paper's case by default.

    Subclasses add their own parameters and ranges; ``POSITIVE`` names those that must be > 0."""

    E: float = 200e9
    rho_beam: float = 9450.0
    width: float = 4.6e-3
    thickness: float = 1.27e-4
    length: float = 3.06e-2
    rho_fluid: float = 965.0
    viscosity: float = 0.1
    immersion: float = 1.02e-2

    POSITIVE: ClassVar[tuple[str, ...]] = ("E", "rho_beam", "width", "thickness", "length", "rho_fluid", "viscosity")
    MODEL: ClassVar[str] = ""

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if value is None and f.default is None:
                continue
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ParameterError(f"{f.name} must be a number, got {value!r}")
            if not math.isfinite(value):
                raise ParameterError(f"{f.name} must be finite, got {value}")
        for name in self.POSITIVE:
            if getattr(self, name) <= 0:
                raise ParameterError(f"{name} must be > 0 {UNITS[name][0]}, got {getattr(self, name)}")

    @classmethod
    def from_mapping(cls, values: Mapping[str, Any], base: BeamInFluid | None = None):
        """Override ``base`` (default: the paper's case) with ``values``; names are checked."""
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(values) - known)
        if unknown:
            raise ParameterError(f"unknown parameter {unknown[0]!r}{cls.MODEL}; known: {', '.join(sorted(known))}")
        return replace(base or cls(), **dict(values))

    def to_dict(self) -> dict[str, float]:
        return asdict(self)


@dataclass(frozen=True)
class TankParameters(BeamInFluid):
    """Parameters of the tank models (``tank`` and ``fem``), SI units.

    The defaults are the validation case of Abassi et al. (2016), Sec. 3. Beside the shared
    beam and fluid values (``BeamInFluid``): ``tank_width`` (L of the paper), ``tank_depth``,
    ``position`` (x of the beam axis) and ``load_width``, the length turning sigma_xx into a
    load per unit length in (1) and (31) (None means ``width``; see erratum 1); the third
    dimension: ``tank_length``, the tank's extent across the beam's width (None means ``width``:
    the beam spans the tank, which is the 2-D problem every model of this class solves) and
    ``z_position``, the beam's mid-width in it (None: centred). Invalid values raise
    ParameterError.
    """

    tank_width: float = 2.04e-2
    tank_depth: float = 2.04e-2
    position: float = 1.02e-2
    load_width: float | None = None
    tank_length: float | None = None
    z_position: float | None = None

    POSITIVE: ClassVar[tuple[str, ...]] = BeamInFluid.POSITIVE + ("tank_width", "tank_depth")

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.load_width is not None and self.load_width <= 0:
            raise ParameterError(f"load_width must be > 0 m, got {self.load_width}")
        if not 0 <= self.immersion <= min(self.length, self.tank_depth):
            raise ParameterError(
                f"immersion must be in [0, min(length, tank_depth)] = [0, {min(self.length, self.tank_depth)}] m, "
                f"got {self.immersion}")
        if not 0 < self.position < self.tank_width:
            raise ParameterError(
                f"position must be in (0, tank_width) = (0, {self.tank_width}) m, got {self.position}")
        if self.effective_tank_length < self.width:
            raise ParameterError(f"tank_length must be >= width = {self.width} m (the beam fits across the tank), "
                                 f"got {self.tank_length}")
        low, high = self.width / 2, self.effective_tank_length - self.width / 2
        if not low <= self.effective_z_position <= high:
            raise ParameterError(f"z_position must be in [width/2, tank_length - width/2] = [{low}, {high}] m, "
                                 f"got {self.z_position}")

    @property
    def effective_load_width(self) -> float:
        return self.width if self.load_width is None else self.load_width

    @property
    def effective_tank_length(self) -> float:
        return self.width if self.tank_length is None else self.tank_length

    @property
    def effective_z_position(self) -> float:
        return self.effective_tank_length / 2 if self.z_position is None else self.z_position

    @property
    def planar(self) -> bool:
        """Whether the beam spans the tank's length (tank_length = width): the 2-D problem."""
        return self.effective_tank_length == self.width

    def check_planar(self, model: str) -> None:
        """ParameterError unless the beam spans the tank, which is all a 2-D ``model`` solves."""
        if not self.planar:
            raise ParameterError(f"model {model} is 2-D: the beam spans the tank (tank_length = width = "
                                 f"{self.width} m), got tank_length = {self.tank_length} m")

    @property
    def kinematic_viscosity(self) -> float:
        """nu = viscosity / rho_fluid (m^2/s), the paper's nu in k^2 = j omega/nu."""
        return self.viscosity / self.rho_fluid

    def as_arguments(self) -> tuple[float, ...]:
        """Positional arguments of the generated functions, after omega and n."""
        d = asdict(self)
        d["load_width"] = self.effective_load_width
        return tuple(d[name] for name in ARGUMENTS)

    def to_dict(self) -> dict[str, float]:
        d = asdict(self)
        d["load_width"] = self.effective_load_width
        d["tank_length"], d["z_position"] = self.effective_tank_length, self.effective_z_position
        return d


@dataclass(frozen=True)
class StripParameters(BeamInFluid):
    """Parameters of the strip model (SI): the shared ones, no tank. rho_fluid = 0 is allowed
    (no fluid); immersion runs from 0 to the whole length."""

    POSITIVE: ClassVar[tuple[str, ...]] = ("E", "rho_beam", "width", "thickness", "length", "viscosity")
    MODEL: ClassVar[str] = " for the strip model (open fluid, no tank)"

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.rho_fluid < 0:
            raise ParameterError(f"rho_fluid must be >= 0 kg/m^3, got {self.rho_fluid}")
        if not 0 <= self.immersion <= self.length:
            raise ParameterError(f"immersion must be in [0, length] = [0, {self.length}] m, got {self.immersion}")

    @property
    def loaded(self) -> bool:
        return self.rho_fluid > 0 and self.immersion > 0

    @property
    def added_mass_ratio(self) -> float:
        """T = pi rho_fluid b/(4 rho_beam h): the wetted mass per length is the beam's times
        1 + T Gamma (Sader 1998, Eq. 9)."""
        return math.pi * self.rho_fluid * self.width / (4 * self.rho_beam * self.thickness)

    def vacuum_frequency(self, k: int) -> float:
        return angular_frequency(k, self.E, self.width, self.thickness, self.rho_beam, self.length)


def parameter_class(model: str) -> type[BeamInFluid]:
    """The parameters a model takes: the strip model has no tank; the others share it."""
    return StripParameters if model == "strip" else TankParameters
