"""Conversions at the edge of the package: exact numbers, arrays, SymPy."""

from fractions import Fraction
import re

try:  # numpy is optional: arrays come back as lists without it
    import numpy as _np
except ImportError:  # pragma: no cover - exercised only without numpy
    _np = None


def array(values, dtype=float):
    """A numpy array of ``values`` when numpy is importable, else a list."""
    if _np is None:
        return list(values)
    return _np.asarray(list(values), dtype=dtype)


def exact(text):
    """A table entry or number printed exactly (``-12/5``, ``0.368``,
    ``1.5e-3``) as a ``Fraction``; ``None`` when it is not a number (a
    symbolic entry such as ``0.368K - 1.368``)."""
    try:
        return Fraction(text.replace(" ", ""))
    except (ValueError, ZeroDivisionError):
        return None


def number_text(x):
    """A coefficient as the exact text zplane parses: a ``Fraction`` as
    ``n/d`` (in parentheses), an int as digits, a float by its shortest
    repr (the decimal the user typed, read exactly: 0.368 is 46/125), a
    string as given. NaN and infinities are refused."""
    if isinstance(x, bool):
        raise TypeError("a coefficient cannot be a bool")
    if isinstance(x, Fraction):
        return f"({x.numerator}/{x.denominator})" if x.denominator != 1 else f"({x.numerator})"
    if isinstance(x, int):
        return f"({x})"
    if isinstance(x, str):
        return f"({x})"
    try:
        f = float(x)
    except (TypeError, ValueError):
        return f"({x})"
    if f != f or f in (float("inf"), float("-inf")):
        from ._zplane import ZplaneError

        raise ZplaneError(f"coefficient {x!r} is not finite; expected a finite number")
    return f"({f!r})"


def poly_text(p, var="z"):
    """A polynomial given as text (returned as is) or as coefficients,
    highest power first as numpy and python-control order them."""
    if isinstance(p, str):
        return p
    if hasattr(p, "free_symbols") and hasattr(p, "subs"):  # a SymPy expression
        return sympy_text(p)
    coeffs = list(p)
    if not coeffs:
        from ._zplane import ZplaneError

        raise ZplaneError("an empty coefficient list; expected at least one coefficient")
    n = len(coeffs) - 1
    terms = []
    for k, c in enumerate(coeffs):
        e = n - k
        t = number_text(c)
        terms.append(t if e == 0 else f"{t}*{var}" if e == 1 else f"{t}*{var}^{e}")
    return " + ".join(terms)


def sympy_text(e):
    """A SymPy expression as zplane's text (``**`` as ``^``; rationals
    stay exact)."""
    return str(e).replace("**", "^")


def to_sympy(text, params=()):
    """zplane's text (``0.368K - 1.368``, ``z^2``, ``exp(-1)``) as a SymPy
    expression with exact rationals (decimals become Rationals)."""
    import sympy
    from sympy.parsing.sympy_parser import (
        convert_xor,
        implicit_multiplication_application,
        parse_expr,
        rationalize,
        standard_transformations,
    )

    names = set(params) | set(re.findall(r"[A-Za-z_][A-Za-z_0-9]*", text))
    names -= {"exp", "sqrt", "sin", "cos", "log", "pi", "j"}
    local = {n: sympy.Symbol(n) for n in names}
    local["exp"] = sympy.exp
    local["sqrt"] = sympy.sqrt
    tr = standard_transformations + (implicit_multiplication_application, convert_xor, rationalize)
    return parse_expr(text.replace("·", "*"), local_dict=local, transformations=tr)
