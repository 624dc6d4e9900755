#!/usr/bin/env python3
"""Hostile run of the zplane binary (issue 18): every reproducer of the
issue plus families (extreme scales, repeated/clustered roots, boundary
roots, degree 1000, deep nesting, huge inputs, --param cases), each under
`timeout 20` and `ulimit -v 4000000`. Counts exit 0 / 2 / 1 / timeout /
>1 MB output and lists every case that is not exit 0 or 2, or that ran
out of time or printed too much.

Usage: benches/peers/hostile_run.py [path/to/zplane]  (default target/release/zplane)
"""
import os
import subprocess
import sys
import tempfile
import time

BIN = sys.argv[1] if len(sys.argv) > 1 else "target/release/zplane"
CAP = 1 << 20
TMP = tempfile.mkdtemp(prefix="zplane-hostile-")


def diagram(name, text):
    path = os.path.join(TMP, name)
    with open(path, "w") as f:
        f.write(text)
    return path


cases = []


def add(family, *args):
    cases.append((family, list(args)))


def each(family, command, inputs, *options):
    """One case `command INPUT OPTIONS...` of the family per input."""
    for text in inputs:
        add(family, command, text, *options)


# --- issue 18 reproducers: c2d / d2c / diagram
add("c2d", "c2d", "1/s^6", "--T", "0.1")
add("c2d", "c2d", "1/(s+1)^5", "--T", "0.1")
add("c2d", "c2d", "1/((s+0.1)(s+0.2)(s+0.3)(s+0.4)(s+0.5)(s+0.6)(s+0.7)(s+0.8)(s+0.9)(s+1))", "--T", "0.1")
for n in (50, 60, 100):
    add("c2d", "c2d", f"1/s^{n}", "--T", "0.1")
    add("c2d", "c2d", f"1/(s+1)^{n}", "--T", "0.1")
add("c2d", "c2d", "1/((s+1000)(s+1))", "--T", "1")
add("c2d", "c2d", "1/(s+1)^30", "--T", "0.1")
add("c2d", "c2d", "1/(s+1)", "--T", "0.1", "--delay", "1e9")
add("d2c", "d2c", "1/(" + "".join(f"(z - 0.{k:02d}1)" for k in range(1, 51)) + ")", "--T", "0.1")
add("diagram", "diagram", diagram("d60.txt", "period 0.1\ninput R\nsampler R* R\nhold H R*\nblock G H = 1/(s + 1)^60\noutput Y G\n"))
add("diagram", "diagram", diagram("d1000.txt", "period 1000\ninput R\nsampler R* R\nhold H R*\nblock G H = 1/(s + 1)\noutput Y G\n"))
add("diagram", "diagram", "/dev/zero")
add("diagram", "diagram", diagram("nest.txt", "period 0.1\ninput R\nsampler R* R\nhold H R*\nblock G H = " + "(" * 6000 + "1/(s+1)" + ")" * 6000 + "\noutput Y G\n"))
# --- roots at extreme scales
each("roots", "roots", ["z^2 + 1e-100z + 1e-200", "z^2 + 1e100z + 1e200", "z^3 + 1e-300",
                         "z^3 - 1e300", "z^4 + 1e300z^2 + 1e-300", "z^2 + 1e200z + 1e400"])
for e in (100, 200, 300):
    for s in ("", "-"):
        add("scale", "roots", f"(z - 1e{s}{e})(z + 2e{s}{e})(z^2 + 1e{s}{e} z + 1e{s}{2*e if e<200 else e})")
        add("scale", "stability", f"z^3 + 1e{s}{e}z^2 + 0.5")
# --- Routh and parameter regions
each("param", "stability", ["z^2 + K z + 1", "(z - 1)(z - K)"], "--param", "K", "--test", "routh")
each("param", "stability", ["K z^2 + z + 0.5", "z^2 + 0.5"], "--param", "K")
add("param", "stability", "z^2 + K z + 0.5", "--param", "K,K")
for n in (12, 30, 60, 100):
    add("param", "stability", f"z^{n} + K z^3 + 0.5 z + 0.1", "--param", "K")
    add("param", "stability", f"z^{n} + K z^3 + 0.5 z + 0.1", "--param", "K", "--test", "routh")
add("param", "stability", "z^3 + K z^2 + T z + 0.1", "--param", "K,T")
add("param", "stability", "s^4 + K s^3 + 2 s^2 + s + K", "--param", "K")
each("routh", "stability", ["s^5 + 1", "s^6 + 1", "s^5 + s + 1", "s^10 + s^2 + s", "s^9 + s + 1"])
# --- bounded work and output
add("huge", "tf", " + ".join(["z"] * 10000))
add("huge", "roots", " + ".join(["z"] * 10000))
add("nesting", "tf", "(" * 6000 + "z" + ")" * 6000)
add("nesting", "roots", "(" * 6000 + "z+1" + ")" * 6000)
add("huge", "roots", "(z^10000)^10000")
each("huge", "stability", ["z^5000 - 0.5", "z^1000 - 0.5"])
add("huge", "stability", "z^1000 - 0.5", "--json")
each("huge", "tf", ["1" + "0" * 10000 + "/(z - 0.5)", "1." + "3" * 10000 + "/(z - 0.5)"])
for n in ("10000", "1000000"):
    add("huge", "step", "0.1/(z-0.9)", "--n", n)
each("huge", "roots", ["(z+1)^1500", "z^10000 - 1", "z^5000 - 0.5"])
add("parse", "tf", "1.2.3")
# --- degree 100 / 1000 exact polynomials
roots100 = "".join(f"(z {'-' if k % 2 == 0 else '+'} {k % 7 + 1}/{k % 5 + 9})" for k in range(100))
add("degree", "stability", roots100)
add("degree", "stability", roots100, "--verdict")
add("degree", "stability", roots100, "--json")
mixed100 = " + ".join(f"{(k * 7919) % 97 - 48}z^{k}" for k in range(101))
each("degree", "stability", ["z^1000 - 0.5", "z^1000 + 0.3z^999 - 0.2", "z^1000 + 0.999z + 0.0001",
                             mixed100], "--verdict")
add("degree", "stability", mixed100)
# --- repeated / clustered / boundary roots
for m in (2, 5, 10, 20):
    add("repeated", "roots", f"(z - 0.5)^{m}")
    add("repeated", "stability", f"(z - 0.5)^{m}(z + 1)")
    add("repeated", "stability", f"(z + 1)^{m}")
    add("repeated", "c2d", f"1/(s + 2)^{m}", "--T", "0.05")
add("cluster", "roots", "(z - 0.5)(z - 0.5000001)(z - 0.4999999)")
add("cluster", "stability", "(z - 0.999999999999)(z + 0.999999999999)")
each("boundary", "stability", ["(z - 1)(z + 1)(z^2 + 1)", "z^2 - 2 cos(0.3) z + 1", "z^4 + 1", "s^2 + 1"])
add("boundary", "bode", "1/(z - 1)", "--T", "0.1")
add("margins", "bode", "-1.25/(z^2 - 2.4z + 2.65)", "--T", "0.1")
add("margins", "bode", "0.002(s + 0.02)(s + 0.05)(s + 5)(s + 10)/((s - 0.0005)(s + 0.0001)(s + 0.01)(s + 0.2)(s + 1)(s + 100)^2)")
add("margins", "bode", "1/(z^100 - 0.5)", "--T", "1")
# --- motor
add("motor", "motor", "--set", "T=1000")
add("motor", "motor", "--set", "T=1e-300")

counts = {"0": 0, "2": 0, "1": 0, "timeout": 0, ">1MB": 0, "other": 0}
bad = []
t_all = time.time()
for family, args in cases:
    t0 = time.time()
    shown = " ".join(a if len(a) < 70 else a[:60] + f"...({len(a)} chars)" for a in args)
    try:
        p = subprocess.run(
            ["bash", "-c", 'ulimit -v 4000000; exec timeout 20 "$@"', "_", BIN] + args,
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=40,
        )
        code = p.returncode
        out, err = p.stdout, p.stderr
    except subprocess.TimeoutExpired:
        code, out, err = 124, b"", b""
    dt = time.time() - t0
    big = len(out) > CAP or len(err) > CAP
    if code == 124:
        key = "timeout"
    elif big:
        key = ">1MB"
    elif str(code) in counts:
        key = str(code)
    else:
        key = "other"
    counts[key] += 1
    if key not in ("0", "2") or b"panicked" in err or b"internal" in err:
        msg = err.decode(errors="replace").strip().splitlines()
        bad.append((family, shown, code, f"{dt:.1f}s", len(out), msg[0][:160] if msg else ""))
    print(f"{key:>7} {dt:6.2f}s {family:9} {shown[:110]}", flush=True)
print()
print(f"{len(cases)} cases in {time.time() - t_all:.0f} s:", ", ".join(f"{k}: {v}" for k, v in counts.items()))
for b in bad:
    print("FAIL", b)
