//! Numeric helpers: evaluating symbolic transfer functions, rounding for
//! display, and the coefficient lists of the quantities.

use std::collections::HashMap;

use zplane_poly::{Poly, Q};
use zplane_sym::{RatFn, Symbol};
use zplane_tf::{Tf, Z};

use crate::{MotorError, Value};

/// `x` rounded to `n` significant digits and printed without trailing zeros
/// (`551.2494617`, `2.675604913e6`; fixed point from 10^-3 to below 10^6): the fixed precision of the snapshots
/// and the text table, stable across platforms.
///
/// # Examples
/// ```
/// use zplane_motor::project::round_sig;
/// assert_eq!(round_sig(551.24946168, 7), "551.2495");
/// assert_eq!(round_sig(267560.49127, 5), "267560");
/// assert_eq!(round_sig(2675604.9127, 5), "2.6756e6");
/// assert_eq!(round_sig(-0.00612088974, 4), "-0.006121");
/// assert_eq!(round_sig(0.0, 4), "0");
/// ```
#[must_use]
pub fn round_sig(x: f64, n: usize) -> String {
    let n = n.max(1);
    if x == 0.0 || !x.is_finite() {
        return if x == 0.0 { "0".into() } else { x.to_string() };
    }
    // Round through the scientific form, which rounds to n digits exactly once.
    let s = format!("{:.*e}", n - 1, x);
    let (mant, exp) = s.split_once('e').unwrap_or((&s, "0"));
    let e: i32 = exp.parse().unwrap_or(0);
    let trim = |t: &str| -> String {
        if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            t.to_string()
        }
    };
    if (-3..6).contains(&e) {
        let v: f64 = s.parse().unwrap_or(x);
        let decimals = (n as i32 - 1 - e).max(0) as usize;
        let t = format!("{v:.decimals$}");
        // -0 after rounding a tiny negative is still printed with its sign.
        trim(&t)
    } else {
        format!("{}e{e}", trim(mant))
    }
}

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

#[cfg(test)]
mod tests {
    use super::round_sig;

    #[test]
    fn rounding_keeps_the_digits_asked_for() {
        assert_eq!(round_sig(0.880492433, 10), "0.880492433");
        assert_eq!(round_sig(1.0 / 3.0, 10), "0.3333333333");
        assert_eq!(round_sig(7.0 / 37500.0, 10), "1.866666667e-4");
        assert_eq!(round_sig(999999.99, 3), "1e6");
    }
}
