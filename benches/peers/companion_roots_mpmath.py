"""Reference roots for crates/zplane-poly/tests/companion.rs.

Each polynomial's coefficients are the binary doubles the Rust test stores
(float(repr) below reproduces them exactly); its roots are computed by
mpmath.polyroots at 50 digits and printed as a pair of doubles (hi, lo)
with hi the nearest double and lo the nearest double to root - hi, so
that the test measures its error below one ulp.

Run: python3 companion_roots_mpmath.py  (needs mpmath)
"""
import mpmath as mp

mp.mp.dps = 50

CASES = {
    # The closed-loop denominator of zplane-diagram's issue-7 test, as the
    # diagram forms it in f64 (ascending coefficients).
    "loop5": [0.9296300000000001, -2.2253, -4.707000000000001, 4.58, 5.0, 1.0],
    # (s^2 + 0.6 s + 9.09)(s + 0.3)(s + 7) in f64, ascending: complex roots.
    "mixed4": None,
}


def pmul(a, b):  # ascending, in doubles as the test forms them
    out = [0.0] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] += x * y
    return out


CASES["mixed4"] = pmul(pmul([9.09, 0.6, 1.0], [0.3, 1.0]), [7.0, 1.0])

for name, c in CASES.items():
    roots = mp.polyroots([mp.mpf(x) for x in reversed(c)], maxsteps=400, extraprec=400)
    roots = sorted(roots, key=lambda r: (-float(mp.re(r)), -float(mp.im(r))))
    print(name, [repr(x) for x in c])
    for r in roots:
        hi = [float(mp.re(r)), float(mp.im(r))]
        lo = [float(mp.re(r) - hi[0]), float(mp.im(r) - hi[1])]
        print("    (%r, %r), (%r, %r)" % (hi[0], lo[0], hi[1], lo[1]))
