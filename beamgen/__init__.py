"""beamgen: vibration of a cantilever partially immersed in a viscous fluid.

The public API: parameters, :func:`solve` (every model, one :class:`Spectrum`),
:func:`sweep`, :func:`identify` (from resonances, the strip model), :func:`identify_tank` (the
same by the coupled tank model) and :func:`identify_spectrum` (from a thermal spectrum), the
strip model's spectra (:func:`thermal_psd`, :func:`strip_response`, :func:`resonance_definitions`)
and the mode shapes. The runtime imports numpy, scipy and mpmath only; SymPy and Jinja2 (the
``derive`` extra) are needed to regenerate. The names are imported on first use, so that
``import beamgen`` (and the CLI) stays light.
"""

from importlib import import_module

# public name: (module, attribute)
_PUBLIC = {
    "MeasuredSpectrum": ("beamgen.strip.spectrum_fit", "MeasuredSpectrum"),
    "ParameterError": ("beamgen.parameters", "ParameterError"),
    "Resonance": ("beamgen.fluid_fit", "Resonance"),
    "Spectrum": ("beamgen.spectrum", "Spectrum"),
    "StripParameters": ("beamgen.parameters", "StripParameters"),
    "TankModel": ("beamgen.paper.model", "TankModel"),
    "TankParameters": ("beamgen.parameters", "TankParameters"),
    "identify": ("beamgen.strip.identify", "identify"),
    "identify_spectrum": ("beamgen.strip.spectrum_fit", "identify_spectrum"),
    "identify_tank": ("beamgen.tank.identify", "identify"),
    "resonance_definitions": ("beamgen.strip.response", "resonances"),
    "mode_shape": ("beamgen.paper.shapes", "mode_shape"),
    "solve": ("beamgen.spectrum", "solve"),
    "strip_shape": ("beamgen.strip.model", "shape"),
    "strip_response": ("beamgen.strip.model", "frequency_response"),
    "sweep": ("beamgen.grid", "sweep"),
    "thermal_psd": ("beamgen.strip.response", "thermal_psd"),
}

__all__ = sorted(_PUBLIC)
__version__ = "0.1.0"


def __getattr__(name: str):
    if name not in _PUBLIC:
        raise AttributeError(f"module 'beamgen' has no attribute {name!r}")
    module, attribute = _PUBLIC[name]
    value = getattr(import_module(module), attribute)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_PUBLIC))
