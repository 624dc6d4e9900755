//! Numeric helpers: evaluating symbolic transfer functions and the
//! coefficient lists of the quantities.

use std::collections::HashMap;

use zplane_poly::{Poly, Q};
use zplane_sym::{RatFn, Symbol};
use zplane_tf::{Tf, Z};

use crate::{MotorError, Value};

/// A polynomial's coefficients, highest power first, as `f64`.
pub(crate) fn descending_f64(p: &Poly<f64>) -> Vec<f64> {
    p.to_descending()
}

/// The numerator and denominator of a z-domain function as quantities' values.
pub(crate) fn tf_values(g: &Tf<Z, f64>) -> (Value, Value) {
    (
        Value::Coeffs { var: "z", values: descending_f64(g.num()) },
        Value::Coeffs { var: "z", values: descending_f64(g.den()) },
    )
}

/// Evaluates every coefficient of a symbolic pulse transfer function.
pub(crate) fn eval_tf(
    g: &Tf<Z, RatFn>,
    values: &HashMap<Symbol, f64>,
    what: &'static str,
) -> Result<Tf<Z, f64>, MotorError> {
    let ev = |p: &Poly<RatFn>| -> Result<Poly<f64>, MotorError> {
        let c: Result<Vec<f64>, MotorError> =
            p.coeffs().iter().map(|c| super::symbols::eval(c, values, what)).collect();
        Ok(Poly::from_ascending(c?))
    };
    Ok(Tf::try_new(ev(g.num())?, ev(g.den())?, g.domain().clone())?)
}

/// Evaluates a symbolic pulse transfer function exactly, when no atom is left
/// after substituting the parameters (the integrators of A-1).
pub(crate) fn eval_tf_exact(
    g: &Tf<Z, RatFn>,
    values: &HashMap<Symbol, Q>,
) -> Result<Tf<Z, Q>, MotorError> {
    let ev = |p: &Poly<RatFn>| -> Result<Poly<Q>, MotorError> {
        let c: Result<Vec<Q>, _> = p.coeffs().iter().map(|c| c.eval_q(values)).collect();
        Ok(Poly::from_ascending(c?))
    };
    Ok(Tf::try_new(ev(g.num())?, ev(g.den())?, g.domain().clone())?)
}

/// The z domain of the motor's sample period, exactly.
pub(crate) fn z_domain(t: &Q) -> Result<Z, MotorError> {
    Ok(Z::with_period(zplane_tf::SamplePeriod::try_exact(t.clone())?))
}
