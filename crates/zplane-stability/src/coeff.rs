//! The coefficient kinds the stability tables run over, and how each decides a sign.
//!
//! A table is computed over a *working* kind ([`WorkCoeff`]) chosen by the
//! input kind ([`StabCoeff`]): exact rationals work as themselves; `f64`
//! works as [`F64e`], a float that carries a running bound on its rounding
//! error, so that a sign within rounding of zero is reported as such instead
//! of guessed; symbolic coefficients (in `zplane-sym`) cannot decide the sign
//! of a non-constant entry and report that too.
//!
//! Rows may be scaled by a *positive* factor without changing anything the
//! criteria read (signs of first elements, comparisons of magnitudes, sign
//! changes); [`WorkCoeff::normalise_row`] is that scaling: exact rows become
//! primitive integer rows, float rows are scaled by a power of two (exact).

use std::cmp::Ordering;
use std::fmt;
use std::ops::{Add, Div, Mul, Neg, Sub};

use num_traits::{One, Signed, Zero};
use zplane_poly::{Coeff, FieldCoeff, Q, coeff::q_to_f64};
use zplane_sym::RatFn;

/// What can be said about the sign of a table entry or a criterion.
///
/// # Examples
/// An exact entry is decided exactly; `0.1 + 0.2 - 0.3` in floats is
/// `5.55e-17` (IEEE 754 rounding), inside its error bound, so it is not
/// decided; a symbolic entry `K - 1` depends on `K`.
/// ```
/// use zplane_poly::{Coeff, Q};
/// use zplane_stability::{Decision, F64e, WorkCoeff};
/// use zplane_sym::parse_ratfn;
/// assert_eq!(Q::from_i64(0).decide(), Decision::Zero);
/// let f = F64e::exact(0.1) + F64e::exact(0.2) - F64e::exact(0.3);
/// assert_eq!(f.decide(), Decision::WithinRounding);
/// let k = parse_ratfn("K - 1", &["K"]).unwrap();
/// assert_eq!(k.decide(), Decision::DependsOnParameters);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Decision {
    /// Certainly positive.
    Positive,
    /// Exactly zero.
    Zero,
    /// Certainly negative.
    Negative,
    /// A float within its rounding-error bound of zero: floating point cannot settle it.
    WithinRounding,
    /// Depends on the value of a parameter (symbolic entries).
    DependsOnParameters,
}

impl Decision {
    /// The decision for a known ordering against zero.
    ///
    /// # Examples
    /// ```
    /// use std::cmp::Ordering;
    /// use zplane_stability::Decision;
    /// assert_eq!(Decision::from_ordering(Ordering::Less), Decision::Negative);
    /// assert_eq!(Decision::from_ordering(Ordering::Equal), Decision::Zero);
    /// assert_eq!(Decision::from_ordering(Ordering::Greater), Decision::Positive);
    /// ```
    #[must_use]
    pub fn from_ordering(o: Ordering) -> Self {
        match o {
            Ordering::Less => Decision::Negative,
            Ordering::Equal => Decision::Zero,
            Ordering::Greater => Decision::Positive,
        }
    }

    /// The ordering against zero where it is known: the inverse of
    /// [`from_ordering`](Self::from_ordering), `None` for an undecided sign.
    ///
    /// # Examples
    /// ```
    /// use std::cmp::Ordering;
    /// use zplane_stability::Decision;
    /// assert_eq!(Decision::Negative.ordering(), Some(Ordering::Less));
    /// assert_eq!(Decision::WithinRounding.ordering(), None);
    /// assert_eq!(Decision::DependsOnParameters.ordering(), None);
    /// ```
    #[must_use]
    pub fn ordering(self) -> Option<Ordering> {
        match self {
            Decision::Positive => Some(Ordering::Greater),
            Decision::Zero => Some(Ordering::Equal),
            Decision::Negative => Some(Ordering::Less),
            _ => None,
        }
    }
}

/// The kind of arithmetic a coefficient type brings to a table.
///
/// # Examples
/// ```
/// use zplane_poly::Q;
/// use zplane_stability::{Kind, StabCoeff};
/// use zplane_sym::RatFn;
/// assert_eq!(<Q as StabCoeff>::KIND, Kind::Exact);
/// assert_eq!(<f64 as StabCoeff>::KIND, Kind::Float);
/// assert_eq!(<RatFn as StabCoeff>::KIND, Kind::Symbolic);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Exact rationals: every decision is exact.
    Exact,
    /// Floating point: decisions carry a rounding-error bound.
    Float,
    /// Symbolic rational functions of parameters: results are conditions.
    Symbolic,
}

/// A coefficient kind the tables compute with.
///
/// # Laws
/// ```text
/// normalise_row multiplies the whole row by one positive factor;
/// decide() is Positive/Negative/Zero only when that is certain.
/// ```
///
/// # Examples
/// ```
/// use zplane_stability::{Decision, WorkCoeff};
/// use zplane_poly::{Coeff, Q};
/// assert_eq!(Q::from_i64(-3).decide(), Decision::Negative);
/// ```
pub trait WorkCoeff: FieldCoeff {
    /// The sign of the value, as far as it can be known.
    ///
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_stability::{Decision, F64e, WorkCoeff};
    /// assert_eq!(Q::new((-3).into(), 4.into()).decide(), Decision::Negative);
    /// assert_eq!(F64e::exact(0.5).decide(), Decision::Positive);
    /// // 0 ± 1e-20: the true value may have either sign.
    /// assert_eq!(F64e { v: 0.0, e: 1e-20 }.decide(), Decision::WithinRounding);
    /// ```
    fn decide(&self) -> Decision;
    /// Scales a row by a positive factor to keep its entries small (no-op by default).
    ///
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_stability::{F64e, WorkCoeff};
    /// // 3/4, -3/2, 0 times 4/3 (by hand): the primitive integer row 1, -2, 0.
    /// let mut row = [Q::new(3.into(), 4.into()), Q::new((-3).into(), 2.into()), Q::from_integer(0.into())];
    /// Q::normalise_row(&mut row);
    /// assert_eq!(row.map(|x| x.to_string()), ["1", "-2", "0"]);
    /// // 48, -3 times 2^-5 (exact): 1.5, -0.09375.
    /// let mut row = [F64e::exact(48.0), F64e::exact(-3.0)];
    /// F64e::normalise_row(&mut row);
    /// assert_eq!((row[0].v, row[1].v), (1.5, -0.09375));
    /// ```
    fn normalise_row(_row: &mut [Self]) {}
    /// The value as `f64`, where the entry is numeric.
    ///
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_stability::WorkCoeff;
    /// use zplane_sym::parse_ratfn;
    /// assert_eq!(Q::new(1.into(), 4.into()).value(), Some(0.25));
    /// assert_eq!(parse_ratfn("K", &["K"]).unwrap().value(), None);
    /// ```
    fn value(&self) -> Option<f64>;
    /// The plain-text form (exact values exactly: terminating decimals as
    /// decimals, `0.368`, the others as fractions, `-7/3`).
    ///
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_stability::WorkCoeff;
    /// assert_eq!(Q::new(46.into(), 125.into()).text(), "0.368");
    /// assert_eq!(Q::new((-7).into(), 3.into()).text(), "-7/3");
    /// assert_eq!(Q::from_integer(12.into()).text(), "12");
    /// ```
    fn text(&self) -> String;
    /// The LaTeX form.
    ///
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_stability::WorkCoeff;
    /// assert_eq!(Q::new((-7).into(), 3.into()).latex(), "-\\frac{7}{3}");
    /// assert_eq!(Q::new(1.into(), 4.into()).latex(), "0.25");
    /// ```
    fn latex(&self) -> String;
    /// Whether the value is too long to show in a textbook table (more than
    /// [`LARGE_ENTRY_BITS`] bits of numerator and denominator for exact
    /// rationals, total degree above [`LARGE_ENTRY_DEGREE`] for symbolic
    /// entries; never for floats). Tables whose unscaled entries grow that
    /// long are shown with scaled rows instead.
    ///
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_stability::{F64e, WorkCoeff};
    /// // 2^600 has 601 bits (and denominator 1, one bit), beyond 512.
    /// let big = Q::from_integer(num_bigint::BigInt::from(2).pow(600));
    /// assert!(big.is_large());
    /// assert!(!Q::from_integer(7.into()).is_large());
    /// assert!(!F64e::exact(1e300).is_large());
    /// ```
    fn is_large(&self) -> bool {
        false
    }
    /// `(r0 q1 - q0 r1) / r0`, an entry of the next unscaled Routh row from
    /// the first entries `q0`, `r0` and the entries `q1`, `r1` of the two rows
    /// above. Exact rationals override it to reduce once (by Lehmer's gcd)
    /// instead of after each of the four operations.
    ///
    /// ```
    /// use zplane_poly::{Coeff, Q};
    /// use zplane_stability::WorkCoeff;
    /// // Rows `1 3` and `2 4`: the next entry is (2·3 - 1·4)/2 = 1.
    /// let q = Q::from_i64;
    /// assert_eq!(Q::routh_entry(&q(2), &q(1), &q(3), &q(4)), q(1));
    /// ```
    #[must_use]
    fn routh_entry(r0: &Self, q0: &Self, q1: &Self, r1: &Self) -> Self {
        (r0.clone() * q1.clone() - q0.clone() * r1.clone()) / r0.clone()
    }
    /// Whether scaled Jury rows divide by an earlier first entry (the
    /// fraction-free recursion, see [`crate::jury`]): for symbolic entries,
    /// whose degrees in the parameters would otherwise double at every level
    /// (no positive scale factor of a rational function is known to exist).
    ///
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_stability::{F64e, WorkCoeff};
    /// assert!(zplane_sym::RatFn::DIVIDES_ROWS);
    /// assert!(!Q::DIVIDES_ROWS && !F64e::DIVIDES_ROWS);
    /// ```
    const DIVIDES_ROWS: bool = false;

    /// The exact rational a numeric entry denotes: rationals and integers
    /// exactly, a float its computed value (every finite double is a binary
    /// rational; the error bound is dropped); `None` for symbolic and series
    /// entries and non-finite floats (the default). The Routh table reads a
    /// numeric table with a zero first element through it, to count the
    /// roots from the limit tables.
    ///
    /// ```
    /// use zplane_poly::{Coeff, Q};
    /// use zplane_stability::{F64e, WorkCoeff};
    /// assert_eq!(F64e::exact(0.5).exact_value(), Some(Q::new(1.into(), 2.into())));
    /// assert_eq!(Q::from_i64(3).exact_value(), Some(Q::from_i64(3)));
    /// ```
    fn exact_value(&self) -> Option<Q> {
        None
    }

    /// The values as rational functions of parameters, for the symbolic
    /// working kind (`RatFn`: the row itself, borrowed), so that the Jury
    /// array of a polynomial in one parameter runs in integer polynomials
    /// ([`crate::jury`]); `None` by default. A kind that answers must also
    /// implement [`from_ratfn`](Self::from_ratfn).
    ///
    /// ```
    /// use zplane_poly::{Coeff, Q};
    /// use zplane_stability::WorkCoeff;
    /// use zplane_sym::parse_ratfn;
    /// let k = [parse_ratfn("K + 1", &["K"]).unwrap()];
    /// assert!(zplane_sym::RatFn::as_ratfns(&k).is_some());
    /// assert!(Q::as_ratfns(&[Q::from_i64(1)]).is_none());
    /// ```
    fn as_ratfns(v: &[Self]) -> Option<&[RatFn]> {
        let _ = v;
        None
    }

    /// A rational function as a value of this kind, for the kinds whose
    /// [`as_ratfns`](Self::as_ratfns) answers (`RatFn`: `r` itself); `None`
    /// by default.
    ///
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_stability::WorkCoeff;
    /// use zplane_sym::{RatFn, parse_ratfn};
    /// let k = parse_ratfn("K + 1", &["K"]).unwrap();
    /// assert_eq!(RatFn::from_ratfn(k.clone()), Some(k.clone()));
    /// assert_eq!(Q::from_ratfn(k), None);
    /// ```
    fn from_ratfn(r: RatFn) -> Option<Self> {
        let _ = r;
        None
    }
}

/// The total degree (numerator plus denominator) past which a symbolic table
/// entry counts as large ([`WorkCoeff::is_large`]): the unscaled Jury array of
/// a polynomial linear in `K` has entries of degree `2^j` at level `j`, the
/// fraction-free one of degree `2j`.
///
/// # Examples
/// ```
/// use zplane_stability::{LARGE_ENTRY_DEGREE, WorkCoeff};
/// use zplane_sym::parse_ratfn;
/// let k = parse_ratfn("K^5 + 1", &["K"]).unwrap();
/// assert!(LARGE_ENTRY_DEGREE < 5 && k.is_large());
/// ```
pub const LARGE_ENTRY_DEGREE: u32 = 4;

/// The size (bits of numerator plus denominator) past which an exact table
/// entry is shown from scaled rows: the textbook's unscaled 2×2 determinants
/// double in length at every row, and entries of hundreds of digits neither
/// read well nor compute fast.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::{jury, WorkCoeff, LARGE_ENTRY_BITS};
/// // Roots 1 - 10^-12 and -1/3 ± j/7: the determinants outgrow the limit.
/// let p: Poly<Q> = "(z - 0.999999999999)(z^2 + 2/3 z + 58/441)".parse().unwrap();
/// let j = jury(&p).unwrap();
/// assert!(LARGE_ENTRY_BITS >= 256);
/// assert!(!Q::from_integer(7.into()).is_large());
/// assert!(j.levels().iter().skip(1).flatten().all(|x| !x.is_large()));
/// ```
pub const LARGE_ENTRY_BITS: u64 = 512;

/// An input coefficient kind: how it maps to the kind the tables compute with.
///
/// Implemented for [`Q`] (exact), `f64` (floats with error bounds, [`F64e`])
/// and, in the symbolic module, for `zplane_sym::RatFn`.
///
/// # Examples
/// `0.1` as `f64` is the binary rational `3602879701896397 / 2^55` (IEEE 754
/// round to nearest; `fractions.Fraction(0.1)` in Python gives the same).
/// ```
/// use zplane_poly::Q;
/// use zplane_stability::{F64e, StabCoeff};
/// let w: F64e = 0.1f64.to_work();
/// assert_eq!((w.v, w.e), (0.1, 0.0));
/// assert_eq!(f64::from_work(&w), 0.1);
/// let exact = Q::new(3602879701896397u64.into(), (1u64 << 55).into());
/// assert_eq!(0.1f64.to_exact(), Some(exact));
/// assert_eq!(f64::NAN.to_exact(), None);
/// ```
pub trait StabCoeff: FieldCoeff {
    /// The working kind: `Q` for `Q`, [`F64e`] for `f64`, `RatFn` for `RatFn`.
    ///
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_stability::{F64e, StabCoeff};
    /// let w: <f64 as StabCoeff>::Work = F64e::exact(1.0);
    /// let q: <Q as StabCoeff>::Work = Q::from_integer(1.into());
    /// assert_eq!((w.v, q.to_string().as_str()), (1.0, "1"));
    /// ```
    type Work: WorkCoeff;
    /// What kind of decisions this kind allows.
    ///
    /// ```
    /// use zplane_stability::{Kind, StabCoeff};
    /// assert_eq!(<f64 as StabCoeff>::KIND, Kind::Float);
    /// ```
    const KIND: Kind;
    /// The working value (a float starts with error bound zero).
    ///
    /// ```
    /// use zplane_stability::{F64e, StabCoeff};
    /// assert_eq!(0.25f64.to_work(), F64e { v: 0.25, e: 0.0 });
    /// ```
    fn to_work(&self) -> Self::Work;
    /// Back from the working value (drops error bounds).
    ///
    /// ```
    /// use zplane_stability::{F64e, StabCoeff};
    /// assert_eq!(f64::from_work(&F64e { v: 0.5, e: 1e-17 }), 0.5);
    /// ```
    fn from_work(w: &Self::Work) -> Self;
    /// The exact rational value of a numeric coefficient (every finite `f64`
    /// is a binary rational); `None` for symbolic or non-finite values.
    ///
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_stability::StabCoeff;
    /// use zplane_sym::parse_ratfn;
    /// assert_eq!(0.5f64.to_exact(), Some(Q::new(1.into(), 2.into())));
    /// assert_eq!(parse_ratfn("3/4", &["K"]).unwrap().to_exact(), Some(Q::new(3.into(), 4.into())));
    /// assert_eq!(parse_ratfn("K", &["K"]).unwrap().to_exact(), None);
    /// assert_eq!(f64::INFINITY.to_exact(), None);
    /// ```
    fn to_exact(&self) -> Option<Q>;
}

// ---------------------------------------------------------------- Q

impl WorkCoeff for Q {
    // q1 - q0 r1 / r0 with q0 = a/b, r1 = c/d, r0 = e/f, q1 = g/h:
    // (g b d e - h a c f) / (h b d e), reduced once.
    fn routh_entry(r0: &Self, q0: &Self, q1: &Self, r1: &Self) -> Self {
        let (a, b) = (q0.numer(), q0.denom());
        let (c, d) = (r1.numer(), r1.denom());
        let (e, f) = (r0.numer(), r0.denom());
        let (g, h) = (q1.numer(), q1.denom());
        let bde = b * d * e;
        let num = g * &bde - h * a * c * f;
        crate::gcd::reduced(num, h * bde)
    }

    fn is_large(&self) -> bool {
        self.numer().bits() + self.denom().bits() > LARGE_ENTRY_BITS
    }

    fn decide(&self) -> Decision {
        if Zero::is_zero(self) {
            Decision::Zero
        } else if self.is_negative() {
            Decision::Negative
        } else {
            Decision::Positive
        }
    }

    // Multiplying by lcm(denominators) / gcd(numerators) > 0 makes the row a
    // primitive integer row: sizes stay those of the determinants the
    // criteria are about, instead of doubling at every row.
    fn normalise_row(row: &mut [Self]) {
        if row.iter().all(|x| x.denom().is_one())
            && crate::gcd::content(row.iter().map(Q::numer)).is_one()
        {
            return;
        }
        let (ints, _) = crate::gcd::primitive_row(row);
        for (x, i) in row.iter_mut().zip(ints) {
            *x = Q::from_integer(i);
        }
    }

    fn value(&self) -> Option<f64> {
        Some(q_to_f64(self))
    }

    fn exact_value(&self) -> Option<Q> {
        Some(self.clone())
    }

    // Integers print directly (the decimal form of an integer is its digits).
    fn text(&self) -> String {
        if self.denom().is_one() {
            return self.numer().to_string();
        }
        zplane_poly::coeff::q_to_string(self)
    }

    fn latex(&self) -> String {
        if self.denom().is_one() {
            return self.numer().to_string();
        }
        if let Some(d) = zplane_poly::coeff::q_to_decimal(self) {
            return d;
        }
        let (n, d) = (self.numer(), self.denom());
        if n.is_negative() {
            format!("-\\frac{{{}}}{{{d}}}", -n)
        } else {
            format!("\\frac{{{n}}}{{{d}}}")
        }
    }
}

/// Implements [`StabCoeff`] for a kind that computes as itself (`Q`, and
/// `RatFn` in the symbolic module): the working value is the value, and
/// `$exact` (a function of `&$t`) gives its exact rational where it has one.
macro_rules! works_as_itself {
    ($t:ty, $kind:expr, $exact:expr) => {
        impl $crate::coeff::StabCoeff for $t {
            type Work = $t;
            const KIND: $crate::coeff::Kind = $kind;
            fn to_work(&self) -> $t {
                self.clone()
            }
            fn from_work(w: &$t) -> $t {
                w.clone()
            }
            fn to_exact(&self) -> Option<zplane_poly::Q> {
                $exact(self)
            }
        }
    };
}
pub(crate) use works_as_itself;

works_as_itself!(Q, Kind::Exact, |q: &Q| Some(q.clone()));

// ---------------------------------------------------------------- f64

/// A float with a bound on its accumulated rounding error: the true value of
/// the exact-arithmetic computation lies in `[v - e, v + e]`.
///
/// Inputs are taken as exact (`e = 0`); each operation adds the propagated
/// error of its operands and one rounding of its result.
///
/// # Accuracy
/// Running error analysis with unit `ε = 2^-52` per operation (twice the
/// unit roundoff, for the rounding of the bound itself), the second-order
/// term `|da db|` of products, and the smallest subnormal per product or
/// quotient for underflow; a sign is reported only when `|v| > 2e`.
/// Overflow gives an infinite value or bound, which decides nothing.
///
/// # Examples
/// ```
/// use zplane_stability::{F64e, Decision, WorkCoeff};
/// let a = F64e::exact(0.1);
/// let b = F64e::exact(0.2);
/// let c = (a + b) - F64e::exact(0.30000000000000004);
/// assert_eq!(c.decide(), Decision::WithinRounding);
/// assert_eq!(F64e::exact(0.5).decide(), Decision::Positive);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct F64e {
    /// The computed value.
    pub v: f64,
    /// The bound on its absolute error.
    pub e: f64,
}

const U: f64 = f64::EPSILON;
/// The absolute rounding error a product or quotient can have on underflow
/// (the smallest subnormal; sums and differences underflow exactly).
const ETA: f64 = f64::MIN_POSITIVE * f64::EPSILON;

/// The underflow term of a product or quotient `v`: none unless `v` is below
/// the normal range, and none when a zero operand made it exactly zero.
fn underflow(v: f64, zero_operand: bool) -> f64 {
    if v.abs() < f64::MIN_POSITIVE && !zero_operand { ETA } else { 0.0 }
}

impl F64e {
    /// An exactly known value: error bound zero.
    ///
    /// # Examples
    /// ```
    /// use zplane_stability::F64e;
    /// let x = F64e::exact(0.25);
    /// assert_eq!((x.v, x.e), (0.25, 0.0));
    /// ```
    #[must_use]
    pub fn exact(v: f64) -> Self {
        F64e { v, e: 0.0 }
    }
}

impl fmt::Display for F64e {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&self.v, f)
    }
}

// (a ± b): errors add, plus one rounding of the result.
impl Add for F64e {
    type Output = F64e;
    fn add(self, o: F64e) -> F64e {
        let v = self.v + o.v;
        F64e { v, e: self.e + o.e + U * v.abs() }
    }
}

impl Sub for F64e {
    type Output = F64e;
    fn sub(self, o: F64e) -> F64e {
        let v = self.v - o.v;
        F64e { v, e: self.e + o.e + U * v.abs() }
    }
}

// (a + da)(b + db) = ab + a db + b da + da db
impl Mul for F64e {
    type Output = F64e;
    fn mul(self, o: F64e) -> F64e {
        let v = self.v * o.v;
        let e = self.v.abs() * o.e
            + o.v.abs() * self.e
            + self.e * o.e
            + U * v.abs()
            + underflow(v, self.v == 0.0 || o.v == 0.0);
        F64e { v, e }
    }
}

// |a/b - (a+da)/(b+db)| <= (|da| + |a/b| |db|) / (|b| - |db|)
impl Div for F64e {
    type Output = F64e;
    fn div(self, o: F64e) -> F64e {
        let v = self.v / o.v;
        let den = o.v.abs() - o.e;
        let e = if den > 0.0 {
            (self.e + v.abs() * o.e) / den + U * v.abs() + underflow(v, self.v == 0.0)
        } else {
            f64::INFINITY
        };
        F64e { v, e }
    }
}

impl Neg for F64e {
    type Output = F64e;
    fn neg(self) -> F64e {
        F64e { v: -self.v, e: self.e }
    }
}

impl Coeff for F64e {
    const EXACT: bool = false;
    fn zero() -> Self {
        F64e::exact(0.0)
    }
    fn one() -> Self {
        F64e::exact(1.0)
    }
    fn is_zero(&self) -> bool {
        self.v == 0.0 && self.e == 0.0
    }
    fn from_i64(n: i64) -> Self {
        F64e::exact(n as f64)
    }
    fn from_q(q: &Q) -> Self {
        let v = q_to_f64(q);
        // One rounding unless the conversion was exact.
        let exact = Q::from_float(v).is_some_and(|x| &x == q);
        F64e { v, e: if exact { 0.0 } else { U * v.abs() } }
    }
    fn fmt_plain(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.v.fmt_plain(f)
    }
    fn fmt_latex(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.v.fmt_latex(f)
    }
    fn is_negative_display(&self) -> bool {
        self.v.is_negative_display()
    }
    /// The computed value as `f64` prints it (the one number formatter,
    /// [`Expr::real`](zplane_poly::expr::Expr::real)), so a polynomial's
    /// precision (`{:.3}`) applies; the error bound is not printed.
    fn to_expr(&self) -> zplane_poly::expr::Expr {
        self.v.to_expr()
    }
}

impl FieldCoeff for F64e {}

impl WorkCoeff for F64e {
    fn decide(&self) -> Decision {
        if !self.v.is_finite() || !self.e.is_finite() {
            return Decision::WithinRounding;
        }
        if self.v == 0.0 && self.e == 0.0 {
            return Decision::Zero;
        }
        if self.v.abs() <= 2.0 * self.e {
            return Decision::WithinRounding;
        }
        if self.v > 0.0 { Decision::Positive } else { Decision::Negative }
    }

    // Scaling by a power of two is exact, so the error bounds scale with it.
    fn normalise_row(row: &mut [Self]) {
        let m = row.iter().map(|x| x.v.abs()).fold(0.0, f64::max);
        if !(m.is_finite() && m > 0.0) {
            return;
        }
        let k = m.log2().floor() as i32;
        if k == 0 {
            return;
        }
        let s = 2f64.powi(-k);
        if !(s.is_finite() && s > 0.0) {
            return;
        }
        for x in row.iter_mut() {
            x.v *= s;
            x.e *= s;
        }
    }

    fn value(&self) -> Option<f64> {
        Some(self.v)
    }

    fn exact_value(&self) -> Option<Q> {
        Q::from_float(self.v)
    }

    fn text(&self) -> String {
        format!("{}", self.v)
    }

    /// The value as a polynomial constant prints in LaTeX
    /// (`Poly::constant(v).latex()`: the one number formatter, shortest
    /// round-trip digits, `0` for either zero), rendered from the number's
    /// tree alone: the criteria of every float table carry it, and the
    /// polynomial's tree around one number tripled the cost.
    fn latex(&self) -> String {
        if self.v == 0.0 {
            return "0".to_string();
        }
        zplane_poly::expr::Expr::real(self.v).latex(&zplane_poly::expr::NumFormat::default())
    }
}

impl StabCoeff for f64 {
    type Work = F64e;
    const KIND: Kind = Kind::Float;
    fn to_work(&self) -> F64e {
        F64e::exact(*self)
    }
    fn from_work(w: &F64e) -> f64 {
        w.v
    }
    fn to_exact(&self) -> Option<Q> {
        Q::from_float(*self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn f64e_polynomial_prints_with_the_formatter_precision() {
        // z^2 - (1/3) z + 2.5 with error bounds: printed as its values, to
        // three decimals under {:.3} (1/3 = 0.333..., 2.5 = 2.500), and in
        // full without a precision, exactly as the f64 polynomial prints.
        use zplane_poly::Poly;
        let v = [1.0, -1.0 / 3.0, 2.5];
        let p = Poly::from_descending(v.map(|x| F64e { v: x, e: 1e-17 }));
        assert_eq!(format!("{p:.3}"), "z^2 - 0.333z + 2.500");
        let f = Poly::from_descending(v);
        assert_eq!(format!("{p:.3}"), format!("{f:.3}"));
        assert_eq!(p.to_string(), f.to_string());
        assert_eq!(p.to_string(), "z^2 - 0.3333333333333333z + 2.5");
    }

    #[test]
    fn q_rows_become_primitive_integers() {
        let mut row =
            vec![Q::new(3.into(), 4.into()), Q::new((-3).into(), 2.into()), <Q as Zero>::zero()];
        Q::normalise_row(&mut row);
        assert_eq!(row.iter().map(|x| x.to_string()).collect::<Vec<_>>(), ["1", "-2", "0"]);
    }

    #[test]
    fn float_latex_is_the_polynomial_constants() {
        // By hand: 0.5 and -2.4 print as written, both zeros as 0.
        assert_eq!(F64e::exact(0.5).latex(), "0.5");
        assert_eq!(F64e::exact(-2.4).latex(), "-2.4");
        assert_eq!(F64e::exact(-0.0).latex(), "0");
        // The number's own tree prints what the constant polynomial's tree
        // printed before (integers, signs, the scientific ranges of the
        // formatter, subnormals, the extremes).
        let values = [
            0.0,
            1.0,
            -1.0,
            3.0,
            -7.25,
            0.1,
            1.0 / 3.0,
            -2.0f64.sqrt(),
            1e-4,
            9.99e-5,
            -7.3e-5,
            1e15,
            1e16,
            -1.5e16,
            1e20,
            6.02e23,
            5e-324,
            f64::MIN_POSITIVE,
            f64::MAX,
            -f64::MAX,
        ];
        for v in values {
            let via_poly = zplane_poly::Poly::constant(v).latex().to_string();
            assert_eq!(F64e::exact(v).latex(), via_poly, "{v:e}");
        }
    }

    #[test]
    fn float_error_bound_catches_cancellation() {
        // (1 + 2^-60) - 1 in floats is 0 but the bound is not: within rounding.
        let one = F64e::exact(1.0);
        let tiny = F64e::exact(2f64.powi(-60));
        let d = (one + tiny) - one;
        assert_eq!(d.decide(), Decision::WithinRounding);
        assert_eq!((one * one - F64e::exact(0.25)).decide(), Decision::Positive);
    }

    #[test]
    fn float_row_scaling_is_a_power_of_two() {
        let mut row = vec![F64e::exact(48.0), F64e::exact(-3.0)];
        F64e::normalise_row(&mut row);
        assert_eq!(row[0].v.to_bits(), 1.5f64.to_bits());
        assert_eq!(row[1].v.to_bits(), (-0.09375f64).to_bits());
    }
}
