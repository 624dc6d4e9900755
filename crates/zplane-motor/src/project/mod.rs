//! The course project (seed 000): discrete-time models of the DC motor.
//!
//! Each problem of the project is one function of a [`DcMotor`] that returns
//! a struct with the analytic result (symbolic transfer functions and
//! coefficients over [`RatFn`](zplane_sym::RatFn) in the symbols `R_p, L_p,
//! K_T, K_e, J_m, T`, and closed forms as presentation trees) and the
//! numeric one (`f64`, or
//! exact rationals where no exponential enters), with `quantities()` listing
//! every number by name beside the golden record it answers and the value the
//! seed prints:
//!
//! | problem | function | what |
//! |---|---|---|
//! | A-1 | [`a1`] | `Θ/I_a`, `Ω_m/I_a` by the step-invariant method #1 |
//! | A-2 | [`a2`] | the RL subsystem `NSD(z)` with a hold (method #2) |
//! | B-1 | [`b1`] | `ω_n, ζ, φ, C_1T, C_2T, C_3T`, difference equations (4), (5), and the matrix-exponential check |
//! | B-2 | [`b2`] | the blocks of Fig. 4 and the exact pulse transfer functions |
//! | B-3 | [`b3`] | why the cascade of Fig. 2 and Fig. 3 is not Fig. 4 |
//! | C-1 | [`c1`] | Fig. 4 against Fig. 5 (continuous motor, sampler, hold) in time |
//!
//! ```
//! use zplane_motor::{project, DcMotor};
//!
//! let b2 = project::b2(&DcMotor::default())?;
//! assert!((b2.a1 - 0.880492433).abs() < 1e-9); // golden 000.B2.A1_B1
//! assert!((b2.b1 - 0.043720641).abs() < 1e-9);
//! # Ok::<(), zplane_motor::MotorError>(())
//! ```
//!
//! # Conventions
//! * The state is `x = [i_a, ω_m]`: `di_a/dt = -(R_p/L_p) i_a - (K_e/L_p) ω_m
//!   + e_a/L_p`, `dω_m/dt = (K_T/J_m) i_a`.
//! * Sampled signals are indexed by `k` (time `kT`); every simulation starts
//!   from rest.
//! * Closed forms are [`Expr`](zplane_poly::expr::Expr) trees, so their
//!   text, LaTeX and MathML agree; names follow the expression language
//!   (`omega_n`, `C_1T`, `I_a*`).

mod a1;
mod a2;
mod b1;
mod b2;
mod b3;
mod c1;
mod num;
mod symbols;

pub use a1::{ProblemA1, a1};
pub use a2::{ProblemA2, a2};
pub(crate) use b1::zeta_sq;
pub use b1::{Damping, ExactZoh, ProblemB1, SampledEquation, Term, b1, exact_zoh};
pub use b2::{ProblemB2, b2};
pub use b3::{B3_STEPS, ProblemB3, b3};
pub use c1::{
    C1_FREQUENCIES, C1_SAMPLES, C1_SUBSTEPS, C1Input, C1Run, Fig5Trace, FreqPoint, ProblemC1, c1,
    simulate_fig4, simulate_fig5,
};
pub(crate) use num::z_domain;
pub use symbols::{MotorSymbols, motor_symbol};

use crate::{DcMotor, MotorError, Quantity};

/// Every problem of the project, each derived once in dependency order:
/// B-1 (with the plant's matrix exponential), B-2 on it (holding it in
/// `b2.b1_problem`), A-1, A-2, then B-3 on A-1, A-2 and B-2, and C-1 on
/// B-2. The problem functions ([`a1`] … [`c1`]) derive the same results one
/// at a time, each re-deriving what it builds on.
///
/// # Examples
/// ```
/// use zplane_motor::{project, DcMotor};
/// let p = project::Project::derive(&DcMotor::default())?;
/// assert!((p.b1().omega_n - 551.2494617).abs() < 1e-6); // golden 000.B1.wn
/// // B-3 compares the cascade with the B-2 it was derived on.
/// assert_eq!(p.b3.exact_w_over_ea, p.b2.w_over_ea);
/// assert_eq!(p.quantities().len(), project::quantities(&DcMotor::default())?.len());
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone)]
pub struct Project {
    /// Problem A-1.
    pub a1: ProblemA1,
    /// Problem A-2.
    pub a2: ProblemA2,
    /// Problem B-2, with B-1 in its field `b1_problem` (also [`Project::b1`]).
    pub b2: ProblemB2,
    /// Problem B-3.
    pub b3: ProblemB3,
    /// Problem C-1.
    pub c1: ProblemC1,
}

impl Project {
    /// Derives every problem for the motor, each once.
    ///
    /// # Errors
    /// As the problem functions ([`a1`] … [`c1`]); the first failing
    /// problem in the order B-1, B-2, A-1, A-2, B-3, C-1.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{project::Project, DcMotor};
    /// let p = Project::derive(&DcMotor::default())?;
    /// assert_eq!(p.b3.exact_w_over_ea, p.b2.w_over_ea);
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    pub fn derive(m: &DcMotor) -> Result<Self, MotorError> {
        let b2 = b2::b2_with(m, b1(m)?)?;
        let a1 = a1(m)?;
        let a2 = a2(m)?;
        let b3 = b3::b3_with(m, &a1, &a2, &b2)?;
        let c1 = c1::c1_with(m, &b2)?;
        Ok(Project { a1, a2, b2, b3, c1 })
    }

    /// The same as [`Project::derive`] (the name of earlier versions).
    ///
    /// # Errors
    /// As [`Project::derive`].
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{project::Project, DcMotor};
    /// let p = Project::new(&DcMotor::default())?;
    /// assert_eq!(p.c1.runs.len(), 3);
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    pub fn new(m: &DcMotor) -> Result<Self, MotorError> {
        Self::derive(m)
    }

    /// Problem B-1 (held by B-2, which builds on it).
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{project::{Damping, Project}, DcMotor};
    /// let p = Project::derive(&DcMotor::default())?;
    /// assert_eq!(p.b1().damping, Damping::Under);
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn b1(&self) -> &ProblemB1 {
        &self.b2.b1_problem
    }

    /// Every quantity, problem by problem (A-1, A-2, B-1, B-2, B-3, C-1).
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{project::Project, DcMotor};
    /// let qs = Project::derive(&DcMotor::default())?.quantities();
    /// assert_eq!(qs[0].id, "000.A1.T_over_Jm");
    /// assert!(qs.iter().any(|q| q.id == "000.C1.step_response"));
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn quantities(&self) -> Vec<Quantity> {
        let mut out = self.a1.quantities();
        out.extend(self.a2.quantities());
        out.extend(self.b1().quantities());
        out.extend(self.b2.quantities());
        out.extend(self.b3.quantities());
        out.extend(self.c1.quantities());
        out
    }
}

/// Every quantity of the project, problem by problem (A-1, A-2, B-1, B-2,
/// B-3, C-1): the list the text table, the JSON output and the report show.
///
/// # Errors
/// As the problem functions ([`a1`] … [`c1`]).
///
/// # Examples
/// ```
/// use zplane_motor::{project, DcMotor};
/// let qs = project::quantities(&DcMotor::default())?;
/// let wn = qs.iter().find(|q| q.id == "000.B1.wn").unwrap();
/// assert_eq!(wn.name, "B1.wn");
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn quantities(m: &DcMotor) -> Result<Vec<Quantity>, MotorError> {
    Ok(Project::derive(m)?.quantities())
}
