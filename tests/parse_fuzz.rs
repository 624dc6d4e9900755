//! Property: the parser returns a value or an error for every string, never
//! panics, and every error's span lies inside the input on character
//! boundaries (so the caret rendering is well defined).

use proptest::prelude::*;
use zplane::poly::parse::parse_ratio_q;
use zplane::prelude::*;

/// Strings over the expression alphabet, so that most of them get deep into
/// the parser rather than failing at the first character.
fn expression_like() -> impl Strategy<Value = String> {
    proptest::collection::vec(
        prop_oneof![
            Just("z"),
            Just("s"),
            Just("w"),
            Just("K"),
            Just("+"),
            Just("-"),
            Just("*"),
            Just("/"),
            Just("^"),
            Just("("),
            Just(")"),
            Just(" "),
            Just("0.368"),
            Just("3/4"),
            Just("2"),
            Just("-1"),
            Just("1e-3"),
            Just("z^-1"),
            Just("."),
            Just("e"),
            Just("999999"),
            Just("·"),
        ],
        0..24,
    )
    .prop_map(|parts| parts.concat())
}

fn check(input: &str) {
    if let Err(e) = parse_ratio_q(input) {
        assert!(e.start <= e.end && e.end <= input.len(), "{input:?}: span {e:?}");
        assert!(input.is_char_boundary(e.start) && input.is_char_boundary(e.end), "{input:?}");
        assert!(!e.message.is_empty());
        let _ = e.render(input);
    }
    let _ = input.parse::<Poly<Q>>();
    let _ = input.parse::<Poly<f64>>();
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_strings_never_panic(input in any::<String>()) {
        check(&input);
    }

    #[test]
    fn expression_like_strings_never_panic(input in expression_like()) {
        check(&input);
    }
}
