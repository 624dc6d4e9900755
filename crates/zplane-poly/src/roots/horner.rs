//! Horner evaluation with a running error bound (Higham, Accuracy and
//! Stability of Numerical Algorithms, §5.1), one and two points at a time,
//! and the Newton ratios built on it.

use super::C64;

/// `p(z)`, `p'(z)` and the running error bound of Horner's rule for `p(z)`
/// (Higham, Accuracy and Stability, §5.1): `|fl(p(z)) - p(z)| <= err`.
pub(super) fn horner_d(a: &[C64], z: C64) -> (C64, C64, f64) {
    let n = a.len() - 1;
    let mut p = a[n];
    let mut d = C64::new(0.0, 0.0);
    // |z| without hypot (callers keep |z| <= 1 and coefficients near 1).
    let az = z.norm_sqr().sqrt();
    // |x| <= |re| + |im|: a cheaper bound than the modulus, without a square root.
    let l1 = |c: C64| c.re.abs() + c.im.abs();
    let mut e = l1(p) * 0.5;
    for k in (0..n).rev() {
        d = d * z + p;
        p = p * z + a[k];
        e = e * az + l1(p);
    }
    let u = f64::EPSILON * 0.5;
    (p, d, u * (2.0 * e - l1(p)).max(0.0) * 4.0)
}

/// `|c|`, without a `hypot` for a real `c`.
pub(super) fn modulus(c: C64) -> f64 {
    if c.im == 0.0 { c.re.abs() } else { abs_fast(c) }
}

/// `|c|` as `sqrt(re² + im²)` where the squares can neither overflow nor
/// underflow (the library `hypot` is several times slower), else `hypot`.
pub(super) fn abs_fast(c: C64) -> f64 {
    let m = c.re.abs().max(c.im.abs());
    if m > 1e-150 && m < 1e150 { c.norm_sqr().sqrt() } else { c.norm() }
}

/// [`horner_d`] at two points, `a` at `x` and `b` at `y` (equal lengths),
/// with the same operations: the two recurrences are independent, and
/// interleaved they hide each other's latency (Horner is one long chain of
/// dependent multiplications and additions).
pub(super) fn horner_d2(a: &[C64], x: C64, b: &[C64], y: C64) -> [(C64, C64, f64); 2] {
    let n = a.len() - 1;
    let l1 = |c: C64| c.re.abs() + c.im.abs();
    let (ax, ay) = (x.norm_sqr().sqrt(), y.norm_sqr().sqrt());
    let (mut p, mut q) = (a[n], b[n]);
    let (mut dp, mut dq) = (C64::new(0.0, 0.0), C64::new(0.0, 0.0));
    let (mut ep, mut eq) = (l1(p) * 0.5, l1(q) * 0.5);
    for k in (0..n).rev() {
        dp = dp * x + p;
        dq = dq * y + q;
        p = p * x + a[k];
        q = q * y + b[k];
        ep = ep * ax + l1(p);
        eq = eq * ay + l1(q);
    }
    let u = f64::EPSILON * 0.5;
    [(p, dp, u * (2.0 * ep - l1(p)).max(0.0) * 4.0), (q, dq, u * (2.0 * eq - l1(q)).max(0.0) * 4.0)]
}

/// Where [`newton_ratio`] runs Horner for `z`: on `a` at `z` inside the unit
/// disk, on the reversed coefficients at `w = 1/z` outside (no overflow).
pub(super) fn ratio_point<'c>(a: &'c [C64], rev: &'c [C64], z: C64) -> (&'c [C64], C64, bool) {
    if z.norm_sqr() <= 1.0 { (a, z, false) } else { (rev, z.inv(), true) }
}

/// The Newton ratio and the rounding-level test from Horner's `(value,
/// derivative, error bound)` at the point [`ratio_point`] chose.
pub(super) fn ratio_from(
    n: usize,
    w: C64,
    inverted: bool,
    (p, d, e): (C64, C64, f64),
) -> (C64, bool) {
    if !inverted {
        return (p / d, p.norm_sqr() <= e * e);
    }
    // p(z) = z^n q(w), p'(z) = z^(n-1) (n q(w) - w q'(w)).
    let ratio = C64::new(1.0, 0.0) / (w * (n as f64 - w * d / p));
    let q2 = p.norm_sqr();
    (if q2 == 0.0 { C64::new(0.0, 0.0) } else { ratio }, q2 <= e * e)
}

/// Horner on reversed coefficients at `w = 1/z`: returns the Newton ratio
/// `p(z)/p'(z)` and whether `z` is a root to rounding level.
pub(super) fn newton_ratio(a: &[C64], rev: &[C64], z: C64) -> (C64, bool) {
    let (c, w, inverted) = ratio_point(a, rev, z);
    ratio_from(a.len() - 1, w, inverted, horner_d(c, w))
}

/// [`newton_ratio`] at two points, evaluated together ([`horner_d2`]).
pub(super) fn newton_ratio2(a: &[C64], rev: &[C64], x: C64, y: C64) -> [(C64, bool); 2] {
    let n = a.len() - 1;
    let (c1, w1, inv1) = ratio_point(a, rev, x);
    let (c2, w2, inv2) = ratio_point(a, rev, y);
    let [h1, h2] = horner_d2(c1, w1, c2, w2);
    [ratio_from(n, w1, inv1, h1), ratio_from(n, w2, inv2, h2)]
}

/// `p'(z)` by Horner (no error bound).
pub(super) fn derivative_at(a: &[C64], z: C64) -> C64 {
    let n = a.len() - 1;
    let mut p = a[n];
    let mut d = C64::new(0.0, 0.0);
    for k in (1..n).rev() {
        d = d * z + p;
        p = p * z + a[k];
    }
    d * z + p
}
