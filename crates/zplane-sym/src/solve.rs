//! The exact solution set of sign conditions in one symbol.
//!
//! Method (a one-dimensional cylindrical decomposition): the numerators and
//! denominators are cleared to integer polynomials and refined into pairwise
//! coprime square-free factors; the real roots of each factor are isolated
//! exactly (Descartes' rule of signs with bisection) and sorted; they cut the
//! line into open cells. Each factor changes sign exactly at its own roots,
//! so the sign of every condition on every cell is counted, not evaluated;
//! at each root a condition is decided by which of its factors vanish there
//! (a vanishing denominator makes it false; a vanishing numerator makes the
//! value zero; otherwise its sign is that of the neighbouring cells). Maximal
//! runs of satisfied cells and points are the intervals of the answer. No
//! floating point is involved.

use std::cmp::Ordering;
use std::collections::HashMap;
use std::fmt;

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};
use zplane_poly::{Poly, Q};

use crate::algnum::AlgNum;
use crate::condition::Condition;
use crate::error::SymError;
use crate::isolate::{
    IsoRoot, coprime_basis, isolate, may_have_rational_root, multiplicity, multiplicity_layers,
    rational_root_in, separate,
};
use crate::symbol::Symbol;

/// One end of an interval.
///
/// # Examples
/// ```
/// use zplane_sym::region::{AlgNum, Bound};
/// assert!(!Bound::Closed(AlgNum::Rational("0".parse().unwrap())).is_open());
/// assert!(Bound::NegInf.is_open() && Bound::NegInf.value().is_none());
/// ```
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
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::region::{AlgNum, Bound};
    /// let one = AlgNum::Rational("1".parse().unwrap());
    /// assert_eq!(Bound::Open(one.clone()).value(), Some(&one));
    /// assert_eq!(Bound::PosInf.value(), None);
    /// ```
    #[must_use]
    pub fn value(&self) -> Option<&AlgNum> {
        match self {
            Bound::Closed(a) | Bound::Open(a) => Some(a),
            _ => None,
        }
    }

    /// Whether the end point is excluded (true for infinite ends).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::region::{AlgNum, Bound};
    /// assert!(Bound::Open(AlgNum::Rational("1".parse().unwrap())).is_open());
    /// assert!(Bound::PosInf.is_open());
    /// ```
    #[must_use]
    pub fn is_open(&self) -> bool {
        !matches!(self, Bound::Closed(_))
    }
}

/// An interval of the real line with exact ends.
///
/// # Examples
/// ```
/// use zplane_sym::region::{AlgNum, Bound, Interval};
/// let r = |s: &str| AlgNum::Rational(s.parse().unwrap());
/// let i = Interval { lo: Bound::Closed(r("0")), hi: Bound::Open(r("1")) };
/// assert!(i.contains(&"0".parse().unwrap()) && !i.contains(&"1".parse().unwrap()));
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Interval {
    /// The lower end.
    pub lo: Bound,
    /// The upper end.
    pub hi: Bound,
}

impl Interval {
    /// Whether the rational `x` lies in the interval.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::region::{AlgNum, Bound, Interval};
    /// let i = Interval { lo: Bound::Open(AlgNum::Rational("0".parse().unwrap())), hi: Bound::PosInf };
    /// assert!(i.contains(&"1/2".parse().unwrap()));
    /// assert!(!i.contains(&"0".parse().unwrap()));
    /// ```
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
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{parse_ratfn, region::{solve_region, Condition, Rel}};
    /// let r = solve_region(&[Condition::new(parse_ratfn("K", &["K"]).unwrap(), Rel::Gt)]).unwrap();
    /// assert!(r.contains(&"1".parse().unwrap()) && !r.contains(&"-1".parse().unwrap()));
    /// ```
    #[must_use]
    pub fn contains(&self, x: &Q) -> bool {
        self.intervals.iter().any(|i| i.contains(x))
    }

    /// Whether the region is empty.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{parse_ratfn, region::{solve_region, Condition, Rel}};
    /// let c = Condition::new(parse_ratfn("K^2 + 1", &["K"]).unwrap(), Rel::Lt);
    /// assert!(solve_region(&[c]).unwrap().is_empty());
    /// ```
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.intervals.is_empty()
    }

    /// The region with the rational point `x` added: an interval with an
    /// open end at `x` is closed there, two intervals that meet at `x` are
    /// joined, and otherwise `{x}` is inserted in order.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{parse_ratfn, region::{solve_region, Condition, Rel}};
    /// // K (1 - K) > 0 and K != 1/2: 0 < K < 0.5 or 0.5 < K < 1.
    /// let k = |s: &str| parse_ratfn(s, &["K"]).unwrap();
    /// let conds = [Condition::new(k("K (1 - K)"), Rel::Gt), Condition::new(k("2K - 1"), Rel::Ne)];
    /// let r = solve_region(&conds).unwrap();
    /// assert_eq!(r.clone().with_point(&"1/2".parse().unwrap()).to_string(), "0 < K < 1");
    /// assert_eq!(r.clone().with_point(&"0".parse().unwrap()).to_string(), "0 <= K < 0.5 or 0.5 < K < 1");
    /// assert_eq!(r.with_point(&"2".parse().unwrap()).to_string(), "0 < K < 0.5 or 0.5 < K < 1 or K = 2");
    /// ```
    #[must_use]
    pub fn with_point(mut self, x: &Q) -> Region {
        if self.contains(x) {
            return self;
        }
        let at = |b: &Bound| b.value().is_some_and(|a| a.cmp_rational(x) == Ordering::Equal);
        let point = AlgNum::Rational(x.clone());
        // The intervals ending (open) at x and starting (open) at x.
        let left = self.intervals.iter().position(|i| at(&i.hi));
        let right = self.intervals.iter().position(|i| at(&i.lo));
        match (left, right) {
            (Some(l), Some(r)) => {
                let hi = self.intervals[r].hi.clone();
                self.intervals[l].hi = hi;
                self.intervals.remove(r);
            }
            (Some(l), None) => self.intervals[l].hi = Bound::Closed(point),
            (None, Some(r)) => self.intervals[r].lo = Bound::Closed(point),
            (None, None) => {
                // Before the first interval that lies above x.
                let above = |i: &Interval| match &i.lo {
                    Bound::NegInf => false,
                    Bound::PosInf => true,
                    Bound::Closed(a) | Bound::Open(a) => a.cmp_rational(x) == Ordering::Greater,
                };
                let k = self.intervals.iter().position(above).unwrap_or(self.intervals.len());
                let p = Interval { lo: Bound::Closed(point.clone()), hi: Bound::Closed(point) };
                self.intervals.insert(k, p);
            }
        }
        self
    }

    /// Whether the region is the whole real line.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{parse_ratfn, region::{solve_region, Condition, Rel}};
    /// let c = Condition::new(parse_ratfn("K^2 + 1", &["K"]).unwrap(), Rel::Gt);
    /// assert!(solve_region(&[c]).unwrap().is_everything());
    /// ```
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
    // Known constants (exp(-1)) are numbers, not the region's symbol.
    let mut syms: Vec<Symbol> = conds
        .iter()
        .flat_map(|c| c.expr.symbols())
        .filter(|s| !crate::real::is_constant(&crate::RatFn::var(*s)))
        .collect();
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

/// A condition `num/den rel 0` on integer polynomials in the symbol, with
/// its real roots as multiplicities of the coprime basis elements.
struct Prepared {
    rel: crate::condition::Rel,
    /// The sign of `num/den` for large values of the symbol.
    sign_at_inf: i32,
    /// `(basis index, multiplicity in num, multiplicity in den)`.
    factors: Vec<(usize, usize, usize)>,
}

fn sign_of(x: &Q) -> Ordering {
    x.cmp(&Q::zero())
}

/// Integer coefficients with the same sign everywhere (times the positive
/// lcm of the denominators).
fn to_integer(p: &Poly<Q>) -> Vec<BigInt> {
    let mut l = BigInt::one();
    for c in p.coeffs() {
        l = l.lcm(c.denom());
    }
    p.coeffs().iter().map(|c| c.numer() * (&l / c.denom())).collect()
}

fn lead_sign(p: &[BigInt]) -> i32 {
    p.last().map_or(0, |c| if c.is_negative() { -1 } else { 1 })
}

/// A real root of a basis element during the solve.
struct BasisRoot {
    basis: usize,
    root: IsoRoot,
}

/// Solves conditions in the given symbol (conditions that do not involve it
/// are constants, decided at once).
///
/// # Method
/// The numerators and denominators are cleared to integer polynomials, their
/// square-free parts refined into a coprime basis, and each basis element's
/// real roots isolated on its own (Descartes' rule with bisection, integer
/// arithmetic only). Roots of different elements are never equal, so sorting
/// them only refines intervals until they separate. A square-free factor
/// changes sign exactly at its roots, so the sign of every condition on every
/// cell follows from its leading sign and the number of its roots (with
/// multiplicity) to the right: nothing is evaluated at sample points. At a
/// root, a condition is false when its denominator vanishes there, zero when
/// its numerator does, and otherwise has the sign of the neighbouring cells.
///
/// Coefficients that contain known constants (`exp(-1)`, `exp(-0.1)`,
/// `sin(1/2)`) are solved over the field they generate: see the
/// `constregion` module; the ends are then roots over those constants
/// ([`AlgNum::Const`]), printed as rational functions of them where they are
/// (`K < (exp(-1) - 1) / (2 exp(-1) - 1) ≈ 2.392211`).
///
/// # Errors
/// [`SymError::NotUnivariate`] when a condition involves another symbol or an
/// atom that is not a known constant, or constants whose relations the exact
/// zero tests cannot see (square roots, logarithms, two trigonometric
/// constants).
///
/// # Examples
/// ```
/// use zplane_sym::{parse_ratfn, region::{solve_region_in, Condition, Rel}, Symbol};
/// let c = Condition::new(parse_ratfn("K - 1", &["K"]).unwrap(), Rel::Ge);
/// let r = solve_region_in(&[c], Some(Symbol::new("K"))).unwrap();
/// assert_eq!(r.to_string(), "K >= 1");
/// ```
pub fn solve_region_in(conds: &[Condition], symbol: Option<Symbol>) -> Result<Region, SymError> {
    if crate::constregion::applies(conds, symbol) {
        return crate::constregion::solve(conds, symbol);
    }
    let var = symbol.unwrap_or_else(|| Symbol::new("x"));
    let mut polys: Vec<(crate::condition::Rel, Vec<BigInt>, Vec<BigInt>)> = Vec::new();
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
        polys.push((c.rel, to_integer(&num), to_integer(&den)));
    }
    let everything = Interval { lo: Bound::NegInf, hi: Bound::PosInf };
    if polys.is_empty() {
        return Ok(Region { symbol, intervals: vec![everything] });
    }
    let basis = coprime_basis(
        polys.iter().flat_map(|(_, n, d)| [n, d]).flat_map(|p| multiplicity_layers(p)),
    );
    let prepared: Vec<Prepared> = polys
        .iter()
        .map(|(rel, num, den)| Prepared {
            rel: *rel,
            sign_at_inf: lead_sign(num) * lead_sign(den),
            factors: basis
                .iter()
                .enumerate()
                .filter_map(|(i, b)| {
                    let (mn, md) = (multiplicity(num, b), multiplicity(den, b));
                    (mn + md > 0).then_some((i, mn, md))
                })
                .collect(),
        })
        .collect();
    let (roots, numbers) = sorted_roots(&basis);
    // Parity of the roots of each basis element right of the current cell,
    // walking from the right (cell k is left of root k).
    let n = roots.len();
    let mut right_odd = vec![false; basis.len()];
    let mut cell_sign = vec![vec![0i32; prepared.len()]; n + 1];
    for k in (0..=n).rev() {
        if k < n {
            right_odd[roots[k].basis] ^= true;
        }
        for (i, p) in prepared.iter().enumerate() {
            let flips = p.factors.iter().filter(|(b, mn, md)| right_odd[*b] && (mn + md) % 2 == 1);
            cell_sign[k][i] = if flips.count() % 2 == 1 { -p.sign_at_inf } else { p.sign_at_inf };
        }
    }
    let holds = |p: &Prepared, s: i32| p.rel.holds(s.cmp(&0));
    let cell_ok: Vec<bool> = cell_sign
        .iter()
        .map(|signs| prepared.iter().zip(signs).all(|(p, &s)| holds(p, s)))
        .collect();
    let point_ok: Vec<bool> = roots
        .iter()
        .enumerate()
        .map(|(k, r)| {
            prepared.iter().zip(&cell_sign[k]).all(|(p, &s)| {
                match p.factors.iter().find(|(b, _, _)| *b == r.basis) {
                    Some((_, _, md)) if *md > 0 => false,
                    Some(_) => p.rel.allows_zero(),
                    None => holds(p, s),
                }
            })
        })
        .collect();
    Ok(Region { symbol, intervals: assemble(&numbers, &cell_ok, &point_ok) })
}

/// The real roots of all basis elements, ascending, with their algebraic
/// numbers (rational roots recognised exactly).
fn sorted_roots(basis: &[Vec<BigInt>]) -> (Vec<BasisRoot>, Vec<AlgNum>) {
    let mut all: Vec<BasisRoot> = Vec::new();
    // Per element: the defining polynomial of its irrational roots (the
    // element with its rational roots divided out).
    let mut defining: Vec<Poly<Q>> = Vec::new();
    for (i, b) in basis.iter().enumerate() {
        let mut roots = if b.len() == 2 {
            vec![IsoRoot::Exact(Q::new(-b[0].clone(), b[1].clone()))]
        } else {
            isolate(b)
        };
        let mut rest = b.clone();
        if b.len() > 2 && may_have_rational_root(b) {
            for r in &mut roots {
                if let IsoRoot::Between(lo, hi) = r {
                    if let Some(x) = rational_root_in(b, lo, hi) {
                        *r = IsoRoot::Exact(x);
                    }
                }
            }
        }
        for r in &roots {
            if let IsoRoot::Exact(x) = r {
                let lin = [-x.numer().clone(), x.denom().clone()];
                rest = crate::dense::div_exact_z(&rest, &lin).unwrap_or(rest);
            }
        }
        defining
            .push(Poly::from_ascending(rest.into_iter().map(Q::from_integer).collect::<Vec<_>>()));
        all.extend(roots.into_iter().map(|root| BasisRoot { basis: i, root }));
    }
    // Insertion sort: every final neighbour pair is compared directly, so
    // neighbouring intervals end up disjoint.
    let mut sorted: Vec<BasisRoot> = Vec::with_capacity(all.len());
    for mut r in all {
        let mut pos = sorted.len();
        while pos > 0 {
            let prev = &mut sorted[pos - 1];
            let ord = separate(&basis[prev.basis], &mut prev.root, &basis[r.basis], &mut r.root);
            if ord == Ordering::Less {
                break;
            }
            pos -= 1;
        }
        sorted.insert(pos, r);
    }
    // Each defining polynomial is factored once, for all its roots.
    let factored: Vec<Vec<Poly<Q>>> =
        defining.iter().map(|p| p.factor().factors.into_iter().map(|(f, _)| f).collect()).collect();
    let numbers = sorted
        .iter()
        .map(|r| match &r.root {
            IsoRoot::Exact(x) => AlgNum::Rational(x.clone()),
            IsoRoot::Between(lo, hi) => {
                AlgNum::root_among(&factored[r.basis], &defining[r.basis], lo.clone(), hi.clone())
            }
        })
        .collect();
    (sorted, numbers)
}

/// Maximal runs of satisfied cells (`cell_ok[k]`, the cell left of root `k`)
/// and points (`point_ok[k]`) as intervals.
pub(crate) fn assemble(roots: &[AlgNum], cell_ok: &[bool], point_ok: &[bool]) -> Vec<Interval> {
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
///
/// # Examples
/// ```
/// use std::collections::HashMap;
/// use zplane_sym::{parse_ratfn, region::{conditions_hold_at, Condition, Rel}, Symbol};
/// let c = [Condition::new(parse_ratfn("K (1 - K)", &["K"]).unwrap(), Rel::Gt)];
/// let at = |s: &str| HashMap::from([(Symbol::new("K"), s.parse().unwrap())]);
/// assert!(conditions_hold_at(&c, &at("1/2")).unwrap());
/// assert!(!conditions_hold_at(&c, &at("2")).unwrap());
/// ```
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
