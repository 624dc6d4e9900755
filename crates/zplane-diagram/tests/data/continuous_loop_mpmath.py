"""Reference samples for tests/prop_reduce_sim.rs, issue_7_double_zero_in_a_continuous_loop.

The diagram: E = R - H G2 G1 (all continuous), Y = G2 sampled, with
G1 = 0.5 (s - 0.5)/((s + 3.1)(s + 2.3)), G2 = 0.5 (s - 0.5)/((s + 0.6)(s - 0.7)),
H = 0.5/(s - 0.3), T = 0.1, unit step R. The closed loop
P = n1 n2 dH/(d1 d2 dH + n1 n2 nH) times 1/s is realized in controllable
canonical form (A, B, C) and y(kT) = C expm(A kT) B is evaluated with
mpmath at 50 digits, the parameters as the binary doubles the Rust test uses.

Run: python3 continuous_loop_mpmath.py  (needs mpmath)
"""
import mpmath as mp
mp.mp.dps = 50
def pmul(a, b):  # descending
    out = [mp.mpf(0)] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] += x * y
    return out
def padd(a, b):
    n = max(len(a), len(b)); a = [0]*(n-len(a)) + a; b = [0]*(n-len(b)) + b
    return [x + y for x, y in zip(a, b)]
f = lambda p: [mp.mpf(1), -mp.mpf(p)]
def case(g1, z1, p1, g2, z2, p2, gh, ph, T, n):
    n1 = pmul([mp.mpf(g1)], f(z1)); d1 = pmul(f(p1[0]), f(p1[1]))
    n2 = pmul([mp.mpf(g2)], f(z2)); d2 = pmul(f(p2[0]), f(p2[1]))
    nh = [mp.mpf(gh)]; dh = f(ph)
    num = pmul(pmul(n1, n2), dh)
    den = padd(pmul(pmul(d1, d2), dh), pmul(pmul(n1, n2), nh))
    den = pmul(den, [mp.mpf(1), mp.mpf(0)])  # step: 1/s
    lc = den[0]; den = [x / lc for x in den]; num = [x / lc for x in num]
    N = len(den) - 1
    A = mp.matrix(N, N)
    for i in range(N - 1): A[i, i + 1] = 1
    for j in range(N): A[N - 1, j] = -den[N - j]
    B = mp.matrix(N, 1); B[N - 1] = 1
    C = mp.matrix(1, N)
    num = [mp.mpf(0)] * (N - len(num)) + num  # pad to N coefficients (strictly proper)
    for j in range(N): C[0, j] = num[N - 1 - j]
    Phi = mp.expm(A * mp.mpf(T))
    x = B; ys = []
    for k in range(n):
        ys.append((C * x)[0]); x = Phi * x
    return ys
ys = case(0.5, 0.5, [-3.1, -2.3], 0.5, 0.5, [-0.6, 0.7], 0.5, 0.3, mp.mpf(0.1), 16)
print(", ".join(repr(float(v)) for v in ys))
