//! Errors of the motor case study.

use std::fmt;

/// What went wrong in the case study: a bad parameter, or a failure in one of
/// the lower layers while deriving a result.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum MotorError {
    /// A parameter name that the motor does not have.
    UnknownParam {
        /// The name as given.
        name: String,
        /// The names that exist.
        expected: &'static [&'static str],
    },
    /// A parameter value that is not a positive decimal or fraction.
    BadValue {
        /// The parameter.
        name: String,
        /// The value as given.
        value: String,
        /// What was expected.
        reason: &'static str,
    },
}

impl fmt::Display for MotorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::UnknownParam { name, expected } => write!(
                f,
                "unknown motor parameter `{name}`: expected one of {}",
                expected.join(", ")
            ),
            Self::BadValue { name, value, reason } => {
                write!(f, "bad value `{value}` for motor parameter `{name}`: {reason}")
            }
        }
    }
}

impl std::error::Error for MotorError {}
