//! The vectorised frequency-response kernels against direct evaluation of
//! the rational function (`Tf::eval_complex`, complex Horner on num and den):
//! the uniform-grid rotation recurrence with its periodic restarts, Clenshaw
//! summation on the unit circle and the split over two threads (grids of
//! 16384 points or more) all stay within 1e-12 relative, except where the
//! expanded polynomials themselves are ill-conditioned at the point: there
//! any two evaluation orders differ by up to a few `n ε κ`, with
//! `κ = Σ|b_k|/|b(z)| + Σ|a_k|/|a(z)|` (clustered poles near `z = 1`), and
//! that rounding bound is what is checked.

use std::f64::consts::PI;

use num_complex::Complex64;
use proptest::prelude::*;
use zplane_poly::Poly;
use zplane_tf::analysis::{freq_response, freq_response_uniform};
use zplane_tf::{S, Tf, Z};

/// A real polynomial with the given conjugate pairs `r e^{±jθ}` and real roots.
fn poly(pairs: &[(f64, f64)], real: &[f64]) -> Poly<f64> {
    let mut p = Poly::from_roots(real);
    for &(r, th) in pairs {
        p = &p * &Poly::from_descending([1.0, -2.0 * r * th.cos(), r * r]);
    }
    p
}

fn worst_rel(h: &[Complex64], direct: impl Fn(usize) -> Complex64) -> f64 {
    h.iter()
        .enumerate()
        .map(|(k, v)| {
            let d = direct(k);
            (v - d).norm() / d.norm()
        })
        .fold(0.0, f64::max)
}

/// The largest error of `h` against direct evaluation, in units of the
/// allowance `max(1e-12, 32 n ε κ(z))` (so at most 1 passes).
fn worst_scaled(g: &Tf<Z, f64>, h: &[Complex64], z: impl Fn(usize) -> Complex64) -> f64 {
    let cond = |p: &Poly<f64>, x: Complex64| {
        p.coeffs().iter().map(|a| a.abs()).sum::<f64>() / p.eval_complex(x).norm()
    };
    let n = g.den().degree().unwrap_or(0).max(1) as f64;
    h.iter()
        .enumerate()
        .map(|(k, v)| {
            let x = z(k);
            let d = g.eval_complex(x);
            let kappa = cond(g.num(), x) + cond(g.den(), x);
            let allow = (32.0 * n * f64::EPSILON * kappa).max(1e-12);
            (v - d).norm() / d.norm() / allow
        })
        .fold(0.0, f64::max)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    #[test]
    fn uniform_grid_matches_direct_evaluation(
        pole_pairs in prop::collection::vec((0.2f64..0.95, 0.05f64..3.1), 1..=5),
        zero_pairs in prop::collection::vec((0.1f64..1.3, 0.0f64..PI), 0..=4),
        real_pole in -0.9f64..0.9,
        t in 0.01f64..2.0,
    ) {
        let g = Tf::new(poly(&zero_pairs, &[]), poly(&pole_pairs, &[real_pole]), Z::new(t));
        // 20000 points: both threads, many restarts, up to the Nyquist frequency.
        let n = 20_000;
        let dw = PI / t / (n - 1) as f64;
        let h = freq_response_uniform(&g, 0.0, dw, n).unwrap();
        let e = worst_scaled(&g, &h, |k| Complex64::from_polar(1.0, k as f64 * dw * t));
        prop_assert!(e <= 1.0, "uniform grid: error {e} allowances");
        // The arbitrary-grid path on the same frequencies.
        let omega: Vec<f64> = (0..n).map(|k| k as f64 * dw).collect();
        let h = freq_response(&g, &omega).unwrap();
        let e = worst_scaled(&g, &h, |k| Complex64::from_polar(1.0, omega[k] * t));
        prop_assert!(e <= 1.0, "grid: error {e} allowances");
    }
}

#[test]
fn well_conditioned_degree_10_within_1e_12() {
    // The bench's degree-10 system (benches/analysis.rs), 10^5 points to π.
    let pairs_den: Vec<(f64, f64)> =
        (1..=5).map(|k| (0.5 + 0.08 * k as f64, 0.5 * k as f64)).collect();
    let pairs_num: Vec<(f64, f64)> = (1..=5).map(|k| (0.8, 0.3 + 0.5 * k as f64)).collect();
    let g = Tf::new(poly(&pairs_num, &[]), poly(&pairs_den, &[]), Z::new(1.0));
    let n = 100_000;
    let dw = PI / n as f64;
    let h = freq_response_uniform(&g, 0.0, dw, n).unwrap();
    let e = worst_rel(&h, |k| g.eval_complex(Complex64::from_polar(1.0, k as f64 * dw)));
    assert!(e <= 1e-12, "relative error {e:e}");
}

#[test]
fn uniform_grid_on_the_imaginary_axis() {
    // G(s) = (s + 2)/(s^2 + 0.4 s + 4) on jω, ω = 0.5 + 0.001 k.
    let g = Tf::new(Poly::from_descending([1.0, 2.0]), Poly::from_descending([1.0, 0.4, 4.0]), S);
    let n = 17_000;
    let h = freq_response_uniform(&g, 0.5, 1e-3, n).unwrap();
    let e = worst_rel(&h, |k| g.eval_complex(Complex64::new(0.0, 0.5 + k as f64 * 1e-3)));
    assert!(e <= 1e-13, "relative error {e:e}");
}

#[test]
fn short_and_empty_grids() {
    let g = Tf::<Z, f64>::parse("(z + 0.5)/(z - 0.5)", Z::new(1.0)).unwrap();
    assert!(freq_response_uniform(&g, 0.0, 0.1, 0).unwrap().is_empty());
    // Three points (a partial block): G(1) = 3, G(-1) = 1/3.
    let h = freq_response_uniform(&g, 0.0, PI / 2.0, 3).unwrap();
    assert!((h[0] - Complex64::new(3.0, 0.0)).norm() < 1e-15);
    assert!((h[2] - Complex64::new(1.0 / 3.0, 0.0)).norm() < 1e-15);
    // A zero numerator.
    let z = Tf::new(Poly::<f64>::zero(), Poly::from_descending([1.0, -0.5]), Z::new(1.0));
    assert!(freq_response_uniform(&z, 0.0, 0.1, 9).unwrap().iter().all(|v| v.norm() == 0.0));
}
