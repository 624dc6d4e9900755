//! The exact solution set of sign conditions in one symbol.
//!
//! Method (a one-dimensional cylindrical decomposition): the real roots of
//! every numerator and denominator are isolated exactly
//! ([`AlgNum::real_roots`]) on the square-free part of their product; they cut
//! the line into open cells. A rational sample point decides every condition
//! on each cell, and at each root a condition is decided by which of its
//! polynomials vanish there (a vanishing denominator makes it false; a
//! vanishing numerator makes the value zero; otherwise its sign is that of
//! the neighbouring cells). Maximal runs of satisfied cells and points are the
//! intervals of the answer. No floating point is involved.

use std::cmp::Ordering;
use std::collections::HashMap;
use std::fmt;

use num_bigint::BigInt;
use num_traits::{One, Zero};
use zplane_poly::{Poly, Q};

use crate::algnum::AlgNum;
use crate::condition::Condition;
use crate::error::SymError;
use crate::symbol::Symbol;

/// One end of an interval.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Bound {
    /// Unbounded below.
    NegInf,
    /// Unbounded above.
    PosInf,
    /// The end point belongs to the interval.
    Closed(AlgNum),
    /// The end point does not belong to the interval.
    Open(AlgNum),
}

impl Bound {
    /// The end point, if finite.
    #[must_use]
    pub fn value(&self) -> Option<&AlgNum> {
        match self {
            Bound::Closed(a) | Bound::Open(a) => Some(a),
            _ => None,
        }
    }

    /// Whether the end point is excluded (true for infinite ends).
    #[must_use]
    pub fn is_open(&self) -> bool {
        !matches!(self, Bound::Closed(_))
    }
}

/// An interval of the real line with exact ends.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Interval {
    /// The lower end.
    pub lo: Bound,
    /// The upper end.
    pub hi: Bound,
}

impl Interval {
    /// Whether the rational `x` lies in the interval.
    #[must_use]
    pub fn contains(&self, x: &Q) -> bool {
        let above = match &self.lo {
            Bound::NegInf => true,
            Bound::PosInf => false,
            Bound::Closed(a) => a.cmp_rational(x) != Ordering::Greater,
            Bound::Open(a) => a.cmp_rational(x) == Ordering::Less,
        };
        let below = match &self.hi {
            Bound::PosInf => true,
            Bound::NegInf => false,
            Bound::Closed(b) => b.cmp_rational(x) != Ordering::Less,
            Bound::Open(b) => b.cmp_rational(x) == Ordering::Greater,
        };
        above && below
    }

    fn text(&self, name: &str) -> String {
        match (&self.lo, &self.hi) {
            (Bound::NegInf, Bound::PosInf) => format!("all real {name}"),
            (Bound::Closed(a), Bound::Closed(b)) if a == b => format!("{name} = {a}"),
            (Bound::NegInf, Bound::Open(b)) => format!("{name} < {b}"),
            (Bound::NegInf, Bound::Closed(b)) => format!("{name} <= {b}"),
            (Bound::Open(a), Bound::PosInf) => format!("{name} > {a}"),
            (Bound::Closed(a), Bound::PosInf) => format!("{name} >= {a}"),
            (lo, hi) => {
                let op = |b: &Bound| if b.is_open() { "<" } else { "<=" };
                let (Some(a), Some(b)) = (lo.value(), hi.value()) else {
                    return format!("{name} in ({lo:?}, {hi:?})");
                };
                format!("{a} {} {name} {} {b}", op(lo), op(hi))
            }
        }
    }
}

/// The set of values of one symbol where conditions hold: a union of
/// disjoint intervals, ascending.
///
/// # Examples
/// ```
/// use zplane_sym::{parse_ratfn, region::{solve_region, Condition, Rel}};
/// let c = Condition::new(parse_ratfn("K^2 - 2", &["K"]).unwrap(), Rel::Gt);
/// let r = solve_region(&[c]).unwrap();
/// assert_eq!(r.to_string(), "K < -sqrt(2) or K > sqrt(2)");
/// assert!(r.contains(&"3/2".parse().unwrap()));
/// assert!(!r.contains(&"7/5".parse().unwrap()));
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Region {
    /// The symbol (`None` when no condition involves one and none was given).
    pub symbol: Option<Symbol>,
    /// Disjoint intervals in ascending order; empty for the empty set.
    pub intervals: Vec<Interval>,
}

impl Region {
    /// Whether the rational `x` lies in the region.
    #[must_use]
    pub fn contains(&self, x: &Q) -> bool {
        self.intervals.iter().any(|i| i.contains(x))
    }

    /// Whether the region is empty.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.intervals.is_empty()
    }

    /// Whether the region is the whole real line.
    #[must_use]
    pub fn is_everything(&self) -> bool {
        matches!(self.intervals.as_slice(), [Interval { lo: Bound::NegInf, hi: Bound::PosInf }])
    }
}

impl fmt::Display for Region {
    /// `0 < K < 171/395`, `K < -sqrt(2) or K > sqrt(2)`, `all real K`, `no real K`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let name = self.symbol.map_or("x", Symbol::name);
        if self.intervals.is_empty() {
            return write!(f, "no real {name}");
        }
        let parts: Vec<String> = self.intervals.iter().map(|i| i.text(name)).collect();
        f.write_str(&parts.join(" or "))
    }
}

/// Solves conditions in one symbol, inferring the symbol.
///
/// # Errors
/// [`SymError::NotUnivariate`] when the conditions involve several symbols
/// or an atom (use [`simplify_conditions`](crate::region::simplify_conditions)
/// and [`sample_grid`](crate::region::sample_grid) then).
///
/// # Examples
/// ```
/// use zplane_sym::{parse_ratfn, region::{solve_region, Condition, Rel}};
/// // Example 4.5.4 of the textbook, with the correct constant term 6.32K.
/// let k = |s: &str| parse_ratfn(s, &["K"]).unwrap();
/// let conds = [
///     Condition::new(k("6.32K"), Rel::Gt),
///     Condition::new(k("2.736 - 6.32K"), Rel::Gt),
///     Condition::new(k("1.264"), Rel::Gt),
/// ];
/// assert_eq!(solve_region(&conds).unwrap().to_string(), "0 < K < 171/395");
/// ```
pub fn solve_region(conds: &[Condition]) -> Result<Region, SymError> {
    let mut syms: Vec<Symbol> = conds.iter().flat_map(|c| c.expr.symbols()).collect();
    syms.sort();
    syms.dedup();
    match syms.as_slice() {
        [] => solve_region_in(conds, None),
        [s] => solve_region_in(conds, Some(*s)),
        _ => {
            Err(SymError::NotUnivariate { symbols: syms.iter().map(ToString::to_string).collect() })
        }
    }
}

struct Prepared {
    rel: crate::condition::Rel,
    num: Poly<Q>,
    den: Poly<Q>,
    num_sf: Poly<Q>,
    den_sf: Poly<Q>,
}

fn sign_of(x: &Q) -> Ordering {
    x.cmp(&Q::zero())
}

/// Solves conditions in the given symbol (conditions that do not involve it
/// are constants, decided at once).
///
/// # Errors
/// [`SymError::NotUnivariate`] when a condition involves another symbol or an
/// atom.
pub fn solve_region_in(conds: &[Condition], symbol: Option<Symbol>) -> Result<Region, SymError> {
    let var = symbol.unwrap_or_else(|| Symbol::new("x"));
    let mut prepared = Vec::new();
    for c in conds {
        let syms = c.expr.symbols();
        if syms.iter().any(|s| Some(*s) != symbol) {
            return Err(SymError::NotUnivariate {
                symbols: syms.iter().map(ToString::to_string).collect(),
            });
        }
        let Some((num, den)) = c.expr.to_univariate_in(var) else {
            return Err(SymError::NotUnivariate {
                symbols: syms.iter().map(ToString::to_string).collect(),
            });
        };
        if num.is_constant() && den.is_constant() {
            let v = num.coeff(0) / den.coeff(0);
            if !c.rel.holds(sign_of(&v)) {
                return Ok(Region { symbol, intervals: Vec::new() });
            }
            continue;
        }
        let num_sf = if num.is_constant() { Poly::one() } else { num.square_free_part() };
        let den_sf = if den.is_constant() { Poly::one() } else { den.square_free_part() };
        prepared.push(Prepared { rel: c.rel, num, den, num_sf, den_sf });
    }
    let everything = Interval { lo: Bound::NegInf, hi: Bound::PosInf };
    if prepared.is_empty() {
        return Ok(Region { symbol, intervals: vec![everything] });
    }
    // The product of all square-free parts, made square-free again.
    let mut prod = Poly::<Q>::one();
    for p in &prepared {
        prod = &prod * &p.num_sf;
        prod = &prod * &p.den_sf;
    }
    let roots = AlgNum::real_roots(&prod);
    // Give each irrational root the smallest defining polynomial: the gcd of
    // the factors that vanish there.
    let roots: Vec<AlgNum> = roots
        .into_iter()
        .map(|r| {
            if r.as_rational().is_some() {
                return r;
            }
            let AlgNum::Root { poly, .. } = &r else { return r };
            let mut g = poly.clone();
            for p in &prepared {
                for f in [&p.num_sf, &p.den_sf] {
                    if f.degree().unwrap_or(0) > 0 && r.is_root_of(f) {
                        g = g.gcd(f);
                    }
                }
            }
            r.with_factor(&g)
        })
        .collect();
    // Sample points: one rational inside each open cell.
    let samples = cell_samples(&roots);
    let cell_truth: Vec<Vec<bool>> = samples
        .iter()
        .map(|x| {
            prepared
                .iter()
                .map(|p| {
                    let d = p.den.eval(x);
                    let n = p.num.eval(x);
                    // Sample points are never roots, so d is not zero.
                    p.rel.holds(sign_of(&(n / d)))
                })
                .collect()
        })
        .collect();
    let cell_ok: Vec<bool> = cell_truth.iter().map(|v| v.iter().all(|&b| b)).collect();
    let point_ok: Vec<bool> = roots
        .iter()
        .enumerate()
        .map(|(j, r)| {
            prepared.iter().enumerate().all(|(i, p)| {
                if p.den_sf.degree().unwrap_or(0) > 0 && r.is_root_of(&p.den_sf) {
                    return false;
                }
                if p.num_sf.degree().unwrap_or(0) > 0 && r.is_root_of(&p.num_sf) {
                    return p.rel.allows_zero();
                }
                cell_truth[j][i]
            })
        })
        .collect();
    Ok(Region { symbol, intervals: assemble(&roots, &cell_ok, &point_ok) })
}

/// A rational in each of the `n + 1` open cells cut by `n` sorted roots.
fn cell_samples(roots: &[AlgNum]) -> Vec<Q> {
    let one = Q::one();
    if roots.is_empty() {
        return vec![Q::zero()];
    }
    let lower = |r: &AlgNum| match r {
        AlgNum::Rational(q) => q.clone(),
        AlgNum::Root { lo, .. } => lo.clone(),
    };
    let upper = |r: &AlgNum| match r {
        AlgNum::Rational(q) => q.clone(),
        AlgNum::Root { hi, .. } => hi.clone(),
    };
    let mut out = vec![lower(&roots[0]) - &one];
    for w in roots.windows(2) {
        // Between two roots: the midpoint of the gap between their isolating
        // intervals (which are disjoint and hold no other root).
        let (a, b) = (upper(&w[0]), lower(&w[1]));
        out.push((a + b) / Q::from_integer(BigInt::from(2)));
    }
    out.push(upper(&roots[roots.len() - 1]) + one);
    out
}

/// Maximal runs of satisfied cells (`cell_ok[k]`, the cell left of root `k`)
/// and points (`point_ok[k]`) as intervals.
fn assemble(roots: &[AlgNum], cell_ok: &[bool], point_ok: &[bool]) -> Vec<Interval> {
    // Elements in order: cell 0, root 0, cell 1, …, root n-1, cell n.
    let n = roots.len();
    let mut out = Vec::new();
    let mut start: Option<Bound> = None;
    for e in 0..=2 * n {
        let (ok, is_cell, k) = if e % 2 == 0 {
            (cell_ok[e / 2], true, e / 2)
        } else {
            (point_ok[e / 2], false, e / 2)
        };
        if ok && start.is_none() {
            start = Some(if is_cell {
                if k == 0 { Bound::NegInf } else { Bound::Open(roots[k - 1].clone()) }
            } else {
                Bound::Closed(roots[k].clone())
            });
        }
        if !ok {
            if let Some(lo) = start.take() {
                // The previous element ended the run.
                let hi = if is_cell {
                    // This cell fails, so the root before it was the last good one.
                    Bound::Closed(roots[k - 1].clone())
                } else {
                    Bound::Open(roots[k].clone())
                };
                out.push(Interval { lo, hi });
            }
        }
    }
    if let Some(lo) = start {
        out.push(Interval { lo, hi: Bound::PosInf });
    }
    out
}

/// Evaluates conditions exactly at a rational point of one symbol (for tests
/// and spot checks): `Ok(true)` when all hold; a vanishing denominator makes a
/// condition false.
///
/// # Errors
/// As [`RatFn::eval_q`](crate::RatFn::eval_q), except that a pole is `false`.
pub fn conditions_hold_at(
    conds: &[Condition],
    values: &HashMap<Symbol, Q>,
) -> Result<bool, SymError> {
    for c in conds {
        match c.expr.eval_q(values) {
            Ok(v) => {
                if !c.rel.holds(sign_of(&v)) {
                    return Ok(false);
                }
            }
            Err(SymError::PoleAtPoint { .. }) => return Ok(false),
            Err(e) => return Err(e),
        }
    }
    Ok(true)
}
