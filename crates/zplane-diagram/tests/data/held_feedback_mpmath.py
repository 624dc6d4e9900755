"""Reference samples for tests/sim_check.rs, held_feedback_against_40_digit_reference.

The diagram: E = R - Fh, Y = G1 G2 E with G1 = 1/(s + 0.6),
G2 = 0.5/((s - 0.3)(s + 0.25)), Fh the zero-order hold of Y*, T = 0.1,
unit step R. With P = G1 G2 in controllable canonical form (A, B, C), the
hold makes the loop exact in discrete time:
x((k+1)T) = Phi x(kT) + Gamma (1 - y(kT)), y = C x, where
[Phi Gamma] is the top block row of expm([[A T, B T], [0, 0]]).
Evaluated with mpmath at 40 digits.

Run: python3 held_feedback_mpmath.py  (needs mpmath)
"""
import mpmath as mp

mp.mp.dps = 40
poles = [mp.mpf("-0.6"), mp.mpf("0.3"), mp.mpf("-0.25")]
den = [mp.mpf(1)]  # descending coefficients of prod (s - p)
for p in poles:
    den = [a - p * b for a, b in zip(den + [0], [0] + den)]
n = 3
A = mp.matrix(n, n)
for i in range(n - 1):
    A[i, i + 1] = 1
for j in range(n):
    A[n - 1, j] = -den[n - j]
B = mp.matrix(n, 1)
B[n - 1] = 1
C = mp.matrix(1, n)
C[0, 0] = mp.mpf("0.5")
T = mp.mpf("0.1")
M = mp.matrix(n + 1, n + 1)
for i in range(n):
    for j in range(n):
        M[i, j] = A[i, j] * T
    M[i, n] = B[i] * T
E = mp.expm(M)
Phi = E[0:n, 0:n]
Gam = E[0:n, n]
x = mp.matrix(n, 1)
ys = []
for k in range(16):
    y = (C * x)[0]
    ys.append(y)
    x = Phi * x + Gam * (1 - y)
# The shortest decimals that round to the nearest doubles.
print(", ".join(repr(float(v)) for v in ys))
