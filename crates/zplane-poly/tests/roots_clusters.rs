//! The clustering rule of float roots (issue 18): multiple roots of
//! rounded coefficients come out as one root with its multiplicity, close
//! distinct roots stay apart. Expected values are closed forms.

use num_complex::Complex64;
use zplane_poly::Poly;

/// `(z - r)^m` expanded in f64 (binomial coefficients times powers of `r`).
fn power(r: f64, m: usize) -> Poly<f64> {
    let mut p = Poly::one();
    for _ in 0..m {
        p = &p * &Poly::from_descending([1.0, -r]);
    }
    p
}

#[test]
fn sampled_integrator_chain_is_one_root_of_multiplicity_six() {
    // (z - 1)^6: the zoh denominator of 1/s^6; the roots of the expanded
    // polynomial spread over 0.9995..1.003 and were listed as five roots.
    let r = power(1.0, 6).roots().unwrap();
    assert_eq!(r.len(), 1, "{r:?}");
    assert_eq!(r[0].multiplicity, 6);
    assert!((r[0].value - Complex64::new(1.0, 0.0)).norm() <= 1e-12, "{}", r[0].value);
}

#[test]
fn repeated_sampled_pole_is_one_root() {
    // (z - e^{-0.1})^5 with rounded coefficients: e^{-0.1} = 0.9048374180359595
    // five times (it was spread over 0.9047..0.9056).
    let q = (-0.1f64).exp();
    let r = power(q, 5).roots().unwrap();
    assert_eq!(r.len(), 1, "{r:?}");
    assert_eq!(r[0].multiplicity, 5);
    assert!((r[0].value.re - q).abs() <= 1e-12 && r[0].value.im == 0.0, "{}", r[0].value);
}

#[test]
fn close_distinct_roots_stay_apart() {
    // (z - 1)(z - 1.001): within the candidate distance, but the centroid
    // 1.0005 has p = -2.5e-7, far from a root to rounding level.
    let p = &Poly::from_descending([1.0, -1.0]) * &Poly::from_descending([1.0, -1.001]);
    let r = p.roots().unwrap();
    assert_eq!(r.len(), 2);
    assert!((r[0].value.re - 1.001).abs() <= 1e-14 && (r[1].value.re - 1.0).abs() <= 1e-14);
}
