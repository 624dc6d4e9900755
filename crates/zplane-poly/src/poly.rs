//! `Poly<C>`: representation, invariants, constructors and accessors.
//!
//! A polynomial is a dense vector of coefficients in ascending order: index `k`
//! holds the coefficient of `x^k`. The invariant is that the last stored
//! coefficient is not zero ([`Coeff::is_zero`]: exactly zero, also for floats),
//! so the zero polynomial is the empty vector and `degree` is well defined.

use num_bigint::BigInt;
use num_traits::Zero;

use crate::bigint;
use crate::coeff::{Approx, Coeff, FieldCoeff, Q, Tol};
use crate::factor::zpoly;

/// `∏ (x - r_i)` for rational roots: the integer factors `b_i x - a_i`
/// (`r_i = a_i / b_i` in lowest terms) multiplied in a balanced tree, then
/// every coefficient divided by the leading one, `∏ b_i` (reduced by the
/// workspace's Lehmer gcd, [`bigint::reduced`]).
fn rational_from_roots(roots: &[Q]) -> Poly<Q> {
    let mut level: Vec<Vec<BigInt>> =
        roots.iter().map(|r| vec![-r.numer().clone(), r.denom().clone()]).collect();
    if level.is_empty() {
        return Poly::from_ascending(vec![<Q as Coeff>::one()]);
    }
    while level.len() > 1 {
        let mut next = Vec::with_capacity(level.len().div_ceil(2));
        let mut it = level.chunks(2);
        for pair in &mut it {
            next.push(match pair {
                [a, b] => zpoly::mul(a, b),
                [a] => a.clone(),
                _ => Vec::new(),
            });
        }
        level = next;
    }
    let c = level.pop().unwrap_or_default();
    let lead = c.last().cloned().unwrap_or_else(|| BigInt::from(1));
    let c: Vec<Q> = c
        .into_iter()
        .map(|x| {
            if Zero::is_zero(&x) { <Q as Coeff>::zero() } else { bigint::reduced(x, lead.clone()) }
        })
        .collect();
    Poly::from_ascending(c)
}

/// A univariate polynomial with coefficients of kind `C`.
///
/// # Examples
/// ```
/// use zplane_poly::Poly;
/// let p = Poly::from_descending([1.0, -2.4, 1.0, -0.4]);
/// assert_eq!(p.degree(), Some(3));
/// assert_eq!(p.coeff(2), -2.4);
/// assert_eq!(p.to_string(), "z^3 - 2.4z^2 + z - 0.4");
/// ```
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct Poly<C> {
    /// Ascending coefficients; no trailing (highest-power) zeros.
    pub(crate) c: Vec<C>,
    /// The variable's name, for printing only (`z` unless set).
    pub(crate) var: Var,
}

/// The name a polynomial prints its variable with. Arithmetic ignores it and
/// keeps the left operand's name.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q, Var};
/// let p: Poly<Q> = "s^2 + 1".parse()?;
/// assert_eq!(p.var(), Var::S);
/// assert_eq!(p.with_var(Var::W).to_string(), "w^2 + 1");
/// # Ok::<(), zplane_poly::ParseError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Var {
    /// `z`, the default.
    #[default]
    Z,
    /// `s`.
    S,
    /// `w`.
    W,
    /// `x`.
    X,
    /// `z^-1`, for polynomials in the backward shift.
    ZInv,
}

impl Var {
    /// The printed name.
    ///
    /// ```
    /// use zplane_poly::Var;
    /// assert_eq!(Var::S.name(), "s");
    /// assert_eq!(Var::ZInv.name(), "z^-1");
    /// ```
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Var::Z => "z",
            Var::S => "s",
            Var::W => "w",
            Var::X => "x",
            Var::ZInv => "z^-1",
        }
    }

    /// The printed `k`-th power of the variable, as polynomials print it:
    /// empty for `k = 0`, `z`, `z^2`, `z^-2` (LaTeX: `z^{2}`, `z^{-2}`).
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::Var;
    /// assert_eq!(Var::Z.power(2, false), "z^2");
    /// assert_eq!(Var::ZInv.power(2, true), "z^{-2}");
    /// ```
    #[must_use]
    pub fn power(self, k: usize, latex: bool) -> String {
        match (self, k, latex) {
            (_, 0, _) => String::new(),
            (Var::ZInv, 1, false) => "z^-1".to_string(),
            (Var::ZInv, 1, true) => "z^{-1}".to_string(),
            (Var::ZInv, k, false) => format!("z^-{k}"),
            (Var::ZInv, k, true) => format!("z^{{-{k}}}"),
            (v, 1, _) => v.name().to_string(),
            (v, k, false) => format!("{}^{k}", v.name()),
            (v, k, true) => format!("{}^{{{k}}}", v.name()),
        }
    }
}

impl<C: Coeff> Poly<C> {
    /// The zero polynomial.
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p = Poly::<Q>::zero();
    /// assert!(p.is_zero());
    /// assert_eq!(p.degree(), None);
    /// assert_eq!(p.to_string(), "0");
    /// ```
    #[must_use]
    pub fn zero() -> Self {
        Poly { c: Vec::new(), var: Var::Z }
    }

    /// The constant polynomial `1`.
    ///
    /// ```
    /// use zplane_poly::Poly;
    /// let p = Poly::<f64>::one();
    /// assert_eq!((p.degree(), p.coeff(0)), (Some(0), 1.0));
    /// ```
    #[must_use]
    pub fn one() -> Self {
        Poly::constant(C::one())
    }

    /// The constant polynomial `a`.
    ///
    /// ```
    /// use zplane_poly::Poly;
    /// assert_eq!(Poly::constant(-2.5).to_string(), "-2.5");
    /// // A zero constant is the zero polynomial.
    /// assert!(Poly::constant(0.0).is_zero());
    /// ```
    #[must_use]
    pub fn constant(a: C) -> Self {
        Poly::from_ascending(vec![a])
    }

    /// The monomial `x`.
    ///
    /// ```
    /// use zplane_poly::{Poly, Q, Var};
    /// assert_eq!(Poly::<Q>::x().to_string(), "z");
    /// assert_eq!(Poly::<Q>::x().with_var(Var::S).coeffs().len(), 2);
    /// ```
    #[must_use]
    pub fn x() -> Self {
        Poly::from_ascending(vec![C::zero(), C::one()])
    }

    /// The monomial `a x^k`.
    ///
    /// ```
    /// use zplane_poly::Poly;
    /// let p = Poly::monomial(3.0, 2);
    /// assert_eq!(p.to_string(), "3z^2");
    /// assert_eq!(p.coeffs(), [0.0, 0.0, 3.0]);
    /// ```
    #[must_use]
    pub fn monomial(a: C, k: usize) -> Self {
        let mut c = vec![C::zero(); k];
        c.push(a);
        Poly::from_ascending(c)
    }

    /// The linear factor `x - r`.
    ///
    /// ```
    /// use zplane_poly::Poly;
    /// let p = Poly::linear_root(0.5);
    /// assert_eq!(p.to_string(), "z - 0.5");
    /// assert_eq!(p.eval(&0.5), 0.0);
    /// ```
    #[must_use]
    pub fn linear_root(r: C) -> Self {
        Poly::from_ascending(vec![-r, C::one()])
    }

    /// Builds from coefficients `[a0, a1, a2, ...]` (lowest power first);
    /// high zeros are dropped.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::Poly;
    /// let p = Poly::from_ascending([2.0, 0.0, 1.0, 0.0]);
    /// assert_eq!(p.to_string(), "z^2 + 2");
    /// ```
    #[must_use]
    pub fn from_ascending(c: impl Into<Vec<C>>) -> Self {
        let mut p = Poly { c: c.into(), var: Var::Z };
        p.trim();
        p
    }

    /// Builds from coefficients highest power first, the order the textbook
    /// prints; leading zeros are dropped.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::Poly;
    /// let p = Poly::from_descending([0.0, 1.0, -0.5]);
    /// assert_eq!(p.to_string(), "z - 0.5");
    /// ```
    #[must_use]
    pub fn from_descending(c: impl Into<Vec<C>>) -> Self {
        let mut v: Vec<C> = c.into();
        v.reverse();
        Poly::from_ascending(v)
    }

    /// The monic polynomial with the given roots, `∏ (x - r_i)`.
    ///
    /// Exact rational roots (the kinds whose values are rationals,
    /// [`Coeff::as_rationals`]) are multiplied as integer factors
    /// `(b_i x - a_i)` for `r_i = a_i/b_i` in a balanced product tree, each
    /// product one big-integer multiplication (Kronecker substitution,
    /// [`zpoly::mul`](crate::factor::zpoly::mul)), and the common
    /// denominator `∏ b_i`, the product's leading coefficient, divided out
    /// once: `O(M(n) log n)` instead of `n` products with rationals (degree
    /// 1000 in milliseconds, not minutes). Other kinds multiply the linear
    /// factors in turn (`O(n^2)` operations, and in floating point the
    /// rounding of Horner's scheme per factor).
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p = Poly::from_roots(&[1.0, 2.0]);
    /// assert_eq!(p, Poly::from_descending([1.0, -3.0, 2.0]));
    /// let half = Q::new(1.into(), 2.into());
    /// let q: Poly<Q> = Poly::from_roots(&[half.clone(), -half]);
    /// // A terminating decimal prints as a decimal; the value is exact.
    /// assert_eq!(q.to_string(), "z^2 - 0.25");
    /// assert_eq!(q.coeffs()[0], Q::new((-1).into(), 4.into()));
    /// ```
    #[must_use]
    pub fn from_roots(roots: &[C]) -> Self {
        if roots.len() > 1 {
            if let Some(q) = C::as_rationals(roots) {
                let p = rational_from_roots(&q);
                let c: Option<Vec<C>> = p.c.into_iter().map(C::from_rational).collect();
                if let Some(c) = c {
                    return Poly::from_ascending(c);
                }
            }
        }
        roots.iter().fold(Poly::one(), |acc, r| acc * Poly::linear_root(r.clone()))
    }

    /// Sets the printed variable name.
    ///
    /// ```
    /// use zplane_poly::{Poly, Var};
    /// let p = Poly::from_descending([1.0, 2.0]).with_var(Var::S);
    /// assert_eq!(p.to_string(), "s + 2");
    /// ```
    #[must_use]
    pub fn with_var(mut self, var: Var) -> Self {
        self.var = var;
        self
    }

    /// The printed variable name.
    ///
    /// ```
    /// use zplane_poly::{Poly, Q, Var};
    /// let p: Poly<Q> = "w^2 - 1".parse().unwrap();
    /// assert_eq!(p.var(), Var::W);
    /// ```
    #[must_use]
    pub fn var(&self) -> Var {
        self.var
    }

    pub(crate) fn trim(&mut self) {
        while self.c.last().is_some_and(Coeff::is_zero) {
            self.c.pop();
        }
    }

    /// The degree; `None` for the zero polynomial.
    ///
    /// ```
    /// use zplane_poly::Poly;
    /// assert_eq!(Poly::from_descending([1.0, 0.0, -1.0]).degree(), Some(2));
    /// assert_eq!(Poly::constant(4.0).degree(), Some(0));
    /// assert_eq!(Poly::<f64>::zero().degree(), None);
    /// ```
    #[must_use]
    pub fn degree(&self) -> Option<usize> {
        self.c.len().checked_sub(1)
    }

    /// The degree, with `-1` standing for the zero polynomial's.
    ///
    /// ```
    /// use zplane_poly::Poly;
    /// assert_eq!(Poly::from_descending([1.0, 0.0, -1.0]).degree_i(), 2);
    /// assert_eq!(Poly::<f64>::zero().degree_i(), -1);
    /// ```
    #[must_use]
    pub fn degree_i(&self) -> isize {
        self.c.len() as isize - 1
    }

    /// Whether this is the zero polynomial.
    ///
    /// ```
    /// use zplane_poly::Poly;
    /// assert!(Poly::from_ascending([0.0, 0.0]).is_zero());
    /// assert!(!Poly::constant(1e-300).is_zero());
    /// ```
    #[must_use]
    pub fn is_zero(&self) -> bool {
        self.c.is_empty()
    }

    /// Whether this is a constant (including zero).
    ///
    /// ```
    /// use zplane_poly::Poly;
    /// assert!(Poly::constant(3.0).is_constant());
    /// assert!(Poly::<f64>::zero().is_constant());
    /// assert!(!Poly::<f64>::x().is_constant());
    /// ```
    #[must_use]
    pub fn is_constant(&self) -> bool {
        self.c.len() <= 1
    }

    /// The coefficient of `x^k` (zero beyond the degree).
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^2 - 0.4z".parse().unwrap();
    /// assert_eq!(p.coeff(1), Q::new((-2).into(), 5.into()));
    /// assert_eq!(p.coeff(0), Q::from_integer(0.into()));
    /// assert_eq!(p.coeff(7), Q::from_integer(0.into()));
    /// ```
    #[must_use]
    pub fn coeff(&self, k: usize) -> C {
        self.c.get(k).cloned().unwrap_or_else(C::zero)
    }

    /// The coefficients, lowest power first.
    ///
    /// ```
    /// use zplane_poly::Poly;
    /// let p = Poly::from_descending([1.0, -2.4, 1.0, -0.4]);
    /// assert_eq!(p.coeffs(), [-0.4, 1.0, -2.4, 1.0]);
    /// ```
    #[must_use]
    pub fn coeffs(&self) -> &[C] {
        &self.c
    }

    /// The coefficients, highest power first (the textbook's order).
    ///
    /// ```
    /// use zplane_poly::Poly;
    /// let p = Poly::from_ascending([-0.4, 1.0, -2.4, 1.0]);
    /// assert_eq!(p.to_descending(), [1.0, -2.4, 1.0, -0.4]);
    /// ```
    #[must_use]
    pub fn to_descending(&self) -> Vec<C> {
        self.c.iter().rev().cloned().collect()
    }

    /// Consumes into the ascending coefficient vector.
    ///
    /// ```
    /// use zplane_poly::Poly;
    /// assert_eq!(Poly::from_descending([2.0, 0.0, 1.0]).into_ascending(), vec![1.0, 0.0, 2.0]);
    /// ```
    #[must_use]
    pub fn into_ascending(self) -> Vec<C> {
        self.c
    }

    /// The leading coefficient; zero for the zero polynomial.
    ///
    /// ```
    /// use zplane_poly::Poly;
    /// assert_eq!(Poly::from_descending([2.0, 0.0, 1.0]).leading_coeff(), 2.0);
    /// assert_eq!(Poly::<f64>::zero().leading_coeff(), 0.0);
    /// ```
    #[must_use]
    pub fn leading_coeff(&self) -> C {
        self.c.last().cloned().unwrap_or_else(C::zero)
    }

    /// The lowest non-zero coefficient; zero for the zero polynomial.
    ///
    /// ```
    /// use zplane_poly::Poly;
    /// // z^3 + 2z: the lowest non-zero coefficient is 2.
    /// assert_eq!(Poly::from_descending([1.0, 0.0, 2.0, 0.0]).trailing_coeff(), 2.0);
    /// ```
    #[must_use]
    pub fn trailing_coeff(&self) -> C {
        self.c.iter().find(|a| !a.is_zero()).cloned().unwrap_or_else(C::zero)
    }

    /// The multiplicity of the root at zero: the number of low zero coefficients
    /// (`0` for the zero polynomial).
    ///
    /// ```
    /// use zplane_poly::Poly;
    /// // z^3 + 2z^2 = z^2 (z + 2): a double root at zero.
    /// assert_eq!(Poly::from_descending([1.0, 2.0, 0.0, 0.0]).valuation(), 2);
    /// assert_eq!(Poly::<f64>::zero().valuation(), 0);
    /// ```
    #[must_use]
    pub fn valuation(&self) -> usize {
        self.c.iter().take_while(|a| a.is_zero()).count().min(self.c.len())
    }

    /// Removes a factor `x^k`, `k` the [`valuation`](Self::valuation).
    ///
    /// ```
    /// use zplane_poly::Poly;
    /// let (k, q) = Poly::from_descending([1.0, 2.0, 0.0, 0.0]).strip_zero_roots();
    /// assert_eq!((k, q.to_string()), (2, "z + 2".to_string()));
    /// ```
    #[must_use]
    pub fn strip_zero_roots(&self) -> (usize, Self) {
        let k = self.valuation();
        (k, Poly { c: self.c[k.min(self.c.len())..].to_vec(), var: self.var })
    }

    /// Maps every coefficient (the result is re-trimmed).
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^2 + 1/4".parse().unwrap();
    /// let f: Poly<f64> = p.map(|c| zplane_poly::coeff::q_to_f64(c));
    /// assert_eq!(f.coeffs(), [0.25, 0.0, 1.0]);
    /// // Coefficients that map to zero are trimmed.
    /// assert_eq!(p.map(|_| 0.0).degree(), None);
    /// ```
    #[must_use]
    pub fn map<D: Coeff>(&self, f: impl FnMut(&C) -> D) -> Poly<D> {
        let mut p = Poly { c: self.c.iter().map(f).collect(), var: self.var };
        p.trim();
        p
    }

    /// This polynomial over [`Q`], when its coefficient kind runs the
    /// exact-rational algorithms ([`Coeff::as_rational_poly`]): borrowed for
    /// `Poly<Q>`, `None` for float and symbolic kinds.
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z - 0.5".parse().unwrap();
    /// assert_eq!(p.as_rational().unwrap().to_string(), "z - 0.5");
    /// assert!(Poly::from_descending([1.0, -0.5]).as_rational().is_none());
    /// ```
    #[must_use]
    pub fn as_rational(&self) -> Option<std::borrow::Cow<'_, Poly<Q>>> {
        C::as_rational_poly(self)
    }

    /// A polynomial over [`Q`] as one of this kind, through
    /// [`Coeff::from_rational`]: `Some` exactly for the kinds that run the
    /// exact-rational algorithms (for `Poly<Q>`, `p` itself), `None` for the
    /// others, so that an exact result never turns into floats silently.
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^2 - 2".parse().unwrap();
    /// assert_eq!(Poly::<Q>::from_rational(p.clone()), Some(p.clone()));
    /// assert_eq!(Poly::<f64>::from_rational(p), None);
    /// ```
    #[must_use]
    pub fn from_rational(p: Poly<Q>) -> Option<Self> {
        let var = p.var;
        if p.c.is_empty() {
            // The zero polynomial has no coefficient to ask: ask with zero.
            C::from_rational(<Q as num_traits::Zero>::zero())?;
        }
        let c = p.c.into_iter().map(C::from_rational).collect::<Option<Vec<C>>>()?;
        Some(Poly { c, var })
    }

    /// Multiplies by the scalar `a`.
    ///
    /// ```
    /// use zplane_poly::Poly;
    /// let p = Poly::from_descending([1.0, -0.5]).scale(&4.0);
    /// assert_eq!(p.to_string(), "4z - 2");
    /// ```
    #[must_use]
    pub fn scale(&self, a: &C) -> Self {
        self.map(|x| x.clone() * a.clone())
    }

    /// The reversal `x^n P(1/x)`, `n` the degree: coefficients in reverse order.
    /// Low zeros of `P` become dropped high zeros, so the degree may fall.
    ///
    /// ```
    /// use zplane_poly::Poly;
    /// // z^2 - 3z + 2 = (z - 1)(z - 2) reverses to 2z^2 - 3z + 1, roots 1 and 1/2.
    /// let r = Poly::from_descending([1.0, -3.0, 2.0]).reverse();
    /// assert_eq!(r.to_string(), "2z^2 - 3z + 1");
    /// // z^2 + z: the low zero becomes a dropped high zero.
    /// assert_eq!(Poly::from_descending([1.0, 1.0, 0.0]).reverse().degree(), Some(1));
    /// ```
    #[must_use]
    pub fn reverse(&self) -> Self {
        let mut c = self.c.clone();
        c.reverse();
        Poly::from_ascending(c).with_var(self.var)
    }

    /// The reversal with respect to a stated degree `n >= degree`:
    /// `x^n P(1/x)`.
    ///
    /// ```
    /// use zplane_poly::Poly;
    /// // z^3 (1/z - 1) = z^2 - z^3.
    /// let r = Poly::from_descending([1.0, -1.0]).reverse_to(3);
    /// assert_eq!(r.to_string(), "-z^3 + z^2");
    /// ```
    #[must_use]
    pub fn reverse_to(&self, n: usize) -> Self {
        let mut c = self.c.clone();
        c.resize(n + 1, C::zero());
        c.reverse();
        Poly::from_ascending(c).with_var(self.var)
    }

    /// The polynomial whose roots are the values of `z` where `self` is
    /// zero: a polynomial in `z^-1` is read as the equation `P(z^-1) = 0`
    /// and becomes the reversal `z^n P(z^-1)`, a polynomial in `z` (exact:
    /// only the coefficients' order changes); any other polynomial comes
    /// back unchanged.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "1 - 0.75z^-1 + 0.125z^-2".parse().unwrap();
    /// assert_eq!(p.in_z().to_string(), "z^2 - 0.75z + 0.125");
    /// let q: Poly<Q> = "s + 1".parse().unwrap();
    /// assert_eq!(q.in_z(), q);
    /// ```
    #[must_use]
    pub fn in_z(&self) -> Self {
        if self.var == Var::ZInv { self.reverse().with_var(Var::Z) } else { self.clone() }
    }

    /// `x^k P(x)`.
    ///
    /// ```
    /// use zplane_poly::Poly;
    /// let p = Poly::from_descending([1.0, 1.0]).shift_up(2);
    /// assert_eq!(p.to_string(), "z^3 + z^2");
    /// ```
    #[must_use]
    pub fn shift_up(&self, k: usize) -> Self {
        if self.is_zero() {
            return self.clone();
        }
        let mut c = vec![C::zero(); k];
        c.extend(self.c.iter().cloned());
        Poly { c, var: self.var }
    }

    /// The derivative `P'`.
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
    /// assert_eq!(p.derivative().to_string(), "3z^2 - 4.8z + 1");
    /// ```
    #[must_use]
    pub fn derivative(&self) -> Self {
        let c: Vec<C> = self
            .c
            .iter()
            .enumerate()
            .skip(1)
            .map(|(k, a)| a.clone() * C::from_i64(k as i64))
            .collect();
        Poly::from_ascending(c).with_var(self.var)
    }

    /// `P^n` by repeated squaring.
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z - 1".parse().unwrap();
    /// // Binomial coefficients 1, 3, 3, 1 with alternating signs.
    /// assert_eq!(p.pow(3).to_string(), "z^3 - 3z^2 + 3z - 1");
    /// assert_eq!(p.pow(0).to_string(), "1");
    /// ```
    #[must_use]
    pub fn pow(&self, mut n: u32) -> Self {
        let mut base = self.clone();
        let mut acc = Poly::one().with_var(self.var);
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

    /// The composition `P(Q(x))`, by Horner's rule over polynomials.
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^2 + 1".parse().unwrap();
    /// let q: Poly<Q> = "z - 1".parse().unwrap();
    /// // (z - 1)^2 + 1 = z^2 - 2z + 2.
    /// assert_eq!(p.compose(&q).to_string(), "z^2 - 2z + 2");
    /// ```
    #[must_use]
    pub fn compose(&self, q: &Self) -> Self {
        let mut acc = Poly::zero();
        for a in self.c.iter().rev() {
            acc = &acc * q + Poly::constant(a.clone());
        }
        acc.with_var(q.var)
    }

    /// Evaluates at `x` by Horner's rule.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::Poly;
    /// let p = Poly::from_descending([1.0, -2.4, 1.0, -0.4]);
    /// assert!((p.eval(&2.0)).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn eval(&self, x: &C) -> C {
        let mut acc = C::zero();
        for a in self.c.iter().rev() {
            acc = acc * x.clone() + a.clone();
        }
        acc
    }

    /// Evaluates at a point of another ring `D` that `C` maps into, by Horner's
    /// rule (for example a real polynomial at a complex point).
    ///
    /// ```
    /// use zplane_poly::{Complex64, Poly};
    /// // z^2 + 1 vanishes at j.
    /// let p = Poly::from_descending([1.0, 0.0, 1.0]);
    /// let v = p.eval_in(&Complex64::new(0.0, 1.0), |a| Complex64::new(*a, 0.0));
    /// assert_eq!(v, Complex64::new(0.0, 0.0));
    /// ```
    #[must_use]
    pub fn eval_in<D: Coeff>(&self, x: &D, embed: impl Fn(&C) -> D) -> D {
        let mut acc = D::zero();
        for a in self.c.iter().rev() {
            acc = acc * x.clone() + embed(a);
        }
        acc
    }

    /// Drops high coefficients that are zero within `tol`, relative to the
    /// largest coefficient magnitude. Exact kinds are unchanged.
    ///
    /// ```
    /// use zplane_poly::{Poly, Tol};
    /// // A leading 1e-17 is rounding noise next to 2: within 1000 ε of it.
    /// let p = Poly::from_ascending([1.0, 2.0, 1e-17]);
    /// assert_eq!(p.degree(), Some(2));
    /// assert_eq!(p.trim_within(Tol::default()).to_string(), "2z + 1");
    /// ```
    #[must_use]
    pub fn trim_within(&self, tol: Tol) -> Self
    where
        C: Approx,
    {
        let scale = self.max_magnitude();
        let mut c = self.c.clone();
        while c.last().is_some_and(|a| a.is_zero_within(tol, scale)) {
            c.pop();
        }
        Poly { c, var: self.var }
    }

    /// The largest coefficient magnitude (`0` for the zero polynomial).
    ///
    /// ```
    /// use zplane_poly::Poly;
    /// assert_eq!(Poly::from_descending([1.0, -3.0, 2.0]).max_magnitude(), 3.0);
    /// assert_eq!(Poly::<f64>::zero().max_magnitude(), 0.0);
    /// ```
    #[must_use]
    pub fn max_magnitude(&self) -> f64
    where
        C: Approx,
    {
        self.c.iter().map(Approx::magnitude).fold(0.0, f64::max)
    }
}

impl<C: FieldCoeff> Poly<C> {
    /// The monic associate (leading coefficient 1); zero stays zero.
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "2z^2 - 1".parse().unwrap();
    /// assert_eq!(p.monic().to_string(), "z^2 - 0.5");
    /// ```
    #[must_use]
    pub fn monic(&self) -> Self {
        if self.is_zero() {
            return self.clone();
        }
        let inv = self.leading_coeff().inv();
        let mut p = self.scale(&inv);
        // Exactly one, whatever rounding did to the product.
        if let Some(last) = p.c.last_mut() {
            *last = C::one();
        }
        p
    }

    /// The antiderivative with zero constant term.
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "3z^2 + 2z + 1".parse().unwrap();
    /// assert_eq!(p.integral().to_string(), "z^3 + z^2 + z");
    /// assert_eq!(p.integral().derivative(), p);
    /// ```
    #[must_use]
    pub fn integral(&self) -> Self {
        let mut c = vec![C::zero()];
        for (k, a) in self.c.iter().enumerate() {
            c.push(a.clone() / C::from_i64(k as i64 + 1));
        }
        Poly::from_ascending(c).with_var(self.var)
    }
}

impl<C: Coeff> Default for Poly<C> {
    fn default() -> Self {
        Poly::zero()
    }
}

impl<C: Coeff> From<C> for Poly<C> {
    fn from(a: C) -> Self {
        Poly::constant(a)
    }
}
