//! Jury's array and criterion (textbook section 4.5, Example 4.5.5).
//!
//! For `P(z) = a_n z^n + … + a_1 z + a_0` with `a_n > 0` the array has rows
//! `a_0 … a_n`, the same reversed, then `b_0 … b_{n-1}` with
//! `b_k = |a_0 a_{n-k}; a_n a_k| = a_0 a_k - a_n a_{n-k}`, reversed, then
//! `c_k = |b_0 b_{n-1-k}; b_{n-1} b_k|`, … down to the three numbers
//! `q_0, q_1, q_2` of row `2n - 3`. `P` is stable iff `P(1) > 0`,
//! `(-1)^n P(-1) > 0` and the `n - 1` constraints `|a_0| < |a_n|`,
//! `|b_0| > |b_{n-1}|`, …, `|q_0| > |q_2|` hold. A negative `a_n` is handled
//! by negating `P`, as Remark 4.5.1 does for Raible.
//!
//! **Counting.** Jury's rows are Raible's rows up to sign and scale (row `j`
//! of Jury is `s_j` times row `j` of Raible with `s_1 = -a_n`,
//! `s_{j+1} = s_j · (first entry of Jury row j)`), so continuing the array two
//! more levels gives the signs of Raible's `a_0^{(i)}` and, when none is zero,
//! the number of roots outside the unit circle (see [`crate::raible`]).
//! Singular arrays are counted by Jury's limit `z → (1 ± ε) z`.
//!
//! **Size.** The 2×2 determinants square the size of the entries at every
//! level; verdicts on exact input use rows made primitive after each level
//! (a positive factor: the constraints compare magnitudes within a row and
//! the signs of first entries are unchanged), and tables above degree
//! [`TEXTBOOK_MAX_DEGREE`](crate::TEXTBOOK_MAX_DEGREE) show those scaled rows.
//!
//! **Symbolic entries** have no known positive factor to divide by, and the
//! textbook's level `j` has degree `2^j` in the parameters. The
//! *fraction-free* recursion divides level `j >= 3` by the first entry of
//! level `j - 2`; the division is exact (a polynomial identity in the
//! coefficients, checked in generic coefficients up to degree 6 by
//! `tests/data/jury_fraction_free.py`) and keeps degrees at `O(j)`. The
//! magnitude comparisons `|x_0| > |x_m|` are unchanged by the division
//! wherever the divisor is non-zero, and where it is zero an earlier
//! comparison already fails, so the conditions describe the same set.
//! Symbolic tables whose textbook entries would exceed
//! [`LARGE_ENTRY_DEGREE`](crate::LARGE_ENTRY_DEGREE) show the fraction-free
//! rows; the conditions and regions always use them
//! ([`JuryTable::conditions`]). With one parameter the rows are computed in
//! integer polynomials (`symjury`).

use std::sync::OnceLock;

use zplane_poly::expr::{Expr, Rel};
use zplane_poly::{Coeff, Poly, Q};

use crate::coeff::{Decision, Kind, StabCoeff, WorkCoeff};
use crate::eps::Eps;
use crate::error::StabilityError;
use crate::present;
use crate::raible::TEXTBOOK_MAX_DEGREE;
use crate::schur_cohn::{
    Signs, eps_count, exact_count, make_leading_positive, outside_from_signs, push_row_pair,
    table_verdict,
};
use crate::table::{Cell, Table};
use crate::verdict::{Count, Criterion, Verdict, abs_gt, check_input};

/// Jury's array of a polynomial, its conditions and verdict.
///
/// # Examples
/// Example 4.5.5 of the textbook at `K = 2`: `z^2 + 0.6z + 0.4`.
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::{jury, Verdict};
/// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
/// let j = jury(&p).unwrap();
/// let holds: Vec<_> = j.criteria().iter().map(|c| (c.text().to_string(), c.holds())).collect();
/// assert_eq!(holds[0], ("P(1) > 0".to_string(), Some(true)));
/// assert_eq!(holds[2], ("|a_0| < |a_2|".to_string(), Some(true)));
/// assert_eq!(j.verdict(), &Verdict::Stable);
/// ```
#[derive(Debug, Clone)]
pub struct JuryTable<C: StabCoeff> {
    poly: Poly<C>,
    negated: bool,
    scaled: bool,
    levels: Vec<Vec<C::Work>>,
    // `(P(1), (-1)^n P(-1))` of the tabled (sign-normalised) polynomial.
    ends: (C::Work, C::Work),
    // Each level's magnitude comparison, when the integer-polynomial rows
    // computed it (one parameter).
    squares: Option<Vec<C::Work>>,
    // The criteria and their texts, built on the first request (the verdict
    // of exact and float tables does not read them; symbolic verdicts do,
    // and build them at once).
    criteria: OnceLock<Vec<Criterion<C::Work>>>,
    verdict: Verdict,
}

/// Builds Jury's array and decides stability.
///
/// # Errors
/// [`StabilityError::ZeroPolynomial`], [`StabilityError::NotFinite`];
/// [`StabilityError::LeadingSignUnknown`] for a symbolic leading coefficient
/// of unknown sign; [`StabilityError::Unresolved`] if a singular array resists
/// the limit method.
///
/// # References
/// Textbook section 4.5, Jury's stability criterion, Example 4.5.5.
///
/// # Examples
/// Example 4.5.5 at `K = 3`: `z^2 + 1.6z + 0.4` has `P(-1) = 1 - 1.6 + 0.4 =
/// -0.2 < 0`, so a root lies outside the circle (by hand: the roots are
/// `-0.8 ± sqrt(0.24)`, `-1.2899` and `-0.3101`).
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::{jury, Verdict};
/// let p: Poly<Q> = "z^2 + 1.6z + 0.4".parse().unwrap();
/// let j = jury(&p).unwrap();
/// assert_eq!(j.criteria()[1].detail(), "P(-1) = -0.2 > 0");
/// assert_eq!(j.criteria()[1].holds(), Some(false));
/// assert!(matches!(j.verdict(), Verdict::Unstable { .. }));
/// ```
pub fn jury<C: StabCoeff>(p: &Poly<C>) -> Result<JuryTable<C>, StabilityError> {
    let p = &p.in_z();
    let n = check_input(p)?;
    let mut asc: Vec<C::Work> = p.coeffs().iter().map(StabCoeff::to_work).collect();
    let negated = make_leading_positive(&mut asc, n)?;
    let shown = n.saturating_sub(2) + 1; // levels 0 ..= n-2 (the q row), at least one
    // Exact input: the array computed once in integers, with its count.
    let mut ends = None;
    let fast = C::Work::as_rationals(&asc)
        .map(|a| crate::exact::jury_exact(&a, shown, n <= TEXTBOOK_MAX_DEGREE))
        .and_then(|j| {
            ends = C::Work::from_rational(j.ends.0).zip(C::Work::from_rational(j.ends.1));
            Some((crate::exact::rows_from_q::<C::Work>(j.levels)?, j.scaled, j.outside))
        });
    // One parameter: the array in integer polynomials, with its conditions.
    let sym = if fast.is_none() { symbolic_levels::<C::Work>(&asc, shown, false) } else { None };
    let squares = sym.as_ref().map(|s| s.2.clone());
    let (levels, scaled, fast_outside) = match (fast, sym) {
        (Some(f), _) => f,
        (None, Some((levels, scaled, _))) => (levels, scaled, None),
        (None, None) => {
            let (levels, scaled) = generic_levels::<C>(&asc, n, shown);
            (levels, scaled, None)
        }
    };
    let ends = jury_ends(&asc, n, ends);
    let criteria = OnceLock::new();
    let build = || jury_criteria(&ends, &levels, n, squares.as_deref());
    let too_close = |j: usize| {
        if j == 1 {
            "|a_0| < |a_n|".to_string()
        } else {
            format!("|{x}_0| > |{x}_last|", x = letter(j - 1))
        }
    };
    let verdict = table_verdict(
        p,
        fast_outside,
        || criteria.get_or_init(build).as_slice(),
        "jury",
        count_exact,
        || jury_signs(asc),
        too_close,
    )?;
    Ok(JuryTable { poly: p.clone(), negated, scaled, levels, ends, squares, criteria, verdict })
}

/// The levels and whether they are scaled, for the kinds without the
/// integer path (floats: scaled by powers of two above the textbook degrees;
/// symbolic entries: never scaled).
fn generic_levels<C: StabCoeff>(
    asc: &[C::Work],
    n: usize,
    shown: usize,
) -> (Vec<Vec<C::Work>>, bool) {
    let mut scaled = C::KIND != Kind::Symbolic && n > TEXTBOOK_MAX_DEGREE;
    let unscaled = if scaled { None } else { jury_levels(asc.to_vec(), shown, false) };
    let levels = match unscaled {
        Some(l) => l,
        // Large degree (or, as a safeguard, entries too long): the scaled rows.
        None => {
            scaled = true;
            jury_levels(asc.to_vec(), shown, true).unwrap_or_default()
        }
    };
    (levels, scaled)
}

/// The levels, whether they are scaled, and each level's `x_0^2 - x_m^2`,
/// when the entries are polynomials in one parameter
/// ([`crate::symjury`]).
type SymLevels<W> = (Vec<Vec<W>>, bool, Vec<W>);

fn symbolic_levels<W: WorkCoeff>(asc: &[W], count: usize, force: bool) -> Option<SymLevels<W>> {
    let sym = crate::symjury::jury_univariate(W::as_ratfns(asc)?, count, force)?;
    let row = |r: Vec<zplane_sym::RatFn>| r.into_iter().map(W::from_ratfn).collect();
    Some((sym.levels.into_iter().map(row).collect::<Option<_>>()?, sym.scaled, row(sym.squares)?))
}

/// The letter of level `j`: `a, b, c, …`.
fn letter(j: usize) -> String {
    if j < 26 { char::from(b'a' + j as u8).to_string() } else { format!("l{j}") }
}

/// Levels `0 .. count` of the array (level 0 is `a_0 … a_n`); `None` when an
/// unscaled entry grows too long to show ([`WorkCoeff::is_large`]).
fn jury_levels<W: WorkCoeff>(asc: Vec<W>, count: usize, scaled: bool) -> Option<Vec<Vec<W>>> {
    let mut levels = vec![asc];
    while levels.len() < count {
        let l = levels.last().cloned().unwrap_or_default();
        let m = l.len() - 1;
        if m == 0 {
            break;
        }
        // x_k = |x_0 x_{m-k}; x_m x_k| = x_0 x_k - x_m x_{m-k}, k = 0 … m-1
        let mut next: Vec<W> =
            (0..m).map(|k| l[0].clone() * l[k].clone() - l[m].clone() * l[m - k].clone()).collect();
        if scaled {
            W::normalise_row(&mut next);
            // Fraction-free: level j >= 3 divided by the first entry of level
            // j - 2 (exactly, for polynomial entries).
            let j = levels.len();
            if W::DIVIDES_ROWS && j >= 3 && !levels[j - 2][0].is_zero() {
                let d = levels[j - 2][0].clone();
                next = next.into_iter().map(|x| x / d.clone()).collect();
            }
        } else if next.iter().any(WorkCoeff::is_large) {
            return None;
        }
        levels.push(next);
    }
    Some(levels)
}

/// `(P(1), (-1)^n P(-1))` of the polynomial with ascending coefficients
/// `asc`: `ends` when given (the integer table's), exactly for rational
/// coefficients, otherwise summed in `W`.
fn jury_ends<W: WorkCoeff>(asc: &[W], n: usize, ends: Option<(W, W)>) -> (W, W) {
    // (-1)^n P(-1) = Σ (-1)^(n-k) a_k
    let odd = |k: usize| (n - k) % 2 == 1;
    let exact = ends.or_else(|| {
        let q = W::as_rationals(asc)?;
        let p1 = W::from_rational(crate::exact::signed_sum(&q, |_| false))?;
        Some((p1, W::from_rational(crate::exact::signed_sum(&q, odd))?))
    });
    exact.unwrap_or_else(|| {
        let p1 = asc.iter().cloned().fold(W::zero(), |s, a| s + a);
        let pm1 = asc
            .iter()
            .enumerate()
            .fold(W::zero(), |s, (k, a)| if odd(k) { s - a.clone() } else { s + a.clone() });
        (p1, pm1)
    })
}

/// The criteria, with their texts, from `ends` = `(P(1), (-1)^n P(-1))`
/// ([`jury_ends`]) and the levels; `squares[j]`, when given, is the value of
/// level `j`'s magnitude comparison (`x_0^2 - x_m^2`, for level 0
/// `a_n^2 - a_0^2`).
fn jury_criteria<W: WorkCoeff>(
    (p1, pm1): &(W, W),
    levels: &[Vec<W>],
    n: usize,
    squares: Option<&[W]>,
) -> Vec<Criterion<W>> {
    let (p1, pm1) = (p1.clone(), pm1.clone());
    let mut out = Vec::new();
    // `P(x) rel 0`, and its detail `P(x) = value rel 0`, from one tree each.
    let mut at = |x: i64, rel: Rel, shown: &W, expr: W| {
        let (text, latex) = present::render(&present::vs_zero(present::p_at(x), rel));
        let valued = Expr::equation(present::p_at(x), present::value(shown));
        let detail = present::text(&Expr::relation(valued, rel, Expr::int(0)));
        out.push(Criterion::new(text, latex, detail, expr));
    };
    at(1, Rel::Gt, &p1, p1.clone());
    let (rel, shown_pm1) =
        if n % 2 == 0 { (Rel::Gt, pm1.clone()) } else { (Rel::Lt, -pm1.clone()) };
    at(-1, rel, &shown_pm1, pm1);
    for (j, l) in levels.iter().enumerate().take(n.saturating_sub(1)) {
        let m = l.len() - 1;
        let x = letter(j);
        // The first level is written by the polynomial's own degree `n`
        // (`|a_0| < |a_n|`), each later one by its last index.
        let (rel, last, expr) = if j == 0 {
            (Rel::Lt, n, squares.map_or_else(|| abs_gt(&l[m], &l[0]), |s| s[0].clone()))
        } else {
            (Rel::Gt, m, squares.map_or_else(|| abs_gt(&l[0], &l[m]), |s| s[j].clone()))
        };
        let crit = Expr::relation(
            present::abs(present::indexed(&x, 0)),
            rel,
            present::abs(present::indexed(&x, last)),
        );
        let (text, latex) = present::render(&crit);
        let detail = present::text(&Expr::relation(
            present::abs(present::value(&l[0])),
            rel,
            present::abs(present::value(&l[m])),
        ));
        out.push(Criterion::new(text, latex, detail, expr));
    }
    out
}

/// Signs of Raible's `a_0^{(n)}, …, a_0^{(0)}` read from Jury's first entries,
/// or the level whose first entry is zero or undecidable.
fn jury_signs<W: WorkCoeff>(asc: Vec<W>) -> Signs {
    let n = asc.len() - 1;
    let lead = asc[n].decide();
    let mut row = asc;
    W::normalise_row(&mut row);
    let neg = |d: Decision| match d {
        Decision::Positive => Decision::Negative,
        Decision::Negative => Decision::Positive,
        d => d,
    };
    let mul =
        |a: Decision, b: Decision| if a == b { Decision::Positive } else { Decision::Negative };
    let mut signs = vec![lead];
    let mut s = neg(lead); // sign of s_1 = -a_n
    for j in 1..=n {
        let m = row.len() - 1;
        let mut next: Vec<W> = (0..m)
            .map(|k| row[0].clone() * row[k].clone() - row[m].clone() * row[m - k].clone())
            .collect();
        W::normalise_row(&mut next);
        let d = next[0].decide();
        if !matches!(d, Decision::Positive | Decision::Negative) {
            return Err((j, d));
        }
        signs.push(mul(d, s));
        s = mul(s, d);
        row = next;
    }
    Ok(signs)
}

/// The roots outside from Jury's recursion over `W`, when every first
/// entry's sign is certain (`None` otherwise).
pub(crate) fn count_signs<W: WorkCoeff>(asc: Vec<W>) -> Option<usize> {
    jury_signs(asc).ok().map(|s| outside_from_signs(&s))
}

/// The exact root count by Jury's array.
pub(crate) fn count_exact(p: &Poly<Q>) -> Result<Count, StabilityError> {
    let signs = jury_signs(crate::int::Int::primitive(p).into_ascending());
    exact_count(p, signs, "jury", count_exact, count_eps)
}

fn count_eps(asc: Vec<Eps>) -> Result<Option<usize>, StabilityError> {
    eps_count(jury_signs(asc), "jury", |j| {
        format!("the first entry of level {j} vanishes identically under z -> (1 ± ε)z")
    })
}

impl<C: StabCoeff> JuryTable<C> {
    /// The criteria from scaled rows (the table's own when it is scaled):
    /// for symbolic entries the fraction-free rows, whose conditions have
    /// degree growing linearly instead of doubling with the level. Each
    /// differs from the textbook's by a factor that is non-zero wherever the
    /// earlier criteria hold, so together they define the same set.
    pub(crate) fn scaled_criteria(&self) -> Vec<Criterion<C::Work>> {
        if self.scaled {
            return self.criteria_slice().to_vec();
        }
        let n = self.levels[0].len() - 1;
        let ends = jury_ends(&self.levels[0], n, None);
        if let Some((levels, _, squares)) =
            symbolic_levels(&self.levels[0], self.levels.len(), true)
        {
            return jury_criteria(&ends, &levels, n, Some(&squares));
        }
        let levels =
            jury_levels(self.levels[0].clone(), self.levels.len(), true).unwrap_or_default();
        jury_criteria(&ends, &levels, n, None)
    }

    /// The criteria, built on the first request.
    fn criteria_slice(&self) -> &[Criterion<C::Work>] {
        let n = self.poly.degree().unwrap_or(0);
        self.criteria
            .get_or_init(|| jury_criteria(&self.ends, &self.levels, n, self.squares.as_deref()))
    }

    /// The levels `a`, `b`, `c`, … of the array, each from index 0 up
    /// (the reversed rows are not repeated).
    ///
    /// # Examples
    /// Example 4.5.5 at `K = 2`: `z^2 + 0.6z + 0.4`, one level `a_0, a_1, a_2` (by hand).
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^2 + 0.6z + 0.4".parse().unwrap();
    /// let j = zplane_stability::jury(&p).unwrap();
    /// let l: Vec<Vec<String>> = j.levels().iter().map(|r| r.iter().map(ToString::to_string).collect()).collect();
    /// assert_eq!(l, [["2/5", "3/5", "1"]]);
    /// ```
    #[must_use]
    pub fn levels(&self) -> Vec<Vec<C>> {
        self.levels.iter().map(|r| r.iter().map(C::from_work).collect()).collect()
    }

    /// The array in the textbook's layout: rows 1, 2, …, 2n - 3.
    ///
    /// # Examples
    /// `z^2 - 0.25` has the roots ±1/2 (by hand): stable.
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^2 - 0.25".parse().unwrap();
    /// let j = zplane_stability::jury(&p).unwrap();
    /// let t = j.table();
    /// assert_eq!(t.rows[0].label, "row 1");
    /// assert_eq!(t.rows[0].cells.len(), 3);
    /// ```
    #[must_use]
    pub fn table(&self) -> Table {
        let mut rows = Vec::new();
        let last = self.levels.len() - 1;
        for (j, l) in self.levels.iter().enumerate() {
            let x = letter(j);
            let m = l.len() - 1;
            let ((t0, l0), (tm, lm)) = (
                present::render(&present::indexed(&x, 0)),
                present::render(&present::indexed(&x, m)),
            );
            let note = (format!("{t0} … {tm}"), format!("{l0} \\dots {lm}"));
            let reversed_note = (j < last).then(|| (String::new(), String::new()));
            push_row_pair(&mut rows, j, l.iter().map(Cell::of).collect(), note, reversed_note);
        }
        let mut notes = Vec::new();
        if self.negated {
            notes.push("a_n < 0: the array is that of -P(z)".to_string());
        }
        if self.scaled && C::KIND == Kind::Symbolic {
            notes.push(
                "fraction-free rows: level j >= 3 divided by the first entry of level j - 2 \
                 (each constraint is unchanged wherever the earlier ones hold)"
                    .into(),
            );
        } else if self.scaled {
            notes.push("rows scaled by positive factors (the constraints are unchanged)".into());
        }
        Table { rows, notes }
    }

    /// `{"table": …, "conditions": [{text, detail, holds}], "verdict": …}`.
    ///
    /// # Examples
    /// `z^2 - 0.25` has the roots ±1/2 (by hand): stable.
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^2 - 0.25".parse().unwrap();
    /// let j = zplane_stability::jury(&p).unwrap();
    /// let v = j.to_json();
    /// assert_eq!(v["verdict"], "stable");
    /// assert_eq!(v["outside"], 0);
    /// ```
    #[must_use]
    pub fn to_json(&self) -> serde_json::Value {
        self.test_json(serde_json::json!({ "negated": self.negated }))
    }
}

crate::accessors::table_accessors!(JuryTable, negated);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::q;

    #[test]
    fn determinants_follow_the_textbook() {
        // b_k = a_0 a_k - a_n a_{n-k} for z^3 + 0.7z^2 + 0.5z - 0.3 (a_0 = -0.3, a_3 = 1):
        // b_0 = 0.09 - 1 = -0.91, b_1 = -0.15 - 0.7 = -0.85, b_2 = -0.21 - 0.5 = -0.71.
        let j = jury(&q("z^3 + 0.7z^2 + 0.5z - 0.3")).unwrap();
        let b: Vec<String> = j.levels()[1].iter().map(WorkCoeff::text).collect();
        assert_eq!(b, ["-0.91", "-0.85", "-0.71"]);
        assert_eq!(j.verdict(), &Verdict::Stable);
    }

    #[test]
    fn verdicts_format_no_criterion_until_asked() {
        // Example 4.5.5 at K = 2, z^2 + 0.6z + 0.4, exact and in floats: the
        // verdict is read without the criteria, whose texts are built on the
        // first request. By hand: P(1) = 2, P(-1) = 0.4 - 0.6 + 1 = 0.8,
        // |a_0| = 0.4 < 1 = |a_2|; the float sums (0.4 + 0.6 + 1, 0.4 - 0.6
        // + 1, left to right) print 2 and 0.8 (python3: `repr` of the same
        // sums, the shortest round-trip digits that f64's Display prints).
        let exact = q("z^2 + 0.6z + 0.4");
        let float = exact.map(zplane_poly::coeff::q_to_f64);
        let want = ["P(1) = 2 > 0", "P(-1) = 0.8 > 0", "|0.4| < |1|"];
        let e = jury(&exact).unwrap();
        assert!(e.criteria.get().is_none());
        assert_eq!(e.verdict(), &Verdict::Stable);
        assert_eq!(e.criteria().iter().map(Criterion::detail).collect::<Vec<_>>(), want);
        let f = jury(&float).unwrap();
        assert!(f.criteria.get().is_none());
        assert_eq!(f.verdict(), &Verdict::Stable);
        // A copy made before the first request builds the same criteria.
        let copy = f.clone();
        assert_eq!(f.criteria().iter().map(Criterion::detail).collect::<Vec<_>>(), want);
        assert_eq!(copy.criteria(), f.criteria());
        // Symbolic verdicts read the criteria, so they are built with the table.
        let s = zplane_sym::parse_poly_sym("z^2 + (K - 1.4)z + 0.4", &["K"]).unwrap();
        let t = jury(&s).unwrap();
        assert!(t.criteria.get().is_some());
        assert_eq!(t.verdict(), &Verdict::Conditional);
    }

    #[test]
    fn counts_match_known_roots() {
        assert_eq!(
            count_exact(&q("(z-2)(z-3)(z+0.5)")).unwrap(),
            Count { outside: 2, on_boundary: 0 }
        );
        assert_eq!(count_exact(&q("(z-1)(z+0.5)")).unwrap(), Count { outside: 0, on_boundary: 1 });
        assert_eq!(count_exact(&q("z^2 + z - 1")).unwrap(), Count { outside: 1, on_boundary: 0 });
    }

    #[test]
    fn integer_polynomial_levels_equal_the_generic_ones() {
        use zplane_sym::{RatFn, parse_poly_sym};
        // Both level kinds (textbook, fraction-free) and the magnitude
        // comparisons, against the generic rational-function recursion.
        for src in [
            "(z - 0.5)(z + 0.4)(z - 0.3)(z + 0.2)(z - 0.1)(z - 1) + K z (z + 0.5)(z - 0.25)",
            "z^5 + (K - 1/3)z^4 + 0.2z^3 - K^2 z^2 + (2 - K)z + 0.1K",
            "3z^4 + K z^3 - 0.5z + K/7",
        ] {
            let p = parse_poly_sym(src, &["K"]).unwrap();
            let asc: Vec<RatFn> = p.coeffs().to_vec();
            let n = asc.len() - 1;
            for force in [false, true] {
                let (levels, scaled, squares) = symbolic_levels(&asc, n - 1, force).unwrap();
                let generic = jury_levels(asc.clone(), n - 1, scaled).unwrap();
                assert_eq!(levels, generic, "{src} scaled {scaled}");
                let ends = jury_ends(&asc, n, None);
                let direct = jury_criteria(&ends, &generic, n, None);
                let fast = jury_criteria(&ends, &levels, n, Some(&squares));
                let e =
                    |c: &[Criterion<RatFn>]| c.iter().map(|c| c.expr().clone()).collect::<Vec<_>>();
                assert_eq!(e(&fast), e(&direct), "{src}");
            }
        }
    }
}

#[cfg(test)]
mod limit_work_tests {
    use super::*;

    #[test]
    fn the_limit_method_stops_at_its_work_limit() {
        // The limit method's series recursion at degree 40 (the bench's
        // rule, moduli at most 7/9): its coefficients grow with every level
        // (degree 20 with 4 terms took 6 s unbounded), so the work limit
        // stops it with exit-2 error naming the limit.
        let roots: Vec<Q> = (0..40i64)
            .map(|k| {
                let s = if k % 2 == 0 { 1 } else { -1 };
                Q::new((s * (k % 7 + 1)).into(), (k % 5 + 9).into())
            })
            .collect();
        let p = Poly::from_roots(&roots);
        let start = std::time::Instant::now();
        let e = crate::verdict::limit_count(&p, "jury", count_eps).unwrap_err();
        let took = start.elapsed();
        eprintln!("limit method stopped after {took:?}");
        assert!(matches!(e, StabilityError::WorkLimit { test: "jury", .. }), "{e}");
        assert!(e.to_string().contains("work limit of 10^8 word products"), "{e}");
        assert!(took < std::time::Duration::from_secs(60), "{took:?}");
        // A small case still completes: (z - 1/2)(z + 1/3), both inside.
        let p: Poly<Q> = "(z - 0.5)(z + 1/3)".parse().unwrap();
        let c = crate::verdict::limit_count(&p, "jury", count_eps).unwrap();
        assert_eq!(c, Count { outside: 0, on_boundary: 0 });
    }
}
