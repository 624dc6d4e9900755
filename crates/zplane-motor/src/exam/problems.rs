//! The exam's problems 1–6 as functions of the motor and the exam parameters.

use num_complex::Complex64;
use zplane_poly::expr::{Expr, Rel};
use zplane_poly::{Q, coeff::q_to_f64};
use zplane_tf::{
    BodeOptions, Tf, TfError, W, Z,
    analysis::freq::{MarginOptions, bandwidth_half_power},
    direct_design,
};
use zplane_tf::{ComplexFactors, Digits};

use super::ExamParams;
use super::loops::{LoopSet, loop_set};
use super::plant::{Nsd, exact, nsd};
use super::sim::{Response, loop_response, response, sine};
use super::symbolic::{symbolic_loops, tf_expr};
use crate::{DcMotor, Formula, MotorError, ParamName};
use zplane_sym::RatFn;

/// A w-plane function `G(w) = G(z)` at `z = (1 + wT/2)/(1 - wT/2)` and its
/// Bode form `Kb · w^m ∏(1 - w/z_i)/∏(1 - w/p_i)` (golden conventions).
///
/// # Examples
/// Golden `001.P6.db_dist_w`: `Kb = 1.8973e-05`; in the exam's notation the
/// constant is negative (the seed prints it positive).
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let s = exam::parameter_sensitivity(&DcMotor::default(), &exam::ExamParams::default())?;
/// let w = &s.loops.disturbance.deadbeat.w;
/// assert!((w.low_frequency_gain / 1.897297933e-05 - 1.0).abs() < 1e-6);
/// assert_eq!(w.corner_gain, -w.low_frequency_gain);
/// assert_eq!((w.w_power, w.zeros.len(), w.poles.len()), (1, 1, 2));
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct WPlane {
    /// The function, `w = (2/T)(z-1)/(z+1)`.
    pub tf: Tf<W, f64>,
    /// `Kb`, the low-frequency gain after `w^m` (exact before rounding).
    pub low_frequency_gain: f64,
    /// The constant of the exam's notation, `(w/r - 1)` for a right-half-plane
    /// root: `Kb (-1)^(RHP zeros - RHP poles)`.
    pub corner_gain: f64,
    /// The power `m` of `w^m`.
    pub w_power: isize,
    /// The zeros other than `w = 0`.
    pub zeros: Vec<Complex64>,
    /// The poles other than `w = 0`.
    pub poles: Vec<Complex64>,
    /// The Bode form in the exam's notation, 5 significant digits.
    pub text: String,
    /// The same as a formula: the presentation tree of the form's LaTeX view
    /// ([`BodeForm::to_expr`](zplane_tf::BodeForm::to_expr), the gain in
    /// front as the seeds print it) with its number format (5 significant
    /// digits, exponents `e-05`).
    pub form: Formula,
}

impl WPlane {
    fn new(z: &Tf<Z, Q>) -> Result<Self, MotorError> {
        let w = z.to_w_tustin();
        let opts = BodeOptions {
            complex: ComplexFactors::Pairs,
            digits: Some(Digits::Significant(5)),
            ..Default::default()
        };
        let bf = w.bode_form_with(opts)?;
        let roots = |r: &[zplane_poly::Root]| {
            r.iter().flat_map(|x| std::iter::repeat_n(x.value, x.multiplicity)).collect::<Vec<_>>()
        };
        Ok(Self {
            tf: w.to_f64(),
            low_frequency_gain: q_to_f64(bf.low_frequency_gain()),
            corner_gain: q_to_f64(&bf.corner_gain()),
            w_power: bf.w_power(),
            zeros: roots(bf.zeros()),
            poles: roots(bf.poles()),
            text: bf.to_string(),
            form: Formula::new(bf.latex().to_expr(), bf.number_format()),
        })
    }
}

/// A transfer function's value at one frequency, `G(e^{j 2π f T})`.
///
/// # Examples
/// The deadbeat loop `z^-1` at 100 Hz: unit gain, one sample of phase lag
/// (golden `001.P4.track_100Hz`).
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let t = exam::command_tracking(&DcMotor::default(), &exam::ExamParams::default())?;
/// let f = t.deadbeat.at_test_frequency;
/// assert!((f.magnitude() - 1.0).abs() < 1e-12);
/// assert!((f.phase() + 2.0 * std::f64::consts::PI * 100.0 * 0.0002).abs() < 1e-12);
/// assert!((f.error_magnitude() - 0.1255810391).abs() < 1e-9);
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreqPoint {
    /// The frequency in Hz.
    pub hz: f64,
    /// `G(e^{j 2π f T})`.
    pub value: Complex64,
}

impl FreqPoint {
    fn new(g: &Tf<Z, f64>, hz: f64) -> Self {
        let t = g.sample_period().value();
        let z = Complex64::from_polar(1.0, 2.0 * std::f64::consts::PI * hz * t);
        Self { hz, value: g.eval_complex(z) }
    }

    /// `|G|`.
    ///
    /// # Examples
    /// ```
    /// use num_complex::Complex64;
    /// use zplane_motor::exam::FreqPoint;
    /// let f = FreqPoint { hz: 100.0, value: Complex64::new(3.0, 4.0) };
    /// assert_eq!(f.magnitude(), 5.0);
    /// ```
    #[must_use]
    pub fn magnitude(&self) -> f64 {
        self.value.norm()
    }

    /// `arg G` in radians.
    ///
    /// # Examples
    /// ```
    /// use num_complex::Complex64;
    /// use zplane_motor::exam::FreqPoint;
    /// let f = FreqPoint { hz: 100.0, value: Complex64::new(3.0, 4.0) };
    /// assert_eq!(f.phase(), 4.0_f64.atan2(3.0));
    /// ```
    #[must_use]
    pub fn phase(&self) -> f64 {
        self.value.arg()
    }

    /// `|1 - G|`: the amplitude of `i_err` per ampere of command, for a
    /// tracking function.
    ///
    /// # Examples
    /// ```
    /// use num_complex::Complex64;
    /// use zplane_motor::exam::FreqPoint;
    /// let f = FreqPoint { hz: 100.0, value: Complex64::new(3.0, 4.0) };
    /// assert_eq!(f.error_magnitude(), 20.0_f64.sqrt()); // |1 - (3 + 4i)|
    /// ```
    #[must_use]
    pub fn error_magnitude(&self) -> f64 {
        (Complex64::new(1.0, 0.0) - self.value).norm()
    }
}

/// One closed loop of problems 4–6: its z-domain function, analytic form,
/// w-plane form, value at the test frequency and simulated response.
///
/// # Examples
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let t = exam::command_tracking(&DcMotor::default(), &exam::ExamParams::default())?;
/// assert_eq!(t.deadbeat.z.to_string(), "1/z");
/// assert_eq!(t.deadbeat.response.output.len(), t.deadbeat.response.input.len());
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Loop {
    /// The function in z.
    pub z: Tf<Z, f64>,
    /// Its analytic form, in `A_1, B_1, K` (and `Â_1, B̂_1`).
    pub analytic: Expr,
    /// The w-plane form.
    pub w: WPlane,
    /// The value at the test signal's frequency.
    pub at_test_frequency: FreqPoint,
    /// The simulated response to the test signal.
    pub response: Response,
}

/// Tracking of the sine command (problems 3, 4 and 6.1–6.2): `I_a/I_a*`.
///
/// # Examples
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let t = exam::command_tracking(&DcMotor::default(), &exam::ExamParams::default())?;
/// let (pc, db) = (&t.pi_cff.at_test_frequency, &t.deadbeat.at_test_frequency);
/// assert!(pc.error_magnitude() < db.error_magnitude());
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct CommandTracking {
    /// PI plus current feedforward, `(CFF + C_LP) NSD/(1 + C_LP NSD)`.
    pub pi_cff: Loop,
    /// Deadbeat without feedforward, `C_db NSD/(1 + C_db NSD)`.
    pub deadbeat: Loop,
}

/// Rejection of the sine voltage disturbance (problems 5 and 6.3–6.4):
/// `I_a/e_dis = NSD/(1 + C NSD)` (exam (5.1)).
///
/// # Examples
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let d = exam::disturbance_rejection(&DcMotor::default(), &exam::ExamParams::default())?;
/// assert!(d.deadbeat.at_test_frequency.magnitude() < d.pi.at_test_frequency.magnitude());
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct DisturbanceRejection {
    /// With `C_LP` (the feedforward does not act on the disturbance).
    pub pi: Loop,
    /// With `C_db`.
    pub deadbeat: Loop,
}

/// The controllers designed from a model and every loop they close around a
/// plant: problems 4 and 5 with model = plant, problem 6 with the model of
/// `R̂_p = 4 R_p`. The same code serves both.
///
/// # Examples
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let m = DcMotor::default();
/// let l = exam::current_loops(&m, &m, &exam::ExamParams::default())?;
/// assert_eq!(l.plant, l.model);
/// assert!(l.k > 0.0 && l.k < 1.0);
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct CurrentLoops {
    /// The true plant.
    pub plant: Nsd,
    /// The model the controllers are designed from.
    pub model: Nsd,
    /// `K = 1 - e^{-BW T}`.
    pub k: f64,
    /// `C_LP = (K/B̂1)(z - Â1)/(z - 1)`.
    pub pi: Tf<Z, f64>,
    /// `C_db = (1/B̂1)(z - Â1)/(z - 1)`.
    pub deadbeat: Tf<Z, f64>,
    /// `CFF = (z - Â1)/(B̂1 z)`.
    pub cff: Tf<Z, f64>,
    /// Command tracking.
    pub tracking: CommandTracking,
    /// Disturbance rejection.
    pub disturbance: DisturbanceRejection,
}

/// `K = 1 - e^{-BW T}`, computed without cancellation.
fn k_of(m: &DcMotor, p: &ExamParams) -> Result<f64, MotorError> {
    p.validate(&m.t)?;
    let k = -(-p.bandwidth() * q_to_f64(&m.t)).exp_m1();
    if k.is_finite() && k > 0.0 {
        Ok(k)
    } else {
        Err(MotorError::NotFinite { what: "K", value: k })
    }
}

fn samples(m: &DcMotor, p: &ExamParams) -> usize {
    (p.duration / q_to_f64(&m.t)).round().max(0.0) as usize + 1
}

fn numeric(plant: &Nsd, model: &Nsd, k: f64) -> Result<LoopSet<Q>, MotorError> {
    crate::runs::record("exam loops (exact)");
    Ok(loop_set(&plant.exact_tf()?, &model.exact_tf()?, exact(k, "K")?)?)
}

/// The controllers and loops designed from the plant itself (problems 1–5),
/// over exact rationals and over symbols.
fn nominal_design(plant: &Nsd, k: f64) -> Result<(LoopSet<Q>, LoopSet<RatFn>), MotorError> {
    Ok((numeric(plant, plant, k)?, symbolic_loops(plant.tf.domain(), true)?))
}

/// The controllers designed from `model` and the loops they close around
/// `plant` (the two motors must share their sample period).
///
/// # Errors
/// [`MotorError::BadValue`] when the sample periods differ or a parameter
/// fails [`ExamParams::validate`]; the errors of [`nsd`].
///
/// # Examples
/// Problem 4 with the seed's motor (golden `001.P4.track_100Hz`): deadbeat
/// tracking is exactly `z^-1`.
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let m = DcMotor::default();
/// let l = exam::current_loops(&m, &m, &exam::ExamParams::default())?;
/// assert_eq!(l.tracking.deadbeat.z.to_string(), "1/z");
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn current_loops(
    plant: &DcMotor,
    model: &DcMotor,
    p: &ExamParams,
) -> Result<CurrentLoops, MotorError> {
    if plant.t != model.t {
        return Err(MotorError::BadValue {
            name: "T".to_string(),
            value: zplane_poly::coeff::q_to_string(&model.t),
            reason: "the model's sample period must be the plant's",
        });
    }
    let (pn, mn) = (nsd(plant)?, nsd(model)?);
    let k = k_of(plant, p)?;
    let num = numeric(&pn, &mn, k)?;
    let sym = symbolic_loops(pn.tf.domain(), plant == model)?;
    loops_from(plant, p, Designed { plant: pn, model: mn, k }, &num, &sym)
}

/// The plant, the model and `K` of one set of loops.
struct Designed {
    plant: Nsd,
    model: Nsd,
    k: f64,
}

/// The loops of problems 4–6 from their controllers, exact (`num`) and
/// symbolic (`sym`), with their responses to the exam's test signals.
fn loops_from(
    plant: &DcMotor,
    p: &ExamParams,
    d: Designed,
    num: &LoopSet<Q>,
    sym: &LoopSet<RatFn>,
) -> Result<CurrentLoops, MotorError> {
    crate::runs::record("exam current loops");
    let Designed { plant: pn, model: mn, k } = d;
    let t = q_to_f64(&plant.t);
    let n = samples(plant, p);
    let command = sine(p.command_amplitude, p.command_hz, t, n);
    let dist = sine(p.disturbance_amplitude, p.disturbance_hz, t, n);
    let zeros = vec![0.0; n];
    let (c_pi, c_db, cff) = (num.c_pi.to_f64(), num.c_db.to_f64(), num.cff.to_f64());
    let make = |zq: &Tf<Z, Q>, zs, hz, resp: Response| -> Result<Loop, MotorError> {
        let z = zq.to_f64();
        Ok(Loop {
            at_test_frequency: FreqPoint::new(&z, hz),
            z,
            analytic: tf_expr(zs),
            w: WPlane::new(zq)?,
            response: resp,
        })
    };
    let y = loop_response(&pn.tf, &c_pi, Some(&cff), &command, &zeros)?;
    let pi_cff = make(
        &num.track_picff,
        &sym.track_picff,
        p.command_hz,
        response(t, command.clone(), y, true),
    )?;
    let y = loop_response(&pn.tf, &c_db, None, &command, &zeros)?;
    let deadbeat = make(&num.track_db, &sym.track_db, p.command_hz, response(t, command, y, true))?;
    let y = loop_response(&pn.tf, &c_pi, None, &zeros, &dist)?;
    let d_pi =
        make(&num.dist_pi, &sym.dist_pi, p.disturbance_hz, response(t, dist.clone(), y, false))?;
    let y = loop_response(&pn.tf, &c_db, None, &zeros, &dist)?;
    let d_db = make(&num.dist_db, &sym.dist_db, p.disturbance_hz, response(t, dist, y, false))?;
    Ok(CurrentLoops {
        plant: pn,
        model: mn,
        k,
        pi: c_pi,
        deadbeat: c_db,
        cff,
        tracking: CommandTracking { pi_cff, deadbeat },
        disturbance: DisturbanceRejection { pi: d_pi, deadbeat: d_db },
    })
}

/// Problem 1: the PI controller by direct design.
///
/// # Examples
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let pi = exam::pi_control(&DcMotor::default(), &exam::ExamParams::default())?;
/// assert!((pi.k + pi.pole - 1.0).abs() < 1e-12);
/// assert!((pi.pole - (-200.0 * std::f64::consts::PI * 0.0002_f64).exp()).abs() < 1e-12);
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct PiControl {
    /// `K = 1 - e^{-BW T}`.
    pub k: f64,
    /// The closed-loop pole `e^{-BW T} = 1 - K`.
    pub pole: f64,
    /// The desired loop `G_dr = K/(z - (1 - K))` (exam (1.2)).
    pub desired: Tf<Z, f64>,
    /// `C_LP = (K/B1)(z - A1)/(z - 1)` (exam (1.6)).
    pub controller: Tf<Z, f64>,
    /// Its analytic form, in `A_1, B_1, K`.
    pub analytic: Expr,
    /// `C_LP NSD/(1 + C_LP NSD)`, equal to `G_dr`.
    pub closed_loop: Tf<Z, f64>,
    /// The half-power (`1/√2`, -3.0103 dB) bandwidth of the closed loop in
    /// rad/s, the seed's definition (`bandwidth_half_power`).
    pub bandwidth: Option<f64>,
}

/// Problem 1: PI by direct design, `G_dr = K/(z - (1 - K))`, `K = 1 - e^{-BW T}`.
///
/// # Errors
/// The errors of [`ExamParams::validate`] and [`nsd`].
///
/// # Examples
/// Golden `001.P1.CLP`: `C_LP = 2.7010 (z - 0.8805)/(z - 1)`.
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let pi = exam::pi_control(&DcMotor::default(), &exam::ExamParams::default())?;
/// assert_eq!(format!("{:.4}", pi.controller.zpk()?), "2.7010 (z - 0.8805)/(z - 1)");
/// assert!((pi.bandwidth.unwrap() / 629.1470017 - 1.0).abs() < 1e-6);
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn pi_control(m: &DcMotor, p: &ExamParams) -> Result<PiControl, MotorError> {
    let n = nsd(m)?;
    let k = k_of(m, p)?;
    let (num, sym) = nominal_design(&n, k)?;
    pi_from(k, &num, &sym)
}

/// Problem 1 from the nominal design.
fn pi_from(k: f64, num: &LoopSet<Q>, sym: &LoopSet<RatFn>) -> Result<PiControl, MotorError> {
    crate::runs::record("P1");
    let closed_loop = num.track_pi.to_f64();
    let bw = bandwidth_half_power(&closed_loop, MarginOptions::default())?;
    Ok(PiControl {
        k,
        pole: 1.0 - k,
        desired: num.g_dr_pi.to_f64(),
        controller: num.c_pi.to_f64(),
        analytic: tf_expr(&sym.c_pi),
        closed_loop,
        bandwidth: bw,
    })
}

/// Problem 2: the deadbeat controller.
///
/// # Examples
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let db = exam::deadbeat_control(&DcMotor::default())?;
/// assert_eq!(db.desired.to_string(), "1/z");
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct DeadbeatControl {
    /// The desired loop `G_dr = z^-1` (exam (2.1)).
    pub desired: Tf<Z, f64>,
    /// `C_db = (1/B1)(z - A1)/(z - 1)` (exam (2.4)).
    pub controller: Tf<Z, f64>,
    /// Its analytic form, in `A_1, B_1, K`.
    pub analytic: Expr,
    /// `C_db NSD/(1 + C_db NSD)`, equal to `z^-1`.
    pub closed_loop: Tf<Z, f64>,
}

/// Problem 2: deadbeat control, `G_dr = z^-1`.
///
/// # Errors
/// The errors of [`nsd`].
///
/// # Examples
/// Golden `001.P2.Cdb`: `C_db = 22.8725 (z - 0.8805)/(z - 1)`.
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let db = exam::deadbeat_control(&DcMotor::default())?;
/// assert_eq!(format!("{:.4}", db.controller.zpk()?), "22.8725 (z - 0.8805)/(z - 1)");
/// assert_eq!(db.closed_loop.to_string(), "1/z");
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn deadbeat_control(m: &DcMotor) -> Result<DeadbeatControl, MotorError> {
    let n = nsd(m)?;
    // K plays no part in the deadbeat design; any value builds the loop set.
    let (num, sym) = nominal_design(&n, 0.5)?;
    Ok(deadbeat_from(&num, &sym))
}

/// Problem 2 from the nominal design (of any `K`: the deadbeat loop has none).
fn deadbeat_from(num: &LoopSet<Q>, sym: &LoopSet<RatFn>) -> DeadbeatControl {
    crate::runs::record("P2");
    DeadbeatControl {
        desired: num.g_dr_db.to_f64(),
        controller: num.c_db.to_f64(),
        analytic: tf_expr(&sym.c_db),
        closed_loop: num.track_db.to_f64(),
    }
}

/// Problem 3: why the one-step delay cannot be designed away.
///
/// # Examples
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let d = exam::one_step_delay(&DcMotor::default(), &exam::ExamParams::default())?;
/// assert_eq!(d.deadbeat_response.output[0], 0.0); // the loop is one sample late
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct OneStepDelay {
    /// What the direct design of `G_dr(z) = 1` returns:
    /// [`TfError::UnityClosedLoop`] (`1 + C N = C N`, i.e. `1 = 0`).
    pub error: TfError,
    /// What the direct design returns for a delay-free target that is not 1,
    /// `G_dr = 0.5 z/(z - 0.5)`: [`TfError::NonCausalController`], the
    /// controller would need the next sample.
    pub faster_than_plant: TfError,
    /// The argument (exam (3.1) and the lines after it): `G_dr(z) = 1 =
    /// C NSD/(1 + C NSD) ⇒ 1 + C NSD = C NSD ⇒ 1 = 0`.
    pub argument: Expr,
    /// The deadbeat loop's tracking of the sine command (exam 3.1).
    pub deadbeat_response: Response,
}

/// Problem 3: the deadbeat response to the sine command, and the proof that
/// no feedback controller removes its one-step delay.
///
/// # Errors
/// The errors of [`ExamParams::validate`] and [`nsd`]; the impossibility
/// itself is the result, not an error.
///
/// # Examples
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let d = exam::one_step_delay(&DcMotor::default(), &exam::ExamParams::default())?;
/// assert!(d.error.to_string().contains("1 = 0"));
/// assert!(d.faster_than_plant.to_string().contains("not be causal"));
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn one_step_delay(m: &DcMotor, p: &ExamParams) -> Result<OneStepDelay, MotorError> {
    p.validate(&m.t)?;
    let n = nsd(m)?;
    let (num, sym) = nominal_design(&n, 0.5)?;
    one_step_delay_from(m, p, &n, &deadbeat_from(&num, &sym).controller)
}

/// Problem 3 for the plant `n` and its deadbeat controller `c`.
fn one_step_delay_from(
    m: &DcMotor,
    p: &ExamParams,
    n: &Nsd,
    c: &Tf<Z, f64>,
) -> Result<OneStepDelay, MotorError> {
    crate::runs::record("P3");
    p.validate(&m.t)?;
    let dom = n.tf.domain().clone();
    let error = match direct_design(&n.tf, &Tf::one(dom.clone())) {
        Err(e) => e,
        Ok(c) => {
            return Err(MotorError::Tf(TfError::Invalid {
                message: format!("G_dr = 1 gave the controller {c}, expected no controller"),
            }));
        }
    };
    let half = Tf::try_new(
        zplane_poly::Poly::from_descending([0.5, 0.0]),
        zplane_poly::Poly::from_descending([1.0, -0.5]),
        dom,
    )?;
    let faster_than_plant = match direct_design(&n.tf, &half) {
        Err(e) => e,
        Ok(c) => {
            return Err(MotorError::Tf(TfError::Invalid {
                message: format!("a delay-free G_dr gave the causal controller {c}"),
            }));
        }
    };
    let t = q_to_f64(&m.t);
    let r = sine(p.command_amplitude, p.command_hz, t, samples(m, p));
    let y = loop_response(&n.tf, c, None, &r, &vec![0.0; r.len()])?;
    Ok(OneStepDelay {
        error,
        faster_than_plant,
        argument: one_step_argument(),
        deadbeat_response: response(t, r, y, true),
    })
}

/// Problem 4: the current feedforward controller.
///
/// # Examples
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let f = exam::feedforward(&DcMotor::default())?;
/// assert_eq!(f.delay, 1);
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Feedforward {
    /// `CFF = z^-d NSD^-1 = (z - A1)/(B1 z)` (exam (4.4)).
    pub controller: Tf<Z, f64>,
    /// The delay `d` that makes the inverse causal (1).
    pub delay: usize,
    /// Its analytic form, in `A_1, B_1, K`.
    pub analytic: Expr,
}

/// Problem 4: `CFF = z^-1 NSD^-1`, the exact inverse `(z - A1)/B1` being non-causal.
///
/// # Errors
/// The errors of [`nsd`].
///
/// # Examples
/// Golden `001.P4.CFF`: the gain is `1/B1 = 22.8725`; the seed prints 22.8833.
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let f = exam::feedforward(&DcMotor::default())?;
/// assert_eq!(format!("{:.4}", f.controller.zpk()?), "22.8725 (z - 0.8805)/z");
/// assert_eq!(f.delay, 1);
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn feedforward(m: &DcMotor) -> Result<Feedforward, MotorError> {
    let n = nsd(m)?;
    let (num, sym) = nominal_design(&n, 0.5)?;
    Ok(feedforward_from(&num, &sym))
}

/// Problem 4's feedforward from the nominal design (of any `K`).
fn feedforward_from(num: &LoopSet<Q>, sym: &LoopSet<RatFn>) -> Feedforward {
    crate::runs::record("P4 CFF");
    Feedforward { controller: num.cff.to_f64(), delay: num.cff_delay, analytic: tf_expr(&sym.cff) }
}

/// Problem 4: tracking of the sine command with PI+CFF and with deadbeat.
///
/// # Errors
/// As [`current_loops`].
///
/// # Examples
/// Golden `001.P4.track_100Hz`: at 100 Hz PI+CFF has the larger amplitude
/// (1.0648) but the smaller error (0.0945 against 0.1256 A per A).
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let t = exam::command_tracking(&DcMotor::default(), &exam::ExamParams::default())?;
/// let (pc, db) = (t.pi_cff.at_test_frequency, t.deadbeat.at_test_frequency);
/// assert!((pc.magnitude() - 1.064765032).abs() < 1e-8);
/// assert!(pc.error_magnitude() < db.error_magnitude());
/// assert_eq!(t.pi_cff.response.input.len(), 151); // 0.03 s at T = 0.2 ms
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn command_tracking(m: &DcMotor, p: &ExamParams) -> Result<CommandTracking, MotorError> {
    Ok(current_loops(m, m, p)?.tracking)
}

/// Problem 5: rejection of the sine voltage disturbance.
///
/// # Errors
/// As [`current_loops`].
///
/// # Examples
/// Golden `001.P5.db_dist_w`: the deadbeat loop in the w-plane is
/// `-7.3168e-05 · w (w/10000 - 1)/((w/10000 + 1)(w/635.51 + 1))` (the seed
/// prints `(w/10000 - 1)` in the denominator).
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let d = exam::disturbance_rejection(&DcMotor::default(), &exam::ExamParams::default())?;
/// assert_eq!(d.deadbeat.w.text, "-7.3168e-05 · w (w/10000 - 1)/((w/10000 + 1)(w/635.51 + 1))");
/// assert!(d.deadbeat.at_test_frequency.magnitude() < d.pi.at_test_frequency.magnitude());
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn disturbance_rejection(
    m: &DcMotor,
    p: &ExamParams,
) -> Result<DisturbanceRejection, MotorError> {
    Ok(current_loops(m, m, p)?.disturbance)
}

/// Problem 6: the loops of problems 4 and 5 with controllers designed for
/// `R̂_p = factor · R_p` while the plant keeps `R_p`.
///
/// # Examples
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let s = exam::parameter_sensitivity(&DcMotor::default(), &exam::ExamParams::default())?;
/// assert_eq!(s.model_motor.rp.to_string(), "52/5"); // 4 · 13/5
/// assert_ne!(s.loops.plant, s.loops.model);
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterSensitivity {
    /// The motor the controllers were designed for.
    pub model_motor: DcMotor,
    /// Its damping ratio `ζ̂` (over 1 for the seed's motor: overdamped).
    pub zeta_hat: f64,
    /// The controllers and loops: `loops.model` holds `Â1, B̂1`.
    pub loops: CurrentLoops,
}

/// Problem 6: parameter sensitivity, [`current_loops`] with the model of
/// `R̂_p = factor · R_p`.
///
/// # Errors
/// As [`current_loops`].
///
/// # Examples
/// Golden `001.P6.model_hat`: `Â1 = 0.6120582896`.
/// ```
/// use zplane_motor::{exam, DcMotor};
/// let s = exam::parameter_sensitivity(&DcMotor::default(), &exam::ExamParams::default())?;
/// assert!((s.loops.model.a1 / 0.6120582896 - 1.0).abs() < 1e-6);
/// assert!(s.zeta_hat > 1.0);
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn parameter_sensitivity(
    m: &DcMotor,
    p: &ExamParams,
) -> Result<ParameterSensitivity, MotorError> {
    p.validate(&m.t)?;
    let model_motor = m.clone().with(ParamName::Rp, &m.rp * &p.rp_hat_factor);
    let loops = current_loops(m, &model_motor, p)?;
    Ok(ParameterSensitivity {
        zeta_hat: q_to_f64(&crate::project::zeta_sq(&model_motor)).sqrt(),
        model_motor,
        loops,
    })
}

/// Problem 6 on the plant `NSD(z)` of `m` and the `K` of problems 1–5: only
/// the model's plant (another matrix exponential) and its loops are new.
fn sensitivity_on(
    m: &DcMotor,
    p: &ExamParams,
    plant: &Nsd,
    k: f64,
) -> Result<ParameterSensitivity, MotorError> {
    p.validate(&m.t)?;
    let model_motor = m.clone().with(ParamName::Rp, &m.rp * &p.rp_hat_factor);
    let nominal = model_motor == *m;
    let model = if nominal { plant.clone() } else { nsd(&model_motor)? };
    let num = numeric(plant, &model, k)?;
    let sym = symbolic_loops(plant.tf.domain(), nominal)?;
    let loops = loops_from(m, p, Designed { plant: plant.clone(), model, k }, &num, &sym)?;
    Ok(ParameterSensitivity {
        zeta_hat: q_to_f64(&crate::project::zeta_sq(&model_motor)).sqrt(),
        model_motor,
        loops,
    })
}

impl super::Exam {
    /// Problems 1–6 on the plant `NSD(z)` of `m`, derived once: `K`, the
    /// nominal controllers and loops (problems 1–5) and those of the model
    /// of problem 6, each once.
    pub(crate) fn derive_on(m: &DcMotor, p: &ExamParams, plant: Nsd) -> Result<Self, MotorError> {
        let k = k_of(m, p)?;
        let (num, sym) = nominal_design(&plant, k)?;
        let pi = pi_from(k, &num, &sym)?;
        let deadbeat = deadbeat_from(&num, &sym);
        let one_step_delay = one_step_delay_from(m, p, &plant, &deadbeat.controller)?;
        let feedforward = feedforward_from(&num, &sym);
        let designed = Designed { plant: plant.clone(), model: plant.clone(), k };
        let nominal = loops_from(m, p, designed, &num, &sym)?;
        let sensitivity = sensitivity_on(m, p, &plant, k)?;
        Ok(Self {
            motor: m.clone(),
            params: p.clone(),
            nsd: plant,
            pi,
            deadbeat,
            one_step_delay,
            feedforward,
            nominal,
            sensitivity,
        })
    }
}

/// `G_dr(z) = 1 = C(z) NSD(z)/(1 + C(z) NSD(z)) ⇒ 1 + C(z) NSD(z) = C(z) NSD(z) ⇒ 1 = 0`.
fn one_step_argument() -> Expr {
    use crate::prose::m::{eq, frac, n, of_z, pr, rel};
    let open = || pr(vec![of_z("C"), of_z("NSD")]);
    let chain = eq(eq(of_z("G_dr"), n(1)), frac(open(), plus_one_first(open())));
    let chain = rel(chain, Rel::Implies, plus_one_first(open()));
    let chain = rel(chain, Rel::Eq, open());
    let chain = rel(chain, Rel::Implies, n(1));
    rel(chain, Rel::Eq, n(0))
}

/// `1 + x`.
fn plus_one_first(x: Expr) -> Expr {
    Expr::sum(vec![Expr::int(1), x])
}

#[cfg(test)]
mod tests {
    use std::collections::HashMap;

    use zplane_sym::{RatFn, Symbol};

    use super::*;

    /// The symbolic loops, evaluated at the numbers, are the numeric loops.
    #[test]
    fn symbolic_and_numeric_loops_agree() {
        let (m, p) = (DcMotor::default(), ExamParams::default());
        let hat = m.clone().with(ParamName::Rp, &m.rp * Q::from_integer(4.into()));
        let (pn, mn) = (nsd(&m).unwrap(), nsd(&hat).unwrap());
        let k = k_of(&m, &p).unwrap();
        let num = numeric(&pn, &mn, k).unwrap();
        let sym = symbolic_loops(pn.tf.domain(), false).unwrap();
        let values: HashMap<Symbol, f64> =
            [("A_1", pn.a1), ("B_1", pn.b1), ("Ah_1", mn.a1), ("Bh_1", mn.b1), ("K", k)]
                .into_iter()
                .map(|(s, v)| (Symbol::new(s), v))
                .collect();
        let eval = |g: &Tf<Z, RatFn>| g.try_map(|c| c.eval_f64(&values).unwrap()).unwrap();
        for (name, s, n) in [
            ("C_LP", &sym.c_pi, &num.c_pi),
            ("C_db", &sym.c_db, &num.c_db),
            ("CFF", &sym.cff, &num.cff),
            ("track PI+CFF", &sym.track_picff, &num.track_picff),
            ("track deadbeat", &sym.track_db, &num.track_db),
            ("dist PI", &sym.dist_pi, &num.dist_pi),
            ("dist deadbeat", &sym.dist_db, &num.dist_db),
        ] {
            let (s, n) = (eval(s), n.to_f64());
            for (a, b) in [(s.num(), n.num()), (s.den(), n.den())] {
                assert_eq!(a.degree(), b.degree(), "{name}");
                for (x, y) in a.coeffs().iter().zip(b.coeffs()) {
                    assert!((x - y).abs() <= 1e-12 * y.abs().max(1.0), "{name}: {s} vs {n}");
                }
            }
        }
    }
}
