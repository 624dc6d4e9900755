//! `Display` and LaTeX for [`MPoly`] and [`RatFn`], rendered from the
//! presentation tree of [`zplane_poly::expr`] (this module chooses the
//! tree: term order and scaling; the tree's renderers write it).
//!
//! Plain text follows the conventional mathematical order: terms in the
//! canonical term order (highest total degree first), a number directly
//! before a one-letter symbol (`6.32K - 1`) and a space before a longer name
//! or between symbols (`2 J_m`, `K_T T^2`), `- 3K` rather than `+ -3K`, and
//! fractions as `num / den` with parentheses only where the expression
//! language needs them (`K_T T^2 / (2 J_m)`). The plain form parses back to
//! the same value with [`parse_ratfn`](crate::parse_ratfn).
//!
//! Which scaling of `num / den` is printed: a polynomial (constant
//! denominator) prints with decimal coefficients when they are finite
//! decimals (`6.32K - 1`) and as `(158K - 25)/25`-style integer form
//! otherwise (`(K + 1)/3`); a fraction with a denominator of several terms
//! prints with a monic denominator when that gives finite decimals throughout
//! and fewer digits (`0.368 / (K - 0.5)` rather than `92 / (250K - 125)`),
//! else in the integer normal form (`-K / (2K + 1)`).
//!
//! LaTeX uses `\frac{..}{..}`, `^{..}` and the symbol forms of
//! [`Symbol::latex`](crate::Symbol::latex) (`K_{T}`).

use std::fmt;

use num_traits::One;
use zplane_poly::coeff::q_to_decimal;
use zplane_poly::expr::{Digits, Expr, NumFormat};

use crate::mpoly::{MPoly, Monomial};
use crate::ratfn::RatFn;
use crate::symbol::Symbol;

/// A symbol as a tree: a name, or an atom as the call it stands for.
pub(crate) fn symbol_expr(s: Symbol) -> Expr {
    match s.atom_def() {
        Some(a) => Expr::call(a.func.name(), ratfn_expr(&a.arg)),
        None => Expr::symbol(s.name()),
    }
}

fn mono_expr(m: &Monomial) -> Vec<Expr> {
    m.factors().iter().map(|(s, e)| Expr::pow(symbol_expr(*s), i64::from(*e))).collect()
}

/// A polynomial as a sum of terms `c K^i T^j` in the canonical term order.
pub(crate) fn mpoly_expr(p: &MPoly) -> Expr {
    let terms = p
        .terms()
        .iter()
        .map(|(m, c)| {
            let mut f = vec![Expr::exact(c.clone())];
            f.extend(mono_expr(m));
            Expr::product(f)
        })
        .collect();
    Expr::sum(terms)
}

/// The number format of a formatter's precision (decimal places).
fn format_of(prec: Option<usize>) -> NumFormat {
    NumFormat::with_digits(prec.map(Digits::Decimals))
}

/// Writes a polynomial.
fn poly_string(p: &MPoly, latex: bool, prec: Option<usize>) -> String {
    let e = mpoly_expr(p);
    if latex { e.latex(&format_of(prec)) } else { e.text(&format_of(prec)) }
}

fn all_decimal(p: &MPoly) -> bool {
    p.terms().iter().all(|t| q_to_decimal(&t.1).is_some())
}

/// The scaling of `num / den` to print (see the module docs).
fn display_parts(r: &RatFn) -> (MPoly, MPoly) {
    let (num, den) = (r.num(), r.den());
    if den.len() > 1 {
        let l = den.leading_coeff();
        if !l.is_one() {
            let inv = l.recip();
            let (n2, d2) = (num.scale(&inv), den.scale(&inv));
            let digits = |n: &MPoly, d: &MPoly| {
                let s = poly_string(n, false, None) + &poly_string(d, false, None);
                s.chars().filter(char::is_ascii_digit).count()
            };
            if all_decimal(&n2) && all_decimal(&d2) && digits(&n2, &d2) < digits(num, den) {
                return (n2, d2);
            }
        }
    }
    (num.clone(), den.clone())
}

/// Whether the plain form of `r` is one product of a number and symbols that
/// may be written directly before a power of the variable (see
/// `needs_parens` of the coefficient traits): a single term with a constant
/// denominator, printed with decimal coefficients, not ending in a name of
/// several characters to the first power (`K_Tz` would read as one name).
pub(crate) fn is_plain_product(r: &RatFn) -> bool {
    let Some(d) = r.den().as_constant() else {
        return false;
    };
    let [(m, c)] = r.num().terms() else {
        return false;
    };
    if q_to_decimal(&(c / d)).is_none() {
        return false;
    }
    match m.factors().last() {
        Some((s, 1)) => s.is_atom() || s.name().chars().count() == 1,
        _ => true,
    }
}

/// A rational function as a tree, in the scaling of the module docs: a
/// polynomial with decimal coefficients, `(K + 1)/3`, or `num / den`.
pub(crate) fn ratfn_expr(r: &RatFn) -> Expr {
    ratfn_expr_prec(r, None)
}

fn ratfn_expr_prec(r: &RatFn, prec: Option<usize>) -> Expr {
    if let Some(d) = r.den().as_constant() {
        let p = r.num().scale(&d.recip());
        if prec.is_some() || all_decimal(&p) {
            return mpoly_expr(&p);
        }
        if let Some(c) = r.num().as_constant() {
            return Expr::exact(c / d);
        }
        // A fraction with a constant denominator: `(K + 1)/3`, `\frac{K + 1}{3}`.
        return Expr::frac(mpoly_expr(r.num()), Expr::exact(d));
    }
    let (n, d) = display_parts(r);
    Expr::frac(mpoly_expr(&n), mpoly_expr(&d))
}

pub(crate) fn ratfn_string(r: &RatFn, latex: bool, prec: Option<usize>) -> String {
    let e = ratfn_expr_prec(r, prec);
    if latex { e.latex(&format_of(prec)) } else { e.text_spaced(&format_of(prec)) }
}

pub(crate) fn fmt_ratfn(r: &RatFn, f: &mut fmt::Formatter<'_>, latex: bool) -> fmt::Result {
    f.write_str(&ratfn_string(r, latex, f.precision()))
}

impl fmt::Display for MPoly {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&poly_string(self, false, f.precision()))
    }
}

impl fmt::Debug for MPoly {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "MPoly({self})")
    }
}

impl MPoly {
    /// The LaTeX form (`K_{T} T^{2} + 1`).
    #[must_use]
    pub fn to_latex(&self) -> String {
        poly_string(self, true, None)
    }
}
