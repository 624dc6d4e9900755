//! Benches of the c2d area: zoh conversion of orders 2, 10, 30 and 50.
//!
//! The systems: `n/2` complex pole pairs `ω_k (-ζ ± j √(1-ζ²))`, `ω_k = k`,
//! `ζ = 0.3`, no finite zeros, the gain making `G(0) = 1`, `T = 0.01`
//! (`benches/peers/c2d_peers.py` converts exactly these with scipy and
//! python-control). zplane keeps the factored form (`c2d_zpk`: poles mapped
//! by `e^{pT}`, zeros from the discrete numerator, DC gain matched); the
//! expanded polynomial path (`c2d_parts`) is timed at the low orders. Before
//! timing, the bench prints the largest pole error against `e^{pT}` and the
//! DC-gain error of each conversion.

// criterion_group! generates an undocumented public function.
#![allow(missing_docs)]

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use num_complex::Complex64;
use zplane::tf::c2d::{C2dOptions, Zpk, c2d_parts, c2d_zpk};

fn system(n: usize) -> Zpk {
    let zeta: f64 = 0.3;
    let mut poles = Vec::new();
    for k in 1..=n / 2 {
        let w = k as f64;
        let p = Complex64::new(-zeta * w, w * (1.0 - zeta * zeta).sqrt());
        poles.push(p);
        poles.push(p.conj());
    }
    let gain = poles.iter().fold(Complex64::new(1.0, 0.0), |a, p| a * (-p)).re;
    Zpk::new(vec![], poles, gain)
}

fn accuracy(g: &Zpk, gz: &Zpk, t: f64) -> (f64, f64) {
    let mut worst: f64 = 0.0;
    for p in &g.poles {
        let want = (p * t).exp();
        let e = gz.poles.iter().map(|q| (q - want).norm()).fold(f64::INFINITY, f64::min);
        worst = worst.max(e);
    }
    let dc = gz.eval(Complex64::new(1.0, 0.0));
    (worst, (dc - 1.0).norm())
}

fn bench_zoh(c: &mut Criterion) {
    let t = 0.01;
    let opts = C2dOptions::default();
    let mut group = c.benchmark_group("c2d_zoh");
    for n in [2usize, 10, 30, 50] {
        let g = system(n);
        let gz = c2d_zpk(&g, t, &opts).expect("conversion");
        let (pe, de) = accuracy(&g, &gz, t);
        eprintln!("zpk order {n}: max pole error {pe:.1e}, DC-gain error {de:.1e}");
        group.bench_with_input(BenchmarkId::new("zpk", n), &g, |b, g| {
            b.iter(|| c2d_zpk(g, t, &opts))
        });
        if n <= 10 {
            let (num, den) = (g.num(), g.den());
            group.bench_with_input(BenchmarkId::new("poly", n), &(num, den), |b, (num, den)| {
                b.iter(|| c2d_parts(num, den, t, &opts))
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench_zoh);
criterion_main!(benches);
