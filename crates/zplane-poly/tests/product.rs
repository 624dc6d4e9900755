//! `Poly::from_roots` by the product tree and the Kronecker product of
//! integer polynomials, against the plain products they replace.

use num_bigint::BigInt;
use num_traits::{One, Zero};
use proptest::prelude::*;
use zplane_poly::factor::zpoly;
use zplane_poly::{Poly, Q};

/// The schoolbook product (the definition `c_k = Σ a_i b_{k-i}`).
fn schoolbook(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut c = vec![BigInt::zero(); a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            c[i + j] += x * y;
        }
    }
    while c.last().is_some_and(Zero::is_zero) {
        c.pop();
    }
    c
}

/// `∏ (x - r_i)` one linear factor at a time, over Q.
fn naive_from_roots(roots: &[Q]) -> Poly<Q> {
    roots.iter().fold(Poly::one(), |acc, r| acc * Poly::linear_root(r.clone()))
}

/// An integer of up to `bits` bits either sign, from a seed word.
fn big(sign: bool, words: &[u64], bits: usize) -> BigInt {
    let mut x = BigInt::zero();
    for w in words {
        x = (x << 64) + BigInt::from(*w);
    }
    let x = x >> (64 * words.len()).saturating_sub(bits);
    if sign { -x } else { x }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    /// Signed coefficients of many sizes through the Kronecker path (both
    /// lengths at least 8) and the small paths: equal to the schoolbook
    /// product, coefficient by coefficient.
    #[test]
    fn kronecker_product_is_the_schoolbook_product(
        a in prop::collection::vec((any::<bool>(), prop::collection::vec(any::<u64>(), 1..4), 0usize..200), 0..40),
        b in prop::collection::vec((any::<bool>(), prop::collection::vec(any::<u64>(), 1..4), 0usize..200), 0..40),
    ) {
        let mk = |v: &[(bool, Vec<u64>, usize)]| {
            let mut c: Vec<BigInt> = v.iter().map(|(s, w, b)| big(*s, w, *b)).collect();
            while c.last().is_some_and(Zero::is_zero) {
                c.pop();
            }
            c
        };
        let (a, b) = (mk(&a), mk(&b));
        prop_assert_eq!(zpoly::mul(&a, &b), schoolbook(&a, &b));
    }

    /// Random rational roots (repeated ones, either sign, zero, several
    /// denominators): the product tree equals the product taken one linear
    /// factor at a time.
    #[test]
    fn from_roots_is_the_naive_product(
        roots in prop::collection::vec((-1000i64..1000, 1i64..60), 0..50),
    ) {
        let roots: Vec<Q> = roots.iter().map(|&(n, d)| Q::new(n.into(), d.into())).collect();
        prop_assert_eq!(Poly::from_roots(&roots), naive_from_roots(&roots));
    }
}

/// Degree 1000: the roots 1, 2, …, 1000. Closed forms (Vieta): the
/// coefficient of `x^999` is `-(1 + … + 1000) = -500500`, the constant term
/// `(-1)^1000 · 1000!`, and `x^998`'s is `e_2 = ((Σk)^2 - Σk^2)/2` with
/// `Σk^2 = 1000·1001·2001/6 = 333833500`.
#[test]
fn from_roots_at_degree_1000_matches_vieta() {
    let roots: Vec<Q> = (1..=1000).map(|k| Q::from_integer(k.into())).collect();
    let p = Poly::from_roots(&roots);
    assert_eq!(p.degree(), Some(1000));
    assert!(p.coeff(1000).is_one());
    assert_eq!(p.coeff(999), Q::from_integer((-500_500).into()));
    let e2 = (BigInt::from(500_500) * 500_500 - BigInt::from(333_833_500)) / 2;
    assert_eq!(p.coeff(998), Q::from_integer(e2));
    let fact: BigInt = (1..=1000).map(BigInt::from).product();
    assert_eq!(p.coeff(0), Q::from_integer(fact));
    // Rational roots k/1000: the same polynomial in 1000x, scaled:
    // ∏ (x - k/1000) = 1000^-1000 ∏ (1000x - k), so its constant term is
    // 1000!/1000^1000 and its x^999 coefficient -500500/1000.
    let scaled: Vec<Q> = (1..=1000).map(|k| Q::new(k.into(), 1000.into())).collect();
    let s = Poly::from_roots(&scaled);
    assert_eq!(s.coeff(999), Q::new((-500_500).into(), 1000.into()));
    let thousand_pow: BigInt = num_traits::pow(BigInt::from(1000), 1000);
    assert_eq!(s.coeff(0), Q::new((1..=1000).map(BigInt::from).product(), thousand_pow));
}
