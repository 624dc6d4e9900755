//! Printed numbers: every float zplane-poly turns into text goes through the
//! one formatter, `expr::format_real`. The expected spellings are worked by
//! hand in the comments (decimal rounding, half to even at the last digit).

use std::fmt;

use num_complex::Complex64;
use zplane_poly::parse::parse_ratio_q;
use zplane_poly::{Coeff, Poly, Q, Root};

fn root(re: f64, im: f64) -> Root {
    Root { value: Complex64::new(re, im), multiplicity: 1 }
}

/// A root prints six significant digits without trailing zeros, fixed point
/// for `1e-5 <= |x| < 1e16`; a precision is a number of decimal places.
#[test]
fn root_spellings() {
    let s = |x: f64| root(x, 0.0).to_string();
    // 1.234567e-7 to six digits: 1.23457e-7.
    assert_eq!(s(1.234567e-7), "1.23457e-7");
    // 123456.789 to six digits: 123457.
    assert_eq!(s(123456.789), "123457");
    // 1.2345678e-5 to six digits, in fixed point: 0.0000123457.
    assert_eq!(s(1.2345678e-5), "0.0000123457");
    // -2.5e20: scientific, the mantissa's six digits kept.
    assert_eq!(s(-2.5e20), "-2.50000e20");
    assert_eq!(s(-0.0), "0");
    // A mantissa that rounds to an integer drops its zeros (it printed
    // `1.00000e-7` before the formatter was shared).
    assert_eq!(s(1e-7), "1e-7");
    // 9.9999996e-6 rounds to 1.00000e-5, which is in the fixed range: the
    // range is judged on the rounded value (before: `1.00000e-5`).
    assert_eq!(s(9.9999996e-6), "0.00001");
    // Three places: 2 rounds to an integer and prints as one (before:
    // `2.000`); -1e-9 rounds to zero and prints without a sign (before: `-0.00`).
    assert_eq!(format!("{:.3}", root(2.0, 0.0)), "2");
    assert_eq!(format!("{:.3}", root(0.2, 0.4)), "0.200 + 0.400j");
    assert_eq!(format!("{:.2}", root(-1e-9, 0.0)), "0");
}

struct Plain<'a, C>(&'a C);
impl<C: Coeff> fmt::Display for Plain<'_, C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.fmt_plain(f)
    }
}
struct Latex<'a, C>(&'a C);
impl<C: Coeff> fmt::Display for Latex<'_, C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.fmt_latex(f)
    }
}

/// A number kind's `fmt_plain` and `fmt_latex` print a value alone as the
/// polynomial printer prints it as a constant term, with and without a
/// precision.
#[test]
fn coefficients_print_alone_as_in_a_polynomial() {
    let xs = [0.5, -2.4, 1e-7, -3.2e-9, 1e20, 0.1 + 0.2, 1.0 / 3.0, 12.0];
    for x in xs {
        let p = Poly::constant(x);
        assert_eq!(Plain(&x).to_string(), p.to_string(), "{x:e}");
        assert_eq!(format!("{:.4}", Plain(&x)), format!("{p:.4}"), "{x:e}");
        assert_eq!(Latex(&x).to_string(), p.to_latex(), "{x:e}");
    }
    for q in ["46/125", "-171/395", "1/3", "-2"] {
        let q: Q = q.parse().unwrap();
        let p = Poly::constant(q.clone());
        assert_eq!(Plain(&q).to_string(), p.to_string(), "{q}");
        assert_eq!(format!("{:.4}", Plain(&q)), format!("{p:.4}"), "{q}");
        assert_eq!(Latex(&q).to_string(), p.to_latex(), "{q}");
    }
    // Worked spellings: 1e-7 is below 1e-4, so scientific; 1/3 to four
    // places is 0.3333; -171/395 in LaTeX is a negative fraction.
    assert_eq!(Plain(&1e-7).to_string(), "1e-7");
    assert_eq!(format!("{:.4}", Plain(&q_of("1/3"))), "0.3333");
    assert_eq!(Latex(&q_of("-171/395")).to_string(), "-\\frac{171}{395}");
    // A complex value alone is the sum it is (before: in parentheses).
    assert_eq!(Plain(&Complex64::new(0.2, -0.4)).to_string(), "0.2 - 0.4j");
}

fn q_of(s: &str) -> Q {
    s.parse().unwrap()
}

/// The parser's work-limit message gives its estimate in two significant
/// digits, always scientific.
#[test]
fn work_limit_estimate_spelling() {
    let e = parse_ratio_q("(z + 1)^1500").unwrap_err();
    let m = &e.message;
    let n = m.split("about ").nth(1).and_then(|t| t.split(' ').next()).unwrap();
    let (mant, exp) = n.split_once('e').unwrap();
    assert!(exp.parse::<u32>().unwrap() >= 7, "{m}");
    assert!(mant.len() == 1 || (mant.len() == 3 && &mant[1..2] == "."), "{m}");
}
