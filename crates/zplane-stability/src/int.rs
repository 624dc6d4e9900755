//! Integers as a working kind for the exact counts.
//!
//! The counts of an exact polynomial run the division-free recursions on its
//! primitive integer multiple (a positive factor: the same roots and signs),
//! whose rows stay integer rows. Over [`Q`] every such product would still
//! reduce a fraction, and `num-rational` reduces `x / 1` by a binary gcd that
//! walks every bit of `x`; over [`Int`] the rows cost integer products only,
//! plus one content per row.
//!
//! `Int` implements the field traits so that the generic table code runs on
//! it, but its division is exact division, used only where the divisor
//! divides (the division-free recursions never divide).

use std::fmt;
use std::ops::{Add, Div, Mul, Neg, Sub};

use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};
use zplane_poly::{Coeff, FieldCoeff, Poly, Q};

use crate::coeff::{Decision, WorkCoeff};

/// An integer working value.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Int(pub(crate) BigInt);

impl Int {
    /// The primitive integer multiple `c · p`, `c > 0`, of a polynomial over Q.
    pub(crate) fn primitive(p: &Poly<Q>) -> Poly<Int> {
        let mut c = p.coeffs().to_vec();
        Q::normalise_row(&mut c);
        Poly::from_ascending(c.into_iter().map(|x| Int(x.to_integer())).collect::<Vec<_>>())
            .with_var(p.var())
    }

    /// Back to a rational.
    pub(crate) fn to_q(&self) -> Q {
        Q::from_integer(self.0.clone())
    }
}

impl Add for Int {
    type Output = Int;
    fn add(self, o: Int) -> Int {
        Int(self.0 + o.0)
    }
}

impl Sub for Int {
    type Output = Int;
    fn sub(self, o: Int) -> Int {
        Int(self.0 - o.0)
    }
}

impl Mul for Int {
    type Output = Int;
    fn mul(self, o: Int) -> Int {
        Int(self.0 * o.0)
    }
}

// Exact division (truncating if it were not exact; never relied on then).
impl Div for Int {
    type Output = Int;
    fn div(self, o: Int) -> Int {
        if o.0.is_zero() {
            return Int(BigInt::zero());
        }
        Int(self.0 / o.0)
    }
}

impl Neg for Int {
    type Output = Int;
    fn neg(self) -> Int {
        Int(-self.0)
    }
}

impl Coeff for Int {
    const EXACT: bool = true;
    fn zero() -> Self {
        Int(BigInt::zero())
    }
    fn one() -> Self {
        Int(BigInt::one())
    }
    fn is_zero(&self) -> bool {
        self.0.is_zero()
    }
    fn from_i64(n: i64) -> Self {
        Int(BigInt::from(n))
    }
    fn from_q(q: &Q) -> Self {
        Int(q.to_integer())
    }
    fn fmt_plain(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&self.0, f)
    }
    fn fmt_latex(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&self.0, f)
    }
    fn is_negative_display(&self) -> bool {
        self.0.is_negative()
    }
    fn to_expr(&self) -> zplane_poly::expr::Expr {
        zplane_poly::expr::Expr::exact(Q::from_integer(self.0.clone()))
    }
}

impl FieldCoeff for Int {}

impl WorkCoeff for Int {
    fn exact_value(&self) -> Option<Q> {
        Some(self.to_q())
    }

    fn decide(&self) -> Decision {
        if self.0.is_zero() {
            Decision::Zero
        } else if self.0.is_negative() {
            Decision::Negative
        } else {
            Decision::Positive
        }
    }

    // Divides by the content: the primitive row, a positive factor.
    fn normalise_row(row: &mut [Self]) {
        let mut v: Vec<BigInt> = row.iter_mut().map(|x| std::mem::take(&mut x.0)).collect();
        crate::gcd::divide_out_content(&mut v);
        for (x, y) in row.iter_mut().zip(v) {
            x.0 = y;
        }
    }

    fn value(&self) -> Option<f64> {
        Some(zplane_poly::coeff::q_to_f64(&self.to_q()))
    }

    fn text(&self) -> String {
        self.0.to_string()
    }

    fn latex(&self) -> String {
        self.0.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn primitive_rows() {
        let p: Poly<Q> = "1.5z^2 - 0.75z + 3".parse().unwrap();
        let i = Int::primitive(&p);
        let c: Vec<String> = i.coeffs().iter().map(WorkCoeff::text).collect();
        assert_eq!(c, ["4", "-1", "2"]);
        let mut row = vec![Int::from_i64(6), Int::from_i64(-9), Int::zero()];
        Int::normalise_row(&mut row);
        assert_eq!(row, [Int::from_i64(2), Int::from_i64(-3), Int::zero()]);
    }
}
