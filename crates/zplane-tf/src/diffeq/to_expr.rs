//! A difference equation as a node of the presentation tree, so that its
//! text, LaTeX and MathML come from one [`Expr`].

use zplane_poly::FieldCoeff;
use zplane_poly::expr::{Expr, Fence, NumFormat};

use super::DiffEq;
use crate::numfmt::{Digits, NumStyle, SciStyle};

/// A signal name as a node: a name such as `i_a`, `ω_m` or `i*` (a
/// sampled signal, `i^{*}` in LaTeX) is a symbol, a LaTeX command such as
/// `\theta` prints as it is in both notations, anything else (free text) is
/// set as words.
fn signal(name: &str) -> Expr {
    let base = name.strip_suffix('*').unwrap_or(name);
    let ident = !base.is_empty()
        && base.chars().all(|c| c.is_alphanumeric() || c == '_')
        && !base.starts_with(|c: char| c.is_ascii_digit());
    let command = name
        .strip_prefix('\\')
        .is_some_and(|w| !w.is_empty() && w.chars().all(|c| c.is_ascii_alphabetic()));
    if ident {
        Expr::symbol(name)
    } else if command {
        Expr::Verbatim { text: name.to_string(), latex: name.to_string(), atomic: true }
    } else {
        Expr::Text(name.to_string())
    }
}

/// How the time index of a signal is spelled.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Index {
    /// `k - 1`, a sum of the tree (the displayed formula).
    Spaced,
    /// `k-1`, as the seeds and the parser's input write a delayed signal
    /// (the `Display` of [`DiffEq`]).
    Compact,
}

/// `name(k)` or `name(k - j)` (`name(k-j)` for [`Index::Compact`]).
fn at(name: &Expr, j: usize, index: Index) -> Expr {
    let k = Expr::symbol("k");
    let arg = match (j, index) {
        (0, _) => k,
        (_, Index::Spaced) => Expr::sum(vec![k, Expr::int(-(j as i64))]),
        (_, Index::Compact) => {
            let t = format!("k-{j}");
            Expr::Verbatim { text: t.clone(), latex: t, atomic: true }
        }
    };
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
    /// assert_eq!(e.text(&f), "θ(k) = 2θ(k - 1) - θ(k - 2) + 7/37500 [i_a(k - 1) + i_a(k - 2)]");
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
        self.tree(output, input, Index::Spaced)
    }

    /// The equation's tree in the compact spelling of its `Display`
    /// (`y(k) = 0.5y(k-1) + 2u(k-1)`): each term the product of its
    /// coefficient's tree and the signal, so the renderer's one rule spaces
    /// them.
    pub(super) fn compact_expr(&self) -> Expr {
        self.tree(&signal(&self.output), &signal(&self.input), Index::Compact)
    }

    fn tree(&self, output: &Expr, input: &Expr, index: Index) -> Expr {
        let at = |name: &Expr, j: usize| at(name, j, index);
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
        assert_eq!(d.to_expr().text(&f), "y(k) = 1.5y(k - 1) - 0.5y(k - 2) + [u(k) - 2u(k - 1)]");
        assert_eq!(
            d.clone().with_factored_input(false).to_expr().text(&f),
            "y(k) = 1.5y(k - 1) - 0.5y(k - 2) + u(k) - 2u(k - 1)"
        );
        // The Display is the same tree with the compact index k-1.
        assert_eq!(d.to_string(), "y(k) = 1.5y(k-1) - 0.5y(k-2) + [u(k) - 2u(k-1)]");
        // A name that is not an identifier is set as words.
        let e = d.with_names("y 1", "u").to_expr();
        assert!(e.latex(&f).starts_with("\\text{y 1}(k) = "), "{}", e.latex(&f));
    }

    #[test]
    fn display_spaces_by_the_tree() {
        // 0.5/(z - 0.25): Y(z)(z - 0.25) = 0.5 U(z), so y(k) = 0.25 y(k-1) + 0.5 u(k-1).
        let g = Tf::<Z, Q>::parse("0.5/(z - 0.25)", Z::new(0.1)).unwrap();
        let d = g.difference_equation().unwrap();
        // One-letter signals are written against a number; longer names,
        // a sampled signal i* and a LaTeX command are spaced off.
        assert_eq!(d.to_string(), "y(k) = 0.25y(k-1) + 0.5u(k-1)");
        assert_eq!(d.latex().to_string(), "y(k) = 0.25 y(k-1) + 0.5 u(k-1)");
        let n = d.clone().with_names("omega_m", "i*");
        assert_eq!(n.to_string(), "omega_m(k) = 0.25 omega_m(k-1) + 0.5 i*(k-1)");
        assert_eq!(
            n.latex().to_string(),
            "\\omega_{m}(k) = 0.25 \\omega_{m}(k-1) + 0.5 i^{*}(k-1)"
        );
        let t = d.with_names("\\theta", "u");
        assert_eq!(t.to_string(), "\\theta(k) = 0.25 \\theta(k-1) + 0.5u(k-1)");
        assert_eq!(t.latex().to_string(), "\\theta(k) = 0.25 \\theta(k-1) + 0.5 u(k-1)");
    }
}
