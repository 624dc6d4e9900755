"""Stability tables, verdicts and regions from Python, against the golden
file (keys cited) and against closed forms worked in the comments."""

from fractions import Fraction

import pytest

import zplane


def test_example_4_5_4_region_is_exact(golden):
    # Golden 002.4.5.4.K_range: 0 < K < 2.736/6.32 = 171/395 for
    # z^2 + (6.32K - 1.368)z + 0.368.
    g = golden["002.4.5.4.K_range"]["expected"]
    r = zplane.stability_region("z^2 + (6.32K - 1.368)z + 0.368", "K")
    [(lo, hi, lo_closed, hi_closed)] = r.intervals
    assert (lo, hi) == (Fraction(0), Fraction(171, 395))
    assert not lo_closed and not hi_closed
    assert float(hi) == pytest.approx(g["K_max_exclusive"], rel=1e-12)
    assert float(lo) == g["K_min_exclusive"]
    assert str(r) == "0 < K < 171/395"
    # Membership is exact: 171/395 itself is outside, a hair below inside.
    assert Fraction(171, 395) not in r
    assert Fraction(171, 395) - Fraction(1, 10**30) in r


def test_example_4_5_4_w_poly(golden):
    # Golden 002.4.5.4.w_poly: (2.736 - 6.32K) w^2 + 1.264 w + 6.32K.
    t = zplane.routh("z^2 + (6.32K - 1.368)z + 0.368", params=["K"])
    assert t.title.startswith("Routh, on z = (1 + w)/(1 - w): ")
    want = golden["002.4.5.4.w_poly"]["expected"]
    sympy = pytest.importorskip("sympy")
    K = sympy.Symbol("K")
    got = [t.rows[0][0], t.rows[1][0], t.rows[0][1]]  # w^2, w^1, w^0 coefficients
    for g, w in zip(got, want):
        g = zplane.to_sympy(g, ["K"]) if isinstance(g, str) else sympy.Rational(g)
        assert sympy.expand(g - zplane.to_sympy(w, ["K"])) == 0, (g, w)
    assert t.region is not None and str(t.region) == "0 < K < 171/395"


def test_example_4_5_4_at_k_1_is_unstable():
    # K = 1: z^2 + 4.952z + 0.368 has roots -4.8765 and -0.0755 (golden
    # 002.4.5.4.roots): one outside the unit circle.
    s = zplane.stability("z^2 + 4.952z + 0.368")
    assert (s.verdict, s.outside, s.on_boundary) == ("unstable", 1, 0)
    for t in s.tests.values():
        assert t.verdict == "unstable"


def test_example_4_5_3_tables_are_exact():
    # Example 4.5.3: z^3 - 2.4z^2 + z - 0.4 = (z - 2)(z^2 - 0.4z + 0.2).
    # Routh on z = (1+w)/(1-w): (1+w)^3 - 2.4(1+w)^2(1-w) + (1+w)(1-w)^2
    # - 0.4(1-w)^3 = 4.8w^3 + 3.2w^2 + 0.8w - 0.8 (expanded by hand); first
    # column 4.8, 3.2, (3.2*0.8 - 4.8*(-0.8))/3.2 = 2, -0.8: one change.
    t = zplane.routh("z^3 - 2.4z^2 + z - 0.4")
    assert t.rows == [
        [Fraction(24, 5), Fraction(4, 5)],
        [Fraction(16, 5), Fraction(-4, 5)],
        [Fraction(2), Fraction(0)],
        [Fraction(-4, 5)],
    ]
    assert t.labels == ["w^3", "w^2", "w^1", "w^0"]
    assert (t.verdict, t.outside) == ("unstable", 1)
    # Jury's first row is a_0 … a_n, the textbook's order.
    j = zplane.jury("z^3 - 2.4z^2 + z - 0.4")
    assert j.rows[0] == [Fraction(-2, 5), Fraction(1), Fraction(-12, 5), Fraction(1)]


def test_region_with_irrational_ends():
    # z^2 + z + c is stable iff 0 < c < 1 (Jury: 1 + 1 + c > 0, 1 - 1 + c > 0,
    # |c| < 1); c = K^2 - 2 gives 2 < K^2 < 3.
    r = zplane.stability_region("z^2 + z + K^2 - 2", "K")
    assert str(r) == "-sqrt(3) < K < -sqrt(2) or sqrt(2) < K < sqrt(3)"
    lo = r.intervals[1][0]
    assert isinstance(lo, zplane.AlgebraicNumber)
    assert lo.minimal_polynomial == [1, 0, -2]
    assert float(lo) == pytest.approx(2**0.5, rel=1e-15)
    assert "3/2" in r and Fraction(141, 100) not in r


def test_degree_drop_point_is_decided():
    # K z^2 + z + 0.5: at K = 0 the degree drops to z + 0.5 (root -0.5,
    # stable), which the tables over Q(K) exclude; for K != 0 the roots of
    # z^2 + z/K + 0.5/K are inside iff |0.5/K| < 1, 1 + 1.5/K > 0 and
    # 1 - 0.5/K > 0: for K > 0, K > 1/2; for K < 0, K < -3/2 (K = -2 gives
    # z^2 - 0.5z - 0.25, roots 0.809 and -0.309). So K < -3/2, K = 0, K > 1/2.
    s = zplane.stability("K z^2 + z + 0.5", params=["K"], test="jury")
    assert str(s.region) == "K < -1.5 or K = 0 or K > 0.5"
    assert any("degree drops" in n for n in s.notes)


def test_verdict_only_and_marginal():
    # (z - 1)(z + 0.5): one simple root on the circle.
    assert zplane.verdict("z^2 - 0.5z - 0.5") == ("marginal", 0, 1)
    assert zplane.stability("(z - 1)(z + 0.5)").verdict == "marginal"


def test_coefficient_lists_and_sympy_input():
    # numpy order (highest first); floats read by their shortest repr, so
    # 0.368 is 46/125 exactly: the same table as the text.
    a = zplane.jury([1, -1.368, 0.368])
    b = zplane.jury("z^2 - 1.368z + 0.368")
    assert a.rows == b.rows and a.verdict == b.verdict
    sympy = pytest.importorskip("sympy")
    z, K = sympy.symbols("z K")
    r = zplane.stability_region(z**2 + (K - sympy.Rational(7, 5)) * z + sympy.Rational(2, 5), "K")
    assert str(r) == "0 < K < 2.8"  # Example 4.5.5: P(1) = K, P(-1) = 2.8 - K


def test_symbolic_rows_as_sympy():
    sympy = pytest.importorskip("sympy")
    t = zplane.jury("z^2 + (0.368K - 1.368)z + 0.368 + 0.264K", params=["K"], sympy=True)
    K = sympy.Symbol("K")
    assert sympy.simplify(t.rows[0][0] - (sympy.Rational(33, 125) * K + sympy.Rational(46, 125))) == 0


def test_jupyter_reprs():
    t = zplane.jury("z^2 - 0.25")
    assert t._repr_latex_().startswith("$$") and "array" in t._repr_latex_()
    assert "<table>" in t._repr_html_()
    r = zplane.stability_region("z^2 + (6.32K - 1.368)z + 0.368", "K")
    assert r._repr_latex_() == r"$0 < K < \frac{171}{395}$"


def test_s_polynomial_takes_routh_only():
    # s^3 + 2s^2 + 3s + 1: Routh column 1, 2, (2*3 - 1)/2 = 5/2, 1: stable.
    t = zplane.routh("s^3 + 2s^2 + 3s + 1")
    assert [row[0] for row in t.rows] == [1, 2, Fraction(5, 2), 1]
    with pytest.raises(zplane.ZplaneError, match="Routh"):
        zplane.jury("s^2 + s + 1")


def test_table_is_formatted_on_first_read_and_kept():
    # z^2 + 4.952z + 0.368 (golden 002.4.5.4.roots: roots -4.8765, -0.0755).
    # Jury's conditions, worked by hand: P(1) = 1 + 4.952 + 0.368 = 6.32 > 0
    # holds, (-1)^2 P(-1) = 1 - 4.952 + 0.368 = -3.584 > 0 fails, |a_0| =
    # 0.368 < a_2 = 1 holds.
    t = zplane.jury("z^2 + 4.952z + 0.368")
    assert (t.verdict, t.outside) == ("unstable", 1)
    assert "_rows" not in t.__dict__  # nothing formatted for the verdict
    assert t.rows[0] == [Fraction(46, 125), Fraction(619, 125), 1]
    assert t.labels[0] == "row 1" and len(t.values[0]) == 3
    assert t._rows is t._rows  # formatted once
    holds = [c.holds for c in t.conditions]
    assert holds.count(False) == 1 and holds.count(True) >= 2
    assert t.values[0] == pytest.approx([0.368, 4.952, 1.0], rel=1e-15)
    assert "verdict" in str(t) and t._repr_latex_().startswith("$$")
    # The degree-drop notes of the whole call follow the table's own.
    j = zplane.jury("K z^2 + z + 0.5", params=["K"])
    assert any("degree drops" in n for n in j.notes)
    j.notes = ["replaced"]
    assert j.notes == ["replaced"]
