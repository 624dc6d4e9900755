//! The presentation tree's plain text is the expression language: random
//! trees over exact rationals and `z` (sums, nested sums, products,
//! fractions, powers, negations), and polynomials and ratios over `Q`,
//! render to text that parses back to the same value. The reference value
//! is computed independently of the printer, by exact rational-function
//! arithmetic on the tree (`eval` below). MathML output is checked to be
//! well formed.

use proptest::prelude::*;
use zplane_poly::expr::{Expr, NumFormat};
use zplane_poly::parse::parse_ratio_q;
use zplane_poly::testing::{arb_poly_q, arb_q_wide};
use zplane_poly::{Poly, Q, Var};

/// A rational function `num/den` in `z`, by hand.
#[derive(Clone, Debug)]
struct R(Poly<Q>, Poly<Q>);

fn eq(a: &R, b: &R) -> bool {
    &a.0 * &b.1 == &b.0 * &a.1
}

/// The exact value of a tree, or `None` for a division by zero.
fn eval(e: &Expr) -> Option<R> {
    let one = || Poly::constant(Q::from_integer(1.into()));
    Some(match e {
        Expr::Number(zplane_poly::expr::Number::Exact(q)) => R(Poly::constant(q.clone()), one()),
        Expr::Symbol(s) if s == "z" => {
            R(Poly::from_descending([Q::from_integer(1.into()), Q::from_integer(0.into())]), one())
        }
        Expr::Neg(x) => {
            let R(n, d) = eval(x)?;
            R(-n, d)
        }
        Expr::Sum(ts) => {
            let mut acc = R(Poly::zero(), one());
            for t in ts {
                let R(n, d) = eval(t)?;
                acc = R(&(&acc.0 * &d) + &(&n * &acc.1), &acc.1 * &d);
            }
            acc
        }
        Expr::Product(fs) => {
            let mut acc = R(one(), one());
            for f in fs {
                let R(n, d) = eval(f)?;
                acc = R(&acc.0 * &n, &acc.1 * &d);
            }
            acc
        }
        Expr::Frac(a, b) => {
            let R(n1, d1) = eval(a)?;
            let R(n2, d2) = eval(b)?;
            if n2.is_zero() {
                return None;
            }
            R(&n1 * &d2, &d1 * &n2)
        }
        Expr::Pow(b, k) => {
            let R(n, d) = eval(b)?;
            let (n, d) = if *k < 0 {
                if n.is_zero() {
                    return None;
                }
                (d, n)
            } else {
                (n, d)
            };
            let mut acc = R(one(), one());
            for _ in 0..k.unsigned_abs() {
                acc = R(&acc.0 * &n, &acc.1 * &d);
            }
            acc
        }
        _ => return None,
    })
}

fn arb_tree() -> impl Strategy<Value = Expr> {
    let leaf = prop_oneof![arb_q_wide().prop_map(Expr::exact), Just(Expr::symbol("z")),];
    leaf.prop_recursive(4, 24, 4, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 2..4).prop_map(Expr::Sum),
            prop::collection::vec(inner.clone(), 2..4).prop_map(Expr::Product),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Expr::Frac(Box::new(a), Box::new(b))),
            (inner.clone(), -2i64..=3)
                .prop_filter("k = 0 or 1 is not a power", |(_, k)| *k != 0 && *k != 1)
                .prop_map(|(b, k)| Expr::Pow(Box::new(b), k)),
            inner.prop_map(|x| Expr::Neg(Box::new(x))),
        ]
    })
}

/// Whether the tags of a MathML fragment nest properly.
fn well_formed(m: &str) -> bool {
    let mut stack: Vec<&str> = Vec::new();
    let mut rest = m;
    while let Some(i) = rest.find('<') {
        let Some(j) = rest[i..].find('>') else { return false };
        let tag = &rest[i + 1..i + j];
        if let Some(name) = tag.strip_prefix('/') {
            if stack.pop() != Some(name) {
                return false;
            }
        } else {
            stack.push(tag.split(' ').next().unwrap_or(tag));
        }
        rest = &rest[i + j + 1..];
    }
    stack.is_empty()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn tree_text_parses_back_to_its_value(e in arb_tree()) {
        let Some(v) = eval(&e) else { return Ok(()) };
        prop_assume!(!v.1.is_zero());
        for text in [e.text(&NumFormat::default()), e.text_spaced(&NumFormat::default())] {
            let (back, _) = parse_ratio_q(&text).map_err(|err| {
                TestCaseError::fail(format!("{text:?} does not parse: {err}"))
            })?;
            prop_assert!(eq(&R(back.num.clone(), back.den.clone()), &v), "{} reads back as {:?}, not {:?}", text, back, v);
        }
        prop_assert!(well_formed(&e.mathml(&NumFormat::default())));
    }

    #[test]
    fn polynomials_and_ratios_over_q_parse_back(
        n in arb_poly_q(6), d in arb_poly_q(5), k in arb_q_wide(), inv in any::<bool>()
    ) {
        prop_assume!(!d.is_zero());
        // A polynomial in z or z^-1 reads back as the same polynomial.
        let p = if inv { n.clone().with_var(Var::ZInv) } else { n.clone() };
        let text = p.to_string();
        let back: Poly<Q> = text.parse().map_err(|err| TestCaseError::fail(format!("{text:?}: {err}")))?;
        if !p.is_zero() && p.degree() != Some(0) {
            prop_assert_eq!(&back, &p, "{}", text);
        } else {
            prop_assert_eq!(back.coeffs(), p.coeffs(), "{}", text);
        }
        // k n/d as a gain times a fraction.
        let e = Expr::product(vec![Expr::exact(k.clone()), Expr::frac(n.to_expr(), d.to_expr())]);
        let text = e.text(&NumFormat::default());
        let (back, _) = parse_ratio_q(&text).map_err(|err| TestCaseError::fail(format!("{text:?}: {err}")))?;
        let want = R(&n * &Poly::constant(k), d);
        prop_assert!(eq(&R(back.num, back.den), &want), "{}", text);
    }
}

/// Hostile trees: a Concat name (digits, underscore, unicode) inside a power
/// and a fraction renders to MathML whose tags balance (checked here by a
/// tag stack, a closed-form property: every `<t>` has its `</t>`), and its
/// LaTeX braces balance.
#[test]
fn concat_inside_power_and_fraction_is_well_formed() {
    use zplane_poly::expr::{Expr, NumFormat};
    let f = NumFormat::default();
    let name =
        Expr::concat(vec![Expr::symbol("G_1"), Expr::symbol("H2"), Expr::symbol("ω")], false);
    let dotted = Expr::concat(vec![Expr::int(2), Expr::symbol("K_p")], true);
    let e = Expr::frac(Expr::pow(name, 3), Expr::pow(dotted, -2));
    let m = e.mathml(&f);
    let mut stack: Vec<String> = Vec::new();
    for tag in m.split('<').skip(1).map(|t| t.split('>').next().unwrap()) {
        if let Some(close) = tag.strip_prefix('/') {
            assert_eq!(stack.pop().as_deref(), Some(close), "mathml: {m}");
        } else if !tag.ends_with('/') {
            stack.push(tag.split_whitespace().next().unwrap().to_string());
        }
    }
    assert!(stack.is_empty(), "mathml: {m}");
    let l = e.latex(&f);
    assert_eq!(l.matches('{').count(), l.matches('}').count(), "latex: {l}");
    println!("{m}\n{l}\n{}", e.text(&f));
}

/// The base of a power or a superscript that is a fraction is grouped in
/// every notation, a rational spelled as a fraction included; without the
/// group `\frac{1}{3}^{k}` would raise the denominator alone.
#[test]
fn a_fraction_as_a_base_is_grouped_in_every_notation() {
    let f = NumFormat::default();
    let third = Expr::exact(Q::new(1.into(), 3.into()));
    let k = || Expr::symbol("k");
    let pk = Expr::script(third.clone(), None, Some(k()));
    assert_eq!(pk.text(&f), "(1/3)^k");
    assert_eq!(pk.latex(&f), "\\left(\\frac{1}{3}\\right)^{k}");
    assert_eq!(Expr::pow(third.clone().negate(), 2).latex(&f), "\\left(-\\frac{1}{3}\\right)^{2}");
    let a3 = Expr::frac(Expr::symbol("a"), Expr::int(3));
    let e = Expr::script(a3, None, Some(k()));
    assert_eq!(e.text(&f), "(a/3)^k");
    assert_eq!(e.latex(&f), "\\left(\\frac{a}{3}\\right)^{k}");
    assert!(e.mathml(&f).starts_with("<msup><mrow><mo>(</mo><mfrac>"));
    // A decimal stays bare: 0.5^k.
    assert_eq!(Expr::script(Expr::real(0.5), None, Some(k())).latex(&f), "0.5^{k}");
}

/// A number after another factor of a product, alone or as the base of a
/// power, is grouped and written against it, so that two numbers never
/// stand side by side (`6 0.5^k` would read as one number).
#[test]
fn a_number_after_another_factor_is_grouped() {
    let f = NumFormat::default();
    let k = || Expr::symbol("k");
    let half_k = || Expr::script(Expr::real(0.5), None, Some(k()));
    let e = Expr::product(vec![Expr::int(6), half_k()]);
    assert_eq!(e.text(&f), "6(0.5)^k");
    assert_eq!(e.latex(&f), "6(0.5)^{k}");
    assert!(e.mathml(&f).contains("<mn>6</mn><mo>\u{2062}</mo><msup><mrow><mo>(</mo><mn>0.5</mn>"));
    let e = Expr::product(vec![Expr::real(0.5), k(), Expr::pow(Expr::int(2), 3)]);
    assert_eq!(e.text(&f), "0.5k(2)^3");
    assert_eq!(Expr::product(vec![Expr::symbol("z"), Expr::int(3)]).text(&f), "z(3)");
    // The first factor stays as it is, and so do powers of names.
    assert_eq!(Expr::product(vec![Expr::int(6), Expr::pow(k(), 2)]).text(&f), "6k^2");
    // A negative number is grouped as any signed factor: 6 (-0.5)^k.
    let e = Expr::product(vec![Expr::int(6), Expr::script(Expr::real(-0.5), None, Some(k()))]);
    assert_eq!(e.text(&f), "6 (-0.5)^k");
}

/// Greek letters written as themselves print as LaTeX's commands, as
/// their names do (`δ` as `delta`), and the inverse cosine is `\arccos`.
#[test]
fn greek_letters_and_arccos_in_latex() {
    let f = NumFormat::default();
    let d = Expr::apply("δ", vec![Expr::sum(vec![Expr::symbol("k"), Expr::int(-1)])]);
    assert_eq!(d.text(&f), "δ(k - 1)");
    assert_eq!(d.latex(&f), "\\delta(k - 1)");
    assert_eq!(Expr::symbol("ω_m").latex(&f), "\\omega_{m}");
    assert_eq!(Expr::symbol("π").latex(&f), Expr::symbol("pi").latex(&f));
    assert_eq!(Expr::symbol("π").mathml(&f), "<mi>π</mi>");
    let e = Expr::call("acos", Expr::frac(Expr::int(1), Expr::symbol("a")));
    assert_eq!(e.text(&f), "acos(1/a)");
    assert_eq!(e.latex(&f), "\\arccos\\left(\\frac{1}{a}\\right)");
}
