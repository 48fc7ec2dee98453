"""beamgen: vibration of a cantilever partially immersed in a viscous fluid.

The public API: parameters, :func:`solve` (every model, one :class:`Spectrum`),
:func:`sweep`, :func:`identify` and the mode shapes. The runtime imports numpy, scipy and
mpmath only; SymPy and Jinja2 (the ``derive`` extra) are needed to regenerate.
"""

from .grid import sweep
from .paper.model import TankModel
from .paper.shapes import mode_shape
from .parameters import ParameterError, StripParameters, TankParameters
from .spectrum import Spectrum, solve
from .strip.identify import Resonance, identify
from .strip.model import shape as strip_shape

__all__ = ["ParameterError", "Resonance", "Spectrum", "StripParameters", "TankModel", "TankParameters", "identify",
           "mode_shape", "solve", "strip_shape", "sweep"]
__version__ = "0.1.0"
