"""The root locus of the characteristic polynomial z^2 + (K - 1.6)z + 0.6
(issue 17), independently of zplane: with SymPy, K(z) = -P0(z)/P1(z) for
P = P0 + K P1, its critical points (dK/dz = 0), the gains there, and the
gain where a root crosses the unit circle (z = -1, z = 1, or a complex pair
of modulus 1: product of the roots 1).

Run: python3 benches/peers/rlocus_param_sympy.py
"""
from sympy import Rational, diff, nsimplify, radsimp, simplify, solve, symbols

z, K = symbols("z K")
P = z**2 + (K - Rational(8, 5)) * z + Rational(3, 5)
P1 = diff(P, K)
P0 = simplify(P - K * P1)
k_of_z = -P0 / P1
for b in solve(diff(k_of_z, z), z):
    print("break point", b, "gain", radsimp(simplify(k_of_z.subs(z, b))))
for c in (-1, 1):
    print("crossing z =", c, "gain", solve(P.subs(z, c), K))
# A complex pair on the circle needs the product of the roots 3/5 = 1: never.
print("product of roots", P.subs(z, 0))
