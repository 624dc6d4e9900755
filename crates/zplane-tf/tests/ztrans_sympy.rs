//! The Z-transform table against SymPy: for 39 signals (steps, ramps, powers
//! of t, exponentials, sines and cosines with symbolic frequency and phase,
//! damped sinusoids, products, numeric and symbolic T), the series of
//! zplane's F(z) (long division) equals the samples f(kT), k = 0..49,
//! computed by SymPy in `benches/peers/data/ztrans_sympy.json`, written by
//! `benches/peers/ztrans_sympy.py`. The comparison is exact: both sides are
//! evaluated at two random rational points of the parameters and of the
//! atoms (exp atoms free, each cos/sin pair on the unit circle; see the
//! script), where SymPy evaluates f(kT) by de Moivre, independently of the
//! table. The inverse transform (`ZTransform::inverse`) of each result gives
//! the same 50 samples back, the oscillating ones through their complex pole
//! pairs.

use std::collections::HashMap;

use serde_json::Value;
use zplane_poly::Q;
use zplane_sym::{AtomFn, RatFn, Symbol, parse_ratfn};
use zplane_tf::analysis::power_series;
use zplane_tf::ztrans::ztrans;
use zplane_tf::{Tf, Z};

const DATA: &str = include_str!("../../../benches/peers/data/ztrans_sympy.json");
const NAMES: [&str; 5] = ["a", "b", "w", "T", "c"];

fn q(v: &Value) -> Q {
    v.as_str().unwrap().parse().unwrap()
}

fn point_values(p: &Value) -> HashMap<Symbol, Q> {
    let mut values = HashMap::new();
    for (name, v) in p["params"].as_object().unwrap() {
        values.insert(Symbol::new(name), q(v));
    }
    for atom in p["atoms"].as_array().unwrap() {
        let func = match atom["func"].as_str().unwrap() {
            "exp" => AtomFn::Exp,
            "sin" => AtomFn::Sin,
            "cos" => AtomFn::Cos,
            f => panic!("unknown function {f}"),
        };
        let arg = parse_ratfn(atom["arg"].as_str().unwrap(), &NAMES).unwrap();
        let a = RatFn::apply(func, arg);
        let [s] = a.symbols()[..] else { panic!("{a} is not one atom") };
        values.insert(s, q(&atom["value"]));
    }
    values
}

#[test]
fn ztrans_series_equals_sympy_samples() {
    let data: Value = serde_json::from_str(DATA).unwrap();
    let cases = data["cases"].as_array().unwrap();
    assert!(cases.len() >= 30);
    let t = Symbol::new("t");
    let mut inverted = 0;
    for case in cases {
        let signal = case["signal"].as_str().unwrap();
        let mut params: Vec<&str> = vec!["t", "T"];
        params.extend(case["params"].as_array().unwrap().iter().map(|p| p.as_str().unwrap()));
        let f = parse_ratfn(signal, &params).unwrap();
        let period = parse_ratfn(case["T"].as_str().unwrap(), &["T"]).unwrap();
        let zt = ztrans(&f, t, &period).unwrap_or_else(|e| panic!("{signal}: {e}"));
        // The exact symbolic series, first terms (the long division over
        // the parameters grows quickly; the 50 terms below divide at the
        // point, which commutes with it: the denominator is monic).
        let series = zt.samples(6);
        // Every result inverts, the oscillating factors as the table's pairs.
        inverted += 1;
        let inv = Some(zt.inverse().unwrap_or_else(|e| panic!("{signal}: {e}")));
        for p in case["points"].as_array().unwrap() {
            let values = point_values(p);
            let at = |c: &RatFn| c.eval_q(&values).unwrap_or_else(|e| panic!("{signal}: {c}: {e}"));
            let g = Tf::try_new(zt.num().map(at), zt.den().map(at), Z::new(0.1)).unwrap();
            let long = power_series(&g, 50).unwrap();
            for (k, want) in p["samples"].as_array().unwrap().iter().enumerate() {
                let want = q(want);
                assert_eq!(long[k], want, "{signal}: sample {k} of F(z) = {zt}");
                if let Some(c) = series.get(k) {
                    assert_eq!(at(c), want, "{signal}: symbolic sample {k} = {c}");
                }
                if let Some(inv) = &inv {
                    assert_eq!(inv.eval_q(k, &values).unwrap(), want, "{signal}: {inv} at k = {k}");
                }
            }
        }
    }
    // Every signal was inverted too.
    assert_eq!(inverted, cases.len());
}

/// Problem 4.9.2 of the textbook, y(k) of three Y(z) with a, b, T symbolic,
/// against the closed forms worked by hand (p = e^{-aT}, Z{k p^k} =
/// p z/(z - p)^2, Z{p^k} = z/(z - p)):
/// (a) T z e^{aT}/(z - e^{-aT})^2 → y(k) = kT e^{aT} p^{k-1} = kT e^{-(k-2)aT};
/// (b) z(1 - e^{aT})/((z-1)(z - e^{-aT})) → y(k) = (1 - e^{aT})(1 - p^k)/(1 - p)
///     = -e^{aT}(1 - e^{-akT});
/// (c) (z/(z - e^{aT}) - z/(z - e^{bT}))/(b - a) → y(k) = (e^{akT} - e^{bkT})/(b - a).
/// Compared exactly at a point where e^{aT} = 3/2 and e^{-aT} = 2/3 (the
/// atoms are indeterminates related by e^{aT} e^{-aT} = 1), e^{bT} = 5/7,
/// a = 1/3, b = 2/5, T = 1/2, for k = 0..29, together with long division.
fn qq(n: i64, d: i64) -> Q {
    Q::new(n.into(), d.into())
}

fn pow(x: Q, k: i64) -> Q {
    let mut r = qq(1, 1);
    for _ in 0..k.unsigned_abs() {
        r *= x.clone();
    }
    if k < 0 { qq(1, 1) / r } else { r }
}

#[test]
fn problem_4_9_2_inverse_transforms() {
    use zplane_sym::parse_ratio_sym;
    use zplane_tf::analysis::inverse_z_sym;
    let params = ["a", "b", "T"];
    let atom = |s: &str| parse_ratfn(s, &params).unwrap().symbols()[0];
    let values: HashMap<Symbol, Q> = [
        (Symbol::new("a"), qq(1, 3)),
        (Symbol::new("b"), qq(2, 5)),
        (Symbol::new("T"), qq(1, 2)),
        (atom("exp(a T)"), qq(3, 2)),
        (atom("exp(-a T)"), qq(2, 3)),
        (atom("exp(b T)"), qq(5, 7)),
    ]
    .into_iter()
    .collect();
    let (e, eb, t, a, b) = (qq(3, 2), qq(5, 7), qq(1, 2), qq(1, 3), qq(2, 5));
    type Closed = Box<dyn Fn(i64) -> Q>;
    let cases: [(&str, Closed); 3] = [
        ("T z e^{a T}/(z - e^{-a T})^2", {
            let (e, t) = (e.clone(), t.clone());
            Box::new(move |k| qq(k, 1) * t.clone() * pow(e.clone(), 2 - k))
        }),
        ("z(1 - e^{a T})/((z - 1)(z - e^{-a T}))", {
            let e = e.clone();
            Box::new(move |k| -e.clone() * (qq(1, 1) - pow(e.clone(), -k)))
        }),
        ("(1/(b - a))(z/(z - e^{a T}) - z/(z - e^{b T}))", {
            Box::new(move |k| (pow(e.clone(), k) - pow(eb.clone(), k)) / (b.clone() - a.clone()))
        }),
    ];
    for (text, closed) in cases {
        let r = parse_ratio_sym(text, &params).unwrap();
        let y = Tf::try_new(r.num, r.den, Z::new(0.1)).unwrap();
        let inv = inverse_z_sym(&y).unwrap_or_else(|e| panic!("{text}: {e}"));
        let at = |c: &RatFn| c.eval_q(&values).unwrap();
        let g = Tf::try_new(y.num().map(at), y.den().map(at), Z::new(0.1)).unwrap();
        let long = power_series(&g, 30).unwrap();
        for (k, l) in long.iter().enumerate() {
            let want = closed(k as i64);
            assert_eq!(inv.eval_q(k, &values).unwrap(), want, "{text}: {inv} at k = {k}");
            assert_eq!(l, &want, "{text}: long division at k = {k}");
        }
    }
}
