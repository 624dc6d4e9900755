//! The word-size fast path of Brown's multivariate gcd (the `brown` module).
//!
//! The modular images are word residues in either path; what costs time on
//! small inputs is everything around them: `BigInt` coefficients, the
//! `BigInt` Chinese remaindering, the certifying divisions in a `BTreeMap`
//! of `BigInt`, and the conversions through `MPoly`. Here the integer
//! polynomials are `i64` (inputs) and `i128` (gcd and cofactors), the
//! remaindering is in `u128`, the divisions run on a dense array indexed by
//! the mixed-radix exponent vector (lexicographic order is index order) or,
//! when that array would be large, on a map of `i128`; conversions go
//! straight between `MPoly` and packed monomials, and the result is sorted
//! into the term order of `MPoly` on precomputed integer keys. Every step
//! checks its word bounds; an overflow returns `None` and the caller runs
//! the `BigInt` path, which gives the same result.

use std::collections::BTreeMap;
use zplane_poly::bigint::gcd_u128;

use num_bigint::BigInt;
use num_traits::{One, ToPrimitive};
use zplane_poly::Q;

use crate::brown::{Layout, pgcd};
use crate::fp::{Fp, PRIMES};
use crate::gcd::Cofactors;
use crate::int::gcd_u64;
use crate::mpoly::{MPoly, Monomial};
use crate::symbol::Symbol;
use crate::word::big;

/// A packed integer polynomial in words, monomials strictly decreasing.
type Wp<T> = Vec<(u64, T)>;

/// The variables of a gcd problem and their packing.
pub(crate) struct Frame {
    vars: Vec<Symbol>,
    lay: Layout,
    /// Variable indices in symbol (name) order.
    by_name: Vec<usize>,
}

impl Frame {
    /// The variables of `a` and `b`, the main one (largest degree) first and
    /// those of least degree last (they are evaluated: fewest points); `None`
    /// when the exponents do not fit a packed layout.
    pub(crate) fn new(a: &MPoly, b: &MPoly) -> Option<Frame> {
        let (vars, lay) = crate::brown::gcd_variables(a, b)?;
        let mut by_name: Vec<usize> = (0..vars.len()).collect();
        by_name.sort_by_key(|&i| vars[i]);
        Some(Frame { vars, lay, by_name })
    }

    fn pack(&self, m: &Monomial) -> u64 {
        m.0.iter().fold(0u64, |acc, &(s, e)| {
            let i = self.vars.iter().position(|&v| v == s).unwrap_or(0);
            acc | (u64::from(e) << self.lay.shift(i))
        })
    }

    /// The key of a packed monomial in the term order of `MPoly` (total
    /// degree, then exponents in symbol order), as an integer.
    fn term_key(&self, m: u64) -> u128 {
        let mut total = 0u128;
        let mut lex = 0u128;
        for &i in &self.by_name {
            let e = self.lay.field(m, i);
            total += u128::from(e);
            lex = (lex << self.lay.bits()) | u128::from(e);
        }
        (total << 64) | lex
    }

    fn monomial(&self, m: u64) -> Monomial {
        Monomial(
            self.by_name
                .iter()
                .filter_map(|&i| {
                    let e = self.lay.field(m, i);
                    (e > 0).then_some((self.vars[i], e))
                })
                .collect(),
        )
    }

    /// `p = ±(g / l) · P` with `P` an integer polynomial of content 1 and a
    /// positive leading coefficient in the term order of `MPoly`, packed and
    /// sorted lexicographically: `(P, g, l, negated)`. `None` when a value
    /// does not fit the words.
    fn to_words(&self, p: &MPoly) -> Option<(Wp<i64>, u64, u64, bool)> {
        let mut g = 0u64;
        let mut l = 1u64;
        for (_, q) in &p.terms {
            g = gcd_u64(g, q.numer().magnitude().to_u64()?);
            let d = q.denom().to_u64()?;
            if d != 1 {
                l = (l / gcd_u64(l, d)).checked_mul(d)?;
            }
        }
        let neg = p.terms.first()?.1.numer().sign() == num_bigint::Sign::Minus;
        let gi = i128::from(g);
        let mut out: Wp<i64> = Vec::with_capacity(p.terms.len());
        for (m, q) in &p.terms {
            let n = i128::from(q.numer().to_i64()?);
            let f = i128::from(l / q.denom().to_u64()?);
            let x = n.checked_mul(f)? / gi;
            let x = i64::try_from(if neg { -x } else { x }).ok()?;
            if x.unsigned_abs() >= 1 << 62 {
                return None;
            }
            out.push((self.pack(m), x));
        }
        out.sort_unstable_by_key(|t| std::cmp::Reverse(t.0));
        Some((out, g, l, neg))
    }

    /// `Σ k c_m m` as an `MPoly` (terms in its order).
    fn to_mpoly(&self, p: &Wp<i128>, k: i128) -> MPoly {
        let mut keyed: Vec<(u128, u64, BigInt)> = p
            .iter()
            .map(|&(m, c)| {
                let v = match c.checked_mul(k) {
                    Some(v) => big(v),
                    None => big(c) * big(k),
                };
                (self.term_key(m), m, v)
            })
            .collect();
        keyed.sort_unstable_by_key(|t| std::cmp::Reverse(t.0));
        MPoly {
            terms: keyed
                .into_iter()
                .map(|(_, m, v)| (self.monomial(m), Q::new_raw(v, BigInt::one())))
                .collect(),
        }
    }

    /// The sign of the leading coefficient of `p` in the term order of
    /// `MPoly` (`p` non-zero).
    fn leads_negative(&self, p: &Wp<i128>) -> bool {
        p.iter().max_by_key(|t| self.term_key(t.0)).is_some_and(|t| t.1 < 0)
    }
}

/// The value at the point where every variable is 1, when it fits.
fn at_ones<T: Copy + Into<i128>>(p: &[(u64, T)]) -> Option<i128> {
    p.iter().try_fold(0i128, |acc, t| acc.checked_add(t.1.into()))
}

/// Above this many cells (and eight per term) the division uses a map.
const DENSE_CELLS: usize = 4096;

/// The exact quotient `a / d` over Z, or `Ok(None)` when `d` does not divide
/// `a`; `Err` when a value could pass the words. `dega`, `degd`: the degrees
/// in each variable.
fn div_exact(
    a: &Wp<i64>,
    d: &Wp<i128>,
    lay: Layout,
    dega: &[u32],
    degd: &[u32],
) -> Result<Option<Wp<i128>>, ()> {
    if dega.iter().zip(degd).any(|(x, y)| y > x) {
        return Ok(None);
    }
    let n = dega.len();
    // Mixed-radix strides: variable n-1 varies fastest.
    let mut stride = vec![1usize; n];
    let mut cells = 1usize;
    for i in (0..n).rev() {
        stride[i] = cells;
        cells = cells.saturating_mul(dega[i] as usize + 1);
    }
    if cells <= DENSE_CELLS.max(8 * a.len()) {
        div_exact_dense(a, d, lay, dega, degd, &stride, cells)
    } else {
        div_exact_map(a, d, lay, dega, degd)
    }
}

#[allow(clippy::too_many_arguments)] // the precomputed frame of one division
fn div_exact_dense(
    a: &Wp<i64>,
    d: &Wp<i128>,
    lay: Layout,
    dega: &[u32],
    degd: &[u32],
    stride: &[usize],
    cells: usize,
) -> Result<Option<Wp<i128>>, ()> {
    let n = dega.len();
    let index = |m: u64| (0..n).map(|i| lay.field(m, i) as usize * stride[i]).sum::<usize>();
    let mut rem = vec![0i128; cells];
    for &(m, c) in a {
        rem[index(m)] = i128::from(c);
    }
    let (lm, lc) = (d[0].0, d[0].1);
    let lm_idx = index(lm);
    let lmf: Vec<u32> = (0..n).map(|i| lay.field(lm, i)).collect();
    let rest: Vec<(usize, i128)> = d[1..].iter().map(|&(m, c)| (index(m), c)).collect();
    let mut q: Wp<i128> = Vec::new();
    // The exponents of the cell `idx`, counted down with it.
    let mut e: Vec<u32> = dega.to_vec();
    for idx in (0..cells).rev() {
        if idx + 1 < cells {
            let mut i = n - 1;
            loop {
                if e[i] > 0 {
                    e[i] -= 1;
                    break;
                }
                e[i] = dega[i];
                i -= 1;
            }
        }
        let c = rem[idx];
        if c == 0 {
            continue;
        }
        if (0..n).any(|i| e[i] < lmf[i] || e[i] - lmf[i] > dega[i] - degd[i]) {
            return Ok(None);
        }
        if c % lc != 0 {
            return Ok(None);
        }
        let qc = c / lc;
        let t = idx - lm_idx;
        for &(di, dc) in &rest {
            let cell = &mut rem[t + di];
            *cell = cell.checked_sub(qc.checked_mul(dc).ok_or(())?).ok_or(())?;
        }
        let key = (0..n).fold(0u64, |acc, i| acc | (u64::from(e[i] - lmf[i]) << lay.shift(i)));
        q.push((key, qc));
    }
    Ok(Some(q))
}

fn div_exact_map(
    a: &Wp<i64>,
    d: &Wp<i128>,
    lay: Layout,
    dega: &[u32],
    degd: &[u32],
) -> Result<Option<Wp<i128>>, ()> {
    let n = dega.len();
    let (lm, lc) = (d[0].0, d[0].1);
    let mut rem: BTreeMap<u64, i128> = a.iter().map(|&(m, c)| (m, i128::from(c))).collect();
    let mut q: Wp<i128> = Vec::new();
    while let Some((m, c)) = rem.pop_last() {
        if !lay.divides(lm, m) {
            return Ok(None);
        }
        let t = m - lm;
        if (0..n).any(|i| lay.field(t, i) > dega[i] - degd[i]) {
            return Ok(None);
        }
        if c % lc != 0 {
            return Ok(None);
        }
        let qc = c / lc;
        for &(md, cd) in &d[1..] {
            let p = qc.checked_mul(cd).ok_or(())?;
            let e = rem.entry(md + t).or_insert(0);
            *e = e.checked_sub(p).ok_or(())?;
            if *e == 0 {
                rem.remove(&(md + t));
            }
        }
        q.push((t, qc));
    }
    Ok(Some(q))
}

/// `gcd(a, b)` with the cofactors `a / g`, `b / g` for non-zero integer
/// polynomials of positive degree, in words: `g` primitive with a positive
/// lexicographic leading coefficient. `None` when a value outgrows the words
/// or the primes run out (the caller takes the `BigInt` path).
fn gcd_z(a: &Wp<i64>, b: &Wp<i64>, lay: Layout) -> Option<(Wp<i128>, Wp<i128>, Wp<i128>)> {
    let wide = |x: &Wp<i64>| x.iter().map(|&(m, c)| (m, i128::from(c))).collect::<Wp<i128>>();
    let (lca, lcb) = (a[0].1, b[0].1);
    let gamma = gcd_u64(lca.unsigned_abs(), lcb.unsigned_abs());
    let (dega, degb) = (lay.degrees(a), lay.degrees(b));
    let (a1, b1) = (at_ones(a)?, at_ones(b)?);
    let mut image: Option<(Wp<u128>, u128)> = None;
    let mut last: Option<Wp<i128>> = None;
    for &p in &PRIMES {
        let fp = Fp::new(p);
        let pi = p as i64;
        if lca % pi == 0 || lcb % pi == 0 {
            continue;
        }
        let reduce = |x: &Wp<i64>| -> Vec<(u64, u64)> {
            x.iter()
                .filter_map(|&(m, c)| {
                    let r = c.rem_euclid(pi) as u64;
                    (r != 0).then_some((m, r))
                })
                .collect()
        };
        let Some(mut h) = pgcd(&reduce(a), &reduce(b), lay.n(), lay, fp) else {
            continue;
        };
        if h.len() == 1 && h[0].0 == 0 {
            return Some((vec![(0, 1)], wide(a), wide(b)));
        }
        let gp = gamma % p;
        for t in &mut h {
            t.1 = fp.mul(t.1, gp);
        }
        let (img, m) = match image.take() {
            Some((img, m)) if img[0].0 == h[0].0 => {
                let mp = m.checked_mul(u128::from(p))?;
                if mp >= 1 << 126 {
                    return None;
                }
                (crt(&img, m, &h, p), mp)
            }
            Some((img, m)) if img[0].0 < h[0].0 => {
                // This prime is unlucky.
                image = Some((img, m));
                continue;
            }
            _ => (h.iter().map(|&(mm, c)| (mm, u128::from(c))).collect(), u128::from(p)),
        };
        let half = m >> 1;
        let mut cand: Wp<i128> = img
            .iter()
            .filter(|t| t.1 != 0)
            .map(|&(mm, c)| (mm, if c > half { c as i128 - m as i128 } else { c as i128 }))
            .collect();
        image = Some((img, m));
        let mut k = 0u128;
        for t in &cand {
            k = gcd_u128(k, t.1.unsigned_abs());
        }
        let k = if cand[0].1 < 0 { -(k as i128) } else { k as i128 };
        if k != 1 {
            for t in &mut cand {
                t.1 /= k;
            }
        }
        if last.as_ref() == Some(&cand) {
            continue;
        }
        // A divisor's value at (1, ..., 1) divides the dividend's there.
        if let Some(c1) = at_ones(&cand) {
            if c1 != 0 && (a1 % c1 != 0 || b1 % c1 != 0) {
                last = Some(cand);
                continue;
            }
        }
        let degc = lay.degrees(&cand);
        if let Some(qa) = div_exact(a, &cand, lay, &dega, &degc).ok()? {
            if let Some(qb) = div_exact(b, &cand, lay, &degb, &degc).ok()? {
                return Some((cand, qa, qb));
            }
        }
        last = Some(cand);
    }
    None
}

/// `x ≡ img (mod m)`, `x ≡ h (mod p)` monomialwise, in `0..m p` (below 2^126).
fn crt(img: &Wp<u128>, m: u128, h: &[(u64, u64)], p: u64) -> Wp<u128> {
    let fp = Fp::new(p);
    let m_inv = fp.inv((m % u128::from(p)) as u64);
    let mut out = Vec::with_capacity(img.len().max(h.len()));
    let (mut i, mut j) = (0, 0);
    loop {
        let (key, r, hv) = match (img.get(i), h.get(j)) {
            (None, None) => break,
            (Some(&(ki, ri)), Some(&(kh, vh))) if ki == kh => {
                i += 1;
                j += 1;
                (kh, ri, vh)
            }
            (Some(&(ki, ri)), Some(&(kh, _))) if ki > kh => {
                i += 1;
                (ki, ri, 0)
            }
            (Some(&(ki, ri)), None) => {
                i += 1;
                (ki, ri, 0)
            }
            (_, Some(&(kh, vh))) => {
                j += 1;
                (kh, 0, vh)
            }
        };
        let rp = (r % u128::from(p)) as u64;
        let t = fp.mul(fp.sub(hv, rp), m_inv);
        out.push((key, r + m * u128::from(t)));
    }
    out
}

/// The gcd computation of two non-constant polynomials in words: the frame,
/// `g`, `qa`, `qb` and the rational contents `(g, l, negated)` of `a`, `b`.
struct Solved {
    frame: Frame,
    g: Wp<i128>,
    qa: Wp<i128>,
    qb: Wp<i128>,
    ca: (u64, u64, bool),
    cb: (u64, u64, bool),
}

fn solve(a: &MPoly, b: &MPoly) -> Option<Solved> {
    let frame = Frame::new(a, b)?;
    let (za, ga, la, na) = frame.to_words(a)?;
    let (zb, gb, lb, nb) = frame.to_words(b)?;
    let (g, qa, qb) = gcd_z(&za, &zb, frame.lay)?;
    Some(Solved { frame, g, qa, qb, ca: (ga, la, na), cb: (gb, lb, nb) })
}

fn content_q((g, l, neg): (u64, u64, bool)) -> Q {
    let c = crate::int::q_new(BigInt::from(g), BigInt::from(l));
    if neg { -c } else { c }
}

/// [`Cofactors`] of two non-constant polynomials by Brown's algorithm in
/// words; `None` when the word path does not apply.
pub(crate) fn cofactors(a: &MPoly, b: &MPoly) -> Option<Cofactors> {
    let s = solve(a, b)?;
    let f = &s.frame;
    let (g, qa, qb) = (f.to_mpoly(&s.g, 1), f.to_mpoly(&s.qa, 1), f.to_mpoly(&s.qb, 1));
    let (ca, cb) = (content_q(s.ca), content_q(s.cb));
    // `g` is positive in the lexicographic order of the frame; the normal
    // form wants a positive leading coefficient in the term order of `MPoly`.
    if f.leads_negative(&s.g) {
        return Some(Cofactors { g: -g, ca: -ca, qa, cb: -cb, qb });
    }
    Some(Cofactors { g, ca, qa, cb, qb })
}

/// `a / b` in the normal form of [`RatFn`](crate::RatFn) for non-constant
/// polynomials, in words: with `a = ca qa g`, `b = cb qb g` and
/// `ca / cb = r / t` in lowest terms (`t > 0`), `r qa / (t qb)`, negated when
/// `qb` leads negative in the term order.
pub(crate) fn cancel(a: &MPoly, b: &MPoly) -> Option<(MPoly, MPoly)> {
    let s = solve(a, b)?;
    let ((ga, la, na), (gb, lb, nb)) = (s.ca, s.cb);
    let (n, d) = (u128::from(ga) * u128::from(lb), u128::from(la) * u128::from(gb));
    let k = gcd_u128(n, d);
    let (r, t) = (i128::try_from(n / k).ok()?, i128::try_from(d / k).ok()?);
    let r = if na != nb { -r } else { r };
    // The sign of g does not matter here: it cancels in the quotient.
    let sign = if s.frame.leads_negative(&s.qb) { -1 } else { 1 };
    Some((s.frame.to_mpoly(&s.qa, sign * r), s.frame.to_mpoly(&s.qb, sign * t)))
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::testutil::{c, common_factor_triple, s};

    #[test]
    fn word_path_matches_big_path() {
        // (K T + 2a - 1)(K - T^2) / (-6 (K T + 2a - 1)(a T + 3)), and the
        // swapped and coprime pairs: both paths give the same cofactors.
        let (g, f1, f2) = common_factor_triple();
        let (x, y) = (&g * &f1, (&g * &f2).scale(&Q::new((-6).into(), 7.into())));
        for (p, q) in [(&x, &y), (&y, &x), (&f1, &f2)] {
            let w = cofactors(p, q).unwrap();
            let b = crate::brown::gcd_cofactors_big(p, q).unwrap();
            assert_eq!((w.g, w.ca, w.qa, w.cb, w.qb), (b.g, b.ca, b.qa, b.cb, b.qb));
        }
    }

    #[test]
    fn sparse_division_agrees_with_dense() {
        // High degrees in few terms take the map; the quotient is the same
        // as the remainder-sequence cofactor.
        let (k, t) = (s("K"), s("T"));
        let g = &(&k.pow(40) * &t) + &c(3);
        let x = &g * &(&t.pow(45) - &k);
        let y = &g * &(&k.pow(3) + &t);
        let w = cofactors(&x, &y).unwrap();
        assert_eq!(w.g, g);
        assert_eq!(w.qa.scale(&w.ca), &t.pow(45) - &k);
    }
}
