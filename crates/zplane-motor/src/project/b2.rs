//! Problem B-2: the blocks of Fig. 4 and the exact pulse transfer functions.
//!
//! Z-transforming equation (4) gives the electrical block
//! `I_a/(E_a - K_e Ω_m) = B_1 z^-1/(1 - A_1 z^-1)` with `A_1 = C_2T/ω_n^2`,
//! `B_1 = C_1T/(L_p ω_n^2)`; eliminating `E_a - K_e Ω_m` from (5) gives the
//! mechanical block
//! `Ω_m/I_a = (L_p ω_n/K_e)(B_ωe1 + B_ωe2 z^-1)/(B_ie (1 - z^-1))` with
//! `B_ie = C_1T/ω_n`, `B_ωe1 = C_3T`, `B_ωe2 = (C_1T^2 - C_2T C_3T)/ω_n^2`,
//! that is `(b_0 + b_1 z^-1)/(1 - z^-1)` with `b_0 = Γ_2/Γ_1` and
//! `b_1 = Φ_21 - Γ_2 Φ_11/Γ_1`. Closing the back-EMF loop `-K_e Ω_m` around
//! the two blocks gives the exact ZOH pulse transfer functions of the motor,
//! `c (zI - Φ)^{-1} Γ`, again: the check of the block split.
//!
//! # References
//! Seed 000, Problem B-2, steps 1–3 and Fig. 4; golden records `000.B2.*`.

use num_complex::Complex64;
use zplane_poly::Poly;
use zplane_sym::RatFn;
use zplane_tf::{Tf, Z};

use super::b1::{ProblemB1, b1, with_seed};
use super::num::{tf_values, z_domain};
use super::symbols::MotorSymbols;
use crate::prose::m::{call, eq, exp, frac, n, one_minus, pow, pr, s, sub, sum};
use crate::{DcMotor, MotorError, Quantity, Value};
use zplane_poly::expr::Expr;

/// Problem B-2: the coefficients of Fig. 4, its blocks, and the pulse
/// transfer functions of the whole motor.
///
/// # Examples
/// ```
/// use zplane_motor::{project, DcMotor};
/// let b = project::b2(&DcMotor::default())?;
/// // The DC gain of the speed is 1/K_e.
/// assert!((b.w_over_ea.dc_gain().unwrap() - 1.0 / 0.14).abs() < 1e-9);
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
#[derive(Debug, Clone)]
pub struct ProblemB2 {
    /// `A_1 = C_2T/ω_n^2 = Φ_11`: the pole of the electrical block.
    pub a1: f64,
    /// `B_1 = C_1T/(L_p ω_n^2) = Γ_1`: the gain of the electrical block.
    pub b1: f64,
    /// `A_1` in the symbols of [`MotorSymbols`](super::MotorSymbols).
    pub a1_sym: RatFn,
    /// `B_1`, symbolic.
    pub b1_sym: RatFn,
    /// The electrical block `I_a/(E_a - K_e Ω_m) = B_1/(z - A_1)`
    /// (`B_1 z^-1/(1 - A_1 z^-1)`); the exam's `NSD(z)`.
    pub electrical: Tf<Z, f64>,
    /// The electrical block, symbolic.
    pub electrical_sym: Tf<Z, RatFn>,
    /// `L_p ω_n/K_e`, the gain in front of the mechanical block.
    pub lp_wn_over_ke: f64,
    /// `B_ie = C_1T/ω_n`.
    pub b_ie: f64,
    /// `B_ωe1 = C_3T`.
    pub b_we1: f64,
    /// `B_ωe2 = (C_1T^2 - C_2T C_3T)/ω_n^2`.
    pub b_we2: f64,
    /// `b_0 = Γ_2/Γ_1`, the first numerator coefficient of `Ω_m/I_a`.
    pub w_b0: f64,
    /// `b_1 = Φ_21 - Γ_2 Φ_11/Γ_1`, the second.
    pub w_b1: f64,
    /// The mechanical block `Ω_m/I_a = (b_0 z + b_1)/(z - 1)`.
    pub mechanical: Tf<Z, f64>,
    /// The mechanical block, symbolic.
    pub mechanical_sym: Tf<Z, RatFn>,
    /// `I_a/E_a` of Fig. 4 with the back-EMF loop closed.
    pub ia_over_ea: Tf<Z, f64>,
    /// `Ω_m/E_a` of Fig. 4 with the back-EMF loop closed.
    pub w_over_ea: Tf<Z, f64>,
    /// `I_a/E_a`, symbolic: `Γ_1 (z - 1)/(z^2 - 2 E C z + E^2)` (the
    /// determinant `E^2 = e^{-2ζω_n T}` of `Φ` by Liouville's formula).
    pub ia_over_ea_sym: Tf<Z, RatFn>,
    /// `Ω_m/E_a`, symbolic: `(C_3T z + β)/(K_e (z^2 - 2 E C z + E^2))` with
    /// `β = E^2 - E C + ζ ω_n E S`.
    pub w_over_ea_sym: Tf<Z, RatFn>,
    /// `I_a/E_a` from the matrix exponential, `[1, 0] (zI - Φ)^{-1} Γ`.
    pub ia_over_ea_expm: Tf<Z, f64>,
    /// `Ω_m/E_a` from the matrix exponential.
    pub w_over_ea_expm: Tf<Z, f64>,
    /// The poles of the motor's pulse transfer functions.
    pub poles: [Complex64; 2],
    /// The largest coefficient difference between Fig. 4 with its loop
    /// closed and the matrix exponential, relative to the largest coefficient.
    pub loop_deviation: f64,
    /// B-1, on which this problem builds.
    pub b1_problem: ProblemB1,
}

fn tf_sym(num: Vec<RatFn>, den: Vec<RatFn>, z: &Z) -> Result<Tf<Z, RatFn>, MotorError> {
    Ok(Tf::try_new(Poly::from_descending(num), Poly::from_descending(den), z.clone())?)
}

fn tf_num(num: Vec<f64>, den: Vec<f64>, z: &Z) -> Result<Tf<Z, f64>, MotorError> {
    Ok(Tf::try_new(Poly::from_descending(num), Poly::from_descending(den), z.clone())?)
}

/// The largest coefficient difference of two functions with the same degrees,
/// relative to the largest coefficient of `b`.
pub(crate) fn deviation(a: &Tf<Z, f64>, b: &Tf<Z, f64>) -> f64 {
    let (an, ad, bn, bd) = (
        a.num().to_descending(),
        a.den().to_descending(),
        b.num().to_descending(),
        b.den().to_descending(),
    );
    if an.len() != bn.len() || ad.len() != bd.len() {
        return f64::INFINITY;
    }
    let scale = bn.iter().chain(&bd).fold(0.0f64, |m, x| m.max(x.abs()));
    an.iter().zip(&bn).chain(ad.iter().zip(&bd)).fold(0.0, |m, (x, y)| m.max((x - y).abs() / scale))
}

/// Problem B-2 for the motor.
///
/// # Errors
/// As [`b1`].
///
/// # Examples
/// Golden `000.B2.A1_B1` and `000.B2.W_over_Ia`; the exam's `NSD(z)`:
/// ```
/// use zplane_motor::{project, DcMotor};
/// let b = project::b2(&DcMotor::default())?;
/// assert_eq!(format!("{:.4}", b.electrical.zinv()), "0.04372 z^-1/(1 - 0.8805z^-1)");
/// assert!((b.w_b0 - 0.9531131267).abs() < 1e-9);
/// assert!(b.loop_deviation < 1e-12);
/// # Ok::<(), zplane_motor::MotorError>(())
/// ```
pub fn b2(m: &DcMotor) -> Result<ProblemB2, MotorError> {
    b2_with(m, b1(m)?)
}

/// Problem B-2 on the motor's B-1, which the result keeps (`b1_problem`).
pub(crate) fn b2_with(m: &DcMotor, p: ProblemB1) -> Result<ProblemB2, MotorError> {
    crate::runs::record("B-2");
    let sy = MotorSymbols::new();
    let z = z_domain(&m.t)?;
    let ke = m.get_f64(crate::ParamName::Ke);
    let lp = m.get_f64(crate::ParamName::Lp);
    let (ph, g) = (p.phi_matrix, p.gamma);
    let (a1, b1v) = (ph[0][0], g[0]);
    let w_b0 = g[1] / g[0];
    let w_b1 = ph[1][0] - g[1] * ph[0][0] / g[0];
    let wn = p.omega_n;
    let lp_wn_over_ke = lp * wn / ke;
    let b_ie = p.c1t / wn;
    let b_we1 = p.c3t;
    let b_we2 = (p.c1t * p.c1t - p.c2t * p.c3t) / (wn * wn);

    let (phs, gs) = (&p.phi_sym, &p.gamma_sym);
    let a1_sym = phs[0][0].clone();
    let b1_sym = gs[0].clone();
    // The ZOH numerator of ω_n^2/(s^2 + 2ζω_n s + ω_n^2) is C_3T z + β with
    // β = E^2 - E C + ζω_n E S; Ω_m/E_a = (C_3T z + β)/(K_e (z^2 - 2EC z + E^2)) and
    // Ω_m/I_a = (Ω_m/E_a)/(I_a/E_a) = (C_3T + β z^-1)/(K_e Γ_1 (1 - z^-1)).
    // The same numbers as Φ_21 - Γ_2 Φ_11/Γ_1, in closed form (cos^2 + sin^2 = 1
    // is used, which the rational-function algebra cannot do by itself).
    let pc = &p.pieces;
    let sigma_sym = &sy.zeta * &sy.omega_n;
    let beta_sym =
        &(&pc.e_sym.pow(2) - &(&pc.e_sym * &pc.c_sym)) + &(&(&sigma_sym * &pc.e_sym) * &pc.s_sym);
    let ke_g1 = &sy.ke * &gs[0];
    let w_b0_sym = &p.c3t_sym / &ke_g1;
    let w_b1_sym = &beta_sym / &ke_g1;
    let one = RatFn::one_value();

    let electrical = tf_num(vec![b1v], vec![1.0, -a1], &z)?;
    let electrical_sym = tf_sym(vec![b1_sym.clone()], vec![one.clone(), -a1_sym.clone()], &z)?;
    let mechanical = tf_num(vec![w_b0, w_b1], vec![1.0, -1.0], &z)?;
    let mechanical_sym =
        tf_sym(vec![w_b0_sym.clone(), w_b1_sym.clone()], vec![one.clone(), -one.clone()], &z)?;

    // Fig. 4 with the loop closed: den = (z - A_1)(z - 1) + K_e B_1 (b_0 z + b_1).
    let den = vec![1.0, -(1.0 + a1) + ke * b1v * w_b0, a1 + ke * b1v * w_b1];
    let ia_over_ea = tf_num(vec![b1v, -b1v], den.clone(), &z)?;
    let w_over_ea = tf_num(vec![b1v * w_b0, b1v * w_b1], den, &z)?;

    // The matrix exponential: c (zI - Φ)^{-1} Γ by the adjugate.
    let (e, eg) = (&p.expm.phi, &p.expm.gamma);
    let tr = e[0][0] + e[1][1];
    let det = e[0][0] * e[1][1] - e[0][1] * e[1][0];
    let ia_over_ea_expm =
        tf_num(vec![eg[0], e[0][1] * eg[1] - e[1][1] * eg[0]], vec![1.0, -tr, det], &z)?;
    let w_over_ea_expm =
        tf_num(vec![eg[1], e[1][0] * eg[0] - e[0][0] * eg[1]], vec![1.0, -tr, det], &z)?;
    let loop_deviation =
        deviation(&ia_over_ea, &ia_over_ea_expm).max(deviation(&w_over_ea, &w_over_ea_expm));

    // Symbolically: the trace of Φ, and det Φ = e^{tr(A) T} = E^2.
    let tr_sym = &phs[0][0] + &phs[1][1];
    let e_atom = RatFn::exp(-(&(&sy.t * &sy.omega_n) * &sy.zeta));
    let det_sym = e_atom.pow(2);
    let den_sym = vec![one.clone(), -tr_sym, det_sym];
    let ia_num = vec![gs[0].clone(), &(&phs[0][1] * &gs[1]) - &(&phs[1][1] * &gs[0])];
    let w_num = vec![&p.c3t_sym / &sy.ke, &beta_sym / &sy.ke];
    let ia_over_ea_sym = tf_sym(ia_num, den_sym.clone(), &z)?;
    let w_over_ea_sym = tf_sym(w_num, den_sym, &z)?;

    // The poles from the closed form: z = e^{(-σ ± jω_d) T} (or real pairs).
    let t = m.get_f64(crate::ParamName::T);
    let sigma = p.zeta * p.omega_n;
    let poles = match p.damping {
        super::Damping::Under => {
            let r = (-sigma * t).exp();
            [Complex64::from_polar(r, -p.omega_d * t), Complex64::from_polar(r, p.omega_d * t)]
        }
        _ => [
            Complex64::new((-(sigma + p.omega_d) * t).exp(), 0.0),
            Complex64::new((-(sigma - p.omega_d) * t).exp(), 0.0),
        ],
    };

    Ok(ProblemB2 {
        a1,
        b1: b1v,
        a1_sym,
        b1_sym,
        electrical,
        electrical_sym,
        lp_wn_over_ke,
        b_ie,
        b_we1,
        b_we2,
        w_b0,
        w_b1,
        mechanical,
        mechanical_sym,
        ia_over_ea,
        w_over_ea,
        ia_over_ea_sym,
        w_over_ea_sym,
        ia_over_ea_expm,
        w_over_ea_expm,
        poles,
        loop_deviation,
        b1_problem: p,
    })
}

impl ProblemB2 {
    /// Every number of B-2 by name, with its golden id and the seed's value.
    ///
    /// # Examples
    /// ```
    /// use zplane_motor::{project, DcMotor};
    /// let qs = project::b2(&DcMotor::default())?.quantities();
    /// assert!(!qs.is_empty() && qs.iter().all(|q| q.value.is_finite()));
    /// # Ok::<(), zplane_motor::MotorError>(())
    /// ```
    #[must_use]
    pub fn quantities(&self) -> Vec<Quantity> {
        let sm = self.b1_problem.is_seed_motor;
        let r = Value::Real;
        let mut v = vec![
            with_seed(
                Quantity::new("000.B2.A1_B1", "B2.A1", frac(s("C_2T"), wn2()), r(self.a1)),
                sm,
                "0.8805",
                None,
            ),
            with_seed(
                Quantity::new(
                    "000.B2.A1_B1",
                    "B2.B1",
                    frac(s("C_1T"), pr(vec![s("L_p"), wn2()])),
                    r(self.b1),
                ),
                sm,
                "0.0437",
                None,
            ),
        ];
        let mech = [
            (
                "B2.Lp_wn_over_Ke",
                frac(pr(vec![s("L_p"), s("omega_n")]), s("K_e")),
                self.lp_wn_over_ke,
            ),
            ("B2.Bie", frac(s("C_1T"), s("omega_n")), self.b_ie),
            ("B2.Bwe1", s("C_3T"), self.b_we1),
            (
                "B2.Bwe2",
                frac(sub(pow(s("C_1T"), 2), pr(vec![s("C_2T"), s("C_3T")])), wn2()),
                self.b_we2,
            ),
        ];
        for (name, tex, x) in mech {
            v.push(Quantity::new("000.B2.mech_block_params", name, tex, r(x)));
        }
        v.push(Quantity::new(
            "000.B2.W_over_Ia",
            "B2.W_over_Ia.b0",
            eq(
                frac(s("Gamma_2"), s("Gamma_1")),
                frac(pr(vec![s("L_p"), wn2(), s("C_3T")]), pr(vec![s("K_e"), s("C_1T")])),
            ),
            r(self.w_b0),
        ));
        v.push(Quantity::new(
            "000.B2.W_over_Ia",
            "B2.W_over_Ia.b1",
            sub(s("Phi_21"), frac(pr(vec![s("Gamma_2"), s("Phi_11")]), s("Gamma_1"))),
            r(self.w_b1),
        ));
        for (id, name, g, gs) in [
            ("000.B2.Ea_to_Ia_tf", "B2.Ia_over_Ea", &self.ia_over_ea, &self.ia_over_ea_sym),
            ("000.B2.Ea_to_W_tf", "B2.W_over_Ea", &self.w_over_ea, &self.w_over_ea_sym),
        ] {
            let (num, den) = tf_values(g);
            let form = gs.to_expr();
            v.push(Quantity::new(id, &format!("{name}.num"), form.clone(), num));
            v.push(Quantity::new(id, &format!("{name}.den"), form, den));
        }
        let under = self.b1_problem.damping == super::Damping::Under;
        for (i, (p, minus)) in self.poles.iter().zip([true, false]).enumerate() {
            // e^{(-ζω_n ∓ jω_n sqrt(1 - ζ^2)) T}, or ∓ ω_n sqrt(ζ^2 - 1) when overdamped.
            let (root, j) = if under {
                (call("sqrt", one_minus(pow(s("zeta"), 2))), vec![s("j")])
            } else {
                (call("sqrt", sub(pow(s("zeta"), 2), n(1))), vec![])
            };
            let spread = pr([j, vec![s("omega_n"), root]].concat());
            let spread = if minus { spread.negate() } else { spread };
            let rate = sum(vec![pr(vec![s("zeta"), s("omega_n")]).negate(), spread]);
            let tex = exp(pr(vec![rate, s("T")]));
            v.push(Quantity::new(
                "000.B2.Ea_to_W_tf",
                &format!("B2.pole{}", i + 1),
                tex,
                Value::Complex { re: p.re, im: p.im },
            ));
        }
        v
    }
}

/// `ω_n^2`.
fn wn2() -> Expr {
    pow(s("omega_n"), 2)
}
