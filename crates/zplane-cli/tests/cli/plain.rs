//! Snapshots of the plain output: the forms the textbook prints.

use insta::assert_snapshot;

use crate::zplane;

fn ok(args: &[&str]) -> String {
    let r = zplane(args);
    assert_eq!(r.code, 0, "{args:?}: {r:?}");
    assert!(r.stderr.is_empty(), "{args:?}: {r:?}");
    r.stdout
}

#[test]
fn tf_poly_form() {
    // Example 4.3.11's transfer function, as the textbook writes it.
    assert_snapshot!(ok(&["tf", "(z^2 - z + 0.02)/(z^3 - 2.4z^2 + z - 0.4)"]), @r"
               z^2 - z + 0.02
    G(z) = ----------------------
           z^3 - 2.4z^2 + z - 0.4

    zeros  0.979583, 0.0204168
    poles  2, 0.2 ± 0.4j
    gain   1
    ");
}

#[test]
fn tf_zinv_form() {
    // 0.368z^-1/(1 - 0.368z^-1) in the backward shift, and back from positive powers.
    assert_snapshot!(ok(&["tf", "0.368/(z - 0.368)", "--form", "zinv", "--T", "0.5"]), @r"
             0.368z^-1
    G(z) = -------------
           1 - 0.368z^-1

    zeros  none
    poles  0.368
    gain   0.368
    T      0.5 s
    ");
}

#[test]
fn tf_latex() {
    assert_snapshot!(ok(&["tf", "--latex", "(z^2 - z + 0.02)/(z^3 - 2.4z^2 + z - 0.4)"]),
        @r"\frac{z^{2} - z + 0.02}{z^{3} - 2.4 z^{2} + z - 0.4}");
}

#[test]
fn roots_table() {
    // Example 4.3.11's poles (golden 002.4.3.11.poles).
    assert_snapshot!(ok(&["roots", "z^3 - 2.4z^2 + z - 0.4"]), @r"
    z^3 - 2.4z^2 + z - 0.4 = (z - 2)(z^2 - 0.4z + 0.2)

    root        |z|       multiplicity  exact
    2           2         1             2
    0.2 + 0.4j  0.447214  1             0.2 + 0.4j
    0.2 - 0.4j  0.447214  1             0.2 - 0.4j
    ");
}

#[test]
fn roots_with_irrational_closed_forms() {
    // z^2 - z + 1: 1/2 ± j sqrt(3)/2, on the unit circle.
    assert_snapshot!(ok(&["roots", "z^2 - z + 1"]), @r"
    z^2 - z + 1

    root             |z|  multiplicity  exact
    0.5 + 0.866025j  1    1             0.5 + (sqrt(3)/2)j
    0.5 - 0.866025j  1    1             0.5 - (sqrt(3)/2)j
    ");
}

#[test]
fn roots_of_a_quintic_without_closed_forms() {
    // z^5 - z - 1 has no rational roots; its real root is 1.1673039783 (plastic-like
    // number, checked independently with numpy.roots).
    let s = ok(&["roots", "z^5 - z - 1"]);
    assert!(s.lines().nth(3).unwrap().starts_with("1.1673  "), "{s}");
}

#[test]
fn roots_latex_from_the_exact_forms() {
    // (z - 1/3)^2 (z^2 - z + 1): the double rational root 1/3 and the pair
    // 1/2 ± (sqrt(3)/2) j (the quadratic formula, discriminant -3); the
    // forms are the library's trees, not re-typed text.
    assert_eq!(
        ok(&["roots", "--latex", "(z - 1/3)^2 (z^2 - z + 1)"]).lines().nth(1),
        Some(
            "0.5 + \\frac{\\sqrt{3}}{2} j, 0.5 - \\frac{\\sqrt{3}}{2} j, \\frac{1}{3}\\ (\\times 2)"
        )
    );
    // A purely imaginary pair, ±2 sqrt(2) j (z^2 + 8).
    assert_eq!(
        ok(&["roots", "--latex", "z^2 + 8"]).lines().nth(1),
        Some("2 \\sqrt{2} j, -2 \\sqrt{2} j")
    );
}
