//! Known constants as certified real numbers: interval enclosures of
//! `exp`, `sin`, `cos`, `ln` and `sqrt` of rationals, and of rational
//! expressions in them, at any precision.
//!
//! A *constant* is a [`RatFn`] with no free symbol: its symbols are atoms
//! whose arguments are constants (`exp(-1)`, `sin(1/2)`, `exp(-0.1)`,
//! `sqrt(2)`, `exp(exp(-1))`). [`enclose`] evaluates one in interval
//! arithmetic with rational (dyadic) ends, so the true value always lies in
//! the interval returned; [`sign`] refines until the interval excludes zero,
//! and [`to_f64`] until both ends round to the same double, so the `f64` is
//! the correctly rounded value.
//!
//! # Method and accuracy
//! * `exp(q)`: `q = r 2^k` with `|r| <= 1/2`, the Taylor series of `exp(r)`
//!   with its tail bounded by its last term (the ratio of terms is at most
//!   `1/4` there), then `k` squarings, all with outward rounding at the
//!   working precision plus `k + 16` bits. Relative error below `2^-prec`.
//! * `sin(q)`, `cos(q)`: the same halving, both Taylor series, and `k`
//!   double-angle steps (`sin 2x = 2 sin x cos x`, `cos 2x = 1 - 2 sin^2 x`),
//!   clamped to `[-1, 1]`. Absolute error below `2^-prec`.
//! * `ln(q)`, `q > 0`: `q = 2^m r` with `r` in `[2/3, 4/3]`,
//!   `ln r = 2 atanh((r - 1)/(r + 1))` and `ln 2 = 2 atanh(1/3)`, series with
//!   geometric tail bounds.
//! * `sqrt(q)`: integer square roots of `q 4^m`, rounded down and up.
//! * An interval argument (a nested constant) is mapped by monotonicity
//!   (`exp`, `ln`, `sqrt`) or by the Lipschitz bound 1 (`sin`, `cos`).
//!
//! Arguments of `exp`, `sin` and `cos` are limited to `|x| <= 10^4`
//! ([`MAX_ARGUMENT`]): `exp(10^4)` has 14,427 bits before the point.
//!
//! # Deciding signs
//! Refinement decides the sign of every non-zero constant, but cannot prove a
//! value zero: a zero is recognised exactly, by the normal form, before any
//! interval is computed. That is sound where the normal form has no hidden
//! relations between the atoms. By the Lindemann–Weierstrass theorem `exp(q)`
//! of a non-zero rational `q` is transcendental, and so are `sin(q)` and
//! `cos(q)`; exponentials of rationals are written as powers of one
//! generator (`exp(-2) = exp(-1)^2`, see [`canonical_constants`]), square
//! roots as `r sqrt(d)` with `d` square-free and `sqrt(d)^2 = d` reduced, so
//! a non-zero polynomial expression in one such atom (or in an exponential
//! generator, one sine or cosine and square roots of pairwise coprime
//! integers, which are algebraically independent) is a non-zero number, and
//! its sign is always decided. For other combinations (`sin(1)` with
//! `cos(1)`, two logarithms) [`sign`] refines to [`MAX_BITS`] bits and then
//! says it could not decide, rather than guess.

use std::cmp::Ordering;
use std::collections::HashMap;

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};
use zplane_poly::Q;

use crate::error::SymError;
use crate::mpoly::{MPoly, Monomial};
use crate::ratfn::RatFn;
use crate::symbol::{AtomFn, Symbol};

/// Largest magnitude of an argument of `exp`, `sin` and `cos` that is
/// evaluated (`exp(10000)` is about `10^4343`).
///
/// # Examples
/// ```
/// use zplane_sym::real::MAX_ARGUMENT;
/// assert_eq!(MAX_ARGUMENT, 10_000);
/// ```
pub const MAX_ARGUMENT: i64 = 10_000;

/// The most bits of precision [`sign`] and [`to_f64`] refine to.
///
/// # Examples
/// ```
/// use zplane_sym::real::MAX_BITS;
/// assert_eq!(MAX_BITS, 16_384);
/// ```
pub const MAX_BITS: u32 = 1 << 14;

/// A closed interval `[lo, hi]` with rational ends that encloses a real
/// number.
///
/// # Examples
/// ```
/// use zplane_sym::{parse_ratfn, real::enclose};
/// let e = parse_ratfn("exp(-1)", &[]).unwrap();
/// let i = enclose(&e, 64).unwrap().unwrap();
/// // e^-1 = 0.36787944117144232159552377016146...
/// assert!(i.lo < i.hi);
/// assert!(zplane_poly::coeff::q_to_f64(&i.lo) <= 0.36787944117144233);
/// assert!(zplane_poly::coeff::q_to_f64(&i.hi) >= 0.36787944117144233);
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RealInterval {
    /// The lower end.
    pub lo: Q,
    /// The upper end.
    pub hi: Q,
}

fn q(n: i64) -> Q {
    Q::from_integer(BigInt::from(n))
}

fn pow2(k: i64) -> Q {
    if k >= 0 {
        Q::from_integer(BigInt::one() << k as usize)
    } else {
        Q::new(BigInt::one(), BigInt::one() << (-k) as usize)
    }
}

/// `floor(log2 |x|)` within one, for `x != 0`.
fn log2_approx(x: &Q) -> i64 {
    x.numer().bits() as i64 - x.denom().bits() as i64
}

/// `x` rounded down (`up = false`) or up to `prec` significant bits.
fn round(x: &Q, prec: u32, up: bool) -> Q {
    if x.is_zero() {
        return x.clone();
    }
    let d = x.denom();
    let dyadic = (d & (d - BigInt::one())).is_zero();
    if dyadic && x.numer().bits() <= u64::from(prec) {
        return x.clone();
    }
    let s = i64::from(prec) - log2_approx(x);
    let scaled = x * pow2(s);
    let m = if up { scaled.ceil() } else { scaled.floor() };
    m * pow2(-s)
}

impl RealInterval {
    /// The one-point interval `[x, x]`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::real::RealInterval;
    /// let x: zplane_poly::Q = "1/3".parse().unwrap();
    /// let i = RealInterval::point(x.clone());
    /// assert_eq!((i.mid(), i.width()), (x, "0".parse().unwrap()));
    /// ```
    #[must_use]
    pub fn point(x: Q) -> RealInterval {
        RealInterval { lo: x.clone(), hi: x }
    }

    /// Rounds the ends outward to `prec` significant bits.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::real::RealInterval;
    /// let x: zplane_poly::Q = "1/3".parse().unwrap();
    /// let i = RealInterval::point(x.clone()).rounded(8);
    /// assert!(i.lo < x && x < i.hi);
    /// ```
    #[must_use]
    pub fn rounded(&self, prec: u32) -> RealInterval {
        RealInterval { lo: round(&self.lo, prec, false), hi: round(&self.hi, prec, true) }
    }

    /// The sign of every point, when the interval does not contain zero (or
    /// is the point zero).
    ///
    /// # Examples
    /// ```
    /// use std::cmp::Ordering;
    /// use zplane_sym::real::RealInterval;
    /// let iv = |lo: &str, hi: &str| RealInterval { lo: lo.parse().unwrap(), hi: hi.parse().unwrap() };
    /// assert_eq!(iv("1", "2").sign(), Some(Ordering::Greater));
    /// assert_eq!(iv("-1", "1").sign(), None);
    /// ```
    #[must_use]
    pub fn sign(&self) -> Option<Ordering> {
        if self.lo.is_positive() {
            Some(Ordering::Greater)
        } else if self.hi.is_negative() {
            Some(Ordering::Less)
        } else if self.lo.is_zero() && self.hi.is_zero() {
            Some(Ordering::Equal)
        } else {
            None
        }
    }

    /// Whether zero lies in the interval.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::real::RealInterval;
    /// let iv = |lo: &str, hi: &str| RealInterval { lo: lo.parse().unwrap(), hi: hi.parse().unwrap() };
    /// assert!(iv("-1", "0").contains_zero() && !iv("1", "2").contains_zero());
    /// ```
    #[must_use]
    pub fn contains_zero(&self) -> bool {
        !self.lo.is_positive() && !self.hi.is_negative()
    }

    /// The midpoint.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::real::RealInterval;
    /// let i = RealInterval { lo: "0".parse().unwrap(), hi: "1".parse().unwrap() };
    /// assert_eq!(i.mid(), "1/2".parse().unwrap());
    /// ```
    #[must_use]
    pub fn mid(&self) -> Q {
        (&self.lo + &self.hi) / q(2)
    }

    /// The width `hi - lo`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::real::RealInterval;
    /// let i = RealInterval { lo: "1/4".parse().unwrap(), hi: "1".parse().unwrap() };
    /// assert_eq!(i.width(), "3/4".parse().unwrap());
    /// ```
    #[must_use]
    pub fn width(&self) -> Q {
        &self.hi - &self.lo
    }

    fn abs_max(&self) -> Q {
        self.lo.abs().max(self.hi.abs())
    }

    fn widen(&self, r: &Q) -> RealInterval {
        RealInterval { lo: &self.lo - r, hi: &self.hi + r }
    }

    fn clamp_unit(self) -> RealInterval {
        RealInterval { lo: self.lo.max(q(-1)), hi: self.hi.min(q(1)) }
    }

    /// The reciprocal, when zero is not in the interval.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::real::RealInterval;
    /// let iv = |lo: &str, hi: &str| RealInterval { lo: lo.parse().unwrap(), hi: hi.parse().unwrap() };
    /// assert_eq!(iv("2", "4").recip(), Some(iv("1/4", "1/2")));
    /// assert_eq!(iv("-1", "1").recip(), None);
    /// ```
    #[must_use]
    pub fn recip(&self) -> Option<RealInterval> {
        if self.contains_zero() {
            return None;
        }
        Some(RealInterval { lo: self.hi.recip(), hi: self.lo.recip() })
    }

    /// The square (tighter than the product with itself).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::real::RealInterval;
    /// let iv = |lo: &str, hi: &str| RealInterval { lo: lo.parse().unwrap(), hi: hi.parse().unwrap() };
    /// assert_eq!(iv("-1", "2").square(), iv("0", "4"));
    /// assert_eq!(iv("-3", "-2").square(), iv("4", "9"));
    /// ```
    #[must_use]
    pub fn square(&self) -> RealInterval {
        let (a, b) = (&self.lo * &self.lo, &self.hi * &self.hi);
        if self.contains_zero() {
            RealInterval { lo: Q::zero(), hi: a.max(b) }
        } else {
            RealInterval { lo: a.clone().min(b.clone()), hi: a.max(b) }
        }
    }
}

impl std::ops::Add for RealInterval {
    type Output = RealInterval;
    fn add(self, o: RealInterval) -> RealInterval {
        RealInterval { lo: self.lo + o.lo, hi: self.hi + o.hi }
    }
}

impl std::ops::Sub for RealInterval {
    type Output = RealInterval;
    fn sub(self, o: RealInterval) -> RealInterval {
        RealInterval { lo: self.lo - o.hi, hi: self.hi - o.lo }
    }
}

impl std::ops::Neg for RealInterval {
    type Output = RealInterval;
    fn neg(self) -> RealInterval {
        RealInterval { lo: -self.hi, hi: -self.lo }
    }
}

impl std::ops::Mul for RealInterval {
    type Output = RealInterval;
    fn mul(self, o: RealInterval) -> RealInterval {
        if self.lo == self.hi {
            let c = self.lo;
            return if c.is_negative() {
                RealInterval { lo: &o.hi * &c, hi: &o.lo * &c }
            } else {
                RealInterval { lo: &o.lo * &c, hi: &o.hi * &c }
            };
        }
        if o.lo == o.hi {
            return o * self;
        }
        let p = [&self.lo * &o.lo, &self.lo * &o.hi, &self.hi * &o.lo, &self.hi * &o.hi];
        let lo = p.iter().min().cloned().unwrap_or_default();
        let hi = p.iter().max().cloned().unwrap_or_default();
        RealInterval { lo, hi }
    }
}

/// `exp(x)` for a rational `x`, relative error below `2^-prec`.
fn exp_q(x: &Q, prec: u32) -> RealInterval {
    if x.is_zero() {
        return RealInterval::point(q(1));
    }
    // x = r 2^k with |r| <= 1/2.
    let k = (log2_approx(x) + 2).max(0);
    let r = x * pow2(-k);
    let w = prec + k as u32 + 16;
    let mut sum = RealInterval::point(q(1));
    let mut term = RealInterval::point(q(1));
    let eps = pow2(-i64::from(w) - 2);
    for j in 1..100_000i64 {
        term = (term * RealInterval::point(&r / q(j))).rounded(w);
        sum = (sum + term.clone()).rounded(w);
        let m = term.abs_max();
        if m < eps {
            // The remaining terms shrink by a factor of at most 1/4 each.
            sum = sum.widen(&m).rounded(w);
            break;
        }
    }
    for _ in 0..k {
        sum = sum.square().rounded(w);
    }
    sum.rounded(prec + 4)
}

/// `(sin x, cos x)` for a rational `x`, absolute error below `2^-prec`.
fn sin_cos_q(x: &Q, prec: u32) -> (RealInterval, RealInterval) {
    if x.is_zero() {
        return (RealInterval::point(Q::zero()), RealInterval::point(q(1)));
    }
    let k = (log2_approx(x) + 2).max(0);
    let r = x * pow2(-k);
    let w = prec + 2 * k as u32 + 16;
    let eps = pow2(-i64::from(w) - 2);
    // Terms r^j / j!: even ones to cos, odd ones to sin, with alternating signs.
    let mut s = RealInterval::point(Q::zero());
    let mut c = RealInterval::point(q(1));
    let mut term = RealInterval::point(q(1));
    for j in 1..100_000i64 {
        term = (term * RealInterval::point(&r / q(j))).rounded(w);
        let signed = if (j / 2) % 2 == 1 { -term.clone() } else { term.clone() };
        if j % 2 == 1 {
            s = (s + signed).rounded(w);
        } else {
            c = (c + signed).rounded(w);
        }
        let m = term.abs_max();
        if m < eps {
            s = s.widen(&m).rounded(w);
            c = c.widen(&m).rounded(w);
            break;
        }
    }
    for _ in 0..k {
        let s2 = (RealInterval::point(q(2)) * s.clone() * c.clone()).rounded(w).clamp_unit();
        let c2 = (RealInterval::point(q(1)) - RealInterval::point(q(2)) * s.square())
            .rounded(w)
            .clamp_unit();
        (s, c) = (s2, c2);
    }
    (s.clamp_unit(), c.clamp_unit())
}

/// `2 atanh(u) = ln((1 + u)/(1 - u))` for rational `|u| <= 1/3`.
fn two_atanh(u: &Q, w: u32) -> RealInterval {
    let u2 = u * u;
    let eps = pow2(-i64::from(w) - 2);
    let mut pw = RealInterval::point(u.clone());
    let mut sum = RealInterval::point(u.clone());
    for j in 1..100_000i64 {
        pw = (pw * RealInterval::point(u2.clone())).rounded(w);
        let t = (pw.clone() * RealInterval::point(Q::new(BigInt::one(), BigInt::from(2 * j + 1))))
            .rounded(w);
        sum = (sum + t.clone()).rounded(w);
        let m = t.abs_max();
        if m < eps {
            // Ratio of terms at most u^2 <= 1/9.
            sum = sum.widen(&m);
            break;
        }
    }
    (RealInterval::point(q(2)) * sum).rounded(w)
}

/// `ln(x)` for a rational `x > 0`, absolute error below `2^-prec`.
fn ln_q(x: &Q, prec: u32) -> RealInterval {
    if x.is_one() {
        return RealInterval::point(Q::zero());
    }
    // x = 2^m r with r in [2/3, 4/3].
    let mut m = log2_approx(x);
    let mut r = x * pow2(-m);
    while r > Q::new(BigInt::from(4), BigInt::from(3)) {
        r /= q(2);
        m += 1;
    }
    while r < Q::new(BigInt::from(2), BigInt::from(3)) {
        r *= q(2);
        m -= 1;
    }
    let w = prec + 16 + (m.unsigned_abs().max(1).ilog2());
    let lr = two_atanh(&((&r - q(1)) / (&r + q(1))), w);
    let l2 = two_atanh(&Q::new(BigInt::one(), BigInt::from(3)), w);
    (lr + RealInterval::point(q(m)) * l2).rounded(w)
}

/// `sqrt(x)` for a rational `x >= 0`, relative error below `2^-prec`.
fn sqrt_q(x: &Q, prec: u32) -> RealInterval {
    if x.is_zero() {
        return RealInterval::point(Q::zero());
    }
    let m = i64::from(prec) + 2 - log2_approx(x) / 2;
    let scaled = x * pow2(2 * m);
    let lo = scaled.floor().to_integer().sqrt();
    let hi_src = scaled.ceil().to_integer();
    let mut hi = hi_src.sqrt();
    if &hi * &hi < hi_src {
        hi += 1;
    }
    RealInterval { lo: Q::from_integer(lo) * pow2(-m), hi: Q::from_integer(hi) * pow2(-m) }
}

/// The enclosure of `func(x)` for `x` in `arg`; `None` when the precision
/// does not suffice to bound it (an argument of `ln` reaching zero).
fn apply(
    func: AtomFn,
    arg: &RealInterval,
    prec: u32,
    atom: Symbol,
) -> Result<Option<RealInterval>, SymError> {
    let too_large = || SymError::ConstantOutOfRange {
        atom: atom.to_string(),
        limit: format!("arguments of magnitude at most {MAX_ARGUMENT}"),
    };
    let limit = q(MAX_ARGUMENT);
    Ok(Some(match func {
        AtomFn::Exp => {
            if arg.abs_max() > limit {
                return Err(too_large());
            }
            RealInterval { lo: exp_q(&arg.lo, prec).lo, hi: exp_q(&arg.hi, prec).hi }
        }
        AtomFn::Sin | AtomFn::Cos => {
            if arg.abs_max() > limit {
                return Err(too_large());
            }
            let m = round(&arg.mid(), prec + 8, false);
            let rad = (&arg.hi - &m).max(&m - &arg.lo);
            let (s, c) = sin_cos_q(&m, prec);
            let v = if func == AtomFn::Sin { s } else { c };
            v.widen(&rad).clamp_unit()
        }
        AtomFn::Ln => {
            if !arg.hi.is_positive() {
                return Err(SymError::NotReal { expr: atom.to_string() });
            }
            if !arg.lo.is_positive() {
                return Ok(None);
            }
            RealInterval { lo: ln_q(&arg.lo, prec).lo, hi: ln_q(&arg.hi, prec).hi }
        }
        AtomFn::Sqrt => {
            if arg.hi.is_negative() {
                return Err(SymError::NotReal { expr: atom.to_string() });
            }
            let lo = if arg.lo.is_positive() { sqrt_q(&arg.lo, prec).lo } else { Q::zero() };
            RealInterval { lo, hi: sqrt_q(&arg.hi, prec).hi }
        }
    }))
}

/// Whether `f` is a constant: every symbol in it is an atom whose argument
/// is a constant (recursively). Rational numbers are constants.
///
/// # Examples
/// ```
/// use zplane_sym::{parse_ratfn, real::is_constant};
/// assert!(is_constant(&parse_ratfn("exp(-1) + 2", &[]).unwrap()));
/// assert!(!is_constant(&parse_ratfn("exp(-K)", &["K"]).unwrap()));
/// ```
#[must_use]
pub fn is_constant(f: &RatFn) -> bool {
    f.symbols().iter().all(|s| s.atom_def().is_some_and(|a| is_constant(&a.arg)))
}

/// An interval that contains the value of the constant `f`, with ends of
/// about `prec` significant bits (the width shrinks as `prec` grows); `None`
/// when, at this precision, a denominator's enclosure contains zero.
///
/// # Errors
/// [`SymError::MissingValue`] for a symbol that is not a constant atom,
/// [`SymError::NotReal`] for `sqrt` or `ln` of a negative number,
/// [`SymError::ConstantOutOfRange`] for an argument past [`MAX_ARGUMENT`].
///
/// # Examples
/// ```
/// use zplane_sym::{parse_ratfn, real::enclose};
/// use zplane_poly::coeff::q_to_f64;
/// let f = parse_ratfn("(1 - exp(-1))/(1 - 2exp(-1))", &[]).unwrap();
/// let i = enclose(&f, 128).unwrap().unwrap();
/// // (1 - e^-1)/(1 - 2e^-1) = 2.39221119117733281437... (mpmath)
/// assert!(q_to_f64(&i.lo) <= 2.392211191177333 && 2.3922111911773327 <= q_to_f64(&i.hi));
/// assert!(q_to_f64(&i.width()) < 1e-35);
/// ```
pub fn enclose(f: &RatFn, prec: u32) -> Result<Option<RealInterval>, SymError> {
    let mut cache: HashMap<Symbol, RealInterval> = HashMap::new();
    enclose_cached(f, prec, &mut cache)
}

fn enclose_cached(
    f: &RatFn,
    prec: u32,
    cache: &mut HashMap<Symbol, RealInterval>,
) -> Result<Option<RealInterval>, SymError> {
    // Atom values first (so the polynomial evaluation itself cannot fail).
    for s in f.symbols() {
        if cache.contains_key(&s) {
            continue;
        }
        let Some(a) = s.atom_def() else {
            return Err(SymError::MissingValue { name: s.to_string() });
        };
        let Some(arg) = enclose_cached(&a.arg, prec + 8, cache)? else {
            return Ok(None);
        };
        let Some(v) = apply(a.func, &arg, prec + 8, s)? else {
            return Ok(None);
        };
        cache.insert(s, v);
    }
    let from_q = |c: &Q| RealInterval::point(c.clone());
    let mut value = |s: Symbol| -> Result<RealInterval, SymError> {
        cache.get(&s).cloned().ok_or(SymError::MissingValue { name: s.to_string() })
    };
    let n = f.num().eval_with(&mut value, &from_q)?;
    let d = f.den().eval_with(&mut value, &from_q)?;
    let Some(dr) = d.recip() else {
        return Ok(None);
    };
    Ok(Some((n * dr).rounded(prec + 2)))
}

/// Whether the sign of every non-zero value of `f`'s normal form is certain
/// to be decided by refinement: the atoms are an exponential generator, at
/// most one sine or cosine of a rational and square roots of pairwise
/// coprime integers (algebraically independent, so a non-zero normal form is
/// a non-zero number), after [`canonical_constants`].
fn independent_atoms(f: &RatFn) -> bool {
    let (mut exps, mut trig) = (0, 0);
    let mut roots: Vec<BigInt> = Vec::new();
    for s in f.symbols() {
        let Some(a) = s.atom_def() else { return false };
        let Some(x) = a.arg.as_constant() else { return false };
        match a.func {
            AtomFn::Exp => exps += 1,
            AtomFn::Sin | AtomFn::Cos => trig += 1,
            AtomFn::Sqrt if x.is_integer() => {
                let d = x.to_integer();
                if roots.iter().any(|r| !r.gcd(&d).is_one()) {
                    return false;
                }
                roots.push(d);
            }
            _ => return false,
        }
    }
    exps <= 1 && trig <= 1
}

/// The sign of the constant `f`: exact zero from the normal form (after
/// [`canonical_constants`]), otherwise by refining an enclosure until it
/// excludes zero.
///
/// # Errors
/// As [`enclose`], and [`SymError::UndecidedSign`] when [`MAX_BITS`] bits do
/// not decide it (only possible for atoms with relations the normal form
/// does not know, see the module documentation).
///
/// # Examples
/// ```
/// use std::cmp::Ordering;
/// use zplane_sym::{parse_ratfn, real::sign};
/// let k = |s: &str| parse_ratfn(s, &[]).unwrap();
/// // 1 - 2/e = 0.2642411..., e^-2 - (e^-1)^2 = 0 exactly.
/// assert_eq!(sign(&k("1 - 2exp(-1)")).unwrap(), Ordering::Greater);
/// assert_eq!(sign(&k("exp(-2) - exp(-1)^2")).unwrap(), Ordering::Equal);
/// assert_eq!(sign(&k("sqrt(8) - 2 sqrt(2)")).unwrap(), Ordering::Equal);
/// assert_eq!(sign(&k("sin(3)")).unwrap(), Ordering::Greater);
/// ```
pub fn sign(f: &RatFn) -> Result<Ordering, SymError> {
    let f = canonical_constants(f)?;
    if let Some(c) = f.as_constant() {
        return Ok(c.cmp(&Q::zero()));
    }
    let certain = independent_atoms(&f);
    let cap = if certain { MAX_BITS } else { 1024 };
    let mut prec = 64;
    let mut cache = HashMap::new();
    while prec <= cap {
        cache.clear();
        if let Some(i) = enclose_cached(&f, prec, &mut cache)? {
            if let Some(s) = i.sign() {
                return Ok(s);
            }
        }
        prec *= 2;
    }
    Err(SymError::UndecidedSign { expr: f.to_string(), bits: cap })
}

/// The correctly rounded `f64` value of the constant `f` (the nearest
/// double; ties, possible only for rationals, as [`q_to_f64`](zplane_poly::coeff::q_to_f64)).
///
/// # Errors
/// As [`enclose`]; [`SymError::UndecidedSign`] when the constant's
/// denominator cannot be shown non-zero.
///
/// # Examples
/// ```
/// use zplane_sym::{parse_ratfn, real::to_f64};
/// let f = parse_ratfn("exp(-1)", &[]).unwrap();
/// assert_eq!(to_f64(&f).unwrap(), (-1f64).exp());
/// assert_eq!(to_f64(&parse_ratfn("sqrt(2)", &[]).unwrap()).unwrap(), 2f64.sqrt());
/// ```
pub fn to_f64(f: &RatFn) -> Result<f64, SymError> {
    let f = canonical_constants(f)?;
    if let Some(c) = f.as_constant() {
        return Ok(zplane_poly::coeff::q_to_f64(&c));
    }
    let to = zplane_poly::coeff::q_to_f64;
    let mut prec = 64;
    let mut last = None;
    while prec <= MAX_BITS {
        if let Some(i) = enclose(&f, prec)? {
            let (a, b) = (to(&i.lo), to(&i.hi));
            if a.to_bits() == b.to_bits() {
                return Ok(a);
            }
            // Past 1100 bits the ends agree unless the value is within
            // 2^-1000 of a midpoint between doubles (or of zero, for a
            // subnormal): return the nearer of the two.
            last = Some(to(&i.mid()));
        }
        prec *= 2;
    }
    last.ok_or(SymError::UndecidedSign { expr: f.to_string(), bits: MAX_BITS })
}

/// Rewrites the atoms of `f` so that their normal form has no hidden
/// relations where it can: exponentials whose arguments are rational
/// multiples of one another become powers of one generator `exp(g b)` (`g`
/// the rational gcd of the multiples, negative when any is: `exp(-0.2)` and
/// `exp(-0.4)` become `u`, `u^2` with `u = exp(-0.2)`; `exp(a T)` and
/// `exp(-a T)` become `u^-1` and `u` with `u = exp(-T a)`), every `sqrt(q)`
/// of a rational becomes `r sqrt(d)` with `d` a square-free integer, and
/// `sqrt(u)^2` is reduced to `u`. The value is unchanged.
///
/// # Errors
/// [`SymError::DivisionByZero`] when a denominator is zero after the
/// reduction (the expression had no value).
///
/// # Examples
/// ```
/// use zplane_sym::{parse_ratfn, real::canonical_constants};
/// let f = parse_ratfn("exp(-2) - exp(-1) + sqrt(8)", &[]).unwrap();
/// assert_eq!(canonical_constants(&f).unwrap().to_string(), "exp(-1)^2 - exp(-1) + 2 sqrt(2)");
/// ```
pub fn canonical_constants(f: &RatFn) -> Result<RatFn, SymError> {
    Ok(canonical_all(std::slice::from_ref(f))?.remove(0))
}

/// [`canonical_constants`] of several expressions with one exponential
/// generator for all of them, so that their normal forms are comparable.
///
/// # Errors
/// As [`canonical_constants`].
///
/// # Examples
/// ```
/// use zplane_sym::{parse_ratfn, real::canonical_all};
/// let fs = [parse_ratfn("exp(-0.2)", &[]).unwrap(), parse_ratfn("exp(-0.4)", &[]).unwrap()];
/// let c = canonical_all(&fs).unwrap();
/// assert_eq!(c[1], &c[0] * &c[0]);
/// ```
pub fn canonical_all(fs: &[RatFn]) -> Result<Vec<RatFn>, SymError> {
    let mut syms: Vec<Symbol> = fs.iter().flat_map(RatFn::symbols).collect();
    syms.sort();
    syms.dedup();
    // Exponentials grouped by their argument up to a rational factor:
    // exp(c b) with b = arg / c, c = lc(num)/lc(den) (the normal form makes b
    // the same for every rational multiple of one argument).
    let mut groups: Vec<(RatFn, Vec<(Symbol, Q)>)> = Vec::new();
    for &s in &syms {
        let Some(a) = s.atom_def() else { continue };
        if a.func != AtomFn::Exp || a.arg.is_zero_value() {
            continue;
        }
        let (base, c) = match a.arg.as_constant() {
            Some(x) => (RatFn::one_value(), x),
            None => {
                let c = a.arg.num().leading_coeff() / a.arg.den().leading_coeff();
                (a.arg.clone() * RatFn::constant(c.recip()), c)
            }
        };
        match groups.iter_mut().find(|(b, _)| *b == base) {
            Some((_, v)) => v.push((s, c)),
            None => groups.push((base, vec![(s, c)])),
        }
    }
    let mut map: HashMap<Symbol, RatFn> = HashMap::new();
    for (base, exps) in &groups {
        if exps.len() < 2 {
            continue;
        }
        if let Some(g) = exp_generator(exps.iter().map(|(_, x)| x)) {
            let u = RatFn::exp(base.clone() * RatFn::constant(g.clone()));
            for (s, x) in exps {
                let n = (x / &g).to_integer().to_i32().unwrap_or(1);
                map.insert(*s, u.checked_pow(n)?);
            }
        }
    }
    for &s in &syms {
        let Some(a) = s.atom_def() else { continue };
        let Some(x) = a.arg.as_constant() else { continue };
        if a.func == AtomFn::Sqrt && !x.is_negative() {
            map.insert(s, sqrt_rational(&x));
        }
    }
    fs.iter()
        .map(|f| {
            let g = if map.is_empty() || !f.symbols().iter().any(|s| map.contains_key(s)) {
                f.clone()
            } else {
                f.subst_with(&|s| map.get(&s).cloned())?
            };
            reduce_sqrt(&g)
        })
        .collect()
}

/// Whether the constant atoms among `syms` are algebraically independent
/// transcendental numbers (after [`canonical_all`]): at most one
/// exponential generator `exp(g)` and at most one sine or cosine of a
/// non-zero rational (Lindemann–Weierstrass). Over such atoms a rational
/// function in normal form is zero exactly when its value is.
pub(crate) fn transcendental_basis(syms: &[Symbol]) -> bool {
    let (mut exps, mut trig) = (0, 0);
    for s in syms {
        let Some(a) = s.atom_def() else { return false };
        if a.arg.as_constant().is_none() {
            return false;
        }
        match a.func {
            AtomFn::Exp => exps += 1,
            AtomFn::Sin | AtomFn::Cos => trig += 1,
            _ => return false,
        }
    }
    exps <= 1 && trig <= 1
}

/// The generator `exp(g)` of exponentials of the rationals `xs`: `g` is
/// their rational gcd, negative when any of them is (`e^{-aT}` rather than
/// `e^{aT}`, the control convention); `None` when there are none or the
/// exponents would be unreasonably large.
pub(crate) fn exp_generator<'a>(xs: impl Iterator<Item = &'a Q>) -> Option<Q> {
    let (mut n, mut d) = (BigInt::zero(), BigInt::one());
    let mut any_negative = false;
    let mut any = false;
    let xs: Vec<&Q> = xs.filter(|x| !x.is_zero()).collect();
    for x in &xs {
        any = true;
        any_negative |= x.is_negative();
        n = n.gcd(x.numer());
        d = d.lcm(x.denom());
    }
    if !any {
        return None;
    }
    let g = Q::new(if any_negative { -n } else { n }, d);
    // exp(1) and exp(10^6): a power of 10^6 is not worth writing (nor
    // evaluating).
    xs.iter().all(|x| (*x / &g).abs() <= q(1000)).then_some(g)
}

/// `sqrt(x)` for a rational `x >= 0` as `r sqrt(d)`, `d` a square-free
/// integer (or a rational when `x` is a square).
pub(crate) fn sqrt_rational(x: &Q) -> RatFn {
    // sqrt(n/m) = sqrt(n m)/m.
    let nm = x.numer() * x.denom();
    let (k, d) = crate::algnum::split_square(&nm);
    let r = Q::new(k, x.denom().clone());
    if d.is_one() {
        return RatFn::constant(r);
    }
    let s = Symbol::atom(AtomFn::Sqrt, RatFn::constant(Q::from_integer(d)));
    RatFn::var(s) * RatFn::constant(r)
}

/// Reduces `sqrt(u)^e` to `u^(e/2) sqrt(u)^(e mod 2)` for every square-root
/// atom of `f`.
///
/// # Errors
/// [`SymError::DivisionByZero`] when the denominator reduces to zero.
pub(crate) fn reduce_sqrt(f: &RatFn) -> Result<RatFn, SymError> {
    let roots: Vec<Symbol> = f
        .symbols()
        .into_iter()
        .filter(|s| s.atom_def().is_some_and(|a| a.func == AtomFn::Sqrt))
        .collect();
    if roots
        .iter()
        .all(|s| f.num().degree_in(*s).unwrap_or(0) < 2 && f.den().degree_in(*s).unwrap_or(0) < 2)
    {
        return Ok(f.clone());
    }
    let reduce = |p: &MPoly| -> RatFn {
        let mut acc = RatFn::zero_value();
        for (m, c) in p.terms() {
            let mut t = RatFn::constant(c.clone());
            for &(s, e) in m.factors() {
                match s.atom_def() {
                    Some(a) if a.func == AtomFn::Sqrt => {
                        t = &t * &a.arg.pow(e / 2);
                        if e % 2 == 1 {
                            t = &t * &RatFn::var(s);
                        }
                    }
                    _ => t = &t * &RatFn::from_poly(MPoly::term(Q::one(), Monomial::power(s, e))),
                }
            }
            acc = &acc + &t;
        }
        acc
    };
    let (n, d) = (reduce(f.num()), reduce(f.den()));
    n.checked_div(&d)
}

thread_local! {
    /// Correctly rounded values of constants already converted: numeric
    /// routines evaluate the same coefficients many times (a Bode plot at
    /// every frequency).
    static VALUES: std::cell::RefCell<HashMap<RatFn, f64>> = std::cell::RefCell::new(HashMap::new());
}

/// [`to_f64`] for a constant, remembered per thread; `NaN` for anything
/// that has no value (free symbols, `sqrt(-1)`).
pub(crate) fn value_f64(f: &RatFn) -> f64 {
    if let Some(c) = f.as_constant() {
        return zplane_poly::coeff::q_to_f64(&c);
    }
    if let Some(v) = VALUES.with(|m| m.borrow().get(f).copied()) {
        return v;
    }
    let v = to_f64(f).unwrap_or(f64::NAN);
    VALUES.with(|m| {
        let mut m = m.borrow_mut();
        if m.len() > 4096 {
            m.clear();
        }
        m.insert(f.clone(), v);
    });
    v
}

/// Numeric analysis (`poles`, `step`, `bode`, `root_locus`, `to_f64`) of
/// functions whose coefficients are known constants (the output of
/// `c2d_exact`, `exp(-1)`): the value is the correctly rounded double of the
/// certified value ([`to_f64`]). A coefficient that depends on a free symbol
/// has no value and gives `NaN`, which the root finder rejects as a
/// non-finite coefficient; substitute values first.
impl zplane_poly::ToComplex for RatFn {
    fn to_complex(&self) -> num_complex::Complex64 {
        num_complex::Complex64::new(value_f64(self), 0.0)
    }
}

/// The magnitude of a constant's value (see the [`ToComplex`](zplane_poly::ToComplex)
/// implementation); zero tests stay exact.
impl zplane_poly::Approx for RatFn {
    fn magnitude(&self) -> f64 {
        value_f64(self).abs()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::parse_ratfn;
    use zplane_poly::coeff::q_to_f64;

    /// From `benches/peers/consts_mpmath.py` (mpmath at 50 digits): the text,
    /// 40 significant digits, and the correctly rounded double (the values
    /// of e, ln 2 and sqrt 2 are written out: they are the references).
    #[allow(clippy::approx_constant)]
    const CASES: [(&str, &str, f64); 17] = [
        ("exp(-1)", "0.3678794411714423215955237701614608674458", 0.36787944117144233),
        ("exp(1)", "2.718281828459045235360287471352662497757", 2.718281828459045),
        ("exp(-0.1)", "0.9048374180359595731642490594464366211947", 0.9048374180359596),
        ("exp(37/3)", "227142.6091466567362785990065704237604867", 227142.60914665673),
        ("exp(-700)", "9.859676543759770856705372947849465105116e-305", 9.85967654375977e-305),
        ("sin(1/2)", "0.4794255386042030002732879352155713880818", 0.479425538604203),
        ("cos(1/2)", "0.8775825618903727161162815826038296519916", 0.8775825618903728),
        ("sin(3)", "0.1411200080598672221007448028081102798469", 0.1411200080598672),
        ("cos(100)", "0.8623188722876839341019385139508425355101", 0.8623188722876839),
        ("sin(355)", "-0.00003014435335948844921433028000865009959026", -3.014435335948845e-05),
        ("ln(2)", "0.6931471805599453094172321214581765680755", 0.6931471805599453),
        ("ln(0.001)", "-6.907755278982137052053974364053092622803", -6.907755278982137),
        ("sqrt(2)", "1.41421356237309504880168872420969807857", 1.4142135623730951),
        ("sqrt(7/3)", "1.527525231651946668862682397909336162995", 1.5275252316519468),
        ("exp(exp(-1))", "1.444667861009766133658339108596430223059", 1.444667861009766),
        (
            "(1 - exp(-1))/(1 - 2exp(-1))",
            "2.392211191177332814376552878479816528374",
            2.3922111911773327,
        ),
        (
            "2*(1 + exp(-1))/(1 - exp(-1))",
            "4.327906827477305697540008020436046234187",
            4.327906827477306,
        ),
    ];

    /// The decimal string as an exact rational (mantissa and exponent).
    fn decimal(s: &str) -> Q {
        let (m, e) = s.split_once('e').map_or((s, 0i64), |(m, e)| (m, e.parse().unwrap()));
        let neg = m.starts_with('-');
        let m = m.trim_start_matches('-');
        let (int, frac) = m.split_once('.').unwrap_or((m, ""));
        let digits: BigInt = format!("{int}{frac}").parse().unwrap();
        let scale = e - frac.len() as i64;
        let ten = BigInt::from(10);
        let v = if scale >= 0 {
            Q::from_integer(digits * ten.pow(scale as u32))
        } else {
            Q::new(digits, ten.pow((-scale) as u32))
        };
        if neg { -v } else { v }
    }

    #[test]
    fn enclosures_contain_the_mpmath_values_and_round_correctly() {
        for (text, digits, rounded) in CASES {
            let f = parse_ratfn(text, &[]).unwrap();
            let want = decimal(digits);
            // 40 digits: the reference itself is within 10^-39 relative.
            let slack = want.abs() * Q::new(BigInt::one(), BigInt::from(10).pow(38));
            let i = enclose(&f, 160).unwrap().unwrap();
            assert!(i.lo <= &want + &slack && &want - &slack <= i.hi, "{text}: {i:?}");
            // 160 bits: about 48 digits, so the width is far below the slack.
            assert!(i.width() < slack, "{text}: width {}", q_to_f64(&i.width()));
            assert_eq!(to_f64(&f).unwrap().to_bits(), rounded.to_bits(), "{text}");
        }
    }

    #[test]
    fn signs_are_decided_and_zeros_recognised_exactly() {
        let k = |s: &str| parse_ratfn(s, &[]).unwrap();
        // 1 - 2e^-1 = 0.264..., e^-1 - 0.36787944117144233 = -8.4e-18.
        assert_eq!(sign(&k("1 - 2exp(-1)")).unwrap(), Ordering::Greater);
        assert_eq!(sign(&k("exp(-1) - 0.36787944117144233")).unwrap(), Ordering::Less);
        assert_eq!(sign(&k("exp(-1) - 0.3678794411714423215")).unwrap(), Ordering::Greater);
        // Identities the normal form sees after canonical_constants.
        assert_eq!(sign(&k("exp(-0.4) - exp(-0.2)^2")).unwrap(), Ordering::Equal);
        assert_eq!(sign(&k("exp(1) exp(-1) - 1")).unwrap(), Ordering::Equal);
        assert_eq!(sign(&k("sqrt(12) - 2 sqrt(3)")).unwrap(), Ordering::Equal);
        assert_eq!(sign(&k("sqrt(2) sqrt(2) - 2")).unwrap(), Ordering::Equal);
        // sin(355) = -3.0144e-5 (mpmath): 355/113 is close to pi.
        assert_eq!(sign(&k("sin(355)")).unwrap(), Ordering::Less);
        // sin(1)^2 + cos(1)^2 - 1 = 0, a relation the normal form does not
        // know: refinement cannot prove the zero, so it is an error.
        let e = sign(&k("sin(1)^2 + cos(1)^2 - 1")).unwrap_err();
        assert!(matches!(e, SymError::UndecidedSign { .. }), "{e}");
    }

    #[test]
    fn bad_constants_are_errors() {
        let k = |s: &str| parse_ratfn(s, &[]).unwrap();
        assert!(matches!(to_f64(&k("sqrt(-2)")), Err(SymError::NotReal { .. })));
        assert!(matches!(to_f64(&k("ln(-1)")), Err(SymError::NotReal { .. })));
        assert!(matches!(to_f64(&k("exp(20000)")), Err(SymError::ConstantOutOfRange { .. })));
        let t = parse_ratfn("exp(-T)", &["T"]).unwrap();
        assert!(matches!(to_f64(&t), Err(SymError::MissingValue { .. })));
        assert!(!is_constant(&t));
        assert!(is_constant(&k("exp(exp(-1))")));
    }
}
