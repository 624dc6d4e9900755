"""Exact root-locus gains for the tests of zplane-tf's rlocus module.

For L = N/D, the locus 1 + K L = 0 meets the unit circle at gains K where
P_K(z) = D(z) + K N(z) and its reciprocal z^n P_K(1/z) share a root; those K
are roots of the resultant in z. Each positive real root is kept when P_K
then has a root of modulus 1 (checked at 50 digits). Break points: roots of
B = N'D - ND', gain K = -D/N there, its minimal polynomial by SymPy.
Prints, for each system, the minimal polynomial and value of every gain.

The resultant and the 50-digit set-up are in rlocus_sympy.py.
"""
import sympy as sp

from rlocus_sympy import K, candidate_gains, closed_loop, z


def crossing_gains(N, D):
    P = closed_loop(N, D)
    out = []
    for f, r in candidate_gains(N, D):
        roots = sp.Poly(P.subs(K, r), z).nroots(n=40)
        if any(abs(abs(x) - 1) < 1e-30 for x in roots):
            out.append((sp.Poly(f, K).as_expr(), sp.N(r, 50)))
    return sorted(set(out), key=lambda t: t[1])


def break_gains(N, D):
    B = sp.expand(sp.diff(N, z) * D - N * sp.diff(D, z))
    out = []
    for r in sp.Poly(B, z).real_roots():
        k = sp.nsimplify(-D.subs(z, r) / N.subs(z, r)) if r.is_rational else -D.subs(z, r) / N.subs(z, r)
        mp_ = sp.minimal_polynomial(k, K)
        out.append((sp.N(r, 30), mp_, sp.N(k, 30)))
    return out


for name, N, D in [
    ("cubic", z + sp.Rational(1, 2), (z - 1) * (z - sp.Rational(2, 5)) * (z + sp.Rational(1, 5))),
    ("quartic", sp.Integer(1), z * (z - sp.Rational(1, 2)) * (z - sp.Rational(4, 5)) * (z + sp.Rational(3, 10))),
]:
    print(name)
    for f, v in crossing_gains(N, sp.expand(D)):
        print("  crossing", f, v)
    for r, f, v in break_gains(N, sp.expand(D)):
        print("  break", r, f, v)
