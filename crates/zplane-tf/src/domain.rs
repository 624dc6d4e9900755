//! Domains: the continuous plane `S`, the discrete plane `Z` with its sample
//! period, and the bilinear plane `W` with its scale `c` in `w = c (z-1)/(z+1)`.
//!
//! The domain is part of the type of a [`Tf`](crate::Tf), so an s-domain
//! function never meets a z-domain one. What the type cannot say (the sample
//! period, the w-scale) is carried as a value and checked when two functions
//! are combined; a mismatch is an error value.
//!
//! A sample period or a scale is kept as an `f64` together with, where known,
//! its exact rational value, so that exact work stays exact: `Z::new(0.1)`
//! records `1/10` (the decimal the `f64` was written as), and the Tustin scale
//! `2/T` is then exactly `20`.

use std::fmt;

use zplane_poly::{Poly, Q, Var, coeff::q_to_f64};

use crate::error::TfError;

mod sealed {
    #[doc(hidden)]
    pub trait Sealed {}
    impl Sealed for super::S {}
    impl Sealed for super::Z {}
    impl Sealed for super::W {}
}

/// A domain marker: [`S`], [`Z`] or [`W`].
///
/// The trait is sealed; the three domains are the only ones.
///
/// # Examples
/// ```
/// use zplane_tf::{Domain, S, W, Z};
/// use zplane_poly::Var;
/// // The z-plane's DC point is z = 1, the s- and w-planes' is 0.
/// assert!(Z::DC_AT_ONE && !S::DC_AT_ONE && !W::DC_AT_ONE);
/// assert_eq!(Z::VAR, Var::Z);
/// assert_eq!(Z::new(0.1).period().unwrap().value(), 0.1);
/// // Two sample periods must agree to be combined.
/// assert!(Z::new(0.1).unify(&Z::new(0.05)).is_err());
/// assert_eq!(W::unit().w_scale().unwrap().value(), 1.0);
/// ```
pub trait Domain: Clone + fmt::Debug + PartialEq + Send + Sync + 'static + sealed::Sealed {
    /// The variable the domain's polynomials are printed in.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::Var;
    /// use zplane_tf::{Domain, S, W, Z};
    /// assert_eq!((S::VAR, Z::VAR, W::VAR), (Var::S, Var::Z, Var::W));
    /// ```
    const VAR: Var;
    /// Whether the DC point (zero frequency) is `1` (the z-plane) rather than `0`.
    ///
    /// # Examples
    /// `z = e^{sT}` is `1` at `s = 0`; `w = c (z - 1)/(z + 1)` is `0` there.
    /// ```
    /// use zplane_tf::{Domain, S, W, Z};
    /// assert!(Z::DC_AT_ONE && !S::DC_AT_ONE && !W::DC_AT_ONE);
    /// ```
    const DC_AT_ONE: bool;
    /// Checks that two functions of this domain may be combined, returning the
    /// domain of the result.
    ///
    /// # Errors
    /// [`TfError::SamplePeriodMismatch`] or [`TfError::WScaleMismatch`].
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Domain, S, TfError, Z};
    /// assert_eq!(Z::new(0.1).unify(&Z::new(0.1))?, Z::new(0.1));
    /// assert!(matches!(Z::new(0.1).unify(&Z::new(0.05)), Err(TfError::SamplePeriodMismatch { .. })));
    /// assert_eq!(S.unify(&S)?, S);
    /// # Ok::<(), TfError>(())
    /// ```
    fn unify(&self, other: &Self) -> Result<Self, TfError>;
    /// The sample period, for `Z` and for a `W` that remembers one.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Domain, S, SamplePeriod, W, Z};
    /// assert_eq!(Z::new(0.1).period().unwrap().value(), 0.1);
    /// assert!(S.period().is_none() && W::unit().period().is_none());
    /// let t = SamplePeriod::new(0.1);
    /// assert_eq!(W::tustin(&t).period(), Some(&t));
    /// ```
    fn period(&self) -> Option<&SamplePeriod> {
        None
    }
    /// The w-plane scale, for `W`.
    ///
    /// # Examples
    /// Tustin's scale `2/T` is exactly `20` for `T = 0.1`.
    /// ```
    /// use zplane_tf::{Domain, SamplePeriod, W, Z};
    /// let w = W::tustin(&SamplePeriod::new(0.1));
    /// assert_eq!(w.w_scale().unwrap().exact().unwrap().to_string(), "20");
    /// assert!(Z::new(0.1).w_scale().is_none());
    /// ```
    fn w_scale(&self) -> Option<&WScale> {
        None
    }
}

/// The continuous-time domain, variable `s`.
///
/// # Examples
/// ```
/// use zplane_tf::{Tf, S};
/// use zplane_poly::Q;
/// let g: Tf<S, Q> = "2/(s + 1)".parse()?;
/// assert_eq!(g.dc_gain().unwrap().to_string(), "2"); // G(0)
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct S;

/// The discrete-time domain, variable `z`, with its sample period.
///
/// # Examples
/// ```
/// use zplane_tf::Z;
/// let z = Z::new(0.1);
/// assert_eq!(z.sample_period().value(), 0.1);
/// assert_eq!(z.sample_period().exact().unwrap().to_string(), "1/10");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Z {
    t: SamplePeriod,
}

/// The bilinear plane, variable `w = c (z-1)/(z+1)`, with its scale `c` and,
/// when the map is Tustin's (`c = 2/T`), the sample period it came from.
///
/// # Examples
/// ```
/// use zplane_tf::{W, Z};
/// let w = W::tustin(Z::new(0.0002).sample_period());
/// assert_eq!(w.scale().value(), 10000.0);
/// assert_eq!(W::unit().scale().value(), 1.0);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct W {
    scale: WScale,
    t: Option<SamplePeriod>,
}

/// A positive number that is known as an `f64` and possibly exactly.
#[derive(Debug, Clone)]
struct Known {
    value: f64,
    exact: Option<Q>,
}

impl Known {
    fn from_f64(value: f64) -> Self {
        Known { value, exact: decimal_of(value) }
    }
    fn from_q(q: Q) -> Self {
        Known { value: q_to_f64(&q), exact: Some(q) }
    }
}

impl PartialEq for Known {
    /// Equal when both exact values agree, or else when the `f64` values agree
    /// to within 8 ulps (relative `8 ε`), so that `0.3/3` and `0.1` match.
    fn eq(&self, other: &Known) -> bool {
        if let (Some(a), Some(b)) = (&self.exact, &other.exact) {
            return a == b;
        }
        let scale = self.value.abs().max(other.value.abs());
        (self.value - other.value).abs() <= 8.0 * f64::EPSILON * scale
    }
}

/// `value()` and `exact()` of a newtype over [`Known`]: `$what` names the
/// quantity, `$unit` follows "as an `f64`", and each accessor gets its
/// example (doctest source, lines separated by `\n`).
macro_rules! known_accessors {
    ($ty:ident, $what:literal, $unit:literal, $value_example:literal, $exact_example:literal) => {
        impl $ty {
            #[doc = concat!("The ", $what, " as an `f64`", $unit, ".")]
            ///
            /// # Examples
            /// ```
            #[doc = $value_example]
            /// ```
            #[must_use]
            pub fn value(&self) -> f64 {
                self.0.value
            }

            #[doc = concat!("The exact ", $what, ", where known.")]
            ///
            /// # Examples
            /// ```
            #[doc = $exact_example]
            /// ```
            #[must_use]
            pub fn exact(&self) -> Option<&Q> {
                self.0.exact.as_ref()
            }
        }
    };
}

/// The exact value of the shortest decimal that reads back as `x`.
fn decimal_of(x: f64) -> Option<Q> {
    if !x.is_finite() {
        return None;
    }
    let p: Poly<Q> = format!("{x:e}").parse().ok()?;
    Some(p.coeff(0))
}

/// A sample period in seconds: positive, finite, kept exactly where known.
/// Two periods are equal when their exact values are, or else when their
/// `f64` values agree within `8 ε` (relative).
///
/// # Examples
/// ```
/// use zplane_tf::SamplePeriod;
/// use zplane_poly::Q;
/// let t = SamplePeriod::new(0.0002);
/// assert_eq!(t.exact().unwrap().to_string(), "1/5000");
/// assert!(SamplePeriod::try_new(-1.0).is_err());
/// // 0.0002 is read as the decimal 1/5000, so it equals the exact 1/5000.
/// assert_eq!(t, SamplePeriod::try_exact(Q::new(1.into(), 5000.into())).unwrap());
/// assert_ne!(t, SamplePeriod::new(0.0003));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SamplePeriod(Known);

impl SamplePeriod {
    /// A sample period from an `f64`; its exact value is the decimal it was
    /// written as (`0.1` is `1/10`).
    ///
    /// # Errors
    /// [`TfError::InvalidSamplePeriod`] when `t` is not positive and finite.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{SamplePeriod, TfError};
    /// // 0.05 s is read as the decimal it was written as, 1/20.
    /// assert_eq!(SamplePeriod::try_new(0.05)?.exact().unwrap().to_string(), "1/20");
    /// assert_eq!(
    ///     SamplePeriod::try_new(0.0).unwrap_err(),
    ///     TfError::InvalidSamplePeriod { value: 0.0 }
    /// );
    /// assert!(SamplePeriod::try_new(f64::INFINITY).is_err());
    /// # Ok::<(), TfError>(())
    /// ```
    pub fn try_new(t: f64) -> Result<Self, TfError> {
        if t.is_finite() && t > 0.0 {
            Ok(SamplePeriod(Known::from_f64(t)))
        } else {
            Err(TfError::InvalidSamplePeriod { value: t })
        }
    }

    /// A sample period from an `f64`.
    ///
    /// # Panics
    /// When `t` is not positive and finite; use [`try_new`](Self::try_new) for input.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::SamplePeriod;
    /// let t = SamplePeriod::new(0.2);
    /// assert_eq!(t.value(), 0.2);
    /// assert_eq!(t.to_string(), "0.2 s");
    /// ```
    #[must_use]
    pub fn new(t: f64) -> Self {
        match Self::try_new(t) {
            Ok(t) => t,
            Err(e) => panic!("{e}"),
        }
    }

    /// An exact sample period.
    ///
    /// # Errors
    /// [`TfError::InvalidSamplePeriod`] when `t` is not positive.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::SamplePeriod;
    /// use zplane_poly::Q;
    /// // T = 1/3 s has no finite decimal; it stays exact.
    /// let t = SamplePeriod::try_exact(Q::new(1.into(), 3.into())).unwrap();
    /// assert_eq!(t.exact().unwrap().to_string(), "1/3");
    /// assert!((t.value() - 1.0 / 3.0).abs() < 1e-16);
    /// assert!(SamplePeriod::try_exact(Q::from_integer((-1).into())).is_err());
    /// ```
    pub fn try_exact(t: Q) -> Result<Self, TfError> {
        let k = Known::from_q(t);
        if k.value > 0.0 && k.exact.as_ref().is_some_and(|q| q > &Q::from_integer(0.into())) {
            Ok(SamplePeriod(k))
        } else {
            Err(TfError::InvalidSamplePeriod { value: k.value })
        }
    }
}

known_accessors!(
    SamplePeriod,
    "period",
    ", in seconds",
    "use zplane_tf::SamplePeriod;\nassert_eq!(SamplePeriod::new(0.0002).value(), 0.0002);",
    "use zplane_tf::SamplePeriod;\n// 0.0002 = 2/10000 = 1/5000 (the motor project's period).\n\
     assert_eq!(SamplePeriod::new(0.0002).exact().unwrap().to_string(), \"1/5000\");"
);

impl fmt::Display for SamplePeriod {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} s", self.0.value)
    }
}

/// The scale `c` of the map `w = c (z-1)/(z+1)`: non-zero, finite, exact where known.
/// Two scales are equal when their exact values are, or else when their
/// `f64` values agree within `8 ε` (relative).
///
/// # Examples
/// ```
/// use zplane_tf::{SamplePeriod, WScale};
/// let c = WScale::tustin(&SamplePeriod::new(0.1));
/// assert_eq!(c.exact().unwrap().to_string(), "20");
/// assert!(WScale::try_new(0.0).is_err());
/// // 2/0.1 = 20 exactly.
/// assert_eq!(c, WScale::try_new(20.0).unwrap());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct WScale(Known);

impl WScale {
    /// A scale from an `f64` (exact value: the decimal it was written as).
    ///
    /// # Errors
    /// [`TfError::InvalidWScale`] for zero or a non-finite value.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{TfError, WScale};
    /// assert_eq!(WScale::try_new(2.5)?.exact().unwrap().to_string(), "5/2");
    /// assert_eq!(WScale::try_new(f64::NAN).is_err(), true);
    /// assert_eq!(WScale::try_new(0.0).unwrap_err(), TfError::InvalidWScale { value: 0.0 });
    /// # Ok::<(), TfError>(())
    /// ```
    pub fn try_new(c: f64) -> Result<Self, TfError> {
        if c.is_finite() && c != 0.0 {
            Ok(WScale(Known::from_f64(c)))
        } else {
            Err(TfError::InvalidWScale { value: c })
        }
    }

    /// An exact scale.
    ///
    /// # Errors
    /// [`TfError::InvalidWScale`] for zero.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::WScale;
    /// use zplane_poly::Q;
    /// let c = WScale::try_exact(Q::new(20.into(), 3.into())).unwrap();
    /// assert_eq!(c.exact().unwrap().to_string(), "20/3");
    /// assert!(WScale::try_exact(Q::from_integer(0.into())).is_err());
    /// ```
    pub fn try_exact(c: Q) -> Result<Self, TfError> {
        let k = Known::from_q(c);
        if k.exact.as_ref().is_some_and(|q| *q != Q::from_integer(0.into())) && k.value.is_finite()
        {
            Ok(WScale(k))
        } else {
            Err(TfError::InvalidWScale { value: k.value })
        }
    }

    /// `c = 1`, the map `z = (1 + w)/(1 - w)` the textbook uses before Routh.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::WScale;
    /// assert_eq!(WScale::unit().exact().unwrap().to_string(), "1");
    /// ```
    #[must_use]
    pub fn unit() -> Self {
        WScale(Known::from_q(Q::from_integer(1.into())))
    }

    /// Tustin's scale `c = 2/T`, exact when `T` is.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{SamplePeriod, WScale};
    /// // 2/T for T = 0.0002 s is exactly 10000.
    /// let c = WScale::tustin(&SamplePeriod::new(0.0002));
    /// assert_eq!(c.exact().unwrap().to_string(), "10000");
    /// assert_eq!(c.value(), 10000.0);
    /// ```
    #[must_use]
    pub fn tustin(t: &SamplePeriod) -> Self {
        match t.exact() {
            Some(q) => WScale(Known::from_q(Q::from_integer(2.into()) / q)),
            None => WScale(Known { value: 2.0 / t.value(), exact: None }),
        }
    }
}

known_accessors!(
    WScale,
    "scale",
    "",
    "use zplane_tf::WScale;\nassert_eq!(WScale::try_new(-4.0).unwrap().value(), -4.0);",
    "use zplane_tf::WScale;\n// 0.125 = 1/8.\n\
     assert_eq!(WScale::try_new(0.125).unwrap().exact().unwrap().to_string(), \"1/8\");"
);

impl Z {
    /// The z-domain with sample period `t` seconds.
    ///
    /// # Panics
    /// When `t` is not positive and finite; use [`try_new`](Self::try_new) for input.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::Z;
    /// assert_eq!(Z::new(0.5).sample_period().exact().unwrap().to_string(), "1/2");
    /// ```
    #[must_use]
    pub fn new(t: f64) -> Self {
        Z { t: SamplePeriod::new(t) }
    }

    /// The z-domain with sample period `t` seconds.
    ///
    /// # Errors
    /// [`TfError::InvalidSamplePeriod`] when `t` is not positive and finite.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{TfError, Z};
    /// assert_eq!(Z::try_new(0.1)?, Z::new(0.1));
    /// assert_eq!(Z::try_new(-0.1).unwrap_err(), TfError::InvalidSamplePeriod { value: -0.1 });
    /// # Ok::<(), TfError>(())
    /// ```
    pub fn try_new(t: f64) -> Result<Self, TfError> {
        Ok(Z { t: SamplePeriod::try_new(t)? })
    }

    /// The z-domain with a given sample period.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{SamplePeriod, Z};
    /// use zplane_poly::Q;
    /// let z = Z::with_period(SamplePeriod::try_exact(Q::new(1.into(), 3.into())).unwrap());
    /// assert_eq!(z.sample_period().exact().unwrap().to_string(), "1/3");
    /// ```
    #[must_use]
    pub fn with_period(t: SamplePeriod) -> Self {
        Z { t }
    }

    /// The sample period.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::Z;
    /// assert_eq!(Z::new(0.25).sample_period().value(), 0.25);
    /// ```
    #[must_use]
    pub fn sample_period(&self) -> &SamplePeriod {
        &self.t
    }
}

impl W {
    /// The w-plane of the unit map `w = (z-1)/(z+1)`.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::W;
    /// assert_eq!(W::unit().scale().value(), 1.0);
    /// assert!(W::unit().sample_period().is_none());
    /// ```
    #[must_use]
    pub fn unit() -> Self {
        W { scale: WScale::unit(), t: None }
    }

    /// Tustin's w-plane `w = (2/T)(z-1)/(z+1)`, remembering `T`.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{W, Z};
    /// // T = 0.1 s: c = 2/T = 20, and the period is remembered.
    /// let w = W::tustin(Z::new(0.1).sample_period());
    /// assert_eq!(w.scale().exact().unwrap().to_string(), "20");
    /// assert_eq!(w.sample_period().unwrap().value(), 0.1);
    /// ```
    #[must_use]
    pub fn tustin(t: &SamplePeriod) -> Self {
        W { scale: WScale::tustin(t), t: Some(t.clone()) }
    }

    /// The w-plane of scale `c`, with no sample period attached.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{W, WScale};
    /// let w = W::with_scale(WScale::try_new(4.0).unwrap());
    /// assert_eq!(w.scale().value(), 4.0);
    /// assert!(w.sample_period().is_none());
    /// ```
    #[must_use]
    pub fn with_scale(scale: WScale) -> Self {
        W { scale, t: None }
    }

    /// The w-plane of scale `c`, remembering the sample period of the z-domain
    /// it maps (mapping back gives a `Tf<Z>` with that period).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{SamplePeriod, W, WScale};
    /// let w = W::with_scale_and_period(WScale::unit(), SamplePeriod::new(0.1));
    /// assert_eq!(w.scale().value(), 1.0);
    /// assert_eq!(w.sample_period().unwrap().exact().unwrap().to_string(), "1/10");
    /// ```
    #[must_use]
    pub fn with_scale_and_period(scale: WScale, t: SamplePeriod) -> Self {
        W { scale, t: Some(t) }
    }

    /// The scale `c`.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{W, SamplePeriod};
    /// // T = 0.5 s: c = 2/T = 4.
    /// assert_eq!(W::tustin(&SamplePeriod::new(0.5)).scale().value(), 4.0);
    /// ```
    #[must_use]
    pub fn scale(&self) -> &WScale {
        &self.scale
    }

    /// The sample period of the z-domain this plane maps, when known.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{W, Z};
    /// assert_eq!(W::tustin(Z::new(0.2).sample_period()).sample_period().unwrap().value(), 0.2);
    /// assert!(W::unit().sample_period().is_none());
    /// ```
    #[must_use]
    pub fn sample_period(&self) -> Option<&SamplePeriod> {
        self.t.as_ref()
    }
}

impl Domain for S {
    const VAR: Var = Var::S;
    const DC_AT_ONE: bool = false;
    fn unify(&self, _other: &Self) -> Result<Self, TfError> {
        Ok(S)
    }
}

impl Domain for Z {
    const VAR: Var = Var::Z;
    const DC_AT_ONE: bool = true;
    fn period(&self) -> Option<&SamplePeriod> {
        Some(&self.t)
    }
    fn unify(&self, other: &Self) -> Result<Self, TfError> {
        if self.t != other.t {
            return Err(TfError::SamplePeriodMismatch {
                left: self.t.value(),
                right: other.t.value(),
            });
        }
        // Keep the exact value if either side has it.
        Ok(if self.t.exact().is_some() { self.clone() } else { other.clone() })
    }
}

impl Domain for W {
    const VAR: Var = Var::W;
    const DC_AT_ONE: bool = false;
    fn period(&self) -> Option<&SamplePeriod> {
        self.t.as_ref()
    }
    fn w_scale(&self) -> Option<&WScale> {
        Some(&self.scale)
    }
    fn unify(&self, other: &Self) -> Result<Self, TfError> {
        if self.scale != other.scale {
            return Err(TfError::WScaleMismatch {
                left: self.scale.value(),
                right: other.scale.value(),
            });
        }
        let scale =
            if self.scale.exact().is_some() { self.scale.clone() } else { other.scale.clone() };
        let t = match (&self.t, &other.t) {
            (Some(a), Some(b)) if a != b => {
                return Err(TfError::SamplePeriodMismatch { left: a.value(), right: b.value() });
            }
            (Some(a), _) => Some(a.clone()),
            (None, b) => b.clone(),
        };
        Ok(W { scale, t })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimal_reading_is_exact() {
        // 2/T = 10000 for the motor's T = 0.2 ms (golden 001.P5.constants).
        let t = SamplePeriod::new(0.0002);
        assert_eq!(WScale::tustin(&t).exact().unwrap().to_string(), "10000");
        assert_eq!(SamplePeriod::new(0.1).exact().unwrap().to_string(), "1/10");
    }

    #[test]
    fn mismatch_is_an_error_value() {
        let e = Z::new(0.1).unify(&Z::new(0.05)).unwrap_err();
        assert_eq!(e, TfError::SamplePeriodMismatch { left: 0.1, right: 0.05 });
        // 0.3/3 is 0.09999999999999999 in f64; it still matches 0.1 within 8 ulps.
        let t = SamplePeriod(Known { value: 0.3 / 3.0, exact: None });
        assert!(Z::with_period(t).unify(&Z::new(0.1)).is_ok());
    }

    #[test]
    fn invalid_values() {
        assert!(Z::try_new(0.0).is_err());
        assert!(Z::try_new(f64::NAN).is_err());
        assert_eq!(WScale::try_new(0.0).unwrap_err(), TfError::InvalidWScale { value: 0.0 });
        assert!(WScale::try_exact(Q::from_integer(0.into())).is_err());
    }
}
