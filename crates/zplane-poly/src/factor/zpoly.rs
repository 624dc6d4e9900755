//! Dense polynomials over `Z` and over `Z/M` for a big modulus `M`, as
//! ascending `Vec<BigInt>` with no trailing zeros: the arithmetic of Hensel
//! lifting and recombination.

use num_bigint::{BigInt, BigUint};
use num_integer::Integer;
use num_traits::{One, Signed, Zero};

/// Drops trailing zeros.
pub(crate) fn trim(a: &mut Vec<BigInt>) {
    while a.last().is_some_and(Zero::is_zero) {
        a.pop();
    }
}

/// The product: by Kronecker substitution (both polynomials packed into one
/// integer each, one big-integer product, unpacked) when the coefficients are
/// non-negative and the product is large, else schoolbook.
pub(crate) fn mul(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    if a.len().min(b.len()) >= KRONECKER_MIN_LEN && a.iter().chain(b).all(|c| !c.is_negative()) {
        return mul_kronecker(a, b);
    }
    let mut c = vec![BigInt::zero(); a.len() + b.len() - 1];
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

/// Kronecker substitution for non-negative coefficients: each coefficient
/// gets a slot of whole 32-bit digits wide enough for any coefficient of the
/// product, so unpacking is slicing.
fn mul_kronecker(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
    let bits = |v: &[BigInt]| v.iter().map(BigInt::bits).max().unwrap_or(0);
    let terms = a.len().min(b.len()) as u64;
    let slot_bits = bits(a) + bits(b) + 64 - u64::from(terms.leading_zeros()) + 1;
    let slot = slot_bits.div_ceil(32) as usize;
    let pack = |v: &[BigInt]| {
        let mut digits = vec![0u32; v.len() * slot];
        for (i, c) in v.iter().enumerate() {
            let (_, d) = c.to_u32_digits();
            digits[i * slot..i * slot + d.len()].copy_from_slice(&d);
        }
        BigUint::new(digits)
    };
    let prod = pack(a) * pack(b);
    let digits = prod.to_u32_digits();
    let n = a.len() + b.len() - 1;
    let mut c: Vec<BigInt> = (0..n)
        .map(|i| {
            let lo = (i * slot).min(digits.len());
            let hi = ((i + 1) * slot).min(digits.len());
            BigInt::from(BigUint::from_slice(&digits[lo..hi]))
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

/// The exact quotient `a / b` over `Z` when `b` divides `a`, else `None`
/// (stops at the first leading term that does not divide).
pub(crate) fn div_exact(a: &[BigInt], b: &[BigInt]) -> Option<Vec<BigInt>> {
    if a.len() < b.len() {
        return if a.is_empty() { Some(Vec::new()) } else { None };
    }
    let db = b.len() - 1;
    let lb = &b[db];
    let mut r = a.to_vec();
    let mut q = vec![BigInt::zero(); a.len() - db];
    for k in (0..q.len()).rev() {
        let (t, rem) = r[k + db].div_rem(lb);
        if !rem.is_zero() {
            return None;
        }
        if !t.is_zero() {
            for j in 0..db {
                r[k + j] -= &t * &b[j];
            }
        }
        q[k] = t;
    }
    if r[..db].iter().any(|x| !x.is_zero()) {
        return None;
    }
    Some(q)
}
