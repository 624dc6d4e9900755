"""Transfer functions from Python against the golden file (keys cited),
python-control and SymPy on the same systems."""

from fractions import Fraction
import math

import pytest

import zplane
from conftest import rel_close


def test_tf_from_text_is_exact():
    G = zplane.tf("0.368 z + 0.264", "z^2 - 1.368 z + 0.368", dt=1)
    assert str(G) == "(0.368z + 0.264)/(z^2 - 1.368z + 0.368)"
    assert G.num_coeffs() == [Fraction(46, 125), Fraction(33, 125)]
    assert G.den_coeffs() == [1, Fraction(-171, 125), Fraction(46, 125)]
    assert (G.plane, G.kind, G.dt) == ("z", "exact", 1)
    # z^2 - 1.368z + 0.368 = (z - 1)(z - 0.368); zero at -0.264/0.368.
    assert sorted(p.real for p in zplane.poles(G)) == pytest.approx([0.368, 1.0], abs=1e-15)
    assert zplane.zeros(G)[0].real == pytest.approx(-0.264 / 0.368, rel=1e-15)


def test_symbolic_tf():
    H = zplane.tf("(z - 0.5)/(z^2 + K z)", params=["K"])
    assert (H.kind, H.params, str(H)) == ("symbolic", ["K"], "(z - 0.5)/(z^2 + K z)")


def test_example_4_7_1(golden):
    # Golden 002.4.7.1.Gz: ZOH of 2/(s + 1) at T = 0.1 is
    # 2(1 - e^{-0.1})/(z - e^{-0.1}); [gain, pole].
    gain, pole = golden["002.4.7.1.Gz"]["expected"]
    Gz, route = zplane.c2d(zplane.tf("2/(s + 1)"), 0.1, route=True)
    assert route == "exact" and Gz.dt == Fraction(1, 10)
    num, den = Gz.to_f64()
    assert rel_close(num[0], gain, 1e-12) and rel_close(-den[1], pole, 1e-12)
    assert str(Gz) == "(2 - 2 exp(-0.1))/(z - exp(-0.1))"
    # Golden 002.4.7.1.Gw: Tustin's w-plane, G(w) = (num)/(den) with
    # num [-0.0095163, 0.190325], den [0.0952419, 0.0951626] before
    # normalisation; zplane makes the denominator monic.
    g = golden["002.4.7.1.Gw"]["expected"]
    Gw = zplane.w_plane(Gz)
    wn, wd = Gw.to_f64()
    scale = g["den"][0]
    for a, b in zip(wn, [x / scale for x in g["num"]]):
        assert rel_close(a, b, 1e-9)
    for a, b in zip(wd, [x / scale for x in g["den"]]):
        assert rel_close(a, b, 1e-9)
    assert rel_close(wd[1], g["wc"], 1e-9)  # the pole at w = -wc


def test_example_4_7_1_against_python_control():
    control = pytest.importorskip("control")
    Gz = zplane.c2d(zplane.tf("2/(s + 1)"), 0.1)
    ref = control.sample_system(control.tf([2], [1, 1]), 0.1, method="zoh")
    num, den = Gz.to_f64()
    assert num == pytest.approx(list(ref.num[0][0]), rel=1e-12)
    assert den == pytest.approx(list(ref.den[0][0]), rel=1e-12)


def test_example_4_6_2_crossing_gain(golden):
    # Golden 002.4.6.2.crossing: the locus of (z - 1)(z - e^{-1}) + K z
    # leaves the unit circle at z = -1 where K = 2(1 + e^{-1}); stable for
    # 0 < K < 2(1 + e^{-1}) (Jury: P(1) = K > 0, P(-1) = 2(1 + e^{-1}) - K > 0,
    # |e^{-1}| < 1).
    K_crit = golden["002.4.6.2.crossing"]["expected"]["K_crit"]
    r = zplane.stability_region("(z - 1)(z - exp(-1)) + K z", "K")
    [(lo, hi, _, _)] = r.intervals
    assert lo == 0 and rel_close(float(hi), K_crit, 1e-12)
    assert rel_close(float(hi), 2 * (1 + math.exp(-1)), 1e-15)
    # Golden 002.4.6.2.T: the plant k/(s(s + 2)) sampled with no hold at
    # T = 0.5 is k (1 - e^{-1})/2 · z/((z - 1)(z - e^{-1})).
    Gz = zplane.c2d(zplane.tf("1/(s(s + 2))"), 0.5, method="impulse")
    num, den = Gz.to_f64()
    g = golden["002.4.6.2.T"]["expected"]
    assert rel_close(num[0], g["(1-exp(-2T))/2"], 1e-12)
    assert rel_close(den[2], g["exp(-2T)"], 1e-12)


def test_motor_a2_from_tf(golden):
    # Golden 000.A2.NSD: ZOH of 1/(Lp s + Rp) at T = 0.2 ms is b/(z - a),
    # a = e^{-Rp T/Lp}, b = (1 - a)/Rp.
    g = golden["000.A2.NSD"]["expected"]
    nsd = zplane.c2d(zplane.tf("1/(0.0043 s + 2.6)"), "0.0002")
    num, den = nsd.to_f64()
    assert rel_close(num[0], g["b"], 1e-10) and rel_close(-den[1], g["a"], 1e-10)
    # Symbolically, with T a parameter: the exp(-Rp T/Lp) atom.
    sym = zplane.c2d(zplane.tf("1/(Lp s + Rp)", params=["Lp", "Rp", "T"]), "T")
    assert str(sym) == "((1 - exp(-Rp T / Lp)) / Rp)/(z - exp(-Rp T / Lp))"


def test_motor_b3_cascade(golden):
    # Golden 000.B3.cascade_vs_exact: NSD(z) = b/(z - a) in series with the
    # inertia (KT T/Jm)/(z - 1), the back EMF Ke closing the loop:
    # W/Ea = F/(1 + Ke F).
    g = golden["000.B3.cascade_vs_exact"]["expected"]
    nsd = zplane.c2d(zplane.tf("1/(0.0043 s + 2.6)"), "0.0002")
    inertia = zplane.tf("(0.14 * 0.0002 / 0.000015)/(z - 1)", dt="0.0002")
    ke = zplane.tf("0.14", dt="0.0002")
    w = zplane.feedback(zplane.series(nsd, inertia), ke)
    num, den = w.to_f64()
    assert len(num) == 1 and rel_close(num[0], g["num"][0], 1e-9)
    for a, b in zip(den, g["den"]):
        assert rel_close(a, b, 1e-9)


def test_feedback_and_step_against_closed_form():
    # Example 4.3.5: K/s behind a ZOH, K = 1, T = 0.1, unity feedback:
    # 0.1/(z - 0.9), y(k) = 1 - 0.9^k.
    G = zplane.c2d(zplane.tf("1/s"), 0.1)
    T = zplane.feedback(G)
    assert str(T) == "0.1/(z - 0.9)"
    y = zplane.step(T, 5)
    assert list(y) == pytest.approx([1 - 0.9**k for k in range(5)], abs=1e-15)
    info = zplane.step_info(T)
    assert info["steady_state"] == pytest.approx(1.0, abs=1e-12)
    assert info["overshoot"] == pytest.approx(0.0, abs=1e-9)  # monotone: no overshoot


def test_control_round_trip():
    control = pytest.importorskip("control")
    G = zplane.tf("0.368 z + 0.264", "z^2 - 1.368 z + 0.368", dt=1)
    c = zplane.to_control(G)
    assert c.dt == 1.0
    back = zplane.tf(c)
    assert str(back) == str(G) and back.kind == "exact"
    # The same margins as python-control on the same system (computed by
    # python-control from its own frequency response).
    gm, pm, wg, wp = control.margin(c)
    m = zplane.margins(G)
    assert 20 * math.log10(gm) == pytest.approx(m["gain_margin_db"], rel=1e-6)
    assert pm == pytest.approx(m["phase_margin_deg"], rel=1e-6)
    # |G(e^{jwT})| by python-control's own evaluation at z = e^{jw}, T = 1.
    import cmath

    zm, zp = zplane.bode(G, [0.1, 1.0])
    want = [20 * math.log10(abs(c(cmath.exp(1j * w)))) for w in (0.1, 1.0)]
    assert list(zm) == pytest.approx(want, rel=1e-9)


def test_sympy_round_trip():
    sympy = pytest.importorskip("sympy")
    Gz = zplane.c2d(zplane.tf("2/(s + 1)"), 0.1)
    e = zplane.to_sympy_tf(Gz)
    z = sympy.Symbol("z")
    want = 2 * (1 - sympy.exp(-sympy.Rational(1, 10))) / (z - sympy.exp(-sympy.Rational(1, 10)))
    assert sympy.simplify(e - want) == 0
    s, K = sympy.symbols("s K")
    g = zplane.from_sympy(K / (s * (s + 2)))
    assert (g.kind, g.params, g.plane) == ("symbolic", ["K"], "s")


def test_tf_errors():
    with pytest.raises(zplane.ParseError) as e:
        zplane.tf("1/(z - )")
    assert e.value.start >= 0
    with pytest.raises(zplane.ZplaneError):
        zplane.tf("1/s", dt=0.1)  # a period on a function of s
    with pytest.raises(zplane.ZplaneError):
        zplane.tf([1.0], [1.0, float("nan")], dt=1)
    with pytest.raises(zplane.ZplaneError, match="function of s"):
        zplane.series(zplane.tf("1/s"), zplane.tf("1/z", dt=1))
    with pytest.raises(zplane.ZplaneError, match="period"):
        zplane.series(zplane.tf("1/z", dt=1), zplane.tf("1/z", dt=2))
    with pytest.raises(zplane.ZplaneError, match="method"):
        zplane.c2d(zplane.tf("1/s"), 0.1, method="nope")


def test_example_4_6_2_root_locus(golden):
    # Golden 002.4.6.2.crossing / .breakpoints with the printed 0.368:
    # L(z) = z/((z - 1)(z - 0.368)) crosses z = -1 at K = 2 · 1.368 = 2.736
    # (exact: 342/125), and dK/dz = 0 at z^2 = 0.368, z = ±sqrt(230)/25.
    g = golden["002.4.6.2.crossing"]["expected"]
    b = golden["002.4.6.2.breakpoints"]["expected"]
    r = zplane.root_locus(zplane.tf("z/((z - 1)(z - 0.368))", dt=0.5))
    [c] = r["crossings"]
    assert c["exact"] == -1 and c["gain"] == Fraction(342, 125)
    assert float(c["gain"]) == pytest.approx(g["K_crit_with_0.368"], rel=1e-12)
    assert r["stable_gains"] == [(0, Fraction(342, 125))]
    pts = sorted(p["point"].real for p in r["breakpoints"])
    assert pts == pytest.approx(sorted(b["z_with_0.368"]), rel=1e-12)
    assert {p["text"] for p in r["breakpoints"]} == {"-sqrt(230)/25", "sqrt(230)/25"}


def test_inverse_z_exact():
    # z/((z - 1)(z - 0.5)) = 2z/(z - 1) - 2z/(z - 0.5): y(k) = 2 - 2(0.5)^k.
    r = zplane.inverse_z(zplane.tf("z/((z - 1)(z - 0.5))", dt=1), 5)
    assert r["text"] == "y(k) = 2 - 2(0.5)^k"
    assert r["samples"] == [2 - 2 * Fraction(1, 2) ** k for k in range(5)]


def test_figures_are_svg():
    L = zplane.tf("z/((z - 1)(z - 0.368))", dt=0.5)
    for f in (zplane.pzmap(L), zplane.step_plot(zplane.feedback(L)), zplane.bode_plot(L, [0.1, 1, 5])):
        assert f._repr_svg_().startswith("<svg") and f.svg.rstrip().endswith("</svg>")


def test_numeric_construction_and_html():
    # exact=False keeps floats: the same function, numeric kind.
    G = zplane.tf([0.368, 0.264], [1, -1.368, 0.368], dt=1, exact=False)
    assert G.kind == "numeric" and G.to_f64() == ([0.368, 0.264], [1.0, -1.368, 0.368])
    E = zplane.tf([0.368, 0.264], [1, -1.368, 0.368], dt=1)
    assert E.kind == "exact" and str(E) == str(G)
    assert G._repr_html_().startswith('<div class="zplane"') and r"\frac" in G._repr_html_()
    with pytest.raises(zplane.ZplaneError, match="finite"):
        zplane.tf([1.0], [1.0, float("inf")], exact=False)


def test_diagram_value_is_a_transfer_function():
    from conftest import DIAGRAMS

    d = zplane.Diagram.parse((DIAGRAMS / "4.3.4-numeric.zpd").read_text())
    r = d.reduce()
    g = r.pulse_tf()["tf"]
    assert (g.plane, g.kind, g.dt) == ("z", "numeric", Fraction(1, 10))
    assert "\\[" in r._repr_html_()


def test_d2c_inverts_c2d():
    # 0.1/(z - 0.9) at T = 0.1 is the ZOH image of a/(s + a) with
    # e^{-aT} = 0.9: a = -ln(0.9)/0.1 = 1.053605 (closed form), DC gain 1.
    g = zplane.d2c(zplane.tf("0.1/(z - 0.9)", dt=0.1))
    num, den = g.to_f64()
    a = -math.log(0.9) / 0.1
    assert num == pytest.approx([a], rel=1e-12) and den == pytest.approx([1.0, a], rel=1e-12)
    back = zplane.d2c(zplane.c2d(zplane.tf("1/(s^2 + 2s + 5)"), 0.05, method="tustin"), method="tustin")
    assert str(back) == "1/(s^2 + 2s + 5)"


def test_c2d_route_follows_the_input_type():
    # ZOH of 2/(s + 1) at T = 0.1: 2(1 - e^{-0.1})/(z - e^{-0.1}) (closed
    # form; math.exp gives the values). Text and ints are exact input and
    # take the exact route; floats take the numeric one; both say so.
    gain, pole = 2 * (1 - math.exp(-0.1)), math.exp(-0.1)
    exact_in = [zplane.tf("2/(s + 1)"), zplane.tf([2], [1, 1]), zplane.tf([Fraction(2)], [1, 1])]
    float_in = [zplane.tf([2.0], [1.0, 1.0]), zplane.tf([2], [1.0, 1]),
                zplane.tf([2.0], [1.0, 1.0], exact=False)]
    for G in exact_in + float_in:
        Gz = zplane.c2d(G, 0.1)
        want = "exact" if G in exact_in else "numeric"
        assert Gz.route == want, (G, Gz.route)
        assert G.from_floats == (want == "numeric") or G.kind == "numeric"
        (b,), (_, a) = Gz.to_f64()
        assert rel_close(b, gain, 1e-14) and rel_close(-a, pole, 1e-15)
    # The override: exact=True plans float input as exact (the floats read by
    # their shortest repr), exact=False takes the numeric route for text.
    Gz, route = zplane.c2d(zplane.tf([2.0], [1.0, 1.0]), 0.1, route=True, exact=True)
    assert route == Gz.route == "exact" and str(Gz) == "(2 - 2 exp(-0.1))/(z - exp(-0.1))"
    assert zplane.c2d(zplane.tf("2/(s + 1)"), 0.1, exact=False).route == "numeric"
    # A value no c2d made has no route; from_floats survives the connections.
    G = zplane.tf([2.0], [1.0, 1.0])
    assert G.route is None and zplane.series(G, zplane.tf("1/s")).from_floats
    assert zplane.c2d(zplane.series(zplane.tf("1/(s + 2)"), G), 0.1).route == "numeric"


def test_c2d_of_a_python_control_system_is_numeric_and_agrees():
    control = pytest.importorskip("control")
    # A third-order plant with complex poles, ZOH at T = 0.05, against
    # python-control's sample_system (scipy's matrix-exponential route).
    Gc = control.tf([1.0, 3.0], [1.0, 2.0, 5.0, 4.0])
    Gz, route = zplane.c2d(Gc, 0.05, route=True)
    ref = control.sample_system(Gc, 0.05, method="zoh")
    assert route == "numeric"
    num, den = Gz.to_f64()
    rn, rd = list(ref.num[0][0]), list(ref.den[0][0])
    assert den == pytest.approx(rd, rel=1e-12)
    assert num == pytest.approx(rn[len(rn) - len(num):], rel=1e-9)
    # tf(Gc) keeps the exact decimals but remembers the floats.
    assert zplane.tf(Gc).kind == "exact" and zplane.tf(Gc).from_floats
    assert zplane.c2d(Gc, 0.05, exact=True).route in ("factored", "exact")


def test_c2d_refuses_non_finite_options():
    G = zplane.tf([1.0], [1.0, 1.0])
    for kw in ({"delay": float("nan")}, {"delay": float("inf")}, {"prewarp": float("nan")}):
        with pytest.raises(zplane.ZplaneError, match="not finite"):
            zplane.c2d(G, 0.1, **kw)
    with pytest.raises(zplane.ZplaneError, match="not finite"):
        zplane.c2d(G, float("nan"))
