//! The case-study report: one self-contained HTML page that reads like the
//! seeds (each problem, its analytic result typeset in MathML, the numeric
//! result, the seed's printed value beside it, and every figure as inline
//! SVG), plus the plain-text and JSON views of the same coefficients.
//!
//! | call | gives | used by |
//! |---|---|---|
//! | [`quantities`] | every derived coefficient of the project and the exam | all below |
//! | [`text_table`] | an aligned text table of quantities | `zplane motor` |
//! | [`json`] | every coefficient by name, with the motor | `zplane motor --json` |
//! | [`render_html`] | the report page as a string | tests, embedding |
//! | [`write_report`] | the page written to `DIR/index.html` | `zplane motor --out DIR` |
//!
//! ```
//! use zplane_motor::{report, DcMotor};
//!
//! let m = DcMotor::default();
//! let table = report::text_table(&report::quantities(&m)?);
//! assert!(table.starts_with("name"));
//! # Ok::<(), zplane_motor::MotorError>(())
//! ```
//!
//! The page needs no network and no script: formulas are MathML Core
//! (rendered natively by current browsers) written from the presentation
//! tree of each formula ([`Formula`], the analytic form of each
//! [`Quantity`](crate::Quantity), the inline formulas of [`Prose`]), the
//! same tree that gives the JSON output its LaTeX; figures are inline SVG
//! drawn by `zplane-plot`.

mod content;
mod doc;
mod error;
mod format;
mod html;
mod json;
mod table;

pub use crate::prose::{Formula, Inline, Prose};
pub(crate) use content::document_of;
pub use content::{REPORT_FILE, document, quantities};
pub use doc::{Block, Document, Figure, Section};
pub use error::ReportError;
pub use format::{DIGITS, fmt_sig, format_value, number_format};
pub use html::{Rendered, render_document};
pub use json::{motor_json, quantities_json, quantity_json, value_json};
pub use table::{SEED_WIDTH, text_table};

use std::path::{Path, PathBuf};

use crate::{DcMotor, MotorError, Study};

/// The report page for a motor, as HTML.
///
/// # Errors
/// The errors of the derivations, and [`ReportError::Plot`] when a figure
/// cannot be drawn (a response that is not finite).
///
/// # Examples
/// ```
/// let html = zplane_motor::report::render_html(&zplane_motor::DcMotor::default())?;
/// assert!(html.starts_with("<!DOCTYPE html>"));
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn render_html(motor: &DcMotor) -> Result<String, MotorError> {
    Study::derive(motor)?.render_html()
}

/// Write the report page to `dir/index.html` (creating `dir` if needed) and
/// return the file's path.
///
/// # Errors
/// As [`render_html`], and [`ReportError::Io`] when the directory or the
/// file cannot be written.
///
/// # Examples
/// ```
/// // A directory of its own under the system's temporary directory.
/// let dir = std::env::temp_dir().join(format!("zplane-write-report-{}", std::process::id()));
/// let path = zplane_motor::report::write_report(&zplane_motor::DcMotor::default(), &dir)?;
/// assert_eq!(path, dir.join("index.html"));
/// assert!(std::fs::read_to_string(&path).is_ok_and(|h| h.starts_with("<!DOCTYPE html>")));
/// std::fs::remove_dir_all(&dir).ok();
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn write_report(motor: &DcMotor, dir: &Path) -> Result<PathBuf, MotorError> {
    Study::derive(motor)?.write_report(dir)
}

/// Every coefficient by name as JSON: the document of `zplane motor --json`
/// (see [`quantities_json`] for its shape).
///
/// # Errors
/// The errors of the derivations.
///
/// # Examples
/// ```
/// let j = zplane_motor::report::json(&zplane_motor::DcMotor::default())?;
/// assert_eq!(j["motor"]["T"]["exact"], "1/5000");
/// assert!(j["quantities"].as_object().is_some_and(|q| !q.is_empty()));
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn json(motor: &DcMotor) -> Result<serde_json::Value, MotorError> {
    Ok(Study::derive(motor)?.json())
}
