//! Benches of exact algebra: factorization over Q and exact roots.
//!
//! The polynomials are those of `crates/zplane-poly/tests/data/factor_sympy.json`
//! (written by `benches/peers/factor_sympy_cases.py`): products of random
//! small integer factors of degree 20, 50 and 100 (cases 37, 98 and 199) and
//! the Swinnerton-Dyer polynomials S_3 and S_4; and the exact roots of
//! `∏_{k=1}^{100} (z - k/7)`. `benches/peers/factor_peers.py` times FLINT
//! (`fmpz_poly.factor`) and SymPy (`factor_list`, `roots`) on the same
//! polynomials from the same file.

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

fn bench_factor(c: &mut Criterion) {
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
