//! `zplane c2d <G(s)> --T T` and `zplane d2c <G(z)> --T T`: continuous to
//! discrete and back, exact where the library is exact.
//!
//! The library decides how: [`AnyTf::c2d`](zplane::tf::AnyTf::c2d) plans the
//! route (exact in the constants `exp(pT)` where the input allows, symbolic
//! with `--param`, numeric from the exact factorization where it must be),
//! [`AnyTf::d2c`](zplane::tf::AnyTf::d2c) goes back. This module reads the
//! arguments, prints the header lines and names the argument at fault.

use clap::{Arg, ArgMatches, Command};
use zplane::poly::Q;
use zplane::poly::coeff::q_to_f64;
use zplane::tf::TfError;
use zplane::tf::any::{Period, Plane};
use zplane::tf::c2d::{C2dError, C2dMethod, C2dOptions};

use crate::error::CliError;
use crate::show::show;
use crate::{Output, input};

fn period_arg() -> Arg {
    input::period_arg(
        "sample period in seconds (exact decimal or fraction; with --param it may be a declared name)",
    )
    .required(true)
}

/// The `c2d` subcommand's arguments.
pub(crate) fn command_c2d() -> Command {
    Command::new("c2d")
        .about("Continuous to discrete: the pulse transfer function G(z) of G(s)")
        .arg(input::expr_arg("expr", "EXPR", "rational function of s, e.g. \"2/(2s + 1)\""))
        .arg(period_arg())
        .arg(
            Arg::new("method")
                .long("method")
                .value_name("METHOD")
                .value_parser(["zoh", "impulse", "foh", "tustin", "matched", "forward", "backward"])
                .default_value("zoh")
                .help(
                    "zoh: (1 - z^-1) Z{G(s)/s}; impulse: Z{G(s)} (no factor T); \
                     foh: ((z - 1)^2/(T z)) Z{G(s)/s^2}; tustin: s = (2/T)(z - 1)/(z + 1); \
                     matched: poles and zeros mapped by e^{pT}, DC gain kept; \
                     forward: s = (z - 1)/T; backward: s = (z - 1)/(T z)",
                ),
        )
        .arg(
            Arg::new("delay")
                .long("delay")
                .value_name("THETA")
                .allow_hyphen_values(true)
                .help("dead time in seconds: G(s) e^{-θ s} (zoh and impulse for a fraction of T)"),
        )
        .arg(
            Arg::new("prewarp")
                .long("prewarp")
                .value_name("OMEGA")
                .help("tustin only: the frequency (rad/s) where the responses match exactly"),
        )
        .arg(input::param_arg())
        .arg(
            Arg::new("form")
                .long("form")
                .value_name("FORM")
                .value_parser(["poly", "zinv"])
                .default_value("poly")
                .help("poly: polynomials in z; zinv: polynomials in z^-1"),
        )
}

/// The form asked for with `--form`.
fn form(m: &ArgMatches) -> &str {
    m.get_one::<String>("form").map_or("poly", String::as_str)
}

/// The `d2c` subcommand's arguments.
pub(crate) fn command_d2c() -> Command {
    Command::new("d2c")
        .about("Discrete to continuous: the G(s) whose zoh or tustin equivalent is G(z)")
        .arg(input::expr_arg("expr", "EXPR", "rational function of z, e.g. \"0.1903/(z - 0.9048)\""))
        .arg(period_arg())
        .arg(
            Arg::new("method")
                .long("method")
                .value_name("METHOD")
                .value_parser(["zoh", "tustin", "forward", "backward"])
                .default_value("zoh")
                .help(
                    "zoh: inverse of the zero-order hold equivalent; tustin: z = (1 + sT/2)/(1 - sT/2); \
                     forward: z = 1 + sT; backward: z = 1/(1 - sT)",
                ),
        )
}

/// A conversion error: bad input where the user's function or numbers are
/// at fault (exit 2, naming the argument), a failure otherwise.
pub(crate) fn c2d_err(e: C2dError) -> CliError {
    let at = match &e {
        C2dError::Poly(_) | C2dError::Tf(_) | C2dError::NotSquare { .. } => {
            return CliError::Failed { message: e.to_string() };
        }
        C2dError::BadSamplePeriod { .. } => "--T",
        C2dError::NegativeDelay { .. } => "--delay",
        C2dError::DelayNotSupported { .. } => "--delay",
        C2dError::BadPrewarp { .. } => "--prewarp",
        _ => "<expr>",
    };
    CliError::bad(format!("in {at}: {e}"))
}

/// The method as the library names it.
fn method(m: &ArgMatches) -> C2dMethod {
    m.get_one::<String>("method").and_then(|s| s.parse().ok()).unwrap_or_default()
}

/// What each method computes, for the header line.
fn method_line(method: C2dMethod) -> &'static str {
    match method {
        C2dMethod::Impulse => "impulse: G(z) = Z{G(s)}",
        C2dMethod::Foh => "foh: G(z) = ((z - 1)^2/(T z)) Z{G(s)/s^2}",
        C2dMethod::Tustin => "tustin: G(z) = G(s) at s = (2/T)(z - 1)/(z + 1)",
        C2dMethod::Matched => "matched: poles and zeros z = e^{pT}, DC gain kept",
        C2dMethod::Forward => "forward difference: G(z) = G(s) at s = (z - 1)/T",
        C2dMethod::Backward => "backward difference: G(z) = G(s) at s = (z - 1)/(T z)",
        _ => "zoh: G(z) = (1 - z^-1) Z{G(s)/s}",
    }
}

/// The optional dead time and prewarping frequency.
fn options(m: &ArgMatches, method: C2dMethod) -> Result<C2dOptions, CliError> {
    let delay = m
        .get_one::<String>("delay")
        .map(|s| input::non_negative("--delay", s))
        .transpose()?
        .map_or(0.0, |q| q_to_f64(&q));
    let prewarp =
        m.get_one::<String>("prewarp").map(|s| input::positive("--prewarp", s)).transpose()?;
    if prewarp.is_some() && method != C2dMethod::Tustin {
        return Err(CliError::bad(format!(
            "--prewarp applies to --method tustin, not to {method}"
        )));
    }
    Ok(C2dOptions { method, prewarp: prewarp.map(|q| q_to_f64(&q)), delay })
}

/// Longest dead time accepted, in sample periods (`--delay` over `--T`);
/// the same bound as a diagram's `delay` line. Each sample of delay is a
/// power of `z` in the result, so the bound keeps its degree (and memory) in
/// proportion to the input.
pub(crate) const MAX_DELAY_SAMPLES: u32 = 1000;

/// Refuses a dead time of more than [`MAX_DELAY_SAMPLES`] sample periods.
fn check_delay(m: &ArgMatches, t_text: &str) -> Result<(), CliError> {
    let (Some(d), Ok(t)) = (m.get_one::<String>("delay"), input::positive("--T", t_text)) else {
        return Ok(());
    };
    let theta = input::non_negative("--delay", d)?;
    let samples = theta / t;
    if samples > Q::from_integer(MAX_DELAY_SAMPLES.into()) {
        return Err(CliError::bad(format!(
            "--delay {d} is {} sample periods of T = {t_text}, above the delay limit of {MAX_DELAY_SAMPLES} sample periods; expected a shorter dead time or a longer T",
            samples.ceil().to_integer()
        )));
    }
    Ok(())
}

/// The sample period of `--T`: an exact positive number, or with `--param`
/// an expression of the declared names.
fn period(t_text: &str, names: &[String]) -> Result<Period, CliError> {
    let exact = input::positive("--T", t_text);
    match exact {
        Ok(q) => Period::exact(q).map_err(|e| CliError::bad(e.to_string())),
        Err(e) if !names.is_empty() => {
            let refs: Vec<&str> = names.iter().map(String::as_str).collect();
            match Period::parse(t_text, &refs) {
                Ok(t) if t.as_symbol().is_some() => Ok(t),
                _ => Err(e),
            }
        }
        Err(e) => Err(e),
    }
}

/// A conversion's library error: the conversion's own as [`c2d_err`], the
/// others as the value's.
fn conv_err(e: TfError) -> CliError {
    match e {
        TfError::Conversion(e) => c2d_err(*e),
        other => crate::show::tf_err(other),
    }
}

/// Runs `c2d`: the library plans the route ([`AnyTf::c2d`]: exact or
/// symbolic where the input allows, numeric from the exact factorization
/// where it must be).
pub(crate) fn run_c2d(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let text = &input::expr_text(m, "expr")?;
    let t_text = m.get_one::<String>("T").map_or("", String::as_str);
    let method = method(m);
    let opts = options(m, method)?;
    check_delay(m, t_text)?;
    let names = input::params(m)?;
    let t = period(t_text, &names)?;
    let g = input::any_tf("<expr>", text, &names, Some(Plane::S))?;
    let gz = g.c2d(&t, &opts).map_err(conv_err)?;
    if !out.json && !out.latex {
        out.line(&format!("G(s) = {g}"));
        let mut head = method_line(method).to_string();
        if opts.delay > 0.0 {
            head.push_str(&format!(", dead time {} s", crate::num::real(opts.delay)));
        }
        if let Some(w) = opts.prewarp {
            head.push_str(&format!(", prewarped at {} rad/s", crate::num::real(w)));
        }
        out.line(&head);
        out.line("");
    }
    show(&gz, form(m), out)
}

/// Runs `d2c`.
pub(crate) fn run_d2c(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let text = &input::expr_text(m, "expr")?;
    let t = input::positive("--T", m.get_one::<String>("T").map_or("", String::as_str))?;
    let method = method(m);
    let g = input::any_tf("<expr>", text, &[], Some(Plane::Z))?
        .with_period(Period::exact(t).map_err(|e| CliError::bad(e.to_string()))?)
        .map_err(crate::show::tf_err)?;
    let gs = g.d2c(&C2dOptions { method, ..Default::default() }).map_err(|e| match e {
        TfError::NonCausal { num_degree, den_degree } => CliError::bad(format!(
            "G(z) is not causal (numerator degree {num_degree} exceeds denominator degree {den_degree}); \
             expected a proper pulse transfer function"
        )),
        TfError::Conversion(c) if method == C2dMethod::Tustin && matches!(*c, C2dError::NoContinuousEquivalent { .. }) => {
            CliError::bad(
                "G(z) has a pole at z = -1, which the inverse Tustin map sends to s = ∞; \
                 no continuous equivalent exists",
            )
        }
        other => conv_err(other),
    })?;
    if !out.json && !out.latex {
        out.line(&format!("G(z) = {g}"));
        out.line(match method {
            C2dMethod::Tustin => "tustin: G(s) = G(z) at z = (1 + sT/2)/(1 - sT/2)",
            C2dMethod::Forward => "forward difference: G(s) = G(z) at z = 1 + sT",
            C2dMethod::Backward => "backward difference: G(s) = G(z) at z = 1/(1 - sT)",
            _ => "zoh: the G(s) whose zero-order-hold equivalent is G(z)",
        });
        out.line("");
    }
    show(&gs, "poly", out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_of_the_conversion_are_bad_input() {
        let e = c2d_err(C2dError::BadSamplePeriod { t: -1.0 });
        assert_eq!(e.exit_code(), 2);
        let e =
            c2d_err(C2dError::Improper { method: C2dMethod::Zoh, num_degree: 2, den_degree: 1 });
        assert_eq!(e.exit_code(), 2);
        assert!(e.to_string().starts_with("error: in <expr>: G(s) is improper"));
    }
}
