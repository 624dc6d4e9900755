//! Numbers in analysis results: exact rationals where the input was exact,
//! `f64` elsewhere, and the plain and LaTeX printing they share.

use std::fmt;

use num_traits::{One, Signed, Zero};
use zplane_poly::Q;
use zplane_poly::coeff::{q_to_decimal, q_to_f64};

/// A coefficient of an analysis result: exact when the input was exact and
/// the quantity is rational, a float otherwise.
///
/// # Examples
/// ```
/// use zplane_tf::analysis::Num;
/// use zplane_poly::Q;
/// let a = Num::Exact(Q::new(9.into(), 10.into()));
/// assert_eq!(a.to_string(), "0.9");
/// assert_eq!(Num::Float(0.904837418).to_string(), "0.904837");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum Num {
    /// An exact rational.
    Exact(Q),
    /// A float, printed with six significant digits unless the formatter's
    /// precision says otherwise.
    Float(f64),
}

impl Num {
    /// The value as `f64` (lossy for exact values).
    #[must_use]
    pub fn to_f64(&self) -> f64 {
        match self {
            Num::Exact(q) => q_to_f64(q),
            Num::Float(x) => *x,
        }
    }

    /// The exact value, if exact.
    #[must_use]
    pub fn as_exact(&self) -> Option<&Q> {
        match self {
            Num::Exact(q) => Some(q),
            Num::Float(_) => None,
        }
    }

    /// Whether this is an exact value.
    #[must_use]
    pub fn is_exact(&self) -> bool {
        matches!(self, Num::Exact(_))
    }

    pub(crate) fn is_zero(&self) -> bool {
        match self {
            Num::Exact(q) => q.is_zero(),
            Num::Float(x) => *x == 0.0,
        }
    }

    pub(crate) fn is_negative(&self) -> bool {
        match self {
            Num::Exact(q) => q.is_negative(),
            Num::Float(x) => *x < 0.0,
        }
    }

    pub(crate) fn abs(&self) -> Num {
        match self {
            Num::Exact(q) => Num::Exact(q.abs()),
            Num::Float(x) => Num::Float(x.abs()),
        }
    }

    /// Whether the value prints as `1` (exactly one, or a float that rounds
    /// to 1 at the printed precision).
    pub(crate) fn prints_as_one(&self, digits: usize) -> bool {
        match self {
            Num::Exact(q) => q.is_one(),
            Num::Float(x) => fmt_sig(*x, digits) == "1",
        }
    }

    /// Plain (`latex = false`) or LaTeX text with `digits` significant digits for floats.
    pub(crate) fn text(&self, digits: usize, latex: bool) -> String {
        match self {
            Num::Exact(q) => match q_to_decimal(q) {
                Some(s) => s,
                None if latex => {
                    let sign = if q.is_negative() { "-" } else { "" };
                    format!("{sign}\\frac{{{}}}{{{}}}", q.numer().abs(), q.denom())
                }
                None => format!("{}/{}", q.numer(), q.denom()),
            },
            Num::Float(x) => {
                let s = fmt_sig(*x, digits);
                if latex { latex_sci(&s) } else { s }
            }
        }
    }
}

impl fmt::Display for Num {
    /// Exact values as decimals or `p/q`; floats with six significant digits
    /// (or `{:.N}` significant digits).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text(f.precision().unwrap_or(6), false))
    }
}

/// `x` with `digits` significant digits, trailing zeros dropped; scientific
/// notation outside `1e-5 ..= 1e15`.
pub(crate) fn fmt_sig(x: f64, digits: usize) -> String {
    if x == 0.0 || !x.is_finite() {
        return if x == 0.0 { "0".into() } else { format!("{x}") };
    }
    let digits = digits.max(1);
    let mag = x.abs().log10().floor() as i32;
    if !(-5..=15).contains(&mag) {
        return format!("{:.*e}", digits - 1, x);
    }
    let decimals = (digits as i32 - 1 - mag).max(0) as usize;
    let s = format!("{x:.decimals$}");
    let s =
        if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s };
    if s == "-0" { "0".into() } else { s }
}

fn latex_sci(s: &str) -> String {
    match s.split_once('e') {
        Some((m, e)) => format!("{m} \\times 10^{{{}}}", e.trim_start_matches('+')),
        None => s.to_string(),
    }
}

/// Joins signed parts as `a - b + c` (the first part keeps a bare `-`).
pub(crate) fn join_signed(parts: &[(bool, String)]) -> String {
    if parts.is_empty() {
        return "0".into();
    }
    let mut out = String::new();
    for (i, (neg, s)) in parts.iter().enumerate() {
        match (i, neg) {
            (0, true) => {
                out.push('-');
                out.push_str(s);
            }
            (0, false) => out.push_str(s),
            (_, true) => {
                out.push_str(" - ");
                out.push_str(s);
            }
            (_, false) => {
                out.push_str(" + ");
                out.push_str(s);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn significant_digits() {
        assert_eq!(fmt_sig(0.904837418, 6), "0.904837");
        assert_eq!(fmt_sig(-4.000000001, 6), "-4");
        assert_eq!(fmt_sig(628.3185307, 4), "628.3");
        assert_eq!(fmt_sig(1.5e-7, 3), "1.50e-7");
        assert_eq!(join_signed(&[(false, "1".into()), (true, "0.9^k".into())]), "1 - 0.9^k");
    }
}
