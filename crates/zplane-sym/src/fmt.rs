//! `Display` and LaTeX for [`MPoly`] and [`RatFn`].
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

use std::fmt::{self, Write as _};

use num_traits::{One, Signed};
use zplane_poly::Q;
use zplane_poly::coeff::{q_to_decimal, q_to_f64, q_to_string};

use crate::mpoly::{MPoly, Monomial};
use crate::ratfn::RatFn;

fn num_plain(q: &Q, prec: Option<usize>) -> String {
    match prec {
        Some(p) => format!("{:.*}", p, q_to_f64(q)),
        None => q_to_string(q),
    }
}

fn num_latex(q: &Q, prec: Option<usize>) -> String {
    if let Some(p) = prec {
        return format!("{:.*}", p, q_to_f64(q));
    }
    if let Some(d) = q_to_decimal(q) {
        return d;
    }
    let (n, d) = (q.numer(), q.denom());
    if n.is_negative() {
        format!("-\\frac{{{}}}{{{}}}", -n, d)
    } else {
        format!("\\frac{{{n}}}{{{d}}}")
    }
}

fn mono_plain(m: &Monomial) -> String {
    let mut s = String::new();
    for (i, (sym, e)) in m.factors().iter().enumerate() {
        if i > 0 {
            s.push(' ');
        }
        s.push_str(sym.name());
        if *e > 1 {
            let _ = write!(s, "^{e}");
        }
    }
    s
}

fn mono_latex(m: &Monomial) -> String {
    let mut s = String::new();
    for (i, (sym, e)) in m.factors().iter().enumerate() {
        if i > 0 {
            s.push(' ');
        }
        let l = sym.latex();
        if *e > 1 {
            if sym.is_atom() {
                let _ = write!(s, "\\left({l}\\right)^{{{e}}}");
            } else {
                let _ = write!(s, "{l}^{{{e}}}");
            }
        } else {
            s.push_str(&l);
        }
    }
    s
}

/// Whether a number may be written directly before the monomial (`6.32K`).
fn glue(m: &Monomial) -> bool {
    m.factors().first().is_some_and(|(s, _)| !s.is_atom() && s.name().chars().count() == 1)
}

/// Writes a polynomial; `scale` divides every coefficient.
fn poly_string(p: &MPoly, latex: bool, prec: Option<usize>) -> String {
    if p.is_zero() {
        return "0".to_string();
    }
    let mut s = String::new();
    for (i, (m, c)) in p.terms().iter().enumerate() {
        let neg = c.is_negative();
        if i == 0 {
            if neg {
                s.push('-');
            }
        } else {
            s.push_str(if neg { " - " } else { " + " });
        }
        let a = c.abs();
        if m.is_one() {
            s.push_str(&if latex { num_latex(&a, prec) } else { num_plain(&a, prec) });
            continue;
        }
        if !a.is_one() {
            if latex {
                s.push_str(&num_latex(&a, prec));
                s.push(' ');
            } else {
                s.push_str(&num_plain(&a, prec));
                if !glue(m) {
                    s.push(' ');
                }
            }
        }
        s.push_str(&if latex { mono_latex(m) } else { mono_plain(m) });
    }
    s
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

/// Whether the plain form of `p` needs parentheses as a divisor.
fn divisor_needs_parens(p: &MPoly) -> bool {
    match p.terms() {
        [(m, c)] => !c.is_one() || m.factors().len() > 1,
        _ => true,
    }
}

pub(crate) fn ratfn_string(r: &RatFn, latex: bool, prec: Option<usize>) -> String {
    if let Some(d) = r.den().as_constant() {
        let p = r.num().scale(&d.recip());
        if prec.is_some() || all_decimal(&p) {
            return poly_string(&p, latex, prec);
        }
        // A fraction with a constant denominator: `(K + 1)/3`, `\frac{K + 1}{3}`.
        let n = r.num();
        let dn = q_to_string(&d);
        if latex {
            if n.len() == 1 && n.leading_coeff().is_negative() {
                return format!("-\\frac{{{}}}{{{dn}}}", poly_string(&-n, true, None));
            }
            return format!("\\frac{{{}}}{{{dn}}}", poly_string(n, true, None));
        }
        return if n.len() > 1 {
            format!("({})/{dn}", poly_string(n, false, None))
        } else {
            format!("{}/{dn}", poly_string(n, false, None))
        };
    }
    let (n, d) = display_parts(r);
    if latex {
        if n.len() == 1 && n.leading_coeff().is_negative() {
            return format!(
                "-\\frac{{{}}}{{{}}}",
                poly_string(&-&n, true, prec),
                poly_string(&d, true, prec)
            );
        }
        return format!(
            "\\frac{{{}}}{{{}}}",
            poly_string(&n, true, prec),
            poly_string(&d, true, prec)
        );
    }
    let ns = poly_string(&n, false, prec);
    let ds = poly_string(&d, false, prec);
    let ns = if n.len() > 1 { format!("({ns})") } else { ns };
    let ds = if divisor_needs_parens(&d) { format!("({ds})") } else { ds };
    format!("{ns} / {ds}")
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
