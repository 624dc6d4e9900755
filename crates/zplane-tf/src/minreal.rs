//! Approximate pole-zero cancellation for float transfer functions, with a
//! stated tolerance and a report of what was cancelled.
//!
//! Exact kinds never need this: their constructors cancel the gcd exactly.
//! For floats, a zero `z` and a pole `p` cancel when
//! `|z - p| <= tol.abs + tol.rel · max(1, |p|)`; matching is greedy, nearest
//! pair first, and a complex pair cancels only together with its conjugate
//! so that the coefficients stay real. The numerator is then divided by
//! `∏(x - z)` and the denominator by `∏(x - p)`, each by its own computed
//! roots, so that the dropped remainders are at rounding level. (Dividing
//! both by the pair's midpoint instead drops remainders of the size of
//! `|z - p|` times the other factors' values at the midpoint, which near
//! other roots exceeds the bound below.)

use num_complex::Complex64;
use zplane_poly::{Poly, Root, RootOptions, Tol};

use crate::domain::Domain;
use crate::error::TfError;
use crate::tf::Tf;

/// One cancelled zero-pole pair.
///
/// # Examples
/// ```
/// use zplane_tf::{Tf, Z};
/// use zplane_poly::{Poly, Tol};
/// // (z - 0.5000001)/((z - 0.5)(z - 0.9)): zero 0.5000001 meets pole 0.5.
/// let g = Tf::new(
///     Poly::from_descending([1.0, -0.5000001]),
///     Poly::from_descending([1.0, -1.4, 0.45]),
///     Z::new(0.1),
/// );
/// let c = g.minreal(Tol { abs: 1e-6, rel: 0.0 }).unwrap().cancelled[0];
/// assert!((c.zero.re - 0.5000001).abs() < 1e-12 && (c.pole.re - 0.5).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cancellation {
    /// The zero that was removed.
    pub zero: Complex64,
    /// The pole that was removed.
    pub pole: Complex64,
}

/// The result of [`Tf::minreal`]: the reduced function and what it lost.
///
/// # Examples
/// ```
/// use zplane_tf::{Tf, S};
/// use zplane_poly::{Poly, Tol};
/// // (s + 1)/((s + 1)(s + 2)) with a rounding-level mismatch reduces to 1/(s + 2).
/// let g = Tf::new(
///     Poly::from_descending([1.0, 1.0 + 1e-12]),
///     Poly::from_descending([1.0, 3.0, 2.0]),
///     S,
/// );
/// let m = g.minreal(Tol { abs: 1e-9, rel: 0.0 }).unwrap();
/// assert_eq!(m.cancelled.len(), 1);
/// // 1.000000… and 2.000000… to six places print as the integers.
/// assert_eq!(format!("{:.6}", m.tf), "1/(s + 2)");
/// // Nothing is this close when the tolerance is tighter than the gap.
/// assert!(g.minreal(Tol { abs: 1e-14, rel: 0.0 }).unwrap().cancelled.is_empty());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Minreal<D: Domain> {
    /// The reduced function.
    pub tf: Tf<D, f64>,
    /// The cancelled pairs, in the order they were matched.
    pub cancelled: Vec<Cancellation>,
}

fn raw_roots(p: &Poly<f64>) -> Result<Vec<Complex64>, TfError> {
    if p.degree().unwrap_or(0) == 0 {
        return Ok(Vec::new());
    }
    let opts = RootOptions { cluster: Tol::exact(), ..Default::default() };
    let r: Vec<Root> = p.roots_with(&opts)?;
    Ok(r.iter().flat_map(|r| std::iter::repeat_n(r.value, r.multiplicity)).collect())
}

impl<D: Domain> Tf<D, f64> {
    /// Cancels zero-pole pairs closer than `tol` and reports them.
    ///
    /// # Errors
    /// [`TfError::Poly`] when the root finder fails.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::{Poly, Tol};
    /// // (z - 0.5000001)/((z - 0.5)(z - 0.9)): the near pair goes.
    /// let g = Tf::new(
    ///     Poly::from_descending([1.0, -0.5000001]),
    ///     Poly::from_descending([1.0, -1.4, 0.45]),
    ///     Z::new(0.1),
    /// );
    /// let m = g.minreal(Tol { abs: 1e-6, rel: 0.0 }).unwrap();
    /// assert_eq!(m.cancelled.len(), 1);
    /// assert_eq!(m.tf.den().degree(), Some(1));
    /// assert!((m.tf.den().coeff(0) + 0.9).abs() < 1e-6);
    /// ```
    ///
    /// # Accuracy
    /// Cancelling `z` against `p` changes the response at a point `x` by the
    /// factor `(x - p)/(x - z)`, a relative change of about `|p - z|/|x - z|`: at
    /// most the tolerance divided by the distance from `x` to the pole. On the
    /// unit circle this is small unless the cancelled pole lies near it.
    pub fn minreal(&self, tol: Tol) -> Result<Minreal<D>, TfError> {
        let zeros = raw_roots(&self.num)?;
        let poles = raw_roots(&self.den)?;
        let close =
            |z: Complex64, p: Complex64| (z - p).norm() <= tol.abs + tol.rel * p.norm().max(1.0);
        // All candidate pairs, nearest first.
        let mut cand: Vec<(f64, usize, usize)> = Vec::new();
        for (i, z) in zeros.iter().enumerate() {
            for (j, p) in poles.iter().enumerate() {
                if close(*z, *p) {
                    cand.push(((z - p).norm(), i, j));
                }
            }
        }
        cand.sort_by(|a, b| a.0.total_cmp(&b.0));
        let (mut zu, mut pu) = (vec![false; zeros.len()], vec![false; poles.len()]);
        let mut pairs: Vec<(usize, usize)> = Vec::new();
        for (_, i, j) in cand {
            if !zu[i] && !pu[j] {
                zu[i] = true;
                pu[j] = true;
                pairs.push((i, j));
            }
        }
        // A complex pole stays cancelled only if its conjugate is cancelled too.
        let conj_ok = |pairs: &[(usize, usize)], j: usize| {
            let p = poles[j];
            p.im == 0.0
                || pairs.iter().any(|&(_, k)| {
                    k != j && (poles[k] - p.conj()).norm() <= 1e-9 * p.norm().max(1.0)
                })
        };
        let kept: Vec<(usize, usize)> =
            pairs.iter().copied().filter(|&(_, j)| conj_ok(&pairs, j)).collect();
        if kept.is_empty() {
            return Ok(Minreal { tf: self.clone(), cancelled: Vec::new() });
        }
        // Each side is divided by its own computed roots, so that both
        // remainders are at rounding level and the function changes by the
        // factor (x - p)/(x - z) of each pair only: relative change at most
        // |z - p| / |x - z| per pair.
        let (mut fz, mut fp) = (Poly::<Complex64>::one(), Poly::<Complex64>::one());
        let mut cancelled = Vec::new();
        for &(i, j) in &kept {
            fz *= Poly::linear_root(zeros[i]);
            fp *= Poly::linear_root(poles[j]);
            cancelled.push(Cancellation { zero: zeros[i], pole: poles[j] });
        }
        let real = |f: Poly<Complex64>| -> Poly<f64> {
            Poly::from_ascending(f.coeffs().iter().map(|c| c.re).collect::<Vec<_>>())
        };
        let (num, _) = self.num.div_rem(&real(fz))?;
        let (den, _) = self.den.div_rem(&real(fp))?;
        let tf = Tf::try_new(num, den, self.domain.clone())?;
        Ok(Minreal { tf, cancelled })
    }
}
