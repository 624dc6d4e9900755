//! Snapshots of every derived coefficient of the exam, analytic (LaTeX in
//! `A_1, B_1, K, Â_1, B̂_1`) and numeric (10 significant digits, so the files
//! are stable across platforms), with the seed's printed value beside each.
//! The key numbers are asserted against the golden file in `exam_golden.rs`;
//! these files show the whole.

use std::fmt::Write;
use std::sync::OnceLock;

use zplane_motor::exam::{Exam, ExamParams, Loop};
use zplane_motor::{DcMotor, Value};

fn exam() -> &'static Exam {
    static E: OnceLock<Exam> = OnceLock::new();
    E.get_or_init(|| Exam::new(&DcMotor::default(), &ExamParams::default()).unwrap())
}

/// `x` to 10 significant digits: fixed point for moderate exponents,
/// scientific otherwise; `-0` prints as `0`.
fn sig(x: f64) -> String {
    if x == 0.0 {
        return "0".to_string();
    }
    let e = format!("{x:.9e}");
    let (mant, exp) = e.split_once('e').unwrap();
    let exp: i32 = exp.parse().unwrap();
    if (-5..10).contains(&exp) {
        let s = format!("{x:.*}", (9 - exp).max(0) as usize);
        let s = if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.') } else { &s };
        s.to_string()
    } else {
        let m = mant.trim_end_matches('0').trim_end_matches('.');
        format!("{m}e{exp}")
    }
}

fn value(v: &Value) -> String {
    match v {
        Value::Real(x) => sig(*x),
        Value::Complex { re, im } => {
            format!("{} {} {}i", sig(*re), if *im < 0.0 { '-' } else { '+' }, sig(im.abs()))
        }
        Value::Coeffs { var, values } => {
            format!("[{}] in {var}", values.iter().map(|x| sig(*x)).collect::<Vec<_>>().join(", "))
        }
        Value::Series(s) => format!("series of {}", s.len()),
        v => format!("{v:?}"),
    }
}

#[test]
fn quantities() {
    let mut out = String::new();
    for q in exam().quantities() {
        if matches!(q.value, Value::Series(_)) {
            continue;
        }
        let unit = q.unit.map(|u| format!(" {u}")).unwrap_or_default();
        writeln!(out, "{} [{}] = {}{unit}", q.name, q.id, value(&q.value)).unwrap();
        writeln!(out, "    latex: {}", q.latex()).unwrap();
        if let Some(s) = &q.seed {
            let verdict = if s.agrees { "agrees" } else { "DIFFERS" };
            writeln!(out, "    seed: {} ({verdict})", s.printed).unwrap();
            if let Some(n) = &s.note {
                writeln!(out, "    note: {n}").unwrap();
            }
        }
    }
    insta::assert_snapshot!("exam_quantities", out);
}

fn loop_forms(out: &mut String, name: &str, l: &Loop) {
    writeln!(out, "{name}").unwrap();
    writeln!(out, "    z:     {:.8}", l.z.zpk().unwrap()).unwrap();
    writeln!(out, "    z^-1:  {:.8}", l.z.zinv()).unwrap();
    writeln!(out, "    w:     {}", l.w.text).unwrap();
    writeln!(out, "    w 10:  {:.10}", l.w.tf.bode_form().unwrap()).unwrap();
    let f = zplane_poly::expr::NumFormat::default();
    writeln!(out, "    latex: {}", l.analytic.latex(&f)).unwrap();
    writeln!(out, "    w latex: {}", l.w.form.latex()).unwrap();
}

#[test]
fn transfer_functions() {
    let e = exam();
    let mut out = String::new();
    writeln!(out, "NSD:   {:.8}", e.nsd.tf.zpk().unwrap()).unwrap();
    let f = zplane_poly::expr::NumFormat::default();
    let tex = |x: &zplane_poly::expr::Expr| x.latex(&f);
    writeln!(out, "C_LP:  {:.8}   {}", e.pi.controller.zpk().unwrap(), tex(&e.pi.analytic))
        .unwrap();
    writeln!(out, "G_dr:  {:.8}", e.pi.desired.zpk().unwrap()).unwrap();
    writeln!(
        out,
        "C_db:  {:.8}   {}",
        e.deadbeat.controller.zpk().unwrap(),
        tex(&e.deadbeat.analytic)
    )
    .unwrap();
    writeln!(
        out,
        "CFF:   {:.8}   {}",
        e.feedforward.controller.zpk().unwrap(),
        tex(&e.feedforward.analytic)
    )
    .unwrap();
    writeln!(out, "P3:    {}", e.one_step_delay.error).unwrap();
    writeln!(out, "P3':   {}", e.one_step_delay.faster_than_plant).unwrap();
    let n = &e.nominal;
    loop_forms(&mut out, "P4 tracking, PI+CFF", &n.tracking.pi_cff);
    loop_forms(&mut out, "P4 tracking, deadbeat", &n.tracking.deadbeat);
    loop_forms(&mut out, "P5 disturbance, PI (5.8)", &n.disturbance.pi);
    loop_forms(&mut out, "P5 disturbance, deadbeat (5.6)", &n.disturbance.deadbeat);
    let s = &e.sensitivity.loops;
    writeln!(out, "P6 controllers (R_hat_p = 4 R_p)").unwrap();
    writeln!(out, "    C_LP: {:.8}", s.pi.zpk().unwrap()).unwrap();
    writeln!(out, "    C_db: {:.8}", s.deadbeat.zpk().unwrap()).unwrap();
    writeln!(out, "    CFF:  {:.8}", s.cff.zpk().unwrap()).unwrap();
    loop_forms(&mut out, "P6 tracking, deadbeat (6.1)", &s.tracking.deadbeat);
    loop_forms(&mut out, "P6 tracking, PI+CFF (6.2)", &s.tracking.pi_cff);
    loop_forms(&mut out, "P6 disturbance, deadbeat (6.3)", &s.disturbance.deadbeat);
    loop_forms(&mut out, "P6 disturbance, PI (6.4)", &s.disturbance.pi);
    insta::assert_snapshot!("exam_transfer_functions", out);
}

#[test]
fn responses() {
    let e = exam();
    let mut out = String::new();
    let (n, s) = (&e.nominal, &e.sensitivity.loops);
    for (name, l) in [
        ("P4 PI+CFF tracking", &n.tracking.pi_cff),
        ("P3/P4 deadbeat tracking", &n.tracking.deadbeat),
        ("P5 PI disturbance", &n.disturbance.pi),
        ("P5 deadbeat disturbance", &n.disturbance.deadbeat),
        ("P6 PI+CFF tracking", &s.tracking.pi_cff),
        ("P6 deadbeat tracking", &s.tracking.deadbeat),
        ("P6 PI disturbance", &s.disturbance.pi),
        ("P6 deadbeat disturbance", &s.disturbance.deadbeat),
    ] {
        let r = &l.response;
        // The last 100 Hz period (50 samples) shows the steady-state amplitude.
        let last = |v: &[f64]| v[v.len() - 50..].iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let first = |v: &[f64]| v[..8].iter().map(|x| sig(*x)).collect::<Vec<_>>().join(", ");
        writeln!(out, "{name}: {} samples, T = {} s", r.t.len(), sig(r.t[1])).unwrap();
        writeln!(out, "    input  k<8: {}", first(&r.input)).unwrap();
        writeln!(out, "    output k<8: {}", first(&r.output)).unwrap();
        writeln!(out, "    error  k<8: {}", first(&r.error)).unwrap();
        writeln!(
            out,
            "    last period max |i_a| = {}, max |i_err| = {}",
            sig(last(&r.output)),
            sig(last(&r.error))
        )
        .unwrap();
    }
    insta::assert_snapshot!("exam_responses", out);
}
