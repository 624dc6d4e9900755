//! The Jury, Raible and Routh tables of a characteristic polynomial, and the
//! exact parameter region where it is stable.
//!
//! The tables are the library's (`zplane::stability`): exact verdicts on
//! rational input (no root is computed), conditions and a region with exact
//! ends over parameters. What this file adds is the one-parameter region's
//! points where the leading coefficient vanishes (the degree drops there, so
//! the tables over rational functions exclude them; each such rational point
//! is tested exactly on its own), as the command does.

use std::sync::OnceLock;

use pyo3::prelude::*;
use pyo3::types::PyDict;
use zplane::poly::{Poly, Q, Var};
use zplane::stability::{
    self as stab, JuryTable, RaibleTable, RouthTable, StabCoeff, StabilityError, Table, Verdict,
    WorkCoeff, json::verdict_json,
};
use zplane::sym::RatFn;
use zplane::sym::region::{AlgNum, Bound as End, Region as SymRegion};

use crate::convert;
use crate::errors;
use crate::input::{CharPoly, char_poly};

fn stab_err(e: StabilityError) -> PyErr {
    errors::err(e.to_string())
}

/// One finished test, in the shape the Python `StabilityTable` reads: the
/// verdict and the region now, the table and its conditions when read.
struct Report {
    name: &'static str,
    title: String,
    test: Box<dyn Finished>,
    verdict: Verdict,
    region: Option<SymRegion>,
}

/// A criterion for Python: text, detail, LaTeX, whether it holds.
type CriterionTuple = (String, String, String, Option<bool>);

fn criteria<W: WorkCoeff>(c: &[stab::Criterion<W>]) -> Vec<CriterionTuple> {
    c.iter()
        .map(|c| (c.text().to_string(), c.detail().to_string(), c.latex().to_string(), c.holds()))
        .collect()
}

/// A finished Jury, Raible or Routh test, kept whole so that its table and
/// conditions are formatted only when Python reads them (the verdict is
/// known without them; formatting the exact entries is most of the cost of
/// a table).
trait Finished: Send + Sync {
    fn table(&self) -> Table;
    fn criteria(&self) -> Vec<CriterionTuple>;
}

macro_rules! finished {
    ($($t:ident),*) => {$(
        impl<C: StabCoeff> Finished for $t<C>
        where
            $t<C>: Send + Sync,
        {
            fn table(&self) -> Table {
                $t::table(self)
            }
            fn criteria(&self) -> Vec<CriterionTuple> {
                criteria($t::criteria(self))
            }
        }
    )*};
}
finished!(JuryTable, RaibleTable, RouthTable);

/// A finished table, for the region callback.
enum Tables<'a, C: StabCoeff> {
    Jury(&'a JuryTable<C>),
    Raible(&'a RaibleTable<C>),
    Routh(&'a RouthTable<C>),
}

type RegionFn<C> = dyn Fn(Tables<'_, C>) -> Option<Result<SymRegion, StabilityError>>;

fn sym_region(t: Tables<'_, RatFn>) -> Option<Result<SymRegion, StabilityError>> {
    Some(match t {
        Tables::Jury(t) => t.region(),
        Tables::Raible(t) => t.region(),
        Tables::Routh(t) => t.region(),
    })
}

/// Runs a test that needs the sign of `a_n`; when that sign depends on the
/// parameters, runs it on `P / a_n` (the same roots wherever `a_n != 0`).
fn with_monic<C: StabCoeff, T>(
    p: &Poly<C>,
    test: fn(&Poly<C>) -> Result<T, StabilityError>,
) -> PyResult<(T, String)> {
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

fn run_tests<C: StabCoeff>(
    p: &Poly<C>,
    which: &str,
    region: &RegionFn<C>,
) -> PyResult<Vec<Report>> {
    let in_s = p.var() == Var::S;
    let names: Vec<&'static str> = match (which, in_s) {
        ("all", false) => vec!["jury", "raible", "routh"],
        ("all", true) | ("routh", _) => vec!["routh"],
        ("jury", false) => vec!["jury"],
        ("raible", false) => vec!["raible"],
        (t @ ("jury" | "raible"), true) => {
            return Err(errors::err(format!(
                "the {t} test is for polynomials in z; a polynomial in s takes the Routh test"
            )));
        }
        (t, _) => {
            return Err(errors::err(format!(
                "unknown test '{t}'; expected 'jury', 'raible', 'routh' or 'all'"
            )));
        }
    };
    let mut out = Vec::new();
    for name in names {
        let r = match name {
            "jury" => {
                let (t, on) = with_monic(p, stab::jury)?;
                Report {
                    name,
                    title: format!("Jury{on}"),
                    verdict: t.verdict().clone(),
                    region: region(Tables::Jury(&t)).transpose().map_err(stab_err)?,
                    test: Box::new(t),
                }
            }
            "raible" => {
                let (t, on) = with_monic(p, stab::raible)?;
                Report {
                    name,
                    title: format!("Raible{on}"),
                    verdict: t.verdict().clone(),
                    region: region(Tables::Raible(&t)).transpose().map_err(stab_err)?,
                    test: Box::new(t),
                }
            }
            _ => {
                let t = if in_s { stab::routh(p) } else { stab::routh_z(p) }.map_err(stab_err)?;
                let title = if in_s {
                    "Routh".to_string()
                } else {
                    format!("Routh, on z = (1 + w)/(1 - w): {}", t.poly())
                };
                Report {
                    name,
                    title,
                    verdict: t.verdict().clone(),
                    region: region(Tables::Routh(&t)).transpose().map_err(stab_err)?,
                    test: Box::new(t),
                }
            }
        };
        out.push(r);
    }
    Ok(out)
}

/// At each rational zero of the leading coefficient (one parameter) the
/// degree drops; `P` there is tested exactly and the point added to the
/// region where it is stable. An irrational zero is an error, not a guess.
fn degree_drop_points(p: &Poly<RatFn>, region: SymRegion) -> PyResult<(SymRegion, Vec<String>)> {
    let Some(lead) = p.coeffs().last() else { return Ok((region, Vec::new())) };
    let Some((sym, num, _)) = lead.as_univariate() else { return Ok((region, Vec::new())) };
    if num.degree().unwrap_or(0) == 0 {
        return Ok((region, Vec::new()));
    }
    let mut region = region;
    let mut notes = Vec::new();
    for root in AlgNum::real_roots(&num) {
        let Some(x) = root.as_rational().cloned() else {
            return Err(errors::err(format!(
                "the leading coefficient {lead} vanishes at {sym} = {root}, an irrational point, where the degree drops; \
                 expected a leading coefficient whose real zeros are rational"
            )));
        };
        let mut coeffs = Vec::new();
        for c in p.coeffs() {
            let v = c.subst_q(sym, &x).map_err(|e| errors::err(e.to_string()))?;
            coeffs.push(v.as_constant().unwrap_or_default());
        }
        let px = Poly::from_ascending(coeffs).with_var(p.var());
        let xs = zplane::poly::coeff::q_to_string(&x);
        if px.is_zero() {
            notes.push(format!("at {sym} = {xs} the polynomial is identically zero (excluded)"));
            continue;
        }
        let v = if p.var() == Var::S {
            stab::routh(&px).map(|t| t.verdict().clone())
        } else {
            stab::jury(&px).map(|t| t.verdict().clone())
        }
        .map_err(stab_err)?;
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

/// The table-work bounds of the command, so a huge table is an error, not a
/// long wait.
fn check_work_q(p: &Poly<Q>, with_params: bool) -> PyResult<()> {
    let work = stab::table_work_bits(p);
    if work > stab::MAX_TABLE_WORK_BITS {
        let why = if with_params { " (the parameters do not occur in it)" } else { "" };
        return Err(errors::limit(format!(
            "the exact tables of this polynomial (degree {}) would hold about {work} bits, above the \
             table work limit of 2^28 bits{why}; expected a smaller polynomial, or verdict_only=True",
            p.degree().unwrap_or(0)
        )));
    }
    Ok(())
}

/// A table row for Python: label, entries' exact text, their values, note.
type RowTuple = (String, Vec<String>, Vec<Option<f64>>, String);

/// An interval for Python: `(lo, hi, lo_closed, hi_closed)`.
type IntervalTuple<'py> = (Bound<'py, PyAny>, Bound<'py, PyAny>, bool, bool);

fn report_dict<'py>(py: Python<'py>, r: Report) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("name", r.name)?;
    d.set_item("title", &r.title)?;
    d.set_item("verdict", r.verdict.name())?;
    d.set_item("verdict_text", r.verdict.to_string())?;
    d.set_item("outside", r.verdict.outside())?;
    d.set_item("on_boundary", r.verdict.on_boundary())?;
    d.set_item("region", r.region.map(|region| Region { region }))?;
    d.set_item("view", TableView { test: r.test, table: OnceLock::new() })?;
    Ok(d)
}

/// `_stability(poly, params, test, verdict_only)`: the tests asked for, the
/// overall verdict, and the region over one declared parameter.
#[pyfunction]
#[pyo3(signature = (poly, params = Vec::new(), test = "all", verdict_only = false))]
pub(crate) fn stability<'py>(
    py: Python<'py>,
    poly: &str,
    params: Vec<String>,
    test: &str,
    verdict_only: bool,
) -> PyResult<Bound<'py, PyDict>> {
    errors::guard(|| {
        let cp = char_poly(poly, &params)?;
        let out = PyDict::new(py);
        let (shown, reports, sym_poly) = match cp {
            CharPoly::Exact(p) => {
                if p.var() == Var::S && matches!(test, "jury" | "raible") {
                    return Err(errors::err(format!(
                        "the {test} test is for polynomials in z; a polynomial in s takes the Routh test"
                    )));
                }
                if verdict_only {
                    let v = stab::verdict_only(&p).map_err(stab_err)?;
                    out.set_item("poly", p.to_string())?;
                    out.set_item("json", convert::json(py, &verdict_json(&v))?)?;
                    out.set_item("verdict", v.name())?;
                    out.set_item("verdict_text", v.to_string())?;
                    out.set_item("outside", v.outside())?;
                    out.set_item("on_boundary", v.on_boundary())?;
                    out.set_item("tests", PyDict::new(py))?;
                    out.set_item("region", py.None())?;
                    out.set_item("notes", Vec::<String>::new())?;
                    return Ok(out);
                }
                check_work_q(&p, false)?;
                (p.to_string(), run_tests::<Q>(&p, test, &|_| None)?, None)
            }
            CharPoly::Sym { poly: p, constants } => {
                let constant: Option<Vec<Q>> = p.coeffs().iter().map(RatFn::as_constant).collect();
                if let Some(c) = constant {
                    check_work_q(&Poly::from_ascending(c).with_var(p.var()), true)?;
                }
                let work = stab::sym_table_work(&p);
                if work > stab::MAX_SYM_TABLE_WORK {
                    return Err(errors::limit(format!(
                        "the symbolic tables of this polynomial (degree {}) would take about {work} units of work, \
                         above the symbolic table work limit of {}; expected a lower degree, fewer parameters, \
                         or coefficients of lower degree in them",
                        p.degree().unwrap_or(0),
                        stab::MAX_SYM_TABLE_WORK
                    )));
                }
                let reports = if constants {
                    run_tests::<RatFn>(&p, test, &|_| None)?
                } else {
                    run_tests::<RatFn>(&p, test, &sym_region)?
                };
                (p.to_string(), reports, Some(p))
            }
        };
        let verdict = reports[0].verdict.clone();
        if let Some(r) = reports.iter().find(|r| r.verdict != verdict) {
            return Err(errors::InternalError::new_err(format!(
                "internal: the tests disagree ({}: {}, {}: {})",
                reports[0].name, verdict, r.name, r.verdict
            )));
        }
        let mut reports = reports;
        if let [one] = params.as_slice() {
            for r in reports.iter_mut().filter_map(|r| r.region.as_mut()) {
                if r.symbol.is_none() {
                    r.symbol = Some(zplane::sym::Symbol::new(one));
                }
            }
        }
        let mut region = reports.iter().find_map(|r| r.region.clone());
        if let Some(r0) = &region
            && let Some(r) = reports.iter().find(|r| r.region.as_ref().is_some_and(|x| x != r0))
        {
            return Err(errors::InternalError::new_err(format!(
                "internal: the tests' regions disagree ({r0}; {}: {})",
                r.name,
                r.region.as_ref().map(ToString::to_string).unwrap_or_default()
            )));
        }
        let mut notes = Vec::new();
        if let Some(p) = &sym_poly {
            let unused: Vec<&String> = params
                .iter()
                .filter(|n| {
                    let s = zplane::sym::Symbol::new(n);
                    !p.coeffs().iter().any(|c| c.depends_on(s))
                })
                .collect();
            if !unused.is_empty() {
                let names: Vec<&str> = unused.iter().map(|s| s.as_str()).collect();
                notes.push(format!(
                    "{} {} not occur in the polynomial: the verdict is the same for every value",
                    names.join(", "),
                    if names.len() == 1 { "does" } else { "do" }
                ));
            }
            if let Some(r) = region.take() {
                let (r, drop_notes) = degree_drop_points(p, r)?;
                notes.extend(drop_notes);
                region = Some(r);
            }
        }
        let tests = PyDict::new(py);
        for r in reports {
            tests.set_item(r.name, report_dict(py, r)?)?;
        }
        out.set_item("poly", shown)?;
        out.set_item("verdict", verdict.name())?;
        out.set_item("verdict_text", verdict.to_string())?;
        out.set_item("outside", verdict.outside())?;
        out.set_item("on_boundary", verdict.on_boundary())?;
        out.set_item("json", convert::json(py, &verdict_json(&verdict))?)?;
        out.set_item("tests", tests)?;
        out.set_item("region", region.map(|region| Region { region }))?;
        out.set_item("notes", notes)?;
        Ok(out)
    })
}

/// A finished test's table and conditions, formatted on first request and
/// kept (text, LaTeX, JSON, rows, conditions), so that a call that only
/// reads the verdict pays nothing for them.
#[pyclass(module = "zplane", frozen)]
pub(crate) struct TableView {
    test: Box<dyn Finished>,
    table: OnceLock<Table>,
}

impl TableView {
    fn table(&self) -> &Table {
        self.table.get_or_init(|| self.test.table())
    }
}

#[pymethods]
impl TableView {
    /// Aligned text in the textbook's layout.
    fn text(&self) -> String {
        self.table().to_text()
    }
    /// A LaTeX array.
    fn latex(&self) -> String {
        self.table().to_latex()
    }
    /// The rows as the command's JSON.
    fn json<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        convert::json(py, &self.table().to_json())
    }
    /// The rows: label, the entries' exact text, their values, the note.
    fn rows(&self) -> Vec<RowTuple> {
        self.table()
            .rows
            .iter()
            .map(|row| {
                (
                    row.label.clone(),
                    row.cells.iter().map(|c| c.text.clone()).collect(),
                    row.cells.iter().map(|c| c.value).collect(),
                    row.note.clone(),
                )
            })
            .collect()
    }
    /// The notes printed under the table.
    fn notes(&self) -> Vec<String> {
        self.table().notes.clone()
    }
    /// The criteria: text, detail, LaTeX, whether each holds.
    fn criteria(&self) -> Vec<CriterionTuple> {
        self.test.criteria()
    }
}

/// The set of values of one parameter where a polynomial is stable: a union
/// of disjoint intervals with exact ends (rational, or algebraic numbers
/// with their minimal polynomial), from the library's one-dimensional
/// cylindrical decomposition. No floating point decides membership.
#[pyclass(module = "zplane", frozen)]
pub(crate) struct Region {
    region: SymRegion,
}

/// A real algebraic number: a root of an irreducible integer polynomial in
/// an isolating interval, or a root of a polynomial over known constants;
/// `float()` gives its value to double precision.
#[pyclass(module = "zplane", frozen)]
pub(crate) struct AlgebraicNumber {
    value: AlgNum,
}

fn end<'py>(py: Python<'py>, a: &AlgNum) -> PyResult<Bound<'py, PyAny>> {
    match a.as_rational() {
        Some(q) => convert::fraction(py, q),
        None => Ok(Bound::new(py, AlgebraicNumber { value: a.clone() })?.into_any()),
    }
}

#[pymethods]
impl AlgebraicNumber {
    fn __float__(&self) -> f64 {
        self.value.to_f64()
    }
    fn __str__(&self) -> String {
        self.value.to_string()
    }
    fn __repr__(&self) -> String {
        format!("AlgebraicNumber({}, ≈{})", self.value, self.value.to_f64())
    }
    /// The minimal polynomial's integer coefficients, highest power first
    /// (`None` for a root over known constants).
    #[getter]
    fn minimal_polynomial<'py>(&self, py: Python<'py>) -> PyResult<Option<Vec<Bound<'py, PyAny>>>> {
        match &self.value {
            AlgNum::Root { poly, .. } => Ok(Some(
                poly.coeffs()
                    .iter()
                    .rev()
                    .map(|c| convert::fraction(py, c))
                    .collect::<PyResult<_>>()?,
            )),
            _ => Ok(None),
        }
    }
    fn _repr_latex_(&self) -> String {
        format!("${}$", latex_number(&self.value.to_string()))
    }
}

/// `sqrt(2)` as `\sqrt{2}`, `171/395` as `\frac{171}{395}`: the region's
/// printed numbers in LaTeX.
fn latex_number(s: &str) -> String {
    let s = s.replace("sqrt(", "\\sqrt{").replace(')', "}");
    match s.split_once('/') {
        Some((n, d)) if !n.contains(' ') && !d.contains(' ') => {
            let (sign, n) = n.strip_prefix('-').map_or(("", n), |n| ("-", n));
            format!("{sign}\\frac{{{n}}}{{{d}}}")
        }
        _ => s,
    }
}

#[pymethods]
impl Region {
    fn __str__(&self) -> String {
        self.region.to_string()
    }
    fn __repr__(&self) -> String {
        format!("Region({})", self.region)
    }
    /// The parameter's name (`None` when no condition involves one).
    #[getter]
    fn param(&self) -> Option<String> {
        self.region.symbol.map(|s| s.to_string())
    }
    /// The intervals, ascending: `(lo, hi, lo_closed, hi_closed)` with exact
    /// ends (`Fraction` or `AlgebraicNumber`; `-inf`/`inf` as floats).
    #[getter]
    fn intervals<'py>(&self, py: Python<'py>) -> PyResult<Vec<IntervalTuple<'py>>> {
        let one = |b: &End| -> PyResult<(Bound<'py, PyAny>, bool)> {
            Ok(match b {
                End::NegInf => (f64::NEG_INFINITY.into_pyobject(py)?.into_any(), false),
                End::PosInf => (f64::INFINITY.into_pyobject(py)?.into_any(), false),
                End::Closed(a) => (end(py, a)?, true),
                End::Open(a) => (end(py, a)?, false),
            })
        };
        self.region
            .intervals
            .iter()
            .map(|i| {
                let (lo, lc) = one(&i.lo)?;
                let (hi, hc) = one(&i.hi)?;
                Ok((lo, hi, lc, hc))
            })
            .collect()
    }
    /// Whether the rational `x` (Fraction, int, decimal string, or a float
    /// taken at its exact binary value) lies in the region, decided exactly.
    fn contains(&self, x: &Bound<'_, PyAny>) -> PyResult<bool> {
        Ok(self.region.contains(&convert::to_q(x)?))
    }
    fn __contains__(&self, x: &Bound<'_, PyAny>) -> PyResult<bool> {
        self.contains(x)
    }
    /// Whether no value of the parameter is stable.
    fn is_empty(&self) -> bool {
        self.region.is_empty()
    }
    /// Whether every real value is.
    fn is_everything(&self) -> bool {
        self.region.is_everything()
    }
    /// The command's JSON object of the region.
    fn to_json<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        convert::json(py, &stab::region_json(&self.region))
    }
    fn _repr_html_(&self) -> String {
        let l = self._repr_latex_();
        crate::convert::html_math(l.trim_matches('$'), &self.region.to_string())
    }

    fn _repr_latex_(&self) -> String {
        let mut s = String::new();
        for (k, word) in self.region.to_string().split(" or ").enumerate() {
            if k > 0 {
                s.push_str(" \\;\\text{or}\\; ");
            }
            let parts: Vec<String> = word
                .split(' ')
                .map(|t| match t {
                    "<=" => "\\le".to_string(),
                    ">=" => "\\ge".to_string(),
                    "<" | ">" | "=" => t.to_string(),
                    _ => latex_number(t),
                })
                .collect();
            s.push_str(&parts.join(" "));
        }
        format!("${s}$")
    }
}
