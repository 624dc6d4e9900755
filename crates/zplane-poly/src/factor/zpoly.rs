//! Dense polynomials over `Z` and over `Z/M` for a big modulus `M`, as
//! ascending `Vec<BigInt>` with no trailing zeros: the arithmetic of Hensel
//! lifting and recombination, and the workspace's one dense `Z[x]` product
//! and exact quotient (also behind `zplane-sym`'s univariate fast path).

use num_bigint::{BigInt, BigUint};
use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};

/// Drops trailing zeros.
pub(crate) fn trim(a: &mut Vec<BigInt>) {
    while a.last().is_some_and(Zero::is_zero) {
        a.pop();
    }
}

fn max_bits(c: &[BigInt]) -> u64 {
    c.iter().map(BigInt::bits).max().unwrap_or(0)
}

fn to_i64(c: &[BigInt]) -> Option<Vec<i64>> {
    c.iter().map(ToPrimitive::to_i64).collect()
}

fn to_i128(c: &[BigInt]) -> Option<Vec<i128>> {
    c.iter().map(ToPrimitive::to_i128).collect()
}

/// The product: by Kronecker substitution (both polynomials packed into one
/// integer each, one big-integer product, unpacked) when the product is
/// large, in `i128` when every partial sum fits (checked from the sizes),
/// else schoolbook over `BigInt`. Exact. Kronecker's product costs one
/// big-integer multiplication (Karatsuba/Toom-3 in `num-bigint`), so a
/// product of two degree-500 polynomials with 5000-bit coefficients takes
/// milliseconds where schoolbook takes seconds.
///
/// ```
/// use zplane_poly::BigInt;
/// use zplane_poly::factor::zpoly::mul;
/// let v = |c: &[i64]| c.iter().map(|&x| BigInt::from(x)).collect::<Vec<_>>();
/// // (1 + x)(-1 + x) = -1 + x^2
/// assert_eq!(mul(&v(&[1, 1]), &v(&[-1, 1])), v(&[-1, 0, 1]));
/// ```
pub fn mul(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    if a.len().min(b.len()) >= KRONECKER_MIN_LEN {
        return mul_kronecker(a, b);
    }
    let n = a.len() + b.len() - 1;
    let len_bits = 64 - u64::from((a.len().min(b.len()) as u64).leading_zeros());
    // Every partial sum is bounded by min(len) · max|a| · max|b|.
    if max_bits(a) + max_bits(b) + len_bits < 126 {
        if let (Some(x), Some(y)) = (to_i128(a), to_i128(b)) {
            let mut c = vec![0i128; n];
            for (i, &xi) in x.iter().enumerate() {
                if xi == 0 {
                    continue;
                }
                for (j, &yj) in y.iter().enumerate() {
                    c[i + j] += xi * yj;
                }
            }
            let mut out: Vec<BigInt> = c.into_iter().map(BigInt::from).collect();
            trim(&mut out);
            return out;
        }
    }
    let mut c = vec![BigInt::zero(); n];
    for (i, x) in a.iter().enumerate() {
        if x.is_zero() {
            continue;
        }
        for (j, y) in b.iter().enumerate() {
            c[i + j] += x * y;
        }
    }
    trim(&mut c);
    c
}

/// Below this length (of the shorter factor) schoolbook is faster.
const KRONECKER_MIN_LEN: usize = 8;

/// Kronecker substitution: each coefficient gets a slot of whole 32-bit
/// digits wide enough for any coefficient of the product and its sign, so
/// packing and unpacking are slicing. A signed polynomial packs as the
/// difference of its positive and negative parts; the product's digits are
/// read back in the balanced base `B = 2^(32 slot)` (digits in `[-B/2,
/// B/2)`, unique, and every product coefficient is below `B/2` in modulus).
fn mul_kronecker(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
    let bits = |v: &[BigInt]| v.iter().map(BigInt::bits).max().unwrap_or(0);
    let terms = a.len().min(b.len()) as u64;
    // |c_k| ≤ terms · 2^bits(a) · 2^bits(b) < 2^(slot_bits - 1).
    let slot_bits = bits(a) + bits(b) + 64 - u64::from(terms.leading_zeros()) + 1;
    let slot = slot_bits.div_ceil(32) as usize;
    let pack = |v: &[BigInt]| -> BigInt {
        let mut pos = vec![0u32; v.len() * slot];
        let mut neg: Vec<u32> = Vec::new();
        for (i, c) in v.iter().enumerate() {
            let (sign, d) = c.to_u32_digits();
            let target = if sign == num_bigint::Sign::Minus {
                if neg.is_empty() {
                    neg = vec![0u32; v.len() * slot];
                }
                &mut neg
            } else {
                &mut pos
            };
            target[i * slot..i * slot + d.len()].copy_from_slice(&d);
        }
        BigInt::from(BigUint::new(pos)) - BigInt::from(BigUint::new(neg))
    };
    let prod = pack(a) * pack(b);
    let (sign, digits) = prod.to_u32_digits();
    let negative = sign == num_bigint::Sign::Minus;
    let base = BigInt::one() << (32 * slot);
    let half = BigInt::one() << (32 * slot - 1);
    let n = a.len() + b.len() - 1;
    let mut carry = false;
    let mut c: Vec<BigInt> = (0..n)
        .map(|i| {
            let lo = (i * slot).min(digits.len());
            let hi = ((i + 1) * slot).min(digits.len());
            let mut t = BigInt::from(BigUint::from_slice(&digits[lo..hi]));
            if carry {
                t += 1;
            }
            carry = t >= half;
            if carry {
                t -= &base;
            }
            if negative { -t } else { t }
        })
        .collect();
    trim(&mut c);
    c
}

/// `a + b`.
pub(crate) fn add(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
    let (long, short) = if a.len() >= b.len() { (a, b) } else { (b, a) };
    let mut c = long.to_vec();
    for (x, y) in c.iter_mut().zip(short) {
        *x += y;
    }
    trim(&mut c);
    c
}

/// `a - b`.
pub(crate) fn sub(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
    let mut c = a.to_vec();
    if c.len() < b.len() {
        c.resize(b.len(), BigInt::zero());
    }
    for (x, y) in c.iter_mut().zip(b) {
        *x -= y;
    }
    trim(&mut c);
    c
}

/// Every coefficient reduced to `0..m`.
pub(crate) fn reduce(a: &[BigInt], m: &BigInt) -> Vec<BigInt> {
    let mut c: Vec<BigInt> = a.iter().map(|x| x.mod_floor(m)).collect();
    trim(&mut c);
    c
}

/// The product reduced modulo `m`.
pub(crate) fn mul_mod(a: &[BigInt], b: &[BigInt], m: &BigInt) -> Vec<BigInt> {
    reduce(&mul(a, b), m)
}

/// Quotient and remainder of `a / b` modulo `m`, for `b` whose leading
/// coefficient is a unit modulo `m` with inverse `binv`.
pub(crate) fn divrem_mod(
    a: &[BigInt],
    b: &[BigInt],
    binv: &BigInt,
    m: &BigInt,
) -> (Vec<BigInt>, Vec<BigInt>) {
    let mut r = reduce(a, m);
    if r.len() < b.len() {
        return (Vec::new(), r);
    }
    let db = b.len() - 1;
    let mut q = vec![BigInt::zero(); r.len() - db];
    // The lower coefficients are reduced only once at the end: each takes at
    // most `deg q + 1` products below `m^2`, and only the top one is read.
    for k in (0..q.len()).rev() {
        let t = (r[k + db].mod_floor(m) * binv).mod_floor(m);
        if !t.is_zero() {
            for j in 0..db {
                r[k + j] -= &t * &b[j];
            }
        }
        q[k] = t;
    }
    r.truncate(db);
    let mut r = reduce(&r, m);
    trim(&mut r);
    trim(&mut q);
    (q, r)
}

/// The inverse of `a` modulo `m` (`gcd(a, m) = 1`).
pub(crate) fn inv_mod(a: &BigInt, m: &BigInt) -> BigInt {
    let e = a.mod_floor(m).extended_gcd(m);
    e.x.mod_floor(m)
}

/// The symmetric residue of `x` modulo `m`: in `(-m/2, m/2]`.
pub(crate) fn symmetric(x: &BigInt, m: &BigInt, half: &BigInt) -> BigInt {
    let r = x.mod_floor(m);
    if &r > half { r - m } else { r }
}

/// The content (gcd of the coefficients, positive; zero for the zero polynomial).
pub(crate) fn content(a: &[BigInt]) -> BigInt {
    crate::bigint::content(a)
}

/// The primitive part with a positive leading coefficient.
pub(crate) fn primitive(a: &[BigInt]) -> Vec<BigInt> {
    let g = content(a);
    let neg = a.last().is_some_and(Signed::is_negative);
    let g = if neg { -g } else { g };
    if g.is_one() {
        return a.to_vec();
    }
    a.iter().map(|c| c / &g).collect()
}

/// The exact quotient `a / b` over `Z` (`b` non-zero), or `None` when `b`
/// does not divide `a` in `Z[x]`: in `i64` or `i128` words when a running
/// bound shows no overflow can occur, else over `BigInt`. Exact.
///
/// ```
/// use zplane_poly::BigInt;
/// use zplane_poly::factor::zpoly::div_exact;
/// let v = |c: &[i64]| c.iter().map(|&x| BigInt::from(x)).collect::<Vec<_>>();
/// assert_eq!(div_exact(&v(&[-1, 0, 1]), &v(&[1, 1])), Some(v(&[-1, 1])));
/// assert_eq!(div_exact(&v(&[1, 0, 1]), &v(&[1, 1])), None);
/// ```
#[must_use]
pub fn div_exact(a: &[BigInt], b: &[BigInt]) -> Option<Vec<BigInt>> {
    if a.is_empty() {
        return Some(Vec::new());
    }
    if a.len() < b.len() {
        return None;
    }
    if let (Some(x), Some(y)) = (to_i64(a), to_i64(b)) {
        // A possible overflow (`Err`) falls through to the wider words.
        if let Ok(q) = div_exact_i64(&x, &y) {
            return q.map(|q| q.into_iter().map(BigInt::from).collect());
        }
    }
    if let (Some(x), Some(y)) = (to_i128(a), to_i128(b)) {
        if let Ok(q) = div_exact_i128(&x, &y) {
            return q.map(|q| q.into_iter().map(BigInt::from).collect());
        }
    }
    let (db, lc) = (b.len() - 1, &b[b.len() - 1]);
    let mut r = a.to_vec();
    let qn = a.len() - db;
    let mut q = vec![BigInt::zero(); qn];
    for k in (0..qn).rev() {
        let top = &r[k + db];
        if top.is_zero() {
            continue;
        }
        let (t, rem) = top.div_rem(lc);
        if !rem.is_zero() {
            return None;
        }
        for (j, bj) in b.iter().enumerate().take(db) {
            r[k + j] -= &t * bj;
        }
        r[k + db] = BigInt::zero();
        q[k] = t;
    }
    if r.iter().any(|x| !x.is_zero()) {
        return None;
    }
    trim(&mut q);
    Some(q)
}

macro_rules! div_exact_word {
    ($name:ident, $t:ty, $limit:expr) => {
        /// Exact division in machine words: `Err` when the running bound on
        /// the remainder's coefficients (the largest of `a` plus, for each
        /// quotient coefficient found, its size times the largest of `b`)
        /// could pass the word size, `Ok(None)` when not divisible. Within
        /// the bound no product or difference overflows, so the inner loop
        /// needs no checks.
        #[allow(clippy::result_unit_err)]
        pub fn $name(a: &[$t], b: &[$t]) -> Result<Option<Vec<$t>>, ()> {
            let (db, lc) = (b.len() - 1, b[b.len() - 1]);
            let maxb = b.iter().map(|x| x.unsigned_abs()).max().unwrap_or(0) as u128;
            let mut bound = a.iter().map(|x| x.unsigned_abs()).max().unwrap_or(0) as u128;
            if bound >= $limit || maxb >= $limit {
                return Err(());
            }
            let mut r = a.to_vec();
            let qn = a.len() - db;
            let mut q = vec![0 as $t; qn];
            for k in (0..qn).rev() {
                let top = r[k + db];
                if top == 0 {
                    continue;
                }
                if top % lc != 0 {
                    return Ok(None);
                }
                let t = top / lc;
                bound = bound.saturating_add((t.unsigned_abs() as u128).saturating_mul(maxb));
                if bound >= $limit {
                    return Err(());
                }
                for j in 0..db {
                    r[k + j] = r[k + j].wrapping_sub(t.wrapping_mul(b[j]));
                }
                r[k + db] = 0;
                q[k] = t;
            }
            if r.iter().any(|&x| x != 0) {
                return Ok(None);
            }
            while q.last() == Some(&0) {
                q.pop();
            }
            Ok(Some(q))
        }
    };
}

div_exact_word!(div_exact_i64, i64, 1u128 << 62);
div_exact_word!(div_exact_i128, i128, 1u128 << 126);
