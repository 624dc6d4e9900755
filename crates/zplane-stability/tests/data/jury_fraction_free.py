"""Checks the fraction-free Jury recursion as a polynomial identity.

For P(z) = a_n z^n + ... + a_0 with *generic* (symbolic) coefficients, the
textbook step T(x)_k = x_0 x_k - x_m x_{m-k} is applied level by level, and
every level j >= 3 is divided by the first entry of level j - 2. The script
checks that each division is exact in Z[a_0, ..., a_n] (so it is exact for
every specialisation, in particular for polynomials in a parameter K) and
prints the total degree of the entries, 2j at level j (the textbook's
undivided levels have degree 2^j). Used by zplane-stability's symbolic Jury
path (src/symjury.rs); run: python3 jury_fraction_free.py 6 (needs sympy).
Output: every division exact, up to level n - 2 (the last level Jury's
criteria read): n = 4: level 3 degree 6 (one level past the criteria);
n = 5: levels 3, 4 of degrees 6, 8; n = 6: levels 3, 4, 5 of degrees 6, 8, 10
(the n = 6 run takes minutes).
"""
import sys

import sympy as sp


def main(n):
    a = sp.symbols("a0:%d" % (n + 1))

    def step(r):
        m = len(r) - 1
        return [sp.expand(r[0] * r[k] - r[m] * r[m - k]) for k in range(m)]

    rows = [list(a)]
    rows.append(step(rows[0]))
    rows.append(step(rows[1]))
    j = 3
    while len(rows[-1]) > 2:
        t = step(rows[-1])
        d = rows[j - 2][0]
        out = []
        for e in t:
            q, r = sp.div(e, d, *a)
            if r != 0:
                print("level", j, "not exact")
                return 1
            out.append(sp.expand(q))
        rows.append(out)
        print("level", j, "exact, degree", sp.Poly(out[0], *a).total_degree())
        j += 1
    return 0


if __name__ == "__main__":
    sys.exit(main(int(sys.argv[1]) if len(sys.argv) > 1 else 5))
