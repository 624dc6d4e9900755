//! Exact real-root isolation and unit-disk counts, checked against
//! polynomials built from known roots and against numeric roots.

use std::cmp::Ordering;

use proptest::prelude::*;
use zplane_poly::{Poly, Q};

fn q(s: &str) -> Poly<Q> {
    s.parse().unwrap()
}

/// Roots inside, on and outside the unit circle.
type Counts = (usize, usize, usize);

/// A factor with known roots: (text, real roots with their f64 values,
/// counts of the factor's roots).
const FACTORS: &[(&str, &[f64], Counts)] = &[
    ("z - 1", &[1.0], (0, 1, 0)),
    ("z + 1", &[-1.0], (0, 1, 0)),
    ("z - 1/2", &[0.5], (1, 0, 0)),
    ("z + 1/2", &[-0.5], (1, 0, 0)),
    ("z - 3/2", &[1.5], (0, 0, 1)),
    ("z + 2", &[-2.0], (0, 0, 1)),
    ("z^2 + 1", &[], (0, 2, 0)),         // ±i
    ("z^2 - z + 1/2", &[], (2, 0, 0)),   // (1 ± i)/2
    ("z^2 - 6/5 z + 1", &[], (0, 2, 0)), // (3 ± 4i)/5, on the circle
    ("z^2 - 2z + 5/4", &[], (0, 0, 2)),  // 1 ± j/2 (Example 4.5.2)
    ("z^2 + 1/4", &[], (2, 0, 0)),       // ±i/2
    ("z^2 - 2", &[-std::f64::consts::SQRT_2, std::f64::consts::SQRT_2], (0, 0, 2)),
    ("z^2 - 1/3", &[-0.5773502691896258, 0.5773502691896258], (2, 0, 0)),
];

fn build(choice: &[(usize, u32)], scale: i64) -> (Poly<Q>, Vec<(f64, usize)>, Counts) {
    let mut p = Poly::constant(Q::from_integer(scale.into()));
    let mut real: Vec<(f64, usize)> = Vec::new();
    let mut counts = (0, 0, 0);
    for &(i, m) in choice {
        let (s, r, c) = FACTORS[i];
        p *= q(s).pow(m);
        for &x in r {
            match real.iter_mut().find(|(y, _)| (y - x).abs() < 1e-12) {
                Some(e) => e.1 += m as usize,
                None => real.push((x, m as usize)),
            }
        }
        counts.0 += c.0 * m as usize;
        counts.1 += c.1 * m as usize;
        counts.2 += c.2 * m as usize;
    }
    real.sort_by(|a, b| a.0.total_cmp(&b.0));
    (p, real, counts)
}

fn sign_at(p: &Poly<Q>, x: &Q) -> Ordering {
    p.eval(x).cmp(&Q::from_integer(0.into()))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn isolation_and_unit_disk_match_known_roots(
        choice in prop::collection::vec((0..FACTORS.len(), 1u32..=3), 1..5),
        scale in prop_oneof![Just(1i64), Just(-3), Just(7)],
    ) {
        let (p, real, counts) = build(&choice, scale);
        // Unit-disk counts: exact, with multiplicity, as constructed.
        let c = p.count_roots_in_unit_disk();
        prop_assert_eq!((c.inside, c.on, c.outside), counts);
        // ... and as the moduli of the numeric roots say (no root is near the
        // circle but those exactly on it, so a 1e-6 band decides).
        let roots = p.roots().unwrap();
        let (mut i, mut o, mut u) = (0, 0, 0);
        for r in &roots {
            let m = r.value.norm();
            if (m - 1.0).abs() < 1e-6 { o += r.multiplicity } else if m < 1.0 { i += r.multiplicity } else { u += r.multiplicity }
        }
        prop_assert_eq!((i, o, u), counts);

        let iv = p.isolate_real_roots();
        // One interval per distinct real root, with the right multiplicity and place.
        prop_assert_eq!(iv.len(), real.len());
        let numeric_real: usize = roots.iter().filter(|r| r.value.im == 0.0).map(|r| r.multiplicity).sum();
        prop_assert_eq!(iv.iter().map(|r| r.multiplicity()).sum::<usize>(), numeric_real);
        for (r, (x, m)) in iv.iter().zip(&real) {
            prop_assert_eq!(r.multiplicity(), *m);
            prop_assert!((r.to_f64() - x).abs() < 1e-12, "{} vs {}", r, x);
            // Exactly one root inside: an exact root, or a sign change of the
            // square-free factor at the ends, with the factor dividing p.
            let f = r.factor();
            prop_assert!(p.div_rem(&f).unwrap().1.is_zero());
            if r.is_exact() {
                prop_assert!(p.eval(r.lo()) == Q::from_integer(0.into()));
            } else {
                prop_assert_eq!(sign_at(&f, r.lo()), sign_at(&f, r.hi()).reverse());
                prop_assert!(sign_at(&f, r.lo()) != Ordering::Equal);
            }
        }
        // Disjoint and ascending.
        for w in iv.windows(2) {
            prop_assert!(w[0].hi() <= w[1].lo(), "{} and {} overlap", w[0], w[1]);
        }
    }
}

#[test]
fn refine_narrows_and_keeps_the_root() {
    let p = q("(z^2 - 2)(z - 1/3)^2");
    let mut iv = p.isolate_real_roots();
    assert_eq!(iv.len(), 3);
    let w: Q = "1/1000000000000".parse().unwrap();
    for r in &mut iv {
        r.refine(&w);
        assert!(r.is_exact() || r.width() <= w);
    }
    // The rational root 1/3 is not dyadic, so bisection never hits it; the
    // interval narrows around it instead.
    assert!(iv[1].contains(&"1/3".parse().unwrap()));
    assert_eq!(iv[1].multiplicity(), 2);
    assert!((iv[2].to_f64() - std::f64::consts::SQRT_2).abs() < 1e-15);
}

#[test]
fn constants_have_no_roots() {
    assert!(q("3").isolate_real_roots().is_empty());
    assert!(Poly::<Q>::zero().isolate_real_roots().is_empty());
    assert_eq!(q("3").count_roots_in_unit_disk(), Default::default());
}

#[test]
fn unit_disk_example_4_3_11() {
    // Golden 002.4.3.11.poles: 2 outside, 0.2 ± 0.4j (|.| = 0.447) inside.
    let c = q("z^3 - 2.4z^2 + z - 0.4").count_roots_in_unit_disk();
    assert_eq!(c.to_string(), "2 inside, 0 on, 1 outside the unit circle");
    // Golden 002.4.3.11.zeros: 0.979583 and 0.020417, both inside.
    assert_eq!(q("z^2 - z + 0.02").count_roots_in_unit_disk().inside, 2);
}
