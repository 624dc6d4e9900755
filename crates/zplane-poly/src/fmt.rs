//! `Display`, `Debug` and LaTeX for polynomials.
//!
//! Plain text follows the textbook: descending powers, implicit products
//! (`2.4z^2`), zero terms and unit coefficients omitted, `- 3z` rather than
//! `+ -3z`. Exact rationals print as decimals when they are finite decimals
//! (`0.368`) and as fractions otherwise (`171/395`). A polynomial in `z^-1`
//! prints in ascending powers of `z^-1` (`1 - 2z^-1 + z^-2`), the way the seeds
//! write backward-shift forms. The formatter's precision (`{:.4}`) is passed to
//! every coefficient. Coefficients that are sums (symbolic ones) are
//! parenthesised when they multiply a power: `(K - 1.4)z`.

use std::fmt;

use crate::coeff::Coeff;
use crate::poly::{Poly, Var};

/// Writes `p` term by term; `coeff` writes one coefficient (plain or LaTeX).
fn write_poly<C: Coeff>(
    p: &Poly<C>,
    f: &mut fmt::Formatter<'_>,
    latex: bool,
    coeff: &dyn Fn(&C, &mut fmt::Formatter<'_>) -> fmt::Result,
) -> fmt::Result {
    if p.c.is_empty() {
        return f.write_str("0");
    }
    let order: Vec<usize> =
        if p.var == Var::ZInv { (0..p.c.len()).collect() } else { (0..p.c.len()).rev().collect() };
    let mut first = true;
    for k in order {
        let a = &p.c[k];
        if a.is_zero() {
            continue;
        }
        let paren = a.needs_parens();
        let neg = !paren && a.is_negative_display();
        let mag = if neg { -a.clone() } else { a.clone() };
        if first {
            if neg {
                f.write_str("-")?;
            }
        } else {
            f.write_str(if neg { " - " } else { " + " })?;
        }
        first = false;
        let pw = p.var.power(k, latex);
        if k == 0 {
            if paren {
                f.write_str("(")?;
                coeff(&mag, f)?;
                f.write_str(")")?;
            } else {
                coeff(&mag, f)?;
            }
            continue;
        }
        if !mag.is_one() {
            if paren {
                f.write_str("(")?;
                coeff(&mag, f)?;
                f.write_str(")")?;
            } else {
                coeff(&mag, f)?;
            }
            if latex {
                f.write_str(" ")?;
            }
        }
        f.write_str(&pw)?;
    }
    Ok(())
}

impl<C: Coeff> fmt::Display for Poly<C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_poly(self, f, false, &|a, f| a.fmt_plain(f))
    }
}

impl<C: Coeff> fmt::Debug for Poly<C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Poly({self})")
    }
}

/// A LaTeX display adapter, from [`Poly::latex`].
pub struct Latex<'a, C>(&'a Poly<C>);

impl<C: Coeff> fmt::Display for Latex<'_, C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_poly(self.0, f, true, &|a, f| a.fmt_latex(f))
    }
}

impl<C: Coeff> Poly<C> {
    /// The LaTeX form as a display adapter.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
    /// assert_eq!(p.latex().to_string(), "z^{3} - 2.4 z^{2} + z - 0.4");
    /// ```
    #[must_use]
    pub fn latex(&self) -> Latex<'_, C> {
        Latex(self)
    }

    /// The LaTeX form as a string.
    #[must_use]
    pub fn to_latex(&self) -> String {
        self.latex().to_string()
    }
}
