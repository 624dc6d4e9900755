//! Roots on the unit circle of a self-reciprocal factor, counted exactly.
//!
//! A singular Jury or Raible array comes from a factor shared by `P` and its
//! reversal `P^*(z) = z^n P(1/z)`: `g = gcd(P, P^*)` holds every root on the
//! unit circle and every pair `r, 1/r`. It is split off exactly; `P / g` goes
//! back to the array. The roots of `g` on the circle are counted through
//! `x = z + 1/z`: after removing the factors `z ∓ 1`, `g` is palindromic of
//! even degree `2m` and `g(z) = z^m G(z + 1/z)` with `deg G = m`; a root
//! `e^{jθ}` gives `x = 2 cos θ ∈ (-2, 2)`, a pair `r, 1/r` off the circle a
//! real `x` outside `[-2, 2]` or a complex `x`. So each root of `G` in
//! `(-2, 2)`, of multiplicity `μ`, stands for two conjugate roots on the circle
//! of multiplicity `μ`; the roots of `G` in `(-2, 2)` are counted by Sturm
//! sequences of its square-free factors. The other roots of `g` come in pairs
//! `r, 1/r`, one outside for each.

use std::cmp::Ordering;

use zplane_poly::{Coeff, MaybeSigned, Poly, Q};

/// Divides out every factor `(z - c)`; returns the quotient and the multiplicity.
fn strip_root(p: &Poly<Q>, c: &Q) -> (Poly<Q>, usize) {
    let f = Poly::linear_root(c.clone());
    let mut p = p.clone();
    let mut k = 0;
    while p.degree().unwrap_or(0) > 0 && p.eval(c).is_zero() {
        p = p.div_exact(&f).unwrap_or_default();
        k += 1;
    }
    (p, k)
}

/// Sign variations of a Sturm chain at `x` (zeros skipped).
fn variations(chain: &[Poly<Q>], x: &Q) -> usize {
    let signs: Vec<Ordering> =
        chain.iter().filter_map(|s| s.eval(x).sign()).filter(|o| *o != Ordering::Equal).collect();
    signs.windows(2).filter(|w| w[0] != w[1]).count()
}

/// Distinct real roots of the square-free `f` in the open interval `(a, b)`,
/// where `f(a), f(b) != 0`.
fn sturm_count(f: &Poly<Q>, a: &Q, b: &Q) -> usize {
    let mut chain = vec![f.clone(), f.derivative()];
    while !chain[chain.len() - 1].is_zero() {
        let k = chain.len();
        let r = chain[k - 2].div_rem(&chain[k - 1]).map(|(_, r)| r).unwrap_or_default();
        if r.is_zero() {
            break;
        }
        chain.push(-r);
    }
    variations(&chain, a).saturating_sub(variations(&chain, b))
}

/// `G` with `g(z) = z^m G(z + 1/z)` for a palindromic `g` of degree `2m`.
fn in_x(g: &Poly<Q>) -> Poly<Q> {
    let m = g.degree().unwrap_or(0) / 2;
    // V_0 = 1 (the constant term), V_1 = x, V_2 = x^2 - 2, V_{k+1} = x V_k - V_{k-1}
    // with z^k + z^-k = V_k(x) for k >= 1.
    let x: Poly<Q> = Poly::x();
    let two = Poly::constant(Q::from_i64(2));
    let mut vk_prev = two; // z^0 + z^-0 = 2
    let mut vk = x.clone();
    let mut acc = Poly::constant(g.coeff(m));
    for k in 1..=m {
        acc += vk.scale(&g.coeff(m + k));
        let next = &(&x * &vk) - &vk_prev;
        vk_prev = vk;
        vk = next;
    }
    acc
}

/// The number of roots of the self-reciprocal `g` on the unit circle, with multiplicity.
pub(crate) fn circle_roots(g: &Poly<Q>) -> usize {
    let (g, a) = strip_root(g, &Q::from_i64(1));
    let (g, b) = strip_root(&g, &Q::from_i64(-1));
    if g.degree().unwrap_or(0) == 0 {
        return a + b;
    }
    let big_g = in_x(&g);
    let (lo, hi) = (Q::from_i64(-2), Q::from_i64(2));
    let inside: usize =
        big_g.square_free().iter().map(|(f, mult)| mult * sturm_count(f, &lo, &hi)).sum();
    a + b + 2 * inside
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::q;

    #[test]
    fn counts_circle_roots_of_self_reciprocal_factors() {
        assert_eq!(circle_roots(&q("z^2 + 1")), 2);
        assert_eq!(circle_roots(&q("(z^2 + 1)^2 (z - 1)(z + 1)")), 6);
        // z^2 - 2.5z + 1 = (z - 2)(z - 1/2): no root on the circle.
        assert_eq!(circle_roots(&q("z^2 - 2.5z + 1")), 0);
        // (z^2 - 1.2z + 1)(z^2 - 2.5z + 1)(z - 1)^2
        assert_eq!(circle_roots(&q("(z^2 - 1.2z + 1)(z^2 - 2.5z + 1)(z - 1)^2")), 4);
        assert_eq!(in_x(&q("z^2 + 1")).to_string(), "z");
    }
}
