"""Peer for benches/stability.rs: the same exact tables in plain SymPy
rationals, and the same one-parameter region with reduce_inequalities.

Polynomials: prod (z - r_k), r_k = (-1)^k (k mod 7 + 1)/(k mod 5 + 9),
k = 0..n-1 (the rule of benches/stability.rs). Prints the time per call and
the results to compare with the Rust side (verdicts, exact first elements).
Usage: stability_sympy.py [degree ...]  (default 10 20 40 100).
"""
import sys
import time

import sympy as sp

z, K = sp.symbols("z K")


def poly(n):
    p = sp.Poly(1, z)
    for k in range(n):
        s = 1 if k % 2 == 0 else -1
        r = sp.Rational(s * (k % 7 + 1), k % 5 + 9)
        p = p * sp.Poly(z - r, z)
    return [sp.Rational(c) for c in p.all_coeffs()]  # highest power first


def raible(desc):
    """Raible's array as the textbook builds it: first elements and alphas."""
    row = list(desc)
    if row[0] < 0:
        row = [-a for a in row]
    firsts, alphas = [row[0]], []
    while len(row) > 1:
        k = len(row) - 1
        if row[0] == 0:
            break
        a = row[k] / row[0]
        alphas.append(a)
        row = [row[i] - a * row[k - i] for i in range(k)]
        firsts.append(row[0])
    return firsts, alphas


def jury(asc):
    """Jury's levels with each row made primitive (a positive factor), as the
    Rust side computes them above degree 12."""
    rows = [list(asc)]
    while len(rows[-1]) > 1:
        l = rows[-1]
        m = len(l) - 1
        nxt = [l[0] * l[k] - l[m] * l[m - k] for k in range(m)]
        den = sp.ilcm(1, 1, *[x.q for x in nxt if x != 0])
        num = sp.igcd(0, 0, *[x.p for x in nxt if x != 0])
        f = sp.Rational(den, num) if num else 1
        rows.append([x * abs(f) for x in nxt])
    return rows


def region6():
    """The degree-6 polynomial in z and K of the region bench of
    benches/stability.rs: (z - 1/2)(z + 2/5)(z - 3/10)(z + 1/5)(z - 1/10)(z - 1)
    + K z (z + 1/2)(z - 1/4), expanded."""
    return sp.expand((z - sp.Rational(1, 2)) * (z + sp.Rational(2, 5)) * (z - sp.Rational(3, 10))
                     * (z + sp.Rational(1, 5)) * (z - sp.Rational(1, 10)) * (z - 1)
                     + K * z * (z + sp.Rational(1, 2)) * (z - sp.Rational(1, 4)))


def jury_conditions(expr, fraction_free=False):
    """Jury's conditions on a polynomial in z whose coefficients hold K, as
    SymPy inequalities: P(1) > 0, (-1)^n P(-1) > 0 and the end entries of
    the levels. With fraction_free, level j >= 3 is divided exactly by the
    first entry of level j - 2 (what zplane does for symbolic entries)."""
    asc = [sp.expand(c) for c in reversed(sp.Poly(expr, z).all_coeffs())]
    n = len(asc) - 1
    rows = [asc]
    while len(rows) < n - 1:
        l = rows[-1]
        m = len(l) - 1
        nxt = [sp.expand(l[0] * l[k] - l[m] * l[m - k]) for k in range(m)]
        j = len(rows)
        if fraction_free and j >= 3:
            d = rows[j - 2][0]
            nxt = [sp.quo(e, d, K) for e in nxt]
        rows.append(nxt)
    conds = [sp.expand(sum(asc)) > 0, sp.expand(sum(c * (-1) ** (n - k) for k, c in enumerate(asc))) > 0]
    for j, l in enumerate(rows):
        m = len(l) - 1
        e = l[m] ** 2 - l[0] ** 2 if j == 0 else l[0] ** 2 - l[m] ** 2
        conds.append(sp.expand(e) > 0)
    return conds


def bench(f, *args, reps=3):
    best = float("inf")
    for _ in range(reps):
        t = time.perf_counter()
        out = f(*args)
        best = min(best, time.perf_counter() - t)
    return best, out


def main():
    # Degrees from the command line (default 10 20 40 100; degree 100 takes minutes).
    degrees = [int(a) for a in sys.argv[1:]] or [10, 20, 40, 100]
    for n in degrees:
        desc = poly(n)
        t_r, (firsts, alphas) = bench(raible, desc)
        t_j, rows = bench(jury, list(reversed(desc)))
        outside = sum(1 for x in firsts[1:] if (x < 0) != (firsts[0] < 0))
        print(f"raible n={n}: {t_r * 1e3:.2f} ms   jury n={n}: {t_j * 1e3:.2f} ms   outside={outside}")
        if n == 10:
            print("  raible first elements n=10:", [str(x) for x in firsts])
        # What the Rust side prints for the same tables (examples or tests):
        # the multipliers and, for Jury, the first entries of the primitive levels.
        print(f"  raible alphas n={n}: first {alphas[0]}, last {alphas[-1]}")
        print(f"  jury first entries n={n}: level 1 {rows[1][0]}, level {n - 2} bits "
              f"{int(abs(rows[n - 2][0])).bit_length()}, level {n} {rows[n][0]}")
    # The degree-6 region of benches/stability.rs by Jury's conditions.
    expr = region6()
    for ff in [False, True]:
        t_c, conds = bench(lambda: jury_conditions(expr, ff), reps=1)
        t_s, region = bench(lambda: sp.reduce_inequalities(conds, K), reps=1)
        kind = "fraction-free" if ff else "textbook"
        print(f"region n=6 ({kind} conditions): conditions {t_c * 1e3:.1f} ms, "
              f"reduce_inequalities {t_s * 1e3:.1f} ms")
        print("  region:", region)


if __name__ == "__main__":
    main()
