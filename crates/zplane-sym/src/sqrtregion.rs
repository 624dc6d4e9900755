//! Regions in one symbol over coefficients with one square root
//! (`z^2 + (K - 1.4)z + sqrt(2)/4`): exact, with algebraic ends.
//!
//! # Method
//! After [`canonical_all`](crate::real::canonical_all) the square root is
//! `s = sqrt(d)`, `d > 1` a square-free integer, and every numerator and
//! denominator is `p(K, s) = A(K) + s B(K)` with `A, B` over `Q` (powers of
//! `s` reduced by `s^2 = d`). Every real root of `p` in `K` is a root of its
//! norm `N = A^2 - d B^2` (the product of `p` and its conjugate
//! `A - s B`), a polynomial over `Q`: the real roots of all the norms are
//! exact real algebraic numbers ([`AlgNum`]) that cut the line into cells on
//! which no condition changes sign. A condition's sign on a cell is its
//! certified sign at a rational point of the cell (a constant of `Q(s)`,
//! decided by [`real::sign`]). At a cut point `α`, `p(α) = 0` exactly when
//! `A(α) = B(α) = 0`, or `N(α) = 0` with `A(α)` and `B(α)` of opposite signs
//! (then `s = -A(α)/B(α)`, since `s > 0`); the values `A(α)`, `B(α)`, `N(α)`
//! are exact ([`AlgNum::map_rational`]). So the region is exact and its ends
//! print in closed form where quadratic (`(7 - sqrt(2))/5`).

use std::cmp::Ordering;

use num_traits::Zero;
use zplane_poly::{Poly, Q};

use crate::algnum::AlgNum;
use crate::condition::Condition;
use crate::error::SymError;
use crate::mpoly::MPoly;
use crate::ratfn::RatFn;
use crate::real;
use crate::solve::{Bound, Interval, Region};
use crate::symbol::{AtomFn, Symbol};

/// `p(K, s) = A(K) + s B(K)`, reduced by `s^2 = d`.
struct Split {
    a: Poly<Q>,
    b: Poly<Q>,
}

impl Split {
    fn new(p: &MPoly, k: Symbol, s: Symbol, d: &Q) -> Result<Split, SymError> {
        let (mut a, mut b) = (Poly::<Q>::zero(), Poly::<Q>::zero());
        let mut power = Q::from_integer(1.into());
        for (i, c) in p.coeffs_in(s).into_iter().enumerate() {
            if i >= 2 && i % 2 == 0 {
                power *= d;
            }
            if c.is_zero() {
                continue;
            }
            let c = c.to_univariate(k).ok_or_else(|| SymError::UnsupportedConstants {
                atoms: c.symbols().iter().map(ToString::to_string).collect(),
            })?;
            if i % 2 == 0 {
                a = &a + &c.scale(&power);
            } else {
                b = &b + &c.scale(&power);
            }
        }
        Ok(Split { a, b })
    }

    /// `A^2 - d B^2`.
    fn norm(&self, d: &Q) -> Poly<Q> {
        &(&self.a * &self.a) - &(&self.b * &self.b).scale(d)
    }

    /// Whether `A(α) + sqrt(d) B(α) = 0`, exactly.
    fn vanishes_at(&self, alpha: &AlgNum, d: &Q) -> Result<bool, SymError> {
        let one = Poly::one();
        let value = |p: &Poly<Q>| -> Result<Ordering, SymError> {
            let v = alpha.map_rational(p, &one).ok_or_else(|| SymError::UndecidedSign {
                expr: format!(
                    "{} at an end of degree above 64",
                    p.clone().with_var(zplane_poly::Var::X)
                ),
                bits: 0,
            })?;
            Ok(v.cmp_rational(&Q::zero()))
        };
        let (sa, sb) = (value(&self.a)?, value(&self.b)?);
        if sa == Ordering::Equal || sb == Ordering::Equal {
            return Ok(sa == sb);
        }
        Ok(sa != sb && value(&self.norm(d))? == Ordering::Equal)
    }
}

/// The one square-root atom `sqrt(d)` among `atoms` with its radicand, when
/// that is all there is.
pub(crate) fn single_sqrt(atoms: &[Symbol]) -> Option<(Symbol, Q)> {
    let [s] = atoms else { return None };
    let a = s.atom_def()?;
    let d = a.arg.as_constant()?;
    (a.func == AtomFn::Sqrt && d.is_integer() && d > Q::from_integer(1.into())).then_some((*s, d))
}

/// Solves the sign conditions `conds` (their expressions canonical: `exprs`)
/// in `k` over the one square root `s = sqrt(d)` (see the module docs).
pub(crate) fn solve(
    conds: &[Condition],
    exprs: &[RatFn],
    symbol: Option<Symbol>,
    k: Symbol,
    (s, d): (Symbol, Q),
) -> Result<Region, SymError> {
    let mut live: Vec<(usize, Split, Split)> = Vec::new();
    for (i, e) in exprs.iter().enumerate() {
        if e.depends_on(k) {
            live.push((i, Split::new(e.num(), k, s, &d)?, Split::new(e.den(), k, s, &d)?));
        }
    }
    if live.is_empty() {
        return Ok(Region {
            symbol,
            intervals: vec![Interval { lo: Bound::NegInf, hi: Bound::PosInf }],
        });
    }
    let mut points: Vec<AlgNum> = Vec::new();
    for (_, n, m) in &live {
        for p in [n.norm(&d), m.norm(&d)] {
            if p.degree().unwrap_or(0) == 0 {
                continue;
            }
            for a in AlgNum::real_roots(&p) {
                if !points.contains(&a) {
                    points.push(a);
                }
            }
        }
    }
    points.sort_by(AlgNum::cmp_exact);
    let n = points.len();
    let one = Q::from_integer(1.into());
    let below = |a: &AlgNum| match a {
        AlgNum::Rational(q) => q - &one,
        AlgNum::Root { lo, .. } => lo - &one,
        AlgNum::Const(c) => c.interval().0 - &one,
    };
    let mut samples = Vec::with_capacity(n + 1);
    for c in 0..=n {
        samples.push(if n == 0 {
            Q::zero()
        } else if c == 0 {
            below(&points[0])
        } else if c == n {
            points[n - 1].rational_above()
        } else {
            points[c - 1].rational_between(&points[c]).ok_or_else(|| SymError::UndecidedSign {
                expr: "a rational between two region ends".into(),
                bits: 0,
            })?
        });
    }
    let mut cell_sign: Vec<Vec<Ordering>> = Vec::with_capacity(n + 1);
    for x in &samples {
        let mut row = Vec::with_capacity(live.len());
        for (i, _, _) in &live {
            row.push(real::sign(&exprs[*i].subst_q(k, x)?)?);
        }
        cell_sign.push(row);
    }
    let cell_ok: Vec<bool> = cell_sign
        .iter()
        .map(|row| live.iter().zip(row).all(|((i, _, _), s)| conds[*i].rel.holds(*s)))
        .collect();
    let mut point_ok = Vec::with_capacity(n);
    for (r, alpha) in points.iter().enumerate() {
        let mut ok = true;
        for (col, (i, num, den)) in live.iter().enumerate() {
            let holds = if den.vanishes_at(alpha, &d)? {
                false
            } else if num.vanishes_at(alpha, &d)? {
                conds[*i].rel.allows_zero()
            } else {
                // Continuous and non-zero at α: the sign of the cell before it.
                conds[*i].rel.holds(cell_sign[r][col])
            };
            ok &= holds;
        }
        point_ok.push(ok);
    }
    Ok(Region { symbol, intervals: crate::solve::assemble(&points, &cell_ok, &point_ok) })
}

#[cfg(test)]
mod tests {
    use crate::parse_ratfn;
    use crate::region::{Condition, Rel, solve_region};

    fn k(s: &str) -> crate::RatFn {
        parse_ratfn(s, &["K"]).unwrap()
    }

    #[test]
    fn linear_ends_over_sqrt_2() {
        // K - sqrt(2) > 0 and 3 - K sqrt(2) > 0: sqrt(2) < K < 3/sqrt(2) = 3 sqrt(2)/2
        // (worked by hand).
        let r = solve_region(&[
            Condition::new(k("K - sqrt(2)"), Rel::Gt),
            Condition::new(k("3 - K sqrt(2)"), Rel::Gt),
        ])
        .unwrap();
        assert_eq!(r.to_string(), "sqrt(2) < K < 3 sqrt(2)/2");
        // Closed at sqrt(2) with >=; the point sqrt(2) is a root of the norm
        // K^2 - 2 of both, but K + sqrt(2) does not vanish there.
        let r = solve_region(&[
            Condition::new(k("K - sqrt(2)"), Rel::Ge),
            Condition::new(k("K + sqrt(2)"), Rel::Gt),
            Condition::new(k("2 - K"), Rel::Gt),
        ])
        .unwrap();
        assert_eq!(r.to_string(), "sqrt(2) <= K < 2");
    }

    #[test]
    fn quadratic_in_k_over_sqrt_8() {
        // K^2 - sqrt(8) K + 1 < 0 (sqrt(8) = 2 sqrt(2)): the roots sqrt(2) ± 1.
        let r = solve_region(&[Condition::new(k("K^2 - sqrt(8) K + 1"), Rel::Lt)]).unwrap();
        assert_eq!(r.to_string(), "-1 + sqrt(2) < K < 1 + sqrt(2)");
        // A denominator vanishing at an end: 1/(K - sqrt(3)) > 0 is K > sqrt(3), open.
        let r = solve_region(&[Condition::new(k("1/(K - sqrt(3))"), Rel::Ge)]).unwrap();
        assert_eq!(r.to_string(), "K > sqrt(3)");
    }
}
