//! The big-integer gcd of the workspace: Lehmer's algorithm, word-size
//! fast paths, contents of rows and rationals reduced through it.
//!
//! `num-bigint`'s gcd is Stein's binary algorithm: one pass over the whole
//! number per bit removed. Lehmer's algorithm (Knuth, *TAOCP* vol. 2, 4.5.2,
//! Algorithm L, here with 62-bit leading parts) runs Euclid's quotients on
//! the leading bits in machine words and applies about 30 of those bits to
//! the full numbers in one in-place pass of a 2×2 cofactor matrix. The matrix is a
//! product of `[[0, 1], [1, -q]]`, so it is unimodular and the gcd is kept
//! whatever the quotients are; Knuth's test `(x + A)/(y + C) = (x + B)/(y + D)`
//! only makes them Euclid's own, so that every pass shrinks the numbers.
//! Operands that fit a machine word take Stein's binary gcd on the word.
//!
//! Every result is exact (no probabilistic step); the tests check it against
//! `num-integer`'s binary gcd on random operands of up to 40 limbs and on
//! Fibonacci neighbours, Euclid's worst case.
//!
//! Exact tables reduce each displayed rational once through [`reduced`]
//! instead of after every operation; [`content`] and [`divide_out_content`]
//! make integer rows primitive. [`square_split`] takes the square part out of
//! an integer exactly, for the closed forms of square roots.

use crate::coeff::Q;
use num_bigint::{BigInt, BigUint, Sign};
use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};

fn from_limbs(v: &[u64]) -> BigUint {
    match v {
        [] => BigUint::zero(),
        [w] => BigUint::from(*w),
        _ => {
            let mut d = Vec::with_capacity(2 * v.len());
            for &w in v {
                d.push(w as u32);
                d.push((w >> 32) as u32);
            }
            BigUint::new(d)
        }
    }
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

/// The 64 bits of `v` starting at bit `shift` (zeros past the end).
fn bits_at(v: &[u64], shift: u64) -> u64 {
    let (i, s) = ((shift / 64) as usize, (shift % 64) as u32);
    let w = |k: usize| v.get(k).copied().unwrap_or(0);
    if s == 0 { w(i) } else { (w(i) >> s) | (w(i + 1) << (64 - s)) }
}

fn cmp_limbs(a: &[u64], b: &[u64]) -> std::cmp::Ordering {
    a.len().cmp(&b.len()).then_with(|| a.iter().rev().cmp(b.iter().rev()))
}

/// Bits of the leading parts Lehmer's quotients run on: with `x, y < 2^62`
/// the sums `x + A` of Knuth's test and every cofactor fit an `i64`.
const WINDOW: u64 = 62;

/// `n / d` for `0 <= n`, `0 < d`: most of Euclid's quotients are 1 or 2
/// (Gauss–Kuzmin: 58 %), taken by comparison before a hardware division.
fn quot(n: i64, d: i64) -> i64 {
    if n < d {
        0
    } else if n - d < d {
        1
    } else if n - d < 2 * d {
        2
    } else {
        n / d
    }
}

/// The cofactors `(A, B, C, D)` of Knuth's Algorithm L on the leading parts
/// `x >= y` (both below `2^62`): each quotient is accepted only when both
/// `(x + A)/(y + C)` and `(x + B)/(y + D)` give it, so it is a quotient of
/// Euclid on the full numbers, and the rows `(A, B)`, `(C, D)` alternate in
/// sign with magnitudes below `2^62`.
fn lehmer_matrix(mut x: i64, mut y: i64) -> (i64, i64, i64, i64) {
    const LIM: i64 = 1 << WINDOW;
    let (mut a, mut b, mut c, mut d) = (1i64, 0i64, 0i64, 1i64);
    loop {
        let (yc, yd) = (y + c, y + d);
        if yc <= 0 || yd <= 0 {
            break;
        }
        let q = quot(x + a, yc);
        // q = floor((x + B)/(y + D)) iff 0 <= (x + B) - q (y + D) < y + D.
        let r = i128::from(x + b) - i128::from(q) * i128::from(yd);
        if r < 0 || r >= i128::from(yd) {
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

/// `(a, b) <- (A a + B b, C a + D b)` in place (`b` padded to `a`'s length).
///
/// The rows of a Euclid cofactor matrix alternate in sign: `(A, B)` is
/// `(+, -)` and `(C, D)` is `(-, +)`, or the reverse (zeros allowed), so each
/// new limb is a difference of two one-word products `|u| x - |v| y` (below
/// `2^126` in magnitude) plus the running carry.
fn apply(a: &mut Vec<u64>, b: &mut Vec<u64>, m: (i64, i64, i64, i64)) {
    let (ua, ub, uc, ud) =
        (m.0.unsigned_abs(), m.1.unsigned_abs(), m.2.unsigned_abs(), m.3.unsigned_abs());
    // `na = p a - q b`, `nb = r b - s a` when (A, B) = (+, -); mirrored otherwise.
    let plus = m.0 >= 0 && m.1 <= 0;
    b.resize(a.len(), 0);
    let prod = |u: u64, x: u64| (u128::from(u) * u128::from(x)) as i128;
    let (mut ka, mut kb) = (0i128, 0i128);
    for (x, y) in a.iter_mut().zip(b.iter_mut()) {
        let (ta, tb) = if plus {
            (prod(ua, *x) - prod(ub, *y) + ka, prod(ud, *y) - prod(uc, *x) + kb)
        } else {
            (prod(ub, *y) - prod(ua, *x) + ka, prod(uc, *x) - prod(ud, *y) + kb)
        };
        *x = ta as u64;
        *y = tb as u64;
        ka = ta >> 64;
        kb = tb >> 64;
    }
    for (v, k) in [(&mut *a, ka), (&mut *b, kb)] {
        if k < 0 {
            // Not reached when every quotient is Euclid's; kept so that the
            // magnitude is right even then (the gcd is kept: the matrix is
            // unimodular).
            negate(v);
        } else if k > 0 {
            v.push(k as u64);
        }
        trim(v);
    }
}

/// The magnitude of a negative two's-complement limb vector.
fn negate(v: &mut [u64]) {
    let mut borrow = true;
    for w in v.iter_mut() {
        let (x, o) = (!*w).overflowing_add(u64::from(borrow));
        *w = x;
        borrow = o;
    }
}

/// `v mod w`, `w != 0`.
fn rem_word(v: &[u64], w: u64) -> u64 {
    let mut r = 0u64;
    for &x in v.iter().rev() {
        r = ((u128::from(r) << 64 | u128::from(x)) % u128::from(w)) as u64;
    }
    r
}

/// Stein's binary gcd on one machine word type: one body for [`gcd_u64`]
/// and [`gcd_u128`] (a generic over the word would need a trait for
/// `trailing_zeros` and the shifts; the two sizes are all that is used).
macro_rules! binary_gcd {
    ($a:expr, $b:expr) => {{
        let (mut a, mut b) = ($a, $b);
        if a == 0 || b == 0 {
            return a | b;
        }
        let shift = (a | b).trailing_zeros();
        a >>= a.trailing_zeros();
        b >>= b.trailing_zeros();
        while a != b {
            if a > b {
                std::mem::swap(&mut a, &mut b);
            }
            b -= a;
            b >>= b.trailing_zeros();
        }
        a << shift
    }};
}

/// Stein's binary gcd of two words (`gcd(0, b) = b`).
///
/// # Examples
/// ```
/// assert_eq!(zplane_poly::bigint::gcd_u64(12, 18), 6);
/// assert_eq!(zplane_poly::bigint::gcd_u64(0, 7), 7);
/// ```
#[must_use]
pub fn gcd_u64(a: u64, b: u64) -> u64 {
    binary_gcd!(a, b)
}

/// Stein's binary gcd of two double words (`gcd(0, b) = b`).
///
/// # Examples
/// ```
/// assert_eq!(zplane_poly::bigint::gcd_u128(1 << 100, 3 << 90), 1 << 90);
/// ```
#[must_use]
pub fn gcd_u128(a: u128, b: u128) -> u128 {
    binary_gcd!(a, b)
}

/// `gcd(a, b)` of magnitudes.
fn gcd_biguint(a: &BigUint, b: &BigUint) -> BigUint {
    if a.is_zero() {
        return b.clone();
    }
    if b.is_zero() {
        return a.clone();
    }
    let (mut a, mut b) = (a.to_u64_digits(), b.to_u64_digits());
    if cmp_limbs(&a, &b).is_lt() {
        std::mem::swap(&mut a, &mut b);
    }
    loop {
        // a >= b, both without leading zero limbs.
        match b.len() {
            0 => return from_limbs(&a),
            1 => return BigUint::from(gcd_u64(b[0], rem_word(&a, b[0]))),
            _ => {}
        }
        let la = bit_len(&a);
        let shift = la - WINDOW; // la > 64: b has two limbs
        let m = if la - bit_len(&b) < WINDOW / 2 {
            lehmer_matrix(bits_at(&a, shift) as i64, bits_at(&b, shift) as i64)
        } else {
            (1, 0, 0, 1)
        };
        if m.1 == 0 {
            // No quotient fits the leading parts (b much shorter than a):
            // one full division step.
            let r = from_limbs(&a) % from_limbs(&b);
            a = std::mem::replace(&mut b, r.to_u64_digits());
        } else {
            apply(&mut a, &mut b, m);
            if cmp_limbs(&a, &b).is_lt() {
                std::mem::swap(&mut a, &mut b);
            }
        }
    }
}

/// `gcd(a, b) >= 0`, with `gcd(0, 0) = 0`, by Lehmer's algorithm (word
/// operands by Stein's).
///
/// # Examples
/// ```
/// use zplane_poly::{bigint::gcd, BigInt};
/// let f = BigInt::from(3u32).pow(200);
/// assert_eq!(gcd(&(&f * 10), &(&f * -4)), &f * 2);
/// assert_eq!(gcd(&BigInt::from(0), &BigInt::from(0)), BigInt::from(0));
/// ```
#[must_use]
pub fn gcd(a: &BigInt, b: &BigInt) -> BigInt {
    let (ma, mb) = (a.magnitude(), b.magnitude());
    if let (Some(x), Some(y)) = (ma.to_u64(), mb.to_u64()) {
        return BigInt::from(gcd_u64(x, y));
    }
    BigInt::from_biguint(Sign::Plus, gcd_biguint(ma, mb))
}

/// `lcm(a, b) >= 0`, zero when either is zero.
///
/// # Examples
/// ```
/// use zplane_poly::{bigint::lcm, BigInt};
/// assert_eq!(lcm(&BigInt::from(-4), &BigInt::from(6)), BigInt::from(12));
/// ```
#[must_use]
pub fn lcm(a: &BigInt, b: &BigInt) -> BigInt {
    if a.is_zero() || b.is_zero() {
        return BigInt::zero();
    }
    let g = gcd(a, b);
    (a / &g * b).abs()
}

/// The content `gcd` of a row (non-negative, zero for a zero row), stopping
/// at 1; in a word while the entries fit one.
///
/// # Examples
/// ```
/// use zplane_poly::{bigint::content, BigInt};
/// let row = [BigInt::from(12), BigInt::from(0), BigInt::from(-30)];
/// assert_eq!(content(&row), BigInt::from(6));
/// ```
#[must_use]
pub fn content<'a>(row: impl IntoIterator<Item = &'a BigInt>) -> BigInt {
    let mut w = 0u64;
    let mut it = row.into_iter();
    for x in it.by_ref() {
        match x.magnitude().to_u64() {
            Some(v) => {
                w = gcd_u64(w, v);
                if w == 1 {
                    return BigInt::one();
                }
            }
            None => {
                let mut g = gcd(&BigInt::from(w), x);
                for y in it {
                    if g.is_one() {
                        break;
                    }
                    if !y.is_zero() {
                        g = gcd(&g, y);
                    }
                }
                return g;
            }
        }
    }
    BigInt::from(w)
}

/// Divides a row by its content and returns the content (zero for a zero
/// row, one when nothing was divided).
///
/// # Examples
/// ```
/// use zplane_poly::{bigint::divide_out_content, BigInt};
/// let mut row = [BigInt::from(12), BigInt::from(-18), BigInt::from(0)];
/// assert_eq!(divide_out_content(&mut row), BigInt::from(6));
/// assert_eq!(row, [BigInt::from(2), BigInt::from(-3), BigInt::from(0)]);
/// ```
///
/// The candidate is the gcd of the two shortest entries (the content divides
/// it, and short numbers are the cheap ones); each entry is divided by it,
/// and a non-zero remainder lowers the candidate to `gcd(candidate,
/// remainder)` and rescales the quotients already taken. One division per
/// entry, where dividing by a content computed first needs two.
pub fn divide_out_content(row: &mut [BigInt]) -> BigInt {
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
///
/// # Panics
/// In debug builds, for `d = 0` (a caller's bug: the value is undefined).
///
/// # Examples
/// ```
/// use zplane_poly::{bigint::reduced, BigInt};
/// assert_eq!(reduced(BigInt::from(6), BigInt::from(-4)).to_string(), "-3/2");
/// ```
#[must_use]
pub fn reduced(n: BigInt, d: BigInt) -> Q {
    debug_assert!(!d.is_zero());
    if n.is_zero() {
        return Q::new_raw(n, BigInt::one());
    }
    let g = gcd(&n, &d);
    let (n, d) = if g.is_one() { (n, d) } else { (n / &g, d / &g) };
    if d.sign() == Sign::Minus { Q::new_raw(-n, -d) } else { Q::new_raw(n, d) }
}

/// The primitive integer multiple `c x`, `c > 0`, of a rational row, and `c`.
///
/// # Examples
/// ```
/// use zplane_poly::{bigint::primitive_row, BigInt, Q};
/// let row = [Q::new(1.into(), 2.into()), Q::new((-3).into(), 4.into())];
/// let (ints, c) = primitive_row(&row);
/// assert_eq!(ints, [BigInt::from(2), BigInt::from(-3)]);
/// assert_eq!(c, Q::from_integer(4.into()));
/// ```
#[must_use]
pub fn primitive_row(row: &[Q]) -> (Vec<BigInt>, Q) {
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

/// The bound of trial division in [`square_split`] for the part of a number
/// that does not fit 64 bits.
///
/// ```
/// use zplane_poly::bigint::{SQUARE_TRIAL_BOUND, square_split};
/// use zplane_poly::BigInt;
/// let q = BigInt::from((1u64 << 61) - 1); // a Mersenne prime
/// let r = BigInt::from((1u64 << 31) - 1); // a Mersenne prime above the bound
/// assert!(r > BigInt::from(SQUARE_TRIAL_BOUND));
/// // 3 q^2: the 3 by trial division, q^2 by the exact square test.
/// let s = square_split(&(BigInt::from(3) * &q * &q));
/// assert_eq!((s.root, s.free, s.square_free), (q.clone(), BigInt::from(3), true));
/// // r q^2 is wider than 64 bits, has no factor up to the bound and is not
/// // a square: it is kept whole, and not certified square-free.
/// let s = square_split(&(&r * &q * &q));
/// assert_eq!((s.root, s.free, s.square_free), (BigInt::from(1), &r * &q * &q, false));
/// ```
pub const SQUARE_TRIAL_BOUND: u64 = 1 << 16;

/// `n = root^2 · free`: the square part of an integer taken out, exactly.
///
/// See [`square_split`].
///
/// # Examples
/// ```
/// use zplane_poly::bigint::square_split;
/// use zplane_poly::BigInt;
/// // 72 = 6^2 · 2.
/// let s = square_split(&BigInt::from(72));
/// assert_eq!((s.root, s.free, s.square_free), (BigInt::from(6), BigInt::from(2), true));
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SquareSplit {
    /// The root of the square part taken out, `>= 0` (`0` for `n = 0`).
    pub root: BigInt,
    /// What is left under the root, with the sign of `n` (`1` for `n = 0`).
    pub free: BigInt,
    /// Whether `free` is certified square-free (no square of a prime divides
    /// it). `false` only for a leftover above 2^64 with no prime factor up
    /// to [`SQUARE_TRIAL_BOUND`] that is not a square itself: it stays
    /// whole in `free`, where a square of a larger prime may remain.
    pub square_free: bool,
}

/// `n = root^2 · free` with the square part of `n` taken out, exactly:
/// trial division by 2, 3 and `6k ± 1` while the unfactored part is wider
/// than 64 bits (up to [`SQUARE_TRIAL_BOUND`]), then, once it fits 64 bits,
/// trial division up to its cube root and an exact square test (whatever
/// is left after the cube root is 1, a prime, a prime squared or a product
/// of two distinct primes); a wider leftover is tested for being a square
/// and else kept whole (see [`SquareSplit::square_free`]). Nothing is
/// approximated: `root^2 · free = n` always.
///
/// Time is bounded: at most [`SQUARE_TRIAL_BOUND`]/3 divisions of the wide
/// number by a word, then at most about 900 000 word divisions (the cube
/// root of 2^64 is 2 642 245), and one integer square root.
///
/// # Examples
/// `2 · 10^40 = (2^20 · 5^20)^2 · 2`: the discriminant of
/// `z^2 - 2z + 1 - 2·10^-40` times its denominator, whose roots are
/// `1 ± sqrt(2)·10^-20`.
/// ```
/// use zplane_poly::bigint::square_split;
/// use zplane_poly::BigInt;
/// let n = BigInt::from(2) * BigInt::from(10).pow(40);
/// let s = square_split(&n);
/// assert_eq!((s.root, s.free, s.square_free), (BigInt::from(10).pow(20), BigInt::from(2), true));
/// // The sign stays with the free part: -12 = 2^2 · (-3).
/// assert_eq!(square_split(&BigInt::from(-12)).free, BigInt::from(-3));
/// ```
#[must_use]
pub fn square_split(n: &BigInt) -> SquareSplit {
    let sign = if n.is_negative() { -BigInt::one() } else { BigInt::one() };
    let mut m = n.magnitude().clone();
    if m.is_zero() {
        return SquareSplit { root: BigInt::zero(), free: BigInt::one(), square_free: true };
    }
    let (mut root, mut free) = (BigUint::one(), BigUint::one());
    let mut k = 2u64;
    while m.bits() > 64 && k <= SQUARE_TRIAL_BOUND {
        let mut e = 0u32;
        while (&m % k).is_zero() {
            m /= k;
            e += 1;
        }
        take_power(k, e, &mut root, &mut free);
        k = next_trial(k);
    }
    let square_free = match m.to_u64() {
        Some(w) => {
            let (r, f) = split_word(w, k);
            root *= r;
            free *= f;
            true
        }
        None => {
            let s = m.sqrt();
            if &s * &s == m {
                root *= s;
                true
            } else {
                free *= m;
                false
            }
        }
    };
    SquareSplit { root: BigInt::from(root), free: sign * BigInt::from(free), square_free }
}

/// `k^e` split as `(k^(e/2))^2 · k^(e mod 2)` into `root` and `free`.
fn take_power(k: u64, e: u32, root: &mut BigUint, free: &mut BigUint) {
    if e >= 2 {
        *root *= BigUint::from(k).pow(e / 2);
    }
    if e % 2 == 1 {
        *free *= k;
    }
}

/// The trial divisors 2, 3, 5, 7, 11, 13, …: 2, 3 and then `6j ± 1`.
fn next_trial(k: u64) -> u64 {
    match k {
        2 => 3,
        3 => 5,
        _ if k % 6 == 5 => k + 2,
        _ => k + 4,
    }
}

/// [`square_split`] of a word `w` with no prime factor below `k` (a value
/// of [`next_trial`]): `(root, free)` with `w = root^2 · free`, `free`
/// square-free.
fn split_word(mut w: u64, mut k: u64) -> (BigUint, BigUint) {
    let (mut root, mut free) = (BigUint::one(), BigUint::one());
    // w has no prime factor below k; once k^3 > w it has at most two.
    while u128::from(k).pow(3) <= u128::from(w) {
        let mut e = 0u32;
        while w % k == 0 {
            w /= k;
            e += 1;
        }
        take_power(k, e, &mut root, &mut free);
        k = next_trial(k);
    }
    let s = w.isqrt();
    if s * s == w {
        root *= s;
    } else {
        free *= w;
    }
    (root, free)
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
        // Word paths against the binary gcd of num-integer.
        for (a, b) in [(0u64, 0u64), (0, 5), (48, 180), (u64::MAX, u64::MAX - 1), (1 << 63, 6)] {
            assert_eq!(BigInt::from(gcd_u64(a, b)), BigInt::from(a).gcd(&BigInt::from(b)));
            let (x, y) = (u128::from(a) << 40, (u128::from(b) * 3) << 20);
            assert_eq!(BigInt::from(gcd_u128(x, y)), BigInt::from(x).gcd(&BigInt::from(y)));
        }
        assert_eq!(lcm(&i(0), &i(3)), i(0));
        assert_eq!(lcm(&i(-6), &i(-4)), i(12));
    }

    /// Fibonacci neighbours `F_{k+1}, F_k` (all quotients 1) for every size
    /// from one to 40 limbs, times a common factor; the reference is
    /// num-integer's binary gcd.
    #[test]
    fn fibonacci_neighbours_at_every_size() {
        let (mut a, mut b) = (BigInt::one(), BigInt::one());
        let f = BigInt::from(10u32).pow(30) + 7;
        for k in 0..(40 * 64 * 100 / 69) {
            (a, b) = (&a + &b, a);
            if k % 23 == 0 {
                prop_assert_gcd(&a, &b);
                prop_assert_gcd(&(&a * &f), &(&b * &f));
                prop_assert_gcd(&(&a * &f), &(&a * &b));
            }
        }
    }

    fn prop_assert_gcd(x: &BigInt, y: &BigInt) {
        assert_eq!(gcd(x, y), x.gcd(y), "gcd({x}, {y})");
        assert_eq!(gcd(y, x), x.gcd(y), "gcd({y}, {x})");
    }

    #[test]
    fn equal_one_limb_and_powers_of_two() {
        let two = BigInt::from(2u32);
        let p = BigInt::from(1_000_000_007u64);
        for e in [0u32, 1, 63, 64, 65, 127, 128, 129, 200, 1000, 2500] {
            let x = two.pow(e);
            prop_assert_gcd(&x, &x);
            prop_assert_gcd(&x, &(&x * 3));
            prop_assert_gcd(&(&x * 3), &(two.pow(e / 2 + 1) * 9));
            prop_assert_gcd(&(&x - 1), &(&x + 1));
            prop_assert_gcd(&(&x * &p), &p);
            prop_assert_gcd(&(&x * &p + 1), &BigInt::from(u64::MAX));
            prop_assert_gcd(&(&x * &p), &(two.pow(e / 3) * &p * &p));
        }
        prop_assert_gcd(&BigInt::from(u64::MAX), &BigInt::from(u64::MAX - 1));
    }

    #[test]
    fn square_splits_of_known_factorizations() {
        // root and free from SymPy's complete factorization
        // (benches/peers/square_split_sympy.py).
        let n = |s: &str| s.parse::<BigInt>().unwrap();
        let cases = [
            ("20000000000000000000000000000000000000000", "100000000000000000000", "2", true),
            // (10^40 - 1) 10^40: 3^2 and 2^40 5^40 are squares; the two
            // factors above 2^16, 1676321 and 5964848081, multiply to less
            // than 2^64 and are found by the word path.
            (
                "99999999999999999999999999999999999999990000000000000000000000000000000000000000",
                "300000000000000000000",
                "1111111111111111111111111111111111111111",
                true,
            ),
            ("18446744073709551615", "1", "18446744073709551615", true),
            // (2^32 - 5)^2: the largest prime below 2^32, squared; the
            // word path's square test.
            ("18446744030759878681", "4294967291", "1", true),
            // (2^31 - 1)(2^32 - 5): two primes above the cube root.
            ("9223372021822390277", "1", "9223372021822390277", true),
            ("652298157320625", "225", "12884901873", true),
            ("-12", "2", "-3", true),
            ("0", "0", "1", true),
            ("1", "1", "1", true),
        ];
        for (x, root, free, certified) in cases {
            let s = square_split(&n(x));
            assert_eq!((s.root, s.free, s.square_free), (n(root), n(free), certified), "{x}");
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]
        // The reference is num-integer's (binary) gcd.
        #[test]
        fn agrees_with_binary_gcd(
            a in prop::collection::vec(any::<u64>(), 0..41),
            b in prop::collection::vec(any::<u64>(), 0..41),
            c in prop::collection::vec(any::<u64>(), 0..6),
            na in any::<bool>(),
            nb in any::<bool>(),
        ) {
            let c = big(&c, false) + 1;
            let (x, y) = (big(&a, na) * &c, big(&b, nb) * &c);
            prop_assert_eq!(gcd(&x, &y), x.gcd(&y));
            // Operands of close sizes: the Lehmer passes rather than the
            // division steps.
            let t = a.len().min(b.len());
            let (u, v) = (big(&a[..t], na) * &c, big(&b[..t], nb) * &c);
            prop_assert_eq!(gcd(&u, &v), u.gcd(&v));
            // Dividing out the content leaves a primitive row, the same multiple.
            let z = &x + &y;
            let mut row = vec![x.clone(), BigInt::zero(), y.clone(), z.clone()];
            let g = divide_out_content(&mut row);
            let want = x.gcd(&y);
            prop_assert_eq!(&g, &want);
            prop_assert_eq!(content(&[x.clone(), BigInt::zero(), y.clone(), z.clone()]), want.clone());
            prop_assert_eq!(lcm(&x, &y), x.lcm(&y));
            if !want.is_zero() {
                prop_assert_eq!(&row[0] * &g, x);
                prop_assert_eq!(&row[3] * &g, z);
            }
        }

        #[test]
        fn square_split_matches_the_exponents(e in prop::collection::vec(0u32..5, 11)) {
            // n = prod p_i^e_i over known primes (2^31 - 1, 2^32 - 5 and
            // 2^61 - 1 prime by SymPy's isprime, benches/peers/square_split_sympy.py):
            // the split is read off the exponents (root: p^(e/2), free:
            // p^(e mod 2)).
            let primes: [u64; 11] =
                [2, 3, 5, 7, 13, 65521, 65537, 1_000_003, (1 << 31) - 1, (1 << 32) - 5, (1 << 61) - 1];
            let (mut n, mut root, mut free, mut wide) =
                (BigInt::one(), BigInt::one(), BigInt::one(), BigInt::one());
            for (&p, &k) in primes.iter().zip(&e) {
                let p = BigInt::from(p);
                n *= p.pow(k);
                root *= p.pow(k / 2);
                free *= p.pow(k % 2);
                if p > BigInt::from(SQUARE_TRIAL_BOUND) {
                    wide *= p.pow(k);
                }
            }
            let s = square_split(&n);
            prop_assert_eq!(&s.root * &s.root * &s.free, n.clone());
            // Certified whenever what trial division leaves fits a word or
            // is a square; then the split is the exponents' one.
            let sq = wide.sqrt();
            if wide.bits() <= 64 || &sq * &sq == wide {
                prop_assert!(s.square_free);
            }
            if s.square_free {
                prop_assert_eq!((s.root, s.free), (root, free));
            }
        }
    }
}
