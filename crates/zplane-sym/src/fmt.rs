//! `Display` and LaTeX for [`MPoly`] and [`RatFn`], rendered from the
//! presentation tree of [`zplane_poly::expr`] (this module chooses the
//! tree: term order and scaling; the tree's renderers write it).
//!
//! Plain text follows the conventional mathematical order: terms in the
//! canonical term order (highest total degree first), except that a sum
//! leads with a positive term when it has one, as the textbook prints the
//! entries of its tables (`2.736 - 6.32K`, Example 4.5.4; `6.32K - 1` as it
//! is; see [`Expr::free_sum`]), a number directly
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
//! An exponential that divides every term of the denominator moves to the
//! numerator with its argument negated: `T / exp(-T a)` prints as
//! `T exp(T a)`, `(exp(-T a) - 1) / exp(-T a)` as `1 - exp(T a)` (each
//! numerator term `exp(x)^e` over `exp(x)^n` becomes `exp(x)^(e-n)` or
//! `exp(-x)^(n-e)`). The value is the same (`exp(x) exp(-x) = 1`); only the
//! printed form changes, and it parses back to the same value (the parser
//! writes `exp(T a)` beside `exp(-T a)` as `1 / exp(-T a)` again). Atom
//! names, which identify atoms, keep the unlifted form.
//!
//! LaTeX uses `\frac{..}{..}`, `^{..}` and the symbol forms of
//! [`Symbol::latex`](crate::Symbol::latex) (`K_{T}`).

use std::fmt;

use num_traits::One;
use zplane_poly::coeff::q_to_decimal;
use zplane_poly::expr::{Digits, Expr, NumFormat};

use crate::mpoly::{MPoly, Monomial};
use crate::ratfn::RatFn;
use crate::symbol::{AtomFn, Symbol};

/// A symbol as a tree: a name, or an atom as the call it stands for.
pub(crate) fn symbol_expr(s: Symbol) -> Expr {
    symbol_expr_with(s, true)
}

/// [`symbol_expr`]; `lift` as in [`ratfn_parts_expr`], for the arguments
/// of atoms.
fn symbol_expr_with(s: Symbol, lift: bool) -> Expr {
    match s.atom_def() {
        Some(a) => Expr::call(a.func.name(), ratfn_parts_expr(&a.arg, None, lift)),
        None => Expr::symbol(s.name()),
    }
}

fn mono_expr(m: &Monomial, lift: bool) -> Vec<Expr> {
    m.factors().iter().map(|(s, e)| Expr::pow(symbol_expr_with(*s, lift), i64::from(*e))).collect()
}

/// A polynomial as a sum of terms `c K^i T^j` in the canonical term order,
/// printed with a positive term first ([`Expr::free_sum`]: `2.736 - 6.32K`).
pub(crate) fn mpoly_expr(p: &MPoly) -> Expr {
    mpoly_expr_with(p, true)
}

fn mpoly_expr_with(p: &MPoly, lift: bool) -> Expr {
    let terms = p
        .terms()
        .iter()
        .map(|(m, c)| {
            let mut f = vec![Expr::exact(c.clone())];
            f.extend(mono_expr(m, lift));
            Expr::product(f)
        })
        .collect();
    // The printed form leads with a positive term, as the textbook writes a
    // polynomial in parameters; the names of atoms keep the canonical order.
    if lift { Expr::free_sum(terms) } else { Expr::sum(terms) }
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

/// The numerator and denominator to print: the exponentials that divide
/// every term of the denominator moved to the numerator (see the module
/// docs). `None` when there is nothing to move.
fn lift_exponentials(num: &MPoly, den: &MPoly) -> Option<(MPoly, MPoly)> {
    let mut lifted: Option<(MPoly, MPoly)> = None;
    for s in den.symbols() {
        let Some(a) = s.atom_def().filter(|a| a.func == AtomFn::Exp) else {
            continue;
        };
        let (n, d) = lifted.as_ref().map_or((num, den), |(n, d)| (n, d));
        let k = d.terms().iter().map(|(m, _)| m.exponent(s)).min().unwrap_or(0);
        if k == 0 {
            continue;
        }
        let inv = Symbol::atom(AtomFn::Exp, -a.arg.clone());
        let d2 = MPoly::from_terms(d.terms().iter().map(|(m, c)| {
            let (rest, e) = m.remove(s);
            (rest.mul(&Monomial::power(s, e - k)), c.clone())
        }));
        let n2 = MPoly::from_terms(n.terms().iter().map(|(m, c)| {
            let (rest, e) = m.remove(s);
            let f = if e >= k { Monomial::power(s, e - k) } else { Monomial::power(inv, k - e) };
            (rest.mul(&f), c.clone())
        }));
        lifted = Some((n2, d2));
    }
    lifted
}

/// The scaling of `num / den` to print (see the module docs).
fn display_parts(num: &MPoly, den: &MPoly) -> (MPoly, MPoly) {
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
    let lifted = lift_exponentials(r.num(), r.den());
    let (num, den) = lifted.as_ref().map_or((r.num(), r.den()), |(n, d)| (n, d));
    let Some(d) = den.as_constant() else {
        return false;
    };
    let [(m, c)] = num.terms() else {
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
    ratfn_parts_expr(r, prec, true)
}

/// The tree of `r`; `lift` moves the exponentials of the denominator up
/// (the printed form), without it the normal form is printed as it is
/// (the names of atoms, which must tell different normal forms apart).
fn ratfn_parts_expr(r: &RatFn, prec: Option<usize>, lift: bool) -> Expr {
    let lifted = if lift { lift_exponentials(r.num(), r.den()) } else { None };
    let (num, den) = lifted.as_ref().map_or((r.num(), r.den()), |(n, d)| (n, d));
    if let Some(d) = den.as_constant() {
        let p = num.scale(&d.recip());
        if prec.is_some() || all_decimal(&p) {
            return mpoly_expr_with(&p, lift);
        }
        if let Some(c) = num.as_constant() {
            return Expr::exact(c / d);
        }
        // A fraction with a constant denominator: `(K + 1)/3`, `\frac{K + 1}{3}`.
        return Expr::frac(mpoly_expr_with(num, lift), Expr::exact(d));
    }
    let (n, d) = display_parts(num, den);
    Expr::frac(mpoly_expr_with(&n, lift), mpoly_expr_with(&d, lift))
}

pub(crate) fn ratfn_string(r: &RatFn, latex: bool, prec: Option<usize>) -> String {
    let e = ratfn_expr_prec(r, prec);
    if latex { e.latex(&format_of(prec)) } else { e.text_spaced(&format_of(prec)) }
}

/// The plain text of the normal form as it is, exponentials of the
/// denominator left there: the name of an atom of argument `r`, one name per
/// normal form.
pub(crate) fn ratfn_key(r: &RatFn) -> String {
    ratfn_parts_expr(r, None, false).text_spaced(&format_of(None))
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
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::MPoly;
    /// let p = &(&MPoly::symbol("K_T") * &MPoly::symbol("T").pow(2)) + &MPoly::one();
    /// assert_eq!(p.to_latex(), "K_{T} T^{2} + 1");
    /// ```
    #[must_use]
    pub fn to_latex(&self) -> String {
        poly_string(self, true, None)
    }
}

#[cfg(test)]
mod tests {
    use crate::{RatFn, parse_ratfn};

    fn show(s: &str) -> (String, String) {
        let r = parse_ratfn(s, &["a", "b", "T"]).unwrap();
        (r.to_string(), r.to_latex())
    }

    // exp(x) exp(-x) = 1: an exponential dividing the whole denominator
    // prints in the numerator with its argument negated.
    #[test]
    fn exponentials_of_the_denominator_print_in_the_numerator() {
        assert_eq!(show("T/exp(-a T)"), ("T exp(T a)".into(), "T e^{T a}".into()));
        assert_eq!(show("T/exp(-a T)^2").0, "T exp(T a)^2");
        // (e - 1)/e = 1 - 1/e, term by term.
        assert_eq!(show("(exp(-a T) - 1)/exp(-a T)").0, "1 - exp(T a)");
        // e^2 - 1 over e: e - 1/e.
        assert_eq!(show("(exp(-a T)^2 - 1)/exp(-a T)").0, "exp(-T a) - exp(T a)");
        // Only the common power moves; the rest of the denominator stays.
        assert_eq!(show("1/(exp(-a T)(a - b))").0, "exp(T a) / (a - b)");
        assert_eq!(show("1/(exp(-a T) - b)").0, "-1 / (b - exp(-T a))");
        // Known constants alike: 1/exp(-1) is exp(1).
        assert_eq!(RatFn::exp(RatFn::from(-1)).checked_inv().unwrap().to_string(), "exp(1)");
    }

    // The printed form parses back to the same value: exp(T a) beside
    // exp(-T a) is 1/exp(-T a) again.
    #[test]
    fn lifted_form_parses_back_to_the_value() {
        let r = parse_ratfn("(exp(-a T) - 1)/exp(-a T) + b exp(-a T)", &["a", "b", "T"]).unwrap();
        let printed = r.to_string();
        assert_eq!(printed, "b exp(-T a) - exp(T a) + 1");
        assert_eq!(parse_ratfn(&printed, &["a", "b", "T"]).unwrap(), r);
    }

    // Atom names keep the normal form, one name per normal form: the atom
    // of T/exp(-T a) is not that of T exp(T a) (a different normal form).
    #[test]
    fn atom_names_keep_the_normal_form() {
        let lifted = parse_ratfn("T/exp(-a T)", &["a", "T"]).unwrap();
        let plain = parse_ratfn("T exp(a T)", &["a", "T"]).unwrap();
        assert_ne!(lifted, plain);
        let (x, y) = (RatFn::exp(lifted), RatFn::exp(plain));
        assert_ne!(x, y);
        assert_eq!(x.symbols()[0].name(), "exp(T / exp(-T a))");
        assert_eq!(x.to_string(), "exp(T exp(T a))");
    }
}
