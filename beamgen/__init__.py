"""beamgen: vibration of a cantilever partially immersed in a viscous fluid.

The runtime imports only numpy, scipy and mpmath; SymPy is needed to regenerate.
"""

from .parameters import ParameterError, TankParameters
from .tank_model import TankModel

__all__ = ["ParameterError", "TankModel", "TankParameters"]
__version__ = "0.1.0"
