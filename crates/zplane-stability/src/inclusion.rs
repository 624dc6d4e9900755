//! Certified root counts from inclusion discs around approximate roots.
//!
//! Given distinct points `z_1, …, z_n` (the numeric roots of the rounded
//! polynomial) and the exact polynomial `P` of degree `n` with leading
//! coefficient `a_n`, Lagrange interpolation at the `z_i` gives
//! `P/a_n = ∏ (x - z_j) + Σ W_i ∏_{j≠i} (x - z_j)` with the Weierstrass
//! corrections `W_i = P(z_i) / (a_n ∏_{j≠i} (z_i - z_j))`, which is the
//! characteristic polynomial of `D - w 1ᵀ` (`D = diag(z_i)`): the roots of
//! `P` are that matrix's eigenvalues, with multiplicity. Row `i` of the
//! matrix has the Gerschgorin disc of centre `z_i - W_i` and radius
//! `(n - 1)|W_i|`, inside `|x - z_i| ≤ n |W_i|`. When no such disc meets the
//! unit circle, the union of the discs inside it is disjoint from the union
//! of those outside, so by Gerschgorin's theorem it holds exactly as many
//! roots as it has discs: the count of roots outside is the number of discs
//! outside, with none on the circle (Braess and Hadeler's form of the
//! Weierstrass inclusion; e.g. Petković, *Point Estimation of Root Finding
//! Methods*, 2008, §3.1).
//!
//! Everything is evaluated in `f64` with rigorous upper bounds: `|P(z_i)|`
//! by Horner's rule with a running error bound (each complex product within
//! `3 · 2^-52` of its modulus, each sum within `2^-52`, underflow an
//! absolute `2^-1074` per operation, and a final factor `1 + 32 n 2^-52` for
//! the rounding of the bound's own arithmetic), plus the coefficients' own
//! rounding errors; the products `∏ |z_i - z_j|^2` from below (each squared
//! difference within `4 · 2^-53` relative when it is at least `2^-600`,
//! otherwise the count abstains). Values are kept as `f64` times a power of
//! two so that `|z|^1000` neither overflows nor underflows. Any overflow, a
//! non-finite value, a failed root iteration or a disc meeting the circle
//! gives `None`, and the caller moves on to the fixed-point recursion.
//!
//! Cost: one Aberth solve (`O(n²)` per sweep) and `O(n²)` for the discs: at
//! degree 1000 tens of milliseconds where the fixed-point Jury recursion
//! multiplies integers of some 2000 bits half a million times.

use num_complex::Complex64 as C64;
use zplane_poly::{Poly, RootMethod, RootOptions, Tol};

use crate::coeff::F64e;

/// Twice the unit roundoff: one rounding changes a value by at most `U/2`
/// relative (`U` bounds it with room for the bound's own rounding).
const U: f64 = f64::EPSILON;
/// The smallest subnormal: the absolute error of one rounded product that
/// underflows.
const ETA: f64 = f64::MIN_POSITIVE * f64::EPSILON;
/// The most Aberth sweeps spent before abstaining (a random square-free
/// polynomial of degree 1000 needs some 15; multiple or tightly clustered
/// roots converge slowly and are better left to the next stage).
const MAX_SWEEPS: usize = 80;

/// A non-negative number `m · 2^e` kept in the normal `f64` range.
#[derive(Clone, Copy, Debug)]
struct Scaled {
    m: f64,
    e: i32,
}

/// `2^k` for `|k| ≤ 1000`.
fn pow2(k: i32) -> f64 {
    2f64.powi(k)
}

/// The roots of `asc` (scaled coefficients with their rounding bounds,
/// ascending, leading coefficient non-zero) outside the unit circle, when
/// every inclusion disc avoids the circle; `None` otherwise.
pub(crate) fn outside_by_inclusion(asc: &[F64e]) -> Option<usize> {
    let n = asc.len().checked_sub(1)?;
    if n == 0 {
        return Some(0);
    }
    let lead = asc[n];
    // |a_n| from below; an uncertain leading coefficient decides nothing.
    let lead_low = (lead.v.abs() - lead.e) * (1.0 - U);
    // (NaN compares false: an invalid bound abstains too.)
    let valid = lead_low > 0.0 && asc.iter().all(|c| c.v.is_finite() && c.e.is_finite());
    if !valid {
        return None;
    }
    let values: Vec<f64> = asc.iter().map(|c| c.v).collect();
    let opts = RootOptions {
        method: RootMethod::Aberth,
        cluster: Tol::exact(),
        max_iter: MAX_SWEEPS,
        polish: true,
    };
    let roots = Poly::from_ascending(values).roots_with(&opts).ok()?;
    let mut z: Vec<C64> = Vec::with_capacity(n);
    for r in &roots {
        z.extend(std::iter::repeat_n(r.value, r.multiplicity));
    }
    if z.len() != n {
        return None;
    }
    let mut outside = 0;
    for (i, &zi) in z.iter().enumerate() {
        let p = eval_bound(asc, zi)?;
        let d = distances_low(&z, i)?;
        // |W_i| <= p / (lead_low sqrt(d)); d's exponent is a multiple of
        // 512, so the square root splits. Rounded up: four roundings.
        let wm = p.m / (lead_low * d.m.sqrt()) * (1.0 + 4.0 * U);
        let we = p.e - d.e / 2;
        if !wm.is_finite() || we > 1000 {
            return None;
        }
        let w = if we < -1000 { ETA } else { wm * pow2(we) + ETA };
        let r = n as f64 * w * (1.0 + 2.0 * U);
        let m = zi.norm();
        if !(r.is_finite() && m.is_finite()) {
            return None;
        }
        if (m + r) * (1.0 + 4.0 * U) < 1.0 {
            continue;
        }
        if (m * (1.0 - 4.0 * U) - r * (1.0 + 4.0 * U)) * (1.0 - 2.0 * U) > 1.0 {
            outside += 1;
            continue;
        }
        return None;
    }
    Some(outside)
}

/// An upper bound on `|P(z)|` for the exact polynomial within `asc`'s
/// bounds, by Horner's rule with a running error bound, scaled by powers of
/// two (exactly) when the partial sums grow past `2^512`.
fn eval_bound(asc: &[F64e], z: C64) -> Option<Scaled> {
    let n = asc.len() - 1;
    let az = z.norm() * (1.0 + U);
    let top = asc[n];
    let mut s = C64::new(top.v, 0.0);
    // The bound on |s 2^e - exact partial sum| / 2^e.
    let mut err = top.e;
    let mut e: i32 = 0;
    for c in asc[..n].iter().rev() {
        let t = s * z;
        let (cv, ce) = if e == 0 {
            (c.v, c.e)
        } else {
            // c 2^-e: exact unless it falls below the normal range.
            let f = pow2(-e);
            (c.v * f, c.e * f + ETA)
        };
        let next = C64::new(t.re + cv, t.im);
        let sn = next.norm();
        err = err * az + 3.0 * U * s.norm() * az + U * sn + ce + 16.0 * ETA;
        s = next;
        while s.norm() > pow2(512) || err > pow2(512) {
            // Exact but for parts that fall below the normal range.
            s *= pow2(-512);
            err = err * pow2(-512) + 4.0 * ETA;
            e += 512;
        }
        if !(s.re.is_finite() && s.im.is_finite() && err.is_finite()) || e > 1 << 20 {
            return None;
        }
    }
    let m = (s.norm() * (1.0 + U) + err * (1.0 + 32.0 * n as f64 * U)) * (1.0 + 2.0 * U);
    m.is_finite().then_some(Scaled { m, e })
}

/// A lower bound on `∏_{j≠i} |z_i - z_j|^2`, or `None` when a squared
/// difference leaves `[2^-600, 2^600]` (two approximations too close to
/// separate, or moduli too far apart).
fn distances_low(z: &[C64], i: usize) -> Option<Scaled> {
    let zi = z[i];
    let (lo, hi) = (pow2(-600), pow2(600));
    let mut m = 1.0f64;
    let mut e: i32 = 0;
    for (j, &zj) in z.iter().enumerate() {
        if j == i {
            continue;
        }
        let q = (zi - zj).norm_sqr();
        if !(lo..=hi).contains(&q) {
            return None;
        }
        m *= q;
        while m > pow2(256) {
            m *= pow2(-512);
            e += 512;
        }
        while m < pow2(-256) {
            m *= pow2(512);
            e -= 512;
        }
    }
    // Each factor within (1 + U/2)^3 of the true squared distance, each
    // product one rounding more.
    let n = z.len() as f64;
    Some(Scaled { m: m * (1.0 - 4.0 * n * U), e })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn exact(asc: &[f64]) -> Vec<F64e> {
        asc.iter().map(|&v| F64e::exact(v)).collect()
    }

    #[test]
    fn counts_well_separated_roots() {
        // (z - 2)(z - 0.5)(z + 0.25) = z^3 - 2.25z^2 + 0.375z + 0.25 (by hand).
        assert_eq!(outside_by_inclusion(&exact(&[0.25, 0.375, -2.25, 1.0])), Some(1));
        // z^2 + 0.25: roots ±0.5j, inside.
        assert_eq!(outside_by_inclusion(&exact(&[0.25, 0.0, 1.0])), Some(0));
        // 4z^2 - 1 scaled by any leading factor: roots ±1/2.
        assert_eq!(outside_by_inclusion(&exact(&[-3.0, 0.0, 12.0])), Some(0));
    }

    #[test]
    fn abstains_on_the_circle_and_on_double_roots() {
        // (z - 1)(z - 0.5): a root on the circle, every disc around it meets it.
        assert_eq!(outside_by_inclusion(&exact(&[0.5, -1.5, 1.0])), None);
        // (z - 0.5)^2 (z - 2): the double root's approximations are some
        // 1e-8 apart, their discs of about that size; the count is still
        // decided when they stay off the circle, and never wrong.
        let r = outside_by_inclusion(&exact(&[-0.5, 2.25, -3.0, 1.0]));
        assert!(r.is_none() || r == Some(1), "{r:?}");
        // A coefficient known only within a bound that could make the
        // leading coefficient vanish.
        let asc = [F64e::exact(0.5), F64e { v: 1e-20, e: 1e-19 }];
        assert_eq!(outside_by_inclusion(&asc), None);
    }
}
