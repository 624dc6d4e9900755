//! Regions in one symbol over coefficients with square roots
//! (`z^2 + (K - 1.4)z + sqrt(2)/4`, `K - sqrt(2) - sqrt(3)`): exact, with
//! algebraic ends.
//!
//! # Method
//! After [`canonical_all`](crate::real::canonical_all) the square roots are
//! `s_i = sqrt(d_i)`, `d_i > 1` square-free integers, here required
//! pairwise coprime, so that `Q(s_1, …, s_m)` has degree `2^m` and the sign
//! changes `s_i -> -s_i` are its automorphisms (the normal form, powers of
//! `s_i` reduced by `s_i^2 = d_i`, is then faithful). Every numerator and
//! denominator `p(K, s)` has the norm `N(p)`, the product of its `2^m`
//! conjugates, computed one root at a time (`p = A + s_i B` gives
//! `A^2 - d_i B^2`): a polynomial over `Q` of which every real root of `p`
//! in `K` is a root. The real roots of all the norms are exact real
//! algebraic numbers ([`AlgNum`]) that cut the line into cells on which no
//! condition changes sign; a condition's sign on a cell is its certified
//! sign at a rational point of the cell (a constant of `Q(s)`, decided by
//! [`real::sign`]).
//!
//! At a cut point `α`, whether `p(α) = 0` is decided exactly, one root at a
//! time: with `p = A + s B` (`s = sqrt(d) > 0`), `p(α) = 0` exactly when
//! `A(α) = B(α) = 0`, or both are non-zero, of opposite signs, and
//! `A(α)^2 - d B(α)^2 = 0` — each a question about fewer roots, down to a
//! polynomial over `Q`, which vanishes at `α` exactly when `α`'s minimal
//! polynomial divides it. The sign of a value known to be non-zero is
//! certified by interval evaluation (Horner's rule over enclosures of the
//! coefficients and an isolating interval of `α`, both refined until the
//! result excludes zero). So the region is exact, and its ends print in
//! closed form where quadratic (`(7 - sqrt(2))/5`).

use std::cmp::Ordering;

use num_bigint::BigInt;
use num_traits::{Signed, Zero};
use zplane_poly::{Poly, Q};

use crate::algnum::AlgNum;
use crate::condition::Condition;
use crate::constregion::{CutPoints, decide_cells, whole_line};
use crate::error::SymError;
use crate::mpoly::MPoly;
use crate::ratfn::RatFn;
use crate::real;
use crate::solve::Region;
use crate::symbol::{AtomFn, Symbol};

/// The most precision (bits) and bisections of an end spent certifying the
/// sign of a non-zero value at a region end.
const MAX_PRECISION: u32 = 1 << 12;

/// The square roots `sqrt(d)` of the region, with their radicands.
type Roots = [(Symbol, Q)];

/// `p = A + s B` for the root `s = sqrt(d)`, powers of `s` reduced by
/// `s^2 = d`.
fn split(p: &MPoly, s: Symbol, d: &Q) -> (MPoly, MPoly) {
    let (mut a, mut b) = (MPoly::zero(), MPoly::zero());
    let mut power = Q::from_integer(1.into());
    for (i, c) in p.coeffs_in(s).into_iter().enumerate() {
        if i >= 2 && i % 2 == 0 {
            power *= d;
        }
        if c.is_zero() {
            continue;
        }
        if i % 2 == 0 {
            a = &a + &c.scale(&power);
        } else {
            b = &b + &c.scale(&power);
        }
    }
    (a, b)
}

/// `p` with every power of every root reduced (`s^2 = d`).
fn reduce(p: &MPoly, roots: &Roots) -> MPoly {
    let mut p = p.clone();
    for (s, d) in roots {
        if p.degree_in(*s).unwrap_or(0) >= 2 {
            let (a, b) = split(&p, *s, d);
            p = &a + &(&b * &MPoly::var(*s));
        }
    }
    p
}

/// `A^2 - d B^2` for `p = A + s B`, reduced.
fn conjugate_product(a: &MPoly, b: &MPoly, d: &Q, roots: &Roots) -> MPoly {
    reduce(&(&(a * a) - &(b * b).scale(d)), roots)
}

/// The norm of `p` over all the roots: a polynomial over `Q` in `k`.
fn norm(p: &MPoly, k: Symbol, roots: &Roots) -> Result<Poly<Q>, SymError> {
    let mut p = reduce(p, roots);
    for (s, d) in roots {
        if p.degree_in(*s).unwrap_or(0) > 0 {
            let (a, b) = split(&p, *s, d);
            p = conjugate_product(&a, &b, d, roots);
        }
    }
    p.to_univariate(k).ok_or_else(|| SymError::UnsupportedConstants {
        atoms: p.symbols().iter().filter(|x| **x != k).map(ToString::to_string).collect(),
    })
}

/// An enclosure of the constant `c` (an expression in the roots) at `prec`
/// bits.
fn enclose(c: &MPoly, prec: u32) -> Result<Option<(Q, Q)>, SymError> {
    if let Some(v) = c.as_constant() {
        return Ok(Some((v.clone(), v)));
    }
    Ok(real::enclose(&RatFn::from_poly(c.clone()), prec)?.map(|i| (i.lo, i.hi)))
}

fn mul_iv((a, b): &(Q, Q), (c, d): &(Q, Q)) -> (Q, Q) {
    let p = [a * c, a * d, b * c, b * d];
    let lo = p.iter().min().cloned().unwrap_or_default();
    let hi = p.iter().max().cloned().unwrap_or_default();
    (lo, hi)
}

/// The sign of `p(α)`, a value known to be non-zero: interval evaluation,
/// refined until it excludes zero.
fn sign_nonzero(p: &MPoly, k: Symbol, alpha: &AlgNum) -> Result<Ordering, SymError> {
    let coeffs = p.coeffs_in(k);
    let (mut lo, mut hi, poly) = match alpha {
        AlgNum::Rational(q) => (q.clone(), q.clone(), None),
        AlgNum::Root { poly, lo, hi } => (
            lo.clone(),
            hi.clone(),
            Some(poly.coeffs().iter().map(Q::to_integer).collect::<Vec<BigInt>>()),
        ),
        AlgNum::Const(_) => {
            return Err(SymError::UnsupportedConstants { atoms: vec![alpha.to_string()] });
        }
    };
    let mut prec = 64;
    while prec <= MAX_PRECISION {
        let mut acc: Option<(Q, Q)> = Some((Q::zero(), Q::zero()));
        for c in coeffs.iter().rev() {
            let (Some(a), Some(e)) = (acc.take(), enclose(c, prec)?) else { break };
            let (m0, m1) = mul_iv(&a, &(lo.clone(), hi.clone()));
            acc = Some((m0 + e.0, m1 + e.1));
        }
        if let Some((l, h)) = acc {
            if l > Q::zero() {
                return Ok(Ordering::Greater);
            }
            if h < Q::zero() {
                return Ok(Ordering::Less);
            }
        }
        if let Some(z) = &poly {
            for _ in 0..16 {
                let _ = crate::isolate::bisect(z, &mut lo, &mut hi);
            }
        }
        prec *= 2;
    }
    Err(SymError::UndecidedSign { expr: format!("{p} at a region end"), bits: MAX_PRECISION })
}

/// Whether `p(α, s) = 0`, exactly (see the module docs).
fn vanishes(p: &MPoly, k: Symbol, alpha: &AlgNum, roots: &Roots) -> Result<bool, SymError> {
    let p = reduce(p, roots);
    if p.is_zero() {
        return Ok(true);
    }
    let Some((s, d)) = roots.iter().find(|(s, _)| p.degree_in(*s).unwrap_or(0) > 0) else {
        let q = p.to_univariate(k).ok_or_else(|| SymError::UnsupportedConstants {
            atoms: p.symbols().iter().filter(|x| **x != k).map(ToString::to_string).collect(),
        })?;
        return Ok(match alpha {
            AlgNum::Rational(x) => q.eval(x).is_zero(),
            AlgNum::Root { poly, .. } => q.div_rem(poly).is_ok_and(|(_, r)| r.is_zero()),
            AlgNum::Const(_) => false,
        });
    };
    let (a, b) = split(&p, *s, d);
    let (za, zb) = (vanishes(&a, k, alpha, roots)?, vanishes(&b, k, alpha, roots)?);
    if za || zb {
        return Ok(za && zb);
    }
    if sign_nonzero(&a, k, alpha)? == sign_nonzero(&b, k, alpha)? {
        return Ok(false);
    }
    vanishes(&conjugate_product(&a, &b, d, roots), k, alpha, roots)
}

/// The square-root atoms `sqrt(d)` among `atoms` with their radicands, when
/// that is all there is and the radicands are pairwise coprime integers
/// above 1 (after [`canonical_all`](crate::real::canonical_all) they are
/// square-free).
pub(crate) fn square_roots(atoms: &[Symbol]) -> Option<Vec<(Symbol, Q)>> {
    let mut out: Vec<(Symbol, Q)> = Vec::new();
    for s in atoms {
        let a = s.atom_def()?;
        let d = a.arg.as_constant()?;
        if a.func != AtomFn::Sqrt || !d.is_integer() || d <= Q::from_integer(1.into()) {
            return None;
        }
        out.push((*s, d));
    }
    let coprime = out.iter().enumerate().all(|(i, (_, a))| {
        out[..i].iter().all(|(_, b)| {
            num_integer::Integer::gcd(&a.to_integer(), &b.to_integer()).abs() == BigInt::from(1)
        })
    });
    (!out.is_empty() && coprime).then_some(out)
}

/// Solves the sign conditions `conds` (their expressions canonical: `exprs`)
/// in `k` over the square roots `roots` (see the module docs).
pub(crate) fn solve(
    conds: &[Condition],
    exprs: &[RatFn],
    symbol: Option<Symbol>,
    k: Symbol,
    roots: &Roots,
) -> Result<Region, SymError> {
    let live: Vec<usize> = (0..exprs.len()).filter(|i| exprs[*i].depends_on(k)).collect();
    if live.is_empty() {
        return Ok(whole_line(symbol));
    }
    let mut points: Vec<AlgNum> = Vec::new();
    for i in &live {
        for p in [exprs[*i].num(), exprs[*i].den()] {
            let n = norm(p, k, roots)?;
            if n.degree().unwrap_or(0) == 0 {
                continue;
            }
            for a in AlgNum::real_roots(&n) {
                if !points.contains(&a) {
                    points.push(a);
                }
            }
        }
    }
    points.sort_by(AlgNum::cmp_exact);
    let cuts = SqrtCuts { k, roots, points, live: &live, exprs };
    decide_cells(conds, exprs, &live, k, symbol, &cuts)
}

/// The sorted cut points of [`solve`]: the real roots of the norms, exact
/// real algebraic numbers.
struct SqrtCuts<'a> {
    k: Symbol,
    roots: &'a Roots,
    points: Vec<AlgNum>,
    live: &'a [usize],
    exprs: &'a [RatFn],
}

impl CutPoints for SqrtCuts<'_> {
    fn numbers(&self) -> Vec<AlgNum> {
        self.points.clone()
    }

    fn sample(&self, c: usize) -> Result<Q, SymError> {
        let (p, n) = (&self.points, self.points.len());
        let one = Q::from_integer(1.into());
        Ok(if n == 0 {
            Q::zero()
        } else if c == 0 {
            match &p[0] {
                AlgNum::Rational(q) => q - &one,
                AlgNum::Root { lo, .. } => lo - &one,
                AlgNum::Const(c) => c.interval().0 - &one,
            }
        } else if c == n {
            p[n - 1].rational_above()
        } else {
            p[c - 1].rational_between(&p[c]).ok_or_else(|| SymError::UndecidedSign {
                expr: "a rational between two region ends".into(),
                bits: 0,
            })?
        })
    }

    fn vanishes(&self, col: usize, den: bool, r: usize) -> Result<bool, SymError> {
        let e = &self.exprs[self.live[col]];
        vanishes(if den { e.den() } else { e.num() }, self.k, &self.points[r], self.roots)
    }
}

#[cfg(test)]
mod tests {
    use crate::parse_ratfn;
    use crate::region::{Condition, Rel, solve_region};

    /// The `f64` of an end, against a 30-digit value of
    /// `benches/peers/sqrt_regions_mpmath.py` (a grid scan refined by
    /// bisection): equal to the last bit.
    fn end_is(b: &crate::solve::Bound, want: &str) {
        let v = b.value().unwrap().to_f64();
        assert_eq!(v.to_bits(), want.parse::<f64>().unwrap().to_bits(), "{v} vs {want}");
    }

    #[test]
    fn several_square_roots() {
        // K > sqrt(2) + sqrt(3): the end is a root of the norm x^4 - 10x^2 + 1.
        let r = solve_region(&[Condition::new(k("K - sqrt(2) - sqrt(3)"), Rel::Gt)]).unwrap();
        assert_eq!(r.intervals.len(), 1, "{r}");
        end_is(&r.intervals[0].lo, "3.14626436994197234232913506572");
        assert!(r.to_string().starts_with("K > root of x^4 - 10x^2 + 1"), "{r}");
        // Three roots, and a second condition: 0 < K < sqrt(2) + sqrt(3) + sqrt(5).
        let r = solve_region(&[
            Condition::new(k("K - sqrt(2) - sqrt(3) - sqrt(5)"), Rel::Lt),
            Condition::new(k("K"), Rel::Gt),
        ])
        .unwrap();
        assert_eq!(r.intervals.len(), 1, "{r}");
        assert_eq!(r.intervals[0].lo.value().unwrap().to_string(), "0");
        end_is(&r.intervals[0].hi, "5.38233234744176203873830873445");
        // A product of two roots: K^2 < sqrt(2) sqrt(3), |K| < 6^(1/4).
        let r = solve_region(&[Condition::new(k("K^2 - sqrt(2) sqrt(3)"), Rel::Lt)]).unwrap();
        end_is(&r.intervals[0].hi, "1.56508458007328731658448549916");
        end_is(&r.intervals[0].lo, "-1.56508458007328731658448549916");
        // sqrt(2)/sqrt(3) = sqrt(6)/3, a quadratic end in closed form.
        let r = solve_region(&[Condition::new(k("K sqrt(3) - sqrt(2)"), Rel::Ge)]).unwrap();
        end_is(&r.intervals[0].lo, "0.816496580927726032732428024902");
        assert_eq!(r.to_string(), "K >= sqrt(6)/3");
    }

    #[test]
    fn zeros_at_ends_without_a_sign_change() {
        // (K - sqrt(2) - sqrt(3))^2, expanded and reduced (K^2 - 2(sqrt(2) +
        // sqrt(3))K + 5 + 2 sqrt(2) sqrt(3)): positive on both sides of its
        // double root sqrt(2) + sqrt(3), zero there (the exact test).
        let sq = "K^2 - 2(sqrt(2) + sqrt(3))K + 5 + 2 sqrt(2) sqrt(3)";
        let r = solve_region(&[Condition::new(k(sq), Rel::Gt)]).unwrap();
        assert_eq!(r.intervals.len(), 2, "{r}");
        end_is(&r.intervals[0].hi, "3.14626436994197234232913506572");
        // -(…)^2 >= 0 holds at the double root only.
        let r = solve_region(&[Condition::new(k(&format!("-({sq})")), Rel::Ge)]).unwrap();
        assert_eq!(r.intervals.len(), 1, "{r}");
        end_is(&r.intervals[0].lo, "3.14626436994197234232913506572");
        end_is(&r.intervals[0].hi, "3.14626436994197234232913506572");
        // A denominator vanishing at an end over two roots:
        // (K - sqrt(2))/(K - sqrt(3)) >= 0 is K <= sqrt(2) or K > sqrt(3).
        let r = solve_region(&[Condition::new(k("(K - sqrt(2))/(K - sqrt(3))"), Rel::Ge)]).unwrap();
        assert_eq!(r.to_string(), "K <= sqrt(2) or K > sqrt(3)");
    }

    #[test]
    fn radicands_with_a_common_factor_are_refused() {
        // sqrt(6) beside sqrt(2): sqrt(6) = sqrt(2) sqrt(3) is a relation the
        // normal form does not see, so the exact tests would be unsound.
        let e = solve_region(&[Condition::new(k("K - sqrt(2) - sqrt(6)"), Rel::Gt)]).unwrap_err();
        assert!(matches!(e, crate::SymError::UnsupportedConstants { .. }), "{e}");
    }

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
