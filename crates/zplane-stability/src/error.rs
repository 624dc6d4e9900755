//! The error type of `zplane-stability`.

use std::fmt;

/// What prevented a stability test from running.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum StabilityError {
    /// The characteristic polynomial is the zero polynomial.
    ZeroPolynomial,
    /// A coefficient is NaN or infinite.
    NotFinite {
        /// The power of the variable whose coefficient is not finite.
        power: usize,
    },
    /// The sign of the leading coefficient is needed (Remark 4.5.1 negates a
    /// negative one) but depends on a parameter.
    LeadingSignUnknown,
    /// A singular table could not be resolved by the limit method within its
    /// precision budget.
    Unresolved {
        /// Which test.
        test: &'static str,
        /// What was tried.
        what: String,
    },
    /// The operation needs numeric (not symbolic) coefficients.
    NeedsNumeric {
        /// What was asked.
        what: &'static str,
    },
    /// The parameter region could not be computed.
    Region {
        /// The solver's message.
        message: String,
    },
    /// The parameter region is over constants beyond what the exact solver
    /// takes (square roots beside exponentials, logarithms): a documented
    /// limit of the input, not a failure.
    RegionLimit {
        /// The solver's message, naming the constants and the limit.
        message: String,
    },
}

impl fmt::Display for StabilityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StabilityError::ZeroPolynomial => {
                f.write_str("the characteristic polynomial is zero; expected a non-zero polynomial")
            }
            StabilityError::NotFinite { power } => {
                write!(f, "the coefficient of power {power} is not finite")
            }
            StabilityError::LeadingSignUnknown => f.write_str(
                "the sign of the leading coefficient depends on the parameters; expected a known sign",
            ),
            StabilityError::Unresolved { test, what } => {
                write!(f, "{test}: singular table not resolved: {what}")
            }
            StabilityError::NeedsNumeric { what } => {
                write!(f, "{what} needs numeric coefficients, found symbolic ones")
            }
            StabilityError::Region { message } | StabilityError::RegionLimit { message } => {
                write!(f, "parameter region: {message}")
            }
        }
    }
}

impl std::error::Error for StabilityError {}
