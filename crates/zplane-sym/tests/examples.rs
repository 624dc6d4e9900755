//! Textbook and seed examples: sign regions, printed forms, errors.

use std::collections::HashMap;

use insta::assert_snapshot;
use num_bigint::BigInt;
use zplane_poly::{Coeff, Mobius, Poly, Q, Var};
use zplane_sym::region::{AlgNum, Bound, Condition, Rel, simplify_conditions, solve_region};
use zplane_sym::{AtomFn, RatFn, SymError, Symbol, parse_poly_sym, parse_ratfn};

fn k(s: &str) -> RatFn {
    parse_ratfn(s, &["K"]).unwrap()
}

fn q(n: i64, d: i64) -> Q {
    Q::new(BigInt::from(n), BigInt::from(d))
}

fn region_text(conds: &[(&str, Rel)]) -> String {
    let cs: Vec<Condition> = conds.iter().map(|(s, r)| Condition::new(k(s), *r)).collect();
    solve_region(&cs).unwrap().to_string()
}

// ------------------------------------------------------------ regions

/// Example 4.5.4, w-plane Routh conditions; golden `002.4.5.4.K_range`:
/// 0 < K < 171/395 (= 0.4329113924).
#[test]
fn example_4_5_4_region() {
    let conds = [
        Condition::new(k("6.32K"), Rel::Gt),
        Condition::new(k("2.736 - 6.32K"), Rel::Gt),
        Condition::new(k("1.264"), Rel::Gt),
    ];
    let r = solve_region(&conds).unwrap();
    assert_eq!(r.to_string(), "0 < K < 171/395");
    assert_eq!(r.intervals.len(), 1);
    assert_eq!(r.intervals[0].lo, Bound::Open(AlgNum::Rational(q(0, 1))));
    assert_eq!(r.intervals[0].hi, Bound::Open(AlgNum::Rational(q(171, 395))));
    let hi = r.intervals[0].hi.value().unwrap().to_f64();
    assert!((hi - 0.4329113924).abs() < 1e-9);
    // Golden: K = 0.1 is stable (the seed's lower bound 0.158 is wrong).
    assert!(r.contains(&q(1, 10)));
}

/// The seed's version of Example 4.5.4 has the constant term 6.32K - 1 (wrong,
/// see golden `002.4.5.4.w_poly`); on those conditions the exact range is
/// 1/6.32 < K < 2.736/6.32 = 25/158 < K < 171/395 (the seed prints 0.158 and
/// 0.4349, the latter a typo for 0.4329).
#[test]
fn example_4_5_4_region_on_the_seeds_conditions() {
    assert_eq!(
        region_text(&[("6.32K - 1", Rel::Gt), ("2.736 - 6.32K", Rel::Gt), ("1.264", Rel::Gt)]),
        "25/158 < K < 171/395"
    );
}

/// Example 4.5.5: z^2 + (K - 1.4)z + 0.4, Jury P(1) = K > 0, P(-1) = 2.8 - K > 0;
/// golden `002.4.5.5.jury`: 0 < K < 2.8.
#[test]
fn example_4_5_5_region_from_the_polynomial() {
    let p = parse_poly_sym("z^2 + (K - 1.4)z + 0.4", &["K"]).unwrap();
    let one = RatFn::one_value();
    let (p1, pm1) = (p.eval(&one), p.eval(&-one.clone()));
    assert_eq!(p1.to_string(), "K");
    assert_eq!(pm1.to_string(), "2.8 - K");
    let r = solve_region(&[Condition::new(p1, Rel::Gt), Condition::new(pm1, Rel::Gt)]).unwrap();
    // The end 14/5 is the finite decimal 2.8, spelled as in P(-1) above.
    assert_eq!(r.to_string(), "0 < K < 2.8");
}

/// The w-transform of Example 4.5.4 through the generic Möbius substitution
/// of zplane-poly over Q(K), z = (1 + w)/(1 - w); golden `002.4.5.4.w_poly`:
/// (2.736 - 6.32K) w^2 + 1.264 w + 6.32K.
#[test]
fn example_4_5_4_w_transform_over_ratfn() {
    let p = parse_poly_sym("z^2 + (6.32K - 1.368)z + 0.368", &["K"]).unwrap();
    let one = RatFn::one_value();
    let m = Mobius::new(one.clone(), one.clone(), -one.clone(), one);
    let w = p.mobius(&m).with_var(Var::W);
    assert_eq!(w.coeff(2), k("2.736 - 6.32K"));
    assert_eq!(w.coeff(1), k("1.264"));
    assert_eq!(w.coeff(0), k("6.32K"));
    assert_eq!(w.to_string(), "(2.736 - 6.32K)w^2 + 1.264w + 6.32K");
    // Routh on a quadratic: all coefficients positive.
    let conds: Vec<Condition> = (0..3).map(|i| Condition::new(w.coeff(i), Rel::Gt)).collect();
    assert_eq!(solve_region(&conds).unwrap().to_string(), "0 < K < 171/395");
}

#[test]
fn irrational_boundaries() {
    // K^2 - 2 > 0: K < -sqrt(2) or K > sqrt(2).
    let cs = [Condition::new(k("K^2 - 2"), Rel::Gt)];
    let r = solve_region(&cs).unwrap();
    assert_eq!(r.to_string(), "K < -sqrt(2) or K > sqrt(2)");
    let b = r.intervals[1].lo.value().unwrap();
    assert!((b.to_f64() - 2f64.sqrt()).abs() < 1e-15);
    assert!(r.contains(&q(142, 100)) && !r.contains(&q(141, 100)));
    // The golden ratio: K^2 - K - 1 < 0.
    // (1 ± sqrt(5))/2, written as the roots' exact forms are: 0.5 ± sqrt(5)/2.
    assert_eq!(region_text(&[("K^2 - K - 1", Rel::Lt)]), "0.5 - sqrt(5)/2 < K < 0.5 + sqrt(5)/2");
    // Degree 3: 2^(1/3) = 1.259921..., six significant digits 1.25992.
    let t = region_text(&[("K^3 - 2", Rel::Gt)]);
    assert!(t.starts_with("K > root of x^3 - 2 in ("), "{t}");
    assert!(t.ends_with("≈ 1.25992"), "{t}");
    // The defining polynomial of an irrational end is the gcd of the factors
    // vanishing there: here K^2 - 3, a factor of K^3 - 3K.
    assert_eq!(region_text(&[("K^3 - 3K", Rel::Gt), ("K^2 - 3", Rel::Ge)]), "K > sqrt(3)");
    // An end carries its minimal polynomial, whatever product it came from:
    // (K^2 - 3)(K^2 + 1) >= 0 with K > 0 is K >= sqrt(3) (by hand: K^2 + 1 > 0).
    let t = region_text(&[("(K^2 - 3)(K^2 + 1)", Rel::Ge), ("K", Rel::Gt)]);
    assert_eq!(t, "K >= sqrt(3)");
}

#[test]
fn region_edge_cases() {
    assert_eq!(region_text(&[("K", Rel::Gt), ("K", Rel::Lt)]), "no real K");
    assert_eq!(region_text(&[("K^2 + 1", Rel::Gt)]), "all real K");
    assert_eq!(region_text(&[("K", Rel::Ge), ("1 - K", Rel::Ge)]), "0 <= K <= 1");
    assert_eq!(region_text(&[("K^2", Rel::Le)]), "K = 0");
    assert_eq!(region_text(&[("K - 1", Rel::Ne)]), "K < 1 or K > 1");
    // A denominator's zero is never in the set, even for >=.
    assert_eq!(region_text(&[("K/(K - 1)", Rel::Ge)]), "K <= 0 or K > 1");
    // A double root does not change the sign.
    assert_eq!(region_text(&[("(K - 1)^2 (K + 2)", Rel::Gt)]), "-2 < K < 1 or K > 1");
    // Constant conditions decide everything at once.
    assert_eq!(region_text(&[("-1", Rel::Gt), ("K", Rel::Gt)]), "no real K");
    // A boundary point of one condition inside another's set.
    assert_eq!(region_text(&[("K", Rel::Ge), ("K + 1", Rel::Gt)]), "K >= 0");
}

#[test]
fn several_symbols_are_simplified_not_solved() {
    let f = parse_ratfn("K T - 1", &["K", "T"]).unwrap();
    let cs = [Condition::new(f.clone(), Rel::Gt)];
    assert!(matches!(solve_region(&cs), Err(SymError::NotUnivariate { .. })));
    // -(T^2 + 1)(K T - 1)^2 (K - T) / (3 a^2) >= 0  ⟺  (K T - 1)^2 (K - T) <= 0, a != 0
    let g = parse_ratfn("-(T^2 + 1)(K T - 1)^2 (K - T) / (3 a^2)", &["K", "T", "a"]).unwrap();
    let s = simplify_conditions(&[Condition::new(g, Rel::Ge)]);
    let text: Vec<String> = s.iter().map(ToString::to_string).collect();
    assert_eq!(text, ["K^3 T^2 - K^2 T^3 - 2K^2 T + 2K T^2 + K - T <= 0", "a != 0"]);
}

// ------------------------------------------------------------ printing

/// Seed 000, Problem A-1: theta/Ia = (K_T T^2 / (2 J_m)) z^-1 (1 + z^-1)/(1 - z^-1)^2;
/// golden `000.A1.KT_T2_over_2Jm`: the coefficient is 7/37500 at the motor's values.
#[test]
fn motor_a1_symbolic_gain_prints() {
    let names = ["K_T", "T", "J_m"];
    let gain =
        RatFn::symbol("K_T") * RatFn::symbol("T").pow(2) / (RatFn::from(2) * RatFn::symbol("J_m"));
    assert_eq!(gain, parse_ratfn("K_T T^2/(2 J_m)", &names).unwrap());
    assert_snapshot!(gain.to_string(), @"K_T T^2 / (2 J_m)");
    assert_snapshot!(gain.to_latex(), @r"\frac{K_{T} T^{2}}{2 J_{m}}");
    let zinv = |c: Vec<RatFn>| Poly::from_ascending(c).with_var(Var::ZInv);
    let (zero, one) = (RatFn::zero_value(), RatFn::one_value());
    let num = zinv(vec![zero, gain.clone(), gain.clone()]);
    let den = zinv(vec![one.clone(), RatFn::from(-2), one]);
    // Grouped before the power, as seed 000 (A-1) writes the gain: (KT T^2/(2Jm)) z^-1;
    // spelled as the gain prints alone (and as the command prints it), slash spaced.
    assert_snapshot!(num.to_string(), @"(K_T T^2 / (2 J_m))z^-1 + (K_T T^2 / (2 J_m))z^-2");
    assert_snapshot!(den.to_string(), @"1 - 2z^-1 + z^-2");
    assert_snapshot!(num.to_latex(), @r"\frac{K_{T} T^{2}}{2 J_{m}} z^{-1} + \frac{K_{T} T^{2}}{2 J_{m}} z^{-2}");
    // The motor's values (golden `000.params`): K_T = 0.14, T = 0.2 ms, J_m = 0.015e-3.
    let vals = HashMap::from([
        (Symbol::new("K_T"), q(14, 100)),
        (Symbol::new("T"), q(2, 10000)),
        (Symbol::new("J_m"), q(15, 1_000_000)),
    ]);
    assert_eq!(gain.eval_q(&vals).unwrap(), q(7, 37500));
}

/// Seed 000: e^{-R_p T / L_p} = 0.886096 (golden header and `exp(-26/215)`).
#[test]
fn motor_electrical_pole_atom() {
    let names = ["R_p", "T", "L_p"];
    let arg = parse_ratfn("-R_p T / L_p", &names).unwrap();
    let e = RatFn::exp(arg);
    assert_snapshot!(e.to_string(), @"exp(-R_p T / L_p)");
    assert_snapshot!(e.to_latex(), @r"e^{-\frac{R_{p} T}{L_{p}}}");
    let vals = HashMap::from([
        (Symbol::new("R_p"), q(26, 10)),
        (Symbol::new("T"), q(2, 10000)),
        (Symbol::new("L_p"), q(43, 10000)),
    ]);
    let fv: HashMap<Symbol, f64> =
        vals.iter().map(|(s, v)| (*s, zplane_poly::coeff::q_to_f64(v))).collect();
    let v = e.eval_f64(&fv).unwrap();
    assert!((v - 0.886096).abs() < 1e-6, "{v}");
    // Substituting the numbers keeps the value exact, as an atom.
    let mut exact = e.clone();
    for (s, x) in &vals {
        exact = exact.subst_q(*s, x).unwrap();
    }
    assert_eq!(exact.to_string(), "exp(-26/215)");
    assert!(matches!(exact.eval_q(&HashMap::new()), Err(SymError::NotRational { .. })));
    // d/dT exp(-R_p T/L_p) = -(R_p/L_p) exp(-R_p T/L_p).
    let d = e.derivative(Symbol::new("T"));
    assert_eq!(d, -(RatFn::symbol("R_p") / RatFn::symbol("L_p")) * e.clone());
}

#[test]
fn atom_derivatives_and_special_values() {
    let (a, t) = (RatFn::symbol("a"), RatFn::symbol("T"));
    let e = RatFn::exp(-(&a * &t));
    assert_snapshot!(e.derivative(Symbol::new("T")).to_string(), @"-a exp(-T a)");
    let s = RatFn::apply(AtomFn::Sin, &a * &t);
    assert_eq!(s.derivative(Symbol::new("T")), &a * &RatFn::apply(AtomFn::Cos, &a * &t));
    assert_eq!(e.subst_q(Symbol::new("T"), &q(0, 1)).unwrap(), RatFn::one_value());
}

#[test]
fn conventional_order_and_round_trip() {
    let names = ["K", "T", "a", "K_T", "J_m"];
    for (input, printed) in [
        ("6.32K - 1", "6.32K - 1"),
        ("1 + 2K + K^2", "K^2 + 2K + 1"),
        ("a^2 + T K + 3", "K T + a^2 + 3"),
        ("(K + 1)/3", "(K + 1)/3"),
        ("0.368/(K - 0.5)", "0.368 / (K - 0.5)"),
        ("-K/(2K + 1)", "-K / (2K + 1)"),
        ("K/3", "K/3"),
        ("2 J_m + K_T", "2 J_m + K_T"),
        // A positive term leads, as in the textbook's tables (Example 4.5.4,
        // seed 002: `2.736 - 6.32K`); the terms before it move to the end.
        ("2.736 - 6.32K", "2.736 - 6.32K"),
        ("-K^2 - K + a + 2", "a + 2 - K^2 - K"),
        ("-K - 1", "-K - 1"),
        ("(1 - K)/(K + 2)", "(1 - K) / (K + 2)"),
    ] {
        let f = parse_ratfn(input, &names).unwrap();
        assert_eq!(f.to_string(), printed, "{input}");
        assert_eq!(parse_ratfn(printed, &names).unwrap(), f, "{printed}");
    }
    // One representation whatever the creation order of the symbols.
    let x = parse_ratfn("zeta_b - zeta_a", &["zeta_b", "zeta_a"]).unwrap();
    assert_eq!(x.to_string(), "zeta_b - zeta_a");
}

#[test]
fn poly_in_z_over_q_of_k() {
    let p = parse_poly_sym("z^2 + (K - 1.4)z + 0.4", &["K"]).unwrap();
    assert_snapshot!(p.to_string(), @"z^2 + (K - 1.4)z + 0.4");
    assert_snapshot!(p.to_latex(), @"z^{2} + (K - 1.4) z + 0.4");
    assert_eq!(p.coeff(1).sign(), None);
    assert_eq!(p.coeff(0).sign(), Some(std::cmp::Ordering::Greater));
    // A polynomial in z^-1.
    let b = parse_poly_sym("1 - 2z^-1 + K z^-2", &["K"]).unwrap();
    assert_eq!(b.var(), Var::ZInv);
    assert_eq!(b.coeff(2), k("K"));
}

use zplane_poly::MaybeSigned;

#[test]
fn single_products_multiply_the_variable_without_parentheses() {
    // A parameter coefficient prints as the textbook writes it (a space
    // between names, as the command prints `K z^2`), a negative single
    // product is subtracted, sums keep parentheses, and a fraction is
    // grouped before the power it multiplies, so the slash plainly ends
    // there (`/` and products associate to the left either way).
    let names = ["K", "T", "a", "K_T"];
    let p = |text: &str| parse_poly_sym(text, &names).unwrap();
    assert_snapshot!(p("K z + 1").to_string(), @"K z + 1");
    assert_snapshot!(p("z^2 - 2.5K T^2 z - K").to_string(), @"z^2 - 2.5K T^2 z - K");
    assert_snapshot!(p("K_T z").to_string(), @"K_T z");
    // The fraction of parameters is spaced as 1/(K + 1) prints alone; a
    // constant denominator is not (K/3).
    assert_snapshot!(p("z/(K + 1) + K/3").to_string(), @"(1 / (K + 1))z + K/3");
    assert_snapshot!(p("1/(K + 1)").coeff(0).to_string(), @"1 / (K + 1)");
    assert_snapshot!(p("K z + 1").to_latex(), @"K z + 1");
    let e = RatFn::exp(RatFn::from(q(-1, 10)));
    let zp = Poly::from_descending([RatFn::one_value(), -e.clone()]);
    assert_snapshot!(zp.to_string(), @"z - exp(-0.1)");
    assert_snapshot!(zp.to_latex(), @"z - e^{-0.1}");
    let zp = Poly::from_descending([e.clone(), e.clone() * e]);
    assert_snapshot!(zp.to_string(), @"exp(-0.1) z + exp(-0.1)^2");
}

// ------------------------------------------------------------ errors

#[test]
fn bad_input_gives_errors() {
    // An undeclared name, with its position.
    let Err(SymError::Parse(e)) = parse_ratfn("K + b", &["K"]) else {
        panic!("expected a parse error")
    };
    assert_eq!((e.start, e.end), (4, 5));
    assert!(e.message.contains("unknown name 'b'"), "{}", e.message);
    // No parameters allowed at all.
    assert!(matches!(parse_poly_sym("z + K", &[]), Err(SymError::Parse(_))));
    // Division by an expression that is identically zero.
    let Err(SymError::Parse(e)) = parse_ratfn("1/(K - K)", &["K"]) else {
        panic!("expected a parse error")
    };
    assert!(e.message.contains("identically zero"));
    assert_eq!(RatFn::one_value().checked_div(&RatFn::zero_value()), Err(SymError::DivisionByZero));
    assert_eq!(
        k("K")
            .subst(Symbol::new("K"), &k("1"))
            .and_then(|f| f.checked_pow(-1))
            .map(|f| f.to_string())
            .unwrap(),
        "1"
    );
    assert_eq!(k("1/(K - 1)").subst(Symbol::new("K"), &k("1")), Err(SymError::DivisionByZero));
    // An atom evaluated before its arguments are known.
    let e = RatFn::exp(-RatFn::symbol("a") * RatFn::symbol("T"));
    let err = e.eval_f64(&HashMap::from([(Symbol::new("a"), 1.0)])).unwrap_err();
    assert_eq!(err.to_string(), "cannot evaluate exp(-T a): its argument needs a value for 'T'");
    // A domain variable where only parameters are allowed, with its position.
    assert_eq!(parse_ratfn("K z", &["K"]), Err(SymError::DomainVariable { at: 2 }));
    // Invalid parameter names.
    assert!(matches!(parse_ratfn("1", &["2x"]), Err(SymError::InvalidName { .. })));
    // A missing value.
    assert_eq!(k("K").eval_q(&HashMap::new()), Err(SymError::MissingValue { name: "K".into() }));
    // A pole at the point.
    let at1 = HashMap::from([(Symbol::new("K"), q(1, 1))]);
    assert!(matches!(k("1/(K - 1)").eval_q(&at1), Err(SymError::PoleAtPoint { .. })));
    const { assert!(<RatFn as Coeff>::EXACT) };
}
