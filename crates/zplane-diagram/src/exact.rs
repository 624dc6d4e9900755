//! Symbolic evaluation of a reduced diagram: blocks with symbolic
//! parameters (`a/(s (s + a))`) and a symbolic sample period `T` give the
//! textbook's closed forms in `z` and `e^{-aT}`.
//!
//! Each atom is Z-transformed by [`c2d_sym`] (residues, with `e^{pT}`
//! atoms; the ZOH method for an atom with a hold), digital blocks give their
//! own coefficients, and the rational function in these values is evaluated
//! by clearing denominators (as in the numeric evaluation), then cancelled
//! exactly: `Poly<RatFn>` has an exact gcd.

use std::collections::HashMap;

use zplane_poly::{Coeff, Poly};
use zplane_sym::{MPoly, RatFn, Symbol};
use zplane_tf::c2d::{C2dMethod, C2dOptions, c2d_sym};
use zplane_tf::{S, Tf, Z};

use crate::atom::{Atom, SSym, ZSym};
use crate::error::DiagramError;
use crate::reduce::{Context, Expression};

/// Symbolic values for a [`Expression::to_tf_sym`] evaluation: transfer
/// functions with [`RatFn`] coefficients, by node name, and the sample
/// period (a symbol `T` by default, or a constant).
///
/// # Examples
/// ```
/// use zplane_diagram::SymbolicValues;
/// let v = SymbolicValues::default();
/// assert_eq!(v.period.to_string(), "T");
/// ```
#[derive(Debug, Clone)]
pub struct SymbolicValues {
    /// Continuous blocks `G(s)` by name.
    pub blocks: Vec<(String, Tf<S, RatFn>)>,
    /// Digital blocks `D(z)` by name (their domain's period is ignored).
    pub digital: Vec<(String, Tf<Z, RatFn>)>,
    /// Inputs `R(s)` by name (needed only where an input sits inside an atom
    /// such as `RG(z)`).
    pub inputs: Vec<(String, Tf<S, RatFn>)>,
    /// The sample period.
    pub period: RatFn,
}

impl Default for SymbolicValues {
    fn default() -> Self {
        SymbolicValues {
            blocks: Vec::new(),
            digital: Vec::new(),
            inputs: Vec::new(),
            period: RatFn::symbol("T"),
        }
    }
}

impl SymbolicValues {
    /// Parses a continuous block in `s` with the named symbolic parameters
    /// and adds it.
    ///
    /// # Errors
    /// [`DiagramError::Tf`] when the expression does not parse.
    ///
    /// # Examples
    /// ```
    /// let mut v = zplane_diagram::SymbolicValues::default();
    /// v.block("G", "a/(s (s + a))", &["a"])?;
    /// assert_eq!(v.blocks.len(), 1);
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    pub fn block(&mut self, name: &str, expr: &str, params: &[&str]) -> Result<(), DiagramError> {
        let tf = Tf::<S, RatFn>::parse_with_params(expr, S, params, &|p| Some(RatFn::symbol(p)))?;
        self.blocks.push((name.to_string(), tf));
        Ok(())
    }
}

type Frac = (Poly<RatFn>, Poly<RatFn>);

/// `num/den` with each symbol replaced by its value, denominators cleared.
fn clear(num: &MPoly, den: &MPoly, vals: &HashMap<Symbol, Frac>) -> Frac {
    let mut k: HashMap<Symbol, u32> = HashMap::new();
    for p in [num, den] {
        for (m, _) in p.terms() {
            for &(s, e) in m.factors() {
                let v = k.entry(s).or_insert(0);
                *v = (*v).max(e);
            }
        }
    }
    let eval = |p: &MPoly| -> Poly<RatFn> {
        let mut acc = Poly::zero();
        for (m, c) in p.terms() {
            let mut t = Poly::constant(RatFn::constant(c.clone()));
            for (&s, &ks) in &k {
                let e = m.exponent(s);
                let (n, d) = &vals[&s];
                t = &(&t * &n.pow(e)) * &d.pow(ks - e);
            }
            acc = &acc + &t;
        }
        acc
    };
    (eval(num), eval(den))
}

fn find<'a, T>(list: &'a [(String, T)], name: &str) -> Option<&'a T> {
    list.iter().find(|(n, _)| n == name).map(|(_, t)| t)
}

fn atom_value(ctx: &Context, atom: &Atom, v: &SymbolicValues) -> Result<Frac, DiagramError> {
    let d = &ctx.diagram;
    let mut vals = HashMap::new();
    for p in [&atom.num, &atom.den] {
        for s in p.symbols() {
            let Some(SSym::Block(id) | SSym::Hold(id)) = ctx.tables.ssyms.get(&s) else {
                continue;
            };
            let name = d.node(*id).name();
            let g = find(&v.blocks, name)
                .ok_or_else(|| DiagramError::SymbolicBlock { name: name.to_string() })?;
            vals.insert(s, (g.num().clone(), g.den().clone()));
        }
    }
    let (mut pn, mut pd) = clear(&atom.num, &atom.den, &vals);
    if let Some(r) = atom.input {
        let name = d.node(r).name();
        let rs = find(&v.inputs, name).ok_or_else(|| DiagramError::NoSuchPort {
            what: format!("the input {name}(s) is needed and was not given"),
        })?;
        pn = &pn * rs.num();
        pd = &pd * rs.den();
    }
    // Lowest terms in s first, so the residues see the product's true poles.
    let p = Tf::try_new(pn, pd, S)?;
    let method = if atom.hold.is_some() { C2dMethod::Zoh } else { C2dMethod::Impulse };
    let opts = C2dOptions { method, ..Default::default() };
    Ok(c2d_sym(p.num(), p.den(), &v.period, &opts)?)
}

impl Expression {
    /// The symbolic value with symbolic blocks: each atom replaced by the
    /// closed-form Z-transform of its product (in `z`, the parameters and
    /// `e^{pT}`), returned as `(numerator, monic denominator)` in `z`,
    /// cancelled exactly.
    ///
    /// # Errors
    /// [`DiagramError::SymbolicBlock`] for a block or digital block missing
    /// from `values`; [`DiagramError::NoSuchPort`] for a missing input;
    /// [`DiagramError::C2d`] when a product has no closed form (a
    /// denominator that does not split into linear factors) or is not
    /// strictly proper.
    ///
    /// # Examples
    /// Example 4.3.1: `G1 = 1/(s + a)`, `G2 = a/(s (s + a))` with a sampler
    /// between give `z^2 (1 - e^{-aT})/((z - 1)(z - e^{-aT})^2)`.
    /// ```
    /// use zplane_diagram::{Diagram, SymbolicValues};
    /// use zplane_sym::RatFn;
    /// let d: Diagram = "input U\nsampler U* U\nblock G1 U*\nsampler X* G1\nblock G2 X*\noutput Y G2".parse()?;
    /// let mut v = SymbolicValues::default();
    /// v.block("G1", "1/(s + a)", &["a"])?;
    /// v.block("G2", "a/(s (s + a))", &["a"])?;
    /// let (num, den) = d.reduce()?.pulse_tf()?.to_tf_sym(&v)?;
    /// let e = RatFn::exp(-(RatFn::symbol("a") * RatFn::symbol("T")));
    /// assert_eq!(num.coeff(2), RatFn::one_value() - &e);
    /// assert_eq!(num.coeff(1), RatFn::zero_value());
    /// // (z - 1)(z - e)^2 = z^3 - (1 + 2e) z^2 + (2e + e^2) z - e^2
    /// assert_eq!(den.coeff(0), -(&e * &e));
    /// # Ok::<(), zplane_diagram::DiagramError>(())
    /// ```
    pub fn to_tf_sym(&self, values: &SymbolicValues) -> Result<Frac, DiagramError> {
        let ctx = self.context();
        let value = self.value();
        let mut vals: HashMap<Symbol, Frac> = HashMap::new();
        for s in value.symbols() {
            let v = match ctx.tables.zsyms.get(&s) {
                Some(ZSym::Atom(k)) => atom_value(ctx, &ctx.tables.atoms[*k], values)?,
                Some(ZSym::Digital(id)) => {
                    let name = ctx.diagram.node(*id).name();
                    let g = find(&values.digital, name)
                        .ok_or_else(|| DiagramError::SymbolicBlock { name: name.to_string() })?;
                    (g.num().clone(), g.den().clone())
                }
                Some(ZSym::Z) | None => (Poly::x(), Poly::one()),
            };
            vals.insert(s, v);
        }
        let (n, d) = clear(value.num(), value.den(), &vals);
        if d.is_zero() {
            return Err(DiagramError::Singular { output: self.lhs().to_string() });
        }
        // The domain only carries the normalisation (gcd, monic); its period
        // is not used.
        let tf = Tf::try_new(n, d, Z::new(1.0))?;
        let (num, den, _) = tf.into_parts();
        debug_assert!(den.leading_coeff().is_one());
        Ok((num, den))
    }
}
