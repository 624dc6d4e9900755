//! The shared corpus (`tests/data/stability_corpus.txt`): every entry through
//! Jury, Raible and Routh-on-w, exactly, and in `f64` where the float path
//! must agree or report that it is too close to call.

use zplane_poly::{Poly, Q};
use zplane_stability::{StabilityOptions, Verdict, analyze, jury, raible, routh_z};

struct Entry {
    name: String,
    poly: String,
    verdict: Verdict,
}

fn parse_verdict(s: &str) -> Verdict {
    let w: Vec<&str> = s.split_whitespace().collect();
    let n = |i: usize| w.get(i).map_or(0, |x| x.parse().unwrap());
    match w[0] {
        "stable" => Verdict::Stable,
        "unstable" => Verdict::Unstable { outside: n(1), on_boundary: n(2) },
        "marginal" => Verdict::Marginal { on_boundary: n(1) },
        other => panic!("unknown verdict {other}"),
    }
}

fn corpus() -> Vec<Entry> {
    include_str!("data/stability_corpus.txt")
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .map(|l| {
            // name | source (may itself contain '|') | polynomial | verdict
            let bad = || panic!("corpus line {l}");
            let (rest, verdict) = l.rsplit_once('|').unwrap_or_else(bad);
            let (rest, poly) = rest.rsplit_once('|').unwrap_or_else(bad);
            let (name, source) = rest.split_once('|').unwrap_or_else(bad);
            assert!(!source.trim().is_empty(), "every entry names its source");
            Entry {
                name: name.trim().into(),
                poly: poly.trim().into(),
                verdict: parse_verdict(verdict.trim()),
            }
        })
        .collect()
}

#[test]
fn corpus_exact() {
    let entries = corpus();
    assert!(entries.len() >= 30);
    for e in entries {
        let p: Poly<Q> = e.poly.parse().unwrap_or_else(|err| panic!("{}: {err}", e.name));
        assert_eq!(jury(&p).unwrap().verdict(), &e.verdict, "jury, {}", e.name);
        assert_eq!(raible(&p).unwrap().verdict(), &e.verdict, "raible, {}", e.name);
        assert_eq!(routh_z(&p).unwrap().verdict(), &e.verdict, "routh, {}", e.name);
        let a = analyze(&p, &StabilityOptions::default()).unwrap();
        assert!(a.agree(), "{}", e.name);
    }
}

#[test]
fn corpus_float() {
    for e in corpus() {
        let p: Poly<f64> = e.poly.parse().unwrap();
        // The rounded polynomial's own exact verdict (the floats lifted exactly).
        let lifted = p.map(|x| Q::from_float(*x).unwrap());
        let exact = raible(&lifted).unwrap().verdict().clone();
        for v in [
            jury(&p).unwrap().verdict(),
            raible(&p).unwrap().verdict(),
            routh_z(&p).unwrap().verdict(),
        ] {
            if !matches!(v, Verdict::TooCloseToCall { .. }) {
                assert_eq!(v, &exact, "float, {}", e.name);
            }
        }
    }
}

/// The `f64_rounding` entry is the expansion of its factored form (roots
/// -1 twice, 1, 1 - 2·10^-12 and -1/2 ± 4j: two outside, three on the circle),
/// and in `f64` no test commits to a verdict: the rounded coefficients move
/// the double root at -1 (the rounded polynomial has roots -1 and
/// -1 + 2·10^-17, by mpmath at 60 digits), which rounding cannot resolve.
#[test]
fn f64_rounding_entry() {
    let e = corpus().into_iter().find(|e| e.name == "f64_rounding").unwrap();
    let expanded: Poly<Q> = e.poly.parse().unwrap();
    let factored: Poly<Q> =
        "(z + 1)^2 (z - 1)(z - 0.999999999998)(z^2 + z + 16.25)".parse().unwrap();
    assert_eq!(expanded, factored);
    let p: Poly<f64> = e.poly.parse().unwrap();
    for v in
        [jury(&p).unwrap().verdict(), raible(&p).unwrap().verdict(), routh_z(&p).unwrap().verdict()]
    {
        assert!(matches!(v, Verdict::TooCloseToCall { .. }), "{v:?}");
    }
}
