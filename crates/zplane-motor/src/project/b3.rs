//! Problem B-3: why closing the back-EMF loop around the separately held
//! models of Fig. 3 (A-2) and Fig. 2 (A-1) does not give Fig. 4.
//!
//! The cascade holds `e_a - e_b` constant over each period (A-2) and then
//! holds `i_a` constant for the mechanics (A-1): two holds that do not exist
//! in the drive. In the real drive (Fig. 5) only `e_a` is held; `e_b = K_e ω_m`
//! and `i_a` vary continuously within the period and act on each other. So
//!
//! ```text
//! cascade:  Ω_m/E_a = b c/((z - a)(z - 1) + K_e b c),   a = e^{-R_p T/L_p},
//!           b = (1 - a)/R_p,  c = K_T T/J_m
//! exact:    Ω_m/E_a = (Γ_2 z + Φ_21 Γ_1 - Φ_11 Γ_2)/(z^2 - tr Φ z + det Φ)
//! ```
//!
//! differ in every coefficient and in the poles, though both have the DC
//! gain `1/K_e`: `[G H]* ≠ G* H*` for sampled blocks.
//!
//! # References
//! Seed 000, Problem B-3; golden record `000.B3.cascade_vs_exact`.

use num_complex::Complex64;
use zplane_diagram::Diagram;
use zplane_poly::coeff::{q_to_decimal, q_to_f64};
use zplane_poly::{Poly, Q};
use zplane_sym::RatFn;
use zplane_tf::analysis::lsim;
use zplane_tf::{Sign, Tf, Z, feedback};

use super::a1::{ProblemA1, a1};
use super::a2::{ProblemA2, a2};
use super::b1::with_seed_text;
use super::b2::{ProblemB2, b2, deviation};
use super::num::{tf_values, z_domain};
use super::symbols::MotorSymbols;
use crate::{DcMotor, MotorError, Quantity, Value};
use zplane_poly::expr::{Expr, Fence};

/// The number of samples of the step responses compared in B-3.
///
/// # Examples
/// ```
/// assert_eq!(zplane_motor::project::B3_STEPS, 60);
/// ```
pub const B3_STEPS: usize = 60;

/// Problem B-3: the cascade model against the exact one, with numbers.
///
/// # Examples
/// ```
/// use zplane_motor::{project, DcMotor};
/// let b = project::b3(&DcMotor::default())?;
/// assert_eq!(b.exact_reduction, "W(z)/Ea(z) = [HGeGm/(1 + GeGmKb)](z)");
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone)]
pub struct ProblemB3 {
    /// `Ω_m/E_a` of the cascade of Fig. 3 and Fig. 2 in the back-EMF loop.
    pub cascade_w_over_ea: Tf<Z, f64>,
    /// `I_a/E_a` of the cascade.
    pub cascade_ia_over_ea: Tf<Z, f64>,
    /// `Ω_m/E_a` of the cascade in the symbols `R_p, L_p, K_T, K_e, J_m, T`.
    pub cascade_w_over_ea_sym: Tf<Z, RatFn>,
    /// The exact `Ω_m/E_a` (Fig. 4, from B-2).
    pub exact_w_over_ea: Tf<Z, f64>,
    /// The poles of the cascade.
    pub cascade_poles: [Complex64; 2],
    /// The poles of the exact model.
    pub exact_poles: [Complex64; 2],
    /// `ω_m(kT)` for a unit step of `e_a`, cascade, `k = 0 … B3_STEPS-1`.
    pub step_cascade: Vec<f64>,
    /// The same for the exact model.
    pub step_exact: Vec<f64>,
    /// The largest difference of the two step responses, relative to the
    /// largest value of the exact one.
    pub max_step_difference: f64,
    /// Why they differ, in words, for the report.
    pub explanation: &'static str,
    /// The cascade as a sampled block diagram (the text format of
    /// `zplane-diagram`): `e_a - K_e ω_m` sampled and held into the RL
    /// circuit, `i_a` sampled and held into the inertia.
    pub cascade_diagram: String,
    /// The drive of Fig. 5 as a sampled block diagram: only `e_a` sampled
    /// and held, the back-EMF loop continuous.
    pub exact_diagram: String,
    /// The reduction of the cascade diagram, `W(z)/Ea(z) = H1Ge(z)H2Gm(z)/(1 + …)`.
    pub cascade_reduction: String,
    /// The same as a presentation tree ([`Expression::to_expr`](zplane_diagram::Expression::to_expr)):
    /// the text above, its LaTeX and MathML render from it.
    pub cascade_reduction_form: Expr,
    /// The reduction of the Fig. 5 diagram: one starred atom of the whole
    /// continuous loop, `[HGeGm/(1 + GeGmKb)](z)`.
    pub exact_reduction: String,
    /// The same as a presentation-tree node, as
    /// [`cascade_reduction_form`](Self::cascade_reduction_form).
    pub exact_reduction_form: Expr,
    /// `Ω_m/E_a` of the cascade diagram, evaluated numerically.
    pub cascade_from_diagram: Tf<Z, f64>,
    /// `Ω_m/E_a` of the Fig. 5 diagram, evaluated numerically.
    pub exact_from_diagram: Tf<Z, f64>,
    /// The largest coefficient difference between the diagrams' results and
    /// the direct computations (cascade and B-2), relative to the largest
    /// coefficient.
    pub diagram_deviation: f64,
    is_seed_motor: bool,
}

/// The roots of the monic quadratic `z^2 + c1 z + c0`, the one with the
/// negative imaginary part (or the smaller) first.
fn quadratic_roots(c1: f64, c0: f64) -> [Complex64; 2] {
    let disc = Complex64::new(c1 * c1 / 4.0 - c0, 0.0).sqrt();
    let h = Complex64::new(-c1 / 2.0, 0.0);
    let (p, q) = (h - disc, h + disc);
    if (p.im, p.re) <= (q.im, q.re) { [p, q] } else { [q, p] }
}

/// The poles of a second-order monic denominator.
pub(crate) fn poles2(g: &Tf<Z, f64>) -> [Complex64; 2] {
    let d = g.den();
    quadratic_roots(d.coeff(1), d.coeff(0))
}

const EXPLANATION: &str = "Fig. 3 holds e_a - e_b constant over each period and Fig. 2 holds \
i_a constant, but the drive holds only e_a: within a period e_b = K_e omega_m and i_a change \
continuously and drive each other, so the blocks cannot be discretised separately and then \
joined ([G H]* is not G* H*). The cascade's poles and coefficients differ from the \
exact ZOH model of the whole motor (Fig. 4); only the DC gain 1/K_e is the same.";

/// A parameter value in the diagram language: the exact decimal, or the
/// exact fraction in parentheses.
fn number(q: &Q) -> String {
    q_to_decimal(q).unwrap_or_else(|| format!("({}/{})", q.numer(), q.denom()))
}

/// The two diagrams of B-3 in the text format of `zplane-diagram`, with the
/// motor's parameters. The sample period must be a decimal there; a period
/// without a finite decimal expansion is written to 17 significant digits.
fn diagram_texts(m: &DcMotor) -> (String, String) {
    let period = q_to_decimal(&m.t).unwrap_or_else(|| format!("{:.16e}", q_to_f64(&m.t)));
    let params = format!(
        "period {period}\nparam Rp = {}\nparam Lp = {}\nparam KT = {}\nparam Ke = {}\nparam Jm = {}\n",
        number(&m.rp),
        number(&m.lp),
        number(&m.kt),
        number(&m.ke),
        number(&m.jm)
    );
    let cascade = format!(
        "# B-3: Fig. 3 and Fig. 2, each with its own sampler and hold, in the back-EMF loop\n\
         {params}input Ea\n\
         sampler Ea* Ea\n\
         sum U +Ea* -Kb\n\
         hold H1 U\n\
         block Ge H1 = 1/(Lp s + Rp)\n\
         sampler I* Ge\n\
         hold H2 I*\n\
         block Gm H2 = KT/(Jm s)\n\
         sampler W* Gm\n\
         digital Kb W* = Ke\n\
         output W W*\n"
    );
    let exact = format!(
        "# Fig. 5: the computer-controlled drive, only e_a sampled and held\n\
         {params}input Ea\n\
         sampler Ea* Ea\n\
         hold H Ea*\n\
         sum V +H -Kb\n\
         block Ge V = 1/(Lp s + Rp)\n\
         block Gm Ge = KT/(Jm s)\n\
         block Kb Gm = Ke\n\
         output W Gm\n"
    );
    (cascade, exact)
}

/// Problem B-3 for the motor.
///
/// # Errors
/// As [`a1`], [`a2`] and [`b2`].
///
/// # Examples
/// Golden `000.B3.cascade_vs_exact`:
/// ```
/// use zplane_motor::{project, DcMotor};
/// let b = project::b3(&DcMotor::default())?;
/// assert!((b.cascade_w_over_ea.den().coeff(1) + 1.886095778).abs() < 1e-8);
/// assert!((b.cascade_poles[1].im - 0.09058306503).abs() < 1e-9);
/// assert!(b.max_step_difference > 0.01);
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn b3(m: &DcMotor) -> Result<ProblemB3, MotorError> {
    let exact = b2(m)?;
    b3_with(m, &a1(m)?, &a2(m)?, &exact)
}

/// Problem B-3 from the motor's A-1 (Fig. 2), A-2 (Fig. 3) and B-2 (Fig. 4).
pub(crate) fn b3_with(
    m: &DcMotor,
    pa1: &ProblemA1,
    pa2: &ProblemA2,
    exact: &ProblemB2,
) -> Result<ProblemB3, MotorError> {
    crate::runs::record("B-3");
    let z = z_domain(&m.t)?;
    let ke = m.get_f64(crate::ParamName::Ke);
    let (a, b) = (pa2.pole, pa2.gain);
    let c = q_to_f64(&pa1.kt_t_over_jm);
    // (z - a)(z - 1) + K_e b c, written out so that no near-common factor is left.
    let den = Poly::from_descending([1.0, -(1.0 + a), a + ke * b * c]);
    let cascade_w_over_ea = Tf::try_new(Poly::constant(b * c), den.clone(), z.clone())?;
    let cascade_ia_over_ea = Tf::try_new(Poly::from_descending([b, -b]), den, z.clone())?;
    // Symbolically: the loop closed over rational functions, with exact cancellation.
    let sy = MotorSymbols::new();
    let forward = pa2.nsd_sym.try_mul(&pa1.omega_over_ia_sym)?;
    let back = Tf::constant(sy.ke.clone(), z.clone());
    let cascade_w_over_ea_sym = feedback(&forward, &back, Sign::Negative)?;

    let exact_w_over_ea = exact.w_over_ea.clone();
    let u = vec![1.0; B3_STEPS];
    let step_cascade = lsim(&cascade_w_over_ea, &u)?;
    let step_exact = lsim(&exact_w_over_ea, &u)?;
    let peak = step_exact.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let max_step_difference =
        step_cascade.iter().zip(&step_exact).fold(0.0f64, |m, (x, y)| m.max((x - y).abs())) / peak;
    let (cascade_diagram, exact_diagram) = diagram_texts(m);
    let cascade_red = cascade_diagram.parse::<Diagram>()?.reduce()?;
    let exact_red = exact_diagram.parse::<Diagram>()?.reduce()?;
    let (cascade_pt, exact_pt) = (cascade_red.pulse_tf()?, exact_red.pulse_tf()?);
    let cascade_from_diagram = cascade_pt.to_tf(&[])?;
    let exact_from_diagram = exact_pt.to_tf(&[])?;
    let diagram_deviation = deviation(&cascade_from_diagram, &cascade_w_over_ea)
        .max(deviation(&exact_from_diagram, &exact_w_over_ea));
    Ok(ProblemB3 {
        cascade_reduction: cascade_pt.to_string(),
        cascade_reduction_form: cascade_pt.to_expr(),
        exact_reduction: exact_pt.to_string(),
        exact_reduction_form: exact_pt.to_expr(),
        cascade_diagram,
        exact_diagram,
        cascade_from_diagram,
        exact_from_diagram,
        diagram_deviation,
        cascade_poles: poles2(&cascade_w_over_ea),
        exact_poles: exact.poles,
        cascade_w_over_ea,
        cascade_ia_over_ea,
        cascade_w_over_ea_sym,
        exact_w_over_ea,
        step_cascade,
        step_exact,
        max_step_difference,
        explanation: EXPLANATION,
        is_seed_motor: *m == DcMotor::default(),
    })
}

impl ProblemB3 {
    /// Every number of B-3 by name, with its golden id.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{project, DcMotor};
    /// let qs = project::b3(&DcMotor::default())?.quantities();
    /// assert!(!qs.is_empty() && qs.iter().all(|q| q.value.is_finite()));
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn quantities(&self) -> Vec<Quantity> {
        let id = "000.B3.cascade_vs_exact";
        let tex = self.cascade_w_over_ea_sym.to_expr();
        let (num, den) = tf_values(&self.cascade_w_over_ea);
        let mut v = vec![
            with_seed_text(
                Quantity::new(id, "B3.cascade_W_over_Ea.num", tex.clone(), num),
                self.is_seed_motor,
                "the transfer functions are not the same",
                true,
                Some("the seed argues it in words; the numbers here show it"),
            ),
            Quantity::new(id, "B3.cascade_W_over_Ea.den", tex, den),
        ];
        for (name, poles) in
            [("B3.cascade_pole", &self.cascade_poles), ("B3.exact_pole", &self.exact_poles)]
        {
            for (i, p) in poles.iter().enumerate() {
                v.push(Quantity::plain(
                    id,
                    &format!("{name}{}", i + 1),
                    Value::Complex { re: p.re, im: p.im },
                ));
            }
        }
        for (name, tex, g) in [
            ("B3.diagram_cascade", &self.cascade_reduction_form, &self.cascade_from_diagram),
            ("B3.diagram_exact", &self.exact_reduction_form, &self.exact_from_diagram),
        ] {
            let (num, den) = tf_values(g);
            v.push(Quantity::new(id, &format!("{name}.num"), tex.clone(), num));
            v.push(Quantity::new(id, &format!("{name}.den"), tex.clone(), den));
        }
        v.push(Quantity::new(
            id,
            "B3.max_step_difference",
            relative_difference(),
            Value::Real(self.max_step_difference),
        ));
        v
    }
}

/// `|ω_m^c(k) - ω_m(k)|_max / |ω_m(k)|_max`, the cascade's largest step
/// difference relative to the peak.
fn relative_difference() -> Expr {
    let k = || vec![Expr::symbol("k")];
    let most =
        |e: Expr| Expr::script(Expr::fenced(Fence::Bars, e), Some(Expr::symbol("max")), None);
    let cascade = Expr::script(Expr::symbol("omega_m"), None, Some(Expr::symbol("c")));
    let diff =
        Expr::sum(vec![Expr::apply_expr(cascade, k()), Expr::apply("omega_m", k()).negate()]);
    Expr::frac(most(diff), most(Expr::apply("omega_m", k())))
}
