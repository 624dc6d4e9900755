//! Multifactor Hensel lifting: from `f ≡ lc(f) u_1 ⋯ u_r (mod p)` with monic,
//! pairwise coprime `u_i` to the same factorization modulo `p^l`, by a
//! balanced factor tree and quadratic two-factor steps (von zur Gathen and
//! Gerhard, *Modern Computer Algebra*, algorithms 15.10 and 15.17).

use num_bigint::BigInt;
use num_traits::{One, Zero};

use super::zpoly::{add, divrem_mod, inv_mod, mul, mul_mod, reduce, sub};
use crate::modp::Fp;

fn to_z(a: &[u64]) -> Vec<BigInt> {
    a.iter().map(|&c| BigInt::from(c)).collect()
}

/// One quadratic step (algorithm 15.10): from `f ≡ g h`, `s g + t h ≡ 1`
/// modulo `m` (`h` monic, `deg s < deg h`, `deg t < deg g`) to the same
/// modulo `mm`, a divisor of `m^2`.
fn step(
    f: &[BigInt],
    g: &mut Vec<BigInt>,
    h: &mut Vec<BigInt>,
    s: &mut Vec<BigInt>,
    t: &mut Vec<BigInt>,
    mm: &BigInt,
) {
    let one = BigInt::one();
    let e = reduce(&sub(f, &mul(g, h)), mm);
    let (q, r) = divrem_mod(&mul(s, &e), h, &one, mm);
    let g2 = reduce(&add(&add(g, &mul(t, &e)), &mul(&q, g)), mm);
    let h2 = reduce(&add(h, &r), mm);
    let b = reduce(&sub(&add(&mul(s, &g2), &mul(t, &h2)), std::slice::from_ref(&one)), mm);
    let (c, d) = divrem_mod(&mul(s, &b), &h2, &one, mm);
    let s2 = reduce(&sub(s, &d), mm);
    let t2 = reduce(&sub(&sub(t, &mul(t, &b)), &mul(&c, &g2)), mm);
    *g = g2;
    *h = h2;
    *s = s2;
    *t = t2;
}

/// Lifts `f ≡ lc(f) ∏ u_i (mod p)` to monic factors modulo `p^l`; `f` is
/// given modulo `p^l` (or over `Z`), its leading coefficient a unit mod `p`.
pub(super) fn lift(fp: Fp, f: &[BigInt], us: &[Vec<u64>], l: u32) -> Vec<Vec<BigInt>> {
    let p = BigInt::from(fp.p);
    let big_m = p.pow(l);
    let f = reduce(f, &big_m);
    lift_rec(fp, &f, us, &p, l, &big_m)
}

fn lift_rec(
    fp: Fp,
    f: &[BigInt],
    us: &[Vec<u64>],
    p: &BigInt,
    l: u32,
    big_m: &BigInt,
) -> Vec<Vec<BigInt>> {
    let lc = f.last().cloned().unwrap_or_else(BigInt::zero);
    if us.len() == 1 {
        let li = inv_mod(&lc, big_m);
        return vec![reduce(&f.iter().map(|c| c * &li).collect::<Vec<_>>(), big_m)];
    }
    let mid = us.len() / 2;
    let prod = |v: &[Vec<u64>]| v.iter().fold(vec![1u64], |acc, u| fp.poly_mul(&acc, u));
    let mut g0 = prod(&us[..mid]);
    fp.scale(&mut g0, fp.of_int(&lc));
    let h0 = prod(&us[mid..]);
    let (_, s0, t0) = fp.xgcd(&g0, &h0);
    let (mut g, mut h, mut s, mut t) = (to_z(&g0), to_z(&h0), to_z(&s0), to_z(&t0));
    let mut k = 1u32;
    while k < l {
        let k2 = (2 * k).min(l);
        let mm = if k2 == l { big_m.clone() } else { p.pow(k2) };
        step(f, &mut g, &mut h, &mut s, &mut t, &mm);
        k = k2;
    }
    let mut out = lift_rec(fp, &g, &us[..mid], p, l, big_m);
    out.extend(lift_rec(fp, &h, &us[mid..], p, l, big_m));
    out
}

/// The product of monic lifted factors times `c`, modulo `m`.
pub(super) fn product(c: &BigInt, us: &[&Vec<BigInt>], m: &BigInt) -> Vec<BigInt> {
    let mut acc = vec![c.clone()];
    for u in us {
        acc = mul_mod(&acc, u, m);
    }
    acc
}
