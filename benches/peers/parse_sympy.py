"""SymPy's parse of the text that `benches/poly.rs` parses in `parse/exact_poly_kb/8`.

Usage: python3 benches/peers/parse_sympy.py [PATH]
PATH defaults to target/tmp/parse_8kb.txt, which `cargo bench --bench poly -- parse`
writes (terms `a/b z^k`, exact rationals). The text is read the way zplane reads
it: `^` is a power and a number written before a name multiplies it, so
`3/4z^2` is (3/4)·z^2. Prints the best of 5 runs of parse_expr + Poly, in ms,
and checks that the polynomial has the expected number of terms.
"""

import sys
import time

from sympy import Poly, Symbol
from sympy.parsing.sympy_parser import (
    implicit_multiplication,
    parse_expr,
    standard_transformations,
)

path = sys.argv[1] if len(sys.argv) > 1 else "target/tmp/parse_8kb.txt"
text = open(path).read()
src = text.replace("^", "**")
z = Symbol("z")
transformations = standard_transformations + (implicit_multiplication,)
best = float("inf")
for _ in range(5):
    t0 = time.perf_counter()
    p = Poly(parse_expr(src, local_dict={"z": z}, transformations=transformations), z, domain="QQ")
    best = min(best, time.perf_counter() - t0)
terms = text.count("+") + 1
assert len(p.terms()) == terms, (len(p.terms()), terms)
print(f"sympy parse_expr + Poly, {len(text)} bytes, {terms} terms: {best * 1e3:.2f} ms (best of 5)")
