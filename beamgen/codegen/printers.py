"""Code printers for the generated modules: strict, with the project's special functions."""

from __future__ import annotations

from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import MpmathPrinter, PythonCodePrinter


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


class GeneratedArbPrinter(PythonCodePrinter):
    """Printer for the ball-arithmetic twin: python-flint's acb for every value. Exact
    rationals become balls at the working precision (acb(p)/q), pi Arb's; a Float (an inexact
    literal) or any function but the elementary ones is refused."""

    _kf = {name: f"acb.{name}" for name in ("exp", "log", "sin", "cos", "sinh", "cosh", "sqrt")}

    def __init__(self) -> None:
        super().__init__({"strict": True, "fully_qualified_modules": True, "allow_unknown_functions": False})

    def _print_Float(self, expr) -> str:
        raise NotImplementedError(f"an inexact literal {expr} has no exact ball")

    def _print_Rational(self, expr) -> str:
        return f"acb({expr.p})/{expr.q}"

    def _print_Half(self, expr) -> str:
        return self._print_Rational(expr)

    def _print_Pi(self, expr) -> str:
        return "acb.pi()"

    def _print_Pow(self, expr, rational=False) -> str:
        return self._hprint_Pow(expr, rational=rational, sqrt="acb.sqrt")
