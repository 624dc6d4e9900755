//! The conventions of the presentation tree, one case each; the expected
//! strings are the textbook's (and the command's) spellings, written out by
//! hand.

use super::*;

fn q(s: &str) -> Expr {
    let p: crate::Poly<Q> = s.parse().unwrap();
    Expr::exact(p.coeff(0))
}
fn z() -> Expr {
    Expr::symbol("z")
}
fn d() -> NumFormat {
    NumFormat::default()
}

#[test]
fn signs_are_subtracted() {
    // z^2 - 0.736z + 0.368 (Example 4.5.4 at K = 0.1).
    let p = Expr::sum(vec![Expr::pow(z(), 2), Expr::product(vec![q("-0.736"), z()]), q("0.368")]);
    assert_eq!(p.text(&d()), "z^2 - 0.736z + 0.368");
    assert_eq!(p.latex(&d()), "z^{2} - 0.736 z + 0.368");
    assert_eq!(
        p.mathml(&d()),
        "<mrow><msup><mi>z</mi><mn>2</mn></msup><mo>\u{2212}</mo><mrow><mn>0.736</mn>\
         <mo>\u{2062}</mo><mi>z</mi></mrow><mo>+</mo><mn>0.368</mn></mrow>"
    );
    // A leading negative term keeps its sign in front.
    let p = Expr::sum(vec![Expr::product(vec![q("-1"), z()]), q("2")]);
    assert_eq!(p.text(&d()), "-z + 2");
}

#[test]
fn a_nested_sum_that_starts_negative_is_subtracted_whole() {
    // The case: exp(-1) z + (-2 exp(-1) + 1) prints exp(-1) z - (2 exp(-1) - 1).
    let e1 = || Expr::call("exp", q("-1"));
    let coeff = Expr::Sum(vec![Expr::product(vec![q("-2"), e1()]), q("1")]);
    let p = Expr::sum(vec![Expr::product(vec![e1(), z()]), coeff]);
    assert_eq!(p.text(&d()), "exp(-1) z - (2 exp(-1) - 1)");
    assert_eq!(p.latex(&d()), "e^{-1} z - (2 e^{-1} - 1)");
    // The same for a sum that multiplies a power: z^2 - (2a + 1)z.
    let a = || Expr::symbol("a");
    let c = Expr::Sum(vec![Expr::product(vec![q("-2"), a()]), q("-1")]);
    let p = Expr::sum(vec![Expr::pow(z(), 2), Expr::product(vec![c.clone(), z()])]);
    assert_eq!(p.text(&d()), "z^2 - (2a + 1)z");
    // In first place the sum keeps its signs: (-2a - 1)z + 1.
    let p = Expr::sum(vec![Expr::product(vec![c, z()]), q("1")]);
    assert_eq!(p.text(&d()), "(-2a - 1)z + 1");
}

#[test]
fn a_free_sum_leads_with_a_positive_term() {
    // Example 4.5.4 (seed 002, lines 913-921): the w^2 coefficient is printed
    // `2.736 - 6.32K`, first in the polynomial and alone in the table.
    let k = || Expr::symbol("K");
    let c = Expr::free_sum(vec![Expr::product(vec![q("-6.32"), k()]), q("2.736")]);
    let w2 = Expr::pow(Expr::symbol("w"), 2);
    let p = Expr::sum(vec![Expr::product(vec![c.clone(), w2.clone()]), q("1.264")]);
    assert_eq!(p.text(&d()), "(2.736 - 6.32K)w^2 + 1.264");
    assert_eq!(c.latex(&d()), "2.736 - 6.32 K");
    assert_eq!(
        c.mathml(&d()),
        "<mrow><mn>2.736</mn><mo>\u{2212}</mo><mrow><mn>6.32</mn><mo>\u{2062}</mo><mi>K</mi></mrow></mrow>"
    );
    // A later term with a positive term is added, as it prints alone; one
    // without is subtracted whole, negated: -(K + 1)w^2.
    let p = Expr::sum(vec![q("1"), Expr::product(vec![c.clone(), w2.clone()])]);
    assert_eq!(p.text(&d()), "1 + (2.736 - 6.32K)w^2");
    let m = Expr::free_sum(vec![Expr::product(vec![q("-1"), k()]), q("-1")]);
    let p = Expr::sum(vec![q("1"), Expr::product(vec![m.clone(), w2])]);
    assert_eq!(p.text(&d()), "1 - (K + 1)w^2");
    // As the last term, added without parentheses, subtracted with them.
    assert_eq!(Expr::sum(vec![k(), c.clone()]).text(&d()), "K + 2.736 - 6.32K");
    assert_eq!(Expr::sum(vec![k(), m]).text(&d()), "K - (K + 1)");
    // In parentheses after a minus, and as a numerator, it leads positive too.
    assert_eq!(c.clone().negate().text(&d()), "-(2.736 - 6.32K)");
    assert_eq!(Expr::frac(c, Expr::sum(vec![k(), q("1")])).text(&d()), "(2.736 - 6.32K)/(K + 1)");
    // Without a positive term nothing moves; a polynomial in z (a plain sum)
    // never reorders.
    let neg = Expr::free_sum(vec![Expr::product(vec![q("-1"), k()]), q("-1")]);
    assert_eq!(neg.text(&d()), "-K - 1");
    let p = Expr::sum(vec![Expr::product(vec![q("-1"), z()]), q("2")]);
    assert_eq!(p.text(&d()), "-z + 2");
}

#[test]
fn implicit_products() {
    let t = Expr::symbol("T");
    // A number glues to a one-letter name, not to a longer one or a group.
    assert_eq!(Expr::product(vec![q("2.4"), Expr::pow(z(), 2)]).text(&d()), "2.4z^2");
    assert_eq!(Expr::product(vec![q("2"), Expr::symbol("J_m")]).text(&d()), "2 J_m");
    assert_eq!(Expr::product(vec![Expr::symbol("K_T"), t.clone()]).text(&d()), "K_T T");
    let zm1 = Expr::sum(vec![z(), q("-1")]);
    assert_eq!(Expr::product(vec![q("0.5"), zm1.clone()]).text(&d()), "0.5 (z - 1)");
    // A group glues to a one-letter name and to another group.
    let ap1 = Expr::sum(vec![Expr::symbol("a"), q("1")]);
    assert_eq!(Expr::product(vec![ap1.clone(), z()]).text(&d()), "(a + 1)z");
    assert_eq!(Expr::product(vec![ap1, zm1.clone()]).text(&d()), "(a + 1)(z - 1)");
    // `2e` would read as an exponent.
    assert_eq!(Expr::product(vec![q("2"), Expr::symbol("e")]).text(&d()), "2 e");
    // A fraction number is spaced from what it multiplies (left-associative `/`).
    assert_eq!(Expr::product(vec![q("171/395"), z()]).text(&d()), "171/395 z");
    assert_eq!(Expr::product(vec![q("171/395"), z()]).latex(&d()), "\\frac{171}{395} z");
}

#[test]
fn fractions_are_not_wrapped() {
    let zp = Expr::sum(vec![z(), q("0.7183")]);
    let zm = Expr::sum(vec![z(), q("-1")]);
    let g = Expr::product(vec![q("0.3679"), Expr::frac(zp, zm)]);
    assert_eq!(g.text(&d()), "0.3679 (z + 0.7183)/(z - 1)");
    assert_eq!(g.latex(&d()), "0.3679 \\frac{z + 0.7183}{z - 1}");
    // K_T T / J_m as a coefficient: no parentheses around the fraction in
    // LaTeX; in text the fraction is grouped before the factor it
    // multiplies, so that the slash plainly ends there.
    let kt = Expr::frac(
        Expr::product(vec![Expr::symbol("K_T"), Expr::symbol("T")]),
        Expr::symbol("J_m"),
    );
    assert_eq!(Expr::product(vec![kt.clone(), z()]).latex(&d()), "\\frac{K_{T} T}{J_{m}} z");
    assert_eq!(Expr::product(vec![kt.clone(), z()]).text(&d()), "(K_T T/J_m)z");
    // Last in a product it needs nothing: 2 K_T T/J_m.
    assert_eq!(Expr::product(vec![q("2"), kt.clone()]).text(&d()), "2 K_T T/J_m");
    // A product or a fraction as divisor is parenthesised in text.
    let den = Expr::product(vec![q("2"), Expr::symbol("J_m")]);
    let e =
        Expr::frac(Expr::product(vec![Expr::symbol("K_T"), Expr::pow(Expr::symbol("T"), 2)]), den);
    assert_eq!(e.text_spaced(&d()), "K_T T^2 / (2 J_m)");
    assert_eq!(e.text(&d()), "K_T T^2/(2 J_m)");
    assert_eq!(Expr::frac(q("1"), kt).text(&d()), "1/(K_T T/J_m)");
    // A negative fraction carries its sign in front.
    let neg = Expr::frac(q("-3"), Expr::sum(vec![z(), q("1")]));
    assert_eq!(neg.latex(&d()), "-\\frac{3}{z + 1}");
    assert_eq!(neg.text(&d()), "-3/(z + 1)");
    assert_eq!(
        neg.mathml(&d()),
        "<mrow><mo>\u{2212}</mo><mfrac><mn>3</mn><mrow><mi>z</mi><mo>+</mo><mn>1</mn></mrow></mfrac></mrow>"
    );
}

#[test]
fn powers_and_names() {
    assert_eq!(Expr::pow(z(), -1).text(&d()), "z^-1");
    assert_eq!(Expr::pow(z(), -1).latex(&d()), "z^{-1}");
    let e = Expr::pow(Expr::call("exp", Expr::symbol("a")), 2);
    assert_eq!(e.text(&d()), "exp(a)^2");
    assert_eq!(e.latex(&d()), "(e^{a})^{2}");
    let s = Expr::pow(Expr::sum(vec![z(), q("1")]), 2);
    assert_eq!(s.text(&d()), "(z + 1)^2");
    assert_eq!(Expr::symbol("K_T").latex(&d()), "K_{T}");
    assert_eq!(Expr::symbol("K_T").mathml(&d()), "<msub><mi>K</mi><mi>T</mi></msub>");
    assert_eq!(Expr::pow(Expr::symbol("omega_n"), 2).latex(&d()), "\\omega_{n}^{2}");
    // Negative bases and negative factors after the first are parenthesised.
    assert_eq!(Expr::pow(q("-2"), 2).text(&d()), "(-2)^2");
    assert_eq!(Expr::product(vec![z(), q("-2")]).text(&d()), "z (-2)");
}

#[test]
fn numbers_follow_the_format() {
    // Sig. 5, e-05 spelling: golden 001.P5 Kb = 7.316798779e-05.
    let x = Expr::product(vec![Expr::real(7.316798779e-05), Expr::symbol("w")]);
    let f = NumFormat::significant(5);
    assert_eq!(x.text(&f), "7.3168e-05 w");
    assert_eq!(x.latex(&f), "7.3168 \\times 10^{-5} w");
    assert_eq!(x.text(&f.sci(SciStyle::Times)), "7.3168×10^-5 w");
    // Exact values with decimal places round; floats print in full without.
    assert_eq!(q("1/3").text(&NumFormat::decimals(4)), "0.3333");
    assert_eq!(Expr::real(0.1 + 0.2).text(&d()), "0.30000000000000004");
    assert_eq!(Expr::real(7.3e-5).text(&d()), "7.3e-5");
    assert_eq!(Expr::real(-1e20).latex(&d()), "-1 \\times 10^{20}");
    assert_eq!(format!("{:.2}", Expr::real(1.0 / 3.0)), "0.33");
}

#[test]
fn builders_simplify() {
    assert_eq!(Expr::product(vec![q("1"), z()]), z());
    assert_eq!(Expr::product(vec![q("-1"), z()]).text(&d()), "-z");
    assert_eq!(Expr::product(vec![q("0"), z()]), Expr::int(0));
    assert_eq!(Expr::sum(vec![]), Expr::int(0));
    assert_eq!(Expr::frac(z(), q("1")), z());
    assert_eq!(Expr::pow(z(), 0), Expr::int(1));
    assert_eq!(z().negate().negate(), z());
}

#[test]
fn mathml_escapes_verbatim_text() {
    let v = Expr::Verbatim { text: "a<b".into(), latex: "a<b".into(), atomic: true };
    assert_eq!(v.mathml(&d()), "<mtext>a&lt;b</mtext>");
}

// The nodes of displayed formulas: each one in the three notations, the
// expected strings written out by hand from the seeds' formulas.

fn s(name: &str) -> Expr {
    Expr::symbol(name)
}

#[test]
fn relations_chain_and_bind_loosest() {
    // Seed 001 (5.x): v = (2/T) tan(ωT/2) ≈ ω, written as v = 2/T ≈ ω here.
    let e =
        Expr::relation(Expr::equation(s("v"), Expr::frac(q("2"), s("T"))), Rel::Approx, s("omega"));
    assert_eq!(e.text(&d()), "v = 2/T ≈ omega");
    assert_eq!(e.latex(&d()), "v = \\frac{2}{T} \\approx \\omega");
    assert_eq!(
        e.mathml(&d()),
        "<mrow><mi>v</mi><mo>=</mo><mfrac><mn>2</mn><mi>T</mi></mfrac><mo>≈</mo><mi>ω</mi></mrow>"
    );
    // A relation inside a product is parenthesised; a sum beside `=` is not.
    let r = Expr::equation(s("a"), Expr::sum(vec![s("b"), q("1")]));
    assert_eq!(r.text(&d()), "a = b + 1");
    assert_eq!(Expr::product(vec![q("2"), r]).text(&d()), "2 (a = b + 1)");
    // Every relation's three spellings.
    for (rel, t, l) in [
        (Rel::Lt, "<", "<"),
        (Rel::Gt, ">", ">"),
        (Rel::Le, "≤", "\\le"),
        (Rel::Ge, "≥", "\\ge"),
        (Rel::MuchLess, "≪", "\\ll"),
        (Rel::Implies, "⇒", "\\implies"),
    ] {
        let e = Expr::relation(s("x"), rel, q("1"));
        assert_eq!(e.text(&d()), format!("x {t} 1"));
        assert_eq!(e.latex(&d()), format!("x {l} 1"));
    }
    assert_eq!(
        Expr::relation(s("x"), Rel::Lt, q("1")).mathml(&d()),
        "<mrow><mi>x</mi><mo>&lt;</mo><mn>1</mn></mrow>"
    );
}

#[test]
fn applied_names_and_starred_names() {
    // i_a(k) = 0.8805 i_a(k - 1), seed 001 (1.x) with A1 rounded.
    let km1 = Expr::sum(vec![s("k"), q("-1")]);
    let e = Expr::equation(
        Expr::apply("i_a", vec![s("k")]),
        Expr::product(vec![q("0.8805"), Expr::apply("i_a", vec![km1])]),
    );
    assert_eq!(e.text(&d()), "i_a(k) = 0.8805 i_a(k - 1)");
    assert_eq!(e.latex(&d()), "i_{a}(k) = 0.8805 i_{a}(k - 1)");
    assert_eq!(
        Expr::apply("G_dr", vec![z()]).mathml(&d()),
        "<mrow><msub><mi>G</mi><mi>dr</mi></msub><mo>\u{2061}</mo><mrow><mo>(</mo><mi>z</mi><mo>)</mo></mrow></mrow>"
    );
    // Θ(z)/I_a(z): Greek capitals; a fraction argument takes \left( \right).
    let g = Expr::frac(Expr::apply("Theta", vec![z()]), Expr::apply("I_a", vec![z()]));
    assert_eq!(g.latex(&d()), "\\frac{\\Theta(z)}{I_{a}(z)}");
    assert_eq!(
        Expr::apply("f", vec![Expr::frac(q("1"), z())]).latex(&d()),
        "f\\left(\\frac{1}{z}\\right)"
    );
    // Two arguments are separated by commas.
    assert_eq!(Expr::apply("f", vec![s("a"), s("b")]).text(&d()), "f(a, b)");
    // The command of a loop: I_a* (a trailing star is a superscript).
    assert_eq!(s("I_a*").latex(&d()), "I_{a}^{*}");
    assert_eq!(s("E*").mathml(&d()), "<msup><mi>E</mi><mo>*</mo></msup>");
    assert_eq!(s("I_a*").text(&d()), "I_a*");
}

#[test]
fn explicit_products_fences_and_lists() {
    // Seed 001 (1.x): BW = 2π · 100 rad/s.
    let bw = Expr::equation(
        s("BW"),
        Expr::unit(Expr::Dot(vec![Expr::product(vec![q("2"), s("pi")]), q("100")]), "rad/s"),
    );
    assert_eq!(bw.text(&d()), "BW = 2 pi · 100 rad/s");
    assert_eq!(bw.latex(&d()), "\\mathrm{BW} = 2 \\pi \\cdot 100\\,\\mathrm{rad/s}");
    assert_eq!(
        bw.mathml(&d()),
        "<mrow><mi>BW</mi><mo>=</mo><mrow><mrow><mrow><mn>2</mn><mo>\u{2062}</mo><mi>π</mi></mrow>\
         <mo>\u{22c5}</mo><mn>100</mn></mrow><mspace width=\"0.1667em\"></mspace>\
         <mi mathvariant=\"normal\">rad/s</mi></mrow></mrow>"
    );
    // A sum as a factor of an explicit product is parenthesised.
    let e = Expr::Dot(vec![Expr::frac(s("K"), s("B_1")), Expr::sum(vec![z(), q("-1")])]);
    assert_eq!(e.latex(&d()), "\\frac{K}{B_{1}} \\cdot (z - 1)");
    // |1 - I_a/I_a*| and [i_a, ω_m].
    let bars = Expr::fenced(
        Fence::Bars,
        Expr::sum(vec![q("1"), Expr::frac(s("I_a"), s("I_a*")).negate()]),
    );
    assert_eq!(bars.text(&d()), "|1 - I_a/I_a*|");
    assert_eq!(bars.latex(&d()), "\\left|1 - \\frac{I_{a}}{I_{a}^{*}}\\right|");
    let x = Expr::fenced(Fence::Bracket, Expr::List(vec![s("i_a"), s("omega_m")]));
    assert_eq!(x.text(&d()), "[i_a, omega_m]");
    assert_eq!(x.latex(&d()), "[i_{a}, \\omega_{m}]");
    assert_eq!(
        x.mathml(&d()),
        "<mrow><mo>[</mo><mrow><msub><mi>i</mi><mi>a</mi></msub><mo>,</mo>\
         <msub><mi>ω</mi><mi>m</mi></msub></mrow><mo>]</mo></mrow>"
    );
    assert_eq!(Expr::fenced(Fence::Paren, s("x")).latex(&d()), "(x)");
}

#[test]
fn accents_units_words_and_labels() {
    // Seed 001 problem 6: R̂_p = 4 R_p.
    let e =
        Expr::equation(Expr::accent(Accent::Hat, s("R_p")), Expr::product(vec![q("4"), s("R_p")]));
    assert_eq!(e.text(&d()), "R\u{302}_p = 4 R_p");
    assert_eq!(e.latex(&d()), "\\hat{R}_{p} = 4 R_{p}");
    assert_eq!(
        Expr::accent(Accent::Hat, s("R_p")).mathml(&d()),
        "<msub><mover accent=\"true\"><mi>R</mi><mo>^</mo></mover><mi>p</mi></msub>"
    );
    assert_eq!(Expr::accent(Accent::Ddot, s("theta")).latex(&d()), "\\ddot{\\theta}");
    assert_eq!(Expr::accent(Accent::Dot, s("x")).text(&d()), "x\u{307}");
    // An accent over a group.
    let g = Expr::accent(Accent::Hat, Expr::sum(vec![s("a"), q("1")]));
    assert_eq!(g.latex(&d()), "\\hat{(a + 1)}");
    // A negative value with a unit keeps its sign; a unit escapes LaTeX.
    assert_eq!(Expr::unit(q("-2.6"), "Ω").text(&d()), "-2.6 Ω");
    assert_eq!(Expr::unit(q("5"), "%").latex(&d()), "5\\,\\mathrm{\\%}");
    assert!(Expr::unit(q("4.3"), "mH").mathml(&d()).contains("<mi mathvariant=\"normal\">mH</mi>"));
    // Words and labels.
    assert_eq!(
        Expr::Text("no bandwidth & no pole".into()).latex(&d()),
        "\\text{no bandwidth \\& no pole}"
    );
    assert_eq!(Expr::Text("a<b".into()).mathml(&d()), "<mtext>a&lt;b</mtext>");
    let l = Expr::labelled("cascade:", Expr::equation(s("x"), q("1")));
    assert_eq!(l.text(&d()), "cascade:  x = 1");
    assert_eq!(l.latex(&d()), "\\text{cascade:}\\quad x = 1");
    assert_eq!(
        l.mathml(&d()),
        "<mrow><mtext>cascade:</mtext><mspace width=\"1em\"></mspace><mrow><mi>x</mi><mo>=</mo><mn>1</mn></mrow></mrow>"
    );
}

#[test]
fn scripts_names_and_evaluation_bars() {
    // |ω_m^c(k) - ω_m(k)|_max, B-3's relative difference, written out by hand.
    let k = || vec![Expr::symbol("k")];
    let wc = Expr::script(Expr::symbol("omega_m"), None, Some(Expr::symbol("c")));
    let diff = Expr::sum(vec![Expr::apply_expr(wc, k()), Expr::apply("omega_m", k()).negate()]);
    let e = Expr::script(Expr::fenced(Fence::Bars, diff), Some(Expr::symbol("max")), None);
    assert_eq!(e.text(&d()), "|omega_m^c(k) - omega_m(k)|_max");
    assert_eq!(e.latex(&d()), "|\\omega_{m}^{c}(k) - \\omega_{m}(k)|_{\\mathrm{max}}");
    assert_eq!(
        e.mathml(&d()),
        "<msub><mrow><mo>|</mo><mrow><mrow><msup><msub><mi>ω</mi><mi>m</mi></msub><mi>c</mi></msup>\
         <mo>\u{2061}</mo><mrow><mo>(</mo><mi>k</mi><mo>)</mo></mrow></mrow><mo>\u{2212}</mo>\
         <mrow><msub><mi>ω</mi><mi>m</mi></msub><mo>\u{2061}</mo><mrow><mo>(</mo><mi>k</mi>\
         <mo>)</mo></mrow></mrow></mrow><mo>|</mo></mrow><mi>max</mi></msub>"
    );
    // A script that is a sum is grouped in text only: x_(k + 1), x_{k + 1}.
    let s = Expr::script(Expr::symbol("x"), Some(Expr::sum(vec![Expr::symbol("k"), q("1")])), None);
    assert_eq!(s.text(&d()), "x_(k + 1)");
    assert_eq!(s.latex(&d()), "x_{k + 1}");
    // G(z)|_{z = 1}: a value taken at a point.
    let at = Expr::script(
        Expr::fenced(Fence::Evaluated, Expr::apply("G", vec![z()])),
        Some(Expr::equation(z(), q("1"))),
        None,
    );
    assert_eq!(at.text(&d()), "G(z)|_(z = 1)");
    assert_eq!(at.latex(&d()), "\\left.G(z)\\right|_{z = 1}");
    assert_eq!(
        at.mathml(&d()),
        "<msub><mrow><mrow><mi>G</mi><mo>\u{2061}</mo><mrow><mo>(</mo><mi>z</mi><mo>)</mo></mrow>\
         </mrow><mo>|</mo></mrow><mrow><mi>z</mi><mo>=</mo><mn>1</mn></mrow></msub>"
    );
    // No script at all is the base itself.
    assert_eq!(Expr::script(z(), None, None), z());
    // An applied name that is a ratio is grouped in text, not in LaTeX.
    let r = Expr::apply_expr(Expr::frac(Expr::symbol("a"), Expr::symbol("b")), vec![z()]);
    assert_eq!(r.text(&d()), "(a/b)(z)");
    assert_eq!(r.latex(&d()), "\\frac{a}{b}(z)");
}

#[test]
fn symbols_are_renamed_everywhere() {
    let e = Expr::apply("f", vec![Expr::frac(Expr::symbol("a"), Expr::pow(Expr::symbol("a"), 2))]);
    let mut seen = 0;
    let e = e.map_symbols(&mut |s| {
        seen += 1;
        (s == "a").then(|| Expr::symbol("b"))
    });
    // f itself, then a twice.
    assert_eq!(seen, 3);
    assert_eq!(e.text(&d()), "f(b/b^2)");
}

#[test]
fn complex_roots_print_compactly() {
    // The roots -1 ± 2i of s^2 + 2s + 5 = (s + 1)^2 + 4, as the factor
    // (s - (-1+2i)), and the exam's 4586.6 ± 1982.6i inside w/(…).
    let f = NumFormat::significant(5);
    let root = Expr::complex(-1.0, 2.0);
    let factor = Expr::sum(vec![z(), root.clone().negate()]);
    assert_eq!(factor.text(&f), "z - (-1+2i)");
    assert_eq!(factor.latex(&f), "z - (-1+2i)");
    assert_eq!(
        root.mathml(&f),
        "<mrow><mrow><mo>\u{2212}</mo><mn>1</mn></mrow><mo>+</mo><mn>2</mn>\
         <mo>\u{2062}</mo><mi>i</mi></mrow>"
    );
    let w = Expr::frac(s("w"), Expr::complex(4586.620003, -1982.604016));
    assert_eq!(w.text(&f), "w/(4586.6-1982.6i)");
    assert_eq!(w.latex(&f), "\\frac{w}{4586.6-1982.6i}");
    // A pure imaginary binds as a product: 2i, -2i.
    assert_eq!(Expr::product(vec![Expr::complex(0.0, 2.0), z()]).text(&f), "2i z");
    assert_eq!(Expr::frac(z(), Expr::complex(0.0, -2.0)).text(&f), "z/(-2i)");
}

#[test]
fn one_complex_node_spells_all_three_forms() {
    // The roots 0.2 ± 0.4j of z^2 - 0.4z + 0.2 (Example 4.3.11; by hand,
    // (0.4 ± sqrt(0.16 - 0.8))/2), in the three spellings of one node.
    let f = NumFormat::significant(6);
    let c = |re, im, st| Expr::complex_with(re, im, st);
    assert_eq!(c(0.2, 0.4, ComplexStyle::Compact).text(&f), "0.2+0.4i");
    assert_eq!(c(0.2, 0.4, ComplexStyle::Spaced).text(&f), "0.2 + 0.4j");
    assert_eq!(c(0.2, -0.4, ComplexStyle::Spaced).text(&f), "0.2 - 0.4j");
    assert_eq!(c(0.2, 0.4, ComplexStyle::Conjugates).text(&f), "0.2 ± 0.4j");
    assert_eq!(c(0.2, -0.4, ComplexStyle::Conjugates).text(&f), "0.2 ± 0.4j");
    assert_eq!(c(0.0, 0.5, ComplexStyle::Conjugates).text(&f), "±0.5j");
    assert_eq!(c(0.0, -0.5, ComplexStyle::Spaced).text(&f), "-0.5j");
    assert_eq!(c(0.2, 0.4, ComplexStyle::Conjugates).latex(&f), "0.2 \\pm 0.4j");
    assert_eq!(
        c(0.2, -0.4, ComplexStyle::Spaced).mathml(&f),
        "<mrow><mn>0.2</mn><mo>\u{2212}</mo><mn>0.4</mn><mo>\u{2062}</mo><mi>j</mi></mrow>"
    );
    assert_eq!(
        c(0.2, 0.4, ComplexStyle::Conjugates).mathml(&f),
        "<mrow><mn>0.2</mn><mo>\u{b1}</mo><mn>0.4</mn><mo>\u{2062}</mo><mi>j</mi></mrow>"
    );
    // A scientific imaginary part keeps its unit against it, as roots print.
    let g = NumFormat { sci: SciStyle::Short, ..NumFormat::significant(6) };
    assert_eq!(c(-1.0, 1e-30, ComplexStyle::Spaced).text(&g), "-1 + 1e-30j");
}

#[test]
fn a_spaced_complex_number_is_the_sum_it_stands_for() {
    // As a term of a sum it signs like re + im j: z - (0.2 + 0.4j) for the
    // constant -0.2 - 0.4j, z - 0.5j for -0.5j, z + (0.2 - 0.4j) unchanged.
    let f = NumFormat::default();
    let c = |re, im| Expr::complex_with(re, im, ComplexStyle::Spaced);
    assert_eq!(Expr::sum(vec![z(), c(-0.2, -0.4)]).text(&f), "z - (0.2 + 0.4j)");
    assert_eq!(Expr::sum(vec![z(), c(0.0, -0.5)]).text(&f), "z - 0.5j");
    assert_eq!(Expr::sum(vec![z(), c(0.2, -0.4)]).text(&f), "z + (0.2 - 0.4j)");
    // As a factor: parenthesised with both parts, a product otherwise.
    assert_eq!(Expr::product(vec![c(-0.2, 0.4), z()]).text(&f), "(-0.2 + 0.4j)z");
    assert_eq!(Expr::product(vec![c(0.0, -0.5), z()]).text(&f), "-0.5j z");
    assert_eq!(c(0.0, 0.5).negate(), c(0.0, -0.5));
    // A polynomial with complex coefficients: (z - 0.2 - 0.4j)(z + 0.5j)
    // = z^2 + (-0.2 + 0.1j)z + (0.2 - 0.1j), expanded by hand.
    let w = |re, im| num_complex::Complex64::new(re, im);
    let p = crate::Poly::from_descending([w(1.0, 0.0), w(-0.2, 0.1), w(0.2, -0.1)]);
    assert_eq!(p.to_string(), "z^2 + (-0.2 + 0.1j)z + (0.2 - 0.1j)");
    let p = crate::Poly::from_descending([w(1.0, 0.0), w(0.0, -0.5), w(-0.2, -0.4)]);
    assert_eq!(p.to_string(), "z^2 - 0.5j z - (0.2 + 0.4j)");
    // The compact style is a literal: the exam writes s - (-1-2i), s - (-2i).
    let k = Expr::complex(0.0, -2.0);
    assert_eq!(Expr::sum(vec![s("s"), k.negate()]).text(&f), "s - (-2i)");
}

#[test]
fn a_fraction_is_grouped_as_a_power_base() {
    // (w/2)^2 in every notation: a bare \frac{w}{2}^{2} would read as w/2^2.
    let e = Expr::pow(Expr::frac(s("w"), Expr::int(2)), 2);
    assert_eq!(e.text(&d()), "(w/2)^2");
    assert_eq!(e.latex(&d()), "\\left(\\frac{w}{2}\\right)^{2}");
    assert_eq!(
        e.mathml(&d()),
        "<msup><mrow><mo>(</mo><mfrac><mi>w</mi><mn>2</mn></mfrac><mo>)</mo></mrow><mn>2</mn></msup>"
    );
}

#[test]
fn applied_functions_in_a_row_are_juxtaposed() {
    // Example 4.3.7 of the textbook: G(z)/(1 + G(z)H(z)).
    let of = |n: &str| Expr::apply(n, vec![z()]);
    let loop_gain = Expr::product(vec![of("G"), of("H")]);
    let e = Expr::frac(of("G"), Expr::sum(vec![Expr::int(1), loop_gain]));
    assert_eq!(e.text(&d()), "G(z)/(1 + G(z)H(z))");
    assert_eq!(e.latex(&d()), "\\frac{G(z)}{1 + G(z)H(z)}");
    // A power of z or a name between them keeps its space.
    let e = Expr::product(vec![Expr::pow(z(), -1), of("D"), s("K"), of("G")]);
    assert_eq!(e.text(&d()), "z^-1 D(z) K G(z)");
}

#[test]
fn the_imaginary_unit_after_a_compound_factor_groups_it() {
    // The roots of z^2 - z + 1, 0.5 ± (sqrt(3)/2)j, of z^2 + 3, ±(sqrt(3))j,
    // and of z^2 + 8, ±(2 sqrt(2))j (the quadratic formula); the unit j
    // multiplies the whole magnitude, which `sqrt(3)/2 j` would not say.
    let j = || s("j");
    let sqrt = |n: i64| Expr::call("sqrt", Expr::int(n));
    let half_sqrt3 = Expr::product(vec![Expr::frac(sqrt(3), Expr::int(2)), j()]);
    let e = Expr::sum(vec![q("0.5"), half_sqrt3.clone()]);
    assert_eq!(e.text(&d()), "0.5 + (sqrt(3)/2)j");
    let e = Expr::sum(vec![q("0.5"), half_sqrt3.negate()]);
    assert_eq!(e.text(&d()), "0.5 - (sqrt(3)/2)j");
    let root3 = Expr::product(vec![sqrt(3), j()]);
    assert_eq!(root3.text(&d()), "(sqrt(3))j");
    assert_eq!(root3.negate().text(&d()), "-(sqrt(3))j");
    let two_sqrt2 = Expr::product(vec![Expr::int(2), sqrt(2), j()]);
    assert_eq!(two_sqrt2.text(&d()), "(2 sqrt(2))j");
    assert_eq!(two_sqrt2.negate().text(&d()), "-(2 sqrt(2))j");
    // A fraction number is grouped too (in `1/3 j` the reader must guess
    // whether j is under the bar), a decimal or a name is not.
    assert_eq!(Expr::product(vec![q("1/3"), j()]).text(&d()), "(1/3)j");
    assert_eq!(Expr::product(vec![q("0.4"), j()]).text(&d()), "0.4j");
    assert_eq!(Expr::product(vec![q("-0.4"), j()]).text(&d()), "-0.4j");
    assert_eq!(Expr::product(vec![s("K"), j()]).text(&d()), "K j");
    // The rule is the text's: LaTeX writes the product as any other, and
    // j first (j omega T) or another last name is untouched.
    let e = Expr::product(vec![Expr::frac(sqrt(3), Expr::int(2)), j()]);
    assert_eq!(e.latex(&d()), "\\frac{\\sqrt{3}}{2} j");
    let jwt = Expr::product(vec![j(), s("omega"), s("T")]);
    assert_eq!(jwt.text(&d()), "j omega T");
    assert_eq!(Expr::product(vec![sqrt(3), s("k")]).text(&d()), "sqrt(3) k");
}
