//! `zplane motor`: the DC-motor case study of the seeds — every derived
//! coefficient as a text table, as JSON by name, or the HTML report.

use clap::{Arg, ArgAction, ArgMatches, Command};
use zplane::motor::{DcMotor, MotorError, Quantity, Study, Value, report};

use crate::Output;
use crate::error::CliError;

/// The `motor` subcommand's arguments.
pub(crate) fn command() -> Command {
    Command::new("motor")
        .about("The DC-motor case study: derived coefficients, or the HTML report with --out")
        .arg(
            Arg::new("out")
                .long("out")
                .value_name("DIR")
                .help("write the self-contained HTML report into DIR and print its path"),
        )
        .arg(
            Arg::new("force")
                .long("force")
                .action(ArgAction::SetTrue)
                .help("with --out: replace a report already in DIR"),
        )
        .arg(Arg::new("set").long("set").value_name("NAME=VALUE").action(ArgAction::Append).help(
            "change a motor parameter (Rp, Lp, Kt, Ke, Jm, T), e.g. --set Rp=5.2; repeatable",
        ))
}

/// A motor error: a bad `--set` is bad input; a derivation that fails is not.
fn motor_err(e: MotorError) -> CliError {
    match e {
        MotorError::UnknownParam { .. } | MotorError::BadValue { .. } => {
            CliError::bad(e.to_string())
        }
        other => CliError::Failed { message: other.to_string() },
    }
}

/// The `--set` arguments as given, for messages (`T=1000`).
fn sets(m: &ArgMatches) -> Vec<String> {
    m.get_many::<String>("set").into_iter().flatten().cloned().collect()
}

/// A motor error in terms of what the user set: the report's own settings
/// (such as the responses' duration) are not the user's, so an error there
/// caused by a `--set T=…` speaks of `T`.
fn motor_err_for(e: MotorError, m: &ArgMatches) -> CliError {
    if let MotorError::BadValue { name, value, .. } = &e
        && name == "duration"
    {
        let t = sets(m)
            .into_iter()
            .find(|s| s.split_once('=').is_some_and(|(n, _)| n.trim().eq_ignore_ascii_case("t")));
        if let Some(t) = t {
            let min = value
                .parse::<f64>()
                .map_or(String::new(), |d| format!(" (at least {} s)", crate::num::real(d / 1e6)));
            return CliError::bad(format!(
                "--set {t}: the sample period is too short: the report's responses are {value} s long and would need more than 1e6 samples; expected a larger T{min}"
            ));
        }
    }
    motor_err(e)
}

/// Refuses derived quantities that are not finite: parameters far from the
/// seeds' make some derivations overflow (`--set T=1000` makes `e^{-T/τ}`
/// underflow and divide by zero), and NaN or infinity in a table is not an
/// answer.
fn check_finite(qs: &[Quantity], m: &ArgMatches) -> Result<(), CliError> {
    let finite = |v: &Value| match v {
        Value::Real(x) => x.is_finite(),
        Value::Complex { re, im } => re.is_finite() && im.is_finite(),
        Value::Coeffs { values, .. } | Value::Series(values) => {
            values.iter().all(|x| x.is_finite())
        }
        _ => true,
    };
    let bad: Vec<&str> = qs.iter().filter(|q| !finite(&q.value)).map(|q| q.name.as_str()).collect();
    if bad.is_empty() {
        return Ok(());
    }
    let shown: Vec<&str> = bad.iter().take(3).copied().collect();
    let more = if bad.len() > 3 { format!(" and {} more", bad.len() - 3) } else { String::new() };
    let set = sets(m);
    let msg = format!(
        "{} derived quantities are not finite ({}{more}): the derivation overflows",
        bad.len(),
        shown.join(", ")
    );
    if set.is_empty() {
        return Err(CliError::Failed { message: msg });
    }
    Err(CliError::bad(format!(
        "with --set {}: {msg}; expected parameters closer to the seeds' motor",
        set.join(" --set ")
    )))
}

/// The motor of the seeds with the `--set` changes applied, in order.
fn motor(m: &ArgMatches) -> Result<DcMotor, CliError> {
    let mut motor = DcMotor::default();
    for s in m.get_many::<String>("set").into_iter().flatten() {
        let Some((name, value)) = s.split_once('=') else {
            return Err(CliError::bad(format!(
                "--set {s}: expected NAME=VALUE, such as --set Rp=5.2"
            )));
        };
        motor.set(name.trim(), value.trim()).map_err(motor_err)?;
    }
    Ok(motor)
}

/// Runs `motor`: the study is derived once, and the table, the JSON and the
/// report all read it.
pub(crate) fn run(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let motor = motor(m)?;
    let study = Study::derive(&motor).map_err(|e| motor_err_for(e, m))?;
    check_finite(study.quantities(), m)?;
    if let Some(dir) = m.get_one::<String>("out") {
        let target = std::path::Path::new(dir).join(report::REPORT_FILE);
        if target.exists() && !m.get_flag("force") {
            return Err(CliError::bad(format!(
                "--out {dir}: {} already exists; expected a new directory, or --force to replace it",
                target.display()
            )));
        }
        let path =
            study.write_report(std::path::Path::new(dir)).map_err(|e| motor_err_for(e, m))?;
        let path = path.display().to_string();
        if out.json {
            let mut v = study.json();
            v["report"] = serde_json::json!(path);
            out.json(&v);
        } else {
            out.line(&format!("report written to {path}"));
        }
        return Ok(());
    }
    if out.json {
        out.json(&study.json());
        return Ok(());
    }
    out.text(&study.text_table());
    Ok(())
}
