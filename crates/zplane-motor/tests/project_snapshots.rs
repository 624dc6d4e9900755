//! Snapshots of every derived coefficient of the course project (seed 000),
//! numeric (rounded to 10 significant digits, so they are stable across
//! platforms) and analytic (symbolic transfer functions, difference
//! equations and closed forms, in plain text and LaTeX). The key facts
//! behind them are asserted against the golden values in `project.rs`.

use std::fmt::Write as _;

use zplane_motor::project;
use zplane_motor::{DcMotor, Quantity, Value};
use zplane_poly::expr::{NumFormat, SciStyle, format_real};

const DIGITS: usize = 10;

/// `x` to `DIGITS` significant digits without trailing zeros, fixed point
/// for `1e-3 <= |x| < 1e6` (`1.866666667e-4` outside): one style of the one
/// number formatter.
fn round_sig(x: f64) -> String {
    let f = NumFormat {
        sci: SciStyle::Short,
        fixed: (-3, 6),
        trim_mantissa: true,
        ..NumFormat::significant(DIGITS)
    };
    format_real(x, &f).text(SciStyle::Short)
}

fn value_text(v: &Value) -> String {
    let r = |x: &f64| round_sig(*x);
    match v {
        Value::Real(x) => r(x),
        Value::Complex { re, im } => {
            let sign = if *im < 0.0 { "-" } else { "+" };
            format!("{} {sign} {}j", r(re), round_sig(im.abs()))
        }
        Value::Coeffs { var, values } => {
            let v: Vec<String> = values.iter().map(r).collect();
            format!("[{}] in {var}", v.join(", "))
        }
        Value::Series(values) => {
            let v: Vec<String> = values.iter().take(8).map(r).collect();
            let more = if values.len() > 8 { ", …" } else { "" };
            format!("[{}{more}] ({} samples)", v.join(", "), values.len())
        }
        other => format!("{other:?}"),
    }
}

fn numeric_table(qs: &[Quantity]) -> String {
    let mut s = String::new();
    for q in qs {
        let unit = q.unit.map(|u| format!(" {u}")).unwrap_or_default();
        let value = match &q.value {
            // Rounding noise between two exact methods: only its bound is stable.
            Value::Real(x) if q.name.ends_with("max_difference") => {
                assert!(*x < 1e-12, "{}: {x}", q.name);
                "< 1e-12".to_string()
            }
            v => value_text(v),
        };
        let _ = writeln!(s, "{} [{}] = {value}{unit}", q.name, q.id);
        if let Some(seed) = &q.seed {
            let verdict = if seed.agrees { "agrees" } else { "DIFFERS" };
            let _ = writeln!(s, "    seed: {} ({verdict})", seed.printed);
            if let Some(n) = &seed.note {
                let _ = writeln!(s, "    note: {n}");
            }
        }
    }
    s
}

#[test]
fn numeric_quantities() {
    let qs = project::quantities(&DcMotor::default()).unwrap();
    insta::assert_snapshot!("project_numeric", numeric_table(&qs));
}

#[test]
fn analytic_quantities() {
    let qs = project::quantities(&DcMotor::default()).unwrap();
    let mut s = String::new();
    let mut last = String::new();
    for q in &qs {
        // Series of one run share their LaTeX; print it once.
        let latex = q.latex();
        if latex.is_empty() || latex == last {
            continue;
        }
        let _ = writeln!(s, "{}: {}", q.name, latex);
        last = latex;
    }
    insta::assert_snapshot!("project_analytic", s);
}

#[test]
fn symbolic_results() {
    let m = DcMotor::default();
    let mut s = String::new();
    let a1 = project::a1(&m).unwrap();
    let _ = writeln!(s, "A-1");
    let _ = writeln!(s, "  Θ/I_a = {}", a1.theta_over_ia_sym);
    let _ = writeln!(s, "        = {}", a1.theta_over_ia_sym.zinv());
    let _ = writeln!(s, "  latex: {}", a1.theta_over_ia_sym.to_latex());
    let _ = writeln!(s, "  Ω_m/I_a = {}", a1.omega_over_ia_sym.zinv());
    let _ = writeln!(s, "  Θ/Ω_m = {}", a1.theta_over_omega_sym.zinv());
    let _ = writeln!(s, "  {}", a1.theta_eq_sym);
    let _ = writeln!(s, "  {}", a1.omega_eq_sym);
    let _ = writeln!(s, "  exact: Θ/I_a = {}", a1.theta_over_ia.zinv());
    let _ = writeln!(s, "  exact: {}", a1.theta_eq);
    let _ = writeln!(s, "  exact: {}", a1.omega_eq);

    let a2 = project::a2(&m).unwrap();
    let _ = writeln!(s, "A-2");
    let _ = writeln!(s, "  NSD(z) = {}", a2.nsd_sym);
    let _ = writeln!(s, "  latex: {}", a2.nsd_sym.to_latex());
    let _ = writeln!(s, "  {}", a2.eq_sym);
    let _ = writeln!(s, "  exact: NSD(z) = {}", a2.nsd_exact);
    let _ = writeln!(s, "  numeric: NSD(z) = {:.10}", a2.nsd.zinv());
    let _ = writeln!(s, "  numeric: {:.10}", a2.eq);

    let b2 = project::b2(&m).unwrap();
    let b1 = &b2.b1_problem;
    let _ = writeln!(s, "B-1");
    for (name, r) in [("C_1T", &b1.c1t_sym), ("C_2T", &b1.c2t_sym), ("C_3T", &b1.c3t_sym)] {
        let _ = writeln!(s, "  {name} = {r}");
        let _ = writeln!(s, "  latex: {}", r.to_latex());
    }
    for i in 0..2 {
        for j in 0..2 {
            let _ = writeln!(s, "  Φ_{}{} = {}", i + 1, j + 1, b1.phi_sym[i][j]);
        }
    }
    for i in 0..2 {
        let _ = writeln!(s, "  Γ_{} = {}", i + 1, b1.gamma_sym[i]);
    }
    let f = zplane_poly::expr::NumFormat::default();
    let _ = writeln!(s, "  (4) {}", b1.eq4.to_expr_symbolic().latex(&f));
    let _ = writeln!(s, "  (5) {}", b1.eq5.to_expr_symbolic().latex(&f));
    let _ = writeln!(s, "  (4) {:.10}", b1.eq4);
    let _ = writeln!(s, "  (5) {:.10}", b1.eq5);
    let f4 = zplane_motor::report::number_format(4);
    let _ = writeln!(s, "  (4) latex: {}", b1.eq4.to_expr().latex(&f4));
    let _ = writeln!(s, "  (5) latex: {}", b1.eq5.to_expr().latex(&f4));

    let _ = writeln!(s, "B-2");
    let _ = writeln!(s, "  I_a/(E_a - K_e Ω_m) = {}", b2.electrical_sym.zinv());
    let _ = writeln!(s, "  Ω_m/I_a = {}", b2.mechanical_sym.zinv());
    let _ = writeln!(s, "  I_a/E_a = {}", b2.ia_over_ea_sym);
    let _ = writeln!(s, "  Ω_m/E_a = {}", b2.w_over_ea_sym);
    let _ = writeln!(s, "  numeric: I_a/(E_a - K_e Ω_m) = {:.10}", b2.electrical.zinv());
    let _ = writeln!(s, "  numeric: Ω_m/I_a = {:.10}", b2.mechanical.zinv());
    let _ = writeln!(s, "  numeric: I_a/E_a = {:.10}", b2.ia_over_ea);
    let _ = writeln!(s, "  numeric: Ω_m/E_a = {:.10}", b2.w_over_ea);

    let b3 = project::b3(&m).unwrap();
    let _ = writeln!(s, "B-3");
    let _ = writeln!(s, "  cascade Ω_m/E_a = {}", b3.cascade_w_over_ea_sym);
    let _ = writeln!(s, "  numeric: cascade Ω_m/E_a = {:.10}", b3.cascade_w_over_ea);
    let _ = writeln!(s, "  numeric: cascade I_a/E_a = {:.10}", b3.cascade_ia_over_ea);
    let _ = writeln!(s, "  {}", b3.explanation);
    let _ = writeln!(s, "  cascade diagram:\n{}", b3.cascade_diagram);
    let _ = writeln!(s, "  reduced: {}", b3.cascade_reduction);
    let _ = writeln!(s, "  latex: {}", b3.cascade_reduction_form.latex(&f));
    let _ = writeln!(s, "  numeric: {:.10}", b3.cascade_from_diagram);
    let _ = writeln!(s, "  Fig. 5 diagram:\n{}", b3.exact_diagram);
    let _ = writeln!(s, "  reduced: {}", b3.exact_reduction);
    let _ = writeln!(s, "  latex: {}", b3.exact_reduction_form.latex(&f));
    let _ = writeln!(s, "  numeric: {:.10}", b3.exact_from_diagram);
    insta::assert_snapshot!("project_symbolic", s);
}
