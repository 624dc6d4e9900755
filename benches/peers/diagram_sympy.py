"""Times SymPy (sympy.physics.control) on the nested sampled loops of
benches/diagram.rs and prints the degrees of the cancelled result.

The diagram: n loops nested from the inside out. Loop 1 is E1 = V1 - Y,
E1* -> ZOH -> G1 -> Y; loop i > 1 is Ei = Vi - Y, Ei* -> ZOH -> Gi -> V(i-1);
the outermost input is R = Vn. With samplers on every error the pulse
transfer function obeys T1 = G1/(1 + G1), Ti = Gi T(i-1) / (1 + Gi T(i-1)),
which is what Feedback(Series(Gi, T(i-1)), 1) builds.

Two kinds of blocks, each reduced by building the nested Feedback/Series
expression, then doit(), then cancel() of the resulting expression:
  atoms       Gi is the plain symbol Gi (the starred atom Gi(z)); the result
              is a rational function in G1..Gn (degrees: total degree).
  parametric  Gi = ki/(z - pi) with symbols ki, pi (the ZOH equivalent of
              ai/(s + ai) has this shape); degrees in z.
A case that does not finish within the budget (default 60 s, first argument)
is reported as a lower bound, and larger n are skipped.

Run: benches/peers/.venv/bin/python benches/peers/diagram_sympy.py [budget_s]
Prints one line per case: mode, n, seconds, num degree, den degree.
"""
import multiprocessing as mp
import os
import sys
import time

os.environ.setdefault("SYMPY_GROUND_TYPES", "python")


def reduce_case(mode, n, queue):
    import sympy
    from sympy.physics.control.lti import Feedback, Series, TransferFunction

    z = sympy.Symbol("z")
    start = time.perf_counter()
    blocks = []
    for i in range(1, n + 1):
        if mode == "atoms":
            blocks.append(TransferFunction(sympy.Symbol(f"G{i}"), 1, z))
        else:
            k, p = sympy.symbols(f"k{i} p{i}")
            blocks.append(TransferFunction(k, z - p, z))
    one = TransferFunction(1, 1, z)
    t = Feedback(blocks[0], one)
    for g in blocks[1:]:
        t = Feedback(Series(g, t), one)
    tf = t.doit()
    expr = sympy.cancel(tf.to_expr())
    elapsed = time.perf_counter() - start
    num, den = sympy.fraction(expr)
    if mode == "atoms":
        gens = [sympy.Symbol(f"G{i}") for i in range(1, n + 1)]
        dn = sympy.Poly(num, *gens).total_degree()
        dd = sympy.Poly(den, *gens).total_degree()
    else:
        dn = sympy.degree(num, z)
        dd = sympy.degree(den, z)
    queue.put((elapsed, int(dn), int(dd)))


def run(mode, n, budget):
    queue = mp.Queue()
    proc = mp.Process(target=reduce_case, args=(mode, n, queue))
    proc.start()
    proc.join(budget)
    if proc.is_alive():
        proc.terminate()
        proc.join()
        return None
    return queue.get()


def main():
    budget = float(sys.argv[1]) if len(sys.argv) > 1 else 60.0
    import sympy

    print(f"# sympy {sympy.__version__}, budget {budget:.0f} s per case")
    print("mode n seconds num_degree den_degree")
    for mode in ("atoms", "parametric"):
        for n in (2, 5, 10, 20):
            res = run(mode, n, budget)
            if res is None:
                print(f"{mode} {n} >{budget:.0f} - -")
                break
            elapsed, dn, dd = res
            print(f"{mode} {n} {elapsed:.6f} {dn} {dd}", flush=True)


if __name__ == "__main__":
    main()
