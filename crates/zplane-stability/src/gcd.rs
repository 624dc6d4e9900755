//! Lehmer's gcd for big integers, and rationals reduced through it.
//!
//! `num-bigint`'s gcd is Stein's binary algorithm: one pass over the whole
//! number per bit removed. Lehmer's algorithm (Knuth, *TAOCP* vol. 2, 4.5.2,
//! Algorithm L, here with 126-bit leading parts) runs Euclid's quotients on
//! the leading bits in machine words and applies about 60 of those bits to
//! the full numbers in one pass of a 2×2 cofactor matrix. The matrix is a
//! product of `[[0, 1], [1, -q]]`, so it is unimodular and the gcd is kept
//! whatever the quotients are; Knuth's test `(x + A)/(y + C) = (x + B)/(y + D)`
//! only makes them Euclid's own, so that every pass shrinks the numbers.
//!
//! The exact tables reduce each displayed rational once through [`reduced`],
//! instead of after every operation.

use num_bigint::{BigInt, BigUint, Sign};
use num_integer::Integer;
use num_traits::{One, Signed, Zero};
use zplane_poly::Q;

/// Little-endian 64-bit limbs, without trailing zeros.
fn limbs(x: &BigUint) -> Vec<u64> {
    x.to_u64_digits()
}

fn from_limbs(v: &[u64]) -> BigUint {
    let mut d = Vec::with_capacity(2 * v.len());
    for &w in v {
        d.push(w as u32);
        d.push((w >> 32) as u32);
    }
    BigUint::new(d)
}

fn trim(v: &mut Vec<u64>) {
    while v.last() == Some(&0) {
        v.pop();
    }
}

fn bit_len(v: &[u64]) -> u64 {
    match v.last() {
        None => 0,
        Some(&t) => 64 * (v.len() as u64 - 1) + u64::from(64 - t.leading_zeros()),
    }
}

/// The 128 bits of `v` starting at bit `shift` (zeros past the end).
fn bits_at(v: &[u64], shift: u64) -> u128 {
    let (i, s) = ((shift / 64) as usize, (shift % 64) as u32);
    let w = |k: usize| -> u128 { u128::from(v.get(k).copied().unwrap_or(0)) };
    let lo = w(i) | (w(i + 1) << 64);
    if s == 0 { lo } else { (lo >> s) | (w(i + 2) << (128 - s)) }
}

fn cmp_limbs(a: &[u64], b: &[u64]) -> std::cmp::Ordering {
    a.len().cmp(&b.len()).then_with(|| a.iter().rev().cmp(b.iter().rev()))
}

/// `|x a + y b|` for cofactors `|x|, |y| < 2^62`.
fn lin_comb(a: &[u64], b: &[u64], x: i128, y: i128) -> Vec<u64> {
    let n = a.len().max(b.len());
    let mut out = Vec::with_capacity(n + 1);
    let mut carry: i128 = 0;
    for i in 0..n {
        let ai = i128::from(a.get(i).copied().unwrap_or(0));
        let bi = i128::from(b.get(i).copied().unwrap_or(0));
        // |x ai| + |y bi| < 2^127 - 2^64 when the cofactors have opposite
        // signs or one is small; with |carry| < 2^63 the sum fits.
        let t = x * ai + y * bi + carry;
        out.push(t as u64);
        carry = t >> 64;
    }
    if carry >= 0 {
        out.push(carry as u64);
        trim(&mut out);
        out
    } else {
        // A negative result (a cofactor guess past Euclid's quotient): its
        // magnitude is the two's complement of the limbs.
        let mut borrow = true;
        for w in out.iter_mut() {
            let (v, b) = (!*w).overflowing_add(u64::from(borrow));
            *w = v;
            borrow = b;
        }
        trim(&mut out);
        out
    }
}

/// The cofactors `(A, B, C, D)` of Knuth's Algorithm L on the leading parts
/// `x >= y` (both below `2^126`), with every cofactor below `2^62`.
fn lehmer_matrix(mut x: i128, mut y: i128) -> (i128, i128, i128, i128) {
    const LIM: i128 = 1 << 62;
    // Most quotients are small: subtract rather than divide (128-bit
    // division is a library call).
    fn quot(n: i128, d: i128) -> i128 {
        if n >> 3 < d {
            let (mut q, mut r) = (0, n);
            while r >= d {
                r -= d;
                q += 1;
            }
            q
        } else {
            n / d
        }
    }
    let (mut a, mut b, mut c, mut d) = (1i128, 0i128, 0i128, 1i128);
    loop {
        if y + c <= 0 || y + d <= 0 {
            break;
        }
        let q = quot(x + a, y + c);
        if q != quot(x + b, y + d) {
            break;
        }
        let (Some(qc), Some(qd), Some(qy)) = (q.checked_mul(c), q.checked_mul(d), q.checked_mul(y))
        else {
            break;
        };
        let (nc, nd) = (a - qc, b - qd);
        if nc.abs() >= LIM || nd.abs() >= LIM {
            break;
        }
        (a, b, c, d) = (c, d, nc, nd);
        (x, y) = (y, x - qy);
    }
    (a, b, c, d)
}

/// Stein's binary gcd of two words (`b != 0`), in 64-bit arithmetic once both fit.
fn binary_gcd(mut a: u128, mut b: u128) -> u128 {
    if a == 0 {
        return b;
    }
    let shift = (a | b).trailing_zeros();
    a >>= a.trailing_zeros();
    b >>= b.trailing_zeros();
    while a != b && (a >> 64 != 0 || b >> 64 != 0) {
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        b -= a;
        b >>= b.trailing_zeros();
    }
    if a == b {
        return a << shift;
    }
    let (mut x, mut y) = (a as u64, b as u64);
    while x != y {
        if x > y {
            std::mem::swap(&mut x, &mut y);
        }
        y -= x;
        y >>= y.trailing_zeros();
    }
    u128::from(x) << shift
}

/// `gcd(a, b)` of magnitudes.
fn gcd_biguint(a: &BigUint, b: &BigUint) -> BigUint {
    let (mut a, mut b) = (limbs(a), limbs(b));
    if cmp_limbs(&a, &b).is_lt() {
        std::mem::swap(&mut a, &mut b);
    }
    loop {
        if b.is_empty() {
            return from_limbs(&a);
        }
        if a.len() <= 2 {
            let w =
                |v: &[u64]| u128::from(v[0]) | (u128::from(v.get(1).copied().unwrap_or(0)) << 64);
            let g = binary_gcd(w(&a), w(&b));
            return from_limbs(&[g as u64, (g >> 64) as u64]);
        }
        let la = bit_len(&a);
        let shift = la.saturating_sub(126);
        let (x, y) = (bits_at(&a, shift) as i128, bits_at(&b, shift) as i128);
        let (ca, cb, cc, cd) =
            if la - bit_len(&b) < 62 { lehmer_matrix(x, y) } else { (1, 0, 0, 1) };
        if cb == 0 {
            // No quotient fits the leading parts (b much shorter than a):
            // one full division step.
            let r = from_limbs(&a) % from_limbs(&b);
            a = std::mem::replace(&mut b, limbs(&r));
        } else {
            let na = lin_comb(&a, &b, ca, cb);
            let nb = lin_comb(&a, &b, cc, cd);
            a = na;
            b = nb;
            if cmp_limbs(&a, &b).is_lt() {
                std::mem::swap(&mut a, &mut b);
            }
        }
    }
}

/// `gcd(a, b) >= 0`, with `gcd(0, 0) = 0`.
pub(crate) fn gcd(a: &BigInt, b: &BigInt) -> BigInt {
    BigInt::from_biguint(Sign::Plus, gcd_biguint(a.magnitude(), b.magnitude()))
}

/// The content `gcd` of a row (zero for a zero row), stopping at 1.
pub(crate) fn content<'a>(row: impl IntoIterator<Item = &'a BigInt>) -> BigInt {
    let mut g = BigInt::zero();
    for x in row {
        if !x.is_zero() {
            g = gcd(&g, x);
            if g.is_one() {
                break;
            }
        }
    }
    g
}

/// Divides a row by its content and returns the content (zero for a zero
/// row, one when nothing was divided).
///
/// The candidate is the gcd of the two shortest entries (the content divides
/// it, and short numbers are the cheap ones); each entry is divided by it,
/// and a non-zero remainder lowers the candidate to `gcd(candidate,
/// remainder)` and rescales the quotients already taken. One division per
/// entry, where dividing by a content computed first needs two.
pub(crate) fn divide_out_content(row: &mut [BigInt]) -> BigInt {
    let mut idx: Vec<usize> = (0..row.len()).filter(|&i| !row[i].is_zero()).collect();
    if idx.is_empty() {
        return BigInt::zero();
    }
    idx.sort_by_key(|&i| row[i].bits());
    let mut g = match idx.get(1) {
        Some(&j) => gcd(&row[idx[0]], &row[j]),
        None => row[idx[0]].abs(),
    };
    if g.is_one() {
        return g;
    }
    let mut done: Vec<usize> = Vec::with_capacity(row.len());
    for i in 0..row.len() {
        if row[i].is_zero() {
            continue;
        }
        let (q, r) = row[i].div_rem(&g);
        if r.is_zero() {
            row[i] = q;
        } else {
            let g2 = gcd(&g, &r);
            let f = &g / &g2;
            for &j in &done {
                row[j] *= &f;
            }
            g = g2;
            if g.is_one() {
                return g;
            }
            // g2 divides g and the remainder, so it divides the entry.
            row[i] = &row[i] / &g;
        }
        done.push(i);
    }
    g
}

/// `n / d` in lowest terms (`d != 0`), reduced by Lehmer's gcd.
pub(crate) fn reduced(n: BigInt, d: BigInt) -> Q {
    debug_assert!(!d.is_zero());
    if n.is_zero() {
        return Q::new_raw(n, BigInt::one());
    }
    let g = gcd(&n, &d);
    let (n, d) = if g.is_one() { (n, d) } else { (n / &g, d / &g) };
    if d.sign() == Sign::Minus { Q::new_raw(-n, -d) } else { Q::new_raw(n, d) }
}

/// The primitive integer multiple `c x`, `c > 0`, of a rational row, and `c`.
pub(crate) fn primitive_row(row: &[Q]) -> (Vec<BigInt>, Q) {
    // lcm of the denominators, through the fast gcd.
    let mut l = BigInt::one();
    for x in row {
        let d = x.denom();
        if !d.is_one() {
            let g = gcd(&l, d);
            l = &l * (d / &g);
        }
    }
    let ints: Vec<BigInt> = row.iter().map(|x| x.numer() * (&l / x.denom())).collect();
    let g = content(&ints);
    if g.is_zero() || g.is_one() {
        return (ints, Q::new_raw(l, BigInt::one()));
    }
    let out = ints.into_iter().map(|x| x / &g).collect();
    (out, reduced(l, g))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn big(digits: &[u64], neg: bool) -> BigInt {
        let m = from_limbs(digits);
        BigInt::from_biguint(if neg { Sign::Minus } else { Sign::Plus }, m)
    }

    #[test]
    fn small_and_edge_cases() {
        let i = |n: i64| BigInt::from(n);
        assert_eq!(gcd(&i(0), &i(0)), i(0));
        assert_eq!(gcd(&i(0), &i(-12)), i(12));
        assert_eq!(gcd(&i(-18), &i(12)), i(6));
        // Fibonacci neighbours: the worst case of Euclid, many small quotients.
        let (mut a, mut b) = (BigInt::one(), BigInt::one());
        for _ in 0..2000 {
            (a, b) = (&a + &b, a);
        }
        assert_eq!(gcd(&a, &b), BigInt::one());
        let f = BigInt::from(3u32).pow(500);
        assert_eq!(gcd(&(&a * &f), &(&b * &f)), f);
        assert_eq!(reduced(i(6), i(-4)).to_string(), "-3/2");
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]
        // The reference is num-integer's (binary) gcd.
        #[test]
        fn agrees_with_binary_gcd(
            a in prop::collection::vec(any::<u64>(), 0..12),
            b in prop::collection::vec(any::<u64>(), 0..12),
            c in prop::collection::vec(any::<u64>(), 0..6),
            na in any::<bool>(),
            nb in any::<bool>(),
        ) {
            let c = big(&c, false) + 1;
            let (x, y) = (big(&a, na) * &c, big(&b, nb) * &c);
            prop_assert_eq!(gcd(&x, &y), x.gcd(&y));
            // Dividing out the content leaves a primitive row, the same multiple.
            let z = &x + &y;
            let mut row = vec![x.clone(), BigInt::zero(), y.clone(), z.clone()];
            let g = divide_out_content(&mut row);
            let want = x.gcd(&y);
            prop_assert_eq!(&g, &want);
            if !want.is_zero() {
                prop_assert_eq!(&row[0] * &g, x);
                prop_assert_eq!(&row[3] * &g, z);
            }
        }
    }
}
