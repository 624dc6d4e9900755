"""Times SymPy (plain Python ground types) and python-flint on the inputs of
benches/sym.rs: univariate multiplication, gcd and cancellation over Q at
degrees 50 and 200, and cancellation of rational functions in 1-3 symbols.

Run: benches/peers/.venv/bin/python benches/peers/sym_sympy.py
Prints one line per case: name, seconds per call (best of repeats) per library.
"""
import os
import sys
import timeit
from fractions import Fraction

os.environ.setdefault("SYMPY_GROUND_TYPES", "python")
import sympy  # noqa: E402

try:
    import flint  # noqa: E402
except ImportError:  # python-flint did not install
    flint = None

MASK = (1 << 64) - 1


class Lcg:
    def __init__(self, seed):
        self.x = seed

    def draw(self):
        self.x = (self.x * 6364136223846793005 + 1442695040888963407) & MASK
        return self.x >> 33

    def coeff(self):
        n = self.draw() % 199 - 99
        d = 1 + self.draw() % 9
        return Fraction(n, d)


def univariate(rng, deg):
    return [rng.coeff() for _ in range(deg + 1)]  # ascending


def exponents(nvars, d):
    if nvars == 0:
        return [()]
    return [(e,) + rest for e in range(d + 1) for rest in exponents(nvars - 1, d - e)]


def dense(rng, nvars, d):
    return {es: rng.coeff() for es in exponents(nvars, d)}


def best(f, number):
    return min(timeit.repeat(f, number=number, repeat=5)) / number


K, T, A = sympy.symbols("K T a")
GENS = (K, T, A)


def sympy_uni(c):
    return sympy.Poly(list(reversed([sympy.Rational(x.numerator, x.denominator) for x in c])), K, domain="QQ")


def sympy_multi(d, k):
    terms = {es: sympy.Rational(c.numerator, c.denominator) for es, c in d.items()}
    return sympy.Poly.from_dict(terms, *GENS[:k], domain="QQ")


def flint_uni(c):
    return flint.fmpq_poly([flint.fmpq(x.numerator, x.denominator) for x in c])


def flint_multi(d, k):
    ctx = flint.fmpq_mpoly_ctx.get(tuple(str(g) for g in GENS[:k]), "lex")
    return ctx.from_dict({es: flint.fmpq(c.numerator, c.denominator) for es, c in d.items()})


def flint_cancel(p, q):
    g = p.gcd(q)
    return p / g, q / g


def main():
    print(f"sympy {sympy.__version__} ground types {sympy.polys.domains.GROUND_TYPES}; "
          f"python-flint {flint.__version__ if flint else 'absent'}")
    rows = []
    for n in (50, 200):
        rng = Lcg(n)
        a, b = univariate(rng, n), univariate(rng, n)
        rng = Lcg(n)
        h, f1, f2 = univariate(rng, n // 2), univariate(rng, n // 2), univariate(rng, n // 2)
        sa, sb = sympy_uni(a), sympy_uni(b)
        sh, sf1, sf2 = sympy_uni(h), sympy_uni(f1), sympy_uni(f2)
        sx, sy = sh * sf1, sh * sf2
        r = {"sympy": best(lambda: sa * sb, 3)}
        if flint:
            fa, fb = flint_uni(a), flint_uni(b)
            r["flint"] = best(lambda: fa * fb, 200)
        rows.append((f"univariate_mul/{n}", r))
        r = {"sympy": best(lambda: sx.gcd(sy), 1)}
        if flint:
            fx, fy = flint_uni(h) * flint_uni(f1), flint_uni(h) * flint_uni(f2)
            r["flint"] = best(lambda: fx.gcd(fy), 50)
        rows.append((f"univariate_gcd/{n}", r))
        r = {"sympy": best(lambda: sx.cancel(sy), 1)}
        if flint:
            r["flint"] = best(lambda: flint_cancel(fx, fy), 50)
        rows.append((f"univariate_cancel/{n}", r))
    for k, d in ((1, 4), (2, 3), (3, 2)):
        rng = Lcg(100 + k)
        p, q, h = dense(rng, k, d), dense(rng, k, d), dense(rng, k, d)
        sp, sq, sh = sympy_multi(p, k), sympy_multi(q, k), sympy_multi(h, k)
        num, den = sp * sh, sq * sh
        r = {"sympy": best(lambda: num.cancel(den), 3)}
        if flint:
            fnum = flint_multi(p, k) * flint_multi(h, k)
            fden = flint_multi(q, k) * flint_multi(h, k)
            r["flint"] = best(lambda: flint_cancel(fnum, fden), 200)
        rows.append((f"cancel/{k}", r))
    for name, r in rows:
        print(name, " ".join(f"{lib}={t:.3e}s" for lib, t in r.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
