"""The documentation site (`make docs`, docs/conf.py) lists every page of docs/: a page that
no toctree of docs/index.md names would be left out of the site's contents. The build itself
needs Sphinx (the docs extra) and runs in .ci/run; this test reads the files alone."""

from __future__ import annotations

import fnmatch
import re
import runpy
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
TOCTREE = re.compile(r"^```\{toctree\}\n(.*?)^```", re.S | re.M)


def toctree_entries(index: str) -> set[str]:
    """The documents the toctrees of a MyST page name (its option lines, ':name: value', left out)."""
    entries = set()
    for body in TOCTREE.findall(index):
        entries.update(line.strip() for line in body.splitlines() if line.strip() and not line.startswith(":"))
    return entries


def pages(excluded: list[str]) -> set[str]:
    """Every Markdown and reST page under docs/ that Sphinx reads, without its suffix."""
    found = set()
    for path in [*DOCS.rglob("*.md"), *DOCS.rglob("*.rst")]:
        name = path.relative_to(DOCS).as_posix()
        if not any(fnmatch.fnmatch(name, pattern) or name.startswith(pattern.rstrip("/") + "/")
                   for pattern in excluded):
            found.add(name.rsplit(".", 1)[0])
    return found - {"index"}


def test_the_index_lists_every_page():
    excluded = runpy.run_path(str(DOCS / "conf.py"))["exclude_patterns"]
    listed = toctree_entries((DOCS / "index.md").read_text(encoding="utf-8"))
    missing = sorted(pages(excluded) - listed)
    assert not missing, f"docs/index.md: add {missing} to a toctree (or exclude them in docs/conf.py)"
    unknown = sorted(listed - pages(excluded))
    assert not unknown, f"docs/index.md names pages that do not exist: {unknown}"
    for page in ("cli", "coupled_model", "strip", "api/beamgen", "api/tank"):
        assert page in listed


def test_the_check_can_fail(tmp_path):
    """A page that no toctree names is found, and toctree options are not taken for pages."""
    index = "```{toctree}\n:maxdepth: 2\n\ncli\n```\n"
    assert toctree_entries(index) == {"cli"}
    assert {"cli", "strip"} - toctree_entries(index) == {"strip"}
    assert "coupled/table1" not in pages(["_build", "coupled/table1.md"])
    assert "coupled/table1" in pages(["_build"])


def test_the_readme_links_the_site():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert "make docs" in readme and "docs/_build/html/index.html" in readme
    assert "(docs/index.md)" in readme and (DOCS / "index.md").exists()
