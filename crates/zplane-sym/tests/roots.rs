//! Root rows of exact polynomials (`zplane_sym::roots`): one row per
//! distinct root, each with its own certified algebraic number. Values from
//! closed forms worked in the comments and from mpmath
//! (`benches/peers/root_rows_mpmath.py`, which also writes
//! `data/root_rows_z64.json`).

use num_complex::Complex64;
use serde_json::Value;
use zplane_poly::{Poly, Q};
use zplane_sym::region::ComplexAlgNum;
use zplane_sym::roots::{ALGEBRAIC_MAX_DEGREE, ExactRoot, RootKind, exact_root_rows};

fn rows(s: &str) -> Vec<ExactRoot> {
    exact_root_rows(&s.parse::<Poly<Q>>().unwrap()).unwrap()
}

fn q(s: &str) -> Q {
    s.parse::<Poly<Q>>().unwrap().coeff(0)
}

/// The row's algebraic number is a root of `p` and rounds to the row's value.
fn check_own_number(p: &str, r: &ExactRoot) {
    let a = r.algebraic().unwrap_or_else(|| panic!("{p}: {r:?} has no algebraic number"));
    assert_eq!(a.to_c64(), r.value, "{p}");
    let f = a.minimal_poly().unwrap();
    let given: Poly<Q> = p.parse().unwrap();
    let (_, rem) = given.div_rem(&f).unwrap();
    assert!(rem.is_zero(), "{p}: {f} does not divide it");
}

#[test]
fn roots_that_round_alike_keep_their_own_numbers() {
    // z^2 - 2z + 1 - 2e-40 = (z - 1)^2 - 2e-40: the roots 1 ± sqrt(2) 1e-20
    // (quadratic formula) both round to 1.0 (mpmath). Two rows, two
    // distinct numbers, the larger first, on either side of 1.
    let p = "z^2 - 2z + 1 - 2e-40";
    let r = rows(p);
    assert_eq!(r.len(), 2);
    for x in &r {
        assert_eq!(x.value, Complex64::new(1.0, 0.0));
        assert_eq!(x.multiplicity, 1);
        check_own_number(p, x);
    }
    let (a, b) = (r[0].algebraic().unwrap(), r[1].algebraic().unwrap());
    assert!(a != b);
    let (ComplexAlgNum::Real(a), ComplexAlgNum::Real(b)) = (a, b) else { panic!("not real") };
    assert!(a.cmp_rational(&q("1")).is_gt() && b.cmp_rational(&q("1")).is_lt());
    // The discriminant 2e-40 = 2 * 10^40 / 10^80 splits exactly as
    // (10^20)^2 * 2 over 10^80: the closed forms 1 ± sqrt(2)/10^20, the
    // + form for the root above 1.
    let surd = format!("sqrt(2)/1{}", "0".repeat(20));
    let t: Vec<String> = r.iter().map(|x| x.exact().unwrap()).collect();
    assert_eq!(t, [format!("1 + {surd}"), format!("1 - {surd}")]);
}

#[test]
fn a_repeated_irrational_root_is_one_row_with_its_multiplicity() {
    // (z^2 - 2)^2 (z^2 + 3)^3: ±sqrt(2) twice, ±sqrt(3) j three times;
    // sqrt(2) = 1.4142135623730951 (mpmath; the same double as
    // std's SQRT_2), sqrt(3) = 1.7320508075688772 (mpmath).
    let p = "(z^2 - 2)^2 (z^2 + 3)^3";
    let r = rows(p);
    let seen: Vec<(Complex64, usize, String)> =
        r.iter().map(|x| (x.value, x.multiplicity, x.exact().unwrap())).collect();
    let s2 = std::f64::consts::SQRT_2;
    let s3 = 1.732_050_807_568_877_2;
    assert_eq!(
        seen,
        [
            (Complex64::new(s2, 0.0), 2, "sqrt(2)".to_string()),
            (Complex64::new(0.0, s3), 3, "(sqrt(3))j".to_string()),
            (Complex64::new(0.0, -s3), 3, "-(sqrt(3))j".to_string()),
            (Complex64::new(-s2, 0.0), 2, "-sqrt(2)".to_string()),
        ]
    );
    r.iter().for_each(|x| check_own_number(p, x));
    assert_eq!(r.iter().map(|x| x.multiplicity).sum::<usize>(), 10);
}

#[test]
fn complex_algebraic_roots_are_correctly_rounded() {
    // z^3 - 2: 2^(1/3) = 1.2599210498948732 and 2^(1/3) e^(±2πj/3) =
    // -0.6299605249474366 ± 1.0911236359717214j (mpmath); no closed form.
    let p = "z^3 - 2";
    let r = rows(p);
    let want = [
        Complex64::new(1.259_921_049_894_873_2, 0.0),
        Complex64::new(-0.629_960_524_947_436_6, 1.091_123_635_971_721_4),
        Complex64::new(-0.629_960_524_947_436_6, -1.091_123_635_971_721_4),
    ];
    assert_eq!(r.iter().map(|x| x.value).collect::<Vec<_>>(), want);
    assert!(r.iter().all(|x| x.exact_expr.is_none() && x.multiplicity == 1));
    r.iter().for_each(|x| check_own_number(p, x));
    assert!(r[1].algebraic() == Some(&r[2].algebraic().unwrap().conj()));
    // z^2 - z + 1: 0.5 ± (sqrt(3)/2)j, sqrt(3)/2 = 0.8660254037844386
    // (mpmath); the + form is the root above the axis.
    let r = rows("z^2 - z + 1");
    assert_eq!(r[0].value, Complex64::new(0.5, 0.866_025_403_784_438_6));
    assert_eq!(r[0].exact().as_deref(), Some("0.5 + (sqrt(3)/2)j"));
    assert_eq!(r[1].exact().as_deref(), Some("0.5 - (sqrt(3)/2)j"));
    assert_eq!(r[1].value, r[0].value.conj());
}

#[test]
fn rational_and_quadratic_rows_of_example_4_3_11() {
    // D(z) = (z - 2)(z^2 - 0.4z + 0.2): 2, 0.2 ± 0.4j (golden
    // 002.4.3.11.poles); N(z) = z^2 - z + 0.02: 0.5 ± sqrt(23)/10.
    let r = rows("z^3 - 2.4z^2 + z - 0.4");
    assert_eq!(r[0].kind, RootKind::Rational(q("2")));
    assert_eq!(r[0].exact().as_deref(), Some("2"));
    assert_eq!(r[1].value, Complex64::new(0.2, 0.4));
    assert_eq!(r[1].exact().as_deref(), Some("0.2 + 0.4j"));
    assert_eq!(r[2].exact().as_deref(), Some("0.2 - 0.4j"));
    let r = rows("z^2 - z + 0.02");
    let t: Vec<String> = r.iter().map(|x| x.exact().unwrap()).collect();
    assert_eq!(t, ["0.5 + sqrt(23)/10", "0.5 - sqrt(23)/10"]);
}

#[test]
fn equal_rounded_reals_are_ordered_exactly() {
    // (z - 1)(z^2 - 2z + 1 - 2e-40): 1 + sqrt(2) 1e-20, 1, 1 - sqrt(2) 1e-20,
    // all 1.0 in f64; the rows are in decreasing exact order, the rational
    // one in the middle.
    let r = rows("(z - 1)(z^2 - 2z + 1 - 2e-40)");
    assert_eq!(r.len(), 3);
    assert!(r.iter().all(|x| x.value == Complex64::new(1.0, 0.0)));
    assert_eq!(r[1].kind, RootKind::Rational(q("1")));
    let one = q("1");
    let side = |x: &ExactRoot| match x.algebraic() {
        Some(ComplexAlgNum::Real(a)) => a.cmp_rational(&one),
        _ => panic!("{x:?}"),
    };
    assert!(side(&r[0]).is_gt() && side(&r[2]).is_lt());
}

#[test]
fn at_the_degree_cap_every_root_is_certified_and_above_it_none() {
    // z^64 - 2 (irreducible, Eisenstein at 2): 2^(1/64) e^(2πjk/64), each
    // part correctly rounded (mpmath, data/root_rows_z64.json).
    let n = ALGEBRAIC_MAX_DEGREE;
    let p = format!("z^{n} - 2");
    let r = rows(&p);
    assert_eq!(r.len(), n);
    let want: Vec<Value> = serde_json::from_str(include_str!("data/root_rows_z64.json")).unwrap();
    let mut want: Vec<Complex64> = want
        .iter()
        .map(|v| {
            let part = |k: &str| v[k].as_str().unwrap().parse::<f64>().unwrap();
            Complex64::new(part("re"), part("im"))
        })
        .collect();
    want.sort_by(|a, b| b.re.total_cmp(&a.re).then(b.im.total_cmp(&a.im)));
    let got: Vec<Complex64> = r.iter().map(|x| x.value).collect();
    assert_eq!(got, want);
    assert!(r.iter().all(|x| matches!(x.kind, RootKind::Algebraic(_)) && x.multiplicity == 1));
    // One degree more: numeric rows, no algebraic description, still all
    // roots, of modulus 2^(1/65) = 1.0107208637713760 (mpmath).
    let r = rows(&format!("z^{} - 2", n + 1));
    assert_eq!(r.len(), n + 1);
    assert!(r.iter().all(|x| x.kind == RootKind::Numeric && x.algebraic().is_none()));
    let m = 2f64.powf(1.0 / 65.0);
    assert!(r.iter().all(|x| (x.value.norm() - m).abs() < 1e-14));
}

#[test]
fn no_rows_for_a_constant() {
    assert!(rows("3").is_empty());
}
