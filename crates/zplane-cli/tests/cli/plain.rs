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
fn roots_latex_marks_same_double_rows_without_a_closed_form() {
    // z^3 - 3z + 2 - 3e-40 = (z - 1)^2 (z + 2) - 3e-40: roots near
    // 1 ± 1e-20 (3(z - 1)^2 = 3e-40 to first order), both the double 1.0,
    // and -2; irreducible, so no closed form: the two are marked.
    let s = ok(&["roots", "--latex", "z^3 - 3z + 2 - 3e-40"]);
    let lines: Vec<&str> = s.lines().collect();
    assert_eq!(lines[1], "1\\ (\\ast), 1\\ (\\ast), -2", "{s}");
    assert!(lines[2].starts_with("% (\\ast) distinct roots whose values are the same double"));
    // With closed forms (1 ± sqrt(2)·10^-20 and 1) nothing is marked: the
    // forms differ.
    let s = ok(&["roots", "--latex", "(z - 1)(z^2 - 2z + 1 - 2e-40)"]);
    assert_eq!(s.lines().count(), 2, "{s}");
    assert!(!s.contains("ast"), "{s}");
}

#[test]
fn pzmap_tells_apart_poles_that_print_alike() {
    // Poles 1.0000002 and 1.0000001 exactly (rational roots): at six digits
    // both print 1, at eight they differ. --T 0.1: s = ln(z)/T =
    // 10·ln(1.0000002) = 1.99999980e-6 and 10·ln(1.0000001) = 9.9999995e-7
    // (ln(1 + x) = x - x^2/2 + ...), which differ at six digits already.
    let s = ok(&["pzmap", "--T", "0.1", "1/((z - 1.0000001)(z - 1.0000002))"]);
    let rows: Vec<&str> = s.lines().skip(2).take(3).collect();
    assert_eq!(
        rows,
        [
            "pole       |z|  multiplicity  exact      s = ln(z)/T",
            "1.0000002  1    1             1.0000002  2e-6",
            "1.0000001  1    1             1.0000001  1e-6",
        ],
        "{s}"
    );
}

#[test]
fn pzmap_marks_poles_that_are_the_same_double() {
    // (z - 1)(z^2 - 2z + 1 - 2e-40): poles 1 + sqrt(2)e-20, 1,
    // 1 - sqrt(2)e-20 (the quadratic formula), all the double 1.0: marked,
    // told apart by the exact column, with the note of `roots`.
    let e20 = format!("1{}", "0".repeat(20));
    let s = ok(&["pzmap", "1/((z - 1)(z^2 - 2z + 1 - 2e-40))"]);
    let rows: Vec<&str> = s.lines().skip(3).take(5).collect();
    assert_eq!(
        rows,
        [
            format!("1 *   1    1             1 + sqrt(2)/{e20}"),
            "1 *   1    1             1".to_string(),
            format!("1 *   1    1             1 - sqrt(2)/{e20}"),
            String::new(),
            "* distinct roots whose values are the same double: the exact column tells them apart"
                .to_string(),
        ],
        "{s}"
    );
    // Without closed forms (z^3 - 3z + 2 - 3e-40, roots near 1 ± 1e-20 and
    // -2 as above) the certified algebraic numbers, isolating intervals
    // (1, 2) and (0, 1), tell them apart.
    let s = ok(&["pzmap", "1/(z^3 - 3z + 2 - 3e-40)"]);
    let rows: Vec<&str> = s.lines().skip(3).collect();
    assert!(rows[0].starts_with("1 *") && rows[0].contains(" in (1, 2) "), "{s}");
    assert!(rows[1].starts_with("1 *") && rows[1].contains(" in (0, 1) "), "{s}");
    assert!(rows[2].starts_with("-2 ") && !rows[2].contains("root of"), "{s}");
}

#[test]
fn tf_zeros_and_poles_lines_tell_roots_apart() {
    // Zeros 1.0000001 and 1.0000002 (exact): eight digits tell them apart.
    // Poles 1 ± sqrt(2)e-20 and 0.5 (the quadratic formula): the first two
    // are the double 1.0, so the line writes their closed forms.
    let e20 = format!("1{}", "0".repeat(20));
    let s = ok(&["tf", "(z - 1.0000001)(z - 1.0000002)/((z - 0.5)(z^2 - 2z + 1 - 2e-40))"]);
    let line = |k: &str| s.lines().find(|l| l.starts_with(k)).unwrap_or_default().to_string();
    assert_eq!(line("zeros"), "zeros  1.0000002, 1.0000001", "{s}");
    assert_eq!(line("poles"), format!("poles  1 + sqrt(2)/{e20}, 1 - sqrt(2)/{e20}, 0.5"), "{s}");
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
