//! What Jury's and Raible's tests share: both run the Schur–Cohn recursion
//! (Jury's rows are Raible's up to sign and scale, see [`crate::jury`]), so
//! both normalise the leading sign the same way (Remark 4.5.1), read the
//! root count from the same signs of Raible's first elements `a_0^{(i)}`
//! (the counting theorem, [`crate::raible`]) and choose their verdict by the
//! same rule for each coefficient kind. Each test supplies only its own
//! recursion (the signs) and its own wording.

use zplane_poly::{Poly, Q};

use crate::coeff::{Decision, Kind, StabCoeff, WorkCoeff};
use crate::eps::Eps;
use crate::error::StabilityError;
use crate::table::{Cell, Row};
use crate::verdict::{Count, CountFn, Criterion, Verdict, exact_verdict, singular_count, to_exact};

/// The signs of `a_0^{(n)}, …, a_0^{(0)}` from a Schur–Cohn recursion, or the
/// level at which a first element is zero or undecidable, with its decision.
pub(crate) type Signs = Result<Vec<Decision>, (usize, Decision)>;

/// A test's count over series in `ε` (Jury's limit method).
pub(crate) type EpsCountFn = fn(Vec<Eps>) -> Result<Option<usize>, StabilityError>;

/// Remark 4.5.1: a negative leading coefficient `row[lead]` is handled by
/// testing `-P` (the same roots); returns whether the row was negated.
///
/// # Errors
/// [`StabilityError::LeadingSignUnknown`] when its sign depends on the parameters.
pub(crate) fn make_leading_positive<W: WorkCoeff>(
    row: &mut [W],
    lead: usize,
) -> Result<bool, StabilityError> {
    match row[lead].decide() {
        Decision::Negative => {
            for a in row.iter_mut() {
                *a = -std::mem::replace(a, W::zero());
            }
            Ok(true)
        }
        Decision::DependsOnParameters => Err(StabilityError::LeadingSignUnknown),
        _ => Ok(false),
    }
}

/// The counting theorem: the roots outside are the `a_0^{(i)}`, `i < n`,
/// whose sign differs from `a_0^{(n)}`'s.
pub(crate) fn outside_from_signs(signs: &[Decision]) -> usize {
    signs.iter().skip(1).filter(|s| **s != signs[0]).count()
}

/// The exact count of `p` from its table's signs; a singular table
/// (a zero first element) goes to [`singular_count`] with the test's own
/// `count` and `count_eps`.
pub(crate) fn exact_count(
    p: &Poly<Q>,
    signs: Signs,
    test: &'static str,
    count: CountFn,
    count_eps: EpsCountFn,
) -> Result<Count, StabilityError> {
    match signs {
        Ok(s) => Ok(Count { outside: outside_from_signs(&s), on_boundary: 0 }),
        Err(_) => singular_count(p, test, count, count_eps),
    }
}

/// The count over series in `ε`: `Ok(None)` when the series' precision ran
/// out (a first element zero to the known terms), an error naming the level
/// (`vanished(level)`) when a first element vanishes identically.
pub(crate) fn eps_count(
    signs: Signs,
    test: &'static str,
    vanished: impl FnOnce(usize) -> String,
) -> Result<Option<usize>, StabilityError> {
    match signs {
        Ok(s) => Ok(Some(outside_from_signs(&s))),
        Err((_, Decision::WithinRounding)) => Ok(None),
        Err((level, _)) => Err(StabilityError::Unresolved { test, what: vanished(level) }),
    }
}

/// Row `2j + 1` of the array in the textbook's layout (`row 1`, `row 3`, …)
/// with `note` (text, LaTeX), then, when `reversed_note` is given, row `2j + 2`:
/// the same entries reversed, with that note.
pub(crate) fn push_row_pair(
    rows: &mut Vec<Row>,
    j: usize,
    cells: Vec<Cell>,
    note: (String, String),
    reversed_note: Option<(String, String)>,
) {
    let numbered = |k: usize, cells: Vec<Cell>, (note, note_latex): (String, String)| Row {
        label: format!("row {k}"),
        label_latex: format!("\\text{{row }} {k}"),
        cells,
        note,
        note_latex,
    };
    let reversed = reversed_note.map(|n| (cells.iter().rev().cloned().collect(), n));
    rows.push(numbered(2 * j + 1, cells, note));
    if let Some((cells, n)) = reversed {
        rows.push(numbered(2 * j + 2, cells, n));
    }
}

/// The verdict of a table of kind `C`: for exact input the count the integer
/// table already read (`fast_outside`) or [`exact_verdict`] by the test's
/// `count`; for floats the certified signs (`float_signs`, computed only
/// then), [`Verdict::TooCloseToCall`] naming `criterion(level)` where
/// rounding cannot settle one, and the exact verdict of the floats' binary
/// rationals where a first element is exactly zero; for symbolic input the
/// criteria ([`crate::symbolic::symbolic_verdict`]), built by `criteria`
/// only then (the other kinds' verdicts read no criterion, so their texts
/// are not formatted).
pub(crate) fn table_verdict<'c, C: StabCoeff>(
    p: &Poly<C>,
    fast_outside: Option<usize>,
    criteria: impl FnOnce() -> &'c [Criterion<C::Work>],
    test: &'static str,
    count: CountFn,
    float_signs: impl FnOnce() -> Signs,
    criterion: impl FnOnce(usize) -> String,
) -> Result<Verdict, StabilityError> {
    Ok(match (C::KIND, fast_outside) {
        // A regular table: the counting theorem, no root on the circle.
        (Kind::Exact, Some(outside)) => {
            Verdict::from_count(Count { outside, on_boundary: 0 }, false)
        }
        (Kind::Exact, None) => exact_verdict(&to_exact(p)?, count)?,
        (Kind::Float, _) => match float_signs() {
            Ok(s) => Verdict::from_count(
                Count { outside: outside_from_signs(&s), on_boundary: 0 },
                false,
            ),
            Err((level, Decision::WithinRounding)) => {
                Verdict::TooCloseToCall { test, criterion: criterion(level) }
            }
            // An exactly zero first element: the floats are exact binary
            // rationals, so decide them exactly.
            Err(_) => exact_verdict(&to_exact(p)?, count)?,
        },
        (Kind::Symbolic, _) => crate::symbolic::symbolic_verdict(criteria()),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::q;
    use crate::{jury, raible};

    #[test]
    fn the_leading_sign_is_made_positive_once() {
        // -z^2 + 0.5 becomes z^2 - 0.5 (Remark 4.5.1); z^2 - 0.5 is kept.
        let mut row: Vec<Q> = q("-z^2 + 0.5").coeffs().to_vec();
        assert_eq!(make_leading_positive(&mut row, 2), Ok(true));
        assert_eq!(Poly::from_ascending(row), q("z^2 - 0.5"));
        let mut row: Vec<Q> = q("z^2 - 0.5").coeffs().to_vec();
        assert_eq!(make_leading_positive(&mut row, 2), Ok(false));
        assert_eq!(Poly::from_ascending(row), q("z^2 - 0.5"));
    }

    #[test]
    fn the_count_is_the_number_of_sign_changes_from_the_first() {
        use Decision::{Negative as N, Positive as P};
        assert_eq!(outside_from_signs(&[P, P, N, P, N]), 2);
        assert_eq!(outside_from_signs(&[N, N, P]), 1);
    }

    #[test]
    fn float_tables_name_the_criterion_rounding_cannot_settle() {
        // z^2 - 1 has its roots ±1 on the circle: Jury's |a_0| < |a_2| and
        // Raible's a_0^(1) (= 1 - 1) are zero, within rounding in floats.
        let p = Poly::from_ascending(vec![-1.0, 0.0, 1.0]);
        let close = |test: &'static str, c: &str| Verdict::TooCloseToCall {
            test,
            criterion: c.to_string(),
        };
        assert_eq!(jury(&p).unwrap().verdict(), &close("jury", "|a_0| < |a_n|"));
        assert_eq!(raible(&p).unwrap().verdict(), &close("raible", "a_0^(1) > 0"));
        // Problem 5(d): exactly a_0^(1) = 0 (golden `002.4.9.P5d`), Jury's level
        // 4 (`d`) in its numbering; in floats both tests say so.
        let p5d = q("z^5 + 11.4z^4 + 14.65z^3 + 6.612z^2 + 1.126z + 0.06")
            .map(zplane_poly::coeff::q_to_f64);
        assert_eq!(jury(&p5d).unwrap().verdict(), &close("jury", "|d_0| > |d_last|"));
        assert_eq!(raible(&p5d).unwrap().verdict(), &close("raible", "a_0^(1) > 0"));
    }
}
