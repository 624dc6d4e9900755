//! Roots of exact rational polynomials: rational roots exactly, the other
//! irreducible factors numerically with correctly rounded real roots.

use std::fmt;

use num_complex::Complex64;

use super::display::display_roots;
use super::scale::solve_scaled;
use super::{C64, Root, RootOptions, sort_roots};
use crate::coeff::{Q, Tol};
use crate::error::PolyError;
use crate::poly::Poly;

/// An irreducible factor over [`Q`] of degree at least 2 (so without rational
/// roots), its multiplicity in the polynomial, and its numeric roots.
///
/// ```
/// use zplane_poly::{Poly, Q};
/// // (z - 1/2)^2 (z^2 - 2)^3: one rational root, one irreducible factor of
/// // multiplicity 3 with the roots ±sqrt(2).
/// let p: Poly<Q> = "(z - 1/2)^2 (z^2 - 2)^3".parse().unwrap();
/// let e = p.exact_roots();
/// assert_eq!(e.rational, vec![(Q::new(1.into(), 2.into()), 2)]);
/// let f = &e.factors[0];
/// assert_eq!((f.poly.to_string(), f.multiplicity), ("z^2 - 2".to_string(), 3));
/// assert!((f.roots[0].re - 2f64.sqrt()).abs() < 1e-15 && (f.roots[1].re + 2f64.sqrt()).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ExactFactor {
    /// The monic irreducible factor, exact.
    pub poly: Poly<Q>,
    /// Its multiplicity in the polynomial.
    pub multiplicity: usize,
    /// Its roots (all simple), numeric, sorted as [`Poly::roots`] sorts.
    pub roots: Vec<Complex64>,
}

/// The roots of an exact polynomial: the rational ones exactly, the others as
/// exact square-free factors with numeric roots.
///
/// # Examples
/// ```
/// use zplane_poly::{Poly, Q};
/// let d: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
/// let e = d.exact_roots();
/// assert_eq!(e.rational, vec![(Q::from_integer(2.into()), 1)]);
/// assert_eq!(e.factors[0].poly.to_string(), "z^2 - 0.4z + 0.2");
/// assert_eq!(e.to_string(), "2; 0.2 ± 0.4j (roots of z^2 - 0.4z + 0.2)");
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ExactRoots {
    /// Rational roots, ascending, with multiplicity.
    pub rational: Vec<(Q, usize)>,
    /// The irreducible factors of degree 2 and more, from [`Poly::factor`].
    pub factors: Vec<ExactFactor>,
}

impl ExactRoots {
    /// All roots as numeric [`Root`]s with their exact multiplicities, sorted
    /// as [`Poly::roots`] sorts.
    ///
    /// ```
    /// use zplane_poly::{Complex64, Poly, Q};
    /// // Example 4.3.11: 2 exactly, then 0.2 ± 0.4j, decreasing real then imaginary part.
    /// let d: Poly<Q> = "z^3 - 2.4z^2 + z - 0.4".parse().unwrap();
    /// let r = d.exact_roots().to_roots();
    /// assert_eq!(r[0].value, Complex64::new(2.0, 0.0));
    /// assert!((r[1].value - Complex64::new(0.2, 0.4)).norm() < 1e-15);
    /// assert!((r[2].value - Complex64::new(0.2, -0.4)).norm() < 1e-15);
    /// assert!(r.iter().all(|x| x.multiplicity == 1));
    /// ```
    #[must_use]
    pub fn to_roots(&self) -> Vec<Root> {
        let mut out: Vec<Root> = self
            .rational
            .iter()
            .map(|(q, m)| Root {
                value: C64::new(crate::coeff::q_to_f64(q), 0.0),
                multiplicity: *m,
            })
            .collect();
        for f in &self.factors {
            out.extend(f.roots.iter().map(|&value| Root { value, multiplicity: f.multiplicity }));
        }
        sort_roots(&mut out);
        out
    }
}

impl fmt::Display for ExactRoots {
    /// Rational roots exactly, then each remaining factor's roots with the factor:
    /// `2; 0.2 ± 0.4j (roots of z^2 - 0.4z + 0.2)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut first = true;
        for (q, m) in &self.rational {
            if !first {
                f.write_str(", ")?;
            }
            first = false;
            f.write_str(&crate::coeff::q_to_string(q))?;
            if *m > 1 {
                write!(f, " (×{m})")?;
            }
        }
        for fac in &self.factors {
            if !first {
                f.write_str("; ")?;
            }
            first = false;
            let rs: Vec<Root> = fac
                .roots
                .iter()
                .map(|&value| Root { value, multiplicity: fac.multiplicity })
                .collect();
            write!(f, "{} (roots of {}", display_roots(&rs), fac.poly)?;
            if fac.multiplicity > 1 {
                write!(f, ", each ×{}", fac.multiplicity)?;
            }
            f.write_str(")")?;
        }
        if first {
            f.write_str("no roots")?;
        }
        Ok(())
    }
}

/// Coefficients of an exact polynomial as mantissa and binary exponent,
/// `a_k = c_k 2^(e_k)` with `c_k` the correctly rounded `a_k 2^(-e_k)` and
/// `1/4 < |c_k| < 4`: no overflow or underflow for any rational (`1e±400`),
/// and the roots are those of the rounded coefficients, each to a relative
/// `ε/2`.
pub(super) fn q_coeffs_scaled(p: &Poly<Q>) -> Vec<(C64, i64)> {
    p.coeffs()
        .iter()
        .map(|a| {
            if num_traits::Zero::is_zero(a) {
                return (C64::new(0.0, 0.0), 0);
            }
            let e = a.numer().bits() as i64 - a.denom().bits() as i64;
            let one = num_bigint::BigInt::from(1);
            let scaled = if e >= 0 {
                a / Q::from_integer(one << (e as usize))
            } else {
                a * Q::from_integer(one << ((-e) as usize))
            };
            (C64::new(crate::coeff::q_to_f64(&scaled), 0.0), e)
        })
        .collect()
}

/// The roots of an irreducible polynomial over `Q` of degree at least 2
/// (simple, none rational), sorted as [`Poly::roots`] sorts:
/// * a quadratic from its exact discriminant (a real part `-b/2` exactly,
///   no cancellation between the two real roots);
/// * an even polynomial `h(x^2)` through the roots `y` of `h`: `±sqrt(y)`, so
///   the roots of `x^4 + 3` are exactly symmetric and a negative real `y`
///   gives a purely imaginary pair (real part exactly 0);
/// * otherwise numerically from the factor itself (scaled by a power of two),
///   each root simple and well separated from the others of the factor.
pub(super) fn irreducible_roots(f: &Poly<Q>, opts: &RootOptions) -> Result<Vec<C64>, PolyError> {
    use crate::coeff::q_to_f64;
    let n = f.degree().unwrap_or(0);
    let mut out = if n == 2 {
        let (c, b, a) = (f.coeff(0), f.coeff(1), f.coeff(2));
        let half_b = b / (&a * Q::from_integer(2.into()));
        let disc = &half_b * &half_b - &c / &a;
        // `+ 0.0` turns the -0 of b = 0 into +0.
        let re = -q_to_f64(&half_b) + 0.0;
        if disc < Q::from_integer(0.into()) {
            let im = q_sqrt_f64(&-disc);
            vec![C64::new(re, im), C64::new(re, -im)]
        } else {
            // The root of larger modulus first, the other as (c/a) / it.
            let r = q_sqrt_f64(&disc);
            if num_traits::Zero::is_zero(&half_b) {
                // ±sqrt(-c/a): both correctly rounded, exactly opposite.
                return Ok(vec![C64::new(r, 0.0), C64::new(-r, 0.0)]);
            }
            let big = if re >= 0.0 { re + r } else { re - r };
            let other = q_to_f64(&(c / a)) / big;
            vec![C64::new(big, 0.0), C64::new(other, 0.0)]
        }
    } else if n % 2 == 0 && f.coeffs().iter().skip(1).step_by(2).all(num_traits::Zero::is_zero) {
        let h = Poly::from_ascending(f.coeffs().iter().step_by(2).cloned().collect::<Vec<_>>());
        let mut v = Vec::with_capacity(n);
        let mut ys = irreducible_roots(&h, opts)?;
        if n == 4 && ys.iter().all(|y| y.im == 0.0) {
            // Two real y = z^2 whose product c/a is exact: the smaller is
            // taken as (c/a)/y_big under the root, sqrt|c/a| / sqrt|y_big|,
            // which stays in range where y itself would underflow
            // (z^4 + 1e300 z^2 + 1e-300: y = -1e-600, z = ±1e-300 j).
            let (c, a) = (h.coeff(0), h.coeff(2));
            let prod = &c / &a;
            let big = if ys[0].re.abs() >= ys[1].re.abs() { ys[0].re } else { ys[1].re };
            let m = q_sqrt_f64(&num_traits::Signed::abs(&prod)) / big.abs().sqrt();
            let negative = (prod < Q::from_integer(0.into())) != (big < 0.0);
            let half = |y: f64, mag: f64| {
                if y < 0.0 { C64::new(0.0, mag) } else { C64::new(mag, 0.0) }
            };
            for r in [half(big, big.abs().sqrt()), half(if negative { -1.0 } else { 1.0 }, m)] {
                v.push(r);
                v.push(-r);
            }
            ys.clear();
        }
        for y in ys {
            let r = if y.im == 0.0 {
                if y.re < 0.0 { C64::new(0.0, (-y.re).sqrt()) } else { C64::new(y.re.sqrt(), 0.0) }
            } else {
                y.sqrt()
            };
            v.push(r);
            v.push(-r);
        }
        v
    } else {
        solve_scaled(&q_coeffs_scaled(f), true, opts)?.into_iter().map(|r| r.value).collect()
    };
    if out.iter().any(|z| !z.re.is_finite() || !z.im.is_finite()) {
        return Err(PolyError::RootOutOfRange);
    }
    if n > 2 && n <= ROUND_MAX_DEGREE {
        let fi = crate::realroots::primitive_int(f);
        for z in &mut out {
            if z.im == 0.0 && z.re != 0.0 {
                z.re = round_real_root(&fi, z.re);
            }
        }
    }
    let mut roots: Vec<Root> = out.drain(..).map(|value| Root { value, multiplicity: 1 }).collect();
    sort_roots(&mut roots);
    Ok(roots.into_iter().map(|r| r.value).collect())
}

/// Up to this degree the real roots of an irreducible factor are rounded
/// correctly by exact sign evaluations (their cost grows with the degree).
pub(super) const ROUND_MAX_DEGREE: usize = 100;

/// The `f64` nearest to the real root of the square-free integer polynomial
/// `f` that lies within 1024 ulps of `x` (an approximation from the numeric
/// solver): the root is bracketed between two doubles by exact signs of `f`,
/// narrowed to adjacent doubles, and the sign at their exact midpoint picks
/// the nearer. `x` unchanged if no sign change is found that close (a root
/// the solver had less accurately: not seen for simple roots).
pub(super) fn round_real_root(f: &[num_bigint::BigInt], x: f64) -> f64 {
    use crate::coeff::f64_to_q;
    use crate::realroots::sign_at;
    use std::cmp::Ordering;
    // Doubles in order as integers (+0 and -0 both 0).
    let key =
        |v: f64| -> i64 { if v >= 0.0 { v.to_bits() as i64 } else { -((-v).to_bits() as i64) } };
    let val = |k: i64| -> f64 {
        if k >= 0 { f64::from_bits(k as u64) } else { -f64::from_bits((-k) as u64) }
    };
    let sign = |k: i64| -> Option<Ordering> { f64_to_q(val(k)).map(|q| sign_at(f, &q)) };
    let k0 = key(x);
    let (mut lo, mut hi) = (k0, k0);
    let mut found = false;
    for step in (0..=10).map(|e| 1i64 << e) {
        lo = k0 - step;
        hi = k0 + step;
        let (Some(sl), Some(sh)) = (sign(lo), sign(hi)) else { return x };
        if sl == Ordering::Equal {
            return val(lo);
        }
        if sh == Ordering::Equal {
            return val(hi);
        }
        if sl != sh {
            found = true;
            break;
        }
    }
    if !found {
        return x;
    }
    let slo = sign(lo).unwrap_or(Ordering::Equal);
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        match sign(mid) {
            Some(Ordering::Equal) => return val(mid),
            Some(s) if s == slo => lo = mid,
            Some(_) => hi = mid,
            None => return x,
        }
    }
    let (a, b) = (val(lo), val(hi));
    let (Some(qa), Some(qb)) = (f64_to_q(a), f64_to_q(b)) else { return x };
    let mid = (qa + qb) / Q::from_integer(2.into());
    // The root is below the midpoint when the sign there differs from lo's.
    if sign_at(f, &mid) == slo { b } else { a }
}

/// `sqrt(q)` for `q >= 0`, correctly rounded, also where `q` itself is out
/// of the range of `f64`: the integer square root of `q 4^s` with 66
/// significant bits and a sticky bit for an inexact remainder, then one
/// rounding.
pub(super) fn q_sqrt_f64(q: &Q) -> f64 {
    use crate::coeff::q_to_f64;
    use num_bigint::BigInt;
    use num_traits::Zero;
    if q.is_zero() {
        return 0.0;
    }
    // Choose s with q 4^s near 2^132, so that its root has about 66 bits.
    let e = q.numer().bits() as i64 - q.denom().bits() as i64;
    let s = (132 - e).div_euclid(2) + 1;
    let (num, den) = if s >= 0 {
        (q.numer() << (2 * s as usize), q.denom().clone())
    } else {
        (q.numer().clone(), q.denom() << (2 * (-s) as usize))
    };
    let (x, rem) = num_integer::Integer::div_rem(&num, &den);
    let mut r = x.sqrt();
    let exact = rem.is_zero() && &r * &r == x;
    // r has no less than 66 bits; its last bit marks an inexact root.
    r <<= 1;
    if !exact {
        r += 1;
    }
    let two_s1 = BigInt::from(1) << (s + 1).unsigned_abs() as usize;
    let v = if s + 1 >= 0 { Q::new(r, two_s1) } else { Q::from_integer(r * two_s1) };
    q_to_f64(&v)
}

impl Poly<Q> {
    /// The rational roots, exactly, ascending, with multiplicity.
    ///
    /// # Examples
    /// Example 4.5.1 of the textbook: `1 - 3/4 z^-1 + 1/8 z^-2 = 0`.
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "1 - 3/4 z^-1 + 1/8 z^-2".parse().unwrap();
    /// let r: Vec<String> = p.rational_roots().iter().map(|(q, _)| q.to_string()).collect();
    /// assert_eq!(r, ["1/4", "1/2"]);
    /// ```
    #[must_use]
    pub fn rational_roots(&self) -> Vec<(Q, usize)> {
        self.exact_roots_inner(false).map(|e| e.rational).unwrap_or_default()
    }

    /// Rational roots exactly, and the irreducible factors of degree 2 and
    /// more (exact, from [`Poly::factor`]) with their roots: quadratics from
    /// the exact discriminant, even factors `h(z^2)` through `h`, others
    /// numerically from the factor itself; multiplicities are exact. If the numeric solver fails on a factor (it has not been seen
    /// to), that factor's `roots` is empty; [`Poly::roots`] reports the error.
    ///
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// // (z - 1)^2 (z^2 + z + 1): the root 1 twice, and -1/2 ± (sqrt(3)/2) j.
    /// let p: Poly<Q> = "(z - 1)^2 (z^2 + z + 1)".parse().unwrap();
    /// let e = p.exact_roots();
    /// assert_eq!(e.rational, vec![(Q::from_integer(1.into()), 2)]);
    /// let f = &e.factors[0];
    /// assert_eq!(f.poly.to_string(), "z^2 + z + 1");
    /// assert!((f.roots[0].re + 0.5).abs() < 1e-15 && (f.roots[0].im - 3f64.sqrt() / 2.0).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn exact_roots(&self) -> ExactRoots {
        self.exact_roots_inner(true).unwrap_or_default()
    }

    /// Rational roots and the remaining factors, without their numeric roots.
    pub(crate) fn exact_roots_no_numeric(&self) -> ExactRoots {
        self.exact_roots_inner(false).unwrap_or_default()
    }

    /// [`Poly::exact_roots`], with the numeric solver's failure as an error
    /// instead of an empty root list for that factor.
    ///
    /// # Errors
    /// [`PolyError::NoConvergence`] if the numeric solver fails on a factor
    /// of degree 3 or more (not seen).
    ///
    /// # Examples
    /// ```
    /// use zplane_poly::{Poly, Q};
    /// let p: Poly<Q> = "z^4 - 2z^2 - 15".parse().unwrap();
    /// let e = p.try_exact_roots().unwrap();
    /// assert_eq!(e.factors.len(), 2);
    /// // The roots of z^2 + 3 are exactly imaginary.
    /// assert!(e.factors[1].roots.iter().all(|r| r.re == 0.0));
    /// ```
    pub fn try_exact_roots(&self) -> Result<ExactRoots, PolyError> {
        self.exact_roots_inner(true)
    }

    fn exact_roots_inner(&self, numeric: bool) -> Result<ExactRoots, PolyError> {
        let p = self.in_z();
        let mut out = ExactRoots::default();
        if p.degree().unwrap_or(0) == 0 {
            return Ok(out);
        }
        let opts = RootOptions { cluster: Tol::exact(), ..Default::default() };
        for (f, m) in p.factor().factors {
            if f.degree() == Some(1) {
                out.rational.push((-f.coeff(0) / f.coeff(1), m));
                continue;
            }
            let roots = if numeric { irreducible_roots(&f, &opts)? } else { Vec::new() };
            out.factors.push(ExactFactor { poly: f.monic(), multiplicity: m, roots });
        }
        out.rational.sort_by(|a, b| a.0.cmp(&b.0));
        Ok(out)
    }
}
