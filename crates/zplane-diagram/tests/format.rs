//! The text format: it round-trips (parse ∘ print = identity on diagrams,
//! print ∘ parse ∘ print = print on text), and the parser never panics.

use proptest::prelude::*;
use zplane_diagram::Diagram;
use zplane_poly::{Poly, Q};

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
         block G Gh = 0.5/(s^2 + 0.3s + 1)\noutput Y G continuous\n"
    );
    assert_eq!(Diagram::parse(&text).unwrap(), d);
}

#[test]
fn comments_blank_lines_and_sum_punctuation() {
    let a = Diagram::parse("# header\n\ninput R   # the reference\nsum E = +R - G\nsampler S E\nblock G S\noutput Y G\n").unwrap();
    let b = Diagram::parse("input R\nsum E R -G\nsampler S E\nblock G S\noutput Y G").unwrap();
    assert_eq!(a, b);
}

/// A coefficient of any size: a mantissa of up to four digits, negative or
/// not, times 10^e with e among -300, -7, 0, 5 and 300; zero one time in
/// six.
fn coeff_f64() -> impl Strategy<Value = f64> {
    let e = prop_oneof![Just(-300), Just(-7), Just(0), Just(5), Just(300)];
    prop_oneof![
        1 => Just(0.0),
        5 => (-9999i32..=9999, e, 0u32..4).prop_map(|(m, e, d)| {
            f64::from(m) / 10f64.powi(d as i32) * 10f64.powi(e)
        }),
    ]
}

/// An exact coefficient: `±n/d` times 10^e (e among -300, 0 and 300),
/// zero one time in six.
fn coeff_q() -> impl Strategy<Value = Q> {
    let e = prop_oneof![Just(-300), Just(0), Just(300)];
    prop_oneof![
        1 => Just(Q::from_integer(0.into())),
        5 => (-999i64..=999, 1i64..50, e).prop_map(|(n, d, e)| {
            let ten = num_bigint::BigInt::from(10).pow(300);
            let q = Q::new(n.into(), d.into());
            match e {
                300 => q * Q::from_integer(ten),
                -300 => q / Q::from_integer(ten),
                _ => q,
            }
        }),
    ]
}

/// The diagram `period 0.1; input R; sampler R* R; block G R* = g;
/// output Y G`, with a
/// digital block `D` before the block when `digital` is given.
fn one_block(g: impl Into<Block>, digital: Option<zplane_tf::Tf<zplane_tf::Z, f64>>) -> Diagram {
    let mut b = Diagram::builder().period(0.1);
    let r = b.input("R");
    let mut x = b.sampler("R*", r);
    if let Some(dz) = digital {
        x = b.digital_tf("D", dz, x);
    }
    let g = match g.into() {
        Block::F64(g) => b.block_tf("G", g, x),
        Block::Exact(g) => b.block_exact("G", g, x),
    };
    b.output("Y", g);
    b.build().expect("a valid diagram")
}

/// A block's transfer function, f64 or exact.
enum Block {
    F64(zplane_tf::Tf<zplane_tf::S, f64>),
    Exact(zplane_tf::Tf<zplane_tf::S, Q>),
}

impl From<zplane_tf::Tf<zplane_tf::S, f64>> for Block {
    fn from(g: zplane_tf::Tf<zplane_tf::S, f64>) -> Self {
        Block::F64(g)
    }
}

impl From<zplane_tf::Tf<zplane_tf::S, Q>> for Block {
    fn from(g: zplane_tf::Tf<zplane_tf::S, Q>) -> Self {
        Block::Exact(g)
    }
}

/// Write, then read: the same diagram, and so again from what was read
/// (which holds the exact form of the text, so its text may spell a long
/// decimal as the library's exact fraction, the same value).
fn round_trip(d: &Diagram) -> Result<(), TestCaseError> {
    let read = |t: &str| Diagram::parse(t).map_err(|e| TestCaseError::fail(format!("{e}\n{t}")));
    let printed = d.to_text();
    let back = read(&printed)?;
    prop_assert_eq!(&back, d, "{}", printed);
    let again = back.to_text();
    prop_assert_eq!(&read(&again)?, d, "{}", again);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    /// Blocks with f64 coefficients of any size and sign, zeros among them,
    /// and a digital block: each coefficient is written as its shortest
    /// round-trip decimal and read back to the same double.
    #[test]
    fn f64_blocks_round_trip(
        num in prop::collection::vec(coeff_f64(), 1..4),
        den in prop::collection::vec(coeff_f64(), 1..4),
        dnum in prop::collection::vec(coeff_f64(), 1..3),
    ) {
        let g = zplane_tf::Tf::try_new(Poly::from_descending(num), Poly::from_descending(den), zplane_tf::S);
        prop_assume!(g.is_ok());
        let g = g.unwrap();
        let finite = |p: &Poly<f64>| p.coeffs().iter().all(|c| c.is_finite());
        prop_assume!(finite(g.num()) && finite(g.den()));
        // The f64 normalisation can leave a common factor s that the exact
        // reading cancels: a numerator that underflowed to 0 over s (0/s),
        // or constant terms that did (1e-7 s/s); such values read back
        // reduced, so they are not the writer's to keep. Random
        // coefficients share no other root.
        prop_assume!(!g.num().is_zero() || g.den().degree() == Some(0));
        prop_assume!(g.num().coeff(0) != 0.0 || g.den().coeff(0) != 0.0);
        // D(z) = dnum/(z - 0.5), its numerator's coefficients as drawn.
        let dz = zplane_tf::Tf::try_new(
            Poly::from_descending(dnum),
            Poly::from_descending(vec![1.0, -0.5]),
            zplane_tf::Z::new(0.1),
        );
        prop_assume!(dz.as_ref().is_ok_and(|d| finite(d.num())));
        round_trip(&one_block(g, dz.ok()))?;
    }

    /// Exact blocks: fractions of either sign, 10^±300 and zeros, written
    /// exactly (`1/3 s`, `(1/3)/(s + 1)`) and read back exactly.
    #[test]
    fn exact_blocks_round_trip(
        num in prop::collection::vec(coeff_q(), 1..4),
        den in prop::collection::vec(coeff_q(), 1..4),
    ) {
        let g = zplane_tf::Tf::try_new(Poly::from_descending(num), Poly::from_descending(den), zplane_tf::S);
        prop_assume!(g.is_ok());
        let g = g.unwrap();
        // Its f64 form must be finite for the model to hold it.
        let f = g.to_f64();
        prop_assume!(f.num().coeffs().iter().chain(f.den().coeffs()).all(|c| c.is_finite()));
        round_trip(&one_block(g, None))?;
    }
}
