//! [`AnyTf`]: one transfer-function value whose domain and coefficient kind
//! are known at run time — what a command line, a Python session or a
//! configuration file hands over.
//!
//! The typed [`Tf<D, C>`](crate::Tf) stays the API underneath: `AnyTf` picks
//! the typed operation that fits its domain (`s`, `z` or `w`) and its
//! coefficients, and owns every decision a caller would otherwise make —
//! in particular which route [`AnyTf::c2d`] takes (exact, symbolic or one of
//! the accurate numeric routes; see [`AnyTf::c2d`] for the rule and its
//! reasons).
//!
//! Coefficients are one of three kinds ([`CoeffKind`]):
//! * **exact** rationals ([`Q`]): decimal literals are exact, `0.368` is
//!   `46/125`;
//! * **symbolic**: rational functions of declared parameters ([`RatFn`]),
//!   `K/(s + a)`;
//! * **numeric** `f64`, with, where the computation was exact, the exact
//!   forms beside the values (coefficients such as `1 - exp(-1/10)`), and the
//!   poles where they are known better than as roots of the denominator.
//!
//! The sample period is a [`Period`]: an exact rational (`0.1` stays `1/10`)
//! or a symbol (`T`) when symbolic.
//!
//! ```
//! use zplane_tf::any::{AnyTf, CoeffKind, Parse, Period, Plane};
//! use zplane_tf::c2d::C2dOptions;
//! // Seed 000, A-2: the RL circuit 1/(L_p s + R_p), zero-order hold, T symbolic:
//! // (1/R_p)(1 - e^{-R_p T/L_p})/(z - e^{-R_p T/L_p}).
//! let params = ["Lp", "Rp", "T"];
//! let g = AnyTf::parse("1/(Lp s + Rp)", &Parse { params: &params, ..Parse::default() })?;
//! assert_eq!(g.plane(), Plane::S);
//! let t = Period::parse("T", &params)?;
//! let gz = g.c2d(&t, &C2dOptions::default())?;
//! assert_eq!(gz.kind(), CoeffKind::Symbolic);
//! assert_eq!(gz.to_string(), "((1 - exp(-Rp T / Lp)) / Rp)/(z - exp(-Rp T / Lp))");
//! // The same plant with numbers: exact constants, T = 0.1 kept as 1/10.
//! let g = AnyTf::parse("1/(s + 1)", &Parse::default())?;
//! let gz = g.c2d(&Period::parse("0.1", &[])?, &C2dOptions::default())?;
//! assert_eq!(gz.period().and_then(Period::as_exact).unwrap().to_string(), "1/10");
//! assert_eq!(gz.to_string(), "(1 - exp(-0.1))/(z - exp(-0.1))");
//! # Ok::<(), zplane_tf::TfError>(())
//! ```

mod analysis;
mod c2d;
mod ops;
pub mod render;

use std::fmt;

use zplane_poly::coeff::q_to_f64;
use zplane_poly::parse::{ParseOptions, Ratio, parse_expr};
use zplane_poly::roots::Root;
use zplane_poly::{FieldCoeff, ParseError, Poly, Q, Var};
use zplane_sym::{RatFn, SymError, parse_ratfn, parse_ratio_sym_with};

use crate::{DiffEq, Ode, S, SamplePeriod, Tf, TfError, W, Z};

pub use analysis::{CONSTANT_ROOTS_NOTE, KNOWN_CONSTANTS_NOTE, KnownRoots, constant_roots};
pub use c2d::Route;
pub use ops::Typed;

/// The plane a transfer function lives in: `s` (continuous), `z` (discrete)
/// or `w` (the bilinear plane `w = c (z - 1)/(z + 1)`).
///
/// # Examples
/// ```
/// use zplane_tf::any::Plane;
/// assert_eq!(Plane::Z.name(), "z");
/// assert_eq!(Plane::W.to_string(), "w");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Plane {
    /// The continuous plane, variable `s`.
    S,
    /// The discrete plane, variable `z`.
    Z,
    /// The bilinear plane, variable `w`.
    W,
}

impl Plane {
    /// The polynomial variable of the plane.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::Var;
    /// use zplane_tf::any::Plane;
    /// assert_eq!(Plane::S.var(), Var::S);
    /// ```
    #[must_use]
    pub fn var(self) -> Var {
        match self {
            Plane::S => Var::S,
            Plane::Z => Var::Z,
            Plane::W => Var::W,
        }
    }

    /// The variable's name: `s`, `z` or `w`.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::Plane;
    /// assert_eq!([Plane::S.name(), Plane::Z.name(), Plane::W.name()], ["s", "z", "w"]);
    /// ```
    #[must_use]
    pub fn name(self) -> &'static str {
        self.var().name()
    }

    /// The plane of a polynomial variable (`z^-1` is the z-plane).
    fn of(v: Var) -> Plane {
        match v {
            Var::S => Plane::S,
            Var::W => Plane::W,
            _ => Plane::Z,
        }
    }
}

impl fmt::Display for Plane {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A sample period in seconds, exact: a positive rational (`0.1` is kept
/// as `1/10`, never rounded) or a symbolic expression of declared
/// parameters (`T`).
///
/// # Examples
/// ```
/// use zplane_tf::any::Period;
/// let t = Period::parse("0.1", &[])?;
/// assert_eq!(t.as_exact().unwrap().to_string(), "1/10");
/// assert_eq!(t.to_string(), "0.1");
/// assert_eq!(t.to_f64(), Some(0.1));
/// let t = Period::parse("T", &["T"])?;
/// assert!(t.as_exact().is_none() && t.to_string() == "T");
/// assert!(Period::parse("-0.1", &[]).is_err());
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Period(PeriodRepr);

#[derive(Debug, Clone, PartialEq)]
enum PeriodRepr {
    Exact(Q),
    Symbol(RatFn),
}

impl Period {
    /// An exact period.
    ///
    /// # Errors
    /// [`TfError::InvalidSamplePeriod`] when `t` is not positive.
    ///
    /// # Examples
    /// `1/8` is a binary fraction, so its `f64` value is exactly `0.125`.
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_tf::{TfError, any::Period};
    /// let t = Period::exact(Q::new(1.into(), 8.into()))?;
    /// assert_eq!((t.to_string().as_str(), t.to_f64()), ("0.125", Some(0.125)));
    /// let zero = Period::exact(Q::from_integer(0.into()));
    /// assert!(matches!(zero, Err(TfError::InvalidSamplePeriod { .. })));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn exact(t: Q) -> Result<Self, TfError> {
        if t > Q::from_integer(0.into()) {
            Ok(Period(PeriodRepr::Exact(t)))
        } else {
            Err(TfError::InvalidSamplePeriod { value: q_to_f64(&t) })
        }
    }

    /// A symbolic period; a constant expression becomes an exact period.
    ///
    /// # Errors
    /// As [`Period::exact`] for a constant that is not positive.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::RatFn;
    /// use zplane_tf::any::Period;
    /// assert!(Period::symbolic(RatFn::symbol("T"))?.as_symbol().is_some());
    /// assert!(Period::symbolic(RatFn::from(2))?.as_exact().is_some());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn symbolic(t: RatFn) -> Result<Self, TfError> {
        match t.as_constant() {
            Some(q) => Period::exact(q),
            None => Ok(Period(PeriodRepr::Symbol(t))),
        }
    }

    /// The exact period a decimal written as an `f64` means: the rational
    /// whose decimal is the shortest form that reads back as `t` (`0.1` is
    /// `1/10`, not the binary double `3602879701896397/36028797018963968`),
    /// as a file that writes `period 0.1` means it. Exact for every decimal
    /// of at most 15 significant digits (those survive the round trip through
    /// `f64`).
    ///
    /// # Errors
    /// [`TfError::InvalidSamplePeriod`] when `t` is not a positive finite
    /// number.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::Period;
    /// assert_eq!(Period::from_decimal_f64(0.1)?.as_exact().unwrap().to_string(), "1/10");
    /// assert_eq!(Period::from_decimal_f64(2e-4)?.to_string(), "0.0002");
    /// assert!(Period::from_decimal_f64(0.0).is_err() && Period::from_decimal_f64(f64::NAN).is_err());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn from_decimal_f64(t: f64) -> Result<Self, TfError> {
        let invalid = TfError::InvalidSamplePeriod { value: t };
        if !(t.is_finite() && t > 0.0) {
            return Err(invalid);
        }
        // Rust prints an f64 as its shortest round-trip decimal, without an
        // exponent; the library's number parser reads it exactly.
        let q = zplane_poly::q(&format!("{t}")).map_err(|_| invalid)?;
        Period::exact(q)
    }

    /// Reads a period: an exact number (`0.1`, `1/10`, `2e-4`), or an
    /// expression of the declared `params` (`T`).
    ///
    /// # Errors
    /// [`TfError::Parse`] with the span and what was expected: not a number
    /// (and not an expression of the parameters), or not positive.
    ///
    /// # Examples
    /// `2e-4 = 2/10000 = 1/5000` exactly; `1/10` and `0.1` are one period.
    /// ```
    /// use zplane_tf::any::Period;
    /// assert_eq!(Period::parse("2e-4", &[])?.as_exact().unwrap().to_string(), "1/5000");
    /// assert_eq!(Period::parse("1/10", &[])?, Period::parse("0.1", &[])?);
    /// assert!(Period::parse("2T", &["T"])?.as_symbol().is_some());
    /// // `T` without the parameter declared, and a period that is not positive.
    /// assert!(Period::parse("T", &[]).is_err());
    /// assert!(Period::parse("0", &[]).is_err());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn parse(text: &str, params: &[&str]) -> Result<Self, TfError> {
        let whole = |m: &str| TfError::Parse(ParseError::new(0, text.len(), m));
        let number = zplane_poly::q(text).map_err(TfError::Parse);
        match number {
            Ok(q) if q > Q::from_integer(0.into()) => Ok(Period(PeriodRepr::Exact(q))),
            Ok(_) => Err(whole("expected a positive number")),
            Err(e) => match parse_ratfn(text, params) {
                Ok(f) if !params.is_empty() && f.as_constant().is_none() => {
                    Ok(Period(PeriodRepr::Symbol(f)))
                }
                _ => Err(e),
            },
        }
    }

    /// The exact value, unless the period is symbolic.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_tf::any::Period;
    /// let quarter = Q::new(1.into(), 4.into());
    /// assert_eq!(Period::parse("0.25", &[])?.as_exact(), Some(&quarter));
    /// assert_eq!(Period::parse("T", &["T"])?.as_exact(), None);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn as_exact(&self) -> Option<&Q> {
        match &self.0 {
            PeriodRepr::Exact(q) => Some(q),
            PeriodRepr::Symbol(_) => None,
        }
    }

    /// The symbolic expression, when the period is symbolic.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::RatFn;
    /// use zplane_tf::any::Period;
    /// let t = Period::parse("T/2", &["T"])?;
    /// assert_eq!(t.as_symbol(), Some(&(RatFn::symbol("T") / &RatFn::from(2))));
    /// assert_eq!(Period::parse("0.5", &[])?.as_symbol(), None);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn as_symbol(&self) -> Option<&RatFn> {
        match &self.0 {
            PeriodRepr::Exact(_) => None,
            PeriodRepr::Symbol(f) => Some(f),
        }
    }

    /// The value in seconds as the nearest `f64`, unless symbolic.
    ///
    /// # Examples
    /// `1/3` rounds to the `f64` nearest to a third, which is what the
    /// (correctly rounded) division `1.0 / 3.0` gives.
    /// ```
    /// use zplane_tf::any::Period;
    /// assert_eq!(Period::parse("1/3", &[])?.to_f64(), Some(1.0 / 3.0));
    /// assert_eq!(Period::parse("T", &["T"])?.to_f64(), None);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn to_f64(&self) -> Option<f64> {
        self.as_exact().map(q_to_f64)
    }

    /// The period as a rational function (a constant when exact).
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_sym::RatFn;
    /// use zplane_tf::any::Period;
    /// let half = Period::parse("0.5", &[])?.to_ratfn();
    /// assert_eq!(half.as_constant(), Some(Q::new(1.into(), 2.into())));
    /// assert_eq!(Period::parse("T", &["T"])?.to_ratfn(), RatFn::symbol("T"));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn to_ratfn(&self) -> RatFn {
        match &self.0 {
            PeriodRepr::Exact(q) => RatFn::from(q.clone()),
            PeriodRepr::Symbol(f) => f.clone(),
        }
    }

    /// The typed library's period, for an exact one.
    ///
    /// # Errors
    /// [`TfError::Invalid`] for a symbolic period, which has no value.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::Period;
    /// let t = Period::parse("0.2", &[])?.sample_period()?;
    /// assert_eq!(t.exact().unwrap().to_string(), "1/5");
    /// assert!(Period::parse("T", &["T"])?.sample_period().is_err());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn sample_period(&self) -> Result<SamplePeriod, TfError> {
        match &self.0 {
            PeriodRepr::Exact(q) => SamplePeriod::try_exact(q.clone()),
            PeriodRepr::Symbol(f) => Err(TfError::Invalid {
                message: format!("the sample period {f} is symbolic; expected a number"),
            }),
        }
    }
}

impl fmt::Display for Period {
    /// The exact value as the library prints rationals (`0.1`, `1/3`), or the
    /// symbolic expression; no unit.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.0 {
            PeriodRepr::Exact(q) => f.write_str(&zplane_poly::coeff::q_to_string(q)),
            PeriodRepr::Symbol(s) => s.fmt(f),
        }
    }
}

/// How [`AnyTf::parse`] reads its text.
///
/// # Examples
/// ```
/// use zplane_tf::any::{AnyTf, Parse, Plane};
/// let spec = Parse { params: &["K"], domain: Some(Plane::S), ..Parse::default() };
/// assert!(AnyTf::parse("K/(s + 1)", &spec).is_ok());
/// assert!(AnyTf::parse("K/(z + 1)", &spec).is_err());
/// ```
#[derive(Debug, Clone, Default)]
pub struct Parse<'a> {
    /// The parameters the coefficients may use (`K`, `Rp`); none for exact input.
    pub params: &'a [&'a str],
    /// The sample period, for a function of `z` or `w`.
    pub period: Option<Period>,
    /// The plane expected: a function of another variable is an error, and
    /// a constant is taken to be in this plane (`z` when `None`).
    pub domain: Option<Plane>,
    /// The highest degree accepted for the numerator and the denominator,
    /// checked before any reduction (`None`: no limit).
    pub max_degree: Option<usize>,
}

/// The kind of a value's coefficients.
///
/// # Examples
/// ```
/// use zplane_tf::any::{AnyTf, CoeffKind, Parse};
/// assert_eq!(AnyTf::parse("1/(z - 0.5)", &Parse::default())?.kind(), CoeffKind::Exact);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CoeffKind {
    /// Exact rationals.
    Exact,
    /// Rational functions of the declared parameters.
    Symbolic,
    /// `f64` values (with their exact forms where they were computed exactly).
    Numeric,
}

/// A transfer function whose plane and coefficient kind are run-time
/// values, with its sample period exact; reduced (numerator and
/// denominator coprime for exact and symbolic coefficients, the
/// denominator monic).
///
/// Printing ([`Display`](fmt::Display), [`AnyTf::latex`]) is the textbook's:
/// `0.368/(z - 0.368)`, `K z/(z - 1)`, `exp(-0.1) z - (2 exp(-0.1) - 1)`;
/// numeric coefficients are rounded to six significant digits, and exact
/// forms are printed where they are known.
///
/// # Examples
/// Example 4.3.11: the exact poles and the stacked text.
/// ```
/// use zplane_tf::any::{AnyTf, Parse, Period};
/// let spec = Parse { period: Some(Period::parse("0.1", &[])?), ..Parse::default() };
/// let g = AnyTf::parse("(z^2 - z + 0.02)/(z^3 - 2.4z^2 + z - 0.4)", &spec)?;
/// assert_eq!(g.to_string(), "(z^2 - z + 0.02)/(z^3 - 2.4z^2 + z - 0.4)");
/// assert_eq!(g.latex(), "\\frac{z^{2} - z + 0.02}{z^{3} - 2.4 z^{2} + z - 0.4}");
/// let (_, den) = g.exact_parts().unwrap();
/// assert_eq!(den.exact_roots().to_string(), "2; 0.2 ± 0.4j (roots of z^2 - 0.4z + 0.2)");
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct AnyTf {
    plane: Plane,
    period: Option<Period>,
    params: Vec<String>,
    repr: Repr,
}

#[derive(Debug, Clone, PartialEq)]
enum Repr {
    Exact { num: Poly<Q>, den: Poly<Q> },
    Symbolic { num: Poly<RatFn>, den: Poly<RatFn> },
    Numeric(Numeric),
}

/// Numeric coefficients, with what is known exactly about them.
#[derive(Debug, Clone, PartialEq)]
struct Numeric {
    num: Poly<f64>,
    den: Poly<f64>,
    /// The exact numerator and denominator (same degrees), where known.
    exact: Option<(Poly<RatFn>, Poly<RatFn>)>,
    /// The poles with multiplicities, where known better than as the roots
    /// of `den`; their count is the degree of `den`.
    poles: Option<Vec<Root>>,
}

/// Cancels the gcd of `num/den` exactly and makes `den` monic; a zero
/// numerator comes back over `1`.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_tf::any::reduce_parts;
/// let (n, d): (Poly<Q>, Poly<Q>) = ("2z - 2".parse().unwrap(), "2z^2 - 2z".parse().unwrap());
/// let (n, d) = reduce_parts(n, d);
/// assert_eq!((n.to_string(), d.to_string()), ("1".to_string(), "z".to_string()));
/// ```
pub fn reduce_parts<C: FieldCoeff>(num: Poly<C>, den: Poly<C>) -> (Poly<C>, Poly<C>) {
    if num.is_zero() {
        return (num, Poly::one());
    }
    let g = num.gcd(&den);
    let (num, den) = if g.degree().unwrap_or(0) > 0 {
        (num.div_exact(&g).unwrap_or(num), den.div_exact(&g).unwrap_or(den))
    } else {
        (num, den)
    };
    let lc = den.leading_coeff();
    (num.scale(&lc.inv()), den.monic())
}

/// Whether an equation is a difference equation (its signals indexed by
/// `k`: `y(k) = 0.5 y(k-1) + u(k-1)`) rather than a differential one
/// (`y'' + 4y' + 4y = 4u`).
fn is_difference_equation(text: &str) -> bool {
    let compact: String = text.chars().filter(|c| !c.is_whitespace()).collect();
    // A derivative makes it differential (and `y'(t) + y(k)` an error there).
    let derivative = compact.contains(['\'', '\u{2032}', '\u{2033}', '\u{2034}'])
        || compact.contains("/dt")
        || compact.contains("^(");
    !derivative && (compact.contains("(k)") || compact.contains("(k-") || compact.contains("(k+"))
}

/// A symbolic parse error as the crate's error: positioned where it has a position.
fn sym_error(e: SymError) -> TfError {
    match e {
        SymError::Parse(p) => TfError::Parse(p),
        other => TfError::Invalid { message: other.to_string() },
    }
}

/// Refuses a ratio whose numerator or denominator passes `limit`.
fn check_degree<C: zplane_poly::Coeff>(r: &Ratio<C>, limit: Option<usize>) -> Result<(), TfError> {
    let Some(limit) = limit else { return Ok(()) };
    for (part, p) in [("numerator", &r.num), ("denominator", &r.den)] {
        if let Some(degree) = p.degree().filter(|d| *d > limit) {
            let part = if r.den.degree() == Some(0) { "polynomial" } else { part };
            return Err(TfError::DegreeLimit { part, degree, limit });
        }
    }
    Ok(())
}

impl AnyTf {
    /// Reads a transfer function: a rational expression in one of `s`, `z`,
    /// `w` (`0.368/(z - 0.368)`, `K/(s(s + a))` with `K`, `a` declared), a
    /// differential equation (`y'' + y' = u`, zero initial conditions) or a
    /// difference equation (`y(k) = 0.5 y(k-1) + u(k-1)`, from rest).
    /// Exact where the text is (decimals are exact); symbolic where a
    /// coefficient depends on a declared parameter, exact otherwise.
    ///
    /// # Errors
    /// [`TfError::Parse`] with the span; [`TfError::WrongDomain`] for a
    /// function of another plane than [`Parse::domain`];
    /// [`TfError::DegreeLimit`]; [`TfError::PeriodOnS`] for a sample period
    /// given to a function of `s`; [`TfError::Invalid`] for an equation that
    /// does not describe a transfer function.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, CoeffKind, Parse};
    /// let spec = Parse { params: &["K"], ..Parse::default() };
    /// let g = AnyTf::parse("K z/(z^2 - z)", &spec)?;
    /// assert_eq!((g.kind(), g.to_string().as_str()), (CoeffKind::Symbolic, "K/(z - 1)"));
    /// // A declared parameter that does not occur: exact.
    /// let g = AnyTf::parse("0.5/(z - 0.5)", &spec)?;
    /// assert_eq!(g.kind(), CoeffKind::Exact);
    /// let g = AnyTf::parse("y(k) = 0.5 y(k-1) + u(k-1)", &Parse::default())?;
    /// assert_eq!(g.to_string(), "1/(z - 0.5)");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn parse(text: &str, spec: &Parse<'_>) -> Result<Self, TfError> {
        let resolve = |var: Option<Var>| -> Result<Plane, TfError> {
            let found = var.map(Plane::of);
            match (found, spec.domain) {
                (Some(f), Some(e)) if f != e => {
                    Err(TfError::WrongDomain { expected: e.name(), found: f.name() })
                }
                (Some(f), _) => Ok(f),
                (None, e) => Ok(e.unwrap_or(Plane::Z)),
            }
        };
        let params: Vec<String> = spec.params.iter().map(|s| (*s).to_string()).collect();
        let g = if spec.params.is_empty() {
            match Self::parse_exact(text, spec.max_degree) {
                Ok((r, var)) => {
                    let plane = resolve(var)?;
                    AnyTf::from_exact(plane, None, r.num, r.den)?
                }
                // Too large as written: no other reading makes it smaller.
                Err(e @ TfError::DegreeLimit { .. }) => return Err(e),
                // Known constants (exp(-1), sqrt(2)) are not rational: the
                // value keeps them exact as symbolic coefficients without
                // parameters, and numeric work reads their certified values.
                Err(e) => {
                    let Ok((r, var)) = Self::parse_symbolic(text, &[]) else { return Err(e) };
                    check_degree(&r, spec.max_degree)?;
                    let plane = resolve(var)?;
                    AnyTf::from_symbolic(plane, None, &params, r.num, r.den)?
                }
            }
        } else {
            let (r, var) = Self::parse_symbolic(text, spec.params)?;
            check_degree(&r, spec.max_degree)?;
            let plane = resolve(var)?;
            AnyTf::from_symbolic(plane, None, &params, r.num, r.den)?
        };
        match &spec.period {
            Some(t) => g.with_period(t.clone()),
            None => Ok(g),
        }
    }

    /// Reads as [`AnyTf::parse`], and also gives the degree of the common
    /// factor of the numerator and denominator as written that the
    /// reduction cancelled (`z(z - 1)/(z (z - 0.5))`: 1). Writing in powers
    /// of `z^-1` multiplies both sides by a power of `z`; that part of the
    /// factor is not the writer's and is not counted.
    ///
    /// # Errors
    /// As [`AnyTf::parse`].
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let (g, k) = AnyTf::parse_with_cancelled("(z - 1)z/((z - 1)(z - 0.5))", &Parse::default())?;
    /// assert_eq!((g.to_string().as_str(), k), ("z/(z - 0.5)", 1));
    /// // 1/(1 - 0.5z^-1) is z/(z - 0.5): the z that writing in z^-1 adds is not counted.
    /// let (_, k) = AnyTf::parse_with_cancelled("1/(1 - 0.5z^-1)", &Parse::default())?;
    /// assert_eq!(k, 0);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn parse_with_cancelled(text: &str, spec: &Parse<'_>) -> Result<(Self, usize), TfError> {
        fn cancelled<C: FieldCoeff>(num: &Poly<C>, den: &Poly<C>, text: &str) -> usize {
            if num.is_zero() || den.is_zero() {
                return 0;
            }
            let g = num.gcd(den);
            let d = g.degree().unwrap_or(0);
            let z_power = (0..=d).find(|&i| !g.coeff(i).is_zero()).unwrap_or(0);
            if text.contains("^-") { d - z_power } else { d }
        }
        let k = if text.contains('=') {
            0
        } else if spec.params.is_empty() {
            let (r, _) = Self::parse_exact(text, spec.max_degree)?;
            cancelled(&r.num, &r.den, text)
        } else {
            let (r, _) = Self::parse_symbolic(text, spec.params)?;
            cancelled(&r.num, &r.den, text)
        };
        Ok((Self::parse(text, spec)?, k))
    }

    /// Reads an exact ratio of polynomials as written, not reduced, with
    /// the domain variable it used (`None` for a constant): a rational
    /// expression (`(z - 1)z/((z - 1)(z - 0.5))`, decimals exact), a
    /// differential equation (`y'' + 4y' + 4y = 4u`, zero initial
    /// conditions, in `s`) or a difference equation (`y(k) = 0.5 y(k-1) +
    /// u(k-1)`, from rest, in `z`). This is the exact reading of
    /// [`AnyTf::parse`] before its reduction; no parameters and no known
    /// constants (`exp(-1)`: a parse error at the constant).
    ///
    /// # Errors
    /// [`TfError::Parse`] with the span and what was expected;
    /// [`TfError::DegreeLimit`] when the numerator or denominator as written
    /// has a degree above `max_degree` (`None`: no limit); an equation's
    /// errors ([`TfError::Invalid`] for one that describes no transfer
    /// function).
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::Var;
    /// use zplane_tf::any::AnyTf;
    /// // As written: the common factor z - 1 is still there.
    /// let (r, var) = AnyTf::parse_exact("(z - 1)z/((z - 1)(z - 0.5))", None)?;
    /// assert_eq!((r.num.to_string(), r.den.to_string()), ("z^2 - z".into(), "z^2 - 1.5z + 0.5".into()));
    /// assert_eq!(var, Some(Var::Z));
    /// // y(k) - 0.5 y(k-1) = u(k-1): Y(z)/U(z) = z^-1/(1 - 0.5z^-1) = 1/(z - 0.5).
    /// let (r, var) = AnyTf::parse_exact("y(k) = 0.5 y(k-1) + u(k-1)", None)?;
    /// assert_eq!((r.num.to_string(), r.den.to_string(), var), ("1".into(), "z - 0.5".into(), Some(Var::Z)));
    /// // y'' + 4y' + 4y = 4u: 4/(s^2 + 4s + 4).
    /// let (r, _) = AnyTf::parse_exact("y'' + 4y' + 4y = 4u", None)?;
    /// assert_eq!((r.num.to_string(), r.den.to_string()), ("4".into(), "s^2 + 4s + 4".into()));
    /// assert_eq!(AnyTf::parse_exact("3/4", None)?.1, None);
    /// assert!(AnyTf::parse_exact("z^3 + 1", Some(2)).is_err());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn parse_exact(
        text: &str,
        max_degree: Option<usize>,
    ) -> Result<(Ratio<Q>, Option<Var>), TfError> {
        let (r, var) = Self::parse_exact_unchecked(text)?;
        check_degree(&r, max_degree)?;
        Ok((r, var))
    }

    /// [`AnyTf::parse_exact`] without the degree limit.
    fn parse_exact_unchecked(text: &str) -> Result<(Ratio<Q>, Option<Var>), TfError> {
        if text.contains('=') {
            let (num, den, var) = if is_difference_equation(text) {
                let g = Tf::<Z, Q>::from_difference_equation(text, Z::new(1.0))?;
                (g.num().clone(), g.den().clone(), Var::Z)
            } else {
                let g = Tf::<S, Q>::from_ode(text)?;
                (g.num().clone(), g.den().clone(), Var::S)
            };
            return Ok((Ratio { num: num.with_var(var), den: den.with_var(var) }, Some(var)));
        }
        let parsed = parse_expr(text, &ParseOptions::default())?;
        let r = parsed.expr.eval_ratio(&|q| q.clone(), &|_| None)?;
        Ok((r, parsed.var))
    }

    /// A ratio over Q(params) (expression or equation) and the variable it used.
    fn parse_symbolic(text: &str, params: &[&str]) -> Result<(Ratio<RatFn>, Option<Var>), TfError> {
        if text.contains('=') {
            let (num, den, var) = if is_difference_equation(text) {
                let g = DiffEq::parse_with_params(text, params)?.to_tf(Z::new(1.0))?;
                (g.num().clone(), g.den().clone(), Var::Z)
            } else {
                let g = Ode::parse_with_params(text, params)?.transfer_function()?;
                (g.num().clone(), g.den().clone(), Var::S)
            };
            return Ok((Ratio { num: num.with_var(var), den: den.with_var(var) }, Some(var)));
        }
        let opts =
            ParseOptions { var: None, params: params.iter().map(|s| (*s).to_string()).collect() };
        parse_ratio_sym_with(text, &opts).map_err(sym_error)
    }

    /// `num/den` with exact coefficients, reduced.
    ///
    /// # Errors
    /// [`TfError::ZeroDenominator`]; [`TfError::PeriodOnS`].
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_tf::any::{AnyTf, Plane};
    /// let (n, d): (Poly<Q>, Poly<Q>) = ("2z - 2".parse().unwrap(), "2z^2 - 2z".parse().unwrap());
    /// assert_eq!(AnyTf::from_exact(Plane::Z, None, n, d)?.to_string(), "1/z");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn from_exact(
        plane: Plane,
        period: Option<Period>,
        num: Poly<Q>,
        den: Poly<Q>,
    ) -> Result<Self, TfError> {
        if den.is_zero() {
            return Err(TfError::ZeroDenominator { context: "constructor" });
        }
        let (num, den) = reduce_parts(num, den);
        let v = plane.var();
        let repr = Repr::Exact { num: num.with_var(v), den: den.with_var(v) };
        AnyTf { plane, period: None, params: Vec::new(), repr }.with_period_opt(period)
    }

    /// `num/den` with coefficients in the declared parameters, reduced; exact
    /// when no coefficient depends on a parameter.
    ///
    /// # Errors
    /// As [`AnyTf::from_exact`].
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::Poly;
    /// use zplane_sym::RatFn;
    /// use zplane_tf::any::{AnyTf, CoeffKind, Plane};
    /// let k = RatFn::symbol("K");
    /// let g = AnyTf::from_symbolic(Plane::S, None, &["K".to_string()], Poly::constant(k), Poly::x())?;
    /// assert_eq!((g.kind(), g.to_string().as_str()), (CoeffKind::Symbolic, "K/s"));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn from_symbolic(
        plane: Plane,
        period: Option<Period>,
        params: &[String],
        num: Poly<RatFn>,
        den: Poly<RatFn>,
    ) -> Result<Self, TfError> {
        if den.is_zero() {
            return Err(TfError::ZeroDenominator { context: "constructor" });
        }
        let (num, den) = reduce_parts(num, den);
        let v = plane.var();
        let repr = match (render::constant_poly(&num), render::constant_poly(&den)) {
            (Some(n), Some(d)) => Repr::Exact { num: n.with_var(v), den: d.with_var(v) },
            _ => Repr::Symbolic { num: num.with_var(v), den: den.with_var(v) },
        };
        AnyTf { plane, period: None, params: params.to_vec(), repr }.with_period_opt(period)
    }

    /// `num/den` with `f64` coefficients, the denominator made monic (not
    /// reduced: numeric common factors are not cancelled).
    ///
    /// # Errors
    /// [`TfError::ZeroDenominator`]; [`TfError::PeriodOnS`].
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::Poly;
    /// use zplane_tf::any::{AnyTf, Plane};
    /// let g = AnyTf::from_f64(Plane::Z, None, Poly::constant(0.5), Poly::from_descending([2.0, -1.0]))?;
    /// assert_eq!(g.to_string(), "0.25/(z - 0.5)");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn from_f64(
        plane: Plane,
        period: Option<Period>,
        num: Poly<f64>,
        den: Poly<f64>,
    ) -> Result<Self, TfError> {
        AnyTf::numeric(plane, period, num, den, None, None)
    }

    /// The numeric value with its exact forms and known poles (ignored
    /// unless their count is the degree of the denominator).
    fn numeric(
        plane: Plane,
        period: Option<Period>,
        num: Poly<f64>,
        den: Poly<f64>,
        exact: Option<(Poly<RatFn>, Poly<RatFn>)>,
        poles: Option<Vec<Root>>,
    ) -> Result<Self, TfError> {
        if den.is_zero() {
            return Err(TfError::ZeroDenominator { context: "constructor" });
        }
        let v = plane.var();
        let lc = den.leading_coeff();
        let (num, den) = (num.scale(&(1.0 / lc)).with_var(v), den.monic().with_var(v));
        let degree = den.degree().unwrap_or(0);
        let poles = poles.filter(|p| p.iter().map(|r| r.multiplicity).sum::<usize>() == degree);
        let exact = exact.map(|(n, d)| (n.with_var(v), d.with_var(v)));
        let repr = Repr::Numeric(Numeric { num, den, exact, poles });
        AnyTf { plane, period: None, params: Vec::new(), repr }.with_period_opt(period)
    }

    /// The same function with the sample period `t`.
    ///
    /// # Errors
    /// [`TfError::PeriodOnS`] for a function of `s`.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse, Period};
    /// let g = AnyTf::parse("1/(z - 0.5)", &Parse::default())?;
    /// let g = g.with_period(Period::parse("1/10", &[])?)?;
    /// assert_eq!(g.period().unwrap().to_string(), "0.1");
    /// assert!(AnyTf::parse("1/s", &Parse::default())?.with_period(Period::parse("1", &[])?).is_err());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn with_period(mut self, t: Period) -> Result<Self, TfError> {
        if self.plane == Plane::S {
            return Err(TfError::PeriodOnS);
        }
        self.period = Some(t);
        Ok(self)
    }

    fn with_period_opt(self, t: Option<Period>) -> Result<Self, TfError> {
        match t {
            Some(t) => self.with_period(t),
            None => Ok(self),
        }
    }

    /// The plane.
    ///
    /// # Examples
    /// A constant is taken to be in the z-plane unless [`Parse::domain`]
    /// says otherwise.
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse, Plane};
    /// assert_eq!(AnyTf::parse("1/(s + 1)", &Parse::default())?.plane(), Plane::S);
    /// assert_eq!(AnyTf::parse("2", &Parse::default())?.plane(), Plane::Z);
    /// let w = Parse { domain: Some(Plane::W), ..Parse::default() };
    /// assert_eq!(AnyTf::parse("2", &w)?.plane(), Plane::W);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn plane(&self) -> Plane {
        self.plane
    }

    /// The sample period, where known.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse, Period};
    /// assert!(AnyTf::parse("1/(z - 0.5)", &Parse::default())?.period().is_none());
    /// let spec = Parse { period: Some(Period::parse("0.1", &[])?), ..Parse::default() };
    /// let g = AnyTf::parse("1/(z - 0.5)", &spec)?;
    /// assert_eq!(g.period().unwrap().to_string(), "0.1");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn period(&self) -> Option<&Period> {
        self.period.as_ref()
    }

    /// The declared parameters (kept when no coefficient depends on them).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, CoeffKind, Parse};
    /// let spec = Parse { params: &["K", "a"], ..Parse::default() };
    /// assert_eq!(AnyTf::parse("K/(s + 1)", &spec)?.params(), ["K", "a"]);
    /// // Declared but unused: the value is exact and keeps the declaration.
    /// let g = AnyTf::parse("0.5/(z - 0.5)", &spec)?;
    /// assert_eq!((g.kind(), g.params()), (CoeffKind::Exact, &["K".to_string(), "a".to_string()][..]));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn params(&self) -> &[String] {
        &self.params
    }

    /// The kind of the coefficients.
    ///
    /// # Examples
    /// A known constant such as `exp(-1)` is not rational: it is kept exact
    /// as a symbolic coefficient without parameters.
    /// ```
    /// use zplane_poly::Poly;
    /// use zplane_tf::any::{AnyTf, CoeffKind, Parse, Plane};
    /// let k = Parse { params: &["K"], ..Parse::default() };
    /// assert_eq!(AnyTf::parse("1/(z - 0.5)", &Parse::default())?.kind(), CoeffKind::Exact);
    /// assert_eq!(AnyTf::parse("K/(z - 0.5)", &k)?.kind(), CoeffKind::Symbolic);
    /// assert_eq!(AnyTf::parse("exp(-1)/(z - 1)", &Parse::default())?.kind(), CoeffKind::Symbolic);
    /// let g = AnyTf::from_f64(Plane::Z, None, Poly::one(), Poly::from_descending([1.0, -0.5]))?;
    /// assert_eq!(g.kind(), CoeffKind::Numeric);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn kind(&self) -> CoeffKind {
        match &self.repr {
            Repr::Exact { .. } => CoeffKind::Exact,
            Repr::Symbolic { .. } => CoeffKind::Symbolic,
            Repr::Numeric(_) => CoeffKind::Numeric,
        }
    }

    /// The exact numerator and monic denominator, for exact coefficients.
    ///
    /// # Examples
    /// `(2z + 1)/(2z - 1)` with the denominator made monic (both parts
    /// halved): `(z + 0.5)/(z - 0.5)`.
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("(2z + 1)/(2z - 1)", &Parse::default())?;
    /// let (n, d) = g.exact_parts().unwrap();
    /// assert_eq!((n.to_string(), d.to_string()), ("z + 0.5".to_string(), "z - 0.5".to_string()));
    /// let k = Parse { params: &["K"], ..Parse::default() };
    /// assert!(AnyTf::parse("K/(z - 0.5)", &k)?.exact_parts().is_none());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn exact_parts(&self) -> Option<(&Poly<Q>, &Poly<Q>)> {
        match &self.repr {
            Repr::Exact { num, den } => Some((num, den)),
            _ => None,
        }
    }

    /// The symbolic numerator and monic denominator, for symbolic coefficients.
    ///
    /// # Examples
    /// `K/(2s + 2)` with a monic denominator is `(K/2)/(s + 1)`.
    /// ```
    /// use zplane_sym::RatFn;
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("K/(2s + 2)", &Parse { params: &["K"], ..Parse::default() })?;
    /// let (n, d) = g.symbolic_parts().unwrap();
    /// assert_eq!(n.coeffs(), [RatFn::symbol("K") / &RatFn::from(2)]);
    /// assert_eq!(d.coeffs(), [RatFn::from(1), RatFn::from(1)]);
    /// assert!(AnyTf::parse("1/(s + 1)", &Parse::default())?.symbolic_parts().is_none());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn symbolic_parts(&self) -> Option<(&Poly<RatFn>, &Poly<RatFn>)> {
        match &self.repr {
            Repr::Symbolic { num, den } => Some((num, den)),
            _ => None,
        }
    }

    /// The numeric numerator and monic denominator, for numeric coefficients.
    ///
    /// # Examples
    /// `1/(2z - 1)` made monic is `0.5/(z - 0.5)` (halving is exact in `f64`).
    /// ```
    /// use zplane_poly::Poly;
    /// use zplane_tf::any::{AnyTf, Plane};
    /// let g = AnyTf::from_f64(Plane::Z, None, Poly::one(), Poly::from_descending([2.0, -1.0]))?;
    /// let (n, d) = g.numeric_parts().unwrap();
    /// assert_eq!((n.coeffs(), d.coeffs()), (&[0.5][..], &[-0.5, 1.0][..]));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn numeric_parts(&self) -> Option<(&Poly<f64>, &Poly<f64>)> {
        match &self.repr {
            Repr::Numeric(n) => Some((&n.num, &n.den)),
            _ => None,
        }
    }

    /// The exact forms of numeric coefficients (expressions such as
    /// `1 - exp(-1/10)`), where the computation was exact.
    ///
    /// # Examples
    /// The hold equivalent of `1/(s + 1)` at `T = 0.1` is
    /// `(1 - e^{-0.1})/(z - e^{-0.1})`, `e^{-0.1} = 0.90483741803595957316…`
    /// (mpmath). The exact form's certified value is the nearest `f64`,
    /// `0.9048374180359596` (mpmath: the true value lies barely above the
    /// midpoint of it and the `f64` below); the numeric coefficient agrees
    /// with it to one unit in the last place (it comes from `f64::exp`,
    /// which is faithful, not correctly rounded).
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse, Period};
    /// use zplane_tf::c2d::C2dOptions;
    /// let g = AnyTf::parse("1/(s + 1)", &Parse::default())?;
    /// let gz = g.c2d(&Period::parse("0.1", &[])?, &C2dOptions::default())?;
    /// let (_, d) = gz.exact_forms().unwrap();
    /// assert_eq!(d.to_string(), "z - exp(-0.1)");
    /// let exact = zplane_sym::real::to_f64(&d.coeff(0)).unwrap();
    /// assert_eq!(exact, -0.904_837_418_035_959_6);
    /// assert!((gz.numeric_parts().unwrap().1.coeff(0) - exact).abs() <= f64::EPSILON);
    /// assert!(AnyTf::parse("1/(z - 0.5)", &Parse::default())?.exact_forms().is_none());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn exact_forms(&self) -> Option<(&Poly<RatFn>, &Poly<RatFn>)> {
        match &self.repr {
            Repr::Numeric(Numeric { exact: Some((n, d)), .. }) => Some((n, d)),
            _ => None,
        }
    }

    /// The poles of a numeric value where they are known better than as the
    /// roots of its denominator (the images `e^{pT}` of exact continuous
    /// poles, with exact multiplicities).
    ///
    /// # Examples
    /// `1/(s + 1)^2` with a hold at `T = 1/10`: one pole `e^{-1/10}`, twice.
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse, Period};
    /// use zplane_tf::c2d::C2dOptions;
    /// let g = AnyTf::parse("1/(s + 1)^2", &Parse::default())?;
    /// let gz = g.c2d(&Period::parse("0.1", &[])?, &C2dOptions::default())?;
    /// let p = gz.known_poles().unwrap();
    /// assert_eq!((p.len(), p[0].multiplicity), (1, 2));
    /// assert!((p[0].value.re - (-0.1f64).exp()).abs() < 1e-16);
    /// assert!(gz.exact_forms().is_some());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn known_poles(&self) -> Option<&[Root]> {
        match &self.repr {
            Repr::Numeric(Numeric { poles: Some(p), .. }) => Some(p),
            _ => None,
        }
    }

    /// The coefficients as `f64` (exact ones correctly rounded).
    ///
    /// # Errors
    /// [`TfError::Invalid`] for symbolic coefficients, whose values depend on
    /// the parameters.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("1/(3z - 1)", &Parse::default())?;
    /// let (n, d) = g.to_f64_parts()?;
    /// assert_eq!((n.coeff(0), d.coeff(0)), (1.0 / 3.0, -1.0 / 3.0));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn to_f64_parts(&self) -> Result<(Poly<f64>, Poly<f64>), TfError> {
        match &self.repr {
            Repr::Exact { num, den } => Ok((num.map(q_to_f64), den.map(q_to_f64))),
            Repr::Numeric(n) => Ok((n.num.clone(), n.den.clone())),
            // Known constants without parameters (exp(-1), sqrt(2)): each
            // coefficient is its certified, correctly rounded value.
            Repr::Symbolic { num, den } if self.params.is_empty() => {
                let value = |p: &Poly<RatFn>| -> Result<Poly<f64>, TfError> {
                    let c = p
                        .coeffs()
                        .iter()
                        .map(zplane_sym::real::to_f64)
                        .collect::<Result<Vec<f64>, SymError>>()
                        .map_err(|e| TfError::Invalid { message: e.to_string() })?;
                    Ok(Poly::from_ascending(c).with_var(p.var()))
                };
                Ok((value(num)?, value(den)?))
            }
            Repr::Symbolic { .. } => Err(self.needs_values("numeric coefficients")),
        }
    }

    /// The error for an operation that needs numbers for the parameters.
    fn needs_values(&self, what: &str) -> TfError {
        if self.params.is_empty() {
            return TfError::Invalid {
                message: format!(
                    "{what} need rational coefficients, but these contain known constants \
                     (such as exp(-1)); write the constants as decimals to analyse numerically"
                ),
            };
        }
        TfError::Invalid {
            message: format!(
                "{what} need numbers, but the coefficients depend on {}; give numbers for the parameters",
                self.params.join(", ")
            ),
        }
    }

    /// The `w`-plane scale `c` of `w = c (z - 1)/(z + 1)` for a function of
    /// `w`: `2/T` with an exact period (Tustin's), `1` without one.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_tf::any::{AnyTf, Parse, Period};
    /// let spec = Parse { period: Some(Period::parse("0.1", &[])?), ..Parse::default() };
    /// let g = AnyTf::parse("1/(w + 1)", &spec)?;
    /// assert_eq!(g.w_scale(), Some(Q::from_integer(20.into())));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn w_scale(&self) -> Option<Q> {
        match (self.plane, self.period.as_ref().and_then(Period::as_exact)) {
            (Plane::W, Some(t)) => Some(Q::from_integer(2.into()) / t),
            (Plane::W, None) => Some(Q::from_integer(1.into())),
            _ => None,
        }
    }

    /// The numerator in the textbook's text (exact forms where known,
    /// numeric values rounded to six significant digits).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("(z + 1)/(z - 0.5)", &Parse::default())?;
    /// assert_eq!((g.num_text(), g.den_text().unwrap()), ("z + 1".to_string(), "z - 0.5".to_string()));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn num_text(&self) -> String {
        self.part_text(true)
    }

    /// The denominator's text, as [`AnyTf::num_text`]; `None` when it is 1.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse, Period};
    /// use zplane_tf::c2d::C2dOptions;
    /// assert_eq!(AnyTf::parse("z + 1", &Parse::default())?.den_text(), None);
    /// // An exact form where one is known: the hold equivalent of 1/(s + 1).
    /// let g = AnyTf::parse("1/(s + 1)", &Parse::default())?;
    /// let gz = g.c2d(&Period::parse("0.1", &[])?, &C2dOptions::default())?;
    /// assert_eq!(gz.den_text().as_deref(), Some("z - exp(-0.1)"));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn den_text(&self) -> Option<String> {
        let unit = match &self.repr {
            Repr::Exact { den, .. } => render::is_unit(den),
            Repr::Symbolic { den, .. } => render::is_unit(den),
            Repr::Numeric(n) => match &n.exact {
                Some((_, d)) => render::is_unit(d),
                None => render::is_unit(&render::rounded_f64(&n.den)),
            },
        };
        (!unit).then(|| self.part_text(false))
    }

    fn part_text(&self, num: bool) -> String {
        fn pick<'a, T>(num: bool, a: &'a T, b: &'a T) -> &'a T {
            if num { a } else { b }
        }
        match &self.repr {
            Repr::Exact { num: n, den: d } => pick(num, n, d).to_string(),
            Repr::Symbolic { num: n, den: d } => pick(num, n, d).to_string(),
            Repr::Numeric(v) => match &v.exact {
                Some((n, d)) => pick(num, n, d).to_string(),
                None => render::rounded_f64(pick(num, &v.num, &v.den)).to_string(),
            },
        }
    }

    /// LaTeX: `\frac{num}{den}`, or the numerator alone over 1.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// assert_eq!(AnyTf::parse("1/(z - 0.5)", &Parse::default())?.latex(), "\\frac{1}{z - 0.5}");
    /// assert_eq!(AnyTf::parse("2z + 1", &Parse::default())?.latex(), "2 z + 1");
    /// let k = Parse { params: &["K"], ..Parse::default() };
    /// assert_eq!(AnyTf::parse("K/(z - 1)", &k)?.latex(), "\\frac{K}{z - 1}");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn latex(&self) -> String {
        match &self.repr {
            Repr::Exact { num, den } => render::latex_ratio(num, den),
            Repr::Symbolic { num, den } => render::latex_ratio(num, den),
            Repr::Numeric(v) => match &v.exact {
                Some((n, d)) => render::latex_ratio(n, d),
                None => {
                    render::latex_ratio(&render::rounded_f64(&v.num), &render::rounded_f64(&v.den))
                }
            },
        }
    }

    /// The numeric values rounded to six significant digits in one line, where
    /// they say more than the printed form: exact rationals that are not all
    /// decimals (`1903/19048`), exact forms with constants (`exp(-0.1)`).
    /// `None` where the printed form is already the value.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("1/(3z - 1)", &Parse::default())?;
    /// assert_eq!(g.approx_text().as_deref(), Some("0.333333/(z - 0.333333)"));
    /// assert_eq!(AnyTf::parse("1/(z - 0.5)", &Parse::default())?.approx_text(), None);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn approx_text(&self) -> Option<String> {
        match &self.repr {
            Repr::Exact { num, den } => (!render::all_decimal(num) || !render::all_decimal(den))
                .then(|| render::ratio_text(&render::rounded_q(num), &render::rounded_q(den))),
            Repr::Symbolic { .. } => None,
            Repr::Numeric(v) => {
                let (n, d) = v.exact.as_ref()?;
                // Rational coefficients that all print as decimals already
                // say the value; constants or fractions do not.
                let decimal = match (render::constant_poly(n), render::constant_poly(d)) {
                    (Some(n), Some(d)) => render::all_decimal(&n) && render::all_decimal(&d),
                    _ => false,
                };
                let exact = render::ratio_text(n, d);
                let approx =
                    render::ratio_text(&render::rounded_f64(&v.num), &render::rounded_f64(&v.den));
                (!decimal && approx != exact).then_some(approx)
            }
        }
    }

    /// The numeric text rounded to six significant digits, whatever is known
    /// exactly (the text itself for symbolic coefficients).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// assert_eq!(AnyTf::parse("1/(3z - 1)", &Parse::default())?.rounded_text(), "0.333333/(z - 0.333333)");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn rounded_text(&self) -> String {
        match &self.repr {
            Repr::Exact { num, den } => {
                render::ratio_text(&render::rounded_q(num), &render::rounded_q(den))
            }
            Repr::Symbolic { .. } => self.to_string(),
            Repr::Numeric(v) => {
                render::ratio_text(&render::rounded_f64(&v.num), &render::rounded_f64(&v.den))
            }
        }
    }

    /// The same function written in powers of `z^-1` (numerator and
    /// denominator divided by `z^n`, `n` the larger degree), the way
    /// difference equations are read; a value for printing: its polynomials
    /// are in the variable `z^-1`, and it has no known poles.
    ///
    /// # Errors
    /// [`TfError::WrongDomain`] for a function of `s` or `w`.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("0.5z/(z^2 - 1.5z + 0.5)", &Parse::default())?;
    /// assert_eq!(g.zinv()?.to_string(), "0.5z^-1/(1 - 1.5z^-1 + 0.5z^-2)");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn zinv(&self) -> Result<AnyTf, TfError> {
        if self.plane != Plane::Z {
            return Err(TfError::WrongDomain { expected: "z", found: self.plane.name() });
        }
        let repr = match &self.repr {
            Repr::Exact { num, den } => {
                let (num, den) = render::zinv(num, den);
                Repr::Exact { num, den }
            }
            Repr::Symbolic { num, den } => {
                let (num, den) = render::zinv(num, den);
                Repr::Symbolic { num, den }
            }
            Repr::Numeric(v) => {
                let (num, den) = render::zinv(&v.num, &v.den);
                let exact = v.exact.as_ref().map(|(n, d)| render::zinv(n, d));
                Repr::Numeric(Numeric { num, den, exact, poles: None })
            }
        };
        Ok(AnyTf { repr, ..self.clone() })
    }

    /// The poles of a numeric value, each with its multiplicity, sorted by
    /// decreasing real part, then imaginary part: the known ones, else the
    /// numeric roots of the denominator.
    ///
    /// # Examples
    /// Example 4.3.11's denominator: poles 2 and 0.2 ± 0.4j.
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("1/(z^3 - 2.4z^2 + z - 0.4)", &Parse::default())?;
    /// let p = g.numeric_poles()?;
    /// assert!((p[0].value.re - 2.0).abs() < 1e-14 && (p[1].value.im - 0.4).abs() < 1e-14);
    /// assert!(g.numeric_zeros()?.is_empty());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    ///
    /// # Errors
    /// [`TfError::Poly`] when the root finder fails; [`TfError::Invalid`] for
    /// symbolic coefficients.
    pub fn numeric_poles(&self) -> Result<Vec<Root>, TfError> {
        if let Some(p) = self.known_poles() {
            return Ok(p.to_vec());
        }
        sorted_roots(&self.to_f64_parts()?.1)
    }

    /// The zeros of a numeric value, as [`AnyTf::numeric_poles`]: the numeric
    /// roots of the numerator.
    ///
    /// # Errors
    /// As [`AnyTf::numeric_poles`].
    ///
    /// # Examples
    /// `z^2 - 0.25 = (z - 0.5)(z + 0.5)`: zeros `0.5` and `-0.5`, by
    /// decreasing real part.
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("(z^2 - 0.25)/z^3", &Parse::default())?;
    /// let z = g.numeric_zeros()?;
    /// assert_eq!(z.len(), 2);
    /// assert!((z[0].value.re - 0.5).abs() < 1e-15 && (z[1].value.re + 0.5).abs() < 1e-15);
    /// assert!(z.iter().all(|r| r.value.im == 0.0 && r.multiplicity == 1));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn numeric_zeros(&self) -> Result<Vec<Root>, TfError> {
        sorted_roots(&self.to_f64_parts()?.0)
    }

    /// The zero-pole-gain form printed to four decimals, in text or LaTeX
    /// (as the exam prints it).
    ///
    /// # Errors
    /// [`TfError::Invalid`] for symbolic coefficients; root-finding errors.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("0.5/(z^2 - 1.5z + 0.5)", &Parse::default())?;
    /// let zpk = g.zpk_text(false)?;
    /// assert_eq!(zpk, "0.5000/((z - 1)(z - 0.5000))");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn zpk_text(&self, latex: bool) -> Result<String, TfError> {
        let Some((n, d)) = self.exact_parts() else {
            return Err(self.needs_values("zero-pole-gain forms"));
        };
        let (n, d) = (n.clone(), d.clone());
        Ok(match self.plane {
            Plane::S => {
                let g = Tf::<S, Q>::try_new(n.with_var(Var::S), d.with_var(Var::S), S)?;
                let f = g.zpk()?;
                if latex { format!("{:.4}", f.latex()) } else { format!("{f:.4}") }
            }
            Plane::W => {
                let g =
                    Tf::<W, Q>::try_new(n.with_var(Var::W), d.with_var(Var::W), self.w_domain()?)?;
                let f = g.zpk()?;
                if latex { format!("{:.4}", f.latex()) } else { format!("{f:.4}") }
            }
            Plane::Z => {
                let z = Z::with_period(self.typed_period()?);
                let g = Tf::<Z, Q>::try_new(n.with_var(Var::Z), d.with_var(Var::Z), z)?;
                let f = g.zpk()?;
                if latex { format!("{:.4}", f.latex()) } else { format!("{f:.4}") }
            }
        })
    }

    /// The normalised Bode form (functions of `s` or `w`), five significant
    /// digits, in text or LaTeX.
    ///
    /// # Examples
    /// `2/(s + 4)` is `0.5/(s/4 + 1)`.
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("2/(s + 4)", &Parse::default())?;
    /// assert_eq!(g.bode_text(false)?, "0.5/(s/4 + 1)");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    ///
    /// # Errors
    /// [`TfError::WrongDomain`] for a function of `z`; [`TfError::Invalid`]
    /// for symbolic coefficients.
    pub fn bode_text(&self, latex: bool) -> Result<String, TfError> {
        let Some((n, d)) = self.exact_parts() else {
            return Err(self.needs_values("Bode forms"));
        };
        let (n, d) = (n.clone(), d.clone());
        match self.plane {
            Plane::S => {
                let g = Tf::<S, Q>::try_new(n, d, S)?;
                let f = g.bode_form()?;
                Ok(if latex { format!("{:.5}", f.latex()) } else { format!("{f:.5}") })
            }
            Plane::W => {
                let g = Tf::<W, Q>::try_new(n, d, self.w_domain()?)?;
                let f = g.bode_form()?;
                Ok(if latex { format!("{:.5}", f.latex()) } else { format!("{f:.5}") })
            }
            Plane::Z => Err(TfError::WrongDomain { expected: "s or w", found: "z" }),
        }
    }

    /// The same numeric function with its poles known (with multiplicities,
    /// from a computation that knows them better than the roots of the
    /// denominator would); ignored unless the value is numeric and their
    /// count is the degree of the denominator.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Complex64, Poly, roots::Root};
    /// use zplane_tf::any::{AnyTf, Plane};
    /// let g = AnyTf::from_f64(Plane::Z, None, Poly::one(), Poly::from_descending([1.0, -1.0, 0.25]))?;
    /// let g = g.with_known_poles(vec![Root { value: Complex64::new(0.5, 0.0), multiplicity: 2 }]);
    /// assert_eq!(g.known_poles().unwrap()[0].multiplicity, 2);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn with_known_poles(mut self, poles: Vec<Root>) -> Self {
        if let Repr::Numeric(v) = &mut self.repr {
            if poles.iter().map(|r| r.multiplicity).sum::<usize>() == v.den.degree().unwrap_or(0) {
                v.poles = Some(poles);
            }
        }
        self
    }

    /// The scale `c` of `w = c (z - 1)/(z + 1)` for this value's period:
    /// Tustin's `2/T`, or `1` without a period (the unit map, which needs none).
    fn w_map_scale(&self) -> RatFn {
        match &self.period {
            Some(t) => RatFn::from(2) / &t.to_ratfn(),
            None => RatFn::one_value(),
        }
    }

    /// `G(w) = G(z)` at `z = (c + w)/(c - w)`, with `c = 2/T` (Tustin's map)
    /// when the period is known and `c = 1` otherwise; exact over exact and
    /// symbolic coefficients.
    ///
    /// # Errors
    /// [`TfError::WrongDomain`] for a function of `s` or `w`.
    ///
    /// # Examples
    /// Example 4.5.5-style: `1/(z - 0.5)` with `c = 1` is `(1 - w)/(0.5 + 1.5 w)`,
    /// i.e. `(-2/3 w + 2/3)/(w + 1/3)`, by hand.
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let g = AnyTf::parse("1/(z - 0.5)", &Parse::default())?;
    /// let w = g.to_w()?;
    /// assert_eq!(w.to_string(), "(-2/3 w + 2/3)/(w + 1/3)");
    /// assert_eq!(w.from_w()?, g);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn to_w(&self) -> Result<AnyTf, TfError> {
        if self.plane != Plane::Z {
            return Err(TfError::WrongDomain { expected: "z", found: self.plane.name() });
        }
        let c = self.w_map_scale();
        let one = RatFn::one_value();
        self.mobius(Plane::W, [one.clone(), c.clone(), -one, c])
    }

    /// `G(z) = G(w)` at `w = c (z - 1)/(z + 1)`, the inverse of [`AnyTf::to_w`].
    ///
    /// # Errors
    /// [`TfError::WrongDomain`] for a function of `s` or `z`.
    ///
    /// # Examples
    /// `1/(w + 1)`, by hand: with `c = 1`, `(z + 1)/(2z)`; with Tustin's
    /// `c = 2/T = 20` (`T = 0.1`), `(z + 1)/(21z - 19)`.
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse, Period, Plane};
    /// let w = Parse { domain: Some(Plane::W), ..Parse::default() };
    /// assert_eq!(AnyTf::parse("1/(w + 1)", &w)?.from_w()?.to_string(), "(0.5z + 0.5)/z");
    /// let tustin = Parse { period: Some(Period::parse("0.1", &[])?), ..w };
    /// let g = AnyTf::parse("1/(w + 1)", &tustin)?.from_w()?;
    /// assert_eq!(g.to_string(), "(1/21 z + 1/21)/(z - 19/21)");
    /// assert!(AnyTf::parse("1/(z + 1)", &Parse::default())?.from_w().is_err());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn from_w(&self) -> Result<AnyTf, TfError> {
        if self.plane != Plane::W {
            return Err(TfError::WrongDomain { expected: "w", found: self.plane.name() });
        }
        let c = self.w_map_scale();
        let one = RatFn::one_value();
        self.mobius(Plane::Z, [c.clone(), -c, one.clone(), one])
    }

    /// The substitution `x = (a y + b)/(c y + d)` into numerator and
    /// denominator (both taken to the larger degree), reduced.
    fn mobius(&self, plane: Plane, m: [RatFn; 4]) -> Result<AnyTf, TfError> {
        let [a, b, c, d] = m;
        let period = self.period.clone();
        let map = |num: &Poly<RatFn>, den: &Poly<RatFn>| {
            let mo = zplane_poly::Mobius::new(a.clone(), b.clone(), c.clone(), d.clone());
            Poly::mobius_ratio(num, den, &mo)
        };
        let lift = |p: &Poly<Q>| p.map(|c| RatFn::from(c.clone()));
        match &self.repr {
            Repr::Exact { num, den } => {
                let q: Option<Vec<Q>> = [&a, &b, &c, &d].iter().map(|x| x.as_constant()).collect();
                if let Some([qa, qb, qc, qd]) = q.as_deref() {
                    // A constant map: over Q, without rational-function arithmetic.
                    let mo =
                        zplane_poly::Mobius::new(qa.clone(), qb.clone(), qc.clone(), qd.clone());
                    let (nn, dd) = Poly::mobius_ratio(num, den, &mo);
                    return AnyTf::from_exact(plane, period, nn, dd)
                        .map(|g| AnyTf { params: self.params.clone(), ..g });
                }
                let (n, d) = map(&lift(num), &lift(den));
                AnyTf::from_symbolic(plane, period, &self.params, n, d)
            }
            Repr::Symbolic { num, den } => {
                let (n, d) = map(num, den);
                AnyTf::from_symbolic(plane, period, &self.params, n, d)
            }
            Repr::Numeric(v) => {
                let value = |r: &RatFn| {
                    r.eval_f64(&Default::default())
                        .map_err(|e| TfError::Invalid { message: e.to_string() })
                };
                let [a, b, c, d] = [value(&a)?, value(&b)?, value(&c)?, value(&d)?];
                let mo = zplane_poly::Mobius::new(a, b, c, d);
                let (nn, dd) = Poly::mobius_ratio(&v.num, &v.den, &mo);
                AnyTf::from_f64(plane, period, nn, dd)
            }
        }
    }

    /// The typed period: the exact one, or (for forms that print none) `1 s`.
    fn typed_period(&self) -> Result<SamplePeriod, TfError> {
        match &self.period {
            Some(t) => t.sample_period(),
            None => Ok(SamplePeriod::new(1.0)),
        }
    }

    /// The typed w-plane: Tustin's with a period, else the unit map.
    fn w_domain(&self) -> Result<W, TfError> {
        Ok(match &self.period {
            Some(_) => W::tustin(&self.typed_period()?),
            None => W::unit(),
        })
    }
}

/// The roots of a numeric polynomial (none for a constant), sorted by
/// decreasing real part, then imaginary part.
fn sorted_roots(p: &Poly<f64>) -> Result<Vec<Root>, TfError> {
    if p.degree().unwrap_or(0) == 0 {
        return Ok(Vec::new());
    }
    let mut r = p.roots()?;
    r.sort_by(|a, b| b.value.re.total_cmp(&a.value.re).then(b.value.im.total_cmp(&a.value.im)));
    Ok(r)
}

impl fmt::Display for AnyTf {
    /// `num/den` in one line, parenthesised where needed; exact forms where
    /// known, numeric values rounded to six significant digits.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = match &self.repr {
            Repr::Exact { num, den } => render::ratio_text(num, den),
            Repr::Symbolic { num, den } => render::ratio_text(num, den),
            Repr::Numeric(v) => match &v.exact {
                Some((n, d)) => render::ratio_text(n, d),
                None => {
                    render::ratio_text(&render::rounded_f64(&v.num), &render::rounded_f64(&v.den))
                }
            },
        };
        f.write_str(&s)
    }
}

#[cfg(test)]
mod tests;
