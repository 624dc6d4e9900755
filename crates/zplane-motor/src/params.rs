//! The motor's parameters.

use num_traits::Signed;
use zplane_poly::Q;
use zplane_poly::parse::{ParseOptions, parse_expr};

use crate::MotorError;

/// The name of one motor parameter, as the seeds write it.
///
/// # Examples
/// ```
/// use zplane_motor::ParamName;
/// assert_eq!(ParamName::parse("T"), Some(ParamName::T));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ParamName {
    /// Armature resistance `R_p` in ohm.
    Rp,
    /// Armature inductance `L_p` in henry.
    Lp,
    /// Torque constant `K_T` in N·m/A.
    Kt,
    /// Back-EMF constant `K_e` in V·s/rad.
    Ke,
    /// Rotor inertia `J_m` in kg·m².
    Jm,
    /// Sample period `T` in seconds.
    T,
}

impl ParamName {
    /// Every parameter, in the order the seeds list them.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::ParamName;
    /// assert_eq!(ParamName::ALL.len(), 6);
    /// assert_eq!(ParamName::ALL[0], ParamName::Rp);
    /// ```
    pub const ALL: [ParamName; 6] = [Self::Rp, Self::Lp, Self::Kt, Self::Ke, Self::Jm, Self::T];
    /// The names accepted by [`DcMotor::set`].
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::ParamName;
    /// assert_eq!(ParamName::NAMES[2], "KT");
    /// assert_eq!(ParamName::NAMES.len(), ParamName::ALL.len());
    /// ```
    pub const NAMES: &'static [&'static str] = &["Rp", "Lp", "KT", "Ke", "Jm", "T"];

    /// The name as the seeds write it (`"Rp"`, `"KT"`, …).
    ///
    /// ```
    /// assert_eq!(zplane_motor::ParamName::Kt.as_str(), "KT");
    /// ```
    #[must_use]
    pub fn as_str(self) -> &'static str {
        Self::NAMES[self as usize]
    }

    /// Look a name up; case-insensitive, so `kt`, `KT` and `Kt` all name the
    /// torque constant.
    ///
    /// ```
    /// use zplane_motor::ParamName;
    /// assert_eq!(ParamName::parse("rp"), Some(ParamName::Rp));
    /// assert_eq!(ParamName::parse("R"), None);
    /// ```
    #[must_use]
    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.as_str().eq_ignore_ascii_case(name))
    }
}

/// A permanent-magnet DC motor with its sample period: the plant of both
/// seeds. All values are exact rationals, so that `--set Rp=5.2` means
/// exactly 26/5; derivations convert to `f64` only where an exponential
/// makes the result transcendental.
///
/// The default is the seeds' motor: `R_p = 2.6 Ω`, `L_p = 4.3 mH`,
/// `K_T = K_e = 0.14`, `J_m = 0.015·10⁻³ kg·m²`, `T = 0.2 ms`. The seeds never
/// list these together; they were recovered from the printed numbers
/// (`K_T T/J_m = 1.867`, `2/T = 10000`, `e^{-R_p T/L_p} = 0.8861`, `ω_n`, `ζ`)
/// and reproduce every one of them.
///
/// ```
/// use zplane_motor::{DcMotor, ParamName};
///
/// let mut m = DcMotor::default();
/// m.set("Rp", "5.2")?;
/// assert_eq!(m.get_f64(ParamName::Rp), 5.2);
/// assert!(m.set("Rq", "1").is_err());
/// assert!(m.set("Lp", "-1").is_err());
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct DcMotor {
    /// Armature resistance `R_p` (ohm).
    pub rp: Q,
    /// Armature inductance `L_p` (H).
    pub lp: Q,
    /// Torque constant `K_T` (N·m/A).
    pub kt: Q,
    /// Back-EMF constant `K_e` (V·s/rad).
    pub ke: Q,
    /// Rotor inertia `J_m` (kg·m²).
    pub jm: Q,
    /// Sample period `T` (s).
    pub t: Q,
}

fn q(num: i64, den: i64) -> Q {
    Q::new(num.into(), den.into())
}

impl Default for DcMotor {
    fn default() -> Self {
        Self {
            rp: q(13, 5),
            lp: q(43, 10_000),
            kt: q(7, 50),
            ke: q(7, 50),
            jm: q(15, 1_000_000),
            t: q(1, 5_000),
        }
    }
}

impl DcMotor {
    /// The value of one parameter.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{DcMotor, ParamName};
    /// let m = DcMotor::default();
    /// assert_eq!(m.param(ParamName::Rp), &m.rp);
    /// ```
    #[must_use]
    pub fn param(&self, p: ParamName) -> &Q {
        match p {
            ParamName::Rp => &self.rp,
            ParamName::Lp => &self.lp,
            ParamName::Kt => &self.kt,
            ParamName::Ke => &self.ke,
            ParamName::Jm => &self.jm,
            ParamName::T => &self.t,
        }
    }

    /// The value of one parameter as `f64`.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{DcMotor, ParamName};
    /// assert_eq!(DcMotor::default().get_f64(ParamName::Rp), 2.6);
    /// ```
    #[must_use]
    pub fn get_f64(&self, p: ParamName) -> f64 {
        zplane_poly::coeff::q_to_f64(self.param(p))
    }

    /// The value of a parameter named as the seeds write it, if it exists.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::DcMotor;
    /// let m = DcMotor::default();
    /// assert_eq!(m.get("kt"), Some(&m.kt));
    /// assert_eq!(m.get("R"), None);
    /// ```
    #[must_use]
    pub fn get(&self, name: &str) -> Option<&Q> {
        ParamName::parse(name).map(|p| self.param(p))
    }

    /// The same motor with one parameter replaced.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{DcMotor, ParamName};
    /// let m = DcMotor::default().with(ParamName::Ke, DcMotor::default().kt);
    /// assert_eq!(m.ke, m.kt);
    /// ```
    #[must_use]
    pub fn with(mut self, p: ParamName, value: Q) -> Self {
        *self.param_mut(p) = value;
        self
    }

    fn param_mut(&mut self, p: ParamName) -> &mut Q {
        match p {
            ParamName::Rp => &mut self.rp,
            ParamName::Lp => &mut self.lp,
            ParamName::Kt => &mut self.kt,
            ParamName::Ke => &mut self.ke,
            ParamName::Jm => &mut self.jm,
            ParamName::T => &mut self.t,
        }
    }

    /// Set a parameter from text: `name` as the seeds write it (any case),
    /// `value` an exact decimal, fraction or expression of numbers
    /// (`5.2`, `4.3e-3`, `26/5`). Every parameter must be positive.
    ///
    /// # Errors
    /// [`MotorError::UnknownParam`] for a name the motor lacks,
    /// [`MotorError::BadValue`] for a value that is not a positive number.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::DcMotor;
    /// let mut m = DcMotor::default();
    /// m.set("T", "1/1000")?;
    /// assert_eq!(m.get("T").map(|q| q.to_string()), Some("1/1000".to_string()));
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    pub fn set(&mut self, name: &str, value: &str) -> Result<(), MotorError> {
        let p = ParamName::parse(name).ok_or_else(|| MotorError::UnknownParam {
            name: name.to_string(),
            expected: ParamName::NAMES,
        })?;
        let bad = |reason| MotorError::BadValue {
            name: p.as_str().to_string(),
            value: value.to_string(),
            reason,
        };
        let parsed = parse_expr(value, &ParseOptions::default())
            .map_err(|_| bad("expected a number such as 5.2, 4.3e-3 or 26/5"))?;
        let ratio = parsed
            .expr
            .eval_ratio::<Q>(&|x: &Q| x.clone(), &|_| None)
            .map_err(|_| bad("expected a number such as 5.2, 4.3e-3 or 26/5"))?;
        let (num, den) = (ratio.num, ratio.den);
        if num.degree().unwrap_or(0) > 0 || den.degree().unwrap_or(0) > 0 || den.is_zero() {
            return Err(bad("expected a number, not an expression in a variable"));
        }
        let v = num.coeff(0) / den.coeff(0);
        if !v.is_positive() {
            return Err(bad("every motor parameter must be positive"));
        }
        *self.param_mut(p) = v;
        Ok(())
    }
}
