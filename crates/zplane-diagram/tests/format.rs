//! The text format: it round-trips (parse ∘ print = identity on diagrams,
//! print ∘ parse ∘ print = print on text), and the parser never panics.

use proptest::prelude::*;
use zplane_diagram::Diagram;

/// A first- or second-order block with small exact coefficients.
fn block_expr() -> impl Strategy<Value = String> {
    prop_oneof![
        (1u32..9, 0u32..6).prop_map(|(k, p)| format!("{k}/(s + {p})")),
        (1u32..9, 0u32..5, 1u32..7).prop_map(|(k, a, b)| format!("{k}/(s^2 + {a} s + {b})")),
        (1u32..9, 1u32..5, 1u32..5).prop_map(|(k, z, p)| format!("{k} (s + {z})/(s (s + {p}))")),
        Just(String::new()),
    ]
}

/// One stage of a cascade of loops: whether the error is sampled, whether a
/// digital block and a hold follow, the block, and where the feedback is
/// taken (none, the block, or a block `F` after a sampler on the block's
/// output).
#[derive(Debug, Clone)]
struct Stage {
    sampled: bool,
    digital: Option<u32>,
    hold: bool,
    block: String,
    feedback: u8,
    output_continuous: bool,
}

fn stage() -> impl Strategy<Value = Stage> {
    (any::<bool>(), prop::option::of(1u32..5), any::<bool>(), block_expr(), 0u8..3, any::<bool>())
        .prop_map(|(sampled, digital, hold, block, feedback, output_continuous)| Stage {
            sampled,
            digital,
            hold,
            block,
            feedback,
            output_continuous,
        })
}

/// A well-posed text for a cascade of stages (a sampler always precedes a
/// digital block or a hold; a symbolic block or a strictly proper one
/// closes every loop).
fn diagram_text(stages: &[Stage], period: bool) -> String {
    let mut s = String::new();
    if period {
        s.push_str("period 0.1\n");
    }
    s.push_str("input R\n");
    let mut prev = "R".to_string();
    for (i, st) in stages.iter().enumerate() {
        let fb = match st.feedback {
            1 => format!(" -G{i}"),
            2 => format!(" -F{i}"),
            _ => String::new(),
        };
        s.push_str(&format!("sum E{i} +{prev}{fb}\n"));
        let mut sig = format!("E{i}");
        if st.sampled || st.digital.is_some() || st.hold {
            s.push_str(&format!("sampler E{i}* {sig}\n"));
            sig = format!("E{i}*");
            if let Some(p) = st.digital {
                let expr = if period { format!(" = z/(z - 0.{p})") } else { String::new() };
                s.push_str(&format!("digital D{i} {sig}{expr}\n"));
                sig = format!("D{i}");
            }
            if st.hold {
                s.push_str(&format!("hold H{i} {sig}\n"));
                sig = format!("H{i}");
            }
        }
        if st.block.is_empty() {
            s.push_str(&format!("block G{i} {sig}\n"));
        } else {
            s.push_str(&format!("block G{i} {sig} = {}\n", st.block));
        }
        if st.feedback == 2 {
            s.push_str(&format!("sampler Y{i}* G{i}\nblock F{i} Y{i}*\n"));
        }
        prev = format!("G{i}");
    }
    let kind = if stages.last().is_some_and(|s| s.output_continuous) { " continuous" } else { "" };
    s.push_str(&format!("output Y {prev}{kind}\n"));
    s
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn text_round_trips(stages in prop::collection::vec(stage(), 1..4), period in any::<bool>()) {
        let text = diagram_text(&stages, period);
        let d = Diagram::parse(&text).map_err(|e| TestCaseError::fail(format!("{e}\n{text}")))?;
        let printed = d.to_text();
        let back = Diagram::parse(&printed).map_err(|e| TestCaseError::fail(format!("{e}\n{printed}")))?;
        prop_assert_eq!(&back, &d);
        prop_assert_eq!(back.to_text(), printed);
        // Every such diagram reduces.
        let red = d.reduce().map_err(|e| TestCaseError::fail(format!("{e}\n{text}")))?;
        prop_assert!(red.to_string().starts_with("Y(z) = "));
    }

    #[test]
    fn parser_never_panics_on_arbitrary_text(text in any::<String>()) {
        let _ = Diagram::parse(&text);
    }

    #[test]
    fn parser_never_panics_on_statement_soup(words in prop::collection::vec(prop_oneof![
        Just("input"), Just("block"), Just("sampler"), Just("hold"), Just("digital"),
        Just("delay"), Just("sum"), Just("output"), Just("period"), Just("param"),
        Just("R"), Just("G"), Just("E*"), Just("+R"), Just("-G"), Just("="), Just("1/(s+"),
        Just("0.1"), Just("-1"), Just("2"), Just("continuous"), Just("#"), Just("\n"),
        Just("z^-1"), Just("é"), Just("period"), Just("a/(s (s + a))"),
    ], 0..24)) {
        let text = words.join(" ");
        let _ = Diagram::parse(&text);
    }
}

#[test]
fn builder_diagrams_print_and_parse_back() {
    use zplane_diagram::SumSign::{Minus, Plus};
    let mut b = Diagram::builder().period(0.25);
    let r = b.input("R");
    let e = b.sum("E", [(r, Plus)]);
    let es = b.sampler("E*", e);
    let d1 = b.delay("Z2", 2, es);
    let h = b.hold("Gh", d1);
    let g = b.block_tf("G", "0.5/(s^2 + 0.3 s + 1)".parse().unwrap(), h);
    b.add_to_sum(e, g, Minus);
    b.output_continuous("Y", g);
    let d = b.build().unwrap();
    let text = d.to_text();
    assert_eq!(
        text,
        "period 0.25\ninput R\nsum E +R -G\nsampler E* E\ndelay Z2 E* 2\nhold Gh Z2\n\
         block G Gh = 0.5/(s^2 + 0.3*s + 1)\noutput Y G continuous\n"
    );
    assert_eq!(Diagram::parse(&text).unwrap(), d);
}

#[test]
fn comments_blank_lines_and_sum_punctuation() {
    let a = Diagram::parse("# header\n\ninput R   # the reference\nsum E = +R - G\nsampler S E\nblock G S\noutput Y G\n").unwrap();
    let b = Diagram::parse("input R\nsum E R -G\nsampler S E\nblock G S\noutput Y G").unwrap();
    assert_eq!(a, b);
}
