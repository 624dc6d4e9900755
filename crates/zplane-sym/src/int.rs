//! Integer contents, gcds and lcms with word-size fast paths.
//!
//! Coefficients of the polynomials met in practice fit in a machine word,
//! where `BigInt`'s general gcd (binary, on heap digits) costs far more than
//! the arithmetic around it. These helpers work in `u64` while the values fit
//! and switch to `BigInt` for the rest.

use num_bigint::BigInt;
use num_traits::{One, ToPrimitive, Zero};
use zplane_poly::Q;
pub(crate) use zplane_poly::bigint::gcd_u64;
use zplane_poly::bigint::{gcd, gcd_u128, lcm};

fn magnitude(x: &BigInt) -> Option<u64> {
    x.magnitude().to_u64()
}

/// The gcd of the integers (non-negative; 0 for none or all zero); stops
/// early at 1 (the workspace's Lehmer gcd, [`zplane_poly::bigint::content`]).
pub(crate) fn content<'a>(xs: impl IntoIterator<Item = &'a BigInt>) -> BigInt {
    zplane_poly::bigint::content(xs)
}

/// The gcd of the numerators and the lcm of the denominators of `qs`.
pub(crate) fn content_parts<'a>(qs: impl Iterator<Item = &'a Q>) -> (BigInt, BigInt) {
    // Word state while it fits; `None` once a value is too large.
    let mut g = Some(0u64);
    let mut l = Some(1u64);
    let mut gb = BigInt::zero();
    let mut lb = BigInt::one();
    for q in qs {
        match g {
            Some(1) => {}
            Some(w) => match magnitude(q.numer()) {
                Some(v) => g = Some(gcd_u64(w, v)),
                None => {
                    gb = gcd(&BigInt::from(w), q.numer());
                    g = None;
                }
            },
            None => {
                if !gb.is_one() {
                    gb = gcd(&gb, q.numer());
                }
            }
        }
        let d = q.denom();
        if d.is_one() {
            continue;
        }
        match l {
            Some(w) => {
                let next = magnitude(d).and_then(|v| (w / gcd_u64(w, v)).checked_mul(v));
                match next {
                    Some(x) => l = Some(x),
                    None => {
                        lb = lcm(&BigInt::from(w), d);
                        l = None;
                    }
                }
            }
            None => lb = lcm(&lb, d),
        }
    }
    (g.map_or(gb, BigInt::from), l.map_or(lb, BigInt::from))
}

/// `x · f / g` for integers where `g` divides `x · f` exactly.
pub(crate) fn mul_div_exact(x: &BigInt, f: &BigInt, g: &BigInt) -> BigInt {
    if let (Some(a), Some(b), Some(c)) = (x.to_i64(), f.to_i64(), g.to_i64()) {
        let p = i128::from(a) * i128::from(b);
        return BigInt::from(p / i128::from(c));
    }
    let p = if f.is_one() { x.clone() } else { x * f };
    if g.is_one() { p } else { p / g }
}

/// A rational from a numerator and a positive denominator that are
/// already coprime.
fn q_raw(n: i128, d: i128) -> Q {
    Q::new_raw(BigInt::from(n), BigInt::from(d))
}

/// `n / d` in lowest terms from `i128` parts (`d` non-zero).
fn q_reduce(n: i128, d: i128) -> Q {
    let (n, d) = if d < 0 { (-n, -d) } else { (n, d) };
    let g = gcd_u128(n.unsigned_abs(), d as u128) as i128;
    if g > 1 { q_raw(n / g, d / g) } else { q_raw(n, d) }
}

/// The parts of a rational when both fit in an `i64`.
fn small(q: &Q) -> Option<(i64, i64)> {
    Some((q.numer().to_i64()?, q.denom().to_i64()?))
}

/// `a · b`, with a word-size fast path.
pub(crate) fn q_mul(a: &Q, b: &Q) -> Q {
    if let (Some((an, ad)), Some((bn, bd))) = (small(a), small(b)) {
        if an == 0 || bn == 0 {
            return Q::zero();
        }
        // Cross-cancel: (an/g1)(bn/g2) / ((ad/g2)(bd/g1)) is in lowest terms.
        let g1 = gcd_u64(an.unsigned_abs(), bd as u64) as i64;
        let g2 = gcd_u64(bn.unsigned_abs(), ad as u64) as i64;
        let n = i128::from(an / g1) * i128::from(bn / g2);
        let d = i128::from(ad / g2) * i128::from(bd / g1);
        return q_raw(n, d);
    }
    a * b
}

/// `a + b`, with a word-size fast path.
pub(crate) fn q_add(a: &Q, b: &Q) -> Q {
    if let (Some((an, ad)), Some((bn, bd))) = (small(a), small(b)) {
        if ad == 1 && bd == 1 {
            return q_raw(i128::from(an) + i128::from(bn), 1);
        }
        let n = i128::from(an) * i128::from(bd) + i128::from(bn) * i128::from(ad);
        return q_reduce(n, i128::from(ad) * i128::from(bd));
    }
    a + b
}

/// `a - b`, with a word-size fast path.
pub(crate) fn q_sub(a: &Q, b: &Q) -> Q {
    if let (Some((an, ad)), Some((bn, bd))) = (small(a), small(b)) {
        if ad == 1 && bd == 1 {
            return q_raw(i128::from(an) - i128::from(bn), 1);
        }
        let n = i128::from(an) * i128::from(bd) - i128::from(bn) * i128::from(ad);
        return q_reduce(n, i128::from(ad) * i128::from(bd));
    }
    a - b
}

/// `a / b` (`b` non-zero), with a word-size fast path.
pub(crate) fn q_div(a: &Q, b: &Q) -> Q {
    q_mul(a, &b.recip())
}

/// `n / d` in lowest terms (`d` non-zero), with a word-size fast path.
pub(crate) fn q_new(n: BigInt, d: BigInt) -> Q {
    if let (Some(x), Some(y)) = (n.to_i64(), d.to_i64()) {
        return q_reduce(i128::from(x), i128::from(y));
    }
    Q::new(n, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn word_and_big_paths_agree() {
        assert_eq!(gcd_u64(12, 18), 6);
        assert_eq!(gcd_u64(0, 7), 7);
        let big: BigInt = num_traits::Pow::pow(BigInt::from(3), 50u32) * 4;
        let xs = [BigInt::from(12), big.clone(), BigInt::from(-30)];
        assert_eq!(content(&xs), BigInt::from(6));
        let xs = [big.clone() * 5, big.clone() * 7];
        assert_eq!(content(&xs), big);
        let qs = [Q::new(6.into(), 5.into()), Q::new(big.clone() * 3, 7.into())];
        let (g, l) = content_parts(qs.iter());
        assert_eq!((g, l), (BigInt::from(6), BigInt::from(35)));
    }

    #[test]
    fn rational_fast_paths_match_num_rational() {
        let qs: Vec<Q> = [(3, 4), (-5, 6), (0, 1), (7, 1), (i64::MAX, 3), (-2, i64::MAX)]
            .iter()
            .map(|&(n, d)| Q::new(BigInt::from(n), BigInt::from(d)))
            .collect();
        for a in &qs {
            for b in &qs {
                assert_eq!(q_mul(a, b), a * b);
                assert_eq!(q_add(a, b), a + b);
                assert_eq!(q_sub(a, b), a - b);
            }
        }
        assert_eq!(
            q_new(BigInt::from(6), BigInt::from(-4)),
            Q::new(BigInt::from(-3), BigInt::from(2))
        );
    }
}
