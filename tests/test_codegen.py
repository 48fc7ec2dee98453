"""generated/ is reproducible, deterministic, and the runtime never needs SymPy."""

from __future__ import annotations

import filecmp
import os
import subprocess
import sys
from pathlib import Path

import pytest
import sympy as sp

from beamgen.codegen.printers import GeneratedArbPrinter, GeneratedNumPyPrinter
from beamgen.codegen.regenerate import SYMPY_VERSION, render_all, write
from beamgen.paths import generated_dir, template_dir

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def fresh(tmp_path_factory) -> Path:
    """One regeneration in this process, written by ``regenerate.write``: the derivations are
    those this worker's symbolic checks already made (conftest groups them on one worker)."""
    files, _ = render_all(template_dir(), processes=1)
    target = tmp_path_factory.mktemp("regen") / "generated"
    write(target, files)
    return target


def test_committed_generated_matches_templates_and_derivation(fresh):
    """CI drift check and determinism in one regeneration: generated/ was written by `make
    regenerate` under PYTHONHASHSEED=0, and `make test` runs under 12345 (any other seed serves),
    so equal bytes mean that neither the derivation nor the templates drifted and that the
    output does not depend on the seed."""
    committed = generated_dir()
    comparison = filecmp.dircmp(fresh, committed, ignore=["__pycache__"])
    problems = comparison.left_only + comparison.right_only + comparison.diff_files
    mismatched = [n for n in comparison.common_files if (fresh / n).read_bytes() != (committed / n).read_bytes()]
    assert not problems and not mismatched, (
        f"generated/ differs from a regeneration under PYTHONHASHSEED={os.environ.get('PYTHONHASHSEED')} "
        f"({problems + mismatched}): either it drifts from the derivation and templates (run `make "
        f"regenerate` and commit the result) or the output depends on the hash seed")


def test_header_names_template_and_command_without_dates():
    text = (generated_dir() / "tank.py").read_text()
    first = text.splitlines()[0]
    assert "templates/numpy_module.py.jinja" in first and "make regenerate" in first and "Do not edit" in first
    assert SYMPY_VERSION not in text and "20" + "26" not in text


def test_regeneration_uses_the_pinned_sympy():
    assert sp.__version__ == SYMPY_VERSION


def test_printer_is_strict():
    """An expression the NumPy printer cannot express is an error, not silent Python code."""
    with pytest.raises(NotImplementedError):  # SymPy's PrintMethodNotImplementedError
        GeneratedNumPyPrinter().doprint(sp.Function("unknown_f")(sp.Symbol("x")))


def test_ball_printer_refuses_inexact_literals_and_unknown_functions():
    """The ball twin must hold exact values: a Float has no exact ball, and a function outside
    the elementary ones has no Arb name here; rationals and pi become Arb's balls."""
    x = sp.Symbol("x")
    printer = GeneratedArbPrinter()
    with pytest.raises(NotImplementedError, match="inexact"):
        printer.doprint(sp.Float("0.1") * x)
    with pytest.raises(NotImplementedError):
        printer.doprint(sp.besselj(0, x))
    assert printer.doprint(sp.Rational(1, 12) * sp.pi * sp.sqrt(x)) == "(acb(1)/12)*acb.pi()*acb.sqrt(x)"


def test_runtime_does_not_import_sympy():
    """`import beamgen` and evaluating the generated solver leave SymPy unimported."""
    code = (
        "import sys, beamgen; D = beamgen.TankModel().characteristic(); D.log(100+1j, 2); "
        "D.dlog(100+1j, 2); from beamgen.generated_modules import load; load('tank_mp'); "
        "print('sympy' in sys.modules, 'jinja2' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True,
                         env=dict(os.environ, PYTHONPATH=str(ROOT)))
    assert out.stdout.split() == ["False", "False"]
