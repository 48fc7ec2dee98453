"""The one code generator: renders derived expressions through Jinja2 templates.

``ModuleGenerator`` holds what every backend shares (cse in canonical order, the
template environment, the header); its subclasses pick a printer and a template.
The output depends only on the expressions and the templates: no dates, no versions.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from pathlib import Path

import jinja2
import sympy as sp

from ..derive import symbols as s
from .printers import GeneratedArbPrinter, GeneratedMpmathPrinter, GeneratedNumPyPrinter

# Symbols that vary along a batch in every module: omega and its branches.
POINTWISE = (s.omega, s.Omega, s.q, s.dOmega, s.dq)


@dataclass(frozen=True)
class GeneratedFunction:
    """One function of a generated module: a matrix- or scalar-valued expression."""

    name: str
    doc: str
    value: sp.Expr | sp.MatrixBase
    extra: tuple[sp.Symbol, ...] = ()  # arguments after n (coordinates), broadcast too


@dataclass(frozen=True)
class ModuleSpec:
    """What a generated module contains, independent of the backend."""

    name: str
    title: str
    arguments: tuple[sp.Symbol, ...]  # signature, after omega and n
    derived: tuple[tuple[sp.Symbol, sp.Expr], ...]  # assigned first, in this order
    functions: tuple[GeneratedFunction, ...]
    indexed: bool = True  # functions take the fluid wavenumber index n after omega (and q is defined)
    # arguments that change from point to point in a batch (omega, the branches, coordinates
    # come on top); the rest are one value per call, so their products are formed once
    pointwise: tuple[sp.Symbol, ...] = ()
    # the functions of the ball-arithmetic twin (a check's, in Arb), by name; none: no twin
    checked: tuple[str, ...] = ()
    # what the index input n is, in the module's docstring
    index_doc: str = "the fluid\nwavenumber index n"


@dataclass(frozen=True)
class RenderedFunction:
    name: str
    doc: str
    extra: tuple[str, ...]
    assignments: tuple[tuple[str, str], ...]
    entries: tuple[tuple[tuple[int, ...], str], ...]  # (index, code); index () for scalars
    zeros: tuple[tuple[int, ...], ...]  # indices of the structural zeros of a matrix
    shape: tuple[int, ...]
    operations: int


def hoist_per_call_factors(
    replacements: list[tuple[sp.Symbol, sp.Expr]], reduced: list[sp.Expr], pointwise: set[sp.Symbol]
) -> tuple[list[tuple[sp.Symbol, sp.Expr]], list[sp.Expr]]:
    """Rewrite cse output so that, in every product and sum, the factors (terms) that do not
    depend on ``pointwise`` symbols are combined into one new symbol ``_k<i>`` first.

    NumPy evaluates ``2*a*arr*b*c`` left to right, one array pass per factor after the first
    array; ``_k0*arr`` with ``_k0 = 2*a*b*c`` is one pass. Exact algebra, only the order of
    the roundings changes."""
    varying = set(pointwise)
    hoisted: dict[sp.Expr, sp.Symbol] = {}
    out: list[tuple[sp.Symbol, sp.Expr]] = []

    def rewrite(expr: sp.Expr) -> sp.Expr:
        if expr.is_Atom:
            return expr
        expr = expr.func(*(rewrite(a) for a in expr.args))
        if not (expr.is_Mul or expr.is_Add):
            return expr
        fixed = [a for a in expr.args if not (a.free_symbols & varying)]
        if len(fixed) < 2 or len(fixed) == len(expr.args):
            return expr
        group = expr.func(*fixed)
        if group not in hoisted:
            hoisted[group] = sp.Symbol(f"_k{len(hoisted)}")
            out.append((hoisted[group], group))
        return expr.func(hoisted[group], *(a for a in expr.args if a.free_symbols & varying))

    for sym, expr in replacements:
        expr = rewrite(expr)
        out.append((sym, expr))
        if expr.free_symbols & varying:
            varying.add(sym)
    return out, [rewrite(e) for e in reduced]


@cache
def canonical_cse(expressions: tuple[sp.Expr, ...]) -> tuple[list[tuple[sp.Symbol, sp.Expr]], list[sp.Expr]]:
    """cse in canonical order, computed once per list of expressions: the NumPy module and its
    mpmath twin print the same function from the same cse (a deterministic function of its
    input, so sharing it changes no byte)."""
    return sp.cse(list(expressions), symbols=sp.numbered_symbols("_c"), order="canonical")


class ModuleGenerator:
    """Base generator: subclasses set ``template`` and ``printer_class``."""

    template: str = ""
    printer_class: type = GeneratedNumPyPrinter
    suffix: str = ""
    hoist: bool = False  # form per-call subproducts once (see hoist_per_call_factors)

    def __init__(self, template_dir: Path) -> None:
        self.environment = jinja2.Environment(
            loader=jinja2.FileSystemLoader(str(template_dir)),
            undefined=jinja2.StrictUndefined,
            keep_trailing_newline=True,
            trim_blocks=True,
            lstrip_blocks=True,
            autoescape=False,
        )

    def filename(self, spec: ModuleSpec) -> str:
        return f"{spec.name}{self.suffix}.py"

    def emits(self, spec: ModuleSpec) -> bool:
        """Whether ``spec`` has a module in this backend."""
        return True

    def functions(self, spec: ModuleSpec) -> tuple[GeneratedFunction, ...]:
        """The functions of ``spec`` this backend emits."""
        return spec.functions

    def render_function(self, function: GeneratedFunction,
                        pointwise: frozenset[sp.Symbol] = frozenset()) -> RenderedFunction:
        printer = self.printer_class()
        value = function.value
        if isinstance(value, sp.MatrixBase) and value.shape[0] == 1:  # a row: a vector-valued function
            shape = (value.shape[1],)
            indexed = [((j,), value[0, j]) for j in range(shape[0])]
        elif isinstance(value, sp.MatrixBase):
            shape = tuple(value.shape)
            indexed = [((i, j), value[i, j]) for i in range(shape[0]) for j in range(shape[1])]
        else:
            shape = ()
            indexed = [((), value)]
        nonzero = [(index, expr) for index, expr in indexed if expr != 0]
        replacements, reduced = canonical_cse(tuple(expr for _, expr in nonzero))
        if self.hoist:
            replacements, reduced = hoist_per_call_factors(replacements, reduced, pointwise | set(function.extra))
        operations = sum(sp.count_ops(e) for _, e in replacements) + sum(sp.count_ops(e) for e in reduced)
        assignments = tuple((printer.doprint(sym), printer.doprint(expr)) for sym, expr in replacements)
        entries = tuple((index, printer.doprint(expr)) for (index, _), expr in zip(nonzero, reduced))
        extra = tuple(printer.doprint(e) for e in function.extra)
        zeros = tuple(index for index, expr in indexed if expr == 0)
        return RenderedFunction(function.name, function.doc, extra, assignments, entries, zeros, shape, operations)

    def render(self, spec: ModuleSpec) -> tuple[str, dict[str, int]]:
        """The module's source, and the operation count of each function after cse."""
        printer = self.printer_class()
        pointwise = set(POINTWISE) | set(spec.pointwise)
        for sym, expr in spec.derived:
            if expr.free_symbols & pointwise:
                pointwise.add(sym)
        functions = [self.render_function(f, frozenset(pointwise)) for f in self.functions(spec)]
        source = self.environment.get_template(self.template).render(
            title=spec.title,
            template=self.template,
            arguments=[printer.doprint(a) for a in spec.arguments],
            derived=[(printer.doprint(sym), printer.doprint(expr)) for sym, expr in spec.derived],
            functions=functions,
            indexed=spec.indexed,
            index_doc=spec.index_doc,
            uses_phi=any("_phi(" in code for f in functions for _, code in (*f.assignments, *f.entries)),
            uses_moment=any("_moment(" in code for f in functions for _, code in (*f.assignments, *f.entries)),
        )
        return source, {f.name: f.operations for f in functions}


class NumpyModuleGenerator(ModuleGenerator):
    """Vectorised NumPy module: every function broadcasts over omega and the parameters."""

    template = "numpy_module.py.jinja"
    printer_class = GeneratedNumPyPrinter
    suffix = ""
    hoist = True


class MpmathModuleGenerator(ModuleGenerator):
    """Scalar mpmath twin, for high-precision verification of roots and of the NumPy code."""

    template = "mpmath_module.py.jinja"
    printer_class = GeneratedMpmathPrinter
    suffix = "_mp"


class ArbModuleGenerator(ModuleGenerator):
    """Scalar ball-arithmetic twin (python-flint's acb) of the functions ``spec.checked``: every
    value a ball that holds the exact one, for the checks that must bound their own error."""

    template = "arb_module.py.jinja"
    printer_class = GeneratedArbPrinter
    suffix = "_arb"

    def emits(self, spec: ModuleSpec) -> bool:
        return bool(spec.checked)

    def functions(self, spec: ModuleSpec) -> tuple[GeneratedFunction, ...]:
        chosen = tuple(f for f in spec.functions if f.name in spec.checked)
        missing = set(spec.checked) - {f.name for f in chosen}
        if missing or not spec.indexed:
            raise ValueError(f"{spec.name}: no ball twin of {sorted(missing) or 'a module without an index'}")
        return chosen
