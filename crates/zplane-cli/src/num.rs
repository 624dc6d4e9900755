//! Numbers for people: rounded to six significant digits, exact values as
//! the library prints them.

use zplane::poly::{Complex64, Q, coeff::q_to_string};

/// Significant digits of the plain (human) output.
const DIGITS: i32 = 6;

/// A real number to six significant digits, without trailing zeros; very
/// small or large magnitudes in scientific notation (`1.867e-4`).
pub(crate) fn real(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    if x == 0.0 {
        return "0".to_string();
    }
    let mag = x.abs().log10().floor() as i32;
    let s = if (-3..9).contains(&mag) {
        let decimals = (DIGITS - 1 - mag).max(0) as usize;
        trim(&format!("{x:.decimals$}"))
    } else {
        let s = format!("{:.*e}", (DIGITS - 1) as usize, x);
        match s.split_once('e') {
            Some((m, e)) => format!("{}e{e}", trim(m)),
            None => s,
        }
    };
    if s == "-0" { "0".to_string() } else { s }
}

fn trim(s: &str) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s.to_string()
    }
}

/// A complex number as `0.2 + 0.4j`, `0.5j` or `2`.
pub(crate) fn complex(z: Complex64) -> String {
    let (re, im) = (real(z.re), real(z.im.abs()));
    if im == "0" {
        return re;
    }
    let sign = if z.im < 0.0 { "-" } else { "+" };
    if re == "0" {
        return if z.im < 0.0 { format!("-{im}j") } else { format!("{im}j") };
    }
    format!("{re} {sign} {im}j")
}

/// An exact rational as the library prints it (`0.368`, `171/395`).
pub(crate) fn exact(q: &Q) -> String {
    q_to_string(q)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounds_to_six_significant_digits() {
        // Zeros of z^2 - z + 0.02 (golden 002.4.3.11.zeros: 0.9795831523, 0.02041684767).
        assert_eq!(real(0.9795831523), "0.979583");
        assert_eq!(real(0.02041684767), "0.0204168");
        assert_eq!(real(2.0), "2");
        assert_eq!(real(-0.0), "0");
        assert_eq!(real(2406.49934), "2406.5");
        assert_eq!(real(1.867e-4), "1.867e-4");
        assert_eq!(real(-3.0e12), "-3e12");
    }

    #[test]
    fn complex_forms() {
        assert_eq!(complex(Complex64::new(0.2, 0.4)), "0.2 + 0.4j");
        assert_eq!(complex(Complex64::new(0.2, -0.4)), "0.2 - 0.4j");
        assert_eq!(complex(Complex64::new(0.0, -0.5)), "-0.5j");
        assert_eq!(complex(Complex64::new(-1.0, 1e-30)), "-1 + 1e-30j");
    }
}
