//! The DC-motor case study of the seeds, end to end: discrete-time models of
//! a permanent-magnet DC motor (the course project) and the digital current
//! control of its armature (the final exam), each derivation returning both
//! its analytic and its numeric result.
//!
//! ```
//! use zplane_motor::DcMotor;
//!
//! let m = DcMotor::default();
//! assert_eq!(m.get("Rp").map(|q| q.to_string()), Some("13/5".to_string()));
//! ```

mod error;
pub mod exam;
mod params;
pub mod project;
mod prose;
mod quantity;
pub mod report;
mod runs;
mod study;

pub use error::MotorError;
pub use params::{DcMotor, ParamName};
pub use prose::{Formula, Inline, Prose};
pub use quantity::{Quantity, SeedValue, Value};
pub use study::Study;
