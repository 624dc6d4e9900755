//! Agreement with an independent computation: step responses, frequency
//! responses, margins and step figures of merit of 24 systems against
//! scipy.signal (dlsim, freqz) and python-control (stability_margins,
//! step_info), produced by benches/peers/analysis_reference.py and committed
//! as data (no Python at test time).

use serde_json::Value;
use zplane_poly::Poly;
use zplane_tf::analysis::{
    MarginOptions, StepInfoOptions, freq_response, margins, step, step_info_of,
};
use zplane_tf::{Tf, Z};

const DATA: &str = include_str!("../../../benches/peers/data/analysis_reference.json");

fn floats(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

fn systems() -> Vec<(String, Tf<Z, f64>, Value)> {
    let doc: Value = serde_json::from_str(DATA).unwrap();
    doc["systems"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            let g = Tf::new(
                Poly::from_descending(floats(&s["num"])),
                Poly::from_descending(floats(&s["den"])),
                Z::new(s["T"].as_f64().unwrap()),
            );
            (s["name"].as_str().unwrap().to_string(), g, s.clone())
        })
        .collect()
}

#[test]
fn there_are_at_least_twenty_systems() {
    assert!(systems().len() >= 20);
}

#[test]
fn step_responses_agree_with_scipy_dlsim() {
    for (name, g, s) in systems() {
        let want = floats(&s["step"]);
        let got = step(&g, want.len()).unwrap();
        let scale = want.iter().fold(1.0f64, |m, v| m.max(v.abs()));
        for (k, (a, b)) in got.iter().zip(&want).enumerate() {
            assert!((a - b).abs() <= 1e-10 * scale, "{name} k = {k}: {a} vs {b}");
        }
    }
}

#[test]
fn frequency_responses_agree_with_scipy_freqz() {
    for (name, g, s) in systems() {
        let w = floats(&s["w"]);
        let (re, im) = (floats(&s["re"]), floats(&s["im"]));
        for (i, h) in freq_response(&g, &w).unwrap().iter().enumerate() {
            let d = ((h.re - re[i]).powi(2) + (h.im - im[i]).powi(2)).sqrt();
            assert!(
                d <= 1e-10 * h.norm().max(1e-3),
                "{name} w = {}: {h} vs {} {}",
                w[i],
                re[i],
                im[i]
            );
        }
    }
}

fn opt(v: &Value) -> Option<f64> {
    v.as_f64()
}

#[test]
fn margins_agree_with_python_control() {
    let mut compared = 0;
    for (name, g, s) in systems() {
        let t = g.sample_period().value();
        let wn = std::f64::consts::PI / t;
        let m = margins(&g, MarginOptions::default()).unwrap();
        let r = &s["margins"];
        // python-control misses a phase crossover sitting exactly at the Nyquist frequency
        // (G(-1) real negative, Example 4.6.2's critical point); it reports none there.
        match (
            opt(&r["gain_margin_db"]),
            opt(&r["phase_crossover"]),
            m.gain_margin_db,
            m.phase_crossover,
        ) {
            (Some(gm), Some(wpc), Some(ours), Some(w)) if wpc > 1e-3 * wn => {
                assert!((gm - ours).abs() < 1e-6 * gm.abs().max(1.0), "{name}: gm {ours} vs {gm}");
                assert!((wpc - w).abs() < 1e-6 * wpc, "{name}: wpc {w} vs {wpc}");
                compared += 1;
            }
            (None, _, Some(_), Some(w)) => assert!((w - wn).abs() < 1e-9 * wn, "{name}: gm at {w}"),
            (None, _, None, _) => {}
            (Some(_), Some(wpc), _, _) if wpc <= 1e-3 * wn => {} // a crossing at ω = 0: degenerate
            other => panic!("{name}: gain margins differ: {other:?}"),
        }
        match (
            opt(&r["phase_margin_deg"]),
            opt(&r["gain_crossover"]),
            m.phase_margin_deg,
            m.gain_crossover,
        ) {
            (Some(pm), Some(wgc), Some(ours), Some(w)) if wgc > 1e-3 * wn => {
                assert!((pm - ours).abs() < 1e-6 * pm.abs().max(1.0), "{name}: pm {ours} vs {pm}");
                assert!((wgc - w).abs() < 1e-6 * wgc, "{name}: wgc {w} vs {wgc}");
                compared += 1;
            }
            (None, _, None, _) => {}
            // |G(1)| = 1 exactly: python-control reports a crossing at ω ≈ 0, the grid starts above it.
            (Some(_), Some(wgc), _, _) if wgc <= 1e-3 * wn => {}
            other => panic!("{name}: phase margins differ: {other:?}"),
        }
    }
    assert!(compared >= 15, "only {compared} margins compared");
}

#[test]
fn step_figures_agree_with_python_control_step_info() {
    let mut compared = 0;
    for (name, g, s) in systems() {
        let Some(info) = s.get("step_info") else { continue };
        let t = g.sample_period().value();
        let yinf = info["steady_state"].as_f64().unwrap();
        let y = step(&g, 2000).unwrap();
        let ours = step_info_of(&y, yinf, t, StepInfoOptions::default());
        let want_os = info["overshoot"].as_f64().unwrap();
        assert!(
            (ours.overshoot - want_os).abs() < 1e-6 * want_os.max(1.0),
            "{name}: overshoot {} vs {want_os}",
            ours.overshoot
        );
        let ts = info["settling_time"].as_f64().unwrap();
        assert!(
            (ours.settling_time().unwrap() - ts).abs() < 1e-9 * ts.max(1.0),
            "{name}: settling {:?} vs {ts}",
            ours.settling_time()
        );
        // Rise time: a sample landing exactly on the 10 % or 90 % level (1 - 0.9^1 = 0.1) is
        // decided by the last bit of the simulation, so one sample of difference is allowed.
        let tr = info["rise_time"].as_f64().unwrap();
        assert!(
            (ours.rise_time().unwrap() - tr).abs() <= t * (1.0 + 1e-9),
            "{name}: rise {:?} vs {tr}",
            ours.rise_time()
        );
        compared += 1;
    }
    assert!(compared >= 15, "only {compared} compared");
}
