//! External input signals of a simulation.

use std::fmt;
use std::sync::Arc;

/// An external input `r(t)`, `t ≥ 0` (zero before 0).
///
/// Samplers read `r(kT)`, the right limit (so a unit step has `r(0) = 1`,
/// the Z-transform convention). A continuous block fed directly by an input
/// sees it interpolated linearly between the points of the fine grid, which
/// is exact for the step and the ramp (both are linear on every fine step);
/// a general function is approximated to `O(h²)` in the fine step `h`.
///
/// # Examples
/// ```
/// use zplane_diagram::InputSignal;
/// let r = InputSignal::function(|t| (2.0 * t).cos());
/// assert!((r.eval(0.0) - 1.0).abs() < 1e-15);
/// assert!((InputSignal::step().eval(0.0) - 1.0).abs() < 1e-15);
/// assert!((InputSignal::ramp(2.0).eval(0.5) - 1.0).abs() < 1e-15);
/// ```
#[derive(Clone)]
pub enum InputSignal {
    /// `amplitude · 1(t)`.
    Step {
        /// The step's height.
        amplitude: f64,
    },
    /// `slope · t · 1(t)`.
    Ramp {
        /// The ramp's slope, per second.
        slope: f64,
    },
    /// A general function of t, evaluated for `t ≥ 0` only.
    Function(Arc<dyn Fn(f64) -> f64 + Send + Sync>),
}

impl InputSignal {
    /// The unit step `1(t)`.
    ///
    /// # Examples
    /// ```
    /// use zplane_diagram::InputSignal;
    /// assert!((InputSignal::step().eval(3.0) - 1.0).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn step() -> Self {
        InputSignal::Step { amplitude: 1.0 }
    }

    /// The ramp `slope · t`.
    ///
    /// # Examples
    /// ```
    /// use zplane_diagram::InputSignal;
    /// assert!((InputSignal::ramp(0.5).eval(4.0) - 2.0).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn ramp(slope: f64) -> Self {
        InputSignal::Ramp { slope }
    }

    /// A general input `f(t)` for `t ≥ 0`.
    ///
    /// # Examples
    /// ```
    /// use zplane_diagram::InputSignal;
    /// let r = InputSignal::function(|t| (-t).exp());
    /// assert!((r.eval(0.0) - 1.0).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn function(f: impl Fn(f64) -> f64 + Send + Sync + 'static) -> Self {
        InputSignal::Function(Arc::new(f))
    }

    /// The value at `t ≥ 0` (the right limit at a jump).
    ///
    /// # Examples
    /// ```
    /// use zplane_diagram::InputSignal;
    /// assert!((InputSignal::step().eval(0.0) - 1.0).abs() < 1e-15); // 1(0+) = 1
    /// ```
    #[must_use]
    pub fn eval(&self, t: f64) -> f64 {
        match self {
            InputSignal::Step { amplitude } => *amplitude,
            InputSignal::Ramp { slope } => slope * t,
            InputSignal::Function(f) => f(t),
        }
    }

    /// Whether linear interpolation on the fine grid reproduces the signal
    /// exactly (steps and ramps).
    ///
    /// # Examples
    /// ```
    /// use zplane_diagram::InputSignal;
    /// assert!(InputSignal::step().is_piecewise_linear());
    /// assert!(!InputSignal::function(f64::sin).is_piecewise_linear());
    /// ```
    #[must_use]
    pub fn is_piecewise_linear(&self) -> bool {
        !matches!(self, InputSignal::Function(_))
    }
}

impl fmt::Debug for InputSignal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            InputSignal::Step { amplitude } => {
                f.debug_struct("Step").field("amplitude", amplitude).finish()
            }
            InputSignal::Ramp { slope } => f.debug_struct("Ramp").field("slope", slope).finish(),
            InputSignal::Function(_) => f.write_str("Function(..)"),
        }
    }
}
