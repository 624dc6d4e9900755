//! `zplane stability <poly>`: the Jury, Raible and Routh tests of a
//! characteristic polynomial, exact for exact input, and the parameter
//! region with `--param`.

use clap::{Arg, ArgMatches, Command};
use serde_json::{Map, Value, json};
use zplane::poly::{Poly, Q, Var};
use zplane::stability::{
    Criterion, StabCoeff, StabilityError, Table, Verdict, WorkCoeff, json::verdict_json, jury,
    raible, region_json, routh, routh_z,
};
use zplane::sym::region::Region;
use zplane::sym::{RatFn, parse_poly_sym};

use crate::error::CliError;
use crate::{Output, input};

/// The `stability` subcommand's arguments.
pub(crate) fn command() -> Command {
    Command::new("stability")
        .about("Stability of a characteristic polynomial: Jury, Raible and Routh tables")
        .arg(
            Arg::new("poly")
                .value_name("POLY")
                .help("characteristic polynomial in z (or z^-1, or s for Routh), e.g. \"z^3 - 2.4z^2 + z - 0.4\"")
                .required(true)
                .allow_hyphen_values(true),
        )
        .arg(
            Arg::new("test")
                .long("test")
                .value_name("TEST")
                .value_parser(["jury", "raible", "routh", "all"])
                .default_value("all")
                .help("which test to run; all runs the three (only Routh applies in s)"),
        )
        .arg(input::param_arg())
}

/// One test's outcome, ready to print.
struct TestReport {
    name: &'static str,
    title: String,
    table: Table,
    conditions: Vec<(String, String, Option<bool>)>,
    verdict: Verdict,
    json: Value,
    region: Option<Region>,
}

fn conditions<W: WorkCoeff>(c: &[Criterion<W>]) -> Vec<(String, String, Option<bool>)> {
    c.iter().map(|c| (c.text().to_string(), c.detail().to_string(), c.holds())).collect()
}

fn stab_err(e: StabilityError) -> CliError {
    match e {
        StabilityError::ZeroPolynomial
        | StabilityError::NotFinite { .. }
        | StabilityError::LeadingSignUnknown
        | StabilityError::NeedsNumeric { .. } => CliError::bad(e.to_string()),
        other => CliError::Failed { message: other.to_string() },
    }
}

/// Runs the asked tests over one coefficient kind; `region` computes a
/// table's parameter region (symbolic coefficients only).
fn run_tests<C: StabCoeff>(
    p: &Poly<C>,
    which: &str,
    region: &RegionFn<C>,
) -> Result<Vec<TestReport>, CliError> {
    let in_s = p.var() == Var::S;
    let names: Vec<&'static str> = match (which, in_s) {
        ("all", false) => vec!["jury", "raible", "routh"],
        ("all", true) | ("routh", _) => vec!["routh"],
        ("jury", false) => vec!["jury"],
        ("raible", false) => vec!["raible"],
        (t, true) => {
            return Err(CliError::bad(format!(
                "the {t} test is for polynomials in z; a polynomial in s takes --test routh"
            )));
        }
        _ => vec![],
    };
    let mut out = Vec::new();
    for name in names {
        let r = match name {
            "jury" => {
                let t = jury(p).map_err(stab_err)?;
                TestReport {
                    name,
                    title: "Jury".into(),
                    table: t.table(),
                    conditions: conditions(t.criteria()),
                    verdict: t.verdict().clone(),
                    json: t.to_json(),
                    region: region(Regions::Jury(&t)).transpose().map_err(stab_err)?,
                }
            }
            "raible" => {
                let t = raible(p).map_err(stab_err)?;
                TestReport {
                    name,
                    title: "Raible".into(),
                    table: t.table(),
                    conditions: conditions(t.criteria()),
                    verdict: t.verdict().clone(),
                    json: t.to_json(),
                    region: region(Regions::Raible(&t)).transpose().map_err(stab_err)?,
                }
            }
            _ => {
                let t = if in_s { routh(p) } else { routh_z(p) }.map_err(stab_err)?;
                let title = if in_s {
                    "Routh".to_string()
                } else {
                    let w = t.poly().to_string();
                    format!("Routh, on z = (1 + w)/(1 - w): {w}")
                };
                TestReport {
                    name,
                    title,
                    table: t.table(),
                    conditions: conditions(t.criteria()),
                    verdict: t.verdict().clone(),
                    json: t.to_json(),
                    region: region(Regions::Routh(&t)).transpose().map_err(stab_err)?,
                }
            }
        };
        out.push(r);
    }
    Ok(out)
}

/// Computes a finished table's parameter region, where it has one.
type RegionFn<C> = dyn Fn(Regions<'_, C>) -> Option<Result<Region, StabilityError>>;

/// A finished table, handed to the region callback.
enum Regions<'a, C: StabCoeff> {
    Jury(&'a zplane::stability::JuryTable<C>),
    Raible(&'a zplane::stability::RaibleTable<C>),
    Routh(&'a zplane::stability::RouthTable<C>),
}

fn sym_region(t: Regions<'_, RatFn>) -> Option<Result<Region, StabilityError>> {
    Some(match t {
        Regions::Jury(t) => t.region(),
        Regions::Raible(t) => t.region(),
        Regions::Routh(t) => t.region(),
    })
}

/// Runs `stability`.
pub(crate) fn run(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let text = m.get_one::<String>("poly").map_or("", String::as_str);
    let which = m.get_one::<String>("test").map_or("all", String::as_str);
    let names = input::params(m)?;
    let (shown, reports) = if names.is_empty() {
        let p = in_z(input::poly("<poly>", text)?);
        if p.is_zero() {
            return Err(CliError::bad(
                "the characteristic polynomial is identically zero; expected a non-zero polynomial",
            ));
        }
        (p.to_string(), run_tests::<Q>(&p, which, &|_| None)?)
    } else {
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        let p = parse_poly_sym(text, &refs).map_err(|e| input::sym_err("<poly>", text, e))?;
        let p = if p.var() == Var::ZInv { p.reverse().with_var(Var::Z) } else { p };
        if p.is_zero() {
            return Err(CliError::bad(
                "the characteristic polynomial is identically zero; expected a non-zero polynomial",
            ));
        }
        (p.to_string(), run_tests::<RatFn>(&p, which, &sym_region)?)
    };
    // The tests agree, or it is a bug (CLI.md): report it as a failure.
    let verdict = reports[0].verdict.clone();
    if let Some(r) = reports.iter().find(|r| r.verdict != verdict) {
        return Err(CliError::Failed {
            message: format!(
                "internal: the tests disagree ({}: {}, {}: {})",
                reports[0].name, verdict, r.name, r.verdict
            ),
        });
    }
    let region = reports.iter().find_map(|r| r.region.clone());
    if let Some(r0) = &region {
        if let Some(r) = reports.iter().find(|r| r.region.as_ref().is_some_and(|x| x != r0)) {
            return Err(CliError::Failed {
                message: format!("internal: the tests' regions disagree ({}: {r0})", r.name),
            });
        }
    }
    if out.json {
        let mut v = verdict_json(&verdict);
        let mut tests = Map::new();
        for r in &reports {
            tests.insert(r.name.to_string(), r.json.clone());
        }
        v["tests"] = Value::Object(tests);
        v["poly"] = json!(shown);
        if let Some(r) = &region {
            v["region"] = region_json(r);
        }
        out.json(&v);
        return Ok(());
    }
    out.line(&format!("P = {shown}"));
    for r in &reports {
        out.line("");
        out.line(&r.title);
        out.text(&indent(&r.table.to_text()));
        for (text, detail, holds) in &r.conditions {
            let mark = match holds {
                Some(true) => "holds",
                Some(false) => "fails",
                None => "depends",
            };
            let detail = if detail.is_empty() || detail == text {
                String::new()
            } else {
                format!(": {detail}")
            };
            out.line(&format!("  {mark:<7} {text}{detail}"));
        }
        if let Some(reg) = &r.region {
            out.line(&format!("  region  {reg}"));
        }
    }
    out.line("");
    let agree = if reports.len() > 1 { " (the tests agree)" } else { "" };
    match &region {
        Some(r) => out.line(&format!("verdict: stable for {r}{agree}")),
        None => out.line(&format!("verdict: {verdict}{agree}")),
    }
    Ok(())
}

fn in_z(p: Poly<Q>) -> Poly<Q> {
    if p.var() == Var::ZInv { p.reverse().with_var(Var::Z) } else { p }
}

fn indent(s: &str) -> String {
    s.lines().map(|l| format!("  {l}\n")).collect()
}
