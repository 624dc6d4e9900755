#!/usr/bin/env python3
"""Peer timings and accuracy for the c2d bench (benches/c2d.rs).

The same systems as the bench: n/2 pole pairs w_k(-zeta +/- j sqrt(1-zeta^2)),
w_k = k, zeta = 0.3, no zeros, G(0) = 1, T = 0.01, ZOH. Both peers take the
expanded transfer function (their input form) and go through a companion
state space, expm and back. Printed per order: time per call (best of 5
runs of a timed loop), the largest distance from an exact discrete pole
e^{pT} to the nearest computed pole, and |G_d(1) - 1| (the DC-gain error).
Run: benches/peers/.venv/bin/python benches/peers/c2d_peers.py
"""

import time
import warnings

import numpy as np
import scipy.signal as sig
import control

warnings.filterwarnings("ignore")
T = 0.01


def system(n):
    zeta = 0.3
    poles = []
    for k in range(1, n // 2 + 1):
        p = k * complex(-zeta, np.sqrt(1 - zeta * zeta))
        poles += [p, p.conjugate()]
    poles = np.array(poles)
    gain = np.prod(-poles).real
    return poles, [gain], np.real(np.poly(poles))


def best(f, reps):
    out = []
    for _ in range(5):
        t0 = time.perf_counter()
        for _ in range(reps):
            f()
        out.append((time.perf_counter() - t0) / reps)
    return min(out)


def accuracy(poles, numd, dend):
    if not (np.all(np.isfinite(numd)) and np.all(np.isfinite(dend))):
        return float("nan"), float("nan")
    exact = np.exp(poles * T)
    got = np.roots(dend)
    pe = max(min(abs(got - e)) for e in exact)
    dc = np.polyval(numd, 1.0) / np.polyval(dend, 1.0)
    return pe, abs(dc - 1.0)


def run(name, f, extract, poles, reps):
    try:
        numd, dend = extract(f())
        pe, de = accuracy(poles, numd, dend)
        return f"{name} {best(f, reps) * 1e6:9.1f} us  pole err {pe:.1e}  DC err {de:.1e}"
    except Exception as e:  # the peers fail outright at high order
        return f"{name} failed ({type(e).__name__})"


for n in [2, 10, 30, 50]:
    poles, num, den = system(n)
    a = run("scipy", lambda: sig.cont2discrete((num, den), T, method="zoh"),
            lambda o: (np.squeeze(o[0]), o[1]), poles, 20)
    sysc = control.tf(num, den)
    b = run("control", lambda: control.sample_system(sysc, T, method="zoh"),
            lambda d: (d.num[0][0], d.den[0][0]), poles, 5)
    print(f"order {n:2}: {a} | {b}")
