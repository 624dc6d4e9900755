//! The gcd of polynomials over `Q` through integer polynomials.
//!
//! Euclid's algorithm over `Q` reduces a fraction at every coefficient
//! operation, and the fractions grow; here both polynomials are first made
//! primitive integer polynomials (a non-zero scaling, which leaves the gcd
//! unchanged up to a constant), then:
//!
//! 1. **Coprimality by one prime.** For a prime `p` dividing neither leading
//!    coefficient, `deg gcd(a mod p, b mod p) >= deg gcd(a, b)`; a constant gcd
//!    modulo `p` proves the gcd over `Q` is 1 (the common case, decided with
//!    machine integers only).
//! 2. Otherwise the **primitive pseudo-remainder sequence**: integer
//!    pseudo-remainders, each divided by its content, whose last non-zero
//!    member is the gcd up to a constant.

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};

use crate::coeff::Q;
use crate::poly::Poly;
use crate::realroots::primitive_int;

/// Primes below `2^31` (products of two residues fit in `u64`).
const PRIMES: [u64; 3] = [2_147_483_647, 2_147_483_629, 2_147_483_587];

/// The monic gcd of two polynomials over `Q` (zero if both are zero).
pub(crate) fn gcd_q(a: &Poly<Q>, b: &Poly<Q>) -> Poly<Q> {
    let var = a.var();
    if a.is_zero() {
        return b.monic().with_var(var);
    }
    if b.is_zero() {
        return a.monic();
    }
    if a.degree() == Some(0) || b.degree() == Some(0) {
        return Poly::one().with_var(var);
    }
    let (ai, bi) = (primitive_int(a), primitive_int(b));
    for &p in &PRIMES {
        if let Some(d) = degree_of_gcd_mod(&ai, &bi, p) {
            if d == 0 {
                return Poly::one().with_var(var);
            }
            break;
        }
    }
    let g = primitive_prs(ai, bi);
    Poly::from_ascending(g.into_iter().map(Q::from_integer).collect::<Vec<_>>())
        .monic()
        .with_var(var)
}

fn residue(x: &BigInt, p: u64) -> u64 {
    let r = x.mod_floor(&BigInt::from(p));
    r.to_u64().unwrap_or(0)
}

fn pow_mod(mut b: u64, mut e: u64, p: u64) -> u64 {
    let mut r = 1u64;
    b %= p;
    while e > 0 {
        if e & 1 == 1 {
            r = r * b % p;
        }
        b = b * b % p;
        e >>= 1;
    }
    r
}

/// The degree of `gcd(a mod p, b mod p)`; `None` if `p` divides a leading
/// coefficient (the prime tells nothing then).
fn degree_of_gcd_mod(a: &[BigInt], b: &[BigInt], p: u64) -> Option<usize> {
    let reduce = |c: &[BigInt]| -> Vec<u64> { c.iter().map(|x| residue(x, p)).collect() };
    let (mut x, mut y) = (reduce(a), reduce(b));
    if x.last() == Some(&0) || y.last() == Some(&0) {
        return None;
    }
    let trim = |v: &mut Vec<u64>| {
        while v.last() == Some(&0) {
            v.pop();
        }
    };
    if x.len() < y.len() {
        std::mem::swap(&mut x, &mut y);
    }
    // Euclid modulo p: x <- x mod y until y = 0.
    while !y.is_empty() {
        let inv = pow_mod(y[y.len() - 1], p - 2, p);
        let dy = y.len() - 1;
        while x.len() > dy {
            let k = x.len() - 1 - dy;
            let t = x[x.len() - 1] * inv % p;
            for (j, yj) in y.iter().enumerate() {
                let s = x[k + j] + p - t * yj % p;
                x[k + j] = s % p;
            }
            trim(&mut x);
            if x.is_empty() {
                break;
            }
        }
        std::mem::swap(&mut x, &mut y);
    }
    Some(x.len().saturating_sub(1))
}

fn content(v: &[BigInt]) -> BigInt {
    let mut g = BigInt::zero();
    for a in v {
        g = g.gcd(a);
        if g.is_one() {
            break;
        }
    }
    g
}

/// The gcd (up to a constant) of two non-zero integer polynomials by the
/// primitive pseudo-remainder sequence.
fn primitive_prs(mut a: Vec<BigInt>, mut b: Vec<BigInt>) -> Vec<BigInt> {
    if a.len() < b.len() {
        std::mem::swap(&mut a, &mut b);
    }
    loop {
        // Pseudo-remainder of a by b: lc(b) a - lead(a) x^k b, repeated.
        let db = b.len() - 1;
        let lb = b[db].clone();
        while a.len() > db && !a.is_empty() {
            let k = a.len() - 1 - db;
            let la = a[a.len() - 1].clone();
            for x in a.iter_mut() {
                *x *= &lb;
            }
            for (j, bj) in b.iter().enumerate() {
                a[k + j] -= &la * bj;
            }
            while a.last().is_some_and(Zero::is_zero) {
                a.pop();
            }
        }
        if a.is_empty() {
            let g = content(&b);
            return b.into_iter().map(|x| x / &g).collect();
        }
        let g = content(&a);
        if !g.is_one() {
            for x in a.iter_mut() {
                *x = &*x / &g;
            }
        }
        if a[a.len() - 1].is_negative() {
            for x in a.iter_mut() {
                *x = -&*x;
            }
        }
        std::mem::swap(&mut a, &mut b);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(s: &str) -> Poly<Q> {
        s.parse().unwrap()
    }

    #[test]
    fn coprime_and_common_factors() {
        assert_eq!(gcd_q(&q("z^2 + 1"), &q("z - 3")), q("1"));
        assert_eq!(gcd_q(&q("(z - 1/2)^2 (z + 3)"), &q("(z - 1/2)(z - 7)")), q("z - 0.5"));
        assert_eq!(gcd_q(&q("(2z - 1)(z^2 + 1)"), &q("(z^2 + 1)(z + 5)^2")), q("z^2 + 1"));
        assert_eq!(gcd_q(&q("0"), &q("3z - 6")), q("z - 2"));
    }

    #[test]
    fn agrees_with_euclid_over_q() {
        // Euclid over Q with monic remainders, the generic path.
        let a = q("(z - 1/3)^3 (z + 2/7) (z^2 - z + 5/2)");
        let b = q("(z - 1/3) (z + 2/7)^2 (z - 4)");
        let mut x = a.clone();
        let mut y = b.clone();
        while !y.is_zero() {
            let r = x.div_rem(&y).unwrap().1;
            x = y;
            y = r.monic();
        }
        assert_eq!(gcd_q(&a, &b), x.monic());
    }
}
