//! The error type of `zplane-tf`.

use std::fmt;

use zplane_poly::{ParseError, PolyError};

/// What went wrong in a transfer-function operation.
///
/// # Examples
/// ```
/// use zplane_tf::{series, Tf, TfError, Z};
/// use zplane_poly::Q;
/// // Functions of different sample periods do not combine.
/// let a = Tf::<Z, Q>::parse("1/(z - 0.5)", Z::new(0.1))?;
/// let b = Tf::<Z, Q>::parse("1/(z - 0.5)", Z::new(0.05))?;
/// let e = series(&a, &b).unwrap_err();
/// assert_eq!(e, TfError::SamplePeriodMismatch { left: 0.1, right: 0.05 });
/// assert_eq!(e.to_string(), "sample periods differ: 0.1 s and 0.05 s");
/// assert_eq!(Tf::<Z, Q>::zero(Z::new(0.1)).try_inv().unwrap_err(), TfError::ZeroInverse);
/// # Ok::<(), TfError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum TfError {
    /// A denominator was the zero polynomial (given, or produced by an operation
    /// such as a feedback loop with `1 ± G H = 0`).
    ZeroDenominator {
        /// Where the zero denominator arose (`"constructor"`, `"feedback"`, …).
        context: &'static str,
    },
    /// The zero transfer function was inverted or raised to a negative power.
    ZeroInverse,
    /// Two z-domain functions with different sample periods were combined.
    SamplePeriodMismatch {
        /// Sample period of the left operand, in seconds.
        left: f64,
        /// Sample period of the right operand, in seconds.
        right: f64,
    },
    /// Two w-plane functions with different scales `c` (`w = c (z-1)/(z+1)`) were combined.
    WScaleMismatch {
        /// Scale of the left operand.
        left: f64,
        /// Scale of the right operand.
        right: f64,
    },
    /// A sample period that is not a positive finite number of seconds.
    InvalidSamplePeriod {
        /// The value given.
        value: f64,
    },
    /// A w-plane scale that is zero or not finite (`w = c (z-1)/(z+1)` needs `c != 0`).
    InvalidWScale {
        /// The value given.
        value: f64,
    },
    /// A z-domain function with more zeros than poles (it would need future inputs).
    NonCausal {
        /// Degree of the numerator.
        num_degree: usize,
        /// Degree of the denominator.
        den_degree: usize,
    },
    /// A direct design whose controller would be non-causal.
    NonCausalController {
        /// Degree of the controller's numerator.
        num_degree: usize,
        /// Degree of the controller's denominator.
        den_degree: usize,
        /// Delay (relative degree) of the plant, in samples.
        plant_delay: isize,
        /// Delay (relative degree) of the desired closed loop, in samples.
        desired_delay: isize,
    },
    /// A w-plane function with no sample period was mapped back to the z-plane.
    NoSamplePeriod,
    /// A desired closed loop `G_dr(z) = 1`: `C N / (1 + C N) = 1` means `1 = 0`.
    UnityClosedLoop,
    /// A plant that is identically zero cannot be inverted or controlled.
    ZeroPlant,
    /// A polynomial operation failed (root finding, division).
    Poly(PolyError),
    /// An input could not be parsed.
    Parse(ParseError),
    /// A parsed expression or difference equation does not describe what was expected.
    Invalid {
        /// What was wrong and what was expected.
        message: String,
    },
    /// A function of one plane where another was expected (`c2d` of a
    /// function of `z`).
    WrongDomain {
        /// The plane expected (`"s"`, `"z"`, `"s or w"`).
        expected: &'static str,
        /// The plane found.
        found: &'static str,
    },
    /// A numerator or denominator above the degree limit the caller set.
    DegreeLimit {
        /// `"numerator"`, `"denominator"` or `"polynomial"`; `"order"` (the
        /// larger degree) for [`crate::any::AnyTf::MARGINS_MAX_ORDER`].
        part: &'static str,
        /// The degree found.
        degree: usize,
        /// The limit.
        limit: usize,
    },
    /// A sample period was given for a function of `s`.
    PeriodOnS,
    /// A floating-point sample of a response overflowed `f64` (the
    /// response grows without bound), at this index.
    SeriesOverflow {
        /// The index `k` of the first sample `y(k)` that overflowed.
        index: usize,
    },
    /// A conversion between the planes (`c2d`, `d2c`) refused its input.
    Conversion(Box<crate::c2d::C2dError>),
}

impl fmt::Display for TfError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TfError::ZeroDenominator { context } => {
                write!(f, "the denominator is the zero polynomial ({context})")
            }
            TfError::ZeroInverse => {
                f.write_str("the zero transfer function has no inverse")
            }
            TfError::SamplePeriodMismatch { left, right } => {
                write!(f, "sample periods differ: {left} s and {right} s")
            }
            TfError::WScaleMismatch { left, right } => {
                write!(f, "w-plane scales differ: w = {left} (z-1)/(z+1) and w = {right} (z-1)/(z+1)")
            }
            TfError::InvalidSamplePeriod { value } => {
                write!(f, "sample period must be a positive finite number of seconds, found {value}")
            }
            TfError::InvalidWScale { value } => write!(
                f,
                "w-plane scale c in w = c (z-1)/(z+1) must be non-zero and finite, found {value}"
            ),
            TfError::NonCausal { num_degree, den_degree } => write!(
                f,
                "transfer function is not causal: numerator degree {num_degree} exceeds denominator degree {den_degree} (it needs future inputs)"
            ),
            TfError::NonCausalController { num_degree, den_degree, plant_delay, desired_delay } => {
                write!(
                    f,
                    "the controller would not be causal: numerator degree {num_degree} exceeds denominator degree {den_degree}; \
                     the desired closed loop must delay at least as much as the plant ({plant_delay} samples), found {desired_delay}"
                )
            }
            TfError::UnityClosedLoop => f.write_str(
                "the desired closed loop G_dr(z) = 1 is impossible: C N/(1 + C N) = 1 means 1 + C N = C N, i.e. 1 = 0; \
                 allow at least the plant's delay (G_dr = z^-1 is deadbeat)",
            ),
            TfError::NoSamplePeriod => f.write_str(
                "the w-plane function carries no sample period; give one to map it back to the z-plane",
            ),
            TfError::ZeroPlant => f.write_str("the plant is identically zero"),
            TfError::Poly(e) => e.fmt(f),
            TfError::Parse(e) => e.fmt(f),
            TfError::Invalid { message } => f.write_str(message),
            TfError::WrongDomain { expected, found } => {
                write!(f, "expected a function of {expected}, found one of {found}")
            }
            TfError::DegreeLimit { part: "order", degree, limit } => write!(
                f,
                "the order {degree} is above the margin order limit of {limit}; expected order at most {limit}"
            ),
            TfError::DegreeLimit { part, degree, limit } => write!(
                f,
                "the {part} has degree {degree}, above the degree limit of {limit}; expected degree at most {limit}"
            ),
            TfError::SeriesOverflow { index } => write!(
                f,
                "y({index}) overflows the floating-point range (the response grows without bound)"
            ),
            TfError::PeriodOnS => f.write_str(
                "a sample period was given for an s-domain function; a sample period belongs to z or w",
            ),
            TfError::Conversion(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for TfError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            TfError::Poly(e) => Some(e),
            TfError::Parse(e) => Some(e),
            TfError::Conversion(e) => Some(e.as_ref()),
            _ => None,
        }
    }
}

impl From<PolyError> for TfError {
    fn from(e: PolyError) -> Self {
        TfError::Poly(e)
    }
}

impl From<crate::c2d::C2dError> for TfError {
    /// A conversion's error; one that wraps a transfer-function error is that error.
    fn from(e: crate::c2d::C2dError) -> Self {
        match e {
            crate::c2d::C2dError::Tf(e) => e,
            e => TfError::Conversion(Box::new(e)),
        }
    }
}

impl From<ParseError> for TfError {
    fn from(e: ParseError) -> Self {
        TfError::Parse(e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_are_lower_case_and_name_the_facts() {
        let e = TfError::SamplePeriodMismatch { left: 0.1, right: 0.05 };
        assert_eq!(e.to_string(), "sample periods differ: 0.1 s and 0.05 s");
        let e = TfError::NonCausal { num_degree: 1, den_degree: 0 };
        assert!(e.to_string().starts_with("transfer function is not causal"));
        let e: TfError = PolyError::DivisionByZero.into();
        assert!(std::error::Error::source(&e).is_some());
    }
}
