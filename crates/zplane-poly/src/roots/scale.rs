//! Exact power-of-two scaling of the variable and the coefficients from the
//! Newton polygon, and its splitting where the root moduli span more than
//! one solve takes (see [`solve_scaled`]).

use super::horner::modulus;
use super::{C64, Root, RootOptions, solve_unit, sort_roots};
use crate::error::PolyError;

/// A binary exponent `e` with `2^e <= |c| < 2^(e+1)` roughly (`|c|` finite,
/// non-zero): `⌊log2 |c|⌋` read from the larger part's exponent bits.
pub(super) fn exponent_of(c: C64) -> i64 {
    let m = c.re.abs().max(c.im.abs());
    if m == 0.0 {
        return 0;
    }
    let bits = ((m.to_bits() >> 52) & 0x7ff) as i64;
    if bits == 0 {
        // Subnormal: scale up first.
        return exponent_of(c * 2f64.powi(64)) - 64;
    }
    bits - 1023
}

/// `c · 2^e`, exactly unless the result overflows (infinite) or leaves the
/// normal range (then rounded, or 0).
pub(super) fn ldexp(c: C64, e: i64) -> C64 {
    let mut c = c;
    let mut e = e.clamp(-4000, 4000);
    while e != 0 {
        let step = e.clamp(-1000, 1000);
        c *= 2f64.powi(step as i32);
        e -= step;
    }
    c
}

/// Splits of the Newton polygon: a gap of at least this many bits between
/// the radii of two adjacent edges (`2^64 ≈ 1.8e19`) lets each side be
/// solved alone, the other side's coefficients perturbing its roots by a
/// relative `2^-64` at most, below rounding.
pub(super) const SPLIT_GAP_BITS: f64 = 64.0;

/// The largest spread (in bits) of the scaled coefficients on the hull that
/// one solve takes: the iteration's squared moduli stay far from overflow
/// and underflow (`2^±800`) when the smallest hull coefficient is at least
/// `2^-400` against the largest, 1.
pub(super) const RANGE_BITS: f64 = 400.0;

/// Solves `Σ c_k 2^(e_k) x^k = 0` (ascending, coefficients given as
/// mantissa and binary exponent, so that `1e±400` is representable),
/// grouping clusters as `opts` says. Always `n` roots counted with
/// multiplicity for degree `n`.
///
/// The variable and the coefficients are scaled by powers of two (exactly):
/// `x = 2^s y` with `s` from the Newton polygon of `log2 |a_k|` (the
/// geometric mean of the root-moduli bounds, so that the end coefficients
/// of the scaled polynomial are equal), and the coefficients by `2^-c` so
/// that the largest is near 1. Where the scaled hull spans more than
/// [`RANGE_BITS`] (roots of moduli `1e-300` and `1e150` together), the
/// polygon is split at its largest gap between adjacent edge radii if that
/// gap is at least [`SPLIT_GAP_BITS`], and each part (a sub-polynomial of
/// consecutive coefficients) is solved on its own scale.
///
/// # Errors
/// [`PolyError::RootOutOfRange`] if a root's modulus is beyond `f64`
/// (above the largest double, or a non-zero root below the smallest
/// subnormal); those of the iteration.
pub(crate) fn solve_scaled(
    a: &[(C64, i64)],
    real: bool,
    opts: &RootOptions,
) -> Result<Vec<Root>, PolyError> {
    let mut out = solve_windows(a, real, opts)?;
    sort_roots(&mut out);
    Ok(out)
}

/// [`solve_scaled`] before its sort: the roots at zero first, then each
/// window's roots in the order its solver gives them.
pub(crate) fn solve_windows(
    a: &[(C64, i64)],
    real: bool,
    opts: &RootOptions,
) -> Result<Vec<Root>, PolyError> {
    if a.iter().any(|(c, _)| !c.re.is_finite() || !c.im.is_finite()) {
        return Err(PolyError::NotFinite);
    }
    let k = a.iter().take_while(|(c, _)| c.re == 0.0 && c.im == 0.0).count();
    if k == a.len() {
        return Err(PolyError::ConstantPolynomial);
    }
    let mut out = Vec::new();
    if k > 0 {
        out.push(Root { value: C64::new(0.0, 0.0), multiplicity: k });
    }
    let a = &a[k..];
    if a.len() == 1 {
        return Ok(out);
    }
    // log2 |a_k| of the non-zero coefficients, and the upper hull.
    let logs: Vec<(usize, f64)> = a
        .iter()
        .enumerate()
        .filter(|(_, (c, _))| c.re != 0.0 || c.im != 0.0)
        .map(|(i, &(c, e))| {
            let x = exponent_of(c);
            (i, (modulus(ldexp(c, -x))).log2() + (x + e) as f64)
        })
        .collect();
    let hull = upper_hull(&logs);
    let mut windows = Vec::new();
    split_windows(&hull, &mut windows);
    for (v0, v1) in windows {
        let (k0, l0) = hull[v0];
        let (k1, l1) = hull[v1];
        // x = 2^s y equalizes the end coefficients of the window.
        let s = ((l0 - l1) / (k1 - k0) as f64).round() as i64;
        let c = hull[v0..=v1]
            .iter()
            .map(|&(k, l)| l + (s * k as i64) as f64)
            .fold(f64::NEG_INFINITY, f64::max)
            .round() as i64;
        let b: Vec<C64> = (k0..=k1).map(|k| ldexp(a[k].0, a[k].1 + s * k as i64 - c)).collect();
        for r in solve_unit(&b, real, opts)? {
            let v = ldexp(r.value, s);
            // Beyond the largest double, or a non-zero root (a_0 ≠ 0 here)
            // below the smallest: an error, not an infinite or zero root.
            let underflow = v.re == 0.0 && v.im == 0.0;
            if !v.re.is_finite() || !v.im.is_finite() || underflow {
                return Err(PolyError::RootOutOfRange);
            }
            out.push(Root { value: v, multiplicity: r.multiplicity });
        }
    }
    Ok(out)
}

/// The upper convex hull of `(k, log |a_k|)` (`points` ascending in `k`).
pub(super) fn upper_hull(points: &[(usize, f64)]) -> Vec<(usize, f64)> {
    let mut hull: Vec<(usize, f64)> = Vec::new();
    for &p in points {
        while hull.len() >= 2 {
            let (o, b) = (hull[hull.len() - 2], hull[hull.len() - 1]);
            let cross =
                (b.0 as f64 - o.0 as f64) * (p.1 - o.1) - (b.1 - o.1) * (p.0 as f64 - o.0 as f64);
            if cross >= 0.0 {
                hull.pop();
            } else {
                break;
            }
        }
        hull.push(p);
    }
    hull
}

/// The windows of hull vertices `(first, last)` solved separately (see
/// [`solve_scaled`]): the whole hull, split recursively at its largest gap
/// while a window's scaled spread exceeds [`RANGE_BITS`] and that gap is at
/// least [`SPLIT_GAP_BITS`].
pub(super) fn split_windows(hull: &[(usize, f64)], out: &mut Vec<(usize, usize)>) {
    fn go(hull: &[(usize, f64)], v0: usize, v1: usize, out: &mut Vec<(usize, usize)>) {
        let slope = |i: usize| (hull[i + 1].1 - hull[i].1) / (hull[i + 1].0 - hull[i].0) as f64;
        let (k0, l0) = hull[v0];
        let (k1, l1) = hull[v1];
        let s = (l0 - l1) / (k1 - k0) as f64;
        let spread = hull[v0..=v1]
            .iter()
            .map(|&(k, l)| l + s * k as f64 - (l0 + s * k0 as f64))
            .fold(0.0, f64::max);
        // The gap at an inner vertex: the slope drop across it.
        let best =
            (v0 + 1..v1).map(|v| (v, slope(v - 1) - slope(v))).max_by(|x, y| x.1.total_cmp(&y.1));
        match best {
            Some((v, gap)) if spread > RANGE_BITS && gap >= SPLIT_GAP_BITS => {
                go(hull, v0, v, out);
                go(hull, v, v1, out);
            }
            _ => out.push((v0, v1)),
        }
    }
    if hull.len() >= 2 {
        go(hull, 0, hull.len() - 1, out);
    }
}
