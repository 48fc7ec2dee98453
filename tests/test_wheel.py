"""The wheel is what `pip install beamgen` gives: built from this tree, installed into a bare
environment that holds only the runtime dependencies (numpy, scipy, mpmath, python-flint, tqdm) and the
`fem` extra (scikit-fem), it solves every model it ships and sweeps from its own generated
modules; SymPy and Jinja2 (the `derive` extra) are not there at all, and `beamgen regenerate`
says which extra it needs, as do the commands that need the `plot` and `dask` extras."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
# What the bare environment may see of this one's site-packages: the runtime's dependencies
# (pyproject's [project] dependencies) and the fem extra, with their compiled libraries.
ALLOWED = ("numpy", "scipy", "mpmath", "flint", "python_flint", "tqdm", "skfem", "scikit_fem")

SCRIPT = """
import json, sys
from beamgen.cli import main
codes = [main(argv) for argv in (
    ["solve", "--modes", "2", "--basis", "4", "--quadrature", "16", "--n-max", "10", "--verify", "--json"],
    ["solve", "--model", "paper", "--modes", "2", "--json"],
    ["solve", "--model", "strip", "--modes", "2", "--json"],
    ["solve", "--model", "strip", "--modes", "1", "--hydro", "3d", "--json"],
    ["solve", "--model", "strip", "--modes", "1", "--hydro", "thick", "--json"],
    ["solve", "--model", "fem", "--resolution", "8", "--modes", "1", "--json"],
    ["sweep", "--model", "strip", "--vary", "viscosity=0.5:1:2", "--modes", "1"],
)]
regenerate = main(["regenerate"])
strip_sweep = ["sweep", "--model", "strip", "--vary", "viscosity=0.5:1:2", "--modes", "1"]
extras = [main(argv) for argv in (["reproduce", "--out", "figures"], [*strip_sweep, "--plot", "sweep.png"],
                                  [*strip_sweep, "--scheduler", "local"])]
import beamgen
print(json.dumps({"codes": codes, "regenerate": regenerate, "extras": extras, "package": beamgen.__file__,
                  "sympy": "sympy" in sys.modules}))
"""


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("wheel")
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps", "--no-build-isolation",
                    "--wheel-dir", str(out), str(ROOT)], check=True, capture_output=True, timeout=300)
    (found,) = out.glob("beamgen-*.whl")
    return found


def test_wheel_ships_the_generated_modules_and_templates(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    assert {"beamgen/generated/tank.py", "beamgen/generated/tank_mp.py", "beamgen/generated/strip.py",
            "beamgen/generated/tank_green.py", "beamgen/generated/tank_green_mp.py",
            "beamgen/generated/tank_green_arb.py", "beamgen/templates/numpy_module.py.jinja",
            "beamgen/templates/arb_module.py.jinja", "beamgen/py.typed",
            "beamgen/strip/data/van_eysden_sader_2007_gamma.csv",
            "beamgen/strip/data/brumley_willcox_sader_2010_gamma.csv"} <= names
    assert not any(name.startswith(("tests/", "studies/", "benchmarks/")) for name in names)


def test_installed_wheel_solves_every_model_without_the_derive_extra(wheel, tmp_path):
    target = tmp_path / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--no-index",
                    "--target", str(target), str(wheel)], check=True, capture_output=True, timeout=300)
    runtime = tmp_path / "runtime"
    runtime.mkdir()
    site = Path(sysconfig.get_paths()["purelib"])
    for entry in site.iterdir():
        if entry.name.split("-")[0].split(".")[0] in ALLOWED:
            (runtime / entry.name).symlink_to(entry)
    # -S: no site-packages of this environment; the folder is not the source tree
    env = {"PATH": os.environ.get("PATH", ""), "PYTHONPATH": f"{target}{os.pathsep}{runtime}"}
    done = subprocess.run([sys.executable, "-S", "-c", SCRIPT], cwd=tmp_path, env=env, capture_output=True,
                          text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout.strip().splitlines()[-1])
    assert report["codes"] == [0] * 7 and not report["sympy"]  # the coupled model's exit 0: certified
    assert Path(report["package"]).is_relative_to(target)
    assert report["regenerate"] == 2 and "pip install 'beamgen[derive]'" in done.stderr
    # without the plot and dask extras: refused before any work, each in one line, not nested
    assert report["extras"] == [2, 2, 2] and not (tmp_path / "figures").exists()
    for line in ("reproduce (its figures) needs matplotlib: pip install 'beamgen[plot]'",
                 "--plot needs matplotlib: pip install 'beamgen[plot]'",
                 "--scheduler needs Dask and Dask's distributed: pip install 'beamgen[dask]'"):
        assert f"beamgen: error: {line}\n" in done.stderr
