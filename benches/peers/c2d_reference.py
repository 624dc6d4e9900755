#!/usr/bin/env python3
"""Reference data for zplane's c2d tests: data/c2d_reference.json.

Each continuous system is given in factored form (gain, zeros, poles) with
exactly representable values where roots repeat, expanded exactly with sympy,
and converted by every method twice:

* "mp": 40-digit arithmetic (mpmath): the augmented matrix exponential of the
  controllable canonical realization for zoh, foh and impulse, the exact
  bilinear substitution for tustin, and pole-zero matching from the exact
  factors for matched. Transfer functions are read back with the
  Faddeev-LeVerrier recurrence (exact in exact arithmetic; stable enough at
  40 digits for these orders).
* "scipy": scipy.signal.cont2discrete (zoh, foh, bilinear, impulse) in
  float64, and python-control's sample_system for tustin prewarped.

Conventions (as zplane's):
* impulse is the textbook's Z{G(s)} = sum g(kT) z^-k with NO factor T:
  scipy's 'impulse' returns T times this, so its result is divided by T here.
* matched maps poles and finite zeros by e^{pT}, puts r - 1 zeros at z = -1
  (r = relative degree; one zero stays at infinity, so a strictly proper G(s)
  keeps one sample of delay), and matches the low-frequency gain
  lim s^nu G(s) = lim ((z-1)/T)^nu G(z), nu = poles minus zeros at 0.

Polynomials are lists, highest power first; discrete denominators are monic.
Run: benches/peers/.venv/bin/python benches/peers/c2d_reference.py
"""

import json
import os

import mpmath as mp
import numpy as np
import scipy
import scipy.signal as sig
import sympy as sp
import control

from mp_poly import polymul

mp.mp.dps = 40
s = sp.symbols("s")


def R(x):
    return sp.Rational(str(x)) if not isinstance(x, sp.Basic) else x


# (name, gain, zeros, poles, T); complex roots as (re, im) pairs meaning re +/- j im.
SYSTEMS = [
    ("first_order", 1, [], [-1], 0.1),
    ("ex441_2_over_2s_plus_1", 1, [], [-0.5], 0.2),
    ("integrator_lag", 1, [], [0, -1], 0.1),
    ("double_integrator", 1, [], [0, 0], 0.5),
    ("triple_integrator", 1, [], [0, 0, 0], 0.1),
    ("lightly_damped_zeta_0_1", 1, [], [(-0.1, 0.99498743710662)], 0.1),
    ("very_lightly_damped", 1, [], [(-0.01, 1.99997499984375)], 0.05),
    ("complex_with_zero", 1, [-3], [(-0.2, 1.98997487421324)], 0.1),
    ("ex432_repeated", 4, [], [0, -2, -2], 0.1),
    ("triple_pole", 1, [], [-1, -1, -1], 0.2),
    ("quadruple_pole", 1, [], [-1, -1, -1, -1], 0.1),
    ("two_real_one_zero", 1, [-1], [-2, -3], 0.1),
    ("biproper_first", 1, [-2], [-1], 0.1),
    ("biproper_second", 1, [(0, 1)], [(-1, 1)], 0.1),
    ("type1_third", 10, [], [0, -1, -10], 0.05),
    ("stiff_2", 1, [], [-1, -1000], 0.01),
    ("stiff_3", 1, [-10], [-0.1, -100, -1000], 0.001),
    ("stiff_type1", 1, [], [0, -1, -500], 0.01),
    ("double_int_lag", 1, [], [0, 0, -1], 0.1),
    ("motor_rl", 1 / 0.0043, [], [-2.6 / 0.0043], 0.0002),
    ("motor_two_state", 0.14 / (0.0043 * 0.015e-3), [], "motor", 0.0002),
    ("fourth_two_pairs", 1, [], [(-0.5, 0.866025403784439), (-0.25, 1.98431348329844)], 0.1),
    ("fifth_butterworth_r2", 32, [], "butter5", 0.1),
    ("sixth_mixed", 1, [(-1, 2)], [-1, -1, (-0.05, 2.99958330439302), -4], 0.05),
    ("eighth_real_1_to_8", 40320, [], [-1, -2, -3, -4, -5, -6, -7, -8], 0.1),
    ("nonminimum_phase", -1, [1], [-1, -1], 0.1),
    ("differentiating", 1, [0], [-1, -1], 0.1),
    ("pi_like_integrator_zero", 1, [-0.5], [0, 0], 0.2),
    ("fast_complex", 1, [], [(-1, 10)], 0.05),
    ("third_complex_real", 50, [], [-5, (-1, 3)], 0.02),
    ("eighth_lightly_damped", 1, [], "ld8", 0.05),
    ("unstable_sixth", 1, [], [1, -2, (-0.5, 1.6583123951777), -0.5, -7], 0.05),
    ("seventh_repeated_pair", 1, [-3], [(-1, 1), (-1, 1), -2, -2, -2], 0.1),
]


def expand_roots(roots):
    """Exact list of roots (sympy numbers) with conjugates for complex pairs."""
    out = []
    for r in roots:
        if isinstance(r, tuple):
            re, im = R(r[0]), R(r[1])
            out += [re + sp.I * im, re - sp.I * im]
        else:
            out.append(R(r))
    return out


def special_poles(tag):
    if tag == "motor":
        # s^2 + (Rp/Lp) s + KT Ke/(Lp Jm): poles from the exact quadratic.
        a1 = R(2.6) / R(0.0043)
        a0 = R(0.14) * R(0.14) / (R(0.0043) * R("0.000015"))
        return None, [1, a1, a0]
    if tag == "butter5":
        # Butterworth poles of radius 2: 2 e^{j pi (2k + n - 1)/(2n)}; coefficients exact in sympy.
        n = 5
        roots = [2 * sp.exp(sp.I * sp.pi * (2 * k + n - 1) / (2 * n)) for k in range(1, n + 1)]
        return roots, None
    if tag == "ld8":
        roots = []
        for w in [1, 2, 3, 4]:
            zeta = sp.Rational(1, 20)
            roots += [w * (-zeta + sp.I * sp.sqrt(1 - zeta**2)), w * (-zeta - sp.I * sp.sqrt(1 - zeta**2))]
        return roots, None
    raise ValueError(tag)


def poly_from_roots(roots):
    p = sp.Integer(1)
    for r in roots:
        p = sp.expand(p * (s - r))
    return [sp.nsimplify(c) if False else c for c in sp.Poly(p, s).all_coeffs()]


def mpf(c):
    c = sp.nsimplify(c) if c.has(sp.I) else c
    v = sp.N(c, 50)
    return mp.mpf(str(sp.re(v)))


def desc_to_float(coeffs):
    return [float(c) for c in coeffs]


def realization(num, den):
    """Controllable canonical (A, B, C, D) in mp from descending coefficient lists."""
    n = len(den) - 1
    lc = den[0]
    a = [c / lc for c in den[::-1]]  # ascending, a[n] = 1
    b = [mp.mpf(0)] * (n + 1)
    for i, c in enumerate(num[::-1]):
        b[i] = c / lc
    d = b[n]
    A = mp.zeros(n, n)
    for i in range(n - 1):
        A[i, i + 1] = 1
    for j in range(n):
        A[n - 1, j] = -a[j]
    B = mp.zeros(n, 1)
    B[n - 1, 0] = 1
    C = mp.zeros(1, n)
    for j in range(n):
        C[0, j] = b[j] - d * a[j]
    return A, B, C, d


def faddeev(A):
    """Characteristic polynomial (descending, monic) and adjugate coefficient matrices."""
    n = A.rows
    c = [mp.mpf(0)] * (n + 1)
    c[n] = mp.mpf(1)
    M = mp.zeros(n, n)
    Ms = []
    for k in range(1, n + 1):
        M = A * M + c[n - k + 1] * mp.eye(n)
        Ms.append(M)
        AM = A * M
        c[n - k] = -sum(AM[i, i] for i in range(n)) / k
    return c[::-1], Ms  # descending


def ss_to_tf(A, B, C, D):
    n = A.rows
    den, Ms = faddeev(A)
    # adj(zI - A) = sum_{k=1}^{n} M_k z^{n-k}
    num = [D * den[0]] + [mp.mpf(0)] * n
    for k in range(1, n + 1):
        num[k] = (C * Ms[k - 1] * B)[0, 0] + D * den[k]
    return num, den


def mp_expm(M):
    return mp.expm(M)


def hold_expm(A, B, T, order):
    """exp of the augmented matrix of a hold of the given order (0: zoh,
    1: foh): [[A T, B T, 0], [0, 0, 1], [0, 0, 0]] without its last
    `1 - order` rows and columns, so that its first n rows hold Phi = e^{AT}
    and the hold's input integrals."""
    n = A.rows
    big = mp.zeros(n + 1 + order, n + 1 + order)
    for i in range(n):
        for j in range(n):
            big[i, j] = A[i, j] * T
        big[i, n] = B[i, 0] * T
    for i in range(order):
        big[n + i, n + i + 1] = 1
    return mp_expm(big)


def mp_c2d(num, den, T, method):
    A, B, C, D = realization(num, den)
    n = A.rows
    T = mp.mpf(str(T))
    if method == "zoh":
        E = hold_expm(A, B, T, 0)
        Phi = E[0:n, 0:n]
        Gam = E[0:n, n:n + 1]
        return ss_to_tf(Phi, Gam, C, D)
    if method == "foh":
        E = hold_expm(A, B, T, 1)
        Phi = E[0:n, 0:n]
        G1 = E[0:n, n:n + 1]
        G2 = E[0:n, n + 1:n + 2]
        Bd = G1 - G2 + Phi * G2
        Dd = D + (C * G2)[0, 0]
        return ss_to_tf(Phi, Bd, C, Dd)
    if method == "impulse":
        Phi = mp_expm(A * T)
        return ss_to_tf(Phi, Phi * B, C, (C * B)[0, 0])
    raise ValueError(method)


def exact_tustin(num_exact, den_exact, c):
    """N(c (z-1)/(z+1)) (z+1)^n and D likewise, n = deg D, in 40-digit arithmetic."""
    c = mp.mpf(str(c))
    n = len(den_exact) - 1

    def mapped(coeffs):
        asc = [mp.mpf(str(x)) for x in coeffs[::-1]]
        acc = [mp.mpf(0)] * (n + 1)
        for k, a in enumerate(asc):
            term = [a * c**k]
            for _ in range(k):
                term = polymul(term, [mp.mpf(1), mp.mpf(-1)])
            for _ in range(n - k):
                term = polymul(term, [mp.mpf(1), mp.mpf(1)])
            off = n + 1 - len(term)
            for i, t in enumerate(term):
                acc[off + i] += t
        return acc

    Nz, Dz = mapped(num_exact), mapped(den_exact)
    lc = Dz[0]
    return [mp.re(x / lc) for x in Nz], [mp.re(x / lc) for x in Dz]


def matched(gain, zeros, poles, T):
    T = mp.mpf(str(T))
    zs = [mp.mpc(complex(sp.N(z, 45))) if False else mp.mpc(str(sp.re(sp.N(z, 45))), str(sp.im(sp.N(z, 45)))) for z in zeros]
    ps = [mp.mpc(str(sp.re(sp.N(p, 45))), str(sp.im(sp.N(p, 45)))) for p in poles]
    r = len(ps) - len(zs)
    zz = [mp.exp(z * T) for z in zs] + [mp.mpc(-1)] * max(r - 1, 0)
    zp = [mp.exp(p * T) for p in ps]
    # low-frequency gains
    gs = mp.mpc(gain)
    nu = 0
    for z in zs:
        if z == 0:
            nu -= 1
        else:
            gs *= -z
    for p in ps:
        if p == 0:
            nu += 1
        else:
            gs /= -p
    gz = mp.mpc(1)
    for z in zz:
        if z == 1:
            pass
        else:
            gz *= 1 - z
    for p in zp:
        if p == 1:
            pass
        else:
            gz /= 1 - p
    gz *= T ** (-nu)
    k = gs / gz
    num = [mp.mpc(1)]
    for z in zz:
        num = polymul(num, [mp.mpc(1), -z])
    den = [mp.mpc(1)]
    for p in zp:
        den = polymul(den, [mp.mpc(1), -p])
    return [mp.re(k * c) for c in num], [mp.re(c) for c in den]


def strip(c):
    """Drops leading coefficients that are exactly zero in exact arithmetic (tiny at 40 digits)."""
    scale = max(abs(x) for x in c) if c else 1
    out = list(c)
    while len(out) > 1 and abs(out[0]) <= mp.mpf(10) ** -30 * scale:
        out.pop(0)
    return out


def tolist(c):
    return [float(x) for x in c]


def scipy_c2d(numf, denf, T, method):
    nd = len(numf) - 1
    dd = len(denf) - 1
    if method == "impulse" and nd >= dd:
        return None
    out = sig.cont2discrete((numf, denf), T, method=method)
    numd, dend = np.atleast_1d(np.squeeze(out[0])), out[1]
    if method == "impulse":
        numd = numd / T
    lc = dend[0]
    numd = list(numd / lc)
    # scipy keeps leading zeros (exact ones, or rounding residue of exact zeros).
    scale = max(abs(x) for x in numd)
    while len(numd) > 1 and abs(numd[0]) <= 1e-13 * scale:
        numd.pop(0)
    return {"num": [float(x) for x in numd], "den": [float(x) for x in dend / lc]}


def rel_err(a, b):
    """max |a_i - b_i| / max |a_i| over aligned coefficient lists (inf if lengths differ)."""
    if b is None or len(a["num"]) != len(b["num"]) or len(a["den"]) != len(b["den"]):
        return float("inf")
    sn = max(abs(x) for x in a["num"]) or 1.0
    en = max(abs(x - y) for x, y in zip(a["num"], b["num"])) / sn
    ed = max(abs(x - y) for x, y in zip(a["den"], b["den"]))
    return max(en, ed)


def main():
    records = []
    for name, gain, zeros, poles, T in SYSTEMS:
        zr = expand_roots(zeros)
        if isinstance(poles, str):
            pr, den_direct = special_poles(poles)
        else:
            pr, den_direct = expand_roots(poles), None
        num_exact = [sp.nsimplify(R(gain)) * c for c in (poly_from_roots(zr) if zr else [sp.Integer(1)])]
        if den_direct is not None:
            den_exact = [R(c) for c in den_direct]
            pr = sp.Poly(sum(c * s ** (len(den_exact) - 1 - i) for i, c in enumerate(den_exact)), s).nroots(n=45)
        else:
            den_exact = poly_from_roots(pr)
        num_exact = [sp.re(sp.N(c, 45)) for c in num_exact]
        den_exact = [sp.re(sp.N(c, 45)) for c in den_exact]
        num_mp = [mp.mpf(str(c)) for c in num_exact]
        den_mp = [mp.mpf(str(c)) for c in den_exact]
        numf = tolist(num_mp)
        denf = tolist(den_mp)
        res_mp = {}
        res_sp = {}
        for method in ["zoh", "foh", "impulse"]:
            if method == "impulse" and len(numf) >= len(denf):
                continue
            n, d = mp_c2d(num_mp, den_mp, T, method)
            res_mp[method] = {"num": tolist(strip(n)), "den": tolist(d)}
            res_sp[method] = scipy_c2d(numf, denf, T, method)
        n, d = exact_tustin(num_exact, den_exact, sp.Rational(2) / R(T))
        res_mp["tustin"] = {"num": tolist(strip([mp.mpf(str(x)) for x in n])), "den": tolist([mp.mpf(str(x)) for x in d])}
        res_sp["tustin"] = scipy_c2d(numf, denf, T, "bilinear")
        n, d = matched(sp.N(R(gain), 45), zr, pr, T)
        res_mp["matched"] = {"num": tolist(strip(n)), "den": tolist(d)}
        # Prewarped tustin at half the Nyquist frequency (python-control).
        w = float(np.pi / T / 2)
        c = sp.N(w / sp.tan(w * R(T) / 2), 45)
        n, d = exact_tustin(num_exact, den_exact, c)
        res_mp["tustin_prewarp"] = {"w": w, "num": tolist(strip([mp.mpf(str(x)) for x in n])), "den": tolist([mp.mpf(str(x)) for x in d])}
        sysc = control.tf(numf, denf)
        sysd = control.sample_system(sysc, T, method="tustin", prewarp_frequency=w)
        nd_, dd_ = sysd.num[0][0], sysd.den[0][0]
        res_sp["tustin_prewarp"] = {"w": w, "num": [float(x) / dd_[0] for x in nd_], "den": [float(x) / dd_[0] for x in dd_]}
        for m, v in res_sp.items():
            if v is not None:
                v["rel_err_vs_mp"] = rel_err(res_mp[m], v)
        records.append({"name": name, "T": T, "num": numf, "den": denf, "mp": res_mp, "scipy": res_sp})
    here = os.path.dirname(os.path.abspath(__file__))
    os.makedirs(os.path.join(here, "data"), exist_ok=True)
    out = {
        "generator": "benches/peers/c2d_reference.py",
        "versions": {"scipy": scipy.__version__, "control": control.__version__, "mpmath": mp.__version__, "sympy": sp.__version__},
        "conventions": "impulse = Z{G(s)} without factor T (scipy's result divided by T); matched: r-1 zeros at z=-1, low-frequency gain matched; polynomials highest power first, monic discrete denominators",
        "systems": records,
    }
    with open(os.path.join(here, "data", "c2d_reference.json"), "w") as f:
        json.dump(out, f, indent=1)
    print(f"{len(records)} systems written")


if __name__ == "__main__":
    main()
