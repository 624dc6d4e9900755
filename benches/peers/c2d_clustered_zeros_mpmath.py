"""Reference value for the zoh of G(s) = 0.2 (s + 0.2)^6 / (s^2 + 0.04)^3 at T = 0.05.

Six zeros at s = -0.2 map near z = 0.99, and three undamped pole pairs at
+-0.2j: the numerator's sum at z = 1 cancels, so matching the low-frequency gain
through it would rescale an accurate numerator by a wrong factor. Prints
G(z) at z = e^{0.3j} from the residues of (1 - 1/z) Z{G(s)/s} at 50 digits
(mpmath; the triple poles by the second derivative).
Run: python3 c2d_clustered_zeros_mpmath.py  (needs mpmath)
"""
import mpmath as mp

mp.mp.dps = 50
T = mp.mpf("0.05")
k = mp.mpf("0.2")
c = mp.mpf("0.2")


def g_zoh(z):
    # Pole of G(s)/s at 0: residue G(0) z/(z - 1).
    tot = z / (z - 1) * k * c**6 / mp.mpf("0.04") ** 3
    for p in [mp.mpc(0, "0.2"), mp.mpc(0, "-0.2")]:
        q = mp.conj(p)
        h = lambda s: k * (s + c) ** 6 / (s * (s - q) ** 3) * z / (z - mp.exp(s * T))
        tot += mp.diff(h, p, 2) / 2
    return (z - 1) / z * tot


print(g_zoh(mp.expj(mp.mpf("0.3"))))
