//! Reading the expressions and numbers given on the command line.

use clap::ArgMatches;
use zplane::poly::parse::{Ratio, ratio_to_poly};
use zplane::poly::{ParseError, Poly, Q, Var};
use zplane::sym::{RatFn, SymError};
use zplane::tf::TfError;
use zplane::tf::any::{AnyTf, Parse, Period, Plane};

use crate::error::CliError;

/// Most bytes read from one argument or file (1 MiB); larger input is bad
/// input, refused before it is parsed (a file is read no further than this).
pub(crate) const MAX_INPUT_BYTES: usize = 1 << 20;

/// Refuses an argument longer than [`MAX_INPUT_BYTES`].
pub(crate) fn check_size(what: &str, text: &str) -> Result<(), CliError> {
    if text.len() > MAX_INPUT_BYTES {
        return Err(CliError::bad(format!(
            "{what} is {} bytes, above the input limit of {MAX_INPUT_BYTES} bytes (1 MiB); expected a shorter input",
            text.len()
        )));
    }
    Ok(())
}

/// Reads a file of at most [`MAX_INPUT_BYTES`] bytes as UTF-8 text, reading
/// no further than one byte past the limit (so `/dev/zero` is refused, not
/// read until memory runs out).
pub(crate) fn read_file(path: &str, expected: &str) -> Result<String, CliError> {
    let cannot =
        |e: std::io::Error| CliError::bad(format!("cannot read {path}: {e}; expected {expected}"));
    let f = std::fs::File::open(path).map_err(cannot)?;
    read_bounded(f, path, expected)
}

/// Reads standard input as [`read_file`] reads a file.
pub(crate) fn read_stdin(expected: &str) -> Result<String, CliError> {
    read_bounded(std::io::stdin().lock(), "stdin", expected)
}

/// Reads at most [`MAX_INPUT_BYTES`] bytes of UTF-8 text from `source`
/// (named `name` in errors), counting the bytes while reading: one byte past
/// the limit is refused without reading further.
fn read_bounded(
    source: impl std::io::Read,
    name: &str,
    expected: &str,
) -> Result<String, CliError> {
    use std::io::Read;
    let mut bytes = Vec::new();
    source
        .take(MAX_INPUT_BYTES as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| CliError::bad(format!("cannot read {name}: {e}; expected {expected}")))?;
    if bytes.len() > MAX_INPUT_BYTES {
        return Err(CliError::bad(format!(
            "{name} is longer than the input limit of {MAX_INPUT_BYTES} bytes (1 MiB); expected {expected}"
        )));
    }
    String::from_utf8(bytes).map_err(|e| {
        CliError::bad(format!(
            "{name} is not UTF-8 text (invalid byte at offset {}); expected {expected}",
            e.utf8_error().valid_up_to()
        ))
    })
}

/// Where an expression argument says its text is: `-` is standard input,
/// `@path` a file (an expression never begins with `@`), anything else the
/// expression itself (`None`). The name is the one errors use (`stdin`, the
/// path).
pub(crate) fn expr_source(arg: &str) -> Option<&str> {
    if arg == "-" { Some("stdin") } else { arg.strip_prefix('@') }
}

/// Where the expression argument of a command's matches `m` was read from
/// (`stdin` or a file's path), when it was read by [`expr_text`] rather than
/// given as the argument itself.
pub(crate) fn positional_source(m: &ArgMatches) -> Option<String> {
    ["expr", "poly"].iter().find_map(|id| {
        let arg = m.try_get_one::<String>(id).ok().flatten()?;
        expr_source(arg).map(str::to_string)
    })
}

/// The text of the expression argument `id` (`expr`, `poly`): the argument
/// itself, or read from standard input (`-`) or a file (`@path`), at most
/// [`MAX_INPUT_BYTES`] bytes, counted while reading. Trailing white space
/// (a file's last newline) is dropped; an empty file or input is bad input.
pub(crate) fn expr_text(m: &ArgMatches, id: &str) -> Result<String, CliError> {
    let arg = m.get_one::<String>(id).map_or("", String::as_str);
    let label = format!("<{id}>");
    let expected = format!("an expression for {label}");
    let text = match expr_source(arg) {
        None => return Ok(arg.to_string()),
        Some("") => {
            return Err(CliError::bad(format!(
                "{label} is '@' without a file name; expected @FILE (a file holding the expression), - for standard input, or the expression"
            )));
        }
        Some(_) if arg == "-" => read_stdin(&expected)?,
        Some(path) => read_file(path, &expected)?,
    };
    let text = text.trim_end();
    if text.trim_start().is_empty() {
        let name = expr_source(arg).unwrap_or(arg);
        return Err(CliError::bad(format!("{name} is empty; expected {expected}")));
    }
    Ok(text.to_string())
}

/// The positional argument `id` (`expr`, `poly`) that every command reads
/// its expression from; it may begin with `-` (`-z^2 + 1`), and `-` or
/// `@FILE` read it from standard input or a file ([`expr_text`]).
pub(crate) fn expr_arg(
    id: &'static str,
    value_name: &'static str,
    help: &'static str,
) -> clap::Arg {
    clap::Arg::new(id)
        .value_name(value_name)
        .help(format!("{help}; @FILE reads it from a file, - from standard input"))
        .required(true)
        .allow_hyphen_values(true)
}

/// The `--T` flag: the sample period (a number, or a name where the
/// command takes one).
pub(crate) fn period_arg(help: &'static str) -> clap::Arg {
    clap::Arg::new("T").long("T").value_name("T").allow_hyphen_values(true).help(help)
}

/// The `--param` flag: parameters the coefficients may use.
pub(crate) fn param_arg() -> clap::Arg {
    clap::Arg::new("param")
        .long("param")
        .value_name("NAMES")
        .help("parameters the coefficients may use, comma-separated (K or Rp,Lp)")
}

/// The declared parameter names of `--param` (none without the flag):
/// identifiers other than the variables s, z and w.
pub(crate) fn params(m: &ArgMatches) -> Result<Vec<String>, CliError> {
    params_except(m, &["s", "z", "w"], "identifiers such as K or Kp, other than s, z and w")
}

/// The declared parameter names of `--param`, each an identifier once, none
/// of them in `reserved` (the names the command gives a meaning of its own;
/// `expected` says which, for the error).
pub(crate) fn params_except(
    m: &ArgMatches,
    reserved: &[&str],
    expected: &str,
) -> Result<Vec<String>, CliError> {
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
        let ok = n.chars().next().is_some_and(|c| c.is_alphabetic() || c == '_')
            && n.chars().all(|c| c.is_alphanumeric() || c == '_');
        if !ok || reserved.contains(&n.as_str()) {
            return Err(CliError::bad(format!(
                "--param {list}: '{n}' is not a parameter name here; expected {expected}"
            )));
        }
    }
    Ok(names)
}

/// Names a sampled signal's commands (`ztrans`, `iztrans`) keep: the time
/// `t`, the sample `k`, the variables s, z and w, and Euler's `e`.
const SIGNAL_NAMES: [&str; 6] = ["t", "k", "s", "z", "w", "e"];

/// The `--T` of a sampled signal's command: a positive number of seconds,
/// or a name (`T` without the flag) that joins the declared `names`.
pub(crate) fn signal_period(m: &ArgMatches, names: &mut Vec<String>) -> Result<Period, CliError> {
    let text = m.get_one::<String>("T").map_or("T", String::as_str);
    if text.chars().next().is_some_and(|c| c.is_alphabetic() || c == '_') {
        let name_ok = text.chars().all(|c| c.is_alphanumeric() || c == '_');
        if !name_ok || SIGNAL_NAMES.contains(&text) {
            return Err(CliError::bad(format!(
                "--T {text}: expected a positive number of seconds or a name such as T, \
                 other than t, k, s, z, w and e"
            )));
        }
        if !names.iter().any(|n| n == text) {
            names.push(text.to_string());
        }
        return Period::symbolic(RatFn::symbol(text)).map_err(|e| CliError::bad(e.to_string()));
    }
    Period::exact(positive("--T", text)?).map_err(|e| CliError::bad(e.to_string()))
}

/// Highest degree of a numerator or denominator the commands accept:
/// every command finds roots of what it reads (`roots`, the zeros and poles
/// of `tf`, `c2d`, `step`, …), and those of a degree-1000 polynomial take
/// about a second, while `z^10000 - 1` took 20 s and 1.6 GB. Higher degrees
/// are bad input with the limit named.
pub(crate) const MAX_COMMAND_DEGREE: usize = 1000;

/// A parse error of the symbolic parser, positioned in `text`.
pub(crate) fn sym_err(what: &str, text: &str, e: SymError) -> CliError {
    match e {
        SymError::Parse(p) => CliError::parse(what, text, p),
        other => CliError::bad(other.to_string()),
    }
}

/// A transfer function read from `text` by the library ([`AnyTf::parse`]):
/// exact, or symbolic in the declared `names`; in the plane `domain` when
/// given (a constant is taken to be in it), else in the variable used (`z`
/// for a constant). Errors name the argument (`what`) and, for a parse
/// error, show where the input is wrong.
pub(crate) fn any_tf(
    what: &str,
    text: &str,
    names: &[String],
    domain: Option<Plane>,
) -> Result<AnyTf, CliError> {
    reject_flag(text)?;
    check_size(what, text)?;
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let spec = Parse { params: &refs, domain, max_degree: Some(MAX_COMMAND_DEGREE), period: None };
    AnyTf::parse(text, &spec).map_err(|e| parse_err(what, text, e))
}

/// A parse error of [`AnyTf::parse`] as the command's: naming the argument
/// (`what`) and, for a syntax error, showing where the input is wrong.
fn parse_err(what: &str, text: &str, e: TfError) -> CliError {
    match e {
        TfError::Parse(p) => CliError::parse(what, text, p),
        TfError::DegreeLimit { part, degree, limit } => CliError::bad(format!(
            "in {what}: the {part} has degree {degree}, above the command degree limit of {limit}; expected degree at most {limit}"
        )),
        e @ TfError::WrongDomain { .. } => CliError::bad(e.to_string()),
        // An equation's other errors name the argument; the symbolic
        // parser's speak for themselves.
        other if text.contains('=') => CliError::bad(format!("in {what}: {other}")),
        other => CliError::bad(other.to_string()),
    }
}

/// An exact transfer function read from `text` as [`any_tf`] reads it (in
/// the variable used), with the degree of the common factor its reduction
/// cancelled ([`AnyTf::parse_with_cancelled`]). A zero denominator is an
/// input error.
pub(crate) fn any_tf_cancelled(what: &str, text: &str) -> Result<(AnyTf, usize), CliError> {
    reject_flag(text)?;
    check_size(what, text)?;
    let spec = Parse { max_degree: Some(MAX_COMMAND_DEGREE), ..Parse::default() };
    AnyTf::parse_with_cancelled(text, &spec).map_err(|e| match e {
        TfError::ZeroDenominator { .. } => {
            CliError::bad("the denominator is zero; expected a non-zero denominator")
        }
        other => parse_err(what, text, other),
    })
}

/// An exact ratio of polynomials parsed from `text` as written, with the
/// domain variable it used (`None` for a constant): the library's exact
/// reading ([`AnyTf::parse_exact`]) of an expression or an equation, within
/// the command degree limit. Errors name the argument (`what`).
pub(crate) fn ratio(what: &str, text: &str) -> Result<(Ratio<Q>, Option<Var>), CliError> {
    reject_flag(text)?;
    check_size(what, text)?;
    AnyTf::parse_exact(text, Some(MAX_COMMAND_DEGREE)).map_err(|e| parse_err(what, text, e))
}

/// Expressions may begin with `-` (`-z^2 + 1`), so the argument parser lets
/// them through; one that begins with `--` is a mistyped or unknown flag.
fn reject_flag(text: &str) -> Result<(), CliError> {
    if text.starts_with("--") {
        let flag = text.split('=').next().unwrap_or(text);
        return Err(CliError::bad(format!(
            "unexpected argument '{flag}'; expected an expression (see --help for the flags)"
        )));
    }
    Ok(())
}

/// An exact polynomial parsed from `text`. A polynomial in `z^-1`
/// (`1 - 3/4z^-1 + 1/8z^-2`) comes back with [`Var::ZInv`].
pub(crate) fn poly(what: &str, text: &str) -> Result<Poly<Q>, CliError> {
    let (r, var) = ratio(what, text)?;
    ratio_to_poly(r, var, text.len()).map_err(|e| CliError::parse(what, text, e))
}

/// An exact number (`0.1`, `1/10`, `2e-4`, `-3`), read by the library's
/// number parser ([`zplane::poly::q`]).
pub(crate) fn number(what: &str, text: &str) -> Result<Q, CliError> {
    reject_flag(text)?;
    check_size(what, text)?;
    zplane::poly::q(text).map_err(|e| CliError::parse(what, text, e))
}

/// A positive exact number such as a sample period (`0.1`, `1/10`, `2e-4`).
pub(crate) fn positive(what: &str, text: &str) -> Result<Q, CliError> {
    let v = number(what, text)?;
    if v <= Q::from_integer(0.into()) {
        return Err(CliError::parse(
            what,
            text,
            ParseError::new(0, text.len(), "expected a positive number"),
        ));
    }
    Ok(v)
}

/// A non-negative exact number such as a dead time.
pub(crate) fn non_negative(what: &str, text: &str) -> Result<Q, CliError> {
    let v = number(what, text)?;
    if v < Q::from_integer(0.into()) {
        return Err(CliError::parse(
            what,
            text,
            ParseError::new(0, text.len(), "expected a non-negative number"),
        ));
    }
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zinv_polynomial_is_recognised() {
        let p = poly("<poly>", "1 - 3/4z^-1 + 1/8z^-2").unwrap();
        assert_eq!(p.var(), Var::ZInv);
        assert_eq!(p.to_string(), "1 - 0.75z^-1 + 0.125z^-2");
    }

    #[test]
    fn arguments_are_bounded_in_size() {
        // One byte past 1 MiB is refused before parsing; exactly 1 MiB is read.
        let long = "1".repeat(MAX_INPUT_BYTES + 1);
        let e = ratio("<expr>", &long).unwrap_err().to_string();
        assert!(e.contains("1048577 bytes, above the input limit of 1048576"), "{e}");
        let z = format!("z{}", " ".repeat(MAX_INPUT_BYTES - 1));
        assert!(ratio("<expr>", &z).is_ok());
    }

    #[test]
    fn duplicate_parameters_are_refused() {
        let m =
            clap::Command::new("t").arg(param_arg()).get_matches_from(["t", "--param", "K, a,K"]);
        let e = params(&m).unwrap_err().to_string();
        assert!(e.contains("'K' is declared twice"), "{e}");
    }

    #[test]
    fn sample_period_must_be_a_positive_number() {
        assert_eq!(positive("--T", "0.1").unwrap().to_string(), "1/10");
        assert!(matches!(positive("--T", "-0.1"), Err(CliError::Parse { .. })));
        assert!(matches!(positive("--T", "z"), Err(CliError::Parse { .. })));
        assert!(matches!(positive("--T", "0"), Err(CliError::Parse { .. })));
    }
}
