//! The Jury, Raible and Routh tables of a characteristic polynomial, and the
//! exact parameter region where it is stable.
//!
//! The tables are the library's (`zplane::stability`): exact verdicts on
//! rational input (no root is computed), conditions and a region with exact
//! ends over parameters, completed at the points where the leading
//! coefficient vanishes ([`stab::study_region`], as the command does). This
//! file hands them to Python.

use std::sync::OnceLock;

use pyo3::prelude::*;
use pyo3::types::PyDict;
use zplane::poly::{Poly, Q, Var};
use zplane::stability::{
    self as stab, StabCoeff, StabilityError, Table, Verdict, json::verdict_json,
};
use zplane::sym::RatFn;
use zplane::sym::region::{AlgNum, Bound as End, Region as SymRegion};

use crate::convert;
use crate::errors;
use crate::input::{CharPoly, char_poly};

fn stab_err(e: StabilityError) -> PyErr {
    match e {
        e @ StabilityError::Disagree { .. } => errors::InternalError::new_err(e.to_string()),
        e => errors::err(e.to_string()),
    }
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

/// A finished Jury, Raible or Routh test, kept whole so that its table and
/// conditions are formatted only when Python reads them (the verdict is
/// known without them; formatting the exact entries is most of the cost of
/// a table).
trait Finished: Send + Sync {
    fn table(&self) -> Table;
    fn criteria(&self) -> Vec<CriterionTuple>;
}

impl<C: StabCoeff> Finished for stab::TestReport<C>
where
    stab::TestReport<C>: Send + Sync,
{
    fn table(&self) -> Table {
        stab::TestReport::table(self)
    }
    fn criteria(&self) -> Vec<CriterionTuple> {
        stab::TestReport::criteria(self)
            .iter()
            .map(|c| (c.text().to_string(), c.detail().to_string(), c.latex().to_string(), c.holds()))
            .collect()
    }
}

/// The library's study ([`stab::study`]) as the reports Python reads, with
/// the verdict, region and notes.
fn reports<C: StabCoeff>(
    s: stab::Study<C>,
) -> (Vec<Report>, Verdict, Option<SymRegion>, Vec<String>)
where
    stab::TestReport<C>: Send + Sync + 'static,
{
    let reports = s
        .reports
        .into_iter()
        .map(|r| Report {
            name: r.name,
            title: r.title.clone(),
            verdict: r.verdict().clone(),
            region: r.region.clone(),
            test: Box::new(r),
        })
        .collect();
    (reports, s.verdict, s.region, s.notes)
}

/// The tests named by `test`.
fn tests_of(test: &str) -> PyResult<stab::Tests> {
    Ok(match test {
        "all" => stab::Tests::All,
        "jury" => stab::Tests::Jury,
        "raible" => stab::Tests::Raible,
        "routh" => stab::Tests::Routh,
        t => {
            return Err(errors::err(format!(
                "unknown test '{t}'; expected 'jury', 'raible', 'routh' or 'all'"
            )));
        }
    })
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
        let (shown, (reports, verdict, region, notes)) = match cp {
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
                (p.to_string(), reports(stab::study(&p, tests_of(test)?).map_err(stab_err)?))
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
                let refs: Vec<&str> = params.iter().map(String::as_str).collect();
                let s = if constants {
                    stab::study(&p, tests_of(test)?)
                } else {
                    stab::study_region(&p, tests_of(test)?, &refs)
                }
                .map_err(stab_err)?;
                (p.to_string(), reports(s))
            }
        };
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
