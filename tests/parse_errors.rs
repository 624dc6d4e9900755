//! Bad input gets an error that says where and what was expected, never a
//! panic. Spans are byte offsets into the input.

use zplane::poly::ParseError;
use zplane::poly::parse::{ParseOptions, parse_expr, parse_ratio_q};
use zplane::prelude::*;

fn err(input: &str) -> ParseError {
    match input.parse::<Poly<Q>>() {
        Ok(p) => panic!("{input:?} parsed to {p}, an error was expected"),
        Err(e) => e,
    }
}

#[test]
fn empty_input() {
    for input in ["", "   "] {
        let e = err(input);
        assert_eq!((e.start, e.end), (0, input.len()));
        assert!(e.message.contains("empty input"), "{}", e.message);
    }
}

#[test]
fn unbalanced_parentheses() {
    // A missing ')': the error sits at the end of input and names the '(' it closes.
    let e = err("(z - 1");
    assert_eq!(e.start, 6);
    assert!(e.message.contains("expected ')'"), "{}", e.message);
    assert!(e.message.contains("byte 0"), "{}", e.message);
    assert_eq!(e.render("(z - 1"), "(z - 1\n      ^");
    // A stray ')': the error spans it.
    let e = err("z - 1)");
    assert_eq!((e.start, e.end), (5, 6));
    assert!(e.message.contains("unbalanced ')'"), "{}", e.message);
    // An empty pair.
    let e = err("()");
    assert_eq!((e.start, e.end), (1, 2));
    assert!(e.message.contains("expected a number, a name or '('"), "{}", e.message);
}

#[test]
fn two_variables() {
    let e = err("z^2 + s");
    assert_eq!((e.start, e.end), (6, 7));
    assert!(e.message.contains("second variable s"), "{}", e.message);
    assert!(e.message.contains("uses z"), "{}", e.message);
}

#[test]
fn undeclared_parameter() {
    let e = err("z + K");
    assert_eq!((e.start, e.end), (4, 5));
    assert!(e.message.contains("unknown name 'K'"), "{}", e.message);
    // The library names no command-line flag: the CLI adds "--param".
    assert!(e.message.contains("declare it as a parameter"), "{}", e.message);
    assert!(!e.message.contains("--param"), "{}", e.message);
    // Declared, it parses.
    let opts = ParseOptions { params: vec!["K".into()], ..Default::default() };
    assert!(parse_expr("z + K", &opts).is_ok());
}

#[test]
fn non_integer_power() {
    let e = err("z^1.5");
    assert_eq!((e.start, e.end), (2, 5));
    assert!(e.message.contains("integer exponent"), "{}", e.message);
    let e = err("z^z");
    assert_eq!((e.start, e.end), (2, 3));
    assert!(e.message.contains("integer exponent"), "{}", e.message);
}

#[test]
fn division_by_the_zero_polynomial() {
    // The divisor z - z is identically zero; the span covers it (bytes 2..9).
    let e = parse_ratio_q("1/(z - z)").unwrap_err();
    assert_eq!((e.start, e.end), (2, 9));
    assert!(e.message.contains("identically zero"), "{}", e.message);
    let e = parse_ratio_q("(z - 1)/0").unwrap_err();
    assert_eq!((e.start, e.end), (8, 9));
    // A negative power of zero is the same mistake.
    let e = parse_ratio_q("(z - z)^-2").unwrap_err();
    assert!(e.message.contains("identically zero"), "{}", e.message);
}

#[test]
fn huge_exponents_and_literals() {
    // Past the parser's bound an exponent is refused, not left to exhaust memory.
    let e = err("z^100000");
    assert_eq!((e.start, e.end), (2, 8));
    assert!(e.message.contains("exponent too large"), "{}", e.message);
    let e = err("z^99999999999999999999999");
    assert!(e.message.contains("exponent too large"), "{}", e.message);
    let e = err("1e99999999999999999999");
    assert_eq!((e.start, e.end), (2, 22));
    assert!(e.message.contains("literal exponent out of range"), "{}", e.message);
    // A long literal is exact, not an overflow: 10^30 + 1 survives.
    let p: Poly<Q> = "1000000000000000000000000000001 z".parse().unwrap();
    assert_eq!(p.to_string(), "1000000000000000000000000000001z");
}

#[test]
fn ratios_are_not_polynomials() {
    let e = err("1/(z - 1)");
    assert_eq!((e.start, e.end), (0, 9));
    assert!(e.message.contains("expected a polynomial"), "{}", e.message);
}

#[test]
fn unknown_characters() {
    let e = err("z # 1");
    assert_eq!((e.start, e.end), (2, 3));
    assert!(e.message.contains("unexpected character '#'"), "{}", e.message);
    // A multi-byte character: the span is its bytes, the caret one column.
    let e = err("z ≤ 1");
    assert_eq!((e.start, e.end), (2, 5));
    assert_eq!(e.render("z ≤ 1"), "z ≤ 1\n  ^");
}

#[test]
fn dangling_operators() {
    for (input, at) in [("z +", 3), ("z^", 2), ("* z", 0), ("z - - ", 6)] {
        let e = err(input);
        assert_eq!(e.start, at, "{input:?}: {}", e.message);
        assert!(e.message.contains("expected"), "{input:?}: {}", e.message);
    }
}
