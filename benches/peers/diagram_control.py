"""Times python-control's feedback on the nested sampled loops of
benches/diagram.rs (numeric blocks) and prints the degrees of the result.

The diagram (see diagram_sympy.py): T1 = G1/(1 + G1),
Ti = Gi T(i-1) / (1 + Gi T(i-1)), with Gi(z) the ZOH equivalent of
ai/(s + ai), ai = i, T = 0.1: Gi(z) = (1 - e^{-ai T})/(z - e^{-ai T}).

Run: benches/peers/.venv/bin/python benches/peers/diagram_control.py
Prints one line per n: seconds per reduction (best of repeats), num and den
degree, and the first step-response samples y(0..4) for n = 2 as a check
against the Rust reduction.
"""
import math
import timeit

import control


def blocks(n, t=0.1):
    out = []
    for i in range(1, n + 1):
        e = math.exp(-i * t)
        out.append(control.tf([1.0 - e], [1.0, -e], t))
    return out


def reduce(gs):
    t = control.feedback(gs[0], 1)
    for g in gs[1:]:
        t = control.feedback(g * t, 1)
    return t


def main():
    print(f"# python-control {control.__version__}")
    print("n seconds num_degree den_degree")
    for n in (2, 5, 10, 20):
        gs = blocks(n)
        timer = timeit.Timer(lambda: reduce(gs))
        loops, _ = timer.autorange()
        best = min(timer.repeat(repeat=5, number=loops)) / loops
        r = reduce(gs)
        num = r.num[0][0]
        den = r.den[0][0]
        # Leading zeros are trimmed by python-control; degree = len - 1.
        print(f"{n} {best:.6e} {len(num) - 1} {len(den) - 1}", flush=True)
    r = reduce(blocks(2))
    _, y = control.step_response(r, T=[0.1 * k for k in range(5)])
    print("n=2 step y(0..4):", " ".join(f"{v:.12f}" for v in y))


if __name__ == "__main__":
    main()
