"""Reference values for zplane-sym's root rows (crates/zplane-sym/tests/roots.rs).

Writes crates/zplane-sym/tests/data/root_rows_z64.json: the 64 roots of
z^64 - 2, 2^(1/64) exp(2 pi j k/64) for k = 0..63, computed at 60 digits by
mpmath from the closed form, each part correctly rounded to double
(mpmath's float() of an mpf rounds to nearest) written as the shortest
strings that read back to them, and prints the other
constants the test quotes.
"""
import json
import sys

from mpmath import mp, mpf, sqrt, cos, sin, pi, root

mp.dps = 60
r = root(mpf(2), 64)
rows = []
for k in range(64):
    t = 2 * pi * k / 64
    re, im = r * cos(t), r * sin(t)
    # cos(pi/2) and friends are exactly 0; mpmath leaves ~1e-60 there.
    re = mpf(0) if abs(re) < mpf(10) ** -50 else re
    im = mpf(0) if abs(im) < mpf(10) ** -50 else im
    # As repr strings: the test parses them with Rust's correctly rounded
    # str::parse (serde_json's own float parsing may be one ulp off).
    rows.append({"re": repr(float(re)), "im": repr(float(im))})
out = sys.argv[1] if len(sys.argv) > 1 else "crates/zplane-sym/tests/data/root_rows_z64.json"
with open(out, "w") as f:
    json.dump(rows, f, indent=0)

print("sqrt(2)      =", repr(float(sqrt(2))))
print("sqrt(3)/2    =", repr(float(sqrt(3) / 2)))
print("1 + sqrt(2)e-20 =", repr(float(1 + sqrt(2) * mpf(10) ** -20)))
print("cbrt(2) e^(2pi j/3) =", repr(float(root(2, 3) * cos(2 * pi / 3))), repr(float(root(2, 3) * sin(2 * pi / 3))))
print("(1 + sqrt(5))/2 =", repr(float((1 + sqrt(5)) / 2)))
