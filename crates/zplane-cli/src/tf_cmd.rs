//! `zplane tf <expr>`: parse, cancel common factors exactly, show a form —
//! the library's [`AnyTf`](zplane::tf::AnyTf) does all three; this module
//! reads the arguments.

use clap::{Arg, ArgMatches, Command};
use zplane::tf::Period;
use zplane::tf::any::Plane;

use crate::error::CliError;
use crate::show::{show, tf_err};
use crate::{Output, input};

/// The `tf` subcommand's arguments.
pub(crate) fn command() -> Command {
    Command::new("tf")
        .about("Parse a transfer function, cancel common factors exactly, and print it")
        .arg(input::expr_arg(
            "expr",
            "EXPR",
            "rational expression in one variable s, z or w, e.g. \"0.368/(z - 0.368)\"",
        ))
        .arg(input::period_arg("sample period in seconds (exact decimal or fraction)"))
        .arg(input::param_arg())
        .arg(
            Arg::new("form")
                .long("form")
                .value_name("FORM")
                .value_parser(["poly", "zinv", "zpk", "bode"])
                .default_value("poly")
                .help(
                    "poly: ratio of polynomials; zinv: polynomials in z^-1; \
                     zpk: zero-pole-gain; bode: normalised Bode form (s or w)",
                ),
        )
}

/// Runs `tf`.
pub(crate) fn run(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let text = &input::expr_text(m, "expr")?;
    let t = m.get_one::<String>("T").map(|s| input::positive("--T", s)).transpose()?;
    let form = m.get_one::<String>("form").map_or("poly", String::as_str);
    let names = input::params(m)?;
    let g = input::any_tf("<expr>", text, &names, None)?;
    let g = match t {
        Some(_) if g.plane() == Plane::S => {
            return Err(CliError::bad(
                "--T was given for an s-domain function; a sample period belongs to z or w",
            ));
        }
        Some(t) => g
            .with_period(Period::exact(t).map_err(|e| CliError::bad(e.to_string()))?)
            .map_err(tf_err)?,
        None => g,
    };
    equation_note(text, g.plane(), out);
    show(&g, form, out)
}

/// Above the transfer function of an equation: where it came from, and
/// (for a differential equation) the zero initial conditions it assumes.
fn equation_note(text: &str, domain: Plane, out: &mut Output) {
    if text.contains('=') && !out.json && !out.latex {
        let how = if domain == Plane::S { "zero initial conditions" } else { "from rest" };
        out.line(&format!("from {} ({how})", text.trim()));
        out.line("");
    }
}
