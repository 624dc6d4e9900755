//! Exact complex algebraic numbers: the roots of integer polynomials, real or
//! not, each named by its minimal polynomial and an isolating region.
//!
//! A real root is an [`AlgNum`] (isolating interval). A non-real root `ζ` of
//! an irreducible `f` of degree `n` is isolated by an open box
//! `(re_lo, re_hi) × (im_lo, im_hi)` with rational ends, inside one half
//! plane, that contains `ζ` and no other root of `f`.
//!
//! **Certificate.** For any `z` that is not a root, `f'/f = Σ 1/(z - ζ_k)`, so
//! `|f'(z)/f(z)| ≤ n / min_k |z - ζ_k|`: the closed disc of radius
//! `n |f(z)/f'(z)|` about `z` holds a root. The numeric solver's
//! approximations of the `c` roots in the upper half plane (their number is
//! `(n - r)/2`, `r` the exact count of real roots) are turned into exact
//! dyadic points; `f` and `f'` are evaluated there exactly, in Gaussian
//! integers. When the `c` discs (radii rounded up) lie in the upper half
//! plane and are pairwise disjoint, each holds exactly one of the `c` upper
//! roots; the box about a disc isolates its root when it meets no other disc.
//! Lower roots are the conjugates. Where the approximations are not good
//! enough the points are improved by Newton steps in exact arithmetic
//! (rounded to a growing number of bits) and the test is repeated. Nothing is
//! decided in floating point.
//!
//! **Refinement** takes a Newton step from the box's centre and keeps the new
//! disc when it lies inside the old box (then its root is the box's root):
//! the box shrinks quadratically, to any number of digits.
//!
//! **Equality**: the same minimal polynomial and the same root, decided by
//! refining until one box lies inside the other (equal) or they are disjoint.

use std::fmt;

use num_bigint::BigInt;
use num_complex::Complex64;
use num_traits::{One, Signed, Zero};
use zplane_poly::coeff::{f64_to_q, q_to_f64};
use zplane_poly::expr::{ComplexStyle, Expr, NumFormat, Number};
use zplane_poly::roots::{ExactFactor, ExactRoots, quadratic_surd_expr};
use zplane_poly::{Poly, PolyError, Q, Var};

use crate::algnum::{AlgNum, approx_expr, primitive_q, root_of_expr};

/// An exact complex algebraic number.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// use zplane_sym::region::ComplexAlgNum;
/// // z^3 - 2: the real cube root of 2 and the pair 2^(1/3) e^(±2πj/3).
/// let p: Poly<Q> = "z^3 - 2".parse().unwrap();
/// let r = ComplexAlgNum::roots(&p).unwrap();
/// assert_eq!(r.len(), 3);
/// let z = r[1].0.to_c64();
/// assert!((z.re + 2f64.cbrt() / 2.0).abs() < 1e-15);
/// assert!((z.im - 2f64.cbrt() * 3f64.sqrt() / 2.0).abs() < 1e-15);
/// assert_eq!(r[2].0, r[1].0.conj());
/// // Quadratic factors print in closed form.
/// let q = ComplexAlgNum::roots(&"z^2 - z + 1".parse().unwrap()).unwrap();
/// assert_eq!(q[0].0.to_string(), "0.5 + (sqrt(3)/2)j");
/// ```
#[derive(Clone)]
pub enum ComplexAlgNum {
    /// A real algebraic number.
    Real(AlgNum),
    /// The root of `poly` in the open box `re × im`.
    NonReal {
        /// The minimal polynomial: irreducible, primitive, positive leading
        /// coefficient, degree at least 2.
        poly: Poly<Q>,
        /// The real part lies strictly inside `(re.0, re.1)`.
        re: (Q, Q),
        /// The imaginary part lies strictly inside `(im.0, im.1)`, an
        /// interval of one sign.
        im: (Q, Q),
    },
}

/// A Gaussian rational `re + j im`.
type Gq = (Q, Q);

/// A box `(re_lo, re_hi) × (im_lo, im_hi)`.
type Boxed = ((Q, Q), (Q, Q));

fn two() -> Q {
    Q::from_integer(BigInt::from(2))
}

/// `f(z)` and `f'(z)` for the integer polynomial `c` (ascending) at the
/// dyadic point `z = (a + jb)/2^e`, as Gaussian integers scaled by `2^(e n)`
/// and `2^(e (n-1))`.
fn eval_dyadic(
    c: &[BigInt],
    a: &BigInt,
    b: &BigInt,
    e: usize,
) -> ((BigInt, BigInt), (BigInt, BigInt)) {
    let n = c.len() - 1;
    // Horner: acc = acc (a + jb) + c_k 2^(e (n - k)), for f and for f'.
    let (mut fr, mut fi) = (c[n].clone(), BigInt::zero());
    let (mut dr, mut di) = (BigInt::from(n) * &c[n], BigInt::zero());
    for k in (0..n).rev() {
        let scale = BigInt::one() << (e * (n - k));
        let (nr, ni) = (&fr * a - &fi * b, &fr * b + &fi * a);
        fr = nr + &c[k] * &scale;
        fi = ni;
        if k >= 1 {
            let dscale = BigInt::one() << (e * (n - k));
            let (nr, ni) = (&dr * a - &di * b, &dr * b + &di * a);
            dr = nr + BigInt::from(k) * &c[k] * dscale;
            di = ni;
        }
    }
    ((fr, fi), (dr, di))
}

/// `z` with both parts over one power-of-two denominator: `(a, b, e)`.
fn dyadic_parts(z: &Gq) -> Option<(BigInt, BigInt, usize)> {
    let e = z.0.denom().bits().max(z.1.denom().bits()).saturating_sub(1) as usize;
    let d = BigInt::one() << e;
    let a = z.0.numer() * (&d / z.0.denom());
    let b = z.1.numer() * (&d / z.1.denom());
    // Both denominators are powers of two (checked by the caller's rounding).
    (&a * z.0.denom() == z.0.numer() * &d && &b * z.1.denom() == z.1.numer() * &d)
        .then_some((a, b, e))
}

/// `|F|^2` of a Gaussian integer.
fn norm2(x: &(BigInt, BigInt)) -> BigInt {
    &x.0 * &x.0 + &x.1 * &x.1
}

/// The dyadic rational `k / 2^p` (`p` may be negative), reduced without a
/// gcd: only powers of two are cancelled.
fn dyadic(k: BigInt, p: i64) -> Q {
    if k.is_zero() {
        return Q::zero();
    }
    if p <= 0 {
        return Q::from_integer(k << (-p) as usize);
    }
    let tz = k.trailing_zeros().unwrap_or(0).min(p as u64);
    Q::new_raw(k >> tz as usize, BigInt::one() << (p as u64 - tz) as usize)
}

/// `round(n / d)` for `d > 0`.
fn div_round(n: &BigInt, d: &BigInt) -> BigInt {
    let two_n: BigInt = n << 1usize;
    num_integer::Integer::div_floor(&(two_n + d), &(d << 1usize))
}

/// A dyadic rational `ρ ≥ sqrt(num/den)` with 64 significant bits, inflated
/// by a relative `2^-40` (so that a disc's boundary never passes through its
/// root); integer arithmetic only.
fn sqrt_up(num: &BigInt, den: &BigInt) -> Q {
    // ρ = (isqrt(floor(num 4^t / den)) + 1) / 2^t, t putting 64 bits in the root.
    let log2 = (num.bits() as i64 - den.bits() as i64) / 2;
    let t = 64 - log2;
    let scaled =
        if t >= 0 { (num << (2 * t) as usize) / den } else { num / (den << (-2 * t) as usize) };
    let r = scaled.sqrt() + 1u32;
    let r = &r + (&r >> 40usize) + 1u32;
    dyadic(r, t)
}

/// `floor(log2 max(|re|, |im|))` of a point, from its `f64` value (0 for 0).
fn magnitude(z: &Gq) -> i64 {
    let m = q_to_f64(&z.0).abs().max(q_to_f64(&z.1).abs());
    if m == 0.0 || !m.is_finite() { 0 } else { m.log2().floor() as i64 }
}

/// The Newton disc about the dyadic `z`: a dyadic radius bounding
/// `n |f(z)/f'(z)|` from above, and the Newton step `z - f/f'` rounded to
/// `bits` bits below the point's magnitude. `None` when `f'(z) = 0`.
/// Integer arithmetic only (no gcd of the large values).
fn newton_disc(c: &[BigInt], z: &Gq, bits: usize) -> Option<(Q, Gq)> {
    let (a, b, e) = dyadic_parts(z)?;
    let (f, d) = eval_dyadic(c, &a, &b, e);
    let dn = norm2(&d);
    if dn.is_zero() {
        return None;
    }
    let n = c.len() - 1;
    // f(z) = F / 2^(e n), f'(z) = F' / 2^(e (n-1)): f/f' = F / (F' 2^e), and
    // r^2 = n^2 |F|^2 / (|F'|^2 4^e).
    let fnorm = norm2(&f);
    let r = if fnorm.is_zero() {
        // z exactly a root (a Gaussian rational root of a quadratic): any
        // positive radius will do; one far below the point's resolution.
        dyadic(BigInt::one(), e as i64 + 64)
    } else {
        sqrt_up(&(BigInt::from(n * n) * fnorm), &(&dn << (2 * e)))
    };
    // The step z - F conj(F') / (|F'|^2 2^e) with p fractional bits.
    let p = (bits as i64 - magnitude(z)).max(16);
    let (qr, qi) = (&f.0 * &d.0 + &f.1 * &d.1, &f.1 * &d.0 - &f.0 * &d.1);
    let dd = &dn << e;
    let (cr, ci) = (div_round(&(qr << p as usize), &dd), div_round(&(qi << p as usize), &dd));
    let at = |x: &BigInt| -> BigInt {
        // x / 2^e as an integer count of 2^-p.
        if p as usize >= e {
            x << (p as usize - e)
        } else {
            div_round(x, &(BigInt::one() << (e - p as usize)))
        }
    };
    let step = (dyadic(at(&a) - cr, p), dyadic(at(&b) - ci, p));
    Some((r, step))
}

/// The squared distance from `p` to the closed box `re × im`.
fn dist2_to_box(p: &Gq, re: &(Q, Q), im: &(Q, Q)) -> Q {
    let gap = |x: &Q, lo: &Q, hi: &Q| {
        if x < lo {
            lo - x
        } else if x > hi {
            x - hi
        } else {
            Q::zero()
        }
    };
    let (dx, dy) = (gap(&p.0, &re.0, &re.1), gap(&p.1, &im.0, &im.1));
    &dx * &dx + &dy * &dy
}

fn int_coeffs(f: &Poly<Q>) -> Vec<BigInt> {
    f.coeffs().iter().map(|c| c.numer().clone()).collect()
}

/// Certified boxes for the non-real roots of the irreducible primitive `f`
/// from approximations of them (any order, conjugates included or not).
fn certify(
    f: &Poly<Q>,
    reals: &[AlgNum],
    approx: &[Complex64],
) -> Result<Vec<ComplexAlgNum>, PolyError> {
    let n = f.degree().unwrap_or(0);
    let c = (n - reals.len()) / 2;
    if c == 0 {
        return Ok(Vec::new());
    }
    let coeffs = int_coeffs(f);
    // Starting points for the c upper roots: drop the approximation nearest
    // to each exact real root; keep those above the axis; a pair of roots
    // the solver placed on the axis (a close conjugate pair it saw as two
    // real roots) becomes their midpoint lifted off the axis, and Newton's
    // steps below take each point to its root.
    let mut rest: Vec<Complex64> = approx.to_vec();
    for x in reals {
        let x = x.to_f64();
        if let Some(i) =
            (0..rest.len()).min_by(|&i, &j| (rest[i] - x).norm().total_cmp(&(rest[j] - x).norm()))
        {
            rest.swap_remove(i);
        }
    }
    let mut upper: Vec<Complex64> = rest.iter().filter(|z| z.im > 0.0).copied().collect();
    let mut flat: Vec<f64> = rest.iter().filter(|z| z.im == 0.0).map(|z| z.re).collect();
    flat.sort_by(f64::total_cmp);
    for pair in flat.chunks(2) {
        let (a, b) = (pair[0], *pair.last().unwrap_or(&pair[0]));
        let lift = (0.5 * (b - a)).max(1e-9 * a.abs().max(1.0));
        upper.push(Complex64::new(0.5 * (a + b), lift));
    }
    if upper.len() != c {
        return Err(PolyError::NoConvergence {
            what: "certifying isolating boxes of complex roots",
        });
    }
    let mut pts: Vec<Gq> = Vec::with_capacity(c);
    for z in &upper {
        let (Some(re), Some(im)) = (f64_to_q(z.re), f64_to_q(z.im)) else {
            return Err(PolyError::RootOutOfRange);
        };
        pts.push((re, im));
    }
    let mut bits = 64;
    for _ in 0..8 {
        let discs: Option<Vec<(Q, Gq)>> =
            pts.iter().map(|z| newton_disc(&coeffs, z, bits)).collect();
        if let Some(discs) = discs {
            if let Some(boxes) = isolate_boxes(&pts, &discs) {
                return Ok(boxes
                    .into_iter()
                    .map(|(re, im)| ComplexAlgNum::NonReal { poly: f.clone(), re, im })
                    .collect());
            }
            // Newton steps, at twice the bits each time.
            pts = discs.into_iter().map(|(_, step)| step).collect();
        } else {
            // f'(z) = 0 at an approximation: perturb it.
            pts = pts
                .iter()
                .map(|z| (&z.0 + Q::new(BigInt::one(), BigInt::one() << bits), z.1.clone()))
                .collect();
        }
        bits *= 2;
    }
    Err(PolyError::NoConvergence { what: "certifying isolating boxes of complex roots" })
}

/// Boxes about the discs `(radius, _)` centred at `pts` when they certify
/// the roots (upper half plane, pairwise disjoint, each box meeting no other
/// disc).
fn isolate_boxes(pts: &[Gq], discs: &[(Q, Gq)]) -> Option<Vec<Boxed>> {
    let mut boxes = Vec::with_capacity(pts.len());
    for (z, (r, _)) in pts.iter().zip(discs) {
        if z.1 <= *r {
            return None;
        }
        boxes.push(((&z.0 - r, &z.0 + r), (&z.1 - r, &z.1 + r)));
    }
    for (i, (re, im)) in boxes.iter().enumerate() {
        for (j, (z, (r, _))) in pts.iter().zip(discs).enumerate() {
            if i != j && dist2_to_box(z, re, im) <= r * r {
                return None;
            }
        }
    }
    Some(boxes)
}

/// The roots of one irreducible factor (degree 2 or more) as certified
/// numbers: its real roots ascending, then each root of the upper half
/// plane followed by its conjugate. Certified from the factor's numeric
/// roots (see the module docs).
pub(crate) fn factor_numbers(fac: &ExactFactor) -> Result<Vec<ComplexAlgNum>, PolyError> {
    let f = primitive_q(&fac.poly);
    let reals = AlgNum::real_roots(&f);
    let upper = certify(&f, &reals, &fac.roots)?;
    let mut out: Vec<ComplexAlgNum> = reals.into_iter().map(ComplexAlgNum::Real).collect();
    for u in upper {
        let l = u.conj();
        out.push(u);
        out.push(l);
    }
    Ok(out)
}

impl ComplexAlgNum {
    /// Every root of the exact `p` with its multiplicity, sorted by
    /// decreasing real part, then decreasing imaginary part (as
    /// [`Poly::roots`] sorts). Real roots are [`AlgNum`]s; non-real ones
    /// carry certified isolating boxes.
    ///
    /// # Errors
    /// [`PolyError::NoConvergence`] when the numeric approximations of a
    /// factor's roots cannot be certified (not seen), and the numeric
    /// solver's errors ([`Poly::try_exact_roots`]).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::region::ComplexAlgNum;
    /// let r = ComplexAlgNum::roots(&"z^2 + 1".parse().unwrap()).unwrap();
    /// assert_eq!(r.len(), 2);
    /// assert!(r.iter().all(|(x, m)| !x.is_real() && *m == 1));
    /// ```
    pub fn roots(p: &Poly<Q>) -> Result<Vec<(ComplexAlgNum, usize)>, PolyError> {
        Self::from_exact_roots(&p.try_exact_roots()?)
    }

    /// [`ComplexAlgNum::roots`] from an exact factorization with numeric
    /// roots already computed.
    ///
    /// # Errors
    /// As [`ComplexAlgNum::roots`].
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_sym::region::ComplexAlgNum;
    /// let p: Poly<Q> = "(z - 1)^2 (z^2 + 1)".parse().unwrap();
    /// let r = ComplexAlgNum::from_exact_roots(&p.try_exact_roots().unwrap()).unwrap();
    /// assert_eq!(r, ComplexAlgNum::roots(&p).unwrap());
    /// assert_eq!(r.iter().map(|(_, m)| m).sum::<usize>(), 4);
    /// ```
    pub fn from_exact_roots(e: &ExactRoots) -> Result<Vec<(ComplexAlgNum, usize)>, PolyError> {
        let mut out: Vec<(ComplexAlgNum, usize)> = e
            .rational
            .iter()
            .map(|(q, m)| (ComplexAlgNum::Real(AlgNum::Rational(q.clone())), *m))
            .collect();
        for fac in &e.factors {
            out.extend(factor_numbers(fac)?.into_iter().map(|x| (x, fac.multiplicity)));
        }
        let mut keyed: Vec<(Complex64, (ComplexAlgNum, usize))> =
            out.into_iter().map(|x| (x.0.to_c64(), x)).collect();
        keyed.sort_by(|a, b| b.0.re.total_cmp(&a.0.re).then(b.0.im.total_cmp(&a.0.im)));
        Ok(keyed.into_iter().map(|(_, x)| x).collect())
    }

    /// Whether the number is real.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::region::ComplexAlgNum;
    /// let r = ComplexAlgNum::roots(&"(z - 2)(z^2 + 1)".parse().unwrap()).unwrap();
    /// assert_eq!(r.iter().filter(|(x, _)| x.is_real()).count(), 1);
    /// ```
    #[must_use]
    pub fn is_real(&self) -> bool {
        matches!(self, ComplexAlgNum::Real(_))
    }

    /// The real number, if real.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::region::{AlgNum, ComplexAlgNum};
    /// let r = ComplexAlgNum::roots(&"z - 2".parse().unwrap()).unwrap();
    /// assert_eq!(r[0].0.as_real(), Some(&AlgNum::Rational("2".parse().unwrap())));
    /// ```
    #[must_use]
    pub fn as_real(&self) -> Option<&AlgNum> {
        match self {
            ComplexAlgNum::Real(a) => Some(a),
            ComplexAlgNum::NonReal { .. } => None,
        }
    }

    /// The minimal polynomial (integer, primitive, positive leading
    /// coefficient; `x - q` scaled for a rational `q`); `None` for a real
    /// number defined over transcendental constants ([`AlgNum::Const`]).
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// use zplane_sym::region::ComplexAlgNum;
    /// let p: Poly<Q> = "z^2 + 1".parse().unwrap();
    /// let r = ComplexAlgNum::roots(&p).unwrap();
    /// assert_eq!(r[0].0.minimal_poly(), Some(p));
    /// ```
    #[must_use]
    pub fn minimal_poly(&self) -> Option<Poly<Q>> {
        match self {
            ComplexAlgNum::Real(AlgNum::Rational(q)) => {
                Some(primitive_q(&Poly::linear_root(q.clone())))
            }
            ComplexAlgNum::Real(AlgNum::Root { poly, .. })
            | ComplexAlgNum::NonReal { poly, .. } => Some(poly.clone()),
            ComplexAlgNum::Real(AlgNum::Const(_)) => None,
        }
    }

    /// The complex conjugate.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::region::ComplexAlgNum;
    /// let r = ComplexAlgNum::roots(&"z^2 + 1".parse().unwrap()).unwrap();
    /// assert_eq!(r[0].0.conj(), r[1].0);
    /// ```
    #[must_use]
    pub fn conj(&self) -> Self {
        match self {
            ComplexAlgNum::Real(_) => self.clone(),
            ComplexAlgNum::NonReal { poly, re, im } => {
                ComplexAlgNum::NonReal { poly: poly.clone(), re: re.clone(), im: (-&im.1, -&im.0) }
            }
        }
    }

    /// The isolating box `(re, im)`: the value lies strictly inside (a real
    /// number's imaginary interval is `(0, 0)`; a rational's real one too is
    /// a point).
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::region::ComplexAlgNum;
    /// let r = ComplexAlgNum::roots(&"z - 2".parse().unwrap()).unwrap();
    /// let (two, zero): (zplane_poly::Q, zplane_poly::Q) = ("2".parse().unwrap(), "0".parse().unwrap());
    /// assert_eq!(r[0].0.bounds(), ((two.clone(), two), (zero.clone(), zero)));
    /// ```
    #[must_use]
    pub fn bounds(&self) -> ((Q, Q), (Q, Q)) {
        match self {
            ComplexAlgNum::Real(AlgNum::Rational(q)) => {
                ((q.clone(), q.clone()), (Q::zero(), Q::zero()))
            }
            ComplexAlgNum::Real(AlgNum::Root { lo, hi, .. }) => {
                ((lo.clone(), hi.clone()), (Q::zero(), Q::zero()))
            }
            ComplexAlgNum::Real(AlgNum::Const(c)) => {
                let (lo, hi) = c.interval();
                ((lo.clone(), hi.clone()), (Q::zero(), Q::zero()))
            }
            ComplexAlgNum::NonReal { re, im, .. } => (re.clone(), im.clone()),
        }
    }

    /// Shrinks the isolating region: a Newton step from the box's centre,
    /// kept when its certified disc lies inside the box (then it holds the
    /// same root), else a bisection for a real number. Each call at least
    /// halves the width once the box is small; returns whether it shrank.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::region::ComplexAlgNum;
    /// let mut z = ComplexAlgNum::roots(&"z^2 + 1".parse().unwrap()).unwrap()[0].0.clone();
    /// let width = |z: &ComplexAlgNum| { let (_, im) = z.bounds(); im.1 - im.0 };
    /// let before = width(&z);
    /// z.refine();
    /// assert!(width(&z) <= before);
    /// ```
    pub fn refine(&mut self) -> bool {
        match self {
            ComplexAlgNum::Real(a) => {
                if let AlgNum::Root { poly, lo, hi } = a {
                    if let Some(r) = crate::algnum::bisect(poly, lo, hi) {
                        *a = AlgNum::Rational(r);
                    }
                    return true;
                }
                false
            }
            ComplexAlgNum::NonReal { poly, re, im } => {
                let width = (&re.1 - &re.0).max(&im.1 - &im.0);
                let bits =
                    (width.denom().bits() as i64 - width.numer().bits() as i64).max(0) as usize;
                let centre = ((&re.0 + &re.1) / two(), (&im.0 + &im.1) / two());
                let coeffs = int_coeffs(poly);
                let Some((_, z)) = newton_disc(&coeffs, &centre, 2 * bits + 64) else {
                    return false;
                };
                let Some((r, _)) = newton_disc(&coeffs, &z, 2 * bits + 64) else { return false };
                let nre = (&z.0 - &r, &z.0 + &r);
                let nim = (&z.1 - &r, &z.1 + &r);
                let inside = nre.0 > re.0 && nre.1 < re.1 && nim.0 > im.0 && nim.1 < im.1;
                let smaller = &r * two() < width;
                if inside && smaller {
                    *re = nre;
                    *im = nim;
                    true
                } else {
                    false
                }
            }
        }
    }

    /// Refines until the box is narrower than `2^-bits` times the number's
    /// modulus bound (or 1); returns the refined number.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::region::ComplexAlgNum;
    /// let r = ComplexAlgNum::roots(&"z^2 + 1".parse().unwrap()).unwrap();
    /// let z = r[0].0.refined(40).to_c64();
    /// assert!(z.re.abs() < 1e-9 && (z.im.abs() - 1.0).abs() < 1e-9);
    /// ```
    #[must_use]
    pub fn refined(&self, bits: u32) -> Self {
        let mut x = self.clone();
        for _ in 0..(4 * bits as usize + 64) {
            let ((a, b), (c, d)) = x.bounds();
            let scale = [&a, &b, &c, &d]
                .iter()
                .map(|v| v.abs())
                .max()
                .unwrap_or_else(Q::zero)
                .max(Q::one());
            let w = (&b - &a).max(&d - &c);
            if w * Q::from_integer(BigInt::one() << bits as usize) <= scale {
                break;
            }
            if !x.refine() {
                break;
            }
        }
        x
    }

    /// The value as `f64` parts: each part is the double nearest to the exact
    /// part (the box is refined until both ends of each interval round
    /// alike), except a real part that is exactly 0 gives 0, and a part
    /// lying within `2^-200` of a rounding boundary gives the nearer double
    /// to the box's centre.
    ///
    /// # Examples
    /// ```
    /// use zplane_sym::region::ComplexAlgNum;
    /// let r = ComplexAlgNum::roots(&"z^2 + 1".parse().unwrap()).unwrap();
    /// let z = r[0].0.to_c64();
    /// assert!(z.re.abs() < 1e-12 && (z.im.abs() - 1.0).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn to_c64(&self) -> Complex64 {
        if let ComplexAlgNum::Real(a) = self {
            return Complex64::new(a.to_f64(), 0.0);
        }
        let mut x = self.clone();
        let zero_re = self.real_part_is_zero();
        for _ in 0..400 {
            let ((a, b), (c, d)) = x.bounds();
            let re_ok = zero_re || q_to_f64(&a).to_bits() == q_to_f64(&b).to_bits();
            if re_ok && q_to_f64(&c).to_bits() == q_to_f64(&d).to_bits() {
                let re = if zero_re { 0.0 } else { q_to_f64(&a) };
                return Complex64::new(re, q_to_f64(&c));
            }
            if !x.refine() {
                break;
            }
        }
        let ((a, b), (c, d)) = x.bounds();
        let re = if zero_re { 0.0 } else { q_to_f64(&((a + b) / two())) };
        Complex64::new(re, q_to_f64(&((c + d) / two())))
    }

    /// Whether a non-real root is purely imaginary: `f(jy) = A(y) + j B(y)`
    /// and `gcd(A, B)` has a root in the box's imaginary interval (exact).
    fn real_part_is_zero(&self) -> bool {
        let ComplexAlgNum::NonReal { poly, re, im } = self else { return false };
        if re.0.is_positive() || re.1.is_negative() {
            return false;
        }
        let mut a = Vec::new();
        let mut b = Vec::new();
        for (k, c) in poly.coeffs().iter().enumerate() {
            // j^k: 1, j, -1, -j.
            let (ra, rb) = match k % 4 {
                0 => (c.clone(), Q::zero()),
                1 => (Q::zero(), c.clone()),
                2 => (-c, Q::zero()),
                _ => (Q::zero(), -c),
            };
            a.push(ra);
            b.push(rb);
        }
        let g = Poly::from_ascending(a).gcd(&Poly::from_ascending(b));
        if g.degree().unwrap_or(0) == 0 {
            return false;
        }
        AlgNum::real_roots(&g)
            .iter()
            .any(|y| y.cmp_rational(&im.0).is_gt() && y.cmp_rational(&im.1).is_lt())
    }

    /// The number as a node of the presentation tree, the one spelling of
    /// its text, LaTeX and MathML: a real number as [`AlgNum::to_expr`]; a
    /// root of a quadratic in closed form `a ± (k sqrt(d)/m)j`, the tree of
    /// [`quadratic_surd_expr`] as the roots' exact forms are built
    /// (`0.2 + 0.4j`, `0.5 - (sqrt(3)/2)j`, `(sqrt(2))j`); another root as
    /// `root of x^3 - 2 in [-0.629961, -0.62996] × [1.09112, 1.09113]j ≈
    /// -0.629961 + 1.09112j`: its minimal polynomial, its isolating box
    /// (refined to 24 bits, each end rounded outward to six significant
    /// digits, so the printed box still contains the root) and its value to
    /// six significant digits (the spaced complex node).
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::expr::{ComplexStyle, Expr, NumFormat, Number};
    /// use zplane_poly::{Poly, Q};
    /// use zplane_sym::region::ComplexAlgNum;
    /// let f = NumFormat::default();
    /// // z^2 - z + 1: 1/2 ± (sqrt(3)/2)j, by the quadratic formula.
    /// let r = ComplexAlgNum::roots(&"z^2 - z + 1".parse::<Poly<Q>>().unwrap()).unwrap();
    /// assert_eq!(r[0].0.to_expr().text(&f), "0.5 + (sqrt(3)/2)j");
    /// assert_eq!(r[0].0.to_expr().latex(&f), "0.5 + \\frac{\\sqrt{3}}{2} j");
    /// // z^3 - 2: 2^(1/3) e^(2πj/3) = -0.62996052... + 1.09112363...j (mpmath).
    /// let c = ComplexAlgNum::roots(&"z^3 - 2".parse::<Poly<Q>>().unwrap()).unwrap();
    /// let t = c[1].0.to_expr().text(&f);
    /// assert!(t.starts_with("root of x^3 - 2 in [-0.629961, "), "{t}");
    /// assert!(t.ends_with("]j ≈ -0.629961 + 1.09112j"), "{t}");
    /// ```
    #[must_use]
    pub fn to_expr(&self) -> Expr {
        let poly = match self {
            ComplexAlgNum::Real(a) => return a.to_expr(),
            ComplexAlgNum::NonReal { poly, .. } => poly,
        };
        if let Some(e) = self.quadratic_expr() {
            return e;
        }
        let x = self.refined(24);
        let v = x.to_c64();
        let approx = |t: f64| match approx_expr(t) {
            Expr::Number(Number::Real(r)) => r,
            _ => t,
        };
        root_of_expr(
            &poly.clone().with_var(Var::X).to_expr(),
            x.box_text(),
            Expr::complex_with(approx(v.re), approx(v.im), ComplexStyle::Spaced),
        )
    }

    /// The closed form `a ± (k sqrt(d)/m)j` of a root of a quadratic, the
    /// tree of [`quadratic_surd_expr`] (as the roots' exact forms are built).
    fn quadratic_expr(&self) -> Option<Expr> {
        let ComplexAlgNum::NonReal { poly, im, .. } = self else { return None };
        if poly.degree() != Some(2) {
            return None;
        }
        let (c, b, a) = (poly.coeff(0), poly.coeff(1), poly.coeff(2));
        let re = -&b / (two() * &a);
        // im^2 = c/a - re^2 = (4ac - b^2)/(4a^2).
        let n = (Q::from_integer(4.into()) * &a * &c - &b * &b).to_integer();
        let den = (two() * &a).to_integer();
        let (k, d) = crate::algnum::split_square(&n);
        let coef = Q::new(k, den.abs());
        Some(quadratic_surd_expr(&re, &coef, &d, true, im.1.is_negative()))
    }

    /// The box's ends rounded outward to six significant digits, as text
    /// (`[-0.629961, -0.62996] × [1.09112, 1.09113]j`) and LaTeX.
    fn box_text(&self) -> (String, String) {
        let ((a, b), (c, d)) = self.bounds();
        let (a, b, c, d) =
            (outward(&a, false), outward(&b, true), outward(&c, false), outward(&d, true));
        (format!("[{a}, {b}] × [{c}, {d}]j"), format!("[{a}, {b}] \\times [{c}, {d}] j"))
    }
}

/// `x` rounded to six significant decimal digits, down or up, exactly (so
/// an interval printed this way still contains the value). Not the one
/// number formatter ([`zplane_poly::expr::format_real`]): that rounds an
/// `f64` to nearest, which may round an end inward (and the `f64` of `x`
/// itself may lie on the wrong side of it); the direction is the point of
/// an isolating box, so the digits are cut from the exact rational here.
fn outward(x: &Q, up: bool) -> String {
    if x.is_zero() {
        return "0".into();
    }
    let v = q_to_f64(x);
    let e10 = if v == 0.0 || !v.is_finite() { 0 } else { v.abs().log10().floor() as i64 - 5 };
    let ten = BigInt::from(10);
    let grid = if e10 >= 0 {
        Q::from_integer(num_traits::pow(ten.clone(), e10 as usize))
    } else {
        Q::new(BigInt::one(), num_traits::pow(ten.clone(), (-e10) as usize))
    };
    let t = x / &grid;
    let k = if up { t.ceil() } else { t.floor() }.to_integer();
    let neg = k.is_negative();
    let mut digits = k.abs().to_string();
    if e10 >= 0 {
        digits.push_str(&"0".repeat(e10 as usize));
    } else {
        let frac = (-e10) as usize;
        if digits.len() <= frac {
            digits = format!("{}{digits}", "0".repeat(frac + 1 - digits.len()));
        }
        let point = digits.len() - frac;
        digits.insert(point, '.');
        let trimmed = digits.trim_end_matches('0').trim_end_matches('.');
        digits = trimmed.to_string();
    }
    if neg { format!("-{digits}") } else { digits }
}

impl PartialEq for ComplexAlgNum {
    /// Equality of values, whatever regions isolate them.
    fn eq(&self, other: &Self) -> bool {
        match (self, other) {
            (ComplexAlgNum::Real(a), ComplexAlgNum::Real(b)) => a == b,
            (ComplexAlgNum::NonReal { poly: p1, .. }, ComplexAlgNum::NonReal { poly: p2, .. }) => {
                if p1 != p2 {
                    return false;
                }
                let (mut x, mut y) = (self.clone(), other.clone());
                for _ in 0..400 {
                    let ((a1, b1), (c1, d1)) = x.bounds();
                    let ((a2, b2), (c2, d2)) = y.bounds();
                    if b1 <= a2 || b2 <= a1 || d1 <= c2 || d2 <= c1 {
                        return false;
                    }
                    let inside = |a: &Q, b: &Q, c: &Q, d: &Q, a2: &Q, b2: &Q, c2: &Q, d2: &Q| {
                        a >= a2 && b <= b2 && c >= c2 && d <= d2
                    };
                    if inside(&a1, &b1, &c1, &d1, &a2, &b2, &c2, &d2)
                        || inside(&a2, &b2, &c2, &d2, &a1, &b1, &c1, &d1)
                    {
                        return true;
                    }
                    let (sx, sy) = (x.refine(), y.refine());
                    if !sx && !sy {
                        break;
                    }
                }
                // Not reached for isolating boxes: refinement separates
                // distinct roots and nests equal ones.
                false
            }
            _ => false,
        }
    }
}

impl Eq for ComplexAlgNum {}

impl std::hash::Hash for ComplexAlgNum {
    /// Hashes the minimal polynomial and whether the number is real, never
    /// the isolating region, so equal numbers hash alike.
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        match self {
            ComplexAlgNum::Real(a) => {
                0u8.hash(state);
                a.hash(state);
            }
            ComplexAlgNum::NonReal { poly, .. } => {
                1u8.hash(state);
                poly.coeffs().hash(state);
            }
        }
    }
}

impl fmt::Display for ComplexAlgNum {
    /// The text of [`ComplexAlgNum::to_expr`]: real numbers as [`AlgNum`]
    /// prints them; roots of quadratics in closed form (`0.2 + 0.4j`, `0.5 -
    /// (sqrt(3)/2)j`, `(2 sqrt(2))j`); others as `root of x^3 - 2 in
    /// [-0.629961, -0.62996] × [1.09112, 1.09113]j ≈ -0.629961 + 1.09112j`
    /// (the box rounded outward); [`Expr::text_spaced`], as [`AlgNum`]'s.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.to_expr().text_spaced(&NumFormat::default()))
    }
}

impl fmt::Debug for ComplexAlgNum {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "ComplexAlgNum({self})")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(s: &str) -> Poly<Q> {
        s.parse().unwrap()
    }

    #[test]
    fn cube_roots_of_two() {
        // 2^(1/3) e^(±2πj/3) = -0.6299605249474366 ± 1.0911236359717214j (mpmath).
        let r = ComplexAlgNum::roots(&p("z^3 - 2")).unwrap();
        let z = r[1].0.to_c64();
        assert_eq!(z.re.to_bits(), (-0.629_960_524_947_436_6f64).to_bits());
        assert_eq!(z.im.to_bits(), 1.091_123_635_971_721_4f64.to_bits());
        assert!(r[1].0.to_string().starts_with("root of x^3 - 2 in [-0.62996"), "{}", r[1].0);
        // Six significant digits: -0.629961 + 1.09112j; the box rounded
        // outward still holds -0.62996052... and 1.09112363...
        let t = r[1].0.to_string();
        assert!(t.ends_with("] × [1.09112, 1.09113]j ≈ -0.629961 + 1.09112j"), "{t}");
        assert!(r[2].0.to_string().ends_with("≈ -0.629961 - 1.09112j"));
        let latex = r[1].0.to_expr().latex(&NumFormat::default());
        assert!(
            latex.ends_with("\\times [1.09112, 1.09113] j \\approx -0.629961 + 1.09112j"),
            "{latex}"
        );
        // Refinement to 200 bits keeps the root: still equal to itself and
        // unequal to its conjugate.
        let fine = r[1].0.refined(200);
        let ((a, b), _) = fine.bounds();
        assert!((&b - &a) < Q::new(BigInt::one(), BigInt::one() << 190usize));
        assert_eq!(fine, r[1].0);
        assert!(fine != r[2].0);
    }

    #[test]
    fn equal_numbers_from_different_factorizations() {
        // The roots of z^2 + z + 1 are roots of z^3 - 1 and of z^6 - 1.
        let a = ComplexAlgNum::roots(&p("z^3 - 1")).unwrap();
        let b = ComplexAlgNum::roots(&p("(z^2 + z + 1)(z^4 + 3)")).unwrap();
        let w = &a[1].0;
        assert_eq!(w.to_string(), "-0.5 + (sqrt(3)/2)j");
        assert!(b.iter().any(|(x, _)| x == w));
        assert_eq!(b.iter().filter(|(x, _)| x == w).count(), 1);
    }

    #[test]
    fn purely_imaginary_roots_have_real_part_zero() {
        // z^4 + 3 is irreducible (not even here); (z^2 + 2)(z^3 - 5) too: the
        // imaginary pair ±j sqrt(2) has real part exactly 0.
        let r = ComplexAlgNum::roots(&p("z^6 + 2z^4 - 5z^3 - 10z")).unwrap();
        let imag: Vec<&ComplexAlgNum> =
            r.iter().map(|x| &x.0).filter(|x| x.to_c64().re == 0.0 && !x.is_real()).collect();
        assert_eq!(imag.len(), 2);
        assert_eq!(imag[0].to_string(), "(sqrt(2))j");
        // An irreducible quartic with imaginary roots: z^4 + 5z^2 + 5 (roots
        // ±j sqrt((5 ± sqrt(5))/2)); all four have real part exactly 0.
        let r = ComplexAlgNum::roots(&p("z^4 + 5z^2 + 5")).unwrap();
        for (x, _) in &r {
            assert_eq!(x.to_c64().re.to_bits(), 0f64.to_bits(), "{x}");
        }
        // sqrt((5 + sqrt(5))/2) = 1.902113032590307 (mpmath).
        assert_eq!(r[0].0.to_c64().im.to_bits(), 1.902_113_032_590_307f64.to_bits());
    }

    #[test]
    fn clustered_roots_are_separated() {
        // (z - 1)^2 + 1e-20 = z^2 - 2z + (1 + 1e-20): roots 1 ± 1e-10 j; and a
        // cubic with two roots 1e-8 apart: (z^2 - 2z + 1 + 1e-16)(z - 3) + 1e-30.
        let r = ComplexAlgNum::roots(&p("z^2 - 2z + 1.00000000000000000001")).unwrap();
        assert_eq!(r[0].0.to_string(), "1 + 0.0000000001j");
        let q = p("(z^2 - 2z + 1.0000000000000001)(z - 3) + 1e-30");
        let r = ComplexAlgNum::roots(&q).unwrap();
        assert_eq!(r.len(), 3);
        let ups: Vec<Complex64> = r.iter().map(|x| x.0.to_c64()).collect();
        assert!(r[0].0.is_real() && (ups[0].re - 3.0).abs() < 1e-15);
        assert!(r[1].0 != r[2].0 && r[1].0 == r[2].0.conj());
    }

    #[test]
    fn rationals_and_multiplicities() {
        let r = ComplexAlgNum::roots(&p("(z - 0.5)^2 (z^2 + 1)")).unwrap();
        let s: Vec<String> = r.iter().map(|(x, m)| format!("{x} ×{m}")).collect();
        // The roots ±j of z^2 + 1 as the roots' exact forms write them, and
        // 1/2 as the finite decimal 0.5.
        assert_eq!(s, ["0.5 ×2", "j ×1", "-j ×1"]);
    }
}
