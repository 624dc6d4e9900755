"""Exact unit-circle crossing points of root loci, for the tests of zplane-tf's
rlocus module (crossing points as complex algebraic numbers).

For L = N/D the locus 1 + K L = 0 meets the unit circle at the gains K where
P_K(z) = D(z) + K N(z) and its reciprocal z^n P_K(1/z) share a root (the roots
of their resultant in z, from rlocus_sympy.py). At each positive such K
the roots of P_K of modulus 1 (checked at 50 digits) are the crossing points;
SymPy's minimal_polynomial names each (it works over Q(K) by the algebraic K
itself), and its value is printed to 30 digits.
"""
import sympy as sp

from rlocus_sympy import K, candidate_gains, closed_loop, z

x = sp.symbols("x")


def crossings(N, D):
    P = closed_loop(N, D)
    out = []
    for _, k in candidate_gains(N, D):
        pk = sp.Poly(sp.expand(P.subs(K, k)), z)
        for fz, _ in sp.factor_list(pk.as_expr(), z, extension=None)[1] if k.is_rational else [(pk.as_expr(), 1)]:
            for r in sp.Poly(fz, z).nroots(n=50):
                if abs(abs(r) - 1) < 1e-40:
                    out.append((k, r))
    return out


def name(k, r):
    # The minimal polynomial of the crossing point: a factor of the norm of
    # P_K over Q(K), i.e. of the resultant in K of P_K(z) and K's minimal
    # polynomial; the factor vanishing at r.
    mk = sp.minimal_polynomial(k, K)
    norm = sp.resultant(sp.expand(P_glob.subs(z, x)), mk, K) if not k.is_rational else sp.expand(P_glob.subs({K: k, z: x}))
    best = None
    for f, _ in sp.factor_list(norm, x)[1]:
        v = abs(sp.N(f.subs(x, r), 40))
        if best is None or v < best[0]:
            best = (v, sp.Poly(f, x).monic())
    return best[1]


SYSTEMS = [
    ("1/((z - 1)(z - 1/2))", sp.Integer(1), (z - 1) * (z - sp.Rational(1, 2))),
    ("1/(z(z - 1/2)(z - 4/5)(z + 3/10))", sp.Integer(1),
     z * (z - sp.Rational(1, 2)) * (z - sp.Rational(4, 5)) * (z + sp.Rational(3, 10))),
    ("(z + 1/2)/((z - 1)(z - 2/5)(z + 1/5))", z + sp.Rational(1, 2),
     (z - 1) * (z - sp.Rational(2, 5)) * (z + sp.Rational(1, 5))),
]

for text, N, D in SYSTEMS:
    N, D = sp.expand(N), sp.expand(D)
    P_glob = closed_loop(N, D)
    print(text)
    for k, r in crossings(N, D):
        m = name(k, r)
        print(f"  K = {sp.nsimplify(k) if k.is_rational else sp.Poly(sp.minimal_polynomial(k, K), K).as_expr()} "
              f"≈ {sp.N(k, 30)}")
        print(f"    z = {sp.N(sp.re(r), 30)} {'+' if sp.im(r) >= 0 else '-'} {abs(sp.N(sp.im(r), 30))}j")
        print(f"    minimal polynomial: {sp.Poly(m, x).as_expr()}")
