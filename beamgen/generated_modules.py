"""Import the generated modules from wherever they live (see beamgen.paths)."""

from __future__ import annotations

import importlib.util
import sys
from functools import cache
from types import ModuleType

from .paths import generated_dir


@cache
def load(name: str) -> ModuleType:
    """The generated module ``generated/<name>.py``, imported once."""
    path = generated_dir() / f"{name}.py"
    if not path.is_file():
        raise ImportError(f"generated module {path} is missing; run `make regenerate`")
    qualified = f"beamgen.generated.{name}"
    spec = importlib.util.spec_from_file_location(qualified, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[qualified] = module
    spec.loader.exec_module(module)
    return module
