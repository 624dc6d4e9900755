//! Problem C-1: Fig. 4 (the discrete model) against Fig. 5 (the
//! computer-controlled drive: continuous motor, sampler and zero-order hold)
//! in time.
//!
//! Fig. 4 runs its two block recurrences,
//! `i_a(k) = A_1 i_a(k-1) + B_1 [e_a(k-1) - K_e ω_m(k-1)]` and
//! `ω_m(k) = ω_m(k-1) + b_0 i_a(k) + b_1 i_a(k-1)`. Fig. 5 integrates the
//! continuous motor exactly between samples, `x(t + h) = e^{Ah} x(t) +
//! ∫_0^h e^{Aτ} dτ B e_a(kT)` on a fine grid `h = T/N`, with `e_a` held; the
//! two agree at the sampling instants to rounding, for any input.
//!
//! Inputs of the seed: `e_a(kT) = 1` from `kT = 2T`, `cos(2π·500 Hz·kT)` and
//! `cos(2π·1.25 kHz·kT)`. The golden step response (`e_a(k) = 1` from `k = 0`)
//! and the steady-state gains at 100, 500 and 1250 Hz complete the problem.
//!
//! # References
//! Seed 000, Problem C-1, Figs. 4 and 5; golden records `000.C1.*`.

use std::f64::consts::PI;

use num_complex::Complex64;
use zplane_tf::c2d::zoh_matrices;

use super::b1::state_matrices;
use super::b2::{ProblemB2, b2};
use crate::{DcMotor, MotorError, ParamName, Quantity, Value};
use zplane_poly::expr::{Expr, Fence, Rel};

/// The number of samples of each C-1 run (20 ms at the seeds' `T`).
///
/// # Examples
/// ```
/// assert_eq!(zplane_motor::project::C1_SAMPLES, 100);
/// ```
pub const C1_SAMPLES: usize = 100;
/// The fine-grid points per sample period of the Fig. 5 traces.
///
/// # Examples
/// ```
/// assert_eq!(zplane_motor::project::C1_SUBSTEPS, 20);
/// ```
pub const C1_SUBSTEPS: usize = 20;
/// The frequencies (Hz) of the golden steady-state gains.
///
/// # Examples
/// ```
/// assert_eq!(zplane_motor::project::C1_FREQUENCIES, [100.0, 500.0, 1250.0]);
/// ```
pub const C1_FREQUENCIES: [f64; 3] = [100.0, 500.0, 1250.0];

/// An input of C-1.
///
/// # Examples
/// ```
/// use zplane_motor::project::C1Input;
/// assert_eq!(C1Input::StepFrom2T.at(1, 2e-4), 0.0);
/// assert_eq!(C1Input::StepFrom2T.at(2, 2e-4), 1.0);
/// assert_eq!(C1Input::Cosine { hz: 500.0 }.name(), "cos_500Hz");
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum C1Input {
    /// `e_a(kT) = 1` for `k ≥ 2`, 0 before (case (a)).
    StepFrom2T,
    /// `e_a(kT) = cos(2π f kT)` (cases (b) and (c): 500 Hz and 1.25 kHz).
    Cosine {
        /// The frequency in Hz.
        hz: f64,
    },
}

impl C1Input {
    /// The three inputs of the seed, in its order.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::project::C1Input;
    /// assert_eq!(C1Input::SEED.map(|i| i.name()), ["step_2T", "cos_500Hz", "cos_1250Hz"]);
    /// ```
    pub const SEED: [C1Input; 3] =
        [C1Input::StepFrom2T, C1Input::Cosine { hz: 500.0 }, C1Input::Cosine { hz: 1250.0 }];

    /// `e_a(kT)`.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::project::C1Input;
    /// assert_eq!(C1Input::Cosine { hz: 500.0 }.at(0, 2e-4), 1.0);
    /// assert_eq!(C1Input::StepFrom2T.at(5, 2e-4), 1.0);
    /// ```
    #[must_use]
    pub fn at(self, k: usize, t: f64) -> f64 {
        match self {
            C1Input::StepFrom2T => f64::from(u8::from(k >= 2)),
            C1Input::Cosine { hz } => (2.0 * PI * hz * k as f64 * t).cos(),
        }
    }

    /// A short name (`"step_2T"`, `"cos_500Hz"`).
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::project::C1Input;
    /// assert_eq!(C1Input::StepFrom2T.name(), "step_2T");
    /// ```
    #[must_use]
    pub fn name(self) -> String {
        match self {
            C1Input::StepFrom2T => "step_2T".into(),
            C1Input::Cosine { hz } => format!("cos_{hz}Hz"),
        }
    }

    /// The input as a presentation tree: `e_a(kT) = 1, k ≥ 2`, or
    /// `e_a(kT) = cos(2π · 500 Hz · kT)`.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::project::C1Input;
    /// let f = zplane_poly::expr::NumFormat::default();
    /// let l = C1Input::Cosine { hz: 500.0 }.to_expr().latex(&f);
    /// assert_eq!(l, r"e_{a}(k T) = \cos\left(2 \pi \cdot 500\,\mathrm{Hz} \cdot k T\right)");
    /// assert_eq!(C1Input::StepFrom2T.to_expr().text(&f), "e_a(k T) = 1, k ≥ 2");
    /// ```
    #[must_use]
    pub fn to_expr(self) -> Expr {
        let kt = || Expr::product(vec![Expr::symbol("k"), Expr::symbol("T")]);
        let lhs = Expr::apply("e_a", vec![kt()]);
        match self {
            C1Input::StepFrom2T => Expr::List(vec![
                Expr::equation(lhs, Expr::int(1)),
                Expr::relation(Expr::symbol("k"), Rel::Ge, Expr::int(2)),
            ]),
            C1Input::Cosine { hz } => {
                let two_pi = Expr::product(vec![Expr::int(2), Expr::symbol("pi")]);
                let arg = Expr::Dot(vec![two_pi, Expr::unit(Expr::real(hz), "Hz"), kt()]);
                Expr::equation(lhs, Expr::call("cos", arg))
            }
        }
    }
}

/// The Fig. 5 simulation: the continuous motor behind a sampler and a hold.
///
/// # Examples
/// ```
/// use zplane_motor::{project, DcMotor};
/// let tr = project::simulate_fig5(&DcMotor::default(), &[1.0, 1.0, 1.0], 10)?;
/// assert_eq!(tr.ia_samples().len(), 3);
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Fig5Trace {
    /// Times (s) of the fine grid, `0, T/N, …, (n-1) T` (the last sample).
    pub t: Vec<f64>,
    /// `i_a(t)` on the fine grid.
    pub ia: Vec<f64>,
    /// `ω_m(t)` on the fine grid.
    pub w: Vec<f64>,
    /// The grid points per sample period `N`: sample `k` is at index `k N`.
    pub substeps: usize,
}

impl Fig5Trace {
    /// `i_a(kT)`, read off the fine grid.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{project, DcMotor};
    /// let tr = project::simulate_fig5(&DcMotor::default(), &[1.0, 1.0, 1.0], 10)?;
    /// assert_eq!(tr.ia_samples(), [tr.ia[0], tr.ia[10], tr.ia[20]]);
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn ia_samples(&self) -> Vec<f64> {
        self.ia.iter().step_by(self.substeps).copied().collect()
    }

    /// `ω_m(kT)`, read off the fine grid.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{project, DcMotor};
    /// let tr = project::simulate_fig5(&DcMotor::default(), &[1.0, 1.0, 1.0], 10)?;
    /// assert_eq!(tr.w_samples(), [tr.w[0], tr.w[10], tr.w[20]]);
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn w_samples(&self) -> Vec<f64> {
        self.w.iter().step_by(self.substeps).copied().collect()
    }
}

/// Runs Fig. 4 on `e_a(k)` from rest: `(i_a(k), ω_m(k))`, `k = 0 … len-1`.
///
/// # Examples
/// ```
/// use zplane_motor::{project, DcMotor};
/// let b = project::b2(&DcMotor::default())?;
/// let (ia, _w) = project::simulate_fig4(&b, 0.14, &[1.0; 3]);
/// assert!((ia[2] - 0.0819612727).abs() < 1e-9); // golden 000.C1.step_response
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[must_use]
pub fn simulate_fig4(fig4: &ProblemB2, ke: f64, u: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let (mut ia, mut w) = (vec![0.0; u.len()], vec![0.0; u.len()]);
    for k in 1..u.len() {
        ia[k] = fig4.a1 * ia[k - 1] + fig4.b1 * (u[k - 1] - ke * w[k - 1]);
        w[k] = w[k - 1] + fig4.w_b0 * ia[k] + fig4.w_b1 * ia[k - 1];
    }
    (ia, w)
}

/// Runs Fig. 5 on `e_a(kT)` from rest, `substeps` grid points per period.
///
/// # Errors
/// [`MotorError::BadValue`] for a parameter that is not positive;
/// [`MotorError::C2d`] if the matrix exponential fails; [`MotorError::BadValue`]
/// for `substeps = 0`.
///
/// # Examples
/// ```
/// use zplane_motor::{project, DcMotor};
/// let tr = project::simulate_fig5(&DcMotor::default(), &[1.0; 6], 4)?;
/// assert_eq!(tr.t.len(), 21);
/// assert!((tr.ia_samples()[1] - 0.043720641).abs() < 1e-9); // golden 000.C1.step_response
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn simulate_fig5(m: &DcMotor, u: &[f64], substeps: usize) -> Result<Fig5Trace, MotorError> {
    Ok(Fig5Hold::new(m, substeps)?.run(u))
}

/// The fine-grid step of Fig. 5, `x ← e^{Ah} x + ∫_0^h e^{Aτ} dτ B e_a`
/// with `h = T/N`: its matrix exponential computed once, then run on any
/// number of inputs.
struct Fig5Hold {
    phi: faer::Mat<f64>,
    gamma: faer::Mat<f64>,
    h: f64,
    substeps: usize,
}

impl Fig5Hold {
    fn new(m: &DcMotor, substeps: usize) -> Result<Self, MotorError> {
        super::symbols::check_params(m)?;
        if substeps == 0 {
            return Err(MotorError::BadValue {
                name: "substeps".into(),
                value: "0".into(),
                reason: "the fine grid needs at least one point per sample period",
            });
        }
        let (a, b) = state_matrices(m);
        let h = m.get_f64(ParamName::T) / substeps as f64;
        crate::runs::record("expm(T/N)");
        let (phi, gamma) = zoh_matrices(&a, &b, h)?;
        Ok(Self { phi, gamma, h, substeps })
    }

    fn run(&self, u: &[f64]) -> Fig5Trace {
        let (phi, gamma, h, substeps) = (&self.phi, &self.gamma, self.h, self.substeps);
        let n = u.len();
        let mut tr = Fig5Trace { t: Vec::new(), ia: Vec::new(), w: Vec::new(), substeps };
        let mut x = [0.0f64; 2];
        for (k, &uk) in u.iter().enumerate() {
            for s in 0..substeps {
                tr.t.push((k * substeps + s) as f64 * h);
                tr.ia.push(x[0]);
                tr.w.push(x[1]);
                if k + 1 == n {
                    break;
                }
                x = [
                    phi[(0, 0)] * x[0] + phi[(0, 1)] * x[1] + gamma[(0, 0)] * uk,
                    phi[(1, 0)] * x[0] + phi[(1, 1)] * x[1] + gamma[(1, 0)] * uk,
                ];
            }
        }
        tr
    }
}

/// One C-1 run: an input through Fig. 4 and Fig. 5.
///
/// # Examples
/// ```
/// use zplane_motor::{project, DcMotor};
/// let c = project::c1(&DcMotor::default())?;
/// let r = &c.runs[0];
/// assert_eq!(r.fig4_w.len(), r.fig5.w_samples().len());
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone)]
pub struct C1Run {
    /// The input.
    pub input: C1Input,
    /// `e_a(kT)`.
    pub u: Vec<f64>,
    /// `i_a(kT)` of Fig. 4.
    pub fig4_ia: Vec<f64>,
    /// `ω_m(kT)` of Fig. 4.
    pub fig4_w: Vec<f64>,
    /// The fine-grid trace of Fig. 5 (for plots).
    pub fig5: Fig5Trace,
    /// The largest difference between Fig. 4 and Fig. 5 at the sampling
    /// instants, relative to the largest value of each signal.
    pub max_difference: f64,
}

/// The steady-state gain and phase of the motor's pulse transfer functions
/// for `e_a = cos(2π f kT)`.
///
/// # Examples
/// ```
/// use zplane_motor::{project, DcMotor};
/// let c = project::c1(&DcMotor::default())?;
/// assert_eq!(c.freq.iter().map(|p| p.hz).collect::<Vec<_>>(), project::C1_FREQUENCIES);
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreqPoint {
    /// The frequency (Hz).
    pub hz: f64,
    /// `|I_a/E_a(e^{jωT})|` (A/V).
    pub ia_mag: f64,
    /// Its phase (rad, in `(-π, π]`).
    pub ia_phase: f64,
    /// `|Ω_m/E_a(e^{jωT})|` (rad/s/V).
    pub w_mag: f64,
    /// Its phase (rad, in `(-π, π]`).
    pub w_phase: f64,
}

/// Problem C-1: the three runs of the seed, the golden step response and the
/// steady-state gains.
///
/// # Examples
/// ```
/// use zplane_motor::{project, DcMotor};
/// let c = project::c1(&DcMotor::default())?;
/// assert_eq!(c.runs.len(), 3);
/// assert!((c.freq[0].ia_mag - 0.3739228186).abs() < 1e-9); // golden 000.C1.freq_response
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone)]
pub struct ProblemC1 {
    /// The sample period (s).
    pub t: f64,
    /// One run per input of [`C1Input::SEED`].
    pub runs: Vec<C1Run>,
    /// `i_a(kT)` for `e_a(k) = 1` from `k = 0`, `k = 0 … C1_SAMPLES-1`.
    pub step_ia: Vec<f64>,
    /// `ω_m(kT)` for the same step.
    pub step_w: Vec<f64>,
    /// The steady-state responses at [`C1_FREQUENCIES`].
    pub freq: Vec<FreqPoint>,
}

/// Problem C-1 for the motor.
///
/// # Errors
/// As [`b2`] and [`simulate_fig5`].
///
/// # Examples
/// ```
/// use zplane_motor::{project, DcMotor};
/// let c = project::c1(&DcMotor::default())?;
/// assert!(c.runs.iter().all(|r| r.max_difference < 1e-12));
/// assert!((c.step_w[5] - 0.8744516852).abs() < 1e-9); // golden 000.C1.step_response
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn c1(m: &DcMotor) -> Result<ProblemC1, MotorError> {
    c1_with(m, &b2(m)?)
}

/// Problem C-1 on the motor's B-2 (Fig. 4).
pub(crate) fn c1_with(m: &DcMotor, fig4: &ProblemB2) -> Result<ProblemC1, MotorError> {
    crate::runs::record("C-1");
    let fig5_hold = Fig5Hold::new(m, C1_SUBSTEPS)?;
    let t = m.get_f64(ParamName::T);
    let ke = m.get_f64(ParamName::Ke);
    let mut runs = Vec::new();
    for input in C1Input::SEED {
        let u: Vec<f64> = (0..C1_SAMPLES).map(|k| input.at(k, t)).collect();
        let (fig4_ia, fig4_w) = simulate_fig4(fig4, ke, &u);
        let fig5 = fig5_hold.run(&u);
        let diff = |a: &[f64], b: &[f64]| {
            let peak = b.iter().fold(0.0f64, |m, x| m.max(x.abs())).max(f64::MIN_POSITIVE);
            a.iter().zip(b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs())) / peak
        };
        let max_difference =
            diff(&fig4_ia, &fig5.ia_samples()).max(diff(&fig4_w, &fig5.w_samples()));
        runs.push(C1Run { input, u, fig4_ia, fig4_w, fig5, max_difference });
    }
    let (step_ia, step_w) = simulate_fig4(fig4, ke, &[1.0; C1_SAMPLES]);
    let freq = C1_FREQUENCIES
        .iter()
        .map(|&hz| {
            let zj = Complex64::from_polar(1.0, 2.0 * PI * hz * t);
            let gi = fig4.ia_over_ea.eval_complex(zj);
            let gw = fig4.w_over_ea.eval_complex(zj);
            FreqPoint {
                hz,
                ia_mag: gi.norm(),
                ia_phase: gi.arg(),
                w_mag: gw.norm(),
                w_phase: gw.arg(),
            }
        })
        .collect();
    Ok(ProblemC1 { t, runs, step_ia, step_w, freq })
}

impl ProblemC1 {
    /// Every number of C-1 by name: the golden step response (first six
    /// samples), the steady-state gains, and each run's series.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{project, DcMotor};
    /// let qs = project::c1(&DcMotor::default())?.quantities();
    /// assert!(!qs.is_empty() && qs.iter().all(|q| q.value.is_finite()));
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn quantities(&self) -> Vec<Quantity> {
        let id = "000.C1.step_response";
        let mut v = vec![
            Quantity::new(
                id,
                "C1.step.ia",
                step_of("i_a"),
                Value::Series(self.step_ia[..6].to_vec()),
            )
            .unit("A"),
            Quantity::new(
                id,
                "C1.step.wm",
                step_of("omega_m"),
                Value::Series(self.step_w[..6].to_vec()),
            )
            .unit("rad/s"),
        ];
        for p in &self.freq {
            let f = p.hz;
            let g = |name: &str, tex: Expr, x: f64, unit: &'static str| {
                Quantity::new(
                    "000.C1.freq_response",
                    &format!("C1.freq.{f}Hz.{name}"),
                    tex,
                    Value::Real(x),
                )
                .unit(unit)
            };
            v.push(g("Ia_mag", Expr::fenced(Fence::Bars, response("I_a")), p.ia_mag, "A/V"));
            v.push(g("Ia_phase", Expr::apply("phi", vec![response("I_a")]), p.ia_phase, "rad"));
            v.push(g("W_mag", Expr::fenced(Fence::Bars, response("Omega_m")), p.w_mag, "rad/s/V"));
            v.push(g("W_phase", Expr::apply("phi", vec![response("Omega_m")]), p.w_phase, "rad"));
        }
        for r in &self.runs {
            let n = r.input.name();
            let tex = r.input.to_expr();
            for (sig, fig, s, unit) in [
                ("ia", "fig4", &r.fig4_ia, "A"),
                ("wm", "fig4", &r.fig4_w, "rad/s"),
                ("ia", "fig5", &r.fig5.ia_samples(), "A"),
                ("wm", "fig5", &r.fig5.w_samples(), "rad/s"),
            ] {
                v.push(
                    Quantity::new(
                        "000.C1.runs",
                        &format!("C1.{n}.{fig}.{sig}"),
                        tex.clone(),
                        Value::Series(s.clone()),
                    )
                    .unit(unit),
                );
            }
            v.push(Quantity::plain(
                "000.C1.runs",
                &format!("C1.{n}.max_difference"),
                Value::Real(r.max_difference),
            ));
        }
        v
    }
}

/// `signal(kT), e_a(kT) = 1`: a sampled step response.
fn step_of(signal: &str) -> Expr {
    let kt = || vec![Expr::product(vec![Expr::symbol("k"), Expr::symbol("T")])];
    Expr::List(vec![
        Expr::apply(signal, kt()),
        Expr::equation(Expr::apply("e_a", kt()), Expr::int(1)),
    ])
}

/// `(out/E_a)(e^{jωT})`, a frequency response of Fig. 4.
fn response(out: &str) -> Expr {
    let jwt = Expr::product(vec![Expr::symbol("j"), Expr::symbol("omega"), Expr::symbol("T")]);
    Expr::apply_expr(
        Expr::frac(Expr::symbol(out), Expr::symbol("E_a")),
        vec![Expr::call("exp", jwt)],
    )
}
