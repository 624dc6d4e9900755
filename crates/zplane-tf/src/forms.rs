//! The polynomial form of a transfer function, `num/den` in descending
//! powers, in plain text and LaTeX. The other forms are views in their own
//! modules: [`zinv`](crate::zinv) (`1.867 z^-1/(1 - z^-1)`), [`zpk`](crate::zpk)
//! (`2.7010 (z - 0.8805)/(z - 1)`) and [`bode`](crate::bode)
//! (`7.3168e-05 · w (w/10000 - 1)/(...)`).
//!
//! Both render from the presentation tree ([`Tf::to_expr`]): plain text
//! parenthesises a numerator or denominator of more than one term and omits
//! a denominator equal to 1; the formatter's precision (`{:.4}`) is a number
//! of decimal places for every coefficient, as for polynomials.

use std::fmt;

use zplane_poly::expr::{Digits, Expr, NumFormat};
use zplane_poly::{FieldCoeff, Poly};

use crate::domain::Domain;
use crate::tf::Tf;

impl<D: Domain, C: FieldCoeff> Tf<D, C> {
    /// The polynomial form as a presentation tree: `num/den`, or the
    /// numerator alone over 1.
    ///
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::{Q, expr::NumFormat};
    /// let g = Tf::<Z, Q>::parse("0.1903/(z - 0.9048)", Z::new(0.1)).unwrap();
    /// let e = g.to_expr();
    /// assert_eq!(e.text(&NumFormat::default()), "0.1903/(z - 0.9048)");
    /// assert!(e.mathml(&NumFormat::default()).starts_with("<mfrac><mn>0.1903</mn>"));
    /// ```
    #[must_use]
    pub fn to_expr(&self) -> Expr {
        if self.den.is_one_poly() {
            return self.num.to_expr();
        }
        Expr::frac(self.num.to_expr(), self.den.to_expr())
    }
}

/// The number format of a formatter's precision (decimal places).
pub(crate) fn format_of(f: &fmt::Formatter<'_>) -> NumFormat {
    NumFormat::with_digits(f.precision().map(Digits::Decimals))
}

impl<D: Domain, C: FieldCoeff> fmt::Display for Tf<D, C> {
    /// The polynomial form: `(0.5z^2 - 0.5z)/(z^2 - 0.9524z + 0.4524)`; a
    /// coefficient that is a fraction of parameters is spaced as it prints
    /// alone, the ratio's own slash not (`(1 / Lp)/(s + Rp / Lp)`, the text
    /// of [`Expr::text_ratio`], as [`AnyTf`](crate::any::AnyTf) prints).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_expr().text_ratio(&format_of(f)))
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
///
/// # Examples
/// ```
/// use zplane_tf::{Tf, S};
/// use zplane_poly::Q;
/// let g: Tf<S, Q> = "(s + 2)/(s^2 + 0.5)".parse().unwrap();
/// assert_eq!(g.latex().to_string(), "\\frac{s + 2}{s^{2} + 0.5}");
/// // The precision is a number of decimal places, as in plain text; a value
/// // that rounds to an integer prints as one.
/// assert_eq!(format!("{:.2}", g.latex()), "\\frac{s + 2}{s^{2} + 0.50}");
/// ```
pub struct TfLatex<'a, D, C>(&'a Tf<D, C>);

impl<D: Domain, C: FieldCoeff> fmt::Display for TfLatex<'_, D, C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0.to_expr().latex(&format_of(f)))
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
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Q;
    /// let g: Tf<S, Q> = "1/(3s + 1)".parse().unwrap();
    /// // 1/(3s + 1) = (1/3)/(s + 1/3); 1/3 is no finite decimal.
    /// assert_eq!(g.to_latex(), "\\frac{\\frac{1}{3}}{s + \\frac{1}{3}}");
    /// ```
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
        assert_eq!(g.to_string(), "1/3 s + 2/3");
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
