"""The examples of the README and of docs/ are run: each ```console block's commands must
print what the block shows (numbers to 1e-4 relative; those below 1e-6, residuals, only as
small), and each file's ```python blocks must run, in order, in one namespace. The commands
listed in indented blocks (``    beamgen sweep ...   # about 6 s``) must exit 0: by default a
subset (FAST) with every command whose examples are quick, the rest with -m slow (SLOW_ONLY
says why regenerate runs there alone). Every example states its time."""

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
LISTED = re.compile(r"^ {4}beamgen [a-z]")
# A time as the examples state it: "about 6 s", "2-3 s", "7 minutes".
TIME = re.compile(r"\b\d+(?:\.\d+)?(?:-\d+(?:\.\d+)?)? ?(?:ms|s|min|minutes?)\b")


def blocks(page: Path, language: str) -> list[str]:
    return [body for kind, body in FENCE.findall(page.read_text(encoding="utf-8")) if kind == language]


def sessions(page: Path) -> list[tuple[str, str]]:
    """(command, expected output) for every '$ beamgen ...' line of the page's console blocks."""
    found = []
    for body in blocks(page, "console"):
        for chunk in re.split(r"^\$ ", body, flags=re.M)[1:]:
            command, _, output = chunk.partition("\n")
            found.append((command.partition(" # ")[0].rstrip(), output))
    return found


def console_comments(page: Path) -> list[tuple[str, str]]:
    """(command, its trailing '# comment') for every '$ beamgen ...' line of the page."""
    return [(line[2:].partition(" # ")[0].rstrip(), line.partition(" # ")[2])
            for body in blocks(page, "console") for line in body.splitlines() if line.startswith("$ beamgen")]


def listed_text(text: str) -> list[tuple[int, str, str]]:
    """(line, command, comment) of every command listed in a page's indented blocks: a line
    '    beamgen WORD ...' outside fenced blocks, continued by a trailing backslash, its comment
    after ' # '."""
    lines = FENCE.sub(lambda fence: "\n" * fence.group(0).count("\n"), text).splitlines()
    found = []
    i = 0
    while i < len(lines):
        if LISTED.match(lines[i]):
            start, command = i + 1, lines[i].strip()
            while command.partition(" # ")[0].rstrip().endswith("\\") and i + 1 < len(lines):
                i += 1
                command = command.partition(" # ")[0].rstrip()[:-1].rstrip() + " " + lines[i].strip()
            words, _, comment = command.partition(" # ")
            found.append((start, words.strip(), comment.strip()))
        i += 1
    return found


def listed(page: Path) -> list[tuple[int, str, str]]:
    return listed_text(page.read_text(encoding="utf-8"))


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


# The listed commands run by default (about 20 s of CPU together, 14 s of it reproduce's); with the
# console examples they hold every command but SLOW_ONLY's. Every other one that can run is
# marked slow (-m slow), and runs there.
FAST = {
    "beamgen solve --model paper --contour=-1:3:5:30 --n-max 3",
    "beamgen sweep --contour=150:400:5:60 --vary viscosity=0.05:0.2:8:log",
    "beamgen identify --resonance 1:41.69:2.75:0.004:0.03 --json",
    "beamgen response --modes 1 --points 400 --temperature 300 --out thermal.csv",
    "beamgen solve --model strip --shapes 101 --json",
    "beamgen reproduce --out preview --resolution 16 --points 5",  # 14 s: the quickest reproduce
}
# Commands none of whose examples is quick: their examples run with -m slow alone, and the
# default run covers the command otherwise.
SLOW_ONLY = {
    "regenerate": "it derives every closed form again in SymPy; tests/test_codegen.py makes the same "
                  "regeneration in process (the derivations cached) in the default run",
}
# Listed commands that cannot run as they are written.
NOT_RUNNABLE = {
    "beamgen sweep ... --scheduler tcp://HOST:8786": "'...' stands for a sweep's options, and it needs a running "
                                                     "Dask scheduler at that address",
}
# What `--config case.toml` reads: the docs name the file, not its contents.
CASE_TOML = "viscosity = 0.5\n"
LISTINGS = [(page, line, command, comment) for page in PAGES for line, command, comment in listed(page)]


def listed_examples() -> list:
    """One test per listed command (a command listed on two pages runs once), slow unless FAST."""
    params, seen = [], set()
    for page, line, command, _ in LISTINGS:
        if command in seen or command in NOT_RUNNABLE:
            continue
        seen.add(command)
        params.append(pytest.param(page, command, id=f"{page.name}:{line} {command}",
                                   marks=() if command in FAST else (pytest.mark.slow,)))
    return params


def run_listed(page: Path, command: str) -> int:
    """Run a listed command in the current folder, as a user would from the repository's root:
    the folders its --out and --plot name made, its --config written, and a --spectrum FILE made
    first by the page's example that writes it."""
    words = shlex.split(command)
    for flag, value in zip(words, words[1:]):
        if flag in ("--out", "--plot"):
            Path(value).parent.mkdir(parents=True, exist_ok=True)
        elif flag == "--config" and not Path(value).exists():
            Path(value).write_text(CASE_TOML, encoding="utf-8")
        elif flag == "--spectrum" and not Path(value).exists():
            writers = [c for where, _, c, _ in LISTINGS if where == page and f" --out {value} " in f"{c} "]
            assert writers, f"{page.name}: no example writes {value} for `{command}`"
            assert run_listed(page, writers[0]) == 0
    return main(words[1:])


@pytest.mark.parametrize("page, command", listed_examples())
def test_listed_example_runs(page, command, tmp_path, monkeypatch):
    """The command exits 0, run in a fresh folder (its outputs land there); `beamgen regenerate`
    writes there too (beamgen.paths.generated_dir), and its files are the committed ones."""
    monkeypatch.chdir(tmp_path)
    if command.split()[1] == "regenerate":
        import beamgen.paths

        committed = beamgen.paths.generated_dir()
        monkeypatch.setattr(beamgen.paths, "generated_dir", lambda: tmp_path / "generated")
        assert run_listed(page, command) == 0
        written = sorted(p.name for p in (tmp_path / "generated").glob("*.py"))
        assert written == sorted(p.name for p in committed.glob("*.py"))
        assert all((tmp_path / "generated" / n).read_bytes() == (committed / n).read_bytes() for n in written)
        return
    assert run_listed(page, command) == 0, f"{page.name}: `{command}` failed"


def test_every_example_states_its_time():
    """Each listed and each console example says how long it takes (those that cannot run as
    written excepted: NOT_RUNNABLE says why)."""
    missing = [f"{page.name}:{line}: {command}" for page, line, command, comment in LISTINGS
               if not TIME.search(comment) and command not in NOT_RUNNABLE]
    missing += [f"{page.name}: $ {command}" for page in PAGES for command, comment in console_comments(page)
                if not TIME.search(comment)]
    assert not missing, "examples that state no time (add '# about N s'):\n" + "\n".join(missing)


def test_the_time_check_can_fail():
    assert TIME.search("200 points, about 6 s") and TIME.search("about 7 minutes") and TIME.search("2-3 s")
    assert not TIME.search("modes 1-12 (as far as Sader's fit holds), each with its shape u(s)")
    assert not TIME.search("the 24 lowest modes, 64 cells across the tank")
    page_text = "    beamgen solve --modes 2 \\\n        --json   # about 3 s\n```console\n    beamgen no\n```\n"
    assert [(c, m) for _, c, m in listed_text(page_text)] == [("beamgen solve --modes 2 --json", "about 3 s")]


def test_the_default_run_holds_every_command():
    """Each command of the examples (solve, sweep, identify, response, reproduce, regenerate)
    runs in `make test`, by a console block or a FAST example, or SLOW_ONLY says why not; and
    the lists name examples that exist."""
    commands = {c.split()[1] for _, _, c, _ in LISTINGS} | {c.split()[1] for _, c, _ in CONSOLE}
    default = {c.split()[1] for c in FAST} | {c.split()[1] for _, c, _ in CONSOLE}
    assert commands - default == set(SLOW_ONLY)
    assert {c.split()[1] for c in FAST} >= commands - set(SLOW_ONLY)
    assert FAST | set(NOT_RUNNABLE) <= {c for _, _, c, _ in LISTINGS}
    placeholders = {c for _, _, c, _ in LISTINGS if "..." in c or "tcp://" in c or "[" in c}
    assert placeholders == set(NOT_RUNNABLE)
