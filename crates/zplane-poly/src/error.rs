//! The error type of `zplane-poly`.

use std::fmt;

/// What went wrong in a polynomial operation or parse.
///
/// ```
/// use zplane_poly::{Poly, PolyError, Q};
/// let p: Poly<Q> = "z^2 + 1".parse().unwrap();
/// assert_eq!(p.div_rem(&Poly::zero()), Err(PolyError::DivisionByZero));
/// assert_eq!(PolyError::DivisionByZero.to_string(), "division by the zero polynomial");
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum PolyError {
    /// A division by the zero polynomial.
    DivisionByZero,
    /// An exact division left a remainder.
    NotDivisible,
    /// An operation needs a polynomial of positive degree.
    ConstantPolynomial,
    /// A rational function is not proper where it must be.
    NotProper {
        /// Degree of the numerator.
        num_degree: usize,
        /// Degree of the denominator.
        den_degree: usize,
    },
    /// A numeric algorithm did not converge.
    NoConvergence {
        /// What was being computed.
        what: &'static str,
    },
    /// A coefficient is not finite (NaN or infinite).
    NotFinite,
    /// An input could not be parsed.
    Parse(ParseError),
    /// A root's modulus is beyond the range of `f64`: above `1.8e308`, or a
    /// non-zero root below `4.9e-324` (which would round to zero).
    RootOutOfRange,
    /// [`Poly::mobius_deg`](crate::Poly::mobius_deg): the power `n` of
    /// `(c x + d)` is below the polynomial's degree, so the result would not
    /// be a polynomial.
    PowerBelowDegree {
        /// The power asked for.
        n: usize,
        /// The polynomial's degree.
        degree: usize,
    },
}

impl fmt::Display for PolyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PolyError::DivisionByZero => f.write_str("division by the zero polynomial"),
            PolyError::NotDivisible => f.write_str("exact division left a non-zero remainder"),
            PolyError::ConstantPolynomial => {
                f.write_str("a polynomial of positive degree was expected, found a constant")
            }
            PolyError::NotProper { num_degree, den_degree } => write!(
                f,
                "rational function is not proper: numerator degree {num_degree} exceeds denominator degree {den_degree}"
            ),
            PolyError::NoConvergence { what } => write!(f, "{what} did not converge"),
            PolyError::NotFinite => f.write_str("a coefficient is not finite"),
            PolyError::Parse(e) => e.fmt(f),
            PolyError::RootOutOfRange => {
                f.write_str("a root's modulus is beyond the floating-point range (above 1.8e308, or non-zero below 4.9e-324)")
            }
            PolyError::PowerBelowDegree { n, degree } => write!(
                f,
                "Möbius substitution: the power n = {n} of (c x + d) is below the polynomial's \
                 degree {degree}; expected n >= {degree} (the result would not be a polynomial)"
            ),
        }
    }
}

impl std::error::Error for PolyError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            PolyError::Parse(e) => Some(e),
            _ => None,
        }
    }
}

impl From<ParseError> for PolyError {
    fn from(e: ParseError) -> Self {
        PolyError::Parse(e)
    }
}

/// A parse error: where (byte offsets into the input) and what was expected.
///
/// ```
/// use zplane_poly::{Poly, Q};
/// // The '(' at byte 0 is never closed: the error points at the end, byte 6.
/// let e = "(z - 1".parse::<Poly<Q>>().unwrap_err();
/// assert_eq!((e.start, e.end), (6, 6));
/// assert!(e.message.starts_with("expected ')'"), "{}", e.message);
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParseError {
    /// Byte offset where the problem starts.
    pub start: usize,
    /// Byte offset just past the problem (`start` for an empty span).
    pub end: usize,
    /// What was wrong, in the user's terms (`expected ')'`).
    pub message: String,
}

impl ParseError {
    /// A new error over `start..end`.
    ///
    /// ```
    /// use zplane_poly::ParseError;
    /// let e = ParseError::new(2, 3, "unexpected '*'");
    /// assert_eq!(e.to_string(), "at byte 2: unexpected '*'");
    /// ```
    #[must_use]
    pub fn new(start: usize, end: usize, message: impl Into<String>) -> Self {
        ParseError { start, end, message: message.into() }
    }

    /// The input with a caret line under the offending span, for terminals.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::ParseError;
    /// let e = ParseError::new(4, 5, "expected ')'");
    /// assert_eq!(e.render("(z-1"), "(z-1\n    ^");
    /// ```
    #[must_use]
    pub fn render(&self, input: &str) -> String {
        let col = input.get(..self.start).map_or(self.start, |s| s.chars().count());
        let width = input.get(self.start..self.end).map_or(1, |s| s.chars().count()).max(1);
        format!("{input}\n{}{}", " ".repeat(col), "^".repeat(width))
    }
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "at byte {}: {}", self.start, self.message)
    }
}

impl std::error::Error for ParseError {}
