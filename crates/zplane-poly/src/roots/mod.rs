//! Numeric roots with multiplicities.
//!
//! # Methods
//! * **Exact coefficients** (`C::EXACT`, for example [`Q`](crate::Q)): multiplicities are
//!   split exactly first (square-free decomposition), exact rational roots are
//!   found exactly (for [`Q`](crate::Q): by exact real-root isolation and the rational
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
//!   root the clustering rule reads as real is then polished in real
//!   arithmetic and kept real when that is a root to rounding level, and a
//!   conjugate pair is polished once. It costs `O(n²)` per sweep against `O(n³)` for a dense
//!   eigen solve and was faster and at
//!   least as accurate at every degree measured (10 to 1000, see
//!   `benches/poly.rs`). The balanced companion matrix
//!   (Parlett–Reinsch balancing, then faer's dense eigenvalues) is the
//!   fallback when Aberth does not converge, followed by the same Newton
//!   correction; asked for explicitly ([`RootMethod::Companion`], the method
//!   of [`Poly::companion_roots`]), its eigenvalues take up to eight
//!   residual-checked compensated Newton steps each instead.
//! * Roots of a float polynomial that agree within [`RootOptions::cluster`]
//!   and whose centroid is a root to rounding level are grouped into one
//!   [`Root`] with a multiplicity; this is a floating-point judgement and is
//!   documented as such. Real coefficients give exactly real roots and exact
//!   conjugate pairs, which roots are which decided by the same rule, with
//!   each root's rounding-level uncertainty (a radius from Horner's running
//!   error bound at the root, so it grows with the root's condition as the
//!   stated error does): a pair of roots conjugate within their radii whose
//!   conjugate-symmetric reading is nearer than the real one are partners,
//!   and a root without a partner within its radius of the axis is a real
//!   candidate, made real where `p` changes sign there (compensated
//!   evaluation). Where such roots overlap at the axis (a tight cluster,
//!   whose values meet their error bound but not the cluster's shape), the
//!   real roots there are counted by the sign changes of `p` that
//!   compensated evaluation certifies (at the values, between them and at
//!   the critical points of `p`), located by bisection, and the others made
//!   conjugate pairs; a sample grid that misses two real roots closer than
//!   the evaluation resolves reports them as a pair next to the axis (the
//!   [`Root`] type has no field to say so; exact input decides realness
//!   exactly, [`Poly::exact_roots`]). This is the crate's one clustering rule (the private
//!   module `cluster`: multiplicity, conjugate pairing and realness, counting); every
//!   finder of the module (Aberth, companion, exact multiplicities) goes
//!   through it, and callers
//!   read it through [`has_cluster_candidates`], [`group_conjugates`] and
//!   [`multiplicities`].
//! * A polynomial in `z^-1` ([`Var::ZInv`](crate::Var::ZInv)) is solved for `z`: its roots are
//!   those of `z^n P(z^-1)`, the textbook's reading of
//!   `1 - 3/4 z^-1 + 1/8 z^-2 = 0`.
//!
//! # Layout
//! One algorithm per file: this module holds the types, the options and the
//! dispatch ([`Poly::roots`], `solve_unit`); `scale` the power-of-two
//! scaling and Newton-polygon splitting; `start` the start points; `aberth`
//! and `real_aberth` the general and the conjugate-pair iterations;
//! `companion` the balanced companion matrix; `horner` Horner's rule with a
//! running error bound; `compensated` the compensated evaluation and the
//! backward error; `polish` the final Newton correction and the real-axis
//! polish; `cluster` the clustering rule (with realness and pairing); `display` the printing; `exact`
//! the roots of rational polynomials.

use num_complex::Complex64;

use crate::coeff::{FieldCoeff, ToComplex, Tol};
use crate::error::PolyError;
use crate::poly::Poly;

mod aberth;
mod closed;
mod cluster;
mod companion;
mod compensated;
mod display;
mod exact;
mod exactmult;
mod horner;
mod polish;
mod real_aberth;
mod scale;
mod start;

use aberth::aberth;
pub use closed::{
    FACTOR_ROOTS_DEGREE, RootForm, factorization_text, quadratic_root_exprs, quadratic_roots,
    quadratic_surd_expr,
};
pub use cluster::{
    CLUSTER_TOL, RootGroup, group_conjugates, has_cluster_candidates, multiplicities,
};
use cluster::{cluster, symmetrize};
use companion::{companion_eigenvalues, companion_start, polish as companion_polish};
pub use compensated::{backward_error, eval_compensated};
pub(crate) use display::root_format;
pub use display::{
    ROUND_TRIP_DIGITS, RootsDisplay, display_roots, distinct_complexes, distinct_texts,
};
pub use exact::{ExactFactor, ExactRoots};
pub(crate) use horner::horner_n;
use polish::{newton_polish, polish_real};
use scale::solve_scaled;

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
///
/// ```
/// use zplane_poly::{Poly, RootMethod, RootOptions};
/// // (z - 1)(z - 2) by each method: the roots 2 and 1, largest real part first.
/// let p = Poly::from_descending([1.0, -3.0, 2.0]);
/// for method in [RootMethod::Auto, RootMethod::Aberth, RootMethod::Companion] {
///     let r = p.roots_with(&RootOptions { method, ..Default::default() }).unwrap();
///     assert!((r[0].value.re - 2.0).abs() < 1e-14 && (r[1].value.re - 1.0).abs() < 1e-14);
/// }
/// ```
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
    /// decomposition); for [`Q`](crate::Q) exact rational roots are found exactly and
    /// only the factors without rational roots are solved numerically (see
    /// [`Poly::exact_roots`]). Floats use [`RootOptions::default`] (see
    /// [`roots_with`](Poly::<f64>::roots_with)). A polynomial in `z^-1` is
    /// solved for `z`. A non-zero constant has no roots.
    ///
    /// # Errors
    /// [`PolyError::ConstantPolynomial`] for the zero polynomial (every point
    /// is a root), [`PolyError::NotFinite`] for a NaN or infinite coefficient,
    /// [`PolyError::RootOutOfRange`] for a root beyond the range of `f64`
    /// (above the largest double, or non-zero below the smallest),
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

/// Sorts roots as [`Poly::roots`] returns them: by decreasing real part,
/// then decreasing imaginary part (a conjugate pair upper member first).
///
/// # Examples
/// ```
/// use num_complex::Complex64;
/// use zplane_poly::Root;
/// use zplane_poly::roots::sort_roots;
/// let r = |re: f64, im: f64| Root { value: Complex64::new(re, im), multiplicity: 1 };
/// let mut v = [r(-1.0, 0.0), r(0.2, -0.4), r(0.2, 0.4), r(2.0, 0.0)];
/// sort_roots(&mut v);
/// assert_eq!(v.map(|x| x.value.re), [2.0, 0.2, 0.2, -1.0]);
/// assert_eq!(v[1].value.im, 0.4);
/// ```
pub fn sort_roots(r: &mut [Root]) {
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
                (None, RootMethod::Companion) => companion_start(a, real)?,
                (None, _) => companion_eigenvalues(a, real)?,
            }
        }
    };
    if opts.polish && n > 1 {
        if opts.method == RootMethod::Companion {
            for zi in &mut z {
                *zi = companion_polish(a, *zi);
            }
        } else if real {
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
