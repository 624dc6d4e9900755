//! Plain-text display of roots and lists of roots.

use std::fmt;

use super::{C64, Root};
use crate::expr::{ComplexStyle, Digits, Expr, NumFormat, SciStyle, format_real};

/// The number format of a root: six significant digits without trailing
/// zeros, fixed point for `1e-5 <= |x| < 1e16` and `1.23457e-7` outside;
/// with the formatter's precision, that many decimal places.
fn root_format(f: &fmt::Formatter<'_>) -> NumFormat {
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

/// Writes one real number of a root or a partial fraction through the one
/// number formatter ([`format_real`] under [`root_format`]).
pub(crate) fn fmt_num(x: f64, f: &mut fmt::Formatter<'_>) -> fmt::Result {
    f.write_str(&format_real(x, &root_format(f)).text(SciStyle::Short))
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
#[must_use]
pub fn display_roots(roots: &[Root]) -> RootsDisplay<'_> {
    RootsDisplay(roots)
}

impl fmt::Display for RootsDisplay<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let r = self.0;
        let mut used = vec![false; r.len()];
        let mut first = true;
        for i in 0..r.len() {
            if used[i] {
                continue;
            }
            used[i] = true;
            if !first {
                f.write_str(", ")?;
            }
            first = false;
            let z = r[i].value;
            let partner = (z.im > 0.0)
                .then(|| {
                    (i + 1..r.len()).find(|&j| {
                        !used[j] && r[j].value == z.conj() && r[j].multiplicity == r[i].multiplicity
                    })
                })
                .flatten();
            match partner {
                Some(j) => {
                    used[j] = true;
                    fmt_complex(z, ComplexStyle::Conjugates, f)?;
                    if r[i].multiplicity > 1 {
                        write!(f, " (×{})", r[i].multiplicity)?;
                    }
                }
                None => fmt::Display::fmt(&r[i], f)?,
            }
        }
        Ok(())
    }
}
