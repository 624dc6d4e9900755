//! The error type of `zplane-sym`.

use std::fmt;

use zplane_poly::{ParseError, PolyError};

/// What went wrong in a symbolic operation, an evaluation or a parse.
///
/// # Examples
/// ```
/// use zplane_sym::{RatFn, SymError, Symbol};
/// assert_eq!(RatFn::zero_value().checked_inv(), Err(SymError::DivisionByZero));
/// assert_eq!(Symbol::try_new("2x"), Err(SymError::InvalidName { name: "2x".into() }));
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum SymError {
    /// A division by a rational function that is identically zero.
    DivisionByZero,
    /// An exact polynomial division left a remainder.
    NotDivisible,
    /// A symbol name that is not an identifier.
    InvalidName {
        /// The rejected name.
        name: String,
    },
    /// A symbol occurs where none (or only other ones) are allowed.
    UnknownSymbol {
        /// The symbol's name.
        name: String,
        /// What was allowed there, in words.
        expected: String,
    },
    /// Evaluation needs a value for a symbol that was not given.
    MissingValue {
        /// The symbol without a value.
        name: String,
    },
    /// An atom was evaluated before the symbols of its argument have values.
    AtomArgumentUnknown {
        /// The atom (`exp(-T a)`).
        atom: String,
        /// A symbol of the argument without a value.
        missing: String,
    },
    /// An atom has no exact rational value (`exp(1/5)`): evaluate to `f64`.
    NotRational {
        /// The atom.
        atom: String,
    },
    /// An evaluation divides by zero at the given point.
    PoleAtPoint {
        /// The expression whose denominator vanishes.
        expr: String,
    },
    /// A function of one symbol (or a constant) was expected.
    NotUnivariate {
        /// The symbols that occur.
        symbols: Vec<String>,
    },
    /// The domain variable occurs where a constant in the parameters is expected.
    DomainVariable {
        /// Byte offset of the first occurrence.
        at: usize,
    },
    /// The sign of a constant was not decided at the precision limit.
    UndecidedSign {
        /// The constant expression.
        expr: String,
        /// The precision reached, in bits.
        bits: u32,
    },
    /// A constant has no real value (`sqrt(-1)`, `ln(0)`).
    NotReal {
        /// The expression.
        expr: String,
    },
    /// A constant's argument is past the evaluation limit.
    ConstantOutOfRange {
        /// The atom.
        atom: String,
        /// The limit, in words.
        limit: String,
    },
    /// A region in one symbol over constants whose relations the exact zero
    /// tests cannot see (square roots with a common factor, square roots
    /// beside other constants, logarithms, several sines and cosines).
    UnsupportedConstants {
        /// The constants.
        atoms: Vec<String>,
    },
    /// An error of the underlying polynomial arithmetic.
    Poly(PolyError),
    /// The input could not be parsed.
    Parse(ParseError),
}

impl fmt::Display for SymError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SymError::DivisionByZero => {
                f.write_str("division by an expression that is identically zero")
            }
            SymError::NotDivisible => f.write_str("exact division left a non-zero remainder"),
            SymError::InvalidName { name } => write!(
                f,
                "invalid symbol name '{name}'; expected letters, digits and '_', not starting with a digit"
            ),
            SymError::UnknownSymbol { name, expected } => {
                write!(f, "unknown symbol '{name}'; expected {expected}")
            }
            SymError::MissingValue { name } => write!(f, "no value given for symbol '{name}'"),
            SymError::AtomArgumentUnknown { atom, missing } => {
                write!(f, "cannot evaluate {atom}: its argument needs a value for '{missing}'")
            }
            SymError::NotRational { atom } => {
                write!(f, "{atom} has no exact rational value; evaluate to f64 instead")
            }
            SymError::PoleAtPoint { expr } => {
                write!(f, "the denominator of {expr} vanishes at the given point")
            }
            SymError::NotUnivariate { symbols } => {
                write!(f, "expected a function of at most one symbol, found {}", symbols.join(", "))
            }
            SymError::DomainVariable { at } => write!(
                f,
                "at byte {at}: the domain variable is not allowed here; expected an expression in the parameters only"
            ),
            SymError::UndecidedSign { expr, bits } => write!(
                f,
                "cannot decide the sign of {expr}: its enclosure at {bits} bits still contains 0, and the atoms have relations that exact simplification does not know, so it may be identically zero"
            ),
            SymError::NotReal { expr } => write!(f, "{expr} has no real value"),
            SymError::ConstantOutOfRange { atom, limit } => {
                write!(f, "cannot evaluate {atom}: expected {limit}")
            }
            SymError::UnsupportedConstants { atoms } => write!(
                f,
                "a region over coefficients with {} is not supported: exact regions take beside the parameter exponentials of rationals with at most one sine or cosine of a rational, or square roots of rationals whose square-free parts are pairwise coprime (sqrt(2) with sqrt(3), not with sqrt(6)), but not square roots beside other constants; expected those, or rational coefficients",
                atoms.join(", ")
            ),
            SymError::Poly(e) => e.fmt(f),
            SymError::Parse(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for SymError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            SymError::Poly(e) => Some(e),
            SymError::Parse(e) => Some(e),
            _ => None,
        }
    }
}

impl From<PolyError> for SymError {
    fn from(e: PolyError) -> Self {
        SymError::Poly(e)
    }
}

impl From<ParseError> for SymError {
    fn from(e: ParseError) -> Self {
        SymError::Parse(e)
    }
}
