"""Where the generated modules and their templates live.

In a source checkout they are the top-level ``generated/`` and ``templates/`` folders;
in an installed wheel they ship inside the package as ``beamgen/generated`` and
``beamgen/templates`` (hatchling ``force-include``). The packaged copy wins.
"""

from __future__ import annotations

from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent


def _find(name: str) -> Path:
    packaged = _PACKAGE / name
    if packaged.is_dir():
        return packaged
    return _PACKAGE.parent / name


def generated_dir() -> Path:
    """Folder of the generated NumPy/mpmath modules."""
    return _find("generated")


def template_dir() -> Path:
    """Folder of the Jinja2 templates."""
    return _find("templates")
