//! The companion-matrix root finder ([`Poly::companion_roots`]) and the
//! roots with exactly decided multiplicities
//! ([`Poly::roots_exact_multiplicity`]). Reference roots come from
//! `benches/peers/companion_roots_mpmath.py` (50-digit mpmath, printed as a
//! double pair `hi + lo`) or from closed forms worked in the comments.

use num_complex::Complex64;
use zplane_poly::{Poly, PolyError, RootMethod};

/// The largest error of `got` against the references `(re_hi, re_lo, im_hi,
/// im_lo)`, relative to each root's modulus; each computed root is matched to
/// its nearest reference (the references are distinct).
fn worst_relative_error(got: &[Complex64], want: &[(f64, f64, f64, f64)]) -> f64 {
    assert_eq!(got.len(), want.len(), "{got:?}");
    let mut worst: f64 = 0.0;
    for &(rh, rl, ih, il) in want {
        // (r - hi) is exact where r is near hi; then the low part is taken off.
        let e = got
            .iter()
            .map(|r| Complex64::new((r.re - rh) - rl, (r.im - ih) - il).norm())
            .fold(f64::INFINITY, f64::min);
        worst = worst.max(e / Complex64::new(rh, ih).norm());
    }
    worst
}

#[test]
fn loop_denominator_roots_are_within_an_ulp() {
    // zplane-diagram's issue-7 loop denominator as it is formed in f64. The
    // reference roots: companion_roots_mpmath.py, case "loop5". Each root is
    // within 0.75 ε of the exact root of the stored coefficients (0.47 ε
    // measured); the earlier plain-Horner polish left -2.2121904236448855
    // one ulp off (1.01 ε), which moved zplane-diagram's reduction by 4e-13.
    let p =
        Poly::from_ascending(vec![0.9296300000000001, -2.2253, -4.707000000000001, 4.58, 5.0, 1.0]);
    let want = [
        (0.6991608883418039, 1.744970797280955e-17, 0.0, 0.0),
        (0.30154862097658175, -2.1290946728059732e-17, 0.0, 0.0),
        (-0.6313229688794716, -4.487808340323556e-17, 0.0, 0.0),
        (-2.2121904236448855, 5.3914894770702914e-17, 0.0, 0.0),
        (-3.1571961167940286, -5.195572612217175e-18, 0.0, 0.0),
    ];
    let r = p.companion_roots().unwrap();
    assert!(r.iter().all(|x| x.im == 0.0), "{r:?}");
    let e = worst_relative_error(&r, &want);
    assert!(e <= 0.75 * f64::EPSILON, "{e:e}");
}

#[test]
fn complex_and_real_roots_are_accurate_and_conjugate() {
    // (s^2 + 0.6 s + 9.09)(s + 0.3)(s + 7) multiplied out in f64; roots near
    // -0.3 ± 3j, -0.3 and -7. Reference: companion_roots_mpmath.py, "mixed4".
    let q = Poly::from_ascending(vec![9.09, 0.6, 1.0]);
    let p = &(&q * &Poly::from_ascending(vec![0.3, 1.0])) * &Poly::from_ascending(vec![7.0, 1.0]);
    assert_eq!(p.coeffs(), [19.089, 67.617, 15.569999999999999, 7.9, 1.0]);
    let want = [
        (-0.2999999999999999, -8.42769631872877e-18, 3.0, 4.502697054408502e-18),
        (-0.2999999999999999, -8.42769631872877e-18, -3.0, -4.502697054408502e-18),
        (-0.29999999999999993, -1.954434403151072e-17, 0.0, 0.0),
        (-7.000000000000001, 2.584443415939996e-16, 0.0, 0.0),
    ];
    let r = p.companion_roots().unwrap();
    let e = worst_relative_error(&r, &want);
    assert!(e <= 2.0 * f64::EPSILON, "{e:e}");
    let upper = r.iter().find(|x| x.im > 0.0).unwrap();
    assert!(r.contains(&upper.conj()), "{r:?}");
    assert_eq!(r.iter().filter(|x| x.im == 0.0).count(), 2, "{r:?}");
}

#[test]
fn zero_roots_are_counted_exactly_and_first() {
    // z^3 (z - 0.5): three roots at exactly 0, then 0.5.
    let p = Poly::from_descending([1.0, -0.5, 0.0, 0.0, 0.0]);
    let r = p.companion_roots().unwrap();
    assert_eq!(r[..3], [Complex64::new(0.0, 0.0); 3]);
    assert_eq!(r[3], Complex64::new(0.5, 0.0));
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    assert_eq!(Poly::<f64>::zero().companion_roots(), Err(PolyError::ConstantPolynomial));
    let nan = Poly::from_descending([1.0, f64::NAN]);
    assert_eq!(nan.companion_roots(), Err(PolyError::NotFinite));
    assert_eq!(
        Poly::from_descending([1.0, f64::INFINITY, 1.0]).roots_exact_multiplicity(RootMethod::Auto),
        Err(PolyError::NotFinite)
    );
    assert_eq!(
        Poly::<f64>::zero().roots_exact_multiplicity(RootMethod::Companion),
        Err(PolyError::ConstantPolynomial)
    );
    // A non-zero constant has no roots.
    assert_eq!(Poly::constant(3.0).companion_roots(), Ok(Vec::new()));
}

#[test]
fn repeated_roots_are_decided_exactly_by_both_methods() {
    // (s + 1)^2 (s + 2) s = s^4 + 4 s^3 + 5 s^2 + 2 s, exact in binary: a
    // double root at -1, simple roots at -2 and 0.
    let p = Poly::from_descending([1.0, 4.0, 5.0, 2.0, 0.0]);
    for method in [RootMethod::Companion, RootMethod::Auto] {
        let r = p.roots_exact_multiplicity(method).unwrap();
        assert_eq!(r.len(), 3, "{r:?}");
        assert_eq!((r[0].value, r[0].multiplicity), (Complex64::new(0.0, 0.0), 1));
        let m2 = r.iter().find(|x| x.multiplicity == 2).unwrap();
        assert!((m2.value - Complex64::new(-1.0, 0.0)).norm() < 1e-15, "{r:?}");
        let m1 = r.iter().find(|x| x.multiplicity == 1 && x.value.norm() > 0.0).unwrap();
        assert!((m1.value - Complex64::new(-2.0, 0.0)).norm() < 1e-15, "{r:?}");
    }
}

#[test]
fn close_distinct_roots_stay_simple() {
    // s^2 + 2 s + (1 - 2^-52) = (s + 1)^2 - 2^-52: roots -1 ± 2^-26 exactly,
    // 3e-8 apart, which the clustering distance flags; Yun on the exact
    // coefficients finds no repeated factor, so both stay simple. Each root
    // has the condition number κ = Σ|a_k||r|^k / (|r| |p'(r)|) ≈ 4 / 2^-25
    // ≈ 1.3e8. The companion roots' compensated Newton steps find both to
    // about ε (compensated evaluation is accurate to about ε + κ ε²); the
    // Aberth path's one correction is held to its documented bound 8 ε κ.
    let p = Poly::from_descending([1.0, 2.0, 1.0 - f64::EPSILON]);
    let h = 2f64.powi(-26);
    let want = [-1.0 - h, -1.0 + h];
    let kappa = |r: f64| (1.0 + 2.0 * r.abs() + r * r) / (r.abs() * (2.0 * (r + 1.0)).abs());
    for method in [RootMethod::Companion, RootMethod::Auto] {
        let mut r = p.roots_exact_multiplicity(method).unwrap();
        r.sort_by(|a, b| a.value.re.total_cmp(&b.value.re));
        assert_eq!(r.len(), 2, "{r:?}");
        assert!(r.iter().all(|x| x.multiplicity == 1 && x.value.im == 0.0), "{r:?}");
        for (x, w) in r.iter().zip(want) {
            let tol = match method {
                RootMethod::Companion => 1e-15,
                _ => 8.0 * f64::EPSILON * kappa(w),
            };
            assert!((x.value.re - w).abs() <= tol, "{method:?}: {r:?}");
        }
    }
}

#[test]
fn complex_pair_is_conjugate_exactly() {
    // s^2 + 2 s + 5: roots -1 ± 2j.
    let r = Poly::from_descending([1.0, 2.0, 5.0]).companion_roots().unwrap();
    assert_eq!(r[0], r[1].conj());
    assert!((r[0].re + 1.0).abs() < 1e-15 && (r[0].im.abs() - 2.0).abs() < 1e-15);
}

#[test]
fn quadratics_with_real_roots_far_apart_and_near() {
    // s^2 - 3s + 2 = (s - 1)(s - 2): roots 1 and 2 exactly.
    let mut r = Poly::from_descending([1.0, -3.0, 2.0]).companion_roots().unwrap();
    r.sort_by(|a, b| a.re.total_cmp(&b.re));
    assert_eq!(r, [Complex64::new(1.0, 0.0), Complex64::new(2.0, 0.0)]);
    // s^2 + 1e10 s + 1: roots r1 r2 = 1, r1 + r2 = -1e10, so
    // r2 = -1e10 + 1e-10 + O(1e-30) and r1 = 1/r2 = -1e-10 (1 + 1e-20 + ...):
    // to double precision -1e10 and -1e-10. The textbook formula
    // (-b + √(b² - 4c))/2 would lose every digit of the small root.
    let mut r = Poly::from_descending([1.0, 1e10, 1.0]).companion_roots().unwrap();
    r.sort_by(|a, b| a.re.total_cmp(&b.re));
    assert!(r.iter().all(|x| x.im == 0.0), "{r:?}");
    assert!((r[0].re + 1e10).abs() <= 1e10 * f64::EPSILON, "{r:?}");
    assert!((r[1].re + 1e-10).abs() <= 1e-10 * f64::EPSILON, "{r:?}");
}
