"""Reference comparisons of real algebraic numbers for zplane-sym's tests.

Writes crates/zplane-sym/tests/data/algnum_pairs.json: 1,000 pairs of real
roots (a polynomial with integer coefficients, ascending, and the index of
the root among its distinct real roots, ascending), with the sign of their
difference computed from 60-digit roots (mpmath.polyroots). The polynomials
are products of one to three factors drawn from a small pool, so many pairs
are the same number given by different polynomials.

Usage: python3 benches/peers/algnum_pairs_mpmath.py > crates/zplane-sym/tests/data/algnum_pairs.json
"""
import json
import random
import sys

import mpmath

mpmath.mp.dps = 60
rng = random.Random(1224)


def mul(a, b):
    c = [0] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            c[i + j] += x * y
    return c


pool = [[-2, 0, 1], [-3, 0, 1], [-5, 0, 1], [-1, -1, 1], [-2, 0, 0, 1], [1, -3, 0, 1],
        [-20, 0, 1], [-8, 0, 1], [-1, 0, 2], [3, -7, 2], [-1, 2, 1], [5, 0, -4, 0, 1],
        [-7, 1, 3], [1, -4, 2], [-10, 0, 0, 0, 1], [-1, 1], [2, -3], [-6, 1, 1, 1]]


def real_roots(c):
    rs = mpmath.polyroots(list(reversed(c)), maxsteps=500, extraprec=400)
    out = []
    for r in rs:
        r = mpmath.mpc(r)
        if abs(r.imag) < mpmath.mpf(10) ** -40:
            x = r.real
            if not any(abs(x - y) < mpmath.mpf(10) ** -40 for y in out):
                out.append(x)
    return sorted(out)


polys = []
for _ in range(200):
    k = rng.randint(1, 3)
    c = [1]
    for _ in range(k):
        c = mul(c, rng.choice(pool))
    rr = real_roots(c)
    if rr:
        polys.append((c, rr))

pairs = []
while len(pairs) < 1000:
    (c1, r1), (c2, r2) = rng.choice(polys), rng.choice(polys)
    i1, i2 = rng.randrange(len(r1)), rng.randrange(len(r2))
    d = r1[i1] - r2[i2]
    cmp = 0 if abs(d) < mpmath.mpf(10) ** -50 else (1 if d > 0 else -1)
    pairs.append({"a": c1, "i": i1, "b": c2, "j": i2, "cmp": cmp,
                  "a_value": mpmath.nstr(r1[i1], 30)})
json.dump(pairs, sys.stdout)
