//! The symbols of the analytic results and their values for a motor.

use std::collections::HashMap;

use zplane_poly::coeff::q_to_f64;
use zplane_sym::{RatFn, Symbol};

use crate::{DcMotor, MotorError, ParamName};

/// The symbol of a motor parameter in the analytic results: `R_p`, `L_p`,
/// `K_T`, `K_e`, `J_m`, `T` (LaTeX `R_{p}`, …).
///
/// # Examples
/// ```
/// use zplane_motor::{project::motor_symbol, ParamName};
/// assert_eq!(motor_symbol(ParamName::Kt).name(), "K_T");
/// assert_eq!(motor_symbol(ParamName::Kt).latex(), "K_{T}");
/// ```
#[must_use]
pub fn motor_symbol(p: ParamName) -> Symbol {
    Symbol::new(match p {
        ParamName::Rp => "R_p",
        ParamName::Lp => "L_p",
        ParamName::Kt => "K_T",
        ParamName::Ke => "K_e",
        ParamName::Jm => "J_m",
        ParamName::T => "T",
    })
}

/// The symbols of the analytic results as rational functions: the six
/// parameters, and the seed's derived constants `ω_n` (`omega_n`), `ζ`
/// (`zeta`) and the damped frequency `ω_d = ω_n \sqrt{|1 - ζ^2|}`
/// (`omega_d`), which are irrational in the parameters and so stay symbols
/// of their own.
///
/// # Examples
/// ```
/// use zplane_motor::project::MotorSymbols;
/// let s = MotorSymbols::new();
/// assert_eq!((&s.kt * &s.t).to_latex(), "K_{T} T");
/// assert_eq!(s.omega_n.to_latex(), "\\omega_{n}");
/// ```
#[derive(Debug, Clone)]
pub struct MotorSymbols {
    /// `R_p`.
    pub rp: RatFn,
    /// `L_p`.
    pub lp: RatFn,
    /// `K_T`.
    pub kt: RatFn,
    /// `K_e`.
    pub ke: RatFn,
    /// `J_m`.
    pub jm: RatFn,
    /// `T`.
    pub t: RatFn,
    /// `ω_n`.
    pub omega_n: RatFn,
    /// `ζ`.
    pub zeta: RatFn,
    /// `ω_d`.
    pub omega_d: RatFn,
}

impl Default for MotorSymbols {
    fn default() -> Self {
        Self::new()
    }
}

impl MotorSymbols {
    /// The symbols.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{project::{motor_symbol, MotorSymbols}, ParamName};
    /// let s = MotorSymbols::new();
    /// assert_eq!(s.rp, zplane_sym::RatFn::var(motor_symbol(ParamName::Rp)));
    /// assert_eq!(s.zeta, zplane_sym::RatFn::symbol("zeta"));
    /// ```
    #[must_use]
    pub fn new() -> Self {
        let p = |n| RatFn::var(motor_symbol(n));
        MotorSymbols {
            rp: p(ParamName::Rp),
            lp: p(ParamName::Lp),
            kt: p(ParamName::Kt),
            ke: p(ParamName::Ke),
            jm: p(ParamName::Jm),
            t: p(ParamName::T),
            omega_n: RatFn::symbol("omega_n"),
            zeta: RatFn::symbol("zeta"),
            omega_d: RatFn::symbol("omega_d"),
        }
    }

    /// `ω_n^2 = K_e K_T / (J_m L_p)`, rational in the parameters.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{project, DcMotor};
    /// let b = project::b1(&DcMotor::default())?;
    /// let wn2 = b.eval_symbolic(&project::MotorSymbols::new().omega_n_sq())?;
    /// assert!((wn2.sqrt() - 551.2494617).abs() < 1e-6); // golden 000.B1.wn
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn omega_n_sq(&self) -> RatFn {
        &(&self.ke * &self.kt) / &(&self.jm * &self.lp)
    }
}

/// Checks that every parameter is positive (a motor built with
/// [`DcMotor::with`] is not checked as [`DcMotor::set`] checks it).
pub(crate) fn check_params(m: &DcMotor) -> Result<(), MotorError> {
    use num_traits::Signed;
    for p in ParamName::ALL {
        if !m.param(p).is_positive() {
            return Err(MotorError::BadValue {
                name: p.as_str().to_string(),
                value: m.param(p).to_string(),
                reason: "every motor parameter must be positive",
            });
        }
    }
    Ok(())
}

/// The values of the six parameter symbols (exactly) for the motor.
pub(crate) fn exact_values(m: &DcMotor) -> HashMap<Symbol, zplane_poly::Q> {
    ParamName::ALL.iter().map(|&p| (motor_symbol(p), m.param(p).clone())).collect()
}

/// The `f64` values of every symbol for the motor, `ω_n`, `ζ`, `ω_d` included.
pub(crate) fn f64_values(
    m: &DcMotor,
    omega_n: f64,
    zeta: f64,
    omega_d: f64,
) -> HashMap<Symbol, f64> {
    let mut v: HashMap<Symbol, f64> =
        ParamName::ALL.iter().map(|&p| (motor_symbol(p), q_to_f64(m.param(p)))).collect();
    v.insert(Symbol::new("omega_n"), omega_n);
    v.insert(Symbol::new("zeta"), zeta);
    v.insert(Symbol::new("omega_d"), omega_d);
    v
}

/// Evaluates a symbolic result, checking that it is finite.
pub(crate) fn eval(
    r: &RatFn,
    values: &HashMap<Symbol, f64>,
    what: &'static str,
) -> Result<f64, MotorError> {
    let x = r.eval_f64(values)?;
    if x.is_finite() { Ok(x) } else { Err(MotorError::NotFinite { what, value: x }) }
}
