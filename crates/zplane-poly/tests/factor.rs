//! Factorization over Q: against SymPy's `factor_list` on 200 generated
//! products (`benches/peers/factor_sympy_cases.py` writes the data file),
//! the Swinnerton-Dyer polynomials, cyclotomic products (whose factors are
//! known in closed form: `x^n - 1 = ∏_{d | n} Φ_d`), and properties.

use num_bigint::BigInt;
use proptest::prelude::*;
use serde_json::Value;
use zplane_poly::{Poly, Q};

fn int_poly(v: &Value) -> Poly<Q> {
    let c: Vec<Q> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|x| Q::from_integer(x.to_string().parse::<BigInt>().unwrap()))
        .collect();
    Poly::from_ascending(c)
}

fn data() -> Value {
    serde_json::from_str(include_str!("data/factor_sympy.json")).unwrap()
}

#[test]
fn agrees_with_sympy_on_200_products() {
    let d = data();
    let cases = d["products"].as_array().unwrap();
    assert_eq!(cases.len(), 200);
    for (i, case) in cases.iter().enumerate() {
        let mut p = Poly::constant(Q::from_integer(1.into()));
        for g in case["generators"].as_array().unwrap() {
            p = &p * &int_poly(g);
        }
        let f = p.factor();
        let want_content: Q = case["content"].as_str().unwrap().parse().unwrap();
        let want: Vec<(Poly<Q>, usize)> = case["factors"]
            .as_array()
            .unwrap()
            .iter()
            .map(|t| (int_poly(&t[0]), t[1].as_u64().unwrap() as usize))
            .collect();
        assert_eq!(f.content, want_content, "case {i}: content of {p}");
        assert_eq!(f.factors, want, "case {i}: factors of {p}");
        assert_eq!(f.expand(), p, "case {i}");
    }
}

#[test]
fn swinnerton_dyer_polynomials_are_irreducible() {
    // S_n has degree 2^n and splits into factors of degree <= 2 modulo every
    // prime: the hard case for recombination.
    let d = data();
    for s in d["swinnerton_dyer"].as_array().unwrap() {
        let p = int_poly(&s["poly"]);
        let f = p.factor();
        assert_eq!(f.factors.len(), 1, "{}", s["name"]);
        assert_eq!(f.factors[0], (p.clone(), 1), "{}", s["name"]);
        assert!(p.is_irreducible());
    }
    // A product of two of them splits into exactly those two.
    let s3 = int_poly(&d["swinnerton_dyer"][2]["poly"]);
    let s4 = int_poly(&d["swinnerton_dyer"][3]["poly"]);
    let f = (&s3 * &s4).factor();
    assert_eq!(f.factors, vec![(s3, 1), (s4, 1)]);
}

/// Euler's totient.
fn phi(n: u64) -> u64 {
    (1..=n).filter(|k| num_integer::Integer::gcd(k, &n) == 1).count() as u64
}

#[test]
fn x_to_the_n_minus_one_is_the_product_of_its_cyclotomic_factors() {
    // x^n - 1 = ∏_{d | n} Φ_d(x): one irreducible factor of degree φ(d) per
    // divisor d (Φ_105 is the first with a coefficient -2).
    for n in [6u64, 12, 30, 60, 105, 1000] {
        let p: Poly<Q> = format!("z^{n} - 1").parse().unwrap();
        let f = p.factor();
        let mut got: Vec<u64> = f
            .factors
            .iter()
            .map(|(g, m)| {
                assert_eq!(*m, 1);
                g.degree().unwrap() as u64
            })
            .collect();
        let mut want: Vec<u64> = (1..=n).filter(|d| n % d == 0).map(phi).collect();
        got.sort_unstable();
        want.sort_unstable();
        assert_eq!(got, want, "x^{n} - 1");
        assert_eq!(f.expand(), p);
    }
}

#[test]
fn z_to_the_n_plus_one_is_the_product_of_the_cyclotomic_factors_of_2n_not_n() {
    // z^n + 1 = (z^2n - 1)/(z^n - 1) = ∏_{d | 2n, d ∤ n} Φ_d.
    for n in [1u64, 4, 15, 360] {
        let p: Poly<Q> = format!("z^{n} + 1").parse().unwrap();
        let f = p.factor();
        let mut got: Vec<u64> = f.factors.iter().map(|(g, _)| g.degree().unwrap() as u64).collect();
        let mut want: Vec<u64> =
            (1..=2 * n).filter(|d| (2 * n) % d == 0 && n % d != 0).map(phi).collect();
        got.sort_unstable();
        want.sort_unstable();
        assert_eq!(got, want, "z^{n} + 1");
        assert_eq!(f.expand(), p);
        // The same through the general algorithm: each factor irreducible.
        if n <= 15 {
            for (g, _) in &f.factors {
                assert_eq!(g.factor().factors.len(), 1);
            }
        }
    }
}

#[test]
fn binomials_by_capelli() {
    // Irreducible by Capelli's theorem (c = 1/2, 3, -2 are no p-th powers,
    // and not -4 t^4); the reducible ones split as worked by hand.
    for p in ["2z^1000 - 1", "z^12 - 3", "z^9 + 2", "z^6 + 27/8 - 27/8 + 5"] {
        let f: Poly<Q> = p.parse().unwrap();
        assert!(f.is_irreducible(), "{p}");
    }
    let f: Poly<Q> = "z^4 + 4".parse().unwrap(); // c = -4 = -4·1^4
    assert_eq!(f.factor().factors.len(), 2);
    let f: Poly<Q> = "z^6 - 8".parse().unwrap(); // c = 8 = 2^3: (z^2 - 2)(z^4 + 2z^2 + 4)
    assert_eq!(f.factor().to_string(), "(z^2 - 2)(z^4 + 2z^2 + 4)");
    let f: Poly<Q> = "z^4 - 9/4".parse().unwrap(); // (z^2 - 3/2)(z^2 + 3/2)
    assert_eq!(f.factor().to_string(), "0.25(2z^2 - 3)(2z^2 + 3)");
}

#[test]
fn the_issue_reproducers_factor() {
    // Worked by hand: (x^2 - 5)(x^2 + 3) = x^4 - 2x^2 - 15.
    let p: Poly<Q> = "z^4 - 2z^2 - 15".parse().unwrap();
    assert_eq!(p.factor().to_string(), "(z^2 - 5)(z^2 + 3)");
    // Rational content and repeated factors: (2z - 1)^3 (z^2 + 1) / 8 * 3.
    let p: Poly<Q> = "3/8 (2z - 1)^3 (z^2 + 1) z^2".parse().unwrap();
    let f = p.factor();
    assert_eq!(f.to_string(), "0.375z^2(2z - 1)^3(z^2 + 1)");
    assert_eq!(f.expand(), p);
    // x^4 + 4 = (x^2 - 2x + 2)(x^2 + 2x + 2) (Sophie Germain's identity).
    let p: Poly<Q> = "z^4 + 4".parse().unwrap();
    assert_eq!(p.factor().to_string(), "(z^2 - 2z + 2)(z^2 + 2z + 2)");
    // Constants and zero.
    let c: Poly<Q> = "-7/2".parse().unwrap();
    assert_eq!(c.factor().to_string(), "-3.5");
    assert!(c.factor().factors.is_empty());
    assert!(!c.is_irreducible());
}

#[test]
fn a_hundred_rational_roots() {
    // ∏_{k=1}^{100} (z - k/(k+1)) has exactly these 100 linear factors,
    // (k+1) z - k.
    let mut p = Poly::constant(Q::from_integer(1.into()));
    for k in 1..=100i64 {
        p = &p
            * &Poly::from_ascending(vec![
                Q::from_integer((-k).into()),
                Q::from_integer((k + 1).into()),
            ]);
    }
    let f = p.factor();
    assert_eq!(f.factors.len(), 100);
    assert!(f.factors.iter().all(|(g, m)| g.degree() == Some(1) && *m == 1));
    assert_eq!(f.expand(), p);
}

fn small_factor() -> impl Strategy<Value = Vec<i64>> {
    (1usize..5).prop_flat_map(|d| {
        prop::collection::vec(-6i64..=6, d + 1)
            .prop_filter("non-zero ends", |c| c[0] != 0 && *c.last().unwrap() != 0)
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    /// The factors multiply back to the input, each is irreducible (its own
    /// factorization is itself) and primitive with a positive leading
    /// coefficient, and no factor is repeated.
    #[test]
    fn factors_multiply_back(gens in prop::collection::vec(small_factor(), 1..8), rep in 0usize..3) {
        let mut p = Poly::constant(Q::from_integer(1.into()));
        for g in &gens {
            p = &p * &Poly::from_ascending(g.iter().map(|&c| Q::from_integer(c.into())).collect::<Vec<_>>());
        }
        for _ in 0..rep {
            p = &p * &Poly::from_ascending(gens[0].iter().map(|&c| Q::from_integer(c.into())).collect::<Vec<_>>());
        }
        let f = p.factor();
        prop_assert_eq!(f.expand(), p.clone());
        let gen_count: usize = gens.len() + rep;
        prop_assert!(f.count() >= gen_count);
        for (i, (g, _)) in f.factors.iter().enumerate() {
            prop_assert!(g.leading_coeff() > Q::from_integer(0.into()));
            prop_assert!(g.coeffs().iter().all(|c| c.is_integer()));
            let again = g.factor();
            prop_assert_eq!(again.factors.len(), 1);
            for h in &f.factors[i + 1..] {
                prop_assert!(h.0 != *g);
            }
        }
    }
}

#[test]
fn exact_roots_come_from_the_irreducible_factors() {
    // z^4 - 2z^2 - 15 = (z^2 - 5)(z^2 + 3): roots ±sqrt(5) and ±j sqrt(3)
    // (closed forms worked by hand); the imaginary pair has real part
    // exactly 0, not a rounding residue.
    let p: Poly<Q> = "z^4 - 2z^2 - 15".parse().unwrap();
    let e = p.exact_roots();
    assert!(e.rational.is_empty());
    assert_eq!(e.factors.len(), 2);
    assert_eq!(e.factors[0].poly.to_string(), "z^2 - 5");
    assert_eq!(e.factors[1].poly.to_string(), "z^2 + 3");
    let s5 = 5f64.sqrt();
    let r0 = &e.factors[0].roots;
    assert!((r0[0].re - s5).abs() <= f64::EPSILON * s5 && r0[0].im == 0.0);
    assert!((r0[1].re + s5).abs() <= f64::EPSILON * s5 && r0[1].im == 0.0);
    let s3 = 3f64.sqrt();
    for r in &e.factors[1].roots {
        assert_eq!(r.re.to_bits(), 0, "real part exactly +0");
        assert!((r.im.abs() - s3).abs() <= f64::EPSILON * s3);
    }
    // An even quartic, irreducible: z^4 + 3 has the roots 3^(1/4) e^{±jπ/4},
    // e^{±3jπ/4}, symmetric to the last bit.
    let e = "z^4 + 3".parse::<Poly<Q>>().unwrap().exact_roots();
    let r = &e.factors[0].roots;
    let a = 3f64.powf(0.25) / 2f64.sqrt();
    for z in r {
        assert!(
            (z.re.abs() - a).abs() < 4.0 * f64::EPSILON
                && (z.im.abs() - a).abs() < 4.0 * f64::EPSILON
        );
    }
}

#[test]
fn rational_roots_at_degree_100_come_exactly_from_linear_factors() {
    // ∏_{k=1}^{100} (z - k/7): every root rational, each simple.
    let mut p = Poly::constant(Q::from_integer(1.into()));
    for k in 1..=100i64 {
        p = &p * &Poly::linear_root(Q::new(k.into(), 7.into()));
    }
    let e = p.exact_roots();
    assert!(e.factors.is_empty());
    let want: Vec<(Q, usize)> = (1..=100i64).map(|k| (Q::new(k.into(), 7.into()), 1)).collect();
    assert_eq!(e.rational, want);
    // And with multiplicities: (z - 1/2)^3 (z + 2)^2 (z^2 + 1).
    let p: Poly<Q> = "(z - 1/2)^3 (z + 2)^2 (z^2 + 1)".parse().unwrap();
    let e = p.exact_roots();
    assert_eq!(
        e.rational,
        vec![(Q::from_integer((-2).into()), 2), (Q::new(1.into(), 2.into()), 3)]
    );
    assert_eq!(e.factors[0].multiplicity, 1);
}

#[test]
fn real_roots_of_irreducible_factors_are_correctly_rounded() {
    // Correctly rounded values from 50-digit mpmath (polyroots, cbrt):
    // x^3 - 2, x^3 - 3x + 1 (three real roots), x^6 - x - 1 (two real roots).
    let cases: [(&str, &[f64]); 3] = [
        ("z^3 - 2", &[1.259_921_049_894_873_2]),
        (
            "z^3 - 3z + 1",
            &[1.532_088_886_237_956, 0.347_296_355_333_860_7, -1.879_385_241_571_816_9],
        ),
        ("z^6 - z - 1", &[1.134_724_138_401_519_4, -0.778_089_598_678_601_1]),
    ];
    for (p, want) in cases {
        let e = p.parse::<Poly<Q>>().unwrap().exact_roots();
        let mut got: Vec<f64> =
            e.factors[0].roots.iter().filter(|r| r.im == 0.0).map(|r| r.re).collect();
        got.sort_by(|a, b| b.total_cmp(a));
        let got: Vec<u64> = got.iter().map(|x| x.to_bits()).collect();
        let want: Vec<u64> = want.iter().map(|x| x.to_bits()).collect();
        assert_eq!(got, want, "{p}");
    }
}
