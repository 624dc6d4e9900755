//! The z^-1 form of a z-domain function, the way the seeds print it:
//! `1.867 z^-1/(1 - z^-1)`, `1.867e-04 z^-1 (1 + z^-1)/(1 - 2z^-1 + z^-2)`,
//! `22.8725 (1 - 0.8805z^-1)`.
//!
//! Numerator and denominator are multiplied by `z^-N`, `N` the larger degree,
//! so the (monic) denominator starts with `1`. By default the delay `z^-d` and
//! the first non-zero coefficient of the numerator are factored out. The
//! formatter's precision is a number of *significant* digits (`{:.4}` gives
//! `1.867`), because these coefficients span decades.

use std::fmt;

use zplane_poly::{FieldCoeff, Poly, Var};

use crate::domain::Z;
use crate::numfmt::{Digits, NumStyle, SciStyle};
use crate::tf::Tf;
use zplane_poly::expr::{Expr, NumFormat};

/// Options of the z^-1 form.
///
/// # Examples
/// ```
/// use zplane_tf::{Digits, SciStyle, Tf, ZinvOptions, Z};
/// use zplane_poly::Q;
/// // Seed A-1: 7/37500 = 1.8667e-4, printed 1.867×10^-4 with four significant digits.
/// let g = Tf::<Z, Q>::parse("7/37500 (z + 1)/(z - 1)^2", Z::new(0.0002)).unwrap();
/// let opts = ZinvOptions {
///     digits: Some(Digits::Significant(4)),
///     sci: SciStyle::Times,
///     ..ZinvOptions::default()
/// };
/// assert_eq!(g.zinv_with(opts).to_string(), "1.867×10^-4 z^-1 (1 + z^-1)/(1 - 2z^-1 + z^-2)");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ZinvOptions {
    /// Factor out the delay `z^-d` and the numerator's first coefficient
    /// (`1.867e-04 z^-1 (1 + z^-1)`); otherwise print the two polynomials whole.
    pub factor: bool,
    /// Digits of every number; `None` takes the formatter's precision as
    /// significant digits, or prints numbers in full.
    pub digits: Option<Digits>,
    /// Spelling of scientific notation in plain text.
    pub sci: SciStyle,
}

impl Default for ZinvOptions {
    fn default() -> Self {
        ZinvOptions { factor: true, digits: None, sci: SciStyle::E }
    }
}

/// The z^-1 form as a display adapter, from [`Tf::zinv`].
///
/// # Examples
/// ```
/// use zplane_tf::{Tf, Z};
/// use zplane_poly::Q;
/// // (z - 0.5)/(z (z - 0.25)) = z^-1 (1 - 0.5 z^-1)/(1 - 0.25 z^-1) (multiply by z^-2).
/// let g = Tf::<Z, Q>::parse("(z - 0.5)/(z (z - 0.25))", Z::new(0.1)).unwrap();
/// assert_eq!(g.zinv().to_string(), "z^-1 (1 - 0.5z^-1)/(1 - 0.25z^-1)");
/// ```
pub struct ZinvForm<'a, C> {
    tf: &'a Tf<Z, C>,
    opts: ZinvOptions,
    latex: bool,
}

struct Parts<C> {
    gain: Option<C>,
    num_delay: usize,
    num_rest: Poly<C>,
    den_delay: usize,
    den_rest: Poly<C>,
}

fn split<C: FieldCoeff>(tf: &Tf<Z, C>, factor: bool) -> Parts<C> {
    let n = tf.num.degree().unwrap_or(0).max(tf.den.degree().unwrap_or(0));
    let num = tf.num.reverse_to(n).with_var(Var::ZInv);
    let den = tf.den.reverse_to(n).with_var(Var::ZInv);
    if !factor || num.is_zero() {
        return Parts { gain: None, num_delay: 0, num_rest: num, den_delay: 0, den_rest: den };
    }
    let (num_delay, rest) = num.strip_zero_roots();
    let (den_delay, den_rest) = den.strip_zero_roots();
    let g = rest.coeff(0);
    let (gain, num_rest) = if g.is_one() {
        (None, rest)
    } else if rest.degree() == Some(0) {
        (Some(g), Poly::one().with_var(Var::ZInv))
    } else {
        let inv = g.inv();
        (Some(g), rest.scale(&inv))
    };
    Parts { gain, num_delay, num_rest, den_delay, den_rest }
}

/// `z^-d rest` as one product node, the pieces that are 1 left out (`1`
/// if all are); never merged into a surrounding product.
fn body<C: FieldCoeff>(d: usize, rest: &Poly<C>) -> Expr {
    let mut pieces = Vec::new();
    if d > 0 {
        pieces.push(Var::ZInv.power_expr(d));
    }
    if !(rest.degree() == Some(0) && rest.leading_coeff().is_one()) {
        pieces.push(rest.to_expr());
    }
    match pieces.len() {
        0 => Expr::int(1),
        1 => pieces.remove(0),
        _ => Expr::Product(pieces),
    }
}

impl<C: FieldCoeff> ZinvForm<'_, C> {
    /// The form as a presentation tree: the gain before the fraction
    /// (`1.867 z^-1/(1 - z^-1)`, `\frac{K_{T} T}{J_{m}} \frac{z^{-1}}{1 - z^{-1}}`).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::{expr::NumFormat, Q};
    /// // -2/(z - 1) = -2 z^-1/(1 - z^-1).
    /// let g = Tf::<Z, Q>::parse("-2/(z - 1)", Z::new(0.1)).unwrap();
    /// let e = g.zinv().to_expr();
    /// assert_eq!(e.text(&NumFormat::default()), "-2 z^-1/(1 - z^-1)");
    /// assert_eq!(e.latex(&NumFormat::default()), "-2 \\frac{z^{-1}}{1 - z^{-1}}");
    /// ```
    #[must_use]
    pub fn to_expr(&self) -> Expr {
        let p = split(self.tf, self.opts.factor);
        let num = body(p.num_delay, &p.num_rest);
        let den = body(p.den_delay, &p.den_rest);
        let fraction = Expr::frac(num, den);
        match p.gain {
            Some(g) => Expr::product(vec![g.to_expr(), fraction]),
            None => fraction,
        }
    }
}

impl<C: FieldCoeff> ZinvForm<'_, C> {
    /// The number format the form prints its tree ([`ZinvForm::to_expr`])
    /// with, at `digits` significant digits when given (as `{:.N}` does),
    /// else at the digits of its options.
    ///
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// // Seed A-1: Θ/I_a = 7/37500 z^-1 (1 + z^-1)/(1 - 2z^-1 + z^-2).
    /// let g = Tf::<Z, Q>::parse("7/37500 (z + 1)/(z - 1)^2", Z::new(0.0002)).unwrap();
    /// let f = g.zinv().number_format(Some(4));
    /// assert_eq!(g.zinv().to_expr().latex(&f), format!("{:.4}", g.zinv().latex()));
    /// ```
    #[must_use]
    pub fn number_format(&self, digits: Option<usize>) -> NumFormat {
        let digits = self.opts.digits.or(digits.map(Digits::Significant));
        NumStyle::new(digits, self.opts.sci, self.latex).format()
    }
}

impl<C: FieldCoeff> fmt::Display for ZinvForm<'_, C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let digits = self.opts.digits.or(f.precision().map(Digits::Significant));
        let st = NumStyle::new(digits, self.opts.sci, self.latex);
        let e = self.to_expr();
        f.write_str(&if self.latex { e.latex(&st.format()) } else { e.text(&st.format()) })
    }
}

impl<'a, C: FieldCoeff> ZinvForm<'a, C> {
    /// The LaTeX form of the same view (`1.867 \frac{z^{-1}}{1 - z^{-1}}`).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("1/(z - 1)", Z::new(0.1)).unwrap();
    /// assert_eq!(g.zinv().latex().to_string(), "\\frac{z^{-1}}{1 - z^{-1}}");
    /// ```
    #[must_use]
    pub fn latex(&self) -> ZinvForm<'a, C> {
        ZinvForm { tf: self.tf, opts: self.opts, latex: true }
    }
}

impl<C: FieldCoeff> Tf<Z, C> {
    /// The z^-1 form with default options (delay and gain factored out).
    ///
    /// # Examples
    /// Seed A-1 (golden `000.A1.theta_Ia_tf`): `Θ/I_a = 1.867×10^-4 z^-1 (1 + z^-1)/(1 - 2z^-1 + z^-2)`.
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("7/37500 (z + 1)/(z - 1)^2", Z::new(0.0002)).unwrap();
    /// assert_eq!(g.zinv().to_string(), "7/37500 z^-1 (1 + z^-1)/(1 - 2z^-1 + z^-2)");
    /// assert_eq!(format!("{:.4}", g.zinv()), "1.867e-04 z^-1 (1 + z^-1)/(1 - 2z^-1 + z^-2)");
    /// assert_eq!(
    ///     format!("{:.4}", g.zinv().latex()),
    ///     "1.867 \\times 10^{-4} \\frac{z^{-1} (1 + z^{-1})}{1 - 2 z^{-1} + z^{-2}}"
    /// );
    /// ```
    #[must_use]
    pub fn zinv(&self) -> ZinvForm<'_, C> {
        self.zinv_with(ZinvOptions::default())
    }

    /// The z^-1 form with the given options.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, ZinvOptions, Z};
    /// use zplane_poly::Q;
    /// // (2z + 1)/(z^2 - 1) times z^-2/z^-2, left whole.
    /// let g = Tf::<Z, Q>::parse("(2z + 1)/(z^2 - 1)", Z::new(0.1)).unwrap();
    /// let whole = ZinvOptions { factor: false, ..ZinvOptions::default() };
    /// assert_eq!(g.zinv_with(whole).to_string(), "(2z^-1 + z^-2)/(1 - z^-2)");
    /// ```
    #[must_use]
    pub fn zinv_with(&self, opts: ZinvOptions) -> ZinvForm<'_, C> {
        ZinvForm { tf: self, opts, latex: false }
    }

    /// The numerator and denominator as polynomials in `z^-1` (variable
    /// [`Var::ZInv`]), both multiplied by `z^-N`, `N` the larger degree.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::{Q, Var};
    /// let g = Tf::<Z, Q>::parse("(2z + 1)/(z^2 - 1)", Z::new(0.1)).unwrap();
    /// let (num, den) = g.zinv_polys();
    /// // Ascending in z^-1: 0 + 2 z^-1 + z^-2 over 1 + 0 z^-1 - z^-2.
    /// assert_eq!(num.var(), Var::ZInv);
    /// let text = |p: &zplane_poly::Poly<Q>| -> Vec<String> {
    ///     p.coeffs().iter().map(|c| c.to_string()).collect()
    /// };
    /// assert_eq!(text(&num), ["0", "2", "1"]);
    /// assert_eq!(text(&den), ["1", "0", "-1"]);
    /// ```
    #[must_use]
    pub fn zinv_polys(&self) -> (Poly<C>, Poly<C>) {
        let p = split(self, false);
        (p.num_rest, p.den_rest)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use zplane_poly::Q;

    fn g(s: &str) -> Tf<Z, Q> {
        Tf::parse(s, Z::new(0.0002)).unwrap()
    }

    #[test]
    fn shapes() {
        // Seed 001 (4.4): CFF(z) = (z - A1)/(B1 z); here with A1 = 0.5, B1 = 0.25.
        assert_eq!(g("(z - 0.5)/(0.25z)").zinv().to_string(), "4 (1 - 0.5z^-1)");
        assert_eq!(g("(z - 0.5)/0.25").zinv().to_string(), "4 (1 - 0.5z^-1)/z^-1");
        assert_eq!(g("1/(z-1)").zinv().to_string(), "z^-1/(1 - z^-1)");
        assert_eq!(g("-2/(z-1)").zinv().to_string(), "-2 z^-1/(1 - z^-1)");
        assert_eq!(g("z/(z-1)").zinv().to_string(), "1/(1 - z^-1)");
        assert_eq!(g("3").zinv().to_string(), "3");
        assert_eq!(
            g("(z - 0.5)/(z (z - 0.25))").zinv().to_string(),
            "z^-1 (1 - 0.5z^-1)/(1 - 0.25z^-1)"
        );
        let whole = ZinvOptions { factor: false, ..Default::default() };
        assert_eq!(g("(2z+1)/(z^2 - 1)").zinv_with(whole).to_string(), "(2z^-1 + z^-2)/(1 - z^-2)");
    }
}
