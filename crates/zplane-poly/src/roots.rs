//! Numeric roots with multiplicities.
//!
//! # Methods
//! * **Exact coefficients** (`C::EXACT`, for example [`Q`]): multiplicities are
//!   split exactly first (square-free decomposition), exact rational roots are
//!   found exactly (for [`Q`]: by exact real-root isolation and the rational
//!   root theorem, see [`Poly::exact_roots`]), and only the remaining
//!   square-free factors are solved numerically, so every multiplicity is
//!   exact.
//! * **Float coefficients**: the Aberth–Ehrlich simultaneous iteration
//!   ([`RootMethod::Aberth`], the default at every degree) started from the
//!   Newton polygon of the coefficient moduli (Bini's initial guesses), in
//!   Gauss–Seidel order with Horner run for two roots at a time (independent
//!   recurrences that hide each other's latency), with a backward-error
//!   stopping test — or, once a root's correction is below `1e-7 |z|` and at
//!   least squares the previous one (cubic convergence of a simple root), an
//!   early stop that leaves the last digits to the polish — then one Newton
//!   correction per root with a compensated (twice-the-working-precision)
//!   evaluation. For real coefficients the iteration runs on one member of
//!   each conjugate pair (the conjugate's Aberth term added analytically, one
//!   Horner pass and one correction for both), from conjugate-symmetric start
//!   points (the roots of each Newton polygon edge's dominant binomial, the
//!   real ones iterated in real arithmetic); a pair whose correction reaches
//!   the real axis is released to the general iteration, which finds the
//!   real roots (see the private
//!   module `real_aberth`; the general iteration from Bini's start points is
//!   the fallback if this one does not converge in 60 sweeps or two
//!   approximations meet; above degree 500 the general iteration runs
//!   directly, the pair iteration having met that case at degree 1000). A
//!   root next to the real axis is then polished in real arithmetic and kept
//!   real when that is a root to rounding level, and a conjugate pair is
//!   polished once. It costs `O(n²)` per sweep against `O(n³)` for a dense
//!   eigen solve and was faster and at
//!   least as accurate at every degree measured (10 to 1000, see
//!   `benches/poly.rs`). The balanced companion matrix
//!   ([`RootMethod::Companion`]: Parlett–Reinsch balancing, then faer's dense
//!   eigenvalues, then the same Newton correction) is the fallback when
//!   Aberth does not converge, and can be asked for explicitly.
//! * Roots of a float polynomial that agree within [`RootOptions::cluster`]
//!   and whose centroid is a root to rounding level are grouped into one
//!   [`Root`] with a multiplicity; this is a floating-point judgement and is
//!   documented as such. Real coefficients give exactly real roots and exact
//!   conjugate pairs.
//! * A polynomial in `z^-1` ([`Var::ZInv`]) is solved for `z`: its roots are
//!   those of `z^n P(z^-1)`, the textbook's reading of
//!   `1 - 3/4 z^-1 + 1/8 z^-2 = 0`.

use std::fmt;

use num_complex::Complex64;

use crate::coeff::{FieldCoeff, Q, ToComplex, Tol};
use crate::error::PolyError;
use crate::poly::{Poly, Var};

mod real_aberth;

type C64 = Complex64;

/// A root with its multiplicity.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// let p: Poly<Q> = "(z - 0.5)^3 (z + 2)".parse().unwrap();
/// let r = p.roots().unwrap();
/// assert_eq!(r.len(), 2);
/// assert_eq!(r[0].multiplicity, 3);
/// assert_eq!(r[0].to_string(), "0.5 (×3)");
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Root {
    /// The root.
    pub value: Complex64,
    /// How many times it is a root (at least 1).
    pub multiplicity: usize,
}

/// Which numeric method solves a float polynomial.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum RootMethod {
    /// Aberth–Ehrlich at every degree, falling back to the companion matrix
    /// if it does not converge.
    #[default]
    Auto,
    /// Aberth–Ehrlich simultaneous iteration only.
    Aberth,
    /// Eigenvalues of the balanced companion matrix (faer), polished.
    Companion,
}

/// Options of [`Poly::roots_with`].
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, RootMethod, RootOptions};
/// let p = Poly::from_descending([1.0, -2.4, 1.0, -0.4]);
/// let opts = RootOptions { method: RootMethod::Companion, ..Default::default() };
/// let r = p.roots_with(&opts).unwrap();
/// assert!((r[0].value.re - 2.0).abs() < 1e-14);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct RootOptions {
    /// The numeric method.
    pub method: RootMethod,
    /// The crate's one clustering rule. Two computed roots `u`, `v` are
    /// candidates for one multiple root when
    /// `|u - v| <= cluster.abs + cluster.rel * max(|u|, |v|)` (single
    /// linkage); a candidate cluster of `m` roots is accepted only if its
    /// centroid, refined by Newton's method as a simple root of `p^(m-1)`,
    /// is itself a root of `p` to rounding level (componentwise backward
    /// error at most `64 n ε`); the refined centroid is the reported root.
    /// Default ([`CLUSTER_TOL`]): `abs = 0`, `rel = 2e-2` — a root of
    /// multiplicity `m` of rounded coefficients splits by about
    /// `ε^(1/m) |r|` (`2.5e-3` for `m = 6`, `1e-2` for `m = 8`), so the
    /// candidates take in multiplicities up to about 8, and the
    /// backward-error test, not the distance, decides. [`Tol::exact`] turns
    /// grouping off.
    pub cluster: Tol,
    /// Maximal number of Aberth sweeps.
    pub max_iter: usize,
    /// Whether to apply the final Newton correction with compensated evaluation.
    pub polish: bool,
}

/// The default candidate distance of the clustering rule (see
/// [`RootOptions::cluster`]).
pub const CLUSTER_TOL: Tol = Tol { abs: 0.0, rel: 2e-2 };

/// Whether two of the computed roots `z` are candidates for one multiple
/// root under the clustering rule's distance `tol` (see
/// [`RootOptions::cluster`]): the test a caller runs before deciding
/// multiplicities another way (for example exactly).
///
/// # Examples
/// ```
/// use num_complex::Complex64;
/// use zplane_poly::roots::{CLUSTER_TOL, has_cluster_candidates};
/// let c = |x: f64| Complex64::new(x, 0.0);
/// assert!(has_cluster_candidates(&[c(1.0), c(1.003), c(-2.0)], CLUSTER_TOL));
/// assert!(!has_cluster_candidates(&[c(1.0), c(1.5)], CLUSTER_TOL));
/// ```
#[must_use]
pub fn has_cluster_candidates(z: &[Complex64], tol: Tol) -> bool {
    let size: Vec<f64> = z.iter().map(|&x| abs_fast(x)).collect();
    for i in 0..z.len() {
        for j in i + 1..z.len() {
            let r = tol.abs + tol.rel * size[i].max(size[j]);
            if (z[i] - z[j]).norm_sqr() <= r * r {
                return true;
            }
        }
    }
    false
}

impl Default for RootOptions {
    fn default() -> Self {
        RootOptions { method: RootMethod::Auto, cluster: CLUSTER_TOL, max_iter: 200, polish: true }
    }
}

impl<C: ToComplex + FieldCoeff> Poly<C> {
    /// Numeric roots with multiplicities, sorted by decreasing real part, then
    /// decreasing imaginary part.
    ///
    /// Exact kinds split multiplicities exactly first (square-free
    /// decomposition); for [`Q`] exact rational roots are found exactly and
    /// only the factors without rational roots are solved numerically (see
    /// [`Poly::exact_roots`]). Floats use [`RootOptions::default`] (see
    /// [`roots_with`](Poly::<f64>::roots_with)). A polynomial in `z^-1` is
    /// solved for `z`. A non-zero constant has no roots.
    ///
    /// # Errors
    /// [`PolyError::ConstantPolynomial`] for the zero polynomial (every point
    /// is a root), [`PolyError::NotFinite`] for a NaN or infinite coefficient,
    /// [`PolyError::NoConvergence`] if neither numeric method converges.
    ///
    /// # Examples
    /// Example 4.3.11 of the textbook, the poles of `z^3 - 2.4z^2 + z - 0.4`:
    /// ```
    /// use zplane_poly::{roots::display_roots, Poly, Q};
    /// let d: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
    /// let r = d.roots().unwrap();
    /// assert_eq!(display_roots(&r).to_string(), "2, 0.2 ± 0.4j");
    /// ```
    ///
    /// # Accuracy
    /// Float roots have a componentwise backward error of a few units of
    /// rounding: `|p(r)| <= c ε Σ|a_k||r|^k` with `c` small (below 50 in
    /// every test up to degree 100, so below `1e-14`). A simple root's
    /// relative forward error is then at most `8 ε κ(r)`, with
    /// `κ(r) = Σ|a_k||r|^k / (|r| |p'(r)|)` its condition number (checked
    /// for degree 20 with conjugate roots on circles of radius 0.5 to 0.99,
    /// where `κ` reaches `1e5` and the error `1.4e-10`). A root of
    /// multiplicity `m` of a float polynomial is only determined to about
    /// `ε^(1/m)`; exact input avoids that by splitting multiplicities exactly.
    pub fn roots(&self) -> Result<Vec<Root>, PolyError> {
        let p = self.in_z();
        if p.is_zero() {
            return Err(PolyError::ConstantPolynomial);
        }
        if let Some(q) = p.as_rational() {
            return Ok(q.try_exact_roots()?.to_roots());
        }
        let real = p.coeffs().iter().all(|a| a.to_complex().im == 0.0);
        if !C::EXACT {
            return solve_complex(&p.to_complex_coeffs(), real, &RootOptions::default());
        }
        let (k, p) = p.strip_zero_roots();
        let mut out = Vec::new();
        if k > 0 {
            out.push(Root { value: C64::new(0.0, 0.0), multiplicity: k });
        }
        let opts = RootOptions { cluster: Tol::exact(), ..Default::default() };
        for (f, m) in p.square_free() {
            for r in solve_complex(&f.to_complex_coeffs(), real, &opts)? {
                out.push(Root { value: r.value, multiplicity: m * r.multiplicity });
            }
        }
        sort_roots(&mut out);
        Ok(out)
    }

    /// The polynomial whose roots are the values of `z`: `self` itself, or for
    /// a polynomial in `z^-1` the reversal `z^n P(z^-1)` (in `z`).
    pub(crate) fn in_z(&self) -> Poly<C> {
        if self.var() == Var::ZInv { self.reverse().with_var(Var::Z) } else { self.clone() }
    }
}

impl Poly<f64> {
    /// Numeric roots with stated options (method, clustering, polishing).
    ///
    /// # Errors
    /// As [`Poly::roots`].
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, RootOptions, Tol};
    /// // (z - 1)^2 (z + 1): the double root is grouped by the default options.
    /// let p = Poly::from_descending([1.0, -1.0, -1.0, 1.0]);
    /// let r = p.roots_with(&RootOptions::default()).unwrap();
    /// assert_eq!(r.len(), 2);
    /// assert_eq!(r[0].multiplicity, 2);
    /// // Without grouping the double root comes out as two close roots.
    /// let r = p.roots_with(&RootOptions { cluster: Tol::exact(), ..Default::default() }).unwrap();
    /// assert_eq!(r.len(), 3);
    /// ```
    pub fn roots_with(&self, opts: &RootOptions) -> Result<Vec<Root>, PolyError> {
        let p = self.in_z();
        if p.is_zero() {
            return Err(PolyError::ConstantPolynomial);
        }
        solve_complex(&p.to_complex_coeffs(), true, opts)
    }
}

impl Poly<Complex64> {
    /// Numeric roots with stated options (method, clustering, polishing).
    ///
    /// # Errors
    /// As [`Poly::roots`].
    ///
    /// # Examples
    /// ```
    /// use num_complex::Complex64;
    /// use zplane_poly::{Poly, RootOptions};
    /// let j = Complex64::new(0.0, 1.0);
    /// let p = Poly::from_roots(&[j, -2.0 * j]);
    /// let r = p.roots_with(&RootOptions::default()).unwrap();
    /// assert!((r[0].value - j).norm() < 1e-15);
    /// ```
    pub fn roots_with(&self, opts: &RootOptions) -> Result<Vec<Root>, PolyError> {
        let p = self.in_z();
        if p.is_zero() {
            return Err(PolyError::ConstantPolynomial);
        }
        let real = p.coeffs().iter().all(|a| a.im == 0.0);
        solve_complex(p.coeffs(), real, opts)
    }
}

/// Sorts by decreasing real part, then decreasing imaginary part.
pub(crate) fn sort_roots(r: &mut [Root]) {
    r.sort_by(|a, b| b.value.re.total_cmp(&a.value.re).then(b.value.im.total_cmp(&a.value.im)));
}

/// Solves `Σ a_k x^k = 0` (ascending, `a` non-empty with a non-zero last
/// entry), grouping clusters as `opts` says; see [`solve_scaled`].
pub(crate) fn solve_complex(
    a: &[C64],
    real: bool,
    opts: &RootOptions,
) -> Result<Vec<Root>, PolyError> {
    if a.iter().any(|c| !c.re.is_finite() || !c.im.is_finite()) {
        return Err(PolyError::NotFinite);
    }
    let a: Vec<(C64, i64)> = a.iter().map(|&c| (c, 0)).collect();
    solve_scaled(&a, real, opts)
}

/// A binary exponent `e` with `2^e <= |c| < 2^(e+1)` roughly (`|c|` finite,
/// non-zero): `⌊log2 |c|⌋` read from the larger part's exponent bits.
fn exponent_of(c: C64) -> i64 {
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
fn ldexp(c: C64, e: i64) -> C64 {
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
const SPLIT_GAP_BITS: f64 = 64.0;

/// The largest spread (in bits) of the scaled coefficients on the hull that
/// one solve takes: the iteration's squared moduli stay far from overflow
/// and underflow (`2^±800`) when the smallest hull coefficient is at least
/// `2^-400` against the largest, 1.
const RANGE_BITS: f64 = 400.0;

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
/// [`PolyError::RootOutOfRange`] if a root's modulus is beyond `f64`;
/// those of the iteration.
pub(crate) fn solve_scaled(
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
            if !v.re.is_finite() || !v.im.is_finite() {
                return Err(PolyError::RootOutOfRange);
            }
            out.push(Root { value: v, multiplicity: r.multiplicity });
        }
    }
    sort_roots(&mut out);
    Ok(out)
}

/// The upper convex hull of `(k, log |a_k|)` (`points` ascending in `k`).
fn upper_hull(points: &[(usize, f64)]) -> Vec<(usize, f64)> {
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
fn split_windows(hull: &[(usize, f64)], out: &mut Vec<(usize, usize)>) {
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

/// Solves `Σ a_k y^k = 0` for coefficients already scaled (the largest near
/// 1, the roots near the unit circle), `a_0 ≠ 0`, degree at least 1.
fn solve_unit(a: &[C64], real: bool, opts: &RootOptions) -> Result<Vec<Root>, PolyError> {
    let n = a.len() - 1;
    let mut z = match n {
        0 => Vec::new(),
        1 => vec![-a[0] / a[1]],
        _ => {
            let first = match opts.method {
                RootMethod::Companion => None,
                _ if real && n <= REAL_MAX_DEGREE => {
                    let ar: Vec<f64> = a.iter().map(|c| c.re).collect();
                    real_aberth::aberth_real(&ar, opts.max_iter.min(REAL_SWEEPS))
                        .or_else(|| aberth(a, opts.max_iter))
                }
                _ => aberth(a, opts.max_iter),
            };
            match (first, opts.method) {
                (Some(z), _) => z,
                (None, RootMethod::Aberth) => {
                    return Err(PolyError::NoConvergence { what: "aberth iteration" });
                }
                (None, _) => companion_roots(a, real)?,
            }
        }
    };
    if opts.polish && n > 1 {
        if real {
            polish_real(a, &mut z);
        } else {
            for zi in &mut z {
                *zi = newton_polish(a, *zi);
            }
        }
    }
    let mut found = cluster(a, &z, opts.cluster);
    if real {
        symmetrize(a, &mut found);
    }
    Ok(found)
}

/// Sweeps of the conjugate-pair iteration before falling back to the general one.
const REAL_SWEEPS: usize = 60;

/// The largest degree solved by the conjugate-pair iteration first: at degree
/// 1000 (both bench families) its approximations met and it handed over to
/// the general iteration, which then costs twice; up to 200 it was two times
/// faster than the general one and never handed over.
const REAL_MAX_DEGREE: usize = 500;

// ---------------------------------------------------------------- evaluation

/// `p(z)`, `p'(z)` and the running error bound of Horner's rule for `p(z)`
/// (Higham, Accuracy and Stability, §5.1): `|fl(p(z)) - p(z)| <= err`.
fn horner_d(a: &[C64], z: C64) -> (C64, C64, f64) {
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
fn modulus(c: C64) -> f64 {
    if c.im == 0.0 { c.re.abs() } else { abs_fast(c) }
}

/// `|c|` as `sqrt(re² + im²)` where the squares can neither overflow nor
/// underflow (the library `hypot` is several times slower), else `hypot`.
fn abs_fast(c: C64) -> f64 {
    let m = c.re.abs().max(c.im.abs());
    if m > 1e-150 && m < 1e150 { c.norm_sqr().sqrt() } else { c.norm() }
}

/// [`horner_d`] at two points, `a` at `x` and `b` at `y` (equal lengths),
/// with the same operations: the two recurrences are independent, and
/// interleaved they hide each other's latency (Horner is one long chain of
/// dependent multiplications and additions).
fn horner_d2(a: &[C64], x: C64, b: &[C64], y: C64) -> [(C64, C64, f64); 2] {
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
fn ratio_point<'c>(a: &'c [C64], rev: &'c [C64], z: C64) -> (&'c [C64], C64, bool) {
    if z.norm_sqr() <= 1.0 { (a, z, false) } else { (rev, z.inv(), true) }
}

/// The Newton ratio and the rounding-level test from Horner's `(value,
/// derivative, error bound)` at the point [`ratio_point`] chose.
fn ratio_from(n: usize, w: C64, inverted: bool, (p, d, e): (C64, C64, f64)) -> (C64, bool) {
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
fn newton_ratio(a: &[C64], rev: &[C64], z: C64) -> (C64, bool) {
    let (c, w, inverted) = ratio_point(a, rev, z);
    ratio_from(a.len() - 1, w, inverted, horner_d(c, w))
}

/// [`newton_ratio`] at two points, evaluated together ([`horner_d2`]).
fn newton_ratio2(a: &[C64], rev: &[C64], x: C64, y: C64) -> [(C64, bool); 2] {
    let n = a.len() - 1;
    let (c1, w1, inv1) = ratio_point(a, rev, x);
    let (c2, w2, inv2) = ratio_point(a, rev, y);
    let [h1, h2] = horner_d2(c1, w1, c2, w2);
    [ratio_from(n, w1, inv1, h1), ratio_from(n, w2, inv2, h2)]
}

fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// Veltkamp's split `a = hi + lo` with 26-bit halves (exact barring overflow).
fn split(a: f64) -> (f64, f64) {
    let c = 134_217_729.0 * a; // 2^27 + 1
    let hi = c - (c - a);
    (hi, a - hi)
}

/// `a b = p + e` exactly (Dekker's product: plain arithmetic, since `mul_add`
/// is a library call on targets built without hardware FMA; the split is
/// exact below `2^995`, and `mul_add` takes over above).
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    if a.abs() > TWO_PROD_BIG || b.abs() > TWO_PROD_BIG {
        return (p, a.mul_add(b, -p));
    }
    two_prod_split(a, b, split(b))
}

/// Above this the split could overflow.
const TWO_PROD_BIG: f64 = 1e295;

/// [`two_prod`] with `b` already split (`|a|, |b|` below [`TWO_PROD_BIG`]).
fn two_prod_split(a: f64, b: f64, (bh, bl): (f64, f64)) -> (f64, f64) {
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

/// `p'(z)` by Horner (no error bound).
fn derivative_at(a: &[C64], z: C64) -> C64 {
    let n = a.len() - 1;
    let mut p = a[n];
    let mut d = C64::new(0.0, 0.0);
    for k in (1..n).rev() {
        d = d * z + p;
        p = p * z + a[k];
    }
    d * z + p
}

/// The Newton correction of [`newton_polish`] for the roots of a real
/// polynomial, with the same acceptance rules and fewer compensated
/// evaluations:
/// * a root within its rounding-level neighbourhood of the real axis (the
///   test of `symmetrize`) is polished as a real number, in real compensated
///   arithmetic, and kept real if it is then a root to `8 ε` componentwise
///   backward error (the level at which `symmetrize` makes a root real);
///   otherwise it is polished as a complex root;
/// * a root in the upper half plane whose nearest lower root is its
///   conjugate to `√ε |z|` (the pairing distance of `symmetrize`) is polished
///   once and its partner set to the exact conjugate.
fn polish_real(a: &[C64], z: &mut [C64]) {
    let n = z.len();
    let ar: Vec<f64> = a.iter().map(|c| c.re).collect();
    let mut claimed = vec![false; n];
    // The last point tested and the answer: the test at `conj z` is the same
    // (Horner at a conjugate point gives conjugate values, the same moduli),
    // and conjugate pairs come next to each other.
    let mut last: Option<(C64, bool)> = None;
    for i in 0..n {
        let zi = z[i];
        let near = zi.im == 0.0
            || match last {
                Some((w, near)) if w == zi.conj() => near,
                _ => {
                    let near = near_real_axis(a, zi);
                    last = Some((zi, near));
                    near
                }
            };
        if near {
            if let Some(x) = real_polish(&ar, zi.re) {
                z[i] = C64::new(x, 0.0);
                claimed[i] = true;
            }
        }
    }
    for i in 0..n {
        if claimed[i] {
            continue;
        }
        claimed[i] = true;
        let zi = z[i];
        let partner = if zi.im > 0.0 {
            (0..n)
                .filter(|&j| !claimed[j] && z[j].im < 0.0)
                .map(|j| (j, (zi - z[j].conj()).norm_sqr()))
                .min_by(|x, y| x.1.total_cmp(&y.1))
                .filter(|&(_, d2)| d2 <= f64::EPSILON * zi.norm_sqr())
        } else {
            None
        };
        z[i] = newton_polish(a, zi);
        if let Some((j, _)) = partner {
            if z[i].im > 0.0 {
                claimed[j] = true;
                z[j] = z[i].conj();
            }
        }
    }
}

/// Whether `z` lies within the rounding-level pseudozero neighbourhood of
/// the real axis of a simple root (the test `symmetrize` applies).
fn near_real_axis(a: &[C64], z: C64) -> bool {
    let n = a.len() - 1;
    let (_, d, e) = horner_d(a, z);
    let ad = abs_fast(d);
    let radius = if ad > 0.0 { 4.0 * (e + f64::EPSILON * n as f64) / ad } else { f64::INFINITY };
    z.im.abs() <= radius.max(4.0 * f64::EPSILON * abs_fast(z))
}

/// One Newton correction of the real point `x` for the real polynomial `ar`
/// (ascending), with compensated evaluation, taken under the rules of
/// [`newton_polish`]; the result if it is a root to `8 ε` componentwise
/// backward error, else `None`.
fn real_polish(ar: &[f64], x: f64) -> Option<f64> {
    let accept = 8.0 * f64::EPSILON;
    let be = |x: f64, p: f64| {
        let ax = x.abs();
        let s = ar.iter().rev().fold(0.0, |s, c| s * ax + c.abs());
        if s == 0.0 { 0.0 } else { p.abs() / s }
    };
    let p0 = eval_compensated_real(ar, x);
    if p0 == 0.0 {
        return Some(x);
    }
    let n = ar.len() - 1;
    let mut d = ar[n] * n as f64;
    for k in (1..n).rev() {
        d = d * x + ar[k] * k as f64;
    }
    if d == 0.0 {
        return (be(x, p0) <= accept).then_some(x);
    }
    let x1 = x - p0 / d;
    if !x1.is_finite() {
        return (be(x, p0) <= accept).then_some(x);
    }
    // The quadratic tail of Newton's method at a simple root (as in
    // `newton_polish`): from a point already at the acceptance level, a step
    // below 1e-8 |x| lands closer to the root; taken without re-evaluating.
    if (x1 - x).abs() <= 1e-8 * x.abs() && be(x, p0) <= accept {
        return Some(x1);
    }
    let p1 = eval_compensated_real(ar, x1);
    let (x, p) =
        if p1.abs() < p0.abs() || (x1 - x).abs() <= 1e-8 * x.abs() { (x1, p1) } else { (x, p0) };
    (be(x, p) <= accept).then_some(x)
}

/// `Σ a_k x^k` for real `a` and `x` by compensated Horner (Graillat, Langlois,
/// Louvet), as accurate as Horner in twice the working precision.
fn eval_compensated_real(a: &[f64], x: f64) -> f64 {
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

fn newton_polish(a: &[C64], z: C64) -> C64 {
    let p0 = eval_compensated(a, z);
    if p0.norm_sqr() == 0.0 {
        return z;
    }
    let d = derivative_at(a, z);
    if d.norm_sqr() == 0.0 {
        return z;
    }
    let step = p0 / d;
    let z1 = z - step;
    if !z1.re.is_finite() || !z1.im.is_finite() {
        return z;
    }
    // A correction below 1e-8 |z| is the quadratic tail of Newton's method at
    // a simple root (a cluster or multiple root has a small p' and a large
    // step): taken without re-evaluating the residual.
    if step.norm_sqr() <= 1e-16 * z.norm_sqr() {
        return z1;
    }
    let p1 = eval_compensated(a, z1);
    if p1.norm_sqr() < p0.norm_sqr() { z1 } else { z }
}

// ---------------------------------------------------------------- Aberth–Ehrlich

/// The circles of the Newton polygon (Bini, Numer. Algorithms 13, 1996):
/// each edge of the upper convex hull of `(k, log |a_k|)` from `k_0` to
/// `k_1 = k_0 + m` gives `(k_0, m, u)`, `m` roots expected near the circle of
/// radius `u = (|a_{k_0}| / |a_{k_1}|)^(1/m)`. `moduli` are the `|a_k|`,
/// ascending.
fn hull_circles(moduli: impl Iterator<Item = f64>) -> Vec<(usize, usize, f64)> {
    let points: Vec<(usize, f64)> =
        moduli.enumerate().filter(|&(_, c)| c > 0.0).map(|(k, c)| (k, c.ln())).collect();
    upper_hull(&points)
        .windows(2)
        .map(|w| {
            let ((k0, l0), (k1, l1)) = (w[0], w[1]);
            let m = k1 - k0;
            (k0, m, ((l0 - l1) / m as f64).exp())
        })
        .collect()
}

/// Initial guesses on the circles of the Newton polygon ([`hull_circles`]),
/// `m` points evenly spaced on a circle, rotated by `2π k_0 / n + 0.7`.
fn initial_guesses(a: &[C64]) -> Vec<C64> {
    let n = a.len() - 1;
    let mut z = Vec::with_capacity(n);
    let sigma = 0.7;
    let tau = std::f64::consts::TAU;
    for (k0, m, u) in hull_circles(a.iter().map(|&c| modulus(c))) {
        for j in 0..m {
            let th = tau * j as f64 / m as f64 + tau * k0 as f64 / n as f64 + sigma;
            z.push(C64::from_polar(u, th));
        }
    }
    z
}

/// The Aberth–Ehrlich iteration in Gauss–Seidel form; `None` if some root
/// has not reached rounding-level backward error after `max_iter` sweeps.
fn aberth(a: &[C64], max_iter: usize) -> Option<Vec<C64>> {
    let n = a.len() - 1;
    let rev: Vec<C64> = a.iter().rev().copied().collect();
    let mut z = initial_guesses(a);
    let mut done = vec![false; n];
    // The squared relative size of each root's last correction.
    let mut prev_step = vec![f64::INFINITY; n];
    // The Aberth correction of root i from its Newton ratio; whether the
    // correction says the root has converged.
    let update = |z: &mut [C64], prev_step: &mut [f64], i: usize, ratio: C64| -> bool {
        let zi = z[i];
        let mut s = C64::new(0.0, 0.0);
        for (j, zj) in z.iter().enumerate() {
            if j != i {
                let d = zi - zj;
                let q = d.norm_sqr();
                if q > 0.0 {
                    s += d.conj() * (1.0 / q);
                }
            }
        }
        let w = ratio / (C64::new(1.0, 0.0) - ratio * s);
        if w.re.is_finite() && w.im.is_finite() {
            z[i] = zi - w;
            let rel = w.norm_sqr() / zi.norm_sqr();
            let prev = std::mem::replace(&mut prev_step[i], rel);
            // Below 1e-7 |z| and at least squaring the previous relative
            // correction (a simple root in its cubic convergence region; a
            // multiple root converges linearly and goes on to the residual
            // test): the next correction is below rounding.
            return rel <= 1e-14 && rel <= prev * prev;
        }
        false
    };
    for _ in 0..max_iter {
        let mut all = true;
        let mut i = 0;
        while i < n {
            if done[i] {
                i += 1;
                continue;
            }
            // Horner runs for two active roots at once; the corrections are
            // still applied one after the other (Gauss–Seidel: the second
            // root's sum sees the first root's new value), exactly as if
            // evaluated one at a time, since p(z_j) does not depend on z_i.
            let next = (i + 1..n).find(|&j| !done[j]);
            let (evals, last) = match next {
                Some(j) => {
                    let [ri, rj] = newton_ratio2(a, &rev, z[i], z[j]);
                    ([(i, ri), (j, rj)], j)
                }
                None => {
                    let ri = newton_ratio(a, &rev, z[i]);
                    ([(i, ri), (usize::MAX, ri)], i)
                }
            };
            for (k, (ratio, ok)) in evals {
                if k == usize::MAX {
                    continue;
                }
                if ok {
                    done[k] = true;
                } else {
                    all = false;
                    done[k] = update(&mut z, &mut prev_step, k, ratio);
                }
            }
            i = last + 1;
        }
        if all {
            return Some(z);
        }
    }
    if done.iter().all(|&d| d) { Some(z) } else { None }
}

// ---------------------------------------------------------------- companion matrix

/// Parlett–Reinsch balancing (radix 2, no permutation) of a dense matrix
/// stored row-major, in place: `D^-1 A D` with `D` diagonal powers of two,
/// which leaves the eigenvalues exactly unchanged.
fn balance<T: Copy + std::ops::MulAssign<f64>>(m: &mut [T], n: usize, abs: impl Fn(T) -> f64) {
    let radix = 2.0;
    let mut done = false;
    let mut sweeps = 0;
    while !done && sweeps < 100 {
        done = true;
        sweeps += 1;
        for i in 0..n {
            let (mut c, mut r) = (0.0, 0.0);
            for j in 0..n {
                if j != i {
                    c += abs(m[j * n + i]);
                    r += abs(m[i * n + j]);
                }
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let s = c + r;
            let mut f = 1.0;
            let mut g = r / radix;
            while c < g {
                f *= radix;
                c *= radix * radix;
            }
            g = r * radix;
            while c > g {
                f /= radix;
                c /= radix * radix;
            }
            if (c + r) / f < 0.95 * s {
                done = false;
                let gi = 1.0 / f;
                for j in 0..n {
                    m[i * n + j] *= gi;
                    m[j * n + i] *= f;
                }
            }
        }
    }
}

/// Eigenvalues of the balanced companion matrix of `Σ a_k x^k`.
fn companion_roots(a: &[C64], real: bool) -> Result<Vec<C64>, PolyError> {
    let n = a.len() - 1;
    let lead = a[n];
    let fail = |_| PolyError::NoConvergence { what: "companion eigenvalues" };
    if real {
        let mut m = vec![0.0f64; n * n];
        for j in 0..n {
            m[j] = -(a[n - 1 - j] / lead).re;
        }
        for i in 1..n {
            m[i * n + i - 1] = 1.0;
        }
        balance(&mut m, n, f64::abs);
        let mat = faer::Mat::<f64>::from_fn(n, n, |i, j| m[i * n + j]);
        let ev = mat.eigenvalues().map_err(fail)?;
        Ok(ev.into_iter().map(|c| C64::new(c.re, c.im)).collect())
    } else {
        let mut m = vec![C64::new(0.0, 0.0); n * n];
        for j in 0..n {
            m[j] = -(a[n - 1 - j] / lead);
        }
        for i in 1..n {
            m[i * n + i - 1] = C64::new(1.0, 0.0);
        }
        balance(&mut m, n, |c: C64| c.norm());
        let mat = faer::Mat::<faer::c64>::from_fn(n, n, |i, j| {
            let c = m[i * n + j];
            faer::c64::new(c.re, c.im)
        });
        let ev = mat.eigenvalues().map_err(fail)?;
        Ok(ev.into_iter().map(|c| C64::new(c.re, c.im)).collect())
    }
}

// ---------------------------------------------------------------- post-processing

/// For real coefficients: makes roots that are real within their rounding
/// uncertainty exactly real, and pairs the others into exact conjugates
/// (pairs are formed between roots of equal multiplicity).
fn symmetrize(a: &[C64], r: &mut [Root]) {
    let n = a.len() - 1;
    let floor = 64.0 * n as f64 * f64::EPSILON;
    // As in `polish_real`: the test at the conjugate of the last point tested
    // has the same answer.
    let mut last: Option<(C64, usize, bool)> = None;
    for root in r.iter_mut() {
        let zi = root.value;
        if zi.im == 0.0 {
            continue;
        }
        let x = C64::new(zi.re, 0.0);
        let same = last.filter(|&(w, m, _)| w == zi.conj() && m == root.multiplicity);
        let near = if let Some((_, _, near)) = same {
            near
        } else if root.multiplicity == 1 {
            let (_, d, e) = horner_d(a, zi);
            // Radius of the rounding-level pseudozero neighbourhood of a simple root.
            let ad = abs_fast(d);
            let radius =
                if ad > 0.0 { 4.0 * (e + f64::EPSILON * n as f64) / ad } else { f64::INFINITY };
            zi.im.abs() <= radius.max(4.0 * f64::EPSILON * abs_fast(zi))
        } else {
            // A cluster centroid of a real multiple root has a rounding-level imaginary part.
            zi.im.abs() <= floor * abs_fast(zi).max(f64::MIN_POSITIVE)
        };
        last = Some((zi, root.multiplicity, near));
        if !near {
            continue;
        }
        // Real only if that costs nothing in backward error.
        // (a multiple root: if it is still a root to the clustering level).
        let be = backward_error(a, x);
        let cheap = be <= (backward_error(a, zi) * 4.0).max(8.0 * f64::EPSILON);
        if cheap || (root.multiplicity > 1 && be <= floor) {
            root.value = x;
        }
    }
    // Greedy nearest pairing of the upper and lower half-plane roots.
    let upper: Vec<usize> = (0..r.len()).filter(|&i| r[i].value.im > 0.0).collect();
    let mut lower: Vec<usize> = (0..r.len()).filter(|&i| r[i].value.im < 0.0).collect();
    for &i in &upper {
        let best = lower
            .iter()
            .enumerate()
            .filter(|&(_, &j)| r[j].multiplicity == r[i].multiplicity)
            .map(|(t, &j)| (t, abs_fast(r[i].value - r[j].value.conj())))
            .min_by(|x, y| x.1.total_cmp(&y.1));
        // Only true partners: within a rounding-level distance of the conjugate.
        let Some((t, dist)) = best else { continue };
        if dist > f64::EPSILON.sqrt() * abs_fast(r[i].value).max(f64::MIN_POSITIVE) {
            continue;
        }
        let j = lower.swap_remove(t);
        let m = (r[i].value + r[j].value.conj()) * 0.5;
        r[i].value = m;
        r[j].value = m.conj();
    }
}

/// Groups computed roots into multiple roots (see [`RootOptions::cluster`]).
fn cluster(a: &[C64], z: &[C64], tol: Tol) -> Vec<Root> {
    let n = z.len();
    if tol.abs == 0.0 && tol.rel == 0.0 {
        return z.iter().map(|&value| Root { value, multiplicity: 1 }).collect();
    }
    // Single-linkage components under the distance threshold.
    let mut comp: Vec<usize> = (0..n).collect();
    fn find(c: &mut [usize], i: usize) -> usize {
        let mut r = i;
        while c[r] != r {
            r = c[r];
        }
        c[i] = r;
        r
    }
    let moduli: Vec<f64> = z.iter().map(|&x| abs_fast(x)).collect();
    let mut joined = false;
    for i in 0..n {
        for j in i + 1..n {
            let d2 = (z[i] - z[j]).norm_sqr();
            let r = tol.abs + tol.rel * moduli[i].max(moduli[j]);
            if d2 <= r * r {
                let (ri, rj) = (find(&mut comp, i), find(&mut comp, j));
                if ri != rj {
                    comp[ri] = rj;
                    joined = true;
                }
            }
        }
    }
    if !joined {
        return z.iter().map(|&value| Root { value, multiplicity: 1 }).collect();
    }
    let mut groups: Vec<Vec<usize>> = Vec::new();
    let mut root_of: Vec<Option<usize>> = vec![None; n];
    for i in 0..n {
        let r = find(&mut comp, i);
        match root_of[r] {
            Some(g) => groups[g].push(i),
            None => {
                root_of[r] = Some(groups.len());
                groups.push(vec![i]);
            }
        }
    }
    let deg = a.len() - 1;
    let accept = 64.0 * deg as f64 * f64::EPSILON;
    let mut out = Vec::new();
    for g in groups {
        if g.len() == 1 {
            out.push(Root { value: z[g[0]], multiplicity: 1 });
            continue;
        }
        let c = refine_multiple(a, g.iter().map(|&i| z[i]).sum::<C64>() / g.len() as f64, g.len());
        if backward_error(a, c) <= accept {
            out.push(Root { value: c, multiplicity: g.len() });
        } else {
            out.extend(g.iter().map(|&i| Root { value: z[i], multiplicity: 1 }));
        }
    }
    out
}

/// Refines the centroid `c` of a cluster of `m` roots as a simple root of
/// `p^(m-1)` (Newton, compensated evaluation): the pseudozero cluster of an
/// `m`-fold root can sit anywhere in a disk of radius about `ε^(1/m)`, but its
/// `(m-1)`-th derivative has a simple, well-conditioned root there.
fn refine_multiple(a: &[C64], c: C64, m: usize) -> C64 {
    let n = a.len() - 1;
    if m < 2 || m > n {
        return c;
    }
    // b = p^(m-1): b_k = a_{k+m-1} (k+1)(k+2)…(k+m-1).
    let b: Vec<C64> = (0..=n - (m - 1))
        .map(|k| a[k + m - 1] * (1..m).map(|i| (k + i) as f64).product::<f64>())
        .collect();
    let mut c = c;
    for _ in 0..8 {
        let next = newton_polish(&b, c);
        if next == c {
            break;
        }
        c = next;
    }
    c
}

// ---------------------------------------------------------------- display

/// Writes one real number with six significant digits (or the formatter's
/// precision), without trailing zeros.
pub(crate) fn fmt_num(x: f64, f: &mut fmt::Formatter<'_>) -> fmt::Result {
    if let Some(p) = f.precision() {
        return write!(f, "{x:.p$}");
    }
    if x == 0.0 {
        return f.write_str("0");
    }
    let mag = x.abs().log10().floor() as i32;
    if !(-5..=15).contains(&mag) {
        return write!(f, "{x:.5e}");
    }
    let decimals = (5 - mag).max(0) as usize;
    let s = format!("{x:.decimals$}");
    let s =
        if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s };
    f.write_str(if s == "-0" { "0" } else { &s })
}

fn fmt_complex(z: C64, f: &mut fmt::Formatter<'_>) -> fmt::Result {
    if z.im == 0.0 {
        return fmt_num(z.re, f);
    }
    if z.re == 0.0 {
        fmt_num(z.im, f)?;
        return f.write_str("j");
    }
    fmt_num(z.re, f)?;
    f.write_str(if z.im < 0.0 { " - " } else { " + " })?;
    fmt_num(z.im.abs(), f)?;
    f.write_str("j")
}

impl fmt::Display for Root {
    /// `0.2 + 0.4j`, with ` (×m)` for a multiple root; six significant digits
    /// unless the formatter asks for a precision.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt_complex(self.value, f)?;
        if self.multiplicity > 1 {
            write!(f, " (×{})", self.multiplicity)?;
        }
        Ok(())
    }
}

/// A display adapter for a list of roots that writes conjugate pairs once as
/// `a ± bj`; see [`display_roots`].
#[derive(Debug, Clone, Copy)]
pub struct RootsDisplay<'a>(&'a [Root]);

/// Displays a list of roots, joining exact conjugate pairs: `2, 0.2 ± 0.4j`.
///
/// # Examples
/// ```
/// use zplane_poly::{roots::display_roots, Poly};
/// let p = Poly::from_descending([1.0, -2.0, 1.25]);
/// assert_eq!(display_roots(&p.roots().unwrap()).to_string(), "1 ± 0.5j");
/// ```
#[must_use]
pub fn display_roots(roots: &[Root]) -> RootsDisplay<'_> {
    RootsDisplay(roots)
}

impl fmt::Display for RootsDisplay<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let r = self.0;
        let mut used = vec![false; r.len()];
        let mut first = true;
        for i in 0..r.len() {
            if used[i] {
                continue;
            }
            used[i] = true;
            if !first {
                f.write_str(", ")?;
            }
            first = false;
            let z = r[i].value;
            let partner = (z.im > 0.0)
                .then(|| {
                    (i + 1..r.len()).find(|&j| {
                        !used[j] && r[j].value == z.conj() && r[j].multiplicity == r[i].multiplicity
                    })
                })
                .flatten();
            match partner {
                Some(j) => {
                    used[j] = true;
                    if z.re != 0.0 {
                        fmt_num(z.re, f)?;
                        f.write_str(" ± ")?;
                    } else {
                        f.write_str("±")?;
                    }
                    fmt_num(z.im, f)?;
                    f.write_str("j")?;
                    if r[i].multiplicity > 1 {
                        write!(f, " (×{})", r[i].multiplicity)?;
                    }
                }
                None => fmt::Display::fmt(&r[i], f)?,
            }
        }
        Ok(())
    }
}

// ---------------------------------------------------------------- exact roots over Q

/// An irreducible factor over [`Q`] of degree at least 2 (so without rational
/// roots), its multiplicity in the polynomial, and its numeric roots.
#[derive(Debug, Clone, PartialEq)]
pub struct ExactFactor {
    /// The monic irreducible factor, exact.
    pub poly: Poly<Q>,
    /// Its multiplicity in the polynomial.
    pub multiplicity: usize,
    /// Its roots (all simple), numeric, sorted as [`Poly::roots`] sorts.
    pub roots: Vec<Complex64>,
}

/// The roots of an exact polynomial: the rational ones exactly, the others as
/// exact square-free factors with numeric roots.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// let d: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
/// let e = d.exact_roots();
/// assert_eq!(e.rational, vec![(Q::from_integer(2.into()), 1)]);
/// assert_eq!(e.factors[0].poly.to_string(), "z^2 - 0.4z + 0.2");
/// assert_eq!(e.to_string(), "2; 0.2 ± 0.4j (roots of z^2 - 0.4z + 0.2)");
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ExactRoots {
    /// Rational roots, ascending, with multiplicity.
    pub rational: Vec<(Q, usize)>,
    /// The irreducible factors of degree 2 and more, from [`Poly::factor`].
    pub factors: Vec<ExactFactor>,
}

impl ExactRoots {
    /// All roots as numeric [`Root`]s with their exact multiplicities, sorted
    /// as [`Poly::roots`] sorts.
    #[must_use]
    pub fn to_roots(&self) -> Vec<Root> {
        let mut out: Vec<Root> = self
            .rational
            .iter()
            .map(|(q, m)| Root {
                value: C64::new(crate::coeff::q_to_f64(q), 0.0),
                multiplicity: *m,
            })
            .collect();
        for f in &self.factors {
            out.extend(f.roots.iter().map(|&value| Root { value, multiplicity: f.multiplicity }));
        }
        sort_roots(&mut out);
        out
    }
}

impl fmt::Display for ExactRoots {
    /// Rational roots exactly, then each remaining factor's roots with the factor:
    /// `2; 0.2 ± 0.4j (roots of z^2 - 0.4z + 0.2)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut first = true;
        for (q, m) in &self.rational {
            if !first {
                f.write_str(", ")?;
            }
            first = false;
            f.write_str(&crate::coeff::q_to_string(q))?;
            if *m > 1 {
                write!(f, " (×{m})")?;
            }
        }
        for fac in &self.factors {
            if !first {
                f.write_str("; ")?;
            }
            first = false;
            let rs: Vec<Root> = fac
                .roots
                .iter()
                .map(|&value| Root { value, multiplicity: fac.multiplicity })
                .collect();
            write!(f, "{} (roots of {}", display_roots(&rs), fac.poly)?;
            if fac.multiplicity > 1 {
                write!(f, ", each ×{}", fac.multiplicity)?;
            }
            f.write_str(")")?;
        }
        if first {
            f.write_str("no roots")?;
        }
        Ok(())
    }
}

/// Coefficients of an exact polynomial as mantissa and binary exponent,
/// `a_k = c_k 2^(e_k)` with `c_k` the correctly rounded `a_k 2^(-e_k)` and
/// `1/4 < |c_k| < 4`: no overflow or underflow for any rational (`1e±400`),
/// and the roots are those of the rounded coefficients, each to a relative
/// `ε/2`.
fn q_coeffs_scaled(p: &Poly<Q>) -> Vec<(C64, i64)> {
    p.coeffs()
        .iter()
        .map(|a| {
            if num_traits::Zero::is_zero(a) {
                return (C64::new(0.0, 0.0), 0);
            }
            let e = a.numer().bits() as i64 - a.denom().bits() as i64;
            let one = num_bigint::BigInt::from(1);
            let scaled = if e >= 0 {
                a / Q::from_integer(one << (e as usize))
            } else {
                a * Q::from_integer(one << ((-e) as usize))
            };
            (C64::new(crate::coeff::q_to_f64(&scaled), 0.0), e)
        })
        .collect()
}

/// The roots of an irreducible polynomial over `Q` of degree at least 2
/// (simple, none rational), sorted as [`Poly::roots`] sorts:
/// * a quadratic from its exact discriminant (a real part `-b/2` exactly,
///   no cancellation between the two real roots);
/// * an even polynomial `h(x^2)` through the roots `y` of `h`: `±sqrt(y)`, so
///   the roots of `x^4 + 3` are exactly symmetric and a negative real `y`
///   gives a purely imaginary pair (real part exactly 0);
/// * otherwise numerically from the factor itself (scaled by a power of two),
///   each root simple and well separated from the others of the factor.
fn irreducible_roots(f: &Poly<Q>, opts: &RootOptions) -> Result<Vec<C64>, PolyError> {
    use crate::coeff::q_to_f64;
    let n = f.degree().unwrap_or(0);
    let mut out = if n == 2 {
        let (c, b, a) = (f.coeff(0), f.coeff(1), f.coeff(2));
        let half_b = b / (&a * Q::from_integer(2.into()));
        let disc = &half_b * &half_b - &c / &a;
        // `+ 0.0` turns the -0 of b = 0 into +0.
        let re = -q_to_f64(&half_b) + 0.0;
        if disc < Q::from_integer(0.into()) {
            let im = q_sqrt_f64(&-disc);
            vec![C64::new(re, im), C64::new(re, -im)]
        } else {
            // The root of larger modulus first, the other as (c/a) / it.
            let r = q_sqrt_f64(&disc);
            if num_traits::Zero::is_zero(&half_b) {
                // ±sqrt(-c/a): both correctly rounded, exactly opposite.
                return Ok(vec![C64::new(r, 0.0), C64::new(-r, 0.0)]);
            }
            let big = if re >= 0.0 { re + r } else { re - r };
            let other = q_to_f64(&(c / a)) / big;
            vec![C64::new(big, 0.0), C64::new(other, 0.0)]
        }
    } else if n % 2 == 0 && f.coeffs().iter().skip(1).step_by(2).all(num_traits::Zero::is_zero) {
        let h = Poly::from_ascending(f.coeffs().iter().step_by(2).cloned().collect::<Vec<_>>());
        let mut v = Vec::with_capacity(n);
        let mut ys = irreducible_roots(&h, opts)?;
        if n == 4 && ys.iter().all(|y| y.im == 0.0) {
            // Two real y = z^2 whose product c/a is exact: the smaller is
            // taken as (c/a)/y_big under the root, sqrt|c/a| / sqrt|y_big|,
            // which stays in range where y itself would underflow
            // (z^4 + 1e300 z^2 + 1e-300: y = -1e-600, z = ±1e-300 j).
            let (c, a) = (h.coeff(0), h.coeff(2));
            let prod = &c / &a;
            let big = if ys[0].re.abs() >= ys[1].re.abs() { ys[0].re } else { ys[1].re };
            let m = q_sqrt_f64(&num_traits::Signed::abs(&prod)) / big.abs().sqrt();
            let negative = (prod < Q::from_integer(0.into())) != (big < 0.0);
            let half = |y: f64, mag: f64| {
                if y < 0.0 { C64::new(0.0, mag) } else { C64::new(mag, 0.0) }
            };
            for r in [half(big, big.abs().sqrt()), half(if negative { -1.0 } else { 1.0 }, m)] {
                v.push(r);
                v.push(-r);
            }
            ys.clear();
        }
        for y in ys {
            let r = if y.im == 0.0 {
                if y.re < 0.0 { C64::new(0.0, (-y.re).sqrt()) } else { C64::new(y.re.sqrt(), 0.0) }
            } else {
                y.sqrt()
            };
            v.push(r);
            v.push(-r);
        }
        v
    } else {
        solve_scaled(&q_coeffs_scaled(f), true, opts)?.into_iter().map(|r| r.value).collect()
    };
    if out.iter().any(|z| !z.re.is_finite() || !z.im.is_finite()) {
        return Err(PolyError::RootOutOfRange);
    }
    if n > 2 && n <= ROUND_MAX_DEGREE {
        let fi = crate::realroots::primitive_int(f);
        for z in &mut out {
            if z.im == 0.0 && z.re != 0.0 {
                z.re = round_real_root(&fi, z.re);
            }
        }
    }
    let mut roots: Vec<Root> = out.drain(..).map(|value| Root { value, multiplicity: 1 }).collect();
    sort_roots(&mut roots);
    Ok(roots.into_iter().map(|r| r.value).collect())
}

/// Up to this degree the real roots of an irreducible factor are rounded
/// correctly by exact sign evaluations (their cost grows with the degree).
const ROUND_MAX_DEGREE: usize = 100;

/// The `f64` nearest to the real root of the square-free integer polynomial
/// `f` that lies within 1024 ulps of `x` (an approximation from the numeric
/// solver): the root is bracketed between two doubles by exact signs of `f`,
/// narrowed to adjacent doubles, and the sign at their exact midpoint picks
/// the nearer. `x` unchanged if no sign change is found that close (a root
/// the solver had less accurately: not seen for simple roots).
fn round_real_root(f: &[num_bigint::BigInt], x: f64) -> f64 {
    use crate::coeff::f64_to_q;
    use crate::realroots::sign_at;
    use std::cmp::Ordering;
    // Doubles in order as integers (+0 and -0 both 0).
    let key =
        |v: f64| -> i64 { if v >= 0.0 { v.to_bits() as i64 } else { -((-v).to_bits() as i64) } };
    let val = |k: i64| -> f64 {
        if k >= 0 { f64::from_bits(k as u64) } else { -f64::from_bits((-k) as u64) }
    };
    let sign = |k: i64| -> Option<Ordering> { f64_to_q(val(k)).map(|q| sign_at(f, &q)) };
    let k0 = key(x);
    let (mut lo, mut hi) = (k0, k0);
    let mut found = false;
    for step in (0..=10).map(|e| 1i64 << e) {
        lo = k0 - step;
        hi = k0 + step;
        let (Some(sl), Some(sh)) = (sign(lo), sign(hi)) else { return x };
        if sl == Ordering::Equal {
            return val(lo);
        }
        if sh == Ordering::Equal {
            return val(hi);
        }
        if sl != sh {
            found = true;
            break;
        }
    }
    if !found {
        return x;
    }
    let slo = sign(lo).unwrap_or(Ordering::Equal);
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        match sign(mid) {
            Some(Ordering::Equal) => return val(mid),
            Some(s) if s == slo => lo = mid,
            Some(_) => hi = mid,
            None => return x,
        }
    }
    let (a, b) = (val(lo), val(hi));
    let (Some(qa), Some(qb)) = (f64_to_q(a), f64_to_q(b)) else { return x };
    let mid = (qa + qb) / Q::from_integer(2.into());
    // The root is below the midpoint when the sign there differs from lo's.
    if sign_at(f, &mid) == slo { b } else { a }
}

/// `sqrt(q)` for `q >= 0`, correctly rounded, also where `q` itself is out
/// of the range of `f64`: the integer square root of `q 4^s` with 66
/// significant bits and a sticky bit for an inexact remainder, then one
/// rounding.
fn q_sqrt_f64(q: &Q) -> f64 {
    use crate::coeff::q_to_f64;
    use num_bigint::BigInt;
    use num_traits::Zero;
    if q.is_zero() {
        return 0.0;
    }
    // Choose s with q 4^s near 2^132, so that its root has about 66 bits.
    let e = q.numer().bits() as i64 - q.denom().bits() as i64;
    let s = (132 - e).div_euclid(2) + 1;
    let (num, den) = if s >= 0 {
        (q.numer() << (2 * s as usize), q.denom().clone())
    } else {
        (q.numer().clone(), q.denom() << (2 * (-s) as usize))
    };
    let (x, rem) = num_integer::Integer::div_rem(&num, &den);
    let mut r = x.sqrt();
    let exact = rem.is_zero() && &r * &r == x;
    // r has no less than 66 bits; its last bit marks an inexact root.
    r <<= 1;
    if !exact {
        r += 1;
    }
    let two_s1 = BigInt::from(1) << (s + 1).unsigned_abs() as usize;
    let v = if s + 1 >= 0 { Q::new(r, two_s1) } else { Q::from_integer(r * two_s1) };
    q_to_f64(&v)
}

impl Poly<Q> {
    /// The rational roots, exactly, ascending, with multiplicity.
    ///
    /// # Examples
    /// Example 4.5.1 of the textbook: `1 - 3/4 z^-1 + 1/8 z^-2 = 0`.
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "1 - 3/4 z^-1 + 1/8 z^-2".parse().unwrap();
    /// let r: Vec<String> = p.rational_roots().iter().map(|(q, _)| q.to_string()).collect();
    /// assert_eq!(r, ["1/4", "1/2"]);
    /// ```
    #[must_use]
    pub fn rational_roots(&self) -> Vec<(Q, usize)> {
        self.exact_roots_inner(false).map(|e| e.rational).unwrap_or_default()
    }

    /// Rational roots exactly, and the irreducible factors of degree 2 and
    /// more (exact, from [`Poly::factor`]) with their roots: quadratics from
    /// the exact discriminant, even factors `h(z^2)` through `h`, others
    /// numerically from the factor itself; multiplicities are exact. If the numeric solver fails on a factor (it has not been seen
    /// to), that factor's `roots` is empty; [`Poly::roots`] reports the error.
    #[must_use]
    pub fn exact_roots(&self) -> ExactRoots {
        self.exact_roots_inner(true).unwrap_or_default()
    }

    /// Rational roots and the remaining factors, without their numeric roots.
    pub(crate) fn exact_roots_no_numeric(&self) -> ExactRoots {
        self.exact_roots_inner(false).unwrap_or_default()
    }

    /// [`Poly::exact_roots`], with the numeric solver's failure as an error
    /// instead of an empty root list for that factor.
    ///
    /// # Errors
    /// [`PolyError::NoConvergence`] if the numeric solver fails on a factor
    /// of degree 3 or more (not seen).
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^4 - 2z^2 - 15".parse().unwrap();
    /// let e = p.try_exact_roots().unwrap();
    /// assert_eq!(e.factors.len(), 2);
    /// // The roots of z^2 + 3 are exactly imaginary.
    /// assert!(e.factors[1].roots.iter().all(|r| r.re == 0.0));
    /// ```
    pub fn try_exact_roots(&self) -> Result<ExactRoots, PolyError> {
        self.exact_roots_inner(true)
    }

    fn exact_roots_inner(&self, numeric: bool) -> Result<ExactRoots, PolyError> {
        let p = self.in_z();
        let mut out = ExactRoots::default();
        if p.degree().unwrap_or(0) == 0 {
            return Ok(out);
        }
        let opts = RootOptions { cluster: Tol::exact(), ..Default::default() };
        for (f, m) in p.factor().factors {
            if f.degree() == Some(1) {
                out.rational.push((-f.coeff(0) / f.coeff(1), m));
                continue;
            }
            let roots = if numeric { irreducible_roots(&f, &opts)? } else { Vec::new() };
            out.factors.push(ExactFactor { poly: f.monic(), multiplicity: m, roots });
        }
        out.rational.sort_by(|a, b| a.0.cmp(&b.0));
        Ok(out)
    }
}
