//! The starred-transform reduction beyond the textbook's ten examples: the
//! sampler rule `G(z)H(z) ≠ GH(z)` shown numerically, the motor of seed 000
//! Problem B-3 (cascade of separately discretised blocks versus the exact
//! model), digital controllers, delays, inner continuous loops and several
//! inputs.

use insta::assert_snapshot;
use num_complex::Complex64;
use zplane_diagram::{Diagram, DiagramError, SumSign::Minus, SumSign::Plus};
use zplane_tf::{S, Tf, Z};

fn tf(s: &str) -> Tf<S, f64> {
    s.parse().unwrap()
}

/// Relative comparison of coefficient lists (highest power first).
fn close(got_ascending: &[f64], want_descending: &[f64], rel: f64) -> bool {
    let got: Vec<f64> = got_ascending.iter().rev().copied().collect();
    let scale = want_descending.iter().fold(0.0_f64, |m, c| m.max(c.abs()));
    got.len() == want_descending.len()
        && got.iter().zip(want_descending).all(|(g, w)| (g - w).abs() <= rel * scale)
}

/// `U -> U* -> G [-> X*] -> H -> Y`, with or without the sampler between.
fn cascade(sampler_between: bool) -> Diagram {
    let mut b = Diagram::builder().period(0.1);
    let u = b.input("U");
    let us = b.sampler("U*", u);
    let g = b.block_tf("G", tf("1/(s + 2)"), us);
    let x = if sampler_between { b.sampler("X*", g) } else { g };
    let h = b.block_tf("H", tf("2/(s (s + 2))"), x);
    b.output_continuous("Y", h);
    b.build().unwrap()
}

#[test]
fn sampler_rule_g_of_z_times_h_of_z_differs_from_gh_of_z() {
    // G = 1/(s + a), H = a/(s (s + a)), a = 2, T = 0.1.
    let with = cascade(true).reduce().unwrap();
    let without = cascade(false).reduce().unwrap();
    assert_eq!(with.pulse_tf().unwrap().rhs(), "G(z)H(z)");
    assert_eq!(without.pulse_tf().unwrap().rhs(), "GH(z)");
    let f_with = with.to_tf().unwrap();
    let f_without = without.to_tf().unwrap();
    // Golden 002.4.3.1 is exactly G(z)H(z) for these blocks.
    let den = [1.0, -2.637461506155964, 2.307781552191603, -0.6703200460356393];
    assert!(close(f_with.num().coeffs(), &[0.18126924692201815, 0.0, 0.0], 1e-6));
    assert!(close(f_with.den().coeffs(), &den, 1e-6));
    // Golden 002.4.3.2 is Z{G1 G2} with G1 = a/(s + a) = a G: so GH(z) is its
    // numerator divided by a = 2, over the same denominator.
    let num = [0.01752309630642177 / 2.0, 0.015335443573253813 / 2.0, 0.0];
    assert!(close(f_without.num().coeffs(), &num, 1e-6));
    assert!(close(f_without.den().coeffs(), &den, 1e-6));
    // Same poles, different zeros: G(z)H(z) has a double zero at 0, GH(z) a
    // zero at -0.8751 (= -0.0153354/0.0175231) and a smaller gain.
    let z = Complex64::new(0.5, 0.0);
    let a = f_with.eval_complex(z);
    let b = f_without.eval_complex(z);
    assert!((a - b).norm() > 0.1 * a.norm(), "{a} vs {b}");
}

/// The motor of seed 000 (parameters of golden 000.B3): Rp = 2.6 Ω,
/// Lp = 4.3 mH, KT = Ke = 0.14, Jm = 1.5e-5 kg m², T = 0.2 ms.
const MOTOR: &str = "period 0.0002
param Rp = 2.6
param Lp = 0.0043
param KT = 0.14
param Ke = 0.14
param Jm = 0.000015
input Ea
";

#[test]
fn motor_b3_cascade_of_discretised_blocks_differs_from_the_exact_model() {
    // Fig. 3 (RL circuit) and Fig. 2 (inertia), each discretised with its own
    // hold and sampler, then the back-EMF loop closed around the sampled
    // speed: the holds sit at the input of each block.
    let cascade = format!(
        "{MOTOR}sampler Ea* Ea
sum V +Ea* -Kb
hold H1 V
block Ge H1 = 1/(Lp s + Rp)
sampler I* Ge
hold H2 I*
block Gm H2 = KT/(Jm s)
sampler W* Gm
digital Kb W* = Ke
output W W*"
    );
    // Fig. 4: one hold at the motor input, the back EMF acting continuously.
    let exact = format!(
        "{MOTOR}sampler Ea* Ea
hold Gh Ea*
sum V +Gh -Kb
block Ge V = 1/(Lp s + Rp)
block Gm Ge = KT/(Jm s)
block Kb Gm = Ke
output W Gm continuous"
    );
    let rc = Diagram::parse(&cascade).unwrap().reduce().unwrap();
    let re = Diagram::parse(&exact).unwrap().reduce().unwrap();
    assert_snapshot!(rc.pulse_tf().unwrap().to_string(), @"W(z)/Ea(z) = H1Ge(z)H2Gm(z)/(1 + H1Ge(z)H2Gm(z)Kb(z))");
    assert_snapshot!(re.pulse_tf().unwrap().to_string(), @"W(z)/Ea(z) = [GhGeGm/(1 + GeGmKb)](z)");
    let fc = rc.to_tf().unwrap();
    let fe = re.to_tf().unwrap();
    // Golden 000.B3.cascade_vs_exact (tolerance 1e-6).
    assert!(close(fc.num().coeffs(), &[0.0817773901021026], 1e-6), "{fc}");
    assert!(close(fc.den().coeffs(), &[1.0, -1.8860957780720713, 0.8975446126863658], 1e-6));
    // Golden 000.B2.Ea_to_W_tf: the exact ZOH model of the whole motor.
    assert!(close(fe.num().coeffs(), &[0.04167071684, 0.04002389304], 1e-8), "{fe}");
    assert!(close(fe.den().coeffs(), &[1.0, -1.874658533, 0.8860957781], 1e-8));
    // By how much: the poles move from 0.93733 ± 0.08666j (exact) to
    // 0.94305 ± 0.09058j (cascade), |Δp| = 6.93e-3 (golden poles_z and
    // exact_poles_z), and the cascade has no finite zero where the exact
    // model has one at -0.9605 (= -0.0400239/0.0416707).
    let pole = |f: &Tf<Z, f64>| {
        let (b, c) = (f.den().coeff(1), f.den().coeff(0));
        Complex64::new(-b / 2.0, (c - b * b / 4.0).sqrt())
    };
    let (pc, pe) = (pole(&fc), pole(&fe));
    assert!((pc - Complex64::new(0.9430478890360356, 0.09058306503449008)).norm() < 1e-6);
    assert!((pe - Complex64::new(0.9373292663443094, 0.08665808979264504)).norm() < 1e-6);
    assert!(((pc - pe).norm() - 6.93e-3).abs() < 1e-5, "{}", (pc - pe).norm());
    assert_eq!(fc.num().degree(), Some(0));
    assert_eq!(fe.num().degree(), Some(1));
    // Why: both models hold the same DC gain 1/Ke (a constant voltage gives
    // the same final speed), but in the cascade the back EMF is sampled and
    // held, so it answers a speed change one sample late and as a staircase;
    // in the motor it acts continuously inside the one hold.
    let one = Complex64::new(1.0, 0.0);
    assert!((fc.eval_complex(one).re - 1.0 / 0.14).abs() < 1e-6);
    assert!((fe.eval_complex(one).re - 1.0 / 0.14).abs() < 1e-6);
}

#[test]
fn digital_controller_with_hold_in_unity_feedback() {
    let mut b = Diagram::builder();
    let r = b.input("R");
    let e = b.sum("E", [(r, Plus)]);
    let es = b.sampler("E*", e);
    let d = b.digital("D", es);
    let h = b.hold("Gh", d);
    let y = b.block("G", h);
    b.add_to_sum(e, y, Minus);
    b.output_continuous("Y", y);
    let red = b.build().unwrap().reduce().unwrap();
    assert_snapshot!(red.to_string(), @"Y(z) = D(z)GhG(z)R(z)/(1 + D(z)GhG(z))");
    assert_snapshot!(red.latex(), @r"Y(z) = \frac{D(z)\mathrm{Gh}G(z)R(z)}{1 + D(z)\mathrm{Gh}G(z)}");
}

#[test]
fn a_delay_prints_in_z_inverse() {
    let d: Diagram =
        "input R\nsum E +R -G\nsampler E* E\ndelay D1 E*\nhold Gh D1\nblock G Gh\noutput Y G"
            .parse()
            .unwrap();
    let red = d.reduce().unwrap();
    assert_snapshot!(red.to_string(), @"Y(z) = z^-1 GhG(z)R(z)/(1 + z^-1 GhG(z))");
    assert_snapshot!(red.latex(), @r"Y(z) = \frac{z^{-1} \mathrm{Gh}G(z)R(z)}{1 + z^{-1} \mathrm{Gh}G(z)}");
}

#[test]
fn a_continuous_inner_loop_becomes_one_atom() {
    // Sampled outer loop around a continuous velocity loop G/(1 + G H).
    let d: Diagram = "input R
sum E +R -Y
sampler E* E
hold Gh E*
sum V +Gh -H
block G V
block H G
block Y G
output C Y continuous"
        .parse()
        .unwrap();
    let red = d.reduce().unwrap();
    assert_snapshot!(red.to_string(), @"C(z) = [GhGY/(1 + GH)](z)R(z)/(1 + [GhGY/(1 + GH)](z))");
    let a = red.atoms();
    let held: Vec<_> = a.iter().filter(|a| a.hold().is_some()).collect();
    assert_eq!(held.len(), 1);
    assert!(held[0].has_loop());
    assert_eq!(held[0].definition(), "(1 - z^-1) Z{G(s)Y(s)/(s(1 + G(s)H(s)))}");
}

#[test]
fn a_disturbance_input_and_a_named_pulse_transfer() {
    let d: Diagram = "input R
input N
sum E +R -G
sampler E* E
hold Gh E*
sum V +Gh +N
block G V
output Y G continuous"
        .parse()
        .unwrap();
    let red = d.reduce().unwrap();
    assert_snapshot!(red.to_string(), @"Y(z) = (NG(z) + GhG(z)R(z))/(1 + GhG(z))");
    match red.pulse_tf() {
        Err(DiagramError::NoSuchPort { .. }) => {}
        other => panic!("expected a request to name the input, got {other:?}"),
    }
    let pr = red.pulse_transfer("R").unwrap();
    assert_eq!(pr.to_string(), "Y(z)/R(z) = GhG(z)/(1 + GhG(z))");
    assert!(red.pulse_transfer("N").unwrap().to_string().contains("enters only as NG(z)"));
}

#[test]
fn numeric_evaluation_needs_concrete_blocks_and_a_period() {
    let d: Diagram = "input R\nsampler R* R\nblock G R*\noutput Y G".parse().unwrap();
    assert_eq!(d.reduce().unwrap().to_tf().unwrap_err(), DiagramError::NoPeriod);
    let d: Diagram = "period 0.1\ninput R\nsampler R* R\nblock G R*\noutput Y G".parse().unwrap();
    assert_eq!(
        d.reduce().unwrap().to_tf().unwrap_err().to_string(),
        "no transfer function is given for block G; evaluating the result needs one"
    );
}

#[test]
fn a_loop_determinant_with_a_coefficient_keeps_it_in_the_name() {
    // E = R - H Y - H Y, Y = G E, no sampler: Y = G R/(1 + 2 G H), worked by
    // hand; the one atom spells the coefficient against the names (2GH).
    let d: Diagram = "input R\nsum E +R -H -H\nblock G E\nblock H G\noutput Y G".parse().unwrap();
    let red = d.reduce().unwrap();
    let f = zplane_poly::expr::NumFormat::default();
    let a = &red.atoms()[0];
    assert_eq!(a.name(), "[RG/(1 + 2GH)]");
    assert_eq!(a.latex(), r"\left[\frac{RG}{1 + 2GH}\right]");
    assert!(a.to_expr().mathml(&f).contains("<mn>2</mn><mi>G</mi><mi>H</mi>"));
    // The definition writes the coefficient against the continuous product,
    // as the z level writes it against the names (`2GH`).
    assert_eq!(a.definition(), "Z{R(s)G(s)/(1 + 2G(s)H(s))}");
}

#[test]
fn a_product_atom_named_like_a_block_gets_a_separator() {
    // Blocks G, H and GH: the starred product of G and H prints G·H, so it
    // cannot be read as the block GH.
    let d: Diagram = "input R
sum E +R -H
sampler E* E
block G E*
block H G
sampler Y* G
block GH Y*
output Y GH continuous"
        .parse()
        .unwrap();
    let red = d.reduce().unwrap();
    assert_snapshot!(red.to_string(), @"Y(z) = G(z)GH(z)R(z)/(1 + G·H(z))");
    assert_snapshot!(red.latex(), @r"Y(z) = \frac{G(z)\mathrm{GH}(z)R(z)}{1 + G \cdot H(z)}");
    // In MathML the block GH is one name, the starred product two, dotted.
    let m = red.expression().to_expr().mathml(&zplane_poly::expr::NumFormat::default());
    assert!(m.contains("<mi>GH</mi><mo>\u{2061}</mo>"), "{m}");
    assert!(
        m.contains("<mrow><mi>G</mi><mo>\u{22c5}</mo><mi>H</mi></mrow><mo>\u{2061}</mo>"),
        "{m}"
    );
}
