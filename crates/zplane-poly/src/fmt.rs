//! `Display`, `Debug` and LaTeX for polynomials, rendered from the
//! presentation tree ([`expr`](crate::expr)).
//!
//! Plain text follows the textbook: descending powers, implicit products
//! (`2.4z^2`), zero terms and unit coefficients omitted, `- 3z` rather than
//! `+ -3z`. Exact rationals print as decimals when they are finite decimals
//! (`0.368`) and as fractions otherwise (`171/395`). A polynomial in `z^-1`
//! prints in ascending powers of `z^-1` (`1 - 2z^-1 + z^-2`), the way the seeds
//! write backward-shift forms. The formatter's precision (`{:.4}`) is a number
//! of decimal places for every coefficient ([`NumFormat::decimals`]).
//! Coefficients that are sums (symbolic ones) are parenthesised when they
//! multiply a power (`(K - 1.4)z`), and subtracted whole only when their
//! printed form starts with a minus (`z^2 - (exp(-0.1) + 1)z`); one that
//! prints with a positive term first is added (`exp(-1) z + 1 - 2 exp(-1)`).
//! A coefficient that is a fraction of parameters is spaced as it prints
//! alone (`(b / J)s`), so a value is spelled one way wherever it stands.

use std::fmt;

use crate::coeff::Coeff;
use crate::expr::{Digits, Expr, NumFormat};
use crate::poly::{Poly, Var};

/// The number format of a formatter: its precision as decimal places.
fn format_of(f: &fmt::Formatter<'_>) -> NumFormat {
    NumFormat::with_digits(f.precision().map(Digits::Decimals))
}

/// Writes a tree as plain text or LaTeX under the formatter's precision
/// ([`format_of`]): how the number kinds (`f64`, `Complex64`, `Q`) implement
/// [`Coeff::fmt_plain`] and [`Coeff::fmt_latex`], so that a value prints
/// alone exactly as it prints inside a polynomial.
pub(crate) fn write_tree(e: &Expr, f: &mut fmt::Formatter<'_>, latex: bool) -> fmt::Result {
    let nf = format_of(f);
    f.write_str(&if latex { e.latex(&nf) } else { e.text(&nf) })
}

impl Var {
    /// The power `x^k` of the variable as a tree (`z^-k` for [`Var::ZInv`]).
    ///
    /// ```
    /// use zplane_poly::Var;
    /// use zplane_poly::expr::NumFormat;
    /// assert_eq!(Var::ZInv.power_expr(2).text(&NumFormat::default()), "z^-2");
    /// assert_eq!(Var::S.power_expr(1).latex(&NumFormat::default()), "s");
    /// ```
    #[must_use]
    pub fn power_expr(self, k: usize) -> Expr {
        let k = i64::try_from(k).unwrap_or(i64::MAX);
        match self {
            Var::ZInv => Expr::pow(Expr::symbol("z"), -k),
            v => Expr::pow(Expr::symbol(v.name()), k),
        }
    }
}

impl<C: Coeff> Poly<C> {
    /// The polynomial as a presentation tree: a sum of terms `c x^k` in the
    /// order it prints (ascending for `z^-1`, descending otherwise), each
    /// coefficient from [`Coeff::to_expr`].
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_poly::expr::NumFormat;
    /// let p: Poly<Q> = "z^2 - 1/3z + 0.5".parse().unwrap();
    /// let e = p.to_expr();
    /// assert_eq!(e.text(&NumFormat::default()), "z^2 - 1/3 z + 0.5");
    /// assert_eq!(e.latex(&NumFormat::default()), "z^{2} - \\frac{1}{3} z + 0.5");
    /// ```
    #[must_use]
    pub fn to_expr(&self) -> Expr {
        let n = self.c.len();
        let order: Vec<usize> =
            if self.var == Var::ZInv { (0..n).collect() } else { (0..n).rev().collect() };
        let terms = order
            .into_iter()
            .filter(|&k| !self.c[k].is_zero())
            .map(|k| Expr::product(vec![self.c[k].to_expr(), self.var.power_expr(k)]))
            .collect();
        Expr::sum(terms)
    }
}

/// The plain text of the tree ([`Expr::text_spaced`]): a coefficient that
/// is a fraction of parameters is spaced as it prints alone (`s^2 + (b /
/// J)s`, `z - exp(-Rp T / Lp)`), numbers are not (`1/3 z`).
impl<C: Coeff> fmt::Display for Poly<C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_expr().text_spaced(&format_of(f)))
    }
}

impl<C: Coeff> fmt::Debug for Poly<C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Poly({self})")
    }
}

/// A LaTeX display adapter, from [`Poly::latex`].
///
/// ```
/// use zplane_poly::{Poly, Q};
/// let p: Poly<Q> = "1/3 z - 2".parse().unwrap();
/// assert_eq!(p.latex().to_string(), "\\frac{1}{3} z - 2");
/// // A precision is a number of decimal places for every coefficient.
/// assert_eq!(format!("{:.2}", p.latex()), "0.33 z - 2");
/// ```
pub struct Latex<'a, C>(&'a Poly<C>);

impl<C: Coeff> fmt::Display for Latex<'_, C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0.to_expr().latex(&format_of(f)))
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
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "1 - 0.5z^-1".parse().unwrap();
    /// assert_eq!(p.to_latex(), "1 - 0.5 z^{-1}");
    /// ```
    #[must_use]
    pub fn to_latex(&self) -> String {
        self.latex().to_string()
    }

    /// The MathML form (the content of a `<math>` element).
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z - 0.5".parse().unwrap();
    /// assert_eq!(p.to_mathml(), "<mrow><mi>z</mi><mo>\u{2212}</mo><mn>0.5</mn></mrow>");
    /// ```
    #[must_use]
    pub fn to_mathml(&self) -> String {
        self.to_expr().mathml(&NumFormat::default())
    }
}
