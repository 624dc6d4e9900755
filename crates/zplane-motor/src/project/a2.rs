//! Problem A-2: the electrical subsystem alone, with a hold on its input
//! ("method #2").
//!
//! `e_a - e_b = R_p i_a + L_p di_a/dt` with `e_a - e_b` held over each period:
//!
//! ```text
//! NSD(z) = I_a/(E_a - E_b) = Z{(1 - e^{-sT}) / (s (L_p s + R_p))}
//!        = (1/R_p)(1 - e^{-R_p T/L_p})/(z - e^{-R_p T/L_p})
//! i_a(k+1) = e^{-R_p T/L_p} i_a(k) + ((1 - e^{-R_p T/L_p})/R_p) [e_a(k) - e_b(k)]
//! ```
//!
//! computed symbolically by residues ([`c2d_sym`]) and exactly for the motor
//! ([`c2d_exact`]: the pole is the atom `e^{-26/215}`). The back EMF `e_b`
//! is treated as an independent held input, which is why B-3 finds that this
//! block, cascaded with A-1's, is not the exact model.
//!
//! # References
//! Seed 000, Problem A-2, steps 1–6; golden records `000.A2.*`.

use std::collections::HashMap;

use zplane_poly::expr::Expr;
use zplane_poly::{Poly, Q};
use zplane_sym::RatFn;
use zplane_tf::c2d::{C2dOptions, c2d_exact, c2d_sym};
use zplane_tf::{DiffEq, S, Tf, Z};

use super::b1::{with_seed, with_seed_text};
use super::num::{eval_tf, tf_values, z_domain};
use super::symbols::MotorSymbols;
use crate::prose::m::{exp, frac, one_minus, pr, s};
use crate::{DcMotor, MotorError, Quantity, Value};

/// Problem A-2: the RL circuit's pulse transfer function `NSD(z)` with a hold.
///
/// # Examples
/// ```
/// use zplane_motor::{project, DcMotor};
/// let a = project::a2(&DcMotor::default())?;
/// assert_eq!(a.rp_over_lp.to_string(), "26000/43");
/// assert_eq!(a.nsd_exact.den().coeff(0).to_string(), "-exp(-26/215)");
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone)]
pub struct ProblemA2 {
    /// `R_p/L_p` (1/s; the seed calls it `τ`), exact.
    pub rp_over_lp: Q,
    /// The pole `e^{-R_p T/L_p}`.
    pub pole: f64,
    /// The gain `(1 - e^{-R_p T/L_p})/R_p` (1/Ω).
    pub gain: f64,
    /// `NSD(z)` in the symbols `R_p, L_p, T`.
    pub nsd_sym: Tf<Z, RatFn>,
    /// `NSD(z)` for the motor, exact in the atom `e^{-R_p T/L_p}`.
    pub nsd_exact: Tf<Z, RatFn>,
    /// `NSD(z)` for the motor, numeric.
    pub nsd: Tf<Z, f64>,
    /// `i_a(k) = e^{-R_p T/L_p} i_a(k-1) + … [e_a - e_b](k-1)`, symbolic.
    pub eq_sym: DiffEq<RatFn>,
    /// The same, numeric.
    pub eq: DiffEq<f64>,
    is_seed_motor: bool,
}

/// Problem A-2 for the motor.
///
/// # Errors
/// [`MotorError::BadValue`] for a parameter that is not positive;
/// [`MotorError::C2d`], [`MotorError::Tf`], [`MotorError::Sym`] from the
/// lower layers (not expected for positive parameters).
///
/// # Examples
/// Golden `000.A2.exp` and `000.A2.gain` (the seed prints 0.8861 and 0.0438):
/// ```
/// use zplane_motor::{project, DcMotor};
/// let a = project::a2(&DcMotor::default())?;
/// assert!((a.pole - 0.8860957781).abs() < 1e-10);
/// assert!((a.gain - 0.04380931613).abs() < 1e-11);
/// assert_eq!(format!("{:.4}", a.nsd.zinv()), "0.04381 z^-1/(1 - 0.8861z^-1)");
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn a2(m: &DcMotor) -> Result<ProblemA2, MotorError> {
    super::symbols::check_params(m)?;
    crate::runs::record("A-2");
    let sy = MotorSymbols::new();
    let z = z_domain(&m.t)?;
    let opts = C2dOptions::default();
    let (n, d) = c2d_sym(
        &Poly::one(),
        &Poly::from_descending([sy.lp.clone(), sy.rp.clone()]),
        &sy.t,
        &opts,
    )?;
    let nsd_sym = Tf::try_new(n, d, z.clone())?;
    let g = Tf::<S, Q>::try_s(Poly::one(), Poly::from_descending([m.lp.clone(), m.rp.clone()]))?;
    let nsd_exact = c2d_exact(&g, &m.t, &opts)?;
    let nsd = eval_tf(&nsd_exact, &HashMap::new(), "NSD(z)")?;
    let pole = -nsd.den().coeff(0);
    let gain = nsd.num().coeff(0);
    let input = "(e_a - e_b)";
    Ok(ProblemA2 {
        rp_over_lp: &m.rp / &m.lp,
        pole,
        gain,
        eq_sym: nsd_sym.difference_equation()?.with_names("i_a", input),
        eq: nsd.difference_equation()?.with_names("i_a", input),
        nsd_sym,
        nsd_exact,
        nsd,
        is_seed_motor: *m == DcMotor::default(),
    })
}

impl ProblemA2 {
    /// Every number of A-2 by name, with its golden id and the seed's value.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{project, DcMotor};
    /// let qs = project::a2(&DcMotor::default())?.quantities();
    /// assert!(!qs.is_empty() && qs.iter().all(|q| q.value.is_finite()));
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn quantities(&self) -> Vec<Quantity> {
        let sm = self.is_seed_motor;
        let r = Value::Real;
        let mut v = vec![
            with_seed_text(
                Quantity::new(
                    "000.A2.Rp_over_Lp",
                    "A2.Rp_over_Lp",
                    frac(s("R_p"), s("L_p")),
                    r(zplane_poly::coeff::q_to_f64(&self.rp_over_lp)),
                )
                .unit("1/s"),
                sm,
                "2600/4.3",
                true,
                Some("the seed calls this rate tau; it is the reciprocal of the time constant"),
            ),
            with_seed(
                Quantity::new("000.A2.exp", "A2.exp", pole(), r(self.pole)),
                sm,
                "0.8861",
                None,
            ),
            with_seed(
                Quantity::new(
                    "000.A2.gain",
                    "A2.gain",
                    frac(one_minus(pole()), s("R_p")),
                    r(self.gain),
                )
                .unit("1/ohm"),
                sm,
                "0.0438",
                None,
            ),
        ];
        let (num, den) = tf_values(&self.nsd);
        let tex = self.nsd_sym.to_expr();
        v.push(Quantity::new("000.A2.NSD", "A2.NSD.num", tex.clone(), num));
        v.push(Quantity::new("000.A2.NSD", "A2.NSD.den", tex, den));
        v
    }
}

/// `e^{-(R_p/L_p) T}`, the pole of the electrical block.
fn pole() -> Expr {
    exp(pr(vec![frac(s("R_p"), s("L_p")), s("T")]).negate())
}
