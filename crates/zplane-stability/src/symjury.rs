//! Jury's array over one parameter, computed in integer polynomials.
//!
//! When every coefficient of `P(z)` is a polynomial in one parameter `K`
//! (the common case: a loop gain), the rows are computed on dense integer
//! polynomials in `K` from `L · P` (`L > 0` the lcm of the coefficients'
//! denominators) and converted to rational functions once, at the end: the
//! rational-function arithmetic would cancel a gcd after every product. The
//! values are those of the generic path exactly — the textbook's level `j`
//! is the integer level divided by `L^(2^j)` (the 2×2 determinants are
//! homogeneous of degree two); the fraction-free level `j >= 1` (level
//! `j >= 3` divided by the first entry of level `j - 2`) by `L^(2j)`.

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Zero};
use zplane_poly::{Poly, Q};
use zplane_sym::{MPoly, Monomial, RatFn, Symbol};

use crate::coeff::LARGE_ENTRY_DEGREE;
use crate::int::Int;

/// An integer polynomial in the parameter.
type Zp = Poly<Int>;

fn zp(c: Vec<BigInt>) -> Zp {
    Poly::from_ascending(c.into_iter().map(Int).collect::<Vec<_>>())
}

/// `a / b` when `b` (non-zero) divides `a` in Z[K] (`Int`'s division is
/// exact division, so the quotient's coefficients are checked here).
fn div_exact(a: &Zp, b: &Zp) -> Option<Zp> {
    let (a, b) = (a.coeffs(), b.coeffs());
    let (n, m) = (a.len(), b.len());
    if n == 0 {
        return Some(Poly::zero());
    }
    if n < m || m == 0 {
        return None;
    }
    let lead = &b[m - 1].0;
    let mut r: Vec<BigInt> = a.iter().map(|x| x.0.clone()).collect();
    let mut q = vec![BigInt::zero(); n - m + 1];
    for i in (0..=n - m).rev() {
        let (qi, rem) = r[i + m - 1].div_rem(lead);
        if !rem.is_zero() {
            return None;
        }
        for (j, bj) in b.iter().enumerate() {
            r[i + j] -= &qi * &bj.0;
        }
        q[i] = qi;
    }
    r.iter().all(Zero::is_zero).then(|| zp(q))
}

/// The 2×2 determinants `x_0 x_k - x_m x_{m-k}`, `k = 0 … m-1`.
fn step(l: &[Zp]) -> Vec<Zp> {
    let m = l.len() - 1;
    (0..m).map(|k| &(&l[0] * &l[k]) - &(&l[m] * &l[m - k])).collect()
}

fn degree(a: &Zp) -> usize {
    a.degree().unwrap_or(0)
}

/// The array and its level conditions, as rational functions.
pub(crate) struct SymJury {
    /// Levels `0 .. count`.
    pub(crate) levels: Vec<Vec<RatFn>>,
    /// Whether the levels are the fraction-free ones.
    pub(crate) scaled: bool,
    /// `x_0^2 - x_m^2` of each level (for level 0 the criterion reads
    /// `a_n^2 - a_0^2`, also given here).
    pub(crate) squares: Vec<RatFn>,
}

/// Jury's levels `0 .. count` of `asc` (ascending, leading coefficient
/// positive), when every coefficient is a polynomial in one common symbol
/// (or a constant, with at least one non-constant); `None` otherwise. The
/// textbook's levels while their entries stay within
/// [`LARGE_ENTRY_DEGREE`] (and `force_scaled` is false), else the
/// fraction-free ones.
pub(crate) fn jury_univariate(asc: &[RatFn], count: usize, force_scaled: bool) -> Option<SymJury> {
    let mut symbol: Option<Symbol> = None;
    let mut polys = Vec::with_capacity(asc.len());
    for a in asc {
        if let Some(c) = a.as_constant() {
            polys.push(vec![c]);
            continue;
        }
        let (s, num, den) = a.as_univariate()?;
        if symbol.is_some_and(|t| t != s) || !den.is_constant() {
            return None;
        }
        symbol = Some(s);
        let d = den.coeff(0);
        polys.push(num.coeffs().iter().map(|c| c / &d).collect::<Vec<Q>>());
    }
    let s = symbol?;
    let mut l = BigInt::one();
    for c in polys.iter().flatten() {
        l = l.lcm(c.denom());
    }
    let level0: Vec<Zp> = polys
        .iter()
        .map(|p| zp(p.iter().map(|c| c.numer() * (&l / c.denom())).collect()))
        .collect();
    // The textbook's levels, unless an entry grows past the limit.
    let mut levels = vec![level0.clone()];
    let mut scaled = force_scaled;
    while !scaled && levels.len() < count && levels[levels.len() - 1].len() > 1 {
        let next = step(&levels[levels.len() - 1]);
        if next.iter().any(|e| degree(e) > LARGE_ENTRY_DEGREE as usize) {
            scaled = true;
            break;
        }
        levels.push(next);
    }
    if scaled {
        levels.truncate(1);
        while levels.len() < count && levels[levels.len() - 1].len() > 1 {
            let j = levels.len();
            let mut next = step(&levels[j - 1]);
            if j >= 3 && !levels[j - 2][0].is_zero() {
                let d = levels[j - 2][0].clone();
                next = next.iter().map(|e| div_exact(e, &d)).collect::<Option<Vec<Zp>>>()?;
            }
            levels.push(next);
        }
    }
    // Level j carries the factor L^e(j).
    let exponent = |j: usize| -> u32 {
        if j == 0 {
            1
        } else if scaled {
            2 * j as u32
        } else {
            1u32 << j
        }
    };
    let to_ratfn =
        |e: &Zp, scale: &BigInt| -> RatFn {
            let terms =
                e.coeffs().iter().enumerate().filter(|(_, c)| !c.0.is_zero()).map(|(i, c)| {
                    (Monomial::power(s, i as u32), Q::new(c.0.clone(), scale.clone()))
                });
            RatFn::from_poly(MPoly::from_terms(terms))
        };
    let mut out_levels = Vec::with_capacity(levels.len());
    let mut squares = Vec::with_capacity(levels.len());
    for (j, lv) in levels.iter().enumerate() {
        let scale = l.pow(exponent(j));
        out_levels.push(lv.iter().map(|e| to_ratfn(e, &scale)).collect());
        let m = lv.len() - 1;
        // x_0^2 - x_m^2 = (x_0 - x_m)(x_0 + x_m), over scale^2.
        let sq = &(&lv[0] - &lv[m]) * &(&lv[0] + &lv[m]);
        let sq = if j == 0 { -sq } else { sq };
        squares.push(to_ratfn(&sq, &(&scale * &scale)));
    }
    Some(SymJury { levels: out_levels, scaled, squares })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn z(v: &[i64]) -> Zp {
        zp(v.iter().map(|&x| BigInt::from(x)).collect())
    }

    #[test]
    fn exact_division_in_z() {
        let (a, b) = (z(&[-1, 1]), z(&[2, 1]));
        let p = &a * &b;
        assert_eq!(div_exact(&p, &a), Some(b));
        assert_eq!(div_exact(&p, &z(&[1, 1])), None);
        // Divisible over Q but not over Z: (2K + 2) / (2K + 1) is no polynomial,
        // (K + 1) / (2K + 2) is 1/2.
        assert_eq!(div_exact(&z(&[1, 1]), &z(&[2, 2])), None);
    }
}
