//! Problem B-1: the voltage-driven motor with back EMF, discretised exactly.
//!
//! Laplace-transforming equations (1) and (3) of the project with the input
//! held over one period (`E_a(s) = e_a(0)/s`, "method #1") gives, with
//! `ω_n = \sqrt{K_e K_T/(J_m L_p)}` and `ζ = R_p/(2 ω_n L_p)`,
//!
//! ```text
//! i_a(k) = (e_a(k-1)/L_p - K_e ω_m(k-1)/L_p) C_1T/ω_n^2 + i_a(k-1) C_2T/ω_n^2          (4)
//! ω_m(k) = (K_T e_a(k-1)/(ω_n^2 L_p J_m) - ω_m(k-1)) C_3T + K_T i_a(k-1) C_1T/(J_m ω_n^2) + ω_m(k-1)   (5)
//! ```
//!
//! where `C_1T, C_2T, C_3T` are the inverse Laplace transforms of
//! `ω_n^2/(s^2 + 2ζω_n s + ω_n^2)`, `s ω_n^2/(…)` and `ω_n^2/(s(…))` at
//! `t = T`. Writing `σ = ζ ω_n`, `E = e^{-σT}`, and for the damped frequency
//! `ω_d = ω_n \sqrt{|1 - ζ^2|}` the pair `(S, C) = (\sin(ω_d T)/ω_d,
//! \cos(ω_d T))` (underdamped), `(T, 1)` (critical) or `(\sinh(ω_d T)/ω_d,
//! \cosh(ω_d T))` (overdamped):
//!
//! ```text
//! C_1T = ω_n^2 E S,   C_2T = ω_n^2 E (C - σ S),   C_3T = 1 - E (C + σ S)
//! ```
//!
//! which for `ζ < 1` are the seed's `\frac{ω_n}{\sqrt{1-ζ^2}} e^{-ζω_n T}
//! \sin(\sqrt{1-ζ^2} ω_n T)` and so on (with the handout's erratum: the
//! leading factor of `C_3t` is 1, not `ω_n`). The six coefficients of (4)
//! and (5) are the entries of `Φ = e^{AT}` and `Γ = ∫_0^T e^{Aτ} dτ B` for the
//! state `x = [i_a, ω_m]`, so the matrix exponential
//! ([`zoh_matrices`](zplane_tf::c2d::zoh_matrices)) is the independent check.
//!
//! # References
//! Seed 000, Problem B-1, steps 1–9 and the handout erratum; golden records
//! `000.B1.*`.

use std::collections::HashMap;
use std::fmt;

use faer::Mat;
use num_traits::One;
use zplane_poly::Q;
use zplane_poly::coeff::q_to_f64;
use zplane_poly::expr::{Expr, NumFormat};
use zplane_sym::{AtomFn, RatFn, Symbol};
use zplane_tf::c2d::zoh_matrices;

use super::symbols::{MotorSymbols, eval, f64_values};
use crate::prose::m::{
    bracket, call, eq, exp, frac, n, of_k, of_k1, one_minus, pow, pr, s, sub, sum,
};
use crate::prose::{Prose, prose};
use crate::{DcMotor, MotorError, Quantity, Value};

/// How the electrical and mechanical poles of the motor combine: the sign of
/// `1 - ζ^2`, decided exactly from the rational parameters
/// (`ζ^2 = R_p^2 J_m/(4 K_e K_T L_p)`).
///
/// # Examples
/// ```
/// use zplane_motor::{project, DcMotor, ParamName};
/// // The exam's estimate with four times the resistance is overdamped.
/// let m = DcMotor::default().with(ParamName::Rp, "52/5".parse().unwrap());
/// assert_eq!(project::b1(&m)?.damping, project::Damping::Over);
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Damping {
    /// `ζ < 1`: complex poles, the seeds' motor.
    Under,
    /// `ζ = 1`: a double real pole.
    Critical,
    /// `ζ > 1`: two real poles (the exam's `R̂_p = 4 R_p` model).
    Over,
}

/// One term `coeff · signal(k-1)` of a difference equation.
///
/// # Examples
/// ```
/// use zplane_motor::{project, DcMotor};
/// let b = project::b1(&DcMotor::default())?;
/// let t = &b.eq4.terms[1];
/// assert_eq!((t.signal, t.symbol), ("ω_m", "omega_m"));
/// assert!(t.coeff < 0.0);
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Term {
    /// The signal in plain text (`"e_a"`, `"ω_m"`, `"i_a"`).
    pub signal: &'static str,
    /// The signal as a name of the presentation tree (`"e_a"`,
    /// `"omega_m"`, `"i_a"`).
    pub symbol: &'static str,
    /// The numeric coefficient.
    pub coeff: f64,
    /// The coefficient as a closed form in the symbols of
    /// [`MotorSymbols`](super::MotorSymbols).
    pub symbolic: RatFn,
}

/// A difference equation `y(k) = Σ c_j x_j(k-1)` driven by several signals,
/// such as the seed's equations (4) and (5).
///
/// # Examples
/// ```
/// use zplane_motor::{project, DcMotor};
/// let b = project::b1(&DcMotor::default())?;
/// assert_eq!(format!("{:.4}", b.eq5), "ω_m(k) = 0.04167 e_a(k - 1) + 0.9942 ω_m(k - 1) + 1.755 i_a(k - 1)");
/// let f = zplane_poly::expr::NumFormat::significant(3);
/// assert_eq!(b.eq5.to_expr().latex(&f), "\\omega_{m}(k) = 0.0417 e_{a}(k - 1) + 0.994 \\omega_{m}(k - 1) + 1.75 i_{a}(k - 1)");
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SampledEquation {
    /// The output in plain text (`"i_a"`).
    pub output: &'static str,
    /// The output as a name of the presentation tree (`"omega_m"`).
    pub output_symbol: &'static str,
    /// The terms, in the seed's order.
    pub terms: Vec<Term>,
}

impl SampledEquation {
    /// The coefficient of a signal (plain name), if the equation has it.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{project, DcMotor};
    /// let b = project::b1(&DcMotor::default())?;
    /// assert!((b.eq5.coeff("ω_m").unwrap() - 0.9942).abs() < 1e-4);
    /// assert_eq!(b.eq5.coeff("θ"), None);
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn coeff(&self, signal: &str) -> Option<f64> {
        self.terms.iter().find(|t| t.signal == signal).map(|t| t.coeff)
    }

    /// The equation with its numeric coefficients, as a presentation tree
    /// (the digits are the number format's).
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{project, DcMotor};
    /// let b = project::b1(&DcMotor::default())?;
    /// let f = zplane_poly::expr::NumFormat::significant(4);
    /// assert!(b.eq5.to_expr().latex(&f).contains("0.9942"));
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn to_expr(&self) -> Expr {
        self.build(|t| Expr::real(t.coeff))
    }

    /// The equation with its symbolic coefficients, as a presentation tree.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{project, DcMotor};
    /// let b = project::b1(&DcMotor::default())?;
    /// let e = b.eq5.to_expr_symbolic().latex(&Default::default());
    /// assert!(e.starts_with("\\omega_{m}(k) = "), "{e}");
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn to_expr_symbolic(&self) -> Expr {
        self.build(|t| zplane_poly::Coeff::to_expr(&t.symbolic))
    }

    fn build(&self, coeff: impl Fn(&Term) -> Expr) -> Expr {
        let terms =
            self.terms.iter().map(|t| Expr::product(vec![coeff(t), of_k1(t.symbol)])).collect();
        Expr::equation(of_k(self.output_symbol), Expr::sum(terms))
    }
}

impl fmt::Display for SampledEquation {
    /// Plain text rendered from [`SampledEquation::to_expr`], the signals
    /// under their plain names (`ω_m`); the formatter's precision is the
    /// number of significant digits (10 by default), never scientific.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let digits = f.precision().unwrap_or(10);
        let nf = NumFormat { fixed: (i32::MIN, i32::MAX), ..NumFormat::significant(digits) };
        let plain = |name: &str| {
            let t = self.terms.iter().find(|t| t.symbol == name);
            let signal =
                t.map(|t| t.signal).or((name == self.output_symbol).then_some(self.output));
            signal.map(Expr::symbol)
        };
        f.write_str(&self.to_expr().map_symbols(&mut |name| plain(name)).text(&nf))
    }
}

/// The exact ZOH discretisation of the 2-state motor by the matrix
/// exponential: `x(k+1) = Φ x(k) + Γ e_a(k)`, `x = [i_a, ω_m]`.
///
/// # Examples
/// ```
/// use zplane_motor::{project, DcMotor};
/// let z = project::exact_zoh(&DcMotor::default())?;
/// assert_eq!(z.a[1][1], 0.0); // the inertia integrates the torque
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ExactZoh {
    /// The continuous state matrix `A`.
    pub a: [[f64; 2]; 2],
    /// The continuous input column `B`.
    pub b: [f64; 2],
    /// `Φ = e^{AT}`.
    pub phi: [[f64; 2]; 2],
    /// `Γ = ∫_0^T e^{Aτ} dτ B`.
    pub gamma: [f64; 2],
}

/// The continuous state-space model `(A, B)` of the motor as matrices.
pub(crate) fn state_matrices(m: &DcMotor) -> (Mat<f64>, Mat<f64>) {
    let f = |q: &Q| q_to_f64(q);
    let a = [[-f(&(&m.rp / &m.lp)), -f(&(&m.ke / &m.lp))], [f(&(&m.kt / &m.jm)), 0.0]];
    let b = [f(&(Q::one() / &m.lp)), 0.0];
    (Mat::from_fn(2, 2, |i, j| a[i][j]), Mat::from_fn(2, 1, |i, _| b[i]))
}

/// The exact ZOH discretisation of the motor by the matrix exponential of
/// its state-space model (Van Loan's augmented exponential): the independent
/// twin of the closed forms of [`b1`].
///
/// # Errors
/// [`MotorError::BadValue`] for a parameter that is not positive;
/// [`MotorError::C2d`] if the exponential is not finite.
///
/// # Examples
/// Golden `000.B1.zoh_Phi` and `000.B1.zoh_Gamma`:
/// ```
/// use zplane_motor::{project, DcMotor};
/// let z = project::exact_zoh(&DcMotor::default())?;
/// assert!((z.phi[0][0] - 0.880492433).abs() < 1e-9);
/// assert!((z.gamma[1] - 0.04167071684).abs() < 1e-11);
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn exact_zoh(m: &DcMotor) -> Result<ExactZoh, MotorError> {
    super::symbols::check_params(m)?;
    let (a, b) = state_matrices(m);
    crate::runs::record("expm(T)");
    let (phi, gamma) = zoh_matrices(&a, &b, m.get_f64(crate::ParamName::T))?;
    Ok(ExactZoh {
        a: [[a[(0, 0)], a[(0, 1)]], [a[(1, 0)], a[(1, 1)]]],
        b: [b[(0, 0)], b[(1, 0)]],
        phi: [[phi[(0, 0)], phi[(0, 1)]], [phi[(1, 0)], phi[(1, 1)]]],
        gamma: [gamma[(0, 0)], gamma[(1, 0)]],
    })
}

/// Problem B-1: `ω_n, ζ, φ, C_1T, C_2T, C_3T`, the scalings and coefficients
/// of difference equations (4) and (5), analytic and numeric, with the
/// matrix-exponential check.
///
/// # Examples
/// ```
/// use zplane_motor::{project, DcMotor};
/// let b = project::b1(&DcMotor::default())?;
/// assert_eq!(b.damping, project::Damping::Under);
/// assert!((b.eval_symbolic(&b.c1t_sym)? - b.c1t).abs() < 1e-9);
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone)]
pub struct ProblemB1 {
    /// `ω_n = \sqrt{K_e K_T/(J_m L_p)}` (rad/s).
    pub omega_n: f64,
    /// `ω_n^2`, exact.
    pub omega_n_sq: Q,
    /// `ζ = R_p/(2 ω_n L_p)`.
    pub zeta: f64,
    /// `ζ^2 = R_p^2 J_m/(4 K_e K_T L_p)`, exact.
    pub zeta_sq: Q,
    /// `φ = \cos^{-1} ζ` (rad); `None` when `ζ > 1`.
    pub phi: Option<f64>,
    /// `ω_d = ω_n \sqrt{|1 - ζ^2|}` (rad/s; 0 when critically damped).
    pub omega_d: f64,
    /// Which of the three closed forms applies.
    pub damping: Damping,
    /// `C_1T`.
    pub c1t: f64,
    /// `C_2T`.
    pub c2t: f64,
    /// `C_3T`.
    pub c3t: f64,
    /// `C_1T` in the symbols `ω_n, ζ, ω_d, T` (atoms `e^{-T ω_n ζ}`,
    /// `\sin(T ω_d)`, `\cos(T ω_d)`, or exponentials when overdamped).
    pub c1t_sym: RatFn,
    /// `C_2T`, symbolic.
    pub c2t_sym: RatFn,
    /// `C_3T`, symbolic.
    pub c3t_sym: RatFn,
    /// The scalings of (4): `[1/(L_p ω_n^2), K_e/(L_p ω_n^2), 1/ω_n^2]`, exact.
    pub eq4_scalings: [Q; 3],
    /// The scalings of (5): `[K_T/(ω_n^2 L_p J_m), K_T/(J_m ω_n^2)]`, exact
    /// (`= [1/K_e, L_p/K_e]`).
    pub eq5_scalings: [Q; 2],
    /// Difference equation (4): `i_a(k)` from `e_a, ω_m, i_a` at `k-1`.
    pub eq4: SampledEquation,
    /// Difference equation (5): `ω_m(k)` from `e_a, ω_m, i_a` at `k-1`.
    pub eq5: SampledEquation,
    /// `Φ` from the closed forms: `[[C_2T/ω_n^2, -K_e C_1T/(L_p ω_n^2)],
    /// [K_T C_1T/(J_m ω_n^2), 1 - C_3T]]`.
    pub phi_matrix: [[f64; 2]; 2],
    /// `Γ` from the closed forms: `[C_1T/(L_p ω_n^2), C_3T/K_e]`.
    pub gamma: [f64; 2],
    /// `Φ`, symbolic.
    pub phi_sym: [[RatFn; 2]; 2],
    /// `Γ`, symbolic.
    pub gamma_sym: [RatFn; 2],
    /// The same discretisation by the matrix exponential.
    pub expm: ExactZoh,
    /// The largest difference between the closed forms and the matrix
    /// exponential, relative to the largest entry of its column of `[Φ | Γ]`.
    pub expm_deviation: f64,
    pub(crate) values: HashMap<Symbol, f64>,
    /// The pieces `E, S, C` of the closed forms (module docs), numeric and symbolic.
    pub(crate) pieces: Pieces,
    pub(crate) is_seed_motor: bool,
}

/// The closed-form pieces `E = e^{-σT}`, `S`, `C` (see the module docs),
/// numeric and symbolic.
#[derive(Debug, Clone)]
pub(crate) struct Pieces {
    pub(crate) e: f64,
    pub(crate) s: f64,
    pub(crate) c: f64,
    pub(crate) e_sym: RatFn,
    pub(crate) s_sym: RatFn,
    pub(crate) c_sym: RatFn,
}

fn pieces(damping: Damping, sigma: f64, wd: f64, t: f64, sy: &MotorSymbols) -> Pieces {
    let e = (-sigma * t).exp();
    let e_sym = RatFn::exp(-(&(&sy.t * &sy.omega_n) * &sy.zeta));
    let wdt = &sy.t * &sy.omega_d;
    match damping {
        Damping::Under => Pieces {
            e,
            s: (wd * t).sin() / wd,
            c: (wd * t).cos(),
            e_sym,
            s_sym: &RatFn::apply(AtomFn::Sin, wdt.clone()) / &sy.omega_d,
            c_sym: RatFn::apply(AtomFn::Cos, wdt),
        },
        Damping::Critical => {
            Pieces { e, s: t, c: 1.0, e_sym, s_sym: sy.t.clone(), c_sym: RatFn::one_value() }
        }
        Damping::Over => {
            let (ep, em) = (RatFn::exp(wdt.clone()), RatFn::exp(-wdt));
            let two = RatFn::from(2);
            Pieces {
                e,
                s: (wd * t).sinh() / wd,
                c: (wd * t).cosh(),
                e_sym,
                s_sym: &(&ep - &em) / &(&two * &sy.omega_d),
                c_sym: &(&ep + &em) / &two,
            }
        }
    }
}

/// Problem B-1 for the motor.
///
/// # Errors
/// [`MotorError::BadValue`] for a parameter that is not positive;
/// [`MotorError::NotFinite`] for parameters whose exponentials overflow,
/// [`MotorError::C2d`] from the matrix-exponential check.
///
/// # Examples
/// Golden `000.B1.wn`, `000.B1.zeta`, `000.B1.C2T`:
/// ```
/// use zplane_motor::{project, DcMotor};
/// let b = project::b1(&DcMotor::default())?;
/// assert!((b.omega_n - 551.2494617).abs() < 1e-6);
/// assert!((b.zeta - 0.5484369644).abs() < 1e-9);
/// assert!((b.c2t / 267560.4913 - 1.0).abs() < 1e-9);
/// assert_eq!(b.eq4.to_string(), "i_a(k) = 0.043720641 e_a(k - 1) - 0.00612088974 ω_m(k - 1) + 0.880492433 i_a(k - 1)");
/// assert!(b.expm_deviation < 1e-12);
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn b1(m: &DcMotor) -> Result<ProblemB1, MotorError> {
    super::symbols::check_params(m)?;
    crate::runs::record("B-1");
    let sy = MotorSymbols::new();
    let omega_n_sq = &(&m.ke * &m.kt) / &(&m.jm * &m.lp);
    let zeta_sq = zeta_sq(m);
    let damping = match zeta_sq.cmp(&Q::one()) {
        std::cmp::Ordering::Less => Damping::Under,
        std::cmp::Ordering::Equal => Damping::Critical,
        std::cmp::Ordering::Greater => Damping::Over,
    };
    let omega_n = q_to_f64(&omega_n_sq).sqrt();
    let zeta = q_to_f64(&zeta_sq).sqrt();
    let one_minus = q_to_f64(&(Q::one() - &zeta_sq));
    let omega_d = omega_n * one_minus.abs().sqrt();
    let phi = match damping {
        Damping::Under => Some(one_minus.sqrt().atan2(zeta)),
        Damping::Critical => Some(0.0),
        Damping::Over => None,
    };
    let t = m.get_f64(crate::ParamName::T);
    let sigma = q_to_f64(&(&m.rp / (Q::from_integer(2.into()) * &m.lp)));
    let p = pieces(damping, sigma, omega_d, t, &sy);
    let wn2 = omega_n * omega_n;
    let c1t = wn2 * p.e * p.s;
    let c2t = wn2 * p.e * (p.c - sigma * p.s);
    let c3t = 1.0 - p.e * (p.c + sigma * p.s);
    for (what, v) in [("C_1T", c1t), ("C_2T", c2t), ("C_3T", c3t)] {
        if !v.is_finite() {
            return Err(MotorError::NotFinite { what, value: v });
        }
    }
    // The same closed forms over the symbols, σ written ζ ω_n as the seed does.
    let wn2_sym = &sy.omega_n * &sy.omega_n;
    let sigma_sym = &sy.zeta * &sy.omega_n;
    let c1t_sym = &(&wn2_sym * &p.e_sym) * &p.s_sym;
    let c2t_sym = &(&wn2_sym * &p.e_sym) * &(&p.c_sym - &(&sigma_sym * &p.s_sym));
    let c3t_sym = &RatFn::one_value() - &(&p.e_sym * &(&p.c_sym + &(&sigma_sym * &p.s_sym)));

    let inv_wn2 = Q::one() / &omega_n_sq;
    let eq4_scalings = [&inv_wn2 / &m.lp, &(&m.ke * &inv_wn2) / &m.lp, inv_wn2.clone()];
    let eq5_scalings = [&(&m.kt * &inv_wn2) / &(&m.lp * &m.jm), &(&m.kt * &inv_wn2) / &m.jm];
    let s4: [f64; 3] =
        [q_to_f64(&eq4_scalings[0]), q_to_f64(&eq4_scalings[1]), q_to_f64(&eq4_scalings[2])];
    let s5: [f64; 2] = [q_to_f64(&eq5_scalings[0]), q_to_f64(&eq5_scalings[1])];

    // Φ and Γ from the closed forms (eqs. (4) and (5) read as a state update).
    let phi_matrix = [[c2t / wn2, -s4[1] * c1t], [s5[1] * c1t, 1.0 - c3t]];
    let gamma = [s4[0] * c1t, s5[0] * c3t];
    // Symbolically, ω_n^2 L_p J_m = K_e K_T cancels ω_n from the scalings.
    let phi_sym = [
        [&c2t_sym / &wn2_sym, -(&(&sy.ke * &c1t_sym) / &(&sy.lp * &wn2_sym))],
        [&(&sy.kt * &c1t_sym) / &(&sy.jm * &wn2_sym), &RatFn::one_value() - &c3t_sym],
    ];
    let gamma_sym = [&c1t_sym / &(&sy.lp * &wn2_sym), &c3t_sym / &sy.ke];

    let term = |signal, symbol, coeff, symbolic: &RatFn| Term {
        signal,
        symbol,
        coeff,
        symbolic: symbolic.clone(),
    };
    let eq4 = SampledEquation {
        output: "i_a",
        output_symbol: "i_a",
        terms: vec![
            term("e_a", "e_a", gamma[0], &gamma_sym[0]),
            term("ω_m", "omega_m", phi_matrix[0][1], &phi_sym[0][1]),
            term("i_a", "i_a", phi_matrix[0][0], &phi_sym[0][0]),
        ],
    };
    let eq5 = SampledEquation {
        output: "ω_m",
        output_symbol: "omega_m",
        terms: vec![
            term("e_a", "e_a", gamma[1], &gamma_sym[1]),
            term("ω_m", "omega_m", phi_matrix[1][1], &phi_sym[1][1]),
            term("i_a", "i_a", phi_matrix[1][0], &phi_sym[1][0]),
        ],
    };

    let expm = exact_zoh(m)?;
    let mut dev: f64 = 0.0;
    for j in 0..3 {
        let col = |z: &[[f64; 2]; 2], g: &[f64; 2], i: usize| if j < 2 { z[i][j] } else { g[i] };
        let scale = col(&expm.phi, &expm.gamma, 0).abs().max(col(&expm.phi, &expm.gamma, 1).abs());
        for i in 0..2 {
            let d = (col(&phi_matrix, &gamma, i) - col(&expm.phi, &expm.gamma, i)).abs() / scale;
            dev = dev.max(d);
        }
    }
    let values = f64_values(m, omega_n, zeta, omega_d);
    Ok(ProblemB1 {
        omega_n,
        omega_n_sq,
        zeta,
        zeta_sq,
        phi,
        omega_d,
        damping,
        c1t,
        c2t,
        c3t,
        c1t_sym,
        c2t_sym,
        c3t_sym,
        eq4_scalings,
        eq5_scalings,
        eq4,
        eq5,
        phi_matrix,
        gamma,
        phi_sym,
        gamma_sym,
        expm,
        expm_deviation: dev,
        values,
        pieces: p,
        is_seed_motor: *m == DcMotor::default(),
    })
}

/// Whether a printed seed number agrees with a value to the digits printed
/// (half a unit of the last printed digit, with a little slack for the
/// seed's own rounding of rounded intermediates).
pub(crate) fn printed_agrees(printed: &str, x: f64) -> bool {
    let Ok(p) = printed.parse::<f64>() else { return false };
    let (mant, exp) = match printed.split_once(['e', 'E']) {
        Some((m, e)) => (m, e.parse::<i32>().unwrap_or(0)),
        None => (printed, 0),
    };
    let decimals = mant.split_once('.').map_or(0, |(_, d)| d.len()) as i32;
    let unit = 10f64.powi(exp - decimals);
    (x - p).abs() <= 0.5 * unit * 1.01
}

/// The square of the damping ratio, exact: `ζ^2 = R_p^2 J_m/(4 K_e K_T L_p)`,
/// from `ζ = R_p/(2 ω_n L_p)` and `ω_n^2 = K_e K_T/(J_m L_p)` (B-1; the exam's
/// `ζ̂` of problem 6 is the same of the model motor).
pub(crate) fn zeta_sq(m: &DcMotor) -> Q {
    &(&(&m.rp * &m.rp) * &m.jm) / &(&(&(Q::from_integer(4.into()) * &m.ke) * &m.kt) * &m.lp)
}

/// Attaches the seed's printed number, its agreement decided from the digits.
pub(crate) fn with_seed(
    q: Quantity,
    seed_motor: bool,
    printed: &str,
    note: Option<&str>,
) -> Quantity {
    if !seed_motor {
        return q;
    }
    let agrees = match &q.value {
        Value::Real(x) => printed_agrees(printed, *x),
        _ => false,
    };
    q.seed(printed, agrees, note)
}

/// Attaches a seed's printed form and note that hold formulas, with its verdict.
pub(crate) fn with_seed_prose(
    q: Quantity,
    seed_motor: bool,
    printed: Prose,
    agrees: bool,
    note: Option<Prose>,
) -> Quantity {
    if seed_motor { q.seed_prose(printed, agrees, note) } else { q }
}

/// Attaches a seed's text that is not a single number, with its verdict.
pub(crate) fn with_seed_text(
    q: Quantity,
    seed_motor: bool,
    printed: &str,
    agrees: bool,
    note: Option<&str>,
) -> Quantity {
    if seed_motor { q.seed(printed, agrees, note) } else { q }
}

impl ProblemB1 {
    /// The symbolic value of any closed form of this problem at the motor's
    /// parameters (used to check the symbolic forms against the numbers).
    ///
    /// # Errors
    /// [`MotorError::Sym`] if `r` has a symbol other than the motor's.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{project, DcMotor};
    /// let b = project::b1(&DcMotor::default())?;
    /// let wn2 = b.eval_symbolic(&project::MotorSymbols::new().omega_n_sq())?;
    /// assert!((wn2 / (b.omega_n * b.omega_n) - 1.0).abs() < 1e-9);
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    pub fn eval_symbolic(&self, r: &RatFn) -> Result<f64, MotorError> {
        eval(r, &self.values, "a B-1 closed form")
    }

    /// The seed's closed form of `C_1T`, `C_2T`, `C_3T` (`i` = 1, 2, 3) for
    /// the underdamped motor, or the symbolic form otherwise, as a
    /// presentation tree.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{project, DcMotor};
    /// let b = project::b1(&DcMotor::default())?;
    /// assert_eq!(b.damping, project::Damping::Under);
    /// assert!(b.c_expr(3).latex(&Default::default()).starts_with("1 - "));
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn c_expr(&self, i: usize) -> Expr {
        let sym = match i {
            1 => &self.c1t_sym,
            2 => &self.c2t_sym,
            _ => &self.c3t_sym,
        };
        if self.damping != Damping::Under {
            return zplane_poly::Coeff::to_expr(sym);
        }
        let arg = || pr(vec![root(), s("omega_n"), s("T")]);
        let decay = || exp(pr(vec![s("zeta"), s("omega_n"), s("T")]).negate());
        match i {
            1 => pr(vec![frac(s("omega_n"), root()), decay(), call("sin", arg())]),
            2 => pr(vec![
                frac(pow(s("omega_n"), 2), root()),
                decay(),
                call("sin", sub(arg(), s("phi"))),
            ])
            .negate(),
            _ => one_minus(pr(vec![
                frac(n(1), root()),
                decay(),
                call("sin", sum(vec![arg(), s("phi")])),
            ])),
        }
    }

    /// Every number of B-1 by name, with its golden id and the seed's value.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{project, DcMotor};
    /// let qs = project::b1(&DcMotor::default())?.quantities();
    /// assert!(!qs.is_empty() && qs.iter().all(|q| q.value.is_finite()));
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn quantities(&self) -> Vec<Quantity> {
        let sm = self.is_seed_motor;
        let r = Value::Real;
        let mut v = vec![
            with_seed(
                Quantity::new(
                    "000.B1.wn",
                    "B1.wn",
                    call("sqrt", frac(pr(vec![s("K_e"), s("K_T")]), pr(vec![s("J_m"), s("L_p")]))),
                    r(self.omega_n),
                )
                .unit("rad/s"),
                sm,
                "551.2495",
                None,
            ),
            with_seed(
                Quantity::new(
                    "000.B1.zeta",
                    "B1.zeta",
                    frac(s("R_p"), pr(vec![n(2), s("omega_n"), s("L_p")])),
                    r(self.zeta),
                ),
                sm,
                "0.5484",
                None,
            ),
        ];
        if let Some(phi) = self.phi {
            v.push(with_seed(
                Quantity::new("000.B1.phi", "B1.phi", call("arccos", s("zeta")), r(phi))
                    .unit("rad"),
                sm,
                "0.9903",
                None,
            ));
        }
        v.push(with_seed(
            Quantity::new("000.B1.C1T", "B1.C1T", self.c_expr(1), r(self.c1t)),
            sm,
            "57.1283",
            None,
        ));
        v.push(with_seed(
            Quantity::new("000.B1.C2T", "B1.C2T", self.c_expr(2), r(self.c2t)),
            sm,
            "2.6756e5",
            None,
        ));
        let c3t = Quantity::new("000.B1.C3T", "B1.C3T", self.c_expr(3), r(self.c3t));
        let c3t_agrees = printed_agrees("0.0058", self.c3t);
        v.push(with_seed_prose(
            c3t,
            sm,
            "0.0058".into(),
            c3t_agrees,
            Some(prose![
                "the value is right, but the seed's Step-9 line writes the leading factor as ",
                frac(pow(s("omega_n"), 2), root()),
                "; it is ",
                frac(n(1), root()),
                ", as the seed's own handout erratum says",
            ]),
        ));
        let erratum = one_minus(pr(vec![
            frac(n(1), root()),
            exp(pr(vec![s("zeta"), s("omega_n"), s("t")]).negate()),
            call("sin", sum(vec![pr(vec![s("omega_n"), root(), s("t")]), s("phi")])),
        ]));
        v.push(with_seed_prose(
            Quantity::new("000.B1.handout_erratum", "B1.C3t_leading_factor", erratum, r(1.0)),
            sm,
            prose!["circled factor should be 1, not ", s("omega_n")],
            true,
            Some(prose![
                "with the factor 1, ",
                eq(s("C_3T"), one_minus(s("Phi_22"))),
                " of the matrix exponential"
            ]),
        ));
        let s4 = [
            (frac(n(1), pr(vec![s("L_p"), wn2()])), "7.653e-4"),
            (frac(s("K_e"), pr(vec![s("L_p"), wn2()])), "1.0714e-4"),
            (frac(n(1), wn2()), "3.29e-6"),
        ];
        for (i, (tex, printed)) in s4.into_iter().enumerate() {
            v.push(with_seed(
                Quantity::new(
                    "000.B1.eq4_scalings",
                    &format!("B1.eq4_scaling{}", i + 1),
                    tex,
                    r(q_to_f64(&self.eq4_scalings[i])),
                ),
                sm,
                printed,
                None,
            ));
        }
        let eq4 = [
            ("e_a", frac(s("C_1T"), pr(vec![s("L_p"), wn2()])), "0.0437"),
            (
                "ω_m",
                frac(pr(vec![s("K_e"), s("C_1T")]), pr(vec![s("L_p"), wn2()])).negate(),
                "-0.0061",
            ),
            ("i_a", frac(s("C_2T"), wn2()), "0.8805"),
        ];
        for (sig, tex, printed) in eq4 {
            let c = self.eq4.coeff(sig).unwrap_or(f64::NAN);
            let name = format!("B1.eq4.{}", ascii(sig));
            v.push(with_seed(Quantity::new("000.B1.eq4", &name, tex, r(c)), sm, printed, None));
        }
        let s5 = [
            (
                eq(frac(s("K_T"), pr(vec![wn2(), s("L_p"), s("J_m")])), frac(n(1), s("K_e"))),
                "7.1429",
            ),
            (eq(frac(s("K_T"), pr(vec![s("J_m"), wn2()])), frac(s("L_p"), s("K_e"))), "0.0307"),
        ];
        for (i, (tex, printed)) in s5.into_iter().enumerate() {
            v.push(with_seed(
                Quantity::new(
                    "000.B1.eq5_scalings",
                    &format!("B1.eq5_scaling{}", i + 1),
                    tex,
                    r(q_to_f64(&self.eq5_scalings[i])),
                ),
                sm,
                printed,
                None,
            ));
        }
        let eq5 = [
            (
                "e_a",
                frac(pr(vec![s("K_T"), s("C_3T")]), pr(vec![wn2(), s("L_p"), s("J_m")])),
                "0.0417",
            ),
            ("ω_m", one_minus(s("C_3T")), "1 - 5.8e-3"),
            ("i_a", frac(pr(vec![s("K_T"), s("C_1T")]), pr(vec![s("J_m"), wn2()])), "1.7547"),
        ];
        for (sig, tex, printed) in eq5 {
            let c = self.eq5.coeff(sig).unwrap_or(f64::NAN);
            let name = format!("B1.eq5.{}", ascii(sig));
            let q = Quantity::new("000.B1.eq5", &name, tex, r(c));
            v.push(match printed.strip_prefix("1 - ") {
                // The seed prints this one as -5.8e-3 ω_m(k-1) + ω_m(k-1).
                Some(rest) => with_seed_prose(
                    q,
                    sm,
                    printed.into(),
                    printed_agrees(rest, 1.0 - c),
                    Some(prose!["printed as -5.8e-3 ", of_k1("omega_m"), " + ", of_k1("omega_m")]),
                ),
                None => with_seed(q, sm, printed, None),
            });
        }
        let w1 = || of_k1("omega_m");
        let right = eq(
            of_k("omega_m"),
            sum(vec![
                pr(vec![
                    sub(
                        pr(vec![frac(s("K_T"), pr(vec![s("L_p"), s("J_m"), wn2()])), of_k1("e_a")]),
                        w1(),
                    ),
                    s("C_3T"),
                ]),
                pr(vec![frac(s("K_T"), pr(vec![s("J_m"), wn2()])), of_k1("i_a"), s("C_1T")]),
                w1(),
            ]),
        );
        let printed = eq(
            of_k("omega_m"),
            sum(vec![
                pr(vec![
                    bracket(sub(
                        pr(vec![frac(s("K_T"), pr(vec![s("L_p"), s("J_p")])), of_k1("e_a")]),
                        w1(),
                    )),
                    s("C_3T"),
                ]),
                pr(vec![frac(s("K_T"), s("J_p")), of_k1("i_a")]),
                w1().negate(),
            ]),
        );
        v.push(with_seed_prose(
            Quantity::new(
                "000.B1.target_eq5_statement",
                "B1.eq5_statement",
                right,
                Value::Coeffs {
                    var: "k",
                    values: vec![self.gamma[1], self.phi_matrix[1][1], self.phi_matrix[1][0]],
                },
            ),
            sm,
            printed.into(),
            false,
            Some(prose![
                "the printed problem statement drops the ",
                frac(n(1), wn2()),
                " factors and ",
                s("C_1T"),
                ", and has ",
                w1().negate(),
                " where +",
                w1(),
                " belongs (",
                s("J_p"),
                " is ",
                s("J_m"),
                "); the seed's own derivation (Step 8) gets the right form, whose coefficients \
                 are given here",
            ]),
        ));
        let phi_tex = [
            [
                frac(s("C_2T"), wn2()),
                frac(pr(vec![s("K_e"), s("C_1T")]), pr(vec![s("L_p"), wn2()])).negate(),
            ],
            [frac(pr(vec![s("K_T"), s("C_1T")]), pr(vec![s("J_m"), wn2()])), one_minus(s("C_3T"))],
        ];
        for (i, (texs, row)) in phi_tex.into_iter().zip(&self.expm.phi).enumerate() {
            for (j, (tex, x)) in texs.into_iter().zip(row).enumerate() {
                v.push(Quantity::new(
                    "000.B1.zoh_Phi",
                    &format!("B1.Phi{}{}", i + 1, j + 1),
                    tex,
                    r(*x),
                ));
            }
        }
        let gamma_tex = [frac(s("C_1T"), pr(vec![s("L_p"), wn2()])), frac(s("C_3T"), s("K_e"))];
        for (i, tex) in gamma_tex.into_iter().enumerate() {
            v.push(Quantity::new(
                "000.B1.zoh_Gamma",
                &format!("B1.Gamma{}", i + 1),
                tex,
                r(self.expm.gamma[i]),
            ));
        }
        v
    }
}

/// The ASCII spelling of a signal name for quantity names.
pub(crate) fn ascii(signal: &str) -> &'static str {
    match signal {
        "e_a" => "ea",
        "ω_m" => "wm",
        "i_a" => "ia",
        _ => "x",
    }
}

/// `sqrt(1 - ζ^2)`.
fn root() -> Expr {
    call("sqrt", one_minus(pow(s("zeta"), 2)))
}

/// `ω_n^2`.
fn wn2() -> Expr {
    pow(s("omega_n"), 2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn printed_digits_decide_agreement() {
        assert!(printed_agrees("0.8861", 0.8860957781));
        assert!(printed_agrees("2.6756e5", 267560.4913));
        assert!(printed_agrees("-0.0061", -0.00612088974));
        assert!(!printed_agrees("22.8833", 22.87249));
        assert!(!printed_agrees("not a number", 1.0));
    }

    #[test]
    fn symbolic_closed_forms_evaluate_to_the_numbers() {
        let b = b1(&DcMotor::default()).unwrap();
        for (s, x) in [(&b.c1t_sym, b.c1t), (&b.c2t_sym, b.c2t), (&b.c3t_sym, b.c3t)] {
            let v = b.eval_symbolic(s).unwrap();
            assert!((v - x).abs() <= 1e-12 * x.abs(), "{v} vs {x}");
        }
    }
}
