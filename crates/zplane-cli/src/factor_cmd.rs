//! `zplane factor <poly>`: the factorization over the rationals into
//! irreducible factors with multiplicities (the library's `Poly::factor`).

use clap::{ArgMatches, Command};
use serde_json::{Value, json};
use zplane::poly::{ParseError, Poly, Q, Var};

use crate::error::CliError;
use crate::{Output, input, json};

/// The `factor` subcommand's arguments.
pub(crate) fn command() -> Command {
    Command::new("factor")
        .about("Factorization over the rationals into irreducible factors, with multiplicities")
        .arg(input::expr_arg(
            "poly",
            "POLY",
            "polynomial in s, z, w or z^-1 with exact coefficients, e.g. \"z^4 - 2z^2 - 15\"",
        ))
}

/// The error for a polynomial whose coefficients are known constants
/// (`exp(-2)`, `sqrt(2)`): factorization is over the rationals only, and
/// the parse error at the first constant says so; any other error stands.
fn known_constants(text: &str, e: CliError) -> CliError {
    let constants = input::any_tf("<poly>", text, &[], None).is_ok_and(|g| g.has_known_constants());
    match e {
        CliError::Parse { what, input, error } if constants => CliError::parse(
            &what,
            &input,
            ParseError::new(
                error.start,
                error.end,
                "a known constant, not a rational number: factor works over the rationals, and \
                 factorization over the constants (Q(exp(-1)), Q(sqrt(2))) is not supported; \
                 expected rational coefficients (`zplane roots` gives the roots of known \
                 constants numerically)",
            ),
        ),
        other => other,
    }
}

/// Runs `factor`.
pub(crate) fn run(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let text = &input::expr_text(m, "poly")?;
    let p: Poly<Q> = input::poly("<poly>", text).map_err(|e| known_constants(text, e))?;
    if p.is_zero() {
        return Err(CliError::bad(
            "the polynomial is identically zero; expected a non-zero polynomial",
        ));
    }
    let f = p.factor();
    if out.json {
        let factors: Vec<Value> = f
            .factors
            .iter()
            .map(|(g, m)| {
                json!({
                    "factor": json::poly_q(g),
                    "multiplicity": m,
                    "degree": g.degree().unwrap_or(0),
                })
            })
            .collect();
        out.json(&json!({
            "poly": json::poly_q(&p),
            "content": json::number(&f.content),
            "factors": factors,
            "factored": f.to_string(),
            "irreducible": f.factors.len() == 1 && f.factors[0].1 == 1,
        }));
        return Ok(());
    }
    if out.latex {
        out.line(&format!("{} = {}", p.to_latex(), f.latex()));
        return Ok(());
    }
    let factored = f.to_string();
    // Over Q a constant is a unit: one factor to the first power is irreducible.
    let irreducible = f.factors.len() == 1 && f.factors[0].1 == 1;
    if irreducible {
        out.line(&format!("{p} is irreducible over the rationals"));
    } else {
        out.line(&format!("{p} = {factored}"));
    }
    if p.var() == Var::ZInv {
        out.line("(factored as a polynomial in z^-1)");
    }
    Ok(())
}
