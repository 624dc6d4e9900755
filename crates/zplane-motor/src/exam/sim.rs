//! Time responses of the current loop, simulated sample by sample as the
//! exam's Simulink model runs them: the plant's difference equation, the
//! feedback controller acting on `i_err(k) = i_a*(k) - i_a(k)`, the
//! feedforward acting on `i_a*(k)`, and the disturbance voltage added to the
//! controller's output (exam Fig. 3).

use zplane_tf::analysis::response::Filter;
use zplane_tf::{Tf, Z};

use crate::MotorError;

/// A simulated response over `k = 0, 1, …, n-1`.
///
/// For a tracking test `input` is the command `i_a*(k)`; for a disturbance
/// test it is `e_dis(k)` (the command is zero). `error` is always
/// `i_err(k) = i_a*(k) - i_a(k)`, so for a disturbance test it is `-i_a(k)`.
///
/// # Examples
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let d = exam::one_step_delay(&DcMotor::default(), &exam::ExamParams::default())?;
/// let r = &d.deadbeat_response;
/// assert_eq!(r.error[3], r.input[3] - r.output[3]);
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Response {
    /// The sampling instants `kT` in seconds.
    pub t: Vec<f64>,
    /// The test input: `i_a*(k)` in A, or `e_dis(k)` in V.
    pub input: Vec<f64>,
    /// The armature current `i_a(k)` in A.
    pub output: Vec<f64>,
    /// `i_err(k) = i_a*(k) - i_a(k)` in A.
    pub error: Vec<f64>,
}

/// The discretised sine `amplitude · sin(2π f kT)`, `k = 0, …, n-1`.
///
/// # Examples
/// ```
/// let u = zplane_motor::exam::sine(1.0, 100.0, 0.0002, 51);
/// assert_eq!(u.len(), 51);
/// assert!((u[12] - (2.0 * std::f64::consts::PI * 100.0 * 12.0 * 0.0002).sin()).abs() < 1e-15);
/// assert!(u[50].abs() < 1e-12); // one full period
/// ```
#[must_use]
pub fn sine(amplitude: f64, hz: f64, t: f64, n: usize) -> Vec<f64> {
    (0..n).map(|k| amplitude * (2.0 * std::f64::consts::PI * hz * k as f64 * t).sin()).collect()
}

/// Simulates the current loop: `plant` (strictly proper), `feedback` on
/// `i_err`, an optional `feedforward` on the command, and a disturbance added
/// at the plant's input. Returns `i_a(k)`; the two inputs are cut to the
/// shorter length.
///
/// # Errors
/// [`MotorError::Tf`] when a block is not causal, or the plant passes its
/// input straight through (an algebraic loop the sampled loop cannot have).
///
/// # Examples
/// The deadbeat loop follows its command one sample late (exam problem 3).
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let m = DcMotor::default();
/// let n = exam::nsd(&m)?;
/// let c = exam::deadbeat_control(&m)?.controller;
/// let r = [1.0, 2.0, 3.0, 4.0];
/// let y = exam::loop_response(&n.tf, &c, None, &r, &[0.0; 4])?;
/// for k in 1..4 {
///     assert!((y[k] - r[k - 1]).abs() < 1e-12);
/// }
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn loop_response(
    plant: &Tf<Z, f64>,
    feedback: &Tf<Z, f64>,
    feedforward: Option<&Tf<Z, f64>>,
    reference: &[f64],
    disturbance: &[f64],
) -> Result<Vec<f64>, MotorError> {
    if plant.relative_degree() < 1 {
        return Err(MotorError::Tf(zplane_tf::TfError::Invalid {
            message:
                "the plant of a sampled current loop must be strictly proper (one sample of delay)"
                    .to_string(),
        }));
    }
    let mut p = Filter::new(plant)?;
    let mut c = Filter::new(feedback)?;
    let mut ff = feedforward.map(Filter::new).transpose()?;
    let n = reference.len().min(disturbance.len());
    let mut y = Vec::with_capacity(n);
    let mut one = [0.0];
    for k in 0..n {
        // A strictly proper plant's output at k does not depend on its input
        // at k: read it from a copy, then drive the real one.
        p.clone().run(&[0.0], &mut one);
        let ia = one[0];
        c.run(&[reference[k] - ia], &mut one);
        let mut u = one[0] + disturbance[k];
        if let Some(f) = ff.as_mut() {
            f.run(&[reference[k]], &mut one);
            u += one[0];
        }
        p.run(&[u], &mut one);
        y.push(ia);
    }
    Ok(y)
}

/// A response record from input and output.
pub(crate) fn response(t: f64, input: Vec<f64>, output: Vec<f64>, tracking: bool) -> Response {
    let error = if tracking {
        input.iter().zip(&output).map(|(r, y)| r - y).collect()
    } else {
        output.iter().map(|y| -y).collect()
    };
    let t = (0..input.len()).map(|k| k as f64 * t).collect();
    Response { t, input, output, error }
}
