//! One presentation layer: an expression tree that results render from, to
//! plain text, LaTeX and MathML, with the textbook's conventions.
//!
//! A value builds an [`Expr`] (polynomials through [`Poly::to_expr`](crate::Poly::to_expr),
//! coefficients through [`Coeff::to_expr`](crate::Coeff::to_expr)); the
//! renderers [`Expr::text`], [`Expr::latex`] and [`Expr::mathml`] write it.
//! The conventions, the same in every notation:
//!
//! * parentheses come from precedence alone, and none is redundant: a sum
//!   is parenthesised as a factor (`(z + 0.5)(z - 1)`), a product or a
//!   fraction as a divisor (`K_T T^2/(2 J_m)`), in text a fraction before
//!   another factor (`(b/J)s`) or as a numerator (`(1/3)/(z - 0.5)`),
//!   nothing else in text; in
//!   LaTeX and MathML a fraction is never parenthesised (`0.3679
//!   \frac{z + 0.7183}{z - 1}`) except as the base of a power or a
//!   superscript, a rational spelled as a fraction included
//!   (`\left(\frac{w}{ω_n}\right)^{2}`, `(1/3)^k`,
//!   `\left(\frac{1}{3}\right)^{k}`); an unsigned number after another
//!   factor, alone or as the base of a power, is parenthesised and written
//!   against it, so that two numbers never stand side by side (`6(0.5)^k`);
//! * a sum of a negative term prints `a - b`, never `a + (-b)`; a nested sum
//!   (a coefficient that is itself a sum, kept together on purpose) that
//!   follows another term is subtracted whole, negated, only when its
//!   printed form leads with a minus (`z^2 - (exp(-0.1) + 1)z`), and is
//!   added otherwise, without parentheses unless it multiplies (`(1 -
//!   a)z + a - 1`, `exp(-1) z + 1 - 2 exp(-1)`);
//! * a polynomial in parameters ([`Expr::free_sum`]) leads with a positive
//!   term, as the textbook writes its table entries (`2.736 - 6.32K`), so
//!   it leads with a minus only when it has no positive term; a
//!   polynomial in `z`, `w` or `s` keeps its descending powers (`-z^2 +
//!   0.368`); subtracted whole, either is negated in its own order;
//! * products are implicit: a number directly before a one-letter name
//!   or a function of one letter applied (`2.4z^2`, `6.32K`, `0.5y(k - 1)`),
//!   or a closing parenthesis before one (`(a + 1)z`),
//!   a space elsewhere (`0.3679 z` after a longer number, `K_T T`,
//!   `exp(-1) z`, `0.3679 (z + 0.7183)`); applied functions in a row are
//!   written against each other, `G(z)H(z)`, in text and LaTeX;
//! * powers are `z^2`, `z^-1` (`z^{2}`, `z^{-1}` in LaTeX);
//! * subscripted names: `K_T` prints `K_T`, `K_{T}`, `<msub><mi>K</mi><mi>T</mi></msub>`;
//!   trailing digits are a subscript too (`G1`, `G_{1}`,
//!   `<msub><mi>G</mi><mn>1</mn></msub>`); Greek names (`omega_n`) as Greek
//!   letters in LaTeX and MathML, and Greek letters written as themselves
//!   (`δ`, `ω_m`) as LaTeX's commands (`\delta`, `\omega_{m}`); names
//!   written against each other ([`Expr::Concat`]) spell a block diagram's
//!   starred products, `GH(z)`;
//! * beyond algebra, the nodes of displayed formulas: relation chains
//!   (`a = b ≈ c`), functions named like symbols (`I_a(z)`), explicit
//!   products (`a · b`), delimiters (`[…]`, `|…|`), lists, accents (`R̂_p`),
//!   values with units (`100 rad/s`), words, and labelled formulas; a name
//!   ending in `*` carries it as a superscript (`I_a*` → `I_{a}^{*}`, the
//!   command of a loop, as diagram names write sampled signals);
//! * numbers through the one formatter of [`number`]: exact
//!   decimals as decimals, other rationals as fractions, floats by a
//!   [`NumFormat`].
//!
//! Plain text is the expression language of [`parse`](crate::parse): what
//! [`Expr::text`] prints parses back to the same value (a property test
//! checks it for polynomials and ratios over `Q`, and, in `zplane-sym`, for
//! symbolic coefficients), except for the `×10^` spelling of
//! [`SciStyle::Times`], which is for reading only.
//!
//! # Deep trees
//!
//! The variants are public, so a caller can build a tree of any depth (a
//! loop of 10,000 [`Expr::frac`]s, say); the library's own results are 5 to
//! 30 levels deep. What each operation does with a deep tree:
//!
//! * the renderers ([`Expr::text`], [`Expr::latex`], [`Expr::mathml`] and
//!   their siblings, `Display`) recurse once per level, so they first check
//!   the depth (a recursion that stops [`MAX_DEPTH`] levels down) and write
//!   trees up to [`MAX_DEPTH`] = 256 levels. [`Expr::try_text`],
//!   [`Expr::try_latex`] and [`Expr::try_mathml`] return a [`DepthError`]
//!   (the depth and the limit) for a deeper tree; the infallible renderers
//!   write [`Expr::too_deep_marker`], `⟨expression nested deeper than 256
//!   levels⟩`, in place of the whole tree. The limit is measured, not
//!   proven: unguarded, the renderers overflowed a 2 MiB thread stack at
//!   460 to 810 levels unoptimised (the fewest for scripts, applications
//!   and lists) and at 1,700 to 3,600 with the tests' `opt-level = 1`; an 8
//!   MiB main thread holds four times as many;
//! * [`Expr::depth`], `Clone`, `PartialEq`, [`Expr::map_symbols`],
//!   [`Expr::negate`] and [`Expr::split_neg`] recurse a bounded number of
//!   levels and go on with an explicit work stack, so they take any depth;
//!   `Debug` writes the first [`MAX_DEPTH`] levels and marks the cut
//!   (`⟨deeper than 256 levels⟩`);
//! * dropping a tree is the compiler's drop of its boxes and vectors, one
//!   call per level, which an explicit [`Drop`] cannot replace without
//!   forbidding every `match` that moves a field out of an `Expr`. It was
//!   measured to overflow a 2 MiB stack at about 10,000 levels of nested
//!   sums unoptimised (21,000 of negations) and at 43,000 to 65,000 levels
//!   with `opt-level = 1`; [`Expr::drop_deep`] drops a tree of any depth.
//!
//! ```
//! use zplane_poly::expr::{Expr, NumFormat};
//! use zplane_poly::Q;
//! // 0.3679 (z + 0.7183)/(z - 1), built by hand.
//! let z = || Expr::symbol("z");
//! let n = |s: &str| Expr::exact(s.parse::<zplane_poly::Poly<Q>>().unwrap().coeff(0));
//! let g = Expr::product(vec![
//!     n("0.3679"),
//!     Expr::frac(Expr::sum(vec![z(), n("0.7183")]), Expr::sum(vec![z(), n("-1")])),
//! ]);
//! let f = NumFormat::default();
//! assert_eq!(g.text(&f), "0.3679 (z + 0.7183)/(z - 1)");
//! assert_eq!(g.latex(&f), "0.3679 \\frac{z + 0.7183}{z - 1}");
//! assert!(g.mathml(&f).starts_with("<mrow><mn>0.3679</mn>"));
//! ```

pub mod number;
mod render;
mod symbol;
mod tree;

use std::fmt;

pub use number::{Digits, NumFormat, Number, RealText, SciStyle, format_real};
pub use symbol::{symbol_latex, symbol_mathml};
pub use tree::{DepthError, MAX_DEPTH};

/// `s` escaped for XML text and attribute values (`&`, `<`, `>`, `"`), as
/// the MathML renderer writes names and words; for pages that embed the
/// MathML.
///
/// ```
/// assert_eq!(zplane_poly::expr::escape_xml("a < b & \"c\""), "a &lt; b &amp; &quot;c&quot;");
/// ```
#[must_use]
pub fn escape_xml(s: &str) -> String {
    render::escape(s)
}

use crate::coeff::Q;

/// A node of the presentation tree.
///
/// ```
/// use zplane_poly::expr::{Expr, NumFormat};
/// // Ω_m(z)/I_a(z) = 1.86667 z^-1/(1 - z^-1), golden 000.A1 (K_T T/J_m = 28/15).
/// let lhs = Expr::frac(Expr::apply("Omega_m", vec![Expr::symbol("z")]), Expr::apply("I_a", vec![Expr::symbol("z")]));
/// let zi = || Expr::pow(Expr::symbol("z"), -1);
/// let rhs = Expr::product(vec![
///     Expr::real(28.0 / 15.0),
///     Expr::frac(zi(), Expr::sum(vec![Expr::int(1), zi().negate()])),
/// ]);
/// let e = Expr::equation(lhs, rhs);
/// let f = NumFormat::significant(6);
/// assert_eq!(e.text(&f), "Omega_m(z)/I_a(z) = 1.86667 z^-1/(1 - z^-1)");
/// assert_eq!(e.latex(&f), "\\frac{\\Omega_{m}(z)}{I_{a}(z)} = 1.86667 \\frac{z^{-1}}{1 - z^{-1}}");
/// ```
///
/// `Clone`, `PartialEq` and `Debug` are written by hand, without recursion
/// (see "Deep trees" in the [module docs](self)); they behave as derived
/// ones would.
#[non_exhaustive]
pub enum Expr {
    /// A number (its sign included).
    Number(Number),
    /// A name: the variable (`z`), a parameter (`K_T`), a constant (`j`).
    Symbol(String),
    /// A function applied to an argument: `exp(-a T)`, `sqrt(2)`.
    Call(String, Box<Expr>),
    /// The negation `-x`.
    Neg(Box<Expr>),
    /// A sum of terms; a term that prints with a leading minus is subtracted.
    Sum(Vec<Expr>),
    /// A sum whose terms have no order of their own, such as the terms of a
    /// polynomial in parameters: it prints as [`Expr::Sum`] does, except
    /// that a positive term leads (see [`Expr::free_sum`]).
    FreeSum(Vec<Expr>),
    /// An implicit product of factors.
    Product(Vec<Expr>),
    /// A fraction `num/den`.
    Frac(Box<Expr>, Box<Expr>),
    /// An integer power `base^k`.
    Pow(Box<Expr>, i64),
    /// A relation chain `a = b ≈ c`: the first side, then each relation
    /// with its right-hand side. It binds loosest of all.
    Relation(Box<Expr>, Vec<(Rel, Expr)>),
    /// A function applied to arguments, a signal or a transform: `I_a(z)`,
    /// `e_a(k - 1)`, `G_dr(z)` (`G_{dr}(z)` in LaTeX). The name is itself
    /// an expression: a symbol, a signal named in free text, or a ratio
    /// (`(I_a/E_a)(e^{jωT})`).
    Apply(Box<Expr>, Vec<Expr>),
    /// A base with a subscript, a superscript or both, each an expression:
    /// `[e^{AT}]_11`, `|x|_max`, `∫_0^T`.
    Script {
        /// What carries the scripts.
        base: Box<Expr>,
        /// The subscript.
        sub: Option<Box<Expr>>,
        /// The superscript.
        sup: Option<Box<Expr>>,
    },
    /// An explicit product `a · b`: the seeds' `\frac{K}{B_1} \cdot
    /// \frac{z - A_1}{z - 1}`, or a number after another factor (`2π · 100`).
    Dot(Vec<Expr>),
    /// Delimiters around a body: `[i_a(k - 1) + i_a(k - 2)]`, `|I_a/I_a*|`.
    Fenced(Fence, Box<Expr>),
    /// A comma-separated list: `i_a, ω_m`.
    List(Vec<Expr>),
    /// An accent over a name: `R̂_p` (`\hat{R}_{p}`), `θ̈`; on a subscripted
    /// name the accent goes on the base letter.
    Accent(Accent, Box<Expr>),
    /// A value with a physical unit, set upright after a thin space:
    /// `100 rad/s`, `4.3 mH`.
    Unit(Box<Expr>, String),
    /// Words inside a formula, set upright: `none`.
    Text(String),
    /// A formula introduced by a label in words, a quad apart:
    /// `cascade:  Ω_m(z)/E_a(z) = …`.
    Labelled(String, Box<Expr>),
    /// A complex number `re + im·j`, each part spelled by the one number
    /// formatter, in one of the [`ComplexStyle`]s: compact in the exam's
    /// factors (`4586.6+1982.6i`), spaced as roots and complex coefficients
    /// print (`0.2 + 0.4j`), or with its conjugate (`0.2 ± 0.4j`). With both
    /// parts it is parenthesised like a sum as a factor, a divisor or a
    /// subtracted term: `w/(4586.6+1982.6i)`, `s - (-1+2i)`, `(0.2 + 0.4j)z`.
    /// Build it with [`Expr::complex`] or [`Expr::complex_with`].
    Complex(f64, f64, ComplexStyle),
    /// Parts written against each other, with no space or sign between
    /// them in any notation, binding like one name: the names of sampled
    /// block diagrams, where a starred product of blocks is one function
    /// spelled by concatenation (`GH(z)`, `G_{1}G_{2}H`, `GhG(z)`, a
    /// coefficient too: `2GH`). With `dotted`, a `·` separates the parts
    /// (`G·H`, `G \cdot H`), for when the plain concatenation would spell
    /// another name. A part that binds looser than a power is parenthesised
    /// (`(1/2)GH` in text), and so is the whole as the base of a power
    /// (`(GH)^2`).
    Concat {
        /// The parts, in order.
        parts: Vec<Expr>,
        /// Whether a `·` separates them.
        dotted: bool,
    },
    /// Text of a kind that has no tree of its own, kept as it prints.
    /// `atomic` says whether it may multiply without parentheses.
    Verbatim {
        /// The plain-text form.
        text: String,
        /// The LaTeX form.
        latex: String,
        /// Whether it binds like a single name (no parentheses needed as a factor).
        atomic: bool,
    },
}

/// How [`Expr::Complex`] spells a complex number. The parts always come
/// from the one number formatter under the renderer's [`NumFormat`]; a part
/// that is zero is not written (`2i`, `-0.5j`, `±0.5j`).
///
/// ```
/// use zplane_poly::expr::{ComplexStyle, Expr, NumFormat};
/// let f = NumFormat::default();
/// let z = |style| Expr::complex_with(0.2, -0.4, style);
/// assert_eq!(z(ComplexStyle::Compact).text(&f), "0.2-0.4i");
/// assert_eq!(z(ComplexStyle::Spaced).text(&f), "0.2 - 0.4j");
/// assert_eq!(z(ComplexStyle::Conjugates).text(&f), "0.2 ± 0.4j");
/// assert_eq!(z(ComplexStyle::Conjugates).latex(&f), "0.2 \\pm 0.4j");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum ComplexStyle {
    /// `4586.6+1982.6i`, `-1-2i`, `2i`: the compact notation of roots inside
    /// the exam's zero-pole and Bode factors, the unit `i`, no spaces around
    /// the sign. It is a literal: a subtracted root stays as written,
    /// `s - (-1-2i)`.
    Compact,
    /// `0.2 + 0.4j`, `0.2 - 0.4j`, `-0.5j`: roots and complex coefficients,
    /// the unit `j`, the sign spaced. It behaves as the sum `re + im j` it
    /// stands for: a term with a negative real part is subtracted whole
    /// (`z - (0.2 - 0.4j)`), a negative imaginary one alone is subtracted
    /// (`z - 0.5j`).
    Spaced,
    /// `0.2 ± 0.4j`, `±0.5j`: the number and its conjugate at once, as a list
    /// of roots writes a pair (the sign of the imaginary part is not used).
    Conjugates,
}

/// A relation of [`Expr::Relation`].
///
/// ```
/// use zplane_poly::expr::{Expr, NumFormat, Rel};
/// // Seed 001, problem 5: ω ≪ π/T.
/// let e = Expr::relation(Expr::symbol("omega"), Rel::MuchLess, Expr::frac(Expr::symbol("pi"), Expr::symbol("T")));
/// assert_eq!(e.latex(&NumFormat::default()), "\\omega \\ll \\frac{\\pi}{T}");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Rel {
    /// `=`
    Eq,
    /// `≈` (`\approx`)
    Approx,
    /// `<`
    Lt,
    /// `>`
    Gt,
    /// `≤` (`\le`)
    Le,
    /// `≥` (`\ge`)
    Ge,
    /// `≪` (`\ll`)
    MuchLess,
    /// `⇒` (`\implies`)
    Implies,
}

impl Rel {
    /// The plain-text sign: `=`, `≈`, `<`, `>`, `≤`, `≥`, `≪`, `⇒`.
    ///
    /// ```
    /// assert_eq!(zplane_poly::expr::Rel::Approx.text(), "≈");
    /// ```
    #[must_use]
    pub fn text(self) -> &'static str {
        match self {
            Rel::Eq => "=",
            Rel::Approx => "≈",
            Rel::Lt => "<",
            Rel::Gt => ">",
            Rel::Le => "≤",
            Rel::Ge => "≥",
            Rel::MuchLess => "≪",
            Rel::Implies => "⇒",
        }
    }

    /// The LaTeX command: `=`, `\approx`, `<`, `>`, `\le`, `\ge`, `\ll`,
    /// `\implies`.
    ///
    /// ```
    /// assert_eq!(zplane_poly::expr::Rel::MuchLess.latex(), "\\ll");
    /// ```
    #[must_use]
    pub fn latex(self) -> &'static str {
        match self {
            Rel::Eq => "=",
            Rel::Approx => "\\approx",
            Rel::Lt => "<",
            Rel::Gt => ">",
            Rel::Le => "\\le",
            Rel::Ge => "\\ge",
            Rel::MuchLess => "\\ll",
            Rel::Implies => "\\implies",
        }
    }
}

/// The delimiters of [`Expr::Fenced`].
///
/// ```
/// use zplane_poly::expr::{Expr, Fence, NumFormat};
/// let e = Expr::fenced(Fence::Bracket, Expr::sum(vec![Expr::symbol("a"), Expr::int(1)]));
/// assert_eq!(e.mathml(&NumFormat::default()), "<mrow><mo>[</mo><mrow><mi>a</mi><mo>+</mo><mn>1</mn></mrow><mo>]</mo></mrow>");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Fence {
    /// `( … )`
    Paren,
    /// `[ … ]`
    Bracket,
    /// `| … |`, the absolute value.
    Bars,
    /// `… |`, a value taken at a point (`G(z)|_{z = …}` with
    /// [`Expr::script`]): LaTeX `\left. … \right|`.
    Evaluated,
}

/// The accents of [`Expr::Accent`].
///
/// ```
/// use zplane_poly::expr::{Accent, Expr, NumFormat};
/// // J_m θ̈ = K_T i_a.
/// let e = Expr::accent(Accent::Ddot, Expr::symbol("theta"));
/// assert_eq!(e.latex(&NumFormat::default()), "\\ddot{\\theta}");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Accent {
    /// `x̂` (`\hat`), an estimate or a model's value.
    Hat,
    /// `ẋ` (`\dot`), a time derivative.
    Dot,
    /// `ẍ` (`\ddot`), a second time derivative.
    Ddot,
}

impl Expr {
    /// An exact rational.
    ///
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let f = NumFormat::default();
    /// // 46/125 is the finite decimal 0.368; 171/395 is not a finite decimal.
    /// assert_eq!(Expr::exact(Q::new(46.into(), 125.into())).text(&f), "0.368");
    /// assert_eq!(Expr::exact(Q::new(171.into(), 395.into())).latex(&f), "\\frac{171}{395}");
    /// ```
    #[must_use]
    pub fn exact(q: Q) -> Expr {
        Expr::Number(Number::Exact(q))
    }

    /// A float.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// // Shortest round-trip digits by default, or the format's digits.
    /// assert_eq!(Expr::real(0.1 + 0.2).text(&NumFormat::default()), "0.30000000000000004");
    /// assert_eq!(Expr::real(7.316798779e-05).text(&NumFormat::significant(5)), "7.3168e-05");
    /// ```
    #[must_use]
    pub fn real(x: f64) -> Expr {
        Expr::Number(Number::Real(x))
    }

    /// The complex number `re + im i`, printed compactly (`1+2i`); see
    /// [`Expr::Complex`]. An imaginary part of zero gives the real number.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let f = NumFormat::significant(5);
    /// // A pole of the exam's (6.1): 4586.620003 + 1982.604016 i.
    /// let r = Expr::complex(4586.620003, 1982.604016);
    /// let w = Expr::frac(Expr::symbol("w"), r.clone());
    /// assert_eq!(w.text(&f), "w/(4586.6+1982.6i)");
    /// assert_eq!(w.latex(&f), "\\frac{w}{4586.6+1982.6i}");
    /// let s = Expr::sum(vec![Expr::symbol("s"), Expr::complex(-1.0, -2.0).negate()]);
    /// assert_eq!(s.text(&f), "s - (-1-2i)");
    /// assert_eq!(Expr::complex(0.0, -2.0).text(&f), "-2i");
    /// assert_eq!(Expr::complex(0.5, 0.0), Expr::real(0.5));
    /// ```
    #[must_use]
    pub fn complex(re: f64, im: f64) -> Expr {
        Expr::complex_with(re, im, ComplexStyle::Compact)
    }

    /// The complex number `re + im j` in the given spelling (see
    /// [`ComplexStyle`]); an imaginary part of zero gives the real number.
    ///
    /// ```
    /// use zplane_poly::expr::{ComplexStyle, Expr, NumFormat};
    /// let f = NumFormat::significant(6);
    /// // The poles of z^2 - 0.4z + 0.2 (Example 4.3.11): 0.2 ± 0.4j by hand.
    /// assert_eq!(Expr::complex_with(0.2, 0.4, ComplexStyle::Spaced).text(&f), "0.2 + 0.4j");
    /// assert_eq!(Expr::complex_with(0.2, 0.4, ComplexStyle::Conjugates).text(&f), "0.2 ± 0.4j");
    /// // A subtracted root: z - (0.2 + 0.4j), and a lone imaginary part.
    /// let s = Expr::sum(vec![Expr::symbol("z"), Expr::complex_with(-0.2, -0.4, ComplexStyle::Spaced)]);
    /// assert_eq!(s.text(&f), "z - (0.2 + 0.4j)");
    /// assert_eq!(Expr::complex_with(0.0, -0.5, ComplexStyle::Spaced).text(&f), "-0.5j");
    /// assert_eq!(Expr::complex_with(0.0, 0.5, ComplexStyle::Conjugates).text(&f), "±0.5j");
    /// assert_eq!(Expr::complex_with(2.0, 0.0, ComplexStyle::Conjugates), Expr::real(2.0));
    /// ```
    #[must_use]
    pub fn complex_with(re: f64, im: f64, style: ComplexStyle) -> Expr {
        if im == 0.0 { Expr::real(re) } else { Expr::Complex(re, im, style) }
    }

    /// An integer.
    ///
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// assert_eq!(Expr::int(-3), Expr::exact(Q::from_integer((-3).into())));
    /// assert_eq!(Expr::int(-3).text(&NumFormat::default()), "-3");
    /// ```
    #[must_use]
    pub fn int(n: i64) -> Expr {
        Expr::exact(Q::from_integer(n.into()))
    }

    /// A name (`z`, `K_T`, `omega_n`).
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let f = NumFormat::default();
    /// assert_eq!(Expr::symbol("K_T").text(&f), "K_T");
    /// assert_eq!(Expr::symbol("K_T").latex(&f), "K_{T}");
    /// assert_eq!(Expr::symbol("omega_n").latex(&f), "\\omega_{n}");
    /// ```
    #[must_use]
    pub fn symbol(name: &str) -> Expr {
        Expr::Symbol(name.to_string())
    }

    /// `name(arg)`.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let e = Expr::call("exp", Expr::product(vec![Expr::int(-1), Expr::symbol("a"), Expr::symbol("T")]));
    /// assert_eq!(e.text(&NumFormat::default()), "exp(-a T)");
    /// ```
    #[must_use]
    pub fn call(name: &str, arg: Expr) -> Expr {
        Expr::Call(name.to_string(), Box::new(arg))
    }

    /// The sum of `terms`: no term is `0`, one term stands alone, none is `0`.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let z = Expr::symbol("z");
    /// let f = NumFormat::default();
    /// // Zero terms go; a negative term is subtracted.
    /// assert_eq!(Expr::sum(vec![z.clone(), Expr::int(0), Expr::int(-1)]).text(&f), "z - 1");
    /// assert_eq!(Expr::sum(vec![z.clone()]), z);
    /// assert!(Expr::sum(vec![]).is_zero());
    /// ```
    #[must_use]
    pub fn sum(terms: Vec<Expr>) -> Expr {
        let mut t: Vec<Expr> = terms.into_iter().filter(|e| !e.is_zero()).collect();
        match t.len() {
            0 => Expr::int(0),
            1 => t.pop().unwrap_or_else(|| Expr::int(0)),
            _ => Expr::Sum(t),
        }
    }

    /// A sum whose terms may print in any order, as the textbook writes a
    /// polynomial in parameters: in its canonical order, except that when
    /// the first term prints with a minus and another does not, the terms
    /// before the first that does not move to the end (`2.736 - 6.32K`, not
    /// `-6.32K + 2.736`; `0.4 + 2.4 - K`; `6.32K - 1` as it is). The value
    /// is the same; only the order of the printed terms changes, so the
    /// text parses back to it. As a later term of a sum it is added when
    /// it has a positive term (`w^2 + 2.736 - 6.32K`, `(1 - a)z`), and
    /// subtracted whole, negated term by term in its canonical order, when
    /// it has none (`z - (K + 1)`). A sum whose order means something (a
    /// polynomial in `z`, in descending powers) is an [`Expr::sum`]. Zero
    /// terms go; one term stands alone.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let f = NumFormat::default();
    /// let k = |c: f64| Expr::product(vec![Expr::real(c), Expr::symbol("K")]);
    /// // Example 4.5.4: the textbook's `2.736 - 6.32K` and `6.32K - 1`.
    /// let a = Expr::free_sum(vec![k(-6.32), Expr::real(2.736)]);
    /// assert_eq!(a.text(&f), "2.736 - 6.32K");
    /// assert_eq!(Expr::free_sum(vec![k(6.32), Expr::int(-1)]).text(&f), "6.32K - 1");
    /// let p = Expr::free_sum(vec![Expr::symbol("K").negate(), Expr::real(0.4), Expr::real(2.4)]);
    /// assert_eq!(p.text(&f), "0.4 + 2.4 - K");
    /// // No positive term: the order stays.
    /// assert_eq!(Expr::free_sum(vec![k(-1.0), Expr::int(-1)]).text(&f), "-K - 1");
    /// // A later term: added with its positive term first, or, without
    /// // one, subtracted whole.
    /// let w = Expr::sum(vec![Expr::pow(Expr::symbol("w"), 2), a]);
    /// assert_eq!(w.text(&f), "w^2 + 2.736 - 6.32K");
    /// let n = Expr::free_sum(vec![k(-1.0), Expr::int(-1)]);
    /// assert_eq!(Expr::sum(vec![Expr::symbol("z"), n]).text(&f), "z - (K + 1)");
    /// // A plain sum keeps its order.
    /// assert_eq!(Expr::sum(vec![k(-6.32), Expr::real(2.736)]).text(&f), "-6.32K + 2.736");
    /// ```
    #[must_use]
    pub fn free_sum(terms: Vec<Expr>) -> Expr {
        match Expr::sum(terms) {
            Expr::Sum(t) => Expr::FreeSum(t),
            e => e,
        }
    }

    /// The product of `factors`: factors `1` are dropped (a leading `-1`
    /// becomes a negation), nested products are flattened, a zero factor
    /// gives `0`.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let f = NumFormat::default();
    /// let k = Expr::symbol("K");
    /// assert_eq!(Expr::product(vec![Expr::int(-1), k.clone()]).text(&f), "-K");
    /// assert_eq!(Expr::product(vec![Expr::int(2), Expr::int(1), Expr::symbol("z")]).text(&f), "2z");
    /// assert!(Expr::product(vec![k, Expr::int(0)]).is_zero());
    /// ```
    #[must_use]
    pub fn product(factors: Vec<Expr>) -> Expr {
        let mut out = Vec::new();
        let mut negative = false;
        for f in factors {
            match f {
                Expr::Product(inner) => out.extend(inner),
                Expr::Number(ref n) if n.is_one() => {}
                Expr::Number(ref n) if n.neg().is_one() => negative = !negative,
                e if e.is_zero() => return Expr::int(0),
                e => out.push(e),
            }
        }
        let p = match out.len() {
            0 => Expr::int(1),
            1 => out.pop().unwrap_or_else(|| Expr::int(1)),
            _ => Expr::Product(out),
        };
        if negative { p.negate() } else { p }
    }

    /// `num/den`; a denominator `1` gives the numerator.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let z = Expr::symbol("z");
    /// assert_eq!(Expr::frac(z.clone(), Expr::int(1)), z);
    /// let g = Expr::frac(Expr::int(1), Expr::sum(vec![z, Expr::int(-1)]));
    /// assert_eq!(g.text(&NumFormat::default()), "1/(z - 1)");
    /// assert_eq!(g.latex(&NumFormat::default()), "\\frac{1}{z - 1}");
    /// ```
    #[must_use]
    pub fn frac(num: Expr, den: Expr) -> Expr {
        if matches!(&den, Expr::Number(n) if n.is_one()) {
            return num;
        }
        Expr::Frac(Box::new(num), Box::new(den))
    }

    /// `base^k`; `k = 1` gives the base, `k = 0` gives `1`.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let z = || Expr::symbol("z");
    /// assert!(Expr::pow(z(), 0).is_one());
    /// assert_eq!(Expr::pow(z(), 1), z());
    /// assert_eq!(Expr::pow(z(), -2).text(&NumFormat::default()), "z^-2");
    /// assert_eq!(Expr::pow(z(), -2).latex(&NumFormat::default()), "z^{-2}");
    /// ```
    #[must_use]
    pub fn pow(base: Expr, k: i64) -> Expr {
        match k {
            0 => Expr::int(1),
            1 => base,
            _ => Expr::Pow(Box::new(base), k),
        }
    }

    /// The relation `lhs rel rhs`; a relation chain is extended:
    /// `Expr::relation(Expr::relation(a, Rel::Eq, b), Rel::Approx, c)` is
    /// `a = b ≈ c`.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat, Rel};
    /// let v = Expr::symbol("v");
    /// let e = Expr::relation(v, Rel::Approx, Expr::symbol("omega"));
    /// assert_eq!(e.latex(&NumFormat::default()), "v \\approx \\omega");
    /// ```
    #[must_use]
    pub fn relation(lhs: Expr, rel: Rel, rhs: Expr) -> Expr {
        match lhs {
            Expr::Relation(first, mut rest) => {
                rest.push((rel, rhs));
                Expr::Relation(first, rest)
            }
            lhs => Expr::Relation(Box::new(lhs), vec![(rel, rhs)]),
        }
    }

    /// `lhs = rhs`.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let e = Expr::equation(Expr::symbol("T"), Expr::real(2e-4));
    /// assert_eq!(e.text(&NumFormat::default()), "T = 0.0002");
    /// ```
    #[must_use]
    pub fn equation(lhs: Expr, rhs: Expr) -> Expr {
        Expr::relation(lhs, Rel::Eq, rhs)
    }

    /// `name(args…)`, a function named like a symbol (`I_a(z)`).
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let e = Expr::apply("e_a", vec![Expr::sum(vec![Expr::symbol("k"), Expr::int(-1)])]);
    /// assert_eq!(e.text(&NumFormat::default()), "e_a(k - 1)");
    /// assert_eq!(e.latex(&NumFormat::default()), "e_{a}(k - 1)");
    /// ```
    #[must_use]
    pub fn apply(name: &str, args: Vec<Expr>) -> Expr {
        Expr::Apply(Box::new(Expr::symbol(name)), args)
    }

    /// `name(args…)` with any expression as the name: a signal named in
    /// free text, or a ratio evaluated at a point.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// // (I_a/E_a)(e^{jωT}), the frequency response of I_a/E_a.
    /// let g = Expr::frac(Expr::symbol("I_a"), Expr::symbol("E_a"));
    /// let jwt = Expr::product(vec![Expr::symbol("j"), Expr::symbol("omega"), Expr::symbol("T")]);
    /// let e = Expr::apply_expr(g, vec![Expr::call("exp", jwt)]);
    /// let f = NumFormat::default();
    /// assert_eq!(e.text(&f), "(I_a/E_a)(exp(j omega T))");
    /// assert_eq!(e.latex(&f), "\\frac{I_{a}}{E_{a}}(e^{j \\omega T})");
    /// ```
    #[must_use]
    pub fn apply_expr(name: Expr, args: Vec<Expr>) -> Expr {
        Expr::Apply(Box::new(name), args)
    }

    /// `base` with a subscript and a superscript (either may be absent;
    /// with neither it is `base`).
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, Fence, NumFormat};
    /// // [e^{A T}]_11, the entry of a matrix exponential.
    /// let at = Expr::product(vec![Expr::symbol("A"), Expr::symbol("T")]);
    /// let e = Expr::script(Expr::fenced(Fence::Bracket, Expr::call("exp", at)), Some(Expr::int(11)), None);
    /// let f = NumFormat::default();
    /// assert_eq!(e.text(&f), "[exp(A T)]_11");
    /// assert_eq!(e.latex(&f), "[e^{A T}]_{11}");
    /// assert_eq!(
    ///     Expr::script(Expr::symbol("x"), None, Some(Expr::symbol("c"))).mathml(&f),
    ///     "<msup><mi>x</mi><mi>c</mi></msup>"
    /// );
    /// ```
    #[must_use]
    pub fn script(base: Expr, sub: Option<Expr>, sup: Option<Expr>) -> Expr {
        if sub.is_none() && sup.is_none() {
            return base;
        }
        Expr::Script { base: Box::new(base), sub: sub.map(Box::new), sup: sup.map(Box::new) }
    }

    /// The concatenation of `parts` ([`Expr::Concat`]), `·`-separated when
    /// `dotted`; a single part stands alone.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// // GH(z) = Z{G(s)H(s)}, and G1G2H of blocks G1, G2, H.
    /// let gh = Expr::concat(vec![Expr::symbol("G"), Expr::symbol("H")], false);
    /// let e = Expr::apply_expr(gh, vec![Expr::symbol("z")]);
    /// let f = NumFormat::default();
    /// assert_eq!(e.text(&f), "GH(z)");
    /// assert_eq!(e.mathml(&f), "<mrow><mrow><mi>G</mi><mi>H</mi></mrow><mo>\u{2061}</mo><mrow><mo>(</mo><mi>z</mi><mo>)</mo></mrow></mrow>");
    /// let g12h = Expr::concat(vec![Expr::symbol("G1"), Expr::symbol("G2"), Expr::symbol("H")], false);
    /// assert_eq!(g12h.text(&f), "G1G2H");
    /// assert_eq!(g12h.latex(&f), "G_{1}G_{2}H");
    /// let dotted = Expr::concat(vec![Expr::symbol("G"), Expr::symbol("H")], true);
    /// assert_eq!((dotted.text(&f), dotted.latex(&f)), ("G·H".to_string(), "G \\cdot H".to_string()));
    /// assert_eq!(Expr::concat(vec![Expr::symbol("G")], true), Expr::symbol("G"));
    /// ```
    #[must_use]
    pub fn concat(mut parts: Vec<Expr>, dotted: bool) -> Expr {
        if parts.len() == 1 {
            return parts.remove(0);
        }
        Expr::Concat { parts, dotted }
    }

    /// The tree with every [`Expr::Symbol`] for which `f` gives a
    /// replacement replaced (names inside applied functions and accents
    /// included): a presentation rename such as `Ah_1` → `Â_1`.
    ///
    /// ```
    /// use zplane_poly::expr::{Accent, Expr, NumFormat};
    /// let e = Expr::sum(vec![Expr::symbol("z"), Expr::symbol("Ah_1").negate()]);
    /// let e = e.map_symbols(&mut |s| (s == "Ah_1").then(|| Expr::accent(Accent::Hat, Expr::symbol("A_1"))));
    /// assert_eq!(e.latex(&NumFormat::default()), "z - \\hat{A}_{1}");
    /// ```
    #[must_use]
    pub fn map_symbols(self, f: &mut dyn FnMut(&str) -> Option<Expr>) -> Expr {
        // Rebuilt without recursion, so that a tree of any depth is renamed.
        let out = self.rebuild(&mut |e| match e {
            Expr::Symbol(s) => Some(f(s).unwrap_or_else(|| Expr::Symbol(s.clone()))),
            _ => None,
        });
        self.drop_deep();
        out
    }

    /// `value unit`.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let e = Expr::unit(Expr::int(100), "Hz");
    /// assert_eq!(e.latex(&NumFormat::default()), "100\\,\\mathrm{Hz}");
    /// ```
    #[must_use]
    pub fn unit(value: Expr, unit: &str) -> Expr {
        Expr::Unit(Box::new(value), unit.to_string())
    }

    /// `body` between delimiters.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, Fence, NumFormat};
    /// let e = Expr::fenced(Fence::Bars, Expr::symbol("x"));
    /// assert_eq!(e.text(&NumFormat::default()), "|x|");
    /// ```
    #[must_use]
    pub fn fenced(fence: Fence, body: Expr) -> Expr {
        Expr::Fenced(fence, Box::new(body))
    }

    /// The accent over `body`.
    ///
    /// ```
    /// use zplane_poly::expr::{Accent, Expr, NumFormat};
    /// let e = Expr::accent(Accent::Hat, Expr::symbol("R_p"));
    /// assert_eq!(e.latex(&NumFormat::default()), "\\hat{R}_{p}");
    /// ```
    #[must_use]
    pub fn accent(accent: Accent, body: Expr) -> Expr {
        Expr::Accent(accent, Box::new(body))
    }

    /// `label` (words) before `body`.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let e = Expr::labelled("exact:", Expr::symbol("x"));
    /// assert_eq!(e.latex(&NumFormat::default()), "\\text{exact:}\\quad x");
    /// ```
    #[must_use]
    pub fn labelled(label: &str, body: Expr) -> Expr {
        Expr::Labelled(label.to_string(), Box::new(body))
    }

    /// Whether this is the number zero.
    ///
    /// ```
    /// use zplane_poly::expr::Expr;
    /// assert!(Expr::real(0.0).is_zero() && Expr::int(0).is_zero());
    /// assert!(!Expr::symbol("x").is_zero() && !Expr::real(1e-300).is_zero());
    /// ```
    #[must_use]
    pub fn is_zero(&self) -> bool {
        match self {
            Expr::Number(Number::Exact(q)) => num_traits::Zero::is_zero(q),
            Expr::Number(Number::Real(x)) => *x == 0.0,
            _ => false,
        }
    }

    /// Whether this is the number one.
    ///
    /// ```
    /// use zplane_poly::expr::Expr;
    /// assert!(Expr::real(1.0).is_one() && Expr::int(1).is_one());
    /// assert!(!Expr::real(1.0 + f64::EPSILON).is_one() && !Expr::symbol("one").is_one());
    /// ```
    #[must_use]
    pub fn is_one(&self) -> bool {
        matches!(self, Expr::Number(n) if n.is_one())
    }

    /// The negation, simplified: a number changes sign, `-(-x)` is `x`, a
    /// product negates its first factor, a fraction its numerator.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let x = Expr::symbol("x");
    /// assert_eq!(Expr::int(3).negate(), Expr::int(-3));
    /// assert_eq!(x.clone().negate().negate(), x);
    /// let e = Expr::product(vec![Expr::int(2), Expr::symbol("z")]).negate();
    /// assert_eq!(e.text(&NumFormat::default()), "-2z");
    /// ```
    #[must_use]
    pub fn negate(self) -> Expr {
        if let Some(m) = self.split_neg() {
            self.drop_deep();
            return m;
        }
        // -(a/b) is (-a)/b: down the numerators without recursion, so that
        // a fraction of any depth is negated.
        let mut dens = Vec::new();
        let mut e = self;
        loop {
            match e {
                Expr::Frac(n, d) => {
                    dens.push(d);
                    e = *n;
                }
                other => {
                    e = other;
                    break;
                }
            }
        }
        let mut out = match e {
            Expr::Number(n) => Expr::Number(n.neg()),
            Expr::Complex(re, im, ComplexStyle::Spaced) if re == 0.0 => {
                Expr::Complex(re, -im, ComplexStyle::Spaced)
            }
            Expr::Product(mut f) if matches!(f.first(), Some(Expr::Number(_))) => {
                f[0] = f[0].clone().negate();
                Expr::Product(f)
            }
            e => Expr::Neg(Box::new(e)),
        };
        for d in dens.into_iter().rev() {
            out = Expr::Frac(Box::new(out), d);
        }
        out
    }

    /// The magnitude when the node prints with a leading minus: a negative
    /// number, a negation, a product or fraction that starts with one.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// assert_eq!(Expr::int(-2).split_neg(), Some(Expr::int(2)));
    /// assert_eq!(Expr::symbol("x").split_neg(), None);
    /// let m = Expr::product(vec![Expr::int(-2), Expr::symbol("z")]).split_neg().unwrap();
    /// assert_eq!(m.text(&NumFormat::default()), "2z");
    /// ```
    #[must_use]
    pub fn split_neg(&self) -> Option<Expr> {
        /// A node above the one whose sign decides.
        enum Up<'a> {
            /// A product, whose first factor is below.
            Product(&'a [Expr]),
            /// A fraction, whose numerator is below.
            Frac(&'a Expr),
        }
        // Down the first factors and numerators without recursion, so that
        // a tree of any depth is split; the path is kept only for a node
        // that has a sign to split.
        fn down<'a>(mut e: &'a Expr, mut path: Option<&mut Vec<Up<'a>>>) -> &'a Expr {
            loop {
                let up = match e {
                    Expr::Product(f) if !f.is_empty() => {
                        e = &f[0];
                        Up::Product(f)
                    }
                    Expr::Frac(n, d) => {
                        e = &**n;
                        Up::Frac(d)
                    }
                    _ => return e,
                };
                if let Some(p) = path.as_deref_mut() {
                    p.push(up);
                }
            }
        }
        let e = down(self, None);
        let mut m = match e {
            Expr::Number(n) if n.is_negative() => Expr::Number(n.neg()),
            Expr::Neg(x) => (**x).clone(),
            // `-0.5j` in the spaced style is the product `-0.5 j`.
            Expr::Complex(re, im, ComplexStyle::Spaced) if *re == 0.0 && *im < 0.0 => {
                Expr::Complex(*re, -im, ComplexStyle::Spaced)
            }
            _ => return None,
        };
        let mut path = Vec::new();
        down(self, Some(&mut path));
        for up in path.into_iter().rev() {
            m = match up {
                // A leading factor that becomes one goes.
                Up::Product(f) if m.is_one() => {
                    let mut g = f[1..].to_vec();
                    if g.len() == 1 { g.remove(0) } else { Expr::Product(g) }
                }
                Up::Product(f) => {
                    let mut g = Vec::with_capacity(f.len());
                    g.push(m);
                    g.extend(f[1..].iter().cloned());
                    Expr::Product(g)
                }
                Up::Frac(d) => Expr::Frac(Box::new(m), Box::new(d.clone())),
            };
        }
        Some(m)
    }

    /// Plain text in the expression language (see the module docs); for a
    /// tree deeper than [`MAX_DEPTH`] levels, the
    /// [marker](Expr::too_deep_marker) (see [`Expr::try_text`]).
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let z = Expr::symbol("z");
    /// let e = Expr::sum(vec![Expr::product(vec![Expr::real(2.4), Expr::pow(z, 2)]), Expr::real(-1.0)]);
    /// assert_eq!(e.text(&NumFormat::default()), "2.4z^2 - 1");
    /// ```
    #[must_use]
    pub fn text(&self, f: &NumFormat) -> String {
        render::render(self, f, render::Notation::Text { spaced: false })
    }

    /// Plain text as [`Expr::text`] writes it, or the [`DepthError`] of a
    /// tree deeper than [`MAX_DEPTH`] levels.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let f = NumFormat::default();
    /// assert_eq!(Expr::pow(Expr::symbol("z"), -1).try_text(&f).unwrap(), "z^-1");
    /// // 1/(1 + 1/(1 + …)), a continued fraction 300 fractions deep.
    /// let mut e = Expr::int(1);
    /// for _ in 0..300 {
    ///     e = Expr::frac(Expr::int(1), Expr::sum(vec![Expr::int(1), e]));
    /// }
    /// assert_eq!(e.try_text(&f).unwrap_err().depth, 601);
    /// assert_eq!(e.text(&f), Expr::too_deep_marker().text(&f));
    /// ```
    pub fn try_text(&self, f: &NumFormat) -> Result<String, DepthError> {
        render::try_render(self, f, render::Notation::Text { spaced: false })
    }

    /// LaTeX as [`Expr::latex`] writes it, or the [`DepthError`] of a tree
    /// deeper than [`MAX_DEPTH`] levels.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, MAX_DEPTH, NumFormat};
    /// let f = NumFormat::default();
    /// assert_eq!(Expr::pow(Expr::symbol("z"), -1).try_latex(&f).unwrap(), "z^{-1}");
    /// let mut e = Expr::symbol("x");
    /// for _ in 0..MAX_DEPTH {
    ///     e = Expr::fenced(zplane_poly::expr::Fence::Bracket, e);
    /// }
    /// assert!(e.try_latex(&f).is_err());
    /// ```
    pub fn try_latex(&self, f: &NumFormat) -> Result<String, DepthError> {
        render::try_render(self, f, render::Notation::Latex)
    }

    /// MathML as [`Expr::mathml`] writes it, or the [`DepthError`] of a
    /// tree deeper than [`MAX_DEPTH`] levels.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, MAX_DEPTH, NumFormat};
    /// let f = NumFormat::default();
    /// assert_eq!(Expr::symbol("z").try_mathml(&f).unwrap(), "<mi>z</mi>");
    /// let mut e = Expr::symbol("x");
    /// for _ in 0..MAX_DEPTH {
    ///     e = Expr::sum(vec![Expr::symbol("x"), e]);
    /// }
    /// assert_eq!(e.try_mathml(&f).unwrap_err().limit, MAX_DEPTH);
    /// ```
    pub fn try_mathml(&self, f: &NumFormat) -> Result<String, DepthError> {
        render::try_render(self, f, render::Notation::MathMl)
    }

    /// What the infallible renderers (`text`, `text_spaced`, `text_ratio`,
    /// `latex`, `mathml`, `Display`) write for a tree deeper than
    /// [`MAX_DEPTH`] levels, in place of the whole tree: the words
    /// `⟨expression nested deeper than 256 levels⟩`.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let f = NumFormat::default();
    /// let m = Expr::too_deep_marker();
    /// assert_eq!(m.text(&f), "⟨expression nested deeper than 256 levels⟩");
    /// assert_eq!(m.latex(&f), "\\text{⟨expression nested deeper than 256 levels⟩}");
    /// assert_eq!(m.mathml(&f), "<mtext>⟨expression nested deeper than 256 levels⟩</mtext>");
    /// ```
    #[must_use]
    pub fn too_deep_marker() -> Expr {
        Expr::Text(format!("⟨expression nested deeper than {MAX_DEPTH} levels⟩"))
    }

    /// Plain text with fractions written `a / b`, spaced, unless the
    /// denominator is a number: the form of rational functions of parameters
    /// (`K_T T^2 / (2 J_m)`, `(K + 1)/3`).
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let s = Expr::symbol;
    /// let e = Expr::frac(
    ///     Expr::product(vec![s("K_T"), Expr::pow(s("T"), 2)]),
    ///     Expr::product(vec![Expr::int(2), s("J_m")]),
    /// );
    /// let f = NumFormat::default();
    /// assert_eq!(e.text_spaced(&f), "K_T T^2 / (2 J_m)");
    /// assert_eq!(e.text(&f), "K_T T^2/(2 J_m)");
    /// ```
    #[must_use]
    pub fn text_spaced(&self, f: &NumFormat) -> String {
        render::render(self, f, render::Notation::Text { spaced: true })
    }

    /// Plain text of a ratio of polynomials whose coefficients may be
    /// fractions of parameters: the fractions inside spaced as in
    /// [`Expr::text_spaced`], the outermost slash not (`(1 / Lp)/(s + Rp /
    /// Lp)`), so the two levels read apart. Other trees print as
    /// [`Expr::text_spaced`] does.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let s = Expr::symbol;
    /// let lp = |e: Expr| Expr::frac(e, s("Lp"));
    /// let g = Expr::frac(lp(Expr::int(1)), Expr::sum(vec![s("s"), lp(s("Rp"))]));
    /// let f = NumFormat::default();
    /// assert_eq!(g.text_ratio(&f), "(1 / Lp)/(s + Rp / Lp)");
    /// assert_eq!(g.clone().negate().text_ratio(&f), "-(1 / Lp)/(s + Rp / Lp)");
    /// assert_eq!(g.text(&f), "(1/Lp)/(s + Rp/Lp)");
    /// ```
    #[must_use]
    pub fn text_ratio(&self, f: &NumFormat) -> String {
        render::render_ratio_text(self, f)
    }

    /// LaTeX (`\frac{..}{..}`, `z^{-1}`, `K_{T}`, `\left(..\right)`).
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let s = Expr::symbol;
    /// let e = Expr::frac(
    ///     Expr::product(vec![s("K_T"), Expr::pow(s("T"), 2)]),
    ///     Expr::product(vec![Expr::int(2), s("J_m")]),
    /// );
    /// assert_eq!(e.latex(&NumFormat::default()), "\\frac{K_{T} T^{2}}{2 J_{m}}");
    /// ```
    #[must_use]
    pub fn latex(&self, f: &NumFormat) -> String {
        render::render(self, f, render::Notation::Latex)
    }

    /// Presentation MathML, the content of a `<math>` element (one `<mrow>`
    /// or a single token element).
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let f = NumFormat::default();
    /// assert_eq!(Expr::symbol("z").mathml(&f), "<mi>z</mi>");
    /// assert_eq!(Expr::int(2).mathml(&f), "<mn>2</mn>");
    /// ```
    #[must_use]
    pub fn mathml(&self, f: &NumFormat) -> String {
        render::render(self, f, render::Notation::MathMl)
    }

    /// A whole `<math>` element, `display="block"` when `block`.
    ///
    /// ```
    /// use zplane_poly::expr::{Expr, NumFormat};
    /// let e = Expr::pow(Expr::symbol("z"), -1);
    /// assert_eq!(
    ///     e.to_mathml_element(false, &NumFormat::default()),
    ///     "<math><msup><mi>z</mi><mrow><mo>\u{2212}</mo><mn>1</mn></mrow></msup></math>"
    /// );
    /// ```
    #[must_use]
    pub fn to_mathml_element(&self, block: bool, f: &NumFormat) -> String {
        let attr = if block { " display=\"block\"" } else { "" };
        format!("<math{attr}>{}</math>", self.mathml(f))
    }
}

impl fmt::Display for Expr {
    /// Plain text; a precision (`{:.4}`) is a number of decimal places.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let nf = NumFormat::with_digits(f.precision().map(Digits::Decimals));
        f.write_str(&self.text(&nf))
    }
}

/// Precedence levels of the renderers, loosest first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) enum Prec {
    Rel,
    Sum,
    Product,
    Unary,
    Power,
    Atom,
}

#[cfg(test)]
mod tests;
