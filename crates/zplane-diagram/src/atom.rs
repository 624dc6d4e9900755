//! Starred atoms: the z-transforms of continuous products that the
//! starred-transform algebra cannot split (`GH(z) = Z{G(s)H(s)}`,
//! `RG(z) = Z{R(s)G(s)}`, `GhG(z) = (1 - z^-1) Z{G(s)/s}`), and the symbol
//! tables of the two algebra levels.
//!
//! An atom is `[I · h · m / Δ]*` with an optional input `I`, an optional
//! zero-order hold `h`, a monomial `m` of continuous blocks and, when a
//! continuous loop closes around the path, its determinant `Δ` (normalised
//! to constant term 1). The hold is `(1 - e^{-sT})/s`; since `e^{-sT}`
//! starred is `z^{-1}`, `[h X]* = (1 - z^{-1}) [X/s]*`, which is how a numeric
//! evaluation computes it (the ZOH discretisation of `X`).
//!
//! # References
//! Textbook chapter 4, section 4.3: `[G(s)U(s)]* ≠ G*(s)U*(s)` but
//! `[G(s)U*(s)]* = G*(s)U*(s)`.

use std::collections::HashMap;

use zplane_poly::Q;
use zplane_poly::expr::{Expr, Fence, NumFormat};
use zplane_sym::{MPoly, Symbol};

use crate::model::{Diagram, NodeId};
use crate::names::{Factor, Level, Table, natural_key, sum_expr};

/// A symbol of the continuous level: a block `G(s)` or a hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum SSym {
    Block(NodeId),
    Hold(NodeId),
}

/// A symbol of the z level.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum ZSym {
    Atom(usize),
    Digital(NodeId),
    Z,
}

/// A starred product of continuous blocks, the input and a hold: one
/// indivisible z-domain function such as `GH(z)` or `RG(z)`.
///
/// # Examples
/// ```
/// use zplane_diagram::{Diagram, SumSign::{Minus, Plus}};
/// // Example 4.3.6: E = R - H Y, Y = G E*.
/// let mut b = Diagram::builder();
/// let r = b.input("R");
/// let e = b.sum("E", [(r, Plus)]);
/// let es = b.sampler("E*", e);
/// let y = b.block("G", es);
/// let h = b.block("H", y);
/// b.add_to_sum(e, h, Minus);
/// b.output("Y", y);
/// let red = b.build()?.reduce()?;
/// let names: Vec<&str> = red.atoms().iter().map(|a| a.name()).collect();
/// assert_eq!(names, ["G", "GH", "R"]);
/// assert_eq!(red.atoms()[1].definition(), "Z{G(s)H(s)}");
/// # Ok::<(), zplane_diagram::DiagramError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Atom {
    pub(crate) input: Option<NodeId>,
    pub(crate) hold: Option<NodeId>,
    /// The monomial of block symbols (coefficient 1).
    pub(crate) num: MPoly,
    /// The loop determinant over block symbols, constant term 1 (or 1).
    pub(crate) den: MPoly,
    pub(crate) name: String,
    /// The name as a presentation tree; `name` and `latex` render from it.
    pub(crate) expr: Expr,
    pub(crate) latex: String,
    pub(crate) definition: String,
}

impl Atom {
    /// The atom's name as the textbook writes it, without `(z)`: `G`, `GH`,
    /// `G1G2H`, `RG1`, `GhG` (hold `Gh` then `G`), or `[G/(1 + GH)]` when
    /// a continuous loop closes around the path. The input comes first, then
    /// the hold, then the blocks in natural name order.
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::Diagram;
    /// // A hold, then G: the hold and the block make one atom, GhG(z); the
    /// // sampled input is the atom R(z).
    /// let d: Diagram = "period 0.1\ninput R\nsampler R* R\nhold Gh R*\nblock G Gh\noutput Y G".parse()?;
    /// let red = d.reduce()?;
    /// assert_eq!(red.atoms().iter().map(|a| a.name()).collect::<Vec<_>>(), ["GhG", "R"]);
    /// assert_eq!(red.to_string(), "Y(z) = GhG(z)R(z)");
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The LaTeX name, without `(z)`: `G_{1}G_{2}H`.
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::Diagram;
    /// let d: Diagram = "input R\nblock G1 R\nblock G2 G1\noutput Y G2".parse()?;
    /// assert_eq!(d.reduce()?.atoms()[0].latex(), "RG_{1}G_{2}");
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    #[must_use]
    pub fn latex(&self) -> &str {
        &self.latex
    }

    /// The name as a presentation tree, without `(z)`, which
    /// [`Atom::name`] and [`Atom::latex`] render from: the names of the
    /// input, the hold and the blocks written against each other
    /// ([`Expr::Concat`]), each a symbol (`G1` is `G_{1}` in LaTeX and
    /// `<msub><mi>G</mi><mn>1</mn></msub>` in MathML), over the loop's
    /// determinant in brackets when a continuous loop closes around the
    /// path.
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::Diagram;
    /// use zplane_poly::expr::NumFormat;
    /// let d: Diagram = "input R\nblock G1 R\nblock G2 G1\noutput Y G2".parse()?;
    /// let e = d.reduce()?.atoms()[0].to_expr();
    /// let f = NumFormat::default();
    /// assert_eq!(e.text(&f), "RG1G2");
    /// assert_eq!(
    ///     e.mathml(&f),
    ///     "<mrow><mi>R</mi><msub><mi>G</mi><mn>1</mn></msub><msub><mi>G</mi><mn>2</mn></msub></mrow>"
    /// );
    /// // A continuous loop: [G/(1 + GH)].
    /// let d: Diagram = "input R\nsum E +R -H\nblock G E\nblock H G\noutput Y G".parse()?;
    /// let e = d.reduce()?.atoms()[0].to_expr();
    /// assert_eq!(e.text(&f), "[RG/(1 + GH)]");
    /// assert_eq!(e.latex(&f), "\\left[\\frac{RG}{1 + GH}\\right]");
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    #[must_use]
    pub fn to_expr(&self) -> Expr {
        self.expr.clone()
    }

    /// What the atom stands for: `Z{G(s)H(s)}`, `Z{R(s)G(s)}`,
    /// `(1 - z^-1) Z{G(s)/s}` (a hold), `Z{G(s)/(1 + G(s)H(s))}` (a loop).
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::Diagram;
    /// let d: Diagram = "period 0.1\ninput R\nsampler R* R\nhold Gh R*\nblock G Gh\noutput Y G".parse()?;
    /// let red = d.reduce()?;
    /// assert_eq!(red.atoms()[0].definition(), "(1 - z^-1) Z{G(s)/s}");
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    #[must_use]
    pub fn definition(&self) -> &str {
        &self.definition
    }

    /// The input inside the atom (`R` in `RG(z)`), if any.
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::Diagram;
    /// let d: Diagram = "input R\nblock G R\noutput Y G".parse()?;
    /// let red = d.reduce()?;
    /// assert_eq!(red.atoms()[0].input(), d.find("R"));
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    #[must_use]
    pub fn input(&self) -> Option<NodeId> {
        self.input
    }

    /// The zero-order hold at the start of the path, if any.
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::Diagram;
    /// let d: Diagram = "input R\nblock G R\noutput Y G".parse()?;
    /// assert_eq!(d.reduce()?.atoms()[0].hold(), None);
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    #[must_use]
    pub fn hold(&self) -> Option<NodeId> {
        self.hold
    }

    /// Whether a continuous loop closes around the path (the atom has a
    /// determinant other than 1).
    ///
    /// # Examples
    /// ```
    /// # use zplane_diagram::Diagram;
    /// let d: Diagram = "input R\nsum E +R -H\nblock G E\nblock H G\noutput Y G".parse()?;
    /// let red = d.reduce()?;
    /// assert!(red.atoms()[0].has_loop());
    /// assert_eq!(red.to_string(), "Y(z) = [RG/(1 + GH)](z)");
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    #[must_use]
    pub fn has_loop(&self) -> bool {
        !self.den.is_one()
    }

    /// Whether the atom is just a sampled input `R(z)`.
    pub(crate) fn is_plain_input(&self) -> bool {
        self.input.is_some() && self.hold.is_none() && self.num.is_one() && self.den.is_one()
    }
}

/// The symbol tables of one reduction.
#[derive(Debug, Clone)]
pub(crate) struct Tables {
    pub(crate) ssyms: HashMap<Symbol, SSym>,
    pub(crate) zsyms: HashMap<Symbol, ZSym>,
    pub(crate) atoms: Vec<Atom>,
    atom_syms: Vec<Symbol>,
    atom_index: HashMap<String, usize>,
}

impl Tables {
    pub(crate) fn new() -> Self {
        Tables {
            ssyms: HashMap::new(),
            zsyms: HashMap::new(),
            atoms: Vec::new(),
            atom_syms: Vec::new(),
            atom_index: HashMap::new(),
        }
    }

    pub(crate) fn block_sym(&mut self, id: NodeId) -> Symbol {
        let s = Symbol::new(&format!("zd_b{}", id.0));
        self.ssyms.insert(s, SSym::Block(id));
        s
    }

    pub(crate) fn hold_sym(&mut self, id: NodeId) -> Symbol {
        let s = Symbol::new(&format!("zd_h{}", id.0));
        self.ssyms.insert(s, SSym::Hold(id));
        s
    }

    pub(crate) fn digital_sym(&mut self, id: NodeId) -> Symbol {
        let s = Symbol::new(&format!("zd_d{}", id.0));
        self.zsyms.insert(s, ZSym::Digital(id));
        s
    }

    pub(crate) fn z_sym(&mut self) -> Symbol {
        let s = Symbol::new("zd_z");
        self.zsyms.insert(s, ZSym::Z);
        s
    }

    /// The z-level symbol of the atom `[input · hold · num / den]*`.
    pub(crate) fn atom_sym(
        &mut self,
        d: &Diagram,
        input: Option<NodeId>,
        hold: Option<NodeId>,
        num: MPoly,
        den: MPoly,
    ) -> Symbol {
        let key = format!("{input:?}|{hold:?}|{num}|{den}");
        if let Some(&k) = self.atom_index.get(&key) {
            return self.atom_syms[k];
        }
        let k = self.atoms.len();
        let atom = self.describe(d, input, hold, num, den);
        let s = Symbol::new(&format!("zd_a{k}"));
        self.atoms.push(atom);
        self.atom_syms.push(s);
        self.atom_index.insert(key, k);
        self.zsyms.insert(s, ZSym::Atom(k));
        s
    }

    /// The print form of a continuous-level symbol.
    pub(crate) fn s_factor(&self, d: &Diagram, s: Symbol) -> Factor {
        let name = match self.ssyms.get(&s) {
            Some(SSym::Block(id) | SSym::Hold(id)) => d.node(*id).name().to_string(),
            None => s.name().to_string(),
        };
        Factor::named(name)
    }

    fn describe(
        &self,
        d: &Diagram,
        input: Option<NodeId>,
        hold: Option<NodeId>,
        num: MPoly,
        den: MPoly,
    ) -> Atom {
        let name_of = |id: NodeId| d.node(id).name().to_string();
        // The blocks of the monomial, in natural order, with exponents.
        let mut blocks: Vec<(String, u32)> = num
            .terms()
            .first()
            .map(|(m, _)| m.factors().iter().map(|&(s, e)| (self.s_factor(d, s).text, e)).collect())
            .unwrap_or_default();
        blocks.sort_by(|a, b| crate::names::natural_cmp(&a.0, &b.0));
        // Names are concatenated as the textbook does (`G1G2H`), unless the
        // concatenation is itself the name of a node (blocks `G`, `H` and
        // `GH`): then a `·` separates the factors.
        let mut factors: Vec<(String, u32, bool)> = Vec::new();
        factors.extend(input.map(|r| (name_of(r), 1, true)));
        factors.extend(hold.map(|h| (name_of(h), 1, false)));
        factors.extend(blocks.iter().map(|(b, e)| (b.clone(), *e, true)));
        let spelled: String = factors.iter().map(|f| f.0.as_str()).collect();
        let dotted = factors.len() > 1 && d.find(&spelled).is_some();
        let parts: Vec<Expr> =
            factors.iter().map(|(n, e, _)| Expr::pow(Expr::symbol(n), i64::from(*e))).collect();
        // The continuous product the atom stars, `R(s)G(s)^2` (the hold is
        // the `/s` below).
        let of_s = |n: &str| Expr::apply(n, vec![Expr::symbol("s")]);
        let sdef: Vec<Expr> = factors
            .iter()
            .filter(|f| f.2)
            .map(|(n, e, _)| Expr::pow(of_s(n), i64::from(*e)))
            .collect();
        let f = NumFormat::default();
        let sdef = if sdef.is_empty() { "1".to_string() } else { Expr::product(sdef).text(&f) };
        let lookup = |s: Symbol| self.s_factor(d, s);
        let table = Table { lookup: &lookup };
        let mut infos = Vec::new();
        let mut dterms = table.terms(&den, &mut infos);
        crate::names::sort_terms(&mut dterms, &infos);
        let top = if parts.is_empty() { Expr::int(1) } else { Expr::concat(parts, dotted) };
        let expr = if den.is_one() {
            top
        } else {
            let det = sum_expr(&dterms, &infos, Level::Atom);
            Expr::fenced(Fence::Bracket, Expr::frac(top, det))
        };
        let ds = sum_expr(&dterms, &infos, Level::S).text(&f);
        let inner = match (hold.is_some(), den.is_one()) {
            (false, true) => sdef,
            (true, true) => format!("{sdef}/s"),
            (false, false) => format!("{sdef}/({ds})"),
            (true, false) => format!("{sdef}/(s({ds}))"),
        };
        let definition = if hold.is_some() {
            format!("(1 - z^-1) Z{{{inner}}}")
        } else {
            format!("Z{{{inner}}}")
        };
        let (name, latex) = (expr.text(&f), expr.latex(&f));
        Atom { input, hold, num, den, name, expr, latex, definition }
    }

    /// The print form of a z-level symbol.
    pub(crate) fn z_factor(&self, d: &Diagram, s: Symbol) -> Factor {
        match self.zsyms.get(&s) {
            Some(ZSym::Atom(k)) => {
                let a = &self.atoms[*k];
                let class = if a.input.is_some() { 2 } else { 1 };
                Factor {
                    class,
                    key: natural_key(&a.name),
                    text: a.name.clone(),
                    expr: a.expr.clone(),
                    is_z: false,
                }
            }
            Some(ZSym::Digital(id)) => Factor::named(d.node(*id).name().to_string()),
            Some(ZSym::Z) => Factor {
                class: 0,
                key: Vec::new(),
                text: "z".into(),
                expr: Expr::symbol("z"),
                is_z: true,
            },
            None => Factor::named(s.name().to_string()),
        }
    }
}

/// `1/c` of the constant term (or of the leading coefficient when the
/// constant term is zero), so that a loop determinant prints as `1 + GH`.
pub(crate) fn den_normaliser(den: &MPoly) -> Q {
    use num_traits::{One, Zero};
    let c = den
        .terms()
        .iter()
        .find(|(m, _)| m.is_one())
        .map(|(_, c)| c.clone())
        .unwrap_or_else(|| den.leading_coeff());
    if c.is_zero() { Q::one() } else { Q::one() / c }
}
