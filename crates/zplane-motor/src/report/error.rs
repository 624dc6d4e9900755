//! What can go wrong while writing the report.

use std::fmt;

use zplane_plot::PlotError;

/// A failure while building or writing the report.
///
/// # Examples
/// ```
/// use zplane_motor::report::ReportError;
/// let e = ReportError::Io { path: "out/index.html".into(), message: "denied".into() };
/// assert_eq!(e.to_string(), "cannot write `out/index.html`: denied");
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ReportError {
    /// A figure could not be drawn.
    Plot {
        /// The figure's id.
        figure: String,
        /// Why.
        error: PlotError,
    },
    /// The page could not be written.
    Io {
        /// The path.
        path: String,
        /// The system's message.
        message: String,
    },
}

impl fmt::Display for ReportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Plot { figure, error } => write!(f, "figure `{figure}`: {error}"),
            Self::Io { path, message } => write!(f, "cannot write `{path}`: {message}"),
        }
    }
}

impl std::error::Error for ReportError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Plot { error, .. } => Some(error),
            Self::Io { .. } => None,
        }
    }
}
