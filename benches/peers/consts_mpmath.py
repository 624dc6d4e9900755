"""Reference values for zplane-sym's certified constants (crates/zplane-sym/src/real.rs
tests) and the exp(-1) region tests: 40-digit mpmath values, printed as Rust-ready lines.

Run: python3 benches/peers/consts_mpmath.py
"""
from mpmath import mp, mpf, exp, sin, cos, log, sqrt, e

mp.dps = 50
cases = [
    ("exp(-1)", exp(-1)),
    ("exp(1)", exp(1)),
    ("exp(-0.1)", exp(mpf(-1) / 10)),
    ("exp(37/3)", exp(mpf(37) / 3)),
    ("exp(-700)", exp(-700)),
    ("sin(1/2)", sin(mpf(1) / 2)),
    ("cos(1/2)", cos(mpf(1) / 2)),
    ("sin(3)", sin(3)),
    ("cos(100)", cos(100)),
    ("sin(355)", sin(355)),
    ("ln(2)", log(2)),
    ("ln(0.001)", log(mpf(1) / 1000)),
    ("sqrt(2)", sqrt(2)),
    ("sqrt(7/3)", sqrt(mpf(7) / 3)),
    ("exp(exp(-1))", exp(exp(-1))),
    ("(1 - exp(-1))/(1 - 2exp(-1))", (1 - exp(-1)) / (1 - 2 * exp(-1))),
    ("2*(1 + exp(-1))/(1 - exp(-1))", 2 * (1 + exp(-1)) / (1 - exp(-1))),
]
for text, v in cases:
    print(f'("{text}", "{mp.nstr(v, 40)}", {float(v)!r}),')

# G(z) of 1/(s(s+1)) behind a hold, T = 1 (exact):
# (e^-1 z + 1 - 2e^-1) / ((z - 1)(z - e^-1)); its unit-step response by the
# difference equation and |G(e^{j 0.5})|, arg G(e^{j 0.5}) in degrees.
from mpmath import mpc, fabs, arg, pi
a = exp(-1)
b0, b1 = 1 - 2 * a, a
y = [mpf(0)] * 8
u = [mpf(1)] * 8
for k in range(8):
    y[k] = ((1 + a) * (y[k - 1] if k >= 1 else 0) - a * (y[k - 2] if k >= 2 else 0)
            + b1 * (u[k - 1] if k >= 1 else 0) + b0 * (u[k - 2] if k >= 2 else 0))
print("step", [float(v) for v in y])
zz = exp(mpc(0, 0.5))
g = (a * zz + 1 - 2 * a) / ((zz - 1) * (zz - a))
print("bode 0.5", float(fabs(g)), float(arg(g) * 180 / pi))

# Regions over two exponentials without a small common generator and over
# sqrt constants (crates/zplane-sym/src/constregion.rs, sqrtregion.rs and the
# stability tests), 60 digits.
mp.dps = 70
e1, e2 = exp(mpf("-0.1234")), exp(mpf("-0.5678"))
print("E1_PLUS_E2", mp.nstr(e1 + e2, 60))
print("TWO_OVER_E1", mp.nstr(2 / e1, 60))
print("SQRT_E1_E2", mp.nstr(sqrt(e1 * e2), 60))
# z^2 + (K - exp(-0.1234) - exp(-0.5678))z + 0.1: Jury P(1) > 0, P(-1) > 0, |0.1| < 1:
# e1 + e2 - 1.1 < K < e1 + e2 + 1.1.
print("JURY_TWO_EXP", mp.nstr(e1 + e2 - mpf("1.1"), 60), mp.nstr(e1 + e2 + mpf("1.1"), 60))
# z^2 + (K - 1.4)z + sqrt(2)/4: P(1) = K - 0.4 + sqrt(2)/4 > 0, P(-1) = 2.4 - K + sqrt(2)/4 > 0,
# |sqrt(2)/4| < 1: 0.4 - sqrt(2)/4 < K < 2.4 + sqrt(2)/4.
s2 = sqrt(2)
print("JURY_SQRT2", mp.nstr(mpf("0.4") - s2 / 4, 60), mp.nstr(mpf("2.4") + s2 / 4, 60))
