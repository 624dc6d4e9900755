"""Peer for benches/stability.rs: a roots-based verdict with numpy (the
usual float answer: max |root| < 1), on the polynomials of the Rust bench."""
import time

import numpy as np


def poly(n):
    c = np.array([1.0])
    for k in range(n):
        s = 1 if k % 2 == 0 else -1
        c = np.convolve(c, [1.0, -s * (k % 7 + 1) / (k % 5 + 9)])
    return c


def verdict(c):
    r = np.roots(c)
    return "stable" if np.max(np.abs(r)) < 1 else f"unstable ({int(np.sum(np.abs(r) > 1))} outside)"


for n in [10, 20, 40, 100]:
    c = poly(n)
    reps = 200
    t = time.perf_counter()
    for _ in range(reps):
        v = verdict(c)
    dt = (time.perf_counter() - t) / reps
    print(f"numpy roots verdict n={n}: {dt * 1e6:.1f} us  {v}")
