//! Exact points of the root locus as complex algebraic numbers.
//!
//! A unit-circle crossing of the locus of exact input is found through the
//! w-plane at a real algebraic `v` (a root of the eliminant `E(v)`), the
//! point being `z = (1 + jv)/(1 - jv)`. Its real part
//! `x = (1 - v^2)/(1 + v^2)` is an element of `Q(v)`, computed exactly with
//! its own minimal polynomial `μ` ([`AlgNum::map_rational`]); since `|z| = 1`,
//! `z + 1/z = 2x`, so `z` is a root of the rational polynomial
//! `R(z) = (2z)^e μ((z^2 + 1)/(2z))`, `e = deg μ`, whose roots are the two
//! points `x ± j sqrt(1 - x^2)` over each conjugate `x` of the real part. The
//! point is named as the root of `R` ([`ComplexAlgNum::roots`]: factored over
//! Q, certified boxes) whose correctly rounded value equals the correctly
//! rounded `x + j y`, `y = 2v/(1 + v^2)` (also exact in `Q(v)`); when two
//! roots of `R` round alike (closer than an ulp) the point is not named.
//! The minimal polynomial of `z` is quadratic exactly when `x` is rational,
//! and then the point prints in closed form (`0.75 + (sqrt(7)/4)j`).

use num_complex::Complex64;
use num_traits::Zero;
use zplane_poly::{Poly, Q};
use zplane_sym::region::{AlgNum, ComplexAlgNum};

/// Above this degree of `R` (twice the degree of the real part) the point is
/// not named (certifying the boxes of its roots costs `O(n^3)` big-integer
/// work per refinement).
const MAX_POINT_DEGREE: usize = 64;

/// The unit-circle point `z = (1 + jv)/(1 - jv)` of the exact real `v` as a
/// complex algebraic number; `None` when its degree exceeds
/// [`MAX_POINT_DEGREE`] or two candidate roots cannot be told apart in
/// `f64` (never a wrong number).
pub(super) fn circle_point(v: &AlgNum) -> Option<ComplexAlgNum> {
    let one = Poly::<Q>::one();
    let v2 = Poly::from_descending([Q::from_integer(1.into()), Q::zero(), Q::zero()]);
    let denom = &v2 + &one;
    let x = v.map_rational(&(&one - &v2), &denom)?;
    let y =
        v.map_rational(&Poly::from_descending([Q::from_integer(2.into()), Q::zero()]), &denom)?;
    if y.as_rational().is_some_and(Zero::is_zero) {
        // z = ±1 (v = 0 gives 1; x is then ±1 exactly).
        return Some(ComplexAlgNum::Real(x));
    }
    let mu = match &x {
        AlgNum::Rational(q) => Poly::linear_root(q.clone()),
        AlgNum::Root { poly, .. } => poly.clone(),
        AlgNum::Const(_) => return None,
    };
    let e = mu.degree()?;
    if 2 * e > MAX_POINT_DEGREE {
        return None;
    }
    let r = joukowski(&mu);
    let target = Complex64::new(x.to_f64(), y.to_f64());
    unique_root_at(&r, target, 0.0)
}

/// `(2z)^e μ((z^2 + 1)/(2z))` for `μ` of degree `e`: the polynomial whose
/// roots are the `z` with `(z + 1/z)/2` a root of `μ`.
fn joukowski(mu: &Poly<Q>) -> Poly<Q> {
    let e = mu.degree().unwrap_or(0);
    let two_z = Poly::from_descending([Q::from_integer(2.into()), Q::zero()]);
    let z2p1 =
        Poly::from_descending([Q::from_integer(1.into()), Q::zero(), Q::from_integer(1.into())]);
    let mut out = Poly::zero();
    for k in 0..=e {
        let c = mu.coeff(k);
        if c.is_zero() {
            continue;
        }
        let term = &z2p1.pow(k as u32) * &two_z.pow((e - k) as u32);
        out = &out + &term.scale(&c);
    }
    out
}

/// The root of the exact `p` within a relative `slack` of `z` (`0`: whose
/// correctly rounded value is `z`), when exactly one root is; `None` when
/// none or several are, or when `p` has degree above [`MAX_POINT_DEGREE`]
/// or its roots cannot be certified.
pub(super) fn unique_root_at(p: &Poly<Q>, z: Complex64, slack: f64) -> Option<ComplexAlgNum> {
    if p.degree().unwrap_or(0) > MAX_POINT_DEGREE {
        return None;
    }
    let roots = ComplexAlgNum::roots(p).ok()?;
    let tol = slack * z.norm().max(f64::MIN_POSITIVE);
    let mut hits = roots.into_iter().map(|(a, _)| a).filter(|a| {
        let w = a.to_c64();
        if slack == 0.0 { w == z } else { (w - z).norm() <= tol }
    });
    let first = hits.next()?;
    hits.next().is_none().then_some(first)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(s: &str) -> Poly<Q> {
        s.parse().unwrap()
    }

    #[test]
    fn circle_point_of_a_rational_v_is_a_quadratic_surd() {
        // v = 1/2: z = (1 + j/2)/(1 - j/2) = (3 + 4j)/5 (worked by hand:
        // multiply by the conjugate (1 + j/2), |1 - j/2|^2 = 5/4).
        let z = circle_point(&AlgNum::Rational(Q::new(1.into(), 2.into()))).unwrap();
        assert_eq!(z.to_string(), "0.6 + 0.8j");
        assert_eq!(z.minimal_poly().unwrap().coeffs(), p("5z^2 - 6z + 5").coeffs());
        // v = 1/sqrt(3) is irrational, but x = (1 - 1/3)/(1 + 1/3) = 1/2 is
        // rational: z = e^{jπ/3} = 1/2 + j sqrt(3)/2, a root of z^2 - z + 1.
        let v = AlgNum::real_roots(&p("3z^2 - 1")).remove(1);
        let z = circle_point(&v).unwrap();
        assert_eq!(z.to_string(), "0.5 + (sqrt(3)/2)j");
        // v = -1/sqrt(3): the conjugate point.
        let v = AlgNum::real_roots(&p("3z^2 - 1")).remove(0);
        assert_eq!(circle_point(&v).unwrap().to_string(), "0.5 - (sqrt(3)/2)j");
        // v = 0 is z = 1.
        let z = circle_point(&AlgNum::Rational(Q::zero())).unwrap();
        assert_eq!(z, ComplexAlgNum::Real(AlgNum::Rational(Q::from_integer(1.into()))));
    }

    #[test]
    fn circle_point_of_a_quadratic_v() {
        // v = sqrt(2): x = (1 - 2)/3 = -1/3, y = 2 sqrt(2)/3; z is a root of
        // z^2 + (2/3)z + 1 (worked by hand), -1/3 + (2 sqrt(2)/3)j.
        let v = AlgNum::real_roots(&p("z^2 - 2")).remove(1);
        let z = circle_point(&v).unwrap();
        assert_eq!(z.to_string(), "-1/3 + (2 sqrt(2)/3)j");
        // v = 1 + sqrt(2): x = (1 - v^2)/(1 + v^2) = -(2 + 2 sqrt 2)/(4 + 2 sqrt 2)
        // = -1/sqrt(2) (worked by hand: v^2 = 3 + 2 sqrt 2), y = 1/sqrt(2):
        // z = e^{3πj/4}, a root of z^4 + 1.
        let v = AlgNum::real_roots(&p("z^2 - 2z - 1")).remove(1);
        let z = circle_point(&v).unwrap();
        assert_eq!(z.minimal_poly().unwrap().coeffs(), p("z^4 + 1").coeffs());
        let w = z.to_c64();
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert_eq!((w.re, w.im), (-h, h));
    }
}
