//! Known constants (`exp(-1)`, `sqrt(2)`) in `step`, `bode`, `factor` and
//! `stability`, and `rlocus --param K` on a characteristic polynomial
//! (issue 17). References: `benches/peers/known_constants_mpmath.py`
//! (mpmath, 40 digits), `benches/peers/rlocus_param_sympy.py` (SymPy) and
//! `benches/peers/sqrt_regions_mpmath.py` (mpmath grid scans).

use serde_json::json;

use crate::{zplane, zplane_json};

fn f(s: &str) -> f64 {
    s.parse().unwrap()
}

#[test]
fn rlocus_of_a_characteristic_polynomial_with_the_gain_inside() {
    // z^2 + (K - 1.6)z + 0.6 = (z^2 - 1.6z + 0.6) + K z: L = z/(z^2 - 1.6z + 0.6).
    // SymPy: break points ±sqrt(15)/5 at K = 8/5 ± 2 sqrt(15)/5; z = -1 at K = 16/5.
    let v = zplane_json(&["rlocus", "z^2 + (K - 1.6)z + 0.6", "--param", "K"]);
    let b = v["breakaway"].as_array().unwrap();
    assert_eq!(b.len(), 2);
    assert_eq!(
        (&b[0]["point_exact"], &b[0]["gain_exact"]),
        (&json!("-sqrt(15)/5"), &json!("1.6 + 2 sqrt(15)/5"))
    );
    assert_eq!(
        (&b[1]["point_exact"], &b[1]["gain_exact"]),
        (&json!("sqrt(15)/5"), &json!("1.6 - 2 sqrt(15)/5"))
    );
    assert_eq!(b[1]["point"]["re"].as_f64().unwrap().to_bits(), (15f64.sqrt() / 5.0).to_bits());
    let c = v["crossings"].as_array().unwrap();
    assert_eq!(c.len(), 1);
    assert_eq!((&c[0]["point_exact"], c[0]["gain"].as_f64()), (&json!("-1"), Some(3.2)));
    // Plain output names L(z).
    let r = zplane(&["rlocus", "z^2 + (K - 1.6)z + 0.6", "--param", "K"]);
    assert_eq!(r.code, 0, "{r:?}");
    assert!(r.stdout.starts_with("1 + K L(z) = 0,  L(z) = z/(z^2 - 1.6z + 0.6)\n"), "{}", r.stdout);
}

#[test]
fn rlocus_param_refuses_what_is_not_affine_in_the_gain() {
    for (text, params, says) in [
        ("z^2 + (K^2 - 1.6)z + 0.6", "K", "not affine in K"),
        ("K z^2 + K z", "K", "no part free of K"),
        ("z^2 + 1", "K", "does not depend on K"),
        ("z^2 + (K - a)z + 0.6", "K", "unknown name 'a'"),
        ("(z + K)/(z - 1)", "K", "expected a characteristic polynomial"),
        ("z^2 + K z + a", "K,a", "one gain"),
    ] {
        let r = zplane(&["rlocus", text, "--param", params]);
        assert_eq!(r.code, 2, "{text}: {r:?}");
        assert!(r.stderr.starts_with("error:") && r.stderr.contains(says), "{text}: {}", r.stderr);
    }
}

#[test]
fn step_of_known_constants_uses_their_certified_values() {
    // G = e/(z - e), e = exp(-1): y(k) = e + ... + e^k; y(inf) = e/(1 - e).
    let v = zplane_json(&["step", "exp(-1)/(z - exp(-1))", "--n", "4"]);
    let want = ["0", "0.3678794411714423216", "0.50321472440805501349", "0.55300179277591895647"];
    let y: Vec<f64> = v["y"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    for (a, w) in y.iter().zip(want) {
        assert_eq!(a.to_bits(), f(w).to_bits(), "{a} vs {w}");
    }
    assert_eq!(v["y_exact"][2], json!("exp(-1)^2 + exp(-1)"));
    assert!((v["steady_state"].as_f64().unwrap() - f("0.581976706869326424385002")).abs() < 1e-15);
    assert_eq!(v["numeric"], json!(true));
    assert!(v["note"].as_str().unwrap().contains("certified"));
    // Many samples: floating point with a bound, the same values.
    let v = zplane_json(&["step", "exp(-1)/(z - exp(-1))", "--n", "150"]);
    assert!((v["y"][3].as_f64().unwrap() - f(want[3])).abs() < 1e-15);
    assert!(v["y_error_bound"].as_f64().unwrap() < 1e-12);
    let r = zplane(&["step", "exp(-1)/(z - exp(-1))", "--n", "3"]);
    assert_eq!(r.code, 0, "{r:?}");
    assert!(r.stdout.contains("note: the coefficients contain known constants"), "{}", r.stdout);
}

#[test]
fn bode_of_known_constants_uses_their_certified_values() {
    // |G(-1)| = e/(1 + e) at the phase crossover π/T: 20 log10((1 + e)/e) dB.
    let v = zplane_json(&["bode", "exp(-1)/(z - exp(-1))", "--T", "1"]);
    assert!((v["gain_margin_db"].as_f64().unwrap() - f("11.406846083682335664")).abs() < 1e-12);
    assert!((v["phase_crossover"].as_f64().unwrap() - std::f64::consts::PI).abs() < 1e-12);
    assert_eq!(v["gain_crossover"], serde_json::Value::Null);
    assert_eq!(v["numeric"], json!(true));
    // Exact input carries no note.
    let v = zplane_json(&["bode", "0.5/(z - 0.5)", "--T", "1"]);
    assert_eq!(v.get("note"), None);
}

#[test]
fn factor_and_regions_beyond_the_limits_say_so() {
    let r = zplane(&["factor", "z^2 - exp(-2)"]);
    assert_eq!(r.code, 2, "{r:?}");
    assert!(r.stderr.contains("column 7: a known constant, not a rational number"), "{}", r.stderr);
    // A square root beside an exponential: a documented limit, exit 2.
    let r = zplane(&["stability", "z^2 + (K - sqrt(2))z + exp(-1)", "--param", "K"]);
    assert_eq!(r.code, 2, "{r:?}");
    assert!(
        r.stderr.contains("is not supported") && r.stderr.contains("exp(-1), sqrt(2)"),
        "{}",
        r.stderr
    );
}

#[test]
fn region_over_two_square_roots() {
    // z^2 + (K - sqrt(2))z + sqrt(3)/2 - 1/2: Jury's P(1) > 0 and P(-1) > 0
    // give sqrt(2) - 1/2 - sqrt(3)/2 < K < 1/2 + sqrt(3)/2 + sqrt(2) (by hand;
    // |a0| = 0.366 < 1), the ends 0.0481877 and 2.7802389.
    let v = zplane_json(&["stability", "z^2 + (K - sqrt(2))z + sqrt(3)/2 - 0.5", "--param", "K"]);
    assert_eq!(v["verdict"], json!("conditional"));
    let i = &v["region"]["intervals"][0];
    let lo = 2f64.sqrt() - 0.5 - 3f64.sqrt() / 2.0;
    let hi = 0.5 + 3f64.sqrt() / 2.0 + 2f64.sqrt();
    assert!((i["lo_value"].as_f64().unwrap() - lo).abs() < 1e-14, "{i}");
    assert!((i["hi_value"].as_f64().unwrap() - hi).abs() < 1e-14, "{i}");
}
