//! The symbolic inverse Z-transform of complex pole pairs against SymPy:
//! for 16 Y(z) with quadratic factors that do not split over the parameters
//! (symbolic radius and angle, the table's `z^2 - 2 e^{-aT} cos(wT) z +
//! e^{-2aT}`, known angles π/2, π/3, π/4, 2π/3, the general `acos` form,
//! repeated pairs, mixed with real poles), at two random parameter points
//! each, the closed form gives SymPy's 50 samples of the long division in
//! `benches/peers/data/invz_complex_sympy.json`, written by
//! `benches/peers/invz_complex_sympy.py`: exactly (`eval_q`) where the point
//! makes the coefficients rational, and from the printed form in floating
//! point (`eval_f64`: `ρ^k (A cos kθ + B sin kθ)`) always, to 1e-9 relative
//! to the largest sample.

use std::collections::HashMap;

use serde_json::Value;
use zplane_poly::Q;
use zplane_sym::{Symbol, parse_ratio_sym};
use zplane_tf::analysis::invz_sym::{SymInvzTerm, inverse_z_sym};
use zplane_tf::{Tf, Z};

const DATA: &str = include_str!("../../../benches/peers/data/invz_complex_sympy.json");

fn q(s: &str) -> Q {
    s.parse().unwrap()
}

#[test]
fn complex_pairs_give_the_long_division_samples() {
    let data: Value = serde_json::from_str(DATA).unwrap();
    let cases = data["cases"].as_array().unwrap();
    assert!(cases.len() >= 16);
    let mut oscillations = 0;
    for case in cases {
        let text = case["y"].as_str().unwrap();
        let params: Vec<&str> =
            case["params"].as_array().unwrap().iter().map(|p| p.as_str().unwrap()).collect();
        let r = parse_ratio_sym(text, &params).unwrap();
        let y = Tf::try_new(r.num, r.den, Z::new(0.1)).unwrap();
        let inv = inverse_z_sym(&y).unwrap_or_else(|e| panic!("{text}: {e}"));
        assert!(
            inv.terms().iter().any(|t| matches!(t, SymInvzTerm::Oscillation(_))),
            "{text}: {inv}"
        );
        oscillations += 1;
        for p in case["points"].as_array().unwrap() {
            let vals = p["values"].as_object().unwrap();
            let vq: HashMap<Symbol, Q> =
                vals.iter().map(|(k, v)| (Symbol::new(k), q(v.as_str().unwrap()))).collect();
            let vf: HashMap<Symbol, f64> =
                vq.iter().map(|(k, v)| (*k, zplane_poly::coeff::q_to_f64(v))).collect();
            let samples: Vec<&str> =
                p["samples"].as_array().unwrap().iter().map(|s| s.as_str().unwrap()).collect();
            let want: Vec<f64> = samples
                .iter()
                .map(|s| s.parse::<f64>().unwrap_or_else(|_| zplane_poly::coeff::q_to_f64(&q(s))))
                .collect();
            let scale = want.iter().fold(1.0f64, |m, v| m.max(v.abs()));
            for (k, w) in want.iter().enumerate() {
                if p["exact"].as_bool().unwrap() {
                    assert_eq!(
                        inv.eval_q(k, &vq).unwrap(),
                        q(samples[k]),
                        "{text}: {inv}, k = {k}"
                    );
                }
                let got = inv.eval_f64(k, &vf).unwrap();
                assert!(
                    (got - w).abs() <= 1e-9 * scale,
                    "{text}: {inv} at {vals:?}, k = {k}: {got} vs {w}"
                );
            }
        }
    }
    assert!(oscillations >= 16);
}

fn closed(text: &str, params: &[&str]) -> String {
    let r = parse_ratio_sym(text, params).unwrap();
    let y = Tf::try_new(r.num, r.den, Z::new(0.1)).unwrap();
    inverse_z_sym(&y).unwrap().to_string()
}

// The printed forms. Each is checked numerically by the test above; here
// the shapes: the table's pairs (Z{sin kθ} = z sin θ/(z^2 - 2z cos θ + 1),
// Z{ρ^k cos kθ} = z(z - ρ cos θ)/(z^2 - 2zρ cos θ + ρ^2)), the radius of
// z^2 + a^2 (ρ = a, θ = π/2: z/(z^2 + a^2) = z^-1 - a^2 z^-3 + …, so
// y(k) = a^(k-1) sin(kπ/2)), a known angle (z^2 - z + 1/2: ρ = 1/√2,
// cos θ = 1/√2, θ = π/4) and the general form (z^2 + z + a: ρ = √a,
// θ = acos(-1/(2√a))).
#[test]
fn complex_pairs_print_in_the_table_form() {
    assert_eq!(closed("z sin(w T)/(z^2 - 2 z cos(w T) + 1)", &["w", "T"]), "y(k) = sin(k T w)");
    assert_eq!(
        closed(
            "z(z - exp(-a T) cos(w T))/(z^2 - 2 exp(-a T) cos(w T) z + exp(-2 a T))",
            &["a", "w", "T"]
        ),
        "y(k) = exp(-T a)^k cos(k T w)"
    );
    assert_eq!(closed("z/(z^2 + a^2)", &["a"]), "y(k) = (1 / a) a^k sin(kπ/2)");
    assert_eq!(closed("z/(z^2 - z + 0.5)", &[]), "y(k) = 2 (0.5 sqrt(2))^k sin(kπ/4)");
    assert_eq!(
        closed("z/(z^2 + z + a)", &["a"]),
        "y(k) = (4 sqrt(a - 0.25) / (4a - 1)) sqrt(a)^k sin(k acos(-1 / (2 sqrt(a))))"
    );
}
