//! Symbolic conversions of the textbook's examples and the motor seed, with
//! exponential atoms, checked against the closed forms of the golden records
//! and, evaluated at the golden inputs, against the numeric conversion.

use std::collections::HashMap;

use zplane_poly::{Poly, Q};
use zplane_sym::{RatFn, Symbol, parse_ratio_sym};
use zplane_tf::c2d::{C2dMethod, C2dOptions, c2d_exact, c2d_parts, c2d_sym};
use zplane_tf::{S, Tf};

fn opts(method: C2dMethod) -> C2dOptions {
    C2dOptions { method, ..Default::default() }
}

/// G(s) from text with declared parameters, converted symbolically with the symbol T.
fn sym(text: &str, params: &[&str], method: C2dMethod) -> (Poly<RatFn>, Poly<RatFn>) {
    let r = parse_ratio_sym(text, params).unwrap();
    c2d_sym(&r.num, &r.den, &RatFn::symbol("T"), &opts(method)).unwrap()
}

fn r(x: i64) -> RatFn {
    RatFn::from(x)
}

fn zlin(q: &RatFn) -> Poly<RatFn> {
    Poly::linear_root(q.clone())
}

/// Evaluates a symbolic polynomial's coefficients at values of the symbols.
fn eval(p: &Poly<RatFn>, values: &[(&str, f64)]) -> Poly<f64> {
    let v: HashMap<Symbol, f64> = values.iter().map(|(n, x)| (Symbol::new(n), *x)).collect();
    p.map(|c| c.eval_f64(&v).unwrap())
}

fn assert_close(a: &Poly<f64>, b: &Poly<f64>, tol: f64, what: &str) {
    let n = a.degree().unwrap_or(0).max(b.degree().unwrap_or(0));
    let scale = a.max_magnitude().max(b.max_magnitude());
    for k in 0..=n {
        assert!((a.coeff(k) - b.coeff(k)).abs() <= tol * scale, "{what}: {a:?} vs {b:?}");
    }
}

/// The monic form of a ratio of symbolic polynomials, for comparing closed forms.
fn monic(n: Poly<RatFn>, d: Poly<RatFn>) -> (Poly<RatFn>, Poly<RatFn>) {
    let lc = d.leading_coeff();
    (n.scale(&(RatFn::one_value() / lc)), d.monic())
}

#[test]
fn ex_4_3_1_symbolic_and_numeric() {
    // Golden 002.4.3.1: G1(z) G2(z) = z^2 (1 - e^{-aT})/((z-1)(z-e^{-aT})^2).
    let (n1, d1) = sym("1/(s + a)", &["a"], C2dMethod::Impulse);
    let (n2, d2) = sym("a/(s(s + a))", &["a"], C2dMethod::Impulse);
    let e = RatFn::exp(-(RatFn::symbol("a") * RatFn::symbol("T")));
    assert_eq!((n1.clone(), d1.clone()), (Poly::x(), zlin(&e)), "G1(z) = z/(z - e^(-aT))");
    let want_n2 = Poly::monomial(r(1) - e.clone(), 1);
    assert_eq!(
        (n2.clone(), d2.clone()),
        (want_n2, &zlin(&r(1)) * &zlin(&e)),
        "G2(z) = z(1 - e^(-aT))/((z-1)(z-e^(-aT)))"
    );
    let (n, d) = (&n1 * &n2, &d1 * &d2);
    assert_eq!(n, Poly::monomial(r(1) - e.clone(), 2));
    assert_eq!(d, &zlin(&r(1)) * &zlin(&e).pow(2));
    // a = 2, T = 0.1: golden coefficients.
    let at = [("a", 2.0), ("T", 0.1)];
    assert_close(&eval(&n, &at), &Poly::from_descending([0.1812692469, 0.0, 0.0]), 1e-9, "num");
    assert_close(
        &eval(&d, &at),
        &Poly::from_descending([1.0, -2.637461506, 2.307781552, -0.670320046]),
        1e-9,
        "den",
    );
}

#[test]
fn ex_4_3_2_symbolic_pins_the_correct_formula() {
    // Golden 002.4.3.2: Z[a^2/(s(s+a)^2)] = z/(z-1) - z/(z-e^{-aT}) - aT e^{-aT} z/(z-e^{-aT})^2.
    // The seed prints "z/(z-1) - z/(z-e^{-aT}) zaTe^{-aT}/(z-e^{-aT})^2", which is
    // garbled (a minus sign is missing); this test pins the correct formula:
    // z[(1 - E - aT E) z + E^2 - E + aT E] / ((z-1)(z-E)^2), E = e^{-aT}.
    let (n, d) = sym("a^2/(s(s + a)^2)", &["a"], C2dMethod::Impulse);
    let (a, t) = (RatFn::symbol("a"), RatFn::symbol("T"));
    let e = RatFn::exp(-(&a * &t));
    let at_e = &a * &t * &e;
    let want_n = Poly::from_descending([
        r(1) - e.clone() - at_e.clone(),
        &e * &e - e.clone() + at_e.clone(),
        RatFn::zero_value(),
    ]);
    let want_d = &zlin(&r(1)) * &zlin(&e).pow(2);
    assert_eq!(monic(n.clone(), d.clone()), monic(want_n, want_d));
    // The three table terms summed over the common denominator give the same.
    let (z1, ze) = (zlin(&r(1)), zlin(&e));
    let sum_n = &(&Poly::x() * &ze.pow(2)) - &(&Poly::x() * &(&z1 * &ze));
    let sum_n = &sum_n - &(&Poly::x() * &z1).scale(&at_e);
    assert_eq!(monic(n.clone(), d.clone()), monic(sum_n, &z1 * &ze.pow(2)));
    let at = [("a", 2.0), ("T", 0.1)];
    assert_close(
        &eval(&n, &at),
        &Poly::from_descending([0.01752309631, 0.01533544357, 0.0]),
        1e-9,
        "num",
    );
}

#[test]
fn ex_4_3_5_zoh_integrator_symbolic() {
    // Golden 002.4.3.5: ZOH + K/s = KT/(z - 1).
    let (n, d) = sym("K/s", &["K"], C2dMethod::Zoh);
    assert_eq!(n, Poly::constant(RatFn::symbol("K") * RatFn::symbol("T")));
    assert_eq!(d, zlin(&r(1)));
}

#[test]
fn ex_4_4_1_and_4_7_1_exact() {
    // Golden 002.4.4.1.G: 2(1 - e^{-1/10})/(z - e^{-1/10}) at T = 0.2 (the seed
    // prints 0.0952/(z - 0.9048), dropping K = 2); 002.4.7.1.Gz: the same value
    // for 2/(s + 1) at T = 0.1.
    let tenth = Q::new(1.into(), 10.into());
    let e = RatFn::exp(RatFn::from(-tenth.clone()));
    for (text, t) in [("2/(2s + 1)", Q::new(1.into(), 5.into())), ("2/(s + 1)", tenth.clone())] {
        let g: Tf<S, Q> = Tf::parse(text, S).unwrap();
        let gz = c2d_exact(&g, &t, &C2dOptions::default()).unwrap();
        assert_eq!(gz.num(), &Poly::constant(r(2) - r(2) * e.clone()), "{text}");
        assert_eq!(gz.den(), &zlin(&e), "{text}");
        let v = eval(gz.num(), &[]);
        assert!((v.coeff(0) - 0.1903251639).abs() < 1e-9);
    }
}

#[test]
fn ex_4_4_2_symbolic_in_k_tau() {
    // Golden 002.4.4.2.G: ZOH of K/(s(τ s + 1)) = (b1 z + b0)/((z-1)(z-e^{-T/τ})),
    // b1 = K(T - τ + τ e^{-T/τ}), b0 = K(τ - (τ + T) e^{-T/τ}); K = 2, τ = 2, T = 0.2:
    // b1 = 0.01934967214, b0 = 0.01871536064 (the seed's G(z) is wrong).
    let (n, d) = sym("K/(s(tau s + 1))", &["K", "tau"], C2dMethod::Zoh);
    let (k, tau, t) = (RatFn::symbol("K"), RatFn::symbol("tau"), RatFn::symbol("T"));
    let e = RatFn::exp(-(&t / &tau));
    let b1 = &k * &(&t - &tau + &tau * &e);
    let b0 = &k * &(&tau - &(&tau + &t) * &e);
    assert_eq!(n, Poly::from_descending([b1, b0]));
    assert_eq!(d, &zlin(&r(1)) * &zlin(&e));
    let at = [("K", 2.0), ("tau", 2.0), ("T", 0.2)];
    assert_close(
        &eval(&n, &at),
        &Poly::from_descending([0.01934967214, 0.01871536064]),
        1e-9,
        "num",
    );
}

#[test]
fn ex_4_6_2_impulse_symbolic() {
    // Golden 002.4.6.2.T: Z[1/(s(s+2))] = (1 - e^{-2T}) z/(2 (z-1)(z-e^{-2T})).
    let (n, d) = sym("1/(s(s + 2))", &[], C2dMethod::Impulse);
    let e = RatFn::exp(r(-2) * RatFn::symbol("T"));
    assert_eq!(n, Poly::monomial((r(1) - e.clone()) / r(2), 1));
    assert_eq!(d, &zlin(&r(1)) * &zlin(&e));
}

#[test]
fn a1_motor_symbolic() {
    // Golden 000.A1.theta_Ia_tf and KT_T_over_Jm: ZOH of K_T/(J_m s^2) =
    // (K_T T^2/(2 J_m)) z^-1 (1 + z^-1)/(1 - z^-1)^2 and of K_T/(J_m s) =
    // (K_T T/J_m) z^-1/(1 - z^-1); numerically 1.866666667e-4 and 1.866666667.
    let (n, d) = sym("K_T/(J_m s^2)", &["K_T", "J_m"], C2dMethod::Zoh);
    let (kt, jm, t) = (RatFn::symbol("K_T"), RatFn::symbol("J_m"), RatFn::symbol("T"));
    let c = &kt * &t * &t / (r(2) * jm.clone());
    assert_eq!(n, Poly::from_descending([c.clone(), c]));
    assert_eq!(d, zlin(&r(1)).pow(2));
    let at = [("K_T", 0.14), ("J_m", 0.015e-3), ("T", 0.0002)];
    assert!((eval(&n, &at).coeff(0) - 0.0001866666667).abs() < 1e-12);
    let (n, d) = sym("K_T/(J_m s)", &["K_T", "J_m"], C2dMethod::Zoh);
    assert_eq!(n, Poly::constant(&kt * &t / &jm));
    assert_eq!(d, zlin(&r(1)));
    assert!((eval(&n, &at).coeff(0) - 1.866666667).abs() < 1e-8);
}

#[test]
fn a2_motor_nsd_symbolic_and_numeric() {
    // Golden 000.A2.NSD: NSD(z) = (1/R_p)(1 - e^{-R_p T/L_p})/(z - e^{-R_p T/L_p})
    // = 0.04380931613/(z - 0.8860957781) (the seed prints 0.0438/(z - 0.8861)).
    let (n, d) = sym("1/(L_p s + R_p)", &["L_p", "R_p"], C2dMethod::Zoh);
    let at = [("L_p", 0.0043), ("R_p", 2.6), ("T", 0.0002)];
    assert!((eval(&n, &at).coeff(0) - 0.04380931613).abs() < 1e-11);
    assert!((eval(&d, &at).coeff(0) + 0.8860957781).abs() < 1e-10);
}

#[test]
fn symbolic_results_evaluated_equal_the_numeric_conversion() {
    // Every method the symbolic path has, on plants with integrators and
    // repeated poles, evaluated at a = 3, T = 0.05 against c2d_parts.
    let plants = [
        "a/(s(s + a))",
        "a^2/(s(s + a)^2)",
        "(s + 1)/(s (s + a)^3)",
        "1/(s^2 (s + a))",
        "(s + a)/(s + 2)",
    ];
    for text in plants {
        for m in [C2dMethod::Zoh, C2dMethod::Foh, C2dMethod::Impulse, C2dMethod::Tustin] {
            let rr = parse_ratio_sym(text, &["a"]).unwrap();
            if m == C2dMethod::Impulse && rr.num.degree() == rr.den.degree() {
                continue;
            }
            let (n, d) = c2d_sym(&rr.num, &rr.den, &RatFn::symbol("T"), &opts(m)).expect(text);
            let at = [("a", 3.0), ("T", 0.05)];
            let (ns, ds) = (eval(&n, &at), eval(&d, &at));
            let (nn, dn) = (eval(&rr.num, &[("a", 3.0)]), eval(&rr.den, &[("a", 3.0)]));
            let (nz, dz) = c2d_parts(&nn, &dn, 0.05, &opts(m)).unwrap();
            assert_close(&ns, &nz, 1e-9, &format!("{text} {m} num"));
            assert_close(&ds, &dz, 1e-12, &format!("{text} {m} den"));
        }
    }
}

#[test]
fn triple_symbolic_pole_equals_the_numeric_conversion() {
    // 1/(s + a)^3 with the pole symbolic in a: every method, evaluated at
    // a = 2, T = 0.1, against the numeric conversion c2d_parts of 1/(s + 2)^3
    // (an independent path: the matrix exponential of the state-space model).
    let rr = parse_ratio_sym("1/(s + a)^3", &["a"]).unwrap();
    let at = [("a", 2.0), ("T", 0.1)];
    let (nn, dn) = (eval(&rr.num, &[("a", 2.0)]), eval(&rr.den, &[("a", 2.0)]));
    for m in [C2dMethod::Zoh, C2dMethod::Foh, C2dMethod::Impulse, C2dMethod::Tustin] {
        let (n, d) = c2d_sym(&rr.num, &rr.den, &RatFn::symbol("T"), &opts(m)).unwrap();
        // The denominator is (z - e^{-aT})^3 for the invariant methods.
        if m != C2dMethod::Tustin {
            let e = RatFn::exp(-(RatFn::symbol("a") * RatFn::symbol("T")));
            assert_eq!(d.monic(), zlin(&e).pow(3), "{m} den");
        }
        let (nz, dz) = c2d_parts(&nn, &dn, 0.1, &opts(m)).unwrap();
        assert_close(&eval(&n, &at), &nz, 1e-9, &format!("{m} num"));
        assert_close(&eval(&d, &at), &dz, 1e-12, &format!("{m} den"));
    }
}

#[test]
fn distinct_symbolic_poles_given_explicitly() {
    // (s + 1)/((s + a)(s + 2a)): the square-free decomposition cannot split
    // (s + a)(s + 2a), so the poles are given; checked against c2d_parts at a = 3.
    let a = RatFn::symbol("a");
    let poles = [(-a.clone(), 1), (r(-2) * a.clone(), 1)];
    let num = Poly::from_descending([r(1), r(1)]);
    let at = [("a", 3.0), ("T", 0.05)];
    for m in [C2dMethod::Zoh, C2dMethod::Foh, C2dMethod::Impulse] {
        let (n, d) =
            zplane_tf::c2d::c2d_sym_poles(&num, &r(1), &poles, &RatFn::symbol("T"), &opts(m))
                .unwrap();
        let (nz, dz) = c2d_parts(
            &Poly::from_descending([1.0, 1.0]),
            &Poly::from_descending([1.0, 9.0, 18.0]),
            0.05,
            &opts(m),
        )
        .unwrap();
        assert_close(&eval(&n, &at), &nz, 1e-9, "num");
        assert_close(&eval(&d, &at), &dz, 1e-12, "den");
    }
    let parsed = parse_ratio_sym("(s + 1)/((s + a)(s + 2a))", &["a"]).unwrap();
    assert!(
        c2d_sym(&parsed.num, &parsed.den, &RatFn::symbol("T"), &C2dOptions::default()).is_err()
    );
}
