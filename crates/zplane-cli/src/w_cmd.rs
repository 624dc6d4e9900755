//! `zplane w <G(z)>` and `zplane unw <G(w)>`: to and from the w-plane,
//! `w = c (z - 1)/(z + 1)` with `c = 2/T` (Tustin) given `--T`, else `c = 1`.

use clap::{Arg, ArgMatches, Command};
use zplane::poly::{Coeff, FieldCoeff, Mobius, Poly, Q, Var};
use zplane::tf::{SamplePeriod, WScale};

use crate::error::CliError;
use crate::sym_tf::{SymTf, reduce_parts, show_sym};
use crate::tf_cmd::{ExactTf, show};
use crate::{Output, input};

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

/// The expression as given: exact, or symbolic with `--param`.
enum Read {
    Exact(ExactTf),
    Sym(SymTf),
}

/// Parses the expression in the expected variable and the optional `--T`.
fn read(m: &ArgMatches, var: Var) -> Result<(Read, Option<Q>), CliError> {
    let text = m.get_one::<String>("expr").map_or("", String::as_str);
    let t = m.get_one::<String>("T").map(|s| input::positive("--T", s)).transpose()?;
    let names = input::params(m)?;
    let check = |found: Option<Var>| match found.filter(|v| *v != var) {
        Some(v) => Err(CliError::bad(format!(
            "expected a function of {}, found one of {}",
            var.name(),
            v.name()
        ))),
        None => Ok(()),
    };
    if names.is_empty() {
        let (r, found) = input::ratio("<expr>", text)?;
        check(found)?;
        return Ok((Read::Exact(ExactTf::reduce(r, var, t.clone())), t));
    }
    let (r, found) = input::sym_ratio("<expr>", text, &names)?;
    check(found)?;
    Ok((Read::Sym(SymTf::reduce(r, var, t.clone(), &names)), t))
}

/// The scale `c` of `w = c (z - 1)/(z + 1)`: Tustin's `2/T`, or `1` without
/// a sample period (the unit map, which does not involve one).
fn scale(t: Option<&Q>) -> Result<Q, CliError> {
    match t {
        Some(t) => {
            let tp =
                SamplePeriod::try_exact(t.clone()).map_err(|e| CliError::bad(e.to_string()))?;
            Ok(WScale::tustin(&tp).exact().cloned().unwrap_or_else(|| Q::from_i64(2) / t))
        }
        None => Ok(Q::one()),
    }
}

/// `G(w) = G(z)` at `z = (c + w)/(c - w)`: numerator and denominator, both
/// of the common degree `n = max(deg num, deg den)`, exact over any field.
fn z_to_w<C: FieldCoeff>(num: &Poly<C>, den: &Poly<C>, c: &Q) -> (Poly<C>, Poly<C>) {
    let c = C::from_q(c);
    let m = Mobius::new(C::one(), c.clone(), -C::one(), c);
    let n = num.degree().unwrap_or(0).max(den.degree().unwrap_or(0));
    reduce_parts(num.mobius_deg(&m, n), den.mobius_deg(&m, n))
}

/// `G(z) = G(w)` at `w = c (z - 1)/(z + 1)`.
fn w_to_z<C: FieldCoeff>(num: &Poly<C>, den: &Poly<C>, c: &Q) -> (Poly<C>, Poly<C>) {
    let c = C::from_q(c);
    let m = Mobius::new(c.clone(), -c, C::one(), C::one());
    let n = num.degree().unwrap_or(0).max(den.degree().unwrap_or(0));
    reduce_parts(num.mobius_deg(&m, n), den.mobius_deg(&m, n))
}

/// Runs `w`.
pub(crate) fn run_w(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let (g, t) = read(m, Var::Z)?;
    let c = scale(t.as_ref())?;
    match g {
        Read::Exact(g) => {
            let (num, den) = z_to_w(&g.num, &g.den, &c);
            let w =
                ExactTf { domain: Var::W, t, num: num.with_var(Var::W), den: den.with_var(Var::W) };
            show(&w, "poly", out)?;
            if !out.json && !out.latex {
                out.line(&format!("Bode form  {}", w.bode_text(false)?));
            }
        }
        Read::Sym(g) => {
            let (num, den) = z_to_w(&g.num, &g.den, &c);
            let w = SymTf {
                domain: Var::W,
                t,
                num: num.with_var(Var::W),
                den: den.with_var(Var::W),
                params: g.params,
                t_sym: None,
            };
            show_sym(&w, "poly", out)?;
        }
    }
    Ok(())
}

/// Runs `unw`.
pub(crate) fn run_unw(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let (g, t) = read(m, Var::W)?;
    let c = scale(t.as_ref())?;
    match g {
        Read::Exact(g) => {
            let (num, den) = w_to_z(&g.num, &g.den, &c);
            let z =
                ExactTf { domain: Var::Z, t, num: num.with_var(Var::Z), den: den.with_var(Var::Z) };
            show(&z, "poly", out)
        }
        Read::Sym(g) => {
            let (num, den) = w_to_z(&g.num, &g.den, &c);
            let z = SymTf {
                domain: Var::Z,
                t,
                num: num.with_var(Var::Z),
                den: den.with_var(Var::Z),
                params: g.params,
                t_sym: None,
            };
            show_sym(&z, "poly", out)
        }
    }
}
