//! A difference equation as a node of the presentation tree, so that its
//! text, LaTeX and MathML come from one [`Expr`].

use zplane_poly::FieldCoeff;
use zplane_poly::expr::{Expr, Fence, NumFormat};

use super::DiffEq;
use crate::numfmt::{Digits, NumStyle, SciStyle};

/// A signal name as a node: a name such as `i_a` or `ω_m` is a symbol,
/// anything else (free text) is set as words.
fn signal(name: &str) -> Expr {
    let ident = !name.is_empty()
        && name.chars().all(|c| c.is_alphanumeric() || c == '_')
        && !name.starts_with(|c: char| c.is_ascii_digit());
    if ident { Expr::symbol(name) } else { Expr::Text(name.to_string()) }
}

/// `name(k)` or `name(k - j)`.
fn at(name: &Expr, j: usize) -> Expr {
    let k = Expr::symbol("k");
    let arg = if j == 0 { k } else { Expr::sum(vec![k, Expr::int(-(j as i64))]) };
    Expr::apply_expr(name.clone(), vec![arg])
}

impl<C: FieldCoeff> DiffEq<C> {
    /// The equation as a presentation tree, `y(k) = -a1 y(k - 1) - … + b0
    /// u(k) + …`, with the signal names it carries (a name that is not an
    /// identifier is set as words; see [`DiffEq::to_expr_with`]). Several
    /// input terms share their first coefficient as a factor
    /// (`K [u(k - 1) + u(k - 2)]`) unless
    /// [`with_factored_input(false)`](DiffEq::with_factored_input).
    /// Coefficients are the coefficients' own trees
    /// ([`Coeff::to_expr`](zplane_poly::Coeff::to_expr)), exact where they are exact.
    ///
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::{expr::NumFormat, Q};
    /// // Seed A-1: θ(k) = 2θ(k-1) - θ(k-2) + 7/37500 [i_a(k-1) + i_a(k-2)].
    /// let g = Tf::<Z, Q>::parse("7/37500 (z + 1)/(z - 1)^2", Z::new(0.0002)).unwrap();
    /// let e = g.difference_equation().unwrap().with_names("θ", "i_a").to_expr();
    /// let f = NumFormat::default();
    /// assert_eq!(e.text(&f), "θ(k) = 2 θ(k - 1) - θ(k - 2) + 7/37500 [i_a(k - 1) + i_a(k - 2)]");
    /// assert_eq!(
    ///     e.latex(&f),
    ///     "\\theta(k) = 2 \\theta(k - 1) - \\theta(k - 2) + \\frac{7}{37500} [i_{a}(k - 1) + i_{a}(k - 2)]"
    /// );
    /// ```
    #[must_use]
    pub fn to_expr(&self) -> Expr {
        self.to_expr_with(&signal(&self.output), &signal(&self.input))
    }

    /// [`DiffEq::to_expr`] with the output and input signals named by
    /// trees: `(e_a - e_b)(k - 1)` for an input that is a difference.
    ///
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::expr::{Expr, Fence, NumFormat};
    /// let g = Tf::<Z, f64>::parse("0.5/(z - 0.25)", Z::new(0.0002)).unwrap();
    /// let u = Expr::fenced(Fence::Paren, Expr::sum(vec![Expr::symbol("e_a"), Expr::symbol("e_b").negate()]));
    /// let e = g.difference_equation().unwrap().to_expr_with(&Expr::symbol("i_a"), &u);
    /// assert_eq!(e.text(&NumFormat::default()), "i_a(k) = 0.25 i_a(k - 1) + 0.5 (e_a - e_b)(k - 1)");
    /// ```
    #[must_use]
    pub fn to_expr_with(&self, output: &Expr, input: &Expr) -> Expr {
        let term = |c: C, s: Expr| Expr::product(vec![c.to_expr(), s]);
        let mut rhs: Vec<Expr> = Vec::new();
        for (j, aj) in self.a.iter().enumerate().skip(1) {
            if !aj.is_zero() {
                rhs.push(term(-aj.clone(), at(output, j)));
            }
        }
        let inputs: Vec<(usize, &C)> =
            self.b.iter().enumerate().filter(|(_, c)| !c.is_zero()).collect();
        if self.factor_input && inputs.len() > 1 {
            let g = inputs[0].1.clone();
            let inv = g.inv();
            let inner = inputs.iter().map(|(j, c)| term((*c).clone() * inv.clone(), at(input, *j)));
            rhs.push(term(g, Expr::fenced(Fence::Bracket, Expr::sum(inner.collect()))));
        } else {
            rhs.extend(inputs.into_iter().map(|(j, c)| term(c.clone(), at(input, j))));
        }
        Expr::equation(at(output, 0), Expr::sum(rhs))
    }

    /// The number format of the equation's printed form at `digits`
    /// significant digits (its own fixed digits first, see
    /// [`DiffEq::with_digits`]), with scientific notation spelled
    /// `×10^-4` (`\times 10^{-4}`) as the seed does.
    ///
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// let g = Tf::<Z, f64>::parse("1.8667e-4 (z + 1)/(z - 1)^2", Z::new(0.0002)).unwrap();
    /// let d = g.difference_equation().unwrap().with_names("θ", "i_a");
    /// assert_eq!(
    ///     d.to_expr().latex(&d.number_format(Some(4))),
    ///     "\\theta(k) = 2 \\theta(k - 1) - \\theta(k - 2) + 1.867 \\times 10^{-4} [i_{a}(k - 1) + i_{a}(k - 2)]"
    /// );
    /// ```
    #[must_use]
    pub fn number_format(&self, digits: Option<usize>) -> NumFormat {
        let digits = self.digits.or(digits.map(Digits::Significant));
        NumStyle::new(digits, SciStyle::Times, true).format()
    }
}

#[cfg(test)]
mod tests {
    use zplane_poly::Q;
    use zplane_poly::expr::NumFormat;

    use crate::{Tf, Z};

    #[test]
    fn terms_and_signs() {
        // y(k) = 1.5 y(k-1) - 0.5 y(k-2) + u(k) - 2 u(k-1): Y/U = (1 - 2z^-1)/(1 - 1.5z^-1 + 0.5z^-2),
        // i.e. (z^2 - 2z)/(z^2 - 1.5z + 0.5), read off by hand.
        let g = Tf::<Z, Q>::parse("(z^2 - 2z)/(z^2 - 1.5z + 0.5)", Z::new(0.1)).unwrap();
        let d = g.difference_equation().unwrap();
        let f = NumFormat::default();
        assert_eq!(
            d.to_expr().text(&f),
            "y(k) = 1.5 y(k - 1) - 0.5 y(k - 2) + [u(k) - 2 u(k - 1)]"
        );
        assert_eq!(
            d.clone().with_factored_input(false).to_expr().text(&f),
            "y(k) = 1.5 y(k - 1) - 0.5 y(k - 2) + u(k) - 2 u(k - 1)"
        );
        // A name that is not an identifier is set as words.
        let e = d.with_names("y 1", "u").to_expr();
        assert!(e.latex(&f).starts_with("\\text{y 1}(k) = "), "{}", e.latex(&f));
    }
}
