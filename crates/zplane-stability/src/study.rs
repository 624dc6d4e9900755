//! The stability study of one characteristic polynomial as the command and
//! the Python package present it: the tests asked for, each with its table,
//! criteria and (over one parameter) region; the overall verdict, checked to
//! agree across the tests; and the region completed at the points where the
//! leading coefficient vanishes.
//!
//! [`analyze`](crate::analyze) runs the tests; [`study`] and
//! [`study_region`] add what a presentation needs: a leading coefficient
//! whose sign depends on the parameter is handled by tabling `P / a_n`
//! (named in the title), the tests' verdicts and regions must agree (a
//! disagreement is an error, never a pick), and the degree-drop points of
//! [`degree_drop_points`] are decided exactly.

use zplane_poly::{Poly, Q, Var};
use zplane_sym::region::{AlgNum, Region};
use zplane_sym::{RatFn, Symbol};

use crate::analysis::Tests;
use crate::coeff::{StabCoeff, WorkCoeff};
use crate::error::StabilityError;
use crate::jury::{JuryTable, jury};
use crate::raible::{RaibleTable, raible};
use crate::routh::{RouthTable, routh, routh_z};
use crate::table::Table;
use crate::verdict::{Criterion, Verdict};

/// One test's finished table.
///
/// # Examples
/// Example 4.5.3: `z^3 - 2.4z^2 + z - 0.4`; its Routh table on
/// `z = (1 + w)/(1 - w)` has the first column `4.8, 3.2, 2, -0.8`, one sign
/// change (golden `002.4.5.3.routh`).
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::{study, TestTable, Tests};
/// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
/// let s = study(&p, Tests::All).unwrap();
/// assert!(matches!(s.reports[0].table, TestTable::Jury(_)));
/// let TestTable::Routh(r) = &s.reports[2].table else { panic!("routh third") };
/// assert_eq!(r.sign_changes(), Some(1));
/// let col: Vec<String> = r.first_column().iter().map(ToString::to_string).collect();
/// assert_eq!(col, ["24/5", "16/5", "2", "-4/5"]);
/// ```
#[derive(Debug, Clone)]
pub enum TestTable<C: StabCoeff> {
    /// Jury's table.
    Jury(JuryTable<C>),
    /// Raible's table.
    Raible(RaibleTable<C>),
    /// The Routh table (in s, or on `z = (1 + w)/(1 - w)`).
    Routh(RouthTable<C>),
}

/// One test of a [`Study`]: its name (`jury`, `raible`, `routh`), the title
/// the textbook would put over its table, the table, and its parameter
/// region where [`study_region`] computed one.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::{Tests, Verdict, study};
/// // Example 4.5.3: poles 2 and 0.2 ± 0.4j, one outside the unit circle.
/// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
/// let s = study(&p, Tests::All).unwrap();
/// let names: Vec<&str> = s.reports.iter().map(|r| r.name).collect();
/// assert_eq!(names, ["jury", "raible", "routh"]);
/// assert_eq!(s.reports[0].title, "Jury");
/// assert_eq!(s.reports[1].verdict(), &Verdict::Unstable { outside: 1, on_boundary: 0 });
/// ```
#[derive(Debug, Clone)]
pub struct TestReport<C: StabCoeff> {
    /// `jury`, `raible` or `routh`.
    pub name: &'static str,
    /// `Jury`, `Raible, on P / (K) (…)`, `Routh, on z = (1 + w)/(1 - w): …`.
    pub title: String,
    /// The table itself.
    pub table: TestTable<C>,
    /// The exact region of the one parameter where this test's criteria
    /// hold ([`study_region`] only).
    pub region: Option<Region>,
}

impl<C: StabCoeff> TestReport<C> {
    /// The test's verdict.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_stability::{Tests, Verdict, study};
    /// // Example 4.5.5 at K = 2: roots -0.3 ± 0.5568j, |z| = 0.632.
    /// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
    /// assert_eq!(study(&p, Tests::Jury).unwrap().reports[0].verdict(), &Verdict::Stable);
    /// ```
    #[must_use]
    pub fn verdict(&self) -> &Verdict {
        match &self.table {
            TestTable::Jury(t) => t.verdict(),
            TestTable::Raible(t) => t.verdict(),
            TestTable::Routh(t) => t.verdict(),
        }
    }

    /// The test's criteria, in the order the textbook states them.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_stability::{Tests, study};
    /// // Jury on z^2 + 0.6z + 0.4: P(1) = 2 > 0 holds first.
    /// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
    /// let s = study(&p, Tests::Jury).unwrap();
    /// assert!(s.reports[0].criteria().iter().all(|c| c.holds() == Some(true)));
    /// ```
    #[must_use]
    pub fn criteria(&self) -> &[Criterion<C::Work>] {
        match &self.table {
            TestTable::Jury(t) => t.criteria(),
            TestTable::Raible(t) => t.criteria(),
            TestTable::Routh(t) => t.criteria(),
        }
    }

    /// The table in the textbook's layout (see [`Table`]).
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_stability::{Tests, study};
    /// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
    /// let s = study(&p, Tests::Routh).unwrap();
    /// assert!(!s.reports[0].table().rows.is_empty());
    /// ```
    #[must_use]
    pub fn table(&self) -> Table {
        match &self.table {
            TestTable::Jury(t) => t.table(),
            TestTable::Raible(t) => t.table(),
            TestTable::Routh(t) => t.table(),
        }
    }

    /// The table's JSON object, as the test's own `to_json` gives it.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_stability::{Tests, study};
    /// // z = (1 + w)/(1 - w) maps z^2 + 4.952z + 0.368 (Example 4.5.4, K = 1)
    /// // to (1 - w)^2 P: -3.584w^2 + 1.264w + 6.32, by hand.
    /// let p: Poly<Q> = "z^2 + 4.952z + 0.368".parse().unwrap();
    /// let s = study(&p, Tests::Routh).unwrap();
    /// assert_eq!(s.reports[0].to_json()["w_poly"], "-3.584w^2 + 1.264w + 6.32");
    /// ```
    #[must_use]
    pub fn to_json(&self) -> serde_json::Value {
        match &self.table {
            TestTable::Jury(t) => t.to_json(),
            TestTable::Raible(t) => t.to_json(),
            TestTable::Routh(t) => t.to_json(),
        }
    }
}

/// The study of one characteristic polynomial: the reports of the tests
/// run, the verdict they agree on, the region of the one parameter (where
/// asked for), the declared parameters that do not occur, and notes (unused
/// parameters, degree-drop points) in the order they arose.
///
/// # Examples
/// Example 4.5.5 (golden `002.4.5.5.jury`): `0 < K < 2.8`.
/// ```
/// use zplane_stability::{Tests, study_region};
/// use zplane_sym::parse_poly_sym;
/// let p = parse_poly_sym("z^2 + (K - 1.4)z + 0.4", &["K"]).unwrap();
/// let s = study_region(&p, Tests::All, &["K"]).unwrap();
/// assert_eq!(s.region.unwrap().to_string(), "0 < K < 2.8");
/// assert!(s.notes.is_empty() && s.unused.is_empty());
/// ```
#[derive(Debug, Clone)]
pub struct Study<C: StabCoeff> {
    /// One report per test run, in the order Jury, Raible, Routh.
    pub reports: Vec<TestReport<C>>,
    /// The verdict every test gave.
    pub verdict: Verdict,
    /// The exact stability region of the parameter ([`study_region`]).
    pub region: Option<Region>,
    /// Declared parameters the polynomial does not depend on.
    pub unused: Vec<String>,
    /// What is said beside the region: unused parameters, and each point
    /// where the leading coefficient vanishes with its verdict.
    pub notes: Vec<String>,
}

/// Runs the tests asked for on `p` (only Routh applies to a polynomial in
/// s; a polynomial in `z^-1` is tabled in z). A leading coefficient whose
/// sign depends on a parameter is handled by tabling `P / a_n` instead (the
/// same roots wherever `a_n != 0`; the title says so). The verdicts must
/// agree: they are exact on exact input, so a disagreement is a bug and is
/// returned as [`StabilityError::Disagree`].
///
/// # Errors
/// [`StabilityError::WrongTest`] for Jury or Raible on a polynomial in s,
/// [`StabilityError::ZeroPolynomial`], any error of the tests, and
/// [`StabilityError::Disagree`].
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::{StabilityError, Tests, Verdict, study};
/// // s^2 + 3s + 2 = (s + 1)(s + 2): both roots in the left half plane.
/// let p: Poly<Q> = "s^2 + 3s + 2".parse().unwrap();
/// let s = study(&p, Tests::All).unwrap();
/// assert_eq!((s.reports.len(), &s.verdict), (1, &Verdict::Stable));
/// assert!(matches!(study(&p, Tests::Jury), Err(StabilityError::WrongTest { test: "jury" })));
/// ```
pub fn study<C: StabCoeff>(p: &Poly<C>, tests: Tests) -> Result<Study<C>, StabilityError> {
    let p = p.in_z();
    if p.is_zero() {
        return Err(StabilityError::ZeroPolynomial);
    }
    let in_s = p.var() == Var::S;
    let names: &[&'static str] = match (tests, in_s) {
        (Tests::All, false) => &["jury", "raible", "routh"],
        (Tests::All | Tests::Routh, _) => &["routh"],
        (Tests::Jury, false) => &["jury"],
        (Tests::Raible, false) => &["raible"],
        (Tests::Jury, true) => return Err(StabilityError::WrongTest { test: "jury" }),
        (Tests::Raible, true) => return Err(StabilityError::WrongTest { test: "raible" }),
    };
    let mut reports = Vec::with_capacity(names.len());
    for &name in names {
        let (title, table) = match name {
            "jury" => {
                let (t, on) = with_monic(&p, jury)?;
                (format!("Jury{on}"), TestTable::Jury(t))
            }
            "raible" => {
                let (t, on) = with_monic(&p, raible)?;
                (format!("Raible{on}"), TestTable::Raible(t))
            }
            _ if in_s => ("Routh".to_string(), TestTable::Routh(routh(&p)?)),
            _ => {
                let t = routh_z(&p)?;
                (format!("Routh, on z = (1 + w)/(1 - w): {}", t.poly()), TestTable::Routh(t))
            }
        };
        reports.push(TestReport { name, title, table, region: None });
    }
    let verdict = reports[0].verdict().clone();
    if let Some(r) = reports.iter().find(|r| r.verdict() != &verdict) {
        return Err(StabilityError::Disagree {
            message: format!(
                "the tests disagree ({}: {verdict}, {}: {})",
                reports[0].name,
                r.name,
                r.verdict()
            ),
        });
    }
    Ok(Study { reports, verdict, region: None, unused: Vec::new(), notes: Vec::new() })
}

/// [`study`] over the declared parameters `params`, with the exact region
/// of the one parameter the polynomial depends on: each test's region (they
/// must be equal, else [`StabilityError::Disagree`]), completed at the zeros
/// of the leading coefficient by [`degree_drop_points`]. A region no
/// criterion involves a symbol of (the verdict is the same for every value)
/// is named after the declared parameter when there is one. Declared
/// parameters that do not occur are listed in [`Study::unused`] and noted.
///
/// # Errors
/// Those of [`study`], of the tables' regions (several parameters, an
/// atom), and of [`degree_drop_points`].
///
/// # Examples
/// `K z^2 + z + 0.5` (by hand): for `K != 0` Jury's conditions reduce to
/// `K > 0.5` on the monic `z^2 + z/K + 0.5/K`; at `K = 0` the degree drops
/// to `z + 0.5`, stable (root -0.5), so 0 joins the region.
/// ```
/// use zplane_stability::{Tests, study_region};
/// use zplane_sym::parse_poly_sym;
/// let p = parse_poly_sym("K z^2 + z + 0.5", &["K", "a"]).unwrap();
/// let s = study_region(&p, Tests::Jury, &["K", "a"]).unwrap();
/// assert_eq!(s.unused, ["a"]);
/// assert!(s.notes[1].starts_with("at K = 0 the degree drops: P = z + 0.5"), "{:?}", s.notes);
/// ```
pub fn study_region(
    p: &Poly<RatFn>,
    tests: Tests,
    params: &[&str],
) -> Result<Study<RatFn>, StabilityError> {
    let mut s = study(p, tests)?;
    for r in &mut s.reports {
        let mut region = match &r.table {
            TestTable::Jury(t) => t.region(),
            TestTable::Raible(t) => t.region(),
            TestTable::Routh(t) => t.region(),
        }?;
        if let ([one], None) = (params, region.symbol) {
            region.symbol = Some(Symbol::new(one));
        }
        r.region = Some(region);
    }
    let region = s.reports[0].region.clone();
    if let Some(r0) = &region {
        if let Some(r) = s.reports.iter().find(|r| r.region.as_ref().is_some_and(|x| x != r0)) {
            let other = r.region.as_ref().map(ToString::to_string).unwrap_or_default();
            return Err(StabilityError::Disagree {
                message: format!(
                    "the tests' regions disagree ({}: {r0}; {}: {other})",
                    s.reports[0].name, r.name
                ),
            });
        }
    }
    let p = p.in_z();
    let occurs = |n: &str| {
        let sym = Symbol::new(n);
        p.coeffs().iter().any(|c| c.depends_on(sym))
    };
    s.unused = params.iter().filter(|n| !occurs(n)).map(ToString::to_string).collect();
    if !s.unused.is_empty() {
        s.notes.push(format!(
            "{} {} not occur in the polynomial: the verdict is the same for every value",
            s.unused.join(", "),
            if s.unused.len() == 1 { "does" } else { "do" }
        ));
    }
    if let Some(r) = region {
        let (r, notes) = degree_drop_points(&p, r)?;
        s.notes.extend(notes);
        s.region = Some(r);
    }
    Ok(s)
}

/// Runs a test that needs the sign of the leading coefficient `a_n`; when
/// that sign depends on the parameters, runs it on `P / a_n` instead (its
/// conditions have `a_n` in their denominators, so the region excludes the
/// zeros of `a_n`, where [`degree_drop_points`] decides). The second value
/// is the title's addition naming the polynomial tabled.
fn with_monic<C: StabCoeff, T>(
    p: &Poly<C>,
    test: fn(&Poly<C>) -> Result<T, StabilityError>,
) -> Result<(T, String), StabilityError> {
    match test(p) {
        Err(StabilityError::LeadingSignUnknown) => {
            let lead = p.coeffs().last().cloned().unwrap_or_else(C::one);
            let monic = p.map(|c| c.clone() / lead.clone()).with_var(p.var());
            let t = test(&monic)?;
            let lead = lead.to_work().text();
            Ok((t, format!(", on P / ({lead}) (the leading coefficient depends on the parameter)")))
        }
        r => Ok((r?, String::new())),
    }
}

/// The points where the leading coefficient of `p` (a polynomial in one
/// parameter) vanishes, and what the tests say there: the degree drops, so
/// the tables over the rational functions (which exclude those points) do
/// not apply. At each real zero `x` of `a_n`, a rational number, `P` with
/// the parameter set to `x` is tested exactly (Routh in s, Jury in z);
/// where it is stable, `x` is added to `region`. Returns the region and one
/// note per point; a leading coefficient free of parameters changes
/// nothing.
///
/// # Errors
/// [`StabilityError::IrrationalDegreeDrop`] at an irrational zero of `a_n`
/// (deciding there needs algebraic arithmetic in the tables): stated, not
/// guessed.
///
/// # Examples
/// `(K - 1) z + 0.5` (by hand): for `K != 1` its root `-0.5/(K - 1)` lies
/// inside the unit circle for `K > 1.5` or `K < 0.5`; at `K = 1` it is the
/// constant 0.5, without roots: stable, so 1 joins the region.
/// ```
/// use zplane_poly::Q;
/// use zplane_stability::{degree_drop_points, jury};
/// use zplane_sym::parse_poly_sym;
/// let p = parse_poly_sym("(K - 1) z + 0.5", &["K"]).unwrap();
/// let monic = p.map(|c| c.clone() / p.coeffs()[1].clone());
/// let region = jury(&monic).unwrap().region().unwrap();
/// let (region, notes) = degree_drop_points(&p, region).unwrap();
/// assert!(region.contains(&Q::from_integer(1.into())), "{region}");
/// assert_eq!(notes, ["at K = 1 the degree drops: P = 0.5, stable (included)"]);
/// ```
pub fn degree_drop_points(
    p: &Poly<RatFn>,
    region: Region,
) -> Result<(Region, Vec<String>), StabilityError> {
    let Some(lead) = p.coeffs().last() else { return Ok((region, Vec::new())) };
    let Some((sym, num, _)) = lead.as_univariate() else { return Ok((region, Vec::new())) };
    if num.degree().unwrap_or(0) == 0 {
        return Ok((region, Vec::new()));
    }
    let mut region = region;
    let mut notes = Vec::new();
    for root in AlgNum::real_roots(&num) {
        let Some(x) = root.as_rational().cloned() else {
            return Err(StabilityError::IrrationalDegreeDrop {
                lead: lead.to_string(),
                symbol: sym.name().to_string(),
                point: root.to_string(),
            });
        };
        let mut coeffs = Vec::with_capacity(p.coeffs().len());
        for c in p.coeffs() {
            let v = c
                .subst_q(sym, &x)
                .map_err(|e| StabilityError::Region { message: e.to_string() })?;
            // One parameter: the value at x is a constant.
            coeffs.push(v.as_constant().unwrap_or_default());
        }
        let px: Poly<Q> = Poly::from_ascending(coeffs).with_var(p.var());
        let xs = zplane_poly::coeff::q_to_string(&x);
        if px.is_zero() {
            notes.push(format!("at {sym} = {xs} the polynomial is identically zero (excluded)"));
            continue;
        }
        let v = if p.var() == Var::S {
            routh(&px).map(|t| t.verdict().clone())
        } else {
            jury(&px).map(|t| t.verdict().clone())
        }?;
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
