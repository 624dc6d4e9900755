//! Property tests: the law suites of `zplane_poly::testing` over exact
//! rationals and (with tolerance) floats, float roots' backward error, and the
//! printer/parser round trip.

use num_complex::Complex64;
use proptest::prelude::*;
use zplane_poly::parse::parse_ratio_q;
use zplane_poly::roots::backward_error;
use zplane_poly::testing::*;
use zplane_poly::{Poly, Q, RootOptions, Tol};

fn exact_q(a: &Q, b: &Q) -> bool {
    a == b
}
fn exact_poly(a: &Poly<Q>, b: &Poly<Q>) -> bool {
    a == b
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn ring_and_field_laws_q(a in arb_q(), b in arb_q(), c in arb_q()) {
        prop_assert_eq!(check_ring_laws(&a, &b, &c, &exact_q), Ok(()));
        prop_assert_eq!(check_field_laws(&a, &b, &exact_q), Ok(()));
    }

    #[test]
    fn ring_and_field_laws_f64(a in -1e3f64..1e3, b in -1e3f64..1e3, c in -1e3f64..1e3) {
        // Rounding: each law compares two results of at most three roundings
        // of values of size up to 1e6, so the difference is below
        // 3 ε 1e6 < 1e-9 in absolute terms; relative to max(1, |x|) that is
        // 1e-9 when the result cancels (a b + a c with b ≈ -c: a = -753.27,
        // b = 804.65, c = -804.64 differ by 5e-11 on a result of 4.5).
        let eq = close_f64(1e-9);
        prop_assert_eq!(check_ring_laws(&a, &b, &c, &eq), Ok(()));
        prop_assert_eq!(check_field_laws(&a, &b, &close_f64(1e-15)), Ok(()));
    }

    #[test]
    fn poly_ring_laws_q(p in arb_poly_q(6), q in arb_poly_q(6), r in arb_poly_q(6)) {
        prop_assert_eq!(check_poly_ring_laws(&p, &q, &r, &exact_poly), Ok(()));
    }

    #[test]
    fn poly_ring_laws_f64(p in arb_poly_f64(6), q in arb_poly_f64(6), r in arb_poly_f64(6)) {
        let eq = close_poly_f64(1e-12);
        prop_assert_eq!(check_poly_ring_laws(&p, &q, &r, &eq), Ok(()));
    }

    #[test]
    fn div_rem_q(a in arb_poly_q(9), b in arb_poly_q(5)) {
        prop_assert_eq!(check_div_rem(&a, &b, &exact_poly), Ok(()));
    }

    #[test]
    fn div_rem_f64(a in arb_poly_f64(9), b in arb_poly_f64(5)) {
        // Floats: only well-scaled divisors (leading coefficient not tiny).
        prop_assume!(b.is_zero() || b.leading_coeff().abs() > 0.5);
        // q b + r rounds each product: the error of a coefficient is a few
        // units of rounding of |q|·|b| (the quotient grows like
        // (|b_i|/|b_n|)^deg q, up to 20^8 here), not of |a|.
        let qb = a.div_rem(&b).map_or(0.0, |(q, _)| q.max_magnitude() * b.max_magnitude());
        let scale = (qb * b.coeffs().len() as f64).max(1.0) + a.max_magnitude();
        let close = move |x: &Poly<f64>, y: &Poly<f64>| {
            let n = x.coeffs().len().max(y.coeffs().len());
            (0..n).all(|k| (x.coeff(k) - y.coeff(k)).abs() <= 1e-13 * scale)
        };
        prop_assert_eq!(check_div_rem(&a, &b, &close), Ok(()));
    }

    #[test]
    fn gcd_q(a in arb_poly_q(6), b in arb_poly_q(6), c in arb_poly_q(4)) {
        // A common factor c makes the gcd non-trivial.
        prop_assert_eq!(check_gcd(&(&a * &c), &(&b * &c)), Ok(()));
        prop_assert_eq!(check_gcd(&a, &b), Ok(()));
    }

    #[test]
    fn square_free_q(a in arb_poly_q(4), b in arb_poly_q(3), c in arb_poly_q(3)) {
        let p = &a * &b.pow(2) * c.pow(3);
        prop_assert_eq!(check_square_free(&p), Ok(()));
    }

    #[test]
    fn mobius_q(p in arb_poly_q(6), m1 in arb_mobius_q(), m2 in arb_mobius_q()) {
        prop_assert_eq!(check_mobius(&p, &m1, &m2, &exact_poly), Ok(()));
    }

    #[test]
    fn parse_round_trip_poly(c in prop::collection::vec(arb_q_wide(), 0..8), zinv in any::<bool>()) {
        let p = Poly::from_ascending(c);
        prop_assert_eq!(check_parse_round_trip(&p), Ok(()));
        // A constant prints without its variable, so only non-constants keep z^-1.
        if zinv && p.degree().unwrap_or(0) > 0 {
            let p = p.with_var(zplane_poly::Var::ZInv);
            prop_assert_eq!(check_parse_round_trip(&p), Ok(()));
        }
    }

    #[test]
    fn parse_round_trip_ratio(n in arb_poly_q(6), d in arb_poly_q(6)) {
        prop_assume!(!d.is_zero());
        let s = format!("({n})/({d})");
        let (r, _) = parse_ratio_q(&s).unwrap();
        // Same value: n · r.den = r.num · d.
        prop_assert_eq!(&n * &r.den, &r.num * &d, "{}", s);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Float roots reconstruct the polynomial pointwise: every root has
    /// componentwise backward error `|p(r)| / Σ|a_k||r|^k <= 1e-14`, for
    /// degrees up to 100, and the multiplicities add up to the degree.
    #[test]
    fn float_roots_backward_error(c in prop::collection::vec(-10.0f64..10.0, 2..=101)) {
        let p = Poly::from_ascending(c.clone());
        prop_assume!(p.degree().unwrap_or(0) >= 1);
        let a: Vec<Complex64> = p.coeffs().iter().map(|&x| Complex64::new(x, 0.0)).collect();
        let r = p.roots_with(&RootOptions { cluster: Tol::exact(), ..Default::default() }).unwrap();
        prop_assert_eq!(r.iter().map(|x| x.multiplicity).sum::<usize>(), p.degree().unwrap());
        for x in &r {
            let be = backward_error(&a, x.value);
            prop_assert!(be <= 1e-14, "backward error {:e} at {}", be, x.value);
        }
    }
}
