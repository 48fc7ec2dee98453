"""Sphinx configuration of the documentation site: `make docs` builds docs/_build/html.

The pages are the Markdown of docs/ (read by myst-parser, whose relative links such as
``[strip.md](strip.md)`` become links between the built pages) and the API reference of
docs/api/, made by autodoc from the docstrings. The build runs with warnings as errors.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # the checkout's beamgen, installed or not

project = "beamgen"
author = "the beamgen authors"
copyright = "the beamgen authors, MIT licence"
release = version = "0.1.0"

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",  # the table of beamgen.__all__ on api/beamgen, no stub pages
    # A few docstrings have numpydoc sections (Parameters, Returns); the rest are prose,
    # which napoleon leaves as it is. Google-style parsing is off: no docstring uses it, and
    # it would read a prose line such as "Returns: ..." as a section.
    "sphinx.ext.napoleon",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
# The two table1.md that `beamgen reproduce` writes beside its report.md are data (a table and
# no heading); the report holds the same table.
exclude_patterns = ["_build", "coupled/table1.md", "paper/table1.md"]

# Anchors for the Markdown headings, so that links such as paper_review.md#errata-of-the-paper
# resolve (levels 1-3: every heading the pages link to).
myst_heading_anchors = 3

napoleon_google_docstring = False
napoleon_numpy_docstring = True

autosummary_generate = False
autodoc_default_options = {"member-order": "bysource", "show-inheritance": True}
autodoc_typehints = "signature"
autodoc_preserve_defaults = True  # defaults as written (the paper's case), not their reprs

html_theme = "alabaster"
html_title = "beamgen"
html_static_path: list[str] = []

# The docstrings are written for help() as much as for this site: |omega|, |1 + T Gamma| and
# the like are absolute values, and the package uses no reST substitutions. Unescaped, reST
# reads each |...| as a substitution reference and fails on it (88 of them); escaping the bars
# outside inline literals keeps the docstrings as written and renders them as they read.
LITERAL = re.compile(r"(``.+?``)")


def escape_bars(app, what, name, obj, options, lines: list[str]) -> None:
    for i, line in enumerate(lines):
        if "|" in line:
            parts = LITERAL.split(line)
            lines[i] = "".join(p if p.startswith("``") else p.replace("|", r"\|") for p in parts)


def setup(app):
    app.connect("autodoc-process-docstring", escape_bars)
