//! The exam's plant `NSD(z) = B1 z^-1/(1 - A1 z^-1)` (exam (1.1)): the
//! electrical block of the course project's Fig. 4, with `A1 = Φ11` and
//! `B1 = Γ1` of the exact zero-order-hold discretisation of the two-state
//! motor `x = [i_a, ω_m]` (back EMF included), the back-EMF path `-K_e W(z)`
//! being closed outside the block.
//!
//! # References
//! Course project, part B-2, Fig. 4; exam equation (1.1). Golden records
//! `000.B2.A1_B1` and `001.NSD`.

use zplane_poly::coeff::f64_to_q;
use zplane_poly::{Poly, Q};
use zplane_tf::{Tf, Z};

use crate::project::{ExactZoh, z_domain};
use crate::{DcMotor, MotorError};

/// The exam's plant `NSD(z) = B1 z^-1/(1 - A1 z^-1)` for one motor.
///
/// # Examples
/// Golden `001.NSD`: `A1 = 0.880492433`, `B1 = 0.043720641`.
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let n = exam::nsd(&DcMotor::default())?;
/// assert!((n.a1 / 0.880492433 - 1.0).abs() < 1e-6);
/// assert!((n.b1 / 0.043720641 - 1.0).abs() < 1e-6);
/// assert_eq!(format!("{:.4}", n.tf.zpk()?), "0.0437/(z - 0.8805)");
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Nsd {
    /// `A1 = Φ11`, the pole of the electrical block.
    pub a1: f64,
    /// `B1 = Γ1`, its gain.
    pub b1: f64,
    /// `B1/(z - A1)` with the motor's sample period.
    pub tf: Tf<Z, f64>,
}

/// A finite `f64` as the exact rational it is.
pub(crate) fn exact(x: f64, what: &'static str) -> Result<Q, MotorError> {
    f64_to_q(x).ok_or(MotorError::NotFinite { what, value: x })
}

/// The exam's plant `NSD(z)` for a motor: `A1 = Φ11`, `B1 = Γ1` of the exact
/// zero-order hold of the two-state model (matrix exponential).
///
/// # Errors
/// [`MotorError::C2d`] when the matrix exponential fails (a sample period or
/// parameters so large that it overflows).
///
/// # Examples
/// ```
/// use zplane_motor::{exam::nsd, DcMotor};
/// let n = nsd(&DcMotor::default())?;
/// assert!((n.a1 - 0.8805).abs() < 1e-4 && n.b1 > 0.0);
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn nsd(m: &DcMotor) -> Result<Nsd, MotorError> {
    // The course project's exact ZOH of the two-state model (Problem B-1).
    Nsd::from_zoh(&crate::project::exact_zoh(m)?, m)
}

impl Nsd {
    /// The plant from the motor's exact ZOH matrices (B-1's matrix
    /// exponential): `A1 = Φ11`, `B1 = Γ1`.
    pub(crate) fn from_zoh(zoh: &ExactZoh, m: &DcMotor) -> Result<Self, MotorError> {
        crate::runs::record("NSD");
        let (a1, b1) = (zoh.phi[0][0], zoh.gamma[0]);
        for (what, v) in [("A1", a1), ("B1", b1)] {
            if !v.is_finite() {
                return Err(MotorError::NotFinite { what, value: v });
            }
        }
        let tf =
            Tf::try_new(Poly::constant(b1), Poly::from_descending([1.0, -a1]), z_domain(&m.t)?)?;
        Ok(Nsd { a1, b1, tf })
    }

    /// The same plant over exact rationals (the `f64` values taken exactly),
    /// so that a plant and a model with equal numbers cancel exactly.
    pub(crate) fn exact_tf(&self) -> Result<Tf<Z, Q>, MotorError> {
        let (a1, b1) = (exact(self.a1, "A1")?, exact(self.b1, "B1")?);
        Ok(Tf::try_new(
            Poly::constant(b1),
            Poly::from_ascending(vec![-a1, Q::from_integer(1.into())]),
            self.tf.domain().clone(),
        )?)
    }
}
