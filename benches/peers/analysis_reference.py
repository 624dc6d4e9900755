#!/usr/bin/env python3
"""Reference data for zplane's analysis tests: data/analysis_reference.json.

For 24 discrete systems G(z) (given by poles, zeros and gain with sample
period T, expanded with numpy; polynomials highest power first), computes
with python-control and scipy, in float64:

* "step": the first 60 samples of the unit-step response
  (scipy.signal.dlsim on the transfer function);
* "freq": G(e^{jwT}) at 12 frequencies up to the Nyquist frequency
  (scipy.signal.freqz with worN = w T);
* "margins": python-control's stability_margins (gain margin in dB, phase
  crossover, phase margin in degrees, gain crossover; null where there is no
  crossing), for the loop G;
* "step_info": python-control's step_info (rise time 10-90 %, settling time
  at 2 %, overshoot in percent, steady-state value) for the stable systems.

Run: benches/peers/.venv/bin/python benches/peers/analysis_reference.py
"""

import json
import math
import os

import control
import numpy as np
import scipy.signal as sig

here = os.path.dirname(os.path.abspath(__file__))


def cpair(r, th):
    return [r * complex(math.cos(th), math.sin(th)), r * complex(math.cos(th), -math.sin(th))]


SYSTEMS = [
    # (name, zeros, poles, gain, T)
    ("lag1", [], [0.9], 0.1, 0.1),
    ("lag1_fast", [], [0.5], 0.5, 0.1),
    ("lag1_neg", [], [-0.5], 1.5, 0.1),
    ("ex441", [], [math.exp(-0.1)], 2 * (1 - math.exp(-0.1)), 0.2),
    ("lag2_real", [], [0.8, 0.6], 0.08, 0.1),
    ("lag2_zero", [-0.5], [0.8, 0.6], 0.0533333, 0.05),
    ("osc_a", [], cpair(0.8, 0.5), 0.3, 0.1),
    ("osc_b", [0.3], cpair(0.9, 0.3), 0.05, 0.01),
    ("osc_c", [-1.0], cpair(0.7, 1.2), 0.4, 1.0),
    ("osc_d", [0.5, -0.2], cpair(0.95, 0.1) + [0.4], 0.01, 0.001),
    ("third", [], [0.9, 0.7, 0.5], 0.015, 0.1),
    ("fourth", [-0.9], cpair(0.85, 0.4) + [0.6, 0.3], 0.02, 0.1),
    ("nonmin", [1.5], [0.8, 0.5], -0.2, 0.1),
    ("delay", [], [0.7, 0.0, 0.0], 0.3, 0.1),
    ("fir_like", [0.5], [0.0, 0.0], 1.0, 0.1),
    ("ex462_k1", [0.0], [1.0, math.exp(-1.0)], 1.0, 0.5),
    ("ex462_k2", [0.0], [1.0, math.exp(-1.0)], 2.0, 0.5),
    ("type1_pi", [0.8805], [1.0, 0.8805], 2.700981024 * 0.0437, 0.0002),
    ("type1_lag", [-0.967], [1.0, 0.9048], 0.25, 0.2),
    ("type1_osc", [], [1.0] + cpair(0.6, 0.8), 0.5, 0.1),
    ("hi_gain", [-0.5], [0.9, 0.8], 0.5, 0.1),
    ("lead", [0.9], [0.5, 0.95], 0.2, 0.1),
    ("resonant", [], cpair(0.98, 0.6), 0.05, 0.1),
    ("sixth", [-0.5, 0.2], cpair(0.8, 0.3) + cpair(0.7, 1.0) + [0.5, -0.3], 0.05, 0.1),
]


def poly(roots):
    return [float(c.real) for c in np.poly(roots)] if roots else [1.0]


def none_if_inf(x):
    return None if (x is None or not np.isfinite(x)) else float(x)


def main():
    out = []
    for name, zeros, poles, k, T in SYSTEMS:
        num = [k * c for c in poly(zeros)]
        den = poly(poles)
        stable = all(abs(p) < 1 for p in poles)
        n = 60
        _, y = sig.dlsim((num, den, T), np.ones(n))
        wn = math.pi / T
        w = [wn * f for f in (1e-3, 0.01, 0.05, 0.1, 0.2, 0.3, 0.45, 0.6, 0.75, 0.9, 0.97, 0.999)]
        # freqz reads b and a as polynomials in z^-1: pad b to the length of a.
        b = [0.0] * (len(den) - len(num)) + num
        _, h = sig.freqz(b, den, worN=np.array(w) * T)
        sys = control.tf(num, den, T)
        gm, pm, _sm, wpc, wgc, _wms = control.stability_margins(sys)
        gm_db = None if (gm is None or not np.isfinite(gm) or gm <= 0) else 20 * math.log10(gm)
        rec = {
            "name": name,
            "T": T,
            "num": num,
            "den": den,
            "stable": stable,
            "step": [float(v) for v in y[:, 0]],
            "w": w,
            "re": [float(v.real) for v in h],
            "im": [float(v.imag) for v in h],
            "margins": {
                "gain_margin_db": gm_db,
                "phase_crossover": none_if_inf(wpc) if gm_db is not None else None,
                "phase_margin_deg": none_if_inf(pm),
                "gain_crossover": none_if_inf(wgc) if none_if_inf(pm) is not None else None,
            },
        }
        if stable and abs(np.polyval(num, 1.0) / np.polyval(den, 1.0)) > 1e-9:
            t = np.arange(2000) * T
            _, ys = sig.dlsim((num, den, T), np.ones(2000))
            yinf = float(np.polyval(num, 1.0) / np.polyval(den, 1.0))
            info = control.step_info(ys[:, 0], T=t, yfinal=yinf, SettlingTimeThreshold=0.02)
            rec["step_info"] = {
                "rise_time": float(info["RiseTime"]),
                "settling_time": float(info["SettlingTime"]),
                "overshoot": float(info["Overshoot"]),
                "peak_time": float(info["PeakTime"]),
                "steady_state": yinf,
            }
        out.append(rec)
    doc = {
        "generator": "benches/peers/analysis_reference.py",
        "python_control": control.__version__,
        "scipy": __import__("scipy").__version__,
        "systems": out,
    }
    path = os.path.join(here, "data", "analysis_reference.json")
    with open(path, "w") as f:
        json.dump(doc, f, indent=1)
    print(f"wrote {len(out)} systems to {path}")


if __name__ == "__main__":
    main()
