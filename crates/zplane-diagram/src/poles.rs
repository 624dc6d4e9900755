//! Pole identities: the denominators of the numeric evaluation as multisets
//! of poles, so that clearing denominators is exact bookkeeping.
//!
//! A pole is identified by the bit pattern of its computed value `q` (with
//! `-0.0` read as `0.0`). The same block pole gives bitwise the same `e^{pT}`
//! in every atom, because each block's roots are computed once and mapped by
//! one `exp`; so equal keys mean the same pole, and multiplicities,
//! least common multiples and quotients of denominators are counts, never
//! polynomial divisions. A complex pole stands for its conjugate pair: the
//! key holds the member with positive imaginary part, and its factor is the
//! real quadratic `z^2 - 2 Re(q) z + |q|^2`.

use std::collections::BTreeMap;

use num_complex::Complex64;
use zplane_poly::Poly;

/// One pole (or conjugate pair) of a z-domain value, by the bits of its
/// computed value: `(Re q, Im q)` with `Im q ≥ 0`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) struct PoleKey {
    re: u64,
    im: u64,
}

/// `-0.0` becomes `0.0`, so that a pole at 0 has one key.
fn canonical(x: f64) -> f64 {
    x + 0.0
}

impl PoleKey {
    /// The key of `q`, or `None` for the member with negative imaginary
    /// part of a conjugate pair (its partner carries the pair).
    pub(crate) fn of(q: Complex64) -> Option<Self> {
        if q.im < 0.0 {
            return None;
        }
        Some(PoleKey { re: canonical(q.re).to_bits(), im: canonical(q.im).to_bits() })
    }

    /// The pole's value (the member with `Im q ≥ 0`).
    pub(crate) fn value(self) -> Complex64 {
        Complex64::new(f64::from_bits(self.re), f64::from_bits(self.im))
    }

    /// Whether the key stands for a conjugate pair.
    pub(crate) fn is_pair(self) -> bool {
        f64::from_bits(self.im) != 0.0
    }

    /// The real factor of the pole: `z - q`, or `z^2 - 2 Re(q) z + |q|^2`
    /// for a pair.
    pub(crate) fn factor(self) -> Poly<f64> {
        let q = self.value();
        if self.is_pair() {
            Poly::from_ascending([q.norm_sqr(), -2.0 * q.re, 1.0])
        } else {
            Poly::from_ascending([-q.re, 1.0])
        }
    }

    /// The factor's value at `x`, and a bound on its rounding error.
    pub(crate) fn factor_at(self, x: Complex64) -> (Complex64, f64) {
        let q = self.value();
        let u = f64::EPSILON / 2.0;
        if self.is_pair() {
            // (x - q)(x - conj q): two complex subtractions and a product.
            let (a, b) = (x - q, x - q.conj());
            let v = a * b;
            (v, 8.0 * u * (x.norm() + q.norm()).powi(2))
        } else {
            let v = x - q;
            (v, u * (x.norm() + q.norm()))
        }
    }
}

/// A multiset of poles: the denominator `∏ factor(q)^m`.
pub(crate) type Poles = BTreeMap<PoleKey, u32>;

/// The poles of a real monic denominator given by its roots (complex roots
/// in conjugate pairs): each real root and each pair once per occurrence.
pub(crate) fn poles_of(roots: &[Complex64]) -> Poles {
    let mut out = Poles::new();
    for &q in roots {
        if let Some(k) = PoleKey::of(q) {
            *out.entry(k).or_insert(0) += 1;
        }
    }
    out
}

/// `a · b` (multiplicities added).
pub(crate) fn add(a: &mut Poles, b: &Poles, times: u32) {
    for (&k, &m) in b {
        *a.entry(k).or_insert(0) += m * times;
    }
}

/// The least common multiple of `a` and `b` into `a` (largest multiplicity).
pub(crate) fn lcm_into(a: &mut Poles, b: &Poles) {
    for (&k, &m) in b {
        let e = a.entry(k).or_insert(0);
        *e = (*e).max(m);
    }
}

/// `a / b` for `b` dividing `a` (multiplicities subtracted).
pub(crate) fn quotient(a: &Poles, b: &Poles) -> Poles {
    let mut out = Poles::new();
    for (&k, &m) in a {
        let r = m - b.get(&k).copied().unwrap_or(0).min(m);
        if r > 0 {
            out.insert(k, r);
        }
    }
    out
}

/// The expanded product `∏ factor(q)^m`.
#[cfg(test)]
pub(crate) fn product(p: &Poles) -> Poly<f64> {
    let mut acc = Poly::one();
    for (&k, &m) in p {
        let f = k.factor();
        for _ in 0..m {
            acc = &acc * &f;
        }
    }
    acc
}

/// The degree of `∏ factor(q)^m`.
#[cfg(test)]
pub(crate) fn degree(p: &Poles) -> usize {
    p.iter().map(|(k, &m)| m as usize * if k.is_pair() { 2 } else { 1 }).sum()
}

/// Makes a root list closed under conjugation bitwise: each root with
/// negative imaginary part is replaced by the conjugate of its nearest
/// partner with positive imaginary part, so a pair maps to one key and its
/// images `e^{pT}` are exact conjugates. Lists that do not pair up (not from
/// a real polynomial) are returned as they are.
pub(crate) fn conjugate_closed(roots: &[Complex64]) -> Vec<Complex64> {
    let upper: Vec<Complex64> = roots.iter().copied().filter(|r| r.im > 0.0).collect();
    let lower = roots.iter().filter(|r| r.im < 0.0).count();
    if upper.len() != lower {
        return roots.to_vec();
    }
    let mut out: Vec<Complex64> = roots.iter().copied().filter(|r| r.im == 0.0).collect();
    for &r in &upper {
        out.push(r);
        out.push(r.conj());
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_identify_pairs_and_zero() {
        let q = Complex64::new(0.5, 0.25);
        assert_eq!(PoleKey::of(q.conj()), None);
        let k = PoleKey::of(q).unwrap();
        assert!(k.is_pair());
        // (z - q)(z - conj q) = z^2 - z + 0.3125, exactly.
        assert_eq!(k.factor().coeffs(), [0.3125, -1.0, 1.0]);
        assert_eq!(PoleKey::of(Complex64::new(-0.0, 0.0)), PoleKey::of(Complex64::new(0.0, 0.0)));
    }

    #[test]
    fn lcm_and_quotient_count_multiplicities() {
        let (a, b) = (Complex64::new(0.5, 0.0), Complex64::new(0.25, 0.0));
        let mut l = poles_of(&[a, a, b]);
        lcm_into(&mut l, &poles_of(&[a, b, b]));
        assert_eq!(degree(&l), 4); // (z - 0.5)^2 (z - 0.25)^2
        let q = quotient(&l, &poles_of(&[a, b]));
        assert_eq!(product(&q).coeffs(), [0.125, -0.75, 1.0]);
    }

    #[test]
    fn conjugates_are_made_exact() {
        let r = [
            Complex64::new(-1.0, 2.0),
            Complex64::new(-1.0 + 1e-16, -2.0),
            Complex64::new(3.0, 0.0),
        ];
        let c = conjugate_closed(&r);
        assert_eq!(poles_of(&c).len(), 2);
        assert!(c.contains(&Complex64::new(-1.0, -2.0)));
    }
}
