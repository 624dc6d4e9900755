//! Factorization of polynomials over `Q` into irreducible factors.
//!
//! [`Poly::factor`] writes an exact polynomial as a rational constant times
//! a product of powers of distinct irreducible primitive integer
//! polynomials. The algorithm is the classical one (von zur Gathen and
//! Gerhard, *Modern Computer Algebra*, chapters 14–15):
//!
//! 1. clear denominators and the content, split off powers of `x`, and make
//!    the polynomial square-free (Yun's algorithm, through the gcds of
//!    [`Poly::gcd`]);
//! 2. for each square-free part, factor it modulo a few small primes that
//!    keep it square-free (distinct-degree factorization by the Frobenius
//!    matrix, Cantor–Zassenhaus splitting) and keep the prime with the
//!    fewest factors; if the factor degrees of two primes admit no common
//!    proper subset sum, the part is irreducible without lifting;
//! 3. Hensel-lift the modular factors to `p^l` above twice Mignotte's bound
//!    times the leading coefficient;
//! 4. recombine subsets of the lifted factors by increasing size, each
//!    candidate screened by its constant term, then tried by exact division.
//!
//! Every step is exact; the result is deterministic (the splitting draws
//! from a fixed-seed generator) and checked by construction: each factor
//! divides the input exactly, and the product of the factors with their
//! multiplicities and the content is the input.

mod cz;
mod hensel;
mod recombine;
#[doc(hidden)]
pub mod zpoly;

use std::fmt;

use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};

use crate::coeff::Q;
use crate::modp::Fp;
use crate::poly::Poly;

/// A polynomial over `Q` as `content · ∏ f_i^(m_i)`: the irreducible factors
/// `f_i` are primitive integer polynomials with positive leading
/// coefficients, distinct; the factor `z` (a root at zero) first, the others
/// sorted by degree and then by coefficients from the top down.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// let p: Poly<Q> = "2z^4 - 4z^2 - 30".parse().unwrap();
/// let f = p.factor();
/// assert_eq!(f.content, Q::from_integer(2.into()));
/// assert_eq!(f.to_string(), "2(z^2 - 5)(z^2 + 3)");
/// assert_eq!(f.expand(), p);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Factorization {
    /// The rational constant.
    pub content: Q,
    /// The irreducible factors with their multiplicities.
    pub factors: Vec<(Poly<Q>, usize)>,
}

impl Factorization {
    /// The product `content · ∏ f_i^(m_i)`.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "(z - 1/2)^3 (z^2 + 1)".parse().unwrap();
    /// assert_eq!(p.factor().expand(), p);
    /// ```
    #[must_use]
    pub fn expand(&self) -> Poly<Q> {
        let var = self.factors.first().map_or(crate::Var::Z, |(f, _)| f.var());
        let mut acc = Poly::constant(self.content.clone()).with_var(var);
        for (f, m) in &self.factors {
            acc = &acc * &f.pow(*m as u32);
        }
        acc
    }

    /// The number of irreducible factors counted with multiplicity.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^3 (z + 1)^2 (z^2 + 1)".parse().unwrap();
    /// assert_eq!(p.factor().count(), 6);
    /// ```
    #[must_use]
    pub fn count(&self) -> usize {
        self.factors.iter().map(|(_, m)| m).sum()
    }
}

impl Factorization {
    /// Writes the product with `lit(x)` for each constant and factor text:
    /// the content first unless it is 1 (`-` for -1), then the factors side
    /// by side, the factor `z` as `z^k`, a lone factor without parentheses.
    fn render(&self, poly: impl Fn(&Poly<Q>) -> String, power: impl Fn(usize) -> String) -> String {
        if self.factors.is_empty() {
            return crate::coeff::q_to_string(&self.content);
        }
        let mut s = String::new();
        if self.content == -Q::one() {
            s.push('-');
        } else if !self.content.is_one() {
            s.push_str(&crate::coeff::q_to_string(&self.content));
        }
        let lone = self.factors.len() == 1 && self.factors[0].1 == 1 && s.is_empty();
        for (p, m) in &self.factors {
            let is_x = p.degree() == Some(1) && p.coeff(0).is_zero() && p.coeff(1).is_one();
            if is_x || lone {
                s.push_str(&poly(p));
            } else {
                s.push('(');
                s.push_str(&poly(p));
                s.push(')');
            }
            if *m > 1 {
                s.push_str(&power(*m));
            }
        }
        s
    }

    /// The product in LaTeX: `2(z^{2} - 5)(z^{2} + 3)^{2}`.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "(z^2 - 5)(z^2 + 3)^2".parse().unwrap();
    /// assert_eq!(p.factor().latex(), "(z^{2} - 5)(z^{2} + 3)^{2}");
    /// ```
    #[must_use]
    pub fn latex(&self) -> String {
        self.render(|p| p.latex().to_string(), |m| format!("^{{{m}}}"))
    }
}

impl fmt::Display for Factorization {
    /// `2(z^2 - 5)(z^2 + 3)^2`: the content first unless it is 1 (`-` for
    /// -1), the factor `z` as `z^k`, a lone factor without parentheses.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.render(ToString::to_string, |m| format!("^{m}")))
    }
}

impl Poly<Q> {
    /// The factorization into irreducible factors over `Q`, with
    /// multiplicities (see the [module documentation](crate::factor) for
    /// the algorithm). The zero polynomial gives content 0 and no factors; a
    /// constant gives itself and no factors.
    ///
    /// # Examples
    /// The polynomial of the region `-sqrt(5) < K < sqrt(5)`:
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^4 - 2z^2 - 15".parse().unwrap();
    /// let f = p.factor();
    /// let parts: Vec<String> = f.factors.iter().map(|(g, _)| g.to_string()).collect();
    /// assert_eq!(parts, ["z^2 - 5", "z^2 + 3"]);
    /// ```
    #[must_use]
    pub fn factor(&self) -> Factorization {
        let var = self.var();
        if self.is_zero() {
            return Factorization { content: Q::zero(), factors: Vec::new() };
        }
        let mut factors: Vec<(Poly<Q>, usize)> = Vec::new();
        let (k, rest) = self.strip_zero_roots();
        if k > 0 {
            factors.push((Poly::x().with_var(var), k));
        }
        for (ints, m) in square_free_z(&crate::realroots::primitive_int(&rest)) {
            for g in factor_square_free(&ints) {
                let g =
                    Poly::from_ascending(g.into_iter().map(Q::from_integer).collect::<Vec<_>>())
                        .with_var(var);
                factors.push((g, m));
            }
        }
        // The factor z first (it was pushed first), then by degree and
        // coefficients: `z^2(z - 1)^3(z^2 + 1)`.
        let skip = usize::from(k > 0);
        factors[skip..]
            .sort_by(|(a, _), (b, _)| a.degree().cmp(&b.degree()).then_with(|| cmp_coeffs(a, b)));
        // content = lc(p) / ∏ lc(f_i)^m_i
        let mut lc = Q::one();
        for (f, m) in &factors {
            for _ in 0..*m {
                lc *= f.leading_coeff();
            }
        }
        let content = self.leading_coeff() / lc;
        Factorization { content, factors }
    }

    /// Whether the polynomial is irreducible over `Q` (of positive degree
    /// and not a product of two polynomials of positive degree).
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// assert!("z^2 - 2".parse::<Poly<Q>>().unwrap().is_irreducible());
    /// assert!(!"z^4 + 4".parse::<Poly<Q>>().unwrap().is_irreducible());
    /// ```
    #[must_use]
    pub fn is_irreducible(&self) -> bool {
        let f = self.factor();
        f.factors.len() == 1 && f.factors[0].1 == 1
    }
}

/// Yun's square-free decomposition over `Z` of a primitive polynomial of
/// positive degree: primitive, pairwise coprime `(f_i, i)` with
/// `f = ± ∏ f_i^i` (factors equal to 1 omitted). Over `Z` every division in
/// Yun's recurrence is exact (Gauss's lemma), and the gcds are the modular
/// ones of [`crate::intgcd::gcd_z`].
pub(crate) fn square_free_z(f: &[BigInt]) -> Vec<(Vec<BigInt>, usize)> {
    let mut out = Vec::new();
    if f.len() < 2 {
        return out;
    }
    let deriv = |a: &[BigInt]| -> Vec<BigInt> {
        let mut d: Vec<BigInt> =
            a.iter().enumerate().skip(1).map(|(k, c)| c * BigInt::from(k)).collect();
        zpoly::trim(&mut d);
        d
    };
    let f = &zpoly::primitive(f);
    let df = deriv(f);
    let a0 = crate::intgcd::gcd_z(f, &zpoly::primitive(&df));
    if a0.len() == 1 {
        return vec![(zpoly::primitive(f), 1)];
    }
    let exact = |x: &[BigInt], y: &[BigInt]| zpoly::div_exact(x, y).unwrap_or_default();
    let mut b = zpoly::primitive(&exact(f, &a0));
    let mut d = zpoly::sub(&exact(&df, &a0), &deriv(&b));
    let mut i = 1;
    while b.len() > 1 {
        let a =
            if d.is_empty() { b.clone() } else { crate::intgcd::gcd_z(&b, &zpoly::primitive(&d)) };
        b = exact(&b, &a);
        let c = exact(&d, &a);
        d = zpoly::sub(&c, &deriv(&b));
        if a.len() > 1 {
            out.push((zpoly::primitive(&a), i));
        }
        i += 1;
    }
    out
}

/// Orders factors of equal degree by their coefficients from the top down.
fn cmp_coeffs(a: &Poly<Q>, b: &Poly<Q>) -> std::cmp::Ordering {
    a.coeffs().iter().rev().cmp(b.coeffs().iter().rev())
}

/// Odd primes in increasing order from `start`, by trial division.
fn primes_from(start: u64) -> impl Iterator<Item = u64> {
    (start.max(3)..)
        .filter(|&n| n % 2 == 1 && (3..).step_by(2).take_while(|d| d * d <= n).all(|d| n % d != 0))
}

/// A distinct-degree factorization: `(d, product of the factors of degree d)`.
type DistinctDegree = Vec<(usize, Vec<u64>)>;

/// How many good primes are tried before choosing the one with the fewest
/// modular factors.
const PRIMES_TRIED: usize = 3;

/// The irreducible factors over `Z` of a primitive square-free integer
/// polynomial of positive degree with a non-zero constant term (any sign of
/// the leading coefficient); factors are primitive with positive leading
/// coefficients.
pub(crate) fn factor_square_free(f: &[BigInt]) -> Vec<Vec<BigInt>> {
    let f = zpoly::primitive(f);
    let n = f.len() - 1;
    if n <= 1 {
        return vec![f];
    }
    if n == 2 {
        return factor_quadratic(&f);
    }
    if let Some(fs) = factor_binomial(&f) {
        return fs;
    }
    if binomial_is_irreducible(&f) {
        return vec![f];
    }
    let lc = f[n].clone();
    // Choose a prime: square-free image, not dividing the leading coefficient.
    let mut best: Option<(Fp, DistinctDegree, usize)> = None;
    let mut degree_sets: Vec<Vec<bool>> = Vec::new();
    let mut good = 0;
    // Primes above the degree avoid the forced collisions of small fields.
    for p in primes_from((2 * n as u64 + 1).min(1 << 20)) {
        if p >= 1 << 31 {
            break;
        }
        let fp = Fp::new(p);
        if fp.of_int(&lc) == 0 {
            continue;
        }
        let mut fm: Vec<u64> = f.iter().map(|c| fp.of_int(c)).collect();
        Fp::trim(&mut fm);
        fp.make_monic(&mut fm);
        let df = fp.derivative(&fm);
        if fp.gcd(&fm, &df).len() != 1 {
            continue;
        }
        let ddf = cz::distinct_degree(fp, &fm);
        let r = cz::degree_counts(&ddf);
        if r == 1 {
            return vec![f];
        }
        degree_sets.push(subset_degrees(&ddf, n));
        if best.as_ref().is_none_or(|(_, _, rb)| r < *rb) {
            best = Some((fp, ddf, r));
        }
        good += 1;
        // Two primes whose factor degrees share no proper subset sum prove
        // irreducibility.
        if degree_sets.len() >= 2 {
            let common = (1..n).any(|d| degree_sets.iter().all(|s| s[d]));
            if !common {
                return vec![f];
            }
        }
        if good >= PRIMES_TRIED {
            break;
        }
    }
    let Some((fp, ddf, _)) = best else {
        // No prime below 2^31 works: not reachable for a square-free input
        // of representable size, but answer safely by trial over Q.
        return vec![f];
    };
    let mut rng = cz::Rng::new();
    let mut us: Vec<Vec<u64>> = Vec::new();
    for (d, g) in &ddf {
        us.extend(cz::equal_degree(fp, g, *d, &mut rng));
    }
    // Mignotte: a factor g of degree < n has |g_j| <= 2^(n-1) ||f||_2, and the
    // candidate lc(f)/lc(g) · g at most |lc| times that.
    let norm2: BigInt = f.iter().map(|c| c * c).sum::<BigInt>().sqrt() + 1;
    let bound: BigInt = (lc.abs() * norm2) << (n - 1);
    let twice: BigInt = bound << 1;
    let pb = BigInt::from(fp.p);
    let mut l = 1u32;
    let mut pl = pb.clone();
    while pl <= twice {
        pl *= &pb;
        l += 1;
    }
    let lifted = hensel::lift(fp, &f, &us, l);
    recombine::recombine(&f, lifted, &pl)
}

/// `z^n - 1 = ∏_{d | n} Φ_d` and `z^n + 1 = ∏_{d | 2n, d ∤ n} Φ_d`: the
/// cyclotomic polynomials are irreducible, so these factor without any
/// modular work. They are the worst case of modular recombination (modulo a
/// prime `p ≡ 1 (mod n)`, `z^n - 1` splits into `n` linear factors), and
/// common in sampled-data work (`z^N - 1`). `None` for other polynomials.
fn factor_binomial(f: &[BigInt]) -> Option<Vec<Vec<BigInt>>> {
    let n = f.len() - 1;
    if !f[n].is_one() || !f[0].abs().is_one() || f[1..n].iter().any(|c| !c.is_zero()) {
        return None;
    }
    let plus = f[0].is_one();
    let m = if plus { 2 * n } else { n };
    let divisors: Vec<usize> = (1..=m).filter(|d| m % d == 0).collect();
    // Φ_d = (z^d - 1) / ∏_{e | d, e < d} Φ_e, in increasing d.
    let mut phi: Vec<(usize, Vec<BigInt>)> = Vec::new();
    for &d in &divisors {
        let mut q = vec![BigInt::zero(); d + 1];
        q[0] = -BigInt::one();
        q[d] = BigInt::one();
        for (e, pe) in &phi {
            if d % e == 0 {
                q = zpoly::div_exact(&q, pe)?;
            }
        }
        phi.push((d, q));
    }
    let mut out: Vec<Vec<BigInt>> =
        phi.into_iter().filter(|(d, _)| !plus || n % d != 0).map(|(_, q)| q).collect();
    out.sort_by(|x, y| x.len().cmp(&y.len()).then_with(|| x.iter().rev().cmp(y.iter().rev())));
    Some(out)
}

/// Capelli's theorem for a binomial `a z^n + b`: with `c = -b/a`, it is
/// irreducible over `Q` exactly when `c` is not a `p`-th power in `Q` for any
/// prime `p | n`, and not in `-4 Q^4` when `4 | n` (Lang, *Algebra*, VI §9).
/// `true` proves irreducibility without modular work (`z^1000 - 1/2`);
/// `false` for a reducible binomial and for every other polynomial.
fn binomial_is_irreducible(f: &[BigInt]) -> bool {
    let n = f.len() - 1;
    if n < 2 || f[0].is_zero() || f[1..n].iter().any(|c| !c.is_zero()) {
        return false;
    }
    // c = -f0/fn = num/den in lowest terms, den > 0.
    let c = Q::new(-f[0].clone(), f[n].clone());
    let (num, den) = (c.numer().clone(), c.denom().clone());
    let is_power = |x: &BigInt, p: u32| -> bool {
        let r = x.nth_root(p);
        &r.pow(p) == x
    };
    let mut m = n;
    let mut p = 2usize;
    while m > 1 {
        if m % p == 0 {
            while m % p == 0 {
                m /= p;
            }
            let pu = p as u32;
            let pth = if p == 2 {
                !num.is_negative() && is_power(&num, 2) && is_power(&den, 2)
            } else {
                is_power(&num.abs(), pu) && is_power(&den, pu)
            };
            if pth {
                return false;
            }
        }
        p += 1;
    }
    if n % 4 == 0 && num.is_negative() {
        // c = -4 t^4  <=>  -c/4 = t^4.
        let q = -c / Q::from_integer(4.into());
        if is_power(q.numer(), 4) && is_power(q.denom(), 4) {
            return false;
        }
    }
    true
}

/// Which degrees `0..=n` are sums of a subset of the modular factors.
fn subset_degrees(ddf: &[(usize, Vec<u64>)], n: usize) -> Vec<bool> {
    let mut s = vec![false; n + 1];
    s[0] = true;
    for (d, g) in ddf {
        for _ in 0..(g.len() - 1) / d {
            for k in (*d..=n).rev() {
                if s[k - d] {
                    s[k] = true;
                }
            }
        }
    }
    s
}

/// A primitive quadratic factors over `Z` exactly when its discriminant is a
/// square.
fn factor_quadratic(f: &[BigInt]) -> Vec<Vec<BigInt>> {
    let (c, b, a) = (&f[0], &f[1], &f[2]);
    let disc: BigInt = b * b - BigInt::from(4) * a * c;
    if disc.is_negative() {
        return vec![f.to_vec()];
    }
    let r = disc.sqrt();
    if &r * &r != disc {
        return vec![f.to_vec()];
    }
    // Roots (-b ± r) / 2a: factors (2a x + b ∓ r), made primitive.
    let two_a: BigInt = BigInt::from(2) * a;
    let mut out =
        vec![zpoly::primitive(&[b - &r, two_a.clone()]), zpoly::primitive(&[b + &r, two_a])];
    out.sort_by(|x, y| x.iter().rev().cmp(y.iter().rev()));
    out
}
