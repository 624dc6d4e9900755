//! Partial fractions: textbook residues, repeated poles, reconstruction.

use num_complex::Complex64;
use proptest::prelude::*;
use zplane_poly::{Poly, PolyError, Q, partial_fractions, partial_fractions_exact};

fn q(s: &str) -> Poly<Q> {
    s.parse().unwrap()
}

/// Golden `002.4.4.1.y`: Y(z)/z = 2(1 - e^{-0.1})/((z - 1)(z - e^{-0.1}))
/// gives K1 = 2 at z = 1 and K2 = -2 at z = e^{-0.1}. (The seed prints K1 = 1,
/// K2 = -1; it drops the gain K = 2.)
#[test]
fn example_4_4_1_residues() {
    let e = (-0.1f64).exp();
    let num = Poly::constant(2.0 * (1.0 - e));
    let den = Poly::from_roots(&[1.0, e]);
    let pf = partial_fractions(&num, &den).unwrap();
    assert_eq!(pf.terms.len(), 2);
    assert!((pf.terms[0].coeffs[0].re - 2.0).abs() < 1e-6);
    assert!((pf.terms[1].coeffs[0].re + 2.0).abs() < 1e-6);
}

/// Golden `002.4.4.2.y`: K1 = 0.4, K2 = -4, K3 = 4 for a double pole at 1.
#[test]
fn example_4_4_2_residues_double_pole() {
    let e = (-0.1f64).exp();
    let (b1, b0) = (2.0 * (2.0 * e - 1.8), 2.0 * (2.0 - 2.2 * e));
    let pf = partial_fractions(&Poly::from_descending([b1, b0]), &Poly::from_roots(&[1.0, 1.0, e]))
        .unwrap();
    assert_eq!(pf.terms[0].multiplicity, 2);
    let k = [pf.terms[0].coeffs[1].re, pf.terms[0].coeffs[0].re, pf.terms[1].coeffs[0].re];
    for (got, want) in k.iter().zip([0.4, -4.0, 4.0]) {
        assert!((got - want).abs() <= 1e-6 * want.abs(), "{got} vs {want}");
    }
}

#[test]
fn exact_repeated_rational_poles() {
    // 1/((z - 1/2)^3 (z + 1)): hand computation by the cover-up rule and
    // Taylor series: A3 = 1/(3/2) = 2/3 at z = 1/2; at z = -1, 1/(-3/2)^3 = -8/27.
    let n = q("1");
    let d = q("(z - 1/2)^3 (z + 1)");
    let pf = partial_fractions_exact(&n, &d).unwrap();
    assert!(pf.rest.is_none());
    assert_eq!(pf.terms.len(), 2);
    assert_eq!(pf.terms[0].pole, "-1".parse().unwrap());
    assert_eq!(pf.terms[0].coeffs, vec!["-8/27".parse::<Q>().unwrap()]);
    assert_eq!(pf.terms[1].coeffs[2], "2/3".parse::<Q>().unwrap());
    // Exact reconstruction at rational points.
    for x in ["0", "2", "-3/7", "5/11"] {
        let x: Q = x.parse().unwrap();
        assert_eq!(pf.eval(&x), n.eval(&x) / d.eval(&x));
    }
}

#[test]
fn improper_gives_polynomial_part_and_irrational_rest() {
    // (z^4 + 1)/((z - 1)^2 (z^2 + z + 1)): polynomial part 1, exact terms at
    // z = 1, and an exact proper rest over z^2 + z + 1.
    let n = q("z^4 + 1");
    let d = q("(z - 1)^2 (z^2 + z + 1)");
    let ex = partial_fractions_exact(&n, &d).unwrap();
    assert_eq!(ex.polynomial, q("1"));
    let (s, r) = ex.rest.clone().unwrap();
    assert_eq!(r, q("z^2 + z + 1"));
    assert!(s.degree().unwrap() < 2);
    for x in ["0", "3", "-1/2", "7/3"] {
        let x: Q = x.parse().unwrap();
        assert_eq!(ex.eval(&x), n.eval(&x) / d.eval(&x));
    }
    let pf = partial_fractions(&n, &d).unwrap();
    assert!(pf.exact.is_some());
    assert_eq!(pf.terms.len(), 3);
    for x in [Complex64::new(0.3, 0.7), Complex64::new(-2.0, 0.1)] {
        let want = n.eval_complex(x) / d.eval_complex(x);
        assert!((pf.eval(x) - want).norm() < 1e-12 * want.norm());
    }
}

#[test]
fn bad_input() {
    assert_eq!(partial_fractions(&q("1"), &Poly::zero()), Err(PolyError::DivisionByZero));
    let nan = Poly::from_descending([1.0, f64::NAN]);
    assert_eq!(
        partial_fractions(&nan, &Poly::from_descending([1.0, 2.0])),
        Err(PolyError::NotFinite)
    );
    assert_eq!(partial_fractions(&Poly::from_descending([1.0]), &nan), Err(PolyError::NotFinite));
}

/// `Σ |A_j / (x - p)^j|`: what evaluating the expansion in floating point
/// can lose is a few units of rounding of this sum (the terms are each
/// accurate to rounding; their sum may cancel).
fn term_magnitude(pf: &zplane_poly::PartialFractions, x: Complex64) -> f64 {
    let mut mag = pf.polynomial.eval_complex(x).norm();
    for t in &pf.terms {
        let mut dp = Complex64::new(1.0, 0.0);
        for a in &t.coeffs {
            dp *= x - t.pole;
            mag += (a / dp).norm();
        }
    }
    mag
}

/// The case that once missed 1e-9 (relative): triple poles at -1/2 and
/// -2/3 and the quadratic z^2 - z - 1 (a root at -0.618, close to both),
/// numerator -1, at x = 0.37 + 0.91i. The exact coefficients are right
/// (369792, -22464, 864 at -1/2: integers, computed exactly); the terms at
/// x are ~4e7 times larger than their sum, so any floating-point evaluation
/// of this expansion loses about ε·4e7 ≈ 1e-8 relatively. Hence tolerances
/// scale with [`term_magnitude`], not with |N/D|.
#[test]
fn two_triple_poles_cancel_by_their_condition() {
    let n = q("-1");
    let d = q("(z + 1/2)^3 (z + 2/3)^3 (z^2 - z - 1)");
    let pf = partial_fractions(&n, &d).unwrap();
    let t = &pf.terms.iter().find(|t| (t.pole.re + 0.5).abs() < 1e-15).unwrap().coeffs;
    assert_eq!(
        t,
        &[Complex64::new(369792.0, 0.0), Complex64::new(-22464.0, 0.0), Complex64::new(864.0, 0.0)]
    );
    let x = Complex64::new(0.37, 0.91);
    let want = -1.0 / ((x + 0.5).powu(3) * (x + 2.0 / 3.0).powu(3) * (x * x - x - 1.0));
    let mag = term_magnitude(&pf, x);
    assert!(mag > 1e7 * want.norm());
    assert!((pf.eval(x) - want).norm() <= 16.0 * f64::EPSILON * mag);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Random rational poles with multiplicities 1..3 and a random numerator:
    /// the exact expansion reconstructs N/D exactly, and its numeric image to
    /// 1e-12 relative or a few roundings of the terms' magnitude, at complex
    /// points away from the poles, for every multiplicity.
    #[test]
    fn reconstruction(
        poles in prop::collection::vec(((-6i64..=6), (1i64..=4), 1u32..=3), 1..4),
        num in prop::collection::vec(-9i64..=9, 1..7),
    ) {
        let mut d = Poly::<Q>::one();
        let mut seen = Vec::new();
        for &(a, b, m) in &poles {
            let p = Q::new(a.into(), b.into());
            if seen.contains(&p) { continue; }
            seen.push(p.clone());
            d *= Poly::linear_root(p).pow(m);
        }
        // One irrational quadratic factor too.
        d *= q("z^2 - z - 1");
        let n = Poly::from_ascending(num.iter().map(|&c| Q::from_integer(c.into())).collect::<Vec<_>>());
        let ex = partial_fractions_exact(&n, &d).unwrap();
        for x in ["1/7", "-13/5", "100"] {
            let x: Q = x.parse().unwrap();
            prop_assert_eq!(ex.eval(&x), n.eval(&x) / d.eval(&x));
        }
        let pf = partial_fractions(&n, &d).unwrap();
        // The reference value from the factored denominator (each factor
        // x - p accurate to rounding; Horner on the expanded, rounded D loses
        // ε Σ|d_k||x|^k / |D(x)| relatively).
        let nf = n.to_f64();
        let df = d.to_f64();
        let pf_f = partial_fractions(&nf, &df).unwrap();
        let max_m = poles.iter().map(|p| p.2).max().unwrap_or(1);
        for x in [Complex64::new(0.37, 0.91), Complex64::new(-1.3, -0.4), Complex64::new(2.2, 1.5)] {
            let mut dx = x * x - x - 1.0;
            for p in &seen {
                let m = poles.iter().find(|t| &Q::new(t.0.into(), t.1.into()) == p).map_or(1, |t| t.2);
                dx *= (x - zplane_poly::coeff::q_to_f64(p)).powu(m);
            }
            let want = nf.eval_complex(x) / dx;
            // Tolerance: 1e-12 relative, or a few units of rounding of the
            // terms' magnitude where they cancel (see
            // `two_triple_poles_cancel_by_their_condition`).
            let tol = 1e-12 * want.norm() + 64.0 * f64::EPSILON * term_magnitude(&pf, x);
            prop_assert!((pf.eval(x) - want).norm() <= tol, "exact path at {}", x);
            // The float path judges multiplicities from clusters of computed
            // roots of the rounded D; a triple pole may come out as three
            // close simple poles (about ε^(1/3) apart), whose large terms
            // cancel: checked where the poles are at most double.
            if max_m > 2 {
                continue;
            }
            let tol_f = 1e-6 * want.norm() + 64.0 * f64::EPSILON * term_magnitude(&pf_f, x);
            prop_assert!((pf_f.eval(x) - want).norm() <= tol_f, "float path at {}", x);
        }
    }
}
