//! Reduction of a diagram by the starred-transform algebra.
//!
//! Method (DESIGN.md, "Sampled block diagrams"; textbook section 4.3):
//!
//! 1. The unknowns are the sampler outputs `e*_i`.
//! 2. The sampled part (digital blocks, delays, sums of sampled signals) is
//!    solved over rational functions in the digital blocks and `z`: each
//!    sampled signal `u* = Σ_j D_uj(z) e*_j`.
//! 3. The continuous part (blocks, holds, continuous sums, continuous
//!    feedback loops) is solved over rational functions in the block
//!    symbols: each continuous signal `x = Σ_u P_xu(s) u* + Σ_r Q_xr(s) R_r(s)`.
//! 4. Starring a sampler's input uses `[P u*]* = P*(z) u*(z)`, linearity
//!    (one atom per numerator monomial of `P`) and `[D(z) P]* = D(z) P*`;
//!    `[Q R]*` is an atom holding the input (`RG(z)`); a plain `[R]*` is
//!    `R(z)`.
//! 5. The linear system in the `e*_i` is solved over rational functions in
//!    the atoms, and the output is starred the same way (a continuous output
//!    gets a fictitious sampler).
//!
//! Every step is exact: coefficients are [`RatFn`]s over `Q`, cancelled to
//! lowest terms.

use std::collections::BTreeMap;
use std::fmt;
use std::sync::Arc;

use num_traits::One;
use zplane_poly::Q;
use zplane_poly::expr::{Expr, NumFormat};
use zplane_sym::{MPoly, Monomial, RatFn, Symbol};

use crate::atom::{Atom, SSym, Tables, ZSym, den_normaliser};
use crate::error::DiagramError;
use crate::linsys::{LinEq, solve};
use crate::model::{Diagram, NodeId, NodeKind, SignalKind};
use crate::names::{Level, Ratio, Table, natural_key};

/// What one reduction knows: the diagram, its atoms and symbol tables.
#[derive(Debug)]
pub(crate) struct Context {
    pub(crate) diagram: Diagram,
    pub(crate) tables: Tables,
}

impl Context {
    fn ratio(&self, value: &RatFn) -> Ratio {
        let lookup = |s: Symbol| self.tables.z_factor(&self.diagram, s);
        Ratio::new(value.num(), value.den(), &Table { lookup: &lookup })
    }
}

/// A z-domain equation `lhs = rhs`, with `rhs` a rational function of
/// starred atoms, digital blocks and `z`, printed the textbook's way.
///
/// # Examples
/// ```
/// use zplane_diagram::Diagram;
/// // Example 4.3.7 of the textbook.
/// let text = "input R\nsum E +R -H\nsampler E* E\nblock G E*\nsampler Y* G\nblock H Y*\noutput Y G";
/// let d: Diagram = text.parse()?;
/// let red = d.reduce()?;
/// let f = red.pulse_tf()?;
/// assert_eq!(f.to_string(), "Y(z)/R(z) = G(z)/(1 + G(z)H(z))");
/// assert_eq!(f.rhs_latex(), "\\frac{G(z)}{1 + G(z)H(z)}");
/// # Ok::<(), zplane_diagram::DiagramError>(())
/// ```
#[derive(Debug, Clone)]
pub struct Expression {
    ctx: Arc<Context>,
    value: RatFn,
    lhs: Expr,
    lhs_text: String,
}

/// `name(z)`, a signal's transform, its name a symbol of the tree (`Y1(z)`
/// is `Y_{1}(z)` in LaTeX).
fn signal_of_z(name: &str) -> Expr {
    Expr::apply(name, vec![Expr::symbol("z")])
}

impl Expression {
    fn new(ctx: Arc<Context>, value: RatFn, lhs: Expr) -> Self {
        let lhs_text = lhs.text(&NumFormat::default());
        Expression { ctx, value, lhs, lhs_text }
    }

    /// The equation `lhs = rhs` as a presentation tree, which its text,
    /// LaTeX and MathML render from: names are symbols (`G1` is `G_{1}` in
    /// LaTeX, `<msub><mi>G</mi><mn>1</mn></msub>` in MathML), a starred
    /// product their concatenation (`GH(z)`, see [`Atom::to_expr`]),
    /// coefficients exact, powers of `z` in the textbook's `z^-1` form.
    ///
    /// # Examples
    /// Example 4.3.7 of the textbook:
    /// ```
    /// use zplane_poly::expr::NumFormat;
    /// let text = "input R\nsum E +R -H\nsampler E* E\nblock G1 E*\nsampler Y* G1\nblock H Y*\noutput Y G1";
    /// let d: zplane_diagram::Diagram = text.parse()?;
    /// let e = d.reduce()?.pulse_tf()?.to_expr();
    /// let f = NumFormat::default();
    /// assert_eq!(e.text(&f), "Y(z)/R(z) = G1(z)/(1 + G1(z)H(z))");
    /// assert_eq!(e.latex(&f), "\\frac{Y(z)}{R(z)} = \\frac{G_{1}(z)}{1 + G_{1}(z)H(z)}");
    /// assert!(e.mathml(&f).starts_with("<mrow><mfrac>"));
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    #[must_use]
    pub fn to_expr(&self) -> Expr {
        Expr::equation(self.lhs.clone(), self.rhs_expr())
    }

    /// The right-hand side as a presentation tree (see [`Expression::to_expr`]).
    ///
    /// # Examples
    /// ```
    /// # let d: zplane_diagram::Diagram = "input R\nsampler R* R\nblock G R*\noutput Y G".parse()?;
    /// let rhs = d.reduce()?.expression().rhs_expr();
    /// assert_eq!(rhs.text(&Default::default()), "G(z)R(z)");
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    #[must_use]
    pub fn rhs_expr(&self) -> Expr {
        self.ctx.ratio(&self.value).to_expr(Level::Z)
    }

    /// The left-hand side, `Y(z)` or `Y(z)/R(z)`.
    ///
    /// # Examples
    /// ```
    /// # let d: zplane_diagram::Diagram = "input R\nsampler R* R\nblock G R*\noutput Y G".parse()?;
    /// assert_eq!(d.reduce()?.pulse_tf()?.lhs(), "Y(z)/R(z)");
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    #[must_use]
    pub fn lhs(&self) -> &str {
        &self.lhs_text
    }

    /// The right-hand side as text: `G(z)R(z)/(1 + GH(z))`.
    ///
    /// # Examples
    /// ```
    /// # let d: zplane_diagram::Diagram = "input R\nsampler R* R\nblock G R*\noutput Y G".parse()?;
    /// assert_eq!(d.reduce()?.expression().rhs(), "G(z)R(z)");
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    #[must_use]
    pub fn rhs(&self) -> String {
        self.rhs_expr().text(&NumFormat::default())
    }

    /// The right-hand side in LaTeX: `\frac{G(z)R(z)}{1 + GH(z)}`.
    ///
    /// # Examples
    /// ```
    /// # let d: zplane_diagram::Diagram = "input R\nsampler R* R\nblock G1 R*\noutput Y G1".parse()?;
    /// assert_eq!(d.reduce()?.expression().rhs_latex(), "G_{1}(z)R(z)");
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    #[must_use]
    pub fn rhs_latex(&self) -> String {
        self.rhs_expr().latex(&NumFormat::default())
    }

    /// The whole equation in LaTeX: `Y(z) = \frac{..}{..}`.
    ///
    /// # Examples
    /// ```
    /// # let d: zplane_diagram::Diagram = "input R\nsampler R* R\nblock G R*\noutput Y G".parse()?;
    /// assert_eq!(d.reduce()?.expression().latex(), "Y(z) = G(z)R(z)");
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    #[must_use]
    pub fn latex(&self) -> String {
        self.to_expr().latex(&NumFormat::default())
    }

    /// The exact rational function behind the right-hand side, over the
    /// internal symbols of the atoms (see [`Expression::atoms`]).
    ///
    /// # Examples
    /// ```
    /// # let d: zplane_diagram::Diagram = "input R\nsampler R* R\nblock G R*\noutput Y G".parse()?;
    /// let e = d.reduce()?.expression();
    /// assert_eq!(e.value().symbols().len(), 2);
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    #[must_use]
    pub fn value(&self) -> &RatFn {
        &self.value
    }

    /// The atoms that occur in the expression, in print order: those
    /// without an input first, by natural name order, then those holding an
    /// input.
    ///
    /// # Examples
    /// ```
    /// # let d: zplane_diagram::Diagram = "input R\nsampler R* R\nblock G R*\noutput Y G".parse()?;
    /// let e = d.reduce()?.expression();
    /// assert_eq!(e.atoms().iter().map(|a| a.name()).collect::<Vec<_>>(), ["G", "R"]); // R(z) last
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    #[must_use]
    pub fn atoms(&self) -> Vec<&Atom> {
        let syms = self.value.symbols();
        let mut ks: Vec<usize> = syms
            .iter()
            .filter_map(|s| match self.ctx.tables.zsyms.get(s) {
                Some(ZSym::Atom(k)) => Some(*k),
                _ => None,
            })
            .collect();
        let atoms = &self.ctx.tables.atoms;
        ks.sort_by(|&a, &b| {
            let (x, y) = (&atoms[a], &atoms[b]);
            (x.input.is_some(), natural_key(&x.name))
                .cmp(&(y.input.is_some(), natural_key(&y.name)))
        });
        ks.iter().map(|&k| &atoms[k]).collect()
    }

    /// The numeric value with concrete blocks: each atom replaced by the
    /// Z-transform of its product, digital blocks by their pulse transfer
    /// functions; `inputs` gives `R(s)` for every input that occurs.
    ///
    /// # Errors
    /// As [`Reduction::output_z`].
    ///
    /// # Examples
    /// ```
    /// # let d: zplane_diagram::Diagram = "period 0.1\ninput R\nsampler R* R\nblock G R* = 1/s\noutput Y G".parse()?;
    /// let f = d.reduce()?.pulse_tf()?.to_tf(&[])?;
    /// assert_eq!(f.to_string(), "z/(z - 1)");
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    pub fn to_tf(
        &self,
        inputs: &[(&str, zplane_tf::Tf<zplane_tf::S, f64>)],
    ) -> Result<zplane_tf::Tf<zplane_tf::Z, f64>, DiagramError> {
        Ok(self.evaluate(inputs)?.tf)
    }

    /// The numeric value as [`Expression::to_tf`], together with the
    /// zero-pole pairs that were cancelled in floating point
    /// ([`Evaluation::cancelled`](crate::Evaluation::cancelled)).
    ///
    /// # Errors
    /// As [`Reduction::output_z`].
    ///
    /// # Examples
    /// ```
    /// # let d: zplane_diagram::Diagram = "period 0.1\ninput R\nsampler R* R\nblock G R* = 1/s\noutput Y G".parse()?;
    /// let v = d.reduce()?.pulse_tf()?.evaluate(&[])?;
    /// assert_eq!(v.tf.to_string(), "z/(z - 1)");
    /// assert!(v.cancelled.is_empty());
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    pub fn evaluate(
        &self,
        inputs: &[(&str, zplane_tf::Tf<zplane_tf::S, f64>)],
    ) -> Result<crate::Evaluation, DiagramError> {
        crate::numeric::evaluate(&self.ctx, &self.value, inputs)
    }

    pub(crate) fn context(&self) -> &Context {
        &self.ctx
    }
}

impl fmt::Display for Expression {
    /// The text of [`Expression::to_expr`].
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_expr().text(&NumFormat::default()))
    }
}

/// Whether the pulse transfer function `Y(z)/R(z)` exists.
///
/// # Examples
/// ```
/// use zplane_diagram::{Diagram, PulseTransfer};
/// let d: Diagram = "input R\nblock G R\nsampler Y* G\noutput Y Y*".parse()?;
/// match d.reduce()?.pulse_transfer("R")? {
///     PulseTransfer::None { atom, .. } => assert_eq!(atom, "RG"),
///     _ => unreachable!("R meets G before a sampler"),
/// }
/// # Ok::<(), zplane_diagram::DiagramError>(())
/// ```
#[derive(Debug, Clone)]
#[non_exhaustive]
pub enum PulseTransfer {
    /// `Y(z) = F(z) R(z)`: the equation `Y(z)/R(z) = F(z)`.
    Exists(Expression),
    /// The input meets a continuous block before any sampler, so `Y(z)`
    /// holds it inside an atom such as `RG(z)`; no `F(z)` exists.
    None {
        /// The input's name.
        input: String,
        /// The first atom that binds the input (`RG`).
        atom: String,
    },
}

impl fmt::Display for PulseTransfer {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PulseTransfer::Exists(e) => e.fmt(f),
            PulseTransfer::None { input, atom } => write!(
                f,
                "no pulse transfer function Y(z)/{input}(z) exists: {input} meets a continuous block \
                 before a sampler and enters only as {atom}(z)"
            ),
        }
    }
}

/// The reduced diagram for one output: `Y(z)` in starred atoms.
///
/// # Examples
/// ```
/// use zplane_diagram::{Diagram, SumSign::{Minus, Plus}};
/// // Example 4.3.6 of the textbook.
/// let mut b = Diagram::builder();
/// let r = b.input("R");
/// let e = b.sum("E", [(r, Plus)]);
/// let es = b.sampler("E*", e);
/// let y = b.block("G", es);
/// let h = b.block("H", y);
/// b.add_to_sum(e, h, Minus);
/// b.output("Y", y);
/// let red = b.build()?.reduce()?;
/// assert_eq!(red.to_string(), "Y(z) = G(z)R(z)/(1 + GH(z))");
/// assert_eq!(red.latex(), "Y(z) = \\frac{G(z)R(z)}{1 + GH(z)}");
/// assert_eq!(red.pulse_tf()?.to_string(), "Y(z)/R(z) = G(z)/(1 + GH(z))");
/// # Ok::<(), zplane_diagram::DiagramError>(())
/// ```
#[derive(Debug, Clone)]
pub struct Reduction {
    output: NodeId,
    y: Expression,
}

impl Reduction {
    /// The output's name.
    ///
    /// # Examples
    /// ```
    /// # let d: zplane_diagram::Diagram = "input R\nsampler R* R\nblock G R*\noutput C G".parse()?;
    /// assert_eq!(d.reduce()?.output(), "C");
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    #[must_use]
    pub fn output(&self) -> &str {
        self.y.ctx.diagram.node(self.output).name()
    }

    /// `Y(z)` as an [`Expression`].
    ///
    /// # Examples
    /// ```
    /// # let d: zplane_diagram::Diagram = "input R\nsampler R* R\nblock G R*\noutput C G".parse()?;
    /// assert_eq!(d.reduce()?.expression().to_string(), "C(z) = G(z)R(z)");
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    #[must_use]
    pub fn expression(&self) -> Expression {
        self.y.clone()
    }

    /// The atoms that occur in `Y(z)`.
    ///
    /// # Examples
    /// The sampled input `R*` drives `G`: `C(z) = G(z)R(z)`, with the atoms
    /// `G` and the input's `R` (see [`Atom`]).
    /// ```
    /// # let d: zplane_diagram::Diagram = "input R\nsampler R* R\nblock G R*\noutput C G".parse()?;
    /// let red = d.reduce()?;
    /// let names: Vec<&str> = red.atoms().iter().map(|a| a.name()).collect();
    /// assert_eq!(names, ["G", "R"]);
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    #[must_use]
    pub fn atoms(&self) -> Vec<&Atom> {
        self.y.atoms()
    }

    /// `Y(z) = …` in LaTeX.
    ///
    /// # Examples
    /// ```
    /// # let d: zplane_diagram::Diagram = "input R\nsampler R* R\nblock G R*\noutput C G".parse()?;
    /// assert_eq!(d.reduce()?.latex(), "C(z) = G(z)R(z)");
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    #[must_use]
    pub fn latex(&self) -> String {
        self.y.latex()
    }

    /// The diagram that was reduced.
    ///
    /// # Examples
    /// ```
    /// # let d: zplane_diagram::Diagram = "input R\nsampler R* R\nblock G R*\noutput C G".parse()?;
    /// assert_eq!(d.reduce()?.diagram(), &d);
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    #[must_use]
    pub fn diagram(&self) -> &Diagram {
        &self.y.ctx.diagram
    }

    /// Whether `Y(z)/R(z)` exists for the named input, and if so its value.
    ///
    /// # Errors
    /// [`DiagramError::NoSuchPort`] if the diagram has no input of that name.
    ///
    /// # Examples
    /// `C(z) = G(z)R(z)`, so `C(z)/R(z) = G(z)` (see also [`PulseTransfer`]).
    /// ```
    /// use zplane_diagram::PulseTransfer;
    /// # let d: zplane_diagram::Diagram = "input R\nsampler R* R\nblock G R*\noutput C G".parse()?;
    /// let red = d.reduce()?;
    /// let PulseTransfer::Exists(e) = red.pulse_transfer("R")? else {
    ///     panic!("R is sampled before G")
    /// };
    /// assert_eq!(e.to_string(), "C(z)/R(z) = G(z)");
    /// assert!(red.pulse_transfer("U").is_err()); // no such input
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    pub fn pulse_transfer(&self, input: &str) -> Result<PulseTransfer, DiagramError> {
        let ctx = &self.y.ctx;
        let d = &ctx.diagram;
        let r =
            d.find(input).filter(|&id| matches!(d.node(id).kind(), NodeKind::Input)).ok_or_else(
                || DiagramError::NoSuchPort { what: format!("no input is named {input}") },
            )?;
        let value = &self.y.value;
        // Y is linear in the atoms that hold an input: split its numerator.
        let mut plain: Option<Symbol> = None;
        let mut bound: Option<&Atom> = None;
        let mut terms = Vec::new();
        for (m, c) in value.num().terms() {
            let mut mine = false;
            for &(s, _) in m.factors() {
                if let Some(ZSym::Atom(k)) = ctx.tables.zsyms.get(&s) {
                    let a = &ctx.tables.atoms[*k];
                    if a.input == Some(r) {
                        mine = true;
                        if a.is_plain_input() {
                            plain = Some(s);
                        } else if bound.is_none() {
                            bound = Some(a);
                        }
                    }
                }
            }
            if mine {
                terms.push((m.clone(), c.clone()));
            }
        }
        if let Some(a) = bound {
            return Ok(PulseTransfer::None { input: input.to_string(), atom: a.name.clone() });
        }
        let lhs = Expr::frac(signal_of_z(self.output()), signal_of_z(d.node(r).name()));
        let f = match plain {
            None => RatFn::zero_value(),
            Some(s) => {
                let part = RatFn::try_new(MPoly::from_terms(terms), value.den().clone())
                    .map_err(|_| DiagramError::Singular { output: self.output().to_string() })?;
                part.checked_div(&RatFn::var(s))
                    .map_err(|_| DiagramError::Singular { output: self.output().to_string() })?
            }
        };
        Ok(PulseTransfer::Exists(Expression::new(ctx.clone(), f, lhs)))
    }

    /// The pulse transfer function `Y(z)/R(z)` of the diagram's only input.
    ///
    /// # Errors
    /// [`DiagramError::NoPulseTransferFunction`] when the input meets a
    /// continuous block before a sampler (naming the atom that binds it);
    /// [`DiagramError::NoSuchPort`] when the diagram has no input or several.
    ///
    /// # Examples
    /// Without the sampler, `R` meets `G` first: `C(z) = RG(z)` and no pulse
    /// transfer function exists (textbook section 4.3).
    /// ```
    /// # let d: zplane_diagram::Diagram = "input R\nsampler R* R\nblock G R*\noutput C G".parse()?;
    /// assert_eq!(d.reduce()?.pulse_tf()?.to_string(), "C(z)/R(z) = G(z)");
    /// let open: zplane_diagram::Diagram = "input R\nblock G R\nsampler C* G\noutput C C*".parse()?;
    /// assert!(open.reduce()?.pulse_tf().is_err());
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    pub fn pulse_tf(&self) -> Result<Expression, DiagramError> {
        let input = self.only_input()?;
        match self.pulse_transfer(&input)? {
            PulseTransfer::Exists(e) => Ok(e),
            PulseTransfer::None { input, atom } => {
                Err(DiagramError::NoPulseTransferFunction { input, atom })
            }
        }
    }

    fn only_input(&self) -> Result<String, DiagramError> {
        let d = &self.y.ctx.diagram;
        match d.inputs().as_slice() {
            [r] => Ok(d.node(*r).name().to_string()),
            [] => Err(DiagramError::NoSuchPort { what: "the diagram has no input".into() }),
            _ => Err(DiagramError::NoSuchPort {
                what: "the diagram has several inputs; name the one meant".into(),
            }),
        }
    }

    /// The numeric pulse transfer function `Y(z)/R(z)` with concrete blocks.
    ///
    /// # Errors
    /// As [`pulse_tf`](Self::pulse_tf), and as [`output_z`](Self::output_z).
    ///
    /// # Examples
    /// Example 4.3.5 of the textbook: ZOH and `K/s` with `K = 1`, `T = 0.1`
    /// in unity feedback give `KT/(z - (1 - KT)) = 0.1/(z - 0.9)`.
    /// ```
    /// let text = "period 0.1\ninput U\nsum E +U -G\nsampler E* E\nhold Gh E*\nblock G Gh = 1/s\noutput Y G";
    /// let d: zplane_diagram::Diagram = text.parse()?;
    /// let f = d.reduce()?.to_tf()?;
    /// assert!((f.num().coeff(0) - 0.1).abs() < 1e-12);
    /// assert!((f.den().coeff(0) + 0.9).abs() < 1e-12);
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    pub fn to_tf(&self) -> Result<zplane_tf::Tf<zplane_tf::Z, f64>, DiagramError> {
        self.pulse_tf()?.to_tf(&[])
    }

    /// The numeric `Y(z)` for given inputs `R(s)` (by name), with concrete
    /// blocks; works whether or not a pulse transfer function exists.
    ///
    /// # Errors
    /// [`DiagramError::NoPeriod`] without a sample period,
    /// [`DiagramError::SymbolicBlock`] for a block without a concrete
    /// transfer function, [`DiagramError::NoSuchPort`] for an input not
    /// given, [`DiagramError::C2d`] when a product cannot be Z-transformed
    /// (e.g. not strictly proper), [`DiagramError::Tf`] for a zero
    /// denominator.
    ///
    /// # Examples
    /// Example 4.3.8 (no pulse transfer function) with `G = 1/(s+1)`,
    /// `H = 1` and a unit step: `Y(z) = RG(z)/(1 + GH(z))`.
    /// ```
    /// use zplane_tf::{Tf, S};
    /// let text = "period 0.1\ninput R\nsum E +R -H\nblock G E = 1/(s + 1)\nsampler Y* G\nblock H Y* = 1\noutput Y Y*";
    /// let d: zplane_diagram::Diagram = text.parse()?;
    /// let red = d.reduce()?;
    /// assert_eq!(red.to_string(), "Y(z) = RG(z)/(1 + GH(z))");
    /// let step: Tf<S> = "1/s".parse()?;
    /// let y = red.output_z(&[("R", step)])?;
    /// assert_eq!(y.den().degree(), Some(2));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn output_z(
        &self,
        inputs: &[(&str, zplane_tf::Tf<zplane_tf::S, f64>)],
    ) -> Result<zplane_tf::Tf<zplane_tf::Z, f64>, DiagramError> {
        self.y.to_tf(inputs)
    }

    /// The numeric `Y(z)` as [`Reduction::output_z`], together with the
    /// zero-pole pairs that were cancelled in floating point on the way
    /// ([`Evaluation::cancelled`](crate::Evaluation::cancelled)).
    ///
    /// # Errors
    /// As [`Reduction::output_z`].
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// let text = "period 0.1\ninput R\nsum E +R -H\nblock G E = 1/(s + 1)\nsampler Y* G\nblock H Y* = 1\noutput Y Y*";
    /// let red: zplane_diagram::Reduction = text.parse::<zplane_diagram::Diagram>()?.reduce()?;
    /// let step: Tf<S> = "1/s".parse()?;
    /// let v = red.evaluate(&[("R", step)])?;
    /// assert_eq!(v.tf, red.output_z(&[("R", "1/s".parse()?)])?);
    /// for c in &v.cancelled {
    ///     assert!((c.zero - c.pole).norm() < 1e-6);
    /// }
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn evaluate(
        &self,
        inputs: &[(&str, zplane_tf::Tf<zplane_tf::S, f64>)],
    ) -> Result<crate::Evaluation, DiagramError> {
        self.y.evaluate(inputs)
    }
}

impl fmt::Display for Reduction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.y.fmt(f)
    }
}

impl Diagram {
    /// Reduces the diagram for its only output.
    ///
    /// # Errors
    /// [`DiagramError::NoSuchPort`] when there are several outputs (use
    /// [`reduce_output`](Self::reduce_output)); [`DiagramError::Singular`]
    /// when a loop's determinant is identically zero.
    ///
    /// # Examples
    /// The unity loop with a sampled error (textbook Fig. 4.11):
    /// `C(z)/R(z) = G(z)/(1 + G(z))`. See also [`Reduction`].
    /// ```
    /// let d: zplane_diagram::Diagram =
    ///     "input R\nsum E +R -G\nsampler E* E\nblock G E*\noutput C G".parse()?;
    /// assert_eq!(d.reduce()?.pulse_tf()?.to_string(), "C(z)/R(z) = G(z)/(1 + G(z))");
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    pub fn reduce(&self) -> Result<Reduction, DiagramError> {
        match self.outputs().as_slice() {
            [y] => reduce(self, *y),
            _ => Err(DiagramError::NoSuchPort {
                what: "the diagram has several outputs; name the one meant".into(),
            }),
        }
    }

    /// Reduces the diagram for the named output.
    ///
    /// # Errors
    /// [`DiagramError::NoSuchPort`] for an unknown output; as
    /// [`reduce`](Self::reduce).
    ///
    /// # Examples
    /// ```
    /// let d: zplane_diagram::Diagram = "input R\nsampler R* R\nblock G R*\noutput Y G\noutput E R*".parse()?;
    /// assert_eq!(d.reduce_output("E")?.to_string(), "E(z) = R(z)");
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    pub fn reduce_output(&self, name: &str) -> Result<Reduction, DiagramError> {
        let y = self
            .find(name)
            .filter(|&id| matches!(self.node(id).kind(), NodeKind::Output { .. }))
            .ok_or_else(|| DiagramError::NoSuchPort {
                what: format!("no output is named {name}"),
            })?;
        reduce(self, y)
    }
}

/// Orders nodes for elimination: signal-flow order (Kahn's algorithm on the
/// edges among `members`), breaking loops at the earliest remaining node.
fn flow_order(d: &Diagram, members: &[bool]) -> Vec<usize> {
    let n = d.nodes().len();
    let mut indeg = vec![0usize; n];
    let mut readers: Vec<Vec<usize>> = vec![Vec::new(); n];
    for node in d.nodes() {
        if !members[node.id().0] {
            continue;
        }
        for e in node.inputs() {
            if members[e.from().0] {
                indeg[node.id().0] += 1;
                readers[e.from().0].push(node.id().0);
            }
        }
    }
    let mut done = vec![false; n];
    let mut order = Vec::new();
    let mut ready: Vec<usize> = (0..n).filter(|&i| members[i] && indeg[i] == 0).rev().collect();
    loop {
        let next = match ready.pop() {
            Some(v) => v,
            None => match (0..n).find(|&i| members[i] && !done[i]) {
                Some(v) => v,
                None => break,
            },
        };
        if done[next] {
            continue;
        }
        done[next] = true;
        order.push(next);
        for &w in &readers[next] {
            if indeg[w] > 0 {
                indeg[w] -= 1;
                if indeg[w] == 0 && !done[w] {
                    ready.push(w);
                }
            }
        }
    }
    order
}

/// `[P]*` (with the input `r` inside when given): one atom per numerator
/// monomial of `P`, the hold pulled out of the monomial into the atom.
fn star(tables: &mut Tables, d: &Diagram, p: &RatFn, input: Option<NodeId>) -> RatFn {
    let scale = den_normaliser(p.den());
    let den = p.den().scale(&scale);
    let mut out = RatFn::zero_value();
    for (m, c) in p.num().terms() {
        let mut hold = None;
        let mut blocks = Monomial::one();
        for &(s, e) in m.factors() {
            match tables.ssyms.get(&s) {
                Some(SSym::Hold(h)) if hold.is_none() && e == 1 => hold = Some(*h),
                _ => blocks = blocks.mul(&Monomial::power(s, e)),
            }
        }
        let sym = tables.atom_sym(d, input, hold, MPoly::term(Q::one(), blocks), den.clone());
        let coef = RatFn::constant(c * &scale);
        out = &out + &(&coef * &RatFn::var(sym));
    }
    out
}

fn reduce(d: &Diagram, output: NodeId) -> Result<Reduction, DiagramError> {
    let n = d.nodes().len();
    let mut tables = Tables::new();
    let kinds: Vec<SignalKind> = (0..n).map(|i| d.signal_kind(NodeId(i))).collect();
    let singular =
        |k: usize| DiagramError::AlgebraicLoop { nodes: vec![d.nodes()[k].name().to_string()] };

    // Step 2: the sampled part, columns = samplers.
    let mut zeqs = vec![LinEq::default(); n];
    let zs = tables.z_sym();
    let zmembers: Vec<bool> = (0..n).map(|i| kinds[i] == SignalKind::Sampled).collect();
    for node in d.nodes() {
        let i = node.id().0;
        if !zmembers[i] {
            continue;
        }
        match node.kind() {
            NodeKind::Sampler { .. } => zeqs[i].add_rhs(i, RatFn::one_value()),
            NodeKind::Digital { .. } => {
                let s = tables.digital_sym(node.id());
                zeqs[i].add_var(node.inputs()[0].from().0, RatFn::var(s));
            }
            NodeKind::Delay { n: k } => {
                let zk = RatFn::var(zs).pow(*k);
                let inv = zk.checked_inv().unwrap_or_else(|_| RatFn::one_value());
                zeqs[i].add_var(node.inputs()[0].from().0, inv);
            }
            NodeKind::Sum => {
                for e in node.inputs() {
                    zeqs[i].add_var(e.from().0, RatFn::from(i64::from(e.sign().factor())));
                }
            }
            _ => {}
        }
    }
    let zorder = flow_order(d, &zmembers);
    solve(&mut zeqs, &zorder).map_err(singular)?;

    // Step 3: the continuous part, columns = sampled sources and inputs.
    let mut seqs = vec![LinEq::default(); n];
    let smembers: Vec<bool> = (0..n).map(|i| kinds[i] == SignalKind::Continuous).collect();
    for node in d.nodes() {
        let i = node.id().0;
        if !smembers[i] {
            continue;
        }
        match node.kind() {
            NodeKind::Input => seqs[i].add_rhs(i, RatFn::one_value()),
            NodeKind::Block { .. } => {
                let g = RatFn::var(tables.block_sym(node.id()));
                let v = node.inputs()[0].from().0;
                if smembers[v] {
                    seqs[i].add_var(v, g);
                } else {
                    seqs[i].add_rhs(v, g);
                }
            }
            NodeKind::Hold => {
                let h = RatFn::var(tables.hold_sym(node.id()));
                seqs[i].add_rhs(node.inputs()[0].from().0, h);
            }
            NodeKind::Sum => {
                for e in node.inputs() {
                    seqs[i].add_var(e.from().0, RatFn::from(i64::from(e.sign().factor())));
                }
            }
            _ => {}
        }
    }
    let sorder = flow_order(d, &smembers);
    solve(&mut seqs, &sorder).map_err(singular)?;

    // Starring a continuous signal: Σ_u P* D_uj e*_j + Σ_r [Q R]*.
    let starred = |tables: &mut Tables, x: usize| -> (BTreeMap<usize, RatFn>, RatFn) {
        let mut vars: BTreeMap<usize, RatFn> = BTreeMap::new();
        let mut rest = RatFn::zero_value();
        for (&c, p) in &seqs[x].rhs {
            if matches!(d.nodes()[c].kind(), NodeKind::Input) {
                rest = &rest + &star(tables, d, p, Some(NodeId(c)));
            } else {
                let ps = star(tables, d, p, None);
                for (&j, dj) in &zeqs[c].rhs {
                    let t = &ps * dj;
                    let e = vars.entry(j).or_insert_with(RatFn::zero_value);
                    *e = &*e + &t;
                }
            }
        }
        (vars, rest)
    };

    // Step 4: the sampler equations, one column (the inputs' atoms).
    let samplers = d.samplers();
    let mut eeqs = vec![LinEq::default(); n];
    for &s in &samplers {
        let x = d.node(s).inputs()[0].from().0;
        let (vars, rest) = starred(&mut tables, x);
        for (j, a) in vars {
            eeqs[s.0].add_var(j, a);
        }
        eeqs[s.0].add_rhs(0, rest);
    }
    let eorder: Vec<usize> = samplers.iter().map(|s| s.0).collect();
    solve(&mut eeqs, &eorder).map_err(|k| DiagramError::Singular {
        output: format!(
            "{} (the loop through sampler {})",
            d.node(output).name(),
            d.nodes()[k].name()
        ),
    })?;
    let e_value = |j: usize| eeqs[j].rhs.get(&0).cloned().unwrap_or_else(RatFn::zero_value);

    // Step 5: the output.
    let v = d.node(output).inputs()[0].from().0;
    let mut y = RatFn::zero_value();
    if zmembers[v] {
        for (&j, dj) in &zeqs[v].rhs {
            y = &y + &(dj * &e_value(j));
        }
    } else {
        let (vars, rest) = starred(&mut tables, v);
        y = rest;
        for (j, a) in vars {
            y = &y + &(&a * &e_value(j));
        }
    }
    let name = d.node(output).name();
    let ctx = Arc::new(Context { diagram: d.clone(), tables });
    Ok(Reduction { output, y: Expression::new(ctx, y, signal_of_z(name)) })
}
