//! Factorization modulo a prime: distinct-degree factorization by the
//! Frobenius map, then Cantor–Zassenhaus equal-degree splitting (von zur
//! Gathen and Gerhard, *Modern Computer Algebra*, algorithms 14.3 and 14.8).

use num_bigint::BigUint;

use crate::modp::Fp;

/// A small deterministic generator (xorshift64*): the splitting is a Las
/// Vegas algorithm, and a fixed seed keeps every run the same.
pub(super) struct Rng(u64);

impl Rng {
    pub(super) fn new() -> Rng {
        Rng(0x9E37_79B9_7F4A_7C15)
    }
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
}

/// The Frobenius matrix of a monic `f` of degree `n >= 1`: row `i` is
/// `x^(i p) mod f`, for `i < n`. Rows come by multiplying by `x` (a shift
/// and one reduction step) when `p` is below `n`, otherwise by
/// multiplying by `x^p mod f`.
fn frobenius(fp: Fp, f: &[u64]) -> Vec<Vec<u64>> {
    let n = f.len() - 1;
    let shift_x = |a: &mut Vec<u64>| {
        a.insert(0, 0);
        if a.len() > n {
            let top = a.pop().unwrap_or(0);
            if top != 0 {
                let t = fp.neg(top);
                for j in 0..n {
                    a[j] = fp.reduce(a[j] + t * f[j]);
                }
            }
            Fp::trim(a);
        }
    };
    let mut rows = Vec::with_capacity(n);
    rows.push(vec![1u64]);
    if n == 1 {
        return rows;
    }
    let p = fp.p as usize;
    let xp = if p < 2 * n {
        let mut a = vec![1u64];
        for _ in 0..p {
            shift_x(&mut a);
        }
        a
    } else {
        fp.pow_mod(&[0, 1], &BigUint::from(fp.p), f)
    };
    let mut cur = vec![1u64];
    for _ in 1..n {
        if p < n {
            for _ in 0..p {
                shift_x(&mut cur);
            }
        } else {
            cur = fp.mul_mod(&cur, &xp, f);
        }
        rows.push(cur.clone());
    }
    rows
}

/// `h^p mod f` from the Frobenius matrix of `f` (`h` reduced modulo `f`).
fn apply(fp: Fp, rows: &[Vec<u64>], h: &[u64]) -> Vec<u64> {
    let n = rows.len();
    let mut acc = vec![0u64; n];
    for (&c, row) in h.iter().zip(rows) {
        if c == 0 {
            continue;
        }
        for (a, &r) in acc.iter_mut().zip(row) {
            *a = fp.reduce(*a + c * r);
        }
    }
    Fp::trim(&mut acc);
    acc
}

/// Distinct-degree factorization of a monic square-free `f` of positive
/// degree: pairs `(d, g_d)` where `g_d` is the product of the irreducible
/// factors of degree `d`.
pub(super) fn distinct_degree(fp: Fp, f: &[u64]) -> Vec<(usize, Vec<u64>)> {
    let mut out = Vec::new();
    if f.len() == 2 {
        out.push((1, f.to_vec()));
        return out;
    }
    let rows = frobenius(fp, f);
    let mut rest = f.to_vec();
    let mut h = vec![0u64, 1];
    let mut d = 0;
    while rest.len() > 1 {
        d += 1;
        if 2 * d > rest.len() - 1 {
            out.push((rest.len() - 1, rest));
            break;
        }
        h = apply(fp, &rows, &h);
        let mut hx = h.clone();
        fp.rem_in_place(&mut hx, &rest);
        let hx = fp.poly_sub(&hx, &[0, 1]);
        let g = fp.gcd(&hx, &rest);
        if g.len() > 1 {
            rest = fp.div_exact(&rest, &g).unwrap_or_default();
            out.push((d, g));
        }
    }
    out
}

/// The monic irreducible factors of degree `d` of a monic `g` that is a
/// product of distinct such factors (Cantor–Zassenhaus; `p` odd).
pub(super) fn equal_degree(fp: Fp, g: &[u64], d: usize, rng: &mut Rng) -> Vec<Vec<u64>> {
    let n = g.len() - 1;
    if n == d {
        return vec![g.to_vec()];
    }
    // (p^d - 1)/2
    let e = (BigUint::from(fp.p).pow(d as u32) - 1u32) >> 1;
    loop {
        let a: Vec<u64> = {
            let mut a: Vec<u64> = (0..n).map(|_| rng.next() % fp.p).collect();
            Fp::trim(&mut a);
            a
        };
        if a.len() <= 1 {
            continue;
        }
        let c = fp.gcd(&a, g);
        let split = if c.len() > 1 {
            c
        } else {
            let b = fp.pow_mod(&a, &e, g);
            let b1 = fp.poly_sub(&b, &[1]);
            fp.gcd(&b1, g)
        };
        if split.len() > 1 && split.len() < g.len() {
            let other = fp.div_exact(g, &split).unwrap_or_default();
            let mut out = equal_degree(fp, &split, d, rng);
            out.extend(equal_degree(fp, &other, d, rng));
            return out;
        }
    }
}

/// The number of irreducible factors of each degree, from a distinct-degree
/// factorization.
pub(super) fn degree_counts(ddf: &[(usize, Vec<u64>)]) -> usize {
    ddf.iter().map(|(d, g)| (g.len() - 1) / d).sum()
}
