"""Jury, Raible and Routh tables, verdicts and exact parameter regions."""

from collections import namedtuple
from functools import cached_property
import html as _html

from . import _zplane
from ._convert import exact, poly_text, to_sympy

Condition = namedtuple("Condition", "text detail latex holds")
Condition.__doc__ = (
    "One criterion of a test: its text (``P(1) > 0``), the value it reads, "
    "LaTeX, and whether it holds (``None`` when it depends on a parameter)."
)


class StabilityTable:
    """One test's table as the textbook prints it, and its verdict.

    ``rows`` holds the entries: ``Fraction`` for exact numeric entries, the
    exact text (``0.368K - 1.368``) for symbolic ones, or SymPy expressions
    with ``sympy=True``; ``labels`` the row labels (``row 1``, ``w^2``);
    ``verdict`` is ``stable``, ``unstable``, ``marginal``, ``conditional``
    (depends on a parameter) or ``too_close_to_call``; ``outside`` and
    ``on_boundary`` count roots (``None`` when conditional); ``region`` is
    the exact parameter region (one declared parameter) or ``None``.
    """

    def __init__(self, d, params=(), sympy=False):
        # The verdict is known at once; the rows, notes and conditions are
        # formatted by the library on first access (``_view``) and kept.
        self.name = d["name"]
        self.title = d["title"]
        self.verdict = d["verdict"]
        self.verdict_text = d["verdict_text"]
        self.outside = d["outside"]
        self.on_boundary = d["on_boundary"]
        self.region = d["region"]
        self._view = d["view"]
        self._params = tuple(params)
        self._sympy = sympy
        self._extra_notes = []
        self._notes = None

    @cached_property
    def _rows(self):
        return self._view.rows()

    @property
    def labels(self):
        """The row labels (``row 1``, ``w^2``)."""
        return [r[0] for r in self._rows]

    @property
    def entries_text(self):
        """The entries row by row as exact text."""
        return [list(r[1]) for r in self._rows]

    @property
    def values(self):
        """The entries' values as floats (``None`` for a symbolic entry)."""
        return [list(r[2]) for r in self._rows]

    @property
    def row_notes(self):
        """The note printed beside each row (empty where none)."""
        return [r[3] for r in self._rows]

    @property
    def notes(self):
        """The notes under the table (special cases, scaling), then those of
        the whole call (degree drops)."""
        if self._notes is None:
            self._notes = self._view.notes() + self._extra_notes
        return self._notes

    @notes.setter
    def notes(self, notes):
        self._notes = list(notes)

    @cached_property
    def conditions(self):
        """The test's criteria as ``Condition`` tuples."""
        return [Condition(*c) for c in self._view.criteria()]

    @property
    def rows(self):
        """The entries row by row, exact (see the class doc)."""
        if self._sympy:
            return [[to_sympy(t, self._params) for t in row] for row in self.entries_text]
        out = []
        for row in self.entries_text:
            out.append([q if (q := exact(t)) is not None else t for t in row])
        return out

    @property
    def _text(self):
        return self._view.text()

    @property
    def _latex(self):
        return self._view.latex()

    def to_json(self):
        """The table's rows as the command's JSON, with the verdict."""
        return {"verdict": self.verdict, "outside": self.outside,
                "on_boundary": self.on_boundary, "rows": self._view.json()}

    def __str__(self):
        lines = [self.title, self._text.rstrip("\n")]
        for c in self.conditions:
            mark = {True: "holds", False: "fails", None: "depends"}[c.holds]
            detail = "" if not c.detail or c.detail == c.text else f": {c.detail}"
            lines.append(f"  {mark:<7} {c.text}{detail}")
        if self.region is not None:
            lines.append(f"  region  {self.region}")
        lines.append(f"verdict: {self.verdict_text}")
        return "\n".join(lines)

    def __repr__(self):
        return f"<{self.title} table: {self.verdict_text}>"

    def _repr_latex_(self):
        return "$$" + self._latex + "$$"

    def _repr_html_(self):
        head = f"<p><b>{_html.escape(self.title)}</b></p>"
        rows = "".join(
            "<tr><th>{}</th>{}<td><i>{}</i></td></tr>".format(
                _html.escape(lbl),
                "".join(f"<td>{_html.escape(e)}</td>" for e in ents),
                _html.escape(note),
            )
            for lbl, ents, note in zip(self.labels, self.entries_text, self.row_notes)
        )
        conds = "".join(
            f"<li>{_html.escape(c.text)}: {_html.escape(c.detail)} "
            f"[{ {True: 'holds', False: 'fails', None: 'depends'}[c.holds] }]</li>"
            for c in self.conditions
        )
        region = f"<p>region: {_html.escape(str(self.region))}</p>" if self.region is not None else ""
        return (
            f"{head}<table>{rows}</table><ul>{conds}</ul>{region}"
            f"<p>verdict: {_html.escape(self.verdict_text)}</p>"
        )


class Stability:
    """All tests run on one polynomial: ``verdict``, ``region``, and the
    tables by name (``tests["jury"]``, or the ``jury``/``raible``/``routh``
    attributes, ``None`` for a test not run)."""

    def __init__(self, d, params=(), sympy=False):
        self.poly = d["poly"]
        self.verdict = d["verdict"]
        self.verdict_text = d["verdict_text"]
        self.outside = d["outside"]
        self.on_boundary = d["on_boundary"]
        self.region = d["region"]
        self.notes = list(d["notes"])
        self.tests = {k: StabilityTable(v, params, sympy) for k, v in d["tests"].items()}
        self.jury = self.tests.get("jury")
        self.raible = self.tests.get("raible")
        self.routh = self.tests.get("routh")

    def __str__(self):
        parts = [f"P = {self.poly}"] + [str(t) for t in self.tests.values()]
        parts += [f"note: {n}" for n in self.notes]
        if self.region is not None:
            parts.append(f"verdict: stable for {self.region}")
        else:
            parts.append(f"verdict: {self.verdict_text}")
        return "\n\n".join(parts)

    def __repr__(self):
        return f"<Stability of {self.poly}: {self.verdict_text}>"

    def _repr_latex_(self):
        return "$$" + r"\quad ".join(t._latex for t in self.tests.values()) + "$$"

    def _repr_html_(self):
        return "".join(t._repr_html_() for t in self.tests.values())


def _char_poly(p):
    """The characteristic polynomial's text: a string, coefficients
    (highest power first), a SymPy expression, or a transfer function (its
    denominator: the poles' polynomial)."""
    if isinstance(p, _zplane.TransferFunction):
        if p.kind == "numeric":
            var = "s" if p.plane == "s" else "z"
            return poly_text(p.to_f64()[1], var)
        return p.den_text()
    return poly_text(p)


def _params(params, p=None):
    if params is None and isinstance(p, _zplane.TransferFunction):
        return list(p.params)
    if params is None:
        return []
    if isinstance(params, str):
        return [s.strip() for s in params.split(",") if s.strip()]
    return list(params)


def stability(p, params=None, test="all", sympy=False):
    """Runs the Jury, Raible and Routh tests (``test`` picks one) on a
    characteristic polynomial in z (or z^-1; in s only Routh applies).

    Exact for exact input: decimals are exact (0.368 is 46/125), no root is
    computed and no tolerance is involved. With ``params`` (names such as
    ``"K"``) the coefficients may use them, the verdict is ``conditional``,
    and with one parameter ``region`` is the exact set where it is stable.

    >>> import zplane
    >>> zplane.stability("z^3 - 2.4z^2 + z - 0.4").verdict
    'unstable'
    """
    ps = _params(params, p)
    return Stability(_zplane.stability(_char_poly(p), ps, test, False), ps, sympy)


def _one(test, p, params, sympy):
    ps = _params(params, p)
    d = _zplane.stability(_char_poly(p), ps, test, False)
    t = StabilityTable(d["tests"][test], ps, sympy)
    if d["region"] is not None:
        t.region = d["region"]  # with the degree-drop points
    t._extra_notes = list(d["notes"])
    return t


def jury(p, params=None, sympy=False):
    """Jury's table (textbook section 4.5) of a polynomial in z.

    >>> import zplane
    >>> t = zplane.jury("z^2 + (0.368K - 1.368)z + 0.368 + 0.264K", params=["K"])
    >>> str(t.region)
    '0 < K < 79/33'
    """
    return _one("jury", p, params, sympy)


def raible(p, params=None, sympy=False):
    """Raible's table of a polynomial in z.

    >>> import zplane
    >>> zplane.raible("z^3 - 2.4z^2 + z - 0.4").outside
    1
    """
    return _one("raible", p, params, sympy)


def routh(p, params=None, sympy=False):
    """The Routh-Hurwitz table: of a polynomial in s directly, of one in z
    through ``z = (1 + w)/(1 - w)``.

    >>> import zplane
    >>> zplane.routh("s^3 + 2s^2 + 3s + 1").verdict
    'stable'
    """
    return _one("routh", p, params, sympy)


def stability_region(p, param):
    """The exact set of values of ``param`` for which ``p`` is stable.

    >>> import zplane
    >>> str(zplane.stability_region("z^2 + (K - 1.4)z + 0.4", "K"))
    '0 < K < 2.8'
    """
    d = _zplane.stability(_char_poly(p), [param], "jury", False)
    return d["region"]


def verdict(p):
    """The verdict and root counts only, without tables (fast; exact on
    rational coefficients): ``(verdict, outside, on_boundary)``.

    >>> import zplane
    >>> zplane.verdict("z^2 - 0.25")
    ('stable', 0, 0)
    """
    d = _zplane.stability(_char_poly(p), [], "all", True)
    return d["verdict"], d["outside"], d["on_boundary"]


__all__ = [
    "Condition",
    "Stability",
    "StabilityTable",
    "jury",
    "raible",
    "routh",
    "stability",
    "stability_region",
    "verdict",
]
