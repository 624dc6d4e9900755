//! Changing a parameter re-derives the exam consistently, and every clever
//! path agrees with an obvious one: the sampled loop simulation with the
//! closed-loop transfer function, the matrix exponential with its Taylor
//! series, the w-plane Bode forms with the closed forms of the golden file
//! (`001.P5.db_dist_w`, `001.P5.pi_dist_w`), and problem 6 with problems 4–5
//! run on the model motor.

use zplane_motor::exam::{self, Exam, ExamParams, Loop};
use zplane_motor::{DcMotor, ParamName};
use zplane_poly::Q;
use zplane_tf::analysis::response::lsim;

fn motor_rp(rp: &str) -> DcMotor {
    let mut m = DcMotor::default();
    m.set("Rp", rp).unwrap();
    m
}

#[track_caller]
fn rel(got: f64, want: f64, tol: f64, what: &str) {
    assert!((got - want).abs() <= tol * want.abs().max(1e-300), "{what}: {got:e} vs {want:e}");
}

/// `Φ11` and `Γ1` of the 2-state motor from the Taylor series of the
/// augmented exponential, summed to convergence (independent of `expm`).
fn taylor_a1_b1(m: &DcMotor) -> (f64, f64) {
    let f = zplane_poly::coeff::q_to_f64;
    let t = f(&m.t);
    let a = [
        [-f(&m.rp) / f(&m.lp) * t, -f(&m.ke) / f(&m.lp) * t, t / f(&m.lp)],
        [f(&m.kt) / f(&m.jm) * t, 0.0, 0.0],
        [0.0, 0.0, 0.0],
    ];
    let mut term = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let mut sum = term;
    for k in 1..60 {
        let mut next = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                next[i][j] = (0..3).map(|l| term[i][l] * a[l][j]).sum::<f64>() / k as f64;
            }
        }
        term = next;
        for i in 0..3 {
            for j in 0..3 {
                sum[i][j] += term[i][j];
            }
        }
    }
    (sum[0][0], sum[0][2])
}

#[test]
fn nsd_matches_the_taylor_series_for_several_resistances() {
    for rp in ["2.6", "5.2", "10.4", "1/3"] {
        let m = motor_rp(rp);
        let n = exam::nsd(&m).unwrap();
        let (a1, b1) = taylor_a1_b1(&m);
        rel(n.a1, a1, 1e-12, &format!("A1 at Rp = {rp}"));
        rel(n.b1, b1, 1e-12, &format!("B1 at Rp = {rp}"));
    }
}

#[test]
fn sensitivity_is_the_nominal_code_on_the_model_motor() {
    let (m, p) = (DcMotor::default(), ExamParams::default());
    let s = exam::parameter_sensitivity(&m, &p).unwrap();
    let hat = m.clone().with(ParamName::Rp, Q::new(52.into(), 5.into()));
    assert_eq!(s.model_motor, hat);
    assert_eq!(s.loops, exam::current_loops(&m, &hat, &p).unwrap());
    // The controllers of problem 6 are those of problems 1, 2 and 4 for the model motor.
    let nominal_hat = exam::current_loops(&hat, &hat, &p).unwrap();
    assert_eq!(s.loops.model, nominal_hat.plant);
    assert_eq!(s.loops.pi, nominal_hat.pi);
    assert_eq!(s.loops.deadbeat, exam::deadbeat_control(&hat).unwrap().controller);
    assert_eq!(s.loops.cff, exam::feedforward(&hat).unwrap().controller);
    // The same model from another motor and factor: Rp = 5.2 with factor 2 is also 10.4.
    let p2 = ExamParams { rp_hat_factor: Q::from_integer(2.into()), ..ExamParams::default() };
    let s2 = exam::parameter_sensitivity(&motor_rp("5.2"), &p2).unwrap();
    assert_eq!(s2.loops.model, s.loops.model);
    assert_eq!(s2.loops.deadbeat, s.loops.deadbeat);
    assert_ne!(s2.loops.plant, s.loops.plant);
}

/// Closed forms that hold for every motor (golden `001.P5.*` closed_form).
fn check_closed_forms(e: &Exam) {
    let (a1, b1) = (e.nsd.a1, e.nsd.b1);
    let t = zplane_poly::coeff::q_to_f64(&e.motor.t);
    let k = e.pi.k;
    let wa = 2.0 * (1.0 - a1) / (t * (1.0 + a1));
    let wp = (2.0 / t) * (e.params.bandwidth() * t / 2.0).tanh();
    let n = &e.nominal;
    // Nominal loops cancel exactly: deadbeat tracking is z^-1, PI tracking is G_dr.
    assert_eq!(n.tracking.deadbeat.z.to_string(), "1/z");
    assert_eq!(e.pi.closed_loop, e.pi.desired);
    rel(e.pi.k, 1.0 - (-e.params.bandwidth() * t).exp(), 1e-12, "K");
    let db = &n.disturbance.deadbeat.w;
    rel(db.low_frequency_gain, b1 * t / (1.0 - a1), 1e-9, "Kb deadbeat");
    let mut poles: Vec<f64> = db.poles.iter().map(|p| p.re).collect();
    poles.sort_by(f64::total_cmp);
    rel(poles[0], -2.0 / t, 1e-9, "pole -2/T");
    rel(poles[1], -wa, 1e-9, "pole -wA");
    let pi = &n.disturbance.pi.w;
    rel(pi.low_frequency_gain, b1 * t / ((1.0 - a1) * k), 1e-9, "Kb PI");
    let mut poles: Vec<f64> = pi.poles.iter().map(|p| p.re).collect();
    poles.sort_by(f64::total_cmp);
    let mut want = [-wa, -wp];
    want.sort_by(f64::total_cmp);
    rel(poles[0], want[0], 1e-9, "PI pole 1");
    rel(poles[1], want[1], 1e-9, "PI pole 2");
    // Integral action: every tracking loop has DC gain 1, with or without a model error.
    for l in [
        &n.tracking.pi_cff,
        &e.sensitivity.loops.tracking.pi_cff,
        &e.sensitivity.loops.tracking.deadbeat,
    ] {
        rel(l.w.low_frequency_gain, 1.0, 1e-12, "tracking DC gain");
    }
    // The bandwidth is where |G_dr| falls to 1/sqrt 2.
    let bw = e.pi.bandwidth.unwrap();
    let z = num_complex::Complex64::from_polar(1.0, bw * t);
    rel(e.pi.desired.eval_complex(z).norm(), std::f64::consts::FRAC_1_SQRT_2, 1e-6, "|G_dr(bw)|");
}

#[test]
fn changing_a_parameter_rederives_everything() {
    let base = Exam::new(&DcMotor::default(), &ExamParams::default()).unwrap();
    check_closed_forms(&base);
    assert!(base.is_seed_case());
    let e = Exam::new(&motor_rp("5.2"), &ExamParams::default()).unwrap();
    check_closed_forms(&e);
    assert!(!e.is_seed_case());
    assert!(e.nsd.a1 < base.nsd.a1, "a larger resistance is a faster electrical pole");
    assert!(
        e.quantities().iter().all(|q| q.seed.is_none()),
        "seed values belong to the seed's motor"
    );
    let p = ExamParams { bandwidth_hz: Q::from_integer(200.into()), ..ExamParams::default() };
    let e = Exam::new(&DcMotor::default(), &p).unwrap();
    check_closed_forms(&e);
    let k = e.quantities().into_iter().find(|q| q.name == "exam.P1.K").unwrap();
    // K = 1 - e^{-BW T} with BW T = 2π · 200 Hz · 0.2 ms = 2π/25.
    assert!(k.latex().ends_with(r"1 - e^{-\frac{2 \pi}{25}}"), "{}", k.latex());
}

fn loops(e: &Exam) -> Vec<(&'static str, &Loop)> {
    let (n, s) = (&e.nominal, &e.sensitivity.loops);
    vec![
        ("P4 PI+CFF", &n.tracking.pi_cff),
        ("P4 deadbeat", &n.tracking.deadbeat),
        ("P5 PI", &n.disturbance.pi),
        ("P5 deadbeat", &n.disturbance.deadbeat),
        ("P6 PI+CFF", &s.tracking.pi_cff),
        ("P6 deadbeat", &s.tracking.deadbeat),
        ("P6 PI dist", &s.disturbance.pi),
        ("P6 deadbeat dist", &s.disturbance.deadbeat),
    ]
}

#[test]
fn loop_simulation_agrees_with_the_closed_loop_transfer_function() {
    for m in [DcMotor::default(), motor_rp("5.2")] {
        let e = Exam::new(&m, &ExamParams::default()).unwrap();
        for (name, l) in loops(&e) {
            let y = lsim(&l.z, &l.response.input).unwrap();
            let big = y.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            for (k, (a, b)) in y.iter().zip(&l.response.output).enumerate() {
                assert!((a - b).abs() <= 1e-12 * big, "{name} k = {k}: {a} vs {b}");
            }
        }
    }
}

#[test]
fn steady_state_amplitude_is_the_frequency_response() {
    // After the transients, the last period's peak is |G(e^{jωT})|: at most that, as it is
    // sampled, up to what is left of the slowest transient (|z| = 0.891 for 100 samples: ~1e-5).
    let e = Exam::new(&DcMotor::default(), &ExamParams::default()).unwrap();
    for (name, l) in loops(&e) {
        let y = &l.response.output;
        let peak = y[y.len() - 50..].iter().fold(0.0f64, |a, x| a.max(x.abs()));
        let mag = l.at_test_frequency.magnitude();
        assert!(peak <= mag * (1.0 + 1e-4) && peak >= mag * 0.99, "{name}: {peak} vs {mag}");
    }
}

#[test]
fn bad_inputs_are_error_values() {
    let p = ExamParams { rp_hat_factor: Q::from_integer(0.into()), ..ExamParams::default() };
    let e = exam::parameter_sensitivity(&DcMotor::default(), &p).unwrap_err();
    assert!(e.to_string().contains("resistance factor must be positive"), "{e}");
    let m = DcMotor::default();
    for (p, field) in [
        (
            ExamParams { bandwidth_hz: Q::from_integer((-100).into()), ..ExamParams::default() },
            "bandwidth_hz",
        ),
        (ExamParams { duration: 1e9, ..ExamParams::default() }, "duration"),
        (ExamParams { command_hz: f64::NAN, ..ExamParams::default() }, "command_hz"),
    ] {
        let e = Exam::new(&m, &p).unwrap_err();
        assert!(e.to_string().contains(field), "{e}");
    }
    let mut other = DcMotor::default();
    other.set("T", "0.0001").unwrap();
    let e = exam::current_loops(&DcMotor::default(), &other, &ExamParams::default()).unwrap_err();
    assert!(e.to_string().contains("sample period"), "{e}");
}
