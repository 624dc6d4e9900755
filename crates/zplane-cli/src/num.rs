//! Numbers for people: rounded to six significant digits, exact values as
//! the library prints them.

use zplane::poly::expr::{ComplexStyle, Expr, NumFormat, SciStyle, format_real};
use zplane::poly::{Complex64, Q, coeff::q_to_string};

/// Significant digits of the plain (human) output.
const DIGITS: usize = 6;

/// The style of the plain (human) output: six significant digits, without
/// trailing zeros; very small or large magnitudes in scientific notation
/// (`1.867e-4`): fixed point for `1e-3 ≤ |x| < 1e9` of the value as rounded.
/// One style of the one number formatter, [`format_real`].
pub(crate) fn format() -> NumFormat {
    NumFormat {
        sci: SciStyle::Short,
        fixed: (-3, 9),
        trim_mantissa: true,
        ..NumFormat::significant(DIGITS)
    }
}

/// A real number in the style of [`format`].
pub(crate) fn real(x: f64) -> String {
    format_real(x, &format()).text(SciStyle::Short)
}

/// A complex number as `0.2 + 0.4j`, `-0.5j` or `2`: the library's complex
/// node in its spaced style, in the style of [`format`].
pub(crate) fn complex(z: Complex64) -> String {
    Expr::complex_with(z.re, z.im, ComplexStyle::Spaced).text(&format())
}

/// Complex numbers as [`complex`] writes them, except that values which
/// differ but would print alike get the fewest more digits that tell them
/// apart: the library's one rule,
/// [`zplane::poly::roots::distinct_complexes`]. Values that are the same
/// double still print alike; the caller says so where that matters.
pub(crate) fn distinct_complexes(values: &[Complex64]) -> Vec<String> {
    zplane::poly::roots::distinct_complexes(values, ComplexStyle::Spaced, &format())
}

/// For each value, whether another value of the list is the same double
/// (`==` on both parts): rows no number of digits tells apart.
pub(crate) fn same_doubles(values: &[Complex64]) -> Vec<bool> {
    (0..values.len())
        .map(|i| values.iter().enumerate().any(|(j, v)| j != i && *v == values[i]))
        .collect()
}

/// A complex number and its conjugate, `-0.25 ± 0.968246j` (a real number
/// alone): the library's complex node in its conjugate-pair style.
pub(crate) fn conjugates(z: Complex64) -> String {
    Expr::complex_with(z.re, z.im.abs(), ComplexStyle::Conjugates).text(&format())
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
        // The range is that of the rounded value: 999999999.7 rounds to
        // 1.00000e9 and prints 1e9, 0.00099999996 rounds to 0.001.
        assert_eq!(real(999_999_999.7), "1e9");
        assert_eq!(real(0.000_999_999_96), "0.001");
        assert_eq!(real(f64::NEG_INFINITY), "-inf");
    }

    #[test]
    fn complex_forms() {
        assert_eq!(complex(Complex64::new(0.2, 0.4)), "0.2 + 0.4j");
        assert_eq!(complex(Complex64::new(0.2, -0.4)), "0.2 - 0.4j");
        assert_eq!(complex(Complex64::new(0.0, -0.5)), "-0.5j");
        assert_eq!(complex(Complex64::new(-1.0, 1e-30)), "-1 + 1e-30j");
        assert_eq!(complex(Complex64::new(2.0, 0.0)), "2");
        assert_eq!(complex(Complex64::new(0.0, 1.0)), "1j");
    }

    #[test]
    fn values_that_print_alike_get_the_digits_that_tell_them_apart() {
        // 1 + 1e-7 and 1 + 2e-7 both print 1 at six digits; at eight they
        // are 1.0000001 and 1.0000002 (seven digits round both to 1).
        // 0.5 keeps its six digits, and so do the two equal values.
        let z = |re: f64, im: f64| Complex64::new(re, im);
        let v = [z(1.0 + 1e-7, 0.0), z(1.0 + 2e-7, 0.0), z(0.5, 0.0), z(0.25, 0.0), z(0.25, 0.0)];
        assert_eq!(distinct_complexes(&v), ["1.0000001", "1.0000002", "0.5", "0.25", "0.25"]);
        // Conjugates whose imaginary parts differ only past six digits, and
        // 1 and the next double above it, 1 + 2^-52 = 1.0000000000000002
        // (seventeen digits).
        let v = [z(0.2, 0.4 + 3e-9), z(0.2, 0.4), z(1.0, 0.0), z(1.0 + f64::EPSILON, 0.0)];
        let t = distinct_complexes(&v);
        assert_eq!(t, ["0.2 + 0.400000003j", "0.2 + 0.4j", "1", "1.0000000000000002"]);
        // Rows not alike are as complex() writes them.
        let v = [z(0.2, 0.4), z(0.2, -0.4)];
        assert_eq!(distinct_complexes(&v), [complex(v[0]), complex(v[1])]);
    }

    #[test]
    fn same_doubles_are_the_equal_values() {
        // 1 and 1 + 1e-20 are both the double 1.0 (1e-20 < 2^-53, half an
        // ulp of 1); 1 + 2^-52 is the next double.
        let z = |re: f64| Complex64::new(re, 0.0);
        let v = [z(1.0), z(1.0 + 1e-20), z(1.0 + f64::EPSILON), z(0.5)];
        assert_eq!(same_doubles(&v), [true, true, false, false]);
    }

    #[test]
    fn conjugate_pairs() {
        // The closed-loop poles of 1/(s(s + 0.5)) under unity feedback:
        // s^2 + 0.5s + 1 = 0, s = -0.25 ± j sqrt(15)/4 = -0.25 ± 0.968246j (by hand).
        let z = Complex64::new(-0.25, -(15f64.sqrt()) / 4.0);
        assert_eq!(conjugates(z), "-0.25 ± 0.968246j");
        assert_eq!(conjugates(Complex64::new(-0.5, 0.0)), "-0.5");
    }
}
