//! The course project (seed 000): every golden number, the matrix-exponential
//! check, the seed's verdicts, and re-derivation under changed parameters.
//!
//! The numbers below are copied from the golden records of seed 000
//! (`000.*`, "Seed golden values"), each marked with its record id; the
//! tolerances are the golden ones (relative 1e-6 unless the record says
//! otherwise, and never tighter than the digits the record gives).

use num_complex::Complex64;
use zplane_motor::project::{self, Damping};
use zplane_motor::{DcMotor, ParamName, Value};
use zplane_poly::Q;

fn q(n: i64, d: i64) -> Q {
    Q::new(n.into(), d.into())
}

#[track_caller]
fn close(x: f64, want: f64, rel: f64) {
    assert!((x - want).abs() <= rel * want.abs(), "{x} vs golden {want} (rel {rel})");
}

#[track_caller]
fn close_all(xs: &[f64], want: &[f64], rel: f64, abs: f64) {
    assert_eq!(xs.len(), want.len(), "{xs:?} vs {want:?}");
    for (x, w) in xs.iter().zip(want) {
        assert!((x - w).abs() <= rel * w.abs() + abs, "{x} vs golden {w}: {xs:?}");
    }
}

#[test]
fn a1_matches_golden_exactly() {
    let a = project::a1(&DcMotor::default()).unwrap();
    // 000.A1.T_over_Jm = 40/3, 000.A1.KT_T_over_Jm = 28/15, 000.A1.KT_T2_over_2Jm = 7/37500.
    assert_eq!(a.t_over_jm, q(40, 3));
    assert_eq!(a.kt_t_over_jm, q(28, 15));
    assert_eq!(a.kt_t2_over_2jm, q(7, 37500));
    // 000.A1.theta_Ia_tf: num [7/37500, 7/37500], den [1, -2, 1].
    assert_eq!(a.theta_over_ia.num().to_descending(), vec![q(7, 37500), q(7, 37500)]);
    assert_eq!(a.theta_over_ia.den().to_descending(), vec![q(1, 1), q(-2, 1), q(1, 1)]);
    assert_eq!(a.omega_over_ia.num().to_descending(), vec![q(28, 15)]);
    // 000.A1.theta_omega_tf: (T/2)(z + 1)/(z - 1), T/2 = 1e-4.
    assert_eq!(a.theta_over_omega.num().to_descending(), vec![q(1, 10000), q(1, 10000)]);
    assert_eq!(a.theta_over_omega.den().to_descending(), vec![q(1, 1), q(-1, 1)]);
    // The seed's printed equations (A-1 results).
    assert_eq!(
        format!("{:.4}", a.theta_eq),
        "θ(k) = 2θ(k-1) - θ(k-2) + 1.867×10^-4 [i_a(k-1) + i_a(k-2)]"
    );
    // The seed glues 1.867i_a(k-1); the printer writes a number against a
    // one-letter name only (2θ(k-1)), so the two-letter i_a is spaced off.
    assert_eq!(format!("{:.4}", a.omega_eq), "ω_m(k) = ω_m(k-1) + 1.867 i_a(k-1)");
}

#[test]
fn a2_matches_golden() {
    let a = project::a2(&DcMotor::default()).unwrap();
    assert_eq!(a.rp_over_lp, q(26000, 43)); // 000.A2.Rp_over_Lp
    close(a.pole, 0.8860957781, 1e-9); // 000.A2.exp = exp(-26/215)
    close(a.gain, 0.04380931613, 1e-9); // 000.A2.gain
    close((-26.0f64 / 215.0).exp(), a.pole, 1e-15);
    // 000.A2.NSD: b z^-1/(1 - a z^-1).
    assert_eq!(format!("{:.4}", a.nsd.zinv()), "0.04381 z^-1/(1 - 0.8861z^-1)");
    // As 0.3679 (z + 0.7183): a number is spaced off a parenthesis.
    assert_eq!(format!("{:.3}", a.eq), "i_a(k) = 0.886 i_a(k-1) + 0.0438 (e_a - e_b)(k-1)");
}

#[test]
fn b1_matches_golden() {
    let b = project::b1(&DcMotor::default()).unwrap();
    assert_eq!(b.damping, Damping::Under);
    close(b.omega_n, 551.2494617, 1e-9); // 000.B1.wn
    close(b.zeta, 0.5484369644, 1e-9); // 000.B1.zeta
    close(b.phi.unwrap(), 0.990302468, 1e-9); // 000.B1.phi
    close(b.c1t, 57.12830424, 1e-9); // 000.B1.C1T
    close(b.c2t, 267560.4913, 1e-9); // 000.B1.C2T
    close(b.c3t, 0.005833900358, 1e-9); // 000.B1.C3T
    // 000.B1.eq4_scalings = [3/3920, 3/28000, 3.290816327e-6].
    assert_eq!(b.eq4_scalings[0], q(3, 3920));
    assert_eq!(b.eq4_scalings[1], q(3, 28000));
    close(zplane_poly::coeff::q_to_f64(&b.eq4_scalings[2]), 3.290816327e-6, 1e-9);
    // 000.B1.eq5_scalings = [50/7, 43/1400].
    assert_eq!(b.eq5_scalings, [q(50, 7), q(43, 1400)]);
    // 000.B1.eq4 = [g_e, g_w, g_i] and 000.B1.eq5 = [h_e, h_w, h_i].
    let eq4: Vec<f64> = b.eq4.terms.iter().map(|t| t.coeff).collect();
    close_all(&eq4, &[0.043720641, -0.00612088974, 0.880492433], 1e-9, 0.0);
    let eq5: Vec<f64> = b.eq5.terms.iter().map(|t| t.coeff).collect();
    close_all(&eq5, &[0.04167071684, 0.9941660996, 1.754655059], 1e-9, 0.0);
    // The seed's printed numerical equations (B-1 results), to its digits
    // (the seed writes k-1 without spaces; the tree spaces every difference).
    assert_eq!(
        format!("{:.4}", b.eq4),
        "i_a(k) = 0.04372 e_a(k - 1) - 0.006121 ω_m(k - 1) + 0.8805 i_a(k - 1)"
    );
    assert_eq!(
        format!("{:.4}", b.eq5),
        "ω_m(k) = 0.04167 e_a(k - 1) + 0.9942 ω_m(k - 1) + 1.755 i_a(k - 1)"
    );
}

#[test]
fn zoh_matrices_match_golden_and_closed_forms() {
    let b = project::b1(&DcMotor::default()).unwrap();
    // 000.B1.zoh_Phi and 000.B1.zoh_Gamma (tolerance rel 1e-9).
    let phi = [[0.880492433, -0.00612088974], [1.754655059, 0.9941660996]];
    let gamma = [0.043720641, 0.04167071684];
    for (row, want) in b.expm.phi.iter().zip(&phi) {
        close_all(row, want, 1e-9, 0.0);
    }
    for (row, want) in b.phi_matrix.iter().zip(&phi) {
        close_all(row, want, 1e-9, 0.0);
    }
    close_all(&b.expm.gamma, &gamma, 1e-9, 0.0);
    close_all(&b.gamma, &gamma, 1e-9, 0.0);
    // The closed forms of C_1T..C_3T against the matrix exponential: the
    // golden file finds them equal to 1e-30; f64 leaves rounding only.
    assert!(b.expm_deviation < 1e-12, "{}", b.expm_deviation);
    // The handout erratum (000.B1.handout_erratum): with the factor 1,
    // C_3T = 1 - Φ_22; with the circled ω_n it would be off by a factor ~551.
    close(b.c3t, 1.0 - b.expm.phi[1][1], 1e-12);
    let with_wn = 1.0 - b.omega_n * (1.0 - b.c3t);
    assert!((with_wn - (1.0 - b.expm.phi[1][1])).abs() > 1.0);
}

#[test]
fn symbolic_forms_evaluate_to_the_numbers() {
    let b = project::b1(&DcMotor::default()).unwrap();
    for i in 0..2 {
        for j in 0..2 {
            close(b.eval_symbolic(&b.phi_sym[i][j]).unwrap(), b.expm.phi[i][j], 1e-12);
        }
        close(b.eval_symbolic(&b.gamma_sym[i]).unwrap(), b.expm.gamma[i], 1e-12);
    }
    for t in b.eq4.terms.iter().chain(&b.eq5.terms) {
        close(b.eval_symbolic(&t.symbolic).unwrap(), t.coeff, 1e-12);
    }
    // Exact identities of the closed forms: tr Φ = 2 E C, and the numerator
    // of I_a/E_a is Γ_1 (z - 1) (so the current has no DC gain).
    let b2 = project::b2(&DcMotor::default()).unwrap();
    let s = project::MotorSymbols::new();
    let e = zplane_sym::RatFn::exp(-(&(&s.t * &s.omega_n) * &s.zeta));
    let c = zplane_sym::RatFn::apply(zplane_sym::AtomFn::Cos, &s.t * &s.omega_d);
    let tr = &b.phi_sym[0][0] + &b.phi_sym[1][1];
    assert_eq!(tr, &(&zplane_sym::RatFn::from(2) * &e) * &c);
    // The closed forms of B-2 (which use cos^2 + sin^2 = 1) give the numbers
    // of the matrix exponential.
    let ev = |r: &zplane_sym::RatFn| b.eval_symbolic(r).unwrap();
    let (mn, wn) = (b2.mechanical_sym.num(), b2.w_over_ea_sym.num());
    close(ev(&mn.coeff(1)), b2.w_b0, 1e-12);
    close(ev(&mn.coeff(0)), b2.w_b1, 1e-12);
    close(ev(&wn.coeff(1)), b2.w_over_ea_expm.num().coeff(1), 1e-12);
    close(ev(&wn.coeff(0)), b2.w_over_ea_expm.num().coeff(0), 1e-12);
    let wd = b2.w_over_ea_sym.den();
    close(ev(&wd.coeff(1)), b2.w_over_ea_expm.den().coeff(1), 1e-12);
    close(ev(&wd.coeff(0)), b2.w_over_ea_expm.den().coeff(0), 1e-12);
    let num = b2.ia_over_ea_sym.num();
    assert_eq!(num.coeff(0), -num.coeff(1));
    assert_eq!(num.coeff(1), b.gamma_sym[0]);
}

#[test]
fn b2_matches_golden() {
    let b = project::b2(&DcMotor::default()).unwrap();
    close(b.a1, 0.880492433, 1e-9); // 000.B2.A1_B1
    close(b.b1, 0.043720641, 1e-9);
    // 000.B2.mech_block_params = [Lp wn/Ke, Bie, Bwe1, Bwe2].
    close_all(
        &[b.lp_wn_over_ke, b.b_ie, b.b_we1, b.b_we2],
        &[16.93123347, 0.1036342132, 0.005833900358, 0.005603345026],
        1e-9,
        0.0,
    );
    close_all(&[b.w_b0, b.w_b1], &[0.9531131267, 0.9154461629], 1e-9, 0.0); // 000.B2.W_over_Ia
    // The seed's form of the mechanical block equals b_0 + b_1 z^-1.
    close(b.lp_wn_over_ke * b.b_we1 / b.b_ie, b.w_b0, 1e-12);
    close(b.lp_wn_over_ke * b.b_we2 / b.b_ie, b.w_b1, 1e-12);
    // 000.B2.Ea_to_Ia_tf and 000.B2.Ea_to_W_tf (tolerance rel 1e-9).
    let den = [1.0, -1.874658533, 0.8860957781];
    close_all(&b.ia_over_ea.num().to_descending(), &[0.043720641, -0.043720641], 1e-9, 0.0);
    close_all(&b.ia_over_ea.den().to_descending(), &den, 1e-9, 0.0);
    close_all(&b.w_over_ea.num().to_descending(), &[0.04167071684, 0.04002389304], 1e-9, 0.0);
    close_all(&b.w_over_ea.den().to_descending(), &den, 1e-9, 0.0);
    close(b.poles[0].re, 0.9373292663, 1e-9);
    close(b.poles[0].im, -0.08665808979, 1e-9);
    close(b.poles[1].im, 0.08665808979, 1e-9);
    // Fig. 4 with its loop closed is the matrix exponential's pulse TF.
    assert!(b.loop_deviation < 1e-12, "{}", b.loop_deviation);
    // The exam's NSD(z) is the electrical block (golden, motor parameters section).
    assert_eq!(format!("{:.4}", b.electrical.zinv()), "0.04372 z^-1/(1 - 0.8805z^-1)");
}

#[test]
fn b3_matches_golden() {
    let b = project::b3(&DcMotor::default()).unwrap();
    // 000.B3.cascade_vs_exact.
    close_all(&b.cascade_w_over_ea.num().to_descending(), &[0.0817773901], 1e-9, 0.0);
    close_all(
        &b.cascade_w_over_ea.den().to_descending(),
        &[1.0, -1.886095778, 0.8975446127],
        1e-9,
        0.0,
    );
    close(b.cascade_poles[0].re, 0.943047889, 1e-9);
    close(b.cascade_poles[1].im, 0.09058306503, 1e-9);
    close(b.exact_poles[1].im, 0.08665808979, 1e-9);
    // Same DC gain 1/K_e, different dynamics: the step responses part by
    // several percent of their peak.
    let ke = 0.14;
    close(b.cascade_w_over_ea.dc_gain().unwrap(), 1.0 / ke, 1e-9);
    close(b.exact_w_over_ea.dc_gain().unwrap(), 1.0 / ke, 1e-9);
    assert!(b.max_step_difference > 0.01, "{}", b.max_step_difference);
    // The symbolic cascade evaluates to the numeric one.
    let vals = std::collections::HashMap::from([
        (zplane_sym::Symbol::new("R_p"), 2.6),
        (zplane_sym::Symbol::new("L_p"), 0.0043),
        (zplane_sym::Symbol::new("K_T"), 0.14),
        (zplane_sym::Symbol::new("K_e"), 0.14),
        (zplane_sym::Symbol::new("J_m"), 1.5e-5),
        (zplane_sym::Symbol::new("T"), 2e-4),
    ]);
    // The block-diagram reduction of both structures agrees with the direct
    // computations: the cascade's two holds give a product of atoms, the drive
    // of Fig. 5 one atom of the whole continuous loop.
    assert!(b.diagram_deviation < 1e-9, "{}", b.diagram_deviation);
    assert_eq!(b.cascade_reduction, "W(z)/Ea(z) = H1Ge(z)H2Gm(z)/(1 + H1Ge(z)H2Gm(z)Kb(z))");
    assert!(b.exact_reduction.starts_with("W(z)/Ea(z) = ["), "{}", b.exact_reduction);
    let d = b.cascade_w_over_ea_sym.den();
    close(d.coeff(0).eval_f64(&vals).unwrap(), 0.8975446127, 1e-9);
}

#[test]
fn c1_matches_golden_and_fig5() {
    let c = project::c1(&DcMotor::default()).unwrap();
    // 000.C1.step_response (tolerance rel 1e-9, abs 1e-15).
    close_all(
        &c.step_ia[..6],
        &[0.0, 0.043720641, 0.0819612727, 0.1149087238, 0.1427890819, 0.1658606357],
        1e-9,
        1e-15,
    );
    close_all(
        &c.step_w[..6],
        &[0.0, 0.04167071684, 0.1598129748, 0.3443651204, 0.585652019, 0.8744516852],
        1e-9,
        1e-15,
    );
    // 000.C1.freq_response (rel 1e-6).
    let golden = [
        (100.0, [0.3739228186, -0.2989693274, 5.552739518, -1.868497403]),
        (500.0, [0.07608442648, -1.695301585, 0.2187791522, 3.023637128]),
        (1250.0, [0.03292146574, -2.295509112, 0.03076410401, 2.437035431]),
    ];
    for (p, (hz, g)) in c.freq.iter().zip(golden) {
        close(p.hz, hz, 0.0);
        close_all(&[p.ia_mag, p.ia_phase, p.w_mag, p.w_phase], &g, 1e-6, 0.0);
    }
    // Fig. 4 and Fig. 5 agree at the sampling instants for all three inputs.
    assert_eq!(c.runs.len(), 3);
    for r in &c.runs {
        assert!(r.max_difference < 1e-12, "{:?}: {}", r.input, r.max_difference);
        assert_eq!(r.fig5.t.len(), (r.u.len() - 1) * r.fig5.substeps + 1);
    }
    // Case (a) is the golden step delayed by two samples.
    close_all(&c.runs[0].fig4_w[2..8], &c.step_w[..6], 1e-12, 1e-15);
    // Case (c): cos(2π·1250 Hz·kT) with T = 0.2 ms is cos(kπ/2) = 1, 0, -1, 0, …
    close_all(&c.runs[2].u[..5], &[1.0, 0.0, -1.0, 0.0, 1.0], 0.0, 1e-15);
    // Between samples Fig. 5 is not piecewise constant: the current moves
    // within the first period of case (a)'s step.
    let tr = &c.runs[0].fig5;
    let mid = 2 * tr.substeps + tr.substeps / 2;
    assert!(tr.ia[mid] > 0.0 && tr.ia[mid] < tr.ia[3 * tr.substeps]);
}

#[test]
fn seed_values_agree_where_the_golden_file_says() {
    let qs = project::quantities(&DcMotor::default()).unwrap();
    let mut disagree = Vec::new();
    for q in &qs {
        assert!(q.id.starts_with("000."), "{}", q.id);
        if let Some(s) = &q.seed {
            if !s.agrees {
                disagree.push(q.id);
            }
        }
    }
    // The golden file's only seed-000 error with a record: the printed
    // statement of eq. (5) (000.B1.target_eq5_statement).
    assert_eq!(disagree, vec!["000.B1.target_eq5_statement"]);
    let with_seed = qs.iter().filter(|q| q.seed.is_some()).count();
    assert!(with_seed >= 25, "{with_seed}");
    // Names are unique: they are the keys of the JSON output.
    let mut names: Vec<&str> = qs.iter().map(|q| q.name.as_str()).collect();
    names.sort_unstable();
    let n = names.len();
    names.dedup();
    assert_eq!(names.len(), n);
}

#[test]
fn changed_resistance_re_derives_consistently() {
    // --set Rp=5.2
    let m = DcMotor::default().with(ParamName::Rp, q(26, 5));
    let mut set = DcMotor::default();
    set.set("Rp", "5.2").unwrap();
    assert_eq!(set, m);
    let b = project::b2(&m).unwrap();
    let p = &b.b1_problem;
    // ω_n does not depend on R_p; ζ doubles (ζ = R_p/(2 ω_n L_p)).
    close(p.omega_n, 551.2494617, 1e-9);
    close(p.zeta, 5.2 / (2.0 * p.omega_n * 0.0043), 1e-12);
    close(p.zeta, 2.0 * 0.5484369644, 1e-9);
    assert_eq!(p.damping, Damping::Over);
    assert!(p.phi.is_none());
    // The closed forms still match the matrix exponential of the new model.
    assert!(p.expm_deviation < 1e-12, "{}", p.expm_deviation);
    assert!(b.loop_deviation < 1e-12, "{}", b.loop_deviation);
    // A-2 follows: e^{-R_p T/L_p} with R_p = 5.2.
    let a2 = project::a2(&m).unwrap();
    close(a2.pole, (-5.2f64 * 2e-4 / 0.0043).exp(), 1e-14);
    // No seed values are attached to a motor that is not the seeds'.
    assert!(project::quantities(&m).unwrap().iter().all(|q| q.seed.is_none()));
    // C-1 still agrees with the continuous drive.
    assert!(project::c1(&m).unwrap().runs.iter().all(|r| r.max_difference < 1e-12));
}

#[test]
fn four_times_resistance_gives_the_exam_estimates() {
    // Golden, motor parameters section: R̂_p = 4 R_p gives A1_hat = 0.6120583,
    // B1_hat = 0.03680205, zeta_hat = 2.194 (overdamped).
    let m = DcMotor::default().with(ParamName::Rp, q(52, 5));
    let b = project::b2(&m).unwrap();
    close(b.a1, 0.6120583, 1e-6);
    close(b.b1, 0.03680205, 1e-6);
    close(b.b1_problem.zeta, 2.194, 1e-3);
    assert!(b.b1_problem.expm_deviation < 1e-12);
    // Overdamped: two real poles inside the unit circle.
    assert!(b.poles.iter().all(|p: &Complex64| p.im == 0.0 && p.re > 0.0 && p.re < 1.0));
}

#[test]
fn critical_damping_takes_the_limit_form() {
    // ζ = 1 exactly when J_m = 4 K_e K_T L_p / R_p^2.
    let d = DcMotor::default();
    let jm = Q::from_integer(4.into()) * &d.ke * &d.kt * &d.lp / (&d.rp * &d.rp);
    let m = d.with(ParamName::Jm, jm);
    let b = project::b1(&m).unwrap();
    assert_eq!(b.damping, Damping::Critical);
    assert_eq!(b.zeta_sq, Q::from_integer(1.into()));
    assert!(b.expm_deviation < 1e-12, "{}", b.expm_deviation);
}

#[test]
fn every_quantity_has_a_finite_value() {
    for m in [DcMotor::default(), DcMotor::default().with(ParamName::T, q(1, 1000))] {
        for qn in project::quantities(&m).unwrap() {
            let ok = match &qn.value {
                Value::Real(x) => x.is_finite(),
                Value::Complex { re, im } => re.is_finite() && im.is_finite(),
                Value::Coeffs { values, .. } | Value::Series(values) => {
                    values.iter().all(|x| x.is_finite())
                }
                _ => true,
            };
            assert!(ok, "{}: {:?}", qn.name, qn.value);
        }
    }
}

#[test]
fn c_coefficients_are_the_inverse_laplace_transforms_at_t_equals_t() {
    // The seed defines C_1t, C_2t, C_3t as inverse Laplace transforms of
    // ω_n^2/(s^2 + 2ζω_n s + ω_n^2), s ω_n^2/(…) and ω_n^2/(s(…)). Their
    // values at t = T are the samples g(T) of the impulse-invariant
    // Z-transforms Z{G(s)} = Σ g(kT) z^-k, computed here by residues
    // (zplane_tf::c2d, an independent route from the closed forms).
    use zplane_poly::Poly;
    use zplane_tf::c2d::{C2dMethod, C2dOptions, c2d};
    use zplane_tf::{S, Tf};
    let b = project::b1(&DcMotor::default()).unwrap();
    let (wn, z) = (b.omega_n, b.zeta);
    let den = Poly::from_descending([1.0, 2.0 * z * wn, wn * wn]);
    let opts = C2dOptions { method: C2dMethod::Impulse, ..Default::default() };
    let at_t = |num: Poly<f64>, den: Poly<f64>| {
        let g = c2d(&Tf::<S, f64>::try_s(num, den).unwrap(), 2e-4, &opts).unwrap();
        g.simulate(&[1.0, 0.0, 0.0]).unwrap()[1]
    };
    close(at_t(Poly::constant(wn * wn), den.clone()), b.c1t, 1e-9);
    close(at_t(Poly::from_descending([wn * wn, 0.0]), den.clone()), b.c2t, 1e-9);
    let den3 = &den * &Poly::from_descending([1.0, 0.0]);
    close(at_t(Poly::constant(wn * wn), den3), b.c3t, 1e-9);
}

#[test]
fn odd_and_extreme_parameters_give_values_or_errors_never_panics() {
    // A sample period with no finite decimal expansion (the diagrams of B-3
    // then carry it to 17 digits).
    let m = DcMotor::default().with(ParamName::T, q(1, 3000));
    let b = project::b3(&m).unwrap();
    assert!(b.diagram_deviation < 1e-9, "{}", b.diagram_deviation);
    assert!(project::b2(&m).unwrap().loop_deviation < 1e-12);
    // A sample period so long that the exponentials underflow to zero, and an
    // inertia so small that the speed equation overflows: each is a value or a
    // MotorError, never a panic.
    for m in [
        DcMotor::default().with(ParamName::T, q(1000, 1)),
        DcMotor::default().with(ParamName::Jm, q(1, 10i64.pow(18))),
    ] {
        let _ = project::quantities(&m);
    }
}

#[test]
fn a_parameter_that_is_not_positive_is_an_error() {
    for p in ParamName::ALL {
        let m = DcMotor::default().with(p, q(0, 1));
        let e = project::quantities(&m).unwrap_err();
        assert!(matches!(e, zplane_motor::MotorError::BadValue { .. }), "{p:?}: {e:?}");
        assert!(e.to_string().contains("must be positive"), "{e}");
    }
}
