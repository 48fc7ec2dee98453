"""Code printers for the generated modules: strict, with the project's special functions."""

from __future__ import annotations

from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import MpmathPrinter


class GeneratedNumPyPrinter(NumPyPrinter):
    """NumPy printer that refuses anything it cannot print as a numpy call."""

    def __init__(self) -> None:
        super().__init__({"strict": True, "fully_qualified_modules": True, "allow_unknown_functions": False})

    def _print_Phi(self, expr) -> str:  # beamgen.derive.functions.Phi
        return f"_phi({self._print(expr.args[0])}, {self._print(expr.args[1])})"

    def _print_Moment(self, expr) -> str:  # beamgen.derive.functions.Moment
        return f"_moment({self._print(expr.args[0])}, {self._print(expr.args[1])})"


class GeneratedMpmathPrinter(MpmathPrinter):
    """mpmath printer for the high-precision twin of each generated module."""

    def __init__(self) -> None:
        super().__init__({"strict": True, "fully_qualified_modules": True, "allow_unknown_functions": False})

    def _print_Phi(self, expr) -> str:
        return f"_phi({self._print(expr.args[0])}, {self._print(expr.args[1])})"

    def _print_Moment(self, expr) -> str:
        return f"_moment({self._print(expr.args[0])}, {self._print(expr.args[1])})"
