//! The error type of continuous-to-discrete conversion.

use std::fmt;

use num_complex::Complex64;
use zplane_poly::{FieldCoeff, Poly, PolyError};

use super::C2dMethod;
use crate::TfError;

/// What was wrong with a conversion's input, in the user's terms.
///
/// # Examples
/// ```
/// use zplane_poly::Poly;
/// use zplane_tf::TfError;
/// use zplane_tf::c2d::{C2dError, C2dMethod, C2dOptions, StateSpace, c2d_parts};
/// // s^2/(s + 1) has no hold equivalent: it would need future inputs.
/// let (s2, s1) = (Poly::from_descending([1.0, 0.0, 0.0]), Poly::from_descending([1.0, 1.0]));
/// let e = c2d_parts(&s2, &s1, 0.1, &C2dOptions::default()).unwrap_err();
/// assert_eq!(e, C2dError::Improper { method: C2dMethod::Zoh, num_degree: 2, den_degree: 1 });
/// assert!(e.to_string().contains("improper"));
/// let e = c2d_parts(&Poly::one(), &s1, -0.1, &C2dOptions::default()).unwrap_err();
/// assert!(matches!(e, C2dError::BadSamplePeriod { t } if t == -0.1));
/// // The crate's error wraps it.
/// assert!(matches!(TfError::from(e), TfError::Conversion(_)));
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum C2dError {
    /// The sample period is zero, negative, NaN or infinite.
    BadSamplePeriod {
        /// The period given, in seconds.
        t: f64,
    },
    /// The dead time is negative (or not finite).
    NegativeDelay {
        /// The delay given, in seconds.
        delay: f64,
    },
    /// G(s) has more zeros than poles, so the method has no causal result.
    Improper {
        /// The method asked for.
        method: C2dMethod,
        /// Degree of the numerator.
        num_degree: usize,
        /// Degree of the denominator.
        den_degree: usize,
    },
    /// G(s) has a direct feedthrough (equal degrees): its impulse response has
    /// an impulse at t = 0, which the impulse-invariant Z-transform cannot sample.
    NotStrictlyProper {
        /// The method asked for.
        method: C2dMethod,
        /// Degree of numerator and denominator.
        degree: usize,
    },
    /// The denominator is the zero polynomial.
    ZeroDenominator,
    /// A coefficient, parameter or matrix entry is NaN or infinite.
    NotFinite {
        /// What was not finite.
        what: &'static str,
    },
    /// A matrix that must be square is not.
    NotSquare {
        /// Number of rows.
        rows: usize,
        /// Number of columns.
        cols: usize,
    },
    /// The prewarping frequency is not in `(0, π/T)`.
    BadPrewarp {
        /// The frequency given, in rad/s.
        freq: f64,
        /// The Nyquist frequency `π/T`, in rad/s.
        nyquist: f64,
    },
    /// The method does not support dead time (only `zoh` and `impulse` do).
    DelayNotSupported {
        /// The method asked for.
        method: C2dMethod,
    },
    /// `d2c`: a discrete pole (or, for tustin, a pole at z = -1) has no
    /// continuous preimage: `ln z` is undefined at 0 and not real-symmetric on
    /// the negative real axis.
    NoContinuousEquivalent {
        /// The offending discrete pole.
        pole: Complex64,
    },
    /// The method is not available for this conversion direction or input.
    Unsupported {
        /// The method asked for.
        method: C2dMethod,
        /// What is missing.
        reason: &'static str,
    },
    /// A polynomial operation failed.
    Poly(PolyError),
    /// A transfer-function operation failed (building the result).
    Tf(TfError),
}

impl fmt::Display for C2dError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            C2dError::BadSamplePeriod { t } => {
                write!(f, "sample period must be a positive finite number of seconds, found {t}")
            }
            C2dError::NegativeDelay { delay } => {
                write!(
                    f,
                    "dead time must be a non-negative finite number of seconds, found {delay}"
                )
            }
            C2dError::Improper { method, num_degree, den_degree } => write!(
                f,
                "G(s) is improper (numerator degree {num_degree} exceeds denominator degree {den_degree}): \
                 {method} would need future inputs; a hold can only discretise a proper G(s)"
            ),
            C2dError::NotStrictlyProper { method, degree } => write!(
                f,
                "{method} needs a strictly proper G(s), found numerator and denominator of degree {degree}: \
                 the impulse response has an impulse at t = 0 that cannot be sampled"
            ),
            C2dError::ZeroDenominator => f.write_str("the denominator is the zero polynomial"),
            C2dError::NotFinite { what } => write!(f, "a {what} is not finite"),
            C2dError::NotSquare { rows, cols } => {
                write!(f, "a square matrix was expected, found {rows} x {cols}")
            }
            C2dError::BadPrewarp { freq, nyquist } => write!(
                f,
                "prewarping frequency must lie in (0, pi/T) = (0, {nyquist}) rad/s, found {freq} rad/s"
            ),
            C2dError::DelayNotSupported { method } => {
                write!(f, "dead time is supported with zoh and impulse, not with {method}")
            }
            // The pole through the complex node of the tree, shortest
            // round-trip digits: a real pole prints real (`-0.5`).
            C2dError::NoContinuousEquivalent { pole } => write!(
                f,
                "discrete pole {} has no continuous equivalent (its logarithm is undefined or not real)",
                zplane_poly::expr::Expr::complex_with(
                    pole.re,
                    pole.im,
                    zplane_poly::expr::ComplexStyle::Spaced
                )
                .text(&zplane_poly::expr::NumFormat::default())
            ),
            C2dError::Unsupported { method, reason } => write!(f, "{method}: {reason}"),
            C2dError::Poly(e) => e.fmt(f),
            C2dError::Tf(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for C2dError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            C2dError::Poly(e) => Some(e),
            C2dError::Tf(e) => Some(e),
            _ => None,
        }
    }
}

impl From<PolyError> for C2dError {
    fn from(e: PolyError) -> Self {
        C2dError::Poly(e)
    }
}

impl From<TfError> for C2dError {
    fn from(e: TfError) -> Self {
        match e {
            TfError::InvalidSamplePeriod { value } => C2dError::BadSamplePeriod { t: value },
            e => C2dError::Tf(e),
        }
    }
}

/// Checks a sample period.
pub(crate) fn check_period(t: f64) -> Result<(), C2dError> {
    if t.is_finite() && t > 0.0 { Ok(()) } else { Err(C2dError::BadSamplePeriod { t }) }
}

/// Checks a dead time.
pub(crate) fn check_delay(delay: f64) -> Result<(), C2dError> {
    if delay.is_finite() && delay >= 0.0 { Ok(()) } else { Err(C2dError::NegativeDelay { delay }) }
}

/// Checks the parts of a float transfer function `num/den`: a non-zero
/// denominator and finite coefficients.
pub(crate) fn check_float_parts(num: &Poly<f64>, den: &Poly<f64>) -> Result<(), C2dError> {
    if den.is_zero() {
        return Err(C2dError::ZeroDenominator);
    }
    if num.coeffs().iter().chain(den.coeffs()).any(|a| !a.is_finite()) {
        return Err(C2dError::NotFinite { what: "coefficient" });
    }
    Ok(())
}

/// Checks that a discrete `num/den` can be converted back: a non-zero
/// denominator and a causal fraction (the numerator's degree at most the
/// denominator's, or a zero numerator).
pub(crate) fn check_causal<C: FieldCoeff>(
    num: &Poly<C>,
    den: &Poly<C>,
    method: C2dMethod,
) -> Result<(), C2dError> {
    if den.is_zero() {
        return Err(C2dError::ZeroDenominator);
    }
    let (nd, dd) = (num.degree().unwrap_or(0), den.degree().unwrap_or(0));
    if nd > dd && !num.is_zero() {
        return Err(C2dError::Improper { method, num_degree: nd, den_degree: dd });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_real_pole_without_continuous_equivalent_prints_real() {
        // ln(-0.5) is not real: the pole -0.5 (imaginary part exactly 0)
        // prints as the real number it is, not `-0.5 + 0j`.
        let e = C2dError::NoContinuousEquivalent { pole: Complex64::new(-0.5, 0.0) };
        assert_eq!(
            e.to_string(),
            "discrete pole -0.5 has no continuous equivalent (its logarithm is undefined or not real)"
        );
        // A complex pole keeps its imaginary part, subtracted: 0.25 - 0.5j.
        let e = C2dError::NoContinuousEquivalent { pole: Complex64::new(0.25, -0.5) };
        assert!(e.to_string().starts_with("discrete pole 0.25 - 0.5j has"), "{e}");
    }
}
