//! The final exam: digital current control of the motor's armature
//! (seed `001`), problems 1–6, each a function of a [`DcMotor`] and the
//! [`ExamParams`].
//!
//! The plant is the exam's `NSD(z) = B1 z^-1/(1 - A1 z^-1)` ([`nsd`]): the
//! electrical block of the course project's Fig. 4, `A1 = Φ11`, `B1 = Γ1` of
//! the exact zero-order hold of the two-state motor. Controllers:
//! PI by direct design ([`pi_control`]), deadbeat ([`deadbeat_control`]),
//! current feedforward ([`feedforward`]); [`one_step_delay`] is the proof
//! that `G_dr(z) = 1` is impossible. [`current_loops`] closes the loops of
//! problems 4–6 for any plant and any design model, so problem 6
//! ([`parameter_sensitivity`], `R̂_p = 4 R_p`) is the same code as problems 4
//! and 5 ([`command_tracking`], [`disturbance_rejection`]). [`Exam`] runs
//! everything and lists every number as a [`Quantity`](crate::Quantity).
//!
//! ```
//! use zplane_motor::{exam, DcMotor};
//! let e = exam::Exam::new(&DcMotor::default(), &exam::ExamParams::default())?;
//! let q = e.quantities();
//! let cff = q.iter().find(|q| q.name == "exam.P4.CFF.gain").unwrap();
//! assert!(!cff.seed.as_ref().unwrap().agrees); // the seed prints 22.8833
//! # Ok::<(), zplane_motor::MotorError>(())
//! ```
//!
//! # Conventions
//! * Numbers are computed in exact rationals from the `f64` values of `A1`,
//!   `B1` and `K` (which are transcendental), so a plant and a model with
//!   equal numbers cancel exactly (`C_db NSD/(1 + C_db NSD) = z^-1`), then
//!   converted to `f64`.
//! * w-plane forms use `z = (1 + wT/2)/(1 - wT/2)`, exact in `T`; their Bode
//!   form is the golden file's `Kb w^m ∏(1 - w/z_i)/∏(1 - w/p_i)`, printed in
//!   the exam's notation `(w/r - 1)`, `(w/|r| + 1)`.
//! * Test signals are discretised sines `A sin(2π f kT)`, `k ≥ 0`.
//!
//! # References
//! Seed `001_5d90fc08680cf338.txt` (the exam) and the golden records `001.*`.

mod loops;
mod params;
mod plant;
mod problems;
mod quantities;
mod sim;
mod symbolic;

pub use params::{ExamParams, MAX_SAMPLES};
pub use plant::{Nsd, nsd};
pub use problems::{
    CommandTracking, CurrentLoops, DeadbeatControl, DisturbanceRejection, Feedforward, FreqPoint,
    Loop, OneStepDelay, ParameterSensitivity, PiControl, WPlane, command_tracking, current_loops,
    deadbeat_control, disturbance_rejection, feedforward, one_step_delay, parameter_sensitivity,
    pi_control,
};
pub use sim::{Response, loop_response, sine};

use crate::{DcMotor, MotorError};

/// Every problem of the exam for one motor.
///
/// # Examples
/// ```
/// use zplane_motor::{exam::{Exam, ExamParams}, DcMotor};
/// let e = Exam::derive(&DcMotor::default(), &ExamParams::default())?;
/// assert_eq!(e.deadbeat.closed_loop.to_string(), "1/z");
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Exam {
    /// The motor.
    pub motor: DcMotor,
    /// The exam parameters.
    pub params: ExamParams,
    /// The plant `NSD(z)` (exam (1.1)).
    pub nsd: Nsd,
    /// Problem 1.
    pub pi: PiControl,
    /// Problem 2.
    pub deadbeat: DeadbeatControl,
    /// Problem 3.
    pub one_step_delay: OneStepDelay,
    /// Problem 4: the feedforward controller.
    pub feedforward: Feedforward,
    /// Problems 4 and 5: the loops with model = plant.
    pub nominal: CurrentLoops,
    /// Problem 6.
    pub sensitivity: ParameterSensitivity,
}

impl Exam {
    /// Derives problems 1–6, each once, in dependency order: the plant
    /// `NSD(z)` (one matrix exponential), `K`, the nominal controllers and
    /// loops (problems 1–5), then problem 6 on the same plant and `K` with the
    /// model's plant (a second matrix exponential). The problem functions
    /// ([`pi_control`] … [`parameter_sensitivity`]) give the same results one
    /// at a time, each re-deriving what it builds on.
    ///
    /// # Errors
    /// The errors of the problem functions; the first in the order of the
    /// problems.
    ///
    /// # Examples
    /// Golden `001.P1.CLP`; problem 4's tracking loops close around the
    /// plant of problem 1:
    /// ```
    /// use zplane_motor::{exam::{Exam, ExamParams}, DcMotor};
    /// let e = Exam::derive(&DcMotor::default(), &ExamParams::default())?;
    /// assert_eq!(format!("{:.4}", e.pi.controller.zpk()?), "2.7010 (z - 0.8805)/(z - 1)");
    /// assert_eq!(e.nominal.plant, e.nsd);
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    pub fn derive(m: &DcMotor, p: &ExamParams) -> Result<Self, MotorError> {
        Self::derive_on(m, p, nsd(m)?)
    }

    /// The same as [`Exam::derive`] (the name of earlier versions).
    ///
    /// # Errors
    /// As [`Exam::derive`].
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{exam::{Exam, ExamParams}, DcMotor};
    /// let (m, p) = (DcMotor::default(), ExamParams::default());
    /// assert_eq!(Exam::new(&m, &p)?, Exam::derive(&m, &p)?);
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    pub fn new(m: &DcMotor, p: &ExamParams) -> Result<Self, MotorError> {
        Self::derive(m, p)
    }

    /// Whether this is the seed's own motor and exam, so that the seed's
    /// printed values apply.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{exam::{Exam, ExamParams}, DcMotor, ParamName};
    /// let p = ExamParams::default();
    /// assert!(Exam::derive(&DcMotor::default(), &p)?.is_seed_case());
    /// let m = DcMotor::default().with(ParamName::Rp, DcMotor::default().lp);
    /// assert!(!Exam::derive(&m, &p)?.is_seed_case());
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn is_seed_case(&self) -> bool {
        self.motor == DcMotor::default() && self.params == ExamParams::default()
    }
}
