//! `MPoly`: sparse multivariate polynomials over exact rationals in named
//! symbols.
//!
//! A polynomial is a list of terms `(monomial, coefficient)` with non-zero
//! coefficients, sorted by the canonical term order from the leading term
//! down. A [`Monomial`] lists its symbols in the canonical symbol order (by
//! name) with positive exponents. The term order is *graded lexicographic*:
//! higher total degree first, then the exponent of the first symbol in name
//! order, and so on — the order in which the textbook writes `K^2 + 2K + 1` or
//! `K_T T^2 + J_m`. Because the representation is canonical, derived equality
//! and hashing are those of the mathematical value.

use std::cmp::Ordering;
use std::collections::HashMap;

use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};
use zplane_poly::{Poly, Q};

use crate::error::SymError;
use crate::symbol::Symbol;

/// A monomial: a product of symbols to positive powers, in symbol order.
///
/// # Examples
/// ```
/// use zplane_sym::{Monomial, Symbol};
/// let (k, t) = (Symbol::new("K"), Symbol::new("T"));
/// let m = Monomial::power(t, 1).mul(&Monomial::power(k, 2));
/// assert_eq!(m.factors(), &[(k, 2), (t, 1)]);
/// ```
#[derive(Clone, PartialEq, Eq, Hash, Debug, Default)]
pub struct Monomial(pub(crate) Vec<(Symbol, u32)>);

impl Monomial {
    /// The monomial `1`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::Monomial;
    /// assert!(Monomial::one().is_one());
    /// assert_eq!(Monomial::one().total_degree(), 0);
    /// ```
    #[must_use]
    pub fn one() -> Self {
        Monomial(Vec::new())
    }

    /// The monomial `s^e` (`1` when `e = 0`).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{Monomial, Symbol};
    /// let k = Symbol::new("K");
    /// assert_eq!(Monomial::power(k, 2).exponent(k), 2);
    /// assert!(Monomial::power(k, 0).is_one());
    /// ```
    #[must_use]
    pub fn power(s: Symbol, e: u32) -> Self {
        if e == 0 { Monomial::one() } else { Monomial(vec![(s, e)]) }
    }

    /// The symbols and their exponents, in symbol order.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{Monomial, Symbol};
    /// let (k, t) = (Symbol::new("K"), Symbol::new("T"));
    /// let m = Monomial::power(t, 3).mul(&Monomial::power(k, 1));
    /// assert_eq!(m.factors(), &[(k, 1), (t, 3)]);
    /// ```
    #[must_use]
    pub fn factors(&self) -> &[(Symbol, u32)] {
        &self.0
    }

    /// The total degree.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{Monomial, Symbol};
    /// let (k, t) = (Symbol::new("K"), Symbol::new("T"));
    /// assert_eq!(Monomial::power(k, 2).mul(&Monomial::power(t, 1)).total_degree(), 3);
    /// ```
    #[must_use]
    pub fn total_degree(&self) -> u32 {
        self.0.iter().map(|p| p.1).sum()
    }

    /// The exponent of `s` (0 if absent).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{Monomial, Symbol};
    /// let (k, t) = (Symbol::new("K"), Symbol::new("T"));
    /// assert_eq!(Monomial::power(k, 3).exponent(k), 3);
    /// assert_eq!(Monomial::power(k, 3).exponent(t), 0);
    /// ```
    #[must_use]
    pub fn exponent(&self, s: Symbol) -> u32 {
        self.0.iter().find(|p| p.0 == s).map_or(0, |p| p.1)
    }

    /// Whether this is the monomial `1`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{Monomial, Symbol};
    /// assert!(Monomial::one().is_one());
    /// assert!(!Monomial::power(Symbol::new("K"), 1).is_one());
    /// ```
    #[must_use]
    pub fn is_one(&self) -> bool {
        self.0.is_empty()
    }

    /// The product of two monomials.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{Monomial, Symbol};
    /// let k = Symbol::new("K");
    /// assert_eq!(Monomial::power(k, 1).mul(&Monomial::power(k, 2)), Monomial::power(k, 3));
    /// ```
    #[must_use]
    pub fn mul(&self, other: &Monomial) -> Monomial {
        if self.0.is_empty() {
            return other.clone();
        }
        if other.0.is_empty() {
            return self.clone();
        }
        let mut out = Vec::with_capacity(self.0.len() + other.0.len());
        let (mut i, mut j) = (0, 0);
        while i < self.0.len() && j < other.0.len() {
            let (a, b) = (self.0[i], other.0[j]);
            match a.0.cmp(&b.0) {
                Ordering::Less => {
                    out.push(a);
                    i += 1;
                }
                Ordering::Greater => {
                    out.push(b);
                    j += 1;
                }
                Ordering::Equal => {
                    out.push((a.0, a.1 + b.1));
                    i += 1;
                    j += 1;
                }
            }
        }
        out.extend_from_slice(&self.0[i..]);
        out.extend_from_slice(&other.0[j..]);
        Monomial(out)
    }

    /// The quotient `self / other` when `other` divides `self`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{Monomial, Symbol};
    /// let k = Symbol::new("K");
    /// assert_eq!(Monomial::power(k, 3).div(&Monomial::power(k, 1)), Some(Monomial::power(k, 2)));
    /// assert_eq!(Monomial::power(k, 1).div(&Monomial::power(k, 2)), None);
    /// ```
    #[must_use]
    pub fn div(&self, other: &Monomial) -> Option<Monomial> {
        let mut out = Vec::with_capacity(self.0.len());
        let mut j = 0;
        for &(s, e) in &self.0 {
            if j < other.0.len() && other.0[j].0 == s {
                let f = other.0[j].1;
                j += 1;
                match e.cmp(&f) {
                    Ordering::Less => return None,
                    Ordering::Equal => {}
                    Ordering::Greater => out.push((s, e - f)),
                }
            } else if j < other.0.len() && other.0[j].0 < s {
                return None;
            } else {
                out.push((s, e));
            }
        }
        if j < other.0.len() {
            return None;
        }
        Some(Monomial(out))
    }

    /// The monomial without `s`, and the exponent `s` had.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{Monomial, Symbol};
    /// let (k, t) = (Symbol::new("K"), Symbol::new("T"));
    /// let m = Monomial::power(k, 2).mul(&Monomial::power(t, 1));
    /// assert_eq!(m.remove(k), (Monomial::power(t, 1), 2));
    /// ```
    #[must_use]
    pub fn remove(&self, s: Symbol) -> (Monomial, u32) {
        let mut e = 0;
        let v = self
            .0
            .iter()
            .filter(|p| {
                if p.0 == s {
                    e = p.1;
                    false
                } else {
                    true
                }
            })
            .copied()
            .collect();
        (Monomial(v), e)
    }

    /// The canonical term order (graded lexicographic, symbols in name order).
    ///
    /// # Examples
    /// ```
    /// use std::cmp::Ordering;
    /// use zplane_sym::{Monomial, Symbol};
    /// let (k, t) = (Symbol::new("K"), Symbol::new("T"));
    /// let kt = Monomial::power(k, 1).mul(&Monomial::power(t, 1));
    /// assert_eq!(Monomial::power(k, 2).order(&kt), Ordering::Greater);
    /// assert_eq!(Monomial::power(k, 1).order(&Monomial::power(t, 2)), Ordering::Less);
    /// ```
    #[must_use]
    pub fn order(&self, other: &Monomial) -> Ordering {
        self.total_degree().cmp(&other.total_degree()).then_with(|| self.lex(other))
    }

    fn lex(&self, other: &Monomial) -> Ordering {
        for (a, b) in self.0.iter().zip(&other.0) {
            match a.0.cmp(&b.0) {
                // `a` has a symbol that `b` lacks at this point: `a` is larger.
                Ordering::Less => return Ordering::Greater,
                Ordering::Greater => return Ordering::Less,
                Ordering::Equal => match a.1.cmp(&b.1) {
                    Ordering::Equal => {}
                    o => return o,
                },
            }
        }
        self.0.len().cmp(&other.0.len())
    }
}

/// A sparse multivariate polynomial with rational coefficients.
///
/// # Examples
/// ```
/// use zplane_sym::MPoly;
/// let k = MPoly::symbol("K");
/// let p = &(&k * &k) - &MPoly::constant_i64(1);
/// let q = &k - &MPoly::constant_i64(1);
/// assert_eq!(p.div_exact(&q).unwrap(), &k + &MPoly::constant_i64(1));
/// assert_eq!(p.to_string(), "K^2 - 1");
/// ```
#[derive(Clone, PartialEq, Eq, Hash, Default)]
pub struct MPoly {
    /// Terms from the leading one down; coefficients are never zero.
    pub(crate) terms: Vec<(Monomial, Q)>,
}

pub(crate) fn q_int(n: i64) -> Q {
    Q::from_integer(BigInt::from(n))
}

impl MPoly {
    /// The zero polynomial.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::MPoly;
    /// assert!(MPoly::zero().is_zero());
    /// assert_eq!(MPoly::zero().len(), 0);
    /// ```
    #[must_use]
    pub fn zero() -> Self {
        MPoly { terms: Vec::new() }
    }

    /// The constant `1`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::MPoly;
    /// assert!(MPoly::one().is_one());
    /// assert_eq!(MPoly::one(), MPoly::constant_i64(1));
    /// ```
    #[must_use]
    pub fn one() -> Self {
        MPoly::constant(Q::one())
    }

    /// A constant.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::MPoly;
    /// let c = zplane_poly::q("3/2").unwrap();
    /// assert_eq!(MPoly::constant(c.clone()).as_constant(), Some(c));
    /// ```
    #[must_use]
    pub fn constant(c: Q) -> Self {
        MPoly::term(c, Monomial::one())
    }

    /// An integer constant.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::MPoly;
    /// assert_eq!(MPoly::constant_i64(-2).as_constant(), Some(zplane_poly::q("-2").unwrap()));
    /// ```
    #[must_use]
    pub fn constant_i64(c: i64) -> Self {
        MPoly::constant(q_int(c))
    }

    /// The polynomial `s`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{MPoly, Symbol};
    /// assert_eq!(MPoly::var(Symbol::new("K")), MPoly::symbol("K"));
    /// ```
    #[must_use]
    pub fn var(s: Symbol) -> Self {
        MPoly::term(Q::one(), Monomial::power(s, 1))
    }

    /// The polynomial of the symbol with this name.
    ///
    /// # Panics
    /// If `name` is not an identifier (see [`Symbol::new`]).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{MPoly, Symbol};
    /// let k = MPoly::symbol("K");
    /// assert_eq!(k.symbols(), vec![Symbol::new("K")]);
    /// assert_eq!(k.to_string(), "K");
    /// ```
    #[must_use]
    pub fn symbol(name: &str) -> Self {
        MPoly::var(Symbol::new(name))
    }

    /// The single term `c · m`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{MPoly, Monomial, Symbol};
    /// let two = zplane_poly::q("2").unwrap();
    /// let p = MPoly::term(two.clone(), Monomial::power(Symbol::new("K"), 3));
    /// assert_eq!((p.total_degree(), p.leading_coeff()), (Some(3), two));
    /// ```
    #[must_use]
    pub fn term(c: Q, m: Monomial) -> Self {
        if c.is_zero() { MPoly::zero() } else { MPoly { terms: vec![(m, c)] } }
    }

    /// Builds from arbitrary terms (any order, repeats and zeros allowed).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{MPoly, Monomial, Symbol};
    /// let one = zplane_poly::q("1").unwrap();
    /// let k = Monomial::power(Symbol::new("K"), 1);
    /// let p = MPoly::from_terms([(Monomial::one(), one.clone()), (k.clone(), one.clone()), (k, one)]);
    /// assert_eq!(p.to_string(), "2K + 1");
    /// ```
    #[must_use]
    pub fn from_terms(terms: impl IntoIterator<Item = (Monomial, Q)>) -> Self {
        let mut v: Vec<(Monomial, Q)> = terms.into_iter().collect();
        v.sort_by(|a, b| b.0.order(&a.0));
        let mut out: Vec<(Monomial, Q)> = Vec::with_capacity(v.len());
        for (m, c) in v {
            match out.last_mut() {
                Some(last) if last.0 == m => last.1 = crate::int::q_add(&last.1, &c),
                _ => {
                    if let Some(last) = out.last() {
                        if last.1.is_zero() {
                            out.pop();
                        }
                    }
                    out.push((m, c));
                }
            }
        }
        if out.last().is_some_and(|t| t.1.is_zero()) {
            out.pop();
        }
        MPoly { terms: out }
    }

    /// The terms, leading term first.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{MPoly, Monomial, Symbol};
    /// let p = &MPoly::symbol("K").pow(2) + &MPoly::one();
    /// assert_eq!(p.terms()[0].0, Monomial::power(Symbol::new("K"), 2));
    /// assert_eq!(p.terms()[1].0, Monomial::one());
    /// ```
    #[must_use]
    pub fn terms(&self) -> &[(Monomial, Q)] {
        &self.terms
    }

    /// The number of terms (zero for the zero polynomial, see [`is_zero`](Self::is_zero)).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::MPoly;
    /// let p = &MPoly::symbol("K").pow(2) - &MPoly::one();
    /// assert_eq!(p.len(), 2);
    /// ```
    #[must_use]
    #[allow(clippy::len_without_is_empty)] // `is_zero` is the emptiness test
    pub fn len(&self) -> usize {
        self.terms.len()
    }

    /// Whether this is the zero polynomial.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::MPoly;
    /// let k = MPoly::symbol("K");
    /// assert!((&k - &k).is_zero());
    /// assert!(!k.is_zero());
    /// ```
    #[must_use]
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// Whether this is the constant `1`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::MPoly;
    /// assert!(MPoly::constant_i64(1).is_one());
    /// assert!(!MPoly::constant_i64(2).is_one());
    /// ```
    #[must_use]
    pub fn is_one(&self) -> bool {
        self.terms.len() == 1 && self.terms[0].0.is_one() && self.terms[0].1.is_one()
    }

    /// Whether this is a constant (zero included).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::MPoly;
    /// assert!(MPoly::constant_i64(5).is_constant() && MPoly::zero().is_constant());
    /// assert!(!MPoly::symbol("K").is_constant());
    /// ```
    #[must_use]
    pub fn is_constant(&self) -> bool {
        self.terms.is_empty() || (self.terms.len() == 1 && self.terms[0].0.is_one())
    }

    /// The value of a constant polynomial.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::MPoly;
    /// assert_eq!(MPoly::zero().as_constant(), Some(zplane_poly::q("0").unwrap()));
    /// assert_eq!(MPoly::symbol("K").as_constant(), None);
    /// ```
    #[must_use]
    pub fn as_constant(&self) -> Option<Q> {
        match self.terms.as_slice() {
            [] => Some(Q::zero()),
            [(m, c)] if m.is_one() => Some(c.clone()),
            _ => None,
        }
    }

    /// The leading coefficient in the term order (zero for zero).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::MPoly;
    /// let k = MPoly::symbol("K");
    /// let p = &k.pow(2).scale(&zplane_poly::q("3").unwrap()) + &k;
    /// assert_eq!(p.leading_coeff(), zplane_poly::q("3").unwrap());
    /// ```
    #[must_use]
    pub fn leading_coeff(&self) -> Q {
        self.terms.first().map_or_else(Q::zero, |t| t.1.clone())
    }

    /// The total degree (`None` for zero).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::MPoly;
    /// let (k, t) = (MPoly::symbol("K"), MPoly::symbol("T"));
    /// assert_eq!((&(&k.pow(2) * &t) + &t).total_degree(), Some(3));
    /// assert_eq!(MPoly::zero().total_degree(), None);
    /// ```
    #[must_use]
    pub fn total_degree(&self) -> Option<u32> {
        self.terms.iter().map(|t| t.0.total_degree()).max()
    }

    /// The symbols that occur, in canonical order.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{MPoly, Symbol};
    /// let p = &MPoly::symbol("T") + &MPoly::symbol("K");
    /// assert_eq!(p.symbols(), vec![Symbol::new("K"), Symbol::new("T")]);
    /// ```
    #[must_use]
    pub fn symbols(&self) -> Vec<Symbol> {
        let mut v: Vec<Symbol> =
            self.terms.iter().flat_map(|t| t.0.0.iter().map(|p| p.0)).collect();
        v.sort();
        v.dedup();
        v
    }

    /// Whether `s` occurs.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{MPoly, Symbol};
    /// let p = &MPoly::symbol("K") + &MPoly::one();
    /// assert!(p.contains(Symbol::new("K")) && !p.contains(Symbol::new("T")));
    /// ```
    #[must_use]
    pub fn contains(&self, s: Symbol) -> bool {
        self.terms.iter().any(|t| t.0.0.iter().any(|p| p.0 == s))
    }

    /// The degree in `s` (`None` for zero).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{MPoly, Symbol};
    /// let p = &MPoly::symbol("K").pow(2) * &MPoly::symbol("T");
    /// assert_eq!(p.degree_in(Symbol::new("K")), Some(2));
    /// assert_eq!(p.degree_in(Symbol::new("T")), Some(1));
    /// ```
    #[must_use]
    pub fn degree_in(&self, s: Symbol) -> Option<u32> {
        self.terms.iter().map(|t| t.0.exponent(s)).max()
    }

    /// The coefficients as a polynomial in `s`: entry `k` is the coefficient of
    /// `s^k`, a polynomial in the other symbols.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{MPoly, Symbol};
    /// let (k, t) = (MPoly::symbol("K"), MPoly::symbol("T"));
    /// let p = &(&(&k * &t) + &k) + &t; // (T + 1) K + T
    /// assert_eq!(p.coeffs_in(Symbol::new("K")), vec![t.clone(), &t + &MPoly::one()]);
    /// ```
    #[must_use]
    pub fn coeffs_in(&self, s: Symbol) -> Vec<MPoly> {
        let Some(d) = self.degree_in(s) else {
            return Vec::new();
        };
        let mut buckets: Vec<Vec<(Monomial, Q)>> = vec![Vec::new(); d as usize + 1];
        for (m, c) in &self.terms {
            let (rest, e) = m.remove(s);
            buckets[e as usize].push((rest, c.clone()));
        }
        // Removing one symbol keeps the relative order within a bucket only
        // for lex orders, so re-sort each (cheap: buckets are small).
        buckets.into_iter().map(MPoly::from_terms).collect()
    }

    /// The inverse of [`coeffs_in`](Self::coeffs_in): `Σ c_k s^k`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{MPoly, Symbol};
    /// let t = MPoly::symbol("T");
    /// let p = MPoly::from_coeffs_in(Symbol::new("K"), &[t.clone(), MPoly::one()]);
    /// assert_eq!(p, &MPoly::symbol("K") + &t);
    /// ```
    #[must_use]
    pub fn from_coeffs_in(s: Symbol, coeffs: &[MPoly]) -> MPoly {
        let terms = coeffs.iter().enumerate().flat_map(|(k, c)| {
            let sk = Monomial::power(s, k as u32);
            c.terms.iter().map(move |(m, q)| (m.mul(&sk), q.clone()))
        });
        MPoly::from_terms(terms)
    }

    /// The leading coefficient as a polynomial in `s` (a polynomial in the
    /// other symbols).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{MPoly, Symbol};
    /// let (k, t) = (MPoly::symbol("K"), MPoly::symbol("T"));
    /// let p = &(&(&k * &t) + &k) + &t; // (T + 1) K + T
    /// assert_eq!(p.lc_in(Symbol::new("K")), &t + &MPoly::one());
    /// ```
    #[must_use]
    pub fn lc_in(&self, s: Symbol) -> MPoly {
        let Some(d) = self.degree_in(s) else {
            return MPoly::zero();
        };
        MPoly::from_terms(self.terms.iter().filter_map(|(m, c)| {
            let (rest, e) = m.remove(s);
            (e == d).then(|| (rest, c.clone()))
        }))
    }

    /// Multiplies by a rational.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::MPoly;
    /// let k = MPoly::symbol("K");
    /// assert_eq!(k.scale(&zplane_poly::q("2").unwrap()), &k + &k);
    /// ```
    #[must_use]
    pub fn scale(&self, c: &Q) -> MPoly {
        if c.is_zero() {
            return MPoly::zero();
        }
        MPoly {
            terms: self.terms.iter().map(|(m, a)| (m.clone(), crate::int::q_mul(a, c))).collect(),
        }
    }

    /// Multiplies by a monomial term `c · m`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{MPoly, Monomial, Symbol};
    /// let (k, three) = (MPoly::symbol("K"), zplane_poly::q("3").unwrap());
    /// let p = k.mul_term(&Monomial::power(Symbol::new("K"), 1), &three);
    /// assert_eq!(p, k.pow(2).scale(&three));
    /// ```
    #[must_use]
    pub fn mul_term(&self, m: &Monomial, c: &Q) -> MPoly {
        if c.is_zero() {
            return MPoly::zero();
        }
        // Multiplying by a monomial preserves the (monomial) term order.
        MPoly {
            terms: self.terms.iter().map(|(n, a)| (n.mul(m), crate::int::q_mul(a, c))).collect(),
        }
    }

    /// `self^n` by repeated squaring.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::MPoly;
    /// let p = &MPoly::symbol("K") + &MPoly::one();
    /// assert_eq!(p.pow(2).to_string(), "K^2 + 2K + 1");
    /// assert!(p.pow(0).is_one());
    /// ```
    #[must_use]
    pub fn pow(&self, mut n: u32) -> MPoly {
        let mut base = self.clone();
        let mut acc = MPoly::one();
        while n > 0 {
            if n & 1 == 1 {
                acc = &acc * &base;
            }
            n >>= 1;
            if n > 0 {
                base = &base * &base;
            }
        }
        acc
    }

    /// The exact quotient `self / d`.
    ///
    /// # Errors
    /// [`SymError::DivisionByZero`] for `d = 0` and [`SymError::NotDivisible`]
    /// when `d` does not divide `self`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::MPoly;
    /// let k = MPoly::symbol("K");
    /// assert!(k.div_exact(&MPoly::zero()).is_err());
    /// assert!(MPoly::one().div_exact(&k).is_err());
    /// ```
    pub fn div_exact(&self, d: &MPoly) -> Result<MPoly, SymError> {
        if d.is_zero() {
            return Err(SymError::DivisionByZero);
        }
        if let Some(c) = d.as_constant() {
            return Ok(self.scale(&c.recip()));
        }
        if let Some(q) = crate::dense::try_div_exact_univariate(self, d) {
            return q;
        }
        let (lm, lc) = (&d.terms[0].0, &d.terms[0].1);
        let lc_inv = lc.recip();
        let mut r = self.clone();
        let mut q = Vec::new();
        while let Some((m, c)) = r.terms.first() {
            let Some(t) = m.div(lm) else {
                return Err(SymError::NotDivisible);
            };
            let tc = c * &lc_inv;
            r = &r - &d.mul_term(&t, &tc);
            q.push((t, tc));
        }
        // Quotient terms were produced in decreasing order.
        Ok(MPoly { terms: q })
    }

    /// The formal partial derivative `∂/∂s`, treating every other symbol
    /// (atoms included) as independent of `s`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{MPoly, Symbol};
    /// let (k, t) = (MPoly::symbol("K"), MPoly::symbol("T"));
    /// let p = &k.pow(2) * &t;
    /// assert_eq!(p.partial(Symbol::new("K")), (&k * &t).scale(&zplane_poly::q("2").unwrap()));
    /// ```
    #[must_use]
    pub fn partial(&self, s: Symbol) -> MPoly {
        MPoly::from_terms(self.terms.iter().filter_map(|(m, c)| {
            let e = m.exponent(s);
            if e == 0 {
                return None;
            }
            let (rest, _) = m.remove(s);
            Some((rest.mul(&Monomial::power(s, e - 1)), c * q_int(i64::from(e))))
        }))
    }

    /// Substitutes the polynomial `by` for `s` (Horner's rule in `s`).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{MPoly, Symbol};
    /// let t1 = &MPoly::symbol("T") + &MPoly::one();
    /// assert_eq!(MPoly::symbol("K").pow(2).subst(Symbol::new("K"), &t1), t1.pow(2));
    /// ```
    #[must_use]
    pub fn subst(&self, s: Symbol, by: &MPoly) -> MPoly {
        if !self.contains(s) {
            return self.clone();
        }
        let cs = self.coeffs_in(s);
        let mut acc = MPoly::zero();
        for c in cs.iter().rev() {
            acc = &(&acc * by) + c;
        }
        acc
    }

    /// Evaluates with the value of each symbol given by `value`, in any ring
    /// that rationals map into.
    ///
    /// # Errors
    /// Whatever `value` returns for a symbol it cannot value.
    ///
    /// # Examples
    /// ```
    /// use num_traits::ToPrimitive;
    /// use zplane_sym::MPoly;
    /// let p = &MPoly::symbol("K").pow(2) + &MPoly::one();
    /// let v = p.eval_with(&mut |_| Ok::<_, ()>(3.0_f64), &|c| c.to_f64().unwrap());
    /// assert_eq!(v, Ok(10.0));
    /// ```
    pub fn eval_with<T, E>(
        &self,
        value: &mut dyn FnMut(Symbol) -> Result<T, E>,
        from_q: &dyn Fn(&Q) -> T,
    ) -> Result<T, E>
    where
        T: Clone + std::ops::Add<Output = T> + std::ops::Mul<Output = T>,
    {
        let mut cache: HashMap<Symbol, T> = HashMap::new();
        let mut acc = from_q(&Q::zero());
        for (m, c) in &self.terms {
            let mut t = from_q(c);
            for &(s, e) in &m.0 {
                let v = match cache.get(&s) {
                    Some(v) => v.clone(),
                    None => {
                        let v = value(s)?;
                        cache.insert(s, v.clone());
                        v
                    }
                };
                for _ in 0..e {
                    t = t * v.clone();
                }
            }
            acc = acc + t;
        }
        Ok(acc)
    }

    /// Evaluates at rational values of the symbols.
    ///
    /// # Errors
    /// [`SymError::MissingValue`] for a symbol without a value.
    ///
    /// # Examples
    /// ```
    /// use std::collections::HashMap;
    /// use zplane_sym::{MPoly, Symbol};
    /// let q = |s| zplane_poly::q(s).unwrap();
    /// let p = &MPoly::symbol("K").pow(2) + &MPoly::one();
    /// let at = HashMap::from([(Symbol::new("K"), q("1/2"))]);
    /// assert_eq!(p.eval_q(&at).unwrap(), q("5/4"));
    /// assert!(p.eval_q(&HashMap::new()).is_err());
    /// ```
    pub fn eval_q(&self, values: &HashMap<Symbol, Q>) -> Result<Q, SymError> {
        self.eval_with(
            &mut |s| values.get(&s).cloned().ok_or(SymError::MissingValue { name: s.to_string() }),
            &|q| q.clone(),
        )
    }

    /// The integer normal form: `self = c · p` with `p` having coprime integer
    /// coefficients and a positive leading coefficient. Returns `(c, p)`;
    /// zero gives `(0, 0)`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::MPoly;
    /// let q = |s| zplane_poly::q(s).unwrap();
    /// let p = &MPoly::symbol("K").scale(&q("1/2")) + &MPoly::constant(q("1/3"));
    /// let (c, prim) = p.integer_primitive();
    /// assert_eq!((c, prim.to_string()), (q("1/6"), "3K + 2".to_string()));
    /// ```
    #[must_use]
    pub fn integer_primitive(&self) -> (Q, MPoly) {
        if self.is_zero() {
            return (Q::zero(), MPoly::zero());
        }
        let (num_gcd, den_lcm) = content_parts(self.terms.iter().map(|t| &t.1));
        let neg = self.terms[0].1.is_negative();
        // Each coefficient n/d becomes n (L/d) / G, an exact integer.
        let terms = self
            .terms
            .iter()
            .map(|(m, q)| {
                let f = if q.denom().is_one() { den_lcm.clone() } else { &den_lcm / q.denom() };
                let x = crate::int::mul_div_exact(q.numer(), &f, &num_gcd);
                (m.clone(), Q::from_integer(if neg { -x } else { x }))
            })
            .collect();
        let c = crate::int::q_new(num_gcd, den_lcm);
        (if neg { -c } else { c }, MPoly { terms })
    }

    /// Whether every coefficient is an integer.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::MPoly;
    /// let k = MPoly::symbol("K");
    /// assert!(k.scale(&zplane_poly::q("2").unwrap()).has_integer_coeffs());
    /// assert!(!k.scale(&zplane_poly::q("1/2").unwrap()).has_integer_coeffs());
    /// ```
    #[must_use]
    pub fn has_integer_coeffs(&self) -> bool {
        self.terms.iter().all(|t| t.1.is_integer())
    }

    /// The polynomial in one symbol `s` as a dense [`Poly<Q>`] (ascending),
    /// or `None` if another symbol occurs.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{MPoly, Symbol};
    /// let q = |s| zplane_poly::q(s).unwrap();
    /// let (k, t) = (MPoly::symbol("K"), MPoly::symbol("T"));
    /// let p = (&k.pow(2) - &MPoly::one()).to_univariate(Symbol::new("K")).unwrap();
    /// assert_eq!(p.coeffs(), &[q("-1"), q("0"), q("1")]);
    /// assert!((&k * &t).to_univariate(Symbol::new("K")).is_none());
    /// ```
    #[must_use]
    pub fn to_univariate(&self, s: Symbol) -> Option<Poly<Q>> {
        let d = self.degree_in(s).unwrap_or(0) as usize;
        let mut c = vec![Q::zero(); d + 1];
        for (m, a) in &self.terms {
            match m.0.as_slice() {
                [] => c[0] = a.clone(),
                [(t, e)] if *t == s => c[*e as usize] = a.clone(),
                _ => return None,
            }
        }
        Some(Poly::from_ascending(c))
    }

    /// The polynomial `Σ p_k s^k` from a dense univariate polynomial.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::Poly;
    /// use zplane_sym::{MPoly, Symbol};
    /// let q = |s| zplane_poly::q(s).unwrap();
    /// let p = Poly::from_ascending(vec![q("-1"), q("0"), q("1")]);
    /// assert_eq!(MPoly::from_univariate(Symbol::new("K"), &p), &MPoly::symbol("K").pow(2) - &MPoly::one());
    /// ```
    #[must_use]
    pub fn from_univariate(s: Symbol, p: &Poly<Q>) -> MPoly {
        let terms = p
            .coeffs()
            .iter()
            .enumerate()
            .rev()
            .filter(|(_, c)| !c.is_zero())
            .map(|(k, c)| (Monomial::power(s, k as u32), c.clone()))
            .collect();
        MPoly { terms }
    }
}

/// The gcd of the numerators and the lcm of the denominators of `qs`.
pub(crate) fn content_parts<'a>(qs: impl Iterator<Item = &'a Q>) -> (BigInt, BigInt) {
    crate::int::content_parts(qs)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn k() -> MPoly {
        MPoly::symbol("K")
    }
    fn t() -> MPoly {
        MPoly::symbol("T")
    }

    #[test]
    fn term_order_is_graded_lex_by_name() {
        // K^2 + K T + T^2 + K + 1 in the order the terms must be listed.
        let p = MPoly::from_terms([
            (Monomial::one(), q_int(1)),
            (Monomial::power(Symbol::new("K"), 1), q_int(1)),
            (Monomial::power(Symbol::new("T"), 2), q_int(1)),
            (Monomial::power(Symbol::new("K"), 2), q_int(1)),
            (
                Monomial::power(Symbol::new("K"), 1).mul(&Monomial::power(Symbol::new("T"), 1)),
                q_int(1),
            ),
        ]);
        let degs: Vec<(u32, u32)> = p
            .terms()
            .iter()
            .map(|(m, _)| (m.exponent(Symbol::new("K")), m.exponent(Symbol::new("T"))))
            .collect();
        assert_eq!(degs, vec![(2, 0), (1, 1), (0, 2), (1, 0), (0, 0)]);
    }

    #[test]
    fn cancellation_to_zero_and_exact_division() {
        let p = &(&k() + &t()) * &(&k() - &t());
        let q = &(&k() * &k()) - &(&t() * &t());
        assert!((&p - &q).is_zero());
        assert_eq!(p.div_exact(&(&k() + &t())).unwrap(), &k() - &t());
        assert_eq!(p.div_exact(&(&k() + &MPoly::one())), Err(SymError::NotDivisible));
        assert_eq!(p.div_exact(&MPoly::zero()), Err(SymError::DivisionByZero));
    }

    #[test]
    fn coefficients_in_a_symbol_round_trip() {
        let p = &(&(&k() * &t()) * &t()) + &(&k() - &MPoly::constant_i64(3));
        let cs = p.coeffs_in(Symbol::new("T"));
        assert_eq!(cs.len(), 3);
        assert_eq!(cs[2], k());
        assert_eq!(MPoly::from_coeffs_in(Symbol::new("T"), &cs), p);
    }

    #[test]
    fn integer_primitive_normal_form() {
        // -(1/2) K + 3/4 = -(1/4) (2K - 3)
        let p = &k().scale(&Q::new(BigInt::from(-1), BigInt::from(2)))
            + &MPoly::constant(Q::new(BigInt::from(3), BigInt::from(4)));
        let (c, pp) = p.integer_primitive();
        assert_eq!(c, Q::new(BigInt::from(-1), BigInt::from(4)));
        assert_eq!(pp, &k().scale(&q_int(2)) - &MPoly::constant_i64(3));
    }
}
