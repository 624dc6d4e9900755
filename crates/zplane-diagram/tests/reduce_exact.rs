//! Symbolic evaluation of reduced diagrams: the textbook's closed forms in
//! `z`, the parameters and `e^{-aT}` (the `exact` fields of the golden
//! records 002.4.3.1–002.4.3.5), compared exactly.

use zplane_diagram::{Diagram, SymbolicValues};
use zplane_poly::Poly;
use zplane_sym::RatFn;

fn example(name: &str) -> Diagram {
    let path = format!("{}/../../examples/diagrams/{name}.zpd", env!("CARGO_MANIFEST_DIR"));
    Diagram::parse(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn sym(s: &str) -> RatFn {
    RatFn::symbol(s)
}

fn one() -> RatFn {
    RatFn::one_value()
}

/// `z - c`.
fn lin(c: &RatFn) -> Poly<RatFn> {
    Poly::from_descending([one(), -c])
}

fn z() -> Poly<RatFn> {
    Poly::x()
}

fn values(blocks: &[(&str, &str)], params: &[&str]) -> SymbolicValues {
    let mut v = SymbolicValues::default();
    for (name, expr) in blocks {
        v.block(name, expr, params).unwrap();
    }
    v
}

#[test]
fn example_4_3_1_closed_form() {
    // Golden 002.4.3.1: z^2 (1 - e^{-aT}) / ((z - 1)(z - e^{-aT})^2).
    let v = values(&[("G1", "1/(s + a)"), ("G2", "a/(s (s + a))")], &["a"]);
    let (num, den) = example("4.3.1").reduce().unwrap().pulse_tf().unwrap().to_tf_sym(&v).unwrap();
    let e = RatFn::exp(-(sym("a") * sym("T")));
    assert_eq!(num, &(&z() * &z()) * &Poly::constant(&one() - &e));
    assert_eq!(den, &(&lin(&one()) * &lin(&e)) * &lin(&e));
}

#[test]
fn example_4_3_2_closed_form() {
    // Golden 002.4.3.2 (the seed's formula is garbled):
    // z [(1 - e - aT e) z + e^2 - e + aT e] / ((z - 1)(z - e)^2), e = e^{-aT}.
    let v = values(&[("G1", "a/(s + a)"), ("G2", "a/(s (s + a))")], &["a"]);
    let (num, den) = example("4.3.2").reduce().unwrap().pulse_tf().unwrap().to_tf_sym(&v).unwrap();
    let e = RatFn::exp(-(sym("a") * sym("T")));
    let at = sym("a") * sym("T");
    let c1 = &(&one() - &e) - &(&at * &e);
    let c0 = &(&(&e * &e) - &e) + &(&at * &e);
    assert_eq!(num, Poly::from_descending([c1, c0, RatFn::zero_value()]));
    assert_eq!(den, &(&lin(&one()) * &lin(&e)) * &lin(&e));
}

#[test]
fn example_4_3_3_closed_form_without_the_seeds_spurious_factor() {
    // Golden 002.4.3.3: (1 - e) z (z - 1) / ((z - 1)^2 (z - e) + z^2 (1 - e));
    // the seed's numerator has an extra factor (z - e).
    let v = values(&[("G", "a/(s (s + a))"), ("H", "1/s")], &["a"]);
    let (num, den) = example("4.3.3").reduce().unwrap().pulse_tf().unwrap().to_tf_sym(&v).unwrap();
    let e = RatFn::exp(-(sym("a") * sym("T")));
    let k = Poly::constant(&one() - &e);
    assert_eq!(num, &(&k * &z()) * &lin(&one()));
    let want_den = &(&(&lin(&one()) * &lin(&one())) * &lin(&e)) + &(&(&z() * &z()) * &k);
    assert_eq!(den, want_den);
}

#[test]
fn example_4_3_4_closed_form() {
    // Golden 002.4.3.4: z(z - 1)/(2z^2 - (1 + e^{-T}) z + e^{-T}), made monic.
    let v = values(&[("G", "1/(s + 1)"), ("H", "1/s")], &[]);
    let (num, den) = example("4.3.4").reduce().unwrap().pulse_tf().unwrap().to_tf_sym(&v).unwrap();
    let e = RatFn::exp(-sym("T"));
    let half = RatFn::from(zplane_poly::Q::new(1.into(), 2.into()));
    assert_eq!(num, Poly::from_descending([half.clone(), -&half, RatFn::zero_value()]));
    let b = -(&half * &(&one() + &e));
    assert_eq!(den, Poly::from_descending([one(), b, &half * &e]));
}

#[test]
fn example_4_3_5_closed_form() {
    // Golden 002.4.3.5: closed loop KT/(z - (1 - KT)).
    let v = values(&[("G", "K/s")], &["K"]);
    let (num, den) = example("4.3.5").reduce().unwrap().pulse_tf().unwrap().to_tf_sym(&v).unwrap();
    let kt = sym("K") * sym("T");
    assert_eq!(num, Poly::constant(kt.clone()));
    assert_eq!(den, lin(&(&one() - &kt)));
}

#[test]
fn missing_symbolic_values_are_named() {
    let v = values(&[("G1", "1/(s + a)")], &["a"]);
    let e = example("4.3.1").reduce().unwrap().pulse_tf().unwrap().to_tf_sym(&v).unwrap_err();
    assert_eq!(
        e.to_string(),
        "no transfer function is given for block G2; evaluating the result needs one"
    );
}
