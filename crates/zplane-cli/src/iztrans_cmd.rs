//! `zplane iztrans "<F(z)>"`: the inverse of `ztrans`, the signal of a
//! Z-transform as the samples `f(kT)` in closed form, and in `t` when the
//! sample period is a number.

use clap::{Arg, ArgMatches, Command, value_parser};
use serde_json::{Value, json};
use zplane::tf::TfError;
use zplane::tf::any::{CoeffKind, Period, Plane};

use crate::error::CliError;
use crate::{Output, input, layout, num};

/// The most samples `iztrans` divides out exactly (symbolic samples grow).
const MAX_SAMPLES: usize = 20;

/// The `iztrans` subcommand's arguments.
pub(crate) fn command() -> Command {
    Command::new("iztrans")
        .about("Inverse Z-transform of F(z): the sampled signal f(kT) in closed form, and f(t)")
        .arg(
            input::expr_arg("expr", "F(z)", "a rational function of z, e.g. \"T z/(z - 1)^2\" or \"z/(z - exp(-a T))\" (with --param a)"),
        )
        .arg(input::param_arg())
        .arg(
            input::period_arg("sample period: a number of seconds (gives f(t)) or a name (default: the symbol T)"),
        )
        .arg(
            Arg::new("n")
                .long("n")
                .value_name("N")
                .value_parser(value_parser!(usize))
                .default_value("6")
                .help("number of samples, k = 0 … N-1, exact by long division (at most 20)"),
        )
}

fn tf_err(e: TfError) -> CliError {
    match e {
        TfError::NonCausal { .. } | TfError::ZeroDenominator { .. } => CliError::bad(e.to_string()),
        other => CliError::Failed { message: other.to_string() },
    }
}

/// The declared parameters and the sample period: a positive number, or a
/// name (`T` by default) that joins the parameters; the period's text.
fn names_and_period(
    m: &ArgMatches,
) -> Result<(Vec<String>, Option<zplane::poly::Q>, String), CliError> {
    // As for ztrans: `w` may be a frequency, the variable being z.
    let mut names = input::params_except(
        m,
        &["t", "k", "z", "e"],
        "identifiers such as a or w, other than t (the time), k (the sample), z and e",
    )?;
    let period = input::signal_period(m, &mut names)?;
    Ok((names, period.as_exact().cloned(), period.to_string()))
}

/// Runs `iztrans`.
pub(crate) fn run(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let text = &input::expr_text(m, "expr")?;
    let (names, period, t_text) = names_and_period(m)?;
    let n = m.get_one::<usize>("n").copied().unwrap_or(6);
    if n > MAX_SAMPLES {
        return Err(CliError::bad(format!(
            "--n {n}: iztrans gives its samples exactly; expected N at most {MAX_SAMPLES}"
        )));
    }
    let y = input::any_tf("<expr>", text, &names, Some(Plane::Z))?;
    let y = match &period {
        // Only labels the domain: the inverse reads the coefficients alone.
        Some(q) => y.with_period(Period::exact(q.clone()).map_err(tf_err)?).map_err(tf_err)?,
        None => y,
    };
    // Poles rational in the parameters: the symbolic closed form, and f(t).
    // Rational coefficients with other poles (an oscillation): the closed
    // form of invz, in k only.
    let (closed, latex, in_t) = match y.inverse_z_sym() {
        Ok(inv) => {
            let in_t = match &period {
                Some(q) => Some(inv.time_expr(q).map_err(tf_err)?),
                None => None,
            };
            (inv.to_string(), inv.latex(), in_t)
        }
        Err(e) if y.kind() != CoeffKind::Exact => return Err(tf_err(e)),
        Err(_) => {
            let inv = y.inverse_z().map_err(tf_err)?;
            (inv.to_string(), inv.latex().to_string(), None)
        }
    };
    let (exact, values) = crate::analysis_cmd::sym_samples(&y, n)?;
    let times: Option<Vec<f64>> = period.as_ref().map(|q| {
        let t = zplane::poly::coeff::q_to_f64(q);
        (0..n).map(|k| k as f64 * t).collect()
    });
    if out.json {
        let (num_json, den_json) = crate::show::parts_json(&y)?;
        out.json(&json!({
            "domain": "z",
            "T": period.as_ref().map(zplane::poly::coeff::q_to_f64),
            "T_symbol": if period.is_none() { Value::from(t_text) } else { Value::Null },
            "params": names,
            "num": num_json,
            "den": den_json,
            "text": crate::show::ratio_line(&y),
            "closed_form": closed,
            "closed_form_t": in_t.as_ref().map(|s| format!("f(t) = {s}")),
            "latex": latex,
            "k": (0..n).collect::<Vec<_>>(),
            "t": times,
            "first": values,
            "first_exact": exact,
        }));
        return Ok(());
    }
    if out.latex {
        out.line(&latex);
        return Ok(());
    }
    out.line(&format!("F(z) = {}", crate::show::ratio_line(&y)));
    out.line(&format!("f(kT) = {closed}"));
    if let Some(s) = &in_t {
        out.line(&format!("f(t) = {s}, T = {t_text}"));
    }
    out.line("");
    let mut rows = vec![vec!["k".to_string()]];
    if period.is_some() {
        rows[0].push("t (s)".to_string());
    }
    rows[0].push("f(kT)".to_string());
    let with_values = values.iter().all(Option::is_some)
        && exact.iter().any(|e| e.len() > 14 || e.contains(|c: char| c.is_alphabetic()));
    if with_values {
        rows[0].push("value".to_string());
    }
    for (k, e) in exact.iter().enumerate() {
        let mut row = vec![k.to_string()];
        if let Some(ts) = &times {
            row.push(num::real(ts[k]));
        }
        row.push(e.clone());
        if with_values {
            row.push(values[k].map_or(String::new(), num::real));
        }
        rows.push(row);
    }
    out.text(&layout::table(&rows));
    Ok(())
}
