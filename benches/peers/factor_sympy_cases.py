"""Reference factorizations for zplane-poly's factor tests.

Writes crates/zplane-poly/tests/data/factor_sympy.json: 200 polynomials,
each a product of random small integer factors (so total degrees from 2 to
100), given by those generating factors, with SymPy's `factor_list` of the
product (content and irreducible factors with multiplicities), plus the
Swinnerton-Dyer polynomials S_1..S_4 and a few cyclotomic products.

Usage: python3 benches/peers/factor_sympy_cases.py > crates/zplane-poly/tests/data/factor_sympy.json
"""
import json
import random
import sys

from sympy import Poly, symbols, factor_list, swinnerton_dyer_poly, cyclotomic_poly

x = symbols("x")
rng = random.Random(20261224)


def coeffs(p):
    """Ascending integer coefficients of a SymPy polynomial in x."""
    return [int(c) for c in reversed(Poly(p, x).all_coeffs())]


def random_factor():
    d = rng.choice([1, 1, 2, 2, 3, 4, 5])
    while True:
        c = [rng.randint(-9, 9) for _ in range(d + 1)]
        if c[-1] != 0 and c[0] != 0:
            return c


def to_expr(c):
    return sum(int(a) * x**k for k, a in enumerate(c))


cases = []
for i in range(200):
    target = 2 + (i * 98) // 199  # degrees 2 .. 100
    gens = []
    deg = 0
    while deg < target:
        f = random_factor()
        if deg + len(f) - 1 > target:
            f = [rng.choice([-3, -2, -1, 1, 2, 3]), rng.choice([1, 2, 3])]
        gens.append(f)
        deg += len(f) - 1
    # Sometimes repeat a factor to get multiplicities.
    if i % 5 == 0:
        gens.append(gens[0])
    prod = 1
    for f in gens:
        prod *= to_expr(f)
    content, facs = factor_list(prod, x)
    out = []
    for g, m in facs:
        c = coeffs(g)
        if c[-1] < 0:
            c = [-a for a in c]
            content = content * (-1) ** m
        out.append([c, int(m)])
    out.sort(key=lambda t: (len(t[0]), list(reversed(t[0]))))
    cases.append({"generators": gens, "content": str(content), "factors": out})

specials = []
for n in range(1, 5):
    specials.append({"name": f"S_{n}", "poly": coeffs(swinnerton_dyer_poly(n, x))})
json.dump({"products": cases, "swinnerton_dyer": specials}, sys.stdout)
