//! Möbius (bilinear) substitution.
//!
//! `P((a x + b)/(c x + d)) · (c x + d)^n`, with `n` the degree of `P` (or a
//! stated larger `n`), is a polynomial: term `p_k ((a x + b)^k (c x + d)^(n-k))`.
//! The bilinear maps of digital control are instances: `z = (1 + w)/(1 - w)`
//! before Routh, Tustin `z = (1 + wT/2)/(1 - wT/2)`. With exact coefficients
//! the result is exact; composing with the inverse map gives back `P` times
//! the constant `(ad - bc)^n`.

use crate::coeff::Coeff;
use crate::error::PolyError;
use crate::poly::Poly;

/// A Möbius map `x ↦ (a x + b)/(c x + d)`.
///
/// ```
/// use zplane_poly::{Mobius, Poly};
/// // z = (1 + w)/(1 - w) maps the unit circle to the imaginary axis: the root
/// // z = 1/2 of z - 1/2 goes to w = -1/3, (1 + w) - (1 - w)/2 = 1.5w + 0.5.
/// let m = Mobius::new(1.0, 1.0, -1.0, 1.0);
/// assert_eq!(Poly::from_descending([1.0, -0.5]).mobius(&m).to_string(), "1.5z + 0.5");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Mobius<C> {
    /// Coefficient of `x` in the numerator.
    pub a: C,
    /// Constant of the numerator.
    pub b: C,
    /// Coefficient of `x` in the denominator.
    pub c: C,
    /// Constant of the denominator.
    pub d: C,
}

impl<C: Coeff> Mobius<C> {
    /// The map `(a x + b)/(c x + d)`.
    ///
    /// ```
    /// use zplane_poly::Mobius;
    /// let m = Mobius::new(1.0, 2.0, 3.0, 4.0);
    /// assert_eq!((m.a, m.b, m.c, m.d), (1.0, 2.0, 3.0, 4.0));
    /// ```
    #[must_use]
    pub fn new(a: C, b: C, c: C, d: C) -> Self {
        Mobius { a, b, c, d }
    }

    /// The determinant `ad - bc`; the map is invertible when it is not zero.
    ///
    /// ```
    /// use zplane_poly::Mobius;
    /// // (x + 1)/(-x + 1): 1·1 - 1·(-1) = 2.
    /// assert_eq!(Mobius::new(1.0, 1.0, -1.0, 1.0).det(), 2.0);
    /// ```
    #[must_use]
    pub fn det(&self) -> C {
        self.a.clone() * self.d.clone() - self.b.clone() * self.c.clone()
    }

    /// The inverse map up to a scalar, `(d x - b)/(-c x + a)`.
    ///
    /// ```
    /// use zplane_poly::Mobius;
    /// let m = Mobius::new(1.0, 1.0, -1.0, 1.0);
    /// // (x - 1)/(x + 1); composed with m it is the identity scaled by det = 2.
    /// assert_eq!(m.inverse(), Mobius::new(1.0, -1.0, 1.0, 1.0));
    /// assert_eq!(m.compose(&m.inverse()), Mobius::new(2.0, 0.0, 0.0, 2.0));
    /// ```
    #[must_use]
    pub fn inverse(&self) -> Self {
        Mobius { a: self.d.clone(), b: -self.b.clone(), c: -self.c.clone(), d: self.a.clone() }
    }

    /// The composition `self ∘ other`: `x ↦ self(other(x))`.
    ///
    /// ```
    /// use zplane_poly::Mobius;
    /// // w -> (1 + w)/(1 - w) twice: (1 - w + 1 + w)/(1 - w - 1 - w) = -1/w.
    /// let m = Mobius::new(1.0, 1.0, -1.0, 1.0);
    /// assert_eq!(m.compose(&m), Mobius::new(0.0, 2.0, -2.0, 0.0));
    /// ```
    #[must_use]
    pub fn compose(&self, o: &Self) -> Self {
        let m = |p: &C, q: &C| p.clone() * q.clone();
        Mobius {
            a: m(&self.a, &o.a) + m(&self.b, &o.c),
            b: m(&self.a, &o.b) + m(&self.b, &o.d),
            c: m(&self.c, &o.a) + m(&self.d, &o.c),
            d: m(&self.c, &o.b) + m(&self.d, &o.d),
        }
    }
}

impl<C: Coeff> Poly<C> {
    /// `P((a x + b)/(c x + d)) · (c x + d)^n` with `n` the degree of `P`.
    ///
    /// # Examples
    /// Example 4.5.3 of the textbook: `z = (1 + w)/(1 - w)`.
    /// ```
    /// use zplane_poly::{Mobius, Poly, Q};
    /// let p: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
    /// let one = Q::from_integer(1.into());
    /// let m = Mobius::new(one.clone(), one.clone(), -one.clone(), one);
    /// assert_eq!(p.mobius(&m).to_string(), "4.8z^3 + 3.2z^2 + 0.8z - 0.8");
    /// ```
    #[must_use]
    pub fn mobius(&self, m: &Mobius<C>) -> Self {
        self.mobius_unchecked(m, self.degree().unwrap_or(0))
    }

    /// `P((a x + b)/(c x + d)) · (c x + d)^n` for a stated `n >= deg P`
    /// (numerator and denominator of a rational function are mapped with the
    /// same `n`; [`Poly::mobius_ratio`] does that for both at once).
    ///
    /// # Errors
    /// [`PolyError::PowerBelowDegree`] if `n` is less than the degree of `P`:
    /// the result would not be a polynomial.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Mobius, Poly, PolyError, Q};
    /// // (z - 1) at z = (1 + w)/(1 - w), times (1 - w)^2: 2w (1 - w).
    /// let p: Poly<Q> = "z - 1".parse().unwrap();
    /// let one = Q::from_integer(1.into());
    /// let m = Mobius::new(one.clone(), one.clone(), -one.clone(), one);
    /// assert_eq!(p.mobius_deg(&m, 2).unwrap().to_string(), "-2z^2 + 2z");
    /// assert_eq!(p.mobius_deg(&m, 0), Err(PolyError::PowerBelowDegree { n: 0, degree: 1 }));
    /// ```
    pub fn mobius_deg(&self, m: &Mobius<C>, n: usize) -> Result<Self, PolyError> {
        let degree = self.degree().unwrap_or(0);
        if n < degree && !self.is_zero() {
            return Err(PolyError::PowerBelowDegree { n, degree });
        }
        Ok(self.mobius_unchecked(m, n))
    }

    /// The rational function `num/den` at `x = (a y + b)/(c y + d)`:
    /// numerator and denominator both multiplied by `(c y + d)^n`, `n` the
    /// larger of their degrees, so the ratio is the substituted function
    /// itself and both are polynomials.
    ///
    /// # Examples
    /// The map `z = (1 + w)/(1 - w)` of Example 4.5.3 on `1/(z - 0.5)`:
    /// `(1 - w)/(0.5 + 1.5 w)` (worked by hand: `z - 0.5 = (0.5 + 1.5 w)/(1 - w)`).
    /// ```
    /// use zplane_poly::{Mobius, Poly, Q};
    /// let num: Poly<Q> = "1".parse().unwrap();
    /// let den: Poly<Q> = "z - 0.5".parse().unwrap();
    /// let one = Q::from_integer(1.into());
    /// let m = Mobius::new(one.clone(), one.clone(), -one.clone(), one);
    /// let (n, d) = Poly::mobius_ratio(&num, &den, &m);
    /// assert_eq!(n.to_string(), "-z + 1");
    /// assert_eq!(d.to_string(), "1.5z + 0.5");
    /// ```
    #[must_use]
    pub fn mobius_ratio(num: &Self, den: &Self, m: &Mobius<C>) -> (Self, Self) {
        let n = num.degree().unwrap_or(0).max(den.degree().unwrap_or(0));
        (num.mobius_unchecked(m, n), den.mobius_unchecked(m, n))
    }

    /// [`Poly::mobius_deg`] for `n` known to be at least the degree.
    fn mobius_unchecked(&self, m: &Mobius<C>, n: usize) -> Self {
        if self.is_zero() {
            return self.clone();
        }
        let deg = self.degree().unwrap_or(0);
        debug_assert!(n >= deg, "mobius_unchecked: n = {n} below the degree {deg}");
        let num = Poly::from_ascending(vec![m.b.clone(), m.a.clone()]);
        let den = Poly::from_ascending(vec![m.d.clone(), m.c.clone()]);
        // Powers of the denominator, highest first used: (c x + d)^(n-k).
        let mut den_pows = vec![Poly::one()];
        for _ in 0..n {
            let next = den_pows.last().map(|p| p * &den).unwrap_or_default();
            den_pows.push(next);
        }
        let mut acc = Poly::zero();
        let mut num_pow = Poly::one();
        for k in 0..=deg {
            let pk = &self.c[k];
            if !pk.is_zero() {
                acc += (&num_pow * &den_pows[n - k]).scale(pk);
            }
            num_pow = &num_pow * &num;
        }
        acc.with_var(self.var)
    }
}
