//! Problems 4, 6, 7 and 8 of section 4.9 of the textbook chapter, worked
//! with library calls: the sampling period, the pulse transfer function by
//! the zero-order hold (exact, with the `e^{pT}` atoms), the closed loop and
//! its step response, the root locus, the Bode margins (the ranges of K by
//! the stability tables are in zplane-stability's `problems_4_9` tests).
//!
//! The independent computation is `benches/peers/problems_4_9_scipy.py`
//! (`benches/peers/data/problems_4_9.json`): scipy's `cont2discrete` and
//! `dlsim`, python-control's `margin` and `frequency_response`, and the
//! closed forms of the critical gains and break points (worked by hand in
//! the script's docstring) evaluated in mpmath at 30 digits.

use serde_json::Value;
use zplane_poly::{Poly, Q};
use zplane_sym::{RatFn, parse_ratio_sym};
use zplane_tf::analysis::invz::{inverse_z, step_transform};
use zplane_tf::analysis::rlocus::{BreakKind, root_locus};
use zplane_tf::analysis::{MarginOptions, bode, margins, step};
use zplane_tf::c2d::{C2dOptions, c2d_exact};
use zplane_tf::period::{PeriodOptions, choose_period_exact};
use zplane_tf::{S, Sign, Tf, Z, feedback};

const DATA: &str = include_str!("../../../benches/peers/data/problems_4_9.json");

fn data() -> Value {
    serde_json::from_str(DATA).unwrap()
}

fn list(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

/// The descending f64 coefficients of `p` (known constants evaluated)
/// against the script's: its mpmath closed form (`key_closed_form`) within
/// two units in the last place of the largest, and scipy's `cont2discrete`
/// (`key`, rounding errors of a matrix exponential) within 1e-13.
fn coeffs_close(p: &Poly<RatFn>, d: &Value, key: &str) {
    let got: Vec<f64> = p.to_f64_lossy().to_descending();
    for (k, tol) in [(format!("{key}_closed_form"), 4.5e-16), (key.to_string(), 1e-13)] {
        let want = list(&d[&k]);
        assert_eq!(got.len(), want.len(), "{p}: {got:?} vs {k} {want:?}");
        let scale = want.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        for (g, w) in got.iter().zip(&want) {
            assert!((g - w).abs() <= tol * scale, "{p}: {got:?} vs {k} {want:?}");
        }
    }
}

trait Lossy {
    fn to_f64_lossy(&self) -> Poly<f64>;
}

impl Lossy for Poly<RatFn> {
    fn to_f64_lossy(&self) -> Poly<f64> {
        use zplane_poly::ToComplex;
        self.map(|c: &RatFn| c.to_complex().re)
    }
}

/// The sampling period of `g` by the chapter's rule, exactly, and `G(z)` by
/// the zero-order hold at that period.
fn period_and_zoh(g: &str) -> (Q, Q, Tf<Z, RatFn>) {
    let g = Tf::<S, Q>::parse(g, S).unwrap();
    let (tau, t) = choose_period_exact(&g, &PeriodOptions::default()).unwrap().unwrap();
    let gz = c2d_exact(&g, &t, &C2dOptions::default()).unwrap();
    (tau, t, gz)
}

fn q(s: &str) -> Q {
    let (n, d) = s.split_once('/').unwrap_or((s, "1"));
    Q::new(n.parse().unwrap(), d.parse().unwrap())
}

#[test]
fn problem_4_closed_loop_step_against_scipy() {
    let d = &data()["p4"];
    let (tau, t, gz) = period_and_zoh("10/((s + 1)(s + 10))");
    assert_eq!((tau, t.clone()), (q("1"), q("1/10")));
    assert_eq!(zplane_poly::coeff::q_to_f64(&t).to_bits(), d["T"].as_f64().unwrap().to_bits());
    coeffs_close(gz.num(), d, "G_num");
    coeffs_close(gz.den(), d, "G_den");
    let one = Tf::try_new(Poly::one(), Poly::one(), gz.domain().clone()).unwrap();
    let cl = feedback(&gz, &one, Sign::Negative).unwrap();
    // The closed loop G/(1 + G): the same numerator over den + num.
    assert_eq!(cl.num(), gz.num());
    assert_eq!(cl.den(), &(gz.den() + gz.num()));
    let scipy = list(&d["closed_den"]);
    for (g, w) in cl.den().to_f64_lossy().to_descending().iter().zip(&scipy) {
        assert!((g - w).abs() < 1e-13, "{scipy:?}");
    }
    let want = list(&d["step"]);
    let y = step(&cl, want.len()).unwrap();
    for (k, (a, b)) in y.iter().zip(&want).enumerate() {
        assert!((a - b).abs() < 1e-14, "y({k}) = {a} vs scipy {b}");
    }
    // The closed form of the step response: the final value G_cl(1) = 1/2
    // (G(1) = 1, the DC gain of G(s)), and the closed-loop poles.
    let inv = inverse_z(&step_transform(&cl.to_f64()).unwrap()).unwrap();
    let poles: Vec<f64> =
        d["closed_poles"].as_array().unwrap().iter().map(|p| p[0].as_f64().unwrap()).collect();
    let text = inv.to_string();
    assert!(text.starts_with("y(k) = 0.5 - "), "{text}");
    for (k, w) in want.iter().enumerate() {
        assert!((inv.eval(k) - w).abs() < 1e-13, "closed form at k = {k}");
    }
    assert!((d["final"].as_f64().unwrap() - 0.5).abs() < 1e-15);
    let found = cl.poles().unwrap();
    for p in poles {
        assert!(found.iter().any(|r| (r.value.re - p).abs() < 1e-14 && r.value.im == 0.0), "{p}");
    }
}

#[test]
fn problem_6_range_of_k_and_locus_against_mpmath() {
    let d = &data()["p6"];
    // G(z) with a and T symbolic, then a = 0.1, T = 0.01 (aT = 1/1000).
    let r = parse_ratio_sym("z(1 - exp(-a T))/((z - 1)(z - exp(-a T)))", &["a", "T"]).unwrap();
    let at = |f: &RatFn| {
        f.subst_q(zplane_sym::Symbol::new("a"), &q("1/10"))
            .and_then(|f| f.subst_q(zplane_sym::Symbol::new("T"), &q("1/100")))
            .unwrap()
    };
    let g: Tf<Z, RatFn> = Tf::try_new(r.num.map(at), r.den.map(at), Z::new(0.01)).unwrap();
    assert_eq!(g.to_string(), "(1 - exp(-0.001))z/(z^2 - (exp(-0.001) + 1)z + exp(-0.001))");
    let kc = d["critical_gain"].as_f64().unwrap();
    // (b) The locus: break-away at sqrt(p), break-in at -sqrt(p), the circle
    // |z| = sqrt(p) between them, and the crossing at z = -1 for K = K_c.
    let rl = root_locus(&g).unwrap();
    let mut b = rl.breakpoints.clone();
    b.sort_by(|x, y| x.at.point.re.total_cmp(&y.at.point.re));
    assert_eq!((b[0].kind, b[1].kind), (BreakKind::BreakIn, BreakKind::BreakAway));
    assert!(rel(b[0].at.point.re, d["breakin"].as_f64().unwrap()) < 1e-14);
    assert!(rel(b[1].at.point.re, d["breakaway"].as_f64().unwrap()) < 1e-14);
    assert!(rel(b[0].at.gain.to_f64(), d["breakin_gain"].as_f64().unwrap()) < 1e-12);
    assert!(rel(b[1].at.gain.to_f64(), d["breakaway_gain"].as_f64().unwrap()) < 1e-8);
    assert_eq!(rl.crossings.len(), 1);
    assert_eq!(rl.crossings[0].exact, Some(q("-1")));
    assert!(rel(rl.crossings[0].gain.to_f64(), kc) < 1e-14);
    assert!(rel(rl.stable_gains[0].1.as_ref().unwrap().to_f64(), kc) < 1e-14);
}

#[test]
fn problem_7_zoh_and_locus_against_scipy() {
    let d = &data()["p7"];
    let (tau, t, gz) = period_and_zoh("1/(s(s + 1))");
    assert_eq!((tau, t), (q("1"), q("1/10")));
    // By hand: ((T - 1 + p)z + (1 - p - Tp))/((z - 1)(z - p)), p = e^{-T}.
    assert_eq!(
        gz.to_string(),
        "((exp(-0.1) - 0.9)z + 1 - 1.1 exp(-0.1))/(z^2 - (exp(-0.1) + 1)z + exp(-0.1))"
    );
    coeffs_close(gz.num(), d, "G_num");
    coeffs_close(gz.den(), d, "G_den");
    let rl = root_locus(&gz).unwrap();
    let kc = d["critical_gain"].as_f64().unwrap();
    assert!(rel(rl.critical_gain().unwrap().to_f64(), kc) < 1e-13);
    let theta = d["crossing_angle"].as_f64().unwrap();
    let c = rl.crossings.iter().find(|c| c.point.im > 0.0).unwrap();
    assert!((c.point.arg() - theta).abs() < 1e-13 && (c.point.norm() - 1.0).abs() < 1e-14);
    let mut b = rl.breakpoints.clone();
    b.sort_by(|x, y| x.at.point.re.total_cmp(&y.at.point.re));
    for (bp, (z, k)) in
        b.iter().zip(list(&d["breakpoints"]).into_iter().zip(list(&d["breakpoint_gains"])))
    {
        assert!(rel(bp.at.point.re, z) < 1e-13 && rel(bp.at.gain.to_f64(), k) < 1e-10, "{bp:?}");
    }
}

#[test]
fn problem_8_bode_margins_against_python_control() {
    let d = &data()["p8"];
    let (tau, t, gz) = period_and_zoh("10/(s(0.1s + 1))");
    assert_eq!((tau, t), (q("1/10"), q("1/100")));
    // K/(s(s + a)) with the hold is (K/a^2)((aT - 1 + p)z + (1 - p - aTp))/((z - 1)(z - p)),
    // p = e^{-aT}: with K = 100, a = 10, T = 0.01 it is problem 7's G(z)/K.
    let (_, _, g7) = period_and_zoh("1/(s(s + 1))");
    assert_eq!(gz.num(), g7.num());
    assert_eq!(gz.den(), g7.den());
    coeffs_close(gz.num(), &data()["p7"], "G_num");
    let scipy = list(&d["G_num"]);
    for (g, w) in gz.num().to_f64_lossy().to_descending().iter().zip(&scipy) {
        assert!((g - w).abs() < 1e-15, "{scipy:?}");
    }
    let m = margins(&gz, MarginOptions::default()).unwrap();
    let close = |a: Option<f64>, key: &str, tol: f64| {
        let b = d[key].as_f64().unwrap();
        assert!(rel(a.unwrap(), b) < tol, "{key}: {a:?} vs {b}");
    };
    // python-control falls back to a frequency grid (its warning), so its
    // margins are good to about 1e-9.
    close(m.gain_margin_db, "gain_margin_db", 1e-9);
    close(m.phase_crossover, "phase_crossover", 1e-9);
    close(m.phase_margin_deg, "phase_margin_deg", 1e-9);
    close(m.gain_crossover, "gain_crossover", 1e-9);
    // The margins of problem 8 are those of problem 7 scaled: G_8(s) is
    // G_7(s) with s/10 for s, so G_8(z) at T = 0.01 is G_7(z)/K at T = 0.1,
    // the gain margin is 20 log10 K_c and the phase crossover θ/T.
    let d7 = &data()["p7"];
    let kc = d7["critical_gain"].as_f64().unwrap();
    assert!((m.gain_margin_db.unwrap() - 20.0 * kc.log10()).abs() < 1e-12);
    let theta = d7["crossing_angle"].as_f64().unwrap();
    assert!(rel(m.phase_crossover.unwrap(), theta / 0.01) < 1e-12);
    let freqs = list(&d["freq"]);
    let b = bode(&gz, &freqs).unwrap();
    for (i, (mag, ph)) in list(&d["mag_db"]).into_iter().zip(list(&d["phase_deg"])).enumerate() {
        assert!((b.mag_db[i] - mag).abs() < 1e-9, "{}: {} vs {mag}", freqs[i], b.mag_db[i]);
        let dph = (b.phase_deg[i] - ph).rem_euclid(360.0);
        assert!(dph.min(360.0 - dph) < 1e-9, "{}: {} vs {ph}", freqs[i], b.phase_deg[i]);
    }
}
