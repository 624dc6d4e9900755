"""Reference ends of parameter regions over several square roots, for the
tests of crates/zplane-sym/src/sqrtregion.rs: each condition is scanned on a
fine grid of K with mpmath (50 digits) for sign changes, each change
refined by bisection, and the ends printed beside their closed forms.

Run: python3 benches/peers/sqrt_regions_mpmath.py
"""
import mpmath as mp

mp.mp.dps = 50
s2, s3, s5 = mp.sqrt(2), mp.sqrt(3), mp.sqrt(5)


def scan(f, lo=-10, hi=10, n=20000):
    xs = [mp.mpf(lo) + (mp.mpf(hi) - lo) * i / n for i in range(n + 1)]
    out = []
    for a, b in zip(xs, xs[1:]):
        fa, fb = f(a), f(b)
        if fa == 0:
            out.append(a)
        elif fa * fb < 0:
            out.append(mp.findroot(f, (a, b), solver="bisect"))
    return out


cases = {
    "K - sqrt(2) - sqrt(3)": (lambda k: k - s2 - s3, s2 + s3),
    "K - sqrt(2) - sqrt(3) - sqrt(5)": (lambda k: k - s2 - s3 - s5, s2 + s3 + s5),
    "K sqrt(3) - sqrt(2)": (lambda k: k * s3 - s2, s2 / s3),
    "K^2 - sqrt(2) sqrt(3)": (lambda k: k * k - s2 * s3, mp.sqrt(s2 * s3)),
}
for text, (f, closed) in cases.items():
    print(text, [mp.nstr(r, 30) for r in scan(f)], "closed form", mp.nstr(closed, 30))
# (K - sqrt(2) - sqrt(3))^2 has no sign change: its zero is the double root
# sqrt(2) + sqrt(3); the scan shows the minimum there.
g = lambda k: (k - s2 - s3) ** 2
print("(K - sqrt(2) - sqrt(3))^2 min near", mp.nstr(mp.findroot(lambda k: 2 * (k - s2 - s3), 3), 30))
