//! `zplane w <G(z)>` and `zplane unw <G(w)>`: to and from the w-plane,
//! `w = c (z - 1)/(z + 1)` with `c = 2/T` (Tustin) given `--T`, else `c = 1`.

use clap::{Arg, ArgMatches, Command};
use zplane::poly::{Var, Q};
use zplane::tf::{SamplePeriod, Tf, W, Z};

use crate::error::CliError;
use crate::tf_cmd::{show, tf_err, ExactTf};
use crate::{input, Output};

fn with_args(c: Command, what: &str) -> Command {
    c.arg(
        Arg::new("expr")
            .value_name("EXPR")
            .help(what.to_string())
            .required(true)
            .allow_hyphen_values(true),
    )
    .arg(
        Arg::new("T")
            .long("T")
            .value_name("T")
            .allow_hyphen_values(true)
            .help("sample period in seconds: Tustin's w = (2/T)(z - 1)/(z + 1); without it w = (z - 1)/(z + 1)"),
    )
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

/// Parses the expression in the expected variable and the optional `--T`.
fn read(m: &ArgMatches, var: Var) -> Result<(ExactTf, Option<Q>), CliError> {
    let text = m.get_one::<String>("expr").map_or("", String::as_str);
    let t = m.get_one::<String>("T").map(|s| input::positive("--T", s)).transpose()?;
    let (r, found) = input::ratio("<expr>", text)?;
    if let Some(v) = found.filter(|v| *v != var) {
        return Err(CliError::bad(format!(
            "expected a function of {}, found one of {}",
            var.name(),
            v.name()
        )));
    }
    Ok((ExactTf::reduce(r, var, t.clone()), t))
}

fn period(t: &Q) -> Result<SamplePeriod, CliError> {
    SamplePeriod::try_exact(t.clone()).map_err(|e| CliError::bad(e.to_string()))
}

/// Runs `w`.
pub(crate) fn run_w(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let (g, t) = read(m, Var::Z)?;
    // The sample period of the z-domain value only matters for Tustin's map.
    let tp = match &t {
        Some(t) => period(t)?,
        None => SamplePeriod::new(1.0),
    };
    let gz = Tf::<Z, Q>::try_new(g.num, g.den, Z::with_period(tp.clone())).map_err(tf_err)?;
    let gw = match &t {
        Some(_) => gz.to_w_tustin(),
        None => gz.to_w(W::unit()),
    };
    let (num, den, _) = gw.into_parts();
    let w = ExactTf { domain: Var::W, t, num: num.with_var(Var::W), den: den.with_var(Var::W) };
    show(&w, "poly", out)?;
    if !out.json && !out.latex {
        out.line(&format!("Bode form  {}", w.bode_text(false)?));
    }
    Ok(())
}

/// Runs `unw`.
pub(crate) fn run_unw(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let (g, t) = read(m, Var::W)?;
    let (wd, tp) = match &t {
        Some(t) => {
            let tp = period(t)?;
            (W::tustin(&tp), tp)
        }
        None => (W::unit(), SamplePeriod::new(1.0)),
    };
    let gw = Tf::<W, Q>::try_new(g.num, g.den, wd).map_err(tf_err)?;
    let gz = gw.to_z_with(tp);
    let (num, den, _) = gz.into_parts();
    let z = ExactTf { domain: Var::Z, t, num: num.with_var(Var::Z), den: den.with_var(Var::Z) };
    show(&z, "poly", out)
}
