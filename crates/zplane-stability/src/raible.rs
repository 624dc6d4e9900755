//! Raible's array (textbook section 4.5, Remark 4.5.1, Example 4.5.7).
//!
//! For `P(z) = a_0 z^n + a_1 z^{n-1} + … + a_n` (Raible numbers the
//! coefficients from the leading one) with `a_0 > 0`, the array is built row
//! pair by row pair: a row `a^{(k)}`, the same row reversed with the
//! multiplier `α_k = a_k^{(k)} / a_0^{(k)}`, and the next row
//! `a_i^{(k-1)} = a_i^{(k)} - α_k a_{k-i}^{(k)}` (the textbook's sentence says
//! "α times row 2 minus row 1", but its printed array, and Raible's rule, are
//! `row 1 - α row 2`). The last row holds the single number `a_0^{(0)}`.
//!
//! **Criterion.** All roots are inside the unit circle iff `a_0^{(i)} > 0` for
//! `i = 0, …, n-1`. A negative `a_0` is handled by negating `P` (Remark 4.5.1).
//!
//! **Counting theorem.** The array is the Schur–Cohn recursion
//! `z A_{k-1}(z) = A_k(z) - α_k A_k^*(z)`: when no `a_0^{(i)}` vanishes, the
//! number of negative `a_0^{(i)}`, `i = 0, …, n-1`, equals the number of roots
//! outside the unit circle, and none lies on it (Rouché's theorem at each
//! step; Åström and Wittenmark, *Computer-Controlled Systems*, section 3.2).
//!
//! **Singular arrays.** When some `a_0^{(i)}` is zero the count is taken by
//! Jury's limit method: `z → (1 ± ε) z`, signs read as `ε → 0+`.
//!
//! **Size.** Verdicts on exact input use the division-free form
//! `sgn(a_0^{(k)}) (a_0^{(k)} a_i^{(k)} - a_k^{(k)} a_{k-i}^{(k)})`, which is the
//! textbook row times `|a_0^{(k)}|`, made primitive: same signs, entries the
//! size of the underlying determinants.

use std::sync::OnceLock;

use zplane_poly::expr::{Expr, Rel};
use zplane_poly::{Coeff, Poly, Q};

use crate::coeff::{Decision, StabCoeff, WorkCoeff};
use crate::eps::Eps;
use crate::error::StabilityError;
use crate::present;
use crate::schur_cohn::{
    Signs, eps_count, exact_count, make_leading_positive, push_row_pair, table_verdict,
};
use crate::table::{Cell, Table};
use crate::verdict::{Count, Criterion, Verdict, check_input};

/// Degrees up to which tables show the textbook's own (unscaled) entries.
///
/// ```
/// assert_eq!(zplane_stability::TEXTBOOK_MAX_DEGREE, 12);
/// ```
pub const TEXTBOOK_MAX_DEGREE: usize = 12;

/// Raible's array of a polynomial, its criteria and verdict.
///
/// # Examples
/// Example 4.5.7 of the textbook (golden record `002.4.5.7`):
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::{raible, Verdict};
/// let p: Poly<Q> = "-z^3 - 0.7z^2 - 0.5z + 0.3".parse().unwrap();
/// let r = raible(&p).unwrap();
/// assert!(r.negated());
/// let alphas: Vec<String> = r.alphas().iter().map(|a| a.to_string()).collect();
/// assert_eq!(alphas, ["-3/10", "71/91", "85/162"]);
/// assert_eq!(r.verdict(), &Verdict::Stable);
/// ```
#[derive(Debug, Clone)]
pub struct RaibleTable<C: StabCoeff> {
    poly: Poly<C>,
    negated: bool,
    scaled: bool,
    rows: Vec<Vec<C::Work>>,
    // Exact tables compute the multipliers on request (each is one reduction
    // of two long entries, and the verdict and criteria do not read them).
    alphas: OnceLock<Vec<C::Work>>,
    // The criteria and their texts, likewise on request (only symbolic
    // verdicts read them, and build them at once).
    criteria: OnceLock<Vec<Criterion<C::Work>>>,
    verdict: Verdict,
}

/// Builds Raible's array and decides stability.
///
/// # Errors
/// [`StabilityError::ZeroPolynomial`], [`StabilityError::NotFinite`];
/// [`StabilityError::LeadingSignUnknown`] for a symbolic leading coefficient
/// of unknown sign; [`StabilityError::Unresolved`] if a singular array resists
/// the limit method.
///
/// # References
/// Textbook section 4.5, Raible's criterion, Remark 4.5.1, Example 4.5.7.
///
/// # Examples
/// Example 4.5.7: the first elements of `z^3 + 0.7z^2 + 0.5z - 0.3` are 1,
/// 91/100, 162/455, 209/810, all positive (golden `002.4.5.7.raible_rows`).
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::{raible, Verdict};
/// let p: Poly<Q> = "z^3 + 0.7z^2 + 0.5z - 0.3".parse().unwrap();
/// let r = raible(&p).unwrap();
/// assert_eq!(r.verdict(), &Verdict::Stable);
/// let firsts: Vec<String> = r.table().rows_text().iter().step_by(2).map(|row| row[0].clone()).collect();
/// assert_eq!(firsts, ["1", "0.91", "162/455", "209/810"]);
/// ```
pub fn raible<C: StabCoeff>(p: &Poly<C>) -> Result<RaibleTable<C>, StabilityError> {
    let p = &p.in_z();
    let n = check_input(p)?;
    let mut desc: Vec<C::Work> = p.to_descending().iter().map(StabCoeff::to_work).collect();
    let negated = make_leading_positive(&mut desc, 0)?;
    // Exact input: the table computed once in integers, with its count.
    let fast = C::Work::as_rationals(&desc)
        .map(|d| crate::exact::raible_exact(&d, n <= TEXTBOOK_MAX_DEGREE))
        .and_then(|r| {
            let rows = crate::exact::rows_from_q::<C::Work>(r.rows)?;
            Some((rows, OnceLock::new(), r.scaled, r.outside))
        });
    let (rows, alphas, scaled, fast_outside) = match fast {
        Some(f) => f,
        None => {
            let (rows, alphas, scaled) = generic_rows(&desc);
            (rows, OnceLock::from(alphas), scaled, None)
        }
    };
    let criteria = OnceLock::new();
    let verdict = table_verdict(
        p,
        fast_outside,
        || criteria.get_or_init(|| raible_criteria(&rows, n)).as_slice(),
        "raible",
        count_exact,
        || raible_signs(desc),
        |k| present::text(&present::vs_zero(present::raible_first(k), Rel::Gt)),
    )?;
    Ok(RaibleTable { poly: p.clone(), negated, scaled, rows, alphas, criteria, verdict })
}

/// The criteria `a_0^(i) > 0`, `i = n-1, …, 0`, with their texts, from the
/// rows `a^{(n)}, a^{(n-1)}, …`.
fn raible_criteria<W: WorkCoeff>(rows: &[Vec<W>], n: usize) -> Vec<Criterion<W>> {
    let criterion = |(j, row): (usize, &Vec<W>)| {
        let i = n - j;
        let (text, latex) = present::render(&present::vs_zero(present::raible_first(i), Rel::Gt));
        let detail = present::text(&present::vs_zero(present::value(&row[0]), Rel::Gt));
        Criterion::new(text, latex, detail, row[0].clone())
    };
    rows.iter().enumerate().skip(1).map(criterion).collect()
}

/// The rows, multipliers and whether they are scaled, for the kinds without
/// the integer path (floats and symbolic entries, which are never too long
/// to show: the scaled branch is a safeguard).
#[allow(clippy::type_complexity)] // (rows, multipliers, scaled)
fn generic_rows<W: WorkCoeff>(desc: &[W]) -> (Vec<Vec<W>>, Vec<W>, bool) {
    match raible_rows(desc.to_vec(), false) {
        Some((rows, alphas)) => (rows, alphas, false),
        None => {
            let (rows, alphas) = raible_rows(desc.to_vec(), true).unwrap_or_default();
            (rows, alphas, true)
        }
    }
}

/// The textbook rows `a^{(n)}, a^{(n-1)}, …` and multipliers `α_n, α_{n-1}, …`;
/// stops early at an exactly zero leading element. `None` when an unscaled
/// entry grows too long to show ([`WorkCoeff::is_large`]).
fn raible_rows<W: WorkCoeff>(desc: Vec<W>, scaled: bool) -> Option<(Vec<Vec<W>>, Vec<W>)> {
    let mut rows = vec![desc];
    let mut alphas = Vec::new();
    loop {
        let row = rows.last().cloned().unwrap_or_default();
        let k = row.len() - 1;
        if k == 0 || row[0].is_zero() {
            break;
        }
        let alpha = row[k].clone() / row[0].clone();
        let mut next: Vec<W> =
            (0..k).map(|i| row[i].clone() - alpha.clone() * row[k - i].clone()).collect();
        if scaled {
            W::normalise_row(&mut next);
        } else if next.iter().any(WorkCoeff::is_large) {
            return None;
        }
        alphas.push(alpha);
        rows.push(next);
    }
    Some((rows, alphas))
}

/// Signs of `a_0^{(n)}, …, a_0^{(0)}` by the division-free scaled recursion,
/// or the level at which a leading element is zero or undecidable.
fn raible_signs<W: WorkCoeff>(desc: Vec<W>) -> Signs {
    let mut row = desc;
    let mut signs = Vec::with_capacity(row.len());
    W::normalise_row(&mut row);
    loop {
        let k = row.len() - 1;
        let d = row[0].decide();
        match d {
            Decision::Positive | Decision::Negative => signs.push(d),
            other => return Err((k, other)),
        }
        if k == 0 {
            return Ok(signs);
        }
        let (r0, rk) = (row[0].clone(), row[k].clone());
        let mut next: Vec<W> = (0..k)
            .map(|i| {
                let x = r0.clone() * row[i].clone() - rk.clone() * row[k - i].clone();
                if d == Decision::Negative { -x } else { x }
            })
            .collect();
        W::normalise_row(&mut next);
        row = next;
    }
}

/// The exact root count by Raible's array.
///
/// # Errors
/// [`StabilityError::Unresolved`] if a singular array resists the limit method.
pub(crate) fn count_exact(p: &Poly<Q>) -> Result<Count, StabilityError> {
    let signs = raible_signs(crate::int::Int::primitive(p).to_descending());
    exact_count(p, signs, "raible", count_exact, count_eps)
}

fn count_eps(asc: Vec<Eps>) -> Result<Option<usize>, StabilityError> {
    let desc: Vec<Eps> = asc.into_iter().rev().collect();
    eps_count(raible_signs(desc), "raible", |k| {
        format!("a_0^({k}) vanishes identically under z -> (1 ± ε)z")
    })
}

impl<C: StabCoeff> RaibleTable<C> {
    /// The rows `a^{(n)}, a^{(n-1)}, …, a^{(0)}` (without the reversed rows).
    ///
    /// # Examples
    /// Example 4.5.7 (golden `002.4.5.7.raible_rows` and `.raible_alphas`):
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^3 + 0.7z^2 + 0.5z - 0.3".parse().unwrap();
    /// let r = zplane_stability::raible(&p).unwrap();
    /// assert_eq!(r.rows()[1].iter().map(ToString::to_string).collect::<Vec<_>>(), ["91/100", "17/20", "71/100"]);
    /// ```
    #[must_use]
    pub fn rows(&self) -> Vec<Vec<C>> {
        self.rows.iter().map(|r| r.iter().map(C::from_work).collect()).collect()
    }

    /// The first elements `a_0^{(n)}, …, a_0^{(0)}`.
    ///
    /// # Examples
    /// Example 4.5.7 (golden `002.4.5.7.raible_rows` and `.raible_alphas`):
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^3 + 0.7z^2 + 0.5z - 0.3".parse().unwrap();
    /// let r = zplane_stability::raible(&p).unwrap();
    /// let f: Vec<String> = r.first_elements().iter().map(ToString::to_string).collect();
    /// assert_eq!(f, ["1", "91/100", "162/455", "209/810"]);
    /// ```
    #[must_use]
    pub fn first_elements(&self) -> Vec<C> {
        self.rows.iter().map(|r| C::from_work(&r[0])).collect()
    }

    /// The multipliers `α_n, α_{n-1}, …, α_1` (for exact tables computed on
    /// the first request: the ratio of the last to the first entry of each
    /// row, the same for the textbook's rows and the scaled ones).
    ///
    /// # Examples
    /// Example 4.5.7 (golden `002.4.5.7.raible_rows` and `.raible_alphas`):
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^3 + 0.7z^2 + 0.5z - 0.3".parse().unwrap();
    /// let r = zplane_stability::raible(&p).unwrap();
    /// let a: Vec<String> = r.alphas().iter().map(ToString::to_string).collect();
    /// assert_eq!(a, ["-3/10", "71/91", "85/162"]);
    /// ```
    #[must_use]
    pub fn alphas(&self) -> Vec<C> {
        self.work_alphas().iter().map(C::from_work).collect()
    }

    /// The criteria, built on the first request.
    fn criteria_slice(&self) -> &[Criterion<C::Work>] {
        let n = self.poly.degree().unwrap_or(0);
        self.criteria.get_or_init(|| raible_criteria(&self.rows, n))
    }

    fn work_alphas(&self) -> &[C::Work] {
        self.alphas.get_or_init(|| {
            let rows =
                self.rows.iter().filter(|r| r.len() > 1 && !zplane_poly::Coeff::is_zero(&r[0]));
            rows.map(|r| {
                let (first, last) = (&r[0], &r[r.len() - 1]);
                first
                    .as_rational()
                    .zip(last.as_rational())
                    .and_then(|(f, l)| C::Work::from_rational(crate::exact::ratio(l, f)))
                    .unwrap_or_else(|| last.clone() / first.clone())
            })
            .collect()
        })
    }

    /// The array in the textbook's layout: each row, then it reversed with its
    /// multiplier, and the last single number.
    ///
    /// # Examples
    /// Example 4.5.7 (golden `002.4.5.7.raible_rows` and `.raible_alphas`):
    /// rows `1 0.7 0.5 -0.3`, reversed with `α_3 = -0.3`, then `0.91 0.85
    /// 0.71` (`0.7 - (-0.3)(0.5) = 0.85`, by hand), down to `209/810`.
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^3 + 0.7z^2 + 0.5z - 0.3".parse().unwrap();
    /// let t = zplane_stability::raible(&p).unwrap().table();
    /// let rows = t.rows_text();
    /// assert_eq!(rows.len(), 7);
    /// assert_eq!(rows[0], ["1", "0.7", "0.5", "-0.3"]);
    /// assert_eq!(rows[1], ["-0.3", "0.5", "0.7", "1"]);
    /// assert_eq!(t.rows[1].note, "α_3 = -0.3");
    /// assert_eq!(rows[2], ["0.91", "0.85", "0.71"]);
    /// assert_eq!(rows[6], ["209/810"]);
    /// ```
    #[must_use]
    pub fn table(&self) -> Table {
        let mut rows = Vec::new();
        let n = self.rows.len();
        for (j, r) in self.rows.iter().enumerate() {
            let k = r.len() - 1;
            let reversed_note = self.work_alphas().get(j).map(|alpha| {
                let name = Expr::symbol(&format!("α_{k}"));
                present::render(&Expr::equation(name, present::value(alpha)))
            });
            let cells = r.iter().map(Cell::of).collect();
            push_row_pair(&mut rows, j, cells, (String::new(), String::new()), reversed_note);
        }
        let mut notes = Vec::new();
        if self.negated {
            notes.push("a_0 < 0: the array is that of -P(z) (Remark 4.5.1)".to_string());
        }
        if self.scaled {
            notes.push("rows scaled by positive factors (signs and multipliers unchanged)".into());
        }
        if n <= self.poly.degree().unwrap_or(0) {
            notes.push(format!(
                "a_0^({}) = 0: singular array; the count uses the limit z -> (1 ± ε)z",
                self.poly.degree().unwrap_or(0) + 1 - n
            ));
        }
        Table { rows, notes }
    }

    /// `{"table": …, "conditions": [{text, detail, holds}], "verdict": …,
    /// "negated", "alphas"}`.
    ///
    /// # Examples
    /// Remark 4.5.1 with Example 4.5.7: `-z^3 - 0.7z^2 - 0.5z + 0.3` is
    /// negated; its multipliers are `-0.3, 71/91, 85/162` (golden
    /// `002.4.5.7.raible_alphas`: `-0.3, 0.78022, 0.52469`).
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "-z^3 - 0.7z^2 - 0.5z + 0.3".parse().unwrap();
    /// let v = zplane_stability::raible(&p).unwrap().to_json();
    /// assert_eq!(v["negated"], true);
    /// assert_eq!(v["alphas"], serde_json::json!(["-0.3", "71/91", "85/162"]));
    /// assert_eq!(v["verdict"], "stable");
    /// assert_eq!(v["outside"], 0);
    /// ```
    #[must_use]
    pub fn to_json(&self) -> serde_json::Value {
        let alphas: Vec<String> = self.work_alphas().iter().map(WorkCoeff::text).collect();
        self.test_json(serde_json::json!({ "negated": self.negated, "alphas": alphas }))
    }
}

crate::accessors::table_accessors!(RaibleTable, negated);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::q;

    #[test]
    fn counting_theorem_on_known_roots() {
        // (z - 2)(z - 3): both outside; (z - 2)(z - 1/4): one outside.
        assert_eq!(count_exact(&q("(z-2)(z-3)")).unwrap(), Count { outside: 2, on_boundary: 0 });
        assert_eq!(count_exact(&q("(z-2)(z-0.25)")).unwrap(), Count { outside: 1, on_boundary: 0 });
    }

    #[test]
    fn verdicts_format_no_criterion_until_asked() {
        // z^2 + 0.6z + 0.4 (Example 4.5.5 at K = 2), exact and in floats: the
        // verdict is read without the criteria, whose texts are built on the
        // first request. By hand: α_2 = 0.4, a^(1) = (1 - 0.16, 0.6 - 0.24)
        // = (0.84, 0.36), α_1 = 0.36/0.84 = 3/7, a_0^(0) = 0.84 - (3/7) 0.36
        // = 24/35; in floats 0.6857142857142857 (python3: `repr` of the same
        // operations, the shortest round-trip digits f64's Display prints).
        let exact = q("z^2 + 0.6z + 0.4");
        let float = exact.map(zplane_poly::coeff::q_to_f64);
        fn details<C: StabCoeff>(t: &RaibleTable<C>) -> Vec<String> {
            t.criteria().iter().map(|c| format!("{}: {}", c.text(), c.detail())).collect()
        }
        let e = raible(&exact).unwrap();
        assert!(e.criteria.get().is_none());
        assert_eq!(e.verdict(), &Verdict::Stable);
        assert_eq!(details(&e), ["a_0^(1) > 0: 0.84 > 0", "a_0^(0) > 0: 24/35 > 0"]);
        let f = raible(&float).unwrap();
        assert!(f.criteria.get().is_none());
        assert_eq!(f.verdict(), &Verdict::Stable);
        let copy = f.clone();
        let want = ["a_0^(1) > 0: 0.84 > 0", "a_0^(0) > 0: 0.6857142857142857 > 0"];
        assert_eq!(details(&f), want);
        assert_eq!(copy.criteria(), f.criteria());
        // Symbolic verdicts read the criteria, so they are built with the table.
        let s = zplane_sym::parse_poly_sym("z^2 + (K - 1.4)z + 0.4", &["K"]).unwrap();
        let t = raible(&s).unwrap();
        assert!(t.criteria.get().is_some());
        assert_eq!(t.verdict(), &Verdict::Conditional);
    }

    #[test]
    fn singular_arrays_use_the_limit() {
        // (z - 1)(z + 1): two on the circle; (z - 2)(z - 1/2): a reciprocal pair.
        assert_eq!(count_exact(&q("z^2 - 1")).unwrap(), Count { outside: 0, on_boundary: 2 });
        assert_eq!(count_exact(&q("(z-2)(z-0.5)")).unwrap(), Count { outside: 1, on_boundary: 0 });
        // z^2 + z - 1: |a_n| = |a_0| without roots on the circle (roots 0.618, -1.618).
        assert_eq!(count_exact(&q("z^2 + z - 1")).unwrap(), Count { outside: 1, on_boundary: 0 });
    }
}
