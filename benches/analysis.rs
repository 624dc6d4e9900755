//! Benches of the analysis area: the frequency response of a degree-10
//! `G(z)` at 10^3, 10^5 and 10^6 points and the step response of a
//! 4th-order `G(z)` over 10^4 and 10^6 samples.
//!
//! The systems (`benches/peers/analysis_bench_peers.py` builds exactly the
//! same ones and times scipy's `freqz`, numpy's polynomial-ratio evaluation,
//! `lfilter` and python-control's `forced_response` on them), `T = 1`:
//! - degree 10: poles `r_k e^{±jθ_k}` with
//!   `r_k = 0.5 + 0.08 k`, `θ_k = 0.5 k`, zeros `0.8 e^{±j(0.3 + 0.5 k)}`,
//!   `k = 1..5`, gain making `G(1) = 1`;
//! - order 4: poles `0.9 e^{±j 0.2}`, `0.7 e^{±j 0.5}`, zeros `-0.5`, `0.3`,
//!   gain making `G(1) = 1`.
//!
//! The frequency grid is scipy's `freqz(b, a, n)`: `ω_k = kπ/n`,
//! `k = 0..n-1`. Before timing, the bench prints the largest relative
//! difference between the uniform-grid kernel and direct evaluation at
//! `e^{jω_k}` over the 10^6-point grid.

// criterion_group! generates an undocumented public function.
#![allow(missing_docs)]

use std::f64::consts::PI;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use num_complex::Complex64;
use zplane::poly::Poly;
use zplane::tf::analysis::freq::{FreqEval, freq_response, freq_response_uniform};
use zplane::tf::analysis::response::step;
use zplane::tf::{Tf, Z};

fn pairs(roots: &[(f64, f64)]) -> Poly<f64> {
    let mut p = Poly::<f64>::one();
    for &(r, th) in roots {
        p = &p * &Poly::from_descending([1.0, -2.0 * r * th.cos(), r * r]);
    }
    p
}

fn normalised(num: Poly<f64>, den: Poly<f64>) -> Tf<Z, f64> {
    let k = den.eval(&1.0) / num.eval(&1.0);
    Tf::new(&num * &Poly::constant(k), den, Z::new(1.0))
}

fn degree10() -> Tf<Z, f64> {
    let den: Vec<(f64, f64)> = (1..=5).map(|k| (0.5 + 0.08 * k as f64, 0.5 * k as f64)).collect();
    let num: Vec<(f64, f64)> = (1..=5).map(|k| (0.8, 0.3 + 0.5 * k as f64)).collect();
    normalised(pairs(&num), pairs(&den))
}

fn order4() -> Tf<Z, f64> {
    let num = Poly::from_descending([1.0, 0.5]) * Poly::from_descending([1.0, -0.3]);
    normalised(num, pairs(&[(0.9, 0.2), (0.7, 0.5)]))
}

fn bench_freq(c: &mut Criterion) {
    let g = degree10();
    let f = FreqEval::new(&g).expect("real coefficients");
    {
        let n = 1_000_000;
        let dw = PI / n as f64;
        let h = freq_response_uniform(&g, 0.0, dw, n).expect("response");
        let worst = h
            .iter()
            .enumerate()
            .map(|(k, v)| {
                let d = f.at(k as f64 * dw);
                (v - d).norm() / d.norm()
            })
            .fold(0.0, f64::max);
        eprintln!("uniform kernel vs direct e^(jw) at 10^6 points: max relative error {worst:.1e}");
    }
    let mut group = c.benchmark_group("freq_response_deg10");
    group.sample_size(20);
    for n in [1_000usize, 100_000, 1_000_000] {
        let dw = PI / n as f64;
        let omega: Vec<f64> = (0..n).map(|k| k as f64 * dw).collect();
        let mut out = vec![Complex64::new(0.0, 0.0); n];
        group.bench_with_input(BenchmarkId::new("uniform", n), &n, |b, &n| {
            b.iter(|| f.eval_uniform(0.0, PI / n as f64, &mut out))
        });
        group.bench_with_input(BenchmarkId::new("grid", n), &omega, |b, omega| {
            b.iter(|| freq_response(&g, omega))
        });
    }
    group.finish();
}

fn bench_step(c: &mut Criterion) {
    let g = order4();
    let mut group = c.benchmark_group("step_order4");
    group.sample_size(20);
    for n in [10_000usize, 1_000_000] {
        group.bench_with_input(BenchmarkId::new("step", n), &n, |b, &n| b.iter(|| step(&g, n)));
    }
    group.finish();
}

criterion_group!(benches, bench_freq, bench_step);
criterion_main!(benches);
