//! The Z-transform of a rational F(s) by residues, over any coefficient field.
//!
//! Write `F(s) = N(s) / ∏ (s - p_i)^{m_i}` (strictly proper) as partial
//! fractions `Σ_i Σ_{k=1}^{m_i} r_{ik} / (s - p_i)^k`. The Laurent
//! coefficients come from the Taylor series of `H_i(s) = N(s) / ∏_{j≠i} (s -
//! p_j)^{m_j}` at `p_i`: `r_{ik} = h_{m_i - k}` (series division, exact in an
//! exact field). The inverse Laplace transform of `1/(s-p)^k` is
//! `t^{k-1} e^{pt}/(k-1)!`; sampled at `t = lT` it is `T^{k-1} l^{k-1} q^l /
//! (k-1)!` with `q = e^{pT}`, whose Z-transform is (with `x = q/z`)
//!
//! ```text
//! Σ_l l^n x^l = x A_n(x) / (1 - x)^{n+1}        (A_n the Eulerian polynomial)
//! Z{1/(s-p)^{n+1}} = T^n/n! · S_n(z, q) / (z - q)^{n+1},
//! S_0 = z,   S_n = Σ_{j=0}^{n-1} E(n, j) q^{j+1} z^{n-j}   (n ≥ 1),
//! ```
//!
//! the same as `(1/n!) ∂^n/∂p^n [z/(z - e^{pT})]`. The modified Z-transform
//! `Z_m{F} = z^-1 Σ_l f((l + μ)T) z^-l` expands `(l + μ)^n` binomially:
//!
//! ```text
//! Z_m{1/(s-p)^{n+1}} = T^n/n! · q^μ Σ_j C(n, j) μ^{n-j} (S_j / z) (z - q)^{n-j} / (z - q)^{n+1}.
//! ```
//!
//! `q` and `q^μ = e^{pμT}` are supplied by the caller, so the rule runs over
//! `Complex64` (numeric exponentials), exact rationals (`p = 0` gives `q = 1`)
//! and symbolic fields with exponential atoms alike.
//!
//! # References
//! Textbook chapter 4, table of Z-transforms; E. I. Jury, *Theory and
//! Application of the z-Transform Method* (1964), modified Z-transform.

use zplane_poly::{FieldCoeff, Poly};

/// One pole of F(s) with what the transform needs of it.
#[derive(Debug, Clone)]
pub(crate) struct ZPole<C> {
    /// Its multiplicity.
    pub(crate) mult: usize,
    /// `q = e^{pT}`.
    pub(crate) q: C,
    /// `q^μ = e^{pμT}` for the modified transform (unused otherwise).
    pub(crate) q_mu: C,
}

/// `N(p + u) mod u^m` for `N` given as a product of factors.
fn taylor_product<C: FieldCoeff>(factors: &[Poly<C>], p: &C, m: usize) -> Vec<C> {
    let shift = Poly::from_ascending(vec![p.clone(), C::one()]);
    let mut acc = vec![C::one()];
    for f in factors {
        let g = f.compose(&shift);
        acc = series_mul(&acc, g.coeffs(), m);
    }
    acc.resize(m, C::zero());
    acc
}

/// `(a b) mod u^m`.
fn series_mul<C: FieldCoeff>(a: &[C], b: &[C], m: usize) -> Vec<C> {
    let mut c = vec![C::zero(); m.min(a.len() + b.len().max(1) - 1).max(1)];
    for (i, x) in a.iter().enumerate().take(m) {
        for (j, y) in b.iter().enumerate() {
            if i + j >= c.len() {
                break;
            }
            c[i + j] = c[i + j].clone() + x.clone() * y.clone();
        }
    }
    c
}

/// `(a / b) mod u^m`, `b_0 ≠ 0`.
fn series_div<C: FieldCoeff>(a: &[C], b: &[C], m: usize) -> Vec<C> {
    let b0inv = b[0].inv();
    let mut q: Vec<C> = Vec::with_capacity(m);
    for k in 0..m {
        let mut s = a.get(k).cloned().unwrap_or_else(C::zero);
        for j in 1..=k {
            if let Some(bj) = b.get(j) {
                s = s - bj.clone() * q[k - j].clone();
            }
        }
        q.push(s * b0inv.clone());
    }
    q
}

/// The Laurent coefficients `[r_1, …, r_m]` of `N(s)/∏(s - p_j)^{m_j}` at
/// pole `i` (`r_k` multiplies `1/(s - p_i)^k`); `N` is the product of
/// `num_factors`. The poles must be distinct.
pub(crate) fn laurent<C: FieldCoeff>(
    num_factors: &[Poly<C>],
    poles: &[(C, usize)],
    i: usize,
) -> Vec<C> {
    let (p, m) = (&poles[i].0, poles[i].1);
    if m == 1 {
        // A simple pole: r_1 = N(p) / ∏_{j≠i} (p - p_j)^{m_j}, the series
        // below truncated to their constant terms (the same products,
        // without a vector per factor).
        let a = num_factors.iter().fold(C::one(), |acc, f| acc * f.eval(p));
        let mut b = C::one();
        for (j, (pj, mj)) in poles.iter().enumerate() {
            if j != i {
                let d = p.clone() - pj.clone();
                for _ in 0..*mj {
                    b = b * d.clone();
                }
            }
        }
        return vec![a * b.inv()];
    }
    let a = taylor_product(num_factors, p, m);
    // ∏_{j≠i} (p - p_j + u)^{m_j} mod u^m
    let mut b = vec![C::one()];
    for (j, (pj, mj)) in poles.iter().enumerate() {
        if j == i {
            continue;
        }
        let lin = [p.clone() - pj.clone(), C::one()];
        for _ in 0..*mj {
            b = series_mul(&b, &lin, m);
        }
    }
    let h = series_div(&a, &b, m);
    // r_k = h_{m-k}
    (1..=m).map(|k| h[m - k].clone()).collect()
}

/// The next row of the Eulerian triangle: `E(k, j)`, `j = 0 … k-1`, from
/// row `k - 1` by `E(k, j) = (j + 1) E(k-1, j) + (k - j) E(k-1, j-1)` in the
/// coefficient field: exact over exact fields at every order (fixed-width
/// integers overflow above `k = 34`), and with sums of positive terms only,
/// so to a relative `k ε` in floating point. Row 1 is `[1]`.
fn eulerian_next<C: FieldCoeff>(row: &[C], k: usize) -> Vec<C> {
    let mut next = vec![C::zero(); k];
    for (j, e) in next.iter_mut().enumerate() {
        if j < row.len() {
            *e = e.clone() + C::from_i64(j as i64 + 1) * row[j].clone();
        }
        if j >= 1 && j - 1 < row.len() {
            *e = e.clone() + C::from_i64((k - j) as i64) * row[j - 1].clone();
        }
    }
    next
}

/// Rows `1 … n` of the Eulerian triangle, each from the one before
/// ([`eulerian_next`]): `O(n^2)` operations for all of them.
fn eulerian_rows<C: FieldCoeff>(n: usize) -> Vec<Vec<C>> {
    let mut rows: Vec<Vec<C>> = Vec::with_capacity(n);
    if n >= 1 {
        rows.push(vec![C::one()]);
    }
    for k in 2..=n {
        let next = eulerian_next(&rows[k - 2], k);
        rows.push(next);
    }
    rows
}

/// Row `n` of the Eulerian triangle ([`eulerian_rows`]).
#[cfg(test)]
fn eulerian_row<C: FieldCoeff>(n: usize) -> Vec<C> {
    eulerian_rows::<C>(n).pop().unwrap_or_default()
}

/// `S_n(z, q)`: `z` for `n = 0`, else `Σ_j E(n, j) q^{j+1} z^{n-j}`, from
/// the Eulerian row `e = E(n, ·)` and the powers `q_pows[j] = q^{j+1}`.
fn s_poly_from<C: FieldCoeff>(n: usize, e: &[C], q_pows: &[C]) -> Poly<C> {
    if n == 0 {
        return Poly::x();
    }
    let mut c = vec![C::zero(); n + 1];
    for (j, ej) in e.iter().enumerate() {
        c[n - j] = ej.clone() * q_pows[j].clone();
    }
    Poly::from_ascending(c)
}

/// `S_n(z, q)` ([`s_poly_from`]) on its own.
fn s_poly<C: FieldCoeff>(n: usize, q: &C) -> Poly<C> {
    if n == 0 {
        return Poly::x();
    }
    let e = eulerian_rows::<C>(n).pop().unwrap_or_default();
    s_poly_from(n, &e, &q_powers(q, n))
}

/// `[q, q^2, …, q^n]`.
fn q_powers<C: FieldCoeff>(q: &C, n: usize) -> Vec<C> {
    let mut v: Vec<C> = Vec::with_capacity(n);
    for j in 0..n {
        let next = if j == 0 { q.clone() } else { v[j - 1].clone() * q.clone() };
        v.push(next);
    }
    v
}

fn factorial<C: FieldCoeff>(n: usize) -> C {
    (1..=n).fold(C::one(), |acc, k| acc * C::from_i64(k as i64))
}

fn binomial<C: FieldCoeff>(n: usize, k: usize) -> C {
    factorial::<C>(n) / (factorial::<C>(k) * factorial::<C>(n - k))
}

/// The numerator `M_i(z)` of the pole's contribution `M_i(z)/(z - q)^m` to
/// `Z{F}` (plain, `mu = None`) or to `Z_m{F}` (modified, `mu = Some(μ)`), given
/// the Laurent coefficients `r = [r_1, …, r_m]`.
///
/// The plain numerator `Σ_n c_n S_n(z, q) (z - q)^{m-1-n}`, `c_n = r_{n+1}
/// T^n/n!`, is summed in Horner form over the factor `(z - q)`, the
/// Eulerian rows, the powers of `q` and the `T^n/n!` each built once from
/// the one before: `O(m^2)` field operations for a pole of multiplicity
/// `m` (the sum of products term by term, each row afresh, was `O(m^3)`:
/// 10 s for the exact `1/(s + 1)^100`).
pub(crate) fn pole_numerator<C: FieldCoeff>(
    pole: &ZPole<C>,
    r: &[C],
    t: &C,
    mu: Option<&C>,
) -> Poly<C> {
    let m = pole.mult;
    if m == 1 && mu.is_none() {
        // Z{r_1/(s - p)} = r_1 z/(z - q): the general sum below with n = 0.
        return Poly::from_ascending(vec![C::zero(), r[0].clone()]);
    }
    let Some(mu) = mu else {
        return plain_numerator(&pole.q, r, t);
    };
    let zq = Poly::from_ascending(vec![-pole.q.clone(), C::one()]);
    let mut zq_pows = vec![Poly::one()];
    for _ in 0..m {
        let next = zq_pows.last().map(|x| x * &zq).unwrap_or_default();
        zq_pows.push(next);
    }
    let mut acc = Poly::zero();
    let mut tn = C::one();
    for (k, rk) in r.iter().enumerate() {
        // k = n: the term r_{n+1} / (s - p)^{n+1}
        let n = k;
        if !rk.is_zero() {
            let coef = rk.clone() * tn.clone() / factorial::<C>(n);
            let mut b = Poly::zero();
            let mut mu_pow = vec![C::one()];
            for _ in 0..n {
                let next = mu_pow.last().cloned().unwrap_or_else(C::one) * mu.clone();
                mu_pow.push(next);
            }
            for j in 0..=n {
                let sj = s_poly::<C>(j, &pole.q);
                // S_j is divisible by z: drop the lowest (zero) coefficient.
                let sj_over_z = Poly::from_ascending(sj.coeffs()[1..].to_vec());
                let c = binomial::<C>(n, j) * mu_pow[n - j].clone();
                b += (&sj_over_z * &zq_pows[n - j]).scale(&c);
            }
            let body = (&b * &zq_pows[m - n - 1]).scale(&pole.q_mu);
            acc += body.scale(&coef);
        }
        tn = tn * t.clone();
    }
    acc
}

/// The plain numerator of [`pole_numerator`]: `Σ_{n<m} c_n S_n(z, q) (z -
/// q)^{m-1-n}` with `c_n = r_{n+1} T^n / n!`, in Horner form
/// `acc ← acc (z - q) + c_n S_n` on ascending coefficients.
fn plain_numerator<C: FieldCoeff>(q: &C, r: &[C], t: &C) -> Poly<C> {
    let m = r.len();
    let q_pows = q_powers(q, m);
    let mut acc: Vec<C> = Vec::with_capacity(m + 1);
    let mut row: Vec<C> = Vec::new();
    // c = T^n / n!
    let mut c = C::one();
    for (n, rn) in r.iter().enumerate() {
        if n > 0 {
            mul_linear_pow(&mut acc, q, 1);
            c = c * t.clone() / C::from_i64(n as i64);
            row = if n == 1 { vec![C::one()] } else { eulerian_next(&row, n) };
        }
        if rn.is_zero() {
            continue;
        }
        let coef = rn.clone() * c.clone();
        // deg acc ≤ n + 1 (S_0 = z times (z - q)^n).
        if acc.len() < n + 2 {
            acc.resize(n + 2, C::zero());
        }
        if n == 0 {
            acc[1] = acc[1].clone() + coef;
            continue;
        }
        // + coef S_n: the coefficient of z^{n-j} is E(n, j) q^{j+1}.
        for (j, ej) in row.iter().enumerate() {
            acc[n - j] = acc[n - j].clone() + coef.clone() * ej.clone() * q_pows[j].clone();
        }
    }
    Poly::from_ascending(acc)
}

/// `c ← c (z - q)^m` on ascending coefficients, in place (`O(m len c)`);
/// high zero coefficients are kept (the caller trims).
fn mul_linear_pow<C: FieldCoeff>(c: &mut Vec<C>, q: &C, m: usize) {
    for _ in 0..m {
        // (z - q) Σ c_k z^k: new_k = c_{k-1} - q c_k
        let Some(top) = c.last().cloned() else { return };
        c.push(top);
        for k in (1..c.len() - 1).rev() {
            c[k] = c[k - 1].clone() - q.clone() * c[k].clone();
        }
        c[0] = C::zero() - q.clone() * c[0].clone();
    }
}

/// `acc += a b` on ascending coefficients (`acc` grown as needed).
fn add_product<C: FieldCoeff>(acc: &mut Vec<C>, a: &[C], b: &[C]) {
    if a.is_empty() || b.is_empty() {
        return;
    }
    if acc.len() < a.len() + b.len() - 1 {
        acc.resize(a.len() + b.len() - 1, C::zero());
    }
    for (i, x) in a.iter().enumerate() {
        if x.is_zero() {
            continue;
        }
        for (j, y) in b.iter().enumerate() {
            acc[i + j] = acc[i + j].clone() + x.clone() * y.clone();
        }
    }
}

/// The discrete rational function `Σ_i M_i(z)/(z - q_i)^{m_i}`, times
/// `(z - 1)^hold / z^drop_z`, as a numerator and denominator.
///
/// `hold` factors `(z - 1)` cancel against the pole `q = 1` (index
/// `zero_pole`, which must have multiplicity ≥ `hold`); `drop_z` powers of `z`
/// divide the numerator exactly (every plain `M_i` has the factor `z`).
pub(crate) fn assemble<C: FieldCoeff>(
    poles: &[ZPole<C>],
    numerators: &[Poly<C>],
    hold: usize,
    zero_pole: Option<usize>,
    drop_z: usize,
) -> (Poly<C>, Poly<C>) {
    // The sum over the poles other than q = 1 as one fraction N/D,
    // D = ∏ (z - q_i)^{m_i}, accumulated pole by pole:
    // N <- N (z - q_i)^{m_i} + M_i D, D <- D (z - q_i)^{m_i}. Each step costs
    // O(m_i deg D) (linear factors, and deg M_i <= m_i), so the whole sum is
    // O(n^2) instead of one product of all other factors per pole (O(n^3)).
    // Both accumulate in place on coefficient vectors (one allocation each).
    let total: usize = poles.iter().map(|p| p.mult).sum();
    let mut n_acc: Vec<C> = Vec::with_capacity(total + 2);
    let mut d_acc: Vec<C> = Vec::with_capacity(total + 2);
    d_acc.push(C::one());
    for (i, (pl, mi)) in poles.iter().zip(numerators).enumerate() {
        if Some(i) == zero_pole {
            continue;
        }
        mul_linear_pow(&mut n_acc, &pl.q, pl.mult);
        add_product(&mut n_acc, mi.coeffs(), &d_acc);
        mul_linear_pow(&mut d_acc, &pl.q, pl.mult);
    }
    // With the pole at q = 1 (multiplicity m_0, lowered to e_0 = m_0 - hold by
    // the hold's (z - 1)^hold):
    // (z - 1)^hold (N/D + M_0/(z - 1)^{m_0}) = (N (z - 1)^{m_0} + M_0 D) / (D (z - 1)^{e_0}).
    let one = C::one();
    if let Some(i0) = zero_pole {
        let m0 = poles[i0].mult;
        mul_linear_pow(&mut n_acc, &one, m0);
        add_product(&mut n_acc, numerators[i0].coeffs(), &d_acc);
        mul_linear_pow(&mut d_acc, &one, m0 - hold);
    }
    let (num, den) = (Poly::from_ascending(n_acc), Poly::from_ascending(d_acc));
    let num = if drop_z > 0 && !num.is_zero() {
        let v = num.valuation().min(drop_z);
        let c = num.coeffs()[v..].to_vec();
        let mut p = Poly::from_ascending(c);
        if v < drop_z {
            // Not divisible (rounding left a tiny constant): keep z in the denominator.
            return (p, den.shift_up(drop_z - v));
        }
        p = p.with_var(zplane_poly::Var::Z);
        p
    } else {
        num
    };
    (num, den)
}

#[cfg(test)]
mod tests {
    use super::*;
    use zplane_poly::Q;

    fn q(n: i64, d: i64) -> Q {
        Q::new(n.into(), d.into())
    }

    #[test]
    fn eulerian_rows() {
        assert_eq!(eulerian_row::<f64>(1), vec![1.0]);
        assert_eq!(eulerian_row::<f64>(3), vec![1.0, 4.0, 1.0]);
        assert_eq!(eulerian_row::<f64>(4), vec![1.0, 11.0, 11.0, 1.0]);
    }

    #[test]
    fn laurent_of_repeated_pole() {
        // 1/(s^2 (s + 1)) = 1/s^2 - 1/s + 1/(s + 1)
        let poles = vec![(q(0, 1), 2), (q(-1, 1), 1)];
        let r0 = laurent(&[Poly::one()], &poles, 0);
        assert_eq!(r0, vec![q(-1, 1), q(1, 1)]);
        let r1 = laurent(&[Poly::one()], &poles, 1);
        assert_eq!(r1, vec![q(1, 1)]);
    }

    #[test]
    fn double_integrator_transform_is_exact() {
        // Z{1/s^3} = T^2 z (z + 1) / (2 (z - 1)^3) (table entry t^2/2).
        let t = q(1, 10);
        let pole = ZPole { mult: 3, q: q(1, 1), q_mu: q(1, 1) };
        let r = laurent(&[Poly::one()], &[(q(0, 1), 3)], 0);
        let m = pole_numerator(&pole, &r, &t, None);
        // T^2/2 (z^2 + z) = 1/200 z^2 + 1/200 z
        assert_eq!(m, Poly::from_descending([q(1, 200), q(1, 200), q(0, 1)]));
    }

    #[test]
    fn modified_transform_at_mu_one_is_the_plain_transform_minus_f0() {
        // 1/(s-p)^2 with p = 0: f(t) = t, f(0) = 0, so Z_1 = z^-1 Σ f((l+1)T) z^-l
        // = Z{f} (f(0) = 0). Here with q = 1: Z{t} = T z/(z-1)^2, Z_1 = T z/(z-1)^2.
        let t = q(1, 5);
        let pole = ZPole { mult: 2, q: q(1, 1), q_mu: q(1, 1) };
        let r = vec![q(0, 1), q(1, 1)];
        let plain = pole_numerator(&pole, &r, &t, None);
        let modified = pole_numerator(&pole, &r, &t, Some(&q(1, 1)));
        assert_eq!(plain, modified);
        assert_eq!(plain, Poly::from_descending([q(1, 5), q(0, 1)]));
    }
}
