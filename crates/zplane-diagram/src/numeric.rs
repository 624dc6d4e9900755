//! Numeric evaluation of a reduced diagram with concrete blocks.
//!
//! Every value is kept as a numerator polynomial over a **multiset of pole
//! identities** (see [`crate::poles`]: a pole is the bit pattern of its
//! computed value, so the same pole is the same key wherever it occurs).
//!
//! *Atoms.* The continuous product `I(s) m(s)/Δ(s)` of an atom
//! `[I · h · m/Δ]*` is built from the blocks' own zeros and poles, each
//! block's (and input's) roots computed once: `m/Δ` is cleared by the lcm
//! of the pole multisets of its monomials, the same bookkeeping as below,
//! so the only polynomial whose roots are computed is a continuous loop's
//! characteristic polynomial (`1` without a loop). A zero of one block on a
//! pole of another is cancelled (see [`CANCEL_TOL`]). The factors are
//! Z-transformed by [`c2d_zpk_parts`]: the plain `Z{P(s)}` (impulse
//! method, no factor T) without a hold, the ZOH method
//! `(1 - z^-1) Z{P(s)/s}` with one; its poles are the exact images
//! `e^{pT}`, so one block pole gives bitwise one z-pole in every atom, and
//! its numerator comes from the matrix exponential.
//!
//! *Digital blocks* keep their numerator and join their denominator's roots
//! (computed once) to the multiset, so that a digital pole at `z = 1` or
//! `z = 0` is one identity with the same pole of a step input or a dead
//! time; a low-order controller's roots reproduce its denominator to
//! rounding. `z` is the polynomial `z`.
//!
//! *Clearing.* The rational function `N/D` in these values is multiplied by
//! the least common multiple `L` of its monomials' pole multisets: each
//! monomial `c ∏ a^{e_a}` becomes `c ∏ n_a^{e_a} · (L / ∏ d_a^{e_a})`, the
//! quotient a multiset difference, never a polynomial division
//! ([`crate::cleared`]). `G/(1 + G H)` with `G = g/(z - p)`, `H = h/(z - p)`
//! becomes `g (z - p)/((z - p)^2 + g h)`, and a pole that `RG(z)` and
//! `G(z)` share is counted once.
//!
//! *Common factors* of the cleared numerator and denominator can then only
//! be factors `z - q` of `L` (a real quadratic for a pair): both are
//! evaluated at `q` term by term with a running rounding-error bound (a
//! term holding the factor is exactly zero), and where both vanish within
//! their bounds the factor is divided out (structurally where a term holds
//! it, by synthetic division of the others' sum). Floating point decides
//! this, so [`Evaluation::cancelled`] lists each such factor (zero and pole
//! both `q`), after the s-domain pairs cancelled inside atoms.
//!
//! Coefficients below `64 ε` times the largest of their polynomial are
//! round-off where the exact value is 0, and are set to 0.
//!
//! # Accuracy
//! Exact by construction (counting, no tolerance): which poles the atoms
//! share, the lcm, and the factors removed from the terms that hold them.
//! Floating point decides two things: an s-domain zero-pole cancellation
//! inside an atom (a candidate within [`CANCEL_TOL`], kept only if the
//! function changes by less than `1e-11` relative at probe points), and a
//! final common factor (the computed values no larger than their bounds,
//! `3 u μ` for Horner (Higham, Algorithm 5.1) plus `γ(k) |P|(|q|)` for the
//! `k` roundings that formed each term, `γ(k) = k u/(1 - k u)`; no fixed
//! tolerance). Each atom is as accurate as `c2d` (poles `e^{pT}` to a few
//! ulps, numerator by the matrix exponential), and the cleared polynomials
//! have the degree of `L` plus the numerators', not of every atom's
//! denominator multiplied in. Against the hybrid simulation, step
//! responses agree to about 1e-11 of the largest sample over 15 samples
//! (`tests/prop_reduce_sim.rs`).

use std::collections::HashMap;
use std::collections::hash_map::Entry;

use num_complex::Complex64;
use zplane_poly::coeff::q_to_f64;
use zplane_poly::{Poly, Tol};
use zplane_sym::{MPoly, Monomial, RatFn, Symbol};
use zplane_tf::c2d::{C2dMethod, C2dOptions, Zpk, c2d_zpk_parts};
use zplane_tf::{S, SamplePeriod, Tf, TfError, Z};

use crate::atom::{Atom, SSym, ZSym};
use crate::cancel::{AGREE_REL, PROBES, cancel_common};
use crate::cleared::{Cleared, Term, abs_poly};
use crate::error::DiagramError;
use crate::model::NodeId;
use crate::poles::{self, Poles, conjugate_closed, poles_of};
use crate::reduce::Context;

/// The tolerance within which a zero and a pole of an atom's continuous
/// product are candidates for cancellation before its Z-transform,
/// `|z - p| <= 1e-7 · max(1, |p|)` (roots of a loop's polynomials are only
/// accurate to about `sqrt(eps) ≈ 1.5e-8` where they are double); a
/// candidate is cancelled only if the function is unchanged by it to
/// `1e-11` relative at probe points (see [`Evaluation::cancelled`]). The
/// common factors of the final function are decided by rounding-error
/// bounds instead (see the module docs).
///
/// # Examples
/// ```
/// use zplane_diagram::CANCEL_TOL;
/// // The test applied to a zero and a pole of an atom's product.
/// let near = |zero: f64, pole: f64| {
///     (zero - pole).abs() <= CANCEL_TOL.abs + CANCEL_TOL.rel * pole.abs().max(1.0)
/// };
/// assert!(near(0.5, 0.5 + 2e-8)); // within sqrt(eps): a candidate
/// assert!(!near(0.5, 0.5 + 1e-6));
/// assert!(near(-200.0, -200.0 + 1e-5)); // relative beyond |p| = 1
/// ```
pub const CANCEL_TOL: Tol = Tol { abs: 0.0, rel: 1e-7 };

/// One zero-pole pair that the numeric evaluation cancelled in floating
/// point.
///
/// # Examples
/// ```
/// use zplane_diagram::NumericCancellation;
/// use num_complex::Complex64;
/// let c = NumericCancellation { atom: None, zero: Complex64::new(0.5, 0.0), pole: Complex64::new(0.5, 0.0) };
/// assert!(c.atom.is_none()); // cancelled in the final z-level function
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct NumericCancellation {
    /// `Some(name)` for a pair cancelled in the s-domain product of the atom
    /// `name` (`GH`) before its Z-transform; `None` for a factor of the final
    /// function of `z`.
    pub atom: Option<String>,
    /// The zero, as computed; for a factor of the final function, the pole
    /// `q` that numerator and denominator share to rounding.
    pub zero: Complex64,
    /// The pole, as computed.
    pub pole: Complex64,
}

/// A numeric value of a reduced diagram, with the zero-pole pairs that
/// floating point cancelled on the way.
///
/// # Examples
/// ```
/// let d: zplane_diagram::Diagram = "period 0.1\ninput R\nsampler R* R\nblock G R* = 1/s\noutput Y G".parse()?;
/// let v = d.reduce()?.pulse_tf()?.evaluate(&[])?;
/// assert_eq!(v.tf.to_string(), "z/(z - 1)");
/// assert!(v.cancelled.is_empty()); // nothing was cancelled numerically
/// # Ok::<(), zplane_diagram::DiagramError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// The value, a function of `z`.
    pub tf: Tf<Z, f64>,
    /// The poles of `tf` with their multiplicities when the denominator is
    /// a product of known pole factors (an open-loop value: one cleared
    /// term `c z^k ∏ f_q`): the atoms' poles as the conversions computed
    /// them (`e^{pT}` of exact continuous poles, repeated poles bitwise
    /// equal), which the roots of the expanded `tf.den()` would scatter.
    /// `None` when the denominator is a sum (a closed loop): its poles are
    /// the roots of `tf.den()`.
    pub poles: Option<Vec<zplane_poly::Root>>,
    /// Every zero-pole pair cancelled numerically, inside atoms first, then
    /// in the final function.
    pub cancelled: Vec<NumericCancellation>,
}

/// A value `num / ∏ f_q^m` over pole identities `q`: a block `G(s)`, or an
/// atom's pulse transfer function, digital block or `z` at the z level.
#[derive(Debug, Clone)]
struct Value {
    num: Poly<f64>,
    poles: Poles,
}

/// A block or input factored once: its zeros, poles and gain, and the same
/// as a [`Value`] (its own numerator over its poles' identities).
#[derive(Debug, Clone)]
struct Factors {
    zpk: Zpk,
    value: Value,
}

/// The factored blocks and inputs of one evaluation, each computed once.
#[derive(Default)]
struct Roots {
    blocks: HashMap<NodeId, Factors>,
    inputs: HashMap<String, Factors>,
}

/// `num/den` factored, complex roots in exactly conjugate pairs.
fn factored(num: &Poly<f64>, den: &Poly<f64>) -> Result<Zpk, DiagramError> {
    if num.is_zero() {
        return Ok(Zpk::new(Vec::new(), Vec::new(), 0.0));
    }
    let z = Zpk::from_polys(num, den)?;
    Ok(Zpk::new(conjugate_closed(&z.zeros), conjugate_closed(&z.poles), z.gain))
}

/// Whether an exact polynomial has a repeated factor (`gcd(p, p') ≠ 1`).
fn has_repeated_factor(p: &Poly<zplane_poly::Q>) -> bool {
    p.degree().unwrap_or(0) > 1 && p.gcd(&p.derivative()).degree().unwrap_or(0) > 0
}

/// A transfer function (monic denominator) factored once.
fn factors_of(num: &Poly<f64>, den: &Poly<f64>) -> Result<Factors, DiagramError> {
    let zpk = factored(num, den)?;
    let value = Value { num: num.clone(), poles: poles_of(&zpk.poles) };
    Ok(Factors { zpk, value })
}

impl Roots {
    fn block(&mut self, ctx: &Context, id: NodeId) -> Result<&Factors, DiagramError> {
        if let Entry::Vacant(slot) = self.blocks.entry(id) {
            let node = ctx.diagram.node(id);
            let g = node
                .continuous_tf()
                .ok_or_else(|| DiagramError::SymbolicBlock { name: node.name().to_string() })?;
            // An exact block with a repeated factor takes its roots from the
            // exact factorization: the roots of the expanded f64 polynomial
            // scatter a pole of multiplicity m by about ε^(1/m) (`(s + 1)^60`
            // spread over a disc of radius 0.9). Square-free blocks keep the
            // numeric roots, accurate to a few units in the last place.
            let exact = match node.exact_tf() {
                Some(e) if has_repeated_factor(e.den()) || has_repeated_factor(e.num()) => {
                    Some(Zpk::from_exact(e.num(), e.den())?)
                }
                _ => None,
            };
            let f = match exact {
                Some(z) => {
                    let zpk =
                        Zpk::new(conjugate_closed(&z.zeros), conjugate_closed(&z.poles), z.gain);
                    let value = Value { num: g.num().clone(), poles: poles_of(&zpk.poles) };
                    Factors { zpk, value }
                }
                None => factors_of(g.num(), g.den())?,
            };
            slot.insert(f);
        }
        Ok(&self.blocks[&id])
    }

    fn input(
        &mut self,
        name: &str,
        inputs: &[(&str, Tf<S, f64>)],
    ) -> Result<&Factors, DiagramError> {
        if let Entry::Vacant(slot) = self.inputs.entry(name.to_string()) {
            let rs = inputs.iter().find(|(n, _)| *n == name).ok_or_else(|| {
                DiagramError::NoSuchPort {
                    what: format!("the input {name}(s) is needed and was not given"),
                }
            })?;
            slot.insert(factors_of(rs.1.num(), rs.1.den())?);
        }
        Ok(&self.inputs[name])
    }
}

/// The roots of the factors `∏ f_q^m`: each identity, and its conjugate
/// for a pair.
fn roots_of(p: &Poles) -> Vec<Complex64> {
    let mut out = Vec::new();
    for (&k, &m) in p {
        for _ in 0..m {
            out.push(k.value());
            if k.is_pair() {
                out.push(k.value().conj());
            }
        }
    }
    out
}

/// Cancels the zero-pole pairs of a factored product that coincide: a zero
/// within [`CANCEL_TOL`] of a pole, and close enough that the function
/// changes by less than [`AGREE_REL`] at every probe point. A complex pair
/// goes with its conjugate.
fn cancel_roots(
    zeros: &mut Vec<Complex64>,
    poles: &mut Vec<Complex64>,
) -> Vec<(Complex64, Complex64)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < zeros.len() {
        let z = zeros[i];
        let best = poles
            .iter()
            .enumerate()
            .filter(|(_, p)| z.im >= 0.0 && (p.im == 0.0) == (z.im == 0.0) && p.im >= 0.0)
            .map(|(j, p)| (j, (z - p).norm()))
            .min_by(|a, b| a.1.total_cmp(&b.1));
        let Some((j, dist)) = best else {
            i += 1;
            continue;
        };
        let p = poles[j];
        let candidate = dist <= CANCEL_TOL.abs + CANCEL_TOL.rel * p.norm().max(1.0);
        // (x - z)/(x - p) = 1 + (p - z)/(x - p): the change at each probe
        // (half the allowance each for a pair and its conjugate).
        let unchanged = PROBES.iter().all(|&(r, th)| {
            let x = Complex64::from_polar(r, th);
            dist <= 0.5 * AGREE_REL * (x - p).norm().min((x - p.conj()).norm())
        });
        if !(candidate && unchanged) {
            i += 1;
            continue;
        }
        zeros.remove(i);
        poles.remove(j);
        out.push((z, p));
        if z.im > 0.0 {
            if let Some(k) = zeros.iter().position(|&w| w == z.conj()) {
                zeros.remove(k);
            }
            if let Some(k) = poles.iter().position(|&w| w == p.conj()) {
                poles.remove(k);
            }
            out.push((z.conj(), p.conj()));
        }
        // Removals shift the list: look at position i again.
    }
    out
}

/// The continuous product `I(s) m(s)/Δ(s)` of an atom, factored.
///
/// The blocks enter with their own zeros and poles (each block factored
/// once), and `m/Δ` is cleared by the lcm `L` of the pole multisets of its
/// monomials, as at the z level: the numerator is `m`'s zeros and the
/// poles `L/poles(m)`; the denominator is the cleared `Δ`, whose terms'
/// common pole factors are exact and whose remaining sum (`1` without a
/// loop; the loop's characteristic polynomial with one) is the only
/// polynomial whose roots are computed. Identical identities on both sides
/// cancel exactly; a zero of one block on a pole of another is cancelled by
/// [`cancel_roots`] and reported.
fn atom_product(
    ctx: &Context,
    atom: &Atom,
    inputs: &[(&str, Tf<S, f64>)],
    roots: &mut Roots,
    cancelled: &mut Vec<NumericCancellation>,
) -> Result<Zpk, DiagramError> {
    let mut vals: HashMap<Symbol, Factors> = HashMap::new();
    for p in [&atom.num, &atom.den] {
        for s in p.symbols() {
            if let Some(SSym::Block(id) | SSym::Hold(id)) = ctx.tables.ssyms.get(&s) {
                let f = roots.block(ctx, *id)?.clone();
                vals.insert(s, f);
            }
        }
    }
    let values: HashMap<Symbol, Value> = vals.iter().map(|(&s, f)| (s, f.value.clone())).collect();
    let (num, mut den, _) = clear(&atom.num, &atom.den, &values);
    // The numerator: a monomial c ∏ b^e stays factored.
    let (mut zeros, mut gain, mut num_rest) = match atom.num.terms() {
        [(m, c)] => {
            let mut zeros = Vec::new();
            let mut gain = q_to_f64(c);
            for &(s, e) in m.factors() {
                if let Some(f) = vals.get(&s) {
                    for _ in 0..e {
                        zeros.extend_from_slice(&f.zpk.zeros);
                        gain *= f.zpk.gain;
                    }
                }
            }
            (zeros, gain, num.terms[0].rest.clone())
        }
        _ => {
            let z = factored(&num.expand(), &Poly::one())?;
            (z.zeros, z.gain, Poles::new())
        }
    };
    // The denominator: the pole factors every term holds, then the rest.
    let mut common = den.terms.first().map(|t| t.rest.clone()).unwrap_or_default();
    for t in den.terms.iter().skip(1) {
        common.retain(|k, m| match t.rest.get(k) {
            Some(&n) => {
                *m = (*m).min(n);
                true
            }
            None => false,
        });
    }
    for t in &mut den.terms {
        t.rest = poles::quotient(&t.rest, &common);
    }
    let delta = den.expand();
    if delta.is_zero() {
        return Err(TfError::ZeroDenominator { context: "a continuous loop's determinant" }.into());
    }
    let mut poles_list = Vec::new();
    if delta.degree().unwrap_or(0) > 0 {
        let z = factored(&Poly::one(), &delta)?;
        poles_list = z.poles;
        gain *= z.gain;
    } else {
        gain /= delta.coeff(0);
    }
    // The same identity in the numerator's and the denominator's factors.
    let shared: Poles =
        num_rest.iter().filter_map(|(k, &m)| common.get(k).map(|&n| (*k, m.min(n)))).collect();
    num_rest = poles::quotient(&num_rest, &shared);
    let common = poles::quotient(&common, &shared);
    zeros.extend(roots_of(&num_rest));
    poles_list.extend(roots_of(&common));
    if let Some(r) = atom.input {
        let f = roots.input(ctx.diagram.node(r).name(), inputs)?;
        zeros.extend_from_slice(&f.zpk.zeros);
        poles_list.extend_from_slice(&f.zpk.poles);
        gain *= f.zpk.gain;
    }
    let pairs = cancel_roots(&mut zeros, &mut poles_list);
    cancelled.extend(pairs.into_iter().map(|(zero, pole)| NumericCancellation {
        atom: Some(atom.name().to_string()),
        zero,
        pole,
    }));
    Ok(Zpk::new(zeros, poles_list, gain))
}

fn atom_value(
    ctx: &Context,
    atom: &Atom,
    t: f64,
    inputs: &[(&str, Tf<S, f64>)],
    roots: &mut Roots,
    cancelled: &mut Vec<NumericCancellation>,
) -> Result<Value, DiagramError> {
    let g = atom_product(ctx, atom, inputs, roots, cancelled)?;
    if g.gain == 0.0 {
        return Ok(Value { num: Poly::zero(), poles: Poles::new() });
    }
    let method = if atom.hold.is_some() { C2dMethod::Zoh } else { C2dMethod::Impulse };
    let opts = C2dOptions { method, ..Default::default() };
    let (num, zpoles) = c2d_zpk_parts(&g, t, &opts)?;
    Ok(Value { num, poles: poles_of(&zpoles) })
}

/// The powers `n^i`, their envelopes `|n|^i` and rounding counts.
type Powers = Vec<(Poly<f64>, Poly<f64>, usize)>;

/// `num/den` with each symbol replaced by its value, both multiplied by the
/// least common multiple `L` of the monomials' pole multisets; returns the
/// two cleared sums and `L`.
fn clear(num: &MPoly, den: &MPoly, vals: &HashMap<Symbol, Value>) -> (Cleared, Cleared, Poles) {
    let mono_poles = |m: &Monomial| -> Poles {
        let mut p = Poles::new();
        for &(s, e) in m.factors() {
            if let Some(v) = vals.get(&s) {
                poles::add(&mut p, &v.poles, e);
            }
        }
        p
    };
    let mut lcm = Poles::new();
    let mut top: HashMap<Symbol, u32> = HashMap::new();
    for p in [num, den] {
        for (m, _) in p.terms() {
            poles::lcm_into(&mut lcm, &mono_poles(m));
            for &(s, e) in m.factors() {
                let v = top.entry(s).or_insert(0);
                *v = (*v).max(e);
            }
        }
    }
    let mut pows: HashMap<Symbol, Powers> = HashMap::new();
    for (&s, &ks) in &top {
        let Some(v) = vals.get(&s) else { continue };
        let n = &v.num;
        let na = abs_poly(n);
        let mut v: Powers = vec![(Poly::one(), Poly::one(), 0)];
        for i in 0..ks as usize {
            let next = {
                let (p, a, k) = &v[i];
                (p * n, a * &na, k + n.coeffs().len())
            };
            v.push(next);
        }
        pows.insert(s, v);
    }
    let sum = |p: &MPoly| -> Cleared {
        let terms = p
            .terms()
            .iter()
            .map(|(m, c)| {
                let c = q_to_f64(c);
                let (mut poly, mut abs, mut k) = (Poly::constant(c), Poly::constant(c.abs()), 1);
                for &(s, e) in m.factors() {
                    let Some(pw) = pows.get(&s) else { continue };
                    let (np, na, nk) = &pw[e as usize];
                    poly = &poly * np;
                    abs = &abs * na;
                    k += nk + np.coeffs().len();
                }
                Term { poly, abs, k, rest: poles::quotient(&lcm, &mono_poles(m)) }
            })
            .collect();
        Cleared { terms }
    };
    (sum(num), sum(den), lcm)
}

fn period(ctx: &Context) -> Result<f64, DiagramError> {
    ctx.diagram.period().ok_or(DiagramError::NoPeriod)
}

/// The value of a z-level rational function with concrete blocks.
pub(crate) fn evaluate(
    ctx: &Context,
    value: &RatFn,
    inputs: &[(&str, Tf<S, f64>)],
) -> Result<Evaluation, DiagramError> {
    let t = period(ctx)?;
    let mut cancelled = Vec::new();
    let dom = Z::with_period(SamplePeriod::try_new(t)?);
    let mut roots = Roots::default();
    let mut vals: HashMap<Symbol, Value> = HashMap::new();
    for s in value.symbols() {
        let v = match ctx.tables.zsyms.get(&s) {
            Some(ZSym::Atom(k)) => {
                atom_value(ctx, &ctx.tables.atoms[*k], t, inputs, &mut roots, &mut cancelled)?
            }
            Some(ZSym::Digital(id)) => {
                let node = ctx.diagram.node(*id);
                let g = node
                    .digital_tf()
                    .ok_or_else(|| DiagramError::SymbolicBlock { name: node.name().to_string() })?;
                // The denominator is monic, so its roots carry it whole.
                let f = factored(&Poly::one(), g.den())?;
                Value { num: g.num().clone(), poles: poles_of(&f.poles) }
            }
            Some(ZSym::Z) | None => Value { num: Poly::x(), poles: Poles::new() },
        };
        vals.insert(s, v);
    }
    if value.num().is_zero() {
        return Ok(Evaluation { tf: Tf::zero(dom), cancelled, poles: None });
    }
    let (mut n, mut d, lcm) = clear(value.num(), value.den(), &vals);
    if !n.expand().is_zero() {
        for key in cancel_common(&mut n, &mut d, &lcm) {
            let q = key.value();
            cancelled.push(NumericCancellation { atom: None, zero: q, pole: q });
            if key.is_pair() {
                cancelled.push(NumericCancellation { atom: None, zero: q.conj(), pole: q.conj() });
            }
        }
    }
    let poles = match d.terms.as_slice() {
        [t] => known_poles(t),
        _ => None,
    };
    let tf = Tf::try_new(n.expand(), d.expand(), dom.clone())?;
    // A denominator that is a product of known factors has no round-off to
    // flush: its small coefficients are relatively accurate (the constant
    // term e^{-6} of (z - e^{-0.1})^60 is 4e-19 of the largest), and flushing
    // them would add poles at 0.
    let den = if poles.is_some() { tf.den().clone() } else { flush_roundoff(tf.den()) };
    let tf = Tf::try_new(flush_roundoff(tf.num()), den, dom)?;
    let poles = poles.filter(|p| {
        p.iter().map(|r| r.multiplicity).sum::<usize>() == tf.den().degree().unwrap_or(0)
    });
    Ok(Evaluation { tf, cancelled, poles })
}

/// The roots of a single cleared term `c z^k ∏ f_q^m` (`None` unless its
/// polynomial part is a monomial): each pole identity with its
/// multiplicity (a pair as both members), and `0` `k` times.
fn known_poles(t: &Term) -> Option<Vec<zplane_poly::Root>> {
    let c = t.poly.coeffs();
    let k = c.iter().position(|x| *x != 0.0)?;
    if c.len() != k + 1 {
        return None;
    }
    let mut out = Vec::new();
    let mut push = |value: Complex64, multiplicity: usize| {
        out.push(zplane_poly::Root { value, multiplicity });
    };
    for (&key, &m) in &t.rest {
        let q = key.value();
        push(q, m as usize);
        if key.is_pair() {
            push(q.conj(), m as usize);
        }
    }
    if k > 0 {
        push(Complex64::new(0.0, 0.0), k);
    }
    // The order of the conversions' pole lists: decreasing real part, then
    // decreasing imaginary part.
    out.sort_by(|a, b| b.value.re.total_cmp(&a.value.re).then(b.value.im.total_cmp(&a.value.im)));
    Some(out)
}

/// Sets to zero the coefficients below `64 ε` times the largest one: the
/// round-off left where exact arithmetic gives 0 (the `z^0` coefficient of
/// `z^2 (1 - e^{-aT})`, say).
fn flush_roundoff(p: &Poly<f64>) -> Poly<f64> {
    let scale = p.coeffs().iter().fold(0.0_f64, |m, c| m.max(c.abs()));
    let cut = 64.0 * f64::EPSILON * scale;
    Poly::from_ascending(
        p.coeffs().iter().map(|&c| if c.abs() <= cut { 0.0 } else { c }).collect::<Vec<_>>(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> Complex64 {
        Complex64::new(re, im)
    }

    #[test]
    fn s_domain_pairs_cancel_only_when_they_coincide() {
        // A zero of one block on a pole of another (-1, and the pair
        // -1 ± 2i up to a last-bit difference) goes; a zero 1e-6 from the
        // pole -3 stays, since it would change the function by about 1e-6.
        let mut zeros = vec![c(-1.0, 0.0), c(-1.0, 2.0), c(-1.0, -2.0), c(-3.000001, 0.0)];
        let mut poles = vec![
            c(-3.0, 0.0),
            c(-1.0, 0.0),
            c(-1.0 + 1e-16, 2.0),
            c(-1.0 + 1e-16, -2.0),
            c(-5.0, 0.0),
        ];
        let gone = cancel_roots(&mut zeros, &mut poles);
        assert_eq!(gone.len(), 3, "{gone:?}");
        assert_eq!(zeros, [c(-3.000001, 0.0)]);
        assert_eq!(poles, [c(-3.0, 0.0), c(-5.0, 0.0)]);
    }
}
