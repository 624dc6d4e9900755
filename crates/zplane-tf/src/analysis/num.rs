//! Numbers in analysis results: exact rationals where the input was exact,
//! `f64` elsewhere, and the plain and LaTeX printing they share.

use std::fmt;

use num_traits::{Signed, Zero};
use zplane_poly::Q;
use zplane_poly::coeff::q_to_f64;
use zplane_poly::expr::{Expr, NumFormat, SciStyle, format_real};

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
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::analysis::Num;
    /// use zplane_poly::Q;
    /// assert_eq!(Num::Exact(Q::new(1.into(), 4.into())).to_f64(), 0.25);
    /// assert_eq!(Num::Float(0.9).to_f64(), 0.9);
    /// ```
    #[must_use]
    pub fn to_f64(&self) -> f64 {
        match self {
            Num::Exact(q) => q_to_f64(q),
            Num::Float(x) => *x,
        }
    }

    /// The exact value, if exact.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::analysis::Num;
    /// use zplane_poly::Q;
    /// let q = Q::new(2.into(), 3.into());
    /// assert_eq!(Num::Exact(q.clone()).as_exact(), Some(&q));
    /// assert_eq!(Num::Float(0.5).as_exact(), None);
    /// ```
    #[must_use]
    pub fn as_exact(&self) -> Option<&Q> {
        match self {
            Num::Exact(q) => Some(q),
            Num::Float(_) => None,
        }
    }

    /// Whether this is an exact value.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::analysis::Num;
    /// use zplane_poly::Q;
    /// assert!(Num::Exact(Q::from_integer(3.into())).is_exact());
    /// assert!(!Num::Float(3.0).is_exact());
    /// ```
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

    /// Plain (`latex = false`) or LaTeX text with `digits` significant digits for floats.
    pub(crate) fn text(&self, digits: usize, latex: bool) -> String {
        let (e, f) = match self {
            Num::Exact(q) => (Expr::exact(q.clone()), NumFormat::default()),
            Num::Float(x) => (Expr::real(*x), sig_format(digits)),
        };
        if latex { e.latex(&f) } else { e.text(&f) }
    }
}

impl fmt::Display for Num {
    /// Exact values as decimals or `p/q`; floats with six significant digits
    /// (or `{:.N}` significant digits).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text(f.precision().unwrap_or(6), false))
    }
}

/// The analysis' number style: `digits` significant digits, trailing zeros
/// of a fixed-point value dropped, fixed point for `1e-5 ≤ |x| < 1e16` (of
/// the value as rounded), otherwise Rust's `1.50e-7` (the mantissa keeps its
/// digits unless it rounds to an integer: `1e-7`). One style of the one
/// formatter, [`zplane_poly::expr::format_real`]: floats of [`Num`] print
/// in it, and so do the figures' labels.
///
/// # Examples
/// ```
/// use zplane_poly::expr::{Expr, SciStyle, format_real};
/// use zplane_tf::analysis::{Num, sig_format};
/// let f = sig_format(4);
/// assert_eq!(format_real(0.154735, &f).text(SciStyle::Short), "0.1547");
/// assert_eq!(format_real(1.5e-7, &f).text(SciStyle::Short), "1.500e-7");
/// assert_eq!(Expr::real(2.58132).text(&f), format!("{:.4}", Num::Float(2.58132)));
/// ```
#[must_use]
pub fn sig_format(digits: usize) -> NumFormat {
    NumFormat {
        sci: SciStyle::Short,
        fixed: (-5, 16),
        trim_mantissa: false,
        ..NumFormat::significant(digits.max(1))
    }
}

/// `x` with `digits` significant digits in the analysis' style ([`sig_format`]).
pub(crate) fn fmt_sig(x: f64, digits: usize) -> String {
    format_real(x, &sig_format(digits)).text(SciStyle::Short)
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
        // The edges of fixed point: 1e-5 fixed, 9.9e-6 and 1e16 scientific;
        // 9.9999999e-6 rounds to 1.00000e-5 at six digits, so prints fixed.
        assert_eq!(fmt_sig(1e-5, 6), "0.00001");
        assert_eq!(fmt_sig(9.9e-6, 2), "9.9e-6");
        assert_eq!(fmt_sig(9.9999999e-6, 6), "0.00001");
        assert_eq!(fmt_sig(1e16, 3), "1e16");
        assert_eq!(fmt_sig(-2.5e20, 3), "-2.50e20");
        assert_eq!(fmt_sig(f64::NEG_INFINITY, 3), "-inf");
        assert_eq!(fmt_sig(-0.0, 3), "0");
    }

    #[test]
    fn text_and_latex() {
        // -171/395 is not a finite decimal; 46/125 = 0.368 is.
        let q = |n: i64, d: i64| Num::Exact(Q::new(n.into(), d.into()));
        assert_eq!(q(-171, 395).text(3, false), "-171/395");
        assert_eq!(q(-171, 395).text(3, true), "-\\frac{171}{395}");
        assert_eq!(q(46, 125).text(2, true), "0.368");
        assert_eq!(Num::Float(-1.5e-7).text(3, true), "-1.50 \\times 10^{-7}");
        assert_eq!(Num::Float(-1.5e-7).text(3, false), "-1.50e-7");
    }
}
