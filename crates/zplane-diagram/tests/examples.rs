//! Examples 4.3.1–4.3.10 of the textbook chapter (seed 002, section 4.3) as
//! diagram files in `examples/diagrams/`: each symbolic result against the
//! textbook's (corrected where the golden file says the seed is wrong), and
//! Examples 4.3.1–4.3.5 numerically against the golden coefficients.

use insta::assert_snapshot;
use zplane_diagram::{Diagram, PulseTransfer, Reduction};
use zplane_tf::{S, Tf, Z};

fn load(name: &str) -> Diagram {
    let path = format!("{}/../../examples/diagrams/{name}.zpd", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    Diagram::parse(&text).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn reduce(name: &str) -> Reduction {
    load(name).reduce().unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// Text and LaTeX of `Y(z)`, then of `Y(z)/R(z)` or why it does not exist.
fn printed(r: &Reduction) -> String {
    let input = r.diagram().node(r.diagram().inputs()[0]).name().to_string();
    let ptf = match r.pulse_transfer(&input).unwrap() {
        PulseTransfer::Exists(f) => format!("{f}\n{}", f.latex()),
        other => other.to_string(),
    };
    format!("{r}\n{}\n{ptf}", r.latex())
}

/// Compares coefficients, highest power first as the golden file lists
/// them, relative to the largest coefficient of the polynomial.
fn assert_coeffs(what: &str, got_ascending: &[f64], want_descending: &[f64], rel: f64) {
    let got: Vec<f64> = got_ascending.iter().rev().copied().collect();
    assert_eq!(got.len(), want_descending.len(), "{what}: {got:?} vs {want_descending:?}");
    let scale = want_descending.iter().fold(0.0_f64, |m, c| m.max(c.abs()));
    for (g, w) in got.iter().zip(want_descending) {
        assert!((g - w).abs() <= rel * scale, "{what}: {got:?} vs {want_descending:?}");
    }
}

fn assert_tf(what: &str, tf: &Tf<Z, f64>, num: &[f64], den: &[f64]) {
    assert_coeffs(&format!("{what} num"), tf.num().coeffs(), num, 1e-6);
    assert_coeffs(&format!("{what} den"), tf.den().coeffs(), den, 1e-6);
}

#[test]
fn every_example_has_a_file_that_parses_and_round_trips() {
    for n in 1..=10 {
        let name = format!("4.3.{n}");
        let d = load(&name);
        assert_eq!(Diagram::parse(&d.to_text()).unwrap(), d, "{name}");
    }
    for name in
        ["4.3.1-numeric", "4.3.2-numeric", "4.3.3-numeric", "4.3.4-numeric", "4.3.5-numeric"]
    {
        let d = load(name);
        assert_eq!(Diagram::parse(&d.to_text()).unwrap(), d, "{name}");
    }
}

// Each symbolic test pins the textbook's printed result (golden records
// 002.4.3.N); insta keeps the text and LaTeX together.

#[test]
fn example_4_3_1_sampler_between_the_blocks() {
    let r = reduce("4.3.1");
    assert_eq!(r.pulse_tf().unwrap().rhs(), "G1(z)G2(z)");
    assert_snapshot!(printed(&r), @r"
    Y(z) = G1(z)G2(z)U(z)
    Y(z) = G_{1}(z)G_{2}(z)U(z)
    Y(z)/U(z) = G1(z)G2(z)
    \frac{Y(z)}{U(z)} = G_{1}(z)G_{2}(z)
    ");
}

#[test]
fn example_4_3_2_no_sampler_between_the_blocks() {
    let r = reduce("4.3.2");
    assert_eq!(r.pulse_tf().unwrap().rhs(), "G1G2(z)");
    assert_snapshot!(printed(&r), @r"
    Y(z) = G1G2(z)U(z)
    Y(z) = G_{1}G_{2}(z)U(z)
    Y(z)/U(z) = G1G2(z)
    \frac{Y(z)}{U(z)} = G_{1}G_{2}(z)
    ");
}

#[test]
fn example_4_3_3_samplers_around_the_loop() {
    let r = reduce("4.3.3");
    assert_eq!(r.pulse_tf().unwrap().rhs(), "G(z)/(1 + G(z)H(z))");
    assert_snapshot!(printed(&r), @r"
    Y(z) = G(z)U(z)/(1 + G(z)H(z))
    Y(z) = \frac{G(z)U(z)}{1 + G(z)H(z)}
    Y(z)/U(z) = G(z)/(1 + G(z)H(z))
    \frac{Y(z)}{U(z)} = \frac{G(z)}{1 + G(z)H(z)}
    ");
}

#[test]
fn example_4_3_4_same_structure() {
    // The text calls it F(z) = Y(z)/G(z); it is Y(z)/U(z) (golden 002.4.3.4).
    let r = reduce("4.3.4");
    assert_eq!(r.pulse_tf().unwrap().to_string(), "Y(z)/U(z) = G(z)/(1 + G(z)H(z))");
    assert_snapshot!(printed(&r), @r"
    Y(z) = G(z)U(z)/(1 + G(z)H(z))
    Y(z) = \frac{G(z)U(z)}{1 + G(z)H(z)}
    Y(z)/U(z) = G(z)/(1 + G(z)H(z))
    \frac{Y(z)}{U(z)} = \frac{G(z)}{1 + G(z)H(z)}
    ");
}

#[test]
fn example_4_3_5_hold_in_unity_feedback() {
    let r = reduce("4.3.5");
    assert_eq!(r.atoms()[0].definition(), "(1 - z^-1) Z{G(s)/s}");
    assert_snapshot!(printed(&r), @r"
    Y(z) = GhG(z)U(z)/(1 + GhG(z))
    Y(z) = \frac{\mathrm{Gh}G(z)U(z)}{1 + \mathrm{Gh}G(z)}
    Y(z)/U(z) = GhG(z)/(1 + GhG(z))
    \frac{Y(z)}{U(z)} = \frac{\mathrm{Gh}G(z)}{1 + \mathrm{Gh}G(z)}
    ");
}

#[test]
fn example_4_3_6_error_sampled_continuous_feedback() {
    let r = reduce("4.3.6");
    // Golden 002.4.3.6: Y(z) = G(z) R(z) / (1 + GH(z)).
    assert_eq!(r.to_string(), "Y(z) = G(z)R(z)/(1 + GH(z))");
    assert_snapshot!(printed(&r), @r"
    Y(z) = G(z)R(z)/(1 + GH(z))
    Y(z) = \frac{G(z)R(z)}{1 + GH(z)}
    Y(z)/R(z) = G(z)/(1 + GH(z))
    \frac{Y(z)}{R(z)} = \frac{G(z)}{1 + GH(z)}
    ");
}

#[test]
fn example_4_3_7_error_and_output_sampled() {
    let r = reduce("4.3.7");
    // Golden 002.4.3.7: Y(z) = G(z) R(z) / (1 + G(z) H(z)).
    assert_eq!(r.to_string(), "Y(z) = G(z)R(z)/(1 + G(z)H(z))");
    assert_snapshot!(printed(&r), @r"
    Y(z) = G(z)R(z)/(1 + G(z)H(z))
    Y(z) = \frac{G(z)R(z)}{1 + G(z)H(z)}
    Y(z)/R(z) = G(z)/(1 + G(z)H(z))
    \frac{Y(z)}{R(z)} = \frac{G(z)}{1 + G(z)H(z)}
    ");
}

#[test]
fn example_4_3_8_no_pulse_transfer_function() {
    let r = reduce("4.3.8");
    // Golden 002.4.3.8: Y(z) = RG(z)/(1 + GH(z)); the seed writes HG(z),
    // the same atom (products of continuous blocks commute).
    assert_eq!(r.to_string(), "Y(z) = RG(z)/(1 + GH(z))");
    assert!(r.pulse_tf().is_err());
    assert_snapshot!(printed(&r), @r"
    Y(z) = RG(z)/(1 + GH(z))
    Y(z) = \frac{RG(z)}{1 + GH(z)}
    no pulse transfer function Y(z)/R(z) exists: R meets a continuous block before a sampler and enters only as RG(z)
    ");
}

#[test]
fn example_4_3_9_continuous_feedback_around_the_sampler() {
    let r = reduce("4.3.9");
    // Golden 002.4.3.9: Y(z) = G2(z) RG1(z) / (1 + G1G2H(z)).
    assert_eq!(r.to_string(), "Y(z) = G2(z)RG1(z)/(1 + G1G2H(z))");
    assert_snapshot!(printed(&r), @r"
    Y(z) = G2(z)RG1(z)/(1 + G1G2H(z))
    Y(z) = \frac{G_{2}(z)RG_{1}(z)}{1 + G_{1}G_{2}H(z)}
    no pulse transfer function Y(z)/R(z) exists: R meets a continuous block before a sampler and enters only as RG1(z)
    ");
}

/// `name(z)` in MathML, the name already written: the form of an applied
/// function in the presentation tree (`<mo>` U+2061 between the name and
/// its argument).
fn of_z(name: &str) -> String {
    format!("<mrow>{name}<mo>\u{2061}</mo><mrow><mo>(</mo><mi>z</mi><mo>)</mo></mrow></mrow>")
}

#[test]
fn names_are_trees_in_mathml() {
    let f = zplane_poly::expr::NumFormat::default();
    let mi = |n: &str| format!("<mi>{n}</mi>");
    let sub = |b: &str, k: u32| format!("<msub><mi>{b}</mi><mn>{k}</mn></msub>");
    // Example 4.3.8: Y(z) = RG(z)/(1 + GH(z)), the atoms RG and GH the
    // concatenations of their blocks' names, written out by hand.
    let r = reduce("4.3.8");
    let rg = of_z(&format!("<mrow>{}{}</mrow>", mi("R"), mi("G")));
    let gh = of_z(&format!("<mrow>{}{}</mrow>", mi("G"), mi("H")));
    let want = format!("<mfrac>{rg}<mrow><mn>1</mn><mo>+</mo>{gh}</mrow></mfrac>");
    assert_eq!(r.expression().rhs_expr().mathml(&f), want);
    assert_eq!(
        r.expression().to_expr().mathml(&f),
        format!("<mrow>{}<mo>=</mo>{want}</mrow>", of_z(&mi("Y")))
    );
    // Example 4.3.9: G2(z)RG1(z)/(1 + G1G2H(z)), subscripts as in G_{1}.
    let r = reduce("4.3.9");
    let m = r.expression().rhs_expr().mathml(&f);
    let g1g2h = of_z(&format!("<mrow>{}{}{}</mrow>", sub("G", 1), sub("G", 2), mi("H")));
    let num = format!(
        "<mrow>{}<mo>\u{2062}</mo>{}</mrow>",
        of_z(&sub("G", 2)),
        of_z(&format!("<mrow>{}{}</mrow>", mi("R"), sub("G", 1)))
    );
    assert_eq!(m, format!("<mfrac>{num}<mrow><mn>1</mn><mo>+</mo>{g1g2h}</mrow></mfrac>"));
    // No name is left as words: every formula of the chapter's examples.
    for n in 1..=10 {
        let r = reduce(&format!("4.3.{n}"));
        let m = r.expression().to_expr().mathml(&f);
        assert!(!m.contains("<mtext>"), "4.3.{n}: {m}");
        for a in r.atoms() {
            assert!(!a.to_expr().mathml(&f).contains("<mtext>"), "4.3.{n}: {}", a.name());
        }
    }
}

#[test]
fn a_continuous_loop_atom_is_a_bracketed_fraction_of_names() {
    // Y = G E, E = R - H Y, no sampler before the output: the one atom is
    // [RG/(1 + GH)], the starred closed loop (hand-written forms).
    let d: Diagram = "input R\nsum E +R -H\nblock G E\nblock H G\noutput Y G".parse().unwrap();
    let r = d.reduce().unwrap();
    let f = zplane_poly::expr::NumFormat::default();
    let a = r.atoms()[0].to_expr();
    assert_eq!(a.text(&f), "[RG/(1 + GH)]");
    assert_eq!(r.atoms()[0].latex(), "\\left[\\frac{RG}{1 + GH}\\right]");
    assert_eq!(
        a.mathml(&f),
        "<mrow><mo>[</mo><mfrac><mrow><mi>R</mi><mi>G</mi></mrow><mrow><mn>1</mn><mo>+</mo><mrow><mi>G</mi><mi>H</mi></mrow></mrow></mfrac><mo>]</mo></mrow>"
    );
    assert_eq!(r.to_string(), "Y(z) = [RG/(1 + GH)](z)");
}

#[test]
fn example_4_3_10_samplers_everywhere() {
    let r = reduce("4.3.10");
    // Golden 002.4.3.10: the seed's final result; its intermediate lines are
    // garbled (H fed by the unsampled Y would give a GH-type atom).
    assert_eq!(r.to_string(), "Y(z) = G1(z)G2(z)R(z)/(1 + G1(z)G2(z)H(z))");
    assert_snapshot!(printed(&r), @r"
    Y(z) = G1(z)G2(z)R(z)/(1 + G1(z)G2(z)H(z))
    Y(z) = \frac{G_{1}(z)G_{2}(z)R(z)}{1 + G_{1}(z)G_{2}(z)H(z)}
    Y(z)/R(z) = G1(z)G2(z)/(1 + G1(z)G2(z)H(z))
    \frac{Y(z)}{R(z)} = \frac{G_{1}(z)G_{2}(z)}{1 + G_{1}(z)G_{2}(z)H(z)}
    ");
}

// Numeric instances: coefficients from the golden records (a = 2, T = 0.1
// unless stated), positive powers of z, highest first, monic denominator.

#[test]
fn example_4_3_1_numerically() {
    // Golden 002.4.3.1: z^2 (1 - e^{-aT}) / ((z - 1)(z - e^{-aT})^2).
    let f = reduce("4.3.1-numeric").to_tf().unwrap();
    assert_tf(
        "4.3.1",
        &f,
        &[0.18126924692201815, 0.0, 0.0],
        &[1.0, -2.637461506155964, 2.307781552191603, -0.6703200460356393],
    );
}

#[test]
fn example_4_3_2_numerically() {
    // Golden 002.4.3.2 (the seed's closed form is garbled: a minus sign is
    // missing between its second and third terms).
    let f = reduce("4.3.2-numeric").to_tf().unwrap();
    assert_tf(
        "4.3.2",
        &f,
        &[0.01752309630642177, 0.015335443573253813, 0.0],
        &[1.0, -2.637461506155964, 2.307781552191603, -0.6703200460356393],
    );
}

#[test]
fn example_4_3_3_numerically() {
    // Golden 002.4.3.3: (1 - e^{-aT}) z (z - 1)/((z-1)^2 (z - e^{-aT}) + z^2 (1 - e^{-aT})).
    // The seed's numerator has a spurious factor (z - e^{-aT}): it would make
    // the numerator cubic; the correct one is quadratic.
    let f = reduce("4.3.3-numeric").to_tf().unwrap();
    assert_tf(
        "4.3.3",
        &f,
        &[0.18126924692201815, -0.18126924692201815, 0.0],
        &[1.0, -2.637461506155964, 2.637461506155964, -0.8187307530779818],
    );
}

#[test]
fn example_4_3_4_numerically() {
    // Golden 002.4.3.4 (T = 0.1): z(z - 1)/(2z^2 - (1 + e^{-T}) z + e^{-T}).
    let f = reduce("4.3.4-numeric").to_tf().unwrap();
    assert_tf("4.3.4", &f, &[0.5, -0.5, 0.0], &[1.0, -0.9524187090179798, 0.45241870901797976]);
}

#[test]
fn example_4_3_5_numerically_and_its_step_response() {
    // Golden 002.4.3.5 (K = 1, T = 0.1): closed loop KT/(z - (1 - KT)),
    // unit-step response y(k) = 1 - 0.9^k.
    let r = reduce("4.3.5-numeric");
    let f = r.to_tf().unwrap();
    assert_tf("4.3.5", &f, &[0.1], &[1.0, -0.9]);
    let want = [0.0, 0.1, 0.19, 0.271, 0.3439, 0.40951];
    let y = zplane_tf::analysis::step(&f, 6).unwrap();
    // The same through the output's Z-transform for U(s) = 1/s (a sampled
    // step): Y(z) = F(z) z/(z - 1), whose impulse response is y(k).
    let step: Tf<S> = "1/s".parse().unwrap();
    let yz = r.output_z(&[("U", step)]).unwrap();
    let y2 = zplane_tf::analysis::impulse(&yz, 6).unwrap();
    for k in 0..6 {
        assert!((y[k] - want[k]).abs() <= 1e-12, "y({k}) = {} vs {}", y[k], want[k]);
        assert!((y2[k] - want[k]).abs() <= 1e-12, "y({k}) = {} vs {}", y2[k], want[k]);
    }
}

#[test]
fn example_4_3_8_output_for_a_step_without_a_pulse_transfer_function() {
    // With G = 1/(s + 1), H = 1 and R(s) = 1/s (T = 0.1): Y(z) = RG(z)/(1 + GH(z))
    // with RG(z) = Z{1/(s(s+1))} = z(1 - q)/((z - 1)(z - q)), GH(z) = z/(z - q),
    // q = e^{-0.1}; so Y(z) = (1 - q) z/((z - 1)(2z - q)), derived by hand
    // from the tables and checked here sample by sample through its
    // difference equation.
    let text = "period 0.1\ninput R\nsum E +R -H\nblock G E = 1/(s + 1)\nsampler Y* G\nblock H Y* = 1\noutput Y Y*";
    let r = Diagram::parse(text).unwrap().reduce().unwrap();
    let step: Tf<S> = "1/s".parse().unwrap();
    let yz = r.output_z(&[("R", step)]).unwrap();
    let q = (-0.1_f64).exp();
    // Y(z) (2z^2 - (2 + q) z + q) = (1 - q) z  =>  2 y(k) = (2 + q) y(k-1) - q y(k-2) + (1 - q) δ(k-1).
    let mut want = [0.0_f64; 8];
    for k in 1..8 {
        let y1 = want[k - 1];
        let y2 = if k >= 2 { want[k - 2] } else { 0.0 };
        let u = if k == 1 { 1.0 - q } else { 0.0 };
        want[k] = ((2.0 + q) * y1 - q * y2 + u) / 2.0;
    }
    let got = zplane_tf::analysis::impulse(&yz, 8).unwrap();
    for k in 0..8 {
        assert!((got[k] - want[k]).abs() <= 1e-12, "y({k}) = {} vs {}", got[k], want[k]);
    }
}
