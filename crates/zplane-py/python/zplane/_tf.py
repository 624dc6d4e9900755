"""Transfer functions named as python-control names them, over zplane's
run-time value (exact, symbolic or numeric coefficients; exact period)."""

from fractions import Fraction

from . import _zplane
from ._convert import array, number_text, poly_text, sympy_text, to_sympy

TransferFunction = _zplane.TransferFunction


def _period_text(dt):
    if dt is None or dt is True:
        return None
    if isinstance(dt, bool):
        raise _zplane.ZplaneError("dt=False means continuous: leave dt out for a function of s")
    if isinstance(dt, Fraction):
        return f"{dt.numerator}/{dt.denominator}"
    if isinstance(dt, float):
        if dt != dt or dt in (float("inf"), float("-inf")):
            raise _zplane.ZplaneError(f"dt={dt!r} is not finite; expected a positive number")
        return repr(dt)  # the shortest repr: the decimal typed, read exactly
    return str(dt)


def tf(num, den=None, dt=None, params=None, exact=True):
    """A transfer function from text, ``tf("0.368 z + 0.264", "z^2 - 1.368 z
    + 0.368", dt=1)`` or ``tf("(z - 0.5)/(z^2 + K z)", params=["K"])``; also
    from coefficient lists (highest power first, in z when ``dt`` is given,
    else in s), a ``control.TransferFunction`` or a SymPy expression.

    Decimals are exact (``0.368`` is 46/125), and so is ``dt``; floats in
    coefficient lists are read by their shortest repr, the decimal typed.
    ``exact=False`` keeps float coefficients as floats (a numeric value:
    faster for computed coefficients, where the decimal is not meant).

    >>> import zplane
    >>> str(zplane.tf("0.368 z + 0.264", "z^2 - 1.368 z + 0.368", dt=1))
    '(0.368z + 0.264)/(z^2 - 1.368z + 0.368)'
    """
    if isinstance(num, TransferFunction) and den is None:
        return num
    if den is None and _is_control_tf(num):
        return from_control(num)
    ps = [] if params is None else ([params] if isinstance(params, str) else list(params))
    var = "z" if dt is not None else "s"
    if not exact and den is not None and not isinstance(num, str) and not isinstance(den, str):
        return _zplane.tf_f64([float(x) for x in num], [float(x) for x in den], var, _period_text(dt))
    if den is None:
        text = num if isinstance(num, str) else poly_text(num, var)
    else:
        text = f"({poly_text(num, var)})/({poly_text(den, var)})"
    return _zplane.tf(text, ps, _period_text(dt))


def _is_control_tf(x):
    return type(x).__name__ == "TransferFunction" and hasattr(x, "num") and hasattr(x, "den")


def c2d(G, T, method="zoh", delay=0.0, prewarp=None, route=False):
    """The pulse transfer function of G(s) for the sample period ``T``
    (exact: a decimal, a Fraction, or a parameter's name). The library
    chooses the route: exact (``1 - exp(-0.1)`` kept exact), symbolic
    (``exp(-a T)`` atoms), or an accurate numeric one; ``route=True``
    returns ``(Gz, route)`` to say which.

    >>> import zplane
    >>> zplane.c2d(zplane.tf("2/(s + 1)"), 0.1).rounded_text()
    '0.190325/(z - 0.904837)'
    """
    g, how = tf(G).c2d(_period_text(T), method, float(delay), prewarp)
    return (g, how) if route else g


def d2c(G, method="zoh"):
    """The continuous G(s) whose ``method`` equivalent is ``G``."""
    return tf(G).d2c(method)


def series(*systems):
    """The product of the systems."""
    out = tf(systems[0])
    for s in systems[1:]:
        out = out.series(tf(s))
    return out


def parallel(*systems):
    """The sum of the systems."""
    out = tf(systems[0])
    for s in systems[1:]:
        out = out.parallel(tf(s))
    return out


def feedback(sys1, sys2=None, sign=-1):
    """``sys1/(1 + sys1 sys2)`` (negative feedback, ``sign=-1``, as
    python-control); ``sys2`` defaults to unity."""
    g = tf(sys1)
    h = tf("1", dt=g.dt) if sys2 is None and g.plane != "s" else tf("1") if sys2 is None else tf(sys2)
    return g.feedback(h, sign)


def poles(G):
    """The poles, with multiplicity (complex array)."""
    return array(tf(G).poles(), complex)


def zeros(G):
    """The finite zeros, with multiplicity (complex array)."""
    return array(tf(G).zeros(), complex)


def step(G, n=50):
    """The unit-step response ``y(0) … y(n-1)`` of a function of z."""
    return array(tf(G).step(int(n)))


def step_info(G):
    """Steady state, peak, overshoot (%), rise and settling of the step
    response of a function of z."""
    return tf(G).step_info()


def bode(G, omega):
    """``(mag_db, phase_deg)`` at the angular frequencies ``omega`` (rad/s)."""
    m, p = tf(G).bode([float(w) for w in omega])
    return array(m), array(p)


def margins(G):
    """Gain and phase margins with their crossovers (``None`` where none)."""
    return tf(G).margins()


def w_plane(G, unit=False):
    """The w-plane function (Tustin's with an exact period; the unit map
    ``z = (1 + w)/(1 - w)`` of the textbook's Routh test without one, or
    with ``unit=True``)."""
    return tf(G).w_plane(unit)


def root_locus(L):
    """The root locus of ``1 + K L(z)`` by the textbook's rules: a dict
    with ``branches``, ``centroid``, ``asymptote_angles``, ``breakpoints``
    and ``crossings`` (each ``point``, ``gain``, exact where it is),
    ``stable_gains`` (intervals of K, decided exactly for exact input)."""
    return tf(L).root_locus()


def inverse_z(Y, n=10):
    """The inverse Z-transform of ``Y(z)``: ``text`` (closed form),
    ``latex``, and ``samples`` y(0) … y(n-1) (``Fraction`` when exact)."""
    return tf(Y).inverse_z(int(n))


class Figure:
    """An SVG figure from zplane-plot; Jupyter shows it inline."""

    def __init__(self, svg):
        self.svg = svg

    def _repr_svg_(self):
        return self.svg

    def save(self, path):
        """Writes the SVG to ``path``."""
        with open(path, "w", encoding="utf-8") as f:
            f.write(self.svg)


def pzmap(G):
    """The pole-zero map, with the unit circle (z) or imaginary axis (s)."""
    return Figure(tf(G).svg("pzmap"))


def step_plot(G, n=50):
    """The step response figure with its rise, peak and settling marks."""
    return Figure(tf(G).svg("step", int(n)))


def bode_plot(G, omega):
    """The Bode figure over ``omega`` (rad/s)."""
    return Figure(tf(G).svg("bode", 0, [float(w) for w in omega]))


# Interop ------------------------------------------------------------------


def to_control(G):
    """A ``control.TransferFunction`` (numeric coefficients; ``dt`` the
    period as a float, ``True`` for a function of z without one)."""
    import control

    g = tf(G)
    if g.kind == "symbolic":
        raise _zplane.ZplaneError(
            f"python-control needs numbers, but the coefficients depend on {', '.join(g.params)}"
        )
    if g.plane == "w":
        raise _zplane.ZplaneError("python-control has no w-plane; map back to z first")
    num, den = g.to_f64()
    if g.plane == "s":
        return control.tf(num, den)
    dt = g.dt
    return control.tf(num, den, float(dt) if dt is not None else True)


def from_control(sys):
    """A zplane transfer function from a SISO ``control.TransferFunction``
    (its float coefficients read by their shortest repr, so that 0.368 is
    46/125)."""
    num = [float(x) for x in sys.num[0][0]]
    den = [float(x) for x in sys.den[0][0]]
    dt = sys.dt
    if dt in (0, None, False):
        return tf(num, den)
    if dt is True:
        return tf(num, den, dt=True)
    return tf(num, den, dt=float(dt))


def to_sympy_tf(G):
    """The transfer function as a SymPy expression in its variable (exact
    rationals and ``exp`` atoms kept)."""
    g = tf(G)
    return to_sympy(f"({g.num_text()})/({g.den_text()})", g.params)


def from_sympy(expr, dt=None, params=None):
    """A zplane transfer function from a SymPy expression in s, z or w."""
    if params is None:
        params = sorted(str(s) for s in expr.free_symbols if str(s) not in ("s", "z", "w"))
    return tf(sympy_text(expr), dt=dt, params=params)


__all__ = [
    "Figure",
    "TransferFunction",
    "bode_plot",
    "inverse_z",
    "pzmap",
    "root_locus",
    "step_plot",
    "bode",
    "c2d",
    "d2c",
    "feedback",
    "from_control",
    "from_sympy",
    "margins",
    "number_text",
    "parallel",
    "poles",
    "series",
    "step",
    "step_info",
    "tf",
    "to_control",
    "to_sympy_tf",
    "w_plane",
    "zeros",
]
