//! Snapshots of printed polynomials and rational functions: exact decimals,
//! fractions, z^-1 forms, LaTeX and fixed precision.

use insta::assert_snapshot;
use zplane::prelude::*;

fn q(s: &str) -> Poly<Q> {
    s.parse().unwrap()
}

#[test]
fn exact_decimals_stay_decimals() {
    // Example 4.3.11's polynomials as the textbook prints them.
    assert_snapshot!(q("z^3 - 2.4z^2 + z - 0.4"), @"z^3 - 2.4z^2 + z - 0.4");
    assert_snapshot!(q("z^2 - z + 0.02"), @"z^2 - z + 0.02");
    // Example 4.5.4's characteristic polynomial at K = 0.1: 0.368 is exact.
    assert_snapshot!(q("z^2 + (0.632 - 1.368)z + 0.368"), @"z^2 - 0.736z + 0.368");
}

#[test]
fn fractions_that_are_not_decimals() {
    // 2.736/6.32 = 171/395 (golden 002.4.5.4.K_range).
    assert_snapshot!(q("2.736/6.32 z - 1/3"), @"171/395 z - 1/3");
    assert_snapshot!(q("2.736/6.32 z - 1/3").latex(), @r"\frac{171}{395} z - \frac{1}{3}");
}

#[test]
fn backward_shift_forms() {
    // Example 4.5.1: 1 - 3/4 z^-1 + 1/8 z^-2 (3/4 and 1/8 are finite decimals).
    let p = q("1 - 3/4z^-1 + 1/8z^-2");
    assert_eq!(p.var(), Var::ZInv);
    assert_snapshot!(p, @"1 - 0.75z^-1 + 0.125z^-2");
    assert_snapshot!(p.latex(), @"1 - 0.75 z^{-1} + 0.125 z^{-2}");
}

#[test]
fn latex_powers_and_signs() {
    assert_snapshot!(q("z^3 - 2.4z^2 + z - 0.4").latex(), @"z^{3} - 2.4 z^{2} + z - 0.4");
    assert_snapshot!(q("-(s^2 + 2s)").with_var(Var::S).latex(), @"-s^{2} - 2 s");
}

#[test]
fn fixed_precision() {
    // {:.4} rounds every coefficient, exact or float.
    let p = q("z^2 - 1/3z + 2/7");
    assert_snapshot!(format!("{p:.4}"), @"z^2 - 0.3333z + 0.2857");
    let f = Poly::from_descending([1.0, -0.9048374180359595]);
    assert_snapshot!(format!("{f:.4}"), @"z - 0.9048");
    assert_snapshot!(format!("{:.4}", f.latex()), @"z - 0.9048");
}

#[test]
fn rational_functions_in_text_and_latex() {
    // 0.368z^-1/(1 - 0.368z^-1) reduces exactly to 0.368/(z - 0.368).
    let g = Tf::<Z, Q>::parse("0.368z^-1/(1 - 0.368z^-1)", Z::new(0.5)).unwrap();
    assert_snapshot!(g, @"0.368/(z - 0.368)");
    assert_snapshot!(g.latex(), @r"\frac{0.368}{z - 0.368}");
    // Example 4.3.11's G(z), a fraction with sums on both sides.
    let g = Tf::<Z, Q>::parse("(z^2 - z + 0.02)/(z^3 - 2.4z^2 + z - 0.4)", Z::new(1.0)).unwrap();
    assert_snapshot!(g, @"(z^2 - z + 0.02)/(z^3 - 2.4z^2 + z - 0.4)");
    // Coefficients that are not finite decimals stay exact fractions:
    // 1/(2.736s + 6.32) = (1/2.736)/(s + 6.32/2.736) = (125/342)/(s + 395/171).
    let g: Tf<S, Q> = "1/(2.736s + 6.32)".parse().unwrap();
    assert_snapshot!(g, @"(125/342)/(s + 395/171)");
}
