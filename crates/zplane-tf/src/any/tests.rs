//! Tests of the run-time value and its planned conversion. Reference values
//! are closed forms worked in the comments, or computed by
//! `benches/peers/anytf_c2d_mpmath.py` (mpmath, 150 digits).

use zplane_poly::Q;

use super::*;
use crate::c2d::{C2dMethod, C2dOptions};

fn q(n: i64, d: i64) -> Q {
    Q::new(n.into(), d.into())
}

fn exact(text: &str) -> AnyTf {
    AnyTf::parse(text, &Parse::default()).unwrap()
}

fn tenth() -> Period {
    Period::parse("0.1", &[]).unwrap()
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

#[test]
fn parse_with_declared_parameters() {
    let spec = Parse { params: &["K", "a"], ..Parse::default() };
    // K z/(z(z - a)) cancels z: K/(z - a), by hand.
    let g = AnyTf::parse("K z/(z^2 - a z)", &spec).unwrap();
    assert_eq!(g.kind(), CoeffKind::Symbolic);
    assert_eq!(g.to_string(), "K/(z - a)");
    assert_eq!(g.params(), ["K".to_string(), "a".to_string()]);
    // An undeclared name is a parse error at its position (column of `b`).
    match AnyTf::parse("K/(z - b)", &spec) {
        Err(TfError::Parse(p)) => assert_eq!(p.start, 7),
        other => panic!("{other:?}"),
    }
    // Parameters declared but not used: exact, the declaration kept.
    let g = AnyTf::parse("2/(2z - 1)", &spec).unwrap();
    assert_eq!((g.kind(), g.params().len()), (CoeffKind::Exact, 2));
    assert_eq!(g.to_string(), "1/(z - 0.5)");
}

#[test]
fn parse_checks_plane_degree_and_period() {
    let spec = Parse { domain: Some(Plane::S), ..Parse::default() };
    let e = AnyTf::parse("1/(z - 1)", &spec).unwrap_err();
    assert_eq!(e, TfError::WrongDomain { expected: "s", found: "z" });
    // A constant takes the expected plane.
    assert_eq!(AnyTf::parse("2", &spec).unwrap().plane(), Plane::S);
    let spec = Parse { max_degree: Some(3), ..Parse::default() };
    let e = AnyTf::parse("1/z^4", &spec).unwrap_err();
    assert_eq!(e, TfError::DegreeLimit { part: "denominator", degree: 4, limit: 3 });
    let spec = Parse { period: Some(tenth()), ..Parse::default() };
    assert_eq!(AnyTf::parse("1/s", &spec).unwrap_err(), TfError::PeriodOnS);
}

#[test]
fn period_stays_exact() {
    // 0.1 is the rational 1/10, not the double nearest to it.
    let t = tenth();
    assert_eq!(t.as_exact(), Some(&q(1, 10)));
    let g = exact("1/(s + 1)").c2d(&t, &C2dOptions::default()).unwrap();
    assert_eq!(g.period().and_then(Period::as_exact), Some(&q(1, 10)));
    // 2e-4 = 1/5000; a symbol stays a symbol.
    assert_eq!(Period::parse("2e-4", &[]).unwrap().as_exact(), Some(&q(1, 5000)));
    assert!(Period::parse("T", &["T"]).unwrap().as_symbol().is_some());
    assert!(matches!(Period::parse("0", &[]), Err(TfError::Parse(_))));
    assert!(matches!(Period::parse("T", &[]), Err(TfError::Parse(_))));
}

#[test]
fn c2d_exact_route_keeps_exact_forms_and_poles() {
    // ZOH of 1/(s + 1), T = 1/10: (1 - e^{-T})/(z - e^{-T}); values from
    // benches/peers/anytf_c2d_mpmath.py.
    let (g, route) = exact("1/(s + 1)").c2d_with_route(&tenth(), &C2dOptions::default()).unwrap();
    assert_eq!(route, Route::Exact);
    assert_eq!(g.kind(), CoeffKind::Numeric);
    assert_eq!(g.to_string(), "(1 - exp(-0.1))/(z - exp(-0.1))");
    let (n, d) = g.numeric_parts().unwrap();
    assert!(close(n.coeff(0), 0.09516258196404043, 1e-15));
    assert!(close(d.coeff(0), -0.9048374180359595, 1e-15));
    let p = g.known_poles().unwrap();
    assert_eq!(p.len(), 1);
    assert!(close(p[0].value.re, 0.9048374180359595, 1e-15));
    // Poles all at s = 0: exact rationals. ZOH of 1/s^2: T^2 (z + 1)/(2 (z - 1)^2),
    // the table entry, 1/200 (z + 1)/(z^2 - 2z + 1) at T = 1/10.
    let g = exact("1/s^2").c2d(&tenth(), &C2dOptions::default()).unwrap();
    let (n, _) = g.exact_forms().unwrap();
    assert_eq!(n.coeff(1).as_constant(), Some(q(1, 200)));
    assert_eq!(g.to_string(), "(0.005z + 0.005)/(z^2 - 2z + 1)");
}

#[test]
fn c2d_route_is_planned_from_the_input() {
    let t = tenth();
    let zoh = C2dOptions::default();
    // Complex poles: no exact linear factors, the factored numeric route.
    // Denominator z^2 - 2 e^{-T/2} cos(sqrt(3) T/2) z + e^{-T} (mpmath script).
    let (g, route) = exact("1/(s^2 + s + 1)").c2d_with_route(&t, &zoh).unwrap();
    assert_eq!(route, Route::Factored);
    let (_, d) = g.numeric_parts().unwrap();
    assert!(close(d.coeff(1), -1.8953290860910273, 1e-14));
    assert!(close(d.coeff(0), 0.9048374180359595, 1e-14));
    // matched, dead time and prewarping have no exact closed form.
    let g = exact("1/(s + 1)");
    let matched = C2dOptions { method: C2dMethod::Matched, ..zoh };
    assert_eq!(g.c2d_with_route(&t, &matched).unwrap().1, Route::Factored);
    let delayed = C2dOptions { delay: 0.05, ..zoh };
    assert_eq!(g.c2d_with_route(&t, &delayed).unwrap().1, Route::Factored);
    let warped = C2dOptions { method: C2dMethod::Tustin, prewarp: Some(1.0), delay: 0.0 };
    assert_eq!(g.c2d_with_route(&t, &warped).unwrap().1, Route::Factored);
    // Numeric input: the numeric route, same value (1 - e^{-T} from the script).
    let f = AnyTf::from_f64(Plane::S, None, Poly::constant(1.0), Poly::from_descending([1.0, 1.0]))
        .unwrap();
    let (gz, route) = f.c2d_with_route(&t, &zoh).unwrap();
    assert_eq!(route, Route::Numeric);
    assert!(close(gz.numeric_parts().unwrap().0.coeff(0), 0.09516258196404043, 1e-14));
    // A function of z is not converted.
    let e = exact("1/(z - 1)").c2d(&t, &zoh).unwrap_err();
    assert_eq!(e, TfError::WrongDomain { expected: "s", found: "z" });
}

#[test]
fn c2d_of_cancelling_exact_forms_takes_the_factored_values() {
    // 1/(s + 1)^30, T = 1/10: the expanded exact forms cancel in f64; the
    // leading numerator coefficient is the step response at T,
    // 3.4222643183804314e-63 (mpmath script, 150 digits).
    let (g, route) =
        exact("1/(s + 1)^30").c2d_with_route(&tenth(), &C2dOptions::default()).unwrap();
    assert_eq!(route, Route::ExactFormsFactoredValues);
    assert!(g.exact_forms().is_some());
    let (n, _) = g.numeric_parts().unwrap();
    assert!(close(n.leading_coeff(), 3.4222643183804314e-63, 1e-9), "{}", n.leading_coeff());
    let p = g.known_poles().unwrap();
    assert_eq!((p.len(), p[0].multiplicity), (1, 30));
}

#[test]
fn c2d_symbolic_route() {
    // Example 4.3.5: ZOH of K/s is K T/(z - 1) (the table), T symbolic.
    let params = ["K", "T"];
    let g = AnyTf::parse("K/s", &Parse { params: &params, ..Parse::default() }).unwrap();
    let t = Period::parse("T", &params).unwrap();
    let (gz, route) = g.c2d_with_route(&t, &C2dOptions::default()).unwrap();
    assert_eq!(route, Route::Symbolic);
    assert_eq!(gz.to_string(), "K T/(z - 1)");
    assert_eq!(gz.period(), Some(&t));
    // Exact G(s) and a symbolic period: symbolic too (T/(z - 1) for 1/s).
    let gz = exact("1/s").c2d(&t, &C2dOptions::default()).unwrap();
    assert_eq!((gz.kind(), gz.to_string().as_str()), (CoeffKind::Symbolic, "T/(z - 1)"));
    // Complex poles have no symbolic route: an error, not a guess.
    let g = AnyTf::parse("K/(s^2 + 1)", &Parse { params: &params, ..Parse::default() }).unwrap();
    assert!(matches!(g.c2d(&t, &C2dOptions::default()), Err(TfError::Conversion(_))));
}

#[test]
fn d2c_inverts_exactly_where_it_can() {
    // Tustin: z = (20 + s)/(20 - s) at T = 1/10 in 0.1/(z - 0.9) gives
    // 0.1 (20 - s)/(1.9 s + 2) = (-s/19 + 20/19)/(s + 20/19), by hand.
    let spec = Parse { period: Some(tenth()), ..Parse::default() };
    let g = AnyTf::parse("0.1/(z - 0.9)", &spec).unwrap();
    let o = C2dOptions { method: C2dMethod::Tustin, ..Default::default() };
    let s = g.d2c(&o).unwrap();
    let (n, d) = s.exact_parts().unwrap();
    assert_eq!((n.coeff(1), n.coeff(0), d.coeff(0)), (q(-1, 19), q(20, 19), q(20, 19)));
    // A pole at z = -1 has no Tustin preimage.
    let g = AnyTf::parse("1/(z + 1)", &spec).unwrap();
    assert!(matches!(g.d2c(&o), Err(TfError::Conversion(_))));
    // Round trip of the backward difference: exact.
    let b = C2dOptions { method: C2dMethod::Backward, ..Default::default() };
    let gz = exact("1/(s + 1)").c2d(&tenth(), &b).unwrap();
    let back = AnyTf::from_symbolic(
        Plane::Z,
        Some(tenth()),
        &[],
        gz.exact_forms().unwrap().0.clone(),
        gz.exact_forms().unwrap().1.clone(),
    )
    .unwrap()
    .d2c(&b)
    .unwrap();
    assert_eq!(back.to_string(), "1/(s + 1)");
    // zoh: numeric, the logarithm of the pole: 0.0951626/(z - 0.904837) at
    // T = 1/10 is about 1/(s + 1) (pole ln(0.904837)/0.1 = -1.0000005).
    let g = AnyTf::parse("0.0951626/(z - 0.904837)", &spec).unwrap();
    let s = g.d2c(&C2dOptions::default()).unwrap();
    let (_, d) = s.numeric_parts().unwrap();
    assert!((d.coeff(0) - 1.0).abs() < 1e-5);
    // A non-causal G(z) is refused.
    let g = AnyTf::parse("z^2/(z - 1)", &spec).unwrap();
    assert_eq!(g.d2c(&o).unwrap_err(), TfError::NonCausal { num_degree: 2, den_degree: 1 });
}

#[test]
fn forms_print_like_the_textbook() {
    let g = exact("0.5z/(z^2 - 1.5z + 0.5)");
    // Divided by z^2: 0.5 z^-1/(1 - 1.5 z^-1 + 0.5 z^-2).
    assert_eq!(g.zinv().unwrap().to_string(), "0.5z^-1/(1 - 1.5z^-1 + 0.5z^-2)");
    assert_eq!(g.den_text().as_deref(), Some("z^2 - 1.5z + 0.5"));
    assert_eq!(exact("z + 1").den_text(), None);
    assert!(exact("1/s").zinv().is_err());
    // Fractions get a rounded line (1/3 = 0.333333 to six digits); decimals do not.
    assert_eq!(exact("1/(3z - 1)").approx_text().as_deref(), Some("0.333333/(z - 0.333333)"));
    assert_eq!(exact("1/(z - 0.5)").approx_text(), None);
}

#[test]
fn algebra_lifts_to_the_common_kind() {
    let spec = Parse { params: &["K"], ..Parse::default() };
    let k = AnyTf::parse("K", &spec).unwrap();
    let g = exact("1/(z - 1)");
    // K/(z - 1) in series: symbolic, the declaration carried.
    let l = k.series(&g).unwrap();
    assert_eq!((l.kind(), l.to_string().as_str()), (CoeffKind::Symbolic, "K/(z - 1)"));
    // Unity negative feedback: K/(z - 1 + K), by hand.
    let one = exact("1");
    let y = l.feedback(&one, crate::Sign::Negative).unwrap();
    assert_eq!(y.to_string(), "K/(z + K - 1)");
    // Exact with numeric: numeric; 1/(z - 1) + 1/(z - 1) = 2/(z - 1).
    let f = g.to_f64().unwrap();
    let s = g.parallel(&f).unwrap();
    assert_eq!(s.kind(), CoeffKind::Numeric);
    let (n, d) = s.numeric_parts().unwrap();
    // Not reduced numerically: 2(z - 1)/(z - 1)^2.
    assert_eq!((n.to_descending(), d.to_descending()), (vec![2.0, -2.0], vec![1.0, -2.0, 1.0]));
    // Planes and periods must agree.
    assert!(matches!(g.series(&exact("1/s")), Err(TfError::WrongDomain { .. })));
    let a = g.clone().with_period(tenth()).unwrap();
    let b = g.clone().with_period(Period::parse("0.2", &[]).unwrap()).unwrap();
    assert!(matches!(a.series(&b), Err(TfError::SamplePeriodMismatch { .. })));
    // Positive feedback of 1/(z - 1) with 1: 1/(z - 2), by hand.
    assert_eq!(g.feedback(&one, crate::Sign::Positive).unwrap().to_string(), "1/(z - 2)");
    // Symbolic time responses need numbers.
    assert!(matches!(l.step(3), Err(TfError::Invalid { .. })));
}

#[test]
fn typed_bridge_keeps_plane_and_period() {
    let g = exact("1/(z - 0.5)").with_period(tenth()).unwrap();
    let Typed::Z(tf) = g.to_typed().unwrap() else { panic!("a function of z") };
    assert_eq!(tf.sample_period().exact(), Some(&q(1, 10)));
    // Tustin's w-plane of T = 1/10: c = 2/T = 20.
    let w = g.to_w().unwrap();
    assert_eq!(w.w_scale(), Some(Q::from_integer(20.into())));
    let Typed::W(tw) = w.to_typed().unwrap() else { panic!("a function of w") };
    assert_eq!(tw.to_string(), w.to_string());
    assert!(matches!(exact("1/s").to_typed().unwrap(), Typed::S(_)));
}

#[test]
fn frequency_analyses_of_z_need_a_period_and_numbers() {
    // No period: frequencies in rad/s cannot be given, and nothing assumes 1 s.
    let g = exact("0.5/(z - 0.5)");
    assert!(matches!(g.bode(&[1.0]), Err(TfError::NoSamplePeriod)));
    assert!(matches!(g.margins(Default::default()), Err(TfError::NoSamplePeriod)));
    assert!(matches!(g.bode_grid(10), Err(TfError::NoSamplePeriod)));
    // Symbolic coefficients have no numeric response.
    let k = AnyTf::parse("K/(z - 0.5)", &Parse { params: &["K"], ..Parse::default() }).unwrap();
    assert!(matches!(
        k.clone().with_period(tenth()).unwrap().bode(&[1.0]),
        Err(TfError::Invalid { .. })
    ));
    assert!(matches!(k.root_locus(), Err(TfError::Invalid { .. })));
    // The root locus is of a function of z only.
    assert!(matches!(exact("1/(s + 1)").root_locus(), Err(TfError::WrongDomain { .. })));
}

#[test]
fn frequency_analyses_at_dc_match_the_closed_form() {
    // G(z) = 0.5/(z - 0.5) at ω = 0 (z = 1): G = 1, 0 dB, phase 0 (by hand).
    let g = exact("0.5/(z - 0.5)").with_period(tenth()).unwrap();
    let b = g.bode(&[0.0]).unwrap();
    assert!(b.mag_db[0].abs() < 1e-12 && b.phase_deg[0].abs() < 1e-12);
    // The grid ends at the Nyquist frequency π/T = 10π.
    let w = g.bode_grid(5).unwrap();
    assert!((w[4] - 10.0 * std::f64::consts::PI).abs() < 1e-12);
    assert!((w[0] - 1e-2 * std::f64::consts::PI).abs() < 1e-15);
    // The same function with f64 coefficients gives the same response.
    let b64 = g.to_f64().unwrap().bode(&[0.0, 1.0]).unwrap();
    let bq = g.bode(&[0.0, 1.0]).unwrap();
    assert!((b64.mag_db[1] - bq.mag_db[1]).abs() < 1e-12);
}

/// 40-digit references from `benches/peers/known_constants_mpmath.py`.
mod known_constants {
    use super::*;
    use crate::analysis::{FinalValue, MarginOptions, StepInfoOptions};

    fn f(s: &str) -> f64 {
        s.parse().unwrap()
    }

    #[test]
    fn step_of_known_constants_runs_on_certified_values() {
        // G(z) = e/(z - e), e = exp(-1): y(k) = e + ... + e^k, y(inf) = e/(1 - e).
        let g = exact("exp(-1)/(z - exp(-1))");
        assert!(g.has_known_constants());
        assert_eq!(g.numeric_note(), Some(KNOWN_CONSTANTS_NOTE));
        let y = g.step_transform().unwrap();
        assert_eq!(y.kind(), CoeffKind::Symbolic);
        let want =
            ["0", "0.3678794411714423216", "0.50321472440805501349", "0.55300179277591895647"];
        let s = y.power_series_sym(4).unwrap();
        for (c, w) in s.iter().zip(want) {
            // Each sample exact in the atoms, its value correctly rounded.
            assert_eq!(zplane_sym::real::to_f64(c).unwrap().to_bits(), f(w).to_bits(), "{c}");
        }
        assert_eq!(s[2].to_string(), "exp(-1)^2 + exp(-1)");
        match y.final_value().unwrap() {
            FinalValue::Value(v) => {
                assert!(close(v.to_f64(), f("0.581976706869326424385002"), 1e-14), "{v}")
            }
            other => panic!("{other:?}"),
        }
        // The closed form: 0.581977 (1 - 0.367879^k), numerically.
        let inv = y.inverse_z().unwrap();
        for (k, w) in want.iter().enumerate().take(4) {
            assert!((inv.eval(k) - f(w)).abs() < 1e-14, "{inv}");
        }
        let info = g.step_info(StepInfoOptions::default()).unwrap();
        // Monotone: no overshoot; 10 % to 90 %: y(k)/y(inf) = 1 - e^k passes
        // 0.1 at k = 1 and 0.9 at k = 3 (e^2 = 0.135 > 0.1 > e^3 = 0.0498).
        assert_eq!(info.rise_samples, Some(2));
        assert!(info.overshoot.abs() < 1e-12);
    }

    #[test]
    fn bode_of_known_constants_runs_on_certified_values() {
        let g =
            exact("exp(-1)/(z - exp(-1))").with_period(Period::parse("1", &[]).unwrap()).unwrap();
        let b = g.bode(&[1.0]).unwrap();
        assert!(close(b.mag_db[0], f("-7.3652941741226084851"), 1e-13), "{}", b.mag_db[0]);
        assert!(close(b.phase_deg[0], f("-78.420015601043823432"), 1e-13), "{}", b.phase_deg[0]);
        // |G| < 1 everywhere (at most e/(1 - e) = 0.58): no gain crossover.
        let m = g.margins(MarginOptions::default()).unwrap();
        assert_eq!(m.gain_crossover, None);
        assert_eq!(g.bode_grid(4).unwrap().len(), 4);
        // A square root: sqrt(2)/(z - 1/2) at T = 1/10, ω = 3.
        let g = exact("sqrt(2)/(z - 0.5)").with_period(tenth()).unwrap();
        let b = g.bode(&[3.0]).unwrap();
        assert!(close(b.mag_db[0], f("8.3170363656008129426"), 1e-13), "{}", b.mag_db[0]);
        assert!(close(b.phase_deg[0], f("-32.984175215081556284"), 1e-13), "{}", b.phase_deg[0]);
    }

    #[test]
    fn root_locus_of_known_constants() {
        let l = exact("1/((z - exp(-1))(z - 1))");
        // The exact analysis refuses, naming the one for constants.
        match l.root_locus() {
            Err(TfError::Invalid { message }) => assert!(message.contains("known constants")),
            other => panic!("{other:?}"),
        }
        let rl = l.root_locus_constants().unwrap();
        let b = &rl.breakpoints[0].at;
        assert!(close(b.point.re, f("0.6839397205857211607977619"), 1e-15));
        assert!(close(b.gain.to_f64(), f("0.09989410022343201217573799"), 1e-14));
        let c = &rl.crossings[0];
        assert!(close(c.gain.to_f64(), f("0.6321205588285576784044762"), 1e-14));
        assert!(close(c.point.re, f("0.6839397205857211607977619"), 1e-14));
        assert!(close(c.point.im.abs(), f("0.7295385244146642501752188"), 1e-14));
        assert_eq!(l.locus_trace(Default::default()).unwrap().branches.len(), 2);
        // Exact input is taken too (lifted): L = 1/((z - 1)(z + 3)), K = 4 at -1.
        let rl = exact("1/((z - 1)(z + 3))").root_locus_constants().unwrap();
        assert!(close(rl.breakpoints[0].at.gain.to_f64(), 4.0, 1e-15));
        // Parameters have no values: refused.
        let k = AnyTf::parse("1/(z - a)", &Parse { params: &["a"], ..Parse::default() }).unwrap();
        assert!(matches!(k.root_locus_constants(), Err(TfError::Invalid { .. })));
        assert!(!k.has_known_constants() && k.numeric_note().is_none());
    }

    #[test]
    fn float_power_series_bounds_its_error_and_reports_overflow() {
        // y = z/(z - 0.9) - z/(z - 0.5): y(k) = 0.9^k - 0.5^k (partial
        // fractions by hand); the f64 samples are within the stated bound.
        let y = exact("0.4z/((z - 0.9)(z - 0.5))");
        let (s, bound) = y.power_series_f64(60).unwrap();
        assert!(bound > 0.0 && bound < 1e-13, "{bound}");
        for (k, v) in s.iter().enumerate() {
            let want = 0.9f64.powi(k as i32) - 0.5f64.powi(k as i32);
            assert!((v - want).abs() <= bound + 4.0 * f64::EPSILON * want.abs(), "{k}: {v} {want}");
        }
        // z/(z - 2): y(k) = 2^k, and 2^1024 is past f64::MAX (2^1024 - 2^971).
        match exact("z/(z - 2)").power_series_f64(2000) {
            Err(TfError::SeriesOverflow { index: 1024 }) => {}
            other => panic!("{other:?}"),
        }
        assert!(matches!(exact("z^2/(z - 2)").power_series_f64(3), Err(TfError::NonCausal { .. })));
        assert!(matches!(exact("1/(s + 1)").power_series_f64(3), Err(TfError::WrongDomain { .. })));
    }

    #[test]
    fn margins_are_bounded_in_order() {
        // Order 65 is refused before any crossing is sought; the limit is
        // the documented 64.
        let g = exact("1/(s + 1)^65");
        for r in
            [g.bandwidth(Default::default()).map(|_| ()), g.margins(Default::default()).map(|_| ())]
        {
            match r {
                Err(TfError::DegreeLimit { part: "order", degree: 65, limit: 64 }) => {}
                other => panic!("{other:?}"),
            }
        }
    }

    #[test]
    fn roots_of_known_constants() {
        // z^2 - 2 sqrt(2) z + 2 = (z - sqrt(2))^2: a double root at sqrt(2).
        let p = zplane_sym::parse_poly_sym("z^2 - 2 sqrt(2) z + 2", &[]).unwrap();
        let r = constant_roots(&p).unwrap();
        let total: usize = r.iter().map(|r| r.multiplicity).sum();
        assert_eq!(total, 2);
        assert!(r.iter().all(|r| (r.value.re - 2f64.sqrt()).abs() < 1e-7), "{r:?}");
        let c = zplane_sym::parse_poly_sym("exp(-1)", &[]).unwrap();
        assert!(constant_roots(&c).unwrap().is_empty());
    }
}

#[test]
fn the_exact_reading_keeps_the_ratio_as_written_within_the_degree_limit() {
    // (z^2 - 1)/(z - 1) as written: not reduced to z + 1 (by hand).
    let (r, var) = AnyTf::parse_exact("(z^2 - 1)/(z - 1)", Some(2)).unwrap();
    assert_eq!((r.num.to_string(), r.den.to_string()), ("z^2 - 1".into(), "z - 1".into()));
    assert_eq!(var, Some(Var::Z));
    // The limit is on the degrees as written: 2 passes, 1 does not.
    let e = AnyTf::parse_exact("(z^2 - 1)/(z - 1)", Some(1)).unwrap_err();
    assert!(matches!(e, TfError::DegreeLimit { part: "numerator", degree: 2, limit: 1 }), "{e}");
    // y(k) = y(k-3) + u(k-3): (1 - z^-3) Y = z^-3 U, so Y/U = 1/(z^3 - 1) (by hand).
    let (r, var) = AnyTf::parse_exact("y(k) = y(k-3) + u(k-3)", None).unwrap();
    assert_eq!((r.num.to_string(), r.den.to_string()), ("1".into(), "z^3 - 1".into()));
    assert_eq!(var, Some(Var::Z));
    let e = AnyTf::parse_exact("y(k) = y(k-3) + u(k-3)", Some(2)).unwrap_err();
    assert!(matches!(e, TfError::DegreeLimit { part: "denominator", degree: 3, limit: 2 }), "{e}");
    // AnyTf::parse reports the same limit, not a symbolic reading's error.
    let spec = Parse { max_degree: Some(1), ..Parse::default() };
    let e = AnyTf::parse("(z^2 - 1)/(z - 1)", &spec).unwrap_err();
    assert!(matches!(e, TfError::DegreeLimit { degree: 2, limit: 1, .. }), "{e}");
    // Known constants are no exact reading: a parse error.
    assert!(matches!(AnyTf::parse_exact("z - exp(-1)", None), Err(TfError::Parse(_))));
}

#[test]
fn a_closed_form_is_rounded_only_where_its_fractions_are_long() {
    // z/(z - p) <-> p^k (table pair). 1234/56789 has 9 digits and is no
    // decimal: rounded, 1234/56789 = 0.021729560302... (Python's Fraction).
    let y = exact("z/(z - 1234/56789)");
    let r = y.inverse_z_rounded(&y.inverse_z().unwrap()).unwrap().unwrap();
    assert!(!r.is_exact());
    assert!(close(r.eval(1), 0.021_729_560_302_171_196, 1e-15));
    assert_eq!(r.expr(6), "0.0217296^k");
    // 4321/9876 has 8 digits; 0.123456789 is a decimal: both read as written.
    for p in ["4321/9876", "0.123456789"] {
        let y = exact(&format!("z/(z - {p})"));
        assert!(y.inverse_z_rounded(&y.inverse_z().unwrap()).unwrap().is_none(), "{p}");
    }
    // A long fraction in a coefficient counts too: 0.1z/((z - 1)(z - 0.9))
    // is 1 - 0.9^k (Example 4.3.5), so c times it is c - c 0.9^k (by hand):
    // c = 1/12345 (6 digits) reads ...
    let y = exact("(1/12345)0.1z/((z - 1)(z - 0.9))");
    assert!(y.inverse_z_rounded(&y.inverse_z().unwrap()).unwrap().is_none());
    // ... c = 1/123456789 (10 digits) is rounded: y(2) = 0.19 c.
    let y = exact("(1/123456789)0.1z/((z - 1)(z - 0.9))");
    let r = y.inverse_z_rounded(&y.inverse_z().unwrap()).unwrap().unwrap();
    assert!(close(r.eval(2), 0.19 / 123_456_789.0, 1e-12));
    // A numeric closed form is already in floats.
    let y = exact("z/(z^2 + 1)");
    assert!(y.inverse_z_rounded(&y.inverse_z().unwrap()).unwrap().is_none());
}

#[test]
fn zeros_and_poles_are_exact_numeric_or_symbolic_as_far_as_known() {
    let exacts = |r: KnownRoots| match r {
        KnownRoots::Exact(rows) => rows.into_iter().map(|r| r.exact().unwrap()).collect::<Vec<_>>(),
        other => panic!("{other:?}"),
    };
    // K(z - 0.5)/((z - 1)(z - 0.25)): the monic numerator and the
    // denominator are rational, so zero 0.5 and poles 1, 0.25 (as written).
    let spec = Parse { params: &["K"], ..Parse::default() };
    let g = AnyTf::parse("K(z - 0.5)/((z - 1)(z - 0.25))", &spec).unwrap();
    assert_eq!(g.kind(), CoeffKind::Symbolic);
    assert_eq!(exacts(g.zeros().unwrap()), ["0.5"]);
    assert_eq!(exacts(g.poles().unwrap()), ["1", "0.25"]);
    // f64 coefficients: 1/(z^2 - 0.25) has poles ±0.5 and no zeros (by hand).
    let den = Poly::from_descending([1.0, 0.0, -0.25]);
    let g = AnyTf::from_f64(Plane::Z, None, Poly::one(), den).unwrap();
    let KnownRoots::Numeric(p) = g.poles().unwrap() else { panic!("numeric") };
    assert!(close(p[0].value.re, 0.5, 1e-15) && close(p[1].value.re, -0.5, 1e-15));
    assert_eq!(g.zeros().unwrap(), KnownRoots::Numeric(Vec::new()));
    // Known constants: exp(-1)/(z - exp(-1)), pole exp(-1) = 0.36787944117144233.
    let g = exact("exp(-1)/(z - exp(-1))");
    let KnownRoots::Certified(p) = g.poles().unwrap() else { panic!("certified") };
    assert!(close(p[0].value.re, 0.367_879_441_171_442_33, 1e-15));
}

#[test]
fn a_period_written_as_a_decimal_is_that_decimal_exactly() {
    // The decimals as fractions, by hand: 0.3 = 3/10, 1e-7 = 1/10^7,
    // 123.456 = 123456/1000 = 15432/125.
    for (t, exact) in [(0.3, q(3, 10)), (1e-7, q(1, 10_000_000)), (123.456, q(15432, 125))] {
        assert_eq!(Period::from_decimal_f64(t).unwrap().as_exact(), Some(&exact), "{t}");
    }
    for bad in [-0.1, 0.0, f64::INFINITY, f64::NAN] {
        assert!(matches!(Period::from_decimal_f64(bad), Err(TfError::InvalidSamplePeriod { .. })));
    }
}
