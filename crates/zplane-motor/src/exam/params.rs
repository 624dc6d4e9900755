//! The exam's design and test parameters.

use zplane_poly::Q;
use zplane_poly::coeff::{q_to_f64, q_to_string};

use crate::MotorError;

/// The numbers the exam fixes besides the motor: the bandwidth of the PI
/// loop, the test signals of problems 3–5, the resistance error of
/// problem 6, and how long the simulations run.
///
/// # Examples
/// ```
/// use zplane_motor::exam::ExamParams;
/// let p = ExamParams::default();
/// assert!((p.bandwidth() - 2.0 * std::f64::consts::PI * 100.0).abs() < 1e-12);
/// assert_eq!(p.rp_hat_factor.to_string(), "4");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ExamParams {
    /// Closed-loop bandwidth of the PI design in Hz, exact: `BW = 2π·f`
    /// (exam problem 1: 100 Hz).
    pub bandwidth_hz: Q,
    /// Frequency of the sine current command in Hz (problems 3, 4: 100 Hz).
    pub command_hz: f64,
    /// Amplitude of the current command in A (1 A).
    pub command_amplitude: f64,
    /// Frequency of the sine voltage disturbance in Hz (problem 5: 100 Hz).
    pub disturbance_hz: f64,
    /// Amplitude of the voltage disturbance in V (1 V).
    pub disturbance_amplitude: f64,
    /// The resistance error of problem 6: the controllers are designed for
    /// `R̂_p = factor · R_p` (4), the plant keeps `R_p`.
    pub rp_hat_factor: Q,
    /// Length of the simulated responses in seconds (0.03 s, three periods
    /// of 100 Hz); the series hold `round(duration/T) + 1` samples.
    pub duration: f64,
}

impl Default for ExamParams {
    fn default() -> Self {
        Self {
            bandwidth_hz: Q::from_integer(100.into()),
            command_hz: 100.0,
            command_amplitude: 1.0,
            disturbance_hz: 100.0,
            disturbance_amplitude: 1.0,
            rp_hat_factor: Q::from_integer(4.into()),
            duration: 0.03,
        }
    }
}

/// The longest simulation, in samples, that the problem functions accept.
///
/// # Examples
/// ```
/// assert_eq!(zplane_motor::exam::MAX_SAMPLES, 1_000_000);
/// ```
pub const MAX_SAMPLES: usize = 1_000_000;

impl ExamParams {
    /// Checks that every number is usable: a positive bandwidth and
    /// resistance factor, finite non-negative test frequencies, finite
    /// amplitudes, and a duration of at most [`MAX_SAMPLES`] samples of `t`.
    ///
    /// # Errors
    /// [`MotorError::BadValue`] naming the first field that is not.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::exam::ExamParams;
    /// use zplane_poly::Q;
    /// let t = Q::new(1.into(), 5000.into());
    /// assert!(ExamParams::default().validate(&t).is_ok());
    /// let bad = ExamParams { bandwidth_hz: Q::from_integer((-1).into()), ..Default::default() };
    /// assert!(bad.validate(&t).unwrap_err().to_string().contains("bandwidth_hz"));
    /// ```
    pub fn validate(&self, t: &Q) -> Result<(), MotorError> {
        let zero = Q::from_integer(0.into());
        let bad = |name: &str, value: String, reason: &'static str| {
            Err(MotorError::BadValue { name: name.to_string(), value, reason })
        };
        if self.bandwidth_hz <= zero {
            return bad(
                "bandwidth_hz",
                q_to_string(&self.bandwidth_hz),
                "the bandwidth must be positive",
            );
        }
        if self.rp_hat_factor <= zero {
            return bad(
                "rp_hat_factor",
                q_to_string(&self.rp_hat_factor),
                "the resistance factor must be positive",
            );
        }
        for (name, v) in [("command_hz", self.command_hz), ("disturbance_hz", self.disturbance_hz)]
        {
            if !(v.is_finite() && v >= 0.0) {
                return bad(
                    name,
                    v.to_string(),
                    "a test frequency must be a finite number of Hz, 0 or more",
                );
            }
        }
        for (name, v) in [
            ("command_amplitude", self.command_amplitude),
            ("disturbance_amplitude", self.disturbance_amplitude),
        ] {
            if !v.is_finite() {
                return bad(name, v.to_string(), "an amplitude must be finite");
            }
        }
        let n = self.duration / q_to_f64(t);
        if !(self.duration.is_finite() && self.duration >= 0.0 && n <= MAX_SAMPLES as f64) {
            return bad(
                "duration",
                self.duration.to_string(),
                "the duration must be finite, 0 or more, and at most 1e6 sample periods",
            );
        }
        Ok(())
    }

    /// The bandwidth `BW = 2π f` in rad/s.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::exam::ExamParams;
    /// let bw = ExamParams::default().bandwidth(); // 100 Hz
    /// assert!((bw - 200.0 * std::f64::consts::PI).abs() < 1e-9);
    /// ```
    #[must_use]
    pub fn bandwidth(&self) -> f64 {
        2.0 * std::f64::consts::PI * q_to_f64(&self.bandwidth_hz)
    }
}
