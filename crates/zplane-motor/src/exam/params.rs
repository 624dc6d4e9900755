//! The exam's design and test parameters.

use zplane_poly::coeff::q_to_f64;
use zplane_poly::Q;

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

impl ExamParams {
    /// The bandwidth `BW = 2π f` in rad/s.
    #[must_use]
    pub fn bandwidth(&self) -> f64 {
        2.0 * std::f64::consts::PI * q_to_f64(&self.bandwidth_hz)
    }
}
