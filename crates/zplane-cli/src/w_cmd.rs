//! `zplane w <G(z)>` and `zplane unw <G(w)>`: to and from the w-plane,
//! `w = c (z - 1)/(z + 1)` with `c = 2/T` (Tustin) given `--T`, else `c = 1`.

use clap::{ArgMatches, Command};
use zplane::tf::Period;
use zplane::tf::any::{AnyTf, CoeffKind, Plane};

use crate::error::CliError;
use crate::show::{show, tf_err};
use crate::{Output, input};

fn with_args(c: Command, what: &'static str) -> Command {
    c.arg(input::expr_arg("expr", "EXPR", what))
    .arg(
        input::period_arg("sample period in seconds: Tustin's w = (2/T)(z - 1)/(z + 1); without it w = (z - 1)/(z + 1)"),
    )
    .arg(input::param_arg())
}

/// The `w` subcommand's arguments.
pub(crate) fn command_w() -> Command {
    with_args(
        Command::new("w").about("Map a z-domain function to the w-plane (bilinear transform)"),
        "rational function of z, e.g. \"0.1903/(z - 0.9048)\"",
    )
}

/// The `unw` subcommand's arguments.
pub(crate) fn command_unw() -> Command {
    with_args(
        Command::new("unw").about("Map a w-plane function back to the z-plane"),
        "rational function of w, e.g. \"2(1 - 0.05w)/(1 + 1.000833w)\"",
    )
}

/// Parses the expression in the expected plane, with the optional `--T`.
fn read(m: &ArgMatches, plane: Plane) -> Result<AnyTf, CliError> {
    let text = &input::expr_text(m, "expr")?;
    let t = m.get_one::<String>("T").map(|s| input::positive("--T", s)).transpose()?;
    let names = input::params(m)?;
    let g = input::any_tf("<expr>", text, &names, Some(plane))?;
    match t {
        Some(t) => g
            .with_period(Period::exact(t).map_err(|e| CliError::bad(e.to_string()))?)
            .map_err(tf_err),
        None => Ok(g),
    }
}

/// Runs `w`: `G(w) = G(z)` at `z = (c + w)/(c - w)` ([`AnyTf::to_w`]).
pub(crate) fn run_w(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let w = read(m, Plane::Z)?.to_w().map_err(tf_err)?;
    show(&w, "poly", out)?;
    if w.kind() == CoeffKind::Exact && !out.json && !out.latex {
        out.line(&format!("Bode form  {}", w.bode_text(false).map_err(tf_err)?));
    }
    Ok(())
}

/// Runs `unw`: `G(z) = G(w)` at `w = c (z - 1)/(z + 1)` ([`AnyTf::from_w`]).
pub(crate) fn run_unw(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let z = read(m, Plane::W)?.from_w().map_err(tf_err)?;
    show(&z, "poly", out)
}
