//! The exact zoh, foh and impulse conversion of a G(s) with rational poles
//! and rational coefficients, from the structure of the result rather than
//! by rational-function arithmetic.
//!
//! With the poles `p_i` and the period `T` rational, the discrete poles
//! `q_i = e^{p_i T}` are integer powers `u^{e_i}` of one atom `u = e^{gT}`
//! (the expression parser's rule, [`canonical_all`]), and every coefficient
//! of the pulse transfer function is a Laurent polynomial in `u` with
//! rational coefficients. The samples of `F(s) = G(s)/s^h` (`h` the hold's
//! order) are, from the residues `r_{ik}` of `F` ([`laurent`]),
//!
//! ```text
//! f_l = Σ_i u^{e_i l} Σ_k r_{ik} (l T)^{k-1} / (k-1)!,
//! ```
//!
//! the pulse response is `H(w) = (1 - w)^h F(w)` (foh: divided by `T w`),
//! `w = z^-1`, and since `G(z) = N(z)/D(z)` with `D(z) = ∏ (z - q_i)^{m_i}`
//! of degree `n` and `deg N ≤ n`, the numerator is the polynomial part
//! `w^n N(1/w) = D̃(w) H(w) mod w^{n+1}`, `D̃(w) = ∏ (1 - q_i w)^{m_i}`.
//! That is `O(n^2)` products of sparse Laurent polynomials (for one repeated
//! pole, of monomials by binomials): `1/(s + 1)^100` in milliseconds, where
//! the residue rule over rational functions of the atoms took seconds. The
//! result is the same exact rational function as [`c2d_sym`]'s residue
//! rule (both are `Z{·}` of the same partial fractions), in lowest terms,
//! with a monic denominator.
//!
//! [`canonical_all`]: zplane_sym::real::canonical_all
//! [`laurent`]: super::residue::laurent
//! [`c2d_sym`]: super::c2d_sym

use std::collections::BTreeMap;

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Zero};
use zplane_poly::{Poly, Q};
use zplane_sym::{MPoly, RatFn, Symbol};

use super::C2dMethod;
use super::residue::laurent;

/// A Laurent polynomial `Σ c_e u^e` in the one atom with integer
/// coefficients (a common denominator is kept apart), sparse: the sums and
/// products below need no gcd.
type Laurent = BTreeMap<i64, BigInt>;

/// `a += c · u^shift · b`.
fn add_scaled(a: &mut Laurent, b: &Laurent, c: &BigInt, shift: i64) {
    if c.is_zero() {
        return;
    }
    for (e, x) in b {
        let k = e + shift;
        let v = a.entry(k).or_insert_with(BigInt::zero);
        *v += x * c;
        if v.is_zero() {
            a.remove(&k);
        }
    }
}

/// `a += b · c` (a product of Laurent polynomials added in place).
fn add_product(a: &mut Laurent, b: &Laurent, c: &Laurent) {
    for (e, x) in b {
        add_scaled(a, c, x, *e);
    }
}

fn monomial(c: BigInt, e: i64) -> Laurent {
    let mut l = Laurent::new();
    if !c.is_zero() {
        l.insert(e, c);
    }
    l
}

/// The exponent `e` of a discrete pole `q = u^e` given as a rational
/// function, with the atom `u`; `Some((None, 0))` for `q = 1`; `None` when
/// `q` is not a power of one atom.
fn power_of_atom(q: &RatFn) -> Option<(Option<Symbol>, i64)> {
    if let Some(c) = q.as_constant() {
        return c.is_one().then_some((None, 0));
    }
    let (s, n, d) = q.as_univariate()?;
    let monomial_degree = |p: &Poly<Q>| -> Option<i64> {
        let k = p.degree()?;
        (p.coeffs()[..k].iter().all(Zero::is_zero) && p.coeffs()[k].is_one())
            .then(|| i64::try_from(k).ok())?
    };
    Some((Some(s), monomial_degree(&n)? - monomial_degree(&d)?))
}

/// The exact conversion of `G(s) = num(s) / ∏ (s - p_i)^{m_i}` (`num` with
/// the leading coefficient of the denominator divided out, the poles
/// distinct and rational, `T` rational) by zoh, foh or impulse (a strictly
/// proper G for impulse: the direct term is split off before): the
/// numerator and monic denominator over the rational functions of the one
/// atom, in lowest terms; `None` when the discrete poles are not powers of
/// one atom (exponents past the parser's rule's limit), where the caller
/// takes the residue rule over rational functions instead.
pub(crate) fn exact_rational_poles(
    num: &Poly<Q>,
    poles: &[(Q, usize)],
    t: &Q,
    method: C2dMethod,
) -> Option<(Poly<RatFn>, Poly<RatFn>)> {
    let hold = match method {
        C2dMethod::Zoh => 1,
        C2dMethod::Foh => 2,
        C2dMethod::Impulse => 0,
        _ => return None,
    };
    // The atoms, by the parser's rule.
    let args: Vec<RatFn> =
        poles.iter().map(|(p, _)| RatFn::exp(RatFn::from(p.clone() * t.clone()))).collect();
    let atoms = zplane_sym::real::canonical_all(&args).ok()?;
    let mut u: Option<Symbol> = None;
    let mut exps: Vec<i64> = Vec::with_capacity(poles.len());
    for q in &atoms {
        let (s, e) = power_of_atom(q)?;
        if let Some(s) = s {
            if u.is_some_and(|v| v != s) {
                return None;
            }
            u = Some(s);
        }
        exps.push(e);
    }
    // F(s) = G(s)/s^hold: the hold's poles at 0 merged with G's integrators.
    let mut fpoles: Vec<(Q, usize)> = poles.to_vec();
    let mut fexps = exps.clone();
    if hold > 0 {
        match fpoles.iter().position(|(p, _)| p.is_zero()) {
            Some(i) => fpoles[i].1 += hold,
            None => {
                fpoles.push((Q::zero(), hold));
                fexps.push(0);
            }
        }
    }
    let n: usize = poles.iter().map(|(_, m)| m).sum();
    let factors = [num.clone()];
    // The sample polynomials c P_i(l) = Σ_k α_ik l^k with integer α_ik:
    // P_i(l) = Σ_k r_{i,k+1} (l T)^k / k!, T = a/b, and c the least common
    // denominator of the β_ik = r_{i,k+1} a^k / (b^k k!).
    let (ta, tb) = (t.numer().clone(), t.denom().clone());
    let mut betas: Vec<Vec<Q>> = Vec::with_capacity(fpoles.len());
    for i in 0..fpoles.len() {
        let r = laurent(&factors, &fpoles, i);
        let mut scale = Q::one();
        let mut row = Vec::with_capacity(r.len());
        for (k, rk) in r.iter().enumerate() {
            if k > 0 {
                scale *= Q::new(ta.clone(), tb.clone() * BigInt::from(k));
            }
            row.push(rk * &scale);
        }
        betas.push(row);
    }
    let c = betas.iter().flatten().fold(BigInt::one(), |acc, b| acc.lcm(b.denom()));
    let alphas: Vec<Vec<BigInt>> = betas
        .iter()
        .map(|row| row.iter().map(|b| (b * Q::from_integer(c.clone())).to_integer()).collect())
        .collect();
    // c f_l for l = 0 … n + 1 (foh reads one sample ahead).
    let samples = n + 2;
    let mut f: Vec<Laurent> = Vec::with_capacity(samples);
    for l in 0..samples {
        let li = i64::try_from(l).ok()?;
        let lb = BigInt::from(l);
        let mut fl = Laurent::new();
        for (alpha, &e) in alphas.iter().zip(&fexps) {
            let v = alpha.iter().rev().fold(BigInt::zero(), |v, a| v * &lb + a);
            add_scaled(&mut fl, &monomial(v, 0), &BigInt::one(), e.checked_mul(li)?);
        }
        f.push(fl);
    }
    // H(w) = (1 - w)^hold F(w); foh divided by T w: b/a times the second
    // differences from l = 1 on (f_0 = 0 exactly, F having relative degree
    // ≥ 2). The common denominator of H is `den`.
    let mut h = f;
    for _ in 0..hold {
        for l in (1..h.len()).rev() {
            let prev = h[l - 1].clone();
            add_scaled(&mut h[l], &prev, &-BigInt::one(), 0);
        }
    }
    let mut den_h = c;
    if method == C2dMethod::Foh {
        h = h[1..].iter().map(|x| x.iter().map(|(e, v)| (*e, v * &tb)).collect()).collect();
        den_h *= &ta;
    }
    // D̃(w) = ∏ (1 - u^{e_i} w)^{m_i}, integer coefficients in u.
    let mut dt: Vec<Laurent> = vec![monomial(BigInt::one(), 0)];
    for (&(_, m), &e) in poles.iter().zip(&exps) {
        for _ in 0..m {
            dt.push(Laurent::new());
            for k in (1..dt.len()).rev() {
                let prev = dt[k - 1].clone();
                add_scaled(&mut dt[k], &prev, &-BigInt::one(), e);
            }
        }
    }
    // N(w) = D̃(w) H(w) mod w^{n+1}; N(z) = Σ_k N_k z^{n-k}.
    let mut nw: Vec<Laurent> = vec![Laurent::new(); n + 1];
    for (k, nk) in nw.iter_mut().enumerate() {
        for j in 0..=k {
            add_product(nk, &dt[j], &h[k - j]);
        }
    }
    let mut numz: Vec<Laurent> = nw.into_iter().rev().collect();
    // Lowest terms: divide (z - u^{e_i}) out while the numerator vanishes there.
    let mut mults: Vec<usize> = poles.iter().map(|(_, m)| *m).collect();
    for (i, &e) in exps.iter().enumerate() {
        while mults[i] > 0 && numz.len() > 1 && vanishes_at(&numz, e) {
            numz = divide_linear(&numz, e);
            mults[i] -= 1;
        }
    }
    while numz.last().is_some_and(BTreeMap::is_empty) {
        numz.pop();
    }
    // D(z) = ∏ (z - u^{e_i})^{m_i}, ascending.
    let mut den: Vec<Laurent> = vec![monomial(BigInt::one(), 0)];
    for (&m, &e) in mults.iter().zip(&exps) {
        for _ in 0..m {
            den.insert(0, Laurent::new());
            for k in 0..den.len() - 1 {
                let next = den[k + 1].clone();
                add_scaled(&mut den[k], &next, &-BigInt::one(), e);
            }
        }
    }
    let one = BigInt::one();
    let num_out: Vec<RatFn> = numz.iter().map(|l| laurent_to_ratfn(l, &den_h, u)).collect();
    let den_out: Vec<RatFn> = den.iter().map(|l| laurent_to_ratfn(l, &one, u)).collect();
    Some((Poly::from_ascending(num_out), Poly::from_ascending(den_out)))
}

/// Whether `Σ_k a_k z^k` vanishes at `z = u^e` (an exact test).
fn vanishes_at(a: &[Laurent], e: i64) -> bool {
    let mut v = Laurent::new();
    for (k, ak) in a.iter().enumerate() {
        add_scaled(&mut v, ak, &BigInt::one(), e * k as i64);
    }
    v.is_empty()
}

/// `a(z) / (z - u^e)` for an `a` that vanishes at `u^e` (synthetic division,
/// from the top: `b_{k-1} = a_k + u^e b_k`).
fn divide_linear(a: &[Laurent], e: i64) -> Vec<Laurent> {
    let d = a.len() - 1;
    let mut b: Vec<Laurent> = vec![Laurent::new(); d];
    let mut carry = Laurent::new();
    for k in (1..=d).rev() {
        let mut bk = a[k].clone();
        add_scaled(&mut bk, &carry, &BigInt::one(), e);
        carry = bk.clone();
        b[k - 1] = bk;
    }
    b
}

/// `(Σ c_e u^e) / den` as a rational function: `(Σ c_e u^{e - e_min}) /
/// (den u^{-e_min})`.
fn laurent_to_ratfn(l: &Laurent, den: &BigInt, u: Option<Symbol>) -> RatFn {
    let q = |x: &BigInt| Q::new(x.clone(), den.clone());
    let Some(u) = u else {
        return RatFn::constant(l.get(&0).map_or_else(Q::zero, q));
    };
    let Some((&lo, _)) = l.iter().next() else {
        return RatFn::zero_value();
    };
    let low = lo.min(0);
    let mut c: Vec<Q> = Vec::new();
    for (&e, x) in l {
        let k = usize::try_from(e - low).unwrap_or(0);
        if c.len() <= k {
            c.resize(k + 1, Q::zero());
        }
        c[k] = q(x);
    }
    let num = MPoly::from_univariate(u, &Poly::from_ascending(c));
    if low == 0 {
        return RatFn::from_poly(num);
    }
    let mut d = vec![Q::zero(); usize::try_from(-low).unwrap_or(0) + 1];
    if let Some(top) = d.last_mut() {
        *top = Q::one();
    }
    let den = MPoly::from_univariate(u, &Poly::from_ascending(d));
    RatFn::try_new(num, den).unwrap_or_else(|_| RatFn::zero_value())
}
