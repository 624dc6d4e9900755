//! Number printing for the forms: significant digits or decimal places, the
//! seeds' scientific notations (`7.3168e-05`, `1.867×10^-4`, LaTeX
//! `1.867 \times 10^{-4}`), and exact values printed exactly.
//!
//! The forms are generic over the coefficient kind, but digit control only
//! makes sense for numbers; the shipped numeric kinds (`f64`, `Q`) are
//! recognised through `Any` so that a symbolic kind still prints through its
//! own [`Coeff::fmt_plain`].

use std::fmt;

use num_complex::Complex64;
use zplane_poly::{Coeff, Poly, Var, coeff::q_to_f64};

/// How many digits a form prints.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Digits {
    /// A number of decimal places (`2.7010`, `0.8805`); a value that rounds to
    /// an integer prints as that integer (`z - 1`).
    Decimals(usize),
    /// A number of significant digits (`635.51`, `7.3168e-05`); trailing zeros
    /// of a fixed-point value are dropped (`0.05`, `2`), a scientific mantissa
    /// keeps all its digits.
    Significant(usize),
}

/// The plain-text spelling of scientific notation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum SciStyle {
    /// `7.3168e-05`, the exam's Bode forms.
    #[default]
    E,
    /// `1.867×10^-4`, the motor project's difference equations.
    Times,
}

/// A complete number style.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct NumStyle {
    pub(crate) digits: Option<Digits>,
    pub(crate) sci: SciStyle,
    pub(crate) latex: bool,
}

impl NumStyle {
    pub(crate) fn new(digits: Option<Digits>, sci: SciStyle, latex: bool) -> Self {
        NumStyle { digits, sci, latex }
    }
}

/// Whether `|x|` is outside the fixed-point range `[1e-3, 1e6)`.
fn wants_sci(x: f64) -> bool {
    let a = x.abs();
    a != 0.0 && !(1e-3..1e6).contains(&a)
}

fn exponent_text(e: i32, st: &NumStyle) -> String {
    if st.latex {
        return format!(" \\times 10^{{{e}}}");
    }
    match st.sci {
        SciStyle::E => {
            let sign = if e < 0 { '-' } else { '+' };
            format!("e{sign}{:02}", e.unsigned_abs())
        }
        SciStyle::Times => format!("×10^{e}"),
    }
}

fn sci(x: f64, mantissa_decimals: Option<usize>, st: &NumStyle) -> String {
    let s = match mantissa_decimals {
        Some(d) => format!("{x:.d$e}"),
        None => format!("{x:e}"),
    };
    let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
    let e: i32 = e.parse().unwrap_or(0);
    // A mantissa that rounded to an integer drops its zeros (`1e-04`, not `1.0000e-04`).
    let m = if m.contains('.') && m.trim_end_matches('0').ends_with('.') {
        m.trim_end_matches('0').trim_end_matches('.')
    } else {
        m
    };
    if e == 0 {
        return m.to_string();
    }
    format!("{m}{}", exponent_text(e, st))
}

fn strip_zeros(s: String) -> String {
    if !s.contains('.') {
        return s;
    }
    let t = s.trim_end_matches('0').trim_end_matches('.');
    t.to_string()
}

fn clean_negative_zero(s: String) -> String {
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// An `f64` in the given style.
pub(crate) fn real(x: f64, st: &NumStyle) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    let s = match st.digits {
        None => {
            if wants_sci(x) {
                sci(x, None, st)
            } else {
                format!("{x}")
            }
        }
        Some(Digits::Decimals(d)) => {
            let s = format!("{x:.d$}");
            if s.contains('.') && s.trim_end_matches('0').ends_with('.') {
                strip_zeros(s)
            } else {
                s
            }
        }
        Some(Digits::Significant(n)) => {
            let n = n.max(1);
            if wants_sci(x) {
                sci(x, Some(n - 1), st)
            } else if x == 0.0 {
                "0".to_string()
            } else {
                let mag = x.abs().log10().floor() as i64;
                let d = (n as i64 - 1 - mag).max(0) as usize;
                strip_zeros(format!("{x:.d$}"))
            }
        }
    };
    clean_negative_zero(s)
}

/// A complex number as `a+bi` (the exam's notation inside Bode factors).
pub(crate) fn complex(z: Complex64, st: &NumStyle) -> String {
    let re = real(z.re, st);
    let im = real(z.im.abs(), st);
    let sign = if z.im < 0.0 { '-' } else { '+' };
    if z.re == 0.0 {
        return format!("{}{im}i", if z.im < 0.0 { "-" } else { "" });
    }
    format!("{re}{sign}{im}i")
}

struct Plain<'a, C>(&'a C, bool);

impl<C: Coeff> fmt::Display for Plain<'_, C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.1 { self.0.fmt_latex(f) } else { self.0.fmt_plain(f) }
    }
}

/// A coefficient in the given style: numbers honour the digits, other kinds
/// print through their own plain or LaTeX form.
pub(crate) fn coeff<C: Coeff>(c: &C, st: &NumStyle) -> String {
    if let Some(x) = c.as_f64() {
        return real(x, st);
    }
    if let Some(q) = c.as_rational() {
        if st.digits.is_some() {
            return real(q_to_f64(q), st);
        }
    }
    format!("{}", Plain(c, st.latex))
}

/// A coefficient followed by a power of the variable: `2.4z^2`, `1.867e-04 z^-1`,
/// `2.4 z^{2}` (LaTeX).
pub(crate) fn term(c: &str, pw: &str, latex: bool) -> String {
    if pw.is_empty() {
        return c.to_string();
    }
    if c.is_empty() {
        return pw.to_string();
    }
    let spaced = latex || c.contains('e') || c.contains('×') || c.contains('/') || c.ends_with(')');
    if spaced { format!("{c} {pw}") } else { format!("{c}{pw}") }
}

/// A polynomial in the given style, in the order its variable prints
/// (ascending for `z^-1`, descending otherwise), like `Poly`'s own printer.
pub(crate) fn poly<C: Coeff>(p: &Poly<C>, st: &NumStyle) -> String {
    let c = p.coeffs();
    if c.is_empty() {
        return "0".to_string();
    }
    let order: Vec<usize> =
        if p.var() == Var::ZInv { (0..c.len()).collect() } else { (0..c.len()).rev().collect() };
    let mut out = String::new();
    for k in order {
        let a = &c[k];
        if a.is_zero() {
            continue;
        }
        let paren = a.needs_parens();
        let neg = !paren && a.is_negative_display();
        let mag = if neg { -a.clone() } else { a.clone() };
        if out.is_empty() {
            if neg {
                out.push('-');
            }
        } else {
            out.push_str(if neg { " - " } else { " + " });
        }
        let pw = p.var().power(k, st.latex);
        let text = if k > 0 && mag.is_one() {
            String::new()
        } else if paren {
            format!("({})", coeff(&mag, st))
        } else {
            coeff(&mag, st)
        };
        out.push_str(&term(&text, &pw, st.latex));
    }
    out
}

/// Whether a polynomial prints as more than one term.
pub(crate) fn compound<C: Coeff>(p: &Poly<C>) -> bool {
    let terms = p.coeffs().iter().filter(|a| !a.is_zero()).count();
    // A single term prints its own parentheses around a compound coefficient.
    terms > 1
}

#[cfg(test)]
mod tests {
    use super::*;

    fn st(d: Option<Digits>) -> NumStyle {
        NumStyle::new(d, SciStyle::E, false)
    }

    #[test]
    fn seed_spellings() {
        // Golden 001.P5.db_dist_w: Kb = 7.316798779e-05, wA = 635.5120864.
        let s5 = st(Some(Digits::Significant(5)));
        assert_eq!(real(7.316798779e-05, &s5), "7.3168e-05");
        assert_eq!(real(635.5120864, &s5), "635.51");
        assert_eq!(real(10000.0, &s5), "10000");
        assert_eq!(real(0.05, &s5), "0.05");
        assert_eq!(real(-6.196023523e-4, &s5), "-6.1960e-04");
        // Golden 001.P1.CLP: 2.700981024 (z - 0.880492433)/(z - 1).
        let d4 = st(Some(Digits::Decimals(4)));
        assert_eq!(real(2.700981024, &d4), "2.7010");
        assert_eq!(real(0.880492433, &d4), "0.8805");
        assert_eq!(real(1.0 + 1e-15, &d4), "1");
        assert_eq!(real(-1e-9, &d4), "0");
        // Golden 000.A1.KT_T2_over_2Jm: 1.8666...e-4, printed 1.867×10^-4.
        let t4 = NumStyle::new(Some(Digits::Significant(4)), SciStyle::Times, false);
        assert_eq!(real(7.0 / 37500.0, &t4), "1.867×10^-4");
        let l4 = NumStyle::new(Some(Digits::Significant(4)), SciStyle::Times, true);
        assert_eq!(real(7.0 / 37500.0, &l4), "1.867 \\times 10^{-4}");
        assert_eq!(complex(Complex64::new(4586.620003, 1982.604016), &s5), "4586.6+1982.6i");
    }
}
