//! The JSON of the conversion and analysis commands (`--param`, `c2d`,
//! `d2c`, `step`, `invz`, `rlocus`, `bode`) against the golden values of the
//! textbook (records `002.4.*` of the golden file).

use serde_json::{Value, json};

use crate::{zplane, zplane_json};

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

fn nums(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(f).collect()
}

#[test]
fn param_coefficients_are_strings_and_coeffs_null() {
    // CLI.md: symbolic coefficients as strings in `exact` and `coeffs` null.
    let v = zplane_json(&["tf", "K z/((z - 1)(z - 0.4))", "--param", "K"]);
    assert_eq!(v["num"]["coeffs"], Value::Null);
    assert_eq!(v["num"]["exact"], json!(["K", "0"]));
    // The denominator does not depend on K: numbers, and the poles 1, 0.4.
    assert_eq!(v["den"]["exact"], json!(["1", "-1.4", "0.4"]));
    assert_eq!(nums(&v["den"]["coeffs"]), [1.0, -1.4, 0.4]);
    let poles: Vec<f64> = v["poles"].as_array().unwrap().iter().map(|p| f(&p["re"])).collect();
    assert_eq!(poles, [1.0, 0.4]);
    assert_eq!((v["gain"].clone(), v["gain_exact"].clone()), (Value::Null, json!("K")));
    assert_eq!(v["params"], json!(["K"]));
    // Poles that depend on a parameter are null.
    let v = zplane_json(&["tf", "1/(z - a)", "--param", "a"]);
    assert_eq!(v["poles"], Value::Null);
    // The gcd is taken over the parameters: (z - a)/(z^2 - a^2) = 1/(z + a).
    let v = zplane_json(&["tf", "(z - a)/(z^2 - a^2)", "--param", "a"]);
    assert_eq!(v["text"], "1/(z + a)");
}

#[test]
fn param_w_plane_round_trip() {
    // Example 4.7.1 with a gain K: w then unw gives back the function.
    let w = zplane_json(&["w", "K(1 - 0.9048)/(z - 0.9048)", "--param", "K", "--T", "0.1"]);
    assert_eq!(w["domain"], "w");
    assert_eq!(w["w_scale"], json!(20.0));
    let text = w["text"].as_str().unwrap().to_string();
    let z = zplane_json(&["unw", &text, "--param", "K", "--T", "0.1"]);
    // K(1 - 0.9048) = 0.0952K, exactly.
    assert_eq!(z["text"], "0.0952K/(z - 0.9048)");
}

#[test]
fn c2d_example_4_4_1_is_exact() {
    // Golden 002.4.4.1.G: 2(1 - e^{-1/10})/(z - e^{-1/10}) = 0.1903251639/(z - 0.904837418).
    let v = zplane_json(&["c2d", "2/(2s + 1)", "--T", "0.2"]);
    assert_eq!(v["domain"], "z");
    assert_eq!(v["T"], json!(0.2));
    assert_eq!(v["den"]["exact"], json!(["1", "-exp(-0.1)"]));
    assert_eq!(v["num"]["exact"], json!(["2 - 2 exp(-0.1)"]));
    assert!(close(f(&v["num"]["coeffs"][0]), 0.1903251639, 1e-9));
    assert!(close(-f(&v["den"]["coeffs"][1]), 0.904837418, 1e-9));
    assert!(close(f(&v["poles"][0]["re"]), 0.904837418, 1e-9));
}

#[test]
fn c2d_example_4_4_2_numerator_and_zero() {
    // Golden 002.4.4.2.G: b1 = 0.01934967214, b0 = 0.01871536064, zero -0.9672184884.
    let v = zplane_json(&["c2d", "2/(s(2s + 1))", "--T", "0.2"]);
    let c = nums(&v["num"]["coeffs"]);
    assert!(close(c[0], 0.01934967214, 1e-8) && close(c[1], 0.01871536064, 1e-8), "{c:?}");
    assert!(close(f(&v["zeros"][0]["re"]), -0.9672184884, 1e-8));
}

#[test]
fn c2d_impulse_example_4_6_2_and_numeric_paths() {
    // Golden 002.4.6.2.T: T = 0.5, Z{1/(s(s+2))} has gain (1 - e^{-1})/2 = 0.3160602794
    // and the pole e^{-1} = 0.3678794412.
    let v = zplane_json(&["c2d", "1/(s(s + 2))", "--T", "0.5", "--method", "impulse"]);
    assert!(close(f(&v["gain"]), 0.3160602794, 1e-9));
    let poles: Vec<f64> = v["poles"].as_array().unwrap().iter().map(|p| f(&p["re"])).collect();
    assert!(close(poles[0], 1.0, 1e-12) && close(poles[1], 0.3678794412, 1e-9), "{poles:?}");
    // matched and a delay are numeric: no `exact` strings, same pole e^{-0.1}.
    for extra in [["--method", "matched"], ["--delay", "0.3"]] {
        let mut args = vec!["c2d", "2/(2s + 1)", "--T", "0.2"];
        args.extend(extra);
        let v = zplane_json(&args);
        assert!(v["den"].get("exact").is_none(), "{v}");
        assert!(close(f(&v["poles"][0]["re"]), 0.904837418, 1e-9), "{v}");
    }
}

#[test]
fn c2d_symbolic_example_4_3_5_and_motor_a2() {
    // Example 4.3.5 (golden 002.4.3.5): K/s behind a ZOH is KT/(z - 1).
    let v = zplane_json(&["c2d", "K/s", "--T", "T", "--param", "K,T"]);
    assert_eq!(v["text"], "K T/(z - 1)");
    assert_eq!(v["T"], Value::Null);
    assert_eq!(v["T_exact"], "T");
    // Seed 000, A-2: (1/Rp)(1 - e^{-Rp T/Lp})/(z - e^{-Rp T/Lp}).
    let v = zplane_json(&["c2d", "1/(Lp s + Rp)", "--T", "T", "--param", "Lp,Rp,T"]);
    assert_eq!(v["den"]["exact"], json!(["1", "-exp(-Rp T / Lp)"]));
    assert_eq!(v["num"]["exact"], json!(["(1 - exp(-Rp T / Lp)) / Rp"]));
}

#[test]
fn d2c_inverts_c2d() {
    // The ZOH equivalent of 2/(2s + 1) at T = 0.2 (golden 002.4.4.1.G) maps back.
    let v = zplane_json(&["d2c", "0.1903251639/(z - 0.904837418)", "--T", "0.2"]);
    assert_eq!(v["domain"], "s");
    assert!(close(f(&v["num"]["coeffs"][0]), 1.0, 1e-8));
    assert!(close(f(&v["den"]["coeffs"][1]), 0.5, 1e-8));
    // Tustin is exact: 0.1/(z - 0.9) at T = 0.1 is (1 - s/20)/(s + 20/19) · 20/19.
    let v = zplane_json(&["d2c", "0.1/(z - 0.9)", "--T", "0.1", "--method", "tustin"]);
    assert_eq!(v["num"]["exact"], json!(["-1/19", "20/19"]));
    assert_eq!(v["den"]["exact"], json!(["1", "20/19"]));
}

#[test]
fn step_example_4_3_5_and_4_4_1() {
    // Golden 002.4.3.5: y(0..5) = 0, 1/10, 19/100, 271/1000, 3439/10000, 40951/100000.
    let v = zplane_json(&["step", "0.1/(z - 0.9)", "--T", "0.1", "--n", "6"]);
    assert_eq!(v["k"], json!([0, 1, 2, 3, 4, 5]));
    assert_eq!(v["y_exact"], json!(["0", "0.1", "0.19", "0.271", "0.3439", "0.40951"]));
    assert_eq!(v["closed_form"], "y(k) = 1 - 0.9^k");
    assert_eq!(v["steady_state"], json!(1.0));
    assert!(close(f(&v["t"][5]), 0.5, 1e-15));
    // 2 % settling at k = 38 (0.9^k < 0.02 from k = 38), i.e. 3.8 s.
    assert_eq!(v["settling_samples"], json!(38));
    assert!(close(f(&v["settling_time"]), 3.8, 1e-12));
    // Golden 002.4.4.1.y: y(kT) = 2 - 2e^{-k/10}, y(1..5) as listed.
    let v = zplane_json(&["step", "0.1903251639/(z - 0.904837418)", "--n", "6"]);
    let want = [0.0, 0.1903251639, 0.3625384938, 0.5183635586, 0.6593599079, 0.7869386806];
    for (y, w) in nums(&v["y"]).iter().zip(want) {
        assert!((y - w).abs() <= 1e-9, "{y} vs {w}");
    }
    assert!(close(f(&v["steady_state"]), 2.0, 1e-9));
    // Without --T there are no times.
    assert!(v.get("t").is_none());
    assert_eq!((v["T"].clone(), v["rise_time"].clone()), (Value::Null, Value::Null));
}

#[test]
fn step_without_a_limit_has_null_steady_state() {
    // Example 4.4.2 (golden 002.4.4.2.y): y(k) = 0.4k - 4 + 4(0.904837)^k grows.
    let v = zplane_json(&[
        "step",
        "(0.01934967214z + 0.01871536064)/((z - 1)(z - 0.904837418))",
        "--T",
        "0.2",
    ]);
    assert_eq!(v["steady_state"], Value::Null);
    assert_eq!(v["overshoot"], Value::Null);
    assert_eq!(v["closed_form_approx"], "y(k) = 0.4k - 4 + 4(0.904837)^k");
    let want = [0.0, 0.01934967214, 0.07492301231, 0.1632728827, 0.2812801841, 0.4261226389];
    for (y, w) in nums(&v["y"]).iter().zip(want) {
        assert!((y - w).abs() <= 1e-9, "{y} vs {w}");
    }
}

#[test]
fn invz_terms_and_first_samples() {
    let v = zplane_json(&["invz", "0.1z/((z - 1)(z - 0.9))", "--n", "4"]);
    assert_eq!(v["closed_form"], "y(k) = 1 - 0.9^k");
    assert_eq!(v["first_exact"], json!(["0", "0.1", "0.19", "0.271"]));
    let kinds: Vec<&str> =
        v["terms"].as_array().unwrap().iter().map(|t| t["kind"].as_str().unwrap()).collect();
    assert_eq!(kinds, ["geometric", "geometric"]);
    // z/(z^2 + 1) = sin(kπ/2): one oscillation of radius 1, angle π/2.
    let v = zplane_json(&["invz", "z/(z^2 + 1)", "--n", "4"]);
    assert_eq!(v["terms"][0]["kind"], "oscillation");
    assert!(close(f(&v["terms"][0]["angle"]), std::f64::consts::FRAC_PI_2, 1e-12));
    assert_eq!(nums(&v["first"]), [0.0, 1.0, 0.0, -1.0]);
}

#[test]
fn rlocus_example_4_6_1() {
    // Golden 002.4.6.1: centroid 3; break points -3 (K = 8) and 1 (K = 0); no stabilising K.
    let v = zplane_json(&["rlocus", "(z + 1)/(z - 1)^2"]);
    assert_eq!(v["asymptotes"], json!({"centroid": 3.0, "angles": [180.0]}));
    let b: Vec<(String, String)> = v["breakaway"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| {
            (b["point_exact"].as_str().unwrap().into(), b["gain_exact"].as_str().unwrap().into())
        })
        .collect();
    assert_eq!(b, [("-3".to_string(), "8".to_string()), ("1".into(), "0".into())]);
    assert_eq!(v["crossings"], json!([]));
    assert_eq!(v["stable_gains"], json!([]));
}

#[test]
fn rlocus_example_4_6_2() {
    // Golden 002.4.6.2.breakpoints: with 0.368, z = ±0.6066300355;
    // 002.4.6.2.crossing: K = 2(1 + 0.368) = 2.736 at z = -1.
    let v = zplane_json(&["rlocus", "z/((z - 1)(z - 0.368))"]);
    let pts: Vec<f64> =
        v["breakaway"].as_array().unwrap().iter().map(|b| f(&b["point"]["re"])).collect();
    assert!(close(pts[0], -0.6066300355, 1e-9) && close(pts[1], 0.6066300355, 1e-9), "{pts:?}");
    assert_eq!(v["crossings"][0]["gain_exact"], "2.736");
    assert_eq!(v["crossings"][0]["point"], json!({"re": -1.0, "im": 0.0}));
    assert_eq!(v["stable_gains"], json!([{"lo": 0.0, "hi": 2.736}]));
}

#[test]
fn rlocus_crossings_are_algebraic_numbers() {
    // benches/peers/rlocus_crossings_sympy.py: L = 1/((z - 1)(z - 1/2)) crosses the
    // unit circle at K = 1/2, z = 3/4 ± j sqrt(7)/4 (roots of x^2 - 3x/2 + 1).
    let v = zplane_json(&["rlocus", "1/((z - 1)(z - 1/2))"]);
    let c = &v["crossings"][0];
    assert_eq!(c["point_exact"], "0.75 + (sqrt(7)/4)j");
    assert_eq!(c["algebraic"]["poly"]["exact"], json!(["2", "-3", "2"]));
    assert_eq!(c["algebraic"]["text"], "0.75 + (sqrt(7)/4)j");
    let im = "0.661437827766147647625403938410".parse::<f64>().unwrap();
    assert_eq!(c["algebraic"]["value"], json!({"re": 0.75, "im": im}));
    // The box's exact ends hold the value (sqrt(7)/4 between them: compare squares).
    let q = |s: &Value| s.as_str().unwrap().parse::<::zplane::poly::Q>().unwrap();
    let (lo, hi) = (q(&c["algebraic"]["im"][0]), q(&c["algebraic"]["im"][1]));
    let seven_16 = ::zplane::poly::Q::new(7.into(), 16.into());
    assert!(&lo * &lo < seven_16 && seven_16 < &hi * &hi);
    assert_eq!(v["crossings"][1]["point_exact"], "0.75 - (sqrt(7)/4)j");
    // The rational break point 0.75 has no algebraic object.
    assert_eq!(v["breakaway"][0]["algebraic"], Value::Null);
    // A quartic point: its minimal polynomial, no closed form.
    let v = zplane_json(&["rlocus", "1/(z(z - 1/2)(z - 4/5)(z + 3/10))"]);
    let c = &v["crossings"][0];
    assert_eq!(c["algebraic"]["poly"]["exact"], json!(["50", "-25", "-12", "-25", "50"]));
    assert_eq!(c["point_exact"], Value::Null);
}

#[test]
fn rlocus_of_known_constants_is_numeric_and_says_so() {
    // Example 4.6.2 with e^-1 exactly (benches/peers/consts_mpmath.py, RLOCUS_E1):
    // break points ±exp(-1/2) = ±0.606530659712633423603799534991 with gains
    // (1 ∓ exp(-1/2))^2 = 0.154818121746175474387924700179 and
    // 2.58094076059670916880312284014; the crossing z = -1 at
    // K = 2(1 + e^-1) = 2.73575888234288464319104754032.
    let v = zplane_json(&["rlocus", "z/((z - 1)(z - exp(-1)))"]);
    assert_eq!(v["numeric"], true);
    assert!(v["note"].as_str().unwrap().contains("certified"));
    let b = v["breakaway"].as_array().unwrap();
    assert_eq!(b.len(), 2);
    assert!(close(f(&b[0]["point"]["re"]), -0.6065306597126334, 1e-14));
    assert!(close(f(&b[1]["point"]["re"]), 0.6065306597126334, 1e-14));
    assert!(close(f(&b[0]["gain"]), 2.580940760596709, 1e-13));
    assert!(close(f(&b[1]["gain"]), 0.15481812174617549, 1e-12));
    assert_eq!(b[0]["gain_exact"], Value::Null);
    let c = &v["crossings"][0];
    assert!(close(f(&c["gain"]), 2.7357588823428847, 1e-14));
    assert_eq!(c["point"], json!({"re": -1.0, "im": 0.0}));
    assert!(close(f(&v["stable_gains"][0]["hi"]), 2.7357588823428847, 1e-14));
    // The text says so too.
    let r = zplane(&["rlocus", "z/((z - 1)(z - exp(-1)))"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stdout.contains("note: L(z) has known constants"), "{}", r.stdout);
}

#[test]
fn rlocus_prints_its_break_polynomial_one_way_for_every_coefficient_kind() {
    // L = 1/((z - e^-1)(z - 1)): N' D - N D' = -(2z - 1 - e^-1) = -2z + e^-1 + 1
    // (by hand), printed as the symbolic L(z) prints, values left out in JSON.
    let r = zplane(&["rlocus", "1/((z - exp(-1))(z - 1))"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stdout.contains("dK/dz = 0   -2z + exp(-1) + 1 = 0"), "{}", r.stdout);
    let v = zplane_json(&["rlocus", "1/((z - exp(-1))(z - 1))"]);
    assert_eq!(
        v["breakaway_poly"],
        json!({"var": "z", "coeffs": null, "exact": ["-2", "exp(-1) + 1"]})
    );
    // Exact input: L = 1/((z - 1)(z + 3)) gives -(2z + 2) (by hand), with values.
    let v = zplane_json(&["rlocus", "1/((z - 1)(z + 3))"]);
    assert_eq!(
        v["breakaway_poly"],
        json!({"var": "z", "coeffs": [-2.0, -2.0], "exact": ["-2", "-2"]})
    );
    // A rational break polynomial is exact: L = 1/((z - 1)(z - 1/3)) gives
    // -2z + 4/3 (by hand).
    let v = zplane_json(&["rlocus", "1/((z - 1)(z - 1/3))"]);
    assert_eq!(v["breakaway_poly"]["exact"], json!(["-2", "4/3"]));
    assert!(close(f(&v["breakaway_poly"]["coeffs"][1]), 4.0 / 3.0, 1e-16));
}

#[test]
fn roots_and_tf_of_known_constants_are_numeric_and_say_so() {
    // z^2 - exp(-1): ±exp(-1/2) = ±0.606530659712633423603799534991 (mpmath,
    // benches/peers/consts_mpmath.py RLOCUS_E1); 1/(z - exp(-1)) has its pole at
    // e^-1 = 0.367879441171442321595523770161 (consts_mpmath.py CASES).
    let v = zplane_json(&["roots", "z^2 - exp(-1)"]);
    assert_eq!(v["numeric"], true);
    let re: Vec<f64> = v["roots"].as_array().unwrap().iter().map(|r| f(&r["re"])).collect();
    assert_eq!(re.len(), 2);
    assert!(close(re[0], 0.6065306597126334, 1e-15), "{re:?}");
    assert!(close(re[1], -0.6065306597126334, 1e-15), "{re:?}");
    let r = zplane(&["roots", "z^2 - exp(-1)"]);
    assert!(r.stdout.contains("roots numeric, from the certified values"), "{}", r.stdout);
    let v = zplane_json(&["tf", "1/(z - exp(-1))"]);
    assert!(close(f(&v["poles"][0]["re"]), 0.36787944117144233, 1e-15));
    assert_eq!(v["den"]["exact"], json!(["1", "-exp(-1)"]));
    assert!(v["roots_note"].as_str().unwrap().starts_with("numeric"));
    let r = zplane(&["tf", "1/(z - exp(-1))"]);
    assert!(r.stdout.contains("poles  0.367879 (numeric"), "{}", r.stdout);
    // A parameter still needs --param.
    assert_eq!(zplane(&["roots", "z^2 - a"]).code, 2);
}

#[test]
fn bode_margins_and_bandwidth() {
    // Example 4.6.2 at K = 1: the gain margin is the critical gain, 20 log10 2.736 dB,
    // at the Nyquist frequency 2π rad/s (golden 002.4.6.2.crossing, T = 0.5).
    let v = zplane_json(&["bode", "z/((z - 1)(z - 0.368))", "--T", "0.5", "--points", "5"]);
    assert!(close(f(&v["gain_margin_db"]), 20.0 * 2.736f64.log10(), 1e-9));
    assert!(close(f(&v["phase_crossover"]), 2.0 * std::f64::consts::PI, 1e-9));
    assert_eq!(v["freq"].as_array().unwrap().len(), 5);
    assert_eq!(v["mag_db"].as_array().unwrap().len(), 5);
    assert_eq!(v["phase_deg"].as_array().unwrap().len(), 5);
    // The exam's closed loop: half-power bandwidth 629.1470017 rad/s (golden
    // 001.P1.bandwidth); the -3 dB one where cos(wT) = 1 - (10^0.3 - 1)(1 - a)^2/(2a)
    // (from |e^{jwT} - a|^2 = 1 - 2a cos(wT) + a^2 and G(1) = 1).
    let v = zplane_json(&["bode", "0.11808862170182366/(z - 0.8819113782981763)", "--T", "0.0002"]);
    assert!(close(f(&v["bandwidth_half_power"]), 629.1470017, 1e-6));
    let a = 0.8819113782981763f64;
    let c = 1.0 - (10f64.powf(0.3) - 1.0) * (1.0 - a).powi(2) / (2.0 * a);
    assert!(close(f(&v["bandwidth"]), c.acos() / 0.0002, 1e-9));
    assert_eq!(v["phase_margin_deg"], Value::Null);
    assert_eq!(v["gain_crossover"], Value::Null);
    // Example 4.7.1 in the w-plane: DC gain 2 (golden 002.4.7.1.Gw), 6.0206 dB.
    let v = zplane_json(&["bode", "0.1903/(z - 0.9048)", "--T", "0.1", "--w-plane"]);
    assert!((f(&v["mag_db"][0]) - 20.0 * (0.1903f64 / 0.0952).log10()).abs() < 1e-3);
}

#[test]
fn svg_figures_are_written() {
    let dir = std::env::temp_dir().join(format!("zplane-cli-svg-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cases: [(&[&str], &str); 5] = [
        (&["bode", "z/((z - 1)(z - 0.368))", "--T", "0.5"], "class=\"phase-margin data\""),
        (&["rlocus", "z/((z - 1)(z - 0.368))"], "K = 2.736"),
        (&["step", "0.1/(z - 0.9)", "--T", "0.1"], "class=\"settling-band\""),
        (&["pzmap", "(z^2 - z + 0.02)/(z^3 - 2.4z^2 + z - 0.4)"], "class=\"unit-circle\""),
        (&["pzmap", "1/(s^2 + 2s + 5)"], "imaginary axis"),
    ];
    for (args, label) in cases {
        let file = dir.join(format!("{}-{}.svg", args[0], args[1].len()));
        let path = file.to_str().unwrap().to_string();
        let mut all: Vec<&str> = args.to_vec();
        all.extend(["--svg", &path]);
        let r = zplane(&all);
        assert_eq!(r.code, 0, "{r:?}");
        assert!(r.stdout.contains("figure written to"), "{r:?}");
        let svg = std::fs::read_to_string(&file).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains(label), "{args:?}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn diagram_example_4_3_4_numeric() {
    // Golden 002.4.3.4: Y/U = z(z - 1)/(2z^2 - (1 + e^{-T})z + e^{-T}), T = 0.1:
    // num [0.5, -0.5, 0], den [1, -0.952418709, 0.452418709].
    let v = crate::zplane_in(
        &crate::workspace_root(),
        &["--json", "diagram", "examples/diagrams/4.3.4-numeric.zpd"],
    );
    assert_eq!(v.code, 0, "{v:?}");
    let v: Value = serde_json::from_str(&v.stdout).unwrap();
    assert_eq!(v["pulse_tf"]["rhs"], "G(z)/(1 + G(z)H(z))");
    let n = &v["numeric"];
    assert_eq!(n["domain"], "z");
    assert_eq!(n["T"], json!(0.1));
    let num = nums(&n["num"]["coeffs"]);
    let den = nums(&n["den"]["coeffs"]);
    for (a, b) in
        num.iter().zip([0.5, -0.5, 0.0]).chain(den.iter().zip([1.0, -0.952418709, 0.452418709]))
    {
        assert!((a - b).abs() <= 1e-6 * b.abs().max(1e-9), "{num:?} {den:?}");
    }
}

#[test]
fn diagram_without_pulse_tf_example_4_3_8() {
    // Golden 002.4.3.8: Y(z) = RG(z)/(1 + GH(z)); no pulse transfer function.
    let r = crate::zplane_in(
        &crate::workspace_root(),
        &["--json", "diagram", "examples/diagrams/4.3.8.zpd"],
    );
    assert_eq!(r.code, 0, "{r:?}");
    let v: Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(v["output"], "Y(z) = RG(z)/(1 + GH(z))");
    assert_eq!((v["pulse_tf"].clone(), v["numeric"].clone()), (Value::Null, Value::Null));
    assert!(v["no_pulse_tf"].as_str().unwrap().contains("RG(z)"));
}

#[test]
fn motor_coefficients_by_name_and_set() {
    // Golden 000.A2.exp = e^{-26/215} = 0.8860957781, 000.A2.gain = 0.04380931613,
    // 000.B1.wn = 551.2494617 (the seeds' motor).
    let v = zplane_json(&["motor"]);
    let q = &v["quantities"];
    assert!(close(f(&q["A2.exp"]["value"]), 0.8860957781, 1e-9));
    assert!(close(f(&q["A2.gain"]["value"]), 0.04380931613, 1e-9));
    assert!(close(f(&q["B1.wn"]["value"]), 551.2494617, 1e-9));
    assert_eq!(v["seed_motor"], json!(true));
    // --set Rp=5.2 re-derives: e^{-Rp T/Lp} with Rp = 5.2, T = 0.2 ms, Lp = 4.3 mH
    // (computed here from the formula of 000.A2.exp), while ω_n does not involve Rp.
    let v = zplane_json(&["motor", "--set", "Rp=5.2"]);
    let q = &v["quantities"];
    assert_eq!(v["motor"]["Rp"]["exact"], "26/5");
    assert!(close(f(&q["A2.exp"]["value"]), (-5.2f64 * 0.0002 / 0.0043).exp(), 1e-12));
    assert!(close(f(&q["B1.wn"]["value"]), 551.2494617, 1e-9));
    assert_eq!(v["seed_motor"], json!(false));
}

#[test]
fn motor_report_is_written() {
    let dir = std::env::temp_dir().join(format!("zplane-cli-motor-{}", std::process::id()));
    let path = dir.to_str().unwrap().to_string();
    let r = zplane(&["motor", "--out", &path]);
    assert_eq!(r.code, 0, "{r:?}");
    let file = dir.join("index.html");
    assert_eq!(r.stdout, format!("report written to {}\n", file.display()));
    let html = std::fs::read_to_string(&file).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>") && html.contains("<svg"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn c2d_motor_a1_in_powers_of_z_inverse() {
    // Golden 000.A1.KT_T2_over_2Jm: K_T T^2/(2 J_m) = 1.866666667e-4 = 7/37500 exactly
    // (K_T = 0.14, J_m = 1.5e-5, T = 0.2 ms); Θ/I_a = c z^-1 (1 + z^-1)/(1 - z^-1)^2.
    let v = zplane_json(&["c2d", "0.14/(0.000015 s^2)", "--T", "0.0002", "--form", "zinv"]);
    assert_eq!(v["zinv"]["num"]["exact"], json!(["7/37500", "7/37500", "0"]));
    assert_eq!(v["zinv"]["den"]["exact"], json!(["1", "-2", "1"]));
    assert_eq!(v["zinv"]["num"]["var"], "z^-1");
    let v =
        zplane_json(&["c2d", "KT/(Jm s^2)", "--T", "T", "--param", "KT,Jm,T", "--form", "zinv"]);
    assert_eq!(
        v["zinv"]["text"],
        "((KT T^2 / (2 Jm))z^-1 + (KT T^2 / (2 Jm))z^-2)/(1 - 2z^-1 + z^-2)"
    );
}

#[test]
fn without_a_period_nothing_assumes_one() {
    // The unit map w = (z - 1)/(z + 1) involves no period: T is null, w_scale 1,
    // and the result is the same as the one CLI.md describes for c = 1.
    let v = zplane_json(&["w", "1/(z - 0.5)"]);
    assert_eq!((v["T"].clone(), v["w_scale"].clone()), (Value::Null, json!(1.0)));
    assert_eq!(v["text"], "(-2/3 w + 2/3)/(w + 1/3)");
    let v = zplane_json(&["unw", "K/(w + 1)", "--param", "K"]);
    assert_eq!(v["T"], Value::Null);
    assert_eq!(v["text"], "(0.5K z + 0.5K)/z");
    // step without --T: samples, no times.
    let v = zplane_json(&["step", "0.1/(z - 0.9)"]);
    assert_eq!(v["rise_samples"], json!(21));
    assert_eq!((v["rise_time"].clone(), v["settling_time"].clone()), (Value::Null, Value::Null));
    assert!(v.get("t").is_none());
}

#[test]
fn param_zinv_form() {
    // 0.368K z^-1/(1 - 0.368z^-1) in powers of z^-1, as the seeds print it.
    let v = zplane_json(&["tf", "0.368K z^-1/(1 - 0.368z^-1)", "--param", "K", "--form", "zinv"]);
    assert_eq!(v["text"], "0.368K/(z - 0.368)");
    assert_eq!(v["zinv"]["text"], "0.368K z^-1/(1 - 0.368z^-1)");
    assert_eq!(v["zinv"]["num"]["exact"], json!(["0.368K", "0"]));
}

#[test]
fn pzmap_json_example_4_3_11() {
    // Example 4.3.11: poles 2 and 0.2 ± 0.4j (den = (z - 2)(z^2 - 0.4z + 0.2)),
    // zeros (1 ± sqrt(0.92))/2 = 0.9795831523, 0.0204168477. With T = 0.1:
    // s = ln(z)/T, ln 2 / 0.1 = 6.931471806, ln|0.2 + 0.4j| / 0.1 =
    // 10 ln(sqrt(0.2)) = -8.047189562, atan2(0.4, 0.2)/0.1 = 11.07148718.
    let v = zplane_json(&["pzmap", "(z^2 - z + 0.02)/(z^3 - 2.4z^2 + z - 0.4)", "--T", "0.1"]);
    let poles = v["poles"].as_array().unwrap();
    assert_eq!(poles.len(), 3);
    assert_eq!(poles[0]["exact"], "2");
    assert!(close(f(&poles[0]["s"]["re"]), 6.931471806, 1e-9));
    assert!(close(f(&poles[1]["s"]["re"]), -8.047189562, 1e-9));
    assert!(close(f(&poles[1]["s"]["im"]), 11.07148718, 1e-9));
    let zeros = v["zeros"].as_array().unwrap();
    assert!(close(f(&zeros[0]["re"]), 0.9795831523, 1e-9));
    assert!(close(f(&zeros[1]["re"]), 0.0204168477, 1e-8));
    assert_eq!(zeros[0]["exact"], "0.5 + sqrt(23)/10");
    assert_eq!(v["unit_circle"], json!({"inside": 2, "on": 0, "outside": 1}));
    assert_eq!(v["cancelled_degree"], 0);
    // A double pole: (z + 0.5)^2 has one distinct root of multiplicity 2, and
    // the common factor z - 0.5 cancels; z = 0 has no s.
    let v = zplane_json(&["pzmap", "(z - 0.5)/(z (z - 0.5)(z + 0.5)^2)", "--T", "1"]);
    assert_eq!(v["cancelled_degree"], 1);
    let poles = v["poles"].as_array().unwrap();
    assert_eq!(poles.len(), 2);
    assert_eq!(
        (poles[0]["exact"].clone(), poles[0]["multiplicity"].clone()),
        (json!("0"), json!(1))
    );
    assert_eq!(poles[0]["s"], Value::Null);
    assert_eq!(
        (poles[1]["exact"].clone(), poles[1]["multiplicity"].clone()),
        (json!("-0.5"), json!(2))
    );
    // ln(0.5) = -ln 2 and the principal argument π of -0.5.
    assert!(close(f(&poles[1]["s"]["re"]), -std::f64::consts::LN_2, 1e-12));
    assert!(close(f(&poles[1]["s"]["im"]), std::f64::consts::PI, 1e-12));
    // Powers of z^-1 are cleared by a power of z, which is no cancellation:
    // z^-1/(1 - 0.5z^-1) = 1/(z - 0.5); with a factor (z - 0.5) written
    // over it, one of degree 1 cancels.
    let v = zplane_json(&["pzmap", "z^-1/(1 - 0.5z^-1)"]);
    assert_eq!(
        (v["cancelled_degree"].clone(), v["text"].clone()),
        (json!(0), json!("1/(z - 0.5)"))
    );
    let v = zplane_json(&["pzmap", "z^-1 (z - 0.5)/(1 - 0.5z^-1)"]);
    assert_eq!((v["cancelled_degree"].clone(), v["text"].clone()), (json!(1), json!("1")));
    // The s-plane: no unit-circle count.
    let v = zplane_json(&["pzmap", "1/(s^2 + 2s + 5)"]);
    assert_eq!(v["unit_circle"], Value::Null);
    assert_eq!(v["poles"][0]["exact"], "-1 + 2j");
}

#[test]
fn pzmap_bad_input_is_an_error() {
    for args in [
        &["pzmap", "1/(s + 1)", "--T", "0.1"][..],
        &["pzmap", "1/0"],
        &["pzmap", "(z - 1"],
        &["pzmap", "1/(z - 1)", "--T", "-1"],
        &["pzmap", "0"],
    ] {
        let r = zplane(args);
        assert_eq!(r.code, 2, "{args:?}: {r:?}");
        assert!(r.stderr.starts_with("error:"), "{args:?}: {r:?}");
    }
    let dir = std::env::temp_dir().join(format!("zplane-cli-pz-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("c.svg");
    let r = zplane(&["pzmap", "3", "--svg", path.to_str().unwrap()]);
    assert_eq!(r.code, 2, "{r:?}");
    assert!(!path.exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bode_issue_22_reproducers() {
    // python-control's margin test example21 (test_zmore_margin, K = 1): G(0) = -100, the
    // smallest gain margin 0.01 (-40 dB) at w = 0; phase margin -14.564 deg at 0.0021885 rad/s.
    let v = zplane_json(&[
        "bode",
        "0.002(s + 0.02)(s + 0.05)(s + 5)(s + 10)/((s - 0.0005)(s + 0.0001)(s + 0.01)(s + 0.2)(s + 1)(s + 100)^2)",
    ]);
    assert!(close(f(&v["gain_margin_db"]), -40.0, 1e-12));
    assert_eq!(v["phase_crossover"], json!(0.0));
    assert!(close(f(&v["phase_margin_deg"]), -14.563954249931783, 1e-9));
    assert!(close(f(&v["gain_crossover"]), 0.0021884739207331705, 1e-9));
    // -0.5/(z - 0.5), T = 1: G(1) = -1, a 0 dB margin at w = 0 (python-control: gm 1 at 0).
    let v = zplane_json(&["bode", "-0.5/(z - 0.5)", "--T", "1"]);
    assert_eq!((&v["gain_margin_db"], &v["phase_crossover"]), (&json!(0.0), &json!(0.0)));
    assert_eq!(v["gain_margin_db"].to_string(), "0.0");
    // A constant 1: |G| = 1 at every frequency, no gain crossover.
    let v = zplane_json(&["bode", "1", "--T", "1"]);
    assert_eq!(v["gain_crossover"], Value::Null);
    assert_eq!((v["unit_gain"].as_bool(), v["real_on_axis"].as_bool()), (Some(true), Some(true)));
    // 1/s^3 starts at -270 deg (python-control's bode); 0.1/(s + 0.1): bandwidth
    // 0.1 sqrt(10^0.3 - 1) = 0.0997628 (python-control's bandwidth), half power 0.1.
    let v = zplane_json(&["bode", "1/s^3", "--points", "3"]);
    assert_eq!(v["phase_deg"], json!([-270.0, -270.0, -270.0]));
    let v = zplane_json(&["bode", "0.1/(s + 0.1)"]);
    assert!(close(f(&v["bandwidth"]), 0.1 * (10f64.powf(0.3) - 1.0).sqrt(), 1e-14));
    assert_eq!(v["bandwidth_half_power"], json!(0.1));
    // c2d --method impulse of (s + 2)/(s + 1) = 1 + 1/(s + 1): (2z - e^{-0.1})/(z - e^{-0.1}).
    let v = zplane_json(&["c2d", "(s + 2)/(s + 1)", "--T", "0.1", "--method", "impulse"]);
    let e = (-0.1f64).exp();
    let n: Vec<f64> = v["num"]["coeffs"].as_array().unwrap().iter().map(f).collect();
    assert!(close(n[0], 2.0, 1e-15) && close(n[1], -e, 1e-15), "{n:?}");
}
