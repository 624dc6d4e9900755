//! Algebra on transfer functions: `+ - * /` and negation (parallel and series
//! connections), scalars, powers, the inverse and feedback loops.
//!
//! The checked functions (`try_add`, [`series`], [`parallel`], [`feedback`], …)
//! return an error value when two z-domain functions have different sample
//! periods (or two w-plane functions different scales); the operators panic
//! in that case and say so under `# Panics`. Exact kinds cancel the gcd of
//! every result.

use std::ops::{Add, Div, Mul, Neg, Sub};

use zplane_poly::{FieldCoeff, Q};

use crate::domain::Domain;
use crate::error::TfError;
use crate::tf::Tf;

/// The sign of a feedback connection.
///
/// # Examples
/// `1/(z - 0.5)` around a unit feedback path: `1/(z - 0.5 ± 1)` (by hand).
/// ```
/// use zplane_tf::{unity_feedback, Sign, Tf, Z};
/// use zplane_poly::Q;
/// let g = Tf::<Z, Q>::parse("1/(z - 0.5)", Z::new(0.1))?;
/// assert_eq!(unity_feedback(&g, Sign::Negative)?.to_string(), "1/(z + 0.5)");
/// assert_eq!(unity_feedback(&g, Sign::Positive)?.to_string(), "1/(z - 1.5)");
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Sign {
    /// Negative feedback: `G/(1 + G H)`.
    Negative,
    /// Positive feedback: `G/(1 - G H)`.
    Positive,
}

impl<D: Domain, C: FieldCoeff> Tf<D, C> {
    /// The sum (parallel connection).
    ///
    /// # Errors
    /// [`TfError::SamplePeriodMismatch`] / [`TfError::WScaleMismatch`].
    ///
    /// # Examples
    /// `1/(z - 1) + 1/(z + 1) = 2z/(z^2 - 1)` (by hand).
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("1/(z - 1)", Z::new(0.1))?;
    /// let h = Tf::<Z, Q>::parse("1/(z + 1)", Z::new(0.1))?;
    /// assert_eq!(g.try_add(&h)?.to_string(), "2z/(z^2 - 1)");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn try_add(&self, rhs: &Self) -> Result<Self, TfError> {
        let domain = self.domain.unify(&rhs.domain)?;
        // a/b + c/d = (a d + c b)/(b d), or (a + c)/b over a shared denominator.
        if self.den == rhs.den {
            return Tf::try_new(&self.num + &rhs.num, self.den.clone(), domain);
        }
        Tf::try_new(&self.num * &rhs.den + &rhs.num * &self.den, &self.den * &rhs.den, domain)
    }

    /// The difference.
    ///
    /// # Errors
    /// [`TfError::SamplePeriodMismatch`] / [`TfError::WScaleMismatch`].
    ///
    /// # Examples
    /// `1/(z - 1) - 1/(z + 1) = 2/(z^2 - 1)` (by hand).
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("1/(z - 1)", Z::new(0.1))?;
    /// let h = Tf::<Z, Q>::parse("1/(z + 1)", Z::new(0.1))?;
    /// assert_eq!(g.try_sub(&h)?.to_string(), "2/(z^2 - 1)");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn try_sub(&self, rhs: &Self) -> Result<Self, TfError> {
        let domain = self.domain.unify(&rhs.domain)?;
        // a/b - c/d = (a d - c b)/(b d)
        if self.den == rhs.den {
            return Tf::try_new(&self.num - &rhs.num, self.den.clone(), domain);
        }
        Tf::try_new(&self.num * &rhs.den - &rhs.num * &self.den, &self.den * &rhs.den, domain)
    }

    /// The product (series connection).
    ///
    /// # Errors
    /// [`TfError::SamplePeriodMismatch`] / [`TfError::WScaleMismatch`].
    ///
    /// # Examples
    /// Exact kinds cancel common factors: `(z - 0.5)/z · 1/(z - 0.5) = 1/z`.
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("(z - 0.5)/z", Z::new(0.1))?;
    /// let h = Tf::<Z, Q>::parse("1/(z - 0.5)", Z::new(0.1))?;
    /// assert_eq!(g.try_mul(&h)?.to_string(), "1/z");
    /// assert!(g.try_mul(&h.with_domain(Z::new(0.2))).is_err()); // periods differ
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn try_mul(&self, rhs: &Self) -> Result<Self, TfError> {
        let domain = self.domain.unify(&rhs.domain)?;
        // (a/b)(c/d) = (a c)/(b d)
        Tf::try_new(&self.num * &rhs.num, &self.den * &rhs.den, domain)
    }

    /// The quotient.
    ///
    /// # Errors
    /// [`TfError::ZeroInverse`] when `rhs` is zero, and the domain mismatches.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("1/(z - 0.5)", Z::new(0.1))?;
    /// let h = Tf::<Z, Q>::parse("z/(z - 0.5)", Z::new(0.1))?;
    /// assert_eq!(g.try_div(&h)?.to_string(), "1/z");
    /// assert!(g.try_div(&Tf::zero(Z::new(0.1))).is_err());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn try_div(&self, rhs: &Self) -> Result<Self, TfError> {
        let domain = self.domain.unify(&rhs.domain)?;
        if rhs.is_zero() {
            return Err(TfError::ZeroInverse);
        }
        // (a/b)/(c/d) = (a d)/(b c)
        Tf::try_new(&self.num * &rhs.den, &self.den * &rhs.num, domain)
    }

    /// The inverse `1/G`.
    ///
    /// # Errors
    /// [`TfError::ZeroInverse`] for the zero function.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Q;
    /// let g: Tf<S, Q> = "2/(s + 1)".parse().unwrap();
    /// assert_eq!(g.try_inv().unwrap().to_string(), "0.5s + 0.5");
    /// ```
    pub fn try_inv(&self) -> Result<Self, TfError> {
        if self.is_zero() {
            return Err(TfError::ZeroInverse);
        }
        Tf::try_new(self.den.clone(), self.num.clone(), self.domain.clone())
    }

    /// The inverse `1/G`.
    ///
    /// # Panics
    /// For the zero function; use [`try_inv`](Self::try_inv) for input.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Q;
    /// let g: Tf<S, Q> = "1/(s + 2)".parse()?;
    /// assert_eq!(g.inv().to_string(), "s + 2");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn inv(&self) -> Self {
        self.try_inv().unwrap_or_else(|e| panic!("{e}"))
    }

    /// The integer power `G^n` (negative `n` inverts; `G^0 = 1`).
    ///
    /// # Errors
    /// [`TfError::ZeroInverse`] for a negative power of the zero function.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("z^-1", Z::new(1.0)).unwrap();
    /// assert_eq!(g.try_pow(-2).unwrap().to_string(), "z^2");
    /// ```
    pub fn try_pow(&self, n: i32) -> Result<Self, TfError> {
        let base = if n < 0 { self.try_inv()? } else { self.clone() };
        let k = n.unsigned_abs();
        Tf::try_new(base.num.pow(k), base.den.pow(k), base.domain)
    }

    /// The integer power `G^n`.
    ///
    /// # Panics
    /// For a negative power of the zero function; use [`try_pow`](Self::try_pow).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("1/(z - 1)", Z::new(1.0))?;
    /// assert_eq!(g.pow(2).to_string(), "1/(z^2 - 2z + 1)");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn pow(&self, n: i32) -> Self {
        self.try_pow(n).unwrap_or_else(|e| panic!("{e}"))
    }

    /// Multiplies by a scalar.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::{q, Q};
    /// let g = Tf::<Z, Q>::parse("z/(z - 0.368)", Z::new(0.5))?;
    /// assert_eq!(g.scale(&q("0.316")?).to_string(), "0.316z/(z - 0.368)");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn scale(&self, k: &C) -> Self {
        if k.is_zero() {
            return Tf::zero(self.domain.clone());
        }
        Tf { num: self.num.scale(k), den: self.den.clone(), domain: self.domain.clone() }
    }

    /// The closed loop of the forward path `self` with the feedback path `h`:
    /// `G/(1 + G H)` for [`Sign::Negative`], `G/(1 - G H)` for [`Sign::Positive`].
    /// Same as [`feedback`].
    ///
    /// # Errors
    /// As [`feedback`].
    ///
    /// # Examples
    /// `G = 1/z`, `H = 1`: `G/(1 + G) = 1/(z + 1)` (by hand).
    /// ```
    /// use zplane_tf::{Sign, Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("1/z", Z::new(1.0))?;
    /// let one = Tf::<Z, Q>::parse("1", Z::new(1.0))?;
    /// assert_eq!(g.feedback(&one, Sign::Negative)?.to_string(), "1/(z + 1)");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn feedback(&self, h: &Self, sign: Sign) -> Result<Self, TfError> {
        feedback(self, h, sign)
    }
}

/// The series connection `g h`.
///
/// # Errors
/// [`TfError::SamplePeriodMismatch`] / [`TfError::WScaleMismatch`].
///
/// # Examples
/// ```
/// use zplane_tf::{series, Tf, Z};
/// use zplane_poly::Q;
/// let g = Tf::<Z, Q>::parse("1/(z - 0.5)", Z::new(0.1)).unwrap();
/// let h = Tf::<Z, Q>::parse("(z - 0.5)/z", Z::new(0.1)).unwrap();
/// assert_eq!(series(&g, &h).unwrap().to_string(), "1/z");
/// assert!(series(&g, &g.with_domain(Z::new(0.2))).is_err());
/// ```
pub fn series<D: Domain, C: FieldCoeff>(g: &Tf<D, C>, h: &Tf<D, C>) -> Result<Tf<D, C>, TfError> {
    g.try_mul(h)
}

/// The parallel connection `g + h`.
///
/// # Errors
/// [`TfError::SamplePeriodMismatch`] / [`TfError::WScaleMismatch`].
///
/// # Examples
/// `1/(z - 1) + 1/(z + 1) = 2z/(z^2 - 1)` (by hand).
/// ```
/// use zplane_tf::{parallel, Tf, Z};
/// use zplane_poly::Q;
/// let g = Tf::<Z, Q>::parse("1/(z - 1)", Z::new(0.1))?;
/// let h = Tf::<Z, Q>::parse("1/(z + 1)", Z::new(0.1))?;
/// assert_eq!(parallel(&g, &h)?.to_string(), "2z/(z^2 - 1)");
/// assert!(parallel(&g, &h.with_domain(Z::new(0.2))).is_err()); // periods differ
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn parallel<D: Domain, C: FieldCoeff>(g: &Tf<D, C>, h: &Tf<D, C>) -> Result<Tf<D, C>, TfError> {
    g.try_add(h)
}

/// The closed loop `G/(1 + G H)` (negative feedback) or `G/(1 - G H)` (positive).
///
/// With `G = a/b` and `H = c/d` it is `a d / (b d ± a c)`, built in one step so
/// that exact kinds cancel once.
///
/// # Errors
/// [`TfError::ZeroDenominator`] when `1 ± G H` is identically zero (an
/// algebraic loop with unit gain), and the domain mismatches.
///
/// # Examples
/// Example 4.3.4 of the textbook, with `T = 1/10` kept symbolic as `e^{-T} = p`:
/// here `p = 0.9` for brevity.
/// ```
/// use zplane_tf::{feedback, Sign, Tf, Z};
/// use zplane_poly::Q;
/// let g = Tf::<Z, Q>::parse("z/(z - 0.9)", Z::new(0.1)).unwrap();
/// let h = Tf::<Z, Q>::parse("z/(z - 1)", Z::new(0.1)).unwrap();
/// let y = feedback(&g, &h, Sign::Negative).unwrap();
/// assert_eq!(y.to_string(), "(0.5z^2 - 0.5z)/(z^2 - 0.95z + 0.45)");
/// ```
///
/// # References
/// Textbook chapter 4, section 4.3, Examples 4.3.3 and 4.3.4.
pub fn feedback<D: Domain, C: FieldCoeff>(
    g: &Tf<D, C>,
    h: &Tf<D, C>,
    sign: Sign,
) -> Result<Tf<D, C>, TfError> {
    let domain = g.domain.unify(&h.domain)?;
    let ac = &g.num * &h.num;
    let bd = &g.den * &h.den;
    let den = match sign {
        Sign::Negative => bd + ac,
        Sign::Positive => bd - ac,
    };
    if den.is_zero() {
        return Err(TfError::ZeroDenominator { context: "feedback: 1 ± G H is identically zero" });
    }
    Tf::try_new(&g.num * &h.den, den, domain)
}

/// The unity-feedback closed loop `G/(1 + G)` (negative) or `G/(1 - G)` (positive).
///
/// # Errors
/// [`TfError::ZeroDenominator`] when `1 ± G` is identically zero.
///
/// # Examples
/// Example 4.3.5 of the textbook: the hold and `K/s` give `KT/(z - 1)`; with
/// `K = 1`, `T = 0.1` the loop closes to `KT/(z - (1 - KT)) = 0.1/(z - 0.9)`
/// (golden `002.4.3.5`). `G = 1` closes to `1/2`; `G = -1` has no closed loop.
/// ```
/// use zplane_tf::{unity_feedback, Sign, Tf, Z};
/// use zplane_poly::Q;
/// let g = Tf::<Z, Q>::parse("0.1/(z - 1)", Z::new(0.1))?;
/// assert_eq!(unity_feedback(&g, Sign::Negative)?.to_string(), "0.1/(z - 0.9)");
/// let minus_one = Tf::<Z, Q>::parse("-1", Z::new(0.1))?;
/// assert!(unity_feedback(&minus_one, Sign::Negative).is_err());
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn unity_feedback<D: Domain, C: FieldCoeff>(
    g: &Tf<D, C>,
    sign: Sign,
) -> Result<Tf<D, C>, TfError> {
    feedback(g, &Tf::one(g.domain.clone()), sign)
}

fn must<T>(r: Result<T, TfError>, op: &str) -> T {
    match r {
        Ok(t) => t,
        Err(e) => panic!("{op}: {e}"),
    }
}

macro_rules! forward_tf_binop {
    ($Trait:ident, $method:ident, $checked:ident, $doc:literal) => {
        #[doc = $doc]
        ///
        /// # Panics
        #[doc = concat!("When the sample periods (or w-scales) differ; use [`Tf::", stringify!($checked), "`], which returns an error value.")]
        impl<D: Domain, C: FieldCoeff> $Trait<&Tf<D, C>> for &Tf<D, C> {
            type Output = Tf<D, C>;
            fn $method(self, rhs: &Tf<D, C>) -> Tf<D, C> {
                must(self.$checked(rhs), stringify!($method))
            }
        }
        #[doc = $doc]
        impl<D: Domain, C: FieldCoeff> $Trait<Tf<D, C>> for Tf<D, C> {
            type Output = Tf<D, C>;
            fn $method(self, rhs: Tf<D, C>) -> Tf<D, C> {
                must(self.$checked(&rhs), stringify!($method))
            }
        }
        #[doc = $doc]
        impl<D: Domain, C: FieldCoeff> $Trait<&Tf<D, C>> for Tf<D, C> {
            type Output = Tf<D, C>;
            fn $method(self, rhs: &Tf<D, C>) -> Tf<D, C> {
                must(self.$checked(rhs), stringify!($method))
            }
        }
        #[doc = $doc]
        impl<D: Domain, C: FieldCoeff> $Trait<Tf<D, C>> for &Tf<D, C> {
            type Output = Tf<D, C>;
            fn $method(self, rhs: Tf<D, C>) -> Tf<D, C> {
                must(self.$checked(&rhs), stringify!($method))
            }
        }
    };
}

forward_tf_binop!(
    Add,
    add,
    try_add,
    "Parallel connection: `(a/b) + (c/d) = (ad + cb)/(bd)`, then cancel."
);
forward_tf_binop!(Sub, sub, try_sub, "Difference: `(a/b) - (c/d) = (ad - cb)/(bd)`, then cancel.");
forward_tf_binop!(Mul, mul, try_mul, "Series connection: `(a/b)(c/d) = (ac)/(bd)`, then cancel.");
forward_tf_binop!(
    Div,
    div,
    try_div,
    "Quotient: `(a/b)/(c/d) = (ad)/(bc)`, then cancel; also panics when the divisor is zero."
);

// -(a/b) = (-a)/b
impl<D: Domain, C: FieldCoeff> Neg for Tf<D, C> {
    type Output = Tf<D, C>;
    fn neg(self) -> Tf<D, C> {
        Tf { num: -self.num, den: self.den, domain: self.domain }
    }
}

impl<D: Domain, C: FieldCoeff> Neg for &Tf<D, C> {
    type Output = Tf<D, C>;
    fn neg(self) -> Tf<D, C> {
        -(self.clone())
    }
}

// (a/b) k = (a k)/b
impl<D: Domain, C: FieldCoeff> Mul<C> for Tf<D, C> {
    type Output = Tf<D, C>;
    fn mul(self, k: C) -> Tf<D, C> {
        self.scale(&k)
    }
}

impl<D: Domain, C: FieldCoeff> Mul<C> for &Tf<D, C> {
    type Output = Tf<D, C>;
    fn mul(self, k: C) -> Tf<D, C> {
        self.scale(&k)
    }
}

/// Division by a scalar: `(a/b)/k = a/(b k)`.
///
/// # Panics
/// When `k` is zero.
impl<D: Domain, C: FieldCoeff> Div<C> for Tf<D, C> {
    type Output = Tf<D, C>;
    fn div(self, k: C) -> Tf<D, C> {
        assert!(!k.is_zero(), "division of a transfer function by the scalar zero");
        self.scale(&k.inv())
    }
}

macro_rules! scalar_left {
    ($($t:ty),*) => {$(
        // k (a/b) = (a k)/b (commutative coefficients)
        impl<D: Domain> Mul<Tf<D, $t>> for $t {
            type Output = Tf<D, $t>;
            fn mul(self, g: Tf<D, $t>) -> Tf<D, $t> {
                g.scale(&self)
            }
        }
        impl<D: Domain> Mul<&Tf<D, $t>> for $t {
            type Output = Tf<D, $t>;
            fn mul(self, g: &Tf<D, $t>) -> Tf<D, $t> {
                g.scale(&self)
            }
        }
    )*};
}

scalar_left!(f64, Q);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::{S, Z};

    fn tq(s: &str) -> Tf<Z, Q> {
        Tf::parse(s, Z::new(0.1)).unwrap()
    }

    #[test]
    fn feedback_matches_hand_algebra() {
        let g = tq("z/((z-1)(z-0.5))");
        let h = tq("z/(z-1)");
        let one = Tf::one(Z::new(0.1));
        let by_hand = &g / &(&one + &(&g * &h));
        assert_eq!(feedback(&g, &h, Sign::Negative).unwrap(), by_hand);
        let by_hand = &g / &(&one - &(&g * &h));
        assert_eq!(feedback(&g, &h, Sign::Positive).unwrap(), by_hand);
    }

    #[test]
    fn unit_positive_loop_is_an_error() {
        let one: Tf<S, Q> = Tf::one(S);
        let e = unity_feedback(&one, Sign::Positive).unwrap_err();
        assert!(matches!(e, TfError::ZeroDenominator { .. }));
    }

    #[test]
    fn mismatched_periods_are_errors_in_checked_forms() {
        let g = tq("1/(z-0.5)");
        let h = g.with_domain(Z::new(0.2));
        for r in [
            g.try_add(&h),
            g.try_sub(&h),
            g.try_mul(&h),
            g.try_div(&h),
            feedback(&g, &h, Sign::Negative),
        ] {
            assert_eq!(r.unwrap_err(), TfError::SamplePeriodMismatch { left: 0.1, right: 0.2 });
        }
    }

    #[test]
    #[should_panic(expected = "sample periods differ")]
    fn operator_panics_on_mismatch() {
        let g = tq("1/(z-0.5)");
        let _ = &g * &g.with_domain(Z::new(0.2));
    }

    #[test]
    fn powers_and_inverse() {
        let g = tq("(z-0.5)/(z-1)");
        assert_eq!(g.pow(2) * g.pow(-2), Tf::one(Z::new(0.1)));
        assert_eq!(g.pow(0), Tf::one(Z::new(0.1)));
        assert_eq!(Tf::<Z, Q>::zero(Z::new(0.1)).try_inv().unwrap_err(), TfError::ZeroInverse);
        assert_eq!(Tf::<Z, Q>::zero(Z::new(0.1)).try_pow(-1).unwrap_err(), TfError::ZeroInverse);
    }
}
