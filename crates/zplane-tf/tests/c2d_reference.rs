//! Agreement with an independent computation: 33 continuous systems (orders
//! 1–8: real, repeated and complex poles, integrators, lightly damped, stiff,
//! unstable, non-minimum phase, biproper) converted by every method, against
//! `benches/peers/data/c2d_reference.json`, written by
//! `benches/peers/c2d_reference.py`:
//!
//! * `mp`: 40-digit mpmath (augmented matrix exponential of a canonical
//!   realization read back by Faddeev–LeVerrier; exact bilinear substitution;
//!   matching from the exact factors): the reference;
//! * `scipy`: `scipy.signal.cont2discrete` (zoh, foh, bilinear, impulse / T)
//!   and `control.sample_system` (prewarped tustin), with their own error
//!   against `mp` recorded as `rel_err_vs_mp`.
//!
//! Tolerance: every coefficient within `1e-9` of the 40-digit reference,
//! numerators relative to their largest coefficient, monic denominators
//! absolutely; against scipy within its own recorded error (+1 %) plus `1e-9`.

use serde_json::Value;
use zplane_poly::Poly;
use zplane_tf::c2d::{C2dMethod, C2dOptions, Zpk, c2d_parts, c2d_zpk, c2d_zpk_parts};

const DATA: &str = include_str!("../../../benches/peers/data/c2d_reference.json");
const TOL: f64 = 1e-9;

fn list(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

/// max over coefficients of the error, numerator relative to its largest
/// coefficient, denominator absolute; infinite when the degrees differ.
fn error(num: &Poly<f64>, den: &Poly<f64>, want: &Value) -> f64 {
    let (wn, wd) = (list(&want["num"]), list(&want["den"]));
    let (gn, gd) = (num.to_descending(), den.to_descending());
    if gn.len() != wn.len() || gd.len() != wd.len() {
        return f64::INFINITY;
    }
    let scale = wn.iter().fold(0.0f64, |m, x| m.max(x.abs())).max(f64::MIN_POSITIVE);
    let en = gn.iter().zip(&wn).map(|(a, b)| (a - b).abs() / scale).fold(0.0, f64::max);
    let ed = gd.iter().zip(&wd).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    en.max(ed)
}

#[test]
fn every_method_agrees_with_the_40_digit_reference_and_with_scipy() {
    let data: Value = serde_json::from_str(DATA).unwrap();
    let systems = data["systems"].as_array().unwrap();
    assert!(systems.len() >= 30);
    let mut checked = 0;
    let mut worst = (0.0f64, String::new());
    for sys in systems {
        let name = sys["name"].as_str().unwrap();
        let t = sys["T"].as_f64().unwrap();
        let num = Poly::from_descending(list(&sys["num"]));
        let den = Poly::from_descending(list(&sys["den"]));
        for (key, want) in sys["mp"].as_object().unwrap() {
            let (method, prewarp) = match key.as_str() {
                "tustin_prewarp" => (C2dMethod::Tustin, want["w"].as_f64()),
                k => (k.parse::<C2dMethod>().unwrap(), None),
            };
            let opts = C2dOptions { method, prewarp, ..Default::default() };
            let (n, d) = c2d_parts(&num, &den, t, &opts).unwrap();
            let e = error(&n, &d, want);
            assert!(
                e <= TOL,
                "{name} {key}: error {e:e}\n got {:?} / {:?}\n want {want}",
                n.to_descending(),
                d.to_descending()
            );
            if e > worst.0 {
                worst = (e, format!("{name} {key}"));
            }
            if let Some(sp) = sys["scipy"].get(key).filter(|v| !v.is_null()) {
                let sp_err = sp["rel_err_vs_mp"].as_f64().unwrap_or(f64::INFINITY);
                if sp_err.is_finite() {
                    let e2 = error(&n, &d, sp);
                    assert!(
                        e2 <= 1.01 * sp_err + TOL,
                        "{name} {key}: differs from scipy by {e2:e} (scipy's own error {sp_err:e})"
                    );
                }
            }
            checked += 1;
        }
    }
    // 33 systems × 5 or 6 methods.
    assert!(checked >= 150, "{checked}");
    eprintln!("worst error against the 40-digit reference: {:e} ({})", worst.0, worst.1);
}

#[test]
fn factored_zoh_agrees_with_the_40_digit_reference() {
    // c2d_zpk and c2d_zpk_parts take the zoh numerator from the chain
    // realization (every coefficient to relative accuracy), a route apart
    // from c2d_parts': the same table, the same tolerance, compared as
    // polynomials (c2d_zpk's zeros multiplied back out).
    let data: Value = serde_json::from_str(DATA).unwrap();
    let opts = C2dOptions::default();
    let mut checked = 0;
    for sys in data["systems"].as_array().unwrap() {
        let name = sys["name"].as_str().unwrap();
        let t = sys["T"].as_f64().unwrap();
        let num = Poly::from_descending(list(&sys["num"]));
        let den = Poly::from_descending(list(&sys["den"]));
        let Some(want) = sys["mp"].get("zoh") else { continue };
        let g = Zpk::from_polys(&num, &den).unwrap();
        let (n, poles) = c2d_zpk_parts(&g, t, &opts).unwrap();
        let d = Zpk::new(vec![], poles, 1.0).den();
        let e = error(&n, &d, want);
        assert!(e <= TOL, "{name} c2d_zpk_parts: error {e:e}\n got {:?}", n.to_descending());
        let gz = c2d_zpk(&g, t, &opts).unwrap();
        let e = error(&gz.num(), &gz.den(), want);
        assert!(e <= TOL, "{name} c2d_zpk: error {e:e}\n got {:?}", gz.num().to_descending());
        checked += 1;
    }
    assert!(checked >= 30, "{checked}");
}
