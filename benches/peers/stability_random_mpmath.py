"""Reference root counts for the random square-free integer polynomials of
the stability verdict tests and bench (crates/zplane-stability, the
stability_verdict group of benches/stability.rs).

Polynomial: sum a_k z^k, k = 0..n, a_k = (x mod 201) - 100 for successive
outputs x of splitmix64 seeded with `seed` (a_0 first; a zero a_0 or a_n is
replaced by 1). The roots are numpy's companion eigenvalues, refined by
Newton's method in mpmath at 60 digits, then certified there: with the
Weierstrass corrections W_i = p(z_i) / (a_n prod_{j != i} (z_i - z_j)), the
discs |z - z_i| <= n |W_i| contain the roots, each union of discs disjoint
from the others as many as it has discs (Gerschgorin on the Weierstrass
form); the script checks that no disc meets the unit circle, so the count
of roots outside is the number of discs outside. It also checks
square-freeness (gcd(p, p') = 1 by SymPy).

Usage: stability_random_mpmath.py n seed [n seed ...]
(default 300 18 1000 18). Prints n, seed, roots outside, whether
square-free, the smallest distance of a root to the circle, the largest
disc radius and the largest root modulus.
"""
import sys

import mpmath as mp
import numpy as np
import sympy as sp

MASK = (1 << 64) - 1


def splitmix(seed):
    s = seed
    while True:
        s = (s + 0x9E3779B97F4A7C15) & MASK
        z = s
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
        yield z ^ (z >> 31)


def coeffs(n, seed):
    g = splitmix(seed)
    a = [int(next(g) % 201) - 100 for _ in range(n + 1)]
    if a[0] == 0:
        a[0] = 1
    if a[n] == 0:
        a[n] = 1
    return a


def horner(a, z):
    s = mp.mpc(0)
    for c in reversed(a):
        s = s * z + c
    return s


def main():
    args = [int(x) for x in sys.argv[1:]] or [300, 18, 1000, 18]
    mp.mp.dps = 60
    for n, seed in zip(args[::2], args[1::2]):
        a = coeffs(n, seed)
        x = sp.symbols("x")
        p = sp.Poly(list(reversed(a)), x)
        sqfree = sp.gcd(p, p.diff(x)).degree() == 0
        da = [k * a[k] for k in range(1, n + 1)]
        zs = [mp.mpc(complex(r)) for r in np.roots(list(reversed(a)))]
        for _ in range(3):
            zs = [z - horner(a, z) / horner(da, z) for z in zs]
        radii = []
        for i, zi in enumerate(zs):
            prod = mp.mpf(1)
            for j, zj in enumerate(zs):
                if j != i:
                    prod *= abs(zi - zj)
            radii.append(n * abs(horner(a, zi)) / (abs(a[n]) * prod))
        outside = 0
        for z, r in zip(zs, radii):
            m = abs(z)
            assert m + r < 1 or m - r > 1, "a disc meets the circle"
            outside += m > 1
        gap = min(abs(abs(z) - 1) for z in zs)
        top = max(abs(z) for z in zs)
        print(n, seed, outside, "square-free" if sqfree else "NOT square-free",
              "gap", mp.nstr(gap, 5), "radius", mp.nstr(max(radii), 5),
              "largest modulus", mp.nstr(top, 5))


if __name__ == "__main__":
    main()
