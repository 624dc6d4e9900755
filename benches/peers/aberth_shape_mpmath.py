"""Reference shapes and roots for the shape tests of
crates/zplane-poly/tests/roots_hostile.rs (the `shape_` tests): tight
clusters next to the real axis, where a root finder's values meet their
error bound but say little about which roots are real.

Each polynomial's coefficients are built in doubles by the schoolbook
product below (the test builds them with the same product, in the same
order, so the binary values are the same; float(repr) reproduces them).
For each the script prints
  * the exact number of real roots of the polynomial with those binary
    coefficients, counted with multiplicity (SymPy: square-free
    decomposition of the exact rational values, then Sturm's theorem,
    Poly.count_roots), and whether it is square-free;
  * its roots by mpmath.polyroots at 60 digits, as pairs of doubles
    (hi, lo) per part, hi the nearest double and lo the nearest double to
    the rest, with each root's condition number
    kappa = sum |a_k| |r|^k / (|r| |p'(r)|), from which the test takes the
    finder's stated bound 8 eps kappa.

Run: python3 aberth_shape_mpmath.py  (needs mpmath, sympy)
"""
import mpmath as mp
import sympy as sp

mp.mp.dps = 60


def pmul(a, b):  # ascending, in doubles
    out = [0.0] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] += x * y
    return out


def prod(fs):
    out = [1.0]
    for f in fs:
        out = pmul(out, f)
    return out


def lin(x):  # z - x
    return [-x, 1.0]


def quad(x, b):  # (z - x)^2 + b^2
    return [x * x + b * b, -2.0 * x, 1.0]


def wilkinson_pert():
    w = prod([lin(float(j)) for j in range(1, 21)])
    w[19] -= 2.0 ** -23
    return w


CASES = {
    # (z + 0.7)^2 in doubles: 0.49 rounds down, two real roots 3e-9 apart.
    "double07": prod([lin(-0.7), lin(-0.7)]),
    # (z - 1)^3 + 1e-16 in doubles: the constant term -1 + 1e-16.
    "triple1": [-1.0 + 1e-16, 3.0, -3.0, 1.0],
    # the same times 1e-300 (each coefficient rounded once).
    "triple1e-300": [x * 1e-300 for x in [-1.0 + 1e-16, 3.0, -3.0, 1.0]],
    # (z - 1)(z - 1 - 1e-6)((z - 1)^2 + 1e-8) in doubles.
    "realpair": prod([lin(1.0), lin(1.0 + 1e-6), quad(1.0, 1e-4)]),
    # the same times 1e300.
    "realpair1e300": [x * 1e300 for x in prod([lin(1.0), lin(1.0 + 1e-6), quad(1.0, 1e-4)])],
    # ((z - 0.1)^2 + 1e-12)((z - 0.1001)^2 + 1e-12) in doubles: rounding
    # makes all four roots real.
    "twopairs01": prod([quad(0.1, 1e-6), quad(0.1 + 1e-4, 1e-6)]),
    # (z - 0.1)^3 in doubles: one real root and a pair.
    "cube01": prod([lin(0.1), lin(0.1), lin(0.1)]),
    # (z - 1)^7 + 1e-14 in doubles: one real root, three pairs.
    "seventh": [x for x in prod([lin(1.0)] * 7)],
    # prod (z - j/10), j = 1..20, in doubles: twenty real roots.
    "wilkinson10": prod([lin(j / 10) for j in range(1, 21)]),
    # Wilkinson's prod (z - j), j = 1..20, with 2^-23 taken from the z^19
    # coefficient: ten real roots and five pairs.
    "wilkinson_pert": wilkinson_pert(),
    # (z - 0.1)^2 in doubles: a pair 1.4e-9 off the axis.
    "square01": prod([lin(0.1), lin(0.1)]),
}
CASES["seventh"][0] += 1e-14


def real_count(c):
    z = sp.Symbol("z")
    p = sp.Poly(list(reversed([sp.Rational(*x.as_integer_ratio()) for x in c])), z)
    _, fs = p.sqf_list()
    return sum(f.count_roots() * m for f, m in fs), all(m == 1 for _, m in fs)


for name, c in CASES.items():
    coeffs = [mp.mpf(x) for x in c]
    roots = mp.polyroots(list(reversed(coeffs)), maxsteps=2000, extraprec=2000)
    roots = sorted(roots, key=lambda r: (-float(mp.re(r)), -float(mp.im(r))))
    nreal, sqfree = real_count(c)
    print(name, "real", nreal, "square-free", sqfree)
    print("   ", [repr(x) for x in c])
    for r in roots:
        hi = [float(mp.re(r)), float(mp.im(r))]
        lo = [float(mp.re(r) - hi[0]), float(mp.im(r) - hi[1])]
        s = sum(abs(a) * abs(r) ** k for k, a in enumerate(coeffs))
        d = sum(k * a * r ** (k - 1) for k, a in enumerate(coeffs) if k > 0)
        kappa = s / (abs(r) * abs(d)) if d != 0 else mp.inf
        print("    (%r, %r, %r, %r, %.3e)," % (hi[0], lo[0], hi[1], lo[1], float(kappa)))
