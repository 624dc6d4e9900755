//! Problems 6 and 7 of section 4.9 of the textbook chapter: the range of the
//! gain K for which the loop is stable, by the three tables, over the known
//! constants `e^{-aT}` of the pulse transfer functions.
//!
//! The independent values are `benches/peers/problems_4_9_scipy.py`
//! (`benches/peers/data/problems_4_9.json`): the critical gains
//! `2(1 + p)/(1 - p)`, `p = e^{-0.001}` (problem 6: Jury's `P(-1) > 0`, by
//! hand) and `(1 - p)/(1 - p - Tp)`, `p = e^{-0.1}` (problem 7: Jury's
//! `|a_0| < a_2`, by hand), in mpmath at 30 digits.

use serde_json::Value;
use zplane_stability::{jury, raible, routh_z};
use zplane_sym::parse_poly_sym;

const DATA: &str = include_str!("../../../benches/peers/data/problems_4_9.json");

fn critical_gain(problem: &str) -> f64 {
    let d: Value = serde_json::from_str(DATA).unwrap();
    d[problem]["critical_gain"].as_f64().unwrap()
}

/// The region in K of `p` by Jury, Raible and Routh: one interval
/// `0 < K < kc`, its upper end within `tol` of `kc` (relative).
fn check_region(p: &str, kc: f64, tol: f64) {
    let p = parse_poly_sym(p, &["K"]).unwrap();
    for region in [
        jury(&p).unwrap().region().unwrap(),
        raible(&p).unwrap().region().unwrap(),
        routh_z(&p).unwrap().region().unwrap(),
    ] {
        assert_eq!(region.intervals.len(), 1, "{region}");
        let iv = &region.intervals[0];
        assert_eq!(iv.lo.value().map(|v| v.to_f64()), Some(0.0), "{region}");
        let hi = iv.hi.value().unwrap().to_f64();
        assert!((hi - kc).abs() <= tol * kc, "{region}: {hi} vs {kc}");
    }
}

#[test]
fn problem_6_range_of_k() {
    // (z - 1)(z - p) + K(1 - p)z with p = e^{-aT}, a = 0.1, T = 0.01.
    check_region("(z - 1)(z - exp(-0.001)) + K z (1 - exp(-0.001))", critical_gain("p6"), 1e-14);
}

#[test]
fn problem_7_range_of_k() {
    // (z - 1)(z - p) + K((T - 1 + p)z + (1 - p - Tp)), p = e^{-T}, T = 0.1.
    check_region(
        "(z - 1)(z - exp(-0.1)) + K((exp(-0.1) - 0.9)z + 1 - 1.1 exp(-0.1))",
        critical_gain("p7"),
        1e-14,
    );
}
