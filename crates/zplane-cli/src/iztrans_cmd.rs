//! `zplane iztrans "<F(z)>"`: the inverse of `ztrans`, the signal of a
//! Z-transform as the samples `f(kT)` in closed form, and in `t` when the
//! sample period is a number.

use clap::{Arg, ArgMatches, Command, value_parser};
use serde_json::{Value, json};
use zplane::poly::{ToComplex, Var};
use zplane::sym::RatFn;
use zplane::tf::analysis::invz::{inverse_z, power_series};
use zplane::tf::analysis::invz_sym::inverse_z_sym;
use zplane::tf::{SamplePeriod, Tf, TfError, Z};

use crate::error::CliError;
use crate::show::poly_sym_json;
use crate::{Output, input, layout, num};
use zplane::tf::any::render::ratio_text;

/// The most samples `iztrans` divides out exactly (symbolic samples grow).
const MAX_SAMPLES: usize = 20;

/// The `iztrans` subcommand's arguments.
pub(crate) fn command() -> Command {
    Command::new("iztrans")
        .about("Inverse Z-transform of F(z): the sampled signal f(kT) in closed form, and f(t)")
        .arg(
            Arg::new("expr")
                .value_name("F(z)")
                .help("a rational function of z, e.g. \"T z/(z - 1)^2\" or \"z/(z - exp(-a T))\" (with --param a)")
                .required(true)
                .allow_hyphen_values(true),
        )
        .arg(input::param_arg())
        .arg(
            Arg::new("T")
                .long("T")
                .value_name("T")
                .allow_hyphen_values(true)
                .help("sample period: a number of seconds (gives f(t)) or a name (default: the symbol T)"),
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
/// name (`T` by default) that joins the parameters.
fn names_and_period(
    m: &ArgMatches,
) -> Result<(Vec<String>, Option<zplane::poly::Q>, String), CliError> {
    // As for ztrans: `w` may be a frequency, the variable being z.
    let mut names = crate::ztrans_cmd::params(m)?;
    for n in &names {
        if matches!(n.as_str(), "t" | "k") {
            return Err(CliError::bad(format!(
                "--param: '{n}' is not a parameter name here; expected names other than t (the time) and k (the sample)"
            )));
        }
    }
    let text = m.get_one::<String>("T").map_or("T", String::as_str);
    if text.chars().next().is_some_and(|c| c.is_alphabetic() || c == '_') {
        if zplane::sym::Symbol::try_new(text).is_err()
            || matches!(text, "t" | "k" | "z" | "s" | "w" | "e")
        {
            return Err(CliError::bad(format!(
                "--T {text}: expected a positive number of seconds or a name such as T"
            )));
        }
        if !names.iter().any(|n| n == text) {
            names.push(text.to_string());
        }
        return Ok((names, None, text.to_string()));
    }
    let q = input::positive("--T", text)?;
    Ok((names, Some(q), text.to_string()))
}

/// Runs `iztrans`.
pub(crate) fn run(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let text = m.get_one::<String>("expr").map_or("", String::as_str);
    let (names, period, t_text) = names_and_period(m)?;
    let n = m.get_one::<usize>("n").copied().unwrap_or(6);
    if n > MAX_SAMPLES {
        return Err(CliError::bad(format!(
            "--n {n}: iztrans gives its samples exactly; expected N at most {MAX_SAMPLES}"
        )));
    }
    let (r, var) = input::sym_ratio("<expr>", text, &names)?;
    if let Some(v) = var.filter(|v| *v != Var::Z) {
        return Err(CliError::bad(format!("expected a function of z, found one of {}", v.name())));
    }
    let domain = match &period {
        Some(q) => Z::with_period(SamplePeriod::try_exact(q.clone()).map_err(tf_err)?),
        // Only labels the domain: the inverse reads the coefficients alone.
        None => Z::new(1.0),
    };
    let y: Tf<Z, RatFn> =
        Tf::try_new(r.num.with_var(Var::Z), r.den.with_var(Var::Z), domain).map_err(tf_err)?;
    // Poles rational in the parameters: the symbolic closed form, and f(t).
    // Rational coefficients with other poles (an oscillation): the closed
    // form of invz, in k only.
    let (closed, latex, in_t) = match inverse_z_sym(&y) {
        Ok(inv) => {
            let in_t = match &period {
                Some(q) => Some(inv.time_expr(q).map_err(tf_err)?),
                None => None,
            };
            (inv.to_string(), inv.latex(), in_t)
        }
        Err(e) => {
            let q = |p: &zplane::poly::Poly<RatFn>| {
                p.coeffs().iter().map(RatFn::as_constant).collect::<Option<Vec<_>>>()
            };
            let (Some(nq), Some(dq)) = (q(y.num()), q(y.den())) else {
                return Err(tf_err(e));
            };
            let yq: Tf<Z, zplane::poly::Q> = Tf::try_new(
                zplane::poly::Poly::from_ascending(nq),
                zplane::poly::Poly::from_ascending(dq),
                y.domain().clone(),
            )
            .map_err(tf_err)?;
            let inv = inverse_z(&yq).map_err(tf_err)?;
            (inv.to_string(), inv.latex().to_string(), None)
        }
    };
    let series = power_series(&y, n).map_err(tf_err)?;
    let exact: Vec<String> = series.iter().map(ToString::to_string).collect();
    let values: Vec<Option<f64>> = series
        .iter()
        .map(|c| zplane::sym::real::is_constant(c).then(|| c.to_complex().re))
        .collect();
    let times: Option<Vec<f64>> = period.as_ref().map(|q| {
        let t = zplane::poly::coeff::q_to_f64(q);
        (0..n).map(|k| k as f64 * t).collect()
    });
    if out.json {
        out.json(&json!({
            "domain": "z",
            "T": period.as_ref().map(zplane::poly::coeff::q_to_f64),
            "T_symbol": if period.is_none() { Value::from(t_text) } else { Value::Null },
            "params": names,
            "num": poly_sym_json(y.num()),
            "den": poly_sym_json(y.den()),
            "text": ratio_text(y.num(), y.den()),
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
    out.line(&format!("F(z) = {}", ratio_text(y.num(), y.den())));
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
