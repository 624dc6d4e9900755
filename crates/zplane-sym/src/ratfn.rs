//! `RatFn`: rational functions over Q in named symbols, in lowest terms.
//!
//! # Normal form
//! A `RatFn` is `num / den` with
//! * `gcd(num, den) = 1` (multivariate gcd, see [`gcd`](crate::gcd));
//! * every coefficient of `num` and `den` an integer, the gcd of all of them
//!   (both polynomials together) equal to 1;
//! * the leading coefficient of `den` in the term order positive;
//! * zero represented as `0 / 1`.
//!
//! Two equal rational functions therefore have one representation, compare
//! equal with the derived `==`, hash alike and print identically. A polynomial
//! such as `6.32K - 1` is stored as `(158K - 25) / 25` and printed with
//! decimal coefficients.

use std::cmp::Ordering;
use std::collections::HashMap;
use std::fmt;

use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};
use zplane_poly::{FieldCoeff, MaybeSigned, Poly, Q};

use crate::error::SymError;
use crate::gcd::{cofactors, gcd_cofactors};
use crate::mpoly::{MPoly, content_parts};
use crate::symbol::{AtomFn, Symbol};

/// A rational function `num / den` over Q in named symbols, in lowest terms.
///
/// # Examples
/// ```
/// use zplane_sym::RatFn;
/// let k = RatFn::symbol("K");
/// let one = RatFn::one_value();
/// let f = (&k * &k - &one) / (&k - &one);
/// assert_eq!(f, &k + &one);
/// assert_eq!(f.to_string(), "K + 1");
/// ```
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct RatFn {
    pub(crate) num: MPoly,
    pub(crate) den: MPoly,
}

impl Default for RatFn {
    fn default() -> Self {
        RatFn::zero_value()
    }
}

impl RatFn {
    /// Builds from parts already in normal form (crate use only).
    pub(crate) fn from_normalised(num: MPoly, den: MPoly) -> RatFn {
        if num.is_zero() {
            return RatFn { num, den: MPoly::one() };
        }
        RatFn { num, den }
    }

    /// Normalises the scaling and sign of a coprime pair.
    fn from_coprime(num: MPoly, den: MPoly) -> RatFn {
        if num.is_zero() {
            return RatFn { num, den: MPoly::one() };
        }
        let (g, l) = content_parts(num.terms.iter().chain(&den.terms).map(|t| &t.1));
        let neg = den.leading_coeff().is_negative();
        if g.is_one() && l.is_one() && !neg {
            return RatFn { num, den };
        }
        let mut c = crate::int::q_new(l, g);
        if neg {
            c = -c;
        }
        RatFn { num: num.scale(&c), den: den.scale(&c) }
    }

    /// `(ca qa) / (cb qb)` in normal form, from the cofactors of a gcd: with
    /// `ca / cb = r / s` in lowest terms (`s > 0`), `r qa / (s qb)` has
    /// coprime integer coefficients already (`qa`, `qb` have content 1), so
    /// only the sign remains to fix.
    fn from_cofactors(c: crate::gcd::Cofactors) -> RatFn {
        let ratio = crate::int::q_div(&c.ca, &c.cb);
        let (r, s) = (ratio.numer(), ratio.denom());
        let neg = c.qb.leading_coeff().is_negative();
        let r = if neg { -r } else { r.clone() };
        let s = if neg { -s } else { s.clone() };
        let mul = |p: MPoly, k: &BigInt| {
            if k.is_one() { p } else { p.scale(&Q::from_integer(k.clone())) }
        };
        RatFn { num: mul(c.qa, &r), den: mul(c.qb, &s) }
    }

    /// The zero function.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::RatFn;
    /// assert!(RatFn::zero_value().is_zero_value());
    /// assert_eq!(RatFn::zero_value(), RatFn::from(0));
    /// ```
    #[must_use]
    pub fn zero_value() -> RatFn {
        RatFn { num: MPoly::zero(), den: MPoly::one() }
    }

    /// The constant one.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::RatFn;
    /// assert_eq!(RatFn::one_value(), RatFn::from(1));
    /// ```
    #[must_use]
    pub fn one_value() -> RatFn {
        RatFn { num: MPoly::one(), den: MPoly::one() }
    }

    /// A rational constant.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::RatFn;
    /// let c: zplane_poly::Q = "3/2".parse().unwrap();
    /// assert_eq!(RatFn::constant(c.clone()).as_constant(), Some(c));
    /// ```
    #[must_use]
    pub fn constant(c: Q) -> RatFn {
        RatFn::from_poly(MPoly::constant(c))
    }

    /// The symbol `s` as a rational function.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{RatFn, Symbol};
    /// assert_eq!(RatFn::var(Symbol::new("K")), RatFn::symbol("K"));
    /// ```
    #[must_use]
    pub fn var(s: Symbol) -> RatFn {
        RatFn { num: MPoly::var(s), den: MPoly::one() }
    }

    /// The symbol with this name as a rational function.
    ///
    /// # Panics
    /// If `name` is not an identifier (see [`Symbol::new`]).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::RatFn;
    /// assert_eq!(RatFn::symbol("K").to_string(), "K");
    /// ```
    #[must_use]
    pub fn symbol(name: &str) -> RatFn {
        RatFn::var(Symbol::new(name))
    }

    /// A polynomial as a rational function.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{MPoly, RatFn};
    /// let f = RatFn::from_poly(MPoly::symbol("K"));
    /// assert!(f.is_polynomial());
    /// assert_eq!(f, RatFn::symbol("K"));
    /// ```
    #[must_use]
    pub fn from_poly(p: MPoly) -> RatFn {
        RatFn::from_coprime(p, MPoly::one())
    }

    /// `num / den`, cancelled to lowest terms.
    ///
    /// # Errors
    /// [`SymError::DivisionByZero`] when `den` is zero.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{MPoly, RatFn};
    /// let k = MPoly::symbol("K");
    /// let f = RatFn::try_new(&k * &k, k.scale(&zplane_poly::Q::from_integer((-2).into()))).unwrap();
    /// assert_eq!(f.to_string(), "-0.5K");
    /// ```
    pub fn try_new(num: MPoly, den: MPoly) -> Result<RatFn, SymError> {
        if den.is_zero() {
            return Err(SymError::DivisionByZero);
        }
        if num.is_zero() || num.is_constant() || den.is_constant() {
            return Ok(RatFn::from_coprime(num, den));
        }
        // The word-size fast paths (see the `word` and `brown_word`
        // modules) build the normal form directly; the general path below
        // gives the same result.
        let fast = match crate::dense::common_symbol(&num, &den) {
            Some(s) => crate::word::cancel(&num, &den, s),
            None => crate::brown_word::cancel(&num, &den),
        };
        if let Some((n, d)) = fast {
            return Ok(RatFn { num: n, den: d });
        }
        Ok(RatFn::from_cofactors(cofactors(&num, &den)))
    }

    /// The atom `exp(arg)` as a rational function (`exp(0) = 1`).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::RatFn;
    /// assert_eq!(RatFn::exp(RatFn::from(0)), RatFn::from(1));
    /// assert_eq!(RatFn::exp(RatFn::symbol("T")).to_string(), "exp(T)");
    /// ```
    #[must_use]
    pub fn exp(arg: RatFn) -> RatFn {
        RatFn::apply(AtomFn::Exp, arg)
    }

    /// The atom `f(arg)`, with the exact values `exp(0) = cos(0) = 1`,
    /// `sin(0) = 0`, `ln(1) = 0` applied, and the square root of a
    /// non-negative rational in the form `r sqrt(d)` with `d` a square-free
    /// integer (`sqrt(8) = 2 sqrt(2)`, `sqrt(9/4) = 3/2`).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{AtomFn, RatFn};
    /// let f = RatFn::apply(AtomFn::Sqrt, RatFn::from(12));
    /// assert_eq!(f.to_string(), "2 sqrt(3)");
    /// ```
    #[must_use]
    pub fn apply(func: AtomFn, arg: RatFn) -> RatFn {
        match (func, arg.as_constant()) {
            (AtomFn::Sqrt, Some(c)) if !c.is_negative() => crate::real::sqrt_rational(&c),
            (AtomFn::Exp | AtomFn::Cos, Some(c)) if c.is_zero() => RatFn::one_value(),
            (AtomFn::Sin, Some(c)) if c.is_zero() => RatFn::zero_value(),
            (AtomFn::Ln, Some(c)) if c.is_one() => RatFn::zero_value(),
            _ => RatFn::var(Symbol::atom(func, arg)),
        }
    }

    /// The numerator (integer coefficients; see the normal form).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{parse_ratfn, MPoly};
    /// let f = parse_ratfn("(K + 1)/T", &["K", "T"]).unwrap();
    /// assert_eq!(f.num(), &(&MPoly::symbol("K") + &MPoly::one()));
    /// ```
    #[must_use]
    pub fn num(&self) -> &MPoly {
        &self.num
    }

    /// The denominator (integer coefficients, positive leading coefficient).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{parse_ratfn, MPoly};
    /// let f = parse_ratfn("(K + 1)/T", &["K", "T"]).unwrap();
    /// assert_eq!(f.den(), &MPoly::symbol("T"));
    /// ```
    #[must_use]
    pub fn den(&self) -> &MPoly {
        &self.den
    }

    /// Whether this is zero.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::RatFn;
    /// let k = RatFn::symbol("K");
    /// assert!((&k - &k).is_zero_value());
    /// assert!(!k.is_zero_value());
    /// ```
    #[must_use]
    pub fn is_zero_value(&self) -> bool {
        self.num.is_zero()
    }

    /// Whether this is a polynomial (constant denominator).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::parse_ratfn;
    /// assert!(parse_ratfn("K/2 + 1", &["K"]).unwrap().is_polynomial());
    /// assert!(!parse_ratfn("1/K", &["K"]).unwrap().is_polynomial());
    /// ```
    #[must_use]
    pub fn is_polynomial(&self) -> bool {
        self.den.is_constant()
    }

    /// The polynomial, when this is one.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{parse_ratfn, MPoly};
    /// let half = "1/2".parse().unwrap();
    /// assert_eq!(parse_ratfn("K/2", &["K"]).unwrap().as_polynomial(), Some(MPoly::symbol("K").scale(&half)));
    /// assert_eq!(parse_ratfn("1/K", &["K"]).unwrap().as_polynomial(), None);
    /// ```
    #[must_use]
    pub fn as_polynomial(&self) -> Option<MPoly> {
        let d = self.den.as_constant()?;
        Some(self.num.scale(&d.recip()))
    }

    /// The value, when this is a constant.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::RatFn;
    /// assert_eq!(RatFn::from(3).as_constant(), Some("3".parse().unwrap()));
    /// assert_eq!(RatFn::symbol("K").as_constant(), None);
    /// ```
    #[must_use]
    pub fn as_constant(&self) -> Option<Q> {
        let n = self.num.as_constant()?;
        let d = self.den.as_constant()?;
        Some(n / d)
    }

    /// The symbols that occur directly (atoms count as symbols), in
    /// canonical order.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{parse_ratfn, Symbol};
    /// let f = parse_ratfn("K/T", &["K", "T"]).unwrap();
    /// assert_eq!(f.symbols(), vec![Symbol::new("K"), Symbol::new("T")]);
    /// ```
    #[must_use]
    pub fn symbols(&self) -> Vec<Symbol> {
        let mut v = self.num.symbols();
        v.extend(self.den.symbols());
        v.sort();
        v.dedup();
        v
    }

    /// The plain symbols this depends on, looking inside atoms (`exp(-T a)`
    /// depends on `T` and `a`), in canonical order.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{RatFn, Symbol};
    /// let f = &RatFn::symbol("K") * &RatFn::exp(-(&RatFn::symbol("a") * &RatFn::symbol("T")));
    /// let names: Vec<&str> = f.free_symbols().into_iter().map(Symbol::name).collect();
    /// assert_eq!(names, ["K", "T", "a"]);
    /// ```
    #[must_use]
    pub fn free_symbols(&self) -> Vec<Symbol> {
        let mut out = Vec::new();
        for s in self.symbols() {
            match s.atom_def() {
                Some(a) => out.extend(a.arg.free_symbols()),
                None => out.push(s),
            }
        }
        out.sort();
        out.dedup();
        out
    }

    /// Whether `s` occurs, directly or inside an atom.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{RatFn, Symbol};
    /// let e = RatFn::exp(RatFn::symbol("T"));
    /// assert!(e.depends_on(Symbol::new("T")) && !e.depends_on(Symbol::new("K")));
    /// ```
    #[must_use]
    pub fn depends_on(&self, s: Symbol) -> bool {
        self.symbols().iter().any(|&t| t == s || t.atom_def().is_some_and(|a| a.arg.depends_on(s)))
    }

    /// Numerator and denominator as dense polynomials in `s` (ascending), when
    /// no other symbol occurs (constants included).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{parse_ratfn, Symbol};
    /// let f = parse_ratfn("1/(K + 1)", &["K"]).unwrap();
    /// let (n, d) = f.to_univariate_in(Symbol::new("K")).unwrap();
    /// assert_eq!((n.to_string(), d.to_string()), ("1".to_string(), "z + 1".to_string()));
    /// ```
    #[must_use]
    pub fn to_univariate_in(&self, s: Symbol) -> Option<(Poly<Q>, Poly<Q>)> {
        Some((self.num.to_univariate(s)?, self.den.to_univariate(s)?))
    }

    /// The symbol, numerator and denominator of a function of exactly one
    /// symbol; `None` for constants and for several symbols.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::parse_ratfn;
    /// let f = parse_ratfn("2.736 - 6.32K", &["K"]).unwrap();
    /// let (s, n, d) = f.as_univariate().unwrap();
    /// assert_eq!(s.name(), "K");
    /// assert_eq!(n.to_string(), "-790z + 342"); // (342 - 790K)/125
    /// assert_eq!(d.to_string(), "125");
    /// ```
    #[must_use]
    pub fn as_univariate(&self) -> Option<(Symbol, Poly<Q>, Poly<Q>)> {
        let syms = self.symbols();
        let [s] = syms.as_slice() else {
            return None;
        };
        let (n, d) = self.to_univariate_in(*s)?;
        Some((*s, n, d))
    }

    /// The sum or difference (Henrici's method keeps the gcds small).
    pub(crate) fn add_ref(&self, b: &RatFn, sub: bool) -> RatFn {
        if b.num.is_zero() {
            return self.clone();
        }
        if self.num.is_zero() {
            return if sub { -b } else { b.clone() };
        }
        let comb = |x: &MPoly, y: &MPoly| if sub { x - y } else { x + y };
        if let (Some(d1), Some(d2)) = (self.den.as_constant(), b.den.as_constant()) {
            // Polynomials: (n1/d1) ± (n2/d2) = (n1 d2 ± n2 d1)/(d1 d2).
            let num = comb(&self.num.scale(&d2), &b.num.scale(&d1));
            return RatFn::from_coprime(num, MPoly::constant(d1 * d2));
        }
        if self.den == b.den {
            let num = comb(&self.num, &b.num);
            return RatFn::try_new(num, self.den.clone()).unwrap_or_default();
        }
        let (g, d1, d2) = gcd_cofactors(&self.den, &b.den);
        if g.is_one() {
            let num = comb(&(&self.num * &b.den), &(&b.num * &self.den));
            return RatFn::from_coprime(num, &self.den * &b.den);
        }
        let num = comb(&(&self.num * &d2), &(&b.num * &d1));
        if num.is_zero() {
            return RatFn::zero_value();
        }
        let (_, num, g2) = gcd_cofactors(&num, &g);
        RatFn::from_coprime(num, &(&d1 * &d2) * &g2)
    }

    /// The product, cancelling cross gcds first.
    pub(crate) fn mul_ref(&self, b: &RatFn) -> RatFn {
        if self.num.is_zero() || b.num.is_zero() {
            return RatFn::zero_value();
        }
        let (_, n1, d2) = gcd_cofactors(&self.num, &b.den);
        let (_, n2, d1) = gcd_cofactors(&b.num, &self.den);
        RatFn::from_coprime(&n1 * &n2, &d1 * &d2)
    }

    /// The quotient `self / b`.
    ///
    /// # Errors
    /// [`SymError::DivisionByZero`] when `b` is zero.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::RatFn;
    /// let k = RatFn::symbol("K");
    /// assert_eq!(k.checked_div(&k).unwrap(), RatFn::from(1));
    /// assert!(k.checked_div(&RatFn::zero_value()).is_err());
    /// ```
    pub fn checked_div(&self, b: &RatFn) -> Result<RatFn, SymError> {
        Ok(self.mul_ref(&b.checked_inv()?))
    }

    /// The reciprocal.
    ///
    /// # Errors
    /// [`SymError::DivisionByZero`] for zero.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{parse_ratfn, RatFn};
    /// assert_eq!(RatFn::symbol("K").checked_inv().unwrap(), parse_ratfn("1/K", &["K"]).unwrap());
    /// assert!(RatFn::zero_value().checked_inv().is_err());
    /// ```
    pub fn checked_inv(&self) -> Result<RatFn, SymError> {
        if self.num.is_zero() {
            return Err(SymError::DivisionByZero);
        }
        // Swapping keeps the pair coprime with integer coefficients; only the
        // sign may need fixing.
        Ok(RatFn::from_coprime(self.den.clone(), self.num.clone()))
    }

    /// An integer power; negative powers invert.
    ///
    /// # Errors
    /// [`SymError::DivisionByZero`] for a negative power of zero.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{parse_ratfn, RatFn};
    /// assert_eq!(RatFn::symbol("K").checked_pow(-2).unwrap(), parse_ratfn("1/K^2", &["K"]).unwrap());
    /// assert!(RatFn::zero_value().checked_pow(-1).is_err());
    /// ```
    pub fn checked_pow(&self, n: i32) -> Result<RatFn, SymError> {
        let k = n.unsigned_abs();
        // Powers of a coprime pair are coprime.
        let p = RatFn::from_coprime(self.num.pow(k), self.den.pow(k));
        if n < 0 { p.checked_inv() } else { Ok(p) }
    }

    /// A non-negative integer power.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{parse_ratfn, RatFn};
    /// let f = &RatFn::symbol("K") + &RatFn::from(1);
    /// assert_eq!(f.pow(2), parse_ratfn("K^2 + 2K + 1", &["K"]).unwrap());
    /// ```
    #[must_use]
    pub fn pow(&self, n: u32) -> RatFn {
        RatFn::from_coprime(self.num.pow(n), self.den.pow(n))
    }

    /// The derivative with respect to `s`, through atoms by the chain rule:
    /// `d/dT exp(-a T) = -a exp(-a T)`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{RatFn, Symbol};
    /// let (a, t) = (RatFn::symbol("a"), RatFn::symbol("T"));
    /// let e = RatFn::exp(-(&a * &t));
    /// assert_eq!(e.derivative(Symbol::new("T")), -(&a * &e));
    /// ```
    #[must_use]
    pub fn derivative(&self, s: Symbol) -> RatFn {
        let dn = total_derivative(&self.num, s);
        if self.den.is_constant() {
            return dn.mul_ref(&RatFn::from_coprime(MPoly::one(), self.den.clone()));
        }
        let dd = total_derivative(&self.den, s);
        let n = RatFn::from_poly(self.num.clone());
        let d = RatFn::from_poly(self.den.clone());
        // (N/D)' = (N' D - N D') / D^2
        let top = &(&dn * &d) - &(&n * &dd);
        top.mul_ref(&RatFn::from_coprime(MPoly::one(), self.den.pow(2)))
    }

    /// Replaces every symbol `v` for which `by(v)` is `Some` (inside atoms
    /// too), and simplifies.
    ///
    /// # Errors
    /// [`SymError::DivisionByZero`] when the denominator becomes zero.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{parse_ratfn, RatFn};
    /// let f = parse_ratfn("K + T", &["K", "T"]).unwrap();
    /// let g = f.subst_with(&|s| (s.name() == "K").then(|| RatFn::from(2))).unwrap();
    /// assert_eq!(g, parse_ratfn("T + 2", &["T"]).unwrap());
    /// ```
    pub fn subst_with(&self, by: &dyn Fn(Symbol) -> Option<RatFn>) -> Result<RatFn, SymError> {
        let mut value = |v: Symbol| -> Result<RatFn, SymError> {
            if let Some(r) = by(v) {
                return Ok(r);
            }
            match v.atom_def() {
                Some(a) => Ok(RatFn::apply(a.func, a.arg.subst_with(by)?)),
                None => Ok(RatFn::var(v)),
            }
        };
        let from_q = |q: &Q| RatFn::constant(q.clone());
        let n = self.num.eval_with(&mut value, &from_q)?;
        let d = self.den.eval_with(&mut value, &from_q)?;
        n.checked_div(&d)
    }

    /// Substitutes `by` for the symbol `s`.
    ///
    /// # Errors
    /// [`SymError::DivisionByZero`] when the denominator becomes zero.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{parse_ratfn, Symbol};
    /// let f = parse_ratfn("K/(K - 1)", &["K", "T"]).unwrap();
    /// let g = f.subst(Symbol::new("K"), &parse_ratfn("2T", &["T"]).unwrap()).unwrap();
    /// assert_eq!(g.to_string(), "T / (T - 0.5)");
    /// assert!(f.subst(Symbol::new("K"), &1.into()).is_err());
    /// ```
    pub fn subst(&self, s: Symbol, by: &RatFn) -> Result<RatFn, SymError> {
        if !self.depends_on(s) {
            return Ok(self.clone());
        }
        let (mut num, mut den) = (self.num.clone(), self.den.clone());
        // Atoms whose argument involves `s` become new atoms (or values) first.
        for v in self.symbols() {
            if let Some(a) = v.atom_def() {
                if a.arg.depends_on(s) {
                    let new = RatFn::apply(a.func, a.arg.subst(s, by)?);
                    (num, den) = subst_pair(&num, &den, v, &new)?;
                }
            }
        }
        let (num, den) = subst_pair(&num, &den, s, by)?;
        RatFn::try_new(num, den)
    }

    /// Substitutes the rational `q` for `s`.
    ///
    /// # Errors
    /// [`SymError::DivisionByZero`] when the denominator vanishes there.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{parse_ratfn, RatFn, Symbol};
    /// let f = parse_ratfn("1/(K - 1)", &["K"]).unwrap();
    /// let k = Symbol::new("K");
    /// assert_eq!(f.subst_q(k, &"3".parse().unwrap()).unwrap(), RatFn::constant("1/2".parse().unwrap()));
    /// assert!(f.subst_q(k, &"1".parse().unwrap()).is_err());
    /// ```
    pub fn subst_q(&self, s: Symbol, q: &Q) -> Result<RatFn, SymError> {
        self.subst(s, &RatFn::constant(q.clone()))
    }

    /// The exact value at rational values of the symbols. An atom takes the
    /// value given for it, or an exact special value (`exp(0) = 1`).
    ///
    /// # Errors
    /// [`SymError::MissingValue`] for a symbol without a value,
    /// [`SymError::AtomArgumentUnknown`] for an atom whose argument needs one,
    /// [`SymError::NotRational`] for an atom with a transcendental value and
    /// [`SymError::PoleAtPoint`] where the denominator vanishes.
    ///
    /// # Examples
    /// ```
    /// use std::collections::HashMap;
    /// use zplane_sym::{parse_ratfn, Symbol};
    /// let f = parse_ratfn("K/(K + 1)", &["K"]).unwrap();
    /// let at = HashMap::from([(Symbol::new("K"), "1".parse().unwrap())]);
    /// assert_eq!(f.eval_q(&at).unwrap(), "1/2".parse().unwrap());
    /// assert!(f.eval_q(&HashMap::new()).is_err());
    /// ```
    pub fn eval_q(&self, values: &HashMap<Symbol, Q>) -> Result<Q, SymError> {
        let mut value = |v: Symbol| atom_or_value_q(v, values);
        let n = self.num.eval_with(&mut value, &|q| q.clone())?;
        let d = self.den.eval_with(&mut value, &|q| q.clone())?;
        if d.is_zero() {
            return Err(SymError::PoleAtPoint { expr: self.to_string() });
        }
        Ok(n / d)
    }

    /// The value in `f64` at given values of the symbols; atoms are computed
    /// from their arguments unless a value is given for the atom itself.
    ///
    /// # Errors
    /// [`SymError::MissingValue`], [`SymError::AtomArgumentUnknown`] as for
    /// [`eval_q`](Self::eval_q). A vanishing denominator gives an infinite or
    /// NaN value, not an error (floating point decides it).
    ///
    /// # Examples
    /// ```
    /// use std::collections::HashMap;
    /// use zplane_sym::{RatFn, Symbol, SymError};
    /// let (a, t) = (RatFn::symbol("a"), RatFn::symbol("T"));
    /// let e = RatFn::exp(-(&a * &t));
    /// let mut v = HashMap::from([(Symbol::new("a"), 1.0)]);
    /// assert!(matches!(e.eval_f64(&v), Err(SymError::AtomArgumentUnknown { .. })));
    /// v.insert(Symbol::new("T"), 0.5);
    /// assert!((e.eval_f64(&v).unwrap() - (-0.5f64).exp()).abs() < 1e-15);
    /// ```
    pub fn eval_f64(&self, values: &HashMap<Symbol, f64>) -> Result<f64, SymError> {
        let mut value = |v: Symbol| atom_or_value_f64(v, values);
        let to_f = |q: &Q| zplane_poly::coeff::q_to_f64(q);
        let n = self.num.eval_with(&mut value, &to_f)?;
        let d = self.den.eval_with(&mut value, &to_f)?;
        Ok(n / d)
    }

    /// Whether the plain form begins with a minus sign.
    pub(crate) fn leading_negative(&self) -> bool {
        self.num.leading_coeff().is_negative()
    }
}

/// `num(by)/den(by)` as a pair of polynomials, by homogenising: with
/// `by = p/q`, `f(p/q) = (Σ f_k p^k q^(n-k)) / q^n`, so only one gcd is needed
/// at the end instead of one per operation.
fn subst_pair(num: &MPoly, den: &MPoly, s: Symbol, by: &RatFn) -> Result<(MPoly, MPoly), SymError> {
    let (p, q) = (&by.num, &by.den);
    let homog = |f: &MPoly| -> (MPoly, u32) {
        let cs = f.coeffs_in(s);
        let n = cs.len().saturating_sub(1);
        let mut pp = vec![MPoly::one()];
        let mut qq = vec![MPoly::one()];
        for k in 1..=n {
            pp.push(&pp[k - 1] * p);
            qq.push(&qq[k - 1] * q);
        }
        let mut acc = MPoly::zero();
        for (k, c) in cs.iter().enumerate() {
            if !c.is_zero() {
                acc += &(c * &pp[k]) * &qq[n - k];
            }
        }
        (acc, n as u32)
    };
    let (nh, n) = homog(num);
    let (dh, m) = homog(den);
    if dh.is_zero() {
        return Err(SymError::DivisionByZero);
    }
    // num(by)/den(by) = (nh / q^n) / (dh / q^m)
    Ok(if m >= n { (&nh * &q.pow(m - n), dh) } else { (nh, &dh * &q.pow(n - m)) })
}

fn atom_or_value_q(v: Symbol, values: &HashMap<Symbol, Q>) -> Result<Q, SymError> {
    if let Some(x) = values.get(&v) {
        return Ok(x.clone());
    }
    let Some(a) = v.atom_def() else {
        return Err(SymError::MissingValue { name: v.to_string() });
    };
    let arg = a.arg.eval_q(values).map_err(|e| match e {
        SymError::MissingValue { name } => {
            SymError::AtomArgumentUnknown { atom: v.to_string(), missing: name }
        }
        e => e,
    })?;
    match a.func {
        AtomFn::Exp | AtomFn::Cos if arg.is_zero() => Ok(Q::one()),
        AtomFn::Sin if arg.is_zero() => Ok(Q::zero()),
        AtomFn::Ln if arg.is_one() => Ok(Q::zero()),
        AtomFn::Sqrt if !arg.is_negative() => {
            match crate::real::sqrt_rational(&arg).as_constant() {
                Some(r) => Ok(r),
                None => Err(SymError::NotRational { atom: v.to_string() }),
            }
        }
        _ => Err(SymError::NotRational { atom: v.to_string() }),
    }
}

fn atom_or_value_f64(v: Symbol, values: &HashMap<Symbol, f64>) -> Result<f64, SymError> {
    if let Some(x) = values.get(&v) {
        return Ok(*x);
    }
    let Some(a) = v.atom_def() else {
        return Err(SymError::MissingValue { name: v.to_string() });
    };
    let arg = a.arg.eval_f64(values).map_err(|e| match e {
        SymError::MissingValue { name } => {
            SymError::AtomArgumentUnknown { atom: v.to_string(), missing: name }
        }
        e => e,
    })?;
    Ok(a.func.apply_f64(arg))
}

/// `dv/ds` for a symbol `v`: 1 for `s`, the chain rule for atoms, else 0.
fn symbol_derivative(v: Symbol, s: Symbol) -> RatFn {
    if v == s {
        return RatFn::one_value();
    }
    let Some(a) = v.atom_def() else {
        return RatFn::zero_value();
    };
    let du = a.arg.derivative(s);
    if du.is_zero_value() {
        return du;
    }
    let outer = match a.func {
        AtomFn::Exp => RatFn::var(v),
        AtomFn::Sin => RatFn::apply(AtomFn::Cos, a.arg.clone()),
        AtomFn::Cos => -RatFn::apply(AtomFn::Sin, a.arg.clone()),
        AtomFn::Ln => match a.arg.checked_inv() {
            Ok(r) => r,
            Err(_) => return RatFn::zero_value(),
        },
        // d sqrt(u) = du / (2 sqrt(u)).
        AtomFn::Sqrt => match (RatFn::var(v) * RatFn::from(2)).checked_inv() {
            Ok(r) => r,
            Err(_) => return RatFn::zero_value(),
        },
    };
    outer.mul_ref(&du)
}

/// `dp/ds = Σ_v ∂p/∂v · dv/ds` over the symbols `v` of `p`.
fn total_derivative(p: &MPoly, s: Symbol) -> RatFn {
    let mut acc = RatFn::zero_value();
    for v in p.symbols() {
        let dv = symbol_derivative(v, s);
        if dv.is_zero_value() {
            continue;
        }
        acc = acc.add_ref(&RatFn::from_poly(p.partial(v)).mul_ref(&dv), false);
    }
    acc
}

impl From<i64> for RatFn {
    fn from(n: i64) -> Self {
        RatFn::constant(Q::from_integer(BigInt::from(n)))
    }
}

impl From<Q> for RatFn {
    fn from(q: Q) -> Self {
        RatFn::constant(q)
    }
}

impl From<Symbol> for RatFn {
    fn from(s: Symbol) -> Self {
        RatFn::var(s)
    }
}

impl From<MPoly> for RatFn {
    fn from(p: MPoly) -> Self {
        RatFn::from_poly(p)
    }
}

impl zplane_poly::Coeff for RatFn {
    const EXACT: bool = true;
    fn zero() -> Self {
        RatFn::zero_value()
    }
    fn one() -> Self {
        RatFn::one_value()
    }
    fn is_zero(&self) -> bool {
        self.num.is_zero()
    }
    fn is_one(&self) -> bool {
        self.num.is_one() && self.den.is_one()
    }
    fn from_i64(n: i64) -> Self {
        RatFn::from(n)
    }
    fn from_q(q: &Q) -> Self {
        RatFn::constant(q.clone())
    }
    fn fmt_plain(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        crate::fmt::fmt_ratfn(self, f, false)
    }
    fn fmt_latex(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        crate::fmt::fmt_ratfn(self, f, true)
    }
    /// Whether the numerator's leading term in the canonical order is
    /// negative: `-K` and `-6.32K + 2.736`, although the latter prints
    /// `2.736 - 6.32K` (a positive term leads the printed form). A sign
    /// of the value's normal form, not of its printed text.
    fn is_negative_display(&self) -> bool {
        self.leading_negative()
    }
    /// Whether the value is more than one product of a number and symbols
    /// (a sum or a fraction, `K - 1.4`, `K / (K + 1)`, or a product ending
    /// in a longer name, which would run into a following variable). The
    /// printers render from [`to_expr`](zplane_poly::Coeff::to_expr), which parenthesises
    /// by precedence; this answers callers that place the value themselves.
    fn needs_parens(&self) -> bool {
        !self.is_constant_value() && !crate::fmt::is_plain_product(self)
    }
    /// The tree of the printed form: a polynomial in the parameters, or a
    /// fraction (`K_T T^2 / (2 J_m)`), atoms as calls (`exp(-a T)`).
    fn to_expr(&self) -> zplane_poly::expr::Expr {
        crate::fmt::ratfn_expr(self)
    }
    /// The atom `name(x)` ([`RatFn::apply`]): `exp(-1)` and `exp(-a T)`
    /// stay exact.
    fn apply_function(name: &str, x: &Self) -> Option<Self> {
        let func = match name {
            "exp" => AtomFn::Exp,
            "sin" => AtomFn::Sin,
            "cos" => AtomFn::Cos,
            "ln" => AtomFn::Ln,
            "sqrt" => AtomFn::Sqrt,
            _ => return None,
        };
        Some(RatFn::apply(func, x.clone()))
    }
}

impl RatFn {
    /// Whether this is a constant.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::RatFn;
    /// assert!(RatFn::from(2).is_constant_value());
    /// assert!(!RatFn::symbol("K").is_constant_value());
    /// ```
    #[must_use]
    pub fn is_constant_value(&self) -> bool {
        self.num.is_constant() && self.den.is_constant()
    }
}

/// Division by zero has no value; `inv` of zero panics like `/` (see
/// [`RatFn::checked_inv`]).
impl FieldCoeff for RatFn {
    fn inv(&self) -> Self {
        match self.checked_inv() {
            Ok(r) => r,
            Err(_) => panic!("inverse of the zero rational function; use RatFn::checked_inv"),
        }
    }
}

impl MaybeSigned for RatFn {
    /// The sign of a constant; `None` for anything that depends on a symbol.
    fn sign(&self) -> Option<Ordering> {
        let c = self.as_constant()?;
        Some(c.cmp(&Q::zero()))
    }
}

impl fmt::Display for RatFn {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        crate::fmt::fmt_ratfn(self, f, false)
    }
}

impl fmt::Debug for RatFn {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "RatFn({self})")
    }
}

impl RatFn {
    /// The LaTeX form (`\frac{K_{T} T^{2}}{2 J_{m}}`).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::parse_ratfn;
    /// assert_eq!(parse_ratfn("1/K_T", &["K_T"]).unwrap().to_latex(), "\\frac{1}{K_{T}}");
    /// ```
    #[must_use]
    pub fn to_latex(&self) -> String {
        struct L<'a>(&'a RatFn);
        impl fmt::Display for L<'_> {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                crate::fmt::fmt_ratfn(self.0, f, true)
            }
        }
        L(self).to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mpoly::Monomial;
    use proptest::prelude::*;

    /// A polynomial in `K` alone (`uni`) or in `K, T, a`: up to `terms`
    /// terms, exponents up to 3, rational coefficients, some of them large
    /// enough (2^40) to push products past the word paths.
    fn mpoly(terms: usize, uni: bool) -> impl Strategy<Value = MPoly> {
        let term = ((-40i64..=40), (1i64..=6), (0u32..=3), (0u32..=3), (0u32..=2), any::<bool>());
        prop::collection::vec(term, 1..=terms).prop_map(move |ts| {
            MPoly::from_terms(ts.into_iter().map(|(n, d, e1, e2, e3, big)| {
                let mut m = Monomial::power(Symbol::new("K"), e1);
                if !uni {
                    m = m
                        .mul(&Monomial::power(Symbol::new("T"), e2))
                        .mul(&Monomial::power(Symbol::new("a"), e3));
                }
                let n = if big && n % 7 == 0 { BigInt::from(n) << 40 } else { BigInt::from(n) };
                (m, Q::new(n, BigInt::from(d)))
            }))
        })
    }

    /// Cancellation by the reference algorithm: the primitive remainder
    /// sequence, exact division and the scaling of `from_coprime`.
    fn reference(num: &MPoly, den: &MPoly) -> RatFn {
        let g = crate::gcd::gcd_prs(num, den);
        RatFn::from_coprime(num.div_exact(&g).unwrap(), den.div_exact(&g).unwrap())
    }

    fn check(n: &MPoly, d: &MPoly, c: &MPoly) -> Result<(), TestCaseError> {
        let (num, den) = (n * c, d * c);
        prop_assume!(!den.is_zero());
        prop_assert_eq!(RatFn::try_new(num.clone(), den.clone()).unwrap(), reference(&num, &den));
        Ok(())
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 40, ..ProptestConfig::default() })]

        // The word-size fast paths give the normal form of the reference.
        #[test]
        fn fast_cancellation_matches_reference_univariate(
            n in mpoly(5, true), d in mpoly(5, true), c in mpoly(4, true),
        ) {
            check(&n, &d, &c)?;
        }

        #[test]
        fn fast_cancellation_matches_reference_multivariate(
            n in mpoly(4, false), d in mpoly(4, false), c in mpoly(3, false),
        ) {
            check(&n, &d, &c)?;
        }
    }
}
