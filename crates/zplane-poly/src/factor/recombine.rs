//! Zassenhaus recombination: the true factors over `Z` as products of
//! subsets of the lifted modular factors, tried by increasing subset size,
//! each candidate screened by its constant term before a trial division
//! (von zur Gathen and Gerhard, algorithm 15.19, with the constant-term test
//! in place of the norm test).
//!
//! The search is exponential in the number of modular factors only when
//! true factors are products of many of them; the prime is chosen to give
//! few factors, and factors found are removed at once, so the usual hard
//! cases (Swinnerton-Dyer polynomials, products of cyclotomics) take
//! hundreds of candidates, not millions.

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Zero};

use super::hensel::product;
use super::zpoly::{div_exact, primitive, symmetric};

/// The irreducible factors over `Z` of a primitive square-free `f` with
/// `f(0) != 0`, given its monic lifted factors modulo `m`, where `m` exceeds
/// twice every coefficient of `lc(f) g` for every factor `g`.
pub(super) fn recombine(f: &[BigInt], lifted: Vec<Vec<BigInt>>, m: &BigInt) -> Vec<Vec<BigInt>> {
    let half: BigInt = m >> 1;
    let mut rest = f.to_vec();
    let mut us = lifted;
    let mut found = Vec::new();
    let mut size = 1;
    'sizes: while 2 * size <= us.len() {
        let mut idx: Vec<usize> = (0..size).collect();
        loop {
            let lc = rest.last().cloned().unwrap_or_else(BigInt::one);
            let target = &lc * &rest[0];
            // The constant term of lc · ∏ u_i must divide lc · rest(0).
            let mut c0 = lc.clone();
            for &i in &idx {
                c0 = (c0 * &us[i][0]).mod_floor(m);
            }
            let c0 = symmetric(&c0, m, &half);
            if !c0.is_zero() && (&target % &c0).is_zero() {
                let sel: Vec<&Vec<BigInt>> = idx.iter().map(|&i| &us[i]).collect();
                let cand: Vec<BigInt> =
                    product(&lc, &sel, m).iter().map(|c| symmetric(c, m, &half)).collect();
                let g = primitive(&cand);
                if let Some(q) = div_exact(&rest, &g) {
                    found.push(g);
                    rest = q;
                    for &i in idx.iter().rev() {
                        us.remove(i);
                    }
                    continue 'sizes;
                }
            }
            // Next combination of `size` indices out of `us.len()`.
            let n = us.len();
            let mut k = size;
            while k > 0 && idx[k - 1] == n - size + k - 1 {
                k -= 1;
            }
            if k == 0 {
                break;
            }
            idx[k - 1] += 1;
            for j in k..size {
                idx[j] = idx[j - 1] + 1;
            }
        }
        size += 1;
    }
    if rest.len() > 1 {
        found.push(primitive(&rest));
    }
    found
}
