//! `zplane ztrans "<f(t)>"`: the Z-transform of a signal sampled every T,
//! exact and symbolic, with the signal back by the inverse transform.

use clap::{Arg, ArgMatches, Command, value_parser};
use serde_json::{Value, json};
use zplane::sym::{Symbol, parse_ratfn};
use zplane::tf::TfError;
use zplane::tf::ztrans::{ZTransform, ztrans};

use crate::error::CliError;
use crate::show::poly_sym_json;
use crate::{Output, input};

/// The `ztrans` subcommand's arguments.
pub(crate) fn command() -> Command {
    Command::new("ztrans")
        .about("Z-transform of a signal f(t) sampled at t = kT, exact and symbolic")
        .arg(input::expr_arg(
            "expr",
            "F(t)",
            "the signal in t, e.g. \"t + sin(w t)\" (with --param w)",
        ))
        .arg(input::param_arg())
        .arg(input::period_arg(
            "sample period: a number of seconds or a name (default: the symbol T)",
        ))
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

/// Runs `ztrans`.
pub(crate) fn run(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let text = &input::expr_text(m, "expr")?;
    input::check_size("the signal", text)?;
    // `w` is a frequency here (sin(w t)), not the w-plane.
    let mut names = input::params_except(
        m,
        &["t", "z", "e"],
        "identifiers such as a or w, other than t (the time), z and e",
    )?;
    let period = input::signal_period(m, &mut names)?;
    let t_period = period.to_ratfn();
    let t_name = period.as_symbol().map(ToString::to_string);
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
