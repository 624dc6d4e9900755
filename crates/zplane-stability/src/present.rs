//! The math of the tables' labels and criteria as presentation trees
//! ([`zplane_poly::expr::Expr`]): each part is built once, and its plain
//! text and LaTeX are both rendered from that tree, so the two spellings
//! cannot drift apart. Prose words around the math (`first element of
//! row`) stay prose.

use zplane_poly::expr::{Expr, Fence, NumFormat, Rel};

use crate::coeff::WorkCoeff;

/// The plain text and the LaTeX of `e`, under the default number format
/// (the tables' values enter as [`value`], already spelled).
pub(crate) fn render(e: &Expr) -> (String, String) {
    let f = NumFormat::default();
    (e.text(&f), e.latex(&f))
}

/// The plain text of `e`.
pub(crate) fn text(e: &Expr) -> String {
    e.text(&NumFormat::default())
}

/// A table value as a node, spelled as the tables spell it
/// ([`WorkCoeff::text`], [`WorkCoeff::latex`]); parenthesised as a factor
/// when it is a sum or a fraction.
pub(crate) fn value<W: WorkCoeff>(w: &W) -> Expr {
    Expr::Verbatim { text: w.text(), latex: w.latex(), atomic: !w.needs_parens() }
}

fn index(i: usize) -> Expr {
    Expr::int(i64::try_from(i).unwrap_or(i64::MAX))
}

/// A name as the base of a script: a plain letter as a symbol; a name with
/// digits (`l27`, the Jury levels past `z`) kept as written, since a
/// symbol's trailing digits are already a subscript.
fn base(x: &str) -> Expr {
    if x.chars().all(char::is_alphabetic) {
        Expr::symbol(x)
    } else {
        Expr::Verbatim { text: x.to_string(), latex: x.to_string(), atomic: true }
    }
}

/// A Routh row label `v^pw` (`s^0` too: the table names every row by its
/// power).
pub(crate) fn row_power(v: &str, pw: usize) -> Expr {
    Expr::script(Expr::symbol(v), None, Some(index(pw)))
}

/// `x_i`, an entry of a Jury level or Raible row.
pub(crate) fn indexed(x: &str, i: usize) -> Expr {
    Expr::script(base(x), Some(index(i)), None)
}

/// `a_0^(k)`, the first entry of Raible's row `k`.
pub(crate) fn raible_first(k: usize) -> Expr {
    Expr::script(base("a"), Some(index(0)), Some(Expr::fenced(Fence::Paren, index(k))))
}

/// `|e|`.
pub(crate) fn abs(e: Expr) -> Expr {
    Expr::fenced(Fence::Bars, e)
}

/// `P(x)`, the tested polynomial at an integer point.
pub(crate) fn p_at(x: i64) -> Expr {
    Expr::apply("P", vec![Expr::int(x)])
}

/// `lhs rel 0`.
pub(crate) fn vs_zero(lhs: Expr, rel: Rel) -> Expr {
    Expr::relation(lhs, rel, Expr::int(0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use zplane_poly::Q;

    // Expected spellings are the textbook's (Example 4.5.3's Routh rows
    // s^3 … s^0, Jury's |a_0| < |a_n|, Raible's a_0^(k) > 0), written by hand.
    #[test]
    fn labels_and_criteria_render_alike_in_text_and_latex() {
        assert_eq!(render(&row_power("s", 3)), ("s^3".into(), "s^{3}".into()));
        assert_eq!(render(&row_power("w", 0)), ("w^0".into(), "w^{0}".into()));
        assert_eq!(render(&row_power("s", 12)), ("s^12".into(), "s^{12}".into()));
        let jury = Expr::relation(abs(indexed("a", 0)), Rel::Lt, abs(indexed("a", 12)));
        assert_eq!(render(&jury), ("|a_0| < |a_12|".into(), "|a_{0}| < |a_{12}|".into()));
        assert_eq!(render(&indexed("l27", 3)), ("l27_3".into(), "l27_{3}".into()));
        let raible = vs_zero(raible_first(2), Rel::Gt);
        assert_eq!(render(&raible), ("a_0^(2) > 0".into(), "a_{0}^{(2)} > 0".into()));
        assert_eq!(render(&vs_zero(p_at(-1), Rel::Lt)), ("P(-1) < 0".into(), "P(-1) < 0".into()));
        let alpha = Expr::equation(Expr::symbol("α_3"), Expr::int(-1));
        assert_eq!(render(&alpha), ("α_3 = -1".into(), "\\alpha_{3} = -1".into()));
    }

    // (2.8 - K) · K > 0 is the textbook's form of a product of two first
    // elements; -7/3 is Q's fraction (spelled by its own LaTeX).
    #[test]
    fn values_keep_their_spelling_and_fence_as_factors() {
        let q = Q::new((-7).into(), 3.into());
        assert_eq!(render(&value(&q)), ("-7/3".into(), "-\\frac{7}{3}".into()));
        let sum = Expr::Verbatim { text: "2.8 - K".into(), latex: "2.8 - K".into(), atomic: false };
        let dot = vs_zero(Expr::Dot(vec![sum, Expr::symbol("K")]), Rel::Gt);
        assert_eq!(render(&dot), ("(2.8 - K) · K > 0".into(), "(2.8 - K) \\cdot K > 0".into()));
    }
}
