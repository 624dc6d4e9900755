"""Reference for zplane-tf c2d::factored, small_sample_period_numerator_is_accurate.

Z{G(s)} (impulse method, no factor T) of G(s) = 1/prod(s - p_i) with
p = 0, -0.6, -1.7, -3.1, 0.3, -1.2 and T = 0.1, as the residue sum
sum_i r_i z / (z - q_i), r_i = 1/prod_{j != i}(p_i - p_j), q_i = e^{p_i T},
put over the monic denominator prod (z - q_i); evaluated with mpmath at
50 digits. Prints the numerator coefficients from z^6 down to z^0.

The same sum in double precision (printed second) loses about 4e-10
relative: the cancellation among partial fractions when T is small.

Run: python3 c2d_factored_mpmath.py  (needs mpmath)
"""
import mpmath as mp

mp.mp.dps = 50


def numerator(ps, t, num=mp.mpf, exp=mp.exp):
    ps = [num(p) for p in ps]
    qs = [exp(p * t) for p in ps]
    n = len(ps)
    out = [num(0)] * (n + 1)  # descending
    for i, p in enumerate(ps):
        r = num(1)
        for j, pj in enumerate(ps):
            if j != i:
                r /= p - pj
        poly = [num(1)]  # descending coefficients of z prod_{j != i} (z - q_j)
        for j, q in enumerate(qs):
            if j != i:
                poly = [a - q * b for a, b in zip(poly + [num(0)], [num(0)] + poly)]
        poly = poly + [num(0)]
        off = n + 1 - len(poly)
        for k, c in enumerate(poly):
            out[off + k] += r * c
    return out


# p and T as the binary doubles the Rust test uses.
exact = numerator([0, -0.6, -1.7, -3.1, 0.3, -1.2], mp.mpf(0.1))
print(", ".join(repr(float(v)) for v in exact))
import math

dbl = numerator([0, -0.6, -1.7, -3.1, 0.3, -1.2], 0.1, num=float, exp=math.exp)
scale = max(abs(float(v)) for v in exact)
print("double:", max(abs(a - float(b)) for a, b in zip(dbl, exact)) / scale)
