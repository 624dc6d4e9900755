//! Numbers and values as text: significant digits, scientific notation, and
//! the plain and HTML forms of a [`Value`].

use zplane_poly::expr::{ComplexStyle, Expr, Fence, NumFormat, SciStyle, format_real};

use crate::Value;

/// Significant digits of every value the report, the text table and the
/// JSON `text` fields print (the golden file's tolerance is 1e-6 relative;
/// ten digits show every digit that can matter).
///
/// # Examples
/// ```
/// assert_eq!(zplane_motor::report::DIGITS, 10);
/// ```
pub const DIGITS: usize = 10;

/// The report's number style with `sig` significant digits: fixed point
/// for `1e-3 ≤ |x| < 1e7` (of the value as rounded), trailing zeros dropped,
/// the exponent spelled `e-4`; one style of the one formatter,
/// [`zplane_poly::expr::format_real`].
///
/// ```
/// use zplane_motor::report::number_format;
/// use zplane_poly::expr::{SciStyle, format_real};
/// assert_eq!(format_real(1.0 / 3.0, &number_format(4)).text(SciStyle::Short), "0.3333");
/// ```
#[must_use]
pub fn number_format(sig: usize) -> NumFormat {
    NumFormat {
        sci: SciStyle::Short,
        fixed: (-3, 7),
        trim_mantissa: true,
        ..NumFormat::significant(sig)
    }
}

/// `x` with `sig` significant digits, trailing zeros dropped; scientific
/// notation (`1.866666667e-4`) outside `1e-3 ≤ |x| < 1e7`
/// ([`number_format`]). The digits are Rust's correctly rounded ones (see
/// [`zplane_poly::expr::number`]).
///
/// ```
/// use zplane_motor::report::fmt_sig;
/// assert_eq!(fmt_sig(0.000186666666667, 4), "1.867e-4");
/// assert_eq!(fmt_sig(551.24946171, 7), "551.2495");
/// assert_eq!(fmt_sig(-2.0, 10), "-2");
/// assert_eq!(fmt_sig(267560.4913, 5), "267560");
/// assert_eq!(fmt_sig(f64::NAN, 5), "NaN");
/// ```
#[must_use]
pub fn fmt_sig(x: f64, sig: usize) -> String {
    format_real(x, &number_format(sig)).text(SciStyle::Short)
}

/// How many samples of a series the plain and HTML forms show.
const SERIES_SHOWN: usize = 6;

/// A value as plain text: a number, `a ± bj`, a coefficient list
/// `[1, -1.874658533, 0.8860957781] (z)`, or the first samples of a series.
///
/// The number, the complex number (spaced, `j`) and the list are nodes of
/// the presentation tree ([`zplane_poly::expr`]), rendered in the report's
/// style ([`number_format`] with [`DIGITS`] digits).
///
/// ```
/// use zplane_motor::{report::format_value, Value};
/// assert_eq!(format_value(&Value::Real(0.8860957781)), "0.8860957781");
/// assert_eq!(format_value(&Value::Complex { re: 0.5, im: -0.25 }), "0.5 - 0.25j");
/// // 1/3 + j/3 (0.3333333333 to ten digits by hand), and a pure imaginary value.
/// let p = Value::Complex { re: 1.0 / 3.0, im: 1.0 / 3.0 };
/// assert_eq!(format_value(&p), "0.3333333333 + 0.3333333333j");
/// assert_eq!(format_value(&Value::Complex { re: 0.0, im: 2e-5 }), "2e-5j");
/// let c = Value::Coeffs { var: "z", values: vec![1.0, -0.5] };
/// assert_eq!(format_value(&c), "[1, -0.5] (z)");
/// assert_eq!(format_value(&Value::Series(vec![0.0, 0.5])), "[0, 0.5] (2 samples)");
/// let long = Value::Series((0..8).map(f64::from).collect());
/// assert_eq!(format_value(&long), "[0, 1, 2, 3, 4, 5, …] (8 samples)");
/// ```
#[must_use]
pub fn format_value(v: &Value) -> String {
    let f = number_format(DIGITS);
    match v {
        Value::Real(x) => Expr::real(*x).text(&f),
        Value::Complex { re, im } => Expr::complex_with(*re, *im, ComplexStyle::Spaced).text(&f),
        Value::Coeffs { var, values } => {
            format!("{} ({var})", list_expr(values, false).text(&f))
        }
        Value::Series(y) => series_text(y, SERIES_SHOWN),
    }
}

/// The first `shown` samples of a series and how many there are:
/// `[0, 0.5, …] (8 samples)`.
pub(crate) fn series_text(y: &[f64], shown: usize) -> String {
    let list = list_expr(&y[..y.len().min(shown)], y.len() > shown);
    let s = if y.len() == 1 { "" } else { "s" };
    format!("{} ({} sample{s})", list.text(&number_format(DIGITS)), y.len())
}

/// `[1, -0.5]`, or `[1, -0.5, …]` when `more` follow: the numbers as a
/// bracketed list of the tree.
fn list_expr(values: &[f64], more: bool) -> Expr {
    let mut items: Vec<Expr> = values.iter().map(|x| Expr::real(*x)).collect();
    if more {
        items.push(Expr::Text("…".into()));
    }
    Expr::fenced(Fence::Bracket, Expr::List(items))
}

/// A number as HTML: `1.866666667×10<sup>−4</sup>`, with a true minus sign
/// ([`RealText::html`](zplane_poly::expr::RealText::html) of the report's
/// style).
#[must_use]
pub(crate) fn number_html(x: f64) -> String {
    format_real(x, &number_format(DIGITS)).html()
}

/// A value as HTML for a table cell.
pub(crate) fn value_html(v: &Value) -> String {
    match v {
        Value::Real(x) => number_html(*x),
        Value::Complex { re, im } => {
            let sign = if im.is_sign_negative() { '−' } else { '+' };
            format!("{} {sign} {}<i>j</i>", number_html(*re), number_html(im.abs()))
        }
        Value::Coeffs { var, values } => {
            let list: Vec<String> = values.iter().map(|x| number_html(*x)).collect();
            let var = zplane_poly::expr::escape_xml(var);
            format!(
                "[{}]<br><span class=\"hint\">coefficients of {var}, highest power first</span>",
                list.join(", ")
            )
        }
        Value::Series(y) => {
            let list: Vec<String> = y.iter().take(SERIES_SHOWN).map(|x| number_html(*x)).collect();
            let more = if y.len() > SERIES_SHOWN { ", …" } else { "" };
            format!(
                "[{}{more}]<br><span class=\"hint\">k = 0, 1, …; {} samples</span>",
                list.join(", "),
                y.len()
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn significant_digits() {
        assert_eq!(fmt_sig(0.04372064100, 10), "0.043720641");
        assert_eq!(fmt_sig(0.001, 10), "0.001");
        assert_eq!(fmt_sig(0.00099999, 3), "0.001");
        assert_eq!(fmt_sig(0.00099, 3), "9.9e-4");
        assert_eq!(fmt_sig(9_999_999.0, 3), "1e7");
        assert_eq!(fmt_sig(1_234_567.0, 10), "1234567");
        assert_eq!(fmt_sig(3.290816327e-6, 4), "3.291e-6");
        assert_eq!(fmt_sig(f64::INFINITY, 4), "inf");
    }

    #[test]
    fn html_numbers() {
        assert_eq!(number_html(-1.5e-5), "−1.5×10<sup>−5</sup>");
        assert_eq!(number_html(2.5), "2.5");
    }
}
