//! Numeric evaluation of a reduced diagram with concrete blocks.
//!
//! Each atom `[I · h · m/Δ]*` becomes a pulse transfer function: the
//! continuous product `I(s) m(s)/Δ(s)` is formed from the concrete blocks,
//! then Z-transformed by [`c2d`](zplane_tf::c2d::c2d_parts) — the plain
//! `Z{P(s)}` (impulse method, no factor T) without a hold, and the ZOH
//! method `(1 - z^-1) Z{P(s)/s}` with one. Digital blocks give their own
//! `D(z)`, and `z` is `z`.
//!
//! The rational function in these values is then evaluated by clearing
//! denominators: with `a = n_a/d_a` and `k_a` the highest power of `a` in
//! either the numerator or the denominator, both are multiplied by
//! `Π d_a^{k_a}`, so that `G/(1 + G H)` becomes `g_n h_d/(g_d h_d + g_n h_n)`
//! with no spurious common factor (the textbook's own way of simplifying a
//! compound fraction). Factors that do cancel (shared poles of `G(z)` and
//! `GH(z)`, say) are then removed: [`Tf::minreal`] with the tolerance
//! [`CANCEL_TOL`] proposes zero-pole pairs, and a pair is cancelled only if
//! the function is unchanged by it, to `1e-11` relative at probe points on
//! and off the unit circle. A true common factor passes (an inexact double
//! root too); a zero and a pole that are merely close stay. Floating point
//! decides this, so [`Evaluation::cancelled`] lists every pair cancelled,
//! with the s-domain pairs cancelled inside an atom's product.
//!
//! Coefficients below `64 ε` times the largest of their polynomial are
//! round-off where the exact value is 0, and are set to 0.
//!
//! # Accuracy
//! Each atom is as accurate as `c2d` (discrete poles are exact images
//! `e^{pT}` of the continuous ones). Cancellation considers a zero and a
//! pole closer than `1e-7 · max(1, |p|)` (double roots computed from
//! polynomial coefficients are only accurate to about `sqrt(eps) ≈ 1.5e-8`)
//! and keeps only those that leave the function unchanged, so a near-miss
//! pair no longer costs accuracy.

use std::collections::HashMap;

use zplane_poly::coeff::q_to_f64;
use zplane_poly::{Poly, Tol};
use zplane_sym::{MPoly, Symbol};
use zplane_tf::c2d::{C2dMethod, C2dOptions, c2d_parts};
use zplane_tf::{S, SamplePeriod, Tf, Z};

use num_complex::Complex64;

use crate::atom::{Atom, SSym, ZSym};
use crate::cancel::cancel_verified;
use crate::error::DiagramError;
use crate::reduce::Context;
use zplane_sym::RatFn;

/// The tolerance within which a zero and a pole are candidates for the
/// final cancellation, `|z - p| <= 1e-7 · max(1, |p|)`; a candidate is
/// cancelled only if the function is unchanged by it (see
/// [`Evaluation::cancelled`]).
pub const CANCEL_TOL: Tol = Tol { abs: 0.0, rel: 1e-7 };

/// The tolerance within which a zero and a pole of one atom's continuous
/// product are candidates for cancellation before its Z-transform.
const ATOM_CANCEL_TOL: Tol = Tol { abs: 0.0, rel: 1e-9 };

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
    /// `name` (`GH`) before its Z-transform; `None` for a pair of the final
    /// function of `z`.
    pub atom: Option<String>,
    /// The zero, as computed.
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
    /// Every zero-pole pair cancelled numerically, inside atoms first, then
    /// in the final function.
    pub cancelled: Vec<NumericCancellation>,
}

type Frac = (Poly<f64>, Poly<f64>);
/// The powers `n^i` and `d^i` of one value, `i = 0..=k`.
type Powers = (Vec<Poly<f64>>, Vec<Poly<f64>>);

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
    // Powers n_s^i and d_s^i for i = 0..=k_s.
    let mut pows: HashMap<Symbol, Powers> = HashMap::new();
    for (&s, &ks) in &k {
        let (n, d) = &vals[&s];
        let mut np = vec![Poly::one()];
        let mut dp = vec![Poly::one()];
        for i in 0..ks as usize {
            np.push(&np[i] * n);
            dp.push(&dp[i] * d);
        }
        pows.insert(s, (np, dp));
    }
    let eval = |p: &MPoly| -> Poly<f64> {
        let mut acc = Poly::zero();
        for (m, c) in p.terms() {
            let mut t = Poly::constant(q_to_f64(c));
            for (&s, &ks) in &k {
                let e = m.exponent(s);
                let (np, dp) = &pows[&s];
                t = &(&t * &np[e as usize]) * &dp[(ks - e) as usize];
            }
            acc = &acc + &t;
        }
        acc
    };
    (eval(num), eval(den))
}

fn period(ctx: &Context) -> Result<f64, DiagramError> {
    ctx.diagram.period().ok_or(DiagramError::NoPeriod)
}

fn atom_value(
    ctx: &Context,
    atom: &Atom,
    t: f64,
    inputs: &[(&str, Tf<S, f64>)],
    cancelled: &mut Vec<NumericCancellation>,
) -> Result<Frac, DiagramError> {
    let d = &ctx.diagram;
    let mut vals = HashMap::new();
    for p in [&atom.num, &atom.den] {
        for s in p.symbols() {
            let id = match ctx.tables.ssyms.get(&s) {
                Some(SSym::Block(id) | SSym::Hold(id)) => *id,
                None => continue,
            };
            let node = d.node(id);
            let g = node
                .continuous_tf()
                .ok_or_else(|| DiagramError::SymbolicBlock { name: node.name().to_string() })?;
            vals.insert(s, (g.num().clone(), g.den().clone()));
        }
    }
    let (mut pn, mut pd) = clear(&atom.num, &atom.den, &vals);
    if let Some(r) = atom.input {
        let name = d.node(r).name();
        let rs =
            inputs.iter().find(|(n, _)| *n == name).ok_or_else(|| DiagramError::NoSuchPort {
                what: format!("the input {name}(s) is needed and was not given"),
            })?;
        pn = &pn * rs.1.num();
        pd = &pd * rs.1.den();
    }
    // Cancel exact s-domain common factors (a block zero on another's pole)
    // before transforming, so the atom's poles are the product's true poles.
    let p = Tf::try_new(pn, pd, S)?;
    let (p, pairs) = cancel_verified(&p, ATOM_CANCEL_TOL)?;
    cancelled.extend(pairs.into_iter().map(|c| NumericCancellation {
        atom: Some(atom.name().to_string()),
        zero: c.zero,
        pole: c.pole,
    }));
    let method = if atom.hold.is_some() { C2dMethod::Zoh } else { C2dMethod::Impulse };
    let opts = C2dOptions { method, ..Default::default() };
    Ok(c2d_parts(p.num(), p.den(), t, &opts)?)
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
    let mut vals: HashMap<Symbol, Frac> = HashMap::new();
    for s in value.symbols() {
        let v = match ctx.tables.zsyms.get(&s) {
            Some(ZSym::Atom(k)) => {
                atom_value(ctx, &ctx.tables.atoms[*k], t, inputs, &mut cancelled)?
            }
            Some(ZSym::Digital(id)) => {
                let node = ctx.diagram.node(*id);
                let g = node
                    .digital_tf()
                    .ok_or_else(|| DiagramError::SymbolicBlock { name: node.name().to_string() })?;
                (g.num().clone(), g.den().clone())
            }
            Some(ZSym::Z) | None => (Poly::x(), Poly::one()),
        };
        vals.insert(s, v);
    }
    let (n, d) = clear(value.num(), value.den(), &vals);
    let tf = Tf::try_new(n, d, dom.clone())?;
    let (tf, pairs) = cancel_verified(&tf, CANCEL_TOL)?;
    cancelled.extend(pairs.into_iter().map(|c| NumericCancellation {
        atom: None,
        zero: c.zero,
        pole: c.pole,
    }));
    let tf = Tf::try_new(flush_roundoff(tf.num()), flush_roundoff(tf.den()), dom)?;
    Ok(Evaluation { tf, cancelled })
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
