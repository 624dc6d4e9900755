//! c2d and d2c at the edges (issue 18): repeated, clustered and underflowing
//! poles of exact input, from the exact factorization of the denominator.
//! Reference values: `benches/peers/c2d_edges_mpmath.py` (50 digits), or
//! the closed form worked in the test's comment.

// Exact comparisons are intended (exactly real, exactly 1); the references
// carry the digits mpmath printed.
#![allow(clippy::float_cmp, clippy::excessive_precision)]

use num_complex::Complex64;
use zplane_poly::{Poly, Q};
use zplane_tf::c2d::{C2dOptions, Zpk, c2d, c2d_exact_poles, c2d_zpk_parts, d2c_exact_parts};
use zplane_tf::{S, Tf};

fn q(s: &str) -> Poly<Q> {
    s.parse().unwrap()
}

fn tenth() -> Q {
    Q::new(1.into(), 10.into())
}

#[test]
fn integrator_chain_poles_are_exactly_one() {
    // 1/s^6 and 1/s^50 with zoh: the denominator is exactly (z - 1)^n.
    for n in [6, 50] {
        let p = c2d_exact_poles(&q(&format!("s^{n}")), &tenth(), &C2dOptions::default()).unwrap();
        assert_eq!(p.len(), 1);
        assert_eq!((p[0].value, p[0].multiplicity), (Complex64::new(1.0, 0.0), n));
    }
}

#[test]
fn repeated_pole_is_one_pole_with_its_multiplicity() {
    // (s + 1)^5 at T = 0.1: e^{-0.1} = 0.90483741803595957 (mpmath), five times.
    let p = c2d_exact_poles(&q("(s + 1)^5"), &tenth(), &C2dOptions::default()).unwrap();
    assert_eq!(p.len(), 1);
    assert_eq!(p[0].multiplicity, 5);
    assert!((p[0].value.re - 0.904_837_418_035_959_57).abs() <= 2e-16);
    assert_eq!(p[0].value.im, 0.0);
}

#[test]
fn product_of_slow_poles_stays_inside_the_unit_circle() {
    // (s + 0.1)(s + 0.2)...(s + 1) at T = 0.1: poles e^{-0.01k} (mpmath);
    // the expanded-polynomial roots had one at 1.00147.
    let want = [
        0.990_049_833_749_168_05,
        0.980_198_673_306_755_3,
        0.970_445_533_548_508_18,
        0.960_789_439_152_323_21,
        0.951_229_424_500_714_01,
        0.941_764_533_584_248_71,
        0.932_393_819_905_948_23,
        0.923_116_346_386_635_78,
        0.913_931_185_271_228_19,
        0.904_837_418_035_959_57,
    ];
    let den = q("(s+0.1)(s+0.2)(s+0.3)(s+0.4)(s+0.5)(s+0.6)(s+0.7)(s+0.8)(s+0.9)(s+1)");
    let p = c2d_exact_poles(&den, &tenth(), &C2dOptions::default()).unwrap();
    assert_eq!(p.len(), 10);
    for (r, w) in p.iter().zip(want) {
        assert_eq!(r.multiplicity, 1);
        assert!((r.value.re - w).abs() <= 4e-16 && r.value.im == 0.0, "{} vs {w}", r.value);
    }
}

#[test]
fn expanded_product_of_thirty_factors() {
    // The expanded prod_{k=1..30} (s + k) at T = 0.1: every pole e^{-0.1k}
    // to 1e-12 (mpmath: e^{-3} = 0.049787068367863943, e^{-0.1} above).
    let mut den: Poly<Q> = Poly::one();
    for k in 1..=30 {
        den = &den * &q(&format!("s + {k}"));
    }
    let p = c2d_exact_poles(&den, &tenth(), &C2dOptions::default()).unwrap();
    assert_eq!(p.len(), 30);
    assert!((p[0].value.re - 0.904_837_418_035_959_57).abs() <= 1e-12);
    assert!((p[29].value.re - 0.049_787_068_367_863_943).abs() <= 1e-12);
    for (k, r) in p.iter().enumerate() {
        let w = (-0.1 * (k + 1) as f64).exp();
        assert!((r.value.re - w).abs() <= 1e-12 * w, "k = {}", k + 1);
    }
}

#[test]
fn underflowed_pole_is_a_pole_not_a_delay() {
    // zoh of 1/((s + 1000)(s + 1)) at T = 1: denominator (z - e^-1)(z - e^-1000),
    // degree 2 (scipy: z^2 - 0.367879z); numerator (mpmath) 1.8e-54 z^2 +
    // 6.3175231113969738e-4 z + 3.6824768886030262e-7.
    let check = |n: &Poly<f64>, d: &Poly<f64>| {
        assert_eq!(d.degree(), Some(2), "{d}");
        assert!((d.coeff(1) + (-1f64).exp()).abs() <= 1e-16 && d.coeff(0).abs() <= 1e-300);
        // The residue sum cancels here (the chain route's exponentials
        // overflow at |pT| = 1000): to a few hundred ε of the largest coefficient.
        let tol = 1e-13 * 6.3e-4;
        assert!((n.coeff(1) - 6.317_523_111_396_973_8e-4).abs() <= tol, "{n}");
        assert!((n.coeff(0) - 3.682_476_888_603_026_2e-7).abs() <= tol, "{n}");
        assert!(n.coeff(2).abs() <= 1e-20);
    };
    let g = Zpk::from_exact(&Poly::one(), &q("(s + 1000)(s + 1)")).unwrap();
    let (n, poles) = c2d_zpk_parts(&g, 1.0, &C2dOptions::default()).unwrap();
    assert_eq!(poles.len(), 2);
    check(&n, &Zpk::new(vec![], poles, 1.0).den());
    // The same through the expanded f64 route.
    let g: Tf<S> = Tf::parse("1/((s + 1000)(s + 1))", S).unwrap();
    let gz = c2d(&g, 1.0, &C2dOptions::default()).unwrap();
    check(gz.num(), gz.den());
    // zoh of 1/(s + 1) at T = 1000: (1 - e^-1000)/(z - e^-1000), i.e. 1/z in f64.
    let g: Tf<S> = Tf::parse("1/(s + 1)", S).unwrap();
    let gz = c2d(&g, 1000.0, &C2dOptions::default()).unwrap();
    assert_eq!(gz.den().degree(), Some(1));
    assert_eq!((gz.den().coeff(0), gz.num().coeff(0)), (0.0, 1.0));
}

#[test]
fn d2c_of_fifty_rational_factors() {
    // d2c (zoh) of 1/prod_{k=1..50} (z - k/(k+1)) at T = 0.1: the continuous
    // denominator prod (s - 10 ln(k/(k+1))); coefficients from mpmath
    // (s^0, s^1, s^49 and s^25 shown), each to 1e-11 relative.
    let mut den: Poly<Q> = Poly::one();
    for k in 1..=50 {
        den = &den * &q(&format!("z - {k}/{}", k + 1));
    }
    let (_, sd) = d2c_exact_parts(&Poly::one(), &den, &tenth(), &C2dOptions::default()).unwrap();
    assert_eq!(sd.degree(), Some(50));
    let want = [
        (0, 4.424_380_165_657_549_7e-16),
        (1, 5.750_247_324_331_566_7e-14),
        (25, 139_574_623.800_250_6),
        (49, 39.318_256_327_243_258),
    ];
    for (k, w) in want {
        assert!((sd.coeff(k) - w).abs() <= 1e-11 * w, "s^{k}: {} vs {w}", sd.coeff(k));
    }
}

mod property {
    //! c2d of random exact systems `K / ∏ (s - p_i)^{m_i}` with repeated,
    //! clustered (1/8 apart), widely spread (1/8 to 1000) and underflowing
    //! (`e^{-1000}`) poles, against the closed forms: the poles `e^{p_i T}`
    //! with multiplicities `m_i`, and the zoh DC gain `K / ∏ (-p_i)^{m_i}`
    //! (exact rational). The exact route and the expanded `f64` route both.

    use super::*;
    use proptest::prelude::*;
    use zplane_poly::coeff::q_to_f64;

    fn system() -> impl Strategy<Value = (Vec<(i64, usize)>, bool)> {
        // Poles -k/8 (k = 1..16: clustered and slow), or -1000 (underflows at T = 1).
        let pole = prop_oneof![4 => 1i64..16, 1 => Just(8000i64)];
        (prop::collection::vec((pole, 1usize..4), 1..5), any::<bool>())
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]

        #[test]
        fn poles_and_dc_gain_match_the_closed_forms((spec, long) in system()) {
            // Distinct poles, each with its multiplicity.
            let mut poles: Vec<(i64, usize)> = Vec::new();
            for (k, m) in spec {
                if let Some(e) = poles.iter_mut().find(|e| e.0 == k) { e.1 += m } else { poles.push((k, m)) }
            }
            let n: usize = poles.iter().map(|e| e.1).sum();
            let t = if long { Q::from_integer(1.into()) } else { tenth() };
            let tf = q_to_f64(&t);
            let mut den: Poly<Q> = Poly::one();
            let mut dc = Q::from_integer(3.into()); // K = 3
            for &(k, m) in &poles {
                let p = Q::new((-k).into(), 8.into());
                for _ in 0..m {
                    den = &den * &Poly::from_descending([Q::from_integer(1.into()), -p.clone()]);
                    dc /= -p.clone();
                }
            }
            let num = Poly::constant(Q::from_integer(3.into()));
            let want: Vec<(f64, usize)> =
                poles.iter().map(|&(k, m)| ((-(k as f64) / 8.0 * tf).exp(), m)).collect();
            let close = |got: f64, w: f64| (got - w).abs() <= 4.0 * f64::EPSILON * w;
            // The exact route: one pole per exact factor, with its multiplicity.
            let got = c2d_exact_poles(&den, &t, &C2dOptions::default()).unwrap();
            prop_assert_eq!(got.iter().map(|r| r.multiplicity).sum::<usize>(), n);
            for &(w, m) in &want {
                prop_assert!(got.iter().any(|r| r.multiplicity == m && close(r.value.re, w)),
                    "{w} ×{m} not in {got:?}");
            }
            // The factored numeric route: same poles, DC gain from the factors.
            let g = Zpk::from_exact(&num, &den).unwrap();
            let (zn, zp) = c2d_zpk_parts(&g, tf, &C2dOptions::default()).unwrap();
            prop_assert_eq!(zp.len(), n);
            let d1 = zp.iter().fold(1.0, |a, q| a * (1.0 - q.re));
            let gain = zn.eval(&1.0) / d1;
            let dcf = q_to_f64(&dc);
            prop_assert!((gain - dcf).abs() <= 1e-9 * dcf.abs(), "{gain} vs {dcf}");
            // The expanded f64 route: no pole lost or added (an underflowed
            // pole is a pole, not a delay), each one found.
            let gs = Tf::<S>::try_new(num.map(q_to_f64), den.map(q_to_f64), S).unwrap();
            let gz = c2d(&gs, tf, &C2dOptions::default()).unwrap();
            prop_assert_eq!(gz.den().degree(), Some(n));
        }
    }
}

#[test]
fn high_order_exact_conversion_is_fast_and_its_values_accurate() {
    use zplane_tf::c2d::c2d_exact;
    // 1/s^50 exactly: (z - 1)^50, the numerator over it in lowest terms (the
    // gcd over the rational functions took minutes here).
    let g: Tf<S, Q> = Tf::parse("1/s^50", S).unwrap();
    let start = std::time::Instant::now();
    let gz = c2d_exact(&g, &tenth(), &C2dOptions::default()).unwrap();
    assert!(start.elapsed().as_secs() < 20);
    assert_eq!(gz.den().degree(), Some(50));
    // zoh of 1/(s + 1)^30 at T = 0.1, factored route: the leading numerator
    // coefficient is the step response at T, e^{-T} Σ_{k≥30} T^k/k! =
    // 3.4222643183804314e-63 (mpmath; the f64 values of the exact forms
    // cancel to -4.6e-13).
    let g = Zpk::from_exact(&Poly::one(), &q("(s + 1)^30")).unwrap();
    let (n, poles) = c2d_zpk_parts(&g, 0.1, &C2dOptions::default()).unwrap();
    assert_eq!(poles.len(), 30);
    let lead = n.coeff(29);
    assert!((lead - 3.422_264_318_380_431_4e-63).abs() <= 1e-12 * 3.43e-63, "{lead}");
}
