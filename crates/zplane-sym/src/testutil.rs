//! Short constructors shared by the unit tests.

use crate::MPoly;

/// The symbol `n` as a polynomial.
pub(crate) fn s(n: &str) -> MPoly {
    MPoly::symbol(n)
}

/// The integer `n` as a polynomial.
pub(crate) fn c(n: i64) -> MPoly {
    MPoly::constant_i64(n)
}
