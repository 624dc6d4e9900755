//! Horner's rule with a running error bound (Higham, *Accuracy and
//! Stability of Numerical Algorithms*, 2nd ed., §5.1, Algorithm 5.1): the
//! crate's one error-bounded evaluation, at one point or several at a time,
//! for real or complex coefficients at real or complex points, and the
//! Newton ratios built on it. [`Poly::eval_with_bound`](crate::Poly::eval_with_bound)
//! is its public face.

use std::ops::{Add, Mul};

use super::C64;

/// A point type of [`horner_n`]: `f64` or [`C64`].
pub(crate) trait HornerPoint: Copy + Add<Output = Self> + Mul<Output = Self> {
    /// Zero.
    const ZERO: Self;
    /// The bound's factor per step over `u Σ (|x||y_{k+1}| + |y_k|)|x|^k`:
    /// in real arithmetic each step rounds a product (`u |x y|`) and a sum
    /// (`u |y|`), so 1 would do and 2 is taken; a complex product rounds by
    /// at most `√2 γ₂ |x||y|` (Higham, §3.6), so `2√2` would do and 4 is
    /// taken.
    const STEP: f64;
    /// `|re| + |im|`: no smaller than the modulus, without a square root.
    fn size(self) -> f64;
    /// The modulus.
    fn modulus(self) -> f64;
}

impl HornerPoint for f64 {
    const ZERO: f64 = 0.0;
    const STEP: f64 = 2.0;
    #[inline]
    fn size(self) -> f64 {
        self.abs()
    }
    #[inline]
    fn modulus(self) -> f64 {
        self.abs()
    }
}

impl HornerPoint for C64 {
    const ZERO: C64 = C64::new(0.0, 0.0);
    const STEP: f64 = 4.0;
    #[inline]
    fn size(self) -> f64 {
        self.re.abs() + self.im.abs()
    }
    #[inline]
    fn modulus(self) -> f64 {
        abs_fast(self)
    }
}

/// A coefficient type of [`horner_n`] at points `P`.
pub(crate) trait HornerCoeff<P: HornerPoint>: Copy {
    /// The coefficient as a point value.
    fn lift(self) -> P;
    /// `y x + self`, in as few operations as the types allow (a real
    /// coefficient adds to the real part only).
    fn mul_add(self, y: P, x: P) -> P;
}

impl HornerCoeff<f64> for f64 {
    #[inline]
    fn lift(self) -> f64 {
        self
    }
    #[inline]
    fn mul_add(self, y: f64, x: f64) -> f64 {
        y * x + self
    }
}

impl HornerCoeff<C64> for f64 {
    #[inline]
    fn lift(self) -> C64 {
        C64::new(self, 0.0)
    }
    #[inline]
    fn mul_add(self, y: C64, x: C64) -> C64 {
        C64::new(y.re * x.re - y.im * x.im + self, y.re * x.im + y.im * x.re)
    }
}

impl HornerCoeff<C64> for C64 {
    #[inline]
    fn lift(self) -> C64 {
        self
    }
    #[inline]
    fn mul_add(self, y: C64, x: C64) -> C64 {
        y * x + self
    }
}

/// Horner's rule at `N` points (`cs[l]` at `xs[l]`, ascending coefficients,
/// all of one length, at least 1): for each the value `p(x)`, the derivative
/// `p'(x)` and the running error bound of the value, `|fl(p(x)) - p(x)| <=
/// bound` to first order in `u = ε/2` (Higham, Algorithm 5.1: `μ = |y_n|/2`,
/// `μ ← |x| μ + |y_k|`, bound `u (2μ - |y_0|)` times
/// [`HornerPoint::STEP`], with `|·|` the [`HornerPoint::size`]). The `N`
/// recurrences are independent chains of dependent multiply-adds; run side
/// by side they hide each other's latency.
#[inline]
pub(crate) fn horner_n<P: HornerPoint, A: HornerCoeff<P>, const N: usize>(
    cs: [&[A]; N],
    xs: [P; N],
) -> [(P, P, f64); N] {
    let n = cs[0].len() - 1;
    let ax: [f64; N] = std::array::from_fn(|l| xs[l].modulus());
    let mut p: [P; N] = std::array::from_fn(|l| cs[l][n].lift());
    let mut d = [P::ZERO; N];
    let mut e: [f64; N] = std::array::from_fn(|l| p[l].size() * 0.5);
    for k in (0..n).rev() {
        for l in 0..N {
            d[l] = d[l] * xs[l] + p[l];
            p[l] = cs[l][k].mul_add(p[l], xs[l]);
            e[l] = e[l] * ax[l] + p[l].size();
        }
    }
    let u = f64::EPSILON * 0.5;
    std::array::from_fn(|l| (p[l], d[l], u * (2.0 * e[l] - p[l].size()).max(0.0) * P::STEP))
}

/// `p(z)`, `p'(z)` and the running error bound of `p(z)` ([`horner_n`] at one point).
pub(super) fn horner_d(a: &[C64], z: C64) -> (C64, C64, f64) {
    let [h] = horner_n([a], [z]);
    h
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

/// [`newton_ratio`] at two points, evaluated together ([`horner_n`]).
pub(super) fn newton_ratio2(a: &[C64], rev: &[C64], x: C64, y: C64) -> [(C64, bool); 2] {
    let n = a.len() - 1;
    let (c1, w1, inv1) = ratio_point(a, rev, x);
    let (c2, w2, inv2) = ratio_point(a, rev, y);
    let [h1, h2] = horner_n([c1, c2], [w1, w2]);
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
