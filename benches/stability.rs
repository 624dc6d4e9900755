//! Criterion benches for the stability tests: exact verdicts and tables at
//! degrees 10, 20, 40 and 100 (and at 10, 20, 40 the tables rendered as
//! text), float verdicts at degree 10, and a
//! one-parameter region at degree 6, and the verdict alone
//! (`verdict_only`: the certified float recursion, the exact one when a
//! sign is uncertain) at degrees 100 and 1000, stable and with one root
//! just outside the circle by 10^-30. The peers (`benches/peers/stability_*.py`)
//! build the same polynomials by the same rule.
// criterion_group! generates an undocumented public function.
#![allow(missing_docs)]

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use zplane::poly::{Poly, Q};
use zplane::stability::testing::random_poly;
use zplane::stability::{jury, raible, routh_z, verdict_only};
use zplane::sym::parse_poly_sym;

/// `∏ (z - r_k)`, `r_k = (-1)^k (k mod 7 + 1)/(k mod 5 + 9)`, `k = 0 … n-1`:
/// rational roots inside the unit circle (stable), the peers' rule too.
/// Built as the integer product `∏ ((k mod 5 + 9) z - (-1)^k (k mod 7 + 1))`
/// by halves, then made monic (the rational product one root at a time
/// takes minutes at degree 1000).
fn poly(n: usize) -> Poly<Q> {
    use num_bigint::BigInt;
    fn mul(a: &[BigInt], b: &[BigInt]) -> Vec<BigInt> {
        let mut c = vec![BigInt::from(0); a.len() + b.len() - 1];
        for (i, x) in a.iter().enumerate() {
            for (j, y) in b.iter().enumerate() {
                c[i + j] += x * y;
            }
        }
        c
    }
    let mut level: Vec<Vec<BigInt>> = (0..n as i64)
        .map(|k| {
            let s = if k % 2 == 0 { 1 } else { -1 };
            vec![BigInt::from(-s * (k % 7 + 1)), BigInt::from(k % 5 + 9)]
        })
        .collect();
    while level.len() > 1 {
        level = level
            .chunks(2)
            .map(|c| if c.len() == 2 { mul(&c[0], &c[1]) } else { c[0].clone() })
            .collect();
    }
    let asc = level.pop().unwrap_or_else(|| vec![BigInt::from(1)]);
    Poly::from_ascending(asc.into_iter().map(Q::from_integer).collect::<Vec<_>>()).monic()
}

fn exact(c: &mut Criterion) {
    let mut g = c.benchmark_group("stability_exact");
    for n in [10usize, 20, 40, 100] {
        let p = poly(n);
        g.bench_with_input(BenchmarkId::new("raible", n), &p, |b, p| b.iter(|| raible(p).unwrap()));
        g.bench_with_input(BenchmarkId::new("jury", n), &p, |b, p| b.iter(|| jury(p).unwrap()));
        g.bench_with_input(BenchmarkId::new("routh_z", n), &p, |b, p| {
            b.iter(|| routh_z(p).unwrap())
        });
    }
    g.finish();
    // The same tables rendered as text: every entry and multiplier the
    // textbook's layout shows (exact Raible tables compute their multipliers
    // on request, so the group above times construction and verdict only).
    let mut g = c.benchmark_group("stability_exact_text");
    for n in [10usize, 20, 40] {
        let p = poly(n);
        g.bench_with_input(BenchmarkId::new("raible", n), &p, |b, p| {
            b.iter(|| raible(p).unwrap().table().to_text())
        });
        g.bench_with_input(BenchmarkId::new("jury", n), &p, |b, p| {
            b.iter(|| jury(p).unwrap().table().to_text())
        });
    }
    g.finish();
}

fn float(c: &mut Criterion) {
    let p = poly(10).map(zplane::poly::coeff::q_to_f64);
    let mut g = c.benchmark_group("stability_f64");
    g.bench_function("raible_10", |b| b.iter(|| raible(&p).unwrap()));
    g.bench_function("jury_10", |b| b.iter(|| jury(&p).unwrap()));
    g.bench_function("routh_z_10", |b| b.iter(|| routh_z(&p).unwrap()));
    g.finish();
}

/// The degree-6 one-parameter region the SymPy peer also solves.
pub const REGION_6: &str =
    "(z - 0.5)(z + 0.4)(z - 0.3)(z + 0.2)(z - 0.1)(z - 1) + K z (z + 0.5)(z - 0.25)";

fn region(c: &mut Criterion) {
    let p = parse_poly_sym(REGION_6, &["K"]).unwrap();
    let mut g = c.benchmark_group("stability_region");
    g.bench_function("jury_region_6", |b| b.iter(|| jury(&p).unwrap().region().unwrap()));
    g.finish();
}

/// The random square-free integer polynomial of degree `n`, seed 18
/// ([`random_poly`]: the rule of `benches/peers/stability_random_mpmath.py`
/// and of the crate's verdict tests), roots clustered near the circle (at
/// degree 1000, 514 outside, the nearest 2.4e-6 from it:
/// `benches/peers/stability_random_mpmath.py 1000 18`).
fn random(n: usize) -> Poly<Q> {
    random_poly(n, 18)
}

/// `poly(n - 1)` times `z - (1 + 10^-30)`: one root just outside the circle.
fn near(n: usize) -> Poly<Q> {
    let r = Q::from_integer(1.into()) + Q::new(1.into(), num_bigint::BigInt::from(10).pow(30));
    &poly(n - 1) * &Poly::from_roots(&[r])
}

/// One run on the development machine (2 cores shared with other builds),
/// release profile: inside/100 4.2 ms, inside/1000 458 ms,
/// one_outside_by_1e-30/100 5.96 ms, one_outside_by_1e-30/1000 507 ms (before
/// the square-free count: 4.8 ms, 9.3 s, 11.8 ms, not run). At degree 1000 the
/// time is the square-free decomposition (Yun over the integers, its first
/// modular gcd of degree 1000 and 934 the most of it) and the float recursion
/// that abstains first (some 0.1 s); the factors (degree at most 45) are
/// certified in about a millisecond. The SymPy peer in the same window
/// (`stability_verdict_sympy.py 100`, then `1000`): degree 100 `count_roots`
/// 0.07 s (inside) and 69 s (one outside), `nroots(n=60)` 143 s and 132 s,
/// both verdicts agreeing; degree 1000 had not finished its first step
/// (`count_roots` of the stable polynomial) after 2400 s.
///
/// With the inclusion discs and the adaptive fixed point (same machine,
/// `--warm-up-time 1 --measurement-time 3`, other builds running):
/// random_square_free/100 0.81 ms, /1000 86 ms (the fixed-point recursion
/// it took before: some 13 s); inside/100 4.5 ms, /1000 492 ms,
/// one_outside_by_1e-30/100 9.7 ms, /1000 570 ms, against 3.7, 424, 5.3 and
/// 451 ms measured just before in the same window.
fn verdict(c: &mut Criterion) {
    let mut g = c.benchmark_group("stability_verdict");
    g.sample_size(10);
    for n in [100usize, 1000] {
        let p = poly(n);
        g.bench_with_input(BenchmarkId::new("inside", n), &p, |b, p| {
            b.iter(|| verdict_only(p).unwrap())
        });
    }
    // Square-free with roots near the circle: the inclusion discs.
    for n in [100usize, 1000] {
        let p = random(n);
        g.bench_with_input(BenchmarkId::new("random_square_free", n), &p, |b, p| {
            b.iter(|| verdict_only(p).unwrap())
        });
    }
    // Undecided in floats: the square-free factors are counted one by one.
    for n in [100usize, 1000] {
        let p = near(n);
        g.bench_with_input(BenchmarkId::new("one_outside_by_1e-30", n), &p, |b, p| {
            b.iter(|| verdict_only(p).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, exact, float, region, verdict);
criterion_main!(benches);
