"""Reference values for the exact square split of integers and the closed
forms of quadratic roots (crates/zplane-poly/src/bigint.rs, roots/closed.rs;
crates/zplane-cli/tests of `roots`).

SymPy factors each integer completely (factorint) and the square part
root^2 and free part are read off the exponents; mpmath gives the roots at
60 digits, rounded to the nearest double by float().
"""
from sympy import factorint, isprime
from mpmath import mp, mpf, sqrt

mp.dps = 60


def split(n):
    root, free = 1, 1
    for p, e in factorint(abs(n)).items():
        root *= p ** (e // 2)
        free *= p ** (e % 2)
    return root, (free if n >= 0 else -free)


cases = {
    "2*10^40": 2 * 10**40,
    "(10^40-1)*10^40": (10**40 - 1) * 10**40,
    "2^64-1 (u64::MAX)": 2**64 - 1,
    "(2^32-5)^2 (largest prime below 2^32, squared)": (2**32 - 5) ** 2,
    "(2^31-1)*(2^32-5)": (2**31 - 1) * (2**32 - 5),
    "4294967291*3^5*5^4": 4294967291 * 3**5 * 5**4,
}
for name, n in cases.items():
    r, f = split(n)
    print(f"{name}: root = {r}, free = {f}")
print("2^32-5 prime:", isprime(2**32 - 5), " 2^31-1 prime:", isprime(2**31 - 1),
      " 2^61-1 prime:", isprime(2**61 - 1))
print("factorint(10^40 - 1) =", factorint(10**40 - 1))

# Roots of quadratics, each part correctly rounded.
print("z^2 + 2e-40: im =", repr(float(sqrt(2) * mpf(10) ** -20)))
d = 1 - mpf(10) ** -40
print("z^2 - 2z + 1e-40: roots", repr(float(1 + sqrt(d))), repr(float(1 - sqrt(d))))
print("z^2 - 2z + 1 - 2e-40: roots", repr(float(1 + sqrt(2) * mpf(10) ** -20)),
      repr(float(1 - sqrt(2) * mpf(10) ** -20)))
# z^2 + 1e10 z + 1: roots -1e10 and -1e-10 (nearly), the tiny one by Vieta.
b = mpf(10) ** 10
print("z^2 + 1e10 z + 1: roots", repr(float((-b + sqrt(b * b - 4)) / 2)),
      repr(float((-b - sqrt(b * b - 4)) / 2)))
