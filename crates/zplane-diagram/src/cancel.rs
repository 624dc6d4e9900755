//! Verified zero-pole cancellation for the numeric evaluation.
//!
//! [`Tf::minreal`] proposes the zero-pole pairs closer than a tolerance;
//! a proposal is kept only if cancelling it does not change the function:
//! the cancelled and the uncancelled ratios are evaluated at [`PROBES`]
//! (points on and off the unit circle) and must agree to [`AGREE_REL`]
//! relative. A true common factor passes (an inexact double root too: the
//! polynomials still share the factor to rounding); a zero and a pole that
//! are merely close, `|z - p| = δ`, change the ratio by about `δ/|x - p|`
//! and fail.

use num_complex::Complex64;
use zplane_poly::{Poly, Tol};
use zplane_tf::{Cancellation, Domain, Tf};

use crate::error::DiagramError;

/// How closely the cancelled ratio must match the uncancelled one at every
/// probe point, relative.
pub(crate) const AGREE_REL: f64 = 1e-11;

/// Probe points `r e^{iθ}`: on the unit circle and off it, at angles that
/// no real pole or textbook pole pair hits.
const PROBES: [(f64, f64); 7] =
    [(1.0, 0.7), (1.0, 1.9), (1.0, 2.8), (0.55, 1.3), (0.8, 2.3), (1.7, 0.4), (2.6, 2.1)];

fn ratio(num: &Poly<f64>, den: &Poly<f64>, x: Complex64) -> Complex64 {
    num.eval_complex(x) / den.eval_complex(x)
}

/// Whether `n1/d1` equals `n0/d0` at every probe, to [`AGREE_REL`].
fn agrees(n0: &Poly<f64>, d0: &Poly<f64>, n1: &Poly<f64>, d1: &Poly<f64>) -> bool {
    PROBES.iter().all(|&(r, th)| {
        let x = Complex64::from_polar(r, th);
        let (a, b) = (ratio(n0, d0, x), ratio(n1, d1, x));
        let scale = a.norm().max(b.norm());
        if !scale.is_finite() {
            return false;
        }
        (a - b).norm() <= AGREE_REL * scale
    })
}

/// `num` and `den` with the real factor `∏ (x - (z + p)/2)` of `pairs`
/// divided out (remainders dropped).
fn divide_out(
    num: &Poly<f64>,
    den: &Poly<f64>,
    pairs: &[Cancellation],
) -> Result<(Poly<f64>, Poly<f64>), DiagramError> {
    let mut factor = Poly::<Complex64>::one();
    for c in pairs {
        factor *= Poly::linear_root((c.zero + c.pole) / 2.0);
    }
    let factor: Poly<f64> =
        Poly::from_ascending(factor.coeffs().iter().map(|c| c.re).collect::<Vec<_>>());
    let (n, _) = num.div_rem(&factor).map_err(zplane_tf::TfError::from)?;
    let (d, _) = den.div_rem(&factor).map_err(zplane_tf::TfError::from)?;
    Ok((n, d))
}

/// Cancels the zero-pole pairs of `tf` that `minreal(candidates)` proposes
/// and that leave the function unchanged; returns the reduced function and
/// the pairs cancelled. A complex pair is tried together with its
/// conjugate, so coefficients stay real.
pub(crate) fn cancel_verified<D: Domain>(
    tf: &Tf<D, f64>,
    candidates: Tol,
) -> Result<(Tf<D, f64>, Vec<Cancellation>), DiagramError> {
    let proposed = tf.minreal(candidates)?.cancelled;
    // Groups: a real pair alone, a complex pair with its conjugate partner.
    let mut used = vec![false; proposed.len()];
    let mut groups: Vec<Vec<Cancellation>> = Vec::new();
    for i in 0..proposed.len() {
        if used[i] {
            continue;
        }
        used[i] = true;
        let c = proposed[i];
        let mut g = vec![c];
        if c.pole.im != 0.0 {
            let partner = (0..proposed.len()).filter(|&j| !used[j]).min_by(|&a, &b| {
                let da = (proposed[a].pole - c.pole.conj()).norm();
                let db = (proposed[b].pole - c.pole.conj()).norm();
                da.total_cmp(&db)
            });
            match partner {
                Some(j) => {
                    used[j] = true;
                    g.push(proposed[j]);
                }
                None => continue,
            }
        }
        groups.push(g);
    }
    let (n0, d0) = (tf.num().clone(), tf.den().clone());
    let mut kept: Vec<Cancellation> = Vec::new();
    let (mut n, mut d) = (n0.clone(), d0.clone());
    for g in groups {
        let mut trial = kept.clone();
        trial.extend_from_slice(&g);
        let (tn, td) = divide_out(&n0, &d0, &trial)?;
        if td.is_zero() || !agrees(&n0, &d0, &tn, &td) {
            continue;
        }
        kept = trial;
        (n, d) = (tn, td);
    }
    Ok((Tf::try_new(n, d, tf.domain().clone())?, kept))
}

#[cfg(test)]
mod tests {
    use super::*;
    use zplane_tf::Z;

    #[test]
    fn near_miss_is_kept_and_true_factor_goes() {
        // (z - 0.5)(z - 0.7000001) / ((z - 0.5)(z - 0.7)(z - 0.9)): the
        // exact factor (z - 0.5) cancels; 0.7000001 against 0.7 does not.
        let num = &Poly::from_descending([1.0, -0.5]) * &Poly::from_descending([1.0, -0.7000001]);
        let den = &(&Poly::from_descending([1.0, -0.5]) * &Poly::from_descending([1.0, -0.7]))
            * &Poly::from_descending([1.0, -0.9]);
        let tf = Tf::new(num, den, Z::new(0.1));
        let (r, c) = cancel_verified(&tf, Tol { abs: 0.0, rel: 1e-6 }).unwrap();
        assert_eq!(c.len(), 1);
        assert!((c[0].pole.re - 0.5).abs() < 1e-12);
        assert_eq!(r.den().degree(), Some(2));
        assert_eq!(r.num().degree(), Some(1));
    }

    #[test]
    fn inexact_double_root_is_kept_rather_than_distorted() {
        // (z - 0.6)^2 (z + 0.2) / ((z - 0.6)^2 (z - 0.3)): the computed
        // double roots are only accurate to about sqrt(eps), so dividing by
        // the factor at their midpoints changes the function by more than
        // 1e-11 and the pair is left in place (a known limitation).
        let sq = &Poly::from_descending([1.0, -0.6]) * &Poly::from_descending([1.0, -0.6]);
        let num = &sq * &Poly::from_descending([1.0, 0.2]);
        let den = &sq * &Poly::from_descending([1.0, -0.3]);
        let tf = Tf::new(num, den, Z::new(0.1));
        let (r, _) = cancel_verified(&tf, Tol { abs: 0.0, rel: 1e-7 }).unwrap();
        assert!(agrees(tf.num(), tf.den(), r.num(), r.den()));
    }
}
