"""`make regenerate`: rewrite generated/ from scratch from the derivations."""

from __future__ import annotations

import os
import shutil
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import sympy as sp

from ..derive import plate_green, quasi_static, rigid_tank, strip, tank, tank_green
from ..derive import symbols as s
from .generator import (
    ArbModuleGenerator,
    GeneratedFunction,
    ModuleGenerator,
    ModuleSpec,
    MpmathModuleGenerator,
    NumpyModuleGenerator,
)

# Regeneration is pinned to this SymPy: cse and printers change between releases, and
# the committed generated/ must be reproducible byte for byte.
SYMPY_VERSION = "1.14.0"


def with_derivative(name: str, doc: str, value: sp.Expr | sp.MatrixBase,
                    about: str = "", extra: tuple[sp.Symbol, ...] = ()) -> tuple[GeneratedFunction, ...]:
    """A function and its total omega-derivative (entry by entry for a matrix)."""
    memo: dict = {}  # shared by the entries of a matrix (tank.d_domega)
    derivative = (value.applyfunc(lambda entry: tank.d_domega(entry, memo)) if isinstance(value, sp.MatrixBase)
                  else tank.d_domega(value, memo))
    return (GeneratedFunction(name, doc, value, extra),
            GeneratedFunction(f"{name}_domega", f"d({name})/d(omega){about}.", derivative, extra))


def tank_spec() -> ModuleSpec:
    """The tank model's module: M9, its omega-derivative, M8, the scalings, the mode-shape
    rows and fluid field, and the rigid tank's 4x4."""
    system = tank.safe_system()
    derived = tuple((sym, s.DERIVED[sym]) for sym in (s.beta, s.nu, s.EI, s.mass))
    shapes = tank.fields()
    functions = (
        *with_derivative(
            "augmented_matrix",
            "M9 (9x9): beam conditions (41)-(42) and the mean velocity matching (38), "
            "local scaled bases; det vanishes exactly at the coupled frequencies.",
            system.matrix, ", entry by entry, for Newton steps (Jacobi's formula)"),
        *with_derivative(
            "augmented_matrix_quasi_static",
            "M9 with its fluid column free of the cancellation as q -> beta "
            "(beamgen.derive.quasi_static): for nu beta^2/|omega| >= 100.",
            quasi_static.quasi_static_matrix(), ", entry by entry"),
        GeneratedFunction(
            "frequency_matrix",
            "M (8x8) of (F.1)-(F.3) in the local scaled bases: the Schur complement of M9.",
            system.frequency_matrix,
        ),
        *with_derivative(
            "log_scale",
            "log D - log det(M9), D = den(Phi) sin(beta x0) Upsilon det M / immersion, entire.",
            system.log_scale),
        *with_derivative(
            "paper_log_scale",
            "log det M (paper's global bases, (F.3)) - log det(frequency_matrix); also the "
            "scaling of the in-vacuo block M9[:8, :8].",
            system.paper_log_scale),
        GeneratedFunction(
            "wet_shape_row",
            "Row r(y) with u1(y) = r(y) . X on the wetted segment (tip <= y <= H), X M9's null vector.",
            shapes.wet_row, extra=(s.y,),
        ),
        GeneratedFunction(
            "dry_shape_row",
            "Row r(y) with u2(y) = r(y) . X on the dry segment (H <= y <= clamp).",
            shapes.dry_row, extra=(s.y,),
        ),
        GeneratedFunction(
            "fluid_field",
            "(psi, vx, vy) at (x, y) per unit of the ninth unknown of M9, (23)-(27).",
            shapes.fluid, extra=(s.x, s.y),
        ),
        GeneratedFunction(
            "rigid_tank_matrix",
            "The tank with no beam (4x4): no slip at y = 0, sigma_yy = sigma_xy = 0 at y = H; columns A, q B, C, D.",
            rigid_tank.matrix(),
        ),
        *with_derivative(
            "rigid_tank_determinant",
            "det(rigid_tank_matrix) exp(-(q + beta) H), every exponential bounded.",
            rigid_tank.characteristic()),
        *with_derivative(
            "rigid_tank_log_scale",
            "(q + beta) H: log det(rigid_tank_matrix) - log rigid_tank_determinant.",
            rigid_tank.SHIFT),
    )
    return ModuleSpec(
        name="tank",
        title="Tank model of Abassi, El Baroudi & Razafimahery (2016): frequency matrices.",
        arguments=s.TANK_PARAMETERS,
        derived=derived,
        functions=functions,
    )


def tank_green_spec() -> ModuleSpec:
    """The coupled tank model's kernel (beamgen.derive.tank_green): per index n the reflection
    system, the free-space part less its steady limit, and the steady limit summed over n."""
    functions: list[GeneratedFunction] = []
    for f in tank_green.kernel_functions():
        if f.derivative:
            functions.extend(with_derivative(f.name, f.doc, f.value, extra=f.extra))
        else:
            functions.append(GeneratedFunction(f.name, f.doc, f.value, f.extra))
    return ModuleSpec(
        name="tank_green",
        title="Coupled tank model: the tank's Green's function of index n, summed by Kummer's method.",
        arguments=s.TANK_PARAMETERS,
        derived=tuple((sym, s.DERIVED[sym]) for sym in (s.beta, s.nu, s.EI, s.mass)),
        functions=tuple(functions),
        checked=tank_green.CHECKED,
    )


def plate_green_spec() -> ModuleSpec:
    """The 3-D plate model's kernel (beamgen.derive.plate_green): per horizontal wavevector the
    poloidal (2-D) and toroidal reflection systems, free-space parts and steady limits. Its
    index input is the wavenumber k itself (beta = n, in 1/m), not an index."""
    functions: list[GeneratedFunction] = []
    for f in plate_green.kernel_functions():
        if f.derivative:
            functions.extend(with_derivative(f.name, f.doc, f.value, extra=f.extra))
        else:
            functions.append(GeneratedFunction(f.name, f.doc, f.value, f.extra))
    return ModuleSpec(
        name="plate_green",
        title="3-D plate model: the slip-walled tank's Green's function of one horizontal wavevector.",
        arguments=s.TANK_PARAMETERS,
        derived=((s.beta, s.n), *((sym, s.DERIVED[sym]) for sym in (s.nu, s.EI, s.mass))),
        functions=tuple(functions),
        index_doc="the horizontal\nwavenumber k as n (1/m)",
        checked=plate_green.CHECKED,
    )


def strip_spec() -> ModuleSpec:
    """The strip model's module: its 8x8 matrix, the scaling to the paper's bases, the
    derivatives (Gamma frozen) and the shape rows."""
    system = strip.system()
    derived = tuple((sym, s.STRIP_DERIVED[sym]) for sym in (s.EI, s.mass, s.wet_ratio))
    functions = (
        *with_derivative(
            "matrix",
            "8x8 of the free tip, the surface continuity and the clamp, local scaled bases, Gamma frozen.",
            system.matrix, " at fixed Gamma"),
        *with_derivative(
            "log_scale",
            "log D - log det(matrix): D, the determinant in the paper's bases, is entire in omega.",
            system.log_scale, " at fixed Gamma"),
        GeneratedFunction(
            "wet_row",
            "Row r(t) with u = r(t) . X on the wetted segment, t from the tip.",
            system.wet_row, extra=(strip.T,),
        ),
        GeneratedFunction(
            "dry_row",
            "Row r(t) with u = r(t) . X on the dry segment, t from the surface.",
            system.dry_row, extra=(strip.T,),
        ),
        GeneratedFunction(
            "wet_slope_row",
            "Row r'(t) with du/dt = r'(t) . X on the wetted segment, t from the tip.",
            system.wet_row.diff(strip.T), extra=(strip.T,),
        ),
        GeneratedFunction(
            "dry_slope_row",
            "Row r'(t) with du/dt = r'(t) . X on the dry segment, t from the surface.",
            system.dry_row.diff(strip.T), extra=(strip.T,),
        ),
    )
    return ModuleSpec(
        name="strip",
        title="Strip model (Sader 1998 hydrodynamic load on the wetted segment): frequency matrix.",
        arguments=s.STRIP_PARAMETERS,
        derived=derived,
        functions=functions,
        indexed=False,
        pointwise=(s.hydro_re, s.hydro_im),  # Gamma follows omega in a batch
    )


GENERATORS: tuple[type[ModuleGenerator], ...] = (NumpyModuleGenerator, MpmathModuleGenerator, ArbModuleGenerator)


SPECS = (tank_spec, tank_green_spec, plate_green_spec, strip_spec)


def render_spec(index: int, template_dir: Path) -> dict[str, tuple[str, dict[str, int]]]:
    """SPECS[index]'s module in every backend: file name -> (text, operation counts). One
    process derives it, so the backends share its cse (generator.canonical_cse)."""
    spec = SPECS[index]()
    rendered = {}
    for generator_class in GENERATORS:
        generator = generator_class(template_dir)
        if generator.emits(spec):
            rendered[generator.filename(spec)] = generator.render(spec)
    return rendered


def render_all(template_dir: Path, processes: int | None = None) -> tuple[dict[str, str], dict[str, dict[str, int]]]:
    """Every generated file's name and text, and the operation counts after cse. By default the
    modules are derived in parallel processes, one per spec (the tank's takes most of the time);
    ``processes=1`` derives them in this process, reusing what it has derived already (the
    symbolic checks of the test suite). Each output depends only on its spec and the templates,
    so the bytes are those of a serial run."""
    if processes == 1:
        parts = [render_spec(index, template_dir) for index in range(len(SPECS))]
    else:
        with ProcessPoolExecutor(max_workers=processes or min(len(SPECS), os.cpu_count() or 1)) as pool:
            parts = list(pool.map(render_spec, range(len(SPECS)), [template_dir] * len(SPECS)))
    files = {name: text for part in parts for name, (text, _) in part.items()}
    operations = {name: counts for part in parts for name, (_, counts) in part.items()}
    files["__init__.py"] = (
        "# Generated by `make regenerate`. Do not edit.\n"
        '"""Modules generated from templates/ by beamgen.codegen; never edited by hand."""\n'
    )
    return files, operations


def write(out_dir: Path, files: dict[str, str]) -> None:
    """Replace ``out_dir`` by exactly ``files``."""
    if out_dir.exists():
        shutil.rmtree(out_dir)
    out_dir.mkdir(parents=True)
    for name in sorted(files):
        (out_dir / name).write_text(files[name], encoding="utf-8")


def check_sympy_version() -> None:
    if sp.__version__ != SYMPY_VERSION:
        raise SystemExit(
            f"regeneration is pinned to SymPy {SYMPY_VERSION}, found {sp.__version__}; "
            f"run it from the project's venv (make venv)"
        )


def main(out_dir: Path | None = None, template_dir: Path | None = None) -> int:
    from ..paths import generated_dir
    from ..paths import template_dir as default_templates

    check_sympy_version()
    start = time.perf_counter()
    files, operations = render_all(template_dir or default_templates())
    target = out_dir or generated_dir()
    write(target, files)
    elapsed = time.perf_counter() - start
    for name, counts in operations.items():
        total = sum(counts.values())
        print(f"{name}: {total} operations after cse ({', '.join(f'{k} {v}' for k, v in counts.items())})")
    print(f"wrote {len(files)} files to {target} in {elapsed:.1f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
