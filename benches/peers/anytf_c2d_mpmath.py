"""Reference values for the AnyTf c2d tests (crates/zplane-tf/src/any/tests.rs).

Closed forms evaluated with mpmath at 150 digits (the step response below cancels 62 digits), independent of zplane:
  * ZOH of 1/(s + 1), T = 1/10: (1 - e^{-T})/(z - e^{-T});
  * ZOH of 1/(s^2 + s + 1), T = 1/10: denominator z^2 - 2 e^{-T/2} cos(sqrt(3) T/2) z + e^{-T};
  * ZOH of 1/(s + 1)^30, T = 1/10: the leading numerator coefficient of
    G(z) (monic denominator) is the unit-step response at t = T,
    y(T) = 1 - e^{-T} sum_{k<30} T^k/k!.
Run: python3 benches/peers/anytf_c2d_mpmath.py
"""
from mpmath import mp, mpf, exp, cos, sqrt, factorial

mp.dps = 150
T = mpf(1) / 10
print("1/(s+1): num", mp.nstr(1 - exp(-T), 17), "pole", mp.nstr(exp(-T), 17))
print("1/(s^2+s+1): den1", mp.nstr(-2 * exp(-T / 2) * cos(sqrt(3) * T / 2), 17),
      "den0", mp.nstr(exp(-T), 17))
y = 1 - exp(-T) * sum(T**k / factorial(k) for k in range(30))
print("1/(s+1)^30: lead", mp.nstr(y, 17))
