"""Times numpy.roots on the polynomials of benches/poly.rs and compares.

Reads families.json and rust.json written by `cargo bench --bench poly`
(directory given as the first argument), solves each polynomial with
numpy.roots (LAPACK dgeev on the balanced companion matrix), and prints for
both sides: time per call (best of repeated runs), the largest componentwise
backward error |p(r)| / sum |a_k| |r|^k with p(r) evaluated in 256-bit ball
arithmetic (python-flint), and the largest relative distance from a
reference root to the nearest computed root. Ratios are Rust / numpy (below 1
means Rust is faster or more accurate).
"""

import json
import sys
import time

import numpy as np

try:
    import flint
except ImportError:  # pragma: no cover - the venv installs it
    flint = None


def best_time(f, min_total=0.3, min_runs=3):
    best = float("inf")
    start = time.perf_counter()
    runs = 0
    while runs < min_runs or (time.perf_counter() - start < min_total and runs < 100000):
        t = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - t)
        runs += 1
    return best


def backward_error(desc, roots):
    """max_r |p(r)| / sum |a_k| |r|^k, p(r) evaluated accurately."""
    asc = list(reversed(desc))
    abs_desc = np.abs(np.array(desc))
    worst = 0.0
    if flint is not None:
        flint.ctx.prec = 256
        p = flint.acb_poly([flint.acb(c) for c in asc])
    for r in roots:
        scale = float(np.polyval(abs_desc, abs(r)))
        if flint is not None:
            v = p(flint.acb(float(r.real), float(r.imag)))
            val = abs(complex(v.real.mid(), v.imag.mid()))
        else:
            val = abs(np.polyval(np.array(desc, dtype=np.clongdouble), np.clongdouble(r)))
        if scale > 0:
            worst = max(worst, float(val) / scale)
    return worst


def forward_error(got, want):
    got = np.asarray(got)
    return max(float(np.min(np.abs(got - w)) / abs(w)) for w in want)


def main():
    d = sys.argv[1] if len(sys.argv) > 1 else "."
    with open(f"{d}/families.json") as f:
        fams = json.load(f)
    with open(f"{d}/rust.json") as f:
        rust = {(r["family"], r["degree"]): r for r in json.load(f)}
    hdr = (
        f"{'family':<10} {'n':>5} | {'numpy time':>11} {'rust time':>11} {'ratio':>7} | "
        f"{'np backward':>11} {'rs backward':>11} | {'np forward':>10} {'rs forward':>10}"
    )
    print(hdr)
    print("-" * len(hdr))
    for fam in fams:
        desc = fam["coeffs"]
        a = np.array(desc)
        want = [complex(re, im) for re, im in fam["reference"]]
        n = fam["degree"]
        t = best_time(lambda: np.roots(a), min_runs=2 if n >= 1000 else 3)
        r = np.roots(a)
        be = backward_error(desc, r)
        fe = forward_error(r, want)
        rs = rust[(fam["family"], n)]
        print(
            f"{fam['family']:<10} {n:>5} | {t:>11.3e} {rs['time']:>11.3e} {rs['time'] / t:>7.3f} | "
            f"{be:>11.2e} {rs['backward']:>11.2e} | {fe:>10.2e} {rs['forward']:>10.2e}"
        )


if __name__ == "__main__":
    main()
