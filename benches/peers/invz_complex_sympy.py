#!/usr/bin/env python3
"""Reference samples for the symbolic inverse Z-transform of complex pole
pairs (crates/zplane-tf/src/analysis/invz_sym.rs, `SymOscillation`).

For each Y(z) with parameters, at random parameter values for which the
quadratic factors have complex roots, the script writes the first 50 samples
y(0..49) of the series of Y(z) in z^-1, by long division done by SymPy
(exactly over Q when the coefficients are rational at the point, else in
mpmath at 40 digits when they hold exp/sin/cos of the parameters). zplane's
closed form y(k) = rho^k (A(k) cos k theta + B(k) sin k theta) + ... is
evaluated by the test (crates/zplane-tf/tests/invz_complex_sympy.rs) at the
same point: exactly (SymInverseZ::eval_q) where the samples are exact, and in
floating point from the printed form (SymInverseZ::eval_f64) always.

Run: python3 benches/peers/invz_complex_sympy.py > benches/peers/data/invz_complex_sympy.json
"""

import json
import random

import mpmath
import sympy as sp

z = sp.symbols("z")
a, b, w, T = sp.symbols("a b w T")
N = 50
mpmath.mp.dps = 40

# (zplane text, params, SymPy Y(z), parameter ranges (lo, hi) for complex poles)
CASES = [
    ("z/(z^2 + a^2)", ["a"], z / (z**2 + a**2), {a: (1, 3)}),
    ("(z^2 + 3z)/(z^2 + a^2)", ["a"], (z**2 + 3 * z) / (z**2 + a**2), {a: (-2, 2)}),
    ("z/(z^2 + z + a)", ["a"], z / (z**2 + z + a), {a: (1, 3)}),
    ("z(z + a)/(z^2 - a z + 2)", ["a"], z * (z + a) / (z**2 - a * z + 2), {a: (-2, 2)}),
    ("(z^2 + 2)/((z - 1)(z^2 - z + a))", ["a"], (z**2 + 2) / ((z - 1) * (z**2 - z + a)),
     {a: (1, 3)}),
    ("z/(z^2 + a^2)^2", ["a"], z / (z**2 + a**2) ** 2, {a: (1, 2)}),
    ("z^2/((z^2 + z + a)^2 (z - b))", ["a", "b"], z**2 / ((z**2 + z + a) ** 2 * (z - b)),
     {a: (1, 2), b: (-1, 1)}),
    ("z/(z^2 - z + 0.5)", [], z / (z**2 - z + sp.Rational(1, 2)), {}),
    ("z(z + 1)/(z^2 + z + 1)", [], z * (z + 1) / (z**2 + z + 1), {}),
    ("(3z + 1)/(z^2 - 1.5z + 0.75)", [], (3 * z + 1) / (z**2 - sp.Rational(3, 2) * z
                                                        + sp.Rational(3, 4)), {}),
    ("z/(z^2 + a)", ["a"], z / (z**2 + a), {a: (1, 3)}),
    ("z sin(w T)/(z^2 - 2 z cos(w T) + 1)", ["w", "T"],
     z * sp.sin(w * T) / (z**2 - 2 * z * sp.cos(w * T) + 1), {w: (1, 5), T: (0.05, 0.5)}),
    ("z(z - cos(w T))/(z^2 - 2 z cos(w T) + 1)", ["w", "T"],
     z * (z - sp.cos(w * T)) / (z**2 - 2 * z * sp.cos(w * T) + 1), {w: (1, 5), T: (0.05, 0.5)}),
    ("z exp(-a T) sin(w T)/(z^2 - 2 exp(-a T) cos(w T) z + exp(-2 a T))", ["a", "w", "T"],
     z * sp.exp(-a * T) * sp.sin(w * T)
     / (z**2 - 2 * sp.exp(-a * T) * sp.cos(w * T) * z + sp.exp(-2 * a * T)),
     {a: (0.5, 3), w: (1, 5), T: (0.05, 0.5)}),
    ("z(z - exp(-a T) cos(w T))/(z^2 - 2 exp(-a T) cos(w T) z + exp(-2 a T))", ["a", "w", "T"],
     z * (z - sp.exp(-a * T) * sp.cos(w * T))
     / (z**2 - 2 * sp.exp(-a * T) * sp.cos(w * T) * z + sp.exp(-2 * a * T)),
     {a: (0.5, 3), w: (1, 5), T: (0.05, 0.5)}),
    ("z^2/((z - 1)(z^2 + exp(-2 a T)))", ["a", "T"],
     z**2 / ((z - 1) * (z**2 + sp.exp(-2 * a * T))), {a: (0.5, 3), T: (0.05, 0.5)}),
]


def rand_in(rng, lo, hi):
    """A random rational in (lo, hi) with a small denominator."""
    d = rng.randint(2, 9)
    lo_n, hi_n = int(sp.ceiling(sp.Rational(lo) * d)), int(sp.floor(sp.Rational(hi) * d))
    n = rng.randint(lo_n + 1, hi_n - 1) if hi_n - lo_n > 1 else lo_n
    if n == 0:
        n = 1
    return sp.Rational(n, d)


def long_division(y, exact):
    """The first N coefficients of y(z) in z^-1 (y proper)."""
    num, den = sp.fraction(sp.together(y))
    pn, pd = sp.Poly(sp.expand(num), z), sp.Poly(sp.expand(den), z)
    dd = pd.degree()
    an = [pn.coeff_monomial(z**i) for i in range(dd + 1)]
    ad = [pd.coeff_monomial(z**i) for i in range(dd + 1)]
    if not exact:
        an = [mpmath.mpf(sp.N(c, 45)) for c in an]
        ad = [mpmath.mpf(sp.N(c, 45)) for c in ad]
    out = []
    for k in range(N):
        s = an[dd - k] if k <= dd else 0
        for i in range(1, min(k, dd) + 1):
            s -= ad[dd - i] * out[k - i]
        out.append(s / ad[dd])
    if exact:
        return [str(sp.Rational(v)) for v in out]
    return [mpmath.nstr(v, 25) for v in out]


def main():
    rng = random.Random(20261225)
    cases = []
    for text, params, y, ranges in CASES:
        points = []
        for _ in range(2):
            vals = {s: rand_in(rng, lo, hi) for s, (lo, hi) in ranges.items()}
            yv = y.subs(vals)
            exact = not yv.has(sp.exp, sp.sin, sp.cos)
            points.append({
                "values": {str(s): str(v) for s, v in vals.items()},
                "exact": exact,
                "samples": long_division(yv, exact),
            })
        cases.append({"y": text, "params": params, "points": points})
    print(json.dumps({"generator": "benches/peers/invz_complex_sympy.py", "sympy": sp.__version__,
                      "cases": cases}, indent=1))


if __name__ == "__main__":
    main()
