#!/usr/bin/env python3
"""Reference values for the order-100 exact c2d regression test
(crates/zplane-tf/tests/c2d_high_order.rs): the zero-order-hold equivalent
of G(s) = 1/(s + 1)^n at T = 1/10, evaluated at points z0 outside the pole,
from the sampled step response alone (no residues, no Eulerian numbers):

    y(t) = 1 - e^{-t} sum_{k<n} t^k / k!      (the step response of 1/(s+1)^n)
    G(z) = sum_{l>=1} (y(lT) - y((l-1)T)) z^{-l}  (zoh: (1 - z^-1) Z{G(s)/s})

summed in 200-digit arithmetic (the alternating sums at z0 < 0 cancel some 80 digits) (mpmath) until the terms are below 1e-70.
Run: python3 benches/peers/c2d_order100_mpmath.py
"""

import mpmath as mp

mp.mp.dps = 200


def step(n, t):
    # y(t) = 1 - Q(n, t) = P(n, t), the regularized lower incomplete gamma
    # function, evaluated as such (1 - Q cancels: y(0.1) is 1e-258 at n = 100).
    return mp.gammainc(n, 0, t, regularized=True)


def g_at(n, T, z0):
    total = mp.mpf(0)
    prev = step(n, 0)
    l = 1
    small = 0
    while True:
        y = step(n, l * T)
        term = (y - prev) * mp.power(z0, -l)
        total += term
        prev = y
        if abs(term) < mp.mpf(10) ** -70 and l > 10 * n / T:
            small += 1
            if small > 50:
                break
        l += 1
    return total


if __name__ == "__main__":
    T = mp.mpf(1) / 10
    for n in (40,):
        for z0 in (mp.mpf(2), mp.mpf(-3) / 2, mp.mpf(11) / 10):
            print(n, mp.nstr(z0, 5), mp.nstr(g_at(n, T, z0), 25))
