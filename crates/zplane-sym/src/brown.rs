//! Brown's dense modular gcd of multivariate polynomials over Z.
//!
//! Method (W. S. Brown, *On Euclid's algorithm and the computation of
//! polynomial greatest common divisors*, J. ACM 18, 1971; Geddes, Czapor and
//! Labahn, *Algorithms for Computer Algebra*, 1992, §7.4, algorithms MGCD and
//! PGCD):
//!
//! * over Z: the gcd is computed modulo word-size primes, each image made to
//!   have the leading coefficient `γ = gcd(lc a, lc b)` (lexicographic leading
//!   coefficients are integers), and the images are combined by Chinese
//!   remaindering; after each prime the symmetric image's primitive part is
//!   tried by exact division of both inputs, so the result never depends on
//!   luck (an unlucky prime, which gives an image of too high a degree, only
//!   costs time, and its image is discarded as soon as a lower one appears);
//! * modulo p, in variables `x_1..x_k`: the content in the last variable
//!   `x_k` (a gcd in `Z_p[x_k]`) is split off, the primitive parts are
//!   evaluated at points `x_k = α`, their gcds computed recursively in
//!   `x_1..x_{k-1}`, scaled to the value at `α` of `gcd(lc a, lc b)` (in
//!   `Z_p[x_k]`), and interpolated (Newton) from as many points as the degree
//!   bound `deg γ + min(deg_{x_k} a, deg_{x_k} b)` requires; images of too high
//!   a degree (unlucky points) are discarded by comparing leading monomials.
//!
//! The exact divisions that certify the result also give the cofactors
//! `a / g` and `b / g`, which cancellation needs anyway.
//!
//! Exponents are packed into one `u64` (variable 1 in the most significant
//! field) so that the lexicographic order is the integer order and a
//! monomial product is an addition; the caller chooses the layout and falls
//! back to the primitive remainder sequence when it does not fit.

use std::collections::BTreeMap;

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};
use zplane_poly::Q;

use crate::fp::{Fp, PRIMES};
use crate::gcd::Cofactors;
use crate::mpoly::{MPoly, Monomial};
use crate::symbol::Symbol;

/// Packed exponents of `n` variables, `bits` bits each, variable 0 in the
/// most significant field.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Layout {
    n: usize,
    bits: u32,
}

impl Layout {
    /// The layout for `n` variables of degree at most `max_deg`, if one fits.
    pub(crate) fn new(n: usize, max_deg: u32) -> Option<Layout> {
        if n == 0 {
            return None;
        }
        let bits = (64 / n as u32).min(32);
        if bits == 0 || u64::from(max_deg) >= (1u64 << bits) {
            return None;
        }
        Some(Layout { n, bits })
    }

    #[inline]
    pub(crate) fn shift(self, i: usize) -> u32 {
        (self.n - 1 - i) as u32 * self.bits
    }

    /// The number of variables.
    pub(crate) fn n(self) -> usize {
        self.n
    }

    /// The bits of each exponent field.
    pub(crate) fn bits(self) -> u32 {
        self.bits
    }

    #[inline]
    fn mask(self) -> u64 {
        (1u64 << self.bits) - 1
    }

    #[inline]
    pub(crate) fn field(self, m: u64, i: usize) -> u32 {
        ((m >> self.shift(i)) & self.mask()) as u32
    }

    /// Whether the monomial `d` divides `m` (every exponent of `d` at most
    /// that of `m`).
    pub(crate) fn divides(self, d: u64, m: u64) -> bool {
        (0..self.n).all(|i| self.field(d, i) <= self.field(m, i))
    }

    /// The exponents of each variable, fieldwise maximum over the terms.
    pub(crate) fn degrees<T>(self, a: &[(u64, T)]) -> Vec<u32> {
        let mut d = vec![0; self.n];
        for (m, _) in a {
            for (i, di) in d.iter_mut().enumerate() {
                *di = (*di).max(self.field(*m, i));
            }
        }
        d
    }
}

/// A sparse polynomial modulo p: terms `(packed monomial, residue)`, residues
/// non-zero, monomials strictly decreasing.
pub(crate) type Sp = Vec<(u64, u64)>;

/// A polynomial in the variables before `v` with coefficients in `Z_p[x_v]`:
/// `(packed monomial with x_v's field zero, dense coefficient in x_v)`,
/// monomials strictly decreasing, coefficients non-zero.
type Split = Vec<(u64, Vec<u64>)>;

/// A sparse integer polynomial, monomials strictly decreasing.
pub(crate) type Zp = Vec<(u64, BigInt)>;

fn split(a: &Sp, lay: Layout, v: usize) -> Split {
    let sh = lay.shift(v);
    let fmask = lay.mask() << sh;
    let mut out: Split = Vec::new();
    for &(m, c) in a {
        let key = m & !fmask;
        let e = ((m & fmask) >> sh) as usize;
        match out.last_mut() {
            Some((k, poly)) if *k == key => poly[e] = c,
            _ => {
                let mut poly = vec![0; e + 1];
                poly[e] = c;
                out.push((key, poly));
            }
        }
    }
    out
}

fn unsplit(s: &Split, lay: Layout, v: usize) -> Sp {
    let sh = lay.shift(v);
    let mut out = Vec::new();
    for (key, poly) in s {
        for (e, &c) in poly.iter().enumerate().rev() {
            if c != 0 {
                out.push((key | ((e as u64) << sh), c));
            }
        }
    }
    out
}

fn eval_split(s: &Split, fp: Fp, alpha: u64) -> Sp {
    s.iter()
        .filter_map(|(k, poly)| {
            let v = fp.eval(poly, alpha);
            (v != 0).then_some((*k, v))
        })
        .collect()
}

/// The content of a split polynomial (monic gcd of its coefficients).
fn split_content(s: &Split, fp: Fp) -> Vec<u64> {
    let mut g: Vec<u64> = Vec::new();
    for (_, c) in s {
        g = fp.gcd(&g, c);
        if g.len() == 1 {
            break;
        }
    }
    g
}

fn split_div(s: &mut Split, c: &[u64], fp: Fp) -> Option<()> {
    if c.len() == 1 {
        return Some(());
    }
    for (_, poly) in s.iter_mut() {
        *poly = fp.div_exact(poly, c)?;
    }
    Some(())
}

fn make_monic(a: &mut Sp, fp: Fp) {
    if let Some(&(_, l)) = a.first() {
        if l != 1 {
            let inv = fp.inv(l);
            for t in a.iter_mut() {
                t.1 = fp.mul(t.1, inv);
            }
        }
    }
}

/// The points `x = α` tried in turn: distinct residues, spread so that
/// structured inputs (factors such as `x - 1`) rarely meet an unlucky one.
fn point(i: u64, fp: Fp) -> u64 {
    fp.reduce(i.wrapping_mul(1_000_003) + 12_345)
}

/// The monic gcd modulo p of two non-zero polynomials in the variables
/// `0..k`; `None` when the field has too few points (never for word primes
/// and sane degrees).
pub(crate) fn pgcd(a: &Sp, b: &Sp, k: usize, lay: Layout, fp: Fp) -> Option<Sp> {
    let is_const = |x: &Sp| x.len() == 1 && x[0].0 == 0;
    if is_const(a) || is_const(b) {
        return Some(vec![(0, 1)]);
    }
    if k == 1 {
        let sh = lay.shift(0);
        let dense = |x: &Sp| {
            let mut d = vec![0; (x[0].0 >> sh) as usize + 1];
            for &(m, c) in x {
                d[(m >> sh) as usize] = c;
            }
            d
        };
        let g = fp.gcd(&dense(a), &dense(b));
        return Some(
            g.iter()
                .enumerate()
                .rev()
                .filter(|&(_, &c)| c != 0)
                .map(|(e, &c)| ((e as u64) << sh, c))
                .collect(),
        );
    }
    let v = k - 1;
    let (mut sa, mut sb) = (split(a, lay, v), split(b, lay, v));
    let deg_v = |s: &Split| s.iter().map(|(_, p)| p.len() - 1).max().unwrap_or(0);
    if deg_v(&sa) == 0 && deg_v(&sb) == 0 {
        // Neither involves x_v.
        return pgcd(a, b, k - 1, lay, fp);
    }
    let (ca, cb) = (split_content(&sa, fp), split_content(&sb, fp));
    split_div(&mut sa, &ca, fp)?;
    split_div(&mut sb, &cb, fp)?;
    let c = fp.gcd(&ca, &cb);
    let (lca, lcb) = (sa[0].1.clone(), sb[0].1.clone());
    let g = fp.gcd(&lca, &lcb);
    // The interpolant has degree at most deg g + deg_v gcd in x_v; the
    // degree of the gcd in x_v is bounded by that of an image at a point of
    // the other variables (see `degree_bound`), often far below the inputs'.
    let dmin = deg_v(&sa).min(deg_v(&sb));
    let bound = g.len() - 1 + degree_bound(&sa, &sb, lay, v, fp).map_or(dmin, |d| d.min(dmin));
    // The interpolant, its leading monomial, the Newton basis product and the
    // number of points in it.
    let mut q: Split = Vec::new();
    let mut lm = 0u64;
    let mut basis: Vec<u64> = vec![1];
    let mut count = 0usize;
    let mut i = 0u64;
    while count <= bound {
        if i >= fp.p {
            return None;
        }
        let alpha = point(i, fp);
        i += 1;
        if fp.eval(&lca, alpha) == 0 || fp.eval(&lcb, alpha) == 0 {
            continue;
        }
        let (ea, eb) = (eval_split(&sa, fp, alpha), eval_split(&sb, fp, alpha));
        let mut h = pgcd(&ea, &eb, k - 1, lay, fp)?;
        if is_const(&h) {
            // The primitive parts are coprime: the gcd is the content's.
            return Some(content_only(&c, lay, v, fp));
        }
        let gv = fp.eval(&g, alpha);
        for t in &mut h {
            t.1 = fp.mul(t.1, gv);
        }
        let lmh = h[0].0;
        if count > 0 && lmh > lm {
            continue; // an unlucky point
        }
        if count == 0 || lmh < lm {
            // The first point, or every earlier one was unlucky.
            q = h.into_iter().map(|(m, c)| (m, vec![c])).collect();
            lm = lmh;
            basis = vec![fp.neg(alpha), 1];
            count = 1;
            continue;
        }
        let inv = fp.inv(fp.eval(&basis, alpha));
        q = newton_step(&q, &h, &basis, alpha, inv, fp);
        basis = fp.poly_mul(&basis, &[fp.neg(alpha), 1]);
        count += 1;
    }
    let cq = split_content(&q, fp);
    split_div(&mut q, &cq, fp)?;
    if c.len() > 1 {
        for (_, poly) in &mut q {
            *poly = fp.poly_mul(poly, &c);
        }
    }
    let mut out = unsplit(&q, lay, v);
    make_monic(&mut out, fp);
    Some(out)
}

/// An upper bound on `deg_{x_v} gcd(a, b)`: the degree of the gcd of the
/// univariate images at a point of the variables before `v` at which neither
/// degree in `x_v` drops. (The image of the gcd divides the gcd of the
/// images, and keeps its degree there, since its leading coefficient in
/// `x_v` divides that of `a`.) `None` when the tried points all drop a degree.
fn degree_bound(a: &Split, b: &Split, lay: Layout, v: usize, fp: Fp) -> Option<usize> {
    let image = |s: &Split, beta: &[u64]| -> Vec<u64> {
        let mut out: Vec<u64> = Vec::new();
        for (key, poly) in s {
            let mut w = 1u64;
            for (i, &x) in beta.iter().enumerate() {
                for _ in 0..lay.field(*key, i) {
                    w = fp.mul(w, x);
                }
            }
            fp.add_scaled(&mut out, w, poly);
        }
        out
    };
    let top = |s: &Split| s.iter().map(|(_, p)| p.len()).max().unwrap_or(0);
    for attempt in 0..3u64 {
        let beta: Vec<u64> =
            (0..v as u64).map(|i| fp.reduce(7_919 * (i + 1) + 104_729 * attempt + 31)).collect();
        let (ia, ib) = (image(a, &beta), image(b, &beta));
        if ia.len() == top(a) && ib.len() == top(b) {
            return Some(fp.gcd(&ia, &ib).len() - 1);
        }
    }
    None
}

/// `c(x_v)` as a monic sparse polynomial.
fn content_only(c: &[u64], lay: Layout, v: usize, fp: Fp) -> Sp {
    let mut out: Sp = c
        .iter()
        .enumerate()
        .rev()
        .filter(|&(_, &x)| x != 0)
        .map(|(e, &x)| ((e as u64) << lay.shift(v), x))
        .collect();
    make_monic(&mut out, fp);
    out
}

/// One Newton step: the interpolant through the earlier points and `h` at
/// `α`: `q + (h - q(α)) / basis(α) · basis`.
fn newton_step(q: &Split, h: &Sp, basis: &[u64], alpha: u64, inv: u64, fp: Fp) -> Split {
    let mut out: Split = Vec::with_capacity(q.len().max(h.len()));
    let (mut i, mut j) = (0, 0);
    loop {
        let (key, qc, hv): (u64, &[u64], u64) = match (q.get(i), h.get(j)) {
            (None, None) => break,
            (Some((kq, pq)), Some(&(kh, vh))) if *kq == kh => {
                i += 1;
                j += 1;
                (kh, pq, vh)
            }
            (Some((kq, pq)), Some(&(kh, _))) if *kq > kh => {
                i += 1;
                (*kq, pq, 0)
            }
            (Some((kq, pq)), None) => {
                i += 1;
                (*kq, pq, 0)
            }
            (_, Some(&(kh, vh))) => {
                j += 1;
                (kh, &[], vh)
            }
        };
        let t = fp.mul(fp.sub(hv, fp.eval(qc, alpha)), inv);
        let mut poly = qc.to_vec();
        fp.add_scaled(&mut poly, t, basis);
        if !poly.is_empty() {
            out.push((key, poly));
        }
    }
    out
}

// ------------------------------------------------------------ over Z

fn content(a: &Zp) -> BigInt {
    crate::int::content(a.iter().map(|t| &t.1))
}

/// The exact quotient `a / d` over Z (sparse division in the lexicographic
/// order), or `None` when `d` does not divide `a` in Z[x]. `dega` and `degd`
/// are the degrees in each variable: a quotient term beyond their difference
/// proves that the division is not exact (and keeps exponents in range).
fn div_exact(a: &Zp, d: &Zp, lay: Layout, dega: &[u32], degd: &[u32]) -> Option<Zp> {
    if dega.iter().zip(degd).any(|(x, y)| y > x) {
        return None;
    }
    let (lm, lc) = (d[0].0, &d[0].1);
    let mut rem: BTreeMap<u64, BigInt> = a.iter().cloned().collect();
    let mut q: Zp = Vec::new();
    while let Some((m, c)) = rem.pop_last() {
        if !lay.divides(lm, m) {
            return None;
        }
        let t = m - lm;
        if (0..lay.n).any(|i| lay.field(t, i) > dega[i] - degd[i]) {
            return None;
        }
        let (qc, r) = c.div_rem(lc);
        if !r.is_zero() {
            return None;
        }
        for (md, cd) in &d[1..] {
            let key = md + t;
            let p = &qc * cd;
            match rem.entry(key) {
                std::collections::btree_map::Entry::Occupied(mut e) => {
                    *e.get_mut() -= p;
                    if e.get().is_zero() {
                        e.remove();
                    }
                }
                std::collections::btree_map::Entry::Vacant(e) => {
                    e.insert(-p);
                }
            }
        }
        q.push((t, qc));
    }
    Some(q)
}

/// `gcd(a, b)` with the cofactors `a / g`, `b / g`, for non-zero integer
/// polynomials of positive degree: `g` primitive with a positive leading
/// coefficient. `None` when the primes run out (the caller falls back).
pub(crate) fn gcd_z(a: &Zp, b: &Zp, lay: Layout) -> Option<(Zp, Zp, Zp)> {
    let (lca, lcb) = (&a[0].1, &b[0].1);
    let gamma = lca.gcd(lcb);
    let (dega, degb) = (lay.degrees(a), lay.degrees(b));
    // The running image: coefficients in 0..m by monomial, and m.
    let mut image: Option<(Zp, BigInt)> = None;
    let mut last_candidate: Option<Zp> = None;
    for &p in &PRIMES {
        let fp = Fp::new(p);
        if fp.of_int(lca) == 0 || fp.of_int(lcb) == 0 {
            continue;
        }
        let reduce = |x: &Zp| -> Sp {
            x.iter()
                .filter_map(|(m, c)| {
                    let r = fp.of_int(c);
                    (r != 0).then_some((*m, r))
                })
                .collect()
        };
        let Some(mut h) = pgcd(&reduce(a), &reduce(b), lay.n, lay, fp) else {
            continue;
        };
        if h.len() == 1 && h[0].0 == 0 {
            return Some((vec![(0, BigInt::one())], a.clone(), b.clone()));
        }
        let gp = fp.of_int(&gamma);
        for t in &mut h {
            t.1 = fp.mul(t.1, gp);
        }
        let combined = match image.take() {
            Some((img, m)) if img[0].0 == h[0].0 => {
                let mp = BigInt::from(p);
                let c = crt(&img, &m, &h, fp);
                (c, m * mp)
            }
            Some((img, m)) if img[0].0 < h[0].0 => {
                // This prime is unlucky.
                image = Some((img, m));
                continue;
            }
            _ => (h.iter().map(|&(mm, c)| (mm, BigInt::from(c))).collect(), BigInt::from(p)),
        };
        let (img, m) = combined;
        let half: BigInt = &m >> 1;
        let mut cand: Zp = img
            .iter()
            .filter(|(_, c)| !c.is_zero())
            .map(|(mm, c)| (*mm, if c > &half { c - &m } else { c.clone() }))
            .collect();
        image = Some((img, m));
        let g = content(&cand);
        let g = if cand[0].1.is_negative() { -g } else { g };
        if !g.is_one() {
            for t in &mut cand {
                t.1 = &t.1 / &g;
            }
        }
        if last_candidate.as_ref() == Some(&cand) {
            continue;
        }
        let degc = lay.degrees(&cand);
        if let Some(qa) = div_exact(a, &cand, lay, &dega, &degc) {
            if let Some(qb) = div_exact(b, &cand, lay, &degb, &degc) {
                return Some((cand, qa, qb));
            }
        }
        last_candidate = Some(cand);
    }
    None
}

/// `x ≡ img (mod m)`, `x ≡ h (mod p)` monomialwise, in `0..m p`.
fn crt(img: &Zp, m: &BigInt, h: &Sp, fp: Fp) -> Zp {
    let m_inv = fp.inv(fp.of_int(m));
    let mut out = Vec::with_capacity(img.len().max(h.len()));
    let (mut i, mut j) = (0, 0);
    loop {
        let (key, r, hv) = match (img.get(i), h.get(j)) {
            (None, None) => break,
            (Some((ki, ri)), Some(&(kh, vh))) if *ki == kh => {
                i += 1;
                j += 1;
                (kh, Some(ri), vh)
            }
            (Some((ki, ri)), Some(&(kh, _))) if *ki > kh => {
                i += 1;
                (*ki, Some(ri), 0)
            }
            (Some((ki, ri)), None) => {
                i += 1;
                (*ki, Some(ri), 0)
            }
            (_, Some(&(kh, vh))) => {
                j += 1;
                (kh, None, vh)
            }
        };
        let rp = r.map_or(0, |r| fp.of_int(r));
        let t = fp.mul(fp.sub(hv, rp), m_inv);
        let x = match r {
            Some(r) => r + m * BigInt::from(t),
            None => m * BigInt::from(t),
        };
        out.push((key, x));
    }
    out
}

// ------------------------------------------------------------ MPoly bridge

/// `gcd(a, b)` with the cofactors (see [`Cofactors`]) of two non-constant
/// polynomials by Brown's algorithm: in machine words when the values fit
/// (the `brown_word` module), else in `BigInt`. `None` when the exponents do
/// not fit the packed layout or the primes run out (the caller falls back to
/// the remainder sequence).
pub(crate) fn gcd_cofactors(a: &MPoly, b: &MPoly) -> Option<Cofactors> {
    crate::brown_word::cofactors(a, b).or_else(|| gcd_cofactors_big(a, b))
}

/// The variables of `a` and `b` in Brown's order — the one of largest degree
/// first (the univariate gcds are cheap), those of least degree last (they
/// are evaluated: fewest points) — and the packed layout of their exponents;
/// `None` when the exponents do not fit one.
pub(crate) fn gcd_variables(a: &MPoly, b: &MPoly) -> Option<(Vec<Symbol>, Layout)> {
    let mut vars: Vec<Symbol> = a.symbols();
    vars.extend(b.symbols());
    vars.sort();
    vars.dedup();
    let deg = |p: &MPoly, s: Symbol| p.degree_in(s).unwrap_or(0);
    vars.sort_by_key(|&s| {
        (std::cmp::Reverse(deg(a, s).min(deg(b, s))), std::cmp::Reverse(deg(a, s).max(deg(b, s))))
    });
    let max_deg = vars.iter().map(|&s| deg(a, s).max(deg(b, s))).max().unwrap_or(0);
    let lay = Layout::new(vars.len(), max_deg)?;
    Some((vars, lay))
}

/// [`gcd_cofactors`] in `BigInt` arithmetic throughout.
pub(crate) fn gcd_cofactors_big(a: &MPoly, b: &MPoly) -> Option<Cofactors> {
    let (vars, lay) = gcd_variables(a, b)?;
    let (ca, za) = to_zp(a, &vars, lay);
    let (cb, zb) = to_zp(b, &vars, lay);
    let (g, qa, qb) = gcd_z(&za, &zb, lay)?;
    let (g, qa, qb) = (from_zp(&g, &vars, lay), from_zp(&qa, &vars, lay), from_zp(&qb, &vars, lay));
    // `g` is positive in the lexicographic order of `vars`; the normal form
    // wants a positive leading coefficient in the term order of `MPoly`.
    if g.leading_coeff().is_negative() {
        return Some(Cofactors { g: -g, ca: -ca, qa, cb: -cb, qb });
    }
    Some(Cofactors { g, ca, qa, cb, qb })
}

/// `p = c · P` with `P` an integer polynomial of content 1 (positive leading
/// coefficient in the term order of `MPoly`), packed.
fn to_zp(p: &MPoly, vars: &[Symbol], lay: Layout) -> (Q, Zp) {
    let (c, pp) = p.integer_primitive();
    let mut out: Zp = pp
        .terms
        .iter()
        .map(|(m, q)| {
            let key = m.0.iter().fold(0u64, |acc, &(s, e)| {
                let i = vars.iter().position(|&v| v == s).unwrap_or(0);
                acc | (u64::from(e) << lay.shift(i))
            });
            (key, q.numer().clone())
        })
        .collect();
    out.sort_unstable_by_key(|x| std::cmp::Reverse(x.0));
    (c, out)
}

fn from_zp(p: &Zp, vars: &[Symbol], lay: Layout) -> MPoly {
    MPoly::from_terms(p.iter().map(|(key, c)| {
        let mut f: Vec<(Symbol, u32)> = (0..lay.n)
            .filter_map(|i| {
                let e = lay.field(*key, i);
                (e > 0).then_some((vars[i], e))
            })
            .collect();
        f.sort_by_key(|x| x.0);
        (Monomial(f), Q::from_integer(c.clone()))
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::testutil::{c, common_factor_triple, s};

    #[test]
    fn common_factor_and_cofactors() {
        // a = (K T + 2a - 1)(K - T^2), b = (K T + 2a - 1)(a T + 3):
        // g = K T + 2a - 1, cofactors K - T^2 and a T + 3.
        let (g, f1, f2) = common_factor_triple();
        let (x, y) = (&g * &f1, (&g * &f2).scale(&crate::mpoly::q_int(-6)));
        let c = gcd_cofactors(&x, &y).unwrap();
        assert_eq!(c.g, g);
        assert_eq!(c.qa.scale(&c.ca), f1);
        assert_eq!(c.qb.scale(&c.cb), f2.scale(&crate::mpoly::q_int(-6)));
    }

    #[test]
    fn large_coefficients_need_several_primes() {
        // A common factor with coefficients near 3^60 (95 bits): the images
        // modulo several primes are combined, and the result agrees with the
        // remainder sequence.
        let (k, t, a) = (s("K"), s("T"), s("a"));
        let big = MPoly::constant(Q::from_integer(num_traits::Pow::pow(BigInt::from(3), 60u32)));
        let g = &(&(&big * &(&k * &t)) + &(&a * &a)) - &(&big + &c(7));
        let f1 = &(&k * &a) + &(&t * &big);
        let f2 = &(&(&t * &t) - &(&k * &big)) + &c(1);
        let (x, y) = (&g * &f1, &g * &f2);
        let r = gcd_cofactors(&x, &y).unwrap();
        assert_eq!(r.g, g);
        assert_eq!(&r.qa.scale(&r.ca) * &g, x);
        assert_eq!(&r.qb.scale(&r.cb) * &g, y);
        assert_eq!(crate::gcd::gcd_prs(&x, &y), g);
    }

    #[test]
    fn coprime_gives_one() {
        let (k, t) = (s("K"), s("T"));
        let r = gcd_cofactors(&(&k + &t), &(&(&k * &t) - &c(1))).unwrap();
        assert!(r.g.is_one());
        assert_eq!(r.qa.scale(&r.ca), &k + &t);
        assert_eq!(r.qb.scale(&r.cb), &(&k * &t) - &c(1));
    }

    #[test]
    fn content_in_the_evaluated_variable() {
        // gcd((T + 1)^2 (K + T), (T + 1)(K - T)) = T + 1: a factor free of
        // the main variable, found through the contents in Z_p[T].
        let (k, t) = (s("K"), s("T"));
        let t1 = &t + &c(1);
        let x = &(&t1 * &t1) * &(&k + &t);
        let y = &t1 * &(&k - &t);
        assert_eq!(gcd_cofactors(&x, &y).unwrap().g, t1);
    }
}
