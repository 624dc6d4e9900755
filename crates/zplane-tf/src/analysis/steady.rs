//! The final value theorem, steady-state errors and the error constants
//! `K_p`, `K_v`, `K_a` of a unity-feedback loop.
//!
//! Final value theorem (textbook §4.4): `lim_{k→∞} y(k) = lim_{z→1} (z - 1) Y(z)`
//! when the limit exists, that is when every pole of `Y` lies strictly inside
//! the unit circle except a simple pole at `z = 1`. Over [`Q`] that
//! condition is decided exactly (root counting, no root computed); over
//! floats from the computed poles, a pole counting as on the circle when
//! `||p| - 1| <= 1e-9` (and at `z = 1` when the division remainder is within
//! [`Tol::default`] of zero relative to the largest coefficient).
//!
//! Error constants (unity feedback, open loop `G(z)`, sample period `T`):
//! `K_p = lim G(z)`, `K_v = lim (z - 1) G(z) / T`, `K_a = lim (z - 1)^2 G(z) / T^2`
//! at `z → 1`; the steady-state errors to `1(t)`, `t` and `t^2/2` are
//! `1/(1 + K_p)`, `1/K_v` and `1/K_a`, valid when the closed loop is stable.

use std::fmt;

use num_traits::Zero;
use zplane_poly::{Approx, FieldCoeff, Poly, Q, ToComplex, Tol};

use super::num::Num;
use crate::domain::Z;
use crate::error::TfError;
use crate::query::divide_out_root;
use crate::tf::Tf;

/// The limit of `y(k)` as `k → ∞`.
///
/// # Examples
/// ```
/// use zplane_tf::{analysis::{final_value, FinalValue, Num}, Tf, Z};
/// use zplane_poly::Q;
/// let y = |s: &str| final_value(&Tf::<Z, Q>::parse(s, Z::new(1.0)).unwrap()).unwrap();
/// // The step response of 0.5/(z - 0.5): lim (z - 1)Y(z) = G(1) = 1 (final value theorem).
/// let one = Num::Exact(Q::from_integer(1.into()));
/// assert_eq!(y("0.5z/((z - 1)(z - 0.5))"), FinalValue::Value(one));
/// // 2^k grows; (-1)^k keeps alternating.
/// assert_eq!(y("z/(z - 2)"), FinalValue::Unbounded);
/// assert_eq!(y("z/(z + 1)"), FinalValue::Oscillates);
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum FinalValue {
    /// The limit exists and is this value (exact for exact input).
    Value(Num),
    /// `y(k)` grows without bound: a pole outside the unit circle, or a
    /// repeated pole at `z = 1`.
    Unbounded,
    /// `y(k)` keeps oscillating: a pole on the unit circle other than `z = 1`.
    Oscillates,
}

impl fmt::Display for FinalValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FinalValue::Value(v) => fmt::Display::fmt(v, f),
            FinalValue::Unbounded => f.write_str(
                "no final value: the response grows without bound (a pole outside the unit circle or a repeated pole at z = 1)",
            ),
            FinalValue::Oscillates => {
                f.write_str("no final value: a pole on the unit circle other than z = 1 keeps the response oscillating")
            }
        }
    }
}

/// A value as [`Num`]: exact for [`Q`], the real part otherwise.
pub(crate) fn to_num<C: ToComplex + 'static>(c: &C) -> Num {
    match c.as_rational() {
        Some(q) => Num::Exact(q.clone()),
        None => Num::Float(c.to_complex().re),
    }
}

/// Where the roots of a polynomial lie relative to the unit circle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) struct Disk {
    pub(crate) inside: usize,
    pub(crate) on: usize,
    pub(crate) outside: usize,
}

/// Counts roots inside, on and outside the unit circle: exactly over [`Q`],
/// from the computed roots otherwise (on the circle within `1e-9`).
pub(crate) fn disk_count<C: FieldCoeff + ToComplex + 'static>(
    p: &Poly<C>,
) -> Result<Disk, TfError> {
    if p.degree().unwrap_or(0) == 0 {
        return Ok(Disk::default());
    }
    if let Some(q) = p.as_rational() {
        let c = q.count_roots_in_unit_disk();
        return Ok(Disk { inside: c.inside, on: c.on, outside: c.outside });
    }
    let mut d = Disk::default();
    for r in p.roots()? {
        let m = r.value.norm();
        if (m - 1.0).abs() <= 1e-9 {
            d.on += r.multiplicity;
        } else if m < 1.0 {
            d.inside += r.multiplicity;
        } else {
            d.outside += r.multiplicity;
        }
    }
    Ok(d)
}

/// The final value `lim_{k→∞} y(k)` of the sequence with Z-transform `Y(z)`.
///
/// # Errors
/// The root finder's errors for float input ([`TfError::Poly`]).
///
/// # Examples
/// Example 4.4.1 (golden `002.4.4.1.y`): the step response of `2(1 - e^{-0.1})/(z - e^{-0.1})`
/// settles at the DC gain 2 (the seed prints 1). A ramp-like response has no final value.
/// ```
/// use zplane_tf::{analysis::{invz::step_transform, steady::{final_value, FinalValue}}, Tf, Z};
/// use zplane_poly::Q;
/// let g = Tf::<Z, Q>::parse("2(1 - 0.9)/(z - 0.9)", Z::new(0.2))?;
/// let v = final_value(&step_transform(&g)?)?;
/// assert_eq!(v.to_string(), "2");
/// let h = Tf::<Z, Q>::parse("1/(z - 1)", Z::new(0.2))?;
/// assert_eq!(final_value(&step_transform(&h)?)?, FinalValue::Unbounded);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn final_value<C: FieldCoeff + ToComplex + Approx + 'static>(
    y: &Tf<Z, C>,
) -> Result<FinalValue, TfError> {
    if y.is_zero() {
        return Ok(FinalValue::Value(to_num(&C::zero())));
    }
    let (m, d1) = divide_out_root(y.den(), &C::one(), Tol::default());
    if m >= 2 {
        return Ok(FinalValue::Unbounded);
    }
    let disk = disk_count(&d1)?;
    if disk.outside > 0 {
        return Ok(FinalValue::Unbounded);
    }
    if disk.on > 0 {
        return Ok(FinalValue::Oscillates);
    }
    if m == 0 {
        return Ok(FinalValue::Value(to_num(&C::zero())));
    }
    let one = C::one();
    Ok(FinalValue::Value(to_num(&(y.num().eval(&one) / d1.eval(&one)))))
}

/// An error constant or steady-state error: finite or infinite.
///
/// # Examples
/// ```
/// use zplane_tf::{analysis::{steady_state_error, Limit, Num}, Tf, Z};
/// use zplane_poly::Q;
/// // Type 0: K_p = G(1) = 0.5/0.5 = 1, step error 1/(1 + 1) = 1/2, ramp error ∞.
/// let e = steady_state_error(&Tf::<Z, Q>::parse("0.5/(z - 0.5)", Z::new(0.1))?)?;
/// assert_eq!(e.step, Limit::Finite(Num::Exact(Q::new(1.into(), 2.into()))));
/// assert_eq!(e.ramp, Limit::Infinite);
/// assert_eq!(e.ramp.to_string(), "∞");
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum Limit {
    /// A finite value (exact for exact input and an exact sample period).
    Finite(Num),
    /// Infinite.
    Infinite,
}

impl fmt::Display for Limit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Limit::Finite(v) => fmt::Display::fmt(v, f),
            Limit::Infinite => f.write_str("∞"),
        }
    }
}

impl Limit {
    /// The value as `f64` (`f64::INFINITY` for [`Limit::Infinite`]).
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::steady_state_error, Tf, Z};
    /// use zplane_poly::Q;
    /// let e = steady_state_error(&Tf::<Z, Q>::parse("0.5/(z - 0.5)", Z::new(0.1))?)?;
    /// assert_eq!(e.step.to_f64(), 0.5);
    /// assert_eq!(e.ramp.to_f64(), f64::INFINITY);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn to_f64(&self) -> f64 {
        match self {
            Limit::Finite(v) => v.to_f64(),
            Limit::Infinite => f64::INFINITY,
        }
    }

    fn recip(&self, plus_one: bool) -> Limit {
        match self {
            Limit::Infinite => Limit::Finite(Num::Exact(Q::zero())),
            Limit::Finite(Num::Exact(q)) => {
                let d = if plus_one { q + Q::from_integer(1.into()) } else { q.clone() };
                if d.is_zero() {
                    Limit::Infinite
                } else {
                    Limit::Finite(Num::Exact(Q::from_integer(1.into()) / d))
                }
            }
            Limit::Finite(Num::Float(x)) => {
                let d = if plus_one { x + 1.0 } else { *x };
                if d == 0.0 { Limit::Infinite } else { Limit::Finite(Num::Float(1.0 / d)) }
            }
        }
    }
}

/// The error constants and steady-state errors of the unity-feedback loop
/// around the open loop `G(z)`.
///
/// # Examples
/// ```
/// use zplane_tf::{analysis::steady_state_error, Tf, Z};
/// use zplane_poly::Q;
/// // Type 2: (z - 0.5)/(z - 1)^2 with T = 0.5 has K_a = lim (z - 1)^2 G/T^2
/// // = 0.5/0.25 = 2, so the parabola error is 1/2; K_p = K_v = ∞. The closed
/// // loop z^2 - z + 0.5 is stable (|z|^2 = 0.5).
/// let g = Tf::<Z, Q>::parse("(z - 0.5)/(z - 1)^2", Z::new(0.5))?;
/// let e = steady_state_error(&g)?;
/// assert_eq!(e.system_type, 2);
/// assert_eq!((e.kp.to_string(), e.kv.to_string()), ("∞".to_string(), "∞".to_string()));
/// assert_eq!((e.ka.to_string(), e.parabola.to_string()), ("2".to_string(), "0.5".to_string()));
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyState {
    /// The system type: poles of `G` at `z = 1`.
    pub system_type: usize,
    /// Position constant `K_p = lim G(z)`.
    pub kp: Limit,
    /// Velocity constant `K_v = lim (z - 1) G(z) / T`, in 1/s.
    pub kv: Limit,
    /// Acceleration constant `K_a = lim (z - 1)^2 G(z) / T^2`, in 1/s².
    pub ka: Limit,
    /// Steady-state error to a unit step, `1/(1 + K_p)`.
    pub step: Limit,
    /// Steady-state error to a unit ramp `t`, `1/K_v`.
    pub ramp: Limit,
    /// Steady-state error to a unit parabola `t^2/2`, `1/K_a`.
    pub parabola: Limit,
}

/// The error constants and steady-state errors of `1/(1 + G)` closed around
/// the open loop `g`.
///
/// # Errors
/// [`TfError::Invalid`] when the closed loop is not stable (no steady state
/// exists: the answer would be meaningless), and the root finder's errors
/// for float input.
///
/// # Examples
/// A type-1 loop `K T/(z - 1)` (Example 4.3.5 with `K = 1`, `T = 0.1`):
/// no step error, ramp error `1/K_v = 1/K = 1`.
/// ```
/// use zplane_tf::{analysis::steady::steady_state_error, Tf, Z};
/// use zplane_poly::Q;
/// let g = Tf::<Z, Q>::parse("0.1/(z - 1)", Z::new(0.1))?;
/// let e = steady_state_error(&g)?;
/// assert_eq!(e.system_type, 1);
/// assert_eq!((e.step.to_string(), e.kv.to_string(), e.ramp.to_string()), ("0".into(), "1".into(), "1".into()));
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn steady_state_error<C: FieldCoeff + ToComplex + Approx + 'static>(
    g: &Tf<Z, C>,
) -> Result<SteadyState, TfError> {
    let char_poly = g.den() + g.num();
    let disk = disk_count(&char_poly)?;
    if disk.on + disk.outside > 0 {
        return Err(TfError::Invalid {
            message: format!(
                "the closed loop is not stable ({} roots of 1 + G(z) = 0 on and {} outside the unit circle): no steady-state error exists",
                disk.on, disk.outside
            ),
        });
    }
    let (n, d1) = divide_out_root(g.den(), &C::one(), Tol::default());
    let one = C::one();
    // c = lim (z - 1)^n G(z), non-zero for a G without zeros at 1 left.
    let c = to_num(&(g.num().eval(&one) / d1.eval(&one)));
    let t = g.sample_period();
    let over_t = |v: &Num, p: i32| -> Num {
        match (v, t.exact()) {
            (Num::Exact(q), Some(te)) => {
                let mut r = q.clone();
                for _ in 0..p {
                    r /= te.clone();
                }
                Num::Exact(r)
            }
            _ => Num::Float(v.to_f64() / t.value().powi(p)),
        }
    };
    let zero = Limit::Finite(Num::Exact(Q::zero()));
    let at = |k: usize| -> Limit {
        match n.cmp(&k) {
            std::cmp::Ordering::Greater => Limit::Infinite,
            std::cmp::Ordering::Less => zero.clone(),
            std::cmp::Ordering::Equal => Limit::Finite(over_t(&c, k as i32)),
        }
    };
    let (kp, kv, ka) = (at(0), at(1), at(2));
    Ok(SteadyState {
        system_type: n,
        step: kp.recip(true),
        ramp: kv.recip(false),
        parabola: ka.recip(false),
        kp,
        kv,
        ka,
    })
}
