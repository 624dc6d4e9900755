//! `zplane stability <poly>`: the Jury, Raible and Routh tests of a
//! characteristic polynomial, exact for exact input, and the parameter
//! region with `--param`.

use clap::{Arg, ArgMatches, Command};
use serde_json::{Map, Value, json};
use zplane::poly::{Poly, Q, Var};
use zplane::stability::{
    StabCoeff, StabilityError, Study, Table, Tests, Verdict, json::verdict_json, region_json,
    study, study_region,
};
use zplane::sym::region::Region;
use zplane::sym::{RatFn, parse_poly_sym};
use zplane::tf::any::render::constant_poly;

use crate::error::CliError;
use crate::{Output, input};

/// The `stability` subcommand's arguments.
pub(crate) fn command() -> Command {
    Command::new("stability")
        .about("Stability of a characteristic polynomial: Jury, Raible and Routh tables")
        .arg(
            input::expr_arg("poly", "POLY", "characteristic polynomial in z (or z^-1, or s for Routh), e.g. \"z^3 - 2.4z^2 + z - 0.4\""),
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
        .arg(
            Arg::new("verdict")
                .long("verdict")
                .action(clap::ArgAction::SetTrue)
                .help("the verdict and root counts only: no table is built or printed"),
        )
        .arg(
            Arg::new("full")
                .long("full")
                .action(clap::ArgAction::SetTrue)
                .help("print every digit of table entries (text elides numbers past 60 digits)"),
        )
}

/// Numbers longer than this are elided in text tables unless `--full`.
const SHOWN_DIGITS: usize = 60;

fn stab_err(e: StabilityError) -> CliError {
    match e {
        StabilityError::ZeroPolynomial
        | StabilityError::NotFinite { .. }
        | StabilityError::LeadingSignUnknown
        | StabilityError::NeedsNumeric { .. }
        | StabilityError::WorkLimit { .. }
        | StabilityError::RegionLimit { .. } => CliError::bad(e.to_string()),
        StabilityError::WrongTest { test } => CliError::bad(format!(
            "the {test} test is for polynomials in z; a polynomial in s takes --test routh"
        )),
        // The command can take a numeric value of the parameter instead.
        e @ StabilityError::IrrationalDegreeDrop { .. } => {
            let StabilityError::IrrationalDegreeDrop { symbol, .. } = &e else { unreachable!() };
            CliError::bad(format!("{e} (or a value of {symbol} given numerically)"))
        }
        other => CliError::Failed { message: other.to_string() },
    }
}

/// One test's outcome, ready to print.
struct TestReport {
    name: &'static str,
    title: String,
    table: Table,
    conditions: Vec<(String, String, Option<bool>)>,
    json: Value,
    region: Option<Region>,
}

/// The library's study, whatever its coefficients, as this command prints it.
struct Summary {
    reports: Vec<TestReport>,
    verdict: Verdict,
    region: Option<Region>,
    unused: Vec<String>,
    notes: Vec<String>,
}

impl Summary {
    fn of<C: StabCoeff>(s: Study<C>) -> Summary {
        let reports = s.reports.iter().map(|r| TestReport {
            name: r.name,
            title: r.title.clone(),
            table: r.table(),
            conditions: r
                .criteria()
                .iter()
                .map(|c| (c.text().to_string(), c.detail().to_string(), c.holds()))
                .collect(),
            json: r.to_json(),
            region: r.region.clone(),
        });
        Summary {
            reports: reports.collect(),
            verdict: s.verdict,
            region: s.region,
            unused: s.unused,
            notes: s.notes,
        }
    }
}

fn tests_of(which: &str) -> Tests {
    match which {
        "jury" => Tests::Jury,
        "raible" => Tests::Raible,
        "routh" => Tests::Routh,
        _ => Tests::All,
    }
}

/// The limit of [`zplane::stability::table_work_bits`] for exact tables in
/// JSON: `2^24` bits (about 20 MB of JSON; the degree-100 integer polynomial
/// of the hostile run estimates 1.5 · 10^6 bits and prints 2 MB).
const MAX_JSON_TABLE_WORK_BITS: u128 = 1 << 24;

/// A characteristic polynomial as read: exact, or symbolic (in the
/// declared parameters, or in known constants such as `exp(-1)`).
enum Parsed {
    Exact(Poly<Q>),
    Symbolic(Poly<RatFn>),
}

/// Reads the characteristic polynomial once: over the parameters `names`
/// when there are some; otherwise exact, or, when the exact reading fails
/// on a known constant, symbolic in the constants (the exact reading's
/// error stands when that fails too).
fn parse(text: &str, names: &[&str]) -> Result<Parsed, CliError> {
    if !names.is_empty() {
        let p = parse_poly_sym(text, names).map_err(|e| input::sym_err("<poly>", text, e))?;
        return Ok(Parsed::Symbolic(p));
    }
    match input::poly("<poly>", text) {
        Ok(p) => Ok(Parsed::Exact(p)),
        Err(e) => parse_poly_sym(text, &[]).map(Parsed::Symbolic).map_err(|_| e),
    }
}

/// Runs `stability`.
pub(crate) fn run(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let text = &input::expr_text(m, "poly")?;
    let which = m.get_one::<String>("test").map_or("all", String::as_str);
    let names = input::params(m)?;
    let verdict_only = m.get_flag("verdict");
    let full = m.get_flag("full");
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let (shown, summary) = match parse(text, &refs)? {
        Parsed::Exact(p) => {
            let p = p.in_z();
            if p.is_zero() {
                return Err(CliError::bad(
                    "the characteristic polynomial is identically zero; expected a non-zero polynomial",
                ));
            }
            if p.var() == Var::S && matches!(which, "jury" | "raible") {
                return Err(CliError::bad(format!(
                    "the {which} test is for polynomials in z; a polynomial in s takes --test routh"
                )));
            }
            if verdict_only {
                let v = zplane::stability::verdict_only(&p).map_err(stab_err)?;
                if out.json {
                    let mut j = verdict_json(&v);
                    j["poly"] = json!(p.to_string());
                    out.json(&j);
                } else {
                    out.line(&format!("P = {p}"));
                    out.line(&format!("verdict: {v}"));
                }
                return Ok(());
            }
            let work = zplane::stability::table_work_bits(&p);
            if work > zplane::stability::MAX_TABLE_WORK_BITS {
                return Err(CliError::bad(format!(
                    "the exact tables of this polynomial (degree {}) would hold about {work} bits, above the \
                 table work limit of 2^28 bits; expected a smaller polynomial, or --verdict for the \
                 verdict and root counts without the tables",
                    p.degree().unwrap_or(0)
                )));
            }
            // JSON keeps every entry whole: a smaller limit, checked before the
            // tables are built (degree 100 with rational roots: 156 MB before).
            if out.json && work > MAX_JSON_TABLE_WORK_BITS {
                return Err(CliError::bad(format!(
                    "the exact tables of this polynomial (degree {}) would hold about {work} bits, above the \
                 JSON table limit of 2^24 bits (JSON keeps every entry whole); expected --verdict for \
                 the verdict and root counts without the tables, or text output, which elides long entries",
                    p.degree().unwrap_or(0)
                )));
            }
            (p.to_string(), Summary::of(study(&p, tests_of(which)).map_err(stab_err)?))
        }
        Parsed::Symbolic(p) => {
            let p = p.in_z();
            if p.is_zero() {
                return Err(CliError::bad(
                    "the characteristic polynomial is identically zero; expected a non-zero polynomial",
                ));
            }
            // The region is a set of real values of one parameter: a polynomial
            // in several is bad input, refused before any table is built.
            let mut used: Vec<String> = p
                .coeffs()
                .iter()
                .flat_map(RatFn::free_symbols)
                .map(|s| s.name().to_string())
                .collect();
            used.sort();
            used.dedup();
            if used.len() > 1 {
                return Err(CliError::bad(format!(
                    "--param {}: the polynomial depends on {} parameters ({}); a stability region is \
                 computed in exactly one: expected one parameter, with numbers for the others",
                    names.join(","),
                    used.len(),
                    used.join(", ")
                )));
            }
            // Coefficients free of the parameters: the exact tables' work limit
            // applies as it does without --param (z^1000 - 0.5 --param K).
            if let Some(pq) = constant_poly(&p) {
                let work = zplane::stability::table_work_bits(&pq);
                if work > zplane::stability::MAX_TABLE_WORK_BITS {
                    return Err(CliError::bad(format!(
                        "the exact tables of this polynomial (degree {}) would hold about {work} bits, above \
                     the table work limit of 2^28 bits; the parameters do not occur in it: expected a \
                     smaller polynomial, or --verdict without --param",
                        pq.degree().unwrap_or(0)
                    )));
                }
            }
            // The tests the study will build (Routh only in s).
            let tests: &[&str] = match (which, p.var() == Var::S) {
                ("all", false) => &["jury", "raible", "routh"],
                ("jury", false) => &["jury"],
                ("raible", false) => &["raible"],
                _ => &["routh"],
            };
            let work = zplane::stability::sym_tests_work(&p, tests);
            if work > zplane::stability::MAX_SYM_TABLE_WORK {
                return Err(CliError::bad(format!(
                    "the symbolic tables of this polynomial (degree {}, {}) would take about {work} \
                 units of work, above the symbolic table work limit of {} (docs/cli.md, \
                 Limits); expected a lower degree, fewer parameters, coefficients of lower degree \
                 in them, or one --test",
                    p.degree().unwrap_or(0),
                    tests.join(", "),
                    zplane::stability::MAX_SYM_TABLE_WORK
                )));
            }
            // Known constants without parameters (z^2 - exp(-1)): exact tables
            // over the constants, with certified signs.
            let study = if names.is_empty() {
                study(&p, tests_of(which))
            } else {
                study_region(&p, tests_of(which), &refs)
            }
            .map_err(stab_err)?;
            (p.to_string(), Summary::of(study))
        }
    };
    let Summary { reports, verdict, region, unused, notes } = summary;
    if out.json {
        let mut v = verdict_json(&verdict);
        let mut tests = Map::new();
        for r in &reports {
            tests.insert(r.name.to_string(), r.json.clone());
        }
        if !verdict_only {
            v["tests"] = Value::Object(tests);
        }
        v["poly"] = json!(shown);
        if let Some(r) = &region {
            v["region"] = region_json(r);
        }
        // Present only when there is something to say (the shape of the
        // common case is unchanged).
        if !unused.is_empty() {
            v["unused_params"] = json!(unused);
        }
        if !notes.is_empty() {
            v["notes"] = json!(notes);
        }
        out.json(&v);
        return Ok(());
    }
    out.line(&format!("P = {shown}"));
    for r in &reports {
        if verdict_only {
            break;
        }
        out.line("");
        out.line(&r.title);
        let table = if full { r.table.clone() } else { r.table.clone().elided(SHOWN_DIGITS) };
        out.text(&indent(&table.to_text()));
        for (text, detail, holds) in &r.conditions {
            let mark = match holds {
                Some(true) => "holds",
                Some(false) => "fails",
                None => "depends",
            };
            let detail = if detail.is_empty() || detail == text {
                String::new()
            } else if full {
                format!(": {detail}")
            } else {
                let d = zplane::stability::elide_long_numbers(detail, SHOWN_DIGITS);
                format!(
                    ": {}",
                    zplane::stability::elide_long_text(&d, zplane::stability::MAX_SHOWN_CHARS)
                )
            };
            out.line(&format!("  {mark:<7} {text}{detail}"));
        }
        if let Some(reg) = &r.region {
            out.line(&format!("  region  {reg}"));
        }
    }
    out.line("");
    for n in &notes {
        out.line(&format!("note: {n}"));
    }
    let agree = if reports.len() > 1 { " (the tests agree)" } else { "" };
    match &region {
        Some(r) if r.symbol.is_none() => {
            let every = if r.is_empty() { "no value" } else { "every value" };
            out.line(&format!("verdict: stable for {every} of {}{agree}", names.join(", ")));
        }
        Some(r) => out.line(&format!("verdict: stable for {r}{agree}")),
        None => out.line(&format!("verdict: {verdict}{agree}")),
    }
    Ok(())
}

fn indent(s: &str) -> String {
    s.lines().map(|l| format!("  {l}\n")).collect()
}
