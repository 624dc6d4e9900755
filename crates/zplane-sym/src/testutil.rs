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

/// `(g, f1, f2)` = `(K T + 2a - 1, K - T^2, a T + 3)`: a common factor and
/// two coprime cofactors, for the gcd tests.
pub(crate) fn common_factor_triple() -> (MPoly, MPoly, MPoly) {
    let (k, t, a) = (s("K"), s("T"), s("a"));
    let g = &(&(&k * &t) + &a.scale(&crate::mpoly::q_int(2))) - &c(1);
    let f1 = &k - &(&t * &t);
    let f2 = &(&a * &t) + &c(3);
    (g, f1, f2)
}
