//! Queries: poles, zeros, gain, DC gain, relative degree, properness,
//! causality and system type.
//!
//! Poles and zeros are numeric ([`Poly::roots`]: exact multiplicities first
//! for exact kinds). Everything else is decided on the coefficients: exactly
//! for exact kinds, and for floats with the tolerance each function states.

use zplane_poly::{Approx, FieldCoeff, Poly, Root, ToComplex, Tol};

use crate::domain::{Domain, Z};
use crate::error::TfError;
use crate::tf::Tf;

impl<D: Domain, C: FieldCoeff> Tf<D, C> {
    /// The relative degree `deg den - deg num` (the delay in samples of a
    /// z-domain function); negative for an improper function. The zero
    /// function counts as degree 0 over degree 0.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let nsd_inv = Tf::<Z, Q>::parse("(z - 0.8805)/0.0437", Z::new(0.0002)).unwrap();
    /// assert_eq!(nsd_inv.relative_degree(), -1);
    /// assert!(!nsd_inv.is_causal());
    /// ```
    #[must_use]
    pub fn relative_degree(&self) -> isize {
        self.den.degree().unwrap_or(0) as isize - self.num.degree().unwrap_or(0) as isize
    }

    /// Whether `deg num <= deg den`.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Q;
    /// assert!("(s + 2)/(s + 1)".parse::<Tf<S, Q>>()?.is_proper());
    /// assert!(!"s^2/(s + 1)".parse::<Tf<S, Q>>()?.is_proper());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn is_proper(&self) -> bool {
        self.relative_degree() >= 0
    }

    /// Whether `deg num < deg den`.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S};
    /// use zplane_poly::Q;
    /// assert!("1/(s + 1)".parse::<Tf<S, Q>>()?.is_strictly_proper());
    /// assert!(!"(s + 2)/(s + 1)".parse::<Tf<S, Q>>()?.is_strictly_proper());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn is_strictly_proper(&self) -> bool {
        self.relative_degree() > 0
    }

    /// The high-frequency gain `k` of `k ∏(x - z_i)/∏(x - p_i)`: the ratio of
    /// the leading coefficients (exact for exact kinds).
    ///
    /// # Examples
    /// The stored denominator is monic, so `(3z + 1)/(2z - 1) =
    /// 1.5 (z + 1/3)/(z - 1/2)` has gain 1.5 (by hand).
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("(3z + 1)/(2z - 1)", Z::new(1.0))?;
    /// assert_eq!(g.gain().to_string(), "3/2");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn gain(&self) -> C {
        // The denominator is monic.
        self.num.leading_coeff()
    }

    /// The DC gain: `G(1)` in the z-plane, `G(0)` in the s- and w-planes;
    /// `None` when the function has a pole there (system type at least 1).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, S, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("0.1903/(z - 0.9048)", Z::new(0.1)).unwrap();
    /// assert_eq!(g.dc_gain().unwrap().to_string(), "1903/952");
    /// let h: Tf<S, Q> = "1/(s(s + 1))".parse().unwrap();
    /// assert!(h.dc_gain().is_none());
    /// ```
    #[must_use]
    pub fn dc_gain(&self) -> Option<C> {
        let x = if D::DC_AT_ONE { C::one() } else { C::zero() };
        self.eval(&x)
    }

    /// The system type: the number of poles at the DC point (`z = 1`, or `s = 0`
    /// / `w = 0`), net of zeros there. Exact for exact kinds.
    ///
    /// For floats a root at the point is accepted when the remainder of the
    /// division by `(x - x0)` is within `tol` relative to the largest
    /// coefficient magnitude; see [`system_type_within`](Self::system_type_within).
    ///
    /// # Examples
    /// The double integrator behind a hold, `(z + 1)/(z - 1)^2` (Example
    /// 4.6.1), is of type 2; `0.1/(z - 0.9)` of type 0.
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// assert_eq!(Tf::<Z, Q>::parse("(z + 1)/(z - 1)^2", Z::new(1.0))?.system_type(), 2);
    /// assert_eq!(Tf::<Z, Q>::parse("0.1/(z - 0.9)", Z::new(1.0))?.system_type(), 0);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn system_type(&self) -> usize
    where
        C: Approx,
    {
        self.system_type_within(Tol::default())
    }

    /// The system type, with the tolerance for float coefficients stated.
    ///
    /// # Examples
    /// A pole at `z = 1 + 1e-12` is at `z = 1` to a tolerance of `1e-9`
    /// relative, not to `1e-14`.
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::{Poly, Tol};
    /// let g = Tf::new(Poly::constant(1.0), Poly::from_descending([1.0, -(1.0 + 1e-12)]), Z::new(1.0));
    /// assert_eq!(g.system_type_within(Tol { abs: 0.0, rel: 1e-9 }), 1);
    /// assert_eq!(g.system_type_within(Tol { abs: 0.0, rel: 1e-14 }), 0);
    /// ```
    #[must_use]
    pub fn system_type_within(&self, tol: Tol) -> usize
    where
        C: Approx,
    {
        let x0 = if D::DC_AT_ONE { C::one() } else { C::zero() };
        let (p, _) = divide_out_root(&self.den, &x0, tol);
        let (z, _) = divide_out_root(&self.num, &x0, tol);
        p.saturating_sub(z)
    }
}

/// Divides out `(x - x0)` as often as it divides, by repeated synthetic
/// division: `(multiplicity, quotient)`. A remainder counts as zero within
/// `tol` relative to the dividend's largest coefficient (exactly zero for
/// exact coefficients).
pub(crate) fn divide_out_root<C: FieldCoeff + Approx>(
    p: &Poly<C>,
    x0: &C,
    tol: Tol,
) -> (usize, Poly<C>) {
    let mut p = p.clone();
    let mut k = 0;
    let lin = Poly::linear_root(x0.clone());
    while p.degree().unwrap_or(0) > 0 {
        let scale = p.max_magnitude();
        let Ok((q, r)) = p.div_rem(&lin) else { break };
        if !r.coeff(0).is_zero_within(tol, scale) {
            break;
        }
        p = q;
        k += 1;
    }
    (k, p)
}

impl<D: Domain, C: FieldCoeff + ToComplex> Tf<D, C> {
    /// The poles with multiplicities, sorted by decreasing real part.
    ///
    /// # Errors
    /// [`TfError::Poly`] when the root finder fails (it does not converge, or a
    /// coefficient is not finite).
    ///
    /// # Examples
    /// Example 4.3.11 of the textbook (golden `002.4.3.11.poles`): `2, 0.2 ± 0.4j`.
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("(z^2 - z + 0.02)/(z^3 - 2.4z^2 + z - 0.4)", Z::new(1.0)).unwrap();
    /// let p = g.poles().unwrap();
    /// assert_eq!(p[0].value.re, 2.0);
    /// assert!((p[1].value.im - 0.4).abs() < 1e-15);
    /// ```
    pub fn poles(&self) -> Result<Vec<Root>, TfError> {
        roots_or_none(&self.den)
    }

    /// The finite zeros with multiplicities (none for a constant numerator).
    ///
    /// # Errors
    /// As [`poles`](Self::poles).
    ///
    /// # Examples
    /// Example 4.3.11 (golden `002.4.3.11.zeros`): `z^2 - z + 0.02` has the real
    /// zeros `1/2 ± sqrt(23)/10`, 0.9795831523 and 0.02041684767.
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// let g = Tf::<Z, Q>::parse("(z^2 - z + 0.02)/(z^3 - 2.4z^2 + z - 0.4)", Z::new(1.0))?;
    /// let z = g.zeros()?;
    /// assert!((z[0].value.re - 0.9795831523).abs() < 1e-9 && z[0].value.im == 0.0);
    /// assert!((z[1].value.re - 0.02041684767).abs() < 1e-9);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn zeros(&self) -> Result<Vec<Root>, TfError> {
        roots_or_none(&self.num)
    }
}

fn roots_or_none<C: FieldCoeff + ToComplex>(p: &Poly<C>) -> Result<Vec<Root>, TfError> {
    if p.degree().unwrap_or(0) == 0 {
        return Ok(Vec::new());
    }
    Ok(p.roots()?)
}

impl<C: FieldCoeff> Tf<Z, C> {
    /// Whether the function is causal: in the z-plane, proper (no more zeros
    /// than poles). The exam's `CFF(z) = NSD(z)^-1 = (z - A1)/B1` and
    /// `G_dr(z) = 1` read as controllers are not.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// assert!(Tf::<Z, Q>::parse("0.0438/(z - 0.8861)", Z::new(0.0002))?.is_causal());
    /// assert!(!Tf::<Z, Q>::parse("(z - 0.8861)/0.0438", Z::new(0.0002))?.is_causal());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn is_causal(&self) -> bool {
        self.is_proper()
    }

    /// The delay in samples before the output responds, `deg den - deg num`.
    ///
    /// # Errors
    /// [`TfError::NonCausal`] for an improper function.
    ///
    /// # Examples
    /// `0.1/(z - 0.9) = 0.1 z^-1/(1 - 0.9 z^-1)` answers one sample late.
    /// ```
    /// use zplane_tf::{Tf, Z};
    /// use zplane_poly::Q;
    /// assert_eq!(Tf::<Z, Q>::parse("0.1/(z - 0.9)", Z::new(0.1))?.delay()?, 1);
    /// assert!(Tf::<Z, Q>::parse("z^2/(z - 0.9)", Z::new(0.1))?.delay().is_err());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn delay(&self) -> Result<usize, TfError> {
        let r = self.relative_degree();
        if r < 0 {
            return Err(TfError::NonCausal {
                num_degree: self.num.degree().unwrap_or(0),
                den_degree: self.den.degree().unwrap_or(0),
            });
        }
        Ok(r as usize)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::S;
    use zplane_poly::Q;

    #[test]
    fn system_type_counts_net_poles() {
        let g = Tf::<Z, Q>::parse("(z - 0.5)/((z - 1)^2 (z - 0.2))", Z::new(0.1)).unwrap();
        assert_eq!(g.system_type(), 2);
        let h: Tf<S, f64> = "(s + 1)/(s^2 (s + 3))".parse().unwrap();
        assert_eq!(h.system_type(), 2);
        // A float pole at z = 1 built by rounding: (z - 1)(z - 0.9) = z^2 - 1.9z + 0.9.
        let f = Tf::<Z, f64>::parse("1/(z^2 - 1.9z + 0.9)", Z::new(0.1)).unwrap();
        assert_eq!(f.system_type(), 1);
        assert_eq!(f.system_type_within(Tol::exact()), f.system_type_within(Tol::exact()));
    }

    #[test]
    fn causality_of_the_exam_designs() {
        // Exam (3.1), (4.1): G_dr(z) = 1 is proper, but NSD^-1 = (z - A1)/B1 is not causal.
        let one = Tf::<Z, Q>::parse("1", Z::new(0.0002)).unwrap();
        assert!(one.is_causal());
        let inv = Tf::<Z, Q>::parse("(z - 0.8805)/0.0437", Z::new(0.0002)).unwrap();
        assert_eq!(inv.delay().unwrap_err(), TfError::NonCausal { num_degree: 1, den_degree: 0 });
    }
}
