"""Transfer functions named as python-control names them, over zplane's
run-time value (exact, symbolic or numeric coefficients; exact period)."""

from fractions import Fraction
import numbers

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


def _is_float(x):
    """Whether a coefficient is read through ``float`` (a Python or numpy
    float, anything not an integer, Fraction or string): float input."""
    return not isinstance(x, (numbers.Integral, Fraction, str))


def tf(num, den=None, dt=None, params=None, exact=True):
    """A transfer function from text, ``tf("0.368 z + 0.264", "z^2 - 1.368 z
    + 0.368", dt=1)`` or ``tf("(z - 0.5)/(z^2 + K z)", params=["K"])``; also
    from coefficient lists (highest power first, in z when ``dt`` is given,
    else in s), a ``control.TransferFunction`` or a SymPy expression.

    Decimals are exact (``0.368`` is 46/125), and so is ``dt``; floats in
    coefficient lists are read by their shortest repr, the decimal typed,
    and the value remembers that it came from floats (``from_floats``):
    ``c2d`` then takes the numeric route, as python-control does.
    ``exact=False`` keeps float coefficients as floats (a numeric value).

    >>> import zplane
    >>> str(zplane.tf("0.368 z + 0.264", "z^2 - 1.368 z + 0.368", dt=1))
    '(0.368z + 0.264)/(z^2 - 1.368z + 0.368)'
    >>> zplane.tf([1.0], [1.0, 2.0]).from_floats, zplane.tf([1], [1, 2]).from_floats
    (True, False)
    """
    if isinstance(num, TransferFunction) and den is None:
        return num
    if den is None and _is_control_tf(num):
        return from_control(num)
    ps = [] if params is None else ([params] if isinstance(params, str) else list(params))
    var = "z" if dt is not None else "s"
    lists = [p for p in (num, den) if p is not None and not isinstance(p, str) and not hasattr(p, "free_symbols")]
    if not exact and den is not None and len(lists) == 2:
        return _zplane.tf_f64([float(x) for x in num], [float(x) for x in den], var, _period_text(dt))
    floats = any(_is_float(x) for p in lists for x in p)
    if den is None:
        text = num if isinstance(num, str) else poly_text(num, var)
    else:
        text = f"({poly_text(num, var)})/({poly_text(den, var)})"
    return _zplane.tf(text, ps, _period_text(dt), floats)
def _is_control_tf(x):
    return type(x).__name__ == "TransferFunction" and hasattr(x, "num") and hasattr(x, "den")


def c2d(G, T, method="zoh", delay=0.0, prewarp=None, route=False, exact=None):
    """The pulse transfer function of G(s) for the sample period ``T``
    (exact: a decimal, a Fraction, or a parameter's name).

    The route is decided by the input's type. Float input — a
    ``control.TransferFunction``, coefficient lists with floats, or a
    numeric value — takes the numeric route (as fast as python-control's,
    and as accurate). Exact input — text, ints, ``Fraction`` — takes the
    library's plan: exact (``1 - exp(-0.1)`` kept exact), symbolic
    (``exp(-a T)`` atoms), or an accurate numeric one where no exact route
    goes (complex poles, dead time, prewarping). ``exact=True`` plans float
    input as exact (its floats read by their shortest repr), ``exact=False``
    takes the numeric route for exact input. The result's ``route`` says
    which ran (``"exact"``, ``"symbolic"``, ``"factored"``, ``"numeric"``
    …); ``route=True`` returns ``(Gz, route)`` as well.

    >>> import zplane
    >>> zplane.c2d(zplane.tf("2/(s + 1)"), 0.1).rounded_text()
    '0.190325/(z - 0.904837)'
    >>> zplane.c2d(zplane.tf("2/(s + 1)"), 0.1).route, zplane.c2d(zplane.tf([2.0], [1.0, 1.0]), 0.1).route
    ('exact', 'numeric')
    """
    if exact is None and _is_control_tf(G):
        num, den = _control_parts(G)
        g = _zplane.tf_f64(num, den, "s" if _control_dt(G) is None else "z", None)
    else:
        g = tf(G)
    numeric = None if exact is None else not exact
    gz, how = g.c2d(_period_text(T), method, float(delay), prewarp, numeric)
    return (gz, how) if route else gz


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


def _count(n, what="samples"):
    """A sample count: an int from 0 up (the library bounds it further)."""
    if isinstance(n, bool) or not isinstance(n, numbers.Integral):
        raise _zplane.ZplaneError(f"n = {n!r}; expected a whole number of {what}")
    n = int(n)
    if n < 0:
        raise _zplane.ZplaneError(f"n = {n}; expected a number of {what} >= 0")
    if n >= 2**63:
        raise _zplane.LimitError(f"n = {n} {what}, above the limit of the library")
    return n


def step(G, n=50):
    """The unit-step response ``y(0) … y(n-1)`` of a function of z."""
    return array(tf(G).step(_count(n)))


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
    return tf(Y).inverse_z(_count(n))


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
    return Figure(tf(G).svg("step", _count(n)))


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


def _control_parts(sys):
    """A SISO ``control.TransferFunction``'s coefficients as float lists."""
    try:
        num, den = sys.num[0][0], sys.den[0][0]
    except (TypeError, IndexError, AttributeError) as e:
        raise _zplane.ZplaneError(f"not a SISO control.TransferFunction ({e})") from None
    if len(sys.num) != 1 or len(sys.num[0]) != 1:
        raise _zplane.ZplaneError("a MIMO control.TransferFunction; expected one input and one output")
    return [float(x) for x in num], [float(x) for x in den]


def _control_dt(sys):
    """The period of a ``control.TransferFunction``: ``None`` for a
    continuous one, ``True`` for a discrete one without a period."""
    dt = sys.dt
    if dt in (0, None, False):
        return None
    return True if dt is True else float(dt)


def from_control(sys):
    """A zplane transfer function from a SISO ``control.TransferFunction``
    (its float coefficients read by their shortest repr, so that 0.368 is
    46/125; ``from_floats`` is set, so ``c2d`` takes the numeric route)."""
    num, den = _control_parts(sys)
    dt = _control_dt(sys)
    return tf(num, den) if dt is None else tf(num, den, dt=dt)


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
