//! Truncated Laurent series in a small positive `ε`, for the limit methods.
//!
//! Jury's treatment of a singular table replaces `z` by `(1 ± ε) z`, which
//! moves the roots on the unit circle to one side and breaks the coincidences
//! that make a leading element vanish, and reads every sign in the limit
//! `ε → 0+`. Here a value is `ε^v (c_0 + c_1 ε + … + c_{r-1} ε^{r-1}) + O(ε^{v+r})`
//! with exact rational `c_i` and `c_0 ≠ 0`; its sign for small `ε > 0` is the
//! sign of `c_0`. Precision is relative (`r` known terms): products and
//! quotients keep the smaller `r`, sums lose the terms that cancel. A value
//! whose known terms all cancel is `O(ε^k)`: its sign is undecided, and the
//! caller repeats the computation with more terms.

use std::fmt;
use std::ops::{Add, Div, Mul, Neg, Sub};

use num_traits::Signed;
use zplane_poly::{Coeff, FieldCoeff, Q};

use crate::coeff::{Decision, WorkCoeff};

thread_local! {
    /// Work units left to this thread's series arithmetic ([`with_budget`]).
    static BUDGET: std::cell::Cell<Option<u64>> = const { std::cell::Cell::new(None) };
}

/// The size of a rational in 64-bit words (numerator and denominator).
fn words(q: &Q) -> u64 {
    (q.numer().bits() + q.denom().bits()) / 64 + 1
}

/// Charges `w` work units against the thread's budget: `false` when the
/// budget is spent (the operation is then not carried out).
fn charge(w: u64) -> bool {
    BUDGET.with(|b| match b.get() {
        None => true,
        Some(left) if left >= w => {
            b.set(Some(left - w));
            true
        }
        Some(_) => {
            b.set(Some(0));
            false
        }
    })
}

/// Runs `f` with a budget of `units` work units for the series arithmetic
/// (one unit is one product of two 64-bit words of the rational
/// coefficients, summed over the coefficient products of each series
/// product and quotient and the divisions of each row's normalisation):
/// `(f's value, whether the budget ran out)`. Once it has run
/// out, every product and quotient is `O(ε^k)`, unknown, without being
/// computed, so the recursion ends quickly with an undecided sign; its
/// count must then be discarded.
pub(crate) fn with_budget<T>(units: u64, f: impl FnOnce() -> T) -> (T, bool) {
    let before = BUDGET.with(|b| b.replace(Some(units)));
    let out = f();
    let left = BUDGET.with(|b| b.replace(before));
    (out, left == Some(0))
}

/// A truncated Laurent series in `ε`.
///
/// Constants from [`Coeff::one`] and [`Coeff::from_i64`] carry one known
/// term; inputs of a computation are built with [`Eps::from_poly`] and the
/// precision wanted.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Eps {
    /// Exactly zero.
    Zero,
    /// `O(ε^k)`: zero to the known precision, sign unknown.
    Small(i64),
    /// `ε^v (c_0 + c_1 ε + …)` with `c_0 ≠ 0`, `c.len()` known terms.
    Series { v: i64, c: Vec<Q> },
}

impl Eps {
    /// The exact polynomial `Σ c_k ε^k`, kept to `prec` terms past its lowest.
    pub(crate) fn from_poly(c: &[Q], prec: usize) -> Self {
        let Some(v) = c.iter().position(|x| !x.is_zero()) else {
            return Eps::Zero;
        };
        let mut t: Vec<Q> = c[v..].iter().take(prec).cloned().collect();
        t.resize(prec, Q::zero());
        Eps::Series { v: v as i64, c: t }
    }

    /// The absolute order up to which the value is known (`None`: exactly).
    fn abs_prec(&self) -> Option<i64> {
        match self {
            Eps::Zero => None,
            Eps::Small(k) => Some(*k),
            Eps::Series { v, c } => Some(v + c.len() as i64),
        }
    }

    fn add_ref(&self, o: &Eps) -> Eps {
        match (self, o) {
            (Eps::Zero, x) | (x, Eps::Zero) => x.clone(),
            _ => {
                let abs = match (self.abs_prec(), o.abs_prec()) {
                    (Some(a), Some(b)) => a.min(b),
                    (Some(a), None) | (None, Some(a)) => a,
                    (None, None) => unreachable!("both exact zeros are handled above"),
                };
                let lo = [self, o]
                    .iter()
                    .filter_map(|x| match x {
                        Eps::Series { v, .. } => Some(*v),
                        _ => None,
                    })
                    .min()
                    .unwrap_or(abs);
                if lo >= abs {
                    return Eps::Small(abs);
                }
                let mut t = vec![Q::zero(); (abs - lo) as usize];
                for x in [self, o] {
                    if let Eps::Series { v, c } = x {
                        for (i, a) in c.iter().enumerate() {
                            let k = v + i as i64;
                            if k < abs {
                                t[(k - lo) as usize] += a;
                            }
                        }
                    }
                }
                match t.iter().position(|x| !x.is_zero()) {
                    None => Eps::Small(abs),
                    Some(j) => Eps::Series { v: lo + j as i64, c: t.split_off(j) },
                }
            }
        }
    }

    fn mul_ref(&self, o: &Eps) -> Eps {
        match (self, o) {
            (Eps::Zero, _) | (_, Eps::Zero) => Eps::Zero,
            (Eps::Small(a), Eps::Small(b)) => Eps::Small(a + b),
            (Eps::Small(a), Eps::Series { v, .. }) | (Eps::Series { v, .. }, Eps::Small(a)) => {
                Eps::Small(a + v)
            }
            (Eps::Series { v: va, c: ca }, Eps::Series { v: vb, c: cb }) => {
                let r = ca.len().min(cb.len());
                let wa = ca.iter().take(r).map(words).max().unwrap_or(1);
                let wb = cb.iter().take(r).map(words).max().unwrap_or(1);
                if !charge((r * (r + 1) / 2) as u64 * wa * wb) {
                    return Eps::Small(va + vb);
                }
                let mut t = vec![Q::zero(); r];
                for (i, a) in ca.iter().take(r).enumerate() {
                    if a.is_zero() {
                        continue;
                    }
                    for (j, b) in cb.iter().take(r - i).enumerate() {
                        t[i + j] += a * b;
                    }
                }
                Eps::Series { v: va + vb, c: t }
            }
        }
    }

    fn div_ref(&self, o: &Eps) -> Eps {
        match (self, o) {
            (Eps::Zero, _) => Eps::Zero,
            // Division by a value of unknown sign and size: nothing is known.
            (_, Eps::Zero) | (_, Eps::Small(_)) => Eps::Small(i64::MIN / 4),
            (Eps::Small(a), Eps::Series { v, .. }) => Eps::Small(a - v),
            (Eps::Series { v: va, c: ca }, Eps::Series { v: vb, c: cb }) => {
                // Series division q = a / b: q_k = (a_k - Σ_{j<k} q_j b_{k-j}) / b_0.
                let r = ca.len().min(cb.len());
                let wa = ca.iter().take(r).map(words).max().unwrap_or(1);
                let wb = cb.iter().take(r).map(words).max().unwrap_or(1);
                if !charge((r * (r + 1) / 2) as u64 * wa.max(wb) * wb) {
                    return Eps::Small(va - vb);
                }
                let b0 = cb[0].clone();
                let mut q: Vec<Q> = Vec::with_capacity(r);
                for k in 0..r {
                    let mut s = ca[k].clone();
                    for (j, qj) in q.iter().enumerate() {
                        let bk = &cb[k - j];
                        if !bk.is_zero() && !qj.is_zero() {
                            s -= qj * bk;
                        }
                    }
                    q.push(s / &b0);
                }
                Eps::Series { v: va - vb, c: q }
            }
        }
    }
}

// The arithmetic operators by value, each through one of the methods above.
macro_rules! by_value {
    ($($Trait:ident $method:ident $body:expr;)*) => {$(
        impl $Trait for Eps {
            type Output = Eps;
            fn $method(self, o: Eps) -> Eps {
                $body(self, o)
            }
        }
    )*};
}

by_value! {
    Add add |a: Eps, b: Eps| a.add_ref(&b);
    Sub sub |a: Eps, b: Eps| a.add_ref(&-b);
    Mul mul |a: Eps, b: Eps| a.mul_ref(&b);
    Div div |a: Eps, b: Eps| a.div_ref(&b);
}

impl Neg for Eps {
    type Output = Eps;
    fn neg(self) -> Eps {
        match self {
            Eps::Series { v, c } => Eps::Series { v, c: c.into_iter().map(|x| -x).collect() },
            x => x,
        }
    }
}

impl fmt::Display for Eps {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Eps::Zero => f.write_str("0"),
            Eps::Small(k) => write!(f, "O(ε^{k})"),
            Eps::Series { v, c } => {
                let a = zplane_poly::coeff::q_to_string(&c[0]);
                match v {
                    0 => write!(f, "{a} + …"),
                    1 => write!(f, "{a}ε + …"),
                    v => write!(f, "{a}ε^{v} + …"),
                }
            }
        }
    }
}

impl Coeff for Eps {
    const EXACT: bool = true;
    fn zero() -> Self {
        Eps::Zero
    }
    fn one() -> Self {
        Eps::Series { v: 0, c: vec![Q::from_i64(1)] }
    }
    fn is_zero(&self) -> bool {
        matches!(self, Eps::Zero)
    }
    fn from_i64(n: i64) -> Self {
        Eps::from_poly(&[Q::from_i64(n)], 1)
    }
    fn from_q(q: &Q) -> Self {
        Eps::from_poly(std::slice::from_ref(q), 1)
    }
    fn fmt_plain(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
    fn fmt_latex(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
    fn is_negative_display(&self) -> bool {
        matches!(self, Eps::Series { c, .. } if c[0].is_negative())
    }
}

impl FieldCoeff for Eps {}

impl WorkCoeff for Eps {
    fn decide(&self) -> Decision {
        match self {
            Eps::Zero => Decision::Zero,
            Eps::Small(_) => Decision::WithinRounding,
            Eps::Series { c, .. } => {
                if c[0].is_negative() {
                    Decision::Negative
                } else {
                    Decision::Positive
                }
            }
        }
    }

    // Dividing by ε^v |c| (positive for ε > 0) keeps the valuations of a row
    // from drifting, so relative precision is spent only on real cancellation.
    fn normalise_row(row: &mut [Self]) {
        let lead = row
            .iter()
            .filter_map(|x| match x {
                Eps::Series { v, c } => Some((*v, c[0].abs())),
                _ => None,
            })
            .min_by_key(|(v, _)| *v);
        let Some((v, a)) = lead else { return };
        // Each division reduces a fraction: charged like a product.
        let wa = words(&a);
        let cost: u64 = row
            .iter()
            .map(|x| match x {
                Eps::Series { c, .. } => c.iter().map(|t| words(t) * wa).sum(),
                _ => 0,
            })
            .sum();
        if !charge(cost) {
            for x in row.iter_mut() {
                *x = match x {
                    Eps::Zero => Eps::Zero,
                    Eps::Small(k) => Eps::Small(*k - v),
                    Eps::Series { v: w, .. } => Eps::Small(*w - v),
                };
            }
            return;
        }
        for x in row.iter_mut() {
            *x = match std::mem::replace(x, Eps::Zero) {
                Eps::Zero => Eps::Zero,
                Eps::Small(k) => Eps::Small(k - v),
                Eps::Series { v: w, c } => {
                    Eps::Series { v: w - v, c: c.into_iter().map(|t| t / &a).collect() }
                }
            };
        }
    }

    fn value(&self) -> Option<f64> {
        None
    }

    fn text(&self) -> String {
        self.to_string()
    }

    fn latex(&self) -> String {
        self.to_string().replace('ε', "\\varepsilon ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64) -> Q {
        Q::from_i64(n)
    }

    #[test]
    fn sign_is_the_lowest_term() {
        // (1 + ε)^2 - 1 = 2ε + ε^2 > 0 for small ε > 0.
        let a = Eps::from_poly(&[q(1), q(1)], 8);
        let d = a.clone() * a - Eps::from_poly(&[q(1)], 8);
        assert_eq!(d.decide(), Decision::Positive);
        // Known to absolute order ε^8: seven terms from ε^1.
        assert_eq!(d, Eps::Series { v: 1, c: vec![q(2), q(1), q(0), q(0), q(0), q(0), q(0)] });
    }

    #[test]
    fn cancellation_to_precision_is_undecided() {
        let a = Eps::from_poly(&[q(1), q(1)], 2);
        let b = Eps::from_poly(&[q(1), q(1), q(5)], 2);
        assert_eq!((a - b).decide(), Decision::WithinRounding);
    }

    #[test]
    fn a_spent_budget_leaves_products_unknown() {
        // (1 + ε)(1 + ε) with 8 terms costs 36 word products (one word each).
        let a = Eps::from_poly(&[q(1), q(1)], 8);
        let (p, spent) = with_budget(36, || a.clone() * a.clone());
        assert!(spent);
        assert_eq!(p.decide(), Decision::Positive);
        let (p, spent) = with_budget(35, || a.clone() * a.clone());
        assert!(spent);
        assert_eq!(p.decide(), Decision::WithinRounding);
        let (p, spent) = with_budget(1000, || a.clone() * a.clone());
        assert!(!spent);
        assert_eq!(p, Eps::from_poly(&[q(1), q(2), q(1)], 8));
    }

    #[test]
    fn division_inverts_multiplication() {
        let a = Eps::from_poly(&[q(0), q(3), q(1)], 6);
        let b = Eps::from_poly(&[q(2), q(-1)], 6);
        let p = a.clone() * b.clone();
        assert_eq!(p / b, a);
    }
}
