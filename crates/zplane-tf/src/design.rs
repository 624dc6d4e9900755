//! Direct controller design in the z-plane: the controller that makes a unity
//! feedback loop around a plant `N(z)` equal a desired closed loop `G_dr(z)`,
//! and the feedforward inverse of a plant with the least delay that makes it
//! causal.
//!
//! From `G_dr = C N/(1 + C N)`, `C = G_dr/(N (1 - G_dr))` (exam (1.5), (2.3)).
//! The result is causal only if `G_dr` delays at least as much as `N`: a
//! plant with one sample of delay cannot be made to follow its command within
//! the same sample, so `G_dr = 1` is impossible (exam problem 3) and the
//! deadbeat `G_dr = z^-1` is the fastest.
//!
//! # References
//! Exam on digital current control, problems 1–4, equations (1.1)–(4.8).

use zplane_poly::{FieldCoeff, Poly};

use crate::domain::{Domain, Z};
use crate::error::TfError;
use crate::tf::Tf;

/// The controller `C = G_dr/(N (1 - G_dr))` that gives the unity-feedback
/// loop `C N/(1 + C N)` the closed-loop function `desired`.
///
/// # Errors
/// * [`TfError::UnityClosedLoop`] for `G_dr = 1` (`1 + C N = C N`, i.e. `1 = 0`);
/// * [`TfError::NonCausalController`] when `G_dr` delays less than the plant,
///   with both delays in the error;
/// * [`TfError::ZeroPlant`] for a zero plant, and sample-period mismatches.
///
/// # Examples
/// Exam problem 2, deadbeat `G_dr = z^-1` (golden `001.P2.Cdb`):
/// `C_db = (1/B1)(z - A1)/(z - 1)`.
/// ```
/// use zplane_tf::{direct_design, Tf, Z};
/// use zplane_poly::Q;
/// let t = Z::new(0.0002);
/// let nsd = Tf::<Z, Q>::parse("0.5 z^-1/(1 - 0.25 z^-1)", t.clone()).unwrap();
/// let c = direct_design(&nsd, &Tf::parse("z^-1", t.clone()).unwrap()).unwrap();
/// assert_eq!(c.to_string(), "(2z - 0.5)/(z - 1)");
/// let e = direct_design(&nsd, &Tf::one(t)).unwrap_err();
/// assert!(e.to_string().contains("1 = 0"));
/// ```
pub fn direct_design<C: FieldCoeff>(
    plant: &Tf<Z, C>,
    desired: &Tf<Z, C>,
) -> Result<Tf<Z, C>, TfError> {
    if plant.is_zero() {
        return Err(TfError::ZeroPlant);
    }
    let domain = plant.domain.unify(&desired.domain)?;
    // With G_dr = a/b and N = n/d: 1 - G_dr = (b - a)/b, and
    // C = (a/b) / ((n/d)(b - a)/b) = a d / (n (b - a)); b cancels by construction,
    // so float coefficients do not leave a near-common factor behind.
    let b_minus_a = &desired.den - &desired.num;
    if b_minus_a.is_zero() {
        return Err(TfError::UnityClosedLoop);
    }
    let num = &desired.num * &plant.den;
    let den = &plant.num * &b_minus_a;
    let c = Tf::try_new(num, den, domain)?;
    if !c.is_causal() {
        return Err(TfError::NonCausalController {
            num_degree: c.num.degree().unwrap_or(0),
            den_degree: c.den.degree().unwrap_or(0),
            plant_delay: plant.relative_degree(),
            desired_delay: desired.relative_degree(),
        });
    }
    Ok(c)
}

/// The feedforward inverse `z^-d N(z)^-1` with the least delay `d` that makes
/// it causal (`d` the plant's relative degree), and that `d`.
///
/// The exact inverse `N^-1` of a plant with delay is not causal (exam (4.3):
/// `NSD^-1 = (z - A1)/B1`); `z^-d N^-1` tracks the command `d` samples late
/// (exam (4.4)). A plant zero outside the unit circle becomes an unstable
/// pole of the inverse; that is the caller's to judge (see [`Tf::poles`]).
///
/// # Errors
/// [`TfError::ZeroPlant`] for a zero plant.
///
/// # Examples
/// Exam problem 4 (golden `001.P4.CFF`): `CFF = (z - A1)/(B1 z)`.
/// ```
/// use zplane_tf::{feedforward_inverse, Tf, Z};
/// use zplane_poly::Q;
/// let nsd = Tf::<Z, Q>::parse("0.5 z^-1/(1 - 0.25 z^-1)", Z::new(0.0002)).unwrap();
/// let (cff, d) = feedforward_inverse(&nsd).unwrap();
/// assert_eq!((cff.to_string(), d), ("(2z - 0.5)/z".to_string(), 1));
/// ```
pub fn feedforward_inverse<C: FieldCoeff>(plant: &Tf<Z, C>) -> Result<(Tf<Z, C>, usize), TfError> {
    if plant.is_zero() {
        return Err(TfError::ZeroPlant);
    }
    let d = plant.relative_degree().max(0) as usize;
    // z^-d · den/num = den / (num z^d)
    let inv = Tf::try_new(plant.den.clone(), plant.num.shift_up(d), plant.domain.clone())?;
    Ok((inv, d))
}

/// The desired first-order closed loop of exam (1.2),
/// `G_dr = (K/(1 - z^-1))/(1 + K/(1 - z^-1)) = K/(z - (1 - K))`, with
/// `K = 1 - e^{-BW T}` given.
///
/// # Examples
/// ```
/// use zplane_tf::{first_order_loop, Tf, Z};
/// use zplane_poly::Q;
/// let k = Q::new(1.into(), 4.into());
/// let g = first_order_loop(k, Z::new(0.0002));
/// assert_eq!(g.to_string(), "0.25/(z - 0.75)");
/// assert_eq!(g.dc_gain().unwrap().to_string(), "1");
/// ```
#[must_use]
pub fn first_order_loop<C: FieldCoeff>(k: C, domain: Z) -> Tf<Z, C> {
    let den = Poly::from_ascending(vec![k.clone() - C::one(), C::one()]);
    Tf::new(Poly::constant(k), den, domain)
}

#[cfg(test)]
mod tests {
    use super::*;
    use zplane_poly::Q;

    #[test]
    fn too_fast_a_loop_is_refused_with_both_delays() {
        let t = Z::new(0.0002);
        // A plant with two samples of delay cannot follow a one-sample deadbeat loop.
        let plant = Tf::<Z, Q>::parse("z^-2/(1 - 0.5z^-1)", t.clone()).unwrap();
        let e = direct_design(&plant, &Tf::parse("z^-1", t).unwrap()).unwrap_err();
        assert_eq!(
            e,
            TfError::NonCausalController {
                num_degree: 2,
                den_degree: 1,
                plant_delay: 2,
                desired_delay: 1
            }
        );
        assert!(e.to_string().contains("at least as much as the plant (2 samples), found 1"));
    }
}
