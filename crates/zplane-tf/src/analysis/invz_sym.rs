//! The inverse Z-transform in closed form over symbolic coefficients
//! ([`RatFn`]): Example 4.3.5's `y(k) = 1 - (1 - T)^k` with the sample
//! period, a gain, or both left as symbols.
//!
//! Method: the poles of `Y(z)/z` must be rational functions of the
//! parameters. The square-free factors of `z · den(z)` (Yun's algorithm over
//! the field of rational functions) are peeled of the roots `0`, `1` and
//! `-1` while they divide them exactly; what is left must be linear, and its
//! root is the pole (`z - (1 - KT)` gives `1 - KT`). A factor of higher
//! degree without such roots is reported as an error (its roots are not
//! rational in the parameters, or not found by this method). For each pole
//! `p` of multiplicity `m` the partial-fraction coefficients `A_{p,j}` are
//! the Taylor coefficients at `p` of `(z - p)^m Y(z)/z`, and the pairs of
//! [`inverse_z`](super::invz::inverse_z) apply: `z/(z - p)^j ↔ C(k, j-1)
//! p^{k-j+1}`, and `δ(k - (j-1))` for `p = 0`. Everything is exact.
//!
//! Printing: the closed form is a presentation tree
//! ([`SymInverseZ::to_expr`]): each term the product of its coefficients'
//! trees ([`Coeff::to_expr`]), the powers of `k`, `p^k` as `p` with the
//! superscript `k`, `δ(k - d)` and `cos`/`sin` of `kθ` applied; text,
//! LaTeX and MathML come from the renderers of
//! [`zplane_poly::expr`], with their rules for signs and parentheses
//! (`1 - K a^k`, `(-a)^k`, `(1 / a)k a^k`, `\left(\frac{1}{3}\right)^{k}`).

use std::collections::HashMap;
use std::fmt;

use zplane_poly::coeff::q_to_decimal;
use zplane_poly::expr::{Expr, NumFormat, Number};
use zplane_poly::{Coeff, Poly, Q};
use zplane_sym::{AtomFn, MPoly, RatFn, Symbol};

use super::invz::binomial_poly;
use crate::domain::Z;
use crate::error::TfError;
use crate::tf::Tf;

/// One term of a symbolic closed-form sequence, valid for `k ≥ 0`.
///
/// # Examples
/// ```
/// use zplane_sym::{parse_ratio_sym, RatFn};
/// use zplane_tf::{analysis::invz_sym::{inverse_z_sym, SymInvzTerm}, Tf, Z};
/// // z/(z - a) ↔ a^k (table pair): one geometric term, pole a, coefficient 1.
/// let r = parse_ratio_sym("z/(z - a)", &["a"]).unwrap();
/// let y = inverse_z_sym(&Tf::try_new(r.num, r.den, Z::new(0.1))?)?;
/// let one = vec![RatFn::one_value()];
/// let want = SymInvzTerm::Geometric { pole: RatFn::symbol("a"), coeffs: one };
/// assert_eq!(y.terms(), [want]);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum SymInvzTerm {
    /// `coeff · δ(k - delay)` (a pole at `z = 0`).
    Impulse {
        /// The sample of the impulse.
        delay: usize,
        /// Its height.
        coeff: RatFn,
    },
    /// `(Σ_i coeffs[i] k^i) · pole^k`.
    Geometric {
        /// The pole, a rational function of the parameters.
        pole: RatFn,
        /// Coefficients of the polynomial in `k`, ascending.
        coeffs: Vec<RatFn>,
    },
    /// `ρ^k (A(k) cos kθ + B(k) sin kθ)`: a pair of complex poles `ρ e^{±jθ}`,
    /// the roots of a quadratic factor that does not split over the
    /// parameters.
    Oscillation(SymOscillation),
}

/// The angle `θ` of a pair of complex poles `ρ e^{±jθ}`.
///
/// # Examples
/// ```
/// use zplane_poly::Q;
/// use zplane_tf::analysis::invz_sym::SymAngle;
/// assert_eq!(SymAngle::PiTimes(Q::new(1.into(), 2.into())).to_string(), "π/2");
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum SymAngle {
    /// `θ = x` for the table's factor `z^2 - 2ρ cos(x) z + ρ^2`, the atom
    /// `cos(x)` in the coefficients (`x = ωT`).
    Of(RatFn),
    /// `θ = q π`, a rational multiple of `π` (`cos θ` = 0, ±1/2, ±1/√2, ±√3/2).
    PiTimes(Q),
    /// `θ = acos(c)`, `c = -b/(2ρ)` for the factor `z^2 + b z + c`.
    Acos(RatFn),
}

impl SymAngle {
    /// `θ` as a presentation tree: `T w`, `π/2`, `acos(-1 / (2 sqrt(a)))`;
    /// its [`Display`](fmt::Display) is the tree's plain text.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_poly::expr::NumFormat;
    /// use zplane_tf::analysis::invz_sym::SymAngle;
    /// let e = SymAngle::PiTimes(Q::new(2.into(), 3.into())).to_expr();
    /// assert_eq!(e.text(&NumFormat::default()), "2π/3");
    /// assert_eq!(e.latex(&NumFormat::default()), "\\frac{2\\pi}{3}");
    /// ```
    #[must_use]
    pub fn to_expr(&self) -> Expr {
        match self {
            SymAngle::Of(x) => x.to_expr(),
            SymAngle::PiTimes(q) => pi_times(q, None),
            SymAngle::Acos(c) => Expr::call("acos", c.to_expr()),
        }
    }

    /// `k θ`, the argument of the cosine; in time (`time = Some(T)`) `θ t/T`.
    fn times_expr(&self, time: Option<&Q>) -> Expr {
        match self {
            SymAngle::Of(x) => {
                let x = match time {
                    Some(p) => x.clone() * RatFn::constant(p.recip()),
                    None => x.clone(),
                };
                scaled(var(time), factor(&x))
            }
            SymAngle::PiTimes(q) => {
                let q = match time {
                    Some(p) => q / p,
                    None => q.clone(),
                };
                pi_times(&q, Some(var(time)))
            }
            SymAngle::Acos(_) => Expr::product(vec![k_expr(time), self.to_expr()]),
        }
    }
}

/// `q π`, times the variable `v` when given, with the integer numerator
/// written against it and the denominator under it all: `π/2`, `2kπ/3`
/// (`\frac{2k\pi}{3}`), as the textbook writes the angles of its table.
fn pi_times(q: &Q, v: Option<Expr>) -> Expr {
    if num_traits::Zero::is_zero(q) {
        return Expr::int(0);
    }
    let n = num_traits::Signed::abs(q.numer());
    let mut parts = Vec::new();
    if !num_traits::One::is_one(&n) {
        parts.push(Expr::exact(Q::from_integer(n)));
    }
    parts.extend(v);
    parts.push(Expr::symbol("π"));
    let e = Expr::frac(Expr::concat(parts, false), Expr::exact(Q::from_integer(q.denom().clone())));
    if num_traits::Signed::is_negative(q) { e.negate() } else { e }
}

/// `v x` for the variable `v`: the sign and a leading number of `x` first,
/// a fraction over a number kept whole: `k T w`, `-2k T w`, `0.2k`, `k T
/// w/3` (`\frac{k T w}{3}`).
fn scaled(v: Expr, x: Expr) -> Expr {
    if let Some(m) = x.split_neg() {
        return scaled(v, m).negate();
    }
    match x {
        Expr::Frac(n, d) if matches!(*d, Expr::Number(_)) => Expr::frac(scaled(v, *n), *d),
        Expr::Product(mut f) if matches!(f.first(), Some(Expr::Number(_))) => {
            f.insert(1, v);
            Expr::product(f)
        }
        x @ Expr::Number(_) => Expr::product(vec![x, v]),
        x => Expr::product(vec![v, x]),
    }
}

impl fmt::Display for SymAngle {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&text_of(&self.to_expr()))
    }
}

/// A pair of complex poles `p, p̄ = ρ e^{±jθ}`, the roots of the monic
/// quadratic factor `z^2 + b z + c` of the denominator, and its part of
/// `y(k)`: `ρ^k (A(k) cos kθ + B(k) sin kθ)`, `A`, `B` polynomials in `k`
/// (of degree `m - 1` for a pair of multiplicity `m`).
///
/// The printed form takes `ρ` and `θ` from the table when the factor is one
/// of its entries (`z^2 - 2 e^{-aT} cos(ωT) z + e^{-2aT}`: `ρ = e^{-aT}`,
/// `θ = ωT`), from `ρ^2 = c` and the known cosines (`θ = π/2` for `b = 0`)
/// where they apply, and otherwise as `ρ = sqrt(c)`, `θ = acos(-b/(2
/// sqrt(c)))`. It is real where the poles are complex, `4c - b^2 > 0`
/// ([`discriminant`](Self::discriminant)); elsewhere it still holds with
/// complex `θ`. The samples ([`SymInverseZ::eval_q`]) are computed exactly
/// from the residues in `Q(params)[p]/(p^2 + b p + c)`, without `ρ` or `θ`.
///
/// # Examples
/// `z/(z^2 + a^2)`: `y(k) = a^(k-1) sin(kπ/2)` (`z^{-1} - a^2 z^{-3} + …`).
/// ```
/// use zplane_sym::parse_ratio_sym;
/// use zplane_tf::analysis::invz_sym::{inverse_z_sym, SymInvzTerm};
/// use zplane_tf::{Tf, Z};
/// let r = parse_ratio_sym("z/(z^2 + a^2)", &["a"]).unwrap();
/// let y = inverse_z_sym(&Tf::try_new(r.num, r.den, Z::new(0.1))?)?;
/// let SymInvzTerm::Oscillation(o) = &y.terms()[0] else { unreachable!() };
/// assert_eq!(o.radius().to_string(), "a");
/// assert_eq!(o.angle().to_string(), "π/2");
/// assert_eq!(o.discriminant().to_string(), "4a^2");
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SymOscillation {
    factor: Poly<RatFn>,
    radius: RatFn,
    angle: SymAngle,
    cos_coeffs: Vec<RatFn>,
    sin_coeffs: Vec<RatFn>,
    /// `c_i = u_i + v_i p` with `y(k) ∋ Σ_i k^i (c_i p^k + conj)`.
    residues: Vec<(RatFn, RatFn)>,
}

impl SymOscillation {
    /// The quadratic factor `z^2 + b z + c` whose roots are the poles.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::parse_ratio_sym;
    /// use zplane_tf::analysis::invz_sym::{inverse_z_sym, SymInvzTerm};
    /// use zplane_tf::{Tf, Z};
    /// let r = parse_ratio_sym("z/(z^2 + a^2)", &["a"]).unwrap();
    /// let y = inverse_z_sym(&Tf::try_new(r.num, r.den, Z::new(0.1))?)?;
    /// let SymInvzTerm::Oscillation(o) = &y.terms()[0] else { unreachable!() };
    /// assert_eq!(o.factor().to_string(), "z^2 + a^2");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn factor(&self) -> &Poly<RatFn> {
        &self.factor
    }

    /// `ρ`, with `ρ^2 = c`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::parse_ratio_sym;
    /// use zplane_tf::analysis::invz_sym::{inverse_z_sym, SymInvzTerm};
    /// use zplane_tf::{Tf, Z};
    /// let r = parse_ratio_sym("z/(z^2 + a^2)", &["a"]).unwrap();
    /// let y = inverse_z_sym(&Tf::try_new(r.num, r.den, Z::new(0.1))?)?;
    /// let SymInvzTerm::Oscillation(o) = &y.terms()[0] else { unreachable!() };
    /// assert_eq!(o.radius().to_string(), "a");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn radius(&self) -> &RatFn {
        &self.radius
    }

    /// `θ`, with `ρ cos θ = -b/2`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::parse_ratio_sym;
    /// use zplane_tf::analysis::invz_sym::{inverse_z_sym, SymInvzTerm};
    /// use zplane_tf::{Tf, Z};
    /// let r = parse_ratio_sym("z/(z^2 + a^2)", &["a"]).unwrap();
    /// let y = inverse_z_sym(&Tf::try_new(r.num, r.den, Z::new(0.1))?)?;
    /// let SymInvzTerm::Oscillation(o) = &y.terms()[0] else { unreachable!() };
    /// assert_eq!(o.angle().to_string(), "π/2");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn angle(&self) -> &SymAngle {
        &self.angle
    }

    /// `A(k)`, the coefficients of `ρ^k cos kθ` (a polynomial in `k`,
    /// ascending).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::parse_ratio_sym;
    /// use zplane_tf::analysis::invz_sym::{inverse_z_sym, SymInvzTerm};
    /// use zplane_tf::{Tf, Z};
    /// let r = parse_ratio_sym("z/(z^2 + a^2)", &["a"]).unwrap();
    /// let y = inverse_z_sym(&Tf::try_new(r.num, r.den, Z::new(0.1))?)?;
    /// let SymInvzTerm::Oscillation(o) = &y.terms()[0] else { unreachable!() };
    /// assert!(o.cos_coeffs().iter().all(|c| c.to_string() == "0"));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn cos_coeffs(&self) -> &[RatFn] {
        &self.cos_coeffs
    }

    /// `B(k)`, the coefficients of `ρ^k sin kθ` (ascending).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::parse_ratio_sym;
    /// use zplane_tf::analysis::invz_sym::{inverse_z_sym, SymInvzTerm};
    /// use zplane_tf::{Tf, Z};
    /// let r = parse_ratio_sym("z/(z^2 + a^2)", &["a"]).unwrap();
    /// let y = inverse_z_sym(&Tf::try_new(r.num, r.den, Z::new(0.1))?)?;
    /// let SymInvzTerm::Oscillation(o) = &y.terms()[0] else { unreachable!() };
    /// assert_eq!(o.sin_coeffs()[0].to_string(), "1 / a");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn sin_coeffs(&self) -> &[RatFn] {
        &self.sin_coeffs
    }

    /// `4c - b^2`: the printed form is real where it is positive.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::parse_ratio_sym;
    /// use zplane_tf::analysis::invz_sym::{inverse_z_sym, SymInvzTerm};
    /// use zplane_tf::{Tf, Z};
    /// let r = parse_ratio_sym("z/(z^2 + a^2)", &["a"]).unwrap();
    /// let y = inverse_z_sym(&Tf::try_new(r.num, r.den, Z::new(0.1))?)?;
    /// let SymInvzTerm::Oscillation(o) = &y.terms()[0] else { unreachable!() };
    /// assert_eq!(o.discriminant().to_string(), "4a^2");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn discriminant(&self) -> RatFn {
        let (b, c) = (self.factor.coeff(1), self.factor.coeff(0));
        RatFn::from(4) * c - b.clone() * b
    }

    /// `Σ_i k^i (c_i p^k + c̄_i p̄^k)` exactly at rational parameter values:
    /// `p^k = P + Q p` in `Q[p]/(p^2 + b p + c)`, and `w + w̄ = 2U - bV` for
    /// `w = U + V p`.
    fn eval_q(&self, k: usize, ev: &dyn Fn(&RatFn) -> Result<Q, TfError>) -> Result<Q, TfError> {
        let b = ev(&self.factor.coeff(1))?;
        let c = ev(&self.factor.coeff(0))?;
        let zero = Q::from_integer(0.into());
        let one = Q::from_integer(1.into());
        let mul = |x: &(Q, Q), y: &(Q, Q)| {
            let w = &x.1 * &y.1;
            (&x.0 * &y.0 - &c * &w, &x.0 * &y.1 + &x.1 * &y.0 - &b * &w)
        };
        let mut pk = (one.clone(), zero.clone());
        for _ in 0..k {
            pk = mul(&pk, &(zero.clone(), one.clone()));
        }
        let kq = Q::from_integer(k.into());
        let mut sum = zero.clone();
        for (u, v) in self.residues.iter().rev() {
            let w = mul(&(ev(u)?, ev(v)?), &pk);
            let tr = Q::from_integer(2.into()) * &w.0 - &b * &w.1;
            sum = sum * &kq + tr;
        }
        Ok(sum)
    }
}

/// A sequence `y(k)`, `k ≥ 0`, in closed form with symbolic coefficients.
///
/// # Examples
/// Example 4.3.5 (golden `002.4.3.5`): the closed loop `T/(z - (1 - T))`
/// (`K = 1`) answers a unit step with `1 - (1 - T)^k`.
/// ```
/// use zplane_tf::{analysis::invz::step_transform, analysis::invz_sym::inverse_z_sym, Tf, Z};
/// use zplane_sym::parse_ratio_sym;
/// let r = parse_ratio_sym("T/(z - (1 - T))", &["T"]).unwrap();
/// let g = Tf::try_new(r.num, r.den, Z::new(0.1))?;
/// let y = inverse_z_sym(&step_transform(&g)?)?;
/// assert_eq!(y.to_string(), "y(k) = 1 - (1 - T)^k");
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SymInverseZ {
    terms: Vec<SymInvzTerm>,
}

impl SymInverseZ {
    /// The terms: constant poles first (descending), then symbolic poles,
    /// then impulses.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::{parse_ratio_sym, RatFn};
    /// use zplane_tf::analysis::{invz::step_transform, invz_sym::{inverse_z_sym, SymInvzTerm}};
    /// use zplane_tf::{Tf, Z};
    /// // 1 - (1 - T)^k: the constant pole 1 first, then the pole 1 - T.
    /// let r = parse_ratio_sym("T/(z - (1 - T))", &["T"]).unwrap();
    /// let y = inverse_z_sym(&step_transform(&Tf::try_new(r.num, r.den, Z::new(0.1))?)?)?;
    /// let poles: Vec<String> = y
    ///     .terms()
    ///     .iter()
    ///     .map(|t| match t {
    ///         SymInvzTerm::Geometric { pole, .. } => pole.to_string(),
    ///         _ => String::new(),
    ///     })
    ///     .collect();
    /// assert_eq!(poles, ["1", &(RatFn::one_value() - RatFn::symbol("T")).to_string()]);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn terms(&self) -> &[SymInvzTerm] {
        &self.terms
    }

    /// `y(k)` exactly, for rational values of the parameters.
    ///
    /// # Errors
    /// [`TfError::Invalid`] when a parameter has no value or a coefficient
    /// has a pole at the given values.
    ///
    /// # Examples
    /// ```
    /// use std::collections::HashMap;
    /// use zplane_poly::Q;
    /// use zplane_sym::{parse_ratio_sym, Symbol};
    /// use zplane_tf::{analysis::invz::step_transform, analysis::invz_sym::inverse_z_sym, Tf, Z};
    /// // y(k) = 1 - (1 - T)^k at T = 1/10, k = 2: 1 - 81/100 = 19/100.
    /// let r = parse_ratio_sym("T/(z - (1 - T))", &["T"]).unwrap();
    /// let y = inverse_z_sym(&step_transform(&Tf::try_new(r.num, r.den, Z::new(0.1))?)?)?;
    /// let v = HashMap::from([(Symbol::new("T"), Q::new(1.into(), 10.into()))]);
    /// assert_eq!(y.eval_q(2, &v)?, Q::new(19.into(), 100.into()));
    /// assert!(y.eval_q(2, &HashMap::new()).is_err());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn eval_q(&self, k: usize, values: &HashMap<Symbol, Q>) -> Result<Q, TfError> {
        let ev = |r: &RatFn| {
            r.eval_q(values).map_err(|e| TfError::Invalid {
                message: format!("cannot evaluate {r} at the given parameter values: {e}"),
            })
        };
        let kq = Q::from_integer(k.into());
        let mut sum = Q::from_integer(0.into());
        for t in &self.terms {
            match t {
                SymInvzTerm::Impulse { delay, coeff } => {
                    if *delay == k {
                        sum += ev(coeff)?;
                    }
                }
                SymInvzTerm::Geometric { pole, coeffs } => {
                    let mut c = Q::from_integer(0.into());
                    for a in coeffs.iter().rev() {
                        c = c * &kq + ev(a)?;
                    }
                    let p = ev(pole)?;
                    let mut pk = Q::from_integer(1.into());
                    for _ in 0..k {
                        pk *= &p;
                    }
                    sum += c * pk;
                }
                SymInvzTerm::Oscillation(o) => sum += o.eval_q(k, &ev)?,
            }
        }
        Ok(sum)
    }

    /// `y(k)` in floating point from the printed closed form itself: each
    /// atom from its argument ([`RatFn::eval_f64`]), an oscillation as
    /// `ρ^k (A(k) cos kθ + B(k) sin kθ)` with `θ` evaluated (`acos` of its
    /// cosine). Where a pair's poles are real at the given values
    /// (`4c - b^2 < 0`) the printed form is not real and the value is NaN;
    /// [`eval_q`](Self::eval_q) is exact everywhere.
    ///
    /// # Errors
    /// [`TfError::Invalid`] when a parameter has no value.
    ///
    /// # Examples
    /// `z/(z^2 + a^2)` at `a = 2`: `y(3) = a^2 sin(3π/2) = -4`.
    /// ```
    /// use std::collections::HashMap;
    /// use zplane_sym::{parse_ratio_sym, Symbol};
    /// use zplane_tf::{analysis::invz_sym::inverse_z_sym, Tf, Z};
    /// let r = parse_ratio_sym("z/(z^2 + a^2)", &["a"]).unwrap();
    /// let y = inverse_z_sym(&Tf::try_new(r.num, r.den, Z::new(0.1))?)?;
    /// let v = HashMap::from([(Symbol::new("a"), 2.0)]);
    /// assert!((y.eval_f64(3, &v)? + 4.0).abs() < 1e-12);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn eval_f64(&self, k: usize, values: &HashMap<Symbol, f64>) -> Result<f64, TfError> {
        let ev = |r: &RatFn| {
            r.eval_f64(values).map_err(|e| TfError::Invalid {
                message: format!("cannot evaluate {r} at the given parameter values: {e}"),
            })
        };
        let kf = k as f64;
        let poly = |cs: &[RatFn]| -> Result<f64, TfError> {
            let mut c = 0.0;
            for a in cs.iter().rev() {
                c = c * kf + ev(a)?;
            }
            Ok(c)
        };
        let kpow = |x: f64| if k == 0 { 1.0 } else { x.powi(k as i32) };
        let mut sum = 0.0;
        for t in &self.terms {
            match t {
                SymInvzTerm::Impulse { delay, coeff } => {
                    if *delay == k {
                        sum += ev(coeff)?;
                    }
                }
                SymInvzTerm::Geometric { pole, coeffs } => sum += poly(coeffs)? * kpow(ev(pole)?),
                SymInvzTerm::Oscillation(o) => {
                    let theta = match &o.angle {
                        SymAngle::Of(x) => ev(x)?,
                        SymAngle::PiTimes(q) => {
                            zplane_poly::coeff::q_to_f64(q) * std::f64::consts::PI
                        }
                        SymAngle::Acos(c) => ev(c)?.acos(),
                    };
                    let (c, s) = ((kf * theta).cos(), (kf * theta).sin());
                    sum += kpow(ev(&o.radius)?)
                        * (poly(&o.cos_coeffs)? * c + poly(&o.sin_coeffs)? * s);
                }
            }
        }
        Ok(sum)
    }

    /// The closed form as a presentation tree, the right-hand side of
    /// `y(k) = …`: the sum of the terms' trees ([`SymInvzTerm::to_expr`]),
    /// in the order of [`terms`](Self::terms). [`expr`](Self::expr),
    /// [`latex`](Self::latex), [`mathml`](Self::mathml) and `Display`
    /// render it; the coefficients are the trees of [`Coeff::to_expr`].
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::expr::NumFormat;
    /// use zplane_sym::parse_ratio_sym;
    /// use zplane_tf::{analysis::invz_sym::inverse_z_sym, Tf, Z};
    /// // z/(z - 1) - K z/(z + a) ↔ 1 - K (-a)^k (table pair z/(z - p) ↔ p^k).
    /// let r = parse_ratio_sym("z/(z - 1) - K z/(z + a)", &["K", "a"]).unwrap();
    /// let y = inverse_z_sym(&Tf::try_new(r.num, r.den, Z::new(0.1))?)?;
    /// let e = y.to_expr();
    /// assert_eq!(e.text(&NumFormat::default()), "1 - K (-a)^k");
    /// assert_eq!(e.latex(&NumFormat::default()), "1 - K (-a)^{k}");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn to_expr(&self) -> Expr {
        self.closed_expr(None)
    }

    /// The right-hand side alone, as plain text: `1 - (1 - T)^k`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::parse_ratio_sym;
    /// use zplane_tf::{analysis::invz::step_transform, analysis::invz_sym::inverse_z_sym, Tf, Z};
    /// let r = parse_ratio_sym("T/(z - (1 - T))", &["T"]).unwrap();
    /// let y = inverse_z_sym(&step_transform(&Tf::try_new(r.num, r.den, Z::new(0.1))?)?)?;
    /// assert_eq!(y.expr(), "1 - (1 - T)^k");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn expr(&self) -> String {
        text_of(&self.to_expr())
    }

    /// LaTeX: `y(k) = 1 - (1 - T)^{k}`.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::parse_ratio_sym;
    /// use zplane_tf::{analysis::invz::step_transform, analysis::invz_sym::inverse_z_sym, Tf, Z};
    /// let r = parse_ratio_sym("T/(z - (1 - T))", &["T"]).unwrap();
    /// let y = inverse_z_sym(&step_transform(&Tf::try_new(r.num, r.den, Z::new(0.1))?)?)?;
    /// assert_eq!(y.latex(), "y(k) = 1 - (1 - T)^{k}");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn latex(&self) -> String {
        self.equation().latex(&NumFormat::default())
    }

    /// Presentation MathML of `y(k) = …`, the content of a `<math>`
    /// element.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::parse_ratio_sym;
    /// use zplane_tf::{analysis::invz_sym::inverse_z_sym, Tf, Z};
    /// let r = parse_ratio_sym("z/(z - a)", &["a"]).unwrap();
    /// let y = inverse_z_sym(&Tf::try_new(r.num, r.den, Z::new(0.1))?)?;
    /// assert!(y.mathml().ends_with("<mo>=</mo><msup><mi>a</mi><mi>k</mi></msup></mrow>"));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn mathml(&self) -> String {
        self.equation().mathml(&NumFormat::default())
    }

    /// The signal in time, `f(t)` with `t = kT` for a numeric sample period
    /// `period`: `k` becomes `t/T`, so each `k^i` is `t^i/T^i` (folded into
    /// its coefficient), `p^k` is `p^(t/T)` (printed `p^(10t)` for
    /// `T = 1/10`), and `δ(k - d)` is the sample at `t = dT`, `δ(t - dT)`.
    /// Exact: nothing is evaluated. It agrees with [`eval_q`](Self::eval_q)
    /// at `t = kT`; between the samples it is the natural continuation of
    /// the closed form, not necessarily the signal that was sampled. The
    /// plain text of [`time_to_expr`](Self::time_to_expr).
    ///
    /// # Errors
    /// [`TfError::Invalid`] when `period` is not positive.
    ///
    /// # Examples
    /// `Z{t} = Tz/(z - 1)^2` with `T = 0.1`: `y(k) = 0.1k`, so `f(t) = t`.
    /// ```
    /// use zplane_poly::Q;
    /// use zplane_sym::parse_ratio_sym;
    /// use zplane_tf::{analysis::invz_sym::inverse_z_sym, Tf, Z};
    /// let r = parse_ratio_sym("0.1z/(z - 1)^2", &[]).unwrap();
    /// let y = inverse_z_sym(&Tf::try_new(r.num, r.den, Z::new(0.1))?)?;
    /// assert_eq!(y.expr(), "0.1k");
    /// assert_eq!(y.time_expr(&Q::new(1.into(), 10.into()))?, "t");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn time_expr(&self, period: &Q) -> Result<String, TfError> {
        Ok(text_of(&self.time_to_expr(period)?))
    }

    /// The signal in time of [`time_expr`](Self::time_expr) as a
    /// presentation tree.
    ///
    /// # Errors
    /// [`TfError::Invalid`] when `period` is not positive.
    ///
    /// # Examples
    /// `6z/(z - 0.5)` ↔ `6 (0.5)^k`; with `T = 0.5`, `k = 2t`.
    /// ```
    /// use zplane_poly::{expr::NumFormat, Q};
    /// use zplane_sym::parse_ratio_sym;
    /// use zplane_tf::{analysis::invz_sym::inverse_z_sym, Tf, Z};
    /// let r = parse_ratio_sym("6z/(z - 0.5)", &[]).unwrap();
    /// let y = inverse_z_sym(&Tf::try_new(r.num, r.den, Z::new(0.5))?)?;
    /// let e = y.time_to_expr(&Q::new(1.into(), 2.into()))?;
    /// assert_eq!(e.text(&NumFormat::default()), "6(0.5)^(2t)");
    /// assert_eq!(e.latex(&NumFormat::default()), "6(0.5)^{2 t}");
    /// assert!(y.time_to_expr(&Q::from_integer(0.into())).is_err());
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    pub fn time_to_expr(&self, period: &Q) -> Result<Expr, TfError> {
        if *period <= Q::from_integer(0.into()) {
            return Err(TfError::Invalid {
                message: format!("the sample period {period} is not positive"),
            });
        }
        Ok(self.closed_expr(Some(period)))
    }

    /// The sum of the terms, in `k`, or in `t` for `time = Some(T)`.
    fn closed_expr(&self, time: Option<&Q>) -> Expr {
        Expr::sum(self.terms.iter().flat_map(|t| t.parts(time)).collect())
    }

    /// `y(k) = …`.
    fn equation(&self) -> Expr {
        Expr::equation(Expr::apply("y", vec![Expr::symbol("k")]), self.to_expr())
    }
}

impl fmt::Display for SymInverseZ {
    /// `y(k) = …`, the plain text of the tree.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&text_of(&self.equation()))
    }
}

impl SymInvzTerm {
    /// The term as a presentation tree, as it appears in the closed form
    /// ([`SymInverseZ::to_expr`]): `c δ(k - d)`, `(Σ_i c_i k^i) p^k` (a pole
    /// `1` gives the polynomial alone), `ρ^k (A(k) cos kθ + B(k) sin kθ)`
    /// as the sum of its cosine and sine parts.
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::expr::NumFormat;
    /// use zplane_sym::RatFn;
    /// use zplane_tf::analysis::invz_sym::SymInvzTerm;
    /// // -K k a^k, the repeated pole a.
    /// let k = RatFn::symbol("K");
    /// let t = SymInvzTerm::Geometric { pole: RatFn::symbol("a"), coeffs: vec![RatFn::from(0), -k] };
    /// assert_eq!(t.to_expr().text(&NumFormat::default()), "-K k a^k");
    /// ```
    #[must_use]
    pub fn to_expr(&self) -> Expr {
        Expr::sum(self.parts(None))
    }

    /// The terms of the closed form this term gives, in `k`, or in `t` for
    /// `time = Some(T)`.
    fn parts(&self, time: Option<&Q>) -> Vec<Expr> {
        match self {
            SymInvzTerm::Impulse { delay, coeff } => {
                let d = Q::from_integer((*delay).into());
                let shift = match time {
                    Some(p) => p * d,
                    None => d,
                };
                let at = Expr::sum(vec![var(time), Expr::exact(-shift)]);
                vec![Expr::product(vec![factor(coeff), Expr::apply("δ", vec![at])])]
            }
            SymInvzTerm::Geometric { pole, coeffs } => geometric(pole, coeffs, time),
            SymInvzTerm::Oscillation(o) => {
                let arg = o.angle.times_expr(time);
                let mut out = Vec::new();
                for (coeffs, f) in [(&o.cos_coeffs, "cos"), (&o.sin_coeffs, "sin")] {
                    let amplitude = geometric(&o.radius, coeffs, time);
                    if !amplitude.is_empty() {
                        out.push(Expr::product(vec![
                            Expr::sum(amplitude),
                            Expr::call(f, arg.clone()),
                        ]));
                    }
                }
                out
            }
        }
    }
}

/// The plain text of the trees of this module: fractions of parameters
/// spaced as the coefficients print alone (`(1 / a)k a^k`,
/// [`Expr::text_spaced`]).
fn text_of(e: &Expr) -> String {
    e.text_spaced(&NumFormat::default())
}

/// The variable of the printed form: `k`, or `t` in time.
fn var(time: Option<&Q>) -> Expr {
    Expr::symbol(if time.is_some() { "t" } else { "k" })
}

/// `k` in the printed variable: `k`, or `t/T` in time, written `10t` for
/// `T = 1/10` and `t/0.3` for `T = 3/10`.
fn k_expr(time: Option<&Q>) -> Expr {
    match time {
        None => var(None),
        Some(p) if p.recip().is_integer() => Expr::product(vec![Expr::exact(p.recip()), var(time)]),
        Some(p) => Expr::frac(var(time), Expr::exact(p.clone())),
    }
}

/// A coefficient as a factor of a term: its tree ([`Coeff::to_expr`]), an
/// exact rational that prints as a fraction as the fraction node, so that
/// it is grouped before the next factor as any fraction is (`(4/3) δ(k)`,
/// as `(1 / a)k`).
fn factor(r: &RatFn) -> Expr {
    match r.to_expr() {
        Expr::Number(Number::Exact(q)) if !q.is_integer() && q_to_decimal(&q).is_none() => {
            Expr::frac(
                Expr::exact(Q::from_integer(q.numer().clone())),
                Expr::exact(Q::from_integer(q.denom().clone())),
            )
        }
        e => e,
    }
}

/// The terms `c_i k^i` of `Σ_i coeffs[i] k^i`, highest power first, zero
/// coefficients left out; in time `k^i = t^i/T^i`, folded into `c_i`.
fn monomials(coeffs: &[RatFn], time: Option<&Q>) -> Vec<Expr> {
    let mut out = Vec::new();
    for (i, a) in coeffs.iter().enumerate().rev() {
        if a.is_zero() {
            continue;
        }
        let a = match time {
            Some(p) => a.clone() * RatFn::constant(p.recip().pow(i as i32)),
            None => a.clone(),
        };
        out.push(Expr::product(vec![factor(&a), Expr::pow(var(time), i as i64)]));
    }
    out
}

/// `(Σ_i coeffs[i] k^i) · pole^k` as terms of the closed form: one
/// product, or for the pole `1` the monomials alone; none when every
/// coefficient is zero.
fn geometric(pole: &RatFn, coeffs: &[RatFn], time: Option<&Q>) -> Vec<Expr> {
    let m = monomials(coeffs, time);
    if m.is_empty() || pole.is_one() {
        return m;
    }
    let pk = Expr::script(pole.to_expr(), None, Some(k_expr(time)));
    vec![Expr::product(vec![Expr::sum(m), pk])]
}

fn linear(p: &RatFn) -> Poly<RatFn> {
    Poly::from_ascending(vec![-p.clone(), RatFn::one()])
}

/// The roots of `zden` with multiplicities, each a rational function, and
/// the quadratic factors (monic, with multiplicities) whose roots are not:
/// the candidates `0`, `1`, `-1`, `known` and the atoms of the coefficients
/// are tried on factors of degree 2 and more, then the factors
/// `known_quadratics`; a quadratic left over splits when its discriminant is
/// a square, else it is a pair of complex poles.
#[allow(clippy::type_complexity)]
fn symbolic_poles(
    zden: &Poly<RatFn>,
    known: &[RatFn],
    known_quadratics: &[Poly<RatFn>],
) -> Result<(Vec<(RatFn, usize)>, Vec<(Poly<RatFn>, usize)>), TfError> {
    let mut poles = Vec::new();
    let mut pairs = Vec::new();
    for (factor, m) in zden.square_free() {
        let mut f = factor.monic();
        loop {
            match f.degree().unwrap_or(0) {
                0 => break,
                1 => {
                    poles.push((-f.coeff(0) / f.coeff(1), m));
                    break;
                }
                d => {
                    // The atoms of the coefficients are candidates too:
                    // (z - e^{aT})(z - e^{bT}) has the roots e^{aT}, e^{bT}.
                    let atoms: Vec<RatFn> = f
                        .coeffs()
                        .iter()
                        .flat_map(RatFn::symbols)
                        .filter(|s| s.is_atom())
                        .map(RatFn::var)
                        .collect();
                    let cand = [RatFn::zero(), RatFn::one(), -RatFn::one()]
                        .into_iter()
                        .chain(known.iter().cloned())
                        .chain(atoms)
                        .find(|c| f.eval(c).is_zero());
                    if let Some(c) = cand {
                        f = f.div_exact(&linear(&c)).map_err(TfError::from)?;
                        poles.push((c, m));
                        continue;
                    }
                    if d == 2 {
                        let (b, c) = (f.coeff(1), f.coeff(0));
                        let disc = b.clone() * b.clone() - RatFn::from(4) * c;
                        if let Some(r) = rat_sqrt(&disc) {
                            let half = RatFn::constant(Q::new(1.into(), 2.into()));
                            poles.push(((r.clone() - b.clone()) * half.clone(), m));
                            poles.push((-(r + b) * half, m));
                        } else {
                            pairs.push((f, m));
                        }
                        break;
                    }
                    let q = known_quadratics.iter().find_map(|q| {
                        let (quot, rem) = f.div_rem(&q.monic()).ok()?;
                        rem.is_zero().then(|| (q.monic(), quot))
                    });
                    let Some((q, quot)) = q else {
                        return Err(TfError::Invalid {
                            message: format!(
                                "the poles of the factor {f} (degree {d}) are not found: its roots \
                                 are not rational functions of the parameters and it is not a \
                                 product of quadratic factors found"
                            ),
                        });
                    };
                    pairs.push((q, m));
                    f = quot;
                }
            }
        }
    }
    Ok((poles, pairs))
}

/// The exact square root of a polynomial over Q in the graded term order:
/// the leading term's root, then each next term `LT(p - s^2)/(2 LT(s))`,
/// until the remainder vanishes (a square) or no term can follow (not one).
fn mpoly_sqrt(p: &MPoly) -> Option<MPoly> {
    use zplane_sym::Monomial;
    if p.is_zero() {
        return Some(MPoly::zero());
    }
    let q_sqrt = |q: &Q| {
        if q.numer().sign() == num_bigint::Sign::Minus {
            return None;
        }
        let (n, d) = (q.numer().sqrt(), q.denom().sqrt());
        (&n * &n == *q.numer() && &d * &d == *q.denom()).then(|| Q::new(n, d))
    };
    let (m0, c0) = &p.terms()[0];
    let mut half = Vec::new();
    for &(s, e) in m0.factors() {
        if e % 2 == 1 {
            return None;
        }
        half.push(Monomial::power(s, e / 2));
    }
    let lead_m = half.iter().fold(Monomial::one(), |a, b| a.mul(b));
    let lead_c = q_sqrt(c0)?;
    let min_deg = p.terms().iter().map(|(m, _)| m.total_degree()).min().unwrap_or(0);
    let two_lead = lead_c.clone() * Q::from_integer(2.into());
    let mut root = MPoly::term(lead_c, lead_m.clone());
    // Each step adds a smaller term of degree at least min_deg/2: finitely
    // many; the bound only guards the work.
    for _ in 0..4096 {
        let r = p - &(&root * &root);
        if r.is_zero() {
            return Some(root);
        }
        let (mr, cr) = &r.terms()[0];
        let mt = mr.div(&lead_m)?;
        if 2 * mt.total_degree() < min_deg {
            return None;
        }
        root = &root + &MPoly::term(cr / &two_lead, mt);
    }
    None
}

/// The exact square root of a rational function, `sqrt(n d)/d`, when there
/// is one; an exponential `e^x` counts as `(e^{x/2})^2` when the first try
/// fails (`e^{-2aT}` has the root `e^{-aT}`).
fn rat_sqrt(r: &RatFn) -> Option<RatFn> {
    let direct = |r: &RatFn| {
        let s = mpoly_sqrt(&(r.num() * r.den()))?;
        Some(RatFn::from(s) / RatFn::from(r.den().clone()))
    };
    if let Some(s) = direct(r) {
        return Some(s);
    }
    let exps: Vec<Symbol> = r
        .symbols()
        .into_iter()
        .filter(|s| s.atom_def().is_some_and(|a| a.func == AtomFn::Exp))
        .collect();
    if exps.is_empty() {
        return None;
    }
    let half = RatFn::constant(Q::new(1.into(), 2.into()));
    let halved = r
        .subst_with(&|s| {
            let a = s.atom_def().filter(|a| a.func == AtomFn::Exp)?;
            Some(RatFn::exp(a.arg.clone() * half.clone()).pow(2))
        })
        .ok()?;
    direct(&halved)
}

/// An element `u + v p` of `Q(params)[p]/(p^2 + b p + c)`.
#[derive(Clone)]
struct Ext {
    u: RatFn,
    v: RatFn,
}

/// Arithmetic modulo `p^2 + b p + c`.
struct ExtField {
    b: RatFn,
    c: RatFn,
}

impl ExtField {
    fn of(x: RatFn) -> Ext {
        Ext { u: x, v: RatFn::zero() }
    }
    fn add(x: &Ext, y: &Ext) -> Ext {
        Ext { u: x.u.clone() + y.u.clone(), v: x.v.clone() + y.v.clone() }
    }
    fn sub(x: &Ext, y: &Ext) -> Ext {
        Ext { u: x.u.clone() - y.u.clone(), v: x.v.clone() - y.v.clone() }
    }
    fn mul(&self, x: &Ext, y: &Ext) -> Ext {
        let w = x.v.clone() * y.v.clone();
        Ext {
            u: x.u.clone() * y.u.clone() - self.c.clone() * w.clone(),
            v: x.u.clone() * y.v.clone() + x.v.clone() * y.u.clone() - self.b.clone() * w,
        }
    }
    /// `1/(u + v p) = ((u - b v) - v p)/(u^2 - b u v + c v^2)`, the
    /// conjugate over the norm (zero only for an element that is zero, the
    /// quadratic being irreducible).
    fn inv(&self, x: &Ext) -> Result<Ext, TfError> {
        let norm = x.u.clone() * x.u.clone() - self.b.clone() * x.u.clone() * x.v.clone()
            + self.c.clone() * x.v.clone() * x.v.clone();
        let ni = norm.checked_inv().map_err(|e| TfError::Invalid {
            message: format!("internal: a zero divisor modulo an irreducible quadratic: {e}"),
        })?;
        Ok(Ext {
            u: (x.u.clone() - self.b.clone() * x.v.clone()) * ni.clone(),
            v: -(x.v.clone() * ni),
        })
    }
    /// The first `m` Taylor coefficients of `P(p + w)` in `w` (Horner).
    fn taylor(&self, poly: &Poly<RatFn>, m: usize) -> Vec<Ext> {
        let p = Ext { u: RatFn::zero(), v: RatFn::one() };
        let zero = ExtField::of(RatFn::zero());
        let mut acc = vec![zero; m];
        for a in poly.coeffs().iter().rev() {
            let mut next: Vec<Ext> = acc.iter().map(|x| self.mul(x, &p)).collect();
            for i in 1..m {
                next[i] = ExtField::add(&next[i], &acc[i - 1]);
            }
            next[0] = ExtField::add(&next[0], &ExtField::of(a.clone()));
            acc = next;
        }
        acc
    }
    /// The product of two truncated series.
    fn series_mul(&self, a: &[Ext], b: &[Ext]) -> Vec<Ext> {
        let m = a.len();
        (0..m)
            .map(|l| {
                (0..=l).fold(ExtField::of(RatFn::zero()), |s, i| {
                    ExtField::add(&s, &self.mul(&a[i], &b[l - i]))
                })
            })
            .collect()
    }
    /// `a/b` as truncated series, `b[0]` invertible.
    fn series_div(&self, a: &[Ext], b: &[Ext]) -> Result<Vec<Ext>, TfError> {
        let b0 = self.inv(&b[0])?;
        let mut s: Vec<Ext> = Vec::with_capacity(a.len());
        for l in 0..a.len() {
            let mut v = a[l].clone();
            for i in 1..=l {
                v = ExtField::sub(&v, &self.mul(&b[i], &s[l - i]));
            }
            s.push(self.mul(&v, &b0));
        }
        Ok(s)
    }
}

/// `sin(x)^2 = 1 - cos(x)^2` applied to `r` both ways (powers of `sin(x)`
/// reduced, or powers of `cos(x)`), the denominator rationalised, and the
/// shorter printed result kept. Exact: both are equal to `r` on the circle.
fn pythagoras(r: &RatFn, x: &RatFn) -> RatFn {
    let (sin, cos) = (RatFn::apply(AtomFn::Sin, x.clone()), RatFn::apply(AtomFn::Cos, x.clone()));
    let (ss, cc) = (sin.symbols(), cos.symbols());
    let (&[s], &[c]) = (ss.as_slice(), cc.as_slice()) else {
        return r.clone();
    };
    let mut best = r.clone();
    for (s, c) in [(s, c), (c, s)] {
        let one_minus = RatFn::one() - RatFn::var(c) * RatFn::var(c);
        if let Some(v) = reduce_square(r, s, &one_minus) {
            if v.to_string().len() < best.to_string().len() {
                best = v;
            }
        }
    }
    best
}

/// `sqrt(u)^2 = u` for every square-root atom of `r` (the products of the
/// residues leave such squares: `sqrt(2)^2` is `2`).
fn reduce_roots(r: &RatFn) -> RatFn {
    let mut out = r.clone();
    for s in r.symbols() {
        let Some(a) = s.atom_def().filter(|a| a.func == AtomFn::Sqrt) else { continue };
        if let Some(v) = reduce_square(&out, s, &a.arg) {
            out = v;
        }
    }
    out
}

/// `r` with `s^2 → square` (`square` free of `s`): numerator and
/// denominator linear in `s`, the denominator then made free of `s` by its
/// conjugate. `None` when the result has no value (a zero denominator).
fn reduce_square(r: &RatFn, s: Symbol, square: &RatFn) -> Option<RatFn> {
    let lin = |p: &MPoly| {
        let (mut p0, mut p1) = (RatFn::zero(), RatFn::zero());
        let mut pw = RatFn::one();
        for (i, ci) in p.coeffs_in(s).iter().enumerate() {
            let t = RatFn::from(ci.clone()) * pw.clone();
            if i % 2 == 0 {
                p0 += t;
            } else {
                p1 += t;
                pw *= square.clone();
            }
        }
        (p0, p1)
    };
    if r.num().degree_in(s).unwrap_or(0) < 2 && r.den().degree_in(s).unwrap_or(0) < 2 {
        return Some(r.clone());
    }
    let (n0, n1) = lin(r.num());
    let (d0, d1) = lin(r.den());
    let sv = RatFn::var(s);
    if d1.is_zero() {
        return (n0 + n1 * sv).checked_div(&d0).ok();
    }
    // (n0 + n1 s)(d0 - d1 s) = n0 d0 - n1 d1 square + (n1 d0 - n0 d1) s.
    let num = n0.clone() * d0.clone() - n1.clone() * d1.clone() * square.clone()
        + (n1 * d0.clone() - n0 * d1.clone()) * sv;
    let den = d0.clone() * d0 - d1.clone() * d1 * square.clone();
    num.checked_div(&den).ok()
}

/// `ρ`, `θ` and `σ = ρ sin θ` for the poles of `z^2 + b z + c`: from the
/// table (`c = ρ^2`, `-b/(2ρ) = ±cos(x)`), from a known cosine, or `ρ =
/// sqrt(c)`, `θ = acos(-b/(2ρ))`.
fn polar(b: &RatFn, c: &RatFn) -> (RatFn, SymAngle, RatFn) {
    let half = RatFn::constant(Q::new(1.into(), 2.into()));
    let exact = rat_sqrt(c);
    let rho = exact.clone().unwrap_or_else(|| RatFn::apply(AtomFn::Sqrt, c.clone()));
    let cosine = -(b.clone() * half.clone()) / rho.clone();
    if exact.is_some() {
        for (sign, cs) in [(1, cosine.clone()), (-1, -cosine.clone())] {
            let [x] = cs.symbols()[..] else { continue };
            let Some(a) = x.atom_def().filter(|a| a.func == AtomFn::Cos) else { continue };
            if cs != RatFn::var(x) {
                continue;
            }
            let rho = if sign == 1 { rho.clone() } else { -rho.clone() };
            let sigma = rho.clone() * RatFn::apply(AtomFn::Sin, a.arg.clone());
            return (rho, SymAngle::Of(a.arg.clone()), sigma);
        }
    }
    // Known cosines: cos θ = ±sqrt(q) for q = 0, 1/4, 1/2, 3/4; the sign is
    // that of the cosine when it is a number, else that of -b (a number)
    // when ρ is positive (the square root atom, or a positive number).
    let zero = Q::from_integer(0.into());
    let rho_positive = exact.is_none() || rho.as_constant().is_some_and(|r| r > zero);
    let known = match (cosine.as_constant(), b.as_constant()) {
        (Some(c0), _) => Some((c0.clone() * c0.clone(), c0 > zero)),
        (None, Some(b0)) if rho_positive => ((b.clone() * b.clone())
            / (RatFn::from(4) * c.clone()))
        .as_constant()
        .map(|q| (q, b0 < zero)),
        _ => None,
    };
    if let Some((q2, acute)) = known {
        let frac = |n: i64, d: i64| Q::new(n.into(), d.into());
        let found = if q2.is_zero() {
            Some(frac(1, 2))
        } else if q2 == frac(1, 4) {
            Some(if acute { frac(1, 3) } else { frac(2, 3) })
        } else if q2 == frac(1, 2) {
            Some(if acute { frac(1, 4) } else { frac(3, 4) })
        } else if q2 == frac(3, 4) {
            Some(if acute { frac(1, 6) } else { frac(5, 6) })
        } else {
            None
        };
        if let Some(t) = found {
            let sin2 = Q::from_integer(1.into()) - q2;
            let sigma = rho.clone() * RatFn::apply(AtomFn::Sqrt, RatFn::constant(sin2));
            return (rho, SymAngle::PiTimes(t), sigma);
        }
    }
    let sigma = if exact.is_some() {
        rho.clone() * RatFn::apply(AtomFn::Sqrt, RatFn::one() - cosine.clone() * cosine.clone())
    } else {
        RatFn::apply(AtomFn::Sqrt, c.clone() - b.clone() * b.clone() * half.clone() * half)
    };
    (rho, SymAngle::Acos(cosine), sigma)
}

/// The part of `y(k)` of the complex poles of the monic irreducible
/// quadratic `q` (multiplicity `m`) of `zden = z den(z)`: the Taylor
/// coefficients at the root `p` of `(z - p)^m Y(z)/z = num/(cof (z -
/// p̄)^m)`, `p̄ = -b - p`, computed in `Q(params)[p]/(q)`, give
/// `Σ_j A_j z/(z - p)^j ↔ Σ_j A_j C(k, j-1) p^{k-j+1}`, and with the
/// conjugate `2 Re(c_i p^k) = ρ^k (2(u_i + v_i x) cos kθ - 2 v_i σ sin kθ)`
/// for `c_i = u_i + v_i p`, `p = x + jσ`.
fn oscillation(
    q: &Poly<RatFn>,
    m: usize,
    num: &Poly<RatFn>,
    zden: &Poly<RatFn>,
) -> Result<SymOscillation, TfError> {
    let (b, c) = (q.coeff(1), q.coeff(0));
    let k = ExtField { b: b.clone(), c: c.clone() };
    let cof = zden.div_exact(&q.pow(m as u32)).map_err(TfError::from)?;
    let p = Ext { u: RatFn::zero(), v: RatFn::one() };
    // (w + (p - p̄))^m = Σ_i C(m, i) d^{m-i} w^i, d = 2p + b.
    let d = Ext { u: b.clone(), v: RatFn::from(2) };
    let mut dpow = vec![ExtField::of(RatFn::one())];
    for i in 1..=m {
        let next = k.mul(&dpow[i - 1], &d);
        dpow.push(next);
    }
    let mut binom = Q::from_integer(1.into());
    let mut wd = Vec::with_capacity(m);
    for i in 0..m {
        let coef = ExtField::of(RatFn::constant(binom.clone()));
        wd.push(k.mul(&coef, &dpow[m - i]));
        binom = binom * Q::from_integer((m - i).into()) / Q::from_integer((i + 1).into());
    }
    let den_series = k.series_mul(&k.taylor(&cof, m), &wd);
    let s = k.series_div(&k.taylor(num, m), &den_series)?;
    // A_j = s[m - j]; c(k) = Σ_j A_j p^{1-j} C(k, j-1).
    let pinv = k.inv(&p)?;
    let mut coeffs = vec![ExtField::of(RatFn::zero()); m];
    let mut pw = ExtField::of(RatFn::one());
    for j1 in 0..m {
        let aj = &s[m - 1 - j1];
        for (i, bi) in binomial_poly(j1).iter().enumerate() {
            let t = k.mul(&k.mul(aj, &pw), &ExtField::of(RatFn::constant(bi.clone())));
            coeffs[i] = ExtField::add(&coeffs[i], &t);
        }
        pw = k.mul(&pw, &pinv);
    }
    let (radius, angle, sigma) = polar(&b, &c);
    let tidy = |r: RatFn| match &angle {
        SymAngle::Of(x) => reduce_roots(&pythagoras(&r, x)),
        _ => reduce_roots(&r),
    };
    let two = RatFn::from(2);
    let mut cos_coeffs: Vec<RatFn> =
        coeffs.iter().map(|e| tidy(two.clone() * e.u.clone() - b.clone() * e.v.clone())).collect();
    let mut sin_coeffs: Vec<RatFn> =
        coeffs.iter().map(|e| tidy(-(two.clone() * e.v.clone() * sigma.clone()))).collect();
    for v in [&mut cos_coeffs, &mut sin_coeffs] {
        while v.len() > 1 && v.last().is_some_and(Coeff::is_zero) {
            v.pop();
        }
    }
    let residues = coeffs.into_iter().map(|e| (e.u, e.v)).collect();
    Ok(SymOscillation { factor: q.clone(), radius, angle, cos_coeffs, sin_coeffs, residues })
}

/// The first `m` Taylor coefficients at `x = 0` of `a(x)/b(x)`, `b(0) ≠ 0`.
fn series_div(a: &Poly<RatFn>, b: &Poly<RatFn>, m: usize) -> Vec<RatFn> {
    let b0inv = RatFn::one() / b.coeff(0);
    let mut s: Vec<RatFn> = Vec::with_capacity(m);
    for l in 0..m {
        let mut v = a.coeff(l);
        for i in 1..=l {
            v -= b.coeff(i) * s[l - i].clone();
        }
        s.push(v * b0inv.clone());
    }
    s
}

/// The inverse Z-transform of a `Y(z)` with symbolic coefficients, in closed
/// form, when its poles are rational functions of the parameters.
///
/// # Errors
/// [`TfError::NonCausal`] when `deg num > deg den`; [`TfError::Invalid`] when
/// a pole is not found as a rational function of the parameters (a factor of
/// degree 2 or more without the roots 0, 1, -1).
///
/// # Examples
/// Example 4.3.5 with both `K` and `T` symbolic (golden `002.4.3.5`: the
/// seed's `1 - (1 - KT)^k`).
/// ```
/// use zplane_tf::{analysis::invz::step_transform, analysis::invz_sym::inverse_z_sym, Tf, Z};
/// use zplane_sym::parse_ratio_sym;
/// let r = parse_ratio_sym("K T/(z - (1 - K T))", &["K", "T"]).unwrap();
/// let g = Tf::try_new(r.num, r.den, Z::new(0.1))?;
/// let y = inverse_z_sym(&step_transform(&g)?)?;
/// assert_eq!(y.expr(), "1 - (1 - K T)^k");
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn inverse_z_sym(y: &Tf<Z, RatFn>) -> Result<SymInverseZ, TfError> {
    inverse_z_sym_with(y, &[])
}

/// [`inverse_z_sym`] with poles known in advance (such as the `e^{-aT}` of a
/// Z-transform's table factors), tried as roots of the factors of degree 2
/// and more that the square-free decomposition leaves (`(z - e^{-aT})(z -
/// e^{-bT})` is one such factor).
///
/// # Errors
/// As [`inverse_z_sym`].
///
/// # Examples
/// ```
/// use zplane_sym::{parse_ratio_sym, RatFn};
/// use zplane_tf::{analysis::invz_sym::inverse_z_sym_with, Tf, Z};
/// let r = parse_ratio_sym("z/((z - exp(-a T))(z - exp(-b T)))", &["a", "b", "T"]).unwrap();
/// let y = Tf::try_new(r.num, r.den, Z::new(0.1))?;
/// let ea = RatFn::exp(-(RatFn::symbol("a") * RatFn::symbol("T")));
/// assert!(inverse_z_sym_with(&y, &[ea]).is_ok());
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn inverse_z_sym_with(y: &Tf<Z, RatFn>, known: &[RatFn]) -> Result<SymInverseZ, TfError> {
    inverse_z_sym_factors(y, known, &[])
}

/// [`inverse_z_sym_with`] with quadratic factors known in advance too (the
/// table's `z^2 - 2ρ cos(ωT) z + ρ^2`), divided out of the factors of degree
/// 3 and more.
pub(crate) fn inverse_z_sym_factors(
    y: &Tf<Z, RatFn>,
    known: &[RatFn],
    known_quadratics: &[Poly<RatFn>],
) -> Result<SymInverseZ, TfError> {
    let (num, den) = (y.num(), y.den());
    if y.relative_degree() < 0 {
        return Err(TfError::NonCausal {
            num_degree: num.degree().unwrap_or(0),
            den_degree: den.degree().unwrap_or(0),
        });
    }
    let mut terms = Vec::new();
    if num.is_zero() {
        return Ok(SymInverseZ { terms });
    }
    let zden = den.shift_up(1);
    let (poles, pairs) = symbolic_poles(&zden, known, known_quadratics)?;
    for (q, m) in &pairs {
        terms.push(SymInvzTerm::Oscillation(oscillation(q, *m, num, &zden)?));
    }
    for (p, m) in poles {
        let cof = zden.div_exact(&linear(&p).pow(m as u32)).map_err(TfError::from)?;
        let shift = Poly::from_ascending(vec![p.clone(), RatFn::one()]);
        let s = series_div(&num.compose(&shift), &cof.compose(&shift), m);
        // A_j = s[m - j], j = 1..=m.
        let a: Vec<RatFn> = (1..=m).map(|j| s[m - j].clone()).collect();
        if p.is_zero() {
            for (j, aj) in a.iter().enumerate() {
                if !aj.is_zero() {
                    terms.push(SymInvzTerm::Impulse { delay: j, coeff: aj.clone() });
                }
            }
            continue;
        }
        let inv = RatFn::one() / p.clone();
        let mut c = vec![RatFn::zero(); m];
        let mut pw = RatFn::one(); // p^{1-j}
        for (j1, aj) in a.iter().enumerate() {
            for (i, bi) in binomial_poly(j1).iter().enumerate() {
                c[i] = c[i].clone() + aj.clone() * pw.clone() * RatFn::constant(bi.clone());
            }
            pw *= inv.clone();
        }
        while c.len() > 1 && c.last().is_some_and(Coeff::is_zero) {
            c.pop();
        }
        if !c.iter().all(Coeff::is_zero) {
            terms.push(SymInvzTerm::Geometric { pole: p, coeffs: c });
        }
    }
    // Constant poles first, largest first; then symbolic ones; then impulses.
    let key = |t: &SymInvzTerm| match t {
        SymInvzTerm::Geometric { pole, .. } => match pole.as_constant() {
            Some(c) => (0u8, -zplane_poly::coeff::q_to_f64(&c)),
            None => (1, 0.0),
        },
        SymInvzTerm::Oscillation(_) => (2, 0.0),
        SymInvzTerm::Impulse { delay, .. } => (3, *delay as f64),
    };
    terms.sort_by(|a, b| {
        let (ka, kb) = (key(a), key(b));
        ka.0.cmp(&kb.0).then(ka.1.total_cmp(&kb.1))
    });
    Ok(SymInverseZ { terms })
}
