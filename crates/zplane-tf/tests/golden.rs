//! The seeds' transfer-function results against the golden file.
//!
//! Every number here comes from `seed-golden.md` (record id in the comment) or
//! from the seeds' own inputs; where a seed prints another value, the comment
//! says so.

use zplane_poly::{Poly, Q, coeff::f64_to_q};
use zplane_tf::{
    BodeOptions, BodeStyle, SamplePeriod, Sign, Tf, TfError, W, Z, direct_design, feedback,
    feedforward_inverse, first_order_loop,
};

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

#[track_caller]
fn assert_close(a: f64, b: f64, rel: f64) {
    assert!(close(a, b, rel), "{a} vs {b} (rel {rel})");
}

/// Compares the coefficients (highest power first) of `p` with golden values.
#[track_caller]
fn assert_coeffs(p: &Poly<f64>, want: &[f64], rel: f64) {
    let got = p.to_descending();
    assert_eq!(got.len(), want.len(), "{p:?} vs {want:?}");
    let scale = want.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for (g, w) in got.iter().zip(want) {
        assert!((g - w).abs() <= rel * scale, "{p:?} vs {want:?}");
    }
}

fn q(x: f64) -> Q {
    f64_to_q(x).unwrap()
}

// ------------------------------------------------------------------ textbook

/// Example 4.3.3 (golden `002.4.3.3`): G = a/(s(s+a)), H = 1/s, a = 2, T = 0.1.
#[test]
fn example_4_3_3_closed_loop() {
    let t = Z::new(0.1);
    let p = (-0.2f64).exp();
    let g = Tf::new(
        Poly::from_descending([1.0 - p, 0.0]),
        Poly::from_descending([1.0, -(1.0 + p), p]),
        t.clone(),
    );
    let h = Tf::new(Poly::from_descending([1.0, 0.0]), Poly::from_descending([1.0, -1.0]), t);
    let y = feedback(&g, &h, Sign::Negative).unwrap();
    assert_coeffs(y.num(), &[0.1812692469, -0.1812692469, 0.0], 1e-9);
    assert_coeffs(y.den(), &[1.0, -2.637461506, 2.637461506, -0.8187307531], 1e-9);
}

/// The same example exactly, with e^{-aT} as an exact rational `p`: the result
/// is the golden closed form `(1-p) z (z-1)/((z-1)^2 (z-p) + z^2 (1-p))`, and
/// the seed's printed numerator, which has an extra factor `(z - p)`, is not.
#[test]
fn example_4_3_3_exact_and_the_seed_slip() {
    let t = Z::new(0.1);
    let p = q((-0.2f64).exp());
    let one = Q::from_integer(1.into());
    let zero = Q::from_integer(0.into());
    let g = Tf::new(
        Poly::from_descending([one.clone() - p.clone(), zero.clone()]),
        Poly::from_roots(&[one.clone(), p.clone()]),
        t.clone(),
    );
    let h = Tf::new(
        Poly::from_descending([one.clone(), zero.clone()]),
        Poly::linear_root(one.clone()),
        t.clone(),
    );
    let y = feedback(&g, &h, Sign::Negative).unwrap();
    let z = Poly::<Q>::x();
    let zm1 = Poly::linear_root(one.clone());
    let zmp = Poly::linear_root(p.clone());
    let den = &(&zm1 * &zm1) * &zmp + (&z * &z).scale(&(one.clone() - p.clone()));
    let golden = Tf::new((&z * &zm1).scale(&(one.clone() - p.clone())), den.clone(), t.clone());
    assert_eq!(y, golden);
    let seed = Tf::new(&(&z * &zm1).scale(&(one - p)) * &zmp, den, t);
    assert_ne!(y, seed);
}

/// Example 4.3.4 (golden `002.4.3.4`): G = z/(z - e^{-T}), H = z/(z - 1), T = 0.1.
#[test]
fn example_4_3_4_closed_loop() {
    let t = Z::new(0.1);
    let e = (-0.1f64).exp();
    let g = Tf::new(Poly::from_descending([1.0, 0.0]), Poly::from_descending([1.0, -e]), t.clone());
    let h = Tf::new(Poly::from_descending([1.0, 0.0]), Poly::from_descending([1.0, -1.0]), t);
    let y = feedback(&g, &h, Sign::Negative).unwrap();
    assert_coeffs(y.num(), &[0.5, -0.5, 0.0], 1e-9);
    assert_coeffs(y.den(), &[1.0, -0.952418709, 0.452418709], 1e-9);
}

/// Example 4.7.1 with the seed's rounded coefficients (golden `002.4.7.1.Gw`):
/// the seed's 1.9989 is 0.1903/0.0952, and its `(1 + w)` is `1 + 1.0004w`
/// rounded to four digits.
#[test]
fn example_4_7_1_rounded() {
    let g = Tf::<Z, Q>::parse("0.1903/(z - 0.9048)", Z::new(0.1)).unwrap();
    let gw = g.to_w_tustin();
    let tc = BodeOptions { style: BodeStyle::TimeConstant, ..Default::default() };
    let bf = gw.bode_form_with(tc).unwrap();
    // Exactly 0.1903 · 20/(20 · 0.0952) = 1903/952.
    assert_eq!(bf.low_frequency_gain().to_string(), "1903/952");
    assert_eq!(format!("{bf:.5}"), "1.9989 · (1 - 0.05w)/(1 + 1.0004w)");
    assert_eq!(gw.to_z().unwrap(), g);
}

/// Example 4.7.1 exactly (golden `002.4.7.1.Gz`, `002.4.7.1.Gw`):
/// `2(1 - e^{-0.1})/(z - e^{-0.1})` maps to `2(1 - 0.05w)/(1 + 1.000833w)` with
/// the DC gain exactly 2 (the seed writes `e^T` for `e^{-T}`).
#[test]
fn example_4_7_1_exact() {
    let p = q((-0.1f64).exp());
    let two = Q::from_integer(2.into());
    let one = Q::from_integer(1.into());
    let g =
        Tf::new(Poly::constant(two.clone() * (one - p.clone())), Poly::linear_root(p), Z::new(0.1));
    assert_close(zplane_poly::coeff::q_to_f64(&g.gain()), 0.1903251639, 1e-9);
    let gw = g.to_w_tustin();
    let tc = BodeOptions { style: BodeStyle::TimeConstant, ..Default::default() };
    let bf = gw.bode_form_with(tc).unwrap();
    assert_eq!(bf.low_frequency_gain(), &two);
    assert_eq!(format!("{bf:.7}"), "2 · (1 - 0.05w)/(1 + 1.000833w)");
    assert_close(1.0 / bf.poles()[0].value.re.abs(), 1.000833194, 1e-9);
    // The golden w-polynomials, normalised to a monic denominator.
    let gf = gw.to_f64();
    let d0 = 0.0952418709;
    assert_coeffs(gf.den(), &[1.0, 0.09516258196 / d0], 1e-9);
    assert_coeffs(gf.num(), &[-0.009516258196 / d0, 0.1903251639 / d0], 1e-9);
    // And back, exactly.
    assert_eq!(gw.to_z().unwrap(), g);
}

// ------------------------------------------------------------------ exam

const T: f64 = 0.0002;
// Golden `001.NSD`: A1, B1 of the exact 2-state ZOH (taken as inputs; c2d is
// another module's job).
const A1: f64 = 0.880492433;
const B1: f64 = 0.043720641;

fn nsd() -> Tf<Z> {
    // NSD(z) = B1 z^-1/(1 - A1 z^-1) = B1/(z - A1), exam (1.1).
    Tf::new(Poly::constant(B1), Poly::from_descending([1.0, -A1]), Z::new(T))
}

fn k_lp() -> f64 {
    // Golden `001.P1.K`: K = 1 - e^{-BW T}, BW = 2π·100 rad/s.
    1.0 - (-2.0 * std::f64::consts::PI * 100.0 * T).exp()
}

fn c_lp() -> Tf<Z> {
    direct_design(&nsd(), &first_order_loop(k_lp(), Z::new(T))).unwrap()
}

fn c_db() -> Tf<Z> {
    direct_design(&nsd(), &Tf::parse("z^-1", Z::new(T)).unwrap()).unwrap()
}

#[test]
fn exam_p1_pi_by_direct_design() {
    assert_close(k_lp(), 0.1180886217, 1e-9);
    let c = c_lp();
    // Golden `001.P1.CLP`: [2.700981024, 0.880492433, 1]; the seed prints 2.7010 (z - 0.8805)/(z - 1).
    assert_close(c.gain(), 2.700981024, 1e-8);
    assert_close(c.zeros().unwrap()[0].value.re, 0.880492433, 1e-9);
    assert_close(c.poles().unwrap()[0].value.re, 1.0, 1e-12);
    assert_eq!(format!("{:.4}", c.zpk().unwrap()), "2.7010 (z - 0.8805)/(z - 1)");
    // The loop it closes is the desired first-order filter.
    let loop_tf = feedback(&(&c * &nsd()), &Tf::one(Z::new(T)), Sign::Negative).unwrap();
    let m = loop_tf.minreal(zplane_poly::Tol { abs: 1e-9, rel: 1e-9 }).unwrap();
    assert_eq!(m.tf.den().degree(), Some(1));
    // The closed loop's DC gain is 1 (integrator in the loop); minreal
    // changes the function at z = 1 by at most |z_i - p_i| / |1 - z_i| per
    // cancelled pair (its documented bound), plus rounding.
    let one = num_complex::Complex64::new(1.0, 0.0);
    let bound: f64 =
        m.cancelled.iter().map(|c| (c.zero - c.pole).norm() / (one - c.zero).norm()).sum();
    assert_close(m.tf.dc_gain().unwrap(), 1.0, bound + 1e-13);
}

#[test]
fn exam_p2_deadbeat() {
    let c = c_db();
    // Golden `001.P2.Cdb`: [22.87249174, 0.880492433, 1].
    assert_close(c.gain(), 22.87249174, 1e-8);
    assert_eq!(format!("{:.4}", c.zpk().unwrap()), "22.8725 (z - 0.8805)/(z - 1)");
}

#[test]
fn exam_p3_unity_closed_loop_is_impossible() {
    // Exam problem 3: G_dr(z) = 1 leads to 1 = 0.
    let e = direct_design(&nsd(), &Tf::one(Z::new(T))).unwrap_err();
    assert_eq!(e, TfError::UnityClosedLoop);
    assert!(e.to_string().contains("1 = 0"));
    // Exam (4.3): the exact inverse NSD^-1 = (z - A1)/B1 is not causal.
    assert!(!nsd().inv().is_causal());
}

#[test]
fn exam_p4_feedforward() {
    let (cff, d) = feedforward_inverse(&nsd()).unwrap();
    assert_eq!(d, 1);
    // Golden `001.P4.CFF`: [22.87249174, 0.880492433]. The seed prints 22.8833,
    // which is 1/0.0437 (B1 rounded to three digits):
    assert_close(cff.gain(), 22.87249174, 1e-8);
    assert_close(1.0 / 0.0437, 22.8833, 1e-5);
    assert_eq!(format!("{:.4}", cff.zpk().unwrap()), "22.8725 (z - 0.8805)/z");
    assert_eq!(format!("{:.6}", cff.zinv()), "22.8725 (1 - 0.880492z^-1)");
    // Exam (4.8) as a difference equation: e_a(k) = (1/B1) [i*(k) - A1 i*(k-1)].
    let de = cff.difference_equation().unwrap().with_names("e_a", "i*");
    assert_eq!(format!("{de:.6}"), "e_a(k) = 22.8725 [i*(k) - 0.880492 i*(k-1)]");
}

/// Exam (5.6) (golden `001.P5.db_dist_w`): the seed's denominator factor
/// (w/10000 - 1) is a sign slip for (w/10000 + 1), and the constant in the
/// seed's notation is negative.
#[test]
fn exam_p5_deadbeat_disturbance_in_w() {
    let d = feedback(&nsd(), &c_db(), Sign::Negative).unwrap();
    let dw = d.to_w_tustin();
    assert_eq!(dw.w_scale().unwrap().exact().unwrap().to_string(), "10000");
    let bf = dw.bode_form().unwrap();
    assert_close(*bf.low_frequency_gain(), 7.316798779e-05, 1e-7);
    assert_close(bf.corner_gain(), -7.316798779e-05, 1e-7);
    assert_eq!(bf.w_power(), 1);
    assert_close(bf.zeros()[0].value.re, 10000.0, 1e-9);
    let mut poles: Vec<f64> = bf.poles().iter().map(|r| r.value.re).collect();
    poles.sort_by(f64::total_cmp);
    assert_close(poles[0], -10000.0, 1e-6);
    assert_close(poles[1], -635.5120864, 1e-8);
    assert_eq!(format!("{bf:.5}"), "-7.3168e-05 · w (w/10000 - 1)/((w/10000 + 1)(w/635.51 + 1))");
    // The closed form of the golden file: B1 T/(1 - A1).
    assert_close(B1 * T / (1.0 - A1), 7.316798779e-05, 1e-8);
}

/// Exam (5.8) (golden `001.P5.pi_dist_w`): the seed's (w/635.51 - 1) is a sign
/// slip for (w/635.51 + 1); its gain 6.1961e-04 is 6.1960e-04.
#[test]
fn exam_p5_pi_disturbance_in_w() {
    let d = feedback(&nsd(), &c_lp(), Sign::Negative).unwrap();
    let bf_owner = d.to_w_tustin();
    let bf = bf_owner.bode_form().unwrap();
    assert_close(*bf.low_frequency_gain(), 0.0006196023523, 1e-7);
    let mut poles: Vec<f64> = bf.poles().iter().map(|r| r.value.re).collect();
    poles.sort_by(f64::total_cmp);
    assert_close(poles[0], -635.5120864, 1e-8);
    assert_close(poles[1], -627.4930003, 1e-8);
    assert_eq!(format!("{bf:.5}"), "-6.1960e-04 · w (w/10000 - 1)/((w/635.51 + 1)(w/627.49 + 1))");
    // Golden z-domain form: num [B1, -B1], den [1, -1.762403811, 0.7765162952].
    assert_coeffs(d.num(), &[0.043720641, -0.043720641], 1e-8);
    assert_coeffs(d.den(), &[1.0, -1.762403811, 0.7765162952], 1e-8);
}

/// The same disturbance function computed by hand algebra over floats keeps
/// near-common factors; the Bode form shows them unsimplified, and `minreal`
/// reports and removes them.
#[test]
fn exam_p5_unsimplified_then_minreal() {
    let one = Tf::one(Z::new(T));
    let by_hand = &nsd() / &(&one + &(&c_db() * &nsd()));
    // The common factor is (z - A1) against a double pole at A1, which floats
    // resolve only to about sqrt(ε) ≈ 1e-8: hence the tolerance.
    let m = by_hand.minreal(zplane_poly::Tol { abs: 1e-6, rel: 1e-6 }).unwrap();
    assert_eq!(m.cancelled.len(), 1);
    assert!((m.cancelled[0].pole.re - A1).abs() < 1e-6);
    let reduced = feedback(&nsd(), &c_db(), Sign::Negative).unwrap();
    assert_eq!(m.tf.den().degree(), reduced.den().degree());
    for (a, b) in m.tf.den().coeffs().iter().zip(reduced.den().coeffs()) {
        assert!((a - b).abs() < 1e-6);
    }
    let shown = format!("{:.5}", by_hand.to_w_tustin().bode_form().unwrap());
    assert!(shown.matches("(w/635.51 + 1)").count() >= 1, "{shown}");
    assert!(
        shown.len() > "-7.3168e-05 · w (w/10000 - 1)/((w/10000 + 1)(w/635.51 + 1))".len(),
        "{shown}"
    );
}

/// Exam (6.1)'s complex-pair notation on the golden poles of `001.P6.db_track_w`.
#[test]
fn exam_p6_complex_pairs() {
    // I/I* with R_hat = 4 Rp: golden z-domain num [1.187994709, -0.7271220098],
    // den [1, -0.6924977239, 0.1533704233].
    let g = Tf::new(
        Poly::from_descending([1.187994709, -0.7271220098]),
        Poly::from_descending([1.0, -0.6924977239, 0.1533704233]),
        Z::new(T),
    );
    let gw = g.to_w_tustin();
    let pairs = BodeOptions { complex: zplane_tf::ComplexFactors::Pairs, ..Default::default() };
    let bf = gw.bode_form_with(pairs).unwrap();
    // Golden: Kb = 1 up to the rounding of the printed coefficients, seed notation -1.
    assert_close(*bf.low_frequency_gain(), 1.0, 1e-8);
    assert_eq!(
        format!("{bf:.5}"),
        "-(w/10000 - 1)(w/2406.5 + 1)/((w/(4586.6+1982.6i) + 1)(w/(4586.6-1982.6i) + 1))"
    );
}

// ------------------------------------------------------------------ motor project

fn motor_q(s: &str) -> Q {
    let p: Poly<Q> = s.parse().unwrap();
    p.coeff(0)
}

/// Seed 000, problem A-1 (golden `000.A1.*`), from the motor parameters exactly.
#[test]
fn motor_a1_forms() {
    let (kt, t, jm) = (motor_q("0.14"), motor_q("0.0002"), motor_q("0.000015"));
    let two = Q::from_integer(2.into());
    let zt = Z::with_period(SamplePeriod::try_exact(t.clone()).unwrap());
    let k_theta = &kt * &t * &t / (&two * &jm);
    let k_omega = &kt * &t / &jm;
    assert_eq!(k_theta.to_string(), "7/37500"); // golden 000.A1.KT_T2_over_2Jm
    assert_eq!(k_omega.to_string(), "28/15"); // golden 000.A1.KT_T_over_Jm
    let omega = Tf::new(
        Poly::constant(k_omega),
        Poly::from_descending([Q::from_integer(1.into()), -Q::from_integer(1.into())]),
        zt.clone(),
    );
    // Step 11: Θ/W = (T/2)(1 + z^-1)/(1 - z^-1); Θ/I_a = Θ/W · W/I_a.
    let theta_w = Tf::<Z, Q>::parse("0.0001 (1 + z^-1)/(1 - z^-1)", zt.clone()).unwrap();
    let theta = &theta_w * &omega;
    // Golden 000.A1.theta_Ia_tf: num [1.8667e-4, 1.8667e-4], den [1, -2, 1].
    assert_eq!(theta.to_string(), "(7/37500 z + 7/37500)/(z^2 - 2z + 1)");
    assert_eq!(format!("{:.4}", theta.zinv()), "1.867e-04 z^-1 (1 + z^-1)/(1 - 2z^-1 + z^-2)");
    let times = zplane_tf::ZinvOptions { sci: zplane_tf::SciStyle::Times, ..Default::default() };
    assert_eq!(
        format!("{:.4}", theta.zinv_with(times)),
        "1.867×10^-4 z^-1 (1 + z^-1)/(1 - 2z^-1 + z^-2)"
    );
    assert_eq!(format!("{:.4}", omega.zinv()), "1.867 z^-1/(1 - z^-1)");
    let de = theta.difference_equation().unwrap().with_names("θ", "i_a");
    assert_eq!(format!("{de:.4}"), "θ(k) = 2θ(k-1) - θ(k-2) + 1.867×10^-4 [i_a(k-1) + i_a(k-2)]");
    assert_eq!(
        format!("{:.4}", de.latex()),
        "\\theta(k) = 2 \\theta(k-1) - \\theta(k-2) + 1.867 \\times 10^{-4} [i_{a}(k-1) + i_{a}(k-2)]"
    );
    let de = omega.difference_equation().unwrap().with_names("ω_m", "i_a");
    // The seed writes 1.867i_a(k-1); the tree writes a number against a
    // one-letter name only, so i_a is spaced off as K_T is.
    assert_eq!(format!("{de:.4}"), "ω_m(k) = ω_m(k-1) + 1.867 i_a(k-1)");
    // And back from the printed equation, exactly (1.867 is the seed's rounding).
    let back = Tf::from_difference_equation("ω_m(k) = ω_m(k-1) + 28/15 i_a(k-1)", zt).unwrap();
    assert_eq!(back, omega);
}

/// Running the difference equation of Θ/I_a on a unit current step from rest
/// gives the samples of the continuous response `θ(t) = K_T t²/(2 J_m)` (the ZOH
/// is exact for a step): `θ(k) = (7/37500) k²`.
#[test]
fn motor_a1_runs() {
    let theta = Tf::<Z, Q>::parse("7/37500 z^-1 (1 + z^-1)/(1 - 2z^-1 + z^-2)", Z::new(T)).unwrap();
    let one = Q::from_integer(1.into());
    let y = theta.simulate(&vec![one; 6]).unwrap();
    // Exact ZOH of K_T/(J_m s^2) with a unit step: θ(kT) = (K_T/(2 J_m)) (kT)^2 = (7/37500) k^2.
    for (k, yk) in y.iter().enumerate() {
        assert_eq!(*yk, motor_q("7/37500") * Q::from_integer(((k * k) as i64).into()));
    }
}

#[test]
fn w_plane_round_trip_of_the_exam_loop_is_close_in_floats() {
    let d = feedback(&nsd(), &c_lp(), Sign::Negative).unwrap();
    let back = d.to_w(W::tustin(&SamplePeriod::new(T))).to_z().unwrap();
    for (a, b) in back.den().coeffs().iter().zip(d.den().coeffs()) {
        assert!((a - b).abs() < 1e-12);
    }
}
