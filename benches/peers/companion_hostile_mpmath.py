"""Reference roots for crates/zplane-poly/tests/roots_hostile.rs.

Each polynomial's coefficients are the binary doubles the Rust test stores
(the test writes them as literals; float(repr) below reproduces them
exactly); its roots are computed by mpmath.polyroots at 60 digits and
printed as pairs of doubles (hi, lo), hi the nearest double to the root and
lo the nearest double to root - hi, so that a test can measure errors below
one ulp. For each root the script also prints its condition number
kappa = sum |a_k| |r|^k / (|r| |p'(r)|), from which the test takes its bound.

Run: python3 companion_hostile_mpmath.py  (needs mpmath)
"""
import mpmath as mp

mp.mp.dps = 60


def pmul(a, b):  # ascending, in doubles, in the order Poly's product sums
    out = [0.0] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] += x * y
    return out


CASES = {
    # (z - 1)^2 (z - 1 - 1e-8) and (z - 1)^3 (z - 1 - 1e-8), multiplied out
    # in doubles (ascending): rounded, so square-free, with a tight cluster.
    "cluster2": pmul(pmul([-1.0, 1.0], [-1.0, 1.0]), [-(1.0 + 1e-8), 1.0]),
    "cluster3": pmul(pmul(pmul([-1.0, 1.0], [-1.0, 1.0]), [-1.0, 1.0]), [-(1.0 + 1e-8), 1.0]),
    # (z - 0.1)^3 (z - 0.1 - 1e-8) in doubles: 0.1 is not binary, so the
    # stored polynomial is square-free, its roots a cluster of width ~1e-6.
    "cluster01": pmul(pmul(pmul([-0.1, 1.0], [-0.1, 1.0]), [-0.1, 1.0]), [-(0.1 + 1e-8), 1.0]),
    # (z - 1e-320)(z - 0.5) in doubles: 0.5 + 1e-320 rounds to 0.5, and the
    # constant term 5e-321 is subnormal (1012 units of 2^-1074).
    "underflow": [5e-321, -0.5, 1.0],
    # The loop denominator of companion.rs ("loop5") with every coefficient
    # times 1e300 and 1e-300 (each product rounded once, in doubles).
    "loop5e300": [x * 1e300 for x in [0.9296300000000001, -2.2253, -4.707000000000001, 4.58, 5.0, 1.0]],
    "loop5e-300": [x * 1e-300 for x in [0.9296300000000001, -2.2253, -4.707000000000001, 4.58, 5.0, 1.0]],
    # (z^2 + 0.6 z + 9.09)(z + 0.3) in doubles: the unscaled cubic whose
    # variable the test scales by 2^-330 and 2^330 (exactly).
    "cubic": pmul([9.09, 0.6, 1.0], [0.3, 1.0]),
}

for name, c in CASES.items():
    coeffs = [mp.mpf(x) for x in c]
    if len(c) == 3:
        # A quadratic in closed form, without cancellation: q = -(b + sign(b) sqrt(d))/2.
        a0, a1, a2 = coeffs
        q = -(a1 + mp.sign(a1) * mp.sqrt(a1 * a1 - 4 * a0 * a2)) / 2
        roots = [q / a2, a0 / q]
    else:
        roots = mp.polyroots(list(reversed(coeffs)), maxsteps=800, extraprec=800)
    roots = sorted(roots, key=lambda r: (-float(mp.re(r)), -float(mp.im(r))))
    print(name, [repr(x) for x in c])
    for r in roots:
        hi = [float(mp.re(r)), float(mp.im(r))]
        lo = [float(mp.re(r) - hi[0]), float(mp.im(r) - hi[1])]
        s = sum(abs(a) * abs(r) ** k for k, a in enumerate(coeffs))
        d = sum(k * a * r ** (k - 1) for k, a in enumerate(coeffs) if k > 0)
        kappa = s / (abs(r) * abs(d)) if d != 0 else mp.inf
        print("    (%r, %r, %r, %r), kappa %.3e" % (hi[0], lo[0], hi[1], lo[1], float(kappa)))
