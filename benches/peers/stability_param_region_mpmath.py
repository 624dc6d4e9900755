"""Stability interval in K of z^n + K z^3 + 0.5 z + 0.1 (n = 12, 30), by
root scan: the largest root modulus rho(K) (mpmath polyroots at 50 digits)
is below 1 exactly on the interval; its ends are where rho(K) = 1, found
by bisection on K from a coarse scan. Used by crates/zplane-cli/tests/hostile.rs
(symbolic_routh_answers_where_the_rows_used_to_explode)."""
import mpmath as mp

mp.mp.dps = 50


def rho(n, k):
    c = [0] * (n + 1)
    c[0] = 1  # descending: z^n first
    c[n - 3] += k
    c[n - 1] += mp.mpf("0.5")
    c[n] += mp.mpf("0.1")
    return max(abs(r) for r in mp.polyroots(c, maxsteps=400, extraprec=400))


def edge(n, a, b):
    # rho(a) < 1 <= rho(b) or the reverse; bisect to 1e-12.
    fa = rho(n, a) < 1
    for _ in range(45):
        m = (a + b) / 2
        if (rho(n, m) < 1) == fa:
            a = m
        else:
            b = m
    return (a + b) / 2


for n in (12, 30):
    ks = [mp.mpf(i) / 100 for i in range(-100, 101)]
    inside = [k for k in ks if rho(n, k) < 1]
    lo, hi = min(inside), max(inside)
    print(n, mp.nstr(edge(n, lo - mp.mpf("0.01"), lo), 12), mp.nstr(edge(n, hi, hi + mp.mpf("0.01")), 12))
