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

/// The closed form in text and LaTeX, from the presentation tree.
fn shown(s: &str, params: &[&str]) -> (String, String) {
    let y = inverse_z_sym(&tf(s, params)).unwrap();
    (y.to_string(), y.latex())
}

/// The closed form equals the long-division series at the rational point
/// `values`, for k = 0..8 (the printed form's terms, evaluated exactly).
fn check_series_at(s: &str, params: &[&str], values: &[(&str, &str)]) {
    let g = tf(s, params);
    let y = inverse_z_sym(&g).unwrap();
    let vals: HashMap<Symbol, Q> = values.iter().map(|(n, v)| (Symbol::new(n), q(v))).collect();
    for (k, v) in power_series(&g, 8).unwrap().iter().enumerate() {
        assert_eq!(y.eval_q(k, &vals).unwrap(), v.eval_q(&vals).unwrap(), "{s}, k = {k}");
    }
}

// Signs come from the tree: a negative coefficient is subtracted (`- K`,
// never `+ -K`), a negative fraction leads with its minus. Table pair
// z/(z - p) ↔ p^k: z/(z - 1) - K z/(z - a) ↔ 1 - K a^k.
#[test]
fn a_negative_coefficient_is_subtracted() {
    let (t, l) = shown("z/(z - 1) - K z/(z - a)", &["K", "a"]);
    assert_eq!((t.as_str(), l.as_str()), ("y(k) = 1 - K a^k", "y(k) = 1 - K a^{k}"));
    assert_eq!(shown("-K z/(z - a)", &["K", "a"]).0, "y(k) = -K a^k");
    let (t, l) = shown("-(a/b) z/(z - a)", &["a", "b"]);
    assert_eq!((t.as_str(), l.as_str()), ("y(k) = -(a / b) a^k", "y(k) = -\\frac{a}{b} a^{k}"));
    check_series_at("z/(z - 1) - K z/(z - a)", &["K", "a"], &[("K", "3/2"), ("a", "-2/7")]);
}

// A coefficient that is a sum is grouped as a factor and subtracted whole;
// one that is a fraction of parameters is grouped in text, not in LaTeX.
// (a + b) z/(z - a) ↔ (a + b) a^k; z/((a + 1)(z - a)) ↔ a^k/(a + 1).
#[test]
fn a_coefficient_that_is_a_sum_or_a_fraction_is_grouped() {
    let (t, l) = shown("(a + b) z/(z - a)", &["a", "b"]);
    assert_eq!((t.as_str(), l.as_str()), ("y(k) = (a + b) a^k", "y(k) = (a + b) a^{k}"));
    let (t, l) = shown("z/(z - 1) - (a + b) z/(z - a)", &["a", "b"]);
    assert_eq!((t.as_str(), l.as_str()), ("y(k) = 1 - (a + b) a^k", "y(k) = 1 - (a + b) a^{k}"));
    let (t, l) = shown("(a/b) z/(z - a)", &["a", "b"]);
    assert_eq!((t.as_str(), l.as_str()), ("y(k) = (a / b) a^k", "y(k) = \\frac{a}{b} a^{k}"));
    let (t, l) = shown("z/((a + 1)(z - a))", &["a"]);
    assert_eq!(
        (t.as_str(), l.as_str()),
        ("y(k) = (1 / (a + 1)) a^k", "y(k) = \\frac{1}{a + 1} a^{k}")
    );
    // An exact fraction before a factor is grouped too: 4/(3z) ↔ (4/3)δ(k - 1).
    let (t, l) = shown("4/(3z)", &[]);
    assert_eq!(
        (t.as_str(), l.as_str()),
        ("y(k) = (4/3)δ(k - 1)", "y(k) = \\frac{4}{3} \\delta(k - 1)")
    );
    check_series_at("z/(z - 1) - (a + b) z/(z - a)", &["a", "b"], &[("a", "1/3"), ("b", "5")]);
}

// A pole that is negative or a fraction is grouped as the base of k in
// every notation; a number after a coefficient is grouped against it.
// z/(z + a) ↔ (-a)^k, z/(z - 1/3) ↔ (1/3)^k, 6z/(z - 0.5) ↔ 6 (0.5)^k.
#[test]
fn a_negative_or_fractional_pole_is_grouped() {
    let cases: [(&str, &[&str], &str, &str); 7] = [
        ("z/(z + a)", &["a"], "y(k) = (-a)^k", "y(k) = (-a)^{k}"),
        ("-z/(z + a)", &["a"], "y(k) = -(-a)^k", "y(k) = -(-a)^{k}"),
        ("z/(z - 1/3)", &[], "y(k) = (1/3)^k", "y(k) = \\left(\\frac{1}{3}\\right)^{k}"),
        ("z/(z + 1/3)", &[], "y(k) = (-1/3)^k", "y(k) = \\left(-\\frac{1}{3}\\right)^{k}"),
        ("z/(z - a/3)", &["a"], "y(k) = (a/3)^k", "y(k) = \\left(\\frac{a}{3}\\right)^{k}"),
        ("6z/(z - 0.5)", &[], "y(k) = 6(0.5)^k", "y(k) = 6(0.5)^{k}"),
        ("(4/3) z/(z - 2)", &[], "y(k) = (4/3)(2)^k", "y(k) = \\frac{4}{3}(2)^{k}"),
    ];
    for (s, params, text, latex) in cases {
        assert_eq!(shown(s, params), (text.to_string(), latex.to_string()), "{s}");
    }
    check_series_at("z/(z + a)", &["a"], &[("a", "3/4")]);
    check_series_at("z/(z - a/3)", &["a"], &[("a", "-5/2")]);
}

// Repeated poles: z/(z - p)^2 ↔ k p^(k-1) = (1/p) k p^k and z/(z - p)^3 ↔
// C(k, 2) p^(k-2) = (k^2 - k)/(2p^2) p^k; for p = -1/3, k (-1/3)^(k-1) =
// -3k (-1/3)^k.
#[test]
fn repeated_poles_give_powers_of_k_before_the_pole() {
    let (t, l) = shown("z/(z - a)^2", &["a"]);
    assert_eq!((t.as_str(), l.as_str()), ("y(k) = (1 / a)k a^k", "y(k) = \\frac{1}{a} k a^{k}"));
    assert_eq!(shown("-K z/(z - a)^2", &["K", "a"]).0, "y(k) = -(K / a)k a^k");
    let (t, l) = shown("z/(z + 1/3)^2", &[]);
    assert_eq!(
        (t.as_str(), l.as_str()),
        ("y(k) = -3k (-1/3)^k", "y(k) = -3 k \\left(-\\frac{1}{3}\\right)^{k}")
    );
    let (t, l) = shown("z/(z - a)^3", &["a"]);
    assert_eq!(t, "y(k) = ((1 / (2a^2))k^2 - (1 / (2a^2))k) a^k");
    assert_eq!(l, "y(k) = \\left(\\frac{1}{2 a^{2}} k^{2} - \\frac{1}{2 a^{2}} k\\right) a^{k}");
    check_series_at("-K z/(z - a)^2", &["K", "a"], &[("K", "2"), ("a", "-3/5")]);
    check_series_at("z/(z - a)^3", &["a"], &[("a", "7/3")]);
}

// Oscillations with a symbolic radius and angle. z/(z^2 + a^2): ρ = a,
// θ = π/2, y(k) = a^(k-1) sin(kπ/2). z/(z^2 + z + 1): θ = 2π/3, y(k) =
// sin(kθ)/sin θ = (2/√3) sin(2kπ/3). z/(z^2 + z + a): ρ = √a, cos θ =
// -1/(2√a), 1/(ρ sin θ) = 2/√(4a - 1) = 4√(a - 1/4)/(4a - 1). The table's
// z e^{-aT} sin(wT)/(z^2 - 2e^{-aT} cos(wT) z + e^{-2aT}) ↔ e^{-akT} sin(kwT).
#[test]
fn oscillations_print_radius_angle_and_amplitude_from_the_tree() {
    let (t, l) = shown("z/(z^2 + a^2)", &["a"]);
    assert_eq!(t, "y(k) = (1 / a) a^k sin(kπ/2)");
    assert_eq!(l, "y(k) = \\frac{1}{a} a^{k} \\sin\\left(\\frac{k\\pi}{2}\\right)");
    assert_eq!(shown("-z/(z^2 + a^2)", &["a"]).0, "y(k) = -(1 / a) a^k sin(kπ/2)");
    let (t, l) = shown("z/(z^2 + z + 1)", &[]);
    assert_eq!(t, "y(k) = (2 sqrt(3)/3) sin(2kπ/3)");
    assert_eq!(l, "y(k) = \\frac{2 \\sqrt{3}}{3} \\sin\\left(\\frac{2k\\pi}{3}\\right)");
    let table = "z exp(-a T) sin(w T)/(z^2 - 2 exp(-a T) cos(w T) z + exp(-2 a T))";
    let (t, l) = shown(table, &["a", "w", "T"]);
    assert_eq!(t, "y(k) = exp(-T a)^k sin(k T w)");
    assert_eq!(l, "y(k) = (e^{-T a})^{k} \\sin\\left(k T w\\right)");
    // A number in the angle leads: sin(2k T w), not sin(k 2T w).
    let (t, _) = shown("z sin(2 w T)/(z^2 - 2 z cos(2 w T) + 1)", &["w", "T"]);
    assert_eq!(t, "y(k) = sin(2k T w)");
    let (t, l) = shown("z/(z^2 + z + a)", &["a"]);
    assert_eq!(t, "y(k) = (4 sqrt(a - 0.25) / (4a - 1)) sqrt(a)^k sin(k acos(-1 / (2 sqrt(a))))");
    assert_eq!(
        l,
        "y(k) = \\frac{4 \\sqrt{a - 0.25}}{4 a - 1} \\sqrt{a}^{k} \
         \\sin\\left(k \\arccos\\left(-\\frac{1}{2 \\sqrt{a}}\\right)\\right)"
    );
    check_series_at("-z/(z^2 + a^2)", &["a"], &[("a", "2/3")]);
}

// Impulses subtract their negative coefficients. Y(z)/z = (z + a)/(z^3 (z -
// 2a)): the residue at 2a is 3a/(8a^3) = 3/(8a^2), and (z + a)/(z - 2a) =
// -1/2 - (3/(4a))z - (3/(8a^2))z^2 - … gives the impulses at k = 2, 1, 0.
#[test]
fn impulses_with_negative_coefficients_are_subtracted() {
    let (t, l) = shown("(z + a)/(z^2 (z - 2a))", &["a"]);
    assert_eq!(
        t,
        "y(k) = (3 / (8a^2)) (2a)^k - (3 / (8a^2))δ(k) - (3 / (4a))δ(k - 1) - 0.5δ(k - 2)"
    );
    assert_eq!(
        l,
        "y(k) = \\frac{3}{8 a^{2}} (2 a)^{k} - \\frac{3}{8 a^{2}} \\delta(k) \
         - \\frac{3}{4 a} \\delta(k - 1) - 0.5 \\delta(k - 2)"
    );
    let y = inverse_z_sym(&tf("a/z", &["a"])).unwrap();
    assert!(y.mathml().contains("<mi>δ</mi>"), "{}", y.mathml());
}

// The time form is the same tree in t = kT: k = t/T in the exponent and
// the angle. (z + 1)/(z(z - 0.5)) ↔ 6 (0.5)^k - 6δ(k) - 2δ(k - 1) with
// T = 1/2: k = 2t, δ(k - 1) = δ(t - 0.5). z/(z^2 + 1) ↔ sin(kπ/2) with
// T = 3/10: kπ/2 = (10t/3)(π/2) = 5tπ/3.
#[test]
fn the_time_form_is_the_same_tree_in_t() {
    let y = inverse_z_sym(&tf("(z + 1)/(z(z - 0.5))", &[])).unwrap();
    assert_eq!(y.expr(), "6(0.5)^k - 6δ(k) - 2δ(k - 1)");
    assert_eq!(y.time_expr(&q("1/2")).unwrap(), "6(0.5)^(2t) - 6δ(t) - 2δ(t - 0.5)");
    let y = inverse_z_sym(&tf("z/(z^2 + 1)", &[])).unwrap();
    assert_eq!(y.time_expr(&q("3/10")).unwrap(), "sin(5tπ/3)");
    assert_eq!(
        y.time_to_expr(&q("3/10")).unwrap().latex(&zplane_poly::expr::NumFormat::default()),
        "\\sin\\left(\\frac{5t\\pi}{3}\\right)"
    );
    let y = inverse_z_sym(&tf("z/(z^2 + z + a)", &["a"])).unwrap();
    let t = y.time_expr(&q("3/10")).unwrap();
    assert!(t.ends_with("sqrt(a)^(t/0.3) sin((t/0.3) acos(-1 / (2 sqrt(a))))"), "{t}");
    assert!(y.time_expr(&q("-1")).is_err());
}

// The closed form's tree is the sum of its terms' trees.
#[test]
fn the_closed_form_is_the_sum_of_the_term_trees() {
    let y = inverse_z_sym(&tf("(z^2 + a)/((z - a)^3 (z - 1))", &["a"])).unwrap();
    let parts: Vec<zplane_poly::expr::Expr> = y.terms().iter().map(|t| t.to_expr()).collect();
    assert_eq!(zplane_poly::expr::Expr::sum(parts), y.to_expr());
}

/// Whether the tags of a MathML fragment nest properly.
fn well_formed(m: &str) -> bool {
    let mut stack: Vec<&str> = Vec::new();
    for tag in m.split('<').skip(1).map(|t| t.split('>').next().unwrap_or("")) {
        match tag.strip_prefix('/') {
            Some(close) if stack.pop() != Some(close) => return false,
            Some(_) => {}
            None => stack.push(tag.split(' ').next().unwrap_or(tag)),
        }
    }
    stack.is_empty()
}

// MathML from the same tree: every shape above (impulses, fraction and
// negative poles, repeated poles, the three kinds of angle) is well formed,
// and the grouped pole of (1/3)^k is fenced.
#[test]
fn mathml_of_every_shape_is_well_formed() {
    let cases: [(&str, &[&str]); 7] = [
        ("(z + a)/(z^2 (z - 2a))", &["a"]),
        ("z/(z - 1/3)", &[]),
        ("-z/(z + a)", &["a"]),
        ("z/(z - a)^3", &["a"]),
        ("z/(z^2 + z + 1)", &[]),
        ("z/(z^2 + z + a)", &["a"]),
        ("z sin(w T)/(z^2 - 2 z cos(w T) + 1)", &["w", "T"]),
    ];
    for (s, params) in cases {
        let m = inverse_z_sym(&tf(s, params)).unwrap().mathml();
        assert!(well_formed(&m), "{s}: {m}");
    }
    let m = inverse_z_sym(&tf("z/(z - 1/3)", &[])).unwrap().mathml();
    assert!(m.contains("<msup><mrow><mo>(</mo><mfrac><mn>1</mn><mn>3</mn></mfrac><mo>)</mo></mrow><mi>k</mi></msup>"), "{m}");
}
