//! `zplane period <G(s)>`: a sampling period for G(s) by the textbook's
//! time-constant rule (`T = τ/10`) and the bandwidth rule
//! (`T = 2π/(k ω_b)`, `k` from 10 to 30), with the quantities they come
//! from (the library's `period::choose_period`).

use clap::{Arg, ArgAction, ArgMatches, Command};
use serde_json::{Value, json};
use zplane::tf::TfError;
use zplane::tf::any::Plane;
use zplane::tf::period::{PeriodChoice, PeriodOptions, PeriodRule};

use crate::error::CliError;
use crate::show::{numeric_line, tf_err};
use crate::{Output, input, json, num};

/// The `period` subcommand's arguments.
pub(crate) fn command() -> Command {
    Command::new("period")
        .about("Choose a sampling period T for G(s): a tenth of the dominant time constant, or from the closed-loop bandwidth")
        .arg(
            input::expr_arg("expr", "EXPR", "rational function of s, or a differential equation, e.g. \"2/(s(2s + 1))\""),
        )
        .arg(
            Arg::new("rule")
                .long("rule")
                .value_name("RULE")
                .value_parser(["time_constant", "bandwidth"])
                .default_value("time_constant")
                .help(
                    "which rule gives T: time_constant: T = τ/10; bandwidth: T = 2π/(20 ω_b), \
                     the middle of ω_s = 10 … 30 ω_b",
                ),
        )
        .arg(
            Arg::new("feedback")
                .long("feedback")
                .action(ArgAction::SetTrue)
                .help("read the time constant from the unity-feedback closed loop G/(1 + G)"),
        )
        .arg(input::param_arg())
}

/// Runs `period`.
pub(crate) fn run(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let text = &input::expr_text(m, "expr")?;
    let rule = match m.get_one::<String>("rule").map(String::as_str) {
        Some("bandwidth") => PeriodRule::Bandwidth,
        _ => PeriodRule::TimeConstant,
    };
    let closed_loop = m.get_flag("feedback");
    let names = input::params(m)?;
    let g = input::any_tf("<expr>", text, &names, Some(Plane::S)).map_err(|e| {
        // A function of another variable: say why s is asked for.
        match input::any_tf("<expr>", text, &names, None) {
            Ok(g) if g.plane() != Plane::S => CliError::bad(format!(
                "expected a function of s, found one of {}; a sampling period is chosen for a continuous G(s)",
                g.plane().name()
            )),
            _ => e,
        }
    })?;
    let popts = PeriodOptions { closed_loop };
    let (c, exact) = g.choose_period(&popts).map_err(|e| match e {
        TfError::Invalid { message } => CliError::bad(message),
        other => tf_err(other),
    })?;
    // The rule asked for, or the other where it gives nothing (said so).
    let chosen = c.period(rule).map(|t| (rule, t)).or_else(|| c.recommended());
    if out.json {
        let mut v = to_json(&c, chosen, closed_loop);
        // Exact values where the dominant pole is rational.
        if let Some((tau, t)) = &exact {
            v["time_constant_exact"] = Value::from(num::exact(tau));
            if chosen.is_some_and(|(r, _)| r == PeriodRule::TimeConstant) {
                v["T_exact"] = Value::from(num::exact(t));
            }
        }
        out.json(&v);
        return Ok(());
    }
    out.line(&format!("G(s) = {g}"));
    out.line("");
    let mut rows = vec![vec![
        if closed_loop { "closed-loop poles" } else { "poles" }.to_string(),
        numeric_line(&c.poles),
    ]];
    let dash = || "none".to_string();
    rows.push(vec![
        "dominant pole".to_string(),
        c.dominant_pole.map_or_else(dash, num::conjugates),
    ]);
    rows.push(vec![
        "time constant".to_string(),
        c.time_constant.map_or_else(dash, |t| format!("τ = 1/|Re p| = {} s", num::real(t))),
    ]);
    rows.push(vec![
        "time-constant rule".to_string(),
        c.period(PeriodRule::TimeConstant)
            .map_or_else(dash, |t| format!("T = τ/10 = {} s", num::real(t))),
    ]);
    rows.push(vec![
        "bandwidth".to_string(),
        c.bandwidth.map_or_else(dash, |b| {
            format!("ω_b = {} rad/s (half power, unity-feedback closed loop)", num::real(b))
        }),
    ]);
    let bw: Vec<String> = c
        .candidates
        .iter()
        .filter(|x| x.rule == PeriodRule::Bandwidth)
        .map(|x| format!("{} s (k = {})", num::real(x.t), x.factor))
        .collect();
    rows.push(vec![
        "bandwidth rule".to_string(),
        if bw.is_empty() { dash() } else { format!("T = 2π/(k ω_b): {}", bw.join(", ")) },
    ]);
    rows.push(vec![
        "T".to_string(),
        chosen.map_or_else(dash, |(r, t)| format!("{} s ({} rule)", num::real(t), rule_words(r))),
    ]);
    out.text(&crate::layout::table(&rows));
    for n in &c.notes {
        out.line(&format!("note: {n}"));
    }
    Ok(())
}

fn rule_words(r: PeriodRule) -> &'static str {
    match r {
        PeriodRule::TimeConstant => "time-constant",
        PeriodRule::Bandwidth => "bandwidth",
    }
}

/// The contract's `period` object: `T`, `rule`, `time_constant`,
/// `bandwidth`, `candidates: [{rule, T}]`, and the quantities behind them.
fn to_json(c: &PeriodChoice, chosen: Option<(PeriodRule, f64)>, closed_loop: bool) -> Value {
    let poles: Vec<Value> = c
        .poles
        .iter()
        .flat_map(|r| std::iter::repeat_n(json::complex(r.value), r.multiplicity))
        .collect();
    json!({
        "T": chosen.map(|(_, t)| t),
        "rule": chosen.map(|(r, _)| r.name()),
        "time_constant": c.time_constant,
        "dominant_pole": c.dominant_pole.map(json::complex),
        "poles": poles,
        "poles_of": if closed_loop { "closed_loop" } else { "G" },
        "bandwidth": c.bandwidth,
        "candidates": c.candidates.iter().map(|x| json!({
            "rule": x.rule.name(),
            "factor": x.factor,
            "T": x.t,
        })).collect::<Vec<_>>(),
        "notes": c.notes,
    })
}
