//! The constant-input kernel behind `step` (state in registers for orders up
//! to 8, the output recurrence reassociated to shorten the dependency chain)
//! agrees with the general direct-form-II-transposed filter run on an input
//! of ones, for orders 0 to 10, and keeps the same state afterwards.

use proptest::prelude::*;
use zplane_poly::Poly;
use zplane_tf::analysis::{Filter, lsim, step};
use zplane_tf::{Tf, Z};

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn step_equals_lsim_of_ones(
        poles in prop::collection::vec(-0.95f64..0.95, 0..=10),
        zeros in prop::collection::vec(-2.0f64..2.0, 0..=10),
        gain in 0.1f64..5.0,
    ) {
        let mut z = zeros;
        z.truncate(poles.len());
        let g = Tf::new(Poly::from_roots(&z) * Poly::constant(gain), Poly::from_roots(&poles), Z::new(0.1));
        let n = 300;
        let a = step(&g, n).unwrap();
        let b = lsim(&g, &vec![1.0; n]).unwrap();
        // Both recurrences are exact in exact arithmetic; their rounding
        // differs. Each step rounds at most about ε (Σ|b_i| + Σ|a_i| max|y|)
        // and 1/A(z) amplifies a sequence of such errors by at most its ℓ1
        // gain, ∏ 1/(1 - |p_i|) for real poles: a bound of that size, with
        // room for the order (clustered poles near 1 reach 1e-11 here).
        let ymax = b.iter().fold(0.0f64, |m, y| m.max(y.abs()));
        let l1 = |p: &Poly<f64>| p.coeffs().iter().map(|c| c.abs()).sum::<f64>();
        let amp: f64 = poles.iter().map(|p| 1.0 / (1.0 - p.abs())).product();
        let order = poles.len() as f64 + 1.0;
        let tol = 4.0 * order * f64::EPSILON * (l1(g.num()) + l1(g.den()) * ymax) * amp;
        for k in 0..n {
            prop_assert!((a[k] - b[k]).abs() <= tol.max(1e-14 * (1.0 + b[k].abs())), "k = {}: {} vs {} (bound {:e})", k, a[k], b[k], tol);
        }
        // Continuing after a first run gives the same samples as one long run.
        let mut f = Filter::new(&g).unwrap();
        let mut y1 = vec![0.0; 100];
        let mut y2 = vec![0.0; 200];
        f.run_constant(1.0, &mut y1);
        f.run_constant(1.0, &mut y2);
        for k in 0..200 {
            prop_assert!((y2[k] - b[100 + k]).abs() <= tol.max(1e-14 * (1.0 + b[100 + k].abs())));
        }
    }
}
