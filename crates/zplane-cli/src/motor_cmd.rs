//! `zplane motor`: the DC-motor case study of the seeds — every derived
//! coefficient as a text table, as JSON by name, or the HTML report.

use clap::{Arg, ArgAction, ArgMatches, Command};
use zplane::motor::{DcMotor, MotorError, report};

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

/// Runs `motor`.
pub(crate) fn run(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let motor = motor(m)?;
    if let Some(dir) = m.get_one::<String>("out") {
        let path = report::write_report(&motor, std::path::Path::new(dir)).map_err(motor_err)?;
        let path = path.display().to_string();
        if out.json {
            let mut v = report::json(&motor).map_err(motor_err)?;
            v["report"] = serde_json::json!(path);
            out.json(&v);
        } else {
            out.line(&format!("report written to {path}"));
        }
        return Ok(());
    }
    if out.json {
        let v = report::json(&motor).map_err(motor_err)?;
        out.json(&v);
        return Ok(());
    }
    let qs = report::quantities(&motor).map_err(motor_err)?;
    out.text(&report::text_table(&qs));
    Ok(())
}
