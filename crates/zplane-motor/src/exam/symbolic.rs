//! The analytic forms: the loops of [`loops`](super::loops) over symbolic
//! rational functions in `A_1, B_1, K` (and `Â_1, B̂_1` for the model of
//! problem 6), printed in LaTeX as `gain · (monic numerator)/(monic
//! denominator)`.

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

/// Restores the hats that symbol names cannot carry.
fn hats(s: String) -> String {
    s.replace("\\mathrm{Ah}_{1}", "\\hat{A}_{1}").replace("\\mathrm{Bh}_{1}", "\\hat{B}_{1}")
}

/// Whether a LaTeX string is a sum at its top level (needs parentheses as a factor).
fn is_sum(s: &str) -> bool {
    let mut depth = 0i32;
    for (i, c) in s.char_indices() {
        match c {
            '{' | '(' => depth += 1,
            '}' | ')' => depth -= 1,
            '+' | '-' if depth == 0 && i > 0 => return true,
            _ => {}
        }
    }
    false
}

fn power(k: usize) -> String {
    match k {
        0 => String::new(),
        1 => "z".to_string(),
        k => format!("z^{{{k}}}"),
    }
}

/// A polynomial in `z` with symbolic coefficients, highest power first.
fn poly_latex(p: &Poly<RatFn>) -> String {
    let mut out = String::new();
    let n = p.degree().unwrap_or(0);
    for k in (0..=n).rev() {
        let c = p.coeff(k);
        if c.is_zero() {
            continue;
        }
        let (neg, mag) = {
            let s = c.to_latex();
            match s.strip_prefix('-') {
                Some(rest) if !is_sum(rest) => (true, rest.to_string()),
                _ => (false, s),
            }
        };
        let body = if k > 0 && mag == "1" {
            power(k)
        } else if is_sum(&mag) {
            format!("\\left({mag}\\right) {}", power(k))
        } else if k > 0 {
            format!("{mag} {}", power(k))
        } else {
            mag
        };
        let body = body.trim_end().to_string();
        if out.is_empty() {
            out = if neg { format!("-{body}") } else { body };
        } else {
            out.push_str(if neg { " - " } else { " + " });
            out.push_str(&body);
        }
    }
    if out.is_empty() { "0".to_string() } else { out }
}

/// A symbolic z-domain function in LaTeX: `gain · \frac{monic num}{monic den}`
/// or `\frac{num}{monic den}`, whichever is shorter.
pub(crate) fn tf_latex(g: &Tf<Z, RatFn>) -> String {
    if g.is_zero() {
        return "0".to_string();
    }
    let d = poly_latex(g.den());
    let frac = |n: String| if d == "1" { n } else { format!("\\frac{{{n}}}{{{d}}}") };
    let plain = frac(poly_latex(g.num()));
    let lead = g.num().coeff(g.num().degree().unwrap_or(0));
    let monic = frac(poly_latex(&g.num().map(|c| c.clone() / lead.clone())));
    let gain = lead.to_latex();
    let pulled = if lead.is_one() {
        monic
    } else if monic == "1" {
        gain
    } else if is_sum(&gain) {
        format!("\\left({gain}\\right) \\cdot {monic}")
    } else {
        format!("{gain} \\cdot {monic}")
    };
    hats(if pulled.len() <= plain.len() { pulled } else { plain })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn controllers_print_as_the_exam_writes_them() {
        let dom = Z::new(0.0002);
        let s = symbolic_loops(&dom, true).unwrap();
        assert_eq!(tf_latex(&s.c_pi), "\\frac{K}{B_{1}} \\cdot \\frac{z - A_{1}}{z - 1}");
        assert_eq!(tf_latex(&s.c_db), "\\frac{1}{B_{1}} \\cdot \\frac{z - A_{1}}{z - 1}");
        assert_eq!(tf_latex(&s.cff), "\\frac{1}{B_{1}} \\cdot \\frac{z - A_{1}}{z}");
        assert_eq!(tf_latex(&s.track_db), "\\frac{1}{z}");
        let h = symbolic_loops(&dom, false).unwrap();
        assert!(tf_latex(&h.c_db).contains("\\hat{A}_{1}"));
    }
}
