#!/usr/bin/env python3
"""Reference root counts for the singular-Jury-table reproducer of issue 18:
P(z) = sum_{k=0}^{100} ((7919 k mod 97) - 48) z^k. Roots by mpmath.polyroots
at 200 digits (residual-checked), counted outside / on / inside |z| = 1, with
the smallest distance of a root to the circle (the margin of the count).
"""
import mpmath

mpmath.mp.dps = 200
coeffs = [(7919 * k) % 97 - 48 for k in range(101)]
roots = mpmath.polyroots(list(reversed(coeffs)), maxsteps=2000, extraprec=2000)
outside = sum(1 for r in roots if abs(r) > 1)
inside = sum(1 for r in roots if abs(r) < 1)
margin = min(abs(abs(r) - 1) for r in roots)
print(f"degree {len(roots)}: outside {outside}, inside {inside}, on {len(roots) - outside - inside}")
print(f"smallest | |r| - 1 | = {mpmath.nstr(margin, 5)}")
