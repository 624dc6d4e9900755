//! Blocks given exactly keep their exact poles through the conversion.

use zplane_diagram::Diagram;

/// `1/(s + 1)^60` after a hold at `T = 0.1`: the pulse transfer function's
/// sixty poles are all `e^{-0.1}` (closed form: zoh maps the pole `-1` of
/// multiplicity 60 to `e^{-T}` of multiplicity 60).
#[test]
fn a_sixtyfold_pole_after_a_hold_stays_one_pole() {
    let text = "period 0.1\ninput R\nsampler R* R\nhold H R*\nblock G H = 1/(s + 1)^60\noutput Y G";
    let d: Diagram = text.parse().unwrap();
    let g = d.find("G").unwrap();
    assert!(d.node(g).exact_tf().is_some());
    let v = d.reduce().unwrap().pulse_tf().unwrap().evaluate(&[]).unwrap();
    let poles = v.poles.expect("an open-loop value has known poles");
    let want = (-0.1f64).exp();
    assert_eq!(poles.iter().map(|r| r.multiplicity).sum::<usize>(), 60);
    for r in &poles {
        assert!((r.value.re - want).abs() < 1e-12 && r.value.im.abs() < 1e-12, "{r:?}");
    }
}

/// The text format prints a block's exact form, so `1/3` reads back as
/// `1/3` (not as the decimal of its `f64`) and the diagram compares equal.
#[test]
fn exact_blocks_round_trip_through_the_text_format() {
    let text = "period 0.1\ninput R\nsampler R* R\nblock G R* = (s + 1/3)/(s^2 + 0.25 s + 7/9)\noutput Y G";
    let d: Diagram = text.parse().unwrap();
    let printed = d.to_text();
    assert!(printed.contains("block G R* = (s + 1/3)/(s^2 + 0.25s + 7/9)"), "{printed}");
    assert_eq!(Diagram::parse(&printed).unwrap(), d);
}

/// `period 1000`, a hold and `1/(s + 1)`: zoh gives `(1 - q)/(z - q)` with
/// `q = e^{-1000}` (below the smallest double, so 0): `1/z`, one pole at 0
/// (closed form; `c2d` gives the same), not `1/z^2`.
#[test]
fn an_underflowing_pole_is_one_pole_at_zero() {
    let text = "period 1000\ninput R\nsampler R* R\nhold H R*\nblock G H = 1/(s + 1)\noutput Y G";
    let d: Diagram = text.parse().unwrap();
    let v = d.reduce().unwrap().pulse_tf().unwrap().evaluate(&[]).unwrap();
    assert_eq!(v.tf.to_string(), "1/z");
}
