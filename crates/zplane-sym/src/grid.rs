//! A grid sampler for conditions in two symbols, for plotting a stability
//! region.
//!
//! Each grid point is a rational point `(x_i, y_j)` with evenly spaced exact
//! coordinates. Conditions without atoms are decided exactly there (each row
//! substitutes `y_j` once and evaluates the resulting polynomials in `x` by
//! Horner's rule). Conditions with atoms (`exp(-a T)`) are evaluated in `f64`
//! and the grid says so ([`Grid::exact`] is false); a point where a
//! denominator vanishes (exactly, or to a non-finite value) is outside.

use std::cmp::Ordering;
use std::collections::HashMap;

use num_bigint::BigInt;
use num_traits::Zero;
use zplane_poly::Q;
use zplane_poly::coeff::q_to_f64;

use crate::condition::Condition;
use crate::error::SymError;
use crate::ratfn::RatFn;
use crate::symbol::Symbol;

/// What to sample: two symbols with ranges and counts, and fixed values for
/// any other symbols.
///
/// # Examples
/// ```
/// use std::collections::HashMap;
/// use zplane_sym::{parse_ratfn, Symbol, region::{sample_grid, Condition, GridSpec, Rel}};
/// let q = |n: i64| zplane_poly::Q::from_integer(n.into());
/// let spec = GridSpec {
///     x: Symbol::new("K"), x_range: (q(-1), q(1)), nx: 3,
///     y: Symbol::new("T"), y_range: (q(0), q(1)), ny: 2,
///     fixed: HashMap::new(),
/// };
/// let g = sample_grid(&[Condition::new(parse_ratfn("K", &["K"]).unwrap(), Rel::Gt)], &spec).unwrap();
/// assert_eq!(g.inside, vec![vec![false, false, true]; 2]);
/// ```
#[derive(Debug, Clone)]
pub struct GridSpec {
    /// The horizontal symbol.
    pub x: Symbol,
    /// Its range, ends included.
    pub x_range: (Q, Q),
    /// Number of points across (at least 2).
    pub nx: usize,
    /// The vertical symbol.
    pub y: Symbol,
    /// Its range, ends included.
    pub y_range: (Q, Q),
    /// Number of points down (at least 2).
    pub ny: usize,
    /// Values of the other symbols.
    pub fixed: HashMap<Symbol, Q>,
}

/// The sampled region.
///
/// # Examples
/// ```
/// use std::collections::HashMap;
/// use zplane_sym::{parse_ratfn, Symbol, region::{sample_grid, Condition, GridSpec, Rel}};
/// let q = |n: i64| zplane_poly::Q::from_integer(n.into());
/// let spec = GridSpec {
///     x: Symbol::new("K"), x_range: (q(-1), q(1)), nx: 3,
///     y: Symbol::new("T"), y_range: (q(0), q(1)), ny: 2,
///     fixed: HashMap::new(),
/// };
/// let g = sample_grid(&[Condition::new(parse_ratfn("K", &["K"]).unwrap(), Rel::Gt)], &spec).unwrap();
/// assert_eq!((g.xs, g.ys), (vec![-1.0, 0.0, 1.0], vec![0.0, 1.0]));
/// assert!(g.exact);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// The `x` coordinates (decimal approximations of the exact points).
    pub xs: Vec<f64>,
    /// The `y` coordinates.
    pub ys: Vec<f64>,
    /// `inside[j][i]`: whether every condition holds at `(xs[i], ys[j])`.
    pub inside: Vec<Vec<bool>>,
    /// Whether every point was decided exactly (false when atoms forced `f64`).
    pub exact: bool,
}

fn points(r: &(Q, Q), n: usize) -> Vec<Q> {
    let n = n.max(2);
    let step = (&r.1 - &r.0) / Q::from_integer(BigInt::from(n - 1));
    (0..n).map(|i| &r.0 + &step * Q::from_integer(BigInt::from(i))).collect()
}

/// Classifies the points of a grid.
///
/// # Errors
/// [`SymError::MissingValue`] when a condition involves a symbol other than
/// `x`, `y` and the fixed ones.
///
/// # Examples
/// ```
/// use std::collections::HashMap;
/// use zplane_sym::{parse_ratfn, Symbol, region::{sample_grid, Condition, GridSpec, Rel}};
/// // K > 0 and 2 - K T > 0 on 0 <= K, T <= 2.
/// let f = |s: &str| parse_ratfn(s, &["K", "T"]).unwrap();
/// let q = |n: i64| zplane_poly::Q::from_integer(n.into());
/// let conds = [Condition::new(f("K"), Rel::Gt), Condition::new(f("2 - K T"), Rel::Gt)];
/// let spec = GridSpec {
///     x: Symbol::new("K"), x_range: (q(0), q(2)), nx: 3,
///     y: Symbol::new("T"), y_range: (q(0), q(2)), ny: 3,
///     fixed: HashMap::new(),
/// };
/// let g = sample_grid(&conds, &spec).unwrap();
/// assert_eq!(g.inside, vec![vec![false, true, true], vec![false, true, false], vec![false, false, false]]);
/// assert!(g.exact);
/// ```
pub fn sample_grid(conds: &[Condition], spec: &GridSpec) -> Result<Grid, SymError> {
    let xs = points(&spec.x_range, spec.nx);
    let ys = points(&spec.y_range, spec.ny);
    let has_atoms = conds.iter().any(|c| c.expr.symbols().iter().any(|s| s.is_atom()));
    for c in conds {
        for s in c.expr.free_symbols() {
            if s != spec.x && s != spec.y && !spec.fixed.contains_key(&s) {
                return Err(SymError::MissingValue { name: s.to_string() });
            }
        }
    }
    let mut inside = vec![vec![true; xs.len()]; ys.len()];
    if has_atoms {
        let base: HashMap<Symbol, f64> =
            spec.fixed.iter().map(|(k, v)| (*k, q_to_f64(v))).collect();
        for (j, y) in ys.iter().enumerate() {
            for (i, x) in xs.iter().enumerate() {
                let mut vals = base.clone();
                vals.insert(spec.x, q_to_f64(x));
                vals.insert(spec.y, q_to_f64(y));
                inside[j][i] = conds.iter().all(|c| match c.expr.eval_f64(&vals) {
                    Ok(v) if v.is_finite() => {
                        c.rel.holds(v.partial_cmp(&0.0).unwrap_or(Ordering::Equal))
                    }
                    _ => false,
                });
            }
        }
    } else {
        for (j, y) in ys.iter().enumerate() {
            // Substitute y and the fixed symbols once per row; what is left is
            // a function of x alone.
            let rows: Vec<Option<(zplane_poly::Poly<Q>, zplane_poly::Poly<Q>)>> = conds
                .iter()
                .map(|c| {
                    let by = |s: Symbol| {
                        if s == spec.y {
                            Some(RatFn::constant(y.clone()))
                        } else {
                            spec.fixed.get(&s).map(|v| RatFn::constant(v.clone()))
                        }
                    };
                    // A denominator vanishing on the whole row: outside everywhere.
                    c.expr.subst_with(&by).ok().and_then(|r| r.to_univariate_in(spec.x))
                })
                .collect();
            for (i, x) in xs.iter().enumerate() {
                inside[j][i] = conds.iter().zip(&rows).all(|(c, row)| {
                    let Some((n, d)) = row else { return false };
                    let dv = d.eval(x);
                    if dv.is_zero() {
                        return false;
                    }
                    c.rel.holds((n.eval(x) / dv).cmp(&Q::zero()))
                });
            }
        }
    }
    Ok(Grid {
        xs: xs.iter().map(q_to_f64).collect(),
        ys: ys.iter().map(q_to_f64).collect(),
        inside,
        exact: !has_atoms,
    })
}
