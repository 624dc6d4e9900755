//! Dense univariate integer polynomials: the fast path for polynomials in one
//! symbol.
//!
//! A univariate polynomial over Q is written `p = P / L` with `P` an integer
//! polynomial and `L` the lcm of the denominators. Products, exact quotients
//! and gcds are computed on `P`:
//!
//! * products and exact quotients in `i128` when the coefficient sizes allow
//!   it (checked: any overflow falls back to `BigInt`), else schoolbook over
//!   `BigInt`;
//! * gcd by the *modular* algorithm (Brown; Geddes, Czapor and Labahn,
//!   *Algorithms for Computer Algebra*, 1992, §7.4): the gcd of the primitive
//!   parts is computed modulo word-size primes, scaled by the gcd of the
//!   leading coefficients, combined by Chinese remaindering, and accepted as
//!   soon as its primitive part divides both inputs exactly (so the result
//!   never depends on luck; unlucky primes only cost time). Euclid over Q is
//!   avoided because its intermediate coefficients grow exponentially in size;
//!   the modular images have fixed size. When the fixed prime table is
//!   exhausted the primitive remainder sequence over Z finishes the job.

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};
use zplane_poly::Q;

// Products and exact quotients of dense integer polynomials are
// `zplane-poly`'s (word-size fast paths, Kronecker substitution).
pub(crate) use zplane_poly::factor::zpoly::{
    div_exact as div_exact_z, div_exact_i64, div_exact_i128, mul as mul_z,
};

use crate::error::SymError;
use crate::gcd::Cofactors;
use crate::mpoly::{MPoly, Monomial, content_parts};
use crate::symbol::Symbol;

/// The single symbol of `a` and `b` when both are polynomials in the same one
/// symbol (a constant counts as a polynomial in any symbol); `None` otherwise
/// or when both are constants.
pub(crate) fn common_symbol(a: &MPoly, b: &MPoly) -> Option<Symbol> {
    let mut s: Option<Symbol> = None;
    for (m, _) in a.terms.iter().chain(&b.terms) {
        match m.0.as_slice() {
            [] => {}
            [(t, _)] => match s {
                None => s = Some(*t),
                Some(u) if u == *t => {}
                Some(_) => return None,
            },
            _ => return None,
        }
    }
    s
}

/// `p = P / L`: dense ascending integer coefficients `P` and the lcm `L` of
/// the denominators. `p` must be univariate in `s` (or constant).
pub(crate) fn to_z(p: &MPoly, s: Symbol) -> (Vec<BigInt>, BigInt) {
    let (_, l) = content_parts(p.terms.iter().map(|t| &t.1));
    let d = p.degree_in(s).unwrap_or(0) as usize;
    let mut c = vec![BigInt::zero(); if p.is_zero() { 0 } else { d + 1 }];
    for (m, q) in &p.terms {
        let e = m.exponent(s) as usize;
        c[e] = if q.denom().is_one() {
            if l.is_one() { q.numer().clone() } else { q.numer() * &l }
        } else {
            crate::int::mul_div_exact(q.numer(), &l, q.denom())
        };
    }
    (c, l)
}

/// `Σ c_k / den · s^k`.
pub(crate) fn from_z(s: Symbol, c: &[BigInt], den: &BigInt) -> MPoly {
    let terms = c
        .iter()
        .enumerate()
        .rev()
        .filter(|(_, x)| !x.is_zero())
        .map(|(k, x)| {
            let q = if den.is_one() {
                Q::from_integer(x.clone())
            } else {
                crate::int::q_new(x.clone(), den.clone())
            };
            (Monomial::power(s, k as u32), q)
        })
        .collect();
    MPoly { terms }
}

fn trim(c: &mut Vec<BigInt>) {
    while c.last().is_some_and(Zero::is_zero) {
        c.pop();
    }
}

/// The content (gcd of the coefficients, positive) of a non-zero polynomial.
pub(crate) fn content_z(a: &[BigInt]) -> BigInt {
    crate::int::content(a)
}

/// The primitive part with a positive leading coefficient.
pub(crate) fn primitive_z(a: &[BigInt]) -> Vec<BigInt> {
    if a.is_empty() {
        return Vec::new();
    }
    let mut g = content_z(a);
    if a[a.len() - 1].is_negative() {
        g = -g;
    }
    if g.is_one() {
        return a.to_vec();
    }
    if let Some(w) = g.to_i64() {
        if let Some(q) = a.iter().map(|x| x.to_i64()?.checked_div(w)).collect::<Option<Vec<i64>>>()
        {
            return q.into_iter().map(BigInt::from).collect();
        }
    }
    a.iter().map(|x| x / &g).collect()
}

// ------------------------------------------------------------ modular gcd

use crate::fp::PRIMES;
use crate::word::GCD_MOD;

fn reduce(x: &BigInt, p: u64) -> u64 {
    if let Some(v) = x.to_i64() {
        return v.rem_euclid(p as i64) as u64;
    }
    let r = x.mod_floor(&BigInt::from(p));
    r.to_u64().unwrap_or(0)
}

/// The inverse of a non-zero residue modulo the prime `p`.
pub(crate) fn inv_mod(a: u64, p: u64) -> u64 {
    // Extended Euclid; `a` is non-zero modulo the prime `p`.
    let (mut t, mut new_t) = (0i128, 1i128);
    let (mut r, mut new_r) = (p as i128, (a % p) as i128);
    while new_r != 0 {
        let q = r / new_r;
        (t, new_t) = (new_t, t - q * new_t);
        (r, new_r) = (new_r, r - q * new_r);
    }
    t.rem_euclid(p as i128) as u64
}

/// The gcd of two non-zero integer polynomials: primitive, with a positive
/// leading coefficient, times the gcd of the contents.
pub(crate) fn gcd_z(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
    let (ca, cb) = (content_z(a), content_z(b));
    let c = ca.gcd(&cb);
    let pa: Vec<BigInt> = a.iter().map(|x| x / &ca).collect();
    let pb: Vec<BigInt> = b.iter().map(|x| x / &cb).collect();
    let g = gcd_primitive(&pa, &pb);
    if c.is_one() { g } else { g.into_iter().map(|x| x * &c).collect() }
}

/// The gcd of two primitive non-zero integer polynomials (primitive, positive
/// leading coefficient).
fn gcd_primitive(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
    gcd_primitive_cofactors(a, b).0
}

/// The gcd `g` of two primitive non-zero integer polynomials (primitive,
/// positive leading coefficient) and the cofactors `a / g`, `b / g`, which
/// the exact divisions that certify `g` compute anyway.
fn gcd_primitive_cofactors(a: &[BigInt], b: &[BigInt]) -> (Vec<BigInt>, Vec<BigInt>, Vec<BigInt>) {
    if a.len() == 1 || b.len() == 1 {
        return (vec![BigInt::one()], a.to_vec(), b.to_vec());
    }
    let gamma = a[a.len() - 1].gcd(&b[b.len() - 1]);
    let max_deg = a.len().min(b.len()) - 1;
    // The running CRT image: coefficients modulo `m`, and its degree.
    let mut image: Option<(Vec<BigInt>, BigInt, usize)> = None;
    for (i, &p) in PRIMES.iter().enumerate() {
        let gp = reduce(&gamma, p);
        if gp == 0 {
            continue;
        }
        let ap: Vec<u64> = a.iter().map(|x| reduce(x, p)).collect();
        let bp: Vec<u64> = b.iter().map(|x| reduce(x, p)).collect();
        if ap.last() == Some(&0) || bp.last() == Some(&0) {
            continue;
        }
        let g = GCD_MOD[i](&ap, &bp);
        let d = g.len() - 1;
        if d == 0 {
            // Coprime modulo p, hence coprime over Z.
            return (vec![BigInt::one()], a.to_vec(), b.to_vec());
        }
        if d > max_deg {
            continue;
        }
        // Scale the monic image so its leading coefficient is gamma mod p.
        let g: Vec<u64> = g.iter().map(|x| x * gp % p).collect();
        let (coeffs, m) = match image.take() {
            Some((h, m, dh)) if dh == d => (crt(&h, &m, &g, p), &m * p),
            // A smaller degree means every earlier prime was unlucky.
            Some((h, m, dh)) if dh < d => {
                image = Some((h, m, dh));
                continue;
            }
            _ => (g.iter().map(|&x| BigInt::from(x)).collect(), BigInt::from(p)),
        };
        let half = &m >> 1;
        let sym: Vec<BigInt> =
            coeffs.iter().map(|x| if x > &half { x - &m } else { x.clone() }).collect();
        let cand = primitive_z(&sym);
        if let Some(qa) = div_exact_z(a, &cand) {
            if let Some(qb) = div_exact_z(b, &cand) {
                return (cand, qa, qb);
            }
        }
        image = Some((coeffs, m, d));
    }
    let g = gcd_prs(a, b);
    let qa = div_exact_z(a, &g).unwrap_or_default();
    let qb = div_exact_z(b, &g).unwrap_or_default();
    (g, qa, qb)
}

/// `x ≡ h (mod m)`, `x ≡ g (mod p)`, coefficientwise, in `0..m p`.
fn crt(h: &[BigInt], m: &BigInt, g: &[u64], p: u64) -> Vec<BigInt> {
    let m_inv = inv_mod(reduce(m, p), p);
    h.iter()
        .zip(g)
        .map(|(hk, &gk)| {
            let hp = reduce(hk, p);
            let t = ((gk + p - hp) % p) * m_inv % p;
            hk + m * BigInt::from(t)
        })
        .collect()
}

/// The primitive remainder sequence over Z: the fallback for huge coefficients.
fn gcd_prs(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
    let (mut f, mut g) = (primitive_z(a), primitive_z(b));
    if f.len() < g.len() {
        std::mem::swap(&mut f, &mut g);
    }
    while g.len() > 1 {
        let r = primitive_z(&prem_z(&f, &g));
        if r.is_empty() {
            return primitive_z(&g);
        }
        f = g;
        g = r;
    }
    if g.is_empty() { primitive_z(&f) } else { vec![BigInt::one()] }
}

/// The pseudo-remainder `lc(g)^(deg f - deg g + 1) f mod g`.
fn prem_z(f: &[BigInt], g: &[BigInt]) -> Vec<BigInt> {
    let dg = g.len() - 1;
    let lc = &g[dg];
    let mut r = f.to_vec();
    while r.len() > dg {
        let top = r[r.len() - 1].clone();
        let shift = r.len() - 1 - dg;
        for x in &mut r {
            *x *= lc;
        }
        for (j, gj) in g.iter().enumerate() {
            r[shift + j] -= &top * gj;
        }
        trim(&mut r);
    }
    r
}

// ------------------------------------------------------------ MPoly bridges

/// Below this many term products the sparse product is as fast.
const DENSE_MUL_MIN: usize = 64;

/// The product by the dense path, when both are univariate in one symbol.
pub(crate) fn try_mul_univariate(a: &MPoly, b: &MPoly) -> Option<MPoly> {
    if a.terms.len() * b.terms.len() < DENSE_MUL_MIN {
        return None;
    }
    let s = common_symbol(a, b)?;
    let (za, la) = to_z(a, s);
    let (zb, lb) = to_z(b, s);
    Some(from_z(s, &mul_z(&za, &zb), &(la * lb)))
}

/// The exact quotient by the dense path, when both are univariate in one
/// symbol (`d` non-constant).
pub(crate) fn try_div_exact_univariate(a: &MPoly, d: &MPoly) -> Option<Result<MPoly, SymError>> {
    let s = common_symbol(a, d)?;
    if a.is_zero() {
        return Some(Ok(MPoly::zero()));
    }
    let (za, la) = to_z(a, s);
    let (zd, ld) = to_z(d, s);
    // d = zd / ld = cd · pd / ld with pd primitive; by Gauss's lemma pd | za
    // over Q exactly when it does over Z.
    let cd = content_z(&zd);
    let pd: Vec<BigInt> = zd.iter().map(|x| x / &cd).collect();
    let Some(q) = div_exact_z(&za, &pd) else {
        return Some(Err(SymError::NotDivisible));
    };
    // a / d = (q · pd / la) / (cd · pd / ld) = q · ld / (la · cd)
    let qp = from_z(s, &q, &BigInt::one());
    Some(Ok(qp.scale(&crate::int::q_new(ld, la * cd))))
}

/// The gcd of two univariate polynomials in `s` with the cofactors, as
/// integer polynomials and rational contents (see [`Cofactors`]): in machine
/// words when the values fit (the `word` module), else in `BigInt`.
pub(crate) fn cofactors_univariate(a: &MPoly, b: &MPoly, s: Symbol) -> Cofactors {
    match crate::word::cofactors(a, b, s) {
        Some(c) => c,
        None => cofactors_univariate_big(a, b, s),
    }
}

/// [`cofactors_univariate`] in `BigInt` arithmetic throughout.
pub(crate) fn cofactors_univariate_big(a: &MPoly, b: &MPoly, s: Symbol) -> Cofactors {
    let (za, la) = to_z(a, s);
    let (zb, lb) = to_z(b, s);
    let (ka, kb) = (content_z(&za), content_z(&zb));
    let div = |z: Vec<BigInt>, k: &BigInt| {
        if k.is_one() { z } else { z.into_iter().map(|x| x / k).collect() }
    };
    let (pa, pb) = (div(za, &ka), div(zb, &kb));
    let (g, qa, qb) = gcd_primitive_cofactors(&pa, &pb);
    let one = BigInt::one();
    Cofactors {
        g: from_z(s, &g, &one),
        ca: crate::int::q_new(ka, la),
        qa: from_z(s, &qa, &one),
        cb: crate::int::q_new(kb, lb),
        qb: from_z(s, &qb, &one),
    }
}

/// The gcd of two univariate polynomials in `s` (as integer-primitive MPoly).
pub(crate) fn gcd_univariate(a: &MPoly, b: &MPoly, s: Symbol) -> MPoly {
    if let Some(c) = crate::word::cofactors(a, b, s) {
        return c.g;
    }
    let (za, _) = to_z(a, s);
    let (zb, _) = to_z(b, s);
    let g = gcd_primitive(&primitive_z(&za), &primitive_z(&zb));
    from_z(s, &g, &BigInt::one())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn z(v: &[i64]) -> Vec<BigInt> {
        v.iter().map(|&x| BigInt::from(x)).collect()
    }

    #[test]
    fn modular_gcd_finds_common_factor() {
        // (x - 1)(2x + 3) and (x - 1)(x + 5): gcd x - 1.
        let a = mul_z(&z(&[-1, 1]), &z(&[3, 2]));
        let b = mul_z(&z(&[-1, 1]), &z(&[5, 1]));
        assert_eq!(gcd_z(&a, &b), z(&[-1, 1]));
        // Contents multiply in: gcd(6(x-1), 4(x-1)(x+1)) = 2(x - 1).
        let a6: Vec<BigInt> = z(&[-1, 1]).iter().map(|x| x * 6).collect();
        let b4: Vec<BigInt> = mul_z(&z(&[-1, 1]), &z(&[1, 1])).iter().map(|x| x * 4).collect();
        assert_eq!(gcd_z(&a6, &b4), z(&[-2, 2]));
    }

    #[test]
    fn modular_gcd_with_huge_coefficients_matches_prs() {
        // A common factor with 200-bit coefficients needs several primes.
        let big = BigInt::from(3).pow(130u32);
        let g = vec![big.clone() + 7, BigInt::from(-5), big.clone()];
        let a = mul_z(&g, &z(&[1, 1, 1]));
        let b = mul_z(&g, &z(&[-2, 0, 3]));
        let want = primitive_z(&g);
        assert_eq!(gcd_z(&a, &b), want);
        assert_eq!(gcd_prs(&a, &b), want);
    }

    #[test]
    fn exact_division_in_every_word_size() {
        // (2^40 x + 3)(2^30 x - 5): the product's coefficients pass 2^62
        // during the division, so the i64 path hands over to i128; with
        // 2^70 factors, to BigInt.
        for e in [10u32, 40, 70] {
            let p = num_traits::Pow::pow(BigInt::from(2), e);
            let f = vec![BigInt::from(3), p.clone()];
            let g = vec![BigInt::from(-5), p.clone() >> 10];
            let a = mul_z(&f, &g);
            assert_eq!(div_exact_z(&a, &f), Some(g.clone()), "2^{e}");
            assert_eq!(div_exact_z(&a, &g), Some(f.clone()), "2^{e}");
            let mut off = a.clone();
            off[0] += 1;
            assert_eq!(div_exact_z(&off, &f), None, "2^{e}");
        }
    }

    #[test]
    fn exact_division_detects_remainders() {
        let a = mul_z(&z(&[1, 2]), &z(&[3, 0, 1]));
        assert_eq!(div_exact_z(&a, &z(&[1, 2])), Some(z(&[3, 0, 1])));
        assert_eq!(div_exact_z(&a, &z(&[1, 3])), None);
    }
}
