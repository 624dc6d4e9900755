//! The textbook's printing of polynomials and ratios whose coefficients are
//! exact rationals, `f64` or symbolic expressions (rational functions of
//! parameters and constants such as `exp(-1/10)`), in text and LaTeX.
//!
//! These are the printers the `zplane` command used to keep for itself; they
//! live here, in one place, so that every caller of [`AnyTf`](super::AnyTf)
//! prints alike. Each renders the presentation tree ([`ratio_expr`],
//! [`Poly::to_expr`]); signs and parentheses are the tree's rules
//! ([`zplane_poly::expr`]): a negative single term is subtracted (`z - 0.5`,
//! not `z + -0.5`), a later coefficient is subtracted whole only when its
//! printed form leads with a minus and has no positive term (`z^2 -
//! (exp(-0.1) + 1)z`; `(1 - cos(T w))z^2 + (1 - cos(T w))z`), a sum is
//! parenthesised where it multiplies a power, a polynomial in `z^-1` runs
//! upwards from the constant, and numeric coefficients are rounded to six
//! significant digits for reading.

use zplane_poly::expr::{Expr, NumFormat, Number};
use zplane_poly::{Coeff, Poly, Q, Var};
use zplane_sym::RatFn;

/// The polynomial over [`Q`] with the same coefficients and variable, when
/// every coefficient is a rational constant (no parameter, no known
/// constant such as `exp(-1)`); `None` otherwise. Exact: the coefficients
/// are the same numbers.
///
/// # Examples
/// ```
/// use zplane_sym::parse_poly_sym;
/// use zplane_tf::any::render::constant_poly;
/// let p = parse_poly_sym("z^2 - 0.5z + 1/3", &["K"]).unwrap();
/// assert_eq!(constant_poly(&p).unwrap().to_string(), "z^2 - 0.5z + 1/3");
/// assert!(constant_poly(&parse_poly_sym("z - K", &["K"]).unwrap()).is_none());
/// assert!(constant_poly(&parse_poly_sym("z - exp(-1)", &[]).unwrap()).is_none());
/// ```
#[must_use]
pub fn constant_poly(p: &Poly<RatFn>) -> Option<Poly<Q>> {
    let c: Option<Vec<Q>> = p.coeffs().iter().map(RatFn::as_constant).collect();
    Some(Poly::from_ascending(c?).with_var(p.var()))
}

/// A polynomial's coefficients, highest power first, in the shape of the
/// command's JSON polynomials: each coefficient's text, and its value as an
/// `f64` when every coefficient is a number (`None` when one depends on a
/// parameter or a known constant such as `exp(-1)`). The same for every
/// coefficient kind: both come from the coefficient's tree
/// ([`Coeff::to_expr`]), the text as printed ([`Expr::text_spaced`] under
/// the default format: exact rationals exactly, `171/395`), the value
/// correctly rounded from an exact rational.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q, Var};
/// use zplane_sym::parse_poly_sym;
/// use zplane_tf::any::render::CoeffRow;
/// let p: Poly<Q> = "z^2 - 1/3".parse()?;
/// let row = CoeffRow::of(&p);
/// assert_eq!(row.var, Var::Z);
/// assert_eq!(row.exact, ["1", "0", "-1/3"]);
/// assert_eq!(row.values, Some(vec![1.0, 0.0, -1.0 / 3.0]));
/// // A symbolic coefficient leaves the values out; a constant one does not.
/// let k = CoeffRow::of(&parse_poly_sym("K z - 0.5", &["K"])?);
/// assert_eq!((k.exact, k.values), (vec!["K".to_string(), "-0.5".to_string()], None));
/// assert_eq!(CoeffRow::of(&parse_poly_sym("z - 0.5", &["K"])?).values, Some(vec![1.0, -0.5]));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct CoeffRow {
    /// The polynomial's variable.
    pub var: Var,
    /// The coefficients' values, highest power first, when all are numbers.
    pub values: Option<Vec<f64>>,
    /// The coefficients as text, highest power first.
    pub exact: Vec<String>,
}

impl CoeffRow {
    /// The row of `p` (see [`CoeffRow`]).
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::Poly;
    /// use zplane_tf::any::render::CoeffRow;
    /// let row = CoeffRow::of(&Poly::from_descending([2.0, -0.5]));
    /// assert_eq!((row.exact, row.values), (vec!["2".to_string(), "-0.5".to_string()], Some(vec![2.0, -0.5])));
    /// ```
    #[must_use]
    pub fn of<C: Coeff>(p: &Poly<C>) -> CoeffRow {
        let trees: Vec<Expr> = p.to_descending().iter().map(Coeff::to_expr).collect();
        let value = |e: &Expr| match e {
            Expr::Number(Number::Exact(q)) => Some(zplane_poly::coeff::q_to_f64(q)),
            Expr::Number(Number::Real(x)) => Some(*x),
            _ => None,
        };
        let f = NumFormat::default();
        CoeffRow {
            var: p.var(),
            values: trees.iter().map(value).collect(),
            exact: trees.iter().map(|e| e.text_spaced(&f)).collect(),
        }
    }
}

/// The polynomial rounded to six significant digits, for reading.
pub(crate) fn rounded_f64(p: &Poly<f64>) -> Poly<f64> {
    p.map(|&x| format!("{x:.5e}").parse().unwrap_or(x))
}

/// An exact polynomial's values rounded to six significant digits.
pub(crate) fn rounded_q(p: &Poly<Q>) -> Poly<f64> {
    p.map(|c| {
        let x = zplane_poly::coeff::q_to_f64(c);
        format!("{x:.5e}").parse().unwrap_or(x)
    })
}

/// Whether every coefficient prints as a decimal (no `p/q` fraction).
pub(crate) fn all_decimal(p: &Poly<Q>) -> bool {
    p.coeffs().iter().all(|c| zplane_poly::coeff::q_to_decimal(c).is_some())
}

/// Whether a polynomial is the constant 1.
pub(crate) fn is_unit<C: Coeff>(p: &Poly<C>) -> bool {
    p.degree() == Some(0) && p.leading_coeff().is_one()
}

/// The tree of `num/den`: the numerator's over the denominator's
/// ([`Poly::to_expr`]), or the numerator alone over 1. Every printer of a
/// ratio here renders from it, so text, LaTeX and MathML agree on signs and
/// parentheses (the rules of [`zplane_poly::expr`]).
///
/// # Examples
/// ```
/// use zplane_poly::expr::NumFormat;
/// use zplane_poly::{Poly, Q};
/// use zplane_tf::any::render::ratio_expr;
/// let (n, d): (Poly<Q>, Poly<Q>) = ("z + 1".parse().unwrap(), "z - 0.5".parse().unwrap());
/// let e = ratio_expr(&n, &d);
/// assert_eq!(e.text(&NumFormat::default()), "(z + 1)/(z - 0.5)");
/// assert_eq!(e.latex(&NumFormat::default()), "\\frac{z + 1}{z - 0.5}");
/// assert_eq!(ratio_expr(&n, &Poly::one()).text(&NumFormat::default()), "z + 1");
/// ```
#[must_use]
pub fn ratio_expr<C: Coeff>(num: &Poly<C>, den: &Poly<C>) -> Expr {
    if is_unit(den) { num.to_expr() } else { Expr::frac(num.to_expr(), den.to_expr()) }
}

/// `num/den` in one line: `0.368/(z - 0.368)`, `(z + 1)/(z^2 - 1.4z + 0.4)`;
/// the numerator alone over 1; a sum or a fraction is parenthesised, so the
/// text reads back as the same ratio. The text of [`ratio_expr`]
/// ([`Expr::text_ratio`]): fractions of parameters inside the coefficients
/// are spaced, as coefficients print alone (`(1 / Lp)/(s + Rp / Lp)`).
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_tf::any::render::ratio_text;
/// let (n, d): (Poly<Q>, Poly<Q>) = ("1/3".parse().unwrap(), "z - 0.5".parse().unwrap());
/// assert_eq!(ratio_text(&n, &d), "(1/3)/(z - 0.5)");
/// ```
pub fn ratio_text<C: Coeff>(num: &Poly<C>, den: &Poly<C>) -> String {
    ratio_expr(num, den).text_ratio(&NumFormat::default())
}

/// `\frac{num}{den}` for any coefficient kind, or the numerator alone over 1.
pub(crate) fn latex_ratio<C: Coeff>(num: &Poly<C>, den: &Poly<C>) -> String {
    ratio_expr(num, den).latex(&NumFormat::default())
}

/// Numerator and denominator in powers of `z^-1`: both divided by `z^n`,
/// `n` the larger of the two degrees.
pub(crate) fn zinv<C: Coeff>(num: &Poly<C>, den: &Poly<C>) -> (Poly<C>, Poly<C>) {
    let n = num.degree().unwrap_or(0).max(den.degree().unwrap_or(0));
    (num.reverse_to(n).with_var(Var::ZInv), den.reverse_to(n).with_var(Var::ZInv))
}

#[cfg(test)]
mod tests {
    use super::*;
    use zplane_sym::parse_poly_sym;

    #[test]
    fn symbolic_polynomials_print_like_the_textbook() {
        // Each expected string is the input polynomial written by hand in
        // the textbook's way: the coefficients are the input's.
        let p = parse_poly_sym("K z^2 - (a + 1)z - a", &["K", "a"]).unwrap();
        assert_eq!(p.to_string(), "K z^2 - (a + 1)z - a");
        let p = parse_poly_sym("z - 2K/3", &["K"]).unwrap();
        assert_eq!(p.to_string(), "z - 2K/3");
        let p = parse_poly_sym("(1 - a)z + a - 1", &["a"]).unwrap();
        assert_eq!(p.to_string(), "(1 - a)z + a - 1");
        // A later coefficient with a positive term is added, positive term
        // first (4 - 4.4 exp(-0.1), the input's constant) ...
        let p = parse_poly_sym("z - 4.4exp(-0.1) + 4", &[]).unwrap();
        assert_eq!(p.to_string(), "z + 4 - 4.4 exp(-0.1)");
        // ... one without is subtracted whole: -(a + 1) and -(a + 2).
        let p = parse_poly_sym("z^2 - (a + 1)z - a - 2", &["a"]).unwrap();
        assert_eq!(p.to_string(), "z^2 - (a + 1)z - (a + 2)");
        // The same coefficient 1 - cos(w) is written one way wherever it stands
        // (the issue's ztrans "1 - cos(w t)" numerator, with T = 1).
        let p = parse_poly_sym("(1 - cos(w))z^2 + (1 - cos(w))z", &["w"]).unwrap();
        assert_eq!(p.to_string(), "(1 - cos(w))z^2 + (1 - cos(w))z");
        let q = parse_poly_sym("(1 - cos(w))z^2 - (cos(w) - 1)z", &["w"]).unwrap();
        assert_eq!(q, p);
        // In z^-1, upwards from the constant: Θ/I_a of seed 000, A-1.
        let p = parse_poly_sym("1 - 2a z^-1 + z^-2", &["a"]).unwrap();
        assert_eq!(p.var(), Var::ZInv);
        assert_eq!(p.to_string(), "1 - 2a z^-1 + z^-2");
        assert_eq!(p.to_expr().latex(&NumFormat::default()), "1 - 2 a z^{-1} + z^{-2}");
    }

    #[test]
    fn a_fraction_of_parameters_is_spelled_one_way() {
        // The armature of docs/cli.md, G(s) = (1/Lp)/(s + Rp/Lp): the
        // coefficient Rp/Lp reads `Rp / Lp` alone, inside its polynomial,
        // and inside the transfer function; only the ratio's own slash is
        // unspaced. A number under the slash is not spaced (K/3).
        let names = ["Rp", "Lp", "K"];
        let den = parse_poly_sym("s + Rp/Lp", &names).unwrap();
        assert_eq!(den.coeff(0).to_string(), "Rp / Lp");
        assert_eq!(den.to_string(), "s + Rp / Lp");
        let num = parse_poly_sym("1/Lp", &names).unwrap();
        assert_eq!(ratio_text(&num, &den), "(1 / Lp)/(s + Rp / Lp)");
        let parse = super::super::Parse { params: &names, ..Default::default() };
        let g = super::super::AnyTf::parse("(1/Lp)/(s + Rp/Lp)", &parse).unwrap();
        assert_eq!(g.to_string(), "(1 / Lp)/(s + Rp / Lp)");
        assert_eq!(parse_poly_sym("z - K/3", &names).unwrap().to_string(), "z - K/3");
    }

    #[test]
    fn text_latex_and_mathml_agree_on_signs() {
        // z^2 - (exp(-0.1) + 1)z + 4 - 4.4 exp(-0.1): one tree, three notations.
        let p = parse_poly_sym("z^2 - (exp(-0.1) + 1)z + 4 - 4.4exp(-0.1)", &[]).unwrap();
        let one = Poly::<RatFn>::one();
        assert_eq!(ratio_text(&p, &one), "z^2 - (exp(-0.1) + 1)z + 4 - 4.4 exp(-0.1)");
        assert_eq!(latex_ratio(&p, &one), "z^{2} - (e^{-0.1} + 1) z + 4 - 4.4 e^{-0.1}");
        // MathML: the same two minus signs between terms and two in the
        // exponents -0.1; the same two plus signs.
        let m = ratio_expr(&p, &one).mathml(&NumFormat::default());
        assert_eq!(m.matches("<mo>\u{2212}</mo>").count(), 4, "{m}");
        assert_eq!(m.matches("<mo>+</mo>").count(), 2, "{m}");
    }

    #[test]
    fn ratios_are_parenthesised_where_needed() {
        let n: Poly<Q> = "z + 1".parse().unwrap();
        let d: Poly<Q> = "z^2 - 1.4z + 0.4".parse().unwrap();
        assert_eq!(ratio_text(&n, &d), "(z + 1)/(z^2 - 1.4z + 0.4)");
        assert_eq!(ratio_text(&Poly::<Q>::one(), &Poly::one()), "1");
        assert_eq!(latex_ratio(&n, &Poly::one()), "z + 1");
        // A fraction as the numerator is grouped; a product as the divisor too.
        let third: Poly<Q> = "1/3".parse().unwrap();
        assert_eq!(ratio_text(&third, &d), "(1/3)/(z^2 - 1.4z + 0.4)");
        let two_z: Poly<Q> = "2z".parse().unwrap();
        assert_eq!(ratio_text(&n, &two_z), "(z + 1)/(2z)");
    }
}
