//! Bilinear maps between the z-plane and the w-plane, `w = c (z-1)/(z+1)`,
//! and the frequency warping of Tustin's map.
//!
//! The map is the Möbius substitution `z = (c + w)/(c - w)` applied to
//! numerator and denominator with the same degree `N = max(deg num, deg den)`,
//! so a strictly proper `G(z)` gains zeros at `w = c` (the exam's `(w/10000 -
//! 1)` factors, `c = 2/T = 10000`). With exact coefficients and an exact scale
//! the map is exact, and mapping back returns the same function.
//!
//! # References
//! Textbook chapter 4, sections 4.5 (before Routh, `c = 1`) and 4.7
//! (Tustin, `c = 2/T`, Example 4.7.1); exam problem 5, equations (5.2)–(5.4).

use zplane_poly::{FieldCoeff, Mobius, Poly, Q, coeff::f64_to_q};

use crate::domain::{SamplePeriod, W, WScale, Z};
use crate::error::TfError;
use crate::tf::Tf;

fn scale_in<C: FieldCoeff>(c: &WScale) -> C {
    match c.exact() {
        Some(q) => C::from_q(q),
        // A finite f64 is a dyadic rational; this is its exact value.
        None => C::from_q(&f64_to_q(c.value()).unwrap_or_else(|| Q::from_integer(1.into()))),
    }
}

fn map<C: FieldCoeff>(num: &Poly<C>, den: &Poly<C>, m: &Mobius<C>) -> (Poly<C>, Poly<C>) {
    Poly::mobius_ratio(num, den, m)
}

impl<C: FieldCoeff> Tf<Z, C> {
    /// The w-plane function `G(w) = G(z)` at `z = (c + w)/(c - w)`, for the
    /// scale of `w` (which should remember this function's sample period if
    /// it is to be mapped back without one; [`to_w_tustin`](Self::to_w_tustin) does).
    ///
    /// # Examples
    /// The unit map `c = 1` that section 4.5 of the textbook uses before Routh:
    /// `1/(z - 0.5)` at `z = (1 + w)/(1 - w)` is `(1 - w)/(0.5 + 1.5w)`.
    /// ```
    /// use zplane_tf::{Tf, W, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("1/(z - 0.5)", Z::new(1.0)).unwrap();
    /// assert_eq!(g.to_w(W::unit()).to_string(), "(-2/3 w + 2/3)/(w + 1/3)");
    /// ```
    #[must_use]
    pub fn to_w(&self, w: W) -> Tf<W, C> {
        let c: C = scale_in(w.scale());
        // z = (1·w + c)/(-1·w + c)
        let m = Mobius::new(C::one(), c.clone(), -C::one(), c);
        let (num, den) = map(&self.num, &self.den, &m);
        // An invertible Möbius map keeps coprime polynomials coprime, so the
        // exact gcd need not be taken again.
        Tf::build(num, den, w, false).unwrap_or_else(|e| panic!("{e}"))
    }

    /// Tustin's map `w = (2/T)(z-1)/(z+1)`, exact when `T` is (the w-plane
    /// remembers `T`).
    ///
    /// # Examples
    /// Example 4.7.1 (golden `002.4.7.1.Gw`): `G(w) = 2(1 - 0.05w)/(1 + 1.000833w)` exactly.
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("0.1903/(z - 0.9048)", Z::new(0.1)).unwrap();
    /// let gw = g.to_w_tustin();
    /// assert_eq!(gw.w_scale().unwrap().exact().unwrap().to_string(), "20");
    /// assert_eq!(gw.to_z().unwrap(), g);
    /// ```
    #[must_use]
    pub fn to_w_tustin(&self) -> Tf<W, C> {
        self.to_w(W::tustin(self.sample_period()))
    }
}

impl<C: FieldCoeff> Tf<W, C> {
    /// Maps back to the z-plane with the sample period the w-plane remembers.
    ///
    /// # Errors
    /// [`TfError::NoSamplePeriod`] when it remembers none; use
    /// [`to_z_with`](Self::to_z_with).
    ///
    /// # Examples
    /// The w-plane image of Tustin's map goes back to the same `G(z)`, exactly.
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("0.1903/(z - 0.9048)", Z::new(0.1))?;
    /// assert_eq!(g.to_w_tustin().to_z()?, g);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn to_z(&self) -> Result<Tf<Z, C>, TfError> {
        let t = self.domain.sample_period().ok_or(TfError::NoSamplePeriod)?.clone();
        Ok(self.to_z_with(t))
    }

    /// Maps back to the z-plane, `G(z) = G(w)` at `w = c (z-1)/(z+1)`, giving
    /// the result the sample period `t`.
    ///
    /// # Examples
    /// With `c = 1`, `w = (z - 1)/(z + 1)`: `1/(w + 1)` is `(z + 1)/(2z)` (by hand).
    /// ```
    /// use zplane_tf::{SamplePeriod, Tf, W};
    /// use zplane_poly::Q;
    /// let g = Tf::<W, Q>::parse("1/(w + 1)", W::unit())?;
    /// let z = g.to_z_with(SamplePeriod::new(1.0));
    /// assert_eq!(z.to_string(), "(0.5z + 0.5)/z");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn to_z_with(&self, t: SamplePeriod) -> Tf<Z, C> {
        let c: C = scale_in(self.domain.scale());
        // w = (c·z - c)/(1·z + 1)
        let m = Mobius::new(c.clone(), -c, C::one(), C::one());
        let (num, den) = map(&self.num, &self.den, &m);
        Tf::build(num, den, Z::with_period(t), false).unwrap_or_else(|e| panic!("{e}"))
    }
}

/// Tustin's frequency warping: the w-plane frequency `v = (2/T) tan(ωT/2)`
/// at which `G(w = jv)` equals `G(z = e^{jωT})`.
///
/// # Examples
/// Exam (5.4): at 100 Hz and `T = 0.2 ms`, `v ≈ ω` since `ω ≪ π/T`.
/// ```
/// use zplane_tf::{unwarp, warp};
/// let w = 2.0 * std::f64::consts::PI * 100.0;
/// let v = warp(w, 0.0002);
/// assert!((v - w) / w < 4e-3);
/// assert!((unwarp(v, 0.0002) - w).abs() < 1e-9);
/// ```
#[must_use]
pub fn warp(omega: f64, t: f64) -> f64 {
    (2.0 / t) * (omega * t / 2.0).tan()
}

/// The inverse warping `ω = (2/T) atan(vT/2)`.
///
/// # Examples
/// `v = 2/T` is `ωT/2 = atan(1) = π/4`, so `ω = π/(2T)` (by hand).
/// ```
/// let w = zplane_tf::unwarp(20.0, 0.1);
/// assert!((w - std::f64::consts::PI / 0.2).abs() < 1e-12);
/// ```
#[must_use]
pub fn unwarp(v: f64, t: f64) -> f64 {
    (2.0 / t) * (v * t / 2.0).atan()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_with_any_scale() {
        let g =
            Tf::<Z, Q>::parse("(z + 1)(z - 0.25)/((z - 1)(z^2 - z + 0.5))", Z::new(0.1)).unwrap();
        for c in ["1", "20", "-3/7"] {
            let c: Poly<Q> = c.parse().unwrap();
            let scale = WScale::try_exact(c.coeff(0)).unwrap();
            let gw = g.to_w(W::with_scale(scale));
            assert_eq!(gw.to_z_with(SamplePeriod::new(0.1)), g);
        }
        let gw = g.to_w(W::unit());
        assert_eq!(gw.to_z().unwrap_err(), TfError::NoSamplePeriod);
    }
}
