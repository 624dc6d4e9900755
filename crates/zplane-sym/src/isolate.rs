//! Real roots of square-free integer polynomials: isolation, exact sign
//! evaluation, refinement, rational roots, and a coprime basis of several
//! polynomials.
//!
//! **Isolation** is `zplane-poly`'s ([`Poly::isolate_real_roots`]):
//! Descartes' rule of signs with bisection on integer polynomials, with
//! rational roots met on the way found exactly.
//!
//! **Coprime basis.** Sign conditions often share factors (the denominators
//! of a Routh table are its earlier first-column numerators; a Jury
//! condition `x_0^2 - x_m^2` is the product `(x_0 - x_m)(x_0 + x_m)`).
//! Instead of isolating the roots of the product of everything, the
//! square-free parts are refined into pairwise coprime factors by gcds
//! ([`coprime_basis`]): each factor is isolated on its own (smaller degree,
//! smaller coefficients), and roots of different factors are never equal, so
//! sorting them only needs their intervals refined until they separate.

use std::cmp::Ordering;

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{Signed, ToPrimitive, Zero};
use zplane_poly::{Poly, Q};

use crate::dense::{div_exact_z, gcd_z, primitive_z};

/// A real root found by [`isolate`].
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum IsoRoot {
    /// A root found exactly (always rational).
    Exact(Q),
    /// The only root in the open interval `(lo, hi)`; neither end is a root.
    Between(Q, Q),
}

/// `sign(p(x))` for ascending integer coefficients `p` and a rational `x`,
/// from `d^n p(n/d)` evaluated in integers (`d > 0`).
pub(crate) fn sign_at(p: &[BigInt], x: &Q) -> i32 {
    zplane_poly::realroots::sign_at(p, x) as i32
}

/// The distinct real roots of a square-free integer polynomial (ascending
/// coefficients, not constant), ascending: `zplane-poly`'s exact isolation
/// (Descartes' rule of signs with bisection, in integers).
pub(crate) fn isolate(p: &[BigInt]) -> Vec<IsoRoot> {
    let poly = Poly::from_ascending(p.iter().cloned().map(Q::from_integer).collect::<Vec<_>>());
    poly.isolate_real_roots()
        .into_iter()
        .map(|r| {
            if r.is_exact() {
                IsoRoot::Exact(r.lo().clone())
            } else {
                IsoRoot::Between(r.lo().clone(), r.hi().clone())
            }
        })
        .collect()
}

/// Halves the isolating interval `(lo, hi)` of a root of `p`; returns the
/// midpoint when it is the root.
pub(crate) fn bisect(p: &[BigInt], lo: &mut Q, hi: &mut Q) -> Option<Q> {
    halve(|x| sign_at(p, x), lo, hi)
}

/// Halves an interval on which a function with the signs `sign` changes sign
/// once, keeping the half with the change; returns the midpoint when the sign
/// there is zero.
pub(crate) fn halve(sign: impl Fn(&Q) -> i32, lo: &mut Q, hi: &mut Q) -> Option<Q> {
    let m = (&*lo + &*hi) / Q::from_integer(BigInt::from(2));
    let sm = sign(&m);
    if sm == 0 {
        return Some(m);
    }
    if sm == sign(lo) {
        *lo = m;
    } else {
        *hi = m;
    }
    None
}

/// Whether `p` may have a rational root: `false` is certain (some small
/// prime not dividing the leading coefficient sees no root of `p` modulo it).
/// A polynomial without rational roots has, by Chebotarev's density theorem,
/// a positive density of primes modulo which it has no root, so a product of
/// a few irreducible factors is usually settled within the first primes.
pub(crate) fn may_have_rational_root(p: &[BigInt]) -> bool {
    let Some(lead) = p.last() else { return false };
    for l in (3u64..300).filter(|&l| (2..l).take_while(|k| k * k <= l).all(|k| l % k != 0)) {
        let m = BigInt::from(l);
        if (lead % &m).is_zero() {
            continue;
        }
        let red: Vec<u64> = p
            .iter()
            .map(|c| {
                let r = c % &m;
                let r = if r.is_negative() { r + &m } else { r };
                r.to_u64().unwrap_or(0)
            })
            .collect();
        // A rational root r/s (s | lead, so s is invertible mod l) reduces
        // to a root mod l.
        let has_root =
            (0..l).any(|x| red.iter().rev().fold(0u64, |acc, &c| (acc * x + c) % l) == 0);
        if !has_root {
            return false;
        }
    }
    true
}

/// The rational root of `p` in the isolating interval `(lo, hi)`, if the
/// root there is rational (the interval is refined in place). A root `r` of
/// an integer polynomial with leading coefficient `l` is rational only if
/// `l r` is an integer, so below width `1/|l|` one candidate remains. The
/// bisection runs on integer numerators over a common denominator (no
/// rational normalisation per step).
pub(crate) fn rational_root_in(p: &[BigInt], lo: &mut Q, hi: &mut Q) -> Option<Q> {
    let lc = p.last()?.abs();
    // (lo, hi) = (a/d, b/d)
    let d = lo.denom() * hi.denom();
    let mut a = lo.numer() * hi.denom();
    let mut b = hi.numer() * lo.denom();
    let mut d = d;
    let s_lo = sign_at_nd(p, &a, &d);
    let mut found = None;
    while (&b - &a) * &lc >= d {
        let m = &a + &b;
        d <<= 1;
        a <<= 1;
        b <<= 1;
        match sign_at_nd(p, &m, &d) {
            0 => {
                found = Some(Q::new(m, d.clone()));
                break;
            }
            s if s == s_lo => a = m,
            _ => b = m,
        }
    }
    *lo = Q::new(a.clone(), d.clone());
    *hi = Q::new(b.clone(), d.clone());
    if found.is_some() {
        return found;
    }
    // The only candidate k/l in (a/d, b/d): k = floor(b l / d).
    let k = (&b * &lc).div_floor(&d);
    let cand = Q::new(k, lc);
    (cand > *lo && cand < *hi && sign_at(p, &cand) == 0).then_some(cand)
}

/// `sign(p(n/d))` for `d > 0` (`zplane-poly`'s exact sign evaluation).
fn sign_at_nd(p: &[BigInt], n: &BigInt, d: &BigInt) -> i32 {
    zplane_poly::realroots::sign_at_nd(p, n, d) as i32
}

/// Divides out the square factors: the square-free part of a non-zero
/// integer polynomial, primitive with a positive leading coefficient.
pub(crate) fn square_free_z(p: &[BigInt]) -> Vec<BigInt> {
    if p.len() <= 2 {
        return primitive_z(p);
    }
    let d: Vec<BigInt> = p.iter().enumerate().skip(1).map(|(i, c)| c * BigInt::from(i)).collect();
    let g = gcd_z(p, &d);
    if g.len() <= 1 {
        return primitive_z(p);
    }
    primitive_z(&div_exact_z(p, &g).unwrap_or_else(|| p.to_vec()))
}

/// The square-free parts of `p`, `p / sf(p)`, …: the `k`-th holds the roots
/// of multiplicity greater than `k` (all primitive, positive leading
/// coefficient; empty for a constant `p`). A coprime basis refined from these
/// has elements whose roots all have the same multiplicity in `p`.
pub(crate) fn multiplicity_layers(p: &[BigInt]) -> Vec<Vec<BigInt>> {
    let mut out = Vec::new();
    let mut q = p.to_vec();
    while q.len() > 1 {
        let s = square_free_z(&q);
        // A primitive divisor of an integer polynomial leaves an integer
        // quotient (Gauss's lemma).
        let Some(next) = div_exact_z(&q, &s) else { break };
        out.push(s);
        q = next;
    }
    out
}

/// Refines square-free, primitive integer polynomials into a list of pairwise
/// coprime ones with the same roots (each input is a product of some of them).
pub(crate) fn coprime_basis(polys: impl IntoIterator<Item = Vec<BigInt>>) -> Vec<Vec<BigInt>> {
    let mut basis: Vec<Vec<BigInt>> = Vec::new();
    for f in polys {
        let mut f = f;
        let mut i = 0;
        while f.len() > 1 && i < basis.len() {
            let g = gcd_z(&f, &basis[i]);
            if g.len() > 1 {
                // b = g (b/g), f = g (f/g); all three pairwise coprime.
                let rest = div_exact_z(&basis[i], &g).map(|r| primitive_z(&r));
                f = div_exact_z(&f, &g).map_or(f, |r| primitive_z(&r));
                basis[i] = primitive_z(&g);
                if let Some(r) = rest.filter(|r| r.len() > 1) {
                    basis.push(r);
                }
            }
            i += 1;
        }
        if f.len() > 1 {
            basis.push(f);
        }
    }
    basis
}

/// How many times the basis element `b` divides `p` (non-zero).
pub(crate) fn multiplicity(p: &[BigInt], b: &[BigInt]) -> usize {
    let mut p = p.to_vec();
    let mut m = 0;
    while p.len() >= b.len() {
        match div_exact_z(&p, b) {
            Some(q) => {
                p = q;
                m += 1;
            }
            None => break,
        }
    }
    m
}

/// Orders two roots of *coprime* polynomials (never equal), refining their
/// isolating intervals until they separate.
pub(crate) fn separate(
    p1: &[BigInt],
    r1: &mut IsoRoot,
    p2: &[BigInt],
    r2: &mut IsoRoot,
) -> Ordering {
    loop {
        match (&mut *r1, &mut *r2) {
            (IsoRoot::Exact(a), IsoRoot::Exact(b)) => return (*a).cmp(&*b),
            (IsoRoot::Exact(q), IsoRoot::Between(lo, hi)) => return place(p2, q, lo, hi).reverse(),
            (IsoRoot::Between(lo, hi), IsoRoot::Exact(q)) => return place(p1, q, lo, hi),
            (IsoRoot::Between(l1, h1), IsoRoot::Between(l2, h2)) => {
                if *h1 <= *l2 {
                    return Ordering::Less;
                }
                if *h2 <= *l1 {
                    return Ordering::Greater;
                }
                // Halve the wider one; a midpoint that is a root makes it exact.
                let w1 = &*h1 - &*l1;
                let w2 = &*h2 - &*l2;
                if w1 >= w2 {
                    if let Some(x) = bisect(p1, l1, h1) {
                        *r1 = IsoRoot::Exact(x);
                    }
                } else if let Some(x) = bisect(p2, l2, h2) {
                    *r2 = IsoRoot::Exact(x);
                }
            }
        }
    }
}

/// Compares the root of `p` in `(lo, hi)` with a rational `q` that is not a
/// root of `p`, shrinking the interval to the side of `q` the root is on.
fn place(p: &[BigInt], q: &Q, lo: &mut Q, hi: &mut Q) -> Ordering {
    if *q <= *lo {
        return Ordering::Greater;
    }
    if *q >= *hi {
        return Ordering::Less;
    }
    if sign_at(p, q) == sign_at(p, lo) {
        *lo = q.clone();
        Ordering::Greater
    } else {
        *hi = q.clone();
        Ordering::Less
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use zplane_poly::testing::{ints as z, ratio as q};

    #[test]
    fn close_roots_and_large_coefficients() {
        // (1000x - 1)(1001x - 1)(x - 10^6): roots 1/1000, 1/1001, 10^6.
        let p = crate::dense::mul_z(
            &crate::dense::mul_z(&z(&[-1, 1000]), &z(&[-1, 1001])),
            &z(&[-1_000_000, 1]),
        );
        let mut r = isolate(&p);
        assert_eq!(r.len(), 3);
        for root in &mut r {
            if let IsoRoot::Between(lo, hi) = root {
                let exact = rational_root_in(&p, lo, hi);
                assert!(exact.is_some(), "{lo} {hi}");
            }
        }
    }

    #[test]
    fn rational_root_screen() {
        // x^2 - 2 has no root mod 3 or mod 5: no rational root, certainly.
        assert!(!may_have_rational_root(&z(&[-2, 0, 1])));
        // (3x - 1)(x^2 + 1) has the root 1/3.
        let p = crate::dense::mul_z(&z(&[-1, 3]), &z(&[1, 0, 1]));
        assert!(may_have_rational_root(&p));
        let (mut lo, mut hi) = (q(0, 1), q(1, 1));
        assert_eq!(rational_root_in(&p, &mut lo, &mut hi), Some(q(1, 3)));
    }

    #[test]
    fn basis_is_coprime_and_complete() {
        // (x-1)(x-2), (x-2)(x-3), (x-1)(x-3)(x-4) -> x-1, x-2, x-3, x-4.
        let a = crate::dense::mul_z(&z(&[-1, 1]), &z(&[-2, 1]));
        let b = crate::dense::mul_z(&z(&[-2, 1]), &z(&[-3, 1]));
        let c = crate::dense::mul_z(&crate::dense::mul_z(&z(&[-1, 1]), &z(&[-3, 1])), &z(&[-4, 1]));
        let mut basis = coprime_basis([a.clone(), b, c]);
        basis.sort();
        assert_eq!(basis.len(), 4);
        assert!(basis.iter().all(|f| f.len() == 2));
        assert_eq!(multiplicity(&crate::dense::mul_z(&a, &a), &z(&[-1, 1])), 2);
        let a2 = crate::dense::mul_z(&a, &a);
        assert_eq!(square_free_z(&a2), a);
        // (x-1)^2 (x-2): layers (x-1)(x-2) and x-1.
        let p = crate::dense::mul_z(&crate::dense::mul_z(&z(&[-1, 1]), &z(&[-1, 1])), &z(&[-2, 1]));
        assert_eq!(multiplicity_layers(&p), vec![a, z(&[-1, 1])]);
    }

    #[test]
    fn separation_of_coprime_roots() {
        // sqrt(2) vs 1.414 and vs the root of x^2 - 3.
        let p2 = z(&[-2, 0, 1]);
        let p3 = z(&[-3, 0, 1]);
        let mut r2 = IsoRoot::Between(q(1, 1), q(2, 1));
        let mut r3 = IsoRoot::Between(q(1, 1), q(2, 1));
        assert_eq!(separate(&p2, &mut r2, &p3, &mut r3), Ordering::Less);
        let lin = z(&[-707, 500]);
        let mut e = IsoRoot::Exact(q(707, 500));
        assert_eq!(separate(&p2, &mut r2, &lin, &mut e), Ordering::Greater);
    }
}
