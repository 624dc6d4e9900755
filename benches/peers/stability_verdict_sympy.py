"""Peer for the stability_verdict group of benches/stability.rs: the verdict
of the same exact polynomials by SymPy, one run each.

Polynomials: prod (z - r_k), r_k = (-1)^k (k mod 7 + 1)/(k mod 5 + 9),
k = 0..n-1 (stable), and the same rule at n - 1 times z - (1 + 10^-30) (one
root just outside the circle). SymPy has no unit-circle count, so the roots
are found by Poly.nroots at 60 digits and their moduli compared with 1
(numeric: a root within the 60-digit error of the circle would be
misjudged; 10^-30 is well outside that error). Poly.count_roots counts the
real roots (exactly) for reference. Usage: stability_verdict_sympy.py
[degree ...] (default 100 1000).
"""
import sys
import time

import sympy as sp

z = sp.symbols("z")


def roots(n):
    out = []
    for k in range(n):
        s = 1 if k % 2 == 0 else -1
        out.append(sp.Rational(s * (k % 7 + 1), k % 5 + 9))
    return out


def poly(rs):
    p = sp.Poly(1, z, domain="QQ")
    for r in rs:
        p = p * sp.Poly(z - r, z, domain="QQ")
    return p


def verdict(p):
    rs = p.nroots(n=60, maxsteps=500)
    outside = sum(1 for r in rs if abs(r) > 1)
    return "stable" if outside == 0 else f"unstable ({outside} outside)"


def main():
    degrees = [int(a) for a in sys.argv[1:]] or [100, 1000]
    near = 1 + sp.Rational(1, 10**30)
    for n in degrees:
        for name, rs in [("inside", roots(n)), ("one_outside_by_1e-30", roots(n - 1) + [near])]:
            p = poly(rs)
            t = time.perf_counter()
            real = p.count_roots()
            t1 = time.perf_counter() - t
            t = time.perf_counter()
            try:
                v = verdict(p)
            except Exception as e:  # nroots may fail to converge at high degree
                v = f"nroots failed: {type(e).__name__}"
            t2 = time.perf_counter() - t
            print(f"{name} {n}: count_roots {real} real roots in {t1:.3f} s; nroots(60) {v} in {t2:.3f} s")


if __name__ == "__main__":
    main()
