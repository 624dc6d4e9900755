//! Inverse Z over `f64` at the edges of the floating-point range: poles
//! near `1e±300`, subnormal poles and a pole of `0`. Expected values are
//! closed forms worked in the comments (table pair `z/(z - p) ↔ p^k`).
// Exact comparisons are meant: the pole is the input float, infinities are exact.
#![allow(clippy::float_cmp)]

use std::f64::consts::FRAC_PI_2;

use zplane_poly::Poly;
use zplane_tf::analysis::{InvzTerm, inverse_z};
use zplane_tf::{Tf, TfError, Z};

/// `z/(z - p)` over `f64`.
fn geometric(p: f64) -> Tf<Z, f64> {
    Tf::new(Poly::from_descending([1.0, 0.0]), Poly::from_descending([1.0, -p]), Z::new(1.0))
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 8.0 * f64::EPSILON * b.abs()
}

/// The one term of `z/(z - p)` must be `1 · p^k` (table pair), with no
/// impulse beside it: the old residue path divided by `|d|^2`, which
/// underflows (NaN) or overflows (0) at these magnitudes.
fn assert_pure_geometric(p: f64) {
    let y = inverse_z(&geometric(p)).unwrap();
    match y.terms() {
        [InvzTerm::Geometric { pole, coeffs }] => {
            assert_eq!(pole.to_f64(), p, "pole {p:e}");
            assert_eq!(coeffs.len(), 1, "pole {p:e}");
            assert!(close(coeffs[0].to_f64(), 1.0), "pole {p:e}: coefficient {:?}", coeffs[0]);
        }
        t => panic!("pole {p:e}: terms {t:?}"),
    }
    // y(0) = 1, y(1) = p (closed form p^k).
    assert!(close(y.eval(0), 1.0), "pole {p:e}: y(0) = {}", y.eval(0));
    assert!(close(y.eval(1), p), "pole {p:e}: y(1) = {}", y.eval(1));
}

#[test]
fn tiny_and_huge_real_poles_give_p_to_the_k() {
    for p in [1e-300, 1e300, 1e-150, 1e150, -1e-300, -1e300] {
        assert_pure_geometric(p);
    }
}

#[test]
fn subnormal_poles_give_p_to_the_k() {
    // 5e-324 is the smallest subnormal, 1e-310 a subnormal in between.
    for p in [5e-324, 1e-310, -1e-310] {
        assert_pure_geometric(p);
    }
}

#[test]
fn huge_pole_samples_overflow_to_infinity_not_to_a_finite_number() {
    // y(2) = (1e300)^2 = 1e600 > f64::MAX: the sample is +inf, never a
    // finite wrong value (the old path gave 0 for every sample).
    let y = inverse_z(&geometric(1e300)).unwrap();
    assert_eq!(y.eval(2), f64::INFINITY);
    // (-1e300)^3 = -1e900: -inf.
    let y = inverse_z(&geometric(-1e300)).unwrap();
    assert_eq!(y.eval(3), f64::NEG_INFINITY);
}

#[test]
fn pole_at_zero_is_an_impulse() {
    // z/(z - 0) = 1 ↔ δ(k).
    let y = inverse_z(&geometric(0.0)).unwrap();
    match y.terms() {
        [InvzTerm::Impulse { delay: 0, coeff }] => assert_eq!(coeff.to_f64(), 1.0),
        t => panic!("terms {t:?}"),
    }
    assert_eq!(y.samples(3), [1.0, 0.0, 0.0]);
}

#[test]
fn tiny_complex_pair_stays_an_oscillation() {
    // z^2/(z^2 + r^2) = 1/(1 + r^2 z^-2) = Σ (-r^2)^n z^-2n, i.e.
    // y(k) = r^k cos(kπ/2): poles ±j r, amplitude 1, phase 0. With
    // r = 1e-150 the old absolute tolerance (64 eps) took the pair for two
    // real poles.
    let r = 1e-150;
    let y = Tf::<Z, f64>::new(
        Poly::from_descending([1.0, 0.0, 0.0]),
        Poly::from_descending([1.0, 0.0, r * r]),
        Z::new(1.0),
    );
    let y = inverse_z(&y).unwrap();
    match y.terms() {
        [InvzTerm::Oscillation { radius, angle, amplitudes, phases }] => {
            assert!(close(*radius, r), "radius {radius:e}");
            assert!(close(*angle, FRAC_PI_2), "angle {angle}");
            assert_eq!(amplitudes.len(), 1);
            assert!(close(amplitudes[0], 1.0), "amplitude {}", amplitudes[0]);
            assert!(phases[0].abs() < 1e-12, "phase {}", phases[0]);
        }
        t => panic!("terms {t:?}"),
    }
    // y(0) = 1, y(1) = 0, y(2) = -r^2 = -1e-300.
    assert!(close(y.eval(0), 1.0));
    // cos(π/2) in f64 is 6.1e-17, so y(1) = r · 6.1e-17 here, not 0.
    assert!(y.eval(1).abs() < 1e-15 * r, "y(1) = {:e}", y.eval(1));
    assert!(close(y.eval(2), -1e-300), "y(2) = {:e}", y.eval(2));
}

#[test]
fn a_coefficient_beyond_f64_is_an_error() {
    // 1/(z - p) = (1/p) z/(z - p) - 1/p ↔ p^(k-1) for k ≥ 1: the closed form
    // needs the coefficient 1/p = 2e323 > f64::MAX for p = 5e-324, which f64
    // cannot hold: an error, not NaN or inf in the closed form.
    let y = Tf::<Z, f64>::new(
        Poly::from_descending([1.0]),
        Poly::from_descending([1.0, -5e-324]),
        Z::new(1.0),
    );
    match inverse_z(&y) {
        Err(TfError::Invalid { message }) => {
            assert!(message.contains("floating-point range"), "{message}");
        }
        r => panic!("expected an error, got {r:?}"),
    }
}

#[test]
fn exact_input_keeps_its_closed_form_when_floats_cannot_hold_it() {
    use zplane_tf::any::{AnyTf, Parse};
    // Exact 1/(z - 5e-324) = 2e323 · z/(z - p) - 2e323 (as above): exact in Q,
    // but 2e323 > f64::MAX, so there is no rounded float form (None), and
    // no error for the exact result.
    let y = AnyTf::parse("1/(z - 5e-324)", &Parse::default()).unwrap();
    let exact = y.inverse_z().unwrap();
    assert!(exact.is_exact());
    // y(1) = p^0 = 1 exactly.
    assert_eq!(exact.eval_exact(1).unwrap().to_string(), "1");
    assert!(y.inverse_z_rounded(&exact).unwrap().is_none());
}
