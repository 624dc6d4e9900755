//! The root locus of `1 + K L(z) = 0`, `L = N/D`, for `0 ≤ K < ∞`.
//!
//! Rules (textbook §4.6): `max(deg D, deg N)` branches start at the poles of
//! `L` and end at its zeros or at infinity along asymptotes of angles
//! `(2q + 1) 180° / (n - m)` through the centroid
//! `σ = (Σ poles - Σ zeros)/(n - m)`. Break-away and break-in points are the
//! roots of `dK/dz = 0` with `K = -D(z)/N(z)`, i.e. of
//! `B(z) = N'(z) D(z) - N(z) D'(z)`, kept where `K ≥ 0` is real (`K = 0` at a
//! repeated open-loop pole, which branches leave). On the real axis
//! `K'(x) = B/N^2`, so the sign of `B'` tells a local maximum of `K`
//! (break-away) from a local minimum (break-in). `B` is an exact polynomial
//! for exact input, and its rational roots and their gains are exact.
//!
//! Unit-circle crossings: the circle is mapped to the imaginary axis by
//! `z = (1 + w)/(1 - w)`, giving `D_w(w) + K N_w(w)`; on `w = jv` the real and
//! imaginary parts `D_r + K N_r = 0`, `D_i + K N_i = 0` eliminate `K` into the
//! real polynomial `E(v) = D_r N_i - D_i N_r` (their resultant in `K`). Each
//! real root `v` gives the point `z = (1 + jv)/(1 - jv)` and the gain
//! `K = -D_r/N_r` (or `-D_i/N_i`), kept when positive; `z = -1` (`w = ∞`) is
//! checked directly. Exact input gives exact polynomials, exact rational
//! roots and exact gains there. This is derived here rather than taken from
//! the stability crate, which sits above this one.

use zplane_sym::region::{AlgNum, ComplexAlgNum};

use num_complex::Complex64;
use num_traits::Zero;
use zplane_poly::{Approx, FieldCoeff, Mobius, Poly, Q, ToComplex};

use super::num::Num;
use super::steady::{disk_count, to_num};
use crate::domain::Z;
use crate::error::TfError;
use crate::tf::Tf;

/// Whether a point where `dK/dz = 0` is a break-away or a break-in point.
///
/// # Examples
/// ```
/// use zplane_tf::{analysis::{root_locus, BreakKind}, Tf, Z};
/// use zplane_poly::Q;
/// // z/((z - 1)(z - 0.25)): B(z) = N'D - N D' = 0.25 - z^2, break points ±0.5
/// // (by hand): away from the real axis between the poles, back in at -0.5.
/// let rl = root_locus(&Tf::<Z, Q>::parse("z/((z - 1)(z - 0.25))", Z::new(1.0))?)?;
/// let kind = |x: f64| rl.breakpoints.iter().find(|b| b.at.point.re == x).unwrap().kind;
/// assert_eq!(kind(0.5), BreakKind::BreakAway);
/// assert_eq!(kind(-0.5), BreakKind::BreakIn);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum BreakKind {
    /// Branches leave the real axis (a local maximum of `K` along it).
    BreakAway,
    /// Branches arrive on the real axis (a local minimum of `K`).
    BreakIn,
    /// A complex point, or a degenerate one (`B'` vanishes too).
    Other,
}

/// A point of the locus with its gain.
///
/// # Examples
/// ```
/// use zplane_tf::{analysis::{root_locus, Num}, Tf, Z};
/// use zplane_poly::Q;
/// // At z = 0.5: K = -D/N = -(0.5 - 1)(0.5 - 0.25)/0.5 = 1/4, exactly.
/// let rl = root_locus(&Tf::<Z, Q>::parse("z/((z - 1)(z - 0.25))", Z::new(1.0))?)?;
/// let p = &rl.breakpoints.iter().find(|b| b.at.point.re > 0.0).unwrap().at;
/// assert_eq!(p.exact, Some(Q::new(1.into(), 2.into())));
/// assert_eq!(p.gain, Num::Exact(Q::new(1.into(), 4.into())));
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct LocusPoint {
    /// The point of the z-plane.
    pub point: Complex64,
    /// The point exactly, when it is rational (real).
    pub exact: Option<Q>,
    /// The gain `K` there (exact for exact input at a rational point).
    pub gain: Num,
    /// For exact input, a real irrational point as an algebraic number (its
    /// minimal polynomial and an isolating interval; a closed form such as
    /// `sqrt(15)/5` when it is a quadratic surd).
    pub algebraic: Option<AlgNum>,
    /// For exact input at a point whose minimal polynomial is quadratic, the
    /// gain exactly, as an element of `Q(sqrt(d))` (`1.6 - 2 sqrt(15)/5`).
    pub gain_algebraic: Option<AlgNum>,
    /// For exact input, the point as an exact complex algebraic number (its
    /// minimal polynomial and a certified isolating box; rational points and
    /// real irrational ones as [`ComplexAlgNum::Real`]). Every unit-circle
    /// crossing of exact input is named so (up to degree 64); a point whose
    /// minimal polynomial is quadratic prints in closed form
    /// (`0.75 + (sqrt(7)/4)j`). `None` for inexact input, or where the point
    /// cannot be named (see the `rlocus_alg` module).
    pub point_algebraic: Option<ComplexAlgNum>,
}

impl LocusPoint {
    /// The point's exact form where one is known: the rational (`0.5`), the
    /// real algebraic number ([`LocusPoint::algebraic`]: `sqrt(15)/5`, or
    /// `root of f in (lo, hi) ≈ v`), or the closed form of a complex point
    /// ([`LocusPoint::complex_closed_form`]).
    ///
    /// # Examples
    /// `1 + K/((z - 1)(z - 1/2)) = 0` crosses the unit circle where
    /// `|z|^2 = 0.5 + K = 1`: `K = 1/2`, `z^2 - 1.5z + 1 = 0`, so
    /// `z = 0.75 ± (sqrt(7)/4)j`; it breaks away at `z = 0.75` (by hand).
    /// ```
    /// use zplane_tf::{analysis::root_locus, Tf, Z};
    /// use zplane_poly::Q;
    /// let rl = root_locus(&Tf::<Z, Q>::parse("1/((z - 1)(z - 1/2))", Z::new(1.0))?)?;
    /// assert_eq!(rl.crossings[0].exact_text().as_deref(), Some("0.75 + (sqrt(7)/4)j"));
    /// assert_eq!(rl.breakpoints[0].at.exact_text().as_deref(), Some("0.75"));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn exact_text(&self) -> Option<String> {
        self.exact
            .as_ref()
            .map(zplane_poly::coeff::q_to_string)
            .or_else(|| self.algebraic.as_ref().map(ToString::to_string))
            .or_else(|| self.complex_closed_form())
    }

    /// The closed form of a complex (not real) point whose minimal
    /// polynomial is quadratic (`0.75 + (sqrt(7)/4)j`); `None` otherwise.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::root_locus, Tf, Z};
    /// use zplane_poly::Q;
    /// // The crossings 0.75 ± (sqrt(7)/4)j of `exact_text`'s example; the
    /// // break point 0.75 is real.
    /// let rl = root_locus(&Tf::<Z, Q>::parse("1/((z - 1)(z - 1/2))", Z::new(1.0))?)?;
    /// assert_eq!(rl.crossings[1].complex_closed_form().as_deref(), Some("0.75 - (sqrt(7)/4)j"));
    /// assert_eq!(rl.breakpoints[0].at.complex_closed_form(), None);
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn complex_closed_form(&self) -> Option<String> {
        let a = self.point_algebraic.as_ref().filter(|a| !a.is_real())?;
        (a.minimal_poly()?.degree()? == 2).then(|| a.to_string())
    }
}

/// A break-away or break-in point.
///
/// # Examples
/// ```
/// use zplane_tf::{analysis::{root_locus, BreakKind}, Tf, Z};
/// use zplane_poly::Q;
/// // At z = -0.5: K = -(-1.5)(-0.75)/(-0.5) = 9/4, a break-in point.
/// let rl = root_locus(&Tf::<Z, Q>::parse("z/((z - 1)(z - 0.25))", Z::new(1.0))?)?;
/// let b = rl.breakpoints.iter().find(|b| b.at.point.re < 0.0).unwrap();
/// assert_eq!(b.kind, BreakKind::BreakIn);
/// assert_eq!(b.at.gain.to_string(), "2.25");
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct BreakPoint {
    /// Where and at which gain.
    pub at: LocusPoint,
    /// Break-away or break-in.
    pub kind: BreakKind,
}

/// Departure angles at a pole or arrival angles at a zero.
///
/// # Examples
/// ```
/// use zplane_tf::{analysis::root_locus, Tf, Z};
/// use zplane_poly::Q;
/// // Departure angle = 180° + Σ∠(p - zeros) - Σ∠(p - other poles): at the pole 1,
/// // 180° + 0° - 0° = 180°; at 0.25, 180° + 0° - 180° = 0° (by hand).
/// let rl = root_locus(&Tf::<Z, Q>::parse("z/((z - 1)(z - 0.25))", Z::new(1.0))?)?;
/// let at = |x: f64| rl.departures.iter().find(|d| (d.point.re - x).abs() < 1e-12).unwrap();
/// assert_eq!(at(1.0).multiplicity, 1);
/// assert!((at(1.0).angles_deg[0] - 180.0).abs() < 1e-9);
/// assert!(at(0.25).angles_deg[0].abs() < 1e-9);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct LocusAngles {
    /// The pole or zero.
    pub point: Complex64,
    /// Its multiplicity (as many angles).
    pub multiplicity: usize,
    /// Angles in degrees, in (-180°, 180°].
    pub angles_deg: Vec<f64>,
}

/// The rule-based description of a root locus.
///
/// # Examples
/// Example 4.5.5, `1 + K z/((z - 1)(z - 0.4)) = 0`: two branches from the
/// poles 1 and 0.4, stable for `0 < K < 2.8` (golden `002.4.5.5.jury`), the
/// locus leaving the circle at `z = -1` (`P(-1) = 2.8 - K`).
/// ```
/// use zplane_tf::{analysis::root_locus, Tf, Z};
/// use zplane_poly::Q;
/// let rl = root_locus(&Tf::<Z, Q>::parse("z/((z - 1)(z - 0.4))", Z::new(1.0))?)?;
/// assert_eq!(rl.branches, 2);
/// assert_eq!(rl.stable_gains.len(), 1);
/// let (lo, hi) = &rl.stable_gains[0];
/// assert_eq!((lo.to_string(), hi.as_ref().unwrap().to_string()), ("0".into(), "2.8".into()));
/// assert_eq!(rl.critical_gain().unwrap().to_string(), "2.8");
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct RootLocus<C: FieldCoeff> {
    /// Number of branches, `max(deg D, deg N)`.
    pub branches: usize,
    /// The centroid of the asymptotes; `None` when no branch goes to infinity.
    pub centroid: Option<Num>,
    /// The asymptote angles in degrees.
    pub asymptote_angles: Vec<f64>,
    /// `B(z) = N' D - N D'`, whose roots are the candidates for break points.
    pub breakaway_poly: Poly<C>,
    /// Break-away and break-in points for `K ≥ 0`.
    pub breakpoints: Vec<BreakPoint>,
    /// Departure angles at the open-loop poles.
    pub departures: Vec<LocusAngles>,
    /// Arrival angles at the open-loop zeros.
    pub arrivals: Vec<LocusAngles>,
    /// The points where the locus meets the unit circle for `K > 0`, both of
    /// each conjugate pair, by increasing gain.
    pub crossings: Vec<LocusPoint>,
    /// The intervals of `K > 0` for which `D + K N` is stable, `(lo, hi)` with
    /// `hi = None` for infinity (decided exactly for exact input).
    pub stable_gains: Vec<(Num, Option<Num>)>,
}

/// Distinct roots of `p`: numeric values, exact when rational.
fn distinct_roots<C: FieldCoeff + ToComplex + 'static>(
    p: &Poly<C>,
) -> Result<Vec<(Complex64, Option<Q>, usize)>, TfError> {
    if p.degree().unwrap_or(0) == 0 {
        return Ok(Vec::new());
    }
    if let Some(q) = p.as_rational() {
        let ex = q.exact_roots();
        let mut out: Vec<_> = ex
            .rational
            .iter()
            .map(|(r, m)| {
                (Complex64::new(zplane_poly::coeff::q_to_f64(r), 0.0), Some(r.clone()), *m)
            })
            .collect();
        for f in &ex.factors {
            out.extend(f.roots.iter().map(|z| (*z, None, f.multiplicity)));
        }
        return Ok(out);
    }
    Ok(p.roots()?.into_iter().map(|r| (r.value, None, r.multiplicity)).collect())
}

/// For exact input, a real irrational root `z` of the break polynomial `b` as
/// an algebraic number, and the gain `K = -D(z)/N(z)` there exactly (an
/// element of `Q(z)`, named by its own minimal polynomial:
/// [`AlgNum::map_rational`]). The algebraic root is the real root of `b`
/// whose correctly rounded value is `z.re`; when two real roots of `b` round
/// alike (closer than an ulp) neither is named. The third value is the point
/// as a complex algebraic number: the rational or real root, or for a
/// complex `z` the one root of `b` within a few ulps of it.
fn algebraic_point<C: FieldCoeff + ToComplex + 'static>(
    b: &Poly<C>,
    n: &Poly<C>,
    d: &Poly<C>,
    z: Complex64,
    rational: Option<&Q>,
) -> (Option<AlgNum>, Option<AlgNum>, Option<ComplexAlgNum>) {
    let (Some(b), Some(n), Some(d)) = (b.as_rational(), n.as_rational(), d.as_rational()) else {
        return (None, None, None);
    };
    if let Some(q) = rational {
        return (None, None, Some(ComplexAlgNum::Real(AlgNum::Rational(q.clone()))));
    }
    if z.im != 0.0 {
        return (None, None, super::rlocus_alg::unique_root_at(&b, z, 16.0 * f64::EPSILON));
    }
    let Some(alpha) = real_root_at(&b, z.re) else {
        return (None, None, None);
    };
    let gain = alpha.map_rational(&-d.as_ref(), &n);
    let point = ComplexAlgNum::Real(alpha.clone());
    (Some(alpha), gain, Some(point))
}

/// The real root of the exact `p` whose `f64` value is `x` (within a few
/// ulps), when exactly one is.
fn real_root_at(p: &Poly<Q>, x: f64) -> Option<AlgNum> {
    // `x` is correctly rounded and `AlgNum::to_f64` within an ulp: a few ulps
    // of slack, and the match must be unique.
    let slack = 8.0 * f64::EPSILON * x.abs().max(f64::MIN_POSITIVE);
    let mut hits = AlgNum::real_roots(p).into_iter().filter(|a| (a.to_f64() - x).abs() <= slack);
    let first = hits.next()?;
    hits.next().is_none().then_some(first)
}

/// `q` as a coefficient, for the kinds that run the exact-rational
/// algorithms ([`zplane_poly::Coeff::from_rational`]).
fn from_q<C: FieldCoeff>(q: &Q) -> Option<C> {
    C::from_rational(q.clone())
}

fn wrap_deg(a: f64) -> f64 {
    let mut a = a % 360.0;
    if a <= -180.0 {
        a += 360.0;
    }
    if a > 180.0 {
        a -= 360.0;
    }
    a
}

/// Real and imaginary parts of `P(jv)` as real polynomials in `v`.
fn split_jv<C: FieldCoeff>(p: &Poly<C>) -> (Poly<C>, Poly<C>) {
    let n = p.coeffs().len();
    let mut re = vec![C::zero(); n];
    let mut im = vec![C::zero(); n];
    for (k, a) in p.coeffs().iter().enumerate() {
        // j^k = 1, j, -1, -j.
        match k % 4 {
            0 => re[k] = a.clone(),
            1 => im[k] = a.clone(),
            2 => re[k] = -a.clone(),
            _ => im[k] = -a.clone(),
        }
    }
    (Poly::from_ascending(re), Poly::from_ascending(im))
}

/// Whether `D + K N` has every root strictly inside the unit circle.
fn stable_at<C: FieldCoeff + ToComplex + 'static>(
    d: &Poly<C>,
    n: &Poly<C>,
    k: &Num,
) -> Result<bool, TfError> {
    let disk = match k.as_exact().and_then(from_q::<C>) {
        Some(kc) => disk_count(&(d + &n.scale(&kc)))?,
        None => {
            let p = &d.to_f64() + &n.to_f64().scale(&k.to_f64());
            disk_count(&p)?
        }
    };
    Ok(disk.on + disk.outside == 0)
}

fn num_half_sum(a: &Num, b: Option<&Num>) -> Num {
    match (a, b) {
        (Num::Exact(x), Some(Num::Exact(y))) => Num::Exact((x + y) / Q::from_integer(2.into())),
        (Num::Exact(x), None) => {
            Num::Exact(x * Q::from_integer(2.into()) + Q::from_integer(1.into()))
        }
        (x, Some(y)) => Num::Float(0.5 * (x.to_f64() + y.to_f64())),
        (x, None) => Num::Float(2.0 * x.to_f64() + 1.0),
    }
}

/// The distinct crossing gains as exact numbers, ascending, when every one
/// is exact (a rational, or an algebraic number from exact input).
fn exact_gains(crossings: &[LocusPoint]) -> Option<Vec<AlgNum>> {
    let mut gains: Vec<AlgNum> = Vec::new();
    for c in crossings {
        let g = match (&c.gain, &c.gain_algebraic) {
            (_, Some(a)) => a.clone(),
            (Num::Exact(q), None) => AlgNum::Rational(q.clone()),
            _ => return None,
        };
        if !gains.contains(&g) {
            gains.push(g);
        }
    }
    gains.sort();
    Some(gains)
}

/// The intervals of `K > 0` between consecutive exact crossing gains on which
/// `D + K N` is stable, each decided exactly at a rational gain strictly
/// inside it.
fn stable_intervals_exact<C: FieldCoeff + ToComplex + 'static>(
    d: &Poly<C>,
    n: &Poly<C>,
    gains: &[AlgNum],
) -> Result<Vec<(Num, Option<Num>)>, TfError> {
    let as_num = |a: &AlgNum| match a.as_rational() {
        Some(q) => Num::Exact(q.clone()),
        None => Num::Float(a.to_f64()),
    };
    let mut out = Vec::new();
    let mut lo = AlgNum::Rational(Q::zero());
    for i in 0..=gains.len() {
        let hi = gains.get(i);
        let mid = match hi {
            Some(h) => lo.rational_between(h),
            None => Some(lo.rational_above()),
        };
        // A first gain of 0 leaves no interval below it.
        if let Some(mid) = mid {
            if stable_at(d, n, &Num::Exact(mid))? {
                out.push((as_num(&lo), hi.map(as_num)));
            }
        }
        if let Some(h) = hi {
            lo = h.clone();
        }
    }
    Ok(out)
}

/// [`stable_intervals_exact`] for floating-point gains: gains within a
/// relative 1e-12 are one, and each interval is tested at its midpoint.
fn stable_intervals<C: FieldCoeff + ToComplex + 'static>(
    d: &Poly<C>,
    n: &Poly<C>,
    crossings: &[LocusPoint],
) -> Result<Vec<(Num, Option<Num>)>, TfError> {
    let mut gains: Vec<Num> = Vec::new();
    for c in crossings {
        if !gains
            .iter()
            .any(|g| (g.to_f64() - c.gain.to_f64()).abs() <= 1e-12 * g.to_f64().abs().max(1.0))
        {
            gains.push(c.gain.clone());
        }
    }
    gains.sort_by(|a, b| a.to_f64().total_cmp(&b.to_f64()));
    let mut stable_gains = Vec::new();
    let mut lo = Num::Exact(Q::zero());
    for i in 0..=gains.len() {
        let hi = gains.get(i).cloned();
        let mid = if lo.is_zero() {
            match &hi {
                Some(h) => num_half_sum(h, Some(&Num::Exact(Q::zero()))),
                None => Num::Exact(Q::from_integer(1.into())),
            }
        } else {
            num_half_sum(&lo, hi.as_ref())
        };
        if stable_at(d, n, &mid)? {
            stable_gains.push((lo.clone(), hi.clone()));
        }
        if let Some(h) = hi {
            lo = h;
        }
    }
    Ok(stable_gains)
}

/// The root locus of `1 + K L(z) = 0` by the construction rules.
///
/// # Errors
/// [`TfError::ZeroPlant`] when `L = 0`, and the root finder's errors.
///
/// # Examples
/// Example 4.6.1 of the textbook (golden `002.4.6.1`): the double integrator
/// `L = (z + 1)/(z - 1)^2` under proportional control. The seed's
/// `2z^2 + 4z - 6 = 0` has the roots `1` and `-3` (it writes `z_1 = -1`); no
/// gain stabilises the loop.
/// ```
/// use zplane_tf::{analysis::rlocus::root_locus, Tf, Z};
/// use zplane_poly::Q;
/// let l = Tf::<Z, Q>::parse("(z + 1)/(z - 1)^2", Z::new(1.0))?;
/// let rl = root_locus(&l)?;
/// assert_eq!(rl.centroid.unwrap().to_string(), "3");
/// assert_eq!(rl.asymptote_angles, [180.0]);
/// let pts: Vec<String> = rl.breakpoints.iter()
///     .map(|b| format!("{} at K = {}", b.at.exact.as_ref().unwrap(), b.at.gain)).collect();
/// assert_eq!(pts, ["-3 at K = 8", "1 at K = 0"]);
/// assert!(rl.stable_gains.is_empty());
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn root_locus<C: FieldCoeff + ToComplex + Approx + 'static>(
    l: &Tf<Z, C>,
) -> Result<RootLocus<C>, TfError> {
    if l.is_zero() {
        return Err(TfError::ZeroPlant);
    }
    let (n, d) = (l.num().clone(), l.den().clone());
    let (nd, dd) = (n.degree().unwrap_or(0), d.degree().unwrap_or(0));
    let branches = nd.max(dd);
    // Asymptotes.
    let (centroid, asymptote_angles) = if dd > nd {
        let q = dd - nd;
        let sp = -(d.coeff(dd - 1) / d.leading_coeff());
        let sz = if nd > 0 { -(n.coeff(nd - 1) / n.leading_coeff()) } else { C::zero() };
        let mut qc = C::zero();
        for _ in 0..q {
            qc = qc + C::one();
        }
        let c = (sp - sz) / qc;
        (
            Some(to_num(&c)),
            (0..q).map(|i| wrap_deg((2 * i + 1) as f64 * 180.0 / q as f64)).collect(),
        )
    } else {
        (None, Vec::new())
    };
    // Break points.
    let b = &(&n.derivative() * &d) - &(&n * &d.derivative());
    let bp = b.derivative();
    let mut breakpoints = Vec::new();
    for (z, ex, _) in distinct_roots(&b)? {
        let (gain, kind) = match ex.as_ref().and_then(from_q::<C>) {
            Some(zc) => {
                let nz = n.eval(&zc);
                if nz.is_zero() {
                    continue;
                }
                let k = -(d.eval(&zc) / nz);
                let kn = to_num(&k);
                if kn.is_negative() {
                    continue;
                }
                let s = bp.eval(&zc);
                let kind = if s.is_zero() {
                    BreakKind::Other
                } else if to_num(&s).is_negative() {
                    BreakKind::BreakAway
                } else {
                    BreakKind::BreakIn
                };
                (kn, kind)
            }
            None => {
                let nz = n.eval_complex(z);
                if nz.norm() == 0.0 {
                    continue;
                }
                let k = -d.eval_complex(z) / nz;
                let tol = 1e-8 * k.norm().max(1.0);
                if k.im.abs() > tol || k.re < -tol {
                    continue;
                }
                let kind = if z.im.abs() > 1e-12 * z.norm().max(1.0) {
                    BreakKind::Other
                } else {
                    let s = bp.eval_complex(z).re;
                    if s < 0.0 {
                        BreakKind::BreakAway
                    } else if s > 0.0 {
                        BreakKind::BreakIn
                    } else {
                        BreakKind::Other
                    }
                };
                (Num::Float(k.re.max(0.0)), kind)
            }
        };
        let (algebraic, gain_algebraic, point_algebraic) =
            algebraic_point(&b, &n, &d, z, ex.as_ref());
        breakpoints.push(BreakPoint {
            at: LocusPoint {
                point: z,
                exact: ex,
                gain,
                algebraic,
                gain_algebraic,
                point_algebraic,
            },
            kind,
        });
    }
    breakpoints.sort_by(|a, b| {
        a.at.point.re.total_cmp(&b.at.point.re).then(a.at.point.im.total_cmp(&b.at.point.im))
    });
    // Departure and arrival angles.
    let poles = distinct_roots(&d)?;
    let zeros = distinct_roots(&n)?;
    let arg = |a: Complex64, b: Complex64| (a - b).arg().to_degrees();
    let mut departures = Vec::new();
    for (i, (p, _, m)) in poles.iter().enumerate() {
        let mut s: f64 = zeros.iter().map(|(z, _, mz)| *mz as f64 * arg(*p, *z)).sum();
        s -= poles
            .iter()
            .enumerate()
            .filter(|(j, _)| *j != i)
            .map(|(_, (q, _, mq))| *mq as f64 * arg(*p, *q))
            .sum::<f64>();
        let angles =
            (0..*m).map(|l| wrap_deg((s - 180.0 - 360.0 * l as f64) / *m as f64)).collect();
        departures.push(LocusAngles { point: *p, multiplicity: *m, angles_deg: angles });
    }
    let mut arrivals = Vec::new();
    for (i, (z0, _, m)) in zeros.iter().enumerate() {
        let mut s: f64 = poles.iter().map(|(p, _, mp)| *mp as f64 * arg(*z0, *p)).sum();
        s -= zeros
            .iter()
            .enumerate()
            .filter(|(j, _)| *j != i)
            .map(|(_, (q, _, mq))| *mq as f64 * arg(*z0, *q))
            .sum::<f64>();
        let angles =
            (0..*m).map(|l| wrap_deg((s + 180.0 + 360.0 * l as f64) / *m as f64)).collect();
        arrivals.push(LocusAngles { point: *z0, multiplicity: *m, angles_deg: angles });
    }
    let crossings = unit_circle_crossings(&n, &d, branches)?;
    let stable_gains = match exact_gains(&crossings) {
        Some(gains) => stable_intervals_exact(&d, &n, &gains)?,
        None => stable_intervals(&d, &n, &crossings)?,
    };
    Ok(RootLocus {
        branches,
        centroid,
        asymptote_angles,
        breakaway_poly: b,
        breakpoints,
        departures,
        arrivals,
        crossings,
        stable_gains,
    })
}

fn unit_circle_crossings<C: FieldCoeff + ToComplex + Approx + 'static>(
    n: &Poly<C>,
    d: &Poly<C>,
    deg: usize,
) -> Result<Vec<LocusPoint>, TfError> {
    let one = C::one();
    let m = Mobius::new(one.clone(), one.clone(), -one.clone(), one.clone());
    let (dw, nw) = (d.mobius_deg(&m, deg)?, n.mobius_deg(&m, deg)?);
    let (dr, di) = split_jv(&dw);
    let (nr, ni) = split_jv(&nw);
    let e = &(&dr * &ni) - &(&di * &nr);
    let mut out = Vec::new();
    let to_point = |v: f64| Complex64::new(1.0, v) / Complex64::new(1.0, -v);
    if !e.is_zero() {
        for (v, ex, _) in distinct_roots(&e)? {
            if v.im.abs() > 1e-9 * v.norm().max(1.0) {
                continue;
            }
            match ex.as_ref().and_then(from_q::<C>) {
                Some(vc) => {
                    let (a, b) = (nr.eval(&vc), ni.eval(&vc));
                    let k = if !a.is_zero() {
                        -(dr.eval(&vc) / a)
                    } else if !b.is_zero() {
                        -(di.eval(&vc) / b)
                    } else {
                        continue;
                    };
                    let kn = to_num(&k);
                    if kn.is_zero() || kn.is_negative() {
                        continue;
                    }
                    let exact_point =
                        ex.as_ref().filter(|q| q.is_zero()).map(|_| Q::from_integer(1.into()));
                    let point_algebraic = ex.as_ref().and_then(|q| {
                        super::rlocus_alg::circle_point(&AlgNum::Rational(q.clone()))
                    });
                    out.push(LocusPoint {
                        point: to_point(v.re),
                        exact: exact_point,
                        gain: kn,
                        algebraic: None,
                        gain_algebraic: None,
                        point_algebraic,
                    });
                }
                None => {
                    if let Some((alpha, gain)) =
                        exact_crossing_gain(&e, &[&dr, &di, &nr, &ni], v.re)
                    {
                        // Exact input at an irrational v: the gain and the
                        // point exactly.
                        if gain.cmp_rational(&Q::zero()).is_gt() {
                            out.push(LocusPoint {
                                point: to_point(v.re),
                                exact: None,
                                gain: match gain.as_rational() {
                                    Some(q) => Num::Exact(q.clone()),
                                    None => Num::Float(gain.to_f64()),
                                },
                                algebraic: None,
                                gain_algebraic: gain.as_rational().is_none().then_some(gain),
                                point_algebraic: super::rlocus_alg::circle_point(&alpha),
                            });
                        }
                        continue;
                    }
                    let w = Complex64::new(0.0, v.re);
                    let nv = nw.eval_complex(w);
                    if nv.norm() == 0.0 {
                        continue;
                    }
                    let k = -dw.eval_complex(w) / nv;
                    if k.re <= 0.0 || k.im.abs() > 1e-8 * k.norm() {
                        continue;
                    }
                    out.push(LocusPoint {
                        point: to_point(v.re),
                        exact: None,
                        gain: Num::Float(k.re),
                        algebraic: None,
                        gain_algebraic: None,
                        point_algebraic: None,
                    });
                }
            }
        }
    }
    // z = -1 is w = ∞.
    let m1 = -C::one();
    let nm = n.eval(&m1);
    if !nm.is_zero() {
        let k = to_num(&(-(d.eval(&m1) / nm)));
        if !k.is_zero() && !k.is_negative() {
            out.push(LocusPoint {
                point: Complex64::new(-1.0, 0.0),
                exact: Some(-Q::from_integer(1.into())),
                gain: k,
                algebraic: None,
                gain_algebraic: None,
                point_algebraic: C::EXACT
                    .then(|| ComplexAlgNum::Real(AlgNum::Rational(-Q::from_integer(1.into())))),
            });
        }
    }
    out.sort_by(|a, b| {
        a.gain.to_f64().total_cmp(&b.gain.to_f64()).then(b.point.im.total_cmp(&a.point.im))
    });
    Ok(out)
}

/// For exact input, the gain at the unit-circle crossing of the irrational
/// real root `v` of `E` (whose `f64` value is `v`): `K = -D_r(v)/N_r(v)`, or
/// `-D_i(v)/N_i(v)` where `N_r(v) = 0`, exactly ([`AlgNum::map_rational`]).
/// `None` for inexact input, or when `v` is not named exactly. Returns `v`
/// exactly with the gain.
fn exact_crossing_gain<C: FieldCoeff + 'static>(
    e: &Poly<C>,
    parts: &[&Poly<C>; 4],
    v: f64,
) -> Option<(AlgNum, AlgNum)> {
    let e = e.as_rational()?;
    let q = |p: &Poly<C>| p.as_rational().map(std::borrow::Cow::into_owned);
    let (dr, di, nr, ni) = (q(parts[0])?, q(parts[1])?, q(parts[2])?, q(parts[3])?);
    let alpha = real_root_at(&e, v)?;
    let gain = alpha.map_rational(&-&dr, &nr).or_else(|| alpha.map_rational(&-&di, &ni))?;
    Some((alpha, gain))
}

/// Options of [`trace`].
///
/// # Examples
/// ```
/// use zplane_tf::{analysis::rlocus::{trace, TraceOptions}, Tf, Z};
/// // Traced up to K = 1: the last gain is 1.
/// let l = Tf::<Z, f64>::parse("z/((z - 1)(z - 0.25))", Z::new(1.0))?;
/// let t = trace(&l, TraceOptions { k_max: Some(1.0), ..TraceOptions::default() })?;
/// assert_eq!(t.gains.last(), Some(&1.0));
/// assert!(t.gains.windows(2).all(|w| w[0] < w[1]));
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceOptions {
    /// Largest gain traced; `None`: ten times the largest crossing or break
    /// gain, at least 100.
    pub k_max: Option<f64>,
    /// Largest move of any branch between two steps, relative to the size of
    /// the picture (the largest pole or zero modulus, at least 1).
    pub max_step: f64,
    /// Upper bound on the number of gains.
    pub max_points: usize,
}

impl Default for TraceOptions {
    fn default() -> Self {
        TraceOptions { k_max: None, max_step: 0.02, max_points: 4000 }
    }
}

/// Traced branches: `branches[b][i]` is a root of `D + gains[i] N`.
///
/// # Examples
/// ```
/// use zplane_tf::{analysis::rlocus::{trace, TraceOptions}, Tf, Z};
/// // At K = 1 the closed loop is z^2 - 0.25z + 0.25, whose complex roots have
/// // |z|^2 = 0.25 (their product), so both branches end on |z| = 0.5.
/// let l = Tf::<Z, f64>::parse("z/((z - 1)(z - 0.25))", Z::new(1.0))?;
/// let t = trace(&l, TraceOptions { k_max: Some(1.0), ..TraceOptions::default() })?;
/// assert_eq!(t.branches.len(), 2);
/// for b in &t.branches {
///     assert_eq!(b.len(), t.gains.len());
///     assert!((b.last().unwrap().norm() - 0.5).abs() < 1e-12);
/// }
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    /// The gains, increasing from 0.
    pub gains: Vec<f64>,
    /// One sequence of points per branch.
    pub branches: Vec<Vec<Complex64>>,
}

fn all_roots(p: &Poly<f64>) -> Result<Vec<Complex64>, TfError> {
    if p.degree().unwrap_or(0) == 0 {
        return Ok(Vec::new());
    }
    Ok(p.roots()?.iter().flat_map(|r| std::iter::repeat_n(r.value, r.multiplicity)).collect())
}

/// Traces the branches of the locus by continuation in `K`: the step in
/// `log K` grows while every branch moves less than `max_step` and is halved
/// when one moves more; roots are matched to the nearest previous point.
///
/// # Errors
/// As [`root_locus`].
///
/// # Examples
/// ```
/// use zplane_tf::{analysis::rlocus::{trace, TraceOptions}, Tf, Z};
/// let l = Tf::<Z, f64>::parse("z/((z - 1)(z - 0.368))", Z::new(0.5))?;
/// let t = trace(&l, TraceOptions::default())?;
/// assert_eq!(t.branches.len(), 2);
/// // The branches start at the open-loop poles 1 and 0.368.
/// let mut start: Vec<f64> = t.branches.iter().map(|b| b[0].re).collect();
/// start.sort_by(f64::total_cmp);
/// assert!((start[0] - 0.368).abs() < 1e-12 && (start[1] - 1.0).abs() < 1e-12);
/// # Ok::<(), zplane_tf::TfError>(())
/// ```
pub fn trace<C: FieldCoeff + ToComplex + Approx + 'static>(
    l: &Tf<Z, C>,
    opts: TraceOptions,
) -> Result<Trace, TfError> {
    let lf = l.to_f64();
    let rl = root_locus(&lf)?;
    let (n, d) = (lf.num().clone(), lf.den().clone());
    let k_max = opts.k_max.unwrap_or_else(|| {
        let g = rl
            .crossings
            .iter()
            .map(|c| c.gain.to_f64())
            .chain(rl.breakpoints.iter().map(|b| b.at.gain.to_f64()))
            .fold(0.0, f64::max);
        (10.0 * g).max(100.0)
    });
    let scale =
        all_roots(&d)?.iter().chain(all_roots(&n)?.iter()).map(|z| z.norm()).fold(1.0, f64::max);
    let h = opts.max_step * scale;
    let char_at = |k: f64| -> Poly<f64> {
        if d.degree() >= n.degree() {
            &d + &n.scale(&k)
        } else {
            &d.scale(&(1.0 / k.max(f64::MIN_POSITIVE))) + &n
        }
    };
    let mut cur = all_roots(&char_at(0.0))?;
    let nb = cur.len();
    let mut branches: Vec<Vec<Complex64>> = cur.iter().map(|z| vec![*z]).collect();
    let mut gains = vec![0.0];
    let mut k = k_max * 1e-8;
    let mut ratio: f64 = 2.0;
    while gains.len() < opts.max_points {
        let next = all_roots(&char_at(k))?;
        if next.len() != nb {
            break;
        }
        // Greedy nearest matching.
        let mut used = vec![false; nb];
        let mut matched = vec![Complex64::new(0.0, 0.0); nb];
        let mut worst: f64 = 0.0;
        for (b, z) in cur.iter().enumerate() {
            let (j, dist) = next
                .iter()
                .enumerate()
                .filter(|(j, _)| !used[*j])
                .map(|(j, w)| (j, (w - z).norm()))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .unwrap_or((0, 0.0));
            used[j] = true;
            matched[b] = next[j];
            worst = worst.max(dist);
        }
        if worst > h && ratio > 1.0 + 1e-6 {
            k /= ratio;
            ratio = ratio.sqrt();
            k *= ratio;
            continue;
        }
        for (b, z) in matched.iter().enumerate() {
            branches[b].push(*z);
        }
        gains.push(k);
        cur = matched;
        if k >= k_max {
            break;
        }
        if worst < 0.25 * h {
            ratio = (ratio * ratio).min(4.0);
        }
        k = (k * ratio).min(k_max);
    }
    Ok(Trace { gains, branches })
}

impl<C: FieldCoeff> RootLocus<C> {
    /// The smallest positive gain at which the locus meets the unit circle.
    ///
    /// # Examples
    /// ```
    /// use zplane_tf::{analysis::root_locus, Tf, Z};
    /// use zplane_poly::Q;
    /// // z^2 + (K - 1.25)z + 0.25 has P(-1) = 2.5 - K: the locus leaves the circle
    /// // at z = -1 for K = 2.5 (Jury, by hand).
    /// let rl = root_locus(&Tf::<Z, Q>::parse("z/((z - 1)(z - 0.25))", Z::new(1.0))?)?;
    /// assert_eq!(rl.critical_gain().unwrap().to_string(), "2.5");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn critical_gain(&self) -> Option<&Num> {
        self.crossings.first().map(|c| &c.gain)
    }

    /// The break-point polynomial `N' D - N D'` in one line, as every
    /// polynomial prints (its `Display`, the presentation tree's text):
    /// `-z^2 + 0.368` for exact input, `-z^2 + exp(-1)` over known
    /// constants.
    ///
    /// # Examples
    /// Example 4.6.2, `L = z/((z - 1)(z - 0.368))`: `N' D - N D' = (z^2 -
    /// 1.368z + 0.368) - z(2z - 1.368) = -z^2 + 0.368` (by hand), and with
    /// `e^{-1}` for `0.368`, `-z^2 + exp(-1)`.
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let exact = AnyTf::parse("z/((z - 1)(z - 0.368))", &Parse::default())?.root_locus()?;
    /// assert_eq!(exact.breakaway_text(), "-z^2 + 0.368");
    /// let constants = AnyTf::parse("z/((z - 1)(z - exp(-1)))", &Parse::default())?;
    /// assert_eq!(constants.root_locus_constants()?.breakaway_text(), "-z^2 + exp(-1)");
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn breakaway_text(&self) -> String {
        self.breakaway_poly.to_string()
    }

    /// The break-point polynomial's coefficients, highest power first, as
    /// text and (when all are numbers) values: the shape of a JSON
    /// polynomial, the same for every coefficient kind
    /// ([`CoeffRow`](crate::any::render::CoeffRow)).
    ///
    /// # Examples
    /// Example 4.6.2 as above: `-z^2 + 0.368`; over `exp(-1)` the values are
    /// left out.
    /// ```
    /// use zplane_tf::any::{AnyTf, Parse};
    /// let exact = AnyTf::parse("z/((z - 1)(z - 0.368))", &Parse::default())?.root_locus()?;
    /// let row = exact.breakaway_row();
    /// assert_eq!(row.exact, ["-1", "0", "0.368"]);
    /// assert_eq!(row.values, Some(vec![-1.0, 0.0, 0.368]));
    /// let constants = AnyTf::parse("z/((z - 1)(z - exp(-1)))", &Parse::default())?;
    /// let row = constants.root_locus_constants()?.breakaway_row();
    /// assert_eq!((row.exact[2].as_str(), row.values), ("exp(-1)", None));
    /// # Ok::<(), zplane_tf::TfError>(())
    /// ```
    #[must_use]
    pub fn breakaway_row(&self) -> crate::any::render::CoeffRow {
        crate::any::render::CoeffRow::of(&self.breakaway_poly)
    }
}
