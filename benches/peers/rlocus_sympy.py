"""The SymPy set-up shared by the root-locus peers (rlocus_exact_sympy.py,
rlocus_crossings_sympy.py): the symbols, 50-digit mpmath, and the gains at
which a locus meets the unit circle.

For L = N/D the locus 1 + K L = 0 meets the unit circle at gains K where
P_K(z) = D(z) + K N(z) and its reciprocal z^n P_K(1/z) share a root: the
roots of their resultant in z. Not a script: the peers import it.
"""
import sympy as sp
from mpmath import mp

mp.dps = 50
z, K = sp.symbols("z K")


def closed_loop(N, D):
    """P_K(z) = D(z) + K N(z), expanded."""
    return sp.expand(D + K * N)


def candidate_gains(N, D):
    """The positive real roots k of the resultant in z of P_K and its
    reciprocal, each with the irreducible factor f(K) of the resultant it is
    a root of: the gains where P_K may have a root of modulus 1 (the caller
    checks that it does; a pair z, 1/z off the circle also makes the
    resultant vanish)."""
    n = max(sp.degree(N, z), sp.degree(D, z))
    P = closed_loop(N, D)
    R = sp.expand(z**n * P.subs(z, 1 / z))
    for f, _ in sp.factor_list(sp.resultant(P, R, z), K)[1]:
        if sp.degree(f, K) == 0:
            continue
        for k in sp.Poly(f, K).real_roots():
            if sp.N(k, 50) > 0:
                yield f, k
