//! The JSON shapes of the command-line contract (polynomial, complex number,
//! transfer function), parsed back and checked field by field.

use serde_json::{Value, json};

use crate::zplane_json;

/// A polynomial object: `var`, `coeffs` highest power first, `exact` strings.
fn assert_poly(v: &Value, var: &str, exact: &[&str]) {
    assert_eq!(v["var"], var, "{v}");
    let e: Vec<&str> = v["exact"].as_array().unwrap().iter().map(|s| s.as_str().unwrap()).collect();
    assert_eq!(e, exact, "{v}");
    let c = v["coeffs"].as_array().unwrap();
    assert_eq!(c.len(), exact.len());
    assert!(c.iter().all(Value::is_f64), "{v}");
}

#[test]
fn tf_is_reduced_with_a_monic_denominator() {
    // (z^2 - 1)/(2z^2 - 2.8z + 0.8) = (z - 1)(z + 1) / (2 (z - 1)(z - 0.4)):
    // the common factor z - 1 cancels exactly, then the denominator is made monic.
    let v = zplane_json(&["tf", "(z^2 - 1)/(2z^2 - 2.8z + 0.8)", "--T", "0.1"]);
    assert_eq!(v["domain"], "z");
    assert_eq!(v["T"], json!(0.1));
    assert_eq!(v["w_scale"], Value::Null);
    assert_poly(&v["num"], "z", &["0.5", "0.5"]);
    assert_poly(&v["den"], "z", &["1", "-0.4"]);
    assert_eq!(v["gain"], json!(0.5));
    assert_eq!(v["text"], "(0.5z + 0.5)/(z - 0.4)");
    assert_eq!(v["latex"], r"\frac{0.5 z + 0.5}{z - 0.4}");
}

#[test]
fn tf_in_w_has_a_scale() {
    // Tustin with T = 0.0002 s (seed 001): w_scale = 2/T = 10000.
    let v = zplane_json(&["tf", "(1 - w/10000)/(1 + w/635.51)", "--T", "0.0002"]);
    assert_eq!(v["domain"], "w");
    assert_eq!(v["w_scale"], json!(10000.0));
    let v = zplane_json(&["tf", "1/(w + 1)"]);
    assert_eq!((v["T"].clone(), v["w_scale"].clone()), (Value::Null, json!(1.0)));
}

#[test]
fn tf_leading_zeros_never_appear() {
    // 0z^2 + z: the zero term is not a coefficient.
    let v = zplane_json(&["tf", "(0z^2 + z)/(z - 0.5)"]);
    assert_poly(&v["num"], "z", &["1", "0"]);
    let v = zplane_json(&["tf", "(z - z)/(z - 0.5)"]);
    assert_poly(&v["num"], "z", &[]);
    assert_poly(&v["den"], "z", &["1"]);
}

#[test]
fn tf_zeros_and_poles_are_complex_lists() {
    // Example 4.3.11 (golden 002.4.3.11.*): poles 2, 0.2 ± 0.4j; zeros
    // 0.9795831523 and 0.02041684767 (the seed prints 0.1 ± 0.1j, wrong).
    let v = zplane_json(&["tf", "(z^2 - z + 0.02)/(z^3 - 2.4z^2 + z - 0.4)"]);
    let pairs = |key: &str| -> Vec<(f64, f64)> {
        v[key]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| (c["re"].as_f64().unwrap(), c["im"].as_f64().unwrap()))
            .collect()
    };
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-6 * b.abs().max(1.0);
    let poles = pairs("poles");
    let want = [(2.0, 0.0), (0.2, 0.4), (0.2, -0.4)];
    assert_eq!(poles.len(), 3);
    for ((re, im), (wr, wi)) in poles.iter().zip(want) {
        assert!(close(*re, wr) && close(*im, wi), "{poles:?}");
    }
    let zeros = pairs("zeros");
    assert_eq!(zeros.len(), 2);
    assert!(close(zeros[0].0, 0.9795831523) && zeros[0].1 == 0.0, "{zeros:?}");
    assert!(close(zeros[1].0, 0.02041684767) && zeros[1].1 == 0.0, "{zeros:?}");
    // A double pole is listed twice.
    let v = zplane_json(&["tf", "1/(z - 0.5)^2"]);
    assert_eq!(v["poles"].as_array().unwrap().len(), 2);
}

#[test]
fn roots_shape() {
    // Example 4.5.2 (golden 002.4.5.2): 1 ± j/2, |z| = sqrt(5)/2 = 1.118033989.
    let v = zplane_json(&["roots", "z^2 - 2z + 5/4"]);
    assert_poly(&v["poly"], "z", &["1", "-2", "1.25"]);
    let roots = v["roots"].as_array().unwrap();
    assert_eq!(roots.len(), 2);
    for (r, sign) in roots.iter().zip([1.0, -1.0]) {
        assert_eq!(r["re"], json!(1.0));
        assert_eq!(r["im"], json!(0.5 * sign));
        assert!((r["abs"].as_f64().unwrap() - 1.118033989).abs() < 1e-9);
        assert_eq!(r["multiplicity"], json!(1));
    }
    assert_eq!(roots[0]["exact"], "1 + 0.5j");
    assert_eq!(v["factored"], "z^2 - 2z + 1.25");
    assert_eq!(v["leading"], json!(1.0));
}

#[test]
fn roots_exact_multiplicities_and_factors() {
    // 2(z - 1/3)^2 (z + 1): exact multiplicity 2, exact root 1/3.
    let v = zplane_json(&["roots", "2(z - 1/3)^2 (z + 1)"]);
    let roots = v["roots"].as_array().unwrap();
    assert_eq!(roots.len(), 2);
    assert_eq!(
        (roots[0]["exact"].clone(), roots[0]["multiplicity"].clone()),
        (json!("1/3"), json!(2))
    );
    assert_eq!(
        (roots[1]["exact"].clone(), roots[1]["multiplicity"].clone()),
        (json!("-1"), json!(1))
    );
    assert_eq!(v["factored"], "2(z - 1/3)^2(z + 1)");
    assert_eq!(v["leading"], json!(2.0));
    let factors = v["factors"].as_array().unwrap();
    assert_eq!(factors.len(), 2);
    assert_poly(&factors[0]["factor"], "z", &["1", "1"]);
    assert_poly(&factors[1]["factor"], "z", &["1", "-1/3"]);
    assert_eq!(factors[1]["multiplicity"], json!(2));
}

#[test]
fn roots_that_are_the_same_double_keep_their_closed_forms() {
    // z^2 - 2z + 1 - 2e-40: 1 ± sqrt(2)e-20 (the quadratic formula), both
    // 1.0 as doubles (mpmath, benches/peers/square_split_sympy.py); the
    // discriminant's square part 10^-40 is taken out exactly.
    let v = zplane_json(&["roots", "z^2 - 2z + 1 - 2e-40"]);
    let roots = v["roots"].as_array().unwrap();
    let e20 = format!("1{}", "0".repeat(20));
    let exact: Vec<&str> = roots.iter().map(|r| r["exact"].as_str().unwrap()).collect();
    assert_eq!(exact, [format!("1 + sqrt(2)/{e20}"), format!("1 - sqrt(2)/{e20}")]);
    for r in roots {
        assert_eq!((r["re"].clone(), r["im"].clone()), (json!(1.0), json!(0.0)));
    }
}

#[test]
fn roots_of_a_backward_shift_polynomial() {
    // Example 4.5.1 (golden 002.4.5.1): 1 - 3/4 z^-1 + 1/8 z^-2 = 0 at z = 1/2, 1/4.
    let v = zplane_json(&["roots", "1 - 3/4z^-1 + 1/8z^-2"]);
    assert_eq!(v["given"], "1 - 0.75z^-1 + 0.125z^-2");
    let exact: Vec<&str> =
        v["roots"].as_array().unwrap().iter().map(|r| r["exact"].as_str().unwrap()).collect();
    assert_eq!(exact, ["0.5", "0.25"]);
}

#[test]
fn roots_of_a_constant() {
    let v = zplane_json(&["roots", "5"]);
    assert_eq!(v["roots"], json!([]));
    assert_eq!(v["factored"], "5");
}

#[test]
fn stability_shape_and_textbook_verdicts() {
    // Example 4.5.3 (golden 002.4.5.3.*): w-plane polynomial 4.8w^3 + 3.2w^2 + 0.8w - 0.8,
    // Routh first column [4.8, 3.2, 2, -0.8], one sign change: one root outside.
    let v = zplane_json(&["stability", "z^3 - 2.4z^2 + z - 0.4"]);
    assert_eq!(v["verdict"], "unstable");
    assert_eq!((v["outside"].clone(), v["on_boundary"].clone()), (json!(1), json!(0)));
    let tests = v["tests"].as_object().unwrap();
    assert_eq!(tests.keys().collect::<Vec<_>>(), ["jury", "raible", "routh"]);
    for (name, t) in tests {
        assert_eq!(t["verdict"], "unstable", "{name}");
        assert!(t["table"].as_array().is_some_and(|rows| !rows.is_empty()), "{name}");
        for c in t["conditions"].as_array().unwrap() {
            assert!(c["text"].is_string() && c["holds"].is_boolean(), "{name}: {c}");
        }
    }
    let first: Vec<&str> = tests["routh"]["table"]
        .as_array()
        .unwrap()
        .iter()
        .map(|row| row[0].as_str().unwrap())
        .collect();
    assert_eq!(first, ["4.8", "3.2", "2", "-0.8"]);
    // Example 4.5.1 (golden 002.4.5.1): roots 1/4 and 1/2, stable.
    let v = zplane_json(&["stability", "1 - 3/4z^-1 + 1/8z^-2"]);
    assert_eq!(v["verdict"], "stable");
    // Example 4.5.2 (golden 002.4.5.2): 1 ± j/2, |z| = 1.118 > 1, two roots outside.
    let v = zplane_json(&["stability", "z^2 - 2z + 5/4", "--test", "raible"]);
    assert_eq!((v["verdict"].clone(), v["outside"].clone()), (json!("unstable"), json!(2)));
    assert_eq!(v["tests"].as_object().unwrap().len(), 1);
}

#[test]
fn stability_boundary_cases() {
    // (z - 1)(z + 0.5): a simple root on the unit circle is marginal.
    let v = zplane_json(&["stability", "(z - 1)(z + 0.5)"]);
    assert_eq!((v["verdict"].clone(), v["on_boundary"].clone()), (json!("marginal"), json!(1)));
    // (z - 1)^2: a repeated root on the circle is unstable (CLI.md).
    let v = zplane_json(&["stability", "(z - 1)^2"]);
    assert_eq!((v["verdict"].clone(), v["on_boundary"].clone()), (json!("unstable"), json!(2)));
    // s^3 + 2s^2 + 3s + 10: Routh's first column 1, 2, -2, 10 has two sign changes.
    let v = zplane_json(&["stability", "s^3 + 2s^2 + 3s + 10"]);
    assert_eq!((v["verdict"].clone(), v["outside"].clone()), (json!("unstable"), json!(2)));
    assert_eq!(v["tests"].as_object().unwrap().keys().collect::<Vec<_>>(), ["routh"]);
}

#[test]
fn w_and_unw_round_trip_exactly() {
    // Example 4.7.1 with the seed's rounded G(z) = 0.1903/(z - 0.9048), T = 0.1 s:
    // Tustin's w_scale is 2/T = 20, and the zero of G(w) sits at w = 2/T exactly
    // (golden 002.4.7.1: exactly G(w) = 2(1 - 0.05w)/(1 + 1.000833w) with e^{-0.1}).
    let w = zplane_json(&["w", "0.1903/(z - 0.9048)", "--T", "0.1"]);
    assert_eq!((w["domain"].clone(), w["w_scale"].clone()), (json!("w"), json!(20.0)));
    assert_eq!(w["zeros"], json!([{"re": 20.0, "im": 0.0}]));
    // Back to z with the same T gives the input again, exactly.
    let text = w["text"].as_str().unwrap();
    let z = zplane_json(&["unw", text, "--T", "0.1"]);
    assert_eq!(z["domain"], "z");
    assert_poly(&z["num"], "z", &["0.1903"]);
    assert_poly(&z["den"], "z", &["1", "-0.9048"]);
    // The unit map without --T: z = (1 + w)/(1 - w), w_scale 1.
    let w = zplane_json(&["w", "1/(z - 0.5)"]);
    assert_eq!((w["T"].clone(), w["w_scale"].clone()), (Value::Null, json!(1.0)));
    assert_eq!(w["text"], "(-2/3 w + 2/3)/(w + 1/3)");
}

#[test]
fn forms_in_json() {
    let v = zplane_json(&["tf", "2(1 - 0.05w)/(1 + 1.000833w)", "--T", "0.1", "--form", "bode"]);
    assert_eq!(v["bode"]["text"], "-2 · (w/20 - 1)/(w/0.99917 + 1)");
    let v = zplane_json(&["tf", "2.700981 (z - 0.880492)/(z - 1)", "--form", "zpk"]);
    assert_eq!(v["zpk"]["text"], "2.7010 (z - 0.8805)/(z - 1)");
}

#[test]
fn stability_region_with_a_parameter() {
    // Example 4.5.4 (golden 002.4.5.4.K_range): 0 < K < 2.736/6.32 = 171/395 = 0.4329113924,
    // both ends exclusive. The seed prints 0.158 < K < 0.4349, which is wrong.
    for test in ["jury", "raible", "routh", "all"] {
        let v = zplane_json(&[
            "stability",
            "z^2 + (6.32K - 1.368)z + 0.368",
            "--param",
            "K",
            "--test",
            test,
        ]);
        assert_eq!(v["verdict"], "conditional", "{test}");
        let r = &v["region"];
        assert_eq!(r["param"], "K");
        assert_eq!(r["text"], "0 < K < 171/395");
        let i = &r["intervals"].as_array().unwrap()[..];
        assert_eq!(i.len(), 1);
        assert_eq!((i[0]["lo"].clone(), i[0]["hi"].clone()), (json!("0"), json!("171/395")));
        assert!((i[0]["hi_value"].as_f64().unwrap() - 0.4329113924).abs() < 1e-9);
        assert_eq!((i[0]["lo_open"].clone(), i[0]["hi_open"].clone()), (json!(true), json!(true)));
    }
    // Example 4.5.5 (golden 002.4.5.5.jury): 0 < K < 2.8.
    let v = zplane_json(&["stability", "z^2 + (K - 1.4)z + 0.4", "--param", "K"]);
    assert_eq!(v["region"]["text"], "0 < K < 2.8");
    for c in v["tests"]["jury"]["conditions"].as_array().unwrap() {
        assert!(c["holds"].is_null() || c["holds"] == json!(true), "{c}");
    }
}

#[test]
fn roots_that_round_alike_keep_their_own_algebraic_numbers() {
    // z^2 - 2z + 1 - 2e-40 = (z - 1)^2 - 2e-40: the roots 1 ± sqrt(2) 1e-20
    // (the quadratic formula) are distinct but both round to 1.0 in f64.
    // Each row must carry its own root, not the same one twice: the two
    // isolating intervals are disjoint and lie on either side of 1.
    let v = zplane_json(&["roots", "z^2 - 2z + 1 - 2e-40"]);
    let roots = v["roots"].as_array().unwrap();
    assert_eq!(roots.len(), 2);
    let q = |s: &Value| s.as_str().unwrap().parse::<zplane::poly::Q>().unwrap();
    let one = zplane::poly::Q::from_integer(1.into());
    let mut sides: Vec<bool> = roots
        .iter()
        .map(|r| {
            assert_eq!(r["re"], json!(1.0), "{r}");
            let (lo, hi) = (q(&r["algebraic"]["re"][0]), q(&r["algebraic"]["re"][1]));
            assert!(lo < hi, "{r}");
            // An interval with 1 inside would not tell the two roots apart.
            assert!(hi <= one || lo >= one, "{r}");
            lo >= one
        })
        .collect();
    sides.sort_unstable();
    assert_eq!(sides, [false, true], "{roots:?}");
}

#[test]
fn roots_exact_and_algebraic_texts_agree() {
    // z^2 + 1: ±j; z^2 + 1/9: ±j/3, grouped (1/3)j; (z^2 - 2)^2: ±sqrt(2)
    // twice (closed forms). The row's exact text and its algebraic number's
    // text are written by one printer, and the values are the nearest
    // doubles: 1/3 = 0.3333333333333333, sqrt(2) = 1.4142135623730951
    // (mpmath).
    /// A row: exact text, re, im, multiplicity.
    type Row = (&'static str, f64, f64, u64);
    let cases: [(&str, &[Row]); 3] = [
        ("z^2 + 1", &[("j", 0.0, 1.0, 1), ("-j", 0.0, -1.0, 1)]),
        (
            "z^2 + 1/9",
            &[
                ("(1/3)j", 0.0, 0.333_333_333_333_333_3, 1),
                ("-(1/3)j", 0.0, -0.333_333_333_333_333_3, 1),
            ],
        ),
        (
            "(z^2 - 2)^2",
            &[
                ("sqrt(2)", std::f64::consts::SQRT_2, 0.0, 2),
                ("-sqrt(2)", -std::f64::consts::SQRT_2, 0.0, 2),
            ],
        ),
    ];
    for (p, want) in cases {
        let v = zplane_json(&["roots", p]);
        let roots = v["roots"].as_array().unwrap();
        assert_eq!(roots.len(), want.len(), "{p}: {roots:?}");
        for (r, (text, re, im, m)) in roots.iter().zip(want) {
            assert_eq!(r["exact"], json!(text), "{p}: {r}");
            assert_eq!(r["re"], json!(re), "{p}: {r}");
            assert_eq!(r["im"], json!(im), "{p}: {r}");
            assert_eq!(r["multiplicity"], json!(m), "{p}: {r}");
            assert_eq!(r["algebraic"]["text"], json!(text), "{p}: {r}");
        }
    }
}
