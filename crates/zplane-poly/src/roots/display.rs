//! Plain-text display of roots and lists of roots.

use std::fmt;

use super::{C64, Root};

/// Writes one real number with six significant digits (or the formatter's
/// precision), without trailing zeros.
pub(crate) fn fmt_num(x: f64, f: &mut fmt::Formatter<'_>) -> fmt::Result {
    if let Some(p) = f.precision() {
        return write!(f, "{x:.p$}");
    }
    if x == 0.0 {
        return f.write_str("0");
    }
    let mag = x.abs().log10().floor() as i32;
    if !(-5..=15).contains(&mag) {
        return write!(f, "{x:.5e}");
    }
    let decimals = (5 - mag).max(0) as usize;
    let s = format!("{x:.decimals$}");
    let s =
        if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s };
    f.write_str(if s == "-0" { "0" } else { &s })
}

pub(super) fn fmt_complex(z: C64, f: &mut fmt::Formatter<'_>) -> fmt::Result {
    if z.im == 0.0 {
        return fmt_num(z.re, f);
    }
    if z.re == 0.0 {
        fmt_num(z.im, f)?;
        return f.write_str("j");
    }
    fmt_num(z.re, f)?;
    f.write_str(if z.im < 0.0 { " - " } else { " + " })?;
    fmt_num(z.im.abs(), f)?;
    f.write_str("j")
}

impl fmt::Display for Root {
    /// `0.2 + 0.4j`, with ` (×m)` for a multiple root; six significant digits
    /// unless the formatter asks for a precision.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt_complex(self.value, f)?;
        if self.multiplicity > 1 {
            write!(f, " (×{})", self.multiplicity)?;
        }
        Ok(())
    }
}

/// A display adapter for a list of roots that writes conjugate pairs once as
/// `a ± bj`; see [`display_roots`].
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
                    if z.re != 0.0 {
                        fmt_num(z.re, f)?;
                        f.write_str(" ± ")?;
                    } else {
                        f.write_str("±")?;
                    }
                    fmt_num(z.im, f)?;
                    f.write_str("j")?;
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
