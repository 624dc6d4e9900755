"""Polynomial arithmetic in mpmath shared by the mpmath peers
(c2d_reference.py, c2d_zeros_mpmath.py): coefficient lists, highest power
first, of mpf/mpc numbers at the caller's mp.mp.dps. Not a script: the
peers import it.
"""
import mpmath as mp


def polymul(a, b):
    """The product of two coefficient lists (the schoolbook convolution,
    complex: the result is a list of mpc)."""
    out = [mp.mpc(0)] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] += x * y
    return out
