//! `zplane ztrans "<f(t)>"`: the Z-transform of a signal sampled every T,
//! exact and symbolic, with the signal back by the inverse transform.

use clap::{Arg, ArgMatches, Command, value_parser};
use serde_json::{Value, json};
use zplane::sym::{RatFn, Symbol, parse_ratfn};
use zplane::tf::TfError;
use zplane::tf::ztrans::{ZTransform, ztrans};

use crate::error::CliError;
use crate::show::poly_sym_json;
use crate::{Output, input};

/// The `ztrans` subcommand's arguments.
pub(crate) fn command() -> Command {
    Command::new("ztrans")
        .about("Z-transform of a signal f(t) sampled at t = kT, exact and symbolic")
        .arg(
            Arg::new("expr")
                .value_name("F(t)")
                .help("the signal in t, e.g. \"t + sin(w t)\" (with --param w)")
                .required(true)
                .allow_hyphen_values(true),
        )
        .arg(input::param_arg())
        .arg(
            Arg::new("T")
                .long("T")
                .value_name("T")
                .allow_hyphen_values(true)
                .help("sample period: a number of seconds or a name (default: the symbol T)"),
        )
        .arg(
            Arg::new("delay")
                .long("delay")
                .value_name("D")
                .value_parser(value_parser!(u32).range(0..=10_000))
                .help("delay the samples by D periods (a factor z^-D)"),
        )
}

fn tf_bad(e: TfError) -> CliError {
    CliError::bad(e.to_string())
}

/// The sample period: a positive number, or a name (`T` by default).
fn period(m: &ArgMatches, names: &mut Vec<String>) -> Result<(RatFn, Option<String>), CliError> {
    let text = m.get_one::<String>("T").map_or("T", String::as_str);
    let is_name = text.chars().next().is_some_and(|c| c.is_alphabetic() || c == '_');
    if is_name {
        let s = Symbol::try_new(text).map_err(|_| {
            CliError::bad(format!(
                "--T {text}: expected a positive number of seconds or a name such as T"
            ))
        })?;
        if matches!(text, "t" | "s" | "z" | "w") {
            return Err(CliError::bad(format!(
                "--T {text}: '{text}' is not available as the sample period's name; expected another name such as T"
            )));
        }
        if !names.iter().any(|n| n == text) {
            names.push(text.to_string());
        }
        return Ok((RatFn::var(s), Some(text.to_string())));
    }
    let q = input::positive("--T", text)?;
    Ok((RatFn::constant(q), None))
}

/// The declared parameters: identifiers other than `t` (the time) and `z`
/// (the transform's variable); `w` is a frequency here, not the w-plane.
pub(crate) fn params(m: &ArgMatches) -> Result<Vec<String>, CliError> {
    let Some(list) = m.get_one::<String>("param") else {
        return Ok(Vec::new());
    };
    let names: Vec<String> = list.split(',').map(|s| s.trim().to_string()).collect();
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) {
            return Err(CliError::bad(format!(
                "--param {list}: '{n}' is declared twice; expected each parameter once"
            )));
        }
        if Symbol::try_new(n).is_err() || matches!(n.as_str(), "t" | "z" | "e") {
            return Err(CliError::bad(format!(
                "--param {list}: '{n}' is not a parameter name here; expected identifiers such as a or w, other than t (the time), z and e"
            )));
        }
    }
    Ok(names)
}

/// Runs `ztrans`.
pub(crate) fn run(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let text = m.get_one::<String>("expr").map_or("", String::as_str);
    input::check_size("the signal", text)?;
    let mut names = params(m)?;
    let (t_period, t_name) = period(m, &mut names)?;
    names.insert(0, "t".to_string());
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let f = parse_ratfn(text, &refs).map_err(|e| input::sym_err("the signal", text, e))?;
    let mut zt: ZTransform = ztrans(&f, Symbol::new("t"), &t_period).map_err(tf_bad)?;
    if let Some(d) = m.get_one::<u32>("delay") {
        zt = zt.delayed(*d as usize);
    }
    let inverse = zt.inverse().ok();
    let closed = inverse.as_ref().map(ToString::to_string);
    if out.json {
        out.json(&json!({
            "signal": text,
            "domain": "z",
            "T": t_period.as_constant().map(|q| zplane::poly::coeff::q_to_f64(&q)),
            "T_symbol": t_name,
            "delay": zt.delay(),
            "num": poly_sym_json(zt.num()),
            "den": poly_sym_json(zt.den()),
            "text": zt.to_string(),
            "latex": zt.latex(),
            "sum": zt.sum_text(false),
            "closed_form": closed.map_or(Value::Null, Value::from),
        }));
        return Ok(());
    }
    if out.latex {
        out.line(&format!("F(z) = {} = {}", zt.sum_text(true), zt.latex()));
        return Ok(());
    }
    match &t_name {
        Some(_) => out.line(&format!("f(t) = {text}, sampled at t = kT")),
        None => out.line(&format!("f(t) = {text}, sampled at t = kT, T = {t_period}")),
    }
    let sum = zt.sum_text(false);
    let whole = zt.to_string();
    out.line(&format!("F(z) = {sum}"));
    if sum != whole {
        out.line(&format!("     = {whole}"));
    }
    match &closed {
        Some(c) => out.line(&format!("back: {c}")),
        None => out.line(
            "back: no closed form by partial fractions (oscillating factors have complex poles)",
        ),
    }
    Ok(())
}
