//! Formulas and prose: the presentation-tree pieces the results and the
//! report are written in. A [`Formula`] is an [`Expr`] with the format of
//! its numbers; [`Prose`] is text with formulas inline, a sequence of
//! [`Inline`] pieces, so that no formula is written as a string and
//! parsed back: the text, LaTeX and MathML of every formula come from its
//! tree.

use std::fmt;

use zplane_poly::expr::{Expr, NumFormat};

/// A formula of the presentation tree with the format of its numbers.
///
/// ```
/// use zplane_motor::Formula;
/// use zplane_poly::expr::{Expr, NumFormat};
/// let f = Formula::new(Expr::equation(Expr::symbol("T"), Expr::real(2e-4)), NumFormat::default());
/// assert_eq!(f.latex(), "T = 0.0002");
/// assert!(f.mathml_element(true).starts_with("<math display=\"block\">"));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Formula {
    /// The tree.
    pub expr: Expr,
    /// How its floats print.
    pub format: NumFormat,
}

impl Formula {
    /// A formula.
    ///
    /// ```
    /// use zplane_motor::Formula;
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let f = Formula::new(Expr::real(1.0 / 3.0), NumFormat::significant(3));
    /// assert_eq!(f.latex(), "0.333");
    /// ```
    #[must_use]
    pub fn new(expr: Expr, format: NumFormat) -> Self {
        Self { expr, format }
    }

    /// The plain-text form.
    ///
    /// ```
    /// use zplane_motor::Formula;
    /// use zplane_poly::expr::Expr;
    /// let f = Formula::from(Expr::frac(Expr::symbol("T"), Expr::symbol("J_m")));
    /// assert_eq!(f.text(), "T/J_m");
    /// ```
    #[must_use]
    pub fn text(&self) -> String {
        self.expr.text(&self.format)
    }

    /// The LaTeX form.
    ///
    /// ```
    /// use zplane_motor::Formula;
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let f = Formula::new(Expr::symbol("K_T"), NumFormat::default());
    /// assert_eq!(f.latex(), "K_{T}");
    /// ```
    #[must_use]
    pub fn latex(&self) -> String {
        self.expr.latex(&self.format)
    }

    /// A whole `<math>` element, `display="block"` when `block`.
    ///
    /// ```
    /// use zplane_motor::Formula;
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let f = Formula::new(Expr::symbol("K_T"), NumFormat::default());
    /// assert_eq!(f.mathml_element(false), "<math><msub><mi>K</mi><mi>T</mi></msub></math>");
    /// ```
    #[must_use]
    pub fn mathml_element(&self, block: bool) -> String {
        self.expr.to_mathml_element(block, &self.format)
    }
}

impl From<Expr> for Formula {
    /// The formula with the default number format (exact numbers as
    /// written, floats in their shortest form).
    fn from(expr: Expr) -> Self {
        Self::new(expr, NumFormat::default())
    }
}

/// One piece of [`Prose`]: words or an inline formula.
///
/// ```
/// use zplane_motor::Inline;
/// use zplane_poly::expr::Expr;
/// assert_eq!(Inline::from("with "), Inline::Text("with ".into()));
/// assert!(matches!(Inline::from(Expr::symbol("T")), Inline::Math(_)));
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Inline {
    /// Words, as written.
    Text(String),
    /// A formula set inline.
    Math(Formula),
}

impl From<&str> for Inline {
    fn from(s: &str) -> Self {
        Inline::Text(s.to_string())
    }
}

impl From<String> for Inline {
    fn from(s: String) -> Self {
        Inline::Text(s)
    }
}

impl From<Expr> for Inline {
    fn from(e: Expr) -> Self {
        Inline::Math(Formula::from(e))
    }
}

impl From<Formula> for Inline {
    fn from(f: Formula) -> Self {
        Inline::Math(f)
    }
}

/// Text with inline formulas: a paragraph, a heading, a caption, a table
/// cell, a seed's printed form or a note.
///
/// ```
/// use zplane_motor::{Inline, Prose};
/// use zplane_poly::expr::Expr;
/// let p = Prose(vec![Inline::from("the pole of "), Inline::from(Expr::apply("NSD", vec![Expr::symbol("z")]))]);
/// assert_eq!(p.text(), "the pole of NSD(z)");
/// assert_eq!(Prose::from("0.8861").text(), "0.8861");
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Prose(pub Vec<Inline>);

impl Prose {
    /// The plain-text form: the words, and each formula as plain text.
    ///
    /// ```
    /// use zplane_motor::Prose;
    /// use zplane_poly::expr::Expr;
    /// assert_eq!(Prose::from(Expr::pow(Expr::symbol("z"), -1)).text(), "z^-1");
    /// ```
    #[must_use]
    pub fn text(&self) -> String {
        self.0
            .iter()
            .map(|p| match p {
                Inline::Text(t) => t.clone(),
                Inline::Math(f) => f.text(),
            })
            .collect()
    }

    /// The formulas it holds, in order.
    ///
    /// ```
    /// use zplane_motor::Prose;
    /// use zplane_poly::expr::Expr;
    /// assert_eq!(Prose::from(Expr::symbol("T")).formulas().count(), 1);
    /// assert_eq!(Prose::from("words").formulas().count(), 0);
    /// ```
    pub fn formulas(&self) -> impl Iterator<Item = &Formula> {
        self.0.iter().filter_map(|p| match p {
            Inline::Math(f) => Some(f),
            Inline::Text(_) => None,
        })
    }
}

impl fmt::Display for Prose {
    /// The plain-text form ([`Prose::text`]).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text())
    }
}

impl<T: Into<Inline>> From<T> for Prose {
    fn from(x: T) -> Self {
        Prose(vec![x.into()])
    }
}

/// `Prose` from pieces that are words (`&str`, `String`) or formulas
/// (`Expr`, `Formula`): `prose!["with ", m::s("T"), " fixed"]`.
macro_rules! prose {
    ($($p:expr),* $(,)?) => {
        $crate::prose::Prose(vec![$($crate::prose::Inline::from($p)),*])
    };
}
pub(crate) use prose;

/// Short constructors of the presentation tree, for the formulas the
/// derivations and the report write by hand.
pub(crate) mod m {
    use zplane_poly::expr::{Accent, Expr, Fence, Rel};

    /// A name: `K_T`, `omega_n`, `i_a*`.
    pub(crate) fn s(name: &str) -> Expr {
        Expr::symbol(name)
    }
    /// An integer.
    pub(crate) fn n(k: i64) -> Expr {
        Expr::int(k)
    }
    /// A float.
    pub(crate) fn x(v: f64) -> Expr {
        Expr::real(v)
    }
    /// `a/b`.
    pub(crate) fn frac(a: Expr, b: Expr) -> Expr {
        Expr::frac(a, b)
    }
    /// An implicit product.
    pub(crate) fn pr(f: Vec<Expr>) -> Expr {
        Expr::product(f)
    }
    /// An explicit product `a · b`.
    pub(crate) fn dot(f: Vec<Expr>) -> Expr {
        Expr::Dot(f)
    }
    /// A sum.
    pub(crate) fn sum(t: Vec<Expr>) -> Expr {
        Expr::sum(t)
    }
    /// `a - b`.
    pub(crate) fn sub(a: Expr, b: Expr) -> Expr {
        Expr::sum(vec![a, b.negate()])
    }
    /// `a^k`.
    pub(crate) fn pow(a: Expr, k: i64) -> Expr {
        Expr::pow(a, k)
    }
    /// `a = b`.
    pub(crate) fn eq(a: Expr, b: Expr) -> Expr {
        Expr::equation(a, b)
    }
    /// `a rel b`, extending a chain.
    pub(crate) fn rel(a: Expr, r: Rel, b: Expr) -> Expr {
        Expr::relation(a, r, b)
    }
    /// `e^a`.
    pub(crate) fn exp(a: Expr) -> Expr {
        Expr::call("exp", a)
    }
    /// `name(a)` for a function of the language (`sqrt`, `sin`, `cos`).
    pub(crate) fn call(name: &str, a: Expr) -> Expr {
        Expr::call(name, a)
    }
    /// `name(k)`.
    pub(crate) fn of_k(name: &str) -> Expr {
        Expr::apply(name, vec![s("k")])
    }
    /// `name(k - 1)`.
    pub(crate) fn of_k1(name: &str) -> Expr {
        Expr::apply(name, vec![sub(s("k"), n(1))])
    }
    /// `name(z)`.
    pub(crate) fn of_z(name: &str) -> Expr {
        Expr::apply(name, vec![s("z")])
    }
    /// `name(w)`.
    pub(crate) fn of_w(name: &str) -> Expr {
        Expr::apply(name, vec![s("w")])
    }
    /// `e^{j ω T}`, the unit circle at the frequency `ω`.
    pub(crate) fn ejwt() -> Expr {
        exp(pr(vec![s("j"), s("omega"), s("T")]))
    }
    /// `|a|`.
    pub(crate) fn abs(a: Expr) -> Expr {
        Expr::fenced(Fence::Bars, a)
    }
    /// `(a)`, kept.
    pub(crate) fn paren(a: Expr) -> Expr {
        Expr::fenced(Fence::Paren, a)
    }
    /// `[a]`.
    pub(crate) fn bracket(a: Expr) -> Expr {
        Expr::fenced(Fence::Bracket, a)
    }
    /// `base_sub`.
    pub(crate) fn lower(base: Expr, sub: Expr) -> Expr {
        Expr::script(base, Some(sub), None)
    }
    /// `x̂` of a name: `R̂_p`.
    pub(crate) fn hat(name: &str) -> Expr {
        Expr::accent(Accent::Hat, s(name))
    }
    /// `value unit`.
    pub(crate) fn unit(v: Expr, u: &str) -> Expr {
        Expr::unit(v, u)
    }
    /// `∫_0^T e^{A τ} dτ b`, the input matrix of the exact hold.
    pub(crate) fn hold_integral() -> Expr {
        let integral = Expr::Verbatim { text: "∫".into(), latex: "\\int".into(), atomic: true };
        let integral = Expr::script(integral, Some(n(0)), Some(s("T")));
        pr(vec![integral, exp(pr(vec![s("A"), s("tau")])), s("d"), s("tau"), s("b")])
    }
    /// `1 - a`.
    pub(crate) fn one_minus(a: Expr) -> Expr {
        sub(n(1), a)
    }
    /// `a + 1`.
    pub(crate) fn plus_one(a: Expr) -> Expr {
        sum(vec![a, n(1)])
    }
}
