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
fn roots_that_print_alike_get_more_digits() {
    // (z^2 - 0.4z + 0.2)(z^2 - 0.4z + 0.2000001): 0.2 ± 0.4j and
    // 0.2 ± (sqrt(16000010)/10000)j = 0.2 ± 0.40000012499998j (SymPy's
    // roots, 16000010 = 2·5·13·123077 square-free; mpmath's value): at six
    // digits the upper two (and the lower two) print alike, at seven they
    // do not.
    assert_snapshot!(ok(&["roots", "(z^2 - 0.4z + 0.2)(z^2 - 0.4z + 0.2000001)"]), @r"
    z^4 - 0.8z^3 + 0.5600001z^2 - 0.16000004z + 0.04000002 = (z^2 - 0.4z + 0.2)(z^2 - 0.4z + 0.2000001)

    root              |z|       multiplicity  exact
    0.2 + 0.4000001j  0.447214  1             0.2 + (sqrt(16000010)/10000)j
    0.2 + 0.4j        0.447214  1             0.2 + 0.4j
    0.2 - 0.4j        0.447214  1             0.2 - 0.4j
    0.2 - 0.4000001j  0.447214  1             0.2 - (sqrt(16000010)/10000)j
    ");
}

#[test]
fn roots_that_are_the_same_double_are_marked_and_told_apart() {
    // (z - 1)(z^2 - 2z + 1 - 2e-40): 1 + sqrt(2)e-20, 1, 1 - sqrt(2)e-20
    // (the quadratic formula), all 1.0 as doubles (mpmath,
    // benches/peers/square_split_sympy.py), in decreasing exact order.
    let e20 = format!("1{}", "0".repeat(20));
    let s = ok(&["roots", "(z - 1)(z^2 - 2z + 1 - 2e-40)"]);
    let rows: Vec<&str> = s.lines().skip(3).collect();
    assert_eq!(
        rows,
        [
            format!("1 *   1    1             1 + sqrt(2)/{e20}"),
            "1 *   1    1             1".to_string(),
            format!("1 *   1    1             1 - sqrt(2)/{e20}"),
            String::new(),
            "* distinct roots whose values are the same double: the exact column tells them apart"
                .to_string(),
        ]
    );
    // z^3 - 3z + 2 - 3e-40 = (z - 1)^2 (z + 2) - 3e-40, irreducible (no
    // factorization printed): roots near 1 ± 1e-20 (3(z - 1)^2 = 3e-40 to
    // first order) and -2, the first two both 1.0 as doubles. Without a
    // closed form their certified algebraic numbers tell them apart: the
    // isolating intervals (1, 2) and (0, 1).
    let s = ok(&["roots", "z^3 - 3z + 2 - 3e-40"]);
    let rows: Vec<&str> = s.lines().skip(3).collect();
    assert!(rows[0].starts_with("1 *") && rows[0].contains(" in (1, 2) "), "{s}");
    assert!(rows[1].starts_with("1 *") && rows[1].contains(" in (0, 1) "), "{s}");
    assert!(rows[2].starts_with("-2 ") && !rows[2].contains("root of"), "{s}");
    assert!(rows[4].starts_with("* distinct roots"), "{s}");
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
