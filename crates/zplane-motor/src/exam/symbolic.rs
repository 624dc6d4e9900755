//! The analytic forms: the loops of [`loops`](super::loops) over symbolic
//! rational functions in `A_1, B_1, K` (and `Â_1, B̂_1` for the model of
//! problem 6), written as `gain · (monic numerator)/(monic
//! denominator)`.

use zplane_poly::expr::{Accent, Expr, NumFormat};
use zplane_poly::{Coeff, Poly};
use zplane_sym::RatFn;
use zplane_tf::{Tf, TfError, Z};

use super::loops::{LoopSet, loop_set};

/// `B/(z - A)` over symbols.
fn first_order(a: &str, b: &str, dom: &Z) -> Tf<Z, RatFn> {
    Tf::new(
        Poly::constant(RatFn::symbol(b)),
        Poly::from_ascending(vec![-RatFn::symbol(a), RatFn::one_value()]),
        dom.clone(),
    )
}

/// The loops in symbols: the plant `B_1/(z - A_1)`, the model the same
/// (`nominal`) or `B̂_1/(z - Â_1)`.
pub(crate) fn symbolic_loops(dom: &Z, nominal: bool) -> Result<LoopSet<RatFn>, TfError> {
    crate::runs::record("exam loops (symbolic)");
    let plant = first_order("A_1", "B_1", dom);
    let model = if nominal { plant.clone() } else { first_order("Ah_1", "Bh_1", dom) };
    loop_set(&plant, &model, RatFn::symbol("K"))
}

/// Restores the hats that symbol names cannot carry: `Ah_1` is `Â_1`.
fn hats(e: Expr) -> Expr {
    e.map_symbols(&mut |s| match s {
        "Ah_1" => Some(Expr::accent(Accent::Hat, Expr::symbol("A_1"))),
        "Bh_1" => Some(Expr::accent(Accent::Hat, Expr::symbol("B_1"))),
        _ => None,
    })
}

/// A symbolic z-domain function as a tree: `gain · (monic num)/(monic den)`
/// or `num/(monic den)`, whichever is shorter in LaTeX.
pub(crate) fn tf_expr(g: &Tf<Z, RatFn>) -> Expr {
    if g.is_zero() {
        return Expr::int(0);
    }
    let f = NumFormat::default();
    let den = g.den().to_expr();
    let plain = Expr::frac(g.num().to_expr(), den.clone());
    let lead = g.num().coeff(g.num().degree().unwrap_or(0));
    let monic = Expr::frac(g.num().map(|c| c.clone() / lead.clone()).to_expr(), den);
    let pulled = if lead.is_one() {
        monic
    } else if monic.is_one() {
        lead.to_expr()
    } else {
        Expr::Dot(vec![lead.to_expr(), monic])
    };
    hats(if pulled.latex(&f).len() <= plain.latex(&f).len() { pulled } else { plain })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn controllers_print_as_the_exam_writes_them() {
        let dom = Z::new(0.0002);
        let s = symbolic_loops(&dom, true).unwrap();
        let tex = |g| tf_expr(g).latex(&NumFormat::default());
        assert_eq!(tex(&s.c_pi), "\\frac{K}{B_{1}} \\cdot \\frac{z - A_{1}}{z - 1}");
        assert_eq!(tex(&s.c_db), "\\frac{1}{B_{1}} \\cdot \\frac{z - A_{1}}{z - 1}");
        assert_eq!(tex(&s.cff), "\\frac{1}{B_{1}} \\cdot \\frac{z - A_{1}}{z}");
        assert_eq!(tex(&s.track_db), "\\frac{1}{z}");
        let h = symbolic_loops(&dom, false).unwrap();
        assert!(tex(&h.c_db).contains("\\hat{A}_{1}"));
    }
}
