//! Compensated (twice-the-working-precision) Horner evaluation (Graillat,
//! Langlois, Louvet) from error-free transformations, and the
//! componentwise backward error of a computed root.

use num_complex::Complex64;

use super::C64;
use super::horner::{abs_fast, modulus};

pub(super) fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// Veltkamp's split `a = hi + lo` with 26-bit halves (exact barring overflow).
pub(super) fn split(a: f64) -> (f64, f64) {
    let c = 134_217_729.0 * a; // 2^27 + 1
    let hi = c - (c - a);
    (hi, a - hi)
}

/// `a b = p + e` exactly (Dekker's product: plain arithmetic, since `mul_add`
/// is a library call on targets built without hardware FMA; the split is
/// exact below `2^995`, and `mul_add` takes over above).
pub(super) fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    if a.abs() > TWO_PROD_BIG || b.abs() > TWO_PROD_BIG {
        return (p, a.mul_add(b, -p));
    }
    two_prod_split(a, b, split(b))
}

/// Above this the split could overflow.
pub(super) const TWO_PROD_BIG: f64 = 1e295;

/// [`two_prod`] with `b` already split (`|a|, |b|` below [`TWO_PROD_BIG`]).
pub(super) fn two_prod_split(a: f64, b: f64, (bh, bl): (f64, f64)) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    (p, al * bl - (((p - ah * bh) - al * bh) - ah * bl))
}

/// `Σ a_k z^k` (ascending `a`) by compensated Horner (Graillat, Langlois,
/// Louvet): as accurate as Horner in twice the working precision, then
/// rounded. Zero for empty `a`.
///
/// # Examples
/// ```
/// use num_complex::Complex64;
/// use zplane_poly::roots::eval_compensated;
/// // (z - 1)^3 near its root, where plain Horner loses every digit.
/// let c = |x: f64| Complex64::new(x, 0.0);
/// let a = [c(-1.0), c(3.0), c(-3.0), c(1.0)];
/// let v = eval_compensated(&a, c(1.0 + 1e-5));
/// assert!((v.re - 1e-15).abs() < 1e-20);
/// ```
#[must_use]
pub fn eval_compensated(a: &[C64], z: C64) -> C64 {
    if a.is_empty() {
        return C64::new(0.0, 0.0);
    }
    let n = a.len() - 1;
    let (mut sr, mut si) = (a[n].re, a[n].im);
    let (mut cr, mut ci) = (0.0, 0.0);
    // z is split once; each product then splits only the running value.
    let big = z.re.abs() > TWO_PROD_BIG || z.im.abs() > TWO_PROD_BIG;
    let (zr, zi) = (split(z.re), split(z.im));
    let prod = |x: f64, y: f64, ys: (f64, f64)| {
        if big || x.abs() > TWO_PROD_BIG { two_prod(x, y) } else { two_prod_split(x, y, ys) }
    };
    for k in (0..n).rev() {
        // (sr + i si)(zr + i zi) + a_k, with every rounding error kept.
        let (p1, e1) = prod(sr, z.re, zr);
        let (p2, e2) = prod(si, z.im, zi);
        let (p3, e3) = prod(sr, z.im, zi);
        let (p4, e4) = prod(si, z.re, zr);
        let (t1, f1) = two_sum(p1, -p2);
        let (t2, f2) = two_sum(p3, p4);
        let (u1, g1) = two_sum(t1, a[k].re);
        let (u2, g2) = two_sum(t2, a[k].im);
        let er = e1 - e2 + f1 + g1;
        let ei = e3 + e4 + f2 + g2;
        let ncr = cr * z.re - ci * z.im + er;
        let nci = cr * z.im + ci * z.re + ei;
        cr = ncr;
        ci = nci;
        sr = u1;
        si = u2;
    }
    C64::new(sr + cr, si + ci)
}

/// The componentwise backward error of `z` as a root of `Σ a_k x^k`:
/// `|p(z)| / Σ |a_k| |z|^k`, with `p(z)` evaluated by compensated Horner.
///
/// # Examples
/// ```
/// use num_complex::Complex64;
/// use zplane_poly::roots::backward_error;
/// let a = [Complex64::new(-2.0, 0.0), Complex64::new(1.0, 0.0)]; // z - 2
/// assert_eq!(backward_error(&a, Complex64::new(2.0, 0.0)), 0.0);
/// ```
#[must_use]
pub fn backward_error(a: &[Complex64], z: Complex64) -> f64 {
    if a.is_empty() {
        return 0.0;
    }
    let p = eval_compensated(a, z);
    let az = abs_fast(z);
    let mut s = 0.0;
    for c in a.iter().rev() {
        // Real coefficients (the common case) without a hypot each.
        s = s * az + modulus(*c);
    }
    if s == 0.0 { 0.0 } else { abs_fast(p) / s }
}

/// `Σ a_k x^k` for real `a` and `x` by compensated Horner (Graillat, Langlois,
/// Louvet), as accurate as Horner in twice the working precision.
pub(super) fn eval_compensated_real(a: &[f64], x: f64) -> f64 {
    let n = a.len() - 1;
    let mut s = a[n];
    let mut c = 0.0;
    if x.abs() > TWO_PROD_BIG {
        for k in (0..n).rev() {
            let (p, e) = two_prod(s, x);
            let (t, f) = two_sum(p, a[k]);
            c = c * x + (e + f);
            s = t;
        }
        return s + c;
    }
    let xs = split(x);
    for k in (0..n).rev() {
        let (p, e) = if s.abs() > TWO_PROD_BIG { two_prod(s, x) } else { two_prod_split(s, x, xs) };
        let (t, f) = two_sum(p, a[k]);
        c = c * x + (e + f);
        s = t;
    }
    s + c
}
