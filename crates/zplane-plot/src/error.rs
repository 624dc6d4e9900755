//! The error type of `zplane-plot`.

use std::fmt;

/// What went wrong while drawing a figure.
///
/// # Examples
/// ```
/// use zplane_plot::{stem_svg, PlotError, PlotOptions, Series};
/// let opts = PlotOptions::default();
/// assert_eq!(stem_svg(&[], None, &opts), Err(PlotError::Empty { what: "series" }));
/// let e = stem_svg(&[Series::new("y", vec![0.0, f64::NAN])], None, &opts).unwrap_err();
/// assert_eq!(e, PlotError::BadValue { what: "series" });
/// assert_eq!(e.to_string(), "the series holds a value that cannot be plotted");
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum PlotError {
    /// There is nothing to draw.
    Empty {
        /// What was empty (`"series"`, `"frequency grid"`, …).
        what: &'static str,
    },
    /// A value that cannot be placed on an axis (NaN or infinite, or not
    /// positive on a logarithmic axis).
    BadValue {
        /// Which data held it.
        what: &'static str,
    },
    /// The drawing backend failed.
    Draw {
        /// The backend's message.
        message: String,
    },
}

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlotError::Empty { what } => write!(f, "nothing to draw: the {what} is empty"),
            PlotError::BadValue { what } => {
                write!(f, "the {what} holds a value that cannot be plotted")
            }
            PlotError::Draw { message } => write!(f, "drawing failed: {message}"),
        }
    }
}

impl std::error::Error for PlotError {}

impl PlotError {
    pub(crate) fn draw(e: impl fmt::Display) -> Self {
        PlotError::Draw { message: e.to_string() }
    }
}
