//! Errors of the motor case study.

use std::fmt;

/// What went wrong in the case study: a bad parameter, or a failure in one of
/// the lower layers while deriving a result.
///
/// # Examples
/// ```
/// use zplane_motor::DcMotor;
/// let e = DcMotor::default().set("Rq", "1").unwrap_err();
/// assert!(e.to_string().starts_with("unknown motor parameter `Rq`"));
/// ```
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
    /// A derived number that is not finite (parameters far outside the seeds').
    NotFinite {
        /// The quantity (`"A1"`, `"K"`).
        what: &'static str,
        /// Its value.
        value: f64,
    },
    /// A transfer-function operation failed while deriving a result.
    Tf(zplane_tf::TfError),
    /// A continuous-to-discrete conversion failed while deriving a result.
    C2d(zplane_tf::C2dError),
    /// A symbolic operation or evaluation failed while deriving a result.
    Sym(zplane_sym::SymError),
    /// The report could not be drawn or written.
    Report(crate::report::ReportError),
    /// A block-diagram reduction failed while deriving a result.
    Diagram(zplane_diagram::DiagramError),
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
            Self::NotFinite { what, value } => {
                write!(f, "{what} is not a finite number ({value}): check the motor parameters")
            }
            Self::Tf(e) => e.fmt(f),
            Self::C2d(e) => e.fmt(f),
            Self::Sym(e) => e.fmt(f),
            Self::Diagram(e) => e.fmt(f),
            Self::Report(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for MotorError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Tf(e) => Some(e),
            Self::C2d(e) => Some(e),
            Self::Sym(e) => Some(e),
            Self::Diagram(e) => Some(e),
            Self::Report(e) => Some(e),
            _ => None,
        }
    }
}

impl From<zplane_tf::TfError> for MotorError {
    fn from(e: zplane_tf::TfError) -> Self {
        Self::Tf(e)
    }
}

impl From<zplane_tf::C2dError> for MotorError {
    fn from(e: zplane_tf::C2dError) -> Self {
        Self::C2d(e)
    }
}

impl From<zplane_sym::SymError> for MotorError {
    fn from(e: zplane_sym::SymError) -> Self {
        Self::Sym(e)
    }
}

impl From<crate::report::ReportError> for MotorError {
    fn from(e: crate::report::ReportError) -> Self {
        Self::Report(e)
    }
}

impl From<zplane_diagram::DiagramError> for MotorError {
    fn from(e: zplane_diagram::DiagramError) -> Self {
        Self::Diagram(e)
    }
}
