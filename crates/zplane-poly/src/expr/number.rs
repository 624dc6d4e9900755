//! The one number formatter: every number zplane prints, in text, LaTeX,
//! MathML or HTML, is spelled here.
//!
//! A real number is first reduced to its digits ([`RealText`]: a sign, a
//! mantissa and an optional power of ten) by [`format_real`] under a
//! [`NumFormat`] (shortest round-trip digits, a number of significant digits,
//! or a number of decimal places; the range of decimal exponents printed in
//! fixed point; how the exponent is spelled in plain text), and then written
//! in the target notation. Exact rationals print as finite decimals when they
//! are (`0.368`) and as fractions otherwise (`171/395`, `\frac{171}{395}`);
//! when digits are asked for they are rounded like floats.
//!
//! Accuracy: the digits are those of Rust's correctly rounded `f64`
//! formatting (`{:e}`, `{:.N}`), so a printed value is the f64 rounded
//! half-to-even at the last printed digit; `None` digits give the shortest
//! string that reads back to the same f64. An exact rational printed without
//! digits is exact.

use std::fmt::Write as _;

use num_traits::Signed;

use crate::coeff::{Q, q_to_decimal, q_to_f64};

/// How many digits a number prints.
///
/// ```
/// use zplane_poly::expr::{Digits, NumFormat, SciStyle, format_real};
/// let x = 2.700981024;
/// let two_places = NumFormat::with_digits(Some(Digits::Decimals(2)));
/// let three_digits = NumFormat::with_digits(Some(Digits::Significant(3)));
/// assert_eq!(format_real(x, &two_places).text(SciStyle::E), "2.70");
/// // Significant digits drop the trailing zero of a fixed-point value.
/// assert_eq!(format_real(x, &three_digits).text(SciStyle::E), "2.7");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Digits {
    /// A number of decimal places (`2.7010`, `0.8805`); a value that rounds to
    /// an integer prints as that integer (`z - 1`); never scientific.
    Decimals(usize),
    /// A number of significant digits (`635.51`, `7.3168e-05`); trailing zeros
    /// of a fixed-point value are dropped (`0.05`, `2`).
    Significant(usize),
}

/// The plain-text spelling of a power of ten.
///
/// ```
/// use zplane_poly::expr::{NumFormat, SciStyle, format_real};
/// let t = format_real(1.867e-4, &NumFormat::significant(4));
/// assert_eq!(t.text(SciStyle::E), "1.867e-04");
/// assert_eq!(t.text(SciStyle::Short), "1.867e-4");
/// assert_eq!(t.text(SciStyle::Times), "1.867×10^-4");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum SciStyle {
    /// `7.3168e-05`: a signed exponent of at least two digits (the exam's
    /// Bode forms, C's `%e`).
    #[default]
    E,
    /// `1.867e-4`: the exponent as it is (Rust's `{:e}`, the command line).
    Short,
    /// `1.867×10^-4`, the motor project's difference equations.
    Times,
}

/// A complete number style: digits, where scientific notation starts, and
/// how its exponent is spelled in text.
///
/// ```
/// use zplane_poly::expr::{Digits, NumFormat, SciStyle, format_real};
/// let f = NumFormat::significant(5);
/// assert_eq!(format_real(7.316798779e-05, &f).text(SciStyle::E), "7.3168e-05");
/// assert_eq!(format_real(635.5120864, &f).text(SciStyle::E), "635.51");
/// let d = NumFormat::decimals(4);
/// assert_eq!(format_real(2.700981024, &d).text(SciStyle::E), "2.7010");
/// assert_eq!(format_real(0.9999999, &d).text(SciStyle::E), "1");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct NumFormat {
    /// The digits; `None` prints the shortest round-trip form of an f64 and
    /// exact rationals exactly.
    pub digits: Option<Digits>,
    /// The plain-text spelling of scientific notation.
    pub sci: SciStyle,
    /// Decimal exponents (of the value as rounded) printed in fixed point,
    /// `lo..hi`: `(-3, 6)` prints `1e-3 ≤ |x| < 1e6` in fixed point.
    pub fixed: (i32, i32),
    /// Whether a scientific mantissa drops trailing zeros (`1.867e-4` rather
    /// than `1.8670e-4`); a mantissa that rounds to an integer always does.
    pub trim_mantissa: bool,
    /// Whether a fixed-point value keeps every digit asked for, trailing
    /// zeros included: `3.00` and `-0.50` with two decimal places (C's and
    /// Rust's `{:.2}`), `2.70` with three significant digits. Off by default:
    /// `3`, `-0.5`, `2.7`. A value that rounds to zero prints without a sign
    /// either way (`0.00`).
    pub keep_zeros: bool,
}

impl Default for NumFormat {
    /// Shortest round-trip digits, scientific below `1e-4` and from `1e16`
    /// (`7.3e-5`, `1e20`), exact rationals exact.
    fn default() -> Self {
        NumFormat {
            digits: None,
            sci: SciStyle::Short,
            fixed: (-4, 16),
            trim_mantissa: true,
            keep_zeros: false,
        }
    }
}

impl NumFormat {
    /// `n` significant digits, fixed point for `1e-3 ≤ |x| < 1e6`, exponents
    /// spelled `e-05` with the mantissa's digits kept (the exam's forms).
    ///
    /// ```
    /// use zplane_poly::expr::{NumFormat, SciStyle, format_real};
    /// let f = NumFormat::significant(5);
    /// assert_eq!(format_real(635.5120864, &f).text(SciStyle::E), "635.51");
    /// // 1234567 is past the fixed range (below 1e6): 1.2346e+06.
    /// assert_eq!(format_real(1234567.0, &f).text(SciStyle::E), "1.2346e+06");
    /// ```
    #[must_use]
    pub fn significant(n: usize) -> Self {
        NumFormat {
            digits: Some(Digits::Significant(n)),
            sci: SciStyle::E,
            fixed: (-3, 6),
            trim_mantissa: false,
            keep_zeros: false,
        }
    }

    /// `d` decimal places (`{:.4}`), never scientific.
    ///
    /// ```
    /// use zplane_poly::expr::{NumFormat, SciStyle, format_real};
    /// let f = NumFormat::decimals(3);
    /// assert_eq!(format_real(0.1234, &f).text(SciStyle::E), "0.123");
    /// // Zero without a sign, an integer without places, and never scientific.
    /// assert_eq!(format_real(-1e-9, &f).text(SciStyle::E), "0");
    /// assert_eq!(format_real(2.0004, &f).text(SciStyle::E), "2");
    /// assert_eq!(format_real(1e20, &f).text(SciStyle::E), "100000000000000000000");
    /// ```
    #[must_use]
    pub fn decimals(d: usize) -> Self {
        NumFormat { digits: Some(Digits::Decimals(d)), ..NumFormat::default() }
    }

    /// The default format with the given digits (`None` keeps the default).
    ///
    /// ```
    /// use zplane_poly::expr::{Digits, NumFormat};
    /// assert_eq!(NumFormat::with_digits(None), NumFormat::default());
    /// assert_eq!(NumFormat::with_digits(Some(Digits::Decimals(4))), NumFormat::decimals(4));
    /// assert_eq!(NumFormat::with_digits(Some(Digits::Significant(6))), NumFormat::significant(6));
    /// ```
    #[must_use]
    pub fn with_digits(digits: Option<Digits>) -> Self {
        match digits {
            Some(Digits::Significant(n)) => NumFormat::significant(n),
            Some(Digits::Decimals(d)) => NumFormat::decimals(d),
            None => NumFormat::default(),
        }
    }

    /// Shortest round-trip digits, never scientific (`0.0000001`,
    /// `100000000000000000000`): Rust's `{}` for `f64`, text that any reader
    /// of plain decimals parses back to the same value (the diagram text
    /// format's coefficients).
    ///
    /// ```
    /// use zplane_poly::expr::{NumFormat, SciStyle, format_real};
    /// assert_eq!(format_real(1e-7, &NumFormat::plain()).text(SciStyle::E), "0.0000001");
    /// assert_eq!(format_real(-0.1, &NumFormat::plain()).text(SciStyle::E), "-0.1");
    /// ```
    #[must_use]
    pub fn plain() -> Self {
        NumFormat { fixed: (i32::MIN, i32::MAX), ..NumFormat::default() }
    }

    /// The same format with another spelling of the exponent.
    ///
    /// ```
    /// use zplane_poly::expr::{NumFormat, SciStyle};
    /// let f = NumFormat::significant(4).sci(SciStyle::Times);
    /// assert_eq!(f.sci, SciStyle::Times);
    /// assert_eq!(f.digits, NumFormat::significant(4).digits);
    /// ```
    #[must_use]
    pub fn sci(self, sci: SciStyle) -> Self {
        NumFormat { sci, ..self }
    }

    /// The same format keeping (`true`) or trimming (`false`) the trailing
    /// zeros of fixed-point values (the `keep_zeros` field).
    ///
    /// ```
    /// use zplane_poly::expr::{NumFormat, SciStyle, format_real};
    /// // A Bode table's dB and degrees, always two places, as `{:.2}` prints them.
    /// let f = NumFormat::decimals(2).keep_zeros(true);
    /// assert_eq!(format_real(-3.0, &f).text(SciStyle::E), "-3.00");
    /// assert_eq!(format_real(-0.001, &f).text(SciStyle::E), "0.00");
    /// assert_eq!(format_real(-3.0, &NumFormat::decimals(2)).text(SciStyle::E), "-3");
    /// let g = NumFormat::significant(3).keep_zeros(true);
    /// assert_eq!(format_real(2.700981024, &g).text(SciStyle::E), "2.70");
    /// ```
    #[must_use]
    pub fn keep_zeros(self, keep: bool) -> Self {
        NumFormat { keep_zeros: keep, ..self }
    }
}

/// A real number reduced to its printed digits: `-1.867 × 10^-4` is
/// `negative`, mantissa `"1.867"`, exponent `Some(-4)`.
///
/// ```
/// use zplane_poly::expr::{NumFormat, RealText, format_real};
/// let t = format_real(-1.867e-4, &NumFormat::significant(4));
/// assert_eq!(t, RealText { negative: true, mantissa: "1.867".into(), exponent: Some(-4) });
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RealText {
    /// Whether a minus sign precedes the number (never for a printed zero).
    pub negative: bool,
    /// The digits of the magnitude (`"0.368"`, `"1.867"`, `"inf"`, `"NaN"`).
    pub mantissa: String,
    /// The power of ten, when scientific.
    pub exponent: Option<i32>,
}

impl RealText {
    /// Plain text with the given spelling of the exponent: `-1.867e-4`,
    /// `-1.867e-04`, `-1.867×10^-4`.
    ///
    /// ```
    /// use zplane_poly::expr::{RealText, SciStyle};
    /// let t = RealText { negative: true, mantissa: "2.5".into(), exponent: Some(3) };
    /// assert_eq!(t.text(SciStyle::E), "-2.5e+03");
    /// assert_eq!(t.text(SciStyle::Short), "-2.5e3");
    /// ```
    #[must_use]
    pub fn text(&self, sci: SciStyle) -> String {
        let mut s = String::new();
        if self.negative {
            s.push('-');
        }
        s.push_str(&self.magnitude_text(sci));
        s
    }

    /// The magnitude in plain text (the number without its sign).
    ///
    /// ```
    /// use zplane_poly::expr::{RealText, SciStyle};
    /// let t = RealText { negative: true, mantissa: "2.5".into(), exponent: Some(3) };
    /// assert_eq!(t.magnitude_text(SciStyle::Times), "2.5×10^3");
    /// ```
    #[must_use]
    pub fn magnitude_text(&self, sci: SciStyle) -> String {
        let mut s = self.mantissa.clone();
        if let Some(e) = self.exponent {
            match sci {
                SciStyle::E => {
                    let sign = if e < 0 { '-' } else { '+' };
                    let _ = write!(s, "e{sign}{:02}", e.unsigned_abs());
                }
                SciStyle::Short => {
                    let _ = write!(s, "e{e}");
                }
                SciStyle::Times => {
                    let _ = write!(s, "×10^{e}");
                }
            }
        }
        s
    }

    /// The magnitude in LaTeX: `1.867 \times 10^{-4}`.
    ///
    /// ```
    /// use zplane_poly::expr::RealText;
    /// let t = RealText { negative: false, mantissa: "2.5".into(), exponent: Some(3) };
    /// assert_eq!(t.magnitude_latex(), "2.5 \\times 10^{3}");
    /// let u = RealText { negative: true, mantissa: "0.368".into(), exponent: None };
    /// assert_eq!(u.magnitude_latex(), "0.368");
    /// ```
    #[must_use]
    pub fn magnitude_latex(&self) -> String {
        match self.exponent {
            Some(e) => format!("{} \\times 10^{{{e}}}", self.mantissa),
            None => self.mantissa.clone(),
        }
    }

    /// The magnitude in MathML: `<mn>1.867</mn><mo>×</mo><msup>…</msup>`.
    ///
    /// ```
    /// use zplane_poly::expr::RealText;
    /// let t = RealText { negative: false, mantissa: "1.867".into(), exponent: Some(-4) };
    /// assert_eq!(
    ///     t.magnitude_mathml(),
    ///     "<mn>1.867</mn><mo>×</mo><msup><mn>10</mn><mrow><mo>\u{2212}</mo><mn>4</mn></mrow></msup>"
    /// );
    /// ```
    #[must_use]
    pub fn magnitude_mathml(&self) -> String {
        match self.exponent {
            Some(e) => {
                let exp = if e < 0 {
                    format!("<mrow><mo>\u{2212}</mo><mn>{}</mn></mrow>", e.unsigned_abs())
                } else {
                    format!("<mn>{e}</mn>")
                };
                format!("<mn>{}</mn><mo>×</mo><msup><mn>10</mn>{exp}</msup>", self.mantissa)
            }
            None => format!("<mn>{}</mn>", self.mantissa),
        }
    }

    /// HTML for running text or a table cell, with a true minus sign:
    /// `−1.867×10<sup>−4</sup>`.
    ///
    /// ```
    /// use zplane_poly::expr::RealText;
    /// let t = RealText { negative: true, mantissa: "1.867".into(), exponent: Some(-4) };
    /// assert_eq!(t.html(), "\u{2212}1.867×10<sup>\u{2212}4</sup>");
    /// ```
    #[must_use]
    pub fn html(&self) -> String {
        let mut s = String::new();
        if self.negative {
            s.push('\u{2212}');
        }
        s.push_str(&self.mantissa);
        if let Some(e) = self.exponent {
            let _ = write!(s, "×10<sup>{}</sup>", e.to_string().replace('-', "\u{2212}"));
        }
        s
    }
}

/// Drops the zeros after the point (and the point) of a decimal string.
fn trim_zeros(s: &str) -> &str {
    if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.') } else { s }
}

/// `x` reduced to its printed digits under `f` (see the module docs).
///
/// ```
/// use zplane_poly::expr::{NumFormat, SciStyle, format_real};
/// // Golden 000.A1.KT_T2_over_2Jm: 7/37500 = 1.8666...e-4, printed 1.867×10^-4.
/// let f = NumFormat { trim_mantissa: true, ..NumFormat::significant(4) };
/// let t = format_real(7.0 / 37500.0, &f);
/// assert_eq!(t.text(SciStyle::Times), "1.867×10^-4");
/// assert_eq!(t.magnitude_latex(), "1.867 \\times 10^{-4}");
/// assert_eq!(format_real(-0.0, &f).text(SciStyle::E), "0");
/// assert_eq!(format_real(0.1 + 0.2, &NumFormat::default()).text(SciStyle::E), "0.30000000000000004");
/// // A subnormal prints no more digits than it carries: 1e-320 is stored
/// // as 9.99988671826831e-321, whose shortest round-trip form is 1e-320.
/// assert_eq!(format_real(1e-320, &NumFormat::significant(6)).text(SciStyle::E), "1e-320");
/// ```
#[must_use]
pub fn format_real(x: f64, f: &NumFormat) -> RealText {
    if !x.is_finite() {
        let negative = x.is_infinite() && x < 0.0;
        let mantissa = if x.is_nan() { "NaN".to_string() } else { "inf".to_string() };
        return RealText { negative, mantissa, exponent: None };
    }
    let a = x.abs();
    let (mantissa, exponent) = match f.digits {
        Some(Digits::Decimals(d)) => {
            let s = format!("{a:.d$}");
            let t = trim_zeros(&s);
            // Keep the requested places unless the value rounds to an integer
            // (and the format does not keep zeros).
            (if f.keep_zeros || t.contains('.') { s.clone() } else { t.to_string() }, None)
        }
        Some(Digits::Significant(n)) => {
            let mut n = n.clamp(1, 17);
            // A subnormal carries fewer than 17 significant digits: the
            // digits past its shortest round-trip form are those of its
            // binary value, not of the number it stands for (1e-320 is
            // stored as 9.99988671826831e-321), so print no more than the
            // shortest form has.
            if a != 0.0 && a < f64::MIN_POSITIVE {
                let shortest = format!("{a:e}");
                let m = shortest.split_once('e').map_or(shortest.as_str(), |(m, _)| m);
                n = n.min(m.chars().filter(char::is_ascii_digit).count().max(1));
            }
            let s = format!("{:.*e}", n - 1, a);
            let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
            let e: i32 = e.parse().unwrap_or(0);
            if a == 0.0 || (f.fixed.0..f.fixed.1).contains(&e) {
                let d = (n as i32 - 1 - e).max(0) as usize;
                let s = format!("{a:.d$}");
                (if f.keep_zeros { s } else { trim_zeros(&s).to_string() }, None)
            } else {
                let m = if f.trim_mantissa || trim_zeros(m).find('.').is_none() {
                    trim_zeros(m).to_string()
                } else {
                    m.to_string()
                };
                (m, Some(e))
            }
        }
        None => {
            let s = format!("{a:e}");
            let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
            let e: i32 = e.parse().unwrap_or(0);
            if a == 0.0 || (f.fixed.0..f.fixed.1).contains(&e) {
                (format!("{a}"), None)
            } else {
                (m.to_string(), Some(e))
            }
        }
    };
    let zero = exponent.is_none() && mantissa.chars().all(|c| c == '0' || c == '.');
    RealText { negative: x < 0.0 && !zero, mantissa, exponent }
}

/// A number of the expression tree: an exact rational or a float.
///
/// ```
/// use zplane_poly::Q;
/// use zplane_poly::expr::{Expr, NumFormat, Number};
/// let f = NumFormat::decimals(2);
/// // An exact 1/3 prints as a fraction, or rounded when digits are asked for.
/// let third = Expr::Number(Number::Exact(Q::new(1.into(), 3.into())));
/// assert_eq!(third.text(&NumFormat::default()), "1/3");
/// assert_eq!(third.text(&f), "0.33");
/// assert_eq!(Expr::Number(Number::Real(0.125)).text(&f), "0.12");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum Number {
    /// An exact rational, printed as a decimal when it is a finite one.
    Exact(Q),
    /// A float, printed under the renderer's [`NumFormat`].
    Real(f64),
}

/// A number as the renderers see it: a decimal (possibly scientific) or an
/// exact fraction `n/d` that is not a finite decimal.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Spelled {
    /// Digits, possibly with a power of ten.
    Decimal(RealText),
    /// An exact fraction: sign, numerator and denominator digits.
    Fraction { negative: bool, num: String, den: String },
}

impl Number {
    /// Whether the number is negative (prints with a leading minus).
    ///
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_poly::expr::Number;
    /// assert!(Number::Real(-0.5).is_negative());
    /// assert!(Number::Exact(Q::new((-1).into(), 3.into())).is_negative());
    /// assert!(!Number::Real(0.0).is_negative() && !Number::Real(-0.0).is_negative());
    /// ```
    #[must_use]
    pub fn is_negative(&self) -> bool {
        match self {
            Number::Exact(q) => q.is_negative(),
            Number::Real(x) => *x < 0.0,
        }
    }

    /// The number with the opposite sign.
    ///
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_poly::expr::Number;
    /// let third = Q::new(1.into(), 3.into());
    /// assert_eq!(Number::Exact(third.clone()).neg(), Number::Exact(-third));
    /// assert_eq!(Number::Real(2.5).neg(), Number::Real(-2.5));
    /// ```
    #[must_use]
    pub fn neg(&self) -> Number {
        match self {
            Number::Exact(q) => Number::Exact(-q),
            Number::Real(x) => Number::Real(-x),
        }
    }

    /// Whether the number is exactly one (a unit coefficient is not printed).
    ///
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_poly::expr::Number;
    /// assert!(Number::Real(1.0).is_one() && Number::Exact(Q::from_integer(1.into())).is_one());
    /// assert!(!Number::Real(1.0 + f64::EPSILON).is_one());
    /// ```
    #[must_use]
    #[allow(clippy::float_cmp)]
    pub fn is_one(&self) -> bool {
        match self {
            Number::Exact(q) => num_traits::One::is_one(q),
            Number::Real(x) => *x == 1.0,
        }
    }

    pub(crate) fn spell(&self, f: &NumFormat) -> Spelled {
        match self {
            Number::Real(x) => Spelled::Decimal(format_real(*x, f)),
            Number::Exact(q) => {
                if f.digits.is_some() {
                    return Spelled::Decimal(format_real(q_to_f64(q), f));
                }
                if let Some(d) = q_to_decimal(q) {
                    let negative = d.starts_with('-');
                    let mantissa = d.trim_start_matches('-').to_string();
                    return Spelled::Decimal(RealText { negative, mantissa, exponent: None });
                }
                Spelled::Fraction {
                    negative: q.is_negative(),
                    num: q.numer().abs().to_string(),
                    den: q.denom().to_string(),
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sig5(x: f64) -> String {
        format_real(x, &NumFormat::significant(5)).text(SciStyle::E)
    }

    #[test]
    fn subnormals_print_only_the_digits_they_carry() {
        // 1e-320 is stored as 9.99988671826831e-321 (Python:
        // float.hex(1e-320) = 0x0.00000000007e8p-1022, repr '1e-320'); five
        // significant digits of the binary value (9.9999e-321) would claim a
        // precision the subnormal does not have.
        assert_eq!(sig5(1e-320), "1e-320");
        assert_eq!(sig5(-1e-320), "-1e-320");
        // 1.2345e-310 carries more digits (repr '1.2345e-310'): all five print.
        assert_eq!(sig5(1.2345e-310), "1.2345e-310");
        // The smallest subnormal, 2^-1074, has repr '5e-324'.
        assert_eq!(sig5(f64::from_bits(1)), "5e-324");
        // A normal number is unchanged: the format's digits, keeping zeros.
        assert_eq!(sig5(2.2250738585072014e-308), "2.2251e-308");
    }

    #[test]
    fn seed_spellings() {
        // Golden 001.P5.db_dist_w: Kb = 7.316798779e-05, wA = 635.5120864.
        assert_eq!(sig5(7.316798779e-05), "7.3168e-05");
        assert_eq!(sig5(635.5120864), "635.51");
        assert_eq!(sig5(10000.0), "10000");
        assert_eq!(sig5(0.05), "0.05");
        assert_eq!(sig5(-6.196023523e-4), "-6.1960e-04");
        // Golden 001.P1.CLP: 2.700981024 (z - 0.880492433)/(z - 1).
        let d4 = |x: f64| format_real(x, &NumFormat::decimals(4)).text(SciStyle::E);
        assert_eq!(d4(2.700981024), "2.7010");
        assert_eq!(d4(0.880492433), "0.8805");
        assert_eq!(d4(1.0 + 1e-15), "1");
        assert_eq!(d4(-1e-9), "0");
        // A mantissa that rounds to an integer drops its zeros: 1e-04.
        assert_eq!(sig5(1.0e-4), "1e-04");
        assert_eq!(format_real(f64::NEG_INFINITY, &NumFormat::default()).text(SciStyle::E), "-inf");
    }

    #[test]
    fn kept_zeros_are_rusts_fixed_places() {
        // The reference is std's `{:.2}` (correctly rounded, half to even on
        // the binary value), with a rounded zero unsigned: the Bode table's
        // spelling before it moved to the one formatter.
        let f = NumFormat::decimals(2).keep_zeros(true);
        for x in [
            0.0,
            -0.0,
            3.0,
            -3.0,
            0.125,
            -0.004,
            -0.005,
            0.015,
            12.345,
            -179.999,
            1e-300,
            -1e20,
            123456.789,
            0.995,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ] {
            let std = format!("{x:.2}");
            let std = if std == "-0.00" { "0.00".to_string() } else { std };
            assert_eq!(format_real(x, &f).text(SciStyle::E), std, "{x}");
        }
        // Without the option an integral value drops its places.
        assert_eq!(format_real(3.0, &NumFormat::decimals(2)).text(SciStyle::E), "3");
        // Significant digits keep theirs in fixed point: 0.05 to three digits.
        let g = NumFormat::significant(3).keep_zeros(true);
        assert_eq!(format_real(0.05, &g).text(SciStyle::E), "0.0500");
        assert_eq!(format_real(2.0, &g).text(SciStyle::E), "2.00");
        assert_eq!(format_real(0.0, &g).text(SciStyle::E), "0.00");
    }

    #[test]
    fn exact_numbers() {
        let f = NumFormat::default();
        let q = |n: i64, d: i64| Number::Exact(Q::new(n.into(), d.into()));
        // 46/125 = 0.368 exactly; 171/395 is not a finite decimal.
        let Spelled::Decimal(t) = q(46, 125).spell(&f) else { panic!() };
        assert_eq!(t.text(SciStyle::E), "0.368");
        assert_eq!(
            q(-171, 395).spell(&f),
            Spelled::Fraction { negative: true, num: "171".into(), den: "395".into() }
        );
        // With digits, exact values round: 1/3 to four places is 0.3333.
        let Spelled::Decimal(t) = q(1, 3).spell(&NumFormat::decimals(4)) else { panic!() };
        assert_eq!(t.text(SciStyle::E), "0.3333");
    }
}
