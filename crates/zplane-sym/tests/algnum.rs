//! Real algebraic numbers against 60-digit evaluation: 1,000 pairs of real
//! roots of products of small factors (`benches/peers/algnum_pairs_mpmath.py`
//! writes the data from mpmath's `polyroots` at 60 digits), many of them
//! the same number given by different polynomials.

use std::cmp::Ordering;
use std::collections::hash_map::DefaultHasher;
use std::hash::{Hash, Hasher};

use num_bigint::BigInt;
use serde_json::Value;
use zplane_poly::{Poly, Q};
use zplane_sym::region::AlgNum;

fn poly(v: &Value) -> Poly<Q> {
    Poly::from_ascending(
        v.as_array()
            .unwrap()
            .iter()
            .map(|x| Q::from_integer(BigInt::from(x.as_i64().unwrap())))
            .collect::<Vec<_>>(),
    )
}

fn hash(a: &AlgNum) -> u64 {
    let mut h = DefaultHasher::new();
    a.hash(&mut h);
    h.finish()
}

#[test]
fn order_and_equality_agree_with_60_digit_values() {
    let pairs: Vec<Value> = serde_json::from_str(include_str!("data/algnum_pairs.json")).unwrap();
    assert_eq!(pairs.len(), 1000);
    let mut equal_from_different_polys = 0;
    for (k, pr) in pairs.iter().enumerate() {
        let (pa, pb) = (poly(&pr["a"]), poly(&pr["b"]));
        let a = AlgNum::real_roots(&pa)[pr["i"].as_u64().unwrap() as usize].clone();
        let b = AlgNum::real_roots(&pb)[pr["j"].as_u64().unwrap() as usize].clone();
        let want = match pr["cmp"].as_i64().unwrap() {
            -1 => Ordering::Less,
            0 => Ordering::Equal,
            _ => Ordering::Greater,
        };
        assert_eq!(a.cmp_exact(&b), want, "pair {k}: {a} vs {b}");
        assert_eq!(a == b, want == Ordering::Equal, "pair {k}");
        if want == Ordering::Equal {
            assert_eq!(hash(&a), hash(&b), "pair {k}: equal numbers hash alike");
            if pa != pb {
                equal_from_different_polys += 1;
            }
        }
        let v: f64 = pr["a_value"].as_str().unwrap().parse().unwrap();
        assert!(
            (a.to_f64() - v).abs() <= f64::EPSILON * v.abs(),
            "pair {k}: {} vs {v}",
            a.to_f64()
        );
    }
    assert!(equal_from_different_polys >= 20);
}

#[test]
fn closed_forms_use_the_minimal_polynomial() {
    // sqrt(20) = 2 sqrt(5), as a root of x^4 - 400 = (x^2 - 20)(x^2 + 20).
    let r = AlgNum::real_roots(&"z^4 - 400".parse().unwrap());
    assert_eq!(r.len(), 2);
    assert_eq!(r[1].to_string(), "2 sqrt(5)");
    assert_eq!(r[0].to_string(), "-2 sqrt(5)");
    // The region end of the exact-algebra issue: x^4 - 2x^2 - 15 has the
    // real roots ±sqrt(5) only.
    let r = AlgNum::real_roots(&"z^4 - 2z^2 - 15".parse().unwrap());
    let s: Vec<String> = r.iter().map(ToString::to_string).collect();
    assert_eq!(s, ["-sqrt(5)", "sqrt(5)"]);
    // A cubic end stays a root with its interval and value.
    let r = AlgNum::real_roots(&"z^3 - 2".parse().unwrap());
    assert!(r[0].to_string().starts_with("root of x^3 - 2 in ("), "{}", r[0]);
}

#[test]
fn regions_are_equal_when_their_ends_are_equal_numbers() {
    // |K| < sqrt(3)/2 twice: once from 3 - 4K^2 > 0, once from a product
    // whose quartic end has the factor 4x^2 - 3 (worked by hand: 11 - 4K^2 > 0
    // there, so the product's sign is that of 3 - 4K^2).
    use zplane_sym::parse_ratfn;
    use zplane_sym::region::{Condition, Rel, solve_region};
    let k = |s: &str| parse_ratfn(s, &["K"]).unwrap();
    let a = solve_region(&[Condition::new(k("3 - 4K^2"), Rel::Gt)]).unwrap();
    let b = solve_region(&[
        Condition::new(k("(3 - 4K^2)(11 - 4K^2)"), Rel::Gt),
        Condition::new(k("11 - 4K^2"), Rel::Gt),
    ])
    .unwrap();
    assert_eq!(a, b);
    assert_ne!(a, solve_region(&[Condition::new(k("3 - 4K^2"), Rel::Ge)]).unwrap());
}
