//! Problem A-1: the mechanical subsystem driven by the armature current,
//! discretised by the step-invariant method ("method #1").
//!
//! `J_m θ'' = K_T i_a` with `i_a` held over each period gives, sample to
//! sample, `ω_m(k) = ω_m(k-1) + (K_T T/J_m) i_a(k-1)` and
//! `θ(k) = θ(k-1) + T ω_m(k-1) + (K_T T^2/(2 J_m)) i_a(k-1)`, so
//!
//! ```text
//! Ω_m/I_a = (K_T T/J_m) z^-1/(1 - z^-1)
//! Θ/I_a   = (K_T T^2/(2 J_m)) z^-1 (1 + z^-1)/(1 - 2z^-1 + z^-2)
//! Θ/Ω_m   = (T/2)(1 + z^-1)/(1 - z^-1)         (the trapezoidal integrator)
//! ```
//!
//! These are the ZOH equivalents of `K_T/(J_m s)` and `K_T/(J_m s^2)`, computed
//! here symbolically by residues ([`c2d_sym`]); all poles are at `s = 0`, so
//! the motor's values give exact rationals.
//!
//! # References
//! Seed 000, Problem A-1, steps 1–11; golden records `000.A1.*`.

use zplane_poly::coeff::q_to_f64;
use zplane_poly::{Poly, Q};
use zplane_sym::RatFn;
use zplane_tf::c2d::{C2dOptions, c2d_sym};
use zplane_tf::{DiffEq, Tf, Z};

use super::b1::{with_seed, with_seed_text};
use super::num::{eval_tf_exact, tf_values, z_domain};
use super::symbols::{MotorSymbols, exact_values};
use crate::prose::m::{frac, n, pow, pr, s};
use crate::{DcMotor, MotorError, Quantity, Value};

/// Problem A-1: `Θ/I_a`, `Ω_m/I_a` and `Θ/Ω_m`, symbolic and exact, with
/// their difference equations.
///
/// # Examples
/// ```
/// use zplane_motor::{project, DcMotor};
/// let a = project::a1(&DcMotor::default())?;
/// assert_eq!(a.omega_over_ia.to_string(), "(28/15)/(z - 1)");
/// assert_eq!(a.omega_eq_sym.to_string(), "ω_m(k) = ω_m(k-1) + (K_T T / J_m) i_a(k-1)");
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone)]
pub struct ProblemA1 {
    /// `T/J_m`, exact.
    pub t_over_jm: Q,
    /// `K_T T/J_m`, exact: the coefficient of the speed equation.
    pub kt_t_over_jm: Q,
    /// `K_T T^2/(2 J_m)`, exact: the gain of the position model.
    pub kt_t2_over_2jm: Q,
    /// `Θ/I_a` in the symbols `K_T, J_m, T`.
    pub theta_over_ia_sym: Tf<Z, RatFn>,
    /// `Θ/I_a` for the motor, exact.
    pub theta_over_ia: Tf<Z, Q>,
    /// `Ω_m/I_a`, symbolic.
    pub omega_over_ia_sym: Tf<Z, RatFn>,
    /// `Ω_m/I_a`, exact.
    pub omega_over_ia: Tf<Z, Q>,
    /// `Θ/Ω_m = (T/2)(z + 1)/(z - 1)`, symbolic (Fig. 2's integrator block).
    pub theta_over_omega_sym: Tf<Z, RatFn>,
    /// `Θ/Ω_m`, exact.
    pub theta_over_omega: Tf<Z, Q>,
    /// `θ(k) = 2θ(k-1) - θ(k-2) + (K_T T^2/(2 J_m)) [i_a(k-1) + i_a(k-2)]`, symbolic.
    pub theta_eq_sym: DiffEq<RatFn>,
    /// The same with the motor's numbers, exact.
    pub theta_eq: DiffEq<Q>,
    /// `ω_m(k) = ω_m(k-1) + (K_T T/J_m) i_a(k-1)`, symbolic.
    pub omega_eq_sym: DiffEq<RatFn>,
    /// The same, exact.
    pub omega_eq: DiffEq<Q>,
    is_seed_motor: bool,
}

/// Problem A-1 for the motor.
///
/// # Errors
/// [`MotorError::BadValue`] for a parameter that is not positive;
/// [`MotorError::C2d`], [`MotorError::Tf`] or [`MotorError::Sym`] from the
/// lower layers (not expected for positive parameters).
///
/// # Examples
/// Golden `000.A1.KT_T2_over_2Jm` (`7/37500`) and the seed's printed equation:
/// ```
/// use zplane_motor::{project, DcMotor};
/// let a = project::a1(&DcMotor::default())?;
/// assert_eq!(a.kt_t2_over_2jm.to_string(), "7/37500");
/// assert_eq!(format!("{:.4}", a.theta_eq), "θ(k) = 2θ(k-1) - θ(k-2) + 1.867×10^-4 [i_a(k-1) + i_a(k-2)]");
/// assert_eq!(a.theta_over_ia_sym.to_string(), "((K_T T^2 / (2 J_m))z + K_T T^2 / (2 J_m))/(z^2 - 2z + 1)");
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn a1(m: &DcMotor) -> Result<ProblemA1, MotorError> {
    super::symbols::check_params(m)?;
    crate::runs::record("A-1");
    let sy = MotorSymbols::new();
    let z = z_domain(&m.t)?;
    let opts = C2dOptions::default();
    let num = Poly::constant(sy.kt.clone());
    let zero = RatFn::zero_value();
    let (n2, d2) = c2d_sym(
        &num,
        &Poly::from_descending([sy.jm.clone(), zero.clone(), zero.clone()]),
        &sy.t,
        &opts,
    )?;
    let (n1, d1) = c2d_sym(&num, &Poly::from_descending([sy.jm.clone(), zero]), &sy.t, &opts)?;
    let theta_over_ia_sym = Tf::try_new(n2, d2, z.clone())?;
    let omega_over_ia_sym = Tf::try_new(n1, d1, z.clone())?;
    let theta_over_omega_sym = theta_over_ia_sym.try_div(&omega_over_ia_sym)?;
    let vals = exact_values(m);
    let theta_over_ia = eval_tf_exact(&theta_over_ia_sym, &vals)?;
    let omega_over_ia = eval_tf_exact(&omega_over_ia_sym, &vals)?;
    let theta_over_omega = eval_tf_exact(&theta_over_omega_sym, &vals)?;
    let names = |e: DiffEq<RatFn>, o| e.with_names(o, "i_a");
    Ok(ProblemA1 {
        t_over_jm: &m.t / &m.jm,
        kt_t_over_jm: &(&m.kt * &m.t) / &m.jm,
        kt_t2_over_2jm: &(&(&m.kt * &m.t) * &m.t) / &(Q::from_integer(2.into()) * &m.jm),
        theta_eq_sym: names(theta_over_ia_sym.difference_equation()?, "θ"),
        omega_eq_sym: names(omega_over_ia_sym.difference_equation()?, "ω_m"),
        theta_eq: theta_over_ia.difference_equation()?.with_names("θ", "i_a"),
        omega_eq: omega_over_ia.difference_equation()?.with_names("ω_m", "i_a"),
        theta_over_ia_sym,
        theta_over_ia,
        omega_over_ia_sym,
        omega_over_ia,
        theta_over_omega_sym,
        theta_over_omega,
        is_seed_motor: *m == DcMotor::default(),
    })
}

impl ProblemA1 {
    /// Every number of A-1 by name, with its golden id and the seed's value.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{project, DcMotor};
    /// let qs = project::a1(&DcMotor::default())?.quantities();
    /// assert!(!qs.is_empty() && qs.iter().all(|q| q.value.is_finite()));
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn quantities(&self) -> Vec<Quantity> {
        let sm = self.is_seed_motor;
        let r = |q: &Q| Value::Real(q_to_f64(q));
        let mut v = vec![
            with_seed(
                Quantity::new(
                    "000.A1.T_over_Jm",
                    "A1.T_over_Jm",
                    frac(s("T"), s("J_m")),
                    r(&self.t_over_jm),
                ),
                sm,
                "13.333",
                None,
            ),
            with_seed(
                Quantity::new(
                    "000.A1.KT_T_over_Jm",
                    "A1.KT_T_over_Jm",
                    frac(pr(vec![s("K_T"), s("T")]), s("J_m")),
                    r(&self.kt_t_over_jm),
                ),
                sm,
                "1.867",
                None,
            ),
            with_seed(
                Quantity::new(
                    "000.A1.KT_T2_over_2Jm",
                    "A1.KT_T2_over_2Jm",
                    frac(pr(vec![s("K_T"), pow(s("T"), 2)]), pr(vec![n(2), s("J_m")])),
                    r(&self.kt_t2_over_2jm),
                ),
                sm,
                "1.867e-4",
                None,
            ),
        ];
        let g = self.theta_over_ia.to_f64();
        let (num, den) = tf_values(&g);
        let tex = self.theta_over_ia_sym.to_expr();
        v.push(with_seed_text(
            Quantity::new("000.A1.theta_Ia_tf", "A1.theta_over_Ia.num", tex.clone(), num),
            sm,
            "1.867e-4 z^-1(1+z^-1)/(1-2z^-1+z^-2)",
            true,
            None,
        ));
        v.push(Quantity::new("000.A1.theta_Ia_tf", "A1.theta_over_Ia.den", tex, den));
        let g = self.omega_over_ia.to_f64();
        let (num, den) = tf_values(&g);
        let tex = self.omega_over_ia_sym.to_expr();
        v.push(with_seed_text(
            Quantity::new("000.A1.omega_Ia_tf", "A1.omega_over_Ia.num", tex.clone(), num),
            sm,
            "1.867 z^-1/(1-z^-1)",
            true,
            None,
        ));
        v.push(Quantity::new("000.A1.omega_Ia_tf", "A1.omega_over_Ia.den", tex, den));
        let half_t = self.theta_over_omega.num().leading_coeff();
        v.push(with_seed_text(
            Quantity::new(
                "000.A1.theta_omega_tf",
                "A1.theta_over_omega.gain",
                frac(s("T"), n(2)),
                r(&half_t),
            ),
            sm,
            "T/2",
            true,
            None,
        ));
        v
    }
}
