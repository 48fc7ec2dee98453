"""The runtime needs numpy, scipy and mpmath only: every model solves, and a sweep runs, in a
process where importing SymPy or Jinja2 (the `derive` extra) fails."""

from __future__ import annotations

import subprocess
import sys
import textwrap

BLOCKED = textwrap.dedent("""
    import importlib.abc, sys

    class Refuse(importlib.abc.MetaPathFinder):
        def find_spec(self, name, path, target=None):
            if name.split(".")[0] in ("sympy", "jinja2"):
                raise ImportError("the derive extra is not installed: " + name)

    sys.meta_path.insert(0, Refuse())
    from beamgen.cli import main
    codes = [main(argv) for argv in (
        ["solve", "--modes", "1", "--json"],
        ["solve", "--model", "strip", "--modes", "2", "--json"],
        ["solve", "--model", "fem", "--resolution", "8", "--modes", "1", "--json"],
        ["sweep", "--model", "strip", "--vary", "viscosity=0.5:1:2", "--modes", "1"],
    )]
    regenerate = main(["regenerate"])
    assert "sympy" not in sys.modules and "jinja2" not in sys.modules
    print(codes, regenerate)
""")


def test_every_model_solves_without_sympy_or_jinja2():
    done = subprocess.run([sys.executable, "-c", BLOCKED], capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip().splitlines()[-1] == "[0, 0, 0, 0] 2"
    assert "pip install 'beamgen[derive]'" in done.stderr
