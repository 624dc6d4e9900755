//! Real-root isolation of square-free integer polynomials by Descartes' rule
//! of signs with bisection (the Vincent–Collins–Akritas method: Collins and
//! Akritas, *Polynomial real root isolation using Descartes' rule of signs*,
//! 1976; Rouillier and Zimmermann, 2004).
//!
//! The positive roots are scaled into `(0, 1)` by a power-of-two root bound;
//! on an interval mapped to `(0, 1)` the number of sign variations of
//! `(1 + y)^n q(1/(1 + y))` bounds the number of roots and equals it modulo
//! 2, so 0 means none and 1 means exactly one; otherwise the interval is
//! halved (`2^n q(y/2)` and its Taylor shift by 1). For a square-free
//! polynomial this terminates. Everything is additions and shifts of
//! integers: no remainder sequence, whose coefficients grow, as a Sturm
//! sequence over Q has. A midpoint that is a root is found exactly (the
//! shifted polynomial vanishes at 0) and reported as an exact root.

use std::cmp::Ordering;

use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};

use crate::coeff::Q;
use crate::realroots::sign_at;

/// A real root found by [`isolate`].
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum IsoRoot {
    /// A root found exactly (always rational).
    Exact(Q),
    /// The only root in the open interval `(lo, hi)`; neither end is a root.
    Between(Q, Q),
}

fn bits(x: &BigInt) -> i64 {
    x.bits() as i64
}

fn sign(x: &BigInt) -> i32 {
    if x.is_positive() {
        1
    } else if x.is_negative() {
        -1
    } else {
        0
    }
}

/// `p(y + 1)` in place (ascending coefficients), by `n(n+1)/2` additions.
fn taylor_shift_one(a: &mut [BigInt]) {
    let n = a.len();
    for i in 0..n.saturating_sub(1) {
        for j in (i..n - 1).rev() {
            let (l, r) = a.split_at_mut(j + 1);
            l[j] += &r[0];
        }
    }
}

/// Sign variations of a coefficient sequence (zeros skipped).
fn variations(a: &[BigInt]) -> usize {
    let mut last = 0;
    let mut v = 0;
    for c in a {
        let s = sign(c);
        if s != 0 {
            if last != 0 && s != last {
                v += 1;
            }
            last = s;
        }
    }
    v
}

/// Descartes' bound for the roots in `(0, 1)` of `q`: the variations of
/// `(1 + y)^n q(1/(1 + y))`, capped at 2 (all the search needs).
fn descartes_01(q: &[BigInt]) -> usize {
    let mut t: Vec<BigInt> = q.iter().rev().cloned().collect();
    taylor_shift_one(&mut t);
    variations(&t).min(2)
}

/// `k` with every root of `p` (ascending, non-constant) inside `(-2^k, 2^k)`:
/// Fujiwara's bound `2 max |a_{n-i}/a_n|^{1/i}` on bit lengths, plus one.
fn bound_exponent(p: &[BigInt]) -> u64 {
    let n = p.len() - 1;
    let lead = bits(&p[n]);
    let mut e = 0i64;
    for i in 1..=n {
        let c = &p[n - i];
        if c.is_zero() {
            continue;
        }
        // log2 |c / a_n| < bits(c) - bits(a_n) + 1
        let r = bits(c) - lead + 1;
        let i = i as i64;
        e = e.max((r + i - 1).div_euclid(i));
    }
    (e + 2) as u64
}

/// The positive roots of `p` (square-free, `p(0) != 0`).
fn positive_roots(p: &[BigInt], out: &mut Vec<IsoRoot>) {
    let k = bound_exponent(p);
    // q(y) = p(2^k y): the roots of interest in (0, 1).
    let q: Vec<BigInt> = p.iter().enumerate().map(|(i, c)| c << (k * i as u64)).collect();
    // Work items: (polynomial, a, m) for x = 2^k (a + y) / 2^m, y in (0, 1).
    let mut stack = vec![(q, BigInt::zero(), 0u64)];
    let point = |a: &BigInt, m: u64| -> Q {
        // 2^k a / 2^m
        if k >= m {
            Q::from_integer(a << (k - m))
        } else {
            Q::new(a.clone(), BigInt::one() << (m - k))
        }
    };
    while let Some((q, a, m)) = stack.pop() {
        let deg = q.len() - 1;
        match descartes_01(&q) {
            0 => {}
            1 => out.push(IsoRoot::Between(point(&a, m), point(&(&a + 1), m))),
            _ => {
                // left(y) = 2^deg q(y/2), right(y) = left(y + 1).
                let left: Vec<BigInt> =
                    q.iter().enumerate().map(|(i, c)| c << ((deg - i) as u64)).collect();
                let mut right = left.clone();
                taylor_shift_one(&mut right);
                let a2: BigInt = &a << 1;
                let mut left = left;
                if right[0].is_zero() {
                    // The midpoint is a root: record it and divide it out of
                    // both halves (y = 0 of the right one, y = 1 of the left
                    // one), so no interval ends at a root.
                    out.push(IsoRoot::Exact(point(&(&a2 + 1), m + 1)));
                    right.remove(0);
                    left = divide_by_y_minus_one(&left);
                }
                if left.len() > 1 {
                    stack.push((left, a2.clone(), m + 1));
                }
                if right.len() > 1 {
                    stack.push((right, a2 + 1, m + 1));
                }
            }
        }
    }
}

/// `q(y) / (y - 1)` for `q(1) = 0` (ascending coefficients).
fn divide_by_y_minus_one(q: &[BigInt]) -> Vec<BigInt> {
    let n = q.len() - 1;
    let mut s = vec![BigInt::zero(); n];
    let mut carry = BigInt::zero();
    for i in (1..=n).rev() {
        carry += &q[i];
        s[i - 1] = carry.clone();
    }
    s
}

/// The distinct real roots of a square-free integer polynomial (ascending
/// coefficients, not constant), ascending.
pub(crate) fn isolate(p: &[BigInt]) -> Vec<IsoRoot> {
    let input = p;
    let mut p = p.to_vec();
    let mut out = Vec::new();
    if p.len() <= 1 {
        return out;
    }
    if p[0].is_zero() {
        out.push(IsoRoot::Exact(Q::zero()));
        p.remove(0);
    }
    if p.len() > 1 {
        let neg: Vec<BigInt> =
            p.iter().enumerate().map(|(i, c)| if i % 2 == 1 { -c } else { c.clone() }).collect();
        for (poly, negate) in [(&p, false), (&neg, true)] {
            let mut found = Vec::new();
            positive_roots(poly, &mut found);
            out.extend(found.into_iter().map(|r| match (r, negate) {
                (r, false) => r,
                (IsoRoot::Exact(x), true) => IsoRoot::Exact(-x),
                (IsoRoot::Between(lo, hi), true) => IsoRoot::Between(-hi, -lo),
            }));
        }
    }
    // A root found exactly (0, or a bisection midpoint) was divided out of
    // the polynomial the search went on with, so an interval may end there:
    // move such ends off it.
    let exact: Vec<Q> = out
        .iter()
        .filter_map(|r| if let IsoRoot::Exact(x) = r { Some(x.clone()) } else { None })
        .collect();
    if !exact.is_empty() {
        out = out.into_iter().map(|r| off_exact_roots(input, r, &exact)).collect();
    }
    out.sort_by(|a, b| lower(a).cmp(lower(b)));
    out
}

fn lower(r: &IsoRoot) -> &Q {
    match r {
        IsoRoot::Exact(x) | IsoRoot::Between(x, _) => x,
    }
}

/// `q / (d x - n)` for the root `n/d` of `q` (exact over Z by Gauss's lemma).
fn divide_root(q: &[BigInt], x: &Q) -> Vec<BigInt> {
    // Synthetic division from the top: q = (d x - n) s.
    let (n, d) = (x.numer(), x.denom());
    let m = q.len() - 1;
    let mut s = vec![BigInt::zero(); m];
    let mut carry = BigInt::zero();
    for i in (1..=m).rev() {
        // coefficient i of q: d s_{i-1} - n s_i
        let t = &q[i] + n * &carry;
        let si = &t / d;
        s[i - 1] = si.clone();
        carry = si;
    }
    s
}

/// Shrinks an isolating interval of `p` whose ends are among the rational
/// roots `exact` of `p` until neither end is a root, keeping its one root.
fn off_exact_roots(p: &[BigInt], r: IsoRoot, exact: &[Q]) -> IsoRoot {
    let IsoRoot::Between(mut lo, mut hi) = r else { return r };
    let (at_lo, at_hi) = (exact.contains(&lo), exact.contains(&hi));
    if !at_lo && !at_hi {
        return IsoRoot::Between(lo, hi);
    }
    // q = p without the roots at the ends: q changes sign across the root
    // inside and vanishes at neither end.
    let mut q = p.to_vec();
    for x in [&lo, &hi].into_iter().filter(|x| exact.contains(x)) {
        q = divide_root(&q, x);
    }
    // Halve until each end that was a root of `p` has moved: a midpoint is a
    // root of `p` only if it is one of `q`.
    let (first_lo, first_hi) = (lo.clone(), hi.clone());
    let two = Q::from_integer(BigInt::from(2));
    let s_lo = sign_at(&q, &lo);
    while (at_lo && lo == first_lo) || (at_hi && hi == first_hi) {
        let m = (&lo + &hi) / &two;
        match sign_at(&q, &m) {
            Ordering::Equal => return IsoRoot::Exact(m),
            s if s == s_lo => lo = m,
            _ => hi = m,
        }
    }
    IsoRoot::Between(lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::testing::{ints as z, ratio as q};

    fn mul(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
        let mut c = vec![BigInt::zero(); a.len() + b.len() - 1];
        for (i, x) in a.iter().enumerate() {
            for (j, y) in b.iter().enumerate() {
                c[i + j] += x * y;
            }
        }
        c
    }

    /// Every interval holds a sign change, no end is a root, and the
    /// intervals are disjoint.
    fn check(p: &[BigInt], roots: &[IsoRoot], count: usize) {
        assert_eq!(roots.len(), count);
        for r in roots {
            match r {
                IsoRoot::Exact(x) => assert_eq!(sign_at(p, x), Ordering::Equal),
                IsoRoot::Between(lo, hi) => {
                    assert!(lo < hi);
                    assert_eq!(sign_at(p, lo), sign_at(p, hi).reverse());
                    assert_ne!(sign_at(p, lo), Ordering::Equal);
                }
            }
        }
        for w in roots.windows(2) {
            let hi0 = match &w[0] {
                IsoRoot::Exact(x) | IsoRoot::Between(_, x) => x,
            };
            assert!(hi0 <= lower(&w[1]));
        }
    }

    #[test]
    fn isolates_simple_roots() {
        // (x^2 - 2)(2x - 1)(x + 3) x: -3, -sqrt2, 0, 1/2, sqrt2.
        let p = mul(&mul(&z(&[-2, 0, 1]), &z(&[-1, 2])), &z(&[0, 3, 1]));
        let r = isolate(&p);
        check(&p, &r, 5);
        assert!(r.contains(&IsoRoot::Exact(Q::zero())));
        assert!(isolate(&z(&[1, 0, 1])).is_empty());
        check(&z(&[-2, 0, 0, 1]), &isolate(&z(&[-2, 0, 0, 1])), 1);
    }

    #[test]
    fn no_interval_ends_at_a_root_found_on_the_way() {
        // 2(K + 2)(4K^2 + 2K - 7): the bisection of the negative side hits
        // -2 exactly; the interval of (-1 - sqrt 29)/4 must not end there.
        let p = mul(&z(&[4, 2]), &z(&[-7, 2, 4]));
        let r = isolate(&p);
        check(&p, &r, 3);
        assert!(r.contains(&IsoRoot::Exact(-q(2, 1))));
        // Dyadic roots everywhere: (x - 1)(x - 2)(x - 3)(x + 4)(2x - 3) x.
        let mut p = z(&[0, 1]);
        for f in [[-1, 1], [-2, 1], [-3, 1], [4, 1], [-3, 2]] {
            p = mul(&p, &z(&f));
        }
        check(&p, &isolate(&p), 6);
        assert_eq!(divide_root(&z(&[-3, 2]), &q(3, 2)), z(&[1]));
    }

    #[test]
    fn close_roots_and_large_coefficients() {
        // (1000x - 1)(1001x - 1)(x - 10^6).
        let p = mul(&mul(&z(&[-1, 1000]), &z(&[-1, 1001])), &z(&[-1_000_000, 1]));
        check(&p, &isolate(&p), 3);
    }
}
