//! `zplane pzmap <G>`: the poles and zeros of a transfer function with
//! their multiplicities and exact forms, where they lie (exact counts inside,
//! on and outside the unit circle for a function of z), and with `--svg` the
//! pole-zero map. With `--T` each pole of a function of z is also given as
//! the continuous pole it samples, `s = ln(z)/T` (principal branch).

use clap::{Arg, ArgMatches, Command};
use serde_json::{Value, json};
use zplane::poly::{Complex64, Var};
use zplane::tf::Period;

use crate::error::CliError;
use crate::roots_cmd::{RootRow, SAME_DOUBLE_NOTE, exact_cell, marked};
use crate::show::{lhs, roots_of, tf_err, to_json};
use crate::{Output, input, json, layout, num};

/// The `pzmap` subcommand's arguments.
pub(crate) fn command() -> Command {
    Command::new("pzmap")
        .about("Poles and zeros with multiplicities, where they lie, and the pole-zero map")
        .arg(input::expr_arg(
            "expr",
            "EXPR",
            "G(z), G(s) or G(w), e.g. \"(z^2 - z + 0.02)/(z^3 - 2.4z^2 + z - 0.4)\"",
        ))
        .arg(input::period_arg("sample period in seconds: gives each pole of G(z) as s = ln(z)/T"))
        .arg(Arg::new("svg").long("svg").value_name("FILE").help("write the pole-zero map as SVG"))
}

/// The continuous pole `s = ln(z)/T` that a pole `z` samples (`None` at
/// `z = 0`, which no finite `s` maps to).
fn s_of(z: Complex64, t: f64) -> Option<Complex64> {
    (z.norm() > 0.0).then(|| Complex64::new(z.norm().ln(), z.arg()) / t)
}

fn rows_json(rows: &[RootRow], t: Option<f64>) -> Vec<Value> {
    rows.iter()
        .map(|r| {
            let mut v = json!({
                "re": r.value.re,
                "im": r.value.im,
                "abs": r.value.norm(),
                "multiplicity": r.multiplicity,
                "exact": r.exact(),
            });
            if let Some(t) = t {
                v["s"] = s_of(r.value, t).map_or(Value::Null, json::complex);
            }
            v
        })
        .collect()
}

/// The table of the poles or zeros: the values told apart as `roots` tells
/// them apart (more digits where they would print alike, `*` and a note
/// where they are the same double).
fn table(
    what: &str,
    rows: &[RootRow],
    algebraic: &[Option<String>],
    var: &str,
    t: Option<f64>,
) -> String {
    let values: Vec<Complex64> = rows.iter().map(|r| r.value).collect();
    let same = num::same_doubles(&values);
    let mut head = vec![what.to_string(), format!("|{var}|"), "multiplicity".into()];
    let show_exact = rows.iter().any(|r| r.exact_expr.is_some()) || same.contains(&true);
    if show_exact {
        head.push("exact".into());
    }
    if t.is_some() {
        head.push("s = ln(z)/T".into());
    }
    let s_texts = t.map(|t| {
        let s: Vec<Option<Complex64>> = values.iter().map(|&z| s_of(z, t)).collect();
        let known: Vec<Complex64> = s.iter().flatten().copied().collect();
        let mut texts = num::distinct_complexes(&known).into_iter();
        s.iter()
            .map(|s| match s {
                Some(_) => texts.next().unwrap_or_default(),
                None => "-∞ (z = 0)".into(),
            })
            .collect::<Vec<String>>()
    });
    let texts = num::distinct_complexes(&values);
    let mut out = vec![head];
    for (i, (r, text)) in rows.iter().zip(texts).enumerate() {
        let mut row =
            vec![marked(text, same[i]), num::real(r.value.norm()), r.multiplicity.to_string()];
        if show_exact {
            row.push(exact_cell(r.exact(), algebraic[i].clone(), same[i]));
        }
        if let Some(s) = &s_texts {
            row.push(s[i].clone());
        }
        out.push(row);
    }
    let mut text = layout::table(&out);
    if same.contains(&true) {
        text.push('\n');
        text.push_str(SAME_DOUBLE_NOTE);
        text.push('\n');
    }
    text
}

/// Each root once per multiplicity, for the figure.
fn points(rows: &[RootRow]) -> Vec<Complex64> {
    rows.iter().flat_map(|r| std::iter::repeat_n(r.value, r.multiplicity)).collect()
}

/// Runs `pzmap`.
pub(crate) fn run(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let text = &input::expr_text(m, "expr")?;
    let t = m.get_one::<String>("T").map(|s| input::positive("--T", s)).transpose()?;
    let (tf, cancelled) = input::any_tf_cancelled("<expr>", text)?;
    let domain = tf.plane().var();
    if t.is_some() && domain != Var::Z {
        return Err(CliError::bad(format!(
            "--T maps the poles of a function of z to s = ln(z)/T; expected a function of z, found one of {}",
            domain.name()
        )));
    }
    if tf.exact_parts().is_some_and(|(num, _)| num.is_zero()) {
        return Err(CliError::bad(
            "the function is identically zero, so every point is a zero; expected a non-zero function",
        ));
    }
    let tf = match t.clone() {
        Some(t) => tf
            .with_period(Period::exact(t).map_err(|e| CliError::bad(e.to_string()))?)
            .map_err(tf_err)?,
        None => tf,
    };
    let (num, den) = tf.exact_parts().expect("exact input");
    let ((poles, pole_alg), (zeros, zero_alg)) = (roots_of(den), roots_of(num));
    let tf64 = t.as_ref().map(zplane::poly::coeff::q_to_f64);
    let count = (domain == Var::Z).then(|| den.count_roots_in_unit_disk());
    if let Some(path) = m.get_one::<String>("svg") {
        let plane = match domain {
            Var::S => zplane_plot::Plane::S,
            Var::W => zplane_plot::Plane::W,
            _ => zplane_plot::Plane::Z,
        };
        let (p, z) = (points(&poles), points(&zeros));
        if p.is_empty() && z.is_empty() {
            return Err(CliError::bad(
                "a constant has neither poles nor zeros, so there is no map to draw",
            ));
        }
        let svg = zplane_plot::pole_zero_map_svg(
            &p,
            &z,
            plane,
            &zplane_plot::PlotOptions {
                title: Some(format!("{} = {tf}", lhs(&tf))),
                ..Default::default()
            },
        )
        .map_err(|e| CliError::Failed { message: e.to_string() })?;
        std::fs::write(path, svg)
            .map_err(|e| CliError::Failed { message: format!("cannot write {path}: {e}") })?;
        if !out.json {
            out.line(&format!("figure written to {path}"));
        }
    }
    if out.json {
        let mut v = to_json(&tf)?;
        v["poles"] = Value::from(rows_json(&poles, tf64));
        v["zeros"] = Value::from(rows_json(&zeros, tf64));
        v["cancelled_degree"] = json!(cancelled);
        v["unit_circle"] = count
            .map_or(Value::Null, |c| json!({"inside": c.inside, "on": c.on, "outside": c.outside}));
        out.json(&v);
        return Ok(());
    }
    out.line(&format!("{} = {tf}", lhs(&tf)));
    if cancelled > 0 {
        out.line(&format!(
            "(a common factor of degree {cancelled} of numerator and denominator cancelled)"
        ));
    }
    let var = domain.name();
    for (what, rows, alg) in [("pole", &poles, &pole_alg), ("zero", &zeros, &zero_alg)] {
        out.line("");
        if rows.is_empty() {
            out.line(&format!("{what}s: none (finite)"));
        } else {
            out.text(&table(what, rows, alg, var, if what == "pole" { tf64 } else { None }));
        }
    }
    if let Some(c) = count {
        out.line("");
        out.line(&format!("poles: {c} (exact count)"));
    }
    Ok(())
}
