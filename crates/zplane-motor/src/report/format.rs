//! Numbers and values as text: significant digits, scientific notation, and
//! the plain and HTML forms of a [`Value`].

use crate::Value;

/// Significant digits of every value the report, the text table and the
/// JSON `text` fields print (the golden file's tolerance is 1e-6 relative;
/// ten digits show every digit that can matter).
pub const DIGITS: usize = 10;

/// `x` with `sig` significant digits, trailing zeros dropped; scientific
/// notation (`1.866666667e-4`) outside `1e-3 ≤ |x| < 1e7`.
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
    if !x.is_finite() {
        return format!("{x}");
    }
    if x == 0.0 {
        return "0".to_string();
    }
    let sig = sig.clamp(1, 17);
    let s = format!("{:.*e}", sig - 1, x);
    // `s` is "d.ddde±x"; read the exponent after rounding.
    let (mantissa, exp) = s.split_once('e').unwrap_or((&s, "0"));
    let exp: i32 = exp.parse().unwrap_or(0);
    if (-3..7).contains(&exp) {
        let decimals = (sig as i32 - 1 - exp).max(0) as usize;
        trim(&format!("{x:.decimals$}"))
    } else {
        format!("{}e{exp}", trim(mantissa))
    }
}

fn trim(s: &str) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s.to_string()
    }
}

/// How many samples of a series the plain and HTML forms show.
const SERIES_SHOWN: usize = 6;

/// A value as plain text: a number, `a ± bj`, a coefficient list
/// `[1, -1.874658533, 0.8860957781] (z)`, or the first samples of a series.
///
/// ```
/// use zplane_motor::{report::format_value, Value};
/// assert_eq!(format_value(&Value::Real(0.8860957781)), "0.8860957781");
/// assert_eq!(format_value(&Value::Complex { re: 0.5, im: -0.25 }), "0.5 - 0.25j");
/// let c = Value::Coeffs { var: "z", values: vec![1.0, -0.5] };
/// assert_eq!(format_value(&c), "[1, -0.5] (z)");
/// assert_eq!(format_value(&Value::Series(vec![0.0, 0.5])), "[0, 0.5] (2 samples)");
/// ```
#[must_use]
pub fn format_value(v: &Value) -> String {
    let n = |x: f64| fmt_sig(x, DIGITS);
    match v {
        Value::Real(x) => n(*x),
        Value::Complex { re, im } => {
            let sign = if im.is_sign_negative() { '-' } else { '+' };
            format!("{} {sign} {}j", n(*re), n(im.abs()))
        }
        Value::Coeffs { var, values } => {
            let list: Vec<String> = values.iter().map(|x| n(*x)).collect();
            format!("[{}] ({var})", list.join(", "))
        }
        Value::Series(y) => {
            let list: Vec<String> = y.iter().take(SERIES_SHOWN).map(|x| n(*x)).collect();
            let more = if y.len() > SERIES_SHOWN { ", …" } else { "" };
            let s = if y.len() == 1 { "" } else { "s" };
            format!("[{}{more}] ({} sample{s})", list.join(", "), y.len())
        }
    }
}

/// A number as HTML: `1.866666667×10<sup>−4</sup>`, with a true minus sign.
#[must_use]
pub(crate) fn number_html(x: f64) -> String {
    let s = fmt_sig(x, DIGITS);
    let minus = |t: &str| t.replace('-', "−");
    match s.split_once('e') {
        Some((m, e)) => format!("{}×10<sup>{}</sup>", minus(m), minus(e)),
        None => minus(&s),
    }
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
            let var = crate::report::escape_html(var);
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
