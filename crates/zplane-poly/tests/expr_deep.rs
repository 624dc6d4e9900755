//! Hostile trees: chains of every node kind that nests, built 10,000
//! levels deep through the public variants and through the builders, must
//! not abort the process. The renderers refuse them with a `DepthError`
//! (or print the marker), and `Clone`, `PartialEq`, `Debug`,
//! `map_symbols`, `negate`, `split_neg` and `Drop` get through them.
//! Every check runs in a thread with a 2 MiB stack (Rust's default for
//! spawned threads), so that a recursion that the stack does not hold
//! fails the same way on every machine. Before the renderers were guarded,
//! 10,000 levels overflowed that stack in each of them (at 1,700 to 3,600
//! levels in the test profile, 460 to 800 unoptimised), and in `Clone`
//! (4,800 to 8,700) and `Debug` (3,700 to 11,700).

use zplane_poly::expr::{Accent, DepthError, Expr, Fence, MAX_DEPTH, NumFormat, Rel};

const STACK: usize = 2 << 20;
const DEEP: usize = 10_000;

/// Runs `f` in a thread with a 2 MiB stack.
fn on_small_stack(f: impl FnOnce() + Send + 'static) {
    std::thread::Builder::new()
        .stack_size(STACK)
        .spawn(f)
        .expect("a thread starts")
        .join()
        .expect("the check passes without overflowing the stack");
}

fn x() -> Expr {
    Expr::symbol("x")
}

/// One level of each nesting kind over `e`, and how many levels of the
/// tree it adds (two for the builders that wrap twice).
type Wrap = fn(Expr) -> Expr;

fn kinds() -> Vec<(&'static str, Wrap, usize)> {
    vec![
        ("frac_num", |e| Expr::Frac(Box::new(e), Box::new(x())), 1),
        ("frac_den", |e| Expr::Frac(Box::new(x()), Box::new(e)), 1),
        ("pow", |e| Expr::Pow(Box::new(e), 2), 1),
        ("product_first", |e| Expr::Product(vec![e, x()]), 1),
        ("product_last", |e| Expr::Product(vec![x(), e]), 1),
        ("sum", |e| Expr::Sum(vec![x(), e]), 1),
        ("sum_first", |e| Expr::Sum(vec![e, x()]), 1),
        ("free_sum", |e| Expr::FreeSum(vec![x(), e]), 1),
        ("neg", |e| Expr::Neg(Box::new(e)), 1),
        ("call", |e| Expr::Call("exp".into(), Box::new(e)), 1),
        ("apply_arg", |e| Expr::Apply(Box::new(x()), vec![x(), e]), 1),
        ("apply_name", |e| Expr::Apply(Box::new(e), vec![x()]), 1),
        (
            "script_base",
            |e| Expr::Script { base: Box::new(e), sub: Some(Box::new(x())), sup: None },
            1,
        ),
        (
            "script_sub",
            |e| Expr::Script { base: Box::new(x()), sub: Some(Box::new(e)), sup: None },
            1,
        ),
        (
            "script_sup",
            |e| Expr::Script { base: Box::new(x()), sub: None, sup: Some(Box::new(e)) },
            1,
        ),
        ("dot", |e| Expr::Dot(vec![x(), e]), 1),
        ("fenced", |e| Expr::Fenced(Fence::Bars, Box::new(e)), 1),
        ("list", |e| Expr::List(vec![x(), e]), 1),
        ("accent", |e| Expr::Accent(Accent::Dot, Box::new(e)), 1),
        ("unit", |e| Expr::Unit(Box::new(e), "s".into()), 1),
        ("labelled", |e| Expr::Labelled("a:".into(), Box::new(e)), 1),
        ("relation_first", |e| Expr::Relation(Box::new(e), vec![(Rel::Eq, x())]), 1),
        ("relation_rhs", |e| Expr::Relation(Box::new(x()), vec![(Rel::Eq, x()), (Rel::Le, e)]), 1),
        ("concat", |e| Expr::Concat { parts: vec![x(), e], dotted: false }, 1),
        // Through the builders, as a library caller writes a loop.
        ("b_frac", |e| Expr::frac(e, x()), 1),
        ("b_continued_fraction", |e| Expr::frac(Expr::int(1), Expr::sum(vec![Expr::int(1), e])), 2),
        ("b_pow", |e| Expr::pow(e, -1), 1),
        ("b_sum", |e| Expr::sum(vec![x(), e]), 1),
        ("b_negated_factor", |e| Expr::product(vec![x(), e.negate()]), 2),
        ("b_call", |e| Expr::call("sqrt", e), 1),
        ("b_apply", |e| Expr::apply("G", vec![e]), 1),
        ("b_fenced", |e| Expr::fenced(Fence::Bracket, e), 1),
        ("b_relation", |e| Expr::equation(x(), e), 1),
    ]
}

/// `steps` levels of `wrap` over the leaf `leaf`.
fn chain(wrap: Wrap, steps: usize, leaf: Expr) -> Expr {
    let mut e = leaf;
    for _ in 0..steps {
        e = wrap(e);
    }
    e
}

const MARKER: &str = "⟨expression nested deeper than 256 levels⟩";

#[test]
fn ten_thousand_levels_of_every_kind_are_measured_and_refused() {
    on_small_stack(|| {
        let f = NumFormat::default();
        for (name, wrap, per) in kinds() {
            let e = chain(wrap, DEEP, x());
            // Closed form: each step puts `per` nodes above the chain, whose
            // leaf is one level; the siblings are leaves one level below.
            let depth = DEEP * per + 1;
            assert_eq!(e.depth(), depth, "{name}");
            let err = DepthError { depth, limit: MAX_DEPTH };
            assert_eq!(e.check_depth(), Err(err), "{name}");
            assert_eq!(e.try_text(&f), Err(err), "{name}");
            assert_eq!(e.try_latex(&f), Err(err), "{name}");
            assert_eq!(e.try_mathml(&f), Err(err), "{name}");
            assert_eq!(e.text(&f), MARKER, "{name}");
            assert_eq!(e.text_spaced(&f), MARKER, "{name}");
            assert_eq!(e.text_ratio(&f), MARKER, "{name}");
            assert_eq!(e.to_string(), MARKER, "{name}");
            assert_eq!(format!("{e:.3}"), MARKER, "{name}");
            assert_eq!(e.latex(&f), format!("\\text{{{MARKER}}}"), "{name}");
            assert_eq!(e.mathml(&f), format!("<mtext>{MARKER}</mtext>"), "{name}");
            assert_eq!(
                e.to_mathml_element(true, &f),
                format!("<math display=\"block\"><mtext>{MARKER}</mtext></math>"),
                "{name}"
            );
        }
    });
}

#[test]
fn ten_thousand_levels_of_every_kind_clone_compare_debug_rename_and_drop() {
    on_small_stack(|| {
        for (name, wrap, _) in kinds() {
            let e = chain(wrap, DEEP, x());
            let copy = e.clone();
            assert!(copy == e, "{name}: a copy equals the original");
            // The same chain over another leaf differs only at the bottom.
            let over_y = chain(wrap, DEEP, Expr::symbol("y"));
            assert!(over_y != e, "{name}: the leaves differ");
            // And one level shorter differs in shape.
            assert!(chain(wrap, DEEP - 1, x()) != e, "{name}: the depths differ");
            // Renaming every `x` (the siblings too) gives the chain built
            // over `y` with `y` siblings: compare with that, built directly.
            let renamed = copy.map_symbols(&mut |s| (s == "x").then(|| Expr::symbol("y")));
            let all_y = chain(wrap, DEEP, Expr::symbol("y"))
                .map_symbols(&mut |s| (s == "x").then(|| Expr::symbol("y")));
            assert!(renamed == all_y, "{name}: renamed");
            assert!(renamed != e, "{name}: the rename changed something");
            // Debug writes the first MAX_DEPTH levels and marks the cut.
            let d = format!("{e:?}");
            assert!(d.contains("⟨deeper than 256 levels⟩"), "{name}");
            assert!(d.len() < 40 * MAX_DEPTH * 16, "{name}: the cut bounds the output");
            // `{:#?}` indents each level, so its text grows with the square
            // of the depth written: one kind is enough to see the cut.
            if name == "frac_num" {
                assert!(format!("{e:#?}").contains("⟨deeper than 256 levels⟩"));
            }
            // -(-e) is e, except that a negation chain loses two of its
            // negations (-(-x) is x).
            let back = e.clone().negate().negate();
            let want = if name == "neg" { chain(wrap, DEEP - 2, x()) } else { e.clone() };
            assert!(back == want, "{name}: negated twice");
            assert!(Expr::Neg(Box::new(e.clone())).split_neg() == Some(e.clone()), "{name}");
            // `e`, `over_y`, `renamed`, … drop here, on the small stack.
        }
    });
}

#[test]
fn split_neg_and_negate_walk_a_deep_spine() {
    on_small_stack(|| {
        // ((-2/x)/x)/…: the sign sits 10,000 numerators down.
        let frac = |e: Expr| Expr::Frac(Box::new(e), Box::new(x()));
        let e = chain(frac, DEEP, Expr::int(-2));
        assert!(e.split_neg() == Some(chain(frac, DEEP, Expr::int(2))));
        assert!(e.clone().negate() == chain(frac, DEEP, Expr::int(2)));
        // The products' first factors: a leading -1 goes when split.
        let first = |e: Expr| Expr::Product(vec![e, x()]);
        let p = chain(first, DEEP, Expr::Product(vec![Expr::int(-1), Expr::symbol("y")]));
        assert!(p.split_neg() == Some(chain(first, DEEP, Expr::symbol("y"))));
        // Negating a fraction negates the bottom numerator: x becomes -x.
        let q = chain(frac, DEEP, x()).negate();
        assert!(q == chain(frac, DEEP, Expr::Neg(Box::new(x()))));
    });
}

#[test]
fn at_the_limit_every_kind_renders_on_a_2_mib_stack() {
    on_small_stack(|| {
        let f = NumFormat::default();
        for (name, wrap, per) in kinds() {
            // The deepest tree under the limit that this kind builds.
            let steps = (MAX_DEPTH - 1) / per;
            let e = chain(wrap, steps, x());
            assert!(e.depth() <= MAX_DEPTH, "{name}");
            for s in [e.try_text(&f), e.try_latex(&f), e.try_mathml(&f)] {
                assert!(s.is_ok_and(|s| !s.contains('⟨')), "{name}");
            }
            assert!(!e.text_spaced(&f).contains('⟨') && !e.text_ratio(&f).contains('⟨'), "{name}");
            assert!(!format!("{e:?}").contains('⟨'), "{name}: Debug writes it whole");
            // One level more is refused.
            let deeper = Expr::Neg(Box::new(chain(wrap, steps, x())));
            if deeper.depth() > MAX_DEPTH {
                assert_eq!(deeper.try_text(&f).unwrap_err().depth, MAX_DEPTH + 1, "{name}");
            }
        }
    });
}

#[test]
fn at_the_limit_the_text_is_the_closed_form() {
    on_small_stack(|| {
        let f = NumFormat::default();
        let n = MAX_DEPTH - 1;
        // n negations over x: an operand that binds at least as a product
        // is not grouped, and a negation binds tighter, so the text is n
        // minus signs before x.
        let neg = chain(|e| Expr::Neg(Box::new(e)), n, x());
        assert_eq!(neg.depth(), MAX_DEPTH);
        assert_eq!(neg.text(&f), format!("{}x", "-".repeat(n)));
        // n squarings: a power as a base is grouped, ((x^2)^2)^2.
        let pow = chain(|e| Expr::Pow(Box::new(e), 2), n, x());
        assert_eq!(pow.text(&f), format!("{}x^2{}", "(".repeat(n - 1), ")^2".repeat(n - 1)));
        assert_eq!(pow.latex(&f), format!("{}x^{{2}}{}", "(".repeat(n - 1), ")^{2}".repeat(n - 1)));
        // n brackets: [[…[x]…]].
        let br = chain(|e| Expr::Fenced(Fence::Bracket, Box::new(e)), n, x());
        assert_eq!(br.text(&f), format!("{}x{}", "[".repeat(n), "]".repeat(n)));
        assert_eq!(
            br.mathml(&f),
            format!("{}<mi>x</mi>{}", "<mrow><mo>[</mo>".repeat(n), "<mo>]</mo></mrow>".repeat(n))
        );
    });
}

/// A tree with every variant, and what `#[derive(Debug)]` wrote for it
/// before `Debug` was written by hand (captured from the derived
/// implementation, `{:?}` here and `{:#?}` in `data/expr_debug_pretty.txt`).
fn every_variant() -> Expr {
    use zplane_poly::expr::ComplexStyle;
    Expr::List(vec![
        Expr::Relation(
            Box::new(Expr::Call("exp".into(), Box::new(Expr::Neg(Box::new(x()))))),
            vec![(Rel::Approx, Expr::int(2)), (Rel::Le, Expr::real(0.5))],
        ),
        Expr::Sum(vec![
            x(),
            Expr::FreeSum(vec![
                x(),
                Expr::Product(vec![
                    x(),
                    Expr::Frac(Box::new(x()), Box::new(Expr::Pow(Box::new(x()), -2))),
                ]),
            ]),
        ]),
        Expr::Apply(
            Box::new(x()),
            vec![x(), Expr::Script { base: Box::new(x()), sub: None, sup: Some(Box::new(x())) }],
        ),
        Expr::Dot(vec![
            Expr::Fenced(Fence::Bars, Box::new(x())),
            Expr::Accent(Accent::Hat, Box::new(x())),
        ]),
        Expr::Unit(Box::new(x()), "s".into()),
        Expr::Text("w".into()),
        Expr::Labelled("l".into(), Box::new(x())),
        Expr::Complex(1.0, -2.5, ComplexStyle::Spaced),
        Expr::Concat { parts: vec![x(), x()], dotted: true },
        Expr::Verbatim { text: "t".into(), latex: "\\l".into(), atomic: false },
        Expr::Script { base: Box::new(x()), sub: Some(Box::new(x())), sup: None },
    ])
}

const DERIVED_DEBUG: &str = r#"List([Relation(Call("exp", Neg(Symbol("x"))), [(Approx, Number(Exact(Ratio { numer: 2, denom: 1 }))), (Le, Number(Real(0.5)))]), Sum([Symbol("x"), FreeSum([Symbol("x"), Product([Symbol("x"), Frac(Symbol("x"), Pow(Symbol("x"), -2))])])]), Apply(Symbol("x"), [Symbol("x"), Script { base: Symbol("x"), sub: None, sup: Some(Symbol("x")) }]), Dot([Fenced(Bars, Symbol("x")), Accent(Hat, Symbol("x"))]), Unit(Symbol("x"), "s"), Text("w"), Labelled("l", Symbol("x")), Complex(1.0, -2.5, Spaced), Concat { parts: [Symbol("x"), Symbol("x")], dotted: true }, Verbatim { text: "t", latex: "\\l", atomic: false }, Script { base: Symbol("x"), sub: Some(Symbol("x")), sup: None }])"#;

#[test]
fn debug_writes_what_derive_wrote() {
    let e = every_variant();
    assert_eq!(format!("{e:?}"), DERIVED_DEBUG);
    let pretty = include_str!("data/expr_debug_pretty.txt");
    assert_eq!(format!("{e:#?}\n"), pretty);
    // The copy is the same tree, variant for variant.
    assert_eq!(format!("{:?}", e.clone()), DERIVED_DEBUG);
    assert!(e.clone() == e);
}

#[test]
fn equality_is_structural() {
    let s = |sub: bool, sup: bool| Expr::Script {
        base: Box::new(x()),
        sub: sub.then(|| Box::new(x())),
        sup: sup.then(|| Box::new(x())),
    };
    // A subscript is not a superscript, though each has one child.
    assert!(s(true, false) != s(false, true));
    assert!(s(true, true) == s(true, true));
    // A different count of terms, relation, flag, exponent or name.
    assert!(Expr::Sum(vec![x()]) != Expr::Sum(vec![x(), x()]));
    assert!(Expr::Sum(vec![x(), x()]) != Expr::Sum(vec![x()]));
    assert!(Expr::Sum(vec![x()]) != Expr::FreeSum(vec![x()]));
    assert!(Expr::equation(x(), x()) != Expr::relation(x(), Rel::Approx, x()));
    let cat = |dotted| Expr::Concat { parts: vec![x(), x()], dotted };
    assert!(cat(true) != cat(false));
    assert!(Expr::pow(x(), 2) != Expr::pow(x(), 3));
    assert!(Expr::call("exp", x()) != Expr::call("sqrt", x()));
    assert!(Expr::apply("G", vec![x()]) != Expr::apply("G", vec![x(), x()]));
    // Floats compare as f64 does: 0.0 equals -0.0, NaN equals nothing.
    assert!(Expr::real(0.0) == Expr::real(-0.0));
    assert!(Expr::real(f64::NAN) != Expr::real(f64::NAN));
    assert!(
        Expr::Complex(0.0, 1.0, zplane_poly::expr::ComplexStyle::Compact)
            != Expr::Complex(0.0, 1.0, zplane_poly::expr::ComplexStyle::Spaced)
    );
}
