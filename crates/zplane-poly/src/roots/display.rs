//! Plain-text display of roots and lists of roots.

use std::collections::HashMap;
use std::fmt;

use super::{C64, Root};
use crate::expr::{ComplexStyle, Digits, Expr, NumFormat, SciStyle};

/// The significant digits that tell any two different doubles apart (the
/// shortest round-trip form of an `f64` never needs more).
///
/// ```
/// use zplane_poly::expr::{format_real, NumFormat, SciStyle};
/// use zplane_poly::roots::ROUND_TRIP_DIGITS;
/// // 0.1 + 0.2 is the double 0.30000000000000004, 0.3 another one.
/// let f = NumFormat::significant(ROUND_TRIP_DIGITS);
/// assert_eq!(format_real(0.1 + 0.2, &f).text(SciStyle::Short), "0.30000000000000004");
/// assert_ne!(0.1 + 0.2, 0.3);
/// ```
pub const ROUND_TRIP_DIGITS: usize = 17;

/// The texts of `values`, each written by `text` in a format, such that
/// values which differ never print alike: starting from `base`, each set of
/// values printing alike is written with the fewest more significant digits,
/// up to [`ROUND_TRIP_DIGITS`], at which its different values print
/// differently. Values that are equal (`==`) still print alike; say so
/// where that matters. Only a `base` of [`Digits::Significant`] gets more
/// digits: a number of decimal places asked for, or the shortest
/// round-trip form (`digits: None`, already distinct), is kept as given.
///
/// The rule is exact for any `text` whose output at 17 significant digits
/// is one-to-one on the values (as the tree's real and complex numbers
/// are); the loop ends after at most `17 - n` rounds for `n` base digits.
///
/// # Examples
/// `1 + 1e-7` and `1 + 2e-7` both print `1` at six digits; seven digits
/// round both to `1.000000` = `1`, eight tell them apart. `0.5` and the two
/// equal values keep six digits.
/// ```
/// use zplane_poly::expr::{format_real, NumFormat, SciStyle};
/// use zplane_poly::roots::distinct_texts;
/// let v = [1.0 + 1e-7, 1.0 + 2e-7, 0.5, 0.25, 0.25];
/// let t = distinct_texts(&v, &NumFormat::significant(6), |x, f| {
///     format_real(*x, f).text(SciStyle::Short)
/// });
/// assert_eq!(t, ["1.0000001", "1.0000002", "0.5", "0.25", "0.25"]);
/// ```
#[must_use]
pub fn distinct_texts<T: PartialEq>(
    values: &[T],
    base: &NumFormat,
    text: impl Fn(&T, &NumFormat) -> String,
) -> Vec<String> {
    let Some(Digits::Significant(n)) = base.digits else {
        return values.iter().map(|v| text(v, base)).collect();
    };
    let with = |d: usize| NumFormat { digits: Some(Digits::Significant(d)), ..*base };
    let mut digits = vec![n; values.len()];
    loop {
        let texts: Vec<String> =
            values.iter().zip(&digits).map(|(v, &d)| text(v, &with(d))).collect();
        let mut alike: HashMap<&str, Vec<usize>> = HashMap::new();
        for (i, t) in texts.iter().enumerate() {
            alike.entry(t.as_str()).or_default().push(i);
        }
        let mut more = Vec::new();
        for group in alike.values() {
            for &i in group {
                let differs = group.iter().any(|&j| values[j] != values[i]);
                if differs && digits[i] < ROUND_TRIP_DIGITS.max(n) {
                    more.push(i);
                }
            }
        }
        if more.is_empty() {
            return texts;
        }
        for i in more {
            digits[i] += 1;
        }
    }
}

/// Complex numbers through the tree's complex node in `style`, told apart
/// by [`distinct_texts`]: different values never print alike.
///
/// # Examples
/// Conjugates whose imaginary parts differ past six digits, and `1` and the
/// next double above it, `1 + 2^-52` = `1.0000000000000002` (seventeen
/// digits).
/// ```
/// use zplane_poly::Complex64;
/// use zplane_poly::expr::{ComplexStyle, NumFormat};
/// use zplane_poly::roots::distinct_complexes;
/// let z = |re: f64, im: f64| Complex64::new(re, im);
/// let v = [z(0.2, 0.4 + 3e-9), z(0.2, 0.4), z(1.0, 0.0), z(1.0 + f64::EPSILON, 0.0)];
/// let t = distinct_complexes(&v, ComplexStyle::Spaced, &NumFormat::significant(6));
/// assert_eq!(t, ["0.2 + 0.400000003j", "0.2 + 0.4j", "1", "1.0000000000000002"]);
/// ```
#[must_use]
pub fn distinct_complexes(values: &[C64], style: ComplexStyle, base: &NumFormat) -> Vec<String> {
    distinct_texts(values, base, |z, f| Expr::complex_with(z.re, z.im, style).text(f))
}

/// The number format of a root: six significant digits without trailing
/// zeros, fixed point for `1e-5 <= |x| < 1e16` and `1.23457e-7` outside;
/// with the formatter's precision, that many decimal places.
pub(crate) fn root_format(f: &fmt::Formatter<'_>) -> NumFormat {
    match f.precision() {
        Some(p) => NumFormat::decimals(p),
        None => NumFormat {
            digits: Some(Digits::Significant(6)),
            sci: SciStyle::Short,
            fixed: (-5, 16),
            trim_mantissa: false,
            keep_zeros: false,
        },
    }
}

/// Writes `z` through the complex node of the tree in `style` under
/// [`root_format`]: `0.2 + 0.4j`, `-0.5j`, `0.2 ± 0.4j`.
pub(crate) fn fmt_complex(z: C64, style: ComplexStyle, f: &mut fmt::Formatter<'_>) -> fmt::Result {
    f.write_str(&Expr::complex_with(z.re, z.im, style).text(&root_format(f)))
}

impl fmt::Display for Root {
    /// `0.2 + 0.4j`, with ` (×m)` for a multiple root; six significant digits
    /// unless the formatter asks for a precision.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt_complex(self.value, ComplexStyle::Spaced, f)?;
        if self.multiplicity > 1 {
            write!(f, " (×{})", self.multiplicity)?;
        }
        Ok(())
    }
}

/// A display adapter for a list of roots that writes conjugate pairs once as
/// `a ± bj`; see [`display_roots`].
///
/// ```
/// use zplane_poly::roots::display_roots;
/// use zplane_poly::{Poly, Q};
/// // (z - 2)(z^2 - 0.4z + 0.2): 2 and 0.2 ± 0.4j; to two places, 2 prints as 2.
/// let d: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
/// let r = d.roots().unwrap();
/// assert_eq!(display_roots(&r).to_string(), "2, 0.2 ± 0.4j");
/// assert_eq!(format!("{:.2}", display_roots(&r)), "2, 0.20 ± 0.40j");
/// ```
#[derive(Debug, Clone, Copy)]
pub struct RootsDisplay<'a>(&'a [Root]);

/// Displays a list of roots, joining exact conjugate pairs: `2, 0.2 ± 0.4j`.
///
/// # Examples
/// ```
/// use zplane_poly::{roots::display_roots, Poly};
/// let p = Poly::from_descending([1.0, -2.0, 1.25]);
/// assert_eq!(display_roots(&p.roots().unwrap()).to_string(), "1 ± 0.5j");
/// ```
/// Different roots never print alike: `1 + 1e-7` and `1 + 2e-7` get the
/// eight digits that tell them apart, `0.5` keeps six.
/// ```
/// use zplane_poly::{roots::{display_roots, Root}, Complex64};
/// let root = |x: f64| Root { value: Complex64::new(x, 0.0), multiplicity: 1 };
/// let r = [root(1.0 + 2e-7), root(1.0 + 1e-7), root(0.5)];
/// assert_eq!(display_roots(&r).to_string(), "1.0000002, 1.0000001, 0.5");
/// ```
#[must_use]
pub fn display_roots(roots: &[Root]) -> RootsDisplay<'_> {
    RootsDisplay(roots)
}

impl fmt::Display for RootsDisplay<'_> {
    /// The roots in order, a conjugate pair (same multiplicity) once as
    /// `a ± bj`, with ` (×m)` for a multiple root; six significant digits,
    /// more where different roots would print alike ([`distinct_texts`]),
    /// unless the formatter asks for a precision.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let r = self.0;
        let mut used = vec![false; r.len()];
        // (value, written as a conjugate pair, multiplicity) per item.
        let mut items: Vec<(C64, bool, usize)> = Vec::new();
        for i in 0..r.len() {
            if used[i] {
                continue;
            }
            used[i] = true;
            let z = r[i].value;
            let partner = (z.im > 0.0)
                .then(|| {
                    (i + 1..r.len()).find(|&j| {
                        !used[j] && r[j].value == z.conj() && r[j].multiplicity == r[i].multiplicity
                    })
                })
                .flatten();
            if let Some(j) = partner {
                used[j] = true;
            }
            items.push((z, partner.is_some(), r[i].multiplicity));
        }
        let texts = distinct_texts(&items, &root_format(f), |&(z, pair, m), nf| {
            let style = if pair { ComplexStyle::Conjugates } else { ComplexStyle::Spaced };
            let t = Expr::complex_with(z.re, z.im, style).text(nf);
            if m > 1 { format!("{t} (×{m})") } else { t }
        });
        f.write_str(&texts.join(", "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn root(re: f64, im: f64, multiplicity: usize) -> Root {
        Root { value: C64::new(re, im), multiplicity }
    }

    #[test]
    fn conjugate_pairs_that_print_alike_get_more_digits() {
        // 0.2 ± 0.4000001j and 0.2 ± 0.4j: alike at six digits, told apart
        // at seven (0.4000001 has seven significant digits).
        let r = [root(0.2, 0.4000001, 1), root(0.2, 0.4, 1), root(0.2, -0.4, 1)];
        let r = [r[0], r[1], r[2], root(0.2, -0.4000001, 1)];
        assert_eq!(display_roots(&r).to_string(), "0.2 ± 0.4000001j, 0.2 ± 0.4j");
        // A precision asked for is kept: two places print both pairs alike.
        assert_eq!(format!("{:.2}", display_roots(&r)), "0.20 ± 0.40j, 0.20 ± 0.40j");
    }

    #[test]
    fn multiplicities_and_equal_values_keep_six_digits() {
        // 1 (×2) and 1 + 1e-10 (×2) print alike up to ten digits, eleven
        // tell them apart (1.0000000001); the simple root 1 differs from
        // both by its missing suffix and keeps six digits.
        let r = [root(1.0, 0.0, 2), root(1.0, 0.0, 1), root(1.0 + 1e-10, 0.0, 2)];
        assert_eq!(display_roots(&r).to_string(), "1 (×2), 1, 1.0000000001 (×2)");
    }
}
