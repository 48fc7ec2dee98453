"""The examples of the README and of docs/ are run: each ```console block's commands must
print what the block shows (numbers to 1e-4 relative; those below 1e-6, residuals, only as
small), and each file's ```python blocks must run, in order, in one namespace."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest

from beamgen.cli import main

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
FENCE = re.compile(r"^```(\w+)\n(.*?)^```", re.S | re.M)
NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def blocks(page: Path, language: str) -> list[str]:
    return [body for kind, body in FENCE.findall(page.read_text(encoding="utf-8")) if kind == language]


def sessions(page: Path) -> list[tuple[str, str]]:
    """(command, expected output) for every '$ beamgen ...' line of the page's console blocks."""
    found = []
    for body in blocks(page, "console"):
        for chunk in re.split(r"^\$ ", body, flags=re.M)[1:]:
            command, _, output = chunk.partition("\n")
            found.append((command, output))
    return found


def same_text(shown: str, printed: str) -> bool:
    """Equal but for numbers, which agree to 1e-4 relative (or are both below 1e-6)."""
    if NUMBER.sub("#", shown).split() != NUMBER.sub("#", printed).split():
        return False
    for a, b in zip(NUMBER.findall(shown), NUMBER.findall(printed)):
        x, y = float(a), float(b)
        if not (abs(x - y) <= 1e-4 * max(abs(x), abs(y)) or max(abs(x), abs(y)) < 1e-6):
            return False
    return True


CONSOLE = [(page.name, *s) for page in PAGES for s in sessions(page)]
PYTHON = [page for page in PAGES if blocks(page, "python")]


def test_the_readme_has_examples():
    assert sum(name == "README.md" for name, _, _ in CONSOLE) >= 4


@pytest.mark.parametrize("page, command, shown", CONSOLE, ids=[c for _, c, _ in CONSOLE])
def test_console_example(capsys, page, command, shown):
    words = shlex.split(command)
    assert words[0] == "beamgen"
    code = main(words[1:])
    printed = capsys.readouterr().out
    assert code == 0
    assert same_text(shown, printed), f"{page}: `{command}` now prints\n{printed}"


def test_same_text_can_fail():
    assert not same_text("omega 1.2345 fluid", "omega 1.2399 fluid")
    assert not same_text("omega 1.2345 fluid", "omega 1.2345 beam")
    assert same_text("residual 1.5e-16", "residual 3.1e-15")


@pytest.mark.parametrize("page", PYTHON, ids=[p.name for p in PYTHON])
def test_python_examples_run(page, capsys):
    namespace: dict = {}
    for body in blocks(page, "python"):
        exec(compile(body, str(page), "exec"), namespace)
