//! The LaTeX to MathML converter: it never panics, and what it accepts is
//! well-formed markup.

use proptest::prelude::*;
use zplane_motor::report::{MathStyle, latex_to_mathml};

/// Tags opened and closed in order: a simple stack check of the element
/// structure (the converter writes no self-closing tags and no `<` in text).
fn balanced(s: &str) -> bool {
    let mut stack: Vec<&str> = Vec::new();
    let mut rest = s;
    while let Some(i) = rest.find('<') {
        rest = &rest[i + 1..];
        let Some(j) = rest.find('>') else { return false };
        let tag = &rest[..j];
        rest = &rest[j + 1..];
        if let Some(name) = tag.strip_prefix('/') {
            if stack.pop() != Some(name) {
                return false;
            }
        } else {
            let name = tag.split_whitespace().next().unwrap_or("");
            stack.push(name);
        }
    }
    stack.is_empty()
}

/// Characters and commands that the converter treats specially, so that
/// random input reaches every branch and not only the error for an unknown
/// character.
fn token() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("{".to_string()),
        Just("}".to_string()),
        Just("^".to_string()),
        Just("_".to_string()),
        Just("&".to_string()),
        Just("\\\\".to_string()),
        Just("\\frac".to_string()),
        Just("\\sqrt".to_string()),
        Just("[".to_string()),
        Just("]".to_string()),
        Just("\\left(".to_string()),
        Just("\\right)".to_string()),
        Just("\\left.".to_string()),
        Just("\\right".to_string()),
        Just("\\begin{pmatrix}".to_string()),
        Just("\\end{pmatrix}".to_string()),
        Just("\\end{bmatrix}".to_string()),
        Just("\\text{".to_string()),
        Just("\\mathrm".to_string()),
        Just("\\hat".to_string()),
        Just("\\omega".to_string()),
        Just("\\cdot".to_string()),
        Just("\\,".to_string()),
        Just("\\".to_string()),
        Just("\\displaystyle".to_string()),
        Just("'".to_string()),
        Just("-".to_string()),
        Just(".".to_string()),
        "[a-zA-Z0-9 +=<>()|/]{1,3}",
        any::<char>().prop_map(|c| c.to_string()),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// Arbitrary strings: an error value or a `<math>` element, never a panic.
    #[test]
    fn never_panics_on_any_string(s in any::<String>()) {
        if let Ok(m) = latex_to_mathml(&s, MathStyle::Inline) {
            prop_assert!(m.starts_with("<math"));
        }
    }

    /// Strings made of the special tokens: never a panic, and accepted input
    /// gives balanced markup.
    #[test]
    fn never_panics_on_latex_like_input(parts in prop::collection::vec(token(), 0..24)) {
        let s = parts.concat();
        match latex_to_mathml(&s, MathStyle::Block) {
            Ok(m) => prop_assert!(balanced(&m), "unbalanced markup for {s:?}: {m}"),
            Err(e) => prop_assert!(!e.to_string().is_empty()),
        }
    }
}

/// Every formula form that the case study's derivations write converts.
#[test]
fn the_derivations_forms_convert() {
    let forms = [
        r"\frac{K_T T^2}{2 J_m} \frac{z^{-1}(1 + z^{-1})}{1 - 2 z^{-1} + z^{-2}}",
        r"\omega_n = \sqrt{\frac{K_e K_T}{J_m L_p}}",
        r"\zeta = \frac{R_p}{2 \omega_n L_p}",
        r"C_{3T} = 1 - \frac{1}{\sqrt{1 - \zeta^2}} e^{-\zeta \omega_n T} \sin\left(\omega_n \sqrt{1 - \zeta^2}\, T + \phi\right)",
        r"e^{-\frac{R_p}{L_p} T} \approx 0.8861",
        r"1.867 \times 10^{-4}",
        r"C_{LP}(z) = \frac{1 - e^{-\mathrm{BW} \cdot T}}{B_1} \cdot \frac{z - A_1}{z - 1}",
        r"\hat{R}_p = 4 R_p",
        r"\Phi = \begin{bmatrix} \Phi_{11} & \Phi_{12} \\ \Phi_{21} & \Phi_{22} \end{bmatrix}",
        r"\frac{I_a(w)}{E_{dis}(w)} = K \cdot \frac{w \left(1 - \frac{w}{10000}\right)}{\left(1 + \frac{w}{635.51}\right)}",
        r"\varphi = \arccos \zeta",
        r"\text{rad/s}",
        r"\ln 2 + \exp(x) - \cos\theta",
    ];
    for f in forms {
        let m = latex_to_mathml(f, MathStyle::Block);
        assert!(m.is_ok(), "{f}: {m:?}");
        assert!(balanced(&m.unwrap_or_default()), "{f}");
    }
}
