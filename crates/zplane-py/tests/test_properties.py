"""Property tests (hypothesis): Python agrees with the Rust command and with
an independent root count on random systems, and no input crashes the
interpreter — every failure is a ZplaneError."""

from fractions import Fraction
import json
import os
import pathlib
import subprocess

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import zplane
from conftest import REPO

np = pytest.importorskip("numpy")

ZPLANE = pathlib.Path(os.environ.get("ZPLANE_BIN", REPO / "target" / "debug" / "zplane"))

# Decimal coefficients with up to two places, as a user types them.
coeff = st.integers(min_value=-300, max_value=300).map(lambda n: n / 100)
monic = st.lists(coeff, min_size=1, max_size=5).map(lambda c: [1.0] + c)


def text_of(c):
    return zplane._convert.poly_text(c, "z")


def cli(*args):
    if not ZPLANE.exists():
        if os.environ.get("CI"):
            pytest.fail(f"{ZPLANE} is missing: cargo test --workspace builds it before this suite")
        pytest.skip(f"{ZPLANE} not built")
    r = subprocess.run([str(ZPLANE), "--json", *args], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(monic)
def test_verdict_agrees_with_the_command(c):
    p = text_of(c)
    py = zplane.stability(p)
    rs = cli("stability", p)
    assert (py.verdict, py.outside, py.on_boundary) == (rs["verdict"], rs["outside"], rs["on_boundary"])


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(coeff, min_size=1, max_size=3))
def test_region_agrees_with_the_command(c):
    # z^n + ... + K z^0 with random other coefficients: a region in K.
    p = text_of([1.0] + c) + " + K"
    py = zplane.stability_region(p, "K")
    rs = cli("stability", p, "--param", "K")
    assert str(py) == rs["region"]["text"]


@settings(max_examples=200, deadline=None)
@given(monic)
def test_outside_count_agrees_with_numpy_roots(c):
    # An independent count: numpy's eigenvalue roots, where no root is
    # within 1e-6 of the unit circle (there a float root finder cannot tell).
    mods = np.abs(np.roots(c))
    if np.any(np.abs(mods - 1) < 1e-6):
        return
    out = int(np.sum(mods > 1))
    v, outside, _ = zplane.verdict(c)
    assert outside == out
    assert (v == "stable") == (out == 0)


@settings(max_examples=40, deadline=None)
@given(st.lists(coeff, min_size=1, max_size=3), st.lists(coeff, min_size=1, max_size=3))
def test_feedback_poles_are_roots_of_the_characteristic_polynomial(n, d):
    # G = N/D with D monic and deg N <= deg D: the closed loop G/(1 + G) has
    # the poles of D + N (numpy's roots of the summed coefficients).
    den = [1.0] + d
    num = n[-len(den):]
    G = zplane.tf(num, den, dt=1)
    if G.den_coeffs() != [1] + [Fraction(repr(x)) for x in d]:
        return  # N and D shared a factor: cancelled exactly, a different D
    charp = np.polyadd(den, num)
    if abs(charp[0]) < 1e-12:
        return
    want = np.sort_complex(np.roots(charp))
    got = np.sort_complex(zplane.poles(zplane.feedback(G)))
    if len(got) != len(want):
        return  # an exact cancellation in the closed loop
    assert np.allclose(got, want, atol=1e-6)


def ratio_text(num, den, var):
    return f"({zplane._convert.poly_text(num, var)})/({zplane._convert.poly_text(den, var)})"


def value_at(num, den, z):
    return np.polyval(num, z) / np.polyval(den, z)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(coeff, min_size=1, max_size=3), st.lists(coeff, min_size=1, max_size=3))
def test_tf_agrees_with_the_command(n, d):
    # The same text through the binding and through `zplane tf`: the same
    # printed form, the same exact coefficients, the same poles.
    den = [1.0] + d
    text = ratio_text(n[-len(den):], den, "z")
    if all(x == 0 for x in n[-len(den):]):
        return
    G = zplane.tf(text)
    rs = cli("tf", text)
    assert str(G) == rs["text"]
    assert G.den_coeffs() == [Fraction(x) for x in rs["den"]["exact"]]
    assert G.num_coeffs() == [Fraction(x) for x in rs["num"]["exact"]]
    want = np.sort_complex([complex(p["re"], p["im"]) for p in rs["poles"]])
    assert np.allclose(np.sort_complex(zplane.poles(G)), want, atol=1e-9)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(coeff, min_size=1, max_size=4), st.lists(coeff, min_size=1, max_size=4),
       st.sampled_from([0.01, 0.05, 0.1, 0.2]))
def test_c2d_routes_agree_with_the_command_and_python_control(n, d, T):
    # A random proper G(s) = N/D (D monic, two-place decimals), ZOH at T:
    # the binding's numeric route (float input), its planned route (text:
    # exact or factored), the command, and python-control's sample_system
    # (scipy's matrix exponential, an independent computation) give the
    # same G(z). Compared by value at three points of the unit circle away
    # from z = 1 (the images e^{pT} lie near z = 1 for |pT| <= 0.8), so that
    # an exact cancellation of a common factor does not matter.
    den = [1.0] + d
    num = n[-len(den):]
    if all(x == 0 for x in num):
        return
    text = ratio_text(num, den, "s")
    fast, route = zplane.c2d(zplane.tf(num, den), T, route=True)
    planned = zplane.c2d(text, T)
    assert route == "numeric" and planned.route != "numeric"
    rs = cli("c2d", text, "--T", repr(T))
    found = [fast.to_f64(), planned.to_f64(), (rs["num"]["coeffs"], rs["den"]["coeffs"])]
    control = pytest.importorskip("control")
    ref = control.sample_system(control.tf(num, den), T, method="zoh")
    found.append((list(ref.num[0][0]), list(ref.den[0][0])))
    # The planned route is exact where it can be: the numeric route and the
    # command agree with it closely. scipy's expm route loses digits when
    # G(z) is small against the state matrix's entries (0.01/s^4 at T = 0.01:
    # |G| ~ 1e-8, relative error 1.6e-7), so python-control gets a looser
    # bound, still far below what a wrong formula would give.
    for z in np.exp(1j * np.array([0.9, 1.7, 2.6])):
        fast_v, planned_v, cli_v, ref_v = [value_at(a, b, z) for a, b in found]
        scale = abs(planned_v)
        assert abs(fast_v - planned_v) <= 1e-9 * scale, (z, fast_v, planned_v)
        assert abs(cli_v - planned_v) <= 1e-9 * scale, (z, cli_v, planned_v)
        assert abs(ref_v - planned_v) <= 1e-5 * scale, (z, ref_v, planned_v)


alphabet = st.sampled_from(list("zsw^+-*/().0123456789 K,eExp") + ["exp(", "sqrt(", "z^-1", "\x00", "é"])


@settings(max_examples=300, deadline=None)
@given(st.lists(alphabet, max_size=30).map("".join))
def test_no_string_crashes(text):
    for f in (zplane.stability, zplane.tf, lambda t: zplane.stability(t, params=["K"])):
        try:
            f(text)
        except zplane.ZplaneError:
            pass


@settings(max_examples=150, deadline=None)
@given(st.lists(alphabet, max_size=20).map("".join), st.lists(alphabet, max_size=8).map("".join))
def test_no_string_crashes_the_other_entry_points(text, t):
    # Random text as a system, a period, a table's polynomial or a diagram:
    # a result or a ZplaneError, never a crash or another exception.
    calls = (
        lambda: zplane.c2d(text, t or "0.1"),
        lambda: zplane.c2d("1/(s + 1)", t),
        lambda: zplane.jury(text), lambda: zplane.raible(text), lambda: zplane.routh(text),
        lambda: zplane.stability_region(text, "K"),
        lambda: zplane.tf(text, dt=t or None),
        lambda: zplane.inverse_z(zplane.tf(text), 5),
        lambda: zplane.Diagram.parse(text).reduce(),
        lambda: zplane.Diagram.parse(f"period {t}\ninput U\nblock G U = {text}\noutput Y G").reduce(),
    )
    for f in calls:
        try:
            f()
        except zplane.ZplaneError:
            pass


finite_or_not = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**30, 10**30))


@settings(max_examples=100, deadline=None)
@given(finite_or_not, finite_or_not, st.lists(finite_or_not, min_size=1, max_size=3),
       st.one_of(st.integers(-5, 3000), st.integers(10**7, 10**30)))
def test_no_number_crashes(T, delay, omega, n):
    # NaN, infinities, huge and negative numbers as a period, a dead time,
    # Bode frequencies or a sample count.
    G = zplane.tf("1/(s + 1)")
    Gz = zplane.tf("0.5/(z - 0.5)", dt=1)
    calls = (
        lambda: zplane.c2d(G, T), lambda: zplane.c2d(G, 0.1, delay=delay),
        lambda: zplane.c2d(G, 0.1, method="tustin", prewarp=delay),
        lambda: zplane.bode(Gz, omega), lambda: zplane.bode(G, omega),
        lambda: zplane.step(Gz, n), lambda: zplane.inverse_z(Gz, n),
        lambda: zplane.tf("1/(z - 0.5)", dt=T),
    )
    for f in calls:
        try:
            f()
        except zplane.ZplaneError:
            pass


@settings(max_examples=100, deadline=None)
@given(st.lists(finite_or_not, min_size=1, max_size=6))
def test_no_coefficient_list_crashes(c):
    try:
        zplane.verdict(c)
        zplane.tf(c, [1.0, 0.5], dt=1)
    except zplane.ZplaneError:
        pass


def test_huge_degrees_are_refused_from_every_entry_point():
    # Degree 1001 (above the degree limit of 1000) as lists, text and c2d
    # input: a LimitError each, before any work.
    big = [1.0] + [0.0] * 1000 + [0.5]
    for f in (
        lambda: zplane.tf([1.0], big),
        lambda: zplane.tf([1.0], big, exact=False),
        lambda: zplane.tf(big, [1.0, 0.5], dt=1),
        lambda: zplane.c2d(zplane.tf("1/(s^1001 + 1)"), 0.1),
        lambda: zplane.verdict(big),
        lambda: zplane.jury(big),
    ):
        with pytest.raises(zplane.ZplaneError):
            f()


def test_huge_inputs_are_refused():
    with pytest.raises(zplane.LimitError):
        zplane.tf("1/(z^1001 - 0.5)")
    with pytest.raises(zplane.ZplaneError, match="work limit"):
        zplane.stability("(z - 0.5)^1001")  # the parser's expansion bound
    with pytest.raises(zplane.ZplaneError):
        zplane.step(zplane.tf("1/(z - 0.5)", dt=1), 10**9)
    # Exact samples of 0.5/(z - 0.5) are 0.5^k: k bits each, so 10^5 of
    # them hold about 5·10^9 bits, above the 2^28-bit limit.
    with pytest.raises(zplane.LimitError, match="bits"):
        zplane.inverse_z(zplane.tf("0.5/(z - 0.5)", dt=1), 10**5)
    # A dead time of 10^6 periods would be z^-1000000: the delay limit.
    with pytest.raises(zplane.LimitError, match="delay limit"):
        zplane.c2d(zplane.tf("1/(s + 1)"), 0.1, delay=1e5)
    with pytest.raises(zplane.ZplaneError, match=">= 0"):
        zplane.step(zplane.tf("1/(z - 0.5)", dt=1), -1)
