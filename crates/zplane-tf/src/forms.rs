//! The polynomial form of a transfer function, `num/den` in descending
//! powers, in plain text and LaTeX. The other forms are views in their own
//! modules: [`zinv`](crate::zinv) (`1.867 z^-1/(1 - z^-1)`), [`zpk`](crate::zpk)
//! (`2.7010 (z - 0.8805)/(z - 1)`) and [`bode`](crate::bode)
//! (`7.3168e-05 · w (w/10000 - 1)/(...)`).
//!
//! Plain text parenthesises a numerator or denominator of more than one term
//! and omits a denominator equal to 1; the formatter's precision (`{:.4}`) is
//! passed to every coefficient, as for polynomials (decimal places).

use std::fmt;

use zplane_poly::{FieldCoeff, Poly};

use crate::domain::Domain;
use crate::tf::Tf;

/// Whether a polynomial prints as more than one term.
pub(crate) fn is_compound<C: FieldCoeff>(p: &Poly<C>) -> bool {
    let terms = p.coeffs().iter().filter(|a| !a.is_zero()).count();
    // A single term prints its own parentheses around a compound coefficient.
    terms > 1
}

impl<D: Domain, C: FieldCoeff> fmt::Display for Tf<D, C> {
    /// The polynomial form: `(0.5z^2 - 0.5z)/(z^2 - 0.9524z + 0.4524)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (n, d) = (&self.num, &self.den);
        let paren_num = is_compound(n) && !d.is_one_poly();
        if paren_num {
            f.write_str("(")?;
        }
        fmt::Display::fmt(n, f)?;
        if paren_num {
            f.write_str(")")?;
        }
        if d.is_one_poly() {
            return Ok(());
        }
        f.write_str("/")?;
        if is_compound(d) {
            f.write_str("(")?;
            fmt::Display::fmt(d, f)?;
            f.write_str(")")
        } else {
            fmt::Display::fmt(d, f)
        }
    }
}

/// Whether a polynomial is the constant 1.
pub(crate) trait IsOnePoly {
    fn is_one_poly(&self) -> bool;
}

impl<C: FieldCoeff> IsOnePoly for Poly<C> {
    fn is_one_poly(&self) -> bool {
        self.degree() == Some(0) && self.leading_coeff().is_one()
    }
}

/// The LaTeX form of a transfer function, from [`Tf::latex`].
pub struct TfLatex<'a, D, C>(&'a Tf<D, C>);

impl<D: Domain, C: FieldCoeff> fmt::Display for TfLatex<'_, D, C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let g = self.0;
        if g.den.is_one_poly() {
            return fmt::Display::fmt(&g.num.latex(), f);
        }
        f.write_str("\\frac{")?;
        fmt::Display::fmt(&g.num.latex(), f)?;
        f.write_str("}{")?;
        fmt::Display::fmt(&g.den.latex(), f)?;
        f.write_str("}")
    }
}

impl<D: Domain, C: FieldCoeff> Tf<D, C> {
    /// The LaTeX polynomial form as a display adapter (`\frac{..}{..}`).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("0.1903/(z - 0.9048)", Z::new(0.1)).unwrap();
    /// assert_eq!(g.latex().to_string(), "\\frac{0.1903}{z - 0.9048}");
    /// ```
    #[must_use]
    pub fn latex(&self) -> TfLatex<'_, D, C> {
        TfLatex(self)
    }

    /// The LaTeX polynomial form as a string.
    #[must_use]
    pub fn to_latex(&self) -> String {
        self.latex().to_string()
    }
}

#[cfg(test)]
mod tests {
    use crate::domain::{S, Z};
    use crate::tf::Tf;
    use zplane_poly::{Poly, Q};

    #[test]
    fn plain_and_latex_levels() {
        let g = Tf::<Z, Q>::parse("z(z-1)/((z-0.9)(z-1) + z^2)", Z::new(0.1)).unwrap();
        assert_eq!(g.to_string(), "(0.5z^2 - 0.5z)/(z^2 - 0.95z + 0.45)");
        let g: Tf<S, Q> = "(s+2)/3".parse().unwrap();
        assert_eq!(g.to_string(), "1/3s + 2/3");
        let g = Tf::new(Poly::from_descending([1.0, 0.0]), Poly::from_descending([1.0, 2.0]), S);
        assert_eq!(g.to_string(), "s/(s + 2)");
        assert_eq!(g.to_latex(), "\\frac{s}{s + 2}");
        assert_eq!(
            format!(
                "{:.2}",
                Tf::new(Poly::constant(1.0 / 3.0), Poly::from_descending([1.0, 0.5]), S)
            ),
            "0.33/(s + 0.50)"
        );
    }
}
