//! The textbook's response and root-locus examples (§4.3.5, 4.4, 4.6, 4.7) and
//! the exam's bandwidth, against the golden values (golden file ids cited).

use num_complex::Complex64;
use zplane_poly::{Poly, Q};
use zplane_sym::region::AlgNum;
use zplane_tf::analysis::invz::{InvzTerm, inverse_z, power_series, step_transform};
use zplane_tf::analysis::rlocus::{BreakKind, LocusPoint, TraceOptions, root_locus, trace};
use zplane_tf::analysis::{
    FinalValue, MarginOptions, bandwidth, bandwidth_half_power, bode, final_value, freq_response,
    margins, step,
};
use zplane_tf::{Tf, Z, warp};

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

#[test]
fn example_4_3_5_closed_loop_step() {
    // Golden 002.4.3.5: y(k) = 1 - 0.9^k, exact values 0, 1/10, 19/100, 271/1000, 3439/10000, 40951/100000.
    let g = Tf::<Z, Q>::parse("0.1/(z - 0.9)", Z::new(0.1)).unwrap();
    let y = inverse_z(&step_transform(&g).unwrap()).unwrap();
    assert_eq!(y.to_string(), "y(k) = 1 - 0.9^k");
    assert_eq!(y.latex().to_string(), "y(k) = 1 - 0.9^{k}");
    assert!(y.is_exact());
    let want = ["0", "1/10", "19/100", "271/1000", "3439/10000", "40951/100000"];
    for (k, w) in want.iter().enumerate() {
        assert_eq!(y.eval_exact(k).unwrap(), w.parse::<Q>().unwrap());
    }
    // The same at T = 0.2: 1 - (1 - T)^k = 1 - 0.8^k (the seed's general form).
    let g = Tf::<Z, Q>::parse("0.2/(z - 0.8)", Z::new(0.2)).unwrap();
    assert_eq!(inverse_z(&step_transform(&g).unwrap()).unwrap().to_string(), "y(k) = 1 - 0.8^k");
}

fn ex_4_4_1() -> Tf<Z, f64> {
    let e = (-0.1f64).exp();
    Tf::new(Poly::constant(2.0 * (1.0 - e)), Poly::from_descending([1.0, -e]), Z::new(0.2))
}

#[test]
fn example_4_4_1_first_order_step() {
    // Golden 002.4.4.1.y: y = 2(1 - e^{-0.1k}), K1 = 2, K2 = -2 (the seed drops the gain 2).
    let y = inverse_z(&step_transform(&ex_4_4_1()).unwrap()).unwrap();
    assert_eq!(y.expr(6), "2 - 2(0.904837)^k");
    let want = [0.0, 0.1903251639, 0.3625384938, 0.5183635586, 0.6593599079, 0.7869386806];
    let sim = step(&ex_4_4_1(), 6).unwrap();
    for (k, w) in want.iter().enumerate() {
        assert!((y.eval(k) - w).abs() < 1e-9, "k = {k}");
        assert!((sim[k] - w).abs() < 1e-9, "k = {k}");
    }
    match y.terms() {
        [InvzTerm::Geometric { coeffs: a, .. }, InvzTerm::Geometric { coeffs: b, .. }] => {
            assert!(close(a[0].to_f64(), 2.0, 1e-9) && close(b[0].to_f64(), -2.0, 1e-9));
        }
        t => panic!("unexpected terms {t:?}"),
    }
    let fv = final_value(&step_transform(&ex_4_4_1()).unwrap()).unwrap();
    assert!(matches!(fv, FinalValue::Value(v) if close(v.to_f64(), 2.0, 1e-12)));
}

#[test]
fn example_4_4_2_type_one_step() {
    // Golden 002.4.4.2.G, .residues, .y: b1 = 2(2e^{-0.1} - 1.8), b0 = 2(2 - 2.2e^{-0.1});
    // residues 0.4k - 4 at z = 1 and 4(0.904837)^k (the seed's are wrong).
    let e = (-0.1f64).exp();
    let (b1, b0) = (2.0 * (2.0 * e - 1.8), 2.0 * (2.0 - 2.2 * e));
    assert!(close(b1, 0.01934967214, 1e-6) && close(b0, 0.01871536064, 1e-6));
    let g = Tf::new(Poly::from_descending([b1, b0]), Poly::from_roots(&[1.0, e]), Z::new(0.2));
    let y = inverse_z(&step_transform(&g).unwrap()).unwrap();
    assert_eq!(y.expr(6), "0.4k - 4 + 4(0.904837)^k");
    match y.terms() {
        [
            InvzTerm::Geometric { pole: p1, coeffs: c },
            InvzTerm::Geometric { pole: p2, coeffs: d },
        ] => {
            assert!(close(p1.to_f64(), 1.0, 1e-9) && close(p2.to_f64(), 0.904837418, 1e-6));
            assert!(close(c[1].to_f64(), 0.4, 1e-6) && close(c[0].to_f64(), -4.0, 1e-6));
            assert!(close(d[0].to_f64(), 4.0, 1e-6));
        }
        t => panic!("unexpected terms {t:?}"),
    }
    let want = [0.0, 0.01934967214, 0.07492301231, 0.1632728827, 0.2812801841, 0.4261226389];
    let series = power_series(&step_transform(&g).unwrap(), 6).unwrap();
    for (k, w) in want.iter().enumerate() {
        assert!((y.eval(k) - w).abs() < 1e-9 && (series[k] - w).abs() < 1e-9, "k = {k}");
    }
    // No final value: the response is ramp-like.
    assert_eq!(final_value(&step_transform(&g).unwrap()).unwrap(), FinalValue::Unbounded);
}

#[test]
fn example_4_6_1_double_integrator() {
    // Golden 002.4.6.1: centroid 3; dK/dz ∝ (z - 1)(z + 3): breakaway at 1 (K = 0), break-in
    // at -3 (K = 8); the seed writes z1 = -1. No K > 0 stabilises.
    let l = Tf::<Z, Q>::parse("(z + 1)/(z - 1)^2", Z::new(1.0)).unwrap();
    let rl = root_locus(&l).unwrap();
    assert_eq!(rl.branches, 2);
    assert_eq!(rl.centroid.as_ref().unwrap().to_string(), "3");
    let b: Poly<Q> = "-(z - 1)(z + 3)".parse().unwrap();
    assert_eq!(rl.breakaway_poly, b);
    let bp: Vec<(String, String, BreakKind)> = rl
        .breakpoints
        .iter()
        .map(|p| (p.at.exact.as_ref().unwrap().to_string(), p.at.gain.to_string(), p.kind))
        .collect();
    assert_eq!(
        bp,
        [
            ("-3".into(), "8".into(), BreakKind::BreakIn),
            ("1".into(), "0".into(), BreakKind::BreakAway)
        ]
    );
    // Departure from the double pole at ±90° (the locus is the circle |z + 1| = 2).
    let dep = &rl.departures[0];
    assert_eq!(dep.multiplicity, 2);
    assert!(dep.angles_deg.iter().all(|a| (a.abs() - 90.0).abs() < 1e-9));
    assert!(rl.stable_gains.is_empty());
    // The traced branches stay on the circle |z + 1| = 2 while complex.
    let t = trace(&l, TraceOptions::default()).unwrap();
    for (i, k) in t.gains.iter().enumerate() {
        if *k > 0.0 && *k < 8.0 {
            let z = t.branches[0][i];
            assert!(((z + 1.0).norm() - 2.0).abs() < 1e-6, "K = {k}: {z}");
        }
    }
}

#[test]
fn example_4_6_2_critical_gain() {
    // Golden 002.4.6.2.breakpoints and .crossing with e^{-1} exact in f64:
    // z = ±e^{-1/2} = ±0.6065306597, K = 2.580940761 / 0.1548181217; K_crit = 2(1 + e^{-1})
    // = 2.735758882 at z = -1, k_crit = K_crit/0.3160602794 = 8.655813655.
    let e = (-1.0f64).exp();
    let l = Tf::new(Poly::from_descending([1.0, 0.0]), Poly::from_roots(&[1.0, e]), Z::new(0.5));
    let rl = root_locus(&l).unwrap();
    assert_eq!(rl.breakpoints.len(), 2);
    let (bi, ba) = (&rl.breakpoints[0], &rl.breakpoints[1]);
    assert!(close(bi.at.point.re, -0.6065306597, 1e-9) && bi.kind == BreakKind::BreakIn);
    assert!(close(ba.at.point.re, 0.6065306597, 1e-9) && ba.kind == BreakKind::BreakAway);
    assert!(close(bi.at.gain.to_f64(), 2.580940761, 1e-9));
    assert!(close(ba.at.gain.to_f64(), 0.1548181217, 1e-8));
    let kc = rl.critical_gain().unwrap().to_f64();
    assert!(close(kc, 2.735758882, 1e-9));
    assert!(close(rl.crossings[0].point.re, -1.0, 1e-12));
    assert!(close(kc / ((1.0 - e) / 2.0), 8.655813655, 1e-9));
    assert_eq!(rl.stable_gains.len(), 1);
    assert!(close(rl.stable_gains[0].1.as_ref().unwrap().to_f64(), 2.735758882, 1e-9));
    // With the seed's rounded 0.368 the critical gain is exactly 2 × 1.368 = 2.736 (the
    // seed prints 2.738), and the break points are ±sqrt(0.368) = ±0.6066300355.
    let l = Tf::<Z, Q>::parse("z/((z - 1)(z - 0.368))", Z::new(0.5)).unwrap();
    let rl = root_locus(&l).unwrap();
    assert_eq!(rl.critical_gain().unwrap().as_exact().unwrap(), &Q::new(342.into(), 125.into()));
    assert!(close(rl.breakpoints[1].at.point.re, 0.6066300355, 1e-9));
    let b: Poly<Q> = "0.368 - z^2".parse().unwrap();
    assert_eq!(rl.breakaway_poly, b);
    // The stable range is (0, 2.736), exact.
    assert_eq!(rl.stable_gains.len(), 1);
    assert_eq!(rl.stable_gains[0].1.as_ref().unwrap().to_string(), "2.736");
}

#[test]
fn example_4_7_1_w_plane_response() {
    // Golden 002.4.7.1.Gz and .Gw: G(z) = 2(1 - e^{-0.1})/(z - e^{-0.1}), T = 0.1; in the
    // w-plane the pole is at -wc, wc = 0.9991674992, DC gain 2. The w-plane response at the
    // warped frequency v = (2/T) tan(ωT/2) equals G(e^{jωT}).
    let e = (-0.1f64).exp();
    let g = Tf::new(Poly::constant(2.0 * (1.0 - e)), Poly::from_descending([1.0, -e]), Z::new(0.1));
    let gw = g.to_w_tustin();
    let p = gw.poles().unwrap();
    assert!(close(-p[0].value.re, 0.9991674992, 1e-9));
    assert!(close(gw.dc_gain().unwrap(), 2.0, 1e-12));
    let omega: Vec<f64> = (1..=30).map(|i| i as f64).collect();
    let hz = freq_response(&g, &omega).unwrap();
    let v: Vec<f64> = omega.iter().map(|&w| warp(w, 0.1)).collect();
    let hw = freq_response(&gw, &v).unwrap();
    for (a, b) in hz.iter().zip(&hw) {
        assert!((a - b).norm() < 1e-12 * a.norm());
    }
    // A discrete first-order lag reaches -180° only at the Nyquist frequency, where
    // G(-1) = -2(1 - e^{-0.1})/(1 + e^{-0.1}): gain margin 20 log10((1 + e)/(2(1 - e))) (by hand).
    let m = margins(&g, MarginOptions::default()).unwrap();
    let gm = 20.0 * ((1.0 + e) / (2.0 * (1.0 - e))).log10();
    assert!(close(m.gain_margin_db.unwrap(), gm, 1e-9));
    assert!(close(m.phase_crossover.unwrap(), std::f64::consts::PI / 0.1, 1e-12));
    let wc = m.gain_crossover.unwrap();
    assert!((g.eval_complex(Complex64::from_polar(1.0, wc * 0.1)).norm() - 1.0).abs() < 1e-12);
    // Bode data of the w-plane function against golden 002.4.7.1.Gw's closed form
    // G(w) = 2(1 - w/20)/(1 + w/wc), wc = 20 tanh(1/20): zero at w = 20, and at jv the
    // magnitude 20 log10(2 |1 - jv/20| / |1 + jv/wc|) and phase -atan(v/20) - atan(v/wc).
    let z = gw.zeros().unwrap();
    assert!(close(z[0].value.re, 20.0, 1e-9));
    let wcg = 20.0 * (0.05f64).tanh();
    let vs = [0.1, 0.9991674992, 5.0, 20.0, 100.0];
    let b = bode(&gw, &vs).unwrap();
    for (i, &v) in vs.iter().enumerate() {
        let mag = 20.0
            * (2.0 * (1.0 + (v / 20.0).powi(2)).sqrt() / (1.0 + (v / wcg).powi(2)).sqrt()).log10();
        let ph = -((v / 20.0).atan() + (v / wcg).atan()).to_degrees();
        assert!((b.mag_db[i] - mag).abs() < 1e-9, "v = {v}: {} dB vs {mag}", b.mag_db[i]);
        assert!((b.phase_deg[i] - ph).abs() < 1e-9, "v = {v}: {}° vs {ph}", b.phase_deg[i]);
    }
    // At the corner v = wc the magnitude is 3.01 dB below the DC gain's 6.02 dB (plus the
    // zero's 0.011 dB).
    assert!((b.mag_db[1] - (20.0 * 2f64.log10() - 10.0 * 2f64.log10())).abs() < 0.02);
}

#[test]
fn exam_p1_bandwidth() {
    // Golden 001.P1.bandwidth: G_dr(z) = (1 - a)/(z - a), a = e^{-BW T}, BW = 628.3185307 rad/s,
    // T = 0.2 ms: the half-power (1/sqrt 2) frequency is 629.1470017 rad/s (the seed: "628 rad/s,
    // about 100 Hz").
    let a = (-628.3185307f64 * 0.0002).exp();
    let g = Tf::new(Poly::constant(1.0 - a), Poly::from_descending([1.0, -a]), Z::new(0.0002));
    let bw = bandwidth_half_power(&g, MarginOptions::default()).unwrap().unwrap();
    assert!(close(bw, 629.1470017, 1e-6));
    // The -3 dB one (MATLAB's and python-control's) is below it: |G|^2 = 10^(-0.3) where
    // cos(wT) = 1 - (10^(0.3) - 1)(1 - a)^2/(2a) (from |e^{jwT} - a|^2 = 1 - 2a cos(wT) + a^2).
    let bw = bandwidth(&g, MarginOptions::default()).unwrap().unwrap();
    let c = 1.0 - (10f64.powf(0.3) - 1.0) * (1.0 - a).powi(2) / (2.0 * a);
    assert!(close(bw, c.acos() / 0.0002, 1e-9), "{bw}");
}

#[test]
fn root_locus_break_points_and_their_gains_are_exact_surds() {
    // 1 + K z/(z^2 - 1.6z + 0.6): dK/dz = 0 at z^2 = 0.6, z = ±sqrt(15)/5, and
    // K = 1.6 - z - 0.6/z there = (8 ∓ 2 sqrt(15))/5 = 1.6 ∓ 2 sqrt(15)/5
    // (worked by hand, printed as the roots' a + b sqrt(d)); the
    // unit-circle crossing at z = -1 has K = (1 + 1.6 + 0.6)/1 = 16/5.
    let l = Tf::<Z, Q>::parse("z/(z^2 - 1.6z + 0.6)", Z::new(1.0)).unwrap();
    let rl = root_locus(&l).unwrap();
    let pts: Vec<(String, String)> = rl
        .breakpoints
        .iter()
        .map(|b| {
            (
                b.at.algebraic.as_ref().unwrap().to_string(),
                b.at.gain_algebraic.as_ref().unwrap().to_string(),
            )
        })
        .collect();
    assert_eq!(
        pts,
        [
            ("-sqrt(15)/5".to_string(), "1.6 + 2 sqrt(15)/5".to_string()),
            ("sqrt(15)/5".to_string(), "1.6 - 2 sqrt(15)/5".to_string())
        ]
    );
    let k = rl.breakpoints[1].at.gain_algebraic.as_ref().unwrap().to_f64();
    assert!((k - (8.0 - 2.0 * 15f64.sqrt()) / 5.0).abs() < 1e-15);
    assert_eq!(rl.crossings[0].gain.as_exact().unwrap(), &Q::new(16.into(), 5.into()));
}

#[test]
fn root_locus_gains_are_exact_at_any_degree() {
    // Values from benches/peers/rlocus_exact_sympy.py (SymPy resultants and
    // minimal polynomials, 50-digit checks).
    // L = (z + 1/2)/((z - 1)(z - 2/5)(z + 1/5)): the break point 0.7121888...
    // is a root of a cubic, and K there has the minimal polynomial
    // 250000K^3 + 1096875K^2 + 97200K - 11664, K = 0.0676144433833560992731...
    // The locus leaves the unit circle at K = 0.4347331922020551983986...,
    // the positive root of 625K^2 + 4200K - 1944, (-84 + 30 sqrt(10))/25.
    let l = Tf::<Z, Q>::parse("(z + 1/2)/((z - 1)(z - 2/5)(z + 1/5))", Z::new(1.0)).unwrap();
    let rl = root_locus(&l).unwrap();
    let bp =
        rl.breakpoints.iter().find(|b| (b.at.point.re - 0.712_188_808_584_721_6).abs() < 1e-12);
    let k = bp.unwrap().at.gain_algebraic.clone().unwrap();
    let AlgNum::Root { poly, .. } = &k else { panic!("an irrational gain") };
    let want: Poly<Q> = "250000z^3 + 1096875z^2 + 97200z - 11664".parse().unwrap();
    assert_eq!(poly.coeffs(), want.coeffs());
    assert!((k.to_f64() - 0.067_614_443_383_356_1).abs() < 1e-17);
    let c = &rl.crossings[0];
    // (-84 + 30 sqrt(10))/25 = -3.36 + 6 sqrt(10)/5.
    assert_eq!(c.gain_algebraic.as_ref().unwrap().to_string(), "-3.36 + 6 sqrt(10)/5");
    assert!((c.gain.to_f64() - 0.434_733_192_202_055_2).abs() < 1e-16);
    // Stable for 0 < K < K_crit (the pole at z = 1 moves inside), decided at
    // rational gains strictly inside each interval.
    assert_eq!(rl.stable_gains.len(), 1);
    assert_eq!(rl.stable_gains[0].0.as_exact(), Some(&Q::from_integer(0.into())));
    let hi = rl.stable_gains[0].1.as_ref().unwrap().to_f64();
    assert!((hi - 0.434_733_192_202_055_2).abs() < 1e-16);

    // L = 1/(z(z - 1/2)(z - 4/5)(z + 3/10)): two crossings, the two roots of
    // 100K^2 - 225K + 69 (0.36630045472532409062... and 1.88369954527467590937...),
    // (45 ∓ sqrt(921))/40; stable below the first only.
    let l = Tf::<Z, Q>::parse("1/(z(z - 1/2)(z - 4/5)(z + 3/10))", Z::new(1.0)).unwrap();
    let rl = root_locus(&l).unwrap();
    let mut gains: Vec<String> =
        rl.crossings.iter().map(|c| c.gain_algebraic.as_ref().unwrap().to_string()).collect();
    gains.dedup();
    // (45 ∓ sqrt(921))/40 = 1.125 ∓ sqrt(921)/40.
    assert_eq!(gains, ["1.125 - sqrt(921)/40", "1.125 + sqrt(921)/40"]);
    assert_eq!(rl.stable_gains.len(), 1);
    let hi = rl.stable_gains[0].1.as_ref().unwrap().to_f64();
    assert!((hi - 0.366_300_454_725_324_1).abs() < 1e-16);
    // Its break points ±0.4272... about 0.25 have the rational gain 9/625 =
    // 0.0144 (SymPy), a finite decimal.
    let rational: Vec<String> = rl
        .breakpoints
        .iter()
        .filter_map(|b| b.at.gain_algebraic.as_ref().map(ToString::to_string))
        .collect();
    assert!(rational.iter().filter(|g| g.as_str() == "0.0144").count() == 2, "{rational:?}");
}

#[test]
fn root_locus_crossing_points_are_exact_algebraic_numbers() {
    // Values from benches/peers/rlocus_crossings_sympy.py (SymPy: the roots of
    // D + K N of modulus 1 at each crossing gain, their minimal polynomials,
    // 30 digits). Each correctly rounded part must equal the f64 nearest to
    // SymPy's 30-digit value.
    let parts = |c: &LocusPoint| {
        let a = c.point_algebraic.as_ref().expect("an exact crossing point");
        (a.minimal_poly().unwrap(), a.to_c64(), a.to_string())
    };
    let f = |s: &str| s.parse::<f64>().unwrap();
    // L = 1/((z - 1)(z - 1/2)): K = 1/2, z = 3/4 ± j sqrt(7)/4, a root of x^2 - 3x/2 + 1.
    let l = Tf::<Z, Q>::parse("1/((z - 1)(z - 1/2))", Z::new(1.0)).unwrap();
    let rl = root_locus(&l).unwrap();
    let got: Vec<_> = rl.crossings.iter().map(parts).collect();
    assert_eq!(got.len(), 2);
    assert_eq!(got[0].2, "0.75 + (sqrt(7)/4)j");
    assert_eq!(got[1].2, "0.75 - (sqrt(7)/4)j");
    let want: Poly<Q> = "2z^2 - 3z + 2".parse().unwrap();
    assert_eq!(got[0].0.coeffs(), want.coeffs());
    assert_eq!(got[0].1.im.to_bits(), f("0.661437827766147647625403938410").to_bits());
    // L = 1/(z(z - 1/2)(z - 4/5)(z + 3/10)): four points, all roots of
    // x^4 - x^3/2 - 6x^2/25 - x/2 + 1 (primitive: 50x^4 - 25x^3 - 12x^2 - 25x + 50).
    let l = Tf::<Z, Q>::parse("1/(z(z - 1/2)(z - 4/5)(z + 3/10))", Z::new(1.0)).unwrap();
    let rl = root_locus(&l).unwrap();
    let got: Vec<_> = rl.crossings.iter().map(parts).collect();
    let want: Poly<Q> = "50z^4 - 25z^3 - 12z^2 - 25z + 50".parse().unwrap();
    assert!(got.iter().all(|g| g.0.coeffs() == want.coeffs()), "{got:?}");
    let values: Vec<(u64, u64)> =
        got.iter().map(|g| (g.1.re.to_bits(), g.1.im.to_bits())).collect();
    let (a, b) = (f("0.883699545274675909371049606212"), f("0.468054605448265002601882408452"));
    let (c, d) = (f("-0.633699545274675909371049606212"), f("0.773579269576601940977229447455"));
    let bits = |x: f64, y: f64| (x.to_bits(), y.to_bits());
    assert_eq!(values, [bits(a, b), bits(a, -b), bits(c, d), bits(c, -d)]);
    assert!(got[0].2.starts_with("root of 50x^4 - 25x^3 - 12x^2 - 25x + 50 in"), "{}", got[0].2);
    // L = (z + 1/2)/((z - 1)(z - 2/5)(z + 1/5)): the pair at K = (-84 + 30 sqrt(10))/25,
    // roots of x^4 + 4x^3/5 - 36x^2/25 + 4x/5 + 1.
    let l = Tf::<Z, Q>::parse("(z + 1/2)/((z - 1)(z - 2/5)(z + 1/5))", Z::new(1.0)).unwrap();
    let rl = root_locus(&l).unwrap();
    let got: Vec<_> = rl.crossings.iter().map(parts).collect();
    let want: Poly<Q> = "25z^4 + 20z^3 - 36z^2 + 20z + 25".parse().unwrap();
    assert_eq!(got.len(), 2);
    assert!(got.iter().all(|g| g.0.coeffs() == want.coeffs()), "{got:?}");
    let (a, b) = (f("0.748683298050513799599668063330"), f("0.662927838622127498779757534178"));
    let bits = [got[0].1.re.to_bits(), got[0].1.im.to_bits(), got[1].1.im.to_bits()];
    assert_eq!(bits, [a.to_bits(), b.to_bits(), (-b).to_bits()]);
    // The point z = -1 of Example 4.6.2 (exact 0.368) is the rational -1.
    let l = Tf::<Z, Q>::parse("z/((z - 1)(z - 0.368))", Z::new(1.0)).unwrap();
    let rl = root_locus(&l).unwrap();
    assert_eq!(rl.crossings[0].point_algebraic.as_ref().unwrap().to_string(), "-1");
    // Inexact input names no point.
    let rl = root_locus(&l.to_f64()).unwrap();
    assert!(rl.crossings[0].point_algebraic.is_none());
}
