//! Benches of the tf area: series and feedback of exact and float transfer
//! functions, and the exact bilinear map z → w at degrees 10 and 50.
//!
//! Inputs are deterministic: `G_n(z) = ∏ (z - p_k)/∏ (z - q_k)` with
//! `p_k = k/(2n)` and `q_k = -k/(3n)` (exact rationals, or their `f64`
//! images), `k = 1..n`, and `H(z) = (z - 1/2)/(z + 1/4)`.
//! Alongside the timings, the exact bilinear map reports the size of its
//! result (total decimal digits of the coefficients), which is what governs
//! exact cost.

// criterion_group! generates an undocumented public function.
#![allow(missing_docs)]

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use zplane::poly::{Poly, Q, coeff::q_to_f64};
use zplane::tf::{Sign, Tf, Z, feedback, series};

fn family(n: usize) -> Tf<Z, Q> {
    let zeros: Vec<Q> = (1..=n).map(|k| Q::new((k as i64).into(), (2 * n as i64).into())).collect();
    let poles: Vec<Q> =
        (1..=n).map(|k| Q::new((-(k as i64)).into(), (3 * n as i64).into())).collect();
    Tf::new(Poly::from_roots(&zeros), Poly::from_roots(&poles), Z::new(0.1))
}

fn h() -> Tf<Z, Q> {
    Tf::parse("(z - 1/2)/(z + 1/4)", Z::new(0.1)).unwrap()
}

fn digits(tf: &Tf<zplane::tf::W, Q>) -> usize {
    tf.num().coeffs().iter().chain(tf.den().coeffs()).map(|q| q.to_string().len()).sum()
}

fn bench_algebra(c: &mut Criterion) {
    let mut g = c.benchmark_group("tf_algebra");
    for n in [4usize, 10] {
        let gq = family(n);
        let gf = gq.to_f64();
        let (hq, hf) = (h(), h().to_f64());
        g.bench_with_input(BenchmarkId::new("series_q", n), &n, |b, _| {
            b.iter(|| series(&gq, &hq).unwrap())
        });
        g.bench_with_input(BenchmarkId::new("feedback_q", n), &n, |b, _| {
            b.iter(|| feedback(&gq, &hq, Sign::Negative).unwrap())
        });
        g.bench_with_input(BenchmarkId::new("series_f64", n), &n, |b, _| {
            b.iter(|| series(&gf, &hf).unwrap())
        });
        g.bench_with_input(BenchmarkId::new("feedback_f64", n), &n, |b, _| {
            b.iter(|| feedback(&gf, &hf, Sign::Negative).unwrap())
        });
    }
    g.finish();
}

fn bench_bilinear(c: &mut Criterion) {
    let mut g = c.benchmark_group("tf_bilinear");
    for n in [10usize, 50] {
        let gq = family(n);
        let gf = gq.to_f64();
        let w = gq.to_w_tustin();
        println!("bilinear n = {n}: exact w-plane result has {} coefficient digits", digits(&w));
        assert!(q_to_f64(&w.den().coeff(0)).is_finite());
        g.bench_with_input(BenchmarkId::new("to_w_q", n), &n, |b, _| b.iter(|| gq.to_w_tustin()));
        g.bench_with_input(BenchmarkId::new("to_w_f64", n), &n, |b, _| b.iter(|| gf.to_w_tustin()));
    }
    g.finish();
}

criterion_group!(benches, bench_algebra, bench_bilinear);
criterion_main!(benches);
