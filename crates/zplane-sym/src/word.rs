//! The word-size fast path of the univariate gcd and cancellation.
//!
//! The rational functions met in practice have small coefficients: after
//! clearing denominators, the integer polynomials fit in 64-bit words, and so
//! do their gcd and cofactors. This module runs the modular gcd of the
//! `dense` module entirely in machine integers — residues, the Chinese
//! remaindering in `u128`, the certifying exact divisions in `i64`/`i128` —
//! and builds the result's big integers only once, at the end. Every step
//! checks its word bounds; any overflow returns `None` and the caller runs
//! the `BigInt` path, which gives the same result. The algorithm and the
//! normal form are those of the `dense` module; only the arithmetic differs.

use num_bigint::BigInt;
use num_traits::{One, ToPrimitive};
use zplane_poly::Q;
use zplane_poly::bigint::gcd_u128;

use crate::dense::inv_mod;
use crate::gcd::Cofactors;
use crate::int::gcd_u64;
use crate::mpoly::{MPoly, Monomial};
use crate::symbol::Symbol;

/// `p = P / L` as in `dense::to_z`, in words: dense ascending `i64`
/// coefficients (each below 2^62 in magnitude) and the lcm `L` of the
/// denominators. `None` when a value does not fit.
fn to_words(p: &MPoly, s: Symbol) -> Option<(Vec<i64>, u64)> {
    let mut l = 1u64;
    let mut deg = 0u32;
    for (m, q) in &p.terms {
        let d = q.denom().to_u64()?;
        if d != 1 {
            l = (l / gcd_u64(l, d)).checked_mul(d)?;
        }
        deg = deg.max(m.exponent(s));
    }
    let mut c = vec![0i64; deg as usize + 1];
    for (m, q) in &p.terms {
        let n = q.numer().to_i64()?;
        let f = l / q.denom().to_u64()?;
        let x = n.checked_mul(i64::try_from(f).ok()?)?;
        if x.unsigned_abs() >= 1 << 62 {
            return None;
        }
        c[m.exponent(s) as usize] = x;
    }
    Some((c, l))
}

/// The content (positive gcd of the coefficients) of a non-zero polynomial.
fn content(a: &[i64]) -> u64 {
    let mut g = 0u64;
    for &x in a {
        g = gcd_u64(g, x.unsigned_abs());
        if g == 1 {
            break;
        }
    }
    g
}

fn divide(a: &mut [i64], k: u64) {
    if k != 1 {
        // k divides every coefficient and is below 2^62.
        let k = k as i64;
        for x in a {
            *x /= k;
        }
    }
}

/// Word-size primes below 2^31 (those of `fp`), as constants so that the
/// reductions in the inner loop compile to multiplications.
const PRIMES: [u64; 24] = crate::fp::PRIMES;

/// The monic gcd of two non-zero polynomials modulo the constant prime `P`
/// (ascending residues, no trailing zeros). Euclid's algorithm; the divisor
/// is not made monic, each quotient coefficient is scaled by the inverse of
/// its leading coefficient instead.
fn gcd_mod<const P: u64>(a: &[u64], b: &[u64]) -> Vec<u64> {
    let (mut a, mut b) = (a.to_vec(), b.to_vec());
    if a.len() < b.len() {
        std::mem::swap(&mut a, &mut b);
    }
    while !b.is_empty() {
        let db = b.len() - 1;
        if db == 0 {
            return vec![1];
        }
        let inv = inv_mod(b[db], P);
        let low = &b[..db];
        // Rows of the long division two at a time: each coefficient takes
        // both rows' products (each below 2^62) before one reduction.
        let mut k = a.len() - db;
        while k >= 2 {
            k -= 2;
            let nt1 = P - a[k + 1 + db] * inv % P;
            let top = (a[k + db] + nt1 * low[db - 1]) % P;
            let nt0 = P - top * inv % P;
            a[k] = (a[k] + nt0 * low[0]) % P;
            for j in 1..db {
                a[k + j] = (a[k + j] + nt1 * low[j - 1] + nt0 * low[j]) % P;
            }
        }
        if k == 1 {
            let nt = P - a[db] * inv % P;
            for (x, &y) in a[..db].iter_mut().zip(low) {
                *x = (*x + nt * y) % P;
            }
        }
        a.truncate(db);
        while a.last() == Some(&0) {
            a.pop();
        }
        std::mem::swap(&mut a, &mut b);
    }
    if let Some(&l) = a.last() {
        let inv = inv_mod(l, P);
        for x in &mut a {
            *x = *x * inv % P;
        }
    }
    a
}

type GcdMod = fn(&[u64], &[u64]) -> Vec<u64>;

macro_rules! gcd_table {
    ($($i:literal),*) => {
        [$(gcd_mod::<{ PRIMES[$i] }> as GcdMod),*]
    };
}

/// `gcd_mod` for each of [`PRIMES`], by index (the prime-generic function
/// instantiated per constant prime).
pub(crate) const GCD_MOD: [GcdMod; 24] = gcd_table!(
    0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23
);

/// The exact quotient `a / b` (`b` non-zero, `a` at least as long), in
/// `i64` when `b` fits and the running bound allows, else in `i128`; `Err`
/// when neither does, `Ok(None)` when `b` does not divide `a`.
fn div_exact(a: &[i64], wa: &[i128], b: &[i128]) -> Result<Option<Vec<i128>>, ()> {
    if let Some(b64) = b.iter().map(|&x| i64::try_from(x).ok()).collect::<Option<Vec<i64>>>() {
        if let Ok(q) = crate::dense::div_exact_i64(a, &b64) {
            return Ok(q.map(|q| q.into_iter().map(i128::from).collect()));
        }
    }
    crate::dense::div_exact_i128(wa, b)
}

/// The gcd of two primitive non-zero word polynomials (primitive, positive
/// leading coefficient) and the cofactors `a / g`, `b / g`; `None` when a
/// value outgrows the words (the caller takes the `BigInt` path).
fn gcd_cofactors(a: &[i64], b: &[i64]) -> Option<(Vec<i128>, Vec<i128>, Vec<i128>)> {
    let wide = |x: &[i64]| x.iter().map(|&v| i128::from(v)).collect::<Vec<i128>>();
    if a.len() == 1 || b.len() == 1 {
        return Some((vec![1], wide(a), wide(b)));
    }
    let gamma = gcd_u64(a[a.len() - 1].unsigned_abs(), b[b.len() - 1].unsigned_abs());
    let max_deg = a.len().min(b.len()) - 1;
    let (wa, wb) = (wide(a), wide(b));
    // The running CRT image: residues modulo `m`, and its degree.
    let mut image: Option<(Vec<u128>, u128, usize)> = None;
    let mut ap = vec![0u64; a.len()];
    let mut bp = vec![0u64; b.len()];
    for (i, &p) in PRIMES.iter().enumerate() {
        let gp = gamma % p;
        if gp == 0 {
            continue;
        }
        let pi = p as i64;
        for (r, &x) in ap.iter_mut().zip(a) {
            *r = x.rem_euclid(pi) as u64;
        }
        for (r, &x) in bp.iter_mut().zip(b) {
            *r = x.rem_euclid(pi) as u64;
        }
        if ap.last() == Some(&0) || bp.last() == Some(&0) {
            continue;
        }
        let g = GCD_MOD[i](&ap, &bp);
        let d = g.len() - 1;
        if d == 0 {
            // Coprime modulo p, hence coprime over Z.
            return Some((vec![1], wa, wb));
        }
        if d > max_deg {
            continue;
        }
        let g = g.iter().map(|&x| x * gp % p);
        let (coeffs, m): (Vec<u128>, u128) = match image.take() {
            Some((h, m, dh)) if dh == d => {
                let mp = m.checked_mul(u128::from(p))?;
                if mp >= 1 << 126 {
                    return None;
                }
                let m_inv = inv_mod((m % u128::from(p)) as u64, p);
                let c = h
                    .iter()
                    .zip(g)
                    .map(|(&hk, gk)| {
                        let hp = (hk % u128::from(p)) as u64;
                        let t = (gk + p - hp) % p * m_inv % p;
                        hk + m * u128::from(t)
                    })
                    .collect();
                (c, mp)
            }
            // A smaller degree means every earlier prime was unlucky.
            Some((h, m, dh)) if dh < d => {
                image = Some((h, m, dh));
                continue;
            }
            _ => (g.map(u128::from).collect(), u128::from(p)),
        };
        let half = m >> 1;
        let mut cand: Vec<i128> = coeffs
            .iter()
            .map(|&x| if x > half { x as i128 - m as i128 } else { x as i128 })
            .collect();
        let mut k = 0u128;
        for x in &cand {
            k = gcd_u128(k, x.unsigned_abs());
        }
        let k = if cand[d] < 0 { -(k as i128) } else { k as i128 };
        if k != 1 {
            for x in &mut cand {
                *x /= k;
            }
        }
        // A cheap filter before the divisions: a divisor of `a` has a
        // value at 1 dividing `a(1)`; an image from too few primes rarely
        // passes.
        let at_one = |x: &[i128]| x.iter().try_fold(0i128, |acc, &v| acc.checked_add(v));
        if let (Some(c1), Some(a1), Some(b1)) = (at_one(&cand), at_one(&wa), at_one(&wb))
            && c1 != 0
            && (a1 % c1 != 0 || b1 % c1 != 0)
        {
            image = Some((coeffs, m, d));
            continue;
        }
        if let Some(qa) = div_exact(a, &wa, &cand).ok()? {
            if let Some(qb) = div_exact(b, &wb, &cand).ok()? {
                return Some((cand, qa, qb));
            }
        }
        image = Some((coeffs, m, d));
    }
    None
}

/// A big integer from a word, through the cheaper 64-bit conversion when it
/// fits.
pub(crate) fn big(x: i128) -> BigInt {
    match i64::try_from(x) {
        Ok(v) => BigInt::from(v),
        Err(_) => BigInt::from(x),
    }
}

fn to_mpoly(s: Symbol, c: &[i128], k: i128) -> MPoly {
    let terms = c
        .iter()
        .enumerate()
        .rev()
        .filter(|(_, x)| **x != 0)
        .map(|(e, &x)| {
            let v = match x.checked_mul(k) {
                Some(v) => big(v),
                None => big(x) * big(k),
            };
            (Monomial::power(s, e as u32), Q::new_raw(v, BigInt::one()))
        })
        .collect();
    MPoly { terms }
}

/// The parts of a univariate cancellation in words: the gcd `g` and the
/// cofactors `a / g = (ka / la) qa`, `b / g = (kb / lb) qb`.
struct Parts {
    g: Vec<i128>,
    qa: Vec<i128>,
    qb: Vec<i128>,
    ka: u64,
    la: u64,
    kb: u64,
    lb: u64,
}

fn parts(a: &MPoly, b: &MPoly, s: Symbol) -> Option<Parts> {
    if a.is_zero() || b.is_zero() {
        return None;
    }
    let (mut za, la) = to_words(a, s)?;
    let (mut zb, lb) = to_words(b, s)?;
    let (ka, kb) = (content(&za), content(&zb));
    divide(&mut za, ka);
    divide(&mut zb, kb);
    let (g, qa, qb) = gcd_cofactors(&za, &zb)?;
    Some(Parts { g, qa, qb, ka, la, kb, lb })
}

/// [`Cofactors`] of two non-zero univariate polynomials in `s`, in words;
/// `None` when a value does not fit (the caller takes the `BigInt` path).
pub(crate) fn cofactors(a: &MPoly, b: &MPoly, s: Symbol) -> Option<Cofactors> {
    let p = parts(a, b, s)?;
    Some(Cofactors {
        g: to_mpoly(s, &p.g, 1),
        ca: crate::int::q_new(BigInt::from(p.ka), BigInt::from(p.la)),
        qa: to_mpoly(s, &p.qa, 1),
        cb: crate::int::q_new(BigInt::from(p.kb), BigInt::from(p.lb)),
        qb: to_mpoly(s, &p.qb, 1),
    })
}

/// `a / b` in the normal form of [`RatFn`](crate::RatFn) for non-zero
/// univariate polynomials in `s`: with `(ka / la) / (kb / lb) = r / t` in
/// lowest terms, `r qa / (t qb)`, negated when `qb` leads negative.
pub(crate) fn cancel(a: &MPoly, b: &MPoly, s: Symbol) -> Option<(MPoly, MPoly)> {
    let p = parts(a, b, s)?;
    let (n, d) = (u128::from(p.ka) * u128::from(p.lb), u128::from(p.la) * u128::from(p.kb));
    let g = gcd_u128(n, d);
    let (r, t) = (i128::try_from(n / g).ok()?, i128::try_from(d / g).ok()?);
    let sign = if p.qb[p.qb.len() - 1] < 0 { -1 } else { 1 };
    Some((to_mpoly(s, &p.qa, sign * r), to_mpoly(s, &p.qb, sign * t)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn word_path_matches_big_path() {
        // (3K - 2)(K^2 + 5) / ((3K - 2)(7K + 1)) with rational scalings, and
        // a coprime pair: the word path and the BigInt path agree.
        let k = MPoly::symbol("K");
        let c = |n: i64, d: i64| MPoly::constant(Q::new(n.into(), d.into()));
        let g = &(&k * &c(3, 1)) - &c(2, 1);
        let a = &(&g * &(&(&k * &k) + &c(5, 1))) * &c(-1, 6);
        let b = &(&g * &(&(&k * &c(7, 1)) + &c(1, 1))) * &c(4, 9);
        let s = Symbol::new("K");
        for (x, y) in [(&a, &b), (&b, &a), (&k, &b)] {
            let w = cofactors(x, y, s).unwrap();
            let big = crate::dense::cofactors_univariate_big(x, y, s);
            assert_eq!((w.g, w.ca, w.qa, w.cb, w.qb), (big.g, big.ca, big.qa, big.cb, big.qb));
        }
    }

    #[test]
    fn overflow_hands_over() {
        // A coefficient of 2^70 does not fit the words.
        let k = MPoly::symbol("K");
        let big = MPoly::constant(Q::from_integer(num_traits::Pow::pow(BigInt::from(2), 70u32)));
        let a = &(&k * &big) + &MPoly::one();
        assert!(cofactors(&a, &k, Symbol::new("K")).is_none());
    }
}
