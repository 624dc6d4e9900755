//! The error type of `zplane-stability`.

use std::fmt;

/// What prevented a stability test from running.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_stability::{jury, raible, StabilityError};
/// use zplane_sym::parse_poly_sym;
/// let zero: Poly<Q> = Poly::from_ascending(vec![]);
/// assert_eq!(raible(&zero).unwrap_err(), StabilityError::ZeroPolynomial);
/// // A NaN coefficient of z^1 in `z^2 + NaN z + 0.5`.
/// let nan = Poly::from_ascending(vec![0.5, f64::NAN, 1.0]);
/// assert_eq!(jury(&nan).unwrap_err(), StabilityError::NotFinite { power: 1 });
/// // Remark 4.5.1 negates a negative leading coefficient; that of `K z^2 + 0.5` has no known sign.
/// let p = parse_poly_sym("K z^2 + 0.5", &["K"]).unwrap();
/// let e = jury(&p).unwrap_err();
/// assert_eq!(e, StabilityError::LeadingSignUnknown);
/// assert!(e.to_string().contains("expected a known sign"));
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum StabilityError {
    /// The characteristic polynomial is the zero polynomial.
    ZeroPolynomial,
    /// A coefficient is NaN or infinite.
    NotFinite {
        /// The power of the variable whose coefficient is not finite.
        power: usize,
    },
    /// The sign of the leading coefficient is needed (Remark 4.5.1 negates a
    /// negative one) but depends on a parameter.
    LeadingSignUnknown,
    /// A singular table could not be resolved by the limit method within its
    /// precision budget.
    Unresolved {
        /// Which test.
        test: &'static str,
        /// What was tried.
        what: String,
    },
    /// A computation would exceed one of its work limits; the message names
    /// the limit (the command line reports it as bad input, exit status 2).
    WorkLimit {
        /// Which test.
        test: &'static str,
        /// What would be computed and the limit it exceeds.
        what: String,
    },
    /// The operation needs numeric (not symbolic) coefficients.
    NeedsNumeric {
        /// What was asked.
        what: &'static str,
    },
    /// The parameter region could not be computed.
    Region {
        /// The solver's message.
        message: String,
    },
    /// The parameter region is over constants beyond what the exact solver
    /// takes (square roots beside exponentials, logarithms): a documented
    /// limit of the input, not a failure.
    RegionLimit {
        /// The solver's message, naming the constants and the limit.
        message: String,
    },
    /// Jury's or Raible's test was asked for a polynomial in s (only
    /// Routh's applies there).
    WrongTest {
        /// `jury` or `raible`.
        test: &'static str,
    },
    /// The tests, which are exact, gave different verdicts or regions: a
    /// bug, reported rather than resolved by picking one.
    Disagree {
        /// Which tests said what.
        message: String,
    },
    /// The leading coefficient vanishes at an irrational value of the
    /// parameter, where the degree drops; deciding stability there needs
    /// algebraic arithmetic in the tables.
    IrrationalDegreeDrop {
        /// The leading coefficient, as text.
        lead: String,
        /// The parameter.
        symbol: String,
        /// The irrational zero, as text.
        point: String,
    },
}

impl fmt::Display for StabilityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StabilityError::ZeroPolynomial => {
                f.write_str("the characteristic polynomial is zero; expected a non-zero polynomial")
            }
            StabilityError::NotFinite { power } => {
                write!(f, "the coefficient of power {power} is not finite")
            }
            StabilityError::LeadingSignUnknown => f.write_str(
                "the sign of the leading coefficient depends on the parameters; expected a known sign",
            ),
            StabilityError::Unresolved { test, what } => {
                write!(f, "{test}: singular table not resolved: {what}")
            }
            StabilityError::WorkLimit { test, what } => write!(f, "{test}: {what}"),
            StabilityError::NeedsNumeric { what } => {
                write!(f, "{what} needs numeric coefficients, found symbolic ones")
            }
            StabilityError::Region { message } | StabilityError::RegionLimit { message } => {
                write!(f, "parameter region: {message}")
            }
            StabilityError::WrongTest { test } => write!(
                f,
                "the {test} test is for polynomials in z; a polynomial in s takes the Routh test"
            ),
            StabilityError::Disagree { message } => write!(f, "internal: {message}"),
            StabilityError::IrrationalDegreeDrop { lead, symbol, point } => write!(
                f,
                "the leading coefficient {lead} vanishes at {symbol} = {point}, an irrational point, \
                 where the degree drops; expected a leading coefficient whose real zeros are rational"
            ),
        }
    }
}

impl std::error::Error for StabilityError {}
