//! The coefficient trait family.
//!
//! One polynomial type serves every coefficient kind. These traits say what a
//! coefficient can do, so that an algorithm asks for exactly what it needs:
//!
//! * [`Coeff`]: a commutative ring with `0`, `1`, an exactness flag and the
//!   printing hooks that [`Poly`] uses;
//! * [`FieldCoeff`]: division, so Euclid's algorithm and monic forms exist;
//! * [`ToComplex`]: numeric kinds that evaluate to a complex number;
//! * [`MaybeSigned`]: kinds whose values may have a sign that can be decided
//!   (always for `f64` and rationals; for symbolic values only when constant);
//! * [`Approx`]: a magnitude, for tolerance-explicit zero tests.
//!
//! Exactness belongs to the type, tolerance to the call: float "is this zero?"
//! questions take a [`Tol`], which exact types ignore.
//!
//! # Capability hooks: how an algorithm picks its exact path
//!
//! Several algorithms have a faster or exact route for rational input (the
//! integer gcd of [`Poly::gcd`], exact roots behind [`Poly::roots`], exact
//! partial fractions, the integer Jury, Raible and Routh tables, exact root
//! counts and gains in `zplane-tf`). The route is chosen by methods of
//! [`Coeff`] with defaults, not by asking at run time which concrete type a
//! generic parameter is:
//!
//! * [`Coeff::as_rational`] and [`Coeff::from_rational`]: a value as an exact
//!   rational and back, for the kinds that run the rational algorithms;
//! * [`Coeff::as_rationals`] and [`Coeff::as_rational_poly`] (reached as
//!   [`Poly::as_rational`]): the same for a row of values and a polynomial,
//!   borrowed without a copy where the kind is [`Q`] itself;
//! * [`Coeff::as_f64`]: a value that is a plain double, for printers.
//!
//! Why this shape: the choice is then part of the coefficient's contract, so
//! it shows in the trait and its documentation, not in a type test hidden in
//! the body of a generic function; every kind states what it supports in one
//! place, its `impl Coeff`; and any exact field opts in by implementing
//! `as_rational` and `from_rational` alone (the row and polynomial forms
//! follow from them), after which every exact route serves it. Defaults
//! answer `None`, so a kind that says nothing takes the general route, as a
//! float kind must: the exact algorithms are for values that are exactly
//! rationals, not for measurements that happen to be doubles (for those,
//! [`ToComplex::exact_real`] is the explicit, opt-in conversion). Trait
//! specialisation would express the same without hooks but is not stable
//! Rust; an associated "exact twin" type would force every kind to name one.
//! Today only [`Q`] opts in; crates above add their own hooks for their own
//! kinds in the same way (the symbolic tables of `zplane-stability` on its
//! working-coefficient trait).
//!
//! ```
//! use zplane_poly::{Coeff, Poly, Q};
//! let p: Poly<Q> = "z^2 - 0.25".parse().unwrap();
//! assert!(p.as_rational().is_some());
//! assert!(p.to_f64().as_rational().is_none());
//! assert_eq!(<f64 as Coeff>::from_rational(Q::from_i64(1)), None);
//! ```
//!
//! [`Poly::gcd`]: crate::Poly::gcd
//! [`Poly::roots`]: crate::Poly::roots
//! [`Poly::as_rational`]: crate::Poly::as_rational

use std::borrow::Cow;
use std::cmp::Ordering;
use std::fmt;
use std::ops::{Add, Div, Mul, Neg, Sub};

use num_bigint::BigInt;
use num_complex::Complex64;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};

use crate::Poly;
use crate::expr::Expr;

/// Exact rational numbers, the workspace's exact scalar.
///
/// # Examples
/// Decimal text is exact ([`q`](crate::q)): `0.368 = 46/125`.
/// ```
/// use zplane_poly::{q, Q};
/// assert_eq!(q("0.368")?, Q::new(46.into(), 125.into()));
/// # Ok::<(), zplane_poly::ParseError>(())
/// ```
pub type Q = BigRational;

/// A commutative ring element usable as a polynomial coefficient.
///
/// # Laws
/// ```text
/// a + 0 = a,  a * 1 = a,  a + (-a) = 0,  a * (b + c) = a*b + a*c,
/// a + b = b + a,  a * b = b * a,  (a * b) * c = a * (b * c)
/// ```
/// For floats the laws hold up to rounding.
///
/// # Examples
/// ```
/// use zplane_poly::{Coeff, Q};
/// assert!(<Q as Coeff>::EXACT);
/// assert!(!<f64 as Coeff>::EXACT);
/// assert!(Q::from_i64(0).is_zero());
/// ```
pub trait Coeff:
    Clone
    + PartialEq
    + fmt::Debug
    + Send
    + Sync
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Neg<Output = Self>
    + 'static
{
    /// Whether zero tests and equality are exact (rationals, symbolic rational
    /// functions) rather than subject to rounding (`f64`, `Complex64`).
    ///
    /// Generic code reads it to know whether an `==` or a zero test can be
    /// trusted as it stands: `1/10 + 2/10 = 3/10` holds in `Q`, while the
    /// doubles nearest those decimals sum to `0.30000000000000004`, one unit
    /// in the last place above the double nearest `0.3`.
    ///
    /// ```
    /// use zplane_poly::{q, Coeff, Q};
    /// assert!(<Q as Coeff>::EXACT && !<f64 as Coeff>::EXACT);
    /// assert_eq!(q("0.1")? + q("0.2")?, q("0.3")?);
    /// assert_ne!(0.1f64 + 0.2, 0.3);
    /// # Ok::<(), zplane_poly::ParseError>(())
    /// ```
    const EXACT: bool;

    /// The additive identity: the start of a sum in generic code, and the
    /// value of an empty one.
    ///
    /// ```
    /// use zplane_poly::{Coeff, Q};
    /// fn sum<C: Coeff>(v: &[C]) -> C {
    ///     v.iter().cloned().fold(C::zero(), |a, b| a + b)
    /// }
    /// assert_eq!(sum::<Q>(&[]), Q::from_i64(0));
    /// // 1/2 + 1/3 = 5/6.
    /// let v = [Q::new(1.into(), 2.into()), Q::new(1.into(), 3.into())];
    /// assert_eq!(sum(&v), Q::new(5.into(), 6.into()));
    /// assert_eq!(sum(&[1.5f64, -0.5]), 1.0);
    /// ```
    fn zero() -> Self;
    /// The multiplicative identity: the start of a product in generic code,
    /// and the value of an empty one (`x^0 = 1`).
    ///
    /// ```
    /// use zplane_poly::{Coeff, Q};
    /// fn pow<C: Coeff>(x: &C, n: u32) -> C {
    ///     (0..n).fold(C::one(), |a, _| a * x.clone())
    /// }
    /// let half = Q::new(1.into(), 2.into());
    /// assert_eq!(pow(&half, 0), Q::from_i64(1));
    /// // (1/2)^3 = 1/8.
    /// assert_eq!(pow(&half, 3), Q::new(1.into(), 8.into()));
    /// assert_eq!(pow(&-2.0f64, 3), -8.0);
    /// ```
    fn one() -> Self;
    /// Whether this is zero; for floats, `== 0.0` only (use [`Approx`] with a [`Tol`]
    /// for anything looser).
    ///
    /// The same sum shows the difference: `1/10 + 2/10 - 3/10` is exactly
    /// zero in `Q`; in doubles it leaves `2^-54 = 5.551115123125783e-17`
    /// (the rounding error of `0.1 + 0.2`), which is not `0.0`.
    ///
    /// ```
    /// use zplane_poly::{q, Coeff};
    /// assert!((q("0.1")? + q("0.2")? - q("0.3")?).is_zero());
    /// let r = 0.1f64 + 0.2 - 0.3;
    /// assert_eq!(r, 2f64.powi(-54));
    /// assert!(!r.is_zero());
    /// assert!((-0.0f64).is_zero());
    /// # Ok::<(), zplane_poly::ParseError>(())
    /// ```
    fn is_zero(&self) -> bool;
    /// Whether this is one (exactly, for every kind).
    ///
    /// `0.1 · 3 / 0.3 = 1` in `Q`; in doubles `0.1 * 3.0` rounds to
    /// `0.30000000000000004` and the quotient to `1.0000000000000002`, one
    /// unit in the last place above one.
    ///
    /// ```
    /// use zplane_poly::{q, Coeff, Q};
    /// assert!((q("0.1")? * Q::from_i64(3) / q("0.3")?).is_one());
    /// let r = 0.1f64 * 3.0 / 0.3;
    /// assert_eq!(r, 1.0 + f64::EPSILON);
    /// assert!(!r.is_one());
    /// # Ok::<(), zplane_poly::ParseError>(())
    /// ```
    fn is_one(&self) -> bool {
        *self == Self::one()
    }
    /// The image of an integer: exact for `Q`, rounded to the nearest double
    /// for float kinds (every integer up to `2^53` in magnitude is exact;
    /// `2^53 + 1` is not a double and rounds to `2^53`, ties to even).
    ///
    /// ```
    /// use zplane_poly::{Coeff, Q};
    /// let n = (1i64 << 53) + 1;
    /// assert_eq!(Q::from_i64(n), Q::from_integer(n.into()));
    /// assert_eq!(f64::from_i64(n), 2f64.powi(53));
    /// assert_eq!(f64::from_i64(-7), -7.0);
    /// ```
    fn from_i64(n: i64) -> Self;
    /// The image of an exact rational (rounded for float kinds, to the
    /// nearest double by [`q_to_f64`]).
    ///
    /// ```
    /// use num_complex::Complex64;
    /// use zplane_poly::{Coeff, Q};
    /// let third = Q::new(1.into(), 3.into());
    /// assert_eq!(Q::from_q(&third), third);
    /// // 1/3 rounds to the double nearest it, which IEEE division of the
    /// // exact doubles 1 and 3 also gives.
    /// assert_eq!(f64::from_q(&third), 1.0 / 3.0);
    /// assert_eq!(Complex64::from_q(&third), Complex64::new(1.0 / 3.0, 0.0));
    /// ```
    fn from_q(q: &Q) -> Self;

    /// Writes the value in plain text, honouring the formatter's precision
    /// where it applies. A leading minus sign, if any, is part of the output.
    ///
    /// It is the hook of a `Display` implementation; an exact rational
    /// prints as a finite decimal when it is one (`46/125 = 0.368`), else as
    /// a fraction, and rounded with a precision (`171/395 = 0.43291…`).
    ///
    /// ```
    /// use zplane_poly::{Coeff, Q};
    /// struct Plain<C>(C);
    /// impl<C: Coeff> std::fmt::Display for Plain<C> {
    ///     fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
    ///         self.0.fmt_plain(f)
    ///     }
    /// }
    /// assert_eq!(Plain(Q::new(46.into(), 125.into())).to_string(), "0.368");
    /// assert_eq!(Plain(Q::new((-171).into(), 395.into())).to_string(), "-171/395");
    /// assert_eq!(format!("{:.3}", Plain(Q::new(171.into(), 395.into()))), "0.433");
    /// assert_eq!(Plain(-2.4f64).to_string(), "-2.4");
    /// ```
    fn fmt_plain(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result;
    /// Writes the value as LaTeX, as [`fmt_plain`](Self::fmt_plain) writes
    /// plain text: fractions as `\frac`, exponent forms as powers of ten.
    ///
    /// ```
    /// use zplane_poly::{Coeff, Q};
    /// struct Latex<C>(C);
    /// impl<C: Coeff> std::fmt::Display for Latex<C> {
    ///     fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
    ///         self.0.fmt_latex(f)
    ///     }
    /// }
    /// assert_eq!(Latex(Q::new((-171).into(), 395.into())).to_string(), "-\\frac{171}{395}");
    /// assert_eq!(Latex(0.368f64).to_string(), "0.368");
    /// assert_eq!(Latex(1e-7f64).to_string(), "1 \\times 10^{-7}");
    /// ```
    fn fmt_latex(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result;
    /// Whether the plain form begins with a minus sign, so that a polynomial
    /// prints `- 3z` instead of `+ -3z` (the printer negates and writes `-`).
    ///
    /// ```
    /// use zplane_poly::{Coeff, Poly, Q};
    /// assert!(Q::new((-1).into(), 3.into()).is_negative_display());
    /// // -0.0 prints as 0, without a sign.
    /// assert!(!(-0.0f64).is_negative_display());
    /// assert!((-3.0f64).is_negative_display());
    /// let p = Poly::from_descending(vec![2.0, -3.0]);
    /// assert_eq!(p.to_string(), "2z - 3");
    /// ```
    fn is_negative_display(&self) -> bool;
    /// Whether the value must be parenthesised when it multiplies a power of
    /// the variable (true for sums such as `K + 1`, false for numbers).
    ///
    /// Numbers answer `false`; a kind whose values print as sums answers
    /// `true` for those, and the default [`to_expr`](Self::to_expr) then
    /// marks the value as not atomic, so a polynomial prints `(1 + 2√2)z`.
    /// A sketch of such a kind, `a + b√2` with integer parts:
    ///
    /// ```
    /// use zplane_poly::{Coeff, Poly, Q};
    /// use std::fmt;
    /// #[derive(Clone, PartialEq, Debug)]
    /// struct R2(i64, i64); // a + b√2
    /// # impl std::ops::Add for R2 { type Output = R2; fn add(self, o: R2) -> R2 { R2(self.0 + o.0, self.1 + o.1) } }
    /// # impl std::ops::Sub for R2 { type Output = R2; fn sub(self, o: R2) -> R2 { R2(self.0 - o.0, self.1 - o.1) } }
    /// # impl std::ops::Neg for R2 { type Output = R2; fn neg(self) -> R2 { R2(-self.0, -self.1) } }
    /// # impl std::ops::Mul for R2 {
    /// #     type Output = R2;
    /// #     fn mul(self, o: R2) -> R2 { R2(self.0 * o.0 + 2 * self.1 * o.1, self.0 * o.1 + self.1 * o.0) }
    /// # }
    /// impl Coeff for R2 {
    ///     const EXACT: bool = true;
    ///     fn zero() -> Self { R2(0, 0) }
    ///     fn one() -> Self { R2(1, 0) }
    ///     fn is_zero(&self) -> bool { *self == R2(0, 0) }
    ///     fn from_i64(n: i64) -> Self { R2(n, 0) }
    ///     fn from_q(q: &Q) -> Self { R2(q.to_integer().try_into().unwrap(), 0) }
    ///     fn fmt_plain(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
    ///         match *self {
    ///             R2(a, 0) => write!(f, "{a}"),
    ///             R2(0, b) => write!(f, "{b}√2"),
    ///             R2(a, b) => write!(f, "{a} + {b}√2"),
    ///         }
    ///     }
    ///     fn fmt_latex(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
    ///         self.fmt_plain(f)
    ///     }
    ///     fn is_negative_display(&self) -> bool {
    ///         self.0 < 0 || (self.0 == 0 && self.1 < 0)
    ///     }
    ///     fn needs_parens(&self) -> bool {
    ///         self.0 != 0 && self.1 != 0
    ///     }
    /// }
    /// assert!(R2(1, 2).needs_parens() && !R2(3, 0).needs_parens());
    /// assert!(!1.5f64.needs_parens() && !Q::from_i64(-2).needs_parens());
    /// let p = Poly::from_descending(vec![R2(1, 2), R2(3, 0)]);
    /// assert_eq!(p.to_string(), "(1 + 2√2)z + 3");
    /// ```
    fn needs_parens(&self) -> bool {
        false
    }
    /// The value as a node of the presentation tree ([`Expr`]), which every
    /// printer renders from. The default keeps the plain and LaTeX forms as
    /// they print ([`Expr::Verbatim`], a minus sign taken out when
    /// [`is_negative_display`](Self::is_negative_display) says so); numbers
    /// and symbolic kinds build real trees.
    ///
    /// ```
    /// use zplane_poly::{Coeff, Q};
    /// use zplane_poly::expr::NumFormat;
    /// let q = Q::new(171.into(), 395.into());
    /// assert_eq!(q.to_expr().latex(&NumFormat::default()), "\\frac{171}{395}");
    /// assert_eq!((-0.25f64).to_expr().text(&NumFormat::default()), "-0.25");
    /// ```
    fn to_expr(&self) -> Expr {
        struct P<'a, C: ?Sized>(&'a C, bool);
        impl<C: Coeff> fmt::Display for P<'_, C> {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                if self.1 { self.0.fmt_latex(f) } else { self.0.fmt_plain(f) }
            }
        }
        let neg = !self.needs_parens() && self.is_negative_display();
        let mag = if neg { -self.clone() } else { self.clone() };
        let v = Expr::Verbatim {
            text: P(&mag, false).to_string(),
            latex: P(&mag, true).to_string(),
            atomic: !mag.needs_parens(),
        };
        if neg { Expr::Neg(Box::new(v)) } else { v }
    }
    /// The value of a function of the expression language ([`FUNCTIONS`]:
    /// `exp`, `sin`, `cos`, `ln`, `sqrt`) at `x`, when this kind represents
    /// it; `None` when it does not (`exp(1)` is not a rational number).
    /// Symbolic kinds return an atom, exact kinds only exact values, floats
    /// the rounded value. The default has none.
    ///
    /// ```
    /// use zplane_poly::{Coeff, Q};
    /// assert_eq!(Q::apply_function("sqrt", &Q::from_i64(9)), Some(Q::from_i64(3)));
    /// assert_eq!(Q::apply_function("exp", &Q::from_i64(1)), None);
    /// assert_eq!(f64::apply_function("exp", &1.0), Some(1f64.exp()));
    /// ```
    fn apply_function(name: &str, x: &Self) -> Option<Self> {
        let _ = (name, x);
        None
    }

    /// This value as an exact rational, for the kinds that run the
    /// exact-rational algorithms (see the [module docs](self)): [`Q`]
    /// answers `Some(self)`; the default, and every float or symbolic kind
    /// today, `None`. A kind that answers `Some` for some value must also
    /// implement [`from_rational`](Self::from_rational).
    ///
    /// ```
    /// use zplane_poly::{Coeff, Q};
    /// let q = Q::from_i64(3);
    /// assert_eq!(q.as_rational(), Some(&q));
    /// assert_eq!(3.0f64.as_rational(), None);
    /// ```
    fn as_rational(&self) -> Option<&Q> {
        None
    }

    /// The value of this kind equal to `q`, for the kinds whose
    /// [`as_rational`](Self::as_rational) answers (`Q`: `q` itself); `None`
    /// for the others, so that an exact result is never rounded silently
    /// into a float kind (use [`from_q`](Self::from_q) for that).
    ///
    /// ```
    /// use zplane_poly::{Coeff, Q};
    /// assert_eq!(Q::from_rational(Q::from_i64(2)), Some(Q::from_i64(2)));
    /// assert_eq!(f64::from_rational(Q::from_i64(2)), None);
    /// ```
    fn from_rational(q: Q) -> Option<Self> {
        let _ = q;
        None
    }

    /// A row of values as exact rationals, when every one is
    /// ([`as_rational`](Self::as_rational)); an empty row when the kind is
    /// one that runs the rational algorithms. [`Q`] borrows the row; the
    /// default copies the values.
    ///
    /// ```
    /// use std::borrow::Cow;
    /// use zplane_poly::{Coeff, Q};
    /// let row = [Q::from_i64(1), Q::from_i64(-2)];
    /// assert!(matches!(Q::as_rationals(&row), Some(Cow::Borrowed(_))));
    /// assert!(f64::as_rationals(&[1.0, -2.0]).is_none());
    /// ```
    fn as_rationals(v: &[Self]) -> Option<Cow<'_, [Q]>> {
        if v.is_empty() {
            return Self::from_rational(<Q as Zero>::zero()).map(|_| Cow::Borrowed(&[][..]));
        }
        v.iter().map(|x| x.as_rational().cloned()).collect::<Option<Vec<Q>>>().map(Cow::Owned)
    }

    /// A polynomial over this kind as one over [`Q`], when its coefficients
    /// are rationals ([`as_rationals`](Self::as_rationals)), with its
    /// variable kept. [`Q`] borrows the polynomial. Reached as
    /// [`Poly::as_rational`](crate::Poly::as_rational).
    ///
    /// ```
    /// use std::borrow::Cow;
    /// use zplane_poly::{Coeff, Poly, Q};
    /// let p: Poly<Q> = "z^2 - 0.25".parse()?;
    /// assert!(matches!(Q::as_rational_poly(&p), Some(Cow::Borrowed(r)) if *r == p));
    /// assert!(f64::as_rational_poly(&p.to_f64()).is_none());
    /// # Ok::<(), zplane_poly::ParseError>(())
    /// ```
    fn as_rational_poly(p: &Poly<Self>) -> Option<Cow<'_, Poly<Q>>> {
        let c = Self::as_rationals(&p.c)?;
        Some(Cow::Owned(Poly { c: c.into_owned(), var: p.var }))
    }

    /// This value as a plain double, for the kinds that are one (`f64`):
    /// printers format such values as numbers (digits, exponent form), other
    /// kinds through [`fmt_plain`](Self::fmt_plain). `None` by default.
    ///
    /// ```
    /// use zplane_poly::{Coeff, Q};
    /// assert_eq!(0.5f64.as_f64(), Some(0.5));
    /// assert_eq!(Q::from_i64(1).as_f64(), None);
    /// ```
    fn as_f64(&self) -> Option<f64> {
        None
    }
}

/// The functions of the expression language: `exp`, `sin`, `cos`, `ln`,
/// `sqrt` (and `e^x` for `exp(x)`).
///
/// ```
/// use zplane_poly::coeff::FUNCTIONS;
/// use zplane_poly::{Coeff, Q};
/// assert!(FUNCTIONS.contains(&"exp"));
/// // Every name the parser accepts is one f64 evaluates.
/// assert!(FUNCTIONS.iter().all(|n| f64::apply_function(n, &1.0).is_some()));
/// ```
pub const FUNCTIONS: [&str; 5] = ["exp", "sin", "cos", "ln", "sqrt"];

/// A coefficient field: a [`Coeff`] with division by non-zero elements.
///
/// The bound of the algorithms that divide by a coefficient: Euclid's gcd,
/// monic forms, division with remainder, partial fractions.
///
/// # Laws
/// ```text
/// a * a.inv() = 1 for a != 0,   a / b = a * b.inv()
/// ```
///
/// # Examples
/// The root `-b/a` of `a x + b`, generic over the field; `3x + 1` has the
/// root `-1/3`, exact in `Q` and the nearest double in `f64`:
/// ```
/// use zplane_poly::{Coeff, FieldCoeff, Q};
/// fn root<C: FieldCoeff>(a: C, b: C) -> C {
///     -(b / a)
/// }
/// assert_eq!(root(Q::from_i64(3), Q::from_i64(1)), Q::new((-1).into(), 3.into()));
/// assert_eq!(root(3.0, 1.0), -1.0 / 3.0);
/// ```
pub trait FieldCoeff: Coeff + Div<Output = Self> {
    /// The multiplicative inverse. Zero has none: the caller tests
    /// [`is_zero`](Coeff::is_zero) first. Floats then give an infinity;
    /// `Q` panics (division by zero), so exact generic code must not call it
    /// on zero.
    ///
    /// ```
    /// use zplane_poly::{Coeff, FieldCoeff, Q};
    /// // (3/4)^-1 = 4/3.
    /// assert_eq!(Q::new(3.into(), 4.into()).inv(), Q::new(4.into(), 3.into()));
    /// assert_eq!(4.0f64.inv(), 0.25);
    /// assert_eq!(0.0f64.inv(), f64::INFINITY);
    /// ```
    fn inv(&self) -> Self {
        Self::one() / self.clone()
    }
}

/// A coefficient that evaluates to a complex number.
///
/// ```
/// use num_complex::Complex64;
/// use zplane_poly::{Q, ToComplex};
/// assert_eq!(Q::new(1.into(), 4.into()).to_complex(), Complex64::new(0.25, 0.0));
/// assert_eq!(Complex64::new(1.0, -2.0).to_complex(), Complex64::new(1.0, -2.0));
/// ```
pub trait ToComplex: Coeff {
    /// The value as a complex number (lossy for exact kinds: each part is
    /// the nearest double, [`q_to_f64`]).
    ///
    /// ```
    /// use num_complex::Complex64;
    /// use zplane_poly::{Q, ToComplex};
    /// assert_eq!(Q::new(1.into(), 3.into()).to_complex(), Complex64::new(1.0 / 3.0, 0.0));
    /// assert_eq!((-2.5f64).to_complex(), Complex64::new(-2.5, 0.0));
    /// ```
    fn to_complex(&self) -> Complex64;

    /// The exact rational value of a real coefficient: a rational itself,
    /// every finite `f64` exactly (a double is a dyadic rational), a complex
    /// value with a zero imaginary part as its real part; `None` for a
    /// non-real value, NaN or an infinity. Algorithms that decide signs
    /// exactly (the frequency-axis crossings of margins) use it, so that a
    /// float function is treated as the exact function its doubles denote.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Q, ToComplex};
    /// assert_eq!(0.1f64.exact_real().unwrap(), Q::from_float(0.1).unwrap());
    /// let q: Q = "3/7".parse().unwrap();
    /// assert_eq!(q.exact_real(), Some(q.clone()));
    /// assert_eq!(f64::NAN.exact_real(), None);
    /// ```
    fn exact_real(&self) -> Option<Q> {
        let c = self.to_complex();
        if c.im == 0.0 { Q::from_float(c.re) } else { None }
    }
}

/// A coefficient whose sign may be decidable.
///
/// ```
/// use std::cmp::Ordering;
/// use zplane_poly::{MaybeSigned, Q};
/// assert_eq!(Q::new((-1).into(), 3.into()).sign(), Some(Ordering::Less));
/// assert_eq!(0.0f64.sign(), Some(Ordering::Equal));
/// assert_eq!(f64::NAN.sign(), None);
/// ```
pub trait MaybeSigned: Coeff {
    /// `Some(ordering against zero)` where the sign is known; `None` where it
    /// cannot be decided (a symbolic non-constant value, or NaN).
    ///
    /// For floats the sign is that of the double as it stands, with no
    /// tolerance: `-0.0` is `Equal` (IEEE `-0 = 0`), and a rounding residue
    /// such as `0.1 + 0.2 - 0.3 = 2^-54` is `Greater`; exact kinds give the
    /// true sign.
    ///
    /// ```
    /// use std::cmp::Ordering;
    /// use zplane_poly::{q, MaybeSigned};
    /// assert_eq!((q("0.1")? + q("0.2")? - q("0.3")?).sign(), Some(Ordering::Equal));
    /// assert_eq!((0.1f64 + 0.2 - 0.3).sign(), Some(Ordering::Greater));
    /// assert_eq!((-0.0f64).sign(), Some(Ordering::Equal));
    /// assert_eq!(f64::NAN.sign(), None);
    /// # Ok::<(), zplane_poly::ParseError>(())
    /// ```
    fn sign(&self) -> Option<Ordering>;
}

/// A coefficient with a real magnitude, for tolerance-explicit decisions.
///
/// ```
/// use num_complex::Complex64;
/// use zplane_poly::{Approx, Q, Tol};
/// // |3 + 4j| = 5.
/// assert_eq!(Complex64::new(3.0, 4.0).magnitude(), 5.0);
/// // 1e-20 is zero within 1000 ε of a unit scale; an exact 1e-20 is not.
/// assert!(1e-20f64.is_zero_within(Tol::default(), 1.0));
/// let tiny = Q::new(1.into(), zplane_poly::BigInt::from(10).pow(20));
/// assert!(!tiny.is_zero_within(Tol::default(), 1.0));
/// ```
pub trait Approx: Coeff {
    /// The magnitude `|a|` as `f64` (for `Q` the nearest double, for
    /// complex values the modulus).
    ///
    /// ```
    /// use num_complex::Complex64;
    /// use zplane_poly::{Approx, Q};
    /// // |-3/4| = 0.75, |3 - 4j| = 5.
    /// assert_eq!(Q::new((-3).into(), 4.into()).magnitude(), 0.75);
    /// assert_eq!(Complex64::new(3.0, -4.0).magnitude(), 5.0);
    /// assert_eq!((-2.5f64).magnitude(), 2.5);
    /// ```
    fn magnitude(&self) -> f64;
    /// Whether `|a| <= tol.abs` or `|a| <= tol.rel * scale`. Exact kinds answer
    /// [`Coeff::is_zero`] and ignore the tolerance.
    ///
    /// The residue `0.1 + 0.2 - 0.3 = 2^-54 ≈ 5.6e-17` of doubles is zero
    /// within the default `1000 ε ≈ 2.2e-13` at the scale `0.3` of the terms;
    /// an exact `10^-20` is not zero, whatever the tolerance.
    ///
    /// ```
    /// use zplane_poly::{Approx, BigInt, Q, Tol};
    /// assert!((0.1f64 + 0.2 - 0.3).is_zero_within(Tol::default(), 0.3));
    /// assert!(!(0.1f64 + 0.2 - 0.3).is_zero_within(Tol::exact(), 0.3));
    /// let tiny = Q::new(1.into(), BigInt::from(10).pow(20));
    /// assert!(!tiny.is_zero_within(Tol::rel(1.0), 1.0));
    /// ```
    fn is_zero_within(&self, tol: Tol, scale: f64) -> bool {
        if Self::EXACT {
            return self.is_zero();
        }
        let m = self.magnitude();
        m <= tol.abs || m <= tol.rel * scale
    }
}

/// An explicit tolerance: a value `a` counts as zero when `|a| <= abs` or
/// `|a| <= rel * scale`, the scale being stated by each call that takes it
/// (usually the largest coefficient magnitude involved).
///
/// # Examples
/// ```
/// use zplane_poly::Tol;
/// let t = Tol::eps_times(64.0);
/// assert_eq!(t.rel, 64.0 * f64::EPSILON);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tol {
    /// Absolute threshold.
    pub abs: f64,
    /// Threshold relative to the call's stated scale.
    pub rel: f64,
}

impl Tol {
    /// `n` times machine epsilon, for both the absolute and the relative part.
    ///
    /// ```
    /// use zplane_poly::Tol;
    /// let t = Tol::eps_times(2.0);
    /// assert_eq!((t.abs, t.rel), (2.0 * f64::EPSILON, 2.0 * f64::EPSILON));
    /// ```
    #[must_use]
    pub fn eps_times(n: f64) -> Self {
        Tol { abs: n * f64::EPSILON, rel: n * f64::EPSILON }
    }
    /// A purely relative tolerance.
    ///
    /// ```
    /// use zplane_poly::{Approx, Tol};
    /// let t = Tol::rel(1e-6);
    /// assert_eq!(t.abs, 0.0);
    /// // 1e-7 against a scale of 1 is zero; against a scale of 0.01 it is not.
    /// assert!(1e-7f64.is_zero_within(t, 1.0));
    /// assert!(!1e-7f64.is_zero_within(t, 0.01));
    /// ```
    #[must_use]
    pub fn rel(rel: f64) -> Self {
        Tol { abs: 0.0, rel }
    }
    /// Exact zero only.
    ///
    /// ```
    /// use zplane_poly::{Approx, Tol};
    /// assert!(0.0f64.is_zero_within(Tol::exact(), 1.0));
    /// assert!(!f64::MIN_POSITIVE.is_zero_within(Tol::exact(), 1.0));
    /// ```
    #[must_use]
    pub fn exact() -> Self {
        Tol { abs: 0.0, rel: 0.0 }
    }
}

impl Default for Tol {
    /// `1000 ε`, relative and absolute.
    fn default() -> Self {
        Tol::eps_times(1000.0)
    }
}

// ---------------------------------------------------------------- f64

impl Coeff for f64 {
    const EXACT: bool = false;
    fn zero() -> Self {
        0.0
    }
    fn one() -> Self {
        1.0
    }
    fn is_zero(&self) -> bool {
        *self == 0.0
    }
    fn from_i64(n: i64) -> Self {
        n as f64
    }
    fn from_q(q: &Q) -> Self {
        q_to_f64(q)
    }
    /// Through the one number formatter, as in a polynomial:
    /// [`format_real`](crate::expr::format_real) with the formatter's
    /// precision as decimal places, scientific below `1e-4` and from `1e16`.
    ///
    /// ```
    /// use zplane_poly::Coeff;
    /// struct Plain(f64);
    /// impl std::fmt::Display for Plain {
    ///     fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
    ///         self.0.fmt_plain(f)
    ///     }
    /// }
    /// assert_eq!(Plain(-2.4).to_string(), "-2.4");
    /// assert_eq!(Plain(1e-7).to_string(), "1e-7");
    /// assert_eq!(format!("{:.3}", Plain(2.0f64.sqrt())), "1.414");
    /// ```
    fn fmt_plain(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        crate::fmt::write_tree(&self.to_expr(), f, false)
    }
    fn fmt_latex(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        crate::fmt::write_tree(&self.to_expr(), f, true)
    }
    fn to_expr(&self) -> Expr {
        Expr::real(*self)
    }
    fn apply_function(name: &str, x: &Self) -> Option<Self> {
        Some(match name {
            "exp" => x.exp(),
            "sin" => x.sin(),
            "cos" => x.cos(),
            "ln" => x.ln(),
            "sqrt" => x.sqrt(),
            _ => return None,
        })
    }
    fn is_negative_display(&self) -> bool {
        self.is_sign_negative() && *self != 0.0
    }
    fn as_f64(&self) -> Option<f64> {
        Some(*self)
    }
}
impl FieldCoeff for f64 {}
impl ToComplex for f64 {
    fn to_complex(&self) -> Complex64 {
        Complex64::new(*self, 0.0)
    }
}
impl MaybeSigned for f64 {
    fn sign(&self) -> Option<Ordering> {
        self.partial_cmp(&0.0)
    }
}
impl Approx for f64 {
    fn magnitude(&self) -> f64 {
        self.abs()
    }
}

// ---------------------------------------------------------------- Complex64

impl Coeff for Complex64 {
    const EXACT: bool = false;
    fn zero() -> Self {
        Complex64::new(0.0, 0.0)
    }
    fn one() -> Self {
        Complex64::new(1.0, 0.0)
    }
    fn is_zero(&self) -> bool {
        self.re == 0.0 && self.im == 0.0
    }
    fn from_i64(n: i64) -> Self {
        Complex64::new(n as f64, 0.0)
    }
    fn from_q(q: &Q) -> Self {
        Complex64::new(q_to_f64(q), 0.0)
    }
    /// Through the one number formatter, as in a polynomial (`0.2 + 0.4j`,
    /// `-0.5j`; see the `f64` implementation).
    fn fmt_plain(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        crate::fmt::write_tree(&self.to_expr(), f, false)
    }
    fn fmt_latex(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        crate::fmt::write_tree(&self.to_expr(), f, true)
    }
    fn is_negative_display(&self) -> bool {
        (self.im == 0.0 && self.re < 0.0) || (self.re == 0.0 && self.im < 0.0)
    }
    /// The complex node in its spaced style
    /// ([`ComplexStyle::Spaced`](crate::expr::ComplexStyle::Spaced)):
    /// `0.2 + 0.4j`, a lone real or imaginary part alone (`0.5j`, `1j`).
    ///
    /// ```
    /// use num_complex::Complex64;
    /// use zplane_poly::Coeff;
    /// use zplane_poly::expr::NumFormat;
    /// let f = NumFormat::default();
    /// assert_eq!(Complex64::new(0.2, -0.4).to_expr().text(&f), "0.2 - 0.4j");
    /// assert_eq!(Complex64::new(0.0, 1.0).to_expr().text(&f), "1j");
    /// assert_eq!(Complex64::new(-2.0, 0.0).to_expr().text(&f), "-2");
    /// ```
    fn to_expr(&self) -> Expr {
        Expr::complex_with(self.re, self.im, crate::expr::ComplexStyle::Spaced)
    }
}
impl FieldCoeff for Complex64 {}
impl ToComplex for Complex64 {
    fn to_complex(&self) -> Complex64 {
        *self
    }
}
impl Approx for Complex64 {
    fn magnitude(&self) -> f64 {
        self.norm()
    }
}

// ---------------------------------------------------------------- Q

impl Coeff for Q {
    const EXACT: bool = true;
    fn zero() -> Self {
        Zero::zero()
    }
    fn one() -> Self {
        One::one()
    }
    fn is_zero(&self) -> bool {
        Zero::is_zero(self)
    }
    fn is_one(&self) -> bool {
        One::is_one(self)
    }
    fn from_i64(n: i64) -> Self {
        Q::from_integer(BigInt::from(n))
    }
    /// Exact values only: `exp(0) = cos(0) = 1`, `sin(0) = ln(1) = 0`, and
    /// square roots of squares of rationals.
    fn apply_function(name: &str, x: &Self) -> Option<Self> {
        match name {
            "exp" | "cos" if Zero::is_zero(x) => Some(One::one()),
            "sin" if Zero::is_zero(x) => Some(Zero::zero()),
            "ln" if One::is_one(x) => Some(Zero::zero()),
            "sqrt" if !x.is_negative() => {
                let (n, d) = (x.numer().sqrt(), x.denom().sqrt());
                (&n * &n == *x.numer() && &d * &d == *x.denom()).then(|| Q::new(n, d))
            }
            _ => None,
        }
    }
    fn from_q(q: &Q) -> Self {
        q.clone()
    }
    /// Exactly (`0.368`, `171/395`, `\frac{171}{395}`), or rounded to
    /// the formatter's precision, through the one number formatter.
    fn fmt_plain(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        crate::fmt::write_tree(&self.to_expr(), f, false)
    }
    fn fmt_latex(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        crate::fmt::write_tree(&self.to_expr(), f, true)
    }
    fn is_negative_display(&self) -> bool {
        self.is_negative()
    }
    fn to_expr(&self) -> Expr {
        Expr::exact(self.clone())
    }
    fn as_rational(&self) -> Option<&Q> {
        Some(self)
    }
    fn from_rational(q: Q) -> Option<Self> {
        Some(q)
    }
    fn as_rationals(v: &[Self]) -> Option<Cow<'_, [Q]>> {
        Some(Cow::Borrowed(v))
    }
    fn as_rational_poly(p: &Poly<Self>) -> Option<Cow<'_, Poly<Q>>> {
        Some(Cow::Borrowed(p))
    }
}
impl FieldCoeff for Q {
    fn inv(&self) -> Self {
        self.recip()
    }
}
impl ToComplex for Q {
    fn to_complex(&self) -> Complex64 {
        Complex64::new(q_to_f64(self), 0.0)
    }
    fn exact_real(&self) -> Option<Q> {
        Some(self.clone())
    }
}
impl MaybeSigned for Q {
    fn sign(&self) -> Option<Ordering> {
        Some(if self.is_negative() {
            Ordering::Less
        } else if Zero::is_zero(self) {
            Ordering::Equal
        } else {
            Ordering::Greater
        })
    }
}
impl Approx for Q {
    fn magnitude(&self) -> f64 {
        q_to_f64(self).abs()
    }
}

// ---------------------------------------------------------------- helpers

/// `a / b` for complex floats without the overflow and underflow of
/// `|b|^2`: num-complex's `/` divides by `b.norm_sqr()`, which is `0` for
/// `|b| < 1.5e-154` (giving NaN) and `inf` for `|b| > 1.3e154` (giving 0).
/// Here `a/b = (a/|b|) · (conj(b)/|b|)` with `|b|` by `hypot`: the second
/// factor has modulus 1, so the result overflows or underflows only when
/// `|a/b|` itself is outside the `f64` range. Accurate to a few ulps
/// (two real divisions, one complex product). `b = 0` gives NaN.
///
/// # Examples
/// ```
/// use zplane_poly::Complex64;
/// use zplane_poly::coeff::complex_div;
/// let one = Complex64::new(1.0, 0.0);
/// // 1/1e-300 = 1e300 to a few ulps; num-complex's `/` is not finite here.
/// let big = complex_div(one, Complex64::new(1e-300, 0.0));
/// assert!((big.re / 1e300 - 1.0).abs() < 4.0 * f64::EPSILON && big.im == 0.0);
/// assert!(!(one / Complex64::new(1e-300, 0.0)).re.is_finite());
/// // (1 + 2i)/(3 + 4i) = (11 + 2i)/25.
/// let q = complex_div(Complex64::new(1.0, 2.0), Complex64::new(3.0, 4.0));
/// assert!((q - Complex64::new(0.44, 0.08)).norm() < 1e-16);
/// ```
#[must_use]
pub fn complex_div(a: Complex64, b: Complex64) -> Complex64 {
    let n = b.norm();
    let u = Complex64::new(b.re / n, -b.im / n);
    Complex64::new(a.re / n, a.im / n) * u
}

/// Converts an exact rational to the nearest `f64`, correctly rounded (ties
/// to even), also for huge and tiny values where a plain numerator /
/// denominator division would overflow: the quotient is formed in integers
/// with 55 significant bits and a sticky bit for the remainder, then rounded
/// once (to fewer bits where the result is subnormal). Out of range gives
/// `±inf` or `±0`.
///
/// # Examples
/// ```
/// use zplane_poly::{coeff::q_to_f64, Q};
/// use num_bigint::BigInt;
/// assert_eq!(q_to_f64(&Q::new(BigInt::from(46), BigInt::from(125))), 0.368);
/// // 10^400 / 10^399 = 10, though neither part is an f64.
/// let big = Q::new(BigInt::from(10).pow(400) + 1, BigInt::from(10).pow(399));
/// assert_eq!(q_to_f64(&big), 10.0);
/// ```
#[must_use]
pub fn q_to_f64(q: &Q) -> f64 {
    const EXACT: u64 = 1 << 53;
    if let (Some(n), Some(d)) = (q.numer().to_i64(), q.denom().to_u64()) {
        if n.unsigned_abs() <= EXACT && d <= EXACT {
            // Both exact in f64: IEEE division rounds correctly.
            return n as f64 / d as f64;
        }
    }
    if Zero::is_zero(q) {
        return 0.0;
    }
    let neg = q.is_negative();
    let (n, d) = (q.numer().magnitude(), q.denom().magnitude());
    // n / d = m 2^-k with m of 55..56 bits.
    let k = 55 + d.bits() as i64 - n.bits() as i64;
    let (num, den) =
        if k >= 0 { (n << k as usize, d.clone()) } else { (n.clone(), d << (-k) as usize) };
    let (m, rem) = num_integer::Integer::div_rem(&num, &den);
    let mut m = m.to_u64().unwrap_or(u64::MAX);
    if !rem.is_zero() {
        m |= 1;
    }
    let v = round_scaled(m, -k);
    if neg { -v } else { v }
}

/// `m 2^e` rounded once to the nearest `f64` (ties to even); `m < 2^63`.
fn round_scaled(m: u64, e: i64) -> f64 {
    let bits = 64 - i64::from(m.leading_zeros());
    // Exponent of the leading bit of the result.
    let top = e + bits - 1;
    if top > 1023 {
        return f64::INFINITY;
    }
    // Significant bits available: 53, fewer for subnormals.
    let prec = if top >= -1022 { 53 } else { 53 - (-1022 - top) };
    if prec <= 0 {
        // Below half the smallest subnormal, or rounding to it.
        return if prec == 0 && m > (1u64 << (bits - 1)) { f64::from_bits(1) } else { 0.0 };
    }
    let drop = (bits - prec).max(0) as u32;
    let mut r = m >> drop;
    if drop > 0 {
        let rest = m & ((1u64 << drop) - 1);
        let half = 1u64 << (drop - 1);
        if rest > half || rest == half && r & 1 == 1 {
            r += 1;
        }
    }
    // r 2^(e + drop), exact: r has at most 54 bits and the scaling is split
    // in two powers of two that are each representable.
    let s = e + i64::from(drop);
    let h = s / 2;
    (r as f64) * 2f64.powi(h as i32) * 2f64.powi((s - h) as i32)
}

/// Converts a finite `f64` to the exact rational it represents (every finite
/// double is a dyadic rational). Returns `None` for NaN and infinities.
///
/// # Examples
/// ```
/// use zplane_poly::coeff::f64_to_q;
/// assert_eq!(f64_to_q(0.5).unwrap().to_string(), "1/2");
/// ```
#[must_use]
pub fn f64_to_q(x: f64) -> Option<Q> {
    Q::from_float(x)
}

/// The exact value as a finite decimal (`-12/5` → `-2.4`), when its
/// denominator has no prime factors but 2 and 5; `None` otherwise.
///
/// # Examples
/// ```
/// use zplane_poly::{coeff::q_to_decimal, Q};
/// use num_bigint::BigInt;
/// let q = Q::new(BigInt::from(-12), BigInt::from(5));
/// assert_eq!(q_to_decimal(&q).as_deref(), Some("-2.4"));
/// assert_eq!(q_to_decimal(&Q::new(BigInt::from(1), BigInt::from(3))), None);
/// ```
#[must_use]
pub fn q_to_decimal(q: &Q) -> Option<String> {
    // Decimals with more than MAX_DIGITS digits read worse than the fraction,
    // so at most MAX_DIGITS factors 2 and 5 are divided out before giving up
    // (a huge denominator is not divided thousands of times).
    const MAX_DIGITS: u32 = 12;
    let mut d = q.denom().clone();
    let e2 = d.trailing_zeros().unwrap_or(0) as u32;
    if e2 > MAX_DIGITS {
        return None;
    }
    d >>= e2 as usize;
    let five = BigInt::from(5);
    let ten = BigInt::from(10);
    let mut e5 = 0u32;
    while (&d % &five).is_zero() {
        if e5 == MAX_DIGITS {
            return None;
        }
        d /= &five;
        e5 += 1;
    }
    if !d.is_one() {
        return None;
    }
    let digits = e2.max(e5);
    let scaled = q * Q::from_integer(ten.pow(digits));
    let n = scaled.to_integer();
    let neg = n.is_negative();
    let s = n.abs().to_string();
    let body = if digits == 0 {
        s
    } else {
        let digits = digits as usize;
        let padded = if s.len() <= digits {
            format!("{}{}", "0".repeat(digits + 1 - s.len()), s)
        } else {
            s
        };
        let (int, frac) = padded.split_at(padded.len() - digits);
        format!("{int}.{frac}")
    };
    Some(if neg { format!("-{body}") } else { body })
}

/// The plain form of an exact rational: a decimal when finite, else `p/q`.
///
/// # Examples
/// ```
/// use zplane_poly::{coeff::q_to_string, Q};
/// use num_bigint::BigInt;
/// assert_eq!(q_to_string(&Q::new(BigInt::from(46), BigInt::from(125))), "0.368");
/// assert_eq!(q_to_string(&Q::new(BigInt::from(171), BigInt::from(395))), "171/395");
/// ```
#[must_use]
pub fn q_to_string(q: &Q) -> String {
    q_to_decimal(q).unwrap_or_else(|| format!("{}/{}", q.numer(), q.denom()))
}
