//! Laws of the transfer-function algebra, forms and maps, as properties.
//!
//! Exact inputs are small random rationals; the float law (`minreal`) uses
//! roots inside the disc of radius 0.9 and evaluates on the unit circle, where
//! the bound of its `# Accuracy` section applies.

use num_complex::Complex64;
use proptest::prelude::*;
use zplane_poly::{Poly, Q, Tol};
use zplane_tf::{DiffEq, SamplePeriod, Sign, Tf, W, WScale, Z, feedback};

fn rational() -> impl Strategy<Value = Q> {
    (-20i64..=20, 1i64..=6).prop_map(|(n, d)| Q::new(n.into(), d.into()))
}

fn poly_q(max_degree: usize) -> impl Strategy<Value = Poly<Q>> {
    prop::collection::vec(rational(), 1..=max_degree + 1).prop_map(Poly::from_ascending)
}

fn nonzero_poly_q(max_degree: usize) -> impl Strategy<Value = Poly<Q>> {
    poly_q(max_degree).prop_filter("non-zero", |p| !p.is_zero())
}

fn tf_q(max_degree: usize) -> impl Strategy<Value = Tf<Z, Q>> {
    (poly_q(max_degree), nonzero_poly_q(max_degree)).prop_map(|(n, d)| Tf::new(n, d, Z::new(0.1)))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// z → w → z is the identity over Q, for any non-zero exact scale.
    #[test]
    fn bilinear_round_trip_is_exact(g in tf_q(4), c in rational().prop_filter("c != 0", |c| *c != Q::from_integer(0.into()))) {
        let w = W::with_scale(WScale::try_exact(c).unwrap());
        let back = g.to_w(w).to_z_with(SamplePeriod::new(0.1));
        prop_assert_eq!(back, g.clone());
        prop_assert_eq!(g.to_w_tustin().to_z().unwrap(), g);
    }

    /// feedback(G, H, ∓) = G/(1 ± G H) computed with the operators.
    #[test]
    fn feedback_is_the_hand_algebra(g in tf_q(3), h in tf_q(3)) {
        let one = Tf::one(Z::new(0.1));
        let gh = &g * &h;
        for (sign, den) in [(Sign::Negative, &one + &gh), (Sign::Positive, &one - &gh)] {
            match feedback(&g, &h, sign) {
                Ok(y) => prop_assert_eq!(y, g.try_div(&den).unwrap()),
                Err(_) => prop_assert!(den.is_zero()),
            }
        }
    }

    /// Printing the polynomial and z^-1 forms and parsing them back gives the same function.
    #[test]
    fn parse_print_round_trip(g in tf_q(4)) {
        let t = Z::new(0.1);
        prop_assert_eq!(Tf::<Z, Q>::parse(&g.to_string(), t.clone()).unwrap(), g.clone());
        let s = g.zinv().to_string();
        prop_assert_eq!(Tf::<Z, Q>::parse(&s, t.clone()).unwrap(), g.clone(), "z^-1 form {}", s);
        let whole = zplane_tf::ZinvOptions { factor: false, ..Default::default() };
        prop_assert_eq!(Tf::<Z, Q>::parse(&g.zinv_with(whole).to_string(), t).unwrap(), g);
    }

    /// A causal function survives printing its difference equation and parsing it back.
    #[test]
    fn difference_equation_round_trip(g in tf_q(3).prop_filter("causal", |g| g.is_causal())) {
        let d = g.difference_equation().unwrap();
        let back = DiffEq::parse(&d.to_string());
        match back {
            Ok(back) => prop_assert_eq!(back.to_tf(Z::new(0.1)).unwrap(), g),
            // The zero function has no input term to parse.
            Err(_) => prop_assert!(g.is_zero()),
        }
    }

    /// minreal never changes the response on the unit circle by more than its
    /// bound: relative change ≤ Σ |p - z| / dist(x, p) ≤ Σ tol / 0.1 here.
    #[test]
    fn minreal_respects_its_tolerance(
        roots in prop::collection::vec(-0.9f64..0.9, 1..4),
        poles in prop::collection::vec(-0.9f64..0.9, 1..4),
        pair in -0.9f64..0.9,
        delta in -1e-7f64..1e-7,
    ) {
        let zs: Vec<f64> = roots.iter().copied().chain([pair + delta]).collect();
        let ps: Vec<f64> = poles.iter().copied().chain([pair]).collect();
        let g = Tf::new(Poly::from_roots(&zs), Poly::from_roots(&ps), Z::new(0.1));
        let tol = Tol { abs: 2e-7, rel: 0.0 };
        let m = g.minreal(tol).unwrap();
        prop_assert!(!m.cancelled.is_empty());
        let bound = m.cancelled.len() as f64 * tol.abs / 0.1 + 1e-9;
        for k in 0..32 {
            let x = Complex64::from_polar(1.0, std::f64::consts::PI * k as f64 / 16.0);
            let (a, b) = (g.eval_complex(x), m.tf.eval_complex(x));
            prop_assert!((a - b).norm() <= bound * a.norm().max(1e-12) + 1e-9, "{a} vs {b}");
        }
    }
}
