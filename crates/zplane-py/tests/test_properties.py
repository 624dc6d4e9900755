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


alphabet = st.sampled_from(list("zsw^+-*/().0123456789 K,eExp") + ["exp(", "sqrt(", "z^-1", "\x00", "é"])


@settings(max_examples=300, deadline=None)
@given(st.lists(alphabet, max_size=30).map("".join))
def test_no_string_crashes(text):
    for f in (zplane.stability, zplane.tf, lambda t: zplane.stability(t, params=["K"])):
        try:
            f(text)
        except zplane.ZplaneError:
            pass


@settings(max_examples=100, deadline=None)
@given(st.lists(st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**30, 10**30)), min_size=1, max_size=6))
def test_no_coefficient_list_crashes(c):
    try:
        zplane.verdict(c)
        zplane.tf(c, [1.0, 0.5], dt=1)
    except zplane.ZplaneError:
        pass


def test_huge_inputs_are_refused():
    with pytest.raises(zplane.LimitError):
        zplane.tf("1/(z^1001 - 0.5)")
    with pytest.raises(zplane.ZplaneError, match="work limit"):
        zplane.stability("(z - 0.5)^1001")  # the parser's expansion bound
    with pytest.raises(zplane.ZplaneError):
        zplane.step(zplane.tf("1/(z - 0.5)", dt=1), 10**9)
