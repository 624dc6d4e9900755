//! Benches of exact algebra: factorization over Q and exact roots.
//!
//! The polynomials are those of `crates/zplane-poly/tests/data/factor_sympy.json`
//! (written by `benches/peers/factor_sympy_cases.py`): products of random
//! small integer factors of degree 20, 50 and 100 (cases 37, 98 and 199) and
//! the Swinnerton-Dyer polynomials S_3 and S_4; and the exact roots of
//! `∏_{k=1}^{100} (z - k/7)`. `benches/peers/factor_peers.py` times FLINT
//! (`fmpz_poly.factor`) and SymPy (`factor_list`, `roots`) on the same
//! polynomials from the same file.
//!
//! With `ZPLANE_BENCH_DEGREE_1000=1` it first times one factorization of a
//! degree-1000 product of 125 random factors of degree 8 (coefficients in
//! `[-5, 5]`, leading coefficient in `[1, 5]`, from the 64-bit LCG of
//! [`lcg_factors`], which `factor_peers.py --degree-1000` repeats), once:
//! a criterion group of ten samples would take too long.

// criterion_group! generates an undocumented public function.
#![allow(missing_docs)]

use criterion::{BenchmarkId, Criterion};
use num_bigint::BigInt;
use serde_json::Value;
use zplane::poly::{Poly, Q};

fn int_poly(v: &Value) -> Poly<Q> {
    let c: Vec<Q> = v
        .as_array()
        .expect("coefficients")
        .iter()
        .map(|x| Q::from_integer(x.to_string().parse::<BigInt>().expect("integer")))
        .collect();
    Poly::from_ascending(c)
}

/// The factors of the degree-1000 case: `n` polynomials of degree `deg`,
/// coefficients (ascending) `next % 11 - 5` and the leading one
/// `1 + next % 5`, `next` the high 31 bits of Knuth's MMIX LCG from `seed`.
fn lcg_factors(n: usize, deg: usize, seed: u64) -> Vec<Poly<Q>> {
    let mut s = seed;
    let mut next = || {
        s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (s >> 33) as i64
    };
    (0..n)
        .map(|_| {
            let mut c: Vec<Q> =
                (0..deg).map(|_| Q::from_integer((next() % 11 - 5).into())).collect();
            c.push(Q::from_integer((1 + next() % 5).into()));
            Poly::from_ascending(c)
        })
        .collect()
}

/// One timed factorization of the degree-1000 product (see the module docs).
fn degree_1000_once() {
    let mut p = Poly::constant(Q::from_integer(1.into()));
    for f in lcg_factors(125, 8, 20261225) {
        p = &p * &f;
    }
    let t = std::time::Instant::now();
    let f = p.factor();
    eprintln!(
        "factor/product1000: degree {} in {:.3} s, {} distinct irreducible factors",
        p.degree().unwrap_or(0),
        t.elapsed().as_secs_f64(),
        f.factors.len()
    );
}

fn bench_factor(c: &mut Criterion) {
    if std::env::var_os("ZPLANE_BENCH_DEGREE_1000").is_some() {
        degree_1000_once();
    }
    let d: Value =
        serde_json::from_str(include_str!("../crates/zplane-poly/tests/data/factor_sympy.json"))
            .expect("data file");
    let mut g = c.benchmark_group("factor");
    for (label, i) in [("product20", 37usize), ("product50", 98), ("product100", 199)] {
        let mut p = Poly::constant(Q::from_integer(1.into()));
        for f in d["products"][i]["generators"].as_array().expect("generators") {
            p = &p * &int_poly(f);
        }
        g.bench_with_input(BenchmarkId::new(label, p.degree().unwrap_or(0)), &p, |b, p| {
            b.iter(|| p.factor());
        });
    }
    for (label, i) in [("swinnerton_dyer_S3", 2usize), ("swinnerton_dyer_S4", 3)] {
        let p = int_poly(&d["swinnerton_dyer"][i]["poly"]);
        g.bench_with_input(BenchmarkId::new(label, p.degree().unwrap_or(0)), &p, |b, p| {
            b.iter(|| p.factor());
        });
    }
    g.finish();
    let mut p = Poly::constant(Q::from_integer(1.into()));
    for k in 1..=100i64 {
        p = &p * &Poly::linear_root(Q::new(k.into(), 7.into()));
    }
    c.bench_function("exact_roots/rational100", |b| b.iter(|| p.exact_roots()));
}

criterion::criterion_group!(benches, bench_factor);
criterion::criterion_main!(benches);
