//! The symbolic closed-form inverse Z-transform: Example 4.3.5 of the
//! textbook (golden `002.4.3.5`), with `T` symbolic (`K = 1`) and with `K`
//! and `T` symbolic, checked at `K = 1`, `T = 0.1` against the golden
//! y(0..5) = 0, 1/10, 19/100, 271/1000, 3439/10000, 40951/100000; repeated
//! and zero poles checked against the long-division series.

use std::collections::HashMap;

use zplane_poly::Q;
use zplane_sym::{RatFn, Symbol, parse_ratio_sym};
use zplane_tf::analysis::invz::{power_series, step_transform};
use zplane_tf::analysis::invz_sym::inverse_z_sym;
use zplane_tf::{Tf, Z};

fn tf(s: &str, params: &[&str]) -> Tf<Z, RatFn> {
    let r = parse_ratio_sym(s, params).unwrap();
    Tf::try_new(r.num, r.den, Z::new(0.1)).unwrap()
}

fn q(s: &str) -> Q {
    s.parse().unwrap()
}

/// Golden `002.4.3.5`, exact closed form.
const GOLDEN: [&str; 6] = ["0", "1/10", "19/100", "271/1000", "3439/10000", "40951/100000"];

#[test]
fn example_4_3_5_with_symbolic_t() {
    let y = inverse_z_sym(&step_transform(&tf("T/(z - (1 - T))", &["T"])).unwrap()).unwrap();
    assert_eq!(y.to_string(), "y(k) = 1 - (1 - T)^k");
    assert_eq!(y.latex(), "y(k) = 1 - (1 - T)^{k}");
    let vals = HashMap::from([(Symbol::new("T"), q("1/10"))]);
    for (k, want) in GOLDEN.iter().enumerate() {
        assert_eq!(y.eval_q(k, &vals).unwrap(), q(want), "k = {k}");
    }
}

#[test]
fn example_4_3_5_with_symbolic_k_and_t() {
    let y =
        inverse_z_sym(&step_transform(&tf("K T/(z - (1 - K T))", &["K", "T"])).unwrap()).unwrap();
    // RatFn writes products with a space (`K T`); the seed writes `1-(1-KT)^k`.
    assert_eq!(y.expr(), "1 - (1 - K T)^k");
    let vals = HashMap::from([(Symbol::new("K"), q("1")), (Symbol::new("T"), q("1/10"))]);
    for (k, want) in GOLDEN.iter().enumerate() {
        assert_eq!(y.eval_q(k, &vals).unwrap(), q(want), "k = {k}");
    }
}

/// The closed form equals the long-division series over Q(a) at a = 1/3
/// and a = -2/5, term by term.
fn check_against_series(s: &str) {
    let g = tf(s, &["a"]);
    let y = inverse_z_sym(&g).unwrap();
    let series = power_series(&g, 8).unwrap();
    for a in ["1/3", "-2/5"] {
        let vals = HashMap::from([(Symbol::new("a"), q(a))]);
        for (k, v) in series.iter().enumerate() {
            assert_eq!(
                y.eval_q(k, &vals).unwrap(),
                v.eval_q(&vals).unwrap(),
                "{s}, a = {a}, k = {k}"
            );
        }
    }
}

#[test]
fn repeated_symbolic_and_zero_poles_match_the_series() {
    // z/(z - a)^2 ↔ k a^{k-1}: a double pole that is a symbol.
    check_against_series("z/(z - a)^2");
    // A triple symbolic pole, a pole at 1 and a finite-duration part.
    check_against_series("(z^2 + a)/((z - a)^3 (z - 1))");
    check_against_series("(z + a)/(z^2 (z - 2a))");
}

#[test]
fn quartic_without_known_factors_is_an_error() {
    // (z^2 + a)(z^2 + 2a + 1) expanded: a quartic with no roots rational in
    // a, and no quadratic factor given; z^2 + a alone is a complex pair
    // (tests/invz_complex_sympy.rs).
    let err = inverse_z_sym(&tf("z/(z^4 + (3a + 1)z^2 + 2a^2 + a)", &["a"])).unwrap_err();
    assert!(err.to_string().contains("rational functions of the parameters"), "{err}");
    assert!(err.to_string().contains("(degree 4)"), "{err}");
}

#[test]
fn repeated_symbolic_poles_print_powers_of_k() {
    // Table pairs (Ogata, Table 2-1): Z{k a^k} = a z/(z - a)^2 and
    // Z{k^2 a^k} = a z (z + a)/(z - a)^3.
    let y = inverse_z_sym(&tf("a z/(z - a)^2", &["a"])).unwrap();
    assert_eq!(y.to_string(), "y(k) = k a^k");
    let y = inverse_z_sym(&tf("a z (z + a)/(z - a)^3", &["a"])).unwrap();
    assert_eq!(y.to_string(), "y(k) = k^2 a^k");
    assert_eq!(y.latex(), "y(k) = k^{2} a^{k}");
}
