"""Reference values for the numeric analyses of functions whose
coefficients are known constants (exp(-1), sqrt(2)), at 40 digits with
mpmath, independently of zplane.

Run: python3 benches/peers/known_constants_mpmath.py

Cases (e = exp(-1)):
* step of G(z) = e/(z - e): y(k) = e + e^2 + ... + e^k (y(0) = 0), the
  steady state e/(1 - e);
* Bode of the same G at T = 1 s, omega = 1 rad/s: G(e^{j});
* root locus of L(z) = 1/((z - e)(z - 1)): the break point (1 + e)/2 at
  K = ((1 - e)/2)^2, the unit-circle crossing at K = 1 - e, its point
  (1 + e)/2 + j sqrt(1 - ((1 + e)/2)^2);
* Bode of G(z) = sqrt(2)/(z - 1/2) at T = 1/10 s, omega = 3 rad/s.
"""
import mpmath as mp

mp.mp.dps = 40
e = mp.exp(-1)

print("step y(0..4):", [mp.nstr(sum(e**j for j in range(1, k + 1)), 20) for k in range(5)])
print("steady state:", mp.nstr(e / (1 - e), 25))
g = e / (mp.exp(1j) - e)
print("bode e/(z-e) T=1 w=1: mag_db", mp.nstr(20 * mp.log10(abs(g)), 20),
      "phase_deg", mp.nstr(mp.degrees(mp.arg(g)), 20))
b = (1 + e) / 2
print("rlocus break point:", mp.nstr(b, 25), "gain", mp.nstr(((1 - e) / 2) ** 2, 25))
print("rlocus crossing gain:", mp.nstr(1 - e, 25),
      "point", mp.nstr(b, 25), "+- j", mp.nstr(mp.sqrt(1 - b * b), 25))
g = mp.sqrt(2) / (mp.expj(mp.mpf(3) / 10) - mp.mpf(1) / 2)
print("bode sqrt(2)/(z-1/2) T=0.1 w=3: mag_db", mp.nstr(20 * mp.log10(abs(g)), 20),
      "phase_deg", mp.nstr(mp.degrees(mp.arg(g)), 20))
# The gain margin of e/(z - e) at T = 1: the phase crosses -180 deg at
# omega = pi (z = -1), |G(-1)| = e/(1 + e).
print("gain margin dB:", mp.nstr(-20 * mp.log10(e / (1 + e)), 20))
