#!/usr/bin/env python3
"""Peer timings for the analysis bench (benches/analysis.rs).

The same systems as the bench, T = 1:
- degree 10: poles r_k e^{+-j th_k}, r_k = 0.5 + 0.08 k, th_k = 0.5 k, zeros
  0.8 e^{+-j(0.3 + 0.5 k)}, k = 1..5, gain making G(1) = 1;
- order 4: poles 0.9 e^{+-j 0.2}, 0.7 e^{+-j 0.5}, zeros -0.5, 0.3, G(1) = 1.
Frequency response on scipy's freqz grid w_k = k pi / n, k = 0..n-1:
scipy.signal.freqz(b, a, n) and numpy's polynomial ratio
np.polyval(b, z) / np.polyval(a, z), z = exp(1j w). Step response:
scipy.signal.lfilter(b, a, ones(n)) and control.forced_response on the
discrete tf. Printed: best time per call of 5 timed runs, in ms.
Run: benches/peers/.venv/bin/python benches/peers/analysis_bench_peers.py
"""

import time
import warnings

import numpy as np
import scipy.signal as sig
import control

warnings.filterwarnings("ignore")


def pairs(roots):
    p = np.array([1.0])
    for r, th in roots:
        p = np.polymul(p, [1.0, -2.0 * r * np.cos(th), r * r])
    return p


def normalised(num, den):
    k = np.polyval(den, 1.0) / np.polyval(num, 1.0)
    return num * k, den


def degree10():
    den = [(0.5 + 0.08 * k, 0.5 * k) for k in range(1, 6)]
    num = [(0.8, 0.3 + 0.5 * k) for k in range(1, 6)]
    return normalised(pairs(num), pairs(den))


def order4():
    num = np.polymul([1.0, 0.5], [1.0, -0.3])
    return normalised(num, pairs([(0.9, 0.2), (0.7, 0.5)]))


def best(f, reps, runs=5):
    out = []
    for _ in range(runs):
        t0 = time.perf_counter()
        for _ in range(reps):
            f()
        out.append((time.perf_counter() - t0) / reps)
    return min(out) * 1e3


b, a = degree10()
for n in [1_000, 100_000, 1_000_000]:
    reps = max(1, 100_000 // n)
    w = np.arange(n) * (np.pi / n)

    def ratio():
        z = np.exp(1j * w)
        return np.polyval(b, z) / np.polyval(a, z)

    tf_ = best(lambda: sig.freqz(b, a, n), reps)
    tr = best(ratio, reps)
    # The two peers agree with each other (and the bench checks zplane).
    err = np.max(np.abs(sig.freqz(b, a, n)[1] - ratio()) / np.abs(ratio()))
    print(f"freq deg10 n={n:>8}: freqz {tf_:9.3f} ms | numpy ratio {tr:9.3f} ms | peers differ {err:.1e}")

b4, a4 = order4()
# lfilter reads b and a in powers of z^-1: pad b to the length of a so that
# b(z)/a(z) in powers of z is the same function.
b4 = np.concatenate([np.zeros(len(a4) - len(b4)), b4])
sysd = control.tf(list(b4), list(a4), 1.0)
for n in [10_000, 1_000_000]:
    u = np.ones(n)
    tl = best(lambda: sig.lfilter(b4, a4, u), max(1, 100_000 // n))
    t = np.arange(n, dtype=float)
    runs = 5 if n <= 10_000 else 1
    tc = best(lambda: control.forced_response(sysd, T=t, U=u), 1, runs)
    d = np.max(np.abs(control.forced_response(sysd, T=t[:1000], U=u[:1000]).outputs
                      - sig.lfilter(b4, a4, u[:1000])))
    print(f"step order4 n={n:>8}: lfilter {tl:9.3f} ms | control.forced_response {tc:10.1f} ms | peers differ {d:.1e}")
