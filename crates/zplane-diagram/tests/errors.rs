//! Diagrams that are not well posed, and bad text: each error names the
//! node or signal at fault (or the line and column).

use zplane_diagram::{Diagram, DiagramError, SumSign::Minus, SumSign::Plus};
use zplane_tf::{Tf, Z};

fn parse_err(text: &str) -> DiagramError {
    Diagram::parse(text).unwrap_err()
}

#[test]
fn algebraic_loop_of_digital_blocks_without_delay() {
    let e = parse_err("input R\nsampler R* R\nsum E +R* -D\ndigital D E\noutput Y D");
    assert_eq!(e, DiagramError::AlgebraicLoop { nodes: vec!["E".into(), "D".into()] });
    assert_eq!(
        e.to_string(),
        "algebraic loop through E -> D with no continuous block, sampler-and-block or delay to break it"
    );
    // A delay breaks it.
    assert!(
        Diagram::parse("input R\nsampler R* R\nsum E +R* -Z1\ndigital D E\ndelay Z1 D\noutput Y D")
            .is_ok()
    );
}

#[test]
fn algebraic_loop_through_a_sampler_and_a_hold_alone() {
    let e = parse_err("input R\nsum E +R -Gh\nsampler E* E\nhold Gh E*\noutput Y Gh");
    assert!(
        matches!(&e, DiagramError::AlgebraicLoop { nodes } if nodes.contains(&"Gh".to_string())),
        "{e}"
    );
}

#[test]
fn algebraic_loop_of_sums_alone() {
    let e = parse_err("input R\nsum A +R +B\nsum B +A\noutput Y A");
    assert!(matches!(&e, DiagramError::AlgebraicLoop { nodes } if nodes == &["A", "B"]), "{e}");
}

#[test]
fn a_loop_through_a_concrete_biproper_block_only_is_algebraic() {
    let e = parse_err("input R\nsum E +R -K\nblock K E = 2\noutput Y K");
    assert!(matches!(&e, DiagramError::AlgebraicLoop { nodes } if nodes == &["E", "K"]), "{e}");
}

#[test]
fn unconnected_port() {
    let mut b = Diagram::builder();
    let r = b.input("R");
    let h = b.block_open("H", None);
    b.output("Y", r);
    let _ = h;
    let e = b.build().unwrap_err();
    assert_eq!(e.to_string(), "the input of block H is not connected");
}

#[test]
fn two_inputs_on_a_one_input_block() {
    let mut b = Diagram::builder();
    let r = b.input("R");
    let g = b.block("G", r);
    b.connect(r, g);
    b.output("Y", g);
    assert_eq!(b.build().unwrap_err().to_string(), "block G has 2 inputs connected, expected 1");
}

#[test]
fn digital_block_fed_by_a_continuous_signal() {
    let e = parse_err("input R\nsum E +R -G\ndigital D E\nhold Gh D\nblock G Gh\noutput Y G");
    assert_eq!(
        e.to_string(),
        "digital block D is fed by the continuous signal E; put a sampler before it"
    );
}

#[test]
fn delay_fed_by_a_continuous_signal() {
    let e = parse_err("input R\ndelay Z1 R\noutput Y Z1");
    assert_eq!(
        e.to_string(),
        "delay Z1 is fed by the continuous signal R; put a sampler before it"
    );
}

#[test]
fn hold_fed_by_an_unsampled_signal() {
    let e = parse_err("input R\nblock G R\nhold Gh G\noutput Y Gh");
    assert_eq!(
        e,
        DiagramError::UnsampledInput { name: "Gh".into(), kind: "hold", from: "G".into() }
    );
}

#[test]
fn sampler_of_a_sampled_signal_and_a_mixed_sum() {
    let e = parse_err("input R\nsampler A R\nsampler B A\noutput Y B");
    assert_eq!(e.to_string(), "sampler B is fed by the already sampled signal A");
    let e = parse_err("input R\nsampler A R\nsum E +A -R\nblock G E\noutput Y G");
    assert_eq!(e.to_string(), "sum E adds the sampled signal A and the continuous signal R");
}

#[test]
fn samplers_of_different_periods() {
    let e = parse_err("period 0.1\ninput R\nsampler A R period 0.05\nblock G A\noutput Y G");
    assert_eq!(e.to_string(), "sample periods differ: A has 0.05 s, the diagram 0.1 s");
    // A digital block of another period is caught the same way.
    let mut b = Diagram::builder().period(0.1);
    let r = b.input("R");
    let rs = b.sampler("R*", r);
    let d = b.digital_tf("D", Tf::<Z, f64>::parse("z/(z - 0.5)", Z::new(0.2)).unwrap(), rs);
    b.output("Y", d);
    assert!(matches!(b.build(), Err(DiagramError::PeriodMismatch { name, .. }) if name == "D"));
}

#[test]
fn unknown_and_repeated_names() {
    let e = parse_err("input R\nsum E +R -Q\noutput Y E");
    assert_eq!(
        e,
        DiagramError::Parse {
            line: 2,
            column: 11,
            expected: "the name of a node defined in the diagram".into(),
            found: "'Q'".into()
        }
    );
    let e = parse_err("input R\nblock R R\noutput Y R");
    assert_eq!(
        e.to_string(),
        "line 2, column 7: expected a new name (R is already defined on line 1), found 'R'"
    );
    let mut b = Diagram::builder();
    let r = b.input("R");
    let g = b.block("G", r);
    let g2 = b.block("G", g);
    b.output("Y", g2);
    assert_eq!(b.build().unwrap_err().to_string(), "two nodes are named G; names must be unique");
    let mut b = Diagram::builder();
    let r = b.input("R");
    b.add_to_sum(r, r, Plus);
    b.output("Y", r);
    assert_eq!(b.build().unwrap_err(), DiagramError::NotASum { name: "R".into() });
}

#[test]
fn output_that_feeds_something_and_no_output() {
    let e = parse_err("input R\noutput Y R\nblock G Y");
    assert_eq!(e.to_string(), "output Y is read by G; an output feeds nothing");
    assert_eq!(parse_err("input R\nblock G R"), DiagramError::NoOutput);
}

#[test]
fn parse_errors_carry_line_column_and_expectation() {
    let cases: [(&str, usize, usize, &str); 8] = [
        ("input R\nblok G R", 2, 1, "a statement (period, param"),
        ("input R\nblock G", 2, 8, "the name of the signal feeding G"),
        ("input R\nblock G R = 1/(s + ", 2, 19, "a transfer function in s"),
        ("input R\nblock G R = 1/(z + 1)\noutput Y G", 2, 16, "a transfer function in s"),
        ("period -1", 1, 8, "a positive sample period"),
        ("input R\nsampler S R\ndelay D S x\noutput Y D", 3, 11, "the number of samples of delay"),
        ("input R\nsum E +R -\noutput Y E", 2, 11, "a name after the sign"),
        ("input 2R", 1, 7, "a name (a letter"),
    ];
    for (text, line, column, expected) in cases {
        match Diagram::parse(text) {
            Err(DiagramError::Parse { line: l, column: c, expected: e, .. }) => {
                assert_eq!((l, c), (line, column), "{text:?}: {e}");
                assert!(e.starts_with(expected), "{text:?}: {e}");
            }
            other => panic!("{text:?}: expected a parse error, got {other:?}"),
        }
    }
}

#[test]
fn digital_expression_needs_a_period() {
    let e = parse_err("input R\nsampler S R\ndigital D S = z/(z - 0.5)\noutput Y D");
    assert!(matches!(&e, DiagramError::Parse { line: 3, column: 15, .. }), "{e}");
}

#[test]
fn builder_ids_from_elsewhere_are_reported() {
    let mut other = Diagram::builder();
    for name in ["A", "B", "C", "D"] {
        other.input(name);
    }
    let far = other.input("E");
    let mut b = Diagram::builder();
    let r = b.input("R");
    b.connect(far, r);
    b.output("Y", r);
    assert!(matches!(b.build(), Err(DiagramError::UnknownNode { index: 4, .. })));
    let _ = Minus;
}
