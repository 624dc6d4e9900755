//! The case-study report: the page, the text table and the JSON, first on
//! small hand-made documents, then on the seeds' motor and a changed one.

use zplane_motor::report::{self, Block, Document, Figure, Section, render_document, text_table};
use zplane_motor::{DcMotor, Inline, MotorError, Prose, Quantity, Value};
use zplane_poly::expr::{Expr, NumFormat};

fn sym(name: &str) -> Expr {
    Expr::symbol(name)
}

/// `e^{-R_p T/L_p}`.
fn pole() -> Expr {
    Expr::call("exp", Expr::frac(Expr::product(vec![sym("R_p"), sym("T")]), sym("L_p")).negate())
}

fn prose(parts: Vec<Inline>) -> Prose {
    Prose(parts)
}

fn small_doc() -> Document {
    let nsd = Expr::apply("NSD", vec![sym("z")]);
    let mut s =
        Section::new("A-2", prose(vec![Inline::from("Problem A-2: "), Inline::from(nsd.clone())]));
    let zi = || Expr::pow(sym("z"), -1);
    let form = Expr::frac(
        Expr::product(vec![sym("b"), zi()]),
        Expr::sum(vec![Expr::int(1), Expr::product(vec![sym("a"), zi()]).negate()]),
    );
    let note = prose(vec![
        Inline::from("1/0.0437, with B_1 rounded: "),
        Inline::from(Expr::frac(Expr::int(1), Expr::real(0.0437))),
    ]);
    s.text(prose(vec![
        Inline::from("The pole is "),
        Inline::from(pole()),
        Inline::from("; a dollar sign is $5 and <b> is text."),
    ]))
    .formula(Expr::equation(nsd, form), NumFormat::default())
    .quantities(vec![
        Quantity::new("000.A2.exp", "A2.exp", pole(), Value::Real(0.88609))
            .seed("0.8861", true, None),
        Quantity::new(
            "001.P4.CFF",
            "P4.CFF.gain",
            Expr::frac(Expr::int(1), sym("B_1")),
            Value::Real(22.87249),
        )
        .seed_prose("22.8833".into(), false, Some(note)),
        Quantity::new(
            "x.num",
            "x.num",
            Expr::frac(Expr::int(1), sym("z")),
            Value::Coeffs { var: "z", values: vec![1.0] },
        ),
        Quantity::new(
            "x.den",
            "x.den",
            Expr::frac(Expr::int(1), sym("z")),
            Value::Coeffs { var: "z", values: vec![1.0, 0.0] },
        ),
    ]);
    s.figure(Figure {
        id: "f1".into(),
        caption: prose(vec![Inline::from("A figure with "), Inline::from(Expr::pow(sym("x"), 2))]),
        svg: "<?xml version=\"1.0\"?><svg viewBox=\"0 0 10 10\"></svg>".into(),
    });
    Document { title: "Small".into(), intro: vec![Block::Text("Intro.".into())], sections: vec![s] }
}

#[test]
fn a_small_document_renders_every_part() {
    let r = render_document(&small_doc(), true);
    // Title of the section twice (heading and contents), one inline formula
    // in the text, the displayed equation, three analytic cells (the two
    // rows with the same form share one), the formula the note holds, and
    // one in the caption.
    assert_eq!(r.math, 2 + 1 + 1 + 3 + 1 + 1);
    assert_eq!(r.figures, 1);
    assert!(r.html.contains(&format!("data-figures=\"1\" data-math=\"{}\"", r.math)));
    assert_eq!(r.html.matches("<math").count(), r.math);
    // Words are words: a dollar sign needs no escape, markup is escaped.
    assert!(r.html.contains("a dollar sign is $5 and &lt;b&gt; is text."));
    // Inline formulas are inline, the displayed one is a block.
    assert_eq!(r.html.matches("<math display=\"block\">").count(), 1);
    assert!(r.html.contains("The pole is <math><msup><mi>e</mi>"));
    assert!(r.html.contains("✓ agrees") && r.html.contains("✗ seed differs"));
    assert!(r.html.contains("rowspan=\"2\""));
    // The XML declaration of the SVG is dropped inside HTML.
    assert!(!r.html.contains("<?xml"));
    assert!(r.html.contains("<figure id=\"fig-f1\" data-fig=\"f1\"><svg viewBox"));
    // Self-contained: no external reference, no script.
    assert!(!r.html.contains("src=") && !r.html.contains("href=\"http"));
    assert!(!r.html.contains("<script"));
}

#[test]
fn another_motor_claims_no_agreement() {
    let r = render_document(&small_doc(), false);
    assert!(r.html.contains("Seed prints (seeds' motor)"));
    assert!(r.html.contains("not compared: another motor"));
    assert!(!r.html.contains("✓ agrees"));
}

#[test]
fn the_text_table_is_aligned() {
    let doc = small_doc();
    let qs: Vec<Quantity> = doc.quantities().cloned().collect();
    let t = text_table(&qs);
    let lines: Vec<&str> = t.lines().take_while(|l| !l.is_empty()).collect();
    assert_eq!(lines.len(), qs.len() + 1);
    // Each column starts at the same character offset on every line.
    let col = |l: &str, word: &str| l.find(word).map(|i| l[..i].chars().count());
    let value_col = col(lines[0], "value");
    assert_eq!(col(lines[1], "0.88609"), value_col);
    assert_eq!(col(lines[2], "22.87249"), value_col);
    assert!(lines.iter().all(|l| !l.ends_with(' ')));
    assert!(lines[2].ends_with("differs [1]"));
    // The note is listed in full under the table.
    assert!(t.ends_with("[1] P4.CFF.gain: 1/0.0437, with B_1 rounded: 1/0.0437\n"));
}

fn seed_quantities() -> Vec<Quantity> {
    report::quantities(&DcMotor::default()).expect("the seeds' motor derives")
}

#[test]
fn the_seed_report_holds_every_quantity_formula_and_figure() {
    let m = DcMotor::default();
    let doc = report::document(&m).expect("the report builds");
    let r = render_document(&doc, true);
    // Every formula of the page is a <math> element written from a tree.
    assert_eq!(r.html.matches("<math").count(), r.math);
    // Every quantity that is not a long series is in a table, by name.
    for q in seed_quantities() {
        let long = matches!(&q.value, Value::Series(y) if y.len() > 10);
        let row = format!("<tr id=\"q-{}\">", q.name);
        assert_eq!(r.html.contains(&row), !long, "{}", q.name);
    }
    // The figures the seeds show, by id.
    for id in [
        "B3-step",
        "C1-a-ia",
        "C1-a-wm",
        "C1-b-ia",
        "C1-b-wm",
        "C1-c-ia",
        "C1-c-wm",
        "P1-bode",
        "P3-track",
        "P3-error",
        "P4-track",
        "P4-error",
        "P4-bode",
        "P5-bode",
        "P5-response",
        "P6-track-bode",
        "P6-dist-bode",
    ] {
        assert!(r.html.contains(&format!("data-fig=\"{id}\"><svg")), "figure {id}");
    }
    assert_eq!(r.figures, doc.figure_count());
    assert_eq!(r.html.matches("<svg").count(), r.figures);
    // The seed's wrong CFF gain (golden 001.P4.CFF: 22.8833 printed, 22.87249 right)
    // shows as a disagreement.
    let cff = r.html.find("<tr id=\"q-exam.P4.CFF.gain\">").expect("CFF row");
    let row_end = cff + r.html[cff..].find("</tr>").unwrap_or(0);
    assert!(r.html[cff..row_end].contains("✗ seed differs"));
    assert!(r.html[cff..row_end].contains("22.8833"));
    assert!(!r.html.contains("not compared"));
}

#[test]
fn a_changed_motor_rederives_and_says_the_seed_columns_are_the_seeds() {
    let mut m = DcMotor::default();
    m.set("Rp", "5.2").expect("a valid value");
    let html = report::render_html(&m).expect("the report builds");
    assert!(html.contains("This motor is not the seeds' motor"));
    assert!(html.contains("Seed prints (seeds' motor)"));
    assert!(!html.contains("✓ agrees"));
    // The motor table shows the new value, exact.
    assert!(html.contains("<td>26/5</td>"));

    let j = report::json(&m).expect("json");
    assert_eq!(j["seed_motor"], false);
    assert_eq!(j["motor"]["Rp"]["exact"], "26/5");
    // e^{-R_p T/L_p} with R_p = 5.2, T = 0.2 ms, L_p = 4.3 mH, computed here
    // from its definition: the report re-derives, it does not reuse the seed.
    let want = (-5.2f64 * 0.0002 / 0.0043).exp();
    let got = j["quantities"]["A2.exp"]["value"].as_f64().unwrap_or(f64::NAN);
    assert!((got / want - 1.0).abs() < 1e-12, "{got} vs {want}");
}

#[test]
fn json_names_every_quantity_once() {
    let qs = seed_quantities();
    let j = report::json(&DcMotor::default()).expect("json");
    let map = j["quantities"].as_object().expect("an object");
    assert_eq!(map.len(), qs.len(), "quantity names are unique");
    assert_eq!(j["seed_motor"], true);
    // Golden 000.B1.wn: ω_n = 551.2494617 rad/s (rel 1e-6); the seed prints 551.2495.
    let wn = &map["B1.wn"];
    assert_eq!(wn["id"], "000.B1.wn");
    assert_eq!(wn["unit"], "rad/s");
    let v = wn["value"].as_f64().unwrap_or(f64::NAN);
    assert!((v / 551.2494617 - 1.0).abs() < 1e-6);
    assert_eq!(wn["seed"]["printed"], "551.2495");
    assert_eq!(wn["seed"]["agrees"], true);
    assert_eq!(wn["text"], "551.2494617");
}

#[test]
fn the_text_table_lists_the_seed_motor() {
    let qs = seed_quantities();
    let t = text_table(&qs);
    let rows = t.lines().take_while(|l| !l.is_empty()).count();
    assert_eq!(rows, qs.len() + 1);
    // No row is wider than a wide terminal page.
    assert!(t.lines().take(rows).all(|l| l.chars().count() <= 160), "{t}");
    // Golden 000.A2.exp = 0.8860957781, printed 0.8861.
    let line = t.lines().find(|l| l.starts_with("A2.exp ")).expect("A2.exp row");
    assert!(line.contains("0.8860957781") && line.contains("0.8861") && line.contains("agrees"));
}

#[test]
fn write_report_writes_one_page() -> Result<(), MotorError> {
    let dir = std::env::temp_dir().join(format!("zplane-report-test-{}", std::process::id()));
    let path = report::write_report(&DcMotor::default(), &dir)?;
    assert_eq!(path, dir.join(report::REPORT_FILE));
    let html = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(html.starts_with("<!DOCTYPE html>") && html.ends_with("</html>\n"));
    // A directory that cannot be made (its parent is a file) is an error value.
    let bad = path.join("sub");
    let e = report::write_report(&DcMotor::default(), &bad);
    assert!(matches!(e, Err(MotorError::Report(report::ReportError::Io { .. }))), "{e:?}");
    let _ = std::fs::remove_dir_all(&dir);
    Ok(())
}

#[test]
fn transfer_functions_are_typeset_from_the_tree() {
    let doc = report::document(&DcMotor::default()).expect("the report builds");
    let formulas: Vec<&report::Formula> = doc
        .blocks()
        .filter_map(|b| match b {
            Block::Formula(f) => Some(f),
            _ => None,
        })
        .collect();
    // Θ/I_a = K_T T^2/(2 J_m) z^-1 (1 + z^-1)/(1 - z^-1)^2 with
    // K_T T^2/(2 J_m) = 0.14 · (2e-4)^2/(2 · 1.5e-5) = 7/37500 = 1.86667e-4
    // (golden 000.A1.KT_T2_over_2Jm), to six significant digits.
    let latex: Vec<String> = formulas.iter().map(|f| f.latex()).collect();
    let theta = "\\frac{\\Theta(z)}{I_{a}(z)} = 1.86667 \\times 10^{-4} \
                 \\frac{z^{-1} (1 + z^{-1})}{1 - 2 z^{-1} + z^{-2}}";
    assert!(latex.iter().any(|l| l == theta), "{latex:#?}");
    // P1: C_LP(z) = 2.7010 (z - 0.8805)/(z - 1) (golden 001.P1.CLP, four decimals).
    assert!(
        latex.iter().any(|l| l == "C_{LP}(z) = 2.7010 \\frac{z - 0.8805}{z - 1}"),
        "{latex:#?}"
    );
    // Its MathML is the same tree: the gain, then one stacked fraction.
    let clp = formulas
        .iter()
        .find(|f| f.latex().starts_with("C_{LP}(z) = 2.7010"))
        .map(|f| f.mathml_element(true))
        .unwrap_or_default();
    assert!(
        clp.starts_with("<math display=\"block\"><mrow><mrow><msub><mi>C</mi><mi>LP</mi></msub>")
    );
    assert!(clp.contains("<mn>2.7010</mn><mo>\u{2062}</mo><mfrac>"), "{clp}");
    assert_eq!(clp.matches("<mfrac>").count(), 1);
    // Every formula block is one <math> element of the page.
    let r = render_document(&doc, true);
    let tree_math = formulas.len();
    assert!(tree_math >= 14, "{tree_math}");
    assert!(r.html.matches("<math display=\"block\"><mrow>").count() >= tree_math);
}
