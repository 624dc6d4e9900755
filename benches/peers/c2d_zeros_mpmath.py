"""Reference zeros of the ZOH equivalent of the c2d bench system (benches/c2d.rs).

G(s) = prod(-p_k) / prod(s - p_k), n/2 pole pairs w_k(-zeta +/- j sqrt(1-zeta^2)),
w_k = k, zeta = 0.3, G(0) = 1; zero-order hold with T = 0.01. The discrete
numerator is (z - 1) Z{G(s)/s} over prod(z - e^{p_k T}): the residue sum
sum_k r_k (z - 1) prod_{j != k}(z - q_j) over all poles of G(s)/s (0 included),
divided by (z - 1), evaluated with mpmath at 250 digits (the sum cancels to
about 1e-69 of its terms at order 30, so double precision cannot form it),
then its roots by mpmath.polyroots. Prints the leading coefficient and the
zeros, ascending by real part.

Order 30 (the default): 29 negative real sampling zeros, from -1.0486e9 to
-9.104e-10 (e.g. -181666.339..., -1.86252893..., -5.2548e-6). Takes about a
minute. Run: python3 c2d_zeros_mpmath.py [order] [--coeffs]  (needs mpmath;
--coeffs prints the numerator's coefficients, descending, instead of zeros)
"""
import sys

import mpmath as mp

from mp_poly import polymul

mp.mp.dps = 250


def system(n):
    zeta = mp.mpf("0.3")
    ps = []
    for k in range(1, n // 2 + 1):
        p = k * mp.mpc(-zeta, mp.sqrt(1 - zeta * zeta))
        ps += [p, mp.conj(p)]
    return ps


def main(n, coeffs=False):
    t = mp.mpf("0.01")
    ps = system(n)
    gain = mp.fprod([-p for p in ps])
    allp = [mp.mpc(0)] + ps  # the poles of G(s)/s
    qs = [mp.exp(p * t) for p in allp]
    num = [mp.mpc(0)] * (n + 2)  # descending
    for k, p in enumerate(allp):
        r = gain
        for j, pj in enumerate(allp):
            if j != k:
                r /= p - pj
        poly = [mp.mpc(1)]
        for j, q in enumerate(qs):
            if j != k:
                poly = polymul(poly, [mp.mpc(1), -q])
        poly = polymul(poly, [mp.mpc(1), mp.mpc(-1)])
        off = len(num) - len(poly)
        for i, c in enumerate(poly):
            num[off + i] += r * c
    # Divide by (z - 1) (synthetic division, descending).
    quo, acc = [], mp.mpc(0)
    for c in num[:-1]:
        acc = acc + c
        quo.append(acc)
    while abs(quo[0]) < mp.mpf(10) ** -150:  # rounding residue of the top terms
        quo = quo[1:]
    print("# leading coefficient", mp.nstr(abs(quo[0]), 5), "degree", len(quo) - 1)
    if coeffs:
        # The numerator over the monic prod(z - q_k), descending.
        for c in quo:
            print(mp.nstr(mp.re(c), 17))
        return
    roots = mp.polyroots(quo, maxsteps=3000, extraprec=800)
    for r in sorted(roots, key=mp.re):
        print(mp.nstr(mp.re(r), 17), mp.nstr(mp.im(r), 3))


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "--coeffs"]
    main(int(args[0]) if args else 30, "--coeffs" in sys.argv)
