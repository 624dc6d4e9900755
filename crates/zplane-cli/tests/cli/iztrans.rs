//! `zplane iztrans`: the inverse of `ztrans`. Each signal goes through
//! `ztrans --T 0.1` and back through `iztrans --T 0.1`; the samples are
//! checked against the signal itself evaluated at t = kT (closed forms
//! written out below, in f64), and the time form against the signal's text
//! where the closed form reads back as it was written.

use crate::{zplane, zplane_json};

/// (signal for ztrans, f(kT) by hand, f(t) as iztrans prints it).
type Case = (&'static str, fn(f64) -> f64, &'static str);

const CASES: [Case; 6] = [
    ("1", |_| 1.0, "f(t) = 1"),
    ("t", |t| t, "f(t) = t"),
    ("3 - 2 exp(-2 t)", |t| 3.0 - 2.0 * (-2.0 * t).exp(), "f(t) = 3 - 2 exp(-0.2)^(10t)"),
    ("t exp(-t)", |t| t * (-t).exp(), "f(t) = t exp(-0.1)^(10t)"),
    ("t^2", |t| t * t, "f(t) = t^2"),
    (
        "exp(-t) - exp(-3 t)",
        |t| (-t).exp() - (-3.0 * t).exp(),
        "f(t) = exp(-0.1)^(10t) - (exp(-0.1)^3)^(10t)",
    ),
];

#[test]
fn round_trip_through_ztrans_gives_the_samples_and_the_signal() {
    for (signal, f, want_t) in CASES {
        let z = zplane_json(&["ztrans", signal, "--T", "0.1"]);
        let fz = z["text"].as_str().unwrap();
        let back = zplane_json(&["iztrans", fz, "--T", "0.1", "--n", "20"]);
        assert_eq!(back["closed_form_t"].as_str(), Some(want_t), "{signal}: {back}");
        let first = back["first"].as_array().unwrap();
        assert_eq!(first.len(), 20);
        for (k, v) in first.iter().enumerate() {
            let want = f(0.1 * k as f64);
            let got = v.as_f64().unwrap();
            assert!(
                (got - want).abs() <= 1e-12 * want.abs().max(1.0),
                "{signal}: f({k}T) = {got} vs {want}"
            );
        }
        assert_eq!(back["t"][3].as_f64(), Some(0.30000000000000004), "{signal}");
        assert_eq!(back["T"].as_f64(), Some(0.1));
    }
}

#[test]
fn symbolic_period_and_parameters_stay_symbols() {
    // Z{t exp(-a t)} = T e^{-aT} z/(z - e^{-aT})^2 (the table), back as
    // y(k) = T k e^{-aTk}: no time form without a numeric T.
    let back =
        zplane_json(&["iztrans", "T exp(-a T) z/(z - exp(-a T))^2", "--param", "a", "--n", "3"]);
    assert_eq!(back["closed_form"], "y(k) = T k exp(-T a)^k");
    assert!(back["closed_form_t"].is_null());
    assert_eq!(back["T_symbol"], "T");
    assert_eq!(back["first_exact"][2], "2T exp(-T a)^2");
    assert!(back["first"][2].is_null());
}

#[test]
fn an_oscillation_with_numbers_has_an_exact_closed_form() {
    // z/(z^2 + 1) = z^-1 - z^-3 + z^-5 - … = Z{sin(k π/2)}: 0, 1, 0, -1.
    let back = zplane_json(&["iztrans", "z/(z^2 + 1)", "--n", "4"]);
    let first: Vec<f64> =
        back["first"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    assert_eq!(first, [0.0, 1.0, 0.0, -1.0]);
    assert_eq!(back["closed_form"], "y(k) = sin(kπ/2)", "{back}");
    assert!(back["closed_form_t"].is_null());
}

#[test]
fn complex_poles_with_parameters_have_a_closed_form() {
    // z/(z^2 + a^2) = z^-1 - a^2 z^-3 + a^4 z^-5 - …: poles ±ja, so
    // y(k) = a^(k-1) sin(kπ/2).
    let back = zplane_json(&["iztrans", "z/(z^2 + a^2)", "--param", "a", "--n", "4"]);
    assert_eq!(back["closed_form"], "y(k) = (1 / a) a^k sin(kπ/2)", "{back}");
    assert_eq!(back["first_exact"][3], "-a^2");
    // The table's damped sine, Z{e^{-akT} sin(kwT)}, back as the pair.
    let back = zplane_json(&[
        "iztrans",
        "z exp(-a T) sin(w T)/(z^2 - 2 exp(-a T) cos(w T) z + exp(-2 a T))",
        "--param",
        "a,w",
    ]);
    assert_eq!(back["closed_form"], "y(k) = exp(-T a)^k sin(k T w)", "{back}");
}

#[test]
fn bad_input_is_an_error_with_a_message() {
    for args in [
        &["iztrans", "z/(z - 1)", "--T", "-1"][..],
        &["iztrans", "z/(z - 1)", "--n", "21"],
        &["iztrans", "1/(s + 1)"],
        &["iztrans", "z^2/(z - 1)"],
        &["iztrans", "z/(z - b)"],
    ] {
        let r = zplane(args);
        assert_eq!(r.code, 2, "{args:?}: {r:?}");
        assert!(
            r.stderr.starts_with("error:") && !r.stderr.contains("panicked"),
            "{args:?}: {r:?}"
        );
    }
    // A quartic whose poles are neither rational in the parameters nor split
    // into known quadratic factors: not supported, said so.
    let r = zplane(&["iztrans", "z/(z^4 + (3a + 1)z^2 + 2a^2 + a)", "--param", "a"]);
    assert_eq!(r.code, 1, "{r:?}");
    assert!(r.stderr.contains("are not rational functions of the parameters"), "{r:?}");
}
