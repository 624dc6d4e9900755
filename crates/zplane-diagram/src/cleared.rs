//! Cleared sums: a polynomial kept as `Σ_t P_t(z) ∏_{q ∈ R_t} f_q(z)`, the
//! form in which clearing the denominators of a rational expression in
//! atoms by their least common multiple leaves it.
//!
//! `P_t` is the product of a monomial's coefficient and its atoms'
//! numerators, `R_t` the multiset of pole identities that the lcm has and
//! the monomial's denominator has not (see [`crate::poles`]), and `f_q` the
//! real factor of the pole `q`. Each term carries an envelope `A_t ≥ |P_t|`
//! coefficientwise and a count `k_t` of roundings, so that the coefficients
//! computed for `P_t` are within `γ(k_t) A_t` of the exact products of the
//! atoms' numerators (Higham, *Accuracy and Stability of Numerical
//! Algorithms*, 2nd ed., §3.1 and §5.1), `γ(k) = k u/(1 - k u)`.

use num_complex::Complex64;
use zplane_poly::Poly;

use crate::poles::{self, PoleKey, Poles};

/// The unit roundoff `u = ε/2`.
const U: f64 = f64::EPSILON / 2.0;

/// `γ(k) = k u/(1 - k u)`.
fn gamma(k: usize) -> f64 {
    let ku = k as f64 * U;
    ku / (1.0 - ku)
}

/// The polynomial with the absolute values of the coefficients of `p`.
pub(crate) fn abs_poly(p: &Poly<f64>) -> Poly<f64> {
    Poly::from_ascending(p.coeffs().iter().map(|c| c.abs()).collect::<Vec<_>>())
}

/// One term `P(z) ∏_{q ∈ rest} f_q(z)` of a cleared sum.
#[derive(Debug, Clone)]
pub(crate) struct Term {
    /// `P`, as computed.
    pub(crate) poly: Poly<f64>,
    /// An envelope of `|P|`, coefficientwise.
    pub(crate) abs: Poly<f64>,
    /// Roundings in forming `P`: its coefficients are within
    /// `γ(k) · abs` of the exact ones.
    pub(crate) k: usize,
    /// The pole factors still multiplying `P`.
    pub(crate) rest: Poles,
}

impl Term {
    /// The term's value at `x` and a bound on the error of that value.
    fn value_at(&self, x: Complex64) -> (Complex64, f64) {
        // Horner with a running error bound (Higham, Algorithm 5.1).
        let (mut v, mut e) = self.poly.eval_with_bound(x);
        e += gamma(self.k) * self.abs.eval(&x.norm());
        for (&key, &m) in &self.rest {
            let (f, fe) = key.factor_at(x);
            for _ in 0..m {
                // |ab - âb̂| ≤ |a| eb + |b| ea + ea eb, and the product's own
                // rounding (≤ 2√2 u |ab| for a complex product).
                let nv = v * f;
                e = e * (f.norm() + fe) + v.norm() * fe + 3.0 * U * nv.norm();
                v = nv;
            }
        }
        (v, e)
    }

    /// The expanded polynomial `P ∏ f_q`, its envelope and rounding count.
    fn expand(&self) -> (Poly<f64>, Poly<f64>, usize) {
        let mut p = self.poly.clone();
        let mut a = self.abs.clone();
        let mut k = self.k;
        for (&key, &m) in &self.rest {
            let f = key.factor();
            let fa = abs_poly(&f);
            for _ in 0..m {
                p = &p * &f;
                a = &a * &fa;
                k += f.coeffs().len();
            }
        }
        (p, a, k)
    }
}

/// A polynomial as a sum of terms with pole factors.
#[derive(Debug, Clone, Default)]
pub(crate) struct Cleared {
    pub(crate) terms: Vec<Term>,
}

impl Cleared {
    /// Whether the sum vanishes at the pole `key` to within its rounding
    /// error bound. Terms with the factor `f_q` vanish structurally; the
    /// others are evaluated with error bounds, and their sum must be no
    /// larger than the bound.
    pub(crate) fn vanishes_at(&self, key: PoleKey) -> bool {
        let x = key.value();
        let mut sum = Complex64::new(0.0, 0.0);
        let mut bound = 0.0;
        let mut mags = 0.0;
        let mut n = 0usize;
        for t in self.terms.iter().filter(|t| !t.rest.contains_key(&key)) {
            let (v, e) = t.value_at(x);
            sum += v;
            bound += e;
            mags += v.norm();
            n += 1;
        }
        // The additions: at most (n - 1) u times the sum of magnitudes.
        bound += gamma(n) * mags;
        sum.norm() <= bound
    }

    /// Divides the sum by `f_q`: structurally where a term has the factor,
    /// by synthetic division of the sum of the other terms (remainder
    /// dropped; [`vanishes_at`](Self::vanishes_at) said it is rounding).
    pub(crate) fn deflate(&mut self, key: PoleKey) {
        let (mut with, without): (Vec<Term>, Vec<Term>) =
            std::mem::take(&mut self.terms).into_iter().partition(|t| t.rest.contains_key(&key));
        for t in &mut with {
            if let Some(m) = t.rest.get_mut(&key) {
                *m -= 1;
                if *m == 0 {
                    t.rest.remove(&key);
                }
            }
        }
        if !without.is_empty() {
            // Keep the pole factors the remaining terms share.
            let mut common = without[0].rest.clone();
            for t in &without[1..] {
                common.retain(|k, m| match t.rest.get(k) {
                    Some(&n) => {
                        *m = (*m).min(n);
                        true
                    }
                    None => false,
                });
            }
            let mut s = Poly::zero();
            let mut a = Poly::zero();
            let mut k = 0;
            for t in &without {
                let reduced =
                    Term { rest: poles::quotient(&t.rest, &common), ..t.clone() }.expand();
                s = &s + &reduced.0;
                a = &a + &reduced.1;
                k = k.max(reduced.2);
            }
            k += without.len();
            let (q, qa) = divide_out(&s, &a, key);
            let steps = s.coeffs().len() * 3;
            with.push(Term { poly: q, abs: qa, k: k + steps, rest: common });
        }
        self.terms = with;
    }

    /// The expanded polynomial.
    pub(crate) fn expand(&self) -> Poly<f64> {
        self.terms.iter().fold(Poly::zero(), |acc, t| &acc + &t.expand().0)
    }

    /// The degree of the expanded polynomial, at most.
    #[cfg(test)]
    fn degree_bound(&self) -> usize {
        self.terms
            .iter()
            .map(|t| t.poly.degree().unwrap_or(0) + poles::degree(&t.rest))
            .max()
            .unwrap_or(0)
    }
}

/// `s / f_q` by synthetic division from the top (remainder dropped), and an
/// envelope of the quotient from the envelope `a` of `s`: the same recurrence
/// on magnitudes.
fn divide_out(s: &Poly<f64>, a: &Poly<f64>, key: PoleKey) -> (Poly<f64>, Poly<f64>) {
    let q = key.value();
    let (c1, c0) = if key.is_pair() { (-2.0 * q.re, q.norm_sqr()) } else { (-q.re, 0.0) };
    let d = if key.is_pair() { 2 } else { 1 };
    let run = |c: &[f64], c1: f64, c0: f64, abs: bool| -> Vec<f64> {
        let n = c.len();
        if n <= d {
            return Vec::new();
        }
        let mut b = vec![0.0; n - d];
        for i in (0..n - d).rev() {
            let mut v = c[i + d];
            if i + 1 < n - d {
                v = if abs { v + c1 * b[i + 1] } else { v - c1 * b[i + 1] };
            }
            if d == 2 && i + 2 < n - d {
                v = if abs { v + c0 * b[i + 2] } else { v - c0 * b[i + 2] };
            }
            b[i] = v;
        }
        b
    };
    let quot = run(s.coeffs(), c1, c0, false);
    let mut ac = a.coeffs().to_vec();
    ac.resize(s.coeffs().len().max(ac.len()), 0.0);
    let env = run(&ac, c1.abs(), c0.abs(), true);
    (Poly::from_ascending(quot), Poly::from_ascending(env))
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::poles::poles_of;

    /// A term of multiplicity one with its absolute-value polynomial.
    pub(crate) fn term(p: Poly<f64>, rest: Poles) -> Term {
        let abs = abs_poly(&p);
        Term { poly: p, abs, k: 1, rest }
    }

    #[test]
    fn a_true_common_factor_is_found_and_divided_out() {
        // (z - 0.5) [(z - 0.25) + (z - 0.75)] + 0 · ... : the sum
        // (z - 0.5)(z - 0.25) + (z^2 - 1.25 z + 0.375) vanishes at 0.5,
        // the second term only to rounding after expansion.
        let half = Complex64::new(0.5, 0.0);
        let key = PoleKey::of(half).unwrap();
        let mut s = Cleared {
            terms: vec![
                term(Poly::from_ascending([-0.25, 1.0]), poles_of(&[half])),
                term(Poly::from_ascending([0.375, -1.25, 1.0]), Poles::new()),
            ],
        };
        assert!(s.vanishes_at(key));
        let other = PoleKey::of(Complex64::new(0.3, 0.0)).unwrap();
        assert!(!s.vanishes_at(other));
        s.deflate(key);
        // (z - 0.25) + (z - 0.75) = 2z - 1.
        let p = s.expand();
        assert_eq!(p.coeffs(), [-1.0, 2.0]);
        assert_eq!(s.degree_bound(), 1);
    }

    #[test]
    fn a_conjugate_pair_divides_as_a_quadratic() {
        let q = Complex64::new(0.5, 0.5);
        let key = PoleKey::of(q).unwrap();
        // (z^2 - z + 0.5)(z + 2) = z^3 + z^2 - 1.5 z + 1.
        let mut s = Cleared {
            terms: vec![term(Poly::from_ascending([1.0, -1.5, 1.0, 1.0]), Poles::new())],
        };
        assert!(s.vanishes_at(key));
        s.deflate(key);
        assert_eq!(s.expand().coeffs(), [2.0, 1.0]);
    }
}
