//! `stability` at the edges: Routh through w with a root on the circle for
//! every value of the parameter, Routh's singular tables in s, a leading
//! coefficient that depends on the parameter, and a parameter that does not
//! occur. Each expectation is worked in its comment, independently of the
//! tables.

use serde_json::Value;

use crate::zplane;

fn json(args: &[&str]) -> Value {
    let r = zplane(args);
    assert_eq!(r.code, 0, "{args:?}: {}", r.stderr);
    serde_json::from_str(&r.stdout).unwrap()
}

#[test]
fn routh_through_w_finds_no_stable_k_with_roots_on_the_circle() {
    // z^2 + Kz + 1: the roots' product is 1, so they are never both inside
    // the circle (on it for |K| < 2). (z - 1)(z - K): the root z = 1 is on
    // the circle for every K. No K is stable, by Routh alone and by all three.
    for poly in ["z^2 + K z + 1", "(z - 1)(z - K)"] {
        for test in ["routh", "all"] {
            let v = json(&["stability", "--json", poly, "--param", "K", "--test", test]);
            assert_eq!(v["region"]["text"], "no real K", "{poly} --test {test}: {v}");
            assert_eq!(v["region"]["intervals"].as_array().map(Vec::len), Some(0));
        }
    }
}

#[test]
fn singular_routh_tables_in_s_complete() {
    // (polynomial, RHP roots, axis roots) by SymPy: Poly.nroots(n=50), and
    // gcd(P(s), P(-s)) for the exact axis roots (s^2 + 1 divides s^6 + 1;
    // s divides the others with P(0) = 0).
    let cases = [
        ("s^5 + 1", 2, 0),
        ("s^6 + 1", 2, 2),
        ("s^5 + s + 1", 2, 0),
        ("s^10 + s^2 + s", 4, 1),
        ("s^9 + s + 1", 4, 0),
        ("s^6 + s^2 + s", 2, 1),
        ("s^10 + s^9 + s", 4, 1),
    ];
    for (poly, rhp, axis) in cases {
        let v = json(&["stability", "--json", poly]);
        assert_eq!(v["verdict"], "unstable", "{poly}");
        assert_eq!(v["outside"], rhp, "{poly}");
        assert_eq!(v["on_boundary"], axis, "{poly}");
        let text = zplane(&["stability", poly]);
        assert_eq!(text.code, 0, "{poly}");
        assert!(text.stdout.contains("s^0"), "{poly}: {}", text.stdout);
    }
}

#[test]
fn a_leading_coefficient_in_k_splits_the_range() {
    // K z^2 + z + 1/2. For K != 0, divided by K: |1/(2K)| < 1, P(1)/K =
    // (K + 3/2)/K > 0 and P(-1)/K = (K - 1/2)/K > 0 give K < -3/2 or K > 1/2.
    // At K = 0 the degree drops: z + 1/2 has its root -1/2 inside. Jury,
    // Raible and Routh agree (the default runs all three).
    let v = json(&["stability", "--json", "K z^2 + z + 0.5", "--param", "K"]);
    assert_eq!(v["region"]["text"], "K < -1.5 or K = 0 or K > 0.5", "{v}");
    assert!(v["notes"][0].as_str().unwrap().contains("at K = 0 the degree drops"), "{v}");
    // K s^2 + s + 1: for K != 0 stable iff K > 0 (a quadratic is Hurwitz iff
    // its coefficients have one sign); at K = 0, s + 1 is stable.
    let v = json(&["stability", "--json", "K s^2 + s + 1", "--param", "K"]);
    assert_eq!(v["region"]["text"], "K >= 0", "{v}");
    // (K - 2) z^2 + z + 1/4 at K = 2: z + 1/4, stable; for K != 2 the same
    // conditions with a = K - 2: a < -5/4 or a > 3/4.
    let v = json(&["stability", "--json", "(K - 2) z^2 + z + 0.25", "--param", "K"]);
    // (3/4 = 0.75, 11/4 = 2.75, finite decimals.)
    assert_eq!(v["region"]["text"], "K < 0.75 or K = 2 or K > 2.75", "{v}");
}

#[test]
fn a_parameter_that_does_not_occur_is_named() {
    // z^2 + 0.5: roots ±j/sqrt(2), inside, whatever K is.
    let r = zplane(&["stability", "z^2 + 0.5", "--param", "K"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stdout.contains("verdict: stable for all real K"), "{}", r.stdout);
    assert!(r.stdout.contains("K does not occur in the polynomial"), "{}", r.stdout);
    assert!(!r.stdout.contains("real x"), "{}", r.stdout);
    let v = json(&["stability", "--json", "z^2 + 0.5", "--param", "K"]);
    assert_eq!(v["region"]["param"], "K");
    assert_eq!(v["unused_params"], serde_json::json!(["K"]));
}

#[test]
fn verdict_only_and_the_table_work_limit() {
    // z^1000 - 1/2: every root has modulus 0.5^(1/1000) < 1.
    let v = json(&["stability", "--json", "z^1000 - 0.5", "--verdict"]);
    assert_eq!(v["verdict"], "stable");
    assert_eq!(v["outside"], 0);
    assert!(v.get("tests").is_none(), "{v}");
    // The tables: (1001^2 / 2) entries of 1001 · 2 / 2 bits, above 2^28.
    let r = zplane(&["stability", "z^1000 - 0.5"]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("table work limit of 2^28 bits"), "{}", r.stderr);
    assert!(r.stdout.len() < 1000);
    // z^1000 - 2: roots of modulus 2^(1/1000) > 1, all 1000 outside.
    let v = json(&["stability", "--json", "z^1000 - 2", "--verdict"]);
    assert_eq!(v["outside"], 1000);
}

#[test]
fn long_numbers_are_elided_in_text_only() {
    // 3^130 has 63 digits (130 log10 3 = 62.03), so 1/3^130 has 1 + 63.
    let r = zplane(&["stability", "z^2 - 1/3^130", "--test", "jury"]);
    assert_eq!(r.code, 0);
    // -1/3^130 = -9.4240e-63 (3^-130 = 10^-62.0264).
    assert!(r.stdout.contains("≈ -9.4240e-63 (64 digits)"), "{}", r.stdout);
    let full = zplane(&["stability", "z^2 - 1/3^130", "--test", "jury", "--full"]);
    assert!(!full.stdout.contains('≈'), "{}", full.stdout);
    assert!(
        full.stdout.contains("106111661199647248543687855752712667991103904330482569981872649")
    );
    let v = json(&["stability", "--json", "z^2 - 1/3^130", "--test", "jury"]);
    assert!(!v.to_string().contains('≈'));
}

#[test]
fn regions_over_a_square_root_and_two_exponentials() {
    // Jury for z^2 + (K - 1.4)z + sqrt(2)/4: P(1) = K - 0.4 + sqrt(2)/4 > 0,
    // P(-1) = 2.4 - K + sqrt(2)/4 > 0, |sqrt(2)/4| < 1, so
    // 0.4 - sqrt(2)/4 < K < 2.4 + sqrt(2)/4 (worked by hand; values at 60 digits from
    // benches/peers/consts_mpmath.py, JURY_SQRT2). The three tests agree. The values are
    // compared as printed (shortest round-trip text of the correctly rounded double):
    // serde_json's own float parsing is not correctly rounded.
    let args = ["stability", "z^2 + (K - 1.4)z + sqrt(2)/4", "--param", "K", "--json"];
    let v = json(&args);
    let i = &v["region"]["intervals"][0];
    assert_eq!(i["lo"], "0.4 - sqrt(2)/4");
    assert_eq!(i["hi"], "2.4 + sqrt(2)/4");
    let printed = |out: &str, key: &str, digits: &str| {
        let want = format!("\"{key}\": {}", digits.parse::<f64>().unwrap());
        assert!(out.contains(&want), "{want} in {out}");
    };
    let out = zplane(&args).stdout;
    printed(&out, "lo_value", "0.0464466094067262377995778189475754803575820311557629817058301");
    printed(&out, "hi_value", "2.75355339059327376220042218105242451964241796884423701829417");
    // z^2 + (K - e1 - e2)z + 0.1, e1 = exp(-0.1234), e2 = exp(-0.5678): the same
    // conditions give e1 + e2 - 1.1 < K < e1 + e2 + 1.1 (JURY_TWO_EXP).
    let args =
        ["stability", "z^2 + (K - exp(-0.1234) - exp(-0.5678))z + 0.1", "--param", "K", "--json"];
    let v = json(&args);
    let i = &v["region"]["intervals"][0];
    assert_eq!(i["lo"], "exp(-0.1234) + exp(-0.5678) - 1.1 ≈ 0.350681");
    let out = zplane(&args).stdout;
    printed(&out, "lo_value", "0.350680992067867450740961706313375557626773465916705354782045");
    printed(&out, "hi_value", "2.55068099206786745074096170631337555762677346591670535478205");
    // Two square roots: exact over Q(sqrt(2), sqrt(3)). Jury: P(1) = K - s + 1.1 > 0
    // and P(-1) = 2.1 - K + s > 0, s = sqrt(2) + sqrt(3) = 3.146264369941972342
    // (benches/peers/sqrt_regions_mpmath.py): s - 1.1 < K < s + 1.1.
    let v = json(&["stability", "z^2 + (K - sqrt(2) - sqrt(3))z + 0.1", "--param", "K", "--json"]);
    let i = &v["region"]["intervals"][0];
    assert!((i["lo_value"].as_f64().unwrap() - 2.046_264_369_941_972_5).abs() < 1e-15, "{i}");
    assert!((i["hi_value"].as_f64().unwrap() - 4.246_264_369_941_972).abs() < 1e-15, "{i}");
    // A square root beside an exponential: refused with the reason (exit 2).
    let r = zplane(&["stability", "z^2 + (K - sqrt(2) - exp(-1))z + 0.1", "--param", "K"]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("exp(-1), sqrt(2) is not supported"), "{}", r.stderr);
}
