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
        | StabilityError::NeedsNumeric { .. }
        | StabilityError::RegionLimit { .. } => CliError::bad(e.to_string()),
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
                let (t, on) = with_monic(p, jury)?;
                TestReport {
                    name,
                    title: format!("Jury{on}"),
                    table: t.table(),
                    conditions: conditions(t.criteria()),
                    verdict: t.verdict().clone(),
                    json: t.to_json(),
                    region: region(Regions::Jury(&t)).transpose().map_err(stab_err)?,
                }
            }
            "raible" => {
                let (t, on) = with_monic(p, raible)?;
                TestReport {
                    name,
                    title: format!("Raible{on}"),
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

/// Runs a test that needs the sign of the leading coefficient `a_n`; when
/// that sign depends on the parameters, runs it on `P / a_n` instead (the
/// same roots wherever `a_n != 0`; its conditions have `a_n` in their
/// denominators, so the region excludes the zeros of `a_n`, where the degree
/// drops and [`degree_drop_points`] decides). The text names the polynomial
/// tabled.
fn with_monic<C: StabCoeff, T>(
    p: &Poly<C>,
    test: fn(&Poly<C>) -> Result<T, StabilityError>,
) -> Result<(T, String), CliError> {
    match test(p) {
        Err(StabilityError::LeadingSignUnknown) => {
            let lead = p.coeffs().last().cloned().unwrap_or_else(C::one);
            let monic = p.map(|c| c.clone() / lead.clone()).with_var(p.var());
            let t = test(&monic).map_err(stab_err)?;
            let lead = lead.to_work().text();
            Ok((t, format!(", on P / ({lead}) (the leading coefficient depends on the parameter)")))
        }
        r => Ok((r.map_err(stab_err)?, String::new())),
    }
}

/// The points where the leading coefficient of `p` (a polynomial in one
/// parameter) vanishes, and what the tests say there: the degree drops, so
/// the tables over the rational functions (which exclude those points) do not
/// apply. At each real zero `x` of `a_n`, a rational number, `P` with the
/// parameter set to `x` is tested exactly; where it is stable, `x` is added
/// to the region. Returns the region and one note per point.
///
/// # Errors
/// An irrational zero of `a_n` (deciding there needs algebraic arithmetic
/// in the tables), stated as such.
fn degree_drop_points(p: &Poly<RatFn>, region: Region) -> Result<(Region, Vec<String>), CliError> {
    let Some(lead) = p.coeffs().last() else { return Ok((region, Vec::new())) };
    let Some((sym, num, _)) = lead.as_univariate() else { return Ok((region, Vec::new())) };
    if num.degree().unwrap_or(0) == 0 {
        return Ok((region, Vec::new()));
    }
    let mut region = region;
    let mut notes = Vec::new();
    for root in zplane::sym::region::AlgNum::real_roots(&num) {
        let Some(x) = root.as_rational().cloned() else {
            return Err(CliError::bad(format!(
                "the leading coefficient {lead} vanishes at {sym} = {root}, an irrational point, where the degree drops; \
                 expected a leading coefficient whose real zeros are rational (or a value of {sym} given numerically)"
            )));
        };
        let coeffs: Result<Vec<Q>, _> = p
            .coeffs()
            .iter()
            .map(|c| c.subst_q(sym, &x).map(|v| v.as_constant()))
            .collect::<Result<Vec<Option<Q>>, _>>()
            .map(|v| v.into_iter().collect::<Option<Vec<Q>>>().unwrap_or_default());
        let coeffs = coeffs.map_err(|e| CliError::bad(e.to_string()))?;
        let px = Poly::from_ascending(coeffs).with_var(p.var());
        let xs = zplane::poly::coeff::q_to_string(&x);
        if px.is_zero() {
            notes.push(format!("at {sym} = {xs} the polynomial is identically zero (excluded)"));
            continue;
        }
        let t = if p.var() == Var::S {
            routh(&px).map(|t| t.verdict().clone())
        } else {
            jury(&px).map(|t| t.verdict().clone())
        };
        let v = t.map_err(stab_err)?;
        let stable = v == Verdict::Stable;
        notes.push(format!(
            "at {sym} = {xs} the degree drops: P = {px}, {v}{}",
            if stable { " (included)" } else { " (excluded)" }
        ));
        if stable {
            region = region.with_point(&x);
        }
    }
    Ok((region, notes))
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

/// The limit of [`zplane::stability::table_work_bits`] for exact tables in
/// JSON: `2^24` bits (about 20 MB of JSON; the degree-100 integer polynomial
/// of the hostile run estimates 1.5 · 10^6 bits and prints 2 MB).
const MAX_JSON_TABLE_WORK_BITS: u128 = 1 << 24;

/// Runs `stability`.
pub(crate) fn run(m: &ArgMatches, out: &mut Output) -> Result<(), CliError> {
    let text = m.get_one::<String>("poly").map_or("", String::as_str);
    let which = m.get_one::<String>("test").map_or("all", String::as_str);
    let names = input::params(m)?;
    let verdict_only = m.get_flag("verdict");
    let full = m.get_flag("full");
    let mut sym_poly: Option<Poly<RatFn>> = None;
    // Known constants without parameters (z^2 - exp(-1)): exact tables over
    // the constants, with certified signs.
    let constants = names.is_empty()
        && input::poly("<poly>", text).is_err()
        && parse_poly_sym(text, &[]).is_ok();
    let (shown, mut reports) = if names.is_empty() && !constants {
        let p = input::poly("<poly>", text)?.in_z();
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
        // The region is a set of real values of one parameter: a polynomial
        // in several is bad input, refused before any table is built.
        let mut used: Vec<String> =
            p.coeffs().iter().flat_map(RatFn::free_symbols).map(|s| s.name().to_string()).collect();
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
        let constant: Option<Vec<Q>> = p.coeffs().iter().map(RatFn::as_constant).collect();
        if let Some(c) = constant {
            let pq = Poly::from_ascending(c).with_var(p.var());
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
        // The tests run_tests will build (Routh only in s).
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
        let reports = if constants {
            run_tests::<RatFn>(&p, which, &|_| None)?
        } else {
            run_tests::<RatFn>(&p, which, &sym_region)?
        };
        sym_poly = Some(p.clone());
        (p.to_string(), reports)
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
    // A region no condition involves a symbol of: name the declared parameter.
    if let [one] = names.as_slice() {
        for r in reports.iter_mut().filter_map(|r| r.region.as_mut()) {
            if r.symbol.is_none() {
                r.symbol = Some(zplane::sym::Symbol::new(one));
            }
        }
    }
    let mut region = reports.iter().find_map(|r| r.region.clone());
    if let Some(r0) = &region {
        if let Some(r) = reports.iter().find(|r| r.region.as_ref().is_some_and(|x| x != r0)) {
            let first = reports.iter().find(|r| r.region.is_some()).map_or("", |r| r.name);
            let other = r.region.as_ref().map(ToString::to_string).unwrap_or_default();
            return Err(CliError::Failed {
                message: format!(
                    "internal: the tests' regions disagree ({first}: {r0}; {}: {other})",
                    r.name
                ),
            });
        }
    }
    // Declared parameters that do not occur: the verdict holds for every value.
    let mut notes = Vec::new();
    let mut unused: Vec<String> = Vec::new();
    if let Some(p) = &sym_poly {
        let occurs = |n: &str| {
            let s = zplane::sym::Symbol::new(n);
            p.coeffs().iter().any(|c| c.depends_on(s))
        };
        unused = names.iter().filter(|n| !occurs(n)).cloned().collect();
        if !unused.is_empty() {
            notes.push(format!(
                "{} {} not occur in the polynomial: the verdict is the same for every value",
                unused.join(", "),
                if unused.len() == 1 { "does" } else { "do" }
            ));
        }
        if let Some(r) = region.take() {
            let (r, drop_notes) = degree_drop_points(p, r)?;
            notes.extend(drop_notes);
            region = Some(r);
        }
    }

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
