"""Peers of benches/factor.rs: FLINT (python-flint `fmpz_poly.factor`) and
SymPy (`factor_list`; `roots` of the rational-root case) on the same
polynomials, read from crates/zplane-poly/tests/data/factor_sympy.json.
Prints the best of several runs per case, in milliseconds.

Usage: python3 benches/peers/factor_peers.py [--degree-1000]

--degree-1000 times one FLINT factorization of the degree-1000 product of
benches/factor.rs (125 random factors of degree 8 from the same LCG; SymPy
is not run on it: it does not finish in minutes).
(SymPy uses python-flint for its ground types when it is installed; set
SYMPY_GROUND_TYPES=python for SymPy's own arithmetic.)
"""
import json
import os
import sys
import time

import flint
from sympy import Poly, Rational, factor_list, symbols

x = symbols("x")
here = os.path.dirname(os.path.abspath(__file__))
data = json.load(open(os.path.join(here, "..", "..", "crates", "zplane-poly", "tests", "data", "factor_sympy.json")))


def best(f, runs):
    t = float("inf")
    for _ in range(runs):
        s = time.perf_counter()
        f()
        t = min(t, time.perf_counter() - s)
    return t * 1e3


def cases():
    for label, i in [("product20", 37), ("product50", 98), ("product100", 199)]:
        p = flint.fmpz_poly([1])
        for g in data["products"][i]["generators"]:
            p *= flint.fmpz_poly(g)
        yield label, p
    for label, i in [("swinnerton_dyer_S3", 2), ("swinnerton_dyer_S4", 3)]:
        yield label, flint.fmpz_poly(data["swinnerton_dyer"][i]["poly"])


def lcg_factors(n=125, deg=8, seed=20261225):
    """The factors of benches/factor.rs's lcg_factors, ascending coefficients."""
    s = seed
    out = []

    def nxt():
        nonlocal s
        s = (s * 6364136223846793005 + 1442695040888963407) % (1 << 64)
        return s >> 33

    for _ in range(n):
        c = [nxt() % 11 - 5 for _ in range(deg)]
        c.append(1 + nxt() % 5)
        out.append(c)
    return out


if "--degree-1000" in sys.argv:
    p = flint.fmpz_poly([1])
    for c in lcg_factors():
        p *= flint.fmpz_poly(c)
    s = time.perf_counter()
    f = p.factor()
    t = (time.perf_counter() - s) * 1e3
    print(f"{'product1000':22s} degree {p.degree():4d}  flint {t:9.1f} ms  ({len(f[1])} factors)")
    sys.exit(0)

print("ground types:", os.environ.get("SYMPY_GROUND_TYPES", "default"))
for label, p in cases():
    e = Poly([int(c) for c in reversed(p.coeffs())], x)
    tf = best(lambda: p.factor(), 20)
    ts = best(lambda: factor_list(e), 3)
    print(f"{label:22s} degree {p.degree():3d}  flint {tf:9.3f} ms  sympy {ts:9.3f} ms")
prod = Poly(1, x)
for k in range(1, 101):
    prod *= Poly(x - Rational(k, 7), x)
print(f"{'rational100 roots':22s} degree 100  sympy {best(lambda: prod.all_roots(), 1):9.3f} ms")
