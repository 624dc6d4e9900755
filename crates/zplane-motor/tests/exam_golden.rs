//! Every `001.*` record of the golden file (seed 001, the final exam),
//! reproduced to the golden tolerance (rel 1e-6 unless stated). The numbers
//! below are copied from the golden file, record by record; where the seed
//! prints another value the record's verdict is quoted and the test pins the
//! golden value and checks that the quantity carries the seed's text with
//! `agrees: false`.

use std::sync::OnceLock;

use num_complex::Complex64;
use zplane_motor::exam::{self, Exam, ExamParams};
use zplane_motor::{DcMotor, Quantity, Value};

const REL: f64 = 1e-6;

/// The seed's exam, derived once for all tests.
fn exam() -> &'static Exam {
    static E: OnceLock<Exam> = OnceLock::new();
    E.get_or_init(|| Exam::new(&DcMotor::default(), &ExamParams::default()).unwrap())
}

#[track_caller]
fn close(got: f64, want: f64, what: &str) {
    let ok = if want == 0.0 { got.abs() <= 1e-12 } else { ((got - want) / want).abs() <= REL };
    assert!(ok, "{what}: got {got:e}, golden {want:e}");
}

#[track_caller]
fn close_c(got: Complex64, want: Complex64, what: &str) {
    assert!((got - want).norm() <= REL * want.norm(), "{what}: got {got}, golden {want}");
}

fn find<'a>(q: &'a [Quantity], name: &str) -> &'a Quantity {
    q.iter().find(|x| x.name == name).unwrap_or_else(|| panic!("no quantity {name}"))
}

#[track_caller]
fn real(q: &[Quantity], name: &str, id: &str, want: f64) {
    let x = find(q, name);
    assert_eq!(x.id, id, "{name}");
    match x.value {
        Value::Real(v) => close(v, want, name),
        ref v => panic!("{name}: not real: {v:?}"),
    }
}

#[track_caller]
fn complex(q: &[Quantity], name: &str, want: Complex64) {
    match find(q, name).value {
        Value::Complex { re, im } => close_c(Complex64::new(re, im), want, name),
        Value::Real(re) => close_c(Complex64::new(re, 0.0), want, name),
        ref v => panic!("{name}: not a root: {v:?}"),
    }
}

/// Coefficient lists are compared after dividing by the golden list's
/// leading denominator coefficient (the golden w-plane lists are not monic;
/// ours have a monic denominator).
#[track_caller]
fn coeffs(q: &[Quantity], name: &str, want: &[f64], scale: f64) {
    match &find(q, name).value {
        Value::Coeffs { values, .. } => {
            assert_eq!(values.len(), want.len(), "{name}: {values:?}");
            let big = want.iter().fold(0.0f64, |m, w| m.max((w / scale).abs()));
            for (g, w) in values.iter().zip(want) {
                let w = w / scale;
                assert!(
                    (g - w).abs() <= REL * big,
                    "{name}: got {values:?}, golden {want:?}/{scale}"
                );
            }
        }
        v => panic!("{name}: not coefficients: {v:?}"),
    }
}

#[track_caller]
fn seed(q: &[Quantity], name: &str, printed: &str, agrees: bool) {
    let s = find(q, name).seed.as_ref().unwrap_or_else(|| panic!("{name}: no seed value"));
    assert_eq!((s.printed.text().as_str(), s.agrees), (printed, agrees), "{name}");
    assert!(agrees || s.note.is_some(), "{name}: a disagreement carries its reason");
}

#[test]
fn nsd_is_the_fig4_electrical_block() {
    // 001.NSD: {A1: 0.880492433; B1: 0.043720641; 1/B1: 22.87249174}; seed 0.8805, 22.8725 agree.
    let q = exam().quantities();
    real(&q, "exam.A1", "001.NSD", 0.880492433);
    real(&q, "exam.B1", "001.NSD", 0.043720641);
    real(&q, "exam.B1_inv", "001.NSD", 22.87249174);
    seed(&q, "exam.A1", "0.8805", true);
    seed(&q, "exam.B1_inv", "22.8725", true);
}

#[test]
fn p1_pi_by_direct_design() {
    let e = exam();
    let q = e.quantities();
    // 001.P1.K: 0.1180886217 = 1 - exp(-pi/25).
    real(&q, "exam.P1.K", "001.P1.K", 0.1180886217);
    assert!(find(&q, "exam.P1.K").latex().ends_with(r"1 - e^{-\frac{\pi}{25}}"));
    // 001.P1.CLP: [2.700981024, 0.880492433, 1]; seed 2.7010 (z - 0.8805)/(z - 1) agrees.
    real(&q, "exam.P1.CLP.gain", "001.P1.CLP", 2.700981024);
    real(&q, "exam.P1.CLP.zero", "001.P1.CLP", 0.880492433);
    real(&q, "exam.P1.CLP.pole", "001.P1.CLP", 1.0);
    seed(&q, "exam.P1.CLP.gain", "2.7010", true);
    // The closed loop is G_dr = K/(z - e^{-BW T}) exactly (exam (1.2)).
    coeffs(&q, "exam.P1.Gdr.num", &[0.1180886217], 1.0);
    coeffs(&q, "exam.P1.Gdr.den", &[1.0, -(1.0 - 0.1180886217)], 1.0);
    // 001.P1.bandwidth: 629.1470017 rad/s; the seed's "628 rad/s (about 100 Hz)" agrees.
    real(&q, "exam.P1.bandwidth", "001.P1.bandwidth", 629.1470017);
    seed(&q, "exam.P1.bandwidth", "628 rad/s (about 100 Hz)", true);
    assert_eq!(format!("{:.4}", e.pi.controller.zpk().unwrap()), "2.7010 (z - 0.8805)/(z - 1)");
}

#[test]
fn p2_deadbeat() {
    // 001.P2.Cdb: [22.87249174, 0.880492433, 1]; seed 22.8725 (z - 0.8805)/(z - 1) agrees.
    let e = exam();
    let q = e.quantities();
    real(&q, "exam.P2.Cdb.gain", "001.P2.Cdb", 22.87249174);
    real(&q, "exam.P2.Cdb.zero", "001.P2.Cdb", 0.880492433);
    real(&q, "exam.P2.Cdb.pole", "001.P2.Cdb", 1.0);
    seed(&q, "exam.P2.Cdb.gain", "22.8725", true);
    assert_eq!(e.deadbeat.closed_loop.to_string(), "1/z");
}

#[test]
fn p3_unity_closed_loop_is_an_error_value() {
    // Exam (3.1): G_dr(z) = 1 gives 1 + C NSD = C NSD, i.e. 1 = 0.
    let d = exam::one_step_delay(&DcMotor::default(), &ExamParams::default()).unwrap();
    assert_eq!(d.error, zplane_tf::TfError::UnityClosedLoop);
    assert!(matches!(
        d.faster_than_plant,
        zplane_tf::TfError::NonCausalController { plant_delay: 1, desired_delay: 0, .. }
    ));
    // The deadbeat output is the command one sample late (exam 3.2).
    let r = &d.deadbeat_response;
    for k in 1..r.input.len() {
        assert!((r.output[k] - r.input[k - 1]).abs() < 1e-12, "k = {k}");
    }
}

#[test]
fn p4_feedforward_gain_is_one_over_b1_not_the_seeds() {
    // 001.P4.CFF: [22.87249174, 0.880492433]. Verdict: seed is wrong — 22.8833 = 1/0.0437.
    let q = exam().quantities();
    real(&q, "exam.P4.CFF.gain", "001.P4.CFF", 22.87249174);
    real(&q, "exam.P4.CFF.zero", "001.P4.CFF", 0.880492433);
    seed(&q, "exam.P4.CFF.gain", "22.8833", false);
    seed(&q, "exam.P4.CFF.zero", "0.8805", true);
}

#[test]
fn p4_tracking_at_100_hz() {
    // 001.P4.track_100Hz: deadbeat [1, -0.1256637061, 0.1255810391];
    // PI+CFF [1.064765032, -0.066697212, 0.0944953981]; PI+CFF z-TF
    // num [1.118088622, -1], den [1, -0.8819113783, 0].
    let q = exam().quantities();
    let id = "001.P4.track_100Hz";
    for (name, want) in [
        ("exam.P4.track.db", [1.0, -0.1256637061, 0.1255810391]),
        ("exam.P4.track.picff", [1.064765032, -0.066697212, 0.0944953981]),
    ] {
        real(&q, &format!("{name}.mag"), id, want[0]);
        real(&q, &format!("{name}.phase"), id, want[1]);
        real(&q, &format!("{name}.err"), id, want[2]);
    }
    coeffs(&q, "exam.P4.track.picff.num", &[1.118088622, -1.0], 1.0);
    coeffs(&q, "exam.P4.track.picff.den", &[1.0, -0.8819113783, 0.0], 1.0);
    coeffs(&q, "exam.P4.track.db.num", &[1.0], 1.0);
    coeffs(&q, "exam.P4.track.db.den", &[1.0, 0.0], 1.0);
    // "PI+CFF: larger amplitude, less phase lag, smaller error than deadbeat" — agrees.
    let s = find(&q, "exam.P4.track.picff.err").seed.as_ref().unwrap();
    assert!(s.agrees);
}

#[test]
fn p5_constants() {
    // 001.P5.constants: [10000, 15707.96327]; seed 10000, 15708 agree.
    let q = exam().quantities();
    real(&q, "exam.P5.2_over_T", "001.P5.constants", 10000.0);
    real(&q, "exam.P5.pi_over_T", "001.P5.constants", 15707.96327);
    seed(&q, "exam.P5.pi_over_T", "15708", true);
}

#[test]
fn p5_deadbeat_disturbance_in_the_w_plane() {
    // 001.P5.db_dist_w. Verdict: seed is wrong — its denominator factor (w/10000 - 1)
    // should be (w/10000 + 1); gain 7.3168e-05 and corner 635.51 agree.
    let q = exam().quantities();
    let id = "001.P5.db_dist_w";
    real(&q, "exam.P5.db.Kb", id, 7.316798779e-05);
    real(&q, "exam.P5.db.corner_gain", id, -7.316798779e-05);
    real(&q, "exam.P5.db.w_power", id, 1.0);
    real(&q, "exam.P5.db.zero1", id, 10000.0);
    real(&q, "exam.P5.db.pole1", id, -10000.0);
    real(&q, "exam.P5.db.pole2", id, -635.5120864);
    real(&q, "exam.P5.wA", id, 635.5120864);
    let s = 1.880492433e-08;
    coeffs(&q, "exam.P5.db.num_w", &[-8.7441282e-10, 8.7441282e-06, 0.0], s);
    coeffs(&q, "exam.P5.db.den_w", &[1.880492433e-08, 0.0002, 0.119507567], s);
    coeffs(&q, "exam.P5.db.num", &[0.043720641, -0.043720641], 1.0);
    coeffs(&q, "exam.P5.db.den", &[1.0, -0.880492433, 0.0], 1.0);
    seed(&q, "exam.P5.db.Kb", "7.3168e-05", true);
    seed(&q, "exam.P5.db.corner_gain", "7.3168e-05", false);
    seed(&q, "exam.P5.db.pole1", "10000", false);
    seed(&q, "exam.P5.db.pole2", "-635.51", true);
    seed(&q, "exam.P5.wA", "635.51", true);
}

#[test]
fn p5_pi_disturbance_in_the_w_plane() {
    // 001.P5.pi_dist_w. Verdict: seed is wrong — (w/635.51 - 1) should be (w/635.51 + 1);
    // gain 6.19602e-4 printed as 6.1961e-04 (last digit).
    let q = exam().quantities();
    let id = "001.P5.pi_dist_w";
    real(&q, "exam.P5.pi.Kb", id, 0.0006196023523);
    real(&q, "exam.P5.pi.corner_gain", id, -0.0006196023523);
    real(&q, "exam.P5.pi.w_power", id, 1.0);
    real(&q, "exam.P5.pi.zero1", id, 10000.0);
    real(&q, "exam.P5.pi.pole1", id, -635.5120864);
    real(&q, "exam.P5.pi.pole2", id, -627.4930003);
    real(&q, "exam.P5.wp", id, 627.4930003);
    let s = 3.538920107e-08;
    coeffs(&q, "exam.P5.pi.num_w", &[-8.7441282e-10, 8.7441282e-06, 0.0], s);
    coeffs(&q, "exam.P5.pi.den_w", &[3.538920107e-08, 4.469674096e-05, 0.01411248386], s);
    coeffs(&q, "exam.P5.pi.num", &[0.043720641, -0.043720641], 1.0);
    coeffs(&q, "exam.P5.pi.den", &[1.0, -1.762403811, 0.7765162952], 1.0);
    seed(&q, "exam.P5.pi.Kb", "6.1961e-04", false);
    seed(&q, "exam.P5.pi.corner_gain", "6.1961e-04", false);
    seed(&q, "exam.P5.pi.pole1", "635.51", false);
    seed(&q, "exam.P5.pi.pole2", "-627.49", true);
}

#[test]
fn p5_disturbance_at_100_hz() {
    // 001.P5.dist_100Hz: {deadbeat: 0.03271394887; PI: 0.1960177886}; the seed's
    // "deadbeat rejects the 100 Hz disturbance better" agrees.
    let q = exam().quantities();
    real(&q, "exam.P5.dist.db.mag", "001.P5.dist_100Hz", 0.03271394887);
    real(&q, "exam.P5.dist.pi.mag", "001.P5.dist_100Hz", 0.1960177886);
    assert!(find(&q, "exam.P5.dist.pi.mag").seed.as_ref().unwrap().agrees);
}

#[test]
fn p6_model_with_four_times_the_resistance() {
    // 001.P6.model_hat: {A1_hat: 0.6120582896; B1_hat: 0.03680205026; 1/B1_hat: 27.17239917;
    // zeta_hat: 2.193747858}.
    let q = exam().quantities();
    let id = "001.P6.model_hat";
    real(&q, "exam.P6.Rp_hat", id, 10.4);
    real(&q, "exam.P6.A1_hat", id, 0.6120582896);
    real(&q, "exam.P6.B1_hat", id, 0.03680205026);
    real(&q, "exam.P6.B1_hat_inv", id, 27.17239917);
    real(&q, "exam.P6.zeta_hat", id, 2.193747858);
}

#[test]
fn p6_tracking_in_the_w_plane() {
    let q = exam().quantities();
    // 001.P6.db_track_w. Verdict: seed is wrong — the gain -0.9998 is exactly -1.
    let id = "001.P6.db_track_w";
    real(&q, "exam.P6.track.db.Kb", id, 1.0);
    real(&q, "exam.P6.track.db.corner_gain", id, -1.0);
    real(&q, "exam.P6.track.db.w_power", id, 0.0);
    real(&q, "exam.P6.track.db.zero1", id, 10000.0);
    real(&q, "exam.P6.track.db.zero2", id, -2406.499274);
    complex(&q, "exam.P6.track.db.pole1", Complex64::new(-4586.620003, 1982.604016));
    let s = 1.845868147e-08;
    coeffs(&q, "exam.P6.track.db.num_w", &[-1.915116719e-08, 0.000145424402, 0.4608726994], s);
    coeffs(&q, "exam.P6.track.db.den_w", &[1.845868147e-08, 0.0001693259153, 0.4608726994], s);
    coeffs(&q, "exam.P6.track.db.num", &[1.187994709, -0.7271220098], 1.0);
    coeffs(&q, "exam.P6.track.db.den", &[1.0, -0.6924977239, 0.1533704233], 1.0);
    seed(&q, "exam.P6.track.db.corner_gain", "-0.9998", false);
    seed(&q, "exam.P6.track.db.zero2", "-2406", true);
    seed(&q, "exam.P6.track.db.pole1", "-4586.6+1982.6i", true);
    // 001.P6.picff_track_w. Verdict: seed is wrong — the gain -1.0006 is exactly -1.
    let id = "001.P6.picff_track_w";
    real(&q, "exam.P6.track.picff.Kb", id, 1.0);
    real(&q, "exam.P6.track.picff.corner_gain", id, -1.0);
    real(&q, "exam.P6.track.picff.zero1", id, 10000.0);
    real(&q, "exam.P6.track.picff.zero2", id, -2406.499274);
    real(&q, "exam.P6.track.picff.zero3", id, -557.5244609);
    real(&q, "exam.P6.track.picff.pole1", id, -10000.0);
    complex(&q, "exam.P6.track.picff.pole2", Complex64::new(-580.9963228, 1096.397441));
    let s = 3.534831372e-12;
    coeffs(
        &q,
        "exam.P6.track.picff.num_w",
        &[-4.056386932e-12, 2.854064217e-08, 0.0001147898892, 0.05442382185],
        s,
    );
    coeffs(
        &q,
        "exam.P6.track.picff.den_w",
        &[3.534831372e-12, 3.945576178e-08, 4.651686276e-05, 0.05442382185],
        s,
    );
    coeffs(&q, "exam.P6.track.picff.num", &[1.328283367, -2.000981555, 0.7271220098], 1.0);
    coeffs(&q, "exam.P6.track.picff.den", &[1.0, -1.740203775, 0.7946275971, 0.0], 1.0);
    seed(&q, "exam.P6.track.picff.corner_gain", "-1.0006", false);
    seed(&q, "exam.P6.track.picff.zero3", "-558", true);
    seed(&q, "exam.P6.track.picff.pole2", "-581+1096i", true);
}

#[test]
fn p6_disturbance_in_the_w_plane() {
    let q = exam().quantities();
    // 001.P6.db_dist_w. Verdict: seed is wrong — magnitude 1.8973e-05 right, sign negative.
    let id = "001.P6.db_dist_w";
    real(&q, "exam.P6.dist.db.Kb", id, 1.897297933e-05);
    real(&q, "exam.P6.dist.db.corner_gain", id, -1.897297933e-05);
    real(&q, "exam.P6.dist.db.w_power", id, 1.0);
    real(&q, "exam.P6.dist.db.zero1", id, 10000.0);
    complex(&q, "exam.P6.dist.db.pole1", Complex64::new(-4586.620003, 1982.604016));
    let s = 1.845868147e-08;
    coeffs(&q, "exam.P6.dist.db.num_w", &[-8.7441282e-10, 8.7441282e-06, 0.0], s);
    coeffs(&q, "exam.P6.dist.db.den_w", &[1.845868147e-08, 0.0001693259153, 0.4608726994], s);
    coeffs(&q, "exam.P6.dist.db.num", &[0.043720641, -0.043720641], 1.0);
    coeffs(&q, "exam.P6.dist.db.den", &[1.0, -0.6924977239, 0.1533704233], 1.0);
    seed(&q, "exam.P6.dist.db.Kb", "1.8973e-05", true);
    seed(&q, "exam.P6.dist.db.corner_gain", "1.8973e-05", false);
    // 001.P6.pi_dist_w. Verdict: seed is wrong — magnitude 1.6067e-04 right, sign negative.
    let id = "001.P6.pi_dist_w";
    real(&q, "exam.P6.dist.pi.Kb", id, 0.0001606672943);
    real(&q, "exam.P6.dist.pi.corner_gain", id, -0.0001606672943);
    complex(&q, "exam.P6.dist.pi.pole1", Complex64::new(-580.9963228, 1096.397441));
    let s = 3.534831372e-08;
    coeffs(&q, "exam.P6.dist.pi.num_w", &[-8.7441282e-10, 8.7441282e-06, 0.0], s);
    coeffs(&q, "exam.P6.dist.pi.den_w", &[3.534831372e-08, 4.107448058e-05, 0.05442382185], s);
    coeffs(&q, "exam.P6.dist.pi.den", &[1.0, -1.740203775, 0.7946275971], 1.0);
    seed(&q, "exam.P6.dist.pi.Kb", "1.6067e-04", true);
    seed(&q, "exam.P6.dist.pi.corner_gain", "1.6067e-04", false);
    seed(&q, "exam.P6.dist.pi.pole1", "-581+1096.4i", true);
}

#[test]
fn p6_at_100_hz() {
    // 001.P6.100Hz: deadbeat_track [1.024458323, -0.03781111539, 0.04541677109];
    // PI+CFF_track [1.767590999, 0.4070248978, 0.9370223515]; deadbeat_dist 0.01183110076;
    // PI_dist 0.1148739022; the seed's "deadbeat better for both" agrees.
    let q = exam().quantities();
    let id = "001.P6.100Hz";
    for (name, want) in [
        ("exam.P6.track.db", [1.024458323, -0.03781111539, 0.04541677109]),
        ("exam.P6.track.picff", [1.767590999, 0.4070248978, 0.9370223515]),
    ] {
        real(&q, &format!("{name}.mag"), id, want[0]);
        real(&q, &format!("{name}.phase"), id, want[1]);
        real(&q, &format!("{name}.err"), id, want[2]);
    }
    real(&q, "exam.P6.dist.db.mag", id, 0.01183110076);
    real(&q, "exam.P6.dist.pi.mag", id, 0.1148739022);
    assert!(find(&q, "exam.P6.dist.pi.mag").seed.as_ref().unwrap().agrees);
}

#[test]
fn every_quantity_names_a_golden_record_of_the_exam() {
    let q = exam().quantities();
    let mut names: Vec<&str> = q.iter().map(|x| x.name.as_str()).collect();
    names.sort_unstable();
    let n = names.len();
    names.dedup();
    assert_eq!(names.len(), n, "quantity names are unique");
    assert!(q.iter().all(|x| x.id.starts_with("001.") && x.name.starts_with("exam.")));
}
