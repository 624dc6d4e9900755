"""Problems 4, 6, 7 and 8 of section 4.9 of the textbook chapter, worked
independently of zplane.

Problem 4: G(s) = 10/((s+1)(s+10)) in unity feedback behind a zero-order
hold. T = tau/10 with tau the slowest time constant (numpy roots); G(z) by
scipy.signal.cont2discrete ('zoh') and by partial fractions in mpmath; the closed loop G/(1+G); its unit-step
response by scipy.signal.dlsim; the final value by the final-value theorem
(G_cl(1)).

Problem 6: G(z) = z(1 - e^{-aT})/((z-1)(z-e^{-aT})), C(z) = K, a = 0.1,
T = 0.01. The characteristic polynomial z^2 + (K(1-p) - 1 - p) z + p with
p = e^{-aT}; the critical gain 2(1+p)/(1-p) (Jury's P(-1) > 0, by hand)
in mpmath at 30 digits; the break points z = +-sqrt(p) (dK/dz = 0 of
K = -(z-1)(z-p)/(z(1-p)), by hand: 1 - p/z^2 = 0) and their gains.

Problem 7: G(s) = K/(s(s+1)) (tau = 1 s): T = 0.1; G(z)/K by
cont2discrete ('zoh') and by the closed form
((T-1+p) z + (1-p-Tp))/((z-1)(z-p)), p = e^{-T}, in mpmath; the critical
gain (1-p)/(1-p-Tp) (Jury's |a_0| < a_2 with a_0 = p + K(1-p-Tp)), the
crossing angle, and the break points (numpy roots of the numerator of
dK/dz).

Problem 8: G(s) = 10/(s(0.1s+1)) = 100/(s(s+10)): T = 0.01; G(z) by
cont2discrete ('zoh'); gain and phase margins and crossover frequencies by
python-control's margin() of the discrete system; |G| and phase at a few
frequencies by control.freqresp.

Writes benches/peers/data/problems_4_9.json.
Run: python3 benches/peers/problems_4_9_scipy.py
"""
import json
import os

import control
import mpmath as mp
import numpy as np
from scipy import signal

mp.mp.dps = 30
N = 60


def zoh(num, den, T):
    n, d, _ = signal.cont2discrete((num, den), T, method="zoh")
    n = np.trim_zeros(np.atleast_2d(n)[0], "f")
    return [float(x) for x in n], [float(x) for x in d]


out = {"N": N}

# Problem 4.
num4, den4 = [10.0], [1.0, 11.0, 10.0]
tau4 = max(1.0 / abs(p.real) for p in np.roots(den4))
T4 = tau4 / 10.0
gn, gd = zoh(num4, den4, T4)
cl_den = list(np.polyadd(gd, gn))
_, y4 = signal.dlsim((gn, cl_den, T4), np.ones(N))
y4 = [float(v) for v in y4[:, 0]]
peak = int(np.argmax(y4))
# The same G(z) in closed form (by hand): G(s)/s = 1/s - (10/9)/(s+1)
# + (1/9)/(s+10), so G(z) = 1 - (10/9)(z-1)/(z-p1) + (1/9)(z-1)/(z-p2),
# p1 = e^{-T}, p2 = e^{-10T}; over (z-p1)(z-p2) the numerator is
# (-(p1+p2) + (10/9)(1+p2) - (1/9)(1+p1)) z + p1 p2 - (10/9) p2 + (1/9) p1.
p1, p2 = mp.exp(-mp.mpf(1) / 10), mp.exp(-1)
n1 = -(p1 + p2) + mp.mpf(10) / 9 * (1 + p2) - mp.mpf(1) / 9 * (1 + p1)
n0 = p1 * p2 - mp.mpf(10) / 9 * p2 + mp.mpf(1) / 9 * p1
out["p4"] = {
    "G_num_closed_form": [float(n1), float(n0)],
    "G_den_closed_form": [1.0, float(-(p1 + p2)), float(p1 * p2)],
    "tau": tau4,
    "T": T4,
    "G_num": gn,
    "G_den": gd,
    "closed_num": gn,
    "closed_den": [float(x) for x in cl_den],
    "closed_poles": [[float(r.real), float(r.imag)] for r in np.roots(cl_den)],
    "final": float(np.polyval(gn, 1.0) / np.polyval(cl_den, 1.0)),
    "step": y4,
    "peak_k": peak,
    "peak": y4[peak],
}

# Problem 6.
a, T6 = mp.mpf("0.1"), mp.mpf("0.01")
p = mp.exp(-a * T6)
kc = 2 * (1 + p) / (1 - p)
sp = mp.sqrt(p)


def gain6(z):
    return -(z - 1) * (z - p) / (z * (1 - p))


out["p6"] = {
    "p": float(p),
    "critical_gain": float(kc),
    "critical_gain_text": mp.nstr(kc, 25),
    "breakaway": float(sp),
    "breakaway_gain": float(gain6(sp)),
    "breakin": float(-sp),
    "breakin_gain": float(gain6(-sp)),
}

# Problem 7.
T7 = 0.1
gn7, gd7 = zoh([1.0], [1.0, 1.0, 0.0], T7)
Tm = mp.mpf("0.1")
p7 = mp.exp(-Tm)
b1, b0 = Tm - 1 + p7, 1 - p7 - Tm * p7
kc7 = (1 - p7) / b0
# At K = kc7 the roots are on the unit circle, z^2 + c1 z + 1: cos(theta) = -c1/2.
c1 = kc7 * b1 - 1 - p7
theta = mp.acos(-c1 / 2)
# dK/dz = 0 for K = -(z-1)(z-p)/(b1 z + b0): N'D - N D' = 0 with N = (z-1)(z-p).
nz = np.poly1d([1.0, -(1 + float(p7)), float(p7)])
dz = np.poly1d([float(b1), float(b0)])
brk = np.roots((nz.deriv() * dz - nz * dz.deriv()).coeffs)
out["p7"] = {
    "T": T7,
    "G_num": gn7,
    "G_den": gd7,
    "G_num_closed_form": [float(b1), float(b0)],
    "G_den_closed_form": [1.0, float(-(1 + p7)), float(p7)],
    "b1": float(b1),
    "b0": float(b0),
    "critical_gain": float(kc7),
    "crossing_angle": float(theta),
    "breakpoints": sorted(float(r.real) for r in brk),
    "breakpoint_gains": [float(-nz(r) / dz(r)) for r in sorted(brk.real)],
}

# Problem 8.
num8, den8 = [100.0], [1.0, 10.0, 0.0]
T8 = 0.01
gn8, gd8 = zoh(num8, den8, T8)
sysd = control.tf(gn8, gd8, T8)
gm, pm, wcg, wcp = control.margin(sysd)
freqs = [1.0, 7.86, 10.0, 100.0]
mag, phase, _ = control.frequency_response(sysd, freqs)
out["p8"] = {
    "T": T8,
    "G_num": gn8,
    "G_den": gd8,
    "gain_margin_db": float(20 * np.log10(gm)),
    "phase_crossover": float(wcg),
    "phase_margin_deg": float(pm),
    "gain_crossover": float(wcp),
    "freq": freqs,
    "mag_db": [float(20 * np.log10(m)) for m in mag],
    "phase_deg": [float(np.degrees(ph)) for ph in phase],
}

path = os.path.join(os.path.dirname(__file__), "data", "problems_4_9.json")
with open(path, "w") as f:
    json.dump(out, f, indent=1)
    f.write("\n")
print(json.dumps({k: v for k, v in out.items() if k != "p4"}, indent=1))
print("p4", {k: v for k, v in out["p4"].items() if k != "step"})
