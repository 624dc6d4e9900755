//! The numeric inverse Z prints from the presentation tree, in the
//! spelling of the symbolic closed form: hostile poles (negative,
//! fractional, complex, repeated, zero, 1e±300) and digits 1 and 17, text,
//! LaTeX and MathML. Every expected closed form is a table pair worked by
//! hand in the comment beside it (`z/(z - p)^j ↔ C(k, j-1) p^(k-j+1)`,
//! `z^-d ↔ δ(k - d)`).

use zplane_poly::Q;
use zplane_sym::parse_ratio_sym;
use zplane_tf::analysis::{InverseZ, inverse_z, inverse_z_sym};
use zplane_tf::{Tf, Z};

fn exact(s: &str) -> InverseZ {
    inverse_z(&Tf::<Z, Q>::parse(s, Z::new(1.0)).unwrap()).unwrap()
}

fn float(s: &str) -> InverseZ {
    inverse_z(&Tf::<Z, f64>::parse(s, Z::new(1.0)).unwrap()).unwrap()
}

fn symbolic(s: &str) -> String {
    let r = parse_ratio_sym(s, &[]).unwrap();
    inverse_z_sym(&Tf::try_new(r.num, r.den, Z::new(1.0)).unwrap()).unwrap().to_string()
}

/// Whether every `<tag>` of the MathML is closed in order.
fn well_formed(m: &str) -> bool {
    let mut stack = Vec::new();
    let mut rest = m;
    while let Some(i) = rest.find('<') {
        let j = match rest[i..].find('>') {
            Some(j) => i + j,
            None => return false,
        };
        let tag = &rest[i + 1..j];
        if let Some(name) = tag.strip_prefix('/') {
            if stack.pop() != Some(name.to_string()) {
                return false;
            }
        } else if !tag.ends_with('/') {
            stack.push(tag.split(' ').next().unwrap_or("").to_string());
        }
        rest = &rest[j + 1..];
    }
    stack.is_empty()
}

/// Whether the braces and the \left/\right pairs of the LaTeX balance.
fn balanced(l: &str) -> bool {
    let mut depth = 0i32;
    for c in l.chars() {
        depth += match c {
            '{' => 1,
            '}' => -1,
            _ => 0,
        };
        if depth < 0 {
            return false;
        }
    }
    depth == 0 && l.matches("\\left").count() == l.matches("\\right").count()
}

#[test]
fn numeric_and_symbolic_spell_alike() {
    // Each input's closed form, worked by hand:
    // (z + 1)/(z(z - 0.5)) = 6z/(z - 0.5) - 6 - 2z^-1 ↔ 6(0.5)^k - 6δ(k) - 2δ(k - 1);
    // z/(z - 1/3) ↔ (1/3)^k; z/(z + 1/3) ↔ (-1/3)^k;
    // 4/(3z^2) = (4/3) z^-2 ↔ (4/3)δ(k - 2);
    // z/(z - 0.5)^2 = 2 · 0.5z/(z - 0.5)^2 ↔ 2k(0.5)^k;
    // z/(z - 0.5)^3 ↔ C(k, 2) 0.5^(k-2) = 4 · k(k - 1)/2 · 0.5^k = (2k^2 - 2k)(0.5)^k;
    // (z + 2)/(z + 1)^2: Y/z = 2/z - 2/(z + 1) - 1/(z + 1)^2, so
    // y = 2δ(k) - 2(-1)^k + k(-1)^k = (k - 2)(-1)^k + 2δ(k).
    let cases = [
        ("(z + 1)/(z(z - 0.5))", "y(k) = 6(0.5)^k - 6δ(k) - 2δ(k - 1)"),
        ("z/(z - 1/3)", "y(k) = (1/3)^k"),
        ("z/(z + 1/3)", "y(k) = (-1/3)^k"),
        ("4/(3z^2)", "y(k) = (4/3)δ(k - 2)"),
        ("z/(z - 0.5)^2", "y(k) = 2k(0.5)^k"),
        ("z/(z - 0.5)^3", "y(k) = (2k^2 - 2k)(0.5)^k"),
        ("(z + 2)/(z + 1)^2", "y(k) = (k - 2) (-1)^k + 2δ(k)"),
    ];
    for (s, want) in cases {
        assert_eq!(exact(s).to_string(), want, "{s}");
        assert_eq!(symbolic(s), want, "{s}");
    }
    // The same LaTeX: δ as \delta, a space after its coefficient, p^{k}.
    let y = exact("(z + 1)/(z(z - 0.5))");
    assert_eq!(y.latex().to_string(), "y(k) = 6(0.5)^{k} - 6 \\delta(k) - 2 \\delta(k - 1)");
}

#[test]
fn float_digits_one_and_seventeen() {
    // z/(z - 1/3) with a float pole ↔ p^k, p = 0.3333333333.
    let y = float("z/(z - 0.3333333333)");
    assert_eq!(format!("{y:.1}"), "y(k) = 0.3^k");
    // At 17 digits the float residue p/p = 1 shows any last-bit error
    // (within 2e-16 of 1); a residue of exactly 1 is left out.
    let t = format!("{y:.17}");
    let ok = match t.trim_start_matches("y(k) = ").split_once('(') {
        Some((c, p)) => (c.parse::<f64>().unwrap() - 1.0).abs() <= 2e-16 && p == "0.3333333333)^k",
        None => t == "y(k) = 0.3333333333^k",
    };
    assert!(ok, "{t}");
    // 4z/(3(z - 0.5)) ↔ (4/3)(0.5)^k: 1.33333 at six digits, 1 at one digit
    // (the coefficient that rounds to 1 is left out, as a 1 is).
    let y = float("4z/(3(z - 0.5))");
    assert_eq!(y.to_string(), "y(k) = 1.33333(0.5)^k");
    assert_eq!(format!("{y:.1}"), "y(k) = 0.5^k");
    assert_eq!(format!("{y:.17}"), "y(k) = 1.3333333333333333(0.5)^k");
    // Digits beyond 17 are 17; 0 is 1.
    assert_eq!(y.expr(40), y.expr(17));
    assert_eq!(y.expr(0), y.expr(1));
}

#[test]
fn oscillations_are_calls() {
    // z/(z^2 + 1) = (1/2j)(z/(z - j) - z/(z + j)) ↔ sin(kπ/2) = cos(kπ/2 - π/2),
    // π/2 = 1.5707963…
    let y = float("z/(z^2 + 1)");
    assert_eq!(y.to_string(), "y(k) = cos(1.5708k - 1.5708)");
    assert_eq!(y.latex().to_string(), "y(k) = \\cos\\left(1.5708 k - 1.5708\\right)");
    assert_eq!(format!("{y:.1}"), "y(k) = cos(2k - 2)");
    // z/(z^2 - z + 0.5): poles 0.5 ± 0.5j = r e^{±jπ/4}, r = 1/√2 = 0.7071068;
    // residue of Y/z at p is 1/(p - p̄) = -j, so y = 2|−j| r^k cos(kπ/4 - π/2).
    let y = float("z/(z^2 - z + 0.5)");
    assert_eq!(y.to_string(), "y(k) = 2(0.707107)^k cos(0.785398k - 1.5708)");
    // Repeated pair, two powers of k: each its own term, k first.
    let y = float("z/(z^2 - z + 0.5)^2");
    let t = y.to_string();
    assert!(t.starts_with("y(k) = 2.82843k(0.707107)^k cos(0.785398k + 2.35619) + "), "{t}");
}

#[test]
fn huge_and_tiny_poles_print_scientific() {
    // z/(z - 1e300) ↔ (1e300)^k exactly: the exact pole prints all its digits
    // (an exact rational is exact); 1e-300 as a fraction.
    let t = exact("z/(z - 1e300)").to_string();
    assert_eq!(t, format!("y(k) = 1{}^k", "0".repeat(300)));
    // Float coefficients of either size print in scientific notation, a
    // space before the next factor: the impulse 1e300 δ(k - 1) of 1e300/z,
    // and -1.5e-300 δ(k - 1) of -1.5e-300/z.
    let y = float("1e300/z");
    assert_eq!(y.to_string(), "y(k) = 1e300 δ(k - 1)");
    assert_eq!(y.latex().to_string(), "y(k) = 1 \\times 10^{300} \\delta(k - 1)");
    let y = float("-1.5e-300/z");
    assert_eq!(y.to_string(), "y(k) = -1.5e-300 δ(k - 1)");
}

#[test]
fn latex_and_mathml_are_well_formed() {
    for s in [
        "(z + 1)/(z(z - 0.5))",
        "z/(z + 1/3)",
        "z/(z - 0.5)^3",
        "z/(z^2 - z + 0.5)^2",
        "1e300/z",
        "(z + 2)/(z + 1)^2",
    ] {
        for y in [exact(s), float(s)] {
            for d in [1, 6, 17] {
                let m = y.mathml(d);
                assert!(well_formed(&m), "{s}: {m}");
                assert!(m.contains("<mo>=</mo>"), "{s}: {m}");
                let l = format!("{:.*}", d, y.latex());
                assert!(balanced(&l), "{s}: {l}");
            }
        }
    }
}

#[test]
fn a_zero_closed_form_prints_zero() {
    // 0 ↔ 0.
    let y = exact("0/(z - 0.5)");
    assert_eq!(y.to_string(), "y(k) = 0");
    assert_eq!(
        y.mathml(6),
        "<mrow><mrow><mi>y</mi><mo>\u{2061}</mo><mrow><mo>(</mo><mi>k</mi><mo>)</mo></mrow></mrow><mo>=</mo><mn>0</mn></mrow>"
    );
}
