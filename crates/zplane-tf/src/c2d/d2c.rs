//! Discrete-to-continuous conversion: the inverses of zoh, tustin and the
//! differences (`z = 1 + sT`, `z = 1/(1 - sT)`, exact, in [`d2c_difference`](super::d2c_difference)).
//!
//! * tustin: the inverse bilinear map `z = (c + s)/(c - s)`, `c = 2/T` (or the
//!   prewarped `ω/tan(ωT/2)`), by Möbius substitution; exact over exact fields.
//! * zoh: each discrete pole `q` has the continuous preimage `p = ln(q)/T`
//!   (principal logarithm; conjugate pairs map to conjugate pairs). With the
//!   continuous denominator `D(s) = ∏ (s - p)^m` fixed, the zoh map is linear
//!   in the continuous numerator, so the numerator's `n + 1` coefficients
//!   solve the square system `Σ_k c_k ZOH{s^k/D}(z) = N_d(z)` (one zoh
//!   conversion by residues per basis monomial). This handles repeated poles
//!   and integrators (`q = 1`, `p = 0`) alike.
//!
//! Discrete poles within `1e-9` of `z = 1` are taken as integrators, and
//! repeated poles are the clusters of the one clustering rule of
//! `zplane-poly` (candidates within `2e-2` relative, accepted only where the
//! refined centroid is a root to rounding level); exact input
//! ([`d2c_exact_parts`]) takes its multiplicities from the exact
//! factorization instead.
//! A discrete pole at 0 (a pure delay) or on the negative real axis has no
//! real continuous preimage: an error.

use faer::Mat;
use faer::linalg::solvers::Solve;
use num_complex::Complex64;
use zplane_poly::{Mobius, Poly};

use super::error::{check_causal, check_float_parts, check_period};
use super::exact::exact_discrete_poles;
use super::methods::{DelaySplit, clustered_roots, poly_from_roots, residue_convert};
use super::{C2dError, C2dMethod, C2dOptions, tustin_scale};
use zplane_poly::Q;
use zplane_poly::coeff::q_to_f64;

/// `N(z)/D(z)` at `z = (c + s)/(c - s)`, both times `(c - s)^n`.
fn inverse_tustin(
    num: &Poly<f64>,
    den: &Poly<f64>,
    c: f64,
) -> Result<(Poly<f64>, Poly<f64>), C2dError> {
    let m = Mobius::new(1.0, c, -1.0, c);
    let n = den.degree().unwrap_or(0).max(num.degree().unwrap_or(0));
    let (sn, sd) = Poly::mobius_ratio(num, den, &m);
    // A pole at z = -1 maps to s = ∞: the s-denominator loses degree.
    let lost = n - sd.degree().unwrap_or(0);
    if lost > 0 {
        return Err(C2dError::NoContinuousEquivalent { pole: Complex64::new(-1.0, 0.0) });
    }
    Ok((sn, sd))
}

/// The numerator and denominator of the continuous equivalent of `num/den`
/// (polynomials in z) with sample period `t`.
pub(crate) fn d2c_parts(
    num: &Poly<f64>,
    den: &Poly<f64>,
    t: f64,
    opts: &C2dOptions,
) -> Result<(Poly<f64>, Poly<f64>), C2dError> {
    check_period(t)?;
    check_float_parts(num, den)?;
    check_causal(num, den, opts.method)?;
    let (sn, sd) = match opts.method {
        C2dMethod::Tustin => inverse_tustin(num, den, tustin_scale(t, opts.prewarp)?)?,
        C2dMethod::Zoh => inverse_zoh(num, den, t)?,
        C2dMethod::Forward | C2dMethod::Backward => {
            super::d2c_difference(num, den, t, opts.method)?
        }
        m => {
            return Err(C2dError::Unsupported {
                method: m,
                reason: "d2c is defined for zoh, tustin, forward and backward",
            });
        }
    };
    let lc = sd.leading_coeff();
    Ok((sn.scale(&(1.0 / lc)), sd.monic()))
}

fn inverse_zoh(
    num: &Poly<f64>,
    den: &Poly<f64>,
    t: f64,
) -> Result<(Poly<f64>, Poly<f64>), C2dError> {
    inverse_zoh_with(num, den, t, &clustered_roots(den)?)
}

/// The continuous equivalent of an exact `num/den` (polynomials in z): as
/// [`d2c_parts`], with the discrete poles and their multiplicities from the
/// exact factorization of `den` (rational poles exact, `z = 1` exactly an
/// integrator) instead of the numeric roots of the expanded polynomial.
pub(crate) fn d2c_exact_parts(
    num: &Poly<Q>,
    den: &Poly<Q>,
    t: &Q,
    opts: &C2dOptions,
) -> Result<(Poly<f64>, Poly<f64>), C2dError> {
    let (nf, df, tf) = (num.map(q_to_f64), den.map(q_to_f64), q_to_f64(t));
    if opts.method != C2dMethod::Zoh {
        return d2c_parts(&nf, &df, tf, opts);
    }
    check_period(tf)?;
    check_causal(num, den, opts.method)?;
    let zpoles = exact_discrete_poles(den)?;
    let (sn, sd) = inverse_zoh_with(&nf, &df, tf, &zpoles)?;
    let lc = sd.leading_coeff();
    Ok((sn.scale(&(1.0 / lc)), sd.monic()))
}

/// [`inverse_zoh`] with the discrete poles given (with multiplicities).
fn inverse_zoh_with(
    num: &Poly<f64>,
    den: &Poly<f64>,
    t: f64,
    zpoles: &[(Complex64, usize)],
) -> Result<(Poly<f64>, Poly<f64>), C2dError> {
    let mut spoles = Vec::with_capacity(zpoles.len());
    for &(q, m) in zpoles {
        if q.norm() == 0.0 || (q.im == 0.0 && q.re < 0.0) {
            return Err(C2dError::NoContinuousEquivalent { pole: q });
        }
        // A pole within 1e-9 of z = 1 is an integrator (computed roots of an
        // exact (z - 1) factor are off by rounding, and ln would turn that
        // into a spurious tiny continuous pole).
        let one = Complex64::new(1.0, 0.0);
        let p = if (q - one).norm() <= 1e-9 { Complex64::new(0.0, 0.0) } else { q.ln() / t };
        spoles.push((p, m));
    }
    let n = den.degree().unwrap_or(0);
    let sden = poly_from_roots(&spoles);
    if num.is_zero() {
        return Ok((Poly::zero(), sden));
    }
    let target = num.scale(&(1.0 / den.leading_coeff()));
    // Column k: the zoh numerator of s^k / D(s), over the mapped denominator.
    let mut cols: Vec<Vec<f64>> = Vec::with_capacity(n + 1);
    for k in 0..=n {
        let basis: Poly<Complex64> = Poly::monomial(Complex64::new(1.0, 0.0), k);
        let d = residue_convert(
            &[basis],
            &spoles,
            t,
            C2dMethod::Zoh,
            DelaySplit { whole: 0, mu: None },
        );
        cols.push((0..=n).map(|j| d.num.coeff(j).re).collect());
    }
    let m = Mat::from_fn(n + 1, n + 1, |j, k| cols[k][j]);
    let b = Mat::from_fn(n + 1, 1, |j, _| target.coeff(j));
    let x = m.partial_piv_lu().solve(&b);
    let c: Vec<f64> = (0..=n).map(|k| x[(k, 0)]).collect();
    if c.iter().any(|v| !v.is_finite()) {
        return Err(C2dError::Unsupported {
            method: C2dMethod::Zoh,
            reason: "the zoh inverse system is singular",
        });
    }
    Ok((Poly::from_ascending(c), sden))
}
