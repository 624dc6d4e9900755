//! Bad input exits 2 with a message on stderr that begins `error:`, names
//! the position and says what was expected; nothing panics.

use insta::assert_snapshot;

use crate::zplane;

/// Runs a bad input and checks the common rules; returns stderr.
fn bad(args: &[&str]) -> String {
    let r = zplane(args);
    assert_eq!(r.code, 2, "{args:?}: {r:?}");
    assert!(r.stdout.is_empty(), "{args:?}: {r:?}");
    assert!(r.stderr.starts_with("error:"), "{args:?}: {r:?}");
    assert!(!r.stderr.contains("panicked"), "{args:?}: {r:?}");
    assert!(!r.stderr.contains("internal"), "{args:?}: {r:?}");
    r.stderr
}

#[test]
fn unbalanced_parenthesis_shows_a_caret() {
    assert_snapshot!(bad(&["tf", "(z - 1"]), @r"
    error: in <expr>, column 7: expected ')' to close the '(' at byte 0, found end of input
      (z - 1
            ^
    ");
}

#[test]
fn two_variables() {
    assert_snapshot!(bad(&["tf", "1/(z - s)"]), @r"
    error: in <expr>, column 8: a second variable s; the expression already uses z (at byte 3) and one domain variable is allowed
      1/(z - s)
             ^
    ");
}

#[test]
fn undeclared_parameter() {
    let e = bad(&["tf", "K/(z - 1)"]);
    assert!(e.contains("column 1: unknown name 'K'"), "{e}");
    assert!(e.contains("--param"), "{e}");
}

#[test]
fn division_by_zero_polynomial() {
    assert_snapshot!(bad(&["tf", "1/(z - z)"]), @r"
    error: in <expr>, column 3: division by an expression that is identically zero
      1/(z - z)
        ^^^^^^^
    ");
}

#[test]
fn empty_and_oversized_input() {
    assert!(bad(&["tf", ""]).contains("empty input"));
    assert!(bad(&["tf", "z^1000000"]).contains("exponent too large"));
    assert!(bad(&["tf", "1e999999999 z"]).contains("literal exponent out of range"));
}

#[test]
fn bad_sample_period() {
    assert!(bad(&["tf", "1/(z - 0.5)", "--T", "-0.1"]).contains("expected a positive number"));
    assert!(bad(&["tf", "1/(z - 0.5)", "--T", "abc"]).contains("in --T"));
    assert!(bad(&["tf", "1/(s + 1)", "--T", "0.1"]).contains("s-domain"));
}

#[test]
fn usage_errors_exit_2() {
    // No command at all: the help follows the error line.
    assert!(bad(&[]).starts_with("error: a command was expected"));
    assert!(bad(&["frobnicate"]).contains("unrecognized subcommand"));
    assert!(bad(&["tf"]).contains("<EXPR>"));
    assert!(bad(&["tf", "z", "--form", "bogus"]).contains("invalid value 'bogus'"));
    assert!(bad(&["tf", "--bogus"]).contains("unexpected argument '--bogus'"));
}

#[test]
fn help_and_version_succeed() {
    let r = zplane(&["--help"]);
    assert_eq!(r.code, 0);
    assert!(r.stdout.contains("Usage: zplane"));
    let r = zplane(&["tf", "--help"]);
    assert_eq!(r.code, 0);
    assert!(r.stdout.contains("--form"));
    let r = zplane(&["--version"]);
    assert_eq!((r.code, r.stdout.trim()), (0, concat!("zplane ", env!("CARGO_PKG_VERSION"))));
}

#[test]
fn roots_bad_input() {
    assert!(bad(&["roots", "z - z"]).contains("identically zero"));
    assert_snapshot!(bad(&["roots", "1/(z - 1)"]), @r"
    error: in <poly>, column 1: expected a polynomial, found a ratio with a non-constant denominator
      1/(z - 1)
      ^^^^^^^^^
    ");
    assert!(bad(&["roots", "z^2 + s"]).contains("second variable"));
}

#[test]
fn stability_bad_input() {
    assert!(bad(&["stability", "z - z"]).contains("identically zero"));
    assert!(bad(&["stability", "s^2 + 1", "--test", "jury"]).contains("--test routh"));
    assert!(bad(&["stability", "z^2 + K"]).contains("unknown name 'K'"));
    assert!(bad(&["stability", "z^2 + K", "--param", "K,z"]).contains("not a parameter name"));
    assert!(bad(&["stability", "z^2 + K + a", "--param", "K"]).contains("unknown name 'a'"));
}

#[test]
fn w_plane_bad_input() {
    assert!(bad(&["w", "1/(w + 1)"]).contains("expected a function of z"));
    assert!(bad(&["unw", "1/(z + 1)"]).contains("expected a function of w"));
    assert!(bad(&["tf", "1/(z + 1)", "--form", "bode"]).contains("zplane w"));
    assert!(bad(&["tf", "1/(s + 1)", "--form", "zinv"]).contains("z-domain"));
}

#[test]
fn param_bad_input() {
    assert!(bad(&["tf", "K/(z - a)", "--param", "K"]).contains("unknown name 'a'"));
    assert!(bad(&["tf", "K/(z - 1)", "--param", "K", "--form", "zpk"]).contains("numeric roots"));
    assert!(bad(&["w", "K/(w - 1)", "--param", "K"]).contains("expected a function of z"));
    assert!(
        bad(&["c2d", "K/(s + 1)", "--T", "0.1", "--param", "K", "--delay", "0.05"])
            .contains("dead time")
    );
}

#[test]
fn c2d_bad_input() {
    assert_snapshot!(bad(&["c2d", "s^2/(s + 1)", "--T", "0.1"]), @"error: in <expr>: G(s) is improper (numerator degree 2 exceeds denominator degree 1): zoh would need future inputs; a hold can only discretise a proper G(s)");
    assert!(bad(&["c2d", "1/(s + 1)"]).contains("--T <T>"));
    assert!(bad(&["c2d", "1/(s + 1)", "--T", "-1"]).contains("expected a positive number"));
    assert!(bad(&["c2d", "1/(s + 1)", "--T", "0.1", "--delay", "-1"]).contains("non-negative"));
    assert!(bad(&["c2d", "1/(s + 1)", "--T", "0.1", "--method", "euler"]).contains("'euler'"));
    assert!(
        bad(&["c2d", "(s + 1)/(s + 2)", "--T", "0.1", "--method", "impulse", "--delay", "0.05"])
            .contains("direct feedthrough")
    );
    assert!(
        bad(&["c2d", "1/(s + 1)", "--T", "0.1", "--delay", "0.05", "--method", "foh"])
            .contains("dead time")
    );
    assert!(
        bad(&["c2d", "1/(s + 1)", "--T", "0.1", "--method", "tustin", "--prewarp", "100"])
            .contains("prewarping frequency")
    );
    assert!(bad(&["c2d", "1/(z - 1)", "--T", "0.1"]).contains("expected a function of s"));
    assert!(bad(&["c2d", "1/(s - s)", "--T", "0.1"]).contains("identically zero"));
}

#[test]
fn d2c_bad_input() {
    assert!(bad(&["d2c", "1/z", "--T", "0.1"]).contains("no continuous equivalent"));
    assert!(bad(&["d2c", "1/(z + 1)", "--T", "0.1", "--method", "tustin"]).contains("z = -1"));
    assert!(bad(&["d2c", "z^2/(z - 1)", "--T", "0.1"]).contains("not causal"));
    assert!(bad(&["d2c", "1/(s + 1)", "--T", "0.1"]).contains("expected a function of z"));
}

#[test]
fn analysis_bad_input() {
    assert!(bad(&["step", "z^2/(z - 0.5)"]).contains("causal"));
    assert!(bad(&["step", "1/(s + 1)"]).contains("expected a function of z"));
    assert!(bad(&["step", "1/(z - 0.5)", "--n", "0"]).contains("--n"));
    assert!(bad(&["invz", "z^3/(z - 0.5)"]).contains("causal"));
    assert!(bad(&["rlocus", "0/(z - 1)"]).contains("zero"));
    assert!(bad(&["bode", "1/(z - 0.5)"]).contains("needs --T"));
    assert!(bad(&["bode", "1/(w + 1)"]).contains("needs --T"));
    assert!(bad(&["bode", "1/(s + 1)", "--T", "0.1"]).contains("function of s"));
    assert!(bad(&["bode", "1/(z - 0.5)", "--T", "0.1", "--points", "1"]).contains("--points"));
}

#[test]
fn diagram_bad_input() {
    let dir = std::env::temp_dir().join(format!("zplane-cli-diagrams-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = |name: &str, text: &str| {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_string()
    };
    let typo = file("typo.zpd", "input R\nblok G R\n");
    let e = bad(&["diagram", &typo]);
    assert!(e.contains("line 2, column 1") && e.contains("'blok'") && e.contains("  ^"), "{e}");
    let mixed = file("mixed.zpd", "input R\nsum E +R -E2\nsampler E2 E\noutput Y E2\n");
    assert!(bad(&["diagram", &mixed]).contains("sum E adds the sampled signal E2"));
    assert!(bad(&["diagram", "no/such/file.zpd"]).contains("cannot read no/such/file.zpd"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn motor_bad_input() {
    assert!(bad(&["motor", "--set", "Xp=5"]).contains("unknown motor parameter `Xp`"));
    assert!(bad(&["motor", "--set", "Rp=-1"]).contains("must be positive"));
    assert!(bad(&["motor", "--set", "Rp=abc"]).contains("bad value `abc`"));
    assert!(bad(&["motor", "--set", "Rp"]).contains("expected NAME=VALUE"));
}

#[test]
fn bode_refuses_margins_above_the_margin_order_limit() {
    // Order 65 > AnyTf::MARGINS_MAX_ORDER = 64 (docs/cli.md, Limits).
    let r = zplane(&["bode", "1/(s + 1)^65"]);
    assert_eq!(r.code, 2, "{r:?}");
    assert!(
        r.stderr.starts_with(
            "error: the margins and bandwidth of a function of order 65 are above the margin order limit of 64"
        ),
        "{}",
        r.stderr
    );
}
