"""Reference values of crates/zplane-tf/tests/c2d_edges.rs, at 50 digits.

Run: python3 benches/peers/c2d_edges_mpmath.py
"""
from mpmath import mp, mpf, exp, log, nstr

mp.dps = 50

def show(name, xs):
    print(name, [nstr(x, 17) for x in xs])

# zoh of 1/((s + 1000)(s + 1)) at T = 1: residues of G(s)/s, numerator over
# (z - e^-1)(z - e^-1000), descending (z^2 coefficient is exactly 0).
a, b = exp(-1), exp(-1000)
r0, r1, r2 = mpf(1) / 1000, -mpf(1) / 999, mpf(1) / 999000
# written out: N = r0 (z-a)(z-b) + r1 (z-1)(z-b) + r2 (z-1)(z-a)
n2 = r0 + r1 + r2
n1 = -r0 * (a + b) - r1 * (1 + b) - r2 * (1 + a)
n0 = r0 * a * b + r1 * b + r2 * a
show("zoh 1/((s+1000)(s+1)) T=1 num z^2,z,1:", [n2, n1, n0])
print("e^-1000 =", nstr(b, 10))

# zoh of 1/(s + 1) at T = 1000: (1 - e^-1000)/(z - e^-1000).
show("zoh 1/(s+1) T=1000 num, pole:", [1 - exp(-1000), exp(-1000)])

# poles e^{-0.01 k}, k = 1..10 (the product (s + 0.1)...(s + 1), T = 0.1).
show("e^{-0.01k}:", [exp(-mpf(k) / 100) for k in range(1, 11)])

# poles e^{-0.1 k}, k = 1..30.
show("e^{-0.1k}:", [exp(-mpf(k) / 10) for k in range(1, 31)])

# d2c (zoh) of 1/prod_{k=1..50} (z - k/(k+1)) at T = 1/10: the continuous
# denominator prod (s - 10 ln(k/(k+1))), its coefficients ascending.
ps = [10 * log(mpf(k) / (k + 1)) for k in range(1, 51)]
c = [mpf(1)]
for p in ps:
    nc = [mpf(0)] * (len(c) + 1)
    for i, ci in enumerate(c):
        nc[i + 1] += ci
        nc[i] -= p * ci
    c = nc
show("d2c den ascending:", c)

# zoh of 1/(s + 1)^30 at T = 0.1: the numerator's leading coefficient is the
# step response at T, 1 - e^{-T} sum_{k<30} T^k/k! = e^{-T} sum_{k>=30} T^k/k!
# (the tail summed directly: the difference cancels 63 digits).
from mpmath import factorial
T = mpf(1) / 10
print("zoh 1/(s+1)^30 lead:", nstr(exp(-T) * sum(T**k / factorial(k) for k in range(30, 80)), 17))
