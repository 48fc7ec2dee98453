"""beamgen: vibration of a cantilever partially immersed in a viscous fluid.

The public API: parameters, :func:`solve` (every model, one :class:`Spectrum`),
:func:`sweep`, :func:`identify` and the mode shapes. The runtime imports numpy, scipy and
mpmath only; SymPy and Jinja2 (the ``derive`` extra) are needed to regenerate.
"""

from .grid import sweep
from .identify import Resonance, identify
from .modes import mode_shape
from .parameters import ParameterError, StripParameters, TankParameters
from .spectrum import Spectrum, solve
from .strip import shape as strip_shape
from .tank_model import TankModel

__all__ = ["ParameterError", "Resonance", "Spectrum", "StripParameters", "TankModel", "TankParameters", "identify",
           "mode_shape", "solve", "strip_shape", "sweep"]
__version__ = "0.1.0"
