//! `Tf<D, C>`: a rational transfer function in the domain `D` with
//! coefficients of kind `C`; representation, invariants, constructors and
//! accessors.
//!
//! Invariants, held by every constructor but [`Tf::new_unreduced`]:
//! * the denominator is not zero and is monic (leading coefficient 1), and the
//!   numerator has no leading zeros (the JSON contract of the command line);
//! * a common power of the variable is cancelled (exact for every kind: it
//!   only looks at coefficients that are exactly zero);
//! * for exact coefficient kinds (rationals, symbolic rational functions) the
//!   numerator and denominator are coprime: their gcd is cancelled exactly.
//!   Float kinds keep near-common factors until [`minreal`](Tf::minreal)
//!   is asked to remove them with a stated tolerance.

use std::fmt;

use num_complex::Complex64;
use zplane_poly::{FieldCoeff, Poly, ToComplex};

use crate::domain::{Domain, S, SamplePeriod, WScale, Z};
use crate::error::TfError;

/// A rational transfer function `num(x)/den(x)` in the domain `D` (`S`, `Z` or `W`).
///
/// # Examples
/// Example 4.7.1 of the textbook: the ZOH equivalent of `2/(s+1)` with `T = 0.1`.
/// ```
/// use zplane_tf::{Tf, Z};
/// use zplane_poly::Poly;
/// let g = Tf::new(Poly::constant(0.1903), Poly::from_descending([1.0, -0.9048]), Z::new(0.1));
/// assert_eq!(g.to_string(), "0.1903/(z - 0.9048)");
/// assert_eq!(g.sample_period().value(), 0.1);
/// ```
#[derive(Clone)]
pub struct Tf<D, C = f64> {
    pub(crate) num: Poly<C>,
    pub(crate) den: Poly<C>,
    pub(crate) domain: D,
}

/// Strips a common power of the variable, `x^k`, from both polynomials.
fn strip_common_power<C: FieldCoeff>(num: &Poly<C>, den: &Poly<C>) -> (Poly<C>, Poly<C>) {
    let k = num.valuation().min(den.valuation());
    if k == 0 || num.is_zero() {
        return (num.clone(), den.clone());
    }
    let cut = |p: &Poly<C>| Poly::from_ascending(p.coeffs()[k..].to_vec()).with_var(p.var());
    (cut(num), cut(den))
}

impl<D: Domain, C: FieldCoeff> Tf<D, C> {
    /// Builds `num/den`, normalising: cancels a common power of the variable,
    /// cancels the gcd exactly for exact kinds, and makes the denominator monic.
    ///
    /// # Errors
    /// [`TfError::ZeroDenominator`] when `den` is the zero polynomial.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::{Poly, Q};
    /// let num: Poly<Q> = "(z-1)(z-0.5)".parse().unwrap();
    /// let den: Poly<Q> = "2(z-1)(z+0.25)".parse().unwrap();
    /// let g = Tf::try_new(num, den, Z::new(0.1)).unwrap();
    /// assert_eq!(g.to_string(), "(0.5z - 0.25)/(z + 0.25)");
    /// assert!(Tf::try_new(Poly::<Q>::one(), Poly::zero(), Z::new(0.1)).is_err());
    /// ```
    pub fn try_new(num: Poly<C>, den: Poly<C>, domain: D) -> Result<Self, TfError> {
        Self::build(num, den, domain, true)
    }

    /// Builds `num/den` like [`try_new`](Self::try_new).
    ///
    /// # Panics
    /// When `den` is the zero polynomial; use [`try_new`](Self::try_new) for input.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Poly;
    /// // 4/(2s + 2) normalises to a monic denominator: 2/(s + 1).
    /// let g = Tf::new(Poly::constant(4.0), Poly::from_descending([2.0, 2.0]), S);
    /// assert_eq!(g.to_string(), "2/(s + 1)");
    /// ```
    #[must_use]
    pub fn new(num: Poly<C>, den: Poly<C>, domain: D) -> Self {
        match Self::try_new(num, den, domain) {
            Ok(t) => t,
            Err(e) => panic!("{e}"),
        }
    }

    /// Builds `num/den` keeping common factors (the denominator is still made
    /// monic), for showing a derivation step unsimplified. Operations on the
    /// result normalise again; [`reduced`](Self::reduced) does it explicitly.
    ///
    /// # Errors
    /// [`TfError::ZeroDenominator`] when `den` is the zero polynomial.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "s + 1".parse().unwrap();
    /// let g = Tf::new_unreduced(p.clone(), &p * &p, S).unwrap();
    /// assert_eq!(g.to_string(), "(s + 1)/(s^2 + 2s + 1)");
    /// assert_eq!(g.reduced().to_string(), "1/(s + 1)");
    /// assert_eq!(g, g.reduced());
    /// ```
    pub fn new_unreduced(num: Poly<C>, den: Poly<C>, domain: D) -> Result<Self, TfError> {
        Self::build(num, den, domain, false)
    }

    pub(crate) fn build(
        num: Poly<C>,
        den: Poly<C>,
        domain: D,
        reduce: bool,
    ) -> Result<Self, TfError> {
        if den.is_zero() {
            return Err(TfError::ZeroDenominator { context: "constructor" });
        }
        let (mut num, mut den) = (num.with_var(D::VAR), den.with_var(D::VAR));
        if num.is_zero() {
            return Ok(Tf { num, den: Poly::one().with_var(D::VAR), domain });
        }
        if reduce {
            (num, den) = strip_common_power(&num, &den);
            if C::EXACT && den.degree().unwrap_or(0) > 0 && num.degree().unwrap_or(0) > 0 {
                let g = num.gcd(&den);
                if g.degree().unwrap_or(0) > 0 {
                    num = num.div_exact(&g)?;
                    den = den.div_exact(&g)?;
                }
            }
        }
        let lc = den.leading_coeff();
        if !lc.is_one() {
            let inv = lc.inv();
            num = num.scale(&inv);
            den = den.monic();
        }
        Ok(Tf { num: num.with_var(D::VAR), den: den.with_var(D::VAR), domain })
    }

    /// The constant transfer function `k`.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// let k = Tf::constant(2.5, Z::new(0.1));
    /// assert_eq!(k.to_string(), "2.5");
    /// assert_eq!(k.den().degree(), Some(0));
    /// ```
    #[must_use]
    pub fn constant(k: C, domain: D) -> Self {
        Tf { num: Poly::constant(k).with_var(D::VAR), den: Poly::one().with_var(D::VAR), domain }
    }

    /// The zero transfer function.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Q;
    /// let g = Tf::<S, Q>::zero(S);
    /// assert!(g.is_zero());
    /// assert_eq!(g.to_string(), "0");
    /// ```
    #[must_use]
    pub fn zero(domain: D) -> Self {
        Self::constant(C::zero(), domain)
    }

    /// The unit transfer function `1`.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Q;
    /// let g: Tf<S, Q> = "2/(s + 1)".parse().unwrap();
    /// // 1 is the identity of multiplication.
    /// assert_eq!(&g * &Tf::<S, Q>::one(S), g);
    /// ```
    #[must_use]
    pub fn one(domain: D) -> Self {
        Self::constant(C::one(), domain)
    }

    /// The domain variable itself (`s`, `z` or `w`) as a transfer function.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let z = Tf::<Z, Q>::var(Z::new(0.1));
    /// assert_eq!(z.to_string(), "z");
    /// // z/(z - 0.5) from the variable and a constant.
    /// let g = &z / &(&z - &Tf::constant(Q::new(1.into(), 2.into()), Z::new(0.1)));
    /// assert_eq!(g.to_string(), "z/(z - 0.5)");
    /// ```
    #[must_use]
    pub fn var(domain: D) -> Self {
        Tf { num: Poly::x().with_var(D::VAR), den: Poly::one().with_var(D::VAR), domain }
    }

    /// The numerator (no leading zeros).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Q;
    /// // (2s + 4)/(2s^2 + 2): the denominator is made monic, so the numerator is s + 2.
    /// let g: Tf<S, Q> = "(2s + 4)/(2s^2 + 2)".parse().unwrap();
    /// assert_eq!(g.num().to_string(), "s + 2");
    /// ```
    #[must_use]
    pub fn num(&self) -> &Poly<C> {
        &self.num
    }

    /// The denominator (monic, never zero).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Q;
    /// let g: Tf<S, Q> = "(2s + 4)/(2s^2 + 2)".parse().unwrap();
    /// assert_eq!(g.den().to_string(), "s^2 + 1");
    /// ```
    #[must_use]
    pub fn den(&self) -> &Poly<C> {
        &self.den
    }

    /// The domain value (sample period, w-scale).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("1/(z - 0.5)", Z::new(0.1)).unwrap();
    /// assert_eq!(g.domain(), &Z::new(0.1));
    /// ```
    #[must_use]
    pub fn domain(&self) -> &D {
        &self.domain
    }

    /// Consumes into `(num, den, domain)`.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let (num, den, z) = Tf::<Z, Q>::parse("3/(z + 0.5)", Z::new(0.1)).unwrap().into_parts();
    /// assert_eq!((num.to_string(), den.to_string()), ("3".to_string(), "z + 0.5".to_string()));
    /// assert_eq!(z.sample_period().value(), 0.1);
    /// ```
    #[must_use]
    pub fn into_parts(self) -> (Poly<C>, Poly<C>, D) {
        (self.num, self.den, self.domain)
    }

    /// The same function with common factors cancelled (see the module's
    /// invariants); the identity on values built by [`try_new`](Self::try_new).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::{Poly, Q};
    /// // (s^2 - 1)/(s - 1) = s + 1 once the common factor s - 1 is cancelled.
    /// let num: Poly<Q> = "s^2 - 1".parse().unwrap();
    /// let den: Poly<Q> = "s - 1".parse().unwrap();
    /// let g = Tf::new_unreduced(num, den, S).unwrap();
    /// assert_eq!(g.to_string(), "(s^2 - 1)/(s - 1)");
    /// assert_eq!(g.reduced().to_string(), "s + 1");
    /// ```
    #[must_use]
    pub fn reduced(&self) -> Self {
        Self::build(self.num.clone(), self.den.clone(), self.domain.clone(), true)
            .unwrap_or_else(|_| self.clone())
    }

    /// The monic-denominator view, the form the command line's JSON uses. The
    /// invariants already give it; this is the identity, named for readers.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Q;
    /// let g: Tf<S, Q> = "4/(2s + 2)".parse().unwrap();
    /// assert_eq!(g.normalized().to_string(), "2/(s + 1)");
    /// ```
    #[must_use]
    pub fn normalized(&self) -> &Self {
        self
    }

    /// Whether this is the zero function.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Q;
    /// let g: Tf<S, Q> = "1/(s + 1)".parse().unwrap();
    /// assert!(!g.is_zero());
    /// assert!((&g - &g).is_zero());
    /// ```
    #[must_use]
    pub fn is_zero(&self) -> bool {
        self.num.is_zero()
    }

    /// The sample period, for `Z` (and a `W` that remembers one).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("1/(z - 0.5)", Z::new(0.1)).unwrap();
    /// assert_eq!(g.period().unwrap().value(), 0.1);
    /// let h: Tf<S, Q> = "1/(s + 1)".parse().unwrap();
    /// assert!(h.period().is_none());
    /// ```
    #[must_use]
    pub fn period(&self) -> Option<&SamplePeriod> {
        self.domain.period()
    }

    /// The w-plane scale `c`, for `W`.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, W, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<W, Q>::parse("1/(w + 1)", W::tustin(Z::new(0.1).sample_period())).unwrap();
    /// // c = 2/T = 20.
    /// assert_eq!(g.w_scale().unwrap().value(), 20.0);
    /// ```
    #[must_use]
    pub fn w_scale(&self) -> Option<&WScale> {
        self.domain.w_scale()
    }

    /// Evaluates at `x`; `None` at a pole (a zero of the stored denominator).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Q;
    /// let g: Tf<S, Q> = "2/(s + 1)".parse().unwrap();
    /// // G(1) = 2/2 = 1; s = -1 is a pole.
    /// assert_eq!(g.eval(&Q::from_integer(1.into())), Some(Q::from_integer(1.into())));
    /// assert_eq!(g.eval(&Q::from_integer((-1).into())), None);
    /// ```
    #[must_use]
    pub fn eval(&self, x: &C) -> Option<C> {
        let d = self.den.eval(x);
        if d.is_zero() {
            return None;
        }
        Some(self.num.eval(x) / d)
    }

    /// Maps every coefficient into another kind (for example `Q` to `f64`, or
    /// `Q` into symbolic rational functions), normalising the result.
    ///
    /// # Errors
    /// [`TfError::ZeroDenominator`] when the map sends the denominator to zero.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Q;
    /// let g: Tf<S, Q> = "1/(s + 0.5)".parse().unwrap();
    /// // Doubling every coefficient leaves the function unchanged.
    /// let h = g.try_map(|c| c * Q::from_integer(2.into())).unwrap();
    /// assert_eq!(h, g);
    /// let f = g.try_map(zplane_poly::coeff::q_to_f64).unwrap();
    /// assert_eq!(f.to_string(), "1/(s + 0.5)");
    /// ```
    pub fn try_map<C2: FieldCoeff>(&self, f: impl Fn(&C) -> C2) -> Result<Tf<D, C2>, TfError> {
        Tf::try_new(self.num.map(&f), self.den.map(&f), self.domain.clone())
    }

    /// Moves the function to another domain value of the same kind (for example
    /// another sample period), keeping the coefficients.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("1/(z - 0.5)", Z::new(0.1)).unwrap();
    /// let h = g.with_domain(Z::new(0.2));
    /// assert_eq!(h.sample_period().value(), 0.2);
    /// assert_eq!(h.to_string(), g.to_string());
    /// ```
    #[must_use]
    pub fn with_domain(&self, domain: D) -> Self {
        Tf { num: self.num.clone(), den: self.den.clone(), domain }
    }
}

impl<D: Domain, C: FieldCoeff + ToComplex> Tf<D, C> {
    /// The function with `f64` coefficients (lossy for exact kinds).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Q;
    /// let g: Tf<S, Q> = "1/(3s + 1)".parse().unwrap();
    /// let f = g.to_f64();
    /// // 1/(3s + 1) = (1/3)/(s + 1/3).
    /// assert_eq!(f.den().coeffs()[0], 1.0 / 3.0);
    /// ```
    #[must_use]
    pub fn to_f64(&self) -> Tf<D, f64> {
        // A monic denominator stays non-zero under the conversion.
        Tf::new(self.num.to_f64(), self.den.to_f64(), self.domain.clone())
    }

    /// Evaluates at a complex point (`z = e^{jωT}` for a frequency response).
    ///
    /// # Examples
    /// ```
    /// use num_complex::Complex64;
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Poly;
    /// let g = Tf::new(Poly::constant(2.0), Poly::from_descending([1.0, 1.0]), S);
    /// let v = g.eval_complex(Complex64::new(0.0, 1.0));
    /// assert!((v.norm() - 2f64.sqrt()).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn eval_complex(&self, x: Complex64) -> Complex64 {
        self.num.eval_complex(x) / self.den.eval_complex(x)
    }
}

impl<C: FieldCoeff> Tf<Z, C> {
    /// The sample period.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("1/(z - 0.5)", Z::new(0.05)).unwrap();
    /// assert_eq!(g.sample_period().exact().unwrap().to_string(), "1/20");
    /// ```
    #[must_use]
    pub fn sample_period(&self) -> &SamplePeriod {
        self.domain.sample_period()
    }
}

impl<C: FieldCoeff> Tf<S, C> {
    /// Builds an s-domain function.
    ///
    /// # Errors
    /// [`TfError::ZeroDenominator`] when `den` is the zero polynomial.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::Tf;
    /// use zplane_poly::Poly;
    /// let g = Tf::try_s(Poly::constant(1.0), Poly::from_descending([1.0, 2.0])).unwrap();
    /// assert_eq!(g.to_string(), "1/(s + 2)");
    /// assert!(Tf::try_s(Poly::constant(1.0), Poly::<f64>::zero()).is_err());
    /// ```
    pub fn try_s(num: Poly<C>, den: Poly<C>) -> Result<Self, TfError> {
        Tf::try_new(num, den, S)
    }
}

impl<D: Domain, C: FieldCoeff> PartialEq for Tf<D, C> {
    /// Same domain and same function. For exact kinds this is `a d == b c`
    /// (so an unreduced value equals its reduced form); for floats it compares
    /// the normalised coefficients exactly (use a tolerance for anything looser).
    fn eq(&self, other: &Self) -> bool {
        if self.domain != other.domain {
            return false;
        }
        if C::EXACT {
            &self.num * &other.den == &other.num * &self.den
        } else {
            self.num == other.num && self.den == other.den
        }
    }
}

impl<D: Domain, C: FieldCoeff> fmt::Debug for Tf<D, C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Tf<{}>(({:?}) / ({:?})", D::VAR.name(), self.num, self.den)?;
        if let Some(t) = self.domain.period() {
            write!(f, ", T = {t}")?;
        }
        if let Some(c) = self.domain.w_scale() {
            write!(f, ", c = {}", c.value())?;
        }
        f.write_str(")")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use zplane_poly::Q;

    fn q(s: &str) -> Poly<Q> {
        s.parse().unwrap()
    }

    #[test]
    fn exact_construction_cancels_and_normalises() {
        let g = Tf::new(q("3(z-1)(z-2)"), q("6(z-1)z^2"), Z::new(0.1));
        assert_eq!(g.num().to_string(), "0.5z - 1");
        assert_eq!(g.den().to_string(), "z^2");
    }

    #[test]
    fn float_construction_keeps_near_factors_but_strips_powers() {
        let g = Tf::new(
            Poly::from_descending([1.0, -0.5, 0.0]),
            Poly::from_descending([2.0, -1.0, 0.0, 0.0]),
            S,
        );
        assert_eq!(g.num().to_string(), "0.5s - 0.25");
        assert_eq!(g.den().to_string(), "s^2 - 0.5s");
    }

    #[test]
    fn zero_numerator_gives_canonical_zero() {
        let g = Tf::new(Poly::<Q>::zero(), q("z - 3"), Z::new(1.0));
        assert!(g.is_zero());
        assert_eq!(g.den().to_string(), "1");
    }
}
