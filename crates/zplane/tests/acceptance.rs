//! The acceptance program of the facade: textbook examples 4.3.4, 4.5.5,
//! 4.6.2 and 4.7.1 and the motor project's problem A-2, each in at most three
//! statements against `zplane::prelude::*` alone (the assertions aside).
//!
//! Every expected number is a record of the golden file
//! `shared/golden/seed-golden.json` (key named at each assertion); the
//! golden values were computed independently of this library (SymPy/mpmath,
//! closed forms in the file's "Exact / closed form" field).

use zplane::prelude::*;

/// `|a - b| <= rel |b|`, the golden file's tolerance rule.
fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

/// Example 4.3.4: `G = 1/(s + 1)` and `H = 1/s` behind ideal samplers,
/// `Y(z)/U(z) = G(z)/(1 + G(z)H(z))`, `T = 0.1`.
#[test]
fn example_4_3_4_sampled_loop() -> Result<(), zplane::Error> {
    let imp = C2dOptions { method: C2dMethod::Impulse, ..Default::default() };
    let (g, h) = (c2d(&"1/(s + 1)".parse()?, 0.1, &imp)?, c2d(&"1/s".parse()?, 0.1, &imp)?);
    let y = feedback(&g, &h, Sign::Negative)?;

    // Golden 002.4.3.4: num [0.5, -0.5, 0], den [1, -0.952418709, 0.452418709] (rel 1e-6).
    let (num, den) = (y.num().to_descending(), y.den().to_descending());
    assert_eq!(num.len(), 3);
    assert_eq!(den.len(), 3);
    for (a, b) in num.iter().zip([0.5, -0.5, 0.0]) {
        assert!((a - b).abs() <= 1e-6 * 0.5, "num {num:?}");
    }
    for (a, b) in den.iter().zip([1.0, -0.952418709, 0.452418709]) {
        assert!(close(*a, b, 1e-6), "den {den:?}");
    }
    Ok(())
}

/// Example 4.5.5: `1 + K z/((z - 1)(z - 0.4)) = 0`, that is
/// `z^2 + (K - 1.4)z + 0.4`, by Jury's test; and the roots at `K = 2`.
#[test]
fn example_4_5_5_jury_region() -> Result<(), zplane::Error> {
    let region = jury(&parse_poly_sym("z^2 + (K - 1.4)z + 0.4", &["K"])?)?.region()?;
    let roots = "z^2 + 0.6z + 0.4".parse::<Poly<Q>>()?.roots()?;

    // Golden 002.4.5.5.jury: K in ]0, 2.8[ (rel 0: exact).
    assert_eq!(region.to_string(), "0 < K < 2.8");
    for (k, inside) in [("0", false), ("0.001", true), ("2.799", true), ("2.8", false)] {
        assert_eq!(region.contains(&q(k)?), inside, "K = {k}");
    }
    // Golden 002.4.5.5.roots: -0.3 ± 0.5567764363j, |z| = 0.632455532 (rel 1e-6).
    assert_eq!(roots.len(), 2);
    for r in &roots {
        assert!(close(r.value.re, -0.3, 1e-6));
        assert!(close(r.value.im.abs(), 0.5567764363, 1e-6));
        assert!(close(r.value.norm(), 0.632455532, 1e-6));
    }
    Ok(())
}

/// Example 4.6.2: `G(s) = k/(s(s + 2))` sampled without a hold at
/// `T = 0.5 s`, so `L(z) = 0.316 z/((z - 1)(z - 0.368))`; the gain where the
/// locus leaves the unit circle at `z = -1`.
#[test]
fn example_4_6_2_critical_gain() -> Result<(), zplane::Error> {
    let imp = C2dOptions { method: C2dMethod::Impulse, ..Default::default() };
    let rl = root_locus(&c2d(&"1/(s (s + 2))".parse()?, 0.5, &imp)?)?;
    let rounded = root_locus(&Tf::<Z, Q>::parse("z/((z - 1)(z - 0.368))", Z::new(0.5))?)?;

    // Golden 002.4.6.2.crossing: k_crit = 4 coth(1/2) = 8.655813655 (rel 1e-6)
    // from the exact e^{-1}; K_crit = 2.736 exactly with the seed's 0.368.
    let k = rl.critical_gain().expect("the locus crosses the unit circle").to_f64();
    assert!(close(k, 8.655813655, 1e-6), "k = {k}");
    assert_eq!(rounded.critical_gain().expect("a crossing").to_string(), "2.736");
    // Golden 002.4.6.2.breakpoints: z = ±0.6066300355 with 0.368 (rel 1e-6).
    let mut b: Vec<f64> = rounded.breakpoints.iter().map(|b| b.at.point.re).collect();
    b.sort_by(f64::total_cmp);
    assert_eq!(b.len(), 2);
    assert!(close(b[0], -0.6066300355, 1e-6) && close(b[1], 0.6066300355, 1e-6), "{b:?}");
    Ok(())
}

/// Example 4.7.1: `2/(s + 1)` behind a zero-order hold, `T = 0.1`, and its
/// w-plane image under `z = (1 + 0.05w)/(1 - 0.05w)` (Tustin, `2/T = 20`).
#[test]
fn example_4_7_1_w_plane() -> Result<(), zplane::Error> {
    let g = c2d(&"2/(s + 1)".parse()?, 0.1, &C2dOptions::default())?;
    let gw = g.to_w_tustin();

    // Golden 002.4.7.1.Gz: [gain, pole] = [0.1903251639, 0.904837418] (rel 1e-6).
    assert_eq!((g.num().degree(), g.den().degree()), (Some(0), Some(1)));
    assert!(close(g.num().coeff(0), 0.1903251639, 1e-6));
    assert!(close(-g.den().coeff(0), 0.904837418, 1e-6));
    // Golden 002.4.7.1.Gw: Kdc = 2, pole at w = -wc = -0.9991674992 (rel 1e-6),
    // zero at w = 20.
    let (p, z) = (gw.poles()?, gw.zeros()?);
    assert_eq!((p.len(), z.len()), (1, 1));
    assert!(close(p[0].value.re, -0.9991674992, 1e-6) && p[0].value.im == 0.0);
    assert!(close(z[0].value.re, 20.0, 1e-6));
    assert!(close(gw.dc_gain().expect("finite at w = 0"), 2.0, 1e-6));
    Ok(())
}

/// Motor problem A-2: a zero-order hold in front of the RL circuit
/// `1/(L_p s + R_p)`, `R_p = 2.6 Ω`, `L_p = 4.3 mH`, `T = 0.2 ms`:
/// `NSD(z) = b z^-1/(1 - a z^-1)`.
#[test]
fn motor_a2_rl_circuit() -> Result<(), zplane::Error> {
    let nsd = c2d(&"1/(0.0043s + 2.6)".parse()?, 0.0002, &C2dOptions::default())?;

    // Golden 000.A2.NSD: {b: 0.04380931613, a: 0.8860957781} (rel 1e-6).
    assert_eq!((nsd.num().degree(), nsd.den().degree()), (Some(0), Some(1)));
    assert!(close(nsd.num().coeff(0), 0.04380931613, 1e-6));
    assert!(close(-nsd.den().coeff(0), 0.8860957781, 1e-6));
    // The same from the motor's own parameters (golden inputs of 000.A2.*).
    let m = DcMotor::default();
    assert_eq!(
        (m.rp.to_string(), m.lp.to_string(), m.t.to_string()),
        ("13/5".into(), "43/10000".into(), "1/5000".into())
    );
    Ok(())
}
