//! The gcd of polynomials over `Q` through integer polynomials.
//!
//! Euclid's algorithm over `Q` reduces a fraction at every coefficient
//! operation, and the fractions grow; the primitive pseudo-remainder
//! sequence over `Z` keeps integers but their size still grows with the
//! degree. Here both polynomials are made primitive integer polynomials (a
//! non-zero scaling, which leaves the gcd unchanged up to a constant) and
//! the gcd is computed by the small-primes modular algorithm (Brown;
//! von zur Gathen and Gerhard, *Modern Computer Algebra*, algorithm 6.38):
//!
//! 1. modulo word-size primes `p` dividing neither leading coefficient,
//!    `g_p = gcd(a mod p, b mod p)`, scaled to the leading coefficient
//!    `γ = gcd(lc a, lc b)`; a prime with a larger `deg g_p` than another is
//!    unlucky and skipped, a smaller degree restarts the construction; a
//!    constant `g_p` proves the gcd is 1 at once (the common case, decided
//!    with machine integers only);
//! 2. the images are combined by Chinese remaindering until the symmetric
//!    residue stops changing; its primitive part is then accepted only if it
//!    divides both inputs exactly (so the answer never depends on a bound).

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::One;

use crate::coeff::Q;
use crate::factor::zpoly;
use crate::modp::{Fp, PRIMES};
use crate::poly::Poly;
use crate::realroots::primitive_int;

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
    let g = gcd_z(&primitive_int(a), &primitive_int(b));
    Poly::from_ascending(g.into_iter().map(Q::from_integer).collect::<Vec<_>>())
        .monic()
        .with_var(var)
}

/// Word-size primes for the modular images: the fixed list first, then
/// primes below it found by trial division.
fn image_primes() -> impl Iterator<Item = u64> {
    let last = PRIMES[PRIMES.len() - 1];
    PRIMES.iter().copied().chain(
        (3..last).rev().filter(|&n| {
            n % 2 == 1 && (3..).step_by(2).take_while(|d| d * d <= n).all(|d| n % d != 0)
        }),
    )
}

/// The primitive gcd (positive leading coefficient) of two non-zero
/// primitive integer polynomials, ascending.
pub(crate) fn gcd_z(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
    let (la, lb) = (&a[a.len() - 1], &b[b.len() - 1]);
    let gamma = crate::bigint::gcd(la, lb);
    let mut acc: Option<(Vec<BigInt>, BigInt, usize)> = None;
    let mut last_candidate: Option<Vec<BigInt>> = None;
    // Enough primes for the images to exceed twice Mignotte's bound on
    // `γ/lc(g) · g` (`|γ| 2^d min(||a||_2, ||b||_2)`), with room for as many
    // unlucky primes again; past that the pseudo-remainder sequence answers.
    let norm = |v: &[BigInt]| v.iter().map(|c| c.bits()).max().unwrap_or(0) + v.len() as u64;
    let bound_bits = gamma.bits() + (a.len().min(b.len()) as u64) + norm(a).min(norm(b)) + 2;
    let max_primes = 2 * (bound_bits / 30 + 2) as usize;
    for p in image_primes().take(max_primes) {
        let fp = Fp::new(p);
        if fp.of_int(la) == 0 || fp.of_int(lb) == 0 {
            continue;
        }
        let am: Vec<u64> = a.iter().map(|c| fp.of_int(c)).collect();
        let bm: Vec<u64> = b.iter().map(|c| fp.of_int(c)).collect();
        let mut g = fp.gcd(&am, &bm);
        let d = g.len() - 1;
        if d == 0 {
            return vec![BigInt::one()];
        }
        fp.scale(&mut g, fp.of_int(&gamma));
        let pb = BigInt::from(p);
        match &mut acc {
            Some((_, _, dd)) if d > *dd => continue,
            Some((h, m, dd)) if d == *dd => {
                // CRT: x ≡ h (mod m), x ≡ g (mod p).
                let minv = BigInt::from(fp.inv(fp.of_int(m)));
                for (i, hi) in h.iter_mut().enumerate() {
                    let gi = BigInt::from(g.get(i).copied().unwrap_or(0));
                    let t = ((gi - &*hi) * &minv).mod_floor(&pb);
                    *hi += &*m * t;
                }
                *m *= &pb;
            }
            _ => {
                let h: Vec<BigInt> = g.iter().map(|&c| BigInt::from(c)).collect();
                acc = Some((h, pb, d));
                last_candidate = None;
                continue;
            }
        }
        let (h, m, _) = acc.as_ref().expect("set above");
        let half: BigInt = m >> 1;
        let sym: Vec<BigInt> = h.iter().map(|c| zpoly::symmetric(c, m, &half)).collect();
        let cand = zpoly::primitive(&sym);
        if last_candidate.as_ref() == Some(&cand)
            && zpoly::div_exact(a, &cand).is_some()
            && zpoly::div_exact(b, &cand).is_some()
        {
            return cand;
        }
        last_candidate = Some(cand);
    }
    // Too many unlucky primes (not seen): the pseudo-remainder sequence
    // always answers.
    primitive_prs(a.to_vec(), b.to_vec())
}

/// The gcd (up to a constant) of two non-zero integer polynomials by the
/// primitive pseudo-remainder sequence.
fn primitive_prs(mut a: Vec<BigInt>, mut b: Vec<BigInt>) -> Vec<BigInt> {
    if a.len() < b.len() {
        std::mem::swap(&mut a, &mut b);
    }
    loop {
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
            zpoly::trim(&mut a);
        }
        if a.is_empty() {
            return zpoly::primitive(&b);
        }
        a = zpoly::primitive(&a);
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
    fn modular_gcd_with_large_coefficients() {
        // gcd((2^70 z + 3)(z - 5)^2, (2^70 z + 3)(z - 5)(z + 1)) = (2^70 z + 3)(z - 5):
        // the images need several primes before the candidate divides both.
        let a = q("(1180591620717411303424 z + 3) (z - 5)^2");
        let b = q("(1180591620717411303424 z + 3) (z - 5) (z + 1)");
        assert_eq!(gcd_q(&a, &b), q("(z + 3/1180591620717411303424)(z - 5)"));
        let g = gcd_z(&primitive_int(&a), &primitive_int(&b));
        assert_eq!(g, primitive_prs(primitive_int(&a), primitive_int(&b)));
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
