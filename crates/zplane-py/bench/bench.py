#!/usr/bin/env python3
"""The calls a python-control user makes, timed from one interpreter:
zplane (through the binding, its overhead included) against python-control
and SymPy on the same systems.

* c2d of order 10: the system of benches/c2d.rs and benches/peers/c2d_peers.py
  (five pole pairs k(-0.3 ± j sqrt(0.91)), k = 1..5, G(0) = 1, T = 0.01, ZOH),
  given to each library as its expanded coefficients (floats: zplane's
  numeric route, as the default c2d takes for float input). python-control's
  sample_system (scipy's expm route); SymPy has no c2d.
* Jury of degree 10 (the table object; its rows are formatted when read):
  prod (z - r_k), r_k = (-1)^k (k mod 7 + 1)/(k mod 5 + 9)
  (the rule of benches/stability.rs), exact. SymPy: the same table in
  rationals (benches/peers/stability_sympy.py); python-control has no Jury
  table, so its way is the root moduli of control.poles (float, no table).
* A region of degree 6: (z - 1/2)(z + 2/5)(z - 3/10)(z + 1/5)(z - 1/10)(z - 1)
  + K z (z + 1/2)(z - 1/4) (benches/stability.rs). SymPy: Jury's
  conditions (fraction-free, as stability_sympy.py) and reduce_inequalities;
  python-control has no parameter regions.

Each time is the best of several runs of a timed loop. Needs zplane (a
release build: pip install ./crates/zplane-py), control, sympy, numpy.
Run: python3 crates/zplane-py/bench/bench.py
"""

import importlib.util
import pathlib
import time
import warnings

import numpy as np

import zplane

warnings.filterwarnings("ignore")
HERE = pathlib.Path(__file__).resolve()
PEERS = HERE.parents[3] / "benches" / "peers"


def best(f, reps=5, loops=None):
    if loops is None:
        t = time.perf_counter()
        f()
        once = time.perf_counter() - t
        loops = max(1, int(0.2 / max(once, 1e-9)))
    out = float("inf")
    for _ in range(reps):
        t = time.perf_counter()
        for _ in range(loops):
            f()
        out = min(out, (time.perf_counter() - t) / loops)
    return out


def fmt(t):
    return f"{t * 1e6:9.1f} us" if t < 1e-3 else f"{t * 1e3:9.2f} ms"


def c2d_system():
    zeta = 0.3
    poles = []
    for k in range(1, 6):
        p = k * complex(-zeta, np.sqrt(1 - zeta * zeta))
        poles += [p, p.conjugate()]
    poles = np.array(poles)
    gain = float(np.prod(-poles).real)
    return [gain], [float(x) for x in np.real(np.poly(poles))]


def jury_poly(n):
    from fractions import Fraction

    p = [Fraction(1)]
    for k in range(n):
        s = 1 if k % 2 == 0 else -1
        r = Fraction(s * (k % 7 + 1), k % 5 + 9)
        p = [a - r * b for a, b in zip(p + [0], [0] + p)]
    return p  # highest power first


def main():
    import control
    import sympy as sp

    spec = importlib.util.spec_from_file_location("stability_sympy", PEERS / "stability_sympy.py")
    ss = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(ss)

    rows = []
    # c2d, order 10.
    num, den = c2d_system()
    # The floats as a python-control user gives them: float input, so the
    # default c2d takes the numeric route. Timed from a zplane value and
    # from the control.TransferFunction itself (its conversion included);
    # the exact plan of the same floats (exact=True) is in the note.
    G = zplane.tf(num, den)
    Gc = control.tf(num, den)
    t_z = best(lambda: zplane.c2d(G, 0.01))
    t_zc = best(lambda: zplane.c2d(Gc, 0.01))
    t_ze = best(lambda: zplane.c2d(G, 0.01, exact=True))
    t_c = best(lambda: control.sample_system(Gc, 0.01, method="zoh"))
    route = zplane.c2d(G, 0.01).route
    route_e = zplane.c2d(G, 0.01, exact=True).route
    rows.append(("c2d order 10 (zoh)", t_z, t_c, None,
                 f"route {route}; from the control.TransferFunction: {fmt(t_zc).strip()}; "
                 f"exact=True: {fmt(t_ze).strip()} (route {route_e})"))

    # Jury, degree 10.
    desc = jury_poly(10)
    text = zplane._convert.poly_text(desc, "z")
    t_z = best(lambda: zplane.jury(text).verdict)
    t_zv = best(lambda: zplane.verdict(text))
    t_zr = best(lambda: zplane.jury(text).rows)
    dsp = ss.poly(10)
    t_s = best(lambda: ss.jury(list(reversed(dsp))))
    fl = [float(x) for x in desc]
    t_c = best(lambda: bool(np.all(np.abs(control.tf([1], fl, True).poles()) < 1)))
    rows.append(("Jury degree 10 (exact)", t_z, t_c, t_s,
                 f"verdict(): {fmt(t_zv).strip()}; the table's rows read too: {fmt(t_zr).strip()}"))

    # Region, degree 6 (the polynomial and Jury's fraction-free conditions
    # from stability_sympy.py).
    expr = ss.region6()
    ptext = "(z - 1/2)(z + 2/5)(z - 3/10)(z + 1/5)(z - 1/10)(z - 1) + K z (z + 1/2)(z - 1/4)"
    t_z = best(lambda: zplane.stability_region(ptext, "K"))
    region = zplane.stability_region(ptext, "K")

    def sympy_region():
        return sp.reduce_inequalities(ss.jury_conditions(expr, fraction_free=True), ss.K)

    t_s = best(sympy_region, reps=1, loops=1)
    rows.append(("region degree 6 in K", t_z, None, t_s, f"zplane: {region}"))

    print(f"{'call':26} {'zplane':>12} {'python-control':>15} {'SymPy':>12}  note")
    for name, a, b, c, note in rows:
        bb = fmt(b) if b is not None else "—".rjust(12)
        cc = fmt(c) if c is not None else "—".rjust(12)
        print(f"{name:26} {fmt(a):>12} {bb:>15} {cc:>12}  {note}")


if __name__ == "__main__":
    main()
